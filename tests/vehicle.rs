//! The full-vehicle simulation against what can be known without it: the linear handling
//! model in its linear limit, the car at rest, energy, mirror symmetry, the step size, the
//! tables against the linkage, the H1 estimator on a system solved by hand.

use hardpoint::analysis::{Analysis, AnalysisSettings, rigid_handling_model};
use hardpoint::io::parse_design;
use hardpoint::kinematics::{
    AxleModel, AxlePosition, CornerInput, Design, Side, SolveOptions, TravelReference,
};
use hardpoint::tyre::LinearTyre;
use hardpoint::units::G;
use hardpoint::vehicle::corner_table::{self, CornerTable};
use hardpoint::vehicle::dynamics::{RATE, VELOCITY};
use hardpoint::vehicle::hermite::Axis;
use hardpoint::vehicle::model::TyreLaw;
use hardpoint::vehicle::response::{self, h1};
use hardpoint::vehicle::{Manoeuvre, ModelOptions, RunOptions, VehicleModel};

fn preset(name: &str) -> Design {
    parse_design(&std::fs::read_to_string(format!("presets/{name}.toml")).expect("preset"))
        .expect("parses")
}

/// A preset without load sensitivity (the linear tyres have none).
fn no_load_sensitivity(name: &str) -> Design {
    let mut design = preset(name);
    design
        .vehicle
        .handling
        .as_mut()
        .expect("handling")
        .load_sensitivity = 0.0;
    design
}

/// Each axle of `design` changed by `change`.
fn each_axle(
    mut design: Design,
    change: impl Fn(&mut hardpoint::kinematics::AxleDesign),
) -> Design {
    for axle in [design.front.as_mut(), design.rear.as_mut()]
        .into_iter()
        .flatten()
    {
        change(axle);
    }
    design
}

/// Every joint ideal (the rigid linear model's).
fn without_bushings(design: Design) -> Design {
    each_axle(design, |axle| axle.compliance = Default::default())
}

/// A preset as the rigid linear model compares with it on linear tyres: no load sensitivity,
/// every joint ideal.
fn ideal_joints(name: &str) -> Design {
    without_bushings(no_load_sensitivity(name))
}

/// The design as the linear model sees it without load sensitivity, with rigid tyres (the
/// linear model's roll is the body's on its springs) and 5 kg wheels (their own inertia drops
/// out), every joint ideal (the rigid linear model).
fn linear_limit(name: &str) -> Design {
    without_bushings(bushed_linear_limit(name))
}

/// [`linear_limit`] with the design's bushings kept.
fn bushed_linear_limit(name: &str) -> Design {
    each_axle(no_load_sensitivity(name), |axle| {
        let elastics = axle.elastics.as_mut().expect("elastics");
        elastics.tyre_rate = None;
        elastics.unsprung_mass = 5.0;
        elastics.spring_free_length = None;
    })
}

fn linear_model(design: &Design, max_steer: f64) -> VehicleModel {
    VehicleModel::from_design(
        design,
        &ModelOptions {
            linear_tyres: true,
            max_steer,
            ..ModelOptions::default()
        },
    )
    .expect("the model builds")
}

const SPEED: f64 = 70.0 / 3.6;

/// 0.5 ms steps: a 5 kg wheel on a rigid (10 000 N/mm) tyre hops at 225 Hz, and RK4 keeps
/// its step under 2.8 / ω.
fn options() -> RunOptions {
    RunOptions {
        step: 5e-4,
        record_every: 2,
        ..RunOptions::at_speed(SPEED)
    }
}

/// |a − b| within `relative` of |b|, or `absolute`.
fn close(a: f64, b: f64, relative: f64, absolute: f64) -> bool {
    (a - b).abs() <= relative * b.abs() + absolute
}

