//! The 3D view: the scene drawn by the shared renderer into a texture of its own (own depth
//! and format, so it never depends on how egui's pass is set up) shown as an egui image;
//! picking and dragging hardpoints; orbit (drag on empty space), pan (right or middle drag),
//! zoom (scroll). Hold X, Y or Z while dragging a point to move it along that axis only.

use eframe::egui;
use glam::{DVec3, Vec2, Vec3};

use super::{AxlesShown, Command, DragState, Shown, ViewState};
use crate::kinematics::{AxlePosition, Design, Side};
use crate::render::picking::{drag_along_axis, drag_in_view_plane, pick_nearest};
use crate::render::{BushingMark, Camera, PointRef, PosedAxle, Scene, SceneOptions};
use crate::units::Unit;

/// Draws a scene into a texture the UI can show: the app's GPU resources.
pub trait ViewPainter {
    /// Draws `scene` seen by `camera` at `width` × `height` pixels; the texture to show.
    fn paint(&mut self, scene: &Scene, camera: &Camera, width: u32, height: u32)
    -> egui::TextureId;
}

/// The axles shown, each posed: the current solution, or where an axle cannot be solved,
/// nothing for it (the status line says why; the table keeps the edit).
pub(crate) fn scene_of(view: &ViewState, shown: &Shown<'_>) -> Scene {
    let positions: &[AxlePosition] = match view.ui.shown {
        AxlesShown::Front => &[AxlePosition::Front],
        AxlesShown::Rear => &[AxlePosition::Rear],
        AxlesShown::Both => &[AxlePosition::Front, AxlePosition::Rear],
    };
    let posed: Vec<PosedAxle<'_>> = positions
        .iter()
        .filter_map(|p| shown.analysis.axle(*p))
        .filter_map(|a| {
            a.pose.as_ref().ok().map(|step| PosedAxle {
                model: &a.model,
                step: *step,
                deflected: shown
                    .kc_pose
                    .filter(|(position, _)| *position == a.model.position())
                    .map(|(_, corners)| corners),
            })
        })
        .collect();
    Scene::build(
        &posed,
        &SceneOptions {
            bushings: if view.ui.kc_window {
                positions
                    .iter()
                    .filter_map(|p| shown.design.axle(*p))
                    .flat_map(crate::compliance::bushing_marks)
                    .map(|(at, axis)| BushingMark { at, axis })
                    .collect()
            } else {
                Vec::new()
            },
            construction: view.ui.construction(),
            selected: view.selected,
            hovered: view.hovered,
            labels: view.ui.labels,
            hide_wheels: view.ui.hide_wheels,
            flagged: flagged_points(shown),
        },
    )
}

/// The points of the first constraint that cannot be met, on the side that failed.
fn flagged_points(shown: &Shown<'_>) -> [Option<PointRef>; 2] {
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let Some(axle) = shown.analysis.axle(position) else {
            continue;
        };
        let Some(failure) = axle.sweeps().find_map(|s| s.failures.first()) else {
            continue;
        };
        let points = failure.error.constraint().map_or(&[][..], |c| c.points());
        let flag = |i: usize| {
            points.get(i).map(|&point| PointRef {
                axle: position,
                side: failure.side,
                point,
            })
        };
        return [flag(0), flag(1)];
    }
    [None, None]
}

/// The design coordinate (m, vehicle frame) of a point as the table shows it.
pub(crate) fn design_point(design: &Design, id: PointRef) -> Option<DVec3> {
    let axle = design.axle(id.axle)?;
    match id.side {
        Side::Left => axle.hardpoints.get(id.point),
        Side::Right => axle.right_hardpoints().get(id.point),
    }
}

/// Rounds each coordinate to the snap step (mm), if any.
fn snapped(point: DVec3, snap_mm: f64) -> DVec3 {
    if snap_mm <= 0.0 {
        return point;
    }
    let round = |m: f64| Unit::Mm.to_si((Unit::Mm.from_si(m) / snap_mm).round() * snap_mm);
    DVec3::new(round(point.x), round(point.y), round(point.z))
}

