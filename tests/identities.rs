//! Hand-derivable identities of the kinematics (issue 2, "Tests that must exist").

mod common;

use common::{assert_near, axle, max_constraint_error, planar_double_wishbone, presets, sweep};
use hardpoint::kinematics::PointId;
use hardpoint::kinematics::{
    AxlePosition, CornerInput, CornerModel, CornerState, Motion, Pose, SolveOptions,
    TravelReference,
};

const WC: TravelReference = TravelReference::WheelCentre;

#[test]
fn parallel_equal_length_arms_give_zero_camber_change() {
    // Front view: a parallelogram (lower arm moved straight up by 0.3 m).
    let design = planar_double_wishbone(([0.35, 0.15], [0.75, 0.12]), ([0.35, 0.45], [0.75, 0.42]));
    let model = axle(&design, AxlePosition::Front);
    let sweep = sweep(&model, Motion::Bump, -80.0, 80.0, 5.0, WC);
    assert!(sweep.failures.is_empty(), "{:?}", sweep.failures);
    assert_eq!(sweep.steps.len(), 33);
    for step in &sweep.steps {
        let m = &step.metrics.left;
        assert_near(m.camber, 0.0, 1e-12, "camber");
        assert_near(m.camber_gain, 0.0, 1e-12, "camber gain");
        assert!(
            m.fvic.is_err(),
            "instant centre must be at infinity, got {:?}",
            m.fvic
        );
        assert!(m.fvsa.is_err());
    }
}

#[test]
fn horizontal_parallel_arms_put_the_roll_centre_on_the_ground() {
    // Unequal lengths, both arms horizontal at the design position.
    let design = planar_double_wishbone(([0.35, 0.12], [0.75, 0.12]), ([0.5, 0.45], [0.72, 0.45]));
    let model = axle(&design, AxlePosition::Front);
    let sweep = sweep(&model, Motion::Bump, 0.0, 0.0, 1.0, WC);
    let design_step = &sweep.steps[0];
    let rc = design_step
        .metrics
        .axle
        .roll_centre_z
        .expect("kinematic roll centre height");
    assert_near(rc, 0.0, 1e-9, "kinematic roll centre height");
    let rc_geometric = design_step
        .metrics
        .axle
        .roll_centre_geometric_z
        .expect("geometric roll centre height");
    assert_near(rc_geometric, 0.0, 1e-9, "geometric roll centre height");
}

#[test]
fn camber_gain_is_minus_one_over_fvsa_for_a_planar_double_wishbone() {
    // Zero static camber: the wheel centre is straight above the contact patch, so one metre
    // of wheel-centre travel turns the wheel by 1/FVSA rad about the FVIC; with the IC inboard
    // the top of the wheel leans in (negative camber), hence the minus sign.
    let design = planar_double_wishbone(([0.35, 0.15], [0.75, 0.11]), ([0.48, 0.47], [0.72, 0.48]));
    let model = axle(&design, AxlePosition::Front);
    let sweep = sweep(&model, Motion::Bump, -60.0, 60.0, 20.0, WC);
    let design_step = sweep
        .steps
        .iter()
        .find(|s| s.input == 0.0)
        .expect("design step");
    let m = &design_step.metrics.left;
    let fvsa = m.fvsa.expect("finite FVSA");
    assert!(fvsa > 0.0, "instant centre inboard");
    assert_near(
        m.camber_gain,
        -1.0 / fvsa,
        1e-9 * (1.0 / fvsa).abs(),
        "camber gain vs -1/FVSA",
    );
    // Planar: the knuckle neither yaws nor pitches.
    assert_near(m.bump_steer, 0.0, 1e-12, "bump steer");
    assert!(m.svic.is_err(), "no side-view rotation");

    // Roll centre of a planar double wishbone by hand: the line from the contact patch
    // (y_cp, 0) through the FVIC (y_ic, z_ic), at the centreline.
    let (y_ic, z_ic) = m.fvic.expect("finite FVIC");
    let y_cp = m.contact_patch.y;
    let by_hand = z_ic * y_cp / (y_cp - y_ic);
    let rc = design_step.metrics.axle.roll_centre_z.expect("roll centre");
    assert_near(
        rc,
        by_hand,
        1e-9,
        "kinematic roll centre vs hand construction",
    );
    let rc_geometric = design_step
        .metrics
        .axle
        .roll_centre_geometric_z
        .expect("geometric");
    assert_near(
        rc_geometric,
        by_hand,
        1e-9,
        "geometric roll centre vs hand construction",
    );
    assert_near(
        design_step.metrics.axle.roll_centre_y.expect("y"),
        0.0,
        1e-12,
        "roll centre y",
    );
}

