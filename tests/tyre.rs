//! The tyre from its size (`[axle.wheel] tyre = "205/55 R16"`): the unloaded radius from the
//! sidewall's numbers, the loaded radius from the static load and the tyre's rate when the
//! design does not give it, by hand on the saloon; the same size three ways; bad sizes and
//! missing data named at their key and line.

use hardpoint::io::{parse_design, write_design};
use hardpoint::kinematics::{AxlePosition, TyreSize};

const G: f64 = 9.80665;

fn saloon() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/presets/saloon.toml"))
        .expect("preset")
}

/// The saloon with its front wheel's `tyre_loaded_radius_mm = 315` line replaced by `lines`,
/// and no K&C static load at the front (so the load comes from the car's mass).
fn front_wheel(lines: &str) -> String {
    saloon()
        .replacen("tyre_loaded_radius_mm = 315\n", lines, 1)
        .replacen("[front.kc]\nstatic_load_n = 4200", "[front.kc]\n#", 1)
}

fn line_of(needle: &str, text: &str) -> usize {
    text.lines()
        .position(|l| l.starts_with(needle))
        .expect(needle)
        + 1
}

#[test]
fn the_loaded_radius_follows_from_the_size_the_static_load_and_the_tyre_rate() {
    let design = parse_design(&front_wheel("tyre = \"205/55 R16\"\n")).expect("reads");
    let front = design.front.as_ref().unwrap();
    // 205/55 R16: 8 in = 203.2 mm of rim radius + 0.55 × 205 mm of sidewall = 315.95 mm.
    // Static load: 1400 kg with the CG 1260 mm behind the front axle of a 2800 mm wheelbase
    // puts (2800 − 1260)/2800 of it on the front, half a side, plus the 45 kg unsprung:
    // F = (1400 × 1540/2800 / 2 + 45) g = 430 g = 4216.86 N; at 260 N/mm, 16.219 mm.
    let load = (1400.0 * 1540.0 / 2800.0 / 2.0 + 45.0) * G;
    let expected = 0.31595 - load / 260_000.0;
    assert!(
        (front.wheel.tyre_loaded_radius - expected).abs() < 1e-12,
        "{} vs {expected}",
        front.wheel.tyre_loaded_radius
    );
    let size = front.wheel.tyre.expect("size kept");
    assert!((size.unloaded_radius() - 0.31595).abs() < 1e-12);
    // The rear's is as given: no size there.
    assert_eq!(design.rear.as_ref().unwrap().wheel.tyre, None);
    // Written with the radius it derived, so the saved file keeps it.
    let text = write_design(&design);
    assert!(text.contains("tyre = \"205/55 R16\""), "{text}");
    // (to the nine decimals of a mm every length is written with)
    let mut again = parse_design(&text).expect("reads back");
    let back = &mut again.front.as_mut().unwrap().wheel.tyre_loaded_radius;
    assert!((*back - expected).abs() < 1e-12);
    *back = front.wheel.tyre_loaded_radius;
    assert_eq!(again, design);
}

#[test]
fn the_kc_static_load_is_the_load_where_the_design_gives_it() {
    let text = saloon()
        .replacen(
            "tyre_loaded_radius_mm = 315\n",
            "tyre = \"205/55 R16\"\n",
            1,
        )
        .replacen("static_load_n = 4200", "static_load_n = 3900", 1);
    let design = parse_design(&text).expect("reads");
    let radius = design.front.as_ref().unwrap().wheel.tyre_loaded_radius;
    assert!(
        (radius - (0.31595 - 3900.0 / 260_000.0)).abs() < 1e-12,
        "{radius}"
    );
}

#[test]
fn a_size_given_as_three_numbers_or_with_a_radius_is_the_same_tyre() {
    let string = parse_design(&front_wheel("tyre = \"205/55 R16\"\n")).expect("string");
    let numbers = parse_design(&front_wheel(
        "tyre_section_width_mm = 205\ntyre_aspect_ratio_pct = 55\nrim_diameter_in = 16\n",
    ))
    .expect("numbers");
    assert_eq!(string, numbers);
    // A given loaded radius wins; the size is kept beside it.
    let both = parse_design(&front_wheel(
        "tyre_loaded_radius_mm = 305\ntyre = \"20.5x7.0-13\"\n",
    ))
    .expect("both");
    let wheel = both.axle(AxlePosition::Front).unwrap().wheel;
    assert_eq!(wheel.tyre_loaded_radius, 0.305);
    assert!(matches!(wheel.tyre, Some(TyreSize::Flotation { .. })));
    assert!((wheel.tyre.unwrap().width() - 7.0 * 0.0254).abs() < 1e-15);
}

#[test]
fn a_bad_size_or_missing_data_is_named_at_its_key_and_line() {
    let text = front_wheel("tyre = \"205/55\"\n");
    let err = parse_design(&text).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("front.wheel.tyre"));
    assert_eq!(err.line, line_of("tyre = ", &text));
    assert!(err.to_string().contains("205/55 R16"), "{err}");
    // The size without the tyre's rate: no static deflection to take off.
    let text = front_wheel("tyre = \"205/55 R16\"\n").replacen("tyre_rate_n_per_mm = 260\n", "", 1);
    let err = parse_design(&text).unwrap_err();
    assert_eq!(
        err.key.as_deref(),
        Some("front.wheel.tyre_loaded_radius_mm")
    );
    assert_eq!(err.line, line_of("[front.wheel]", &text));
    assert!(err.to_string().contains("tyre_rate_n_per_mm"), "{err}");
    // Neither a radius nor a size.
    let text = front_wheel("");
    let err = parse_design(&text).unwrap_err();
    assert_eq!(
        err.key.as_deref(),
        Some("front.wheel.tyre_loaded_radius_mm")
    );
    assert!(err.to_string().contains("missing"), "{err}");
    // Two ways at once; half of the three numbers.
    for lines in [
        "tyre = \"205/55 R16\"\nrim_diameter_in = 16\n",
        "tyre_section_width_mm = 205\nrim_diameter_in = 16\n",
    ] {
        let err = parse_design(&front_wheel(lines)).unwrap_err();
        assert_eq!(
            err.key.as_deref(),
            Some("front.wheel.tyre"),
            "{lines}: {err}"
        );
    }
    // A tyre so soft it would sit on its rim.
    let text = front_wheel("tyre = \"205/55 R16\"\n").replacen(
        "tyre_rate_n_per_mm = 260",
        "tyre_rate_n_per_mm = 30",
        1,
    );
    let err = parse_design(&text).unwrap_err();
    assert!(err.to_string().contains("sidewall"), "{err}");
}
