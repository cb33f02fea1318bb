//! `hardpoint simulate` as a user meets it: the figures under their documented names, the
//! time history's columns, a run that cannot go on (its rows kept, the reason and the time,
//! exit 1), the design's own tyre file found beside it, and what a design lacks named by key.

mod common;

use common::hardpoint;

fn folder(name: &str) -> std::path::PathBuf {
    common::fresh_folder("hardpoint-sim", name)
}

#[test]
fn a_ramp_steer_gives_its_figures_by_their_names_and_its_time_history() {
    let dir = folder("ramp");
    let csv = dir.join("run.csv");
    let out = hardpoint(&[
        "simulate",
        "presets/hatchback.toml",
        "--manoeuvre",
        "ramp-steer",
        "--linear-tyres",
        "--speed-kph",
        "70",
        "--start-s",
        "0.5",
        "--end-s",
        "3.5",
        "--steer-rate-deg-s",
        "20",
        "--json",
        "--out",
        csv.to_str().expect("utf-8"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(json["manoeuvre"], "ramp-steer");
    assert!(json["stopped"].is_null());
    let understeer = json["understeer_gradient_deg_per_g"]
        .as_f64()
        .expect("understeer");
    let roll = json["roll_gradient_deg_per_g"].as_f64().expect("roll");
    assert!(understeer > 0.5 && understeer < 3.0, "{understeer}");
    assert!(roll > 1.0 && roll < 8.0, "{roll}");
    assert!(json["max_lateral_acceleration_g"].as_f64().expect("max") > 0.3);
    assert!((json["steer_at_max_deg"].as_f64().expect("steer") - 60.0).abs() < 1e-6);
    let text = std::fs::read_to_string(&csv).expect("csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    assert_eq!(header.len(), 13 + 4 * 9);
    for column in [
        "time_s",
        "lateral_acceleration_g",
        "roll_deg",
        "fl_fz_n",
        "rr_toe_deg",
        "fr_camber_to_road_deg",
    ] {
        assert!(header.contains(&column), "{column}");
    }
    // Every 10 ms from 0 to 3.5 s.
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 351);
    let last: Vec<f64> = rows[350]
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    assert!((last[0] - 3.5).abs() < 1e-9);
    // Static weight on the tyres at the start: the four F_z add up to the car's weight.
    let first: Vec<f64> = rows[0]
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    let fz: f64 = (0..4).map(|w| first[13 + 9 * w + 1]).sum();
    let design =
        hardpoint::io::parse_design(&std::fs::read_to_string("presets/hatchback.toml").unwrap())
            .unwrap();
    let unsprung: f64 = [design.front.as_ref(), design.rear.as_ref()]
        .into_iter()
        .flatten()
        .map(|a| 2.0 * a.elastics.expect("elastics").unsprung_mass)
        .sum();
    let weight = (design.vehicle.mass.expect("mass").mass + unsprung) * hardpoint::units::G;
    assert!((fz - weight).abs() < 1e-3 * weight, "{fz} vs {weight}");
}

#[test]
fn a_run_that_cannot_go_on_keeps_its_rows_says_why_and_exits_1() {
    let dir = folder("stop");
    let csv = dir.join("run.csv");
    // Linear tyres never saturate: a large fast step at speed lifts the inner wheels and rolls
    // the car over.
    let out = hardpoint(&[
        "simulate",
        "presets/saloon.toml",
        "--manoeuvre",
        "step-steer",
        "--linear-tyres",
        "--speed-kph",
        "120",
        "--steer-deg",
        "400",
        "--start-s",
        "0.2",
        "--out",
        csv.to_str().expect("utf-8"),
    ]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("the run stopped at"), "{stderr}");
    let text = std::fs::read_to_string(&csv).expect("rows kept");
    let rows = text.lines().count() - 1;
    assert!(rows > 20 && rows < 520, "{rows} rows");
}

#[test]
fn the_designs_own_tyre_file_is_found_beside_it_and_a_missing_one_is_named() {
    let dir = folder("tyres");
    std::fs::create_dir_all(dir.join("tyres")).expect("dir");
    std::fs::copy(
        "presets/tyres/Sedan_Pac02Tire.tir",
        dir.join("tyres/sedan.tir"),
    )
    .expect("copy");
    let saloon = std::fs::read_to_string("presets/saloon.toml").expect("saloon");
    let with_tyres = saloon
        .replace(
            "[front.wheel]\n",
            "[front.wheel]\ntyre_file = \"tyres/sedan.tir\"\n",
        )
        .replace(
            "[rear.wheel]\n",
            "[rear.wheel]\ntyre_file = \"tyres/sedan.tir\"\n",
        );
    assert_ne!(with_tyres, saloon);
    let design = dir.join("saloon.toml");
    std::fs::write(&design, &with_tyres).expect("design");
    let args = |d: &str| {
        vec![
            "simulate".to_owned(),
            d.to_owned(),
            "--manoeuvre".into(),
            "sine".into(),
            "--frequency-hz".into(),
            "1".into(),
            "--cycles".into(),
            "3".into(),
            "--start-s".into(),
            "0.2".into(),
            "--json".into(),
        ]
    };
    let run = |a: Vec<String>| hardpoint(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let out = run(args(design.to_str().expect("utf-8")));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert!(
        json["response"]["yaw_rate_gain_per_s"]
            .as_f64()
            .expect("gain")
            > 0.0
    );
    assert!(json["response"]["lateral_acceleration_delay_s"].is_f64());
    // Without any tyre file and without --linear-tyres: the key it needs, by name.
    let out = run(args("presets/saloon.toml"));
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("front.wheel.tyre_file"), "{stderr}");
    // A tyre file that is not there: the file, named.
    std::fs::remove_file(dir.join("tyres/sedan.tir")).expect("remove");
    let out = run(args(design.to_str().expect("utf-8")));
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("sedan.tir"), "{stderr}");
}
