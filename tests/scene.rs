//! The 3D scene as data: what is drawn and picked, without a GPU.

use hardpoint::kinematics::PointId;
use hardpoint::kinematics::{AxlePosition, Design, Motion, Side};
use hardpoint::render::scene::Pickable;
use hardpoint::render::{Construction, PointRef, PosedAxle, Scene, SceneOptions};

fn default_design() -> Design {
    hardpoint::io::presets::default_design().expect("default")
}

fn scene(design: &Design, travel: f64, options: &SceneOptions) -> Scene {
    posed_scene(design, Motion::Bump, travel, options).0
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
            with.overlay.len() > plain.overlay.len(),
            "{construction:?} adds lines over the parts"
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
    assert!(s.labels.iter().any(|l| l.text == "front tierod_inner"));
    assert!(s.labels.iter().any(|l| l.text == "rear lca_outer"));
    assert!(
        scene(&design, 0.0, &SceneOptions::default())
            .labels
            .is_empty()
    );
    // Off, only the hovered and the selected points are named.
    let pick = |point| PointRef {
        axle: AxlePosition::Front,
        side: Side::Left,
        point,
    };
    let only = scene(
        &design,
        0.0,
        &SceneOptions {
            selected: Some(pick(PointId::UcaOuter)),
            hovered: Some(pick(PointId::LcaFront)),
            ..SceneOptions::default()
        },
    );
    let mut names: Vec<&str> = only.labels.iter().map(|l| l.text.as_str()).collect();
    names.sort_unstable();
    assert_eq!(names, ["front lca_front", "front uca_outer"]);
}

// ---- Construction drawings, ground, labels and framing on every preset ----

use hardpoint::kinematics::SweepStep;
use hardpoint::metric::MetricId;
use hardpoint::render::labels::{font_measure, place};
use hardpoint::render::scene::{LabelKind, Mark, MarkKind};
use hardpoint::render::{Camera, StandardView};

fn presets() -> Vec<(&'static str, Design)> {
    hardpoint::io::presets::PRESETS
        .iter()
        .map(|(name, text)| (*name, hardpoint::io::parse_design(text).expect("preset")))
        .collect()
}

/// The poses checked: the design position, bump and rebound, roll either way.
fn poses() -> Vec<(Motion, f64)> {
    vec![
        (Motion::Bump, 0.0),
        (Motion::Bump, 0.05),
        (Motion::Bump, -0.04),
        (Motion::Roll, 2f64.to_radians()),
        (Motion::Roll, -1.5f64.to_radians()),
    ]
}

fn posed_scene(
    design: &Design,
    motion: Motion,
    input: f64,
    options: &SceneOptions,
) -> (Scene, Vec<(AxlePosition, SweepStep)>) {
    let positions: Vec<AxlePosition> = [AxlePosition::Front, AxlePosition::Rear]
        .into_iter()
        .filter(|p| design.axle(*p).is_some())
        .collect();
    let solved = hardpoint::analysis::pose_axles(design, &positions, motion, input).expect("poses");
    let posed = PosedAxle::kinematic(&solved);
    let steps = solved
        .iter()
        .map(|(model, step)| (model.position(), *step))
        .collect();
    (Scene::build(&posed, options), steps)
}

fn all_construction(design: &Design) -> SceneOptions {
    SceneOptions {
        construction: Construction {
            steer_axis: true,
            front_view: true,
            side_view: true,
            roll_axis: true,
            ackermann: true,
        },
        cg: design.vehicle.cg(),
        ..SceneOptions::default()
    }
}

fn marks(scene: &Scene, kind: MarkKind, axle: AxlePosition) -> Vec<Mark> {
    scene
        .marks
        .iter()
        .filter(|m| m.kind == kind && m.axle == axle)
        .copied()
        .collect()
}

/// Distance (m) of `p` from the line through `a` and `b`, in the front view (y, z).
fn off_front_view_line(a: glam::Vec3, b: glam::Vec3, p: glam::Vec3) -> f32 {
    let (a, b, p) = (
        glam::Vec2::new(a.y, a.z),
        glam::Vec2::new(b.y, b.z),
        glam::Vec2::new(p.y, p.z),
    );
    let d = (b - a).normalize();
    ((p - a) - d * (p - a).dot(d)).length()
}

