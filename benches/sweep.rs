//! A 161-step bump sweep (−80 to +80 mm, 1 mm steps) of a whole axle, both corners, with every
//! metric, for each topology; plus the roll and steer sweeps of the default design.
//! `cargo bench` prints the time per sweep; divide by 161 for the time per step. Also: one app
//! update, and writing a 1601-row sweep CSV.

use criterion::{Criterion, criterion_group, criterion_main};
use hardpoint::io::presets::preset;
use hardpoint::kinematics::{
    AxleModel, AxlePosition, Motion, SolveOptions, SweepRange, SweepSpec, TravelReference,
};
use std::hint::black_box;

fn model(name: &str, position: AxlePosition) -> AxleModel {
    let design = preset(name).expect("preset exists").expect("preset parses");
    let axle = design.axle(position).expect("axle");
    AxleModel::from_design(&design, position, axle).expect("builds")
}

fn spec(motion: Motion, from: f64, to: f64, step: f64) -> SweepSpec {
    SweepSpec {
        motion,
        range: SweepRange { from, to, step },
        reference: TravelReference::WheelCentre,
    }
}

fn sweeps(c: &mut Criterion) {
    let options = SolveOptions::default();
    let bump = spec(Motion::Bump, -0.08, 0.08, 0.001);
    for (label, name, position) in [
        ("bump_161/double_wishbone", "saloon", AxlePosition::Front),
        ("bump_161/macpherson", "hatchback", AxlePosition::Front),
        ("bump_161/five_link", "hatchback", AxlePosition::Rear),
        // Pushrod, rocker, U-bar and heave spring on top of the double wishbone.
        (
            "bump_161/double_wishbone_pushrod",
            "formula_student",
            AxlePosition::Front,
        ),
    ] {
        let axle = model(name, position);
        c.bench_function(label, |b| {
            b.iter(|| axle.sweep(black_box(&bump), &options).expect("sweeps"))
        });
    }
    let axle = model("saloon", AxlePosition::Front);
    let roll = spec(
        Motion::Roll,
        -3f64.to_radians(),
        3f64.to_radians(),
        0.1f64.to_radians(),
    );
    c.bench_function("roll_61/double_wishbone", |b| {
        b.iter(|| axle.sweep(black_box(&roll), &options).expect("sweeps"))
    });
    let steer = spec(Motion::Steer, -0.04, 0.04, 0.001);
    c.bench_function("steer_81/double_wishbone", |b| {
        b.iter(|| axle.sweep(black_box(&steer), &options).expect("sweeps"))
    });
}

/// One full update of the app: both axles, bump + roll + steer sweeps, every metric, the pose.
fn full_update(c: &mut Criterion) {
    use hardpoint::analysis::{Analysis, AnalysisSettings};
    let settings = AnalysisSettings::default();
    for name in ["saloon", "hatchback", "formula_student"] {
        let design = preset(name).expect("preset exists").expect("preset parses");
        c.bench_function(&format!("full_update/{name}"), |b| {
            b.iter(|| Analysis::compute(black_box(&design), &settings))
        });
    }
}

/// What the engineer takes away: the workbook and the design report (its views, which need a
/// GPU, left out) of the default design, from its analysis.
fn exports(c: &mut Criterion) {
    use hardpoint::analysis::{Analysis, AnalysisSettings};
    use hardpoint::io::convention::Convention;
    use hardpoint::io::report::{ReportInput, write_report};
    let design = preset("saloon")
        .expect("preset exists")
        .expect("preset parses");
    let analysis = Analysis::compute(&design, &AnalysisSettings::default());
    let text = hardpoint::io::write_design(&design);
    c.bench_function("export/workbook/saloon", |b| {
        b.iter(|| {
            hardpoint::io::workbook::write_workbook(black_box(&design), &analysis, Convention::Iso)
                .expect("writes")
        })
    });
    c.bench_function("export/report_without_views/saloon", |b| {
        b.iter(|| {
            write_report(&ReportInput {
                design: black_box(&design),
                file: None,
                text: &text,
                analysis: &analysis,
                baseline: None,
                views: Vec::new(),
            })
        })
    });
}

