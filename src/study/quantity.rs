//! What a study measures on a design: a sweep column of either axle reduced to one number over
//! a range, or a figure of the ride, handling or K&C reports (README "Studies").

use crate::analysis::{Analysis, AnalysisSettings, ReportError};
use crate::compliance::{KcError, KcGradient};
use crate::figure::{Figure, FigureError, Reports, Source};
use crate::handling::HandlingReport;
use crate::kinematics::{AxlePosition, Design, Motion, Side, Sweep, SweepRange};
use crate::metric::MetricId;
use crate::ride::RideReport;

/// How a curve becomes one number. `x` is the sweep input in its edge unit (mm of travel or
/// rack, deg of roll), `y` the metric in its unit, over the steps inside the range.
#[derive(Clone, Debug, PartialEq)]
pub enum Reduce {
    /// y at x = `at`, linearly interpolated between the two steps around it.
    ValueAt(f64),
    /// √(mean y²).
    Rms,
    /// max |y|.
    MaxAbs,
    /// The least-squares slope dy/dx.
    Slope,
    /// max y − min y.
    Span,
    /// √(mean (y − target(x))²), the target curve interpolated linearly (held flat beyond its
    /// ends), as `(x, y)` pairs in increasing x.
    RmsErrorTo(Vec<(f64, f64)>),
}

impl Reduce {
    /// The number for a curve (at least one point, x increasing); `None` when `ValueAt` lies
    /// outside it.
    pub fn apply(&self, curve: &[(f64, f64)]) -> Option<f64> {
        let n = curve.len() as f64;
        let rms = |f: &dyn Fn(f64, f64) -> f64| {
            (curve.iter().map(|&(x, y)| f(x, y).powi(2)).sum::<f64>() / n).sqrt()
        };
        match self {
            Reduce::ValueAt(at) => interpolate(curve, *at, false),
            Reduce::Rms => Some(rms(&|_, y| y)),
            Reduce::MaxAbs => Some(curve.iter().map(|p| p.1.abs()).fold(0.0, f64::max)),
            Reduce::Span => {
                let (lo, hi) = curve
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| {
                        (a.0.min(p.1), a.1.max(p.1))
                    });
                Some(hi - lo)
            }
            Reduce::Slope => {
                let mx = curve.iter().map(|p| p.0).sum::<f64>() / n;
                let my = curve.iter().map(|p| p.1).sum::<f64>() / n;
                let sxy: f64 = curve.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
                let sxx: f64 = curve.iter().map(|p| (p.0 - mx).powi(2)).sum();
                (sxx > 0.0).then(|| sxy / sxx)
            }
            Reduce::RmsErrorTo(target) => {
                Some(rms(&|x, y| y - interpolate(target, x, true).unwrap_or(y)))
            }
        }
    }
}

/// y at `x` on a polyline sorted by x; beyond its ends `None`, or its end value when `hold`.
fn interpolate(curve: &[(f64, f64)], x: f64, hold: bool) -> Option<f64> {
    let (first, last) = (curve.first()?, curve.last()?);
    let tolerance = 1e-9 * (last.0 - first.0).abs().max(1.0);
    if x < first.0 - tolerance {
        return hold.then_some(first.1);
    }
    if x > last.0 + tolerance {
        return hold.then_some(last.1);
    }
    let i = curve
        .partition_point(|p| p.0 < x)
        .clamp(1, curve.len().max(2) - 1);
    let (Some(a), Some(b)) = (curve.get(i - 1), curve.get(i)) else {
        return Some(first.1);
    };
    if b.0 == a.0 {
        return Some(b.1);
    }
    Some(a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0))
}

