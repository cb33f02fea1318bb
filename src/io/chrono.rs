//! Project Chrono vehicle suspension JSON (the `DoubleWishbone`, `MacPhersonStrut` and
//! `MultiLink` templates of Chrono::Vehicle) in and out.
//!
//! **Frame.** Chrono's vehicle frame is ISO 8855 like ours (X forward, Y left, Z up), in metres,
//! its points given for the left side and mirrored; a suspension file's origin is the
//! subsystem's own, wherever the vehicle file places it (typically on the axle near the wheel
//! centre height). Ours has Z = 0 on the ground and X = 0 at the front wheel centres. So a point
//! comes in as `ours = chrono + origin`, with `origin` putting the spindle (Chrono's wheel
//! centre) at the design's wheel-centre station and at the tyre's loaded radius above the
//! ground; it goes out as `chrono = ours − origin`, the origin taken from a template file where
//! one is given (so an imported file comes back point for point) or else putting the wheel
//! centre at the subsystem's origin in X and Z.
//!
//! **Names** (Chrono's → ours):
//!
//! | template | Chrono | ours |
//! |---|---|---|
//! | all | `Spindle/COM` | `wheel_center` |
//! | all | `Tierod/Location Chassis`, `Location Upright` | `tierod_inner`, `tierod_outer` (MultiLink: `link5_inner`, `link5_outer`, the toe link) |
//! | DoubleWishbone | `Upper Control Arm/Location Chassis Front`, `… Back`, `Location Upright` | `uca_front`, `uca_rear`, `uca_outer` |
//! | DoubleWishbone | `Lower Control Arm/…` | `lca_front`, `lca_rear`, `lca_outer` |
//! | DoubleWishbone | `Spring/Location Chassis`, `Location Arm`; `Shock/…` | `spring_upper`, `spring_lower` (on the lower arm); `damper_upper`, `damper_lower` |
//! | MacPhersonStrut | `Control Arm/…` | `lca_front`, `lca_rear`, `lca_outer` |
//! | MacPhersonStrut | `Shock/Location Chassis`, `Location Upright` | `strut_top`, `strut_lower` (the strut's axis) |
//! | MacPhersonStrut | `Spring/Location Chassis`, `Location Upright` | `spring_upper`, `spring_lower` |
//! | MultiLink | `Upper Arm/Location Chassis Front`, `… Back`, `Location Upright` | `link1_inner`, `link2_inner`, `link1_outer` = `link2_outer` |
//! | MultiLink | `Lateral/Location Chassis`, `Location Upright` | `link3_inner`, `link3_outer` |
//! | MultiLink | `Trailing Link/Location Chassis`, `Location Upright` | `link4_inner`, `link4_outer` |
//! | MultiLink | `Spring/Location Chassis`, `Location Link`; `Shock/…` | `spring_upper`, `spring_lower`; `damper_upper`, `damper_lower` (on the trailing link where they lie on its axis, else on the knuckle, said so) |
//!
//! `Camber Angle (deg)` and `Toe Angle (deg)` are the static camber and toe; a `Spring
//! Coefficient` (or the slope at zero of a `Spring Curve Data` table), `Free Length` and a
//! `Shock`'s `Damping Coefficient` are the spring rate, free length and damper rate. Masses and
//! inertias are Chrono's business: kept from a template on export, or estimated there (see
//! [`write_chrono`]).

use glam::DVec3;
use serde_json::{Map, Value, json};

use crate::kinematics::{
    ActuationSetup, AxleDesign, AxleModel, AxlePosition, BarLinkage, ComplianceSetup, DamperSpec,
    Design, Hardpoints, LowerMount, PointId, SetupAdjustments, SpringSpec, Topology,
};
use crate::units::{deg_to_rad, m_to_mm, rad_to_deg};

/// A Chrono file that cannot be read: the JSON pointer of the value (`/Lower Control
/// Arm/Location Upright`), or the line and column of a syntax error.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ChronoError {
    #[error("line {line}, column {column}: not JSON: {message}")]
    Syntax {
        line: usize,
        column: usize,
        message: String,
    },
    #[error("`{pointer}`: {message}")]
    At { pointer: String, message: String },
}

fn at(pointer: &str, message: impl Into<String>) -> ChronoError {
    ChronoError::At {
        pointer: pointer.to_owned(),
        message: message.into(),
    }
}

