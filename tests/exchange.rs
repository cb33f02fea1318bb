//! Other tools' files in and out: Chrono suspension JSON (real files from Project Chrono's
//! vehicle data, `tests/data/chrono/`), Adams/Car hardpoints, and the axis conventions.

mod common;

use common::{axle, sweep};
use glam::DVec3;
use hardpoint::io::chrono::{
    ChronoError, apply_to_axle, import_origin, parse_chrono, write_chrono,
};
use hardpoint::io::convention::Convention;
use hardpoint::io::{
    TableError, adams, parse_design, parse_hardpoint_table_in, write_design,
    write_hardpoint_table_in,
};
use hardpoint::kinematics::{AxlePosition, Design, Hardpoints, Motion, PointId, TravelReference};
use serde_json::Value;

const CHRONO_FILES: [&str; 3] = [
    "HMMWV_DoubleWishboneFront.json",
    "MacPhersonStrut.json",
    "MultiLink.json",
];

fn chrono_text(name: &str) -> String {
    std::fs::read_to_string(format!(
        "{}/tests/data/chrono/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .expect("test data")
}

/// The design a Chrono file becomes: the built-in design's front axle replaced, written to
/// TOML and read back (as the CLI does), R = 0.47 m.
fn imported(text: &str) -> Design {
    let suspension = parse_chrono(text).expect("parses");
    let mut design = hardpoint::io::presets::default_design().unwrap();
    design.rear = None;
    let front = design.front.as_mut().unwrap();
    front.wheel.tyre_loaded_radius = 0.47;
    apply_to_axle(&suspension, import_origin(&suspension, 0.0, 0.47), front);
    parse_design(&write_design(&design)).expect("the imported design reads back")
}

/// Every array of numbers in a JSON value, by pointer.
fn arrays(value: &Value, pointer: String, out: &mut Vec<(String, Vec<f64>)>) {
    match value {
        Value::Object(map) => {
            for (k, v) in map {
                arrays(v, format!("{pointer}/{k}"), out);
            }
        }
        Value::Array(items) if items.iter().all(Value::is_number) => {
            out.push((pointer, items.iter().filter_map(Value::as_f64).collect()));
        }
        Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                arrays(v, format!("{pointer}/{i}"), out);
            }
        }
        _ => {}
    }
}

#[test]
fn chrono_files_come_back_point_for_point_after_import_and_a_sweep() {
    for name in CHRONO_FILES {
        let original = chrono_text(name);
        let design = imported(&original);
        // The imported axle assembles and sweeps.
        let model = axle(&design, AxlePosition::Front);
        let bump = sweep(
            &model,
            Motion::Bump,
            -50.0,
            50.0,
            10.0,
            TravelReference::WheelCentre,
        );
        assert_eq!(bump.steps.len(), 11, "{name}");
        // The wheel centre sits at the front axle's station, R above the ground.
        let wc = design
            .front
            .as_ref()
            .unwrap()
            .hardpoints
            .get(PointId::WheelCenter)
            .unwrap();
        assert!(
            wc.x.abs() < 1e-12 && (wc.z - 0.47).abs() < 1e-12,
            "{name}: {wc}"
        );
        let back =
            write_chrono(design.front.as_ref().unwrap(), "x", Some(&original)).expect("exports");
        let (mut before, mut after) = (Vec::new(), Vec::new());
        arrays(
            &serde_json::from_str(&original).unwrap(),
            String::new(),
            &mut before,
        );
        arrays(
            &serde_json::from_str(&back).unwrap(),
            String::new(),
            &mut after,
        );
        assert_eq!(
            before, after,
            "{name}: every array of numbers comes back exactly"
        );
    }
}

