//! Design files (TOML): reading, with errors that name the key and line, and writing.
//!
//! The format is documented in README.md ("Design files"). Lengths in mm, angles in degrees,
//! hardpoints as `[x, y, z]` for the LEFT corner in the ISO 8855 frame. Strict: unknown keys,
//! unknown or missing points, duplicated keys and non-finite numbers are errors.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use crate::kinematics::{
    ArbSpec, AxleDesign, AxleModel, AxlePosition, BarSpec, Brakes, DamperSpec, Design, Drive,
    ElasticSetup, HandlingSetup, Hardpoints, LowerMount, MassProperties, PitchSpec, SolveOptions,
    SpringSpec, Topology, TravelReference, Vehicle, WheelSetup,
};
use crate::units::{deg_to_rad, mm_to_m, point_mm_to_m, rad_to_deg};

use super::number::{format_decimal, format_mm};

/// Shear modulus of spring steel (GPa), when a bar does not give its own.
pub const STEEL_SHEAR_MODULUS_GPA: f64 = 79.3;

/// The format version this program reads and writes.
pub const FORMAT_VERSION: i64 = 1;

/// A design file that cannot be read. Lines are 1-based.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    #[error("line {line}: {message}")]
    Syntax { line: usize, message: String },
    #[error("line {line}: `{key}`: {message}")]
    Field {
        line: usize,
        key: String,
        message: String,
    },
    /// An axle that cannot be assembled or solved at its design position.
    #[error("{axle} axle{}: {message}{}", side.map_or(String::new(), |s| format!(", {s} corner")), point_lines(points))]
    Geometry {
        axle: &'static str,
        side: Option<&'static str>,
        message: String,
        /// The points the message names, with their lines.
        points: Vec<(String, usize)>,
    },
}

