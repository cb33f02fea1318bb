//! Paths into a design: `front.hardpoints.tierod_inner.z`, `rear.spring.rate_n_per_mm`,
//! `vehicle.cg_height_mm`, `front.bushings.lca_rear.radial_n_per_mm`. A path is the design
//! file's dotted key (README "Design files"), a hardpoint's coordinate being its point key plus
//! `.x`, `.y` or `.z`. It is resolved once, against a design, to a typed accessor with its unit
//! ([`DesignPath`]): what a study varies and what any future scripting addresses. Values go in
//! and out in the path's edge unit (mm, deg, N/mm, ...), converted through [`Unit`].

use crate::kinematics::{
    AxleDesign, AxlePosition, BarSpec, BushingRate, Design, ElasticSetup, HandlingSetup,
    MassProperties, MemberSpec, PitchSpec, PointId, Section, SpringSpec, SubframeElastic,
};
use crate::units::Unit;

/// A path that does not name a value of the design, with what exists where it went wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("`{path}`: {problem}{}", listing(prefix, choices))]
pub struct PathError {
    pub path: String,
    pub problem: String,
    /// The part of the path that resolved (`front.hardpoints`).
    pub prefix: String,
    /// What may follow it in this design.
    pub choices: Vec<String>,
}

/// "; front.hardpoints has: a, b", or nothing when there is nothing to list.
fn listing(prefix: &str, choices: &[String]) -> String {
    if choices.is_empty() {
        return String::new();
    }
    let at = if prefix.is_empty() {
        "the design"
    } else {
        prefix
    };
    format!("; {at} has: {}", choices.join(", "))
}

/// A resolved path: where its value lives and its unit.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignPath {
    text: String,
    target: Target,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Target {
    /// A number of a table (`FIELDS[index]`), of an axle's tables where `axle` is set.
    Field {
        index: usize,
        axle: Option<AxlePosition>,
    },
    /// One coordinate (0 = x, 1 = y, 2 = z) of a hardpoint; `right` for a right-side override.
    Point {
        axle: AxlePosition,
        right: bool,
        point: PointId,
        axis: usize,
    },
    /// One rate of the bushing at a hardpoint.
    Bushing {
        axle: AxlePosition,
        point: PointId,
        rate: BushingRate,
    },
    /// One number of a flexible subframe's member (`MEMBER_KEYS[key]`), `member` 0-based
    /// (the path says `members.1` for the first, as the file's errors count them).
    Member {
        axle: AxlePosition,
        member: usize,
        key: usize,
    },
}

/// A subframe member's numbers as paths name them: a tube's two, a general section's four,
/// then the material's three.
const MEMBER_KEYS: [(&str, Unit); 9] = [
    ("tube_od_mm", Unit::Mm),
    ("tube_wall_mm", Unit::Mm),
    ("area_mm2", Unit::Mm2),
    ("iy_mm4", Unit::Mm4),
    ("iz_mm4", Unit::Mm4),
    ("j_mm4", Unit::Mm4),
    ("e_gpa", Unit::Gpa),
    ("g_gpa", Unit::Gpa),
    ("density_kg_m3", Unit::Si("kg/m³")),
];

/// The keys a member has: its section's, then the material's.
fn member_keys(m: &MemberSpec) -> impl Iterator<Item = usize> {
    let section = match m.section {
        Section::Tube { .. } => 0..2,
        Section::General { .. } => 2..6,
    };
    section.chain(6..9)
}

/// The number `key` of a member (SI), where its section has it.
fn member_value(m: &mut MemberSpec, key: usize) -> Option<&mut f64> {
    match (&mut m.section, key) {
        (Section::Tube { outer, .. }, 0) => Some(outer),
        (Section::Tube { wall, .. }, 1) => Some(wall),
        (Section::General { area, .. }, 2) => Some(area),
        (Section::General { iy, .. }, 3) => Some(iy),
        (Section::General { iz, .. }, 4) => Some(iz),
        (Section::General { j, .. }, 5) => Some(j),
        (_, 6) => Some(&mut m.e),
        (_, 7) => Some(&mut m.g),
        (_, 8) => Some(&mut m.density),
        _ => None,
    }
}