/// Central difference of a corner quantity over travel, from solved poses. The poses are
/// solved to 1e-15 m (not the default 1e-13): with h = 10 µm the difference carries the
/// residual divided by h, and the default would leave 1e-8 of noise in a rate.
fn central_difference(
    model: &CornerModel,
    at: &CornerState,
    h: f64,
    f: impl Fn(&CornerState) -> f64,
) -> f64 {
    central_difference_at(model, at, h, WC, f)
}

/// A rate from the twist against its finite difference: to 1e-6 of the larger (at least 1e-3).
#[track_caller]
fn assert_rate_matches(analytic: f64, numeric: f64, what: &str) {
    let scale = analytic.abs().max(numeric.abs()).max(1e-3);
    assert!(
        (analytic - numeric).abs() <= 1e-6 * scale,
        "{what}: twist {analytic} vs finite difference {numeric}"
    );
}

/// [`central_difference`] over travel measured at `reference`.
fn central_difference_at(
    model: &CornerModel,
    at: &CornerState,
    h: f64,
    reference: TravelReference,
    f: impl Fn(&CornerState) -> f64,
) -> f64 {
    let options = SolveOptions {
        residual_tolerance: 1e-15,
        ..SolveOptions::default()
    };
    let z0 = model.design_reference_height(reference);
    let solve = |dz: f64| {
        let input = CornerInput {
            travel: at.input.travel + dz,
            rack: at.input.rack,
        };
        model
            .solve_from(at, input, reference, z0, &options)
            .expect("small step solves")
    };
    (f(&solve(h)) - f(&solve(-h))) / (2.0 * h)
}

#[test]
fn rates_from_the_twist_equal_central_finite_differences() {
    let h = 1e-5;
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            if design.axle(position).is_none() {
                continue;
            }
            let model = axle(&design, position);
            let sweep = sweep(&model, Motion::Bump, -60.0, 60.0, 30.0, WC);
            for step in &sweep.steps {
                let corner = model.left();
                let state = &step.state.left;
                let m = &step.metrics.left;
                let what = format!("{name} {} at {} m", position.name(), step.input);
                let close = |analytic: f64, numeric: f64, label: &str| {
                    assert_rate_matches(analytic, numeric, &format!("{what}: {label}"));
                };
                // CONVENTIONS.md: camber = asin(−s_z).
                let camber = |s: &CornerState| {
                    let spin = s.pose.vector(corner.spin_axis());
                    (-spin.z).asin()
                };
                let toe = |s: &CornerState| {
                    let spin = s.pose.vector(corner.spin_axis());
                    spin.x.atan2(spin.y)
                };
                close(
                    m.camber_gain,
                    central_difference(corner, state, h, camber),
                    "camber gain",
                );
                close(
                    m.bump_steer,
                    central_difference(corner, state, h, toe),
                    "bump steer",
                );
                // Every knuckle point's velocity, which is all the twist is.
                for point in [
                    corner.wheel_center(),
                    corner.rods()[0].knuckle,
                    corner.rods()[4 % corner.rods().len()].knuckle,
                ] {
                    let v = state.per_travel.velocity_of(state.pose.point(point));
                    for k in 0..3 {
                        let numeric =
                            central_difference(corner, state, h, |s| s.pose.point(point)[k]);
                        close(v[k], numeric, "point velocity");
                    }
                }
                if let (Some(spring), Ok(mr)) = (corner.spring(), m.spring_motion_ratio)
                    && matches!(spring.mount, hardpoint::kinematics::links::Carrier::Knuckle)
                {
                    let length =
                        |s: &CornerState| -(spring.upper - s.pose.point(spring.lower)).length();
                    close(
                        mr,
                        central_difference(corner, state, h, length),
                        "spring motion ratio",
                    );
                }
            }
        }
    }
}