/// The sprung CG's lateral acceleration the linear model implies at a frequency: its
/// roll-axis point's a₀ plus the CG's own swing as the body rolls, + h' ω² φ (the CG sits h'
/// above the roll axis; φ > 0 moves it to −y, ÿ = −h' φ̈). Complex amplitudes per unit steer.
fn sprung_cg_gain(p: &hardpoint::handling::ResponsePoint, roll_arm: f64) -> (f64, f64) {
    let polar = |g: f64, deg: f64| (g * deg.to_radians().cos(), g * deg.to_radians().sin());
    let w2 = (std::f64::consts::TAU * p.frequency).powi(2);
    let a = polar(p.lateral_acceleration_gain, p.lateral_acceleration_phase);
    let f = polar(p.roll_angle_gain, p.roll_angle_phase);
    let (re, im) = (a.0 + roll_arm * w2 * f.0, a.1 + roll_arm * w2 * f.1);
    ((re * re + im * im).sqrt(), im.atan2(re).to_degrees())
}

/// In its linear limit (linear tyres, no load sensitivity, rigid tyres, 5 kg wheels so the
/// unsprung masses' own inertia drops out, small steer) the simulation is the linear handling
/// model: the ramp's understeer gradient within 2 % (+0.035 deg/g for a near-neutral car: the
/// linkage's roll steer and camber are not quite linear over the 0.05–0.3 g window), its roll
/// gradient within 2 %, the 0.5 Hz yaw-rate gain within 1.5 % and lateral-acceleration gain
/// (at the sprung CG) within 1.5 %, both delays within 2 ms. The Formula Student car's roll is
/// left out of the comparison: its preloaded coil-overs on rising-rate rockers add a geometric
/// stiffness F_spring·∂²ℓ/∂s² that the linear model's k·MR² lacks (7 % stiffer here).
#[test]
fn in_its_linear_limit_the_simulation_is_the_linear_handling_model() {
    let deg_per_g = (1.0f64).to_radians() / G;
    for name in ["saloon", "hatchback", "formula_student"] {
        let design = linear_limit(name);
        let analysis = Analysis::compute(&design, &AnalysisSettings::default());
        let handling = rigid_handling_model(&design, &analysis, SPEED).expect("linear model");
        let linear = handling.report().expect("report");
        let ramp = Manoeuvre::RampSteer {
            start: 0.5,
            rate: 4f64.to_radians(),
            end: 5.5,
        };
        let model = linear_model(&design, ramp.max_steer());
        let run = model.run(&ramp, &options(), None);
        assert!(run.stopped.is_none(), "{name}: {:?}", run.stopped);
        let f = response::ramp_figures(&run.samples, model.steering_ratio, model.wheelbase);
        let understeer = f.understeer_gradient.expect("ramp understeer");
        assert!(
            close(
                understeer,
                linear.understeer_gradient,
                0.02,
                0.035 * deg_per_g
            ),
            "{name}: understeer {understeer} vs {}",
            linear.understeer_gradient
        );
        if name != "formula_student" {
            let roll = f.roll_gradient.expect("ramp roll");
            assert!(
                close(roll, linear.roll_gradient, 0.02, 0.0),
                "{name}: roll {roll} vs {}",
                linear.roll_gradient
            );
        }
        let sine = Manoeuvre::Sine {
            start: 0.5,
            frequency: 0.5,
            cycles: 5.0,
            steer: 10f64.to_radians(),
        };
        let model = linear_model(&design, sine.max_steer());
        let run = model.run(&sine, &options(), None);
        let sim = response::sine_response(&run.samples, &sine).expect("fit");
        let lin = linear.at_half_hz;
        let delay = |phase: f64| -phase / 360.0 / 0.5;
        assert!(
            close(sim.yaw_rate_gain, lin.yaw_rate_gain, 0.015, 0.0),
            "{name}: yaw gain {} vs {}",
            sim.yaw_rate_gain,
            lin.yaw_rate_gain
        );
        assert!(
            (delay(sim.yaw_rate_phase) - delay(lin.yaw_rate_phase)).abs() < 2e-3,
            "{name}: yaw phase {} vs {}",
            sim.yaw_rate_phase,
            lin.yaw_rate_phase
        );
        let (gain, phase) = sprung_cg_gain(&lin, handling.roll_arm);
        assert!(
            close(sim.lateral_acceleration_gain, gain, 0.015, 0.0),
            "{name}: a_y gain {} vs {gain}",
            sim.lateral_acceleration_gain
        );
        assert!(
            (delay(sim.lateral_acceleration_phase) - delay(phase)).abs() < 2e-3,
            "{name}: a_y phase {} vs {phase}",
            sim.lateral_acceleration_phase
        );
    }
}

