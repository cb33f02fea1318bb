//! Sweep results as CSV: the first column is the input (`travel_mm`, `roll_deg`, `rack_mm`), then
//! the left wheel's metrics under the CONVENTIONS.md names, the right wheel's under the same names
//! prefixed `right_`, the axle's, and a last column `undefined` that gives, for every empty
//! field of the row, `column: reason`.
//!
//! Signed metrics of the right wheel follow the same per-wheel conventions as the left (camber +
//! top outward, toe + in, ...), so a symmetric design gives equal columns; coordinates
//! (`*_x_mm`, `*_y_mm`, `*_z_mm`) are true vehicle-frame positions, so right-wheel Y is negative.

use crate::kinematics::{CornerMetrics, Metric, Motion, Sweep, SweepStep, Undefined};
use crate::units::{m_to_mm, rad_per_m_to_deg_per_mm, rad_to_deg};

use super::number::format_decimal;

/// A per-wheel column: its name, its value in edge units, whether it is a lateral coordinate
/// (mirrored for the right wheel).
struct WheelColumn {
    name: &'static str,
    value: fn(&CornerMetrics) -> Metric,
    lateral_coordinate: bool,
}

const fn col(name: &'static str, value: fn(&CornerMetrics) -> Metric) -> WheelColumn {
    WheelColumn {
        name,
        value,
        lateral_coordinate: false,
    }
}

const fn lateral(name: &'static str, value: fn(&CornerMetrics) -> Metric) -> WheelColumn {
    WheelColumn {
        name,
        value,
        lateral_coordinate: true,
    }
}

fn deg(v: Metric) -> Metric {
    v.map(rad_to_deg)
}

fn mm(v: Metric) -> Metric {
    v.map(m_to_mm)
}

const WHEEL_COLUMNS: &[WheelColumn] = &[
    col("camber_deg", |m| Ok(rad_to_deg(m.camber))),
    col("toe_deg", |m| Ok(rad_to_deg(m.toe))),
    col("camber_gain_deg_per_mm", |m| {
        Ok(rad_per_m_to_deg_per_mm(m.camber_gain))
    }),
    col("bump_steer_deg_per_mm", |m| {
        Ok(rad_per_m_to_deg_per_mm(m.bump_steer))
    }),
    col("caster_deg", |m| deg(m.caster)),
    col("kpi_deg", |m| deg(m.kpi)),
    col("scrub_radius_mm", |m| mm(m.scrub_radius)),
    col("caster_trail_mm", |m| mm(m.caster_trail)),
    col("mechanical_trail_mm", |m| mm(m.mechanical_trail)),
    col("kingpin_offset_mm", |m| mm(m.kingpin_offset)),
    lateral("fvic_y_mm", |m| mm(m.fvic.map(|ic| ic.0))),
    col("fvic_z_mm", |m| mm(m.fvic.map(|ic| ic.1))),
    col("svic_x_mm", |m| mm(m.svic.map(|ic| ic.0))),
    col("svic_z_mm", |m| mm(m.svic.map(|ic| ic.1))),
    col("fvsa_mm", |m| mm(m.fvsa)),
    col("svsa_mm", |m| mm(m.svsa)),
    col("anti_brake_pct", |m| m.anti_brake.map(|a| 100.0 * a)),
    col("anti_drive_pct", |m| m.anti_drive.map(|a| 100.0 * a)),
    col("half_track_change_mm", |m| Ok(m_to_mm(m.half_track_change))),
    col("wheelbase_change_mm", |m| Ok(m_to_mm(m.wheelbase_change))),
    col("spring_motion_ratio", |m| m.spring_motion_ratio),
    col("damper_motion_ratio", |m| m.damper_motion_ratio),
    col("wheel_center_x_mm", |m| Ok(m_to_mm(m.wheel_center.x))),
    lateral("wheel_center_y_mm", |m| Ok(m_to_mm(m.wheel_center.y))),
    col("wheel_center_z_mm", |m| Ok(m_to_mm(m.wheel_center.z))),
    col("contact_patch_x_mm", |m| Ok(m_to_mm(m.contact_patch.x))),
    lateral("contact_patch_y_mm", |m| Ok(m_to_mm(m.contact_patch.y))),
    col("contact_patch_z_mm", |m| Ok(m_to_mm(m.contact_patch.z))),
];

