//! An axle on the K&C rig (docs/definitions.md "Compliance and K&C"): both corners, the subframe,
//! the springs and the bar built from a design as one `System`, its reference state, and the
//! parts of it the rig reads (wheels, knuckles).
//!
//! Parts: the knuckle of each corner; every control arm (its inner joints a hinge when both are
//! ideal, a ball and a bushing, or two bushings; its outer joint a ball); a tie rod or a
//! five-link link is a rigid distance when both its ends are ideal, otherwise a part of its own
//! (ball at the ideal end, bushing at the other); the subframe, when the axle has one, on its
//! mount bushings (left and mirrored right), carrying the points it lists. The right corner is
//! built where it really is (vehicle frame, Y < 0), its bushing frames mirrored.

use glam::{DMat3, DVec3};

use super::frame::{Attachment, Condensed, condensed_of_axle};
use super::system::{
    Bar, Body, Bushing, Joint, Point, Spring, Stiffness, Superelement, System, Wheel,
};
use crate::kinematics::{
    AxleDesign, AxleModel, AxlePosition, Brakes, BushingForm, BushingSpec, ComplianceSetup,
    CornerModel, Design, Hardpoints, LowerMount, PointId, Pose, Side, SpringSpec, Topology,
    TravelReference, design::mirror_y,
};

/// Why an axle cannot be put on the rig.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum KcError {
    #[error("the design has no {0} axle")]
    NoAxle(&'static str),
    #[error("{0}")]
    Geometry(String),
    #[error(
        "{axle} axle: `{point}` has no bushing, so `{other}` and it must sit on the same part (body or subframe)"
    )]
    SplitHinge {
        axle: &'static str,
        point: PointId,
        other: PointId,
    },
    #[error(
        "{axle} axle: the K&C rig does not model {what} yet (the kinematic sweeps, ride and handling do)"
    )]
    Unsupported {
        axle: &'static str,
        what: &'static str,
    },
    #[error("{axle} axle: the subframe: {source}")]
    Subframe {
        axle: &'static str,
        source: super::frame::FrameError,
    },
    #[error("{axle} axle: the reference state has no equilibrium: {source}")]
    Reference {
        axle: &'static str,
        source: super::EquilibriumError,
    },
}

/// One wheel's place in the system.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct RigWheel {
    /// Index in `System::wheels` (and of the pad row after the joints' rows).
    pub wheel: usize,
    pub side: Side,
    pub design_center: DVec3,
    pub design_patch: DVec3,
    /// The spin axis at the design position (vehicle frame, outboard).
    pub design_spin: DVec3,
    /// The tyre's section width (m), for drawing.
    pub tyre_width: f64,
}

/// An axle ready for the rig: the system in its reference state.
#[derive(Clone, Debug, PartialEq)]
pub struct KcAxle {
    pub(crate) position: AxlePosition,
    pub(crate) reference: System,
    pub(crate) wheels: [RigWheel; 2],
    /// Static track at the contact patches (m).
    pub(crate) track: f64,
    /// Whether anything is compliant (bushings or a subframe).
    pub(crate) compliant: bool,
    /// For drawing: the part each hardpoint of each side moves with (a bushed joint's point as
    /// the part beyond the bushing sees it), and the corner's links.
    pub(crate) owners: Vec<(Side, PointId, Body)>,
    pub(crate) links: Vec<(PointId, PointId, crate::kinematics::LinkKind)>,
    /// Both corners' design hardpoints (vehicle frame).
    pub(crate) points: [Hardpoints; 2],
    /// A flexible subframe's attachments, each with its part and design point.
    pub(crate) attachments: Vec<(Attachment, usize, DVec3)>,
}

/// Whether the axle's springs have a free length (the rig then settles where they carry the
/// load, rather than preloading them to carry it at the design position).
fn springs_of_free_length(axle: &AxleDesign) -> bool {
    axle.elastics
        .is_some_and(|e| e.spring_free_length.is_some())
}

/// The load the springs carry: the rig's own `static_load_n`, or (to settle springs of known
/// free length) the sprung weight on the wheel from the car's mass: the static tyre force less
/// the unsprung weight, which the rig's rigid parts do not feel, so the rig settles where
/// `setup::solve_ride_height` puts the car.
fn spring_load(design: &Design, position: AxlePosition, axle: &AxleDesign) -> f64 {
    match (axle.compliance.static_load, axle.elastics) {
        (given, _) if given > 0.0 || !springs_of_free_length(axle) => given,
        (_, Some(e)) => {
            crate::kinematics::sprung_wheel_load(&design.vehicle, position, &e, &axle.compliance)
                .unwrap_or(0.0)
        }
        (_, None) => 0.0,
    }
}

