//! The one registry of metrics: every number a sweep reports, with its identity
//! ([`MetricId`]), its CSV column (docs/definitions.md names), its edge unit, a label for people,
//! the readout group it belongs to and how it is computed from a solved step. The CSV writer,
//! the plots, the readout (and the studies and reports that follow) all index it; none of them
//! looks a metric up by name, except where a name comes in from outside (persisted UI state).
//!
//! Values come out of the kinematics in SI; [`MetricId::value`] converts them to the edge unit
//! through [`Unit`], the same conversion the CSV has always used.

use crate::kinematics::{AxleMetrics, CornerMetrics, Metric, Motion, Side, SweepStep};
use crate::units::Unit;

/// Which part of a step a metric reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scope {
    /// One value per wheel (the right wheel's column is prefixed `right_`).
    Wheel,
    /// One value for the axle.
    Axle,
    /// Per wheel, in a roll sweep only (the input is the roll angle).
    Roll,
    /// For the axle, in a rack sweep only.
    Steer,
}

/// The readout's groups, as engineers read them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Group {
    WheelAlignment,
    SteerAxis,
    RollAndPitch,
    RatesAndRatios,
    /// Rocker, pushrod, bar, heave spring and drive shaft: shown where the design has them.
    Actuation,
}

impl Group {
    /// Every group, in readout order.
    pub const ALL: [Group; 5] = [
        Group::WheelAlignment,
        Group::SteerAxis,
        Group::RollAndPitch,
        Group::RatesAndRatios,
        Group::Actuation,
    ];

    /// The heading.
    pub fn title(self) -> &'static str {
        match self {
            Group::WheelAlignment => "Wheel alignment",
            Group::SteerAxis => "Steer axis",
            Group::RollAndPitch => "Roll and pitch geometry",
            Group::RatesAndRatios => "Rates and ratios",
            Group::Actuation => "Actuation and drive shaft",
        }
    }

    /// The group's metrics in readout order.
    pub(crate) fn members(self) -> &'static [MetricId] {
        use MetricId::*;
        match self {
            Group::WheelAlignment => &[Camber, Toe, HalfTrackChange, WheelbaseChange],
            Group::SteerAxis => &[
                Caster,
                Kpi,
                ScrubRadius,
                CasterTrail,
                MechanicalTrail,
                KingpinOffset,
            ],
            Group::RollAndPitch => &[
                RollCentreZ,
                RollCentreGeometricZ,
                FvicY,
                FvicZ,
                Fvsa,
                SvicX,
                SvicZ,
                Svsa,
                AntiBrake,
                AntiDrive,
                RollCamber,
                RollSteer,
            ],
            Group::RatesAndRatios => &[CamberGain, BumpSteer, SpringMotionRatio, DamperMotionRatio],
            Group::Actuation => &[
                RockerAngle,
                PushrodForceRatio,
                ArbMotionRatio,
                ArbTwist,
                HeaveMotionRatio,
                CvInnerAngle,
                CvOuterAngle,
                ShaftPlunge,
            ],
        }
    }
}

/// The curves shown by default for each motion (the app's plots, the design report): where a
/// design lacks a mechanism its curves are left out.
pub const DEFAULT_PLOTS_BUMP: &[MetricId] = &[
    MetricId::Camber,
    MetricId::Toe,
    MetricId::RollCentreZ,
    MetricId::Caster,
    MetricId::Kpi,
    MetricId::ScrubRadius,
    MetricId::AntiBrake,
    MetricId::SpringMotionRatio,
    MetricId::HalfTrackChange,
    MetricId::RockerAngle,
    MetricId::PushrodForceRatio,
];
pub const DEFAULT_PLOTS_ROLL: &[MetricId] = &[
    MetricId::CamberToRoad,
    MetricId::RollCamber,
    MetricId::RollSteer,
    MetricId::RollCentreZ,
    MetricId::RollCentreY,
    MetricId::HalfTrackChange,
];
pub const DEFAULT_PLOTS_STEER: &[MetricId] = &[
    MetricId::SteerLeft,
    MetricId::SteerRight,
    MetricId::AckermannError,
    MetricId::TurningRadius,
    MetricId::Ackermann,
    MetricId::ScrubRadius,
];

