//! Live gradients: "which way should I move this point?" For one hardpoint (the left corner's,
//! mirrored to the right as an edit moves it), the derivative with respect to its x, y and z of
//! every design-position metric and of the RMS of chosen curves over their sweeps.
//!
//! Each solved step's pose follows the point by the implicit function theorem on the
//! constraints, dq/dp = −J⁻¹ ∂Φ/∂p ([`CornerModel::pose_rate`]), with J the constraint
//! Jacobian the sweep already factors; the twists at the moved pose come from the Jacobian there
//! ([`CornerModel::state_at`]). No step is re-solved. The metrics, closed-form functions of the
//! model, the pose and the twists, are then differentiated along that tangent by a central
//! difference of ±1 µm (truncation O(h²) ≈ 1e-12 relative, far below what the readout shows).
//!
//! [`CornerModel::pose_rate`]: crate::kinematics::CornerModel
//! [`CornerModel::state_at`]: crate::kinematics::CornerModel

use crate::analysis::{Analysis, AnalysisSettings};
use crate::kinematics::{
    AxleModel, AxlePosition, AxleState, AxleStepMetrics, CornerModel, CornerState, Design, Motion,
    PointId, Side, SolveOptions, SweepStep,
};
use crate::metric::{MetricId, Scope};
use crate::units::mm_to_m;

/// The parameter step (m) of the central differences along the tangent.
const H: f64 = 1e-6;

/// A design-position metric's derivative along x, y and z of the point, in its edge unit per
/// mm; `None` along an axis where the metric is undefined (an instant centre at infinity).
#[derive(Clone, Debug, PartialEq)]
pub struct MetricGradient {
    pub metric: MetricId,
    /// The value at the design position (edge unit).
    pub value: f64,
    pub per_mm: [Option<f64>; 3],
}

/// A curve's RMS over its sweep and its derivative along x, y and z (edge unit per mm).
#[derive(Clone, Debug, PartialEq)]
pub struct CurveGradient {
    pub metric: MetricId,
    pub motion: Motion,
    pub rms: f64,
    pub per_mm: [Option<f64>; 3],
}

/// Every gradient for one point.
#[derive(Clone, Debug, PartialEq)]
pub struct PointGradients {
    pub axle: AxlePosition,
    pub point: PointId,
    /// The left wheel's and the axle's metrics, in CSV order.
    pub metrics: Vec<MetricGradient>,
    pub curves: Vec<CurveGradient>,
}

impl PointGradients {
    /// The gradient of `metric` (its direction of increase, per mm, in the vehicle frame).
    pub fn of(&self, metric: MetricId) -> Option<[f64; 3]> {
        let g = self.metrics.iter().find(|g| g.metric == metric)?;
        Some([g.per_mm[0]?, g.per_mm[1]?, g.per_mm[2]?])
    }
}

