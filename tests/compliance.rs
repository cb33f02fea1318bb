//! The K&C rig against what can be derived by hand: the all-rigid axle is the kinematic
//! sweep, a stiff subframe is no subframe, mirror symmetry, the bar adds the ride module's roll
//! rate, the load's work is the stored energy, bad data is an error that names it.

mod common;

use common::{axle, presets, sweep};
use hardpoint::compliance::{KcAxle, KcTest, gradients};
use hardpoint::kinematics::{
    AxlePosition, BushingForm, BushingSpec, Design, Motion, PointId, SubframeSpec, SweepRange,
    TravelReference,
};

/// A production-like rubber bushing (N/m, N·m/rad): radial 6000 N/mm, axial 900 N/mm,
/// conical 30 N·m/deg, torsional 3 N·m/deg.
fn rubber(scale: f64) -> BushingSpec {
    let per_deg = 180.0 / std::f64::consts::PI;
    BushingSpec {
        form: BushingForm::Axisymmetric {
            radial: 6.0e6 * scale,
            axial: 9.0e5 * scale,
            conical: 30.0 * per_deg * scale,
            torsional: 3.0 * per_deg,
            axis: None,
        },
        curves: Default::default(),
    }
}

/// The saloon with rubber bushings at the four arm inner points of the front axle.
fn bushed_saloon(scale: f64) -> Design {
    let (_, mut design) = presets().into_iter().next().expect("saloon");
    let front = design.front.as_mut().expect("front");
    use PointId::*;
    front.compliance.bushings = [LcaFront, LcaRear, UcaFront, UcaRear]
        .map(|p| (p, rubber(scale)))
        .to_vec();
    design
}

fn range(half: f64, steps: f64) -> SweepRange {
    SweepRange {
        from: -half,
        to: half,
        step: half / steps,
    }
}

#[test]
fn the_all_rigid_axle_on_the_rig_is_the_kinematic_sweep() {
    for (name, mut design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            let Some(a) = design.axle_mut(position) else {
                continue;
            };
            // Springs of a known free length settle the axle off its design position; here
            // the rig is to start at it, as the sweep does.
            if let Some(e) = a.elastics.as_mut() {
                e.spring_free_length = None;
            }
            // Rockers, pushrods, bars and heave springs included (the Formula Student car).
            let rig = KcAxle::rigid(&design, position).expect("on the rig");
            let kc = rig.run(KcTest::Vertical, &range(0.06, 6.0)).expect("runs");
            let kinematic = sweep(
                &axle(&design, position),
                Motion::Bump,
                -60.0,
                60.0,
                10.0,
                TravelReference::ContactPatch,
            );
            assert!(kc.failures.is_empty(), "{name}: {:?}", kc.failures);
            assert_eq!(kc.steps.len(), kinematic.steps.len(), "{name}");
            for (a, b) in kc.steps.iter().zip(&kinematic.steps) {
                assert!((a.load - b.input).abs() < 1e-12);
                let (l, m) = (&a.left, &b.metrics.left);
                assert!(
                    (l.toe - m.toe).abs() < 1e-10,
                    "{name} {position:?} toe at {}",
                    a.load
                );
                assert!((l.camber - m.camber).abs() < 1e-10, "{name} camber");
                let dz = l.wheel_center_delta.z
                    - (m.wheel_center.z
                        - kinematic
                            .design_step()
                            .expect("design")
                            .metrics
                            .left
                            .wheel_center
                            .z);
                assert!(dz.abs() < 1e-10, "{name} wheel centre {dz}");
                assert!(
                    (l.contact_patch - m.contact_patch).length() < 1e-10,
                    "{name} patch"
                );
            }
        }
    }
}

#[test]
fn very_stiff_bushings_except_the_arms_own_hinge_are_the_kinematic_axle() {
    // Every rate ×1e9 of production rubber but the torsional one about the arm's own pivot
    // axis (which would lock the hinge): the toe and camber curves are the kinematic ones.
    let stiff = bushed_saloon(1e9);
    let rigid = KcAxle::rigid(&stiff, AxlePosition::Front).expect("rigid");
    let compliant = KcAxle::from_design(&stiff, AxlePosition::Front).expect("compliant");
    let r = rigid.run(KcTest::Roll, &range(0.08, 4.0)).expect("runs");
    let c = compliant
        .run(KcTest::Roll, &range(0.08, 4.0))
        .expect("runs");
    assert!(
        r.failures.is_empty() && c.failures.is_empty(),
        "{:?} {:?}",
        r.failures,
        c.failures
    );
    assert_eq!(r.steps.len(), c.steps.len());
    for (a, b) in r.steps.iter().zip(&c.steps) {
        assert!(
            (a.left.toe - b.left.toe).abs() < 1e-7,
            "toe {} vs {}",
            a.left.toe,
            b.left.toe
        );
        assert!((a.left.camber - b.left.camber).abs() < 1e-7);
    }
}

