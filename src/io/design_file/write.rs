//! [`Design`] → design TOML that [`super::parse_design`] reads back to an equal design.

use std::fmt::Write as _;

use crate::io::number::{format_decimal, format_mm};
use glam::DVec3;

use crate::kinematics::{
    AxleDesign, AxlePosition, BarSpec, Brakes, BushingForm, ComplianceSetup, CondensedSpec, Design,
    Drive, ElasticSetup, FrameSpec, HandlingSetup, Hardpoints, LowerMount, MassProperties,
    PitchSpec, PointId, STEEL, Section, SetupAdjustments, SpringSpec, SubframeElastic, Topology,
};
use crate::units::{
    Unit, mps_to_kph, n_per_m_to_n_per_mm, pa_to_gpa, per_rad_to_per_deg, rad_per_n_to_deg_per_kn,
    rad_to_deg,
};

use super::FORMAT_VERSION;

/// Writes a design as TOML that [`super::parse_design`] reads back to an equal design (coordinates
/// to the nanometre, see `format_mm`).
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
        write_mass(&mut out, m);
    }
    if let Some(h) = &v.handling {
        write_handling(&mut out, h);
    }
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        if let Some(axle) = design.axle(position) {
            write_axle(&mut out, position.name(), axle);
        }
    }
    out
}

/// The sprung-mass keys of `[vehicle]`.
fn write_mass(out: &mut String, m: &MassProperties) {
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

/// The `[handling]` table.
fn write_handling(out: &mut String, h: &HandlingSetup) {
    let per_deg = |v: f64| format_decimal(per_rad_to_per_deg(v));
    let _ = writeln!(out, "\n[handling]");
    let _ = writeln!(out, "speed_kph = {}", format_decimal(mps_to_kph(h.speed)));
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
        format_decimal(rad_per_n_to_deg_per_kn(h.front_steer_compliance))
    );
    let _ = writeln!(
        out,
        "rear_steer_compliance_deg_per_kn = {}",
        format_decimal(rad_per_n_to_deg_per_kn(h.rear_steer_compliance))
    );
}

