//! Metrics derived by hand from the hardpoints, on real (3D) designs and on mechanisms whose
//! answer is known in closed form: the steer-axis family on every preset at design position,
//! anti-dive/anti-squat and the side-view instant centre of a pure side-view swing arm (both
//! reaction points, half shafts), and a five-link laid out as a double wishbone.

mod common;

use common::{assert_near, axle, presets, sweep};
use glam::DVec3;
use hardpoint::kinematics::PointId;
use hardpoint::kinematics::{
    AxleDesign, AxlePosition, Brakes, Design, Drive, Hardpoints, LowerMount, Motion, Topology,
    TravelReference,
};

const WC: TravelReference = TravelReference::WheelCentre;

/// The spin axis from static camber γ and toe δ as CONVENTIONS.md writes it, and the contact
/// patch cp = wc + R unit(s_z s − e_z).
fn design_wheel(axle: &AxleDesign) -> (DVec3, DVec3, DVec3) {
    let (g, d) = (axle.wheel.static_camber, axle.wheel.static_toe);
    let s = DVec3::new(d.sin() * g.cos(), d.cos() * g.cos(), -g.sin());
    let wc = axle
        .hardpoints
        .get(PointId::WheelCenter)
        .expect("wheel centre");
    let cp = wc + (s * s.z - DVec3::Z).normalize() * axle.wheel.tyre_loaded_radius;
    (s, wc, cp)
}

#[test]
fn steer_axis_metrics_at_design_position_follow_from_the_hardpoints_on_every_preset() {
    let mut checked = 0;
    for (name, design) in presets() {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            let Some(axle_design) = design.axle(position) else {
                continue;
            };
            let points = &axle_design.hardpoints;
            // The steer axis by CONVENTIONS.md: ball joints (DW), lower joint to top mount
            // (MacPherson); a five-link's is kinematic (screw axis), not checked here.
            let (lower, upper) = match axle_design.topology {
                Topology::DoubleWishbone => (PointId::LcaOuter, PointId::UcaOuter),
                Topology::MacPherson => (PointId::LcaOuter, PointId::StrutTop),
                Topology::FiveLink => continue,
            };
            let (l, u) = (points.get(lower).expect("l"), points.get(upper).expect("u"));
            let (s, wc, cp) = design_wheel(axle_design);
            let model = axle(&design, position);
            let step = *sweep(&model, Motion::Bump, -10.0, 10.0, 10.0, WC)
                .design_step()
                .expect("design row");
            let m = step.metrics.left;
            let what = |metric: &str| format!("{name} {}: {metric}", position.name());
            // The design row reads back the static angles exactly.
            assert_near(
                m.camber,
                axle_design.wheel.static_camber,
                1e-15,
                &what("camber"),
            );
            assert_near(m.toe, axle_design.wheel.static_toe, 1e-15, &what("toe"));
            assert_near(
                m.contact_patch.distance(cp),
                0.0,
                1e-12,
                &what("contact patch"),
            );
            // Side view: caster + when the top is rearward; front view: KPI + when inboard.
            let rise = u.z - l.z;
            assert_near(
                m.caster.expect("caster"),
                ((l.x - u.x) / rise).atan(),
                1e-12,
                &what("caster"),
            );
            assert_near(
                m.kpi.expect("kpi"),
                ((l.y - u.y) / rise).atan(),
                1e-12,
                &what("kpi"),
            );
            // Ground intercept: the axis at the contact patch's height.
            let at = |z: f64| l + (u - l) * ((z - l.z) / rise);
            let ground = at(cp.z);
            assert_near(
                m.scrub_radius.expect("scrub"),
                cp.y - ground.y,
                1e-12,
                &what("scrub"),
            );
            let trail = ground.x - cp.x;
            assert_near(
                m.caster_trail.expect("trail"),
                trail,
                1e-12,
                &what("caster trail"),
            );
            let caster = ((l.x - u.x) / rise).atan();
            assert_near(
                m.mechanical_trail.expect("mech trail"),
                trail * caster.cos(),
                1e-12,
                &what("mechanical trail"),
            );
            assert_near(
                m.kingpin_offset.expect("offset"),
                wc.y - at(wc.z).y,
                1e-12,
                &what("kingpin offset"),
            );
            let _ = s;
            checked += 1;
        }
    }
    assert!(checked >= 3, "{checked} axles checked");
}

