//! Malformed files and impossible geometry: each gets its documented message.

mod common;

use common::line_of;
use hardpoint::io::{parse_design, parse_hardpoint_table, presets::PRESETS};
use hardpoint::kinematics::{
    AxleModel, AxlePosition, Motion, SolveOptions, SweepRange, SweepSpec, Topology, TravelReference,
};

fn saloon() -> &'static str {
    PRESETS[0].1
}

fn error_of(text: &str) -> String {
    parse_design(text)
        .expect_err("must be rejected")
        .to_string()
}

#[test]
fn an_unknown_key_is_named_with_its_line() {
    let text = saloon().replace(
        "cg_height_mm = 540",
        "cg_height_mm = 540\ncg_heigth_mm = 540",
    );
    let err = error_of(&text);
    let line = line_of(&text, "cg_heigth_mm");
    assert!(
        err.contains(&format!("line {line}")) && err.contains("cg_heigth_mm"),
        "{err}"
    );
}

#[test]
fn an_unknown_point_is_named_with_its_line() {
    let text = saloon().replacen("lca_front = ", "lca_frnt = ", 1);
    let err = error_of(&text);
    let line = line_of(&text, "lca_frnt");
    assert!(
        err.contains(&format!("line {line}")) && err.contains("front.hardpoints.lca_frnt"),
        "{err}"
    );
    assert!(err.contains("not a double_wishbone point"), "{err}");
}

#[test]
fn a_missing_point_is_named() {
    let text: String = saloon()
        .lines()
        .filter(|l| !l.starts_with("uca_outer = [-25"))
        .map(|l| format!("{l}\n"))
        .collect();
    let err = error_of(&text);
    assert!(
        err.contains("missing point `uca_outer`") && err.contains("front.hardpoints"),
        "{err}"
    );
    assert!(
        err.contains(&format!("line {}", line_of(&text, "[front.hardpoints]"))),
        "{err}"
    );
}

#[test]
fn nan_and_infinity_are_rejected_with_their_key_and_line() {
    let text = saloon().replacen(
        "lca_rear = [-170, 360, 146]",
        "lca_rear = [-170, nan, 146]",
        1,
    );
    let err = error_of(&text);
    assert!(
        err.contains(&format!("line {}", line_of(&text, "nan")))
            && err.contains("front.hardpoints.lca_rear")
            && err.contains("finite"),
        "{err}"
    );
    let text = saloon().replace("wheelbase_mm = 2800", "wheelbase_mm = inf");
    let err = error_of(&text);
    assert!(
        err.contains("vehicle.wheelbase_mm")
            && err.contains("finite")
            && err.contains(&format!("line {}", line_of(&text, "inf"))),
        "{err}"
    );
}

#[test]
fn a_duplicated_name_is_an_error_with_its_line() {
    let text = saloon().replacen("lca_rear = ", "lca_front = [1, 2, 3]\nlca_rear = ", 1);
    let err = error_of(&text);
    let second = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.starts_with("lca_front"))
        .nth(1)
        .expect("dup")
        .0
        + 1;
    assert!(
        err.contains("duplicate") && err.contains(&format!("line {second}")),
        "{err}"
    );
}

#[test]
fn out_of_range_and_wrong_values_are_explained() {
    let err =
        error_of(&saloon().replace("front_brake_fraction = 0.68", "front_brake_fraction = 1.5"));
    assert!(
        err.contains("vehicle.front_brake_fraction") && err.contains("outside"),
        "{err}"
    );
    let err = error_of(&saloon().replace("format_version = 1", "format_version = 7"));
    assert!(
        err.contains("format_version") && err.contains("version 1"),
        "{err}"
    );
    let err = error_of(&saloon().replacen(
        "topology = \"double_wishbone\"",
        "topology = \"trailing_arm\"",
        1,
    ));
    assert!(
        err.contains("trailing_arm")
            && err.contains(&format!("line {}", line_of(saloon(), "topology"))),
        "{err}"
    );
    let hatchback = PRESETS[1].1;
    let err = error_of(&hatchback.replace("steer_link = \"link5\"\n", ""));
    assert!(
        err.contains("rear.steer_link") && err.contains("five_link"),
        "{err}"
    );
    let err = error_of(&hatchback.replace("steer_link = \"link5\"", "steer_link = \"link9\""));
    assert!(err.contains("link1 to link5"), "{err}");
}

#[test]
fn a_zero_length_link_names_the_link() {
    let text = saloon().replacen(
        "tierod_outer = [-140, 735, 180]",
        "tierod_outer = [-145, 375, 190.75]",
        1,
    );
    let err = error_of(&text);
    assert!(
        err.contains("front axle, left corner")
            && err.contains("tie rod (tierod_inner–tierod_outer)")
            && err.contains("at least 1 mm"),
        "{err}"
    );
}

