//! The wgpu side: pipelines, buffers, and drawing a [`Scene`] into a render pass; and an
//! offscreen target that renders headless (Mesa's lavapipe or llvmpipe work) and reads the
//! image back. Four draw calls a frame: lines, spheres, cylinders (both instanced), and the construction
//! lines over them.

use std::borrow::Cow;

use wgpu::util::DeviceExt;

use super::camera::Camera;
use super::mesh::{Mesh, Vertex, unit_cylinder, unit_prism, unit_sphere};
use super::scene::{Instance, LineVertex, Scene};

/// Depth buffer format.
pub(crate) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;
/// Offscreen colour format: sRGB, so the PNG bytes are what the shaders meant.
pub(crate) const OFFSCREEN_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// Default multisampling of the offscreen target (1 or 4: what every adapter supports).
pub(crate) const OFFSCREEN_SAMPLES: u32 = 4;

/// Why the GPU could not render.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error(
        "no graphics adapter: {0}. Headless, install Mesa's software drivers (mesa-vulkan-drivers, libegl-mesa0)"
    )]
    NoAdapter(String),
    #[error("the graphics device could not be opened: {0}")]
    Device(String),
    #[error("image size {width}x{height} px is outside 16..=8192")]
    Size { width: u32, height: u32 },
    #[error("{0} samples a pixel: use 1 or 4")]
    Samples(u32),
    #[error("reading the image back failed: {0}")]
    Readback(String),
}

/// Uniforms shared by both shaders (matches `Globals` in `shaders/*.wgsl`).
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Globals {
    clip_from_world: [[f32; 4]; 4],
    eye: [f32; 4],
    light: [f32; 4],
}

struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
}

impl GpuMesh {
    fn new(device: &wgpu::Device, mesh: &Mesh, label: &str) -> GpuMesh {
        GpuMesh {
            vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytemuck::cast_slice(&mesh.vertices),
                usage: wgpu::BufferUsages::VERTEX,
            }),
            indices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytemuck::cast_slice(&mesh.indices),
                usage: wgpu::BufferUsages::INDEX,
            }),
            index_count: mesh.indices.len() as u32,
        }
    }
}

/// A vertex or instance buffer that grows to fit.
struct GrowingBuffer {
    buffer: wgpu::Buffer,
    capacity: u64,
    label: &'static str,
}

impl GrowingBuffer {
    fn new(device: &wgpu::Device, label: &'static str) -> GrowingBuffer {
        let capacity = 4096;
        GrowingBuffer {
            buffer: Self::allocate(device, label, capacity),
            capacity,
            label,
        }
    }

    fn allocate(device: &wgpu::Device, label: &str, size: u64) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) {
        let needed = bytes.len() as u64;
        if needed > self.capacity {
            self.capacity = needed.next_power_of_two();
            self.buffer = Self::allocate(device, self.label, self.capacity);
        }
        if !bytes.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytes);
        }
    }
}

/// The uniform buffer of [`Globals`], its layout (binding 0, both stages) and its bind group.
fn globals_binding(
    device: &wgpu::Device,
) -> (wgpu::Buffer, wgpu::BindGroupLayout, wgpu::BindGroup) {
    let globals = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("hardpoint globals"),
        size: std::mem::size_of::<Globals>() as u64,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("hardpoint globals"),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        }],
    });
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("hardpoint globals"),
        layout: &layout,
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: globals.as_entire_binding(),
        }],
    });
    (globals, layout, bind_group)
}

/// How a pipeline uses the depth buffer and blends.
#[derive(Clone, Copy)]
enum Depth {
    /// Opaque parts: depth tested and written, colour replaced.
    Tested,
    /// Translucent meshes: depth tested, not written, alpha-blended.
    Translucent,
    /// Construction lines over the parts: no depth test, none written.
    Overlay,
}

/// What every pipeline of a [`SceneRenderer`] shares: the device, the layout, the target format
/// and its multisampling.
struct PipelineFactory<'a> {
    device: &'a wgpu::Device,
    layout: wgpu::PipelineLayout,
    format: wgpu::TextureFormat,
    multisample: wgpu::MultisampleState,
}

