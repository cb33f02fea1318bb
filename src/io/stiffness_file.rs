//! Condensed stiffness matrices from FE tools (README "Flexible subframe"): Nastran DMIG bulk
//! data as a punch file writes it (free field with commas, small field of 8 characters, or large
//! field `DMIG*` of 16 with `*` continuations; reals as `1.5+6`, `1.5E+6` or `1.5D+06`) and a
//! CSV of labelled rows and columns; both mapped onto the subframe's attachments by the
//! design's `grids` and converted to SI. Written back as a large-field DMIG punch.
//!
//! DMIG (MSC Nastran Quick Reference Guide, "DMIG"): a header `DMIG NAME 0 IFO TIN TOUT POLAR
//! _ NCOL` and per column `DMIG NAME GJ CJ _ G1 C1 A1 B1 G2 C2 A2 B2 …`; IFO 6 symmetric (one
//! triangle given), 1 square, 9 rectangular; components 1–6 are x y z rx ry rz.

use std::fmt::Write as _;
use std::path::Path;

use super::design_file::DesignError;
use crate::kinematics::{CondensedSpec, Design, SubframeElastic};

/// An error in a stiffness file: its line (1-based; 0 for the whole file) and what is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}: {message}")]
pub struct StiffnessFileError {
    pub line: usize,
    pub message: String,
}

fn error(line: usize, message: impl Into<String>) -> StiffnessFileError {
    StiffnessFileError {
        line,
        message: message.into(),
    }
}

/// One matrix term: (row grid, row component), (column grid, column component), value, and the
/// line it came from.
type Term = ((String, u8), (String, u8), f64, usize);

/// A Nastran real or integer: `1.5`, `-2.`, `1.5E+6`, `1.5D+06`, `1.5+6`, `-3.2-4`.
pub fn nastran_number(field: &str) -> Option<f64> {
    let text = field.trim().to_ascii_uppercase().replace('D', "E");
    if text.is_empty() {
        return None;
    }
    // An exponent without its letter: the last sign after the first character that does not
    // follow an E.
    let bytes = text.as_bytes();
    let implicit = (1..bytes.len())
        .rev()
        .find(|&i| (bytes[i] == b'+' || bytes[i] == b'-') && bytes[i - 1] != b'E');
    let text = match implicit {
        Some(i) => format!("{}E{}", &text[..i], &text[i..]),
        None => text,
    };
    text.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// The bulk data's cards as (first line, name, data fields), continuations joined.
fn cards(text: &str) -> Result<Vec<(usize, String, Vec<String>)>, StiffnessFileError> {
    let mut out: Vec<(usize, String, Vec<String>)> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let raw = raw.trim_end_matches('\r');
        if raw.trim().is_empty() || raw.starts_with('$') {
            continue;
        }
        if raw.contains('\t') {
            return Err(error(
                line,
                "a tab in fixed-field bulk data (expand it to spaces)",
            ));
        }
        let (name, fields): (String, Vec<String>) = if raw.contains(',') {
            // Fields 2–9 of the line (field 10, a continuation mark, dropped), padded so the
            // next line's fields follow on as fixed fields do.
            let mut parts = raw.split(',').map(|f| f.trim().to_owned());
            let name = parts.next().unwrap_or_default();
            let mut fields: Vec<String> = parts.take(8).collect();
            fields.resize(8, String::new());
            (name, fields)
        } else {
            let chars: Vec<char> = raw.chars().collect();
            let field = |from: usize, width: usize| -> String {
                chars
                    .iter()
                    .skip(from)
                    .take(width)
                    .collect::<String>()
                    .trim()
                    .to_owned()
            };
            let name = field(0, 8);
            let width = if name.ends_with('*') { 16 } else { 8 };
            let count = if width == 16 { 4 } else { 8 };
            (
                name,
                (0..count).map(|k| field(8 + k * width, width)).collect(),
            )
        };
        let upper = name.to_ascii_uppercase();
        let continuation = name.is_empty() || name.starts_with('+') || name.starts_with('*');
        if continuation {
            match out.last_mut() {
                Some((_, _, data)) => data.extend(fields),
                None => return Err(error(line, "a continuation before any card")),
            }
        } else {
            out.push((line, upper.trim_end_matches('*').to_owned(), fields));
        }
    }
    Ok(out)
}

