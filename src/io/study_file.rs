//! Study files (TOML, README "Studies"): reading, with errors that name the file, line and key
//! ([`DesignError`], the design files' error), and writing.
//!
//! Strict as design files are: unknown keys, a bound whose key does not carry the variable's
//! unit (`min_mm` for a coordinate, `min_n_per_mm` for a spring rate), an empty range, a
//! metric that does not exist or that the study's design does not give are errors.

use std::fmt::Write as _;
use std::ops::Range;
use std::path::{Path, PathBuf};

use toml_edit::{Document, Item, Table, Value};

use super::design_file::DesignError;
use crate::design_path::DesignPath;
use crate::kinematics::{Design, Motion};
use crate::study::{Constraint, Goal, Objective, Quantity, Reduce, Study, Variable};

/// Where a study's design comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DesignSource {
    /// The built-in default design (`design = "default"`).
    Default,
    /// A design file, as written in the study (relative to the study file's folder).
    File(String),
}

/// A study file's contents before its design is loaded.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyText {
    pub design: DesignSource,
    /// The line of the `design` key (for an error about the file it names).
    design_line: usize,
    text: String,
    /// The study file's folder, where `[simulation] tyres` is found (the working folder for a
    /// text read from nowhere).
    folder: PathBuf,
    /// The design file, beside which its axles' `tyre_file`s are found.
    design_file: Option<PathBuf>,
}

/// The design a study names, then the study on it.
///
/// # Errors
/// A syntax error, a missing or malformed `design` key.
pub fn study_design(text: &str) -> Result<StudyText, DesignError> {
    let doc = parse(text)?;
    let reader = Reader { text };
    let design = reader.string(doc.as_table(), "design", "")?;
    let design_line = doc
        .as_table()
        .get("design")
        .and_then(|item| item.span())
        .map_or(1, |span| line_of(text, span.start));
    Ok(StudyText {
        design_line,
        design: if design == "default" {
            DesignSource::Default
        } else {
            DesignSource::File(design)
        },
        text: text.to_owned(),
        folder: PathBuf::from("."),
        design_file: None,
    })
}

impl StudyText {
    /// The same study, its relative paths read from `folder`.
    pub fn in_folder(mut self, folder: &Path) -> StudyText {
        self.folder = folder.to_owned();
        self
    }

    /// The same study, its design's tyre files read beside `file`.
    pub fn with_design_file(mut self, file: Option<&Path>) -> StudyText {
        self.design_file = file.map(Path::to_owned);
        self
    }

    /// The study on `design` (the one [`StudyText::design`] names): every variable resolved
    /// against it, every objective and constraint measured on it once, so a name it does not
    /// give is an error at its line.
    ///
    /// # Errors
    /// [`DesignError`] naming the line and key.
    pub fn study(&self, design: Design) -> Result<Study, DesignError> {
        let doc = parse(&self.text)?;
        let reader = Reader { text: &self.text };
        let root = doc.as_table();
        reader.only(
            root,
            "",
            &[
                "design",
                "variable",
                "objective",
                "constraint",
                "simulation",
            ],
        )?;
        let simulation = match root.get("simulation") {
            None => None,
            Some(Item::Table(table)) => Some(reader.simulation(
                table,
                &self.folder,
                (&design, self.design_file.as_deref()),
            )?),
            Some(item) => {
                return Err(DesignError {
                    expected: Some("a [simulation] table".into()),
                    ..reader.at(
                        item.span().unwrap_or(0..0),
                        Some("simulation"),
                        "not a table",
                    )
                });
            }
        };
        let tables = |key: &str| reader.tables(root, key);
        let mut variables = Vec::new();
        for (i, (table, span)) in tables("variable")?.into_iter().enumerate() {
            variables.push(reader.variable(table, &format!("variable[{i}]"), span, &design)?);
        }
        if variables.is_empty() {
            return Err(reader.at(
                0..0,
                None,
                "a study varies at least one number: add a [[variable]]",
            ));
        }
        let mut objectives = Vec::new();
        let mut objective_spans = Vec::new();
        for (i, (table, span)) in tables("objective")?.into_iter().enumerate() {
            let key = format!("objective[{i}]");
            objectives.push(reader.objective(table, &key, span.clone())?);
            objective_spans.push((
                key,
                table.get("metric").and_then(Item::span).unwrap_or(span),
            ));
        }
        if objectives.is_empty() {
            return Err(reader.at(0..0, None, "a study needs at least one [[objective]]"));
        }
        let mut constraints = Vec::new();
        let mut constraint_spans = Vec::new();
        for (i, (table, span)) in tables("constraint")?.into_iter().enumerate() {
            let key = format!("constraint[{i}]");
            constraints.push(reader.constraint(table, &key, span.clone())?);
            constraint_spans.push((
                key,
                table.get("metric").and_then(Item::span).unwrap_or(span),
            ));
        }
        let study = Study {
            design,
            variables,
            objectives,
            constraints,
            check: crate::study::DesignCheck(super::check_design),
            simulation,
        };
        // Every quantity on the design itself: a name it does not give fails here, at its line.
        let quantities = study.quantities();
        let mut measured = crate::study::Measured::new(&study.design, &quantities)
            .with_simulation(study.simulation.as_ref());
        for (q, (key, span)) in quantities
            .iter()
            .zip(objective_spans.iter().chain(&constraint_spans))
        {
            if let Err(e) = measured.value(q) {
                return Err(reader.at(
                    span.clone(),
                    Some(&format!("{key}.metric")),
                    &format!("the study's own design does not give it: {e}"),
                ));
            }
        }
        Ok(study)
    }
}

