//! A run's figures, named in one registry ([`SimulationFigure`]) that the JSON, the text
//! report and studies index (docs/definitions.md "Full-vehicle simulation", "Metrics").

use super::model::VehicleModel;
use super::response::{self, RampFigures, StepFigures};
use super::run::{Manoeuvre, Run, StopReason};
use crate::handling::{ResponsePoint, roll_per_g};
use crate::units::{G, Unit, rad_to_deg};

/// What a run gives, by manoeuvre: the ramp's gradients for a ramp steer, the response at the
/// sine's frequency, the sweep's frequency response (and its value at 0.5 Hz), the step's
/// ISO 7401 figures of yaw rate and lateral acceleration.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulationReport {
    pub manoeuvre: Manoeuvre,
    /// The speed held (m/s).
    pub speed: f64,
    pub ramp: Option<RampFigures>,
    pub response: Option<ResponsePoint>,
    pub at_half_hz: Option<ResponsePoint>,
    pub frequency_response: Vec<ResponsePoint>,
    pub step_yaw_rate: Option<StepFigures>,
    pub step_lateral_acceleration: Option<StepFigures>,
    pub stopped: Option<(f64, StopReason)>,
}

/// A manoeuvre as a study or the app asks for it: what it is, the speed, the step and the
/// tyres (the model's options; the run's largest steer is the manoeuvre's).
#[derive(Clone, Debug, PartialEq)]
pub struct SimulationSpec {
    pub manoeuvre: Manoeuvre,
    /// Speed held (m/s) and integration step (s).
    pub speed: f64,
    pub step: f64,
    pub options: super::model::ModelOptions,
    /// The property file `options.tyres` was read from, as the study names it.
    pub tyres_file: Option<String>,
}

impl SimulationSpec {
    /// Builds `design`'s model, settles it, runs the manoeuvre and reads its figures.
    ///
    /// # Errors
    /// [`super::model::ModelError`] naming what the design lacks.
    pub fn report(
        &self,
        design: &crate::kinematics::Design,
    ) -> Result<SimulationReport, super::model::ModelError> {
        let (model, run) = self.run(design)?;
        Ok(SimulationReport::of(
            &model,
            &self.manoeuvre,
            self.speed,
            &run,
        ))
    }

    /// Builds `design`'s model, settles it and runs the manoeuvre: the model and the run.
    ///
    /// # Errors
    /// As [`SimulationSpec::report`].
    pub fn run(
        &self,
        design: &crate::kinematics::Design,
    ) -> Result<(VehicleModel, Run), super::model::ModelError> {
        self.run_watched(design, None, None)
    }

    /// [`SimulationSpec::run`], stopped by `cancel` and writing its share done (per mille)
    /// into `progress` as it goes.
    ///
    /// # Errors
    /// As [`SimulationSpec::report`].
    pub fn run_watched(
        &self,
        design: &crate::kinematics::Design,
        cancel: Option<&std::sync::atomic::AtomicBool>,
        progress: Option<&std::sync::atomic::AtomicUsize>,
    ) -> Result<(VehicleModel, Run), super::model::ModelError> {
        let options = super::model::ModelOptions {
            max_steer: self.manoeuvre.max_steer(),
            ..self.options.clone()
        };
        let model = VehicleModel::from_design(design, &options)?;
        let run_options = super::run::RunOptions {
            step: self.step,
            ..super::run::RunOptions::at_speed(self.speed)
        };
        let start = model.settled_state(&run_options);
        let run = model.run_watched(start, &self.manoeuvre, &run_options, cancel, progress);
        Ok((model, run))
    }
}

/// The frequency grid of a sweep's response (Hz): 0.1 Hz apart from 0.1 Hz.
pub const SWEEP_RESOLUTION: f64 = 0.1;

impl SimulationReport {
    /// The figures of `run`, a run of `manoeuvre` by `model` at `speed`.
    pub fn of(
        model: &VehicleModel,
        manoeuvre: &Manoeuvre,
        speed: f64,
        run: &Run,
    ) -> SimulationReport {
        let samples = &run.samples;
        let mut report = SimulationReport {
            manoeuvre: *manoeuvre,
            speed,
            ramp: None,
            response: None,
            at_half_hz: None,
            frequency_response: Vec::new(),
            step_yaw_rate: None,
            step_lateral_acceleration: None,
            stopped: run.stopped.clone(),
        };
        match *manoeuvre {
            Manoeuvre::RampSteer { .. }
            | Manoeuvre::Straight { .. }
            | Manoeuvre::ConstantRadius { .. } => {
                report.ramp = Some(response::ramp_figures(
                    samples,
                    model.steering_ratio,
                    model.wheelbase,
                ));
            }
            Manoeuvre::Sine { .. } => report.response = response::sine_response(samples, manoeuvre),
            Manoeuvre::SineSweep {
                start, from, to, ..
            } => {
                let swept: Vec<_> = samples
                    .iter()
                    .filter(|s| s.time >= start)
                    .copied()
                    .collect();
                let lo = (from / SWEEP_RESOLUTION).ceil().max(1.0) * SWEEP_RESOLUTION;
                report.frequency_response =
                    response::sweep_response(&swept, lo, to, SWEEP_RESOLUTION);
                report.at_half_hz = report
                    .frequency_response
                    .iter()
                    .find(|p| (p.frequency - 0.5).abs() < 1e-9)
                    .copied();
            }
            Manoeuvre::StepSteer { .. } => {
                report.step_yaw_rate =
                    response::step_figures(samples, manoeuvre, |s| s.reading.yaw_rate);
                report.step_lateral_acceleration =
                    response::step_figures(samples, manoeuvre, |s| s.reading.lateral_acceleration);
            }
        }
        report
    }
}

