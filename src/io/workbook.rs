//! The Excel workbook an engineer hands on (`export xlsx`), and reading a hardpoint sheet back
//! (`import-hardpoints --xlsx`). Written with rust_xlsxwriter, read with calamine.
//!
//! Sheets: `about` (the design, its convention, what each sheet holds); `front hardpoints` and
//! `rear hardpoints` (A1 the convention stamp, then `name, x_mm, y_mm, z_mm, side, moves with`);
//! a sheet per sweep (`front bump`, `front roll`, `front steer`, `rear bump`, `rear roll`:
//! every column of the sweep CSV, units in the names, the top row frozen); `summary` (every
//! design-position metric of both axles, label, column, unit); `ride` and `handling` (the
//! figures of `ride --json` and `handling --json`, one dotted key a row) where the design has
//! their data, else the reason; `front K&C` / `rear K&C` (the gradients, compliant and
//! all-rigid) where an axle has bushings.

use std::io::Cursor;

use calamine::{Data, DataRef, Reader, Xlsx, open_workbook_from_rs};
use rust_xlsxwriter::{Format, Workbook, Worksheet, XlsxError};
use serde_json::Value;

use super::convention::Convention;
use super::hardpoint_csv::{HardpointTable, TableError, parse_hardpoint_table_in};
use super::number::format_mm;
use crate::analysis::Analysis;
use crate::kinematics::{AxlePosition, Design, Motion, Side, Topology};
use crate::metric::{MetricId, Scope};

/// A workbook that cannot be written or read; `place` is `sheet!A1` where there is one.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{place}: {message}")]
pub struct WorkbookError {
    pub place: String,
    pub message: String,
}

fn xlsx_error(e: XlsxError) -> WorkbookError {
    WorkbookError {
        place: "workbook".into(),
        message: e.to_string(),
    }
}

/// The hardpoint sheet's name for an axle.
pub fn hardpoint_sheet(position: AxlePosition) -> String {
    format!("{} hardpoints", position.name())
}

/// The workbook of `design` (its `analysis` at the default settings), hardpoints in
/// `convention`'s axes.
///
/// # Errors
/// What rust_xlsxwriter reports (it checks names and sizes).
pub fn write_workbook(
    design: &Design,
    analysis: &Analysis,
    convention: Convention,
) -> Result<Vec<u8>, WorkbookError> {
    let mut book = Workbook::new();
    let bold = Format::new().set_bold();
    write_about(&mut book, design, convention, &bold)?;
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let Some(axle) = design.axle(position) else {
            continue;
        };
        write_hardpoints(&mut book, axle, position, convention, &bold)?;
    }
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let Some(solved) = analysis.axle(position) else {
            continue;
        };
        for motion in [Motion::Bump, Motion::Roll, Motion::Steer] {
            let Some(sweep) = solved.sweep(motion) else {
                continue;
            };
            let csv = super::write_sweep_csv(sweep, solved.model.static_track());
            let name = format!("{} {}", position.name(), motion_name(motion));
            let sheet = book.add_worksheet().set_name(name).map_err(xlsx_error)?;
            write_csv(sheet, &csv, &bold)?;
        }
    }
    let summary = book
        .add_worksheet()
        .set_name("summary")
        .map_err(xlsx_error)?;
    write_summary(summary, analysis, &bold)?;
    for (name, value) in [
        ("ride", super::report_values::ride_value(design, analysis)),
        (
            "handling",
            super::report_values::handling_value(design, analysis),
        ),
    ] {
        let sheet = book.add_worksheet().set_name(name).map_err(xlsx_error)?;
        write_figures(sheet, value, &bold)?;
    }
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let Some(axle) = design.axle(position) else {
            continue;
        };
        if axle.compliance.is_rigid() {
            continue;
        }
        write_kc(&mut book, design, position, &bold)?;
    }
    book.save_to_buffer().map_err(xlsx_error)
}

