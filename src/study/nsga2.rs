//! NSGA-II as Deb, Pratap, Agarwal & Meyarivan define it ("A fast and elitist multiobjective
//! genetic algorithm: NSGA-II", IEEE TEC 6(2), 2002): fast non-dominated sorting, crowding
//! distance, binary tournament on (rank, crowding), simulated binary crossover and polynomial
//! mutation with bounds (the operators of Deb's reference C code, revision 1.1.6), elitist
//! (μ + λ) survival. Constraints and designs that fail to evaluate by constrained domination
//! (Deb 2000, "An efficient constraint handling method for genetic algorithms"): a feasible
//! solution dominates an infeasible one, of two infeasible ones the smaller total violation
//! dominates. Every objective is minimised.
//!
//! Pure: the caller gives the problem. Evaluations of a generation run in parallel (rayon) and
//! draw no random numbers, so one seed gives the same front whatever the number of threads.

use std::ops::ControlFlow;

use rayon::prelude::*;

use super::rng::Rng;

/// What one evaluation gives: objective values (minimised) and the total constraint violation
/// (0 = feasible; `f64::INFINITY` for a design that could not be evaluated at all).
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    pub objectives: Vec<f64>,
    pub violation: f64,
}

impl Evaluation {
    /// A feasible evaluation.
    pub fn feasible(objectives: Vec<f64>) -> Evaluation {
        Evaluation {
            objectives,
            violation: 0.0,
        }
    }

    /// Whether every constraint holds.
    pub fn is_feasible(&self) -> bool {
        self.violation == 0.0
    }
}

/// A problem: box bounds on its variables, a number of objectives, an evaluation.
pub trait Problem: Sync {
    /// The bounds `(lower, upper)` of each variable.
    fn bounds(&self) -> &[(f64, f64)];
    /// How many objectives an evaluation gives.
    fn objectives(&self) -> usize;
    /// Evaluates one point (inside the bounds).
    fn evaluate(&self, x: &[f64]) -> Evaluation;
}

/// The largest population run. The fast non-dominated sort (Deb 2002) is O(M N²) in time and
/// keeps each individual's dominated set, O(N²) in memory: at 10 000 a generation took 6.5 s
/// and 423 MB, so the command line, the Study window and [`optimise`] stop at 5000 (a generation
/// then about a quarter of that; studies use 40 to 500).
pub const MAX_POPULATION: usize = 5000;

/// The optimiser's settings. `Default` is Deb et al.'s: crossover probability 0.9, η_c = 20,
/// mutation probability 1/n per variable, η_m = 20.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Individuals per generation (rounded up to even).
    pub population: usize,
    pub generations: usize,
    pub seed: u64,
    pub crossover_probability: f64,
    /// SBX distribution index η_c.
    pub crossover_eta: f64,
    /// Per-variable mutation probability; `None` = 1 / number of variables.
    pub mutation_probability: Option<f64>,
    /// Polynomial-mutation distribution index η_m.
    pub mutation_eta: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            population: 100,
            generations: 200,
            seed: 1,
            crossover_probability: 0.9,
            crossover_eta: 20.0,
            mutation_probability: None,
            mutation_eta: 20.0,
        }
    }
}

/// One member of a population.
#[derive(Clone, Debug, PartialEq)]
pub struct Individual {
    pub x: Vec<f64>,
    pub evaluation: Evaluation,
    /// Its non-domination rank (0 = the first front).
    pub rank: usize,
    /// Its crowding distance within its front (∞ at the front's ends).
    pub crowding: f64,
}

/// A population after a generation, for progress and for the caller to keep.
#[derive(Clone, Debug)]
pub struct Generation {
    /// 0 for the initial population.
    pub index: usize,
    pub population: Vec<Individual>,
    /// Evaluations made so far.
    pub evaluations: usize,
}

impl Generation {
    /// The feasible members of the first front.
    pub fn front(&self) -> impl Iterator<Item = &Individual> {
        self.population
            .iter()
            .filter(|i| i.rank == 0 && i.evaluation.is_feasible())
    }
}

