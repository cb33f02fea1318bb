//! Studies: NSGA-II against the standard problems' known fronts and brute force, the same
//! front whatever the threads, study files strict and round-tripping, and a study whose answer
//! the kinematics give directly.

use std::ops::ControlFlow;

use hardpoint::analysis::{Analysis, AnalysisSettings};
use hardpoint::io::study_file::{read_study, study_design, write_study};
use hardpoint::kinematics::{AxlePosition, Design, PointId};
use hardpoint::study::benchmarks::Benchmark;
use hardpoint::study::hypervolume::hypervolume;
use hardpoint::study::nsga2::{
    Evaluation, Generation, Options, crowding_distances, dominates, non_dominated_fronts, optimise,
};
use hardpoint::study::rng::Rng;
use hardpoint::study::{Study, StudyProblem, doe};

fn run(benchmark: Benchmark, population: usize, generations: usize, seed: u64) -> Generation {
    let options = Options {
        population,
        generations,
        seed,
        ..Options::default()
    };
    optimise(
        &benchmark.problem(),
        &options,
        |_| ControlFlow::Continue(()),
    )
}

fn front_objectives(g: &Generation) -> Vec<Vec<f64>> {
    g.front().map(|i| i.evaluation.objectives.clone()).collect()
}

#[test]
fn zdt_fronts_reach_the_true_fronts_hypervolume() {
    // pymoo's convention: the true front sampled with as many points as the population.
    for benchmark in [Benchmark::Zdt1, Benchmark::Zdt2, Benchmark::Zdt3] {
        let found = front_objectives(&run(benchmark, 100, 250, 1));
        let reference = [1.1, 1.1];
        let got = hypervolume(&found, &reference).expect("2-D");
        let best = hypervolume(&benchmark.true_front(100), &reference).expect("2-D");
        assert!(
            got >= 0.995 * best,
            "{benchmark:?}: {got} vs {best} ({} points)",
            found.len()
        );
    }
}

#[test]
fn dtlz2_ends_on_the_unit_sphere() {
    // Once every member is non-dominated, crowding alone chooses the survivors, so NSGA-II's
    // distance to a 3-objective front plateaus (mean 0.008 to 0.011 for seeds and lengths
    // tried, the same after 3000 generations): every point within 0.05 of the sphere, on
    // average within 0.02.
    let found = front_objectives(&run(Benchmark::Dtlz2, 100, 250, 1));
    assert!(found.len() >= 90, "{} points", found.len());
    let mut total = 0.0;
    for f in &found {
        let radius = f.iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!((radius - 1.0).abs() <= 0.05, "{f:?}: radius {radius}");
        assert!(f.iter().all(|v| *v >= -1e-12));
        total += (radius - 1.0).abs();
    }
    assert!(
        total / (found.len() as f64) < 0.02,
        "mean distance {}",
        total / found.len() as f64
    );
    // The whole octant is covered: each objective reaches near 1.
    for m in 0..3 {
        assert!(
            found.iter().any(|f| f[m] > 0.9),
            "objective {m} never near 1"
        );
    }
}

#[test]
fn the_constrained_bnh_front_is_found_and_feasible() {
    let last = run(Benchmark::Bnh, 100, 150, 2);
    let found: Vec<_> = last.front().collect();
    assert!(found.len() >= 90);
    // The known front (Deb 2001): x₁ = x₂ on [0, 3], then x₂ = 3 for x₁ in [3, 5]. Each
    // point within 1 % of the objectives' ranges (f₁ to 136, f₂ to 50) of it.
    let truth = Benchmark::Bnh.true_front(20_001);
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for i in &found {
        let (x, f) = (&i.x, &i.evaluation.objectives);
        assert!((x[0] - 5.0).powi(2) + x[1] * x[1] <= 25.0 + 1e-9, "{x:?}");
        assert!(
            (x[0] - 8.0).powi(2) + (x[1] + 3.0).powi(2) >= 7.7 - 1e-9,
            "{x:?}"
        );
        let distance = truth
            .iter()
            .map(|t| (((f[0] - t[0]) / 136.0).powi(2) + ((f[1] - t[1]) / 50.0).powi(2)).sqrt())
            .fold(f64::INFINITY, f64::min);
        assert!(distance < 0.01, "{f:?} is {distance} off the front");
        lo = lo.min(f[0]);
        hi = hi.max(f[0]);
    }
    assert!(lo < 5.0 && hi > 120.0, "spread {lo}..{hi}");
}

