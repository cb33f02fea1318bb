//! The full vehicle as the simulation takes it from a design (docs/definitions.md "Full-vehicle
//! simulation"): the sprung body, four corners each with its tabulated linkage
//! ([`super::corner_table`]), unsprung mass, spin inertia, spring, damper and tyre, the bars and
//! heave springs between the corners, the steering gain and the drive split. Built once per
//! design and manoeuvre (the rack's range depends on the steering asked for); SI, vehicle frame.

use std::sync::Arc;

use glam::{DMat3, DVec3};

use super::corner_table::{self, CornerTable, TableError};
use super::hermite::Axis;
use crate::kinematics::{
    AxleDesign, AxleModel, AxlePosition, Design, Drive, ElasticSetup, HandlingSetup,
    MassProperties, Side, SpringSpec,
};
use crate::tyre::{LinearTyre, Pac2002};
use crate::units::G;

/// The tyre law of a corner.
#[derive(Clone, Debug, PartialEq)]
pub enum TyreLaw {
    Linear(LinearTyre),
    Pac2002(Arc<Pac2002>),
}

/// How a corner's spring acts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpringLaw {
    /// None on this corner.
    None,
    /// A coil along its own line: compression force k (free − ℓ).
    Coil { rate: f64, free_length: f64 },
    /// A torsion bar twisted by the rocker angle: torque −k (θ − θ₀).
    Torsion { rate: f64, free_angle: f64 },
    /// A spring at the wheel (no spring points): force −k (s − s₀) on the travel.
    AtWheel { rate: f64, free_travel: f64 },
}

/// A corner's damper: rates at the damper (N·s/m) in bump (shortening) and rebound; along its
/// line where the design gives its points, else at the wheel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DamperLaw {
    pub bump: f64,
    pub rebound: f64,
}

/// An axle's anti-roll bar: twist τ = share (θ_L − θ_R), torque −K τ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarLaw {
    pub rate: f64,
    pub share: f64,
    /// The lever angle per wheel travel where the design gives the linkage as numbers
    /// (motion ratio / lever arm); `None`: the tabulated lever angles.
    pub given_angle_per_travel: Option<f64>,
}

/// An axle's heave spring between its rockers' heave ends: compression force k (ℓ₀ − ℓ).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeaveLaw {
    pub rate: f64,
    pub free_length: f64,
}

/// One corner.
#[derive(Clone, Debug, PartialEq)]
pub struct Corner {
    pub axle: AxlePosition,
    pub side: Side,
    pub table: CornerTable,
    pub unsprung_mass: f64,
    pub spin_inertia: f64,
    pub spring: SpringLaw,
    pub damper: Option<DamperLaw>,
    pub tyre: TyreLaw,
    /// C_z (N/m) and K_z (N·s/m).
    pub vertical_stiffness: f64,
    pub vertical_damping: f64,
    /// The static tyre force (N) and the wheel centre's design distance to the road along the
    /// radial line (m).
    pub static_load: f64,
    pub design_radial_length: f64,
    /// This wheel's share of the total drive torque.
    pub drive_share: f64,
    /// The toe and camber its axle's bushings comply it by, per force (the K&C rig's
    /// gradients at static load); `None` for an axle without bushings or subframe.
    pub compliance: Option<super::contact::ComplianceOffsets>,
}

/// The whole vehicle.
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleModel {
    /// Front left, front right, rear left, rear right.
    pub corners: [Corner; 4],
    pub bars: [Option<BarLaw>; 2],
    pub heave: [Option<HeaveLaw>; 2],
    pub sprung_mass: f64,
    /// The sprung CG in the body (design) frame.
    pub cg: DVec3,
    /// The sprung body's inertia about its CG, body axes.
    pub inertia: DMat3,
    pub wheelbase: f64,
    pub steering_ratio: f64,
    /// Rack travel (m) per radian of steering-wheel angle.
    pub rack_per_steer: f64,
}

