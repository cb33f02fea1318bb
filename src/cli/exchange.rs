//! `import chrono|adams` and `export chrono|adams`: other tools' files in and out
//! (`crate::io::chrono`, `crate::io::adams`).

use std::path::Path;

use super::args::{ExportFormat, ExportFormatArgs, ImportFormat, ImportFormatArgs};
use super::{CliError, Outcome, axle_model, axle_of, emit, load, position};
use crate::io::{self, files};
use crate::kinematics::{AxlePosition, Design, Hardpoints};
use crate::units::mm_to_m;

/// An error of another tool's file, named.
fn exchange(path: &Path, message: impl std::fmt::Display) -> CliError {
    CliError::Exchange {
        path: path.to_owned(),
        message: message.to_string(),
    }
}

pub(super) fn import(a: ImportFormatArgs) -> Result<Outcome, CliError> {
    match a.format {
        ImportFormat::Chrono(a) => {
            let position = position(a.axle);
            let text = files::read_text(&a.file)?;
            let suspension = io::chrono::parse_chrono(&text).map_err(|e| exchange(&a.file, e))?;
            let (mut design, into) = match &a.into {
                Some(path) => (load(path)?.0, Some(path.as_path())),
                None => (fresh_design(&suspension.name, position)?, None),
            };
            let radius = match a.tyre_radius_mm {
                Some(r) if r > 0.0 => Some(mm_to_m(r)),
                Some(r) => {
                    return Err(CliError::Usage(format!(
                        "--tyre-radius-mm must be positive (got {r})"
                    )));
                }
                None => None,
            };
            io::chrono::import_into(&mut design, position, &suspension, radius)
                .map_err(|e| exchange(&a.file, e))?;
            for note in &suspension.notes {
                eprintln!("note: {}: {note}", a.file.display());
            }
            let inputs: Vec<&Path> = [Some(a.file.as_path()), into]
                .into_iter()
                .flatten()
                .collect();
            emit_design(&design, &a.file, position, &a.out, &inputs)
        }
        ImportFormat::Adams(a) => {
            let position = position(a.axle);
            let (mut design, path) = load(&a.into)?;
            let text = files::read_text(&a.file)?;
            let axle = design.axle_mut(position).ok_or(CliError::NoAxle {
                path: path.clone(),
                axle: position.name(),
            })?;
            let table =
                io::adams::parse_adams(&text, axle.topology).map_err(|e| exchange(&a.file, e))?;
            for (line, name) in &table.unknown {
                eprintln!(
                    "note: {}: line {line}: `{name}` is not a {} point: left out",
                    a.file.display(),
                    axle.topology.file_name()
                );
            }
            axle.hardpoints = table.left;
            axle.right_overrides = Hardpoints::default();
            // Adams's points are the axle as set up (as `export adams` writes them).
            axle.setup = crate::kinematics::SetupAdjustments::default();
            emit_design(&design, &a.file, position, &a.out, &[&a.file, &path])
        }
    }
}

/// Writes an imported design, once it assembles and its text reads back to the same text (a
/// file that would not open again, or would change when saved again, is never written).
fn emit_design(
    design: &Design,
    source: &Path,
    position: AxlePosition,
    out: &Path,
    inputs: &[&Path],
) -> Result<Outcome, CliError> {
    axle_model(design, source, position)?;
    let text = io::write_design(design);
    match io::parse_design(&text) {
        Ok(back) if io::write_design(&back) == text => {}
        Ok(_) => {
            return Err(exchange(
                source,
                "the imported design does not read back as itself",
            ));
        }
        Err(e) => {
            return Err(exchange(
                source,
                format!("the imported design would not read back: {e}"),
            ));
        }
    }
    emit(Some(out), inputs, text.as_bytes())?;
    Ok(Outcome::Done)
}

/// A new design for an imported axle: the built-in design's vehicle and that axle only.
fn fresh_design(name: &str, position: AxlePosition) -> Result<Design, CliError> {
    let mut design = io::presets::default_design().map_err(|e| CliError::Design(Box::new(e)))?;
    design.name = name.to_owned();
    match position {
        AxlePosition::Front => design.rear = None,
        AxlePosition::Rear => design.front = None,
    }
    Ok(design)
}

/// The axle as set up, for another tool (which has no set-up adjustments of its own).
fn set_up<'a>(
    axle: &'a crate::kinematics::AxleDesign,
    path: &Path,
) -> Result<std::borrow::Cow<'a, crate::kinematics::AxleDesign>, CliError> {
    crate::kinematics::setup::baked(axle).map_err(|e| exchange(path, format!("set-up: {e}")))
}

pub(super) fn export(a: ExportFormatArgs) -> Result<Outcome, CliError> {
    match a.format {
        ExportFormat::Chrono(a) => {
            let (design, path) = load(&a.design.design)?;
            let position = position(a.axle);
            let axle = set_up(axle_of(&design, &path, position)?, &path)?;
            let template = a.template.as_deref().map(files::read_text).transpose()?;
            let name = format!("{} {}", design.name, position.name());
            let text = io::chrono::write_chrono(&axle, &name, template.as_deref())
                .map_err(|e| exchange(a.template.as_deref().unwrap_or(&path), e))?;
            let mut inputs = vec![path.as_path()];
            inputs.extend(a.template.as_deref());
            emit(a.out.as_deref(), &inputs, text.as_bytes())?;
            Ok(Outcome::Done)
        }
        ExportFormat::Adams(a) => {
            let (design, path) = load(&a.design.design)?;
            let position = position(a.axle);
            let axle = set_up(axle_of(&design, &path, position)?, &path)?;
            if !axle.right_overrides.is_empty() {
                let names: Vec<&str> = axle
                    .right_overrides
                    .iter()
                    .map(|(id, _)| id.name())
                    .collect();
                return Err(exchange(
                    &path,
                    format!(
                        "an Adams [HARDPOINT] table is symmetric (left/right), but this axle overrides right-side points ({}): export them with export-hardpoints",
                        names.join(", ")
                    ),
                ));
            }
            let title = format!("{} {} axle", design.name, position.name());
            let text = io::adams::write_adams(&axle.hardpoints, &title);
            emit(a.out.as_deref(), &[&path], text.as_bytes())?;
            Ok(Outcome::Done)
        }
        ExportFormat::Xlsx(a) => {
            let (design, path) = load(&a.design.design)?;
            let analysis = crate::analysis::Analysis::compute(
                &design,
                &crate::analysis::AnalysisSettings::default(),
            );
            let bytes = io::workbook::write_workbook(&design, &analysis, a.convention.convention())
                .map_err(|e| exchange(&path, e))?;
            emit(Some(&a.out), &[&path], &bytes)?;
            Ok(Outcome::Done)
        }
    }
}