/// What the rig does not model yet: a spring or damper on a link, a torsion bar.
fn refuse_unsupported(axle: &AxleDesign, position: AxlePosition) -> Result<(), KcError> {
    let on_link = |m| matches!(m, LowerMount::Link(_));
    let what = if on_link(axle.spring_lower_on) || on_link(axle.damper_lower_on) {
        "a spring or damper on a link"
    } else if axle
        .elastics
        .is_some_and(|e| matches!(e.spring, Some(SpringSpec::TorsionBar(_))))
    {
        "a torsion bar"
    } else {
        return Ok(());
    };
    Err(KcError::Unsupported {
        axle: position.name(),
        what,
    })
}

/// Builds the system while it is assembled.
struct Builder<'a> {
    system: System,
    axle: &'a AxleDesign,
    compliance: &'a ComplianceSetup,
    subframe: Option<usize>,
    /// A flexible subframe's attachments, each a part of its own, with its design point.
    attachments: Vec<(Attachment, usize, DVec3)>,
    position: AxlePosition,
    owners: Vec<(Side, PointId, Body)>,
    /// The static tyre force each spring's preload carries (N).
    static_load: f64,
    /// Each corner's rocker part, where the axle has rockers.
    rockers: Vec<usize>,
}

impl KcAxle {
    /// The axle at `position` of `design` on the rig, in its reference state: springs preloaded
    /// to carry `static_load_n` through the all-rigid mechanism, pads at the design contact
    /// patch height, solved to equilibrium.
    ///
    /// # Errors
    /// No such axle, an axle that cannot be built, or no reference equilibrium.
    pub fn from_design(design: &Design, position: AxlePosition) -> Result<KcAxle, KcError> {
        KcAxle::build(design, position, true)
    }

    /// The same axle with every joint ideal and no subframe: the kinematic reference the
    /// gradients are compared with.
    ///
    /// # Errors
    /// As [`KcAxle::from_design`].
    pub fn rigid(design: &Design, position: AxlePosition) -> Result<KcAxle, KcError> {
        KcAxle::build(design, position, false)
    }

    fn build(design: &Design, position: AxlePosition, compliant: bool) -> Result<KcAxle, KcError> {
        let axle = design
            .axle(position)
            .ok_or(KcError::NoAxle(position.name()))?;
        // The axle as set up: the rig holds the geometry the mechanic left.
        let axle = &*crate::kinematics::setup::baked(axle)
            .map_err(|e| KcError::Geometry(format!("set-up: {e}")))?;
        let model = AxleModel::from_design(design, position, axle)
            .map_err(|e| KcError::Geometry(e.to_string()))?;
        let rigid = ComplianceSetup {
            static_load: axle.compliance.static_load,
            ..ComplianceSetup::default()
        };
        let compliance = if compliant { &axle.compliance } else { &rigid };
        let static_load = spring_load(design, position, axle);
        let mut b = Builder {
            system: System::empty(0),
            axle,
            compliance,
            subframe: None,
            attachments: Vec::new(),
            position,
            owners: Vec::new(),
            static_load,
            rockers: Vec::new(),
        };
        if compliance.subframe.is_some() {
            b.subframe_on_mounts(compliant)?;
        }
        refuse_unsupported(axle, position)?;
        let ratios = motion_ratios(&model);
        let mut wheels = Vec::new();
        for (side, corner, ratio) in [
            (Side::Left, model.left(), ratios[0]),
            (Side::Right, model.right(), ratios[1]),
        ] {
            wheels.push(b.corner(side, corner, ratio)?);
        }
        if let (Some(rate), &[left, right]) = (
            axle.elastics.and_then(|e| e.heave_rate),
            b.rockers.as_slice(),
        ) {
            b.heave_spring(rate, left, right);
        }
        if let Some(rate) = bar_rate(axle, &model) {
            b.bar(rate, [&wheels[0], &wheels[1]]);
        }
        let owners = b.owners;
        let attachments = b.attachments;
        let links = corner_links(model.left());
        let mut system = b.system;
        // The reference equilibrium by chord iterations (the tangent refactored only when the
        // steps stop shrinking threefold): the same equilibrium to its tolerance (the handling
        // figures move by < 1e-10 relative against Newton's), a fraction of the factorisations.
        system
            .solve_reusing(30, &mut None)
            .map_err(|source| KcError::Reference {
                axle: position.name(),
                source,
            })?;
        let wheels = [wheels[0], wheels[1]];
        if springs_of_free_length(axle) {
            settle(&mut system, &wheels, static_load).map_err(|source| KcError::Reference {
                axle: position.name(),
                source,
            })?;
        }
        Ok(KcAxle {
            position,
            reference: system,
            track: wheels[0].design_patch.y - wheels[1].design_patch.y,
            wheels,
            compliant: compliant && !axle.compliance.is_rigid(),
            owners,
            links,
            points: [
                side_points(axle, Side::Left),
                side_points(axle, Side::Right),
            ],
            attachments,
        })
    }