/// Writing the sweep CSV: 1601 rows of every column (bump, 0.1 mm steps), per table.
fn csv(c: &mut Criterion) {
    let axle = model("saloon", AxlePosition::Front);
    let sweep = axle
        .sweep(
            &spec(Motion::Bump, -0.08, 0.08, 0.0001),
            &SolveOptions::default(),
        )
        .expect("sweeps");
    let track = axle.static_track();
    c.bench_function("csv_1601_rows/double_wishbone", |b| {
        b.iter(|| hardpoint::io::write_sweep_csv(black_box(&sweep), track))
    });
}

/// The K&C rig: one test of 61 load steps on a double-wishbone axle with 8 arm bushings and a
/// 4-mount subframe (saloon_subframe front), the whole suite (6 tests, both axles), and the
/// gradient table.
fn kc(c: &mut Criterion) {
    use hardpoint::compliance::{KcAxle, KcTest, gradients};
    let design = preset("saloon_subframe")
        .expect("preset exists")
        .expect("preset parses");
    let front = KcAxle::from_design(&design, AxlePosition::Front).expect("rig");
    c.bench_function("kc/lateral_61/saloon_subframe_front", |b| {
        b.iter(|| front.run(KcTest::Lateral, &KcTest::Lateral.default_range()))
    });
    let rear = KcAxle::from_design(&design, AxlePosition::Rear).expect("rig");
    c.bench_function("kc/suite_6_tests_both_axles/saloon_subframe", |b| {
        b.iter(|| {
            for axle in [&front, &rear] {
                for test in KcTest::ALL {
                    black_box(axle.run(test, &test.default_range()).expect("runs"));
                }
            }
        })
    });
    c.bench_function("kc/gradients/saloon_subframe_front", |b| {
        b.iter(|| gradients(black_box(&design), AxlePosition::Front))
    });
    // Rockers on hinges, pushrods, the heave spring; springs settled by their free lengths.
    let fs = preset("formula_student")
        .expect("preset exists")
        .expect("preset parses");
    c.bench_function("kc/build_and_vertical_61/formula_student_front", |b| {
        b.iter(|| {
            let rig = KcAxle::from_design(black_box(&fs), AxlePosition::Front).expect("rig");
            rig.run(KcTest::Vertical, &KcTest::Vertical.default_range())
                .expect("runs")
        })
    });
}

/// A 61-row test schedule (travel with rack, paired by index), and building an axle model with
/// and without set-up adjustments built in (what every edit of the design costs).
fn schedules_and_setup(c: &mut Criterion) {
    use hardpoint::kinematics::AxleInputs;
    let options = SolveOptions::default();
    let axle = model("saloon", AxlePosition::Front);
    let rows: Vec<AxleInputs> = (-30..=30)
        .map(|k| AxleInputs {
            travel: f64::from(k) * 1e-3,
            roll: 0.0,
            rack: -0.5 * f64::from(k) * 1e-3,
        })
        .collect();
    c.bench_function("schedule_61/double_wishbone_travel_with_rack", |b| {
        b.iter(|| {
            axle.sweep_schedule(black_box(&rows), TravelReference::WheelCentre, &options)
                .expect("runs")
        })
    });
    let design = preset("formula_student")
        .expect("preset exists")
        .expect("preset parses");
    let as_drawn = design.front.clone().expect("front");
    let mut set_up = as_drawn.clone();
    set_up.setup.tie_rod = 0.0005;
    set_up.setup.camber_shim = 0.002;
    set_up.setup.pushrod = 0.0015;
    for (label, axle) in [("as_drawn", &as_drawn), ("set_up", &set_up)] {
        c.bench_function(&format!("model_build/formula_student_front_{label}"), |b| {
            b.iter(|| AxleModel::from_design(&design, AxlePosition::Front, black_box(axle)))
        });
    }
}

/// One PAC2002 combined-slip evaluation of a real property file (Chrono's HMMWV tyre).
fn tyre(c: &mut Criterion) {
    let text = std::fs::read_to_string("tests/data/tyre/HMMWV_Pac02Tire.tir").expect("data");
    let tyre = hardpoint::io::tir::parse_tir(&text).expect("reads");
    let state = hardpoint::tyre::SlipState {
        fz: 25000.0,
        slip_angle: 0.07,
        slip_ratio: 0.05,
        inclination: 0.02,
        side: hardpoint::kinematics::Side::Right,
    };
    c.bench_function("tyre/pac2002_combined", |b| {
        b.iter(|| tyre.forces(black_box(&state)))
    });
}

criterion_group!(
    benches,
    sweeps,
    full_update,
    csv,
    kc,
    exports,
    schedules_and_setup,
    tyre
);
criterion_main!(benches);
