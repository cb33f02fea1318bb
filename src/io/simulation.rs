//! A full-vehicle run written out: the time-history CSV (columns in [`RUN_COLUMNS`] and per
//! wheel [`WHEEL_COLUMNS`], documented in the README), the report as JSON (the figure
//! registry's keys, nested by their dotted prefix) and as text; and the design's tyre files read
//! relative to the design.

use std::fmt::Write as _;
use std::path::Path;
use std::sync::Arc;

use serde_json::{Map, Value, json};

use crate::kinematics::{AxlePosition, Design};
use crate::tyre::Pac2002;
use crate::units::{G, mps_to_kph, rad_to_deg};
use crate::vehicle::run::Sample;
use crate::vehicle::{SimulationFigure, SimulationReport};

/// The CSV's columns before the wheels'.
pub const RUN_COLUMNS: [&str; 13] = [
    "time_s",
    "x_m",
    "y_m",
    "heading_deg",
    "speed_kph",
    "sideslip_deg",
    "yaw_rate_deg_per_s",
    "lateral_acceleration_g",
    "roll_deg",
    "pitch_deg",
    "heave_mm",
    "steering_wheel_deg",
    "rack_mm",
];

/// Each wheel's columns, prefixed `fl_`, `fr_`, `rl_`, `rr_`.
pub const WHEEL_COLUMNS: [&str; 9] = [
    "travel_mm",
    "fz_n",
    "fx_n",
    "fy_n",
    "mz_nm",
    "slip_angle_deg",
    "slip_ratio",
    "camber_to_road_deg",
    "toe_deg",
];

/// The wheels' column prefixes, in the model's order.
pub const WHEELS: [&str; 4] = ["fl", "fr", "rl", "rr"];

/// The header line of the run CSV.
pub fn run_header() -> String {
    let mut columns: Vec<String> = RUN_COLUMNS.iter().map(|c| (*c).to_owned()).collect();
    for w in WHEELS {
        columns.extend(WHEEL_COLUMNS.iter().map(|c| format!("{w}_{c}")));
    }
    columns.join(",")
}

/// The samples as CSV, every `every`-th (the last always).
pub fn run_csv(samples: &[Sample], every: usize) -> String {
    let mut out = run_header();
    out.push('\n');
    let every = every.max(1);
    for (k, s) in samples.iter().enumerate() {
        if k % every != 0 && k + 1 != samples.len() {
            continue;
        }
        let r = &s.reading;
        let mut row = vec![
            s.time,
            s.x,
            s.y,
            rad_to_deg(s.heading),
            mps_to_kph(r.speed),
            rad_to_deg(r.sideslip),
            rad_to_deg(r.yaw_rate),
            r.lateral_acceleration / G,
            rad_to_deg(s.roll),
            rad_to_deg(s.pitch),
            crate::units::m_to_mm(s.heave),
            rad_to_deg(s.steer),
            crate::units::m_to_mm(r.rack),
        ];
        for c in &r.corners {
            row.extend([
                crate::units::m_to_mm(c.travel),
                c.fz,
                c.fx,
                c.fy,
                c.mz,
                rad_to_deg(c.slip_angle),
                c.slip_ratio,
                rad_to_deg(c.camber_to_road),
                rad_to_deg(c.toe),
            ]);
        }
        let text: Vec<String> = row.iter().map(|v| format!("{:.6}", v + 0.0)).collect();
        let _ = writeln!(out, "{}", text.join(","));
    }
    out
}

/// A case study's runs in one CSV: `case`, the case's variables, then [`run_header`]'s columns,
/// a row every `every`-th sample of each run (a case without a run has none; its reason is
/// the samples CSV's `failure`).
pub fn case_runs_csv(
    variables: &[String],
    cases: &[crate::study::CaseRun],
    every: usize,
) -> String {
    let mut out = format!("case,{},{}\n", variables.join(","), run_header());
    for (case, (x, run)) in cases.iter().enumerate() {
        let Ok(run) = run else { continue };
        let prefix: Vec<String> = x
            .iter()
            .map(|v| super::number::format_decimal(*v))
            .collect();
        let prefix = format!("{case},{}", prefix.join(","));
        for line in run_csv(&run.samples, every).lines().skip(1) {
            let _ = writeln!(out, "{prefix},{line}");
        }
    }
    out
}