/// Options of the model a run may change.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct ModelOptions {
    /// The design's `[handling]` stiffnesses instead of the tyre files.
    pub linear_tyres: bool,
    /// One property file for all four tyres, overriding the design's.
    pub tyres: Option<Arc<Pac2002>>,
    /// Each axle's tyre file as the design names it (front, rear), already read.
    pub axle_tyres: [Option<Arc<Pac2002>>; 2],
    /// The largest steering-wheel angle the run asks for (rad): sizes the rack's table.
    pub max_steer: f64,
}

/// Why a design cannot be simulated: the key it needs, and what value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    #[error("the simulation needs {key} ({what})")]
    Missing {
        key: &'static str,
        what: &'static str,
    },
    #[error("the {axle} axle: {source}")]
    Axle {
        axle: &'static str,
        source: crate::kinematics::AxleError,
    },
    #[error("the {axle} axle's linkage: {source}")]
    Table {
        axle: &'static str,
        source: TableError,
    },
    #[error("the {axle} axle's spring ({what}) has no motion at the design position: {why}")]
    Spring {
        axle: &'static str,
        what: &'static str,
        why: &'static str,
    },
    #[error("the {axle} axle on the K&C rig: {source}")]
    Compliance {
        axle: &'static str,
        source: crate::compliance::KcError,
    },
    #[error("the front wheels do not steer with the rack (steer per rack {rate:.3e} rad/m)")]
    NoSteering { rate: f64 },
}

/// The wheel-centre travel the tables cover, tried from the widest (m): a linkage that locks
/// inside the first is tabulated over the next.
const TRAVEL_RANGES: [f64; 4] = [0.1, 0.08, 0.06, 0.04];
/// Node spacing of the tables (m): 5 mm of travel, 4 mm of rack. The cubic interpolation's
/// error is then under 1e-3 mm and 1e-4° on the shipped designs (tested).
const TRAVEL_STEP: f64 = 0.005;
const RACK_STEP: f64 = 0.004;

/// The spin inertia (kg·m²) a wheel gets when the design gives none: half the unsprung mass as
/// a uniform disc of the loaded radius, ½ (m_u/2) R².
pub fn default_spin_inertia(unsprung_mass: f64, radius: f64) -> f64 {
    0.25 * unsprung_mass * radius * radius
}

/// The tyre rate a corner gets when the design gives none ("rigid"): 10 000 N/mm, its wheel-hop
/// mode far above any manoeuvre (about 75 Hz for 45 kg).
pub const RIGID_TYRE_RATE: f64 = 1.0e7;

fn axle_of(design: &Design, position: AxlePosition) -> Result<&AxleDesign, ModelError> {
    match position {
        AxlePosition::Front => design.front.as_ref(),
        AxlePosition::Rear => design.rear.as_ref(),
    }
    .ok_or(ModelError::Missing {
        key: if position == AxlePosition::Front {
            "[front]"
        } else {
            "[rear]"
        },
        what: "both axles",
    })
}

fn elastics_of(axle: &AxleDesign, position: AxlePosition) -> Result<&ElasticSetup, ModelError> {
    axle.elastics.as_ref().ok_or(ModelError::Missing {
        key: if position == AxlePosition::Front {
            "front.unsprung_mass_kg"
        } else {
            "rear.unsprung_mass_kg"
        },
        what: "each axle's unsprung mass and spring",
    })
}

/// The rack axis of `nodes` `RACK_STEP`s either side of centre.
fn rack_axis(nodes: usize) -> Axis {
    Axis {
        start: -(nodes as f64) * RACK_STEP,
        step: RACK_STEP,
        count: 2 * nodes + 1,
    }
}

/// The front corners' tables over the rack's ±`rack_reach` (m), the range halved until the
/// steering linkage reaches it (a run that steers further stops with the rack at its stop).
fn front_tables(front: &AxleModel, rack_reach: f64) -> Result<[CornerTable; 2], ModelError> {
    let mut rack = rack_axis((rack_reach / RACK_STEP).ceil() as usize);
    loop {
        match axle_tables(front, rack) {
            Ok(t) => return Ok(t),
            Err(e) if rack.count <= 5 => return Err(e),
            Err(_) => rack = rack_axis((rack.count - 1) / 4),
        }
    }
}

