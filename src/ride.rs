//! Ride and roll from the geometry: wheel and ride rates, Olley's flat-ride criteria on the
//! two-degree-of-freedom bounce/pitch model, roll rates and gradient, lateral load transfer,
//! anti-roll-bar sizing and damping. Pure: SI inside, the motion ratios and roll-centre heights
//! come from the kinematics at the design position.
//!
//! Symbols (SI): m sprung mass (kg); I pitch inertia (kg·m²); a, b distances from the sprung CG
//! to the front and rear axles (m), L = a + b; h CG height (m); t track (m); K_w wheel rate,
//! K_t tyre rate, K_r ride rate (N/m, one wheel); K_φ roll rate (N·m/rad); c damping (N·s/m);
//! g = 9.80665 m/s². Sources: Milliken & Milliken, "Race Car Vehicle Dynamics" (RCVD, 1995)
//! ch. 16 (ride, Olley's criteria), ch. 18 (roll, load transfer); Gillespie, "Fundamentals of
//! Vehicle Dynamics" (1992) ch. 5-7; Thomson & Dahleh, "Theory of Vibration" §3 (quarter car).

use std::f64::consts::PI;

use crate::units::{Unit, m_to_mm, n_per_m_to_n_per_mm, per_rad_to_per_deg, rad_to_deg};

/// Standard gravity (m/s²).
pub use crate::units::G;

/// One axle's elastic and mass data (SI, per wheel where it says so).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxleElastics {
    /// Unsprung mass per wheel (kg).
    pub unsprung_mass: f64,
    /// Tyre vertical rate per wheel (N/m); `None` = rigid tyre.
    pub tyre_rate: Option<f64>,
    /// Spring rate at the spring (N/m), or `wheel_rate` directly.
    pub spring: SpringRate,
    /// The anti-roll bar, if any.
    pub arb: Option<AntiRollBar>,
    /// The heave (third) spring between the rockers, if any.
    pub heave: Option<HeaveSpring>,
    /// Damper rate at the damper (N·s/m), if any.
    pub damper_rate: Option<f64>,
}

/// A heave (third) spring: its rate (N/m) and its shortening per wheel travel when both wheels
/// move together (from the kinematics). In roll its length does not change (to first order, by
/// symmetry), so it adds to the ride rate only.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeaveSpring {
    pub rate: f64,
    pub motion_ratio: f64,
}

impl HeaveSpring {
    /// Its rate at each wheel in heave (N/m): both wheels moving z shorten it MR·z, storing
    /// ½ k (MR z)² = 2 · ½ K_w z², so K_w = k MR² / 2.
    pub(crate) fn wheel_rate(&self) -> f64 {
        self.rate * self.motion_ratio.powi(2) / 2.0
    }
}

/// How the spring is given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpringRate {
    /// At the spring (N/m); the wheel rate follows from the motion ratio.
    AtSpring(f64),
    /// At the wheel (N/m).
    AtWheel(f64),
    /// A torsion bar on the rocker axis (N·m/rad); the axle's `spring_motion_ratio` is then the
    /// rocker's angle per wheel travel (rad/m), and the wheel rate K_θ (dθ/dz)².
    TorsionBar(f64),
}

/// An anti-roll bar: its torsional rate, and how it is linked to the wheels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AntiRollBar {
    /// Torsional rate of the bar (N·m/rad).
    pub torsional_rate: f64,
    /// Lever arm from the bar axis to the droplink (m).
    pub lever_arm: f64,
    /// Droplink travel per unit wheel travel.
    pub motion_ratio: f64,
}

impl crate::kinematics::BarSpec {
    /// The bar's torsional rate (N·m/rad): given, or a round bar's (see
    /// [`AntiRollBar::bar_rate`]).
    pub(crate) fn torsional_rate(&self) -> f64 {
        match *self {
            crate::kinematics::BarSpec::Rate(rate) => rate,
            crate::kinematics::BarSpec::Round {
                diameter,
                inner_diameter,
                active_length,
                shear_modulus,
            } => AntiRollBar::bar_rate(diameter, inner_diameter, active_length, shear_modulus),
        }
    }
}

impl AntiRollBar {
    /// Torsional rate of a round bar, solid or tubular:
    ///
    /// ```text
    /// K_θ = G_s J / ℓ,   J = π (D⁴ − d⁴) / 32
    /// ```
    /// G_s shear modulus (Pa), ℓ active length (m), D and d outer and inner diameters (m).
    pub(crate) fn bar_rate(outer: f64, inner: f64, active_length: f64, shear_modulus: f64) -> f64 {
        shear_modulus * PI * (outer.powi(4) - inner.powi(4)) / 32.0 / active_length
    }

    /// The outer diameter (m) giving torsional rate `rate` for a wall ratio d/D (0 = solid):
    /// the inverse of [`AntiRollBar::bar_rate`].
    pub(crate) fn diameter_for(
        rate: f64,
        wall_ratio: f64,
        active_length: f64,
        shear_modulus: f64,
    ) -> f64 {
        (32.0 * rate * active_length / (PI * shear_modulus * (1.0 - wall_ratio.powi(4)))).powf(0.25)
    }

    /// Roll rate at the wheels (N·m/rad): a body roll φ moves the wheels ±(t/2)φ, the droplinks
    /// ±MR (t/2) φ, twisting the bar by 2·MR (t/2) φ / ℓ_arm; its torque K_θ·twist, reacted by
    /// the two droplinks over the track, gives
    ///
    /// ```text
    /// K_φ,arb = K_θ (MR · t / ℓ_arm)²
    /// ```
    pub(crate) fn roll_rate(&self, track: f64) -> f64 {
        self.torsional_rate * (self.motion_ratio * track / self.lever_arm).powi(2)
    }
}

/// The axle figures the text report, the app's table and the design report show, in order
/// (the registry's, in the units the JSON gives them).
const AXLE_TABLE: [AxleRideFigure; 11] = [
    AxleRideFigure::SpringMotionRatio,
    AxleRideFigure::WheelRate,
    AxleRideFigure::HeaveWheelRate,
    AxleRideFigure::RideRate,
    AxleRideFigure::RideFrequency,
    AxleRideFigure::RollCentreHeight,
    AxleRideFigure::RollRateSprings,
    AxleRideFigure::RollRateArb,
    AxleRideFigure::OptimalDampingWheel,
    AxleRideFigure::OptimalDampingDamper,
    AxleRideFigure::DampingRatio,
];