/// An axle-level or motion-specific column.
struct StepColumn {
    name: &'static str,
    value: fn(&SweepStep, f64) -> Metric,
}

const AXLE_COLUMNS: &[StepColumn] = &[
    StepColumn {
        name: "roll_centre_y_mm",
        value: |s, _| mm(s.metrics.axle.roll_centre_y),
    },
    StepColumn {
        name: "roll_centre_z_mm",
        value: |s, _| mm(s.metrics.axle.roll_centre_z),
    },
    StepColumn {
        name: "roll_centre_geometric_z_mm",
        value: |s, _| mm(s.metrics.axle.roll_centre_geometric_z),
    },
];

/// Roll camber and roll steer: d(camber)/d(roll) = camber gain × dz/dφ, with the wheel's
/// travel z_L = −(t/2) tan φ, z_R = +(t/2) tan φ, so dz/dφ = ∓(t/2) sec² φ (t = static track,
/// the second argument).
fn roll_rate(step: &SweepStep, track: f64, rate: f64, right: bool) -> Metric {
    let sign = if right { 1.0 } else { -1.0 };
    let dz_dphi = sign * 0.5 * track / step.input.cos().powi(2);
    Ok(rate * dz_dphi)
}

const ROLL_COLUMNS: &[StepColumn] = &[
    StepColumn {
        name: "roll_camber_deg_per_deg",
        value: |s, t| roll_rate(s, t, s.metrics.left.camber_gain, false),
    },
    StepColumn {
        name: "right_roll_camber_deg_per_deg",
        value: |s, t| roll_rate(s, t, s.metrics.right.camber_gain, true),
    },
    StepColumn {
        name: "roll_steer_deg_per_deg",
        value: |s, t| roll_rate(s, t, s.metrics.left.bump_steer, false),
    },
    StepColumn {
        name: "right_roll_steer_deg_per_deg",
        value: |s, t| roll_rate(s, t, s.metrics.right.bump_steer, true),
    },
];

const STEER_COLUMNS: &[StepColumn] = &[
    StepColumn {
        name: "steer_left_deg",
        value: |s, _| Ok(rad_to_deg(s.metrics.axle.steer_left)),
    },
    StepColumn {
        name: "steer_right_deg",
        value: |s, _| Ok(rad_to_deg(s.metrics.axle.steer_right)),
    },
    StepColumn {
        name: "ackermann_ideal_outer_deg",
        value: |s, _| deg(s.metrics.axle.ackermann_ideal_outer),
    },
    StepColumn {
        name: "ackermann_error_deg",
        value: |s, _| deg(s.metrics.axle.ackermann_error),
    },
    StepColumn {
        name: "ackermann_pct",
        value: |s, _| s.metrics.axle.ackermann_fraction.map(|f| 100.0 * f),
    },
    StepColumn {
        name: "turning_radius_mm",
        value: |s, _| mm(s.metrics.axle.turning_radius),
    },
];

fn motion_columns(motion: Motion) -> &'static [StepColumn] {
    match motion {
        Motion::Bump => &[],
        Motion::Roll => ROLL_COLUMNS,
        Motion::Steer => STEER_COLUMNS,
    }
}

/// The input in its edge unit.
fn input_value(motion: Motion, input: f64) -> f64 {
    match motion {
        Motion::Roll => rad_to_deg(input),
        Motion::Bump | Motion::Steer => m_to_mm(input),
    }
}

/// The header: every column name, in order.
pub fn sweep_columns(motion: Motion) -> Vec<String> {
    let mut names = vec![motion.input_column().to_owned()];
    names.extend(WHEEL_COLUMNS.iter().map(|c| c.name.to_owned()));
    names.extend(WHEEL_COLUMNS.iter().map(|c| format!("right_{}", c.name)));
    names.extend(AXLE_COLUMNS.iter().map(|c| c.name.to_owned()));
    names.extend(motion_columns(motion).iter().map(|c| c.name.to_owned()));
    names.push("undefined".into());
    names
}

