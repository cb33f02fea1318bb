//! The K&C window: the chosen rig test of the table's axle, toe, camber and a chosen reading
//! against load, the all-rigid curve dashed beside the compliant one and the baseline's
//! dotted; the gradient table with the all-rigid value and the change from the baseline; the
//! axle's bushing rates, editable (one undo step per edit). Everything follows the design
//! live: the figures are recomputed once per design revision while the window is open.

use eframe::egui;
use egui_plot::{Line, LineStyle, Plot, PlotPoints};

use super::plot_axes::{Stroke, auto_colour, legend_row, with_axes, with_min_y_span};

use super::state::KcTestChoice;
use super::{Command, Shown, ViewState};
use crate::compliance::{KcGradient, KcReading, KcSweep, KcTest};
use crate::kinematics::{AxlePosition, BushingRate, BushingSpec};

/// What the window shows for one axle and test.
#[derive(Clone, Debug)]
pub struct KcFigures {
    pub position: AxlePosition,
    pub test: KcTest,
    pub compliant: KcSweep,
    pub rigid: KcSweep,
    pub gradients: Vec<KcGradient>,
    /// With a flexible subframe: the same test and gradients with the subframe rigid.
    pub rigid_subframe: Option<(KcSweep, Vec<KcGradient>)>,
}

/// A reading against the load, in edge units (a step without the reading is left out).
fn series(sweep: &KcSweep, reading: KcReading) -> Vec<[f64; 2]> {
    let unit = sweep.test.unit();
    sweep
        .steps
        .iter()
        .filter_map(|s| Some([unit.from_si(s.load), reading.value(s)?]))
        .collect()
}

/// The window, when View ▸ K&C rig is on.
pub fn kc_ui(
    ctx: &egui::Context,
    view: &mut ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
) {
    let mut open = view.ui.kc_window;
    egui::Window::new("K&C rig")
        .open(&mut open)
        .default_width(720.0)
        .show(ctx, |ui| {
            ui.horizontal(|ui| {
                egui::ComboBox::from_label("test")
                    .selected_text(view.ui.kc_test.test().name())
                    .show_ui(ui, |ui| {
                        for t in KcTestChoice::ALL {
                            ui.selectable_value(&mut view.ui.kc_test, t, t.test().name());
                        }
                    });
                ui.label(format!(
                    "{} axle, left wheel (choose the axle above the table)",
                    view.ui.table_axle.position().name()
                ));
            });
            let figures = match shown.kc {
                Some(Ok(f)) => f,
                Some(Err(e)) => {
                    ui.label(format!("— {e}"));
                    return;
                }
                None => return,
            };
            let baseline = shown.baseline_kc.filter(|b| b.test == figures.test);
            let width = (ui.available_width() / 3.0 - 8.0).max(150.0);
            ui.horizontal(|ui| {
                let mut items = vec![
                    (auto_colour(0), Stroke::Solid, compliant_label(figures)),
                    (auto_colour(1), Stroke::Dashed, "all-rigid"),
                ];
                if figures.rigid_subframe.is_some() {
                    items.push((auto_colour(3), Stroke::Dashed, "rigid subframe"));
                }
                if baseline.is_some() {
                    items.push((auto_colour(2), Stroke::Dotted, "baseline"));
                }
                legend_row(ui, &items);
            });
            reading_plots(ui, view, figures, baseline, width);
            load_controls(ui, view, figures);
            for f in figures
                .compliant
                .failures
                .iter()
                .chain(&figures.rigid.failures)
            {
                ui.colored_label(
                    egui::Color32::from_rgb(190, 30, 30),
                    format!("stops short: {f}"),
                );
            }
            ui.separator();
            gradients_ui(
                ui,
                figures,
                shown.baseline_kc.map(|b| b.gradients.as_slice()),
            );
            ui.separator();
            bushings_ui(ui, view, shown, commands);
        });
    view.ui.kc_window = open;
}

/// The toe, camber and chosen third reading against the test's load: compliant, all-rigid,
/// rigid subframe and baseline.
fn reading_plots(
    ui: &mut egui::Ui,
    view: &ViewState,
    figures: &KcFigures,
    baseline: Option<&KcFigures>,
    width: f32,
) {
    ui.horizontal(|ui| {
        // In roll the camber is read against the road, as K&C rigs quote it (the
        // camber to the body stays a choice for the third plot).
        let camber = if figures.test == KcTest::Roll {
            KcReading::CamberToRoad
        } else {
            KcReading::Camber
        };
        // The third plot: the reading chosen (an index into the registry), or the
        // wheel centre's dy where this test lacks it.
        let third = KcReading::ALL
            .get(view.ui.kc_reading)
            .copied()
            .filter(|r| r.in_test(figures.test) && *r != KcReading::Toe)
            .unwrap_or(KcReading::WheelCenterDy);
        for reading in [KcReading::Toe, camber, third] {
            let name = format!(
                "{} ({})",
                super::plot_axes::capitalised(reading.label()),
                reading.unit().symbol()
            );
            // Readings in deg, mm or N: a span under a thousandth is rounding.
            let compliant = series(&figures.compliant, reading);
            with_min_y_span(
                with_axes(Plot::new(("kc", reading.key())), true),
                &compliant,
                1e-3,
            )
            .width(width)
            .height(170.0)
            .x_axis_label(figures.test.load_label())
            .y_axis_label(name)
            .allow_scroll(false)
            .show(ui, |plot| {
                plot.line(
                    Line::new(
                        compliant_label(figures),
                        PlotPoints::from(compliant.clone()),
                    )
                    .color(auto_colour(0))
                    .width(2.0),
                );
                if let Some((sweep, _)) = &figures.rigid_subframe {
                    plot.line(
                        Line::new("rigid subframe", PlotPoints::from(series(sweep, reading)))
                            .color(auto_colour(3))
                            .style(LineStyle::dashed_dense()),
                    );
                }
                plot.line(
                    Line::new(
                        "all-rigid",
                        PlotPoints::from(series(&figures.rigid, reading)),
                    )
                    .color(auto_colour(1))
                    .style(LineStyle::dashed_loose()),
                );
                if let Some(b) = baseline {
                    plot.line(
                        Line::new("baseline", PlotPoints::from(series(&b.compliant, reading)))
                            .color(auto_colour(2))
                            .style(LineStyle::dotted_dense()),
                    );
                }
            });
        }
    });
}