/// The rows of the axle table that either axle of `report` has (no heave-spring row for a car
/// without one): each figure with its label and unit (`wheel rate (N/mm)`).
pub(crate) fn axle_figures(
    report: &RideReport,
) -> impl Iterator<Item = (String, AxleRideFigure)> + '_ {
    AXLE_TABLE
        .into_iter()
        .filter(|f| {
            *f != AxleRideFigure::HeaveWheelRate
                || report.front.heave_wheel_rate > 0.0
                || report.rear.heave_wheel_rate > 0.0
        })
        .map(|f| {
            let unit = f.unit().symbol();
            let label = if unit.is_empty() {
                f.label().to_owned()
            } else {
                format!("{} ({unit})", f.label())
            };
            (label, f)
        })
}

/// Whole-car mass data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassData {
    /// Sprung mass (kg).
    pub mass: f64,
    /// X of the sprung CG (m, vehicle frame: negative behind the front axle).
    pub cg_x: f64,
    pub cg_height: f64,
    /// Pitch inertia about the CG (kg·m²).
    pub pitch_inertia: f64,
    pub wheelbase: f64,
}

/// What the geometry contributes at the design position, per axle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxleGeometry {
    /// The spring's travel per wheel travel; for a torsion bar its twist per wheel travel
    /// (rad/m, the rocker's rate).
    pub spring_motion_ratio: f64,
    pub damper_motion_ratio: Option<f64>,
    /// Kinematic roll-centre height (m).
    pub roll_centre_height: f64,
    /// Track at the contact patches (m).
    pub track: f64,
    /// Wheel-centre height (m): the unsprung CG height.
    pub wheel_centre_height: f64,
}

/// Bad elastic or mass data.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RideError {
    #[error("{what} must be positive (got {value})")]
    NotPositive { what: &'static str, value: f64 },
    #[error(
        "{axle} spring motion ratio is {value:.4}: the spring does not move with the wheel, so no wheel rate follows"
    )]
    ZeroMotionRatio { axle: &'static str, value: f64 },
    #[error(
        "the sprung CG (x = {cg_x_mm:.0} mm) must lie between the axles (0 to -{wheelbase_mm:.0} mm)"
    )]
    CgOutside { cg_x_mm: f64, wheelbase_mm: f64 },
    #[error("the roll axis is at or above the CG: no roll moment, no roll gradient")]
    NoRollMoment,
    #[error(
        "the roll stiffness {stiffness:.0} N·m/rad cannot hold the roll moment {moment:.0} N·m/rad: the car rolls over"
    )]
    RollsOver { stiffness: f64, moment: f64 },
}

/// `value` (SI) if it is positive; otherwise an error naming `what` with the value in the
/// user's unit (`to_user` converts it, as the key's suffix says).
fn positive(what: &'static str, value: f64, to_user: fn(f64) -> f64) -> Result<f64, RideError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(RideError::NotPositive {
            what,
            value: to_user(value),
        })
    }
}

/// A value whose user unit is its SI unit (kg, kg·m², a ratio).
fn same(v: f64) -> f64 {
    v
}

/// Springs in series: `k1 k2 / (k1 + k2)`; a rigid second spring leaves the first.
pub(crate) fn in_series(k1: f64, k2: Option<f64>) -> f64 {
    match k2 {
        Some(k2) => k1 * k2 / (k1 + k2),
        None => k1,
    }
}

/// One axle's rates and damping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxleRide {
    pub spring_motion_ratio: f64,
    /// Wheel rate K_w = k_spring · MR² (N/m): the corner springs only.
    pub wheel_rate: f64,
    /// The heave spring's rate at each wheel in heave (N/m; 0 without one).
    pub heave_wheel_rate: f64,
    /// Ride rate: the wheel rate in heave (springs and heave spring) in series with the tyre
    /// (N/m).
    pub ride_rate: f64,
    /// Sprung mass on one corner (kg).
    pub corner_sprung_mass: f64,
    /// Natural frequency of the corner, sqrt(K_r / m_s) / 2π (Hz).
    pub ride_frequency: f64,
    pub roll_centre_height: f64,
    /// Roll rate from the springs, K_w t² / 2 (N·m/rad).
    pub roll_rate_springs: f64,
    /// Roll rate from the anti-roll bar (N·m/rad).
    pub roll_rate_arb: f64,
    /// Critical damping at the wheel, 2 sqrt(K_r m_s) (N·s/m).
    pub critical_damping: f64,
    /// Ride-comfort optimum at the wheel (quarter car, RCVD §16.5):
    /// c = sqrt(m_s K_w / 2) · sqrt((K_t + 2 K_w) / K_t), rigid-tyre limit sqrt(m_s K_w / 2).
    pub optimal_damping_wheel: f64,
    /// The optimum at the damper, c_wheel / MR_d² (N·s/m).
    pub optimal_damping_damper: Option<f64>,
    /// The design's damping ratio c_damper MR_d² / c_crit, if it has a damper.
    pub damping_ratio: Option<f64>,
    /// Lateral load transfer per g (N): elastic, geometric (through the roll centre), unsprung.
    pub load_transfer_elastic: f64,
    pub load_transfer_geometric: f64,
    pub load_transfer_unsprung: f64,
}

impl AxleRide {
    /// Total lateral load transfer per g (N).
    pub(crate) fn load_transfer(&self) -> f64 {
        self.load_transfer_elastic + self.load_transfer_geometric + self.load_transfer_unsprung
    }

    /// Total roll rate (N·m/rad).
    pub(crate) fn roll_rate(&self) -> f64 {
        self.roll_rate_springs + self.roll_rate_arb
    }
}

/// A natural mode of the bounce/pitch model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    pub frequency: f64,
    /// Mode shape: CG heave (m) and pitch (rad, nose down +), unit norm.
    pub shape: (f64, f64),
    /// X (vehicle frame, m) of the point that does not move vertically; `None` for pure heave.
    pub node_x: Option<f64>,
}

/// The results.
#[derive(Clone, Debug, PartialEq)]
pub struct RideReport {
    pub front: AxleRide,
    pub rear: AxleRide,
    pub bounce: Mode,
    pub pitch: Mode,
    /// Roll gradient (rad per g) about the roll axis through the kinematic roll centres.
    pub roll_gradient: f64,
    /// Share of the total lateral load transfer taken by the front axle.
    pub front_load_transfer_share: f64,
    /// CG height above the roll axis (m).
    pub roll_arm: f64,
}

