//! The Study window's runs: the window's draft made a [`Study`] on the current design, run on
//! a background thread (a DOE in chunks, or NSGA-II generation by generation) that reports
//! through a channel, so the window keeps drawing; cancel stops it after the chunk or
//! generation in progress and keeps what it found.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};

use eframe::egui;

use crate::design_path::DesignPath;
use crate::kinematics::Design;
use crate::study::nsga2::{Generation, Options};
use crate::study::{
    Constraint, Experiment, Objective, Quantity, Reduce, Sensitivity, Study, StudyProblem,
    Variable, doe, variable_column,
};
use crate::ui::MotionChoice;
use crate::ui::study_ui::{
    CaseCurves, ConstraintDraft, DoeChoice, GoalChoice, ObjectiveDraft, QuantityDraft,
    ReduceChoice, StudyDraft, StudyPoint, StudyRun, StudyStatus, VariableDraft, goal_of,
};

/// What the worker thread reports.
enum Report {
    Progress {
        done: usize,
        total: usize,
        what: &'static str,
        points: Option<Vec<StudyPoint>>,
    },
    Doe(Vec<StudyPoint>, Vec<Sensitivity>),
    Cases(CaseCurves),
    Finished(String),
}

/// A study run and its results.
#[derive(Default)]
pub struct StudyRunner {
    pub status: StudyStatus,
    /// The study the results belong to.
    study: Option<Study>,
    reports: Option<Receiver<Report>>,
    cancel: Arc<AtomicBool>,
}