#[test]
fn lateral_force_steers_a_bushed_axle_and_mirror_symmetry_holds() {
    let design = bushed_saloon(1.0);
    let rig = KcAxle::from_design(&design, AxlePosition::Front).expect("on the rig");
    let kc = rig.run(KcTest::Lateral, &range(3000.0, 6.0)).expect("runs");
    assert!(kc.failures.is_empty(), "{:?}", kc.failures);
    let n = kc.steps.len();
    for k in 0..n {
        let (a, b) = (&kc.steps[k], &kc.steps[n - 1 - k]);
        assert!((a.load + b.load).abs() < 1e-9);
        // Fy in phase: the left wheel at +F is the mirror image of the right wheel at −F.
        assert!(
            (a.left.toe - b.right.toe).abs() < 1e-9,
            "toe mirror at {}",
            a.load
        );
        assert!((a.left.camber - b.right.camber).abs() < 1e-9);
        assert!((a.left.wheel_center_delta.y + b.right.wheel_center_delta.y).abs() < 1e-10);
    }
    let max = kc.steps.last().expect("steps");
    assert!(
        max.left.toe.abs() > 1e-5,
        "bushings comply: toe {}",
        max.left.toe
    );
    // The compliance-steer gradient is the slope of the curve at zero load.
    let g = gradients(&design, AxlePosition::Front).expect("gradients");
    let steer = g
        .iter()
        .find(|g| g.name() == "compliance_steer_deg_per_kn")
        .expect("steer");
    let zero = n / 2;
    let slope = (kc.steps[zero + 1].left.toe - kc.steps[zero - 1].left.toe)
        / (kc.steps[zero + 1].load - kc.steps[zero - 1].load);
    let slope_deg_per_kn = slope.to_degrees() * 1e3;
    let gradient = steer.compliant.expect("finite");
    assert!(
        (gradient - slope_deg_per_kn).abs() < 0.02 * slope_deg_per_kn.abs() + 1e-6,
        "{gradient} vs the curve's {slope_deg_per_kn}"
    );
    assert_eq!(steer.kinematic, Some(0.0));
}

#[test]
fn a_subframe_on_very_stiff_mounts_is_no_subframe() {
    let base = bushed_saloon(1.0);
    let mut with_subframe = base.clone();
    let front = with_subframe.front.as_mut().expect("front");
    let lca_front = front.hardpoints.get(PointId::LcaFront).expect("point");
    let lca_rear = front.hardpoints.get(PointId::LcaRear).expect("point");
    front.hardpoints.set(
        PointId::SubframeFront,
        lca_front + glam::DVec3::new(0.05, -0.1, 0.0),
    );
    front.hardpoints.set(
        PointId::SubframeRear,
        lca_rear + glam::DVec3::new(-0.05, -0.1, 0.0),
    );
    front.compliance.subframe = Some(SubframeSpec {
        carries: vec![PointId::LcaFront, PointId::LcaRear],
        mounts: vec![PointId::SubframeFront, PointId::SubframeRear],
        elastic: None,
    });
    for mount in [PointId::SubframeFront, PointId::SubframeRear] {
        let mut spec = rubber(1e7);
        if let BushingForm::Axisymmetric { torsional, .. } = &mut spec.form {
            *torsional *= 1e7;
        }
        front.compliance.bushings.push((mount, spec));
    }
    front.compliance.bushings.sort_by_key(|(p, _)| *p);
    let plain = KcAxle::from_design(&base, AxlePosition::Front).expect("plain");
    let framed = KcAxle::from_design(&with_subframe, AxlePosition::Front).expect("subframe");
    let a = plain
        .run(KcTest::Lateral, &range(3000.0, 3.0))
        .expect("runs");
    let b = framed
        .run(KcTest::Lateral, &range(3000.0, 3.0))
        .expect("runs");
    for (p, q) in a.steps.iter().zip(&b.steps) {
        assert!(
            (p.left.toe - q.left.toe).abs() < 1e-7,
            "{} vs {}",
            p.left.toe,
            q.left.toe
        );
        assert!((p.left.camber - q.left.camber).abs() < 1e-7);
    }
    // And soft mounts change the answer.
    let mut soft = with_subframe.clone();
    for (p, spec) in &mut soft.front.as_mut().expect("front").compliance.bushings {
        if matches!(p, PointId::SubframeFront | PointId::SubframeRear) {
            *spec = rubber(0.5);
        }
    }
    let c = KcAxle::from_design(&soft, AxlePosition::Front)
        .expect("soft")
        .run(KcTest::Lateral, &range(3000.0, 3.0))
        .expect("runs");
    let last = |s: &hardpoint::compliance::KcSweep| s.steps.last().expect("step").left.toe;
    assert!((last(&c) - last(&a)).abs() > 1e-5, "soft mounts comply");
}

