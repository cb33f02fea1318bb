//! Adams/Car hardpoints in and out: the `[HARDPOINT]` table of a subsystem (`.sub`) file, or
//! the `hpl_`/`hpr_` table a template exports.
//!
//! **Frame.** Adams/Car axes are X rearward, Y right, Z up ([`Convention::Adams`]), same
//! origin; lengths in the `[UNITS]` block's `LENGTH` (`mm` when absent; `cm`, `meter` also
//! read). A `left/right` row gives the left point (so Y < 0 there), mirrored for the right.
//!
//! **Names.** Hardpoint's names are Adams/Car's template names (`lca_front`, `uca_outer`,
//! `tierod_inner`, `wheel_center`, …; docs/definitions.md); besides, `top_mount` is `strut_top`,
//! `lower_strut_mount` `strut_lower`, `lower_spring_seat` and `upper_spring_seat` the spring's
//! ends. Names the topology lacks are reported and left out, never guessed.

use glam::DVec3;

use super::convention::Convention;
use super::number::format_mm;
use crate::kinematics::{Hardpoints, Part, PointId, Topology};
use crate::units::MAX_COORDINATE_MM;

/// An Adams table that cannot be read, with its line and, where one is at fault, its column
/// (the 1-based field of the row).
#[derive(Debug, Clone, PartialEq)]
pub struct AdamsError {
    pub line: usize,
    pub column: Option<usize>,
    pub message: String,
}

impl std::fmt::Display for AdamsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "line {}", self.line)?;
        if let Some(column) = self.column {
            write!(f, ", column {column}")?;
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for AdamsError {}

fn error(line: usize, column: Option<usize>, message: String) -> AdamsError {
    AdamsError {
        line,
        column,
        message,
    }
}

/// Where a row's fields are: from the table's `{hardpoint_name symmetry x_value y_value
/// z_value}` header (in any order), or without one `name [symmetry] x y z`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Layout {
    name: usize,
    symmetry: Option<usize>,
    xyz: [usize; 3],
    fields: usize,
}

impl Layout {
    /// The header's columns, each named once; an unknown or missing column is an error.
    fn from_header(inner: &str, line: usize) -> Result<Layout, AdamsError> {
        let mut name = None;
        let mut symmetry = None;
        let mut xyz = [None; 3];
        let columns: Vec<&str> = inner.split_whitespace().collect();
        for (k, column) in columns.iter().enumerate() {
            let slot = match column.to_ascii_lowercase().as_str() {
                "hardpoint_name" | "name" => &mut name,
                "symmetry" => &mut symmetry,
                "x_value" | "x" => &mut xyz[0],
                "y_value" | "y" => &mut xyz[1],
                "z_value" | "z" => &mut xyz[2],
                _ => {
                    return Err(error(
                        line,
                        Some(k + 1),
                        format!(
                            "unknown column `{column}` (expected hardpoint_name, symmetry, x_value, y_value, z_value)"
                        ),
                    ));
                }
            };
            if slot.replace(k).is_some() {
                return Err(error(line, Some(k + 1), format!("column `{column}` twice")));
            }
        }
        let missing = |what: &str| error(line, None, format!("the header has no `{what}` column"));
        Ok(Layout {
            name: name.ok_or_else(|| missing("hardpoint_name"))?,
            symmetry,
            xyz: [
                xyz[0].ok_or_else(|| missing("x_value"))?,
                xyz[1].ok_or_else(|| missing("y_value"))?,
                xyz[2].ok_or_else(|| missing("z_value"))?,
            ],
            fields: columns.len(),
        })
    }

    /// Without a header: four fields (`name x y z`) or five (`name symmetry x y z`).
    fn bare(fields: usize) -> Option<Layout> {
        match fields {
            4 => Some(Layout {
                name: 0,
                symmetry: None,
                xyz: [1, 2, 3],
                fields,
            }),
            5 => Some(Layout {
                name: 0,
                symmetry: Some(1),
                xyz: [2, 3, 4],
                fields,
            }),
            _ => None,
        }
    }
}

