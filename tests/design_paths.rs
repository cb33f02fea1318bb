//! Paths into a design (`front.hardpoints.tierod_inner.z`) read and write the very number the
//! design file holds at that key, in the key's unit; unknown paths list what exists.

mod common;

use common::presets;
use hardpoint::design_path::DesignPath;
use hardpoint::io::{parse_design, write_design};

/// TOML text read as a value.
fn toml(text: &str) -> toml::Value {
    text.parse::<toml::Table>().expect("TOML").into()
}

/// The number at a dotted path in TOML (a point coordinate being `[x, y, z]`).
fn toml_number(root: &toml::Value, path: &str) -> Option<f64> {
    let mut value = root;
    let segments: Vec<&str> = path.split('.').collect();
    for (i, segment) in segments.iter().enumerate() {
        if let (Some(array), Some(axis)) = (
            value.as_array(),
            ["x", "y", "z"].iter().position(|a| a == segment),
        ) {
            value = array.get(axis)?;
            assert_eq!(i, segments.len() - 1, "{path}");
            break;
        }
        // An array of tables (a subframe's members) by its 1-based number; a tube's pair.
        if let (Some(array), Ok(n)) = (value.as_array(), segment.parse::<usize>()) {
            value = array.get(n.checked_sub(1)?)?;
            continue;
        }
        if let Some(k) = ["tube_od_mm", "tube_wall_mm"]
            .iter()
            .position(|t| t == segment)
        {
            value = value.get("tube")?.as_array()?.get(k)?;
            continue;
        }
        value = value.get(segment)?;
    }
    value
        .as_float()
        .or_else(|| value.as_integer().map(|i| i as f64))
}

#[test]
fn every_path_reads_the_files_number_and_a_write_lands_at_its_key() {
    for (name, design) in presets() {
        let text = toml(&write_design(&design));
        let paths = DesignPath::all(&design);
        assert!(paths.len() > 60, "{name}: {} paths", paths.len());
        for path in &paths {
            let resolved = DesignPath::resolve(path, &design).expect(path);
            let value = resolved.get(&design).expect(path);
            // A solid bar's inner diameter (0) and a steel member's material are the numbers
            // the file leaves out.
            let steel = [("e_gpa", 210.0), ("g_gpa", 81.0), ("density_kg_m3", 7850.0)];
            let default = path
                .ends_with("arb.inner_diameter_mm")
                .then_some(0.0)
                .or_else(|| {
                    steel
                        .iter()
                        .find(|(k, _)| path.contains(".subframe.members.") && path.ends_with(k))
                        .map(|(_, v)| *v)
                });
            let in_file = toml_number(&text, path)
                .or(default)
                .unwrap_or_else(|| panic!("{name}: {path}"));
            assert!(
                (value - in_file).abs() <= 1e-9 * in_file.abs().max(1.0),
                "{name}: {path} reads {value}, the file has {in_file}"
            );
            // A write of a new value is what the file then holds at that key.
            let target = in_file * 1.01 + 0.5;
            let mut edited = design.clone();
            resolved.set(&mut edited, target).expect(path);
            let edited_text = toml(&write_design(&edited));
            let written = toml_number(&edited_text, path).expect(path);
            assert!(
                (written - target).abs() <= 1e-9 * target.abs().max(1.0),
                "{name}: {path} set to {target}, written {written}"
            );
            // Nothing else moved.
            for other in paths.iter().filter(|p| *p != path) {
                assert_eq!(
                    toml_number(&edited_text, other),
                    toml_number(&text, other),
                    "{name}: setting {path} changed {other}"
                );
            }
        }
    }
}

#[test]
fn the_paths_a_user_writes_resolve_with_their_units() {
    let (_, design) = presets().into_iter().next().expect("saloon");
    let text = toml(&write_design(&design));
    for (path, unit) in [
        ("front.hardpoints.tierod_inner.z", "mm"),
        ("front.spring.rate_n_per_mm", "N/mm"),
        ("front.wheel.static_camber_deg", "deg"),
        ("vehicle.cg_height_mm", "mm"),
    ] {
        let resolved = DesignPath::resolve(path, &design).expect(path);
        assert_eq!(resolved.unit().symbol(), unit, "{path}");
        assert_eq!(resolved.get(&design), toml_number(&text, path), "{path}");
    }
    // A spring rate is N/mm in the path and N/m inside: 25 N/mm is 25000 N/m.
    let mut edited = design.clone();
    DesignPath::resolve("front.spring.rate_n_per_mm", &design)
        .expect("path")
        .set(&mut edited, 25.0)
        .expect("set");
    let spring = edited.front.as_ref().and_then(|a| a.elastics?.spring);
    assert_eq!(
        spring,
        Some(hardpoint::kinematics::SpringSpec::AtSpring(25_000.0))
    );
    let back = parse_design(&write_design(&edited)).expect("reads back");
    assert_eq!(back, edited);
}

#[test]
fn unknown_paths_are_errors_that_list_what_exists() {
    let (_, design) = presets().into_iter().next().expect("saloon");
    let cases = [
        (
            "front.hardpoints.tierod_innr.z",
            "front.hardpoints has:",
            "tierod_inner",
        ),
        (
            "front.hardpoints.tierod_inner.w",
            "front.hardpoints.tierod_inner has:",
            "x, y, z",
        ),
        ("front.spring.rate", "front.spring has:", "rate_n_per_mm"),
        ("middle.spring.rate_n_per_mm", "the design has:", "front"),
        ("front.sprung", "front has:", "hardpoints"),
        ("vehicle.wheelbase", "vehicle has:", "wheelbase_mm"),
    ];
    for (path, listed, choice) in cases {
        let message = DesignPath::resolve(path, &design)
            .expect_err(path)
            .to_string();
        assert!(
            message.contains(path) && message.contains(listed) && message.contains(choice),
            "{path}: {message}"
        );
    }
    // A value the design does not give (a point it lacks, a round bar's torsional rate) is
    // not a path of this design.
    assert!(DesignPath::resolve("front.hardpoints.strut_top.z", &design).is_err());
    assert!(DesignPath::resolve("front.arb.torsional_rate_nm_per_deg", &design).is_err());
    assert!(DesignPath::resolve("front.arb.diameter_mm", &design).is_ok());
    let path = DesignPath::resolve("front.hardpoints.lca_front.x", &design).expect("path");
    let mut edited = design.clone();
    assert!(path.set(&mut edited, f64::NAN).is_err());
    assert_eq!(edited, design, "a refused value changes nothing");
}

#[test]
fn every_paths_key_carries_its_unit() {
    use hardpoint::units::Unit;
    for (name, design) in presets() {
        for path in DesignPath::all(&design) {
            let unit = DesignPath::resolve(&path, &design).expect(&path).unit();
            if path.contains("hardpoints.") {
                assert_eq!(unit, Unit::Mm, "{name}: {path}");
                continue;
            }
            // An orthotropic bushing's component (`translational_n_per_mm.x`) is its array's key.
            let key = ["x", "y", "z"]
                .iter()
                .find_map(|a| path.strip_suffix(&format!(".{a}")))
                .unwrap_or(&path);
            let suffix = unit.key_suffix();
            assert!(
                key.ends_with(&format!("_{suffix}"))
                    || (suffix.is_empty() && !key.ends_with("_mm")),
                "{name}: {path} is in {} (suffix `{suffix}`)",
                unit.symbol()
            );
        }
    }
}