    /// A side's design hardpoints (vehicle frame).
    pub(crate) fn design_points(&self, side: Side) -> &Hardpoints {
        match side {
            Side::Left => &self.points[0],
            Side::Right => &self.points[1],
        }
    }

    /// Front or rear.
    pub fn position(&self) -> AxlePosition {
        self.position
    }

    /// Whether the axle has bushings or a subframe.
    pub fn is_compliant(&self) -> bool {
        self.compliant
    }
}

/// A corner's hardpoints where they are (vehicle frame): the left's, or the mirrored left with
/// the right-side overrides.
fn side_points(axle: &AxleDesign, side: Side) -> Hardpoints {
    match side {
        Side::Left => axle.hardpoints.clone(),
        Side::Right => axle.right_hardpoints(),
    }
}

/// A bushing's local frame (columns x_b, y_b, z_b, vehicle axes) on `side_of_car`, and its
/// constant translational and rotational rates along and about those axes (N/m, N·m/rad).
pub(crate) fn bushing_frame(
    spec: &BushingSpec,
    side_of_car: Side,
    default_axis: DVec3,
) -> (DMat3, [f64; 3], [f64; 3]) {
    match spec.form {
        BushingForm::Axisymmetric {
            radial,
            axial,
            conical,
            torsional,
            axis,
        } => {
            let x = axis
                .map_or(default_axis, |a| to_side(side_of_car, a))
                .normalize();
            let y = x.any_orthonormal_vector();
            (
                DMat3::from_cols(x, y, x.cross(y)),
                [axial, radial, radial],
                [torsional, conical, conical],
            )
        }
        BushingForm::Orthotropic {
            frame_x,
            frame_y,
            translational,
            rotational,
        } => {
            let x = to_side(side_of_car, frame_x.normalize());
            let y0 = to_side(side_of_car, frame_y);
            let y = (y0 - x * x.dot(y0)).normalize();
            (
                DMat3::from_cols(x, y, x.cross(y)),
                translational,
                rotational,
            )
        }
    }
}

/// Mirrors a left-frame vector to the right side (Y → −Y).
fn to_side(side: Side, v: DVec3) -> DVec3 {
    match side {
        Side::Left => v,
        Side::Right => mirror_y(v),
    }
}

/// The bar as a vertical coupling of the wheel centres: F = k (Δz_L − Δz_R) with
/// k = K_θ (MR / ℓ_arm)², so a roll φ (Δz_L − Δz_R = t φ, moment F t) gives the ride module's
/// K_φ,arb = K_θ (MR t / ℓ_arm)².
fn bar_rate(axle: &AxleDesign, model: &AxleModel) -> Option<f64> {
    let arb = axle.elastics?.arb?;
    let linkage = model.bar_linkage(&arb)?;
    Some(arb.bar.torsional_rate() * (linkage.motion_ratio / linkage.lever_arm).powi(2))
}

/// Each corner's spring motion ratio at the design position, per wheel-centre travel and per
/// contact-patch travel (None without spring points).
fn motion_ratios(model: &AxleModel) -> [Option<(f64, f64)>; 2] {
    let (Some(wc), Some(cp)) = (
        model.design_step(TravelReference::WheelCentre),
        model.design_step(TravelReference::ContactPatch),
    ) else {
        return [None; 2];
    };
    let pair = |a: Result<f64, _>, b: Result<f64, _>| Some((a.ok()?, b.ok()?));
    [
        pair(
            wc.metrics.left.spring_motion_ratio,
            cp.metrics.left.spring_motion_ratio,
        ),
        pair(
            wc.metrics.right.spring_motion_ratio,
            cp.metrics.right.spring_motion_ratio,
        ),
    ]
}