/// A flexible subframe's members, where the axle has a frame.
fn frame_members(axle: &AxleDesign) -> &[MemberSpec] {
    match axle
        .compliance
        .subframe
        .as_ref()
        .and_then(|s| s.elastic.as_ref())
    {
        Some(SubframeElastic::Frame(f)) => &f.members,
        _ => &[],
    }
}

/// A number in one of the design's tables: its table (`vehicle`, `handling`, or an axle's:
/// `""` for the axle's own keys, `wheel`, `spring`, `arb`, `damper`), its key and unit, and how
/// to read and write it in SI (`None` where the design does not give it).
struct Field {
    table: &'static str,
    key: &'static str,
    unit: Unit,
    get: fn(&Design, AxlePosition) -> Option<f64>,
    set: fn(&mut Design, AxlePosition, f64) -> Option<()>,
}

fn mass(d: &Design) -> Option<&MassProperties> {
    d.vehicle.mass.as_ref()
}

fn mass_mut(d: &mut Design) -> Option<&mut MassProperties> {
    d.vehicle.mass.as_mut()
}

fn handling(d: &Design) -> Option<&HandlingSetup> {
    d.vehicle.handling.as_ref()
}

fn handling_mut(d: &mut Design) -> Option<&mut HandlingSetup> {
    d.vehicle.handling.as_mut()
}

fn elastics(d: &Design, p: AxlePosition) -> Option<&ElasticSetup> {
    d.axle(p)?.elastics.as_ref()
}

fn elastics_mut(d: &mut Design, p: AxlePosition) -> Option<&mut ElasticSetup> {
    d.axle_mut(p)?.elastics.as_mut()
}

fn axle_mut(d: &mut Design, p: AxlePosition) -> Option<&mut AxleDesign> {
    d.axle_mut(p)
}

/// The bar's round-bar dimensions, if it is given as one.
fn round_bar(d: &Design, p: AxlePosition) -> Option<[f64; 4]> {
    match elastics(d, p)?.arb?.bar {
        BarSpec::Round {
            diameter,
            inner_diameter,
            active_length,
            shear_modulus,
        } => Some([diameter, inner_diameter, active_length, shear_modulus]),
        BarSpec::Rate(_) => None,
    }
}

/// Sets one of the round bar's dimensions (0 diameter, 1 inner, 2 length, 3 modulus).
fn set_round_bar(d: &mut Design, p: AxlePosition, which: usize, v: f64) -> Option<()> {
    let arb = elastics_mut(d, p)?.arb.as_mut()?;
    match &mut arb.bar {
        BarSpec::Round {
            diameter,
            inner_diameter,
            active_length,
            shear_modulus,
        } => {
            *[diameter, inner_diameter, active_length, shear_modulus][which] = v;
            Some(())
        }
        BarSpec::Rate(_) => None,
    }
}

const RATIO: Unit = Unit::Si("");
const KG: Unit = Unit::Si("kg");
const KG_M2: Unit = Unit::Si("kg·m²");
const N_S_PER_M: Unit = Unit::Si("N·s/m");

/// A field whose value sits at one place of the design (read through `$get`, written
/// through `$set`, both place expressions that may use `?`).
/// The spring's rate in the form `$variant` of [`SpringSpec`]: absent when the design gives
/// it in another form.
macro_rules! spring_field {
    ($key:literal, $unit:expr, $variant:ident) => {
        Field {
            table: "spring",
            key: $key,
            unit: $unit,
            get: |d, p| match elastics(d, p)?.spring? {
                SpringSpec::$variant(k) => Some(k),
                _ => None,
            },
            set: |d, p, v| match elastics_mut(d, p)?.spring.as_mut()? {
                SpringSpec::$variant(k) => {
                    *k = v;
                    Some(())
                }
                _ => None,
            },
        }
    };
}

