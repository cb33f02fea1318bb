//! One corner as a constrained rigid body: the parts a topology is built from (rods, the strut
//! axis), the extra geometry the metrics need (arms, spring, damper, steer axis), and how each
//! topology assembles them.

use glam::DVec3;

use super::actuation::{DriveShaft, Lever};
use super::constraint::Constraint;
use super::design::{
    AxleDesign, BarKind, Hardpoints, LowerMount, SpringSpec, Topology, WheelSetup,
};
use super::links::{Arm, Carrier, Rod, Strut, StrutAxis};
use super::points::PointId;
use crate::units::m_to_mm;

/// Shortest link accepted (m): shorter ones are almost always two points typed the same.
const MIN_LINK_LENGTH: f64 = 1e-3;

/// How the steer axis is found (docs/definitions.md, "steer axis").
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SteerAxisDef {
    /// Double wishbone: through two knuckle points (`lca_outer`, `uca_outer`), design positions.
    KnucklePoints { lower: DVec3, upper: DVec3 },
    /// MacPherson: from a knuckle point (`lca_outer`) to a body point (`strut_top`).
    KnuckleToBody { lower: DVec3, top: DVec3 },
    /// Multi-link: the knuckle's instant screw axis for rack motion at fixed travel.
    RackScrewAxis,
}

/// The planes of the classical (geometric) roll-centre construction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GeometricRcDef {
    /// Double wishbone: the two arm planes.
    TwoArms { lower: Arm, upper: Arm },
    /// MacPherson: the lower-arm plane and the plane through the top mount normal to the strut.
    ArmAndStrut { lower: Arm },
    /// Five-link: no classical construction.
    Undefined,
}

/// A corner, ready to solve: the constraints and the geometry its metrics read.
/// Everything is in the frame of a LEFT corner (a right corner is mirrored into it). Built only
/// by [`CornerModel::from_hardpoints`], which keeps the invariant the solver relies on: five
/// kinematic rows (rods, plus two for a strut axis).
#[derive(Clone, Debug, PartialEq)]
pub struct CornerModel {
    pub(super) rods: Vec<Rod>,
    pub(super) strut_axis: Option<StrutAxis>,
    pub(super) wheel_center: DVec3,
    /// Unit spin axis at the design position, pointing outboard (+Y for a left corner).
    pub(super) spin_axis: DVec3,
    pub(super) tyre_radius: f64,
    /// Section width (m), for drawing.
    pub(super) tyre_width: f64,
    pub(super) steer_axis: SteerAxisDef,
    pub(super) geometric_rc: GeometricRcDef,
    pub(super) spring: Option<Strut>,
    pub(super) damper: Option<Strut>,
    /// The rocker and its pushrod (or pullrod), if the design gives their points.
    pub(super) rocker: Option<Lever>,
    /// This side's anti-roll-bar lever and its drop link, if the design gives their points.
    pub(super) bar: Option<Lever>,
    /// The share of this lever's angle in the bar's twist (docs/definitions.md): 1 for a U-bar
    /// (twist = θ_L − θ_R), ½ for a T-bar (its single lever turns by half the difference).
    pub(super) bar_twist_share: f64,
    pub(super) shaft: Option<DriveShaft>,
    /// This corner's end of the heave spring, on its rocker (design position); set by the axle.
    pub(super) heave_end: Option<DVec3>,
    /// Whether the spring is a torsion bar on the rocker axis (drawn along it).
    pub(super) torsion_bar: bool,
}

/// What sits on a part a design file names (`spring_lower_on`, `pushrod_on`, …).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mounted {
    Spring,
    Damper,
    Pushrod,
    DropLink,
    HeaveSpring,
}

