//! Designs of experiments and the sensitivity that follows from them (Montgomery, "Design and
//! Analysis of Experiments", 8th ed., ch. 6, 11). Plans are in coded units u ∈ [−1, 1] per
//! variable (u = −1 at its minimum, +1 at its maximum); [`to_natural`] maps them to values.
//!
//! The response surface fitted to each objective by least squares is the full second-order
//! model in coded units,
//!
//! ```text
//! ŷ = b₀ + Σᵢ bᵢ uᵢ + Σᵢ bᵢᵢ uᵢ² + Σᵢ<ⱼ bᵢⱼ uᵢ uⱼ
//! ```
//!
//! dropping the interaction terms, then the pure quadratic ones, where the plan has too few
//! points to estimate them. A variable's main effect is the span of ŷ along its own axis
//! through the centre (the others at 0): |2bᵢ| for a linear term, with the curvature's
//! contribution where the vertex −bᵢ/(2bᵢᵢ) lies inside [−1, 1]. Effects are normalised to
//! shares of their sum and ranked.

use nalgebra::{DMatrix, DVector};

use super::rng::Rng;

/// A sampling plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Latin hypercube: each variable's range cut into n strata, one sample in each, the
    /// strata paired at random (McKay, Beckman & Conover 1979).
    LatinHypercube,
    /// Every combination of three levels (−1, 0, +1): 3^k points.
    FullFactorial,
    /// The centre, then each variable alone at −1 and +1: 1 + 2k points.
    OneAtATime,
    /// Face-centred central composite: the 2^k corners, the 2k face centres and the centre
    /// (Box & Wilson 1951, α = 1 so every point is inside the bounds).
    CentralComposite,
    /// A case study: each listed value of each variable with `values = [...]`, one run each,
    /// the other variables as designed (the study builds the points, [`crate::study::Study::cases`]).
    Cases,
}

impl Method {
    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Method::LatinHypercube => "lhs",
            Method::FullFactorial => "full-factorial",
            Method::OneAtATime => "one-at-a-time",
            Method::CentralComposite => "central-composite",
            Method::Cases => "cases",
        }
    }
}

/// The most points a plan may have.
pub const MAX_POINTS: usize = 100_000;

/// A plan's points in coded units, or why it cannot be made.
///
/// # Errors
/// A plan of more than [`MAX_POINTS`] points, or a Latin hypercube of no samples.
pub fn plan(
    method: Method,
    variables: usize,
    samples: usize,
    seed: u64,
) -> Result<Vec<Vec<f64>>, DoeError> {
    let too_many = |n: f64| {
        (n > MAX_POINTS as f64).then_some(DoeError::TooManyPoints {
            method,
            variables,
            points: n,
        })
    };
    match method {
        Method::LatinHypercube => {
            if samples == 0 || samples > MAX_POINTS {
                return Err(DoeError::Samples(samples));
            }
            let mut rng = Rng::new(seed);
            let strata: Vec<Vec<usize>> =
                (0..variables).map(|_| rng.permutation(samples)).collect();
            Ok((0..samples)
                .map(|i| {
                    strata
                        .iter()
                        .map(|p| -1.0 + 2.0 * (p[i] as f64 + rng.uniform()) / samples as f64)
                        .collect()
                })
                .collect())
        }
        Method::FullFactorial => {
            if let Some(e) = too_many(3f64.powi(variables as i32)) {
                return Err(e);
            }
            let n = 3usize.pow(variables as u32);
            Ok((0..n)
                .map(|mut k| {
                    (0..variables)
                        .map(|_| {
                            let level = k % 3;
                            k /= 3;
                            level as f64 - 1.0
                        })
                        .collect()
                })
                .collect())
        }
        Method::OneAtATime => {
            let mut points = vec![vec![0.0; variables]];
            for i in 0..variables {
                for level in [-1.0, 1.0] {
                    let mut p = vec![0.0; variables];
                    p[i] = level;
                    points.push(p);
                }
            }
            Ok(points)
        }
        Method::Cases => Err(DoeError::CasesHaveNoPlan),
        Method::CentralComposite => {
            if let Some(e) = too_many(2f64.powi(variables as i32) + 2.0 * variables as f64 + 1.0) {
                return Err(e);
            }
            let mut points: Vec<Vec<f64>> = (0..1usize << variables)
                .map(|k| {
                    (0..variables)
                        .map(|i| if k >> i & 1 == 1 { 1.0 } else { -1.0 })
                        .collect()
                })
                .collect();
            for i in 0..variables {
                for level in [-1.0, 1.0] {
                    let mut p = vec![0.0; variables];
                    p[i] = level;
                    points.push(p);
                }
            }
            points.push(vec![0.0; variables]);
            Ok(points)
        }
    }
}

/// Coded units to values: u = −1 at `min`, +1 at `max`.
/// The coded point (−1 to 1 across each variable's bounds) of a natural one: [`to_natural`]'s
/// inverse.
pub fn to_coded(natural: &[f64], bounds: &[(f64, f64)]) -> Vec<f64> {
    natural
        .iter()
        .zip(bounds)
        .map(|(x, (lo, hi))| (2.0 * x - (lo + hi)) / (hi - lo))
        .collect()
}