/// A car at rest (no speed, coasting) stays at its static attitude: the springs' preloads
/// carry the mass distribution at the design position, and tyres at rest give only F_z. Over
/// 2 s the body moves by under 1e-3 mm and 2e-4°, each travel by under 5e-3 mm. (What moves it
/// at all: under toe and camber the contact points sit some 5 µm off their wheel centres'
/// stations, a pitch moment of 0.2 N·m that the mass-distribution rule does not see; it
/// settles the body by 1.5e-6 rad.)
#[test]
fn the_car_at_rest_stays_at_its_static_attitude() {
    let design = preset("saloon");
    let model = linear_model(&design, 0.0);
    let options = RunOptions {
        coast: true,
        settle: 0.0,
        ..RunOptions::at_speed(0.0)
    };
    let run = model.run(&Manoeuvre::Straight { duration: 2.0 }, &options, None);
    assert!(run.stopped.is_none());
    let worst = run.samples.iter().fold([0.0f64; 3], |w, s| {
        let travel = s
            .reading
            .corners
            .iter()
            .map(|c| c.travel.abs())
            .fold(0.0, f64::max);
        [
            w[0].max(s.heave.abs()),
            w[1].max(s.roll.abs().max(s.pitch.abs())),
            w[2].max(travel),
        ]
    });
    assert!(worst[0] < 1e-6, "heave {worst:?}");
    assert!(worst[1] < 2e-4f64.to_radians(), "attitude {worst:?}");
    assert!(worst[2] < 5e-6, "travel {worst:?}");
}

/// With nothing to dissipate (no dampers, no tyre damping, at rest so no slip forces,
/// coasting) a free vibration keeps its energy: heave and roll started at 0.1 m/s and 0.2 rad/s
/// (about 30 J), the total mechanical energy stays within 1e-3 of that over 1.5 s. The
/// equations are Lagrangian in the tabulated linkage; what drift is left is RK4's and the
/// contact point's (the tyre's force acts through the knuckle point at the contact, its
/// deflection along the radial line: they differ at second order in camber rate).
#[test]
fn an_undamped_free_vibration_keeps_its_energy() {
    let design = each_axle(preset("saloon"), |axle| {
        axle.elastics.as_mut().expect("elastics").damper = None;
    });
    let mut model = linear_model(&design, 0.0);
    // Tyres with no horizontal force at all: slip forces dissipate, even faded at rest.
    for corner in &mut model.corners {
        corner.tyre = TyreLaw::Linear(LinearTyre {
            cornering_stiffness: 0.0,
            camber_stiffness: 0.0,
            static_load: 0.0,
        });
    }
    let mut x = model.initial_state(0.0);
    x[VELOCITY + 2] = 0.1;
    x[RATE] = 0.2;
    let e0 = model.energy(&x, 0.0);
    let at_rest = model.energy(&model.initial_state(0.0), 0.0);
    let excitation = e0 - at_rest;
    assert!(excitation > 10.0, "{excitation}");
    let options = RunOptions {
        coast: true,
        settle: 0.0,
        ..RunOptions::at_speed(0.0)
    };
    let run = model.run_from(x, &Manoeuvre::Straight { duration: 1.5 }, &options, None);
    assert!(run.stopped.is_none());
    // The run's last state: integrate the same way and read its energy.
    let mut worst: f64 = 0.0;
    let mut state = x;
    let control = hardpoint::vehicle::SpeedControl {
        target: None,
        proportional: 0.0,
        integral: 0.0,
    };
    for k in 0..1500 {
        let straight = Manoeuvre::Straight { duration: 1.5 };
        state = model
            .step(&straight, &control, k as f64 * 1e-3, 1e-3, &state)
            .0;
        worst = worst.max((model.energy(&state, 0.0) - e0).abs());
    }
    assert!(
        worst < 1e-3 * excitation,
        "drift {worst} J of {excitation} J"
    );
    // And it did vibrate: the body's heave moved by millimetres.
    let span = run
        .samples
        .iter()
        .map(|s| s.heave)
        .fold((f64::MAX, f64::MIN), |(lo, hi), h| (lo.min(h), hi.max(h)));
    assert!(span.1 - span.0 > 5e-3, "{span:?}");
}