impl Mounted {
    /// As messages name it: `the spring`.
    pub fn label(self) -> &'static str {
        match self {
            Mounted::Spring => "the spring",
            Mounted::Damper => "the damper",
            Mounted::Pushrod => "the pushrod",
            Mounted::DropLink => "the anti-roll bar's drop link",
            Mounted::HeaveSpring => "the heave spring",
        }
    }

    /// The design-file key that names its part, if one does.
    pub fn key(self) -> Option<&'static str> {
        match self {
            Mounted::Spring => Some("spring_lower_on"),
            Mounted::Damper => Some("damper_lower_on"),
            Mounted::Pushrod => Some("pushrod_on"),
            Mounted::DropLink => Some("arb_link_on"),
            Mounted::HeaveSpring => None,
        }
    }
}

/// The width a tyre is drawn with where the design gives no size (m).
pub const DEFAULT_TYRE_WIDTH: f64 = 0.2;

/// Why a corner could not be built from its hardpoints.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    #[error("missing hardpoint `{0}`")]
    MissingPoint(PointId),
    #[error("{name} ({}–{}) is {length_mm:.3} mm long; links must be at least 1 mm: two points coincide?", ends[0], ends[1])]
    ZeroLengthLink {
        name: &'static str,
        ends: [PointId; 2],
        length_mm: f64,
    },
    #[error("`{present}` is given but `{missing}` is not: give both ends or neither")]
    HalfStrut { present: PointId, missing: PointId },
    #[error("{} cannot be mounted on the {mount}: this topology has no such arm", what.label())]
    NoSuchArm { what: Mounted, mount: &'static str },
    #[error("`{present}` is given but `{missing}` is not: {part} needs {}", needs.iter().map(|p| format!("`{p}`")).collect::<Vec<_>>().join(", "))]
    Incomplete {
        part: &'static str,
        present: PointId,
        missing: PointId,
        needs: &'static [PointId],
    },
    #[error("{} is mounted on the rocker, but the design has no rocker (pushrod_outer, pushrod_inner, rocker_pivot, rocker_axis)", what.label())]
    NoRocker { what: Mounted },
    #[error(
        "the pushrod cannot be mounted on the rocker it drives: pushrod_on = lca, uca or knuckle"
    )]
    PushrodOnRocker,
    #[error("{what}: its axis ({}–{}) has no length, or `{}` lies on it", ends[0], ends[1], ends[2])]
    DegenerateLever {
        what: &'static str,
        ends: [PointId; 3],
    },
    #[error(
        "`{point}` is {distance_mm:.1} mm off the axis of link {link}: a point on a two-ball-joint link must lie on its axis (within 1 mm)"
    )]
    OffLinkAxis {
        point: PointId,
        link: u8,
        distance_mm: f64,
    },
    #[error("five-link needs `steer_link` = 1 to 5 (got {0:?})")]
    SteerLink(Option<u8>),
    #[error(
        "the lower arm's inner points lca_front and lca_rear coincide: its pivot axis is undefined"
    )]
    DegenerateArm,
    #[error("tyre_loaded_radius_mm must be positive (got {0} mm)")]
    TyreRadius(f64),
    /// The set-up adjustments cannot be built in (`kinematics::setup::baked`).
    #[error("set-up: {0}")]
    SetUp(String),
}

impl ModelError {
    /// The design-file key (in the axle's table) that chose the part, where one did.
    pub fn mount_key(&self) -> Option<&'static str> {
        match self {
            ModelError::NoSuchArm { what, .. } | ModelError::NoRocker { what } => what.key(),
            ModelError::PushrodOnRocker => Some("pushrod_on"),
            _ => None,
        }
    }

    /// The hardpoints the error is about (to show their lines, or highlight them).
    pub fn points(&self) -> Vec<PointId> {
        match self {
            ModelError::MissingPoint(p) => vec![*p],
            ModelError::ZeroLengthLink { ends, .. } => ends.to_vec(),
            ModelError::HalfStrut { present, missing }
            | ModelError::Incomplete {
                present, missing, ..
            } => vec![*present, *missing],
            ModelError::DegenerateLever { ends, .. } => ends.to_vec(),
            ModelError::OffLinkAxis { point, .. } => vec![*point],
            ModelError::DegenerateArm => vec![PointId::LcaFront, PointId::LcaRear],
            ModelError::NoSuchArm { .. }
            | ModelError::SteerLink(_)
            | ModelError::TyreRadius(_)
            | ModelError::SetUp(_)
            | ModelError::NoRocker { .. }
            | ModelError::PushrodOnRocker => Vec::new(),
        }
    }
}