macro_rules! field {
    ($table:literal, $key:literal, $unit:expr, |$d:ident, $p:pat_param| $get:expr, $set:expr) => {
        Field {
            table: $table,
            key: $key,
            unit: $unit,
            get: |$d, $p| Some($get),
            set: |$d, $p, v| {
                $set = v;
                Some(())
            },
        }
    };
}

/// Every number a design can give, by table and key (the design file's names and units).
#[rustfmt::skip]
const FIELDS: &[Field] = &[
    field!("vehicle", "wheelbase_mm", Unit::Mm, |d, _| d.vehicle.wheelbase, d.vehicle.wheelbase),
    field!("vehicle", "cg_height_mm", Unit::Mm, |d, _| d.vehicle.cg_height, d.vehicle.cg_height),
    field!("vehicle", "front_brake_fraction", RATIO, |d, _| d.vehicle.front_brake_fraction, d.vehicle.front_brake_fraction),
    field!("vehicle", "front_drive_fraction", RATIO, |d, _| d.vehicle.front_drive_fraction, d.vehicle.front_drive_fraction),
    field!("vehicle", "mass_kg", KG, |d, _| mass(d)?.mass, mass_mut(d)?.mass),
    field!("vehicle", "cg_x_mm", Unit::Mm, |d, _| mass(d)?.cg_x, mass_mut(d)?.cg_x),
    Field {
        table: "vehicle",
        key: "pitch_gyradius_mm",
        unit: Unit::Mm,
        get: |d, _| match mass(d)?.pitch {
            PitchSpec::Gyradius(k) => Some(k),
            PitchSpec::Inertia(_) => None,
        },
        set: |d, _, v| match &mut mass_mut(d)?.pitch {
            PitchSpec::Gyradius(k) => {
                *k = v;
                Some(())
            }
            PitchSpec::Inertia(_) => None,
        },
    },
    Field {
        table: "vehicle",
        key: "pitch_inertia_kg_m2",
        unit: KG_M2,
        get: |d, _| match mass(d)?.pitch {
            PitchSpec::Inertia(i) => Some(i),
            PitchSpec::Gyradius(_) => None,
        },
        set: |d, _, v| match &mut mass_mut(d)?.pitch {
            PitchSpec::Inertia(i) => {
                *i = v;
                Some(())
            }
            PitchSpec::Gyradius(_) => None,
        },
    },
    Field {
        table: "vehicle",
        key: "roll_inertia_kg_m2",
        unit: KG_M2,
        get: |d, _| mass(d)?.roll_inertia,
        set: |d, _, v| {
            *mass_mut(d)?.roll_inertia.as_mut()? = v;
            Some(())
        },
    },
    field!("handling", "speed_kph", Unit::Kph, |d, _| handling(d)?.speed, handling_mut(d)?.speed),
    field!("handling", "steering_ratio", RATIO, |d, _| handling(d)?.steering_ratio, handling_mut(d)?.steering_ratio),
    field!("handling", "yaw_inertia_kg_m2", KG_M2, |d, _| handling(d)?.yaw_inertia, handling_mut(d)?.yaw_inertia),
    field!("handling", "roll_yaw_product_kg_m2", KG_M2, |d, _| handling(d)?.roll_yaw_product, handling_mut(d)?.roll_yaw_product),
    field!("handling", "front_cornering_stiffness_n_per_deg", Unit::NPerDeg, |d, _| handling(d)?.front_cornering_stiffness, handling_mut(d)?.front_cornering_stiffness),
    field!("handling", "rear_cornering_stiffness_n_per_deg", Unit::NPerDeg, |d, _| handling(d)?.rear_cornering_stiffness, handling_mut(d)?.rear_cornering_stiffness),
    field!("handling", "camber_stiffness_n_per_deg", Unit::NPerDeg, |d, _| handling(d)?.camber_stiffness, handling_mut(d)?.camber_stiffness),
    field!("handling", "load_sensitivity", RATIO, |d, _| handling(d)?.load_sensitivity, handling_mut(d)?.load_sensitivity),
    field!("handling", "front_steer_compliance_deg_per_kn", Unit::DegPerKn, |d, _| handling(d)?.front_steer_compliance, handling_mut(d)?.front_steer_compliance),
    field!("handling", "rear_steer_compliance_deg_per_kn", Unit::DegPerKn, |d, _| handling(d)?.rear_steer_compliance, handling_mut(d)?.rear_steer_compliance),
    field!("wheel", "static_camber_deg", Unit::Deg, |d, p| d.axle(p)?.wheel.static_camber, axle_mut(d, p)?.wheel.static_camber),
    field!("wheel", "static_toe_deg", Unit::Deg, |d, p| d.axle(p)?.wheel.static_toe, axle_mut(d, p)?.wheel.static_toe),
    field!("setup", "tie_rod_change_mm", Unit::Mm, |d, p| d.axle(p)?.setup.tie_rod, axle_mut(d, p)?.setup.tie_rod),
    // Shims need an upper arm, the pushrod's length a rocker: absent otherwise.
    Field {
        table: "setup",
        key: "camber_shim_mm",
        unit: Unit::Mm,
        get: |d, p| {
            let axle = d.axle(p)?;
            (axle.topology == crate::kinematics::Topology::DoubleWishbone).then_some(axle.setup.camber_shim)
        },
        set: |d, p, v| {
            let axle = axle_mut(d, p)?;
            (axle.topology == crate::kinematics::Topology::DoubleWishbone).then(|| axle.setup.camber_shim = v)
        },
    },
    Field {
        table: "setup",
        key: "pushrod_change_mm",
        unit: Unit::Mm,
        get: |d, p| {
            let axle = d.axle(p)?;
            axle.hardpoints.get(PointId::RockerPivot).map(|_| axle.setup.pushrod)
        },
        set: |d, p, v| {
            let axle = axle_mut(d, p)?;
            axle.hardpoints
                .get(PointId::RockerPivot)
                .map(|_| axle.setup.pushrod = v)
        },
    },
    field!("wheel", "tyre_loaded_radius_mm", Unit::Mm, |d, p| d.axle(p)?.wheel.tyre_loaded_radius, axle_mut(d, p)?.wheel.tyre_loaded_radius),
    field!("", "unsprung_mass_kg", KG, |d, p| elastics(d, p)?.unsprung_mass, elastics_mut(d, p)?.unsprung_mass),
    Field {
        table: "",
        key: "tyre_rate_n_per_mm",
        unit: Unit::NPerMm,
        get: |d, p| elastics(d, p)?.tyre_rate,
        set: |d, p, v| {
            *elastics_mut(d, p)?.tyre_rate.as_mut()? = v;
            Some(())
        },
    },
    spring_field!("rate_n_per_mm", Unit::NPerMm, AtSpring),
    spring_field!("wheel_rate_n_per_mm", Unit::NPerMm, AtWheel),
    spring_field!("torsion_bar_nm_per_deg", Unit::NmPerDeg, TorsionBar),
    field!("spring", "free_length_mm", Unit::Mm, |d, p| elastics(d, p)?.spring_free_length?, *elastics_mut(d, p)?.spring_free_length.as_mut()?),
    Field {
        table: "arb",
        key: "torsional_rate_nm_per_deg",
        unit: Unit::NmPerDeg,
        get: |d, p| match elastics(d, p)?.arb?.bar {
            BarSpec::Rate(r) => Some(r),
            BarSpec::Round { .. } => None,
        },
        set: |d, p, v| match &mut elastics_mut(d, p)?.arb.as_mut()?.bar {
            BarSpec::Rate(r) => {
                *r = v;
                Some(())
            }
            BarSpec::Round { .. } => None,
        },
    },
    Field {
        table: "arb",
        key: "diameter_mm",
        unit: Unit::Mm,
        get: |d, p| Some(round_bar(d, p)?[0]),
        set: |d, p, v| set_round_bar(d, p, 0, v),
    },
    Field {
        table: "arb",
        key: "inner_diameter_mm",
        unit: Unit::Mm,
        get: |d, p| Some(round_bar(d, p)?[1]),
        set: |d, p, v| set_round_bar(d, p, 1, v),
    },
    Field {
        table: "arb",
        key: "active_length_mm",
        unit: Unit::Mm,
        get: |d, p| Some(round_bar(d, p)?[2]),
        set: |d, p, v| set_round_bar(d, p, 2, v),
    },
    Field {
        table: "arb",
        key: "shear_modulus_gpa",
        unit: Unit::Gpa,
        get: |d, p| Some(round_bar(d, p)?[3]),
        set: |d, p, v| set_round_bar(d, p, 3, v),
    },
    field!("arb", "lever_arm_mm", Unit::Mm, |d, p| elastics(d, p)?.arb?.linkage?.lever_arm, elastics_mut(d, p)?.arb.as_mut()?.linkage.as_mut()?.lever_arm),
    field!("arb", "motion_ratio", RATIO, |d, p| elastics(d, p)?.arb?.linkage?.motion_ratio, elastics_mut(d, p)?.arb.as_mut()?.linkage.as_mut()?.motion_ratio),
    field!("heave", "rate_n_per_mm", Unit::NPerMm, |d, p| elastics(d, p)?.heave_rate?, *elastics_mut(d, p)?.heave_rate.as_mut()?),
    field!("damper", "rate_n_s_per_m", N_S_PER_M, |d, p| elastics(d, p)?.damper?.rate, elastics_mut(d, p)?.damper.as_mut()?.rate),
    Field {
        table: "damper",
        key: "bump_n_s_per_m",
        unit: N_S_PER_M,
        get: |d, p| elastics(d, p)?.damper?.bump,
        set: |d, p, v| {
            *elastics_mut(d, p)?.damper.as_mut()?.bump.as_mut()? = v;
            Some(())
        },
    },
    Field {
        table: "damper",
        key: "rebound_n_s_per_m",
        unit: N_S_PER_M,
        get: |d, p| elastics(d, p)?.damper?.rebound,
        set: |d, p, v| {
            *elastics_mut(d, p)?.damper.as_mut()?.rebound.as_mut()? = v;
            Some(())
        },
    },
];