#[test]
fn chrono_names_and_frame_map_as_documented() {
    // HMMWV: Lower Control Arm / Location Upright = [-0.036, 0.787, -0.118], spindle at
    // [-0.040, 0.910, -0.026]: lca_outer sits 4 mm ahead of the wheel centre, 123 mm inboard,
    // 92 mm below it.
    let design = imported(&chrono_text("HMMWV_DoubleWishboneFront.json"));
    let front = design.front.as_ref().unwrap();
    let p = |id| front.hardpoints.get(id).unwrap();
    let d = p(PointId::LcaOuter) - p(PointId::WheelCenter);
    assert!(
        (d - DVec3::new(0.004, -0.123, -0.092)).length() < 1e-12,
        "{d}"
    );
    assert_eq!(
        front.spring_lower_on,
        hardpoint::kinematics::LowerMount::Lca
    );
    // The spring's curve: the slope at zero, (3629.923 + 3629.923) / 0.04 N/m.
    match front.elastics.unwrap().spring {
        Some(hardpoint::kinematics::SpringSpec::AtSpring(k)) => {
            assert!((k - 181_496.15).abs() < 1e-6, "{k}");
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(front.elastics.unwrap().spring_free_length, Some(0.339));
    // MultiLink: the upper arm's two legs share their outer point; the tie rod is link 5.
    let multilink = imported(&chrono_text("MultiLink.json"));
    let five = multilink.front.as_ref().unwrap();
    assert_eq!(
        five.hardpoints.get(PointId::Link1Outer),
        five.hardpoints.get(PointId::Link2Outer)
    );
    assert_eq!(five.steer_link, Some(5));
}

#[test]
fn a_damaged_chrono_file_names_the_place() {
    let original = chrono_text("HMMWV_DoubleWishboneFront.json");
    for cut in [
        1,
        original.len() / 3,
        original.len() / 2,
        original.len() - 3,
    ] {
        match parse_chrono(&original[..cut]) {
            Err(ChronoError::Syntax { line, .. }) => assert!(line >= 1),
            Err(other) => panic!("cut at {cut}: {other}"),
            Ok(_) => panic!("cut at {cut} parsed"),
        }
    }
    let missing = original.replace(
        "\"Location Upright\": [ -0.036, 0.787, -0.118 ]",
        "\"X\": 1",
    );
    let err = parse_chrono(&missing).unwrap_err().to_string();
    assert!(err.contains("/Lower Control Arm/Location Upright"), "{err}");
    let two = original.replace("[ -0.036, 0.787, -0.118 ]", "[ -0.036, 0.787 ]");
    let err = parse_chrono(&two).unwrap_err().to_string();
    assert!(
        err.contains("/Lower Control Arm/Location Upright") && err.contains("three"),
        "{err}"
    );
    let other = original.replace("\"DoubleWishbone\"", "\"SolidAxle\"");
    let err = parse_chrono(&other).unwrap_err().to_string();
    assert!(
        err.contains("/Template") && err.contains("SolidAxle"),
        "{err}"
    );
    // A template of another kind is refused on export.
    let design = imported(&chrono_text("MacPhersonStrut.json"));
    let err = write_chrono(design.front.as_ref().unwrap(), "x", Some(&original)).unwrap_err();
    assert!(err.to_string().contains("MacPhersonStrut"), "{err}");
}

#[test]
fn a_chrono_file_written_without_a_template_reads_back_as_the_axle() {
    let design = hardpoint::io::presets::default_design().unwrap();
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let axle = design.axle(position).unwrap();
        let text = write_chrono(axle, "saloon", None).expect("exports");
        let back = parse_chrono(&text).expect("reads");
        let origin = axle.hardpoints.get(PointId::WheelCenter).unwrap()
            - back.points.get(PointId::WheelCenter).unwrap();
        for (id, p) in back.points.iter() {
            let ours = axle.hardpoints.get(id).expect("a point of the axle");
            assert!((p + origin - ours).length() < 1e-9, "{id}");
        }
    }
}

#[test]
fn adams_hardpoints_round_trip_and_report_what_they_do_not_know() {
    let design = hardpoint::io::presets::default_design().unwrap();
    let front = design.front.as_ref().unwrap();
    let text = adams::write_adams(&front.hardpoints, "saloon front");
    assert!(text.contains("convention: adams"));
    let back = adams::parse_adams(&text, front.topology).expect("reads");
    assert_eq!(back.left, front.hardpoints, "exact to the 9-decimal rule");
    let extra = text.replace(
        "[HARDPOINT]\n{hardpoint_name  symmetry  x_value  y_value  z_value}\n",
        "[HARDPOINT]\n{hardpoint_name  symmetry  x_value  y_value  z_value}\n'arb_bushing_mount'  'left/right'  75  -450  175\n",
    );
    let back = adams::parse_adams(&extra, front.topology).unwrap();
    assert_eq!(back.unknown.len(), 1);
    assert_eq!(back.unknown[0].1, "arb_bushing_mount");
    // A damaged file names its line.
    let lines: Vec<&str> = text.lines().collect();
    let row = lines
        .iter()
        .position(|l| l.starts_with("'lca_front'"))
        .unwrap();
    let damaged = text.replace(
        "'lca_front'  'left/right'  -230  -355  124",
        "'lca_front'  'left/right'  -230  -3x55  124",
    );
    let err = adams::parse_adams(&damaged, front.topology).unwrap_err();
    assert_eq!(err.line, row + 1, "{err}");
    for cut in [10, text.len() / 2] {
        let err = adams::parse_adams(&text[..cut], front.topology);
        assert!(err.is_err(), "a truncated table is not a complete axle");
    }
}

#[test]
fn hardpoint_tables_convert_to_each_convention_and_say_so() {
    let mut points = Hardpoints::default();
    let p = DVec3::new(0.1234, 0.5678, 0.9012);
    points.set(PointId::LcaFront, p);
    let cases = [
        (Convention::Iso, "lca_front,123.4,567.8,901.2"),
        (Convention::Lotus, "lca_front,-123.4,-567.8,901.2"),
        (Convention::Adams, "lca_front,-123.4,-567.8,901.2"),
        (Convention::Sae, "lca_front,123.4,-567.8,-901.2"),
    ];
    let design = hardpoint::io::presets::default_design().unwrap();
    let front = design.front.as_ref().unwrap();
    for (convention, row) in cases {
        let text = write_hardpoint_table_in(&points, &Hardpoints::default(), convention);
        assert!(
            text.starts_with(&format!("# convention: {convention} (")),
            "{text}"
        );
        assert!(text.contains(row), "{convention}: {text}");
        // A whole axle round-trips exactly through every convention.
        let table = write_hardpoint_table_in(&front.hardpoints, &front.right_overrides, convention);
        let back = parse_hardpoint_table_in(&table, front.topology, None).expect("reads");
        assert_eq!(back.left, front.hardpoints, "{convention}");
        let same = parse_hardpoint_table_in(&table, front.topology, Some(convention)).unwrap();
        assert_eq!(same.left, front.hardpoints);
        let other = if convention == Convention::Sae {
            Convention::Iso
        } else {
            Convention::Sae
        };
        match parse_hardpoint_table_in(&table, front.topology, Some(other)) {
            Err(TableError::Convention { line: 1, message }) => {
                assert!(message.contains(convention.name()), "{message}");
            }
            other => panic!("{convention} read as {other:?}"),
        }
    }
    // An unstamped table is ISO; asking for another is an error that says how to say so.
    let bare = "name,x_mm,y_mm,z_mm\nlca_front,1,2,3\n";
    let err = parse_hardpoint_table_in(bare, front.topology, Some(Convention::Lotus)).unwrap_err();
    assert!(err.to_string().contains("# convention: lotus"), "{err}");
    let unknown = "# convention: vvase\nname,x_mm,y_mm,z_mm\n";
    let err = parse_hardpoint_table_in(unknown, front.topology, None).unwrap_err();
    assert!(err.to_string().contains("line 1") && err.to_string().contains("vvase"));
}

mod workbook {
    use super::*;
    use calamine::{Data, Reader, Xlsx, open_workbook_from_rs};
    use hardpoint::analysis::{Analysis, AnalysisSettings};
    use hardpoint::io::workbook::{hardpoint_sheet, read_hardpoint_sheet, write_workbook};
    use std::io::Cursor;

    fn saloon() -> Design {
        hardpoint::io::presets::default_design().unwrap()
    }

    fn book(design: &Design, convention: Convention) -> Vec<u8> {
        let analysis = Analysis::compute(design, &AnalysisSettings::default());
        write_workbook(design, &analysis, convention).expect("writes")
    }

    #[test]
    fn the_workbook_has_every_sheet_and_the_sweeps_match_the_csv() {
        let design = saloon();
        let bytes = book(&design, Convention::Iso);
        let mut xlsx: Xlsx<_> = open_workbook_from_rs(Cursor::new(bytes)).expect("opens");
        let names = xlsx.sheet_names();
        for sheet in [
            "about",
            "front hardpoints",
            "rear hardpoints",
            "front bump",
            "front roll",
            "front steer",
            "rear bump",
            "rear roll",
            "summary",
            "ride",
            "handling",
            "front K&C",
            "rear K&C",
        ] {
            assert!(names.iter().any(|n| n == sheet), "{sheet} in {names:?}");
        }
        // The front bump sheet is the sweep CSV cell for cell.
        let analysis = Analysis::compute(&design, &AnalysisSettings::default());
        let solved = analysis.axle(AxlePosition::Front).unwrap();
        let csv = hardpoint::io::write_sweep_csv(&solved.bump, solved.model.static_track());
        let range = xlsx.worksheet_range("front bump").unwrap();
        for (row, line) in range.rows().zip(csv.lines()) {
            for (cell, field) in row.iter().zip(line.split(',')) {
                match cell {
                    Data::Float(v) => assert_eq!(*v, field.parse::<f64>().unwrap(), "{field}"),
                    Data::String(s) => assert_eq!(s, field),
                    Data::Empty => assert!(field.is_empty(), "{field}"),
                    other => panic!("{other:?}"),
                }
            }
        }
        assert_eq!(range.rows().count(), csv.lines().count());
        // The ride sheet has the ride report's figures.
        let ride = xlsx.worksheet_range("ride").unwrap();
        let keys: Vec<String> = ride.rows().map(|r| r[0].to_string()).collect();
        assert!(
            keys.iter().any(|k| k == "front.ride_frequency_hz"),
            "{keys:?}"
        );
    }

    #[test]
    fn hardpoint_sheets_read_back_exactly_in_every_convention() {
        let design = saloon();
        for convention in Convention::ALL {
            let bytes = book(&design, convention);
            for position in [AxlePosition::Front, AxlePosition::Rear] {
                let axle = design.axle(position).unwrap();
                let sheet = hardpoint_sheet(position);
                let back =
                    read_hardpoint_sheet(&bytes, Some(&sheet), axle.topology, None).expect("reads");
                assert_eq!(back.left, axle.hardpoints, "{convention} {sheet}");
                let err = read_hardpoint_sheet(
                    &bytes,
                    Some(&sheet),
                    axle.topology,
                    Some(if convention == Convention::Iso {
                        Convention::Sae
                    } else {
                        Convention::Iso
                    }),
                )
                .unwrap_err();
                assert_eq!(err.place, format!("{sheet}!A1"), "{err}");
            }
        }
    }

    #[test]
    fn a_damaged_workbook_names_the_sheet_and_cell() {
        let design = saloon();
        let front = design.front.as_ref().unwrap();
        let bytes = book(&design, Convention::Iso);
        for cut in [0, 100, bytes.len() / 2] {
            let err = read_hardpoint_sheet(&bytes[..cut], None, front.topology, None).unwrap_err();
            assert!(err.message.contains("not an .xlsx"), "{err}");
        }
        let err = read_hardpoint_sheet(&bytes, Some("nope"), front.topology, None).unwrap_err();
        assert!(err.message.contains("front hardpoints"), "{err}");
        // A sheet an engineer edited: a text in a coordinate.
        let mut edited = rust_xlsxwriter::Workbook::new();
        let sheet = edited.add_worksheet().set_name("front hardpoints").unwrap();
        sheet.write_string(0, 0, "name").unwrap();
        for (c, h) in ["x_mm", "y_mm", "z_mm"].iter().enumerate() {
            sheet.write_string(0, 1 + c as u16, *h).unwrap();
        }
        for (r, (id, p)) in front.hardpoints.iter().enumerate() {
            let r = r as u32 + 1;
            sheet.write_string(r, 0, id.name()).unwrap();
            for k in 0..3 {
                sheet.write_number(r, 1 + k as u16, p[k] * 1e3).unwrap();
            }
        }
        sheet.write_string(4, 2, "about 640").unwrap();
        let bytes = edited.save_to_buffer().unwrap();
        let err = read_hardpoint_sheet(&bytes, None, front.topology, None).unwrap_err();
        assert_eq!(err.place, "front hardpoints!C5", "{err}");
        assert!(
            err.message.contains("y_mm") && err.message.contains("about 640"),
            "{err}"
        );
    }
}

#[test]
fn sweep_tables_give_point_coordinates_in_the_convention_and_leave_angles() {
    use hardpoint::io::sweep_csv::write_sweep_csv_in;
    let design = hardpoint::io::presets::default_design().unwrap();
    let model = axle(&design, AxlePosition::Front);
    let bump = sweep(
        &model,
        Motion::Bump,
        -20.0,
        20.0,
        10.0,
        TravelReference::WheelCentre,
    );
    let table = |c: Convention| {
        let text = write_sweep_csv_in(&bump, model.static_track(), c);
        let mut lines = text.lines();
        if c != Convention::Iso {
            assert_eq!(lines.next(), Some(format!("# {}", c.stamp()).as_str()));
        }
        let header: Vec<String> = lines
            .next()
            .unwrap()
            .split(',')
            .map(str::to_owned)
            .collect();
        let rows: Vec<Vec<String>> = lines
            .map(|l| l.split(',').map(str::to_owned).collect())
            .collect();
        (header, rows)
    };
    let (header, iso) = table(Convention::Iso);
    for c in [Convention::Lotus, Convention::Adams, Convention::Sae] {
        let (h, rows) = table(c);
        assert_eq!(h, header);
        for (a, b) in iso.iter().zip(&rows) {
            for (k, column) in header.iter().enumerate() {
                let (x, y) = (a[k].parse::<f64>(), b[k].parse::<f64>());
                let sign = match (c, column.trim_start_matches("right_")) {
                    (_, "wheel_center_x_mm" | "contact_patch_x_mm" | "svic_x_mm") => {
                        c.from_iso(DVec3::ONE).x
                    }
                    (
                        _,
                        "wheel_center_y_mm" | "contact_patch_y_mm" | "fvic_y_mm"
                        | "roll_centre_y_mm",
                    ) => c.from_iso(DVec3::ONE).y,
                    (_, "wheel_center_z_mm" | "contact_patch_z_mm" | "fvic_z_mm" | "svic_z_mm") => {
                        c.from_iso(DVec3::ONE).z
                    }
                    _ => 1.0,
                };
                match (x, y) {
                    (Ok(x), Ok(y)) => assert_eq!(y, sign * x, "{c} {column}"),
                    _ => assert_eq!(a[k], b[k], "{c} {column}"),
                }
            }
        }
    }
}
