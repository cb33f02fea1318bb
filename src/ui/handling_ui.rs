//! The Handling window: Bode plots of yaw rate, lateral acceleration and roll angle per
//! steering-wheel angle with the 0.5 Hz indices marked, the steady-state figures, and the
//! baseline's curves dashed, all from the current geometry.

use eframe::egui;
use egui_plot::{Line, LineStyle, Plot, PlotPoints, VLine};

use super::plot_axes::{Stroke, auto_colour, capitalised, legend_row, with_axes};

use super::{Shown, ViewState};
use crate::handling::{HandlingFigure, HandlingReport, ResponsePoint};

/// The window, when View ▸ Handling is on.
pub(crate) fn handling_ui(ctx: &egui::Context, view: &mut ViewState, shown: &Shown<'_>) {
    let mut open = view.ui.handling_window;
    egui::Window::new("Handling")
        .open(&mut open)
        .default_width(640.0)
        .show(ctx, |ui| {
            ui.add(
                egui::Slider::new(&mut view.ui.handling_speed_kph, 20.0..=250.0)
                    .suffix(" km/h")
                    .text("speed"),
            );
            let current = match shown.handling {
                Some(Ok(r)) => r,
                Some(Err(message)) => {
                    ui.label(format!("— {message}"));
                    return;
                }
                None => return,
            };
            let baseline = shown.baseline_handling;
            model_source_ui(ui, shown);
            figures_ui(ui, current, baseline);
            response_plots(ui, current, baseline);
        });
    view.ui.handling_window = open;
}

/// Which roll stiffness and steer the model took: the Ride window's springs and bars, or the
/// K&C rig's (bushings and subframe included) where an axle complies.
fn model_source_ui(ui: &mut egui::Ui, shown: &Shown<'_>) {
    let compliant: Vec<&str> = [
        (shown.design.front.as_ref(), "front"),
        (shown.design.rear.as_ref(), "rear"),
    ]
    .into_iter()
    .filter_map(|(a, name)| a.filter(|a| a.compliance.is_compliant()).map(|_| name))
    .collect();
    ui.label(if compliant.is_empty() {
        "roll stiffness and steer: springs and bars (as the Ride window), no bushings".to_owned()
    } else {
        format!(
            "roll stiffness, compliance steer and camber of the {} axle from the K&C rig (bushings included); the Ride window's roll gradient is springs and bars only",
            compliant.join(" and ")
        )
    });
}

/// The gain and phase of yaw rate, lateral acceleration and roll against frequency (log),
/// the baseline dashed, 0.5 Hz marked.
fn response_plots(ui: &mut egui::Ui, current: &HandlingReport, baseline: Option<&HandlingReport>) {
    let log_f = |p: &ResponsePoint| p.frequency.log10();
    type Pick = fn(&ResponsePoint) -> f64;
    let plots: [(&str, &str, Pick, Pick); 3] = [
        ("yaw rate", "1/s", |p| p.yaw_rate_gain, |p| p.yaw_rate_phase),
        (
            "lateral acceleration",
            "(m/s²)/rad",
            |p| p.lateral_acceleration_gain,
            |p| p.lateral_acceleration_phase,
        ),
        (
            "roll angle",
            "deg/deg",
            |p| p.roll_angle_gain,
            |p| p.roll_angle_phase,
        ),
    ];
    let width = (ui.available_width() / 3.0 - 8.0).max(150.0);
    ui.horizontal(|ui| {
        let mut items = vec![(auto_colour(0), Stroke::Solid, "current")];
        if baseline.is_some() {
            items.push((auto_colour(1), Stroke::Dashed, "baseline"));
        }
        items.push((egui::Color32::GRAY, Stroke::Solid, "0.5 Hz"));
        legend_row(ui, &items);
    });
    // Each plot titled above it (the y axis carries the unit only, so a rotated label
    // never runs into the figures).
    ui.horizontal(|ui| {
        for (name, _, _, _) in plots {
            ui.add_sized(
                [width, 16.0],
                egui::Label::new(egui::RichText::new(capitalised(name)).strong()),
            );
        }
    });
    for (row, unit_of) in [(0usize, "gain"), (1, "phase")] {
        ui.horizontal(|ui| {
            for (name, unit, gain, phase) in plots {
                let value = if row == 0 { gain } else { phase };
                let label = if row == 0 {
                    format!("Gain ({unit})")
                } else {
                    "Phase (deg)".to_owned()
                };
                with_axes(Plot::new(("handling", name, unit_of)), false)
                    .width(width)
                    .height(150.0)
                    .x_axis_label("Frequency (Hz)")
                    .x_axis_formatter(|mark, _| {
                        let hz = 10f64.powf(mark.value);
                        let decimals = (-hz.log10()).ceil().max(0.0) as usize;
                        format!("{hz:.decimals$}")
                    })
                    .y_axis_label(label)
                    .allow_scroll(false)
                    .show(ui, |plot| {
                        let points = |r: &HandlingReport| -> Vec<[f64; 2]> {
                            r.response.iter().map(|p| [log_f(p), value(p)]).collect()
                        };
                        plot.line(
                            Line::new("current", PlotPoints::from(points(current)))
                                .color(auto_colour(0))
                                .width(2.0),
                        );
                        if let Some(b) = baseline {
                            plot.line(
                                Line::new("baseline", PlotPoints::from(points(b)))
                                    .color(auto_colour(1))
                                    .style(LineStyle::dashed_loose()),
                            );
                        }
                        plot.vline(VLine::new("0.5 Hz", 0.5f64.log10()).color(egui::Color32::GRAY));
                    });
            }
        });
    }
}

/// The figures the window lists (of the registry's, by the unit each is read in).
const SHOWN: [HandlingFigure; 8] = [
    HandlingFigure::UndersteerGradient,
    HandlingFigure::YawRateGainSteady,
    HandlingFigure::RollGradient,
    HandlingFigure::YawRateResonance,
    HandlingFigure::YawRateGainHalfHz,
    HandlingFigure::RollAngleGainHalfHz,
    HandlingFigure::LateralAccelerationDelayHalfHz,
    HandlingFigure::YawRateDelayHalfHz,
];

/// Steady-state and 0.5 Hz figures, with the change from the baseline.
fn figures_ui(ui: &mut egui::Ui, r: &HandlingReport, baseline: Option<&HandlingReport>) {
    let rows = SHOWN.map(|f| {
        let label = format!("{} ({})", f.label(), f.unit().symbol());
        (label, move |r: &HandlingReport| f.value(r))
    });
    egui::Grid::new("handling figures")
        .striped(true)
        .num_columns(3)
        .show(ui, |ui| {
            for (label, value) in &rows {
                ui.label(label);
                let now = value(r);
                ui.monospace(now.map_or("— (no peak)".to_owned(), |v| format!("{v:.4}")));
                match (now, baseline.and_then(value)) {
                    (Some(now), Some(then)) if (now - then).abs() > 1e-9 => {
                        ui.monospace(format!("Δ {:+.4}", now - then));
                    }
                    _ => {
                        ui.label("");
                    }
                }
                ui.end_row();
            }
        });
}
