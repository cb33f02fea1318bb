//! The design-position values of every metric, grouped as engineers read them, with the change
//! from the baseline when one is set.

use eframe::egui;

use super::{Shown, ViewState};
use crate::kinematics::Side;
use crate::metric::{Group, MetricId};

/// The readout panel.
pub(crate) fn readout_ui(ui: &mut egui::Ui, view: &ViewState, shown: &Shown<'_>) {
    let position = view.ui.table_axle.position();
    ui.heading(format!("{} axle at design position", position.name()));
    let Some(current) = shown
        .analysis
        .axle(position)
        .and_then(|a| a.bump.design_step())
    else {
        ui.label("— no solution (see the status line)");
        return;
    };
    let baseline = shown
        .baseline
        .and_then(|b| b.axle(position))
        .and_then(|a| a.bump.design_step());
    let value = |id: MetricId, step: &crate::kinematics::SweepStep| id.value(step, Side::Left, 0.0);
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
                                ui.label(id.label()).on_hover_text(id.column());
                                let now = value(id, current);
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
                                match (baseline.map(|b| value(id, b)), now) {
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
