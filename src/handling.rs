//! Handling response: the linear three-degree-of-freedom (lateral, yaw, roll) vehicle model at
//! constant forward speed, its steady state, frequency response and a fixed-step RK4 time
//! simulation. Pure; the roll steer, roll camber, roll stiffness and damping it is given come
//! from the kinematics and the ride/roll module.
//!
//! Frame and symbols (SI; ISO 8855 body axes, + lateral = left, + yaw = left, + roll = body
//! leans right): u forward speed; v lateral velocity; r yaw rate; φ roll angle; p = φ̇;
//! δ road-wheel steer angle = δ_sw / steering ratio; m total mass; m_s sprung mass; h height
//! of the sprung CG above the roll axis; a, b CG to front and rear axle; I_z yaw inertia;
//! I_x sprung roll inertia about the roll axis; I_xz roll-yaw product; C_f, C_r axle cornering
//! stiffnesses (N/rad); ε_f, ε_r roll steer (rad of axle steer per rad of roll, + = steers
//! left); G_f, G_r axle lateral force per rad of roll from camber (N/rad); K_φ, C_φ roll
//! stiffness and damping. Sources: Segel, "Theoretical prediction and experimental
//! substantiation of the response of the automobile to steering control" (IMechE 1956);
//! Mimuro et al., SAE 901734 (1990) for the 0.5 Hz indices; Milliken RCVD ch. 5.
//!
//! Equations, x = [v, r, φ, p]:
//! ```text
//! m (v̇ + u r) − m_s h ṗ            = F_f + F_r
//! I_z ṙ − I_xz ṗ                   = a F_f − b F_r
//! I_x ṗ − I_xz ṙ − m_s h (v̇ + u r) = (m_s g h − K_φ) φ − C_φ p
//! F_f = C_f (δ + ε_f φ − (v + a r)/u) + G_f φ,   F_r = C_r (ε_r φ − (v − b r)/u) + G_r φ
//! ```

use nalgebra::{Complex, Matrix4, Vector4};

use crate::ride::G;
use crate::units::{Unit, mps_to_kph, rad_to_deg};

/// One axle's tyre and roll-steer data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxleHandling {
    /// Effective cornering stiffness of the axle (N/rad, both tyres).
    pub cornering_stiffness: f64,
    /// Roll steer ε (rad/rad).
    pub roll_steer: f64,
    /// Lateral force per rad of roll from camber (N/rad).
    pub roll_camber_force: f64,
}

/// The vehicle for the handling model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandlingModel {
    pub speed: f64,
    pub mass: f64,
    pub sprung_mass: f64,
    pub roll_arm: f64,
    pub a: f64,
    pub b: f64,
    pub yaw_inertia: f64,
    /// Sprung roll inertia about the roll axis.
    pub roll_inertia: f64,
    pub product_inertia: f64,
    pub roll_stiffness: f64,
    pub roll_damping: f64,
    pub steering_ratio: f64,
    pub front: AxleHandling,
    pub rear: AxleHandling,
}

/// The state-space form ẋ = A x + B δ_sw, and the lateral-acceleration output row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateSpace {
    pub a: Matrix4<f64>,
    pub b: Vector4<f64>,
}

/// Why the model cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HandlingError {
    #[error("{what} must be positive (got {value})")]
    NotPositive { what: &'static str, value: f64 },
    #[error("the mass matrix is singular: check the inertias")]
    Singular,
}

/// One frequency of the response to steering-wheel angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ResponsePoint {
    pub frequency: f64,
    /// Yaw rate per steering-wheel angle (1/s) and its phase (deg).
    pub yaw_rate_gain: f64,
    pub yaw_rate_phase: f64,
    /// Lateral acceleration per steering-wheel angle ((m/s²)/rad) and phase (deg).
    pub lateral_acceleration_gain: f64,
    pub lateral_acceleration_phase: f64,
    /// Roll angle per steering-wheel angle (rad/rad) and phase (deg).
    pub roll_angle_gain: f64,
    pub roll_angle_phase: f64,
}

impl ResponsePoint {
    /// Delay of a response from its phase: t = −phase / 360 / f.
    pub fn delay(phase_deg: f64, frequency: f64) -> f64 {
        -phase_deg / 360.0 / frequency
    }
}