#[test]
fn the_drawn_patch_to_centre_lines_pass_through_the_drawn_roll_centre_on_every_preset() {
    let mut checked = 0;
    for (name, design) in presets() {
        for (motion, input) in poses() {
            let (scene, _) = posed_scene(&design, motion, input, &all_construction(&design));
            for axle in [AxlePosition::Front, AxlePosition::Rear] {
                let Some(rc) = marks(&scene, MarkKind::RollCentre, axle)
                    .first()
                    .map(|m| m.from)
                else {
                    continue;
                };
                let lines = marks(&scene, MarkKind::PatchToCentre, axle);
                assert_eq!(lines.len(), 2, "{name} {axle:?}: one line per wheel");
                for line in lines {
                    let off = off_front_view_line(line.from, line.to, rc);
                    assert!(
                        off < 2e-4,
                        "{name} {axle:?} {motion:?} {input}: the roll centre is {off} m off the line"
                    );
                    // The line ends at the farther of the IC and the RC: the RC lies on it.
                    let along = (rc - line.from).length() / (line.to - line.from).length();
                    assert!(
                        along <= 1.0 + 1e-3,
                        "{name}: the RC is drawn beyond the line's end"
                    );
                    checked += 1;
                }
                // The front-view IC is on its wheel's line too.
                for ic in marks(&scene, MarkKind::FrontViewCentre, axle) {
                    let line = marks(&scene, MarkKind::PatchToCentre, axle)
                        .into_iter()
                        .find(|l| l.side == ic.side)
                        .expect("line");
                    assert!(off_front_view_line(line.from, line.to, ic.from) < 2e-4);
                }
            }
        }
    }
    assert!(checked >= 40, "{checked} lines checked");
}

#[test]
fn the_drawn_side_view_line_gives_the_reported_anti_percentage_on_every_preset() {
    let mut checked = 0;
    for (name, design) in presets() {
        for (motion, input) in poses() {
            let (scene, steps) = posed_scene(&design, motion, input, &all_construction(&design));
            for (axle, step) in &steps {
                let v = &design.vehicle;
                let share = match axle {
                    AxlePosition::Front => v.front_brake_fraction,
                    AxlePosition::Rear => 1.0 - v.front_brake_fraction,
                };
                let toward_other = match axle {
                    AxlePosition::Front => -1.0,
                    AxlePosition::Rear => 1.0,
                };
                for line in marks(&scene, MarkKind::AntiBrakeLine, *axle) {
                    let side = line.side.expect("per wheel");
                    let reported = MetricId::AntiBrake
                        .value(step, side, 0.0)
                        .expect("anti defined where its line is drawn");
                    let (run, rise) = (
                        f64::from(line.to.x - line.from.x),
                        f64::from(line.to.z - line.from.z),
                    );
                    // CONVENTIONS.md: 100 × share × tan θ × L / h.
                    let drawn =
                        100.0 * share * toward_other * rise / run * v.wheelbase / v.cg_height;
                    assert!(
                        (drawn - reported).abs() < 0.02 + 1e-3 * reported.abs(),
                        "{name} {axle:?} {side:?} {motion:?}: drawn {drawn} %, reported {reported} %"
                    );
                    checked += 1;
                }
                // The 100 % line: tan θ = h / (share × L).
                for line in marks(&scene, MarkKind::FullAntiLine, *axle) {
                    let slope = f64::from((line.to.z - line.from.z) / (line.to.x - line.from.x));
                    let full = 100.0 * share * toward_other * slope * v.wheelbase / v.cg_height;
                    assert!(
                        (full - 100.0).abs() < 0.05,
                        "{name}: the 100 % line is {full} %"
                    );
                }
            }
        }
    }
    assert!(checked >= 40, "{checked} lines checked");
}

#[test]
fn the_contact_patches_lie_on_the_drawn_ground_in_every_pose() {
    for (name, design) in presets() {
        for (motion, input) in poses() {
            let (scene, _) = posed_scene(&design, motion, input, &all_construction(&design));
            for axle in [AxlePosition::Front, AxlePosition::Rear] {
                for ground in marks(&scene, MarkKind::Ground, axle) {
                    for patch in [ground.from, ground.to] {
                        let off = (patch.z - scene.ground_z(patch.x, patch.y)).abs();
                        assert!(
                            off < 1e-3,
                            "{name} {axle:?} {motion:?} {input}: a patch is {off} m off the ground"
                        );
                    }
                }
            }
            if motion == Motion::Bump && input > 0.0 {
                // In bump the ground rises with the patches (as a rig's pads do).
                assert!(scene.ground[0] > 0.04, "{name}: ground {:?}", scene.ground);
            }
        }
    }
}

