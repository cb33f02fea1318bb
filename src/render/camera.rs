//! The orbit camera: where it looks from, the matrices, and projection to pixels.
//!
//! World space is the ISO 8855 vehicle frame in metres (f32 for the GPU). Clip space is
//! wgpu's: x, y in [−1, 1] with y up, depth in [0, 1]. Pixels have their origin at the top-left
//! corner of the viewport, y down, the centre of pixel (i, j) at (i + 0.5, j + 0.5).

use glam::{Mat4, Vec2, Vec3, Vec4Swizzles};

/// The standard views.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StandardView {
    /// From ahead, looking rearward (the car's left is on the right of the image).
    Front,
    /// From behind, looking forward.
    Rear,
    /// From the left, looking right (the front of the car on the left of the image).
    Side,
    /// From above, the front of the car up.
    Top,
    /// From ahead, left and above, in perspective.
    Iso,
}

impl StandardView {
    /// Every standard view, in the order the View menu lists them.
    pub const ALL: [StandardView; 5] = [
        StandardView::Front,
        StandardView::Rear,
        StandardView::Side,
        StandardView::Top,
        StandardView::Iso,
    ];

    /// The name the command line and the persisted settings use.
    pub fn name(self) -> &'static str {
        match self {
            StandardView::Front => "front",
            StandardView::Rear => "rear",
            StandardView::Side => "side",
            StandardView::Top => "top",
            StandardView::Iso => "iso",
        }
    }

    /// By name, as the command line spells it.
    pub fn from_name(name: &str) -> Option<StandardView> {
        StandardView::ALL.into_iter().find(|v| v.name() == name)
    }
}

/// Perspective or orthographic projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Vertical field of view (rad).
    Perspective { fov_y: f32 },
    /// Height of the view volume (m).
    Orthographic { height: f32 },
}

/// An orbit camera around `target`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub target: Vec3,
    /// Eye to target (m).
    pub distance: f32,
    /// Azimuth of the eye about +Z from +X toward +Y (rad): 0 = in front, π/2 = on the left.
    pub yaw: f32,
    /// Elevation of the eye (rad): π/2 = straight above.
    pub pitch: f32,
    pub projection: Projection,
    /// The road's roll in the vehicle frame (rad, about +X): where the body rolls over the road
    /// (a roll pose, the K&C rig's roll test), the view turns the world by −`road_roll` about
    /// the target so the road lies level on screen and the body leans, as a person sees a car
    /// in a turn. Every world-space direction of the camera (eye, right, up, rays) turns with
    /// it, so picking and dragging stay in the vehicle frame. 0 where the road is the body's
    /// ground plane.
    pub road_roll: f32,
}

/// Limit of the elevation short of straight up or down, where the up vector switches.
const PITCH_LIMIT: f32 = std::f32::consts::FRAC_PI_2 - 1e-4;