#[test]
fn arm_mounted_motion_ratio_equals_finite_difference_of_spring_length() {
    use hardpoint::kinematics::links::Carrier as Mount;
    let (_, design) = presets()
        .into_iter()
        .find(|(n, _)| *n == "saloon")
        .expect("saloon");
    let model = axle(&design, AxlePosition::Front);
    let corner = model.left();
    let spring = *corner.spring().expect("spring");
    let Mount::Arm(arm) = spring.mount else {
        panic!("saloon spring is on the lower arm")
    };
    // The spring's lower end rotates with the lower arm; find the arm angle from its outer
    // ball joint and rotate the design point by it, independently of the code under test.
    let spring_length = |s: &CornerState| {
        let axis = (arm.rear - arm.front).normalize();
        let perp = |v: glam::DVec3| v - axis * axis.dot(v);
        let r0 = perp(arm.outer - arm.front);
        let r = perp(s.pose.point(arm.outer) - arm.front);
        let angle = axis.dot(r0.cross(r)).atan2(r0.dot(r));
        let lower =
            arm.front + glam::DMat3::from_axis_angle(axis, angle) * (spring.lower - arm.front);
        (spring.upper - lower).length()
    };
    let sweep = sweep(&model, Motion::Bump, -50.0, 50.0, 25.0, WC);
    for step in &sweep.steps {
        let numeric = -central_difference(corner, &step.state.left, 1e-5, spring_length);
        let analytic = step.metrics.left.spring_motion_ratio.expect("spring");
        assert!(
            (analytic - numeric).abs() < 1e-6 * analytic.abs(),
            "{analytic} vs {numeric}"
        );
    }
}

#[test]
fn rack_twist_equals_finite_difference_of_rack_travel() {
    let options = SolveOptions::default();
    for (name, design) in presets() {
        let model = axle(&design, AxlePosition::Front);
        let corner = model.left();
        let z0 = corner.design_reference_height(WC);
        let design_state = corner.solve_design(WC, &options).expect("design");
        let h = 1e-5;
        let solve = |rack: f64| {
            corner
                .solve_from(
                    &design_state,
                    CornerInput { travel: 0.0, rack },
                    WC,
                    z0,
                    &options,
                )
                .expect("rack step")
        };
        let (plus, minus) = (solve(h), solve(-h));
        let p = corner.wheel_center() + glam::DVec3::new(0.1, 0.05, 0.2);
        let numeric = (plus.pose.point(p) - minus.pose.point(p)) / (2.0 * h);
        let analytic = design_state.per_rack.velocity_of(p);
        assert!(
            (numeric - analytic).length() < 1e-6 * analytic.length(),
            "{name}: {analytic} vs {numeric}"
        );
    }
}