/// The terms of the DMIG matrix `name` (the first one when `None`).
///
/// # Errors
/// No such matrix, a field that is not a number, a component outside 1–6.
pub fn read_dmig(text: &str, name: Option<&str>) -> Result<Vec<Term>, StiffnessFileError> {
    let cards = cards(text)?;
    let dmig: Vec<&(usize, String, Vec<String>)> =
        cards.iter().filter(|(_, n, _)| n == "DMIG").collect();
    let wanted = match name {
        Some(n) => n.to_ascii_uppercase(),
        None => dmig
            .first()
            .and_then(|(_, _, f)| f.first().cloned())
            .ok_or_else(|| error(0, "no DMIG card"))?
            .to_ascii_uppercase(),
    };
    let mut symmetric = None;
    let mut terms = Vec::new();
    for (line, _, fields) in dmig {
        let line = *line;
        if fields.first().map(|f| f.to_ascii_uppercase()) != Some(wanted.clone()) {
            continue;
        }
        let get = |k: usize| fields.get(k).map_or("", String::as_str);
        let int = |k: usize, what: &str| {
            get(k)
                .parse::<i64>()
                .map_err(|_| error(line, format!("{what} `{}` is not an integer", get(k))))
        };
        if get(1) == "0" {
            let ifo = int(2, "IFO")?;
            if !matches!(ifo, 1 | 6 | 9) {
                return Err(error(line, format!("IFO {ifo}: this reads 1, 6 or 9")));
            }
            let tin = int(3, "TIN")?;
            if !matches!(tin, 1 | 2) {
                return Err(error(
                    line,
                    format!("TIN {tin}: this reads real matrices (1 or 2)"),
                ));
            }
            symmetric = Some(ifo == 6);
            continue;
        }
        if symmetric.is_none() {
            return Err(error(
                line,
                format!("a column of {wanted} before its header"),
            ));
        }
        let component = |k: usize| -> Result<u8, StiffnessFileError> {
            let c = int(k, "a component")?;
            u8::try_from(c)
                .ok()
                .filter(|c| (1..=6).contains(c))
                .ok_or_else(|| error(line, format!("component {c} is not 1 to 6")))
        };
        let column = (get(1).to_owned(), component(2)?);
        let mut k = 4;
        while k < fields.len() {
            if get(k).is_empty() {
                k += 4;
                continue;
            }
            let row = (get(k).to_owned(), component(k + 1)?);
            let value = nastran_number(get(k + 2))
                .ok_or_else(|| error(line, format!("`{}` is not a number", get(k + 2))))?;
            terms.push((row, column.clone(), value, line));
            k += 4;
        }
    }
    match symmetric {
        None => Err(error(0, format!("no DMIG matrix named {wanted}"))),
        Some(true) => {
            let mirrored: Vec<Term> = terms
                .iter()
                .filter(|(r, c, _, _)| r != c)
                .map(|(r, c, v, l)| (c.clone(), r.clone(), *v, *l))
                .collect();
            terms.extend(mirrored);
            Ok(terms)
        }
        Some(false) => Ok(terms),
    }
}

/// The terms of a CSV matrix: a header row of column labels `GRID:COMPONENT` after one empty
/// or titled cell, then one row per label.
///
/// # Errors
/// A label that is not `GRID:COMPONENT`, a row of the wrong length, a cell that is not a number.
pub fn read_matrix_csv(text: &str) -> Result<Vec<Term>, StiffnessFileError> {
    let records = super::csv_rows::records(text).map_err(|e| error(e.line, e.message))?;
    let mut lines = records.iter().map(|r| (r.line, r.cells()));
    let (header_line, header) = lines.next().ok_or_else(|| error(0, "the file is empty"))?;
    let label = |cell: &str, line: usize| -> Result<(String, u8), StiffnessFileError> {
        let (grid, c) = cell
            .trim()
            .rsplit_once(':')
            .ok_or_else(|| error(line, format!("`{cell}` is not GRID:COMPONENT")))?;
        let c = c
            .trim()
            .parse::<u8>()
            .ok()
            .filter(|c| (1..=6).contains(c))
            .ok_or_else(|| error(line, format!("`{cell}`: the component is not 1 to 6")))?;
        Ok((grid.trim().to_owned(), c))
    };
    let columns = header
        .iter()
        .skip(1)
        .map(|c| label(c, header_line))
        .collect::<Result<Vec<_>, _>>()?;
    let mut terms = Vec::new();
    for (line, cells) in lines {
        if cells.len() != columns.len() + 1 {
            return Err(error(
                line,
                format!(
                    "{} cells, the header has {}",
                    cells.len(),
                    columns.len() + 1
                ),
            ));
        }
        let row_label = label(cells[0], line)?;
        for (cell, column) in cells[1..].iter().zip(&columns) {
            let value = cell
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| error(line, format!("`{}` is not a number", cell.trim())))?;
            terms.push((row_label.clone(), column.clone(), value, line));
        }
    }
    Ok(terms)
}