/// Runs NSGA-II. `progress` sees every generation (the initial one included) and may stop the
/// run by returning `ControlFlow::Break`; the last generation is returned either way.
pub fn optimise<P: Problem + ?Sized>(
    problem: &P,
    options: &Options,
    mut progress: impl FnMut(&Generation) -> ControlFlow<()>,
) -> Generation {
    let bounds = problem.bounds();
    let n = bounds.len();
    let size = options.population.clamp(4, MAX_POPULATION).div_ceil(2) * 2;
    let mutation_probability = options
        .mutation_probability
        .unwrap_or(1.0 / n.max(1) as f64);
    let mut rng = Rng::new(options.seed);
    let initial: Vec<Vec<f64>> = (0..size)
        .map(|_| {
            bounds
                .iter()
                .map(|&(lo, hi)| lo + rng.uniform() * (hi - lo))
                .collect()
        })
        .collect();
    let mut population = evaluate_all(problem, initial);
    assign_ranks_and_crowding(&mut population);
    let mut generation = Generation {
        index: 0,
        population,
        evaluations: size,
    };
    if progress(&generation).is_break() {
        return generation;
    }
    for index in 1..=options.generations {
        let parents = &generation.population;
        let winners = tournament_winners(parents, &mut rng);
        let mut children = Vec::with_capacity(size);
        for pair in winners.chunks_exact(2) {
            let (a, b) = (&parents[pair[0]].x, &parents[pair[1]].x);
            let (mut c, mut d) = if rng.uniform() <= options.crossover_probability {
                sbx(a, b, bounds, options.crossover_eta, &mut rng)
            } else {
                (a.clone(), b.clone())
            };
            for child in [&mut c, &mut d] {
                mutate(
                    child,
                    bounds,
                    mutation_probability,
                    options.mutation_eta,
                    &mut rng,
                );
            }
            children.push(c);
            children.push(d);
        }
        let mut union = std::mem::take(&mut generation.population);
        union.extend(evaluate_all(problem, children));
        generation = Generation {
            index,
            population: survivors(union, size),
            evaluations: generation.evaluations + size,
        };
        if progress(&generation).is_break() {
            break;
        }
    }
    generation
}

/// Evaluates points in parallel, in order.
fn evaluate_all<P: Problem + ?Sized>(problem: &P, points: Vec<Vec<f64>>) -> Vec<Individual> {
    points
        .into_par_iter()
        .map(|x| {
            let evaluation = problem.evaluate(&x);
            Individual {
                x,
                evaluation,
                rank: 0,
                crowding: 0.0,
            }
        })
        .collect()
}

/// Constrained domination (Deb 2000): `a` dominates `b`.
pub fn dominates(a: &Evaluation, b: &Evaluation) -> bool {
    match (a.is_feasible(), b.is_feasible()) {
        (true, false) => true,
        (false, true) => false,
        (false, false) => a.violation < b.violation,
        (true, true) => {
            let mut better = false;
            for (x, y) in a.objectives.iter().zip(&b.objectives) {
                if x > y {
                    return false;
                }
                better |= x < y;
            }
            better
        }
    }
}

/// Fast non-dominated sort (Deb et al. 2002, §III-A): the fronts, as indices, best first.
pub fn non_dominated_fronts(evaluations: &[&Evaluation]) -> Vec<Vec<usize>> {
    let n = evaluations.len();
    let mut dominated_by = vec![0usize; n];
    let mut dominating: Vec<Vec<usize>> = vec![Vec::new(); n];
    for p in 0..n {
        for q in p + 1..n {
            if dominates(evaluations[p], evaluations[q]) {
                dominating[p].push(q);
                dominated_by[q] += 1;
            } else if dominates(evaluations[q], evaluations[p]) {
                dominating[q].push(p);
                dominated_by[p] += 1;
            }
        }
    }
    let mut fronts = Vec::new();
    let mut current: Vec<usize> = (0..n).filter(|&p| dominated_by[p] == 0).collect();
    while !current.is_empty() {
        let mut next = Vec::new();
        for &p in &current {
            for &q in &dominating[p] {
                dominated_by[q] -= 1;
                if dominated_by[q] == 0 {
                    next.push(q);
                }
            }
        }
        next.sort_unstable();
        fronts.push(std::mem::replace(&mut current, next));
    }
    fronts
}

