//! The eframe app: owns the design (plain data, undoable), what is derived from it (cached per
//! design revision, `derived`), the UI's state (persisted) and the GPU resources of the 3D
//! view (absent without wgpu). Each frame the UI (`crate::ui`) reads a [`Shown`] and pushes
//! [`Command`]s; this module runs them after the UI pass: edits, files, dialogs, undo,
//! baseline. The UI never sees this type.

use std::path::{Path, PathBuf};

use eframe::egui;

use crate::analysis::{Analysis, FiguresError};
use crate::handling::HandlingReport;
use crate::io::{self, presets::PRESETS};
use crate::kinematics::{
    AxlePosition, BushingSpec, Design, MemberSpec, PointId, Side, SubframeElastic,
};
use crate::render::PointRef;
use crate::ride::{AxleElastics, RidePreset};
use crate::ui::{RideFigures, Shown, UiState, ViewState};

mod derived;
pub mod drag_bench;
mod exchange;
mod manoeuvre_run;
mod study_run;
mod view_gpu;

pub use crate::ui::Command;
pub use derived::Derived;
pub use view_gpu::ViewGpu;

/// Why File ▸ Export view could not make its PNG.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    #[error(transparent)]
    Render(#[from] crate::render::RenderError),
    #[error(transparent)]
    Png(#[from] io::png_image::PngError),
}

/// Which file dialog to show.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dialog {
    OpenDesign,
    SaveDesign,
    ExportCsv,
    ExportPng,
    ExportSvg,
    ExportHtml,
    OpenStudy,
    SaveStudy,
    /// Another tool's file to read, or to write.
    OpenForeign(crate::ui::Foreign),
    SaveForeign(crate::ui::Foreign),
}

/// Picks a path for a dialog: rfd in the app, a closure in tests (dialogs are never opened
/// from tests).
pub type PathPicker = Box<dyn FnMut(Dialog) -> Option<PathBuf>>;

/// The application.
pub struct HardpointApp {
    pub design: Design,
    /// What was last saved or opened (for the unsaved-changes mark).
    pub saved: Design,
    pub path: Option<PathBuf>,
    /// The analysis, ride and handling figures of the current design, each computed once per
    /// design revision (and setting).
    pub derived: Derived,
    /// The baseline: its design, analysis, and handling report (computed while shown).
    pub baseline: Option<(Design, Derived)>,
    /// What the baseline is called (the file or the edit it was set from).
    pub baseline_name: String,
    /// A baseline set aside by New or Open, while the user is asked whether to keep it.
    pub baseline_question: Option<(Design, Derived)>,
    /// The UI's own state: persisted settings, camera, selection, drag.
    pub view: ViewState,
    pub status: String,
    /// Whether `status` is the analysis's problem (cleared once solved), not a message of a
    /// command the user ran (kept until the next one).
    status_is_problem: bool,
    /// Commands the UI (or a test) asked for, run after the UI pass.
    pub commands: Vec<Command>,
    undo: Vec<Design>,
    redo: Vec<Design>,
    edit_open: bool,
    /// A command waiting for "discard unsaved changes?".
    pub pending_discard: Option<Command>,
    /// The user chose "Discard" for the next command that would discard changes: it runs
    /// without asking again. Reset once it has run, whatever its outcome (a cancelled dialog or
    /// a file that fails to load leaves the edits unsaved and marked so).
    pub discard_confirmed: bool,
    /// Quit ran: the close request that follows is not asked about again.
    quitting: bool,
    pub picker: PathPicker,
    pub gpu: Option<ViewGpu>,
    presets: Presets,
    /// The title last sent to the window (sent again only when it changes).
    shown_title: Option<String>,
    /// The Study window's run and results.
    pub study: study_run::StudyRunner,
    /// The Manoeuvre window's run and results.
    pub manoeuvre: manoeuvre_run::ManoeuvreRunner,
    /// A study result point's design and analysis, overlaid on the plots (baseline style).
    study_preview: Option<(Design, Derived)>,
    /// `bench-drag`: the scripted drag in progress.
    pub bench: Option<drag_bench::DragBench>,
    /// The last frames' times, for View ▸ Frame time.
    clock: FrameClock,
    /// Whether the UI state is saved on exit (not by `bench-drag`).
    persist: bool,
}

/// Frame times over the last 120 frames: from one frame's start to the next, and the analysis.
#[derive(Default)]
struct FrameClock {
    last: Option<std::time::Instant>,
    frame_ms: std::collections::VecDeque<f64>,
    solve_ms: std::collections::VecDeque<f64>,
}

impl FrameClock {
    const KEPT: usize = 120;

    fn push(queue: &mut std::collections::VecDeque<f64>, ms: f64) {
        if queue.len() == Self::KEPT {
            queue.pop_front();
        }
        queue.push_back(ms);
    }

    fn frame_started(&mut self) {
        let now = std::time::Instant::now();
        if let Some(last) = self.last {
            Self::push(
                &mut self.frame_ms,
                crate::units::s_to_ms(now.duration_since(last).as_secs_f64()),
            );
        }
        self.last = Some(now);
    }

    fn stats(&self) -> Option<crate::ui::FrameStats> {
        let frames: Vec<f64> = self.frame_ms.iter().copied().collect();
        let solve: Vec<f64> = self.solve_ms.iter().copied().collect();
        (!frames.is_empty()).then(|| crate::ui::FrameStats {
            p50_ms: drag_bench::quantile(&frames, 0.5),
            max_ms: drag_bench::quantile(&frames, 1.0),
            solve_p50_ms: drag_bench::quantile(&solve, 0.5),
        })
    }
}

