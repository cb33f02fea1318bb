//! The 3D view: the scene drawn by the shared renderer into a texture of its own (own depth
//! and format, so it never depends on how egui's pass is set up) shown as an egui image;
//! picking and dragging hardpoints; orbit (drag on empty space), pan (right or middle drag),
//! zoom (scroll). Hold X, Y or Z while dragging a point to move it along that axis only.

use eframe::{egui, egui_wgpu};
use glam::{DVec3, Vec2, Vec3};

use crate::app::{AxlesShown, DragState, HardpointApp};
use crate::kinematics::{AxlePosition, Side};
use crate::render::picking::{drag_along_axis, drag_in_view_plane, pick_nearest};
use crate::render::{PointId, PosedAxle, RenderTarget, Scene, SceneOptions, SceneRenderer};
use crate::units::{m_to_mm, mm_to_m};

/// The view's colour format: not sRGB, so the shaders encode and egui samples gamma values,
/// as it does for its own textures.
const VIEW_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// GPU resources of the view.
pub struct ViewGpu {
    device: wgpu::Device,
    queue: wgpu::Queue,
    egui_renderer: std::sync::Arc<egui::mutex::RwLock<egui_wgpu::Renderer>>,
    renderer: SceneRenderer,
    target: Option<(RenderTarget, egui::TextureId)>,
}

impl ViewGpu {
    /// Resources on eframe's device.
    pub fn new(state: &egui_wgpu::RenderState) -> ViewGpu {
        ViewGpu {
            device: state.device.clone(),
            queue: state.queue.clone(),
            egui_renderer: state.renderer.clone(),
            renderer: SceneRenderer::new(&state.device, VIEW_FORMAT, 1),
            target: None,
        }
    }

    /// Draws the scene at `size` pixels; returns the texture to show.
    fn draw(
        &mut self,
        scene: &Scene,
        camera: &crate::render::Camera,
        width: u32,
        height: u32,
    ) -> egui::TextureId {
        let (width, height) = (width.clamp(16, 8192), height.clamp(16, 8192));
        let stale = self
            .target
            .as_ref()
            .is_none_or(|(t, _)| t.width != width || t.height != height);
        if stale {
            let target = RenderTarget::new(&self.device, width, height, VIEW_FORMAT, 1);
            let mut egui_renderer = self.egui_renderer.write();
            let id = match &self.target {
                Some((_, id)) => {
                    egui_renderer.update_egui_texture_from_wgpu_texture(
                        &self.device,
                        target.view(),
                        wgpu::FilterMode::Linear,
                        *id,
                    );
                    *id
                }
                None => egui_renderer.register_native_texture(
                    &self.device,
                    target.view(),
                    wgpu::FilterMode::Linear,
                ),
            };
            self.target = Some((target, id));
        }
        let Some((target, id)) = &self.target else {
            return egui::TextureId::default();
        };
        let encoder = self
            .renderer
            .draw_into(&self.device, &self.queue, target, scene, camera);
        self.queue.submit([encoder.finish()]);
        *id
    }
}

/// The axles shown, each posed: the current solution, or where an axle cannot be solved,
/// nothing for it (the status line says why; the table keeps the edit).
pub fn scene_of(app: &HardpointApp) -> Scene {
    let positions: &[AxlePosition] = match app.ui.shown {
        AxlesShown::Front => &[AxlePosition::Front],
        AxlesShown::Rear => &[AxlePosition::Rear],
        AxlesShown::Both => &[AxlePosition::Front, AxlePosition::Rear],
    };
    let posed: Vec<PosedAxle<'_>> = positions
        .iter()
        .filter_map(|p| app.analysis.axle(*p))
        .filter_map(|a| {
            a.pose.as_ref().ok().map(|step| PosedAxle {
                model: &a.model,
                step: *step,
            })
        })
        .collect();
    Scene::build(
        &posed,
        &SceneOptions {
            construction: app.ui.construction(),
            selected: app.selected,
            hovered: app.hovered,
            labels: app.ui.labels,
            hide_wheels: app.ui.hide_wheels,
            flagged: flagged_points(app),
        },
    )
}

/// The points of the first constraint that cannot be met, on the side that failed.
fn flagged_points(app: &HardpointApp) -> [Option<PointId>; 2] {
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let Some(axle) = app.analysis.axle(position) else {
            continue;
        };
        let Some(topology) = app.design.axle(position).map(|a| a.topology) else {
            continue;
        };
        let failure = axle.sweeps().find_map(|s| s.failures.first());
        let Some(failure) = failure else { continue };
        let side = failure.side;
        let names: &[&str] = failure
            .error
            .constraint()
            .map_or(&[], |c| c.points.as_slice());
        let known = |name: &str| {
            [topology.required_points(), topology.optional_points()]
                .concat()
                .into_iter()
                .find(|n| *n == name)
                .map(|name| PointId {
                    axle: position,
                    side,
                    name,
                })
        };
        return [
            names.first().and_then(|n| known(n)),
            names.get(1).and_then(|n| known(n)),
        ];
    }
    [None, None]
}

