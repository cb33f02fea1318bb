//! The eframe app: owns the design (plain data, undoable), the analysis derived from it, the
//! UI state (persisted) and the GPU resources of the 3D view (absent without wgpu). UI
//! functions (`crate::ui`) edit the design and push [`Command`]s; this module runs them after
//! the UI pass: files, dialogs, undo, baseline.

use std::path::{Path, PathBuf};

use eframe::egui;
use serde::{Deserialize, Serialize};

use crate::analysis::{Analysis, AnalysisSettings};
use crate::io::{self, presets::PRESETS};
use crate::kinematics::SweepRange;
use crate::kinematics::{AxlePosition, Design, Motion};
use crate::render::{Camera, Construction, PointId, StandardView};
use crate::units::{deg_to_rad, mm_to_m};

/// A side effect the UI asks for; run after the UI pass.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    NewFromPreset(usize),
    Open(PathBuf),
    OpenDialog,
    Save,
    SaveAsDialog,
    ExportHardpointsDialog,
    ExportCurvesDialog,
    ExportViewDialog,
    Undo,
    Redo,
    SetBaseline,
    ClearBaseline,
    Quit,
}

/// Which file dialog to show.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dialog {
    OpenDesign,
    SaveDesign,
    ExportCsv,
    ExportPng,
}

/// Picks a path for a dialog: rfd in the app, a closure in tests (dialogs are never opened
/// from tests).
pub type PathPicker = Box<dyn FnMut(Dialog) -> Option<PathBuf>>;

/// The motion the plots and the pose slider use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum MotionChoice {
    #[default]
    Bump,
    Roll,
    Steer,
}

impl MotionChoice {
    pub fn motion(self) -> Motion {
        match self {
            MotionChoice::Bump => Motion::Bump,
            MotionChoice::Roll => Motion::Roll,
            MotionChoice::Steer => Motion::Steer,
        }
    }

    /// The input in SI from the edge unit (mm or deg).
    pub fn to_si(self, value: f64) -> f64 {
        match self {
            MotionChoice::Roll => deg_to_rad(value),
            MotionChoice::Bump | MotionChoice::Steer => mm_to_m(value),
        }
    }
}

/// Front or rear, persisted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum AxleChoice {
    #[default]
    Front,
    Rear,
}

impl AxleChoice {
    pub fn position(self) -> AxlePosition {
        match self {
            AxleChoice::Front => AxlePosition::Front,
            AxleChoice::Rear => AxlePosition::Rear,
        }
    }
}

/// What the 3D view shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum AxlesShown {
    Front,
    Rear,
    #[default]
    Both,
}

/// The half-ranges "Ranges…" offers (bump ± mm, roll ± deg, rack ± mm).
pub const BUMP_RANGE_MM: (f64, f64) = (1.0, 300.0);
pub const ROLL_RANGE_DEG: (f64, f64) = (0.1, 10.0);
pub const RACK_RANGE_MM: (f64, f64) = (1.0, 200.0);

/// UI state that persists between runs (leniently: unknown or missing fields take defaults).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct UiState {
    /// Metric columns plotted (CONVENTIONS.md names).
    pub plots: Vec<String>,
    pub motion: MotionChoice,
    /// Pose input in mm (bump, steer) or deg (roll).
    pub pose_value: f64,
    /// The axle the table and readout show.
    pub table_axle: AxleChoice,
    pub shown: AxlesShown,
    pub steer_axis: bool,
    pub front_view: bool,
    pub side_view: bool,
    pub roll_axis: bool,
    pub labels: bool,
    pub hide_wheels: bool,
    /// Snap dragged coordinates to this many mm (0 = off).
    pub snap_mm: f64,
    /// Edit left and right together (the right corner mirrors the left).
    pub symmetric: bool,
    pub recent: Vec<PathBuf>,
    /// The Ride & roll window is open.
    pub ride_window: bool,
    /// The Handling window is open, and its speed (km/h).
    pub handling_window: bool,
    pub handling_speed_kph: f64,
    /// The ride preset chosen (index into the shipped ones).
    pub ride_preset: usize,
    /// Sweep ranges: bump ± mm, roll ± deg, rack ± mm.
    pub bump_range_mm: f64,
    pub roll_range_deg: f64,
    pub rack_range_mm: f64,
    /// Camera: target (m), distance (m), yaw, pitch (rad).
    pub camera: Option<([f32; 3], f32, f32, f32)>,
}

