//! The editable design: plain data in SI units, left-corner hardpoints in the ISO 8855 vehicle
//! frame (see the module doc of [`crate::kinematics`]). Files map onto it in `crate::io`.

pub use super::points::Hardpoints;
use super::points::PointId;
pub(crate) use super::points::mirror_y;
use glam::DVec3;

/// Suspension topology of one axle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Topology {
    /// Upper and lower A-arms (each two rods sharing the outer ball joint) and a tie rod.
    DoubleWishbone,
    /// Lower A-arm, a strut whose knuckle-fixed axis passes through the body-side top mount, and
    /// a tie rod.
    MacPherson,
    /// Five ball-jointed rods; one of them (`steer_link`) is the toe or steering link.
    FiveLink,
}

impl Topology {
    /// The name used in design files (`double_wishbone`, `macpherson`, `five_link`).
    pub fn file_name(self) -> &'static str {
        match self {
            Topology::DoubleWishbone => "double_wishbone",
            Topology::MacPherson => "macpherson",
            Topology::FiveLink => "five_link",
        }
    }

    /// Hardpoints this topology cannot be built without (left corner).
    pub(crate) fn required_points(self) -> &'static [PointId] {
        let all = self.points();
        &all[..all.len() - self.optional_points().len()]
    }

    /// Hardpoints this topology accepts but does not need (spring and damper ends).
    pub(crate) fn optional_points(self) -> &'static [PointId] {
        let all = self.points();
        let optional = match self {
            Topology::MacPherson => 2,
            Topology::DoubleWishbone | Topology::FiveLink => 4,
        };
        &all[all.len() - optional..]
    }

    /// Every point this topology knows: the required ones, then the optional ones.
    pub fn points(self) -> &'static [PointId] {
        use PointId::*;
        match self {
            Topology::DoubleWishbone => &[
                LcaFront,
                LcaRear,
                LcaOuter,
                UcaFront,
                UcaRear,
                UcaOuter,
                TierodInner,
                TierodOuter,
                WheelCenter,
                SpringLower,
                SpringUpper,
                DamperLower,
                DamperUpper,
            ],
            Topology::MacPherson => &[
                LcaFront,
                LcaRear,
                LcaOuter,
                StrutTop,
                StrutLower,
                TierodInner,
                TierodOuter,
                WheelCenter,
                SpringLower,
                SpringUpper,
            ],
            Topology::FiveLink => &[
                Link1Inner,
                Link1Outer,
                Link2Inner,
                Link2Outer,
                Link3Inner,
                Link3Outer,
                Link4Inner,
                Link4Outer,
                Link5Inner,
                Link5Outer,
                WheelCenter,
                SpringLower,
                SpringUpper,
                DamperLower,
                DamperUpper,
            ],
        }
    }

    /// Whether `point` is a point of this topology or of an optional mechanism any topology
    /// may have ([`ACTUATION_POINTS`]).
    pub(crate) fn knows_point(self, point: PointId) -> bool {
        self.points().contains(&point) || ACTUATION_POINTS.contains(&point)
    }
}

/// Points of the optional mechanisms every topology accepts (docs/definitions.md "optional
/// points"): the anti-roll bar's drop link and pivot, the half shaft's CV joints, the pushrod
/// and rocker, the heave spring's ends.
pub const ACTUATION_POINTS: &[PointId] = {
    use PointId::*;
    &[
        ArbAxis,
        ArbLinkLower,
        ArbLinkUpper,
        ArbPivot,
        CvInner,
        CvOuter,
        HeaveLeft,
        HeaveRight,
        PushrodInner,
        PushrodOuter,
        RockerAxis,
        RockerPivot,
    ]
};

/// How the anti-roll bar's two sides are joined (docs/definitions.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BarKind {
    /// A U-bar: a torsion tube along its axis with a lever each side; twist = θ_L − θ_R.
    #[default]
    U,
    /// A T-bar: one lever at the centre, free in heave, turned by half the difference of the
    /// two drop links' lever angles.
    T,
}

impl BarKind {
    /// `u` or `t`, as design files write it.
    pub fn file_name(self) -> &'static str {
        match self {
            BarKind::U => "u",
            BarKind::T => "t",
        }
    }
}

/// What drives the optional mechanisms: the part the pushrod and the bar's drop link sit on,
/// and the bar's kind. Used only where the design gives the mechanism's points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ActuationSetup {
    /// `pushrod_on`: lca, uca or knuckle.
    pub pushrod_on: LowerMount,
    /// `arb_link_on`: lca, uca, knuckle (strut), linkN or rocker.
    pub arb_link_on: LowerMount,
    pub bar_kind: BarKind,
}