/// The view panel.
pub(crate) fn viewport_ui(
    ui: &mut egui::Ui,
    view: &mut ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
    painter: Option<&mut dyn ViewPainter>,
) {
    let rect = ui.available_rect_before_wrap();
    let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, "3D view"));
    let size = Vec2::new(rect.width().max(1.0), rect.height().max(1.0));
    let to_local = |p: egui::Pos2| Vec2::new(p.x - rect.min.x, p.y - rect.min.y);
    let scene = scene_of(view, shown);
    let points: Vec<Vec3> = scene.pickable.iter().map(|p| p.position).collect();

    // Hover and picking.
    view.hovered = response
        .hover_pos()
        .and_then(|p| pick_nearest(&view.camera, size, to_local(p), &points, 10.0))
        .map(|i| scene.pickable[i].id);
    if response.drag_started_by(egui::PointerButton::Primary) {
        let start = response.interact_pointer_pos().map(to_local);
        let picked = start.and_then(|p| pick_nearest(&view.camera, size, p, &points, 10.0));
        if let Some(i) = picked {
            let id = scene.pickable[i].id;
            view.selected = Some(id);
            if let Some(start_design) = design_point(shown.design, id) {
                view.drag = Some(DragState {
                    point: id,
                    start_world: scene.pickable[i].position,
                    start_design,
                });
            }
        }
    }
    if response.clicked() {
        let picked = response
            .interact_pointer_pos()
            .and_then(|p| pick_nearest(&view.camera, size, to_local(p), &points, 10.0));
        view.selected = picked.map(|i| scene.pickable[i].id);
    }
    let axis = ui.input(|i| {
        if i.key_down(egui::Key::X) {
            Some(Vec3::X)
        } else if i.key_down(egui::Key::Y) {
            Some(Vec3::Y)
        } else if i.key_down(egui::Key::Z) {
            Some(Vec3::Z)
        } else {
            None
        }
    });
    if response.dragged_by(egui::PointerButton::Primary) {
        match (view.drag, response.interact_pointer_pos()) {
            (Some(drag), Some(pointer)) => {
                let cursor = to_local(pointer);
                let world = match axis {
                    Some(axis) => {
                        drag_along_axis(&view.camera, size, cursor, drag.start_world, axis)
                    }
                    None => drag_in_view_plane(&view.camera, size, cursor, drag.start_world),
                };
                if let Some(world) = world {
                    let delta = (world - drag.start_world).as_dvec3();
                    let moved = snapped(drag.start_design + delta, view.ui.snap_mm);
                    commands.push(Command::MovePoint {
                        point: drag.point,
                        to: moved,
                    });
                }
            }
            (None, _) => {
                let d = response.drag_delta();
                view.camera.orbit(Vec2::new(d.x, d.y));
            }
            _ => {}
        }
    }
    if response.drag_stopped() {
        view.drag = None;
    }
    if response.dragged_by(egui::PointerButton::Secondary)
        || response.dragged_by(egui::PointerButton::Middle)
    {
        let d = response.drag_delta();
        view.camera.pan(Vec2::new(d.x, d.y), size);
    }
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            view.camera.zoom((scroll * 0.002).exp());
        }
    }

    // Drawing: the texture, or a note where there is no GPU.
    let pixels_per_point = ui.ctx().pixels_per_point();
    match painter {
        Some(painter) => {
            let id = painter.paint(
                &scene,
                &view.camera,
                (rect.width() * pixels_per_point) as u32,
                (rect.height() * pixels_per_point) as u32,
            );
            ui.painter().image(
                id,
                rect,
                egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
                egui::Color32::WHITE,
            );
        }
        None => {
            ui.painter().rect_filled(rect, 0.0, egui::Color32::WHITE);
            ui.painter().text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "3D view needs wgpu",
                egui::FontId::proportional(16.0),
                egui::Color32::GRAY,
            );
        }
    }
    if view.ui.labels {
        for label in &scene.labels {
            if let Some((p, _)) = view.camera.project(label.position, size) {
                ui.painter().text(
                    rect.min + egui::vec2(p.x + 6.0, p.y - 6.0),
                    egui::Align2::LEFT_BOTTOM,
                    &label.text,
                    egui::FontId::monospace(10.0),
                    egui::Color32::from_gray(30),
                );
            }
        }
    }
    // The Gradients window's arrow: the way the chosen metric increases, its length to scale
    // (fitted to 150 mm when the metric was chosen; kept between 10 and 600 mm).
    if let Some((id, direction, rate)) = super::gradients_ui::arrow(view, shown)
        && let Some(start) = scene
            .pickable
            .iter()
            .find(|p| p.id == id)
            .map(|p| p.position)
    {
        if view.ui.gradient_arrow_scale <= 0.0 || !view.ui.gradient_arrow_scale.is_finite() {
            view.ui.gradient_arrow_scale = 0.15 / rate;
        }
        let length = (rate * view.ui.gradient_arrow_scale).clamp(0.01, 0.6);
        let tip = start + (direction * length).as_vec3();
        if let (Some((a, _)), Some((b, _))) = (
            view.camera.project(start, size),
            view.camera.project(tip, size),
        ) {
            let origin = rect.min + egui::vec2(a.x, a.y);
            let end = rect.min + egui::vec2(b.x, b.y);
            let colour = egui::Color32::from_rgb(200, 90, 0);
            ui.painter()
                .arrow(origin, end - origin, egui::Stroke::new(3.0, colour));
            if let Some(metric) = super::gradients_ui::arrow_metric(view) {
                ui.painter().text(
                    end + egui::vec2(6.0, 0.0),
                    egui::Align2::LEFT_CENTER,
                    format!(
                        "+{}: {rate:.3e} {} per mm",
                        metric.label(),
                        metric.unit().symbol()
                    ),
                    egui::FontId::proportional(12.0),
                    colour,
                );
            }
        }
    }
    // The selected point's coordinates, live while it moves.
    if let Some(id) = view.selected
        && let Some(p) = design_point(shown.design, id)
    {
        let side = match id.side {
            Side::Left => "left",
            Side::Right => "right",
        };
        let text = format!(
            "{} {} {}: x {:.1}  y {:.1}  z {:.1} mm{}",
            id.axle.name(),
            side,
            id.point.name(),
            Unit::Mm.from_si(p.x),
            Unit::Mm.from_si(p.y),
            Unit::Mm.from_si(p.z),
            match axis {
                Some(a) if a == Vec3::X => "  (along X)",
                Some(a) if a == Vec3::Y => "  (along Y)",
                Some(_) => "  (along Z)",
                None => "",
            }
        );
        ui.painter().text(
            rect.min + egui::vec2(8.0, 8.0),
            egui::Align2::LEFT_TOP,
            text,
            egui::FontId::monospace(13.0),
            egui::Color32::from_gray(20),
        );
    }
    ui.painter().text(
        rect.left_bottom() + egui::vec2(8.0, -8.0),
        egui::Align2::LEFT_BOTTOM,
        "drag a point to move it (hold X/Y/Z for one axis) · drag empty space to orbit · right-drag to pan · scroll to zoom",
        egui::FontId::proportional(11.0),
        egui::Color32::from_gray(110),
    );
}