/// A number a study measures.
#[derive(Clone, Debug, PartialEq)]
pub enum Quantity {
    /// A sweep column (`front.bump_steer_deg_per_mm`, `rear.right_camber_deg`) of one motion,
    /// over `range` (edge units of the motion's input), reduced.
    Sweep {
        axle: AxlePosition,
        metric: MetricId,
        side: Side,
        motion: Motion,
        range: (f64, f64),
        reduce: Reduce,
    },
    /// A figure of the ride report (`ride.front.ride_frequency_hz`), the handling report
    /// (`handling.at_0_5_hz.yaw_rate_gain_per_s`) or the K&C gradients
    /// (`kc.front.compliance_steer_deg_per_kn`): the registry's paths, which the JSON of those
    /// commands follows.
    Figure(Figure),
}

impl Quantity {
    /// The name a user wrote (`front.bump_steer_deg_per_mm`).
    pub fn name(&self) -> String {
        match self {
            Quantity::Sweep {
                axle, metric, side, ..
            } => {
                let right = if *side == Side::Right { "right_" } else { "" };
                format!("{}.{right}{}", axle.name(), metric.column())
            }
            Quantity::Figure(figure) => figure.path(),
        }
    }

    /// The column a study's CSV gives it: the name, with the reduction where it has one
    /// (`front.bump_steer_deg_per_mm.rms`; a slope is per unit of input,
    /// `front.camber_deg.slope_per_mm`).
    pub fn column(&self) -> String {
        match self {
            Quantity::Sweep { reduce, motion, .. } => {
                let slope = format!("slope_per_{}", motion.input_unit().key_suffix());
                let r = match reduce {
                    Reduce::ValueAt(_) => "value_at",
                    Reduce::Rms => "rms",
                    Reduce::MaxAbs => "max_abs",
                    Reduce::Slope => &slope,
                    Reduce::Span => "span",
                    Reduce::RmsErrorTo(_) => "rms_error",
                };
                format!("{}.{r}", self.name())
            }
            Quantity::Figure(_) => self.name(),
        }
    }

    /// Resolves a metric name: an axle's sweep column, or a `ride.`, `handling.`, `kc.` or
    /// `simulation.` path.
    ///
    /// # Errors
    /// A name that is neither, with what exists.
    pub fn parse(
        name: &str,
        motion: Option<Motion>,
        range: Option<(f64, f64)>,
        reduce: Option<Reduce>,
    ) -> Result<Quantity, QuantityError> {
        if ["ride.", "handling.", "kc.", "simulation."]
            .iter()
            .any(|p| name.starts_with(p))
        {
            return Figure::parse(name).map(Quantity::Figure).map_err(|error| {
                QuantityError::NoSuchFigure {
                    name: name.to_owned(),
                    error,
                }
            });
        }
        let (axle, column) = match name.split_once('.') {
            Some(("front", c)) => (AxlePosition::Front, c),
            Some(("rear", c)) => (AxlePosition::Rear, c),
            _ => return Err(QuantityError::NotAMetric(name.to_owned())),
        };
        let (side, column) = match column.strip_prefix("right_") {
            Some(c) => (Side::Right, c),
            None => (Side::Left, column),
        };
        let metric = MetricId::from_column(column).ok_or_else(|| QuantityError::NoSuchColumn {
            column: column.to_owned(),
        })?;
        let motion = motion.unwrap_or(Motion::Bump);
        if !crate::metric::exists_in(metric, motion) {
            return Err(QuantityError::NotInMotion {
                motion,
                column: column.to_owned(),
            });
        }
        let range = range.ok_or(QuantityError::NoRange)?;
        if !(range.0.is_finite() && range.1.is_finite() && range.0 <= range.1) {
            return Err(QuantityError::BadRange(range.0, range.1));
        }
        Ok(Quantity::Sweep {
            axle,
            metric,
            side,
            motion,
            range,
            reduce: reduce.unwrap_or(Reduce::Rms),
        })
    }
}

