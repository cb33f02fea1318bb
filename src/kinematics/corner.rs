//! One corner as a constrained rigid body: the parts a topology is built from (rods, the strut
//! axis), the extra geometry the metrics need (arms, spring, damper, steer axis), and how each
//! topology assembles them.

use glam::DVec3;

use super::design::{AxleDesign, Hardpoints, LowerMount, Topology, WheelSetup};
use super::solver::Constraint;
use crate::units::m_to_mm;

/// Shortest link accepted (m): shorter ones are almost always two points typed the same.
const MIN_LINK_LENGTH: f64 = 1e-3;

/// A ball-jointed rod from a body point to a knuckle point: one distance constraint.
///
/// ```text
/// Φ = |x_k − x_b| − L,   x_k = R a + p,   x_b = b + s e_y (s = rack travel, rack-driven rods)
/// ```
/// An A-arm is two rods that share the outer ball joint.
#[derive(Clone, Debug, PartialEq)]
pub struct Rod {
    /// Human name with its points, for messages: `lower arm front leg (lca_front–lca_outer)`.
    pub label: String,
    /// Name of the body-side point.
    pub inner_point: &'static str,
    /// Name of the knuckle-side point.
    pub outer_point: &'static str,
    /// Body-side point (m) at zero rack travel.
    pub body: DVec3,
    /// Knuckle-side point (m) at the design position.
    pub knuckle: DVec3,
    /// Design length (m).
    pub length: f64,
    /// Whether the body end rides on the steering rack (moves along +Y with rack travel).
    pub rack_driven: bool,
}

/// MacPherson strut: the knuckle-fixed strut axis passes through the body-side top mount.
/// Two constraints:
///
/// ```text
/// Φ_i = (t − (R l + p)) · (R n_i) = 0,   i = 1, 2
/// ```
/// t = `top`, l = `lower` (design), n_1, n_2 = `normals`: unit vectors normal to the design strut
/// axis. The cylindrical joint lets the strut slide and spin; the top mount is spherical.
#[derive(Clone, Debug, PartialEq)]
pub struct StrutAxis {
    pub top: DVec3,
    pub lower: DVec3,
    pub normals: [DVec3; 2],
}

/// A control arm pivoting on the body about the axis through its two inner points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arm {
    pub front: DVec3,
    pub rear: DVec3,
    /// Outer ball joint at the design position (it also belongs to the knuckle).
    pub outer: DVec3,
}

/// What the lower end of a spring or damper is fixed to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mount {
    Knuckle,
    Arm(Arm),
}

/// A spring or damper between a body point and a moving point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Strut {
    pub upper: DVec3,
    pub lower: DVec3,
    pub mount: Mount,
}

/// How the steer axis is found (CONVENTIONS.md, "steer axis").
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
/// Everything is in the frame of a LEFT corner (a right corner is mirrored into it).
#[derive(Clone, Debug, PartialEq)]
pub struct CornerModel {
    pub rods: Vec<Rod>,
    pub strut_axis: Option<StrutAxis>,
    pub wheel_center: DVec3,
    /// Unit spin axis at the design position, pointing outboard (+Y for a left corner).
    pub spin_axis: DVec3,
    pub tyre_radius: f64,
    pub steer_axis: SteerAxisDef,
    pub geometric_rc: GeometricRcDef,
    pub spring: Option<Strut>,
    pub damper: Option<Strut>,
}

