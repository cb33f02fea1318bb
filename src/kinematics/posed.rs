//! Where every part of a corner is at a solved state: what the 3D view draws and picks.
//! Positions in the corner's LEFT frame (m); the caller mirrors a right corner back.

use glam::DVec3;

use super::corner::CornerModel;
use super::metrics::lower_end;
use super::points::PointId;
use super::solver::CornerState;

/// What a link is, for drawing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkKind {
    /// A control-arm leg or a multi-link rod.
    Link,
    /// The tie rod or toe link.
    SteerLink,
    /// The MacPherson strut, lower point to top mount.
    Strut,
}

/// A hardpoint where it is now.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PosedPoint {
    pub id: PointId,
    pub position: DVec3,
}

/// A posed corner: points, links, the knuckle's points, wheel, spring and damper.
#[derive(Clone, Debug, PartialEq)]
pub struct PosedCorner {
    pub points: Vec<PosedPoint>,
    pub links: Vec<(DVec3, DVec3, LinkKind)>,
    /// Knuckle-fixed points, for drawing the upright as a rigid frame.
    pub knuckle_points: Vec<DVec3>,
    pub wheel_center: DVec3,
    /// Unit spin axis, outboard.
    pub spin_axis: DVec3,
    pub contact_patch: DVec3,
    pub tyre_radius: f64,
    /// (upper, lower) ends.
    pub spring: Option<(DVec3, DVec3)>,
    pub damper: Option<(DVec3, DVec3)>,
}

impl CornerModel {
    /// Every part of the corner at `state`.
    pub fn posed(&self, state: &CornerState) -> PosedCorner {
        let pose = &state.pose;
        let mut points = Vec::with_capacity(16);
        let mut links = Vec::with_capacity(6);
        let mut knuckle_points = Vec::with_capacity(6);
        let push = |points: &mut Vec<PosedPoint>, id, position| {
            if !points.iter().any(|p: &PosedPoint| p.id == id) {
                points.push(PosedPoint { id, position });
            }
        };
        for rod in &self.rods {
            let inner = if rod.rack_driven {
                rod.body + DVec3::Y * state.input.rack
            } else {
                rod.body
            };
            let outer = pose.point(rod.knuckle);
            let [inner_point, outer_point] = rod.ends;
            push(&mut points, inner_point, inner);
            push(&mut points, outer_point, outer);
            if !knuckle_points.contains(&outer) {
                knuckle_points.push(outer);
            }
            let kind = if rod.rack_driven {
                LinkKind::SteerLink
            } else {
                LinkKind::Link
            };
            links.push((inner, outer, kind));
        }
        if let Some(strut) = &self.strut_axis {
            let lower = pose.point(strut.lower);
            push(&mut points, PointId::StrutTop, strut.top);
            push(&mut points, PointId::StrutLower, lower);
            knuckle_points.push(lower);
            links.push((lower, strut.top, LinkKind::Strut));
        }
        let wheel_center = pose.point(self.wheel_center);
        push(&mut points, PointId::WheelCenter, wheel_center);
        knuckle_points.push(wheel_center);
        let ends = |strut: &super::corner::Strut| {
            let (lower, _) = lower_end(strut, state);
            (strut.upper, lower)
        };
        let spring = self.spring.as_ref().map(ends);
        if let Some((upper, lower)) = spring {
            push(&mut points, PointId::SpringUpper, upper);
            push(&mut points, PointId::SpringLower, lower);
        }
        // A MacPherson strut is its own damper: its points are already named.
        let damper = self.damper.as_ref().map(ends);
        if let (Some((upper, lower)), None) = (damper, &self.strut_axis) {
            push(&mut points, PointId::DamperUpper, upper);
            push(&mut points, PointId::DamperLower, lower);
        }
        PosedCorner {
            points,
            links,
            knuckle_points,
            wheel_center,
            spin_axis: pose.vector(self.spin_axis),
            contact_patch: self.contact_patch(pose),
            tyre_radius: self.tyre_radius,
            spring,
            damper,
        }
    }
}