/// Both corners' tables of `axle` over `rack`, over the widest of `TRAVEL_RANGES` the linkage
/// reaches; the narrowest's error where none does.
fn axle_tables(axle: &AxleModel, rack: Axis) -> Result<[CornerTable; 2], ModelError> {
    let build = |reach: f64| {
        let n = (reach / TRAVEL_STEP).round() as usize;
        let s = Axis {
            start: -(n as f64) * TRAVEL_STEP,
            step: TRAVEL_STEP,
            count: 2 * n + 1,
        };
        CornerTable::build(axle, Side::Left, s, rack)
            .and_then(|l| Ok([l, CornerTable::build(axle, Side::Right, s, rack)?]))
    };
    let mut outcome = build(TRAVEL_RANGES[0]);
    for reach in &TRAVEL_RANGES[1..] {
        if outcome.is_ok() {
            break;
        }
        outcome = build(*reach);
    }
    outcome.map_err(|source| ModelError::Table {
        axle: axle.position().name(),
        source,
    })
}

/// The sprung body's inertia about its CG (body axes): roll and pitch as the design gives
/// them; yaw the design's whole-car yaw inertia less the unsprung masses' own about the CG
/// (the corners carry those); the roll–yaw product from `[handling]`.
fn sprung_inertia(
    corners: &[Corner; 4],
    cg: DVec3,
    mass: &MassProperties,
    handling: &HandlingSetup,
) -> Result<DMat3, ModelError> {
    let unsprung_yaw: f64 = corners
        .iter()
        .map(|c| {
            let centre =
                corner_table::vector(&c.table.sample(0.0, 0.0), corner_table::WHEEL_CENTRE)[0];
            c.unsprung_mass * ((centre.x - cg.x).powi(2) + centre.y.powi(2))
        })
        .sum();
    let yaw = handling.yaw_inertia - unsprung_yaw;
    if yaw <= 0.0 {
        return Err(ModelError::Missing {
            key: "handling.yaw_inertia_kg_m2",
            what: "a yaw inertia larger than the unsprung masses' own about the CG",
        });
    }
    let roll = mass.roll_inertia.unwrap_or(0.0);
    let pitch = mass.pitch_inertia();
    let ixz = handling.roll_yaw_product;
    Ok(DMat3::from_cols(
        DVec3::new(roll, 0.0, -ixz),
        DVec3::new(0.0, pitch, 0.0),
        DVec3::new(-ixz, 0.0, yaw),
    ))
}