/// Why a study file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum StudyReadError {
    /// The study file (or its design file) cannot be read at all.
    #[error(transparent)]
    File(#[from] super::files::FileError),
    /// A malformed study or design file: file, line and key.
    #[error("{0}")]
    Malformed(Box<DesignError>),
}

impl From<DesignError> for StudyReadError {
    fn from(e: DesignError) -> Self {
        StudyReadError::Malformed(Box::new(e))
    }
}

/// A study read from a file, its design loaded from where it says (relative to the file).
///
/// # Errors
/// The study file's or the design file's error, naming its file.
pub fn read_study(path: &Path) -> Result<Study, StudyReadError> {
    read_study_and_design_file(path).map(|(study, _)| study)
}

/// [`read_study`], and the design file the study names (`None` for the built-in default): the
/// input no output of the study may overwrite. A design file that cannot be read is an error
/// at the study file's `design` line, naming both files.
///
/// # Errors
/// As [`read_study`].
pub fn read_study_and_design_file(path: &Path) -> Result<(Study, Option<PathBuf>), StudyReadError> {
    let text = super::files::read_text(path)?;
    let head = study_design(&text)
        .map_err(|e| e.in_file(path))?
        .in_folder(path.parent().unwrap_or(Path::new(".")));
    let (design, file) = match &head.design {
        DesignSource::Default => (super::presets::default_design()?, None),
        DesignSource::File(name) => {
            let file = path.parent().unwrap_or(Path::new(".")).join(name);
            let design_text = super::files::read_text(&file).map_err(|e| DesignError {
                file: Some(path.to_owned()),
                line: head.design_line,
                key: Some("design".into()),
                message: format!("the study's design file: {e}"),
                expected: Some("a design file, relative to the study's folder".into()),
            })?;
            let mut design = super::parse_design(&design_text).map_err(|e| e.in_file(&file))?;
            let folder = file.parent().unwrap_or(Path::new("."));
            super::stiffness_file::read_stiffness_files(&mut design, folder)?;
            (design, Some(file))
        }
    };
    let head = head.with_design_file(file.as_deref());
    Ok((head.study(design).map_err(|e| e.in_file(path))?, file))
}

fn parse(text: &str) -> Result<Document<&str>, DesignError> {
    Document::parse(text).map_err(|e| DesignError {
        file: None,
        line: e.span().map_or(1, |s| line_of(text, s.start)),
        key: None,
        message: e.message().trim().to_owned(),
        expected: None,
    })
}

/// The 1-based line of a byte offset.
fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|b| **b == b'\n')
        .count()
        + 1
}

struct Reader<'a> {
    text: &'a str,
}

/// What a variable's table gives: `min…`, `max…`, `scale`, `values`.
type GivenBounds<'a> = (
    Option<f64>,
    Option<f64>,
    Option<(f64, f64)>,
    Option<&'a [f64]>,
);