/// The deflected view's load and exaggeration, and the third plot's reading.
fn load_controls(ui: &mut egui::Ui, view: &mut ViewState, figures: &KcFigures) {
    ui.horizontal(|ui| {
        ui.checkbox(&mut view.ui.kc_pose_shown, "show deflected in the view");
        let unit = figures.test.unit();
        let half = unit.from_si(figures.test.default_range().to);
        let mut load = view.ui.kc_load.clamp(-1.0, 1.0) * half;
        if ui
            .add(
                egui::Slider::new(&mut load, -half..=half)
                    .suffix(format!(" {}", unit.symbol()))
                    .text("at load"),
            )
            .changed()
        {
            view.ui.kc_load = load / half;
        }
        for k in [1.0, 10.0, 50.0] {
            ui.selectable_value(&mut view.ui.kc_exaggeration, k, format!("×{k}"));
        }
    });
    ui.horizontal(|ui| {
        ui.label("third plot:");
        for (k, reading) in KcReading::ALL.iter().enumerate().skip(1) {
            if reading.in_test(figures.test) {
                ui.selectable_value(&mut view.ui.kc_reading, k, reading.label());
            }
        }
    });
}

/// The solid curve's name: the axle as it is.
fn compliant_label(figures: &KcFigures) -> &'static str {
    if figures.rigid_subframe.is_some() {
        "flexible subframe"
    } else {
        "with bushings"
    }
}

/// The gradient table: compliant, the rigid subframe's (with a flexible one), all-rigid, and
/// the change from the baseline.
fn gradients_ui(ui: &mut egui::Ui, figures: &KcFigures, baseline: Option<&[KcGradient]>) {
    let show = |v: Option<f64>| v.map_or("∞".to_owned(), |v| crate::units::shown(v, 4));
    let rigid_subframe = figures.rigid_subframe.as_ref().map(|(_, g)| g.as_slice());
    egui::Grid::new("kc gradients")
        .striped(true)
        .num_columns(5)
        .show(ui, |ui| {
            ui.strong("gradient (slope at zero load)");
            ui.strong(compliant_label(figures));
            if rigid_subframe.is_some() {
                ui.strong("rigid subframe");
            }
            ui.strong("all-rigid");
            ui.strong("Δ baseline");
            ui.end_row();
            for (i, g) in figures.gradients.iter().enumerate() {
                ui.label(format!(
                    "{} ({})",
                    g.figure.label(),
                    g.figure.unit().symbol()
                ));
                ui.monospace(show(g.compliant));
                if let Some(r) = rigid_subframe {
                    ui.monospace(show(r.get(i).and_then(|r| r.compliant)));
                }
                ui.monospace(show(g.kinematic));
                let then = baseline
                    .and_then(|b| b.iter().find(|o| o.figure == g.figure))
                    .and_then(|o| o.compliant);
                match (g.compliant, then) {
                    (Some(now), Some(then)) if (now - then).abs() > 1e-9 => {
                        ui.monospace(format!("Δ {}", crate::units::shown_signed(now - then, 4)));
                    }
                    _ => {
                        ui.label("");
                    }
                }
                ui.end_row();
            }
        });
}

/// The table axle's bushings, their rates editable (N/mm, N·m/deg).
fn bushings_ui(
    ui: &mut egui::Ui,
    view: &ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
) {
    let position = view.ui.table_axle.position();
    let Some(axle) = shown.design.axle(position) else {
        return;
    };
    if axle.compliance.bushings.is_empty() {
        ui.label(
            "This axle has no bushings: every joint is ideal (add [axle.bushings.POINT] tables).",
        );
        return;
    }
    egui::Grid::new("kc bushings")
        .striped(true)
        .num_columns(5)
        .show(ui, |ui| {
            ui.strong("bushing");
            for (axisymmetric, orthotropic) in BushingRate::COLUMNS {
                let (a, o) = (axisymmetric.name(), orthotropic.name());
                ui.strong(format!("{a} / {o} {}", axisymmetric.unit().symbol()));
            }
            ui.end_row();
            for (point, spec) in &axle.compliance.bushings {
                let label = ui.label(point.name()).id;
                let mut edited = spec.clone();
                let mut changed = false;
                for rate in BushingRate::shown(&spec.form) {
                    let unit = rate.unit();
                    let Some(value) = rate.get_mut(&mut edited.form) else {
                        continue;
                    };
                    changed |= super::subframe_ui::positive_edit(ui, value, unit, label);
                }
                if changed {
                    commands.push(Command::SetBushing {
                        axle: position,
                        point: *point,
                        spec: Box::new(edited as BushingSpec),
                    });
                }
                ui.end_row();
            }
        });
}