/// Why a corner could not be built from its hardpoints.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    #[error("missing hardpoint `{0}`")]
    MissingPoint(String),
    #[error("{label} is {length_mm:.3} mm long; links must be at least 1 mm: two points coincide?")]
    ZeroLengthLink { label: String, length_mm: f64 },
    #[error("`{present}` is given but `{missing}` is not: give both ends or neither")]
    HalfStrut {
        present: &'static str,
        missing: &'static str,
    },
    #[error("{what} cannot be mounted on the {mount}: this topology has no such arm")]
    NoSuchArm {
        what: &'static str,
        mount: &'static str,
    },
    #[error("five-link needs `steer_link` = 1 to 5 (got {0:?})")]
    SteerLink(Option<u8>),
    #[error(
        "the lower arm's inner points lca_front and lca_rear coincide: its pivot axis is undefined"
    )]
    DegenerateArm,
    #[error("tyre_loaded_radius_mm must be positive (got {0} mm)")]
    TyreRadius(f64),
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
        let pt = |name: &str| {
            points
                .get(name)
                .ok_or_else(|| ModelError::MissingPoint(name.to_owned()))
        };
        let wheel = axle.wheel;
        if wheel.tyre_loaded_radius.is_nan() || wheel.tyre_loaded_radius <= 0.0 {
            return Err(ModelError::TyreRadius(m_to_mm(wheel.tyre_loaded_radius)));
        }
        let lca = || -> Result<Arm, ModelError> {
            Ok(Arm {
                front: pt("lca_front")?,
                rear: pt("lca_rear")?,
                outer: pt("lca_outer")?,
            })
        };
        let (rods, strut_axis, steer_axis, geometric_rc, uca) = match axle.topology {
            Topology::DoubleWishbone => {
                let lower = lca()?;
                let upper = Arm {
                    front: pt("uca_front")?,
                    rear: pt("uca_rear")?,
                    outer: pt("uca_outer")?,
                };
                let [lca_front_leg, lca_rear_leg] = lower_arm_legs(points)?;
                let rods = vec![
                    lca_front_leg,
                    lca_rear_leg,
                    rod(
                        "upper arm front leg",
                        "uca_front",
                        "uca_outer",
                        points,
                        false,
                    )?,
                    rod("upper arm rear leg", "uca_rear", "uca_outer", points, false)?,
                    rod("tie rod", "tierod_inner", "tierod_outer", points, true)?,
                ];
                let steer = SteerAxisDef::KnucklePoints {
                    lower: lower.outer,
                    upper: upper.outer,
                };
                let rc = GeometricRcDef::TwoArms { lower, upper };
                (rods, None, steer, rc, Some(upper))
            }
            Topology::MacPherson => {
                let lower = lca()?;
                let top = pt("strut_top")?;
                let strut_lower = pt("strut_lower")?;
                let axis = top - strut_lower;
                if axis.length() < MIN_LINK_LENGTH {
                    return Err(ModelError::ZeroLengthLink {
                        label: "strut (strut_lower–strut_top)".into(),
                        length_mm: axis.length() * 1e3,
                    });
                }
                let axis = axis.normalize();
                let n1 = axis.any_orthonormal_vector();
                let n2 = axis.cross(n1);
                let [lca_front_leg, lca_rear_leg] = lower_arm_legs(points)?;
                let rods = vec![
                    lca_front_leg,
                    lca_rear_leg,
                    rod("tie rod", "tierod_inner", "tierod_outer", points, true)?,
                ];
                let strut = StrutAxis {
                    top,
                    lower: strut_lower,
                    normals: [n1, n2],
                };
                let steer = SteerAxisDef::KnuckleToBody {
                    lower: lower.outer,
                    top,
                };
                (
                    rods,
                    Some(strut),
                    steer,
                    GeometricRcDef::ArmAndStrut { lower },
                    None,
                )
            }
            Topology::FiveLink => {
                let steer_link = match axle.steer_link {
                    Some(n @ 1..=5) => n,
                    other => return Err(ModelError::SteerLink(other)),
                };
                const LINKS: [(&str, &str, &str); 5] = [
                    ("link1", "link1_inner", "link1_outer"),
                    ("link2", "link2_inner", "link2_outer"),
                    ("link3", "link3_inner", "link3_outer"),
                    ("link4", "link4_inner", "link4_outer"),
                    ("link5", "link5_inner", "link5_outer"),
                ];
                let rods = LINKS
                    .iter()
                    .zip(1u8..)
                    .map(|(&(label, inner, outer), n)| {
                        rod(label, inner, outer, points, n == steer_link)
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                (
                    rods,
                    None,
                    SteerAxisDef::RackScrewAxis,
                    GeometricRcDef::Undefined,
                    None,
                )
            }
        };
        let lower_arm = match axle.topology {
            Topology::FiveLink => None,
            _ => Some(lca()?),
        };
        if let Some(arm) = lower_arm
            && (arm.front - arm.rear).length() < MIN_LINK_LENGTH
        {
            return Err(ModelError::DegenerateArm);
        }
        let mount = |what: &'static str, on: LowerMount| match on {
            LowerMount::Knuckle => Ok(Mount::Knuckle),
            LowerMount::Lca => lower_arm.map(Mount::Arm).ok_or(ModelError::NoSuchArm {
                what,
                mount: "lower arm (lca)",
            }),
            LowerMount::Uca => uca.map(Mount::Arm).ok_or(ModelError::NoSuchArm {
                what,
                mount: "upper arm (uca)",
            }),
        };
        let spring = strut_between(points, "spring_upper", "spring_lower")?
            .map(|(upper, lower)| -> Result<Strut, ModelError> {
                Ok(Strut {
                    upper,
                    lower,
                    mount: mount("spring", axle.spring_lower_on)?,
                })
            })
            .transpose()?;
        let damper = match &strut_axis {
            // A MacPherson strut is its own damper.
            Some(axis) => Some(Strut {
                upper: axis.top,
                lower: axis.lower,
                mount: Mount::Knuckle,
            }),
            None => strut_between(points, "damper_upper", "damper_lower")?
                .map(|(upper, lower)| -> Result<Strut, ModelError> {
                    Ok(Strut {
                        upper,
                        lower,
                        mount: mount("damper", axle.damper_lower_on)?,
                    })
                })
                .transpose()?,
        };
        Ok(CornerModel {
            rods,
            strut_axis,
            wheel_center: pt("wheel_center")?,
            spin_axis: design_spin_axis(&wheel),
            tyre_radius: wheel.tyre_loaded_radius,
            steer_axis,
            geometric_rc,
            spring,
            damper,
        })
    }

    /// Number of kinematic constraint rows (rods + strut rows); always 5 for a valid topology.
    pub fn constraint_rows(&self) -> usize {
        self.rods.len() + if self.strut_axis.is_some() { 2 } else { 0 }
    }

    /// Constraint row `row` (rods first, then the strut's two rows, then the drive): its label
    /// and the points it joins.
    pub fn row_constraint(&self, row: usize) -> Constraint {
        if let Some(rod) = self.rods.get(row) {
            return Constraint {
                label: rod.label.clone(),
                points: vec![rod.inner_point, rod.outer_point],
            };
        }
        if self.strut_axis.is_some() && row < self.rods.len() + 2 {
            return Constraint {
                label: "strut axis through the top mount (strut_lower–strut_top)".into(),
                points: vec!["strut_top", "strut_lower"],
            };
        }
        Constraint {
            label: "travel drive (wheel moved to the requested travel)".into(),
            points: Vec::new(),
        }
    }
}

