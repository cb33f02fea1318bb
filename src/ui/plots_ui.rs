//! The curves: each chosen metric against the motion's input for the chosen axle (left wheel),
//! with the baseline dashed, a vertical marker at the current pose, and a red marker where a
//! sweep stops short.

use eframe::egui;

use egui_plot::{Legend, Line, LineStyle, Plot, PlotPoints, VLine};

use crate::app::{HardpointApp, MotionChoice};
use crate::io::sweep_csv::{metric_names, metric_value, unit_of};
use crate::kinematics::{Motion, Sweep};
use crate::units::{m_to_mm, rad_to_deg};

/// The input of a step in the motion's edge unit.
fn input(motion: Motion, value: f64) -> f64 {
    match motion {
        Motion::Roll => rad_to_deg(value),
        Motion::Bump | Motion::Steer => m_to_mm(value),
    }
}

/// The (input, value) points of a metric; undefined values break the line.
fn series(sweep: &Sweep, name: &str) -> Vec<[f64; 2]> {
    sweep
        .steps
        .iter()
        .map(|s| {
            let y = match metric_value(name, s) {
                Some(Ok(v)) => v,
                _ => f64::NAN,
            };
            [input(sweep.motion, s.input), y]
        })
        .collect()
}

/// The plot area: a picker, then the chosen plots in a grid.
pub fn plots_ui(ui: &mut egui::Ui, app: &mut HardpointApp) {
    let position = app.ui.table_axle.position();
    let motion = app.ui.motion.motion();
    ui.horizontal(|ui| {
        ui.menu_button("Choose plots…", |ui| {
            egui::ScrollArea::vertical()
                .max_height(400.0)
                .show(ui, |ui| {
                    for name in metric_names() {
                        let mut on = app.ui.plots.iter().any(|p| p == name);
                        if ui.checkbox(&mut on, name).changed() {
                            if on {
                                app.ui.plots.push(name.to_owned());
                            } else {
                                app.ui.plots.retain(|p| p != name);
                            }
                        }
                    }
                });
        });
        ui.label(format!(
            "{} axle, left wheel, against {}",
            position.name(),
            motion.input_column()
        ));
    });
    let Some(solved) = app.analysis.axle(position) else {
        ui.label("— no curves: the axle cannot be solved (see the status line)");
        return;
    };
    let Some(current) = solved.sweep(motion) else {
        ui.label(format!(
            "— the {} axle does not steer: no rack sweep",
            position.name()
        ));
        return;
    };
    let baseline = app
        .baseline
        .as_ref()
        .and_then(|b| b.axle(position))
        .and_then(|a| a.sweep(motion));
    let marker = if app.ui.motion == MotionChoice::Steer
        && position == crate::kinematics::AxlePosition::Rear
    {
        0.0
    } else {
        app.ui.pose_value
    };
    let columns = 3usize;
    let width = ((ui.available_width() - 12.0 * columns as f32) / columns as f32).max(120.0);
    let height = 200.0;
    let plots = app.ui.plots.clone();
    egui::ScrollArea::vertical().show(ui, |ui| {
        for row in plots.chunks(columns) {
            ui.horizontal(|ui| {
                for name in row {
                    let unit = unit_of(name);
                    Plot::new(("plot", name.as_str()))
                        .width(width)
                        .height(height)
                        .x_axis_label(motion.input_column())
                        .y_axis_label(if unit.is_empty() {
                            name.clone()
                        } else {
                            format!("{name} [{unit}]")
                        })
                        .legend(Legend::default())
                        .allow_scroll(false)
                        .show(ui, |plot| {
                            plot.line(
                                Line::new("current", PlotPoints::from(series(current, name)))
                                    .width(2.0),
                            );
                            if let Some(b) = baseline {
                                plot.line(
                                    Line::new("baseline", PlotPoints::from(series(b, name)))
                                        .style(LineStyle::dashed_loose())
                                        .width(1.5),
                                );
                            }
                            plot.vline(VLine::new("pose", marker).color(egui::Color32::GRAY));
                            for f in &current.failures {
                                plot.vline(
                                    VLine::new("locks", input(motion, f.failed_at))
                                        .color(egui::Color32::RED),
                                );
                            }
                        });
                }
            });
        }
    });
}
