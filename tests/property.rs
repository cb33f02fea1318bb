//! Property tests with a fixed seed: randomly perturbed presets (every point moved up to ±20 mm
//! in each axis) either solve with the invariants holding or return a documented error, and
//! never panic, never write NaN.

mod common;

use common::{Rng, max_constraint_error, presets};
use hardpoint::io::write_sweep_csv;
use hardpoint::kinematics::{
    AxleModel, AxlePosition, Motion, SolveError, SolveOptions, SweepError, SweepRange, SweepSpec,
    TravelReference,
};

const CASES_PER_AXLE: usize = 24;

#[test]
fn perturbed_presets_solve_with_invariants_or_fail_with_a_documented_error() {
    let mut rng = Rng(0x4841_5244_504F_494E); // "HARDPOIN"
    let options = SolveOptions::default();
    let mut solved_steps = 0usize;
    let mut failures = 0usize;
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            if design.axle(position).is_none() {
                continue;
            }
            for case in 0..CASES_PER_AXLE {
                let perturbed = rng.perturbed(&design, position, 0.020);
                let axle = perturbed.axle(position).expect("axle").clone();
                let model = match AxleModel::from_design(&perturbed, position, &axle) {
                    Ok(model) => model,
                    Err(e) => {
                        // Perturbing by ±20 mm cannot make a link shorter than 1 mm from the
                        // shipped lengths, nor a point vanish: building must succeed.
                        panic!("{name} case {case}: the perturbed axle does not build: {e}");
                    }
                };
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
                            assert!(matches!(error, SolveError::Singular { .. }), "{error}");
                            continue;
                        }
                        Err(e) => panic!("{name} case {case}: unexpected {e}"),
                    };
                    for s in &sweep.steps {
                        for (corner, state) in [
                            (model.left(), &s.state.left),
                            (model.right(), &s.state.right),
                        ] {
                            let err = max_constraint_error(corner, state);
                            assert!(
                                err < 1e-12,
                                "{name} case {case} {motion:?} at {}: {err:e} m",
                                s.input
                            );
                        }
                        if motion == Motion::Bump {
                            let z0 = model.left().wheel_center().z;
                            let dz = s.metrics.left.wheel_center.z - z0;
                            assert!((dz - s.input).abs() < 1e-12, "travel drive holds");
                        }
                        solved_steps += 1;
                    }
                    for f in &sweep.failures {
                        failures += 1;
                        let known = (0..6).any(|row| {
                            f.error.constraint() == Some(&model.left().row_constraint(row))
                        });
                        assert!(
                            known,
                            "{name} case {case}: failure names no constraint: {f}"
                        );
                        assert!(f.to_string().contains("locks at"), "{f}");
                    }
                    let csv = write_sweep_csv(&sweep, model.static_track());
                    for line in csv.lines().skip(1) {
                        let fields: Vec<&str> = line.split(',').collect();
                        for field in &fields[..fields.len() - 1] {
                            let finite =
                                field.is_empty() || field.parse::<f64>().is_ok_and(f64::is_finite);
                            assert!(finite, "{name} case {case}: `{field}` in CSV");
                        }
                    }
                }
            }
        }
    }
    eprintln!("{solved_steps} steps solved, {failures} documented failures");
    assert!(
        solved_steps > 10_000,
        "the property test exercised the solver ({solved_steps} steps, {failures} failures)"
    );
}
