//! The command-line subcommands. `main.rs` only hands the arguments here and turns the result
//! into an exit code: 0 done, 1 done but a sweep stopped short (the valid part was written),
//! 2 an error (the message names the file, field or option).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::io::{self, DesignError, TableError};
use crate::kinematics::{
    AxleError, AxleModel, AxlePosition, Design, Metric, Motion, SolveOptions, SweepError,
    SweepRange, SweepSpec, TravelReference,
};
use crate::units::{deg_to_rad, m_to_mm, mm_to_m, rad_per_m_to_deg_per_mm, rad_to_deg};

/// The usage text.
pub const USAGE: &str = "\
hardpoint: suspension kinematics

USAGE:
  hardpoint                         the window on the built-in default design
  hardpoint DESIGN.toml             the window on a design file
  hardpoint sweep DESIGN [--axle front|rear] [--motion bump|roll|steer]
                  [--from A --to B --step S] [--travel-reference wheel-centre|contact-patch]
                  [--out FILE]      sweep CSV (stdout without --out)
  hardpoint summary DESIGN          design-position metrics and a short bump table
  hardpoint export-hardpoints DESIGN --axle front|rear [--out FILE.csv]
  hardpoint import-hardpoints DESIGN --axle front|rear --csv FILE.csv --out NEW.toml
  hardpoint render DESIGN --out FILE.png [--width W --height H] [--view front|rear|side|top|iso]
                  [--travel MM | --roll DEG | --rack MM] [--axle front|rear|both]
                  [--show steer-axis,front-view,side-view,roll-axis] [--wheels solid|hidden]
                  [--samples 4|1] [--labels] [--timing]
  hardpoint ride DESIGN [--preset olley_comfort|olley_sport|formula_student|track] [--json]
  hardpoint handling DESIGN [--speed-kph V] [--json]

DESIGN is a design file (.toml) or `default` for the built-in design.
Ranges are in mm (bump, steer) or degrees (roll). Defaults: bump -80..80 step 1,
roll -3..3 step 0.1, steer -40..40 step 1.
Exit status: 0 done, 1 a sweep stopped short (the valid part is written), 2 error.";

