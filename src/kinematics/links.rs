//! The parts a corner's linkage is built from (docs/definitions.md "Hardpoint names"): rods, the
//! MacPherson strut axis, control arms, the struts (spring, damper) between the body and a
//! moving part, and what a moving point is carried by, with its position and velocity from the
//! knuckle's solved state. Left-corner frame, SI.

use glam::{DMat3, DVec3};

use super::constraint::Constraint;
use super::corner_state::CornerState;
use super::points::PointId;

/// A ball-jointed rod from a body point to a knuckle point: one distance constraint.
///
/// ```text
/// Φ = |x_k − x_b| − L,   x_k = R a + p,   x_b = b + s e_y (s = rack travel, rack-driven rods)
/// ```
/// An A-arm is two rods that share the outer ball joint.
#[derive(Clone, Debug, PartialEq)]
pub struct Rod {
    /// The rod as people name it: `lower arm front leg`, `tie rod`, `link3`.
    pub name: &'static str,
    /// Body-side point, knuckle-side point.
    pub ends: [PointId; 2],
    /// Body-side point (m) at zero rack travel.
    pub body: DVec3,
    /// Knuckle-side point (m) at the design position.
    pub knuckle: DVec3,
    /// Design length (m).
    pub length: f64,
    /// Whether the body end rides on the steering rack (moves along +Y with rack travel).
    pub rack_driven: bool,
}

impl Rod {
    /// The rod as a failure names it.
    pub fn constraint(&self) -> Constraint {
        Constraint::Rod {
            name: self.name,
            ends: self.ends,
        }
    }
}

/// MacPherson strut: the knuckle-fixed strut axis passes through the body-side top mount.
/// Two constraints:
///
/// ```text
/// Φ_i = (t − (R l + p)) · (R n_i) = 0,   i = 1, 2
/// ```
/// t = `top`, l = `lower` (design), n_1, n_2 = `normals`: unit vectors normal to the design strut
/// axis. The cylindrical joint lets the strut slide and spin; the top mount is spherical.
#[derive(Clone, Debug, PartialEq)]
pub struct StrutAxis {
    pub top: DVec3,
    pub lower: DVec3,
    pub normals: [DVec3; 2],
}

/// A control arm pivoting on the body about the axis through its two inner points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arm {
    pub front: DVec3,
    pub rear: DVec3,
    /// Outer ball joint at the design position (it also belongs to the knuckle).
    pub outer: DVec3,
}

/// A spring or damper between a body point and a moving point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Strut {
    pub upper: DVec3,
    pub lower: DVec3,
    pub mount: Carrier,
}

/// What a point that moves with the wheel is fixed to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Carrier {
    /// The knuckle (for a MacPherson strut, the strut tube is knuckle-fixed).
    Knuckle,
    /// A control arm turning about its inner pivots' axis.
    Arm(Arm),
    /// A two-ball-joint link: the point lies on its axis, `fraction` of the way from the body
    /// end to the knuckle end (a link's spin about its own axis is free, so only points on the
    /// axis are defined).
    Link {
        inner: DVec3,
        outer: DVec3,
        fraction: f64,
    },
    /// The rocker (bell crank) the pushrod turns.
    Rocker,
}

/// A point where it is now, and its velocity per metre of wheel travel.
pub type Moving = (DVec3, DVec3);

/// Position and velocity of a point fixed to a carrier other than the rocker.
///
/// On an arm the point turns with the arm about its pivot axis â (through the inner points);
/// the arm's angular rate follows from its outer ball joint o, which the knuckle carries:
///
/// ```text
/// ω_arm = â (â · (r × v_o)) / |r|²,   r = component of (o − front) normal to â
/// ```
/// On a link, a point on its axis at fraction f moves as inner + f (o − inner), velocity f v_o.
pub(crate) fn carried_by_linkage(carrier: &Carrier, point: DVec3, state: &CornerState) -> Moving {
    match *carrier {
        Carrier::Knuckle | Carrier::Rocker => {
            let p = state.pose.point(point);
            (p, state.per_travel.velocity_of(p))
        }
        Carrier::Arm(arm) => {
            let axis = (arm.rear - arm.front).normalize();
            let normal_part = |v: DVec3| v - axis * axis.dot(v);
            let outer_now = state.pose.point(arm.outer);
            let r0 = normal_part(arm.outer - arm.front);
            let r = normal_part(outer_now - arm.front);
            // The arm's rotation maps the frame (â, r̂0, â × r̂0) onto (â, r̂, â × r̂).
            let frame = |r: DVec3| {
                let r = r.normalize();
                DMat3::from_cols(axis, r, axis.cross(r))
            };
            let rotation = frame(r) * frame(r0).transpose();
            let p = arm.front + rotation * (point - arm.front);
            let v_outer = state.per_travel.velocity_of(outer_now);
            let arm_rate = axis * (axis.dot(r.cross(v_outer)) / r.length_squared());
            (p, arm_rate.cross(p - arm.front))
        }
        Carrier::Link {
            inner,
            outer,
            fraction,
        } => {
            let outer_now = state.pose.point(outer);
            (
                inner + (outer_now - inner) * fraction,
                state.per_travel.velocity_of(outer_now) * fraction,
            )
        }
    }
}