impl Default for ActuationSetup {
    fn default() -> Self {
        ActuationSetup {
            pushrod_on: LowerMount::Lca,
            arb_link_on: LowerMount::Lca,
            bar_kind: BarKind::U,
        }
    }
}

/// Where the brake torque is reacted, which sets the anti-dive reaction point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Brakes {
    /// Brakes at the wheel: the force acts at the contact patch.
    Outboard,
    /// Brakes on the body: the force acts at the wheel centre.
    Inboard,
}

/// How the axle is driven, which sets the anti-squat reaction point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Drive {
    /// Not driven: the anti-drive column is undefined.
    None,
    /// Body-mounted differential with half shafts: the force acts at the wheel centre.
    HalfShaft,
    /// Axle-housed drive: the force acts at the contact patch.
    SolidAxle,
}

/// The part a spring's or damper's lower end, a pushrod or a drop link is fixed to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LowerMount {
    /// The lower control arm (rotating about `lca_front`–`lca_rear`).
    Lca,
    /// The upper control arm (rotating about `uca_front`–`uca_rear`).
    Uca,
    /// The knuckle (for a MacPherson strut, the strut tube is knuckle-fixed).
    Knuckle,
    /// Link N (1 to 5) of a five-link: the point must lie on the link's axis.
    Link(u8),
    /// The rocker the pushrod turns.
    Rocker,
}

impl LowerMount {
    /// The name in design files: `lca`, `uca`, `knuckle`, `link3`, `rocker`.
    pub fn file_name(self) -> String {
        match self {
            LowerMount::Lca => "lca".into(),
            LowerMount::Uca => "uca".into(),
            LowerMount::Knuckle => "knuckle".into(),
            LowerMount::Link(n) => format!("link{n}"),
            LowerMount::Rocker => "rocker".into(),
        }
    }

    /// The part as people name it: `lower arm`, `link 3`, `rocker`.
    pub fn label(self) -> String {
        match self {
            LowerMount::Lca => "lower arm".into(),
            LowerMount::Uca => "upper arm".into(),
            LowerMount::Knuckle => "knuckle".into(),
            LowerMount::Link(n) => format!("link {n}"),
            LowerMount::Rocker => "rocker".into(),
        }
    }

    /// The mount a design file names (`strut` is the knuckle-fixed strut tube).
    pub fn from_file_name(name: &str) -> Option<LowerMount> {
        Some(match name {
            "lca" => LowerMount::Lca,
            "uca" => LowerMount::Uca,
            "knuckle" | "strut" => LowerMount::Knuckle,
            "rocker" => LowerMount::Rocker,
            _ => LowerMount::Link(match name {
                "link1" => 1,
                "link2" => 2,
                "link3" => 3,
                "link4" => 4,
                "link5" => 5,
                _ => return None,
            }),
        })
    }
}

/// Wheel set-up at the design position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WheelSetup {
    /// Static camber (rad), + = top outward.
    pub static_camber: f64,
    /// Static toe (rad), + = toe-in.
    pub static_toe: f64,
    /// Loaded tyre radius (m): wheel centre to contact patch in the wheel plane.
    pub tyre_loaded_radius: f64,
    /// The tyre's size, where the design gives it (its unloaded radius and width).
    pub tyre: Option<TyreSize>,
    /// The wheel's spin inertia (kg·m²); `None`: the simulation's default from the wheel's
    /// size (`vehicle::model::default_spin_inertia`).
    pub spin_inertia: Option<f64>,
}

/// Set-up adjustments as a mechanic makes them, stored with the design (SI: m) and built into
/// the geometry the kinematics solve (`kinematics::setup::baked`): the hardpoints stay as
/// drawn, at zero adjustment.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SetupAdjustments {
    /// The tie rod (a five-link's toe link) longer by this much: the turnbuckle.
    pub tie_rod: f64,
    /// A shim stack between the upright and the upper ball joint (`uca_outer`).
    pub camber_shim: f64,
    /// The shims' direction (vehicle frame at the design position, left corner); `None` =
    /// outboard, +Y.
    pub shim_normal: Option<DVec3>,
    /// The pushrod (or pullrod) longer by this much.
    pub pushrod: f64,
}

impl SetupAdjustments {
    /// Whether nothing is adjusted.
    pub fn is_none(&self) -> bool {
        self.tie_rod == 0.0 && self.camber_shim == 0.0 && self.pushrod == 0.0
    }

    /// The shims' unit direction, outboard by default; `None` for a normal of no length.
    pub fn shim_direction(&self) -> Option<DVec3> {
        self.shim_normal.unwrap_or(DVec3::Y).try_normalize()
    }
}