impl PipelineFactory<'_> {
    /// A pipeline of `module`'s `vs_main` and `fs_main` (triangles culled back-facing).
    fn build(
        &self,
        label: &str,
        module: &wgpu::ShaderModule,
        buffers: &[Option<wgpu::VertexBufferLayout<'_>>],
        topology: wgpu::PrimitiveTopology,
        depth: Depth,
    ) -> wgpu::RenderPipeline {
        let (depth_write, compare, blend) = match depth {
            Depth::Tested => (true, wgpu::CompareFunction::Less, wgpu::BlendState::REPLACE),
            Depth::Translucent => (
                false,
                wgpu::CompareFunction::Less,
                wgpu::BlendState::ALPHA_BLENDING,
            ),
            Depth::Overlay => (
                false,
                wgpu::CompareFunction::Always,
                wgpu::BlendState::REPLACE,
            ),
        };
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&self.layout),
                vertex: wgpu::VertexState {
                    module,
                    entry_point: Some("vs_main"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers,
                },
                primitive: wgpu::PrimitiveState {
                    topology,
                    cull_mode: (topology == wgpu::PrimitiveTopology::TriangleList)
                        .then_some(wgpu::Face::Back),
                    ..wgpu::PrimitiveState::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(depth_write),
                    depth_compare: Some(compare),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: self.multisample,
                fragment: Some(wgpu::FragmentState {
                    module,
                    entry_point: Some("fs_main"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: self.format,
                        blend: Some(blend),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
    }
}

/// The pipelines and buffers that draw a scene. Create one per target format; `prepare` with
/// each new scene or camera, then `paint` inside a render pass with a depth attachment.
pub struct SceneRenderer {
    /// Whether the shaders must apply the sRGB encoding (the target format does not).
    encode_srgb: bool,
    mesh_pipeline: wgpu::RenderPipeline,
    /// Translucent meshes: alpha-blended, depth tested but not written, drawn after the rest.
    translucent_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    /// Lines over everything (the construction geometry).
    overlay_pipeline: wgpu::RenderPipeline,
    globals: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    sphere: GpuMesh,
    cylinder: GpuMesh,
    /// The same, coarser, for a scene drawn in low detail (while dragging).
    coarse_sphere: GpuMesh,
    coarse_cylinder: GpuMesh,
    /// Whether the prepared scene is drawn with the coarse meshes.
    coarse: bool,
    /// Flat plates (rockers), each an affine image of a unit triangular prism.
    prism: GpuMesh,
    plate_count: u32,
    instances: GrowingBuffer,
    lines: GrowingBuffer,
    sphere_count: u32,
    cylinder_count: u32,
    translucent_count: u32,
    line_vertex_count: u32,
    overlay_vertex_count: u32,
}

/// The mesh shader source: the shared prelude, then `mesh.wgsl`.
pub const MESH_SHADER: &str = concat!(
    include_str!("../../shaders/common.wgsl"),
    include_str!("../../shaders/mesh.wgsl")
);
/// The line shader source: the shared prelude, then `line.wgsl`.
pub const LINE_SHADER: &str = concat!(
    include_str!("../../shaders/common.wgsl"),
    include_str!("../../shaders/line.wgsl")
);

impl SceneRenderer {
    /// Pipelines for a colour target of `format` with `samples` samples and a
    /// `DEPTH_FORMAT` depth attachment.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, samples: u32) -> SceneRenderer {
        let (globals, layout, bind_group) = globals_binding(device);
        let pipelines = PipelineFactory {
            device,
            layout: device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("hardpoint"),
                bind_group_layouts: &[Some(&layout)],
                immediate_size: 0,
            }),
            format,
            multisample: wgpu::MultisampleState {
                count: samples,
                mask: !0,
                alpha_to_coverage_enabled: false,
            },
        };
        let shader = |label, source: &'static str| {
            device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(label),
                source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(source)),
            })
        };
        let mesh_shader = shader("mesh.wgsl", MESH_SHADER);
        let line_shader = shader("line.wgsl", LINE_SHADER);
        let vertex_attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
        let instance_attributes = wgpu::vertex_attr_array![
            2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4
        ];
        let line_attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x4];
        let mesh_layout = [
            Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &vertex_attributes,
            }),
            Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Instance>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &instance_attributes,
            }),
        ];
        let line_layout = [Some(wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<LineVertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &line_attributes,
        })];
        let triangles = wgpu::PrimitiveTopology::TriangleList;
        let lines = wgpu::PrimitiveTopology::LineList;
        SceneRenderer {
            encode_srgb: !format.is_srgb(),
            mesh_pipeline: pipelines.build(
                "hardpoint meshes",
                &mesh_shader,
                &mesh_layout,
                triangles,
                Depth::Tested,
            ),
            translucent_pipeline: pipelines.build(
                "hardpoint translucent meshes",
                &mesh_shader,
                &mesh_layout,
                triangles,
                Depth::Translucent,
            ),
            line_pipeline: pipelines.build(
                "hardpoint lines",
                &line_shader,
                &line_layout,
                lines,
                Depth::Tested,
            ),
            overlay_pipeline: pipelines.build(
                "hardpoint construction",
                &line_shader,
                &line_layout,
                lines,
                Depth::Overlay,
            ),
            globals,
            bind_group,
            sphere: GpuMesh::new(device, &unit_sphere(8, 14), "sphere"),
            cylinder: GpuMesh::new(device, &unit_cylinder(24), "cylinder"),
            coarse_sphere: GpuMesh::new(device, &unit_sphere(5, 8), "coarse sphere"),
            coarse_cylinder: GpuMesh::new(device, &unit_cylinder(10), "coarse cylinder"),
            coarse: false,
            prism: GpuMesh::new(device, &unit_prism(), "plate"),
            plate_count: 0,
            instances: GrowingBuffer::new(device, "hardpoint instances"),
            lines: GrowingBuffer::new(device, "hardpoint lines"),
            sphere_count: 0,
            cylinder_count: 0,
            translucent_count: 0,
            line_vertex_count: 0,
            overlay_vertex_count: 0,
        }
    }

    /// Uploads the scene and the camera for a viewport of `aspect` = width / height.
    pub(crate) fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        camera: &Camera,
        aspect: f32,
    ) {
        // Key light from ahead, left and above, fixed to the view so shading never goes flat.
        let light =
            (camera.backward() * 0.6 + camera.up() * 0.7 - camera.right() * 0.4).normalize();
        let globals = Globals {
            clip_from_world: camera.clip_from_world(aspect).to_cols_array_2d(),
            eye: camera.eye().extend(1.0).to_array(),
            light: light
                .extend(if self.encode_srgb { 1.0 } else { 0.0 })
                .to_array(),
        };
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&globals));
        let mut instances = Vec::with_capacity(
            scene.spheres.len()
                + scene.cylinders.len()
                + scene.plates.len()
                + scene.translucent.len(),
        );
        instances.extend_from_slice(&scene.spheres);
        instances.extend_from_slice(&scene.cylinders);
        instances.extend_from_slice(&scene.plates);
        instances.extend_from_slice(&scene.translucent);
        self.instances
            .write(device, queue, bytemuck::cast_slice(&instances));
        let mut lines = Vec::with_capacity(scene.lines.len() + scene.overlay.len());
        lines.extend_from_slice(&scene.lines);
        lines.extend_from_slice(&scene.overlay);
        self.lines
            .write(device, queue, bytemuck::cast_slice(&lines));
        self.coarse = scene.low_detail;
        self.sphere_count = scene.spheres.len() as u32;
        self.cylinder_count = scene.cylinders.len() as u32;
        self.plate_count = scene.plates.len() as u32;
        self.translucent_count = scene.translucent.len() as u32;
        self.line_vertex_count = scene.lines.len() as u32;
        self.overlay_vertex_count = scene.overlay.len() as u32;
    }

    /// Uploads the scene and camera, draws them into `target` and submits the work.
    pub(crate) fn draw_into(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &RenderTarget,
        scene: &Scene,
        camera: &Camera,
    ) -> wgpu::CommandEncoder {
        self.prepare(
            device,
            queue,
            scene,
            camera,
            target.width as f32 / target.height as f32,
        );
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("hardpoint scene"),
        });
        target.encode(&mut encoder, self);
        encoder
    }

    /// Draws the prepared scene (the caller's render pass needs a [`DEPTH_FORMAT`] depth
    /// attachment).
    pub(crate) fn paint(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_bind_group(0, &self.bind_group, &[]);
        if self.line_vertex_count > 0 {
            pass.set_pipeline(&self.line_pipeline);
            pass.set_vertex_buffer(0, self.lines.buffer.slice(..));
            pass.draw(0..self.line_vertex_count, 0..1);
        }
        pass.set_pipeline(&self.mesh_pipeline);
        pass.set_vertex_buffer(1, self.instances.buffer.slice(..));
        let (sphere, cylinder) = if self.coarse {
            (&self.coarse_sphere, &self.coarse_cylinder)
        } else {
            (&self.sphere, &self.cylinder)
        };
        let solids = self.sphere_count + self.cylinder_count;
        for (mesh, range) in [
            (sphere, 0..self.sphere_count),
            (cylinder, self.sphere_count..solids),
            (&self.prism, solids..solids + self.plate_count),
        ] {
            if range.is_empty() {
                continue;
            }
            pass.set_vertex_buffer(0, mesh.vertices.slice(..));
            pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..mesh.index_count, 0, range);
        }
        if self.translucent_count > 0 {
            let start = solids + self.plate_count;
            pass.set_pipeline(&self.translucent_pipeline);
            pass.set_vertex_buffer(0, cylinder.vertices.slice(..));
            pass.set_index_buffer(cylinder.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(
                0..cylinder.index_count,
                0,
                start..start + self.translucent_count,
            );
        }
        if self.overlay_vertex_count > 0 {
            let start = self.line_vertex_count;
            pass.set_pipeline(&self.overlay_pipeline);
            pass.set_vertex_buffer(0, self.lines.buffer.slice(..));
            pass.draw(start..start + self.overlay_vertex_count, 0..1);
        }
    }
}