/// " (`lca_front` on line 12, `lca_outer` on line 14)", or nothing.
fn point_lines(points: &[(String, usize)]) -> String {
    if points.is_empty() {
        return String::new();
    }
    let list: Vec<String> = points
        .iter()
        .map(|(name, line)| format!("`{name}` on line {line}"))
        .collect();
    format!(" ({})", list.join(", "))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DesignFile {
    format_version: Spanned<i64>,
    name: String,
    vehicle: VehicleFile,
    handling: Option<HandlingFile>,
    front: Option<AxleFile>,
    rear: Option<AxleFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct VehicleFile {
    wheelbase_mm: Spanned<f64>,
    cg_height_mm: Spanned<f64>,
    front_brake_fraction: Spanned<f64>,
    front_drive_fraction: Spanned<f64>,
    mass_kg: Option<Spanned<f64>>,
    cg_x_mm: Option<Spanned<f64>>,
    pitch_gyradius_mm: Option<Spanned<f64>>,
    pitch_inertia_kg_m2: Option<Spanned<f64>>,
    roll_inertia_kg_m2: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct HandlingFile {
    speed_kph: Spanned<f64>,
    steering_ratio: Spanned<f64>,
    yaw_inertia_kg_m2: Spanned<f64>,
    roll_yaw_product_kg_m2: Option<Spanned<f64>>,
    front_cornering_stiffness_n_per_deg: Spanned<f64>,
    rear_cornering_stiffness_n_per_deg: Spanned<f64>,
    camber_stiffness_n_per_deg: Option<Spanned<f64>>,
    load_sensitivity: Option<Spanned<f64>>,
    front_steer_compliance_deg_per_kn: Option<Spanned<f64>>,
    rear_steer_compliance_deg_per_kn: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SpringFile {
    rate_n_per_mm: Option<Spanned<f64>>,
    wheel_rate_n_per_mm: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ArbFile {
    torsional_rate_nm_per_deg: Option<Spanned<f64>>,
    diameter_mm: Option<Spanned<f64>>,
    inner_diameter_mm: Option<Spanned<f64>>,
    active_length_mm: Option<Spanned<f64>>,
    shear_modulus_gpa: Option<Spanned<f64>>,
    lever_arm_mm: Spanned<f64>,
    motion_ratio: Spanned<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DamperFile {
    rate_n_s_per_m: Spanned<f64>,
    bump_n_s_per_m: Option<Spanned<f64>>,
    rebound_n_s_per_m: Option<Spanned<f64>>,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "snake_case")]
enum TopologyName {
    DoubleWishbone,
    Macpherson,
    FiveLink,
}

#[derive(Deserialize, Clone, Copy, Default)]
#[serde(rename_all = "snake_case")]
enum BrakesName {
    #[default]
    Outboard,
    Inboard,
}

#[derive(Deserialize, Clone, Copy, Default)]
#[serde(rename_all = "snake_case")]
enum DriveName {
    #[default]
    None,
    HalfShaft,
    SolidAxle,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "snake_case")]
enum MountName {
    Lca,
    Uca,
    Knuckle,
}

type PointTable = Spanned<BTreeMap<String, Spanned<Vec<f64>>>>;

/// The largest hardpoint coordinate accepted (mm), as for hardpoint tables: a typo of orders
/// of magnitude is an error, not a 1e9 mm point that no view or writer can handle.
const MAX_COORDINATE_MM: f64 = super::hardpoint_csv::MAX_COORDINATE_MM;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AxleFile {
    topology: TopologyName,
    #[serde(default)]
    brakes: BrakesName,
    #[serde(default)]
    drive: DriveName,
    steer_link: Option<Spanned<String>>,
    spring_lower_on: Option<MountName>,
    damper_lower_on: Option<MountName>,
    hardpoints: PointTable,
    right_hardpoints: Option<PointTable>,
    wheel: WheelFile,
    unsprung_mass_kg: Option<Spanned<f64>>,
    tyre_rate_n_per_mm: Option<Spanned<f64>>,
    spring: Option<Spanned<SpringFile>>,
    arb: Option<Spanned<ArbFile>>,
    damper: Option<Spanned<DamperFile>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WheelFile {
    static_camber_deg: Spanned<f64>,
    static_toe_deg: Spanned<f64>,
    tyre_loaded_radius_mm: Spanned<f64>,
}

/// Reads a design from TOML text and checks that every axle can be built.
///
/// # Errors
/// [`DesignError`] naming the key and line: a syntax error, an unknown key or point, a missing
/// point or field, a non-finite or out-of-range number, or an axle that cannot be assembled.
pub fn parse_design(text: &str) -> Result<Design, DesignError> {
    let file: DesignFile = toml::from_str(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        let message = e.message().trim().to_owned();
        match key_at(text, span.start) {
            Some(key) => DesignError::Field {
                line: line_of(text, span),
                key,
                message,
            },
            None => DesignError::Syntax {
                line: line_of(text, span),
                message,
            },
        }
    })?;
    let field = |span: Range<usize>, key: &str, message: String| DesignError::Field {
        line: line_of(text, span),
        key: key.to_owned(),
        message,
    };
    if *file.format_version.get_ref() != FORMAT_VERSION {
        return Err(field(
            file.format_version.span(),
            "format_version",
            format!(
                "this program reads version {FORMAT_VERSION}, the file is version {}",
                file.format_version.get_ref()
            ),
        ));
    }
    let number = |value: &Spanned<f64>, key: &str, range: Range<f64>| {
        let v = *value.get_ref();
        if !v.is_finite() {
            return Err(field(
                value.span(),
                key,
                format!("must be a finite number (got {v})"),
            ));
        }
        if !range.contains(&v) {
            return Err(field(
                value.span(),
                key,
                format!("{v} is outside {} to {}", range.start, range.end),
            ));
        }
        Ok(v)
    };
    let v = &file.vehicle;
    let vehicle = Vehicle {
        wheelbase: mm_to_m(number(
            &v.wheelbase_mm,
            "vehicle.wheelbase_mm",
            100.0..20_000.0,
        )?),
        cg_height: mm_to_m(number(
            &v.cg_height_mm,
            "vehicle.cg_height_mm",
            10.0..5_000.0,
        )?),
        front_brake_fraction: number(
            &v.front_brake_fraction,
            "vehicle.front_brake_fraction",
            0.0..1.000_001,
        )?,
        front_drive_fraction: number(
            &v.front_drive_fraction,
            "vehicle.front_drive_fraction",
            0.0..1.000_001,
        )?,
        mass: None,
        handling: None,
    };
    // Optional numbers: each finite and in range, named by its key when not.
    let optional = |value: &Option<Spanned<f64>>,
                    key: &str,
                    range: Range<f64>|
     -> Result<Option<f64>, DesignError> {
        value.as_ref().map(|v| number(v, key, range)).transpose()
    };
    const POSITIVE: Range<f64> = 1e-9..1e12;
    let mut vehicle = vehicle;
    if let Some(mass) = &v.mass_kg {
        let mass_kg = number(mass, "vehicle.mass_kg", POSITIVE)?;
        let cg_x = v.cg_x_mm.as_ref().ok_or_else(|| {
            field(
                mass.span(),
                "vehicle.cg_x_mm",
                "required with mass_kg: X of the sprung CG (negative, behind the front axle)"
                    .into(),
            )
        })?;
        let pitch = match (&v.pitch_gyradius_mm, &v.pitch_inertia_kg_m2) {
            (Some(k), None) => {
                PitchSpec::Gyradius(mm_to_m(number(k, "vehicle.pitch_gyradius_mm", POSITIVE)?))
            }
            (None, Some(i)) => {
                PitchSpec::Inertia(number(i, "vehicle.pitch_inertia_kg_m2", POSITIVE)?)
            }
            _ => {
                return Err(field(
                    mass.span(),
                    "vehicle.pitch_gyradius_mm",
                    "give one of pitch_gyradius_mm or pitch_inertia_kg_m2 with mass_kg".into(),
                ));
            }
        };
        vehicle.mass = Some(MassProperties {
            mass: mass_kg,
            cg_x: mm_to_m(number(cg_x, "vehicle.cg_x_mm", -20_000.0..20_000.0)?),
            pitch,
            roll_inertia: optional(
                &v.roll_inertia_kg_m2,
                "vehicle.roll_inertia_kg_m2",
                POSITIVE,
            )?,
        });
    }
    if let Some(h) = &file.handling {
        let per_deg = |v: f64| v.to_degrees();
        vehicle.handling = Some(HandlingSetup {
            speed: number(&h.speed_kph, "handling.speed_kph", 1.0..500.0)? / 3.6,
            steering_ratio: number(&h.steering_ratio, "handling.steering_ratio", 1.0..100.0)?,
            yaw_inertia: number(&h.yaw_inertia_kg_m2, "handling.yaw_inertia_kg_m2", POSITIVE)?,
            roll_yaw_product: optional(
                &h.roll_yaw_product_kg_m2,
                "handling.roll_yaw_product_kg_m2",
                -1e6..1e6,
            )?
            .unwrap_or(0.0),
            front_cornering_stiffness: per_deg(number(
                &h.front_cornering_stiffness_n_per_deg,
                "handling.front_cornering_stiffness_n_per_deg",
                POSITIVE,
            )?),
            rear_cornering_stiffness: per_deg(number(
                &h.rear_cornering_stiffness_n_per_deg,
                "handling.rear_cornering_stiffness_n_per_deg",
                POSITIVE,
            )?),
            camber_stiffness: per_deg(
                optional(
                    &h.camber_stiffness_n_per_deg,
                    "handling.camber_stiffness_n_per_deg",
                    0.0..1e9,
                )?
                .unwrap_or(0.0),
            ),
            load_sensitivity: optional(&h.load_sensitivity, "handling.load_sensitivity", 0.0..1.0)?
                .unwrap_or(0.0),
            front_steer_compliance: optional(
                &h.front_steer_compliance_deg_per_kn,
                "handling.front_steer_compliance_deg_per_kn",
                0.0..100.0,
            )?
            .unwrap_or(0.0)
            .to_radians()
                / 1e3,
            rear_steer_compliance: optional(
                &h.rear_steer_compliance_deg_per_kn,
                "handling.rear_steer_compliance_deg_per_kn",
                0.0..100.0,
            )?
            .unwrap_or(0.0)
            .to_radians()
                / 1e3,
        });
    }
    let vehicle = vehicle;
    let axle = |position: AxlePosition, file: &AxleFile| -> Result<AxleDesign, DesignError> {
        let prefix = position.name();
        let topology = match file.topology {
            TopologyName::DoubleWishbone => Topology::DoubleWishbone,
            TopologyName::Macpherson => Topology::MacPherson,
            TopologyName::FiveLink => Topology::FiveLink,
        };
        let points = |table: &PointTable, key: &str| -> Result<Hardpoints, DesignError> {
            let mut out = Hardpoints::default();
            for (name, value) in table.get_ref() {
                let key = format!("{prefix}.{key}.{name}");
                if !topology.knows_point(name) {
                    return Err(field(
                        value.span(),
                        &key,
                        format!(
                            "not a {} point; expected one of: {}",
                            topology.file_name(),
                            [topology.required_points(), topology.optional_points()]
                                .concat()
                                .join(", ")
                        ),
                    ));
                }
                let &[x, y, z] = value.get_ref().as_slice() else {
                    return Err(field(
                        value.span(),
                        &key,
                        format!(
                            "expected three coordinates [x, y, z] in mm, found {}",
                            value.get_ref().len()
                        ),
                    ));
                };
                let xyz = [x, y, z];
                if let Some(bad) = xyz.iter().find(|c| !c.is_finite()) {
                    return Err(field(
                        value.span(),
                        &key,
                        format!("must be finite (got {bad})"),
                    ));
                }
                if let Some(far) = xyz.iter().find(|c| c.abs() > MAX_COORDINATE_MM) {
                    return Err(field(
                        value.span(),
                        &key,
                        format!("{far} mm is beyond ±{MAX_COORDINATE_MM} mm"),
                    ));
                }
                out.set(name, point_mm_to_m(xyz));
            }
            Ok(out)
        };
        let hardpoints = points(&file.hardpoints, "hardpoints")?;
        if let Some(missing) = topology
            .required_points()
            .iter()
            .find(|name| hardpoints.get(name).is_none())
        {
            return Err(field(
                file.hardpoints.span(),
                &format!("{prefix}.hardpoints"),
                format!(
                    "missing point `{missing}` (a {} needs it)",
                    topology.file_name()
                ),
            ));
        }
        let right_overrides = match &file.right_hardpoints {
            Some(table) => points(table, "right_hardpoints")?,
            None => Hardpoints::default(),
        };
        let steer_link = match (&file.steer_link, topology) {
            (Some(link), Topology::FiveLink) => {
                let n = link
                    .get_ref()
                    .strip_prefix("link")
                    .and_then(|n| n.parse::<u8>().ok())
                    .filter(|n| (1..=5).contains(n));
                Some(n.ok_or_else(|| {
                    field(
                        link.span(),
                        &format!("{prefix}.steer_link"),
                        format!("must be link1 to link5 (got `{}`)", link.get_ref()),
                    )
                })?)
            }
            (None, Topology::FiveLink) => {
                return Err(field(
                    file.hardpoints.span(),
                    &format!("{prefix}.steer_link"),
                    "a five_link axle must name its steer (toe) link, e.g. steer_link = \"link5\""
                        .into(),
                ));
            }
            (Some(link), _) => {
                return Err(field(
                    link.span(),
                    &format!("{prefix}.steer_link"),
                    "only a five_link axle has a steer_link; the tie rod steers this one".into(),
                ));
            }
            (None, _) => None,
        };
        let mount = |name: Option<MountName>| match name {
            Some(MountName::Lca) => LowerMount::Lca,
            Some(MountName::Uca) => LowerMount::Uca,
            Some(MountName::Knuckle) => LowerMount::Knuckle,
            None => AxleDesign::default_lower_mount(topology),
        };
        let w = &file.wheel;
        let wheel = WheelSetup {
            static_camber: deg_to_rad(number(
                &w.static_camber_deg,
                &format!("{prefix}.wheel.static_camber_deg"),
                -30.0..30.0,
            )?),
            static_toe: deg_to_rad(number(
                &w.static_toe_deg,
                &format!("{prefix}.wheel.static_toe_deg"),
                -30.0..30.0,
            )?),
            tyre_loaded_radius: mm_to_m(number(
                &w.tyre_loaded_radius_mm,
                &format!("{prefix}.wheel.tyre_loaded_radius_mm"),
                50.0..2_000.0,
            )?),
        };
        let elastics = match &file.unsprung_mass_kg {
            None => {
                if let Some(span) = file
                    .spring
                    .as_ref()
                    .map(Spanned::span)
                    .or_else(|| file.arb.as_ref().map(Spanned::span))
                    .or_else(|| file.damper.as_ref().map(Spanned::span))
                {
                    return Err(field(
                        span,
                        &format!("{prefix}.unsprung_mass_kg"),
                        "required with springs, bars or dampers".into(),
                    ));
                }
                None
            }
            Some(unsprung) => {
                let key = |k: &str| format!("{prefix}.{k}");
                let spring = match &file.spring {
                    None => None,
                    Some(spring) => Some(
                        match (
                            &spring.get_ref().rate_n_per_mm,
                            &spring.get_ref().wheel_rate_n_per_mm,
                        ) {
                            (Some(r), None) => SpringSpec::AtSpring(
                                1e3 * number(r, &key("spring.rate_n_per_mm"), POSITIVE)?,
                            ),
                            (None, Some(r)) => SpringSpec::AtWheel(
                                1e3 * number(r, &key("spring.wheel_rate_n_per_mm"), POSITIVE)?,
                            ),
                            _ => {
                                return Err(field(
                                    spring.span(),
                                    &key("spring"),
                                    "give one of rate_n_per_mm or wheel_rate_n_per_mm".into(),
                                ));
                            }
                        },
                    ),
                };
                let arb = match &file.arb {
                    None => None,
                    Some(arb_span) => {
                        let arb = arb_span.get_ref();
                        let bar = match (&arb.torsional_rate_nm_per_deg, &arb.diameter_mm) {
                            (Some(rate), None) => BarSpec::Rate(
                                number(rate, &key("arb.torsional_rate_nm_per_deg"), POSITIVE)?
                                    .to_degrees(),
                            ),
                            (None, Some(d)) => {
                                let length = arb.active_length_mm.as_ref().ok_or_else(|| {
                                    field(
                                        d.span(),
                                        &key("arb.active_length_mm"),
                                        "required with diameter_mm".into(),
                                    )
                                })?;
                                BarSpec::Round {
                                    diameter: mm_to_m(number(
                                        d,
                                        &key("arb.diameter_mm"),
                                        POSITIVE,
                                    )?),
                                    inner_diameter: mm_to_m(
                                        optional(
                                            &arb.inner_diameter_mm,
                                            &key("arb.inner_diameter_mm"),
                                            0.0..1e6,
                                        )?
                                        .unwrap_or(0.0),
                                    ),
                                    active_length: mm_to_m(number(
                                        length,
                                        &key("arb.active_length_mm"),
                                        POSITIVE,
                                    )?),
                                    shear_modulus: 1e9
                                        * optional(
                                            &arb.shear_modulus_gpa,
                                            &key("arb.shear_modulus_gpa"),
                                            POSITIVE,
                                        )?
                                        .unwrap_or(STEEL_SHEAR_MODULUS_GPA),
                                }
                            }
                            _ => {
                                return Err(field(arb_span.span(), &key("arb"), "give one of torsional_rate_nm_per_deg or diameter_mm (with active_length_mm)".into()));
                            }
                        };
                        Some(ArbSpec {
                            bar,
                            lever_arm: mm_to_m(number(
                                &arb.lever_arm_mm,
                                &key("arb.lever_arm_mm"),
                                POSITIVE,
                            )?),
                            motion_ratio: number(
                                &arb.motion_ratio,
                                &key("arb.motion_ratio"),
                                POSITIVE,
                            )?,
                        })
                    }
                };
                let damper = match &file.damper {
                    None => None,
                    Some(d) => {
                        let d = d.get_ref();
                        Some(DamperSpec {
                            rate: number(
                                &d.rate_n_s_per_m,
                                &key("damper.rate_n_s_per_m"),
                                POSITIVE,
                            )?,
                            bump: optional(
                                &d.bump_n_s_per_m,
                                &key("damper.bump_n_s_per_m"),
                                POSITIVE,
                            )?,
                            rebound: optional(
                                &d.rebound_n_s_per_m,
                                &key("damper.rebound_n_s_per_m"),
                                POSITIVE,
                            )?,
                        })
                    }
                };
                Some(ElasticSetup {
                    unsprung_mass: number(unsprung, &key("unsprung_mass_kg"), POSITIVE)?,
                    tyre_rate: optional(
                        &file.tyre_rate_n_per_mm,
                        &key("tyre_rate_n_per_mm"),
                        POSITIVE,
                    )?
                    .map(|r| 1e3 * r),
                    spring,
                    arb,
                    damper,
                })
            }
        };
        Ok(AxleDesign {
            elastics,
            topology,
            brakes: match file.brakes {
                BrakesName::Outboard => Brakes::Outboard,
                BrakesName::Inboard => Brakes::Inboard,
            },
            drive: match file.drive {
                DriveName::None => Drive::None,
                DriveName::HalfShaft => Drive::HalfShaft,
                DriveName::SolidAxle => Drive::SolidAxle,
            },
            steer_link,
            spring_lower_on: mount(file.spring_lower_on),
            damper_lower_on: mount(file.damper_lower_on),
            hardpoints,
            right_overrides,
            wheel,
        })
    };
    let front = file
        .front
        .as_ref()
        .map(|a| axle(AxlePosition::Front, a))
        .transpose()?;
    let rear = file
        .rear
        .as_ref()
        .map(|a| axle(AxlePosition::Rear, a))
        .transpose()?;
    if front.is_none() && rear.is_none() {
        return Err(DesignError::Syntax {
            line: 1,
            message: "the design has no axle: add a [front] or [rear] table".into(),
        });
    }
    let design = Design {
        name: file.name,
        vehicle,
        front,
        rear,
    };
    // Assemble each axle and solve its design position: a zero-length link, coincident inner
    // points or a singular design position is reported with the lines of the points involved.
    for (position, axle_file) in [
        (AxlePosition::Front, file.front.as_ref()),
        (AxlePosition::Rear, file.rear.as_ref()),
    ] {
        let (Some(axle), Some(axle_file)) = (design.axle(position), axle_file) else {
            continue;
        };
        let geometry = |side: &'static str, message: String| DesignError::Geometry {
            axle: position.name(),
            side: Some(side),
            points: points_named_in(&message, axle_file, text),
            message,
        };
        let model = AxleModel::from_design(&design, position, axle)
            .map_err(|e| geometry(e.side, e.source.to_string()))?;
        for (side, corner) in [("left", &model.left), ("right", &model.right)] {
            corner
                .solve_design(TravelReference::WheelCentre, &SolveOptions::default())
                .map_err(|e| geometry(side, format!("the design position is singular: {e}")))?;
        }
    }
    Ok(design)
}

/// The points of an axle whose names a message mentions, with the line each is given on
/// (the left table first, then the right-side overrides).
fn points_named_in(message: &str, axle: &AxleFile, text: &str) -> Vec<(String, usize)> {
    let mut found: Vec<(String, usize)> = Vec::new();
    let tables = [Some(&axle.hardpoints), axle.right_hardpoints.as_ref()];
    for table in tables.into_iter().flatten() {
        for (name, value) in table.get_ref() {
            let mentioned = message.match_indices(name.as_str()).any(|(i, _)| {
                // Whole names only: `lca_front` must not match inside `xlca_front_2`.
                let before = message[..i].chars().next_back();
                let after = message[i + name.len()..].chars().next();
                let is_name_char =
                    |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
                !is_name_char(before) && !is_name_char(after)
            });
            if mentioned && !found.iter().any(|(n, _)| n == name) {
                found.push((name.clone(), line_of(text, value.span())));
            }
        }
    }
    found
}

/// Writes a design as TOML that [`parse_design`] reads back to an equal design (coordinates
/// to the nanometre, see [`format_mm`]).
pub fn write_design(design: &Design) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "format_version = {FORMAT_VERSION}");
    let _ = writeln!(out, "name = {}", toml_string(&design.name));
    let v = &design.vehicle;
    let _ = writeln!(out, "\n[vehicle]");
    let _ = writeln!(out, "wheelbase_mm = {}", format_mm(v.wheelbase));
    let _ = writeln!(out, "cg_height_mm = {}", format_mm(v.cg_height));
    let _ = writeln!(
        out,
        "front_brake_fraction = {}",
        format_decimal(v.front_brake_fraction)
    );
    let _ = writeln!(
        out,
        "front_drive_fraction = {}",
        format_decimal(v.front_drive_fraction)
    );
    if let Some(m) = &v.mass {
        let _ = writeln!(out, "mass_kg = {}", format_decimal(m.mass));
        let _ = writeln!(out, "cg_x_mm = {}", format_mm(m.cg_x));
        match m.pitch {
            PitchSpec::Gyradius(k) => {
                let _ = writeln!(out, "pitch_gyradius_mm = {}", format_mm(k));
            }
            PitchSpec::Inertia(i) => {
                let _ = writeln!(out, "pitch_inertia_kg_m2 = {}", format_decimal(i));
            }
        }
        if let Some(i) = m.roll_inertia {
            let _ = writeln!(out, "roll_inertia_kg_m2 = {}", format_decimal(i));
        }
    }
    if let Some(h) = &v.handling {
        let per_deg = |v: f64| format_decimal(v.to_radians());
        let _ = writeln!(out, "\n[handling]");
        let _ = writeln!(out, "speed_kph = {}", format_decimal(h.speed * 3.6));
        let _ = writeln!(out, "steering_ratio = {}", format_decimal(h.steering_ratio));
        let _ = writeln!(out, "yaw_inertia_kg_m2 = {}", format_decimal(h.yaw_inertia));
        let _ = writeln!(
            out,
            "roll_yaw_product_kg_m2 = {}",
            format_decimal(h.roll_yaw_product)
        );
        let _ = writeln!(
            out,
            "front_cornering_stiffness_n_per_deg = {}",
            per_deg(h.front_cornering_stiffness)
        );
        let _ = writeln!(
            out,
            "rear_cornering_stiffness_n_per_deg = {}",
            per_deg(h.rear_cornering_stiffness)
        );
        let _ = writeln!(
            out,
            "camber_stiffness_n_per_deg = {}",
            per_deg(h.camber_stiffness)
        );
        let _ = writeln!(
            out,
            "load_sensitivity = {}",
            format_decimal(h.load_sensitivity)
        );
        let _ = writeln!(
            out,
            "front_steer_compliance_deg_per_kn = {}",
            format_decimal((h.front_steer_compliance * 1e3).to_degrees())
        );
        let _ = writeln!(
            out,
            "rear_steer_compliance_deg_per_kn = {}",
            format_decimal((h.rear_steer_compliance * 1e3).to_degrees())
        );
    }
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let Some(axle) = design.axle(position) else {
            continue;
        };
        let p = position.name();
        let _ = writeln!(out, "\n[{p}]");
        let _ = writeln!(out, "topology = \"{}\"", axle.topology.file_name());
        let brakes = match axle.brakes {
            Brakes::Outboard => "outboard",
            Brakes::Inboard => "inboard",
        };
        let drive = match axle.drive {
            Drive::None => "none",
            Drive::HalfShaft => "half_shaft",
            Drive::SolidAxle => "solid_axle",
        };
        let _ = writeln!(out, "brakes = \"{brakes}\"\ndrive = \"{drive}\"");
        if let Some(n) = axle.steer_link {
            let _ = writeln!(out, "steer_link = \"link{n}\"");
        }
        let mount = |m: LowerMount| match m {
            LowerMount::Lca => "lca",
            LowerMount::Uca => "uca",
            LowerMount::Knuckle => "knuckle",
        };
        let _ = writeln!(out, "spring_lower_on = \"{}\"", mount(axle.spring_lower_on));
        if axle.topology != Topology::MacPherson {
            let _ = writeln!(out, "damper_lower_on = \"{}\"", mount(axle.damper_lower_on));
        }
        if let Some(e) = &axle.elastics {
            let _ = writeln!(
                out,
                "unsprung_mass_kg = {}",
                format_decimal(e.unsprung_mass)
            );
            if let Some(kt) = e.tyre_rate {
                let _ = writeln!(out, "tyre_rate_n_per_mm = {}", format_decimal(kt / 1e3));
            }
        }
        let table = |out: &mut String, name: &str, points: &Hardpoints| {
            let _ = writeln!(out, "\n[{p}.{name}]");
            for (point, xyz) in &points.0 {
                let _ = writeln!(
                    out,
                    "{point} = [{}, {}, {}]",
                    format_mm(xyz.x),
                    format_mm(xyz.y),
                    format_mm(xyz.z)
                );
            }
        };
        table(&mut out, "hardpoints", &axle.hardpoints);
        if !axle.right_overrides.0.is_empty() {
            table(&mut out, "right_hardpoints", &axle.right_overrides);
        }
        if let Some(e) = &axle.elastics {
            write_elastics(&mut out, p, e);
        }
        let w = &axle.wheel;
        let _ = writeln!(out, "\n[{p}.wheel]");
        let _ = writeln!(
            out,
            "static_camber_deg = {}",
            format_decimal(rad_to_deg(w.static_camber))
        );
        let _ = writeln!(
            out,
            "static_toe_deg = {}",
            format_decimal(rad_to_deg(w.static_toe))
        );
        let _ = writeln!(
            out,
            "tyre_loaded_radius_mm = {}",
            format_mm(w.tyre_loaded_radius)
        );
    }
    out
}

