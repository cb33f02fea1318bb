//! What the solved knuckle drives (docs/definitions.md "Hardpoint names"): points carried by an arm,
//! a link or a rocker; levers turned by a rod (the rocker by its pushrod or pullrod, the
//! anti-roll bar's levers by their drop links); the half shaft's CV joints.
//!
//! None of these adds a constraint to the corner: each is a one-degree-of-freedom closure
//! solved in closed form from the knuckle's pose, and differentiated implicitly from the
//! knuckle's twist (the constraint Jacobian's solution), never by differencing poses. Left
//! frame, SI, rates per metre of wheel travel.

use glam::{DMat3, DVec3};

use super::corner_state::CornerState;
use super::links::{Carrier, Moving};
use super::undefined::Undefined;

/// A body-side axis that a lever turns about, and the rod that turns it: the rod joins
/// `driver` (on `driver_on`, moving with the wheel) to `tip` (on the lever); its length is held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lever {
    /// A point on the axis (body).
    pub pivot: DVec3,
    /// Unit direction of the axis; angles are right-handed about it.
    pub axis: DVec3,
    /// The hardpoint that gives the axis's direction (`rocker_axis`, `arb_axis`), if given.
    pub axis_point: Option<DVec3>,
    /// The rod's end on the lever, at the design position.
    pub tip: DVec3,
    /// The rod's other end, at the design position.
    pub driver: DVec3,
    pub driver_on: Carrier,
    /// The rod's length (m).
    pub rod_length: f64,
    /// Which of the two assemblies of the closure (±1): the one through the design position.
    branch: f64,
}

/// A lever's angle from the design position (rad, right-handed about its axis) and its rate
/// per metre of wheel travel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LeverState {
    pub angle: f64,
    pub rate: f64,
}

impl LeverState {
    /// The design position, not moving (where a lever that cannot be assembled is drawn).
    pub const DESIGN: LeverState = LeverState {
        angle: 0.0,
        rate: 0.0,
    };
}

/// The closure of a lever, split as the closed form needs it: the tip's offset from the axis
/// (`radial`, ⊥ axis) and along it (`along`), and `tangent` = axis × radial.
struct LeverFrame {
    along: DVec3,
    radial: DVec3,
    tangent: DVec3,
}

impl Lever {
    /// A lever about the axis through `pivot` along `axis` (need not be unit; `axis_point` the
    /// hardpoint that gave it, if one did), turned by the rod from `driver` to `tip`. `None`
    /// when the axis has no length or the tip lies on it.
    pub(crate) fn new(
        pivot: DVec3,
        (axis, axis_point): (DVec3, Option<DVec3>),
        tip: DVec3,
        driver: DVec3,
        driver_on: Carrier,
    ) -> Option<Lever> {
        let axis = axis.try_normalize()?;
        let mut lever = Lever {
            pivot,
            axis,
            axis_point,
            tip,
            driver,
            driver_on,
            rod_length: (tip - driver).length(),
            branch: 1.0,
        };
        if lever.frame().radial.length() < 1e-6 {
            return None;
        }
        // The root through the design position: θ = 0 there.
        let mut at_design = |branch| {
            lever.branch = branch;
            lever.angle(driver).map_or(f64::INFINITY, f64::abs)
        };
        let (plus, minus) = (at_design(1.0), at_design(-1.0));
        lever.branch = if plus <= minus { 1.0 } else { -1.0 };
        Some(lever)
    }

    fn frame(&self) -> LeverFrame {
        let r = self.tip - self.pivot;
        let along = self.axis * self.axis.dot(r);
        let radial = r - along;
        LeverFrame {
            along,
            radial,
            tangent: self.axis.cross(radial),
        }
    }

    /// The lever's radius: the tip's distance from the axis (m).
    pub fn radius(&self) -> f64 {
        self.frame().radial.length()
    }

    /// The angle that keeps the rod's length with its driven end at `driver_now`.
    ///
    /// The tip turns as p(θ) = pivot + along + cos θ·radial + sin θ·tangent, so with
    /// d = driver − pivot − along the closure |p(θ) − driver|² = L² reads
    ///
    /// ```text
    /// A cos θ + B sin θ = C,   A = radial·d,  B = tangent·d,  C = (|radial|² + |d|² − L²) / 2
    /// θ = atan2(B, A) ± acos(C / √(A² + B²))
    /// ```
    /// the sign being the design's branch.
    fn angle(&self, driver_now: DVec3) -> Result<f64, Undefined> {
        let f = self.frame();
        let d = driver_now - self.pivot - f.along;
        let (a, b) = (f.radial.dot(d), f.tangent.dot(d));
        let c = (f.radial.length_squared() + d.length_squared() - self.rod_length.powi(2)) / 2.0;
        let rho = a.hypot(b);
        if rho < 1e-12 || (c / rho).abs() > 1.0 + 1e-12 {
            return Err(Undefined::RodCannotReach);
        }
        let theta = b.atan2(a) + self.branch * (c / rho).clamp(-1.0, 1.0).acos();
        Ok(wrap(theta))
    }