impl VehicleModel {
    /// Builds the model of `design`.
    ///
    /// # Errors
    /// [`ModelError`] naming the key a design lacks, or the linkage that cannot be tabulated.
    pub fn from_design(
        design: &Design,
        options: &ModelOptions,
    ) -> Result<VehicleModel, ModelError> {
        let vehicle = &design.vehicle;
        let mass = vehicle.mass.ok_or(ModelError::Missing {
            key: "[vehicle] mass_kg, cg_x_mm",
            what: "the sprung mass and its CG",
        })?;
        let handling = vehicle.handling.ok_or(ModelError::Missing {
            key: "[handling]",
            what: "steering ratio, yaw inertia and the linear tyres' stiffnesses",
        })?;
        let models = [AxlePosition::Front, AxlePosition::Rear].map(|position| {
            let axle = axle_of(design, position)?;
            AxleModel::from_design(design, position, axle)
                .map(AxleModel::solving_both_corners)
                .map_err(|source| ModelError::Axle {
                    axle: position.name(),
                    source,
                })
        });
        let [front, rear] = models;
        let (front, rear) = (front?, rear?);
        // The rack's range: what the run steers to, plus a node's margin.
        let steer_rate = mean_steer_per_rack(&front)?;
        let rack_per_steer = 1.0 / (handling.steering_ratio * steer_rate);
        let rack_reach = (rack_per_steer * options.max_steer).abs() * 1.1 + RACK_STEP;
        let [fl, fr] = front_tables(&front, rack_reach)?;
        let fixed_rack = Axis {
            start: -RACK_STEP,
            step: RACK_STEP,
            count: 2,
        };
        let [rl, rr] = axle_tables(&rear, fixed_rack)?;
        let (l, a) = (vehicle.wheelbase, -mass.cg_x);
        let shares = [(l - a) / l, a / l];
        let front_axle = axle_of(design, AxlePosition::Front)?;
        let rear_axle = axle_of(design, AxlePosition::Rear)?;
        let drive_fraction = drive_split(
            front_axle.drive,
            rear_axle.drive,
            vehicle.front_drive_fraction,
        );
        let axle_of_k = |k: usize, position, axle, pair| {
            AxleParts {
                design,
                options,
                handling: &handling,
                position,
                axle,
                sprung_share: 0.5 * mass.mass * shares[k],
                drive_share: 0.5
                    * if k == 0 {
                        drive_fraction
                    } else {
                        1.0 - drive_fraction
                    },
                tables: pair,
            }
            .build()
        };
        let ([fl, fr], front_bar, front_heave) =
            axle_of_k(0, AxlePosition::Front, front_axle, [fl, fr])?;
        let ([rl, rr], rear_bar, rear_heave) =
            axle_of_k(1, AxlePosition::Rear, rear_axle, [rl, rr])?;
        let corners = [fl, fr, rl, rr];
        let bars = [front_bar, rear_bar];
        let heave = [front_heave, rear_heave];
        let cg = DVec3::new(mass.cg_x, 0.0, vehicle.cg_height);
        let inertia = sprung_inertia(&corners, cg, &mass, &handling)?;
        let mut model = VehicleModel {
            corners,
            bars,
            heave,
            sprung_mass: mass.mass,
            cg,
            inertia,
            wheelbase: vehicle.wheelbase,
            steering_ratio: handling.steering_ratio,
            rack_per_steer,
        };
        for (k, position) in [AxlePosition::Front, AxlePosition::Rear]
            .into_iter()
            .enumerate()
        {
            let axle = axle_of(design, position)?;
            let elastics = elastics_of(axle, position)?;
            for i in [2 * k, 2 * k + 1] {
                model.corners[i].spring = model.spring_law(i, elastics, position)?;
            }
        }
        Ok(model)
    }

    /// The spring of corner `i`, its preload carrying the static load at the design position
    /// by virtual work (or its free length where the design gives it).
    fn spring_law(
        &self,
        i: usize,
        elastics: &ElasticSetup,
        position: AxlePosition,
    ) -> Result<SpringLaw, ModelError> {
        let corner = &self.corners[i];
        let Some(spec) = elastics.spring else {
            return Ok(SpringLaw::None);
        };
        let at = corner.table.sample(0.0, 0.0);
        // What the spring must give the travel freedom at rest: the tyre's static force at the
        // contact point less the unsprung weight, both by their velocities per travel.
        let needed = -(corner.static_load * super::dynamics::design_contact_lift(corner)
            - corner.unsprung_mass * G * at[corner_table::WHEEL_CENTRE + 2].ds);
        let fail = |what, why| ModelError::Spring {
            axle: position.name(),
            what,
            why,
        };
        Ok(match spec {
            SpringSpec::TorsionBar(rate) => {
                let rocker = at[corner_table::ROCKER_ANGLE];
                if !corner.table.has_rocker || rocker.ds == 0.0 {
                    return Err(fail("torsion bar", "no rocker turns with the wheel"));
                }
                SpringLaw::Torsion {
                    rate,
                    free_angle: needed / (rate * rocker.ds),
                }
            }
            SpringSpec::AtSpring(_) | SpringSpec::AtWheel(_) if corner.table.has_spring => {
                let length = at[corner_table::SPRING_LENGTH];
                if length.ds == 0.0 {
                    return Err(fail("coil", "its length does not change with travel"));
                }
                let rate = match spec {
                    SpringSpec::AtWheel(k) => k / (length.ds * length.ds),
                    SpringSpec::AtSpring(k) | SpringSpec::TorsionBar(k) => k,
                };
                let free_length = elastics
                    .spring_free_length
                    .unwrap_or(length.value + needed / (rate * length.ds));
                SpringLaw::Coil { rate, free_length }
            }
            SpringSpec::AtWheel(rate) => SpringLaw::AtWheel {
                rate,
                free_travel: needed / rate,
            },
            SpringSpec::AtSpring(_) => {
                return Err(fail(
                    "a rate at the spring",
                    "the design gives no spring points (spring_lower, spring_upper) to turn it into a wheel rate",
                ));
            }
        })
    }
}