/// The spring, bar and damper tables of an axle.
fn write_elastics(out: &mut String, p: &str, e: &ElasticSetup) {
    let per_mm = |n_per_m: f64| format_decimal(n_per_m / 1e3);
    if let Some(spring) = e.spring {
        let _ = writeln!(out, "\n[{p}.spring]");
        match spring {
            SpringSpec::AtSpring(k) => {
                let _ = writeln!(out, "rate_n_per_mm = {}", per_mm(k));
            }
            SpringSpec::AtWheel(k) => {
                let _ = writeln!(out, "wheel_rate_n_per_mm = {}", per_mm(k));
            }
        }
    }
    if let Some(arb) = e.arb {
        let _ = writeln!(out, "\n[{p}.arb]");
        match arb.bar {
            BarSpec::Rate(rate) => {
                let _ = writeln!(
                    out,
                    "torsional_rate_nm_per_deg = {}",
                    format_decimal(rate.to_radians())
                );
            }
            BarSpec::Round {
                diameter,
                inner_diameter,
                active_length,
                shear_modulus,
            } => {
                let _ = writeln!(out, "diameter_mm = {}", format_mm(diameter));
                if inner_diameter > 0.0 {
                    let _ = writeln!(out, "inner_diameter_mm = {}", format_mm(inner_diameter));
                }
                let _ = writeln!(out, "active_length_mm = {}", format_mm(active_length));
                let _ = writeln!(
                    out,
                    "shear_modulus_gpa = {}",
                    format_decimal(shear_modulus / 1e9)
                );
            }
        }
        let _ = writeln!(out, "lever_arm_mm = {}", format_mm(arb.lever_arm));
        let _ = writeln!(out, "motion_ratio = {}", format_decimal(arb.motion_ratio));
    }
    if let Some(d) = e.damper {
        let _ = writeln!(out, "\n[{p}.damper]");
        let _ = writeln!(out, "rate_n_s_per_m = {}", format_decimal(d.rate));
        if let Some(b) = d.bump {
            let _ = writeln!(out, "bump_n_s_per_m = {}", format_decimal(b));
        }
        if let Some(r) = d.rebound {
            let _ = writeln!(out, "rebound_n_s_per_m = {}", format_decimal(r));
        }
    }
}

