//! The panels of the window, one file each. Every function is `*_ui`. Data flows one way: the
//! UI reads a [`Shown`] (the design and everything derived from it, computed once per design
//! revision by the app), edits only its own [`ViewState`], and asks for every change to the
//! design and every side effect with a [`Command`]. It never solves, touches files or holds
//! GPU resources (it paints the 3D view through a [`ViewPainter`]).

use eframe::egui;

pub mod command;
pub mod gradients_ui;
pub mod handling_ui;
pub mod kc_ui;
pub mod manoeuvre_ui;
pub mod menu_ui;
pub mod plot_axes;
pub mod plots_ui;
pub mod readout_ui;
pub mod ride_ui;
pub mod state;
pub mod study_ui;
pub mod subframe_ui;
pub mod table_ui;
pub mod viewport_ui;

pub use command::{Command, Foreign, SetUpTarget};
pub use kc_ui::KcFigures;
pub use ride_ui::RideFigures;
pub use state::{
    AxleChoice, AxlesShown, CameraFlight, DragState, MotionChoice, UiState, ViewRequest, ViewState,
};
pub(crate) use state::{BUMP_RANGE_MM, RACK_RANGE_MM, ROLL_RANGE_DEG};
pub use viewport_ui::ViewPainter;

use crate::analysis::{Analysis, FiguresError};
use crate::handling::HandlingReport;
use crate::kinematics::{AxlePosition, Design, PosedCorner};

/// What the UI draws this frame, read-only.
pub struct Shown<'a> {
    pub design: &'a Design,
    pub analysis: &'a Analysis,
    pub baseline: Option<&'a Analysis>,
    /// The Ride & roll window's figures (computed while it is open), or why there are none.
    pub ride: Option<&'a Result<RideFigures, FiguresError>>,
    /// The Handling window's report and the baseline's (computed while it is open).
    pub handling: Option<&'a Result<HandlingReport, FiguresError>>,
    pub baseline_handling: Option<&'a HandlingReport>,
    /// The K&C window's figures and the baseline's (computed while it is open).
    pub kc: Option<&'a Result<KcFigures, FiguresError>>,
    pub baseline_kc: Option<&'a KcFigures>,
    /// The selected point's gradients (computed while the Gradients window is open).
    pub gradients:
        Option<&'a Result<crate::gradients::PointGradients, crate::gradients::GradientError>>,
    /// The Study window's run: progress and results.
    pub study: Option<&'a study_ui::StudyStatus>,
    /// The Manoeuvre window's run: progress and results.
    pub manoeuvre: Option<&'a manoeuvre_ui::ManoeuvreStatus>,
    /// The table's axle deflected on the rig, when the K&C window asks for it.
    pub kc_pose: Option<(AxlePosition, &'a [PosedCorner; 2])>,
    /// With `kc_pose`, a flexible subframe's frame nodes where the rig moved them (node order,
    /// exaggerated alike).
    pub kc_subframe: Option<&'a [glam::DVec3]>,
    /// Each axle's flexible subframe (front, rear): frame, modes, condensed matrix.
    pub subframes: [Option<
        &'a Result<
            crate::compliance::modes::SubframeReport,
            crate::compliance::modes::SubframeError,
        >,
    >; 2],
    /// The last file operation's outcome.
    pub status: &'a str,
    pub can_undo: bool,
    pub can_redo: bool,
    /// A command waits for "discard unsaved changes?".
    pub asking_to_discard: bool,
    /// What the baseline is called, when there is one (or one is set aside).
    pub baseline_name: Option<&'a str>,
    /// New or Open set the baseline aside: ask whether to keep comparing with it.
    pub asking_to_keep_baseline: bool,
    /// View ▸ Frame time: the last frames' times.
    pub frame_stats: Option<FrameStats>,
    /// The shipped designs and ride presets, by name.
    pub design_presets: &'a [&'a str],
    pub ride_presets: &'a [&'a str],
}

