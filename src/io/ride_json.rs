//! The `ride` command's output: JSON (field names carry their units) and a text table.

use std::fmt::Write as _;

use serde_json::{Map, Value, json};

use crate::ride::{
    AxleRide, AxleRideFigure, Check, PresetSetup, RideFigure, RideReport, SpringRate,
};
use crate::units::{m_to_mm, n_per_m_to_n_per_mm, per_rad_to_per_deg, rad_to_deg};

/// An axle's figures, from the registry in its order.
fn axle_json(ride: &AxleRide) -> Value {
    let map: Map<String, Value> = AxleRideFigure::ALL
        .iter()
        .map(|f| (f.key().to_owned(), json!(f.value(ride))))
        .collect();
    Value::Object(map)
}

fn setup_json(setup: &PresetSetup, k: usize) -> Value {
    let e = &setup.elastics[k];
    let (spring, torsion_bar) = match e.spring {
        SpringRate::AtSpring(k) => (Some(n_per_m_to_n_per_mm(k)), None),
        SpringRate::AtWheel(_) => (None, None),
        SpringRate::TorsionBar(k) => (None, Some(per_rad_to_per_deg(k))),
    };
    let bar = setup.bars[k];
    json!({
        "spring_rate_n_per_mm": spring,
        "torsion_bar_nm_per_deg": torsion_bar,
        "arb_roll_rate_nm_per_deg": bar.map(|b| per_rad_to_per_deg(b.roll_rate)),
        "arb_torsional_rate_nm_per_deg": bar.map(|b| per_rad_to_per_deg(b.torsional_rate)),
        "arb_solid_diameter_mm": bar.map(|b| m_to_mm(b.solid_diameter)),
        "arb_tube_diameter_mm": bar.map(|b| m_to_mm(b.tube_diameter)),
        "damper_rate_n_s_per_m": e.damper_rate,
    })
}

/// The report as JSON (serde_json; the field names carry their units).
pub(crate) fn ride_json(
    design: &str,
    preset: &str,
    report: &RideReport,
    checks: &[Check],
    setup: Option<&PresetSetup>,
) -> String {
    super::json::pretty(&ride_value(design, preset, report, checks, setup))
}

/// The JSON value [`ride_json`] writes: what a study's `ride.*` metrics index.
pub(crate) fn ride_value(
    design: &str,
    preset: &str,
    report: &RideReport,
    checks: &[Check],
    setup: Option<&PresetSetup>,
) -> Value {
    let checks: Vec<Value> = checks
        .iter()
        .map(|c| {
            let tolerance = match c.bound {
                crate::ride::Bound::Within(t) => Some(t),
                _ => None,
            };
            json!({"name": c.name, "pass": c.pass, "value": c.value, "limit": c.limit,
                "bound": c.bound_key(), "tolerance": tolerance})
        })
        .collect();
    // The design and preset, the car's figures (the registry's order), the checks, the axles.
    let mut map = Map::new();
    map.insert("design".into(), json!(design));
    map.insert("preset".into(), json!(preset));
    for f in RideFigure::ALL {
        map.insert(f.key().into(), json!(f.value(report)));
    }
    map.insert("olley_checks".into(), Value::Array(checks));
    map.insert("front".into(), axle_json(&report.front));
    map.insert("rear".into(), axle_json(&report.rear));
    let mut value = Value::Object(map);
    if let (Some(setup), Some(map)) = (setup, value.as_object_mut()) {
        map.insert(
            "setup".into(),
            json!({"front": setup_json(setup, 0), "rear": setup_json(setup, 1)}),
        );
    }
    value
}

/// The report as a text table for people.
pub(crate) fn ride_text(
    design: &str,
    preset: &str,
    report: &RideReport,
    checks: &[Check],
    setup: Option<&PresetSetup>,
) -> String {
    let mut out = format!("{design}: ride and roll (checks against {preset})\n\n");
    let node = |x: Option<f64>| {
        x.map_or("— (pure heave)".to_owned(), |x| {
            format!("{:.0} mm", m_to_mm(x))
        })
    };
    let _ = writeln!(
        out,
        "  bounce {:.2} Hz, centre {}",
        report.bounce.frequency,
        node(report.bounce.node_x)
    );
    let _ = writeln!(
        out,
        "  pitch  {:.2} Hz, centre {}",
        report.pitch.frequency,
        node(report.pitch.node_x)
    );
    let _ = writeln!(
        out,
        "  roll gradient {:.2} deg/g, front share of lateral load transfer {:.3}\n",
        rad_to_deg(report.roll_gradient),
        report.front_load_transfer_share
    );
    let _ = writeln!(out, "  {:<34} {:>12} {:>12}", "", "front", "rear");
    for (label, figure) in crate::ride::axle_figures(report) {
        let show = |v: Option<f64>| v.map_or("—".to_owned(), |v| format!("{v:.3}"));
        let _ = writeln!(
            out,
            "  {label:<34} {:>12} {:>12}",
            show(figure.value(&report.front)),
            show(figure.value(&report.rear))
        );
    }
    if let Some(setup) = setup {
        let _ = writeln!(out, "\n  set-up for {preset}:");
        for (k, axle) in ["front", "rear"].iter().enumerate() {
            let e = &setup.elastics[k];
            let spring = match e.spring {
                SpringRate::AtSpring(k) => {
                    format!("{:.1} N/mm at the spring", n_per_m_to_n_per_mm(k))
                }
                SpringRate::AtWheel(k) => {
                    format!("{:.1} N/mm at the wheel", n_per_m_to_n_per_mm(k))
                }
                SpringRate::TorsionBar(k) => {
                    format!("torsion bar {:.2} N·m/deg", per_rad_to_per_deg(k))
                }
            };
            let bar = setup.bars[k].map_or("no bar".to_owned(), |b| {
                format!(
                    "bar {:.1} N·m/deg (solid {:.1} mm, tube {:.1} mm)",
                    per_rad_to_per_deg(b.torsional_rate),
                    m_to_mm(b.solid_diameter),
                    m_to_mm(b.tube_diameter)
                )
            });
            let damper = e
                .damper_rate
                .map_or("no damper".to_owned(), |c| format!("damper {c:.0} N·s/m"));
            let _ = writeln!(out, "    {axle}: spring {spring}, {bar}, {damper}");
        }
    }
    let _ = writeln!(out, "\n  Olley checks:");
    for c in checks {
        let _ = writeln!(
            out,
            "    [{}] {}: {:.3} ({})",
            if c.pass { "pass" } else { "FAIL" },
            c.name,
            c.value,
            c.bound_text()
        );
    }
    out
}