impl HandlingModel {
    /// The state-space matrices (see the module doc for the equations).
    ///
    /// # Errors
    /// [`HandlingError`] for a non-positive speed, mass or inertia, or a singular mass matrix.
    pub fn state_space(&self) -> Result<StateSpace, HandlingError> {
        for (what, value) in [
            ("speed", self.speed),
            ("mass", self.mass),
            ("yaw inertia", self.yaw_inertia),
            ("roll inertia", self.roll_inertia),
            ("steering ratio", self.steering_ratio),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(HandlingError::NotPositive { what, value });
            }
        }
        let (u, a, b) = (self.speed, self.a, self.b);
        let (cf, cr) = (
            self.front.cornering_stiffness,
            self.rear.cornering_stiffness,
        );
        let msh = self.sprung_mass * self.roll_arm;
        // Rows: lateral, yaw, roll angle, roll rate (the module doc's equations).
        #[rustfmt::skip]
        let mass = Matrix4::new(
            self.mass, 0.0, 0.0, -msh,
            0.0, self.yaw_inertia, 0.0, -self.product_inertia,
            0.0, 0.0, 1.0, 0.0,
            -msh, -self.product_inertia, 0.0, self.roll_inertia,
        );
        // Lateral force per unit roll at each axle: roll steer through the tyre, and camber.
        let roll_f = cf * self.front.roll_steer + self.front.roll_camber_force;
        let roll_r = cr * self.rear.roll_steer + self.rear.roll_camber_force;
        #[rustfmt::skip]
        let stiffness = Matrix4::new(
            -(cf + cr) / u, -self.mass * u - (a * cf - b * cr) / u, roll_f + roll_r, 0.0,
            -(a * cf - b * cr) / u, -(a * a * cf + b * b * cr) / u, a * roll_f - b * roll_r, 0.0,
            0.0, 0.0, 0.0, 1.0,
            0.0, msh * u, msh * G - self.roll_stiffness, -self.roll_damping,
        );
        let input = Vector4::new(cf, a * cf, 0.0, 0.0) / self.steering_ratio;
        let inverse = mass.try_inverse().ok_or(HandlingError::Singular)?;
        Ok(StateSpace {
            a: inverse * stiffness,
            b: inverse * input,
        })
    }

    /// Steady-state gains per rad of steering-wheel angle: (yaw rate (1/s), lateral
    /// acceleration ((m/s²)), roll angle (rad)), from 0 = A x + B.
    ///
    /// # Errors
    /// As [`HandlingModel::state_space`], or [`HandlingError::Singular`] past the critical speed.
    pub(crate) fn steady_state(&self) -> Result<(f64, f64, f64), HandlingError> {
        let ss = self.state_space()?;
        let x = ss.a.lu().solve(&(-ss.b)).ok_or(HandlingError::Singular)?;
        Ok((x[1], self.speed * x[1], x[2]))
    }

    /// Understeer gradient (rad per m/s² of lateral acceleration), on the road-wheel basis:
    /// δ = δ_sw / steering ratio = L r / u + K a_y, from the steady state (+ = understeer).
    ///
    /// # Errors
    /// As [`HandlingModel::steady_state`].
    pub(crate) fn understeer_gradient(&self) -> Result<f64, HandlingError> {
        let (r, ay, _) = self.steady_state()?;
        let delta = 1.0 / self.steering_ratio;
        Ok((delta - (self.a + self.b) * r / self.speed) / ay)
    }

    /// The response at `frequency` (Hz): H(jω) = C (jωI − A)⁻¹ B + D for yaw rate, lateral
    /// acceleration (v̇ + u r: C = A_v + u e_r, D = B_v) and roll angle.
    ///
    /// # Errors
    /// As [`HandlingModel::state_space`].
    pub fn response(&self, frequency: f64) -> Result<ResponsePoint, HandlingError> {
        let ss = self.state_space()?;
        let omega = 2.0 * std::f64::consts::PI * frequency;
        let jw = Complex::new(0.0, omega);
        let system = Matrix4::<Complex<f64>>::identity() * jw - ss.a.map(|x| Complex::new(x, 0.0));
        let x = system
            .lu()
            .solve(&ss.b.map(|x| Complex::new(x, 0.0)))
            .ok_or(HandlingError::Singular)?;
        let yaw = x[1];
        let v_dot = jw * x[0];
        let lateral = v_dot + Complex::new(self.speed, 0.0) * x[1];
        let roll = x[2];
        let phase = |c: Complex<f64>| rad_to_deg(c.im.atan2(c.re));
        Ok(ResponsePoint {
            frequency,
            yaw_rate_gain: yaw.norm(),
            yaw_rate_phase: phase(yaw),
            lateral_acceleration_gain: lateral.norm(),
            lateral_acceleration_phase: phase(lateral),
            roll_angle_gain: roll.norm(),
            roll_angle_phase: phase(roll),
        })
    }

    /// Integrates ẋ = A x + B δ_sw(t) with fixed-step fourth-order Runge-Kutta from rest;
    /// returns (t, x, lateral acceleration) at every step.
    ///
    /// # Errors
    /// As [`HandlingModel::state_space`].
    pub fn simulate(
        &self,
        steer: impl Fn(f64) -> f64,
        dt: f64,
        duration: f64,
    ) -> Result<Vec<(f64, Vector4<f64>, f64)>, HandlingError> {
        let ss = self.state_space()?;
        let f = |t: f64, x: &Vector4<f64>| ss.a * x + ss.b * steer(t);
        let steps = (duration / dt).ceil() as usize;
        let mut x = Vector4::zeros();
        let mut out = Vec::with_capacity(steps + 1);
        for k in 0..=steps {
            let t = k as f64 * dt;
            let xdot = f(t, &x);
            out.push((t, x, xdot[0] + self.speed * x[1]));
            let k1 = xdot;
            let k2 = f(t + dt / 2.0, &(x + k1 * (dt / 2.0)));
            let k3 = f(t + dt / 2.0, &(x + k2 * (dt / 2.0)));
            let k4 = f(t + dt, &(x + k3 * dt));
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
        }
        Ok(out)
    }
}

