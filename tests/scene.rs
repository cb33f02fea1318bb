//! The 3D scene as data: what is drawn and picked, without a GPU.

use hardpoint::kinematics::PointId;
use hardpoint::kinematics::{AxlePosition, Design, Motion, Side};
use hardpoint::render::scene::Pickable;
use hardpoint::render::{Construction, PointRef, PosedAxle, Scene, SceneOptions};

fn default_design() -> Design {
    hardpoint::io::presets::default_design().expect("default")
}

fn scene(design: &Design, travel: f64, options: &SceneOptions) -> Scene {
    let both = [AxlePosition::Front, AxlePosition::Rear];
    let solved =
        hardpoint::analysis::pose_axles(design, &both, Motion::Bump, travel).expect("poses");
    let posed: Vec<PosedAxle<'_>> = solved
        .iter()
        .map(|(model, step)| PosedAxle {
            model,
            step: *step,
            deflected: None,
        })
        .collect();
    Scene::build(&posed, options)
}

fn find(scene: &Scene, axle: AxlePosition, side: Side, point: PointId) -> Pickable {
    *scene
        .pickable
        .iter()
        .find(|p| p.id.axle == axle && p.id.side == side && p.id.point == point)
        .unwrap_or_else(|| panic!("{point} not pickable"))
}

#[test]
fn every_hardpoint_of_both_corners_is_pickable_and_the_right_side_is_the_mirror() {
    let design = default_design();
    let s = scene(&design, 0.0, &SceneOptions::default());
    // Thirteen double-wishbone points per corner, two corners, two axles.
    assert_eq!(s.pickable.len(), 13 * 4);
    let front = design.front.as_ref().expect("front");
    for (name, p) in front.hardpoints.iter() {
        let left = find(&s, AxlePosition::Front, Side::Left, name);
        let right = find(&s, AxlePosition::Front, Side::Right, name);
        assert!(
            (left.position - p.as_vec3()).length() < 1e-6,
            "{name} at design"
        );
        assert!(
            (right.position - glam::Vec3::new(left.position.x, -left.position.y, left.position.z))
                .length()
                < 1e-6
        );
        // CONVENTIONS.md: *_inner, *_front, *_rear, *_upper, strut_top are on the body.
        let n = name.name();
        let by_name = ["_inner", "_front", "_rear", "_upper"]
            .iter()
            .any(|s| n.ends_with(s))
            || n == "strut_top";
        assert_eq!(left.on_body, by_name, "{name}");
    }
}

#[test]
fn travel_moves_knuckle_points_and_leaves_body_points() {
    let design = default_design();
    let (a, b) = (
        scene(&design, 0.0, &SceneOptions::default()),
        scene(&design, 0.05, &SceneOptions::default()),
    );
    for p in &a.pickable {
        let q = find(&b, p.id.axle, p.id.side, p.id.point);
        let moved = (q.position - p.position).length();
        if p.on_body {
            assert!(moved < 1e-6, "{:?} moved {moved}", p.id);
        } else if p.id.point == PointId::WheelCenter {
            assert!((q.position.z - p.position.z - 0.05).abs() < 1e-5);
        } else {
            assert!(moved > 1e-3, "{:?} did not move", p.id);
        }
    }
}

#[test]
fn the_selected_and_hovered_points_are_highlighted_larger() {
    let design = default_design();
    let plain = scene(&design, 0.0, &SceneOptions::default());
    let selected = PointRef {
        axle: AxlePosition::Front,
        side: Side::Left,
        point: PointId::UcaOuter,
    };
    let hovered = PointRef {
        axle: AxlePosition::Rear,
        side: Side::Right,
        point: PointId::LcaFront,
    };
    let lit = scene(
        &design,
        0.0,
        &SceneOptions {
            selected: Some(selected),
            hovered: Some(hovered),
            ..SceneOptions::default()
        },
    );
    assert_eq!(plain.spheres.len(), lit.spheres.len());
    let scale = |i: &hardpoint::render::scene::Instance| i.world_from_unit[0][0];
    let changed: Vec<usize> = (0..plain.spheres.len())
        .filter(|i| plain.spheres[*i] != lit.spheres[*i])
        .collect();
    assert_eq!(
        changed.len(),
        2,
        "exactly the selected and hovered joints change"
    );
    for i in changed {
        assert!(scale(&lit.spheres[i]) > scale(&plain.spheres[i]) * 1.2);
    }
}

#[test]
fn construction_geometry_is_added_only_when_asked() {
    let design = default_design();
    let plain = scene(&design, 0.0, &SceneOptions::default());
    for construction in [
        Construction {
            steer_axis: true,
            ..Construction::default()
        },
        Construction {
            front_view: true,
            ..Construction::default()
        },
        Construction {
            side_view: true,
            ..Construction::default()
        },
        Construction {
            roll_axis: true,
            ..Construction::default()
        },
    ] {
        let with = scene(
            &design,
            0.0,
            &SceneOptions {
                construction,
                ..SceneOptions::default()
            },
        );
        assert!(
            with.cylinders.len() > plain.cylinders.len(),
            "{construction:?} adds lines"
        );
    }
    let hidden = scene(
        &design,
        0.0,
        &SceneOptions {
            hide_wheels: true,
            ..SceneOptions::default()
        },
    );
    assert_eq!(
        plain.cylinders.len() - hidden.cylinders.len(),
        8,
        "tyre and rim at four wheels"
    );
}

#[test]
fn labels_name_every_point_when_on() {
    let design = default_design();
    let s = scene(
        &design,
        0.0,
        &SceneOptions {
            labels: true,
            ..SceneOptions::default()
        },
    );
    assert_eq!(s.labels.len(), s.pickable.len());
    assert!(s.labels.iter().any(|l| l.text == "tierod_inner"));
    assert!(
        scene(&design, 0.0, &SceneOptions::default())
            .labels
            .is_empty()
    );
}
