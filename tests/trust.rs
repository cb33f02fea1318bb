//! What an adversarial campaign found wrong with exit 0, each rebuilt as a user would meet it:
//! outputs that overwrite their inputs or each other, read-only targets, temporaries left by a
//! signal, a workbook's wrong sheet, study bounds the design refuses, bushings read and
//! ignored, a sweep step that drops rows, grids too large to hold, exports that move points.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use hardpoint::io::convention::Convention;
use hardpoint::io::{adams, chrono, workbook};
use hardpoint::kinematics::{AxlePosition, Motion, PointId, TravelReference};

fn hardpoint(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .output()
        .expect("runs")
}

/// A fresh folder of this test's own.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hardpoint-trust-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

fn text(p: &Path) -> &str {
    p.to_str().expect("utf-8")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Exit 2 with `needle` in the message, and no panic.
#[track_caller]
fn refused(out: &Output, needle: &str) {
    let err = stderr(out);
    assert_eq!(out.status.code(), Some(2), "exit status; stderr: {err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.contains(needle), "expected `{needle}` in: {err}");
}

fn leftovers(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .expect("reads")
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".hardpoint-tmp"))
        .collect()
}

/// A copy of the saloon and a one-variable study on it, in a folder of their own.
fn study_on_a_copy(dir: &Path, variable: &str) -> (PathBuf, PathBuf) {
    let design = dir.join("saloon.toml");
    std::fs::copy("presets/saloon.toml", &design).expect("copies");
    let study = dir.join("study.toml");
    std::fs::write(
        &study,
        format!(
            "design = \"saloon.toml\"\n\n[[variable]]\n{variable}\n\n[[objective]]\nmetric = \"front.camber_deg\"\nmotion = \"bump\"\nrange_mm = [-20, 20]\nreduce = \"rms\"\ngoal = \"minimise\"\n"
        ),
    )
    .expect("writes");
    (design, study)
}

#[test]
fn a_study_never_writes_over_its_design_nor_one_output_over_another() {
    let dir = folder("study-outputs");
    let (design, study) = study_on_a_copy(
        &dir,
        "target = \"front.hardpoints.lca_outer.z\"\nmin_mm = 110\nmax_mm = 140",
    );
    let before = std::fs::read(&design).expect("reads");
    let doe = hardpoint(&[
        "study",
        text(&study),
        "doe",
        "--samples",
        "3",
        "--out",
        text(&design),
    ]);
    refused(&doe, "design file");
    let same = dir.join("same.csv");
    let both = hardpoint(&[
        "study",
        text(&study),
        "optimise",
        "--population",
        "4",
        "--generations",
        "1",
        "--out",
        text(&same),
        "--history",
        &format!("{}/./same.csv", dir.display()),
    ]);
    refused(&both, "both name");
    let pick = hardpoint(&[
        "study",
        text(&study),
        "optimise",
        "--population",
        "4",
        "--generations",
        "1",
        "--pick",
        "0",
        "--write",
        text(&design),
    ]);
    refused(&pick, "--write");
    let onto_study = hardpoint(&[
        "study",
        text(&study),
        "doe",
        "--samples",
        "3",
        "--out",
        text(&study),
    ]);
    refused(&onto_study, "study file");
    assert_eq!(
        std::fs::read(&design).expect("reads"),
        before,
        "the design is untouched"
    );
    assert!(!same.exists(), "nothing was run, so nothing written");
}

#[test]
fn a_read_only_target_is_kept_unless_forced() {
    use std::os::unix::fs::PermissionsExt;
    let dir = folder("read-only");
    let target = dir.join("locked.csv");
    std::fs::write(&target, "mine\n").expect("writes");
    std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o444)).expect("chmod");
    let out = hardpoint(&["sweep", "default", "--step", "40", "--out", text(&target)]);
    refused(&out, "read-only");
    assert_eq!(std::fs::read_to_string(&target).expect("reads"), "mine\n");
    let forced = hardpoint(&[
        "sweep",
        "default",
        "--step",
        "40",
        "--out",
        text(&target),
        "--force",
    ]);
    assert!(forced.status.success(), "{}", stderr(&forced));
    let csv = std::fs::read_to_string(&target).expect("reads");
    assert!(csv.starts_with("travel_mm,"), "{csv}");
    let mode = std::fs::metadata(&target)
        .expect("meta")
        .permissions()
        .mode()
        & 0o777;
    assert_eq!(mode, 0o444, "the permissions are kept");
    assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
}

