//! The 3D view: the scene drawn by the shared renderer into a texture of its own (own depth
//! and format, so it never depends on how egui's pass is set up) shown as an egui image;
//! picking (where the button went down) and dragging hardpoints, in the view plane, along a
//! gizmo handle or a held X, Y or Z; Shift = fine (a tenth), Ctrl = snap to the step; orbit
//! (drag on empty space), pan (right or middle drag), zoom to the cursor (scroll); the
//! standard views (keys 1, Ctrl+1, 3, 7, 5; Home fits again), the camera flying to them.

use eframe::egui;
use glam::{DVec3, Vec2, Vec3};

use super::state::{FLIGHT_SECONDS, ViewRequest};
use super::{AxlesShown, CameraFlight, Command, DragState, Shown, ViewState};
use crate::kinematics::{AxlePosition, Design, Side};
use crate::render::labels::place;
use crate::render::picking::{drag_along_axis, drag_in_view_plane, pick_nearest};
use crate::render::scene::LabelKind;
use crate::render::{
    BushingMark, Camera, PointRef, PosedAxle, Projection, ScaleBar, Scene, SceneOptions,
    StandardView, Tube,
};
use crate::units::Unit;

/// Draws a scene into a texture the UI can show: the app's GPU resources.
pub trait ViewPainter {
    /// Draws `scene` seen by `camera` at `width` × `height` pixels; the texture to show.
    fn paint(&mut self, scene: &Scene, camera: &Camera, width: u32, height: u32)
    -> egui::TextureId;
}

/// The axles as the Manoeuvre window's run moved them at its time slider, when it plays the run
/// back in the view.
fn playback_axles<'a>(
    view: &ViewState,
    shown: &Shown<'a>,
    positions: &[AxlePosition],
) -> Option<Vec<PosedAxle<'a>>> {
    if !view.playback_shown {
        return None;
    }
    let result = shown.manoeuvre?.current.as_ref()?.as_ref().ok()?;
    let playback = &result.playback;
    let at = playback.index_at(view.playback_time);
    let posed: Vec<PosedAxle<'a>> = playback
        .axles
        .iter()
        .filter(|(model, _)| positions.contains(&model.position()))
        .filter_map(|(model, steps)| {
            steps.get(at).map(|step| PosedAxle {
                model,
                step: *step,
                deflected: None,
            })
        })
        .collect();
    (!posed.is_empty()).then_some(posed)
}

/// The axles shown, each posed: the current solution, or where an axle cannot be solved,
/// nothing for it (the status line says why; the table keeps the edit).
pub(crate) fn scene_of(view: &ViewState, shown: &Shown<'_>) -> Scene {
    // A front or rear view of both axles would lay one over the other: it shows the table's.
    let end_on = matches!(
        view.ui.standard_view,
        Some(StandardView::Front | StandardView::Rear)
    );
    let table_axle = [view.ui.table_axle.position()];
    let positions: &[AxlePosition] = match view.ui.shown {
        AxlesShown::Front => &[AxlePosition::Front],
        AxlesShown::Rear => &[AxlePosition::Rear],
        AxlesShown::Both if end_on => &table_axle,
        AxlesShown::Both => &[AxlePosition::Front, AxlePosition::Rear],
    };
    let posed: Vec<PosedAxle<'_>> = match playback_axles(view, shown, positions) {
        Some(played) => played,
        None => positions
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
            .collect(),
    };
    Scene::build(
        &posed,
        &SceneOptions {
            tubes: subframe_tubes(view, shown, positions),
            bushings: positions
                .iter()
                .filter_map(|p| shown.design.axle(*p))
                .flat_map(crate::compliance::bushing_marks)
                .map(|(at, axis)| BushingMark { at, axis })
                .collect(),
            construction: view.ui.construction().in_view(view.ui.standard_view),
            selected: view.selected,
            hovered: view.hovered,
            labels: view.ui.labels,
            hide_wheels: view.ui.hide_wheels,
            outline_wheels: view.ui.outline_wheels
                || (view.ui.see_through_orthographic
                    && !view.ui.translucent_wheels
                    && matches!(view.camera.projection, Projection::Orthographic { .. })),
            translucent_wheels: view.ui.translucent_wheels,
            flagged: flagged_points(shown),
            cg: shown.design.vehicle.cg(),
            // While a point is dragged the frame rate matters more than the facets; full
            // detail again on release.
            low_detail: view.drag.is_some(),
        },
    )
}