const UI_STATE_KEY: &str = "hardpoint-ui";

/// The shipped designs' names (File menu) and the ride presets (Ride & roll window), read
/// once. A ride preset that does not parse is left out (tests/ride.rs parses every one).
pub struct Presets {
    designs: Vec<&'static str>,
    ride_names: Vec<&'static str>,
    rides: Vec<RidePreset>,
}

impl Presets {
    fn new() -> Presets {
        let (ride_names, rides) = io::ride_preset::RIDE_PRESETS
            .iter()
            .filter_map(|(name, text)| {
                Some((*name, io::ride_preset::parse_ride_preset(text).ok()?))
            })
            .unzip();
        Presets {
            designs: PRESETS.iter().map(|(name, _)| *name).collect(),
            ride_names,
            rides,
        }
    }
}

/// The yes/no facts the UI is shown.
struct Flags {
    can_undo: bool,
    can_redo: bool,
    asking_to_discard: bool,
    show_kc_pose: bool,
    asking_to_keep_baseline: bool,
    /// View ▸ Frame time's figures, while it is on.
    frame_stats: Option<crate::ui::FrameStats>,
}

/// The background runs' statuses the UI is shown.
struct Runs<'a> {
    study: &'a crate::ui::study_ui::StudyStatus,
    manoeuvre: &'a crate::ui::manoeuvre_ui::ManoeuvreStatus,
}

/// The words the UI is shown: the status line and the baseline's name.
struct Words<'a> {
    status: &'a str,
    baseline_name: &'a str,
}

/// What the UI draws, from the app's parts (borrowed one by one, so the view state can be
/// lent to the UI mutably beside it).
fn shown<'a>(
    design: &'a Design,
    derived: &'a Derived,
    baseline: Option<&'a (Design, Derived)>,
    runs: Runs<'a>,
    words: Words<'a>,
    flags: Flags,
    presets: &'a Presets,
) -> Shown<'a> {
    let Flags {
        can_undo,
        can_redo,
        asking_to_discard,
        show_kc_pose,
        asking_to_keep_baseline: flags_question,
        frame_stats,
    } = flags;
    let Words {
        status,
        baseline_name,
    } = words;
    Shown {
        design,
        analysis: &derived.analysis,
        baseline: baseline.map(|(_, b)| &b.analysis),
        ride: derived.ride_cached(),
        handling: derived.handling_cached(),
        baseline_handling: baseline.and_then(|(_, b)| b.handling_cached()?.as_ref().ok()),
        kc: derived.kc_cached(),
        gradients: derived.gradients_cached(),
        study: Some(runs.study),
        manoeuvre: Some(runs.manoeuvre),
        kc_pose: derived.kc_pose_cached().filter(|_| show_kc_pose),
        kc_subframe: derived.kc_subframe_cached().filter(|_| show_kc_pose),
        subframes: [
            crate::kinematics::AxlePosition::Front,
            crate::kinematics::AxlePosition::Rear,
        ]
        .map(|p| derived.subframe_cached(p)),
        baseline_kc: baseline.and_then(|(_, b)| b.kc_cached()?.as_ref().ok()),
        status,
        can_undo,
        can_redo,
        asking_to_discard,
        baseline_name: (baseline.is_some() || flags_question).then_some(baseline_name),
        asking_to_keep_baseline: flags_question,
        frame_stats,
        design_presets: &presets.designs,
        ride_presets: &presets.ride_names,
    }
}

impl HardpointApp {
    /// The app on `design` (or the built-in default), with UI state from storage if any.
    pub fn new(cc: &eframe::CreationContext<'_>, file: Option<PathBuf>) -> HardpointApp {
        let ui: UiState = cc
            .storage
            .and_then(|s| eframe::get_value(s, UI_STATE_KEY))
            .unwrap_or_default();
        let mut app = HardpointApp::with_ui_state(ui);
        app.gpu = cc.wgpu_render_state.as_ref().map(ViewGpu::new);
        if let Some(path) = file {
            app.open(&path);
        }
        app
    }

    /// `bench-drag`: the window on `design` with the default settings (not the persisted
    /// ones, so runs compare), dragging `point` for `frames` frames.
    pub fn for_drag_bench(
        cc: &eframe::CreationContext<'_>,
        design: Design,
        point: crate::kinematics::PointId,
        frames: usize,
    ) -> HardpointApp {
        let mut app = HardpointApp::with_ui_state(UiState::default());
        app.gpu = cc.wgpu_render_state.as_ref().map(ViewGpu::new);
        app.replace_design(design);
        app.bench = Some(drag_bench::DragBench::new(point, frames));
        app.persist = false;
        app
    }

    /// The app on the built-in default design, without GPU or storage (tests, benchmarks).
    pub(crate) fn with_ui_state(ui: UiState) -> HardpointApp {
        let design = default_design();
        let mut app = HardpointApp {
            saved: design.clone(),
            design,
            path: None,
            derived: Derived::default(),
            baseline: None,
            baseline_name: String::new(),
            baseline_question: None,
            bench: None,
            clock: FrameClock::default(),
            persist: true,
            view: ViewState::new(ui),
            status: String::new(),
            status_is_problem: false,
            commands: Vec::new(),
            undo: Vec::new(),
            redo: Vec::new(),
            edit_open: false,
            pending_discard: None,
            discard_confirmed: false,
            quitting: false,
            picker: Box::new(rfd_picker),
            gpu: None,
            presets: Presets::new(),
            shown_title: None,
            study: study_run::StudyRunner::default(),
            manoeuvre: manoeuvre_run::ManoeuvreRunner::default(),
            study_preview: None,
        };
        app.refresh();
        app
    }