impl Default for UiState {
    fn default() -> Self {
        UiState {
            plots: [
                "camber_deg",
                "toe_deg",
                "roll_centre_z_mm",
                "caster_deg",
                "kpi_deg",
                "scrub_radius_mm",
                "anti_brake_pct",
                "spring_motion_ratio",
                "half_track_change_mm",
            ]
            .map(String::from)
            .to_vec(),
            motion: MotionChoice::Bump,
            pose_value: 0.0,
            table_axle: AxleChoice::Front,
            shown: AxlesShown::Both,
            steer_axis: false,
            front_view: false,
            side_view: false,
            roll_axis: false,
            labels: false,
            hide_wheels: false,
            snap_mm: 0.5,
            symmetric: true,
            recent: Vec::new(),
            ride_window: false,
            handling_window: false,
            handling_speed_kph: 100.0,
            ride_preset: 0,
            bump_range_mm: 80.0,
            roll_range_deg: 3.0,
            rack_range_mm: 40.0,
            camera: None,
        }
    }
}

impl UiState {
    /// The construction geometry switched on.
    pub fn construction(&self) -> Construction {
        Construction {
            steer_axis: self.steer_axis,
            front_view: self.front_view,
            side_view: self.side_view,
            roll_axis: self.roll_axis,
        }
    }
}

/// A drag of a hardpoint in the 3D view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragState {
    pub point: PointId,
    /// World position where the drag started.
    pub start_world: glam::Vec3,
    /// The design coordinate (m) of the point when the drag started.
    pub start_design: glam::DVec3,
}

/// The application.
pub struct HardpointApp {
    pub design: Design,
    /// What was last saved or opened (for the unsaved-changes mark).
    pub saved: Design,
    pub path: Option<PathBuf>,
    pub analysis: Analysis,
    analysed: Option<(Design, AnalysisSettings)>,
    pub baseline: Option<Analysis>,
    /// The design the baseline was taken from.
    pub baseline_design: Option<Design>,
    pub ui: UiState,
    pub camera: Camera,
    pub selected: Option<PointId>,
    pub hovered: Option<PointId>,
    pub drag: Option<DragState>,
    pub status: String,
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
    pub view: Option<crate::ui::viewport_ui::ViewGpu>,
    /// The title last sent to the window (sent again only when it changes).
    shown_title: Option<String>,
}

const UI_STATE_KEY: &str = "hardpoint-ui";

impl HardpointApp {
    /// The app on `design` (or the built-in default), with UI state from storage if any.
    pub fn new(cc: &eframe::CreationContext<'_>, file: Option<PathBuf>) -> HardpointApp {
        let ui: UiState = cc
            .storage
            .and_then(|s| eframe::get_value(s, UI_STATE_KEY))
            .unwrap_or_default();
        let mut app = HardpointApp::with_ui_state(ui);
        app.view = cc
            .wgpu_render_state
            .as_ref()
            .map(crate::ui::viewport_ui::ViewGpu::new);
        if let Some(path) = file {
            app.open(&path);
        }
        app
    }

    /// The app on the built-in default design, without GPU or storage (tests, benchmarks).
    pub fn with_ui_state(ui: UiState) -> HardpointApp {
        let design = default_design();
        let camera = match ui.camera {
            Some((target, distance, yaw, pitch)) => Camera {
                target: glam::Vec3::from_array(target),
                distance,
                yaw,
                pitch,
                projection: crate::render::Projection::Perspective { fov_y: 0.6 },
            },
            None => Camera::standard(
                StandardView::Iso,
                glam::Vec3::new(-3.2, -1.0, 0.0),
                glam::Vec3::new(0.4, 1.0, 0.8),
                1.6,
            ),
        };
        let mut app = HardpointApp {
            saved: design.clone(),
            design,
            path: None,
            analysis: Analysis {
                front: None,
                rear: None,
            },
            analysed: None,
            baseline: None,
            baseline_design: None,
            ui,
            camera,
            selected: None,
            hovered: None,
            drag: None,
            status: String::new(),
            commands: Vec::new(),
            undo: Vec::new(),
            redo: Vec::new(),
            edit_open: false,
            pending_discard: None,
            discard_confirmed: false,
            quitting: false,
            picker: Box::new(rfd_picker),
            view: None,
            shown_title: None,
        };
        app.refresh();
        app
    }

