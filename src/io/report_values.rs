//! The ride and handling reports of a design as the `ride` and `handling` commands compute them
//! (ride against Olley comfort, handling at the design's speed), and as their JSON values: what
//! the studies index (`ride.*`, `handling.*`), the workbook and the design report print.

use serde_json::Value;

use crate::analysis::Analysis;
use crate::handling::HandlingReport;
use crate::kinematics::Design;
use crate::ride::{Check, RideReport};

/// The ride report against Olley comfort, its checks and the preset's name.
pub(crate) fn ride_report(
    design: &Design,
    analysis: &Analysis,
) -> Result<(RideReport, Vec<Check>, String), String> {
    let preset = crate::io::ride_preset::ride_preset("olley_comfort")
        .and_then(Result::ok)
        .ok_or("the olley_comfort preset is missing")?;
    let report = crate::analysis::ride_report(design, analysis)?;
    let (mass, _, _) = crate::analysis::ride_inputs(design, analysis).map_err(|e| e.to_string())?;
    let checks = crate::ride::olley_checks(&report, &mass, &preset);
    Ok((report, checks, preset.name))
}

/// The ride report as the `ride --json` command writes it.
pub(crate) fn ride_value(design: &Design, analysis: &Analysis) -> Result<Value, String> {
    let (report, checks, preset) = ride_report(design, analysis)?;
    Ok(crate::io::ride_json::ride_value(
        &design.name,
        &preset,
        &report,
        &checks,
        None,
    ))
}

/// The handling report at the design's speed (100 km/h when it gives none).
pub(crate) fn handling_report(
    design: &Design,
    analysis: &Analysis,
) -> Result<HandlingReport, String> {
    crate::analysis::handling_report(design, analysis)
}

/// The handling report's figures as the `handling --json` command writes them.
pub(crate) fn handling_value(design: &Design, analysis: &Analysis) -> Result<Value, String> {
    let report = handling_report(design, analysis)?;
    Ok(crate::io::handling_json::handling_figures(
        &design.name,
        &report,
    ))
}
