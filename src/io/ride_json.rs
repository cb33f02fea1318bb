//! The `ride` command's output: JSON (field names carry their units) and a text table.

use std::fmt::Write as _;

use super::number::json_number as num;

use crate::ride::{AxleRide, Check, PresetSetup, RideReport, SpringRate};

/// A JSON string.
fn string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn axle_json(ride: &AxleRide) -> String {
    let fields = [
        ("spring_motion_ratio", Some(ride.spring_motion_ratio)),
        ("wheel_rate_n_per_mm", Some(ride.wheel_rate / 1e3)),
        ("ride_rate_n_per_mm", Some(ride.ride_rate / 1e3)),
        ("ride_frequency_hz", Some(ride.ride_frequency)),
        ("corner_sprung_mass_kg", Some(ride.corner_sprung_mass)),
        ("roll_centre_height_mm", Some(ride.roll_centre_height * 1e3)),
        ("roll_rate_springs_nm_per_rad", Some(ride.roll_rate_springs)),
        ("roll_rate_arb_nm_per_rad", Some(ride.roll_rate_arb)),
        (
            "critical_damping_wheel_n_s_per_m",
            Some(ride.critical_damping),
        ),
        (
            "optimal_damping_wheel_n_s_per_m",
            Some(ride.optimal_damping_wheel),
        ),
        (
            "optimal_damping_damper_n_s_per_m",
            ride.optimal_damping_damper,
        ),
        ("damping_ratio", ride.damping_ratio),
        ("lateral_load_transfer_n_per_g", Some(ride.load_transfer())),
        (
            "lateral_load_transfer_elastic_n_per_g",
            Some(ride.load_transfer_elastic),
        ),
        (
            "lateral_load_transfer_geometric_n_per_g",
            Some(ride.load_transfer_geometric),
        ),
        (
            "lateral_load_transfer_unsprung_n_per_g",
            Some(ride.load_transfer_unsprung),
        ),
    ];
    let body: Vec<String> = fields
        .iter()
        .map(|(k, v)| format!("    {}: {}", string(k), num(*v)))
        .collect();
    format!("{{\n{}\n  }}", body.join(",\n"))
}

/// The report as JSON.
pub fn ride_json(
    design: &str,
    preset: &str,
    report: &RideReport,
    checks: &[Check],
    setup: Option<&PresetSetup>,
) -> String {
    let mut out = String::from("{\n");
    let _ = writeln!(out, "  \"design\": {},", string(design));
    let _ = writeln!(out, "  \"preset\": {},", string(preset));
    let _ = writeln!(
        out,
        "  \"bounce_frequency_hz\": {},",
        num(Some(report.bounce.frequency))
    );
    let _ = writeln!(
        out,
        "  \"pitch_frequency_hz\": {},",
        num(Some(report.pitch.frequency))
    );
    let _ = writeln!(
        out,
        "  \"bounce_centre_x_mm\": {},",
        num(report.bounce.node_x.map(|x| x * 1e3))
    );
    let _ = writeln!(
        out,
        "  \"pitch_centre_x_mm\": {},",
        num(report.pitch.node_x.map(|x| x * 1e3))
    );
    let _ = writeln!(
        out,
        "  \"roll_gradient_deg_per_g\": {},",
        num(Some(report.roll_gradient.to_degrees()))
    );
    let _ = writeln!(
        out,
        "  \"front_lateral_load_transfer_share\": {},",
        num(Some(report.front_load_transfer_share))
    );
    let rows: Vec<String> = checks
        .iter()
        .map(|c| {
            format!(
                "    {{\"name\": {}, \"pass\": {}, \"value\": {}, \"limit\": {}}}",
                string(&c.name),
                c.pass,
                num(Some(c.value)),
                num(Some(c.limit))
            )
        })
        .collect();
    let _ = writeln!(out, "  \"olley_checks\": [\n{}\n  ],", rows.join(",\n"));
    let _ = write!(
        out,
        "  \"front\": {},\n  \"rear\": {}",
        axle_json(&report.front),
        axle_json(&report.rear)
    );
    if let Some(setup) = setup {
        let axle = |k: usize| {
            let e = &setup.elastics[k];
            let spring = match e.spring {
                SpringRate::AtSpring(k) => Some(k / 1e3),
                SpringRate::AtWheel(_) => None,
            };
            let bar = setup.bars[k];
            format!(
                "{{\"spring_rate_n_per_mm\": {}, \"arb_roll_rate_nm_per_rad\": {}, \"arb_torsional_rate_nm_per_deg\": {}, \"arb_solid_diameter_mm\": {}, \"arb_tube_diameter_mm\": {}, \"damper_rate_n_s_per_m\": {}}}",
                num(spring),
                num(bar.map(|b| b.roll_rate)),
                num(bar.map(|b| b.torsional_rate.to_radians())),
                num(bar.map(|b| b.solid_diameter * 1e3)),
                num(bar.map(|b| b.tube_diameter * 1e3)),
                num(e.damper_rate),
            )
        };
        let _ = write!(
            out,
            ",\n  \"setup\": {{\"front\": {}, \"rear\": {}}}",
            axle(0),
            axle(1)
        );
    }
    out.push_str("\n}\n");
    out
}

/// The report as a text table for people.
pub fn ride_text(
    design: &str,
    preset: &str,
    report: &RideReport,
    checks: &[Check],
    setup: Option<&PresetSetup>,
) -> String {
    let mut out = format!("{design}: ride and roll (checks against {preset})\n\n");
    let node = |x: Option<f64>| {
        x.map_or("— (pure heave)".to_owned(), |x| {
            format!("{:.0} mm", x * 1e3)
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
        report.roll_gradient.to_degrees(),
        report.front_load_transfer_share
    );
    let _ = writeln!(out, "  {:<34} {:>12} {:>12}", "", "front", "rear");
    let rows = crate::ride::AXLE_FIGURES;
    for (label, value) in rows.iter().copied() {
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
                SpringRate::AtSpring(k) => format!("{:.1} N/mm at the spring", k / 1e3),
                SpringRate::AtWheel(k) => format!("{:.1} N/mm at the wheel", k / 1e3),
            };
            let bar = setup.bars[k].map_or("no bar".to_owned(), |b| {
                format!(
                    "bar {:.1} N·m/deg (solid {:.1} mm, tube {:.1} mm)",
                    b.torsional_rate.to_radians(),
                    b.solid_diameter * 1e3,
                    b.tube_diameter * 1e3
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
