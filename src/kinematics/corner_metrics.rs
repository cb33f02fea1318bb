//! Per-corner metrics (docs/definitions.md "Metrics") from a solved pose and its twists.
//!
//! All values are in the LEFT-corner frame (ISO 8855, Y outboard); a right corner is solved
//! mirrored into that frame, so its signed metrics (camber + top out, toe + in, scrub + intercept
//! inboard, ...) read exactly like the left's. Angles in rad, lengths in m, rates per metre of
//! travel at the sweep's travel reference.

use glam::DVec3;

use super::actuation::{LeverState, ShaftAngles};
use super::corner::{CornerModel, GeometricRcDef, SteerAxisDef};
use super::corner_levers::Levers;
use super::corner_state::CornerState;
use super::design::{ArbSpec, AxlePosition, BarLinkage, Brakes, Drive};
use super::links::{Arm, Moving, Strut};
use super::solver::SolveOptions;
use super::undefined::{Metric, Undefined};

/// What the corner metrics need to know about the vehicle around the corner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CornerContext {
    pub position: AxlePosition,
    pub brakes: Brakes,
    pub drive: Drive,
    /// m.
    pub wheelbase: f64,
    /// Static CG height (m).
    pub cg_height: f64,
    /// This axle's share of the braking force (0..=1).
    pub brake_share: f64,
    /// This axle's share of the drive force (0..=1).
    pub drive_share: f64,
}

/// The steer axis: a point on it and its unit direction, pointing up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteerAxis {
    pub point: DVec3,
    pub direction: DVec3,
}

/// Metrics of one corner at one pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CornerMetrics {
    pub wheel_center: DVec3,
    pub contact_patch: DVec3,
    /// Velocity of the knuckle-fixed point at the contact patch per metre of travel.
    pub contact_patch_velocity: DVec3,
    pub camber: f64,
    pub toe: f64,
    pub camber_gain: f64,
    pub bump_steer: f64,
    pub steer_axis: Result<SteerAxis, Undefined>,
    pub caster: Metric,
    pub kpi: Metric,
    /// Where the steer axis meets the ground (the horizontal plane through the contact patch).
    pub steer_axis_ground: Result<DVec3, Undefined>,
    pub scrub_radius: Metric,
    pub caster_trail: Metric,
    pub mechanical_trail: Metric,
    pub kingpin_offset: Metric,
    /// Front-view instant centre (y, z).
    pub fvic: Result<(f64, f64), Undefined>,
    /// Side-view instant centre (x, z).
    pub svic: Result<(f64, f64), Undefined>,
    pub fvsa: Metric,
    pub svsa: Metric,
    /// Anti-dive (front) or anti-lift (rear) under braking, as a fraction (1 = 100 %).
    pub anti_brake: Metric,
    /// Anti-squat (rear) or anti-lift (front) under drive, as a fraction.
    pub anti_drive: Metric,
    pub half_track_change: f64,
    pub wheelbase_change: f64,
    pub spring_motion_ratio: Metric,
    pub damper_motion_ratio: Metric,
    /// The classical front-view instant centre (arm planes), homogeneous (y, z, w): w = 0 at
    /// infinity.
    pub geometric_fvic: Result<[f64; 3], Undefined>,
    pub actuation: ActuationMetrics,
}

/// What the optional mechanisms read at a pose (left frame; rates per metre of travel).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuationMetrics {
    /// The rocker's angle from the design position and its rate (rad, rad/m).
    pub rocker: Result<LeverState, Undefined>,
    /// Pushrod force per vertical wheel force (docs/definitions.md: + = compression), 1/m_p with
    /// m_p the rod's shortening per wheel travel (virtual work: F_w δz = F_rod m_p δz).
    pub pushrod_force_ratio: Metric,
    /// This side's bar lever: angle and rate (rad, rad/m).
    pub bar: Result<LeverState, Undefined>,
    /// The bar lever's end travel along its arc per wheel travel: radius × rate.
    pub bar_motion_ratio: Metric,
    /// The lever angle's share in the bar's twist (1 U-bar, ½ T-bar).
    pub bar_twist_share: f64,
    pub shaft: Result<ShaftAngles, Undefined>,
    /// This corner's heave-spring end on its rocker: where, and its velocity.
    pub heave_end: Result<Moving, Undefined>,
}

