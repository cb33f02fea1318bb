//! What the `study` and `optimise` commands write: samples, Pareto fronts and histories as CSV
//! (one header row; variables in their path's unit, measured values in their metric's), and
//! the sensitivity of a design of experiments as text or JSON.

use std::fmt::Write as _;

use serde_json::{Value, json};

use crate::study::doe::Terms;
use crate::study::nsga2::Individual;
use crate::study::{Experiment, Sample, Sensitivity, Study, variable_column};

/// A CSV field: numbers in shortest round-trip form, text quoted where it must be.
fn field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\"").replace('\n', " "))
    } else {
        text.to_owned()
    }
}

fn header(study: &Study, first: &str) -> String {
    let mut columns = vec![first.to_owned()];
    columns.extend(study.variables.iter().map(variable_column));
    columns.extend(study.quantities().iter().map(|q| q.column()));
    columns.join(",")
}

/// One row's variables and measured values (empty where the sample failed).
fn values(study: &Study, sample: &Sample) -> Vec<String> {
    let mut out: Vec<String> = sample.x.iter().map(|v| format!("{v}")).collect();
    match &sample.outcome {
        Ok(v) => out.extend(
            v.objectives
                .iter()
                .chain(&v.constraints)
                .map(|v| format!("{v}")),
        ),
        Err(_) => out.extend(std::iter::repeat_n(String::new(), study.quantities().len())),
    }
    out
}

/// Every sample: `sample`, the variables, each objective and constraint, `feasible` and
/// `failure` (why the design gave nothing, empty when it solved).
pub fn samples_csv(study: &Study, samples: &[Sample]) -> String {
    let mut out = format!("{},feasible,failure\n", header(study, "sample"));
    for (i, s) in samples.iter().enumerate() {
        let feasible = study.costs(s).is_feasible();
        let failure = s
            .outcome
            .as_ref()
            .err()
            .map_or(String::new(), |e| field(&e.to_string()));
        let _ = writeln!(
            out,
            "{i},{},{feasible},{failure}",
            values(study, s).join(",")
        );
    }
    out
}

/// The Pareto front: `point` (what `--pick` takes), the variables and the measured values.
pub fn front_csv(study: &Study, front: &[Sample]) -> String {
    let mut out = format!("{}\n", header(study, "point"));
    for (i, s) in front.iter().enumerate() {
        let _ = writeln!(out, "{i},{}", values(study, s).join(","));
    }
    out
}

/// One generation's individuals for `--history`: `generation`, the variables, the costs the
/// optimiser minimised (`cost_` + column), the total violation and the rank.
pub fn history_rows(study: &Study, generation: usize, population: &[Individual], out: &mut String) {
    if out.is_empty() {
        let mut columns = vec!["generation".to_owned()];
        columns.extend(study.variables.iter().map(variable_column));
        columns.extend(
            study
                .objectives
                .iter()
                .map(|o| format!("cost_{}", o.quantity.column())),
        );
        columns.extend(["violation".to_owned(), "rank".to_owned()]);
        let _ = writeln!(out, "{}", columns.join(","));
    }
    for i in population {
        let mut row = vec![generation.to_string()];
        row.extend(i.x.iter().map(|v| format!("{v}")));
        row.extend(i.evaluation.objectives.iter().map(|v| format!("{v}")));
        row.push(format!("{}", i.evaluation.violation));
        row.push(i.rank.to_string());
        let _ = writeln!(out, "{}", row.join(","));
    }
}

/// A benchmark's front: `f1,f2[,f3]`.
pub fn objectives_csv(points: &[Vec<f64>]) -> String {
    let n = points.first().map_or(2, Vec::len);
    let mut out = (1..=n)
        .map(|i| format!("f{i}"))
        .collect::<Vec<_>>()
        .join(",");
    out.push('\n');
    for p in points {
        let row: Vec<String> = p.iter().map(|v| format!("{v}")).collect();
        let _ = writeln!(out, "{}", row.join(","));
    }
    out
}

fn terms_name(terms: Terms) -> &'static str {
    match terms {
        Terms::Linear => "linear",
        Terms::Quadratic => "linear + quadratic",
        Terms::Full => "linear + quadratic + interactions",
    }
}