impl Reader<'_> {
    fn at(&self, span: Range<usize>, key: Option<&str>, message: &str) -> DesignError {
        DesignError {
            file: None,
            line: line_of(self.text, span.start),
            key: key.map(str::to_owned),
            message: message.to_owned(),
            expected: None,
        }
    }

    /// Errors on any key of `table` not in `allowed`.
    fn only(&self, table: &Table, prefix: &str, allowed: &[&str]) -> Result<(), DesignError> {
        for (key, item) in table.iter() {
            if !allowed.contains(&key) {
                let span = item
                    .span()
                    .or_else(|| table.key(key).and_then(|k| k.span()));
                return Err(DesignError {
                    expected: Some(format!("one of {}", allowed.join(", "))),
                    ..self.at(
                        span.unwrap_or(0..0),
                        Some(&join(prefix, key)),
                        "unknown key",
                    )
                });
            }
        }
        Ok(())
    }

    /// The `[[key]]` tables of `root`, with their spans.
    fn tables<'t>(
        &self,
        root: &'t Table,
        key: &str,
    ) -> Result<Vec<(&'t Table, Range<usize>)>, DesignError> {
        match root.get(key) {
            None => Ok(Vec::new()),
            Some(Item::ArrayOfTables(array)) => Ok(array
                .iter()
                .map(|t| (t, t.span().unwrap_or(0..0)))
                .collect()),
            Some(item) => Err(DesignError {
                expected: Some(format!("[[{key}]] tables")),
                ..self.at(
                    item.span().unwrap_or(0..0),
                    Some(key),
                    "not a list of tables",
                )
            }),
        }
    }

    fn value<'t>(&self, table: &'t Table, key: &str) -> Option<(&'t Value, Range<usize>)> {
        let item = table.get(key)?;
        let value = item.as_value()?;
        Some((value, value.span().unwrap_or(0..0)))
    }

    fn string(&self, table: &Table, key: &str, prefix: &str) -> Result<String, DesignError> {
        let Some(item) = table.get(key) else {
            return Err(DesignError {
                expected: Some("a string".into()),
                ..self.at(
                    table.span().unwrap_or(0..0),
                    Some(&join(prefix, key)),
                    "missing",
                )
            });
        };
        item.as_str().map(str::to_owned).ok_or_else(|| DesignError {
            expected: Some("a string".into()),
            ..self.at(
                item.span().unwrap_or(0..0),
                Some(&join(prefix, key)),
                "not a string",
            )
        })
    }

    fn optional_string(
        &self,
        table: &Table,
        key: &str,
        prefix: &str,
    ) -> Result<Option<String>, DesignError> {
        if table.contains_key(key) {
            self.string(table, key, prefix).map(Some)
        } else {
            Ok(None)
        }
    }

    /// A finite number (an integer is one too).
    fn number(&self, table: &Table, key: &str, prefix: &str) -> Result<Option<f64>, DesignError> {
        let Some((value, span)) = self.value(table, key) else {
            return match table.get(key) {
                Some(item) => Err(self.at(
                    item.span().unwrap_or(0..0),
                    Some(&join(prefix, key)),
                    "not a number",
                )),
                None => Ok(None),
            };
        };
        let v = value
            .as_float()
            .or_else(|| value.as_integer().map(|i| i as f64))
            .ok_or_else(|| self.at(span.clone(), Some(&join(prefix, key)), "not a number"))?;
        if !v.is_finite() {
            return Err(self.at(
                span,
                Some(&join(prefix, key)),
                &format!("must be finite (got {v})"),
            ));
        }
        Ok(Some(v))
    }

    /// `[a, b]` of finite numbers.
    fn pair(
        &self,
        table: &Table,
        key: &str,
        prefix: &str,
    ) -> Result<Option<(f64, f64)>, DesignError> {
        let Some(item) = table.get(key) else {
            return Ok(None);
        };
        let span = item.span().unwrap_or(0..0);
        let bad = || DesignError {
            expected: Some("[low, high] of finite numbers".into()),
            ..self.at(
                span.clone(),
                Some(&join(prefix, key)),
                "not a pair of numbers",
            )
        };
        let array = item.as_array().ok_or_else(bad)?;
        let numbers: Vec<f64> = array
            .iter()
            .filter_map(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
            .filter(|v| v.is_finite())
            .collect();
        match numbers.as_slice() {
            [a, b] if array.len() == 2 => Ok(Some((*a, *b))),
            _ => Err(bad()),
        }
    }

    fn variable(
        &self,
        table: &Table,
        prefix: &str,
        span: Range<usize>,
        design: &Design,
    ) -> Result<Variable, DesignError> {
        let target_text = self.string(table, "target", prefix)?;
        let target_span = self.value(table, "target").map_or(span.clone(), |v| v.1);
        let target = DesignPath::resolve(&target_text, design).map_err(|e| {
            self.at(
                target_span.clone(),
                Some(&join(prefix, "target")),
                &e.to_string(),
            )
        })?;
        let suffix = target.unit().key_suffix();
        let with_unit = |bound: &str| {
            if suffix.is_empty() {
                bound.to_owned()
            } else {
                format!("{bound}_{suffix}")
            }
        };
        let (min_key, max_key) = (with_unit("min"), with_unit("max"));
        self.bound_keys_in_unit(
            table,
            (prefix, span.clone()),
            (&min_key, &max_key),
            (&target_text, target.unit()),
        )?;
        self.only(
            table,
            prefix,
            &["target", "scale", "values", &min_key, &max_key],
        )?;
        let value = target.get(design).unwrap_or(0.0);
        let min = self.number(table, &min_key, prefix)?;
        let max = self.number(table, &max_key, prefix)?;
        let scale = self.pair(table, "scale", prefix)?;
        let values = self.values(table, prefix)?;
        let (lo, hi) = self.variable_range(
            (min, max, scale, values.as_deref()),
            value,
            (&min_key, &max_key, &target_text),
            (prefix, span.clone()),
        )?;
        if lo >= hi {
            return Err(self.at(
                span,
                Some(prefix),
                &format!("the range must run from a lower to a higher value (got {lo} to {hi})"),
            ));
        }
        if target.unit() == crate::units::Unit::Mm
            && lo.abs().max(hi.abs()) > crate::units::MAX_COORDINATE_MM
        {
            return Err(self.at(
                span,
                Some(prefix),
                &format!("bounds beyond ±{} mm", crate::units::MAX_COORDINATE_MM),
            ));
        }
        let values_key = "values".to_owned();
        let checked_values: Vec<(f64, &String)> = match &values {
            Some(list) => list.iter().map(|v| (*v, &values_key)).collect(),
            None => vec![(lo, &min_key), (hi, &max_key)],
        };
        let which = |key: &str| {
            if scale.is_some() {
                "scale".to_owned()
            } else {
                key.to_owned()
            }
        };
        self.bounds_are_designs(
            design,
            (&target, &target_text),
            &checked_values,
            (prefix, span),
            which,
        )?;
        Ok(Variable {
            target,
            min: lo,
            max: hi,
            scale,
            values,
        })
    }

    /// A variable's range from its bounds, its scale of the design value, or its list of
    /// values (exactly one of them).
    fn variable_range(
        &self,
        (min, max, scale, values): GivenBounds<'_>,
        value: f64,
        (min_key, max_key, target_text): (&str, &str, &str),
        (prefix, span): (&str, Range<usize>),
    ) -> Result<(f64, f64), DesignError> {
        let range = match (min, max, scale, values) {
            (None, None, None, Some(list)) => (
                list.iter().copied().fold(f64::INFINITY, f64::min),
                list.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            ),
            (_, _, _, Some(_)) => {
                return Err(DesignError {
                    expected: Some(format!(
                        "values = [...], or {min_key} and {max_key}, or scale"
                    )),
                    ..self.at(
                        span.clone(),
                        Some(&join(prefix, "values")),
                        "a list of values is instead of bounds, not beside them",
                    )
                });
            }
            (Some(lo), Some(hi), None, None) => (lo, hi),
            (None, None, Some((a, b)), None) => {
                if value == 0.0 {
                    return Err(self.at(span.clone(), Some(&join(prefix, "scale")), &format!("{target_text} is 0 in the design, so a scale gives no range: give {min_key} and {max_key}")));
                }
                if a >= b {
                    return Err(self.at(
                        span.clone(),
                        Some(&join(prefix, "scale")),
                        &format!("{target_text}: scale = [{a}, {b}] must run from the lower factor to the higher"),
                    ));
                }
                let (x, y) = (value * a, value * b);
                (x.min(y), x.max(y))
            }
            (None, None, None, None) => {
                return Err(DesignError {
                    expected: Some(format!(
                        "{min_key} and {max_key}, or scale = [low, high], or values = [...]"
                    )),
                    ..self.at(span.clone(), Some(prefix), "no bounds")
                });
            }
            _ => {
                return Err(DesignError {
                    expected: Some(format!("{min_key} and {max_key}, or scale = [low, high]")),
                    ..self.at(
                        span.clone(),
                        Some(prefix),
                        "give both bounds, or a scale, not a mix",
                    )
                });
            }
        };
        Ok(range)
    }

    /// Every `min…`/`max…` key of a variable's table is the one its target's unit names
    /// (`min_mm`, `max_n_per_mm`).
    fn bound_keys_in_unit(
        &self,
        table: &Table,
        (prefix, span): (&str, Range<usize>),
        (min_key, max_key): (&str, &str),
        (target_text, unit): (&str, crate::units::Unit),
    ) -> Result<(), DesignError> {
        let bound_keys: Vec<&str> = table
            .iter()
            .map(|(k, _)| k)
            .filter(|k| k.starts_with("min") || k.starts_with("max"))
            .collect();
        for key in &bound_keys {
            if *key != min_key && *key != max_key {
                let at = table.get(key).and_then(Item::span).unwrap_or(span.clone());
                return Err(DesignError {
                    expected: Some(format!(
                        "{min_key} and {max_key} ({target_text} is in {})",
                        unit_name(unit)
                    )),
                    ..self.at(
                        at,
                        Some(&join(prefix, key)),
                        "the bound's key does not carry the variable's unit",
                    )
                });
            }
        }
        Ok(())
    }

    /// Each bound (the others as designed) must be a design the file reader accepts: a scale
    /// that makes a rate negative is refused here, not sampled; a case study's every value is
    /// checked so. `which` names the key a failing bound came from.
    fn bounds_are_designs(
        &self,
        design: &Design,
        (target, target_text): (&DesignPath, &str),
        checked_values: &[(f64, &String)],
        (prefix, span): (&str, Range<usize>),
        which: impl Fn(&str) -> String,
    ) -> Result<(), DesignError> {
        for &(bound, key) in checked_values {
            let checked = crate::study::DesignCheck(super::check_design).at(design, target, bound);
            if let Err(why) = checked {
                return Err(self.at(
                    span.clone(),
                    Some(&join(prefix, &which(key))),
                    &format!("{target_text} = {bound} is not a valid design: {why}"),
                ));
            }
        }
        Ok(())
    }

    /// `values = [a, b, ...]`: at least two different finite numbers.
    fn values(&self, table: &Table, prefix: &str) -> Result<Option<Vec<f64>>, DesignError> {
        let Some(item) = table.get("values") else {
            return Ok(None);
        };
        let span = item.span().unwrap_or(0..0);
        let bad = |why: &str| DesignError {
            expected: Some("values = [a, b, ...], two or more different finite numbers".into()),
            ..self.at(span.clone(), Some(&join(prefix, "values")), why)
        };
        let array = item.as_array().ok_or_else(|| bad("not a list"))?;
        let mut out = Vec::with_capacity(array.len());
        for v in array.iter() {
            let x = v
                .as_float()
                .or_else(|| v.as_integer().map(|i| i as f64))
                .filter(|x| x.is_finite())
                .ok_or_else(|| bad("not a list of finite numbers"))?;
            out.push(x);
        }
        let distinct = out.iter().any(|x| *x != out[0]);
        if out.len() < 2 || !distinct {
            return Err(bad("needs two or more different values"));
        }
        if out.len() > 1000 {
            return Err(bad("more than 1000 values"));
        }
        Ok(Some(out))
    }

    /// `[simulation]`: the manoeuvre `simulation.*` figures are read from, as `simulate`'s
    /// options name them (without the dashes), and its tyres: `linear_tyres = true`, or
    /// `tyres = "FILE.tir"` (relative to the study file), or each axle's `tyre_file`.
    fn simulation(
        &self,
        table: &Table,
        folder: &Path,
        (design, design_file): (&Design, Option<&Path>),
    ) -> Result<crate::vehicle::SimulationSpec, DesignError> {
        use crate::units::kph_to_mps;
        let prefix = "simulation";
        self.only(
            table,
            prefix,
            &[
                "manoeuvre",
                "speed_kph",
                "dt_ms",
                "linear_tyres",
                "tyres",
                "start_s",
                "steer_rate_deg_s",
                "end_s",
                "steer_deg",
                "hold_s",
                "frequency_hz",
                "cycles",
                "freq_from_hz",
                "freq_to_hz",
                "sweep_s",
                "radius_m",
                "to_speed_kph",
                "duration_s",
            ],
        )?;
        let number =
            |key: &str, default: f64, range| self.simulation_number(table, key, default, range);
        let name = self.string(table, "manoeuvre", prefix)?;
        let manoeuvre = self.manoeuvre(table, &name)?;
        let (options, tyres_file) = self.tyre_options(table, folder, (design, design_file))?;
        Ok(crate::vehicle::SimulationSpec {
            tyres_file,
            manoeuvre,
            speed: kph_to_mps(number(
                "speed_kph",
                if name == "constant-radius" {
                    20.0
                } else {
                    70.0
                },
                1.0..=300.0,
            )?),
            step: crate::units::ms_to_s(number("dt_ms", 1.0, 0.05..=10.0)?),
            options,
        })
    }

    /// A number of `[simulation]` within `range` (`default` where the table leaves it out).
    fn simulation_number(
        &self,
        table: &Table,
        key: &str,
        default: f64,
        range: std::ops::RangeInclusive<f64>,
    ) -> Result<f64, DesignError> {
        let prefix = "simulation";
        let v = self.number(table, key, prefix)?.unwrap_or(default);
        if range.contains(&v) {
            return Ok(v);
        }
        let span = table.span().unwrap_or(0..0);
        let at = table.get(key).and_then(Item::span).unwrap_or(span);
        Err(self.at(
            at,
            Some(&join(prefix, key)),
            &format!("{v} is outside {} to {}", range.start(), range.end()),
        ))
    }

    /// The manoeuvre `name` of `[simulation]`, with its keys.
    fn manoeuvre(
        &self,
        table: &Table,
        name: &str,
    ) -> Result<crate::vehicle::Manoeuvre, DesignError> {
        use crate::units::{deg_to_rad, kph_to_mps};
        use crate::vehicle::Manoeuvre;
        let span = table.span().unwrap_or(0..0);
        let number =
            |key: &str, default: f64, range| self.simulation_number(table, key, default, range);
        let default_start = if name == "ramp-steer" { 4.0 } else { 1.0 };
        let start = number("start_s", default_start, 0.0..=600.0)?;
        let steer = deg_to_rad(number("steer_deg", 20.0, -720.0..=720.0)?);
        let manoeuvre = match name {
            "ramp-steer" => Manoeuvre::RampSteer {
                start,
                rate: deg_to_rad(number("steer_rate_deg_s", 10.0, -1000.0..=1000.0)?),
                end: number("end_s", 13.0, start + 0.1..=3600.0)?,
            },
            "step-steer" => Manoeuvre::StepSteer {
                start,
                steer,
                hold: number("hold_s", 4.0, 1.0..=600.0)?,
            },
            "sine" => Manoeuvre::Sine {
                start,
                frequency: number("frequency_hz", 0.5, 0.01..=10.0)?,
                cycles: number("cycles", 5.0, 3.0..=1000.0)?,
                steer,
            },
            "sine-sweep" => {
                let from = number("freq_from_hz", 0.1, 0.01..=9.0)?;
                Manoeuvre::SineSweep {
                    start,
                    from,
                    to: number("freq_to_hz", 1.5, from + 0.1..=10.0)?,
                    sweep: number("sweep_s", 30.0, 10.0..=3600.0)?,
                    steer,
                }
            }
            "constant-radius" => {
                let radius = number("radius_m", 40.0, -1000.0..=1000.0)?;
                if radius.abs() < 5.0 {
                    return Err(self.at(
                        span,
                        Some("simulation.radius_m"),
                        "a radius of at least 5 m, + left, − right",
                    ));
                }
                Manoeuvre::ConstantRadius {
                    radius,
                    from_speed: kph_to_mps(number("speed_kph", 20.0, 1.0..=300.0)?),
                    to_speed: kph_to_mps(number(
                        "to_speed_kph",
                        crate::units::mps_to_kph((0.8 * crate::units::G * radius.abs()).sqrt()),
                        1.0..=300.0,
                    )?),
                    duration: number("duration_s", 60.0, 10.0..=3600.0)?,
                }
            }
            other => {
                return Err(DesignError {
                    expected: Some(
                        "ramp-steer, step-steer, sine, sine-sweep or constant-radius".into(),
                    ),
                    ..self.at(
                        self.value(table, "manoeuvre").map_or(span, |v| v.1),
                        Some("simulation.manoeuvre"),
                        &format!("`{other}` is not a manoeuvre"),
                    )
                });
            }
        };
        Ok(manoeuvre)
    }

    /// The tyres `[simulation]` runs on: linear, one property file for every wheel, or each
    /// axle's own (the design's `tyre_file`); and the one file named, if one is.
    fn tyre_options(
        &self,
        table: &Table,
        folder: &Path,
        (design, design_file): (&Design, Option<&Path>),
    ) -> Result<(crate::vehicle::ModelOptions, Option<String>), DesignError> {
        let prefix = "simulation";
        let span = table.span().unwrap_or(0..0);
        let linear_tyres = match table.get("linear_tyres") {
            None => false,
            Some(item) => item.as_bool().ok_or_else(|| {
                self.at(
                    item.span().unwrap_or(0..0),
                    Some("simulation.linear_tyres"),
                    "not true or false",
                )
            })?,
        };
        let mut options = crate::vehicle::ModelOptions {
            linear_tyres,
            ..crate::vehicle::ModelOptions::default()
        };
        let tyres_file = self.optional_string(table, "tyres", prefix)?;
        if let Some(file) = &tyres_file {
            let at = self.value(table, "tyres").map_or(span.clone(), |v| v.1);
            let tyre = super::simulation::read_tyre(&folder.join(file))
                .map_err(|e| self.at(at, Some("simulation.tyres"), &e.to_string()))?;
            options.tyres = Some(tyre);
        } else if !linear_tyres && let Some(file) = design_file {
            options.axle_tyres = super::simulation::design_tyres(design, file).map_err(|e| {
                self.at(
                    span.clone(),
                    Some("simulation"),
                    &format!("the design's tyre file: {e}"),
                )
            })?;
        }
        Ok((options, tyres_file))
    }

    /// The metric, motion, range and reduction of an objective or constraint.
    fn quantity(
        &self,
        table: &Table,
        prefix: &str,
        span: Range<usize>,
    ) -> Result<Quantity, DesignError> {
        let metric = self.string(table, "metric", prefix)?;
        let motion = match self.optional_string(table, "motion", prefix)? {
            Some(name) => Some(Motion::from_name(&name).ok_or_else(|| DesignError {
                expected: Some("bump, roll or steer".into()),
                ..self.at(
                    self.value(table, "motion").map_or(span.clone(), |v| v.1),
                    Some(&join(prefix, "motion")),
                    &format!("`{name}` is not a motion"),
                )
            })?),
            None => None,
        };
        let range_key = if motion == Some(Motion::Roll) {
            "range_deg"
        } else {
            "range_mm"
        };
        let wrong_range = if range_key == "range_deg" {
            "range_mm"
        } else {
            "range_deg"
        };
        if table.contains_key(wrong_range) {
            return Err(DesignError {
                expected: Some(format!(
                    "{range_key} for a {} sweep",
                    motion.unwrap_or(Motion::Bump).name()
                )),
                ..self.at(
                    table
                        .get(wrong_range)
                        .and_then(Item::span)
                        .unwrap_or(span.clone()),
                    Some(&join(prefix, wrong_range)),
                    "the range's key does not carry the motion's unit",
                )
            });
        }
        let range = self.pair(table, range_key, prefix)?;
        let reduce = match self.optional_string(table, "reduce", prefix)? {
            None => None,
            Some(name) => Some(match name.as_str() {
                "value_at" => {
                    Reduce::ValueAt(self.number(table, "at", prefix)?.ok_or_else(|| {
                        self.at(
                            span.clone(),
                            Some(&join(prefix, "at")),
                            "value_at needs `at` (the input, in the range's unit)",
                        )
                    })?)
                }
                "rms" => Reduce::Rms,
                "max_abs" => Reduce::MaxAbs,
                "slope" => Reduce::Slope,
                "span" => Reduce::Span,
                "rms_error_to" => {
                    Reduce::RmsErrorTo(self.curve(table, "target_curve", prefix, span.clone())?)
                }
                other => {
                    return Err(DesignError {
                        expected: Some(
                            "value_at, rms, max_abs, slope, span or rms_error_to".into(),
                        ),
                        ..self.at(
                            self.value(table, "reduce").map_or(span.clone(), |v| v.1),
                            Some(&join(prefix, "reduce")),
                            &format!("`{other}` is not a reduction"),
                        )
                    });
                }
            }),
        };
        let metric_span = self.value(table, "metric").map_or(span, |v| v.1);
        Quantity::parse(&metric, motion, range, reduce)
            .map_err(|e| self.at(metric_span, Some(&join(prefix, "metric")), &e.to_string()))
    }

    /// `[[x, y], ...]` with x increasing.
    fn curve(
        &self,
        table: &Table,
        key: &str,
        prefix: &str,
        span: Range<usize>,
    ) -> Result<Vec<(f64, f64)>, DesignError> {
        let item = table.get(key);
        let at = item.and_then(Item::span).unwrap_or(span);
        let bad = || DesignError {
            expected: Some("[[x, y], ...] with x increasing".into()),
            ..self.at(
                at.clone(),
                Some(&join(prefix, key)),
                "missing or malformed target curve",
            )
        };
        let array = item.and_then(Item::as_array).ok_or_else(bad)?;
        let mut out = Vec::new();
        for pair in array.iter() {
            let p = pair.as_array().ok_or_else(bad)?;
            let n: Vec<f64> = p
                .iter()
                .filter_map(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
                .collect();
            match n.as_slice() {
                [x, y] if p.len() == 2 && x.is_finite() && y.is_finite() => out.push((*x, *y)),
                _ => return Err(bad()),
            }
        }
        if out.is_empty() || out.windows(2).any(|w| w[1].0 <= w[0].0) {
            return Err(bad());
        }
        Ok(out)
    }

    fn objective(
        &self,
        table: &Table,
        prefix: &str,
        span: Range<usize>,
    ) -> Result<Objective, DesignError> {
        self.only(
            table,
            prefix,
            &[&QUANTITY_KEYS[..], &["goal", "target"]].concat(),
        )?;
        let quantity = self.quantity(table, prefix, span.clone())?;
        let goal = match self.optional_string(table, "goal", prefix)?.as_deref() {
            None | Some("minimise") => Goal::Minimise,
            Some("maximise") => Goal::Maximise,
            Some("target") => {
                Goal::Target(self.number(table, "target", prefix)?.ok_or_else(|| {
                    self.at(
                        span.clone(),
                        Some(&join(prefix, "target")),
                        "goal = \"target\" needs `target`, the value to hit",
                    )
                })?)
            }
            Some(other) => {
                return Err(DesignError {
                    expected: Some("minimise, maximise or target".into()),
                    ..self.at(
                        self.value(table, "goal").map_or(span, |v| v.1),
                        Some(&join(prefix, "goal")),
                        &format!("`{other}` is not a goal"),
                    )
                });
            }
        };
        if !matches!(goal, Goal::Target(_)) && table.contains_key("target") {
            return Err(self.at(
                span,
                Some(&join(prefix, "target")),
                "`target` is for goal = \"target\"",
            ));
        }
        Ok(Objective { quantity, goal })
    }

    fn constraint(
        &self,
        table: &Table,
        prefix: &str,
        span: Range<usize>,
    ) -> Result<Constraint, DesignError> {
        self.only(
            table,
            prefix,
            &[&QUANTITY_KEYS[..], &["min", "max"]].concat(),
        )?;
        let quantity = self.quantity(table, prefix, span.clone())?;
        let min = self.number(table, "min", prefix)?;
        let max = self.number(table, "max", prefix)?;
        match (min, max) {
            (None, None) => Err(self.at(
                span,
                Some(prefix),
                "a constraint needs `min`, `max` or both",
            )),
            (Some(lo), Some(hi)) if lo > hi => {
                Err(self.at(span, Some(prefix), &format!("min {lo} is above max {hi}")))
            }
            _ => Ok(Constraint { quantity, min, max }),
        }
    }
}

/// The keys of a measured quantity, in objectives and constraints alike.
const QUANTITY_KEYS: [&str; 7] = [
    "metric",
    "motion",
    "range_mm",
    "range_deg",
    "reduce",
    "at",
    "target_curve",
];

fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_owned()
    } else {
        format!("{prefix}.{key}")
    }
}

