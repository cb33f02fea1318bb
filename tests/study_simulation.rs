//! Studies of full-vehicle figures: `[simulation]` names the manoeuvre, `simulation.*` metrics
//! are its figures, and `values = [...]` runs one case per value (the case-study form).

use std::path::Path;

use hardpoint::io::study_file::{read_study, study_design, write_study};
use hardpoint::kinematics::{Design, PointId};
use hardpoint::study::doe::Method;

fn saloon() -> Design {
    hardpoint::io::parse_design(&std::fs::read_to_string("presets/saloon.toml").expect("saloon"))
        .expect("parses")
}

/// A short ramp on linear tyres: a bar study a debug build runs in seconds.
const BAR_STUDY: &str = r#"
design = "default"

[simulation]
manoeuvre = "ramp-steer"
speed_kph = 70
start_s = 0.3
steer_rate_deg_s = 15
end_s = 3
linear_tyres = true

[[variable]]
target = "front.arb.diameter_mm"
values = [18, 30]

[[variable]]
target = "front.hardpoints.lca_outer.z"
min_mm = 110
max_mm = 125

[[objective]]
metric = "simulation.roll_gradient_deg_per_g"
goal = "minimise"

[[objective]]
metric = "simulation.understeer_gradient_deg_per_g"
"#;

#[test]
fn a_case_study_runs_each_value_alone_and_a_thicker_bar_rolls_the_car_less() {
    let study = study_design(BAR_STUDY)
        .expect("head")
        .study(saloon())
        .expect("study");
    let spec = study.simulation.as_ref().expect("[simulation]");
    assert!(spec.options.linear_tyres);
    assert!((spec.speed - 70.0 / 3.6).abs() < 1e-12);
    let cases = study.cases().expect("cases");
    // One case per value of the one variable with values; the other as designed (118 mm).
    let lca_z = saloon()
        .front
        .expect("front")
        .hardpoints
        .get(PointId::LcaOuter)
        .expect("point")
        .z
        * 1000.0;
    assert_eq!(cases.len(), 2);
    for (case, diameter) in cases.iter().zip([18.0, 30.0]) {
        assert_eq!(case[0], diameter);
        assert!((case[1] - lca_z).abs() < 1e-9, "{case:?}");
    }
    let experiment = study.experiment(Method::Cases, 0, 0).expect("experiment");
    let roll: Vec<f64> = experiment
        .samples
        .iter()
        .map(|s| s.outcome.as_ref().expect("solved").objectives[0])
        .collect();
    // A round bar's rate goes with d⁴: (30/18)⁴ = 7.7 times stiffer, the car rolls less.
    assert!(roll[1] < 0.8 * roll[0], "{roll:?}");
    // Written and read back: the same manoeuvre, the same values.
    let text = write_study(&study, "default");
    assert!(
        text.contains("[simulation]") && text.contains("values = [18"),
        "{text}"
    );
    let again = study_design(&text)
        .expect("head")
        .study(saloon())
        .expect("study");
    assert_eq!(again.simulation, study.simulation);
    assert_eq!(again.variables[0].values, study.variables[0].values);
}

#[test]
fn what_a_simulation_study_gets_wrong_is_named_by_line_and_key() {
    let error = |text: &str| {
        study_design(text)
            .and_then(|h| h.study(saloon()))
            .expect_err("refused")
            .to_string()
    };
    // A simulation figure without a [simulation] to run.
    let no_table = BAR_STUDY.replace("[simulation]", "[unused]");
    let e = error(&no_table);
    assert!(e.contains("unused") || e.contains("simulation"), "{e}");
    let no_table: String = BAR_STUDY
        .lines()
        .filter(|l| {
            !l.starts_with("manoeuvre")
                && !l.starts_with("speed_kph")
                && !l.starts_with("start_s")
                && !l.starts_with("steer_rate")
                && !l.starts_with("end_s")
                && !l.starts_with("linear_tyres")
                && *l != "[simulation]"
        })
        .collect::<Vec<_>>()
        .join("\n");
    let e = error(&no_table);
    assert!(
        e.contains("objective[0].metric") && e.contains("[simulation]"),
        "{e}"
    );
    // A manoeuvre that is not one, by its key.
    let e = error(&BAR_STUDY.replace("\"ramp-steer\"", "\"slalom\""));
    assert!(
        e.contains("simulation.manoeuvre") && e.contains("slalom"),
        "{e}"
    );
    // Values beside bounds.
    let e = error(&BAR_STUDY.replace("values = [18, 30]", "values = [18, 30]\nmin_mm = 1"));
    assert!(e.contains("variable[0]"), "{e}");
    // One value is no case study; a value the design refuses is named.
    let e = error(&BAR_STUDY.replace("values = [18, 30]", "values = [18, 18]"));
    assert!(
        e.contains("values") && e.contains("two or more different"),
        "{e}"
    );
    let e = error(&BAR_STUDY.replace("values = [18, 30]", "values = [18, -5]"));
    assert!(e.contains("values") && e.contains("-5"), "{e}");
    // A figure the registry lacks, with what there is.
    let e = error(&BAR_STUDY.replace("simulation.roll_gradient_deg_per_g", "simulation.roll_deg"));
    assert!(e.contains("roll_gradient_deg_per_g"), "{e}");
}

#[test]
fn the_shipped_simulation_studies_read_with_their_real_tyres() {
    for file in [
        "presets/studies/macpherson_ramp_steer.toml",
        "presets/studies/subframe_sine_sweep.toml",
    ] {
        let study = read_study(Path::new(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let spec = study.simulation.as_ref().expect("[simulation]");
        assert!(spec.options.tyres.is_some(), "{file}: the sedan tyre");
        assert_eq!(study.cases().expect("cases").len(), 9, "{file}");
    }
}

#[test]
fn a_case_studys_runs_come_out_in_one_csv_by_case() {
    let dir = std::env::temp_dir().join(format!("hardpoint-cases-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let study = dir.join("bar.toml");
    std::fs::write(&study, BAR_STUDY).expect("study");
    let (out, runs) = (dir.join("cases.csv"), dir.join("runs.csv"));
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args([
            "study",
            study.to_str().expect("utf-8"),
            "doe",
            "--method",
            "cases",
        ])
        .args([
            "--out",
            out.to_str().expect("utf-8"),
            "--runs",
            runs.to_str().expect("utf-8"),
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs");
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let text = std::fs::read_to_string(&runs).expect("runs.csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    assert_eq!(
        header[..3],
        [
            "case",
            "front.arb.diameter_mm",
            "front.hardpoints.lca_outer.z_mm"
        ]
    );
    assert_eq!(header[3], "time_s");
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // Two cases of 3 s every 10 ms, their diameters in their rows.
    for (case, diameter) in [("0", "18"), ("1", "30")] {
        let of_case: Vec<&Vec<&str>> = rows.iter().filter(|r| r[0] == case).collect();
        assert_eq!(of_case.len(), 301, "case {case}");
        assert!(of_case.iter().all(|r| r[1] == diameter));
    }
    // --runs without cases is refused before anything runs.
    let refused = std::process::Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args([
            "study",
            study.to_str().expect("utf-8"),
            "doe",
            "--method",
            "lhs",
        ])
        .args(["--runs", runs.to_str().expect("utf-8")])
        .output()
        .expect("runs");
    assert!(!refused.status.success());
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--method cases"));
    let _ = std::fs::remove_dir_all(&dir);
}