#[test]
fn the_bar_adds_the_ride_modules_roll_rate_in_the_roll_test() {
    let (_, design) = presets().into_iter().next().expect("saloon");
    let mut no_bar = design.clone();
    let front = no_bar.front.as_mut().expect("front");
    if let Some(e) = &mut front.elastics {
        e.arb = None;
    }
    let roll = |d: &Design| {
        let rig = KcAxle::rigid(d, AxlePosition::Front).expect("rig");
        let s = rig.run(KcTest::Roll, &range(0.001, 1.0)).expect("runs");
        s.steps[1].roll_stiffness.expect("roll test")
    };
    let with = roll(&design);
    let without = roll(&no_bar);
    // The ride module: K_φ,arb = K_θ (MR t / ℓ)², t the static track at the contact patches.
    let arb = design
        .front
        .as_ref()
        .and_then(|a| a.elastics?.arb)
        .expect("bar");
    let k_theta = common::torsional_rate(&arb.bar);
    let track = axle(&design, AxlePosition::Front).static_track();
    let linkage = arb.linkage.expect("a bar given by its ratios");
    let expected = k_theta * (linkage.motion_ratio * track / linkage.lever_arm).powi(2);
    // The bar acts on the wheel centres, the rig moves the pads: the same travel to within
    // the wheel centre's rate per pad travel (1 − O(camber × camber gain × R)).
    assert!(
        ((with - without) - expected).abs() < 2e-3 * expected,
        "bar adds {} N·m/rad, the ride module says {expected}",
        with - without
    );
}

#[test]
fn the_work_of_the_lateral_load_is_the_energy_stored() {
    // No spring preload (static load 0): the bushings start unloaded, so the work of Fy along
    // the contact patches' path equals the elastic energy stored (trapezoid rule, fine steps).
    let design = bushed_saloon(1.0);
    let rig = KcAxle::from_design(&design, AxlePosition::Front).expect("rig");
    let s = rig
        .run(
            KcTest::Lateral,
            &SweepRange {
                from: 0.0,
                to: 2000.0,
                step: 20.0,
            },
        )
        .expect("runs");
    let mut work = 0.0;
    for pair in s.steps.windows(2) {
        for (a, b) in [
            (&pair[0].left, &pair[1].left),
            (&pair[0].right, &pair[1].right),
        ] {
            let f = 0.5 * (pair[0].load + pair[1].load);
            work += f * (b.contact_patch.y - a.contact_patch.y);
        }
    }
    let stored = rig
        .elastic_energy_at(KcTest::Lateral, 2000.0)
        .expect("solves")
        - rig.elastic_energy_at(KcTest::Lateral, 0.0).expect("solves");
    assert!(stored > 0.0);
    assert!(
        (work - stored).abs() < 1e-3 * stored,
        "work {work} J, stored {stored} J"
    );
}

#[test]
fn bad_compliance_data_is_an_error_naming_it() {
    let (_, mut design) = presets().into_iter().next().expect("saloon");
    for axle in [design.front.as_mut(), design.rear.as_mut()]
        .into_iter()
        .flatten()
    {
        axle.compliance = Default::default();
    }
    let text = hardpoint::io::write_design(&design);
    let with = |extra: &str| format!("{text}\n{extra}\n");
    let cases = [
        (
            "[front.bushings.lca_outer]\nradial_n_per_mm = 1\naxial_n_per_mm = 1\nconical_nm_per_deg = 1\ntorsional_nm_per_deg = 1",
            "front.bushings.lca_outer",
            "no joint of this axle",
        ),
        (
            "[front.bushings.lca_front]\nradial_n_per_mm = 0\naxial_n_per_mm = 1\nconical_nm_per_deg = 1\ntorsional_nm_per_deg = 1",
            "front.bushings.lca_front.radial_n_per_mm",
            "outside",
        ),
        (
            "[front.bushings.lca_front]\nradial_n_per_mm = 5\naxial_n_per_mm = 1",
            "front.bushings.lca_front",
            "expected",
        ),
        (
            "[front.subframe]\ncarries = [\"lca_front\"]\nmounts = [\"subframe_front\"]",
            "front.bushings.subframe_front",
            "needs a bushing",
        ),
        (
            "[front.subframe]\ncarries = [\"lca_outer\"]\nmounts = [\"subframe_front\"]",
            "front.subframe.carries",
            "not on the body",
        ),
        (
            "[front.kc]\nrack_on = \"subframe\"",
            "front.kc.rack_on",
            "no [subframe]",
        ),
    ];
    for (extra, key, says) in cases {
        let err = hardpoint::io::parse_design(&with(extra))
            .expect_err(extra)
            .to_string();
        assert!(
            err.contains(key) && err.contains(says) && err.contains("line "),
            "{extra}: {err}"
        );
    }
}

