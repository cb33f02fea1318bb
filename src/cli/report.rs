//! `report DESIGN --out report.html [--baseline OTHER.toml]`: the design report
//! (`crate::io::report`) with the four views rendered offscreen (`crate::views`).

use std::path::Path;

use super::{CliError, Outcome, emit, load_with_text};
use crate::analysis::{Analysis, AnalysisSettings};
use crate::io::report::{Baseline, ReportInput, write_report};
use crate::views::report_views;

pub(super) fn report(
    design_arg: &Path,
    baseline: Option<&Path>,
    out: &Path,
) -> Result<Outcome, CliError> {
    let (text, design, path) = load_with_text(design_arg)?;
    let analysis = Analysis::compute(&design, &AnalysisSettings::default());
    let base = match baseline {
        Some(b) => {
            let (_, design, path) = load_with_text(b)?;
            let analysis = Analysis::compute(&design, &AnalysisSettings::default());
            Some((path, design, analysis))
        }
        None => None,
    };
    let name = base
        .as_ref()
        .map(|(p, _, _)| p.display().to_string())
        .unwrap_or_default();
    let html = write_report(&ReportInput {
        design: &design,
        file: Some(path.display().to_string()),
        text: &text,
        analysis: &analysis,
        baseline: base.as_ref().map(|(_, design, analysis)| Baseline {
            name: &name,
            design,
            analysis,
        }),
        views: report_views(&design),
    });
    let mut inputs = vec![path.as_path()];
    if let Some((p, _, _)) = &base {
        inputs.push(p.as_path());
    }
    emit(Some(out), &inputs, html.as_bytes())?;
    Ok(Outcome::Done)
}