    /// The current analysis.
    pub fn analysis(&self) -> &Analysis {
        &self.derived.analysis
    }

    /// Brings what is derived from the design up to date: the analysis when the design or the
    /// sweep settings changed, the ride figures and the handling report when their window is
    /// open and they are stale. Nothing is recomputed for a frame that changed neither.
    pub(crate) fn refresh(&mut self) {
        let ui = &self.view.ui;
        if self.derived.update(&self.design, ui, &self.presets.rides) {
            let problems = self.derived.analysis.problems();
            match problems.first() {
                Some(problem) => {
                    self.status = problem.clone();
                    self.status_is_problem = true;
                }
                None if self.status_is_problem => {
                    self.status.clear();
                    self.status_is_problem = false;
                }
                None => {}
            }
        }
        if ui.gradient_window
            && let Some(point) = self.view.selected
        {
            self.derived.gradients(&self.design, ui, point);
        }
        if let Some((design, baseline)) = &mut self.baseline {
            baseline.update(design, ui, &self.presets.rides);
        }
    }

    /// The ride figures of the current design against the chosen preset, as the Ride & roll
    /// window shows them (computed while it is open).
    ///
    /// # Errors
    /// What the design lacks for them, or that the window is closed.
    pub fn ride(&self) -> Result<&RideFigures, FiguresError> {
        match self.derived.ride_cached() {
            Some(figures) => figures.as_ref().map_err(Clone::clone),
            None => Err(FiguresError::NotShown("Ride & roll")),
        }
    }

    /// The handling report of the current design (or of the baseline) as the Handling window
    /// shows it (computed while it is open).
    ///
    /// # Errors
    /// No baseline, the window closed, or what the design lacks for the model.
    pub fn handling(&self, baseline: bool) -> Result<&HandlingReport, FiguresError> {
        let derived = if baseline {
            &self.baseline.as_ref().ok_or(FiguresError::NoBaseline)?.1
        } else {
            &self.derived
        };
        match derived.handling_cached() {
            Some(report) => report.as_ref().map_err(Clone::clone),
            None => Err(FiguresError::NotShown("Handling")),
        }
    }

    /// The K&C window's figures (computed while it is open).
    ///
    /// # Errors
    /// What keeps the rig from running, or that the window is closed.
    pub fn kc(&self) -> Result<&crate::ui::KcFigures, FiguresError> {
        match self.derived.kc_cached() {
            Some(figures) => figures.as_ref().map_err(Clone::clone),
            None => Err(FiguresError::NotShown("K&C rig")),
        }
    }

    /// An axle's flexible subframe (frame, modes), and how many times any subframe report has
    /// been computed (it is recomputed only when its subframe changes).
    pub fn subframe(
        &self,
        position: crate::kinematics::AxlePosition,
    ) -> (
        Option<
            &Result<
                crate::compliance::modes::SubframeReport,
                crate::compliance::modes::SubframeError,
            >,
        >,
        u64,
    ) {
        (
            self.derived.subframe_cached(position),
            self.derived.subframe_builds(),
        )
    }

    /// The 3D view's scene as the UI draws it now.
    pub fn scene(&self) -> crate::render::Scene {
        crate::ui::viewport_ui::scene_of(&self.view, &self.shown())
    }

    /// Whether the design differs from what was saved or opened.
    pub fn is_modified(&self) -> bool {
        self.design != self.saved
    }

    /// The window title: design name, file, and `*` when modified.
    pub fn title(&self) -> String {
        let file = self
            .path
            .as_ref()
            .and_then(|p| p.file_name())
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_else(|| "unsaved".into());
        let mark = if self.is_modified() { " *" } else { "" };
        format!("Hardpoint — {} ({file}){mark}", self.design.name)
    }

    /// Records an edit: call with the design as it was before the change. Consecutive changes
    /// while an edit is open (one drag, one typed value) are one undo step.
    pub(crate) fn note_edit(&mut self, before: Design) {
        if !self.edit_open {
            self.undo.push(before);
            self.redo.clear();
            self.edit_open = true;
        }
    }

    /// Closes the open edit (pointer released, no widget focused).
    pub(crate) fn close_edit(&mut self) {
        self.edit_open = false;
    }

    /// Undoes one edit.
    pub fn undo(&mut self) {
        if let Some(previous) = self.undo.pop() {
            self.redo
                .push(std::mem::replace(&mut self.design, previous));
            self.edit_open = false;
        }
    }

    /// Redoes one edit.
    pub fn redo(&mut self) {
        if let Some(next) = self.redo.pop() {
            self.undo.push(std::mem::replace(&mut self.design, next));
            self.edit_open = false;
        }
    }

    /// Whether undo and redo have anything to do.
    pub fn can_undo(&self) -> (bool, bool) {
        (!self.undo.is_empty(), !self.redo.is_empty())
    }

    /// Opens a design file; on error the current design stays and the status says why.
    pub fn open(&mut self, path: &Path) {
        let result = io::files::read_text(path)
            .map_err(|e| e.to_string())
            .and_then(|text| io::parse_design(&text).map_err(|e| e.in_file(path).to_string()))
            .and_then(|mut design| {
                let folder = path.parent().unwrap_or(Path::new("."));
                io::stiffness_file::read_stiffness_files(&mut design, folder)
                    .map(|()| design)
                    .map_err(|e| e.to_string())
            });
        match result {
            Ok(design) => {
                self.replace_design(design);
                self.path = Some(path.to_owned());
                self.remember(path);
                self.status = format!("opened {}", path.display());
            }
            Err(message) => self.status = message,
        }
    }

