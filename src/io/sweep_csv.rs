//! Sweep results as CSV: the first column is the input (`travel_mm`, `roll_deg`, `rack_mm`), then
//! the left wheel's metrics under the docs/definitions.md names, the right wheel's under the same names
//! prefixed `right_`, the axle's, and a last column `undefined` that gives, for every empty
//! field of the row, `column: reason`.
//!
//! Signed metrics of the right wheel follow the same per-wheel conventions as the left (camber +
//! top outward, toe + in, ...), so a symmetric design gives equal columns; coordinates
//! (`*_x_mm`, `*_y_mm`, `*_z_mm`) are true vehicle-frame positions, so right-wheel Y is negative.

use super::convention::Convention;
use crate::kinematics::{AxleInputs, Metric, Motion, Schedule, Side, Sweep, SweepStep, Undefined};
use crate::metric::{MetricId, Scope, motion_scope};
use crate::units::{m_to_mm, rad_to_deg};

#[cfg(test)]
use super::number::format_decimal;

/// The metrics of one scope the sweep's design has, in CSV order: a column of an optional
/// mechanism the design lacks (rocker, bar points, drive shaft, heave spring) is left out, which
/// its first row tells (absence is the design's, not the pose's).
fn scope(scope: Scope, steps: &[SweepStep]) -> Vec<MetricId> {
    MetricId::in_scope(scope)
        .filter(|m| steps.first().is_none_or(|step| !m.lacks_mechanism(step)))
        .collect()
}

/// The input in its edge unit.
fn input_value(motion: Motion, input: f64) -> f64 {
    motion.input_unit().from_si(input)
}

/// The header: every column name, in order.
pub(crate) fn sweep_columns(motion: Motion, steps: &[SweepStep]) -> Vec<String> {
    columns(Lead::Input(motion), steps)
}

/// The header of a table whose rows start with `lead`'s fields.
fn columns(lead: Lead, steps: &[SweepStep]) -> Vec<String> {
    let wheel = scope(Scope::Wheel, steps);
    let mut names: Vec<String> = lead.columns().iter().map(|c| (*c).to_owned()).collect();
    names.extend(wheel.iter().map(|m| m.column().to_owned()));
    names.extend(wheel.iter().map(|m| format!("right_{}", m.column())));
    names.extend(
        scope(Scope::Axle, steps)
            .iter()
            .map(|m| m.column().to_owned()),
    );
    for m in lead.motion_metrics(steps) {
        names.push(m.column().to_owned());
        if m.scope() == Scope::Roll {
            names.push(format!("right_{}", m.column()));
        }
    }
    names.push("undefined".into());
    names
}

/// The motion's own metrics (roll rates, steering), in CSV order.
fn motion_metrics(motion: Motion, steps: &[SweepStep]) -> Vec<MetricId> {
    motion_scope(motion)
        .map(|s| scope(s, steps))
        .unwrap_or_default()
}

/// Writes the sweep as CSV. `track` is the axle's static track (m), for the roll columns.
/// Metrics are written in their shortest round-trip form (so a spreadsheet reads back exactly
/// what was computed; `1e-7` style for very small or large magnitudes), the input column to nine
/// decimals (`-10`, not `-10.000000000000002`).
pub fn write_sweep_csv(sweep: &Sweep, track: f64) -> String {
    write_sweep_csv_in(sweep, track, Convention::Iso)
}

/// [`write_sweep_csv`] with the points' coordinates (`*_x_mm`, `*_y_mm`, `*_z_mm`:
/// [`MetricId::coordinate_axis`]) in `convention`'s axes; other than ISO 8855, a first line
/// `# convention: …` says so. Angles, lengths, heights and ratios read the same in every
/// convention.
pub fn write_sweep_csv_in(sweep: &Sweep, track: f64, convention: Convention) -> String {
    let mut out = String::new();
    // Appending to a String cannot fail.
    let _ = write_rows(sweep, track, convention, |chunk| {
        out.push_str(chunk);
        Ok(())
    });
    out
}

