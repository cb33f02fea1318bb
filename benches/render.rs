//! Offscreen rendering of the full default car (both axles) at 1280x800 with readback, on
//! whatever adapter wgpu finds (Mesa's software rasteriser on the development machine), and
//! the CPU cost of building the scene.

use criterion::{Criterion, criterion_group, criterion_main};
use hardpoint::kinematics::{AxlePosition, Motion};
use hardpoint::render::{Camera, Offscreen, PosedAxle, Scene, SceneOptions, StandardView};
use std::hint::black_box;

fn render(c: &mut Criterion) {
    let design = hardpoint::io::presets::default_design().expect("default design");
    let both = [AxlePosition::Front, AxlePosition::Rear];
    let solved = hardpoint::analysis::pose_axles(&design, &both, Motion::Bump, 0.0).expect("poses");
    let posed = PosedAxle::kinematic(&solved);
    let options = SceneOptions::default();
    c.bench_function("scene_build/full_car", |b| {
        b.iter(|| Scene::build(black_box(&posed), &options))
    });
    let scene = Scene::build(&posed, &options);
    let camera = Camera::standard(StandardView::Iso, scene.min, scene.max, 1.6);
    let empty = Scene::default();
    for samples in [4, 1] {
        let Ok(mut target) = Offscreen::with_samples(1280, 800, samples) else {
            eprintln!("no graphics adapter: render benchmark skipped");
            return;
        };
        c.bench_function(&format!("render_readback/1280x800_empty_{samples}x"), |b| {
            b.iter(|| target.render(black_box(&empty), &camera).expect("renders"))
        });
        c.bench_function(
            &format!("render_readback/1280x800_full_car_{samples}x"),
            |b| b.iter(|| target.render(black_box(&scene), &camera).expect("renders")),
        );
    }
}

criterion_group!(benches, render);
criterion_main!(benches);