/// Why there are no gradients.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GradientError {
    #[error("the design has no {0} axle")]
    NoAxle(&'static str),
    #[error("{0} is not a point of the {1} axle")]
    NoPoint(PointId, &'static str),
    #[error("the {0} axle could not be solved at its design position")]
    Unsolved(&'static str),
    #[error("moving {0} by 1 µm gives an axle that cannot be built: {1}")]
    Model(PointId, String),
}

/// The design with the (left) point moved by `delta` (m) along `axis`.
fn moved(
    design: &Design,
    position: AxlePosition,
    point: PointId,
    axis: usize,
    delta: f64,
) -> Design {
    let mut d = design.clone();
    if let Some(axle) = d.axle_mut(position)
        && let Some(mut p) = axle.hardpoints.get(point)
    {
        p[axis] += delta;
        axle.hardpoints.set(point, p);
    }
    d
}

/// The models of one axis's ± designs.
struct Moved {
    plus: AxleModel,
    minus: AxleModel,
}

/// The step with its metrics, from a model and its corners' states.
fn step_of(
    model: &AxleModel,
    input: f64,
    state: AxleState,
    design: Option<&AxleStepMetrics>,
    options: &SolveOptions,
) -> SweepStep {
    SweepStep {
        input,
        metrics: model.metrics(&state, design, options),
        state,
    }
}

/// A corner's states on the ± models along the IFT tangent: the pose rate dq/dp once, then
/// the pose moved by ±h·dq/dp and its twists from each model's Jacobian there.
fn corners_moved(
    base: &CornerModel,
    plus: &CornerModel,
    minus: &CornerModel,
    state: &CornerState,
    settings: &AnalysisSettings,
) -> Option<[CornerState; 2]> {
    let reference = settings.reference;
    let z = |m: &CornerModel| m.design_reference_height(reference);
    let rate = base.pose_rate(
        state,
        (plus, z(plus)),
        (minus, z(minus)),
        H,
        reference,
        z(base),
    )?;
    let at = |model: &CornerModel, sign: f64| {
        let pose = state.pose.displaced(&rate.scaled(sign * H));
        model.state_at(pose, state.input, reference, z(model))
    };
    Some([at(plus, 1.0)?, at(minus, -1.0)?])
}

/// The step of `step` on the ± models (index 0: +h, 1: −h), with `design` the ± design
/// steps for track and wheelbase change.
fn moved_steps(
    base: &AxleModel,
    m: &Moved,
    step: &SweepStep,
    design: Option<&[SweepStep; 2]>,
    settings: &AnalysisSettings,
    options: &SolveOptions,
) -> Option<[SweepStep; 2]> {
    let [left_plus, left_minus] = corners_moved(
        base.left(),
        m.plus.left(),
        m.minus.left(),
        &step.state.left,
        settings,
    )?;
    let [right_plus, right_minus] = corners_moved(
        base.right(),
        m.plus.right(),
        m.minus.right(),
        &step.state.right,
        settings,
    )?;
    let on = |model: &AxleModel, left, right, i: usize| {
        let design_metrics = design.map(|d| &d[i].metrics);
        step_of(
            model,
            step.input,
            AxleState { left, right },
            design_metrics,
            options,
        )
    };
    Some([
        on(&m.plus, left_plus, right_plus, 0),
        on(&m.minus, left_minus, right_minus, 1),
    ])
}

/// The central difference of a value at the ± steps, per mm.
fn per_mm(plus: Option<f64>, minus: Option<f64>) -> Option<f64> {
    Some((plus? - minus?) / (2.0 * H) * mm_to_m(1.0))
}

/// The axle rebuilt with `point` moved ±`H` along each axis (both corners solved where the
/// base model solves both).
fn moved_models(
    design: &Design,
    base: &AxleModel,
    position: AxlePosition,
    point: PointId,
) -> Result<Vec<Moved>, GradientError> {
    let name = position.name();
    (0..3)
        .map(|axis| {
            let build = |delta: f64| {
                let d = moved(design, position, point, axis, delta);
                let a = d.axle(position).ok_or(GradientError::NoAxle(name))?;
                AxleModel::from_design(&d, position, a)
                    .map(|m| {
                        if base.is_symmetric() {
                            m
                        } else {
                            m.solving_both_corners()
                        }
                    })
                    .map_err(|e| GradientError::Model(point, e.to_string()))
            };
            Ok(Moved {
                plus: build(H)?,
                minus: build(-H)?,
            })
        })
        .collect()
}

/// The moved axles of one point, with their design steps, for central differences.
struct MovedAxles<'a> {
    base: &'a AxleModel,
    models: Vec<Moved>,
    /// Each axis's (plus, minus) design step; `None` where either cannot be solved.
    design_moved: Vec<Option<[SweepStep; 2]>>,
    settings: &'a AnalysisSettings,
    options: SolveOptions,
}

impl MovedAxles<'_> {
    /// d(metric)/d(coordinate `axis`) per mm from the moved axles' steps (plus, minus).
    fn per_mm(&self, axis: usize, [plus, minus]: [&SweepStep; 2], metric: MetricId) -> Option<f64> {
        let m = &self.models[axis];
        let value = |step: &SweepStep, model: &AxleModel| {
            metric.value(step, Side::Left, model.static_track()).ok()
        };
        per_mm(value(plus, &m.plus), value(minus, &m.minus))
    }

    /// The RMS of `metric` over the sweep `steps` and its gradient, d RMS = Σ y dy / (n RMS);
    /// `None` where the metric is undefined at any step.
    fn curve_gradient(
        &self,
        steps: &[SweepStep],
        metric: MetricId,
        motion: Motion,
        track: f64,
    ) -> Option<CurveGradient> {
        let values: Vec<f64> = steps
            .iter()
            .filter_map(|s| metric.value(s, Side::Left, track).ok())
            .collect();
        if values.len() != steps.len() || values.is_empty() {
            return None;
        }
        let n = values.len() as f64;
        let rms = (values.iter().map(|v| v * v).sum::<f64>() / n).sqrt();
        let per_mm = std::array::from_fn(|axis| {
            let design_steps = self.design_moved[axis].as_ref()?;
            let m = &self.models[axis];
            let mut sum = 0.0;
            for (s, y) in steps.iter().zip(&values) {
                let [plus, minus] = moved_steps(
                    self.base,
                    m,
                    s,
                    Some(design_steps),
                    self.settings,
                    &self.options,
                )?;
                sum += y * self.per_mm(axis, [&plus, &minus], metric)?;
            }
            Some(if rms > 0.0 { sum / (n * rms) } else { 0.0 })
        });
        Some(CurveGradient {
            metric,
            motion,
            rms,
            per_mm,
        })
    }
}