impl Camera {
    /// A standard view of a box from `min` to `max`, fitted with a margin.
    pub fn standard(view: StandardView, min: Vec3, max: Vec3, aspect: f32) -> Camera {
        use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, PI};
        let (yaw, pitch, projection) = match view {
            StandardView::Front => (0.0, 0.0, Projection::Orthographic { height: 1.0 }),
            StandardView::Rear => (PI, 0.0, Projection::Orthographic { height: 1.0 }),
            StandardView::Side => (FRAC_PI_2, 0.0, Projection::Orthographic { height: 1.0 }),
            StandardView::Top => (PI, FRAC_PI_2, Projection::Orthographic { height: 1.0 }),
            StandardView::Iso => (FRAC_PI_4, 0.5, Projection::Perspective { fov_y: 0.6 }),
        };
        let mut camera = Camera {
            target: (min + max) * 0.5,
            distance: 1.0,
            yaw,
            pitch,
            projection,
            road_roll: 0.0,
        };
        camera.fit(min, max, aspect);
        camera
    }

    /// Moves back (or sizes the orthographic volume) so the box fits with a 10 % margin.
    pub fn fit(&mut self, min: Vec3, max: Vec3, aspect: f32) {
        self.target = (min + max) * 0.5;
        let radius = ((max - min).length() * 0.5).max(0.05);
        let (right, up) = (self.right(), self.up());
        let target = self.target;
        match &mut self.projection {
            Projection::Perspective { fov_y } => {
                // Far enough back that every corner is inside both half-angles:
                // d ≥ depth toward the eye + lateral offset / tan(half-angle), plus 5 %.
                let tan_v = (*fov_y * 0.5).tan();
                let tan_h = tan_v * aspect.max(1e-3);
                let back = right.cross(up);
                let needed = box_corners(min, max).fold(radius, |d: f32, c| {
                    let c = c - target;
                    d.max(c.dot(back) + (c.dot(right).abs() / tan_h).max(c.dot(up).abs() / tan_v))
                });
                self.distance = needed * 1.05;
                self.centre_in_perspective(min, max, aspect);
            }
            Projection::Orthographic { height } => {
                // The box's extent across the view, not its diagonal: views are axis-aligned.
                let corners = box_corners(min, max).map(|c| c - target);
                let (w, h) = corners.fold((0.0f32, 0.0f32), |(w, h), c| {
                    (w.max(c.dot(right).abs()), h.max(c.dot(up).abs()))
                });
                *height = (2.0 * h).max(2.0 * w / aspect.max(1e-3)) * 1.1;
                self.distance = radius * 4.0 + 1.0;
            }
        }
    }

    /// In perspective the box's near corners project larger than its far ones, so a camera
    /// aimed at the box's centre leaves a band empty on the far side: the target is moved
    /// across the view to the projected box's centre and the distance scaled until the box
    /// spans 1/1.05 of the frame's larger half-extent (a few fixed-point steps; each projects
    /// the eight corners).
    fn centre_in_perspective(&mut self, min: Vec3, max: Vec3, aspect: f32) {
        let Projection::Perspective { fov_y } = self.projection else {
            return;
        };
        let tan_v = (fov_y * 0.5).tan();
        let tan_h = tan_v * aspect.max(1e-3);
        for _ in 0..8 {
            let clip = self.clip_from_world(aspect);
            let (mut lo, mut hi) = (Vec2::splat(f32::MAX), Vec2::splat(f32::MIN));
            for c in box_corners(min, max) {
                let p = clip * c.extend(1.0);
                if p.w <= 1e-4 {
                    return;
                }
                let ndc = Vec2::new(p.x, p.y) / p.w;
                lo = lo.min(ndc);
                hi = hi.max(ndc);
            }
            let centre = (lo + hi) * 0.5;
            let extent = ((hi - lo) * 0.5).max_element();
            if !(extent.is_finite() && extent > 1e-3) {
                return;
            }
            self.target += self.right() * (centre.x * self.distance * tan_h)
                + self.up() * (centre.y * self.distance * tan_v);
            // Square root: a damped step (the near corners grow faster than 1/distance).
            self.distance *= (extent * 1.05).sqrt();
        }
    }

    /// Unit vector from the target to the eye.
    pub(crate) fn backward(&self) -> Vec3 {
        let pitch = self.pitch.clamp(-PITCH_LIMIT, PITCH_LIMIT);
        self.road_frame()
            * Vec3::new(
                pitch.cos() * self.yaw.cos(),
                pitch.cos() * self.yaw.sin(),
                pitch.sin(),
            )
    }

    /// The road's frame in the vehicle frame: a turn of `road_roll` about +X. The camera's
    /// angles are measured in it.
    fn road_frame(&self) -> glam::Quat {
        glam::Quat::from_rotation_x(self.road_roll)
    }

    /// The eye position.
    pub(crate) fn eye(&self) -> Vec3 {
        self.target + self.backward() * self.distance
    }

    /// Screen-up in world space: +Z tilted toward the eye's elevation; looking straight down it
    /// is the horizontal direction opposite the eye's azimuth.
    pub fn up(&self) -> Vec3 {
        self.backward().cross(self.right()).normalize()
    }

    /// Screen-right in world space.
    pub fn right(&self) -> Vec3 {
        // Horizontal (in the road's frame) and perpendicular to the yaw direction, so it
        // never degenerates.
        self.road_frame() * Vec3::new(-self.yaw.sin(), self.yaw.cos(), 0.0)
    }

    /// `view_from_world`: the right-handed look-at matrix.
    pub(crate) fn view_from_world(&self) -> Mat4 {
        glam::camera::rh::view::look_at_mat4(self.eye(), self.target, self.up())
    }

    /// `clip_from_view` for a viewport of `aspect` = width / height (wgpu depth range [0, 1]).
    pub(crate) fn clip_from_view(&self, aspect: f32) -> Mat4 {
        let near = (self.distance * 0.01).max(0.001);
        let far = self.distance * 10.0 + 10.0;
        match self.projection {
            Projection::Perspective { fov_y } => {
                glam::camera::rh::proj::directx::perspective(fov_y, aspect, near, far)
            }
            Projection::Orthographic { height } => {
                let (h, w) = (height * 0.5, height * 0.5 * aspect);
                glam::camera::rh::proj::directx::orthographic(-w, w, -h, h, near, far)
            }
        }
    }

    /// `clip_from_world = clip_from_view * view_from_world`.
    pub(crate) fn clip_from_world(&self, aspect: f32) -> Mat4 {
        self.clip_from_view(aspect) * self.view_from_world()
    }

    /// Where a world point lands, in pixels of a `size` viewport, and its depth in [0, 1];
    /// `None` behind the eye.
    pub fn project(&self, point: Vec3, size: Vec2) -> Option<(Vec2, f32)> {
        let clip = self.clip_from_world(size.x / size.y) * point.extend(1.0);
        if clip.w <= 0.0 {
            return None;
        }
        let ndc = clip.xyz() / clip.w;
        let pixel = Vec2::new((ndc.x + 1.0) * 0.5 * size.x, (1.0 - ndc.y) * 0.5 * size.y);
        Some((pixel, ndc.z))
    }

    /// The ray through a pixel: origin on the near plane and unit direction into the scene.
    pub(crate) fn ray(&self, pixel: Vec2, size: Vec2) -> Ray {
        let ndc = Vec2::new(pixel.x / size.x * 2.0 - 1.0, 1.0 - pixel.y / size.y * 2.0);
        let world_from_clip = self.clip_from_world(size.x / size.y).inverse();
        let near = world_from_clip.project_point3(ndc.extend(0.0));
        let far = world_from_clip.project_point3(ndc.extend(1.0));
        Ray {
            origin: near,
            direction: (far - near).normalize(),
        }
    }

    /// Orbits by pixel deltas (0.01 rad a pixel).
    pub(crate) fn orbit(&mut self, delta: Vec2) {
        self.yaw -= delta.x * 0.01;
        self.pitch = (self.pitch + delta.y * 0.01).clamp(-PITCH_LIMIT, PITCH_LIMIT);
    }

    /// Pans by pixel deltas in a viewport of `size`, so the scene follows the pointer.
    pub(crate) fn pan(&mut self, delta: Vec2, size: Vec2) {
        let metres_per_pixel = match self.projection {
            Projection::Perspective { fov_y } => 2.0 * self.distance * (fov_y * 0.5).tan() / size.y,
            Projection::Orthographic { height } => height / size.y,
        };
        self.target += (-self.right() * delta.x + self.up() * delta.y) * metres_per_pixel;
    }

    /// Height of the scene visible at the target (m): what a switch between perspective and
    /// orthographic keeps, so the picture does not jump.
    pub fn visible_height(&self) -> f32 {
        match self.projection {
            Projection::Perspective { fov_y } => 2.0 * self.distance * (fov_y * 0.5).tan(),
            Projection::Orthographic { height } => height,
        }
    }

    /// The camera a share `t` (0..=1, eased) of the way from `self` to `to`: target, distance,
    /// angles (the short way round) and visible height blend; the projection switches to the
    /// goal's half way, at the same visible height.
    pub fn toward(&self, to: &Camera, t: f32) -> Camera {
        let t = t.clamp(0.0, 1.0);
        let e = t * t * (3.0 - 2.0 * t);
        let lerp = |a: f32, b: f32| a + (b - a) * e;
        let tau = std::f32::consts::TAU;
        let dyaw =
            (to.yaw - self.yaw + std::f32::consts::PI).rem_euclid(tau) - std::f32::consts::PI;
        let height = lerp(self.visible_height(), to.visible_height());
        let mut camera = Camera {
            target: self.target.lerp(to.target, e),
            distance: lerp(self.distance, to.distance),
            yaw: self.yaw + dyaw * e,
            pitch: lerp(self.pitch, to.pitch),
            projection: if t < 0.5 {
                self.projection
            } else {
                to.projection
            },
            road_roll: lerp(self.road_roll, to.road_roll),
        };
        match &mut camera.projection {
            Projection::Perspective { fov_y } => {
                camera.distance = height / (2.0 * (*fov_y * 0.5).tan());
            }
            Projection::Orthographic { height: h } => *h = height,
        }
        if t >= 1.0 {
            return *to;
        }
        camera
    }

    /// Metres per pixel at the target for a viewport `height_px` tall.
    pub fn metres_per_pixel(&self, height_px: f32) -> f32 {
        self.visible_height() / height_px.max(1.0)
    }

    /// A scale bar about `about_px` long: its length (m, a 1-2-5 step) and pixels; only in an
    /// orthographic view, where one length holds across the whole frame.
    pub fn scale_bar(&self, height_px: f32, about_px: f32) -> Option<(f32, f32)> {
        let Projection::Orthographic { .. } = self.projection else {
            return None;
        };
        let per_px = self.metres_per_pixel(height_px);
        let metres = nice_step(per_px * about_px);
        Some((metres, metres / per_px))
    }

    /// Where a frame of `size` pixels draws its scale bar ([`Camera::scale_bar`], about 120 px):
    /// at the bottom right, 16 px in and 28 px up, with its length written above it. The app's
    /// view and the offscreen renders draw the same bar.
    pub fn scale_bar_in(&self, size: Vec2) -> Option<ScaleBar> {
        let (metres, pixels) = self.scale_bar(size.y, 120.0)?;
        let right = size.x - 16.0;
        Some(ScaleBar {
            left: right - pixels,
            right,
            y: size.y - 28.0,
            text: format!("{} mm", crate::units::m_to_mm(f64::from(metres)).round()),
        })
    }

    /// Zooms by `factor` (> 1 = closer) keeping the scene under `pixel` where it is: the
    /// target moves toward the point of the target's view plane under the pixel.
    pub(crate) fn zoom_at(&mut self, factor: f32, pixel: Vec2, size: Vec2) {
        let factor = factor.clamp(0.01, 100.0);
        let ray = self.ray(pixel, size);
        let normal = self.backward();
        let denom = ray.direction.dot(normal);
        if denom.abs() > 1e-6 {
            let t = (self.target - ray.origin).dot(normal) / denom;
            let under = ray.origin + ray.direction * t;
            self.target = under + (self.target - under) / factor;
        }
        self.zoom(factor);
    }

    /// Zooms by a factor (> 1 = closer).
    pub(crate) fn zoom(&mut self, factor: f32) {
        let factor = factor.clamp(0.01, 100.0);
        match &mut self.projection {
            Projection::Perspective { .. } => self.distance /= factor,
            Projection::Orthographic { height } => *height /= factor,
        }
    }
}