#[test]
fn compliance_data_round_trips_through_the_design_file() {
    let mut design = bushed_saloon(1.0);
    let front = design.front.as_mut().expect("front");
    front.compliance.static_load = 4200.0;
    front.compliance.bushings.push((
        PointId::TierodInner,
        BushingSpec {
            form: BushingForm::Orthotropic {
                frame_x: glam::DVec3::X,
                frame_y: glam::DVec3::new(0.0, 0.8, 0.6),
                translational: [1.5e6, 5e6, 5e6],
                rotational: [100.0, 1400.0, 1400.0],
            },
            curves: [
                None,
                Some(vec![
                    (-0.006, -20000.0),
                    (-0.002, -9000.0),
                    (0.0, 0.0),
                    (0.002, 9000.0),
                    (0.006, 20000.0),
                ]),
                None,
                None,
                None,
                None,
            ],
        },
    ));
    front.compliance.bushings.sort_by_key(|(p, _)| *p);
    let text = hardpoint::io::write_design(&design);
    let back = hardpoint::io::parse_design(&text).expect("reads back");
    let (a, b) = (
        &design.front.as_ref().expect("f").compliance,
        &back.front.as_ref().expect("f").compliance,
    );
    assert_eq!(a.static_load, b.static_load);
    assert_eq!(a.bushings.len(), b.bushings.len());
    for ((pa, sa), (pb, sb)) in a.bushings.iter().zip(&b.bushings) {
        assert_eq!(pa, pb);
        assert_eq!(
            sa.curves.iter().filter(|c| c.is_some()).count(),
            sb.curves.iter().filter(|c| c.is_some()).count()
        );
    }
    // The written design is read back to the same numbers to 1e-12 relative.
    assert_eq!(hardpoint::io::write_design(&back), text);
}

#[test]
fn the_handling_model_takes_each_axles_compliance_from_the_rig() {
    use hardpoint::analysis::{Analysis, AnalysisSettings, handling_model, rigid_handling_model};
    use hardpoint::compliance::handling_compliance;
    let design = bushed_saloon(1.0);
    let analysis = Analysis::compute(&design, &AnalysisSettings::default());
    let speed = 100.0 / 3.6;
    let rigid = rigid_handling_model(&design, &analysis, speed).expect("rigid");
    let compliant = handling_model(&design, &analysis, speed).expect("compliant");
    let h = design.vehicle.handling.expect("handling data");
    let mut roll = 0.0;
    for (position, r, c) in [
        (AxlePosition::Front, rigid.front, compliant.front),
        (AxlePosition::Rear, rigid.rear, compliant.rear),
    ] {
        let kc = handling_compliance(&design, position)
            .expect("rig")
            .expect("compliant axle");
        // F = C₀(α − e F) + 2 C_γ k F  ⇒  C = C₀ / (1 + C₀ e − 2 C_γ k).
        let c0 = r.cornering_stiffness;
        let expected = c0 / (1.0 + c0 * kc.steer - 2.0 * h.camber_stiffness * kc.camber);
        assert!(
            (c.cornering_stiffness - expected).abs() < 1e-9 * expected,
            "{position:?}"
        );
        assert!(
            (c.cornering_stiffness - c0).abs() > 1e-3 * c0,
            "the bushings matter"
        );
        roll += kc.roll_stiffness;
        // The steer figure is half the left wheel's compliance steer per wheel force.
        let g = gradients(&design, position).expect("gradients");
        let steer = g[0].compliant.expect("finite").to_radians() / 1e3;
        assert!((kc.steer - 0.5 * steer).abs() < 1e-12 * steer.abs().max(1e-9));
    }
    assert!((compliant.roll_stiffness - roll).abs() < 1e-9 * roll);
    // Without bushings both models are the same one.
    let mut plain = design.clone();
    for axle in [plain.front.as_mut(), plain.rear.as_mut()]
        .into_iter()
        .flatten()
    {
        axle.compliance.bushings.clear();
    }
    let analysis = Analysis::compute(&plain, &AnalysisSettings::default());
    assert_eq!(
        handling_model(&plain, &analysis, speed).expect("model"),
        rigid_handling_model(&plain, &analysis, speed).expect("model")
    );
}

#[test]
fn perturbed_designs_and_absurd_rates_give_results_or_failures_never_a_panic() {
    // Every preset with bushings, hardpoints moved ±20 mm and every rate scaled by 1e-4 to 1e4:
    // the rig is built or refuses with a message; a test holds or stops short with the load
    // where it failed; nothing panics and every result is finite.
    let mut rng = common::Rng(11);
    let mut stopped = 0;
    let mut runs = 0;
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            if design
                .axle(position)
                .is_none_or(|a| a.compliance.is_rigid())
            {
                continue;
            }
            for _ in 0..6 {
                let mut d = rng.perturbed(&design, position, 0.02);
                let scale = 10f64.powf(4.0 * rng.symmetric());
                let axle = d.axle_mut(position).expect("axle");
                for (_, spec) in &mut axle.compliance.bushings {
                    if let BushingForm::Axisymmetric {
                        radial,
                        axial,
                        conical,
                        torsional,
                        ..
                    } = &mut spec.form
                    {
                        *radial *= scale;
                        *axial *= scale;
                        *conical *= scale;
                        *torsional *= scale;
                    }
                }
                let Ok(rig) = KcAxle::from_design(&d, position) else {
                    continue;
                };
                for test in [KcTest::Lateral, KcTest::Roll] {
                    let range = test.default_range();
                    let coarse = SweepRange {
                        step: range.step * 6.0,
                        ..range
                    };
                    let s = rig.run(test, &coarse).expect("range");
                    runs += 1;
                    stopped += usize::from(!s.failures.is_empty());
                    for step in &s.steps {
                        assert!(
                            step.left.toe.is_finite() && step.left.camber.is_finite(),
                            "{name}"
                        );
                        assert!(step.left.vertical_force.is_finite());
                    }
                    for pair in s.steps.windows(2) {
                        assert!(pair[1].load > pair[0].load, "{name}: loads in order");
                    }
                }
            }
        }
    }
    assert!(runs > 40, "{runs} runs");
    assert!(
        stopped < runs,
        "most runs hold: {stopped} of {runs} stopped"
    );
}

