//! [`Design`] → design TOML that [`super::parse_design`] reads back to an equal design, built as
//! a toml_edit document: [`design_document`] is what [`write_design`] prints and what
//! [`crate::io::design_edit::merged_design`] merges into a file the user already has (their
//! comments and order kept).

use toml_edit::{Array, ArrayOfTables, DocumentMut, Item, Table, Value};

use crate::io::number::{format_decimal, format_mm};
use glam::DVec3;

use crate::kinematics::{
    AxleDesign, AxlePosition, BarSpec, Brakes, BushingForm, BushingRate, ComplianceSetup,
    CondensedSpec, Design, Drive, ElasticSetup, FrameSpec, HandlingSetup, Hardpoints, LowerMount,
    MassProperties, MemberSpec, PitchSpec, PointId, STEEL, Section, SetupAdjustments, SpringSpec,
    SubframeElastic, Topology,
};
use crate::units::{
    Unit, mps_to_kph, n_per_m_to_n_per_mm, pa_to_gpa, per_rad_to_per_deg, rad_per_n_to_deg_per_kn,
    rad_to_deg,
};

use super::FORMAT_VERSION;

/// Writes a design as TOML that [`super::parse_design`] reads back to an equal design (coordinates
/// to the nanometre, see `format_mm`).
pub fn write_design(design: &Design) -> String {
    design_document(design).to_string()
}

/// The design as a TOML document: `format_version` and `name`, `[vehicle]`, `[handling]`, then
/// each axle's tables.
pub fn design_document(design: &Design) -> DocumentMut {
    let mut doc = DocumentMut::new();
    doc.insert("format_version", Item::Value(Value::from(FORMAT_VERSION)));
    doc.insert("name", Item::Value(Value::from(design.name.as_str())));
    let v = &design.vehicle;
    let mut vehicle = table();
    put(&mut vehicle, "wheelbase_mm", mm(v.wheelbase));
    put(&mut vehicle, "cg_height_mm", mm(v.cg_height));
    put(
        &mut vehicle,
        "front_brake_fraction",
        dec(v.front_brake_fraction),
    );
    put(
        &mut vehicle,
        "front_drive_fraction",
        dec(v.front_drive_fraction),
    );
    if let Some(m) = &v.mass {
        mass_keys(&mut vehicle, m);
    }
    doc.insert("vehicle", Item::Table(vehicle));
    if let Some(h) = &v.handling {
        doc.insert("handling", Item::Table(handling_table(h)));
    }
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        if let Some(axle) = design.axle(position) {
            doc.insert(position.name(), Item::Table(axle_table(axle)));
        }
    }
    doc
}

/// A table with its header on a line of its own after a blank one.
fn table() -> Table {
    let mut t = Table::new();
    t.decor_mut().set_prefix("\n");
    t
}

/// A table that only holds tables (`[front.bushings]`): no header of its own.
fn implicit_table() -> Table {
    let mut t = Table::new();
    t.set_implicit(true);
    t
}

fn put(t: &mut Table, key: &str, value: Value) {
    t.insert(key, Item::Value(value));
}

/// A number as written (`230` an integer, `190.75` a float, as a person writes them). Built
/// directly, not parsed: a study checks every sample's design through the writer.
fn number(text: String) -> Value {
    match text.parse::<i64>() {
        Ok(i) if !text.contains('.') => Value::from(i),
        _ => Value::from(text.parse::<f64>().unwrap_or(f64::NAN)),
    }
}

/// A length in metres, written in mm to the nanometre.
fn mm(metres: f64) -> Value {
    number(format_mm(metres))
}

/// A value to nine decimals.
fn dec(value: f64) -> Value {
    number(format_decimal(value))
}

fn text(s: &str) -> Value {
    Value::from(s)
}

fn array(values: impl IntoIterator<Item = Value>) -> Value {
    Value::Array(values.into_iter().collect::<Array>())
}

/// A point in mm: `[x, y, z]`.
fn point_mm(p: DVec3) -> Value {
    array([mm(p.x), mm(p.y), mm(p.z)])
}

/// A vector as the file writes it: `[x, y, z]`, nine decimals.
fn vector(v: DVec3) -> Value {
    array([dec(v.x), dec(v.y), dec(v.z)])
}

/// The sprung-mass keys of `[vehicle]`.
fn mass_keys(t: &mut Table, m: &MassProperties) {
    put(t, "mass_kg", dec(m.mass));
    put(t, "cg_x_mm", mm(m.cg_x));
    match m.pitch {
        PitchSpec::Gyradius(k) => put(t, "pitch_gyradius_mm", mm(k)),
        PitchSpec::Inertia(i) => put(t, "pitch_inertia_kg_m2", dec(i)),
    }
    if let Some(i) = m.roll_inertia {
        put(t, "roll_inertia_kg_m2", dec(i));
    }
}