/// One value of the file by JSON pointer (RFC 6901: `/` separates keys, `~1` is `/`).
fn pointer_of(keys: &[&str]) -> String {
    keys.iter()
        .map(|k| format!("/{}", k.replace('~', "~0").replace('/', "~1")))
        .collect()
}

/// A suspension as a Chrono file gives it, in Chrono's frame (m).
#[derive(Clone, Debug, PartialEq)]
pub struct ChronoSuspension {
    pub name: String,
    pub topology: Topology,
    /// Points in the file's frame (m, ISO axes, its origin).
    pub points: Hardpoints,
    pub static_camber: f64,
    pub static_toe: f64,
    pub spring_rate: Option<f64>,
    pub spring_free_length: Option<f64>,
    pub damper_rate: Option<f64>,
    /// What the spring and damper sit on.
    pub spring_lower_on: LowerMount,
    /// What was not taken as it stood, in words (for the user).
    pub notes: Vec<String>,
}

/// The template's body names and which of our points each location is.
struct Locations {
    body: &'static str,
    keys: &'static [(&'static str, PointId)],
}

/// The lower arm's locations, as the DoubleWishbone's `Lower Control Arm` and the
/// MacPhersonStrut's `Control Arm` both give them.
const LOWER_ARM: &[(&str, PointId)] = &[
    ("Location Chassis Front", PointId::LcaFront),
    ("Location Chassis Back", PointId::LcaRear),
    ("Location Upright", PointId::LcaOuter),
];

/// The tie rod of the DoubleWishbone and MacPhersonStrut templates.
const TIE_ROD: Locations = Locations {
    body: "Tierod",
    keys: &[
        ("Location Chassis", PointId::TierodInner),
        ("Location Upright", PointId::TierodOuter),
    ],
};

fn template_locations(topology: Topology) -> &'static [Locations] {
    use PointId::*;
    match topology {
        Topology::DoubleWishbone => &[
            Locations {
                body: "Upper Control Arm",
                keys: &[
                    ("Location Chassis Front", UcaFront),
                    ("Location Chassis Back", UcaRear),
                    ("Location Upright", UcaOuter),
                ],
            },
            Locations {
                body: "Lower Control Arm",
                keys: LOWER_ARM,
            },
            TIE_ROD,
        ],
        Topology::MacPherson => &[
            Locations {
                body: "Control Arm",
                keys: LOWER_ARM,
            },
            TIE_ROD,
            Locations {
                body: "Shock",
                keys: &[
                    ("Location Chassis", StrutTop),
                    ("Location Upright", StrutLower),
                ],
            },
        ],
        Topology::FiveLink => &[
            Locations {
                body: "Upper Arm",
                keys: &[
                    ("Location Chassis Front", Link1Inner),
                    ("Location Chassis Back", Link2Inner),
                    ("Location Upright", Link1Outer),
                ],
            },
            Locations {
                body: "Lateral",
                keys: &[
                    ("Location Chassis", Link3Inner),
                    ("Location Upright", Link3Outer),
                ],
            },
            Locations {
                body: "Trailing Link",
                keys: &[
                    ("Location Chassis", Link4Inner),
                    ("Location Upright", Link4Outer),
                ],
            },
            Locations {
                body: "Tierod",
                keys: &[
                    ("Location Chassis", Link5Inner),
                    ("Location Upright", Link5Outer),
                ],
            },
        ],
    }
}

/// The Chrono template name of a topology.
pub fn template_name(topology: Topology) -> &'static str {
    match topology {
        Topology::DoubleWishbone => "DoubleWishbone",
        Topology::MacPherson => "MacPhersonStrut",
        Topology::FiveLink => "MultiLink",
    }
}

/// The spring's and shock's lower-end key in a template.
fn lower_key(topology: Topology) -> &'static str {
    match topology {
        Topology::DoubleWishbone => "Location Arm",
        Topology::MacPherson => "Location Upright",
        Topology::FiveLink => "Location Link",
    }
}