#[test]
fn the_deflected_pose_is_the_kinematic_one_when_rigid_and_scales_with_the_exaggeration() {
    let (_, design) = presets().into_iter().next().expect("saloon");
    let rigid = KcAxle::rigid(&design, AxlePosition::Front).expect("rig");
    let travel = 0.04;
    let corners = rigid
        .posed_at(KcTest::Vertical, travel, 1.0)
        .expect("holds");
    // The kinematic corner at the same contact-patch travel, posed.
    let model = axle(&design, AxlePosition::Front);
    let kin = sweep(
        &model,
        Motion::Bump,
        0.0,
        40.0,
        40.0,
        TravelReference::ContactPatch,
    );
    let step = kin.steps.last().expect("step");
    let left = model.left().posed(&step.state.left);
    for p in &left.points {
        let rig = corners[0]
            .points
            .iter()
            .find(|q| q.id == p.id)
            .expect("same points");
        assert!((rig.position - p.position).length() < 1e-9, "{}", p.id);
    }
    assert_eq!(corners[0].points.len(), left.points.len());
    assert!((corners[0].contact_patch - left.contact_patch).length() < 1e-9);
    assert!((corners[0].wheel_center - left.wheel_center).length() < 1e-9);
    // Exaggerated: every point's displacement ×10.
    let bushed = bushed_saloon(1.0);
    let rig = KcAxle::from_design(&bushed, AxlePosition::Front).expect("rig");
    let once = rig.posed_at(KcTest::Lateral, 2000.0, 1.0).expect("holds");
    let ten = rig.posed_at(KcTest::Lateral, 2000.0, 10.0).expect("holds");
    let design_points = bushed.front.as_ref().expect("front").hardpoints.clone();
    let mut moved = 0;
    for (a, b) in once[0].points.iter().zip(&ten[0].points) {
        let d = design_points.get(a.id).expect("design point");
        assert!(
            ((b.position - d) - (a.position - d) * 10.0).length() < 1e-12,
            "{}",
            a.id
        );
        moved += usize::from((a.position - d).length() > 1e-5);
    }
    assert!(
        moved > 3,
        "the lateral load moves the bushed corner: {moved} points"
    );
}

#[test]
fn a_spring_with_a_free_length_settles_the_axle_where_it_carries_the_static_load() {
    let design = bushed_saloon(1.0);
    let rigid_preload_rig = KcAxle::rigid(&design, AxlePosition::Front).expect("rig");
    let at_design = rigid_preload_rig
        .run(KcTest::Vertical, &range(0.001, 1.0))
        .expect("runs");
    let load = design.front.as_ref().expect("front").compliance.static_load;
    let zero = &at_design.steps[1];
    assert!(
        (zero.left.vertical_force - load).abs() < 1e-6,
        "preloaded: the static load at design"
    );
    // The same spring given the free length that its preload implies: the same static state.
    let front = design.front.as_ref().expect("front");
    let (upper, lower) = (
        front.hardpoints.get(PointId::SpringUpper).expect("spring"),
        front.hardpoints.get(PointId::SpringLower).expect("spring"),
    );
    let k = match front.elastics.and_then(|e| e.spring) {
        Some(hardpoint::kinematics::SpringSpec::AtSpring(k)) => k,
        _ => panic!("a spring rate"),
    };
    let model = axle(&design, AxlePosition::Front);
    let mr = common::design_step(&model, TravelReference::ContactPatch)
        .metrics
        .left
        .spring_motion_ratio
        .expect("motion ratio");
    let free = (upper - lower).length() + load / mr / k;
    let mut with_free = design.clone();
    with_free
        .front
        .as_mut()
        .expect("front")
        .elastics
        .as_mut()
        .expect("elastics")
        .spring_free_length = Some(free);
    let rig = KcAxle::rigid(&with_free, AxlePosition::Front).expect("rig");
    let s = rig.run(KcTest::Vertical, &range(0.001, 1.0)).expect("runs");
    assert!(
        (s.steps[1].left.wheel_center_delta.z).abs() < 1e-9,
        "settles at the design position"
    );
    // A spring a fifth softer with the same free length: the car sinks until it carries the
    // load, and the pad force there is the static load.
    let mut soft = with_free.clone();
    if let Some(e) = soft.front.as_mut().and_then(|a| a.elastics.as_mut()) {
        e.spring = Some(hardpoint::kinematics::SpringSpec::AtSpring(0.8 * k));
    }
    let rig = KcAxle::rigid(&soft, AxlePosition::Front).expect("rig");
    let s = rig.run(KcTest::Vertical, &range(0.001, 1.0)).expect("runs");
    let rest = &s.steps[1];
    assert!(
        (rest.left.vertical_force - load).abs() < 1e-5,
        "{}",
        rest.left.vertical_force
    );
    assert!(
        rest.left.wheel_center_delta.z > 0.01,
        "the wheel sits higher in the body: {}",
        rest.left.wheel_center_delta.z
    );
    // The design file keeps the free length.
    let back = hardpoint::io::parse_design(&hardpoint::io::write_design(&soft)).expect("reads");
    assert_eq!(
        back.front
            .expect("front")
            .elastics
            .expect("e")
            .spring_free_length
            .map(|f| (f * 1e9).round()),
        Some((free * 1e9).round())
    );
}