#[test]
fn every_link_length_is_preserved_at_every_step() {
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            if design.axle(position).is_none() {
                continue;
            }
            let model = axle(&design, position);
            for (motion, from, to, step) in [
                (Motion::Bump, -80.0, 80.0, 1.0),
                (Motion::Roll, -3.0, 3.0, 0.25),
                (Motion::Steer, -40.0, 40.0, 2.0),
            ] {
                for reference in [TravelReference::WheelCentre, TravelReference::ContactPatch] {
                    let sweep = sweep(&model, motion, from, to, step, reference);
                    assert!(
                        sweep.failures.is_empty(),
                        "{name} {motion:?}: {:?}",
                        sweep.failures
                    );
                    for s in &sweep.steps {
                        for (corner, state) in [
                            (model.left(), &s.state.left),
                            (model.right(), &s.state.right),
                        ] {
                            let err = max_constraint_error(corner, state);
                            assert!(
                                err < 1e-12,
                                "{name} {motion:?} at {}: constraint error {err:e} m",
                                s.input
                            );
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn contact_patch_reference_moves_the_patch_by_the_travel() {
    for (name, design) in presets() {
        let model = axle(&design, AxlePosition::Front);
        let cp0 = model.left().contact_patch(&Pose::IDENTITY).z;
        let wc0 = model.left().wheel_center().z;
        let sweep = sweep(
            &model,
            Motion::Bump,
            -50.0,
            50.0,
            10.0,
            TravelReference::ContactPatch,
        );
        for s in &sweep.steps {
            let m = &s.metrics.left;
            assert_near(m.contact_patch.z - cp0, s.input, 1e-12, name);
            if s.input != 0.0 {
                // With camber changing, the wheel centre travels a different amount.
                assert!(
                    (m.wheel_center.z - wc0 - s.input).abs() > 1e-9,
                    "{name}: references differ"
                );
            }
        }
    }
}

#[test]
fn the_right_wheel_mirrors_the_left() {
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            if design.axle(position).is_none() {
                continue;
            }
            let model = axle(&design, position);
            assert!(model.is_symmetric());
            // Solve the right corner on its own (mirrored points, mirrored rack), not shared.
            let model = model.solving_both_corners();
            let bump = sweep(&model, Motion::Bump, -80.0, 80.0, 10.0, WC);
            for s in &bump.steps {
                let (l, r) = (&s.metrics.left, &s.metrics.right);
                assert_near(l.camber, r.camber, 1e-12, name);
                assert_near(l.toe, r.toe, 1e-12, name);
                assert_near(l.camber_gain, r.camber_gain, 1e-10, name);
                assert_near(
                    l.scrub_radius.expect("scrub"),
                    r.scrub_radius.expect("scrub"),
                    1e-12,
                    name,
                );
                assert_near(l.wheel_center.y, r.wheel_center.y, 1e-12, name);
                assert_near(s.metrics.axle.roll_centre_y.expect("rc y"), 0.0, 1e-9, name);
            }
            // Roll: the left wheel at −φ is the right wheel at +φ.
            let roll = sweep(&model, Motion::Roll, -3.0, 3.0, 0.5, WC);
            let n = roll.steps.len();
            for i in 0..n {
                let (a, b) = (&roll.steps[i], &roll.steps[n - 1 - i]);
                assert_near(a.input, -b.input, 1e-15, "symmetric range");
                assert_near(a.metrics.left.camber, b.metrics.right.camber, 1e-12, name);
                assert_near(a.metrics.left.toe, b.metrics.right.toe, 1e-12, name);
                assert_near(
                    a.metrics.axle.roll_centre_y.expect("rc"),
                    -b.metrics.axle.roll_centre_y.expect("rc"),
                    1e-9,
                    name,
                );
            }
        }
    }
}

#[test]
fn every_sweep_passes_through_the_design_position_at_zero_input() {
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            let Some(axle_design) = design.axle(position) else {
                continue;
            };
            let model = axle(&design, position);
            for motion in [Motion::Bump, Motion::Roll, Motion::Steer] {
                for reference in [TravelReference::WheelCentre, TravelReference::ContactPatch] {
                    let sweep = sweep(&model, motion, -20.0, 20.0, 2.5, reference);
                    let at_zero = sweep
                        .steps
                        .iter()
                        .find(|s| s.input == 0.0)
                        .expect("zero step");
                    for state in [&at_zero.state.left, &at_zero.state.right] {
                        assert!(
                            (state.pose.rotation - glam::DMat3::IDENTITY)
                                .abs_diff_eq(glam::DMat3::ZERO, 1e-12)
                                && state.pose.translation.length() < 1e-12,
                            "{name} {motion:?}: pose at zero is not the design pose: {:?}",
                            state.pose
                        );
                    }
                    let m = &at_zero.metrics.left;
                    assert_near(
                        m.camber,
                        axle_design.wheel.static_camber,
                        1e-12,
                        "static camber",
                    );
                    assert_near(m.toe, axle_design.wheel.static_toe, 1e-12, "static toe");
                    assert_near(m.half_track_change, 0.0, 1e-12, "half-track change");
                }
            }
        }
    }
}

#[test]
fn ackermann_ideal_angle_satisfies_the_cot_relation() {
    let (_, design) = presets().into_iter().next().expect("preset");
    let model = axle(&design, AxlePosition::Front);
    let sweep = sweep(&model, Motion::Steer, -40.0, 40.0, 10.0, WC);
    for s in sweep.steps.iter().filter(|s| s.input != 0.0) {
        let a = &s.metrics.axle;
        let (l, r) = (&s.metrics.left, &s.metrics.right);
        let inner = a.steer_left.abs().max(a.steer_right.abs());
        let ideal = a.ackermann_ideal_outer.expect("ideal outer angle");
        let track = l.steer_axis_ground.expect("left").y + r.steer_axis_ground.expect("right").y;
        let lhs = 1.0 / ideal.tan() - 1.0 / inner.tan();
        assert_near(
            lhs,
            track / design.vehicle.wheelbase,
            1e-12,
            "cot δo − cot δi = t/l",
        );
        // The wheel on the side the car turns to steers more.
        let turning_left = a.steer_left + a.steer_right > 0.0;
        assert_eq!(turning_left, a.steer_left.abs() > a.steer_right.abs());
    }
}

/// The turning radius runs to infinity straight ahead (R = l / sin δo): its plot is drawn
/// within ±20 m, the values inside as they are, every one beyond on the edge and listed.
#[test]
fn the_turning_radius_plot_is_drawn_within_its_window() {
    use hardpoint::kinematics::Side;
    use hardpoint::metric::{FAR_POINT_WINDOW_MM, MetricId, clipped_to_window};
    let (_, design) = presets().into_iter().next().expect("preset");
    let model = axle(&design, AxlePosition::Front);
    let sweep = sweep(&model, Motion::Steer, -40.0, 40.0, 0.5, WC);
    let metric = MetricId::TurningRadius;
    assert_eq!(metric.plot_window_mm(), Some(FAR_POINT_WINDOW_MM));
    assert_eq!(MetricId::Camber.plot_window_mm(), None);
    let raw: Vec<[f64; 2]> = sweep
        .steps
        .iter()
        .filter_map(|s| Some([s.input, metric.value(s, Side::Left, 1.5).ok()?]))
        .collect();
    let far = raw.iter().filter(|p| p[1].abs() > 20_000.0).count();
    let near = raw.iter().filter(|p| p[1].abs() < 10_000.0).count();
    assert!(far > 0 && near > 0, "{far} beyond 20 m, {near} within 10 m");
    let (drawn, beyond) = clipped_to_window(metric, &raw);
    assert_eq!(beyond.len(), far);
    for (d, r) in drawn.iter().zip(&raw) {
        assert_eq!(d[0], r[0]);
        if r[1].abs() <= 20_000.0 {
            assert_eq!(d[1], r[1]);
        } else {
            assert_eq!(d[1], 20_000.0f64.copysign(r[1]));
            assert!(beyond.contains(d));
        }
    }
}

#[test]
fn a_right_side_override_moves_only_the_right_wheel() {
    let (_, mut design) = presets().into_iter().next().expect("preset");
    let front = design.front.as_mut().expect("front");
    let mirrored = front
        .right_hardpoints()
        .get(PointId::TierodInner)
        .expect("point");
    front.right_overrides.set(
        PointId::TierodInner,
        mirrored + glam::DVec3::new(0.0, 0.0, 0.01),
    );
    let model = axle(&design, AxlePosition::Front);
    assert!(!model.is_symmetric());
    let plain = axle(&presets()[0].1, AxlePosition::Front);
    let (a, b) = (
        sweep(&model, Motion::Bump, -40.0, 40.0, 10.0, WC),
        sweep(&plain, Motion::Bump, -40.0, 40.0, 10.0, WC),
    );
    for (s, t) in a.steps.iter().zip(&b.steps) {
        assert_eq!(s.metrics.left, t.metrics.left, "left wheel unchanged");
        if s.input != 0.0 {
            assert!(
                (s.metrics.right.toe - t.metrics.right.toe).abs() > 1e-5,
                "right toe changes in bump"
            );
        }
    }
}

#[test]
fn the_travel_by_rack_grid_agrees_with_the_single_sweeps() {
    use hardpoint::kinematics::SweepRange;
    let (_, design) = presets().into_iter().next().expect("preset");
    let model = axle(&design, AxlePosition::Front);
    let options = SolveOptions::default();
    let travel = SweepRange {
        from: -0.05,
        to: 0.05,
        step: 0.01,
    };
    let rack = SweepRange {
        from: -0.03,
        to: 0.03,
        step: 0.01,
    };
    let grid = model
        .sweep_grid(&travel, &rack, WC, &options)
        .expect("grid");
    assert_eq!(grid.len(), 7);
    let bump = sweep(&model, Motion::Bump, -50.0, 50.0, 10.0, WC);
    let steer = sweep(&model, Motion::Steer, -30.0, 30.0, 10.0, WC);
    for (rack_value, row) in &grid {
        assert!(row.failures.is_empty());
        assert_eq!(row.steps.len(), 11);
        let at_zero_travel = row
            .steps
            .iter()
            .find(|s| s.input == 0.0)
            .expect("zero travel");
        let on_steer = steer
            .steps
            .iter()
            .find(|s| (s.input - rack_value).abs() < 1e-12)
            .expect("rack");
        assert_near(
            at_zero_travel.metrics.left.toe,
            on_steer.metrics.left.toe,
            1e-12,
            "toe at (0, rack)",
        );
        for s in &row.steps {
            assert_near(s.state.left.input.rack, *rack_value, 0.0, "rack held");
            assert_near(
                s.metrics.left.wheel_center.z - model.left().wheel_center().z,
                s.input,
                1e-12,
                "travel",
            );
        }
        if *rack_value == 0.0 {
            for (g, b) in row.steps.iter().zip(&bump.steps) {
                assert_near(
                    g.metrics.left.camber,
                    b.metrics.left.camber,
                    1e-12,
                    "rack 0 row is the bump sweep",
                );
            }
        }
    }
}

/// The kinematic roll centre as a front-view point (vehicle Y, Z), rebuilt from the reported
/// Y and height above the ground line through both contact patches (CONVENTIONS.md).
fn roll_centre_point(step: &hardpoint::kinematics::SweepStep) -> Option<glam::DVec2> {
    let (y, height) = (
        step.metrics.axle.roll_centre_y.ok()?,
        step.metrics.axle.roll_centre_z.ok()?,
    );
    let left = step.metrics.left.contact_patch;
    let right = step.metrics.right.contact_patch;
    let (l, r) = (
        glam::DVec2::new(left.y, left.z),
        glam::DVec2::new(-right.y, right.z),
    );
    // Unit normal of the ground line, pointing up.
    let along = (l - r).normalize();
    let up = glam::DVec2::new(-along.y, along.x);
    let up = if up.y < 0.0 { -up } else { up };
    // The point at Y = y whose distance from the ground line along `up` is `height`.
    let on_ground = r + along * ((y - r.x) / along.x);
    let z = on_ground.y + height / up.y;
    Some(glam::DVec2::new(y, z))
}

#[test]
fn contact_patch_fvic_and_roll_centre_are_collinear_and_the_svic_slope_gives_the_anti_percentage() {
    use hardpoint::kinematics::{Brakes, Drive};
    let mut checked = 0;
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            let Some(axle_design) = design.axle(position) else {
                continue;
            };
            let model = axle(&design, position);
            let context = model.context();
            let toward_other_axle = match position {
                AxlePosition::Front => -1.0,
                AxlePosition::Rear => 1.0,
            };
            for (motion, from, to, step) in [
                (Motion::Bump, -80.0, 80.0, 20.0),
                (Motion::Roll, -3.0, 3.0, 1.0),
            ] {
                for s in &sweep(&model, motion, from, to, step, WC).steps {
                    let what = format!("{name} {} {motion:?} at {}", position.name(), s.input);
                    let rc = roll_centre_point(s);
                    for (metrics, mirror) in [(&s.metrics.left, 1.0), (&s.metrics.right, -1.0)] {
                        let cp = glam::DVec2::new(metrics.contact_patch.y, metrics.contact_patch.z);
                        // Front view: the roll centre on the line from the patch to the FVIC.
                        if let (Ok((y, z)), Some(rc)) = (metrics.fvic, rc) {
                            let ic = glam::DVec2::new(y, z);
                            let to_ic = (ic - cp).normalize();
                            let rc_left_frame = glam::DVec2::new(mirror * rc.x, rc.y);
                            let off_line = to_ic.perp_dot(rc_left_frame - cp);
                            assert!(
                                off_line.abs() < 1e-9,
                                "{what}: roll centre {:.6} mm off the line cp→FVIC",
                                off_line * 1e3
                            );
                            checked += 1;
                        }
                        // Side view: anti % from the slope reaction point → SVIC.
                        let Ok((svic_x, svic_z)) = metrics.svic else {
                            continue;
                        };
                        let slope_pct = |reaction: glam::DVec3, share: f64| {
                            let tan_theta =
                                toward_other_axle * (svic_z - reaction.z) / (svic_x - reaction.x);
                            share * tan_theta * context.wheelbase / context.cg_height
                        };
                        let brake_point = match axle_design.brakes {
                            Brakes::Outboard => Some(metrics.contact_patch),
                            Brakes::Inboard => Some(metrics.wheel_center),
                        };
                        let drive_point = match axle_design.drive {
                            Drive::None => None,
                            Drive::HalfShaft => Some(metrics.wheel_center),
                            Drive::SolidAxle => Some(metrics.contact_patch),
                        };
                        for (label, reported, point, share) in [
                            (
                                "anti-brake",
                                metrics.anti_brake,
                                brake_point,
                                context.brake_share,
                            ),
                            (
                                "anti-drive",
                                metrics.anti_drive,
                                drive_point,
                                context.drive_share,
                            ),
                        ] {
                            let Some(point) = point else { continue };
                            assert_near(
                                reported.expect("anti-geometry defined"),
                                slope_pct(point, share),
                                1e-9,
                                &format!("{what}: {label} vs SVIC slope"),
                            );
                        }
                    }
                }
            }
        }
    }
    assert!(
        checked > 100,
        "only {checked} front-view constructions checked"
    );
}

