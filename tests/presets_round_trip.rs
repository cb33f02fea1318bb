//! Every shipped preset loads, sweeps, exports and re-imports identically.

mod common;

use common::{axle, presets, sweep};
use hardpoint::io::{
    parse_design, parse_hardpoint_table, write_design, write_hardpoint_table, write_sweep_csv,
};
use hardpoint::kinematics::PointId;
use hardpoint::kinematics::{AxlePosition, Motion, TravelReference};

#[test]
fn presets_directory_matches_the_compiled_in_list() {
    let mut on_disk: Vec<String> =
        std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/presets"))
            .expect("presets/")
            .filter_map(|e| e.ok())
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .map(|p| p.file_stem().expect("stem").to_string_lossy().into_owned())
            .collect();
    on_disk.sort();
    let mut compiled: Vec<String> = hardpoint::io::presets::PRESETS
        .iter()
        .map(|(n, _)| n.to_string())
        .collect();
    compiled.sort();
    assert_eq!(on_disk, compiled);
}

#[test]
fn the_presets_cover_the_three_topologies() {
    use hardpoint::kinematics::Topology;
    let topologies: Vec<Topology> = presets()
        .iter()
        .flat_map(|(_, d)| [d.front.as_ref(), d.rear.as_ref()])
        .flatten()
        .map(|a| a.topology)
        .collect();
    for t in [
        Topology::DoubleWishbone,
        Topology::MacPherson,
        Topology::FiveLink,
    ] {
        assert!(topologies.contains(&t), "no preset uses {t:?}");
    }
}

#[test]
fn every_preset_round_trips_through_its_own_format() {
    for (name, design) in presets() {
        let text = write_design(&design);
        let again = parse_design(&text).unwrap_or_else(|e| panic!("{name}: {e}\n{text}"));
        assert_eq!(again, design, "{name}: design file round trip");
        assert_eq!(write_design(&again), text, "{name}: written text is stable");
    }
}

#[test]
fn every_preset_exports_and_reimports_its_hardpoint_tables_exactly() {
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            let Some(axle_design) = design.axle(position) else {
                continue;
            };
            let csv = write_hardpoint_table(&axle_design.hardpoints, &axle_design.right_overrides);
            assert!(csv.starts_with(
                "# convention: iso (X forward, Y left, Z up; mm)\nname,x_mm,y_mm,z_mm\n"
            ));
            let back = parse_hardpoint_table(&csv, axle_design.topology).expect("reimport");
            assert_eq!(
                back.left,
                axle_design.hardpoints,
                "{name} {}",
                position.name()
            );
            assert_eq!(back.right, axle_design.right_overrides);
            assert_eq!(write_hardpoint_table(&back.left, &back.right), csv);
        }
    }
}

#[test]
fn right_side_overrides_survive_export_and_import() {
    let (_, design) = presets().into_iter().next().expect("a preset");
    let mut axle_design = design.front.clone().expect("front");
    let mirrored = axle_design.hardpoints.mirrored();
    let moved =
        mirrored.get(PointId::TierodInner).expect("point") + glam::DVec3::new(0.0, 0.0, 0.004);
    axle_design.right_overrides.set(PointId::TierodInner, moved);
    let csv = write_hardpoint_table(&axle_design.hardpoints, &axle_design.right_overrides);
    assert!(
        csv.lines().nth(1) == Some("name,x_mm,y_mm,z_mm,side"),
        "{csv}"
    );
    assert!(csv.contains(",right\n"), "{csv}");
    let back = parse_hardpoint_table(&csv, axle_design.topology).expect("reimport");
    assert_eq!(back.left, axle_design.hardpoints);
    assert_eq!(back.right, axle_design.right_overrides);
    assert_eq!(write_hardpoint_table(&back.left, &back.right), csv);
}

#[test]
fn every_preset_sweeps_every_motion_and_the_reimported_design_sweeps_identically() {
    for (name, design) in presets() {
        let reimported = parse_design(&write_design(&design)).expect("round trip");
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            if design.axle(position).is_none() {
                continue;
            }
            let (a, b) = (axle(&design, position), axle(&reimported, position));
            for (motion, from, to, step) in [
                (Motion::Bump, -80.0, 80.0, 1.0),
                (Motion::Roll, -3.0, 3.0, 0.1),
                (Motion::Steer, -40.0, 40.0, 1.0),
            ] {
                let first = sweep(&a, motion, from, to, step, TravelReference::WheelCentre);
                assert!(
                    first.failures.is_empty(),
                    "{name} {motion:?}: {:?}",
                    first.failures
                );
                let second = sweep(&b, motion, from, to, step, TravelReference::WheelCentre);
                let (csv_a, csv_b) = (
                    write_sweep_csv(&first, a.static_track()),
                    write_sweep_csv(&second, b.static_track()),
                );
                assert_eq!(csv_a, csv_b, "{name} {motion:?}");
                assert_eq!(csv_a.lines().count(), first.steps.len() + 1);
            }
        }
    }
}

#[test]
fn right_side_overrides_round_trip() {
    let (_, mut design) = presets().into_iter().next().expect("preset");
    let front = design.front.as_mut().expect("front");
    front
        .right_overrides
        .set(PointId::TierodInner, glam::DVec3::new(-0.145, -0.375, 0.2));
    let text = write_design(&design);
    assert!(
        text.contains("[front.right_hardpoints]\ntierod_inner = [-145, -375, 200]"),
        "{text}"
    );
    assert_eq!(parse_design(&text).expect("parses"), design);
}
