//! Hardpoint tables as CSV (CONVENTIONS.md): header `name,x_mm,y_mm,z_mm`, one row per point,
//! left corner, ISO 8855. Lines starting with `#` are comments; blank lines are skipped.

use std::collections::BTreeSet;

use crate::kinematics::{Hardpoints, Topology};
use crate::units::point_mm_to_m;

use super::number::format_mm;

/// The header line.
pub const HEADER: &str = "name,x_mm,y_mm,z_mm";

/// A hardpoint table that cannot be read. Lines are 1-based.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TableError {
    #[error("line {line}: expected the header `{HEADER}`, found `{found}`")]
    Header { line: usize, found: String },
    #[error("line {line}: expected 4 fields (name,x_mm,y_mm,z_mm), found {found}")]
    FieldCount { line: usize, found: usize },
    #[error("line {line}: `{column}` is not a finite number: `{value}`")]
    Number {
        line: usize,
        column: &'static str,
        value: String,
    },
    #[error("line {line}: `{name}` is not a {topology} point")]
    UnknownPoint {
        line: usize,
        name: String,
        topology: &'static str,
    },
    #[error("line {line}: `{name}` appears twice (first on line {first})")]
    Duplicate {
        line: usize,
        name: String,
        first: usize,
    },
    #[error("the table has no row for {}", .0.join(", "))]
    Missing(Vec<&'static str>),
    #[error("the table is empty: no header")]
    Empty,
}

/// Writes a hardpoint table (left corner), points in name order.
pub fn write_hardpoint_table(points: &Hardpoints) -> String {
    let mut out = String::from(HEADER);
    out.push('\n');
    for (name, p) in &points.0 {
        out.push_str(&format!(
            "{name},{},{},{}\n",
            format_mm(p.x),
            format_mm(p.y),
            format_mm(p.z)
        ));
    }
    out
}

/// Reads a hardpoint table for `topology`: every required point must be there, every name must
/// belong to the topology, none twice.
///
/// # Errors
/// [`TableError`] naming the line and the field.
pub fn parse_hardpoint_table(text: &str, topology: Topology) -> Result<Hardpoints, TableError> {
    let mut rows = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let (header_line, header) = rows.next().ok_or(TableError::Empty)?;
    let normalised: String = header
        .split(',')
        .map(str::trim)
        .collect::<Vec<_>>()
        .join(",");
    if normalised != HEADER {
        return Err(TableError::Header {
            line: header_line,
            found: header.to_owned(),
        });
    }
    let mut points = Hardpoints::default();
    let mut first_seen = std::collections::BTreeMap::new();
    for (line, row) in rows {
        let fields: Vec<&str> = row.split(',').map(str::trim).collect();
        if fields.len() != 4 {
            return Err(TableError::FieldCount {
                line,
                found: fields.len(),
            });
        }
        let name = fields[0];
        if !topology.knows_point(name) {
            return Err(TableError::UnknownPoint {
                line,
                name: name.to_owned(),
                topology: topology.file_name(),
            });
        }
        if let Some(first) = first_seen.insert(name.to_owned(), line) {
            return Err(TableError::Duplicate {
                line,
                name: name.to_owned(),
                first,
            });
        }
        let mut xyz = [0.0; 3];
        for (k, column) in ["x_mm", "y_mm", "z_mm"].into_iter().enumerate() {
            xyz[k] = fields[k + 1]
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| TableError::Number {
                    line,
                    column,
                    value: fields[k + 1].to_owned(),
                })?;
        }
        points.set(name, point_mm_to_m(xyz));
    }
    let present: BTreeSet<&str> = points.0.keys().map(String::as_str).collect();
    let missing: Vec<&'static str> = topology
        .required_points()
        .iter()
        .copied()
        .filter(|n| !present.contains(n))
        .collect();
    if !missing.is_empty() {
        return Err(TableError::Missing(missing));
    }
    Ok(points)
}
