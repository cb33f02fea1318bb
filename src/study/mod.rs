//! Studies: which numbers of a design to vary (variables, by [`DesignPath`]), what to measure
//! ([`Quantity`]: a reduced sweep curve or a ride, handling or K&C figure), what to minimise,
//! maximise or hit (objectives) and what must stay within limits (constraints). A study is
//! screened by a design of experiments ([`doe`]) and optimised by NSGA-II ([`nsga2`]).
//! README "Studies" documents the file; `io::study_file` reads and writes it.
//!
//! Evaluating a point never fails as a call: a design that cannot be built or swept is a
//! [`Sample`] whose outcome names why, and the optimiser ranks it below every design that
//! could be evaluated (constrained domination).

pub mod benchmarks;
pub mod doe;
pub mod hypervolume;
pub mod nsga2;
pub mod quantity;
pub mod rng;

use crate::design_path::DesignPath;
use crate::kinematics::Design;
pub use quantity::{CurveError, Measured, Quantity, QuantityError, Reduce};

/// A number of the design the study varies, between bounds in its path's unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub target: DesignPath,
    pub min: f64,
    pub max: f64,
    /// How the file gave the bounds: as values, or as factors of the design's value.
    pub scale: Option<(f64, f64)>,
    /// The values a case study runs, one run each with the other variables as designed
    /// (`values = [...]`; the bounds are then their least and greatest).
    pub values: Option<Vec<f64>>,
}

/// Which way an objective is better.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Goal {
    Minimise,
    Maximise,
    /// As close to this value as possible (|value − target| minimised).
    Target(f64),
}

impl Goal {
    /// The number the optimiser minimises for a measured value.
    pub fn cost(self, value: f64) -> f64 {
        match self {
            Goal::Minimise => value,
            Goal::Maximise => -value,
            Goal::Target(t) => (value - t).abs(),
        }
    }
}

/// An objective: a quantity and its goal.
#[derive(Clone, Debug, PartialEq)]
pub struct Objective {
    pub quantity: Quantity,
    pub goal: Goal,
}

/// A constraint: a quantity that must lie within `[min, max]` (either may be open).
#[derive(Clone, Debug, PartialEq)]
pub struct Constraint {
    pub quantity: Quantity,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl Constraint {
    /// How far `value` lies outside the limits, as a fraction of the limits' scale (their
    /// span where both are given, else the limit's magnitude, at least 1e-9): 0 inside.
    pub fn violation(&self, value: f64) -> f64 {
        let scale = match (self.min, self.max) {
            (Some(lo), Some(hi)) => hi - lo,
            (Some(l), None) | (None, Some(l)) => l.abs(),
            (None, None) => 1.0,
        }
        .max(1e-9);
        let below = self.min.map_or(0.0, |lo| (lo - value).max(0.0));
        let above = self.max.map_or(0.0, |hi| (value - hi).max(0.0));
        (below + above) / scale
    }
}

/// A study on a design.
#[derive(Clone, Debug, PartialEq)]
pub struct Study {
    pub design: Design,
    pub variables: Vec<Variable>,
    pub objectives: Vec<Objective>,
    pub constraints: Vec<Constraint>,
    /// The design's own value checks, applied to every sample before it is evaluated (a
    /// negative bushing rate is refused, not measured): the design file reader's
    /// (`io::check_design`), handed in so the study needs no file code.
    pub check: DesignCheck,
    /// The manoeuvre its `simulation.*` figures are read from (`[simulation]`).
    pub simulation: Option<crate::vehicle::SimulationSpec>,
}

/// A design's value checks: the key and why, where it fails. Two studies compare equal
/// whatever their checks (a function's address says nothing of what it checks).
#[derive(Clone, Copy)]
pub struct DesignCheck(pub fn(&Design) -> Result<(), InvalidDesign>);

/// What a design's checks found wrong: the key (`front.spring.rate_n_per_mm`), why, and what
/// was expected.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}{message}{}", key.as_ref().map_or(String::new(), |k| format!("{k}: ")), expected.as_ref().map_or(String::new(), |e| format!(" (expected {e})")))]
pub struct InvalidDesign {
    pub key: Option<String>,
    pub message: String,
    pub expected: Option<String>,
}

/// Why a design does not take a variable's value.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CheckError {
    #[error(transparent)]
    Path(#[from] crate::design_path::PathError),
    #[error(transparent)]
    Invalid(#[from] InvalidDesign),
}

impl PartialEq for DesignCheck {
    fn eq(&self, _: &DesignCheck) -> bool {
        true
    }
}

impl DesignCheck {
    /// Whether `design` with `target` at `value` (every other key as designed) passes these
    /// checks: how a variable's bound is held to the design's own legal range.
    ///
    /// # Errors
    /// The path cannot take the value, or the checks' reason.
    pub fn at(self, design: &Design, target: &DesignPath, value: f64) -> Result<(), CheckError> {
        let mut at = design.clone();
        target.set(&mut at, value)?;
        Ok((self.0)(&at)?)
    }
}

impl std::fmt::Debug for DesignCheck {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("DesignCheck")
    }
}

/// The measured values of one point.
#[derive(Clone, Debug, PartialEq)]
pub struct Values {
    /// Each objective's measured value (not its cost).
    pub objectives: Vec<f64>,
    pub constraints: Vec<f64>,
}

/// One evaluated point: its variables (path units) and what it gave, or why it gave nothing.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub x: Vec<f64>,
    pub outcome: Result<Values, SampleError>,
}