/// A scale bar placed in a frame (pixels, origin top-left): from `left` to `right` at height
/// `y`, ticked at both ends, `text` its length.
#[derive(Clone, Debug, PartialEq)]
pub struct ScaleBar {
    pub left: f32,
    pub right: f32,
    pub y: f32,
    pub text: String,
}

/// The 1-2-5 step (1, 2 or 5 × 10ⁿ) nearest below `value` (> 0).
pub fn nice_step(value: f32) -> f32 {
    if value <= 0.0 || !value.is_finite() {
        return 1.0;
    }
    let decade = 10f32.powf(value.log10().floor());
    let m = value / decade;
    decade
        * if m >= 5.0 {
            5.0
        } else if m >= 2.0 {
            2.0
        } else {
            1.0
        }
}

/// The eight corners of an axis-aligned box.
fn box_corners(min: Vec3, max: Vec3) -> impl Iterator<Item = Vec3> {
    (0..8).map(move |i| {
        Vec3::new(
            if i & 1 == 0 { min.x } else { max.x },
            if i & 2 == 0 { min.y } else { max.y },
            if i & 4 == 0 { min.z } else { max.z },
        )
    })
}

/// A ray in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    pub origin: Vec3,
    /// Unit length.
    pub direction: Vec3,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn near(a: Vec2, b: Vec2, tol: f32) -> bool {
        (a - b).length() <= tol
    }

    #[test]
    fn front_view_puts_the_left_side_on_the_right_of_the_image() {
        let camera = Camera {
            target: Vec3::ZERO,
            distance: 5.0,
            yaw: 0.0,
            pitch: 0.0,
            projection: Projection::Orthographic { height: 2.0 },
            road_roll: 0.0,
        };
        let size = Vec2::new(800.0, 400.0);
        // Height 2 m over 400 px: 200 px per metre; the centre is (400, 200).
        let (centre, _) = camera.project(Vec3::ZERO, size).expect("in front");
        assert!(near(centre, Vec2::new(400.0, 200.0), 1e-3), "{centre}");
        let (left_wheel, _) = camera
            .project(Vec3::new(0.0, 0.5, 0.25), size)
            .expect("in front");
        assert!(
            near(left_wheel, Vec2::new(500.0, 150.0), 1e-3),
            "{left_wheel}"
        );
    }

    #[test]
    fn side_view_puts_the_front_on_the_left_and_top_view_the_front_up() {
        let size = Vec2::new(400.0, 400.0);
        let side = Camera::standard(StandardView::Side, Vec3::splat(-1.0), Vec3::splat(1.0), 1.0);
        let (front, _) = side
            .project(Vec3::new(0.5, 0.0, 0.0), size)
            .expect("visible");
        assert!(front.x < 200.0 - 10.0, "{front}");
        let top = Camera::standard(StandardView::Top, Vec3::splat(-1.0), Vec3::splat(1.0), 1.0);
        let (ahead, _) = top
            .project(Vec3::new(0.5, 0.0, 0.0), size)
            .expect("visible");
        assert!(
            ahead.y < 200.0 - 10.0 && (ahead.x - 200.0).abs() < 1e-3,
            "{ahead}"
        );
        let (left, _) = top
            .project(Vec3::new(0.0, 0.5, 0.0), size)
            .expect("visible");
        assert!(
            left.x < 200.0 - 10.0,
            "the car's left is on the image's left from above: {left}"
        );
    }

    #[test]
    fn perspective_projects_the_target_to_the_centre_and_nearer_points_shallower() {
        let camera = Camera::standard(StandardView::Iso, Vec3::splat(-1.0), Vec3::splat(1.0), 1.5);
        let size = Vec2::new(1200.0, 800.0);
        let (centre, depth) = camera.project(camera.target, size).expect("visible");
        assert!(near(centre, Vec2::new(600.0, 400.0), 1e-2), "{centre}");
        let towards_eye = camera.target + camera.backward() * 0.5;
        let (_, nearer) = camera.project(towards_eye, size).expect("visible");
        assert!(nearer < depth && depth < 1.0 && nearer > 0.0);
    }

    #[test]
    fn the_ray_through_a_projected_point_passes_through_it() {
        let camera = Camera::standard(StandardView::Iso, Vec3::splat(-1.0), Vec3::splat(1.0), 1.5);
        let size = Vec2::new(1200.0, 800.0);
        let point = Vec3::new(0.3, -0.4, 0.2);
        let (pixel, _) = camera.project(point, size).expect("visible");
        let ray = camera.ray(pixel, size);
        let t = (point - ray.origin).dot(ray.direction);
        let closest = ray.origin + ray.direction * t;
        assert!((closest - point).length() < 1e-4, "{closest} vs {point}");
    }

    #[test]
    fn fit_keeps_the_whole_box_in_view() {
        for view in [
            StandardView::Front,
            StandardView::Side,
            StandardView::Top,
            StandardView::Iso,
        ] {
            let (min, max) = (Vec3::new(-3.0, -0.8, 0.0), Vec3::new(0.3, 0.8, 0.7));
            let camera = Camera::standard(view, min, max, 1.6);
            let size = Vec2::new(1280.0, 800.0);
            for i in 0..8 {
                let corner = Vec3::new(
                    if i & 1 == 0 { min.x } else { max.x },
                    if i & 2 == 0 { min.y } else { max.y },
                    if i & 4 == 0 { min.z } else { max.z },
                );
                let (p, depth) = camera.project(corner, size).expect("in front");
                assert!(
                    p.x >= 0.0 && p.x <= size.x && p.y >= 0.0 && p.y <= size.y,
                    "{view:?} {p}"
                );
                assert!((0.0..=1.0).contains(&depth));
            }
        }
    }

    #[test]
    fn zooming_at_the_cursor_keeps_the_point_under_it_in_both_projections() {
        let size = Vec2::new(900.0, 600.0);
        for view in [StandardView::Iso, StandardView::Front, StandardView::Top] {
            let mut camera = Camera::standard(view, Vec3::splat(-1.0), Vec3::splat(1.0), 1.5);
            let cursor = Vec2::new(700.0, 150.0);
            let ray = camera.ray(cursor, size);
            let n = camera.backward();
            let t = (camera.target - ray.origin).dot(n) / ray.direction.dot(n);
            let under = ray.origin + ray.direction * t;
            camera.zoom_at(1.7, cursor, size);
            let (after, _) = camera.project(under, size).expect("visible");
            assert!(near(after, cursor, 0.05), "{view:?}: {after} vs {cursor}");
        }
    }

    #[test]
    fn the_way_between_views_keeps_the_visible_height_and_ends_at_the_goal() {
        let iso = Camera::standard(StandardView::Iso, Vec3::splat(-1.0), Vec3::splat(1.0), 1.5);
        let front = Camera::standard(
            StandardView::Front,
            Vec3::splat(-1.0),
            Vec3::splat(1.0),
            1.5,
        );
        let before = iso.toward(&front, 0.49);
        let after = iso.toward(&front, 0.51);
        assert!(matches!(before.projection, Projection::Perspective { .. }));
        assert!(matches!(after.projection, Projection::Orthographic { .. }));
        let ratio = before.visible_height() / after.visible_height();
        assert!((ratio - 1.0).abs() < 0.02, "no jump at the switch: {ratio}");
        assert_eq!(iso.toward(&front, 1.0), front);
        assert_eq!(iso.toward(&front, 0.0).target, iso.target);
    }

    #[test]
    fn scale_bars_are_1_2_5_steps_in_orthographic_views_only() {
        assert!((nice_step(0.37) - 0.2).abs() < 1e-6);
        assert!((nice_step(0.12) - 0.1).abs() < 1e-6);
        assert!((nice_step(740.0) - 500.0).abs() < 1e-3);
        let front = Camera::standard(
            StandardView::Front,
            Vec3::splat(-1.0),
            Vec3::splat(1.0),
            1.5,
        );
        let (metres, pixels) = front.scale_bar(600.0, 120.0).expect("orthographic");
        assert!(pixels <= 120.0 && pixels > 120.0 / 2.5 - 1e-3, "{pixels}");
        assert!((metres / pixels - front.metres_per_pixel(600.0)).abs() < 1e-7);
        let iso = Camera::standard(StandardView::Iso, Vec3::splat(-1.0), Vec3::splat(1.0), 1.5);
        assert!(iso.scale_bar(600.0, 120.0).is_none());
    }

    #[test]
    fn orbit_pan_and_zoom_move_the_view_as_a_user_expects() {
        let size = Vec2::new(800.0, 600.0);
        let mut camera = Camera::standard(
            StandardView::Iso,
            Vec3::splat(-1.0),
            Vec3::splat(1.0),
            800.0 / 600.0,
        );
        let point = Vec3::new(0.2, 0.1, 0.0);
        let (before, _) = camera.project(point, size).expect("visible");
        // Panning by a pixel delta moves the scene with the pointer.
        camera.pan(Vec2::new(30.0, -20.0), size);
        let (after, _) = camera.project(point, size).expect("visible");
        assert!(
            (after - before - Vec2::new(30.0, -20.0)).length() < 1.5,
            "{before} -> {after}"
        );
        // Zooming in brings the eye closer and keeps the target centred.
        let distance = camera.distance;
        camera.zoom(2.0);
        assert!((camera.distance - distance / 2.0).abs() < 1e-5);
        let (centre, _) = camera.project(camera.target, size).expect("visible");
        assert!(near(centre, size * 0.5, 1e-2));
        // Orbiting keeps the distance and never flips over the pole.
        camera.orbit(Vec2::new(50.0, 1e6));
        assert!(
            camera.pitch < std::f32::consts::FRAC_PI_2
                && (camera.eye() - camera.target).length() > 0.0
        );
        assert!((camera.eye() - camera.target).length() - camera.distance < 1e-4);
    }

    /// A rolled road (a roll pose) lies level on screen, and every pixel's ray still passes
    /// through the vehicle-frame point drawn there, so picking and dragging are unchanged.
    #[test]
    fn a_rolled_road_is_drawn_level_and_rays_meet_their_points() {
        let size = Vec2::new(800.0, 600.0);
        let alpha = 0.06_f32;
        for (yaw, pitch, projection) in [
            (0.0, 0.0, Projection::Orthographic { height: 2.0 }),
            (0.8, 0.4, Projection::Perspective { fov_y: 0.6 }),
        ] {
            let camera = Camera {
                target: Vec3::new(0.1, 0.0, 0.3),
                distance: 5.0,
                yaw,
                pitch,
                projection,
                road_roll: alpha,
            };
            let road = |y: f32| Vec3::new(0.0, y, 0.3 + alpha.tan() * y);
            if yaw == 0.0 {
                let (a, _) = camera.project(road(-0.7), size).expect("in view");
                let (b, _) = camera.project(road(0.7), size).expect("in view");
                assert!((a.y - b.y).abs() < 1e-3, "the road level: {a} {b}");
            }
            for p in [Vec3::new(0.2, 0.6, 0.1), Vec3::new(-0.4, -0.5, 0.5)] {
                let (pixel, _) = camera.project(p, size).expect("in view");
                let ray = camera.ray(pixel, size);
                let off = (p - ray.origin).cross(ray.direction).length();
                assert!(off < 1e-4, "{p}: {off}");
            }
        }
    }
}