/// The `[handling]` table.
fn handling_table(h: &HandlingSetup) -> Table {
    let per_deg = |v: f64| dec(per_rad_to_per_deg(v));
    let compliance = |v: f64| dec(rad_per_n_to_deg_per_kn(v));
    let mut t = table();
    put(&mut t, "speed_kph", dec(mps_to_kph(h.speed)));
    put(&mut t, "steering_ratio", dec(h.steering_ratio));
    put(&mut t, "yaw_inertia_kg_m2", dec(h.yaw_inertia));
    put(&mut t, "roll_yaw_product_kg_m2", dec(h.roll_yaw_product));
    let front = per_deg(h.front_cornering_stiffness);
    put(&mut t, "front_cornering_stiffness_n_per_deg", front);
    let rear = per_deg(h.rear_cornering_stiffness);
    put(&mut t, "rear_cornering_stiffness_n_per_deg", rear);
    put(
        &mut t,
        "camber_stiffness_n_per_deg",
        per_deg(h.camber_stiffness),
    );
    put(&mut t, "load_sensitivity", dec(h.load_sensitivity));
    let front = compliance(h.front_steer_compliance);
    put(&mut t, "front_steer_compliance_deg_per_kn", front);
    let rear = compliance(h.rear_steer_compliance);
    put(&mut t, "rear_steer_compliance_deg_per_kn", rear);
    t
}

/// One axle's `[p]` table and its sub-tables.
fn axle_table(axle: &AxleDesign) -> Table {
    let mut t = table();
    axle_keys(&mut t, axle);
    t.insert("hardpoints", Item::Table(points_table(&axle.hardpoints)));
    if !axle.right_overrides.is_empty() {
        let right = points_table(&axle.right_overrides);
        t.insert("right_hardpoints", Item::Table(right));
    }
    if let Some(e) = &axle.elastics {
        elastic_tables(&mut t, e);
    }
    t.insert("wheel", Item::Table(wheel_table(axle)));
    if let Some(setup) = setup_table(&axle.setup) {
        t.insert("setup", Item::Table(setup));
    }
    compliance_tables(&mut t, &axle.compliance);
    if let Some(origin) = axle.chrono_origin {
        let mut chrono = table();
        put(&mut chrono, "origin_mm", point_mm(origin));
        t.insert("chrono", Item::Table(chrono));
    }
    t
}

/// The keys of `[p]` itself: topology, brakes, drive, the mounts, the unsprung mass.
fn axle_keys(t: &mut Table, axle: &AxleDesign) {
    put(t, "topology", text(axle.topology.file_name()));
    let brakes = match axle.brakes {
        Brakes::Outboard => "outboard",
        Brakes::Inboard => "inboard",
    };
    let drive = match axle.drive {
        Drive::None => "none",
        Drive::HalfShaft => "half_shaft",
        Drive::SolidAxle => "solid_axle",
    };
    put(t, "brakes", text(brakes));
    put(t, "drive", text(drive));
    if let Some(n) = axle.steer_link {
        put(t, "steer_link", text(&format!("link{n}")));
    }
    let mount = |m: LowerMount| text(&m.file_name());
    put(t, "spring_lower_on", mount(axle.spring_lower_on));
    if axle.topology != Topology::MacPherson {
        put(t, "damper_lower_on", mount(axle.damper_lower_on));
    }
    let given = |id| axle.hardpoints.get(id).is_some();
    if given(PointId::PushrodOuter) {
        put(t, "pushrod_on", mount(axle.actuation.pushrod_on));
    }
    if given(PointId::ArbPivot) {
        put(t, "arb_link_on", mount(axle.actuation.arb_link_on));
        put(t, "arb_type", text(axle.actuation.bar_kind.file_name()));
    }
    if let Some(e) = &axle.elastics {
        put(t, "unsprung_mass_kg", dec(e.unsprung_mass));
        if let Some(kt) = e.tyre_rate {
            put(t, "tyre_rate_n_per_mm", dec(n_per_m_to_n_per_mm(kt)));
        }
    }
}

/// `[p.hardpoints]` or `[p.right_hardpoints]`.
fn points_table(points: &Hardpoints) -> Table {
    let mut t = table();
    for (point, xyz) in points.iter() {
        put(&mut t, point.name(), point_mm(xyz));
    }
    t
}

/// `[p.wheel]`.
fn wheel_table(axle: &AxleDesign) -> Table {
    let w = &axle.wheel;
    let mut t = table();
    put(
        &mut t,
        "static_camber_deg",
        dec(rad_to_deg(w.static_camber)),
    );
    put(&mut t, "static_toe_deg", dec(rad_to_deg(w.static_toe)));
    put(&mut t, "tyre_loaded_radius_mm", mm(w.tyre_loaded_radius));
    if let Some(size) = &w.tyre {
        let size = crate::io::tyre_size::format_tyre_size(size);
        put(&mut t, "tyre", text(&size));
    }
    if let Some(file) = &axle.tyre_file {
        put(&mut t, "tyre_file", text(file));
    }
    if let Some(inertia) = w.spin_inertia {
        put(&mut t, "spin_inertia_kg_m2", dec(inertia));
    }
    t
}

