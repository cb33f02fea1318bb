//! What the 3D view shows, as plain data: instances of the unit sphere and cylinder, line
//! vertices, pickable points and labels. Built on the CPU from solved axles, so it is tested
//! without a GPU and drawn the same way on screen and offscreen.

use glam::{DVec3, Mat4, Quat, Vec3};

use crate::kinematics::{AxleModel, AxlePosition, LinkKind, PointId, PosedCorner, Side, SweepStep};

/// Per-instance data of a mesh: its transform from the unit mesh and a linear-RGB colour.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Instance {
    pub world_from_unit: [[f32; 4]; 4],
    pub color: [f32; 4],
}

/// A vertex of a line segment, world position and linear-RGB colour.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct LineVertex {
    pub position: [f32; 3],
    pub color: [f32; 4],
}

/// A hardpoint of one corner in the view: which axle, which side, which point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PointRef {
    pub axle: AxlePosition,
    pub side: Side,
    pub point: PointId,
}

/// A pickable point and where it is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pickable {
    pub id: PointRef,
    pub position: Vec3,
    pub on_body: bool,
}

/// The construction geometry to draw.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Construction {
    /// Steer axis extended to the ground.
    pub steer_axis: bool,
    /// Front-view instant centres and the contact-patch lines meeting at the roll centre.
    pub front_view: bool,
    /// Side-view instant centre and the anti-geometry line.
    pub side_view: bool,
    /// The roll axis through the front and rear roll centres.
    pub roll_axis: bool,
}

/// A bushing to draw: where it is and its local x axis (vehicle frame, m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BushingMark {
    pub at: glam::DVec3,
    pub axis: glam::DVec3,
}

/// What to draw and how.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneOptions {
    /// Bushings, drawn as short sleeves along their axes (the K&C window shows them).
    pub bushings: Vec<BushingMark>,
    pub construction: Construction,
    pub selected: Option<PointRef>,
    pub hovered: Option<PointRef>,
    pub labels: bool,
    /// Leave out the wheels (to see the links in a side view).
    pub hide_wheels: bool,
    /// Points of a constraint that cannot be met, drawn red and larger.
    pub flagged: [Option<PointRef>; 2],
}

/// A text label at a world position (drawn by the UI layer, which has fonts).
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub text: String,
    pub position: Vec3,
}

/// One solved axle to draw.
#[derive(Clone, Copy, Debug)]
pub struct PosedAxle<'a> {
    pub model: &'a AxleModel,
    pub step: SweepStep,
    /// Where the K&C rig has deflected the corners (left, right; vehicle frame), drawn instead
    /// of the kinematic pose (and without its construction geometry).
    pub deflected: Option<&'a [PosedCorner; 2]>,
}

/// Everything the renderer draws.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    pub spheres: Vec<Instance>,
    pub cylinders: Vec<Instance>,
    pub lines: Vec<LineVertex>,
    pub pickable: Vec<Pickable>,
    pub labels: Vec<Label>,
    /// Bounding box of the car (not the grid), for fitting the camera.
    pub min: Vec3,
    pub max: Vec3,
}