#[test]
fn a_top_mount_bushing_makes_the_piston_rod_a_part() {
    let (_, hatchback) = presets()
        .into_iter()
        .find(|(n, _)| *n == "hatchback")
        .expect("hatchback");
    let with_mount = |spec: BushingSpec| {
        let mut d = hatchback.clone();
        let front = d.front.as_mut().expect("front");
        front.compliance.bushings.push((PointId::StrutTop, spec));
        front.compliance.bushings.sort_by_key(|(p, _)| *p);
        d
    };
    // A top mount rigid in translation and free to tilt (the ideal spherical top mount; its
    // torsion about the strut holds the rod's spin): the rig without it.
    let per_deg = 180.0 / std::f64::consts::PI;
    let stiff = with_mount(BushingSpec {
        form: BushingForm::Axisymmetric {
            radial: 6e12,
            axial: 9e11,
            conical: 1e-6 * per_deg,
            torsional: 3.0 * per_deg,
            axis: None,
        },
        curves: Default::default(),
    });
    let without = KcAxle::from_design(&hatchback, AxlePosition::Front).expect("rig");
    let rigid_mount = KcAxle::from_design(&stiff, AxlePosition::Front).expect("rig");
    let (a, b) = (
        without
            .run(KcTest::Lateral, &range(3000.0, 3.0))
            .expect("runs"),
        rigid_mount
            .run(KcTest::Lateral, &range(3000.0, 3.0))
            .expect("runs"),
    );
    assert!(a.failures.is_empty() && b.failures.is_empty());
    for (p, q) in a.steps.iter().zip(&b.steps) {
        assert!(
            (p.left.camber - q.left.camber).abs() < 1e-7,
            "{} {}",
            p.left.camber,
            q.left.camber
        );
        assert!((p.left.toe - q.left.toe).abs() < 1e-7);
    }
    // A soft one lets the strut top move: more camber under the lateral load.
    let soft = KcAxle::from_design(&with_mount(rubber(0.3)), AxlePosition::Front).expect("rig");
    let c = soft
        .run(KcTest::Lateral, &range(3000.0, 3.0))
        .expect("runs");
    let swing = |s: &hardpoint::compliance::KcSweep| {
        s.steps.last().expect("s").left.camber - s.steps.first().expect("s").left.camber
    };
    assert!(
        swing(&c).abs() > swing(&a).abs() * 1.05,
        "{} vs {}",
        swing(&c),
        swing(&a)
    );
    // And the design file takes it.
    let back = hardpoint::io::parse_design(&hardpoint::io::write_design(&stiff)).expect("reads");
    assert!(
        back.front
            .expect("front")
            .compliance
            .bushing(PointId::StrutTop)
            .is_some()
    );
}

/// The Formula Student car without springs' free lengths (no preload: the rig's stiffness is
/// then the springs' alone, with no geometric term from a preload).
fn formula_student_unloaded() -> Design {
    let (_, mut design) = presets()
        .into_iter()
        .find(|(n, _)| n.contains("formula"))
        .expect("preset");
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        if let Some(e) = design.axle_mut(position).and_then(|a| a.elastics.as_mut()) {
            e.spring_free_length = None;
        }
    }
    design
}

