//! Design TOML → [`Design`], one small function per table. Each checks its numbers (finite, in
//! range) and converts them to SI through [`Unit`]; every error is a [`DesignError`] with the
//! line and dotted key of the value at fault.

use std::ops::Range;

use glam::DVec3;
use toml::Spanned;

use super::schema::{
    ArbFile, AxleFile, BrakesName, BushingFile, CurveValue, DamperFile, DesignFile, DriveName,
    HandlingFile, MemberFile, PointTable, RackName, SetupFile, SpringFile, SubframeFile,
    TopologyName, VectorValue, VehicleFile, WheelFile,
};
use super::{DesignError, FORMAT_VERSION, STEEL_SHEAR_MODULUS_GPA};
use crate::kinematics::ModelError;
use crate::kinematics::{
    ActuationSetup, ArbSpec, AxleDesign, AxleModel, AxlePosition, BarKind, BarLinkage, BarSpec,
    Brakes, BushingForm, BushingRate, BushingSpec, ComplianceSetup, CondensedSpec, DamperSpec,
    Design, Drive, ElasticSetup, FrameSpec, HandlingSetup, Hardpoints, LowerMount, MassProperties,
    MemberEnd, MemberSpec, Part, PitchSpec, PointId, STEEL, Section, SetupAdjustments,
    SolveOptions, SpringSpec, SubframeElastic, SubframeSpec, Topology, TravelReference, TyreSize,
    Vehicle, WheelSetup, static_tyre_load,
};
use crate::units::{MAX_COORDINATE_MM, Unit, m_to_mm, point_mm_to_m};

/// Any positive quantity (a mass, a rate, an inertia).
const POSITIVE: Range<f64> = 1e-9..1e12;

/// Reads a design from TOML text and checks that every axle can be built and solved at its
/// design position.
///
/// # Errors
/// [`DesignError`] naming the key and line: a syntax error, an unknown key or point, a missing
/// point or field, a non-finite or out-of-range number, or an axle that cannot be assembled.
pub fn parse_design(text: &str) -> Result<Design, DesignError> {
    let reader = Reader { text };
    let file: DesignFile = toml::from_str(text).map_err(|e| reader.toml_error(&e))?;
    if *file.format_version.get_ref() != FORMAT_VERSION {
        return Err(reader.error(
            file.format_version.span(),
            "format_version",
            format!(
                "this program reads version {FORMAT_VERSION}, the file is version {}",
                file.format_version.get_ref()
            ),
        ));
    }
    let mut vehicle = reader.vehicle(&file.vehicle)?;
    vehicle.handling = file
        .handling
        .as_ref()
        .map(|h| reader.handling(h))
        .transpose()?;
    let front = file
        .front
        .as_ref()
        .map(|a| reader.axle(AxlePosition::Front, a, &vehicle))
        .transpose()?;
    let rear = file
        .rear
        .as_ref()
        .map(|a| reader.axle(AxlePosition::Rear, a, &vehicle))
        .transpose()?;
    if front.is_none() && rear.is_none() {
        return Err(DesignError {
            file: None,
            line: 1,
            key: None,
            message: "the design has no axle".into(),
            expected: Some("a [front] or [rear] table".into()),
        });
    }
    let design = Design {
        name: file.name,
        vehicle,
        front,
        rear,
    };
    for (position, axle_file) in [
        (AxlePosition::Front, file.front.as_ref()),
        (AxlePosition::Rear, file.rear.as_ref()),
    ] {
        if let (Some(axle), Some(axle_file)) = (design.axle(position), axle_file) {
            reader.check_geometry(&design, position, axle, axle_file)?;
        }
    }
    Ok(design)
}

/// The text being read, for the lines and keys of errors.
struct Reader<'a> {
    text: &'a str,
}

