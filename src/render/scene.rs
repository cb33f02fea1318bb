//! What the 3D view shows, as plain data: instances of the unit sphere and cylinder, line
//! vertices, pickable points and labels. Built on the CPU from solved axles, so it is tested
//! without a GPU and drawn the same way on screen and offscreen.

use glam::{DVec3, Mat4, Quat, Vec3};

use crate::kinematics::corner_metrics::SteerAxis;
use crate::kinematics::{
    AxleModel, AxlePosition, CornerMetrics, LinkKind, PointId, PosedCorner, Side, SweepStep,
};
use crate::units::{m_to_mm, rad_to_deg};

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
    /// Steered (the rack off centre): the top-view Ackermann construction of the front axle.
    pub ackermann: bool,
}

impl Construction {
    /// What of the construction switched on a standard view can show (`None`: an orbited or
    /// iso view shows all of it): a front or rear view the front-view construction, the roll
    /// centres and the steer axis; a side view the side-view construction, the roll axis and
    /// the steer axis; a top view the Ackermann construction and the steer axis.
    pub fn in_view(self, view: Option<crate::render::StandardView>) -> Construction {
        use crate::render::StandardView::*;
        match view {
            Some(Front | Rear) => Construction {
                side_view: false,
                ackermann: false,
                ..self
            },
            Some(Side) => Construction {
                front_view: false,
                ackermann: false,
                ..self
            },
            Some(Top) => Construction {
                front_view: false,
                side_view: false,
                roll_axis: false,
                ..self
            },
            Some(Iso) | None => self,
        }
    }
}

/// A bushing to draw: where it is and its local x axis (vehicle frame, m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BushingMark {
    pub at: glam::DVec3,
    pub axis: glam::DVec3,
}

/// A subframe member (or one element of it) to draw: a tube between two points (vehicle
/// frame, m) of its diameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tube {
    pub a: glam::DVec3,
    pub b: glam::DVec3,
    pub diameter: f64,
}

/// What to draw and how.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneOptions {
    /// A subframe's tubes: a flexible one's members as posed (the design, a mode or the rig's
    /// deflection), a rigid one's frame through its mounts.
    pub tubes: Vec<Tube>,
    /// Bushings, drawn as short sleeves along their axes.
    pub bushings: Vec<BushingMark>,
    pub construction: Construction,
    pub selected: Option<PointRef>,
    pub hovered: Option<PointRef>,
    pub labels: bool,
    /// Leave out the wheels (to see the links in a side view).
    pub hide_wheels: bool,
    /// Draw the tyres as outlines (see-through; they hide nothing).
    pub outline_wheels: bool,
    /// Draw the tyres and rims translucent (they hide nothing).
    pub translucent_wheels: bool,
    /// Points of a constraint that cannot be met, drawn red and larger.
    pub flagged: [Option<PointRef>; 2],
    /// The sprung CG (vehicle frame, m), where the design gives it: marked in the side view
    /// with its 100 % anti lines drawn to it.
    pub cg: Option<DVec3>,
    /// Draw coarser meshes (while a point is dragged: the frame matters more than the facets).
    pub low_detail: bool,
}

/// A text label at a world position (drawn by the UI layer, which has fonts, and stamped
/// into `render`'s images; [`super::labels::place`] decides which are shown and where).
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub text: String,
    pub position: Vec3,
    pub kind: LabelKind,
}

/// What a label names: a hardpoint (never shown hidden or off screen), or a value of the
/// construction (an instant centre, the roll centre, an anti line: off screen it is pinned to
/// the frame's edge with an arrow toward it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LabelKind {
    Point(PointRef),
    Value,
}

/// What a construction mark is (the view draws it; tests check its geometry).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkKind {
    /// The ground the roll centre is measured from: through the axle's two contact patches.
    Ground,
    /// Front view: contact patch → front-view instant centre, on to the roll centre.
    PatchToCentre,
    /// Front view: an arm's outer joint (or the strut's top, perpendicular to the strut) → the
    /// instant centre.
    ArmToCentre,
    /// The front-view instant centre (a point: `from == to`).
    FrontViewCentre,
    /// The kinematic roll centre (a point).
    RollCentre,
    /// Side view: the reaction point (contact patch or wheel centre) → the side-view instant
    /// centre, braking.
    AntiBrakeLine,
    /// The same for drive (driven axles only).
    AntiDriveLine,
    /// Side view: from the braking reaction point, the line that would give 100 % anti.
    FullAntiLine,
    /// The side-view instant centre (a point).
    SideViewCentre,
    /// The sprung CG (a point).
    CentreOfGravity,
    /// Top view: a steered front wheel's axis, from its wheel centre to where it meets the
    /// rear axle's line (Ackermann: both meet there, at the turn centre).
    WheelAxisLine,
    /// Top view: the outer wheel's ideal (Ackermann) axis, from its centre to the turn centre.
    IdealOuterAxis,
    /// Top view: the rear axle's line, from beyond the outer side out to the turn centre.
    RearAxleLine,
    /// Top view: the turn centre, where the inner wheel's axis meets the rear axle's line (a
    /// point).
    TurnCentre,
    /// A multi-link knuckle's instant screw axis for wheel travel (no arms to extend): a
    /// stretch of it past the wheel centre's nearest point, `from` → `to`.
    ScrewAxis,
    /// Where that axis pierces the front-view plane through the contact patch (a point).
    ScrewAxisTrace,
    /// Front view: where an arm's inclined pivot axis pierces the transverse plane through its
    /// outer joint (a point): the arm's front-view line runs from the joint through it, which
    /// is why that line leaves the drawn arm.
    PivotPierce,
    /// Side view: an arm's outer joint (or the strut's top) → the side-view instant centre.
    SideArmToCentre,
}

/// A posed corner's point `id`, where it has one.
fn posed_point(corner: &PosedCorner, id: PointId) -> Option<Vec3> {
    corner
        .points
        .iter()
        .find(|p| p.id == id)
        .map(|p| v3(p.position))
}