/// The `[p]` table of one axle and its sub-tables.
fn write_axle(out: &mut String, p: &str, axle: &AxleDesign) {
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
    let mount = LowerMount::file_name;
    let _ = writeln!(out, "spring_lower_on = \"{}\"", mount(axle.spring_lower_on));
    if axle.topology != Topology::MacPherson {
        let _ = writeln!(out, "damper_lower_on = \"{}\"", mount(axle.damper_lower_on));
    }
    let given = |id| axle.hardpoints.get(id).is_some();
    if given(PointId::PushrodOuter) {
        let _ = writeln!(out, "pushrod_on = \"{}\"", mount(axle.actuation.pushrod_on));
    }
    if given(PointId::ArbPivot) {
        let _ = writeln!(
            out,
            "arb_link_on = \"{}\"",
            mount(axle.actuation.arb_link_on)
        );
        let _ = writeln!(
            out,
            "arb_type = \"{}\"",
            axle.actuation.bar_kind.file_name()
        );
    }
    if let Some(e) = &axle.elastics {
        let _ = writeln!(
            out,
            "unsprung_mass_kg = {}",
            format_decimal(e.unsprung_mass)
        );
        if let Some(kt) = e.tyre_rate {
            let _ = writeln!(
                out,
                "tyre_rate_n_per_mm = {}",
                format_decimal(n_per_m_to_n_per_mm(kt))
            );
        }
    }
    let table = |out: &mut String, name: &str, points: &Hardpoints| {
        let _ = writeln!(out, "\n[{p}.{name}]");
        for (point, xyz) in points.iter() {
            let _ = writeln!(
                out,
                "{point} = [{}, {}, {}]",
                format_mm(xyz.x),
                format_mm(xyz.y),
                format_mm(xyz.z)
            );
        }
    };
    table(out, "hardpoints", &axle.hardpoints);
    if !axle.right_overrides.is_empty() {
        table(out, "right_hardpoints", &axle.right_overrides);
    }
    if let Some(e) = &axle.elastics {
        write_elastics(out, p, e);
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
    if let Some(size) = &w.tyre {
        let _ = writeln!(
            out,
            "tyre = \"{}\"",
            crate::io::tyre_size::format_tyre_size(size)
        );
    }
    if let Some(file) = &axle.tyre_file {
        let _ = writeln!(out, "tyre_file = {}", toml_string(file));
    }
    if let Some(inertia) = w.spin_inertia {
        let _ = writeln!(out, "spin_inertia_kg_m2 = {}", format_decimal(inertia));
    }
    write_setup(out, p, &axle.setup);
    write_compliance(out, p, &axle.compliance);
    if let Some(origin) = axle.chrono_origin {
        let _ = writeln!(
            out,
            "\n[{p}.chrono]\norigin_mm = [{}, {}, {}]",
            format_mm(origin.x),
            format_mm(origin.y),
            format_mm(origin.z)
        );
    }
}

/// A frame subframe's `[p.subframe.nodes]` and `[[p.subframe.members]]`.
fn write_frame(out: &mut String, p: &str, frame: &FrameSpec) {
    if !frame.nodes.is_empty() {
        let _ = writeln!(out, "\n[{p}.subframe.nodes]");
        for (name, at) in &frame.nodes {
            let mm = |v: f64| format_mm(v);
            let _ = writeln!(out, "{name} = [{}, {}, {}]", mm(at.x), mm(at.y), mm(at.z));
        }
    }
    for m in &frame.members {
        let _ = writeln!(out, "\n[[{p}.subframe.members]]");
        let _ = writeln!(out, "from = \"{}\"", m.from);
        let _ = writeln!(out, "to = \"{}\"", m.to);
        match m.section {
            Section::Tube { outer, wall } => {
                let _ = writeln!(out, "tube = [{}, {}]", format_mm(outer), format_mm(wall));
            }
            Section::General { area, iy, iz, j } => {
                let _ = writeln!(
                    out,
                    "area_mm2 = {}",
                    format_decimal(Unit::Mm2.from_si(area))
                );
                let _ = writeln!(out, "iy_mm4 = {}", format_decimal(Unit::Mm4.from_si(iy)));
                let _ = writeln!(out, "iz_mm4 = {}", format_decimal(Unit::Mm4.from_si(iz)));
                let _ = writeln!(out, "j_mm4 = {}", format_decimal(Unit::Mm4.from_si(j)));
            }
        }
        if let Some(o) = m.orientation {
            let _ = writeln!(out, "orientation = {}", vector_text(o));
        }
        // Each material constant only where it is not steel's (the reader's default).
        if m.e != STEEL.0 {
            let _ = writeln!(out, "e_gpa = {}", format_decimal(pa_to_gpa(m.e)));
        }
        if m.g != STEEL.1 {
            let _ = writeln!(out, "g_gpa = {}", format_decimal(pa_to_gpa(m.g)));
        }
        if m.density != STEEL.2 {
            let _ = writeln!(out, "density_kg_m3 = {}", format_decimal(m.density));
        }
    }
}

/// An imported subframe matrix's keys (the file itself is the FE tool's).
fn write_condensed(out: &mut String, p: &str, c: &CondensedSpec) {
    let _ = writeln!(out, "stiffness_file = \"{}\"", c.file.replace('\\', "/"));
    if let Some(name) = &c.matrix_name {
        let _ = writeln!(out, "matrix = \"{name}\"");
    }
    let length = if c.length_to_m == 1.0 { "m" } else { "mm" };
    let force = if c.force_to_n == 1.0 { "N" } else { "kN" };
    let _ = writeln!(out, "length_unit = \"{length}\"");
    let _ = writeln!(out, "force_unit = \"{force}\"");
    if !c.grids.is_empty() {
        let _ = writeln!(out, "\n[{p}.subframe.grids]");
        for (grid, name) in &c.grids {
            let _ = writeln!(out, "\"{grid}\" = \"{name}\"");
        }
    }
}

/// A vector as the file writes it: `[x, y, z]`, nine decimals.
fn vector_text(v: DVec3) -> String {
    format!(
        "[{}, {}, {}]",
        format_decimal(v.x),
        format_decimal(v.y),
        format_decimal(v.z)
    )
}

/// The `[p.setup]` table, when anything is adjusted.
fn write_setup(out: &mut String, p: &str, s: &SetupAdjustments) {
    if s.is_none() && s.shim_normal.is_none() {
        return;
    }
    let _ = writeln!(out, "\n[{p}.setup]");
    for (key, value) in [
        ("tie_rod_change_mm", s.tie_rod),
        ("camber_shim_mm", s.camber_shim),
        ("pushrod_change_mm", s.pushrod),
    ] {
        if value != 0.0 {
            let _ = writeln!(out, "{key} = {}", format_mm(value));
        }
    }
    if let Some(n) = s.shim_normal {
        let _ = writeln!(out, "shim_normal = {}", vector_text(n));
    }
}

/// The `[p.kc]`, `[p.subframe]` and `[p.bushings.POINT]` tables, when the axle has them.
fn write_compliance(out: &mut String, p: &str, c: &ComplianceSetup) {
    if c.static_load != 0.0 || c.rack_on_subframe {
        let _ = writeln!(out, "\n[{p}.kc]");
        let _ = writeln!(out, "static_load_n = {}", format_decimal(c.static_load));
        let rack = if c.rack_on_subframe {
            "subframe"
        } else {
            "body"
        };
        let _ = writeln!(out, "rack_on = \"{rack}\"");
    }
    if let Some(sf) = &c.subframe {
        let list = |points: &[PointId]| {
            let names: Vec<String> = points.iter().map(|p| format!("\"{p}\"")).collect();
            names.join(", ")
        };
        let _ = writeln!(out, "\n[{p}.subframe]");
        let _ = writeln!(out, "carries = [{}]", list(&sf.carries));
        let _ = writeln!(out, "mounts = [{}]", list(&sf.mounts));
        match &sf.elastic {
            Some(SubframeElastic::Frame(frame)) => write_frame(out, p, frame),
            Some(SubframeElastic::Condensed(c)) => write_condensed(out, p, c),
            None => {}
        }
    }

    for (point, b) in &c.bushings {
        let _ = writeln!(out, "\n[{p}.bushings.{point}]");
        let per_mm = |k: f64| format_decimal(n_per_m_to_n_per_mm(k));
        let per_deg = |k: f64| format_decimal(per_rad_to_per_deg(k));
        match b.form {
            BushingForm::Axisymmetric {
                radial,
                axial,
                conical,
                torsional,
                axis,
            } => {
                let _ = writeln!(out, "radial_n_per_mm = {}", per_mm(radial));
                let _ = writeln!(out, "axial_n_per_mm = {}", per_mm(axial));
                let _ = writeln!(out, "conical_nm_per_deg = {}", per_deg(conical));
                let _ = writeln!(out, "torsional_nm_per_deg = {}", per_deg(torsional));
                if let Some(axis) = axis {
                    let _ = writeln!(out, "axis = {}", vector_text(axis));
                }
            }
            BushingForm::Orthotropic {
                frame_x,
                frame_y,
                translational,
                rotational,
            } => {
                let _ = writeln!(out, "frame_x = {}", vector_text(frame_x));
                let _ = writeln!(out, "frame_y = {}", vector_text(frame_y));
                let t = translational.map(per_mm).join(", ");
                let r = rotational.map(per_deg).join(", ");
                let _ = writeln!(out, "translational_n_per_mm = [{t}]");
                let _ = writeln!(out, "rotational_nm_per_deg = [{r}]");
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
                let pairs: Vec<String> = points
                    .iter()
                    .map(|(d, f)| {
                        format!(
                            "[{}, {}]",
                            format_decimal(unit.from_si(*d)),
                            format_decimal(*f)
                        )
                    })
                    .collect();
                let _ = writeln!(out, "{name} = [{}]", pairs.join(", "));
            }
        }
    }
}

/// The spring, bar and damper tables of an axle.
fn write_elastics(out: &mut String, p: &str, e: &ElasticSetup) {
    let per_mm = |n_per_m: f64| format_decimal(n_per_m_to_n_per_mm(n_per_m));
    if let Some(spring) = e.spring {
        let _ = writeln!(out, "\n[{p}.spring]");
        match spring {
            SpringSpec::AtSpring(k) => {
                let _ = writeln!(out, "rate_n_per_mm = {}", per_mm(k));
            }
            SpringSpec::AtWheel(k) => {
                let _ = writeln!(out, "wheel_rate_n_per_mm = {}", per_mm(k));
            }
            SpringSpec::TorsionBar(k) => {
                let _ = writeln!(
                    out,
                    "torsion_bar_nm_per_deg = {}",
                    format_decimal(Unit::NmPerDeg.from_si(k))
                );
            }
        }
        if let Some(free) = e.spring_free_length {
            let _ = writeln!(out, "free_length_mm = {}", format_mm(free));
        }
    }
    if let Some(arb) = e.arb {
        let _ = writeln!(out, "\n[{p}.arb]");
        match arb.bar {
            BarSpec::Rate(rate) => {
                let _ = writeln!(
                    out,
                    "torsional_rate_nm_per_deg = {}",
                    format_decimal(per_rad_to_per_deg(rate))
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
                    format_decimal(pa_to_gpa(shear_modulus))
                );
            }
        }
        if let Some(linkage) = arb.linkage {
            let _ = writeln!(out, "lever_arm_mm = {}", format_mm(linkage.lever_arm));
            let _ = writeln!(
                out,
                "motion_ratio = {}",
                format_decimal(linkage.motion_ratio)
            );
        }
    }
    if let Some(rate) = e.heave_rate {
        let _ = writeln!(out, "\n[{p}.heave]");
        let _ = writeln!(
            out,
            "rate_n_per_mm = {}",
            format_decimal(n_per_m_to_n_per_mm(rate))
        );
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
