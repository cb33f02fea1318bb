//! Rigid-body pose of the knuckle and its instantaneous twist, both in the vehicle frame.

use glam::{DMat3, DVec3};

/// Instantaneous motion of a rigid body, per unit of some input (a metre of travel, a metre of
/// rack), in the vehicle frame.
///
/// ```text
/// v(x) = v0 + ω × x
/// ```
/// `omega` (ω) is the angular velocity (rad per unit input), `velocity_at_origin` (v0) the
/// velocity of the body-fixed point at the vehicle origin (m per unit input). This is the
/// spatial twist of Featherstone, "Rigid Body Dynamics Algorithms" (2008), ch. 2.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Twist {
    pub omega: DVec3,
    pub velocity_at_origin: DVec3,
}

impl Twist {
    /// The twist from the six unknowns of the solver, ordered `[ωx, ωy, ωz, v0x, v0y, v0z]`.
    pub fn from_array(x: &[f64; 6]) -> Twist {
        Twist {
            omega: DVec3::new(x[0], x[1], x[2]),
            velocity_at_origin: DVec3::new(x[3], x[4], x[5]),
        }
    }

    /// Velocity of the body-fixed point now at `x`.
    pub fn velocity_of(&self, x: DVec3) -> DVec3 {
        self.velocity_at_origin + self.omega.cross(x)
    }

    /// The twist times a scalar.
    pub(crate) fn scaled(&self, k: f64) -> Twist {
        Twist {
            omega: self.omega * k,
            velocity_at_origin: self.velocity_at_origin * k,
        }
    }

    /// Sum of two twists.
    pub fn plus(&self, other: &Twist) -> Twist {
        Twist {
            omega: self.omega + other.omega,
            velocity_at_origin: self.velocity_at_origin + other.velocity_at_origin,
        }
    }

    /// The instantaneous screw axis: a point on it and its unit direction (along ω).
    ///
    /// ```text
    /// r = (ω × v0) / |ω|²,   direction = ω / |ω|
    /// ```
    /// (the point where the velocity is parallel to ω). `None` when |ω| is below
    /// `min_rate`: the motion is a pure translation and the axis lies at infinity.
    pub(crate) fn screw_axis(&self, min_rate: f64) -> Option<(DVec3, DVec3)> {
        let rate_sq = self.omega.length_squared();
        if rate_sq <= min_rate * min_rate {
            return None;
        }
        let point = self.omega.cross(self.velocity_at_origin) / rate_sq;
        Some((point, self.omega / rate_sq.sqrt()))
    }
}

/// Pose of a rigid body: maps a point given at the design position to where it is now.
///
/// ```text
/// x_now = R · x_design + p
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub rotation: DMat3,
    pub translation: DVec3,
}

impl Pose {
    /// The design position.
    pub const IDENTITY: Pose = Pose {
        rotation: DMat3::IDENTITY,
        translation: DVec3::ZERO,
    };

    /// Where the body point that was at `design_point` is now.
    pub fn point(&self, design_point: DVec3) -> DVec3 {
        self.rotation * design_point + self.translation
    }

    /// A body-fixed direction, now.
    pub fn vector(&self, design_vector: DVec3) -> DVec3 {
        self.rotation * design_vector
    }

    /// The pose after a finite displacement by `twist` (one unit of it), by the exponential map
    /// of the rotation (Rodrigues) and the translation of the origin point:
    ///
    /// ```text
    /// R' = exp([ω]×) R,   p' = exp([ω]×) p + v0
    /// ```
    /// To first order every point moves by v0 + ω × x, which is what Newton's method assumes.
    pub(crate) fn displaced(&self, twist: &Twist) -> Pose {
        let angle = twist.omega.length();
        let step = if angle > 1e-300 {
            DMat3::from_axis_angle(twist.omega / angle, angle)
        } else {
            DMat3::IDENTITY
        };
        Pose {
            rotation: orthonormalized(step * self.rotation),
            translation: step * self.translation + twist.velocity_at_origin,
        }
    }
}

/// Gram-Schmidt on the columns, so rounding never accumulates into a shear of the knuckle.
fn orthonormalized(m: DMat3) -> DMat3 {
    let x = m.x_axis.normalize();
    let y = (m.y_axis - x * x.dot(m.y_axis)).normalize();
    DMat3::from_cols(x, y, x.cross(y))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn screw_axis_of_rotation_about_offset_axis() {
        // Rotation about the line through (0, 2, 0) parallel to X: v0 = -ω × c.
        let omega = DVec3::new(0.5, 0.0, 0.0);
        let c = DVec3::new(0.0, 2.0, 0.0);
        let twist = Twist {
            omega,
            velocity_at_origin: -omega.cross(c),
        };
        let (point, dir) = twist.screw_axis(1e-12).expect("rotating");
        assert!((point - c).length() < 1e-12, "{point}");
        assert!((dir - DVec3::X).length() < 1e-12);
        assert!(twist.velocity_of(c).length() < 1e-12);
    }

    #[test]
    fn translation_has_no_screw_axis() {
        let twist = Twist {
            omega: DVec3::ZERO,
            velocity_at_origin: DVec3::Z,
        };
        assert!(twist.screw_axis(1e-9).is_none());
    }

    #[test]
    fn displacement_is_rigid_and_first_order_correct() {
        let twist = Twist {
            omega: DVec3::new(0.01, -0.02, 0.005),
            velocity_at_origin: DVec3::new(0.001, 0.002, -0.003),
        };
        let pose = Pose::IDENTITY.displaced(&twist);
        let a = DVec3::new(0.3, 0.7, 0.2);
        let b = DVec3::new(-0.1, 0.6, 0.5);
        let moved = (pose.point(a) - pose.point(b)).length();
        assert!((moved - (a - b).length()).abs() < 1e-15);
        // Second-order agreement with the linear velocity field.
        let linear = a + twist.velocity_of(a);
        assert!((pose.point(a) - linear).length() < 1e-3);
    }
}