/// Steering right is steering left mirrored: lateral acceleration, yaw rate, roll and sideslip
/// change sign, and each wheel reads as its mirror image, to 1e-6 of the response's size (the
/// two corners' tables are built from separate solves, mirrored).
#[test]
fn right_and_left_steer_mirror() {
    let design = preset("hatchback");
    let left = Manoeuvre::RampSteer {
        start: 0.2,
        rate: 20f64.to_radians(),
        end: 2.2,
    };
    let right = Manoeuvre::RampSteer {
        start: 0.2,
        rate: -20f64.to_radians(),
        end: 2.2,
    };
    let model = linear_model(&design, left.max_steer());
    let short = RunOptions {
        settle: 1.0,
        ..RunOptions::at_speed(SPEED)
    };
    let (a, b) = (
        model.run(&left, &short, None),
        model.run(&right, &short, None),
    );
    let scale = a
        .samples
        .iter()
        .map(|s| s.reading.lateral_acceleration.abs())
        .fold(0.0, f64::max);
    assert!(scale > 2.0, "{scale}");
    for (l, r) in a.samples.iter().zip(&b.samples) {
        let same = |x: f64, y: f64, what: &str| {
            assert!(
                (x - y).abs() <= 1e-6 * scale.max(1.0),
                "{what} at {}: {x} vs {y}",
                l.time
            );
        };
        same(
            l.reading.lateral_acceleration,
            -r.reading.lateral_acceleration,
            "a_y",
        );
        same(l.reading.yaw_rate, -r.reading.yaw_rate, "yaw rate");
        same(l.roll, -r.roll, "roll");
        same(l.reading.sideslip, -r.reading.sideslip, "sideslip");
        same(l.pitch, r.pitch, "pitch");
        for (i, j) in [(0, 1), (1, 0), (2, 3), (3, 2)] {
            let (cl, cr) = (&l.reading.corners[i], &r.reading.corners[j]);
            same(cl.travel, cr.travel, "travel");
            same(cl.fz / 1e3, cr.fz / 1e3, "F_z (kN)");
            same(cl.fy / 1e3, -cr.fy / 1e3, "F_y (kN)");
            same(cl.camber_to_road, cr.camber_to_road, "camber");
            same(cl.toe, cr.toe, "toe");
        }
    }
}

/// RK4 at 1 ms is converged: halving the step moves the ramp's gradients by under 1e-4
/// relative (samples taken at the same instants).
#[test]
fn halving_the_step_changes_the_figures_by_under_1e_4() {
    let design = preset("saloon");
    let ramp = Manoeuvre::RampSteer {
        start: 0.5,
        rate: 10f64.to_radians(),
        end: 3.5,
    };
    let model = linear_model(&design, ramp.max_steer());
    let coarse = RunOptions {
        settle: 1.0,
        ..RunOptions::at_speed(SPEED)
    };
    let fine = RunOptions {
        step: 5e-4,
        record_every: 2,
        ..coarse
    };
    let figures = |o: &RunOptions| {
        let run = model.run(&ramp, o, None);
        response::ramp_figures(&run.samples, model.steering_ratio, model.wheelbase)
    };
    let (a, b) = (figures(&coarse), figures(&fine));
    for (x, y) in [
        (
            a.understeer_gradient.unwrap(),
            b.understeer_gradient.unwrap(),
        ),
        (a.roll_gradient.unwrap(), b.roll_gradient.unwrap()),
        (a.max_lateral_acceleration, b.max_lateral_acceleration),
    ] {
        assert!(((x - y) / y).abs() < 1e-4, "{x} vs {y}");
    }
}