/// A TOML basic string.
fn toml_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// The dotted key whose value (or key) sits at byte `offset`: the `key =` on that line, under
/// the nearest `[table]` header above it (`vehicle.wheelbase_mm`), or the header itself. What the parser's own
/// messages (a wrong type, a duplicate key, a number that overflows, an unknown variant) lack.
fn key_at(text: &str, offset: usize) -> Option<String> {
    let offset = offset.min(text.len());
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let line = text.get(line_start..line_end)?;
    // A table header (`[front.wheels]`): the table is the key.
    if let Some(inner) = line.trim().strip_prefix('[') {
        let name = inner.trim_start_matches('[').split(']').next()?.trim();
        return (!name.is_empty()).then(|| name.to_owned());
    }
    let (key, _) = line.split_once('=')?;
    let key = key.trim().trim_matches('"');
    let is_key = |k: &str| {
        !k.is_empty()
            && k.chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
    };
    if !is_key(key) {
        return None;
    }
    let table = text[..line_start].lines().rev().find_map(|l| {
        let l = l.trim();
        let inner = l.strip_prefix('[')?.trim_start_matches('[');
        let (name, _) = inner.split_once(']')?;
        Some(name.trim().to_owned())
    });
    Some(match table {
        Some(table) if !table.is_empty() => format!("{table}.{key}"),
        _ => key.to_owned(),
    })
}

/// The 1-based line of a byte offset.
fn line_of(text: &str, span: Range<usize>) -> usize {
    let end = span.start.min(text.len());
    text.as_bytes()[..end]
        .iter()
        .filter(|b| **b == b'\n')
        .count()
        + 1
}