/// The labels of `scene` placed in a standard view fitted to it.
fn placed_in(
    scene: &Scene,
    view: StandardView,
    size: glam::Vec2,
) -> (Camera, Vec<hardpoint::render::labels::Placed<'_>>) {
    let camera = Camera::standard(view, scene.min, scene.max, size.x / size.y);
    let placed = place(
        &scene.labels,
        &camera,
        size,
        &scene.wheels,
        &[],
        &font_measure,
    );
    (camera, placed)
}

#[test]
fn labels_never_overlap_and_never_name_hidden_or_off_screen_points() {
    let size = glam::Vec2::new(1100.0, 640.0);
    for (name, design) in presets() {
        let options = SceneOptions {
            labels: true,
            ..all_construction(&design)
        };
        let (scene, _) = posed_scene(&design, Motion::Bump, 0.0, &options);
        for view in StandardView::ALL {
            let (_, placed) = placed_in(&scene, view, size);
            assert!(!placed.is_empty(), "{name} {view:?}: some labels");
            for (i, a) in placed.iter().enumerate() {
                for b in &placed[i + 1..] {
                    assert!(
                        !a.overlaps(b),
                        "{name} {view:?}: {} over {}",
                        a.label.text,
                        b.label.text
                    );
                }
                let inside =
                    |p: glam::Vec2| p.x >= 0.0 && p.y >= 0.0 && p.x <= size.x && p.y <= size.y;
                assert!(
                    inside(a.at) && inside(a.at + a.size),
                    "{name}: {} leaves the frame",
                    a.label.text
                );
                if let LabelKind::Point(_) = a.label.kind {
                    assert!(a.toward.is_none(), "a point label is never pinned");
                }
            }
        }
        // Seen from the side, the far wheel's points behind the near tyre go unlabelled.
        let (_, placed) = placed_in(&scene, StandardView::Side, size);
        let labelled_right = placed.iter().any(|p| {
            matches!(p.label.kind, LabelKind::Point(id) if id.side == Side::Right && id.point == PointId::LcaOuter)
        });
        assert!(
            !labelled_right,
            "{name}: a point behind the near tyre is labelled"
        );
    }
}

#[test]
fn a_far_off_centre_is_pinned_to_the_frame_edge_pointing_at_it() {
    // The labels of centres outside the frame are pinned inside it with the way to them.
    let design = default_design();
    let (scene, _) = posed_scene(&design, Motion::Bump, 0.0, &all_construction(&design));
    let size = glam::Vec2::new(800.0, 500.0);
    let mut camera = Camera::standard(StandardView::Front, scene.min, scene.max, 1.6);
    // Zoomed onto the left wheel, the roll centre and the far ICs are off screen.
    camera.target = glam::Vec3::new(0.0, 0.75, 0.3);
    if let hardpoint::render::Projection::Orthographic { height } = &mut camera.projection {
        *height = 0.3;
    }
    let placed = place(
        &scene.labels,
        &camera,
        size,
        &scene.wheels,
        &[],
        &font_measure,
    );
    let pinned: Vec<_> = placed.iter().filter(|p| p.toward.is_some()).collect();
    assert!(!pinned.is_empty(), "some centre is pinned");
    for p in pinned {
        let (target, _) = camera.project(p.label.position, size).expect("in front");
        let way = p.toward.expect("pinned");
        assert!(
            (target - p.anchor).normalize().dot(way) > 0.9,
            "{} points away",
            p.label.text
        );
    }
}