/// One wheel's static vertical tyre force (N), where the design gives what it follows from: the
/// K&C rig's `static_load`, else the sprung mass's share at this axle (statics: front
/// `m g b / L`, rear `m g a / L`, a = −cg_x, b = L − a) halved, plus the unsprung weight.
pub fn static_tyre_load(
    vehicle: &Vehicle,
    position: AxlePosition,
    elastics: Option<&ElasticSetup>,
    compliance: &ComplianceSetup,
) -> Option<f64> {
    if compliance.static_load > 0.0 {
        return Some(compliance.static_load);
    }
    let unsprung = elastics?.unsprung_mass;
    let mass = vehicle.mass?;
    let (l, a) = (vehicle.wheelbase, -mass.cg_x);
    let share = match position {
        AxlePosition::Front => (l - a) / l,
        AxlePosition::Rear => a / l,
    };
    (0.0..=1.0)
        .contains(&share)
        .then_some((0.5 * mass.mass * share + unsprung) * crate::units::G)
}

/// The sprung weight on one wheel (N): its static tyre force ([`static_tyre_load`]) less its
/// unsprung weight, what the corner spring carries at rest.
pub fn sprung_wheel_load(
    vehicle: &Vehicle,
    position: AxlePosition,
    elastics: &ElasticSetup,
    compliance: &ComplianceSetup,
) -> Option<f64> {
    static_tyre_load(vehicle, position, Some(elastics), compliance)
        .map(|load| load - elastics.unsprung_mass * crate::units::G)
}

/// A tyre's size as its sidewall gives it (SI: m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TyreSize {
    /// ISO metric (ETRTO) `205/55 R16`: section width, aspect ratio (sidewall height over
    /// width, a fraction), rim diameter.
    Metric { width: f64, aspect: f64, rim: f64 },
    /// Flotation `20.5x7.0-13` (racing, Formula Student): overall diameter, section width, rim
    /// diameter.
    Flotation { diameter: f64, width: f64, rim: f64 },
}

impl TyreSize {
    /// The unloaded radius (m): metric `rim/2 + width · aspect` (ETRTO), flotation
    /// `diameter/2`.
    pub fn unloaded_radius(&self) -> f64 {
        match *self {
            TyreSize::Metric { width, aspect, rim } => 0.5 * rim + width * aspect,
            TyreSize::Flotation { diameter, .. } => 0.5 * diameter,
        }
    }

    /// The section width (m).
    pub fn width(&self) -> f64 {
        match *self {
            TyreSize::Metric { width, .. } | TyreSize::Flotation { width, .. } => width,
        }
    }

    /// The rim diameter (m).
    pub fn rim(&self) -> f64 {
        match *self {
            TyreSize::Metric { rim, .. } | TyreSize::Flotation { rim, .. } => rim,
        }
    }

    /// The loaded radius under a static vertical load `load` (N) on a tyre of vertical rate
    /// `rate` (N/m): the unloaded radius less the deflection `load / rate` (a linear tyre,
    /// as the ride model's).
    pub fn loaded_radius(&self, load: f64, rate: f64) -> f64 {
        self.unloaded_radius() - load / rate
    }
}

/// One axle: topology, load paths and the left-corner hardpoints.
#[derive(Clone, Debug, PartialEq)]
pub struct AxleDesign {
    pub topology: Topology,
    pub brakes: Brakes,
    pub drive: Drive,
    /// Five-link only: which link (1 to 5) is the steering or toe link.
    pub steer_link: Option<u8>,
    pub spring_lower_on: LowerMount,
    pub damper_lower_on: LowerMount,
    /// What the pushrod and the bar's drop links sit on, and the bar's kind.
    pub actuation: ActuationSetup,
    /// Left corner (Y > 0).
    pub hardpoints: Hardpoints,
    /// Right-corner points that differ from the mirrored left ones, in the vehicle frame (Y < 0).
    pub right_overrides: Hardpoints,
    pub wheel: WheelSetup,
    /// Springs, bar, dampers and unsprung mass, if the design gives them.
    pub elastics: Option<ElasticSetup>,
    /// The set-up adjustments built into this axle on top of its hardpoints.
    pub setup: SetupAdjustments,
    /// Bushings, subframe and the K&C rig's static load (docs/definitions.md "Compliance and K&C").
    pub compliance: ComplianceSetup,
    /// Where a Chrono subsystem's origin lies in the vehicle frame (m), remembered by an
    /// import (`[axle.chrono] origin_mm`) so an export without a template writes the file's
    /// own numbers back; `None` for an axle that did not come from Chrono.
    pub chrono_origin: Option<DVec3>,
    /// The PAC2002 property file of this axle's tyres for the full-vehicle simulation, as the
    /// design names it (`[axle.wheel] tyre_file`, a path relative to the design file); `None`:
    /// linear tyres only.
    pub tyre_file: Option<String>,
}

