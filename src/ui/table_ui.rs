//! The hardpoint table: the points grouped by part (lower arm, upper arm, steering, knuckle,
//! strut or links, spring, damper, …), each with body or knuckle and x, y, z (mm, in the header
//! only; two decimals throughout), editable, for one axle.

use eframe::egui;

use super::{AxleChoice, Command, Shown, ViewState};
use crate::kinematics::Side;
use crate::render::PointRef;
use crate::units::{MAX_COORDINATE_MM, Unit};
use crate::units::{deg_to_rad, m_to_mm};

/// The table of the chosen axle. Left-corner coordinates by default; with symmetric editing
/// off, a Right tab edits right-side overrides (vehicle frame, Y < 0).
pub(crate) fn table_ui(
    ui: &mut egui::Ui,
    view: &mut ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
) {
    ui.horizontal(|ui| {
        ui.selectable_value(&mut view.ui.table_axle, AxleChoice::Front, "Front");
        ui.selectable_value(&mut view.ui.table_axle, AxleChoice::Rear, "Rear");
    });
    let position = view.ui.table_axle.position();
    egui::CollapsingHeader::new("Set-up: turnbuckle, camber shims, pushrod")
        .default_open(false)
        .show(ui, |ui| {
            let adjusted = shown.design.axle(position).map(|a| a.setup);
            setup_ui(ui, view, position, adjusted, commands);
        });
    let side = match view.selected {
        Some(p) if p.axle == position && !view.ui.symmetric => p.side,
        _ => Side::Left,
    };
    let Some(axle) = shown.design.axle(position) else {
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
    if !axle.setup.is_none() {
        ui.label("Points as drawn; the view and the curves show the axle as set up.");
    }
    let right;
    let points = match side {
        Side::Left => &axle.hardpoints,
        Side::Right => {
            right = axle.right_hardpoints();
            &right
        }
    };
    let mut select = None;
    egui::ScrollArea::vertical().show(ui, |ui| {
        egui::Grid::new("hardpoints")
            .striped(true)
            .num_columns(5)
            .show(ui, |ui| {
                for header in ["point", "on", "x (mm)", "y (mm)", "z (mm)"] {
                    ui.strong(header);
                }
                ui.end_row();
                // The left corner's points, shown at the side's coordinates, part by part.
                let mut ids: Vec<_> = axle.hardpoints.iter().map(|(id, _)| id).collect();
                ids.sort_by_key(|id| id.part().table_order());
                let mut part = None;
                for id in ids {
                    if part != Some(id.part()) {
                        part = Some(id.part());
                        ui.label(
                            egui::RichText::new(id.part().label())
                                .italics()
                                .color(ui.visuals().weak_text_color()),
                        );
                        ui.end_row();
                    }
                    let mut point = points.get(id).unwrap_or_default();
                    let id = PointRef {
                        axle: position,
                        side,
                        point: id,
                    };
                    let label = ui.selectable_label(view.selected == Some(id), id.point.name());
                    if label.clicked() {
                        select = Some(id);
                    }
                    ui.label(axle.moves_with(id.point));
                    let (changed, focused) = coordinates_row(ui, &mut point, label.id);
                    if focused {
                        select = Some(id);
                    }
                    if changed {
                        commands.push(Command::MovePoint {
                            point: id,
                            to: point,
                        });
                    }
                    ui.end_row();
                }
            });
    });
    if let Some(id) = select {
        view.selected = Some(id);
    }
}

/// A point's x, y and z (mm), editable within the design files' ±100 m; whether any changed,
/// and whether one took the focus (or began a drag).
fn coordinates_row(ui: &mut egui::Ui, point: &mut glam::DVec3, label: egui::Id) -> (bool, bool) {
    let (mut changed, mut focused) = (false, false);
    for k in 0..3 {
        let mut mm = Unit::Mm.from_si(point[k]);
        let response = ui
            .add(
                egui::DragValue::new(&mut mm)
                    .speed(0.5)
                    .fixed_decimals(2)
                    // The same bound as design files: ±100 m.
                    .range(-MAX_COORDINATE_MM..=MAX_COORDINATE_MM),
            )
            .labelled_by(label);
        if response.changed() && mm.is_finite() {
            point[k] = Unit::Mm.to_si(mm);
            changed = true;
        }
        if response.gained_focus() || response.drag_started() {
            focused = true;
        }
    }
    (changed, focused)
}

/// The axle's adjustments, and "Set toe to …", "Set camber to …", "Set ride height to …":
/// the turnbuckle, shim and pushrod solves, one undo step each.
fn setup_ui(
    ui: &mut egui::Ui,
    view: &mut ViewState,
    position: crate::kinematics::AxlePosition,
    adjusted: Option<crate::kinematics::SetupAdjustments>,
    commands: &mut Vec<Command>,
) {
    use super::command::SetUpTarget;
    if let Some(s) = adjusted {
        ui.horizontal_wrapped(|ui| {
            ui.label(format!(
                "Now: tie rod {:+.3} mm, shims {:+.3} mm, pushrod {:+.3} mm",
                m_to_mm(s.tie_rod),
                m_to_mm(s.camber_shim),
                m_to_mm(s.pushrod)
            ));
            if !s.is_none() && ui.button("Clear").clicked() {
                commands.push(Command::SetUp {
                    axle: position,
                    target: SetUpTarget::Clear,
                });
            }
        });
    }
    ui.label("The whole axle, at its ride height; one undo step:");
    let (toe, camber, height) = &mut view.setup_targets;
    let rows = [
        (
            "static toe (deg)",
            toe,
            (0.01, 3, 10.0),
            "Set toe by the tie rod",
            SetUpTarget::Toe as fn(f64) -> SetUpTarget,
            deg_to_rad(1.0),
        ),
        (
            "static camber (deg)",
            camber,
            (0.01, 3, 10.0),
            "Set camber by shims",
            SetUpTarget::Camber,
            deg_to_rad(1.0),
        ),
        (
            "ride height (mm, + = up)",
            height,
            (0.1, 1, 100.0),
            "Set ride height by the pushrod",
            SetUpTarget::RideHeight,
            1e-3,
        ),
    ];
    for (name, value, (speed, decimals, limit), button, target, to_si) in rows {
        ui.horizontal(|ui| {
            let label = ui.label(name);
            ui.add(
                egui::DragValue::new(value)
                    .speed(speed)
                    .fixed_decimals(decimals)
                    .range(-limit..=limit),
            )
            .labelled_by(label.id);
            if ui.button(button).clicked() {
                commands.push(Command::SetUp {
                    axle: position,
                    target: target(*value * to_si),
                });
            }
        });
    }
}
