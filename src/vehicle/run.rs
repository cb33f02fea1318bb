//! Manoeuvres and the integrator: the steering each manoeuvre applies, a fixed-step classical
//! Runge–Kutta (RK4) integration from the settled state, the samples recorded, and the reasons
//! a run stops early (docs/definitions.md "Full-vehicle simulation").

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use super::dynamics::{
    ATTITUDE, POSITION, Reading, SPIN, STATES, STEER, SpeedControl, State, Steering, TRAVEL,
    VELOCITY,
};
use super::model::{TyreLaw, VehicleModel};

/// A manoeuvre: what the steering wheel does (angles in rad, times in s, from the run's start).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Manoeuvre {
    /// Straight ahead, wheel held at 0, for `duration`.
    Straight { duration: f64 },
    /// ISO 4138 constant speed, steer ramp: from `start` at `rate` until `end`.
    RampSteer { start: f64, rate: f64, end: f64 },
    /// ISO 7401: a step of `steer` at `start`, reached in [`STEP_RISE`], held for `hold`.
    StepSteer { start: f64, steer: f64, hold: f64 },
    /// `cycles` cycles of a sine of `frequency` (Hz) and amplitude `steer`, from `start`.
    Sine {
        start: f64,
        frequency: f64,
        cycles: f64,
        steer: f64,
    },
    /// Constant radius: the path-holding driver ([`super::driver`]) on a circle of `radius`
    /// (m, + to the left) while the speed held rises from `from_speed` to `to_speed` (m/s) over
    /// `duration` (s).
    ConstantRadius {
        radius: f64,
        from_speed: f64,
        to_speed: f64,
        duration: f64,
    },
    /// A linear chirp from `from` to `to` (Hz) over `sweep` seconds, amplitude `steer`, then
    /// [`SWEEP_TAIL`] seconds straight.
    SineSweep {
        start: f64,
        from: f64,
        to: f64,
        sweep: f64,
        steer: f64,
    },
}

/// How long a sweep's run goes on after the steering stops (s): the response dies away, so the
/// record's transform is the whole response's.
pub const SWEEP_TAIL: f64 = 3.0;

/// The step steer's rise time (s): 0.1 s, within ISO 7401's 200–500 °/s for 20–50° steps.
pub const STEP_RISE: f64 = 0.1;