/// Where the line through `front` and `rear` (a pivot axis) crosses the transverse plane
/// X = `x`; `None` for an axis (nearly) in such a plane.
fn pierce_transverse(front: Vec3, rear: Vec3, x: f32) -> Option<Vec3> {
    let d = rear - front;
    if d.x.abs() < 1e-3 * d.length() {
        return None;
    }
    Some(front + d * ((x - front.x) / d.x))
}

/// A construction line (or point) of one axle, in the vehicle frame (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mark {
    pub kind: MarkKind,
    pub axle: AxlePosition,
    /// The corner, for per-wheel marks; `None` for the axle's.
    pub side: Option<Side>,
    pub from: Vec3,
    pub to: Vec3,
}

/// A tyre as drawn, for hiding what is behind it: a solid cylinder.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wheel {
    pub centre: Vec3,
    /// Unit spin axis.
    pub axis: Vec3,
    pub radius: f32,
    pub half_width: f32,
}

impl Wheel {
    /// Whether the segment from `a` to `b` passes through the tyre (short of `b` by 1 mm, so
    /// a point on the tyre's surface is not hidden by it).
    pub fn blocks(&self, a: Vec3, b: Vec3) -> bool {
        let length = (b - a).length();
        if length < 1e-6 {
            return false;
        }
        let d = (b - a) / length;
        let end = length - 1e-3;
        let o = a - self.centre;
        // Along the axis: |(o + t d)·k| ≤ half width.
        let (oa, da) = (o.dot(self.axis), d.dot(self.axis));
        let (mut lo, mut hi) = (0.0f32, end);
        if da.abs() < 1e-9 {
            if oa.abs() > self.half_width {
                return false;
            }
        } else {
            let (t0, t1) = ((-self.half_width - oa) / da, (self.half_width - oa) / da);
            lo = lo.max(t0.min(t1));
            hi = hi.min(t0.max(t1));
        }
        // Across it: |o⊥ + t d⊥|² ≤ r².
        let (op, dp) = (o - self.axis * oa, d - self.axis * da);
        let (qa, qb, qc) = (
            dp.dot(dp),
            2.0 * op.dot(dp),
            op.dot(op) - self.radius * self.radius,
        );
        if qa < 1e-12 {
            if qc > 0.0 {
                return false;
            }
        } else {
            let disc = qb * qb - 4.0 * qa * qc;
            if disc < 0.0 {
                return false;
            }
            let root = disc.sqrt();
            lo = lo.max((-qb - root) / (2.0 * qa));
            hi = hi.min((-qb + root) / (2.0 * qa));
        }
        lo < hi
    }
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

impl<'a> PosedAxle<'a> {
    /// Solved axles at their kinematic poses (what `analysis::pose_axles` returns).
    pub fn kinematic(solved: &'a [(AxleModel, SweepStep)]) -> Vec<PosedAxle<'a>> {
        solved
            .iter()
            .map(|(model, step)| PosedAxle {
                model,
                step: *step,
                deflected: None,
            })
            .collect()
    }
}

/// Everything the renderer draws.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    pub spheres: Vec<Instance>,
    pub cylinders: Vec<Instance>,
    /// Flat plates (rockers): each a unit triangular prism mapped onto a triangle of the plate.
    pub plates: Vec<Instance>,
    /// Cylinders drawn see-through after the rest (translucent tyres): blended, no depth write.
    pub translucent: Vec<Instance>,
    pub lines: Vec<LineVertex>,
    /// Lines drawn over everything else (the construction, never hidden by a tyre).
    pub overlay: Vec<LineVertex>,
    pub pickable: Vec<Pickable>,
    pub labels: Vec<Label>,
    /// The construction geometry as drawn (also in `cylinders` and `lines`).
    pub marks: Vec<Mark>,
    /// The tyres as drawn solid (none when they are hidden or seen through).
    pub wheels: Vec<Wheel>,
    /// Every drawn corner's contact patch (vehicle left is +Y).
    pub patches: Vec<Vec3>,
    /// The ground: z = `ground[0]` + `ground[1]` y + `ground[2]` x, fitted through the drawn
    /// contact patches (in bump and roll the ground moves with them, as a rig's pads do).
    pub ground: [f32; 3],
    /// Bounding box of the car (not the grid, not far-off centres), for fitting the camera.
    pub min: Vec3,
    pub max: Vec3,
    /// The renderer draws coarser spheres and cylinders ([`SceneOptions::low_detail`]).
    pub low_detail: bool,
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
    /// The heave spring: magenta, apart from the corners' red coil-overs.
    fn heave_spring() -> [f32; 4] {
        srgb(0.80, 0.20, 0.62)
    }
    fn damper() -> [f32; 4] {
        srgb(0.18, 0.18, 0.20)
    }
    fn rod() -> [f32; 4] {
        srgb(0.80, 0.82, 0.85)
    }
    fn frame() -> [f32; 4] {
        srgb(0.62, 0.63, 0.66)
    }
    fn subframe() -> [f32; 4] {
        srgb(0.56, 0.47, 0.33)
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
    fn pushrod() -> [f32; 4] {
        srgb(0.55, 0.30, 0.70)
    }
    fn rocker() -> [f32; 4] {
        srgb(0.10, 0.55, 0.58)
    }
    fn bar() -> [f32; 4] {
        srgb(0.85, 0.70, 0.10)
    }
    fn shaft() -> [f32; 4] {
        srgb(0.40, 0.40, 0.44)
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
    /// The ideal axis and the rear axle's line: the steer axes' hue, paler.
    fn ideal_axis() -> [f32; 4] {
        srgb(0.78, 0.62, 0.86)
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
    fn ground() -> [f32; 4] {
        srgb(0.30, 0.30, 0.32)
    }
    fn arm_line() -> [f32; 4] {
        srgb(0.95, 0.55, 0.78)
    }
    fn drive_line() -> [f32; 4] {
        srgb(0.20, 0.45, 0.95)
    }
    fn full_anti() -> [f32; 4] {
        srgb(0.55, 0.55, 0.58)
    }
    fn grid() -> [f32; 4] {
        srgb(0.86, 0.87, 0.89)
    }
    fn grid_major() -> [f32; 4] {
        srgb(0.72, 0.73, 0.76)
    }
}

const JOINT_RADIUS: f32 = 0.014;
/// Arm legs and links: tubes of 22 mm.
const LINK_RADIUS: f32 = 0.011;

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

    /// A flat plate on the triangle a, b, c, `thickness` thick (m): the unit prism's triangle
    /// mapped onto the edges b − a and c − a, its thickness along their normal (so the map's
    /// determinant is positive and the faces keep their winding). A degenerate triangle: none.
    fn plate(&mut self, [a, b, c]: [Vec3; 3], thickness: f32, color: [f32; 4]) {
        let (e1, e2) = (b - a, c - a);
        let normal = e1.cross(e2);
        if !(normal.length() > 1e-8 && a.is_finite() && b.is_finite() && c.is_finite()) {
            return;
        }
        let m = glam::Mat4::from_cols(
            e1.extend(0.0),
            e2.extend(0.0),
            (normal.normalize() * thickness).extend(0.0),
            a.extend(1.0),
        );
        self.plates.push(Instance {
            world_from_unit: m.to_cols_array_2d(),
            color,
        });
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

    /// A coil spring from seat to seat: a helix of 6 turns, 35 mm in radius, of 8 mm wire,
    /// with the closed end coils flat on the seats.
    fn coil(&mut self, lower: Vec3, upper: Vec3, color: [f32; 4]) {
        let axis = upper - lower;
        let length = axis.length();
        if length < 1e-4 || !length.is_finite() {
            return;
        }
        let along = axis / length;
        let (u, w) = (
            along.any_orthonormal_vector(),
            along.cross(along.any_orthonormal_vector()),
        );
        let (turns, per_turn, radius) = (6usize, 14usize, 0.035f32);
        let at = |k: usize| {
            let t = k as f32 / per_turn as f32;
            let angle = t * std::f32::consts::TAU;
            lower
                + along * (length * t / turns as f32)
                + (u * angle.cos() + w * angle.sin()) * radius
        };
        for k in 0..turns * per_turn {
            self.rod(at(k), at(k + 1), 0.004, color);
        }
    }

    /// The pushrod and rocker (a plate from the pivot to each point it carries, on a short
    /// pin along its axis), the drop link and this side's half of the bar (its lever, and its
    /// tube along the axis to the centreline, or to the axis point of a T-bar), this side's half
    /// of the heave spring (to the centreline) and the half shaft.
    fn actuation(&mut self, corner: &PosedCorner) {
        if let Some((outer, inner)) = corner.pushrod {
            self.rod(v3(outer), v3(inner), 0.008, Palette::pushrod());
        }
        for (lever, colour, plate) in [
            (&corner.rocker, Palette::rocker(), true),
            (&corner.bar, Palette::bar(), false),
        ] {
            let Some(lever) = lever else { continue };
            let (pivot, along) = (v3(lever.axis.0), v3(lever.axis.1));
            let axis = (along - pivot).normalize_or_zero();
            self.rod(pivot - axis * 0.02, pivot + axis * 0.02, 0.012, colour);
            for p in &lever.carried {
                // Each arm from the axis, square to it, so a lever off its pivot's plane reads.
                let p = v3(*p);
                let foot = pivot + axis * axis.dot(p - pivot);
                self.rod(foot, p, 0.007, colour);
            }
            for pair in lever.carried.windows(2) {
                self.rod(v3(pair[0]), v3(pair[1]), 0.005, colour);
            }
            if plate {
                self.rocker_plate(pivot, axis, &lever.carried);
            }
        }
        if let (Some((lower, upper)), Some(bar)) = (corner.drop_link, &corner.bar) {
            self.rod(v3(lower), v3(upper), 0.005, Palette::bar());
            let (pivot, along) = (v3(bar.axis.0), v3(bar.axis.1));
            let axis = (along - pivot).normalize_or_zero();
            // A U-bar's tube runs along its axis to the centreline; a T-bar's axis lies on it.
            if axis.y.abs() > 1e-3 && pivot.y.abs() > 1e-3 {
                let centre = pivot - axis * (pivot.y / axis.y);
                self.rod(pivot, centre, 0.008, Palette::bar());
            } else {
                self.rod(pivot, along, 0.008, Palette::bar());
            }
        }
        if let Some((pivot, end)) = corner.torsion_bar {
            // The bar, and the splined block that holds its far end to the body.
            let (pivot, end) = (v3(pivot), v3(end));
            let axis = (end - pivot).normalize_or_zero();
            self.rod(pivot, end, 0.009, Palette::spring());
            self.rod(
                end - axis * 0.012,
                end + axis * 0.012,
                0.018,
                Palette::frame(),
            );
        }
        if let Some(end) = corner.heave_end {
            let end = v3(end);
            self.coil(end, Vec3::new(end.x, 0.0, end.z), Palette::heave_spring());
        }
        if let Some((inner, outer)) = corner.shaft {
            self.rod(v3(inner), v3(outer), 0.012, Palette::shaft());
        }
    }

    /// The rocker as a plate at its real size: triangles from the pivot to each pair of the
    /// points it carries next to each other around its axis, 8 mm thick.
    fn rocker_plate(&mut self, pivot: Vec3, axis: Vec3, carried: &[glam::DVec3]) {
        let Some(first) = carried.first().map(|p| v3(*p)) else {
            return;
        };
        let across = |p: Vec3| {
            let d = p - pivot;
            d - axis * axis.dot(d)
        };
        let reference = across(first).normalize_or_zero();
        let angle = |p: Vec3| {
            let d = across(p);
            axis.dot(reference.cross(d)).atan2(reference.dot(d))
        };
        let mut points: Vec<Vec3> = carried.iter().map(|p| v3(*p)).collect();
        points.sort_by(|a, b| angle(*a).total_cmp(&angle(*b)));
        for pair in points.windows(2) {
            self.plate([pivot, pair[0], pair[1]], 0.008, Palette::rocker());
        }
    }

    /// A damper: its body (the lower 55 %, 22 mm in radius) and its piston rod (8 mm).
    fn damper(&mut self, lower: Vec3, upper: Vec3) {
        let split = lower + (upper - lower) * 0.55;
        self.rod(lower, split, 0.022, Palette::damper());
        self.rod(split, upper, 0.008, Palette::rod());
    }

    /// A simple pick-up frame between the body-side points of both corners: each arm's pivot
    /// axis, the uprights between the lower and upper arms' pivots, and cross members joining
    /// the left and right pivots.
    fn frame(&mut self, posed: &[(Side, PosedCorner); 2]) {
        let pairs = [
            (PointId::LcaFront, PointId::LcaRear),
            (PointId::UcaFront, PointId::UcaRear),
            (PointId::LcaFront, PointId::UcaFront),
            (PointId::LcaRear, PointId::UcaRear),
            (PointId::LcaFront, PointId::StrutTop),
        ];
        for (_, corner) in posed {
            for (a, b) in pairs {
                if let (Some(a), Some(b)) = (posed_point(corner, a), posed_point(corner, b)) {
                    self.rod(a, b, 0.005, Palette::frame());
                }
            }
        }
        for id in [
            PointId::LcaFront,
            PointId::LcaRear,
            PointId::UcaFront,
            PointId::UcaRear,
            PointId::StrutTop,
        ] {
            if let (Some(l), Some(r)) = (posed_point(&posed[0].1, id), posed_point(&posed[1].1, id))
            {
                self.rod(l, r, 0.005, Palette::frame());
            }
        }
    }

    /// A construction line, over the parts.
    fn overlay_line(&mut self, a: Vec3, b: Vec3, color: [f32; 4]) {
        if a.is_finite() && b.is_finite() {
            for position in [a, b] {
                self.overlay.push(LineVertex {
                    position: position.to_array(),
                    color,
                });
            }
        }
    }

    /// A dashed line over the parts (an arm's line to its instant centre, told apart from the
    /// solid patch lines by its dashes, not only its colour): dashes and gaps 20 mm each, at
    /// most 100 dashes (longer on a far-off centre's line).
    fn overlay_dashed(&mut self, a: Vec3, b: Vec3, color: [f32; 4]) {
        if !(a.is_finite() && b.is_finite()) {
            return;
        }
        let pieces = ((b - a).length() / 0.02).ceil().clamp(1.0, 200.0) as usize;
        for k in (0..pieces).step_by(2) {
            let (t0, t1) = (
                k as f32 / pieces as f32,
                ((k + 1) as f32 / pieces as f32).min(1.0),
            );
            self.overlay_line(a.lerp(b, t0), a.lerp(b, t1), color);
        }
    }

    /// A centre of the construction: a cross over the parts, 30 mm across.
    fn overlay_cross(&mut self, at: Vec3, color: [f32; 4]) {
        for d in [Vec3::X, Vec3::Y, Vec3::Z] {
            self.overlay_line(at - d * 0.015, at + d * 0.015, color);
        }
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
            low_detail: options.low_detail,
            ..Scene::default()
        };
        for t in &options.tubes {
            let (a, b) = (v3(t.a), v3(t.b));
            scene.rod(a, b, (t.diameter * 0.5) as f32, Palette::subframe());
            scene.include(a);
            scene.include(b);
        }
        for b in &options.bushings {
            let (at, axis) = (v3(b.at), v3(b.axis).normalize_or_zero());
            scene.rod(
                at - axis * 0.03,
                at + axis * 0.03,
                0.024,
                Palette::bushing(),
            );
        }
        let posed_axles: Vec<[(Side, PosedCorner); 2]> = axles
            .iter()
            .map(|axle| match axle.deflected {
                Some([left, right]) => [(Side::Left, left.clone()), (Side::Right, right.clone())],
                None => [
                    (Side::Left, axle.model.left().posed(&axle.step.state.left)),
                    (
                        Side::Right,
                        mirrored(axle.model.right().posed(&axle.step.state.right)),
                    ),
                ],
            })
            .collect();
        let patches: Vec<Vec3> = posed_axles
            .iter()
            .flatten()
            .map(|(_, c)| v3(c.contact_patch))
            .collect();
        scene.ground = ground_through(&patches);
        let mut roll_centres = Vec::new();
        for (axle, posed) in axles.iter().zip(&posed_axles) {
            for (side, corner) in posed {
                scene.corner(axle.model.position(), *side, corner, options);
            }
            scene.frame(posed);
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
                && let Some(rc) = scene.construction(axle, posed, options)
            {
                roll_centres.push(rc);
            }
            if axle.deflected.is_none()
                && options.construction.ackermann
                && axle.model.position() == AxlePosition::Front
            {
                scene.ackermann(axle, posed);
            }
        }
        if options.construction.roll_axis && roll_centres.len() == 2 {
            let (a, b) = (roll_centres[0], roll_centres[1]);
            let extend = (b - a) * 0.15;
            scene.overlay_line(a - extend, b + extend, Palette::centre());
        }
        if options.construction.side_view
            && let Some(cg) = options.cg
        {
            let cg = v3(cg);
            scene.sphere(cg, JOINT_RADIUS * 1.2, Palette::centre());
            scene.mark(MarkKind::CentreOfGravity, AxlePosition::Front, None, cg, cg);
            scene.value_label("CG".to_owned(), cg);
        }
        if !scene.min.is_finite() {
            scene.min = Vec3::splat(-1.0);
            scene.max = Vec3::splat(1.0);
        }
        scene.grid_and_axes();
        scene
    }

    fn mark(
        &mut self,
        kind: MarkKind,
        axle: AxlePosition,
        side: Option<Side>,
        from: Vec3,
        to: Vec3,
    ) {
        self.marks.push(Mark {
            kind,
            axle,
            side,
            from,
            to,
        });
    }

    /// A multi-link knuckle's instant screw axis for wheel travel (`state`'s twist, in the
    /// corner's left frame; `mirror` −1 for the right corner): r = (ω × v0)/|ω|² along ω
    /// (`Twist::screw_axis`), drawn 0.6 m either side of the point nearest the wheel centre,
    /// with its trace in the front-view plane through the contact patch.
    fn screw_axis(
        &mut self,
        position: AxlePosition,
        side: Side,
        corner: &PosedCorner,
        state: &crate::kinematics::CornerState,
        mirror: f32,
    ) {
        let Some((point, direction)) = state.per_travel.screw_axis(1e-9) else {
            return;
        };
        let flip = |v: glam::DVec3| Vec3::new(v.x as f32, v.y as f32 * mirror, v.z as f32);
        let (point, direction) = (flip(point), flip(direction));
        let wc = v3(corner.wheel_center);
        let nearest = point + direction * direction.dot(wc - point);
        let (from, to) = (nearest - direction * 0.6, nearest + direction * 0.6);
        self.overlay_line(from, to, Palette::arm_line());
        self.mark(MarkKind::ScrewAxis, position, Some(side), from, to);
        let x_cp = corner.contact_patch.x as f32;
        if direction.x.abs() > 1e-3 {
            let trace = point + direction * ((x_cp - point.x) / direction.x);
            if (trace - wc).length() < 20.0 {
                self.overlay_cross(trace, Palette::arm_line());
                self.mark(MarkKind::ScrewAxisTrace, position, Some(side), trace, trace);
            }
        }
    }

    fn value_label(&mut self, text: String, position: Vec3) {
        if position.is_finite() {
            self.labels.push(Label {
                text,
                position,
                kind: LabelKind::Value,
            });
        }
    }

    /// The road's roll in the vehicle frame (rad, about +X): the slope of the fitted ground
    /// across the car (0 unless the axle is rolled, or where it is rounding), what
    /// [`Camera::road_roll`] turns the view by.
    ///
    /// [`Camera::road_roll`]: crate::render::camera::Camera::road_roll
    pub fn road_roll(&self) -> f32 {
        // Below 1e-5 rad (0.0006°) a slope is the rounding of two equal pad heights: none.
        let roll = self.ground[1].atan();
        if roll.abs() < 1e-5 { 0.0 } else { roll }
    }

    /// The ground's height at (x, y).
    pub fn ground_z(&self, x: f32, y: f32) -> f32 {
        self.ground[0] + self.ground[1] * y + self.ground[2] * x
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
            self.coil(v3(lower), v3(upper), Palette::spring());
        }
        if let Some((upper, lower)) = corner.damper {
            self.damper(v3(lower), v3(upper));
        }
        self.actuation(corner);
        self.wheel(corner, options);
        self.points(axle, side, corner, options);
    }

    /// The wheel: a tyre of the loaded radius and a rim proud of both faces (solid, translucent
    /// or as outlines, as `options` says), its extent and its contact patch included in the box.
    fn wheel(&mut self, corner: &PosedCorner, options: &SceneOptions) {
        let wc = v3(corner.wheel_center);
        let spin = v3(corner.spin_axis).normalize_or_zero();
        let radius = corner.tyre_radius as f32;
        let tyre_width = corner.tyre_width as f32;
        let half = spin * (tyre_width * 0.5);
        if !options.hide_wheels && options.outline_wheels {
            // See-through: each face's tyre and rim circles, and the tread's edges.
            let (u, w) = (
                spin.any_orthonormal_vector(),
                spin.cross(spin.any_orthonormal_vector()),
            );
            let at = |face: Vec3, r: f32, k: usize| {
                let t = k as f32 / 36.0 * std::f32::consts::TAU;
                wc + face + (u * t.cos() + w * t.sin()) * r
            };
            for face in [-half, half] {
                for r in [radius, radius * 0.62] {
                    for k in 0..36 {
                        let (a, b) = (at(face, r, k), at(face, r, k + 1));
                        self.line(a, b, Palette::tyre());
                    }
                }
            }
            for k in (0..36).step_by(6) {
                let (a, b) = (at(-half, radius, k), at(half, radius, k));
                self.line(a, b, Palette::tyre());
            }
        } else if !options.hide_wheels && options.translucent_wheels {
            let glass = |mut c: [f32; 4], alpha: f32| {
                c[3] = alpha;
                c
            };
            for (length, r, color) in [
                (1.0, radius, glass(Palette::tyre(), 0.28)),
                (1.04, radius * 0.62, glass(Palette::rim(), 0.22)),
            ] {
                if let Some(m) = cylinder_between(wc - half * length, wc + half * length, r) {
                    self.translucent.push(Instance {
                        world_from_unit: m.to_cols_array_2d(),
                        color,
                    });
                }
            }
        } else if !options.hide_wheels {
            self.wheels.push(Wheel {
                centre: wc,
                axis: spin,
                radius,
                half_width: tyre_width * 0.5,
            });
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
        self.patches.push(v3(corner.contact_patch));
    }

    /// The corner's hardpoints as pickable spheres (flagged, selected and hovered ones larger),
    /// labelled with their axle where labels are on.
    fn points(
        &mut self,
        axle: AxlePosition,
        side: Side,
        corner: &PosedCorner,
        options: &SceneOptions,
    ) {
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
            if options.labels || options.selected == Some(id) || options.hovered == Some(id) {
                self.labels.push(Label {
                    // Named with its axle: `front damper_upper` and `rear damper_upper` differ.
                    text: format!("{} {}", id.axle.name(), point.id.name()),
                    position,
                    kind: LabelKind::Point(id),
                });
            }
        }
    }

    /// Draws the construction geometry of one axle; returns its roll centre (3-D) if defined.
    ///
    /// Front view (docs/definitions.md, "instant centres", "kinematic roll centre"): each contact
    /// patch, its FVIC and the roll centre lie on one line, drawn from the patch through both;
    /// the arms' outer joints (the MacPherson's strut top, the line there perpendicular to the
    /// strut) are joined to the FVIC. Side view: the reaction point (contact patch, or wheel
    /// centre for inboard brakes and half-shaft drive) to the SVIC, whose slope gives the anti
    /// percentage, and the line of 100 %: tan θ = h / (share × L). Far-off centres do not
    /// enlarge the car's box; the view pins their labels to its edge.
    fn construction(
        &mut self,
        axle: &PosedAxle<'_>,
        posed: &[(Side, PosedCorner); 2],
        options: &SceneOptions,
    ) -> Option<Vec3> {
        let position = axle.model.position();
        let m = &axle.step.metrics;
        let sides = [
            (&m.left, &posed[0].1, Side::Left, 1.0f32),
            (&m.right, &posed[1].1, Side::Right, -1.0f32),
        ];
        let (cp_l, cp_r) = (v3(posed[0].1.contact_patch), v3(posed[1].1.contact_patch));
        // The ground the roll centre height is measured from: through both contact patches.
        let across = (cp_r - cp_l).normalize_or_zero();
        self.overlay_line(
            cp_l - across * 0.25,
            cp_r + across * 0.25,
            Palette::ground(),
        );
        self.mark(MarkKind::Ground, position, None, cp_l, cp_r);
        // The roll centre from its Y and its height above that ground line (perpendicular to
        // it: in roll the line tilts): (P − cp_l)·n = h with n the line's upward unit normal.
        let cp_x = 0.5 * (cp_l.x + cp_r.x);
        let along = glam::Vec2::new(cp_r.y - cp_l.y, cp_r.z - cp_l.z).normalize_or_zero();
        let up = {
            let n = glam::Vec2::new(-along.y, along.x);
            if n.y < 0.0 { -n } else { n }
        };
        let at = |y: f32, h: f32| {
            let z = cp_l.z + (h - (y - cp_l.y) * up.x) / up.y.max(1e-6);
            Vec3::new(cp_x, y, z)
        };
        let roll_centre = match (m.axle.roll_centre_y, m.axle.roll_centre_z) {
            (Ok(y), Ok(h)) => Some(at(y as f32, h as f32)),
            (Err(_), Ok(h)) => Some(at(0.0, h as f32)),
            _ => None,
        };
        let c = options.construction;
        for (metrics, corner, side, mirror) in sides {
            let cp = v3(corner.contact_patch);
            if c.steer_axis
                && let Ok(axis) = metrics.steer_axis
            {
                self.steer_axis(&axis, cp, wc_top(corner), mirror);
            }
            if c.front_view {
                self.front_view(axle, corner, metrics, side, roll_centre);
            }
            if c.side_view {
                self.side_view(axle, corner, metrics, side, options.cg);
            }
        }
        if let Some(rc) = roll_centre
            && (c.front_view || c.roll_axis)
        {
            self.sphere(rc, JOINT_RADIUS * 0.9, Palette::centre());
            self.overlay_cross(rc, Palette::centre());
            self.mark(MarkKind::RollCentre, position, None, rc, rc);
            if let Ok(z) = m.axle.roll_centre_z {
                self.value_label(format!("{} RC {:.1} mm", position.name(), m_to_mm(z)), rc);
            }
        }
        roll_centre
    }

    /// The steering axis from the ground to the wheel's top, with its ground point marked.
    /// `axis` is in the corner's own frame (left-hand), `mirror` −1 puts it on the right.
    fn steer_axis(&mut self, axis: &SteerAxis, cp: Vec3, top: f32, mirror: f32) {
        let flip = |y: f64| y as f32 * mirror;
        let point = Vec3::new(axis.point.x as f32, flip(axis.point.y), axis.point.z as f32);
        let dir = Vec3::new(
            axis.direction.x as f32,
            flip(axis.direction.y),
            axis.direction.z as f32,
        );
        let to_ground = (cp.z - point.z) / dir.z;
        let to_top = (top - point.z) / dir.z;
        self.overlay_line(
            point + dir * to_ground,
            point + dir * to_top,
            Palette::steer_axis(),
        );
        self.sphere(
            point + dir * to_ground,
            JOINT_RADIUS * 0.6,
            Palette::steer_axis(),
        );
    }

    /// One side's front-view construction: the line from the contact patch through its FVIC
    /// and the roll centre, the arms' outer joints to the FVIC (or the screw axis where the
    /// corner has no arms), and the FVIC labelled with its swing arm.
    fn front_view(
        &mut self,
        axle: &PosedAxle<'_>,
        corner: &PosedCorner,
        metrics: &CornerMetrics,
        side: Side,
        roll_centre: Option<Vec3>,
    ) {
        let position = axle.model.position();
        let mirror = match side {
            Side::Left => 1.0f32,
            Side::Right => -1.0f32,
        };
        let cp = v3(corner.contact_patch);
        let point = |id: PointId| posed_point(corner, id);
        let ic = metrics
            .fvic
            .ok()
            .map(|(y, z)| Vec3::new(cp.x, y as f32 * mirror, z as f32));
        // From the patch through the FVIC and the roll centre, to the farther one.
        let far = [ic, roll_centre.map(|rc| Vec3::new(cp.x, rc.y, rc.z))]
            .into_iter()
            .flatten()
            .max_by(|a, b| (*a - cp).length().total_cmp(&(*b - cp).length()));
        if let Some(far) = far {
            self.overlay_line(cp, far, Palette::front_view());
            self.mark(MarkKind::PatchToCentre, position, Some(side), cp, far);
        }
        let Some(ic) = ic else {
            return;
        };
        self.sphere(ic, JOINT_RADIUS * 0.7, Palette::front_view());
        self.overlay_cross(ic, Palette::front_view());
        self.mark(MarkKind::FrontViewCentre, position, Some(side), ic, ic);
        for joint in [PointId::LcaOuter, PointId::UcaOuter, PointId::StrutTop] {
            if let Some(at) = point(joint) {
                self.overlay_dashed(at, ic, Palette::arm_line());
                self.mark(MarkKind::ArmToCentre, position, Some(side), at, ic);
            }
        }
        use PointId::*;
        for [front, rear, outer] in [[LcaFront, LcaRear, LcaOuter], [UcaFront, UcaRear, UcaOuter]] {
            if let (Some(f), Some(r), Some(joint)) = (point(front), point(rear), point(outer))
                && let Some(at) = pierce_transverse(f, r, joint.x)
            {
                self.overlay_cross(at, Palette::arm_line());
                self.mark(MarkKind::PivotPierce, position, Some(side), at, at);
            }
        }
        if axle.model.left().strut_axis().is_none() && point(PointId::LcaOuter).is_none() {
            let state = match side {
                Side::Left => &axle.step.state.left,
                Side::Right => &axle.step.state.right,
            };
            self.screw_axis(position, side, corner, state, mirror);
        }
        // One label where the two sides mirror each other (to the label's 1 mm), each side's
        // named where they differ (in roll).
        let m = &axle.step.metrics;
        let mirrored = match (m.left.fvsa, m.right.fvsa) {
            (Ok(l), Ok(r)) => (m_to_mm(l) - m_to_mm(r)).abs() < 0.5,
            _ => false,
        };
        if let Ok(fvsa) = metrics.fvsa {
            let fvsa = m_to_mm(fvsa);
            let axle = position.name();
            match (mirrored, side) {
                (true, Side::Left) => {
                    self.value_label(format!("{axle} IC: swing arm {fvsa:.0} mm"), ic)
                }
                (true, Side::Right) => {}
                (false, _) => self.value_label(
                    format!("{axle} {} IC: swing arm {fvsa:.0} mm", side.name()),
                    ic,
                ),
            }
        }
    }

    /// The top-view Ackermann construction of a steered front axle: each wheel's axis from its
    /// centre to the rear axle's line (X = −wheelbase); the turn centre where the inner wheel's
    /// axis meets that line, the line drawn out to it, and the outer wheel's ideal axis through
    /// it (`cot δo − cot δi = t / l`, docs/definitions.md); each wheel named with its steer
    /// angle, the outer with its ideal beside it, and the turn centre with its distance from
    /// the rear axle's centre (a label off screen is pinned to the frame's edge with an arrow
    /// toward it).
    fn ackermann(&mut self, axle: &PosedAxle<'_>, posed: &[(Side, PosedCorner); 2]) {
        let m = &axle.step.metrics.axle;
        if (m.steer_left.abs() + m.steer_right.abs()) < 1e-4 {
            return;
        }
        let rear_x = -(axle.model.context().wheelbase as f32);
        // Where a wheel's axis (from its centre along the spin axis, in plan) reaches the rear
        // axle's line; beyond 50 m (nearly straight ahead) it is cut there.
        let on_rear_line = |corner: &PosedCorner| {
            let (wc, spin) = (v3(corner.wheel_center), v3(corner.spin_axis));
            (spin.x.abs() >= 1e-6).then(|| {
                let t = ((rear_x - wc.x) / spin.x).clamp(-50.0, 50.0);
                Vec3::new(wc.x + t * spin.x, wc.y + t * spin.y, wc.z)
            })
        };
        let turning_left = m.steer_left + m.steer_right > 0.0;
        let (inner_side, inner, outer) = if turning_left {
            (Side::Left, m.steer_left, m.steer_right)
        } else {
            (Side::Right, -m.steer_right, -m.steer_left)
        };
        let mut turn_centre = None;
        for (side, corner) in posed {
            let wc = v3(corner.wheel_center);
            let Some(meet) = on_rear_line(corner) else {
                continue;
            };
            let reached = (meet.x - rear_x).abs() < 1e-3;
            self.overlay_line(wc, meet, Palette::steer_axis());
            self.mark(
                MarkKind::WheelAxisLine,
                AxlePosition::Front,
                Some(*side),
                wc,
                meet,
            );
            let text = if *side == inner_side {
                // Nearly straight ahead the axis is cut short of the line: no turn centre.
                turn_centre = reached.then_some(meet);
                format!("inner {:.2} deg", rad_to_deg(inner))
            } else {
                let ideal = m
                    .ackermann_ideal_outer
                    .map_or(String::new(), |o| format!(" (ideal {:.2})", rad_to_deg(o)));
                format!("outer {:.2} deg{ideal}", rad_to_deg(outer))
            };
            self.value_label(text, wc + Vec3::X * 0.25);
        }
        let Some(centre) = turn_centre else { return };
        let outer_corner = posed.iter().find(|(side, _)| *side != inner_side);
        if let Some((side, corner)) = outer_corner {
            let wc = v3(corner.wheel_center);
            self.overlay_line(wc, centre, Palette::ideal_axis());
            self.mark(
                MarkKind::IdealOuterAxis,
                AxlePosition::Front,
                Some(*side),
                wc,
                centre,
            );
            // The rear axle's line, from beyond the outer wheel's side out to the turn centre.
            let far = Vec3::new(rear_x, -centre.y.signum() * wc.y.abs(), centre.z);
            self.overlay_line(far, centre, Palette::ideal_axis());
            self.mark(
                MarkKind::RearAxleLine,
                AxlePosition::Front,
                None,
                far,
                centre,
            );
        }
        self.overlay_cross(centre, Palette::steer_axis());
        self.mark(
            MarkKind::TurnCentre,
            AxlePosition::Front,
            None,
            centre,
            centre,
        );
        self.value_label(format!("turn centre {:.1} m", centre.y.abs()), centre);
    }

    /// The side view of one corner: reaction point → SVIC for braking (and drive, where the
    /// axle is driven), the 100 % line, the SVIC labelled with the anti percentages.
    fn side_view(
        &mut self,
        axle: &PosedAxle<'_>,
        corner: &PosedCorner,
        metrics: &crate::kinematics::CornerMetrics,
        side: Side,
        cg: Option<DVec3>,
    ) {
        use crate::kinematics::{Brakes, Drive};
        let position = axle.model.position();
        let context = axle.model.context();
        let Ok((x, z)) = metrics.svic else {
            return;
        };
        let (cp, wc) = (v3(corner.contact_patch), v3(corner.wheel_center));
        let ic = Vec3::new(x as f32, cp.y, z as f32);
        self.sphere(ic, JOINT_RADIUS * 0.7, Palette::side_view());
        self.overlay_cross(ic, Palette::side_view());
        self.mark(MarkKind::SideViewCentre, position, Some(side), ic, ic);
        // The arms' side-view lines: each outer joint (the strut's top) to the SVIC.
        for joint in [PointId::LcaOuter, PointId::UcaOuter, PointId::StrutTop] {
            if let Some(at) = posed_point(corner, joint) {
                self.overlay_dashed(at, ic, Palette::arm_line());
                self.mark(MarkKind::SideArmToCentre, position, Some(side), at, ic);
            }
        }
        let (toward_other, brake_name, drive_name) = match position {
            AxlePosition::Front => (-1.0f32, "anti-dive", "anti-lift (drive)"),
            AxlePosition::Rear => (1.0f32, "anti-lift", "anti-squat"),
        };
        let brake_point = match context.brakes {
            Brakes::Outboard => cp,
            Brakes::Inboard => wc,
        };
        self.overlay_line(brake_point, ic, Palette::side_view());
        self.mark(
            MarkKind::AntiBrakeLine,
            position,
            Some(side),
            brake_point,
            ic,
        );
        let mut text = String::new();
        if let Ok(anti) = metrics.anti_brake {
            text = format!("{} {brake_name} {:.0} %", position.name(), anti * 100.0);
        }
        let drive_point = match context.drive {
            Drive::None => None,
            Drive::HalfShaft => Some(wc),
            Drive::SolidAxle => Some(cp),
        };
        if let Some(r) = drive_point {
            if r != brake_point {
                self.overlay_line(r, ic, Palette::drive_line());
            }
            self.mark(MarkKind::AntiDriveLine, position, Some(side), r, ic);
            if let Ok(anti) = metrics.anti_drive {
                text.push_str(&format!(", {drive_name} {:.0} %", anti * 100.0));
            }
        }
        // 100 %: tan θ = h / (share × L), drawn toward the other axle to the CG's station (or
        // half the wheelbase).
        let (h, l, share) = (
            context.cg_height as f32,
            context.wheelbase as f32,
            context.brake_share as f32,
        );
        if share > 1e-6 && l > 0.0 && h > 0.0 {
            let run = cg.map_or(0.5 * l, |g| (g.x as f32 - brake_point.x).abs().max(0.1));
            let end = brake_point + Vec3::new(toward_other * run, 0.0, run * h / (share * l));
            self.overlay_line(brake_point, end, Palette::full_anti());
            self.mark(
                MarkKind::FullAntiLine,
                position,
                Some(side),
                brake_point,
                end,
            );
        }
        if side == Side::Left && !text.is_empty() {
            self.value_label(text, ic);
        }
    }

    /// The ground grid (0.1 m, every fifth line darker) under the car on the fitted ground,
    /// and the vehicle axes just above it (so they never fight the grid for depth).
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
        let on_ground = |scene: &Scene, x: f32, y: f32| Vec3::new(x, y, scene.ground_z(x, y));
        let shade = |i: i32| {
            if i % 5 == 0 {
                Palette::grid_major()
            } else {
                Palette::grid()
            }
        };
        let (ya, yb) = (y0 as f32 * step, y1 as f32 * step);
        let (xa, xb) = (x0 as f32 * step, x1 as f32 * step);
        for i in x0..=x1 {
            let x = i as f32 * step;
            let (a, b) = (on_ground(self, x, ya), on_ground(self, x, yb));
            self.line(a, b, shade(i));
        }
        for j in y0..=y1 {
            let y = j as f32 * step;
            let (a, b) = (on_ground(self, xa, y), on_ground(self, xb, y));
            self.line(a, b, shade(j));
        }
        let axis = 0.3;
        let origin = on_ground(self, 0.0, 0.0) + Vec3::Z * 0.002;
        self.line(origin, origin + Vec3::X * axis, srgb(0.85, 0.1, 0.1));
        self.line(origin, origin + Vec3::Y * axis, srgb(0.1, 0.65, 0.1));
        self.line(origin, origin + Vec3::Z * axis, srgb(0.1, 0.2, 0.9));
    }
}

/// The plane z = a + b y + c x through the contact patches by least squares: level at the
/// patches' height for one axle in bump, tilted with the patches in roll; with the patches of
/// one axle only, no slope in x. The design-position ground (z = 0) where there are none.
fn ground_through(patches: &[Vec3]) -> [f32; 3] {
    if patches.is_empty() {
        return [0.0; 3];
    }
    let n = patches.len() as f64;
    let mean = patches.iter().fold(DVec3::ZERO, |s, p| s + p.as_dvec3()) / n;
    // Centred normal equations in (y, x): [Syy Syx; Sxy Sxx] (b, c) = (Syz, Sxz).
    let (mut syy, mut sxy, mut sxx, mut syz, mut sxz) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for p in patches {
        let d = p.as_dvec3() - mean;
        syy += d.y * d.y;
        sxy += d.x * d.y;
        sxx += d.x * d.x;
        syz += d.y * d.z;
        sxz += d.x * d.z;
    }
    let det = syy * sxx - sxy * sxy;
    let (b, c) = if det.abs() > 1e-9 * (syy * sxx).max(1e-12) && sxx > 1e-6 {
        ((syz * sxx - sxz * sxy) / det, (syy * sxz - sxy * syz) / det)
    } else if syy > 1e-9 {
        (syz / syy, 0.0)
    } else {
        (0.0, 0.0)
    };
    let a = mean.z - b * mean.y - c * mean.x;
    [a as f32, b as f32, c as f32]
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
    corner.pushrod = corner.pushrod.map(|(a, b)| (m(a), m(b)));
    corner.drop_link = corner.drop_link.map(|(a, b)| (m(a), m(b)));
    corner.shaft = corner.shaft.map(|(a, b)| (m(a), m(b)));
    corner.heave_end = corner.heave_end.map(m);
    corner.torsion_bar = corner.torsion_bar.map(|(a, b)| (m(a), m(b)));
    for lever in [&mut corner.rocker, &mut corner.bar].into_iter().flatten() {
        lever.axis = (m(lever.axis.0), m(lever.axis.1));
        for p in &mut lever.carried {
            *p = m(*p);
        }
    }
    corner
}