/// The `about` sheet: the design, the hardpoints' convention, the other sheets' frame, the
/// program.
fn write_about(
    book: &mut Workbook,
    design: &Design,
    convention: Convention,
    bold: &Format,
) -> Result<(), WorkbookError> {
    let about = book.add_worksheet().set_name("about").map_err(xlsx_error)?;
    let rows = [
        ("design", design.name.clone()),
        ("hardpoints", convention.stamp()),
        (
            "other sheets",
            "vehicle frame ISO 8855 (X forward, Y left, Z up), mm and degrees; units in every column name".into(),
        ),
        ("written by", format!("Hardpoint {}", env!("CARGO_PKG_VERSION"))),
    ];
    for (r, (key, value)) in rows.iter().enumerate() {
        about
            .write_string_with_format(r as u32, 0, *key, bold)
            .map_err(xlsx_error)?;
        about.write_string(r as u32, 1, value).map_err(xlsx_error)?;
    }
    about.set_column_width(1, 80).map_err(xlsx_error)?;
    Ok(())
}

/// An axle's hardpoint sheet: the convention stamp, then one row a point (left, then right
/// overrides) with its side and what it moves with.
fn write_hardpoints(
    book: &mut Workbook,
    axle: &crate::kinematics::AxleDesign,
    position: AxlePosition,
    convention: Convention,
    bold: &Format,
) -> Result<(), WorkbookError> {
    let sheet = book
        .add_worksheet()
        .set_name(hardpoint_sheet(position))
        .map_err(xlsx_error)?;
    sheet
        .write_string(0, 0, convention.stamp())
        .map_err(xlsx_error)?;
    let header = ["name", "x_mm", "y_mm", "z_mm", "side", "moves with"];
    for (c, h) in header.iter().enumerate() {
        sheet
            .write_string_with_format(1, c as u16, *h, bold)
            .map_err(xlsx_error)?;
    }
    let mut row = 2;
    for (side, points) in [
        (Side::Left, &axle.hardpoints),
        (Side::Right, &axle.right_overrides),
    ] {
        for (id, p) in points.iter() {
            let p = convention.from_iso(p);
            sheet.write_string(row, 0, id.name()).map_err(xlsx_error)?;
            for (k, v) in p.to_array().into_iter().enumerate() {
                // The 9-decimal rule, as in every file: read back exactly.
                let mm: f64 = format_mm(v).parse().unwrap_or(f64::NAN);
                sheet
                    .write_number(row, 1 + k as u16, mm)
                    .map_err(xlsx_error)?;
            }
            sheet
                .write_string(row, 4, side.name())
                .map_err(xlsx_error)?;
            sheet
                .write_string(row, 5, axle.moves_with(id))
                .map_err(xlsx_error)?;
            row += 1;
        }
    }
    sheet.set_freeze_panes(2, 0).map_err(xlsx_error)?;
    Ok(())
}

/// An axle's K&C sheet: each gradient with bushings and all-rigid (∞ where infinite), or why
/// the rig cannot run.
fn write_kc(
    book: &mut Workbook,
    design: &Design,
    position: AxlePosition,
    bold: &Format,
) -> Result<(), WorkbookError> {
    let sheet = book
        .add_worksheet()
        .set_name(format!("{} K&C", position.name()))
        .map_err(xlsx_error)?;
    match crate::compliance::gradients(design, position) {
        Ok(table) => {
            for (c, h) in ["gradient", "with bushings", "all-rigid"]
                .iter()
                .enumerate()
            {
                sheet
                    .write_string_with_format(0, c as u16, *h, bold)
                    .map_err(xlsx_error)?;
            }
            for (r, g) in table.iter().enumerate() {
                let r = r as u32 + 1;
                sheet.write_string(r, 0, g.name()).map_err(xlsx_error)?;
                for (c, v) in [(1, g.compliant), (2, g.kinematic)] {
                    match v {
                        Some(v) => sheet.write_number(r, c, v).map_err(xlsx_error)?,
                        None => sheet.write_string(r, c, "∞").map_err(xlsx_error)?,
                    };
                }
            }
            sheet.set_column_width(0, 34).map_err(xlsx_error)?;
        }
        Err(e) => {
            sheet
                .write_string(0, 0, e.to_string())
                .map_err(xlsx_error)?;
        }
    }
    Ok(())
}

fn motion_name(motion: Motion) -> &'static str {
    match motion {
        Motion::Bump => "bump",
        Motion::Roll => "roll",
        Motion::Steer => "steer",
    }
}