fn unit_name(unit: crate::units::Unit) -> &'static str {
    match unit.symbol() {
        "" => "a ratio",
        s => s,
    }
}

/// The `[simulation]` table of a study, every setting its manoeuvre reads.
fn write_simulation(out: &mut String, spec: &crate::vehicle::SimulationSpec) {
    use crate::units::{mps_to_kph, rad_to_deg};
    use crate::vehicle::Manoeuvre;
    let settings: Vec<(&str, f64)> = match spec.manoeuvre {
        Manoeuvre::RampSteer { start, rate, end } => vec![
            ("start_s", start),
            ("steer_rate_deg_s", rad_to_deg(rate)),
            ("end_s", end),
        ],
        Manoeuvre::StepSteer { start, steer, hold } => vec![
            ("start_s", start),
            ("steer_deg", rad_to_deg(steer)),
            ("hold_s", hold),
        ],
        Manoeuvre::Sine {
            start,
            frequency,
            cycles,
            steer,
        } => vec![
            ("start_s", start),
            ("frequency_hz", frequency),
            ("cycles", cycles),
            ("steer_deg", rad_to_deg(steer)),
        ],
        Manoeuvre::SineSweep {
            start,
            from,
            to,
            sweep,
            steer,
        } => vec![
            ("start_s", start),
            ("freq_from_hz", from),
            ("freq_to_hz", to),
            ("sweep_s", sweep),
            ("steer_deg", rad_to_deg(steer)),
        ],
        Manoeuvre::ConstantRadius {
            radius,
            to_speed,
            duration,
            ..
        } => vec![
            ("radius_m", radius),
            ("to_speed_kph", mps_to_kph(to_speed)),
            ("duration_s", duration),
        ],
        // Straight running has no figures a study reads: written as a ramp at zero rate.
        Manoeuvre::Straight { duration } => vec![
            ("start_s", 0.0),
            ("steer_rate_deg_s", 0.0),
            ("end_s", duration),
        ],
    };
    let name = spec.manoeuvre.name();
    let _ = writeln!(out, "\n[simulation]\nmanoeuvre = \"{name}\"");
    let _ = writeln!(out, "speed_kph = {}", number(mps_to_kph(spec.speed)));
    let _ = writeln!(out, "dt_ms = {}", number(crate::units::s_to_ms(spec.step)));
    for (key, value) in settings {
        let _ = writeln!(out, "{key} = {}", number(value));
    }
    if spec.options.linear_tyres {
        let _ = writeln!(out, "linear_tyres = true");
    }
    if let Some(file) = &spec.tyres_file {
        let _ = writeln!(out, "tyres = {}", toml_edit::value(file.as_str()));
    }
}