impl ActuationMetrics {
    /// Reads the mechanisms of `model` at `state` (its `levers` solved there); `spin` is the
    /// wheel's unit spin axis there.
    fn at(
        model: &CornerModel,
        state: &CornerState,
        levers: &Levers<'_>,
        spin: DVec3,
    ) -> ActuationMetrics {
        let pushrod_force_ratio = levers.pushrod_travel().and_then(|m_p| {
            if m_p.abs() < 1e-9 {
                Err(Undefined::RodDoesNotMove)
            } else {
                Ok(1.0 / m_p)
            }
        });
        let bar_radius = model.bar.as_ref().map_or(0.0, |b| b.radius());
        ActuationMetrics {
            rocker: levers.rocker,
            pushrod_force_ratio,
            bar: levers.bar,
            bar_motion_ratio: levers.bar.map(|s| s.rate * bar_radius),
            bar_twist_share: model.bar_twist_share,
            shaft: model
                .shaft
                .as_ref()
                .map(|shaft| shaft.angles(state, spin))
                .ok_or(Undefined::NoDriveShaft),
            heave_end: levers.heave_end(),
        }
    }
}

const NO_SPRING: Undefined = Undefined::NoSpring;
const NO_DAMPER: Undefined = Undefined::NoDamper;

impl CornerMetrics {
    /// Computes every corner metric at `state`. `design_patch` is the contact patch at the
    /// design position (for track and wheelbase change).
    pub(crate) fn from_state(
        model: &CornerModel,
        state: &CornerState,
        context: &CornerContext,
        design_patch: DVec3,
        options: &SolveOptions,
    ) -> CornerMetrics {
        let pose = &state.pose;
        let twist = &state.per_travel;
        let wheel_center = pose.point(model.wheel_center);
        let contact_patch = model.contact_patch(pose);
        let spin = pose.vector(model.spin_axis);
        let levers = model.levers(state);
        let spin_rate = twist.omega.cross(spin);

        let steer_axis = steer_axis(model, state, options);
        let caster = steer_axis.map(|a| (-a.direction.x).atan2(a.direction.z));
        let kpi = steer_axis.map(|a| (-a.direction.y).atan2(a.direction.z));
        let steer_axis_ground = steer_axis.map(|a| axis_at_height(&a, contact_patch.z));
        let scrub_radius = steer_axis_ground.map(|g| contact_patch.y - g.y);
        let caster_trail = steer_axis_ground.map(|g| g.x - contact_patch.x);
        let mechanical_trail = match (caster_trail, caster) {
            (Ok(t), Ok(c)) => Ok(t * c.cos()),
            (Err(e), _) | (_, Err(e)) => Err(e),
        };
        let kingpin_offset =
            steer_axis.map(|a| wheel_center.y - axis_at_height(&a, wheel_center.z).y);

        let toward_other_axle = toward_other_axle(context.position);
        let patch_velocity = twist.velocity_of(contact_patch);
        let far = 1.0 / options.min_rotation_rate;
        let v = patch_velocity;
        let fvic = view_pole(twist.omega.x, -v.z, v.y, far)
            .map(|(dy, dz)| (contact_patch.y + dy, contact_patch.z + dz));
        let svic = view_pole(twist.omega.y, v.z, -v.x, far)
            .map(|(dx, dz)| (contact_patch.x + dx, contact_patch.z + dz));
        let fvsa = fvic.map(|(y, _)| contact_patch.y - y);
        let svsa = svic.map(|(x, _)| (x - contact_patch.x) * toward_other_axle);

        let (anti_brake, anti_drive) = anti_geometry(context, state, contact_patch, wheel_center);

        CornerMetrics {
            wheel_center,
            contact_patch,
            contact_patch_velocity: patch_velocity,
            // Camber = asin(−s_z), the wheel plane to the vertical (not its front-view
            // projection); d/dz asin(−s_z) = −ṡ_z / √(1 − s_z²).
            camber: (-spin.z).clamp(-1.0, 1.0).asin(),
            toe: spin.x.atan2(spin.y),
            camber_gain: -spin_rate.z / (1.0 - spin.z * spin.z).sqrt(),
            bump_steer: (spin_rate.x * spin.y - spin.x * spin_rate.y)
                / (spin.x * spin.x + spin.y * spin.y),
            steer_axis,
            caster,
            kpi,
            steer_axis_ground,
            scrub_radius,
            caster_trail,
            mechanical_trail,
            kingpin_offset,
            fvic,
            svic,
            fvsa,
            svsa,
            anti_brake,
            anti_drive,
            half_track_change: contact_patch.y - design_patch.y,
            wheelbase_change: contact_patch.x - design_patch.x,
            spring_motion_ratio: model
                .spring
                .as_ref()
                .ok_or(NO_SPRING)
                .and_then(|s| motion_ratio(&levers, s)),
            damper_motion_ratio: model
                .damper
                .as_ref()
                .ok_or(NO_DAMPER)
                .and_then(|s| motion_ratio(&levers, s)),
            geometric_fvic: geometric_fvic(model, state, contact_patch.x),
            actuation: ActuationMetrics::at(model, state, &levers, spin),
        }
    }
}

