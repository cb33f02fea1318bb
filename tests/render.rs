//! The renderer: shader validation (no GPU needed) and image snapshots rendered headless on
//! Mesa's software rasteriser.
//!
//! Snapshot threshold: a pixel differs when any channel differs by more than
//! `CHANNEL_TOLERANCE` (of 255); a snapshot fails when more than `MAX_DIFFERING` of its pixels
//! differ. Software rendering is deterministic run to run, so the tolerance only absorbs
//! rasteriser rounding between Mesa builds; a moved hardpoint or a lost object changes far more
//! pixels (see `the_comparison_catches_a_moved_point_and_a_lost_object`).
//! `UPDATE_SNAPSHOTS=1 cargo test --test render` rewrites the goldens (`UPDATE_SNAPSHOTS=0`
//! compares, as egui_kittest reads it); a failure leaves
//! `NAME.new.png` and `NAME.diff.png` beside the golden.

mod common;

use hardpoint::kinematics::PointId;
use std::path::PathBuf;

use hardpoint::io::png_image::{decode_png, encode_png};
use hardpoint::kinematics::{AxlePosition, Design, Motion};
use hardpoint::render::{
    Camera, Construction, Offscreen, PosedAxle, Scene, SceneOptions, StandardView,
};

const CHANNEL_TOLERANCE: u8 = 24;
const MAX_DIFFERING: f64 = 0.0001;
const WIDTH: u32 = 640;
const HEIGHT: u32 = 400;

#[test]
fn shaders_parse_and_validate_with_naga() {
    for (name, source) in [
        ("mesh.wgsl", hardpoint::render::gpu::MESH_SHADER),
        ("line.wgsl", hardpoint::render::gpu::LINE_SHADER),
    ] {
        let module = naga::front::wgsl::parse_str(source)
            .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::empty(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: {e:?}"));
        for entry in ["vs_main", "fs_main"] {
            assert!(
                module.entry_points.iter().any(|e| e.name == entry),
                "{name} lacks {entry}"
            );
        }
    }
}

fn preset(name: &str) -> Design {
    hardpoint::io::presets::preset(name)
        .expect("exists")
        .expect("parses")
}

/// Renders axles of a design posed by `motion`/`value` (rack only on the front axle).
fn render(
    design: &Design,
    axles: &[AxlePosition],
    motion: Motion,
    value: f64,
    view: StandardView,
    options: SceneOptions,
) -> Vec<u8> {
    let solved = hardpoint::analysis::pose_axles(design, axles, motion, value).expect("poses");
    let posed = PosedAxle::kinematic(&solved);
    let scene = Scene::build(&posed, &options);
    let camera = Camera::standard(view, scene.min, scene.max, WIDTH as f32 / HEIGHT as f32);
    let mut target =
        Offscreen::new(WIDTH, HEIGHT).expect("a software adapter (install mesa-vulkan-drivers)");
    target.render(&scene, &camera).expect("renders").pixels
}

/// Fraction of pixels that differ by more than the tolerance, and a diff image.
fn compare(a: &[u8], b: &[u8]) -> (f64, Vec<u8>) {
    let mut differing = 0usize;
    let mut diff = Vec::with_capacity(a.len());
    for (pa, pb) in a.chunks(4).zip(b.chunks(4)) {
        let off = pa
            .iter()
            .zip(pb)
            .take(3)
            .any(|(x, y)| x.abs_diff(*y) > CHANNEL_TOLERANCE);
        differing += usize::from(off);
        let faded = [pa[0] / 3 + 170, pa[1] / 3 + 170, pa[2] / 3 + 170, 255];
        diff.extend_from_slice(if off { &[255, 0, 0, 255] } else { &faded });
    }
    (differing as f64 / (a.len() / 4) as f64, diff)
}

/// Whether `UPDATE_SNAPSHOTS` asks for the goldens to be rewritten, read as egui_kittest reads
/// it: `1`/`true`/`yes`/`on`/`force` rewrite, `0`/`false`/`no`/`off` (or unset) compare.
fn update_snapshots() -> bool {
    match std::env::var("UPDATE_SNAPSHOTS").as_deref() {
        Err(_) | Ok("0" | "false" | "no" | "off") => false,
        Ok("1" | "true" | "yes" | "on" | "force") => true,
        Ok(other) => panic!("Unsupported value for UPDATE_SNAPSHOTS: {other:?}"),
    }
}

fn check_snapshot(name: &str, pixels: &[u8]) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots");
    let golden = dir.join(format!("{name}.png"));
    let png = encode_png(WIDTH, HEIGHT, pixels).expect("encodes");
    if update_snapshots() {
        std::fs::write(&golden, &png).expect("writes golden");
        return;
    }
    let bytes = std::fs::read(&golden).unwrap_or_else(|_| {
        panic!(
            "no golden {}: run with UPDATE_SNAPSHOTS=1",
            golden.display()
        )
    });
    let (w, h, expected) = decode_png(&bytes).expect("golden decodes");
    assert_eq!((w, h), (WIDTH, HEIGHT), "golden size");
    let (fraction, diff) = compare(&expected, pixels);
    if fraction > MAX_DIFFERING {
        std::fs::write(dir.join(format!("{name}.new.png")), &png).expect("writes");
        std::fs::write(
            dir.join(format!("{name}.diff.png")),
            encode_png(WIDTH, HEIGHT, &diff).expect("encodes"),
        )
        .expect("writes");
        panic!(
            "{name}: {:.3} % of pixels differ (limit {:.3} %); see tests/snapshots/{name}.diff.png",
            fraction * 100.0,
            MAX_DIFFERING * 100.0
        );
    }
}