/// The terms mapped onto attachments by the spec's grids (a grid not in the map must be an
/// attachment's own name), converted to SI: (attachment names in order of appearance, the
/// square matrix row-major).
///
/// # Errors
/// A grid not in the map.
pub fn to_attachments(
    terms: &[Term],
    spec: &CondensedSpec,
) -> Result<(Vec<String>, Vec<f64>), StiffnessFileError> {
    let mut names: Vec<String> = Vec::new();
    let mut index = |grid: &str, line: usize| -> Result<usize, StiffnessFileError> {
        let name = match spec.grids.iter().find(|(g, _)| g == grid) {
            Some((_, name)) => name.clone(),
            None if grid.ends_with(".left") || grid.ends_with(".right") => grid.to_owned(),
            None => {
                return Err(error(
                    line,
                    format!("grid {grid} is not in the subframe's grids (GRID = \"NAME.left\")"),
                ));
            }
        };
        Ok(match names.iter().position(|n| *n == name) {
            Some(i) => i,
            None => {
                names.push(name);
                names.len() - 1
            }
        })
    };
    let mut placed = Vec::with_capacity(terms.len());
    for ((rg, rc), (cg, cc), v, line) in terms {
        let (r, c) = (index(rg, *line)?, index(cg, *line)?);
        placed.push((
            6 * r + usize::from(*rc) - 1,
            6 * c + usize::from(*cc) - 1,
            *v,
        ));
    }
    let n = 6 * names.len();
    let mut values = vec![0.0; n * n];
    let (l, f) = (spec.length_to_m, spec.force_to_n);
    for (r, c, v) in placed {
        // K_tt in F/L, K_tr and K_rt in F (F·L per L), K_rr in F·L (per rad).
        let scale = match (r % 6 < 3, c % 6 < 3) {
            (true, true) => f / l,
            (false, false) => f * l,
            _ => f,
        };
        values[r * n + c] = v * scale;
    }
    Ok((names, values))
}

/// Reads every subframe stiffness file of `design`, relative to `folder`.
///
/// # Errors
/// The stiffness file, its line and what is wrong in it, under the design key that names it.
pub fn read_stiffness_files(design: &mut Design, folder: &Path) -> Result<(), DesignError> {
    for (position, axle) in [("front", &mut design.front), ("rear", &mut design.rear)] {
        let Some(SubframeElastic::Condensed(spec)) = axle
            .as_mut()
            .and_then(|a| a.compliance.subframe.as_mut())
            .and_then(|s| s.elastic.as_mut())
        else {
            continue;
        };
        let path = folder.join(&spec.file);
        let failed = |line: usize, message: String| DesignError {
            file: Some(path.clone()),
            line,
            key: Some(format!("{position}.subframe.stiffness_file")),
            message,
            expected: None,
        };
        let text = std::fs::read_to_string(&path)
            .map_err(|e| failed(0, format!("cannot read the subframe's stiffness file: {e}")))?;
        let csv = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
        let terms = if csv {
            read_matrix_csv(&text)
        } else {
            read_dmig(&text, spec.matrix_name.as_deref())
        }
        .map_err(|e| failed(e.line, e.message))?;
        let matrix = to_attachments(&terms, spec).map_err(|e| failed(e.line, e.message))?;
        spec.matrix = Some(matrix);
    }
    Ok(())
}

/// A 16-character large field holding a real in Nastran's D notation (`1.23456789012D+06`).
fn large_real(v: f64) -> String {
    let text = format!("{v:.9E}");
    let (mantissa, exponent) = text.split_once('E').unwrap_or((&text, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    format!(
        "{mantissa}D{}{:02}",
        if exponent < 0 { '-' } else { '+' },
        exponent.abs()
    )
}

/// A symmetric matrix as a large-field DMIG punch (`IFO = 6`, the lower triangle), each
/// attachment a grid numbered from `first_grid` in `names`' order; a `$` comment maps the grids
/// to the names.
pub fn write_dmig(
    name: &str,
    names: &[String],
    matrix: &nalgebra::DMatrix<f64>,
    first_grid: u32,
) -> String {
    let mut out = String::from("$ Hardpoint: a subframe's condensed stiffness, SI (N, m, rad)\n");
    for (i, n) in names.iter().enumerate() {
        let _ = writeln!(out, "$ grid {} = {n}", first_grid + i as u32);
    }
    let _ = writeln!(out, "DMIG*   {name:<16}{:>16}{:>16}{:>16}", 0, 6, 2);
    let _ = writeln!(out, "*       {:>16}{:>16}{:>16}{:>16}", 0, "", "", "");
    let grid = |i: usize| first_grid + (i / 6) as u32;
    for c in 0..matrix.ncols() {
        let _ = writeln!(
            out,
            "DMIG*   {name:<16}{:>16}{:>16}{:>16}",
            grid(c),
            c % 6 + 1,
            ""
        );
        for r in c..matrix.nrows() {
            let v = matrix[(r, c)];
            if v != 0.0 {
                let _ = writeln!(
                    out,
                    "*       {:>16}{:>16}{:>16}{:>16}",
                    grid(r),
                    r % 6 + 1,
                    large_real(v),
                    ""
                );
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nastran_reals_in_every_notation() {
        for (text, value) in [
            ("1.5", 1.5),
            ("-2.", -2.0),
            ("1.5E+6", 1.5e6),
            ("1.5D+06", 1.5e6),
            ("1.5+6", 1.5e6),
            ("-3.2-4", -3.2e-4),
            (".5-2", 0.005),
            ("7", 7.0),
        ] {
            assert_eq!(nastran_number(text), Some(value), "{text}");
        }
        assert_eq!(nastran_number("abc"), None);
        assert_eq!(nastran_number(""), None);
    }
}