fn delay(p: &ResponsePoint, phase: f64) -> f64 {
    ResponsePoint::delay(phase, p.frequency)
}

/// Lateral acceleration per steering-wheel angle in g per 100°.
fn lateral_gain(p: &ResponsePoint) -> f64 {
    crate::units::mps2_per_rad_to_g_per_100deg(p.lateral_acceleration_gain)
}

figure_table! {
    /// The simulation's figures (`simulation.understeer_gradient_deg_per_g`, the sine's under
    /// `response.`, the sweep's 0.5 Hz values under `at_0_5_hz.`, the step's under `yaw_rate.`
    /// and `lateral_acceleration.`), in the order the JSON writes them.
    SimulationFigure of SimulationReport {
        UndersteerGradient => ("understeer_gradient_deg_per_g", Unit::Si("deg/g"), "understeer gradient", |r| r.ramp?.understeer_gradient.map(|k| rad_to_deg(k * G))),
        RollGradient => ("roll_gradient_deg_per_g", Unit::Si("deg/g"), "roll gradient", |r| r.ramp?.roll_gradient.map(|k| rad_to_deg(k * G))),
        MaxLateralAcceleration => ("max_lateral_acceleration_g", Unit::Si("g"), "largest lateral acceleration", |r| r.ramp.map(|f| f.max_lateral_acceleration / G)),
        SteerAtMax => ("steer_at_max_deg", Unit::Deg, "steering-wheel angle at the largest lateral acceleration", |r| r.ramp.map(|f| rad_to_deg(f.steer_at_max))),
        ResponseFrequency => ("response.frequency_hz", Unit::Si("Hz"), "sine frequency", |r| r.response.map(|p| p.frequency)),
        ResponseYawRateGain => ("response.yaw_rate_gain_per_s", Unit::Si("1/s"), "yaw-rate gain", |r| r.response.map(|p| p.yaw_rate_gain)),
        ResponseRollAngleGain => ("response.roll_angle_gain_deg_per_g", Unit::Si("deg/g"), "roll-angle gain", |r| r.response.as_ref().map(roll_per_g)),
        ResponseLateralAccelerationGain => ("response.lateral_acceleration_gain_g_per_100deg", Unit::Si("g/100°"), "lateral-acceleration gain", |r| r.response.as_ref().map(lateral_gain)),
        ResponseLateralAccelerationDelay => ("response.lateral_acceleration_delay_s", Unit::Si("s"), "lateral-acceleration delay", |r| r.response.map(|p| delay(&p, p.lateral_acceleration_phase))),
        ResponseYawRateDelay => ("response.yaw_rate_delay_s", Unit::Si("s"), "yaw-rate delay", |r| r.response.map(|p| delay(&p, p.yaw_rate_phase))),
        HalfHzYawRateGain => ("at_0_5_hz.yaw_rate_gain_per_s", Unit::Si("1/s"), "0.5 Hz yaw-rate gain (f1)", |r| r.at_half_hz.map(|p| p.yaw_rate_gain)),
        HalfHzRollAngleGain => ("at_0_5_hz.roll_angle_gain_deg_per_g", Unit::Si("deg/g"), "0.5 Hz roll-angle gain (f2)", |r| r.at_half_hz.as_ref().map(roll_per_g)),
        HalfHzLateralAccelerationGain => ("at_0_5_hz.lateral_acceleration_gain_g_per_100deg", Unit::Si("g/100°"), "0.5 Hz lateral-acceleration gain", |r| r.at_half_hz.as_ref().map(lateral_gain)),
        HalfHzLateralAccelerationDelay => ("at_0_5_hz.lateral_acceleration_delay_s", Unit::Si("s"), "0.5 Hz lateral-acceleration delay (f3)", |r| r.at_half_hz.map(|p| delay(&p, p.lateral_acceleration_phase))),
        HalfHzYawRateDelay => ("at_0_5_hz.yaw_rate_delay_s", Unit::Si("s"), "0.5 Hz yaw-rate delay", |r| r.at_half_hz.map(|p| delay(&p, p.yaw_rate_phase))),
        StepYawRateSteady => ("yaw_rate.steady_deg_per_s", Unit::Si("deg/s"), "steady yaw rate", |r| r.step_yaw_rate.map(|f| rad_to_deg(f.steady))),
        StepYawRateResponseTime => ("yaw_rate.response_time_s", Unit::Si("s"), "yaw-rate response time", |r| r.step_yaw_rate.map(|f| f.response_time)),
        StepYawRatePeakTime => ("yaw_rate.peak_response_time_s", Unit::Si("s"), "yaw-rate peak response time", |r| r.step_yaw_rate.map(|f| f.peak_response_time)),
        StepYawRateOvershoot => ("yaw_rate.overshoot", Unit::Si(""), "yaw-rate overshoot", |r| r.step_yaw_rate.map(|f| f.overshoot)),
        StepLateralSteady => ("lateral_acceleration.steady_g", Unit::Si("g"), "steady lateral acceleration", |r| r.step_lateral_acceleration.map(|f| f.steady / G)),
        StepLateralResponseTime => ("lateral_acceleration.response_time_s", Unit::Si("s"), "lateral-acceleration response time", |r| r.step_lateral_acceleration.map(|f| f.response_time)),
        StepLateralPeakTime => ("lateral_acceleration.peak_response_time_s", Unit::Si("s"), "lateral-acceleration peak response time", |r| r.step_lateral_acceleration.map(|f| f.peak_response_time)),
        StepLateralOvershoot => ("lateral_acceleration.overshoot", Unit::Si(""), "lateral-acceleration overshoot", |r| r.step_lateral_acceleration.map(|f| f.overshoot)),
    }
}