/// The tables reproduce the linkage between their nodes: at points off every node the wheel
/// centre is within 1e-3 mm and the spin axis within 1e-4° of the corner solved there directly,
/// on a double wishbone and a MacPherson front, both sides, with the rack moved.
#[test]
fn the_tables_reproduce_the_linkage_between_their_nodes() {
    for name in ["saloon", "hatchback"] {
        let design = preset(name);
        let axle = design.front.as_ref().expect("front");
        let model = AxleModel::from_design(&design, AxlePosition::Front, axle)
            .expect("axle")
            .solving_both_corners();
        let s = Axis {
            start: -0.06,
            step: 0.005,
            count: 25,
        };
        let r = Axis {
            start: -0.012,
            step: 0.004,
            count: 7,
        };
        for side in [Side::Left, Side::Right] {
            let table = CornerTable::build(&model, side, s, r).expect("table");
            let corner = if side == Side::Left {
                model.left()
            } else {
                model.right()
            };
            let options = SolveOptions::default();
            let reference = TravelReference::WheelCentre;
            let z0 = corner.design_reference_height(reference);
            let mut state = corner.solve_design(reference, &options).expect("design");
            for (travel, rack) in [
                (0.0123, 0.0031),
                (-0.0371, -0.0097),
                (0.0447, 0.0109),
                (-0.0021, -0.0058),
            ] {
                // Walk there in small steps, as the table was built.
                let start = state.input;
                for k in 1..=20 {
                    let f = k as f64 / 20.0;
                    let input = CornerInput {
                        travel: start.travel + (travel - start.travel) * f,
                        rack: start.rack
                            + ((if side == Side::Left { rack } else { -rack }) - start.rack) * f,
                    };
                    state = corner
                        .solve_from(&state, input, reference, z0, &options)
                        .expect("solves");
                }
                let mirror = |v: glam::DVec3| glam::DVec3::new(v.x, -v.y, v.z);
                let centre = state.pose.point(corner.wheel_center());
                let spin = state.pose.vector(corner.spin_axis());
                let (centre, spin) = match side {
                    Side::Left => (centre, spin),
                    Side::Right => (mirror(centre), -mirror(spin)),
                };
                let at = table.sample(travel, rack);
                let c = corner_table::vector(&at, corner_table::WHEEL_CENTRE)[0];
                let a = corner_table::vector(&at, corner_table::SPIN_AXIS)[0].normalize();
                assert!(
                    (c - centre).length() < 1e-6,
                    "{name} {side:?} centre off by {} m",
                    (c - centre).length()
                );
                let angle = a.angle_between(spin.normalize());
                assert!(
                    angle < 1e-4f64.to_radians(),
                    "{name} {side:?} spin axis off by {angle} rad"
                );
            }
        }
    }
}

