//! Set-up adjustments (the turnbuckle, camber shims, the pushrod's length) as design fields:
//! built into the geometry the kinematics solve, kept beside the hardpoints as drawn; "solve
//! for" reaches its target. Checked against what a mechanic could measure: rod lengths, the
//! arms' lengths, the points that must not move, the spring's force at the ride height.

mod common;

use common::{assert_near, axle, presets, sweep};
use glam::DVec3;
use hardpoint::io::{parse_design, write_design};
use hardpoint::kinematics::setup::{SetupError, baked, solve_camber, solve_ride_height, solve_toe};
use hardpoint::kinematics::{
    AxleDesign, AxlePosition, Design, Motion, PointId, SetupAdjustments, TravelReference,
};

const WC: TravelReference = TravelReference::WheelCentre;
const G: f64 = 9.80665;

fn saloon() -> Design {
    hardpoint::io::presets::default_design().unwrap()
}

fn preset_text(name: &str) -> String {
    std::fs::read_to_string(format!(
        "{}/presets/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

fn p(axle: &AxleDesign, id: PointId) -> DVec3 {
    axle.hardpoints.get(id).unwrap()
}

fn length(a: &AxleDesign, x: PointId, y: PointId) -> f64 {
    (p(a, x) - p(a, y)).length()
}

/// The axle with `change` made to its adjustments, and that axle as set up.
fn adjusted(
    design: &Design,
    position: AxlePosition,
    change: impl Fn(&mut SetupAdjustments),
) -> Result<AxleDesign, SetupError> {
    let mut axle = design.axle(position).unwrap().clone();
    change(&mut axle.setup);
    baked(&axle).map(|a| a.into_owned())
}

#[test]
fn no_adjustment_changes_nothing() {
    let design = saloon();
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let before = design.axle(position).unwrap();
        assert!(matches!(baked(before), Ok(std::borrow::Cow::Borrowed(_))));
        // A zero turnbuckle through the whole re-solve: the same points, to rounding.
        let mut nudged = before.clone();
        nudged.setup.tie_rod = 1e-300;
        let after = baked(&nudged).unwrap();
        for (id, q) in before.hardpoints.iter() {
            assert!((p(&after, id) - q).length() < 1e-12, "{id}");
        }
        assert!((after.wheel.static_toe - before.wheel.static_toe).abs() < 1e-12);
    }
}

#[test]
fn the_turnbuckle_reaches_its_toe_and_lengthens_only_the_tie_rod() {
    let design = saloon();
    let before = design.front.as_ref().unwrap();
    let target = 0.3f64.to_radians();
    let (change, with_field) = solve_toe(&design, AxlePosition::Front, target).unwrap();
    // Stored as a field; the hardpoints stay as drawn.
    assert_eq!(with_field.setup.tie_rod, change);
    assert_eq!(with_field.hardpoints, before.hardpoints);
    let after = baked(&with_field).unwrap();
    assert_near(after.wheel.static_toe.to_degrees(), 0.3, 1e-9, "toe");
    // And the kinematics solve the axle as set up: the design-position toe is the target.
    let mut set_up = design.clone();
    set_up.front = Some(with_field.clone());
    let bump = sweep(
        &axle(&set_up, AxlePosition::Front),
        Motion::Bump,
        -10.0,
        10.0,
        10.0,
        WC,
    );
    let toe = bump.design_step().unwrap().metrics.left.toe;
    assert_near(toe.to_degrees(), 0.3, 1e-9, "design-position toe");
    use PointId::*;
    assert_near(
        length(&after, TierodInner, TierodOuter) - length(before, TierodInner, TierodOuter),
        change,
        1e-12,
        "the tie rod is longer by the change",
    );
    for (inner, outer) in [
        (LcaFront, LcaOuter),
        (LcaRear, LcaOuter),
        (UcaFront, UcaOuter),
        (UcaRear, UcaOuter),
    ] {
        assert_near(
            length(&after, inner, outer),
            length(before, inner, outer),
            1e-12,
            "arm",
        );
    }
    for id in [
        LcaFront,
        LcaRear,
        UcaFront,
        UcaRear,
        TierodInner,
        SpringUpper,
        DamperUpper,
    ] {
        assert_eq!(p(&after, id), p(before, id), "{id} is on the body");
    }
    // The wheel centre keeps its height (the car sits at the same ride height).
    assert_near(
        p(&after, WheelCenter).z,
        p(before, WheelCenter).z,
        1e-12,
        "height",
    );
    // The upright is rigid: its points keep their distances.
    for (a, b) in [
        (LcaOuter, UcaOuter),
        (LcaOuter, TierodOuter),
        (UcaOuter, WheelCenter),
    ] {
        assert_near(length(&after, a, b), length(before, a, b), 1e-12, "upright");
    }
}

#[test]
fn camber_shims_reach_their_camber_with_the_joint_off_the_upright_by_the_stack() {
    let design = saloon();
    let before = design.front.as_ref().unwrap();
    let normal = DVec3::new(0.0, 1.0, 0.1);
    let (stack, with_field) =
        solve_camber(&design, AxlePosition::Front, -1.5f64.to_radians(), normal).unwrap();
    let after = baked(&with_field).unwrap();
    assert_near(after.wheel.static_camber.to_degrees(), -1.5, 1e-6, "camber");
    assert!(
        stack > 0.0,
        "more negative camber takes shims outboard: {stack}"
    );
    use PointId::*;
    for (inner, outer) in [
        (UcaFront, UcaOuter),
        (UcaRear, UcaOuter),
        (LcaFront, LcaOuter),
    ] {
        assert_near(
            length(&after, inner, outer),
            length(before, inner, outer),
            1e-12,
            "arm",
        );
    }
    // The ball joint sits s·n off its seat on the upright, so its distances to the upright's
    // other points are those of u + s n.
    let shimmed = p(before, UcaOuter) + normal.normalize() * stack;
    for other in [LcaOuter, TierodOuter, WheelCenter] {
        assert_near(
            length(&after, UcaOuter, other),
            (shimmed - p(before, other)).length(),
            1e-12,
            "joint on the shims",
        );
    }
    assert_near(
        length(&after, TierodInner, TierodOuter),
        length(before, TierodInner, TierodOuter),
        1e-12,
        "tie rod",
    );
    // Toe then camber: the second solve keeps the first's turnbuckle.
    let (_, toe_set) = solve_toe(&design, AxlePosition::Front, 0.2f64.to_radians()).unwrap();
    let mut both = design.clone();
    both.front = Some(toe_set);
    let (_, camber_set) =
        solve_camber(&both, AxlePosition::Front, -1.0f64.to_radians(), DVec3::Y).unwrap();
    assert_ne!(camber_set.setup.tie_rod, 0.0);
    assert_near(
        baked(&camber_set).unwrap().wheel.static_camber.to_degrees(),
        -1.0,
        1e-9,
        "camber after toe",
    );
}

#[test]
fn the_pushrod_turns_only_the_rocker_and_what_it_carries() {
    let design = presets()
        .into_iter()
        .find(|(n, _)| n.contains("formula"))
        .unwrap()
        .1;
    let before = design.front.as_ref().unwrap();
    let after = adjusted(&design, AxlePosition::Front, |s| s.pushrod = 0.002).unwrap();
    use PointId::*;
    assert_near(
        length(&after, PushrodOuter, PushrodInner) - length(before, PushrodOuter, PushrodInner),
        0.002,
        1e-12,
        "the pushrod is 2 mm longer",
    );
    // The knuckle and arms do not move; the rocker's points turn about its axis.
    for id in [WheelCenter, LcaOuter, UcaOuter, TierodOuter, PushrodOuter] {
        assert!((p(&after, id) - p(before, id)).length() < 1e-12, "{id}");
    }
    let (pivot, axis) = (
        p(before, RockerPivot),
        (p(before, RockerAxis) - p(before, RockerPivot)).normalize(),
    );
    let off_axis = |a: &AxleDesign, id| {
        let v = p(a, id) - pivot;
        (v - axis * axis.dot(v)).length()
    };
    for id in [PushrodInner, SpringLower, DamperLower, HeaveLeft] {
        assert_near(off_axis(&after, id), off_axis(before, id), 1e-12, "radius");
        assert!(
            (p(&after, id) - p(before, id)).length() > 1e-4,
            "{id} turned"
        );
    }
}

#[test]
fn the_pushrod_solve_makes_the_spring_carry_the_static_load_at_the_ride_height() {
    // By hand: 230 kg sprung, CG 800 mm behind the front axle of a 1550 mm wheelbase: the
    // front carries 750/1550 of it, half a side: W = 230 × 750 / 1550 / 2 × g. The spring then
    // pushes P = W / MR with MR its shortening per contact-patch travel (the load acts there;
    // a central difference of its length, not the program's rate), so its length must be
    // L₀ − P / k, with the patches at travel −H (and the heave spring's share off its free
    // length, below).
    let design = presets()
        .into_iter()
        .find(|(n, _)| n.contains("formula"))
        .unwrap()
        .1;
    let free = design
        .front
        .as_ref()
        .unwrap()
        .elastics
        .unwrap()
        .spring_free_length
        .unwrap();
    let sprung = 230.0 * 750.0 / 1550.0 / 2.0 * G;
    for height_mm in [0.0, 8.0, -5.0] {
        let height = height_mm * 1e-3;
        let (change, with_field) = solve_ride_height(&design, AxlePosition::Front, height).unwrap();
        assert_eq!(with_field.setup.pushrod, change);
        let mut set_up = design.clone();
        set_up.front = Some(with_field);
        let model = axle(&set_up, AxlePosition::Front);
        let at = -height_mm;
        let bump = sweep(
            &model,
            Motion::Bump,
            at - 0.01,
            at + 0.01,
            0.01,
            TravelReference::ContactPatch,
        );
        let spring_length = |k: usize| {
            let (upper, lower) = model
                .left()
                .posed(&bump.steps[k].state.left)
                .spring
                .unwrap();
            (upper - lower).length()
        };
        let mr = (spring_length(0) - spring_length(2)) / 2e-5;
        // The heave spring, free at its design length, shares its force off it between the
        // two wheels: W = P m + F_h m_h / 2 (virtual work over both wheels in heave).
        let heave_length = |state: &hardpoint::kinematics::AxleState| {
            let l = model.left().posed(&state.left).heave_end.unwrap();
            let r = model.right().posed(&state.right).heave_end.unwrap();
            (l - DVec3::new(r.x, -r.y, r.z)).length()
        };
        let free_heave =
            heave_length(&common::design_step(&model, TravelReference::ContactPatch).state);
        let m_h = (heave_length(&bump.steps[0].state) - heave_length(&bump.steps[2].state)) / 2e-5;
        let k_h = 4_000.0; // [front.heave] rate_n_per_mm = 4
        let heave_force = k_h * (free_heave - heave_length(&bump.steps[1].state));
        let needed = free - (sprung - heave_force * m_h / 2.0) / mr / 35_000.0;
        assert_near(
            spring_length(1),
            needed,
            1e-8,
            &format!("spring at {height_mm} mm"),
        );
    }
    // Nothing to solve with: no free length.
    let fs = parse_design(&preset_text("formula_student").replacen("free_length_mm = 183", "", 1))
        .unwrap();
    let err = solve_ride_height(&fs, AxlePosition::Front, 0.0).unwrap_err();
    assert!(err.to_string().contains("free_length_mm"), "{err}");
    let err = solve_ride_height(&saloon(), AxlePosition::Front, 0.0).unwrap_err();
    assert!(
        matches!(err, SetupError::RideHeightData(_) | SetupError::NoPushrod),
        "{err}"
    );
}

#[test]
fn the_adjustments_are_design_fields_that_read_back() {
    let text = preset_text("saloon").replacen(
        "[front.wheel]",
        "[front.setup]\ntie_rod_change_mm = 0.5\ncamber_shim_mm = 2\nshim_normal = [0, 1, 0.1]\n\n[front.wheel]",
        1,
    );
    let design = parse_design(&text).unwrap();
    let front = design.front.as_ref().unwrap();
    assert_eq!(front.setup.tie_rod, 0.0005);
    assert_eq!(front.setup.camber_shim, 0.002);
    assert_eq!(front.setup.shim_normal, Some(DVec3::new(0.0, 1.0, 0.1)));
    assert_eq!(parse_design(&write_design(&design)).unwrap(), design);
    // The fields give the axle the kinematics of the geometry they build: the same sweep as
    // the set-up axle written out as plain hardpoints.
    let mut plain = design.clone();
    plain.front = Some(baked(front).unwrap().into_owned());
    let a = sweep(
        &axle(&design, AxlePosition::Front),
        Motion::Bump,
        -40.0,
        40.0,
        20.0,
        WC,
    );
    let b = sweep(
        &axle(&plain, AxlePosition::Front),
        Motion::Bump,
        -40.0,
        40.0,
        20.0,
        WC,
    );
    for (x, y) in a.steps.iter().zip(&b.steps) {
        assert_near(
            x.metrics.left.camber,
            y.metrics.left.camber,
            1e-12,
            "camber",
        );
        assert_near(x.metrics.left.toe, y.metrics.left.toe, 1e-12, "toe");
    }
}

#[test]
fn adjustments_the_axle_cannot_take_are_refused_by_name() {
    let (_, hatchback) = presets()
        .into_iter()
        .find(|(n, _)| n.contains("hatch"))
        .unwrap();
    let err = adjusted(&hatchback, AxlePosition::Front, |s| s.camber_shim = 0.002).unwrap_err();
    assert_eq!(err, SetupError::NoUpperArm("macpherson"));
    let err = adjusted(&saloon(), AxlePosition::Front, |s| s.pushrod = 0.002).unwrap_err();
    assert_eq!(err, SetupError::NoPushrod);
    let mut design = saloon();
    let front = design.front.as_mut().unwrap();
    front
        .right_overrides
        .set(PointId::TierodInner, DVec3::new(-0.145, -0.375, 0.2));
    let err = solve_toe(&design, AxlePosition::Front, 0.001).unwrap_err();
    assert!(matches!(err, SetupError::Asymmetric { .. }), "{err}");
    let err = solve_toe(&saloon(), AxlePosition::Front, 80f64.to_radians()).unwrap_err();
    assert!(err.to_string().contains("tie-rod"), "{err}");
    let zero = solve_camber(&saloon(), AxlePosition::Front, 0.0, DVec3::ZERO);
    assert_eq!(zero.unwrap_err(), SetupError::ZeroNormal);
    // In a file: at the key and its line.
    let line_of =
        |needle: &str, text: &str| text.lines().position(|l| l.starts_with(needle)).unwrap() + 1;
    let text = preset_text("hatchback").replacen(
        "[front.wheel]",
        "[front.setup]\ncamber_shim_mm = 2\n\n[front.wheel]",
        1,
    );
    let err = parse_design(&text).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("front.setup.camber_shim_mm"));
    assert_eq!(err.line, line_of("camber_shim_mm", &text));
    let text = preset_text("saloon").replacen(
        "[front.wheel]",
        "[front.setup]\npushrod_change_mm = 2\n\n[front.wheel]",
        1,
    );
    let err = parse_design(&text).unwrap_err();
    assert_eq!(
        err.key.as_deref(),
        Some("front.setup.pushrod_change_mm"),
        "{err}"
    );
    for (lines, key) in [
        ("tie_rod_change_mm = 80", "front.setup.tie_rod_change_mm"),
        (
            "camber_shim_mm = 1\nshim_normal = [0, 0, 0]",
            "front.setup.shim_normal",
        ),
    ] {
        let text = preset_text("saloon").replacen(
            "[front.wheel]",
            &format!("[front.setup]\n{lines}\n\n[front.wheel]"),
            1,
        );
        let err = parse_design(&text).unwrap_err();
        assert_eq!(err.key.as_deref(), Some(key), "{err}");
    }
    // Adjustments on an axle with right-side overrides: the set-up table is named.
    let text = preset_text("saloon").replacen(
        "[front.wheel]",
        "[front.setup]\ntie_rod_change_mm = 1\n\n[front.right_hardpoints]\ntierod_inner = [-145, -375, 200]\n\n[front.wheel]",
        1,
    );
    let err = parse_design(&text).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("front.setup"), "{err}");
    assert_eq!(err.line, line_of("[front.setup]", &text));
}

