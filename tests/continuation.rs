//! The answer does not depend on the step: sweeps of the same design at steps 0.25, 1, 5 and 25
//! (mm, or degrees of roll) give the same pose wherever their grids meet, and stop at the same
//! lock; a coarse step never carries the solver onto another assembly branch.

mod common;

use common::{Rng, presets, try_sweep};
use hardpoint::kinematics::{AxleModel, AxlePosition, Motion, Sweep, SweepError, TravelReference};

const STEPS: [f64; 4] = [0.25, 1.0, 5.0, 25.0];

/// Perturbed designs per preset axle (6 axles: 204 designs in all).
const CASES_PER_AXLE: usize = 34;

/// Range of each motion (mm, or deg of roll): wide enough that many designs lock inside it.
fn range(motion: Motion) -> (f64, f64) {
    match motion {
        Motion::Bump => (-150.0, 150.0),
        Motion::Roll => (-10.0, 10.0),
        Motion::Steer => (-75.0, 75.0),
    }
}

/// Lock positions (SI) on the negative and positive side, where the sweep stopped.
fn locks(sweep: &Sweep) -> (Option<f64>, Option<f64>) {
    let mut out = (None, None);
    for f in &sweep.failures {
        if f.requested < 0.0 {
            out.0 = Some(f.last_valid);
        } else {
            out.1 = Some(f.last_valid);
        }
    }
    out
}

/// Compares a fine and a coarse sweep of one design and motion; returns a description of the
/// first disagreement.
fn disagreement(fine: &Sweep, coarse: &Sweep) -> Option<String> {
    // The same lock on each side, to well within the 1e-7 location tolerance's reach.
    let (fine_locks, coarse_locks) = (locks(fine), locks(coarse));
    // Both grids span the same range, so both lock on a side or neither does.
    for (a, b) in [
        (fine_locks.0, coarse_locks.0),
        (fine_locks.1, coarse_locks.1),
    ] {
        match (a, b) {
            (Some(a), Some(b)) if (a - b).abs() > 1e-6 => {
                return Some(format!("locks at {a} and {b}"));
            }
            (Some(_), None) | (None, Some(_)) => {
                return Some(format!("one locks and the other not: {a:?} vs {b:?}"));
            }
            _ => {}
        }
    }
    let solved_in_fine = |x: f64| {
        fine_locks.0.is_none_or(|lock| x >= lock) && fine_locks.1.is_none_or(|lock| x <= lock)
    };
    for step in &coarse.steps {
        let Some(same) = fine
            .steps
            .iter()
            .find(|s| (s.input - step.input).abs() < 1e-12)
        else {
            // The fine grid has this input unless the fine sweep stopped before it.
            if solved_in_fine(step.input) {
                return Some(format!("input {} solved coarse only", step.input));
            }
            continue;
        };
        for (a, b) in [
            (
                same.metrics.left.wheel_center,
                step.metrics.left.wheel_center,
            ),
            (
                same.metrics.right.wheel_center,
                step.metrics.right.wheel_center,
            ),
            (
                same.metrics.left.contact_patch,
                step.metrics.left.contact_patch,
            ),
        ] {
            if (a - b).length() > 1e-9 {
                return Some(format!("at input {}: {a} vs {b}", step.input));
            }
        }
        if (same.metrics.left.toe - step.metrics.left.toe).abs() > 1e-9
            || (same.metrics.left.camber - step.metrics.left.camber).abs() > 1e-9
        {
            return Some(format!("toe/camber differ at input {}", step.input));
        }
    }
    None
}

/// Sweeps `model` in every motion at every step and compares each coarse sweep with the
/// finest; returns how many coarse steps were compared, or `None` when the design position
/// itself is singular (a documented error, nothing to compare).
fn check(name: &str, model: &AxleModel) -> Option<usize> {
    let mut compared = 0;
    for motion in [Motion::Bump, Motion::Roll, Motion::Steer] {
        let (from, to) = range(motion);
        let mut sweeps = Vec::with_capacity(STEPS.len());
        for step in STEPS {
            match try_sweep(model, motion, from, to, step, TravelReference::WheelCentre) {
                Ok(sweep) => sweeps.push(sweep),
                Err(SweepError::Design { .. }) => return None,
                Err(e) => panic!("{name}: {e}"),
            }
        }
        for (coarse, step) in sweeps[1..].iter().zip(&STEPS[1..]) {
            if let Some(what) = disagreement(&sweeps[0], coarse) {
                panic!(
                    "{name} {motion:?}: step {step} disagrees with step {}: {what}",
                    STEPS[0]
                );
            }
            compared += coarse.steps.len();
        }
    }
    Some(compared)
}

#[test]
fn sweeps_agree_whatever_the_step_on_every_preset_and_perturbed_designs() {
    let mut rng = Rng(0x5354_4550_5349_5A45); // "STEPSIZE"
    let mut compared = 0;
    let mut designs = 0;
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            if design.axle(position).is_none() {
                continue;
            }
            compared += check(name, &common::axle(&design, position)).expect("preset solves");
            for case in 0..CASES_PER_AXLE {
                let perturbed = rng.perturbed(&design, position, 0.020);
                let axle = perturbed.axle(position).expect("axle");
                let Ok(model) = AxleModel::from_design(&perturbed, position, axle) else {
                    continue;
                };
                if let Some(n) = check(&format!("{name} {position:?} case {case}"), &model) {
                    compared += n;
                    designs += 1;
                }
            }
        }
    }
    assert!(
        designs >= 180,
        "only {designs} perturbed designs could be swept"
    );
    eprintln!("{designs} perturbed designs, {compared} coarse steps compared");
}