/// How a metric's SI value is computed.
#[derive(Clone, Copy)]
enum Compute {
    Wheel(fn(&CornerMetrics) -> Metric),
    Axle(fn(&AxleMetrics) -> Metric),
    /// A per-travel rate of the wheel, turned into a rate per roll angle; `to_road` adds the
    /// body's own roll (∓1 for the left and right wheel): a camber rate against the road.
    RollRate(fn(&CornerMetrics) -> f64, bool),
    /// An angle of the wheel against the road in roll: the angle to the body ∓ φ (left, right).
    ToRoad(fn(&CornerMetrics) -> f64),
}

/// What the registry says about one metric.
struct MetricInfo {
    column: &'static str,
    label: &'static str,
    unit: Unit,
    scope: Scope,
    /// A lateral coordinate: the right wheel's column is the true (negative) vehicle-frame Y.
    lateral: bool,
    compute: Compute,
}

const fn wheel(
    column: &'static str,
    label: &'static str,
    unit: Unit,
    value: fn(&CornerMetrics) -> Metric,
) -> MetricInfo {
    MetricInfo {
        column,
        label,
        unit,
        scope: Scope::Wheel,
        lateral: false,
        compute: Compute::Wheel(value),
    }
}

const fn lateral(
    column: &'static str,
    label: &'static str,
    value: fn(&CornerMetrics) -> Metric,
) -> MetricInfo {
    MetricInfo {
        lateral: true,
        ..wheel(column, label, Unit::Mm, value)
    }
}

const fn axle(
    column: &'static str,
    label: &'static str,
    unit: Unit,
    scope: Scope,
    value: fn(&AxleMetrics) -> Metric,
) -> MetricInfo {
    MetricInfo {
        column,
        label,
        unit,
        scope,
        lateral: false,
        compute: Compute::Axle(value),
    }
}

const fn roll(
    column: &'static str,
    label: &'static str,
    rate: fn(&CornerMetrics) -> f64,
    to_road: bool,
) -> MetricInfo {
    MetricInfo {
        column,
        label,
        unit: Unit::DegPerDeg,
        scope: Scope::Roll,
        lateral: false,
        compute: Compute::RollRate(rate, to_road),
    }
}

const RATIO: Unit = Unit::Si("");

macro_rules! metrics {
    ($($id:ident => $info:expr,)*) => {
        /// A metric's identity. Its column, unit, label and computation come from one table.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
        pub enum MetricId {
            $($id,)*
        }

        impl MetricId {
            /// Every metric, in CSV order within each scope.
            pub const ALL: &'static [MetricId] = &[$(MetricId::$id,)*];
        }

        const TABLE: &[MetricInfo] = &[$($info,)*];
    };
}