/// Why a study cannot run as asked.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StudyError {
    #[error(transparent)]
    Plan(#[from] doe::DoeError),
    #[error("{0}: the design has no value there")]
    NoValue(String),
    #[error("a case study needs a variable with values = [...]")]
    NoCases,
    #[error("the study has no [simulation] to run")]
    NoSimulation,
}

/// Why a study's point gave nothing: the design cannot take its variables, fails the design's
/// checks, or does not give a quantity.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SampleError {
    #[error(transparent)]
    Path(#[from] crate::design_path::PathError),
    /// The reason [`DesignCheck`] gives (the design file's own checks).
    #[error("not a valid design: {0}")]
    Invalid(InvalidDesign),
    #[error(transparent)]
    Quantity(#[from] QuantityError),
    #[error(transparent)]
    Run(#[from] crate::vehicle::ModelError),
}

impl Study {
    /// The design with the variables at `x` (path units).
    ///
    /// # Errors
    /// A value the design cannot take (not finite).
    pub fn design_at(&self, x: &[f64]) -> Result<Design, SampleError> {
        let mut design = self.design.clone();
        for (v, &value) in self.variables.iter().zip(x) {
            v.target.set(&mut design, value)?;
        }
        (self.check.0)(&design).map_err(SampleError::Invalid)?;
        Ok(design)
    }

    /// Every quantity the study measures: objectives, then constraints.
    pub fn quantities(&self) -> Vec<&Quantity> {
        self.objectives
            .iter()
            .map(|o| &o.quantity)
            .chain(self.constraints.iter().map(|c| &c.quantity))
            .collect()
    }

    /// Measures the design at `x`.
    pub fn evaluate(&self, x: &[f64]) -> Sample {
        let outcome = self.design_at(x).and_then(|design| {
            let quantities = self.quantities();
            let mut measured =
                Measured::new(&design, &quantities).with_simulation(self.simulation.as_ref());
            let mut values = Vec::with_capacity(quantities.len());
            for q in &quantities {
                values.push(measured.value(q)?);
            }
            let constraints = values.split_off(self.objectives.len());
            Ok(Values {
                objectives: values,
                constraints,
            })
        });
        Sample {
            x: x.to_vec(),
            outcome,
        }
    }

    /// The optimiser's view of a sample: costs to minimise and the total violation.
    pub fn costs(&self, sample: &Sample) -> nsga2::Evaluation {
        match &sample.outcome {
            Ok(values) => nsga2::Evaluation {
                objectives: self
                    .objectives
                    .iter()
                    .zip(&values.objectives)
                    .map(|(o, v)| o.goal.cost(*v))
                    .collect(),
                violation: self
                    .constraints
                    .iter()
                    .zip(&values.constraints)
                    .map(|(c, v)| c.violation(*v))
                    .sum(),
            },
            Err(_) => nsga2::Evaluation {
                objectives: vec![f64::NAN; self.objectives.len()],
                violation: f64::INFINITY,
            },
        }
    }

    /// The variables' bounds, `(min, max)` in path units.
    pub fn bounds(&self) -> Vec<(f64, f64)> {
        self.variables.iter().map(|v| (v.min, v.max)).collect()
    }
}

/// A study as an optimisation problem, keeping the samples' reasons for the caller.
pub struct StudyProblem<'a> {
    pub study: &'a Study,
    bounds: Vec<(f64, f64)>,
}

impl<'a> StudyProblem<'a> {
    pub fn new(study: &'a Study) -> StudyProblem<'a> {
        StudyProblem {
            study,
            bounds: study.bounds(),
        }
    }
}

impl nsga2::Problem for StudyProblem<'_> {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    fn objectives(&self) -> usize {
        self.study.objectives.len()
    }

    fn evaluate(&self, x: &[f64]) -> nsga2::Evaluation {
        self.study.costs(&self.study.evaluate(x))
    }
}

/// A case of a case study (its variables, path units) and its run, or why it has none.
pub type CaseRun = (Vec<f64>, Result<crate::vehicle::Run, SampleError>);

/// A design of experiments that has run: its plan (coded units) and every sample.
#[derive(Clone, Debug)]
pub struct Experiment {
    pub method: doe::Method,
    pub coded: Vec<Vec<f64>>,
    pub samples: Vec<Sample>,
}

