//! Where every part of a corner is at a solved state: what the 3D view draws and picks.
//! Positions in the corner's LEFT frame (m); the caller mirrors a right corner back.

use glam::DVec3;

use super::actuation::LeverState;
use super::corner::CornerModel;
use super::corner_state::CornerState;
use super::links::{Carrier, Strut};
use super::points::PointId;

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
    /// The tyre's section width (m): its size's, or 200 mm where the design gives none.
    pub tyre_width: f64,
    /// (upper, lower) ends.
    pub spring: Option<(DVec3, DVec3)>,
    pub damper: Option<(DVec3, DVec3)>,
    /// The pushrod (outer, inner) and the rocker: its pivot axis (two points) and the points
    /// it carries (pushrod end, spring, damper, drop link, heave spring ends).
    pub pushrod: Option<(DVec3, DVec3)>,
    pub rocker: Option<PosedLever>,
    /// The drop link (lower, upper) and this side's bar lever.
    pub drop_link: Option<(DVec3, DVec3)>,
    pub bar: Option<PosedLever>,
    /// The half shaft (inner CV, outer CV).
    pub shaft: Option<(DVec3, DVec3)>,
    /// This corner's heave-spring end.
    pub heave_end: Option<DVec3>,
    /// A torsion bar along the rocker axis: from the rocker's pivot to `rocker_axis` (or 60 mm
    /// along the axis where that point is not given).
    pub torsion_bar: Option<(DVec3, DVec3)>,
}

/// A lever as drawn: its axis (the pivot and a second point along it), the points it carries.
#[derive(Clone, Debug, PartialEq)]
pub struct PosedLever {
    pub axis: (DVec3, DVec3),
    pub carried: Vec<DVec3>,
}

/// A posed corner's named points, each once (the first position given wins).
struct NamedPoints(Vec<PosedPoint>);

impl NamedPoints {
    fn push(&mut self, id: PointId, position: DVec3) {
        if !self.0.iter().any(|p| p.id == id) {
            self.0.push(PosedPoint { id, position });
        }
    }
}

/// The actuation as drawn: pushrod, rocker, drop link, bar lever and heave-spring end.
struct PosedActuation {
    pushrod: Option<(DVec3, DVec3)>,
    rocker: Option<PosedLever>,
    drop_link: Option<(DVec3, DVec3)>,
    bar: Option<PosedLever>,
    heave_end: Option<DVec3>,
}

impl CornerModel {
    /// Every part of the corner at `state`.
    pub fn posed(&self, state: &CornerState) -> PosedCorner {
        let pose = &state.pose;
        let mut points = NamedPoints(Vec::with_capacity(16));
        let (links, mut knuckle_points) = self.posed_links(state, &mut points);
        let wheel_center = pose.point(self.wheel_center);
        points.push(PointId::WheelCenter, wheel_center);
        knuckle_points.push(wheel_center);
        // A lever that cannot be assembled here is drawn where it was at the design position.
        let levers = self.levers(state);
        let at = |carrier: &Carrier, p: DVec3| levers.carried(carrier, p).map_or(p, |m| m.0);
        let ends = |strut: &Strut| (strut.upper, at(&strut.mount, strut.lower));
        let spring = self.spring.as_ref().map(ends);
        if let Some((upper, lower)) = spring {
            points.push(PointId::SpringUpper, upper);
            points.push(PointId::SpringLower, lower);
        }
        // A MacPherson strut is its own damper: its points are already named.
        let damper = self.damper.as_ref().map(ends);
        if let (Some((upper, lower)), None) = (damper, &self.strut_axis) {
            points.push(PointId::DamperUpper, upper);
            points.push(PointId::DamperLower, lower);
        }
        let actuation = self.posed_actuation(&at, levers.rocker.ok(), levers.bar.ok(), &mut points);
        let shaft = self.shaft.as_ref().map(|s| {
            let outer = pose.point(s.outer);
            points.push(PointId::CvInner, s.inner);
            points.push(PointId::CvOuter, outer);
            (s.inner, outer)
        });
        let torsion_bar = self
            .rocker
            .as_ref()
            .filter(|_| self.torsion_bar)
            .map(|r| (r.pivot, r.axis_point.unwrap_or(r.pivot + r.axis * 0.06)));
        PosedCorner {
            torsion_bar,
            pushrod: actuation.pushrod,
            rocker: actuation.rocker,
            drop_link: actuation.drop_link,
            bar: actuation.bar,
            shaft,
            heave_end: actuation.heave_end,
            points: points.0,
            links,
            knuckle_points,
            wheel_center,
            spin_axis: pose.vector(self.spin_axis),
            contact_patch: self.contact_patch(pose),
            tyre_radius: self.tyre_radius,
            tyre_width: self.tyre_width,
            spring,
            damper,
        }
    }

