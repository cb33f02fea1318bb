//! An axle: the left corner and the right corner (solved mirrored into the left frame), and the
//! metrics that need both (roll centres, steer angles, Ackermann).

use glam::{DVec3, Vec3Swizzles};

use super::corner::{CornerModel, ModelError};
use super::corner_metrics::{CornerContext, CornerMetrics};
use super::corner_state::CornerState;
use super::design::{AxleDesign, AxlePosition, Design, mirror_y};
use super::points::PointId;
use super::solver::SolveOptions;
use super::undefined::{Metric, Undefined};

/// Which wheel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Side {
    Left,
    Right,
}

impl Side {
    /// `left` or `right`, as messages and files write it.
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

impl std::fmt::Display for Side {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// An axle ready to solve.
#[derive(Clone, Debug, PartialEq)]
pub struct AxleModel {
    pub(super) position: AxlePosition,
    pub(super) left: CornerModel,
    /// The right corner mirrored into the left frame (Y -> -Y).
    pub(super) right: CornerModel,
    pub(super) context: CornerContext,
    /// Whether the right corner is the exact mirror of the left (no right-side overrides):
    /// then a corner input that is the same on both sides is solved once, the right wheel's
    /// state and metrics being bit-identical to the left's. Set only by
    /// [`AxleModel::from_design`], from the two corners themselves.
    pub(super) symmetric: bool,
}

/// An axle that could not be built, naming the side.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{axle} axle, {side} corner: {source}")]
pub struct AxleError {
    pub axle: &'static str,
    pub side: Side,
    #[source]
    pub source: ModelError,
}

impl AxleModel {
    /// Builds the axle at `position` of `design` from `axle` as it stands, its set-up
    /// adjustments not applied: [`AxleModel::from_design`] (in `setup`) bakes them in first.
    ///
    /// # Errors
    /// [`AxleError`] when either corner cannot be built.
    pub(crate) fn from_set_up_design(
        design: &Design,
        position: AxlePosition,
        axle: &AxleDesign,
    ) -> Result<AxleModel, AxleError> {
        let err = |side| {
            move |source| AxleError {
                axle: position.name(),
                side,
                source,
            }
        };
        let left = CornerModel::from_hardpoints(axle, &axle.hardpoints).map_err(err(Side::Left))?;
        let right_in_left_frame = axle.right_hardpoints().mirrored();
        let mut right =
            CornerModel::from_hardpoints(axle, &right_in_left_frame).map_err(err(Side::Right))?;
        // The heave spring's right end: `heave_right` where given (vehicle frame), else the
        // mirror of `heave_left`; in the right corner's (left) frame.
        right.heave_end = axle
            .hardpoints
            .get(PointId::HeaveRight)
            .map(mirror_y)
            .or(left.heave_end);
        if left.heave_end.is_some() && left.rocker.is_none() {
            return Err(err(Side::Left)(ModelError::NoRocker {
                what: super::corner::Mounted::HeaveSpring,
            }));
        }
        let v = &design.vehicle;
        let (brake_share, drive_share) = match position {
            AxlePosition::Front => (v.front_brake_fraction, v.front_drive_fraction),
            AxlePosition::Rear => (1.0 - v.front_brake_fraction, 1.0 - v.front_drive_fraction),
        };
        Ok(AxleModel {
            position,
            symmetric: left == right,
            left,
            right,
            context: CornerContext {
                position,
                brakes: axle.brakes,
                drive: axle.drive,
                wheelbase: v.wheelbase,
                cg_height: v.cg_height,
                brake_share,
                drive_share,
            },
        })
    }

    /// Front or rear.
    pub fn position(&self) -> AxlePosition {
        self.position
    }

    /// The left corner.
    pub fn left(&self) -> &CornerModel {
        &self.left
    }

    /// The right corner, mirrored into the left frame (Y -> -Y).
    pub fn right(&self) -> &CornerModel {
        &self.right
    }

    /// What the corner metrics know of the vehicle around this axle.
    pub fn context(&self) -> &CornerContext {
        &self.context
    }

    /// Whether the right corner is the exact mirror of the left.
    pub fn is_symmetric(&self) -> bool {
        self.symmetric
    }

    /// The same axle with the right corner always solved on its own, even when it mirrors the
    /// left (to test that sharing the left's solution changes nothing).
    pub fn solving_both_corners(mut self) -> AxleModel {
        self.symmetric = false;
        self
    }