#[test]
fn the_car_fills_most_of_the_frame_in_every_standard_view_whatever_its_centres() {
    let size = glam::Vec2::new(1100.0, 640.0);
    for (name, design) in presets() {
        let (scene, _) = posed_scene(&design, Motion::Bump, 0.0, &all_construction(&design));
        for view in StandardView::ALL {
            let camera = Camera::standard(view, scene.min, scene.max, size.x / size.y);
            let (mut lo, mut hi) = (glam::Vec2::splat(f32::MAX), glam::Vec2::splat(f32::MIN));
            for p in &scene.pickable {
                let (px, _) = camera.project(p.position, size).expect("in front");
                lo = lo.min(px);
                hi = hi.max(px);
            }
            // Each tyre by both faces' outer circles (what the image shows of it).
            for w in &scene.wheels {
                let u = w.axis.any_orthonormal_vector();
                let v = w.axis.cross(u);
                for face in [-w.half_width, w.half_width] {
                    for k in 0..24 {
                        let t = k as f32 / 24.0 * std::f32::consts::TAU;
                        let at = w.centre + w.axis * face + (u * t.cos() + v * t.sin()) * w.radius;
                        let (px, _) = camera.project(at, size).expect("in front");
                        lo = lo.min(px);
                        hi = hi.max(px);
                    }
                }
            }
            let fill = ((hi.x - lo.x) / size.x).max((hi.y - lo.y) / size.y);
            assert!(
                fill >= 0.6,
                "{name} {view:?}: the car fills {:.0} %",
                fill * 100.0
            );
            // Centred: the margins either side differ by under a tenth of the frame, and the
            // perspective view filled as well (aimed at the box's centre it once left a quarter
            // of the frame empty on the far side and filled 63 %).
            if view == StandardView::Iso {
                assert!(
                    fill >= 0.8,
                    "{name} iso: the car fills {:.0} %",
                    fill * 100.0
                );
            }
            let (left, right) = (lo.x / size.x, 1.0 - hi.x / size.x);
            let (top, bottom) = (lo.y / size.y, 1.0 - hi.y / size.y);
            assert!(
                (left - right).abs() < 0.1 && (top - bottom).abs() < 0.1,
                "{name} {view:?}: margins left {left:.2} right {right:.2} top {top:.2} bottom {bottom:.2}"
            );
        }
    }
}

#[test]
fn the_ackermann_construction_draws_each_wheel_axis_at_its_toe_to_the_rear_axle_line() {
    for (name, design) in presets() {
        for rack in [0.03, -0.02] {
            let options = SceneOptions {
                construction: Construction {
                    ackermann: true,
                    ..Construction::default()
                },
                ..SceneOptions::default()
            };
            let (scene, steps) = posed_scene(&design, Motion::Steer, rack, &options);
            let (_, step) = steps
                .iter()
                .find(|(p, _)| *p == AxlePosition::Front)
                .expect("front");
            let lines = marks(&scene, MarkKind::WheelAxisLine, AxlePosition::Front);
            assert_eq!(lines.len(), 2, "{name}: one axis line a wheel");
            for line in lines {
                let side = line.side.expect("per wheel");
                // In the wheel's own (left) frame, pointing outboard.
                let mut d = glam::Vec2::new(line.to.x - line.from.x, line.to.y - line.from.y);
                if side == Side::Right {
                    d.y = -d.y;
                }
                if d.y < 0.0 {
                    d = -d;
                }
                let drawn_toe = f64::from(d.x.atan2(d.y));
                let toe = match side {
                    Side::Left => step.metrics.left.toe,
                    Side::Right => step.metrics.right.toe,
                };
                assert!(
                    (drawn_toe - toe).abs() < 1e-5,
                    "{name} {side:?} rack {rack}: drawn {drawn_toe}, toe {toe}"
                );
                let rear = -design.vehicle.wheelbase as f32;
                assert!(
                    (line.to.x - rear).abs() < 1e-3,
                    "{name}: the axis ends on the rear axle's line, at x = {}",
                    line.to.x
                );
            }
            // The turn centre: on the rear axle's line, at the end of the inner wheel's axis
            // and of the outer wheel's ideal axis, and of the rear axle's line drawn out to it.
            let centre = marks(&scene, MarkKind::TurnCentre, AxlePosition::Front);
            assert_eq!(centre.len(), 1, "{name}: one turn centre");
            let centre = centre[0].from;
            let rear = -design.vehicle.wheelbase as f32;
            assert!((centre.x - rear).abs() < 1e-3, "{name}: {centre}");
            let (steer_l, steer_r) = (step.metrics.axle.steer_left, step.metrics.axle.steer_right);
            let turning_left = steer_l + steer_r > 0.0;
            let inner = if turning_left {
                Side::Left
            } else {
                Side::Right
            };
            let wheel_axes = marks(&scene, MarkKind::WheelAxisLine, AxlePosition::Front);
            let inner_axis = wheel_axes
                .iter()
                .find(|m| m.side == Some(inner))
                .expect("the inner wheel's axis");
            assert!((inner_axis.to - centre).length() < 1e-4, "{name}");
            let ideal = marks(&scene, MarkKind::IdealOuterAxis, AxlePosition::Front);
            assert_eq!(ideal.len(), 1);
            assert_ne!(ideal[0].side, Some(inner));
            assert!((ideal[0].to - centre).length() < 1e-4);
            let rear_line = marks(&scene, MarkKind::RearAxleLine, AxlePosition::Front);
            assert_eq!(rear_line.len(), 1);
            assert!((rear_line[0].to - centre).length() < 1e-4);
            assert!((rear_line[0].from.x - rear).abs() < 1e-3);
            // Inside the car's half: the line crosses the centreline toward the turn centre.
            assert!(rear_line[0].from.y * centre.y < 0.0);
            let (inner_deg, outer_deg) = if turning_left {
                (steer_l.to_degrees(), steer_r.to_degrees())
            } else {
                (-steer_r.to_degrees(), -steer_l.to_degrees())
            };
            let text = |t: &str| scene.labels.iter().any(|l| l.text.starts_with(t));
            assert!(text(&format!("inner {inner_deg:.2} deg")), "{name}");
            assert!(text(&format!("outer {outer_deg:.2} deg")), "{name}");
            assert!(
                text(&format!("turn centre {:.1} m", centre.y.abs())),
                "{name}"
            );
        }
    }
}

