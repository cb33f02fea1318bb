//! The flexible subframe: condensing a 50-member frame onto its 10 attachments, its free-free
//! and mounted modes (8 each, every member split into 8 elements: 2 000-odd dof), and the
//! whole K&C suite (6 tests, both axles) of the saloon with its flexible front subframe.

use criterion::{Criterion, criterion_group, criterion_main};
use glam::DVec3;
use hardpoint::compliance::frame::FrameModel;
use hardpoint::compliance::modes::subframe_report;
use hardpoint::io::presets::preset;
use hardpoint::kinematics::{
    AxlePosition, FrameSpec, MemberEnd, MemberSpec, STEEL, Section, SubframeElastic,
};
use std::hint::black_box;

fn end(name: &str, right: bool) -> MemberEnd {
    MemberEnd {
        name: name.into(),
        right,
    }
}

fn tube(from: MemberEnd, to: MemberEnd) -> MemberSpec {
    MemberSpec {
        from,
        to,
        section: Section::Tube {
            outer: 0.045,
            wall: 0.003,
        },
        orientation: None,
        e: STEEL.0,
        g: STEEL.1,
        density: STEEL.2,
    }
}

/// A 50-member space frame for the saloon's front subframe: a lower rail of seven nodes and an
/// upper one of five a side, cross tubes at every lower node, posts, diagonals and brackets to
/// the ten attachments.
fn fifty_member_frame() -> FrameSpec {
    let mut spec = FrameSpec::default();
    let lower: Vec<String> = (0..7).map(|i| format!("l{i}")).collect();
    let upper: Vec<String> = (0..5).map(|i| format!("u{i}")).collect();
    for (i, n) in lower.iter().enumerate() {
        let x = 0.30 - 0.09 * i as f64;
        spec.nodes.push((n.clone(), DVec3::new(x, 0.39, 0.14)));
    }
    for (i, n) in upper.iter().enumerate() {
        let x = 0.21 - 0.09 * i as f64;
        spec.nodes.push((n.clone(), DVec3::new(x, 0.37, 0.26)));
    }
    let m = &mut spec.members;
    for pair in lower.windows(2) {
        m.push(tube(end(&pair[0], false), end(&pair[1], false)));
    }
    for pair in upper.windows(2) {
        m.push(tube(end(&pair[0], false), end(&pair[1], false)));
    }
    for n in &lower {
        m.push(tube(end(n, false), end(n, true)));
    }
    for (i, n) in upper.iter().enumerate() {
        m.push(tube(end(&lower[i + 1], false), end(n, false)));
    }
    for i in 0..3 {
        m.push(tube(
            end(&lower[2 * i], false),
            end(&lower[2 * i + 1], true),
        ));
    }
    for (node, point) in [
        ("l0", "subframe_front"),
        ("l6", "subframe_rear"),
        ("l1", "lca_front"),
        ("l5", "lca_rear"),
        ("u4", "tierod_inner"),
    ] {
        m.push(tube(end(node, false), end(point, false)));
    }
    spec
}

fn subframe(c: &mut Criterion) {
    let design = preset("saloon_flexible_subframe")
        .expect("preset exists")
        .expect("preset parses");
    let mut big = design.clone();
    let sf = big
        .front
        .as_mut()
        .and_then(|a| a.compliance.subframe.as_mut())
        .expect("a subframe");
    sf.elastic = Some(SubframeElastic::Frame(fifty_member_frame()));
    let axle = big.front.as_ref().expect("front");
    let frame = FrameModel::of_axle(axle).expect("builds").expect("a frame");
    // 6 + 4 lower and upper rail tubes a side, mirrored; 7 cross tubes; 5 posts and 5 brackets a
    // side, mirrored; 3 diagonals.
    assert_eq!(frame.members.len(), 50);
    c.bench_function("subframe/condense/50_members", |b| {
        b.iter(|| black_box(&frame).condensed())
    });
    c.bench_function("subframe/build_and_condense/50_members", |b| {
        b.iter(|| {
            FrameModel::of_axle(black_box(axle))
                .expect("builds")
                .map(|f| f.condensed())
        })
    });
    c.bench_function("subframe/modes_8_free_8_mounted/50_members", |b| {
        b.iter(|| subframe_report(black_box(axle)).expect("modes"))
    });
    use hardpoint::compliance::{KcAxle, KcTest};
    let rigs = [AxlePosition::Front, AxlePosition::Rear]
        .map(|p| KcAxle::from_design(&design, p).expect("rig"));
    c.bench_function(
        "kc/suite_6_tests_both_axles/saloon_flexible_subframe",
        |b| {
            b.iter(|| {
                for axle in &rigs {
                    for test in KcTest::ALL {
                        black_box(axle.run(test, &test.default_range()).expect("runs"));
                    }
                }
            })
        },
    );
}

criterion_group!(benches, subframe);
criterion_main!(benches);