/// Computes the whole report.
///
/// Static loads: the front axle carries m·b/L of the sprung mass (b = L + cg_x is the CG's
/// distance from the rear axle), half on each wheel.
///
/// Bounce/pitch (RCVD §16.2, Gillespie §5): with z the CG heave (up +) and θ the pitch (nose
/// down +), the axles move z_f = z − aθ and z_r = z + bθ, so
///
/// ```text
/// M = diag(m, I),  K = [[K_F + K_R, K_R b − K_F a], [K_R b − K_F a, K_F a² + K_R b²]]
/// ```
/// (K_F, K_R = two ride rates of an axle); ω² are the roots of det(K − ω² M) = 0 and each
/// mode's node lies x = z/θ ahead of the CG. The mode whose node lies farther from the CG is the
/// bounce mode, the other the pitch mode.
///
/// Roll (RCVD §18.4): roll axis height at the CG h_ra = h_f + (h_r − h_f) a / L, roll arm
/// h' = h − h_ra, gradient φ/a_y = m g h' / (K_φF + K_φR − m g h') (rad per g). Lateral load
/// transfer per g at an axle of track t: elastic K_φ,axle φ / t (= (K_φ,axle / ΣK_φ) m g h'
/// (1 + φ) / t: the roll moment includes the rolled sprung CG's offset, m g h' φ), geometric
/// m_axle g h_rc / t, unsprung 2 m_u g h_wc / t. So Σ transfer × track is the overturning
/// moment m g (h + h' φ) + Σ 2 m_u g h_wc exactly.
///
/// # Errors
/// [`RideError`] for non-positive masses or rates, a zero motion ratio, a CG outside the
/// wheelbase, a roll axis above the CG, or a roll stiffness too low to hold the car.
pub fn ride_report(
    mass: &MassData,
    elastics: [&AxleElastics; 2],
    geometry: [&AxleGeometry; 2],
) -> Result<RideReport, RideError> {
    let m = positive("vehicle.mass_kg", mass.mass, same)?;
    let inertia = positive("vehicle pitch inertia (kg·m²)", mass.pitch_inertia, same)?;
    let wheelbase = positive("vehicle.wheelbase_mm", mass.wheelbase, m_to_mm)?;
    let a = -mass.cg_x;
    if !(a > 0.0 && a < wheelbase) {
        return Err(RideError::CgOutside {
            cg_x_mm: m_to_mm(mass.cg_x),
            wheelbase_mm: m_to_mm(wheelbase),
        });
    }
    let b = wheelbase - a;
    let axle_mass = [m * b / wheelbase, m * a / wheelbase];
    let mut front = axle_ride("front", elastics[0], geometry[0], axle_mass[0])?;
    let mut rear = axle_ride("rear", elastics[1], geometry[1], axle_mass[1])?;

    let (bounce, pitch) = bounce_and_pitch(
        m,
        inertia,
        a,
        b,
        2.0 * front.ride_rate,
        2.0 * rear.ride_rate,
        mass.cg_x,
    );

    let roll_axis = front.roll_centre_height
        + (rear.roll_centre_height - front.roll_centre_height) * a / wheelbase;
    let roll_arm = mass.cg_height - roll_axis;
    if roll_arm <= 0.0 {
        return Err(RideError::NoRollMoment);
    }
    let moment = m * G * roll_arm;
    let stiffness = front.roll_rate() + rear.roll_rate();
    if stiffness <= moment {
        return Err(RideError::RollsOver { stiffness, moment });
    }
    let roll_gradient = moment / (stiffness - moment);
    // The elastic part carries the whole moment the springs and bars resist: m g h' and the
    // sprung CG's lateral shift under roll, m g h' φ, i.e. K_φ,axle φ (φ per g).
    front.load_transfer_elastic = front.roll_rate() * roll_gradient / geometry[0].track;
    rear.load_transfer_elastic = rear.roll_rate() * roll_gradient / geometry[1].track;
    let share = front.load_transfer() / (front.load_transfer() + rear.load_transfer());
    Ok(RideReport {
        front,
        rear,
        bounce,
        pitch,
        roll_gradient,
        front_load_transfer_share: share,
        roll_arm,
    })
}

/// One axle's ride figures (see [`ride_report`]) but its elastic load transfer, which needs
/// the whole car's roll gradient. `axle_mass`: the axle's share of the sprung mass (kg).
fn axle_ride(
    axle: &'static str,
    e: &AxleElastics,
    g: &AxleGeometry,
    axle_mass: f64,
) -> Result<AxleRide, RideError> {
    if g.spring_motion_ratio.abs() < 1e-3 {
        return Err(RideError::ZeroMotionRatio {
            axle,
            value: g.spring_motion_ratio,
        });
    }
    positive("unsprung_mass_kg", e.unsprung_mass, same)?;
    if let Some(kt) = e.tyre_rate {
        positive("tyre_rate_n_per_mm", kt, n_per_m_to_n_per_mm)?;
    }
    let wheel_rate = match e.spring {
        SpringRate::AtSpring(k) => {
            positive("spring.rate_n_per_mm", k, n_per_m_to_n_per_mm)?
                * g.spring_motion_ratio.powi(2)
        }
        SpringRate::AtWheel(k) => positive("spring.wheel_rate_n_per_mm", k, n_per_m_to_n_per_mm)?,
        // Virtual work: the bar stores ½ K_θ θ², θ = (dθ/dz) z, so K_w = K_θ (dθ/dz)².
        SpringRate::TorsionBar(k) => {
            positive("spring.torsion_bar_nm_per_deg", k, |v| {
                crate::units::Unit::NmPerDeg.from_si(v)
            })? * g.spring_motion_ratio.powi(2)
        }
    };
    let heave_wheel_rate = match &e.heave {
        Some(h) => {
            positive("heave.rate_n_per_mm", h.rate, n_per_m_to_n_per_mm)?;
            h.wheel_rate()
        }
        None => 0.0,
    };
    let ride_rate = in_series(wheel_rate + heave_wheel_rate, e.tyre_rate);
    let corner = axle_mass / 2.0;
    let critical = 2.0 * (ride_rate * corner).sqrt();
    let optimal = (corner * wheel_rate / 2.0).sqrt()
        * e.tyre_rate
            .map_or(1.0, |kt| ((kt + 2.0 * wheel_rate) / kt).sqrt());
    let arb_rate = match &e.arb {
        Some(arb) => {
            positive(
                "arb.torsional_rate_nm_per_deg",
                arb.torsional_rate,
                per_rad_to_per_deg,
            )?;
            positive("arb.lever_arm_mm", arb.lever_arm, m_to_mm)?;
            positive("arb.motion_ratio", arb.motion_ratio, same)?;
            arb.roll_rate(g.track)
        }
        None => 0.0,
    };
    let damper_mr = g.damper_motion_ratio.filter(|mr| mr.abs() > 1e-3);
    Ok(AxleRide {
        spring_motion_ratio: g.spring_motion_ratio,
        wheel_rate,
        heave_wheel_rate,
        ride_rate,
        corner_sprung_mass: corner,
        ride_frequency: (ride_rate / corner).sqrt() / (2.0 * PI),
        roll_centre_height: g.roll_centre_height,
        roll_rate_springs: wheel_rate * g.track * g.track / 2.0,
        roll_rate_arb: arb_rate,
        critical_damping: critical,
        optimal_damping_wheel: optimal,
        optimal_damping_damper: damper_mr.map(|mr| optimal / (mr * mr)),
        damping_ratio: match (e.damper_rate, damper_mr) {
            (Some(c), Some(mr)) => Some(c * mr * mr / critical),
            _ => None,
        },
        load_transfer_elastic: 0.0,
        load_transfer_geometric: axle_mass * G * g.roll_centre_height / g.track,
        load_transfer_unsprung: 2.0 * e.unsprung_mass * G * g.wheel_centre_height / g.track,
    })
}

