//! The ride and handling reports as the `ride --json` and `handling --json` commands give them
//! for a design, as JSON values: what the studies index (`ride.*`, `handling.*`), the workbook
//! and the design report print.

use serde_json::Value;

use crate::analysis::Analysis;
use crate::kinematics::Design;

/// The ride report as the `ride --json` command writes it (against Olley comfort).
pub(crate) fn ride_value(design: &Design, analysis: &Analysis) -> Result<Value, String> {
    let preset = crate::io::ride_preset::ride_preset("olley_comfort")
        .and_then(Result::ok)
        .ok_or("the olley_comfort preset is missing")?;
    let (mass, elastics, geometry) =
        crate::analysis::ride_inputs(design, analysis).map_err(|e| e.to_string())?;
    let report = crate::ride::ride_report(
        &mass,
        [&elastics[0], &elastics[1]],
        [&geometry[0], &geometry[1]],
    )
    .map_err(|e| e.to_string())?;
    let checks = crate::ride::olley_checks(&report, &mass, &preset);
    Ok(crate::io::ride_json::ride_value(
        &design.name,
        &preset.name,
        &report,
        &checks,
        None,
    ))
}

/// The handling report as the `handling --json` command writes it, at the design's speed.
pub(crate) fn handling_value(design: &Design, analysis: &Analysis) -> Result<Value, String> {
    let speed = design
        .vehicle
        .handling
        .map_or(crate::units::kph_to_mps(100.0), |h| h.speed);
    let model =
        crate::analysis::handling_model(design, analysis, speed).map_err(|e| e.to_string())?;
    let report = model.report().map_err(|e| e.to_string())?;
    Ok(crate::io::handling_json::handling_figures(
        &design.name,
        &report,
    ))
}
