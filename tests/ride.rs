//! Ride and roll on the shipped designs: the presets meet their own checks, the command line
//! gives the documented JSON, bad elastic data gets a clear error.

mod common;

use hardpoint::analysis::{Analysis, AnalysisSettings, ride_inputs};
use hardpoint::io::parse_design;
use hardpoint::io::presets::PRESETS;
use hardpoint::io::ride_preset::{RIDE_PRESETS, parse_ride_preset};
use hardpoint::ride::{apply_preset, olley_checks, ride_report};

#[test]
fn every_ride_preset_meets_its_own_checks_on_every_shipped_design() {
    for (design_name, text) in PRESETS {
        let design = parse_design(text).expect("design");
        let analysis = Analysis::compute(&design, &AnalysisSettings::default());
        let (mass, elastics, geometry) = ride_inputs(&design, &analysis).expect("ride data");
        for (preset_name, preset_text) in RIDE_PRESETS {
            let preset = parse_ride_preset(preset_text).expect("preset");
            let setup = apply_preset(
                &mass,
                [&elastics[0], &elastics[1]],
                [&geometry[0], &geometry[1]],
                &preset,
            )
            .unwrap_or_else(|e| panic!("{preset_name} on {design_name}: {e}"));
            let report = ride_report(
                &mass,
                [&setup.elastics[0], &setup.elastics[1]],
                [&geometry[0], &geometry[1]],
            )
            .expect("report");
            for check in olley_checks(&report, &mass, &preset) {
                assert!(
                    check.pass,
                    "{preset_name} on {design_name}: {} = {} (limit {})",
                    check.name, check.value, check.limit
                );
            }
            // The frequencies the springs were chosen for.
            let (lo, hi) = preset.front_frequency;
            assert!((report.front.ride_frequency - 0.5 * (lo + hi)).abs() < 1e-9);
            assert!(
                (report.rear.ride_frequency / report.front.ride_frequency
                    - preset.rear_to_front_ratio)
                    .abs()
                    < 1e-9
            );
        }
    }
}

#[test]
fn ride_json_values_satisfy_the_hand_identities() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(["ride", "default", "--preset", "olley_sport", "--json"])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    let design = parse_design(PRESETS[0].1).expect("default");
    assert_eq!(json["design"], design.name.as_str());
    assert_eq!(json["preset"], "Olley sport");
    let num = |v: &serde_json::Value| v.as_f64().unwrap_or_else(|| panic!("a number: {v}"));
    let near = |a: f64, b: f64, what: &str| {
        assert!(
            (a - b).abs() <= 1e-9 * b.abs().max(1.0),
            "{what}: {a} vs {b}"
        );
    };
    for axle in ["front", "rear"] {
        let a = &json[axle];
        let setup = &json["setup"][axle];
        // Wheel rate = spring rate × MR² (CONVENTIONS.md motion ratio).
        let mr = num(&a["spring_motion_ratio"]);
        near(
            num(&a["wheel_rate_n_per_mm"]),
            num(&setup["spring_rate_n_per_mm"]) * mr * mr,
            "wheel rate",
        );
        // f = √(k_ride / m_corner) / 2π, k in N/m.
        let f = (num(&a["ride_rate_n_per_mm"]) * 1e3 / num(&a["corner_sprung_mass_kg"])).sqrt()
            / (2.0 * std::f64::consts::PI);
        near(num(&a["ride_frequency_hz"]), f, "ride frequency");
        // Total transfer is the sum of its parts.
        near(
            num(&a["lateral_load_transfer_n_per_g"]),
            num(&a["lateral_load_transfer_elastic_n_per_g"])
                + num(&a["lateral_load_transfer_geometric_n_per_g"])
                + num(&a["lateral_load_transfer_unsprung_n_per_g"]),
            "load transfer parts",
        );
    }
    let front = num(&json["front"]["lateral_load_transfer_n_per_g"]);
    let rear = num(&json["rear"]["lateral_load_transfer_n_per_g"]);
    near(
        num(&json["front_lateral_load_transfer_share"]),
        front / (front + rear),
        "front share",
    );
    let checks = json["olley_checks"].as_array().expect("checks");
    assert!(!checks.is_empty());
    // A check "within" a tolerance of its target passes where the value is that close; the
    // others hold the value to their limit from one side. The text says which.
    for c in checks {
        let (value, limit) = (num(&c["value"]), num(&c["limit"]));
        match c["bound"].as_str().expect("bound") {
            "within" => {
                let tolerance = num(&c["tolerance"]);
                assert_eq!(c["pass"] == true, (value - limit).abs() <= tolerance, "{c}");
                assert!(
                    c["name"].as_str().expect("name").contains("of target"),
                    "{c}"
                );
            }
            "at_least" => assert!(c["tolerance"].is_null() && c["pass"] == (value >= limit - 5e-3)),
            "at_most" => assert!(c["tolerance"].is_null() && c["pass"] == (value <= limit + 1e-9)),
            other => panic!("bound {other}"),
        }
    }
    assert!(
        checks.iter().all(|c| c["pass"] == true),
        "an applied preset meets its checks: {checks:?}"
    );
}

#[test]
fn bad_elastic_data_gets_a_clear_error() {
    let saloon = PRESETS[0].1;
    let negative = saloon.replacen("rate_n_per_mm = 42", "rate_n_per_mm = -42", 1);
    let err = parse_design(&negative)
        .expect_err("negative rate")
        .to_string();
    let line = common::line_of(&negative, "-42");
    assert!(
        err.contains("front.spring.rate_n_per_mm") && err.contains(&format!("line {line}")),
        "{err}"
    );
    let zero_mass = saloon.replace("mass_kg = 1400", "mass_kg = 0");
    assert!(
        parse_design(&zero_mass)
            .expect_err("zero mass")
            .to_string()
            .contains("vehicle.mass_kg")
    );
    let no_unsprung = saloon.replacen("unsprung_mass_kg = 45\n", "", 1);
    assert!(
        parse_design(&no_unsprung)
            .expect_err("no unsprung")
            .to_string()
            .contains("front.unsprung_mass_kg")
    );
    let both = saloon.replacen(
        "rate_n_per_mm = 42",
        "rate_n_per_mm = 42\nwheel_rate_n_per_mm = 20",
        1,
    );
    assert!(
        parse_design(&both)
            .expect_err("both")
            .to_string()
            .contains("give one of")
    );
    // No mass data: the ride command says what to add.
    let bare = saloon.replace("mass_kg = 1400\n", "");
    let design = parse_design(&bare).expect("still a valid kinematic design");
    let analysis = Analysis::compute(&design, &AnalysisSettings::default());
    let err = ride_inputs(&design, &analysis)
        .expect_err("no mass")
        .to_string();
    assert!(
        err.contains("mass_kg") && err.contains("[vehicle]"),
        "{err}"
    );
}
