//! Everything the app shows that is derived from a design, computed once per design revision
//! and kept until the design or a setting it depends on changes: the analysis (sweeps and
//! pose, whenever the design or the sweep settings change), and the ride figures and handling
//! report (while their windows are open, or when asked for).

use crate::analysis::{Analysis, AnalysisSettings};
use crate::handling::HandlingReport;
use crate::io::ride_preset::{RIDE_PRESETS, parse_ride_preset};
use crate::kinematics::Design;
use crate::ride::{apply_preset, olley_checks, ride_report};
use crate::ui::{RideFigures, UiState};
use crate::units::kph_to_mps;

/// The derived figures of one design, with what they were computed from.
#[derive(Clone, Debug)]
pub struct Derived {
    pub analysis: Analysis,
    /// The design and settings `analysis` belongs to.
    analysed: Option<(Design, AnalysisSettings)>,
    /// Counts the analyses computed: what the ride and handling figures were computed from.
    revision: u64,
    /// The ride figures, the revision and the preset index they were computed for.
    ride: Option<(Key, Result<RideFigures, String>)>,
    /// The handling report, the revision and the speed (km/h, as bits) it was computed at.
    handling: Option<(Key, Result<HandlingReport, String>)>,
}

/// What a ride or handling figure was computed from: the analysis revision and a setting.
type Key = (u64, u64);

impl Default for Derived {
    fn default() -> Self {
        Derived {
            analysis: Analysis {
                front: None,
                rear: None,
            },
            analysed: None,
            revision: 0,
            ride: None,
            handling: None,
        }
    }
}

impl Derived {
    /// Brings the figures up to date with `design` and the UI's settings; whether the
    /// analysis was recomputed.
    pub fn update(&mut self, design: &Design, ui: &UiState) -> bool {
        let settings = ui.analysis_settings();
        let fresh = match &self.analysed {
            Some((d, s)) => d == design && *s == settings,
            None => false,
        };
        if !fresh {
            self.analysis = Analysis::compute(design, &settings);
            self.analysed = Some((design.clone(), settings));
            // The ride and handling figures are now stale (kept until recomputed).
            self.revision += 1;
        }
        if ui.ride_window {
            self.ride(design, ui);
        }
        if ui.handling_window {
            self.handling(design, ui);
        }
        !fresh
    }

    /// The ride figures for the UI's preset, computed now if stale.
    pub fn ride(&mut self, design: &Design, ui: &UiState) -> &Result<RideFigures, String> {
        let key = (self.revision, ui.ride_preset as u64);
        if self.ride.as_ref().is_none_or(|(k, _)| *k != key) {
            let figures = ride_figures(design, &self.analysis, ui.ride_preset);
            self.ride = Some((key, figures));
        }
        let (_, figures) = self.ride.get_or_insert_with(|| (key, Err(String::new())));
        figures
    }

    /// The handling report at the UI's speed, computed now if stale.
    pub fn handling(&mut self, design: &Design, ui: &UiState) -> &Result<HandlingReport, String> {
        let speed = ui.handling_speed_kph;
        let key = (self.revision, speed.to_bits());
        if self.handling.as_ref().is_none_or(|(k, _)| *k != key) {
            let report = handling_report(design, &self.analysis, speed);
            self.handling = Some((key, report));
        }
        let (_, report) = self
            .handling
            .get_or_insert_with(|| (key, Err(String::new())));
        report
    }

    /// The ride figures, if computed for the current design.
    pub(crate) fn ride_cached(&self) -> Option<&Result<RideFigures, String>> {
        self.ride.as_ref().map(|(_, f)| f)
    }

    /// The handling report, if computed for the current design.
    pub(crate) fn handling_cached(&self) -> Option<&Result<HandlingReport, String>> {
        self.handling.as_ref().map(|(_, r)| r)
    }
}

/// The ride and roll figures of a design, the checks against ride preset `preset`, the mass
/// data, and the set-up that preset asks for; or what the design lacks.
fn ride_figures(
    design: &Design,
    analysis: &Analysis,
    preset: usize,
) -> Result<RideFigures, String> {
    let (name, text) = RIDE_PRESETS
        .get(preset)
        .or(RIDE_PRESETS.first())
        .ok_or("no ride presets")?;
    let preset = parse_ride_preset(text).map_err(|e| format!("{name}: {e}"))?;
    let (mass, elastics, geometry) =
        crate::analysis::ride_inputs(design, analysis).map_err(|e| e.to_string())?;
    let elastics = [&elastics[0], &elastics[1]];
    let geometry = [&geometry[0], &geometry[1]];
    let report = ride_report(&mass, elastics, geometry).map_err(|e| e.to_string())?;
    Ok(RideFigures {
        checks: olley_checks(&report, &mass, &preset),
        setup: apply_preset(&mass, elastics, geometry, &preset),
        report,
        mass,
    })
}

/// The handling report of a design at `speed_kph` (clamped to 1–500 km/h).
fn handling_report(
    design: &Design,
    analysis: &Analysis,
    speed_kph: f64,
) -> Result<HandlingReport, String> {
    let speed = kph_to_mps(speed_kph.clamp(1.0, 500.0));
    let model =
        crate::analysis::handling_model(design, analysis, speed).map_err(|e| e.to_string())?;
    model.report().map_err(|e| e.to_string())
}