    /// A new or opened design starts a new history: undo never brings back a design that
    /// belongs to another file (whose path Save would then overwrite).
    fn replace_design(&mut self, design: Design) {
        self.design = design;
        // A baseline belongs to the design it was set on: set aside, the user is asked
        // whether to compare the new design with it.
        if let Some(baseline) = self.baseline.take() {
            self.baseline_question = Some(baseline);
        }
        self.undo.clear();
        self.redo.clear();
        self.saved = self.design.clone();
        self.view.selected = None;
        self.view.drag = None;
        self.edit_open = false;
    }

    fn remember(&mut self, path: &Path) {
        let recent = &mut self.view.ui.recent;
        recent.retain(|p| p != path);
        recent.insert(0, path.to_owned());
        recent.truncate(8);
    }

    /// Saves to `path` atomically ([`io::files::write_atomically`]), so a crash or a full disk
    /// never leaves half a design; on failure the design stays unsaved and the status says why.
    /// The file the design came from (or was last saved to) is rewritten in place
    /// ([`io::design_edit::merged_design`]): its comments, order and untouched numbers stay.
    pub(crate) fn save_to(&mut self, path: &Path) {
        let text = self
            .path
            .as_deref()
            .and_then(|from| std::fs::read_to_string(from).ok())
            .and_then(|previous| io::design_edit::merged_design(&previous, &self.design).ok())
            .unwrap_or_else(|| io::write_design(&self.design));
        match io::files::write_atomically(path, text.as_bytes()) {
            Ok(()) => {
                self.saved = self.design.clone();
                self.path = Some(path.to_owned());
                self.remember(path);
                self.status = format!("saved {}", path.display());
            }
            Err(e) => self.status = format!("not saved: {e}"),
        }
    }

    /// Runs the queued commands.
    pub(crate) fn run_commands(&mut self, ctx: &egui::Context) {
        for command in std::mem::take(&mut self.commands) {
            self.run(command, ctx);
        }
    }

    fn discards_changes(command: &Command) -> bool {
        matches!(
            command,
            Command::NewFromPreset(_) | Command::Open(_) | Command::OpenDialog | Command::Quit
        )
    }

