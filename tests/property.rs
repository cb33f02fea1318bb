//! Property tests (proptest, a fixed seed, nothing persisted): randomly perturbed presets
//! (every point moved up to ±20 mm in each axis) either solve with the invariants holding or
//! return a documented error, and never panic, never write NaN. A failure is shrunk to the
//! smallest perturbation that still fails.

mod common;

use common::{max_constraint_error, presets};
use glam::DVec3;
use hardpoint::io::write_sweep_csv;
use hardpoint::kinematics::{
    AxleModel, AxlePosition, Design, Motion, SolveError, SolveOptions, SweepError, SweepRange,
    SweepSpec, TravelReference,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};

const CASES_PER_AXLE: u32 = 24;
const AMPLITUDE_M: f64 = 0.020;

/// `design` with the axle's hardpoints moved by `offsets` (three a point, in [−1, 1), scaled by
/// [`AMPLITUDE_M`]).
fn perturbed(design: &Design, position: AxlePosition, offsets: &[f64]) -> Design {
    let mut perturbed = design.clone();
    let axle = match position {
        AxlePosition::Front => perturbed.front.as_mut(),
        AxlePosition::Rear => perturbed.rear.as_mut(),
    }
    .expect("axle");
    for (point, d) in axle.hardpoints.values_mut().zip(offsets.chunks_exact(3)) {
        *point += DVec3::new(d[0], d[1], d[2]) * AMPLITUDE_M;
    }
    perturbed
}

/// Steps solved and documented failures met over every case (the runner takes a `Fn`).
#[derive(Default)]
struct Tally {
    solved_steps: std::cell::Cell<usize>,
    failures: std::cell::Cell<usize>,
}

/// The properties of one perturbed axle.
fn check_axle(
    name: &str,
    design: &Design,
    position: AxlePosition,
    tally: &Tally,
) -> Result<(), TestCaseError> {
    let options = SolveOptions::default();
    let axle = design.axle(position).expect("axle").clone();
    // Perturbing by ±20 mm cannot make a link shorter than 1 mm from the shipped lengths, nor
    // a point vanish: building must succeed.
    let model = AxleModel::from_design(design, position, &axle).map_err(|e| {
        TestCaseError::fail(format!("{name}: the perturbed axle does not build: {e}"))
    })?;
    for (motion, from, to, step) in [
        (Motion::Bump, -0.08, 0.08, 0.002),
        (
            Motion::Roll,
            -3f64.to_radians(),
            3f64.to_radians(),
            0.25f64.to_radians(),
        ),
        (Motion::Steer, -0.04, 0.04, 0.002),
    ] {
        let spec = SweepSpec {
            motion,
            range: SweepRange { from, to, step },
            reference: TravelReference::WheelCentre,
        };
        let sweep = match model.sweep(&spec, &options) {
            Ok(s) => s,
            Err(SweepError::Design { error, .. }) => {
                prop_assert!(matches!(error, SolveError::Singular { .. }), "{}", error);
                continue;
            }
            Err(e) => return Err(TestCaseError::fail(format!("{name}: unexpected {e}"))),
        };
        for s in &sweep.steps {
            for (corner, state) in [
                (model.left(), &s.state.left),
                (model.right(), &s.state.right),
            ] {
                let err = max_constraint_error(corner, state);
                prop_assert!(err < 1e-12, "{name} {motion:?} at {}: {err:e} m", s.input);
            }
            if motion == Motion::Bump {
                let z0 = model.left().wheel_center().z;
                let dz = s.metrics.left.wheel_center.z - z0;
                prop_assert!((dz - s.input).abs() < 1e-12, "travel drive holds");
            }
            tally.solved_steps.set(tally.solved_steps.get() + 1);
        }
        for f in &sweep.failures {
            tally.failures.set(tally.failures.get() + 1);
            let known =
                (0..6).any(|row| f.error.constraint() == Some(&model.left().row_constraint(row)));
            prop_assert!(known, "{name}: failure names no constraint: {f}");
            prop_assert!(f.to_string().contains("locks at"), "{f}");
        }
        let csv = write_sweep_csv(&sweep, model.static_track());
        for line in csv.lines().skip(1) {
            let fields: Vec<&str> = line.split(',').collect();
            for field in &fields[..fields.len() - 1] {
                let finite = field.is_empty() || field.parse::<f64>().is_ok_and(f64::is_finite);
                prop_assert!(finite, "{name}: `{field}` in CSV");
            }
        }
    }
    Ok(())
}

#[test]
fn perturbed_presets_solve_with_invariants_or_fail_with_a_documented_error() {
    let tally = Tally::default();
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            let Some(axle) = design.axle(position) else {
                continue;
            };
            let config = Config {
                cases: CASES_PER_AXLE,
                rng_seed: RngSeed::Fixed(0x4841_5244_504F_494E), // "HARDPOIN"
                failure_persistence: None,
                ..Config::default()
            };
            let offsets = prop::collection::vec(-1.0f64..1.0, 3 * axle.hardpoints.len());
            let outcome = TestRunner::new(config).run(&offsets, |offsets| {
                check_axle(
                    name,
                    &perturbed(&design, position, &offsets),
                    position,
                    &tally,
                )
            });
            if let Err(e) = outcome {
                panic!("{name} {position:?}: {e}");
            }
        }
    }
    let (solved_steps, failures) = (tally.solved_steps.get(), tally.failures.get());
    eprintln!("{solved_steps} steps solved, {failures} documented failures");
    assert!(
        solved_steps > 10_000,
        "the property test exercised the solver ({solved_steps} steps, {failures} failures)"
    );
}