/// A travel × rack grid (`AxleModel::sweep_grid`) as one CSV: a first column `rack_mm`, then
/// each rack position's bump sweep as [`write_sweep_csv`] writes it (one header, the first
/// non-empty sweep's columns).
pub fn write_grid_csv(rows: &[(f64, Sweep)], track: f64, convention: Convention) -> String {
    let mut out = String::new();
    if convention != Convention::Iso {
        out.push_str(&format!("# {}\n", convention.stamp()));
    }
    let mut header = false;
    for (rack, sweep) in rows {
        if sweep.steps.is_empty() {
            continue;
        }
        let csv = write_sweep_csv_in(sweep, track, convention);
        let mut lines = csv.lines().filter(|l| !l.starts_with('#'));
        let first = lines.next().unwrap_or_default();
        if !header {
            out.push_str("rack_mm,");
            out.push_str(first);
            out.push('\n');
            header = true;
        }
        let rack = super::number::format_mm(*rack);
        for line in lines {
            out.push_str(&rack);
            out.push(',');
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

/// [`write_sweep_csv`] streamed to `out` block by block, so a long sweep never holds its
/// whole text in memory.
///
/// # Errors
/// What `out` reports (a full disk, a closed pipe).
pub(crate) fn write_sweep_csv_to(
    out: &mut dyn std::io::Write,
    sweep: &Sweep,
    track: f64,
    convention: Convention,
) -> std::io::Result<()> {
    write_rows(sweep, track, convention, |chunk| {
        out.write_all(chunk.as_bytes())
    })
}

/// Formats the table and hands it to `flush` in order, in blocks of [`BLOCK_ROWS`] rows. A long
/// sweep's blocks are formatted on every core at once (numbers are most of the cost of a
/// sweep written to a file: 60 shortest round-trip numbers a row, about 2 µs on one core);
/// a short one on this thread.
fn write_rows(
    sweep: &Sweep,
    track: f64,
    convention: Convention,
    mut flush: impl FnMut(&str) -> std::io::Result<()>,
) -> std::io::Result<()> {
    if convention != Convention::Iso {
        flush(&format!("# {}\n", convention.stamp()))?;
    }
    let mut header = sweep_columns(sweep.motion, &sweep.steps).join(",");
    header.push('\n');
    flush(&header)?;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get().min(8));
    for wave in sweep.steps.chunks(BLOCK_ROWS * threads) {
        if threads == 1 || wave.len() <= BLOCK_ROWS {
            flush(&format_rows(
                wave,
                &sweep.steps,
                Lead::Input(sweep.motion),
                track,
                convention,
            ))?;
            continue;
        }
        let blocks: Vec<std::thread::Result<String>> = std::thread::scope(|scope| {
            let handles: Vec<_> = wave
                .chunks(BLOCK_ROWS)
                .map(|block| {
                    scope.spawn(move || {
                        format_rows(
                            block,
                            &sweep.steps,
                            Lead::Input(sweep.motion),
                            track,
                            convention,
                        )
                    })
                })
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

/// What a row's first fields are: a sweep's input, or a schedule row's number and inputs.
#[derive(Clone, Copy)]
enum Lead<'a> {
    Input(Motion),
    Schedule(&'a [AxleInputs]),
}

impl Lead<'_> {
    /// The names of the first fields.
    fn columns(self) -> Vec<&'static str> {
        match self {
            Lead::Input(motion) => vec![motion.input_column()],
            Lead::Schedule(_) => vec!["row", "travel_mm", "roll_deg", "rack_mm"],
        }
    }

    /// The motion's own metrics; none for a schedule, which mixes motions.
    fn motion_metrics(self, steps: &[SweepStep]) -> Vec<MetricId> {
        match self {
            Lead::Input(motion) => motion_metrics(motion, steps),
            Lead::Schedule(_) => Vec::new(),
        }
    }
}

/// A solved schedule as CSV: the axle's inputs first (`row` 1-based, `travel_mm`,
/// `roll_deg`, `rack_mm`: pitch and heave resolved into this axle's travel), then the wheel
/// and axle columns of [`write_sweep_csv`] (no motion-specific columns: a schedule mixes
/// motions), then `undefined`. Other than ISO 8855, a first line `# convention: …` says so.
pub fn write_schedule_csv(schedule: &Schedule, track: f64, convention: Convention) -> String {
    let mut out = String::new();
    if convention != Convention::Iso {
        out.push_str(&format!("# {}\n", convention.stamp()));
    }
    let lead = Lead::Schedule(&schedule.inputs);
    out.push_str(&columns(lead, &schedule.steps).join(","));
    out.push('\n');
    out.push_str(&format_rows(
        &schedule.steps,
        &schedule.steps,
        lead,
        track,
        convention,
    ));
    out
}

/// Rows per block handed to one thread (about 2.3 MB of text).
const BLOCK_ROWS: usize = 2048;

/// The rows of `steps`, formatted into one buffer (no allocation per number or row).
fn format_rows(
    steps: &[SweepStep],
    all: &[SweepStep],
    lead: Lead,
    track: f64,
    convention: Convention,
) -> String {
    // A coordinate's sign in the convention's axes (ISO 8855: all +1).
    let flip = |m: MetricId| {
        m.coordinate_axis()
            .map_or(1.0, |axis| convention.from_iso(glam::DVec3::ONE)[axis])
    };
    let wheel_metrics = scope(Scope::Wheel, all);
    let axle_metrics = scope(Scope::Axle, all);
    let motion_metrics = lead.motion_metrics(all);
    let mut out = String::with_capacity(steps.len() * 1280);
    let mut undefined = String::new();
    let mut number = zmij::Buffer::new();
    let mut fields = Vec::with_capacity(wheel_metrics.len());
    for step in steps {
        undefined.clear();
        match lead {
            Lead::Input(motion) => push_decimal(&mut out, input_value(motion, step.input)),
            Lead::Schedule(inputs) => {
                // The row's index is its input (`AxleModel::sweep_schedule`).
                let index = step.input as usize;
                let row = inputs.get(index).copied().unwrap_or_default();
                push_decimal(&mut out, (index + 1) as f64);
                for value in [m_to_mm(row.travel), rad_to_deg(row.roll), m_to_mm(row.rack)] {
                    out.push(',');
                    push_decimal(&mut out, value);
                }
            }
        }
        let mut push = |out: &mut String, prefix: &str, name: &str, value: Metric| {
            out.push(',');
            match value {
                Ok(v) => push_shortest(out, &mut number, v),
                Err(reason) => {
                    if !undefined.is_empty() {
                        undefined.push_str("; ");
                    }
                    undefined.push_str(prefix);
                    undefined.push_str(name);
                    undefined.push_str(": ");
                    undefined.push_str(Undefined::reason(reason));
                }
            }
        };
        // The left wheel; where the right wheel's metrics are the left's (a symmetric axle in
        // bump), its fields are the left's text again, only the lateral coordinates negated,
        // which saves formatting 25 of a row's 60 numbers.
        fields.clear();
        for m in &wheel_metrics {
            let start = out.len();
            let value = m.wheel_value(&step.metrics.left).unwrap_or(Ok(f64::NAN));
            push(&mut out, "", m.column(), value.map(|v| v * flip(*m)));
            fields.push(start..out.len());
        }
        let mirrored = step.metrics.right == step.metrics.left;
        for (m, field) in wheel_metrics.iter().zip(&fields) {
            let value = m.wheel_value(&step.metrics.right).unwrap_or(Ok(f64::NAN));
            if m.is_lateral_coordinate() {
                push(&mut out, "right_", m.column(), value.map(|v| -v * flip(*m)));
            } else if mirrored && value.is_ok() {
                out.extend_from_within(field.clone());
            } else {
                push(&mut out, "right_", m.column(), value.map(|v| v * flip(*m)));
            }
        }
        for m in axle_metrics.iter().chain(&motion_metrics) {
            let value = m.value(step, Side::Left, track).map(|v| v * flip(*m));
            push(&mut out, "", m.column(), value);
            if m.scope() == Scope::Roll {
                push(
                    &mut out,
                    "right_",
                    m.column(),
                    m.value(step, Side::Right, track),
                );
            }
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