/// What went wrong; every message names the file, option or field.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error("{0}\n\n{USAGE}")]
    Usage(String),
    #[error("cannot read {}: {source}", path.display())]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("cannot write {}: {source}", path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{}: {source}", path.display())]
    Design { path: PathBuf, source: DesignError },
    #[error("{}: {source}", path.display())]
    Table { path: PathBuf, source: TableError },
    #[error("{0}")]
    Axle(#[from] AxleError),
    #[error("{0}")]
    Sweep(#[from] SweepError),
    #[error("the design has no {0} axle")]
    NoAxle(&'static str),
    #[error("{0}")]
    Pose(#[from] crate::analysis::PoseAxlesError),
    #[error("{0}")]
    Render(#[from] crate::render::RenderError),
    #[error("{0}")]
    Png(#[from] crate::io::png_image::PngError),
    #[error("{0}")]
    RideInput(#[from] crate::analysis::RideInputError),
    #[error("{0}")]
    Ride(#[from] crate::ride::RideError),
    #[error("{0}")]
    Preset(#[from] crate::ride::PresetError),
    #[error("ride preset {0}")]
    RidePreset(String),
    #[error("{0}")]
    HandlingInput(#[from] crate::analysis::HandlingInputError),
    #[error("{0}")]
    Handling(#[from] crate::handling::HandlingError),
}

/// What a successful run reports.
#[derive(Debug, PartialEq, Eq)]
pub enum Outcome {
    Done,
    /// A sweep stopped short; the warnings were printed.
    Partial,
}

/// Runs the command line (without the program name).
///
/// # Errors
/// [`CliError`] for bad usage, unreadable or malformed files, and unbuildable axles.
pub fn run(args: &[String]) -> Result<Outcome, CliError> {
    let Some((command, rest)) = args.split_first() else {
        let design = io::presets::default_design().map_err(|source| CliError::Design {
            path: "built-in default".into(),
            source,
        })?;
        print!("{}", summary(&design)?);
        return Ok(Outcome::Done);
    };
    let mut options = Options::parse(rest)?;
    match command.as_str() {
        "sweep" => sweep(&mut options),
        "summary" => {
            let design = options.design()?;
            options.finish()?;
            print!("{}", summary(&design)?);
            Ok(Outcome::Done)
        }
        "export-hardpoints" => export_hardpoints(&mut options),
        "import-hardpoints" => import_hardpoints(&mut options),
        "render" => render(&mut options),
        "ride" => ride(&mut options),
        "handling" => handling(&mut options),
        "help" | "--help" | "-h" => {
            println!("{USAGE}");
            Ok(Outcome::Done)
        }
        other => Err(CliError::Usage(format!("unknown command `{other}`"))),
    }
}

/// Options that take no value.
const FLAGS: &[&str] = &["timing", "labels", "json"];

/// Parsed `--key value` options and positional arguments.
struct Options {
    positional: Vec<String>,
    named: Vec<(String, String)>,
}

impl Options {
    fn parse(args: &[String]) -> Result<Options, CliError> {
        let mut positional = Vec::new();
        let mut named = Vec::new();
        let mut it = args.iter();
        while let Some(arg) = it.next() {
            if let Some(key) = arg.strip_prefix("--") {
                if FLAGS.contains(&key) {
                    named.push((key.to_owned(), String::new()));
                    continue;
                }
                let value = it
                    .next()
                    .ok_or_else(|| CliError::Usage(format!("--{key} needs a value")))?;
                named.push((key.to_owned(), value.clone()));
            } else {
                positional.push(arg.clone());
            }
        }
        Ok(Options { positional, named })
    }

    /// Takes the value of `--key`, if given.
    fn take(&mut self, key: &str) -> Option<String> {
        let i = self.named.iter().position(|(k, _)| k == key)?;
        Some(self.named.remove(i).1)
    }

    fn take_number(&mut self, key: &str) -> Result<Option<f64>, CliError> {
        self.take(key)
            .map(|v| {
                v.parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| CliError::Usage(format!("--{key}: `{v}` is not a number")))
            })
            .transpose()
    }

    fn take_axle(&mut self, required: bool) -> Result<AxlePosition, CliError> {
        match self.take("axle").as_deref() {
            Some("front") => Ok(AxlePosition::Front),
            Some("rear") => Ok(AxlePosition::Rear),
            None if !required => Ok(AxlePosition::Front),
            None => Err(CliError::Usage("--axle front|rear is required".into())),
            Some(other) => Err(CliError::Usage(format!(
                "--axle: `{other}` is not front or rear"
            ))),
        }
    }

    /// Loads the design named by the first positional argument.
    fn design(&mut self) -> Result<Design, CliError> {
        if self.positional.is_empty() {
            return Err(CliError::Usage("missing DESIGN".into()));
        }
        let arg = self.positional.remove(0);
        if arg == "default" {
            return io::presets::default_design().map_err(|source| CliError::Design {
                path: "built-in default".into(),
                source,
            });
        }
        let path = PathBuf::from(arg);
        let text = read(&path)?;
        io::parse_design(&text).map_err(|source| CliError::Design { path, source })
    }

    /// Fails on anything not consumed.
    fn finish(&self) -> Result<(), CliError> {
        if let Some((key, _)) = self.named.first() {
            return Err(CliError::Usage(format!("unknown option --{key}")));
        }
        if let Some(arg) = self.positional.first() {
            return Err(CliError::Usage(format!("unexpected argument `{arg}`")));
        }
        Ok(())
    }
}

fn read(path: &Path) -> Result<String, CliError> {
    std::fs::read_to_string(path).map_err(|source| CliError::Read {
        path: path.to_owned(),
        source,
    })
}

/// Writes `text` to `--out` (through a temporary file and a rename, so a failure never
/// leaves half a file) or to stdout.
fn emit(out: Option<String>, text: &str) -> Result<(), CliError> {
    match out {
        None => {
            print!("{text}");
            Ok(())
        }
        Some(path) => write_bytes(&PathBuf::from(path), text.as_bytes()),
    }
}

fn axle_model(design: &Design, position: AxlePosition) -> Result<AxleModel, CliError> {
    let axle = design
        .axle(position)
        .ok_or(CliError::NoAxle(position.name()))?;
    Ok(AxleModel::from_design(design, position, axle)?)
}

fn sweep(options: &mut Options) -> Result<Outcome, CliError> {
    let design = options.design()?;
    let position = options.take_axle(false)?;
    let motion = match options.take("motion").as_deref() {
        None | Some("bump") => Motion::Bump,
        Some("roll") => Motion::Roll,
        Some("steer") => Motion::Steer,
        Some(other) => {
            return Err(CliError::Usage(format!(
                "--motion: `{other}` is not bump, roll or steer"
            )));
        }
    };
    let reference = match options.take("travel-reference").as_deref() {
        None | Some("wheel-centre") => TravelReference::WheelCentre,
        Some("contact-patch") => TravelReference::ContactPatch,
        Some(other) => {
            return Err(CliError::Usage(format!(
                "--travel-reference: `{other}` is not wheel-centre or contact-patch"
            )));
        }
    };
    let (default_from, default_to, default_step) = match motion {
        Motion::Bump => (-80.0, 80.0, 1.0),
        Motion::Roll => (-3.0, 3.0, 0.1),
        Motion::Steer => (-40.0, 40.0, 1.0),
    };
    let from = options.take_number("from")?.unwrap_or(default_from);
    let to = options.take_number("to")?.unwrap_or(default_to);
    let step = options.take_number("step")?.unwrap_or(default_step);
    let out = options.take("out");
    options.finish()?;
    let to_si = |v: f64| match motion {
        Motion::Roll => deg_to_rad(v),
        Motion::Bump | Motion::Steer => mm_to_m(v),
    };
    let model = axle_model(&design, position)?;
    let spec = SweepSpec {
        motion,
        range: SweepRange {
            from: to_si(from),
            to: to_si(to),
            step: to_si(step),
        },
        reference,
    };
    let sweep = model.sweep(&spec, &SolveOptions::default())?;
    emit(out, &io::write_sweep_csv(&sweep, model.static_track()))?;
    for failure in &sweep.failures {
        eprintln!("warning: {} axle: {failure}", position.name());
    }
    Ok(if sweep.failures.is_empty() {
        Outcome::Done
    } else {
        Outcome::Partial
    })
}

fn export_hardpoints(options: &mut Options) -> Result<Outcome, CliError> {
    let design = options.design()?;
    let position = options.take_axle(true)?;
    let out = options.take("out");
    options.finish()?;
    let axle = design
        .axle(position)
        .ok_or(CliError::NoAxle(position.name()))?;
    emit(out, &io::write_hardpoint_table(&axle.hardpoints))?;
    Ok(Outcome::Done)
}

fn import_hardpoints(options: &mut Options) -> Result<Outcome, CliError> {
    let mut design = options.design()?;
    let position = options.take_axle(true)?;
    let csv = options
        .take("csv")
        .ok_or_else(|| CliError::Usage("--csv FILE is required".into()))?;
    let out = options
        .take("out")
        .ok_or_else(|| CliError::Usage("--out NEW.toml is required".into()))?;
    options.finish()?;
    let csv = PathBuf::from(csv);
    let text = read(&csv)?;
    let axle = match position {
        AxlePosition::Front => design.front.as_mut(),
        AxlePosition::Rear => design.rear.as_mut(),
    }
    .ok_or(CliError::NoAxle(position.name()))?;
    axle.hardpoints = io::parse_hardpoint_table(&text, axle.topology)
        .map_err(|source| CliError::Table { path: csv, source })?;
    axle_model(&design, position)?;
    emit(Some(out), &io::write_design(&design))?;
    Ok(Outcome::Done)
}

/// A metric for people: a number, or `—` and the reason.
fn show(value: Metric, scale: impl Fn(f64) -> f64, decimals: usize) -> String {
    match value {
        Ok(v) => format!("{:.*}", decimals, scale(v)),
        Err(u) => format!("— ({})", u.0),
    }
}

/// Design-position metrics of every axle and a short bump table.
fn summary(design: &Design) -> Result<String, CliError> {
    let options = SolveOptions::default();
    let mut out = format!("{}\n", design.name);
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let Some(axle) = design.axle(position) else {
            continue;
        };
        let model = AxleModel::from_design(design, position, axle)?;
        let spec = SweepSpec {
            motion: Motion::Bump,
            range: SweepRange {
                from: -0.08,
                to: 0.08,
                step: 0.02,
            },
            reference: TravelReference::WheelCentre,
        };
        let sweep = model.sweep(&spec, &options)?;
        let _ = writeln!(
            out,
            "\n{} axle ({})",
            position.name(),
            axle.topology.file_name()
        );
        if let Some(design_step) = sweep.design_step() {
            let m = &design_step.metrics.left;
            let a = &design_step.metrics.axle;
            let deg = |v: f64| rad_to_deg(v);
            let mm = |v: f64| m_to_mm(v);
            let id = |v: f64| v;
            let rows = [
                ("camber_deg", show(Ok(m.camber), deg, 3)),
                ("toe_deg", show(Ok(m.toe), deg, 3)),
                ("caster_deg", show(m.caster, deg, 2)),
                ("kpi_deg", show(m.kpi, deg, 2)),
                ("scrub_radius_mm", show(m.scrub_radius, mm, 1)),
                ("caster_trail_mm", show(m.caster_trail, mm, 1)),
                ("mechanical_trail_mm", show(m.mechanical_trail, mm, 1)),
                ("kingpin_offset_mm", show(m.kingpin_offset, mm, 1)),
                (
                    "camber_gain_deg_per_mm",
                    show(Ok(m.camber_gain), rad_per_m_to_deg_per_mm, 5),
                ),
                (
                    "bump_steer_deg_per_mm",
                    show(Ok(m.bump_steer), rad_per_m_to_deg_per_mm, 5),
                ),
                ("fvsa_mm", show(m.fvsa, mm, 0)),
                ("svsa_mm", show(m.svsa, mm, 0)),
                ("roll_centre_z_mm", show(a.roll_centre_z, mm, 1)),
                (
                    "roll_centre_geometric_z_mm",
                    show(a.roll_centre_geometric_z, mm, 1),
                ),
                ("anti_brake_pct", show(m.anti_brake, |v| 100.0 * v, 1)),
                ("anti_drive_pct", show(m.anti_drive, |v| 100.0 * v, 1)),
                ("spring_motion_ratio", show(m.spring_motion_ratio, id, 3)),
                ("damper_motion_ratio", show(m.damper_motion_ratio, id, 3)),
            ];
            for (name, value) in rows {
                let _ = writeln!(out, "  {name:<28} {value}");
            }
        }
        let _ = writeln!(
            out,
            "\n  {:>9} {:>10} {:>9} {:>12} {:>11} {:>9}",
            "travel_mm", "camber_deg", "toe_deg", "roll_ctr_mm", "half_trk_mm", "spring_mr"
        );
        for step in &sweep.steps {
            let m = &step.metrics.left;
            let _ = writeln!(
                out,
                "  {:>9.1} {:>10.3} {:>9.3} {:>12} {:>11.2} {:>9}",
                m_to_mm(step.input),
                rad_to_deg(m.camber),
                rad_to_deg(m.toe),
                show(step.metrics.axle.roll_centre_z, m_to_mm, 1),
                m_to_mm(m.half_track_change),
                show(m.spring_motion_ratio, |v| v, 3),
            );
        }
        for failure in &sweep.failures {
            let _ = writeln!(out, "  warning: {failure}");
        }
    }
    Ok(out)
}

fn render(options: &mut Options) -> Result<Outcome, CliError> {
    use crate::render::{
        Camera, Construction, Offscreen, PosedAxle, Scene, SceneOptions, StandardView,
    };
    let started = std::time::Instant::now();
    let design = options.design()?;
    let out = options
        .take("out")
        .ok_or_else(|| CliError::Usage("--out FILE.png is required".into()))?;
    let size = |options: &mut Options, key: &str, default: f64| -> Result<u32, CliError> {
        let v = options.take_number(key)?.unwrap_or(default);
        if v.fract() != 0.0 || !(16.0..=8192.0).contains(&v) {
            return Err(CliError::Usage(format!(
                "--{key}: {v} is not a whole number of pixels in 16..=8192"
            )));
        }
        Ok(v as u32)
    };
    let width = size(options, "width", 1280.0)?;
    let height = size(options, "height", 800.0)?;
    let view_name = options.take("view").unwrap_or_else(|| "iso".into());
    let view = StandardView::from_name(&view_name).ok_or_else(|| {
        CliError::Usage(format!(
            "--view: `{view_name}` is not front, rear, side, top or iso"
        ))
    })?;
    let mut pose = (Motion::Bump, 0.0);
    let mut given = 0;
    for (key, motion) in [
        ("travel", Motion::Bump),
        ("roll", Motion::Roll),
        ("rack", Motion::Steer),
    ] {
        if let Some(v) = options.take_number(key)? {
            given += 1;
            pose = (
                motion,
                if motion == Motion::Roll {
                    deg_to_rad(v)
                } else {
                    mm_to_m(v)
                },
            );
        }
    }
    if given > 1 {
        return Err(CliError::Usage(
            "give at most one of --travel, --roll, --rack".into(),
        ));
    }
    let axles: Vec<AxlePosition> = match options.take("axle").as_deref() {
        None | Some("both") => [AxlePosition::Front, AxlePosition::Rear]
            .into_iter()
            .filter(|p| design.axle(*p).is_some())
            .collect(),
        Some("front") => vec![AxlePosition::Front],
        Some("rear") => vec![AxlePosition::Rear],
        Some(other) => {
            return Err(CliError::Usage(format!(
                "--axle: `{other}` is not front, rear or both"
            )));
        }
    };
    let mut construction = Construction::default();
    if let Some(list) = options.take("show") {
        for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            match item {
                "steer-axis" => construction.steer_axis = true,
                "front-view" => construction.front_view = true,
                "side-view" => construction.side_view = true,
                "roll-axis" => construction.roll_axis = true,
                other => {
                    return Err(CliError::Usage(format!(
                        "--show: `{other}` is not steer-axis, front-view, side-view or roll-axis"
                    )));
                }
            }
        }
    }
    let hide_wheels = match options.take("wheels").as_deref() {
        None | Some("solid") => false,
        Some("hidden") => true,
        Some(other) => {
            return Err(CliError::Usage(format!(
                "--wheels: `{other}` is not solid or hidden"
            )));
        }
    };
    let samples = match options.take_number("samples")? {
        None => crate::render::gpu::OFFSCREEN_SAMPLES,
        Some(v) if v == 1.0 || v == 4.0 => v as u32,
        Some(v) => return Err(CliError::Usage(format!("--samples: {v} is not 1 or 4"))),
    };
    let timing = options.take("timing").is_some();
    let labels = options.take("labels").is_some();
    options.finish()?;
    let solved = crate::analysis::pose_axles(&design, &axles, pose.0, pose.1)?;
    let posed: Vec<PosedAxle<'_>> = solved
        .iter()
        .map(|(model, step)| PosedAxle { model, step: *step })
        .collect();
    let scene = Scene::build(
        &posed,
        &SceneOptions {
            construction,
            hide_wheels,
            labels,
            ..SceneOptions::default()
        },
    );
    let camera = Camera::standard(view, scene.min, scene.max, width as f32 / height as f32);
    let solved_at = started.elapsed();
    let mut target = Offscreen::with_samples(width, height, samples)?;
    let device_at = started.elapsed();
    let mut image = target.render(&scene, &camera)?;
    crate::render::labels::stamp_labels(&mut image, &scene.labels, &camera);
    let rendered_at = started.elapsed();
    let png = crate::io::png_image::encode_png(image.width, image.height, &image.pixels)?;
    write_bytes(&PathBuf::from(out), &png)?;
    if timing {
        eprintln!(
            "adapter: {}; load+solve {:.1} ms, device {:.1} ms, render+readback {:.1} ms, total {:.1} ms",
            target.adapter_name,
            solved_at.as_secs_f64() * 1e3,
            (device_at - solved_at).as_secs_f64() * 1e3,
            (rendered_at - device_at).as_secs_f64() * 1e3,
            started.elapsed().as_secs_f64() * 1e3
        );
    }
    Ok(Outcome::Done)
}

/// Writes bytes through a temporary file and a rename.
fn write_bytes(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    let write_err = |source| CliError::Write {
        path: path.to_owned(),
        source,
    };
    let mut temp = path.as_os_str().to_owned();
    temp.push(".tmp");
    std::fs::write(&temp, bytes).map_err(write_err)?;
    std::fs::rename(&temp, path).map_err(write_err)
}

fn ride(options: &mut Options) -> Result<Outcome, CliError> {
    use crate::io::ride_preset::{RIDE_PRESETS, ride_preset};
    let design = options.design()?;
    let preset_name = options.take("preset");
    let json = options.take("json").is_some();
    options.finish()?;
    let reference = preset_name
        .clone()
        .unwrap_or_else(|| "olley_comfort".into());
    let preset = match ride_preset(&reference) {
        Some(Ok(p)) => p,
        Some(Err(e)) => return Err(CliError::RidePreset(format!("{reference}: {e}"))),
        None => {
            let known: Vec<&str> = RIDE_PRESETS.iter().map(|(n, _)| *n).collect();
            return Err(CliError::Usage(format!(
                "--preset: `{reference}` is not one of {}",
                known.join(", ")
            )));
        }
    };
    let analysis =
        crate::analysis::Analysis::compute(&design, &crate::analysis::AnalysisSettings::default());
    let (mass, elastics, geometry) = crate::analysis::ride_inputs(&design, &analysis)?;
    let setup = match preset_name {
        Some(_) => Some(crate::ride::apply_preset(
            &mass,
            [&elastics[0], &elastics[1]],
            [&geometry[0], &geometry[1]],
            &preset,
        )?),
        None => None,
    };
    let used = setup.as_ref().map_or(elastics, |s| s.elastics);
    let report =
        crate::ride::ride_report(&mass, [&used[0], &used[1]], [&geometry[0], &geometry[1]])?;
    let checks = crate::ride::olley_checks(&report, &mass, &preset);
    let text = if json {
        crate::io::ride_json::ride_json(
            &design.name,
            &preset.name,
            &report,
            &checks,
            setup.as_ref(),
        )
    } else {
        crate::io::ride_json::ride_text(
            &design.name,
            &preset.name,
            &report,
            &checks,
            setup.as_ref(),
        )
    };
    print!("{text}");
    Ok(Outcome::Done)
}

fn handling(options: &mut Options) -> Result<Outcome, CliError> {
    let design = options.design()?;
    let speed = options.take_number("speed-kph")?;
    let json = options.take("json").is_some();
    options.finish()?;
    let analysis =
        crate::analysis::Analysis::compute(&design, &crate::analysis::AnalysisSettings::default());
    let default_speed = design.vehicle.handling.map_or(100.0 / 3.6, |h| h.speed);
    let speed = match speed {
        Some(v) if v > 0.0 && v <= 500.0 => v / 3.6,
        Some(v) => {
            return Err(CliError::Usage(format!(
                "--speed-kph: {v} is not in 0 to 500"
            )));
        }
        None => default_speed,
    };
    let model = crate::analysis::handling_model(&design, &analysis, speed)?;
    let report = model.report()?;
    if json {
        print!(
            "{}",
            crate::io::handling_json::handling_json(&design.name, &report)
        );
    } else {
        print!(
            "{}",
            crate::io::handling_json::handling_text(&design.name, &report)
        );
    }
    Ok(Outcome::Done)
}