/// What makes an axle compliant, and the rig's reference load. Empty by default: every joint
/// ideal, no subframe, no static load.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ComplianceSetup {
    /// Static vertical tyre force of one wheel (N) in the reference state.
    pub static_load: f64,
    /// Whether the tie rods' inner ends sit on the subframe.
    pub rack_on_subframe: bool,
    /// Bushings by hardpoint, in point order.
    pub bushings: Vec<(PointId, BushingSpec)>,
    pub subframe: Option<SubframeSpec>,
}

impl ComplianceSetup {
    /// Whether the axle complies on the K&C rig: bushings or a subframe (whose mounts have
    /// them). The handling model then takes its steer, camber and roll stiffness from the rig.
    pub fn is_compliant(&self) -> bool {
        !self.bushings.is_empty() || self.subframe.is_some()
    }

    /// The bushing at `point`, if any.
    pub fn bushing(&self, point: PointId) -> Option<&BushingSpec> {
        self.bushings
            .iter()
            .find(|(p, _)| *p == point)
            .map(|(_, b)| b)
    }

    /// Whether the axle has anything compliant.
    pub fn is_rigid(&self) -> bool {
        self.bushings.is_empty() && self.subframe.is_none()
    }
}

/// A bushing's stiffness (SI: N/m, N·m/rad), with optional force–deflection curves per local
/// direction (x, y, z, rx, ry, rz; SI pairs) that replace the constant.
#[derive(Clone, Debug, PartialEq)]
pub struct BushingSpec {
    pub form: BushingForm,
    pub curves: [Option<Vec<(f64, f64)>>; 6],
}

/// How a bushing's frame and rates are given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BushingForm {
    /// x_b along `axis` (default: the arm's pivot axis, front → rear inner point; a link's own
    /// axis; otherwise vehicle X): radial rate in y_b and z_b, axial in x_b, conical about y_b
    /// and z_b, torsional about x_b.
    Axisymmetric {
        radial: f64,
        axial: f64,
        conical: f64,
        torsional: f64,
        axis: Option<DVec3>,
    },
    /// Any frame (`frame_y` is made orthogonal to `frame_x`), rates along and about its axes.
    Orthotropic {
        frame_x: DVec3,
        frame_y: DVec3,
        translational: [f64; 3],
        rotational: [f64; 3],
    },
}

/// One rate of a bushing as the design file, design paths and the K&C window name it: the four
/// of an axisymmetric bushing, the six components of an orthotropic one. The one place a
/// bushing rate's key and unit are spelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BushingRate {
    Radial,
    Axial,
    Conical,
    Torsional,
    TranslationalX,
    TranslationalY,
    TranslationalZ,
    RotationalX,
    RotationalY,
    RotationalZ,
}

impl BushingRate {
    /// Every rate: the axisymmetric four, then the orthotropic six.
    pub const ALL: [BushingRate; 10] = [
        BushingRate::Radial,
        BushingRate::Axial,
        BushingRate::Conical,
        BushingRate::Torsional,
        BushingRate::TranslationalX,
        BushingRate::TranslationalY,
        BushingRate::TranslationalZ,
        BushingRate::RotationalX,
        BushingRate::RotationalY,
        BushingRate::RotationalZ,
    ];