/// The two modes of the bounce/pitch model (see [`ride_report`]).
fn bounce_and_pitch(
    m: f64,
    inertia: f64,
    a: f64,
    b: f64,
    kf: f64,
    kr: f64,
    cg_x: f64,
) -> (Mode, Mode) {
    let k11 = kf + kr;
    let k12 = kr * b - kf * a;
    let k22 = kf * a * a + kr * b * b;
    // det([[k11 − λm, k12], [k12, k22 − λI]]) = 0, a quadratic in λ = ω².
    let qa = m * inertia;
    let qb = -(k11 * inertia + k22 * m);
    let qc = k11 * k22 - k12 * k12;
    let root = (qb * qb - 4.0 * qa * qc).max(0.0).sqrt();
    let lambdas = [(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)];
    let modes = lambdas.map(|lambda| {
        // (k11 − λm) z + k12 θ = 0 → shape (k12, λm − k11), or pure heave/pitch when k12 = 0.
        let (z, theta) = if k12.abs() > 1e-9 * k11 {
            (k12, lambda * m - k11)
        } else if (lambda - k11 / m).abs() < (lambda - k22 / inertia).abs() {
            (1.0, 0.0)
        } else {
            (0.0, 1.0)
        };
        let norm = (z * z + theta * theta).sqrt();
        let (z, theta) = (z / norm, theta / norm);
        Mode {
            frequency: lambda.max(0.0).sqrt() / (2.0 * PI),
            shape: (z, theta),
            node_x: (theta.abs() > 1e-12).then(|| cg_x + z / theta),
        }
    });
    let distance = |mode: &Mode| mode.node_x.map_or(f64::INFINITY, |x| (x - cg_x).abs());
    if distance(&modes[0]) >= distance(&modes[1]) {
        (modes[0], modes[1])
    } else {
        (modes[1], modes[0])
    }
}

figure_table! {
    /// The car's ride and roll figures (`ride.bounce_frequency_hz`): the `ride` command's
    /// top-level numbers, in its order.
    RideFigure of RideReport {
        BounceFrequency => ("bounce_frequency_hz", Unit::Si("Hz"), "bounce frequency", |r| Some(r.bounce.frequency)),
        PitchFrequency => ("pitch_frequency_hz", Unit::Si("Hz"), "pitch frequency", |r| Some(r.pitch.frequency)),
        BounceCentre => ("bounce_centre_x_mm", Unit::Mm, "bounce centre x", |r| r.bounce.node_x.map(m_to_mm)),
        PitchCentre => ("pitch_centre_x_mm", Unit::Mm, "pitch centre x", |r| r.pitch.node_x.map(m_to_mm)),
        RollGradient => ("roll_gradient_deg_per_g", Unit::Si("deg/g"), "roll gradient (springs and bars)", |r| Some(rad_to_deg(r.roll_gradient))),
        FrontLoadTransferShare => ("front_lateral_load_transfer_share", Unit::Si(""), "front share of lateral load transfer", |r| Some(r.front_load_transfer_share)),
    }
}