/// The sensitivity for people: per measured quantity the fit, R² and the ranked effects.
pub fn sensitivity_text(study: &Study, experiment: &Experiment, table: &[Sensitivity]) -> String {
    let failed = experiment
        .samples
        .iter()
        .filter(|s| s.outcome.is_err())
        .count();
    let mut out = format!(
        "{}: {} plan, {} samples ({failed} could not be evaluated)\n\
         Coefficients in coded units (u = -1 at a variable's min, +1 at its max); \
         main effect = span of the surface along the variable through the centre.\n",
        study.design.name,
        experiment.method.name(),
        experiment.samples.len(),
    );
    for s in table {
        let _ = writeln!(out, "\n{}", s.column);
        let fit = match &s.fit {
            Ok(fit) => fit,
            Err(e) => {
                let _ = writeln!(out, "  no fit: {e}");
                continue;
            }
        };
        let _ = writeln!(
            out,
            "  {} surface over {} points, R² = {:.6}, intercept {:.6e}",
            terms_name(fit.terms),
            fit.points,
            fit.r_squared,
            fit.intercept
        );
        let _ = writeln!(
            out,
            "  {:>4}  {:<44} {:>13} {:>13} {:>13} {:>7}",
            "rank", "variable", "linear", "quadratic", "main effect", "share"
        );
        for (rank, &i) in s.ranking.iter().enumerate() {
            let _ = writeln!(
                out,
                "  {:>4}  {:<44} {:>13.5e} {:>13.5e} {:>13.5e} {:>6.1}%",
                rank + 1,
                variable_column(&study.variables[i]),
                fit.linear[i],
                fit.quadratic[i],
                s.effects[i],
                100.0 * s.shares[i]
            );
        }
        for &(i, j, b) in fit.interactions.iter().filter(|t| t.2 != 0.0) {
            let _ = writeln!(
                out,
                "        interaction {} × {}: {b:.5e}",
                variable_column(&study.variables[i]),
                variable_column(&study.variables[j])
            );
        }
    }
    out
}

/// The samples and the sensitivity as JSON.
pub fn experiment_json(study: &Study, experiment: &Experiment, table: &[Sensitivity]) -> String {
    let names: Vec<String> = study.variables.iter().map(variable_column).collect();
    let columns: Vec<String> = study.quantities().iter().map(|q| q.column()).collect();
    let samples: Vec<Value> = experiment
        .samples
        .iter()
        .map(|s| {
            let variables: serde_json::Map<String, Value> = names
                .iter()
                .cloned()
                .zip(s.x.iter().map(|v| json!(v)))
                .collect();
            match &s.outcome {
                Ok(v) => {
                    let measured: serde_json::Map<String, Value> = columns
                        .iter()
                        .cloned()
                        .zip(v.objectives.iter().chain(&v.constraints).map(|v| json!(v)))
                        .collect();
                    json!({"variables": variables, "values": measured,
                           "feasible": study.costs(s).is_feasible(), "failure": null})
                }
                Err(e) => {
                    json!({"variables": variables, "values": null, "feasible": false, "failure": e.to_string()})
                }
            }
        })
        .collect();
    let sensitivity: Vec<Value> = table
        .iter()
        .map(|s| match &s.fit {
            Err(e) => json!({"quantity": s.column, "fit": null, "failure": e.to_string()}),
            Ok(fit) => {
                let effects: Vec<Value> = s
                    .ranking
                    .iter()
                    .map(|&i| {
                        json!({"variable": names[i], "linear": fit.linear[i],
                               "quadratic": fit.quadratic[i], "main_effect": s.effects[i],
                               "share": s.shares[i]})
                    })
                    .collect();
                let interactions: Vec<Value> = fit
                    .interactions
                    .iter()
                    .map(|&(i, j, b)| json!({"variables": [names[i], names[j]], "coefficient": b}))
                    .collect();
                json!({"quantity": s.column, "terms": terms_name(fit.terms), "points": fit.points,
                       "r_squared": fit.r_squared, "intercept": fit.intercept,
                       "effects": effects, "interactions": interactions})
            }
        })
        .collect();
    super::json::pretty(&json!({
        "design": study.design.name,
        "method": experiment.method.name(),
        "samples": samples,
        "sensitivity": sensitivity,
    }))
}