/// The gradients of `point` on the `position` axle of `design`, whose analysis (with
/// `settings`) is `analysis`; `curves` are the (metric, motion) curves whose RMS to
/// differentiate.
///
/// # Errors
/// [`GradientError`]: no such axle or point, an axle unsolved at its design position, or one
/// that cannot be built with the point moved.
pub fn point_gradients(
    design: &Design,
    analysis: &Analysis,
    settings: &AnalysisSettings,
    position: AxlePosition,
    point: PointId,
    curves: &[(MetricId, Motion)],
) -> Result<PointGradients, GradientError> {
    let name = position.name();
    let axle = design.axle(position).ok_or(GradientError::NoAxle(name))?;
    if axle.hardpoints.get(point).is_none() {
        return Err(GradientError::NoPoint(point, name));
    }
    let solved = analysis
        .axle(position)
        .ok_or(GradientError::Unsolved(name))?;
    let base = &solved.model;
    let design_step = solved
        .bump
        .design_step()
        .ok_or(GradientError::Unsolved(name))?;
    let options = SolveOptions::default();
    let models = moved_models(design, base, position, point)?;
    let design_moved = models
        .iter()
        .map(|m| moved_steps(base, m, design_step, None, settings, &options))
        .collect();
    let moved = MovedAxles {
        base,
        models,
        design_moved,
        settings,
        options,
    };
    let track = base.static_track();
    let metrics = MetricId::ALL
        .iter()
        .copied()
        .filter(|m| matches!(m.scope(), Scope::Wheel | Scope::Axle))
        .filter_map(|metric| {
            let value = metric.value(design_step, Side::Left, track).ok()?;
            let per_mm = std::array::from_fn(|axis| {
                let [plus, minus] = moved.design_moved[axis].as_ref()?;
                moved.per_mm(axis, [plus, minus], metric)
            });
            Some(MetricGradient {
                metric,
                value,
                per_mm,
            })
        })
        .collect();
    let curves = curves
        .iter()
        .filter_map(|&(metric, motion)| {
            moved.curve_gradient(&solved.sweep(motion)?.steps, metric, motion, track)
        })
        .collect();
    Ok(PointGradients {
        axle: position,
        point,
        metrics,
        curves,
    })
}