#[test]
fn any_adjustment_on_a_perturbed_design_is_built_or_refused_and_keeps_the_links() {
    // 150 random set-ups of ±20 mm on perturbed (±5 mm) saloon and Formula Student fronts:
    // each is built in or refused with a reason, never a panic, and what is built keeps every
    // arm's and rod's length (the tie rod's and pushrod's changed by exactly the adjustment).
    let mut rng = common::Rng(0x5e7u64);
    let fs = presets()
        .into_iter()
        .find(|(n, _)| n.contains("formula"))
        .unwrap()
        .1;
    let (mut built, mut refused) = (0, 0);
    for k in 0..150 {
        let base = if k % 2 == 0 { saloon() } else { fs.clone() };
        let design = rng.perturbed(&base, AxlePosition::Front, 0.005);
        let before = design.front.as_ref().unwrap();
        let (tie_rod, shim, pushrod) = (
            0.02 * rng.symmetric(),
            0.02 * rng.symmetric(),
            0.02 * rng.symmetric(),
        );
        let result = adjusted(&design, AxlePosition::Front, |s| {
            s.tie_rod = tie_rod;
            s.camber_shim = shim;
            s.pushrod = if k % 2 == 0 { 0.0 } else { pushrod };
        });
        let after = match result {
            Ok(after) => after,
            Err(e) => {
                assert!(!e.to_string().is_empty());
                refused += 1;
                continue;
            }
        };
        built += 1;
        use PointId::*;
        for (a, b, change) in [
            (LcaFront, LcaOuter, 0.0),
            (UcaRear, UcaOuter, 0.0),
            (TierodInner, TierodOuter, tie_rod),
        ] {
            assert_near(
                length(&after, a, b),
                length(before, a, b) + change,
                1e-9,
                &format!("{a}-{b}"),
            );
        }
        if k % 2 == 1 {
            assert_near(
                length(&after, PushrodOuter, PushrodInner),
                length(before, PushrodOuter, PushrodInner) + pushrod,
                1e-9,
                "pushrod",
            );
        }
    }
    assert!(built > 100, "built {built}, refused {refused}");
}