    /// Runs one command; commands that would discard unsaved changes ask first.
    pub fn run(&mut self, command: Command, ctx: &egui::Context) {
        let Some(command) = self.unless_it_asks_first(command) else {
            return;
        };
        match command {
            Command::MovePoint { point, to } => self.move_point(point, to),
            Command::SetBushing { axle, point, spec } => self.set_bushing(axle, point, *spec),
            Command::MemberSection { axle, member, spec } => {
                self.set_member_section(axle, member, *spec)
            }
            Command::ApplyRideSetup(elastics) => self.apply_ride_setup(&elastics),
            Command::Discard(confirmed) => self.answer_discard(confirmed, ctx),
            Command::NewFromPreset(i) => self.new_from_preset(i),
            Command::Open(path) => self.open(&path),
            Command::OpenDialog => match (self.picker)(Dialog::OpenDesign) {
                Some(path) => self.run(Command::Open(path), ctx),
                None => self.discard_confirmed = false,
            },
            Command::Save => match self.path.clone() {
                Some(path) => self.save_to(&path),
                None => self.run(Command::SaveAsDialog, ctx),
            },
            Command::SaveAsDialog => {
                self.with_picked(Dialog::SaveDesign, |app, path| app.save_to(path))
            }
            Command::ExportHardpointsDialog => {
                self.with_picked(Dialog::ExportCsv, |app, path| app.export_hardpoints(path))
            }
            Command::ExportReportDialog => {
                if let Some(path) = (self.picker)(Dialog::ExportHtml) {
                    let html = self.report_html();
                    self.write_export(&path, html.as_bytes());
                }
            }
            Command::SetUp { axle, target } => self.set_up(axle, target),
            Command::ImportDialog(kind) => self
                .with_picked(Dialog::OpenForeign(kind), |app, path| {
                    app.import_foreign(kind, path)
                }),
            Command::ExportDialog(kind) => self
                .with_picked(Dialog::SaveForeign(kind), |app, path| {
                    app.export_foreign(kind, path)
                }),
            Command::ExportCurvesDialog => {
                self.with_picked(Dialog::ExportCsv, |app, path| app.export_curves(path))
            }
            Command::ExportPlotDialog(metric) => {
                self.with_picked(Dialog::ExportSvg, |app, path| app.export_plot(path, metric))
            }
            Command::ExportViewDialog => {
                self.with_picked(Dialog::ExportPng, |app, path| app.export_view(path))
            }
            Command::Undo => self.undo(),
            Command::Redo => self.redo(),
            Command::SetBaseline => self.set_baseline(),
            Command::ClearBaseline => self.baseline = None,
            Command::KeepBaseline(keep) => {
                let question = self.baseline_question.take();
                if keep {
                    self.baseline = question;
                }
            }
            Command::StudyRun(run) => self.start_study(run, ctx),
            Command::StudyCancel => self.study.cancel(),
            Command::ManoeuvreRun => self.start_manoeuvre(ctx),
            Command::ManoeuvreCancel => self.manoeuvre.cancel(),
            Command::StudyPreview(point) => self.preview_study_point(point),
            Command::StudyApply(point) => self.apply_study_point(point),
            Command::StudyOpenDialog => {
                self.with_picked(Dialog::OpenStudy, |app, path| app.open_study(path))
            }
            Command::StudySaveDialog => {
                self.with_picked(Dialog::SaveStudy, |app, path| app.save_study(path))
            }
            Command::Quit => {
                self.quitting = true;
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
        }
    }

    /// Replaces the bushing at `point` of an axle (an axle or point without one: no edit).
    fn set_bushing(&mut self, axle: AxlePosition, point: PointId, spec: BushingSpec) {
        self.edit_with(|design| {
            if let Some(a) = design.axle_mut(axle)
                && let Some(slot) = a.compliance.bushings.iter_mut().find(|(p, _)| *p == point)
            {
                slot.1 = spec;
            }
        });
    }

    /// Replaces member `member` of an axle's flexible subframe.
    fn set_member_section(&mut self, axle: AxlePosition, member: usize, spec: MemberSpec) {
        self.edit_with(|design| {
            if let Some(SubframeElastic::Frame(frame)) = design
                .axle_mut(axle)
                .and_then(|a| a.compliance.subframe.as_mut())
                .and_then(|s| s.elastic.as_mut())
                && let Some(slot) = frame.members.get_mut(member)
            {
                *slot = spec;
            }
        });
    }

    /// Puts a ride preset's springs, bars and dampers into the design, as an edit of its own.
    fn apply_ride_setup(&mut self, elastics: &[AxleElastics; 2]) {
        if self.edit_with(|design| apply_ride_setup(design, elastics)) {
            // A button press is a whole edit of its own.
            self.close_edit();
        }
        self.status =
            "applied the ride preset's springs, bars and dampers (undo with Ctrl+Z)".into();
    }

    /// The answer to "discard unsaved changes?": the waiting command runs once without asking
    /// (the edits stay marked unsaved until it actually replaces the design), or is dropped.
    fn answer_discard(&mut self, confirmed: bool, ctx: &egui::Context) {
        if let Some(waiting) = self.pending_discard.take()
            && confirmed
        {
            self.discard_confirmed = true;
            self.run(waiting, ctx);
        }
    }

    /// `command`, or `None` where it would discard unsaved changes and must ask first (it
    /// waits in `pending_discard`). A confirmed command uses the confirmation up; an Open
    /// dialog passes it on to the Open it runs.
    fn unless_it_asks_first(&mut self, command: Command) -> Option<Command> {
        if Self::discards_changes(&command) {
            if self.is_modified() && !self.discard_confirmed {
                self.pending_discard = Some(command);
                return None;
            }
            if !matches!(command, Command::OpenDialog) {
                self.discard_confirmed = false;
            }
        }
        Some(command)
    }

    /// A drag sends one move per pointer event: the whole design is copied only for the undo
    /// step its first move opens; a change is told from the axle's points.
    fn move_point(&mut self, point: PointRef, to: glam::DVec3) {
        let points = |d: &Design| {
            d.axle(point.axle)
                .map(|a| (a.hardpoints.clone(), a.right_overrides.clone()))
        };
        let moved_from = points(&self.design);
        let before = (!self.edit_open).then(|| self.design.clone());
        move_point(&mut self.design, point, to, self.view.ui.symmetric);
        if points(&self.design) != moved_from
            && let Some(before) = before
        {
            self.note_edit(before);
        }
    }

    /// Runs `then` on the path the file dialog `dialog` picks, if it picks one.
    fn with_picked(&mut self, dialog: Dialog, then: impl FnOnce(&mut Self, &Path)) {
        if let Some(path) = (self.picker)(dialog) {
            then(self, &path);
        }
    }

    /// File ▸ New from the preset numbered `i`.
    fn new_from_preset(&mut self, i: usize) {
        if let Some((name, text)) = PRESETS.get(i) {
            match io::parse_design(text) {
                Ok(design) => {
                    self.replace_design(design);
                    self.path = None;
                    self.status = format!("new design from preset {name}");
                }
                Err(e) => self.status = format!("preset {name}: {e}"),
            }
        }
    }

    /// A plot's Export as SVG.
    fn export_plot(&mut self, path: &Path, metric: crate::metric::MetricId) {
        match self.plot_svg(metric) {
            Some(svg) => self.write_export(path, svg.as_bytes()),
            None => self.status = format!("no {} curve to export", metric.label()),
        }
    }

    /// File ▸ Export view: the view as PNG.
    fn export_view(&mut self, path: &Path) {
        match self.render_png(1600, 1000) {
            Ok(png) => self.write_export(path, &png),
            Err(e) => self.status = format!("not exported: {e}"),
        }
    }

    /// Applies `change` to the design as one undo step where it changes anything; whether it
    /// did.
    fn edit_with(&mut self, change: impl FnOnce(&mut Design)) -> bool {
        let before = self.design.clone();
        change(&mut self.design);
        let changed = self.design != before;
        if changed {
            self.note_edit(before);
        }
        changed
    }

    /// File ▸ Export hardpoints: the table axle's points as CSV.
    fn export_hardpoints(&mut self, path: &Path) {
        let position = self.view.ui.table_axle.position();
        match self.design.axle(position) {
            Some(axle) => {
                let csv = io::write_hardpoint_table(&axle.hardpoints, &axle.right_overrides);
                self.write_export(path, csv.as_bytes());
            }
            None => self.status = format!("the design has no {} axle", position.name()),
        }
    }

    /// File ▸ Export curves: the table axle's sweep in the chosen motion as CSV.
    fn export_curves(&mut self, path: &Path) {
        let position = self.view.ui.table_axle.position();
        let motion = self.view.ui.motion.motion();
        let solved = self
            .derived
            .analysis
            .axle(position)
            .and_then(|a| Some((a, a.sweep(motion)?)));
        match solved {
            Some((a, sweep)) => {
                let csv = io::write_sweep_csv(sweep, a.model.static_track());
                self.write_export(path, csv.as_bytes());
            }
            None => {
                self.status = format!(
                    "no {} axle {} results to export",
                    position.name(),
                    motion.input_column()
                )
            }
        }
    }

    /// The current design becomes the baseline the plots draw dashed.
    fn set_baseline(&mut self) {
        self.baseline = Some((self.design.clone(), self.derived.clone()));
        let file = self.path.as_ref().and_then(|p| p.file_name()).map_or_else(
            || "the unsaved design".to_owned(),
            |f| f.to_string_lossy().into_owned(),
        );
        self.baseline_name = format!("{file}, {} edits in", self.undo.len());
        self.status = format!(
            "baseline set ({}): plots show it dashed, the readout the change",
            self.baseline_name
        );
    }

    /// The study's point `point` becomes the design, as one undo step of its own.
    fn apply_study_point(&mut self, point: usize) {
        match self.study.design_of(point, &self.design) {
            Ok(design) => {
                let before = std::mem::replace(&mut self.design, design);
                self.close_edit();
                self.note_edit(before);
                self.close_edit();
                self.study_preview = None;
                self.status = format!("applied study point {point} (Undo restores the design)");
            }
            Err(e) => self.status = e,
        }
    }

    /// Starts the Study window's run; its `simulation.*` objectives run the Manoeuvre
    /// window's manoeuvre. (Out of `run`, whose every arm's locals share one frame.)
    #[inline(never)]
    fn start_study(&mut self, run: crate::ui::study_ui::StudyRun, ctx: &egui::Context) {
        self.study_preview = None;
        let simulation =
            manoeuvre_run::spec_of(&self.design, self.path.as_deref(), &self.view.ui.manoeuvre)
                .ok();
        self.study
            .start(&self.view.study, (&self.design, simulation), run, ctx);
    }

    /// Starts the Manoeuvre window's run (and the baseline's beside it).
    #[inline(never)]
    fn start_manoeuvre(&mut self, ctx: &egui::Context) {
        self.manoeuvre.start(
            &self.design,
            self.path.as_deref(),
            self.baseline.as_ref().map(|(d, _)| d),
            self.view.ui.manoeuvre,
            self.derived.revision(),
            ctx,
        );
    }

    /// Overlays (or stops overlaying) a study result point's curves.
    fn preview_study_point(&mut self, point: Option<usize>) {
        self.study.status.preview = point;
        self.study_preview = point.and_then(|i| {
            let design = self.study.design_of(i, &self.design).ok()?;
            let mut derived = Derived::default();
            derived.update(&design, &self.view.ui, &self.presets.rides);
            Some((design, derived))
        });
    }

    /// Reads a study file into the Study window (it runs on the design open now).
    pub fn open_study(&mut self, path: &Path) {
        let loaded = io::study_file::read_study(path)
            .map_err(|e| e.to_string())
            .and_then(|study| study_run::draft_of(&study, &self.view.study));
        match loaded {
            Ok(draft) => {
                self.view.study = draft;
                self.view.ui.study_window = true;
                self.status = format!(
                    "opened study {} (it runs on the design open now)",
                    path.display()
                );
            }
            Err(e) => self.status = e,
        }
    }

    /// Writes the Study window's study, naming the design file (or the built-in default).
    pub fn save_study(&mut self, path: &Path) {
        let simulation =
            manoeuvre_run::spec_of(&self.design, self.path.as_deref(), &self.view.ui.manoeuvre)
                .ok();
        let study = match study_run::study_of(&self.view.study, &self.design, simulation) {
            Ok(s) => s,
            Err(e) => {
                self.status = e;
                return;
            }
        };
        let design = self
            .path
            .as_ref()
            .map_or_else(|| "default".to_owned(), |p| p.display().to_string());
        let text = io::study_file::write_study(&study, &design);
        match io::files::write_atomically(path, text.as_bytes()) {
            Ok(()) => self.status = format!("saved study {}", path.display()),
            Err(e) => self.status = e.to_string(),
        }
    }

    fn write_export(&mut self, path: &Path, bytes: &[u8]) {
        match io::files::write_atomically(path, bytes) {
            Ok(()) => self.status = format!("exported {}", path.display()),
            Err(e) => self.status = e.to_string(),
        }
    }

    fn flags(&self) -> Flags {
        Flags {
            can_undo: !self.undo.is_empty(),
            can_redo: !self.redo.is_empty(),
            asking_to_discard: self.pending_discard.is_some(),
            show_kc_pose: self.view.ui.kc_window && self.view.ui.kc_pose_shown,
            asking_to_keep_baseline: self.baseline_question.is_some(),
            frame_stats: self
                .view
                .ui
                .frame_time
                .then(|| self.clock.stats())
                .flatten(),
        }
    }

    /// What the UI draws this frame.
    fn shown(&self) -> Shown<'_> {
        shown(
            &self.design,
            &self.derived,
            self.study_preview.as_ref().or(self.baseline.as_ref()),
            Runs {
                study: &self.study.status,
                manoeuvre: &self.manoeuvre.status,
            },
            Words {
                status: &self.status,
                baseline_name: &self.baseline_name,
            },
            self.flags(),
            &self.presets,
        )
    }

