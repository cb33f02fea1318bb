//! The curves: each chosen metric against the motion's input for the chosen axle (left wheel),
//! with the baseline dashed, a vertical marker at the current pose, and a dashed amber marker where a
//! sweep stops short. Each motion keeps its own choice of plots; axes carry 1-2-5 ticks and
//! human names with units; one legend above the plots, never over a curve; hovering reads out
//! every curve at the cursor.

use eframe::egui;

use egui_plot::{Line, LineStyle, MarkerShape, Plot, PlotPoints, Points, VLine};

use super::plot_axes::{
    Stroke, auto_colour, axis_name, legend_row, min_span, with_axes, with_min_y_span,
};
use super::{Command, MotionChoice, Shown, ViewState};
use crate::kinematics::{Motion, Side, Sweep};
use crate::metric::{MetricId, clipped_to_window, exists_in};

/// Where a sweep locks: amber and dashed, apart from the red-brown current curve.
const LOCK_COLOUR: egui::Color32 = egui::Color32::from_rgb(235, 160, 0);

/// The input of a step in the motion's edge unit.
fn input(motion: Motion, value: f64) -> f64 {
    motion.input_unit().from_si(value)
}

/// The (input, value) points of a metric (left wheel); undefined values break the line.
/// `track` (m) is the axle's static track, for the roll rates.
pub(crate) fn series(sweep: &Sweep, metric: MetricId, track: f64) -> Vec<[f64; 2]> {
    sweep
        .steps
        .iter()
        .map(|s| {
            let y = metric.value(s, Side::Left, track).unwrap_or(f64::NAN);
            [input(sweep.motion, s.input), y]
        })
        .collect()
}

/// A series' runs of finite points: what a line is drawn through, a gap (a metric undefined at
/// a step, NaN) breaking it. A line never gets a NaN point (egui's positions must be numbers).
pub(crate) fn finite_runs(points: &[[f64; 2]]) -> Vec<Vec<[f64; 2]>> {
    points
        .split(|p| !(p[0].is_finite() && p[1].is_finite()))
        .filter(|run| !run.is_empty())
        .map(<[[f64; 2]]>::to_vec)
        .collect()
}

/// The value of a series at `x` by linear interpolation (NaN outside it or across a gap).
pub(crate) fn value_at(points: &[[f64; 2]], x: f64) -> f64 {
    points
        .windows(2)
        .find(|w| (w[0][0] - x) * (w[1][0] - x) <= 0.0 && w[0][0] != w[1][0])
        .map_or(f64::NAN, |w| {
            let t = (x - w[0][0]) / (w[1][0] - w[0][0]);
            w[0][1] + t * (w[1][1] - w[0][1])
        })
}

/// The motion's input as people read it.
pub(crate) fn input_name(motion: Motion) -> String {
    axis_name(motion.input_label(), motion.input_unit())
}

/// The plots chosen for a motion.
pub(crate) fn plots_of(view: &mut ViewState) -> &mut Vec<MetricId> {
    match view.ui.motion {
        MotionChoice::Bump => &mut view.ui.plots,
        MotionChoice::Roll => &mut view.ui.roll_plots,
        MotionChoice::Steer => &mut view.ui.steer_plots,
    }
}