/// A metric name that names no quantity, or why a design does not give a quantity's value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum QuantityError {
    #[error("{name}: {error}")]
    NoSuchFigure { name: String, error: FigureError },
    #[error(
        "`{0}` is not a metric: write front.<column> or rear.<column> (a sweep CSV column), or a ride., handling., kc. or simulation. figure"
    )]
    NotAMetric(String),
    #[error("`{column}` is not a sweep column; the columns are {}", MetricId::ALL.iter().map(|m| m.column()).collect::<Vec<_>>().join(", "))]
    NoSuchColumn { column: String },
    #[error("a {} sweep has no `{column}`", motion.name())]
    NotInMotion { motion: Motion, column: String },
    #[error("a sweep metric needs a range (range_mm, or range_deg for roll)")]
    NoRange,
    #[error("the range must run from a lower to a higher number (got {0} to {1})")]
    BadRange(f64, f64),
    /// The analysis has no such axle: its first problem, where it has one.
    #[error("{}", problem.clone().unwrap_or_else(|| format!("the design has no {} axle", axle.name())))]
    NoAxle {
        axle: AxlePosition,
        problem: Option<String>,
    },
    #[error("the {} axle has no {} sweep", axle.name(), motion.name())]
    NoSweep { axle: AxlePosition, motion: Motion },
    #[error("{name}: {reason}")]
    Curve { name: String, reason: CurveError },
    #[error("{name}: the value is outside the swept range")]
    OutsideRange { name: String },
    #[error("{figure}: {error}")]
    Figure { figure: Figure, error: FigureError },
}

/// Why a sweep gives no curve over a quantity's range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CurveError {
    /// The mechanism locks inside the range (the sweep's own message).
    #[error("{0}")]
    Locks(String),
    #[error("{reason} at {at}")]
    Undefined { reason: &'static str, at: String },
    #[error("no solved step in the range")]
    NoStep,
}

/// A design being measured: the analysis and reports each computed once, when first needed.
pub struct Measured<'a> {
    design: &'a Design,
    settings: AnalysisSettings,
    analysis: Option<Analysis>,
    ride: Option<Result<RideReport, ReportError>>,
    handling: Option<Result<HandlingReport, ReportError>>,
    /// Each axle's K&C summary (front, rear): one rig per axle and sample, however many
    /// `kc.*` figures the study reads.
    kc: [Option<Result<Vec<KcGradient>, KcError>>; 2],
    /// The manoeuvre `simulation.*` figures come from, and its run (one per sample).
    spec: Option<&'a crate::vehicle::SimulationSpec>,
    /// `Err(None)`: the study says no manoeuvre.
    simulation:
        Option<Result<crate::vehicle::SimulationReport, Option<crate::vehicle::ModelError>>>,
}

/// The sweep steps (edge units) the study's analysis uses, as the app's defaults.
const STEPS: [f64; 3] = [2.0, 0.1, 1.0];

impl<'a> Measured<'a> {
    /// Measures `design` for `quantities`: the analysis sweeps each motion over the union of
    /// their ranges (and the design position), at the app's default steps.
    pub fn new(design: &'a Design, quantities: &[&Quantity]) -> Measured<'a> {
        let mut settings = AnalysisSettings::default();
        for (motion, step) in [Motion::Bump, Motion::Roll, Motion::Steer]
            .into_iter()
            .zip(STEPS)
        {
            let unit = motion.input_unit();
            let (mut lo, mut hi) = (0.0_f64, 0.0_f64);
            for q in quantities {
                if let Quantity::Sweep {
                    motion: m, range, ..
                } = q
                    && *m == motion
                {
                    lo = lo.min(range.0);
                    hi = hi.max(range.1);
                }
            }
            let range = SweepRange {
                from: unit.to_si(lo),
                to: unit.to_si(hi),
                step: unit.to_si(step),
            };
            match motion {
                Motion::Bump => settings.bump = range,
                Motion::Roll => settings.roll = range,
                Motion::Steer => settings.steer = range,
            }
        }
        Measured {
            design,
            settings,
            analysis: None,
            ride: None,
            handling: None,
            kc: [None, None],
            spec: None,
            simulation: None,
        }
    }

    /// The same, reading `simulation.*` figures from `spec`'s run.
    pub fn with_simulation(
        mut self,
        spec: Option<&'a crate::vehicle::SimulationSpec>,
    ) -> Measured<'a> {
        self.spec = spec;
        self
    }