    /// The rates `form` has.
    pub fn of(form: &BushingForm) -> &'static [BushingRate] {
        match form {
            BushingForm::Axisymmetric { .. } => &Self::ALL[..4],
            BushingForm::Orthotropic { .. } => &Self::ALL[4..],
        }
    }

    /// The K&C window's bushing table's four columns: what each shows of an axisymmetric
    /// bushing and of an orthotropic one (radial / x, axial / y, conical / rz, torsional / rx).
    pub const COLUMNS: [(BushingRate, BushingRate); 4] = [
        (BushingRate::Radial, BushingRate::TranslationalX),
        (BushingRate::Axial, BushingRate::TranslationalY),
        (BushingRate::Conical, BushingRate::RotationalZ),
        (BushingRate::Torsional, BushingRate::RotationalX),
    ];

    /// The rates of `form` in [`BushingRate::COLUMNS`].
    pub fn shown(form: &BushingForm) -> [BushingRate; 4] {
        let axisymmetric = matches!(form, BushingForm::Axisymmetric { .. });
        Self::COLUMNS.map(|(a, o)| if axisymmetric { a } else { o })
    }

    /// Its short name: `radial`, `x`, `rz`.
    pub fn name(self) -> &'static str {
        use BushingRate::*;
        match self {
            Radial => "radial",
            Axial => "axial",
            Conical => "conical",
            Torsional => "torsional",
            TranslationalX => "x",
            TranslationalY => "y",
            TranslationalZ => "z",
            RotationalX => "rx",
            RotationalY => "ry",
            RotationalZ => "rz",
        }
    }

    /// The key in the file (an orthotropic component's array: `translational_n_per_mm`).
    pub fn file_key(self) -> &'static str {
        use BushingRate::*;
        match self {
            Radial => "radial_n_per_mm",
            Axial => "axial_n_per_mm",
            Conical => "conical_nm_per_deg",
            Torsional => "torsional_nm_per_deg",
            TranslationalX | TranslationalY | TranslationalZ => "translational_n_per_mm",
            RotationalX | RotationalY | RotationalZ => "rotational_nm_per_deg",
        }
    }

    /// The key in a design path: the file key, an orthotropic component with its axis
    /// (`translational_n_per_mm.x`).
    pub fn path_key(self) -> &'static str {
        use BushingRate::*;
        match self {
            TranslationalX => "translational_n_per_mm.x",
            TranslationalY => "translational_n_per_mm.y",
            TranslationalZ => "translational_n_per_mm.z",
            RotationalX => "rotational_nm_per_deg.x",
            RotationalY => "rotational_nm_per_deg.y",
            RotationalZ => "rotational_nm_per_deg.z",
            other => other.file_key(),
        }
    }

    /// The unit the file, the paths and the window give it in (SI inside: N/m, N·m/rad).
    pub fn unit(self) -> crate::units::Unit {
        use BushingRate::*;
        match self {
            Radial | Axial | TranslationalX | TranslationalY | TranslationalZ => {
                crate::units::Unit::NPerMm
            }
            _ => crate::units::Unit::NmPerDeg,
        }
    }

    /// The rate in `form` (SI), where the form has it.
    pub fn get(self, form: &BushingForm) -> Option<f64> {
        let mut form = *form;
        self.get_mut(&mut form).map(|v| *v)
    }

    /// The rate in `form` (SI) to edit, where the form has it.
    pub fn get_mut(self, form: &mut BushingForm) -> Option<&mut f64> {
        use BushingRate::*;
        match form {
            BushingForm::Axisymmetric {
                radial,
                axial,
                conical,
                torsional,
                ..
            } => match self {
                Radial => Some(radial),
                Axial => Some(axial),
                Conical => Some(conical),
                Torsional => Some(torsional),
                _ => None,
            },
            BushingForm::Orthotropic {
                translational,
                rotational,
                ..
            } => match self {
                TranslationalX => Some(&mut translational[0]),
                TranslationalY => Some(&mut translational[1]),
                TranslationalZ => Some(&mut translational[2]),
                RotationalX => Some(&mut rotational[0]),
                RotationalY => Some(&mut rotational[1]),
                RotationalZ => Some(&mut rotational[2]),
                _ => None,
            },
        }
    }
}

/// A subframe on its mount bushings, carrying body-side points: one rigid body, or elastic
/// (docs/definitions.md "Flexible subframe").
#[derive(Clone, Debug, PartialEq)]
pub struct SubframeSpec {
    /// Body-side points that sit on the subframe (both sides).
    pub carries: Vec<PointId>,
    /// Its mount points (left side; the right ones mirrored), each with a bushing.
    pub mounts: Vec<PointId>,
    /// Its elasticity: `None` for a rigid body.
    pub elastic: Option<SubframeElastic>,
}

/// How a flexible subframe's stiffness is given.
#[derive(Clone, Debug, PartialEq)]
pub enum SubframeElastic {
    /// A frame of members between named nodes, carried points and mounts.
    Frame(FrameSpec),
    /// A condensed stiffness matrix from an FE tool.
    Condensed(CondensedSpec),
}

/// A subframe's tube frame: its own nodes (left side, mirrored) and members.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameSpec {
    /// Named nodes at their left-side positions (vehicle frame, m); a node at y = 0 is one node.
    pub nodes: Vec<(String, DVec3)>,
    pub members: Vec<MemberSpec>,
}

/// One end of a member: a frame node, a carried point or a mount, on the left (mirrored with
/// the member) or named `NAME.right`.
#[derive(Clone, Debug, PartialEq)]
pub struct MemberEnd {
    pub name: String,
    pub right: bool,
}

impl std::fmt::Display for MemberEnd {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name)?;
        if self.right {
            f.write_str(".right")?;
        }
        Ok(())
    }
}