    /// The rods (links and tie rod, the rack moving a steering link's inner end) and a
    /// MacPherson strut as drawn, and the knuckle points they reach.
    fn posed_links(
        &self,
        state: &CornerState,
        points: &mut NamedPoints,
    ) -> (Vec<(DVec3, DVec3, LinkKind)>, Vec<DVec3>) {
        let pose = &state.pose;
        let mut links = Vec::with_capacity(6);
        let mut knuckle_points = Vec::with_capacity(6);
        for rod in &self.rods {
            let inner = if rod.rack_driven {
                rod.body + DVec3::Y * state.input.rack
            } else {
                rod.body
            };
            let outer = pose.point(rod.knuckle);
            let [inner_point, outer_point] = rod.ends;
            points.push(inner_point, inner);
            points.push(outer_point, outer);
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
            points.push(PointId::StrutTop, strut.top);
            points.push(PointId::StrutLower, lower);
            knuckle_points.push(lower);
            links.push((lower, strut.top, LinkKind::Strut));
        }
        (links, knuckle_points)
    }

    /// Pushrod, rocker, drop link, bar lever and heave end at the levers' states (`None`: the
    /// design position); `at` places a point on its carrier.
    fn posed_actuation(
        &self,
        at: &dyn Fn(&Carrier, DVec3) -> DVec3,
        rocker_state: Option<LeverState>,
        bar_state: Option<LeverState>,
        points: &mut NamedPoints,
    ) -> PosedActuation {
        let rocker_at = rocker_state.unwrap_or(LeverState::DESIGN);
        let pushrod = self.rocker.as_ref().map(|r| {
            let outer = at(&r.driver_on, r.driver);
            let inner = r.carry(r.tip, &rocker_at).0;
            points.push(PointId::PushrodOuter, outer);
            points.push(PointId::PushrodInner, inner);
            points.push(PointId::RockerPivot, r.pivot);
            if let Some(a) = r.axis_point {
                points.push(PointId::RockerAxis, a);
            }
            (outer, inner)
        });
        let drop_link = self.bar.as_ref().map(|b| {
            let lower = at(&b.driver_on, b.driver);
            let bar_at = bar_state.unwrap_or(LeverState::DESIGN);
            let upper = b.carry(b.tip, &bar_at).0;
            points.push(PointId::ArbLinkLower, lower);
            points.push(PointId::ArbLinkUpper, upper);
            points.push(PointId::ArbPivot, b.pivot);
            if let Some(a) = b.axis_point {
                points.push(PointId::ArbAxis, a);
            }
            (lower, upper)
        });
        let bar = self
            .bar
            .as_ref()
            .zip(drop_link)
            .map(|(b, (_, upper))| PosedLever {
                axis: (b.pivot, b.pivot + b.axis * 0.05),
                carried: vec![upper],
            });
        let heave_end = self.heave_end.map(|h| at(&Carrier::Rocker, h));
        if let Some(h) = heave_end {
            points.push(PointId::HeaveLeft, h);
        }
        let rocker = self.rocker.as_ref().zip(pushrod).map(|(r, (_, inner))| {
            let mut carried = vec![inner];
            for strut in [&self.spring, &self.damper].into_iter().flatten() {
                if strut.mount == Carrier::Rocker {
                    carried.push(at(&Carrier::Rocker, strut.lower));
                }
            }
            if let (Some(b), Some((lower, _))) = (&self.bar, drop_link)
                && b.driver_on == Carrier::Rocker
            {
                carried.push(lower);
            }
            carried.extend(heave_end);
            PosedLever {
                axis: (r.pivot, r.pivot + r.axis * 0.03),
                carried,
            }
        });
        PosedActuation {
            pushrod,
            rocker,
            drop_link,
            bar,
            heave_end,
        }
    }
}
