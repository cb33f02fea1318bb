//! The curves: each chosen metric against the motion's input for the chosen axle (left wheel),
//! with the baseline dashed, a vertical marker at the current pose, and a red marker where a
//! sweep stops short.

use eframe::egui;

use egui_plot::{Legend, Line, LineStyle, Plot, PlotPoints, VLine};

use super::{MotionChoice, Shown, ViewState};
use crate::kinematics::{Motion, Side, Sweep};
use crate::metric::MetricId;

/// The input of a step in the motion's edge unit.
fn input(motion: Motion, value: f64) -> f64 {
    motion.input_unit().from_si(value)
}

/// The (input, value) points of a metric (left wheel); undefined values break the line.
fn series(sweep: &Sweep, metric: MetricId) -> Vec<[f64; 2]> {
    sweep
        .steps
        .iter()
        .map(|s| {
            let y = metric.value(s, Side::Left, 0.0).unwrap_or(f64::NAN);
            [input(sweep.motion, s.input), y]
        })
        .collect()
}

/// The plot area: a picker, then the chosen plots in a grid.
pub(crate) fn plots_ui(ui: &mut egui::Ui, view: &mut ViewState, shown: &Shown<'_>) {
    let position = view.ui.table_axle.position();
    let motion = view.ui.motion.motion();
    ui.horizontal(|ui| {
        ui.menu_button("Choose plots…", |ui| {
            egui::ScrollArea::vertical()
                .max_height(400.0)
                .show(ui, |ui| {
                    for metric in MetricId::plottable() {
                        let mut on = view.ui.plots.contains(&metric);
                        if ui.checkbox(&mut on, metric.column()).changed() {
                            if on {
                                view.ui.plots.push(metric);
                            } else {
                                view.ui.plots.retain(|p| *p != metric);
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
    let Some(solved) = shown.analysis.axle(position) else {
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
    let baseline = shown
        .baseline
        .and_then(|b| b.axle(position))
        .and_then(|a| a.sweep(motion));
    let marker = if view.ui.motion == MotionChoice::Steer
        && position == crate::kinematics::AxlePosition::Rear
    {
        0.0
    } else {
        view.ui.pose_value
    };
    let columns = 3usize;
    let width = ((ui.available_width() - 12.0 * columns as f32) / columns as f32).max(120.0);
    let height = 200.0;
    let plots = view.ui.plots.clone();
    egui::ScrollArea::vertical().show(ui, |ui| {
        for row in plots.chunks(columns) {
            ui.horizontal(|ui| {
                for &metric in row {
                    let name = metric.column();
                    let unit = metric.unit().symbol();
                    Plot::new(("plot", name))
                        .width(width)
                        .height(height)
                        .x_axis_label(motion.input_column())
                        .y_axis_label(if unit.is_empty() {
                            name.to_owned()
                        } else {
                            format!("{name} [{unit}]")
                        })
                        .legend(Legend::default())
                        .allow_scroll(false)
                        .show(ui, |plot| {
                            plot.line(
                                Line::new("current", PlotPoints::from(series(current, metric)))
                                    .width(2.0),
                            );
                            if let Some(b) = baseline {
                                plot.line(
                                    Line::new("baseline", PlotPoints::from(series(b, metric)))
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