    /// One plot as the plot area shows it (the chosen axle and motion, left wheel, with the
    /// baseline dashed), as SVG.
    pub(crate) fn plot_svg(&self, metric: crate::metric::MetricId) -> Option<String> {
        use crate::io::report_plot::{Curve, LinePlot, line_plot_svg};
        use crate::ui::plots_ui::{input_name, series};
        let position = self.view.ui.table_axle.position();
        let motion = self.view.ui.motion.motion();
        // As the plot area draws it: a metric that runs to infinity within its window.
        let curve = |analysis: &crate::analysis::Analysis| {
            let axle = analysis.axle(position)?;
            let points = series(axle.sweep(motion)?, metric, axle.model.static_track());
            let drawn = crate::metric::clipped_to_window(metric, &points).0;
            Some(drawn.into_iter().map(|[x, y]| (x, y)).collect::<Vec<_>>())
        };
        let mut curves = vec![Curve {
            name: "current",
            points: curve(&self.derived.analysis)?,
            dashed: false,
        }];
        let baseline = self.study_preview.as_ref().or(self.baseline.as_ref());
        if let Some(points) = baseline.and_then(|(_, b)| curve(&b.analysis)) {
            curves.push(Curve {
                name: "baseline",
                points,
                dashed: true,
            });
        }
        let title = format!(
            "{} axle: {}",
            position.name(),
            crate::ui::plot_axes::axis_name(metric.label(), metric.unit())
        );
        line_plot_svg(&LinePlot {
            title: &title,
            x_name: &input_name(motion),
            y_name: metric.unit().symbol(),
            curves: &curves,
            marker: Some((self.view.ui.pose_value, "pose")),
            log_x: false,
        })
        .ok()
    }