/// A frame subframe's `[p.subframe.nodes]` and `[[p.subframe.members]]`.
fn frame_tables(subframe: &mut Table, frame: &FrameSpec) {
    if !frame.nodes.is_empty() {
        let mut nodes = table();
        for (name, at) in &frame.nodes {
            put(&mut nodes, name, point_mm(*at));
        }
        subframe.insert("nodes", Item::Table(nodes));
    }
    if !frame.members.is_empty() {
        let members: ArrayOfTables = frame.members.iter().map(member_table).collect();
        subframe.insert("members", Item::ArrayOfTables(members));
    }
}

/// One `[[p.subframe.members]]`: its ends, its section, its orientation and each material
/// constant only where it is not steel's (the reader's default).
fn member_table(m: &MemberSpec) -> Table {
    let mut t = table();
    put(&mut t, "from", text(&m.from.to_string()));
    put(&mut t, "to", text(&m.to.to_string()));
    match m.section {
        Section::Tube { outer, wall } => put(&mut t, "tube", array([mm(outer), mm(wall)])),
        Section::General { area, iy, iz, j } => {
            put(&mut t, "area_mm2", dec(Unit::Mm2.from_si(area)));
            put(&mut t, "iy_mm4", dec(Unit::Mm4.from_si(iy)));
            put(&mut t, "iz_mm4", dec(Unit::Mm4.from_si(iz)));
            put(&mut t, "j_mm4", dec(Unit::Mm4.from_si(j)));
        }
    }
    if let Some(o) = m.orientation {
        put(&mut t, "orientation", vector(o));
    }
    if m.e != STEEL.0 {
        put(&mut t, "e_gpa", dec(pa_to_gpa(m.e)));
    }
    if m.g != STEEL.1 {
        put(&mut t, "g_gpa", dec(pa_to_gpa(m.g)));
    }
    if m.density != STEEL.2 {
        put(&mut t, "density_kg_m3", dec(m.density));
    }
    t
}

/// An imported subframe matrix's keys (the file itself is the FE tool's) and its grids.
fn condensed_keys(subframe: &mut Table, c: &CondensedSpec) {
    put(subframe, "stiffness_file", text(&c.file.replace('\\', "/")));
    if let Some(name) = &c.matrix_name {
        put(subframe, "matrix", text(name));
    }
    let length = if c.length_to_m == 1.0 { "m" } else { "mm" };
    let force = if c.force_to_n == 1.0 { "N" } else { "kN" };
    put(subframe, "length_unit", text(length));
    put(subframe, "force_unit", text(force));
    if !c.grids.is_empty() {
        let mut grids = table();
        for (grid, name) in &c.grids {
            put(&mut grids, grid, text(name));
        }
        subframe.insert("grids", Item::Table(grids));
    }
}

/// The `[p.setup]` table, when anything is adjusted.
fn setup_table(s: &SetupAdjustments) -> Option<Table> {
    if s.is_none() && s.shim_normal.is_none() {
        return None;
    }
    let mut t = table();
    for (key, value) in [
        ("tie_rod_change_mm", s.tie_rod),
        ("camber_shim_mm", s.camber_shim),
        ("pushrod_change_mm", s.pushrod),
    ] {
        if value != 0.0 {
            put(&mut t, key, mm(value));
        }
    }
    if let Some(n) = s.shim_normal {
        put(&mut t, "shim_normal", vector(n));
    }
    Some(t)
}

/// The `[p.kc]`, `[p.subframe]` and `[p.bushings.POINT]` tables, when the axle has them.
fn compliance_tables(axle: &mut Table, c: &ComplianceSetup) {
    if c.static_load != 0.0 || c.rack_on_subframe {
        let mut kc = table();
        put(&mut kc, "static_load_n", dec(c.static_load));
        let rack = if c.rack_on_subframe {
            "subframe"
        } else {
            "body"
        };
        put(&mut kc, "rack_on", text(rack));
        axle.insert("kc", Item::Table(kc));
    }
    if let Some(sf) = &c.subframe {
        let names = |points: &[PointId]| array(points.iter().map(|p| text(p.name())));
        let mut subframe = table();
        put(&mut subframe, "carries", names(&sf.carries));
        put(&mut subframe, "mounts", names(&sf.mounts));
        match &sf.elastic {
            Some(SubframeElastic::Frame(frame)) => frame_tables(&mut subframe, frame),
            Some(SubframeElastic::Condensed(c)) => condensed_keys(&mut subframe, c),
            None => {}
        }
        axle.insert("subframe", Item::Table(subframe));
    }
    if !c.bushings.is_empty() {
        let mut bushings = implicit_table();
        for (point, b) in &c.bushings {
            bushings.insert(point.name(), Item::Table(bushing_table(b)));
        }
        axle.insert("bushings", Item::Table(bushings));
    }
}