#[test]
fn a_pushrod_car_on_the_rig_has_the_wheel_rate_of_its_spring_and_heave_spring() {
    // Statics by virtual work, per contact-patch travel z with both pads together: the coil's
    // rate k through its motion ratio m = −dL/dz, and the heave spring's k_h shared by the two
    // wheels, k_h m_h² / 2 with m_h = −dL_h/dz; the bar is not twisted. Both ratios here are
    // central differences of lengths in a kinematic sweep, not the program's rates.
    let design = formula_student_unloaded();
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let rig = KcAxle::rigid(&design, position).expect("rig with rockers");
        let kc = rig.run(KcTest::Vertical, &range(1e-4, 1.0)).expect("runs");
        let force = |k: usize| kc.steps[k].left.vertical_force;
        let rate = (force(2) - force(0)) / 2e-4;
        let model = axle(&design, position);
        let bump = sweep(
            &model,
            Motion::Bump,
            -0.1,
            0.1,
            0.1,
            TravelReference::ContactPatch,
        );
        let posed = |k: usize| model.left().posed(&bump.steps[k].state.left);
        let spring = |k: usize| {
            let (upper, lower) = posed(k).spring.expect("spring");
            (upper - lower).length()
        };
        let m = (spring(0) - spring(2)) / 2e-4;
        let a = design.axle(position).expect("axle");
        let e = a.elastics.expect("elastics");
        let k = match e.spring {
            Some(hardpoint::kinematics::SpringSpec::AtSpring(k)) => k,
            other => panic!("{other:?}"),
        };
        let mut expected = k * m * m;
        if let Some(k_h) = e.heave_rate {
            // Both heave ends move alike in heave: the spring between them shortens by
            // twice one end's motion along it.
            let heave = |k: usize| {
                let left = posed(k).heave_end.expect("heave end");
                let right = glam::DVec3::new(left.x, -left.y, left.z);
                (left - right).length()
            };
            let m_h = (heave(0) - heave(2)) / 2e-4;
            expected += k_h * m_h * m_h / 2.0;
        }
        assert!(
            (rate - expected).abs() < 1e-6 * expected,
            "{position:?}: the rig's {rate} N/m, by hand {expected} N/m"
        );
    }
}

#[test]
fn the_heave_spring_adds_nothing_to_the_rigs_roll_stiffness() {
    let design = formula_student_unloaded();
    let roll = |d: &Design| {
        let rig = KcAxle::rigid(d, AxlePosition::Front).expect("rig");
        let s = rig.run(KcTest::Roll, &range(1e-4, 1.0)).expect("runs");
        s.steps[1].roll_stiffness.expect("roll test")
    };
    let with = roll(&design);
    let mut stiffer = design.clone();
    if let Some(e) = stiffer.front.as_mut().and_then(|a| a.elastics.as_mut()) {
        e.heave_rate = e.heave_rate.map(|k| 10.0 * k);
    }
    let ten_times = roll(&stiffer);
    assert!(
        (with - ten_times).abs() < 1e-6 * with,
        "roll stiffness {with} vs {ten_times} with a heave spring ten times stiffer"
    );
    // And the rig's roll stiffness is the ride model's springs and bar. The ride model's
    // rates are per wheel-centre travel, the rig moves the pads: per contact-patch travel they
    // scale by (dz_wc/dz_cp)², here 1 − 0.8 % (the patch rises against the wheel centre by
    // R sin γ dγ/dz as the camber changes), read off a contact-patch sweep.
    let analysis = hardpoint::analysis::Analysis::compute(
        &design,
        &hardpoint::analysis::AnalysisSettings::default(),
    );
    let (mass, elastics, geometry) =
        hardpoint::analysis::ride_inputs(&design, &analysis).expect("ride inputs");
    let ride = hardpoint::ride::ride_report(
        &mass,
        [&elastics[0], &elastics[1]],
        [&geometry[0], &geometry[1]],
    )
    .expect("ride");
    let model = axle(&design, AxlePosition::Front);
    let bump = sweep(
        &model,
        Motion::Bump,
        -0.1,
        0.1,
        0.1,
        TravelReference::ContactPatch,
    );
    let wc = |k: usize| bump.steps[k].metrics.left.wheel_center.z;
    let per_patch = (wc(2) - wc(0)) / 2e-4;
    let expected =
        (ride.front.roll_rate_springs + ride.front.roll_rate_arb) * per_patch * per_patch;
    assert!(
        (with - expected).abs() < 1e-3 * expected,
        "rig {with} N·m/rad, ride model {expected}"
    );
}

#[test]
fn the_rig_settles_a_pushrod_car_where_the_ride_height_solve_puts_it() {
    // Two independent statics: the set-up's pushrod solve (virtual work through the kinematic
    // motion ratio) and the rig's equilibrium of the whole mechanism, springs of known free
    // length carrying the sprung weight from the car's mass. After the solve for a ride
    // height H the rig's rest position is the wheel at travel −H.
    let (_, design) = presets()
        .into_iter()
        .find(|(n, _)| n.contains("formula"))
        .expect("preset");
    for height_mm in [0.0, 6.0] {
        let (_, solved) = hardpoint::kinematics::setup::solve_ride_height(
            &design,
            AxlePosition::Front,
            height_mm * 1e-3,
        )
        .expect("solves");
        let mut set_up = design.clone();
        set_up.front = Some(solved);
        let rig = KcAxle::rigid(&set_up, AxlePosition::Front).expect("rig");
        let s = rig.run(KcTest::Vertical, &range(1e-3, 1.0)).expect("runs");
        // The ground (the pad) sits H below the patch's design height: the body H above it.
        let design_patch = common::design_step(
            &axle(&set_up, AxlePosition::Front),
            TravelReference::ContactPatch,
        )
        .metrics
        .left
        .contact_patch
        .z;
        let rest = s.steps[1].left.contact_patch.z - design_patch;
        assert!(
            (rest + height_mm * 1e-3).abs() < 1e-7,
            "ride height {height_mm} mm: the rig rests with the ground {} mm off",
            rest * 1e3
        );
    }
}

