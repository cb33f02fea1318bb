//! The `handling` command's output: JSON (field names carry their units) and text.

use std::fmt::Write as _;

use super::number::json_number as num;

use crate::handling::{HandlingReport, ResponsePoint};
use crate::ride::G;

/// Roll angle per lateral acceleration at a response point, in deg/g.
pub fn roll_per_g(p: &ResponsePoint) -> f64 {
    (p.roll_angle_gain / p.lateral_acceleration_gain * G).to_degrees()
}

/// The report as JSON. Gains are per radian of steering-wheel angle.
pub fn handling_json(design: &str, report: &HandlingReport) -> String {
    let h = &report.at_half_hz;
    let mut out = String::from("{\n");
    let _ = writeln!(out, "  \"design\": \"{}\",", design.replace('"', "'"));
    let _ = writeln!(out, "  \"speed_kph\": {},", num(Some(report.speed * 3.6)));
    let _ = writeln!(
        out,
        "  \"understeer_gradient_deg_per_g\": {},",
        num(Some((report.understeer_gradient * G).to_degrees()))
    );
    let _ = writeln!(
        out,
        "  \"characteristic_speed_kph\": {},",
        num(report.characteristic_speed.map(|v| v * 3.6))
    );
    let _ = writeln!(
        out,
        "  \"critical_speed_kph\": {},",
        num(report.critical_speed.map(|v| v * 3.6))
    );
    let _ = writeln!(
        out,
        "  \"yaw_rate_gain_steady_per_s\": {},",
        num(Some(report.yaw_rate_gain))
    );
    let _ = writeln!(
        out,
        "  \"sideslip_gain_steady\": {},",
        num(Some(report.sideslip_gain))
    );
    let _ = writeln!(
        out,
        "  \"roll_gradient_deg_per_g\": {},",
        num(Some((report.roll_gradient * G).to_degrees()))
    );
    let _ = writeln!(
        out,
        "  \"yaw_rate_resonance_hz\": {},",
        num(Some(report.yaw_rate_resonance))
    );
    let _ = writeln!(
        out,
        "  \"yaw_rate_peak_ratio\": {},",
        num(Some(report.yaw_rate_peak_ratio))
    );
    let _ = writeln!(
        out,
        "  \"at_0_5_hz\": {{\"yaw_rate_gain_per_s\": {}, \"roll_angle_gain_deg_per_g\": {}, \"lateral_acceleration_delay_s\": {}, \"yaw_rate_delay_s\": {}}},",
        num(Some(h.yaw_rate_gain)),
        num(Some(roll_per_g(h))),
        num(Some(ResponsePoint::delay(
            h.lateral_acceleration_phase,
            h.frequency
        ))),
        num(Some(ResponsePoint::delay(h.yaw_rate_phase, h.frequency))),
    );
    let rows: Vec<String> = report
        .response
        .iter()
        .map(|p| {
            format!(
                "    {{\"frequency_hz\": {}, \"yaw_rate_gain_per_s\": {}, \"yaw_rate_phase_deg\": {}, \"lateral_acceleration_gain_m_per_s2_per_rad\": {}, \"lateral_acceleration_phase_deg\": {}, \"roll_angle_gain_deg_per_deg\": {}, \"roll_angle_phase_deg\": {}}}",
                num(Some(p.frequency)),
                num(Some(p.yaw_rate_gain)),
                num(Some(p.yaw_rate_phase)),
                num(Some(p.lateral_acceleration_gain)),
                num(Some(p.lateral_acceleration_phase)),
                num(Some(p.roll_angle_gain)),
                num(Some(p.roll_angle_phase)),
            )
        })
        .collect();
    let _ = writeln!(
        out,
        "  \"frequency_response\": [\n{}\n  ]",
        rows.join(",\n")
    );
    out.push_str("}\n");
    out
}

/// The report as text.
pub fn handling_text(design: &str, report: &HandlingReport) -> String {
    let h = &report.at_half_hz;
    let mut out = format!("{design}: handling at {:.0} km/h\n\n", report.speed * 3.6);
    let _ = writeln!(
        out,
        "  understeer gradient      {:.2} deg/g",
        (report.understeer_gradient * G).to_degrees()
    );
    match (report.characteristic_speed, report.critical_speed) {
        (Some(v), _) => {
            let _ = writeln!(out, "  characteristic speed     {:.0} km/h", v * 3.6);
        }
        (_, Some(v)) => {
            let _ = writeln!(out, "  critical speed           {:.0} km/h", v * 3.6);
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
        (report.roll_gradient * G).to_degrees()
    );
    let _ = writeln!(
        out,
        "  yaw-rate resonance       {:.2} Hz, peak ratio {:.3}",
        report.yaw_rate_resonance, report.yaw_rate_peak_ratio
    );
    let _ = writeln!(
        out,
        "  at 0.5 Hz: yaw-rate gain {:.4} 1/s, roll {:.2} deg/g, lateral-acceleration delay {:.3} s, yaw-rate delay {:.3} s",
        h.yaw_rate_gain,
        roll_per_g(h),
        ResponsePoint::delay(h.lateral_acceleration_phase, h.frequency),
        ResponsePoint::delay(h.yaw_rate_phase, h.frequency)
    );
    out
}