figure_table! {
    /// An axle's ride figures (`ride.front.ride_frequency_hz`), in the `ride` command's order.
    AxleRideFigure of AxleRide {
        SpringMotionRatio => ("spring_motion_ratio", Unit::Si(""), "spring motion ratio", |a| Some(a.spring_motion_ratio)),
        WheelRate => ("wheel_rate_n_per_mm", Unit::NPerMm, "wheel rate", |a| Some(n_per_m_to_n_per_mm(a.wheel_rate))),
        HeaveWheelRate => ("heave_wheel_rate_n_per_mm", Unit::NPerMm, "heave spring at wheel", |a| Some(n_per_m_to_n_per_mm(a.heave_wheel_rate))),
        RideRate => ("ride_rate_n_per_mm", Unit::NPerMm, "ride rate", |a| Some(n_per_m_to_n_per_mm(a.ride_rate))),
        RideFrequency => ("ride_frequency_hz", Unit::Si("Hz"), "ride frequency", |a| Some(a.ride_frequency)),
        CornerSprungMass => ("corner_sprung_mass_kg", Unit::Si("kg"), "sprung mass per corner", |a| Some(a.corner_sprung_mass)),
        RollCentreHeight => ("roll_centre_height_mm", Unit::Mm, "roll centre height", |a| Some(m_to_mm(a.roll_centre_height))),
        RollRateSprings => ("roll_rate_springs_nm_per_deg", Unit::NmPerDeg, "roll rate, springs", |a| Some(per_rad_to_per_deg(a.roll_rate_springs))),
        RollRateArb => ("roll_rate_arb_nm_per_deg", Unit::NmPerDeg, "roll rate, bar", |a| Some(per_rad_to_per_deg(a.roll_rate_arb))),
        CriticalDamping => ("critical_damping_wheel_n_s_per_m", Unit::Si("N·s/m"), "critical damping at the wheel", |a| Some(a.critical_damping)),
        OptimalDampingWheel => ("optimal_damping_wheel_n_s_per_m", Unit::Si("N·s/m"), "optimal damping at wheel", |a| Some(a.optimal_damping_wheel)),
        OptimalDampingDamper => ("optimal_damping_damper_n_s_per_m", Unit::Si("N·s/m"), "optimal damping at damper", |a| a.optimal_damping_damper),
        DampingRatio => ("damping_ratio", Unit::Si(""), "damping ratio", |a| a.damping_ratio),
        LoadTransfer => ("lateral_load_transfer_n_per_g", Unit::Si("N/g"), "lateral load transfer", |a| Some(a.load_transfer())),
        LoadTransferElastic => ("lateral_load_transfer_elastic_n_per_g", Unit::Si("N/g"), "lateral load transfer, elastic", |a| Some(a.load_transfer_elastic)),
        LoadTransferGeometric => ("lateral_load_transfer_geometric_n_per_g", Unit::Si("N/g"), "lateral load transfer, geometric", |a| Some(a.load_transfer_geometric)),
        LoadTransferUnsprung => ("lateral_load_transfer_unsprung_n_per_g", Unit::Si("N/g"), "lateral load transfer, unsprung", |a| Some(a.load_transfer_unsprung)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axle(k_wheel: f64) -> AxleElastics {
        AxleElastics {
            unsprung_mass: 40.0,
            tyre_rate: None,
            spring: SpringRate::AtWheel(k_wheel),
            arb: None,
            heave: None,
            damper_rate: Some(3000.0),
        }
    }

    /// A 1000 kg car with its CG midway between axles 2.6 m apart.
    fn symmetric_mass() -> MassData {
        MassData {
            mass: 1000.0,
            cg_x: -1.3,
            cg_height: 0.5,
            pitch_inertia: 1500.0,
            wheelbase: 2.6,
        }
    }

    fn geometry(mr: f64) -> AxleGeometry {
        AxleGeometry {
            spring_motion_ratio: mr,
            damper_motion_ratio: Some(mr),
            roll_centre_height: 0.05,
            track: 1.5,
            wheel_centre_height: 0.3,
        }
    }

    #[test]
    fn uncoupled_car_has_pure_bounce_and_pure_pitch() {
        // K_F a = K_R b: with a = 1.0, b = 1.5, K_F = 1.5 K_R.
        // (Pitch inertia chosen so that the two frequencies differ: equal ones make every
        // combination a mode.)
        let mass = MassData {
            mass: 1200.0,
            cg_x: -1.0,
            cg_height: 0.5,
            pitch_inertia: 2000.0,
            wheelbase: 2.5,
        };
        let (f, r) = (axle(30_000.0), axle(20_000.0));
        let g = geometry(0.7);
        let report = ride_report(&mass, [&f, &r], [&g, &g]).expect("ride");
        assert!(
            report.bounce.node_x.is_none(),
            "pure heave has no node: {:?}",
            report.bounce
        );
        assert!(
            (report.pitch.node_x.expect("node") - mass.cg_x).abs() < 1e-9,
            "pure pitch about the CG"
        );
        let heave = ((2.0 * 30_000.0 + 2.0 * 20_000.0) / 1200.0_f64).sqrt() / (2.0 * PI);
        assert!(
            (report.bounce.frequency - heave).abs() < 1e-9,
            "{} vs {heave}",
            report.bounce.frequency
        );
        let pitch =
            ((2.0 * 30_000.0 * 1.0 + 2.0 * 20_000.0 * 2.25) / 2000.0_f64).sqrt() / (2.0 * PI);
        assert!((report.pitch.frequency - pitch).abs() < 1e-9);
    }

    #[test]
    fn symmetric_car_pitches_about_its_cg() {
        let mass = symmetric_mass();
        let a = axle(25_000.0);
        let g = geometry(0.8);
        let report = ride_report(&mass, [&a, &a], [&g, &g]).expect("ride");
        assert!((report.pitch.node_x.expect("node") - mass.cg_x).abs() < 1e-9);
        assert!((report.front_load_transfer_share - 0.5).abs() < 1e-12);
    }

    #[test]
    fn wheel_rate_scales_with_the_motion_ratio_squared_and_the_tyre_is_in_series() {
        let mass = symmetric_mass();
        let mut e = axle(0.0);
        e.spring = SpringRate::AtSpring(40_000.0);
        e.tyre_rate = Some(250_000.0);
        let report =
            |mr: f64| ride_report(&mass, [&e, &e], [&geometry(mr), &geometry(mr)]).expect("ride");
        let (half, full) = (report(0.5), report(1.0));
        assert!((full.front.wheel_rate - 4.0 * half.front.wheel_rate).abs() < 1e-9);
        assert!((full.front.wheel_rate - 40_000.0).abs() < 1e-9);
        let series = 40_000.0 * 250_000.0 / (40_000.0 + 250_000.0);
        assert!((full.front.ride_rate - series).abs() < 1e-9);
        // Rigid tyre: the ride rate is the wheel rate; the optimum damping is sqrt(m k / 2).
        e.tyre_rate = None;
        let rigid = ride_report(&mass, [&e, &e], [&geometry(1.0), &geometry(1.0)]).expect("ride");
        assert_eq!(rigid.front.ride_rate, rigid.front.wheel_rate);
        let m_s = rigid.front.corner_sprung_mass;
        assert!((rigid.front.optimal_damping_wheel - (m_s * 40_000.0 / 2.0).sqrt()).abs() < 1e-9);
    }

    #[test]
    fn arb_roll_rate_and_bar_diameter_invert_each_other() {
        let g_steel = 79.3e9;
        let rate = AntiRollBar::bar_rate(0.022, 0.0, 0.8, g_steel);
        assert!((AntiRollBar::diameter_for(rate, 0.0, 0.8, g_steel) - 0.022).abs() < 1e-12);
        let tube = AntiRollBar::bar_rate(0.025, 0.02, 0.8, g_steel);
        assert!((AntiRollBar::diameter_for(tube, 0.8, 0.8, g_steel) - 0.025).abs() < 1e-12);
        let bar = AntiRollBar {
            torsional_rate: 1000.0,
            lever_arm: 0.25,
            motion_ratio: 0.5,
        };
        assert!((bar.roll_rate(1.5) - 1000.0 * (0.5 * 1.5 / 0.25_f64).powi(2)).abs() < 1e-9);
    }

    #[test]
    fn bad_elastic_data_is_named() {
        let mass = MassData {
            mass: 0.0,
            ..symmetric_mass()
        };
        let a = axle(25_000.0);
        let g = geometry(0.8);
        assert!(
            ride_report(&mass, [&a, &a], [&g, &g])
                .expect_err("zero mass")
                .to_string()
                .contains("mass_kg")
        );
        let mass = MassData {
            mass: 1000.0,
            ..mass
        };
        // −5000 N/m is reported in the key's unit: −5 N/mm.
        let negative = axle(-5_000.0);
        let err = ride_report(&mass, [&negative, &a], [&g, &g])
            .expect_err("negative")
            .to_string();
        assert!(
            err.contains("wheel_rate_n_per_mm") && err.contains("(got -5)"),
            "{err}"
        );
        let zero = geometry(0.0);
        let err = ride_report(&mass, [&a, &a], [&zero, &g])
            .expect_err("mr 0")
            .to_string();
        assert!(err.contains("front spring motion ratio"), "{err}");
    }

    #[test]
    fn stiffer_roll_means_less_roll_and_more_transfer_at_that_axle() {
        let mass = symmetric_mass();
        let plain = axle(25_000.0);
        let mut barred = plain;
        barred.arb = Some(AntiRollBar {
            torsional_rate: 2000.0,
            lever_arm: 0.25,
            motion_ratio: 0.6,
        });
        let g = geometry(0.8);
        let (without, with) = (
            ride_report(&mass, [&plain, &plain], [&g, &g]).expect("ride"),
            ride_report(&mass, [&barred, &plain], [&g, &g]).expect("ride"),
        );
        assert!(with.roll_gradient < without.roll_gradient);
        assert!(with.front_load_transfer_share > without.front_load_transfer_share);
        // Roll gradient by hand: m g h' / (ΣK − m g h').
        let k = 2.0 * 25_000.0 * 1.5 * 1.5 / 2.0;
        let moment = 1000.0 * G * (0.5 - 0.05);
        assert!((without.roll_gradient - moment / (k - moment)).abs() < 1e-12);
    }

    #[test]
    fn load_transfer_times_track_is_the_overturning_moment() {
        // Unequal axles (roll centres, tracks, rates) so no term cancels by symmetry.
        let mass = MassData {
            mass: 1200.0,
            cg_x: -1.1,
            cg_height: 0.52,
            pitch_inertia: 1800.0,
            wheelbase: 2.7,
        };
        let mut front = axle(30_000.0);
        front.arb = Some(AntiRollBar {
            torsional_rate: 1500.0,
            lever_arm: 0.22,
            motion_ratio: 0.55,
        });
        let rear = AxleElastics {
            unsprung_mass: 35.0,
            ..axle(24_000.0)
        };
        let g_front = geometry(0.9);
        let g_rear = AxleGeometry {
            roll_centre_height: 0.11,
            track: 1.52,
            wheel_centre_height: 0.31,
            ..geometry(0.9)
        };
        let r = ride_report(&mass, [&front, &rear], [&g_front, &g_rear]).expect("ride");
        let transfer_moment =
            r.front.load_transfer() * g_front.track + r.rear.load_transfer() * g_rear.track;
        // Per g: the sprung mass at its height, its rolled offset h' φ, the unsprung masses.
        let roll_axis = 0.05 + (0.11 - 0.05) * 1.1 / 2.7;
        let h_prime = 0.52 - roll_axis;
        let overturning = 1200.0 * G * (0.52 + h_prime * r.roll_gradient)
            + 2.0 * 40.0 * G * 0.3
            + 2.0 * 35.0 * G * 0.31;
        assert!(
            (transfer_moment - overturning).abs() < 1e-9 * overturning,
            "Σ ΔF t = {transfer_moment}, overturning moment {overturning}"
        );
    }
}

/// Olley-style targets: a band for the front ride frequency and the other figures a set-up is
/// built to (SI: Hz, rad per g).
#[derive(Clone, Debug, PartialEq)]
pub struct RidePreset {
    pub name: String,
    pub front_frequency: (f64, f64),
    /// Rear ride frequency over front: Olley's rear-stiffer rule.
    pub rear_to_front_ratio: f64,
    pub damping_ratio: f64,
    pub roll_gradient: f64,
    pub front_load_transfer_share: f64,
    /// Largest pitch/bounce frequency ratio still "close" (Olley: avoid separate pitch).
    pub max_pitch_to_bounce_ratio: f64,
}

/// One criterion, with the number it was judged on and the bound it was judged against.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    pub name: String,
    pub pass: bool,
    pub value: f64,
    /// The bound's number: the least or greatest value that passes, or the target.
    pub limit: f64,
    pub bound: Bound,
}

/// How a check's value is held to its number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    AtLeast,
    AtMost,
    /// Within the tolerance either side of the target.
    Within(f64),
}

