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

#[cfg(test)]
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
    // Appending to a String cannot fail.
    let _ = write_rows(sweep, track, |chunk| {
        out.push_str(chunk);
        Ok(())
    });
    out
}

/// [`write_sweep_csv`] streamed to `out` block by block, so a long sweep never holds its
/// whole text in memory.
///
/// # Errors
/// What `out` reports (a full disk, a closed pipe).
pub fn write_sweep_csv_to(
    out: &mut dyn std::io::Write,
    sweep: &Sweep,
    track: f64,
) -> std::io::Result<()> {
    write_rows(sweep, track, |chunk| out.write_all(chunk.as_bytes()))
}

/// Formats the table and hands it to `flush` in order, in blocks of [`BLOCK_ROWS`] rows. A long
/// sweep's blocks are formatted on every core at once (numbers are most of the cost of a
/// sweep written to a file: 60 shortest round-trip numbers a row, about 2 µs on one core);
/// a short one on this thread.
fn write_rows(
    sweep: &Sweep,
    track: f64,
    mut flush: impl FnMut(&str) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let mut header = sweep_columns(sweep.motion).join(",");
    header.push('\n');
    flush(&header)?;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get().min(8));
    for wave in sweep.steps.chunks(BLOCK_ROWS * threads) {
        if threads == 1 || wave.len() <= BLOCK_ROWS {
            flush(&format_rows(wave, sweep.motion, track))?;
            continue;
        }
        let blocks: Vec<std::thread::Result<String>> = std::thread::scope(|scope| {
            let handles: Vec<_> = wave
                .chunks(BLOCK_ROWS)
                .map(|block| scope.spawn(move || format_rows(block, sweep.motion, track)))
                .collect();
            handles.into_iter().map(|h| h.join()).collect()
        });
        for block in blocks {
            let text =
                block.map_err(|_| std::io::Error::other("a CSV formatting thread failed"))?;
            flush(&text)?;
        }
    }
    Ok(())
}

/// Rows per block handed to one thread (about 2.3 MB of text).
const BLOCK_ROWS: usize = 2048;

/// The rows of `steps`, formatted into one buffer (no allocation per number or row).
fn format_rows(steps: &[SweepStep], motion: Motion, track: f64) -> String {
    let motion_columns = motion_columns(motion);
    let mut out = String::with_capacity(steps.len() * 1280);
    let mut undefined = String::new();
    let mut number = zmij::Buffer::new();
    let mut fields = Vec::with_capacity(WHEEL_COLUMNS.len());
    for step in steps {
        undefined.clear();
        push_decimal(&mut out, input_value(motion, step.input));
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
        // The left wheel; where the right wheel's metrics are the left's (a symmetric axle in
        // bump), its fields are the left's text again, only the lateral coordinates negated,
        // which saves formatting 25 of a row's 60 numbers.
        fields.clear();
        for c in WHEEL_COLUMNS {
            let start = out.len();
            push(&mut out, "", c.name, (c.value)(&step.metrics.left));
            fields.push(start..out.len());
        }
        let mirrored = step.metrics.right == step.metrics.left;
        for (c, field) in WHEEL_COLUMNS.iter().zip(&fields) {
            let value = (c.value)(&step.metrics.right);
            if c.lateral_coordinate {
                push(&mut out, "right_", c.name, value.map(|v| -v));
            } else if mirrored && value.is_ok() {
                out.extend_from_within(field.clone());
            } else {
                push(&mut out, "right_", c.name, value);
            }
        }
        for c in AXLE_COLUMNS.iter().chain(motion_columns) {
            push(&mut out, "", c.name, (c.value)(step, track));
        }
        out.push(',');
        out.push_str(&undefined);
        out.push('\n');
    }
    out
}

/// [`format_decimal`] appended to `out` without an intermediate allocation.
fn push_decimal(out: &mut String, value: f64) {
    use std::fmt::Write as _;
    let start = out.len();
    let _ = write!(out, "{value:.9}");
    if out[start..].contains('.') {
        while out.ends_with('0') {
            out.pop();
        }
        if out.ends_with('.') {
            out.pop();
        }
    }
    if &out[start..] == "-0" {
        out.truncate(start);
        out.push('0');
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_input_column_is_written_as_format_decimal_writes_it() {
        for v in [
            0.0,
            -0.0,
            -1e-12,
            10.0,
            -10.000000000000002,
            0.1 + 0.2,
            1e-6,
            123.456789,
        ] {
            let mut out = String::from("x");
            push_decimal(&mut out, v);
            assert_eq!(&out[1..], format_decimal(v), "{v}");
        }
        let mut buffer = zmij::Buffer::new();
        for (v, text) in [(80.0, "80"), (-0.0, "0"), (1e-7, "1e-7"), (0.25, "0.25")] {
            let mut out = String::new();
            push_shortest(&mut out, &mut buffer, v);
            assert_eq!(out, text);
            assert_eq!(out.parse::<f64>().expect("reads back"), v + 0.0);
        }
    }
}