/// The kinematic parts of one topology: its rods, the strut axis, the steer-axis and
/// roll-centre constructions, and the arms a spring or damper may sit on.
struct Linkage {
    rods: Vec<Rod>,
    strut_axis: Option<StrutAxis>,
    steer_axis: SteerAxisDef,
    geometric_rc: GeometricRcDef,
    lower_arm: Option<Arm>,
    upper_arm: Option<Arm>,
}

impl CornerModel {
    /// Builds a corner from left-frame hardpoints (m).
    ///
    /// # Errors
    /// A missing required point, a link shorter than 1 mm, a spring with one end, a spring on an
    /// arm the topology lacks, a five-link without a valid steer link.
    pub fn from_hardpoints(
        axle: &AxleDesign,
        points: &Hardpoints,
    ) -> Result<CornerModel, ModelError> {
        let wheel = axle.wheel;
        if wheel.tyre_loaded_radius.is_nan() || wheel.tyre_loaded_radius <= 0.0 {
            return Err(ModelError::TyreRadius(m_to_mm(wheel.tyre_loaded_radius)));
        }
        let linkage = match axle.topology {
            Topology::DoubleWishbone => double_wishbone(points)?,
            Topology::MacPherson => macpherson(points)?,
            Topology::FiveLink => five_link(points, axle.steer_link)?,
        };
        if let Some(arm) = linkage.lower_arm
            && (arm.front - arm.rear).length() < MIN_LINK_LENGTH
        {
            return Err(ModelError::DegenerateArm);
        }
        let wheel_center = point(points, PointId::WheelCenter)?;
        let rocker = rocker(axle, points, &linkage)?;
        let has_rocker = rocker.is_some();
        let mounted = |what, on, at| linkage.carrier(what, on, at, has_rocker, points);
        let spring = strut_between(
            points,
            PointId::SpringUpper,
            PointId::SpringLower,
            "the spring",
        )?
        .map(|(upper, lower)| -> Result<Strut, ModelError> {
            Ok(Strut {
                upper,
                lower,
                mount: mounted(Mounted::Spring, axle.spring_lower_on, PointId::SpringLower)?,
            })
        })
        .transpose()?;
        let damper = match &linkage.strut_axis {
            // A MacPherson strut is its own damper.
            Some(axis) => Some(Strut {
                upper: axis.top,
                lower: axis.lower,
                mount: Carrier::Knuckle,
            }),
            None => strut_between(
                points,
                PointId::DamperUpper,
                PointId::DamperLower,
                "the damper",
            )?
            .map(|(upper, lower)| -> Result<Strut, ModelError> {
                Ok(Strut {
                    upper,
                    lower,
                    mount: mounted(Mounted::Damper, axle.damper_lower_on, PointId::DamperLower)?,
                })
            })
            .transpose()?,
        };
        let bar = bar_lever(axle, points, mounted)?;
        Ok(CornerModel {
            rods: linkage.rods,
            strut_axis: linkage.strut_axis,
            wheel_center,
            spin_axis: design_spin_axis(&wheel),
            tyre_radius: wheel.tyre_loaded_radius,
            tyre_width: wheel.tyre.map_or(DEFAULT_TYRE_WIDTH, |t| t.width()),
            steer_axis: linkage.steer_axis,
            geometric_rc: linkage.geometric_rc,
            spring,
            damper,
            rocker,
            bar,
            bar_twist_share: match axle.actuation.bar_kind {
                BarKind::U => 1.0,
                BarKind::T => 0.5,
            },
            shaft: drive_shaft(points, wheel_center)?,
            heave_end: points.get(PointId::HeaveLeft),
            torsion_bar: axle
                .elastics
                .is_some_and(|e| matches!(e.spring, Some(SpringSpec::TorsionBar(_)))),
        })
    }

