//! Race-car actuation and the half shaft (CONVENTIONS.md "optional points"): the rocker and its
//! pushrod, the anti-roll bar on drop links (U and T), the heave spring, the CV joints. By-hand
//! cases, identities, and every new rate against a finite difference of the positions it is
//! the rate of.

mod common;

use common::{assert_near, axle, presets, sweep};
use glam::DVec3;
use hardpoint::analysis::{Analysis, AnalysisSettings, ride_inputs};
use hardpoint::io::parse_design;
use hardpoint::kinematics::{
    AxlePosition, Design, LowerMount, Motion, PointId, Sweep, SweepStep, TravelReference,
};
use hardpoint::ride::ride_report;

const WC: TravelReference = TravelReference::WheelCentre;

fn formula_student() -> Design {
    presets()
        .into_iter()
        .find(|(name, _)| name.contains("formula"))
        .expect("the Formula Student preset")
        .1
}

fn fs_text() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/presets/formula_student.toml"
    ))
    .expect("preset text")
}

/// The ride model's inputs from a design's analysis, and its report.
struct Ride {
    mass: hardpoint::ride::MassData,
    elastics: Vec<hardpoint::ride::AxleElastics>,
    geometry: Vec<hardpoint::ride::AxleGeometry>,
    report: hardpoint::ride::RideReport,
}

fn ride_of(design: &Design) -> Ride {
    let analysis = Analysis::compute(design, &AnalysisSettings::default());
    let (mass, elastics, geometry) = ride_inputs(design, &analysis).expect("ride inputs");
    let report = ride_report(
        &mass,
        [&elastics[0], &elastics[1]],
        [&geometry[0], &geometry[1]],
    )
    .expect("ride");
    Ride {
        mass,
        elastics: elastics.to_vec(),
        geometry: geometry.to_vec(),
        report,
    }
}

/// Central differences of `f` over a sweep's interior steps, beside the rate at each.
fn central_differences(
    sweep: &Sweep,
    value: impl Fn(&SweepStep) -> f64,
    rate: impl Fn(&SweepStep) -> f64,
) -> Vec<(f64, f64)> {
    sweep
        .steps
        .windows(3)
        .map(|w| {
            let h = w[2].input - w[0].input;
            ((value(&w[2]) - value(&w[0])) / h, rate(&w[1]))
        })
        .collect()
}

#[track_caller]
fn assert_rates(pairs: &[(f64, f64)], relative: f64, what: &str) {
    assert!(pairs.len() > 10, "{what}: too few steps");
    let scale = pairs.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    for (fd, rate) in pairs {
        assert_near(*fd, *rate, relative * scale, what);
    }
}

#[test]
fn a_rocker_with_equal_arms_at_right_angles_gives_the_spring_the_pushrods_ratio() {
    // Rocker about X through P, arms of r = 60 mm at 90°; the pushrod along the first arm's
    // path, the spring along the second's: both ends move r·θ̇ along their rods, so the
    // spring's motion ratio is the pushrod's, m_p = 1 / (pushrod force ratio).
    let mut design = formula_student();
    let front = design.front.as_mut().unwrap();
    let points = &mut front.hardpoints;
    let pivot = DVec3::new(0.03, 0.15, 0.49);
    let r = 0.06;
    let (a, b) = (
        DVec3::new(0.0, 0.6, 0.8) * r,
        DVec3::new(0.0, -0.8, 0.6) * r,
    );
    let along_path = |arm: DVec3| DVec3::X.cross(arm).normalize();
    points.set(PointId::RockerPivot, pivot);
    points.set(PointId::RockerAxis, pivot + DVec3::X * 0.1);
    points.set(PointId::PushrodInner, pivot + a);
    points.set(PointId::PushrodOuter, pivot + a - along_path(a) * 0.45);
    points.set(PointId::SpringLower, pivot + b);
    points.set(PointId::SpringUpper, pivot + b + along_path(b) * 0.2);
    points.set(PointId::DamperLower, pivot + b);
    points.set(PointId::DamperUpper, pivot + b + along_path(b) * 0.2);
    let model = axle(&design, AxlePosition::Front);
    let bump = sweep(&model, Motion::Bump, -10.0, 10.0, 1.0, WC);
    let at = bump.design_step().unwrap().metrics.left;
    let spring = at.spring_motion_ratio.unwrap();
    let pushrod = 1.0 / at.actuation.pushrod_force_ratio.unwrap();
    assert_near(spring, pushrod, 1e-12, "spring MR = pushrod MR");
    let rocker = at.actuation.rocker.unwrap();
    assert_near(spring, rocker.rate * r, 1e-12, "spring MR = r θ̇");
    assert!(spring > 0.3, "a real ratio: {spring}");
}