/// Random evaluations: objectives on a coarse grid (ties), a quarter infeasible.
fn random_evaluations(rng: &mut Rng, n: usize, m: usize) -> Vec<Evaluation> {
    (0..n)
        .map(|_| Evaluation {
            objectives: (0..m).map(|_| (rng.uniform() * 6.0).floor()).collect(),
            violation: if rng.uniform() < 0.25 {
                (rng.uniform() * 3.0).floor() + 1.0
            } else {
                0.0
            },
        })
        .collect()
}

#[test]
fn non_dominated_sort_agrees_with_peeling_by_brute_force() {
    let mut rng = Rng::new(11);
    for trial in 0..40 {
        let n = 5 + trial * 3;
        let m = 2 + trial % 3;
        let evaluations = random_evaluations(&mut rng, n, m);
        let refs: Vec<&Evaluation> = evaluations.iter().collect();
        let fronts = non_dominated_fronts(&refs);
        // Brute force: the next front is whatever no remaining member dominates.
        let mut remaining: Vec<usize> = (0..n).collect();
        let mut expected = Vec::new();
        while !remaining.is_empty() {
            let front: Vec<usize> = remaining
                .iter()
                .copied()
                .filter(|&p| {
                    !remaining
                        .iter()
                        .any(|&q| dominates(&evaluations[q], &evaluations[p]))
                })
                .collect();
            remaining.retain(|p| !front.contains(p));
            expected.push(front);
        }
        let mut got = fronts.clone();
        for f in &mut got {
            f.sort_unstable();
        }
        assert_eq!(got, expected, "trial {trial}");
    }
}

#[test]
fn crowding_distance_is_the_sum_of_neighbour_gaps() {
    let mut rng = Rng::new(5);
    for trial in 0..30 {
        let n = 3 + trial;
        let front: Vec<Evaluation> = (0..n)
            .map(|_| Evaluation::feasible(vec![rng.uniform(), rng.uniform(), rng.uniform()]))
            .collect();
        let refs: Vec<&Evaluation> = front.iter().collect();
        let got = crowding_distances(&refs);
        for (i, d) in got.iter().enumerate() {
            let mut expected = 0.0;
            for m in 0..3 {
                let v = front[i].objectives[m];
                let all: Vec<f64> = front.iter().map(|e| e.objectives[m]).collect();
                let (lo, hi) = all
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |a, &x| {
                        (a.0.min(x), a.1.max(x))
                    });
                let below = all
                    .iter()
                    .copied()
                    .filter(|&x| x < v)
                    .fold(f64::NEG_INFINITY, f64::max);
                let above = all
                    .iter()
                    .copied()
                    .filter(|&x| x > v)
                    .fold(f64::INFINITY, f64::min);
                if v == lo || v == hi {
                    expected = f64::INFINITY;
                } else {
                    expected += (above - below) / (hi - lo);
                }
            }
            if expected.is_infinite() {
                assert!(d.is_infinite(), "trial {trial}: {d}");
            } else {
                assert!(
                    (d - expected).abs() < 1e-12,
                    "trial {trial}: {d} vs {expected}"
                );
            }
        }
    }
}

fn saloon() -> Design {
    hardpoint::io::presets::preset("saloon")
        .expect("saloon")
        .expect("reads")
}

/// A one-variable study text on the saloon: the tie-rod inner height against bump steer at
/// the design position.
fn tie_rod_study(z: f64) -> String {
    format!(
        r#"
design = "default"

[[variable]]
target = "front.hardpoints.tierod_inner.z"
min_mm = {}
max_mm = {}

[[objective]]
metric = "front.bump_steer_deg_per_mm"
motion = "bump"
range_mm = [0, 0]
reduce = "value_at"
at = 0
goal = "target"
target = 0
"#,
        z - 15.0,
        z + 15.0
    )
}