impl Check {
    /// The bound as people read it: `at least 1.100`, `at most 2.730`, `target 0.570 ± 0.020`.
    pub fn bound_text(&self) -> String {
        match self.bound {
            Bound::AtLeast => format!("at least {:.3}", self.limit),
            Bound::AtMost => format!("at most {:.3}", self.limit),
            Bound::Within(tolerance) => format!("target {:.3} ± {tolerance:.3}", self.limit),
        }
    }

    /// The bound's kind as a key: `at_least`, `at_most`, `within`.
    pub fn bound_key(&self) -> &'static str {
        match self.bound {
            Bound::AtLeast => "at_least",
            Bound::AtMost => "at_most",
            Bound::Within(_) => "within",
        }
    }
}

/// Olley's criteria and the preset's targets, judged on a report (frequencies in Hz, roll
/// gradient in deg/g, positions in mm):
/// the front ride frequency in the preset's band; the rear at least the preset's ratio above
/// it; pitch and bounce frequencies close; the pitch centre within the wheelbase; roll gradient
/// and front load-transfer share at their targets (±5 %, ±0.02); damping ratios at target
/// (±0.02) where the design has dampers.
pub fn olley_checks(report: &RideReport, mass: &MassData, preset: &RidePreset) -> Vec<Check> {
    let check = |name: &str, pass: bool, value: f64, limit: f64, bound: Bound| Check {
        name: name.to_owned(),
        pass,
        value,
        limit,
        bound,
    };
    let (lo, hi) = preset.front_frequency;
    let f = report.front.ride_frequency;
    let ratio = report.rear.ride_frequency / f;
    let (fb, fp) = (report.bounce.frequency, report.pitch.frequency);
    let closeness = fb.max(fp) / fb.min(fp);
    let node = report.pitch.node_x.unwrap_or(f64::INFINITY);
    let gradient = rad_to_deg(report.roll_gradient);
    let target = rad_to_deg(preset.roll_gradient);
    let mut checks = vec![
        check(
            "front ride frequency at least the band's low end (Hz)",
            f >= lo - 1e-9,
            f,
            lo,
            Bound::AtLeast,
        ),
        check(
            "front ride frequency at most the band's high end (Hz)",
            f <= hi + 1e-9,
            f,
            hi,
            Bound::AtMost,
        ),
        check(
            "rear/front ride frequency ratio at least the preset's",
            ratio >= preset.rear_to_front_ratio - 5e-3,
            ratio,
            preset.rear_to_front_ratio,
            Bound::AtLeast,
        ),
        check(
            "pitch/bounce frequency ratio at most the preset's",
            closeness <= preset.max_pitch_to_bounce_ratio,
            closeness,
            preset.max_pitch_to_bounce_ratio,
            Bound::AtMost,
        ),
        check(
            "pitch centre behind the front axle (x_mm)",
            node <= 0.0,
            m_to_mm(node),
            0.0,
            Bound::AtMost,
        ),
        check(
            "pitch centre ahead of the rear axle (x_mm)",
            node >= -mass.wheelbase,
            m_to_mm(node),
            m_to_mm(-mass.wheelbase),
            Bound::AtLeast,
        ),
        check(
            "roll gradient at most 5 % above target (deg/g)",
            gradient <= target * 1.05,
            gradient,
            target * 1.05,
            Bound::AtMost,
        ),
        check(
            "front lateral load-transfer share within 0.02 of target",
            (report.front_load_transfer_share - preset.front_load_transfer_share).abs() <= 0.02,
            report.front_load_transfer_share,
            preset.front_load_transfer_share,
            Bound::Within(0.02),
        ),
    ];
    for (axle, ride) in [("front", &report.front), ("rear", &report.rear)] {
        if let Some(zeta) = ride.damping_ratio {
            checks.push(check(
                &format!("{axle} damping ratio within 0.02 of target"),
                (zeta - preset.damping_ratio).abs() <= 0.02,
                zeta,
                preset.damping_ratio,
                Bound::Within(0.02),
            ));
        }
    }
    checks
}