    /// The rods, in constraint-row order.
    pub fn rods(&self) -> &[Rod] {
        &self.rods
    }

    /// The wheel centre at the design position (m, left frame).
    pub fn wheel_center(&self) -> DVec3 {
        self.wheel_center
    }

    /// The unit spin axis at the design position, outboard.
    pub fn spin_axis(&self) -> DVec3 {
        self.spin_axis
    }

    /// The loaded tyre radius (m).
    pub fn tyre_radius(&self) -> f64 {
        self.tyre_radius
    }

    /// The spring, if the design gives its points.
    pub fn spring(&self) -> Option<&Strut> {
        self.spring.as_ref()
    }

    /// The damper, if the design gives its points.
    pub fn damper(&self) -> Option<&Strut> {
        self.damper.as_ref()
    }

    /// The MacPherson strut axis, if the topology has one.
    pub fn strut_axis(&self) -> Option<&StrutAxis> {
        self.strut_axis.as_ref()
    }

    /// Constraint row `row` (rods first, then the strut's two rows, then the drive).
    pub fn row_constraint(&self, row: usize) -> Constraint {
        if let Some(rod) = self.rods.get(row) {
            return rod.constraint();
        }
        if self.strut_axis.is_some() && row < self.rods.len() + 2 {
            return Constraint::StrutAxis;
        }
        Constraint::TravelDrive
    }
}

impl Linkage {
    /// What a point that moves with the wheel (`what`, at hardpoint `at`) is fixed to.
    fn carrier(
        &self,
        what: Mounted,
        on: LowerMount,
        at: PointId,
        has_rocker: bool,
        points: &Hardpoints,
    ) -> Result<Carrier, ModelError> {
        match on {
            LowerMount::Knuckle => Ok(Carrier::Knuckle),
            LowerMount::Lca => self
                .lower_arm
                .map(Carrier::Arm)
                .ok_or(ModelError::NoSuchArm {
                    what,
                    mount: "lower arm (lca)",
                }),
            LowerMount::Uca => self
                .upper_arm
                .map(Carrier::Arm)
                .ok_or(ModelError::NoSuchArm {
                    what,
                    mount: "upper arm (uca)",
                }),
            LowerMount::Rocker if has_rocker => Ok(Carrier::Rocker),
            LowerMount::Rocker => Err(ModelError::NoRocker { what }),
            LowerMount::Link(n) => {
                let rod = PointId::link(n)
                    .and_then(|(_, outer)| self.rods.iter().find(|r| r.ends[1] == outer))
                    .ok_or(ModelError::NoSuchArm {
                        what,
                        mount: "link (link1 to link5 of a five-link)",
                    })?;
                let p = point(points, at)?;
                let axis = rod.knuckle - rod.body;
                let fraction = (p - rod.body).dot(axis) / axis.length_squared();
                let distance = (rod.body + axis * fraction - p).length();
                if distance > 1e-3 {
                    return Err(ModelError::OffLinkAxis {
                        point: at,
                        link: n,
                        distance_mm: m_to_mm(distance),
                    });
                }
                Ok(Carrier::Link {
                    inner: rod.body,
                    outer: rod.knuckle,
                    fraction,
                })
            }
        }
    }
}