impl Manoeuvre {
    /// Its name as `simulate --manoeuvre` and a study's `[simulation]` write it (straight
    /// running, which neither offers, is written as the ramp steer it is at zero rate).
    pub fn name(&self) -> &'static str {
        match self {
            Manoeuvre::Straight { .. } | Manoeuvre::RampSteer { .. } => "ramp-steer",
            Manoeuvre::StepSteer { .. } => "step-steer",
            Manoeuvre::Sine { .. } => "sine",
            Manoeuvre::SineSweep { .. } => "sine-sweep",
            Manoeuvre::ConstantRadius { .. } => "constant-radius",
        }
    }

    /// The run's length (s).
    pub fn duration(&self) -> f64 {
        match *self {
            Manoeuvre::Straight { duration } => duration,
            Manoeuvre::RampSteer { end, .. } => end,
            Manoeuvre::StepSteer { start, hold, .. } => start + STEP_RISE + hold,
            Manoeuvre::Sine {
                start,
                frequency,
                cycles,
                ..
            } => start + cycles / frequency + 1.0,
            Manoeuvre::SineSweep { start, sweep, .. } => start + sweep + SWEEP_TAIL,
            Manoeuvre::ConstantRadius { duration, .. } => duration,
        }
    }

    /// The speed held at `t` where the manoeuvre sets it (constant radius), else `None`.
    pub fn speed_at(&self, t: f64) -> Option<f64> {
        match *self {
            Manoeuvre::ConstantRadius {
                from_speed,
                to_speed,
                duration,
                ..
            } => Some(from_speed + (to_speed - from_speed) * (t / duration).clamp(0.0, 1.0)),
            _ => None,
        }
    }

    /// The largest |steering-wheel angle| (rad) it asks for.
    pub fn max_steer(&self) -> f64 {
        match *self {
            Manoeuvre::Straight { .. } => 0.0,
            Manoeuvre::RampSteer { start, rate, end } => (rate * (end - start).max(0.0)).abs(),
            Manoeuvre::StepSteer { steer, .. }
            | Manoeuvre::Sine { steer, .. }
            | Manoeuvre::SineSweep { steer, .. } => steer.abs(),
            // The driver's steer is not known in advance: room for a saloon's L/R (ratio 16,
            // 3 m) two and a half times over; a linkage that cannot steer so far is tabulated
            // as far as it can (`VehicleModel::from_design`).
            Manoeuvre::ConstantRadius { radius, .. } => {
                (2.5 * 16.0 * 3.0 / radius.abs()).clamp(0.5, 12.0)
            }
        }
    }

    /// The steering-wheel angle at `t` and its rates.
    pub fn steering(&self, t: f64) -> Steering {
        use std::f64::consts::TAU;
        match *self {
            Manoeuvre::Straight { .. } | Manoeuvre::ConstantRadius { .. } => Steering::default(),
            Manoeuvre::RampSteer { start, rate, end } => {
                if t <= start {
                    Steering::default()
                } else {
                    let t = t.min(end);
                    Steering {
                        angle: rate * (t - start),
                        rate: if t < end { rate } else { 0.0 },
                        acceleration: 0.0,
                    }
                }
            }
            Manoeuvre::StepSteer { start, steer, .. } => {
                // A half-cosine rise: smooth rate, bounded acceleration.
                let u = ((t - start) / STEP_RISE).clamp(0.0, 1.0);
                let inside = (0.0..1.0).contains(&u) && t > start;
                let w = std::f64::consts::PI / STEP_RISE;
                Steering {
                    angle: steer * 0.5 * (1.0 - (std::f64::consts::PI * u).cos()),
                    rate: if inside {
                        steer * 0.5 * w * (std::f64::consts::PI * u).sin()
                    } else {
                        0.0
                    },
                    acceleration: if inside {
                        steer * 0.5 * w * w * (std::f64::consts::PI * u).cos()
                    } else {
                        0.0
                    },
                }
            }
            Manoeuvre::Sine {
                start,
                frequency,
                cycles,
                steer,
            } => {
                let tau = t - start;
                if tau <= 0.0 || tau >= cycles / frequency {
                    return Steering::default();
                }
                let w = TAU * frequency;
                Steering {
                    angle: steer * (w * tau).sin(),
                    rate: steer * w * (w * tau).cos(),
                    acceleration: -steer * w * w * (w * tau).sin(),
                }
            }
            Manoeuvre::SineSweep {
                start,
                from,
                to,
                sweep,
                steer,
            } => {
                let tau = t - start;
                if tau <= 0.0 || tau >= sweep {
                    return Steering::default();
                }
                // Phase 2π (f0 τ + (f1 − f0) τ² / (2T)); frequency f0 + (f1 − f0) τ / T.
                let k = (to - from) / sweep;
                let phase = TAU * (from * tau + 0.5 * k * tau * tau);
                let omega = TAU * (from + k * tau);
                Steering {
                    angle: steer * phase.sin(),
                    rate: steer * omega * phase.cos(),
                    acceleration: steer * (TAU * k * phase.cos() - omega * omega * phase.sin()),
                }
            }
        }
    }
}

/// How a run is integrated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunOptions {
    /// Forward speed held (m/s).
    pub speed: f64,
    /// Step (s): 1 ms by default (RK4; halving it moves the figures by under 1e-4, tested).
    pub step: f64,
    /// Straight running before t = 0 to settle on the tyres at speed (s).
    pub settle: f64,
    /// Coast instead of holding the speed.
    pub coast: bool,
    /// Record every n-th step.
    pub record_every: usize,
}

impl RunOptions {
    /// At `speed` (m/s), 1 ms steps, 3 s of settling, every step recorded.
    pub fn at_speed(speed: f64) -> RunOptions {
        RunOptions {
            speed,
            step: 1e-3,
            settle: 3.0,
            coast: false,
            record_every: 1,
        }
    }
}

/// One recorded instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    pub time: f64,
    /// The sprung CG's world position (m) and heading ψ (rad).
    pub x: f64,
    pub y: f64,
    pub heading: f64,
    /// Roll φ and pitch θ of the body (rad) and the CG's rise from its design height (m).
    pub roll: f64,
    pub pitch: f64,
    pub heave: f64,
    /// Steering-wheel angle (rad).
    pub steer: f64,
    pub reading: Reading,
}