/// Writes the sweep as CSV. `track` is the axle's static track (m), for the roll columns.
/// Metrics are written in their shortest round-trip form (so a spreadsheet reads back exactly
/// what was computed; `1e-7` style for very small or large magnitudes), the input column to nine
/// decimals (`-10`, not `-10.000000000000002`).
pub fn write_sweep_csv(sweep: &Sweep, track: f64) -> String {
    let mut out = String::new();
    write_sweep_csv_into(&mut out, sweep, track);
    out
}

/// [`write_sweep_csv`] as bytes, for files and standard output.
pub fn write_sweep_csv_bytes(sweep: &Sweep, track: f64) -> Vec<u8> {
    write_sweep_csv(sweep, track).into_bytes()
}

/// Appends the CSV to `out`: one buffer for the whole table and one reused for the `undefined`
/// column, no allocation per number (a row of 60 numbers costs about 1 µs).
fn write_sweep_csv_into(out: &mut String, sweep: &Sweep, track: f64) {
    let motion_columns = motion_columns(sweep.motion);
    out.reserve((sweep.steps.len() + 1) * 1024);
    out.push_str(&sweep_columns(sweep.motion).join(","));
    out.push('\n');
    let mut undefined = String::new();
    let mut number = zmij::Buffer::new();
    for step in &sweep.steps {
        undefined.clear();
        out.push_str(&format_decimal(input_value(sweep.motion, step.input)));
        let mut push = |out: &mut String, prefix: &str, name: &str, value: Metric| {
            out.push(',');
            match value {
                Ok(v) => push_shortest(out, &mut number, v),
                Err(Undefined(reason)) => {
                    if !undefined.is_empty() {
                        undefined.push_str("; ");
                    }
                    undefined.push_str(prefix);
                    undefined.push_str(name);
                    undefined.push_str(": ");
                    undefined.push_str(reason);
                }
            }
        };
        for (prefix, metrics, right) in [
            ("", &step.metrics.left, false),
            ("right_", &step.metrics.right, true),
        ] {
            for c in WHEEL_COLUMNS {
                let value = (c.value)(metrics);
                let value = if right && c.lateral_coordinate {
                    value.map(|v| -v)
                } else {
                    value
                };
                push(out, prefix, c.name, value);
            }
        }
        for c in AXLE_COLUMNS.iter().chain(motion_columns) {
            push(out, "", c.name, (c.value)(step, track));
        }
        out.push(',');
        out.push_str(&undefined);
        out.push('\n');
    }
}

/// The shortest decimal that reads back as `v` (zmij, Ryu-class speed), `-0` as `0` and an
/// integral value without `.0`; a non-finite value (never produced by the metrics) as empty.
fn push_shortest(out: &mut String, buffer: &mut zmij::Buffer, v: f64) {
    if !v.is_finite() {
        return;
    }
    let text = buffer.format_finite(v + 0.0);
    out.push_str(text.strip_suffix(".0").unwrap_or(text));
}

/// The value of a left-wheel or axle column at one step, in the column's edge unit, by its
/// CSV name; `None` for a name that is neither. What the app's plots and readout show.
pub fn metric_value(name: &str, step: &SweepStep) -> Option<Metric> {
    if let Some(c) = WHEEL_COLUMNS.iter().find(|c| c.name == name) {
        return Some((c.value)(&step.metrics.left));
    }
    AXLE_COLUMNS
        .iter()
        .chain(STEER_COLUMNS)
        .find(|c| c.name == name)
        .map(|c| (c.value)(step, 0.0))
}

/// Every name [`metric_value`] knows: the left wheel's columns, then the axle's and the
/// steering ones.
pub fn metric_names() -> Vec<&'static str> {
    WHEEL_COLUMNS
        .iter()
        .map(|c| c.name)
        .chain(AXLE_COLUMNS.iter().chain(STEER_COLUMNS).map(|c| c.name))
        .collect()
}

/// The unit of a column, from its name's suffix, for axis labels.
pub fn unit_of(name: &str) -> &'static str {
    [
        ("_deg_per_mm", "deg/mm"),
        ("_deg_per_deg", "deg/deg"),
        ("_deg", "deg"),
        ("_mm", "mm"),
        ("_pct", "%"),
    ]
    .iter()
    .find(|(suffix, _)| name.ends_with(suffix))
    .map_or("", |(_, unit)| unit)
}