/// What one measured quantity depends on: the fitted surface (coded units), each variable's
/// main effect, its share and the ranking.
#[derive(Clone, Debug)]
pub struct Sensitivity {
    pub column: String,
    pub fit: Result<doe::Surface, doe::DoeError>,
    pub effects: Vec<f64>,
    pub shares: Vec<f64>,
    /// Variable indices, largest effect first.
    pub ranking: Vec<usize>,
}

impl Study {
    /// Runs a plan, the samples evaluated in parallel (rayon), in plan order.
    ///
    /// # Errors
    /// A plan that cannot be made ([`doe::plan`]).
    pub fn experiment(
        &self,
        method: doe::Method,
        samples: usize,
        seed: u64,
    ) -> Result<Experiment, StudyError> {
        use rayon::prelude::*;
        let bounds = self.bounds();
        let coded = self.plan(method, samples, seed)?;
        let samples = coded
            .par_iter()
            .map(|u| self.evaluate(&doe::to_natural(u, &bounds)))
            .collect();
        Ok(Experiment {
            method,
            coded,
            samples,
        })
    }

    /// The plan's points in coded units: a case study's cases ([`Study::cases`]), or
    /// [`doe::plan`]'s.
    ///
    /// # Errors
    /// A plan that cannot be made, or a case study without cases.
    pub fn plan(
        &self,
        method: doe::Method,
        samples: usize,
        seed: u64,
    ) -> Result<Vec<Vec<f64>>, StudyError> {
        Ok(match method {
            doe::Method::Cases => {
                let bounds = self.bounds();
                self.cases()?
                    .iter()
                    .map(|x| doe::to_coded(x, &bounds))
                    .collect()
            }
            _ => doe::plan(method, self.variables.len(), samples, seed)?,
        })
    }

    /// Each case as (variable index, value), in the order [`Study::cases`] runs them.
    pub fn case_values(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.variables
            .iter()
            .enumerate()
            .flat_map(|(i, v)| v.values.iter().flatten().map(move |value| (i, *value)))
    }

    /// A case study's points (path units): for each variable with `values`, each value with
    /// every other variable as designed.
    ///
    /// # Errors
    /// No variable lists values, or a variable's design value cannot be read.
    pub fn cases(&self) -> Result<Vec<Vec<f64>>, StudyError> {
        let designed: Vec<f64> = self
            .variables
            .iter()
            .map(|v| {
                v.target
                    .get(&self.design)
                    .ok_or_else(|| StudyError::NoValue(v.target.as_str().to_owned()))
            })
            .collect::<Result<_, _>>()?;
        let points: Vec<Vec<f64>> = self
            .case_values()
            .map(|(i, value)| {
                let mut x = designed.clone();
                x[i] = value;
                x
            })
            .collect();
        if points.is_empty() {
            return Err(StudyError::NoCases);
        }
        Ok(points)
    }

    /// Each case's run of the study's `[simulation]` (for `study … doe --method cases --runs`):
    /// the case's variables (path units) and its run, or why it has none.
    ///
    /// # Errors
    /// The study has no `[simulation]`, or no variable lists values.
    pub fn case_runs(&self) -> Result<Vec<CaseRun>, StudyError> {
        use rayon::prelude::*;
        let spec = self.simulation.as_ref().ok_or(StudyError::NoSimulation)?;
        let cases = self.cases()?;
        Ok(cases
            .into_par_iter()
            .map(|x| {
                let run = self
                    .design_at(&x)
                    .and_then(|design| Ok(spec.run(&design).map(|(_, run)| run)?));
                (x, run)
            })
            .collect())
    }

    /// The sensitivity of every objective, then every constraint, from the solved samples.
    pub fn sensitivity(&self, experiment: &Experiment) -> Vec<Sensitivity> {
        self.quantities()
            .iter()
            .enumerate()
            .map(|(q, quantity)| {
                let (points, y): (Vec<Vec<f64>>, Vec<f64>) = experiment
                    .coded
                    .iter()
                    .zip(&experiment.samples)
                    .filter_map(|(u, s)| {
                        let v = s.outcome.as_ref().ok()?;
                        let value = v.objectives.iter().chain(&v.constraints).nth(q)?;
                        Some((u.clone(), *value))
                    })
                    .unzip();
                let fit = doe::fit(&points, &y);
                let effects = fit.as_ref().map_or_else(
                    |_| vec![0.0; self.variables.len()],
                    doe::Surface::main_effects,
                );
                let (shares, ranking) = doe::ranking(&effects);
                Sensitivity {
                    column: quantity.column(),
                    fit,
                    effects,
                    shares,
                    ranking,
                }
            })
            .collect()
    }
}

/// A variable's column in a study's CSV: its path, with its unit where the path's last key
/// does not carry it (`front.hardpoints.tierod_inner.z_mm`).
pub fn variable_column(v: &Variable) -> String {
    let suffix = v.target.unit().key_suffix();
    let path = v.target.as_str();
    if suffix.is_empty() || path.ends_with(suffix) {
        path.to_owned()
    } else {
        format!("{path}_{suffix}")
    }
}