/// A swept-sine (linear chirp) steering-wheel input of `amplitude` (rad) from `f0` to `f1` Hz
/// over `duration` s, and the instantaneous frequency at time t:
///
/// ```text
/// δ_sw(t) = A sin(2π (f0 t + (f1 − f0) t² / (2T))),   f(t) = f0 + (f1 − f0) t / T
/// ```
pub fn swept_sine(
    amplitude: f64,
    f0: f64,
    f1: f64,
    duration: f64,
) -> (impl Fn(f64) -> f64, impl Fn(f64) -> f64) {
    let rate = (f1 - f0) / duration;
    (
        move |t: f64| {
            amplitude * (2.0 * std::f64::consts::PI * (f0 * t + 0.5 * rate * t * t)).sin()
        },
        move |t: f64| f0 + rate * t,
    )
}

/// Everything the handling command and panel report.
#[derive(Clone, Debug, PartialEq)]
pub struct HandlingReport {
    pub speed: f64,
    /// Understeer gradient (rad per m/s²).
    pub understeer_gradient: f64,
    /// Characteristic speed sqrt(L / K) for an understeering car, critical speed sqrt(−L / K)
    /// for an oversteering one (m/s); `None` for neutral steer.
    pub characteristic_speed: Option<f64>,
    pub critical_speed: Option<f64>,
    /// Steady-state yaw rate per steering-wheel angle (1/s).
    pub yaw_rate_gain: f64,
    /// Steady-state sideslip per steering-wheel angle (rad/rad).
    pub sideslip_gain: f64,
    /// Steady-state roll angle per lateral acceleration (rad per m/s²).
    pub roll_gradient: f64,
    /// Frequency response from 0.05 to 4 Hz.
    pub response: Vec<ResponsePoint>,
    /// At 0.5 Hz.
    pub at_half_hz: ResponsePoint,
    /// Frequency of the yaw-rate gain's peak (Hz), located on the continuous response to
    /// 1e-6 Hz, and that gain over the steady-state gain; `None` when the gain has no peak
    /// between 0.05 and 4 Hz (it only falls, or still rises at 4 Hz).
    pub yaw_rate_resonance: Option<f64>,
    pub yaw_rate_peak_ratio: Option<f64>,
}