/// Renders the current view offscreen as PNG bytes (File ▸ Export view), through the same
/// renderer as the `render` command.
pub fn render_png(app: &HardpointApp, width: u32, height: u32) -> Result<Vec<u8>, String> {
    let scene = scene_of(app);
    let mut target = crate::render::Offscreen::new(width, height).map_err(|e| e.to_string())?;
    let mut image = target
        .render(&scene, &app.camera)
        .map_err(|e| e.to_string())?;
    crate::render::labels::stamp_labels(&mut image, &scene.labels, &app.camera);
    crate::io::png_image::encode_png(image.width, image.height, &image.pixels)
        .map_err(|e| e.to_string())
}

/// The design coordinate (m, vehicle frame) of a point as the table shows it.
fn design_point(app: &HardpointApp, id: PointId) -> Option<DVec3> {
    let axle = app.design.axle(id.axle)?;
    match id.side {
        Side::Left => axle.hardpoints.get(id.name),
        Side::Right => axle.right_hardpoints().get(id.name),
    }
}

/// Moves a point to a new design coordinate: with symmetric editing a right-side point moves
/// its left twin mirrored; otherwise a right-side point becomes an override.
fn set_design_point(app: &mut HardpointApp, id: PointId, point: DVec3) {
    let symmetric = app.ui.symmetric;
    let axle = match id.axle {
        AxlePosition::Front => app.design.front.as_mut(),
        AxlePosition::Rear => app.design.rear.as_mut(),
    };
    let Some(axle) = axle else { return };
    match (id.side, symmetric) {
        (Side::Left, _) => axle.hardpoints.set(id.name, point),
        (Side::Right, true) => axle
            .hardpoints
            .set(id.name, DVec3::new(point.x, -point.y, point.z)),
        (Side::Right, false) => axle.right_overrides.set(id.name, point),
    }
}

/// Rounds each coordinate to the snap step (mm), if any.
fn snapped(point: DVec3, snap_mm: f64) -> DVec3 {
    if snap_mm <= 0.0 {
        return point;
    }
    let round = |m: f64| mm_to_m((m_to_mm(m) / snap_mm).round() * snap_mm);
    DVec3::new(round(point.x), round(point.y), round(point.z))
}

/// The view panel.
pub fn viewport_ui(ui: &mut egui::Ui, app: &mut HardpointApp, _frame: &mut eframe::Frame) {
    let rect = ui.available_rect_before_wrap();
    let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, "3D view"));
    let size = Vec2::new(rect.width().max(1.0), rect.height().max(1.0));
    let to_local = |p: egui::Pos2| Vec2::new(p.x - rect.min.x, p.y - rect.min.y);
    let scene = scene_of(app);
    let points: Vec<Vec3> = scene.pickable.iter().map(|p| p.position).collect();

    // Hover and picking.
    app.hovered = response
        .hover_pos()
        .and_then(|p| pick_nearest(&app.camera, size, to_local(p), &points, 10.0))
        .map(|i| scene.pickable[i].id);
    if response.drag_started_by(egui::PointerButton::Primary) {
        let start = response.interact_pointer_pos().map(to_local);
        let picked = start.and_then(|p| pick_nearest(&app.camera, size, p, &points, 10.0));
        if let Some(i) = picked {
            let id = scene.pickable[i].id;
            app.selected = Some(id);
            if let Some(start_design) = design_point(app, id) {
                app.drag = Some(DragState {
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
            .and_then(|p| pick_nearest(&app.camera, size, to_local(p), &points, 10.0));
        app.selected = picked.map(|i| scene.pickable[i].id);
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
        match (app.drag, response.interact_pointer_pos()) {
            (Some(drag), Some(pointer)) => {
                let cursor = to_local(pointer);
                let world = match axis {
                    Some(axis) => {
                        drag_along_axis(&app.camera, size, cursor, drag.start_world, axis)
                    }
                    None => drag_in_view_plane(&app.camera, size, cursor, drag.start_world),
                };
                if let Some(world) = world {
                    let delta = (world - drag.start_world).as_dvec3();
                    let moved = snapped(drag.start_design + delta, app.ui.snap_mm);
                    set_design_point(app, drag.point, moved);
                }
            }
            (None, _) => {
                let d = response.drag_delta();
                app.camera.orbit(Vec2::new(d.x, d.y));
            }
            _ => {}
        }
    }
    if response.drag_stopped() {
        app.drag = None;
    }
    if response.dragged_by(egui::PointerButton::Secondary)
        || response.dragged_by(egui::PointerButton::Middle)
    {
        let d = response.drag_delta();
        app.camera.pan(Vec2::new(d.x, d.y), size);
    }
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            app.camera.zoom((scroll * 0.002).exp());
        }
    }

    // Drawing: the texture, or a note where there is no GPU.
    let pixels_per_point = ui.ctx().pixels_per_point();
    match app.view.as_mut() {
        Some(view) => {
            let id = view.draw(
                &scene,
                &app.camera,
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
    if app.ui.labels {
        for label in &scene.labels {
            if let Some((p, _)) = app.camera.project(label.position, size) {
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
    // The selected point's coordinates, live while it moves.
    if let Some(id) = app.selected
        && let Some(p) = design_point(app, id)
    {
        let side = match id.side {
            Side::Left => "left",
            Side::Right => "right",
        };
        let text = format!(
            "{} {} {}: x {:.1}  y {:.1}  z {:.1} mm{}",
            id.axle.name(),
            side,
            id.name,
            m_to_mm(p.x),
            m_to_mm(p.y),
            m_to_mm(p.z),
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