/// An sRGB colour (0..1 per channel) as linear RGB, the shaders' working space.
fn srgb(r: f32, g: f32, b: f32) -> [f32; 4] {
    let lin = |c: f32| {
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    [lin(r), lin(g), lin(b), 1.0]
}

/// The palette: saturated, distinct in greyscale print.
struct Palette;
impl Palette {
    fn body_point() -> [f32; 4] {
        srgb(0.22, 0.25, 0.30)
    }
    fn knuckle_point() -> [f32; 4] {
        srgb(0.95, 0.50, 0.10)
    }
    fn link() -> [f32; 4] {
        srgb(0.25, 0.45, 0.72)
    }
    fn steer_link() -> [f32; 4] {
        srgb(0.15, 0.62, 0.30)
    }
    fn strut() -> [f32; 4] {
        srgb(0.35, 0.36, 0.40)
    }
    fn spring() -> [f32; 4] {
        srgb(0.82, 0.18, 0.18)
    }
    fn damper() -> [f32; 4] {
        srgb(0.18, 0.18, 0.20)
    }
    fn knuckle() -> [f32; 4] {
        srgb(0.72, 0.42, 0.18)
    }
    fn tyre() -> [f32; 4] {
        srgb(0.16, 0.16, 0.18)
    }
    fn rim() -> [f32; 4] {
        srgb(0.78, 0.80, 0.84)
    }
    fn rack() -> [f32; 4] {
        srgb(0.45, 0.45, 0.48)
    }
    fn bushing() -> [f32; 4] {
        srgb(0.95, 0.62, 0.10)
    }
    fn selected() -> [f32; 4] {
        srgb(1.0, 0.85, 0.0)
    }
    fn flagged() -> [f32; 4] {
        srgb(0.90, 0.05, 0.05)
    }
    fn hovered() -> [f32; 4] {
        srgb(0.10, 0.80, 0.90)
    }
    fn steer_axis() -> [f32; 4] {
        srgb(0.55, 0.20, 0.70)
    }
    fn front_view() -> [f32; 4] {
        srgb(0.85, 0.10, 0.55)
    }
    fn side_view() -> [f32; 4] {
        srgb(0.0, 0.55, 0.55)
    }
    fn centre() -> [f32; 4] {
        srgb(0.05, 0.05, 0.05)
    }
    fn grid() -> [f32; 4] {
        srgb(0.86, 0.87, 0.89)
    }
    fn grid_major() -> [f32; 4] {
        srgb(0.72, 0.73, 0.76)
    }
}

const JOINT_RADIUS: f32 = 0.014;
const LINK_RADIUS: f32 = 0.008;
const CONSTRUCTION_RADIUS: f32 = 0.0025;
const TYRE_WIDTH: f32 = 0.2;

fn v3(p: DVec3) -> Vec3 {
    p.as_vec3()
}

/// The transform of the unit cylinder onto the segment `a`–`b` with `radius`.
fn cylinder_between(a: Vec3, b: Vec3, radius: f32) -> Option<Mat4> {
    let axis = b - a;
    let length = axis.length();
    if length < 1e-6 || !length.is_finite() {
        return None;
    }
    let rotation = Quat::from_rotation_arc(Vec3::Z, axis / length);
    Some(Mat4::from_scale_rotation_translation(
        Vec3::new(radius, radius, length),
        rotation,
        a,
    ))
}

impl Scene {
    fn sphere(&mut self, centre: Vec3, radius: f32, color: [f32; 4]) {
        if centre.is_finite() {
            let m =
                Mat4::from_scale_rotation_translation(Vec3::splat(radius), Quat::IDENTITY, centre);
            self.spheres.push(Instance {
                world_from_unit: m.to_cols_array_2d(),
                color,
            });
        }
    }

    fn rod(&mut self, a: Vec3, b: Vec3, radius: f32, color: [f32; 4]) {
        if let Some(m) = cylinder_between(a, b, radius) {
            self.cylinders.push(Instance {
                world_from_unit: m.to_cols_array_2d(),
                color,
            });
        }
    }

    fn line(&mut self, a: Vec3, b: Vec3, color: [f32; 4]) {
        self.lines.push(LineVertex {
            position: a.to_array(),
            color,
        });
        self.lines.push(LineVertex {
            position: b.to_array(),
            color,
        });
    }

    fn include(&mut self, p: Vec3) {
        if p.is_finite() {
            self.min = self.min.min(p);
            self.max = self.max.max(p);
        }
    }

    /// Builds the scene of the given axles, each posed at its solved step.
    pub fn build(axles: &[PosedAxle<'_>], options: &SceneOptions) -> Scene {
        let mut scene = Scene {
            min: Vec3::splat(f32::INFINITY),
            max: Vec3::splat(f32::NEG_INFINITY),
            ..Scene::default()
        };
        for b in &options.bushings {
            let (at, axis) = (v3(b.at), v3(b.axis).normalize_or_zero());
            scene.rod(
                at - axis * 0.03,
                at + axis * 0.03,
                0.024,
                Palette::bushing(),
            );
        }
        let mut roll_centres = Vec::new();
        for axle in axles {
            let posed = match axle.deflected {
                Some([left, right]) => [(Side::Left, left.clone()), (Side::Right, right.clone())],
                None => [
                    (Side::Left, axle.model.left().posed(&axle.step.state.left)),
                    (
                        Side::Right,
                        mirrored(axle.model.right().posed(&axle.step.state.right)),
                    ),
                ],
            };
            for (side, corner) in &posed {
                scene.corner(axle.model.position(), *side, corner, options);
            }
            if axle.model.position() == AxlePosition::Front {
                // The steering rack joins the two tie-rod inner points.
                let inner = |c: &PosedCorner| {
                    c.points
                        .iter()
                        .find(|p| p.id == PointId::TierodInner)
                        .map(|p| v3(p.position))
                };
                if let (Some(l), Some(r)) = (inner(&posed[0].1), inner(&posed[1].1)) {
                    scene.rod(l, r, 0.016, Palette::rack());
                }
            }
            if axle.deflected.is_none()
                && let Some(rc) = scene.construction(axle, &posed, options)
            {
                roll_centres.push(rc);
            }
        }
        if options.construction.roll_axis && roll_centres.len() == 2 {
            let (a, b) = (roll_centres[0], roll_centres[1]);
            let extend = (b - a) * 0.15;
            scene.rod(
                a - extend,
                b + extend,
                CONSTRUCTION_RADIUS * 1.5,
                Palette::centre(),
            );
        }
        if !scene.min.is_finite() {
            scene.min = Vec3::splat(-1.0);
            scene.max = Vec3::splat(1.0);
        }
        scene.grid_and_axes();
        scene
    }

    fn corner(
        &mut self,
        axle: AxlePosition,
        side: Side,
        corner: &PosedCorner,
        options: &SceneOptions,
    ) {
        for (a, b, kind) in &corner.links {
            let (radius, color) = match kind {
                LinkKind::Link => (LINK_RADIUS, Palette::link()),
                LinkKind::SteerLink => (LINK_RADIUS, Palette::steer_link()),
                LinkKind::Strut => (0.022, Palette::strut()),
            };
            self.rod(v3(*a), v3(*b), radius, color);
        }
        let wc = v3(corner.wheel_center);
        for p in &corner.knuckle_points {
            self.rod(wc, v3(*p), 0.011, Palette::knuckle());
        }
        if let Some((upper, lower)) = corner.spring {
            self.rod(v3(lower), v3(upper), 0.030, Palette::spring());
        }
        if let Some((upper, lower)) = corner.damper {
            self.rod(v3(lower), v3(upper), 0.012, Palette::damper());
        }
        // The wheel: a tyre of the loaded radius, and a rim proud of both faces.
        let spin = v3(corner.spin_axis).normalize_or_zero();
        let radius = corner.tyre_radius as f32;
        let half = spin * (TYRE_WIDTH * 0.5);
        if !options.hide_wheels {
            self.rod(wc - half, wc + half, radius, Palette::tyre());
            self.rod(
                wc - half * 1.04,
                wc + half * 1.04,
                radius * 0.62,
                Palette::rim(),
            );
        }
        // The tyre's extent: its faces and its rim in two directions across the spin axis.
        let across = spin.any_orthonormal_vector();
        for face in [-half, half] {
            for u in [across, spin.cross(across)] {
                self.include(wc + face + u * radius);
                self.include(wc + face - u * radius);
            }
        }
        self.include(v3(corner.contact_patch));
        for point in &corner.points {
            let id = PointRef {
                axle,
                side,
                point: point.id,
            };
            let position = v3(point.position);
            let (radius, color) = if options.flagged.contains(&Some(id)) {
                (JOINT_RADIUS * 1.6, Palette::flagged())
            } else if options.selected == Some(id) {
                (JOINT_RADIUS * 1.6, Palette::selected())
            } else if options.hovered == Some(id) {
                (JOINT_RADIUS * 1.35, Palette::hovered())
            } else if point.id.on_body() {
                (JOINT_RADIUS, Palette::body_point())
            } else {
                (JOINT_RADIUS, Palette::knuckle_point())
            };
            self.sphere(position, radius, color);
            self.include(position);
            self.pickable.push(Pickable {
                id,
                position,
                on_body: point.id.on_body(),
            });
            if options.labels {
                self.labels.push(Label {
                    text: point.id.name().to_owned(),
                    position,
                });
            }
        }
    }

    /// Draws the construction geometry of one axle; returns its roll centre (3-D) if defined.
    fn construction(
        &mut self,
        axle: &PosedAxle<'_>,
        posed: &[(Side, PosedCorner); 2],
        options: &SceneOptions,
    ) -> Option<Vec3> {
        let m = &axle.step.metrics;
        let sides = [
            (&m.left, &posed[0].1, 1.0f32),
            (&m.right, &posed[1].1, -1.0f32),
        ];
        let ground_z = 0.5 * (posed[0].1.contact_patch.z + posed[1].1.contact_patch.z) as f32;
        let cp_x = 0.5 * (posed[0].1.contact_patch.x + posed[1].1.contact_patch.x) as f32;
        let roll_centre = match (m.axle.roll_centre_y, m.axle.roll_centre_z) {
            (Ok(y), Ok(z)) => Some(Vec3::new(cp_x, y as f32, ground_z + z as f32)),
            (Err(_), Ok(z)) => Some(Vec3::new(cp_x, 0.0, ground_z + z as f32)),
            _ => None,
        };
        let c = options.construction;
        for (metrics, corner, mirror) in sides {
            let cp = v3(corner.contact_patch);
            let flip = |y: f64| y as f32 * mirror;
            if c.steer_axis
                && let Ok(axis) = metrics.steer_axis
            {
                let point = Vec3::new(axis.point.x as f32, flip(axis.point.y), axis.point.z as f32);
                let dir = Vec3::new(
                    axis.direction.x as f32,
                    flip(axis.direction.y),
                    axis.direction.z as f32,
                );
                let to_ground = (cp.z - point.z) / dir.z;
                let to_top = (wc_top(corner) - point.z) / dir.z;
                self.rod(
                    point + dir * to_ground,
                    point + dir * to_top,
                    CONSTRUCTION_RADIUS,
                    Palette::steer_axis(),
                );
                self.sphere(
                    point + dir * to_ground,
                    JOINT_RADIUS * 0.6,
                    Palette::steer_axis(),
                );
            }
            if c.front_view {
                if let Ok((y, z)) = metrics.fvic {
                    let ic = Vec3::new(cp.x, flip(y), z as f32);
                    self.include(ic);
                    self.rod(cp, ic, CONSTRUCTION_RADIUS, Palette::front_view());
                    self.sphere(ic, JOINT_RADIUS * 0.7, Palette::front_view());
                }
                if let Some(rc) = roll_centre {
                    self.rod(
                        cp,
                        Vec3::new(cp.x, rc.y, rc.z),
                        CONSTRUCTION_RADIUS,
                        Palette::centre(),
                    );
                }
            }
            if c.side_view
                && let Ok((x, z)) = metrics.svic
            {
                let ic = Vec3::new(x as f32, cp.y, z as f32);
                self.include(ic);
                self.rod(cp, ic, CONSTRUCTION_RADIUS, Palette::side_view());
                self.sphere(ic, JOINT_RADIUS * 0.7, Palette::side_view());
            }
        }
        if let Some(rc) = roll_centre
            && (c.front_view || c.roll_axis)
        {
            self.sphere(rc, JOINT_RADIUS * 0.9, Palette::centre());
        }
        roll_centre
    }

    /// The ground grid (0.1 m, every fifth line darker) under the car, and the vehicle axes.
    fn grid_and_axes(&mut self) {
        let margin = 0.3;
        let step = 0.1;
        let (x0, x1) = ((self.min.x - margin) / step, (self.max.x + margin) / step);
        let (y0, y1) = ((self.min.y - margin) / step, (self.max.y + margin) / step);
        let (x0, x1, y0, y1) = (
            x0.floor() as i32,
            x1.ceil() as i32,
            y0.floor() as i32,
            y1.ceil() as i32,
        );
        let z = 0.0;
        for i in x0..=x1 {
            let color = if i % 5 == 0 {
                Palette::grid_major()
            } else {
                Palette::grid()
            };
            let x = i as f32 * step;
            self.line(
                Vec3::new(x, y0 as f32 * step, z),
                Vec3::new(x, y1 as f32 * step, z),
                color,
            );
        }
        for j in y0..=y1 {
            let color = if j % 5 == 0 {
                Palette::grid_major()
            } else {
                Palette::grid()
            };
            let y = j as f32 * step;
            self.line(
                Vec3::new(x0 as f32 * step, y, z),
                Vec3::new(x1 as f32 * step, y, z),
                color,
            );
        }
        let axis = 0.3;
        self.line(Vec3::ZERO, Vec3::X * axis, srgb(0.85, 0.1, 0.1));
        self.line(Vec3::ZERO, Vec3::Y * axis, srgb(0.1, 0.65, 0.1));
        self.line(Vec3::ZERO, Vec3::Z * axis, srgb(0.1, 0.2, 0.9));
    }
}

/// Top of the steer-axis line: a little above the highest knuckle point.
fn wc_top(corner: &PosedCorner) -> f32 {
    corner
        .points
        .iter()
        .map(|p| p.position.z as f32)
        .fold(corner.wheel_center.z as f32, f32::max)
        + 0.08
}

/// A right corner posed in the left frame, mirrored into the vehicle frame.
fn mirrored(mut corner: PosedCorner) -> PosedCorner {
    let m = |v: DVec3| DVec3::new(v.x, -v.y, v.z);
    for p in &mut corner.points {
        p.position = m(p.position);
    }
    for (a, b, _) in &mut corner.links {
        *a = m(*a);
        *b = m(*b);
    }
    for p in &mut corner.knuckle_points {
        *p = m(*p);
    }
    corner.wheel_center = m(corner.wheel_center);
    corner.spin_axis = m(corner.spin_axis);
    corner.contact_patch = m(corner.contact_patch);
    corner.spring = corner.spring.map(|(a, b)| (m(a), m(b)));
    corner.damper = corner.damper.map(|(a, b)| (m(a), m(b)));
    corner
}