/// The tables of an axle whose numbers are [`FIELDS`] (`""` being the axle's own keys).
const AXLE_TABLES: [&str; 5] = ["", "wheel", "spring", "arb", "damper"];

/// The coordinate keys of a point.
const AXES: [&str; 3] = ["x", "y", "z"];

/// A path being resolved, for its errors: the segments up to the one that fails, and what the
/// design has there.
struct Failing<'a> {
    path: &'a str,
    segments: &'a [&'a str],
}

impl Failing<'_> {
    /// The error at segment `depth`.
    fn at(&self, depth: usize, problem: &str, choices: Vec<String>) -> PathError {
        PathError {
            path: self.path.to_owned(),
            problem: problem.to_owned(),
            prefix: self.segments[..depth.min(self.segments.len())].join("."),
            choices,
        }
    }

    /// `rest` = `POINT.AXIS` after an axle's `hardpoints` (or `right_hardpoints`): a point the
    /// table gives and its coordinate's index.
    fn point(
        &self,
        axle: &AxleDesign,
        right: bool,
        rest: &[&str],
    ) -> Result<(PointId, usize), PathError> {
        let points = if right {
            &axle.right_overrides
        } else {
            &axle.hardpoints
        };
        let given = || points.iter().map(|(p, _)| p.name().to_owned()).collect();
        let [name, rest @ ..] = rest else {
            return Err(self.at(2, "a point and a coordinate follow", given()));
        };
        let point = PointId::from_name(name)
            .filter(|p| points.get(*p).is_some())
            .ok_or_else(|| self.at(2, "no such point", given()))?;
        let axis = match rest {
            [axis] => AXES.iter().position(|a| a == axis),
            _ => None,
        }
        .ok_or_else(|| self.at(3, "a coordinate follows", AXES.map(String::from).to_vec()))?;
        Ok((point, axis))
    }

    /// `rest` = `POINT.RATE` after an axle's `bushings`: a bushing the axle has and one of its
    /// form's rates.
    fn bushing(
        &self,
        axle: &AxleDesign,
        rest: &[&str],
    ) -> Result<(PointId, BushingRate), PathError> {
        let bushings = &axle.compliance.bushings;
        let given = || bushings.iter().map(|(p, _)| p.name().to_owned()).collect();
        let [name, rest @ ..] = rest else {
            return Err(self.at(2, "a bushing's point and a rate follow", given()));
        };
        let (point, bushing) = PointId::from_name(name)
            .and_then(|p| Some((p, axle.compliance.bushing(p)?)))
            .ok_or_else(|| self.at(2, "no bushing at such a point", given()))?;
        let key = rest.join(".");
        let rates = BushingRate::of(&bushing.form);
        let rate = *rates.iter().find(|r| r.path_key() == key).ok_or_else(|| {
            let keys = rates.iter().map(|r| r.path_key().into()).collect();
            self.at(3, "no such rate", keys)
        })?;
        Ok((point, rate))
    }

    /// `rest` = `N.KEY` after an axle's `subframe.members`: a member's index (from 0) and the
    /// index of its key in `MEMBER_KEYS`.
    fn member(&self, axle: &AxleDesign, rest: &[&str]) -> Result<(usize, usize), PathError> {
        let members = frame_members(axle);
        let numbers = || (1..=members.len()).map(|i| i.to_string()).collect();
        let [number, rest @ ..] = rest else {
            return Err(self.at(3, "a member's number and a key follow", numbers()));
        };
        let member = number
            .parse::<usize>()
            .ok()
            .filter(|n| (1..=members.len()).contains(n))
            .ok_or_else(|| self.at(3, "no such member", numbers()))?
            - 1;
        let keys = || member_keys(&members[member]);
        let key = keys()
            .find(|k| [MEMBER_KEYS[*k].0] == rest)
            .ok_or_else(|| {
                self.at(
                    4,
                    "no such number of the member",
                    keys().map(|k| MEMBER_KEYS[k].0.into()).collect(),
                )
            })?;
        Ok((member, key))
    }
}