/// A CSV's rows as cells: numbers as numbers, the rest as text, the header bold and frozen.
fn write_csv(sheet: &mut Worksheet, csv: &str, bold: &Format) -> Result<(), WorkbookError> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(csv.as_bytes());
    // The program's own CSV, written just before: a record that does not split is written as
    // far as it went.
    for (r, record) in reader.records().map_while(Result::ok).enumerate() {
        for (c, field) in record.iter().enumerate() {
            let (r, c) = (r as u32, c as u16);
            if r == 0 {
                sheet
                    .write_string_with_format(r, c, field, bold)
                    .map_err(xlsx_error)?;
            } else if let Ok(v) = field.parse::<f64>() {
                sheet.write_number(r, c, v).map_err(xlsx_error)?;
            } else if !field.is_empty() {
                sheet.write_string(r, c, field).map_err(xlsx_error)?;
            }
        }
    }
    sheet.set_freeze_panes(1, 1).map_err(xlsx_error)?;
    Ok(())
}

/// Every per-wheel and axle metric at the design position of both axles (left wheel).
fn write_summary(
    sheet: &mut Worksheet,
    analysis: &Analysis,
    bold: &Format,
) -> Result<(), WorkbookError> {
    for (c, h) in ["metric", "column", "unit", "front", "rear"]
        .iter()
        .enumerate()
    {
        sheet
            .write_string_with_format(0, c as u16, *h, bold)
            .map_err(xlsx_error)?;
    }
    let steps: Vec<_> = [AxlePosition::Front, AxlePosition::Rear]
        .iter()
        .map(|p| {
            analysis.axle(*p).and_then(|a| {
                a.bump
                    .design_step()
                    .copied()
                    .map(|s| (s, a.model.static_track()))
            })
        })
        .collect();
    let metrics = MetricId::ALL
        .iter()
        .copied()
        .filter(|m| matches!(m.scope(), Scope::Wheel | Scope::Axle));
    for (row, metric) in (1u32..).zip(metrics) {
        sheet
            .write_string(row, 0, metric.label())
            .map_err(xlsx_error)?;
        sheet
            .write_string(row, 1, metric.column())
            .map_err(xlsx_error)?;
        sheet
            .write_string(row, 2, metric.unit().symbol())
            .map_err(xlsx_error)?;
        for (c, step) in steps.iter().enumerate() {
            let c = 3 + c as u16;
            match step
                .as_ref()
                .map(|(s, track)| metric.value(s, Side::Left, *track))
            {
                Some(Ok(v)) => {
                    sheet.write_number(row, c, v).map_err(xlsx_error)?;
                }
                Some(Err(u)) => {
                    sheet.write_string(row, c, u.reason()).map_err(xlsx_error)?;
                }
                None => {}
            }
        }
    }
    sheet.set_column_width(0, 30).map_err(xlsx_error)?;
    sheet.set_column_width(1, 30).map_err(xlsx_error)?;
    Ok(())
}

/// A report's JSON as `key, value` rows (nested keys dotted, arrays indexed), or its reason.
fn write_figures(
    sheet: &mut Worksheet,
    value: Result<Value, super::report_values::ReportValueError>,
    bold: &Format,
) -> Result<(), WorkbookError> {
    let value = match value {
        Ok(v) => v,
        Err(reason) => {
            sheet
                .write_string(0, 0, format!("not computed: {reason}"))
                .map_err(xlsx_error)?;
            return Ok(());
        }
    };
    let mut rows = Vec::new();
    flatten(&value, String::new(), &mut rows);
    sheet
        .write_string_with_format(0, 0, "figure", bold)
        .map_err(xlsx_error)?;
    sheet
        .write_string_with_format(0, 1, "value", bold)
        .map_err(xlsx_error)?;
    for (r, (key, v)) in rows.iter().enumerate() {
        let r = r as u32 + 1;
        sheet.write_string(r, 0, key).map_err(xlsx_error)?;
        match v {
            Value::Number(n) => {
                sheet
                    .write_number(r, 1, n.as_f64().unwrap_or(f64::NAN))
                    .map_err(xlsx_error)?;
            }
            Value::Bool(b) => {
                sheet
                    .write_string(r, 1, if *b { "yes" } else { "no" })
                    .map_err(xlsx_error)?;
            }
            Value::Null => {
                sheet.write_string(r, 1, "—").map_err(xlsx_error)?;
            }
            other => {
                sheet
                    .write_string(r, 1, other.as_str().unwrap_or_default())
                    .map_err(xlsx_error)?;
            }
        }
    }
    sheet.set_column_width(0, 50).map_err(xlsx_error)?;
    Ok(())
}

