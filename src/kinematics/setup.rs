//! Set-up adjustments as a mechanic makes them on the car: a tie-rod turnbuckle (the tie rod
//! longer by Δ) and camber shims (a stack s between the upright and the upper ball joint, along
//! a given unit normal n, in the upright's frame). Each changes the corner's closure, so the
//! knuckle is re-solved at the same wheel-centre height (Newton on the constraint equations
//! from the unadjusted pose); the adjusted axle is that solved pose made the design: every
//! point where it now is (arms, rocker and bar follow), the upper ball joint at P(u + s n), and
//! the static camber and toe those of the turned wheel. A symmetric axle is adjusted alike on
//! both sides.
//!
//! "Solve for" finds the adjustment that gives a target static toe (turnbuckle) or camber
//! (shims) by the secant method on the re-solved corner, to 1e-12 rad.

use glam::DVec3;

use super::axle::AxleModel;
use super::corner::CornerModel;
use super::design::{AxleDesign, AxlePosition, Design};
use super::points::PointId;
use super::solver::{SolveOptions, TravelReference};

/// One adjustment (SI: m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Adjustment {
    /// The tie rod (or a five-link's toe link) longer by this much.
    TieRod(f64),
    /// A shim stack between the upright and the upper ball joint (`uca_outer`), along the unit
    /// `normal` (vehicle frame at the design position, left corner).
    CamberShim { stack: f64, normal: DVec3 },
}

/// Why an adjustment cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SetupError {
    #[error("the design has no {0} axle")]
    NoAxle(&'static str),
    #[error("{0}")]
    Model(String),
    #[error("camber shims sit under the upper ball joint: a {0} has no upper arm")]
    NoUpperArm(&'static str),
    #[error("the shim normal has no length")]
    ZeroNormal,
    #[error("the {axle} axle overrides right-side points: adjust a symmetric axle")]
    Asymmetric { axle: &'static str },
    #[error("the adjusted corner cannot be assembled at the design height: {0}")]
    Unreachable(String),
    #[error("no {what} within ±{limit_mm} mm reaches {target_deg:.6}°")]
    NoSolution {
        what: &'static str,
        target_deg: f64,
        limit_mm: f64,
    },
}

/// The axle at `position` with `adjustment` built in (see the module docs).
///
/// # Errors
/// [`SetupError`]: no such axle, an axle with right-side overrides, shims on an axle without
/// an upper arm, a corner that no longer assembles.
pub fn adjusted(
    design: &Design,
    position: AxlePosition,
    adjustment: Adjustment,
) -> Result<AxleDesign, SetupError> {
    let axle = design
        .axle(position)
        .ok_or(SetupError::NoAxle(position.name()))?;
    if !axle.right_overrides.is_empty() {
        return Err(SetupError::Asymmetric {
            axle: position.name(),
        });
    }
    let mut model = CornerModel::from_hardpoints(axle, &axle.hardpoints)
        .map_err(|e| SetupError::Model(e.to_string()))?;
    let mut upper_joint = None;
    match adjustment {
        Adjustment::TieRod(change) => {
            for rod in model.rods.iter_mut().filter(|r| r.rack_driven) {
                rod.length += change;
            }
        }
        Adjustment::CamberShim { stack, normal } => {
            let normal = normal.try_normalize().ok_or(SetupError::ZeroNormal)?;
            let mut found = false;
            for rod in model
                .rods
                .iter_mut()
                .filter(|r| r.ends[1] == PointId::UcaOuter)
            {
                rod.knuckle += normal * stack;
                upper_joint = Some(rod.knuckle);
                found = true;
            }
            if !found {
                return Err(SetupError::NoUpperArm(axle.topology.file_name()));
            }
        }
    }
    let state = model
        .solve_design(TravelReference::WheelCentre, &SolveOptions::default())
        .map_err(|e| SetupError::Unreachable(e.to_string()))?;
    let posed = model.posed(&state);
    let mut out = axle.clone();
    for p in &posed.points {
        out.hardpoints.set(p.id, p.position);
    }
    if let Some(joint) = upper_joint {
        out.hardpoints
            .set(PointId::UcaOuter, state.pose.point(joint));
    }
    let spin = posed.spin_axis;
    out.wheel.static_camber = (-spin.z).clamp(-1.0, 1.0).asin();
    out.wheel.static_toe = spin.x.atan2(spin.y);
    // The adjusted axle must itself assemble (it is the solved pose, so it does).
    AxleModel::from_design(design, position, &out).map_err(|e| SetupError::Model(e.to_string()))?;
    Ok(out)
}

/// The turnbuckle change (m) that gives the static toe `target` (rad), and the adjusted axle.
///
/// # Errors
/// As [`adjusted`], or [`SetupError::NoSolution`] when no change within ±50 mm reaches it.
pub fn solve_toe(
    design: &Design,
    position: AxlePosition,
    target: f64,
) -> Result<(f64, AxleDesign), SetupError> {
    secant(
        |x| {
            let axle = adjusted(design, position, Adjustment::TieRod(x))?;
            Ok((axle.wheel.static_toe - target, axle))
        },
        ("tie-rod length change", target),
    )
}

/// The shim stack (m, along `normal`) that gives the static camber `target` (rad), and the
/// adjusted axle.
///
/// # Errors
/// As [`adjusted`], or [`SetupError::NoSolution`].
pub fn solve_camber(
    design: &Design,
    position: AxlePosition,
    target: f64,
    normal: DVec3,
) -> Result<(f64, AxleDesign), SetupError> {
    secant(
        |x| {
            let axle = adjusted(
                design,
                position,
                Adjustment::CamberShim { stack: x, normal },
            )?;
            Ok((axle.wheel.static_camber - target, axle))
        },
        ("shim stack", target),
    )
}

/// The root of `f` near 0 by the secant method (steps limited to ±50 mm), with what `f` built
/// there.
fn secant(
    f: impl Fn(f64) -> Result<(f64, AxleDesign), SetupError>,
    (what, target): (&'static str, f64),
) -> Result<(f64, AxleDesign), SetupError> {
    const LIMIT: f64 = 0.05;
    let fail = || SetupError::NoSolution {
        what,
        target_deg: target.to_degrees(),
        limit_mm: LIMIT * 1e3,
    };
    let (mut x0, mut x1) = (0.0, 1e-4);
    let (mut f0, _) = f(x0)?;
    for _ in 0..40 {
        let (f1, axle) = f(x1)?;
        if f1.abs() < 1e-12 {
            return Ok((x1, axle));
        }
        let slope = (f1 - f0) / (x1 - x0);
        if slope == 0.0 || !slope.is_finite() {
            return Err(fail());
        }
        let next = x1 - f1 / slope;
        if !next.is_finite() || next.abs() > LIMIT {
            return Err(fail());
        }
        (x0, f0, x1) = (x1, f1, next);
    }
    Err(fail())
}