impl DesignPath {
    /// Resolves `path` against `design`: the value must exist in it.
    ///
    /// # Errors
    /// [`PathError`] naming the first segment that does not resolve and listing what the
    /// design has there.
    pub fn resolve(path: &str, design: &Design) -> Result<DesignPath, PathError> {
        let segments: Vec<&str> = path.split('.').collect();
        let fail = Failing {
            path,
            segments: &segments,
        };
        let target = match segments.as_slice() {
            ["vehicle" | "handling", rest @ ..] => {
                let table = segments[0];
                let index = field_index(table, rest, design, None)
                    .map_err(|choices| fail.at(1, "no such number", choices))?;
                Target::Field { index, axle: None }
            }
            [axle @ ("front" | "rear"), rest @ ..] => {
                let position = if *axle == "front" {
                    AxlePosition::Front
                } else {
                    AxlePosition::Rear
                };
                let axle_design = design
                    .axle(position)
                    .ok_or_else(|| fail.at(0, "the design has no such axle", top_level(design)))?;
                match rest {
                    [table @ ("hardpoints" | "right_hardpoints"), rest @ ..] => {
                        let right = *table == "right_hardpoints";
                        let (point, axis) = fail.point(axle_design, right, rest)?;
                        Target::Point {
                            axle: position,
                            right,
                            point,
                            axis,
                        }
                    }
                    ["bushings", rest @ ..] => {
                        let (point, rate) = fail.bushing(axle_design, rest)?;
                        Target::Bushing {
                            axle: position,
                            point,
                            rate,
                        }
                    }
                    ["subframe", "members", rest @ ..] => {
                        let (member, key) = fail.member(axle_design, rest)?;
                        Target::Member {
                            axle: position,
                            member,
                            key,
                        }
                    }
                    [table, rest @ ..] if AXLE_TABLES[1..].contains(table) => {
                        let index = field_index(table, rest, design, Some(position))
                            .map_err(|choices| fail.at(2, "no such number", choices))?;
                        Target::Field {
                            index,
                            axle: Some(position),
                        }
                    }
                    keys => {
                        let index =
                            field_index("", keys, design, Some(position)).map_err(|_| {
                                fail.at(1, "no such table or number", axle_keys(design, position))
                            })?;
                        Target::Field {
                            index,
                            axle: Some(position),
                        }
                    }
                }
            }
            _ => return Err(fail.at(0, "no such table", top_level(design))),
        };
        Ok(DesignPath {
            text: path.to_owned(),
            target,
        })
    }