/// An RGBA8 image (sRGB), rows top to bottom.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RgbaImage {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<u8>,
}

/// A colour + depth target of its own (multisampled or not) that a scene is drawn into: the
/// offscreen renderer reads it back, the app shows it as an egui texture.
pub struct RenderTarget {
    pub width: u32,
    pub height: u32,
    msaa: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
    /// The single-sampled result.
    pub resolved: wgpu::Texture,
    resolved_view: wgpu::TextureView,
}

impl RenderTarget {
    /// A target of `width` × `height` pixels in `format` with `samples` (1 or 4) samples; the
    /// result can be copied from and sampled.
    pub fn new(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        format: wgpu::TextureFormat,
        samples: u32,
    ) -> RenderTarget {
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let texture = |label, format, samples, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let view = |t: &wgpu::Texture| t.create_view(&wgpu::TextureViewDescriptor::default());
        let msaa = (samples > 1).then(|| {
            view(&texture(
                "msaa colour",
                format,
                samples,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            ))
        });
        let depth = view(&texture(
            "depth",
            DEPTH_FORMAT,
            samples,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        ));
        let resolved = texture(
            "resolved colour",
            format,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::TEXTURE_BINDING,
        );
        let resolved_view = view(&resolved);
        RenderTarget {
            width,
            height,
            msaa,
            depth,
            resolved,
            resolved_view,
        }
    }