    /// Renders the current view offscreen as PNG bytes (File ▸ Export view), through the same
    /// renderer as the `render` command.
    pub(crate) fn render_png(&self, width: u32, height: u32) -> Result<Vec<u8>, ExportError> {
        let scene = self.scene();
        let camera = &self.view.camera;
        let mut target = crate::render::Offscreen::new(width, height)?;
        let mut image = target.render(&scene, camera)?;
        crate::render::labels::stamp_labels(&mut image, &scene.labels, &scene.wheels, camera);
        Ok(io::png_image::encode_png(
            image.width,
            image.height,
            &image.pixels,
        )?)
    }
}

/// Moves a point to a new design coordinate (vehicle frame, on its own side): with symmetric
/// editing a right-side point moves its left twin mirrored; otherwise a right-side point
/// becomes an override.
fn move_point(design: &mut Design, id: PointRef, to: glam::DVec3, symmetric: bool) {
    let Some(axle) = design.axle_mut(id.axle) else {
        return;
    };
    match (id.side, symmetric) {
        (Side::Left, _) => axle.hardpoints.set(id.point, to),
        (Side::Right, true) => axle
            .hardpoints
            .set(id.point, crate::kinematics::design::mirror_y(to)),
        (Side::Right, false) => axle.right_overrides.set(id.point, to),
    }
}

/// Puts a preset's set-up into the design (springs as the preset gives them, bars as
/// torsional rates, dampers as one rate), on the axles that have elastic data.
fn apply_ride_setup(design: &mut Design, elastics: &[AxleElastics; 2]) {
    use crate::kinematics::{
        ArbSpec, BarLinkage, BarSpec, DamperSpec, ElasticSetup, PointId, SpringSpec,
    };
    use crate::ride::SpringRate;
    for (axle, e) in [design.front.as_mut(), design.rear.as_mut()]
        .into_iter()
        .zip(elastics)
    {
        let Some(axle) = axle else { continue };
        let Some(current) = axle.elastics else {
            continue;
        };
        // A bar with points keeps them: the kinematics give its lever and motion ratio.
        let bar_points = axle.hardpoints.get(PointId::ArbPivot).is_some();
        axle.elastics = Some(ElasticSetup {
            spring: Some(match e.spring {
                SpringRate::AtSpring(k) => SpringSpec::AtSpring(k),
                SpringRate::AtWheel(k) => SpringSpec::AtWheel(k),
                SpringRate::TorsionBar(k) => SpringSpec::TorsionBar(k),
            }),
            arb: e.arb.map(|bar| ArbSpec {
                bar: BarSpec::Rate(bar.torsional_rate),
                linkage: (!bar_points).then_some(BarLinkage {
                    lever_arm: bar.lever_arm,
                    motion_ratio: bar.motion_ratio,
                }),
            }),
            damper: e.damper_rate.map(|rate| DamperSpec {
                rate,
                bump: None,
                rebound: None,
            }),
            ..current
        });
    }
}

/// The built-in default design; the shipped preset is tested to parse.
fn default_design() -> Design {
    match io::presets::default_design() {
        Ok(design) => design,
        // Unreachable with the shipped presets (tests/presets_round_trip.rs); an empty design
        // would still run, so no panic.
        Err(_) => Design {
            name: "empty".into(),
            vehicle: crate::kinematics::Vehicle {
                wheelbase: 2.6,
                cg_height: 0.5,
                front_brake_fraction: 0.6,
                front_drive_fraction: 0.0,
                mass: None,
                handling: None,
            },
            front: None,
            rear: None,
        },
    }
}

