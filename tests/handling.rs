//! The handling model on the shipped designs and its command line.

use hardpoint::analysis::{Analysis, AnalysisSettings, handling_model};
use hardpoint::io::parse_design;
use hardpoint::io::presets::PRESETS;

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
    let p = front.hardpoints.get("tierod_inner").expect("point");
    front
        .hardpoints
        .set("tierod_inner", p + glam::DVec3::new(0.0, 0.0, -0.02));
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
fn handling_json_has_the_documented_fields() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(["handling", "default", "--speed-kph", "80", "--json"])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json = String::from_utf8(out.stdout).expect("utf8");
    for key in [
        "\"speed_kph\": 80",
        "\"understeer_gradient_deg_per_g\"",
        "\"yaw_rate_resonance_hz\"",
        "\"at_0_5_hz\"",
        "\"yaw_rate_gain_per_s\"",
        "\"roll_angle_gain_deg_per_g\"",
        "\"lateral_acceleration_delay_s\"",
        "\"yaw_rate_delay_s\"",
        "\"frequency_response\"",
        "\"frequency_hz\"",
        "\"yaw_rate_phase_deg\"",
    ] {
        assert!(json.contains(key), "{key} missing from\n{json}");
    }
    assert!(!json.contains("NaN") && !json.contains("inf"));
}