#[test]
fn a_five_link_draws_its_instant_screw_axis_where_points_move_along_it() {
    // The drawn axis is the knuckle's instant screw axis for wheel travel: every point on it
    // moves parallel to it (v × ω = 0); its trace lies in the front-view plane of the patch.
    let (_, hatchback) = presets()
        .into_iter()
        .find(|(name, _)| name.contains("hatch"))
        .expect("hatchback");
    for (motion, input) in poses() {
        let (s, steps) = posed_scene(&hatchback, motion, input, &all_construction(&hatchback));
        let (_, step) = steps
            .iter()
            .find(|(p, _)| *p == AxlePosition::Rear)
            .expect("rear");
        let axes = marks(&s, MarkKind::ScrewAxis, AxlePosition::Rear);
        assert_eq!(axes.len(), 2, "both corners at {motion:?} {input}");
        for mark in &axes {
            let state = match mark.side {
                Some(Side::Left) => &step.state.left,
                _ => &step.state.right,
            };
            let twist = state.per_travel;
            let mirror = if mark.side == Some(Side::Left) {
                1.0
            } else {
                -1.0
            };
            for t in [0.0, 0.5, 1.0] {
                let p = mark.from + (mark.to - mark.from) * t;
                let p = glam::DVec3::new(p.x as f64, p.y as f64 * mirror, p.z as f64);
                let v = twist.velocity_of(p);
                let across = v.cross(twist.omega).length() / twist.omega.length_squared();
                assert!(across < 1e-4, "{across} m off the screw axis");
            }
        }
        let traces = marks(&s, MarkKind::ScrewAxisTrace, AxlePosition::Rear);
        for trace in &traces {
            let corner = match trace.side {
                Some(Side::Left) => &step.metrics.left,
                _ => &step.metrics.right,
            };
            let x = corner.contact_patch.x as f32;
            assert!((trace.from.x - x).abs() < 1e-3, "{} vs {x}", trace.from.x);
        }
        // The arms' construction belongs to the arm topologies only.
        assert!(marks(&s, MarkKind::ScrewAxis, AxlePosition::Front).is_empty());
    }
}

#[test]
fn translucent_tyres_are_drawn_see_through_and_hide_nothing() {
    let design = default_design();
    let solid = scene(&design, 0.0, &SceneOptions::default());
    let glass = scene(
        &design,
        0.0,
        &SceneOptions {
            translucent_wheels: true,
            ..SceneOptions::default()
        },
    );
    // Four wheels, a tyre and a rim each, moved from the opaque cylinders to the blended ones.
    assert_eq!(glass.translucent.len(), 8);
    assert_eq!(solid.cylinders.len() - glass.cylinders.len(), 8);
    assert!(
        glass
            .translucent
            .iter()
            .all(|i| i.color[3] > 0.0 && i.color[3] < 0.5)
    );
    assert!(solid.translucent.is_empty() && solid.wheels.len() == 4);
    assert!(
        glass.wheels.is_empty(),
        "a see-through tyre hides no point or label"
    );
}

