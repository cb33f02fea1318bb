//! Live gradients against finite differences of re-solved designs: every design-position
//! metric and a curve's RMS, for points of every topology, along x, y and z.

mod common;

use common::presets;
use hardpoint::analysis::{Analysis, AnalysisSettings};
use hardpoint::gradients::point_gradients;
use hardpoint::kinematics::{AxlePosition, Design, Motion, PointId, Side};
use hardpoint::metric::MetricId;

/// The design with the left point moved by `delta` m along `axis`.
fn moved(
    design: &Design,
    position: AxlePosition,
    point: PointId,
    axis: usize,
    delta: f64,
) -> Design {
    let mut d = design.clone();
    let axle = d.axle_mut(position).expect("axle");
    let mut p = axle.hardpoints.get(point).expect("point");
    p[axis] += delta;
    axle.hardpoints.set(point, p);
    d
}

/// Every design-position metric of a re-solved design's axle (left wheel).
fn resolved(design: &Design, position: AxlePosition) -> Vec<(MetricId, Option<f64>)> {
    let analysis = Analysis::compute(design, &AnalysisSettings::default());
    let a = analysis.axle(position).expect("solves");
    let step = a.bump.design_step().expect("design step");
    MetricId::ALL
        .iter()
        .map(|m| (*m, m.value(step, Side::Left, a.model.static_track()).ok()))
        .collect()
}

/// The RMS of a curve of a re-solved design.
fn resolved_rms(design: &Design, position: AxlePosition, metric: MetricId, motion: Motion) -> f64 {
    let analysis = Analysis::compute(design, &AnalysisSettings::default());
    let a = analysis.axle(position).expect("solves");
    let sweep = a.sweep(motion).expect("sweep");
    let track = a.model.static_track();
    let v: Vec<f64> = sweep
        .steps
        .iter()
        .map(|s| metric.value(s, Side::Left, track).expect("defined"))
        .collect();
    (v.iter().map(|y| y * y).sum::<f64>() / v.len() as f64).sqrt()
}

/// Points to check per preset axle: each rod end kind, the wheel centre, the strut top.
fn points_of(design: &Design, position: AxlePosition) -> Vec<PointId> {
    let axle = design.axle(position).expect("axle");
    [
        PointId::TierodInner,
        PointId::TierodOuter,
        PointId::LcaFront,
        PointId::LcaOuter,
        PointId::UcaRear,
        PointId::StrutTop,
        PointId::WheelCenter,
        PointId::Link1Inner,
        PointId::Link3Outer,
        PointId::SpringLower,
    ]
    .into_iter()
    .filter(|p| axle.hardpoints.get(*p).is_some())
    .collect()
}

#[test]
fn every_metric_gradient_matches_re_solved_finite_differences() {
    let delta = 1e-5;
    let mut checked = 0;
    for (name, design) in presets() {
        let analysis = Analysis::compute(&design, &AnalysisSettings::default());
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            if design.axle(position).is_none() {
                continue;
            }
            for point in points_of(&design, position) {
                let g = point_gradients(
                    &design,
                    &analysis,
                    &AnalysisSettings::default(),
                    position,
                    point,
                    &[],
                )
                .unwrap_or_else(|e| panic!("{name} {point}: {e}"));
                assert!(
                    g.metrics.len() > 20,
                    "{name} {point}: {} metrics",
                    g.metrics.len()
                );
                for axis in 0..3 {
                    let plus = resolved(&moved(&design, position, point, axis, delta), position);
                    let minus = resolved(&moved(&design, position, point, axis, -delta), position);
                    let at = |table: &[(MetricId, Option<f64>)], metric| {
                        table
                            .iter()
                            .find(|(m, _)| *m == metric)
                            .and_then(|(_, v)| *v)
                    };
                    for m in &g.metrics {
                        let (Some(plus), Some(minus), Some(got)) =
                            (at(&plus, m.metric), at(&minus, m.metric), m.per_mm[axis])
                        else {
                            continue;
                        };
                        let want = (plus - minus) / (2.0 * delta) / 1000.0;
                        let scale = want.abs().max(m.value.abs() * 1e-3).max(1e-9);
                        assert!(
                            (got - want).abs() <= 1e-4 * scale + 1e-9,
                            "{name} {} {point} axis {axis}: {} gradient {got} vs re-solved {want}",
                            position.name(),
                            m.metric
                        );
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked > 1500, "{checked} checks");
}

#[test]
fn a_curves_rms_gradient_matches_re_solved_sweeps() {
    let delta = 1e-5;
    for (name, design) in presets().into_iter().take(2) {
        let analysis = Analysis::compute(&design, &AnalysisSettings::default());
        let curves = [
            (MetricId::BumpSteer, Motion::Bump),
            (MetricId::Camber, Motion::Roll),
        ];
        for point in [PointId::TierodInner, PointId::LcaOuter] {
            let g = point_gradients(
                &design,
                &analysis,
                &AnalysisSettings::default(),
                AxlePosition::Front,
                point,
                &curves,
            )
            .expect("gradients");
            assert_eq!(g.curves.len(), 2, "{name}");
            for c in &g.curves {
                assert!(
                    (c.rms - resolved_rms(&design, AxlePosition::Front, c.metric, c.motion)).abs()
                        < 1e-12
                );
                for axis in 0..3 {
                    let plus = resolved_rms(
                        &moved(&design, AxlePosition::Front, point, axis, delta),
                        AxlePosition::Front,
                        c.metric,
                        c.motion,
                    );
                    let minus = resolved_rms(
                        &moved(&design, AxlePosition::Front, point, axis, -delta),
                        AxlePosition::Front,
                        c.metric,
                        c.motion,
                    );
                    let want = (plus - minus) / (2.0 * delta) / 1000.0;
                    let got = c.per_mm[axis].expect("defined");
                    assert!(
                        (got - want).abs() <= 1e-4 * want.abs().max(c.rms * 1e-3),
                        "{name} {point} axis {axis}: RMS of {} over {:?}: {got} vs {want}",
                        c.metric,
                        c.motion
                    );
                }
            }
        }
    }
}

#[test]
fn a_point_the_axle_lacks_is_an_error() {
    let (_, design) = presets().into_iter().next().expect("saloon");
    let analysis = Analysis::compute(&design, &AnalysisSettings::default());
    let e = point_gradients(
        &design,
        &analysis,
        &AnalysisSettings::default(),
        AxlePosition::Front,
        PointId::StrutTop,
        &[],
    );
    assert!(e.is_err());
}