fn flatten(value: &Value, prefix: String, out: &mut Vec<(String, Value)>) {
    let key = |k: &str| {
        if prefix.is_empty() {
            k.to_owned()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match value {
        Value::Object(map) => {
            for (k, v) in map {
                flatten(v, key(k), out);
            }
        }
        Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                flatten(v, key(&i.to_string()), out);
            }
        }
        leaf => out.push((prefix, leaf.clone())),
    }
}

/// The spreadsheet column letter of a 0-based index (`A`, `Z`, `AA`).
fn column_letter(mut index: usize) -> String {
    let mut letters = Vec::new();
    loop {
        letters.push((b'A' + (index % 26) as u8) as char);
        if index < 26 {
            break;
        }
        index = index / 26 - 1;
    }
    letters.iter().rev().collect()
}

/// Reads a hardpoint sheet back (`sheet`, default the first whose name ends in `hardpoints`)
/// for `topology`: the stamp in its first rows, the header `name, x_mm, y_mm, z_mm[, side]`,
/// further columns ignored.
///
/// # Errors
/// [`WorkbookError`] naming the sheet and cell: not a workbook, no such sheet, a cell that is
/// not what its column needs, and every error of a hardpoint table.
pub fn read_hardpoint_sheet(
    bytes: &[u8],
    sheet: Option<&str>,
    topology: Topology,
    asked: Option<Convention>,
) -> Result<HardpointTable, WorkbookError> {
    let mut book: Xlsx<_> =
        open_workbook_from_rs(Cursor::new(bytes)).map_err(|e| WorkbookError {
            place: "workbook".into(),
            message: match e {
                // The zip container itself: truncated, or not a workbook at all.
                calamine::XlsxError::Zip(_) | calamine::XlsxError::Io(_) => {
                    format!("not an .xlsx workbook (truncated, or another kind of file): {e}")
                }
                // A part read on opening: the shared strings, styles or the sheet list.
                _ => format!(
                    "not an .xlsx workbook: a part read on opening (shared strings, styles or the sheet list) is damaged: {e}"
                ),
            },
        })?;
    let names = book.sheet_names();
    let name = match sheet {
        Some(s) => names
            .iter()
            .find(|n| n.as_str() == s)
            .cloned()
            .ok_or_else(|| WorkbookError {
                place: format!("sheet `{s}`"),
                message: format!("no such sheet; the workbook has {}", names.join(", ")),
            })?,
        None => {
            // Without a name, the workbook's one hardpoint sheet: with two (front and rear)
            // the choice is the caller's, never the first found.
            let found: Vec<&String> = names.iter().filter(|n| n.ends_with("hardpoints")).collect();
            match found.as_slice() {
                [one] => (*one).clone(),
                [] => {
                    return Err(WorkbookError {
                        place: "workbook".into(),
                        message: format!(
                            "no hardpoint sheet; name one with --sheet (the workbook has {})",
                            names.join(", ")
                        ),
                    });
                }
                several => {
                    return Err(WorkbookError {
                        place: "workbook".into(),
                        message: format!(
                            "{} hardpoint sheets ({}); name one",
                            several.len(),
                            several
                                .iter()
                                .map(|s| s.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    });
                }
            }
        }
    };
    let (text, col0) = sheet_as_table_text(&mut book, &name)?;
    let header = ["name", "x_mm", "y_mm", "z_mm", "side"];
    parse_hardpoint_table_in(&text, topology, asked).map_err(|e: TableError| {
        let cell = match (e.line(), e.column()) {
            (Some(line), Some(column)) => {
                let c = header.iter().position(|h| *h == column).unwrap_or(0);
                format!("{name}!{}{line}", column_letter(col0 as usize + c))
            }
            (Some(line), None) => format!("{name}!{}{line}", column_letter(col0 as usize)),
            _ => name.clone(),
        };
        // The table's "line N: " is the row, given by the cell already.
        let message = e.to_string();
        let message = message
            .split_once(": ")
            .filter(|(head, _)| head.starts_with("line "))
            .map_or(message.clone(), |(_, rest)| rest.to_owned());
        WorkbookError {
            place: cell,
            message,
        }
    })
}

/// The largest hardpoint sheet read: rows and columns (a table has a few dozen rows and five
/// columns). A cell beyond is an error naming it, never a dense range allocated to reach it.
const MAX_SHEET_ROWS: u32 = 10_000;
const MAX_SHEET_COLUMNS: u32 = 64;

/// A sheet's cells as the hardpoint table's text, streamed cell by cell (only the cells the
/// sheet holds: a stray value at XFD1048576 is an error naming that cell, not a 550 GB range):
/// row r on line r + 1 (from A1), so a table error's line is the sheet's row; columns from the
/// first used one (returned). A `convention:` cell becomes the table's `# convention:` line;
/// after the `name` header only its columns are kept; a comma in a kept cell is an error.
fn sheet_as_table_text(
    book: &mut Xlsx<Cursor<&[u8]>>,
    name: &str,
) -> Result<(String, u32), WorkbookError> {
    let sheet_error = |e: calamine::XlsxError| WorkbookError {
        place: name.to_owned(),
        message: e.to_string(),
    };
    let mut rows: std::collections::BTreeMap<u32, std::collections::BTreeMap<u32, String>> =
        std::collections::BTreeMap::new();
    {
        let mut cells = book.worksheet_cells_reader(name).map_err(sheet_error)?;
        while let Some(cell) = cells.next_cell().map_err(sheet_error)? {
            let (r, c) = cell.get_position();
            if r >= MAX_SHEET_ROWS || c >= MAX_SHEET_COLUMNS {
                return Err(WorkbookError {
                    place: format!("{name}!{}{}", column_letter(c as usize), r as u64 + 1),
                    message: format!(
                        "a value outside a hardpoint sheet's A1:{}{MAX_SHEET_ROWS}; clear it",
                        column_letter(MAX_SHEET_COLUMNS as usize - 1)
                    ),
                });
            }
            let text = match cell.get_value() {
                DataRef::Float(v) => v.to_string(),
                DataRef::Int(v) => v.to_string(),
                DataRef::String(s) => s.trim().to_owned(),
                DataRef::SharedString(s) => s.trim().to_owned(),
                DataRef::Bool(b) => b.to_string(),
                DataRef::Empty => continue,
                other => Data::from(other.clone()).to_string(),
            };
            if !text.is_empty() {
                rows.entry(r).or_default().insert(c, text);
            }
        }
    }
    let col0 = rows
        .values()
        .filter_map(|cells| cells.keys().next().copied())
        .min()
        .unwrap_or(0);
    let mut text = String::new();
    let mut header_columns: Option<u32> = None;
    let mut line = 0;
    for (&r, cells) in &rows {
        while line < r {
            text.push('\n');
            line += 1;
        }
        line += 1;
        let first = cells.get(&col0).map_or("", String::as_str);
        if first.starts_with("convention:") {
            text.push_str(&format!("# {first}\n"));
            continue;
        }
        if first == "name" {
            let mut n = 0;
            while n < 5 && cells.contains_key(&(col0 + n)) {
                n += 1;
            }
            header_columns = Some(n);
        }
        let last = cells.keys().next_back().copied().unwrap_or(col0);
        let end = header_columns.map_or(last + 1, |n| col0 + n);
        let kept: Vec<&str> = (col0..end)
            .map(|c| cells.get(&c).map_or("", String::as_str))
            .collect();
        if let Some(c) = kept.iter().position(|c| c.contains(',')) {
            return Err(WorkbookError {
                place: format!("{name}!{}{}", column_letter((col0 as usize) + c), r + 1),
                message: "a cell holds a comma".into(),
            });
        }
        if kept.iter().all(|c| c.is_empty()) {
            text.push('\n');
        } else {
            text.push_str(&kept.join(","));
            text.push('\n');
        }
    }
    Ok((text, col0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn column_letters_run_as_spreadsheets_name_them() {
        assert_eq!(column_letter(0), "A");
        assert_eq!(column_letter(25), "Z");
        assert_eq!(column_letter(26), "AA");
        assert_eq!(column_letter(27), "AB");
        assert_eq!(column_letter(701), "ZZ");
        assert_eq!(column_letter(702), "AAA");
    }
}