/// A standard view draws only its own construction: the front-view instant centres and roll
/// centres in a front view, the side-view lines in a side view, the Ackermann construction in a
/// top view; an iso view everything that is on.
#[test]
fn each_standard_view_draws_only_its_own_construction() {
    use hardpoint::render::StandardView;
    let design = default_design();
    let all = all_construction(&design);
    let count = |view: Option<StandardView>, kind: MarkKind| {
        let options = SceneOptions {
            construction: all.construction.in_view(view),
            ..all.clone()
        };
        let (s, _) = posed_scene(&design, Motion::Steer, 0.02, &options);
        s.marks.iter().filter(|m| m.kind == kind).count()
    };
    for (view, front, side, top) in [
        (Some(StandardView::Front), true, false, false),
        (Some(StandardView::Rear), true, false, false),
        (Some(StandardView::Side), false, true, false),
        (Some(StandardView::Top), false, false, true),
        (Some(StandardView::Iso), true, true, true),
        (None, true, true, true),
    ] {
        assert_eq!(
            count(view, MarkKind::FrontViewCentre) > 0,
            front,
            "{view:?}"
        );
        assert_eq!(count(view, MarkKind::AntiBrakeLine) > 0, side, "{view:?}");
        assert_eq!(count(view, MarkKind::TurnCentre) > 0, top, "{view:?}");
    }
}

/// In bump the two front-view instant centres mirror each other: one label. In roll they
/// differ, and each is labelled with its side and its own swing arm.
#[test]
fn both_instant_centres_are_labelled_in_roll() {
    let design = default_design();
    let options = SceneOptions {
        construction: Construction {
            front_view: true,
            ..Construction::default()
        },
        ..SceneOptions::default()
    };
    let ic_labels = |motion, input| {
        let (s, steps) = posed_scene(&design, motion, input, &options);
        let front = steps
            .iter()
            .find(|(p, _)| *p == AxlePosition::Front)
            .map(|(_, step)| step.metrics)
            .expect("front");
        let texts: Vec<String> = s
            .labels
            .iter()
            .filter(|l| l.text.starts_with("front") && l.text.contains("IC"))
            .map(|l| l.text.clone())
            .collect();
        (texts, front)
    };
    let (bump, _) = ic_labels(Motion::Bump, 0.0);
    assert_eq!(bump.len(), 1, "{bump:?}");
    let (roll, m) = ic_labels(Motion::Roll, 3f64.to_radians());
    let swing = |side: Result<f64, _>| format!("{:.0} mm", side.expect("IC") * 1000.0);
    let (left, right) = (swing(m.left.fvsa), swing(m.right.fvsa));
    assert_ne!(left, right, "rolled 3°, the two swing arms differ");
    assert!(
        roll.iter()
            .any(|t| t.contains("left IC") && t.ends_with(&left)),
        "{roll:?}"
    );
    assert!(
        roll.iter()
            .any(|t| t.contains("right IC") && t.ends_with(&right)),
        "{roll:?}"
    );
}