/// One `[p.bushings.POINT]`: its rates (N/mm, N·m/deg) and any load–deflection curves.
fn bushing_table(b: &crate::kinematics::BushingSpec) -> Table {
    let rate = |r: BushingRate| dec(r.unit().from_si(r.get(&b.form).unwrap_or(f64::NAN)));
    let mut t = table();
    match b.form {
        BushingForm::Axisymmetric { axis, .. } => {
            for &r in BushingRate::of(&b.form) {
                put(&mut t, r.file_key(), rate(r));
            }
            if let Some(axis) = axis {
                put(&mut t, "axis", vector(axis));
            }
        }
        BushingForm::Orthotropic {
            frame_x, frame_y, ..
        } => {
            put(&mut t, "frame_x", vector(frame_x));
            put(&mut t, "frame_y", vector(frame_y));
            // Each array's three components, x, y, z.
            for components in BushingRate::of(&b.form).chunks(3) {
                put(
                    &mut t,
                    components[0].file_key(),
                    array(components.iter().map(|&r| rate(r))),
                );
            }
        }
    }
    let names = [
        ("curve_x_mm_n", Unit::Mm),
        ("curve_y_mm_n", Unit::Mm),
        ("curve_z_mm_n", Unit::Mm),
        ("curve_rx_deg_nm", Unit::Deg),
        ("curve_ry_deg_nm", Unit::Deg),
        ("curve_rz_deg_nm", Unit::Deg),
    ];
    for ((name, unit), curve) in names.iter().zip(&b.curves) {
        if let Some(points) = curve {
            let pairs = points
                .iter()
                .map(|(d, f)| array([dec(unit.from_si(*d)), dec(*f)]));
            put(&mut t, name, array(pairs));
        }
    }
    t
}

/// The spring, bar, heave spring and damper tables of an axle.
fn elastic_tables(axle: &mut Table, e: &ElasticSetup) {
    let per_mm = |n_per_m: f64| dec(n_per_m_to_n_per_mm(n_per_m));
    if let Some(spring) = e.spring {
        let mut t = table();
        match spring {
            SpringSpec::AtSpring(k) => put(&mut t, "rate_n_per_mm", per_mm(k)),
            SpringSpec::AtWheel(k) => put(&mut t, "wheel_rate_n_per_mm", per_mm(k)),
            SpringSpec::TorsionBar(k) => {
                put(
                    &mut t,
                    "torsion_bar_nm_per_deg",
                    dec(Unit::NmPerDeg.from_si(k)),
                );
            }
        }
        if let Some(free) = e.spring_free_length {
            put(&mut t, "free_length_mm", mm(free));
        }
        axle.insert("spring", Item::Table(t));
    }
    if let Some(arb) = e.arb {
        let mut t = table();
        match arb.bar {
            BarSpec::Rate(rate) => {
                put(
                    &mut t,
                    "torsional_rate_nm_per_deg",
                    dec(per_rad_to_per_deg(rate)),
                );
            }
            BarSpec::Round {
                diameter,
                inner_diameter,
                active_length,
                shear_modulus,
            } => {
                put(&mut t, "diameter_mm", mm(diameter));
                if inner_diameter > 0.0 {
                    put(&mut t, "inner_diameter_mm", mm(inner_diameter));
                }
                put(&mut t, "active_length_mm", mm(active_length));
                put(&mut t, "shear_modulus_gpa", dec(pa_to_gpa(shear_modulus)));
            }
        }
        if let Some(linkage) = arb.linkage {
            put(&mut t, "lever_arm_mm", mm(linkage.lever_arm));
            put(&mut t, "motion_ratio", dec(linkage.motion_ratio));
        }
        axle.insert("arb", Item::Table(t));
    }
    if let Some(rate) = e.heave_rate {
        let mut t = table();
        put(&mut t, "rate_n_per_mm", per_mm(rate));
        axle.insert("heave", Item::Table(t));
    }
    if let Some(d) = e.damper {
        let mut t = table();
        put(&mut t, "rate_n_s_per_m", dec(d.rate));
        if let Some(b) = d.bump {
            put(&mut t, "bump_n_s_per_m", dec(b));
        }
        if let Some(r) = d.rebound {
            put(&mut t, "rebound_n_s_per_m", dec(r));
        }
        axle.insert("damper", Item::Table(t));
    }
}