/// +1 or −1: the sign of X toward the other axle (−X from the front axle, +X from the rear).
fn toward_other_axle(position: AxlePosition) -> f64 {
    match position {
        AxlePosition::Front => -1.0,
        AxlePosition::Rear => 1.0,
    }
}

/// Anti-dive/lift under braking and anti-squat/lift under drive (docs/definitions.md
/// "anti-geometry"), from the side view of the path of the reaction point: the contact patch,
/// or the wheel centre for inboard brakes and half-shaft drive.
///
/// The line from the reaction point r to the SVIC, homogeneous so it is defined with the SVIC
/// at infinity too (ω_y → 0 leaves the path normal (v_z, −v_x)):
/// `ω_y (SVIC − r) = ω_y (cp − r) + (v_z, −v_x)` (x, z components). tan θ is its slope, +
/// when the SVIC is above r on the side toward the other axle; anti = share · tan θ · L / h.
fn anti_geometry(
    context: &CornerContext,
    state: &CornerState,
    contact_patch: DVec3,
    wheel_center: DVec3,
) -> (Metric, Metric) {
    let twist = &state.per_travel;
    let toward_other_axle = toward_other_axle(context.position);
    let patch_velocity = twist.velocity_of(contact_patch);
    let anti = |point: DVec3, share: f64| -> Metric {
        let run = twist.omega.y * (contact_patch.x - point.x) + patch_velocity.z;
        let rise = twist.omega.y * (contact_patch.z - point.z) - patch_velocity.x;
        if run.abs() < 1e-12 {
            return Err(Undefined::VerticalForceLine);
        }
        let tan_theta = toward_other_axle * rise / run;
        Ok(share * tan_theta * context.wheelbase / context.cg_height)
    };
    let brake_point = match context.brakes {
        Brakes::Outboard => contact_patch,
        Brakes::Inboard => wheel_center,
    };
    let anti_drive = match context.drive {
        Drive::None => Err(Undefined::NotDriven),
        Drive::HalfShaft => anti(wheel_center, context.drive_share),
        Drive::SolidAxle => anti(contact_patch, context.drive_share),
    };
    (anti(brake_point, context.brake_share), anti_drive)
}

/// The steer axis (docs/definitions.md): through the ball joints (double wishbone), from the lower
/// ball joint to the top mount (MacPherson), or the instant screw axis of rack motion at fixed
/// travel (multi-link). Oriented upward.
fn steer_axis(
    model: &CornerModel,
    state: &CornerState,
    options: &SolveOptions,
) -> Result<SteerAxis, Undefined> {
    let (point, direction) = match model.steer_axis {
        SteerAxisDef::KnucklePoints { lower, upper } => {
            let lower = state.pose.point(lower);
            (lower, (state.pose.point(upper) - lower).normalize())
        }
        SteerAxisDef::KnuckleToBody { lower, top } => {
            let lower = state.pose.point(lower);
            (lower, (top - lower).normalize())
        }
        SteerAxisDef::RackScrewAxis => state
            .per_rack
            .screw_axis(options.min_rotation_rate)
            .ok_or(Undefined::RackDoesNotTurnKnuckle)?,
    };
    let direction = if direction.z < 0.0 {
        -direction
    } else {
        direction
    };
    if direction.z < 1e-6 {
        return Err(Undefined::HorizontalSteerAxis);
    }
    Ok(SteerAxis { point, direction })
}

/// The point of the axis at height z (the axis is not horizontal).
fn axis_at_height(axis: &SteerAxis, z: f64) -> DVec3 {
    axis.point + axis.direction * ((z - axis.point.z) / axis.direction.z)
}