/// The plot area: a picker and the legend, then the chosen plots in a grid.
pub(crate) fn plots_ui(
    ui: &mut egui::Ui,
    view: &mut ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
) {
    let position = view.ui.table_axle.position();
    let motion = view.ui.motion.motion();
    plots_header(ui, view, shown);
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
    let track = solved.model.static_track();
    let baseline = shown
        .baseline
        .and_then(|b| b.axle(position))
        .and_then(|a| a.sweep(motion).map(|s| (s, a.model.static_track())));
    let marker = if view.ui.motion == MotionChoice::Steer
        && position == crate::kinematics::AxlePosition::Rear
    {
        0.0
    } else {
        view.ui.pose_value
    };
    let columns = 3usize;
    let width = ((ui.available_width() - 12.0 * columns as f32) / columns as f32).max(160.0);
    // Two rows in view whatever the panel's height; the rest scroll.
    let rows = view_rows(plots_of(view).len(), columns);
    let height =
        ((ui.available_height() - 30.0 - 10.0 * rows as f32) / rows as f32).clamp(110.0, 260.0);
    // A mechanism the design lacks (rocker, bar points, drive shaft, heave spring) has no plot.
    let has = |m: MetricId| {
        current
            .design_step()
            .is_none_or(|step| !m.lacks_mechanism(step))
    };
    let plots: Vec<MetricId> = plots_of(view)
        .iter()
        .copied()
        .filter(|m| exists_in(*m, motion) && has(*m))
        .collect();
    let frame = PlotFrame {
        current,
        baseline,
        track,
        marker,
        width,
        height,
        x_name: input_name(motion),
        x_unit: motion.input_unit().symbol(),
    };
    egui::ScrollArea::vertical()
        .auto_shrink([false, false])
        .show(ui, |ui| {
            for row in plots.chunks(columns) {
                ui.horizontal(|ui| {
                    for &metric in row {
                        metric_plot(ui, &frame, metric, commands);
                    }
                });
            }
        });
}

/// The bar above the plots: the plot chooser, what they show, the legend.
fn plots_header(ui: &mut egui::Ui, view: &mut ViewState, shown: &Shown<'_>) {
    let position = view.ui.table_axle.position();
    let motion = view.ui.motion.motion();
    ui.horizontal(|ui| {
        ui.menu_button("Choose plots…", |ui| {
            egui::ScrollArea::vertical()
                .max_height(400.0)
                .show(ui, |ui| {
                    let chosen = plots_of(view);
                    for metric in MetricId::plottable_in(motion) {
                        let mut on = chosen.contains(&metric);
                        let name = axis_name(metric.label(), metric.unit());
                        if ui.checkbox(&mut on, name).changed() {
                            if on {
                                chosen.push(metric);
                            } else {
                                chosen.retain(|p| *p != metric);
                            }
                        }
                    }
                });
        });
        ui.label(format!(
            "{} axle, left wheel, against {} (right-click a plot to export it)",
            position.name(),
            input_name(motion).to_lowercase()
        ));
        ui.separator();
        let mut items = vec![(auto_colour(0), Stroke::Solid, "current")];
        if shown.baseline.is_some() {
            items.push((auto_colour(1), Stroke::Dashed, "baseline"));
        }
        items.push((egui::Color32::GRAY, Stroke::Solid, "pose"));
        items.push((LOCK_COLOUR, Stroke::Dashed, "locks"));
        legend_row(ui, &items);
    });
}

/// What every plot of the grid shares: the sweeps, the pose marker, the size, the x axis.
struct PlotFrame<'a> {
    current: &'a Sweep,
    baseline: Option<(&'a Sweep, f64)>,
    track: f64,
    marker: f64,
    width: f32,
    height: f32,
    x_name: String,
    x_unit: &'static str,
}