/// Hardpoints read from an Adams file (ISO 8855, m), and what was left out.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct AdamsTable {
    pub left: Hardpoints,
    /// Names of the file the topology does not know, with their lines.
    pub unknown: Vec<(usize, String)>,
}

/// Adams names that are not ours.
const ALIASES: &[(&str, PointId)] = &[
    ("top_mount", PointId::StrutTop),
    ("lower_strut_mount", PointId::StrutLower),
    ("lower_spring_seat", PointId::SpringLower),
    ("upper_spring_seat", PointId::SpringUpper),
];

fn point_named(name: &str) -> Option<PointId> {
    PointId::from_name(name).or_else(|| {
        ALIASES
            .iter()
            .find(|(alias, _)| *alias == name)
            .map(|(_, id)| *id)
    })
}

/// Units of an Adams `LENGTH` per metre (divided by, as the design reader divides mm by 1000,
/// so mm values read back bit for bit).
fn length_unit(value: &str) -> Option<f64> {
    match value.to_ascii_lowercase().as_str() {
        "mm" | "millimeter" | "millimeters" => Some(1e3),
        "cm" | "centimeter" | "centimeters" => Some(1e2),
        "m" | "meter" | "meters" => Some(1.0),
        _ => None,
    }
}

fn unquote(token: &str) -> &str {
    token.trim().trim_matches(|c| c == '\'' || c == '"')
}

/// A `$` comment line: a convention stamp, if it is one, must be Adams's.
fn check_stamp(comment: &str, line: usize) -> Result<(), AdamsError> {
    match Convention::read_stamp(comment) {
        Some(Ok(Convention::Adams)) | None => Ok(()),
        Some(Ok(other)) => Err(error(
            line,
            None,
            format!(
                "the file says it is in the {other} convention, but Adams/Car files are in Adams axes ({})",
                Convention::Adams.axes()
            ),
        )),
        Some(Err(unknown)) => Err(error(line, None, unknown.to_string())),
    }
}

/// A `[UNITS]` line `KEY = 'value'`: the length unit (units per metre) where it is LENGTH.
fn units_line(trimmed: &str, line: usize) -> Result<Option<f64>, AdamsError> {
    let Some((key, value)) = trimmed.split_once('=') else {
        return Err(error(
            line,
            None,
            format!("`{trimmed}`: a [UNITS] line is KEY = 'value'"),
        ));
    };
    let value = unquote(value);
    if value.is_empty() || key.trim().is_empty() {
        return Err(error(
            line,
            None,
            format!("`{trimmed}`: a [UNITS] line is KEY = 'value'"),
        ));
    }
    if !key.trim().eq_ignore_ascii_case("LENGTH") {
        return Ok(None);
    }
    length_unit(value).map(Some).ok_or_else(|| {
        error(
            line,
            None,
            format!("LENGTH = '{value}': expected mm, cm or meter"),
        )
    })
}

/// Every point the topology needs has a row.
fn check_complete(table: &AdamsTable, topology: Topology, last: usize) -> Result<(), AdamsError> {
    let missing: Vec<&str> = topology
        .required_points()
        .iter()
        .filter(|p| table.left.get(**p).is_none())
        .map(|p| p.name())
        .collect();
    if !missing.is_empty() {
        Err(error(
            last,
            None,
            format!(
                "no row for {} (a {} needs it)",
                missing.join(", "),
                topology.file_name()
            ),
        ))
    } else {
        Ok(())
    }
}

/// One hardpoint row as read: its name (without `hpl_`/`hpr_`), whether it is the right
/// side's, its point in metres (Adams axes).
struct Row {
    name: String,
    /// Its name's column, 1-based.
    name_column: usize,
    right: bool,
    xyz: [f64; 3],
}

