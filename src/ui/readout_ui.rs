//! The design-position values of every metric, grouped as engineers read them, with the change
//! from the baseline when one is set.

use eframe::egui;

use super::{Shown, ViewState};
use crate::kinematics::{Side, SweepStep};
use crate::metric::{Group, MetricId, Scope};

/// The readout panel.
pub(crate) fn readout_ui(ui: &mut egui::Ui, view: &ViewState, shown: &Shown<'_>) {
    let position = view.ui.table_axle.position();
    ui.heading(format!("{} axle at design position", position.name()));
    let solved = shown.analysis.axle(position);
    let Some(current) = solved.and_then(|a| a.bump.design_step()) else {
        ui.label("— no solution (see the status line)");
        return;
    };
    let baseline_axle = shown.baseline.and_then(|b| b.axle(position));
    let baseline = baseline_axle.and_then(|a| a.bump.design_step());
    // Roll rates (against the road) read the roll sweep's design step, with the axle's track.
    let track = solved.map_or(0.0, |a| a.model.static_track());
    let roll = solved.and_then(|a| a.roll.design_step());
    let baseline_roll = baseline_axle.and_then(|a| a.roll.design_step());
    let baseline_track = baseline_axle.map_or(0.0, |a| a.model.static_track());
    egui::ScrollArea::vertical().show(ui, |ui| {
        for group in Group::ALL {
            // Metrics of mechanisms the design lacks are left out, and so is a group of none.
            let members: Vec<MetricId> = group
                .members()
                .iter()
                .copied()
                .filter(|id| !id.lacks_mechanism(current))
                .collect();
            if members.is_empty() {
                continue;
            }
            egui::CollapsingHeader::new(group.title())
                .default_open(true)
                .show(ui, |ui| {
                    egui::Grid::new(group.title())
                        .num_columns(4)
                        .striped(true)
                        .show(ui, |ui| {
                            for &id in &members {
                                let rolled = id.scope() == Scope::Roll;
                                let (step, t) = if rolled {
                                    let Some(step) = roll else { continue };
                                    (step, track)
                                } else {
                                    (current, track)
                                };
                                let value = |id: MetricId, s: &SweepStep, t: f64| {
                                    id.value(s, Side::Left, t)
                                };
                                ui.label(id.label()).on_hover_text(id.column());
                                let now = value(id, step, t);
                                let unit = id.unit().symbol();
                                match now {
                                    Ok(v) => {
                                        ui.monospace(format!("{:>11}", format_number(v, unit)));
                                    }
                                    Err(reason) => {
                                        let symbol =
                                            if reason.at_infinity() { "∞" } else { "—" };
                                        ui.monospace(format!("{symbol:>11}"))
                                            .on_hover_text(reason.reason());
                                    }
                                }
                                ui.label(unit);
                                let before = if rolled {
                                    baseline_roll.map(|b| value(id, b, baseline_track))
                                } else {
                                    baseline.map(|b| value(id, b, baseline_track))
                                };
                                match (before, now) {
                                    (Some(Ok(b)), Ok(c)) if (c - b).abs() > 1e-9 => {
                                        ui.monospace(format!(
                                            "Δ {:>+10}",
                                            format_number(c - b, unit)
                                        ));
                                    }
                                    _ => {
                                        ui.label("");
                                    }
                                }
                                ui.end_row();
                            }
                        });
                });
        }
    });
}

/// A value with the decimals its unit deserves (deg/mm 5, deg and ratios 3, else 1).
pub(crate) fn format_number(v: f64, unit: &str) -> String {
    let decimals = match unit {
        "deg/mm" => 5,
        "deg" | "deg/deg" => 3,
        "" => 3,
        _ => 1,
    };
    format!("{v:.decimals$}")
}