/// One metric's plot: its title, the current and baseline curves, the points beyond its
/// window, the pose and lock markers, and its context menu.
fn metric_plot(
    ui: &mut egui::Ui,
    frame: &PlotFrame<'_>,
    metric: MetricId,
    commands: &mut Vec<Command>,
) {
    let x_unit = frame.x_unit;
    let raw_now = series(frame.current, metric, frame.track);
    let raw_before = frame.baseline.map(|(b, t)| series(b, metric, t));
    // A metric that runs to infinity is drawn inside its window, each
    // clipped point marked on the edge; the hover reads the true values.
    let (now, beyond) = clipped_to_window(metric, &raw_now);
    let before = raw_before.as_ref().map(|b| clipped_to_window(metric, b).0);
    let unit = metric.unit().symbol();
    let hover = |x: f64| {
        let mut text = format!(
            "{x:.1} {x_unit}\ncurrent {:.4} {unit}",
            value_at(&raw_now, x)
        );
        if let Some(b) = &raw_before {
            text.push_str(&format!("\nbaseline {:.4} {unit}", value_at(b, x)));
        }
        text
    };
    let title = match metric.plot_window_mm() {
        Some(half) if !beyond.is_empty() => format!(
            "{} (drawn within {} m)",
            axis_name(metric.label(), metric.unit()),
            crate::units::mm_to_m(half)
        ),
        _ => axis_name(metric.label(), metric.unit()),
    };
    // Titled above, the unit on the axis: a long name never runs into the
    // next plot or off the axis.
    ui.vertical(|ui| {
        ui.add_sized(
            [frame.width, 14.0],
            egui::Label::new(egui::RichText::new(title).strong()),
        );
        let span = min_span(metric.unit(), &now);
        with_min_y_span(
            with_axes(Plot::new(("plot", metric.column())), true),
            &now,
            span,
        )
        .width(frame.width)
        .height(frame.height)
        .x_axis_label(frame.x_name.as_str())
        .y_axis_label(if unit.is_empty() { "ratio" } else { unit })
        .label_formatter(move |position| {
            let x = match position {
                egui_plot::HoverPosition::NearDataPoint { position, .. }
                | egui_plot::HoverPosition::Elsewhere { position } => position.x,
            };
            Some(hover(x))
        })
        .allow_scroll(false)
        .show(ui, |plot| {
            draw_curves(plot, frame, &now, before.as_deref(), &beyond)
        })
        .response
        .context_menu(|ui| {
            if ui.button("Export plot as SVG…").clicked() {
                commands.push(Command::ExportPlotDialog(metric));
                ui.close();
            }
        });
    });
}

/// A plot's lines: the current curve and the baseline by finite runs, the points clipped to
/// the window on its edges, the pose and each lock.
fn draw_curves(
    plot: &mut egui_plot::PlotUi<'_>,
    frame: &PlotFrame<'_>,
    now: &[[f64; 2]],
    before: Option<&[[f64; 2]]>,
    beyond: &[[f64; 2]],
) {
    for run in finite_runs(now) {
        plot.line(
            Line::new("current", PlotPoints::from(run))
                .color(auto_colour(0))
                .width(2.0),
        );
    }
    for run in before.map(finite_runs).unwrap_or_default() {
        plot.line(
            Line::new("baseline", PlotPoints::from(run))
                .color(auto_colour(1))
                .style(LineStyle::dashed_loose())
                .width(1.5),
        );
    }
    for (shape, sign) in [(MarkerShape::Up, 1.0), (MarkerShape::Down, -1.0)] {
        let edge: Vec<[f64; 2]> = beyond
            .iter()
            .filter(|p| p[1] * sign > 0.0)
            .copied()
            .collect();
        if !edge.is_empty() {
            plot.points(
                Points::new("beyond the window", edge)
                    .shape(shape)
                    .radius(3.5)
                    .color(auto_colour(0)),
            );
        }
    }
    plot.vline(VLine::new("pose", frame.marker).color(egui::Color32::GRAY));
    for f in &frame.current.failures {
        plot.vline(
            VLine::new("locks", input(frame.current.motion, f.failed_at))
                .color(LOCK_COLOUR)
                .style(LineStyle::dashed_dense()),
        );
    }
}

/// How many rows of plots share the visible height: two, or fewer when there are fewer.
fn view_rows(plots: usize, columns: usize) -> usize {
    plots.div_ceil(columns).clamp(1, 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hover_values_interpolate_and_break_at_gaps() {
        assert_eq!(
            finite_runs(&[
                [0.0, 1.0],
                [1.0, f64::NAN],
                [2.0, 2.0],
                [3.0, 4.0],
                [4.0, f64::INFINITY]
            ]),
            vec![vec![[0.0, 1.0]], vec![[2.0, 2.0], [3.0, 4.0]]]
        );
        let points = [[0.0, 1.0], [10.0, 3.0], [20.0, f64::NAN]];
        assert!((value_at(&points, 5.0) - 2.0).abs() < 1e-12);
        assert!(value_at(&points, 15.0).is_nan());
        assert!(value_at(&points, 30.0).is_nan());
    }
}