metrics! {
    Camber => wheel("camber_deg", "camber to body", Unit::Deg, |m| Ok(m.camber)),
    Toe => wheel("toe_deg", "toe", Unit::Deg, |m| Ok(m.toe)),
    CamberGain => wheel("camber_gain_deg_per_mm", "camber gain", Unit::DegPerMm, |m| {
        Ok(m.camber_gain)
    }),
    BumpSteer => wheel("bump_steer_deg_per_mm", "bump steer", Unit::DegPerMm, |m| {
        Ok(m.bump_steer)
    }),
    Caster => wheel("caster_deg", "caster", Unit::Deg, |m| m.caster),
    Kpi => wheel("kpi_deg", "kingpin inclination", Unit::Deg, |m| m.kpi),
    ScrubRadius => wheel("scrub_radius_mm", "scrub radius", Unit::Mm, |m| m.scrub_radius),
    CasterTrail => wheel("caster_trail_mm", "caster trail", Unit::Mm, |m| m.caster_trail),
    MechanicalTrail => wheel("mechanical_trail_mm", "mechanical trail", Unit::Mm, |m| {
        m.mechanical_trail
    }),
    KingpinOffset => wheel("kingpin_offset_mm", "kingpin offset", Unit::Mm, |m| {
        m.kingpin_offset
    }),
    FvicY => lateral("fvic_y_mm", "front-view IC y", |m| m.fvic.map(|ic| ic.0)),
    FvicZ => wheel("fvic_z_mm", "front-view IC z", Unit::Mm, |m| m.fvic.map(|ic| ic.1)),
    SvicX => wheel("svic_x_mm", "side-view IC x", Unit::Mm, |m| m.svic.map(|ic| ic.0)),
    SvicZ => wheel("svic_z_mm", "side-view IC z", Unit::Mm, |m| m.svic.map(|ic| ic.1)),
    Fvsa => wheel("fvsa_mm", "front-view swing arm", Unit::Mm, |m| m.fvsa),
    Svsa => wheel("svsa_mm", "side-view swing arm", Unit::Mm, |m| m.svsa),
    AntiBrake => wheel("anti_brake_pct", "anti-dive / anti-lift (braking)", Unit::Pct, |m| {
        m.anti_brake
    }),
    AntiDrive => wheel("anti_drive_pct", "anti-squat / anti-lift (drive)", Unit::Pct, |m| {
        m.anti_drive
    }),
    HalfTrackChange => wheel("half_track_change_mm", "half-track change", Unit::Mm, |m| {
        Ok(m.half_track_change)
    }),
    WheelbaseChange => wheel("wheelbase_change_mm", "wheelbase change", Unit::Mm, |m| {
        Ok(m.wheelbase_change)
    }),
    SpringMotionRatio => wheel("spring_motion_ratio", "spring motion ratio", RATIO, |m| {
        m.spring_motion_ratio
    }),
    DamperMotionRatio => wheel("damper_motion_ratio", "damper motion ratio", RATIO, |m| {
        m.damper_motion_ratio
    }),
    RockerAngle => wheel("rocker_angle_deg", "rocker angle", Unit::Deg, |m| {
        m.actuation.rocker.map(|r| r.angle)
    }),
    PushrodForceRatio => wheel("pushrod_force_ratio", "pushrod force ratio", RATIO, |m| {
        m.actuation.pushrod_force_ratio
    }),
    ArbMotionRatio => wheel("arb_motion_ratio", "bar motion ratio", RATIO, |m| {
        m.actuation.bar_motion_ratio
    }),
    CvInnerAngle => wheel("cv_inner_angle_deg", "inner CV angle", Unit::Deg, |m| {
        m.actuation.shaft.map(|s| s.inner)
    }),
    CvOuterAngle => wheel("cv_outer_angle_deg", "outer CV angle", Unit::Deg, |m| {
        m.actuation.shaft.map(|s| s.outer)
    }),
    ShaftPlunge => wheel("shaft_plunge_mm", "shaft plunge", Unit::Mm, |m| {
        m.actuation.shaft.map(|s| s.plunge)
    }),
    WheelCenterX => wheel("wheel_center_x_mm", "wheel centre x", Unit::Mm, |m| {
        Ok(m.wheel_center.x)
    }),
    WheelCenterY => lateral("wheel_center_y_mm", "wheel centre y", |m| Ok(m.wheel_center.y)),
    WheelCenterZ => wheel("wheel_center_z_mm", "wheel centre z", Unit::Mm, |m| {
        Ok(m.wheel_center.z)
    }),
    ContactPatchX => wheel("contact_patch_x_mm", "contact patch x", Unit::Mm, |m| {
        Ok(m.contact_patch.x)
    }),
    ContactPatchY => lateral("contact_patch_y_mm", "contact patch y", |m| {
        Ok(m.contact_patch.y)
    }),
    ContactPatchZ => wheel("contact_patch_z_mm", "contact patch z", Unit::Mm, |m| {
        Ok(m.contact_patch.z)
    }),
    RollCentreY => axle("roll_centre_y_mm", "roll centre y", Unit::Mm, Scope::Axle, |a| {
        a.roll_centre_y
    }),
    RollCentreZ => axle("roll_centre_z_mm", "roll centre height", Unit::Mm, Scope::Axle, |a| {
        a.roll_centre_z
    }),
    RollCentreGeometricZ => axle(
        "roll_centre_geometric_z_mm",
        "geometric roll centre height",
        Unit::Mm,
        Scope::Axle,
        |a| a.roll_centre_geometric_z,
    ),
    ArbTwist => axle("arb_twist_deg", "bar twist", Unit::Deg, Scope::Axle, |a| a.bar_twist),
    HeaveMotionRatio => axle(
        "heave_motion_ratio",
        "heave spring motion ratio",
        RATIO,
        Scope::Axle,
        |a| a.heave_motion_ratio,
    ),
    CamberToRoad => MetricInfo {
        column: "camber_to_road_deg",
        label: "camber to road",
        unit: Unit::Deg,
        scope: Scope::Roll,
        lateral: false,
        compute: Compute::ToRoad(|m| m.camber),
    },
    RollCamber => roll(
        "roll_camber_deg_per_deg",
        "roll camber to road",
        |m| m.camber_gain,
        true,
    ),
    RollSteer => roll("roll_steer_deg_per_deg", "roll steer", |m| m.bump_steer, false),
    SteerLeft => axle("steer_left_deg", "left steer angle", Unit::Deg, Scope::Steer, |a| {
        Ok(a.steer_left)
    }),
    SteerRight => axle("steer_right_deg", "right steer angle", Unit::Deg, Scope::Steer, |a| {
        Ok(a.steer_right)
    }),
    AckermannIdealOuter => axle(
        "ackermann_ideal_outer_deg",
        "ideal outer angle",
        Unit::Deg,
        Scope::Steer,
        |a| a.ackermann_ideal_outer,
    ),
    AckermannError => axle(
        "ackermann_error_deg",
        "Ackermann error",
        Unit::Deg,
        Scope::Steer,
        |a| a.ackermann_error,
    ),
    Ackermann => axle("ackermann_pct", "Ackermann", Unit::Pct, Scope::Steer, |a| {
        a.ackermann_fraction
    }),
    TurningRadius => axle(
        "turning_radius_mm",
        "turning radius",
        Unit::Mm,
        Scope::Steer,
        |a| a.turning_radius,
    ),
}

