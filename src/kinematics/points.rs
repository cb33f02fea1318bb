//! The one table of hardpoints: every point's identity ([`PointId`]), its name in files, CSVs,
//! the UI and messages (docs/definitions.md "Hardpoint names"), the part it belongs to and whether
//! it is fixed to the body. Nothing else spells a point's name.
//!
//! Points are declared in the alphabetical order of their names, so iterating [`PointId::ALL`]
//! (and so a [`Hardpoints`] table) gives files and tables a stable, name-sorted order.

use glam::DVec3;

/// A part of a corner that hardpoints belong to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Part {
    /// The lower control arm (its two inner pivots and its outer ball joint).
    LowerArm,
    /// The upper control arm.
    UpperArm,
    /// The tie rod (its inner end rides on the rack).
    Steering,
    /// The knuckle (upright): the wheel centre.
    Knuckle,
    /// The MacPherson strut: the top mount and the strut axis point on the knuckle.
    Strut,
    /// Link N (1 to 5) of a five-link.
    Link(u8),
    Spring,
    Damper,
    /// The anti-roll bar: drop link ends, pivot and axis.
    AntiRollBar,
    /// The half shaft: the CV joint centres.
    DriveShaft,
    /// Race-car actuation: the pushrod or pullrod.
    Pushrod,
    /// Race-car actuation: the rocker (bell crank) and its pivot axis.
    Rocker,
    /// The heave (third) spring between the two rockers.
    HeaveSpring,
    /// The axle's subframe (carries points named in the design).
    Subframe,
}

impl Part {
    /// Where the part comes in a table of hardpoints: lower arm, upper arm, steering, knuckle,
    /// strut, links 1 to 5, spring, damper, then the optional parts.
    pub fn table_order(self) -> u8 {
        match self {
            Part::LowerArm => 0,
            Part::UpperArm => 1,
            Part::Steering => 2,
            Part::Knuckle => 3,
            Part::Strut => 4,
            Part::Link(n) => 5 + n.min(9),
            Part::Spring => 20,
            Part::Damper => 21,
            Part::AntiRollBar => 22,
            Part::DriveShaft => 23,
            Part::Pushrod => 24,
            Part::Rocker => 25,
            Part::HeaveSpring => 26,
            Part::Subframe => 27,
        }
    }

    /// The part as people name it: `lower arm`, `link 3`.
    pub fn label(self) -> String {
        match self {
            Part::LowerArm => "lower arm".into(),
            Part::UpperArm => "upper arm".into(),
            Part::Steering => "tie rod".into(),
            Part::Knuckle => "knuckle".into(),
            Part::Strut => "strut".into(),
            Part::Link(n) => format!("link {n}"),
            Part::Spring => "spring".into(),
            Part::Damper => "damper".into(),
            Part::AntiRollBar => "anti-roll bar".into(),
            Part::DriveShaft => "drive shaft".into(),
            Part::Pushrod => "pushrod".into(),
            Part::Rocker => "rocker".into(),
            Part::HeaveSpring => "heave spring".into(),
            Part::Subframe => "subframe".into(),
        }
    }
}

/// What a point is fixed to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mounting {
    /// The body (or the subframe); a rack-driven point moves only with the rack.
    Body,
    /// The knuckle, an arm, a strut tube, a rocker: something that moves with the wheel.
    Moving,
}

/// What the table says about one point.
struct PointInfo {
    name: &'static str,
    part: Part,
    mounting: Mounting,
}

const fn body(name: &'static str, part: Part) -> PointInfo {
    PointInfo {
        name,
        part,
        mounting: Mounting::Body,
    }
}

const fn moving(name: &'static str, part: Part) -> PointInfo {
    PointInfo {
        name,
        part,
        mounting: Mounting::Moving,
    }
}

macro_rules! points {
    ($($id:ident => $info:expr,)*) => {
        /// A hardpoint's identity. Its name, part and mounting come from one table.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
        pub enum PointId {
            $($id,)*
        }

        impl PointId {
            /// Every point, in the alphabetical order of their names.
            pub const ALL: &'static [PointId] = &[$(PointId::$id,)*];
        }

        const TABLE: &[PointInfo] = &[$($info,)*];
    };
}

