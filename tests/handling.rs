//! The handling model on the shipped designs and its command line.

use hardpoint::analysis::{Analysis, AnalysisSettings, handling_model};
use hardpoint::io::parse_design;
use hardpoint::io::presets::PRESETS;
use hardpoint::kinematics::PointId;

#[test]
fn every_shipped_design_has_a_stable_handling_report() {
    for (name, text) in PRESETS {
        let design = parse_design(text).expect("design");
        let analysis = Analysis::compute(&design, &AnalysisSettings::default());
        let model = handling_model(&design, &analysis, 100.0 / 3.6)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let report = model.report().unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(
            report.yaw_rate_gain > 0.0,
            "{name}: turning the wheel left yaws the car left"
        );
        assert!(
            report.roll_gradient > 0.0,
            "{name}: the body leans out of the turn"
        );
        assert_eq!(report.response.len(), 80);
        assert!(
            (report.response[0].frequency - 0.05).abs() < 1e-12
                && (report.response[79].frequency - 4.0).abs() < 1e-9
        );
    }
}

#[test]
fn front_toe_in_in_bump_adds_roll_oversteer_and_raises_the_yaw_gain() {
    // Raising the front tie-rod inner points changes the bump steer, hence the roll steer.
    let design = parse_design(PRESETS[0].1).expect("saloon");
    let gain = |design: &hardpoint::kinematics::Design| {
        let analysis = Analysis::compute(design, &AnalysisSettings::default());
        let model = handling_model(design, &analysis, 100.0 / 3.6).expect("model");
        (
            model.front.roll_steer,
            model.report().expect("report").at_half_hz.yaw_rate_gain,
        )
    };
    let (steer0, gain0) = gain(&design);
    let mut changed = design.clone();
    let front = changed.front.as_mut().expect("front");
    let p = front.hardpoints.get(PointId::TierodInner).expect("point");
    front
        .hardpoints
        .set(PointId::TierodInner, p + glam::DVec3::new(0.0, 0.0, -0.02));
    let (steer1, gain1) = gain(&changed);
    assert!(steer1 != steer0, "the roll steer follows the geometry");
    // More roll steer toward the turn (oversteer) gives more yaw gain, and the other way.
    assert_eq!(
        steer1 > steer0,
        gain1 > gain0,
        "roll steer {steer0} -> {steer1}, yaw gain {gain0} -> {gain1}"
    );
}

#[test]
fn handling_json_values_satisfy_the_steady_state_identities() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(["handling", "default", "--speed-kph", "80", "--json"])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    let num = |v: &serde_json::Value| v.as_f64().unwrap_or_else(|| panic!("a number: {v}"));
    let near = |a: f64, b: f64, what: &str| {
        assert!((a - b).abs() <= 1e-9 * b.abs(), "{what}: {a} vs {b}");
    };
    let design = hardpoint::io::presets::default_design().expect("default");
    let handling = design.vehicle.handling.expect("handling data");
    let (l, g) = (design.vehicle.wheelbase, hardpoint::ride::G);
    assert_eq!(num(&json["speed_kph"]), 80.0);
    let u = 80.0 / 3.6;
    // K on the road-wheel basis, rad per m/s².
    let k = num(&json["understeer_gradient_deg_per_g"]).to_radians() / g;
    assert!(k > 0.0, "the saloon understeers");
    near(
        num(&json["characteristic_speed_kph"]),
        (l / k).sqrt() * 3.6,
        "characteristic speed √(L/K)",
    );
    assert!(
        json["critical_speed_kph"].is_null(),
        "no critical speed when understeering"
    );
    // δ = L r / u + K a_y with a_y = u r: r/δ_sw = u / (L + K u²) / steering ratio.
    near(
        num(&json["yaw_rate_gain_steady_per_s"]),
        u / (l + k * u * u) / handling.steering_ratio,
        "steady yaw-rate gain",
    );
    let rows = json["frequency_response"].as_array().expect("rows");
    assert_eq!(rows.len(), 80);
    let freqs: Vec<f64> = rows.iter().map(|r| num(&r["frequency_hz"])).collect();
    assert!((freqs[0] - 0.05).abs() < 1e-12 && (freqs[79] - 4.0).abs() < 1e-9);
    assert!(freqs.windows(2).all(|w| w[1] > w[0]));
    // The resonance, when there is one, is at least as high as every sampled gain.
    if let Some(ratio) = json["yaw_rate_peak_ratio"].as_f64() {
        let steady = num(&json["yaw_rate_gain_steady_per_s"]);
        for r in rows {
            assert!(num(&r["yaw_rate_gain_per_s"]) <= ratio * steady * (1.0 + 1e-12));
        }
        let f = num(&json["yaw_rate_resonance_hz"]);
        assert!((0.05..4.0).contains(&f));
    } else {
        assert!(json["yaw_rate_resonance_hz"].is_null());
    }
    let text = String::from_utf8(out.stdout).expect("utf8");
    assert!(!text.contains("NaN") && !text.contains("inf"));
}
