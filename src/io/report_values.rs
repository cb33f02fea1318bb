//! The ride report of a design with its Olley-comfort checks, and the ride and handling reports
//! as the `ride` and `handling` commands' JSON values: what the workbook and the design report
//! print. (The typed reports themselves are `analysis::ride_report` and
//! `analysis::handling_report`, which studies read.)

use serde_json::Value;

use crate::analysis::{Analysis, ReportError};
use crate::kinematics::Design;
use crate::ride::{Check, RideReport};

/// Why a report's values cannot be given.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReportValueError {
    /// The built-in preset the checks are against does not read (a build without it).
    #[error("the built-in olley_comfort preset is missing")]
    NoPreset,
    #[error(transparent)]
    Report(#[from] ReportError),
}

/// The ride report against Olley comfort, its checks and the preset's name.
pub(crate) fn ride_report(
    design: &Design,
    analysis: &Analysis,
) -> Result<(RideReport, Vec<Check>, String), ReportValueError> {
    let preset = crate::io::ride_preset::ride_preset("olley_comfort")
        .and_then(Result::ok)
        .ok_or(ReportValueError::NoPreset)?;
    let (report, mass) = crate::analysis::ride_report_and_mass(design, analysis)?;
    let checks = crate::ride::olley_checks(&report, &mass, &preset);
    Ok((report, checks, preset.name))
}

/// The ride report as the `ride --json` command writes it.
pub(crate) fn ride_value(design: &Design, analysis: &Analysis) -> Result<Value, ReportValueError> {
    let (report, checks, preset) = ride_report(design, analysis)?;
    Ok(crate::io::ride_json::ride_value(
        &design.name,
        &preset,
        &report,
        &checks,
        None,
    ))
}

/// The handling report's figures as the `handling --json` command writes them.
pub(crate) fn handling_value(
    design: &Design,
    analysis: &Analysis,
) -> Result<Value, ReportValueError> {
    let report = crate::analysis::handling_report(design, analysis)?;
    Ok(crate::io::handling_json::handling_figures(
        &design.name,
        &report,
    ))
}