/// Why a run stopped before its end.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StopReason {
    #[error("the state is no longer finite")]
    NotFinite,
    #[error("roll-over: the body rolled {roll_deg:.1}°")]
    RollOver { roll_deg: f64 },
    #[error("the {corner} wheel has been off the ground for {seconds:.1} s")]
    WheelLift { corner: &'static str, seconds: f64 },
    #[error(
        "the {corner} wheel's travel {travel_mm:.1} mm is past its linkage's range ({from_mm:.0} to {to_mm:.0} mm)"
    )]
    TravelOutOfRange {
        corner: &'static str,
        travel_mm: f64,
        from_mm: f64,
        to_mm: f64,
    },
    #[error(
        "the rack is at its stop: {rack_mm:.1} mm (the linkage was tabulated to ±{limit_mm:.1} mm)"
    )]
    RackAtStop { rack_mm: f64, limit_mm: f64 },
    #[error("cancelled")]
    Cancelled,
}

/// A run: the samples recorded, and why it stopped early, if it did (at the last sample).
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    pub samples: Vec<Sample>,
    pub stopped: Option<(f64, StopReason)>,
}

/// Corner names in the model's order.
pub const CORNERS: [&str; 4] = ["front left", "front right", "rear left", "rear right"];

/// Roll beyond this is a roll-over (rad: 30°).
const ROLL_OVER: f64 = std::f64::consts::FRAC_PI_6;
/// A wheel off the ground this long stops the run (s).
const LIFT_LIMIT: f64 = 0.5;

impl VehicleModel {
    /// The state at the design position moving straight at `speed`: body level at its design
    /// height, every travel 0, wheels rolling without slip.
    pub fn initial_state(&self, speed: f64) -> State {
        let mut x = [0.0; STATES];
        x[POSITION] = self.cg.x;
        x[POSITION + 2] = self.cg.z;
        x[VELOCITY] = speed;
        for (i, corner) in self.corners.iter().enumerate() {
            let radius = match &corner.tyre {
                TyreLaw::Linear(_) => corner.design_radial_length,
                TyreLaw::Pac2002(p) => {
                    p.effective_rolling_radius(corner.static_load / corner.vertical_stiffness)
                }
            };
            x[SPIN + i] = speed / radius;
        }
        x
    }

    /// One RK4 step of `h` from `x` at `t`: the state after it, and the reading at `x`.
    pub fn step(
        &self,
        manoeuvre: &Manoeuvre,
        control: &SpeedControl,
        t: f64,
        h: f64,
        x: &State,
    ) -> (State, Reading) {
        let f = |t: f64, x: &State| {
            let mut control = *control;
            if let (Some(speed), Some(_)) = (manoeuvre.speed_at(t), control.target) {
                control.target = Some(speed);
            }
            match *manoeuvre {
                Manoeuvre::ConstantRadius { radius, .. } => {
                    let (steer, rates) = super::driver::constant_radius(
                        x,
                        t,
                        radius,
                        self.wheelbase,
                        self.steering_ratio,
                    );
                    let (mut dx, reading) = self.derivative(x, &steer, &control);
                    dx[STEER..STEER + 3].copy_from_slice(&rates);
                    (dx, reading)
                }
                _ => self.derivative(x, &manoeuvre.steering(t), &control),
            }
        };
        let add = |x: &State, k: &State, a: f64| {
            let mut y = *x;
            for (y, k) in y.iter_mut().zip(k) {
                *y += a * k;
            }
            y
        };
        let (k1, reading) = f(t, x);
        let (k2, _) = f(t + 0.5 * h, &add(x, &k1, 0.5 * h));
        let (k3, _) = f(t + 0.5 * h, &add(x, &k2, 0.5 * h));
        let (k4, _) = f(t + h, &add(x, &k3, h));
        let mut y = *x;
        for i in 0..STATES {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        (y, reading)
    }

    /// Settles the car at `options.speed` on straight running, from the design position.
    pub fn settled_state(&self, options: &RunOptions) -> State {
        let control = self.control(options);
        let straight = Manoeuvre::Straight {
            duration: options.settle,
        };
        let mut x = self.initial_state(options.speed);
        let steps = (options.settle / options.step).round() as usize;
        for k in 0..steps {
            x = self
                .step(
                    &straight,
                    &control,
                    k as f64 * options.step,
                    options.step,
                    &x,
                )
                .0;
        }
        // Start the run at the origin, heading as settled.
        x[POSITION] = self.cg.x;
        x[POSITION + 1] = 0.0;
        x
    }

    fn control(&self, options: &RunOptions) -> SpeedControl {
        let mut control = SpeedControl::holding(options.speed);
        if options.coast {
            control.target = None;
        }
        control
    }

    /// Runs `manoeuvre` from `start` (a settled state), recording samples; `cancel` stops it.
    pub fn run_from(
        &self,
        start: State,
        manoeuvre: &Manoeuvre,
        options: &RunOptions,
        cancel: Option<&AtomicBool>,
    ) -> Run {
        self.run_watched(start, manoeuvre, options, cancel, None)
    }

    /// [`VehicleModel::run_from`], writing the share done (per mille) into `progress` as it goes.
    pub fn run_watched(
        &self,
        start: State,
        manoeuvre: &Manoeuvre,
        options: &RunOptions,
        cancel: Option<&AtomicBool>,
        progress: Option<&AtomicUsize>,
    ) -> Run {
        let control = self.control(options);
        let h = options.step;
        let steps = (manoeuvre.duration() / h).round() as usize;
        let mut x = start;
        let mut samples = Vec::with_capacity(steps / options.record_every.max(1) + 2);
        let mut lifted = [0.0f64; 4];
        let front = &self.corners[0].table.table;
        let rack_limit = front.r.end().min(-front.r.start);
        for k in 0..=steps {
            let t = k as f64 * h;
            // The steering-wheel angle: the manoeuvre's, or the driver's own state.
            let steer = match manoeuvre {
                Manoeuvre::ConstantRadius { .. } => Steering {
                    angle: x[STEER],
                    ..Steering::default()
                },
                _ => manoeuvre.steering(t),
            };
            let (next, reading) =
                self.step(manoeuvre, &control, t, if k < steps { h } else { 0.0 }, &x);
            if k % options.record_every.max(1) == 0 || k == steps {
                samples.push(self.sample(t, &x, steer.angle, reading));
            }
            if let Some(reason) = self.stop_reason(&x, &reading, rack_limit, &mut lifted, h) {
                if k % options.record_every.max(1) != 0 && k != steps {
                    samples.push(self.sample(t, &x, steer.angle, reading));
                }
                return Run {
                    samples,
                    stopped: Some((t, reason)),
                };
            }
            if let Some(p) = progress.filter(|_| k % 256 == 0) {
                p.store(k * 1000 / steps.max(1), Ordering::Relaxed);
            }
            if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Run {
                    samples,
                    stopped: Some((t, StopReason::Cancelled)),
                };
            }
            x = next;
        }
        Run {
            samples,
            stopped: None,
        }
    }