/// A hardpoint row by the table's `layout` (or the bare `name [symmetry] x y z`).
fn hardpoint_row(
    trimmed: &str,
    line: usize,
    layout: Option<Layout>,
    per_metre: f64,
) -> Result<Row, AdamsError> {
    let tokens: Vec<&str> = trimmed
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
        .collect();
    let row = match layout {
        Some(l) if tokens.len() == l.fields => l,
        Some(l) => {
            return Err(error(
                line,
                Some(tokens.len().min(l.fields) + 1),
                format!(
                    "{} fields where the header names {}: `{trimmed}`",
                    tokens.len(),
                    l.fields
                ),
            ));
        }
        None => Layout::bare(tokens.len()).ok_or_else(|| {
            error(
                line,
                None,
                format!(
                    "expected a hardpoint row (name [symmetry] x y z), found {} fields: `{trimmed}`",
                    tokens.len()
                ),
            )
        })?,
    };
    let name = unquote(tokens[row.name]);
    let (name, prefixed_right) = match (name.strip_prefix("hpl_"), name.strip_prefix("hpr_")) {
        (Some(n), _) => (n, false),
        (_, Some(n)) => (n, true),
        _ => (name, false),
    };
    let right = match row
        .symmetry
        .map(|k| (k, unquote(tokens[k]).to_ascii_lowercase()))
    {
        None => prefixed_right,
        Some((_, s)) if s == "left/right" || s == "left" || s == "single" => prefixed_right,
        Some((_, s)) if s == "right" => true,
        Some((k, s)) => {
            return Err(error(
                line,
                Some(k + 1),
                format!("`{name}`: symmetry `{s}` (expected left/right, left, right or single)"),
            ));
        }
    };
    let mut xyz = [0.0; 3];
    for (axis, &k) in row.xyz.iter().enumerate() {
        let token = tokens[k];
        let value = unquote(token)
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                error(
                    line,
                    Some(k + 1),
                    format!("`{name}`: `{token}` is not a number"),
                )
            })?;
        if crate::units::m_to_mm(value / per_metre).abs() > MAX_COORDINATE_MM {
            return Err(error(
                line,
                Some(k + 1),
                format!("`{name}`: {value} is beyond ±100 m"),
            ));
        }
        xyz[axis] = value / per_metre;
    }
    Ok(Row {
        name: name.to_owned(),
        name_column: row.name + 1,
        right,
        xyz,
    })
}

/// Reads the hardpoints of an Adams subsystem or hardpoint table for `topology`.
///
/// Rows are read by the table's header (`{hardpoint_name symmetry x_value y_value z_value}`,
/// columns in any order), or without one as `name [symmetry] x y z`; a row with another number
/// of fields, a symmetry other than `left/right`, `left`, `right` or `single`, a `[UNITS]` line
/// that is not `KEY = 'value'`, or a convention stamp other than Adams's is an error.
///
/// # Errors
/// [`AdamsError`] with the line (and column): no hardpoint rows, a field that is not a number,
/// a coordinate beyond ±100 m, an unknown length unit, a point twice, a required point missing.
pub fn parse_adams(text: &str, topology: Topology) -> Result<AdamsTable, AdamsError> {
    let mut section = String::new();
    let mut per_metre = 1e3;
    let mut table = AdamsTable::default();
    let mut first_seen = std::collections::BTreeMap::new();
    let mut rows = 0;
    let mut layout: Option<Layout> = None;
    let bare_table = !text.contains('[');
    // Lines as a person counts them: `\n`, `\r\n` or a lone `\r` (an old Mac file).
    let mut line = 0;
    let mut after_cr = false;
    for raw in text.split_inclusive(['\n', '\r']) {
        // A CRLF pair ends one line, not two.
        let ends_cr = raw.ends_with('\r');
        if !(after_cr && raw == "\n") {
            line += 1;
        }
        after_cr = ends_cr;
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('!') {
            continue;
        }
        if let Some(comment) = trimmed.strip_prefix('$') {
            check_stamp(comment, line)?;
            continue;
        }
        if let Some(name) = trimmed.strip_prefix('[').and_then(|s| s.strip_suffix(']')) {
            section = name.trim().to_ascii_uppercase();
            continue;
        }
        if section == "UNITS" {
            if let Some(unit) = units_line(trimmed, line)? {
                per_metre = unit;
            }
            continue;
        }
        let in_table = bare_table || section == "HARDPOINT" || section == "HARDPOINTS";
        if !in_table {
            continue;
        }
        if let Some(inner) = trimmed
            .strip_prefix('{')
            .and_then(|s| s.strip_suffix('}'))
            .or_else(|| trimmed.strip_prefix('(').and_then(|s| s.strip_suffix(')')))
        {
            layout = Some(Layout::from_header(inner, line)?);
            continue;
        }
        let Row {
            name,
            name_column,
            right,
            xyz,
        } = hardpoint_row(trimmed, line, layout, per_metre)?;
        let name = name.as_str();
        rows += 1;
        if right {
            // The right side of a symmetric pair is the mirror of the left: nothing to add.
            continue;
        }
        // The topology's points, and a subframe's mounts (`subframe_front`, …), which any
        // topology may carry.
        let known = |id: &PointId| topology.knows_point(*id) || id.part() == Part::Subframe;
        let Some(id) = point_named(name).filter(known) else {
            table.unknown.push((line, name.to_owned()));
            continue;
        };
        if let Some(first) = first_seen.insert(id, line) {
            return Err(error(
                line,
                Some(name_column),
                format!("`{id}` appears twice (first on line {first})"),
            ));
        }
        table
            .left
            .set(id, Convention::Adams.to_iso(DVec3::from_array(xyz)));
    }
    let last = line.max(1);
    if rows == 0 {
        return Err(error(
            last,
            None,
            "no hardpoint rows: expected a [HARDPOINT] block or an hpl_ table".into(),
        ));
    }
    check_complete(&table, topology, last)?;
    Ok(table)
}

