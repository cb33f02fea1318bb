//! The Manoeuvre window's runs: the current design's manoeuvre (and the baseline's beside it)
//! simulated on a background thread that reports its progress through an atomic and its result
//! through a channel, so the window keeps drawing; cancel stops the run at its next step and
//! shows what it reached. Results belong to a design revision; a later revision marks them
//! stale, and with "Live" re-runs a short manoeuvre.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{Receiver, channel};

use eframe::egui;

use crate::kinematics::Design;
use crate::ui::manoeuvre_ui::{ManoeuvreResult, ManoeuvreStatus};
use crate::ui::state::ManoeuvreSettings;
use crate::vehicle::playback::Playback;
use crate::vehicle::{ModelOptions, SimulationReport};

/// A manoeuvre this long or shorter (s) re-runs as the design changes when "Live" is ticked.
pub const LIVE_LIMIT_S: f64 = 8.0;

/// What the worker sends back.
type Outcome = (Result<ManoeuvreResult, String>, Option<ManoeuvreResult>);

#[derive(Default)]
pub struct ManoeuvreRunner {
    pub status: ManoeuvreStatus,
    reports: Option<Receiver<Outcome>>,
    cancel: Arc<AtomicBool>,
    progress: Arc<AtomicUsize>,
    /// The revision and settings the shown result (or the run in progress) is for.
    ran: Option<(u64, ManoeuvreSettings)>,
}

/// The model options for `settings` on `design` (its tyre files read beside `path`).
///
/// # Errors
/// An unsaved design asked for its tyre files, or a tyre file that cannot be read.
fn model_options(
    design: &Design,
    path: Option<&Path>,
    settings: &ManoeuvreSettings,
) -> Result<ModelOptions, String> {
    let mut options = ModelOptions {
        linear_tyres: settings.linear_tyres,
        max_steer: settings.manoeuvre().max_steer(),
        ..ModelOptions::default()
    };
    if !settings.linear_tyres {
        let path = path.ok_or(
            "the design is not saved: save it beside its tyre files (tyre_file), or tick linear tyres",
        )?;
        options.axle_tyres =
            crate::io::simulation::design_tyres(design, path).map_err(|e| e.to_string())?;
    }
    Ok(options)
}

/// The Manoeuvre window's manoeuvre as a study's `[simulation]`: what the Study window's
/// `simulation.*` objectives read.
///
/// # Errors
/// As the window's own run would fail to start.
pub fn spec_of(
    design: &Design,
    path: Option<&Path>,
    settings: &ManoeuvreSettings,
) -> Result<crate::vehicle::SimulationSpec, String> {
    Ok(crate::vehicle::SimulationSpec {
        manoeuvre: settings.manoeuvre(),
        speed: settings.speed(),
        step: 1e-3,
        options: model_options(design, path, settings)?,
        tyres_file: None,
    })
}

/// Runs `settings` on `design` (tyre files read beside `path`), or why it cannot.
fn simulate(
    design: &Design,
    path: Option<&Path>,
    settings: &ManoeuvreSettings,
    cancel: &AtomicBool,
    progress: Option<&AtomicUsize>,
) -> Result<ManoeuvreResult, String> {
    let spec = spec_of(design, path, settings)?;
    let tyres = if settings.linear_tyres {
        "linear tyres".to_owned()
    } else {
        "the design's PAC2002 tyres".to_owned()
    };
    let (model, run) = spec
        .run_watched(design, Some(cancel), progress)
        .map_err(|e| e.to_string())?;
    let report = SimulationReport::of(&model, &spec.manoeuvre, spec.speed, &run);
    let samples: Vec<_> = run.samples.iter().step_by(10).copied().collect();
    let playback = Playback::of(design, &samples, 5);
    let front = model.corners[0].table.sample(0.0, 0.0);
    let rear = model.corners[2].table.sample(0.0, 0.0);
    let radius = model.corners[0].design_radial_length;
    let half_width = front[crate::vehicle::corner_table::WHEEL_CENTRE + 1].value + 0.1;
    let outline = [
        front[crate::vehicle::corner_table::WHEEL_CENTRE].value - model.cg.x + radius,
        rear[crate::vehicle::corner_table::WHEEL_CENTRE].value - model.cg.x - radius,
        half_width,
    ];
    Ok(ManoeuvreResult {
        settings: *settings,
        report,
        samples,
        playback,
        outline,
        tyres,
    })
}

impl ManoeuvreRunner {
    /// Starts `settings` on `design` (and on `baseline`), revision `revision`, cancelling a run
    /// in progress.
    pub fn start(
        &mut self,
        design: &Design,
        path: Option<&Path>,
        baseline: Option<&Design>,
        settings: ManoeuvreSettings,
        revision: u64,
        ctx: &egui::Context,
    ) {
        self.cancel.store(true, Ordering::SeqCst);
        let cancel = Arc::new(AtomicBool::new(false));
        let progress = Arc::new(AtomicUsize::new(0));
        self.cancel = cancel.clone();
        self.progress = progress.clone();
        let (send, receive) = channel();
        self.reports = Some(receive);
        self.status.progress = Some(0.0);
        self.ran = Some((revision, settings));
        let design = design.clone();
        let baseline = baseline.cloned();
        let path: Option<PathBuf> = path.map(Path::to_owned);
        let ctx = ctx.clone();
        std::thread::spawn(move || {
            let current = simulate(
                &design,
                path.as_deref(),
                &settings,
                &cancel,
                Some(&progress),
            );
            let baseline =
                baseline.and_then(|b| simulate(&b, path.as_deref(), &settings, &cancel, None).ok());
            let _ = send.send((current, baseline));
            ctx.request_repaint();
        });
    }

    /// Stops the run at its next step (what it reached is shown, marked stopped).
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::SeqCst);
    }

    /// Takes the worker's result and progress; whether anything changed. `revision` is the
    /// design's now: a result for an earlier one is marked stale.
    pub fn poll(&mut self, revision: u64) -> bool {
        let mut changed = false;
        if let Some(reports) = &self.reports {
            if let Ok((current, baseline)) = reports.try_recv() {
                self.status.current = Some(current);
                self.status.baseline = baseline;
                self.status.progress = None;
                self.reports = None;
                changed = true;
            } else {
                self.status.progress = Some(self.progress.load(Ordering::Relaxed) as f32 / 1000.0);
            }
        }
        let stale = self.ran.is_some_and(|(r, _)| r != revision);
        changed |= stale != self.status.stale;
        self.status.stale = stale;
        changed
    }

    /// Whether "Live" should re-run now: the design changed since the last run, nothing is
    /// running, and the manoeuvre is short.
    pub fn wants_live_run(&self, revision: u64, settings: &ManoeuvreSettings) -> bool {
        self.reports.is_none()
            && self.ran.is_some_and(|(r, _)| r != revision)
            && settings.manoeuvre().duration() <= LIVE_LIMIT_S
    }
}