/// The frequencies of the response: 0.05 to 4 Hz, 80 points evenly spaced in log f.
pub(crate) fn response_frequencies() -> Vec<f64> {
    let (lo, hi, n) = (0.05f64, 4.0f64, 80);
    (0..n)
        .map(|k| lo * (hi / lo).powf(k as f64 / (n - 1) as f64))
        .collect()
}

impl HandlingModel {
    /// The full report.
    ///
    /// # Errors
    /// As [`HandlingModel::state_space`].
    pub fn report(&self) -> Result<HandlingReport, HandlingError> {
        let (r, ay, phi) = self.steady_state()?;
        let ss = self.state_space()?;
        let x = ss.a.lu().solve(&(-ss.b)).ok_or(HandlingError::Singular)?;
        let k = self.understeer_gradient()?;
        let l = self.a + self.b;
        let response = response_frequencies()
            .into_iter()
            .map(|f| self.response(f))
            .collect::<Result<Vec<_>, _>>()?;
        let peak = self.yaw_rate_peak(&response)?;
        Ok(HandlingReport {
            speed: self.speed,
            understeer_gradient: k,
            characteristic_speed: (k > 1e-12).then(|| (l / k).sqrt()),
            critical_speed: (k < -1e-12).then(|| (-l / k).sqrt()),
            yaw_rate_gain: r,
            sideslip_gain: x[0] / self.speed,
            roll_gradient: phi / ay,
            at_half_hz: self.response(0.5)?,
            yaw_rate_resonance: peak.map(|p| p.frequency),
            yaw_rate_peak_ratio: peak.map(|p| p.yaw_rate_gain / r.abs()),
            response,
        })
    }
}

impl HandlingModel {
    /// The yaw-rate gain's interior maximum: bracketed by the sampled `response` (a sample
    /// higher than both neighbours), then refined by golden-section search in log f on the
    /// continuous |r/δ_sw|(f) to 1e-6 Hz. `None` when the largest sample is an end point.
    ///
    /// Source: Kiefer (1953), golden-section search; Press et al., Numerical Recipes §10.2.
    fn yaw_rate_peak(
        &self,
        response: &[ResponsePoint],
    ) -> Result<Option<ResponsePoint>, HandlingError> {
        let Some(best) = (0..response.len()).max_by(|&i, &j| {
            response[i]
                .yaw_rate_gain
                .total_cmp(&response[j].yaw_rate_gain)
        }) else {
            return Ok(None);
        };
        if best == 0 || best + 1 == response.len() {
            return Ok(None);
        }
        let gain = |log_f: f64| self.response(log_f.exp()).map(|p| p.yaw_rate_gain);
        let ratio = 0.5 * (5f64.sqrt() - 1.0);
        let (mut lo, mut hi) = (
            response[best - 1].frequency.ln(),
            response[best + 1].frequency.ln(),
        );
        let mut x1 = hi - ratio * (hi - lo);
        let mut x2 = lo + ratio * (hi - lo);
        let (mut g1, mut g2) = (gain(x1)?, gain(x2)?);
        // Until the bracket in f (not log f) is below 1e-7 Hz.
        while hi.exp() - lo.exp() > 1e-7 {
            if g1 < g2 {
                lo = x1;
                x1 = x2;
                g1 = g2;
                x2 = lo + ratio * (hi - lo);
                g2 = gain(x2)?;
            } else {
                hi = x2;
                x2 = x1;
                g2 = g1;
                x1 = hi - ratio * (hi - lo);
                g1 = gain(x1)?;
            }
        }
        self.response((0.5 * (lo + hi)).exp()).map(Some)
    }
}

/// Roll angle per lateral acceleration at a response point, in deg/g.
pub fn roll_per_g(p: &ResponsePoint) -> f64 {
    rad_to_deg(p.roll_angle_gain / p.lateral_acceleration_gain * G)
}