fn vector(root: &Value, keys: &[&str]) -> Result<DVec3, ChronoError> {
    let pointer = pointer_of(keys);
    let value = root
        .pointer(&pointer)
        .ok_or_else(|| at(&pointer, "missing (expected [x, y, z] in metres)"))?;
    let numbers: Option<Vec<f64>> = value
        .as_array()
        .map(|a| a.iter().map(Value::as_f64).collect::<Option<Vec<f64>>>())
        .unwrap_or(None);
    match numbers.as_deref() {
        Some([x, y, z]) if [x, y, z].iter().all(|v| v.is_finite() && v.abs() <= 100.0) => {
            Ok(DVec3::new(*x, *y, *z))
        }
        _ => Err(at(
            &pointer,
            format!("expected [x, y, z], three numbers in metres within ±100 m, found {value}"),
        )),
    }
}

fn number(root: &Value, keys: &[&str]) -> Result<Option<f64>, ChronoError> {
    let pointer = pointer_of(keys);
    match root.pointer(&pointer) {
        None => Ok(None),
        Some(v) => v
            .as_f64()
            .filter(|v| v.is_finite())
            .map(Some)
            .ok_or_else(|| at(&pointer, format!("expected a number, found {v}"))),
    }
}

/// Reads a Chrono suspension JSON file.
///
/// # Errors
/// [`ChronoError`]: a syntax error's line and column, or the JSON pointer of a missing or
/// malformed value, an unsupported template.
pub fn parse_chrono(text: &str) -> Result<ChronoSuspension, ChronoError> {
    suspension_of(&parse_json(text)?)
}

/// A Chrono file's JSON, or where its syntax breaks.
fn parse_json(text: &str) -> Result<Value, ChronoError> {
    serde_json::from_str(text).map_err(|e| ChronoError::Syntax {
        line: e.line(),
        column: e.column(),
        message: e.to_string(),
    })
}

/// The suspension a Chrono file's JSON describes (see [`parse_chrono`]).
fn suspension_of(root: &Value) -> Result<ChronoSuspension, ChronoError> {
    if !root.is_object() {
        return Err(at("", "expected an object with a \"Template\""));
    }
    let template = root
        .get("Template")
        .and_then(Value::as_str)
        .ok_or_else(|| at("/Template", "missing: the suspension template's name"))?;
    let topology = [
        Topology::DoubleWishbone,
        Topology::MacPherson,
        Topology::FiveLink,
    ]
    .into_iter()
    .find(|t| template_name(*t) == template)
    .ok_or_else(|| {
        at(
            "/Template",
            format!("`{template}`: expected DoubleWishbone, MacPhersonStrut or MultiLink"),
        )
    })?;
    let mut points = Hardpoints::default();
    points.set(PointId::WheelCenter, vector(root, &["Spindle", "COM"])?);
    for group in template_locations(topology) {
        for (key, id) in group.keys {
            points.set(*id, vector(root, &[group.body, key])?);
        }
    }
    if topology == Topology::FiveLink
        && let Some(p) = points.get(PointId::Link1Outer)
    {
        points.set(PointId::Link2Outer, p);
    }
    let mut notes = Vec::new();
    let mut spring_lower_on = AxleDesign::default_lower_mount(topology);
    let lower = lower_key(topology);
    for (body, upper, lower_id) in [
        ("Spring", PointId::SpringUpper, PointId::SpringLower),
        ("Shock", PointId::DamperUpper, PointId::DamperLower),
    ] {
        if root.get(body).is_none() || (topology == Topology::MacPherson && body == "Shock") {
            continue;
        }
        points.set(upper, vector(root, &[body, "Location Chassis"])?);
        points.set(lower_id, vector(root, &[body, lower])?);
    }
    if topology == Topology::FiveLink && points.get(PointId::SpringLower).is_some() {
        spring_lower_on = multilink_spring_mount(&points, &mut notes);
    }
    let spring_rate = match number(root, &["Spring", "Spring Coefficient"])? {
        Some(k) => Some(k),
        None => curve_slope(root, &["Spring", "Spring Curve Data"], &mut notes)?,
    };
    Ok(ChronoSuspension {
        name: root
            .get("Name")
            .and_then(Value::as_str)
            .unwrap_or(template)
            .to_owned(),
        topology,
        points,
        static_camber: deg_to_rad(number(root, &["Camber Angle (deg)"])?.unwrap_or(0.0)),
        static_toe: deg_to_rad(number(root, &["Toe Angle (deg)"])?.unwrap_or(0.0)),
        spring_rate,
        spring_free_length: number(root, &["Spring", "Free Length"])?,
        damper_rate: number(root, &["Shock", "Damping Coefficient"])?,
        spring_lower_on,
        notes,
    })
}