/// The H1 estimator on a system solved by hand: a second-order low-pass (ω_n = 2π·0.8 rad/s,
/// ζ = 0.3) driven by the sweep's chirp (30 s, 0.1 to 1.5 Hz, then its tail), integrated by
/// RK4 at 1 ms; the estimate's gain is within 0.1 % and its phase within 0.1° of
/// H(iω) = ω_n² / (ω_n² − ω² + 2iζω_nω) from 0.2 to 1.4 Hz, resonance included.
#[test]
fn the_h1_estimator_recovers_a_second_order_system() {
    let (wn, zeta) = (std::f64::consts::TAU * 0.8, 0.3);
    let sweep = Manoeuvre::SineSweep {
        start: 0.0,
        from: 0.1,
        to: 1.5,
        sweep: 30.0,
        steer: 1.0,
    };
    let dt = 1e-3;
    let n = (sweep.duration() / dt) as usize;
    let (mut x, mut v) = (0.0, 0.0);
    let mut input = Vec::with_capacity(n);
    let mut output = Vec::with_capacity(n);
    let f = |t: f64, x: f64, v: f64| {
        (
            v,
            wn * wn * (sweep.steering(t).angle - x) - 2.0 * zeta * wn * v,
        )
    };
    for k in 0..n {
        let t = k as f64 * dt;
        input.push(sweep.steering(t).angle);
        output.push(x);
        let (k1x, k1v) = f(t, x, v);
        let (k2x, k2v) = f(t + dt / 2.0, x + dt / 2.0 * k1x, v + dt / 2.0 * k1v);
        let (k3x, k3v) = f(t + dt / 2.0, x + dt / 2.0 * k2x, v + dt / 2.0 * k2v);
        let (k4x, k4v) = f(t + dt, x + dt * k3x, v + dt * k3v);
        x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    let frequencies = [0.2, 0.5, 0.8, 1.1, 1.4];
    let estimate = h1(&input, &output, dt, &frequencies);
    for (f, (gain, phase)) in frequencies.iter().zip(estimate) {
        let w = std::f64::consts::TAU * f;
        let (re, im) = (wn * wn - w * w, 2.0 * zeta * wn * w);
        let exact_gain = wn * wn / (re * re + im * im).sqrt();
        let exact_phase = -im.atan2(re).to_degrees();
        assert!(
            ((gain - exact_gain) / exact_gain).abs() < 1e-3,
            "{f} Hz: gain {gain} vs {exact_gain}"
        );
        assert!(
            (phase - exact_phase).abs() < 0.1,
            "{f} Hz: phase {phase} vs {exact_phase}"
        );
    }
}

/// The sweep's 0.5 Hz point is the sine's: on the saloon in its linear limit, the H1 estimate
/// from a 30 s sweep (0.1–1.5 Hz) gives the yaw-rate gain, roll gain and lateral-acceleration
/// delay that the linear model gives, within 1.5 % and 2 ms (the same tolerances as the sine).
#[test]
fn the_sweeps_half_hertz_point_is_the_linear_models() {
    let design = linear_limit("saloon");
    let analysis = Analysis::compute(&design, &AnalysisSettings::default());
    let handling = rigid_handling_model(&design, &analysis, SPEED).expect("linear model");
    let linear = handling.report().expect("report").at_half_hz;
    let sweep = Manoeuvre::SineSweep {
        start: 0.5,
        from: 0.1,
        to: 1.5,
        sweep: 30.0,
        steer: 10f64.to_radians(),
    };
    let model = linear_model(&design, sweep.max_steer());
    let run = model.run(&sweep, &options(), None);
    let report = hardpoint::vehicle::SimulationReport::of(&model, &sweep, SPEED, &run);
    let sim = report.at_half_hz.expect("0.5 Hz point");
    assert!(
        close(sim.yaw_rate_gain, linear.yaw_rate_gain, 0.015, 0.0),
        "{sim:?} vs {linear:?}"
    );
    assert!(
        close(sim.roll_angle_gain, linear.roll_angle_gain, 0.03, 0.0),
        "{sim:?} vs {linear:?}"
    );
    let (_, phase) = sprung_cg_gain(&linear, handling.roll_arm);
    let delay = |phase: f64| -phase / 360.0 / 0.5;
    assert!(
        (delay(sim.lateral_acceleration_phase) - delay(phase)).abs() < 2e-3,
        "{sim:?} vs {linear:?}"
    );
}

/// Bushings comply the wheels as the K&C rig says: on the saloon (bushed arms and tie rods)
/// in its linear limit, the compliance halves the ramp's understeer gradient, and that change
/// is the compliant linear model's (C = C₀ / (1 + C₀ e − 2 C_γ k)) within 8 %. (Measured: 6 %;
/// the linear model lumps each axle's compliance and takes the rig's roll stiffness, the
/// simulation complies each wheel by its own forces on the car's springs.)
#[test]
fn bushings_comply_the_wheels_as_the_kc_rig_says() {
    let design = bushed_linear_limit("saloon");
    let analysis = Analysis::compute(&design, &AnalysisSettings::default());
    let compliant = hardpoint::analysis::handling_model(&design, &analysis, SPEED)
        .expect("model")
        .report()
        .expect("report");
    let rigid = rigid_handling_model(&design, &analysis, SPEED)
        .expect("model")
        .report()
        .expect("report");
    let ramp = Manoeuvre::RampSteer {
        start: 0.5,
        rate: 4f64.to_radians(),
        end: 5.5,
    };
    let model = linear_model(&design, ramp.max_steer());
    assert!(model.corners.iter().all(|c| c.compliance.is_some()));
    let run = model.run(&ramp, &options(), None);
    let f = response::ramp_figures(&run.samples, model.steering_ratio, model.wheelbase);
    let sim = f.understeer_gradient.expect("understeer");
    let mut unbushed = model.clone();
    for c in &mut unbushed.corners {
        c.compliance = None;
    }
    let run = unbushed.run(&ramp, &options(), None);
    let sim_rigid = response::ramp_figures(&run.samples, model.steering_ratio, model.wheelbase)
        .understeer_gradient
        .expect("understeer");
    assert!(close(sim_rigid, rigid.understeer_gradient, 0.02, 0.0));
    let (effect, expected) = (
        sim - sim_rigid,
        compliant.understeer_gradient - rigid.understeer_gradient,
    );
    assert!(expected < -0.4 * rigid.understeer_gradient, "{expected}");
    assert!(close(effect, expected, 0.08, 0.0), "{effect} vs {expected}");
}

/// The constant-radius test's path-holding driver keeps the car on its circle (the path's
/// radius u/r within 1 % once turned in) while the speed rises, and the understeer it measures
/// on linear tyres is the linear model's within 6 % (a steady-state figure, reached
/// quasi-statically: 0.05 → 0.5 g over 30 s; measured +4 %: on a 40 m circle the front wheels
/// steer 4°, so their forces' cos δ, the Ackermann split and the drive force's share across
/// the car, which the linear model's small angles leave out, count). The saloon as designed, its joints ideal and its
/// tyres without load sensitivity: at 15 km/h a 5 kg wheel's tyre damping, C_α/u, is too stiff
/// for the 0.5 ms step.
#[test]
fn at_constant_radius_the_driver_holds_the_circle_and_measures_the_linear_understeer() {
    let design = ideal_joints("saloon");
    let analysis = Analysis::compute(&design, &AnalysisSettings::default());
    let linear = rigid_handling_model(&design, &analysis, SPEED)
        .expect("linear model")
        .report()
        .expect("report");
    let radius = 40.0;
    let circle = Manoeuvre::ConstantRadius {
        radius,
        from_speed: 15.0 / 3.6,
        to_speed: 50.0 / 3.6,
        duration: 30.0,
    };
    let model = linear_model(&design, circle.max_steer());
    let run = model.run(&circle, &RunOptions::at_speed(15.0 / 3.6), None);
    assert!(run.stopped.is_none(), "{:?}", run.stopped);
    for s in run.samples.iter().filter(|s| s.time > 5.0) {
        let path = s.reading.speed / s.reading.yaw_rate;
        assert!(
            (path / radius - 1.0).abs() < 0.01,
            "radius {path} at {} s",
            s.time
        );
    }
    let last = run.samples.last().expect("samples");
    assert!(
        last.reading.lateral_acceleration / G > 0.45,
        "{}",
        last.reading.lateral_acceleration
    );
    let f = response::ramp_figures(&run.samples, model.steering_ratio, model.wheelbase);
    let understeer = f.understeer_gradient.expect("understeer");
    assert!(
        close(understeer, linear.understeer_gradient, 0.06, 0.0),
        "{understeer} vs {}",
        linear.understeer_gradient
    );
}