/// An axle's two corners (left, right), its bar and its heave spring.
type BuiltAxle = ([Corner; 2], Option<BarLaw>, Option<HeaveLaw>);

/// What one axle's corners are built from.
struct AxleParts<'a> {
    design: &'a Design,
    options: &'a ModelOptions,
    handling: &'a crate::kinematics::HandlingSetup,
    position: AxlePosition,
    axle: &'a AxleDesign,
    /// Each wheel's share of the sprung weight (kg) and of the drive torque.
    sprung_share: f64,
    drive_share: f64,
    tables: [CornerTable; 2],
}

impl AxleParts<'_> {
    /// The axle's two corners (springs still to be set), its bar and its heave spring.
    fn build(self) -> Result<BuiltAxle, ModelError> {
        let (axle, position) = (self.axle, self.position);
        let elastics = elastics_of(axle, position)?;
        let static_load = (self.sprung_share + elastics.unsprung_mass) * G;
        let compliance = compliance_offsets(self.design, axle, position)?;
        let k = usize::from(position == AxlePosition::Rear);
        let tyre = tyre_law(self.options, k, self.handling, position, static_load)?;
        let (vertical_stiffness, vertical_damping) = match &tyre {
            TyreLaw::Pac2002(p) => (p.vertical_stiffness, p.vertical_damping),
            TyreLaw::Linear(_) => (elastics.tyre_rate.unwrap_or(RIGID_TYRE_RATE), 0.0),
        };
        let spin_inertia = axle.wheel.spin_inertia.unwrap_or_else(|| {
            default_spin_inertia(elastics.unsprung_mass, axle.wheel.tyre_loaded_radius)
        });
        let [left, right] = self.tables;
        let has_bar = left.has_bar;
        let corner = |table: CornerTable, side| {
            let design_point = table.sample(0.0, 0.0);
            let centre = corner_table::vector(&design_point, corner_table::WHEEL_CENTRE)[0];
            let spin = corner_table::vector(&design_point, corner_table::SPIN_AXIS)[0].normalize();
            Corner {
                axle: position,
                side,
                unsprung_mass: elastics.unsprung_mass,
                spin_inertia,
                spring: SpringLaw::None,
                damper: elastics.damper.map(|d| DamperLaw {
                    bump: d.bump.unwrap_or(d.rate),
                    rebound: d.rebound.unwrap_or(d.rate),
                }),
                tyre: tyre.clone(),
                vertical_stiffness,
                vertical_damping,
                static_load,
                design_radial_length: radial_length(centre, spin),
                drive_share: self.drive_share,
                compliance,
                table,
            }
        };
        let corners = [corner(left, Side::Left), corner(right, Side::Right)];
        let bar = match elastics.arb {
            None => None,
            Some(arb) => Some(BarLaw {
                rate: arb.bar.torsional_rate(),
                share: match (arb.linkage, axle.actuation.bar_kind) {
                    (Some(_), _) | (None, crate::kinematics::BarKind::U) => 1.0,
                    (None, crate::kinematics::BarKind::T) => 0.5,
                },
                given_angle_per_travel: match arb.linkage {
                    Some(given) => Some(given.motion_ratio / given.lever_arm),
                    None if has_bar => None,
                    None => {
                        return Err(ModelError::Missing {
                            key: "arb_link_lower, arb_link_upper, arb_pivot (or the bar's lever_arm_mm and motion_ratio)",
                            what: "the anti-roll bar's linkage",
                        });
                    }
                },
            }),
        };
        let heave = elastics.heave_rate.map(|rate| {
            let ends = corners.each_ref().map(|c| {
                corner_table::vector(&c.table.sample(0.0, 0.0), corner_table::HEAVE_END)[0]
            });
            HeaveLaw {
                rate,
                free_length: (ends[0] - ends[1]).length(),
            }
        });
        Ok((corners, bar, heave))
    }
}