points! {
    ArbAxis => body("arb_axis", Part::AntiRollBar),
    ArbLinkLower => moving("arb_link_lower", Part::AntiRollBar),
    ArbLinkUpper => moving("arb_link_upper", Part::AntiRollBar),
    ArbPivot => body("arb_pivot", Part::AntiRollBar),
    CvInner => body("cv_inner", Part::DriveShaft),
    CvOuter => moving("cv_outer", Part::DriveShaft),
    DamperLower => moving("damper_lower", Part::Damper),
    DamperUpper => body("damper_upper", Part::Damper),
    HeaveLeft => moving("heave_left", Part::HeaveSpring),
    HeaveRight => moving("heave_right", Part::HeaveSpring),
    LcaFront => body("lca_front", Part::LowerArm),
    LcaOuter => moving("lca_outer", Part::LowerArm),
    LcaRear => body("lca_rear", Part::LowerArm),
    Link1Inner => body("link1_inner", Part::Link(1)),
    Link1Outer => moving("link1_outer", Part::Link(1)),
    Link2Inner => body("link2_inner", Part::Link(2)),
    Link2Outer => moving("link2_outer", Part::Link(2)),
    Link3Inner => body("link3_inner", Part::Link(3)),
    Link3Outer => moving("link3_outer", Part::Link(3)),
    Link4Inner => body("link4_inner", Part::Link(4)),
    Link4Outer => moving("link4_outer", Part::Link(4)),
    Link5Inner => body("link5_inner", Part::Link(5)),
    Link5Outer => moving("link5_outer", Part::Link(5)),
    PushrodInner => moving("pushrod_inner", Part::Pushrod),
    PushrodOuter => moving("pushrod_outer", Part::Pushrod),
    RockerAxis => body("rocker_axis", Part::Rocker),
    RockerPivot => body("rocker_pivot", Part::Rocker),
    SpringLower => moving("spring_lower", Part::Spring),
    SpringUpper => body("spring_upper", Part::Spring),
    StrutLower => moving("strut_lower", Part::Strut),
    StrutTop => body("strut_top", Part::Strut),
    SubframeFront => body("subframe_front", Part::Subframe),
    SubframeMid => body("subframe_mid", Part::Subframe),
    SubframeRear => body("subframe_rear", Part::Subframe),
    TierodInner => body("tierod_inner", Part::Steering),
    TierodOuter => moving("tierod_outer", Part::Steering),
    UcaFront => body("uca_front", Part::UpperArm),
    UcaOuter => moving("uca_outer", Part::UpperArm),
    UcaRear => body("uca_rear", Part::UpperArm),
    WheelCenter => moving("wheel_center", Part::Knuckle),
}

/// The number of points the table knows.
const COUNT: usize = TABLE.len();

impl PointId {
    fn info(self) -> &'static PointInfo {
        &TABLE[self as usize]
    }

    /// The name in design files, tables, CSVs and messages: `lca_front`.
    pub fn name(self) -> &'static str {
        self.info().name
    }

    /// The part the point belongs to.
    pub fn part(self) -> Part {
        self.info().part
    }

    /// What the point is fixed to.
    pub(crate) fn mounting(self) -> Mounting {
        self.info().mounting
    }

    /// Whether the point sits on the body (or subframe) rather than on something that moves.
    pub fn on_body(self) -> bool {
        self.mounting() == Mounting::Body
    }

    /// The point called `name`, if the table has one. For the edges (files, tables): inside the
    /// program points are never looked up by name.
    pub fn from_name(name: &str) -> Option<PointId> {
        TABLE
            .iter()
            .position(|info| info.name == name)
            .map(|i| PointId::ALL[i])
    }

    /// Link `n`'s inner and outer points (n = 1 to 5).
    pub fn link(n: u8) -> Option<(PointId, PointId)> {
        use PointId::*;
        match n {
            1 => Some((Link1Inner, Link1Outer)),
            2 => Some((Link2Inner, Link2Outer)),
            3 => Some((Link3Inner, Link3Outer)),
            4 => Some((Link4Inner, Link4Outer)),
            5 => Some((Link5Inner, Link5Outer)),
            _ => None,
        }
    }
}

