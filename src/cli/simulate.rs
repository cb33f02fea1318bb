//! `hardpoint simulate`: a full-vehicle manoeuvre ([`crate::vehicle`]) on a design; the
//! figures to standard output (text or JSON), the time history to `--out` as CSV. A run that
//! cannot go on keeps its rows, says why and when on standard error, and exits 1.

use super::args::{ManoeuvreArg, SimulateArgs};
use super::{CliError, MIN_SPEED_KPH, Outcome, check_outputs, emit, load};
use crate::io::simulation;
use crate::units::{deg_to_rad, kph_to_mps};
use crate::vehicle::{Manoeuvre, ModelOptions, SimulationReport, SimulationSpec};

/// The most steps a run may take (2 million: 33 minutes at 1 ms).
const MAX_STEPS: f64 = 2.0e6;

fn usage(ok: bool, message: &str) -> Result<(), CliError> {
    if ok {
        Ok(())
    } else {
        Err(CliError::Usage(message.to_owned()))
    }
}

/// The manoeuvre the options ask for, checked.
fn manoeuvre(a: &SimulateArgs, speed: f64) -> Result<Manoeuvre, CliError> {
    let start = a.start_s.unwrap_or(match a.manoeuvre {
        ManoeuvreArg::RampSteer => 4.0,
        _ => 1.0,
    });
    usage(
        (0.0..=600.0).contains(&start),
        "--start-s must be from 0 to 600 s",
    )?;
    usage(
        a.steer_deg.abs() <= 720.0,
        "--steer-deg must be within ±720",
    )?;
    let steer = deg_to_rad(a.steer_deg);
    Ok(match a.manoeuvre {
        ManoeuvreArg::RampSteer => {
            usage(
                a.steer_rate_deg_s.abs() <= 1000.0 && a.steer_rate_deg_s != 0.0,
                "--steer-rate-deg-s must be non-zero and within ±1000",
            )?;
            usage(
                a.end_s > start && a.end_s <= 3600.0,
                "--end-s must be after --start-s and at most 3600 s",
            )?;
            Manoeuvre::RampSteer {
                start,
                rate: deg_to_rad(a.steer_rate_deg_s),
                end: a.end_s,
            }
        }
        ManoeuvreArg::StepSteer => {
            usage(
                (1.0..=600.0).contains(&a.hold_s),
                "--hold-s must be from 1 to 600 s (the steady value is the last second's mean)",
            )?;
            usage(a.steer_deg != 0.0, "--steer-deg must not be 0 for a step")?;
            Manoeuvre::StepSteer {
                start,
                steer,
                hold: a.hold_s,
            }
        }
        ManoeuvreArg::Sine => {
            usage(
                (0.01..=10.0).contains(&a.frequency_hz),
                "--frequency-hz must be from 0.01 to 10",
            )?;
            usage(
                (3.0..=1000.0).contains(&a.cycles),
                "--cycles must be from 3 to 1000 (the fit uses the last N − 2)",
            )?;
            Manoeuvre::Sine {
                start,
                frequency: a.frequency_hz,
                cycles: a.cycles,
                steer,
            }
        }
        ManoeuvreArg::ConstantRadius => constant_radius(a, speed)?,
        ManoeuvreArg::SineSweep => {
            usage(
                a.freq_from_hz > 0.0 && a.freq_from_hz < a.freq_to_hz && a.freq_to_hz <= 10.0,
                "--freq-from-hz and --freq-to-hz must run up from above 0 to at most 10 Hz",
            )?;
            usage(
                (10.0..=3600.0).contains(&a.sweep_s),
                "--sweep-s must be from 10 to 3600 s (the response's segments are 10 s long)",
            )?;
            Manoeuvre::SineSweep {
                start,
                from: a.freq_from_hz,
                to: a.freq_to_hz,
                sweep: a.sweep_s,
                steer,
            }
        }
    })
}