#[test]
fn every_new_rate_is_the_derivative_of_its_position() {
    let design = formula_student();
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let model = axle(&design, position);
        let bump = sweep(&model, Motion::Bump, -25.0, 25.0, 0.25, WC);
        let left = |s: &SweepStep| s.metrics.left.actuation;
        assert_rates(
            &central_differences(
                &bump,
                |s| left(s).rocker.unwrap().angle,
                |s| left(s).rocker.unwrap().rate,
            ),
            1e-4,
            "rocker rate",
        );
        assert_rates(
            &central_differences(
                &bump,
                |s| left(s).bar.unwrap().angle,
                |s| left(s).bar.unwrap().rate,
            ),
            1e-4,
            "bar lever rate",
        );
        // The spring on the rocker: its shortening per travel.
        let corner = model.left();
        let spring_length = |s: &SweepStep| {
            let posed = corner.posed(&s.state.left);
            let (upper, lower) = posed.spring.unwrap();
            (upper - lower).length()
        };
        assert_rates(
            &central_differences(
                &bump,
                |s| -spring_length(s),
                |s| s.metrics.left.spring_motion_ratio.unwrap(),
            ),
            1e-4,
            "spring MR through the rocker",
        );
        // The pushrod: its outer end's travel along the rod (the rod rigid, so 1 / force ratio).
        let pairs: Vec<(f64, f64)> = bump
            .steps
            .windows(3)
            .map(|w| {
                let posed = |s: &SweepStep| corner.posed(&s.state.left).pushrod.unwrap();
                let (outer_now, inner_now) = posed(&w[1]);
                let along = (inner_now - outer_now).normalize();
                let moved = posed(&w[2]).0 - posed(&w[0]).0;
                let fd = along.dot(moved) / (w[2].input - w[0].input);
                (fd, 1.0 / left(&w[1]).pushrod_force_ratio.unwrap())
            })
            .collect();
        assert_rates(&pairs, 1e-4, "pushrod travel");
        // The rod keeps its length and the lever points keep theirs to the pivot axis.
        for s in &bump.steps {
            let posed = corner.posed(&s.state.left);
            let (outer, inner) = posed.pushrod.unwrap();
            let rocker = corner.rocker().unwrap();
            assert_near(
                (outer - inner).length(),
                rocker.rod_length,
                1e-12,
                "pushrod length",
            );
        }
    }
    // The heave spring (front): shortening of the distance between the two rockers' ends.
    let model = axle(&design, AxlePosition::Front);
    let bump = sweep(&model, Motion::Bump, -25.0, 25.0, 0.25, WC);
    assert_rates(
        &central_differences(
            &bump,
            |s| -heave_length(s),
            |s| s.metrics.axle.heave_motion_ratio.unwrap(),
        ),
        1e-4,
        "heave spring MR",
    );
}

/// The heave spring's length at a step: between the left rocker's end and the right's (the
/// right corner is solved in the left frame: mirror it back).
fn heave_length(s: &SweepStep) -> f64 {
    let (left, _) = s.metrics.left.actuation.heave_end.unwrap();
    let (right, _) = s.metrics.right.actuation.heave_end.unwrap();
    (left - DVec3::new(right.x, -right.y, right.z)).length()
}