    /// The path as written.
    pub fn as_str(&self) -> &str {
        &self.text
    }

    /// The unit [`DesignPath::get`] and [`DesignPath::set`] use.
    pub fn unit(&self) -> Unit {
        match self.target {
            Target::Field { index, .. } => FIELDS[index].unit,
            Target::Point { .. } => Unit::Mm,
            Target::Bushing { rate, .. } => rate.unit(),
            Target::Member { key, .. } => MEMBER_KEYS[key].1,
        }
    }

    /// The value in `design`, in the path's unit; `None` where the design no longer gives it.
    pub fn get(&self, design: &Design) -> Option<f64> {
        let si = match self.target {
            Target::Field { index, axle } => {
                (FIELDS[index].get)(design, axle.unwrap_or(AxlePosition::Front))
            }
            Target::Point {
                axle,
                right,
                point,
                axis,
            } => {
                let a = design.axle(axle)?;
                let points = if right {
                    &a.right_overrides
                } else {
                    &a.hardpoints
                };
                Some(points.get(point)?[axis])
            }
            Target::Bushing { axle, point, rate } => {
                rate.get(&design.axle(axle)?.compliance.bushing(point)?.form)
            }
            Target::Member { axle, member, key } => {
                let mut m = frame_members(design.axle(axle)?).get(member)?.clone();
                member_value(&mut m, key).map(|v| *v)
            }
        }?;
        Some(self.unit().from_si(si))
    }