#[test]
fn a_signal_during_a_write_leaves_no_temporary_and_the_target_as_it_was() {
    // A large grid streamed to its file: the signal comes while the temporary exists.
    let dir = folder("signal");
    let target = dir.join("grid.csv");
    std::fs::write(&target, "before\n").expect("writes");
    for signal in ["-TERM", "-INT"] {
        let child = Command::new(env!("CARGO_BIN_EXE_hardpoint"))
            .args([
                "sweep",
                "default",
                "--motion",
                "bump+steer",
                "--step",
                "0.25",
                "--rack-step",
                "1",
                "--out",
                text(&target),
            ])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdin(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("runs");
        let started = std::time::Instant::now();
        while leftovers(&dir).is_empty() && started.elapsed().as_secs() < 120 {
            std::thread::sleep(std::time::Duration::from_millis(2));
        }
        assert!(!leftovers(&dir).is_empty(), "the write began");
        let sent = Command::new("kill")
            .args([signal, &child.id().to_string()])
            .status()
            .expect("kill");
        assert!(sent.success());
        let out = child.wait_with_output().expect("ends");
        assert_eq!(out.status.code(), Some(130), "{signal}: {}", stderr(&out));
        assert!(
            leftovers(&dir).is_empty(),
            "{signal}: {:?}",
            leftovers(&dir)
        );
        assert_eq!(std::fs::read_to_string(&target).expect("reads"), "before\n");
    }
}

#[test]
fn study_bounds_the_design_refuses_are_errors_at_their_line() {
    let dir = folder("study-bounds");
    for (variable, needle) in [
        (
            "target = \"front.spring.rate_n_per_mm\"\nscale = [-1, 2]",
            "`variable[0].scale`",
        ),
        (
            "target = \"front.spring.rate_n_per_mm\"\nscale = [2, 0.5]",
            "lower factor to the higher",
        ),
        (
            "target = \"front.spring.rate_n_per_mm\"\nmin_n_per_mm = -10\nmax_n_per_mm = 40",
            "variable[0].min_n_per_mm",
        ),
    ] {
        let (_, study) = study_on_a_copy(&dir, variable);
        let out = hardpoint(&["study", text(&study), "doe", "--samples", "3"]);
        refused(&out, needle);
        refused(&out, "study.toml: line");
        refused(&out, "spring");
    }
    // A design file that is not there: the study file and the `design` line are named.
    let missing = dir.join("missing.toml");
    std::fs::write(
        &missing,
        "# a study\ndesign = \"nowhere.toml\"\n[[variable]]\ntarget = \"front.spring.rate_n_per_mm\"\nscale = [0.5, 1.5]\n[[objective]]\nmetric = \"front.camber_deg\"\nrange_mm = [-20, 20]\nreduce = \"rms\"\ngoal = \"minimise\"\n",
    )
    .expect("writes");
    let out = hardpoint(&["study", text(&missing), "doe"]);
    refused(&out, "missing.toml: line 2: `design`");
    refused(&out, "nowhere.toml");
}

#[test]
fn the_rear_is_imported_from_the_rear_sheet_of_a_workbook() {
    let dir = folder("workbook-sheet");
    let book = dir.join("saloon.xlsx");
    let out = hardpoint(&[
        "export",
        "xlsx",
        "presets/saloon.toml",
        "--out",
        text(&book),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let back = dir.join("back.toml");
    let out = hardpoint(&[
        "import-hardpoints",
        "presets/saloon.toml",
        "--axle",
        "rear",
        "--xlsx",
        text(&book),
        "--out",
        text(&back),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let original =
        hardpoint::io::parse_design(&std::fs::read_to_string("presets/saloon.toml").unwrap())
            .expect("reads");
    let imported =
        hardpoint::io::parse_design(&std::fs::read_to_string(&back).unwrap()).expect("reads");
    assert_eq!(
        imported.rear.as_ref().unwrap().hardpoints,
        original.rear.as_ref().unwrap().hardpoints,
        "the rear's own points, not the front's"
    );
}

#[test]
fn a_value_far_off_in_a_sheet_is_named_not_allocated() {
    use hardpoint::kinematics::Topology;
    let mut book = rust_xlsxwriter::Workbook::new();
    let sheet = book.add_worksheet().set_name("front hardpoints").unwrap();
    sheet.write_string(0, 0, "name").unwrap();
    sheet.write_string(1_048_575, 16_383, "stray").unwrap();
    let bytes = book.save_to_buffer().unwrap();
    let err =
        hardpoint::io::workbook::read_hardpoint_sheet(&bytes, None, Topology::DoubleWishbone, None)
            .unwrap_err();
    assert_eq!(err.place, "front hardpoints!XFD1048576", "{err}");
}

#[test]
fn bushings_on_parts_the_rig_does_not_model_are_refused_by_key() {
    let dir = folder("bushings");
    let source = std::fs::read_to_string("presets/formula_student.toml").expect("reads");
    for point in ["rocker_pivot", "rocker_axis", "arb_pivot"] {
        let design = dir.join(format!("{point}.toml"));
        std::fs::write(
            &design,
            format!(
                "{source}\n[front.bushings.{point}]\nradial_n_per_mm = 5000\naxial_n_per_mm = 800\nconical_nm_per_deg = 30\ntorsional_nm_per_deg = 3\n"
            ),
        )
        .expect("writes");
        let out = hardpoint(&["kc", text(&design), "--axle", "front"]);
        refused(&out, &format!("front.bushings.{point}"));
    }
}

#[test]
fn a_step_larger_than_the_range_keeps_both_ends_and_the_design_row() {
    let out = hardpoint(&["sweep", "default", "--step", "1e11"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let csv = String::from_utf8_lossy(&out.stdout);
    let travel: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap_or(""))
        .collect();
    assert_eq!(travel, ["-80", "0", "80"], "{csv}");
}

#[test]
fn a_grid_too_large_to_hold_is_refused_before_it_runs() {
    let started = std::time::Instant::now();
    let out = hardpoint(&[
        "sweep",
        "default",
        "--motion",
        "bump+steer",
        "--step",
        "0.01",
        "--rack-step",
        "0.01",
    ]);
    refused(&out, "rows; at most");
    assert!(started.elapsed().as_secs() < 60);
}

#[test]
fn a_five_link_chrono_cannot_hold_refuses_to_move_its_link() {
    let out = hardpoint(&[
        "export",
        "chrono",
        "presets/hatchback.toml",
        "--axle",
        "rear",
    ]);
    refused(&out, "link1_outer and link2_outer");
}

#[test]
fn a_chrono_suspension_imports_into_the_formula_student_car_keeping_its_bar() {
    let dir = folder("chrono-into");
    let out_design = dir.join("fs.toml");
    let out = hardpoint(&[
        "import",
        "chrono",
        "tests/data/chrono/HMMWV_DoubleWishboneFront.json",
        "--axle",
        "front",
        "--into",
        "presets/formula_student.toml",
        "--out",
        text(&out_design),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let ride = hardpoint(&["ride", text(&out_design), "--json"]);
    assert!(ride.status.success(), "{}", stderr(&ride));
}

/// The toe and camber of both wheels over ±60 mm of bump (rad), for comparing two designs'
/// kinematics.
fn curves(design: &hardpoint::kinematics::Design, position: AxlePosition) -> Vec<[f64; 4]> {
    let model = common::axle(design, position);
    common::sweep(
        &model,
        Motion::Bump,
        -60.0,
        60.0,
        10.0,
        TravelReference::WheelCentre,
    )
    .steps
    .iter()
    .map(|s| {
        let (l, r) = (&s.metrics.left, &s.metrics.right);
        [l.toe, l.camber, r.toe, r.camber]
    })
    .collect()
}

#[track_caller]
fn same_curves(a: &[[f64; 4]], b: &[[f64; 4]], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}");
    for (x, y) in a.iter().zip(b) {
        for k in 0..4 {
            assert!((x[k] - y[k]).abs() < 1e-9, "{what}: {x:?} vs {y:?}");
        }
    }
}

#[test]
fn every_preset_axle_survives_every_exporter() {
    for (name, design) in common::presets() {
        let analysis = hardpoint::analysis::Analysis::compute(
            &design,
            &hardpoint::analysis::AnalysisSettings::default(),
        );
        let book = workbook::write_workbook(&design, &analysis, Convention::Lotus).expect("book");
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            let Some(axle) = design.axle(position) else {
                continue;
            };
            let what = format!("{name} {}", position.name());
            // Hardpoint tables, in another convention.
            let csv = hardpoint::io::write_hardpoint_table_in(
                &axle.hardpoints,
                &axle.right_overrides,
                Convention::Sae,
            );
            let table = hardpoint::io::parse_hardpoint_table_in(&csv, axle.topology, None)
                .unwrap_or_else(|e| panic!("{what} csv: {e}"));
            assert_eq!(table.left, axle.hardpoints, "{what} csv");
            assert_eq!(table.right, axle.right_overrides, "{what} csv right");
            // The workbook's own sheet for the axle.
            let sheet = workbook::read_hardpoint_sheet(
                &book,
                Some(&workbook::hardpoint_sheet(position)),
                axle.topology,
                None,
            )
            .unwrap_or_else(|e| panic!("{what} xlsx: {e}"));
            assert_eq!(sheet.left, axle.hardpoints, "{what} xlsx");
            // Adams/Car (left corner: a design with right-side overrides has none to give).
            let sub = adams::write_adams(&axle.hardpoints, &what);
            let back = adams::parse_adams(&sub, axle.topology)
                .unwrap_or_else(|e| panic!("{what} adams: {e}"));
            assert_eq!(back.left, axle.hardpoints, "{what} adams");
            assert!(back.unknown.is_empty(), "{what}: {:?}", back.unknown);
            // Chrono: the knuckle's points, so the same toe and camber curves.
            match chrono::write_chrono(axle, &what, None) {
                Ok(json) => {
                    let suspension = chrono::parse_chrono(&json).expect("reads");
                    let mut again = design.clone();
                    chrono::import_into(&mut again, position, &suspension, None).expect("imports");
                    let again = hardpoint::io::parse_design(&hardpoint::io::write_design(&again))
                        .unwrap_or_else(|e| panic!("{what} chrono: {e}"));
                    let ours = again.axle(position).unwrap();
                    for (id, p) in suspension.points.iter() {
                        let expected = axle.hardpoints.get(id).expect("a point of the axle");
                        assert!(
                            (ours.hardpoints.get(id).unwrap() - expected).length() < 1e-9,
                            "{what} chrono {id}"
                        );
                        let _ = p;
                    }
                    if axle.right_overrides.is_empty() && axle.setup.is_none() {
                        same_curves(&curves(&design, position), &curves(&again, position), &what);
                    }
                }
                Err(e) => {
                    // Only a five-link whose links 1 and 2 do not share their outer point.
                    assert_eq!(
                        axle.topology,
                        hardpoint::kinematics::Topology::FiveLink,
                        "{what}: {e}"
                    );
                    let (a, b) = (
                        axle.hardpoints.get(PointId::Link1Outer).unwrap(),
                        axle.hardpoints.get(PointId::Link2Outer).unwrap(),
                    );
                    assert!((a - b).length() > 1e-6, "{what}: {e}");
                    assert!(e.to_string().contains("link2_outer"), "{e}");
                }
            }
        }
    }
}

#[test]
fn a_chrono_file_imported_then_exported_without_its_template_gives_its_points_back() {
    for file in [
        "HMMWV_DoubleWishboneFront.json",
        "MacPhersonStrut.json",
        "MultiLink.json",
    ] {
        let text = std::fs::read_to_string(format!("tests/data/chrono/{file}")).expect("data");
        let suspension = chrono::parse_chrono(&text).expect("parses");
        let mut design = hardpoint::io::presets::default_design().unwrap();
        chrono::import_into(&mut design, AxlePosition::Front, &suspension, Some(0.47))
            .expect("imports");
        let design = hardpoint::io::parse_design(&hardpoint::io::write_design(&design))
            .expect("reads back with its origin");
        let json =
            chrono::write_chrono(design.front.as_ref().unwrap(), "back", None).expect("exports");
        let back = chrono::parse_chrono(&json).expect("reads");
        for (id, p) in suspension.points.iter() {
            let q = back.points.get(id).expect("the point is written");
            assert!((p - q).length() < 1e-9, "{file} {id}: {p} came back {q}");
        }
    }
}

/// Camber to the road in roll (CONVENTIONS.md): camber ∓ φ, and roll camber its rate: the
/// body-relative rate (camber gain × dz/dφ, dz/dφ = ∓(t/2) at the design position) ∓ 1, on
/// every preset axle; the saloon front recovers about a quarter of the roll.
#[test]
fn roll_camber_is_quoted_against_the_road() {
    use hardpoint::kinematics::Side;
    use hardpoint::metric::MetricId;
    for (name, design) in common::presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            if design.axle(position).is_none() {
                continue;
            }
            let model = common::axle(&design, position);
            let track = model.static_track();
            let roll = common::sweep(
                &model,
                Motion::Roll,
                -3.0,
                3.0,
                1.0,
                TravelReference::WheelCentre,
            );
            for step in &roll.steps {
                let phi = step.input.to_degrees();
                for (side, sign) in [(Side::Left, -1.0), (Side::Right, 1.0)] {
                    let camber = MetricId::Camber.value(step, side, track).unwrap();
                    let to_road = MetricId::CamberToRoad.value(step, side, track).unwrap();
                    assert!((to_road - (camber + sign * phi)).abs() < 1e-12, "{name}");
                }
            }
            let at = roll.design_step().unwrap();
            let bump = common::design_step(&model, TravelReference::WheelCentre);
            let gain_deg_per_m = bump.metrics.left.camber_gain.to_degrees();
            // d(camber)/dφ in deg/deg = gain (deg per m) × (−t/2) (m per rad) × π/180 (rad/deg).
            let body = gain_deg_per_m * (-track / 2.0) * std::f64::consts::PI / 180.0;
            let roll_camber = MetricId::RollCamber.value(at, Side::Left, track).unwrap();
            assert!(
                (roll_camber - (body - 1.0)).abs() < 1e-9,
                "{name} {position:?}: {roll_camber} vs {}",
                body - 1.0
            );
            let right = MetricId::RollCamber.value(at, Side::Right, track).unwrap();
            assert!((right + roll_camber).abs() < 1e-9, "{name}: mirror {right}");
            if name == "saloon" && position == AxlePosition::Front {
                assert!((-0.85..-0.65).contains(&roll_camber), "{roll_camber}");
            }
        }
    }
}

#[test]
fn the_rigs_roll_test_reads_camber_against_the_road_its_pads_make() {
    let out = hardpoint(&[
        "kc",
        "presets/saloon_subframe.toml",
        "--test",
        "roll",
        "--step",
        "20",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let csv = String::from_utf8_lossy(&out.stdout).into_owned();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        &header[..4],
        ["travel_mm", "toe_deg", "camber_deg", "camber_to_road_deg"]
    );
    let design = hardpoint::io::parse_design(
        &std::fs::read_to_string("presets/saloon_subframe.toml").unwrap(),
    )
    .unwrap();
    let track = common::axle(&design, AxlePosition::Front).static_track() * 1e3;
    for line in lines {
        let f: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        // The left pad up by the travel, the right down: φ = atan(−2 travel / t).
        let phi = (-2.0 * f[0] / track).atan().to_degrees();
        assert!((f[3] - (f[2] - phi)).abs() < 1e-6, "{line}: φ {phi}");
    }
}

#[test]
fn absurd_inputs_are_bounded_at_the_edge_with_a_message() {
    let source = std::fs::read_to_string("presets/formula_student.toml").expect("reads");
    // A bar a metre thick gave a negative wheel rate; a bore wider than the bar, nonsense.
    for (from, to, key) in [
        (
            "diameter_mm = 12\ninner_diameter_mm = 8",
            "diameter_mm = 1000000\ninner_diameter_mm = 8",
            "front.arb.diameter_mm",
        ),
        (
            "diameter_mm = 12\ninner_diameter_mm = 8",
            "diameter_mm = 12\ninner_diameter_mm = 14",
            "front.arb.inner_diameter_mm",
        ),
        (
            "active_length_mm = 350",
            "active_length_mm = 0.001",
            "front.arb.active_length_mm",
        ),
    ] {
        assert!(source.contains(from), "{from}");
        let e = hardpoint::io::parse_design(&source.replacen(from, to, 1)).expect_err(to);
        assert_eq!(e.key.as_deref(), Some(key), "{e}");
    }
    // A range bound reads as its size, not a string of zeros.
    let text = std::fs::read_to_string("presets/saloon.toml").expect("reads");
    let e = hardpoint::io::parse_design(&text.replacen(
        "\nrate_n_per_mm = 42",
        "\nrate_n_per_mm = 1e13",
        1,
    ))
    .expect_err("beyond 1e12");
    assert!(e.to_string().contains("below 1e12"), "{e}");
    // NSGA-II's population is bounded where its sort stops scaling.
    let out = hardpoint(&["optimise", "--benchmark", "zdt1", "--population", "10000"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("5000"), "{}", stderr(&out));
}

#[test]
fn one_unit_per_figure_and_the_windows_say_which_roll_stiffness() {
    let dir = folder("report-units");
    let report = dir.join("report.html");
    let out = hardpoint(&[
        "report",
        "presets/saloon_subframe.toml",
        "--out",
        text(&report),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let html = std::fs::read_to_string(&report).expect("written");
    // The 0.5 Hz roll index is per g everywhere (the app, `handling --json`, the report).
    assert!(
        html.contains("roll-angle gain at 0.5 Hz (deg/g)"),
        "the table"
    );
    assert!(
        !html.contains("rad/rad") && !html.contains("(deg/deg)</td>"),
        "no other unit for it"
    );
    let json = hardpoint(&["handling", "presets/saloon_subframe.toml", "--json"]);
    assert!(String::from_utf8_lossy(&json.stdout).contains("roll_angle_gain_deg_per_g"));
}
