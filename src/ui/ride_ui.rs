//! The Ride & roll window: the ride and roll figures of the current design, live as the
//! geometry or the rates change; the two bounce/pitch mode shapes over a side view of the car;
//! the preset picker, and applying a preset's set-up to the design (one undo step).

use eframe::egui;

use crate::app::HardpointApp;
use crate::io::ride_preset::RIDE_PRESETS;
use crate::kinematics::{ArbSpec, BarSpec, DamperSpec, ElasticSetup, SpringSpec};
use crate::ride::{AxleElastics, MassData, Mode, RideReport, SpringRate};

/// The window, when View ▸ Ride & roll is on.
pub fn ride_ui(ctx: &egui::Context, app: &mut HardpointApp) {
    let mut open = app.ui.ride_window;
    egui::Window::new("Ride & roll").open(&mut open).default_width(520.0).show(ctx, |ui| {
        let preset_name = RIDE_PRESETS.get(app.ui.ride_preset).map_or("olley_comfort", |(n, _)| n);
        egui::ComboBox::from_label("preset")
            .selected_text(preset_name)
            .show_ui(ui, |ui| {
                for (i, (name, _)) in RIDE_PRESETS.iter().enumerate() {
                    ui.selectable_value(&mut app.ui.ride_preset, i, *name);
                }
            });
        let ride = match app.ride() {
            Ok(r) => r,
            Err(message) => {
                ui.label(format!("— {message}"));
                return;
            }
        };
        let (report, checks, mass, preset_setup) = ride;
        match &preset_setup {
            Ok(setup) => {
                if ui.button("Apply the preset's springs, bars and dampers to the design").clicked() {
                    apply(app, &setup.elastics);
                }
            }
            Err(e) => {
                ui.label(format!("the preset cannot be met here: {e}"));
            }
        }
        ui.separator();
        ui.label(format!(
            "bounce {:.2} Hz, pitch {:.2} Hz; roll gradient {:.2} deg/g; front share of lateral load transfer {:.3}",
            report.bounce.frequency,
            report.pitch.frequency,
            report.roll_gradient.to_degrees(),
            report.front_load_transfer_share
        ));
        modes_ui(ui, &report, &mass);
        egui::Grid::new("ride table").striped(true).num_columns(3).show(ui, |ui| {
            ui.strong("");
            ui.strong("front");
            ui.strong("rear");
            ui.end_row();
            let rows = crate::ride::AXLE_FIGURES;
            for (label, value) in rows.iter().copied() {
                ui.label(label);
                for axle in [&report.front, &report.rear] {
                    ui.monospace(value(axle).map_or("—".to_owned(), |v| format!("{v:.3}")));
                }
                ui.end_row();
            }
        });
        ui.separator();
        for check in checks {
            let color = if check.pass { egui::Color32::from_rgb(40, 150, 60) } else { egui::Color32::from_rgb(200, 40, 40) };
            ui.colored_label(
                color,
                format!("{} {}: {:.3} (limit {:.3})", if check.pass { "pass" } else { "FAIL" }, check.name, check.value, check.limit),
            );
        }
    });
    app.ui.ride_window = open;
}

/// Puts a preset's set-up into the design (springs at the spring, bars as torsional rates).
fn apply(app: &mut HardpointApp, elastics: &[AxleElastics; 2]) {
    for (axle, e) in [app.design.front.as_mut(), app.design.rear.as_mut()]
        .into_iter()
        .zip(elastics)
    {
        let Some(axle) = axle else { continue };
        let Some(current) = axle.elastics else {
            continue;
        };
        axle.elastics = Some(ElasticSetup {
            spring: Some(match e.spring {
                SpringRate::AtSpring(k) => SpringSpec::AtSpring(k),
                SpringRate::AtWheel(k) => SpringSpec::AtWheel(k),
            }),
            arb: e.arb.map(|bar| ArbSpec {
                bar: BarSpec::Rate(bar.torsional_rate),
                lever_arm: bar.lever_arm,
                motion_ratio: bar.motion_ratio,
            }),
            damper: e.damper_rate.map(|rate| DamperSpec {
                rate,
                bump: None,
                rebound: None,
            }),
            ..current
        });
    }
    app.status = "applied the ride preset's springs, bars and dampers (undo with Ctrl+Z)".into();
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
    line(None, egui::Color32::from_gray(150));
    line(Some(&report.bounce), egui::Color32::from_rgb(40, 110, 220));
    line(Some(&report.pitch), egui::Color32::from_rgb(210, 50, 50));
    painter.circle_filled(
        to_screen(mass.cg_x, body),
        3.0,
        egui::Color32::from_gray(60),
    );
    painter.text(
        rect.left_top(),
        egui::Align2::LEFT_TOP,
        "bounce (blue) and pitch (red) mode shapes; dots: motion centres",
        egui::FontId::proportional(11.0),
        egui::Color32::GRAY,
    );
}
