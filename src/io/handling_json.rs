//! The `handling` command's output: JSON (field names carry their units) and text.

use std::fmt::Write as _;

use serde_json::{Map, Value, json};

use crate::handling::{HandlingFigure, HandlingReport, ResponsePoint, roll_per_g};
use crate::ride::G;
use crate::units::{mps_to_kph, rad_to_deg};

/// The report as JSON (serde_json: strings escaped, non-finite numbers as `null`). Gains are
/// per radian of steering-wheel angle; the field names carry their units.
///
/// With `rigid` (the same car with every joint ideal, given when an axle has bushings) a
/// `compliance_effect` object sets the 0.5 Hz indices side by side: yaw-rate gain f1,
/// roll-angle gain f2, lateral-acceleration delay f3.
pub(crate) fn handling_json(
    design: &str,
    report: &HandlingReport,
    rigid: Option<&HandlingReport>,
    rigid_subframe: Option<&HandlingReport>,
) -> String {
    let mut value = handling_value(design, report, rigid);
    if let (Some(r), Some(object)) = (rigid_subframe, value.as_object_mut()) {
        object.insert(
            "subframe_effect".into(),
            json!({"rigid_subframe": indices(r), "flexible": indices(report)}),
        );
    }
    super::json::pretty(&value)
}

/// The JSON value [`handling_json`] writes.
fn handling_value(design: &str, report: &HandlingReport, rigid: Option<&HandlingReport>) -> Value {
    let mut value = handling_figures(design, report);
    if let Some(object) = value.as_object_mut() {
        let response: Vec<Value> = report
            .response
            .iter()
            .map(|p| {
                json!({
                    "frequency_hz": p.frequency,
                    "yaw_rate_gain_per_s": p.yaw_rate_gain,
                    "yaw_rate_phase_deg": p.yaw_rate_phase,
                    "lateral_acceleration_gain_m_per_s2_per_rad": p.lateral_acceleration_gain,
                    "lateral_acceleration_phase_deg": p.lateral_acceleration_phase,
                    "roll_angle_gain_deg_per_deg": p.roll_angle_gain,
                    "roll_angle_phase_deg": p.roll_angle_phase,
                })
            })
            .collect();
        object.insert("frequency_response".into(), Value::Array(response));
        if let Some(rigid) = rigid {
            object.insert(
                "compliance_effect".into(),
                json!({
                    "rigid": indices(rigid),
                    "compliant": indices(report),
                }),
            );
        }
    }
    value
}

/// The report's single figures (everything but the frequency-response table): what a study's
/// `handling.*` metrics index.
pub(crate) fn handling_figures(design: &str, report: &HandlingReport) -> Value {
    // The registry's figures in its order; a dotted key (`at_0_5_hz.yaw_rate_gain_per_s`)
    // goes into the object its first segment names.
    let mut map = Map::new();
    map.insert("design".into(), json!(design));
    for f in HandlingFigure::ALL {
        super::json::insert_dotted(&mut map, f.key(), json!(f.value(report)));
    }
    Value::Object(map)
}

/// The three 0.5 Hz indices of the subframe study: f1 yaw-rate gain (1/s), f2 roll-angle gain
/// (deg/g), f3 lateral-acceleration delay (s).
fn indices(report: &HandlingReport) -> Value {
    let h = &report.at_half_hz;
    json!({
        "f1_yaw_rate_gain_per_s": h.yaw_rate_gain,
        "f2_roll_angle_gain_deg_per_g": roll_per_g(h),
        "f3_lateral_acceleration_delay_s": ResponsePoint::delay(h.lateral_acceleration_phase, h.frequency),
    })
}

/// The report as text.
pub(crate) fn handling_text(
    design: &str,
    report: &HandlingReport,
    rigid: Option<&HandlingReport>,
    rigid_subframe: Option<&HandlingReport>,
) -> String {
    let h = &report.at_half_hz;
    let mut out = format!(
        "{design}: handling at {:.0} km/h\n\n",
        mps_to_kph(report.speed)
    );
    let _ = writeln!(
        out,
        "  understeer gradient      {:.2} deg/g",
        rad_to_deg(report.understeer_gradient * G)
    );
    match (report.characteristic_speed, report.critical_speed) {
        (Some(v), _) => {
            let _ = writeln!(out, "  characteristic speed     {:.0} km/h", mps_to_kph(v));
        }
        (_, Some(v)) => {
            let _ = writeln!(out, "  critical speed           {:.0} km/h", mps_to_kph(v));
        }
        _ => {
            let _ = writeln!(out, "  neutral steer");
        }
    }
    let _ = writeln!(
        out,
        "  yaw-rate gain (steady)   {:.4} 1/s per rad of steering wheel",
        report.yaw_rate_gain
    );
    let _ = writeln!(
        out,
        "  roll gradient            {:.2} deg/g",
        rad_to_deg(report.roll_gradient * G)
    );
    match (report.yaw_rate_resonance, report.yaw_rate_peak_ratio) {
        (Some(f), Some(ratio)) => {
            let _ = writeln!(
                out,
                "  yaw-rate resonance       {f:.3} Hz, peak ratio {ratio:.3}"
            );
        }
        _ => {
            let _ = writeln!(
                out,
                "  yaw-rate resonance       — (the gain only falls from 0.05 to 4 Hz)"
            );
        }
    }
    let _ = writeln!(
        out,
        "  at 0.5 Hz: yaw-rate gain {:.4} 1/s, roll {:.2} deg/g, lateral-acceleration delay {:.3} s, yaw-rate delay {:.3} s",
        h.yaw_rate_gain,
        roll_per_g(h),
        ResponsePoint::delay(h.lateral_acceleration_phase, h.frequency),
        ResponsePoint::delay(h.yaw_rate_phase, h.frequency)
    );
    let comparisons = [
        (rigid, "compliance at 0.5 Hz (all-rigid -> with bushings)"),
        (rigid_subframe, "the subframe at 0.5 Hz (rigid -> flexible)"),
    ];
    for (other, title) in comparisons {
        let Some(other) = other else {
            continue;
        };
        let r = &other.at_half_hz;
        let _ = writeln!(
            out,
            "  {title}: f1 yaw-rate gain {:.4} -> {:.4} 1/s, f2 roll {:.3} -> {:.3} deg/g, f3 lateral-acceleration delay {:.4} -> {:.4} s",
            r.yaw_rate_gain,
            h.yaw_rate_gain,
            roll_per_g(r),
            roll_per_g(h),
            ResponsePoint::delay(r.lateral_acceleration_phase, r.frequency),
            ResponsePoint::delay(h.lateral_acceleration_phase, h.frequency)
        );
    }
    out
}