impl Builder<'_> {
    fn part(&mut self) -> usize {
        self.system.poses.push(Pose::IDENTITY);
        self.system.poses.len() - 1
    }

    /// A flexible subframe: a part for each attachment, the superelement between them.
    fn flexible_subframe(&mut self, condensed: Condensed) {
        let parts: Vec<usize> = condensed.attachments.iter().map(|_| self.part()).collect();
        self.attachments = condensed
            .attachments
            .iter()
            .zip(&parts)
            .zip(&condensed.positions)
            .map(|((a, part), at)| (*a, *part, *at))
            .collect();
        let n = 6 * (parts.len() - 1);
        self.system.superelement = Some(Superelement {
            reference: parts[0],
            parts: parts[1..].to_vec(),
            points: condensed.positions[1..].to_vec(),
            stiffness: condensed.matrix.view((6, 6), (n, n)).into_owned(),
        });
    }

    /// The part a body-side point of `side` sits on: the subframe (or, flexible, its
    /// attachment's part) when it carries the point, else the body.
    fn side_of(&self, side: Side, point: PointId) -> Body {
        if let Some((_, part, _)) = self
            .attachments
            .iter()
            .find(|(a, _, _)| a.point == point && a.side == side)
        {
            return Body::Part(*part);
        }
        let carried = self.compliance.subframe.as_ref().is_some_and(|sf| {
            sf.carries.contains(&point)
                || sf.mounts.contains(&point)
                || (point == PointId::TierodInner && self.compliance.rack_on_subframe)
        });
        match (carried, self.subframe) {
            (true, Some(sf)) => Body::Part(sf),
            _ => Body::Ground,
        }
    }

    /// A bushing of `spec` between `side` and `part` at `at`, its frame for `side_of_car`.
    fn bushing(
        &self,
        spec: &BushingSpec,
        side_of_car: Side,
        side: Body,
        part: Body,
        at: DVec3,
        default_axis: DVec3,
    ) -> Bushing {
        let (frame, t, r) = bushing_frame(spec, side_of_car, default_axis);
        let law = |k: usize, rate: f64| match &spec.curves[k] {
            Some(points) => Stiffness::Curve(points.clone()),
            None => Stiffness::Linear(rate),
        };
        Bushing {
            side,
            part,
            at,
            frame,
            translational: [law(0, t[0]), law(1, t[1]), law(2, t[2])],
            rotational: [law(3, r[0]), law(4, r[1]), law(5, r[2])],
        }
    }

    /// The subframe, rigid or (compliant, with a stiffness) flexible, on its mount bushings
    /// (left and mirrored right), owning the points it lists.
    fn subframe_on_mounts(&mut self, compliant: bool) -> Result<(), KcError> {
        let Some(sf) = &self.compliance.subframe else {
            return Ok(());
        };
        let condensed = if compliant {
            condensed_of_axle(self.axle).map_err(|source| KcError::Subframe {
                axle: self.position.name(),
                source,
            })?
        } else {
            None
        };
        match condensed {
            Some(condensed) => self.flexible_subframe(condensed),
            None => self.subframe = Some(self.part()),
        }
        for side in [Side::Left, Side::Right] {
            let points = side_points(self.axle, side);
            for mount in &sf.mounts {
                let part = self.side_of(side, *mount);
                self.owners.push((side, *mount, part));
                if let (Some(at), Some(spec)) =
                    (points.get(*mount), self.compliance.bushing(*mount))
                {
                    let bushing = self.bushing(spec, side, Body::Ground, part, at, DVec3::X);
                    self.system.bushings.push(bushing);
                }
            }
        }
        Ok(())
    }

    /// The anti-roll bar between the two knuckles at their wheel centres.
    fn bar(&mut self, rate: f64, [l, r]: [&RigWheel; 2]) {
        self.system.bar = Some(Bar {
            left: Point {
                body: Body::Part(self.system.wheels[l.wheel].knuckle),
                at: l.design_center,
            },
            right: Point {
                body: Body::Part(self.system.wheels[r.wheel].knuckle),
                at: r.design_center,
            },
            rate,
        });
    }

    /// One corner: its knuckle, arms or links, tie rod, strut, spring and pad.
    /// `ratio`: the spring's motion ratio per wheel-centre and per contact-patch travel.
    fn corner(
        &mut self,
        side: Side,
        corner: &CornerModel,
        ratio: Option<(f64, f64)>,
    ) -> Result<RigWheel, KcError> {
        let points = side_points(self.axle, side);
        let knuckle = self.part();
        let arms = self.linkage(side, &points, knuckle)?;
        let rocker = match points.get(PointId::RockerPivot) {
            Some(_) => Some(self.rocker(side, &points, knuckle, arms)?),
            None => None,
        };
        if corner.spring().is_some() {
            self.coil_spring(
                side,
                &points,
                ratio,
                [Some(knuckle), arms[0], arms[1], rocker],
            );
        }
        self.record_owners(side, &points, knuckle, arms, rocker);
        let center = points.get(PointId::WheelCenter).unwrap_or_default();
        let spin = to_side(side, corner.spin_axis());
        let patch = to_side(side, corner.contact_patch(&Pose::IDENTITY));
        self.system.wheels.push(Wheel {
            knuckle,
            center,
            spin,
            radius: corner.tyre_radius(),
            pad_z: patch.z,
            patch_force: DVec3::ZERO,
            center_force: DVec3::ZERO,
            moment: DVec3::ZERO,
            inboard_brakes: self.axle.brakes == Brakes::Inboard,
        });
        Ok(RigWheel {
            wheel: self.system.wheels.len() - 1,
            side,
            design_center: center,
            design_patch: patch,
            design_spin: spin,
            tyre_width: self
                .axle
                .wheel
                .tyre
                .map_or(crate::kinematics::DEFAULT_TYRE_WIDTH, |t| t.width()),
        })
    }

    /// The corner's linkage by topology: arms (lower, upper, where it has them), links, tie rod
    /// and, on a MacPherson, the strut.
    fn linkage(
        &mut self,
        side: Side,
        points: &Hardpoints,
        knuckle: usize,
    ) -> Result<[Option<usize>; 2], KcError> {
        use PointId::*;
        let mut arms = [None, None];
        match self.axle.topology {
            Topology::DoubleWishbone => {
                arms[0] = Some(self.arm(side, points, knuckle, [LcaFront, LcaRear, LcaOuter])?);
                arms[1] = Some(self.arm(side, points, knuckle, [UcaFront, UcaRear, UcaOuter])?);
                self.link(side, points, knuckle, TierodInner, TierodOuter);
            }
            Topology::MacPherson => {
                arms[0] = Some(self.arm(side, points, knuckle, [LcaFront, LcaRear, LcaOuter])?);
                self.link(side, points, knuckle, TierodInner, TierodOuter);
                self.strut(side, points, knuckle);
            }
            Topology::FiveLink => {
                for n in 1..=5 {
                    if let Some((inner, outer)) = PointId::link(n) {
                        self.link(side, points, knuckle, inner, outer);
                    }
                }
            }
        }
        Ok(arms)
    }

    /// A MacPherson strut: the knuckle's strut axis through the top mount. With a top-mount
    /// bushing the piston rod is a part: the bushing to the body (its torsion holds the rod's
    /// spin), a cylindrical joint to the strut tube.
    fn strut(&mut self, side: Side, points: &Hardpoints, knuckle: usize) {
        let at = |p: PointId| points.get(p).unwrap_or_default();
        let (top, lower) = (at(PointId::StrutTop), at(PointId::StrutLower));
        let axis = (top - lower).normalize();
        let top_body = match self.compliance.bushing(PointId::StrutTop).cloned() {
            Some(spec) => {
                let rod = self.part();
                let mount = self.side_of(side, PointId::StrutTop);
                let b = self.bushing(&spec, side, mount, Body::Part(rod), top, axis);
                self.system.bushings.push(b);
                self.system
                    .joints
                    .push(Joint::Parallel { rod, knuckle, axis });
                self.owners.push((side, PointId::StrutTop, Body::Part(rod)));
                Body::Part(rod)
            }
            None => self.side_of(side, PointId::StrutTop),
        };
        self.system.joints.push(Joint::StrutAxis {
            top: Point {
                body: top_body,
                at: top,
            },
            knuckle,
            lower,
            axis,
        });
    }

    /// The corner's coil spring, preloaded to carry the static load. `parts`: the knuckle, the
    /// lower and upper arms and the rocker (where the corner has them), which the spring's
    /// lower end may sit on.
    fn coil_spring(
        &mut self,
        side: Side,
        points: &Hardpoints,
        ratio: Option<(f64, f64)>,
        [knuckle, lca, uca, rocker]: [Option<usize>; 4],
    ) {
        let (Some(elastics), Some((mr_wc, mr_cp))) = (self.axle.elastics, ratio) else {
            return;
        };
        let Some(spec) = elastics.spring else {
            return;
        };
        // A wheel rate k_w is k_w / MR² at the spring; the preload P = F_z / MR_cp carries the
        // static load through the all-rigid mechanism (virtual work F_z δz_cp = P δ(−L)).
        let rate = match spec {
            SpringSpec::AtSpring(k) => Some(k),
            SpringSpec::AtWheel(k) => (mr_wc.abs() > 1e-6).then(|| k / (mr_wc * mr_wc)),
            // Refused before the build (`KcError::Unsupported`); it has no spring points.
            SpringSpec::TorsionBar(_) => None,
        };
        let at = |p: PointId| points.get(p).unwrap_or_default();
        let (upper, lower) = (at(PointId::SpringUpper), at(PointId::SpringLower));
        let preload = match (elastics.spring_free_length, rate) {
            // A free length: the spring's own force at the design length; the rig then finds
            // where it carries the static load.
            (Some(free), Some(k)) => k * (free - (upper - lower).length()),
            _ if mr_cp.abs() > 1e-6 => self.static_load / mr_cp,
            _ => 0.0,
        };
        let lower_body = match (self.axle.topology, self.axle.spring_lower_on) {
            (Topology::MacPherson, _) | (_, LowerMount::Knuckle) => knuckle,
            (_, LowerMount::Lca) => lca,
            (_, LowerMount::Uca) => uca,
            (_, LowerMount::Rocker) => rocker,
            // Refused before the build (`KcError::Unsupported`).
            (_, LowerMount::Link(_)) => None,
        };
        if let (Some(rate), Some(lower_body)) = (rate, lower_body) {
            self.system.springs.push(Spring {
                upper: Point {
                    body: self.side_of(side, PointId::SpringUpper),
                    at: upper,
                },
                lower: Point {
                    body: Body::Part(lower_body),
                    at: lower,
                },
                rate,
                preload,
                length: (upper - lower).length(),
            });
        }
    }

    /// For drawing: the part each of the corner's strut, spring and damper points moves with.
    fn record_owners(
        &mut self,
        side: Side,
        points: &Hardpoints,
        knuckle: usize,
        arms: [Option<usize>; 2],
        rocker: Option<usize>,
    ) {
        let k = Body::Part(knuckle);
        let mount = |on: LowerMount| match on {
            LowerMount::Knuckle => k,
            LowerMount::Lca => arms[0].map_or(k, Body::Part),
            LowerMount::Uca => arms[1].map_or(k, Body::Part),
            LowerMount::Rocker => rocker.map_or(k, Body::Part),
            LowerMount::Link(_) => k,
        };
        let (spring_lower, damper_lower) = match self.axle.topology {
            Topology::MacPherson => (k, k),
            _ => (
                mount(self.axle.spring_lower_on),
                mount(self.axle.damper_lower_on),
            ),
        };
        for (id, owner) in [
            (PointId::WheelCenter, k),
            (PointId::StrutLower, k),
            (PointId::StrutTop, self.side_of(side, PointId::StrutTop)),
            (
                PointId::SpringUpper,
                self.side_of(side, PointId::SpringUpper),
            ),
            (PointId::SpringLower, spring_lower),
            (
                PointId::DamperUpper,
                self.side_of(side, PointId::DamperUpper),
            ),
            (PointId::DamperLower, damper_lower),
        ] {
            if points.get(id).is_some() {
                self.owners.push((side, id, owner));
            }
        }
    }

    /// A control arm as a part: inner joints a hinge (both ideal), a ball and a bushing, or two
    /// bushings (axis default: front → rear inner point); the outer joint a ball to the knuckle.
    fn arm(
        &mut self,
        side: Side,
        points: &Hardpoints,
        knuckle: usize,
        [front_id, rear_id, outer_id]: [PointId; 3],
    ) -> Result<usize, KcError> {
        let at = |p: PointId| points.get(p).unwrap_or_default();
        let (front, rear, outer) = (at(front_id), at(rear_id), at(outer_id));
        let arm = self.part();
        let axis = default_axis(front_id, points);
        let spec = |p: PointId| self.compliance.bushing(p).cloned();
        match (spec(front_id), spec(rear_id)) {
            (None, None) => {
                let body = self.side_of(side, front_id);
                let rear_body = self.side_of(side, rear_id);
                self.owners.push((side, front_id, body));
                self.owners.push((side, rear_id, rear_body));
                if rear_body == body {
                    self.system.joints.push(Joint::Hinge {
                        part: arm,
                        side: body,
                        front,
                        rear,
                    });
                } else if !self.attachments.is_empty() {
                    // On two attachments of a flexible subframe: two ball joints, the
                    // attachments free to move apart but for the arm.
                    for (b, p) in [(body, front), (rear_body, rear)] {
                        self.system.joints.push(Joint::Ball(
                            Point { body: b, at: p },
                            Point {
                                body: Body::Part(arm),
                                at: p,
                            },
                        ));
                    }
                } else {
                    return Err(KcError::SplitHinge {
                        axle: self.position.name(),
                        point: front_id,
                        other: rear_id,
                    });
                }
            }
            (front_spec, rear_spec) => {
                for (id, p, spec) in [(front_id, front, front_spec), (rear_id, rear, rear_spec)] {
                    let body = self.side_of(side, id);
                    let owner = if spec.is_some() {
                        Body::Part(arm)
                    } else {
                        body
                    };
                    self.owners.push((side, id, owner));
                    match spec {
                        Some(spec) => {
                            let b = self.bushing(&spec, side, body, Body::Part(arm), p, axis);
                            self.system.bushings.push(b);
                        }
                        None => self.system.joints.push(Joint::Ball(
                            Point { body, at: p },
                            Point {
                                body: Body::Part(arm),
                                at: p,
                            },
                        )),
                    }
                }
            }
        }
        self.owners.push((side, outer_id, Body::Part(knuckle)));
        self.system.joints.push(Joint::Ball(
            Point {
                body: Body::Part(arm),
                at: outer,
            },
            Point {
                body: Body::Part(knuckle),
                at: outer,
            },
        ));
        Ok(arm)
    }

    /// The rocker as a part: an ideal hinge to the body about `rocker_pivot`–`rocker_axis`, the
    /// pushrod a rigid distance from its outer end (on the arm or knuckle `pushrod_on` names)
    /// to `pushrod_inner` on the rocker. What the rocker carries (spring, damper, drop link,
    /// heave spring) rides on the part.
    fn rocker(
        &mut self,
        side: Side,
        points: &Hardpoints,
        knuckle: usize,
        arms: [Option<usize>; 2],
    ) -> Result<usize, KcError> {
        use PointId::*;
        let at = |p: PointId| points.get(p).unwrap_or_default();
        let rocker = self.part();
        let body = self.side_of(side, RockerPivot);
        if self.side_of(side, RockerAxis) != body {
            return Err(KcError::SplitHinge {
                axle: self.position.name(),
                point: RockerPivot,
                other: RockerAxis,
            });
        }
        self.system.joints.push(Joint::Hinge {
            part: rocker,
            side: body,
            front: at(RockerPivot),
            rear: at(RockerAxis),
        });
        let driver = match self.axle.actuation.pushrod_on {
            LowerMount::Lca => arms[0],
            LowerMount::Uca => arms[1],
            LowerMount::Knuckle => Some(knuckle),
            LowerMount::Link(_) | LowerMount::Rocker => None,
        }
        .ok_or(KcError::Unsupported {
            axle: self.position.name(),
            what: "a pushrod on a part the rig does not build",
        })?;
        let (outer, inner) = (at(PushrodOuter), at(PushrodInner));
        self.system.joints.push(Joint::Rod(
            Point {
                body: Body::Part(driver),
                at: outer,
            },
            Point {
                body: Body::Part(rocker),
                at: inner,
            },
            (inner - outer).length(),
        ));
        for (id, owner) in [
            (RockerPivot, body),
            (RockerAxis, body),
            (PushrodOuter, Body::Part(driver)),
            (PushrodInner, Body::Part(rocker)),
            (HeaveLeft, Body::Part(rocker)),
        ] {
            if points.get(id).is_some() {
                self.owners.push((side, id, owner));
            }
        }
        if self.axle.actuation.arb_link_on == LowerMount::Rocker
            && points.get(ArbLinkLower).is_some()
        {
            self.owners.push((side, ArbLinkLower, Body::Part(rocker)));
        }
        self.rockers.push(rocker);
        Ok(rocker)
    }

    /// The heave spring between the two rockers' `heave_left` / `heave_right` (vehicle frame,
    /// default the mirror of `heave_left`): no preload, its design length its free length.
    fn heave_spring(&mut self, rate: f64, left: usize, right: usize) {
        let points = &self.axle.hardpoints;
        let (Some(l), Some(r)) = (
            points.get(PointId::HeaveLeft),
            points.get(PointId::HeaveRight).or_else(|| {
                points
                    .get(PointId::HeaveLeft)
                    .map(|p| to_side(Side::Right, p))
            }),
        ) else {
            return;
        };
        self.system.springs.push(Spring {
            upper: Point {
                body: Body::Part(left),
                at: l,
            },
            lower: Point {
                body: Body::Part(right),
                at: r,
            },
            rate,
            preload: 0.0,
            length: (l - r).length(),
        });
    }

    /// A two-ended link (tie rod, five-link rod): a rigid distance when both ends are ideal,
    /// else a part with a bushing at each bushed end (axis default: inner → outer) and a ball
    /// at an ideal one.
    fn link(
        &mut self,
        side: Side,
        points: &Hardpoints,
        knuckle: usize,
        inner_id: PointId,
        outer_id: PointId,
    ) {
        let at = |p: PointId| points.get(p).unwrap_or_default();
        let (inner, outer) = (at(inner_id), at(outer_id));
        let body = self.side_of(side, inner_id);
        let (inner_spec, outer_spec) = (
            self.compliance.bushing(inner_id).cloned(),
            self.compliance.bushing(outer_id).cloned(),
        );
        self.owners.push((side, outer_id, Body::Part(knuckle)));
        if inner_spec.is_none() && outer_spec.is_none() {
            self.owners.push((side, inner_id, body));
            self.system.joints.push(Joint::Rod(
                Point { body, at: inner },
                Point {
                    body: Body::Part(knuckle),
                    at: outer,
                },
                (outer - inner).length(),
            ));
            return;
        }
        let link = Body::Part(self.part());
        let axis = default_axis(inner_id, points);
        let inner_owner = if inner_spec.is_some() { link } else { body };
        self.owners.push((side, inner_id, inner_owner));
        for (p, spec, side_body, part_body) in [
            (inner, inner_spec, body, link),
            (outer, outer_spec, link, Body::Part(knuckle)),
        ] {
            match spec {
                Some(spec) => {
                    let b = self.bushing(&spec, side, side_body, part_body, p, axis);
                    self.system.bushings.push(b);
                }
                None => self.system.joints.push(Joint::Ball(
                    Point {
                        body: side_body,
                        at: p,
                    },
                    Point {
                        body: part_body,
                        at: p,
                    },
                )),
            }
        }
    }
}