    /// The angle and its rate with the rod's driven end at `driven` (position, velocity).
    ///
    /// Differentiating the closure f(θ, q) = |p(θ) − q|² − L² = 0 (implicit function theorem):
    ///
    /// ```text
    /// dθ/dz = (p − q)·q̇ / ((p − q)·(a × (p − pivot)))
    /// ```
    /// undefined where the denominator vanishes: the rod along the tip's path (a dead point).
    pub fn solve(&self, (driven, driven_rate): Moving) -> Result<LeverState, Undefined> {
        let angle = self.angle(driven)?;
        let tip = self.pivot + DMat3::from_axis_angle(self.axis, angle) * (self.tip - self.pivot);
        let rod = tip - driven;
        let path = self.axis.cross(tip - self.pivot);
        let denominator = rod.dot(path);
        if denominator.abs() <= 1e-9 * rod.length() * path.length() {
            return Err(Undefined::LeverAtDeadPoint);
        }
        Ok(LeverState {
            angle,
            rate: rod.dot(driven_rate) / denominator,
        })
    }

    /// A point fixed to the lever (design position `point`) at `state`.
    pub fn carry(&self, point: DVec3, state: &LeverState) -> Moving {
        let now =
            self.pivot + DMat3::from_axis_angle(self.axis, state.angle) * (point - self.pivot);
        (now, (self.axis * state.rate).cross(now - self.pivot))
    }
}

/// An angle wrapped to (−π, π].
fn wrap(theta: f64) -> f64 {
    let turn = std::f64::consts::TAU;
    let t = theta.rem_euclid(turn);
    if t > std::f64::consts::PI {
        t - turn
    } else {
        t
    }
}

/// The half shaft: inner CV joint on the body, outer on the knuckle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriveShaft {
    pub inner: DVec3,
    /// At the design position (knuckle-fixed).
    pub outer: DVec3,
    /// Design length (m).
    pub length: f64,
}

/// The half shaft's joint angles and plunge at a pose (docs/definitions.md): the inner angle between
/// the shaft and the differential's output axis (vehicle Y, outboard), the outer between the
/// shaft and the wheel's spin axis, plunge = length − design length (+ = longer).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShaftAngles {
    pub inner: f64,
    pub outer: f64,
    pub plunge: f64,
}

impl DriveShaft {
    /// Angles and plunge with the knuckle at `state`, `spin` its unit spin axis there.
    pub fn angles(&self, state: &CornerState, spin: DVec3) -> ShaftAngles {
        let shaft = state.pose.point(self.outer) - self.inner;
        let length = shaft.length();
        let unit = shaft / length;
        ShaftAngles {
            inner: unit.angle_between(DVec3::Y),
            outer: unit.angle_between(spin),
            plunge: length - self.length,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A lever of radius 0.1 about +X through the origin, its tip straight up, driven by a
    /// vertical rod from below: raising the driver by h turns it by asin(h/r)… to first order
    /// h/r, and the closed form keeps the rod's length exactly.
    #[test]
    fn a_lever_keeps_its_rod_length_and_its_rate_is_the_implicit_derivative() {
        let lever = Lever::new(
            DVec3::ZERO,
            (DVec3::X, None),
            DVec3::new(0.0, 0.1, 0.0),
            DVec3::new(0.0, 0.1, -0.3),
            Carrier::Knuckle,
        )
        .unwrap();
        assert!((lever.radius() - 0.1).abs() < 1e-15);
        let at_design = lever.solve((lever.driver, DVec3::Z)).unwrap();
        assert!(at_design.angle.abs() < 1e-12);
        // Tip velocity r θ̇ along +Z (θ about +X turns +Y toward +Z) equals the driver's.
        assert!((at_design.rate - 10.0).abs() < 1e-9, "{}", at_design.rate);
        for h in [-0.05, -0.01, 0.02, 0.06] {
            let driven = lever.driver + DVec3::Z * h;
            let state = lever.solve((driven, DVec3::Z)).unwrap();
            let (tip, _) = lever.carry(lever.tip, &state);
            assert!(((tip - driven).length() - 0.3).abs() < 1e-12);
            // The rate against a central difference of the closed form.
            let e = 1e-6;
            let up = lever.angle(driven + DVec3::Z * e).unwrap();
            let down = lever.angle(driven - DVec3::Z * e).unwrap();
            assert!((state.rate - (up - down) / (2.0 * e)).abs() < 1e-6 * state.rate.abs());
        }
        assert_eq!(
            lever.solve((lever.driver + DVec3::Z * 1.0, DVec3::Z)),
            Err(Undefined::RodCannotReach)
        );
    }

    #[test]
    fn a_lever_on_its_axis_or_about_no_axis_is_refused() {
        let tip = DVec3::new(0.2, 0.0, 0.0);
        assert!(
            Lever::new(
                DVec3::ZERO,
                (DVec3::X, None),
                tip,
                DVec3::Z,
                Carrier::Knuckle
            )
            .is_none()
        );
        assert!(
            Lever::new(
                DVec3::ZERO,
                (DVec3::ZERO, None),
                DVec3::Y,
                DVec3::Z,
                Carrier::Knuckle
            )
            .is_none()
        );
    }

    #[test]
    fn angles_wrap_to_the_half_open_turn() {
        assert!((wrap(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((wrap(-0.1) + 0.1).abs() < 1e-15);
    }
}
