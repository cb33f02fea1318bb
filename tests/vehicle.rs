//! The full-vehicle simulation against what can be known without it: the linear handling
//! model in its linear limit, the car at rest, energy, mirror symmetry, the step size, the
//! tables against the linkage, the H1 estimator on a system solved by hand.

use hardpoint::analysis::{Analysis, AnalysisSettings, rigid_handling_model};
use hardpoint::io::parse_design;
use hardpoint::kinematics::{
    AxleModel, AxlePosition, CornerInput, Design, Side, SolveOptions, TravelReference,
};
use hardpoint::units::G;
use hardpoint::vehicle::corner_table::{self, CornerTable};
use hardpoint::vehicle::dynamics::{ATTITUDE, POSITION, RATE, TRAVEL, TRAVEL_RATE, VELOCITY};
use hardpoint::vehicle::hermite::Axis;
use hardpoint::vehicle::response::{self, h1};
use hardpoint::vehicle::{Manoeuvre, ModelOptions, RunOptions, VehicleModel};

fn preset(name: &str) -> Design {
    parse_design(&std::fs::read_to_string(format!("presets/{name}.toml")).expect("preset"))
        .expect("parses")
}

/// The design as the linear model sees it without load sensitivity (the linear tyres have
/// none) and with rigid tyres (the linear model's roll is the body's on its springs).
fn linear_limit(name: &str) -> Design {
    let mut design = preset(name);
    design.vehicle.handling.as_mut().expect("handling").load_sensitivity = 0.0;
    for axle in [design.front.as_mut(), design.rear.as_mut()].into_iter().flatten() {
        let elastics = axle.elastics.as_mut().expect("elastics");
        elastics.tyre_rate = None;
        elastics.unsprung_mass = 5.0;
        elastics.spring_free_length = None;
        if std::env::var("NOHEAVE").is_ok() { elastics.heave_rate = None; }
        if std::env::var("NOBAR").is_ok() { elastics.arb = None; }
    }
    design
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

/// The linkage model's roll moment exceeds the linear model's m_s h' a_y by the unsprung
/// masses' lateral inertia above their axle's roll centre, Σ m_u (z_wc − z_rc) a_y
/// (docs/definitions.md "Full-vehicle simulation": compare only after that term).
fn unsprung_roll_share(design: &Design, analysis: &Analysis) -> f64 {
    let ride = hardpoint::analysis::ride_report(design, analysis).expect("ride");
    let sprung = design.vehicle.mass.expect("mass").mass;
    let mut extra = 0.0;
    for (axle, ride) in [(design.front.as_ref(), &ride.front), (design.rear.as_ref(), &ride.rear)] {
        let axle = axle.expect("axle");
        let m_u = axle.elastics.expect("elastics").unsprung_mass;
        let z_wc = axle.hardpoints.get(hardpoint::kinematics::PointId::WheelCenter).expect("wc").z;
        extra += 2.0 * m_u * (z_wc - ride.roll_centre_height);
    }
    1.0 + extra / (sprung * ride.roll_arm)
}

#[test]
fn explore_linear_limit() {
    for name in ["saloon", "hatchback", "formula_student"] {
        let design = linear_limit(name);
        let analysis = Analysis::compute(&design, &AnalysisSettings::default());
        let linear = rigid_handling_model(&design, &analysis, SPEED)
            .expect("linear model")
            .report()
            .expect("report");
        let ramp = Manoeuvre::RampSteer {
            start: 0.5,
            rate: 4f64.to_radians(),
            end: 5.5,
        };
        let model = linear_model(&design, ramp.max_steer());
        let run = model.run(&ramp, &options(), None);
        assert!(run.stopped.is_none(), "{:?}", run.stopped);
        let f = response::ramp_figures(&run.samples, model.steering_ratio, model.wheelbase);
        let share = unsprung_roll_share(&design, &analysis);
        let hm = rigid_handling_model(&design, &analysis, SPEED).unwrap();
        let ksim = hm.sprung_mass * hm.roll_arm * (1.0 / f.roll_gradient.unwrap() + G);
        println!("K lin {} sim {} arm {}", hm.roll_stiffness, ksim, hm.roll_arm);
        println!(
            "{name}: US {:.5} vs {:.5}; roll {:.5} vs {:.5} (x share {share:.4} = {:.5})",
            f.understeer_gradient.unwrap(),
            linear.understeer_gradient,
            f.roll_gradient.unwrap(),
            linear.roll_gradient,
            linear.roll_gradient * share
        );
        let sine = Manoeuvre::Sine {
            start: 0.5,
            frequency: 0.5,
            cycles: 5.0,
            steer: 10f64.to_radians(),
        };
        let model = linear_model(&design, sine.max_steer());
        let run = model.run(&sine, &options(), None);
        let r = response::sine_response(&run.samples, &sine).unwrap();
        println!("  sim {r:?}\n  lin {:?}", linear.at_half_hz);
    }
}
