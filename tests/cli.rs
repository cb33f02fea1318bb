//! The command line, run as a user would: files in, CSV out, exit codes, messages on stderr.

use std::path::PathBuf;
use std::process::{Command, Output};

fn hardpoint(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hardpoint-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn summary_prints_the_default_design_metrics() {
    let out = hardpoint(&["summary", "default"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains("front axle (double_wishbone)") && text.contains("roll_centre_z_mm"),
        "{text}"
    );
}

#[test]
fn sweep_writes_the_documented_csv() {
    let path = scratch("bump.csv");
    let out = hardpoint(&[
        "sweep",
        "presets/saloon.toml",
        "--out",
        path.to_str().expect("utf8"),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let csv = std::fs::read_to_string(&path).expect("written");
    let header: Vec<&str> = csv.lines().next().expect("header").split(',').collect();
    assert_eq!(&header[..3], &["travel_mm", "camber_deg", "toe_deg"]);
    for column in [
        "camber_gain_deg_per_mm",
        "bump_steer_deg_per_mm",
        "fvsa_mm",
        "right_camber_deg",
        "roll_centre_z_mm",
        "spring_motion_ratio",
        "undefined",
    ] {
        assert!(header.contains(&column), "{column}");
    }
    assert_eq!(csv.lines().count(), 162, "161 steps and a header");
    let zero = csv
        .lines()
        .find(|l| l.starts_with("0,"))
        .expect("design row");
    assert!(
        zero.starts_with("0,-0.5"),
        "static camber at zero travel: {zero}"
    );
}

#[test]
fn roll_and_steer_sweeps_name_their_input_and_extra_columns() {
    let out = hardpoint(&[
        "sweep", "default", "--motion", "roll", "--from", "-1", "--to", "1", "--step", "0.5",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.starts_with("roll_deg,") && text.contains("roll_camber_deg_per_deg"),
        "{text}"
    );
    assert_eq!(text.lines().count(), 6);
    let out = hardpoint(&[
        "sweep",
        "default",
        "--motion",
        "steer",
        "--axle",
        "front",
        "--travel-reference",
        "contact-patch",
    ]);
    let text = stdout(&out);
    assert!(
        text.starts_with("rack_mm,")
            && text.contains("ackermann_error_deg")
            && text.contains("turning_radius_mm")
    );
}

#[test]
fn a_sweep_that_locks_writes_the_valid_part_and_exits_1() {
    let out = hardpoint(&[
        "sweep", "default", "--motion", "steer", "--from", "-150", "--to", "150", "--step", "5",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = stderr(&out);
    assert!(
        err.contains("tie rod") && err.contains("locks at rack"),
        "{err}"
    );
    assert!(stdout(&out).lines().count() > 30);
}

#[test]
fn errors_go_to_stderr_with_exit_2() {
    let out = hardpoint(&["sweep", "default", "--colour", "red"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("unexpected argument '--colour'"),
        "{}",
        stderr(&out)
    );
    let out = hardpoint(&["sweep", "no/such/file.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("cannot read no/such/file.toml"));
    let bad = scratch("bad.toml");
    let text = hardpoint::io::presets::PRESETS[0]
        .1
        .replace("wheelbase_mm = 2800", "wheelbase_mm = \"long\"");
    std::fs::write(&bad, text).expect("write");
    let out = hardpoint(&["sweep", bad.to_str().expect("utf8")]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(err.contains("bad.toml: line 7"), "{err}");
    let out = hardpoint(&["sweep", "default", "--from", "5", "--to", "-5"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--from 5 mm is above --to -5 mm"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn export_then_import_hardpoints_reproduces_the_design() {
    let csv = scratch("front.csv");
    let toml = scratch("again.toml");
    let out = hardpoint(&[
        "export-hardpoints",
        "presets/hatchback.toml",
        "--axle",
        "rear",
        "--out",
        csv.to_str().expect("utf8"),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let table = std::fs::read_to_string(&csv).expect("csv");
    assert!(
        table.starts_with("# convention: iso (X forward, Y left, Z up; mm)\nname,x_mm,y_mm,z_mm\n")
            && table.contains("link5_inner,-2800,340,215\n"),
        "{table}"
    );
    let out = hardpoint(&[
        "import-hardpoints",
        "presets/hatchback.toml",
        "--axle",
        "rear",
        "--csv",
        csv.to_str().expect("utf8"),
        "--out",
        toml.to_str().expect("utf8"),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let original =
        hardpoint::io::parse_design(hardpoint::io::presets::PRESETS[1].1).expect("preset");
    let written = std::fs::read_to_string(&toml).expect("toml");
    let again = hardpoint::io::parse_design(&written).expect("parses");
    assert_eq!(original, again);
    // The design's own text is edited, not rewritten: every comment survives.
    let source = std::fs::read_to_string("presets/hatchback.toml").expect("preset");
    for line in source.lines().filter(|l| l.trim_start().starts_with('#')) {
        assert!(written.contains(line), "comment lost: `{line}`");
    }
}

#[test]
fn render_writes_a_png_of_the_requested_size() {
    let path = scratch("front.png");
    let out = hardpoint(&[
        "render",
        "default",
        "--out",
        path.to_str().expect("utf8"),
        "--width",
        "320",
        "--height",
        "200",
        "--view",
        "front",
        "--travel",
        "40",
        "--axle",
        "front",
        "--show",
        "front-view,steer-axis",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let (w, h, pixels) =
        hardpoint::io::png_image::decode_png(&std::fs::read(&path).expect("png")).expect("decodes");
    assert_eq!((w, h), (320, 200));
    let not_white = pixels
        .chunks(4)
        .filter(|p| p[0] < 200 || p[1] < 200 || p[2] < 200)
        .count();
    assert!(
        not_white > 2000,
        "the image shows the suspension ({not_white} dark pixels)"
    );
    let out = hardpoint(&[
        "render",
        "default",
        "--out",
        path.to_str().expect("utf8"),
        "--view",
        "diagonal",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("invalid value 'diagonal' for '--view <VIEW>'")
            && err.contains("front, rear, side, top, iso"),
        "{err}"
    );
    let out = hardpoint(&[
        "render",
        "default",
        "--out",
        path.to_str().expect("utf8"),
        "--travel",
        "5",
        "--roll",
        "1",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

/// The side view's default tyres are outlines: the arms behind the tyre show. Counted as the
/// links' blue (srgb 0.25, 0.45, 0.72, shaded: blue well above red and green), the default
/// shows as many as `--wheels outline` (the same image) and clearly more than `--wheels solid`;
/// the iso view's default is solid.
#[test]
fn the_orthographic_views_see_through_the_tyres_by_default() {
    let render = |view: &str, wheels: Option<&str>| {
        let path = scratch(&format!(
            "see_through_{view}_{}.png",
            wheels.unwrap_or("default")
        ));
        let mut args = vec![
            "render",
            "default",
            "--out",
            path.to_str().expect("utf8"),
            "--width",
            "480",
            "--height",
            "300",
            "--samples",
            "1",
            "--view",
            view,
        ];
        if let Some(w) = wheels {
            args.extend(["--wheels", w]);
        }
        let out = hardpoint(&args);
        assert!(out.status.success(), "{}", stderr(&out));
        let (_, _, pixels) =
            hardpoint::io::png_image::decode_png(&std::fs::read(&path).expect("png"))
                .expect("decodes");
        pixels
    };
    let link_blue = |pixels: &[u8]| {
        pixels
            .chunks(4)
            .filter(|p| {
                let (r, g, b) = (i32::from(p[0]), i32::from(p[1]), i32::from(p[2]));
                b > r + 50 && b > g + 15
            })
            .count()
    };
    let default = render("side", None);
    assert_eq!(default, render("side", Some("outline")));
    let (seen, solid) = (
        link_blue(&default),
        link_blue(&render("side", Some("solid"))),
    );
    assert!(
        seen > solid + solid / 4 && seen > solid + 200,
        "arm pixels: {seen} see-through, {solid} solid"
    );
    assert_eq!(render("iso", None), render("iso", Some("solid")));
}

#[test]
fn kc_writes_a_test_as_csv_and_the_gradients_as_text_or_json() {
    let out = hardpoint(&["kc", "presets/saloon_subframe.toml", "--test", "lateral"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some(
            "fy_n,toe_deg,camber_deg,wheel_center_dx_mm,wheel_center_dy_mm,wheel_center_dz_mm,vertical_force_n"
        )
    );
    assert_eq!(text.lines().count(), 62, "61 load steps and a header");
    assert!(
        text.lines().any(|l| l.starts_with("-3000,"))
            && text.lines().any(|l| l.starts_with("3000,"))
    );
    let out = hardpoint(&[
        "kc", "default", "--test", "roll", "--from", "-40", "--to", "40", "--step", "20",
    ]);
    let text = stdout(&out);
    assert!(
        text.starts_with("travel_mm,") && text.contains("roll_stiffness_nm_per_deg"),
        "{text}"
    );
    assert_eq!(text.lines().count(), 6);
    let out = hardpoint(&["kc", "default", "--axle", "rear", "--json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON");
    assert_eq!(json["axle"], "rear");
    let steer = &json["gradients"]["compliance_steer_deg_per_kn"];
    assert!(
        steer["compliant"].is_f64() && steer["kinematic"] == 0.0,
        "{steer}"
    );
    assert!(json["gradients"]["lateral_stiffness_n_per_mm"]["kinematic"].is_null());
    let out = hardpoint(&["kc", "default"]);
    assert!(stdout(&out).contains("compliance_steer_deg_per_kn"));
    // Bad options are errors naming them.
    let out = hardpoint(&["kc", "default", "--test", "vertical", "--to", "900"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--to 900 mm"), "{}", stderr(&out));
    let out = hardpoint(&["kc", "default", "--test", "sideways"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn study_doe_writes_every_sample_and_the_sensitivity() {
    let csv = scratch("doe.csv");
    let out = hardpoint(&[
        "study",
        "presets/studies/bump_steer_roll_centre.toml",
        "doe",
        "--method",
        "one-at-a-time",
        "--out",
        csv.to_str().expect("utf-8"),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains("front.bump_steer_deg_per_mm.rms") && text.contains("R²"),
        "{text}"
    );
    let table = std::fs::read_to_string(&csv).expect("samples");
    let mut lines = table.lines();
    assert_eq!(
        lines.next(),
        Some(
            "sample,front.hardpoints.tierod_inner.z_mm,front.hardpoints.tierod_outer.z_mm,\
             front.hardpoints.lca_front.z_mm,front.hardpoints.lca_rear.z_mm,\
             front.bump_steer_deg_per_mm.rms,front.roll_centre_z_mm.span,\
             front.roll_centre_z_mm.value_at,feasible,failure"
        )
    );
    // One at a time: the centre, then each variable at its bounds; the centre is the middle
    // of every range.
    assert_eq!(lines.clone().count(), 9);
    let centre: Vec<&str> = lines.next().expect("row").split(',').collect();
    assert_eq!(&centre[..5], &["0", "190", "180", "124", "146"]);
    let json = hardpoint(&[
        "study",
        "presets/studies/spring_rates.toml",
        "doe",
        "--method",
        "central-composite",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).expect("JSON");
    assert_eq!(v["samples"].as_array().map(Vec::len), Some(9));
    assert_eq!(v["sensitivity"].as_array().map(Vec::len), Some(5));
}

#[test]
fn a_locking_sample_is_a_row_with_its_reason() {
    let study = scratch("locks.toml");
    std::fs::write(
        &study,
        "design = \"default\"\n[[variable]]\ntarget = \"front.hardpoints.tierod_inner.y\"\n\
         min_mm = 375\nmax_mm = 725\n[[objective]]\nmetric = \"front.toe_deg\"\n\
         motion = \"bump\"\nrange_mm = [-80, 80]\nreduce = \"max_abs\"\n",
    )
    .expect("write");
    let csv = scratch("locks.csv");
    let out = hardpoint(&[
        "study",
        study.to_str().expect("utf-8"),
        "doe",
        "--samples",
        "8",
        "--out",
        csv.to_str().expect("utf-8"),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let table = std::fs::read_to_string(&csv).expect("samples");
    let failed: Vec<&str> = table.lines().filter(|l| l.contains(",false,")).collect();
    assert!(!failed.is_empty(), "{table}");
    assert!(
        failed
            .iter()
            .all(|l| l.contains("tie rod") || l.contains("locks")),
        "{table}"
    );
}

#[test]
fn optimise_writes_a_front_and_the_picked_design() {
    let front = scratch("front.csv");
    let picked = scratch("picked.toml");
    let history = scratch("history.csv");
    let out = hardpoint(&[
        "study",
        "presets/studies/spring_rates.toml",
        "optimise",
        "--population",
        "12",
        "--generations",
        "4",
        "--out",
        front.to_str().expect("utf-8"),
        "--history",
        history.to_str().expect("utf-8"),
        "--pick",
        "0",
        "--write",
        picked.to_str().expect("utf-8"),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let table = std::fs::read_to_string(&front).expect("front");
    let row: Vec<f64> = table
        .lines()
        .nth(1)
        .expect("a point")
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    // The picked design holds point 0's spring rates.
    let design = hardpoint::io::parse_design(&std::fs::read_to_string(&picked).expect("design"))
        .expect("reads");
    let rate = hardpoint::design_path::DesignPath::resolve("front.spring.rate_n_per_mm", &design)
        .expect("path");
    assert!((rate.get(&design).expect("value") - row[1]).abs() < 1e-9);
    // History: the initial population and four generations of twelve.
    assert_eq!(
        std::fs::read_to_string(&history)
            .expect("history")
            .lines()
            .count(),
        1 + 5 * 12
    );
    let bench = hardpoint(&["optimise", "--benchmark", "zdt1", "--generations", "20"]);
    assert!(bench.status.success(), "{}", stderr(&bench));
    assert!(stdout(&bench).starts_with("f1,f2\n"));
    let bad = hardpoint(&[
        "study",
        "presets/studies/spring_rates.toml",
        "optimise",
        "--pick",
        "500",
        "--write",
        "/tmp/x.toml",
        "--generations",
        "1",
        "--population",
        "4",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(stderr(&bad).contains("--pick 500"), "{}", stderr(&bad));
}

#[test]
fn ctrl_c_stops_an_optimisation_and_keeps_its_front() {
    let front = scratch("interrupted.csv");
    let child = Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args([
            "study",
            "presets/studies/spring_rates.toml",
            "optimise",
            "--population",
            "8",
            "--generations",
            "1000000",
            "--out",
            front.to_str().expect("utf-8"),
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("runs");
    // Long enough to read the study and install the handler on a slow machine.
    std::thread::sleep(std::time::Duration::from_millis(3000));
    let sent = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(sent.success());
    let out = child.wait_with_output().expect("ends");
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("the front so far is written"),
        "{}",
        stderr(&out)
    );
    let table = std::fs::read_to_string(&front).expect("front written");
    assert!(table.lines().count() >= 2, "{table}");
}

#[test]
fn bench_drag_refuses_bad_options_before_opening_a_window() {
    let unknown = hardpoint(&["bench-drag", "default", "--point", "no_such_point"]);
    assert_eq!(unknown.status.code(), Some(2));
    assert!(
        stderr(&unknown).contains("no_such_point"),
        "{}",
        stderr(&unknown)
    );
    // A point the front axle does not have (the default front is a double wishbone).
    let absent = hardpoint(&["bench-drag", "default", "--point", "strut_top"]);
    assert_eq!(absent.status.code(), Some(2));
    assert!(stderr(&absent).contains("strut_top"), "{}", stderr(&absent));
    for size in ["100x100", "1440", "wide"] {
        let bad = hardpoint(&["bench-drag", "default", "--size", size]);
        assert_eq!(bad.status.code(), Some(2), "{size}");
        assert!(stderr(&bad).contains(size), "{size}: {}", stderr(&bad));
    }
    let frames = hardpoint(&["bench-drag", "default", "--frames", "3"]);
    assert_eq!(frames.status.code(), Some(2));
}

#[test]
fn a_travel_by_rack_grid_pairs_each_rack_with_a_bump_sweep() {
    // Identities: the rack-0 rows are the bump sweep; each rack's travel-0 row is the steer
    // sweep at that rack.
    let grid = hardpoint(&[
        "sweep",
        "default",
        "--motion",
        "bump+steer",
        "--from",
        "-20",
        "--to",
        "20",
        "--step",
        "10",
        "--rack-from",
        "-20",
        "--rack-to",
        "20",
        "--rack-step",
        "20",
    ]);
    assert!(grid.status.success(), "{}", stderr(&grid));
    let grid = stdout(&grid);
    let bump = stdout(&hardpoint(&[
        "sweep", "default", "--from", "-20", "--to", "20", "--step", "10",
    ]));
    let steer = stdout(&hardpoint(&[
        "sweep", "default", "--motion", "steer", "--from", "-20", "--to", "20", "--step", "20",
    ]));
    let mut lines = grid.lines();
    let header = lines.next().unwrap();
    assert_eq!(header, format!("rack_mm,{}", bump.lines().next().unwrap()));
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 3 * 5);
    let field = |row: &str, k: usize| row.split(',').nth(k).unwrap().parse::<f64>().unwrap();
    let toe = header.split(',').position(|c| c == "toe_deg").unwrap();
    for (row, plain) in rows
        .iter()
        .filter(|r| r.starts_with("0,"))
        .zip(bump.lines().skip(1))
    {
        assert_eq!(&row[2..], plain, "rack 0 is the bump sweep");
    }
    let steer_toe = |rack: f64| {
        let header: Vec<&str> = steer.lines().next().unwrap().split(',').collect();
        let k = header.iter().position(|c| *c == "toe_deg").unwrap();
        steer
            .lines()
            .skip(1)
            .find(|l| field(l, 0) == rack)
            .map(|l| field(l, k))
            .unwrap()
    };
    for rack in [-20.0, 20.0] {
        let row = rows
            .iter()
            .find(|r| field(r, 0) == rack && field(r, 1) == 0.0)
            .unwrap();
        assert!(
            (field(row, toe) - steer_toe(rack)).abs() < 1e-9,
            "rack {rack}"
        );
    }
    let bad = hardpoint(&[
        "sweep",
        "default",
        "--motion",
        "bump+steer",
        "--rack-step",
        "0",
    ]);
    assert!(!bad.status.success());
    assert!(
        stderr(&bad).contains("--rack-step 0 mm"),
        "{}",
        stderr(&bad)
    );
}