/// The report's figures, nested by their dotted prefix, with the run's stop where it stopped.
pub fn report_value(design: &str, manoeuvre: &str, report: &SimulationReport) -> Value {
    let mut map = Map::new();
    map.insert("design".into(), json!(design));
    map.insert("manoeuvre".into(), json!(manoeuvre));
    map.insert("speed_kph".into(), json!(mps_to_kph(report.speed)));
    map.insert(
        "stopped".into(),
        match &report.stopped {
            Some((time, reason)) => json!({"time_s": time, "reason": reason.to_string()}),
            None => Value::Null,
        },
    );
    for f in SimulationFigure::ALL {
        let Some(value) = f.value(report) else {
            continue;
        };
        super::json::insert_dotted(&mut map, f.key(), json!(value));
    }
    if !report.frequency_response.is_empty() {
        let rows: Vec<Value> = report
            .frequency_response
            .iter()
            .map(|p| {
                json!({
                    "frequency_hz": p.frequency,
                    "yaw_rate_gain_per_s": p.yaw_rate_gain,
                    "yaw_rate_phase_deg": p.yaw_rate_phase,
                    "lateral_acceleration_gain_g_per_100deg": crate::units::mps2_per_rad_to_g_per_100deg(p.lateral_acceleration_gain),
                    "lateral_acceleration_phase_deg": p.lateral_acceleration_phase,
                    "roll_angle_gain_deg_per_deg": p.roll_angle_gain,
                    "roll_angle_phase_deg": p.roll_angle_phase,
                })
            })
            .collect();
        map.insert("frequency_response".into(), Value::Array(rows));
    }
    Value::Object(map)
}

/// The report as text: one line a figure, in the registry's order.
pub fn report_text(design: &str, manoeuvre: &str, report: &SimulationReport) -> String {
    let mut out = format!(
        "{design}: {manoeuvre} at {:.0} km/h\n\n",
        mps_to_kph(report.speed)
    );
    for f in SimulationFigure::ALL {
        if let Some(v) = f.value(report) {
            let _ = writeln!(out, "  {:<58} {:>10.4} {}", f.label(), v, f.unit().symbol());
        }
    }
    if let Some((time, reason)) = &report.stopped {
        let _ = writeln!(out, "\n  stopped at {time:.3} s: {reason}");
    }
    out
}

/// Why a design's tyre file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum TyreFileError {
    #[error("{path}: {source}")]
    Read {
        path: String,
        source: super::files::FileError,
    },
    #[error("{path}: {source}")]
    Parse {
        path: String,
        source: super::tir::TirError,
    },
}

/// Reads a `.tir` file.
///
/// # Errors
/// [`TyreFileError`] naming the file.
pub fn read_tyre(path: &Path) -> Result<Arc<Pac2002>, TyreFileError> {
    let shown = path.display().to_string();
    let text = super::files::read_text(path).map_err(|source| TyreFileError::Read {
        path: shown.clone(),
        source,
    })?;
    super::tir::parse_tir(&text)
        .map(Arc::new)
        .map_err(|source| TyreFileError::Parse {
            path: shown,
            source,
        })
}

/// Each axle's `tyre_file`, read relative to the design's folder (`design_path`'s parent);
/// `None` where the axle names none.
///
/// # Errors
/// [`TyreFileError`] for the first that cannot be read.
pub fn design_tyres(
    design: &Design,
    design_path: &Path,
) -> Result<[Option<Arc<Pac2002>>; 2], TyreFileError> {
    let folder = design_path.parent().unwrap_or(Path::new("."));
    let mut out = [None, None];
    for (k, position) in [AxlePosition::Front, AxlePosition::Rear]
        .into_iter()
        .enumerate()
    {
        if let Some(name) = design.axle(position).and_then(|a| a.tyre_file.as_ref()) {
            out[k] = Some(read_tyre(&folder.join(name))?);
        }
    }
    Ok(out)
}
