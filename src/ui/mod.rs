//! The panels of the window, one file each. Every function is `*_ui`; they edit the app's
//! fields directly and push commands for side effects, never solve or touch files themselves.

use eframe::egui;

pub mod handling_ui;
pub mod menu_ui;
pub mod plots_ui;
pub mod readout_ui;
pub mod ride_ui;
pub mod table_ui;
pub mod viewport_ui;

use crate::app::{Command, HardpointApp};

/// Keyboard shortcuts: Ctrl+Z undo, Ctrl+Shift+Z or Ctrl+Y redo, Ctrl+S save, Ctrl+O open,
/// Ctrl+Q quit.
pub fn shortcuts_ui(ctx: &egui::Context, commands: &mut Vec<Command>) {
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
pub fn main_ui(ui: &mut egui::Ui, app: &mut HardpointApp, frame: &mut eframe::Frame) {
    egui::Panel::top("menu").show(ui, |ui| menu_ui::menu_ui(ui, app));
    egui::Panel::bottom("status").show(ui, |ui| status_ui(ui, app));
    egui::Panel::bottom("plots")
        .resizable(true)
        .default_size(300.0)
        .show(ui, |ui| plots_ui::plots_ui(ui, app));
    egui::Panel::left("table")
        .resizable(true)
        .default_size(330.0)
        .show(ui, |ui| table_ui::table_ui(ui, app));
    egui::Panel::right("readout")
        .resizable(true)
        .default_size(300.0)
        .show(ui, |ui| readout_ui::readout_ui(ui, app));
    egui::CentralPanel::no_frame().show(ui, |ui| viewport_ui::viewport_ui(ui, app, frame));
    ride_ui::ride_ui(ui.ctx(), app);
    handling_ui::handling_ui(ui.ctx(), app);
    discard_prompt_ui(ui.ctx(), app);
}

/// The status line: the first problem of the analysis (where a sweep locks and which link), or
/// the last file operation.
fn status_ui(ui: &mut egui::Ui, app: &HardpointApp) {
    ui.horizontal(|ui| {
        let problems = app.analysis.problems();
        if problems.is_empty() {
            ui.label(&app.status);
        } else {
            ui.colored_label(
                egui::Color32::from_rgb(190, 30, 30),
                format!("Problem: {}", problems[0]),
            )
            .on_hover_text(problems.join("\n"));
            if problems.len() > 1 {
                ui.label(format!("(+{} more)", problems.len() - 1));
            }
        }
    });
}

/// "Discard unsaved changes?" before New, Open or Quit.
fn discard_prompt_ui(ctx: &egui::Context, app: &mut HardpointApp) {
    let Some(command) = app.pending_discard.clone() else {
        return;
    };
    egui::Window::new("Unsaved changes")
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ctx, |ui| {
            ui.label("The design has unsaved changes. Discard them?");
            ui.horizontal(|ui| {
                if ui.button("Discard").clicked() {
                    // The command runs once without asking; the edits stay marked unsaved
                    // until it actually replaces the design.
                    app.discard_confirmed = true;
                    app.pending_discard = None;
                    app.commands.push(command);
                }
                if ui.button("Cancel").clicked() {
                    app.pending_discard = None;
                }
            });
        });
}
