//! Test schedules as CSV: a rig's list of input rows, paired by index (travel with rack, roll
//! with rack, heave with pitch), read into one axle's [`AxleInputs`].
//!
//! ```text
//! # any comment
//! travel_mm,rack_mm
//! 0,0
//! 20,-10
//! ```
//!
//! Columns, any of them in any order, each at most once: `travel_mm` (parallel wheel travel,
//! bump positive), `heave_mm` (the same for the whole car: both axles' wheels by it),
//! `roll_deg` (positive when the body leans right), `rack_mm` (positive toward +Y),
//! `pitch_deg` (body rotation about +Y, ISO 8855: positive nose down). Pitch turns about the
//! wheelbase's midpoint, so an axle at X gets the parallel travel `(X + L/2) tan θ` (the front,
//! X = 0, bump by `(L/2) tan θ`; the rear, X = −L, rebound), added to heave. `travel_mm` and
//! `heave_mm` are the same input for one axle: a file gives one of them. A missing column is
//! 0 on every row.

/// The solved schedule as CSV is the sweep CSV's, led by the rows' inputs.
pub use super::sweep_csv::write_schedule_csv;
use crate::kinematics::{AxleInputs, AxlePosition};
use crate::units::{MAX_INPUT_MM, MAX_ROLL_DEG, deg_to_rad, mm_to_m};

/// The columns a schedule may have.
pub const SCHEDULE_COLUMNS: [&str; 5] =
    ["travel_mm", "heave_mm", "roll_deg", "rack_mm", "pitch_deg"];

/// The most rows a schedule may have (as a sweep's steps).
pub const MAX_ROWS: usize = 100_000;

/// A schedule that cannot be read. Lines are 1-based.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScheduleError {
    #[error("the schedule is empty: no header")]
    Empty,
    #[error(transparent)]
    Csv(#[from] super::csv_rows::CsvError),
    #[error("the schedule has a header and no rows")]
    NoRows,
    #[error("line {line}: the schedule has more than {MAX_ROWS} rows")]
    TooMany { line: usize },
    #[error("line {line}: unknown column `{name}` (expected some of {})", SCHEDULE_COLUMNS.join(", "))]
    UnknownColumn { line: usize, name: String },
    #[error("line {line}: column `{name}` appears twice")]
    Duplicate { line: usize, name: String },
    #[error("line {line}: `travel_mm` and `heave_mm` are the same input for one axle: give one")]
    TravelAndHeave { line: usize },
    #[error("line {line}: expected {expected} fields, found {found}")]
    FieldCount {
        line: usize,
        expected: usize,
        found: usize,
    },
    #[error("line {line}: `{column}` is not a finite number: `{value}`")]
    Number {
        line: usize,
        column: &'static str,
        value: String,
    },
    #[error("line {line}: `{column}` = {value} is beyond ±{limit}")]
    OutOfRange {
        line: usize,
        column: &'static str,
        value: f64,
        limit: f64,
    },
}

/// The rows of a schedule, for the axle at `position` of a car with `wheelbase` (m), and the
/// file line of each row (for messages).
///
/// # Errors
/// [`ScheduleError`], naming the line and column.
pub fn parse_schedule(
    text: &str,
    position: AxlePosition,
    wheelbase: f64,
) -> Result<(Vec<AxleInputs>, Vec<usize>), ScheduleError> {
    let records = super::csv_rows::records(text)?;
    let mut lines = records.iter().map(|r| (r.line, r.cells()));
    let (header_line, header) = lines.next().ok_or(ScheduleError::Empty)?;
    let mut columns: Vec<&'static str> = Vec::new();
    for name in header {
        let Some(&column) = SCHEDULE_COLUMNS.iter().find(|c| **c == name) else {
            return Err(ScheduleError::UnknownColumn {
                line: header_line,
                name: name.to_owned(),
            });
        };
        if columns.contains(&column) {
            return Err(ScheduleError::Duplicate {
                line: header_line,
                name: name.to_owned(),
            });
        }
        columns.push(column);
    }
    if columns.contains(&"travel_mm") && columns.contains(&"heave_mm") {
        return Err(ScheduleError::TravelAndHeave { line: header_line });
    }
    // Pitch's lever arm: the axle's X from the wheelbase's midpoint.
    let axle_x = match position {
        AxlePosition::Front => 0.0,
        AxlePosition::Rear => -wheelbase,
    };
    let arm = axle_x + 0.5 * wheelbase;
    let mut rows = Vec::new();
    let mut row_lines = Vec::new();
    for (line, fields) in lines {
        if rows.len() == MAX_ROWS {
            return Err(ScheduleError::TooMany { line });
        }
        if fields.len() != columns.len() {
            return Err(ScheduleError::FieldCount {
                line,
                expected: columns.len(),
                found: fields.len(),
            });
        }
        let mut inputs = AxleInputs::default();
        for (&column, field) in columns.iter().zip(&fields) {
            let value = field
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| ScheduleError::Number {
                    line,
                    column,
                    value: (*field).to_owned(),
                })?;
            let limit = if column.ends_with("_deg") {
                MAX_ROLL_DEG
            } else {
                MAX_INPUT_MM
            };
            if value.abs() > limit {
                return Err(ScheduleError::OutOfRange {
                    line,
                    column,
                    value,
                    limit,
                });
            }
            match column {
                "travel_mm" | "heave_mm" => inputs.travel += mm_to_m(value),
                "roll_deg" => inputs.roll = deg_to_rad(value),
                "rack_mm" => inputs.rack = mm_to_m(value),
                _ => inputs.travel += arm * deg_to_rad(value).tan(),
            }
        }
        rows.push(inputs);
        row_lines.push(line);
    }
    if rows.is_empty() {
        return Err(ScheduleError::NoRows);
    }
    Ok((rows, row_lines))
}
