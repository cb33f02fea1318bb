//! Studies: NSGA-II on ZDT1 (100 individuals × 250 generations, the optimiser alone); the
//! spring-rate study (100 × 100, each evaluation the hatchback's handling model with its K&C
//! rig); the live gradients of every design-position metric for one point, and with the RMS of
//! a bump-steer curve. Few samples: each run of the study is seconds long.

use std::hint::black_box;
use std::ops::ControlFlow;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use hardpoint::analysis::{Analysis, AnalysisSettings};
use hardpoint::gradients::point_gradients;
use hardpoint::io::presets::preset;
use hardpoint::io::study_file::read_study;
use hardpoint::kinematics::{AxlePosition, Motion, PointId};
use hardpoint::metric::MetricId;
use hardpoint::study::StudyProblem;
use hardpoint::study::benchmarks::Benchmark;
use hardpoint::study::nsga2::{Options, optimise};

/// Whether this run measures (`cargo bench` passes `--bench`) rather than tests.
fn benchmarking() -> bool {
    std::env::args().any(|a| a == "--bench")
}

fn nsga2(c: &mut Criterion) {
    let mut group = c.benchmark_group("nsga2");
    group.sample_size(10);
    let options = |population, generations| Options {
        population,
        generations,
        ..Options::default()
    };
    group.bench_function("zdt1_100x250", |b| {
        b.iter(|| {
            optimise(&Benchmark::Zdt1.problem(), &options(100, 250), |_| {
                ControlFlow::Continue(())
            })
        })
    });
    let study = read_study(Path::new("presets/studies/spring_rates.toml")).expect("study");
    // `cargo test --all-targets` runs each benchmark once, unoptimised, as a smoke test: there
    // the study runs 10 × 3 (the full 100 × 100 takes minutes without optimisation).
    let (population, generations) = if benchmarking() { (100, 100) } else { (10, 3) };
    group.bench_function("spring_rate_study_100x100/hatchback", |b| {
        b.iter(|| {
            optimise(
                &StudyProblem::new(&study),
                &options(population, generations),
                |_| ControlFlow::Continue(()),
            )
        })
    });
    group.finish();
}

fn gradients(c: &mut Criterion) {
    let design = preset("saloon").expect("preset").expect("parses");
    let settings = AnalysisSettings::default();
    let analysis = Analysis::compute(&design, &settings);
    let bump_steer = [(MetricId::BumpSteer, Motion::Bump)];
    for (name, curves) in [
        ("gradients/every_metric/saloon_tierod_inner", &[][..]),
        (
            "gradients/every_metric_and_bump_steer_rms_81/saloon_tierod_inner",
            &bump_steer[..],
        ),
    ] {
        c.bench_function(name, |b| {
            b.iter(|| {
                point_gradients(
                    black_box(&design),
                    &analysis,
                    &settings,
                    AxlePosition::Front,
                    PointId::TierodInner,
                    curves,
                )
            })
        });
    }
}

criterion_group!(benches, nsga2, gradients);
criterion_main!(benches);