/// Bump steer (deg/mm) at the design position with the tie rod's inner end at height `z_mm`.
fn bump_steer_at(design: &Design, z_mm: f64) -> f64 {
    let mut d = design.clone();
    let axle = d.axle_mut(AxlePosition::Front).expect("front");
    let mut p = axle.hardpoints.get(PointId::TierodInner).expect("point");
    p.z = z_mm / 1000.0;
    axle.hardpoints.set(PointId::TierodInner, p);
    let settings = AnalysisSettings::default();
    let analysis = Analysis::compute(&d, &settings);
    let step = analysis
        .axle(AxlePosition::Front)
        .expect("solves")
        .bump
        .design_step()
        .expect("design");
    step.metrics.left.bump_steer.to_degrees() / 1000.0
}

#[test]
fn a_one_variable_study_finds_the_tie_rod_height_of_zero_bump_steer() {
    let design = saloon();
    let z0 = design
        .axle(AxlePosition::Front)
        .unwrap()
        .hardpoints
        .get(PointId::TierodInner)
        .unwrap()
        .z
        * 1000.0;
    // The answer by bisection on the kinematics.
    let (mut a, mut b) = (z0 - 15.0, z0 + 15.0);
    let (fa, fb) = (bump_steer_at(&design, a), bump_steer_at(&design, b));
    assert!(
        fa * fb < 0.0,
        "bump steer does not change sign over ±15 mm: {fa}, {fb}"
    );
    for _ in 0..60 {
        let m = 0.5 * (a + b);
        if bump_steer_at(&design, m) * fa > 0.0 {
            a = m;
        } else {
            b = m;
        }
    }
    let root = 0.5 * (a + b);
    let study = study_design(&tie_rod_study(z0))
        .unwrap()
        .study(design)
        .expect("study");
    let options = Options {
        population: 20,
        generations: 40,
        seed: 3,
        ..Options::default()
    };
    let last = optimise(&StudyProblem::new(&study), &options, |_| {
        ControlFlow::Continue(())
    });
    let best = last
        .front()
        .min_by(|p, q| p.evaluation.objectives[0].total_cmp(&q.evaluation.objectives[0]))
        .expect("a front");
    assert!(
        (best.x[0] - root).abs() < 0.05,
        "found {} mm, the root is {root} mm",
        best.x[0]
    );
}

#[test]
fn one_seed_gives_one_front_with_one_thread_or_two() {
    let study =
        read_study(std::path::Path::new("presets/studies/spring_rates.toml")).expect("study");
    let options = Options {
        population: 12,
        generations: 6,
        seed: 9,
        ..Options::default()
    };
    let front = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        pool.install(|| {
            let g = optimise(&StudyProblem::new(&study), &options, |_| {
                ControlFlow::Continue(())
            });
            let zdt = run(Benchmark::Zdt1, 20, 10, 9);
            (g.population, zdt.population)
        })
    };
    assert_eq!(front(1), front(2));
}

#[test]
fn a_doe_of_the_spring_rates_separates_front_from_rear() {
    // The front ride frequency depends on the front spring alone: the rear spring's effect on
    // it is nil, and the front's is its whole share.
    let mut study =
        read_study(std::path::Path::new("presets/studies/spring_rates.toml")).expect("study");
    let text = r#"
design = "default"
[[variable]]
target = "front.spring.rate_n_per_mm"
scale = [0.5, 1.5]
[[variable]]
target = "rear.spring.rate_n_per_mm"
scale = [0.5, 1.5]
[[objective]]
metric = "ride.front.ride_frequency_hz"
"#;
    study = study_design(text)
        .unwrap()
        .study(study.design)
        .expect("study");
    let experiment = study
        .experiment(doe::Method::CentralComposite, 0, 1)
        .expect("plan");
    let table = study.sensitivity(&experiment);
    let s = &table[0];
    assert_eq!(s.ranking[0], 0);
    assert!(s.shares[1] < 1e-9, "{:?}", s.shares);
    // ω ∝ √k: ride frequency over k ∈ [0.5, 1.5] k₀ is concave, so its quadratic term is negative.
    let fit = s.fit.as_ref().expect("fit");
    assert!(fit.quadratic[0] < 0.0 && fit.r_squared > 0.999);
}