/// Writes the left corner's points as an Adams subsystem's `[UNITS]` and `[HARDPOINT]` blocks
/// (mm, Adams axes, `left/right` symmetry), stamped with the convention.
pub fn write_adams(points: &Hardpoints, title: &str) -> String {
    let mut out = String::new();
    out.push_str("$---------------------------------------------------------------MDI_HEADER\n");
    out.push_str("[MDI_HEADER]\n FILE_TYPE = 'sub'\n FILE_VERSION = 4.0\n FILE_FORMAT = 'ASCII'\n");
    out.push_str(&format!("$ {title}, written by Hardpoint\n"));
    out.push_str(&format!("$ {}\n", Convention::Adams.stamp()));
    out.push_str("$--------------------------------------------------------------------UNITS\n");
    out.push_str(
        "[UNITS]\n LENGTH = 'mm'\n ANGLE = 'degrees'\n FORCE = 'newton'\n MASS = 'kg'\n TIME = 'second'\n",
    );
    out.push_str("$----------------------------------------------------------------HARDPOINT\n");
    out.push_str("[HARDPOINT]\n{hardpoint_name  symmetry  x_value  y_value  z_value}\n");
    for (id, p) in points.iter() {
        let p = Convention::Adams.from_iso(p);
        out.push_str(&format!(
            "'{id}'  'left/right'  {}  {}  {}\n",
            format_mm(p.x),
            format_mm(p.y),
            format_mm(p.z)
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_with_every_coordinate_different_goes_to_adams_axes_and_back() {
        let mut points = Hardpoints::default();
        points.set(PointId::LcaFront, DVec3::new(0.231, 0.356, 0.124));
        let text = write_adams(&points, "t");
        assert!(
            text.contains("'lca_front'  'left/right'  -231  -356  124"),
            "{text}"
        );
        let mut table = String::from(&text);
        table.push_str("'top_mount' 'left/right' 1 2 3\n'hpr_lca_front' 'single' 1 2 3\n");
        let err = parse_adams(&table, Topology::MacPherson).unwrap_err();
        assert!(err.message.contains("lca_outer"), "{err}");
        let mut full = Hardpoints::default();
        for (k, id) in Topology::DoubleWishbone
            .required_points()
            .iter()
            .enumerate()
        {
            full.set(
                *id,
                DVec3::new(0.1 + k as f64 * 0.01, 0.3, 0.2 + k as f64 * 0.003),
            );
        }
        let back = parse_adams(&write_adams(&full, "t"), Topology::DoubleWishbone).unwrap();
        for (id, p) in full.iter() {
            assert!((back.left.get(id).unwrap() - p).length() < 1e-12, "{id}");
        }
    }

    #[test]
    fn units_and_template_tables_are_read() {
        let text =
            "hpl_lca_front, -0.5, -0.3, 0.1\nhpr_lca_front, -0.5, 0.3, 0.1\nhpl_wing, 1, 2, 3\n";
        let err = parse_adams(text, Topology::DoubleWishbone).unwrap_err();
        assert!(err.message.contains("lca_rear"));
        let metres =
            "[UNITS]\n LENGTH = 'meter'\n[HARDPOINT]\n'wheel_center' 'left/right' 0 -0.8 0.3\n";
        let err = parse_adams(metres, Topology::DoubleWishbone).unwrap_err();
        assert!(err.message.contains("lca_front"));
        let bad = "[UNITS]\n LENGTH = 'furlong'\n";
        assert_eq!(
            parse_adams(bad, Topology::DoubleWishbone).unwrap_err().line,
            2
        );
        let nan = "[HARDPOINT]\n'lca_front' 'left/right' 1 x 3\n";
        assert_eq!(
            parse_adams(nan, Topology::DoubleWishbone).unwrap_err().line,
            2
        );
    }

    /// A table whose numbers are in another order than x y z, and every way a row can be
    /// wrong, by line and column.
    #[test]
    fn rows_are_read_by_their_header_and_bad_rows_are_named() {
        let mut points = Hardpoints::default();
        for (k, id) in Topology::DoubleWishbone
            .required_points()
            .iter()
            .enumerate()
        {
            points.set(
                *id,
                DVec3::new(0.1 + k as f64 * 0.01, 0.3, 0.2 + k as f64 * 0.003),
            );
        }
        let text = write_adams(&points, "t");
        // The same table with its columns reordered z, x, symmetry, y (and CR-only lines).
        let mut reordered = String::new();
        for l in text.lines() {
            if l.starts_with('{') {
                reordered.push_str("{z_value x_value hardpoint_name symmetry y_value}\r");
            } else if l.starts_with('\'') {
                let f: Vec<&str> = l.split_whitespace().collect();
                reordered.push_str(&format!("{} {} {} {} {}\r", f[4], f[2], f[0], f[1], f[3]));
            } else {
                reordered.push_str(l);
                reordered.push('\r');
            }
        }
        let back = parse_adams(&reordered, Topology::DoubleWishbone).expect("reads");
        for (id, p) in points.iter() {
            assert!((back.left.get(id).unwrap() - p).length() < 1e-12, "{id}");
        }
        let row = |r: &str| format!("[HARDPOINT]\n{r}\n");
        let six = parse_adams(
            &row("'lca_front' 'left/right' 9 1 2 3"),
            Topology::DoubleWishbone,
        )
        .unwrap_err();
        assert_eq!(six.line, 2, "{six}");
        assert!(six.message.contains("6 fields"), "{six}");
        let header = "[HARDPOINT]\n{hardpoint_name symmetry x_value y_value z_value}\n";
        let short = parse_adams(
            &format!("{header}'lca_front' 'left/right' 1 2\n"),
            Topology::DoubleWishbone,
        )
        .unwrap_err();
        assert_eq!((short.line, short.column), (3, Some(5)), "{short}");
        let symmetry =
            parse_adams(&row("'lca_front' 'both' 1 2 3"), Topology::DoubleWishbone).unwrap_err();
        assert_eq!((symmetry.line, symmetry.column), (2, Some(2)), "{symmetry}");
        let unknown = parse_adams(
            "[HARDPOINT]\n{hardpoint_name colour x_value y_value z_value}\n",
            Topology::DoubleWishbone,
        )
        .unwrap_err();
        assert_eq!((unknown.line, unknown.column), (2, Some(2)), "{unknown}");
        let units = parse_adams("[UNITS]\n LENGTH 'mm'\n", Topology::DoubleWishbone).unwrap_err();
        assert_eq!(units.line, 2, "{units}");
        let stamp = format!("$ {}\n{text}", Convention::Lotus.stamp());
        let err = parse_adams(&stamp, Topology::DoubleWishbone).unwrap_err();
        assert_eq!(err.line, 1, "{err}");
        assert!(err.message.contains("lotus"), "{err}");
    }
}