impl Reader<'_> {
    /// An error at `span` about `key`.
    fn error(&self, span: Range<usize>, key: &str, message: String) -> DesignError {
        DesignError {
            file: None,
            line: line_of(self.text, span),
            key: Some(key.to_owned()),
            message,
            expected: None,
        }
    }

    /// [`Reader::error`] with the form the key expects.
    fn expected(
        &self,
        span: Range<usize>,
        key: &str,
        message: String,
        expected: &str,
    ) -> DesignError {
        DesignError {
            expected: Some(expected.to_owned()),
            ..self.error(span, key, message)
        }
    }

    /// What the TOML parser or serde reported, with the key at its position where there is one.
    fn toml_error(&self, e: &toml::de::Error) -> DesignError {
        let span = e.span().unwrap_or(0..0);
        DesignError {
            file: None,
            line: line_of(self.text, span.clone()),
            key: key_at(self.text, span.start),
            message: e.message().trim().to_owned(),
            expected: None,
        }
    }

    /// A finite number in `range` (edge units), converted to SI by `unit`.
    fn number(
        &self,
        value: &Spanned<f64>,
        key: &str,
        range: Range<f64>,
        unit: Unit,
    ) -> Result<f64, DesignError> {
        let v = *value.get_ref();
        if !v.is_finite() {
            return Err(self.error(
                value.span(),
                key,
                format!("must be a finite number (got {v})"),
            ));
        }
        if !range.contains(&v) {
            return Err(self.error(
                value.span(),
                key,
                format!(
                    "{} is outside the allowed range: at least {}, below {}",
                    super::super::number::readable(v),
                    super::super::number::readable(range.start),
                    super::super::number::readable(range.end)
                ),
            ));
        }
        Ok(unit.to_si(v))
    }

    /// [`Reader::number`] for an optional key.
    fn optional(
        &self,
        value: &Option<Spanned<f64>>,
        key: &str,
        range: Range<f64>,
        unit: Unit,
    ) -> Result<Option<f64>, DesignError> {
        value
            .as_ref()
            .map(|v| self.number(v, key, range, unit))
            .transpose()
    }

    /// `[vehicle]`: wheelbase, CG height, brake and drive split, and the sprung mass if given.
    fn vehicle(&self, v: &VehicleFile) -> Result<Vehicle, DesignError> {
        let ratio = Unit::Si("");
        Ok(Vehicle {
            wheelbase: self.number(
                &v.wheelbase_mm,
                "vehicle.wheelbase_mm",
                100.0..20_000.0,
                Unit::Mm,
            )?,
            cg_height: self.number(
                &v.cg_height_mm,
                "vehicle.cg_height_mm",
                10.0..5_000.0,
                Unit::Mm,
            )?,
            front_brake_fraction: self.number(
                &v.front_brake_fraction,
                "vehicle.front_brake_fraction",
                0.0..1.000_001,
                ratio,
            )?,
            front_drive_fraction: self.number(
                &v.front_drive_fraction,
                "vehicle.front_drive_fraction",
                0.0..1.000_001,
                ratio,
            )?,
            mass: v.mass_kg.as_ref().map(|m| self.mass(v, m)).transpose()?,
            handling: None,
        })
    }

    /// The sprung mass keys of `[vehicle]`, given `mass_kg`.
    fn mass(&self, v: &VehicleFile, mass: &Spanned<f64>) -> Result<MassProperties, DesignError> {
        let kg_m2 = Unit::Si("kg·m²");
        let mass_kg = self.number(mass, "vehicle.mass_kg", POSITIVE, Unit::Si("kg"))?;
        let cg_x = v.cg_x_mm.as_ref().ok_or_else(|| {
            self.error(
                mass.span(),
                "vehicle.cg_x_mm",
                "required with mass_kg: X of the sprung CG (negative, behind the front axle)"
                    .into(),
            )
        })?;
        let pitch = match (&v.pitch_gyradius_mm, &v.pitch_inertia_kg_m2) {
            (Some(k), None) => PitchSpec::Gyradius(self.number(
                k,
                "vehicle.pitch_gyradius_mm",
                POSITIVE,
                Unit::Mm,
            )?),
            (None, Some(i)) => PitchSpec::Inertia(self.number(
                i,
                "vehicle.pitch_inertia_kg_m2",
                POSITIVE,
                kg_m2,
            )?),
            _ => {
                return Err(self.error(
                    mass.span(),
                    "vehicle.pitch_gyradius_mm",
                    "give one of pitch_gyradius_mm or pitch_inertia_kg_m2 with mass_kg".into(),
                ));
            }
        };
        Ok(MassProperties {
            mass: mass_kg,
            cg_x: self.number(cg_x, "vehicle.cg_x_mm", -20_000.0..20_000.0, Unit::Mm)?,
            pitch,
            roll_inertia: self.optional(
                &v.roll_inertia_kg_m2,
                "vehicle.roll_inertia_kg_m2",
                POSITIVE,
                kg_m2,
            )?,
        })
    }

    /// `[handling]`: speed, steering ratio, inertias, tyre stiffnesses, compliances.
    fn handling(&self, h: &HandlingFile) -> Result<HandlingSetup, DesignError> {
        let kg_m2 = Unit::Si("kg·m²");
        let ratio = Unit::Si("");
        Ok(HandlingSetup {
            speed: self.number(&h.speed_kph, "handling.speed_kph", 1.0..500.0, Unit::Kph)?,
            steering_ratio: self.number(
                &h.steering_ratio,
                "handling.steering_ratio",
                1.0..100.0,
                ratio,
            )?,
            yaw_inertia: self.number(
                &h.yaw_inertia_kg_m2,
                "handling.yaw_inertia_kg_m2",
                POSITIVE,
                kg_m2,
            )?,
            roll_yaw_product: self
                .optional(
                    &h.roll_yaw_product_kg_m2,
                    "handling.roll_yaw_product_kg_m2",
                    -1e6..1e6,
                    kg_m2,
                )?
                .unwrap_or(0.0),
            front_cornering_stiffness: self.number(
                &h.front_cornering_stiffness_n_per_deg,
                "handling.front_cornering_stiffness_n_per_deg",
                POSITIVE,
                Unit::NPerDeg,
            )?,
            rear_cornering_stiffness: self.number(
                &h.rear_cornering_stiffness_n_per_deg,
                "handling.rear_cornering_stiffness_n_per_deg",
                POSITIVE,
                Unit::NPerDeg,
            )?,
            camber_stiffness: self
                .optional(
                    &h.camber_stiffness_n_per_deg,
                    "handling.camber_stiffness_n_per_deg",
                    0.0..1e9,
                    Unit::NPerDeg,
                )?
                .unwrap_or(0.0),
            load_sensitivity: self
                .optional(
                    &h.load_sensitivity,
                    "handling.load_sensitivity",
                    0.0..1.0,
                    ratio,
                )?
                .unwrap_or(0.0),
            front_steer_compliance: self
                .optional(
                    &h.front_steer_compliance_deg_per_kn,
                    "handling.front_steer_compliance_deg_per_kn",
                    0.0..100.0,
                    Unit::DegPerKn,
                )?
                .unwrap_or(0.0),
            rear_steer_compliance: self
                .optional(
                    &h.rear_steer_compliance_deg_per_kn,
                    "handling.rear_steer_compliance_deg_per_kn",
                    0.0..100.0,
                    Unit::DegPerKn,
                )?
                .unwrap_or(0.0),
        })
    }

    /// `[front]` or `[rear]` with its sub-tables.
    fn axle(
        &self,
        position: AxlePosition,
        file: &AxleFile,
        vehicle: &Vehicle,
    ) -> Result<AxleDesign, DesignError> {
        let prefix = position.name();
        let topology = match file.topology {
            TopologyName::DoubleWishbone => Topology::DoubleWishbone,
            TopologyName::Macpherson => Topology::MacPherson,
            TopologyName::FiveLink => Topology::FiveLink,
        };
        let subframe = file
            .subframe
            .as_ref()
            .map(|sf| self.subframe(sf, prefix, topology))
            .transpose()?;
        let mounts = subframe.as_ref().map_or(&[][..], |s| s.mounts.as_slice());
        let (hardpoints, right_overrides) = self.axle_points(file, prefix, topology, mounts)?;
        let default_mount = AxleDesign::default_lower_mount(topology);
        let mount = |name: &Option<Spanned<String>>, key: &str, default| {
            self.mount(name, &format!("{prefix}.{key}"), default)
        };
        let actuation = self.actuation(file, prefix)?;
        let compliance = self.compliance(file, prefix, topology, &hardpoints, subframe)?;
        let elastics = self.elastics(file, prefix, &hardpoints)?;
        let tyre_load = static_tyre_load(vehicle, position, elastics.as_ref(), &compliance)
            .zip(elastics.and_then(|e| e.tyre_rate));
        let chrono_origin = file
            .chrono
            .as_ref()
            .map(|c| {
                self.coordinates(
                    &c.get_ref().origin_mm,
                    &format!("{prefix}.chrono.origin_mm"),
                )
            })
            .transpose()?;
        let tyre_file = self.tyre_file(file, prefix)?;
        let axle = AxleDesign {
            chrono_origin,
            tyre_file,
            compliance,
            steer_link: self.steer_link(file, prefix, topology)?,
            wheel: self.wheel(&file.wheel, prefix, tyre_load)?,
            elastics,
            setup: file
                .setup
                .as_ref()
                .map(|s| self.setup(s, prefix, topology, &hardpoints))
                .transpose()?
                .unwrap_or_default(),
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
            spring_lower_on: mount(&file.spring_lower_on, "spring_lower_on", default_mount)?,
            damper_lower_on: mount(&file.damper_lower_on, "damper_lower_on", default_mount)?,
            actuation,
            hardpoints,
            right_overrides,
        };
        self.check_frame(&axle, file, prefix)?;
        Ok(axle)
    }

    /// An axle's `hardpoints` (every point its topology needs) and `right_hardpoints`.
    fn axle_points(
        &self,
        file: &AxleFile,
        prefix: &str,
        topology: Topology,
        mounts: &[PointId],
    ) -> Result<(Hardpoints, Hardpoints), DesignError> {
        let hardpoints = self.points(
            &file.hardpoints,
            &format!("{prefix}.hardpoints"),
            topology,
            mounts,
        )?;
        if let Some(missing) = topology
            .required_points()
            .iter()
            .find(|id| hardpoints.get(**id).is_none())
        {
            return Err(self.error(
                file.hardpoints.span(),
                &format!("{prefix}.hardpoints"),
                format!(
                    "missing point `{missing}` (a {} needs it)",
                    topology.file_name()
                ),
            ));
        }
        let right_overrides = match &file.right_hardpoints {
            Some(table) => self.points(
                table,
                &format!("{prefix}.right_hardpoints"),
                topology,
                mounts,
            )?,
            None => Hardpoints::default(),
        };
        Ok((hardpoints, right_overrides))
    }

    /// Where the pushrod and the bar's drop link sit, and the bar's kind (`arb_type`).
    fn actuation(&self, file: &AxleFile, prefix: &str) -> Result<ActuationSetup, DesignError> {
        let mount = |name: &Option<Spanned<String>>, key: &str, default| {
            self.mount(name, &format!("{prefix}.{key}"), default)
        };
        Ok(ActuationSetup {
            pushrod_on: mount(&file.pushrod_on, "pushrod_on", LowerMount::Lca)?,
            arb_link_on: mount(&file.arb_link_on, "arb_link_on", LowerMount::Lca)?,
            bar_kind: match &file.arb_type {
                None => BarKind::U,
                Some(t) => match t.get_ref().as_str() {
                    "u" => BarKind::U,
                    "t" => BarKind::T,
                    other => {
                        return Err(self.error(
                            t.span(),
                            &format!("{prefix}.arb_type"),
                            format!("must be \"u\" (U-bar) or \"t\" (T-bar), got `{other}`"),
                        ));
                    }
                },
            },
        })
    }

    /// `[axle.wheel] tyre_file`: a property file's path, not empty, where given.
    fn tyre_file(&self, file: &AxleFile, prefix: &str) -> Result<Option<String>, DesignError> {
        let key = |k: &str| format!("{prefix}.wheel.{k}");
        Ok(match &file.wheel.get_ref().tyre_file {
            Some(name) if name.get_ref().trim().is_empty() => {
                return Err(self.expected(
                    name.span(),
                    &key("tyre_file"),
                    "is empty".to_owned(),
                    "a property file's path relative to the design, e.g. \"tyres/front.tir\"",
                ));
            }
            Some(name) => Some(name.get_ref().clone()),
            None => None,
        })
    }

    /// A `hardpoints` or `right_hardpoints` table: points of the topology, three finite
    /// coordinates each within ±[`MAX_COORDINATE_MM`].
    fn points(
        &self,
        table: &PointTable,
        table_key: &str,
        topology: Topology,
        mounts: &[PointId],
    ) -> Result<Hardpoints, DesignError> {
        let mut out = Hardpoints::default();
        for (name, value) in table.get_ref() {
            let key = format!("{table_key}.{name}");
            let known = PointId::from_name(name)
                .filter(|id| topology.knows_point(*id) || mounts.contains(id));
            let Some(id) = known else {
                let names: Vec<&str> = topology
                    .points()
                    .iter()
                    .chain(mounts)
                    .map(|p| p.name())
                    .collect();
                return Err(self.error(
                    value.span(),
                    &key,
                    format!(
                        "not a {} point; expected one of: {}",
                        topology.file_name(),
                        names.join(", ")
                    ),
                ));
            };
            out.set(id, self.coordinates(value, &key)?);
        }
        Ok(out)
    }

    /// A point `[x, y, z]` in mm: three finite coordinates within ±[`MAX_COORDINATE_MM`].
    fn coordinates(&self, value: &Spanned<Vec<f64>>, key: &str) -> Result<DVec3, DesignError> {
        let &[x, y, z] = value.get_ref().as_slice() else {
            return Err(self.expected(
                value.span(),
                key,
                format!("found {} coordinates", value.get_ref().len()),
                "three coordinates [x, y, z] in mm",
            ));
        };
        let xyz = [x, y, z];
        if let Some(bad) = xyz.iter().find(|c| !c.is_finite()) {
            return Err(self.error(value.span(), key, format!("must be finite (got {bad})")));
        }
        if let Some(far) = xyz.iter().find(|c| c.abs() > MAX_COORDINATE_MM) {
            return Err(self.error(
                value.span(),
                key,
                format!("{far} mm is beyond ±{MAX_COORDINATE_MM} mm"),
            ));
        }
        Ok(point_mm_to_m(xyz))
    }

    /// `steer_link`: required on a five-link, refused elsewhere.
    /// A part a spring, damper, pushrod or drop link sits on: `lca`, `uca`, `knuckle`
    /// (`strut`), `link1`…`link5` or `rocker`; `default` when the key is absent.
    fn mount(
        &self,
        name: &Option<Spanned<String>>,
        key: &str,
        default: LowerMount,
    ) -> Result<LowerMount, DesignError> {
        let Some(name) = name else {
            return Ok(default);
        };
        LowerMount::from_file_name(name.get_ref()).ok_or_else(|| {
            self.error(
                name.span(),
                key,
                format!(
                    "must be lca, uca, knuckle, strut, link1 to link5 or rocker (got `{}`)",
                    name.get_ref()
                ),
            )
        })
    }

    fn steer_link(
        &self,
        file: &AxleFile,
        prefix: &str,
        topology: Topology,
    ) -> Result<Option<u8>, DesignError> {
        let key = format!("{prefix}.steer_link");
        match (&file.steer_link, topology) {
            (Some(link), Topology::FiveLink) => {
                let n = link
                    .get_ref()
                    .strip_prefix("link")
                    .and_then(|n| n.parse::<u8>().ok())
                    .filter(|n| (1..=5).contains(n));
                n.map(Some).ok_or_else(|| {
                    self.error(
                        link.span(),
                        &key,
                        format!("must be link1 to link5 (got `{}`)", link.get_ref()),
                    )
                })
            }
            (None, Topology::FiveLink) => Err(self.error(
                file.hardpoints.span(),
                &key,
                "a five_link axle must name its steer (toe) link, e.g. steer_link = \"link5\""
                    .into(),
            )),
            (Some(link), _) => Err(self.error(
                link.span(),
                &key,
                "only a five_link axle has a steer_link; the tie rod steers this one".into(),
            )),
            (None, _) => Ok(None),
        }
    }

    /// `[axle.wheel]`: static camber and toe, the tyre's size and its loaded radius: as given,
    /// or from the size less the static deflection `load / rate`, with `tyre_load` the static
    /// vertical tyre force and the tyre's rate ([`static_tyre_load`]) where the design has them.
    fn wheel(
        &self,
        wheel: &Spanned<WheelFile>,
        prefix: &str,
        tyre_load: Option<(f64, f64)>,
    ) -> Result<WheelSetup, DesignError> {
        let w = wheel.get_ref();
        let key = |k: &str| format!("{prefix}.wheel.{k}");
        let tyre = self.tyre_size(w, prefix)?;
        let tyre_loaded_radius = match (&w.tyre_loaded_radius_mm, tyre) {
            (Some(r), _) => {
                self.number(r, &key("tyre_loaded_radius_mm"), 50.0..2_000.0, Unit::Mm)?
            }
            (None, Some(size)) => {
                let missing = || {
                    self.expected(
                        wheel.span(),
                        &key("tyre_loaded_radius_mm"),
                        "the loaded radius follows from the tyre's size only with the tyre's \
                         rate and its static load"
                            .into(),
                        "tyre_loaded_radius_mm, or tyre_rate_n_per_mm and unsprung_mass_kg in \
                         the axle with vehicle.mass_kg (or kc.static_load_n)",
                    )
                };
                let (load, rate) = tyre_load.ok_or_else(missing)?;
                let radius = size.loaded_radius(load, rate);
                if radius.is_nan() || radius <= 0.5 * size.rim() {
                    return Err(self.error(
                        wheel.span(),
                        &key("tyre_loaded_radius_mm"),
                        format!(
                            "the tyre deflects {:.1} mm under {load:.0} N: more than its sidewall",
                            m_to_mm(load / rate)
                        ),
                    ));
                }
                radius
            }
            (None, None) => {
                return Err(self.expected(
                    wheel.span(),
                    &key("tyre_loaded_radius_mm"),
                    "missing: the wheel needs its loaded radius or the tyre's size".into(),
                    "tyre_loaded_radius_mm = R, or tyre = \"205/55 R16\"",
                ));
            }
        };
        Ok(WheelSetup {
            static_camber: self.number(
                &w.static_camber_deg,
                &key("static_camber_deg"),
                -30.0..30.0,
                Unit::Deg,
            )?,
            static_toe: self.number(
                &w.static_toe_deg,
                &key("static_toe_deg"),
                -30.0..30.0,
                Unit::Deg,
            )?,
            tyre_loaded_radius,
            tyre,
            spin_inertia: w
                .spin_inertia_kg_m2
                .as_ref()
                .map(|v| {
                    self.number(
                        v,
                        &key("spin_inertia_kg_m2"),
                        0.001..100.0,
                        Unit::Si("kg·m²"),
                    )
                })
                .transpose()?,
        })
    }

    /// `[axle.setup]`: each adjustment within ±50 mm, on a part the axle has.
    fn setup(
        &self,
        table: &Spanned<SetupFile>,
        prefix: &str,
        topology: Topology,
        hardpoints: &Hardpoints,
    ) -> Result<SetupAdjustments, DesignError> {
        let s = table.get_ref();
        let key = |k: &str| format!("{prefix}.setup.{k}");
        let limit = -50.0..50.0;
        let out = SetupAdjustments {
            tie_rod: self
                .optional(
                    &s.tie_rod_change_mm,
                    &key("tie_rod_change_mm"),
                    limit.clone(),
                    Unit::Mm,
                )?
                .unwrap_or(0.0),
            camber_shim: self
                .optional(
                    &s.camber_shim_mm,
                    &key("camber_shim_mm"),
                    limit.clone(),
                    Unit::Mm,
                )?
                .unwrap_or(0.0),
            // As written (checked to have a direction), so the file reads back the same.
            shim_normal: s
                .shim_normal
                .as_ref()
                .map(|v| {
                    self.direction(v, &key("shim_normal"))
                        .map(|_| DVec3::from_slice(v.get_ref()))
                })
                .transpose()?,
            pushrod: self
                .optional(
                    &s.pushrod_change_mm,
                    &key("pushrod_change_mm"),
                    limit,
                    Unit::Mm,
                )?
                .unwrap_or(0.0),
        };
        if let Some(shim) = &s.camber_shim_mm
            && topology != Topology::DoubleWishbone
        {
            return Err(self.error(
                shim.span(),
                &key("camber_shim_mm"),
                format!(
                    "camber shims sit under the upper ball joint: a {} has no upper arm",
                    topology.file_name()
                ),
            ));
        }
        if let Some(pushrod) = &s.pushrod_change_mm
            && hardpoints.get(PointId::RockerPivot).is_none()
        {
            return Err(self.error(
                pushrod.span(),
                &key("pushrod_change_mm"),
                "the design has no pushrod and rocker (pushrod_outer, pushrod_inner, \
                 rocker_pivot, rocker_axis)"
                    .into(),
            ));
        }
        Ok(out)
    }

    /// The tyre's size: `tyre = "205/55 R16"`, or its three numbers.
    fn tyre_size(&self, w: &WheelFile, prefix: &str) -> Result<Option<TyreSize>, DesignError> {
        let key = |k: &str| format!("{prefix}.wheel.{k}");
        let parts = [
            &w.tyre_section_width_mm,
            &w.tyre_aspect_ratio_pct,
            &w.rim_diameter_in,
        ];
        match (&w.tyre, parts) {
            (Some(text), [None, None, None]) => {
                crate::io::tyre_size::parse_tyre_size(text.get_ref())
                    .map(Some)
                    .map_err(|e| self.error(text.span(), &key("tyre"), e.to_string()))
            }
            (None, [Some(width), Some(aspect), Some(rim)]) => {
                let size = TyreSize::Metric {
                    width: self.number(
                        width,
                        &key("tyre_section_width_mm"),
                        50.0..1_000.0,
                        Unit::Mm,
                    )?,
                    aspect: self.number(
                        aspect,
                        &key("tyre_aspect_ratio_pct"),
                        5.0..150.0,
                        Unit::Pct,
                    )?,
                    rim: self.number(rim, &key("rim_diameter_in"), 5.0..40.0, Unit::Si("in"))?
                        * 0.0254,
                };
                Ok(Some(size))
            }
            (None, [None, None, None]) => Ok(None),
            (tyre, parts) => {
                let span = tyre
                    .as_ref()
                    .map(Spanned::span)
                    .or_else(|| parts.iter().find_map(|p| p.as_ref().map(Spanned::span)))
                    .unwrap_or_default();
                Err(self.expected(
                    span,
                    &key("tyre"),
                    "give the tyre's size one way".into(),
                    "tyre = \"205/55 R16\", or all of tyre_section_width_mm, \
                     tyre_aspect_ratio_pct and rim_diameter_in",
                ))
            }
        }
    }

    /// The unsprung mass, tyre rate and the spring, bar and damper tables; `unsprung_mass_kg`
    /// is required with any of them.
    fn elastics(
        &self,
        file: &AxleFile,
        prefix: &str,
        hardpoints: &Hardpoints,
    ) -> Result<Option<ElasticSetup>, DesignError> {
        let bar_points = hardpoints.get(PointId::ArbPivot).is_some();
        let key = |k: &str| format!("{prefix}.{k}");
        let Some(unsprung) = &file.unsprung_mass_kg else {
            let first = file
                .spring
                .as_ref()
                .map(Spanned::span)
                .or_else(|| file.arb.as_ref().map(Spanned::span))
                .or_else(|| file.heave.as_ref().map(Spanned::span))
                .or_else(|| file.damper.as_ref().map(Spanned::span));
            return match first {
                Some(span) => Err(self.error(
                    span,
                    &key("unsprung_mass_kg"),
                    "required with springs, bars or dampers".into(),
                )),
                None => Ok(None),
            };
        };
        Ok(Some(ElasticSetup {
            spring: file
                .spring
                .as_ref()
                .map(|s| self.spring(s, prefix, hardpoints))
                .transpose()?,
            spring_free_length: match &file.spring {
                Some(s) => self.optional(
                    &s.get_ref().free_length_mm,
                    &key("spring.free_length_mm"),
                    1.0..5_000.0,
                    Unit::Mm,
                )?,
                None => None,
            },
            arb: file
                .arb
                .as_ref()
                .map(|a| self.arb(a, prefix, bar_points))
                .transpose()?,
            heave_rate: file
                .heave
                .as_ref()
                .map(|h| {
                    self.number(
                        &h.get_ref().rate_n_per_mm,
                        &key("heave.rate_n_per_mm"),
                        POSITIVE,
                        Unit::NPerMm,
                    )
                })
                .transpose()?,
            damper: file
                .damper
                .as_ref()
                .map(|d| self.damper(d.get_ref(), prefix))
                .transpose()?,
            unsprung_mass: self.number(
                unsprung,
                &key("unsprung_mass_kg"),
                POSITIVE,
                Unit::Si("kg"),
            )?,
            tyre_rate: self.optional(
                &file.tyre_rate_n_per_mm,
                &key("tyre_rate_n_per_mm"),
                POSITIVE,
                Unit::NPerMm,
            )?,
        }))
    }

    /// `[axle.spring]`: a rate at the spring or at the wheel.
    fn spring(
        &self,
        spring: &Spanned<SpringFile>,
        prefix: &str,
        hardpoints: &Hardpoints,
    ) -> Result<SpringSpec, DesignError> {
        let s = spring.get_ref();
        match (
            &s.rate_n_per_mm,
            &s.wheel_rate_n_per_mm,
            &s.torsion_bar_nm_per_deg,
        ) {
            (None, None, Some(r)) => {
                let key = format!("{prefix}.spring.torsion_bar_nm_per_deg");
                if hardpoints.get(PointId::RockerPivot).is_none() {
                    return Err(self.error(
                        r.span(),
                        &key,
                        "a torsion bar lies on the rocker's axis: the design has no rocker \
                         (pushrod_outer, pushrod_inner, rocker_pivot, rocker_axis)"
                            .into(),
                    ));
                }
                if let Some(point) = [PointId::SpringLower, PointId::SpringUpper]
                    .into_iter()
                    .find(|p| hardpoints.get(*p).is_some())
                {
                    return Err(self.error(
                        r.span(),
                        &key,
                        format!(
                            "a torsion bar is the spring: leave `{point}` out (a damper keeps \
                             its own points)"
                        ),
                    ));
                }
                Ok(SpringSpec::TorsionBar(self.number(
                    r,
                    &key,
                    POSITIVE,
                    Unit::NmPerDeg,
                )?))
            }
            (Some(r), None, None) => Ok(SpringSpec::AtSpring(self.number(
                r,
                &format!("{prefix}.spring.rate_n_per_mm"),
                POSITIVE,
                Unit::NPerMm,
            )?)),
            (None, Some(r), None) => Ok(SpringSpec::AtWheel(self.number(
                r,
                &format!("{prefix}.spring.wheel_rate_n_per_mm"),
                POSITIVE,
                Unit::NPerMm,
            )?)),
            _ => Err(self.expected(
                spring.span(),
                &format!("{prefix}.spring"),
                "give one of rate_n_per_mm, wheel_rate_n_per_mm or torsion_bar_nm_per_deg".into(),
                "rate_n_per_mm = k, wheel_rate_n_per_mm = k or torsion_bar_nm_per_deg = k",
            )),
        }
    }

    /// `[axle.arb]`: a torsional rate or a round bar, its lever arm and motion ratio.
    fn arb(
        &self,
        arb_span: &Spanned<ArbFile>,
        prefix: &str,
        bar_points: bool,
    ) -> Result<ArbSpec, DesignError> {
        let key = |k: &str| format!("{prefix}.arb.{k}");
        let arb = arb_span.get_ref();
        let bar = match (&arb.torsional_rate_nm_per_deg, &arb.diameter_mm) {
            (Some(rate), None) => BarSpec::Rate(self.number(
                rate,
                &key("torsional_rate_nm_per_deg"),
                POSITIVE,
                Unit::NmPerDeg,
            )?),
            (None, Some(d)) => self.round_bar(arb, d, prefix)?,
            _ => {
                return Err(self.expected(
                    arb_span.span(),
                    &format!("{prefix}.arb"),
                    "give one of torsional_rate_nm_per_deg or diameter_mm (with active_length_mm)"
                        .into(),
                    "torsional_rate_nm_per_deg, or diameter_mm and active_length_mm",
                ));
            }
        };
        let linkage = match (&arb.lever_arm_mm, &arb.motion_ratio, bar_points) {
            (Some(lever), Some(ratio), false) => Some(BarLinkage {
                lever_arm: self.number(lever, &key("lever_arm_mm"), POSITIVE, Unit::Mm)?,
                motion_ratio: self.number(ratio, &key("motion_ratio"), POSITIVE, Unit::Si(""))?,
            }),
            (None, None, true) => None,
            (Some(given), _, true) | (_, Some(given), true) => {
                let which = if arb.lever_arm_mm.is_some() {
                    "lever_arm_mm"
                } else {
                    "motion_ratio"
                };
                return Err(self.error(
                    given.span(),
                    &key(which),
                    "the bar's points (arb_pivot, arb_link_upper, arb_link_lower) give its lever and motion ratio: remove this key".into(),
                ));
            }
            (lever, _, false) => {
                let which = if lever.is_none() {
                    "lever_arm_mm"
                } else {
                    "motion_ratio"
                };
                return Err(self.error(
                    arb_span.span(),
                    &key(which),
                    "required: give lever_arm_mm and motion_ratio, or the bar's points (arb_pivot, arb_link_upper, arb_link_lower)".into(),
                ));
            }
        };
        Ok(ArbSpec { bar, linkage })
    }

    /// A round bar's `diameter_mm` (`d`), with `active_length_mm`, a bore smaller than the bar
    /// and the material's `shear_modulus_gpa` (steel's where not given).
    fn round_bar(
        &self,
        arb: &ArbFile,
        d: &Spanned<f64>,
        prefix: &str,
    ) -> Result<BarSpec, DesignError> {
        let key = |k: &str| format!("{prefix}.arb.{k}");
        let length = arb.active_length_mm.as_ref().ok_or_else(|| {
            self.error(
                d.span(),
                &key("active_length_mm"),
                "required with diameter_mm".into(),
            )
        })?;
        // A bar a person can build: 1 to 300 mm across, 10 mm to 5 m long, a bore
        // smaller than the bar; outside that the rate (∝ d⁴) means nothing.
        let diameter = self.number(d, &key("diameter_mm"), 1.0..300.0, Unit::Mm)?;
        let inner_diameter = self
            .optional(
                &arb.inner_diameter_mm,
                &key("inner_diameter_mm"),
                0.0..300.0,
                Unit::Mm,
            )?
            .unwrap_or(0.0);
        if inner_diameter >= diameter
            && let Some(inner) = &arb.inner_diameter_mm
        {
            return Err(self.error(
                inner.span(),
                &key("inner_diameter_mm"),
                format!(
                    "{} mm is not smaller than the bar's diameter_mm ({} mm)",
                    Unit::Mm.from_si(inner_diameter),
                    Unit::Mm.from_si(diameter)
                ),
            ));
        }
        Ok(BarSpec::Round {
            diameter,
            inner_diameter,
            active_length: self.number(length, &key("active_length_mm"), 10.0..5000.0, Unit::Mm)?,
            shear_modulus: self
                .optional(
                    &arb.shear_modulus_gpa,
                    &key("shear_modulus_gpa"),
                    1.0..500.0,
                    Unit::Gpa,
                )?
                .unwrap_or(Unit::Gpa.to_si(STEEL_SHEAR_MODULUS_GPA)),
        })
    }

    /// `[axle.damper]`: a rate, optionally split into bump and rebound.
    fn damper(&self, d: &DamperFile, prefix: &str) -> Result<DamperSpec, DesignError> {
        let key = |k: &str| format!("{prefix}.damper.{k}");
        let n_s_per_m = Unit::Si("N·s/m");
        Ok(DamperSpec {
            rate: self.number(
                &d.rate_n_s_per_m,
                &key("rate_n_s_per_m"),
                POSITIVE,
                n_s_per_m,
            )?,
            bump: self.optional(
                &d.bump_n_s_per_m,
                &key("bump_n_s_per_m"),
                POSITIVE,
                n_s_per_m,
            )?,
            rebound: self.optional(
                &d.rebound_n_s_per_m,
                &key("rebound_n_s_per_m"),
                POSITIVE,
                n_s_per_m,
            )?,
        })
    }

    /// `[axle.subframe]`: the body-side points it carries and its mounts (`subframe_front`,
    /// `subframe_mid`, `subframe_rear`).
    fn subframe(
        &self,
        table: &Spanned<SubframeFile>,
        prefix: &str,
        topology: Topology,
    ) -> Result<SubframeSpec, DesignError> {
        let file = table.get_ref();
        let mut carries = Vec::new();
        for name in file.carries.get_ref() {
            let key = format!("{prefix}.subframe.carries");
            let point = PointId::from_name(name.get_ref())
                .filter(|p| topology.knows_point(*p))
                .ok_or_else(|| {
                    self.error(
                        name.span(),
                        &key,
                        format!(
                            "`{}` is not a {} point",
                            name.get_ref(),
                            topology.file_name()
                        ),
                    )
                })?;
            if !point.on_body() {
                return Err(self.expected(
                    name.span(),
                    &key,
                    format!(
                        "`{point}` is on the {}, not on the body",
                        point.part().label()
                    ),
                    "body-side points (lca_front, uca_rear, tierod_inner, link1_inner, ...)",
                ));
            }
            carries.push(point);
        }
        let mut mounts = Vec::new();
        for name in file.mounts.get_ref() {
            let mount = PointId::from_name(name.get_ref())
                .filter(|p| p.part() == Part::Subframe)
                .ok_or_else(|| {
                    self.expected(
                        name.span(),
                        &format!("{prefix}.subframe.mounts"),
                        format!("`{}` is not a subframe mount", name.get_ref()),
                        "subframe_front, subframe_mid or subframe_rear",
                    )
                })?;
            mounts.push(mount);
        }
        if mounts.is_empty() {
            return Err(self.error(
                file.mounts.span(),
                &format!("{prefix}.subframe.mounts"),
                "a subframe needs at least one mount".into(),
            ));
        }
        let elastic = self.subframe_elastic(file, prefix)?;
        Ok(SubframeSpec {
            carries,
            mounts,
            elastic,
        })
    }

    /// A subframe's elasticity: a frame (`nodes`, `[[members]]`), a condensed matrix
    /// (`stiffness_file` with its `grids` and units), or neither (rigid). The frame's topology
    /// is checked once the axle's points are known ([`Reader::check_frame`]).
    fn subframe_elastic(
        &self,
        file: &SubframeFile,
        prefix: &str,
    ) -> Result<Option<SubframeElastic>, DesignError> {
        let key = |k: &str| format!("{prefix}.subframe.{k}");
        if let (Some(path), Some(_)) = (&file.stiffness_file, &file.members) {
            return Err(self.error(
                path.span(),
                &key("stiffness_file"),
                "give the subframe's members or its stiffness file, not both".into(),
            ));
        }
        if let Some(path) = &file.stiffness_file {
            return Ok(Some(SubframeElastic::Condensed(
                self.condensed_spec(file, path, prefix)?,
            )));
        }
        if file.grids.is_some() || file.matrix.is_some() {
            let span = file
                .grids
                .as_ref()
                .map(|g| g.span())
                .or(file.matrix.as_ref().map(|m| m.span()))
                .unwrap_or(0..0);
            return Err(self.error(
                span,
                &key("grids"),
                "grids and matrix name a stiffness file's contents, but there is no stiffness_file"
                    .into(),
            ));
        }
        let Some(members) = &file.members else {
            if let Some(nodes) = &file.nodes {
                return Err(self.error(
                    nodes.span(),
                    &key("nodes"),
                    "the subframe has nodes but no [[members]]".into(),
                ));
            }
            return Ok(None);
        };
        let mut spec = FrameSpec::default();
        if let Some(nodes) = &file.nodes {
            for (name, value) in nodes.get_ref() {
                let node_key = key(&format!("nodes.{name}"));
                if PointId::from_name(name).is_some()
                    || name.is_empty()
                    || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
                {
                    return Err(self.expected(
                        value.span(),
                        &node_key,
                        format!("`{name}` cannot name a node"),
                        "a name of letters, digits and _ that is not a hardpoint's",
                    ));
                }
                let at = self.coordinates(value, &node_key)?;
                if at.y < -1e-9 {
                    return Err(self.expected(
                        value.span(),
                        &node_key,
                        "is on the right (y < 0)".into(),
                        "left-side nodes (y ≥ 0), mirrored; NAME.right names a twin",
                    ));
                }
                spec.nodes.push((name.clone(), at));
            }
        }
        for (i, member) in members.get_ref().iter().enumerate() {
            spec.members
                .push(self.member(member, &key(&format!("members[{}]", i + 1)))?);
        }
        Ok(Some(SubframeElastic::Frame(spec)))
    }

    /// One `[[axle.subframe.members]]`.
    fn member(&self, table: &Spanned<MemberFile>, key: &str) -> Result<MemberSpec, DesignError> {
        let m = table.get_ref();
        let end = |v: &Spanned<String>| {
            let name = v.get_ref();
            match name.strip_suffix(".right") {
                Some(stem) => MemberEnd {
                    name: stem.to_owned(),
                    right: true,
                },
                None => MemberEnd {
                    name: name.strip_suffix(".left").unwrap_or(name).to_owned(),
                    right: false,
                },
            }
        };
        let general = [&m.area_mm2, &m.iy_mm4, &m.iz_mm4, &m.j_mm4];
        let section = match (&m.tube, general) {
            (Some(tube), [None, None, None, None]) => {
                let &[outer, wall] = tube.get_ref().as_slice() else {
                    return Err(self.expected(
                        tube.span(),
                        &format!("{key}.tube"),
                        format!("found {} numbers", tube.get_ref().len()),
                        "[outer diameter, wall] in mm",
                    ));
                };
                let outer = self.number(
                    &Spanned::new(tube.span(), outer),
                    &format!("{key}.tube"),
                    1e-3..1e4,
                    Unit::Mm,
                )?;
                let wall = self.number(
                    &Spanned::new(tube.span(), wall),
                    &format!("{key}.tube"),
                    1e-3..1e4,
                    Unit::Mm,
                )?;
                if 2.0 * wall > outer {
                    return Err(self.expected(
                        tube.span(),
                        &format!("{key}.tube"),
                        "the wall is thicker than half the diameter".into(),
                        "[outer diameter, wall] in mm, wall ≤ diameter / 2",
                    ));
                }
                Section::Tube { outer, wall }
            }
            (None, [Some(area), Some(iy), Some(iz), Some(j)]) => {
                let get = |v: &Spanned<f64>, k: &str, unit: Unit| {
                    self.number(v, &format!("{key}.{k}"), POSITIVE, unit)
                };
                Section::General {
                    area: get(area, "area_mm2", Unit::Mm2)?,
                    iy: get(iy, "iy_mm4", Unit::Mm4)?,
                    iz: get(iz, "iz_mm4", Unit::Mm4)?,
                    j: get(j, "j_mm4", Unit::Mm4)?,
                }
            }
            _ => {
                return Err(self.expected(
                    table.span(),
                    key,
                    "the member's section is not given (or given twice)".into(),
                    "tube = [outer diameter, wall] in mm, or all of area_mm2, iy_mm4, iz_mm4, j_mm4",
                ));
            }
        };
        let material = |v: &Option<Spanned<f64>>, k: &str, unit: Unit, default: f64| {
            Ok::<f64, DesignError>(
                self.optional(v, &format!("{key}.{k}"), POSITIVE, unit)?
                    .unwrap_or(default),
            )
        };
        Ok(MemberSpec {
            from: end(&m.from),
            to: end(&m.to),
            section,
            orientation: m
                .orientation
                .as_ref()
                .map(|o| self.direction(o, &format!("{key}.orientation")))
                .transpose()?,
            e: material(&m.e_gpa, "e_gpa", Unit::Gpa, STEEL.0)?,
            g: material(&m.g_gpa, "g_gpa", Unit::Gpa, STEEL.1)?,
            density: material(
                &m.density_kg_m3,
                "density_kg_m3",
                Unit::Si("kg/m³"),
                STEEL.2,
            )?,
        })
    }

    /// `stiffness_file` with its `matrix`, `grids`, `length_unit` and `force_unit`: the file is
    /// read later, relative to the design ([`crate::io::stiffness_file::read_stiffness_files`]).
    fn condensed_spec(
        &self,
        file: &SubframeFile,
        path: &Spanned<String>,
        prefix: &str,
    ) -> Result<CondensedSpec, DesignError> {
        let key = |k: &str| format!("{prefix}.subframe.{k}");
        if path.get_ref().trim().is_empty() {
            return Err(self.expected(
                path.span(),
                &key("stiffness_file"),
                "is empty".into(),
                "a DMIG punch or CSV file's path relative to the design",
            ));
        }
        let unit = |v: &Option<Spanned<String>>, k: &str, units: &[(&str, f64)]| {
            let names: Vec<&str> = units.iter().map(|(n, _)| *n).collect();
            // Required: an FE model's units are its own (mm-N-t, m-N-kg, …), and a guess
            // would scale the subframe a thousandfold without a word.
            let Some(v) = v else {
                return Err(self.expected(
                    path.span(),
                    &key(k),
                    format!("the stiffness file's {k} is not given"),
                    &format!("{k} = one of {}", names.join(", ")),
                ));
            };
            units
                .iter()
                .find(|(n, _)| *n == v.get_ref())
                .map(|(_, f)| *f)
                .ok_or_else(|| {
                    self.expected(
                        v.span(),
                        &key(k),
                        format!("`{}` is not a unit this reads", v.get_ref()),
                        &names.join(", "),
                    )
                })
        };
        let mut grids = Vec::new();
        if let Some(table) = &file.grids {
            for (grid, name) in table.get_ref() {
                let attachment = name.get_ref();
                let valid = attachment.rsplit_once('.').is_some_and(|(p, s)| {
                    PointId::from_name(p).is_some() && (s == "left" || s == "right")
                });
                if !valid {
                    return Err(self.expected(
                        name.span(),
                        &key(&format!("grids.{grid}")),
                        format!("`{attachment}` is not an attachment's name"),
                        "NAME.left or NAME.right of a point the subframe carries or a mount",
                    ));
                }
                grids.push((grid.clone(), attachment.clone()));
            }
        }
        Ok(CondensedSpec {
            file: path.get_ref().clone(),
            matrix_name: file.matrix.as_ref().map(|m| m.get_ref().clone()),
            grids,
            length_to_m: unit(
                &file.length_unit,
                "length_unit",
                &[("mm", 1e-3), ("m", 1.0)],
            )?,
            force_to_n: unit(&file.force_unit, "force_unit", &[("N", 1.0), ("kN", 1e3)])?,
            matrix: None,
        })
    }

    /// An axle's subframe frame checked once its points are known: every member's ends exist,
    /// no zero-length member, every node used, all in one piece, no mechanism. The error names
    /// the member's table (or the subframe's).
    fn check_frame(
        &self,
        axle: &AxleDesign,
        file: &AxleFile,
        prefix: &str,
    ) -> Result<(), DesignError> {
        let Err(e) = crate::compliance::frame::FrameModel::of_axle(axle) else {
            return Ok(());
        };
        let table = file.subframe.as_ref();
        let member_span = |member: usize| {
            table
                .and_then(|t| t.get_ref().members.as_ref())
                .and_then(|m| m.get_ref().get(member - 1).map(|m| m.span()))
        };
        let (span, key) = match &e {
            crate::compliance::frame::FrameError::UnknownEnd { member, .. }
            | crate::compliance::frame::FrameError::ZeroLength { member, .. }
            | crate::compliance::frame::FrameError::Section { member, .. }
            | crate::compliance::frame::FrameError::Orientation { member } => (
                member_span(*member),
                format!("{prefix}.subframe.members[{member}]"),
            ),
            _ => (None, format!("{prefix}.subframe")),
        };
        let span = span.or(table.map(|t| t.span())).unwrap_or(0..0);
        Err(self.error(span, &key, e.to_string()))
    }

    /// `[axle.kc]`, `[axle.bushings.*]` and the subframe read above, checked together: bushings
    /// only at joints the axle has, a bushing at every mount, the rack on a subframe only where
    /// there is one.
    fn compliance(
        &self,
        file: &AxleFile,
        prefix: &str,
        topology: Topology,
        hardpoints: &Hardpoints,
        subframe: Option<SubframeSpec>,
    ) -> Result<ComplianceSetup, DesignError> {
        let mut out = ComplianceSetup::default();
        if let Some(kc) = &file.kc {
            let kc_file = kc.get_ref();
            out.static_load = self
                .optional(
                    &kc_file.static_load_n,
                    &format!("{prefix}.kc.static_load_n"),
                    0.0..1e6,
                    Unit::Si("N"),
                )?
                .unwrap_or(0.0);
            if let Some(rack) = &kc_file.rack_on {
                out.rack_on_subframe = *rack.get_ref() == RackName::Subframe;
                if out.rack_on_subframe && subframe.is_none() {
                    return Err(self.error(
                        rack.span(),
                        &format!("{prefix}.kc.rack_on"),
                        "the rack sits on the subframe, but the axle has no [subframe]".into(),
                    ));
                }
            }
        }
        let mounts = subframe.as_ref().map_or(&[][..], |s| s.mounts.as_slice());
        if let Some(table) = &file.bushings {
            for (name, value) in table.get_ref() {
                let key = format!("{prefix}.bushings.{name}");
                let allowed = |p: &PointId| bushing_point(*p, topology) || mounts.contains(p);
                let point = PointId::from_name(name)
                    .filter(allowed)
                    .filter(|p| hardpoints.get(*p).is_some());
                let Some(point) = point else {
                    let names: Vec<&str> = topology
                        .points()
                        .iter()
                        .chain(mounts)
                        .filter(|p| allowed(p) && hardpoints.get(**p).is_some())
                        .map(|p| p.name())
                        .collect();
                    return Err(self.error(
                        value.span(),
                        &key,
                        format!(
                            "no joint of this axle to put a bushing on; expected one of: {}",
                            names.join(", ")
                        ),
                    ));
                };
                // Every rate is positive (checked as read): a top mount's torsional rate, which
                // alone holds the piston rod's spin, included.
                out.bushings.push((point, self.bushing(value, &key)?));
            }
        }
        out.bushings.sort_by_key(|(p, _)| *p);
        if let (Some(sf), Some(table)) = (&subframe, &file.subframe) {
            for mount in &sf.mounts {
                if out.bushing(*mount).is_none() {
                    return Err(self.error(
                        table.span(),
                        &format!("{prefix}.bushings.{mount}"),
                        format!("the subframe mount `{mount}` needs a bushing"),
                    ));
                }
                if hardpoints.get(*mount).is_none() {
                    return Err(self.error(
                        table.span(),
                        &format!("{prefix}.hardpoints.{mount}"),
                        format!("the subframe mount `{mount}` needs its point"),
                    ));
                }
            }
        }
        out.subframe = subframe;
        Ok(out)
    }

    /// One `[axle.bushings.POINT]` table: the axisymmetric rates or the orthotropic ones.
    fn bushing(&self, table: &Spanned<BushingFile>, key: &str) -> Result<BushingSpec, DesignError> {
        let b = table.get_ref();
        let rate = |v: &Spanned<f64>, r: BushingRate| {
            self.number(v, &format!("{key}.{}", r.file_key()), POSITIVE, r.unit())
        };
        let no_frame = b.frame_x.is_none() && b.frame_y.is_none();
        let form = match (
            (&b.radial_n_per_mm, &b.axial_n_per_mm),
            (&b.conical_nm_per_deg, &b.torsional_nm_per_deg),
            (&b.translational_n_per_mm, &b.rotational_nm_per_deg),
        ) {
            ((Some(radial), Some(axial)), (Some(conical), Some(torsional)), (None, None))
                if no_frame =>
            {
                BushingForm::Axisymmetric {
                    radial: rate(radial, BushingRate::Radial)?,
                    axial: rate(axial, BushingRate::Axial)?,
                    conical: rate(conical, BushingRate::Conical)?,
                    torsional: rate(torsional, BushingRate::Torsional)?,
                    axis: b
                        .axis
                        .as_ref()
                        .map(|a| self.direction(a, &format!("{key}.axis")))
                        .transpose()?,
                }
            }
            ((None, None), (None, None), (Some(translational), Some(rotational)))
                if b.axis.is_none() =>
            {
                let frame_x = match &b.frame_x {
                    Some(v) => self.direction(v, &format!("{key}.frame_x"))?,
                    None => DVec3::X,
                };
                let frame_y = match &b.frame_y {
                    Some(v) => self.direction(v, &format!("{key}.frame_y"))?,
                    None => DVec3::Y,
                };
                if frame_x.cross(frame_y).length() < 1e-6 {
                    return Err(self.error(
                        table.span(),
                        &format!("{key}.frame_y"),
                        "frame_y is parallel to frame_x".into(),
                    ));
                }
                BushingForm::Orthotropic {
                    frame_x,
                    frame_y,
                    translational: self.rates(translational, key, BushingRate::TranslationalX)?,
                    rotational: self.rates(rotational, key, BushingRate::RotationalX)?,
                }
            }
            _ => {
                return Err(self.expected(
                    table.span(),
                    key,
                    "give either the axisymmetric rates or the orthotropic ones, in full".into(),
                    "radial_n_per_mm, axial_n_per_mm, conical_nm_per_deg and \
                     torsional_nm_per_deg (and an optional axis); or translational_n_per_mm \
                     and rotational_nm_per_deg (and an optional frame_x, frame_y)",
                ));
            }
        };
        let curves = [
            (&b.curve_x_mm_n, "curve_x_mm_n", Unit::Mm, Unit::Si("N")),
            (&b.curve_y_mm_n, "curve_y_mm_n", Unit::Mm, Unit::Si("N")),
            (&b.curve_z_mm_n, "curve_z_mm_n", Unit::Mm, Unit::Si("N")),
            (
                &b.curve_rx_deg_nm,
                "curve_rx_deg_nm",
                Unit::Deg,
                Unit::Si("N·m"),
            ),
            (
                &b.curve_ry_deg_nm,
                "curve_ry_deg_nm",
                Unit::Deg,
                Unit::Si("N·m"),
            ),
            (
                &b.curve_rz_deg_nm,
                "curve_rz_deg_nm",
                Unit::Deg,
                Unit::Si("N·m"),
            ),
        ];
        let mut parsed: [Option<Vec<(f64, f64)>>; 6] = Default::default();
        for (slot, (curve, k, d_unit, f_unit)) in parsed.iter_mut().zip(curves) {
            *slot = curve
                .as_ref()
                .map(|c| self.curve(c, &format!("{key}.{k}"), d_unit, f_unit))
                .transpose()?;
        }
        Ok(BushingSpec {
            form,
            curves: parsed,
        })
    }

    /// Three positive rates `[x, y, z]`: the array of `first` and the two after it.
    fn rates(
        &self,
        v: &VectorValue,
        bushing: &str,
        first: BushingRate,
    ) -> Result<[f64; 3], DesignError> {
        let (key, unit) = (&format!("{bushing}.{}", first.file_key()), first.unit());
        let &[x, y, z] = v.get_ref().as_slice() else {
            return Err(self.expected(
                v.span(),
                key,
                format!("found {} numbers", v.get_ref().len()),
                "three rates [x, y, z]",
            ));
        };
        let mut out = [0.0; 3];
        for (o, value) in out.iter_mut().zip([x, y, z]) {
            *o = self.number(&Spanned::new(v.span(), value), key, POSITIVE, unit)?;
        }
        Ok(out)
    }

    /// A direction `[x, y, z]`: three finite numbers, not all zero; returned as a unit vector.
    fn direction(&self, v: &VectorValue, key: &str) -> Result<DVec3, DesignError> {
        let &[x, y, z] = v.get_ref().as_slice() else {
            return Err(self.expected(
                v.span(),
                key,
                format!("found {} numbers", v.get_ref().len()),
                "a direction [x, y, z]",
            ));
        };
        let d = DVec3::new(x, y, z);
        if !d.is_finite() || d.length() < 1e-9 {
            return Err(self.expected(
                v.span(),
                key,
                format!("[{x}, {y}, {z}] has no direction"),
                "a non-zero direction [x, y, z]",
            ));
        }
        Ok(d.normalize())
    }

    /// A force–deflection curve: at least two `[deflection, force]` pairs, deflections and forces
    /// rising, through `[0, 0]` (mirrored when no deflection is negative).
    fn curve(
        &self,
        c: &CurveValue,
        key: &str,
        deflection: Unit,
        force: Unit,
    ) -> Result<Vec<(f64, f64)>, DesignError> {
        let form = "pairs [[deflection, force], ...] through [0, 0], deflections and forces rising";
        let mut points = Vec::new();
        for pair in c.get_ref() {
            let &[d, f] = pair.as_slice() else {
                return Err(self.expected(c.span(), key, "a pair is not two numbers".into(), form));
            };
            if !(d.is_finite() && f.is_finite()) {
                return Err(self.expected(c.span(), key, "a number is not finite".into(), form));
            }
            points.push((deflection.to_si(d), force.to_si(f)));
        }
        let rising = points
            .windows(2)
            .all(|w| w[1].0 > w[0].0 && w[1].1 > w[0].1);
        if points.len() < 2 || !rising || !points.contains(&(0.0, 0.0)) {
            return Err(self.expected(c.span(), key, "not a usable curve".into(), form));
        }
        Ok(points)
    }

    /// Assembles the axle and solves its design position: a zero-length link, coincident inner
    /// points or a singular design position is reported at the first point involved, with the
    /// lines of all of them.
    fn check_geometry(
        &self,
        design: &Design,
        position: AxlePosition,
        axle: &AxleDesign,
        file: &AxleFile,
    ) -> Result<(), DesignError> {
        let geometry = |side: &str, message: String, points: &[PointId]| {
            let lines = point_lines(self.text, file, points);
            let line = lines
                .first()
                .map_or_else(|| line_of(self.text, file.hardpoints.span()), |(_, l)| *l);
            let listed: Vec<String> = lines
                .iter()
                .map(|(id, line)| format!("`{id}` on line {line}"))
                .collect();
            let listed = if listed.is_empty() {
                String::new()
            } else {
                format!(" ({})", listed.join(", "))
            };
            DesignError {
                file: None,
                line,
                key: Some(format!("{}.hardpoints", position.name())),
                message: format!("{} axle, {side} corner: {message}{listed}", position.name()),
                expected: None,
            }
        };
        let model = AxleModel::from_design(design, position, axle).map_err(|e| {
            let mut error = geometry(e.side.name(), e.source.to_string(), &e.source.points());
            // A part named by a key (`pushrod_on = "uca"`): that key and its line.
            let named = e.source.mount_key().and_then(|key| {
                let value = match key {
                    "spring_lower_on" => &file.spring_lower_on,
                    "damper_lower_on" => &file.damper_lower_on,
                    "pushrod_on" => &file.pushrod_on,
                    _ => &file.arb_link_on,
                };
                Some((key, value.as_ref()?.span()))
            });
            if let Some((key, span)) = named {
                error.key = Some(format!("{}.{key}", position.name()));
                error.line = line_of(self.text, span);
            }
            // Adjustments that cannot be built in: the set-up table and its line.
            if let (ModelError::SetUp(message), Some(table)) = (&e.source, &file.setup) {
                error.key = Some(format!("{}.setup", position.name()));
                error.line = line_of(self.text, table.span());
                error.message = format!("{} axle: {message}", position.name());
            }
            error
        })?;
        for (side, corner) in [("left", model.left()), ("right", model.right())] {
            corner
                .solve_design(TravelReference::WheelCentre, &SolveOptions::default())
                .map_err(|e| {
                    let points = e.constraint().map_or(&[][..], |c| c.points());
                    geometry(
                        side,
                        format!("the design position is singular: {e}"),
                        points,
                    )
                })?;
        }
        Ok(())
    }
}