#[test]
fn study_files_are_strict_and_name_the_line() {
    let design = saloon();
    let base = tie_rod_study(200.0);
    for (change, line, key, words) in [
        (("min_mm", "min_deg"), 6, "variable[0].min_deg", "unit"),
        (
            (
                "front.hardpoints.tierod_inner.z",
                "front.hardpoints.tierod_inner.w",
            ),
            5,
            "variable[0].target",
            "a coordinate follows",
        ),
        (
            ("front.bump_steer_deg_per_mm", "front.bump_stear_deg_per_mm"),
            10,
            "objective[0].metric",
            "not a sweep column",
        ),
        (
            ("reduce = \"value_at\"", "reduce = \"mean\""),
            13,
            "objective[0].reduce",
            "not a reduction",
        ),
        (
            ("goal = \"target\"", "goal = \"best\""),
            15,
            "objective[0].goal",
            "not a goal",
        ),
        (
            ("motion = \"bump\"", "motion = \"heave\""),
            11,
            "objective[0].motion",
            "not a motion",
        ),
        (
            ("range_mm = [0, 0]", "range_mm = [0, 0]\ncolour = 1"),
            13,
            "objective[0].colour",
            "unknown key",
        ),
        (
            ("min_mm = 185", "min_mm = 230"),
            4,
            "variable[0]",
            "lower to a higher",
        ),
    ] {
        let text = base.replace(change.0, change.1);
        assert_ne!(text, base, "{change:?}");
        let e = study_design(&text)
            .unwrap()
            .study(design.clone())
            .expect_err(change.1);
        assert_eq!(e.key.as_deref(), Some(key), "{change:?}: {e}");
        assert!(e.to_string().contains(words), "{change:?}: {e}");
        assert!(
            e.line.abs_diff(line) <= 1,
            "{change:?}: line {} ({e})",
            e.line
        );
    }
    // A report figure: found, or an error that lists what the report has.
    let report = |metric: &str| {
        format!(
            "design = \"default\"\n[[variable]]\ntarget = \"front.spring.rate_n_per_mm\"\nscale = [0.9, 1.1]\n\n[[objective]]\nmetric = \"{metric}\"\n"
        )
    };
    let read = |text: String| study_design(&text).unwrap().study(design.clone());
    assert!(read(report("kc.front.wheel_rate_n_per_mm")).is_ok());
    assert!(read(report("ride.front.ride_frequency_hz")).is_ok());
    let e = read(report("handling.at_0_5_hz.nothing")).expect_err("no such figure");
    assert!(
        e.to_string().contains("yaw_rate_gain_per_s") && e.line == 7,
        "{e}"
    );
    let e = read(report("kc.front.nothing")).expect_err("no such gradient");
    assert!(e.to_string().contains("compliance_steer_deg_per_kn"), "{e}");
    // Truncations of a good file never panic.
    for cut in 0..base.len() {
        if let Ok(head) = study_design(&base[..cut]) {
            let _ = head.study(design.clone());
        }
    }
}

#[test]
fn studies_round_trip_through_their_files() {
    for entry in std::fs::read_dir("presets/studies").expect("shipped studies") {
        let path = entry.expect("entry").path();
        let study: Study = read_study(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let text = write_study(&study, "default");
        // Read back from the study's own folder: its `[simulation] tyres` is relative to it.
        let again = study_design(&text)
            .unwrap()
            .in_folder(path.parent().expect("a folder"))
            .study(study.design.clone())
            .expect("reads back");
        assert_eq!(again, study, "{}", path.display());
    }
}