    /// The analysis settings the UI state asks for: the sweep ranges of "Ranges…" (±, with 40
    /// steps a side for bump and rack, 30 for roll: the defaults' 2 mm, 1 mm and 0.1°) and
    /// the pose.
    pub fn settings(&self) -> AnalysisSettings {
        // A persisted state is read leniently: a range outside what the menu offers is clamped.
        let symmetric = |half: f64, (lo, hi): (f64, f64), steps: f64, to_si: fn(f64) -> f64| {
            let half = to_si(if half.is_finite() {
                half.clamp(lo, hi)
            } else {
                lo
            });
            SweepRange {
                from: -half,
                to: half,
                step: half / steps,
            }
        };
        AnalysisSettings {
            bump: symmetric(self.ui.bump_range_mm, BUMP_RANGE_MM, 40.0, mm_to_m),
            roll: symmetric(self.ui.roll_range_deg, ROLL_RANGE_DEG, 30.0, deg_to_rad),
            steer: symmetric(self.ui.rack_range_mm, RACK_RANGE_MM, 40.0, mm_to_m),
            pose: (
                self.ui.motion.motion(),
                self.ui.motion.to_si(self.ui.pose_value),
            ),
            ..AnalysisSettings::default()
        }
    }

    /// Recomputes the analysis if the design or the settings changed.
    pub fn refresh(&mut self) {
        let settings = self.settings();
        if self.analysed.as_ref() != Some(&(self.design.clone(), settings)) {
            self.analysis = Analysis::compute(&self.design, &settings);
            self.analysed = Some((self.design.clone(), settings));
            let problems = self.analysis.problems();
            self.status = problems.first().cloned().unwrap_or_default();
        }
    }

    /// The ride and roll figures of the current design, the checks against the chosen preset,
    /// the mass data, and the set-up that preset asks for; or what the design lacks.
    #[allow(clippy::type_complexity)]
    pub fn ride(
        &self,
    ) -> Result<
        (
            crate::ride::RideReport,
            Vec<crate::ride::Check>,
            crate::ride::MassData,
            Result<crate::ride::PresetSetup, crate::ride::PresetError>,
        ),
        String,
    > {
        let (name, text) = io::ride_preset::RIDE_PRESETS
            .get(self.ui.ride_preset)
            .or(io::ride_preset::RIDE_PRESETS.first())
            .ok_or("no ride presets")?;
        let preset =
            io::ride_preset::parse_ride_preset(text).map_err(|e| format!("{name}: {e}"))?;
        let (mass, elastics, geometry) = crate::analysis::ride_inputs(&self.design, &self.analysis)
            .map_err(|e| e.to_string())?;
        let report = crate::ride::ride_report(
            &mass,
            [&elastics[0], &elastics[1]],
            [&geometry[0], &geometry[1]],
        )
        .map_err(|e| e.to_string())?;
        let checks = crate::ride::olley_checks(&report, &mass, &preset);
        let setup = crate::ride::apply_preset(
            &mass,
            [&elastics[0], &elastics[1]],
            [&geometry[0], &geometry[1]],
            &preset,
        );
        Ok((report, checks, mass, setup))
    }

