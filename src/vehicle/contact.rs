//! One tyre on the road at a state (docs/definitions.md "Full-vehicle simulation", "Contact"
//! and "Tyres"): its contact point down the wheel plane's radial line, the knuckle-fixed
//! contact point's velocity and the slips, the vertical force from the deflection, the forces
//! from the tyre law; and the compliance offsets of toe and camber that an axle's bushings add
//! (the equations carry them as states that follow the forces, [`super::dynamics::COMPLIANCE`]).

use glam::{DMat3, DVec3};

use super::model::{Corner, TyreLaw, radial_down};
use crate::kinematics::Side;
use crate::tyre::{SlipState, TyreForces};

/// Slips are divided by the forward speed, held at least this (m/s, VXLOW), and below it the
/// horizontal forces fade in proportion to the speed: at rest a tyre gives only F_z.
pub const LOW_SPEED: f64 = 1.0;

/// How the wheel sits and moves at this instant (body frame unless named `_world`).
#[derive(Clone, Copy, Debug)]
pub struct WheelMotion {
    /// The body's rotation and the wheel centre's world position.
    pub rotation: DMat3,
    pub centre_world: DVec3,
    /// The wheel centre from the sprung CG, its velocity (inertial, body axes) and the
    /// knuckle's angular velocity (inertial, body axes).
    pub rho: DVec3,
    pub centre_velocity: DVec3,
    pub knuckle_rate: DVec3,
    /// The wheel's spin rate about a⁺ and the tyre's lagged slips (PAC2002's relaxation states).
    pub spin: f64,
    pub lagged: (f64, f64),
}

/// What the tyre gives at this instant.
#[derive(Clone, Copy, Debug, Default)]
pub struct Contact {
    /// The contact point from the sprung CG (body frame) and from the wheel centre.
    pub point: DVec3,
    pub arm: DVec3,
    pub point_world: DVec3,
    /// The force on the wheel (body frame) and the aligning moment about the road normal.
    pub force: DVec3,
    pub moment: DVec3,
    /// The same force in W: F_x, F_y, M_z, and F_z.
    pub fx: f64,
    pub fy: f64,
    pub mz: f64,
    pub fz: f64,
    /// The slips the forces were taken at and the lag states' rates.
    pub slip_angle: f64,
    pub slip_ratio: f64,
    pub lag_rates: (f64, f64),
    pub inclination: f64,
    /// The tyre's torque about a⁺ (world spin axis · (arm × force)).
    pub spin_torque: f64,
}

/// The tyre of `corner` with its wheel's spin axis `spin` (a⁺, body frame, unit) in `motion`.
pub fn contact(corner: &Corner, spin: DVec3, motion: &WheelMotion) -> Contact {
    let rot = motion.rotation;
    let spin_world = rot * spin;
    let down_world = radial_down(spin_world);
    let radial = motion.centre_world.z / -down_world.z;
    let arm = rot.transpose() * down_world * radial;
    let point = motion.rho + arm;
    let velocity = rot * (motion.centre_velocity + motion.knuckle_rate.cross(arm));
    let x_w = spin_world.cross(DVec3::Z).normalize();
    let y_w = DVec3::Z.cross(x_w);
    let (vcx, vcy) = (velocity.dot(x_w), velocity.dot(y_w));
    let deflection =
        corner.static_load / corner.vertical_stiffness + (corner.design_radial_length - radial);
    let deflection_rate = velocity.z / down_world.z;
    let fz = (corner.vertical_stiffness * deflection + corner.vertical_damping * deflection_rate)
        .max(0.0);
    let inclination = spin_world.z.clamp(-1.0, 1.0).asin();
    let denominator = vcx.abs().max(LOW_SPEED);
    let alpha = (vcy / denominator).atan();
    let rolling_radius = match &corner.tyre {
        TyreLaw::Linear(_) => corner.design_radial_length,
        TyreLaw::Pac2002(p) => p.effective_rolling_radius(deflection.max(0.0)),
    };
    let kappa = (motion.spin * rolling_radius - vcx) / denominator;
    let (slip_angle, slip_ratio, lag_rates) = match &corner.tyre {
        TyreLaw::Linear(_) => (alpha, kappa, (0.0, 0.0)),
        TyreLaw::Pac2002(p) => {
            let (sigma_a, sigma_k) = p.relaxation_lengths(fz.max(1.0), inclination);
            let lag = |state: f64, target: f64, sigma: f64| {
                if sigma > 1e-6 {
                    (state, vcx.abs() / sigma * (target - state))
                } else {
                    (target, 0.0)
                }
            };
            let (a, a_rate) = lag(motion.lagged.0, alpha, sigma_a);
            let (k, k_rate) = lag(motion.lagged.1, kappa, sigma_k);
            (a, k, (a_rate, k_rate))
        }
    };
    let slip = SlipState {
        fz,
        slip_angle,
        slip_ratio,
        inclination,
        side: corner.side,
    };
    let TyreForces { fx, fy, mz } = match &corner.tyre {
        TyreLaw::Linear(t) => t.forces(&slip),
        TyreLaw::Pac2002(p) => p.forces(&slip),
    };
    // Below VXLOW the horizontal forces fade with the speed (camber thrust needs rolling).
    let fade = (vcx.abs() / LOW_SPEED).min(1.0);
    let (fx, fy, mz) = (fx * fade, fy * fade, mz * fade);
    let force_world = x_w * fx + y_w * fy + DVec3::Z * fz;
    Contact {
        point,
        arm,
        point_world: motion.centre_world + down_world * radial,
        force: rot.transpose() * force_world,
        moment: rot.transpose() * DVec3::Z * mz,
        fx,
        fy,
        mz,
        fz,
        slip_angle,
        slip_ratio,
        lag_rates,
        inclination,
        spin_torque: spin_world.dot((rot * arm).cross(force_world)),
    }
}

/// An axle's compliance at its static load, from the K&C rig: toe per lateral force (outward
/// on each wheel), per longitudinal force, per aligning moment, camber per lateral force
/// (rad/N, rad/(N·m); toe + in, camber + top out, the rig's left-wheel gradients applied to
/// each wheel mirrored).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ComplianceOffsets {
    pub steer_per_lateral: f64,
    pub steer_per_longitudinal: f64,
    pub steer_per_aligning: f64,
    pub camber_per_lateral: f64,
}

impl ComplianceOffsets {
    /// The toe and camber (rad) the tyre's forces `c` comply the wheel by: Δtoe = e_y F_y,out +
    /// e_x F_x + e_z M_z, Δcamber = c_y F_y,out, F_y,out and M_z mirrored on the right wheel.
    pub fn offsets(&self, side: Side, c: &Contact) -> (f64, f64) {
        let mirror = if side == Side::Left { 1.0 } else { -1.0 };
        let toe = self.steer_per_lateral * mirror * c.fy
            + self.steer_per_longitudinal * c.fx
            + self.steer_per_aligning * mirror * c.mz;
        (toe, self.camber_per_lateral * mirror * c.fy)
    }

    /// The spin axis a⁺ (body frame) turned by a toe and a camber: toe about the body's z,
    /// camber about its x.
    pub fn turned(side: Side, spin: DVec3, (toe, camber): (f64, f64)) -> DVec3 {
        let mirror = if side == Side::Left { 1.0 } else { -1.0 };
        // Toe-in turns a left wheel's heading toward −y (about −z), a right one's toward +y;
        // camber top-out leans a left wheel's top to +y (about −x), a right one's to −y.
        let turn = DMat3::from_rotation_z(-mirror * toe) * DMat3::from_rotation_x(-mirror * camber);
        (turn * spin).normalize()
    }
}
