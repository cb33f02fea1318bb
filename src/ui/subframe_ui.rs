//! The Subframe window (View ▸ Subframe): the table axle's flexible subframe, its mass, its
//! free-free and mounted modes (one picked is animated in the 3D view, at an amplitude the
//! window sets), and its members' sections and the mounts' rates, editable (one undo step per
//! edit). Computed once per change of the subframe, not per frame.

use eframe::egui;

use super::{Command, Shown, ViewState};
use crate::compliance::modes::{Mode, SubframeReport};
use crate::kinematics::{BushingRate, MemberSpec, Section, SubframeElastic};
use crate::units::Unit;

/// The window, when View ▸ Subframe is on.
pub fn subframe_ui(
    ctx: &egui::Context,
    view: &mut ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
) {
    let mut open = view.ui.subframe_window;
    let position = view.ui.table_axle.position();
    egui::Window::new("Subframe")
        .open(&mut open)
        .default_width(520.0)
        .show(ctx, |ui| {
            ui.label(format!(
                "{} axle (choose the axle above the table)",
                position.name()
            ));
            let report = match shown.subframes[position as usize] {
                Some(Ok(report)) => report,
                Some(Err(e)) => {
                    ui.colored_label(egui::Color32::from_rgb(190, 30, 30), e.to_string());
                    return;
                }
                None => {
                    ui.label(
                        "This axle's subframe is rigid or absent: give it [[subframe.members]] \
                         (a tube frame) or a stiffness_file to see its modes.",
                    );
                    return;
                }
            };
            summary_ui(ui, report);
            ui.separator();
            modes_ui(ui, view, report);
            ui.separator();
            members_ui(ui, position, shown, commands);
        });
    view.ui.subframe_window = open;
    if open && view.ui.subframe_mode.is_some() {
        // The animated mode: one cycle a second, whatever its frequency.
        view.subframe_phase =
            (ctx.input(|i| i.time) * std::f64::consts::TAU) % std::f64::consts::TAU;
        ctx.request_repaint();
    }
}

fn summary_ui(ui: &mut egui::Ui, report: &SubframeReport) {
    let c = &report.condensed;
    match (&report.frame, report.mass) {
        (Some(frame), Some(mass)) => {
            ui.label(format!(
                "A frame of {} members on {} nodes, {mass:.2} kg; condensed onto {} attachments ({} dof).",
                frame.members.len(),
                frame.nodes.len(),
                c.attachments.len(),
                c.matrix.nrows()
            ));
        }
        _ => {
            ui.label(format!(
                "An imported condensed matrix onto {} attachments (no mass, so no modes).",
                c.attachments.len()
            ));
        }
    }
}

/// The free-free and mounted modes side by side, each pickable for the view's animation.
fn modes_ui(ui: &mut egui::Ui, view: &mut ViewState, report: &SubframeReport) {
    if report.free.is_empty() {
        return;
    }
    ui.horizontal(|ui| {
        ui.label("animate in the view:");
        ui.selectable_value(&mut view.ui.subframe_mode, None, "none");
        ui.add(
            egui::Slider::new(&mut view.ui.subframe_amplitude_mm, 1.0..=100.0)
                .suffix(" mm")
                .text("largest displacement"),
        );
    });
    let mut column = |ui: &mut egui::Ui, title: &str, modes: &[Mode], mounted: bool| {
        ui.vertical(|ui| {
            ui.strong(title);
            egui::Grid::new(("subframe modes", mounted))
                .striped(true)
                .num_columns(3)
                .show(ui, |ui| {
                    ui.strong("mode");
                    ui.strong("Hz");
                    ui.strong("moves most");
                    ui.end_row();
                    for (k, mode) in modes.iter().enumerate() {
                        ui.selectable_value(
                            &mut view.ui.subframe_mode,
                            Some((mounted, k)),
                            format!("{}", k + 1),
                        );
                        ui.monospace(format!("{:.1}", mode.frequency_hz));
                        ui.label(report.largest_at(mode));
                        ui.end_row();
                    }
                });
        });
    };
    ui.horizontal_top(|ui| {
        column(
            ui,
            "free-free (6 rigid modes left out)",
            &report.free,
            false,
        );
        column(ui, "mounted, body fixed", &report.mounted, true);
    });
}

