//! Hardpoint tables as CSV (docs/definitions.md): header `name,x_mm,y_mm,z_mm`, one row per point,
//! left corner, ISO 8855. Lines starting with `#` are comments; blank lines are skipped.
//!
//! Right-side overrides (points of the right corner that are not the mirror of the left) travel
//! in a fifth column, `side`: header `name,x_mm,y_mm,z_mm,side`, `left` (the default, also for
//! an empty field) or `right`; a right row gives the point where it really is (Y < 0). A table
//! without overrides is written in the four-column form.
//!
//! A table says which axis convention its coordinates are in (`crate::io::convention`) on a
//! comment line before the header, `# convention: iso (X forward, Y left, Z up; mm)`; a table
//! without one is ISO 8855.

use std::collections::BTreeMap;

use crate::kinematics::{Hardpoints, Part, PointId, Side, Topology};
use crate::units::point_mm_to_m;

use super::convention::{Convention, agree};

use super::number::format_mm;

/// The header line.
pub(crate) const HEADER: &str = "name,x_mm,y_mm,z_mm";

/// The header line of a table with right-side overrides.
pub(crate) const HEADER_WITH_SIDE: &str = "name,x_mm,y_mm,z_mm,side";

pub use crate::units::MAX_COORDINATE_MM;

/// A hardpoint table that cannot be read. Lines are 1-based.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TableError {
    #[error(
        "line {line}: expected the header `{HEADER}` (or `{HEADER_WITH_SIDE}`), found `{found}`"
    )]
    Header { line: usize, found: String },
    #[error(transparent)]
    Csv(#[from] super::csv_rows::CsvError),
    #[error("line {line}: expected {expected} fields ({header}), found {found}")]
    FieldCount {
        line: usize,
        expected: usize,
        header: &'static str,
        found: usize,
    },
    #[error("line {line}: `{column}` is not a finite number: `{value}`")]
    Number {
        line: usize,
        column: &'static str,
        value: String,
    },
    #[error("line {line}: `{column}` = {value} mm is beyond ±{MAX_COORDINATE_MM} mm")]
    OutOfRange {
        line: usize,
        column: &'static str,
        value: f64,
    },
    #[error("line {line}: `side` is `{value}`, expected left or right")]
    Side { line: usize, value: String },
    #[error("line {line}: `{name}` is not a {topology} point")]
    UnknownPoint {
        line: usize,
        name: String,
        topology: &'static str,
    },
    #[error("line {line}: `{point}` ({side}) appears twice (first on line {first})")]
    Duplicate {
        line: usize,
        point: PointId,
        side: Side,
        first: usize,
    },
    #[error("the table has no row for {}", names(.0))]
    Missing(Vec<PointId>),
    #[error("the table is empty: no header")]
    Empty,
    #[error("line {line}: {message}")]
    Convention { line: usize, message: String },
}

impl TableError {
    /// The line (1-based) the error is on, if it is about one.
    pub fn line(&self) -> Option<usize> {
        match self {
            TableError::Header { line, .. }
            | TableError::FieldCount { line, .. }
            | TableError::Number { line, .. }
            | TableError::OutOfRange { line, .. }
            | TableError::Side { line, .. }
            | TableError::UnknownPoint { line, .. }
            | TableError::Duplicate { line, .. }
            | TableError::Convention { line, .. } => Some(*line),
            TableError::Csv(e) => Some(e.line),
            TableError::Missing(_) | TableError::Empty => None,
        }
    }

    /// The column (`x_mm`, `side`, `name`) the error is about, if one.
    pub fn column(&self) -> Option<&'static str> {
        match self {
            TableError::Number { column, .. } | TableError::OutOfRange { column, .. } => {
                Some(column)
            }
            TableError::Side { .. } => Some("side"),
            TableError::UnknownPoint { .. } | TableError::Duplicate { .. } => Some("name"),
            _ => None,
        }
    }
}

/// "a, b, c".
fn names(points: &[PointId]) -> String {
    let names: Vec<&str> = points.iter().map(|p| p.name()).collect();
    names.join(", ")
}

/// A table read back: the left corner's points and the right-side overrides.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HardpointTable {
    pub left: Hardpoints,
    /// Right-corner points in the vehicle frame (Y < 0); empty when the right is the mirror.
    pub right: Hardpoints,
}

/// Writes a hardpoint table in ISO 8855: the left corner in name order, then the right-side
/// overrides.
pub fn write_hardpoint_table(left: &Hardpoints, right_overrides: &Hardpoints) -> String {
    write_hardpoint_table_in(left, right_overrides, Convention::Iso)
}