    /// Sets the value in `design` (given in the path's unit). Whether the result is a design
    /// that can be built is for the analysis to say, as for any edit.
    ///
    /// # Errors
    /// A value that is not finite, or a design that no longer gives it.
    pub fn set(&self, design: &mut Design, value: f64) -> Result<(), PathError> {
        let fail = |problem: String| PathError {
            path: self.text.clone(),
            problem,
            prefix: self.text.clone(),
            choices: Vec::new(),
        };
        if !value.is_finite() {
            return Err(fail(format!("{value} is not a finite number")));
        }
        let si = self.unit().to_si(value);
        let done = match self.target {
            Target::Field { index, axle } => {
                (FIELDS[index].set)(design, axle.unwrap_or(AxlePosition::Front), si)
            }
            Target::Point {
                axle,
                right,
                point,
                axis,
            } => design.axle_mut(axle).and_then(|a| {
                let points = if right {
                    &mut a.right_overrides
                } else {
                    &mut a.hardpoints
                };
                let mut p = points.get(point)?;
                p[axis] = si;
                points.set(point, p);
                Some(())
            }),
            Target::Bushing { axle, point, rate } => design.axle_mut(axle).and_then(|a| {
                let (_, bushing) = a
                    .compliance
                    .bushings
                    .iter_mut()
                    .find(|(p, _)| *p == point)?;
                *rate.get_mut(&mut bushing.form)? = si;
                Some(())
            }),
            Target::Member { axle, member, key } => design.axle_mut(axle).and_then(|a| {
                let Some(SubframeElastic::Frame(f)) = a
                    .compliance
                    .subframe
                    .as_mut()
                    .and_then(|s| s.elastic.as_mut())
                else {
                    return None;
                };
                *member_value(f.members.get_mut(member)?, key)? = si;
                Some(())
            }),
        };
        done.ok_or_else(|| fail("the design no longer gives this value".into()))
    }