impl std::fmt::Display for PointId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Points by identity (m, vehicle frame); iterated in name order so files and tables come out
/// stable. A fixed array: cloning, comparing and looking up cost no allocation.
#[derive(Clone, Debug, PartialEq)]
pub struct Hardpoints([Option<DVec3>; COUNT]);

impl Default for Hardpoints {
    fn default() -> Self {
        Hardpoints([None; COUNT])
    }
}

impl Hardpoints {
    /// The point `id`, if given.
    pub fn get(&self, id: PointId) -> Option<DVec3> {
        self.0[id as usize]
    }

    /// Sets (or adds) a point.
    pub fn set(&mut self, id: PointId, point: DVec3) {
        self.0[id as usize] = Some(point);
    }

    /// Removes a point.
    pub fn remove(&mut self, id: PointId) {
        self.0[id as usize] = None;
    }

    /// The points given, in name order.
    pub fn iter(&self) -> impl Iterator<Item = (PointId, DVec3)> + '_ {
        PointId::ALL
            .iter()
            .zip(&self.0)
            .filter_map(|(id, p)| p.map(|p| (*id, p)))
    }

    /// Every given point's coordinates, to change them in place (in name order).
    pub fn values_mut(&mut self) -> impl Iterator<Item = &mut DVec3> {
        self.0.iter_mut().flatten()
    }

    /// Whether no point is given.
    pub fn is_empty(&self) -> bool {
        self.0.iter().all(Option::is_none)
    }

    /// The number of points given.
    pub fn len(&self) -> usize {
        self.0.iter().flatten().count()
    }

    /// The same points mirrored in the vehicle's XZ plane (Y -> -Y).
    pub fn mirrored(&self) -> Hardpoints {
        Hardpoints(self.0.map(|p| p.map(mirror_y)))
    }
}

impl FromIterator<(PointId, DVec3)> for Hardpoints {
    fn from_iter<I: IntoIterator<Item = (PointId, DVec3)>>(iter: I) -> Self {
        let mut points = Hardpoints::default();
        for (id, p) in iter {
            points.set(id, p);
        }
        points
    }
}

/// Mirrors a point or vector in the vehicle XZ plane (Y -> -Y).
pub(crate) fn mirror_y(v: DVec3) -> DVec3 {
    DVec3::new(v.x, -v.y, v.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_in_name_order_and_names_read_back() {
        assert_eq!(PointId::ALL.len(), COUNT);
        for pair in PointId::ALL.windows(2) {
            assert!(pair[0].name() < pair[1].name(), "{} {}", pair[0], pair[1]);
        }
        for &id in PointId::ALL {
            assert_eq!(PointId::from_name(id.name()), Some(id));
        }
        assert_eq!(PointId::from_name("lca_frnt"), None);
    }

    #[test]
    fn mounting_follows_the_naming_rule_of_conventions() {
        // docs/definitions.md: *_inner, *_front, *_rear, *_upper, strut_top on the body; the rest
        // move. The actuation points the rule does not cover are listed by hand there.
        let rocker_or_bar_exceptions = [
            PointId::SubframeFront,
            PointId::SubframeMid,
            PointId::SubframeRear,
            PointId::PushrodInner,
            PointId::ArbLinkUpper,
            PointId::ArbPivot,
            PointId::ArbAxis,
            PointId::RockerPivot,
            PointId::RockerAxis,
        ];
        for &id in PointId::ALL {
            if rocker_or_bar_exceptions.contains(&id) {
                continue;
            }
            let n = id.name();
            let by_rule = n.ends_with("_inner")
                || n.ends_with("_front")
                || n.ends_with("_rear")
                || n.ends_with("_upper")
                || n == "strut_top";
            assert_eq!(id.on_body(), by_rule, "{n}");
        }
    }
}
