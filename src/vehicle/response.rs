//! The figures of a run (docs/definitions.md "Full-vehicle simulation", "Metrics"): the ramp
//! steer's gradients by least squares over 0.05–0.3 g, a sine's gains and delays by a
//! least-squares fit at its frequency over the last N − 2 cycles, a sweep's H1 transfer
//! functions (cross-spectrum over the input's auto-spectrum over the whole record), the step
//! steer's ISO 7401 response times and overshoots.

use std::f64::consts::TAU;

use super::run::{Manoeuvre, STEP_RISE, Sample};
use crate::handling::ResponsePoint;
use crate::units::{G, rad_to_deg};

/// The ramp steer's (or any steady run's) figures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RampFigures {
    /// d(δ_sw/ratio − L r/u)/da_y and dφ/da_y (rad per m/s²), over 0.05 g ≤ |a_y| ≤ 0.3 g.
    pub understeer_gradient: Option<f64>,
    pub roll_gradient: Option<f64>,
    /// The largest |a_y| (m/s²) and the steering-wheel angle there (rad).
    pub max_lateral_acceleration: f64,
    pub steer_at_max: f64,
}

/// Least-squares slope of y on x (with intercept); `None` under three points or no spread.
pub fn slope(points: &[(f64, f64)]) -> Option<f64> {
    let n = points.len() as f64;
    if points.len() < 3 {
        return None;
    }
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
    let (sxy, sxx) = points.iter().fold((0.0, 0.0), |(sxy, sxx), (x, y)| {
        (sxy + (x - mx) * (y - my), sxx + (x - mx) * (x - mx))
    });
    (sxx > 0.0).then(|| sxy / sxx)
}

/// The ramp figures of `samples`, `steering_ratio` and `wheelbase` for the understeer's
/// road-wheel basis.
pub fn ramp_figures(samples: &[Sample], steering_ratio: f64, wheelbase: f64) -> RampFigures {
    let window = |s: &&Sample| {
        let g = s.reading.lateral_acceleration.abs() / G;
        (0.05..=0.3).contains(&g)
    };
    let roll: Vec<(f64, f64)> = samples
        .iter()
        .filter(window)
        .map(|s| (s.reading.lateral_acceleration, s.roll))
        .collect();
    let understeer: Vec<(f64, f64)> = samples
        .iter()
        .filter(window)
        .map(|s| {
            let kinematic = wheelbase * s.reading.yaw_rate / s.reading.speed;
            (
                s.reading.lateral_acceleration,
                s.steer / steering_ratio - kinematic,
            )
        })
        .collect();
    let peak = samples.iter().max_by(|a, b| {
        a.reading
            .lateral_acceleration
            .abs()
            .total_cmp(&b.reading.lateral_acceleration.abs())
    });
    RampFigures {
        understeer_gradient: slope(&understeer),
        roll_gradient: slope(&roll),
        max_lateral_acceleration: peak.map_or(0.0, |s| s.reading.lateral_acceleration.abs()),
        steer_at_max: peak.map_or(0.0, |s| s.steer),
    }
}

/// The complex amplitude (cos, sin parts as re, −im) of `values` at `frequency` by least squares
/// y ≈ A cos ωt + B sin ωt + C over the samples: returns (A, B).
fn fit_at(times: &[f64], values: &[f64], frequency: f64) -> (f64, f64) {
    let w = TAU * frequency;
    // Normal equations for [cos, sin, 1].
    let mut m = nalgebra::Matrix3::<f64>::zeros();
    let mut b = nalgebra::Vector3::<f64>::zeros();
    for (t, y) in times.iter().zip(values) {
        let row = nalgebra::Vector3::new((w * t).cos(), (w * t).sin(), 1.0);
        m += row * row.transpose();
        b += row * *y;
    }
    let x = m.lu().solve(&b).unwrap_or_default();
    (x[0], x[1])
}

/// Gain and phase (deg) of `output` against `input` from their fitted amplitudes: y = A cos +
/// B sin = Re{(A − iB) e^{iωt}}.
fn gain_phase(input: (f64, f64), output: (f64, f64)) -> (f64, f64) {
    let zi = num_complex(input);
    let zo = num_complex(output);
    let ratio = (zo.0 * zi.0 + zo.1 * zi.1, zo.1 * zi.0 - zo.0 * zi.1);
    let norm = zi.0 * zi.0 + zi.1 * zi.1;
    let (re, im) = (ratio.0 / norm, ratio.1 / norm);
    ((re * re + im * im).sqrt(), rad_to_deg(im.atan2(re)))
}

fn num_complex((a, b): (f64, f64)) -> (f64, f64) {
    (a, -b)
}