    /// Settles, then runs `manoeuvre`.
    pub fn run(
        &self,
        manoeuvre: &Manoeuvre,
        options: &RunOptions,
        cancel: Option<&AtomicBool>,
    ) -> Run {
        let start = self.settled_state(options);
        self.run_from(start, manoeuvre, options, cancel)
    }

    fn sample(&self, time: f64, x: &State, steer: f64, reading: Reading) -> Sample {
        Sample {
            time,
            x: x[POSITION],
            y: x[POSITION + 1],
            heading: x[ATTITUDE + 2],
            roll: x[ATTITUDE],
            pitch: x[ATTITUDE + 1],
            heave: x[POSITION + 2] - self.cg.z,
            steer,
            reading,
        }
    }

    fn stop_reason(
        &self,
        x: &State,
        reading: &Reading,
        rack_limit: f64,
        lifted: &mut [f64; 4],
        h: f64,
    ) -> Option<StopReason> {
        if x.iter().any(|v| !v.is_finite()) || !reading.lateral_acceleration.is_finite() {
            return Some(StopReason::NotFinite);
        }
        if x[ATTITUDE].abs() > ROLL_OVER || x[ATTITUDE + 1].abs() > ROLL_OVER {
            return Some(StopReason::RollOver {
                roll_deg: crate::units::rad_to_deg(x[ATTITUDE]),
            });
        }
        if reading.rack.abs() > rack_limit {
            return Some(StopReason::RackAtStop {
                rack_mm: crate::units::m_to_mm(reading.rack),
                limit_mm: crate::units::m_to_mm(rack_limit),
            });
        }
        for (i, corner) in self.corners.iter().enumerate() {
            let s = corner.table.table.s;
            if !s.contains(x[TRAVEL + i]) {
                return Some(StopReason::TravelOutOfRange {
                    corner: CORNERS[i],
                    travel_mm: crate::units::m_to_mm(x[TRAVEL + i]),
                    from_mm: crate::units::m_to_mm(s.start),
                    to_mm: crate::units::m_to_mm(s.end()),
                });
            }
            lifted[i] = if reading.corners[i].fz > 0.0 {
                0.0
            } else {
                lifted[i] + h
            };
            if lifted[i] > LIFT_LIMIT {
                return Some(StopReason::WheelLift {
                    corner: CORNERS[i],
                    seconds: lifted[i],
                });
            }
        }
        None
    }
}