/// The points of a mechanism, all given or none: `Some(points)` or `None`, or which is missing.
fn all_or_none<const N: usize>(
    points: &Hardpoints,
    part: &'static str,
    needs: &'static [PointId; N],
) -> Result<Option<[DVec3; N]>, ModelError> {
    let given = needs.map(|id| points.get(id));
    if given.iter().all(Option::is_none) {
        return Ok(None);
    }
    if let Some(missing) = needs.iter().zip(&given).find(|(_, p)| p.is_none()) {
        let present = needs.iter().zip(&given).find(|(_, p)| p.is_some());
        return Err(ModelError::Incomplete {
            part,
            present: *present.map_or(&needs[0], |(id, _)| id),
            missing: *missing.0,
            needs,
        });
    }
    Ok(Some(given.map(|p| p.unwrap_or_default())))
}

/// The rocker turned by the pushrod (or pullrod) from `pushrod_outer` on `pushrod_on` to
/// `pushrod_inner`, about the axis `rocker_pivot` → `rocker_axis`.
fn rocker(
    axle: &AxleDesign,
    points: &Hardpoints,
    linkage: &Linkage,
) -> Result<Option<Lever>, ModelError> {
    use PointId::*;
    const NEEDS: &[PointId; 4] = &[PushrodOuter, PushrodInner, RockerPivot, RockerAxis];
    let Some([outer, inner, pivot, axis]) = all_or_none(points, "the rocker", NEEDS)? else {
        return Ok(None);
    };
    if axle.actuation.pushrod_on == LowerMount::Rocker {
        return Err(ModelError::PushrodOnRocker);
    }
    let on = linkage.carrier(
        Mounted::Pushrod,
        axle.actuation.pushrod_on,
        PushrodOuter,
        false,
        points,
    )?;
    if (outer - inner).length() < MIN_LINK_LENGTH {
        return Err(ModelError::ZeroLengthLink {
            name: "pushrod",
            ends: [PushrodOuter, PushrodInner],
            length_mm: m_to_mm((outer - inner).length()),
        });
    }
    Lever::new(pivot, (axis - pivot, Some(axis)), inner, outer, on)
        .map(Some)
        .ok_or(ModelError::DegenerateLever {
            what: "the rocker",
            ends: [RockerPivot, RockerAxis, PushrodInner],
        })
}

/// This side's anti-roll-bar lever: the drop link from `arb_link_lower` (on `arb_link_on`) to
/// the lever's end `arb_link_upper`, the bar turning about `arb_pivot` → `arb_axis` (default:
/// parallel to Y, a U-bar).
fn bar_lever(
    axle: &AxleDesign,
    points: &Hardpoints,
    mounted: impl Fn(Mounted, LowerMount, PointId) -> Result<Carrier, ModelError>,
) -> Result<Option<Lever>, ModelError> {
    use PointId::*;
    const NEEDS: &[PointId; 3] = &[ArbLinkLower, ArbLinkUpper, ArbPivot];
    let Some([lower, upper, pivot]) = all_or_none(points, "the anti-roll bar", NEEDS)? else {
        if let Some(axis) = points.get(ArbAxis).map(|_| ArbAxis) {
            return Err(ModelError::Incomplete {
                part: "the anti-roll bar",
                present: axis,
                missing: ArbPivot,
                needs: NEEDS,
            });
        }
        return Ok(None);
    };
    let on = mounted(Mounted::DropLink, axle.actuation.arb_link_on, ArbLinkLower)?;
    if (upper - lower).length() < MIN_LINK_LENGTH {
        return Err(ModelError::ZeroLengthLink {
            name: "drop link",
            ends: [ArbLinkLower, ArbLinkUpper],
            length_mm: m_to_mm((upper - lower).length()),
        });
    }
    let axis_point = points.get(ArbAxis);
    let axis = axis_point.map_or(DVec3::Y, |a| a - pivot);
    Lever::new(pivot, (axis, axis_point), upper, lower, on)
        .map(Some)
        .ok_or(ModelError::DegenerateLever {
            what: "the anti-roll bar",
            ends: [ArbPivot, ArbAxis, ArbLinkUpper],
        })
}