#[test]
fn the_heave_spring_works_in_heave_only_and_a_t_bar_in_roll_only() {
    let design = formula_student();
    let front = axle(&design, AxlePosition::Front);
    // Roll: the heave spring's length is even in the roll angle (first derivative zero),
    // while in bump it shortens by MR per mm of each wheel.
    let roll = sweep(&front, Motion::Roll, -2.0, 2.0, 0.5, WC);
    let design_length = heave_length(roll.design_step().unwrap());
    let first = &roll.steps[0];
    let last = roll.steps.last().unwrap();
    let odd = (heave_length(last) - heave_length(first)) / 2.0;
    let half_track = front.static_track() / 2.0;
    let mr = roll
        .design_step()
        .unwrap()
        .metrics
        .axle
        .heave_motion_ratio
        .unwrap();
    let if_it_acted = mr * half_track * 2f64.to_radians();
    assert!(
        odd.abs() < 1e-9 * if_it_acted,
        "odd part {odd} vs {if_it_acted} (design length {design_length})"
    );
    // A T-bar (rear) and a U-bar (front) twist nothing in heave, exactly (symmetric axle).
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let model = axle(&design, position);
        let bump = sweep(&model, Motion::Bump, -25.0, 25.0, 5.0, WC);
        for s in &bump.steps {
            assert!(s.metrics.axle.bar_twist.unwrap().abs() < 1e-12);
        }
    }
}

#[test]
fn the_bars_roll_rate_is_their_rate_times_the_square_of_the_twist_per_roll() {
    // K_φ,bar = K_θ (dtwist/dφ)²: the ride model's bar roll rate against a finite difference
    // of the kinematic twist in a roll sweep, for the front U-bar and the rear T-bar.
    let design = formula_student();
    let ride = ride_of(&design).report;
    for (position, rate) in [
        (AxlePosition::Front, ride.front.roll_rate_arb),
        (AxlePosition::Rear, ride.rear.roll_rate_arb),
    ] {
        let model = axle(&design, position);
        let roll = sweep(&model, Motion::Roll, -0.02, 0.02, 0.01, WC);
        let twist = |s: &SweepStep| s.metrics.axle.bar_twist.unwrap();
        let n = roll.steps.len();
        let per_roll = (twist(&roll.steps[n - 1]) - twist(&roll.steps[0]))
            / (roll.steps[n - 1].input - roll.steps[0].input);
        let bar = design
            .axle(position)
            .unwrap()
            .elastics
            .unwrap()
            .arb
            .unwrap();
        // K_θ = G π (D⁴ − d⁴) / 32 ℓ, by hand.
        let torsional = common::torsional_rate(&bar.bar);
        assert_near(
            rate,
            torsional * per_roll * per_roll,
            1e-4 * rate,
            "bar roll rate",
        );
    }
    // The heave spring adds to the front ride rate, nothing to the roll rates.
    let heave = design
        .front
        .as_ref()
        .unwrap()
        .elastics
        .unwrap()
        .heave_rate
        .unwrap();
    let mr = geometry_heave_ratio(&design);
    assert_near(
        ride.front.heave_wheel_rate,
        heave * mr * mr / 2.0,
        1e-6 * ride.front.heave_wheel_rate,
        "heave spring at the wheel",
    );
    let mut without = design.clone();
    without
        .front
        .as_mut()
        .unwrap()
        .elastics
        .as_mut()
        .unwrap()
        .heave_rate = None;
    let plain = ride_of(&without).report;
    assert_eq!(plain.front.roll_rate_springs, ride.front.roll_rate_springs);
    assert_eq!(plain.front.roll_rate_arb, ride.front.roll_rate_arb);
    assert_eq!(plain.front.heave_wheel_rate, 0.0);
    assert!(ride.front.ride_rate > plain.front.ride_rate);
}

/// The front heave spring's motion ratio by a finite difference of its length in bump.
fn geometry_heave_ratio(design: &Design) -> f64 {
    let model = axle(design, AxlePosition::Front);
    let bump = sweep(&model, Motion::Bump, -0.1, 0.1, 0.1, WC);
    let n = bump.steps.len();
    -(heave_length(&bump.steps[n - 1]) - heave_length(&bump.steps[0]))
        / (bump.steps[n - 1].input - bump.steps[0].input)
}