/// The flexible subframes' members as tubes: where the K&C rig deflected them (when the view
/// shows the rig), as the Subframe window's animated mode moves them (each member in its 8
/// elements, bending), or at the design position.
fn subframe_tubes(view: &ViewState, shown: &Shown<'_>, positions: &[AxlePosition]) -> Vec<Tube> {
    let mut tubes = Vec::new();
    let tube = |(a, b, diameter): (DVec3, DVec3, f64)| Tube { a, b, diameter };
    for position in positions {
        let framed = match shown.subframes[*position as usize] {
            Some(Ok(report)) => report.frame.as_ref().map(|f| (report, f)),
            _ => None,
        };
        let Some((report, frame)) = framed else {
            // A rigid subframe (or an imported matrix): a frame through its mounts.
            if let Some(axle) = shown.design.axle(*position) {
                tubes.extend(
                    crate::compliance::frame::drawn_frame(axle)
                        .into_iter()
                        .map(tube),
                );
            }
            continue;
        };
        let deflected = shown
            .kc_pose
            .filter(|(p, _)| p == position)
            .and(shown.kc_subframe);
        let animated = view
            .ui
            .subframe_mode
            .filter(|_| view.ui.subframe_window && view.ui.table_axle.position() == *position)
            .and_then(|(mounted, k)| {
                if mounted {
                    &report.mounted
                } else {
                    &report.free
                }
                .get(k)
            });
        match (deflected, animated, &report.mesh) {
            (Some(nodes), _, _) => tubes.extend(frame.tubes_at(nodes).into_iter().map(tube)),
            (None, Some(mode), Some(mesh)) => {
                let scale =
                    Unit::Mm.to_si(view.ui.subframe_amplitude_mm) * view.subframe_phase.sin();
                let at = |i: usize| mesh.positions[i] + mode.shape[i].0 * scale;
                for (member, chain) in frame.members.iter().zip(&mesh.chains) {
                    for pair in chain.windows(2) {
                        tubes.push(tube((at(pair[0]), at(pair[1]), member.diameter)));
                    }
                }
            }
            _ => {
                let nodes: Vec<DVec3> = frame.nodes.iter().map(|n| n.at).collect();
                tubes.extend(frame.tubes_at(&nodes).into_iter().map(tube));
            }
        }
    }
    tubes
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

/// The design coordinate (m) of a point as the table shows it.
pub(crate) fn design_point(design: &Design, id: PointRef) -> Option<DVec3> {
    let axle = design.axle(id.axle)?;
    match id.side {
        Side::Left => axle.hardpoints.get(id.point),
        Side::Right => axle.right_hardpoints().get(id.point),
    }
}

/// Rounds each coordinate to a multiple of `step_mm` (none when it is not positive).
fn snapped(point: DVec3, step_mm: f64) -> DVec3 {
    if step_mm <= 0.0 || !step_mm.is_finite() {
        return point;
    }
    let round = |m: f64| Unit::Mm.to_si((Unit::Mm.from_si(m) / step_mm).round() * step_mm);
    DVec3::new(round(point.x), round(point.y), round(point.z))
}

/// Handle length and how near the pointer must be (px).
const HANDLE_PX: f32 = 64.0;
const HANDLE_REACH_PX: f32 = 7.0;

/// The gizmo's handles on screen: the point's pixel, and for each axis its unit direction in
/// pixels (none where it points at the eye).
fn gizmo_handles(camera: &Camera, size: Vec2, at: Vec3) -> Option<(Vec2, [Option<Vec2>; 3])> {
    let (origin, _) = camera.project(at, size)?;
    let reach = camera.metres_per_pixel(size.y) * 40.0;
    let handle = |axis: Vec3| {
        let (tip, _) = camera.project(at + axis * reach, size)?;
        let d = tip - origin;
        (d.length() > 8.0).then(|| d.normalize())
    };
    Some((origin, [handle(Vec3::X), handle(Vec3::Y), handle(Vec3::Z)]))
}

/// The gizmo axis whose handle is under `pixel`, if any.
fn handle_under(camera: &Camera, size: Vec2, at: Vec3, pixel: Vec2) -> Option<Vec3> {
    let (origin, handles) = gizmo_handles(camera, size, at)?;
    handles
        .iter()
        .zip([Vec3::X, Vec3::Y, Vec3::Z])
        .filter_map(|(h, axis)| {
            let d = (*h)?;
            let along = (pixel - origin).dot(d);
            let off = (pixel - origin - d * along).length();
            (along > 14.0 && along < HANDLE_PX + 6.0 && off < HANDLE_REACH_PX)
                .then_some((off, axis))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, axis)| axis)
}

/// Takes up a request for a standard view: the camera sets off toward it, fitted to the car.
fn start_flight(view: &mut ViewState, request: ViewRequest, scene: &Scene, aspect: f32) {
    let standard = match request {
        ViewRequest::Standard(v) => v,
        ViewRequest::Reset | ViewRequest::Fit => view.ui.standard_view.unwrap_or(StandardView::Iso),
    };
    view.ui.standard_view = Some(standard);
    let to = Camera::standard(standard, scene.min, scene.max, aspect);
    view.flight = Some(CameraFlight {
        from: view.camera,
        to,
        elapsed: 0.0,
    });
}

/// Keys for the standard views (when no text field has the keyboard).
fn view_keys(ctx: &egui::Context) -> Option<ViewRequest> {
    if ctx.egui_wants_keyboard_input() {
        return None;
    }
    ctx.input(|i| {
        let pressed = |key| i.key_pressed(key);
        if pressed(egui::Key::Num1) && i.modifiers.command {
            Some(ViewRequest::Standard(StandardView::Rear))
        } else if pressed(egui::Key::Num1) {
            Some(ViewRequest::Standard(StandardView::Front))
        } else if pressed(egui::Key::Num3) {
            Some(ViewRequest::Standard(StandardView::Side))
        } else if pressed(egui::Key::Num7) {
            Some(ViewRequest::Standard(StandardView::Top))
        } else if pressed(egui::Key::Num5) {
            Some(ViewRequest::Standard(StandardView::Iso))
        } else if pressed(egui::Key::Home) {
            Some(ViewRequest::Reset)
        } else {
            None
        }
    })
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
    // The layout has settled once the view is the size it was last frame (the side panels
    // take their widths in the first frames).
    let settled = view.view_rect.is_some_and(|r| r.size() == rect.size());
    view.view_rect = Some(rect);

    fly_camera(ui, view, shown, &scene, (size, settled));

    // Hover and picking: a drag picks where the button went down, not where the drag is
    // recognised (a quick drag moves the point, never the camera).
    view.hovered = response
        .hover_pos()
        .and_then(|p| pick_nearest(&view.camera, size, to_local(p), &points, 10.0))
        .map(|i| scene.pickable[i].id);
    let selected_at = view
        .selected
        .and_then(|id| scene.pickable.iter().find(|p| p.id == id))
        .map(|p| (p.id, p.position));
    if response.drag_started_by(egui::PointerButton::Primary) {
        let interact = response.interact_pointer_pos();
        start_drag(
            ui,
            view,
            shown,
            &scene,
            (to_local, size),
            (selected_at, interact),
        );
    }
    if response.clicked() {
        let picked = response
            .interact_pointer_pos()
            .and_then(|p| pick_nearest(&view.camera, size, to_local(p), &points, 10.0));
        view.selected = picked.map(|i| scene.pickable[i].id);
    }
    let held_axis = held_axis(ui);
    let (shift, ctrl) = ui.input(|i| (i.modifiers.shift, i.modifiers.command));
    move_with_pointer(ui, view, &response, (to_local, size), commands);
    paint_scene(ui, painter, &scene, &view.camera, rect);
    let painter = ui.painter_at(rect);
    let keys = Keys {
        held_axis,
        fine: shift,
        snap: ctrl,
    };
    draw_overlays(
        &painter,
        (rect, size),
        view,
        shown,
        &scene,
        (selected_at, keys),
    );
}

/// A primary-button drag begins: on the selected point's handle (along its axis), else on the
/// point nearest where the button went down (or, failing that, where the pointer interacts);
/// the point is selected and its drag state set.
fn start_drag(
    ui: &egui::Ui,
    view: &mut ViewState,
    shown: &Shown<'_>,
    scene: &Scene,
    (to_local, size): (impl Fn(egui::Pos2) -> Vec2, Vec2),
    (selected_at, interact): (Option<(PointRef, Vec3)>, Option<egui::Pos2>),
) {
    let points: Vec<Vec3> = scene.pickable.iter().map(|p| p.position).collect();
    let press = ui
        .input(|i| i.pointer.press_origin())
        .or(interact)
        .map(to_local);
    let on_handle = press.zip(selected_at).and_then(|(p, (id, at))| {
        handle_under(&view.camera, size, at, p).map(|axis| (id, at, Some(axis)))
    });
    let picked = on_handle.or_else(|| {
        press
            .and_then(|p| pick_nearest(&view.camera, size, p, &points, 10.0))
            .map(|i| (scene.pickable[i].id, scene.pickable[i].position, None))
    });
    if let Some((id, at, axis)) = picked {
        view.selected = Some(id);
        view.flight = None;
        if let Some(start_design) = design_point(shown.design, id) {
            let held = held_axis(ui);
            let grab = press
                .and_then(|p| match axis.or(held) {
                    Some(a) => drag_along_axis(&view.camera, size, p, at, a),
                    None => drag_in_view_plane(&view.camera, size, p, at),
                })
                .unwrap_or(at);
            view.drag = Some(DragState {
                point: id,
                start_world: at,
                grab,
                start_design,
                axis,
                fine: ui.input(|i| i.modifiers.shift),
                last: start_design,
            });
        }
    }
}

/// What the pointer does to the view: a drag moves the grabbed point (or orbits the camera
/// where none is grabbed), the secondary or middle button pans, the wheel zooms at the pointer.
fn move_with_pointer(
    ui: &egui::Ui,
    view: &mut ViewState,
    response: &egui::Response,
    (to_local, size): (impl Fn(egui::Pos2) -> Vec2, Vec2),
    commands: &mut Vec<Command>,
) {
    let held_axis = held_axis(ui);
    let (shift, ctrl) = ui.input(|i| (i.modifiers.shift, i.modifiers.command));
    if response.dragged_by(egui::PointerButton::Primary) {
        match (view.drag.as_mut(), response.interact_pointer_pos()) {
            (Some(drag), Some(pointer)) => {
                if let Some(moved) = dragged_to(
                    drag,
                    &view.camera,
                    size,
                    to_local(pointer),
                    held_axis,
                    shift,
                    ctrl.then_some(view.ui.snap_mm),
                ) {
                    commands.push(Command::MovePoint {
                        point: drag.point,
                        to: moved,
                    });
                }
            }
            (None, _) => {
                let d = response.drag_delta();
                view.camera.orbit(Vec2::new(d.x, d.y));
                view.flight = None;
                view.ui.standard_view = None;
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
        view.flight = None;
    }
    if let Some(pointer) = response.hover_pos() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            view.camera
                .zoom_at((scroll * 0.002).exp(), to_local(pointer), size);
            view.flight = None;
        }
    }
}

/// The view's texture (or, without a GPU, a note saying so) in `rect`.
fn paint_scene(
    ui: &egui::Ui,
    painter: Option<&mut dyn ViewPainter>,
    scene: &Scene,
    camera: &Camera,
    rect: egui::Rect,
) {
    let pixels_per_point = ui.ctx().pixels_per_point();
    match painter {
        Some(painter) => {
            let id = painter.paint(
                scene,
                camera,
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
}

/// The camera: a standard view asked for and the flight to it; the road turned level where the
/// body leans on it.
fn fly_camera(
    ui: &egui::Ui,
    view: &mut ViewState,
    shown: &Shown<'_>,
    scene: &Scene,
    (size, settled): (Vec2, bool),
) {
    // The camera: a standard view asked for, and the flight to it.
    match view.view_request.take().or_else(|| view_keys(ui.ctx())) {
        // Nothing drawn yet (no box to fit), or the layout still moving: wait for a frame
        // that has both.
        Some(ViewRequest::Fit) if !(settled && scene.min.is_finite() && scene.max.is_finite()) => {
            view.view_request = Some(ViewRequest::Fit);
            ui.ctx().request_repaint();
        }
        Some(ViewRequest::Fit) => {
            let standard = view.ui.standard_view.unwrap_or(StandardView::Iso);
            view.camera = Camera::standard(standard, scene.min, scene.max, size.x / size.y);
        }
        Some(request) => start_flight(view, request, scene, size.x / size.y),
        None => {}
    }
    if let Some(mut flight) = view.flight {
        flight.elapsed += ui.input(|i| i.stable_dt).min(0.1);
        let t = flight.elapsed / FLIGHT_SECONDS;
        view.camera = flight.from.toward(&flight.to, t);
        view.flight = (t < 1.0).then_some(flight);
        ui.ctx().request_repaint();
    }
    // In a roll pose (or the rig's roll test drawn deflected) the road is level on screen and
    // the body leans; other poses keep the body's ground (an exaggerated lateral deflection's
    // tilt of the drawn patches is not a road).
    let kc_roll = shown.kc_pose.is_some() && view.ui.kc_test == super::state::KcTestChoice::Roll;
    let rolled = if view.playback_shown {
        true
    } else if shown.kc_pose.is_some() {
        kc_roll
    } else {
        view.ui.motion.motion() == crate::kinematics::Motion::Roll
    };
    view.camera.road_roll = if rolled { scene.road_roll() } else { 0.0 };
}

/// The keys that shape a drag this frame.
#[derive(Clone, Copy)]
struct Keys {
    held_axis: Option<Vec3>,
    fine: bool,
    snap: bool,
}

/// What the view draws over the 3D image: labels, the gizmo, the scale bar, the gradient
/// arrow, the selected point's coordinates, the standard view's name, the frame time, the hint.
fn draw_overlays(
    painter: &egui::Painter,
    (rect, size): (egui::Rect, Vec2),
    view: &mut ViewState,
    shown: &Shown<'_>,
    scene: &Scene,
    (selected_at, keys): (Option<(PointRef, Vec3)>, Keys),
) {
    let Keys {
        held_axis,
        fine: shift,
        snap: ctrl,
    } = keys;
    draw_labels(painter, rect, view, scene, size);
    if let Some((_, at)) = selected_at {
        let active = view.drag.and_then(|d| d.axis);
        draw_gizmo(painter, rect, &view.camera, size, at, active);
    }
    if let Some(bar) = view.camera.scale_bar_in(size) {
        draw_scale_bar(painter, rect, &bar);
    }
    draw_gradient_arrow(painter, rect, view, shown, scene, size);
    // The selected point's coordinates, live while it moves.
    if let Some(id) = view.selected
        && let Some(p) = design_point(shown.design, id)
    {
        let side = match id.side {
            Side::Left => "left",
            Side::Right => "right",
        };
        let axis = view.drag.and_then(|d| d.axis).or(held_axis);
        let text = format!(
            "{} {} {}: x {:.1}  y {:.1}  z {:.1} mm{}{}",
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
            },
            match (view.drag.is_some(), shift, ctrl) {
                (true, true, _) => "  fine ×0.1",
                (true, _, true) => "  snapping",
                _ => "",
            }
        );
        painter.text(
            rect.min + egui::vec2(8.0, 8.0),
            egui::Align2::LEFT_TOP,
            text,
            egui::FontId::monospace(13.0),
            egui::Color32::from_gray(20),
        );
    }
    if let Some(name) = view.ui.standard_view {
        let projection = match view.camera.projection {
            Projection::Orthographic { .. } => " (orthographic)",
            Projection::Perspective { .. } => "",
        };
        painter.text(
            rect.right_top() + egui::vec2(-8.0, 8.0),
            egui::Align2::RIGHT_TOP,
            format!("{} view{projection}", name.name()),
            egui::FontId::proportional(12.0),
            egui::Color32::from_gray(90),
        );
    }
    if let Some(stats) = shown.frame_stats {
        painter.text(
            rect.right_top() + egui::vec2(-8.0, 24.0),
            egui::Align2::RIGHT_TOP,
            format!(
                "frame {:.1} ms median ({:.0} fps), worst {:.1} ms; analysis {:.2} ms",
                stats.p50_ms,
                1000.0 / stats.p50_ms.max(1e-9),
                stats.max_ms,
                stats.solve_p50_ms
            ),
            egui::FontId::monospace(11.0),
            egui::Color32::from_rgb(20, 100, 20),
        );
    }
    painter.text(
        rect.left_bottom() + egui::vec2(8.0, -8.0),
        egui::Align2::LEFT_BOTTOM,
        "drag a point: Shift fine, Ctrl snap, X/Y/Z or a handle for one axis · drag space: orbit · right-drag: pan · scroll: zoom · 1 3 7 5 views",
        egui::FontId::proportional(11.0),
        egui::Color32::from_gray(110),
    );
}

/// Where a drag puts its point with the pointer at `cursor`: along the drag's handle or the
/// held axis, else in the view plane; a tenth of the motion in fine mode (switching it carries
/// on from where the point is, at the new gearing); rounded to 0.1 mm (0.01 mm fine) or to
/// the snap step. `None` when the point would not move.
/// The axis a held X, Y or Z key constrains a drag to.
fn held_axis(ui: &egui::Ui) -> Option<Vec3> {
    ui.input(|i| {
        if i.key_down(egui::Key::X) {
            Some(Vec3::X)
        } else if i.key_down(egui::Key::Y) {
            Some(Vec3::Y)
        } else if i.key_down(egui::Key::Z) {
            Some(Vec3::Z)
        } else {
            None
        }
    })
}

fn dragged_to(
    drag: &mut DragState,
    camera: &Camera,
    size: Vec2,
    cursor: Vec2,
    held_axis: Option<Vec3>,
    fine: bool,
    snap_mm: Option<f64>,
) -> Option<DVec3> {
    let world = match drag.axis.or(held_axis) {
        Some(axis) => drag_along_axis(camera, size, cursor, drag.start_world, axis),
        None => drag_in_view_plane(camera, size, cursor, drag.start_world),
    }?;
    if fine != drag.fine {
        drag.fine = fine;
        drag.grab = world;
        drag.start_design = drag.last;
    }
    let gearing = if drag.fine { 0.1 } else { 1.0 };
    let delta = (world - drag.grab).as_dvec3() * gearing;
    let step = snap_mm.unwrap_or(if drag.fine { 0.01 } else { 0.1 });
    let moved = snapped(drag.start_design + delta, step);
    (moved != drag.last).then(|| {
        drag.last = moved;
        moved
    })
}

/// The labels where [`place`] puts them: the selected and hovered points first, values with
/// a leader to their point (or an arrow toward it at the edge where it is off screen).
fn draw_labels(
    painter: &egui::Painter,
    rect: egui::Rect,
    view: &ViewState,
    scene: &Scene,
    size: Vec2,
) {
    let font = egui::FontId::monospace(11.0);
    let measure = |text: &str| {
        let galley = painter.layout_no_wrap(text.to_owned(), font.clone(), egui::Color32::BLACK);
        Vec2::new(galley.size().x + 4.0, galley.size().y + 2.0)
    };
    let first: Vec<PointRef> = [view.selected, view.hovered]
        .into_iter()
        .flatten()
        .collect();
    let to_screen = |p: Vec2| rect.min + egui::vec2(p.x, p.y);
    for placed in place(
        &scene.labels,
        &view.camera,
        size,
        &scene.wheels,
        &first,
        &measure,
    ) {
        let colour = match placed.label.kind {
            LabelKind::Value => egui::Color32::from_rgb(120, 10, 70),
            LabelKind::Point(_) => egui::Color32::from_gray(25),
        };
        let boxed = egui::Rect::from_min_size(
            to_screen(placed.at),
            egui::vec2(placed.size.x, placed.size.y),
        );
        painter.rect_filled(boxed, 2.0, egui::Color32::from_white_alpha(215));
        painter.text(
            boxed.min + egui::vec2(2.0, 1.0),
            egui::Align2::LEFT_TOP,
            &placed.label.text,
            font.clone(),
            colour,
        );
        let anchor = to_screen(placed.anchor);
        match placed.toward {
            Some(way) => painter.arrow(
                anchor,
                egui::vec2(way.x, way.y) * 10.0,
                egui::Stroke::new(2.0, colour),
            ),
            None => {
                painter.line_segment(
                    [anchor, boxed.clamp(anchor)],
                    egui::Stroke::new(1.0, colour),
                );
            }
        }
    }
}

/// The gizmo on the selected point: a handle per axis (X red, Y green, Z blue), the one being
/// dragged thicker.
fn draw_gizmo(
    painter: &egui::Painter,
    rect: egui::Rect,
    camera: &Camera,
    size: Vec2,
    at: Vec3,
    active: Option<Vec3>,
) {
    let Some((origin, handles)) = gizmo_handles(camera, size, at) else {
        return;
    };
    let origin = rect.min + egui::vec2(origin.x, origin.y);
    let axes = [
        (Vec3::X, "X", egui::Color32::from_rgb(210, 30, 30)),
        (Vec3::Y, "Y", egui::Color32::from_rgb(20, 150, 40)),
        (Vec3::Z, "Z", egui::Color32::from_rgb(30, 60, 220)),
    ];
    for (handle, (axis, name, colour)) in handles.iter().zip(axes) {
        let Some(d) = handle else { continue };
        let d = egui::vec2(d.x, d.y);
        let width = if active == Some(axis) { 3.5 } else { 2.0 };
        painter.arrow(
            origin + d * 14.0,
            d * (HANDLE_PX - 14.0),
            egui::Stroke::new(width, colour),
        );
        painter.text(
            origin + d * (HANDLE_PX + 8.0),
            egui::Align2::CENTER_CENTER,
            name,
            egui::FontId::proportional(11.0),
            colour,
        );
    }
}

/// A scale bar at the bottom right of an orthographic view, where [`Camera::scale_bar_in`]
/// places it in the view's rectangle.
fn draw_scale_bar(painter: &egui::Painter, rect: egui::Rect, bar: &ScaleBar) {
    let (x0, x1, y) = (
        rect.left() + bar.left,
        rect.left() + bar.right,
        rect.top() + bar.y,
    );
    let stroke = egui::Stroke::new(2.0, egui::Color32::from_gray(40));
    painter.line_segment([egui::pos2(x0, y), egui::pos2(x1, y)], stroke);
    for x in [x0, x1] {
        painter.line_segment([egui::pos2(x, y - 5.0), egui::pos2(x, y + 5.0)], stroke);
    }
    painter.text(
        egui::pos2(0.5 * (x0 + x1), y - 6.0),
        egui::Align2::CENTER_BOTTOM,
        &bar.text,
        egui::FontId::proportional(11.0),
        egui::Color32::from_gray(40),
    );
}

/// The Gradients window's arrow: the way the chosen metric increases, its length to scale
/// (fitted to 150 mm when the metric was chosen; kept between 10 and 600 mm).
fn draw_gradient_arrow(
    painter: &egui::Painter,
    rect: egui::Rect,
    view: &mut ViewState,
    shown: &Shown<'_>,
    scene: &Scene,
    size: Vec2,
) {
    let Some((id, direction, rate)) = super::gradients_ui::arrow(view, shown) else {
        return;
    };
    let Some(start) = scene
        .pickable
        .iter()
        .find(|p| p.id == id)
        .map(|p| p.position)
    else {
        return;
    };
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
        painter.arrow(origin, end - origin, egui::Stroke::new(3.0, colour));
        let metric = super::gradients_ui::arrow_metric(view);
        painter.text(
            end + egui::vec2(6.0, 0.0),
            egui::Align2::LEFT_CENTER,
            format!(
                "+{}: {} {} per mm",
                metric.label(),
                crate::units::shown(rate, 4),
                metric.unit().symbol()
            ),
            egui::FontId::proportional(12.0),
            colour,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::PointId;

    fn front_camera() -> Camera {
        // Orthographic from ahead, 1 m tall over 500 px: 2 mm a pixel.
        Camera {
            target: Vec3::ZERO,
            distance: 5.0,
            yaw: 0.0,
            pitch: 0.0,
            projection: Projection::Orthographic { height: 1.0 },
            road_roll: 0.0,
        }
    }

    fn drag() -> DragState {
        let start = DVec3::new(0.0, 0.5, 0.3);
        DragState {
            point: PointRef {
                axle: AxlePosition::Front,
                side: Side::Left,
                point: PointId::UcaOuter,
            },
            start_world: start.as_vec3(),
            grab: start.as_vec3(),
            start_design: start,
            axis: None,
            fine: false,
            last: start,
        }
    }

    #[test]
    fn fine_mode_moves_a_tenth_and_switching_it_carries_on_from_where_the_point_is() {
        let (camera, size) = (front_camera(), Vec2::new(500.0, 500.0));
        let mut d = drag();
        let (start_px, _) = camera.project(d.start_world, size).expect("visible");
        // 10 px up = 20 mm.
        let up = |px: f32| start_px + Vec2::new(0.0, -px);
        let coarse = dragged_to(&mut d, &camera, size, up(10.0), None, false, None).expect("moves");
        assert!((coarse.z - 0.32).abs() < 1e-6, "{coarse}");
        // Shift from here: 10 px more is 2 mm more, not 20.
        let fine = dragged_to(&mut d, &camera, size, up(10.0), None, true, None);
        assert!(
            fine.is_none(),
            "switching gears alone does not move the point"
        );
        let fine = dragged_to(&mut d, &camera, size, up(20.0), None, true, None).expect("moves");
        assert!((fine.z - 0.322).abs() < 1e-6, "{fine}");
        // Ctrl snaps to the step.
        let snapped =
            dragged_to(&mut d, &camera, size, up(27.0), None, true, Some(5.0)).expect("moves");
        assert!((snapped.z * 1000.0 / 5.0 - (snapped.z * 1000.0 / 5.0).round()).abs() < 1e-9);
        assert!((snapped.y - 0.5).abs() < 1e-12);
    }

    #[test]
    fn a_gizmo_handle_is_found_along_its_arrow_and_drags_along_its_axis() {
        let (camera, size) = (front_camera(), Vec2::new(500.0, 500.0));
        let at = Vec3::new(0.0, 0.2, 0.1);
        let (origin, _) = camera.project(at, size).expect("visible");
        // From ahead, +Z is up the screen and +Y (the car's left) to the right; X points at
        // the eye and has no handle.
        assert_eq!(
            handle_under(&camera, size, at, origin + Vec2::new(0.0, -40.0)),
            Some(Vec3::Z)
        );
        assert_eq!(
            handle_under(&camera, size, at, origin + Vec2::new(40.0, 2.0)),
            Some(Vec3::Y)
        );
        assert_eq!(
            handle_under(&camera, size, at, origin + Vec2::new(30.0, -30.0)),
            None
        );
        let mut d = DragState {
            axis: Some(Vec3::Z),
            ..drag()
        };
        let (start_px, _) = camera.project(d.start_world, size).expect("visible");
        let moved = dragged_to(
            &mut d,
            &camera,
            size,
            start_px + Vec2::new(25.0, -10.0),
            None,
            false,
            None,
        )
        .expect("moves");
        assert!((moved.y - 0.5).abs() < 1e-12, "only z moves: {moved}");
        assert!((moved.z - 0.32).abs() < 1e-6, "{moved}");
    }
}
