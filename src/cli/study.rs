//! `hardpoint study` (a design of experiments, NSGA-II on a study file) and `hardpoint
//! optimise --benchmark` (NSGA-II on a standard test problem).

use std::ops::ControlFlow;
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::args::{
    BenchmarkArgs, BenchmarkChoice, DoeArgs, DoeMethodChoice, StudyAction, StudyArgs,
    StudyOptimiseArgs,
};
use super::{CliError, Outcome, emit, warn};
use crate::io::{study_file, study_report};
use crate::study::benchmarks::Benchmark;
use crate::study::doe::Method;
use crate::study::hypervolume::hypervolume;
use crate::study::nsga2::{self, Generation, Options, Problem};
use crate::study::{Sample, Study, StudyProblem};

/// Runs a study file's action.
pub(super) fn run(a: StudyArgs) -> Result<Outcome, CliError> {
    let (study, design_file) =
        study_file::read_study_and_design_file(&a.study).map_err(|e| match e {
            study_file::StudyReadError::File(e) => CliError::File(e),
            study_file::StudyReadError::Malformed(e) => CliError::Design(e),
        })?;
    // Every output checked before the run: none may be the study, its design or another output.
    let mut inputs = vec![("the study file", a.study.as_path())];
    if let Some(file) = &design_file {
        inputs.push(("the study's design file", file.as_path()));
    }
    let outputs = match &a.action {
        StudyAction::Doe(d) => vec![("--out", d.out.as_deref()), ("--runs", d.runs.as_deref())],
        StudyAction::Optimise(o) => vec![
            ("--out", o.out.as_deref()),
            ("--history", o.history.as_deref()),
            ("--write", o.write.as_deref()),
        ],
    };
    super::check_outputs(&outputs, &inputs)?;
    match a.action {
        StudyAction::Doe(d) => doe(&study, &a.study, d),
        StudyAction::Optimise(o) => optimise(&study, &a.study, o),
    }
}

fn doe(study: &Study, path: &Path, a: DoeArgs) -> Result<Outcome, CliError> {
    let method = match a.method {
        DoeMethodChoice::Lhs => Method::LatinHypercube,
        DoeMethodChoice::FullFactorial => Method::FullFactorial,
        DoeMethodChoice::OneAtATime => Method::OneAtATime,
        DoeMethodChoice::CentralComposite => Method::CentralComposite,
        DoeMethodChoice::Cases => Method::Cases,
    };
    if a.runs.is_some() && (method != Method::Cases || study.simulation.is_none()) {
        return Err(CliError::Usage(
            "--runs writes a case study's runs: give --method cases on a study with a [simulation]"
                .into(),
        ));
    }
    let experiment = study
        .experiment(method, a.samples as usize, a.seed)
        .map_err(|e| CliError::Usage(e.to_string()))?;
    let table = study.sensitivity(&experiment);
    if let Some(out) = &a.out {
        let csv = study_report::samples_csv(study, &experiment.samples);
        emit(Some(out), &[path], csv.as_bytes())?;
    }
    if let Some(runs) = &a.runs {
        let cases = study
            .case_runs()
            .map_err(|e| CliError::Usage(e.to_string()))?;
        let names: Vec<String> = study
            .variables
            .iter()
            .map(crate::study::variable_column)
            .collect();
        let step = study.simulation.as_ref().map_or(1e-3, |s| s.step);
        let every = ((0.01 / step).round() as usize).max(1);
        let csv = crate::io::simulation::case_runs_csv(&names, &cases, every);
        emit(Some(runs), &[path], csv.as_bytes())?;
    }
    let text = if a.json {
        study_report::experiment_json(study, &experiment, &table)
    } else {
        study_report::sensitivity_text(study, &experiment, &table)
    };
    emit(None, &[], text.as_bytes())?;
    Ok(Outcome::Done)
}

/// Set by Ctrl-C: the optimiser stops after the generation it is in and keeps its front.
fn interrupted() -> Arc<AtomicBool> {
    super::signals::stop_gracefully().unwrap_or_else(|| {
        warn("Ctrl-C will end the run without keeping its front");
        Arc::new(AtomicBool::new(false))
    })
}

/// A progress bar on standard error (hidden when it is not a terminal).
fn progress_bar(generations: usize) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(generations as u64), ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template(
        "{bar:30} generation {pos}/{len} · {msg} · {elapsed} elapsed, {eta} left",
    ) {
        bar.set_style(style);
    }
    bar
}

/// The hypervolume of a generation's feasible first front, its costs normalised by `scale`
/// (the initial population's feasible range per objective) with reference point 1.1.
fn normalised_hypervolume(generation: &Generation, scale: &[(f64, f64)]) -> Option<f64> {
    let points: Vec<Vec<f64>> = generation
        .front()
        .map(|i| {
            i.evaluation
                .objectives
                .iter()
                .zip(scale)
                .map(|(v, (lo, hi))| (v - lo) / (hi - lo).max(1e-300))
                .collect()
        })
        .collect();
    hypervolume(&points, &vec![1.1; scale.len()])
}