#[test]
fn snapshot_default_design_iso_at_design_position() {
    let design = hardpoint::io::presets::default_design().expect("default");
    let pixels = render(
        &design,
        &[AxlePosition::Front, AxlePosition::Rear],
        Motion::Bump,
        0.0,
        StandardView::Iso,
        SceneOptions::default(),
    );
    check_snapshot("default_iso", &pixels);
}

#[test]
fn snapshot_front_view_at_full_bump_with_the_roll_centre_construction() {
    let design = hardpoint::io::presets::default_design().expect("default");
    let options = SceneOptions {
        construction: Construction {
            front_view: true,
            steer_axis: true,
            ..Construction::default()
        },
        ..SceneOptions::default()
    };
    let pixels = render(
        &design,
        &[AxlePosition::Front],
        Motion::Bump,
        0.08,
        StandardView::Front,
        options,
    );
    check_snapshot("default_front_full_bump_roll_centre", &pixels);
}

#[test]
fn snapshot_five_link_rear_side_view() {
    let options = SceneOptions {
        construction: Construction {
            side_view: true,
            ..Construction::default()
        },
        hide_wheels: true,
        ..SceneOptions::default()
    };
    let pixels = render(
        &preset("hatchback"),
        &[AxlePosition::Rear],
        Motion::Bump,
        0.0,
        StandardView::Side,
        options,
    );
    check_snapshot("hatchback_rear_side", &pixels);
}

#[test]
fn the_comparison_catches_a_moved_point_and_a_lost_object() {
    let design = hardpoint::io::presets::default_design().expect("default");
    let both = [AxlePosition::Front, AxlePosition::Rear];
    let reference = render(
        &design,
        &both,
        Motion::Bump,
        0.0,
        StandardView::Iso,
        SceneOptions::default(),
    );
    let again = render(
        &design,
        &both,
        Motion::Bump,
        0.0,
        StandardView::Iso,
        SceneOptions::default(),
    );
    assert!(reference == again, "rendering twice gives the same bytes");
    for (view, axles, shift) in [
        (StandardView::Iso, &both[..], 0.02),
        (StandardView::Front, &both[..1], 0.005),
    ] {
        let before = render(
            &design,
            axles,
            Motion::Bump,
            0.0,
            view,
            SceneOptions::default(),
        );
        let mut moved = design.clone();
        let front = moved.front.as_mut().expect("front");
        let p = front.hardpoints.get(PointId::UcaFront).expect("point");
        front
            .hardpoints
            .set(PointId::UcaFront, p + glam::DVec3::new(0.0, -shift, 0.0));
        let after = render(
            &moved,
            axles,
            Motion::Bump,
            0.0,
            view,
            SceneOptions::default(),
        );
        let (fraction, _) = compare(&before, &after);
        assert!(
            fraction > MAX_DIFFERING,
            "{view:?}: moving a hardpoint {shift} m changes {:.4} % of pixels",
            fraction * 100.0
        );
    }
    let lost = SceneOptions {
        hide_wheels: true,
        ..SceneOptions::default()
    };
    let (fraction, _) = compare(
        &reference,
        &render(&design, &both, Motion::Bump, 0.0, StandardView::Iso, lost),
    );
    assert!(
        fraction > 0.02,
        "losing the wheels changes {:.3} % of pixels",
        fraction * 100.0
    );
}