/// A straight Euler–Bernoulli frame member (SI: m², m⁴, Pa, kg/m³).
#[derive(Clone, Debug, PartialEq)]
pub struct MemberSpec {
    pub from: MemberEnd,
    pub to: MemberEnd,
    pub section: Section,
    /// A vector in the section's local x–y plane (vehicle frame); `None`: the vehicle axis
    /// least aligned with the member.
    pub orientation: Option<DVec3>,
    pub e: f64,
    pub g: f64,
    pub density: f64,
}

/// Steel, the members' default: E (Pa), G (Pa), ρ (kg/m³).
pub const STEEL: (f64, f64, f64) = (210e9, 81e9, 7850.0);

/// A member's cross-section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Section {
    /// A round tube: outer diameter and wall (m).
    Tube { outer: f64, wall: f64 },
    /// Given properties: area A (m²), second moments I_y, I_z and torsion constant J (m⁴).
    General { area: f64, iy: f64, iz: f64, j: f64 },
}

impl Section {
    /// (A, I_y, I_z, J): a tube's A = π(D² − d²)/4, I = π(D⁴ − d⁴)/64, J = 2I.
    pub fn properties(&self) -> (f64, f64, f64, f64) {
        match *self {
            Section::Tube { outer, wall } => {
                let inner = (outer - 2.0 * wall).max(0.0);
                let area = std::f64::consts::PI * (outer.powi(2) - inner.powi(2)) / 4.0;
                let i = std::f64::consts::PI * (outer.powi(4) - inner.powi(4)) / 64.0;
                (area, i, i, 2.0 * i)
            }
            Section::General { area, iy, iz, j } => (area, iy, iz, j),
        }
    }

    /// The diameter drawn (m): a tube's own, else that of a solid round bar of the same area.
    pub fn drawn_diameter(&self) -> f64 {
        match *self {
            Section::Tube { outer, .. } => outer,
            Section::General { area, .. } => (4.0 * area / std::f64::consts::PI).sqrt(),
        }
    }
}

/// A condensed stiffness matrix read from a file (Nastran DMIG punch or CSV), already mapped
/// onto the attachments by name and converted to SI.
#[derive(Clone, Debug, PartialEq)]
pub struct CondensedSpec {
    /// The file as the design names it (relative to the design file).
    pub file: String,
    /// The DMIG matrix name to read (`KAAX` by default).
    pub matrix_name: Option<String>,
    /// The file's grid ids (or CSV labels) and the attachment each is (`lca_front.left`).
    pub grids: Vec<(String, String)>,
    /// The file's length and force units, as a factor to m and to N.
    pub length_to_m: f64,
    pub force_to_n: f64,
    /// The matrix once read: attachment names in the file's order and the square matrix
    /// (6 dof each, x y z rx ry rz, SI), row-major. `None` until the file is read.
    pub matrix: Option<(Vec<String>, Vec<f64>)>,
}

impl AxleDesign {
    /// The default lower mount of springs and dampers for a topology: the lower arm for a double
    /// wishbone, the knuckle (strut tube or upright) otherwise.
    pub(crate) fn default_lower_mount(topology: Topology) -> LowerMount {
        match topology {
            Topology::DoubleWishbone => LowerMount::Lca,
            Topology::MacPherson | Topology::FiveLink => LowerMount::Knuckle,
        }
    }

    /// What `point` moves with, as the hardpoint table says it: `body` (or `subframe`), `knuckle`,
    /// `strut`, `lower arm`, `rocker`, `bar lever`, …
    pub fn moves_with(&self, point: PointId) -> String {
        use PointId::*;
        let carried = |on: LowerMount| match (on, self.topology) {
            (LowerMount::Knuckle, Topology::MacPherson) => "strut".to_owned(),
            (on, _) => on.label(),
        };
        match point {
            _ if point.on_body() => {
                let on_subframe = self
                    .compliance
                    .subframe
                    .as_ref()
                    .is_some_and(|s| s.carries.contains(&point) || s.mounts.contains(&point));
                if on_subframe { "subframe" } else { "body" }.to_owned()
            }
            SpringLower => carried(self.spring_lower_on),
            DamperLower => carried(self.damper_lower_on),
            PushrodOuter => carried(self.actuation.pushrod_on),
            ArbLinkLower => carried(self.actuation.arb_link_on),
            PushrodInner | HeaveLeft | HeaveRight => "rocker".to_owned(),
            ArbLinkUpper => "bar lever".to_owned(),
            _ => "knuckle".to_owned(),
        }
    }

    /// Whether the axle's subframe is elastic (a frame or an imported matrix).
    pub fn has_flexible_subframe(&self) -> bool {
        self.compliance
            .subframe
            .as_ref()
            .is_some_and(|s| s.elastic.is_some())
    }