/// The study a draft describes, on `design`.
///
/// # Errors
/// The first variable, objective or constraint that does not resolve, or a study with no
/// variable or objective.
pub fn study_of(
    draft: &StudyDraft,
    design: &Design,
    simulation: Option<crate::vehicle::SimulationSpec>,
) -> Result<Study, String> {
    let mut variables = Vec::new();
    for (i, v) in draft.variables.iter().enumerate() {
        let target =
            DesignPath::resolve(&v.path, design).map_err(|e| format!("variable {}: {e}", i + 1))?;
        if !(v.min.is_finite() && v.max.is_finite() && v.min < v.max) {
            return Err(format!(
                "variable {} ({}): min must be below max",
                i + 1,
                v.path
            ));
        }
        let values =
            values_of(&v.values).map_err(|e| format!("variable {} ({}): {e}", i + 1, v.path))?;
        variables.push(Variable {
            target,
            min: v.min,
            max: v.max,
            scale: None,
            values,
        });
    }
    let quantity = |q: &QuantityDraft, what: &str| {
        let reduce = match q.reduce {
            ReduceChoice::ValueAt => Reduce::ValueAt(q.at),
            ReduceChoice::Rms => Reduce::Rms,
            ReduceChoice::MaxAbs => Reduce::MaxAbs,
            ReduceChoice::Slope => Reduce::Slope,
            ReduceChoice::Span => Reduce::Span,
        };
        Quantity::parse(
            &q.metric,
            Some(q.motion.motion()),
            Some((q.from, q.to)),
            Some(reduce),
        )
        .map_err(|e| format!("{what}: {e}"))
    };
    let objectives = draft
        .objectives
        .iter()
        .enumerate()
        .map(|(i, o)| {
            Ok(Objective {
                quantity: quantity(&o.quantity, &format!("objective {}", i + 1))?,
                goal: goal_of(o.goal, o.target),
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    let constraints = draft
        .constraints
        .iter()
        .enumerate()
        .map(|(i, c)| {
            Ok(Constraint {
                quantity: quantity(&c.quantity, &format!("constraint {}", i + 1))?,
                min: c.min,
                max: c.max,
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    if variables.is_empty() || objectives.is_empty() {
        return Err("a study needs at least one variable and one objective".into());
    }
    let study = Study {
        design: design.clone(),
        variables,
        objectives,
        constraints,
        check: crate::study::DesignCheck(crate::io::check_design),
        simulation,
    };
    for v in &study.variables {
        for bound in [v.min, v.max] {
            study_bound_ok(&study, v, bound)?;
        }
    }
    // Every quantity on the design itself, so a misnamed metric stops here, not in every sample.
    let quantities = study.quantities();
    let mut measured = crate::study::Measured::new(&study.design, &quantities)
        .with_simulation(study.simulation.as_ref());
    for q in &quantities {
        measured
            .value(q)
            .map_err(|e| format!("on the design itself: {e}"))?;
    }
    Ok(study)
}

/// A variable's case values as typed: numbers separated by commas (or spaces); none where
/// the text is blank.
fn values_of(text: &str) -> Result<Option<Vec<f64>>, String> {
    let fields: Vec<&str> = text
        .split([',', ' ', ';'])
        .map(str::trim)
        .filter(|f| !f.is_empty())
        .collect();
    if fields.is_empty() {
        return Ok(None);
    }
    fields
        .iter()
        .map(|f| match f.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(format!("values: `{f}` is not a number")),
        })
        .collect::<Result<Vec<f64>, String>>()
        .map(Some)
}

/// Each case's name, in the order [`Study::cases`] runs them: the variable and its value.
fn case_names(study: &Study) -> Vec<String> {
    study
        .case_values()
        .map(|(i, value)| {
            let v = &study.variables[i];
            format!(
                "{} = {value} {}",
                v.target.as_str(),
                v.target.unit().symbol()
            )
            .trim_end()
            .to_owned()
        })
        .collect()
}

/// A case study's runs as one overlay: the ramp steer and constant radius the body's roll
/// against lateral acceleration (their figure), the others yaw rate against time.
fn case_curves(study: &Study, runs: &[crate::study::CaseRun]) -> Option<CaseCurves> {
    use crate::units::{G, rad_to_deg};
    use crate::vehicle::Manoeuvre;
    let spec = study.simulation.as_ref()?;
    let against_ay = matches!(
        spec.manoeuvre,
        Manoeuvre::RampSteer { .. } | Manoeuvre::ConstantRadius { .. }
    );
    let (x_label, y_label) = if against_ay {
        ("Lateral acceleration (g)", "Roll (deg)")
    } else {
        ("Time (s)", "Yaw rate (deg/s)")
    };
    // Every 10th sample (10 ms at the usual 1 ms step): enough for a curve on screen.
    let cases = case_names(study)
        .into_iter()
        .zip(runs)
        .map(|(name, (_, run))| {
            let curve = run
                .as_ref()
                .map(|run| {
                    run.samples
                        .iter()
                        .step_by(10)
                        .map(|s| {
                            if against_ay {
                                [s.reading.lateral_acceleration / G, rad_to_deg(s.roll)]
                            } else {
                                [s.time, rad_to_deg(s.reading.yaw_rate)]
                            }
                        })
                        .collect()
                })
                .map_err(|e| e.to_string());
            (name, curve)
        })
        .collect();
    Some(CaseCurves {
        x_label: x_label.into(),
        y_label: y_label.into(),
        cases,
    })
}

/// Whether the study's design with `v` at `bound` (the others as designed) passes the design's
/// own checks.
fn study_bound_ok(study: &Study, v: &Variable, bound: f64) -> Result<(), String> {
    // The window's message: which variable, at which bound.
    study
        .check
        .at(&study.design, &v.target, bound)
        .map_err(|e| format!("{} = {bound}: not a valid design: {e}", v.target.as_str()))
}

/// The draft of a study (what the window edits): its variables' bounds as values.
pub fn draft_of(study: &Study, base: &StudyDraft) -> Result<StudyDraft, String> {
    let quantity = |q: &Quantity| -> Result<QuantityDraft, String> {
        Ok(match q {
            Quantity::Figure(figure) => QuantityDraft {
                metric: figure.path(),
                motion: MotionChoice::Bump,
                from: 0.0,
                to: 0.0,
                reduce: ReduceChoice::Rms,
                at: 0.0,
            },
            Quantity::Sweep {
                motion,
                range,
                reduce,
                ..
            } => {
                let (reduce, at) = match reduce {
                    Reduce::ValueAt(at) => (ReduceChoice::ValueAt, *at),
                    Reduce::Rms => (ReduceChoice::Rms, 0.0),
                    Reduce::MaxAbs => (ReduceChoice::MaxAbs, 0.0),
                    Reduce::Slope => (ReduceChoice::Slope, 0.0),
                    Reduce::Span => (ReduceChoice::Span, 0.0),
                    Reduce::RmsErrorTo(_) => {
                        return Err(format!(
                            "{}: the window cannot edit a target curve (rms_error_to); run it with `hardpoint study`",
                            q.name()
                        ));
                    }
                };
                QuantityDraft {
                    metric: q.name(),
                    motion: match motion {
                        crate::kinematics::Motion::Bump => MotionChoice::Bump,
                        crate::kinematics::Motion::Roll => MotionChoice::Roll,
                        crate::kinematics::Motion::Steer => MotionChoice::Steer,
                    },
                    from: range.0,
                    to: range.1,
                    reduce,
                    at,
                }
            }
        })
    };
    Ok(StudyDraft {
        variables: study
            .variables
            .iter()
            .map(|v| VariableDraft {
                path: v.target.as_str().to_owned(),
                min: v.min,
                max: v.max,
                values: v
                    .values
                    .iter()
                    .flatten()
                    .map(|x| x.to_string())
                    .collect::<Vec<_>>()
                    .join(", "),
            })
            .collect(),
        objectives: study
            .objectives
            .iter()
            .map(|o| {
                let (goal, target) = match o.goal {
                    crate::study::Goal::Minimise => (GoalChoice::Minimise, 0.0),
                    crate::study::Goal::Maximise => (GoalChoice::Maximise, 0.0),
                    crate::study::Goal::Target(t) => (GoalChoice::Target, t),
                };
                Ok(ObjectiveDraft {
                    quantity: quantity(&o.quantity)?,
                    goal,
                    target,
                })
            })
            .collect::<Result<_, String>>()?,
        constraints: study
            .constraints
            .iter()
            .map(|c| {
                Ok(ConstraintDraft {
                    quantity: quantity(&c.quantity)?,
                    min: c.min,
                    max: c.max,
                })
            })
            .collect::<Result<_, String>>()?,
        // A study that lists values is a case study: it opens ready to run its cases.
        doe: if study.variables.iter().any(|v| v.values.is_some()) {
            DoeChoice::Cases
        } else {
            base.doe
        },
        ..base.clone()
    })
}

/// A result point from an evaluated sample: measured objective values, except a target goal's
/// distance from its target.
fn point_of(study: &Study, sample: &crate::study::Sample) -> StudyPoint {
    let costs = study.costs(sample);
    let objectives = match &sample.outcome {
        Ok(values) => study
            .objectives
            .iter()
            .zip(&values.objectives)
            .map(|(o, v)| match o.goal {
                crate::study::Goal::Target(t) => (v - t).abs(),
                _ => *v,
            })
            .collect(),
        Err(_) => vec![f64::NAN; study.objectives.len()],
    };
    StudyPoint {
        x: sample.x.clone(),
        objectives,
        feasible: costs.is_feasible(),
    }
}

/// A generation's first front as points (costs turned back into values where they can be).
fn front_points(study: &Study, generation: &Generation) -> Vec<StudyPoint> {
    generation
        .front()
        .map(|i| StudyPoint {
            x: i.x.clone(),
            objectives: study
                .objectives
                .iter()
                .zip(&i.evaluation.objectives)
                .map(|(o, c)| match o.goal {
                    crate::study::Goal::Maximise => -c,
                    _ => *c,
                })
                .collect(),
            feasible: true,
        })
        .collect()
}

/// Runs a DOE, reporting every chunk of samples.
fn run_doe(
    study: &Study,
    draft: &StudyDraft,
    cancel: &AtomicBool,
    send: &Sender<Report>,
    wake: &egui::Context,
) -> String {
    use rayon::prelude::*;
    let bounds = study.bounds();
    let cases = draft.doe == DoeChoice::Cases;
    let coded = match study.plan(draft.doe.method(), draft.samples as usize, draft.seed) {
        Ok(c) => c,
        Err(e) => return e.to_string(),
    };
    let mut samples = Vec::with_capacity(coded.len());
    for chunk in coded.chunks(16) {
        if cancel.load(Ordering::SeqCst) {
            break;
        }
        let evaluated: Vec<_> = chunk
            .par_iter()
            .map(|u| study.evaluate(&doe::to_natural(u, &bounds)))
            .collect();
        samples.extend(evaluated);
        let _ = send.send(Report::Progress {
            done: samples.len(),
            total: coded.len(),
            what: "samples",
            points: None,
        });
        wake.request_repaint();
    }
    let done = samples.len();
    let experiment = Experiment {
        method: draft.doe.method(),
        coded: coded[..done].to_vec(),
        samples,
    };
    let sensitivity = study.sensitivity(&experiment);
    let points = experiment
        .samples
        .iter()
        .map(|s| point_of(study, s))
        .collect();
    let failed = experiment
        .samples
        .iter()
        .filter(|s| s.outcome.is_err())
        .count();
    let _ = send.send(Report::Doe(points, sensitivity));
    // A case study with a manoeuvre: each case's run, overlaid (run again: the samples above
    // keep only their figures).
    if cases
        && done == coded.len()
        && !cancel.load(Ordering::SeqCst)
        && let Ok(runs) = study.case_runs()
        && let Some(curves) = case_curves(study, &runs)
    {
        let _ = send.send(Report::Cases(curves));
        wake.request_repaint();
    }
    format!(
        "{} plan: {done} of {} samples, {failed} could not be evaluated",
        draft.doe.method().name(),
        coded.len()
    )
}

/// Runs NSGA-II, reporting every generation's front.
fn run_nsga2(
    study: &Study,
    draft: &StudyDraft,
    cancel: &AtomicBool,
    send: &Sender<Report>,
    wake: &egui::Context,
) -> String {
    let options = Options {
        population: draft.population as usize,
        generations: draft.generations as usize,
        seed: draft.seed,
        ..Options::default()
    };
    let last = crate::study::nsga2::optimise(&StudyProblem::new(study), &options, |g| {
        let _ = send.send(Report::Progress {
            done: g.index,
            total: options.generations,
            what: "generations",
            points: Some(front_points(study, g)),
        });
        wake.request_repaint();
        if cancel.load(Ordering::SeqCst) {
            std::ops::ControlFlow::Break(())
        } else {
            std::ops::ControlFlow::Continue(())
        }
    });
    format!(
        "NSGA-II: {} generations, {} evaluations, {} designs on the front",
        last.index,
        last.evaluations,
        last.front().count()
    )
}

impl StudyRunner {
    /// Starts a run of `draft` on `design`; a study that cannot be made is the status message.
    pub fn start(
        &mut self,
        draft: &StudyDraft,
        (design, simulation): (&Design, Option<crate::vehicle::SimulationSpec>),
        run: StudyRun,
        wake: &egui::Context,
    ) {
        if self.status.running {
            return;
        }
        let study = match study_of(draft, design, simulation) {
            Ok(s) => s,
            Err(e) => {
                self.status.message = e;
                return;
            }
        };
        let (send, receive) = channel();
        self.cancel = Arc::new(AtomicBool::new(false));
        self.status = StudyStatus {
            running: true,
            progress_text: "starting".into(),
            variables: study.variables.iter().map(variable_column).collect(),
            objectives: study
                .objectives
                .iter()
                .map(|o| o.quantity.column())
                .collect(),
            ..StudyStatus::default()
        };
        let worker_study = study.clone();
        let worker_draft = draft.clone();
        let cancel = Arc::clone(&self.cancel);
        let wake = wake.clone();
        let spawned = std::thread::Builder::new()
            .name("study".into())
            .spawn(move || {
                let message = match run {
                    StudyRun::Doe => run_doe(&worker_study, &worker_draft, &cancel, &send, &wake),
                    StudyRun::Optimise => {
                        run_nsga2(&worker_study, &worker_draft, &cancel, &send, &wake)
                    }
                };
                let _ = send.send(Report::Finished(message));
                wake.request_repaint();
            });
        match spawned {
            Ok(_) => {
                self.study = Some(study);
                self.reports = Some(receive);
            }
            Err(e) => {
                self.status.running = false;
                self.status.message = format!("cannot start the study: {e}");
            }
        }
    }

    /// Stops the run after its current chunk or generation.
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::SeqCst);
    }

    /// Takes what the worker reported; whether anything arrived.
    pub fn poll(&mut self) -> bool {
        let Some(reports) = &self.reports else {
            return false;
        };
        let mut changed = false;
        while let Ok(report) = reports.try_recv() {
            changed = true;
            match report {
                Report::Progress {
                    done,
                    total,
                    what,
                    points,
                } => {
                    self.status.progress = done as f32 / total.max(1) as f32;
                    self.status.progress_text = format!("{done} of {total} {what}");
                    if let Some(points) = points {
                        self.status.points = points;
                        self.status.preview = None;
                    }
                }
                Report::Doe(points, sensitivity) => {
                    self.status.points = points;
                    self.status.sensitivity = sensitivity;
                }
                Report::Cases(curves) => self.status.case_curves = Some(curves),
                Report::Finished(message) => {
                    self.status.running = false;
                    self.status.message = if self.cancel.load(Ordering::SeqCst) {
                        format!("cancelled: {message}")
                    } else {
                        message
                    };
                }
            }
        }
        if !self.status.running {
            self.reports = None;
        }
        changed
    }

    /// `design` with the variables of result point `index`, or why not.
    pub fn design_of(&self, index: usize, design: &Design) -> Result<Design, String> {
        let study = self.study.as_ref().ok_or("no study has run")?;
        let point = self.status.points.get(index).ok_or("no such point")?;
        let mut out = design.clone();
        for (v, &x) in study.variables.iter().zip(&point.x) {
            let path = DesignPath::resolve(v.target.as_str(), &out).map_err(|e| e.to_string())?;
            path.set(&mut out, x).map_err(|e| e.to_string())?;
        }
        Ok(out)
    }
}