    /// The result, for sampling (an egui native texture).
    pub fn view(&self) -> &wgpu::TextureView {
        &self.resolved_view
    }

    /// Records the scene's render pass, on a white background, into `encoder`.
    pub(crate) fn encode(&self, encoder: &mut wgpu::CommandEncoder, renderer: &SceneRenderer) {
        let color = match &self.msaa {
            Some(msaa) => wgpu::RenderPassColorAttachment {
                view: msaa,
                depth_slice: None,
                resolve_target: Some(&self.resolved_view),
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::WHITE),
                    store: wgpu::StoreOp::Discard,
                },
            },
            None => wgpu::RenderPassColorAttachment {
                view: &self.resolved_view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::WHITE),
                    store: wgpu::StoreOp::Store,
                },
            },
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("scene"),
            color_attachments: &[Some(color)],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &self.depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        renderer.paint(&mut pass);
    }
}

/// A headless device with a render target and a readback buffer.
pub struct Offscreen {
    device: wgpu::Device,
    queue: wgpu::Queue,
    renderer: SceneRenderer,
    target: RenderTarget,
    readback: wgpu::Buffer,
    padded_row: u32,
    /// Which adapter renders, for reports.
    pub adapter_name: String,
}

/// An adapter for offscreen work: Vulkan first (on a machine without a GPU, Mesa's lavapipe),
/// then whatever backends `WGPU_BACKEND` (or wgpu's default) allows. Vulkan alone is tried first
/// because merely creating the GL backend makes Mesa's EGL print warnings on standard error
/// (`XDG_RUNTIME_DIR is invalid`) even when it is never used.
fn offscreen_adapter() -> Result<wgpu::Adapter, RenderError> {
    let from_env = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
    let mut tries = Vec::with_capacity(2);
    if std::env::var_os("WGPU_BACKEND").is_none() {
        let mut vulkan = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        vulkan.backends = wgpu::Backends::VULKAN;
        tries.push(vulkan);
    }
    tries.push(from_env);
    let mut last_error = String::from("no backend enabled");
    for descriptor in tries {
        let instance = wgpu::Instance::new(descriptor);
        match pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::default(),
            force_fallback_adapter: false,
            compatible_surface: None,
            apply_limit_buckets: false,
        })) {
            Ok(adapter) => return Ok(adapter),
            Err(e) => last_error = e.to_string(),
        }
    }
    Err(RenderError::NoAdapter(last_error))
}