    /// The right corner's points in the vehicle frame: mirrored left points with the overrides.
    pub fn right_hardpoints(&self) -> Hardpoints {
        let mut right = self.hardpoints.mirrored();
        for (id, p) in self.right_overrides.iter() {
            right.set(id, p);
        }
        right
    }
}

/// Whole-vehicle data the axle metrics need.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vehicle {
    /// Front to rear axle (m); the rear wheel centres sit at X = -wheelbase.
    pub wheelbase: f64,
    /// Static CG height above ground (m), used by the anti-geometry.
    pub cg_height: f64,
    /// Share of the braking force on the front axle (0..=1).
    pub front_brake_fraction: f64,
    /// Share of the drive force on the front axle (0..=1).
    pub front_drive_fraction: f64,
    /// Sprung-mass data for ride and roll, if the design gives it.
    pub mass: Option<MassProperties>,
    /// Tyre and inertia data for the handling model, if the design gives it.
    pub handling: Option<HandlingSetup>,
}

impl Vehicle {
    /// The sprung CG (m, vehicle frame: on the centreline at its station and static height),
    /// where the design gives its station.
    pub fn cg(&self) -> Option<glam::DVec3> {
        self.mass
            .map(|m| glam::DVec3::new(m.cg_x, 0.0, self.cg_height))
    }
}

/// What the handling model needs beyond geometry, mass and rates (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandlingSetup {
    /// Default forward speed (m/s).
    pub speed: f64,
    /// Steering-wheel angle per road-wheel angle.
    pub steering_ratio: f64,
    /// Yaw inertia of the whole car (kg·m²).
    pub yaw_inertia: f64,
    /// Roll-yaw product of inertia of the sprung mass I_xz = ∫ x z dm (kg·m²), in ISO 8855 body
    /// axes through the sprung CG (x forward, z up): + when the mass ahead of the CG sits
    /// higher than the mass behind it. It enters as I_z ṙ − I_xz ṗ and I_x ṗ − I_xz ṙ (Segel).
    pub roll_yaw_product: f64,
    /// Cornering stiffness per tyre (N/rad).
    pub front_cornering_stiffness: f64,
    pub rear_cornering_stiffness: f64,
    /// Camber stiffness per tyre (N/rad).
    pub camber_stiffness: f64,
    /// Fraction of an axle's cornering stiffness lost when the load transfer equals the static
    /// wheel load (the loss goes with its square).
    pub load_sensitivity: f64,
    /// Steer compliance of each axle (rad of steer per N of axle lateral force).
    pub front_steer_compliance: f64,
    pub rear_steer_compliance: f64,
}

/// The sprung mass and its inertias (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Sprung mass (kg).
    pub mass: f64,
    /// X of the sprung CG (m): negative, behind the front axle.
    pub cg_x: f64,
    /// Pitch inertia about the CG, as the design gives it.
    pub pitch: PitchSpec,
    /// Roll inertia of the sprung mass about the longitudinal (X) axis through its CG (kg·m²),
    /// if given; the handling model adds m_s h'² to move it to the roll axis.
    pub roll_inertia: Option<f64>,
}

/// The pitch inertia, as a radius of gyration (m) or directly (kg·m²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PitchSpec {
    Gyradius(f64),
    Inertia(f64),
}

impl MassProperties {
    /// Pitch inertia about the CG (kg·m²): m k² for a gyradius k.
    pub(crate) fn pitch_inertia(&self) -> f64 {
        match self.pitch {
            PitchSpec::Gyradius(k) => self.mass * k * k,
            PitchSpec::Inertia(i) => i,
        }
    }
}

/// Springs, bar and dampers of one axle (SI; per wheel).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElasticSetup {
    /// Unsprung mass per wheel (kg).
    pub unsprung_mass: f64,
    /// Tyre vertical rate (N/m); `None` = rigid.
    pub tyre_rate: Option<f64>,
    pub spring: Option<SpringSpec>,
    /// The spring's free length (m), if given: the K&C rig then finds the static position where
    /// the springs carry the static load, instead of preloading them at the design position.
    pub spring_free_length: Option<f64>,
    pub arb: Option<ArbSpec>,
    /// The heave (third) spring's rate (N/m), between the rockers' `heave_left` and
    /// `heave_right`.
    pub heave_rate: Option<f64>,
    pub damper: Option<DamperSpec>,
}