    /// Every path `design` gives a value for, in file order.
    pub fn all(design: &Design) -> Vec<String> {
        let mut paths: Vec<String> = ["vehicle", "handling"]
            .iter()
            .flat_map(|table| field_keys(table, design, None))
            .map(|(table, key)| format!("{table}.{key}"))
            .collect();
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            let Some(axle) = design.axle(position) else {
                continue;
            };
            let p = position.name();
            for (table, points) in [
                ("hardpoints", &axle.hardpoints),
                ("right_hardpoints", &axle.right_overrides),
            ] {
                for (point, _) in points.iter() {
                    for axis in AXES {
                        paths.push(format!("{p}.{table}.{point}.{axis}"));
                    }
                }
            }
            for (point, bushing) in &axle.compliance.bushings {
                for rate in BushingRate::of(&bushing.form) {
                    paths.push(format!("{p}.bushings.{point}.{}", rate.path_key()));
                }
            }
            for (i, member) in frame_members(axle).iter().enumerate() {
                for key in member_keys(member) {
                    paths.push(format!(
                        "{p}.subframe.members.{}.{}",
                        i + 1,
                        MEMBER_KEYS[key].0
                    ));
                }
            }
            for table in AXLE_TABLES {
                for (table, key) in field_keys(table, design, Some(position)) {
                    paths.push(if table.is_empty() {
                        format!("{p}.{key}")
                    } else {
                        format!("{p}.{table}.{key}")
                    });
                }
            }
        }
        paths
    }
}

impl std::fmt::Display for DesignPath {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text)
    }
}

/// The keys of `table` the design gives a value for.
fn field_keys(
    table: &str,
    design: &Design,
    axle: Option<AxlePosition>,
) -> impl Iterator<Item = (&'static str, &'static str)> {
    let position = axle.unwrap_or(AxlePosition::Front);
    FIELDS
        .iter()
        .filter(move |f| f.table == table && (f.get)(design, position).is_some())
        .map(|f| (f.table, f.key))
        .collect::<Vec<_>>()
        .into_iter()
}

/// The field `rest` (one key) of `table`, or the keys the design gives there.
fn field_index(
    table: &str,
    rest: &[&str],
    design: &Design,
    axle: Option<AxlePosition>,
) -> Result<usize, Vec<String>> {
    let position = axle.unwrap_or(AxlePosition::Front);
    let found = match rest {
        [key] => FIELDS
            .iter()
            .position(|f| f.table == table && f.key == *key && (f.get)(design, position).is_some()),
        _ => None,
    };
    found.ok_or_else(|| {
        field_keys(table, design, axle)
            .map(|(_, key)| key.to_owned())
            .collect()
    })
}

/// What may start a path in `design`.
fn top_level(design: &Design) -> Vec<String> {
    let mut out = vec!["vehicle".to_owned()];
    if design.vehicle.handling.is_some() {
        out.push("handling".into());
    }
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        if design.axle(position).is_some() {
            out.push(position.name().into());
        }
    }
    out
}

/// What may follow an axle's name in `design`: its tables and its own numbers.
fn axle_keys(design: &Design, position: AxlePosition) -> Vec<String> {
    let mut out = vec!["hardpoints".to_owned()];
    if design
        .axle(position)
        .is_some_and(|a| !a.right_overrides.is_empty())
    {
        out.push("right_hardpoints".into());
    }
    if design
        .axle(position)
        .is_some_and(|a| !a.compliance.bushings.is_empty())
    {
        out.push("bushings".into());
    }
    for table in AXLE_TABLES {
        let keys: Vec<_> = field_keys(table, design, Some(position)).collect();
        if table.is_empty() {
            out.extend(keys.iter().map(|(_, k)| (*k).to_owned()));
        } else if !keys.is_empty() {
            out.push(table.to_owned());
        }
    }
    out
}