/// [`MetricId::plot_window_mm`]'s half-width (mm).
pub const FAR_POINT_WINDOW_MM: f64 = 20_000.0;

/// `metric`'s plotted series as drawn: every point with its y clamped to the metric's window
/// ([`MetricId::drawn_value`]), and the points that were clamped (where they are drawn, on the
/// edge). Non-finite values are left to the caller (a gap).
pub fn clipped_to_window(metric: MetricId, points: &[[f64; 2]]) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let mut beyond = Vec::new();
    let inside = points
        .iter()
        .map(|&[x, y]| {
            let drawn = [x, metric.drawn_value(y)];
            if drawn[1] != y && !y.is_nan() {
                beyond.push(drawn);
            }
            drawn
        })
        .collect();
    (inside, beyond)
}

impl MetricId {
    fn info(self) -> &'static MetricInfo {
        &TABLE[self as usize]
    }

    /// The CSV column (the left wheel's, for a per-wheel metric): `camber_deg`.
    pub fn column(self) -> &'static str {
        self.info().column
    }

    /// The name people read: `camber gain`.
    pub fn label(self) -> &'static str {
        self.info().label
    }

    /// The unit of [`MetricId::value`].
    pub fn unit(self) -> Unit {
        self.info().unit
    }

    pub fn scope(self) -> Scope {
        self.info().scope
    }

    /// Whether the right wheel's value is a true (negative) vehicle-frame Y.
    /// The vehicle-frame axis (0 x, 1 y, 2 z) of a metric that is a point's coordinate, which
    /// another axis convention flips; `None` for angles, lengths, heights above the ground and
    /// ratios (they read the same in every convention).
    pub fn coordinate_axis(self) -> Option<usize> {
        use MetricId::*;
        match self {
            WheelCenterX | ContactPatchX | SvicX => Some(0),
            WheelCenterY | ContactPatchY | FvicY | RollCentreY => Some(1),
            WheelCenterZ | ContactPatchZ | FvicZ | SvicZ => Some(2),
            _ => None,
        }
    }

    /// The half-width of the window a plot of this metric shows (its plotted unit, mm), for
    /// the metrics that run to infinity where a construction's lines become parallel: the
    /// instant centres' coordinates and swing arms (parallel arms) and the turning radius
    /// (straight ahead, R = l / sin δo). Beyond ±20 m a centre is as good as at infinity for
    /// the geometry; a curve is drawn clipped at the window's edge, each clipped point marked
    /// (docs/definitions.md "Plots"). `None` for every other metric: its plot fits its values.
    pub fn plot_window_mm(self) -> Option<f64> {
        use MetricId::*;
        matches!(
            self,
            FvicY | FvicZ | SvicX | SvicZ | Fvsa | Svsa | TurningRadius
        )
        .then_some(FAR_POINT_WINDOW_MM)
    }

    /// Where a plot draws the value `y` (its plotted unit): clamped to the window where the
    /// metric has one ([`MetricId::plot_window_mm`]), else `y` itself.
    pub fn drawn_value(self, y: f64) -> f64 {
        self.plot_window_mm().map_or(y, |half| y.clamp(-half, half))
    }

    pub(crate) fn is_lateral_coordinate(self) -> bool {
        self.info().lateral
    }

    /// The metric whose CSV column is `column`: for names that come from outside.
    pub(crate) fn from_column(column: &str) -> Option<MetricId> {
        TABLE
            .iter()
            .position(|info| info.column == column)
            .map(|i| MetricId::ALL[i])
    }

    /// The metrics of a scope, in CSV order.
    pub(crate) fn in_scope(scope: Scope) -> impl Iterator<Item = MetricId> {
        MetricId::ALL
            .iter()
            .copied()
            .filter(move |m| m.scope() == scope)
    }

    /// The metrics a plot of `motion` can show: per wheel and axle, and the motion's own.
    pub(crate) fn plottable_in(motion: Motion) -> impl Iterator<Item = MetricId> {
        MetricId::ALL
            .iter()
            .copied()
            .filter(move |m| exists_in(*m, motion))
    }

    /// The value at `step` for the wheel on `side` (axle metrics ignore it), in the edge unit,
    /// in the vehicle frame. `track` is the axle's static track (m), for the roll rates.
    ///
    /// Roll rates: d(camber)/d(roll) = camber gain × dz/dφ, with the wheel's travel
    /// z_L = −(t/2) tan φ, z_R = +(t/2) tan φ, so dz/dφ = ∓(t/2) sec² φ (t = static track).
    /// Against the road (docs/definitions.md "Metrics"): the body rolls by φ over the
    /// road, so camber_to_road = camber ∓ φ and roll camber = d(camber)/dφ ∓ 1 (left, right).
    /// Whether `step`'s design lacks the optional mechanism this metric reads (rocker, bar
    /// points, drive shaft, heave spring): tables, plots, the readout and the report leave such
    /// a metric out. Absence is the design's, so any step (and any track) tells.
    pub fn lacks_mechanism(self, step: &SweepStep) -> bool {
        matches!(self.value(step, Side::Left, 1.0), Err(u) if u.absent_mechanism())
    }

    pub fn value(self, step: &SweepStep, side: Side, track: f64) -> Metric {
        let wheel = match side {
            Side::Left => &step.metrics.left,
            Side::Right => &step.metrics.right,
        };
        let si = self.si_value(wheel, &step.metrics.axle, step.input, side, track);
        let unit = self.unit();
        let flip = self.is_lateral_coordinate() && side == Side::Right;
        si.map(|v| {
            let v = unit.from_si(v);
            if flip { -v } else { v }
        })
    }

    /// The SI value (left-frame for a wheel) from a wheel's and the axle's metrics.
    fn si_value(
        self,
        wheel: &CornerMetrics,
        axle: &AxleMetrics,
        input: f64,
        side: Side,
        track: f64,
    ) -> Metric {
        match self.info().compute {
            Compute::Wheel(f) => f(wheel),
            Compute::Axle(f) => f(axle),
            Compute::RollRate(rate, to_road) => {
                let sign = side_sign(side);
                let dz_dphi = sign * 0.5 * track / input.cos().powi(2);
                let body = if to_road { sign } else { 0.0 };
                Ok(rate(wheel) * dz_dphi + body)
            }
            Compute::ToRoad(angle) => Ok(angle(wheel) + side_sign(side) * input),
        }
    }

    /// A per-wheel metric's value in the edge unit, in the wheel's own (left) frame: what the
    /// CSV writer formats (it negates the right wheel's lateral coordinates itself).
    pub(crate) fn wheel_value(self, wheel: &CornerMetrics) -> Option<Metric> {
        match self.info().compute {
            Compute::Wheel(f) => Some(f(wheel).map(|v| self.unit().from_si(v))),
            Compute::Axle(_) | Compute::RollRate(..) | Compute::ToRoad(_) => None,
        }
    }
}

