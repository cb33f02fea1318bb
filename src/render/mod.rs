//! The 3D view: scene building (CPU, testable), camera and picking maths, and the wgpu
//! renderer that draws a scene into any render pass, on screen or offscreen into a PNG.
//!
//! Frame: the ISO 8855 vehicle frame in metres, as `f32`. Depends on `kinematics` (what to
//! draw) and wgpu; never on egui or files.

pub mod camera;
pub mod gpu;
pub mod labels;
pub mod mesh;
pub mod picking;
pub mod scene;

pub use camera::{Camera, Projection, Ray, ScaleBar, StandardView};
pub use gpu::{Offscreen, RenderError, RenderTarget, RgbaImage, SceneRenderer};
pub use scene::{BushingMark, Construction, PointRef, PosedAxle, Scene, SceneOptions, Tube};