/// While a point is dragged the view draws coarser spheres and cylinders: the same scene, the
/// facets coarser. Nearly every pixel is the same (the parts are where they were, only their
/// outlines and shading change), but not all of them (the coarse meshes are really used).
#[test]
fn low_detail_draws_the_same_scene_with_coarser_facets() {
    let design = hardpoint::io::presets::default_design().expect("default");
    let draw = |low_detail| {
        render(
            &design,
            &[AxlePosition::Front, AxlePosition::Rear],
            Motion::Bump,
            0.0,
            StandardView::Iso,
            SceneOptions {
                low_detail,
                ..SceneOptions::default()
            },
        )
    };
    let (full, coarse) = (draw(false), draw(true));
    let (differing, _) = compare(&full, &coarse);
    assert!(
        differing > 0.001 && differing < 0.05,
        "{:.2} % of pixels differ",
        differing * 100.0
    );
}

/// The subframe preset renders as the saloon does but for its subframe: with the same camera,
/// the two images differ, and they differ where each of the subframe's members is drawn.
#[test]
fn the_subframe_preset_differs_from_the_saloon_where_its_subframe_is() {
    use hardpoint::render::{BushingMark, Tube};
    let axles = [AxlePosition::Front];
    let scene_of = |design: &Design| {
        let solved =
            hardpoint::analysis::pose_axles(design, &axles, Motion::Bump, 0.0).expect("poses");
        let options = SceneOptions {
            tubes: hardpoint::analysis::subframe_tubes(design, &axles)
                .into_iter()
                .map(|(a, b, diameter)| Tube { a, b, diameter })
                .collect(),
            bushings: hardpoint::analysis::bushing_marks(design, &axles)
                .into_iter()
                .map(|(at, axis)| BushingMark { at, axis })
                .collect(),
            ..SceneOptions::default()
        };
        (
            Scene::build(&PosedAxle::kinematic(&solved), &options),
            options.tubes,
        )
    };
    let (plain, none) = scene_of(&preset("saloon"));
    let subframe_design = preset("saloon_subframe");
    let (framed, tubes) = scene_of(&subframe_design);
    assert!(
        none.is_empty() && !tubes.is_empty(),
        "{} tubes",
        tubes.len()
    );
    let camera = Camera::standard(
        StandardView::Iso,
        plain.min.min(framed.min),
        plain.max.max(framed.max),
        WIDTH as f32 / HEIGHT as f32,
    );
    let mut target = Offscreen::new(WIDTH, HEIGHT).expect("a software adapter");
    let a = target.render(&plain, &camera).expect("renders").pixels;
    let b = target.render(&framed, &camera).expect("renders").pixels;
    let (fraction, _) = compare(&a, &b);
    assert!(fraction > 0.003, "{:.2} % differ", fraction * 100.0);
    // Around each member's midpoint (3 px either way) some pixel differs.
    let size = glam::Vec2::new(WIDTH as f32, HEIGHT as f32);
    let differs_near = |p: glam::Vec2| {
        (-3i32..=3).any(|dy| {
            (-3i32..=3).any(|dx| {
                let (x, y) = (p.x as i32 + dx, p.y as i32 + dy);
                if x < 0 || y < 0 || x >= WIDTH as i32 || y >= HEIGHT as i32 {
                    return false;
                }
                let i = 4 * (y as usize * WIDTH as usize + x as usize);
                a[i..i + 3]
                    .iter()
                    .zip(&b[i..i + 3])
                    .any(|(p, q)| p.abs_diff(*q) > 24)
            })
        })
    };
    let mut seen = 0;
    for t in &tubes {
        let mid = ((t.a + t.b) * 0.5).as_vec3();
        if let Some((px, _)) = camera.project(mid, size) {
            // A member hidden behind a tyre or another part cannot show: count the ones that do.
            seen += usize::from(differs_near(px));
        }
    }
    assert!(
        seen * 2 >= tubes.len(),
        "{seen} of {} members show where they are",
        tubes.len()
    );
}
