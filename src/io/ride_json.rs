//! The `ride` command's output: JSON (field names carry their units) and a text table.

use std::fmt::Write as _;

use serde_json::{Value, json};

use crate::ride::{AxleRide, Check, PresetSetup, RideReport, SpringRate};
use crate::units::{m_to_mm, n_per_m_to_n_per_mm, per_rad_to_per_deg, rad_to_deg};

fn axle_json(ride: &AxleRide) -> Value {
    json!({
        "spring_motion_ratio": ride.spring_motion_ratio,
        "wheel_rate_n_per_mm": n_per_m_to_n_per_mm(ride.wheel_rate),
        "heave_wheel_rate_n_per_mm": n_per_m_to_n_per_mm(ride.heave_wheel_rate),
        "ride_rate_n_per_mm": n_per_m_to_n_per_mm(ride.ride_rate),
        "ride_frequency_hz": ride.ride_frequency,
        "corner_sprung_mass_kg": ride.corner_sprung_mass,
        "roll_centre_height_mm": m_to_mm(ride.roll_centre_height),
        "roll_rate_springs_nm_per_rad": ride.roll_rate_springs,
        "roll_rate_arb_nm_per_rad": ride.roll_rate_arb,
        "critical_damping_wheel_n_s_per_m": ride.critical_damping,
        "optimal_damping_wheel_n_s_per_m": ride.optimal_damping_wheel,
        "optimal_damping_damper_n_s_per_m": ride.optimal_damping_damper,
        "damping_ratio": ride.damping_ratio,
        "lateral_load_transfer_n_per_g": ride.load_transfer(),
        "lateral_load_transfer_elastic_n_per_g": ride.load_transfer_elastic,
        "lateral_load_transfer_geometric_n_per_g": ride.load_transfer_geometric,
        "lateral_load_transfer_unsprung_n_per_g": ride.load_transfer_unsprung,
    })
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
        "arb_roll_rate_nm_per_rad": bar.map(|b| b.roll_rate),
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
        .map(|c| json!({"name": c.name, "pass": c.pass, "value": c.value, "limit": c.limit}))
        .collect();
    let mut value = json!({
        "design": design,
        "preset": preset,
        "bounce_frequency_hz": report.bounce.frequency,
        "pitch_frequency_hz": report.pitch.frequency,
        "bounce_centre_x_mm": report.bounce.node_x.map(m_to_mm),
        "pitch_centre_x_mm": report.pitch.node_x.map(m_to_mm),
        "roll_gradient_deg_per_g": rad_to_deg(report.roll_gradient),
        "front_lateral_load_transfer_share": report.front_load_transfer_share,
        "olley_checks": checks,
        "front": axle_json(&report.front),
        "rear": axle_json(&report.rear),
    });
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
    for (label, value) in crate::ride::axle_figures(report) {
        let show = |v: Option<f64>| v.map_or("—".to_owned(), |v| format!("{v:.3}"));
        let _ = writeln!(
            out,
            "  {label:<34} {:>12} {:>12}",
            show(value(&report.front)),
            show(value(&report.rear))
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
            "    [{}] {}: {:.3} (limit {:.3})",
            if c.pass { "pass" } else { "FAIL" },
            c.name,
            c.value,
            c.limit
        );
    }
    out
}