/// A sine run's response at its frequency, fitted over the last `cycles − 2` cycles.
pub fn sine_response(samples: &[Sample], manoeuvre: &Manoeuvre) -> Option<ResponsePoint> {
    let Manoeuvre::Sine {
        start,
        frequency,
        cycles,
        ..
    } = *manoeuvre
    else {
        return None;
    };
    let from = start + 2.0 / frequency;
    let to = start + cycles / frequency;
    let kept: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.time >= from && s.time < to)
        .collect();
    if kept.len() < 10 {
        return None;
    }
    let times: Vec<f64> = kept.iter().map(|s| s.time).collect();
    let series = |f: fn(&Sample) -> f64| -> (f64, f64) {
        let v: Vec<f64> = kept.iter().map(|s| f(s)).collect();
        fit_at(&times, &v, frequency)
    };
    let input = series(|s| s.steer);
    let (yaw_gain, yaw_phase) = gain_phase(input, series(|s| s.reading.yaw_rate));
    let (ay_gain, ay_phase) = gain_phase(input, series(|s| s.reading.lateral_acceleration));
    let (roll_gain, roll_phase) = gain_phase(input, series(|s| s.roll));
    Some(ResponsePoint {
        frequency,
        yaw_rate_gain: yaw_gain,
        yaw_rate_phase: yaw_phase,
        lateral_acceleration_gain: ay_gain,
        lateral_acceleration_phase: ay_phase,
        roll_angle_gain: roll_gain,
        roll_angle_phase: roll_phase,
    })
}

/// H1 estimate of the transfer function from `input` to `output` (uniformly sampled every
/// `dt`) at each of `frequencies`: the cross-spectrum over the input's auto-spectrum,
/// X̄(f) Y(f) / |X(f)|², with the whole record as one segment (rectangular window, each DFT
/// taken at the frequency itself). For a record that starts at rest and runs on until the
/// response has died away (the sweep's tail, [`super::run::SWEEP_TAIL`]) this is exact for a
/// linear system: no window smooths a resonance, nothing leaks. Returns (gain, phase in deg)
/// per frequency.
pub fn h1(input: &[f64], output: &[f64], dt: f64, frequencies: &[f64]) -> Vec<(f64, f64)> {
    let n = input.len().min(output.len());
    frequencies
        .iter()
        .map(|&f| {
            let w = TAU * f * dt;
            let (mut xr, mut xi, mut yr, mut yi) = (0.0, 0.0, 0.0, 0.0);
            for k in 0..n {
                let (s, c) = (w * k as f64).sin_cos();
                xr += input[k] * c;
                xi -= input[k] * s;
                yr += output[k] * c;
                yi -= output[k] * s;
            }
            // conj(X) · Y / |X|²
            let sxx = xr * xr + xi * xi;
            let (re, im) = ((xr * yr + xi * yi) / sxx, (xr * yi - xi * yr) / sxx);
            ((re * re + im * im).sqrt(), rad_to_deg(im.atan2(re)))
        })
        .collect()
}

/// A sweep's frequency response: one point per frequency from `from` to `to` in `step` Hz.
pub fn sweep_response(samples: &[Sample], from: f64, to: f64, step: f64) -> Vec<ResponsePoint> {
    if samples.len() < 4 {
        return Vec::new();
    }
    let dt = samples[1].time - samples[0].time;
    let count = ((to - from) / step).floor() as usize + 1;
    let frequencies: Vec<f64> = (0..count).map(|k| from + step * k as f64).collect();
    let steer: Vec<f64> = samples.iter().map(|s| s.steer).collect();
    let of = |f: fn(&Sample) -> f64| -> Vec<f64> { samples.iter().map(f).collect() };
    let yaw = h1(&steer, &of(|s| s.reading.yaw_rate), dt, &frequencies);
    let ay = h1(
        &steer,
        &of(|s| s.reading.lateral_acceleration),
        dt,
        &frequencies,
    );
    let roll = h1(&steer, &of(|s| s.roll), dt, &frequencies);
    frequencies
        .iter()
        .enumerate()
        .map(|(k, &frequency)| ResponsePoint {
            frequency,
            yaw_rate_gain: yaw[k].0,
            yaw_rate_phase: yaw[k].1,
            lateral_acceleration_gain: ay[k].0,
            lateral_acceleration_phase: ay[k].1,
            roll_angle_gain: roll[k].0,
            roll_angle_phase: roll[k].1,
        })
        .collect()
}

/// ISO 7401's step-steer figures of one response (yaw rate or lateral acceleration).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepFigures {
    /// The steady value (mean over the last second).
    pub steady: f64,
    /// From 50 % of the steering input to 90 % of the steady value (s).
    pub response_time: f64,
    /// From 50 % of the input to the response's peak (s).
    pub peak_response_time: f64,
    /// (peak − steady) / steady.
    pub overshoot: f64,
}

/// The step figures of `value` in a step-steer run.
pub fn step_figures(
    samples: &[Sample],
    manoeuvre: &Manoeuvre,
    value: fn(&Sample) -> f64,
) -> Option<StepFigures> {
    let Manoeuvre::StepSteer { start, .. } = *manoeuvre else {
        return None;
    };
    let end = samples.last()?.time;
    let tail: Vec<f64> = samples
        .iter()
        .filter(|s| s.time >= end - 1.0)
        .map(value)
        .collect();
    if tail.is_empty() {
        return None;
    }
    let steady = tail.iter().sum::<f64>() / tail.len() as f64;
    if steady == 0.0 {
        return None;
    }
    // The half-cosine rise passes 50 % at its middle.
    let half_input = start + 0.5 * STEP_RISE;
    let after: Vec<&Sample> = samples.iter().filter(|s| s.time >= start).collect();
    let reach = after.iter().find(|s| value(s) / steady >= 0.9)?.time;
    let peak = after
        .iter()
        .max_by(|a, b| (value(a) / steady).total_cmp(&(value(b) / steady)))?;
    Some(StepFigures {
        steady,
        response_time: reach - half_input,
        peak_response_time: peak.time - half_input,
        overshoot: value(peak) / steady - 1.0,
    })
}
