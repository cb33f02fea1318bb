//! The 3D view's GPU resources on eframe's device: the shared renderer drawing into a texture
//! of its own (own depth and format, so it never depends on how egui's pass is set up), which
//! the UI shows as an image.

use eframe::{egui, egui_wgpu};

use crate::render::{RenderTarget, Scene, SceneRenderer};
use crate::ui::ViewPainter;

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
    /// What the texture holds: a frame that would draw the same again is not drawn (egui
    /// repaints for a hover or a tooltip leave the 3D view as it is).
    drawn: Option<(Scene, crate::render::Camera)>,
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
            drawn: None,
        }
    }
}

impl ViewPainter for ViewGpu {
    /// Draws the scene at `size` pixels; returns the texture to show.
    fn paint(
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
        if !stale
            && self
                .drawn
                .as_ref()
                .is_some_and(|(s, c)| s == scene && c == camera)
        {
            return *id;
        }
        let encoder = self
            .renderer
            .draw_into(&self.device, &self.queue, target, scene, camera);
        self.queue.submit([encoder.finish()]);
        let id = *id;
        self.drawn = Some((scene.clone(), *camera));
        id
    }
}
