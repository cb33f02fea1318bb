//! Set-up adjustments as a mechanic makes them on the car, stored with the design
//! ([`SetupAdjustments`]): a tie-rod turnbuckle (the tie rod longer by Δ), camber shims (a
//! stack s between the upright and the upper ball joint, along a unit normal n in the upright's
//! frame) and the pushrod's length. Each changes the corner's closure, so the knuckle is
//! re-solved at the same wheel-centre height (Newton on the constraint equations from the
//! as-drawn pose) and the rocker re-closed on the longer rod; the set-up axle ([`baked`]) is
//! that solved pose made the design: every point where it now is (arms, rocker and bar follow),
//! the upper ball joint at P(u + s n), and the static camber and toe those of the turned wheel.
//! The kinematics, the K&C rig and the exports to other tools use it; the design keeps its
//! hardpoints as drawn and the adjustments beside them. A symmetric axle is adjusted alike on
//! both sides.
//!
//! "Solve for" finds the adjustment that gives a target static toe (turnbuckle) or camber
//! (shims) by the secant method on the re-solved corner, to 1e-12 rad, and the pushrod length
//! at which the corner springs carry the static load at a target ride height.

use std::borrow::Cow;

use glam::DVec3;

use super::axle::{AxleError, AxleModel, Side};
use super::corner::{CornerModel, ModelError};
use super::corner_state::TravelReference;
use super::design::{
    AxleDesign, AxlePosition, Design, ElasticSetup, SetupAdjustments, SpringSpec, sprung_wheel_load,
};
use super::points::PointId;
use super::solver::SolveOptions;
use super::sweep::Motion;
use crate::units::{m_to_mm, rad_to_deg};

/// How close a toe or camber solve gets to its target (rad).
const ANGLE_TOLERANCE: f64 = 1e-12;
/// How close the ride-height solve gets the spring's length to the one that carries the load
/// (m): a nanometre, above the pose solve's own noise.
const LENGTH_TOLERANCE: f64 = 1e-9;