/// Where an arm's pivot axis pierces the transverse plane through its outer joint, marked in
/// the front view: the point lies on the axis and in that plane, and the line from the joint to
/// it is the arm's front-view line, normal to the joint's front-view motion (exactly: both lie
/// in the arm's plane, whose normal the joint moves along). Every preset, bump and roll.
#[test]
fn pivot_pierce_points_lie_on_the_axes_and_the_arm_line_is_normal_to_the_joint_motion() {
    use PointId::*;
    let mut checked = 0;
    for (name, design) in presets() {
        for (motion, input) in poses() {
            let (scene, steps) = posed_scene(&design, motion, input, &all_construction(&design));
            for (axle, step) in &steps {
                let pierces = marks(&scene, MarkKind::PivotPierce, *axle);
                let at = |point| {
                    scene
                        .pickable
                        .iter()
                        .find(|p| {
                            p.id.axle == *axle && p.id.side == Side::Left && p.id.point == point
                        })
                        .map(|p| p.position)
                };
                for [front, rear, outer] in
                    [[LcaFront, LcaRear, LcaOuter], [UcaFront, UcaRear, UcaOuter]]
                {
                    let (Some(f), Some(r), Some(joint)) = (at(front), at(rear), at(outer)) else {
                        continue;
                    };
                    let pierce = pierces
                        .iter()
                        .filter(|m| m.side == Some(Side::Left))
                        .map(|m| m.from)
                        .find(|p| (p.x - joint.x).abs() < 1e-5)
                        .unwrap_or_else(|| {
                            panic!("{name} {axle:?} {outer}: no pierce point marked")
                        });
                    // On the axis: (p − f) parallel to (r − f).
                    let off_axis = (pierce - f).cross((r - f).normalize()).length();
                    assert!(
                        off_axis < 1e-4,
                        "{name} {axle:?} {outer}: {off_axis} m off the axis"
                    );
                    // Normal to the joint's motion in the front view (the left corner's twist is
                    // in the vehicle frame).
                    let v = step.state.left.per_travel.velocity_of(joint.as_dvec3());
                    let line = (pierce - joint).as_dvec3();
                    let (v_yz, line_yz) = (
                        glam::DVec2::new(v.y, v.z).normalize(),
                        glam::DVec2::new(line.y, line.z).normalize(),
                    );
                    assert!(
                        v_yz.dot(line_yz).abs() < 2e-3,
                        "{name} {axle:?} {motion:?} {outer}: cos {} between the joint's motion and its line",
                        v_yz.dot(line_yz)
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 20, "{checked}");
}

/// The side view draws each arm's outer joint (and a MacPherson's strut top) to the side-view
/// instant centre, from the joint as drawn to the centre as marked.
#[test]
fn the_side_view_joins_each_outer_joint_to_the_side_view_centre() {
    use PointId::*;
    let mut checked = 0;
    for (name, design) in presets() {
        let (scene, _) = posed_scene(&design, Motion::Bump, 0.04, &all_construction(&design));
        for mark in &scene.marks {
            if mark.kind != MarkKind::SideArmToCentre {
                continue;
            }
            let centre = scene
                .marks
                .iter()
                .find(|m| {
                    m.kind == MarkKind::SideViewCentre && m.axle == mark.axle && m.side == mark.side
                })
                .unwrap_or_else(|| panic!("{name}: a line without its centre"));
            assert_eq!(mark.to, centre.from, "{name}");
            let joint = scene.pickable.iter().find(|p| {
                p.id.axle == mark.axle
                    && Some(p.id.side) == mark.side
                    && [LcaOuter, UcaOuter, StrutTop].contains(&p.id.point)
                    && (p.position - mark.from).length() < 1e-6
            });
            assert!(
                joint.is_some(),
                "{name}: a side-view arm line not from an outer joint"
            );
            checked += 1;
        }
    }
    // Two lines a corner on the double wishbones (4 corners each), at least one on the others.
    assert!(checked >= 16, "{checked}");
}

/// A rocker is drawn as a plate at its real size: triangles from its pivot to the points it
/// carries (the pushrod's inner end, the spring's and bar link's ends), 8 mm thick.
#[test]
fn a_rocker_is_a_plate_through_its_pivot_and_the_points_it_carries() {
    let design = presets()
        .into_iter()
        .find(|(name, _)| *name == "formula_student")
        .map(|(_, d)| d)
        .expect("the Formula Student preset");
    let (scene, _) = posed_scene(&design, Motion::Bump, 0.03, &SceneOptions::default());
    assert!(scene.plates.len() >= 4, "{} plates", scene.plates.len());
    let near_a_point = |p: glam::Vec3, ids: &[PointId]| {
        scene
            .pickable
            .iter()
            .any(|q| ids.contains(&q.id.point) && (q.position - p).length() < 1e-5)
    };
    for plate in &scene.plates {
        let m = glam::Mat4::from_cols_array_2d(&plate.world_from_unit);
        let corner = |x: f32, y: f32| m.transform_point3(glam::Vec3::new(x, y, 0.0));
        assert!(near_a_point(corner(0.0, 0.0), &[PointId::RockerPivot]));
        for c in [corner(1.0, 0.0), corner(0.0, 1.0)] {
            assert!(
                near_a_point(
                    c,
                    &[
                        PointId::PushrodInner,
                        PointId::SpringLower,
                        PointId::DamperLower,
                        PointId::ArbLinkLower,
                        PointId::HeaveLeft,
                    ]
                ),
                "a plate corner at {c} is no carried point"
            );
        }
        let thickness = m.transform_vector3(glam::Vec3::Z).length();
        assert!((thickness - 0.008).abs() < 1e-6, "{thickness}");
    }
}