/// The unit spin axis at design position, pointing outboard, from static camber γ and toe δ
/// (left corner), as CONVENTIONS.md defines them: camber = asin(−s_z) (the wheel plane to the
/// vertical, + top outward), toe = atan2(s_x, s_y) (top view, + toe-in), so both read back
/// exactly.
///
/// ```text
/// s = (sin δ cos γ, cos δ cos γ, −sin γ)
/// ```
pub fn design_spin_axis(wheel: &WheelSetup) -> DVec3 {
    let (sin_toe, cos_toe) = wheel.static_toe.sin_cos();
    let (sin_camber, cos_camber) = wheel.static_camber.sin_cos();
    DVec3::new(sin_toe * cos_camber, cos_toe * cos_camber, -sin_camber)
}

/// The two legs of the lower A-arm, which double wishbones and struts share.
fn lower_arm_legs(points: &Hardpoints) -> Result<[Rod; 2], ModelError> {
    Ok([
        rod(
            "lower arm front leg",
            "lca_front",
            "lca_outer",
            points,
            false,
        )?,
        rod("lower arm rear leg", "lca_rear", "lca_outer", points, false)?,
    ])
}

fn rod(
    name: &str,
    inner: &'static str,
    outer: &'static str,
    points: &Hardpoints,
    rack_driven: bool,
) -> Result<Rod, ModelError> {
    let body = points
        .get(inner)
        .ok_or_else(|| ModelError::MissingPoint(inner.into()))?;
    let knuckle = points
        .get(outer)
        .ok_or_else(|| ModelError::MissingPoint(outer.into()))?;
    let label = format!("{name} ({inner}–{outer})");
    let length = (knuckle - body).length();
    if length < MIN_LINK_LENGTH {
        return Err(ModelError::ZeroLengthLink {
            label,
            length_mm: m_to_mm(length),
        });
    }
    Ok(Rod {
        label,
        inner_point: inner,
        outer_point: outer,
        body,
        knuckle,
        length,
        rack_driven,
    })
}

fn strut_between(
    points: &Hardpoints,
    upper: &'static str,
    lower: &'static str,
) -> Result<Option<(DVec3, DVec3)>, ModelError> {
    match (points.get(upper), points.get(lower)) {
        // A spring or damper of no length has no direction: no motion ratio, no force line.
        (Some(u), Some(l)) if (u - l).length() < MIN_LINK_LENGTH => {
            Err(ModelError::ZeroLengthLink {
                label: format!("the {} ({upper}–{lower})", lower.trim_end_matches("_lower")),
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