#[test]
fn a_torsion_bar_is_refused_on_the_rig_by_name() {
    let mut design = formula_student_unloaded();
    let front = design.front.as_mut().expect("front");
    front.hardpoints.remove(PointId::SpringLower);
    front.hardpoints.remove(PointId::SpringUpper);
    if let Some(e) = front.elastics.as_mut() {
        e.spring = Some(hardpoint::kinematics::SpringSpec::TorsionBar(80.0));
    }
    let err = KcAxle::rigid(&design, AxlePosition::Front).expect_err("refused");
    assert!(
        matches!(err, hardpoint::compliance::KcError::Unsupported { what, .. } if what.contains("torsion bar")),
        "{err}"
    );
    // The rear, a pullrod with its coil-over, builds.
    KcAxle::rigid(&design, AxlePosition::Rear).expect("pullrod rear on the rig");
}

/// The pad's vertical force per newton of the braking (or traction) load on the left wheel, by
/// central difference of two rig equilibria at ±`f` N.
fn vertical_force_rate(rig: &KcAxle, test: KcTest, f: f64) -> f64 {
    let s = rig
        .run(
            test,
            &SweepRange {
                from: -f,
                to: f,
                step: f,
            },
        )
        .expect("runs");
    assert!(s.failures.is_empty(), "{:?}", s.failures);
    let (lo, hi) = (&s.steps[0], &s.steps[2]);
    (hi.left.vertical_force - lo.left.vertical_force) / (hi.load - lo.load)
}

#[test]
fn braking_on_the_rig_reacts_through_the_side_view_instant_centre() {
    // With the pad held and every joint rigid, the knuckle has one freedom (travel) that the
    // pad fixes, so the spring's force stays put and virtual work over that freedom gives
    // ΔF_z v_z + F_x v_x = 0, v the velocity of the knuckle's point at the reaction point: at
    // the contact patch for a braking force (the wheel locked to the knuckle carries the
    // brake torque), at the wheel centre for traction through half shafts. From the SVIC
    // (CONVENTIONS.md): −v_x/v_z = (z_svic − z_rp)/(x_svic − x_rp) = −tan θ, the anti-dive
    // angle from that reaction point. Both axles of every preset, the saloon's front on
    // 1e9-stiff rubber too.
    let mut cases: Vec<(String, Design, AxlePosition, bool)> = Vec::new();
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            if design.axle(position).is_some() {
                cases.push((name.to_string(), design.clone(), position, true));
            }
        }
    }
    cases.push((
        "stiff saloon".into(),
        bushed_saloon(1e9),
        AxlePosition::Front,
        false,
    ));
    for (name, mut design, position, rigid) in cases {
        if let Some(e) = design.axle_mut(position).and_then(|a| a.elastics.as_mut()) {
            e.spring_free_length = None;
        }
        let rig = if rigid {
            KcAxle::rigid(&design, position)
        } else {
            KcAxle::from_design(&design, position)
        }
        .expect("on the rig");
        let model = axle(&design, position);
        let kinematic = sweep(
            &model,
            Motion::Bump,
            -1.0,
            1.0,
            1.0,
            TravelReference::ContactPatch,
        );
        let at = kinematic.design_step().expect("design").metrics.left;
        let (x_ic, z_ic) = at.svic.expect("an SVIC");
        let cp = at.contact_patch;
        let wc = at.wheel_center;
        let braking = vertical_force_rate(&rig, KcTest::Braking, 50.0);
        let expected = (z_ic - cp.z) / (x_ic - cp.x);
        assert!(
            (braking - expected).abs() < 2e-4 * (1.0 + expected.abs()),
            "{name} {position:?}: braking dFz/dFx {braking}, the SVIC's −tan θ {expected}"
        );
        // Traction at the wheel centre: v_wc = v_cp − ω × (cp − wc), with ω_y / v_z =
        // 1 / (x_svic − x_cp) from the SVIC and ω_z / v_z = −d(toe)/dz (toe + in, left wheel).
        let (omega_y, omega_z) = (1.0 / (x_ic - cp.x), -at.bump_steer);
        let r = cp - wc;
        let vx_per_vz = -expected - omega_y * r.z + omega_z * r.y;
        let traction = vertical_force_rate(&rig, KcTest::Traction, 50.0);
        assert!(
            (traction + vx_per_vz).abs() < 2e-4 * (1.0 + vx_per_vz.abs()),
            "{name} {position:?}: traction dFz/dFx {traction}, geometry {}",
            -vx_per_vz
        );
        assert!(
            (braking - traction).abs() > 0.01,
            "{name} {position:?}: braking and traction alike ({braking})"
        );
    }
}
