//! The Ride & roll window: the ride and roll figures of the current design, live as the
//! geometry or the rates change; the two bounce/pitch mode shapes over a side view of the car;
//! the preset picker, and applying a preset's set-up to the design (one undo step).

use eframe::egui;

use super::{Command, Shown, ViewState};
use crate::ride::{Check, MassData, Mode, PresetError, PresetSetup, RideReport};

/// What the window shows: the design's ride and roll figures, the checks against the chosen
/// preset, the mass data, and the set-up that preset asks for (or why it cannot be met).
#[derive(Clone, Debug)]
pub struct RideFigures {
    pub report: RideReport,
    pub checks: Vec<Check>,
    pub mass: MassData,
    pub setup: Result<PresetSetup, PresetError>,
}

/// The window, when View ▸ Ride & roll is on.
pub(crate) fn ride_ui(
    ctx: &egui::Context,
    view: &mut ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
) {
    let mut open = view.ui.ride_window;
    egui::Window::new("Ride & roll").open(&mut open).default_width(520.0).show(ctx, |ui| {
        let preset_name = shown.ride_presets.get(view.ui.ride_preset).copied().unwrap_or("olley_comfort");
        egui::ComboBox::from_label("preset")
            .selected_text(preset_name)
            .show_ui(ui, |ui| {
                for (i, name) in shown.ride_presets.iter().enumerate() {
                    ui.selectable_value(&mut view.ui.ride_preset, i, *name);
                }
            });
        let figures = match shown.ride {
            Some(Ok(r)) => r,
            Some(Err(message)) => {
                ui.label(format!("— {message}"));
                return;
            }
            None => return,
        };
        let RideFigures { report, checks, mass, setup } = figures;
        match setup {
            Ok(setup) => {
                if ui.button("Apply the preset's springs, bars and dampers to the design").clicked() {
                    commands.push(Command::ApplyRideSetup(Box::new(setup.elastics)));
                }
            }
            Err(e) => {
                ui.label(format!("the preset cannot be met here: {e}"));
            }
        }
        ui.separator();
        ui.label(format!(
            "bounce {:.2} Hz, pitch {:.2} Hz; roll gradient {:.2} deg/g (springs and bars, no bushings); front share of lateral load transfer {:.3}",
            report.bounce.frequency,
            report.pitch.frequency,
            crate::units::rad_to_deg(report.roll_gradient),
            report.front_load_transfer_share
        ));
        modes_ui(ui, report, mass);
        egui::Grid::new("ride table").striped(true).num_columns(3).show(ui, |ui| {
            ui.strong("");
            ui.strong("front");
            ui.strong("rear");
            ui.end_row();
            for (label, figure) in crate::ride::axle_figures(report) {
                ui.label(label);
                for axle in [&report.front, &report.rear] {
                    ui.monospace(figure.value(axle).map_or("—".to_owned(), |v| crate::units::shown(v, 4)));
                }
                ui.end_row();
            }
        });
        ui.separator();
        for check in checks {
            let color = if check.pass { egui::Color32::from_rgb(40, 150, 60) } else { egui::Color32::from_rgb(200, 40, 40) };
            ui.colored_label(
                color,
                format!("{} {}: {:.3} ({})", if check.pass { "pass" } else { "FAIL" }, check.name, check.value, check.bound_text()),
            );
        }
    });
    view.ui.ride_window = open;
}