/// A constant-radius manoeuvre from `speed` (m/s) up to `--to-speed-kph`, checked.
fn constant_radius(a: &SimulateArgs, speed: f64) -> Result<Manoeuvre, CliError> {
    usage(
        (5.0..=1000.0).contains(&a.radius_m.abs()),
        "--radius-m must be 5 to 1000 m (+ left, − right)",
    )?;
    usage(
        (10.0..=3600.0).contains(&a.duration_s),
        "--duration-s must be 10 to 3600 s",
    )?;
    // By default up to the speed of 0.8 g on the circle: past most tyres' limit.
    let to = match a.to_speed_kph {
        Some(v) if (MIN_SPEED_KPH..=300.0).contains(&v) => kph_to_mps(v),
        Some(v) => {
            return Err(CliError::Usage(format!(
                "--to-speed-kph: {v} km/h is not in {MIN_SPEED_KPH} to 300 km/h"
            )));
        }
        None => (0.8 * crate::units::G * a.radius_m.abs()).sqrt(),
    };
    Ok(Manoeuvre::ConstantRadius {
        radius: a.radius_m,
        from_speed: speed,
        to_speed: to,
        duration: a.duration_s,
    })
}

pub(super) fn simulate(a: SimulateArgs) -> Result<Outcome, CliError> {
    let mut inputs = vec![("the design", a.design.design.as_path())];
    if let Some(tyres) = &a.tyres {
        inputs.push(("the tyre file", tyres.as_path()));
    }
    check_outputs(&[("--out", a.out.as_deref())], &inputs)?;
    let (design, path) = load(&a.design.design)?;
    usage(
        (0.05..=10.0).contains(&a.dt_ms),
        "--dt-ms must be from 0.05 to 10",
    )?;
    let step = crate::units::ms_to_s(a.dt_ms);
    let every = (a.out_every_ms / a.dt_ms).round();
    usage(
        every >= 1.0 && ((every * a.dt_ms) - a.out_every_ms).abs() < 1e-9 * a.out_every_ms.max(1.0),
        "--out-every-ms must be a whole multiple of --dt-ms",
    )?;
    let speed = match a.speed_kph {
        Some(v) if (MIN_SPEED_KPH..=300.0).contains(&v) => kph_to_mps(v),
        Some(v) => {
            return Err(CliError::Usage(format!(
                "--speed-kph: {v} km/h is not in {MIN_SPEED_KPH} to 300 km/h"
            )));
        }
        None if a.manoeuvre == ManoeuvreArg::ConstantRadius => kph_to_mps(20.0),
        None => design
            .vehicle
            .handling
            .map_or(kph_to_mps(100.0), |h| h.speed),
    };
    let manoeuvre = manoeuvre(&a, speed)?;
    usage(
        manoeuvre.duration() / step <= MAX_STEPS,
        "the run is longer than 2 million steps; shorten it or give a larger --dt-ms",
    )?;
    let mut options = ModelOptions {
        linear_tyres: a.linear_tyres,
        max_steer: manoeuvre.max_steer(),
        ..ModelOptions::default()
    };
    if !a.linear_tyres {
        match &a.tyres {
            Some(file) => options.tyres = Some(simulation::read_tyre(file)?),
            None if path.exists() => options.axle_tyres = simulation::design_tyres(&design, &path)?,
            None => {}
        }
    }
    let spec = SimulationSpec {
        manoeuvre,
        speed,
        step,
        options,
        tyres_file: None,
    };
    let (model, run) = spec.run(&design).map_err(|source| CliError::Simulation {
        path: path.clone(),
        source,
    })?;
    let report = SimulationReport::of(&model, &manoeuvre, speed, &run);
    if let Some(out) = &a.out {
        let csv = simulation::run_csv(&run.samples, every as usize);
        emit(Some(out), &[&path], csv.as_bytes())?;
    }
    let text = if a.json {
        crate::io::json::pretty(&simulation::report_value(
            &design.name,
            manoeuvre.name(),
            &report,
        ))
    } else {
        simulation::report_text(&design.name, manoeuvre.name(), &report)
    };
    emit(None, &[], text.as_bytes())?;
    Ok(match &run.stopped {
        Some((time, reason)) => {
            eprintln!("hardpoint: the run stopped at {time:.3} s: {reason}");
            Outcome::Partial
        }
        None => Outcome::Done,
    })
}