/// The axle's compliance offsets from the K&C rig at its static load (the compliant axle's
/// gradients; the all-rigid axle's are 0), `None` for an axle whose joints are all ideal. The
/// brake steer (F_x at the patch) stands for either sign of F_x.
fn compliance_offsets(
    design: &Design,
    axle: &AxleDesign,
    position: AxlePosition,
) -> Result<Option<super::contact::ComplianceOffsets>, ModelError> {
    if axle.compliance.is_rigid() {
        return Ok(None);
    }
    let rig = crate::compliance::KcAxle::from_design(design, position).map_err(|source| {
        ModelError::Compliance {
            axle: position.name(),
            source,
        }
    })?;
    let slopes = crate::compliance::kc_slopes(&rig);
    Ok(Some(super::contact::ComplianceOffsets {
        steer_per_lateral: slopes.compliance_steer.unwrap_or(0.0),
        steer_per_longitudinal: slopes.brake_steer.unwrap_or(0.0),
        steer_per_aligning: slopes.aligning_steer.unwrap_or(0.0),
        camber_per_lateral: slopes.compliance_camber.unwrap_or(0.0),
    }))
}

/// The share of the drive on the front axle: `front_drive_fraction` where both are driven,
/// else all on the driven one (none driven: the rear).
fn drive_split(front: Drive, rear: Drive, fraction: f64) -> f64 {
    match (front != Drive::None, rear != Drive::None) {
        (true, true) => fraction,
        (true, false) => 1.0,
        _ => 0.0,
    }
}

/// Distance from the wheel centre to the road (z = 0) along the wheel plane's downward radial
/// line, spin axis `spin` (unit).
pub fn radial_length(centre: DVec3, spin: DVec3) -> f64 {
    let down = radial_down(spin);
    centre.z / -down.z
}

/// The unit vector in the wheel plane (normal `spin`) pointing most steeply down.
pub fn radial_down(spin: DVec3) -> DVec3 {
    (-DVec3::Z + spin * spin.z).normalize()
}

/// The front axle's mean road-wheel steer per metre of rack at the design position (rad/m),
/// from the knuckles' yaw rate per rack (the constraint Jacobian's twist).
fn mean_steer_per_rack(front: &AxleModel) -> Result<f64, ModelError> {
    let options = crate::kinematics::SolveOptions::default();
    let reference = crate::kinematics::TravelReference::WheelCentre;
    let mut sum = 0.0;
    for (corner, side) in [(front.left(), "left"), (front.right(), "right")] {
        let state = corner
            .solve_design(reference, &options)
            .map_err(|e| ModelError::Table {
                axle: "front",
                source: TableError {
                    side,
                    travel_mm: 0.0,
                    rack_mm: 0.0,
                    source: e,
                },
            })?;
        // The yaw of a right corner solved in its left frame reads mirrored (−), and its rack
        // input is −r: the two signs cancel, so both read as the vehicle's.
        sum += state.per_rack.omega.z;
    }
    let rate = sum / 2.0;
    if rate.abs() < 1e-3 {
        return Err(ModelError::NoSteering { rate });
    }
    Ok(rate)
}

fn tyre_law(
    options: &ModelOptions,
    k: usize,
    handling: &crate::kinematics::HandlingSetup,
    position: AxlePosition,
    static_load: f64,
) -> Result<TyreLaw, ModelError> {
    if options.linear_tyres {
        return Ok(TyreLaw::Linear(LinearTyre {
            cornering_stiffness: if position == AxlePosition::Front {
                handling.front_cornering_stiffness
            } else {
                handling.rear_cornering_stiffness
            },
            camber_stiffness: handling.camber_stiffness,
            static_load,
        }));
    }
    options
        .tyres
        .clone()
        .or_else(|| options.axle_tyres[k].clone())
        .map(TyreLaw::Pac2002)
        .ok_or(ModelError::Missing {
            key: if position == AxlePosition::Front {
                "front.wheel.tyre_file (or --tyres FILE.tir, or --linear-tyres)"
            } else {
                "rear.wheel.tyre_file (or --tyres FILE.tir, or --linear-tyres)"
            },
            what: "a PAC2002 property file per axle",
        })
}