/// An objective's or constraint's quantity: its metric and, for a sweep, the motion, range
/// and reduction.
fn write_quantity(out: &mut String, q: &Quantity) {
    let _ = writeln!(out, "metric = {}", toml_edit::value(q.name()));
    if let Quantity::Sweep {
        motion,
        range,
        reduce,
        ..
    } = q
    {
        let key = if *motion == Motion::Roll {
            "range_deg"
        } else {
            "range_mm"
        };
        let _ = writeln!(
            out,
            "motion = \"{}\"\n{key} = [{}, {}]",
            motion.name(),
            number(range.0),
            number(range.1)
        );
        let name = match reduce {
            Reduce::ValueAt(at) => {
                let _ = writeln!(out, "at = {}", number(*at));
                "value_at"
            }
            Reduce::Rms => "rms",
            Reduce::MaxAbs => "max_abs",
            Reduce::Slope => "slope",
            Reduce::Span => "span",
            Reduce::RmsErrorTo(curve) => {
                let points: Vec<String> = curve
                    .iter()
                    .map(|(x, y)| format!("[{}, {}]", number(*x), number(*y)))
                    .collect();
                let _ = writeln!(out, "target_curve = [{}]", points.join(", "));
                "rms_error_to"
            }
        };
        let _ = writeln!(out, "reduce = \"{name}\"");
    }
}