/// A five-link whose knuckle can only turn about the axis parallel to Y through `pivot`
/// (x, z): three links meet at a knuckle point on that axis (a spherical joint) and two at a
/// second one (holding the axis): a pure side-view swing arm. Wheel centre at X = x_wc.
fn swing_arm(
    position: AxlePosition,
    pivot: (f64, f64),
    x_wc: f64,
    brakes: Brakes,
    drive: Drive,
) -> Design {
    let (xp, zp) = pivot;
    let a = DVec3::new(xp, 0.55, zp);
    let b = DVec3::new(xp, 0.75, zp);
    let mut hardpoints = Hardpoints::default();
    let links = [
        (a + DVec3::new(0.30, -0.10, 0.00), a),
        (a + DVec3::new(0.00, -0.25, 0.05), a),
        (a + DVec3::new(0.05, 0.00, 0.30), a),
        (b + DVec3::new(0.30, 0.00, 0.05), b),
        (b + DVec3::new(0.00, 0.00, -0.30), b),
    ];
    for ((inner, outer), n) in links.iter().zip(1u8..) {
        let (inner_id, outer_id) = PointId::link(n).expect("link 1 to 5");
        hardpoints.set(inner_id, *inner);
        hardpoints.set(outer_id, *outer);
    }
    hardpoints.set(PointId::WheelCenter, DVec3::new(x_wc, 0.78, 0.30));
    let mut design = common::double_wishbone(&[]);
    let axle = AxleDesign {
        topology: Topology::FiveLink,
        brakes,
        drive,
        steer_link: Some(5),
        spring_lower_on: LowerMount::Knuckle,
        damper_lower_on: LowerMount::Knuckle,
        actuation: Default::default(),
        hardpoints,
        ..design.front.clone().expect("template")
    };
    match position {
        AxlePosition::Front => design.front = Some(axle),
        AxlePosition::Rear => {
            design.front = None;
            design.rear = Some(axle);
            design.vehicle.front_drive_fraction = 0.0;
        }
    }
    design
}

#[test]
fn a_side_view_swing_arm_puts_the_svic_at_its_pivot_and_gives_anti_geometry_from_the_slope() {
    let (l, h) = (2.6, 0.5);
    // Front: pivot 0.4 m behind the wheel, 0.35 m up; outboard brakes react at the contact
    // patch, inboard ones at the wheel centre: tan θ = rise / run toward the other axle.
    for brakes in [Brakes::Outboard, Brakes::Inboard] {
        let design = swing_arm(AxlePosition::Front, (-0.4, 0.35), 0.0, brakes, Drive::None);
        let model = axle(&design, AxlePosition::Front);
        let share = design.vehicle.front_brake_fraction;
        for s in &sweep(&model, Motion::Bump, -40.0, 40.0, 20.0, WC).steps {
            let m = &s.metrics.left;
            let (x, z) = m.svic.expect("side-view instant centre");
            assert_near(x, -0.4, 1e-9, "SVIC x is the pivot");
            assert_near(z, 0.35, 1e-9, "SVIC z is the pivot");
            assert!(m.fvic.is_err(), "no front-view rotation: FVIC at infinity");
            let reaction = match brakes {
                Brakes::Outboard => m.contact_patch,
                Brakes::Inboard => m.wheel_center,
            };
            let tan_theta = (0.35 - reaction.z) / (reaction.x - -0.4);
            assert_near(
                m.anti_brake.expect("anti-dive"),
                share * tan_theta * l / h,
                1e-9,
                &format!("anti-dive, {brakes:?} brakes, at {} m", s.input),
            );
            assert_near(
                m.svsa.expect("svsa"),
                m.contact_patch.x - -0.4,
                1e-9,
                "SVSA: patch to pivot, + toward the rear axle",
            );
        }
    }
    // Rear with half shafts: drive reacts at the wheel centre; pivot 0.5 m ahead, 0.32 m up.
    let x_rear = -l;
    let design = swing_arm(
        AxlePosition::Rear,
        (x_rear + 0.5, 0.32),
        x_rear,
        Brakes::Outboard,
        Drive::HalfShaft,
    );
    let model = axle(&design, AxlePosition::Rear);
    for s in &sweep(&model, Motion::Bump, -40.0, 40.0, 20.0, WC).steps {
        let m = &s.metrics.left;
        let wc = m.wheel_center;
        let tan_theta = (0.32 - wc.z) / ((x_rear + 0.5) - wc.x);
        assert_near(
            m.anti_drive.expect("anti-squat"),
            tan_theta * l / h,
            1e-9,
            &format!("anti-squat at {} m", s.input),
        );
        let cp = m.contact_patch;
        let brake_share = 1.0 - design.vehicle.front_brake_fraction;
        assert_near(
            m.anti_brake.expect("anti-lift"),
            brake_share * (0.32 - cp.z) / ((x_rear + 0.5) - cp.x) * l / h,
            1e-9,
            "anti-lift at the contact patch",
        );
    }
}