/// Crowding distance of each member of one front (Deb et al. 2002, §III-B): per objective, the
/// two ends get ∞ and the others the normalised gap between their neighbours, summed. A member
/// with a non-finite objective (an infeasible design that could not be evaluated) gets 0.
pub fn crowding_distances(front: &[&Evaluation]) -> Vec<f64> {
    let n = front.len();
    let mut distance = vec![0.0; n];
    if n == 0 {
        return distance;
    }
    let objectives = front[0].objectives.len();
    let finite: Vec<usize> = (0..n)
        .filter(|&i| front[i].objectives.iter().all(|v| v.is_finite()))
        .collect();
    for m in 0..objectives {
        let mut order = finite.clone();
        order.sort_by(|&a, &b| front[a].objectives[m].total_cmp(&front[b].objectives[m]));
        let (Some(&first), Some(&last)) = (order.first(), order.last()) else {
            continue;
        };
        let span = front[last].objectives[m] - front[first].objectives[m];
        distance[first] = f64::INFINITY;
        distance[last] = f64::INFINITY;
        if span <= 0.0 {
            continue;
        }
        for w in order.windows(3) {
            distance[w[1]] += (front[w[2]].objectives[m] - front[w[0]].objectives[m]) / span;
        }
    }
    distance
}

/// Ranks and crowding distances of a whole population.
fn assign_ranks_and_crowding(population: &mut [Individual]) {
    let evaluations: Vec<&Evaluation> = population.iter().map(|i| &i.evaluation).collect();
    let fronts = non_dominated_fronts(&evaluations);
    let mut ranks = vec![(0, 0.0); population.len()];
    for (rank, front) in fronts.iter().enumerate() {
        let members: Vec<&Evaluation> = front.iter().map(|&i| evaluations[i]).collect();
        for (&i, d) in front.iter().zip(crowding_distances(&members)) {
            ranks[i] = (rank, d);
        }
    }
    for (individual, (rank, crowding)) in population.iter_mut().zip(ranks) {
        individual.rank = rank;
        individual.crowding = crowding;
    }
}

/// Elitist survival: whole fronts while they fit, then the least crowded of the next.
fn survivors(mut union: Vec<Individual>, size: usize) -> Vec<Individual> {
    assign_ranks_and_crowding(&mut union);
    let mut order: Vec<usize> = (0..union.len()).collect();
    // Rank ascending, crowding descending; the index breaks ties so the order is total.
    order.sort_by(|&a, &b| {
        union[a]
            .rank
            .cmp(&union[b].rank)
            .then(union[b].crowding.total_cmp(&union[a].crowding))
            .then(a.cmp(&b))
    });
    order.truncate(size);
    order.sort_unstable();
    let mut keep = vec![false; union.len()];
    for i in order {
        keep[i] = true;
    }
    let mut index = 0;
    union.retain(|_| {
        index += 1;
        keep[index - 1]
    });
    union
}

/// Binary tournaments as Deb's reference code holds them: the population is shuffled twice and
/// neighbours in each shuffle compete, so every member enters exactly two tournaments. The
/// winner has the lower rank, then the larger crowding distance (the crowded-comparison
/// operator ≺_n), a coin deciding a tie. One winner per member: the parents, paired in order.
fn tournament_winners(population: &[Individual], rng: &mut Rng) -> Vec<usize> {
    let n = population.len();
    let mut winners = Vec::with_capacity(n);
    for _ in 0..2 {
        let order = rng.permutation(n);
        for pair in order.chunks_exact(2) {
            let (a, b) = (pair[0], pair[1]);
            let (pa, pb) = (&population[a], &population[b]);
            let a_wins = match pa.rank.cmp(&pb.rank) {
                std::cmp::Ordering::Less => true,
                std::cmp::Ordering::Greater => false,
                std::cmp::Ordering::Equal => match pa.crowding.total_cmp(&pb.crowding) {
                    std::cmp::Ordering::Greater => true,
                    std::cmp::Ordering::Less => false,
                    std::cmp::Ordering::Equal => rng.uniform() < 0.5,
                },
            };
            winners.push(if a_wins { a } else { b });
        }
    }
    winners
}

