//! The hardpoint table: name, body or knuckle, x, y, z in mm, editable, for one axle.

use eframe::egui;

use crate::app::{AxleChoice, HardpointApp};
use crate::io::hardpoint_csv::MAX_COORDINATE_MM;
use crate::kinematics::{Side, Topology};
use crate::render::PointId;
use crate::units::{m_to_mm, mm_to_m};

/// The table of the chosen axle. Left-corner coordinates by default; with symmetric editing
/// off, a Right tab edits right-side overrides (vehicle frame, Y < 0).
pub fn table_ui(ui: &mut egui::Ui, app: &mut HardpointApp) {
    ui.horizontal(|ui| {
        ui.selectable_value(&mut app.ui.table_axle, AxleChoice::Front, "Front");
        ui.selectable_value(&mut app.ui.table_axle, AxleChoice::Rear, "Rear");
    });
    let position = app.ui.table_axle.position();
    let symmetric = app.ui.symmetric;
    let side = match app.selected {
        Some(p) if p.axle == position && !symmetric => p.side,
        _ => Side::Left,
    };
    let Some(axle) = (match position {
        crate::kinematics::AxlePosition::Front => app.design.front.as_mut(),
        crate::kinematics::AxlePosition::Rear => app.design.rear.as_mut(),
    }) else {
        ui.label(format!("The design has no {} axle.", position.name()));
        return;
    };
    ui.label(format!(
        "{} — {} corner",
        axle.topology.file_name(),
        match side {
            Side::Left => "left",
            Side::Right => "right (overrides)",
        }
    ));
    let mut select = None;
    egui::ScrollArea::vertical().show(ui, |ui| {
        egui::Grid::new("hardpoints")
            .striped(true)
            .num_columns(5)
            .show(ui, |ui| {
                for header in ["point", "on", "x_mm", "y_mm", "z_mm"] {
                    ui.strong(header);
                }
                ui.end_row();
                let names: Vec<String> = axle.hardpoints.0.keys().cloned().collect();
                for name in names {
                    let Some(&static_name) = [
                        axle.topology.required_points(),
                        axle.topology.optional_points(),
                    ]
                    .concat()
                    .iter()
                    .find(|n| **n == name) else {
                        continue;
                    };
                    let id = PointId {
                        axle: position,
                        side,
                        name: static_name,
                    };
                    let selected = app.selected == Some(id);
                    let label = ui.selectable_label(selected, &name);
                    if label.clicked() {
                        select = Some(id);
                    }
                    ui.label(if Topology::is_body_point(&name) {
                        "body"
                    } else {
                        "knuckle"
                    });
                    let mut point = match side {
                        Side::Left => axle.hardpoints.get(&name),
                        Side::Right => axle.right_hardpoints().get(&name),
                    }
                    .unwrap_or_default();
                    let mut changed = false;
                    for k in 0..3 {
                        let mut mm = m_to_mm(point[k]);
                        let response = ui
                            .add(
                                egui::DragValue::new(&mut mm)
                                    .speed(0.5)
                                    .max_decimals(3)
                                    // The same bound as design files: ±100 m.
                                    .range(-MAX_COORDINATE_MM..=MAX_COORDINATE_MM),
                            )
                            .labelled_by(label.id);
                        if response.changed() && mm.is_finite() {
                            point[k] = mm_to_m(mm);
                            changed = true;
                        }
                        if response.gained_focus() || response.drag_started() {
                            select = Some(id);
                        }
                    }
                    if changed {
                        match side {
                            Side::Left => axle.hardpoints.set(&name, point),
                            Side::Right => axle.right_overrides.set(&name, point),
                        }
                    }
                    ui.end_row();
                }
            });
    });
    if let Some(id) = select {
        app.selected = Some(id);
    }
}