/// A spring rate: a coil's at the spring or at the wheel (N/m), or a torsion bar's on the
/// rocker axis (N·m/rad), twisted by the rocker's angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpringSpec {
    AtSpring(f64),
    AtWheel(f64),
    /// A torsion bar along the rocker's pivot axis, its body end fixed: its twist is the
    /// rocker angle, so its wheel rate is K_θ (dθ/dz)² (virtual work).
    TorsionBar(f64),
}

/// An anti-roll bar's rate, and how it is linked to the wheels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArbSpec {
    pub bar: BarSpec,
    /// The lever and motion ratio as numbers; `None` where the design gives the bar's points
    /// (`arb_link_lower`, `arb_link_upper`, `arb_pivot`) and the kinematics give both.
    pub linkage: Option<BarLinkage>,
}

/// A bar's linkage given as numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarLinkage {
    /// Lever arm (m).
    pub lever_arm: f64,
    /// Droplink travel per wheel travel.
    pub motion_ratio: f64,
}

/// How the bar's torsional stiffness is given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BarSpec {
    /// Torsional rate (N·m/rad).
    Rate(f64),
    /// A round bar: outer and inner diameters, active length (m), shear modulus (Pa).
    Round {
        diameter: f64,
        inner_diameter: f64,
        active_length: f64,
        shear_modulus: f64,
    },
}

/// A damper rate at the damper (N·s/m), optionally split into bump and rebound.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DamperSpec {
    pub rate: f64,
    pub bump: Option<f64>,
    pub rebound: Option<f64>,
}

/// Front or rear.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AxlePosition {
    Front,
    Rear,
}

impl AxlePosition {
    /// `front` or `rear`.
    pub fn name(self) -> &'static str {
        match self {
            AxlePosition::Front => "front",
            AxlePosition::Rear => "rear",
        }
    }
}

/// A whole design: what a design file holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Design {
    pub name: String,
    pub vehicle: Vehicle,
    pub front: Option<AxleDesign>,
    pub rear: Option<AxleDesign>,
}

impl Design {
    /// Whether an axle's subframe is elastic (a frame or an imported matrix).
    pub fn has_flexible_subframe(&self) -> bool {
        [&self.front, &self.rear]
            .into_iter()
            .flatten()
            .any(AxleDesign::has_flexible_subframe)
    }

    /// The same design with every subframe rigid (its elasticity dropped): what the flexible
    /// subframe's results are set beside.
    pub fn with_rigid_subframes(&self) -> Design {
        let mut out = self.clone();
        for axle in [&mut out.front, &mut out.rear].into_iter().flatten() {
            if let Some(sf) = &mut axle.compliance.subframe {
                sf.elastic = None;
            }
        }
        out
    }

    /// The axle at `position`, if the design has one.
    pub fn axle(&self, position: AxlePosition) -> Option<&AxleDesign> {
        match position {
            AxlePosition::Front => self.front.as_ref(),
            AxlePosition::Rear => self.rear.as_ref(),
        }
    }

    /// The axle at `position`, to edit.
    pub fn axle_mut(&mut self, position: AxlePosition) -> Option<&mut AxleDesign> {
        match position {
            AxlePosition::Front => self.front.as_mut(),
            AxlePosition::Rear => self.rear.as_mut(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_bushing_rate_reaches_its_own_number_and_only_its_forms() {
        let axisymmetric = BushingForm::Axisymmetric {
            radial: 1.0,
            axial: 2.0,
            conical: 3.0,
            torsional: 4.0,
            axis: None,
        };
        let orthotropic = BushingForm::Orthotropic {
            frame_x: DVec3::X,
            frame_y: DVec3::Y,
            translational: [5.0, 6.0, 7.0],
            rotational: [8.0, 9.0, 10.0],
        };
        for form in [axisymmetric, orthotropic] {
            let mut values: Vec<f64> = BushingRate::ALL
                .iter()
                .filter_map(|r| r.get(&form))
                .collect();
            values.sort_by(f64::total_cmp);
            let start = if values[0] == 1.0 { 1.0 } else { 5.0 };
            let expected: Vec<f64> = (0..values.len()).map(|k| start + k as f64).collect();
            assert_eq!(values, expected, "each number once");
            assert_eq!(values.len(), BushingRate::of(&form).len());
            for rate in BushingRate::shown(&form) {
                assert!(BushingRate::of(&form).contains(&rate));
            }
        }
        // Each path key is its own; an orthotropic array's key is shared by its three.
        for (i, a) in BushingRate::ALL.iter().enumerate() {
            for b in &BushingRate::ALL[i + 1..] {
                assert_ne!(a.path_key(), b.path_key());
            }
        }
        assert_eq!(
            BushingRate::TranslationalZ.file_key(),
            BushingRate::TranslationalX.file_key()
        );
    }
}