/// Every bushing of an axle where it is drawn: both corners' points and each bushing's local
/// x axis as the rig builds it (the arm's pivot axis, the link's own, the given axis or
/// frame_x, mirrored on the right; vehicle X otherwise).
pub fn bushing_marks(axle: &AxleDesign) -> Vec<(DVec3, DVec3)> {
    let mut out = Vec::new();
    for side in [Side::Left, Side::Right] {
        let points = side_points(axle, side);
        for (point, spec) in &axle.compliance.bushings {
            let Some(at) = points.get(*point) else {
                continue;
            };
            let given = match spec.form {
                BushingForm::Axisymmetric { axis, .. } => axis,
                BushingForm::Orthotropic { frame_x, .. } => Some(frame_x),
            };
            let axis = match given {
                Some(a) => to_side(side, a),
                None => default_axis(*point, &points),
            };
            out.push((at, axis));
        }
    }
    out
}

/// The default bushing axis at `point` (docs/definitions.md): an arm's inner pivots along the arm's
/// pivot axis (front → rear), a link's ends along the link (inner → outer), else vehicle X.
fn default_axis(point: PointId, points: &Hardpoints) -> DVec3 {
    use PointId::*;
    let between = |a: PointId, b: PointId| match (points.get(a), points.get(b)) {
        (Some(a), Some(b)) => (b - a).normalize_or(DVec3::X),
        _ => DVec3::X,
    };
    match point {
        LcaFront | LcaRear => between(LcaFront, LcaRear),
        UcaFront | UcaRear => between(UcaFront, UcaRear),
        TierodInner => between(TierodInner, TierodOuter),
        _ => match point.part() {
            crate::kinematics::Part::Link(n) => {
                PointId::link(n).map_or(DVec3::X, |(inner, outer)| between(inner, outer))
            }
            _ => DVec3::X,
        },
    }
}