figure_table! {
    /// The handling report's figures (`handling.understeer_gradient_deg_per_g`, the 0.5 Hz
    /// indices under `at_0_5_hz.`), in the `handling` command's order.
    HandlingFigure of HandlingReport {
        Speed => ("speed_kph", Unit::Kph, "speed", |r| Some(mps_to_kph(r.speed))),
        UndersteerGradient => ("understeer_gradient_deg_per_g", Unit::Si("deg/g"), "understeer gradient", |r| Some(rad_to_deg(r.understeer_gradient * G))),
        CharacteristicSpeed => ("characteristic_speed_kph", Unit::Kph, "characteristic speed", |r| r.characteristic_speed.map(mps_to_kph)),
        CriticalSpeed => ("critical_speed_kph", Unit::Kph, "critical speed", |r| r.critical_speed.map(mps_to_kph)),
        YawRateGainSteady => ("yaw_rate_gain_steady_per_s", Unit::Si("1/s"), "steady yaw-rate gain", |r| Some(r.yaw_rate_gain)),
        SideslipGainSteady => ("sideslip_gain_steady", Unit::Si(""), "steady sideslip gain", |r| Some(r.sideslip_gain)),
        RollGradient => ("roll_gradient_deg_per_g", Unit::Si("deg/g"), "roll gradient", |r| Some(rad_to_deg(r.roll_gradient * G))),
        YawRateResonance => ("yaw_rate_resonance_hz", Unit::Si("Hz"), "yaw-rate resonance", |r| r.yaw_rate_resonance),
        YawRatePeakRatio => ("yaw_rate_peak_ratio", Unit::Si(""), "yaw-rate peak ratio", |r| r.yaw_rate_peak_ratio),
        YawRateGainHalfHz => ("at_0_5_hz.yaw_rate_gain_per_s", Unit::Si("1/s"), "0.5 Hz yaw-rate gain", |r| Some(r.at_half_hz.yaw_rate_gain)),
        RollAngleGainHalfHz => ("at_0_5_hz.roll_angle_gain_deg_per_g", Unit::Si("deg/g"), "0.5 Hz roll-angle gain", |r| Some(roll_per_g(&r.at_half_hz))),
        LateralAccelerationDelayHalfHz => ("at_0_5_hz.lateral_acceleration_delay_s", Unit::Si("s"), "0.5 Hz lateral-acceleration delay", |r| Some(ResponsePoint::delay(r.at_half_hz.lateral_acceleration_phase, r.at_half_hz.frequency))),
        YawRateDelayHalfHz => ("at_0_5_hz.yaw_rate_delay_s", Unit::Si("s"), "0.5 Hz yaw-rate delay", |r| Some(ResponsePoint::delay(r.at_half_hz.yaw_rate_phase, r.at_half_hz.frequency))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn car() -> HandlingModel {
        HandlingModel {
            speed: 100.0 / 3.6,
            mass: 1500.0,
            sprung_mass: 1320.0,
            roll_arm: 0.45,
            a: 1.15,
            b: 1.55,
            yaw_inertia: 2400.0,
            roll_inertia: 500.0 + 1320.0 * 0.45 * 0.45,
            product_inertia: 0.0,
            roll_stiffness: 90_000.0,
            roll_damping: 6_000.0,
            steering_ratio: 16.0,
            front: AxleHandling {
                cornering_stiffness: 100_000.0,
                roll_steer: 0.0,
                roll_camber_force: 0.0,
            },
            rear: AxleHandling {
                cornering_stiffness: 110_000.0,
                roll_steer: 0.0,
                roll_camber_force: 0.0,
            },
        }
    }

    /// The bicycle model's r/δ (road-wheel δ) written out by hand as
    /// (n1 s + n0) / (p2 s² + p1 s + p0): from the 2×2 system
    /// [[s m + c1, m u + d], [d, s I_z + c2]] with c1 = (C_f + C_r)/u,
    /// c2 = (a² C_f + b² C_r)/u, d = (a C_f − b C_r)/u; returns (n1, n0, p2, p1, p0).
    fn bicycle_coefficients(m: &HandlingModel) -> (f64, f64, f64, f64, f64) {
        let (u, a, b, cf, cr, mass, iz) = (
            m.speed,
            m.a,
            m.b,
            m.front.cornering_stiffness,
            m.rear.cornering_stiffness,
            m.mass,
            m.yaw_inertia,
        );
        let l = a + b;
        let (c1, c2, d) = (
            (cf + cr) / u,
            (a * a * cf + b * b * cr) / u,
            (a * cf - b * cr) / u,
        );
        (
            a * cf * mass,
            cf * cr * l / u,
            mass * iz,
            mass * c2 + iz * c1,
            c1 * c2 - (mass * u + d) * d,
        )
    }

    /// The bicycle model's r/δ at s.
    fn bicycle(m: &HandlingModel, s: Complex<f64>) -> Complex<f64> {
        let (n1, n0, p2, p1, p0) = bicycle_coefficients(m);
        (s * n1 + n0) / (s * s * p2 + s * p1 + p0)
    }

    #[test]
    fn without_roll_the_model_is_the_bicycle_model() {
        let mut m = car();
        m.roll_arm = 0.0;
        let (r, _, phi) = m.steady_state().expect("steady");
        assert!(phi.abs() < 1e-15, "no roll without a roll arm");
        let (cf, cr, l) = (
            m.front.cornering_stiffness,
            m.rear.cornering_stiffness,
            m.a + m.b,
        );
        let k = m.mass / (l * l) * (m.b / cf - m.a / cr);
        let expected = m.speed / (l * (1.0 + k * m.speed * m.speed)) / m.steering_ratio;
        assert!((r - expected).abs() < 1e-12 * expected, "{r} vs {expected}");
        for f in [0.1, 0.5, 1.0, 2.0, 4.0] {
            let p = m.response(f).expect("response");
            let h =
                bicycle(&m, Complex::new(0.0, 2.0 * std::f64::consts::PI * f)) / m.steering_ratio;
            assert!(
                (p.yaw_rate_gain - h.norm()).abs() < 1e-10 * h.norm(),
                "{f} Hz gain"
            );
            assert!(
                (p.yaw_rate_phase - h.im.atan2(h.re).to_degrees()).abs() < 1e-8,
                "{f} Hz phase"
            );
        }
        // Understeer gradient = m/L (b/C_f − a/C_r), rad per m/s².
        let kus = m.understeer_gradient().expect("kus");
        assert!((kus - m.mass / l * (m.b / cf - m.a / cr)).abs() < 1e-12);
    }

    /// The bicycle model's yaw-rate peak by hand: with r/δ = (n1 s + n0)/(p2 s² + p1 s + p0),
    /// x = ω² and |H|² = (n0² + n1² x)/((p0 − p2 x)² + p1² x), d|H|²/dx = 0 gives
    /// n1² p2² x² + 2 n0² p2² x − (n1² p0² − n0² (p1² − 2 p0 p2)) = 0; the positive root is
    /// the peak, and there is none when the constant term is not negative.
    fn bicycle_peak_hz(m: &HandlingModel) -> Option<f64> {
        let (n1, n0, p2, p1, p0) = bicycle_coefficients(m);
        let (qa, qb) = (n1 * n1 * p2 * p2, 2.0 * n0 * n0 * p2 * p2);
        let qc = -(n1 * n1 * p0 * p0 - n0 * n0 * (p1 * p1 - 2.0 * p0 * p2));
        if qc >= 0.0 {
            return None;
        }
        let x = (-qb + (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
        Some(x.sqrt() / (2.0 * std::f64::consts::PI))
    }

    #[test]
    fn the_yaw_rate_resonance_is_the_continuous_peak_or_none() {
        let (mut peaks, mut none) = (0, 0);
        for kph in [10.0, 30.0, 60.0, 100.0, 140.0, 180.0] {
            let mut m = car();
            m.roll_arm = 0.0;
            m.speed = kph / 3.6;
            let report = m.report().expect("report");
            match (
                bicycle_peak_hz(&m).filter(|f| (0.05..4.0).contains(f)),
                report.yaw_rate_resonance,
            ) {
                (Some(expected), Some(found)) => {
                    assert!(
                        (found - expected).abs() < 1e-6,
                        "{kph} km/h: resonance {found} Hz, by hand {expected} Hz"
                    );
                    let steady = report.yaw_rate_gain.abs();
                    let peak = m.response(expected).expect("response").yaw_rate_gain;
                    let ratio = report.yaw_rate_peak_ratio.expect("ratio");
                    assert!((ratio - peak / steady).abs() < 1e-9, "{kph} km/h: ratio");
                    peaks += 1;
                }
                (None, None) => none += 1,
                (expected, found) => {
                    panic!("{kph} km/h: by hand {expected:?}, reported {found:?}")
                }
            }
        }
        assert!(
            peaks > 0 && none > 0,
            "both cases exercised: {peaks} peaks, {none} none"
        );
    }

    #[test]
    fn the_rk4_simulation_agrees_with_the_frequency_response() {
        let m = car();
        let amplitude = 0.02;
        for f in [0.2, 0.5, 1.0, 2.0] {
            let omega = 2.0 * std::f64::consts::PI * f;
            let periods = 12.0;
            let run = m
                .simulate(|t| amplitude * (omega * t).sin(), 1e-3, periods / f)
                .expect("runs");
            // Fit r(t) ≈ A sin ωt + B cos ωt over the last four periods (transient gone).
            let tail: Vec<_> = run
                .iter()
                .filter(|(t, _, _)| *t >= (periods - 4.0) / f)
                .collect();
            let (mut s, mut c) = (0.0, 0.0);
            for (t, x, _) in &tail {
                s += x[1] * (omega * t).sin();
                c += x[1] * (omega * t).cos();
            }
            let n = tail.len() as f64;
            let (s, c) = (2.0 * s / n, 2.0 * c / n);
            let gain = (s * s + c * c).sqrt() / amplitude;
            let phase = c.atan2(s).to_degrees();
            let p = m.response(f).expect("response");
            assert!(
                (gain - p.yaw_rate_gain).abs() < 0.01 * p.yaw_rate_gain,
                "{f} Hz: {gain} vs {}",
                p.yaw_rate_gain
            );
            assert!(
                (phase - p.yaw_rate_phase).abs() < 1.0,
                "{f} Hz: {phase} vs {}",
                p.yaw_rate_phase
            );
        }
    }

    #[test]
    fn a_slow_swept_sine_traces_the_frequency_response_gain() {
        // Quasi-steady: over a slow sweep the yaw-rate amplitude at each moment is the gain at
        // the instantaneous frequency times the input amplitude.
        let m = car();
        let (amplitude, f0, f1, duration) = (0.02, 0.2, 2.0, 240.0);
        let (steer, frequency) = swept_sine(amplitude, f0, f1, duration);
        let run = m.simulate(&steer, 2e-3, duration).expect("runs");
        for f in [0.4, 0.5, 1.0, 1.5] {
            let t_f = (f - f0) / (f1 - f0) * duration;
            let period = 1.0 / f;
            let peak = run
                .iter()
                .filter(|(t, _, _)| (t - t_f).abs() <= period)
                .map(|(_, x, _)| x[1].abs())
                .fold(0.0, f64::max);
            let expected = m.response(frequency(t_f)).expect("response").yaw_rate_gain * amplitude;
            assert!(
                (peak - expected).abs() < 0.03 * expected,
                "{f} Hz: swept {peak} vs response {expected}"
            );
        }
    }

    #[test]
    fn roll_understeer_lowers_yaw_gain_and_roll_stiffness_lowers_roll_gain() {
        let base = car();
        let mut understeer = base;
        understeer.front.roll_steer = -0.1; // front steers out of the turn as the body rolls
        let gain = |m: &HandlingModel| m.response(0.5).expect("response").yaw_rate_gain;
        assert!(gain(&understeer) < gain(&base));
        let mut stiff = base;
        stiff.roll_stiffness *= 2.0;
        let roll_per_ay = |m: &HandlingModel| {
            let p = m.response(0.5).expect("response");
            p.roll_angle_gain / p.lateral_acceleration_gain
        };
        assert!(roll_per_ay(&stiff) < roll_per_ay(&base));
        // Steady state: roll per lateral acceleration is m_s h / (K_φ − m_s g h) (per m/s²).
        let (_, ay, phi) = base.steady_state().expect("steady");
        let expected = base.sprung_mass * base.roll_arm
            / (base.roll_stiffness - base.sprung_mass * G * base.roll_arm);
        assert!(
            (phi / ay - expected).abs() < 1e-9 * expected,
            "{} vs {expected}",
            phi / ay
        );
    }
}