impl Offscreen {
    /// Opens a device (any backend wgpu finds; `WGPU_BACKEND` picks one) and a target of
    /// `width` × `height` pixels with `OFFSCREEN_SAMPLES` samples a pixel.
    ///
    /// # Errors
    /// [`RenderError`] when no adapter or device is available or the size is out of range.
    pub fn new(width: u32, height: u32) -> Result<Offscreen, RenderError> {
        Offscreen::with_samples(width, height, OFFSCREEN_SAMPLES)
    }

    /// As [`Offscreen::new`] with 1 (no multisampling) or 4 samples a pixel. On a software
    /// rasteriser 4× multisampling costs about four times the fill time.
    ///
    /// # Errors
    /// As [`Offscreen::new`]; [`RenderError::Samples`] for another count.
    pub fn with_samples(width: u32, height: u32, samples: u32) -> Result<Offscreen, RenderError> {
        if !(16..=8192).contains(&width) || !(16..=8192).contains(&height) {
            return Err(RenderError::Size { width, height });
        }
        if samples != 1 && samples != 4 {
            return Err(RenderError::Samples(samples));
        }
        let adapter = offscreen_adapter()?;
        let adapter_name = adapter.get_info().name;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("hardpoint offscreen"),
            required_limits: wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits()),
            ..wgpu::DeviceDescriptor::default()
        }))
        .map_err(|e| RenderError::Device(e.to_string()))?;
        let target = RenderTarget::new(&device, width, height, OFFSCREEN_FORMAT, samples);
        let padded_row = (width * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let renderer = SceneRenderer::new(&device, OFFSCREEN_FORMAT, samples);
        Ok(Offscreen {
            device,
            queue,
            renderer,
            target,
            readback,
            padded_row,
            adapter_name,
        })
    }

    /// Renders the scene from the camera on a white background and reads the image back.
    ///
    /// # Errors
    /// [`RenderError::Readback`] when the GPU cannot map the result.
    pub fn render(&mut self, scene: &Scene, camera: &Camera) -> Result<RgbaImage, RenderError> {
        let (width, height) = (self.target.width, self.target.height);
        let mut encoder =
            self.renderer
                .draw_into(&self.device, &self.queue, &self.target, scene, camera);
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &self.target.resolved,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
        );
        self.queue.submit([encoder.finish()]);
        let slice = self.readback.slice(..);
        let (sender, receiver) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |result| {
            let _ = sender.send(result);
        });
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        receiver
            .recv()
            .map_err(|e| RenderError::Readback(e.to_string()))?
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let mut pixels = Vec::with_capacity((width * height * 4) as usize);
        {
            let mapped = slice
                .get_mapped_range()
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            for row in mapped.chunks(self.padded_row as usize) {
                pixels.extend_from_slice(&row[..(width * 4) as usize]);
            }
        }
        self.readback.unmap();
        Ok(RgbaImage {
            width,
            height,
            pixels,
        })
    }
}
