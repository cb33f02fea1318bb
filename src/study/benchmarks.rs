//! The standard test problems a user checks the optimiser on, as their authors define them:
//! ZDT1, ZDT2, ZDT3 (Zitzler, Deb & Thiele 2000, 30 variables in [0, 1]), DTLZ2 (Deb, Thiele,
//! Laumanns & Zitzler 2002, 3 objectives, 12 variables), and the constrained BNH (Binh & Korn
//! 1997). Each knows its true Pareto front, sampled, to compare a run against.

use std::f64::consts::PI;

use super::nsga2::{Evaluation, Problem};

/// Which problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Benchmark {
    Zdt1,
    Zdt2,
    Zdt3,
    Dtlz2,
    Bnh,
}

/// A benchmark with its bounds.
pub struct BenchmarkProblem {
    pub benchmark: Benchmark,
    bounds: Vec<(f64, f64)>,
}

impl Benchmark {
    /// The problem, with its usual number of variables.
    pub fn problem(self) -> BenchmarkProblem {
        let bounds = match self {
            Benchmark::Zdt1 | Benchmark::Zdt2 | Benchmark::Zdt3 => vec![(0.0, 1.0); 30],
            Benchmark::Dtlz2 => vec![(0.0, 1.0); 12],
            Benchmark::Bnh => vec![(0.0, 5.0), (0.0, 3.0)],
        };
        BenchmarkProblem {
            benchmark: self,
            bounds,
        }
    }

    /// How many objectives it has.
    pub fn objectives(self) -> usize {
        if self == Benchmark::Dtlz2 { 3 } else { 2 }
    }

    /// `n` points of the true Pareto front, as pymoo 0.6 samples it for its published
    /// hypervolumes (ZDT1, ZDT2: f₁ evenly spaced; ZDT3: n/5 on each piece; DTLZ2: a grid of
    /// about n on the unit sphere's octant; BNH: evenly along its two arcs' parameter).
    pub fn true_front(self, n: usize) -> Vec<Vec<f64>> {
        let t = |i: usize| i as f64 / (n - 1).max(1) as f64;
        match self {
            Benchmark::Zdt1 => (0..n).map(|i| vec![t(i), 1.0 - t(i).sqrt()]).collect(),
            Benchmark::Zdt2 => (0..n).map(|i| vec![t(i), 1.0 - t(i) * t(i)]).collect(),
            Benchmark::Zdt3 => {
                // g = 1 on the five disconnected pieces of f₂ = 1 − √f₁ − f₁ sin(10π f₁) that
                // are non-dominated (the x₁ intervals as pymoo 0.6 tabulates them), n/5 each.
                let per = (n / ZDT3_PIECES.len()).max(2);
                ZDT3_PIECES
                    .iter()
                    .flat_map(|&(a, b)| {
                        (0..per).map(move |i| {
                            let f = a + (b - a) * i as f64 / (per - 1) as f64;
                            vec![f, 1.0 - f.sqrt() - f * (10.0 * PI * f).sin()]
                        })
                    })
                    .collect()
            }
            Benchmark::Dtlz2 => {
                let k = (n as f64).sqrt().ceil() as usize;
                let mut points = Vec::new();
                for i in 0..k {
                    for j in 0..k {
                        let a = i as f64 / (k - 1).max(1) as f64 * PI / 2.0;
                        let b = j as f64 / (k - 1).max(1) as f64 * PI / 2.0;
                        points.push(vec![a.cos() * b.cos(), a.cos() * b.sin(), a.sin()]);
                    }
                }
                points
            }
            Benchmark::Bnh => (0..n)
                .map(|i| {
                    // x₁ = x₂ ∈ [0, 3], then x₁ ∈ [3, 5] with x₂ = 3 (Deb 2001, §14.1.4).
                    let s = 5.0 * t(i);
                    let (x1, x2) = if s <= 3.0 { (s, s) } else { (s, 3.0) };
                    bnh_objectives(x1, x2).to_vec()
                })
                .collect(),
        }
    }
}

/// The x₁ intervals of ZDT3's Pareto-optimal pieces.
const ZDT3_PIECES: [(f64, f64); 5] = [
    (0.0, 0.083_001_534_9),
    (0.182_228_780, 0.257_762_363_4),
    (0.409_313_674_8, 0.453_882_104_1),
    (0.618_396_794_4, 0.652_511_703_8),
    (0.823_331_798_3, 0.851_832_865_4),
];

/// BNH's objectives.
fn bnh_objectives(x1: f64, x2: f64) -> [f64; 2] {
    [
        4.0 * x1 * x1 + 4.0 * x2 * x2,
        (x1 - 5.0).powi(2) + (x2 - 5.0).powi(2),
    ]
}

impl Problem for BenchmarkProblem {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    fn objectives(&self) -> usize {
        self.benchmark.objectives()
    }

    /// ```text
    /// ZDT:   f₁ = x₁, g = 1 + 9 Σᵢ₌₂ⁿ xᵢ / (n − 1), f₂ = g h(f₁/g)
    ///        h = 1 − √r (ZDT1), 1 − r² (ZDT2), 1 − √r − r sin(10π x₁) (ZDT3)
    /// DTLZ2: g = Σᵢ₌₃ⁿ (xᵢ − ½)², f = (1 + g)(c₁c₂, c₁s₂, s₁), cᵢ = cos(xᵢπ/2), sᵢ = sin(xᵢπ/2)
    /// BNH:   f = (4x₁² + 4x₂², (x₁ − 5)² + (x₂ − 5)²),
    ///        (x₁ − 5)² + x₂² ≤ 25, (x₁ − 8)² + (x₂ + 3)² ≥ 7.7
    /// ```
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let n = x.len() as f64;
        match self.benchmark {
            Benchmark::Zdt1 | Benchmark::Zdt2 | Benchmark::Zdt3 => {
                let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (n - 1.0);
                let r = x[0] / g;
                let h = match self.benchmark {
                    Benchmark::Zdt1 => 1.0 - r.sqrt(),
                    Benchmark::Zdt2 => 1.0 - r * r,
                    _ => 1.0 - r.sqrt() - r * (10.0 * PI * x[0]).sin(),
                };
                Evaluation::feasible(vec![x[0], g * h])
            }
            Benchmark::Dtlz2 => {
                let g: f64 = x[2..].iter().map(|v| (v - 0.5).powi(2)).sum();
                let (a, b) = (x[0] * PI / 2.0, x[1] * PI / 2.0);
                let r = 1.0 + g;
                Evaluation::feasible(vec![
                    r * a.cos() * b.cos(),
                    r * a.cos() * b.sin(),
                    r * a.sin(),
                ])
            }
            Benchmark::Bnh => {
                let (x1, x2) = (x[0], x[1]);
                let c1 = (x1 - 5.0).powi(2) + x2 * x2 - 25.0;
                let c2 = 7.7 - (x1 - 8.0).powi(2) - (x2 + 3.0).powi(2);
                Evaluation {
                    objectives: bnh_objectives(x1, x2).to_vec(),
                    violation: c1.max(0.0) + c2.max(0.0),
                }
            }
        }
    }
}
