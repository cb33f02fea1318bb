//! The full-vehicle simulation (release): the ISO 4138 ramp steer (13 s at 1 ms, the model's
//! tables built inside the timing) on linear and on PAC2002 tyres, and a 30 s sine sweep on
//! PAC2002 tyres, the saloon at 70 km/h. `cargo test --all-targets` runs each once, short.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use hardpoint::io::presets::preset;
use hardpoint::io::simulation::read_tyre;
use hardpoint::vehicle::{Manoeuvre, ModelOptions, RunOptions, VehicleModel};

fn benchmarking() -> bool {
    std::env::args().any(|a| a == "--bench")
}

fn simulation(c: &mut Criterion) {
    let design = preset("saloon").expect("preset").expect("parses");
    let tyre = read_tyre(std::path::Path::new("presets/tyres/Sedan_Pac02Tire.tir")).expect("tyre");
    let scale = if benchmarking() { 1.0 } else { 0.05 };
    let ramp = Manoeuvre::RampSteer {
        start: 4.0 * scale,
        rate: 10f64.to_radians(),
        end: 13.0 * scale,
    };
    let sweep = Manoeuvre::SineSweep {
        start: 1.0 * scale,
        from: 0.1,
        to: 1.5,
        sweep: 30.0 * scale,
        steer: 20f64.to_radians(),
    };
    let mut group = c.benchmark_group("vehicle");
    group.sample_size(10);
    let options = RunOptions {
        settle: 0.0,
        ..RunOptions::at_speed(70.0 / 3.6)
    };
    for (name, manoeuvre, linear) in [
        ("ramp_steer_13s/linear_tyres", ramp, true),
        ("ramp_steer_13s/pac2002", ramp, false),
        ("sine_sweep_30s/pac2002", sweep, false),
    ] {
        let model_options = ModelOptions {
            linear_tyres: linear,
            tyres: (!linear).then(|| tyre.clone()),
            max_steer: manoeuvre.max_steer(),
            ..ModelOptions::default()
        };
        group.bench_function(name, |b| {
            b.iter(|| {
                let model =
                    VehicleModel::from_design(black_box(&design), &model_options).expect("model");
                let start = model.initial_state(70.0 / 3.6);
                model.run_from(start, &manoeuvre, &options, None)
            })
        });
    }
    let model = VehicleModel::from_design(
        &design,
        &ModelOptions {
            linear_tyres: true,
            max_steer: ramp.max_steer(),
            ..ModelOptions::default()
        },
    )
    .expect("model");
    let x = model.initial_state(70.0 / 3.6);
    let control = hardpoint::vehicle::SpeedControl::holding(70.0 / 3.6);
    group.bench_function("derivative/linear_tyres", |b| {
        b.iter(|| model.derivative(black_box(&x), &Default::default(), &control))
    });
    group.bench_function("tables/saloon", |b| {
        b.iter(|| {
            VehicleModel::from_design(
                black_box(&design),
                &ModelOptions {
                    linear_tyres: true,
                    max_steer: ramp.max_steer(),
                    ..ModelOptions::default()
                },
            )
        })
    });
    group.finish();
}

criterion_group!(benches, simulation);
criterion_main!(benches);