/// Keyboard shortcuts: Ctrl+Z undo, Ctrl+Shift+Z or Ctrl+Y redo, Ctrl+S save, Ctrl+O open,
/// Ctrl+Q quit.
pub(crate) fn shortcuts_ui(ctx: &egui::Context, commands: &mut Vec<Command>) {
    use egui::{Key, KeyboardShortcut, Modifiers};
    let shortcut = |m, k| KeyboardShortcut::new(m, k);
    let redo_shift = shortcut(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    ctx.input_mut(|i| {
        // The longer shortcut first, so Ctrl+Shift+Z is not also read as Ctrl+Z.
        if i.consume_shortcut(&redo_shift)
            || i.consume_shortcut(&shortcut(Modifiers::COMMAND, Key::Y))
        {
            commands.push(Command::Redo);
        }
        if i.consume_shortcut(&shortcut(Modifiers::COMMAND, Key::Z)) {
            commands.push(Command::Undo);
        }
        if i.consume_shortcut(&shortcut(Modifiers::COMMAND, Key::S)) {
            commands.push(Command::Save);
        }
        if i.consume_shortcut(&shortcut(Modifiers::COMMAND, Key::O)) {
            commands.push(Command::OpenDialog);
        }
        if i.consume_shortcut(&shortcut(Modifiers::COMMAND, Key::Q)) {
            commands.push(Command::Quit);
        }
    });
}

/// The whole window: menu and toolbar, table, readout, plots, status line, 3D view.
pub(crate) fn main_ui(
    ui: &mut egui::Ui,
    view: &mut ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
    painter: Option<&mut dyn ViewPainter>,
) {
    egui::Panel::top("menu").show(ui, |ui| menu_ui::menu_ui(ui, view, shown, commands));
    egui::Panel::bottom("status").show(ui, |ui| status_ui(ui, shown));
    egui::Panel::bottom("plots")
        .resizable(true)
        .default_size(300.0)
        .show(ui, |ui| plots_ui::plots_ui(ui, view, shown, commands));
    egui::Panel::left("table")
        .resizable(true)
        .default_size(330.0)
        .show(ui, |ui| table_ui::table_ui(ui, view, shown, commands));
    egui::Panel::right("readout")
        .resizable(true)
        .default_size(300.0)
        .show(ui, |ui| readout_ui::readout_ui(ui, view, shown));
    egui::CentralPanel::no_frame().show(ui, |ui| {
        viewport_ui::viewport_ui(ui, view, shown, commands, painter)
    });
    ride_ui::ride_ui(ui.ctx(), view, shown, commands);
    handling_ui::handling_ui(ui.ctx(), view, shown);
    kc_ui::kc_ui(ui.ctx(), view, shown, commands);
    subframe_ui::subframe_ui(ui.ctx(), view, shown, commands);
    gradients_ui::gradients_ui(ui.ctx(), view, shown);
    study_ui::study_ui(ui.ctx(), view, shown, commands);
    manoeuvre_ui::manoeuvre_ui(ui.ctx(), view, shown, commands);
    discard_prompt_ui(ui.ctx(), shown, commands);
    keep_baseline_prompt_ui(ui.ctx(), shown, commands);
}

/// The status line: the first problem of the analysis (where a sweep locks and which link), or
/// the last file operation.
fn status_ui(ui: &mut egui::Ui, shown: &Shown<'_>) {
    ui.horizontal(|ui| {
        let problems = shown.analysis.problems();
        if problems.is_empty() {
            ui.label(shown.status);
        } else {
            ui.colored_label(
                egui::Color32::from_rgb(190, 30, 30),
                format!("Problem: {}", problems[0]),
            )
            .on_hover_text(problems.join("\n"));
            if problems.len() > 1 {
                ui.label(format!("(+{} more: hover for all)", problems.len() - 1))
                    .on_hover_text(problems.join("\n"));
            }
        }
    });
}

/// Frame times over the last frames (ms): the median and the worst frame, and the median
/// analysis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameStats {
    pub p50_ms: f64,
    pub max_ms: f64,
    pub solve_p50_ms: f64,
}

/// "Keep the baseline?" after New or Open replaced the design it was set on.
fn keep_baseline_prompt_ui(ctx: &egui::Context, shown: &Shown<'_>, commands: &mut Vec<Command>) {
    if !shown.asking_to_keep_baseline || shown.asking_to_discard {
        return;
    }
    egui::Window::new("Baseline")
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ctx, |ui| {
            ui.label(format!(
                "The baseline ({}) was set on the previous design. Compare the new design with it?",
                shown.baseline_name.unwrap_or("earlier design")
            ));
            ui.horizontal(|ui| {
                if ui.button("Keep the baseline").clicked() {
                    commands.push(Command::KeepBaseline(true));
                }
                if ui.button("Clear it").clicked() {
                    commands.push(Command::KeepBaseline(false));
                }
            });
        });
}

/// "Discard unsaved changes?" before New, Open or Quit.
fn discard_prompt_ui(ctx: &egui::Context, shown: &Shown<'_>, commands: &mut Vec<Command>) {
    if !shown.asking_to_discard {
        return;
    }
    egui::Window::new("Unsaved changes")
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ctx, |ui| {
            ui.label("The design has unsaved changes. Discard them?");
            ui.horizontal(|ui| {
                if ui.button("Discard").clicked() {
                    commands.push(Command::Discard(true));
                }
                if ui.button("Cancel").clicked() {
                    commands.push(Command::Discard(false));
                }
            });
        });
}