#[test]
fn a_five_link_laid_out_as_a_double_wishbone_gives_the_double_wishbones_numbers() {
    let (_, saloon) = presets().into_iter().next().expect("saloon");
    let dw = saloon.front.clone().expect("front");
    let p = |n: PointId| dw.hardpoints.get(n).expect("point");
    let mut hardpoints = Hardpoints::default();
    for ((inner, outer), n) in [
        (PointId::LcaFront, PointId::LcaOuter),
        (PointId::LcaRear, PointId::LcaOuter),
        (PointId::UcaFront, PointId::UcaOuter),
        (PointId::UcaRear, PointId::UcaOuter),
        (PointId::TierodInner, PointId::TierodOuter),
    ]
    .into_iter()
    .zip(1u8..)
    {
        let (inner_id, outer_id) = PointId::link(n).expect("link 1 to 5");
        hardpoints.set(inner_id, p(inner));
        hardpoints.set(outer_id, p(outer));
    }
    hardpoints.set(PointId::WheelCenter, p(PointId::WheelCenter));
    let mut five = saloon.clone();
    five.front = Some(AxleDesign {
        topology: Topology::FiveLink,
        steer_link: Some(5),
        spring_lower_on: LowerMount::Knuckle,
        damper_lower_on: LowerMount::Knuckle,
        actuation: Default::default(),
        hardpoints,
        elastics: None,
        compliance: Default::default(),
        chrono_origin: None,
        ..dw.clone()
    });
    let (a, b) = (
        axle(&saloon, AxlePosition::Front),
        axle(&five, AxlePosition::Front),
    );
    for motion in [Motion::Bump, Motion::Roll, Motion::Steer] {
        let (from, to, step) = match motion {
            Motion::Roll => (-3.0, 3.0, 1.0),
            Motion::Bump | Motion::Steer => (-40.0, 40.0, 10.0),
        };
        let (sa, sb) = (
            sweep(&a, motion, from, to, step, WC),
            sweep(&b, motion, from, to, step, WC),
        );
        assert_eq!(sa.steps.len(), sb.steps.len());
        for (x, y) in sa.steps.iter().zip(&sb.steps) {
            let (m, n) = (&x.metrics.left, &y.metrics.left);
            let what = |k: &str| format!("{motion:?} at {}: {k}", x.input);
            for (k, u, v) in [
                ("camber", m.camber, n.camber),
                ("toe", m.toe, n.toe),
                ("camber gain", m.camber_gain, n.camber_gain),
                ("bump steer", m.bump_steer, n.bump_steer),
                ("track change", m.half_track_change, n.half_track_change),
                ("wheelbase change", m.wheelbase_change, n.wheelbase_change),
            ] {
                assert_near(u, v, 1e-10, &what(k));
            }
            assert_near(
                m.wheel_center.distance(n.wheel_center),
                0.0,
                1e-10,
                &what("wc"),
            );
            for (k, u, v) in [
                ("fvsa", m.fvsa, n.fvsa),
                ("svsa", m.svsa, n.svsa),
                ("anti-dive", m.anti_brake, n.anti_brake),
                (
                    "roll centre",
                    x.metrics.axle.roll_centre_z,
                    y.metrics.axle.roll_centre_z,
                ),
            ] {
                assert_near(u.expect("defined"), v.expect("defined"), 1e-8, &what(k));
            }
            assert_near(
                x.metrics.axle.steer_left,
                y.metrics.axle.steer_left,
                1e-10,
                &what("steer angle"),
            );
        }
    }
}
