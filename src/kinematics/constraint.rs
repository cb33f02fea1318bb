//! A corner's constraints as a failure names them (docs/definitions.md "Hardpoint names"):
//! which rod, the strut axis, or the travel drive.

use super::points::PointId;

/// A constraint of a corner as a failure names it: which rod (by its name and the hardpoints
/// it joins, body side first), the strut axis, or the travel drive. A view highlights
/// [`Constraint::points`]; people read its `Display` (`tie rod (tierod_inner–tierod_outer)`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Constraint {
    /// A ball-jointed rod: `name` as people call it (`lower arm front leg`, `link3`).
    Rod {
        name: &'static str,
        /// Body end, knuckle end.
        ends: [PointId; 2],
    },
    /// The MacPherson strut axis through the top mount.
    StrutAxis,
    /// The drive that moves the wheel to the requested travel.
    TravelDrive,
}

impl Constraint {
    /// The hardpoints the constraint joins, body side first; none for the travel drive.
    pub fn points(&self) -> &[PointId] {
        match self {
            Constraint::Rod { ends, .. } => ends,
            Constraint::StrutAxis => &[PointId::StrutTop, PointId::StrutLower],
            Constraint::TravelDrive => &[],
        }
    }
}

impl std::fmt::Display for Constraint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Constraint::Rod {
                name,
                ends: [inner, outer],
            } => write!(f, "{name} ({inner}–{outer})"),
            Constraint::StrutAxis => {
                f.write_str("strut axis through the top mount (strut_lower–strut_top)")
            }
            Constraint::TravelDrive => {
                f.write_str("travel drive (wheel moved to the requested travel)")
            }
        }
    }
}