#[test]
fn the_half_shaft_reads_its_angles_and_plunge_from_the_points() {
    let design = formula_student();
    let rear = design.rear.as_ref().unwrap();
    let inner = rear.hardpoints.get(PointId::CvInner).unwrap();
    let model = axle(&design, AxlePosition::Rear);
    let bump = sweep(&model, Motion::Bump, -25.0, 25.0, 5.0, WC);
    let design_wc = rear.hardpoints.get(PointId::WheelCenter).unwrap();
    for s in &bump.steps {
        let m = &s.metrics.left;
        let shaft = m.actuation.shaft.unwrap();
        // cv_outer defaults to the wheel centre.
        let now = m.wheel_center - inner;
        assert_near(
            shaft.plunge,
            now.length() - (design_wc - inner).length(),
            1e-12,
            "plunge",
        );
        assert_near(
            shaft.inner,
            now.angle_between(DVec3::Y),
            1e-12,
            "inner CV angle",
        );
    }
    // At design the outer angle is the shaft's to the spin axis built from camber and toe.
    let at = bump.design_step().unwrap().metrics.left;
    let (toe, camber) = (rear.wheel.static_toe, rear.wheel.static_camber);
    let spin = DVec3::new(
        toe.sin() * camber.cos(),
        toe.cos() * camber.cos(),
        -camber.sin(),
    );
    assert_near(
        at.actuation.shaft.unwrap().outer,
        (design_wc - inner).angle_between(spin),
        1e-12,
        "outer CV angle",
    );
}

#[test]
fn columns_of_mechanisms_a_design_lacks_are_left_out() {
    let fs = formula_student();
    let saloon = presets()
        .into_iter()
        .find(|(name, _)| name.contains("saloon"))
        .unwrap()
        .1;
    let header = |design: &Design, position| {
        let model = axle(design, position);
        let s = sweep(&model, Motion::Bump, -10.0, 10.0, 5.0, WC);
        let csv = hardpoint::io::write_sweep_csv(&s, model.static_track());
        csv.lines().next().unwrap().to_owned()
    };
    let front = header(&fs, AxlePosition::Front);
    for column in [
        "rocker_angle_deg",
        "pushrod_force_ratio",
        "arb_motion_ratio",
        "heave_motion_ratio",
    ] {
        assert!(front.split(',').any(|c| c == column), "{column} in {front}");
    }
    assert!(
        !front.contains("cv_inner_angle_deg"),
        "the front is not driven"
    );
    let rear = header(&fs, AxlePosition::Rear);
    assert!(rear.contains("cv_outer_angle_deg") && rear.contains("shaft_plunge_mm"));
    assert!(!rear.contains("heave_motion_ratio"));
    let plain = header(&saloon, AxlePosition::Front);
    for absent in ["rocker", "pushrod", "arb_", "cv_", "shaft", "heave"] {
        assert!(!plain.contains(absent), "{absent} in {plain}");
    }
    assert!(plain.contains("spring_motion_ratio"));
}