/// [`write_hardpoint_table`] with the coordinates in `convention`'s axes, which its first line
/// states.
pub fn write_hardpoint_table_in(
    left: &Hardpoints,
    right_overrides: &Hardpoints,
    convention: Convention,
) -> String {
    let with_side = !right_overrides.is_empty();
    let mut out = format!("# {}\n", convention.stamp());
    out.push_str(if with_side { HEADER_WITH_SIDE } else { HEADER });
    out.push('\n');
    for (side, points) in [(Side::Left, left), (Side::Right, right_overrides)] {
        for (name, p) in points.iter() {
            let p = convention.from_iso(p);
            out.push_str(&format!(
                "{name},{},{},{}",
                format_mm(p.x),
                format_mm(p.y),
                format_mm(p.z)
            ));
            if with_side {
                out.push(',');
                out.push_str(side.name());
            }
            out.push('\n');
        }
    }
    out
}

/// Reads a hardpoint table for `topology`: every required left point must be there, every name
/// must belong to the topology, none twice on a side, every coordinate within
/// ±[`MAX_COORDINATE_MM`].
///
/// # Errors
/// [`TableError`] naming the line and the field.
pub fn parse_hardpoint_table(text: &str, topology: Topology) -> Result<HardpointTable, TableError> {
    parse_hardpoint_table_in(text, topology, None)
}

/// [`parse_hardpoint_table`] for a table in `asked`'s axes (`None`: whatever the table states,
/// ISO 8855 if it states none); the points come back in ISO 8855.
///
/// # Errors
/// As [`parse_hardpoint_table`], and [`TableError::Convention`] when the table states another
/// convention than asked for, or an unknown one.
pub fn parse_hardpoint_table_in(
    text: &str,
    topology: Topology,
    asked: Option<Convention>,
) -> Result<HardpointTable, TableError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut stated = None;
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        let Some(comment) = line.strip_prefix('#') else {
            if line.is_empty() {
                continue;
            }
            break;
        };
        match Convention::read_stamp(comment) {
            Some(Ok(c)) => stated = Some((i + 1, c)),
            Some(Err(unknown)) => {
                return Err(TableError::Convention {
                    line: i + 1,
                    message: unknown.to_string(),
                });
            }
            None => {}
        }
    }
    let convention = agree(stated.map(|s| s.1), asked).map_err(|error| TableError::Convention {
        line: stated.map_or(1, |s| s.0),
        message: error.to_string(),
    })?;
    let mut table = parse_iso_rows(text, topology)?;
    if convention != Convention::Iso {
        for points in [&mut table.left, &mut table.right] {
            for p in points.values_mut() {
                *p = convention.to_iso(*p);
            }
        }
    }
    Ok(table)
}

/// The rows of a table as written (coordinates taken as they stand).
fn parse_iso_rows(text: &str, topology: Topology) -> Result<HardpointTable, TableError> {
    let records = super::csv_rows::records(text)?;
    let mut rows = records.iter().map(|r| (r.line, r.cells()));
    let (header_line, header) = rows.next().ok_or(TableError::Empty)?;
    let (columns, header_text) = match header.join(",").as_str() {
        HEADER => (4, HEADER),
        HEADER_WITH_SIDE => (5, HEADER_WITH_SIDE),
        _ => {
            return Err(TableError::Header {
                line: header_line,
                found: header.join(","),
            });
        }
    };
    let mut table = HardpointTable::default();
    let mut first_seen = BTreeMap::new();
    for (line, fields) in rows {
        if fields.len() != columns {
            return Err(TableError::FieldCount {
                line,
                expected: columns,
                header: header_text,
                found: fields.len(),
            });
        }
        let name = fields[0];
        // Subframe mounts are hardpoints of any axle with a subframe: the design says whether
        // it has one.
        let Some(point) = PointId::from_name(name)
            .filter(|p| topology.knows_point(*p) || p.part() == Part::Subframe)
        else {
            return Err(TableError::UnknownPoint {
                line,
                name: name.to_owned(),
                topology: topology.file_name(),
            });
        };
        let side = match fields.get(4).copied() {
            None | Some("" | "left") => Side::Left,
            Some("right") => Side::Right,
            Some(other) => {
                return Err(TableError::Side {
                    line,
                    value: other.to_owned(),
                });
            }
        };
        if let Some(first) = first_seen.insert((point, side), line) {
            return Err(TableError::Duplicate {
                line,
                point,
                side,
                first,
            });
        }
        let mut xyz = [0.0; 3];
        for (k, column) in ["x_mm", "y_mm", "z_mm"].into_iter().enumerate() {
            let value = fields[k + 1]
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| TableError::Number {
                    line,
                    column,
                    value: fields[k + 1].to_owned(),
                })?;
            if value.abs() > MAX_COORDINATE_MM {
                return Err(TableError::OutOfRange {
                    line,
                    column,
                    value,
                });
            }
            xyz[k] = value;
        }
        let points = match side {
            Side::Left => &mut table.left,
            Side::Right => &mut table.right,
        };
        points.set(point, point_mm_to_m(xyz));
    }
    let missing: Vec<PointId> = topology
        .required_points()
        .iter()
        .copied()
        .filter(|p| table.left.get(*p).is_none())
        .collect();
    if !missing.is_empty() {
        return Err(TableError::Missing(missing));
    }
    Ok(table)
}