/// A set-up built to a preset, and what it asks of the bars.
#[derive(Clone, Debug, PartialEq)]
pub struct PresetSetup {
    pub elastics: [AxleElastics; 2],
    /// Bar torsional rates (N·m/rad) and the solid and tubular (d/D = 0.8) diameters (m) for an
    /// active length of `BAR_LENGTH` in steel, per axle; `None` where no bar is needed.
    pub bars: [Option<BarSize>; 2],
}

/// A bar that meets a roll-rate demand.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarSize {
    pub roll_rate: f64,
    pub torsional_rate: f64,
    pub solid_diameter: f64,
    pub tube_diameter: f64,
}

/// Active length (m) and shear modulus (Pa) assumed for sizing a bar the design does not have.
pub(crate) const BAR_LENGTH: f64 = 0.8;
pub(crate) const STEEL_SHEAR_MODULUS: f64 = 79.3e9;

/// Why a preset cannot be met on this geometry.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PresetError {
    #[error(transparent)]
    Ride(#[from] RideError),
    #[error(
        "{axle} ride rate {ride_n_per_mm:.1} N/mm needs a tyre stiffer than {tyre_n_per_mm:.1} N/mm"
    )]
    TyreTooSoft {
        axle: &'static str,
        ride_n_per_mm: f64,
        tyre_n_per_mm: f64,
    },
    #[error(
        "a front load-transfer share of {share:.3} needs a front share of roll stiffness of {front_fraction:.3}, outside 0 to 1: the roll centres alone transfer more than that"
    )]
    ShareOutOfReach { share: f64, front_fraction: f64 },
    #[error(
        "{axle} heave spring alone gives {heave_n_per_mm:.1} N/mm at each wheel, more than the {wheel_n_per_mm:.1} N/mm the ride frequency needs: soften it"
    )]
    HeaveTooStiff {
        axle: &'static str,
        heave_n_per_mm: f64,
        wheel_n_per_mm: f64,
    },
}

/// One axle's springs and dampers for `preset`: the ride rate of the `frequency` (Hz), the
/// wheel rate it needs in series with the tyre, less the heave spring's share, as the same kind
/// of spring as the design's; the dampers at the preset's damping ratio (see [`apply_preset`]).
fn preset_springs(
    out: &mut AxleElastics,
    axle: &'static str,
    ride: &AxleRide,
    geometry: &AxleGeometry,
    frequency: f64,
    preset: &RidePreset,
) -> Result<(), PresetError> {
    let m_s = ride.corner_sprung_mass;
    let ride_rate = (2.0 * PI * frequency).powi(2) * m_s;
    let wheel_rate = match out.tyre_rate {
        Some(kt) if kt <= ride_rate * 1.001 => {
            return Err(PresetError::TyreTooSoft {
                axle,
                ride_n_per_mm: n_per_m_to_n_per_mm(ride_rate),
                tyre_n_per_mm: n_per_m_to_n_per_mm(kt),
            });
        }
        Some(kt) => ride_rate * kt / (kt - ride_rate),
        None => ride_rate,
    };
    // The heave spring keeps its rate; the corner springs give the rest of the wheel rate.
    let heave = ride.heave_wheel_rate;
    if heave >= wheel_rate {
        return Err(PresetError::HeaveTooStiff {
            axle,
            heave_n_per_mm: n_per_m_to_n_per_mm(heave),
            wheel_n_per_mm: n_per_m_to_n_per_mm(wheel_rate),
        });
    }
    let wheel_rate = wheel_rate - heave;
    // The same kind of spring as the design's, sized for the rest of the wheel rate.
    let at_spring = wheel_rate / geometry.spring_motion_ratio.powi(2);
    out.spring = match out.spring {
        SpringRate::TorsionBar(_) => SpringRate::TorsionBar(at_spring),
        SpringRate::AtSpring(_) | SpringRate::AtWheel(_) => SpringRate::AtSpring(at_spring),
    };
    out.damper_rate = geometry
        .damper_motion_ratio
        .filter(|mr| mr.abs() > 1e-3)
        .map(|mr| preset.damping_ratio * 2.0 * (ride_rate * m_s).sqrt() / (mr * mr));
    Ok(())
}