/// The half shaft from `cv_inner` (body) to `cv_outer` (knuckle; default the wheel centre).
fn drive_shaft(points: &Hardpoints, wheel_center: DVec3) -> Result<Option<DriveShaft>, ModelError> {
    use PointId::*;
    let Some(inner) = points.get(CvInner) else {
        return match points.get(CvOuter) {
            Some(_) => Err(ModelError::Incomplete {
                part: "the drive shaft",
                present: CvOuter,
                missing: CvInner,
                needs: &[CvInner],
            }),
            None => Ok(None),
        };
    };
    let outer = points.get(CvOuter).unwrap_or(wheel_center);
    let length = (outer - inner).length();
    if length < MIN_LINK_LENGTH {
        return Err(ModelError::ZeroLengthLink {
            name: "drive shaft",
            ends: [CvInner, CvOuter],
            length_mm: m_to_mm(length),
        });
    }
    Ok(Some(DriveShaft {
        inner,
        outer,
        length,
    }))
}

/// Double wishbone: the two A-arms (two rods each) and the tie rod; the steer axis through the
/// outer ball joints; the roll centre from the arm planes.
fn double_wishbone(points: &Hardpoints) -> Result<Linkage, ModelError> {
    use PointId::*;
    let lower = arm(points, [LcaFront, LcaRear, LcaOuter])?;
    let upper = arm(points, [UcaFront, UcaRear, UcaOuter])?;
    let [lca_front_leg, lca_rear_leg] = lower_arm_legs(points)?;
    let rods = vec![
        lca_front_leg,
        lca_rear_leg,
        rod("upper arm front leg", [UcaFront, UcaOuter], points, false)?,
        rod("upper arm rear leg", [UcaRear, UcaOuter], points, false)?,
        rod("tie rod", [TierodInner, TierodOuter], points, true)?,
    ];
    Ok(Linkage {
        rods,
        strut_axis: None,
        steer_axis: SteerAxisDef::KnucklePoints {
            lower: lower.outer,
            upper: upper.outer,
        },
        geometric_rc: GeometricRcDef::TwoArms { lower, upper },
        lower_arm: Some(lower),
        upper_arm: Some(upper),
    })
}

/// MacPherson: the lower A-arm, the tie rod and the strut axis through the top mount; the steer
/// axis from the lower ball joint to the top mount.
fn macpherson(points: &Hardpoints) -> Result<Linkage, ModelError> {
    use PointId::*;
    let lower = arm(points, [LcaFront, LcaRear, LcaOuter])?;
    let top = point(points, StrutTop)?;
    let strut_lower = point(points, StrutLower)?;
    let axis = top - strut_lower;
    if axis.length() < MIN_LINK_LENGTH {
        return Err(ModelError::ZeroLengthLink {
            name: "strut",
            ends: [StrutLower, StrutTop],
            length_mm: m_to_mm(axis.length()),
        });
    }
    let axis = axis.normalize();
    let n1 = axis.any_orthonormal_vector();
    let n2 = axis.cross(n1);
    let [lca_front_leg, lca_rear_leg] = lower_arm_legs(points)?;
    let rods = vec![
        lca_front_leg,
        lca_rear_leg,
        rod("tie rod", [TierodInner, TierodOuter], points, true)?,
    ];
    Ok(Linkage {
        rods,
        strut_axis: Some(StrutAxis {
            top,
            lower: strut_lower,
            normals: [n1, n2],
        }),
        steer_axis: SteerAxisDef::KnuckleToBody {
            lower: lower.outer,
            top,
        },
        geometric_rc: GeometricRcDef::ArmAndStrut { lower },
        lower_arm: Some(lower),
        upper_arm: None,
    })
}