#[test]
fn a_tie_rod_too_short_to_reach_names_the_tie_rod_and_the_rack_travel_where_it_locks() {
    let design = parse_design(saloon()).expect("saloon");
    let front = design.front.as_ref().expect("front");
    let model = AxleModel::from_design(&design, AxlePosition::Front, front).expect("model");
    let spec = SweepSpec {
        motion: Motion::Steer,
        range: SweepRange {
            from: -0.15,
            to: 0.15,
            step: 0.005,
        },
        reference: TravelReference::WheelCentre,
    };
    let sweep = model
        .sweep(&spec, &SolveOptions::default())
        .expect("starts");
    assert_eq!(sweep.failures.len(), 2, "locks at both ends");
    for f in &sweep.failures {
        let text = f.to_string();
        assert!(
            text.contains("tie rod (tierod_inner–tierod_outer)"),
            "{text}"
        );
        assert!(text.contains("the mechanism locks at rack"), "{text}");
        assert!(
            (f.failed_at - f.last_valid).abs() < 1e-5,
            "lock located to 10 µm: {f:?}"
        );
        assert!(f.last_valid.abs() > 0.05 && f.last_valid.abs() < 0.15);
    }
    // The valid part is kept, contiguous through the design position.
    assert!(sweep.steps.iter().any(|s| s.input == 0.0));
    assert!(sweep.steps.windows(2).all(|w| w[1].input > w[0].input));
    assert!(
        sweep
            .steps
            .iter()
            .all(|s| s.input.abs() <= sweep.failures[0].last_valid.abs() + 1e-12)
    );
}

#[test]
fn a_wheel_driven_past_where_the_arms_reach_reports_the_travel_where_it_locks() {
    let design = parse_design(saloon()).expect("saloon");
    let front = design.front.as_ref().expect("front");
    let model = AxleModel::from_design(&design, AxlePosition::Front, front).expect("model");
    let spec = SweepSpec {
        motion: Motion::Bump,
        range: SweepRange {
            from: -0.4,
            to: 0.0,
            step: 0.01,
        },
        reference: TravelReference::WheelCentre,
    };
    let sweep = model
        .sweep(&spec, &SolveOptions::default())
        .expect("starts");
    let failure = sweep.failures.first().expect("droop beyond reach fails");
    let text = failure.to_string();
    assert!(
        text.contains("left corner")
            && text.contains("dead point")
            && text.contains("locks at travel"),
        "{text}"
    );
    assert!(failure.last_valid < -0.1, "{failure:?}");
}

#[test]
fn hardpoint_table_errors_name_the_line_and_field() {
    let dw = Topology::DoubleWishbone;
    let front = parse_design(saloon())
        .expect("saloon")
        .front
        .expect("front");
    let good = hardpoint::io::write_hardpoint_table(&front.hardpoints, &front.right_overrides);
    let cases: [(String, &str); 9] = [
        (
            good.replace("name,x_mm,y_mm,z_mm", "name,x,y,z"),
            // Line 1 is the convention stamp.
            "line 2: expected the header",
        ),
        (
            good.replacen("lca_front,", "lca_frnt,", 1),
            "`lca_frnt` is not a double_wishbone point",
        ),
        (
            good.replacen(",124\n", ",abc\n", 1),
            "`z_mm` is not a finite number: `abc`",
        ),
        (good.replacen(",124\n", ",124,5\n", 1), "expected 4 fields"),
        (
            good.lines()
                .filter(|l| !l.starts_with("uca_outer"))
                .map(|l| format!("{l}\n"))
                .collect(),
            "no row for uca_outer",
        ),
        (
            format!("{good}lca_front,1,2,3\n"),
            "`lca_front` (left) appears twice",
        ),
        (
            good.replacen(",124\n", ",1e9\n", 1),
            "`z_mm` = 1000000000 mm is beyond ±100000 mm",
        ),
        (
            "name,x_mm,y_mm,z_mm,side\nlca_front,1,2,3,middle\n".to_owned(),
            "`side` is `middle`, expected left or right",
        ),
        (
            good.replace("z_mm\n", "z_mm,side\n"),
            "expected 5 fields (name,x_mm,y_mm,z_mm,side), found 4",
        ),
    ];
    for (text, expected) in cases {
        let err = parse_hardpoint_table(&text, dw)
            .expect_err("rejected")
            .to_string();
        assert!(err.contains(expected), "expected `{expected}` in `{err}`");
    }
    let with_comments = format!("# exported\n\n{good}# end\n");
    assert!(parse_hardpoint_table(&with_comments, dw).is_ok());
    let numbered = parse_hardpoint_table(&good.replacen(",124\n", ",nan\n", 1), dw)
        .expect_err("nan")
        .to_string();
    assert!(numbered.starts_with("line "), "{numbered}");
}

#[test]
fn errors_the_toml_parser_finds_name_the_key_and_line() {
    let saloon = saloon();
    for (damaged, needle, key) in [
        (
            saloon.replacen("wheelbase_mm = 2800", "wheelbase_mm = \"long\"", 1),
            "\"long\"",
            "vehicle.wheelbase_mm",
        ),
        (
            saloon.replacen(
                "wheelbase_mm = 2800",
                "wheelbase_mm = 2800\nwheelbase_mm = 2900",
                1,
            ),
            "2900",
            "vehicle.wheelbase_mm",
        ),
        (
            saloon.replacen(
                "wheelbase_mm = 2800",
                "wheelbase_mm = 99999999999999999999",
                1,
            ),
            "99999999999999999999",
            "vehicle.wheelbase_mm",
        ),
        (
            saloon.replacen(
                "topology = \"double_wishbone\"",
                "topology = \"trailing_arm\"",
                1,
            ),
            "trailing_arm",
            "front.topology",
        ),
        (
            saloon.replacen("[front.wheel]", "[front.wheels]", 1),
            "[front.wheels]",
            "front.wheels",
        ),
    ] {
        let err = parse_design(&damaged).expect_err("rejected").to_string();
        let line = line_of(&damaged, needle);
        assert!(
            err.contains(&format!("line {line}: `{key}`")),
            "expected line {line} and `{key}` in: {err}"
        );
    }
}