/// Simulated binary crossover with bounds (Deb & Agrawal 1995; Deb's NSGA-II code): each
/// variable crosses with probability ½, the spread factor β_q drawn so the children stay in
/// the bounds:
///
/// ```text
/// β = 1 + 2 (y₁ − l) / (y₂ − y₁),  α = 2 − β^−(η+1)
/// β_q = (u α)^(1/(η+1))               u ≤ 1/α
///       (1 / (2 − u α))^(1/(η+1))     otherwise
/// c₁ = ½ (y₁ + y₂ − β_q (y₂ − y₁))    (c₂ likewise from the upper bound)
/// ```
fn sbx(
    a: &[f64],
    b: &[f64],
    bounds: &[(f64, f64)],
    eta: f64,
    rng: &mut Rng,
) -> (Vec<f64>, Vec<f64>) {
    let mut c = a.to_vec();
    let mut d = b.to_vec();
    for (i, &(lo, hi)) in bounds.iter().enumerate() {
        if rng.uniform() > 0.5 || (a[i] - b[i]).abs() <= 1e-14 {
            continue;
        }
        let (y1, y2) = (a[i].min(b[i]), a[i].max(b[i]));
        let spread = |beta: f64, u: f64| {
            let alpha = 2.0 - beta.powf(-(eta + 1.0));
            if u <= 1.0 / alpha {
                (u * alpha).powf(1.0 / (eta + 1.0))
            } else {
                (1.0 / (2.0 - u * alpha)).powf(1.0 / (eta + 1.0))
            }
        };
        let u = rng.uniform();
        let beta_q = spread(1.0 + 2.0 * (y1 - lo) / (y2 - y1), u);
        let c1 = (0.5 * (y1 + y2 - beta_q * (y2 - y1))).clamp(lo, hi);
        let beta_q = spread(1.0 + 2.0 * (hi - y2) / (y2 - y1), u);
        let c2 = (0.5 * (y1 + y2 + beta_q * (y2 - y1))).clamp(lo, hi);
        if rng.uniform() <= 0.5 {
            c[i] = c2;
            d[i] = c1;
        } else {
            c[i] = c1;
            d[i] = c2;
        }
    }
    (c, d)
}

/// Polynomial mutation with bounds (Deb & Goyal 1996; Deb's NSGA-II code): with δ₁, δ₂ the
/// distances to the bounds as fractions of the range,
///
/// ```text
/// δ_q = (2u + (1 − 2u)(1 − δ₁)^(η+1))^(1/(η+1)) − 1            u ≤ ½
///       1 − (2(1 − u) + 2(u − ½)(1 − δ₂)^(η+1))^(1/(η+1))      otherwise
/// y ← y + δ_q (upper − lower)
/// ```
fn mutate(x: &mut [f64], bounds: &[(f64, f64)], probability: f64, eta: f64, rng: &mut Rng) {
    for (y, &(lo, hi)) in x.iter_mut().zip(bounds) {
        if rng.uniform() > probability || hi <= lo {
            continue;
        }
        let range = hi - lo;
        let (d1, d2) = ((*y - lo) / range, (hi - *y) / range);
        let u = rng.uniform();
        let power = 1.0 / (eta + 1.0);
        let delta = if u <= 0.5 {
            (2.0 * u + (1.0 - 2.0 * u) * (1.0 - d1).powf(eta + 1.0)).powf(power) - 1.0
        } else {
            1.0 - (2.0 * (1.0 - u) + 2.0 * (u - 0.5) * (1.0 - d2).powf(eta + 1.0)).powf(power)
        };
        *y = (*y + delta * range).clamp(lo, hi);
    }
}