/// Each objective's range over the feasible members of a population.
fn objective_ranges(generation: &Generation, objectives: usize) -> Vec<(f64, f64)> {
    (0..objectives)
        .map(|m| {
            generation
                .population
                .iter()
                .filter(|i| i.evaluation.is_feasible())
                .map(|i| i.evaluation.objectives[m])
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v), hi.max(v))
                })
        })
        .map(|(lo, hi)| if lo <= hi { (lo, hi) } else { (0.0, 1.0) })
        .collect()
}

/// Runs NSGA-II with a progress bar and Ctrl-C; `history` sees every generation.
fn run_nsga2<P: Problem>(
    problem: &P,
    options: &Options,
    mut history: impl FnMut(&Generation),
) -> (Generation, bool) {
    let stop = interrupted();
    let bar = progress_bar(options.generations);
    let mut scale = Vec::new();
    let mut last_draw = Instant::now() - Duration::from_secs(1);
    let result = nsga2::optimise(problem, options, |generation| {
        history(generation);
        if generation.index == 0 {
            scale = objective_ranges(generation, problem.objectives());
        }
        if last_draw.elapsed() >= Duration::from_millis(100)
            || generation.index == options.generations
        {
            last_draw = Instant::now();
            let hv = normalised_hypervolume(generation, &scale).map_or_else(
                || "hypervolume —".to_owned(),
                |v| format!("hypervolume {v:.4}"),
            );
            bar.set_message(format!(
                "{hv} · {} on the front",
                generation.front().count()
            ));
            bar.set_position(generation.index as u64);
        }
        if stop.load(Ordering::SeqCst) {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    });
    bar.finish_and_clear();
    let stopped = stop.load(Ordering::SeqCst);
    (result, stopped)
}

fn optimise(study: &Study, path: &Path, a: StudyOptimiseArgs) -> Result<Outcome, CliError> {
    let options = Options {
        population: a.population as usize,
        generations: a.generations as usize,
        seed: a.seed,
        ..Options::default()
    };
    let problem = StudyProblem::new(study);
    let mut history = String::new();
    let keep_history = a.history.is_some();
    let (last, stopped) = run_nsga2(&problem, &options, |g| {
        if keep_history {
            study_report::history_rows(study, g.index, &g.population, &mut history);
        }
    });
    if stopped {
        warn(&format!(
            "stopped at generation {} of {}; the front so far is written",
            last.index, options.generations
        ));
    }
    // The front as the study measures it (values, not costs), re-measured in parallel.
    let front: Vec<Sample> = {
        use rayon::prelude::*;
        let xs: Vec<&Vec<f64>> = last.front().map(|i| &i.x).collect();
        xs.par_iter().map(|x| study.evaluate(x)).collect()
    };
    if front.is_empty() {
        warn("no design in the last generation meets every constraint");
    }
    if let Some(h) = &a.history {
        emit(Some(h), &[path], history.as_bytes())?;
    }
    if let (Some(pick), Some(write)) = (a.pick, &a.write) {
        write_pick(study, path, &front, pick, write)?;
    }
    emit(
        a.out.as_deref(),
        &[path],
        study_report::front_csv(study, &front).as_bytes(),
    )?;
    Ok(Outcome::Done)
}

/// Writes the design of Pareto point `pick`.
fn write_pick(
    study: &Study,
    path: &Path,
    front: &[Sample],
    pick: usize,
    write: &Path,
) -> Result<(), CliError> {
    let sample = front.get(pick).ok_or_else(|| {
        CliError::Usage(format!(
            "--pick {pick}: the front has {} points (0 to {})",
            front.len(),
            front.len().saturating_sub(1)
        ))
    })?;
    let design = study
        .design_at(&sample.x)
        .map_err(|message| CliError::Study {
            path: path.to_owned(),
            message: message.to_string(),
        })?;
    let text = crate::io::write_design(&design);
    emit(Some(write), &[path], text.as_bytes())
}

/// `optimise --benchmark`.
pub(super) fn benchmark(a: BenchmarkArgs) -> Result<Outcome, CliError> {
    let benchmark = match a.benchmark {
        BenchmarkChoice::Zdt1 => Benchmark::Zdt1,
        BenchmarkChoice::Zdt2 => Benchmark::Zdt2,
        BenchmarkChoice::Zdt3 => Benchmark::Zdt3,
        BenchmarkChoice::Dtlz2 => Benchmark::Dtlz2,
        BenchmarkChoice::Bnh => Benchmark::Bnh,
    };
    let options = Options {
        population: a.population as usize,
        generations: a.generations as usize,
        seed: a.seed,
        ..Options::default()
    };
    let (last, _) = run_nsga2(&benchmark.problem(), &options, |_| {});
    let front: Vec<Vec<f64>> = last
        .front()
        .map(|i| i.evaluation.objectives.clone())
        .collect();
    emit(
        a.out.as_deref(),
        &[],
        study_report::objectives_csv(&front).as_bytes(),
    )?;
    Ok(Outcome::Done)
}