/// The bar that supplies `demand` of an axle's roll rate `needed` (N·m/rad) at its track (m),
/// on the design bar's lever and motion ratio (0.2 m and 0.6 where it has none), and its
/// size; none where the springs already give it.
fn preset_bar(
    demand: f64,
    needed: f64,
    lever: Option<(f64, f64)>,
    track: f64,
) -> (Option<AntiRollBar>, Option<BarSize>) {
    if demand <= 1e-9 * needed {
        return (None, None);
    }
    let (lever_arm, motion_ratio) = lever.unwrap_or((0.2, 0.6));
    let torsional_rate = demand / (motion_ratio * track / lever_arm).powi(2);
    let bar = AntiRollBar {
        torsional_rate,
        lever_arm,
        motion_ratio,
    };
    let size = BarSize {
        roll_rate: demand,
        torsional_rate,
        solid_diameter: AntiRollBar::diameter_for(
            torsional_rate,
            0.0,
            BAR_LENGTH,
            STEEL_SHEAR_MODULUS,
        ),
        tube_diameter: AntiRollBar::diameter_for(
            torsional_rate,
            0.8,
            BAR_LENGTH,
            STEEL_SHEAR_MODULUS,
        ),
    };
    (Some(bar), Some(size))
}

/// The springs, bars and dampers that meet `preset` on this geometry and mass.
///
/// Springs: target ride frequency f (front: the band's middle; rear: f × ratio) gives the ride
/// rate K_r = (2π f)² m_s, the wheel rate K_w = K_r K_t / (K_t − K_r) and the spring rate
/// K_w / MR². Roll: the total roll rate for a gradient G (rad per g) is
/// ΣK_φ = m g h' (1 + 1/G); the front share x of it that gives front load-transfer share s
/// solves s = ΔW_F / (ΔW_F + ΔW_R) with ΔW_F = x A_F + G_F, ΔW_R = (1 − x) A_R + G_R
/// (A = m g h' / t, G = geometric + unsprung transfer):
///
/// ```text
/// x = [s (A_R + G_R) − (1 − s) G_F] / [(1 − s) A_F + s A_R]
/// ```
/// The bars supply what the springs do not; where the springs alone exceed an axle's part of
/// the target, the total rises (less roll than the target) until neither bar is negative.
/// Dampers: c = ζ · 2 sqrt(K_r m_s) at the wheel,
/// over MR_d² at the damper.
///
/// # Errors
/// [`PresetError`] when the tyre is softer than the ride rate needs or the share of load
/// transfer cannot be reached by stiffness alone.
pub fn apply_preset(
    mass: &MassData,
    elastics: [&AxleElastics; 2],
    geometry: [&AxleGeometry; 2],
    preset: &RidePreset,
) -> Result<PresetSetup, PresetError> {
    let current = ride_report(mass, elastics, geometry)?;
    let f_front = 0.5 * (preset.front_frequency.0 + preset.front_frequency.1);
    let frequencies = [f_front, f_front * preset.rear_to_front_ratio];
    let names = ["front", "rear"];
    let rides = [&current.front, &current.rear];
    let mut out = [*elastics[0], *elastics[1]];
    for k in 0..2 {
        preset_springs(
            &mut out[k],
            names[k],
            rides[k],
            geometry[k],
            frequencies[k],
            preset,
        )?;
    }
    // Roll: springs as chosen; the bars make up the target roll rate, split so the front takes
    // the target share of the load transfer. Bars only add stiffness, so where the springs
    // alone already exceed an axle's part, the total grows (less roll than the target, which
    // the check allows) until neither bar would be negative.
    let moment = mass.mass * G * current.roll_arm;
    let target_total = moment * (1.0 + 1.0 / preset.roll_gradient);
    let s = preset.front_load_transfer_share;
    // Elastic transfer per unit stiffness fraction at the target gradient (see ride_report).
    let a_f = moment * (1.0 + preset.roll_gradient) / geometry[0].track;
    let a_r = moment * (1.0 + preset.roll_gradient) / geometry[1].track;
    let g_f = current.front.load_transfer_geometric + current.front.load_transfer_unsprung;
    let g_r = current.rear.load_transfer_geometric + current.rear.load_transfer_unsprung;
    let x = (s * (a_r + g_r) - (1.0 - s) * g_f) / ((1.0 - s) * a_f + s * a_r);
    if !(x > 0.0 && x < 1.0) {
        return Err(PresetError::ShareOutOfReach {
            share: s,
            front_fraction: x,
        });
    }
    let springs: [f64; 2] = std::array::from_fn(|k| match out[k].spring {
        SpringRate::AtSpring(k_spring) | SpringRate::TorsionBar(k_spring) => {
            k_spring * geometry[k].spring_motion_ratio.powi(2) * geometry[k].track.powi(2) / 2.0
        }
        SpringRate::AtWheel(k_wheel) => k_wheel * geometry[k].track.powi(2) / 2.0,
    });
    let total = target_total.max(springs[0] / x).max(springs[1] / (1.0 - x));
    let needed = [x * total, (1.0 - x) * total];
    let bars = std::array::from_fn(|k| {
        let lever = elastics[k].arb.map(|b| (b.lever_arm, b.motion_ratio));
        let (arb, size) = preset_bar(needed[k] - springs[k], needed[k], lever, geometry[k].track);
        out[k].arb = arb;
        size
    });
    Ok(PresetSetup {
        elastics: out,
        bars,
    })
}