/// Five-link: five rods, link `steer_link` on the rack; the steer axis is the rack screw axis
/// and there is no classical roll-centre construction.
fn five_link(points: &Hardpoints, steer_link: Option<u8>) -> Result<Linkage, ModelError> {
    let steer_link = match steer_link {
        Some(n @ 1..=5) => n,
        other => return Err(ModelError::SteerLink(other)),
    };
    const NAMES: [&str; 5] = ["link1", "link2", "link3", "link4", "link5"];
    let rods = (1u8..=5)
        .zip(NAMES)
        .map(|(n, name)| {
            let (inner, outer) = PointId::link(n).ok_or(ModelError::SteerLink(Some(n)))?;
            rod(name, [inner, outer], points, n == steer_link)
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Linkage {
        rods,
        strut_axis: None,
        steer_axis: SteerAxisDef::RackScrewAxis,
        geometric_rc: GeometricRcDef::Undefined,
        lower_arm: None,
        upper_arm: None,
    })
}

/// The unit spin axis at design position, pointing outboard, from static camber γ and toe δ
/// (left corner), as docs/definitions.md defines them: camber = asin(−s_z) (the wheel plane to the
/// vertical, + top outward), toe = atan2(s_x, s_y) (top view, + toe-in), so both read back
/// exactly.
///
/// ```text
/// s = (sin δ cos γ, cos δ cos γ, −sin γ)
/// ```
pub(crate) fn design_spin_axis(wheel: &WheelSetup) -> DVec3 {
    let (sin_toe, cos_toe) = wheel.static_toe.sin_cos();
    let (sin_camber, cos_camber) = wheel.static_camber.sin_cos();
    DVec3::new(sin_toe * cos_camber, cos_toe * cos_camber, -sin_camber)
}

/// A point the topology requires.
fn point(points: &Hardpoints, id: PointId) -> Result<DVec3, ModelError> {
    points.get(id).ok_or(ModelError::MissingPoint(id))
}

/// An arm from its front and rear inner points and its outer ball joint.
fn arm(points: &Hardpoints, [front, rear, outer]: [PointId; 3]) -> Result<Arm, ModelError> {
    Ok(Arm {
        front: point(points, front)?,
        rear: point(points, rear)?,
        outer: point(points, outer)?,
    })
}

/// The two legs of the lower A-arm, which double wishbones and struts share.
fn lower_arm_legs(points: &Hardpoints) -> Result<[Rod; 2], ModelError> {
    use PointId::*;
    Ok([
        rod("lower arm front leg", [LcaFront, LcaOuter], points, false)?,
        rod("lower arm rear leg", [LcaRear, LcaOuter], points, false)?,
    ])
}

fn rod(
    name: &'static str,
    ends: [PointId; 2],
    points: &Hardpoints,
    rack_driven: bool,
) -> Result<Rod, ModelError> {
    let body = point(points, ends[0])?;
    let knuckle = point(points, ends[1])?;
    let length = (knuckle - body).length();
    if length < MIN_LINK_LENGTH {
        return Err(ModelError::ZeroLengthLink {
            name,
            ends,
            length_mm: m_to_mm(length),
        });
    }
    Ok(Rod {
        name,
        ends,
        body,
        knuckle,
        length,
        rack_driven,
    })
}

/// A spring's or damper's two ends, if given (both or neither).
fn strut_between(
    points: &Hardpoints,
    upper: PointId,
    lower: PointId,
    what: &'static str,
) -> Result<Option<(DVec3, DVec3)>, ModelError> {
    match (points.get(upper), points.get(lower)) {
        // A spring or damper of no length has no direction: no motion ratio, no force line.
        (Some(u), Some(l)) if (u - l).length() < MIN_LINK_LENGTH => {
            Err(ModelError::ZeroLengthLink {
                name: what,
                ends: [upper, lower],
                length_mm: m_to_mm((u - l).length()),
            })
        }
        (Some(u), Some(l)) => Ok(Some((u, l))),
        (None, None) => Ok(None),
        (Some(_), None) => Err(ModelError::HalfStrut {
            present: upper,
            missing: lower,
        }),
        (None, Some(_)) => Err(ModelError::HalfStrut {
            present: lower,
            missing: upper,
        }),
    }
}