pub fn to_natural(coded: &[f64], bounds: &[(f64, f64)]) -> Vec<f64> {
    coded
        .iter()
        .zip(bounds)
        .map(|(u, (lo, hi))| 0.5 * (lo + hi) + 0.5 * u * (hi - lo))
        .collect()
}

/// Which terms a fit has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Terms {
    Linear,
    /// Linear and pure quadratic.
    Quadratic,
    /// Linear, pure quadratic and two-variable interactions.
    Full,
}

/// A fitted response surface in coded units.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    pub terms: Terms,
    pub intercept: f64,
    pub linear: Vec<f64>,
    /// bᵢᵢ (zeros for a linear fit).
    pub quadratic: Vec<f64>,
    /// bᵢⱼ for i < j, as `(i, j, b)` (empty unless `terms` is `Full`).
    pub interactions: Vec<(usize, usize, f64)>,
    /// The coefficient of determination 1 − SS_res / SS_tot (1 where y does not vary).
    pub r_squared: f64,
    /// The points the fit used.
    pub points: usize,
}

impl Surface {
    /// ŷ at a coded point.
    pub fn predict(&self, u: &[f64]) -> f64 {
        let mut y = self.intercept;
        for (i, &ui) in u.iter().enumerate() {
            y += self.linear[i] * ui + self.quadratic[i] * ui * ui;
        }
        for &(i, j, b) in &self.interactions {
            y += b * u[i] * u[j];
        }
        y
    }

    /// Each variable's main effect: the span of ŷ along its axis through the centre.
    pub fn main_effects(&self) -> Vec<f64> {
        self.linear
            .iter()
            .zip(&self.quadratic)
            .map(|(&b, &c)| {
                let slice = |u: f64| b * u + c * u * u;
                let mut values = vec![slice(-1.0), slice(1.0)];
                if c != 0.0 {
                    let vertex = -b / (2.0 * c);
                    if vertex.abs() < 1.0 {
                        values.push(slice(vertex));
                    }
                }
                let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
                hi - lo
            })
            .collect()
    }
}

/// The number of coefficients of a model.
fn term_count(terms: Terms, k: usize) -> usize {
    match terms {
        Terms::Linear => 1 + k,
        Terms::Quadratic => 1 + 2 * k,
        Terms::Full => 1 + 2 * k + k * (k - 1) / 2,
    }
}

/// A design-matrix row.
fn row(u: &[f64], terms: Terms) -> Vec<f64> {
    let mut r = vec![1.0];
    r.extend_from_slice(u);
    if terms != Terms::Linear {
        r.extend(u.iter().map(|v| v * v));
    }
    if terms == Terms::Full {
        for i in 0..u.len() {
            for j in i + 1..u.len() {
                r.push(u[i] * u[j]);
            }
        }
    }
    r
}

/// Fits the richest model the points support (as many points as coefficients, and a design
/// matrix of full rank) by least squares (SVD).
///
/// # Errors
/// Fewer points than the linear model's coefficients, or points that do not span them.
pub fn fit(points: &[Vec<f64>], y: &[f64]) -> Result<Surface, DoeError> {
    let k = points.first().map_or(0, Vec::len);
    for terms in [Terms::Full, Terms::Quadratic, Terms::Linear] {
        // One variable has no interactions: its full model is the quadratic one.
        if terms == Terms::Full && k < 2 {
            continue;
        }
        let p = term_count(terms, k);
        if points.len() < p {
            continue;
        }
        let rows: Vec<f64> = points.iter().flat_map(|u| row(u, terms)).collect();
        let x = DMatrix::from_row_slice(points.len(), p, &rows);
        let svd = x.clone().svd(true, true);
        let largest = svd.singular_values.max();
        if svd.singular_values.min() <= 1e-10 * largest.max(f64::MIN_POSITIVE) {
            continue;
        }
        let yv = DVector::from_column_slice(y);
        let b = svd
            .solve(&yv, 1e-12 * largest)
            .map_err(|e| DoeError::Solve(e.to_owned()))?;
        let residual = &x * &b - &yv;
        let mean = yv.mean();
        let ss_tot: f64 = yv.iter().map(|v| (v - mean).powi(2)).sum();
        let ss_res = residual.norm_squared();
        let r_squared = if ss_tot > 1e-300 {
            1.0 - ss_res / ss_tot
        } else {
            1.0
        };
        let quadratic = if terms == Terms::Linear {
            vec![0.0; k]
        } else {
            b.rows(1 + k, k).iter().copied().collect()
        };
        let mut interactions = Vec::new();
        if terms == Terms::Full {
            let mut at = 1 + 2 * k;
            for i in 0..k {
                for j in i + 1..k {
                    interactions.push((i, j, b[at]));
                    at += 1;
                }
            }
        }
        return Ok(Surface {
            terms,
            intercept: b[0],
            linear: b.rows(1, k).iter().copied().collect(),
            quadratic,
            interactions,
            r_squared,
            points: points.len(),
        });
    }
    Err(DoeError::TooFewPoints {
        points: points.len(),
        variables: k,
    })
}