/// A corner's links for drawing: its rods (the rack-driven one the steering link) and the
/// MacPherson strut, by their end points.
fn corner_links(corner: &CornerModel) -> Vec<(PointId, PointId, crate::kinematics::LinkKind)> {
    use crate::kinematics::LinkKind;
    let mut links: Vec<_> = corner
        .rods()
        .iter()
        .map(|rod| {
            let kind = if rod.rack_driven {
                LinkKind::SteerLink
            } else {
                LinkKind::Link
            };
            (rod.ends[0], rod.ends[1], kind)
        })
        .collect();
    if corner.strut_axis().is_some() {
        links.push((PointId::StrutLower, PointId::StrutTop, LinkKind::Strut));
    }
    links
}

/// Moves both pads together until each carries `static_load`: the static position of springs
/// with a free length. Newton on the pad height, its slope the wheel rate from the tangent
/// (dF_z/dz = −dλ_pad for a unit pad rate).
fn settle(
    system: &mut System,
    wheels: &[RigWheel; 2],
    static_load: f64,
) -> Result<(), super::EquilibriumError> {
    let pad_rows: Vec<usize> = wheels
        .iter()
        .map(|w| system.rows() - system.wheels.len() + w.wheel)
        .collect();
    for _ in 0..30 {
        let force = -0.5 * pad_rows.iter().map(|r| system.multipliers[*r]).sum::<f64>();
        if (force - static_load).abs() < 1e-6 {
            return Ok(());
        }
        let factor = super::system::Factor::at(system)?;
        let n = 6 * system.poses.len();
        let mut rhs = nalgebra::DVector::zeros(n + system.rows());
        for row in &pad_rows {
            rhs[n + row] = 1.0;
        }
        let x = factor
            .solve(&rhs)
            .ok_or(super::EquilibriumError::Singular)?;
        let rate = -0.5 * pad_rows.iter().map(|r| x[n + r]).sum::<f64>();
        if rate.abs() < 1e-9 {
            return Err(super::EquilibriumError::Singular);
        }
        let dz = ((static_load - force) / rate).clamp(-0.05, 0.05);
        for w in wheels {
            system.wheels[w.wheel].pad_z += dz;
        }
        system.solve(30)?;
    }
    let force = -0.5 * pad_rows.iter().map(|r| system.multipliers[*r]).sum::<f64>();
    Err(super::EquilibriumError::NotSettled {
        steps: 30,
        load: static_load,
        off: force - static_load,
    })
}
