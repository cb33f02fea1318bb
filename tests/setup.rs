//! Set-up adjustments: the turnbuckle and camber shims re-solve the corner; "solve for" reaches
//! its target. Checked against what a mechanic could measure: rod lengths, the arms' lengths,
//! the points that must not move.

mod common;

use common::{assert_near, presets};
use glam::DVec3;
use hardpoint::kinematics::setup::{Adjustment, SetupError, adjusted, solve_camber, solve_toe};
use hardpoint::kinematics::{AxleDesign, AxlePosition, Design, PointId};

fn saloon() -> Design {
    hardpoint::io::presets::default_design().unwrap()
}

fn p(axle: &AxleDesign, id: PointId) -> DVec3 {
    axle.hardpoints.get(id).unwrap()
}

#[test]
fn no_adjustment_changes_nothing() {
    let design = saloon();
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let before = design.axle(position).unwrap();
        let after = adjusted(&design, position, Adjustment::TieRod(0.0)).unwrap();
        for (id, q) in before.hardpoints.iter() {
            assert!((p(&after, id) - q).length() < 1e-12, "{id}");
        }
        assert!((after.wheel.static_toe - before.wheel.static_toe).abs() < 1e-12);
        assert!((after.wheel.static_camber - before.wheel.static_camber).abs() < 1e-12);
    }
}

#[test]
fn the_turnbuckle_reaches_its_toe_and_lengthens_only_the_tie_rod() {
    let design = saloon();
    let before = design.front.as_ref().unwrap();
    let target = 0.3f64.to_radians();
    let (change, after) = solve_toe(&design, AxlePosition::Front, target).unwrap();
    assert_near(after.wheel.static_toe.to_degrees(), 0.3, 1e-9, "toe");
    let length = |a: &AxleDesign, x, y| (p(a, x) - p(a, y)).length();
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
    let normal = DVec3::Y;
    let (stack, after) =
        solve_camber(&design, AxlePosition::Front, -1.5f64.to_radians(), normal).unwrap();
    assert_near(after.wheel.static_camber.to_degrees(), -1.5, 1e-9, "camber");
    assert!(
        stack > 0.0,
        "more negative camber takes shims outboard: {stack}"
    );
    use PointId::*;
    let length = |a: &AxleDesign, x, y| (p(a, x) - p(a, y)).length();
    // The arms keep their lengths; the ball joint sits s·n off its seat on the upright, so its
    // distances to the upright's other points are those of u + s n.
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
    let shimmed = p(before, UcaOuter) + normal * stack;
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
}

#[test]
fn adjustments_the_axle_cannot_take_are_refused_by_name() {
    let (_, hatchback) = presets()
        .into_iter()
        .find(|(n, _)| n.contains("hatch"))
        .unwrap();
    let err = adjusted(
        &hatchback,
        AxlePosition::Front,
        Adjustment::CamberShim {
            stack: 0.002,
            normal: DVec3::Y,
        },
    )
    .unwrap_err();
    assert_eq!(err, SetupError::NoUpperArm("macpherson"));
    let mut design = saloon();
    let front = design.front.as_mut().unwrap();
    front
        .right_overrides
        .set(PointId::TierodInner, DVec3::new(-0.145, -0.375, 0.2));
    let err = adjusted(&design, AxlePosition::Front, Adjustment::TieRod(0.001)).unwrap_err();
    assert!(matches!(err, SetupError::Asymmetric { .. }), "{err}");
    let err = solve_toe(&saloon(), AxlePosition::Front, 80f64.to_radians()).unwrap_err();
    assert!(err.to_string().contains("tie-rod"), "{err}");
    let zero = adjusted(
        &saloon(),
        AxlePosition::Front,
        Adjustment::CamberShim {
            stack: 0.002,
            normal: DVec3::ZERO,
        },
    );
    assert_eq!(zero.unwrap_err(), SetupError::ZeroNormal);
}