/// The members' sections (tube diameter and wall, or area and second moments) and the mounts'
/// radial and axial rates, each a drag value sending one edit.
fn members_ui(
    ui: &mut egui::Ui,
    position: crate::kinematics::AxlePosition,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
) {
    let Some(axle) = shown.design.axle(position) else {
        return;
    };
    let Some(sf) = &axle.compliance.subframe else {
        return;
    };
    if let Some(SubframeElastic::Frame(frame)) = &sf.elastic {
        egui::CollapsingHeader::new(format!("members ({})", frame.members.len()))
            .default_open(true)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .max_height(220.0)
                    .show(ui, |ui| {
                        members_grid(ui, position, &frame.members, commands)
                    });
            });
    }
    egui::CollapsingHeader::new("mounts")
        .default_open(true)
        .show(ui, |ui| {
            mounts_grid(ui, position, axle, &sf.mounts, commands)
        });
}

/// A positive number edited in `unit` (SI inside); whether it changed.
pub(super) fn positive_edit(
    ui: &mut egui::Ui,
    value: &mut f64,
    unit: Unit,
    label: egui::Id,
) -> bool {
    let mut edge = unit.from_si(*value);
    let speed = edge.abs().max(0.1) * 0.005;
    let response = ui
        .add(
            egui::DragValue::new(&mut edge)
                .speed(speed)
                .range(1e-3..=1e9)
                .max_decimals(3),
        )
        .labelled_by(label);
    let changed = response.changed() && edge.is_finite() && edge > 0.0;
    if changed {
        *value = unit.to_si(edge);
    }
    changed
}

/// Two numbers side by side, both drawn; whether either changed.
fn edit_pair(ui: &mut egui::Ui, values: [(&mut f64, Unit); 2], label: egui::Id) -> bool {
    let [(a, ua), (b, ub)] = values;
    let first = positive_edit(ui, a, ua, label);
    positive_edit(ui, b, ub, label) | first
}

/// Each member's ends and its section's two numbers, editable.
fn members_grid(
    ui: &mut egui::Ui,
    position: crate::kinematics::AxlePosition,
    members: &[MemberSpec],
    commands: &mut Vec<Command>,
) {
    egui::Grid::new("subframe members")
        .striped(true)
        .show(ui, |ui| {
            for h in ["member", "section", "", ""] {
                ui.strong(h);
            }
            ui.end_row();
            for (i, member) in members.iter().enumerate() {
                let name = format!("{} {} to {}", i + 1, member.from, member.to);
                let label = ui.label(name).id;
                let mut edited: MemberSpec = member.clone();
                let changed = match &mut edited.section {
                    Section::Tube { outer, wall } => {
                        ui.label("tube OD / wall mm");
                        edit_pair(ui, [(outer, Unit::Mm), (wall, Unit::Mm)], label)
                    }
                    Section::General { area, iy, .. } => {
                        ui.label("A mm² / I_y mm^4");
                        edit_pair(ui, [(area, Unit::Mm2), (iy, Unit::Mm4)], label)
                    }
                };
                if changed {
                    commands.push(Command::MemberSection {
                        axle: position,
                        member: i,
                        spec: Box::new(edited),
                    });
                }
                ui.end_row();
            }
        });
}

/// Each mount bushing's first two rates (radial and axial, or x and y), editable.
fn mounts_grid(
    ui: &mut egui::Ui,
    position: crate::kinematics::AxlePosition,
    axle: &crate::kinematics::AxleDesign,
    mounts: &[crate::kinematics::PointId],
    commands: &mut Vec<Command>,
) {
    egui::Grid::new("subframe mounts")
        .striped(true)
        .show(ui, |ui| {
            ui.strong("mount");
            for (axisymmetric, orthotropic) in &BushingRate::COLUMNS[..2] {
                let (a, o) = (axisymmetric.name(), orthotropic.name());
                ui.strong(format!("{a} / {o} {}", axisymmetric.unit().symbol()));
            }
            ui.end_row();
            for mount in mounts {
                let Some(spec) = axle.compliance.bushing(*mount) else {
                    continue;
                };
                let label = ui.label(mount.name()).id;
                let mut edited = spec.clone();
                let [first, second, ..] = BushingRate::shown(&spec.form);
                let mut form = edited.form;
                let (mut a, mut b) = (first.get(&form), second.get(&form));
                let changed = match (&mut a, &mut b) {
                    (Some(a), Some(b)) => {
                        edit_pair(ui, [(a, first.unit()), (b, second.unit())], label)
                    }
                    _ => false,
                };
                if changed {
                    for (rate, value) in [(first, a), (second, b)] {
                        if let (Some(slot), Some(v)) = (rate.get_mut(&mut form), value) {
                            *slot = v;
                        }
                    }
                    edited.form = form;
                    commands.push(Command::SetBushing {
                        axle: position,
                        point: *mount,
                        spec: Box::new(edited),
                    });
                }
                ui.end_row();
            }
        });
}