/// A MultiLink's spring sits on its trailing link (`link4`): there where it lies on the link's
/// axis (a ball-jointed rod spins freely, so only axis points move with it), else on the knuckle,
/// and a note says so.
fn multilink_spring_mount(points: &Hardpoints, notes: &mut Vec<String>) -> LowerMount {
    let (Some(inner), Some(outer), Some(spring)) = (
        points.get(PointId::Link4Inner),
        points.get(PointId::Link4Outer),
        points.get(PointId::SpringLower),
    ) else {
        return LowerMount::Knuckle;
    };
    let axis = outer - inner;
    let foot = inner + axis * ((spring - inner).dot(axis) / axis.length_squared());
    let off = (spring - foot).length();
    if off <= 1e-3 {
        LowerMount::Link(4)
    } else {
        notes.push(format!(
            "the spring and shock sit on the trailing link {:.0} mm off its axis; Hardpoint's links are ball-jointed rods whose spin is free, so they are mounted on the knuckle at the same points",
            m_to_mm(off)
        ));
        LowerMount::Knuckle
    }
}

/// The slope at zero deflection of a force–deflection table (N/m), by the two points around 0.
fn curve_slope(
    root: &Value,
    keys: &[&str],
    notes: &mut Vec<String>,
) -> Result<Option<f64>, ChronoError> {
    let pointer = pointer_of(keys);
    let Some(table) = root.pointer(&pointer) else {
        return Ok(None);
    };
    let rows: Option<Vec<(f64, f64)>> = table.as_array().and_then(|rows| {
        rows.iter()
            .map(|r| match r.as_array().map(Vec::as_slice) {
                Some([d, f]) => Some((d.as_f64()?, f.as_f64()?)),
                _ => None,
            })
            .collect()
    });
    let rows = rows.ok_or_else(|| at(&pointer, "expected [[deflection, force], ...]"))?;
    let below = rows.iter().rev().find(|r| r.0 < 0.0);
    let above = rows.iter().find(|r| r.0 > 0.0);
    match (below, above) {
        (Some(b), Some(a)) => {
            notes.push("the spring's curve is taken as its slope at zero deflection".into());
            Ok(Some((a.1 - b.1) / (a.0 - b.0)))
        }
        _ => Err(at(
            &pointer,
            "needs points on both sides of zero deflection",
        )),
    }
}

/// Where the Chrono file's origin lands in our frame: the spindle at `wheel_center_x`, the
/// tyre's loaded radius above the ground, on the centreline's side the file gives.
pub fn import_origin(
    suspension: &ChronoSuspension,
    wheel_center_x: f64,
    tyre_radius: f64,
) -> DVec3 {
    let spindle = suspension
        .points
        .get(PointId::WheelCenter)
        .unwrap_or_default();
    DVec3::new(wheel_center_x - spindle.x, 0.0, tyre_radius - spindle.z)
}

/// The suspension's points in our frame (`origin` from [`import_origin`]) and its set-up, into
/// `axle` (its topology, hardpoints, wheel angles, spring, damper replaced; overrides, the
/// optional mechanisms (rockers with their heave spring and torsion bar, bar points, half
/// shafts) and the bushings cleared: Chrono's templates join their bodies with
/// ideal joints, which is what the file describes).
pub fn apply_to_axle(suspension: &ChronoSuspension, origin: DVec3, axle: &mut AxleDesign) {
    axle.compliance = ComplianceSetup {
        static_load: axle.compliance.static_load,
        ..ComplianceSetup::default()
    };
    axle.actuation = ActuationSetup::default();
    // Another tool's points are the axle as set up: nothing to adjust on top of them.
    axle.setup = SetupAdjustments::default();
    axle.topology = suspension.topology;
    axle.hardpoints = suspension
        .points
        .iter()
        .map(|(id, p)| (id, p + origin))
        .collect();
    axle.right_overrides = Hardpoints::default();
    // Remembered so an export without a template gives the file's numbers back.
    axle.chrono_origin = Some(origin);
    axle.steer_link = (suspension.topology == Topology::FiveLink).then_some(5);
    axle.spring_lower_on = suspension.spring_lower_on;
    axle.damper_lower_on = suspension.spring_lower_on;
    axle.wheel.static_camber = suspension.static_camber;
    axle.wheel.static_toe = suspension.static_toe;
    if let Some(e) = axle.elastics.as_mut() {
        // The rockers went with the old linkage: their heave spring goes too, and a torsion
        // bar on the rocker axis becomes the file's coil (or nothing).
        e.heave_rate = None;
        if matches!(e.spring, Some(SpringSpec::TorsionBar(_))) {
            e.spring = None;
        }
        if let Some(k) = suspension.spring_rate {
            e.spring = Some(SpringSpec::AtSpring(k));
        }
        e.spring_free_length = suspension.spring_free_length.or(e.spring_free_length);
        if let Some(c) = suspension.damper_rate {
            e.damper = Some(DamperSpec {
                rate: c,
                bump: None,
                rebound: None,
            });
        }
    }
}