    /// The handling report of the current design (or of the baseline) at the window's speed.
    pub fn handling(&self, baseline: bool) -> Result<crate::handling::HandlingReport, String> {
        let (design, analysis) = if baseline {
            (
                self.baseline_design.as_ref().ok_or("no baseline")?,
                self.baseline.as_ref().ok_or("no baseline")?,
            )
        } else {
            (&self.design, &self.analysis)
        };
        let speed = self.ui.handling_speed_kph.clamp(1.0, 500.0) / 3.6;
        let model =
            crate::analysis::handling_model(design, analysis, speed).map_err(|e| e.to_string())?;
        model.report().map_err(|e| e.to_string())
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
    pub fn note_edit(&mut self, before: Design) {
        if !self.edit_open {
            self.undo.push(before);
            self.redo.clear();
            self.edit_open = true;
        }
    }

    /// Closes the open edit (pointer released, no widget focused).
    pub fn close_edit(&mut self) {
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
            .and_then(|text| {
                io::parse_design(&text).map_err(|e| format!("{}: {e}", path.display()))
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
        self.undo.clear();
        self.redo.clear();
        self.saved = self.design.clone();
        self.selected = None;
        self.drag = None;
        self.edit_open = false;
    }

    fn remember(&mut self, path: &Path) {
        self.ui.recent.retain(|p| p != path);
        self.ui.recent.insert(0, path.to_owned());
        self.ui.recent.truncate(8);
    }

    /// Saves to `path` atomically ([`io::files::write_atomically`]), so a crash or a full disk
    /// never leaves half a design; on failure the design stays unsaved and the status says why.
    pub fn save_to(&mut self, path: &Path) {
        let text = io::write_design(&self.design);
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
    pub fn run_commands(&mut self, ctx: &egui::Context) {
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
        if Self::discards_changes(&command) {
            if self.is_modified() && !self.discard_confirmed {
                self.pending_discard = Some(command);
                return;
            }
            // Confirmed (or nothing to lose): this command uses up the confirmation; an
            // Open dialog passes it on to the Open it runs.
            if !matches!(command, Command::OpenDialog) {
                self.discard_confirmed = false;
            }
        }
        match command {
            Command::NewFromPreset(i) => {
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
                if let Some(path) = (self.picker)(Dialog::SaveDesign) {
                    self.save_to(&path);
                }
            }
            Command::ExportHardpointsDialog => {
                if let Some(path) = (self.picker)(Dialog::ExportCsv) {
                    let position = self.ui.table_axle.position();
                    match self.design.axle(position) {
                        Some(axle) => self.write_export(
                            &path,
                            io::write_hardpoint_table(&axle.hardpoints, &axle.right_overrides)
                                .as_bytes(),
                        ),
                        None => self.status = format!("the design has no {} axle", position.name()),
                    }
                }
            }
            Command::ExportCurvesDialog => {
                if let Some(path) = (self.picker)(Dialog::ExportCsv) {
                    let position = self.ui.table_axle.position();
                    let motion = self.ui.motion.motion();
                    match self
                        .analysis
                        .axle(position)
                        .and_then(|a| Some((a, a.sweep(motion)?)))
                    {
                        Some((a, sweep)) => {
                            let csv = io::write_sweep_csv(sweep, a.model.static_track());
                            self.write_export(&path, csv.as_bytes());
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
            }
            Command::ExportViewDialog => {
                if let Some(path) = (self.picker)(Dialog::ExportPng) {
                    match crate::ui::viewport_ui::render_png(self, 1600, 1000) {
                        Ok(png) => self.write_export(&path, &png),
                        Err(e) => self.status = e,
                    }
                }
            }
            Command::Undo => self.undo(),
            Command::Redo => self.redo(),
            Command::SetBaseline => {
                self.baseline = Some(self.analysis.clone());
                self.baseline_design = Some(self.design.clone());
                self.status = "baseline set: plots show it dashed, the readout the change".into();
            }
            Command::ClearBaseline => {
                self.baseline = None;
                self.baseline_design = None;
            }
            Command::Quit => {
                self.quitting = true;
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
        }
    }

    fn write_export(&mut self, path: &Path, bytes: &[u8]) {
        match io::files::write_atomically(path, bytes) {
            Ok(()) => self.status = format!("exported {}", path.display()),
            Err(e) => self.status = e.to_string(),
        }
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
    }
}

impl eframe::App for HardpointApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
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
        let before = self.design.clone();
        crate::ui::main_ui(ui, self, frame);
        if self.design != before {
            self.note_edit(before);
        }
        let pointer_down = ctx.input(|i| i.pointer.any_down());
        if !pointer_down && ctx.memory(|m| m.focused().is_none()) {
            self.close_edit();
        }
        self.run_commands(&ctx);
        self.refresh();
        let title = self.title();
        if self.shown_title.as_deref() != Some(title.as_str()) {
            ctx.send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
            self.shown_title = Some(title);
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        let c = &self.camera;
        self.ui.camera = Some((c.target.to_array(), c.distance, c.yaw, c.pitch));
        eframe::set_value(storage, UI_STATE_KEY, &self.ui);
    }
}