    fn analysis(&mut self) -> &Analysis {
        let (design, settings) = (self.design, &self.settings);
        self.analysis
            .get_or_insert_with(|| Analysis::compute(design, settings))
    }

    /// The value of `quantity`, or why the design does not give it.
    ///
    /// # Errors
    /// The mechanism locks inside the range, the metric is undefined there (an instant centre
    /// at infinity), or the report cannot be computed for this design.
    pub fn value(&mut self, quantity: &Quantity) -> Result<f64, QuantityError> {
        match quantity {
            Quantity::Sweep {
                axle,
                metric,
                side,
                motion,
                range,
                reduce,
            } => {
                let name = quantity.name();
                let analysis = self.analysis();
                let solved = analysis.axle(*axle).ok_or_else(|| QuantityError::NoAxle {
                    axle: *axle,
                    problem: analysis.problems().first().cloned(),
                })?;
                let sweep = solved.sweep(*motion).ok_or(QuantityError::NoSweep {
                    axle: *axle,
                    motion: *motion,
                })?;
                let curve = curve(sweep, *metric, *side, solved.model.static_track(), *range)
                    .map_err(|reason| QuantityError::Curve {
                        name: name.clone(),
                        reason,
                    })?;
                reduce
                    .apply(&curve)
                    .ok_or(QuantityError::OutsideRange { name })
            }
            Quantity::Figure(figure) => self.figure_value(*figure),
        }
    }

    /// A `ride.`, `handling.` or `kc.` figure, its report computed on first use.
    fn figure_value(&mut self, figure: Figure) -> Result<f64, QuantityError> {
        match figure.source() {
            Source::Ride if self.ride.is_none() => {
                self.ride = Some(crate::analysis::ride_report(self.design, self.analysis()));
            }
            Source::Handling if self.handling.is_none() => {
                self.handling = Some(crate::analysis::handling_report(
                    self.design,
                    self.analysis(),
                ));
            }
            Source::Kc(axle) if self.kc[axle as usize].is_none() => {
                self.kc[axle as usize] = Some(crate::compliance::gradients(self.design, axle));
            }
            Source::Simulation if self.simulation.is_none() => {
                self.simulation = Some(match self.spec {
                    Some(spec) => spec.report(self.design).map_err(Some),
                    None => Err(None),
                });
            }
            _ => {}
        }
        let reports = Reports {
            ride: self.ride.as_ref(),
            handling: self.handling.as_ref(),
            kc: [self.kc[0].as_ref(), self.kc[1].as_ref()],
            simulation: self.simulation.as_ref(),
        };
        figure
            .value(&reports)
            .map_err(|error| QuantityError::Figure { figure, error })
    }
}

/// The curve (x in the motion's edge unit, y in the metric's) of the steps inside `range`.
fn curve(
    sweep: &Sweep,
    metric: MetricId,
    side: Side,
    track: f64,
    range: (f64, f64),
) -> Result<Vec<(f64, f64)>, CurveError> {
    let unit = sweep.motion.input_unit();
    let tolerance = 1e-9 * (range.1 - range.0).abs().max(1.0);
    // The sweep was run over at least this range: a failure inside it is a lock.
    if let Some(f) = sweep.failures.iter().find(|f| {
        let at = unit.from_si(f.last_valid);
        at > range.0 + tolerance && at < range.1 - tolerance
    }) {
        return Err(CurveError::Locks(f.to_string()));
    }
    let mut out = Vec::new();
    for step in &sweep.steps {
        let x = unit.from_si(step.input);
        if x < range.0 - tolerance || x > range.1 + tolerance {
            continue;
        }
        let y = metric
            .value(step, side, track)
            .map_err(|u| CurveError::Undefined {
                reason: u.reason(),
                at: sweep.motion.describe_input(step.input),
            })?;
        out.push((x, y));
    }
    if out.is_empty() {
        return Err(CurveError::NoStep);
    }
    Ok(out)
}