/// Why a Chrono suspension cannot be put into a design.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ImportError {
    /// The built-in design, whose axle a design without one borrows, does not read.
    #[error("the built-in design: {0}")]
    DefaultDesign(#[from] crate::io::DesignError),
    #[error("no {0} axle to import into")]
    NoAxle(&'static str),
    #[error("the tyre radius must be positive (got {radius_mm} mm)")]
    TyreRadius { radius_mm: f64 },
}

/// Puts a Chrono suspension into `design` at `position` (the axle there is replaced as
/// [`apply_to_axle`] says; a design without that axle gets the built-in design's, then
/// replaced): the spindle at the axle's station (X = 0 front, −wheelbase rear) and the tyre's
/// loaded radius (`tyre_radius`, default the axle's) above the ground.
///
/// # Errors
/// [`ImportError`]: a tyre radius that is not positive.
pub fn import_into(
    design: &mut Design,
    position: AxlePosition,
    suspension: &ChronoSuspension,
    tyre_radius: Option<f64>,
) -> Result<(), ImportError> {
    let station = match position {
        AxlePosition::Front => 0.0,
        AxlePosition::Rear => -design.vehicle.wheelbase,
    };
    if design.axle(position).is_none() {
        let template = super::presets::default_design()?.axle(position).cloned();
        match position {
            AxlePosition::Front => design.front = template,
            AxlePosition::Rear => design.rear = template,
        }
    }
    let snapshot = design.clone();
    let axle = design
        .axle_mut(position)
        .ok_or(ImportError::NoAxle(position.name()))?;
    let radius = tyre_radius.unwrap_or(axle.wheel.tyre_loaded_radius);
    if !(radius > 0.0 && radius.is_finite()) {
        return Err(ImportError::TyreRadius {
            radius_mm: m_to_mm(radius),
        });
    }
    axle.wheel.tyre_loaded_radius = radius;
    let bar = frozen_bar_linkage(&snapshot, position);
    let axle = design
        .axle_mut(position)
        .ok_or(ImportError::NoAxle(position.name()))?;
    apply_to_axle(suspension, import_origin(suspension, station, radius), axle);
    if let (Some(linkage), Some(arb)) = (bar, axle.elastics.as_mut().and_then(|e| e.arb.as_mut())) {
        arb.linkage = Some(linkage);
    }
    Ok(())
}

/// A bar given by its points (`arb_link_lower`, `arb_pivot`, …) loses them with the rest of the
/// old linkage on import (Chrono's templates have no bar); its lever and motion ratio as those
/// points gave them at the design position are kept as numbers, so the bar keeps its rate.
/// `None` where the bar is given by numbers already, or there is none.
fn frozen_bar_linkage(design: &Design, position: AxlePosition) -> Option<BarLinkage> {
    let axle = design.axle(position)?;
    let arb = axle.elastics?.arb?;
    if arb.linkage.is_some() {
        return None;
    }
    AxleModel::from_design(design, position, axle)
        .ok()?
        .bar_linkage(&arb)
}

/// Rounds metres to nine decimals (nanometres), so a value that came in as `-0.048` goes out
/// as `-0.048`, not as its sum with a rounding error.
fn nine_decimals(v: f64) -> f64 {
    let r = (v * 1e9).round() / 1e9;
    if r == 0.0 { 0.0 } else { r }
}

fn vector_json(p: DVec3) -> Value {
    json!([nine_decimals(p.x), nine_decimals(p.y), nine_decimals(p.z)])
}

/// Writes an axle as a Chrono suspension file. With `template` (a Chrono file of the same
/// template, say the one imported), its every other field is kept and its spindle fixes the
/// origin, so the imported points come back exactly; without one, the wheel centre is put at
/// the subsystem origin's X and Z and the bodies' masses and inertias are estimated from the
/// design's unsprung mass (spindle 30 %, upright 40 %, each arm or link the rest shared; COM at
/// the body's points' centroid; inertia of a 0.1 m-radius solid sphere, 2/5 m r²): Chrono
/// needs them to load the file, the kinematics do not use them.
///
/// # Errors
/// A template of another kind, or one without a spindle.
pub fn write_chrono(
    axle: &AxleDesign,
    name: &str,
    template: Option<&str>,
) -> Result<String, ChronoError> {
    let topology = axle.topology;
    let points = &axle.hardpoints;
    // Chrono's MultiLink joins links 1 and 2 at one upright point (its upper arm): an axle
    // whose two outer points differ cannot be written as one without moving a link.
    if topology == Topology::FiveLink
        && let (Some(a), Some(b)) = (
            points.get(PointId::Link1Outer),
            points.get(PointId::Link2Outer),
        )
        && (a - b).length() > 1e-9
    {
        return Err(at(
            "/Upper Arm/Location Upright",
            format!(
                "Chrono's MultiLink joins link1 and link2 at one upright point, but this axle's link1_outer and link2_outer are {:.1} mm apart: it cannot be written as a MultiLink without changing its geometry",
                m_to_mm((a - b).length())
            ),
        ));
    }
    // The template's JSON, parsed once: its fields kept, its spindle the frame, its spring
    // curve kept while the design has the curve's slope.
    let (mut root, origin, template_curve_rate) = template_root(axle, name, template)?;
    let local = |id: PointId| points.get(id).map(|p| p - origin);
    let Some(object) = root.as_object_mut() else {
        return Err(at("", "the template is not an object"));
    };
    let set_point = |object: &mut Map<String, Value>, body: &str, key: &str, p: Option<DVec3>| {
        if let Some(p) = p {
            let entry = object
                .entry(body.to_owned())
                .or_insert_with(|| Value::Object(Map::new()));
            if let Some(body) = entry.as_object_mut() {
                body.insert(key.to_owned(), vector_json(p));
            }
        }
    };
    object.insert("Template".into(), json!(template_name(topology)));
    object.insert(
        "Camber Angle (deg)".into(),
        json!(nine_decimals(rad_to_deg(axle.wheel.static_camber))),
    );
    object.insert(
        "Toe Angle (deg)".into(),
        json!(nine_decimals(rad_to_deg(axle.wheel.static_toe))),
    );
    set_point(object, "Spindle", "COM", local(PointId::WheelCenter));
    for group in template_locations(topology) {
        for (key, id) in group.keys {
            set_point(object, group.body, key, local(*id));
        }
    }
    let lower = lower_key(topology);
    set_point(
        object,
        "Spring",
        "Location Chassis",
        local(PointId::SpringUpper),
    );
    set_point(object, "Spring", lower, local(PointId::SpringLower));
    if topology != Topology::MacPherson {
        set_point(
            object,
            "Shock",
            "Location Chassis",
            local(PointId::DamperUpper),
        );
        set_point(object, "Shock", lower, local(PointId::DamperLower));
    }
    if let Some(e) = &axle.elastics {
        write_elastics(object, e, template_curve_rate);
    }
    let mut text = serde_json::to_string_pretty(&root).map_err(|e| at("", e.to_string()))?;
    text.push('\n');
    Ok(text)
}

/// The JSON to write into: the template's (its fields kept; its spindle the frame, and the
/// rate of its spring curve), or bodies estimated from the axle with the origin its import
/// remembered (else the wheel centre's X and Z on the centreline).
fn template_root(
    axle: &AxleDesign,
    name: &str,
    template: Option<&str>,
) -> Result<(Value, DVec3, Option<f64>), ChronoError> {
    let topology = axle.topology;
    let wc = axle
        .hardpoints
        .get(PointId::WheelCenter)
        .unwrap_or_default();
    let mut template_curve_rate = None;
    let (root, origin) = match template {
        Some(text) => {
            let root = parse_json(text)?;
            let t = suspension_of(&root)?;
            if t.topology != topology {
                return Err(at(
                    "/Template",
                    format!(
                        "the template is a {}, the axle a {}",
                        template_name(t.topology),
                        template_name(topology)
                    ),
                ));
            }
            let spindle = t.points.get(PointId::WheelCenter).unwrap_or_default();
            if root.pointer("/Spring/Spring Curve Data").is_some() {
                template_curve_rate = t.spring_rate;
            }
            (root, wc - spindle)
        }
        // Without a template: the origin the import remembered, else the wheel centre's X
        // and Z on the centreline.
        None => (
            estimated_bodies(axle, name),
            axle.chrono_origin.unwrap_or(DVec3::new(wc.x, 0.0, wc.z)),
        ),
    };
    Ok((root, origin, template_curve_rate))
}

/// The spring's rate and free length and the shock's damping: a template's curve stays while
/// the design keeps its slope at zero (the rate it was imported as); a changed rate replaces it
/// with a linear coefficient.
fn write_elastics(
    object: &mut Map<String, Value>,
    e: &crate::kinematics::ElasticSetup,
    template_curve_rate: Option<f64>,
) {
    let spring = object
        .entry("Spring".to_owned())
        .or_insert_with(|| Value::Object(Map::new()));
    // A template's curve stays while the design keeps its slope at zero (the rate it was
    // imported as); a changed rate replaces it with a linear coefficient.
    let kept_curve = match (e.spring, template_curve_rate) {
        (Some(SpringSpec::AtSpring(k)), Some(slope)) => (slope - k).abs() <= 1e-9 * slope.abs(),
        _ => false,
    };
    if let (Some(spring), Some(SpringSpec::AtSpring(k)), false) =
        (spring.as_object_mut(), e.spring, kept_curve)
    {
        spring.remove("Spring Curve Data");
        spring.insert("Spring Coefficient".into(), json!(k));
        if let Some(free) = e.spring_free_length {
            spring.insert("Free Length".into(), json!(nine_decimals(free)));
        }
    }
    if let Some(d) = e.damper {
        let shock = object
            .entry("Shock".to_owned())
            .or_insert_with(|| Value::Object(Map::new()));
        if let Some(shock) = shock.as_object_mut() {
            shock.insert("Damping Coefficient".into(), json!(d.rate));
        }
    }
}

/// The bodies Chrono needs, estimated (see [`write_chrono`]).
fn estimated_bodies(axle: &AxleDesign, name: &str) -> Value {
    let unsprung = axle.elastics.map_or(40.0, |e| e.unsprung_mass);
    let groups = template_locations(axle.topology);
    let arms = groups.iter().filter(|g| g.body != "Tierod").count().max(1) as f64;
    let body = |mass: f64, com: DVec3| {
        let i = 0.4 * mass * 0.01;
        json!({
            "Mass": nine_decimals(mass),
            "COM": vector_json(com),
            "Inertia": [nine_decimals(i), nine_decimals(i), nine_decimals(i)],
            "Radius": 0.02
        })
    };
    let wc = axle
        .hardpoints
        .get(PointId::WheelCenter)
        .unwrap_or_default();
    let origin = axle.chrono_origin.unwrap_or(DVec3::new(wc.x, 0.0, wc.z));
    let mut root = json!({
        "Name": name,
        "Type": "Suspension",
        "Template": template_name(axle.topology),
    });
    if let Some(object) = root.as_object_mut() {
        object.insert("Spindle".into(), {
            let mut s = body(0.3 * unsprung, wc - origin);
            s["Radius"] = json!(0.15);
            s["Width"] = json!(0.06);
            s
        });
        object.insert("Upright".into(), body(0.4 * unsprung, wc - origin));
        for group in groups.iter().filter(|g| g.body != "Tierod") {
            let located: Vec<DVec3> = group
                .keys
                .iter()
                .filter_map(|(_, id)| axle.hardpoints.get(*id))
                .collect();
            let com = located.iter().copied().sum::<DVec3>() / located.len().max(1) as f64;
            object.insert(group.body.into(), body(0.3 * unsprung / arms, com - origin));
        }
        if axle.topology == Topology::MacPherson {
            object.insert("Strut".into(), body(0.05 * unsprung, wc - origin));
        }
        object.insert("Axle".into(), json!({ "Inertia": 0.4 }));
    }
    root
}