/// Why an adjustment cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SetupError {
    #[error("the design has no {0} axle")]
    NoAxle(&'static str),
    #[error("{0}")]
    Model(String),
    #[error("camber shims sit under the upper ball joint: a {0} has no upper arm")]
    NoUpperArm(&'static str),
    #[error("the pushrod's length is adjusted on a rocker: the design has none")]
    NoPushrod,
    #[error("the shim normal has no length")]
    ZeroNormal,
    #[error("the {axle} axle overrides right-side points: adjust a symmetric axle")]
    Asymmetric { axle: &'static str },
    #[error("the adjusted corner cannot be assembled at the design height: {0}")]
    Unreachable(String),
    #[error("no {what} within ±{limit_mm} mm reaches {target}")]
    NoSolution {
        what: &'static str,
        target: String,
        limit_mm: f64,
    },
    #[error("the ride-height solve needs {0}")]
    RideHeightData(&'static str),
}

impl AxleModel {
    /// Builds the axle at `position` of `design`, its set-up adjustments built in: the model
    /// solves the axle as set up.
    ///
    /// # Errors
    /// [`AxleError`] when the adjustments cannot be applied (named as the left corner's set-up
    /// error) or either corner cannot be built.
    pub fn from_design(
        design: &Design,
        position: AxlePosition,
        axle: &AxleDesign,
    ) -> Result<AxleModel, AxleError> {
        let axle = &*baked(axle).map_err(|e| AxleError {
            axle: position.name(),
            side: Side::Left,
            source: ModelError::SetUp(e.to_string()),
        })?;
        AxleModel::from_set_up_design(design, position, axle)
    }
}

/// The axle with its set-up adjustments built into the geometry (and cleared): borrowed as it
/// is when nothing is adjusted.
///
/// # Errors
/// [`SetupError`]: an axle with right-side overrides, shims without an upper arm or along a
/// normal of no length, a pushrod change without a rocker, a corner that no longer assembles.
pub fn baked(axle: &AxleDesign) -> Result<Cow<'_, AxleDesign>, SetupError> {
    if axle.setup.is_none() {
        return Ok(Cow::Borrowed(axle));
    }
    if !axle.right_overrides.is_empty() {
        return Err(SetupError::Asymmetric { axle: "adjusted" });
    }
    let setup = axle.setup;
    let mut as_drawn = axle.clone();
    as_drawn.setup = SetupAdjustments::default();
    let mut model = CornerModel::from_hardpoints(&as_drawn, &as_drawn.hardpoints)
        .map_err(|e| SetupError::Model(e.to_string()))?;
    for rod in model.rods.iter_mut().filter(|r| r.rack_driven) {
        rod.length += setup.tie_rod;
    }
    let mut upper_joint = None;
    if setup.camber_shim != 0.0 {
        let normal = setup.shim_direction().ok_or(SetupError::ZeroNormal)?;
        for rod in model
            .rods
            .iter_mut()
            .filter(|r| r.ends[1] == PointId::UcaOuter)
        {
            rod.knuckle += normal * setup.camber_shim;
            upper_joint = Some(rod.knuckle);
        }
        if upper_joint.is_none() {
            return Err(SetupError::NoUpperArm(axle.topology.file_name()));
        }
    }
    if setup.pushrod != 0.0 {
        let rocker = model.rocker.as_mut().ok_or(SetupError::NoPushrod)?;
        rocker.rod_length += setup.pushrod;
    }
    let state = model
        .solve_design(TravelReference::WheelCentre, &SolveOptions::default())
        .map_err(|e| SetupError::Unreachable(e.to_string()))?;
    let posed = model.posed(&state);
    if setup.pushrod != 0.0 && model.levers(&state).rocker.is_err() {
        return Err(SetupError::Unreachable(
            "the pushrod no longer reaches its rocker".into(),
        ));
    }
    let mut out = as_drawn;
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
    Ok(Cow::Owned(out))
}

/// `design`'s axle at `position` with `change` made to its adjustments (each solve builds it
/// in once, with [`baked`]).
fn with_setup(
    design: &Design,
    position: AxlePosition,
    change: impl Fn(&mut SetupAdjustments),
) -> Result<AxleDesign, SetupError> {
    let mut axle = design
        .axle(position)
        .ok_or(SetupError::NoAxle(position.name()))?
        .clone();
    if !axle.right_overrides.is_empty() {
        return Err(SetupError::Asymmetric {
            axle: position.name(),
        });
    }
    change(&mut axle.setup);
    Ok(axle)
}

/// The turnbuckle setting (m, the tie rod's change from as drawn) that gives the static toe
/// `target` (rad), and the axle with it set; its other adjustments stay.
///
/// # Errors
/// As [`baked`], or [`SetupError::NoSolution`] when no setting within ±50 mm reaches it.
pub fn solve_toe(
    design: &Design,
    position: AxlePosition,
    target: f64,
) -> Result<(f64, AxleDesign), SetupError> {
    let start = design.axle(position).map_or(0.0, |a| a.setup.tie_rod);
    secant(
        start,
        ANGLE_TOLERANCE,
        |x| {
            let axle = with_setup(design, position, |s| s.tie_rod = x)?;
            let toe = baked(&axle)?.wheel.static_toe;
            Ok((toe - target, axle))
        },
        (
            "tie-rod length change",
            format!("{:.6}° of toe", rad_to_deg(target)),
        ),
    )
}

/// The shim stack (m, along `normal`) that gives the static camber `target` (rad), and the
/// axle with it set.
///
/// # Errors
/// As [`baked`], or [`SetupError::NoSolution`].
pub fn solve_camber(
    design: &Design,
    position: AxlePosition,
    target: f64,
    normal: DVec3,
) -> Result<(f64, AxleDesign), SetupError> {
    if normal.try_normalize().is_none() {
        return Err(SetupError::ZeroNormal);
    }
    let start = design.axle(position).map_or(0.0, |a| a.setup.camber_shim);
    secant(
        start,
        ANGLE_TOLERANCE,
        |x| {
            let axle = with_setup(design, position, |s| {
                s.camber_shim = x;
                s.shim_normal = Some(normal);
            })?;
            let camber = baked(&axle)?.wheel.static_camber;
            Ok((camber - target, axle))
        },
        (
            "shim stack",
            format!("{:.6}° of camber", rad_to_deg(target)),
        ),
    )
}

/// A coil spring's rate as the design gives it (N/m).
#[derive(Clone, Copy)]
enum CoilRate {
    AtSpring(f64),
    AtWheel(f64),
}

/// What [`solve_ride_height`] needs of an axle: its elastics, a coil spring's rate and free
/// length (m), and the sprung load on the wheel (N).
struct RideHeightData {
    elastics: ElasticSetup,
    spring: CoilRate,
    free_length: f64,
    sprung_load: f64,
}

/// The axle at `position` and its [`RideHeightData`], or what it lacks.
fn ride_height_data(
    design: &Design,
    position: AxlePosition,
) -> Result<(&AxleDesign, RideHeightData), SetupError> {
    let axle = design
        .axle(position)
        .ok_or(SetupError::NoAxle(position.name()))?;
    let elastics = axle.elastics.ok_or(SetupError::RideHeightData(
        "the axle's springs (unsprung_mass_kg, [spring])",
    ))?;
    let spring = elastics
        .spring
        .ok_or(SetupError::RideHeightData("a spring ([spring])"))?;
    let spring = match spring {
        SpringSpec::AtSpring(k) => CoilRate::AtSpring(k),
        SpringSpec::AtWheel(k) => CoilRate::AtWheel(k),
        SpringSpec::TorsionBar(_) => {
            return Err(SetupError::RideHeightData(
                "a coil spring: a torsion bar's preload angle is not modelled",
            ));
        }
    };
    let free = elastics
        .spring_free_length
        .ok_or(SetupError::RideHeightData(
            "the spring's free length ([spring] free_length_mm)",
        ))?;
    let sprung = sprung_wheel_load(&design.vehicle, position, &elastics, &axle.compliance).ok_or(
        SetupError::RideHeightData(
            "the static load (vehicle.mass_kg and cg_x_mm, or kc.static_load_n)",
        ),
    )?;
    if axle.hardpoints.get(PointId::RockerPivot).is_none() {
        return Err(SetupError::NoPushrod);
    }
    Ok((
        axle,
        RideHeightData {
            elastics,
            spring,
            free_length: free,
            sprung_load: sprung,
        },
    ))
}

/// The pushrod length change (m) at which the corner springs carry the static load with the
/// body `height` (m, + = up) above its design position, and the axle with it set.
///
/// Statics by virtual work: the sprung load at the wheel W = F − m_u g (F the static tyre force:
/// [`sprung_wheel_load`]) acts at the contact patch and is carried by the spring's force
/// P = W / MR (MR = the spring's shortening per contact-patch travel at that pose, so
/// W δz_cp = P δ(−L)), so its length there must be L₀ − P / k (k its rate, L₀ its free
/// length). Ride height is the body's height over the ground, so the contact patches sit at
/// travel −height; the pushrod's length moves the rocker, so the spring's length, at that
/// pose: the secant method finds where the two agree. A heave spring is free at its length at
/// the design position (no preload there, as on the K&C rig); off it, its force F_h is shared
/// by the two wheels, W = P MR + F_h MR_h / 2 (MR_h its shortening per wheel travel in heave).
/// The bar is not twisted in heave.
///
/// # Errors
/// [`SetupError::RideHeightData`] without a spring of known rate and free length on a rocker
/// or the static load; [`SetupError::NoSolution`] when no change within ±50 mm gets there; as
/// [`baked`].
pub fn solve_ride_height(
    design: &Design,
    position: AxlePosition,
    height: f64,
) -> Result<(f64, AxleDesign), SetupError> {
    let (axle, data) = ride_height_data(design, position)?;
    let elastics = data.elastics;
    let options = SolveOptions::default();
    let residual = |axle: &AxleDesign| -> Result<f64, SetupError> {
        let set_up = baked(axle)?;
        let model = AxleModel::from_design(design, position, &set_up)
            .map_err(|e| SetupError::Model(e.to_string()))?;
        let at = |travel: f64| {
            model
                .solve_at(
                    Motion::Bump,
                    travel,
                    TravelReference::ContactPatch,
                    &options,
                )
                .map_err(|e| SetupError::Unreachable(e.to_string()))
        };
        let step = at(-height)?;
        // The heave spring's length between the two rockers (the right corner is solved in
        // its own left frame: its end mirrored back), and its force off its free length.
        let heave_length = |step: &super::sweep::SweepStep| {
            let left = model.left().posed(&step.state.left).heave_end?;
            let right = model.right().posed(&step.state.right).heave_end?;
            Some((left - DVec3::new(right.x, -right.y, right.z)).length())
        };
        let heave_share = match elastics.heave_rate {
            Some(k_h) if height != 0.0 => {
                let free = heave_length(&at(0.0)?);
                let (Some(free), Some(now)) = (free, heave_length(&step)) else {
                    return Err(SetupError::RideHeightData("the heave spring's ends"));
                };
                let ratio = step
                    .metrics
                    .axle
                    .heave_motion_ratio
                    .map_err(|u| SetupError::Unreachable(format!("heave motion ratio: {u}")))?;
                k_h * (free - now) * ratio / 2.0
            }
            _ => 0.0,
        };
        let mr = step
            .metrics
            .left
            .spring_motion_ratio
            .map_err(|u| SetupError::Unreachable(format!("spring motion ratio: {u}")))?;
        let (upper, lower) = model
            .left()
            .posed(&step.state.left)
            .spring
            .ok_or(SetupError::RideHeightData("the spring's points"))?;
        let rate = match data.spring {
            CoilRate::AtSpring(k) => k,
            CoilRate::AtWheel(k) => k / (mr * mr),
        };
        let needed = data.free_length - (data.sprung_load - heave_share) / mr / rate;
        Ok((upper - lower).length() - needed)
    };
    let start = axle.setup.pushrod;
    secant(
        start,
        LENGTH_TOLERANCE,
        |x| {
            let axle = with_setup(design, position, |s| s.pushrod = x)?;
            Ok((residual(&axle)?, axle))
        },
        (
            "pushrod length change",
            format!("a ride height of {:+.3} mm", m_to_mm(height)),
        ),
    )
}

/// The root of `f` near `start` by the secant method (every value within ±50 mm), to
/// |f| < `tolerance`, with what `f` built there.
fn secant(
    start: f64,
    tolerance: f64,
    f: impl Fn(f64) -> Result<(f64, AxleDesign), SetupError>,
    (what, target): (&'static str, String),
) -> Result<(f64, AxleDesign), SetupError> {
    const LIMIT: f64 = 0.05;
    let fail = || SetupError::NoSolution {
        what,
        target: target.clone(),
        limit_mm: m_to_mm(LIMIT),
    };
    let (mut x0, mut x1) = (start, start + 1e-4);
    let (mut f0, _) = f(x0)?;
    for _ in 0..40 {
        let (f1, axle) = f(x1)?;
        if f1.abs() < tolerance {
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
