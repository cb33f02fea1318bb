//! The design-position values of every metric, grouped as engineers read them, with the change
//! from the baseline when one is set.

use eframe::egui;

use crate::app::HardpointApp;
use crate::io::sweep_csv::{metric_value, unit_of};
use crate::kinematics::SweepStep;

const GROUPS: &[(&str, &[&str])] = &[
    (
        "Wheel alignment",
        &[
            "camber_deg",
            "toe_deg",
            "half_track_change_mm",
            "wheelbase_change_mm",
        ],
    ),
    (
        "Steer axis",
        &[
            "caster_deg",
            "kpi_deg",
            "scrub_radius_mm",
            "caster_trail_mm",
            "mechanical_trail_mm",
            "kingpin_offset_mm",
        ],
    ),
    (
        "Roll and pitch geometry",
        &[
            "roll_centre_z_mm",
            "roll_centre_geometric_z_mm",
            "fvic_y_mm",
            "fvic_z_mm",
            "fvsa_mm",
            "svic_x_mm",
            "svic_z_mm",
            "svsa_mm",
            "anti_brake_pct",
            "anti_drive_pct",
        ],
    ),
    (
        "Rates and ratios",
        &[
            "camber_gain_deg_per_mm",
            "bump_steer_deg_per_mm",
            "spring_motion_ratio",
            "damper_motion_ratio",
        ],
    ),
];

/// The design-position step of a bump sweep.
fn design_step(sweep: &crate::kinematics::Sweep) -> Option<&SweepStep> {
    sweep.design_step()
}

/// The readout panel.
pub fn readout_ui(ui: &mut egui::Ui, app: &mut HardpointApp) {
    let position = app.ui.table_axle.position();
    ui.heading(format!("{} axle at design position", position.name()));
    let Some(current) = app
        .analysis
        .axle(position)
        .and_then(|a| design_step(&a.bump))
    else {
        ui.label("— no solution (see the status line)");
        return;
    };
    let baseline = app
        .baseline
        .as_ref()
        .and_then(|b| b.axle(position))
        .and_then(|a| design_step(&a.bump));
    egui::ScrollArea::vertical().show(ui, |ui| {
        for (group, names) in GROUPS {
            egui::CollapsingHeader::new(*group)
                .default_open(true)
                .show(ui, |ui| {
                    egui::Grid::new(group)
                        .num_columns(3)
                        .striped(true)
                        .show(ui, |ui| {
                            for name in *names {
                                ui.label(*name);
                                match metric_value(name, current) {
                                    Some(Ok(v)) => {
                                        ui.monospace(format_value(v, unit_of(name)));
                                    }
                                    Some(Err(reason)) => {
                                        let symbol = if reason.0.contains("infinity") {
                                            "∞"
                                        } else {
                                            "—"
                                        };
                                        ui.monospace(symbol).on_hover_text(reason.0);
                                    }
                                    None => {
                                        ui.label("");
                                    }
                                }
                                match (
                                    baseline.and_then(|b| metric_value(name, b)),
                                    metric_value(name, current),
                                ) {
                                    (Some(Ok(b)), Some(Ok(c))) if (c - b).abs() > 1e-9 => {
                                        ui.monospace(format!("Δ {:+.4}", c - b));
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

/// A value with its unit and sensible decimals.
pub fn format_value(v: f64, unit: &str) -> String {
    let decimals = match unit {
        "deg/mm" => 5,
        "deg" => 3,
        "" => 3,
        _ => 1,
    };
    format!("{v:.decimals$} {unit}")
}