#[test]
fn bad_actuation_data_names_the_key_and_its_line() {
    let text = fs_text();
    let line_of =
        |needle: &str, text: &str| text.lines().position(|l| l.starts_with(needle)).unwrap() + 1;
    // A rocker axis of zero length.
    let zero_axis = text.replace(
        "rocker_axis = [130, 148.7, 487.3]",
        "rocker_axis = [30, 148.7, 487.3]",
    );
    let err = parse_design(&zero_axis).unwrap_err().to_string();
    assert!(
        err.contains("rocker_axis") && err.contains("has no length"),
        "{err}"
    );
    assert!(
        err.contains(&format!("line {}", line_of("rocker_pivot", &zero_axis))),
        "{err}"
    );
    // A pushrod on a part the topology lacks: a MacPherson has no upper arm.
    let hatchback = presets()
        .into_iter()
        .find(|(name, _)| name.contains("hatch"))
        .unwrap()
        .0;
    let hatch_text = std::fs::read_to_string(format!(
        "{}/presets/{hatchback}.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let on_uca = hatch_text.replacen(
        "topology = \"macpherson\"",
        "topology = \"macpherson\"\npushrod_on = \"uca\"",
        1,
    );
    let on_uca = on_uca.replacen(
        "[front.hardpoints]",
        "[front.hardpoints]\npushrod_outer = [0, 500, 200]\npushrod_inner = [0, 300, 500]\nrocker_pivot = [0, 250, 480]\nrocker_axis = [100, 250, 480]",
        1,
    );
    let err = parse_design(&on_uca).unwrap_err();
    let shown = err.to_string();
    assert!(shown.contains("front.pushrod_on"), "{shown}");
    assert!(shown.contains("upper arm"), "{shown}");
    assert_eq!(err.line, line_of("pushrod_on", &on_uca), "{shown}");
    // Half a rocker; an unknown bar type; a given lever arm beside the bar's points.
    let half = text.replace("rocker_axis = [130, 148.7, 487.3]\n", "");
    let err = parse_design(&half).unwrap_err().to_string();
    assert!(
        err.contains("`rocker_axis`") && err.contains("the rocker needs"),
        "{err}"
    );
    let bad_type = text.replace("arb_type = \"u\"", "arb_type = \"x\"");
    let err = parse_design(&bad_type).unwrap_err().to_string();
    assert!(err.contains("front.arb_type"), "{err}");
    let both = text.replacen(
        "active_length_mm = 350",
        "active_length_mm = 350\nlever_arm_mm = 70",
        1,
    );
    let err = parse_design(&both).unwrap_err().to_string();
    assert!(
        err.contains("front.arb.lever_arm_mm") && err.contains("remove"),
        "{err}"
    );
    let on_nothing = text.replace("arb_link_on = \"rocker\"", "arb_link_on = \"link3\"");
    let err = parse_design(&on_nothing).unwrap_err().to_string();
    assert!(err.contains("front.arb_link_on"), "{err}");
}

#[test]
fn the_formula_student_design_reads_back_and_keeps_its_mounts() {
    let design = formula_student();
    let front = design.front.as_ref().unwrap();
    assert_eq!(front.spring_lower_on, LowerMount::Rocker);
    assert_eq!(front.actuation.arb_link_on, LowerMount::Rocker);
    let rear = design.rear.as_ref().unwrap();
    assert_eq!(rear.actuation.pushrod_on, LowerMount::Uca);
    assert_eq!(rear.actuation.bar_kind, hardpoint::kinematics::BarKind::T);
    let text = hardpoint::io::write_design(&design);
    assert_eq!(parse_design(&text).expect("reads back"), design);
}

/// The Formula Student design with a torsion bar of `rate` N·m/deg on the front rocker axis
/// instead of the coil-over's spring (the damper keeps its points).
fn fs_torsion_bar_text(rate: f64) -> String {
    fs_text()
        .replacen("spring_lower = [30, 130, 545]\n", "", 1)
        .replacen("spring_upper = [30, 40, 420]\n", "", 1)
        .replacen(
            "[front.spring]\nrate_n_per_mm = 35",
            &format!("[front.spring]\ntorsion_bar_nm_per_deg = {rate}"),
            1,
        )
}

#[test]
fn a_torsion_bar_on_the_rocker_axis_gives_the_wheel_its_rate_times_the_twist_squared() {
    // Virtual work: the bar twists with the rocker, θ(z), so the wheel rate is K_θ (dθ/dz)².
    // dθ/dz here is a central difference of the rocker's angle (positions, not the rate the
    // ride model reads).
    let rate_nm_per_deg = 1.5;
    let design = parse_design(&fs_torsion_bar_text(rate_nm_per_deg)).expect("parses");
    let ride = ride_of(&design).report;
    let model = axle(&design, AxlePosition::Front);
    let bump = sweep(&model, Motion::Bump, -0.1, 0.1, 0.1, WC);
    let angle = |s: &SweepStep| s.metrics.left.actuation.rocker.unwrap().angle;
    let n = bump.steps.len();
    let per_travel = (angle(&bump.steps[n - 1]) - angle(&bump.steps[0]))
        / (bump.steps[n - 1].input - bump.steps[0].input);
    let k_theta = rate_nm_per_deg.to_degrees(); // N·m/rad
    assert_near(
        ride.front.wheel_rate,
        k_theta * per_travel * per_travel,
        1e-5 * ride.front.wheel_rate,
        "torsion-bar wheel rate",
    );
    // The same roll rate as a coil of that wheel rate: K_w t²/2 (springs only).
    let track = model.static_track();
    assert_near(
        ride.front.roll_rate_springs,
        ride.front.wheel_rate * track * track / 2.0,
        1e-9 * ride.front.roll_rate_springs,
        "torsion-bar roll rate",
    );
    // It is drawn along the rocker axis, and the file says it back.
    let posed = model.left().posed(&bump.steps[1].state.left);
    let (from, to) = posed.torsion_bar.expect("drawn");
    let rocker = design.front.as_ref().unwrap();
    assert_eq!(from, rocker.hardpoints.get(PointId::RockerPivot).unwrap());
    assert_eq!(to, rocker.hardpoints.get(PointId::RockerAxis).unwrap());
    let again = parse_design(&hardpoint::io::write_design(&design)).expect("reads back");
    assert_eq!(again, design);
}

#[test]
fn a_torsion_bar_without_a_rocker_or_beside_coil_points_is_an_error_at_its_key() {
    let line_of =
        |needle: &str, text: &str| text.lines().position(|l| l.starts_with(needle)).unwrap() + 1;
    // Beside the coil's points.
    let text = fs_text().replacen(
        "[front.spring]\nrate_n_per_mm = 35",
        "[front.spring]\ntorsion_bar_nm_per_deg = 1.5",
        1,
    );
    let err = parse_design(&text).unwrap_err();
    assert_eq!(
        err.key.as_deref(),
        Some("front.spring.torsion_bar_nm_per_deg")
    );
    assert_eq!(err.line, line_of("torsion_bar_nm_per_deg", &text));
    assert!(err.to_string().contains("spring_lower"), "{err}");
    // No rocker: the saloon's wishbones carry their coil.
    let saloon =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/presets/saloon.toml"))
            .unwrap();
    let start = saloon.find("[front.spring]").expect("spring table");
    let end = start + saloon[start..].find("\n\n").expect("table end");
    let text = format!(
        "{}[front.spring]\ntorsion_bar_nm_per_deg = 2{}",
        &saloon[..start],
        &saloon[end..]
    );
    let err = parse_design(&text).unwrap_err();
    assert_eq!(
        err.key.as_deref(),
        Some("front.spring.torsion_bar_nm_per_deg")
    );
    assert!(err.to_string().contains("no rocker"), "{err}");
}

#[test]
fn the_olley_preset_sizes_a_torsion_bar_as_a_torsion_bar() {
    use hardpoint::io::ride_preset::{RIDE_PRESETS, parse_ride_preset};
    use hardpoint::ride::{SpringRate, apply_preset};
    let design = parse_design(&fs_torsion_bar_text(1.5)).expect("parses");
    let Ride {
        mass,
        elastics,
        geometry,
        ..
    } = ride_of(&design);
    let (_, text) = RIDE_PRESETS
        .iter()
        .find(|(name, _)| name.contains("formula"))
        .expect("preset");
    let preset = parse_ride_preset(text).expect("preset");
    let setup = apply_preset(
        &mass,
        [&elastics[0], &elastics[1]],
        [&geometry[0], &geometry[1]],
        &preset,
    )
    .expect("sized");
    assert!(
        matches!(setup.elastics[0].spring, SpringRate::TorsionBar(_)),
        "front: {:?}",
        setup.elastics[0].spring
    );
    assert!(matches!(setup.elastics[1].spring, SpringRate::AtSpring(_)));
    // The bar it chose gives the frequency it was chosen for.
    let report = ride_report(
        &mass,
        [&setup.elastics[0], &setup.elastics[1]],
        [&geometry[0], &geometry[1]],
    )
    .expect("report");
    let (lo, hi) = preset.front_frequency;
    assert_near(
        report.front.ride_frequency,
        0.5 * (lo + hi),
        1e-9,
        "front frequency",
    );
}