/// File dialogs through rfd (the desktop portal or GTK); headless they return `None` at once.
fn rfd_picker(dialog: Dialog) -> Option<PathBuf> {
    let base = rfd::FileDialog::new();
    match dialog {
        Dialog::OpenDesign => base.add_filter("design", &["toml"]).pick_file(),
        Dialog::SaveDesign => base
            .add_filter("design", &["toml"])
            .set_file_name("design.toml")
            .save_file(),
        Dialog::ExportCsv => base.add_filter("CSV", &["csv"]).save_file(),
        Dialog::ExportPng => base.add_filter("PNG", &["png"]).save_file(),
        Dialog::ExportSvg => base.add_filter("SVG", &["svg"]).save_file(),
        Dialog::ExportHtml => base
            .add_filter("HTML", &["html"])
            .set_file_name("report.html")
            .save_file(),
        Dialog::OpenStudy => base.add_filter("study", &["toml"]).pick_file(),
        Dialog::OpenForeign(kind) => base
            .add_filter(kind.label(), exchange::extensions(kind))
            .pick_file(),
        Dialog::SaveForeign(kind) => base
            .add_filter(kind.label(), exchange::extensions(kind))
            .save_file(),
        Dialog::SaveStudy => base
            .add_filter("study", &["toml"])
            .set_file_name("study.toml")
            .save_file(),
    }
}

impl eframe::App for HardpointApp {
    fn raw_input_hook(&mut self, _ctx: &egui::Context, raw_input: &mut egui::RawInput) {
        let Some(point) = self.bench.as_ref().map(drag_bench::DragBench::point) else {
            return;
        };
        let at = self.view.view_rect.and_then(|rect| {
            let scene = self.scene();
            let p = scene.pickable.iter().find(|p| p.id == point)?;
            let size = glam::Vec2::new(rect.width(), rect.height());
            let (pixel, _) = self.view.camera.project(p.position, size)?;
            Some(rect.min + egui::vec2(pixel.x, pixel.y))
        });
        if let Some(bench) = &mut self.bench {
            bench.inject(raw_input, at);
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.clock.frame_started();
        // Files dropped on the window open like File > Open.
        let dropped: Vec<PathBuf> = ctx.input(|i| {
            i.raw
                .dropped_files
                .iter()
                .map(|f| f.path().to_path_buf())
                .filter(|p| !p.as_os_str().is_empty())
                .collect()
        });
        if let Some(path) = dropped.into_iter().next() {
            self.commands.push(Command::Open(path));
        }
        if ctx.input(|i| i.viewport().close_requested())
            && self.is_modified()
            && !self.quitting
            && self.pending_discard.is_none()
        {
            ctx.send_viewport_cmd(egui::ViewportCommand::CancelClose);
            self.pending_discard = Some(Command::Quit);
        }
        crate::ui::shortcuts_ui(&ctx, &mut self.commands);
        // While a point is dragged, egui's shapes without their anti-aliasing feather: fewer
        // pixels for a software rasteriser to blend each frame; smooth again on release.
        let feathering = self.view.drag.is_none();
        if ctx.tessellation_options(|t| t.feathering) != feathering {
            ctx.tessellation_options_mut(|t| t.feathering = feathering);
        }
        // The view state is the UI's own; the rest it only reads.
        let flags = self.flags();
        self.study.poll();
        self.manoeuvre.poll(self.derived.revision());
        if self.view.ui.manoeuvre_window
            && self.view.ui.manoeuvre_live
            && self
                .manoeuvre
                .wants_live_run(self.derived.revision(), &self.view.ui.manoeuvre)
        {
            self.commands.push(Command::ManoeuvreRun);
        }
        if self.manoeuvre.status.progress.is_some() {
            ctx.request_repaint_after(std::time::Duration::from_millis(50));
        }
        let shown = shown(
            &self.design,
            &self.derived,
            self.study_preview.as_ref().or(self.baseline.as_ref()),
            Runs {
                study: &self.study.status,
                manoeuvre: &self.manoeuvre.status,
            },
            Words {
                status: &self.status,
                baseline_name: &self.baseline_name,
            },
            flags,
            &self.presets,
        );
        let painter = self
            .gpu
            .as_mut()
            .map(|g| g as &mut dyn crate::ui::ViewPainter);
        crate::ui::main_ui(ui, &mut self.view, &shown, &mut self.commands, painter);
        self.run_commands(&ctx);
        let pointer_down = ctx.input(|i| i.pointer.any_down());
        if !pointer_down && ctx.memory(|m| m.focused().is_none()) {
            self.close_edit();
        }
        let solve_started = std::time::Instant::now();
        self.refresh();
        let solve_ms = crate::units::s_to_ms(solve_started.elapsed().as_secs_f64());
        FrameClock::push(&mut self.clock.solve_ms, solve_ms);
        if self.view.ui.frame_time {
            ctx.request_repaint();
        }
        if let Some(bench) = &mut self.bench {
            bench.record_solve(solve_ms);
            ctx.request_repaint();
            let point = bench.point();
            let moved = crate::ui::viewport_ui::design_point(&self.design, point)
                .zip(crate::ui::viewport_ui::design_point(&self.saved, point))
                .map_or(0.0, |(now, then)| {
                    crate::units::m_to_mm((now - then).length())
                });
            if let Some(figures) = bench.finished(moved) {
                use std::io::Write as _;
                let _ = std::io::stdout().write_all(figures.to_text().as_bytes());
                self.bench = None;
                self.quitting = true;
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
        }
        let title = self.title();
        if self.shown_title.as_deref() != Some(title.as_str()) {
            ctx.send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
            self.shown_title = Some(title);
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        if !self.persist {
            return;
        }
        eframe::set_value(storage, UI_STATE_KEY, &self.view.to_persist());
    }
}