#[test]
fn contact_patch_travel_rates_equal_central_finite_differences() {
    const CP: TravelReference = TravelReference::ContactPatch;
    let h = 1e-5;
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            if design.axle(position).is_none() {
                continue;
            }
            let model = axle(&design, position);
            let corner = model.left();
            for step in &sweep(&model, Motion::Bump, -60.0, 60.0, 30.0, CP).steps {
                let at = &step.state.left;
                let fd =
                    |f: &dyn Fn(&CornerState) -> f64| central_difference_at(corner, at, h, CP, f);
                let what = format!(
                    "{name} {} at {} m of patch travel",
                    position.name(),
                    step.input
                );
                let m = &step.metrics.left;
                let spin = |s: &CornerState| s.pose.vector(corner.spin_axis());
                let close = |analytic: f64, numeric: f64, label: &str| {
                    assert_rate_matches(analytic, numeric, &format!("{what}: {label}"));
                };
                close(m.camber_gain, fd(&|s| (-spin(s).z).asin()), "camber gain");
                close(
                    m.bump_steer,
                    fd(&|s| spin(s).x.atan2(spin(s).y)),
                    "bump steer",
                );
                // The drive holds the patch: it rises exactly with the input.
                close(
                    1.0,
                    fd(&|s| corner.contact_patch(&s.pose).z),
                    "patch height rate",
                );
                let wc = at.pose.point(corner.wheel_center());
                let v = at.per_travel.velocity_of(wc);
                for k in 0..3 {
                    close(
                        v[k],
                        fd(&|s| s.pose.point(corner.wheel_center())[k]),
                        "wc velocity",
                    );
                }
            }
        }
    }
}