/// Whether a bushing may replace the joint at `point` on this topology: a body-side joint or a
/// five-link's outer link end that the K&C rig models: an arm's, link's, tie rod's or strut's. Springs and dampers are not joints; the rocker sits on an ideal hinge and the bar,
/// pushrod, heave spring and half shaft are not parts of the rig, so a bushing there would be
/// read and then ignored: it is refused by key instead.
fn bushing_point(point: PointId, topology: Topology) -> bool {
    let joint = !matches!(
        point.part(),
        Part::Spring
            | Part::Damper
            | Part::Rocker
            | Part::AntiRollBar
            | Part::Pushrod
            | Part::HeaveSpring
            | Part::DriveShaft
    );
    let outer_link = matches!(point.part(), Part::Link(_)) && !point.on_body();
    topology.knows_point(point) && joint && (point.on_body() || outer_link)
}

/// The lines `points` are given on (the left table first, then the right-side overrides).
fn point_lines(text: &str, axle: &AxleFile, points: &[PointId]) -> Vec<(PointId, usize)> {
    let mut found = Vec::new();
    for table in [Some(&axle.hardpoints), axle.right_hardpoints.as_ref()]
        .into_iter()
        .flatten()
    {
        for &id in points {
            if let Some(value) = table.get_ref().get(id.name())
                && !found.iter().any(|(p, _)| *p == id)
            {
                found.push((id, line_of(text, value.span())));
            }
        }
    }
    found
}

/// The dotted key whose value (or key) sits at byte `offset`: the `key =` on that line, under
/// the nearest `[table]` header above it (`vehicle.wheelbase_mm`), or the header itself. What
/// the parser's own messages (a wrong type, a duplicate key, a number that overflows, an
/// unknown variant) lack.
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