/// The velocity pole of a view (docs/definitions.md "Metrics") as an offset from the
/// contact patch in the view's two in-plane axes: the point cp + r of the view plane whose
/// velocity v_cp + ω × r has no in-plane component. With ω_n the rotation rate about the view's
/// normal that is `r = (p, q) / ω_n`:
///
/// ```text
/// front view (normal X; axes Y, Z):  FVIC − cp = (−v_z, v_y) / ω_x
/// side view  (normal Y; axes X, Z):  SVIC − cp = ( v_z, −v_x) / ω_y
/// ```
/// v = the knuckle-fixed contact patch's velocity per metre of travel (left frame).
fn view_pole(omega_normal: f64, p: f64, q: f64, far: f64) -> Result<(f64, f64), Undefined> {
    let offset = (p / omega_normal, q / omega_normal);
    if !(offset.0.is_finite() && offset.1.is_finite()) {
        return Err(Undefined::NoTurnInView);
    }
    if offset.0.hypot(offset.1) > far {
        return Err(Undefined::BeyondTenKilometres);
    }
    Ok(offset)
}

/// Motion ratio: the rate of shortening of the spring (or damper) per unit wheel travel,
/// from the twist (docs/definitions.md):
///
/// ```text
/// MR = −dl/dz = (u − x)·ẋ / |u − x|,   u = upper (body), x = lower end, ẋ its velocity
/// ```
fn motion_ratio(levers: &Levers<'_>, strut: &Strut) -> Metric {
    let (lower, velocity) = levers.carried(&strut.mount, strut.lower)?;
    let along = strut.upper - lower;
    Ok(along.dot(velocity) / along.length())
}

/// The classical front-view instant centre: where the arm planes (double wishbone) or the
/// lower-arm plane and the plane through the top mount normal to the strut (MacPherson) cross
/// the front-view plane X = x_cp, intersected there. Homogeneous (y, z, w) so parallel planes
/// give a point at infinity (w = 0) rather than no answer.
fn geometric_fvic(
    model: &CornerModel,
    state: &CornerState,
    x_cp: f64,
) -> Result<[f64; 3], Undefined> {
    // Plane n·x = d as the front-view line n_y y + n_z z + (n_x x_cp − d) = 0.
    let trace = |normal: DVec3, through: DVec3| -> DVec3 {
        let n = normal.normalize();
        DVec3::new(n.y, n.z, n.x * x_cp - n.dot(through))
    };
    let arm_plane = |arm: &Arm| {
        let outer = state.pose.point(arm.outer);
        trace((arm.rear - arm.front).cross(outer - arm.front), arm.front)
    };
    let (first, second) = match &model.geometric_rc {
        GeometricRcDef::TwoArms { lower, upper } => (arm_plane(lower), arm_plane(upper)),
        GeometricRcDef::ArmAndStrut { lower } => {
            let Some(strut) = &model.strut_axis else {
                return Err(Undefined::NoStrut);
            };
            let axis = state.pose.vector(strut.top - strut.lower);
            (arm_plane(lower), trace(axis, strut.top))
        }
        GeometricRcDef::Undefined => {
            return Err(Undefined::NoClassicalConstruction);
        }
    };
    let ic = first.cross(second);
    if ic.length() < 1e-12 {
        return Err(Undefined::ArmPlanesCoincide);
    }
    Ok(ic.to_array())
}

/// The bar's lever and motion ratio as the ride model and the rig take them: as given, or from
/// the kinematics at the design position, `at_design` (the corner's metrics there): the lever's
/// radius and its end's travel per wheel travel, times the twist share (a T-bar's single lever
/// turns by half the difference of its two drop links' lever angles, so it acts as a U-bar of
/// half the motion ratio: K_φ = K_θ (share · MR · t / ℓ)²).
pub fn bar_linkage(
    spec: &ArbSpec,
    corner: &CornerModel,
    at_design: &CornerMetrics,
) -> Result<BarLinkage, Undefined> {
    if let Some(given) = spec.linkage {
        return Ok(given);
    }
    let lever = corner.bar.as_ref().ok_or(Undefined::NoBarLinks)?;
    Ok(BarLinkage {
        lever_arm: lever.radius(),
        // Its sign only says which way the lever turns; the rate goes with its square.
        motion_ratio: at_design.actuation.bar_motion_ratio?.abs() * corner.bar_twist_share,
    })
}
