//! The Gradients window: for the selected hardpoint, how every design-position metric and
//! each plotted curve's RMS change per +1 mm of its x, y and z (from the constraint Jacobian,
//! `crate::gradients`), and which metric the view's arrow shows (it points the way that
//! increases the metric). A right-side point with symmetric editing moves its left twin
//! mirrored, so its y column is the left twin's, negated.

use eframe::egui;
use glam::DVec3;

use super::{Shown, ViewState};
use crate::gradients::PointGradients;
use crate::kinematics::Side;
use crate::metric::MetricId;
use crate::render::PointRef;

/// The arrow's metric.
pub(crate) fn arrow_metric(view: &ViewState) -> MetricId {
    view.ui.gradient_metric
}

/// The direction (vehicle frame, the point's own side) in which `metric` increases, and its
/// rate per mm, for the selected point.
pub(crate) fn arrow(view: &ViewState, shown: &Shown<'_>) -> Option<(PointRef, DVec3, f64)> {
    if !view.ui.gradient_window {
        return None;
    }
    let point = view.selected?;
    let g = shown.gradients?.as_ref().ok()?;
    if g.point != point.point || g.axle != point.axle {
        return None;
    }
    let [x, y, z] = g.of(arrow_metric(view))?;
    let y = if point.side == Side::Right { -y } else { y };
    let v = DVec3::new(x, y, z);
    let rate = v.length();
    (rate > 0.0).then(|| (point, v / rate, rate))
}

/// A rate per mm as the table shows it: four significant figures, signed.
fn rate(v: Option<f64>, flip: bool) -> String {
    match v {
        Some(0.0) => "0".into(),
        Some(v) => {
            let v = if flip { -v } else { v };
            crate::units::shown_signed(v, 4)
        }
        None => "—".into(),
    }
}

/// The window, when View ▸ Gradients is on.
pub fn gradients_ui(ctx: &egui::Context, view: &mut ViewState, shown: &Shown<'_>) {
    let mut open = view.ui.gradient_window;
    egui::Window::new("Gradients")
        .open(&mut open)
        .default_pos(egui::pos2(880.0, 60.0))
        .default_width(560.0)
        .default_height(520.0)
        .show(ctx, |ui| {
            let Some(selected) = view.selected else {
                ui.label("Select a hardpoint in the view to see which way to move it.");
                return;
            };
            let g = match shown.gradients {
                Some(Ok(g)) if g.point == selected.point && g.axle == selected.axle => g,
                Some(Err(e)) => {
                    ui.colored_label(egui::Color32::from_rgb(190, 30, 30), e.to_string());
                    return;
                }
                _ => {
                    ui.label("computing…");
                    return;
                }
            };
            let flip_y = selected.side == Side::Right;
            ui.label(format!(
                "{} {} {}: change per +1 mm of the point (left-wheel metrics; the right mirrors them){}",
                selected.axle.name(),
                selected.side.name(),
                selected.point.name(),
                if flip_y { "; y for this right-side point" } else { "" }
            ));
            summary_ui(ui, view, g, flip_y);
            ui.separator();
            egui::ScrollArea::vertical().max_height(300.0).show(ui, |ui| {
                egui::Grid::new("metric gradients").striped(true).show(ui, |ui| {
                    ui.strong("arrow");
                    ui.strong("metric");
                    ui.strong("value");
                    ui.strong("+1 mm x");
                    ui.strong("+1 mm y");
                    ui.strong("+1 mm z");
                    ui.end_row();
                    for m in &g.metrics {
                        let chosen = view.ui.gradient_metric == m.metric;
                        if ui.radio(chosen, "").on_hover_text("show this metric's arrow").clicked() {
                            view.ui.gradient_metric = m.metric;
                            view.ui.gradient_arrow_scale = 0.0;
                        }
                        ui.label(format!("{} ({})", m.metric.label(), m.metric.unit().symbol()));
                        ui.monospace(crate::units::shown(m.value, 5));
                        ui.monospace(rate(m.per_mm[0], false));
                        ui.monospace(rate(m.per_mm[1], flip_y));
                        ui.monospace(rate(m.per_mm[2], false));
                        ui.end_row();
                    }
                });
                if !g.curves.is_empty() {
                    ui.separator();
                    ui.strong("Plotted curves: RMS over the sweep");
                    egui::Grid::new("curve gradients").striped(true).show(ui, |ui| {
                        for c in &g.curves {
                            ui.label(format!("{} ({})", c.metric.label(), c.motion.name()));
                            ui.monospace(format!(
                                "RMS {} {}",
                                crate::units::shown(c.rms, 4),
                                c.metric.unit().symbol()
                            ));
                            ui.monospace(rate(c.per_mm[0], false));
                            ui.monospace(rate(c.per_mm[1], flip_y));
                            ui.monospace(rate(c.per_mm[2], false));
                            ui.end_row();
                        }
                    });
                }
            });
        });
    view.ui.gradient_window = open;
}

/// "+1 mm in z: bump steer −0.0021 deg/mm, roll centre +3.4 mm, …": the largest changes per
/// axis among the readout's metrics, largest first.
fn summary_ui(ui: &mut egui::Ui, view: &ViewState, g: &PointGradients, flip_y: bool) {
    for (axis, name) in ["x", "y", "z"].iter().enumerate() {
        // Ranked by the change relative to the metric's size: its value, or at least a
        // typical magnitude of its unit (10 mm, 1 deg, 0.01 deg/mm, 10 %, 0.1 for a ratio), so
        // unlike units compare and a far instant centre's large shifts do not crowd out the rest.
        let typical = |m: MetricId| match m.unit() {
            crate::units::Unit::Mm | crate::units::Unit::Pct => 10.0,
            crate::units::Unit::Deg => 1.0,
            crate::units::Unit::DegPerMm => 0.01,
            _ => 0.1,
        };
        let mut effects: Vec<(MetricId, f64, f64)> = g
            .metrics
            .iter()
            .filter_map(|m| {
                let v = m.per_mm[axis]?;
                let v = if flip_y && axis == 1 { -v } else { v };
                Some((m.metric, v, v / m.value.abs().max(typical(m.metric))))
            })
            .filter(|(m, ..)| {
                crate::metric::Group::ALL
                    .iter()
                    .any(|gr| gr.members().contains(m))
            })
            .collect();
        effects.sort_by(|a, b| b.2.abs().total_cmp(&a.2.abs()));
        let text: Vec<String> = effects
            .iter()
            .filter(|(_, v, _)| v.abs() > 1e-12)
            .take(4)
            .map(|(m, v, _)| {
                format!(
                    "{} {} {}",
                    m.label(),
                    crate::units::shown(*v, 4),
                    m.unit().symbol()
                )
            })
            .collect();
        ui.monospace(format!("+1 mm in {name}: {}", text.join(", ")));
    }
    let m = arrow_metric(view);
    let moves = g.of(m).is_some_and(|d| d.iter().any(|v| *v != 0.0));
    if !moves {
        ui.label(format!(
            "{} does not change with this point at the design position: no arrow.",
            m.label()
        ));
        return;
    }
    ui.label(format!(
        "The arrow in the view points the way {} increases, its length to scale (fitted to \
         150 mm when the metric is chosen: it grows and shrinks as the point moves).",
        m.label()
    ));
}