/// The two mode shapes over a side view: wheels at the axles, the body line at rest (grey) and
/// displaced in each mode (bounce blue, pitch red), each mode's motion centre marked.
fn modes_ui(ui: &mut egui::Ui, report: &RideReport, mass: &MassData) {
    let (response, painter) = ui.allocate_painter(
        egui::vec2(ui.available_width(), 150.0),
        egui::Sense::hover(),
    );
    let rect = response.rect;
    let margin = 0.25 * mass.wheelbase;
    let (x_front, x_rear) = (margin, -mass.wheelbase - margin);
    let to_screen = |x: f64, z: f64| {
        egui::pos2(
            rect.left() + ((x_front - x) / (x_front - x_rear)) as f32 * rect.width(),
            rect.bottom() - 20.0 - (z / 1.0) as f32 * rect.height() * 0.9,
        )
    };
    let ground = egui::Stroke::new(1.0, egui::Color32::GRAY);
    painter.line_segment([to_screen(x_front, 0.0), to_screen(x_rear, 0.0)], ground);
    for x in [0.0, -mass.wheelbase] {
        painter.circle_stroke(to_screen(x, 0.3), 0.3 * rect.height() * 0.9 / 1.0, ground);
    }
    let body = mass.cg_height;
    let line = |mode: Option<&Mode>, color: egui::Color32| {
        let amplitude = 0.12;
        let y = |x: f64| match mode {
            Some(m) => {
                body + amplitude * (m.shape.0 - (x - mass.cg_x) * m.shape.1)
                    / (m.shape.0.abs() + m.shape.1.abs() * mass.wheelbase).max(1e-9)
            }
            None => body,
        };
        painter.line_segment(
            [to_screen(x_front, y(x_front)), to_screen(x_rear, y(x_rear))],
            egui::Stroke::new(2.0, color),
        );
        if let Some(node) = mode
            .and_then(|m| m.node_x)
            .filter(|x| *x < x_front && *x > x_rear)
        {
            painter.circle_filled(to_screen(node, body), 4.0, color);
        }
    };
    let (bounce_colour, pitch_colour) = (
        egui::Color32::from_rgb(40, 110, 220),
        egui::Color32::from_rgb(210, 50, 50),
    );
    line(None, egui::Color32::from_gray(150));
    line(Some(&report.bounce), bounce_colour);
    line(Some(&report.pitch), pitch_colour);
    let text = |at: egui::Pos2, align: egui::Align2, words: String, colour: egui::Color32| {
        painter.text(at, align, words, egui::FontId::proportional(11.0), colour);
    };
    let grey = egui::Color32::from_gray(120);
    painter.circle_filled(
        to_screen(mass.cg_x, body),
        3.0,
        egui::Color32::from_gray(60),
    );
    text(
        to_screen(mass.cg_x, body) + egui::vec2(0.0, 6.0),
        egui::Align2::CENTER_TOP,
        "CG".to_owned(),
        grey,
    );
    for (x, name) in [(0.0, "front axle"), (-mass.wheelbase, "rear axle")] {
        text(
            to_screen(x, 0.0) + egui::vec2(0.0, 3.0),
            egui::Align2::CENTER_TOP,
            name.to_owned(),
            grey,
        );
    }
    // Which mode is which, its frequency and where its motion centre is (x from the front
    // axle, + forward).
    let describe = |name: &str, m: &Mode| match m.node_x {
        Some(x) => format!("{name} {:.2} Hz, centre at x = {:.2} m", m.frequency, x),
        None => format!("{name} {:.2} Hz, no centre (pure heave)", m.frequency),
    };
    text(
        rect.left_top(),
        egui::Align2::LEFT_TOP,
        describe("bounce", &report.bounce),
        bounce_colour,
    );
    text(
        rect.left_top() + egui::vec2(0.0, 14.0),
        egui::Align2::LEFT_TOP,
        describe("pitch", &report.pitch),
        pitch_colour,
    );
    let per_metre = rect.width() / (x_front - x_rear) as f32;
    metre_bar(&painter, rect, per_metre);
}

/// A 1 m scale bar along the car in the top right of `rect` (the shapes' heights are
/// normalised), `per_metre` points to the metre.
fn metre_bar(painter: &egui::Painter, rect: egui::Rect, per_metre: f32) {
    let (x1, y) = (rect.right() - 10.0, rect.top() + 10.0);
    let stroke = egui::Stroke::new(2.0, egui::Color32::from_gray(90));
    painter.line_segment([egui::pos2(x1 - per_metre, y), egui::pos2(x1, y)], stroke);
    for x in [x1 - per_metre, x1] {
        painter.line_segment([egui::pos2(x, y - 4.0), egui::pos2(x, y + 4.0)], stroke);
    }
    painter.text(
        egui::pos2(x1 - 0.5 * per_metre, y + 6.0),
        egui::Align2::CENTER_TOP,
        "1 m (heights normalised)",
        egui::FontId::proportional(11.0),
        egui::Color32::from_gray(120),
    );
}
