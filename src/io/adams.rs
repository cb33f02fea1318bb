//! Adams/Car hardpoints in and out: the `[HARDPOINT]` table of a subsystem (`.sub`) file, or
//! the `hpl_`/`hpr_` table a template exports.
//!
//! **Frame.** Adams/Car axes are X rearward, Y right, Z up ([`Convention::Adams`]), same
//! origin; lengths in the `[UNITS]` block's `LENGTH` (`mm` when absent; `cm`, `meter` also
//! read). A `left/right` row gives the left point (so Y < 0 there), mirrored for the right.
//!
//! **Names.** Hardpoint's names are Adams/Car's template names (`lca_front`, `uca_outer`,
//! `tierod_inner`, `wheel_center`, …; CONVENTIONS.md); besides, `top_mount` is `strut_top`,
//! `lower_strut_mount` `strut_lower`, `lower_spring_seat` and `upper_spring_seat` the spring's
//! ends. Names the topology lacks are reported and left out, never guessed.

use glam::DVec3;

use super::convention::Convention;
use super::number::format_mm;
use crate::kinematics::{Hardpoints, PointId, Topology};
use crate::units::MAX_COORDINATE_MM;

/// An Adams table that cannot be read, with its line (1-based).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}: {message}")]
pub struct AdamsError {
    pub line: usize,
    pub message: String,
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

/// Reads the hardpoints of an Adams subsystem or hardpoint table for `topology`.
///
/// # Errors
/// [`AdamsError`] with the line: no hardpoint rows, a row without three numbers, a coordinate
/// beyond ±100 m, an unknown length unit, a point twice, a required point missing.
pub fn parse_adams(text: &str, topology: Topology) -> Result<AdamsTable, AdamsError> {
    let mut section = String::new();
    let mut per_metre = 1e3;
    let mut table = AdamsTable::default();
    let mut first_seen = std::collections::BTreeMap::new();
    let mut rows = 0;
    let bare_table = !text.contains('[');
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('$') || trimmed.starts_with('!') {
            continue;
        }
        if let Some(name) = trimmed.strip_prefix('[').and_then(|s| s.strip_suffix(']')) {
            section = name.trim().to_ascii_uppercase();
            continue;
        }
        if section == "UNITS" {
            if let Some((key, value)) = trimmed.split_once('=')
                && key.trim().eq_ignore_ascii_case("LENGTH")
            {
                let value = unquote(value);
                per_metre = length_unit(value).ok_or_else(|| AdamsError {
                    line,
                    message: format!("LENGTH = '{value}': expected mm, cm or meter"),
                })?;
            }
            continue;
        }
        let in_table = bare_table || section == "HARDPOINT" || section == "HARDPOINTS";
        if !in_table || trimmed.starts_with('{') || trimmed.starts_with('(') {
            continue;
        }
        let tokens: Vec<&str> = trimmed
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|t| !t.is_empty())
            .collect();
        if tokens.len() < 4 {
            return Err(AdamsError {
                line,
                message: format!(
                    "expected a hardpoint row (name [symmetry] x y z), found `{trimmed}`"
                ),
            });
        }
        let name = unquote(tokens[0]);
        let (name, right) = match (name.strip_prefix("hpl_"), name.strip_prefix("hpr_")) {
            (Some(n), _) => (n, false),
            (_, Some(n)) => (n, true),
            _ => (name, false),
        };
        let symmetry = (tokens.len() > 4).then(|| unquote(tokens[1]).to_ascii_lowercase());
        let right = right || symmetry.as_deref() == Some("right");
        let mut xyz = [0.0; 3];
        for (k, token) in tokens[tokens.len() - 3..].iter().enumerate() {
            let value = unquote(token)
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| AdamsError {
                    line,
                    message: format!("`{name}`: `{token}` is not a number"),
                })?;
            if (value / per_metre * 1e3).abs() > MAX_COORDINATE_MM {
                return Err(AdamsError {
                    line,
                    message: format!("`{name}`: {value} is beyond ±100 m"),
                });
            }
            xyz[k] = value / per_metre;
        }
        rows += 1;
        if right {
            // The right side of a symmetric pair is the mirror of the left: nothing to add.
            continue;
        }
        let Some(id) = point_named(name).filter(|id| topology.knows_point(*id)) else {
            table.unknown.push((line, name.to_owned()));
            continue;
        };
        if let Some(first) = first_seen.insert(id, line) {
            return Err(AdamsError {
                line,
                message: format!("`{id}` appears twice (first on line {first})"),
            });
        }
        table
            .left
            .set(id, Convention::Adams.to_iso(DVec3::from_array(xyz)));
    }
    if rows == 0 {
        return Err(AdamsError {
            line: text.lines().count().max(1),
            message: "no hardpoint rows: expected a [HARDPOINT] block or an hpl_ table".into(),
        });
    }
    let missing: Vec<&str> = topology
        .required_points()
        .iter()
        .filter(|p| table.left.get(**p).is_none())
        .map(|p| p.name())
        .collect();
    if !missing.is_empty() {
        return Err(AdamsError {
            line: text.lines().count().max(1),
            message: format!(
                "no row for {} (a {} needs it)",
                missing.join(", "),
                topology.file_name()
            ),
        });
    }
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
}