/// A plan that cannot be made, or a surface that cannot be fitted.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DoeError {
    #[error("a {} plan of {variables} variables has {points} points; at most {MAX_POINTS} are allowed", method.name())]
    TooManyPoints {
        method: Method,
        variables: usize,
        points: f64,
    },
    #[error("a case study's points are its variables' values: run it through the study")]
    CasesHaveNoPlan,
    #[error("--samples must be 1 to {MAX_POINTS} (got {0})")]
    Samples(usize),
    #[error("{points} solved points cannot fit even a linear surface in {variables} variables (at least {} needed, spread over every variable)", variables + 1)]
    TooFewPoints { points: usize, variables: usize },
    /// The least-squares solve failed (nalgebra's reason).
    #[error("the least-squares fit failed: {0}")]
    Solve(String),
}

/// Effects normalised to shares of their sum, and the variables ranked by effect (largest
/// first).
pub fn ranking(effects: &[f64]) -> (Vec<f64>, Vec<usize>) {
    let total: f64 = effects.iter().map(|e| e.abs()).sum();
    let shares = effects
        .iter()
        .map(|e| if total > 0.0 { e.abs() / total } else { 0.0 })
        .collect();
    let mut order: Vec<usize> = (0..effects.len()).collect();
    order.sort_by(|&a, &b| {
        effects[b]
            .abs()
            .total_cmp(&effects[a].abs())
            .then(a.cmp(&b))
    });
    (shares, order)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ŷ = 2 − 1.5u₀ + 0.25u₁ + 3u₀² − 0.5u₁² + 0.75u₀u₁ + 0.1u₂ − 2u₂² − 1.25u₁u₂.
    fn quadratic(u: &[f64]) -> f64 {
        2.0 - 1.5 * u[0] + 0.25 * u[1] + 3.0 * u[0] * u[0] - 0.5 * u[1] * u[1]
            + 0.75 * u[0] * u[1]
            + 0.1 * u[2]
            - 2.0 * u[2] * u[2]
            - 1.25 * u[1] * u[2]
    }

    #[test]
    fn every_plan_fits_an_exactly_quadratic_function_exactly() {
        for (method, samples) in [
            (Method::LatinHypercube, 40),
            (Method::FullFactorial, 0),
            (Method::CentralComposite, 0),
        ] {
            let points = plan(method, 3, samples, 5).expect("plan");
            let y: Vec<f64> = points.iter().map(|u| quadratic(u)).collect();
            let s = fit(&points, &y).expect("fit");
            assert_eq!(s.terms, Terms::Full, "{method:?}");
            let close = |a: f64, b: f64| assert!((a - b).abs() < 1e-9, "{method:?}: {a} vs {b}");
            close(s.intercept, 2.0);
            for (got, want) in s.linear.iter().zip([-1.5, 0.25, 0.1]) {
                close(*got, want);
            }
            for (got, want) in s.quadratic.iter().zip([3.0, -0.5, -2.0]) {
                close(*got, want);
            }
            for ((i, j, got), want) in s.interactions.iter().zip([0.75, 0.0, -1.25]) {
                assert!(i < j);
                close(*got, want);
            }
            close(s.r_squared, 1.0);
        }
    }

    #[test]
    fn one_at_a_time_fits_the_pure_quadratic_model() {
        let points = plan(Method::OneAtATime, 3, 0, 0).expect("plan");
        assert_eq!(points.len(), 7);
        let y: Vec<f64> = points.iter().map(|u| quadratic(u)).collect();
        let s = fit(&points, &y).expect("fit");
        assert_eq!(s.terms, Terms::Quadratic);
        // Along each axis the interactions vanish: the slices are exact.
        assert!((s.linear[0] + 1.5).abs() < 1e-12 && (s.quadratic[2] + 2.0).abs() < 1e-12);
    }

    #[test]
    fn main_effects_are_the_spans_of_the_axis_slices() {
        let s = Surface {
            terms: Terms::Quadratic,
            intercept: 0.0,
            // u: slope 1 → span 2. Vertex inside: 0.5u + u² spans from −1/16 to 1.5.
            linear: vec![1.0, 0.5],
            quadratic: vec![0.0, 1.0],
            interactions: Vec::new(),
            r_squared: 1.0,
            points: 5,
        };
        let effects = s.main_effects();
        assert!((effects[0] - 2.0).abs() < 1e-15);
        assert!((effects[1] - (1.5 + 1.0 / 16.0)).abs() < 1e-15);
        let (shares, order) = ranking(&effects);
        assert_eq!(order, vec![0, 1]);
        assert!((shares.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn a_latin_hypercube_has_one_point_in_each_stratum() {
        let points = plan(Method::LatinHypercube, 4, 25, 9).expect("plan");
        for v in 0..4 {
            let mut strata: Vec<usize> = points
                .iter()
                .map(|p| ((p[v] + 1.0) / 2.0 * 25.0).floor() as usize)
                .collect();
            strata.sort_unstable();
            assert_eq!(strata, (0..25).collect::<Vec<_>>());
        }
        assert!(plan(Method::FullFactorial, 20, 0, 0).is_err());
    }
}