/// A study as TOML (what [`study_design`] reads back), naming its design as `design`.
pub fn write_study(study: &Study, design: &str) -> String {
    let mut out = format!("design = {}\n", toml_edit::value(design));
    if let Some(spec) = &study.simulation {
        write_simulation(&mut out, spec);
    }
    for v in &study.variables {
        let _ = writeln!(
            out,
            "\n[[variable]]\ntarget = {}",
            toml_edit::value(v.target.as_str())
        );
        match (v.scale, &v.values) {
            (_, Some(values)) => {
                let list: Vec<String> = values.iter().map(|x| number(*x)).collect();
                let _ = writeln!(out, "values = [{}]", list.join(", "));
            }
            (Some((a, b)), None) => {
                let _ = writeln!(out, "scale = [{}, {}]", number(a), number(b));
            }
            (None, None) => {
                let suffix = v.target.unit().key_suffix();
                let key = |b: &str| {
                    if suffix.is_empty() {
                        b.to_owned()
                    } else {
                        format!("{b}_{suffix}")
                    }
                };
                let _ = writeln!(
                    out,
                    "{} = {}\n{} = {}",
                    key("min"),
                    number(v.min),
                    key("max"),
                    number(v.max)
                );
            }
        }
    }
    for o in &study.objectives {
        out.push_str("\n[[objective]]\n");
        write_quantity(&mut out, &o.quantity);
        let _ = match o.goal {
            Goal::Minimise => writeln!(out, "goal = \"minimise\""),
            Goal::Maximise => writeln!(out, "goal = \"maximise\""),
            Goal::Target(t) => writeln!(out, "goal = \"target\"\ntarget = {}", number(t)),
        };
    }
    for c in &study.constraints {
        out.push_str("\n[[constraint]]\n");
        write_quantity(&mut out, &c.quantity);
        if let Some(lo) = c.min {
            let _ = writeln!(out, "min = {}", number(lo));
        }
        if let Some(hi) = c.max {
            let _ = writeln!(out, "max = {}", number(hi));
        }
    }
    out
}

/// A number as TOML writes it back exactly (shortest round-trip form, always a float or an
/// integer TOML accepts).
fn number(v: f64) -> String {
    let s = format!("{v}");
    if s.contains(['.', 'e', 'E']) || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}