#[test]
fn right_side_overrides_match_an_independently_mirrored_design_in_roll_and_steer() {
    // Design A: the saloon with three right-side points moved. Design B: A seen in a mirror,
    // built by hand: its left corner is A's right corner mirrored, its right overrides are A's
    // left points where they differ. Rolling A by φ is rolling B by −φ; rack s on A is −s on B.
    let (_, saloon) = presets().into_iter().next().expect("saloon");
    let mut a = saloon.clone();
    let front = a.front.as_mut().expect("front");
    for (point, shift) in [
        (PointId::TierodInner, glam::DVec3::new(0.0, 0.0, 0.006)),
        (PointId::UcaOuter, glam::DVec3::new(0.004, -0.003, 0.0)),
        (PointId::LcaRear, glam::DVec3::new(0.0, 0.0, -0.005)),
    ] {
        let mirrored =
            front.hardpoints.get(point).expect("point") * glam::DVec3::new(1.0, -1.0, 1.0);
        front.right_overrides.set(point, mirrored + shift);
    }
    let a_front = a.front.clone().expect("front");
    let mut b = saloon.clone();
    let b_front = b.front.as_mut().expect("front");
    b_front.hardpoints = a_front.right_hardpoints().mirrored();
    b_front.right_overrides = hardpoint::kinematics::Hardpoints::default();
    for (name, _) in a_front.right_overrides.iter() {
        let left = a_front.hardpoints.get(name).expect("point");
        b_front
            .right_overrides
            .set(name, left * glam::DVec3::new(1.0, -1.0, 1.0));
    }
    let (ma, mb) = (axle(&a, AxlePosition::Front), axle(&b, AxlePosition::Front));
    assert!(!ma.is_symmetric() && !mb.is_symmetric());
    for (motion, from, to, step) in [
        (Motion::Roll, -3.0, 3.0, 0.5),
        (Motion::Steer, -30.0, 30.0, 5.0),
        (Motion::Bump, -40.0, 40.0, 10.0),
    ] {
        let (sa, sb) = (
            sweep(&ma, motion, from, to, step, WC),
            sweep(&mb, motion, from, to, step, WC),
        );
        let mirror_input = |x: f64| if motion == Motion::Bump { x } else { -x };
        for x in &sa.steps {
            let y = sb
                .steps
                .iter()
                .find(|y| (y.input - mirror_input(x.input)).abs() < 1e-12)
                .expect("the mirrored input is on the grid");
            let what = format!("{motion:?} at {}", x.input);
            for (u, v) in [
                (&x.metrics.right, &y.metrics.left),
                (&x.metrics.left, &y.metrics.right),
            ] {
                assert_near(u.camber, v.camber, 1e-10, &format!("{what}: camber"));
                assert_near(u.toe, v.toe, 1e-10, &format!("{what}: toe"));
                assert_near(
                    u.camber_gain,
                    v.camber_gain,
                    1e-9,
                    &format!("{what}: camber gain"),
                );
                assert_near(
                    u.wheel_center.distance(v.wheel_center),
                    0.0,
                    1e-10,
                    &format!("{what}: wheel centre (left frame)"),
                );
            }
        }
    }
}