/// −1 for the left wheel, +1 for the right: how a roll φ (+ = body leans right) moves each
/// wheel (z = ∓(t/2) tan φ) and tips it against the road (camber to the road = camber ∓ φ).
fn side_sign(side: Side) -> f64 {
    match side {
        Side::Left => -1.0,
        Side::Right => 1.0,
    }
}

impl std::fmt::Display for MetricId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.column())
    }
}

/// Whether a sweep of `motion` gives `metric`.
pub(crate) fn exists_in(metric: MetricId, motion: Motion) -> bool {
    match metric.scope() {
        Scope::Wheel | Scope::Axle => true,
        scope => motion_scope(motion) == Some(scope),
    }
}

/// The metrics a sweep of `motion` has beyond the per-wheel and axle ones.
pub(crate) fn motion_scope(motion: Motion) -> Option<Scope> {
    match motion {
        Motion::Bump => None,
        Motion::Roll => Some(Scope::Roll),
        Motion::Steer => Some(Scope::Steer),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_unique_and_read_back() {
        for &id in MetricId::ALL {
            assert_eq!(MetricId::from_column(id.column()), Some(id));
            assert_eq!(
                MetricId::ALL
                    .iter()
                    .filter(|m| m.column() == id.column())
                    .count(),
                1
            );
        }
    }

    #[test]
    fn every_column_ends_in_its_unit() {
        for &id in MetricId::ALL {
            let suffix = match id.unit() {
                Unit::Mm => "_mm",
                Unit::Deg => "_deg",
                Unit::DegPerMm => "_deg_per_mm",
                Unit::DegPerDeg => "_deg_per_deg",
                Unit::Pct => "_pct",
                _ => "_ratio",
            };
            assert!(id.column().ends_with(suffix), "{id}");
        }
    }

    #[test]
    fn readout_groups_hold_distinct_metrics_of_a_wheel_the_axle_or_roll() {
        let mut seen = Vec::new();
        for group in Group::ALL {
            for &id in group.members() {
                assert!(!seen.contains(&id), "{id} twice");
                assert!(id.scope() != Scope::Steer, "{id}");
                seen.push(id);
            }
        }
    }
}