    /// Static track at the contact patches (m).
    pub fn static_track(&self) -> f64 {
        let pose = super::rigid_motion::Pose::IDENTITY;
        self.left.contact_patch(&pose).y + self.right.contact_patch(&pose).y
    }
}

/// Metrics of the whole axle at one step. Coordinates in the vehicle frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxleMetrics {
    /// Kinematic roll centre Y (m, vehicle frame).
    pub roll_centre_y: Metric,
    /// Kinematic roll centre height above the ground line through the contact patches (m).
    pub roll_centre_z: Metric,
    /// Geometric (classical) roll centre height above the ground line (m).
    pub roll_centre_geometric_z: Metric,
    /// Steer angles (rad) from the design position, + = front of the wheel turns left.
    pub steer_left: f64,
    pub steer_right: f64,
    /// Ideal (Ackermann) outer angle for the inner wheel's angle (rad, magnitude).
    pub ackermann_ideal_outer: Metric,
    /// Actual minus ideal outer angle (rad, magnitudes): + = outer wheel steers more than ideal.
    pub ackermann_error: Metric,
    /// Ackermann percentage: 100 × (δi − δo) / (δi − δo,ideal), as a fraction.
    pub ackermann_fraction: Metric,
    /// Turning radius of the outer front contact patch (m): wheelbase / sin δo.
    pub turning_radius: Metric,
    /// The anti-roll bar's twist (rad): share × (θ_L − θ_R), each lever's angle in its own
    /// corner's (left) frame, so heave twists nothing (docs/definitions.md).
    pub bar_twist: Metric,
    /// The heave spring's shortening per wheel travel with both wheels moving together.
    pub heave_motion_ratio: Metric,
}

impl AxleMetrics {
    /// Computes the axle metrics from both corners' metrics (left frame each).
    ///
    /// Roll centre (docs/definitions.md, the Lotus construction): in the front view, each contact
    /// patch's force line is perpendicular to that patch's velocity relative to the body; the
    /// roll centre is where the left and right lines meet. Lines are homogeneous
    /// `(a, b, c)`: a y + b z + c = 0, so two lines meet at `l1 × l2`, parallel ones at infinity.
    pub(crate) fn from_corners(
        left: &CornerMetrics,
        right: &CornerMetrics,
        left_design: &CornerMetrics,
        right_design: &CornerMetrics,
        wheelbase: f64,
    ) -> AxleMetrics {
        let cp_left = front_view(left.contact_patch);
        let cp_right = mirror_front_view(front_view(right.contact_patch));
        let ground = line_through(cp_left, cp_right);

        let force_line = |cp: DVec3, velocity: DVec3| {
            DVec3::new(
                velocity.y,
                velocity.z,
                -(velocity.y * cp.x + velocity.z * cp.y),
            )
        };
        let v_right = right.contact_patch_velocity;
        let kinematic = meet(
            force_line(cp_left, left.contact_patch_velocity),
            force_line(cp_right, DVec3::new(0.0, -v_right.y, v_right.z)),
            ground,
        );
        let geometric = match (left.geometric_fvic, right.geometric_fvic) {
            (Ok(l), Ok(r)) => {
                let r = DVec3::new(-r[0], r[1], r[2]);
                meet(
                    cp_left.cross(DVec3::from_array(l)),
                    cp_right.cross(r),
                    ground,
                )
                .1
            }
            (Err(e), _) | (_, Err(e)) => Err(e),
        };

        let steer_left = -(left.toe - left_design.toe);
        let steer_right = right.toe - right_design.toe;
        let track = match (left.steer_axis_ground, right.steer_axis_ground) {
            (Ok(l), Ok(r)) => Ok(l.y + r.y),
            (Err(e), _) | (_, Err(e)) => Err(e),
        };
        let ackermann = ackermann(steer_left, steer_right, track, wheelbase);
        AxleMetrics {
            roll_centre_y: kinematic.0,
            roll_centre_z: kinematic.1,
            roll_centre_geometric_z: geometric,
            steer_left,
            steer_right,
            ackermann_ideal_outer: ackermann.map(|a| a.ideal_outer),
            ackermann_error: ackermann.map(|a| a.outer - a.ideal_outer),
            ackermann_fraction: ackermann.map(|a| (a.inner - a.outer) / (a.inner - a.ideal_outer)),
            turning_radius: ackermann.map(|a| wheelbase / a.outer.sin()),
            bar_twist: match (left.actuation.bar, right.actuation.bar) {
                (Ok(l), Ok(r)) => Ok(left.actuation.bar_twist_share * (l.angle - r.angle)),
                (Err(e), _) | (_, Err(e)) => Err(e),
            },
            heave_motion_ratio: heave_motion_ratio(left, right),
        }
    }
}

/// The heave spring's shortening per wheel travel, both wheels moving together: with its ends
/// h_L (left rocker) and h_R (right rocker, mirrored back to the vehicle frame) and their
/// velocities per wheel travel,
///
/// ```text
/// MR_heave = −d|h_L − h_R|/dz = −(h_L − h_R)·(v_L − v_R) / |h_L − h_R|
/// ```
fn heave_motion_ratio(left: &CornerMetrics, right: &CornerMetrics) -> Metric {
    let (h_left, v_left) = left.actuation.heave_end?;
    let (h_right, v_right) = right.actuation.heave_end?;
    let (h_right, v_right) = (mirror_y(h_right), mirror_y(v_right));
    let between = h_left - h_right;
    Ok(-between.dot(v_left - v_right) / between.length())
}

/// A 3-D point as the homogeneous front-view point (y, z, 1).
fn front_view(p: DVec3) -> DVec3 {
    DVec3::new(p.y, p.z, 1.0)
}

/// Mirrors a homogeneous front-view point in the centreline.
fn mirror_front_view(p: DVec3) -> DVec3 {
    DVec3::new(-p.x, p.y, p.z)
}

/// The homogeneous line through two homogeneous points, its normal (a, b) unit length.
fn line_through(a: DVec3, b: DVec3) -> DVec3 {
    let line = a.cross(b);
    line / line.xy().length()
}

/// Where two front-view lines meet: (Y, height above `ground`). When the lines coincide (for
/// example both along the ground, as with horizontal arms) the height is that of the common
/// line at the centreline and Y is undefined.
fn meet(first: DVec3, second: DVec3, ground: DVec3) -> (Metric, Metric) {
    let first = first / first.xy().length();
    let second = second / second.xy().length();
    let height_above_ground = |y: f64, z: f64| {
        let sign = if ground.y < 0.0 { -1.0 } else { 1.0 };
        sign * (ground.x * y + ground.y * z + ground.z)
    };
    let point = first.cross(second);
    if !point.is_finite() {
        return (
            Err(Undefined::ContactPatchStill),
            Err(Undefined::ContactPatchStill),
        );
    }
    if point.length() < 1e-12 {
        const COINCIDENT: Undefined = Undefined::LinesCoincide;
        if first.y.abs() < 1e-12 {
            return (Err(COINCIDENT), Err(COINCIDENT));
        }
        let z = -first.z / first.y;
        return (Err(COINCIDENT), Ok(height_above_ground(0.0, z)));
    }
    let (y, z) = (point.x / point.z, point.y / point.z);
    if !(y.is_finite() && z.is_finite()) || y.abs().max(z.abs()) > 1e4 {
        const PARALLEL: Undefined = Undefined::LinesParallel;
        return (Err(PARALLEL), Err(PARALLEL));
    }
    (Ok(y), Ok(height_above_ground(y, z)))
}

#[derive(Clone, Copy)]
struct Ackermann {
    inner: f64,
    outer: f64,
    ideal_outer: f64,
}

/// Ackermann geometry (docs/definitions.md): the inner wheel is the one on the side the car turns
/// to; the ideal outer angle satisfies `cot δo − cot δi = t / l` (t = track at the steer-axis
/// ground intercepts, l = wheelbase). Magnitudes throughout.
fn ackermann(
    steer_left: f64,
    steer_right: f64,
    track: Result<f64, Undefined>,
    wheelbase: f64,
) -> Result<Ackermann, Undefined> {
    let track = track?;
    let turning_left = steer_left + steer_right > 0.0;
    let (inner, outer) = if turning_left {
        (steer_left, steer_right)
    } else {
        (-steer_right, -steer_left)
    };
    if inner.abs() < 1e-4 || outer <= 0.0 {
        return Err(Undefined::StraightAhead);
    }
    let ideal_outer = (1.0 / (1.0 / inner.tan() + track / wheelbase)).atan();
    Ok(Ackermann {
        inner,
        outer,
        ideal_outer,
    })
}

/// Solved states of both corners at one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxleState {
    pub left: CornerState,
    pub right: CornerState,
}

/// Both corners' metrics and the axle's at one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxleStepMetrics {
    pub left: CornerMetrics,
    pub right: CornerMetrics,
    pub axle: AxleMetrics,
}

impl AxleModel {
    /// Every metric at one solved step; `design` holds the design-position metrics.
    pub fn metrics(
        &self,
        state: &AxleState,
        design: Option<&AxleStepMetrics>,
        options: &SolveOptions,
    ) -> AxleStepMetrics {
        let design_patch =
            |corner: &CornerModel| corner.contact_patch(&super::rigid_motion::Pose::IDENTITY);
        let left = CornerMetrics::from_state(
            &self.left,
            &state.left,
            &self.context,
            design_patch(&self.left),
            options,
        );
        let right = if self.symmetric && state.left == state.right {
            left
        } else {
            CornerMetrics::from_state(
                &self.right,
                &state.right,
                &self.context,
                design_patch(&self.right),
                options,
            )
        };
        let (left_design, right_design) = match design {
            Some(d) => (d.left, d.right),
            None => (left, right),
        };
        let axle = AxleMetrics::from_corners(
            &left,
            &right,
            &left_design,
            &right_design,
            self.context.wheelbase,
        );
        AxleStepMetrics { left, right, axle }
    }
}
