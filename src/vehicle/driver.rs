//! The path-holding driver of the constant-radius test (ISO 4138's constant-radius method, SAE
//! J266): the steering that keeps the car on a circle of radius R while the speed rises slowly.
//!
//! The driver holds the path's curvature: its command is the kinematic steer L/R plus a
//! proportional-integral correction on the curvature error e = κ* − r/u (κ* = 1/R, faded in
//! over the first [`TURN_IN_S`] seconds so the car turns in smoothly),
//!
//! ```text
//! δ_cmd = ratio · (L κ* + k_p L e + k_i L ∫ e dt),   k_p = 2, k_i = 4 /s
//! ```
//! and the steering wheel follows the command as a second-order arm, δ̈ = ω² (δ_cmd − δ) −
//! 2ζω δ̇ (ω = 2π · 2 Hz, ζ = 0.7), so the rack's rate and acceleration are the state's own.
//! On the circle the yaw rate is u/R, so δ_sw/ratio − L r/u against a_y = u²/R is the
//! understeer the ramp steer measures, at constant radius.

use super::dynamics::{ATTITUDE, STEER, STEER_INTEGRAL, STEER_RATE, State, Steering, VELOCITY};
use crate::units::G;

/// How long the driver takes to turn in to the circle (s).
pub const TURN_IN_S: f64 = 2.0;

/// The driver's gains and arm.
const PROPORTIONAL: f64 = 2.0;
const INTEGRAL: f64 = 4.0;
const ARM_HZ: f64 = 2.0;
const ARM_DAMPING: f64 = 0.7;

/// The steering at state `x` and time `t` on a circle of `radius` (m, + to the left), for a car
/// of `wheelbase` and `ratio`, and the rates of the driver's own states (steer, steer rate,
/// the curvature error's integral).
pub fn constant_radius(
    x: &State,
    t: f64,
    radius: f64,
    wheelbase: f64,
    ratio: f64,
) -> (Steering, [f64; 3]) {
    let target = (t / TURN_IN_S).clamp(0.0, 1.0);
    let curvature = target * target * (3.0 - 2.0 * target) / radius;
    // Yaw rate and forward speed from the state (body rates through the Euler angles).
    let (phi, theta) = (x[ATTITUDE], x[ATTITUDE + 1]);
    let (q, r) = (x[super::dynamics::RATE + 1], x[super::dynamics::RATE + 2]);
    let yaw_rate = (q * phi.sin() + r * phi.cos()) / theta.cos();
    let speed = x[VELOCITY].max(1.0);
    let error = curvature - yaw_rate / speed;
    let command =
        ratio * wheelbase * (curvature + PROPORTIONAL * error + INTEGRAL * x[STEER_INTEGRAL]);
    let w = std::f64::consts::TAU * ARM_HZ;
    let acceleration = w * w * (command - x[STEER]) - 2.0 * ARM_DAMPING * w * x[STEER_RATE];
    (
        Steering {
            angle: x[STEER],
            rate: x[STEER_RATE],
            acceleration,
        },
        [x[STEER_RATE], acceleration, error],
    )
}

/// The lateral acceleration (g) a constant-radius run reaches at `speed` on `radius`: u²/(R g).
pub fn lateral_g(speed: f64, radius: f64) -> f64 {
    speed * speed / (radius * G)
}
