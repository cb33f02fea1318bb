//! The command-line subcommands. `main.rs` parses the arguments ([`args`]) and hands the
//! subcommand here; the outcome becomes the exit status: 0 done, 1 done but a sweep stopped
//! short (the valid part was written), 2 an error (the message names the file, field or
//! option). Output goes to standard output or, with `--out`, through
//! [`crate::io::files::write_atomically`]; a closed pipe ends the program quietly.

pub mod args;
mod exchange;
pub(crate) mod report;
mod signals;
mod simulate;
mod study;

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use args::{AxleArg, AxlesArg, Command, MotionArg, ShowChoice};

use crate::io::files::{self, FileError};
use crate::io::{self, DesignError, TableError};
use crate::kinematics::{
    AxleError, AxleModel, AxlePosition, Design, Metric, Motion, Side, SolveOptions, SweepError,
    SweepRange, SweepSpec, TravelReference,
};
use crate::metric::MetricId;
use crate::units::{MAX_INPUT_MM, MAX_ROLL_DEG, deg_to_rad, kph_to_mps, mm_to_m, mps_to_kph};

/// The slowest speed the handling model is run at (km/h): below it the yaw and lateral gains
/// grow as 1/u and the linear tyre model has no meaning.
pub(crate) const MIN_SPEED_KPH: f64 = 1.0;

/// What went wrong; every message names the file, option or field, in the user's units.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error("{0}")]
    Usage(String),
    /// `bench-drag` asked of the library, which opens no window.
    #[error("bench-drag opens the window: run it from the hardpoint binary")]
    NeedsWindow,
    #[error(transparent)]
    File(#[from] FileError),
    /// A design file that cannot be read; the error names the file.
    #[error("{0}")]
    Design(Box<DesignError>),
    #[error("{}: {source}", path.display())]
    Table { path: PathBuf, source: TableError },
    #[error("{}: {source}", path.display())]
    Axle { path: PathBuf, source: AxleError },
    #[error("{}: {source}", path.display())]
    Sweep { path: PathBuf, source: SweepError },
    #[error("{}: {source}", path.display())]
    Schedule {
        path: PathBuf,
        source: io::schedule_csv::ScheduleError,
    },
    #[error("{}: the design has no {axle} axle", path.display())]
    NoAxle { path: PathBuf, axle: &'static str },
    #[error("{}: {source}", path.display())]
    Pose {
        path: PathBuf,
        source: crate::analysis::PoseAxlesError,
    },
    #[error("{0}")]
    Render(#[from] crate::render::RenderError),
    #[error("{0}")]
    Png(#[from] crate::io::png_image::PngError),
    #[error("{}: {message}", path.display())]
    Ride { path: PathBuf, message: String },
    #[error("{}: {message}", path.display())]
    Handling { path: PathBuf, message: String },
    #[error("{}: {message}", path.display())]
    Kc { path: PathBuf, message: String },
    #[error("{}: {source}", path.display())]
    Simulation {
        path: PathBuf,
        source: crate::vehicle::ModelError,
    },
    #[error(transparent)]
    TyreFile(#[from] crate::io::simulation::TyreFileError),
    #[error("{}: {message}", path.display())]
    Study { path: PathBuf, message: String },
    /// Another tool's file (Chrono, Adams) that cannot be read or written; the message names
    /// the place (JSON pointer, line).
    #[error("{}: {message}", path.display())]
    Exchange { path: PathBuf, message: String },
    #[error("--out {} is also an input of this command; write to another file", out.display())]
    OutIsInput { out: PathBuf },
    /// An output (named by its option) that is an input of the command, found before it runs.
    #[error("{flag} {} is also an input of this command ({what}); write to another file", path.display())]
    OutputIsInput {
        flag: &'static str,
        path: PathBuf,
        what: &'static str,
    },
    /// Two outputs of one command on the same file: the second would overwrite the first.
    #[error("{first} and {second} both name {}; give each output its own file", path.display())]
    OutputsCollide {
        first: &'static str,
        second: &'static str,
        path: PathBuf,
    },
    #[error("cannot write to standard output: {0}")]
    Stdout(std::io::Error),
    /// Standard output was closed (`| head`): not an error to report.
    #[error("standard output was closed")]
    BrokenPipe,
}

/// What a successful run reports.
#[derive(Debug, PartialEq, Eq)]
pub enum Outcome {
    Done,
    /// A sweep stopped short; the warnings were printed.
    Partial,
}

/// Runs a subcommand.
///
/// # Errors
/// [`CliError`] for bad values, unreadable or malformed files, unbuildable axles and failed
/// writes.
/// What the binary sets up before it runs a command: SIGINT, SIGTERM and SIGHUP remove any
/// temporary file still being written (module `signals`), and `--force` lets outputs replace
/// read-only files.
pub fn prepare(force: bool) {
    signals::install();
    if force {
        files::allow_replacing_read_only();
    }
}

pub fn run(command: Command) -> Result<Outcome, CliError> {
    match command {
        Command::Sweep(a) => sweep(a),
        Command::Summary(a) => {
            let (design, path) = load(&a.design)?;
            emit(None, &[], summary(&design, &path)?.as_bytes())?;
            Ok(Outcome::Done)
        }
        Command::ExportHardpoints(a) => {
            let (design, path) = load(&a.design.design)?;
            let axle = axle_of(&design, &path, position(a.axle))?;
            let table = io::write_hardpoint_table_in(
                &axle.hardpoints,
                &axle.right_overrides,
                a.convention.convention(),
            );
            emit(a.out.as_deref(), &[&path], table.as_bytes())?;
            Ok(Outcome::Done)
        }
        Command::ImportHardpoints(a) => import_hardpoints(a),
        Command::Import(a) => exchange::import(a),
        Command::Export(a) => exchange::export(a),
        Command::Report(a) => report::report(&a.design.design, a.baseline.as_deref(), &a.out),
        Command::Setup(a) => setup(a),
        Command::Render(a) => render(a),
        Command::Ride(a) => ride(a),
        Command::Handling(a) => handling(a),
        Command::Kc(a) => kc(a),
        Command::Subframe(a) => subframe(a),
        Command::Tyre(a) => tyre_curves(a),
        Command::Simulate(a) => simulate::simulate(a),
        Command::Study(a) => study::run(a),
        Command::Optimise(a) => study::benchmark(a),
        // The window is the binary's to open (main.rs); a library caller has none.
        Command::BenchDrag(_) => Err(CliError::NeedsWindow),
    }
}

/// Writes a warning to standard error; a closed or full stderr is not worth failing for.
pub fn warn(message: &str) {
    let _ = writeln!(std::io::stderr(), "warning: {message}");
}

pub(crate) fn position(axle: AxleArg) -> AxlePosition {
    match axle {
        AxleArg::Front => AxlePosition::Front,
        AxleArg::Rear => AxlePosition::Rear,
    }
}

/// Loads the design named on the command line (`default`: the built-in one) and the path
/// its messages name.
pub fn load(arg: &Path) -> Result<(Design, PathBuf), CliError> {
    let (_, design, path) = load_with_text(arg)?;
    Ok((design, path))
}

/// [`load`], with the text the design was read from (the built-in preset's for `default`),
/// read once.
pub(crate) fn load_with_text(arg: &Path) -> Result<(String, Design, PathBuf), CliError> {
    let (text, path) = if arg.as_os_str() == "default" {
        (
            io::presets::PRESETS[0].1.to_owned(),
            PathBuf::from("built-in default"),
        )
    } else {
        (files::read_text(arg)?, arg.to_owned())
    };
    let mut design = io::parse_design(&text)
        .map_err(|source| CliError::Design(Box::new(source.in_file(&path))))?;
    let folder = path.parent().unwrap_or(Path::new("."));
    io::stiffness_file::read_stiffness_files(&mut design, folder)
        .map_err(|source| CliError::Design(Box::new(source)))?;
    Ok((text, design, path))
}

/// Writes `bytes` to `out` (atomically) or to standard output. `inputs` are the files this
/// command read: `out` may not be one of them.
pub(crate) fn emit(out: Option<&Path>, inputs: &[&Path], bytes: &[u8]) -> Result<(), CliError> {
    emit_with(out, inputs, |w| w.write_all(bytes))
}

/// [`emit`] with the contents streamed by `write` through a buffer; a closed standard output
/// is [`CliError::BrokenPipe`].
fn emit_with(
    out: Option<&Path>,
    inputs: &[&Path],
    write: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
) -> Result<(), CliError> {
    match out {
        None => {
            let mut stdout =
                std::io::BufWriter::with_capacity(256 * 1024, std::io::stdout().lock());
            write(&mut stdout)
                .and_then(|()| stdout.flush())
                .map_err(|e| match e.kind() {
                    std::io::ErrorKind::BrokenPipe => CliError::BrokenPipe,
                    _ => CliError::Stdout(e),
                })
        }
        Some(path) => {
            if inputs.iter().any(|input| files::same_file(path, input)) {
                return Err(CliError::OutIsInput {
                    out: path.to_owned(),
                });
            }
            Ok(files::write_atomically_with(path, write)?)
        }
    }
}

/// Refuses, before any work is done, an output that would overwrite one of the command's
/// inputs (each named with what it is: `"the study file"`) or another of its outputs (each
/// named by its option: `"--out"`). Outputs that do not exist yet are compared by their
/// folder (resolved) and name.
pub(crate) fn check_outputs(
    outputs: &[(&'static str, Option<&Path>)],
    inputs: &[(&'static str, &Path)],
) -> Result<(), CliError> {
    let given: Vec<(&'static str, &Path)> = outputs
        .iter()
        .filter_map(|(flag, path)| path.map(|p| (*flag, p)))
        .collect();
    for (k, (flag, path)) in given.iter().enumerate() {
        if let Some((what, _)) = inputs.iter().find(|(_, i)| files::same_target(path, i)) {
            return Err(CliError::OutputIsInput {
                flag,
                path: path.to_path_buf(),
                what,
            });
        }
        if let Some((first, _)) = given[..k].iter().find(|(_, p)| files::same_target(path, p)) {
            return Err(CliError::OutputsCollide {
                first,
                second: flag,
                path: path.to_path_buf(),
            });
        }
    }
    Ok(())
}

/// `tyre FILE.tir`: steady-state forces of a PAC2002 tyre over a sweep of slip angle or ratio
/// (W axes; the header `slip_angle_deg,slip_ratio,camber_deg,fz_n,fx_n,fy_n,mz_nm`).
fn tyre_curves(a: args::TyreArgs) -> Result<Outcome, CliError> {
    use crate::tyre::SlipState;
    check_outputs(
        &[("--out", a.out.as_deref())],
        &[("the tyre file", a.file.as_path())],
    )?;
    let text = files::read_text(&a.file)?;
    let tyre = io::tir::parse_tir(&text).map_err(|e| CliError::Exchange {
        path: a.file.clone(),
        message: e.to_string(),
    })?;
    let check = |ok: bool, what: &str| {
        if ok {
            Ok(())
        } else {
            Err(CliError::Usage(what.to_owned()))
        }
    };
    check(
        a.fz_n > 0.0 && a.fz_n <= 1e6,
        "--fz-n must be above 0 N and at most 1e6 N",
    )?;
    check(
        a.camber_deg.abs() <= 30.0,
        "--camber-deg must be within ±30",
    )?;
    check(
        a.slip_angle_deg.abs() <= 89.0,
        "--slip-angle-deg must be within ±89",
    )?;
    check(
        a.slip_ratio.abs() <= 10.0,
        "--slip-ratio must be within ±10",
    )?;
    let limit = match a.sweep {
        args::TyreSweepChoice::SlipAngle => 89.0,
        args::TyreSweepChoice::SlipRatio => 10.0,
    };
    check(
        a.from <= a.to && a.from.abs() <= limit && a.to.abs() <= limit,
        &format!("--from and --to must run from a lower to a higher value within ±{limit}"),
    )?;
    check(a.step > 0.0, "--step must be positive")?;
    let steps = ((a.to - a.from) / a.step).floor();
    check(
        steps <= 100_000.0,
        "the sweep has more than 100 000 steps; give a larger --step",
    )?;
    let side = match a.side {
        Some(args::TyreSideChoice::Left) => crate::kinematics::Side::Left,
        Some(args::TyreSideChoice::Right) => crate::kinematics::Side::Right,
        None => tyre.side,
    };
    let mut csv = String::from("slip_angle_deg,slip_ratio,camber_deg,fz_n,fx_n,fy_n,mz_nm\n");
    let number = |v: f64| format!("{}", v + 0.0);
    for k in 0..=(steps as usize) {
        let x = (a.from + k as f64 * a.step).min(a.to);
        let (alpha_deg, kappa) = match a.sweep {
            args::TyreSweepChoice::SlipAngle => (x, a.slip_ratio),
            args::TyreSweepChoice::SlipRatio => (a.slip_angle_deg, x),
        };
        let f = tyre.forces(&SlipState {
            fz: a.fz_n,
            slip_angle: crate::units::deg_to_rad(alpha_deg),
            slip_ratio: kappa,
            inclination: crate::units::deg_to_rad(a.camber_deg),
            side,
        });
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{}",
            io::number::format_decimal(alpha_deg),
            io::number::format_decimal(kappa),
            io::number::format_decimal(a.camber_deg),
            io::number::format_decimal(a.fz_n),
            number(f.fx),
            number(f.fy),
            number(f.mz)
        );
    }
    emit(a.out.as_deref(), &[&a.file], csv.as_bytes())?;
    Ok(Outcome::Done)
}

/// The design's axle at `position`, or the error naming the file and the axle.
pub(crate) fn axle_of<'a>(
    design: &'a Design,
    path: &Path,
    position: AxlePosition,
) -> Result<&'a crate::kinematics::AxleDesign, CliError> {
    design.axle(position).ok_or(CliError::NoAxle {
        path: path.to_owned(),
        axle: position.name(),
    })
}

pub(crate) fn axle_model(
    design: &Design,
    path: &Path,
    position: AxlePosition,
) -> Result<AxleModel, CliError> {
    let axle = axle_of(design, path, position)?;
    AxleModel::from_design(design, position, axle).map_err(|source| CliError::Axle {
        path: path.to_owned(),
        source,
    })
}

/// Checks a sweep range or pose in the user's units, before anything is solved.
fn check_input(motion: Motion, key: &str, value: f64) -> Result<(), CliError> {
    let (limit, unit) = match motion {
        Motion::Roll => (MAX_ROLL_DEG, "deg"),
        Motion::Bump | Motion::Steer => (MAX_INPUT_MM, "mm"),
    };
    if value.abs() > limit {
        return Err(CliError::Usage(format!(
            "--{key}: {value} {unit} is beyond ±{limit} {unit}"
        )));
    }
    Ok(())
}

fn to_si(motion: Motion, value: f64) -> f64 {
    match motion {
        Motion::Roll => deg_to_rad(value),
        Motion::Bump | Motion::Steer => mm_to_m(value),
    }
}

/// `sweep --schedule`: the rows of a test schedule, in order.
fn schedule(
    a: &args::SweepArgs,
    design: &Design,
    path: &Path,
    position: AxlePosition,
    file: &Path,
) -> Result<Outcome, CliError> {
    let reference = a.travel_reference.reference();
    let text = files::read_text(file)?;
    let (rows, lines) = io::schedule_csv::parse_schedule(&text, position, design.vehicle.wheelbase)
        .map_err(|source| CliError::Schedule {
            path: file.to_path_buf(),
            source,
        })?;
    let model = axle_model(design, path, position)?;
    let schedule = model
        .sweep_schedule(&rows, reference, &SolveOptions::default())
        .map_err(|source| CliError::Sweep {
            path: path.to_path_buf(),
            source,
        })?;
    let csv = io::schedule_csv::write_schedule_csv(
        &schedule,
        model.static_track(),
        a.convention.convention(),
    );
    emit(a.out.as_deref(), &[path, file], csv.as_bytes())?;
    Ok(match &schedule.failure {
        Some(failure) => {
            let line = lines.get(failure.row - 1).copied().unwrap_or_default();
            warn(&format!(
                "{} axle, {} line {line}: {failure}",
                position.name(),
                file.display()
            ));
            Outcome::Partial
        }
        None => Outcome::Done,
    })
}

fn sweep(a: args::SweepArgs) -> Result<Outcome, CliError> {
    let (design, path) = load(&a.design.design)?;
    let position = position(a.axle);
    if let Some(file) = &a.schedule {
        return schedule(&a, &design, &path, position, file);
    }
    let motion = match a.motion {
        MotionArg::Bump | MotionArg::BumpSteer => Motion::Bump,
        MotionArg::Roll => Motion::Roll,
        MotionArg::Steer => Motion::Steer,
    };
    let reference = a.travel_reference.reference();
    let (default_from, default_to, default_step) = match motion {
        Motion::Bump => (-80.0, 80.0, 1.0),
        Motion::Roll => (-3.0, 3.0, 0.1),
        Motion::Steer => (-40.0, 40.0, 1.0),
    };
    let range = input_range(
        motion,
        ["from", "to", "step"],
        (a.from, a.to, a.step),
        (default_from, default_to, default_step),
    )?;
    let model = axle_model(&design, &path, position)?;
    let track = model.static_track();
    if a.motion == MotionArg::BumpSteer {
        let racks = input_range(
            Motion::Steer,
            ["rack-from", "rack-to", "rack-step"],
            (a.rack_from, a.rack_to, a.rack_step),
            (-40.0, 40.0, 10.0),
        )?;
        let rows = model
            .sweep_grid(&range, &racks, reference, &SolveOptions::default())
            .map_err(|source| CliError::Sweep {
                path: path.clone(),
                source,
            })?;
        let csv = io::sweep_csv::write_grid_csv(&rows, track, a.convention.convention());
        emit(a.out.as_deref(), &[&path], csv.as_bytes())?;
        let mut partial = false;
        for (rack, sweep) in &rows {
            for failure in &sweep.failures {
                partial = true;
                warn(&format!(
                    "{} axle at rack {} mm: {failure}",
                    position.name(),
                    io::number::format_mm(*rack)
                ));
            }
        }
        return Ok(if partial {
            Outcome::Partial
        } else {
            Outcome::Done
        });
    }
    let spec = SweepSpec {
        motion,
        range,
        reference,
    };
    let sweep = model
        .sweep(&spec, &SolveOptions::default())
        .map_err(|source| CliError::Sweep {
            path: path.clone(),
            source,
        })?;
    emit_with(a.out.as_deref(), &[&path], |w| {
        io::sweep_csv::write_sweep_csv_to(w, &sweep, track, a.convention.convention())
    })?;
    for failure in &sweep.failures {
        warn(&format!("{} axle: {failure}", position.name()));
    }
    Ok(if sweep.failures.is_empty() {
        Outcome::Done
    } else {
        Outcome::Partial
    })
}

/// `setup`: solves the turnbuckle (toe) or the shim stack (camber) and writes the adjusted
/// design; prints the adjustment.
fn setup(a: args::SetupArgs) -> Result<Outcome, CliError> {
    use crate::kinematics::setup::{solve_camber, solve_ride_height, solve_toe};
    let (source_text, mut design, path) = load_with_text(&a.design.design)?;
    let position = position(a.axle);
    let failed = |e: crate::kinematics::setup::SetupError| CliError::Exchange {
        path: path.clone(),
        message: e.to_string(),
    };
    let (line, axle) = match (a.toe_deg, a.camber_deg, a.ride_height_mm) {
        (_, _, Some(height)) => {
            if height.abs() > 500.0 {
                return Err(CliError::Usage(format!(
                    "--ride-height-mm: {height} mm is beyond ±500 mm"
                )));
            }
            let (change, axle) =
                solve_ride_height(&design, position, mm_to_m(height)).map_err(failed)?;
            (
                format!(
                    "{} axle: pushrod {:+.4} mm for a ride height of {height} mm",
                    position.name(),
                    io::number::format_mm(change).parse::<f64>().unwrap_or(0.0)
                ),
                axle,
            )
        }
        (Some(toe), _, _) => {
            let (change, axle) = solve_toe(&design, position, deg_to_rad(toe)).map_err(failed)?;
            (
                format!(
                    "{} axle: tie rod {:+.4} mm for static toe {toe} deg",
                    position.name(),
                    io::number::format_mm(change).parse::<f64>().unwrap_or(0.0)
                ),
                axle,
            )
        }
        (None, Some(camber), _) => {
            let normal = glam::DVec3::from_array(a.shim_normal);
            let (stack, axle) =
                solve_camber(&design, position, deg_to_rad(camber), normal).map_err(failed)?;
            (
                format!(
                    "{} axle: camber shims {:+.4} mm along ({}) for static camber {camber} deg",
                    position.name(),
                    io::number::format_mm(stack).parse::<f64>().unwrap_or(0.0),
                    a.shim_normal.map(|v| v.to_string()).join(", ")
                ),
                axle,
            )
        }
        (None, None, None) => {
            return Err(CliError::Usage(
                "give --toe-deg, --camber-deg or --ride-height-mm".into(),
            ));
        }
    };
    match position {
        AxlePosition::Front => design.front = Some(axle),
        AxlePosition::Rear => design.rear = Some(axle),
    }
    // The input's text rewritten where the set-up changed it (its comments kept).
    let text = io::design_edit::merged_design(&source_text, &design)
        .unwrap_or_else(|_| io::write_design(&design));
    emit(Some(&a.out), &[&path], text.as_bytes())?;
    let _ = writeln!(std::io::stdout(), "{line}");
    Ok(Outcome::Done)
}

/// A sweep range from the options named `names` (from, to, step; in the motion's edge unit,
/// `defaults` where not given), checked: inside the input limits, rising, a step of at least
/// 1e-6 and at most 100 000 steps.
fn input_range(
    motion: Motion,
    names: [&str; 3],
    (from, to, step): (Option<f64>, Option<f64>, Option<f64>),
    defaults: (f64, f64, f64),
) -> Result<SweepRange, CliError> {
    let [from_name, to_name, step_name] = names;
    let from = from.unwrap_or(defaults.0);
    let to = to.unwrap_or(defaults.1);
    let step = step.unwrap_or(defaults.2);
    let unit = if motion == Motion::Roll { "deg" } else { "mm" };
    check_input(motion, from_name, from)?;
    check_input(motion, to_name, to)?;
    if from > to {
        return Err(CliError::Usage(format!(
            "--{from_name} {from} {unit} is above --{to_name} {to} {unit}: the range runs from the lower value to the higher"
        )));
    }
    if step < 1e-6 {
        return Err(CliError::Usage(format!(
            "--{step_name} {step} {unit}: the step must be at least 1e-6 {unit}"
        )));
    }
    if (to - from) / step > 100_000.0 {
        return Err(CliError::Usage(format!(
            "--{step_name} {step} {unit} gives {:.0} steps from {from} to {to}; at most 100000 are allowed",
            (to - from) / step
        )));
    }
    Ok(SweepRange {
        from: to_si(motion, from),
        to: to_si(motion, to),
        step: to_si(motion, step),
    })
}

/// Replaces an axle's points from a table, editing the design's own text so its comments and
/// layout survive ([`io::design_edit`]); the result is read back and must be the design with
/// the new points.
fn import_hardpoints(a: args::ImportArgs) -> Result<Outcome, CliError> {
    let (source_text, mut design, path) = load_with_text(&a.design.design)?;
    let position = position(a.axle);
    let source = a.csv.clone().or(a.xlsx.clone()).unwrap_or_default();
    let axle = match position {
        AxlePosition::Front => design.front.as_mut(),
        AxlePosition::Rear => design.rear.as_mut(),
    }
    .ok_or(CliError::NoAxle {
        path: path.clone(),
        axle: position.name(),
    })?;
    let asked = a.convention.map(args::ConventionChoice::convention);
    let table = match (&a.csv, &a.xlsx) {
        (Some(csv), _) => {
            let text = files::read_text(csv)?;
            io::parse_hardpoint_table_in(&text, axle.topology, asked).map_err(|source| {
                CliError::Table {
                    path: csv.clone(),
                    source,
                }
            })?
        }
        (None, Some(book)) => {
            let bytes = files::read_bytes(book)?;
            // The axle's own sheet unless one is named: never the front's for the rear.
            let sheet = a
                .sheet
                .clone()
                .unwrap_or_else(|| io::workbook::hardpoint_sheet(position));
            io::workbook::read_hardpoint_sheet(&bytes, Some(&sheet), axle.topology, asked).map_err(
                |e| CliError::Exchange {
                    path: book.clone(),
                    message: e.to_string(),
                },
            )?
        }
        (None, None) => return Err(CliError::Usage("give --csv or --xlsx".into())),
    };
    axle.hardpoints = table.left.clone();
    axle.right_overrides = table.right.clone();
    axle_model(&design, &source, position)?;
    let edited = io::design_edit::replace_hardpoints(&source_text, position, &table)
        .map_err(|e| CliError::Usage(format!("{}: {e}", path.display())))?;
    // The edited text must read back as exactly the design with the new points.
    let back = io::parse_design(&edited)
        .map_err(|source| CliError::Design(Box::new(source.in_file(&a.out))))?;
    let text = if back == design {
        edited
    } else {
        io::write_design(&design)
    };
    emit(Some(&a.out), &[&path, &source], text.as_bytes())?;
    Ok(Outcome::Done)
}

fn render(a: args::RenderArgs) -> Result<Outcome, CliError> {
    use crate::render::{
        Camera, Construction, Offscreen, PosedAxle, Scene, SceneOptions, StandardView,
    };
    let started = std::time::Instant::now();
    let (design, path) = load(&a.design.design)?;
    let view = match a.view {
        args::ViewChoice::Front => StandardView::Front,
        args::ViewChoice::Rear => StandardView::Rear,
        args::ViewChoice::Side => StandardView::Side,
        args::ViewChoice::Top => StandardView::Top,
        args::ViewChoice::Iso => StandardView::Iso,
    };
    let (motion, value, key) = match (a.travel, a.roll, a.rack) {
        (Some(v), _, _) => (Motion::Bump, v, "travel"),
        (_, Some(v), _) => (Motion::Roll, v, "roll"),
        (_, _, Some(v)) => (Motion::Steer, v, "rack"),
        _ => (Motion::Bump, 0.0, "travel"),
    };
    check_input(motion, key, value)?;
    let axles: Vec<AxlePosition> = match a.axle {
        AxlesArg::Both => [AxlePosition::Front, AxlePosition::Rear]
            .into_iter()
            .filter(|p| design.axle(*p).is_some())
            .collect(),
        AxlesArg::Front => vec![AxlePosition::Front],
        AxlesArg::Rear => vec![AxlePosition::Rear],
    };
    let mut construction = Construction::default();
    for item in &a.show {
        match item {
            ShowChoice::SteerAxis => construction.steer_axis = true,
            ShowChoice::FrontView => construction.front_view = true,
            ShowChoice::SideView => construction.side_view = true,
            ShowChoice::RollAxis => construction.roll_axis = true,
            ShowChoice::Ackermann => construction.ackermann = true,
        }
    }
    let solved = crate::analysis::pose_axles(&design, &axles, motion, to_si(motion, value))
        .map_err(|source| CliError::Pose {
            path: path.clone(),
            source,
        })?;
    let posed = PosedAxle::kinematic(&solved);
    // By default the tyres are seen through in the orthographic views, where a solid tyre
    // would hide the linkage behind it, and solid in the iso view.
    let wheels = a.wheels.unwrap_or(if view == StandardView::Iso {
        args::WheelsChoice::Solid
    } else {
        args::WheelsChoice::Outline
    });
    let (tubes, bushings) = crate::views::drawn_parts(&design, &axles);
    let scene = Scene::build(
        &posed,
        &SceneOptions {
            construction,
            hide_wheels: wheels == args::WheelsChoice::Hidden,
            outline_wheels: wheels == args::WheelsChoice::Outline,
            translucent_wheels: wheels == args::WheelsChoice::Translucent,
            labels: a.labels,
            cg: design.vehicle.cg(),
            bushings,
            tubes,
            ..SceneOptions::default()
        },
    );
    let mut camera = Camera::standard(view, scene.min, scene.max, a.width as f32 / a.height as f32);
    // In a roll pose the road is drawn level and the body leans, as in the app.
    if motion == Motion::Roll {
        camera.road_roll = scene.road_roll();
    }
    let solved_at = started.elapsed();
    let mut target = Offscreen::with_samples(a.width, a.height, a.samples)?;
    let device_at = started.elapsed();
    let mut image = target.render(&scene, &camera)?;
    crate::render::labels::stamp_labels(&mut image, &scene.labels, &scene.wheels, &camera);
    crate::render::labels::stamp_annotations(&mut image, &scene.patches, &camera);
    let rendered_at = started.elapsed();
    let png = crate::io::png_image::encode_png(image.width, image.height, &image.pixels)?;
    emit(Some(&a.out), &[&path], &png)?;
    if a.timing {
        let _ = writeln!(
            std::io::stderr(),
            "adapter: {}; load+solve {:.1} ms, device {:.1} ms, render+readback {:.1} ms, total {:.1} ms",
            target.adapter_name,
            crate::units::s_to_ms(solved_at.as_secs_f64()),
            crate::units::s_to_ms((device_at - solved_at).as_secs_f64()),
            crate::units::s_to_ms((rendered_at - device_at).as_secs_f64()),
            crate::units::s_to_ms(started.elapsed().as_secs_f64())
        );
    }
    Ok(Outcome::Done)
}

fn ride(a: args::RideArgs) -> Result<Outcome, CliError> {
    use crate::io::ride_preset::{RIDE_PRESETS, ride_preset};
    let (design, path) = load(&a.design.design)?;
    let failed = |message: String| CliError::Ride {
        path: path.clone(),
        message,
    };
    let reference = a.preset.clone().unwrap_or_else(|| "olley_comfort".into());
    let preset = match ride_preset(&reference) {
        Some(Ok(p)) => p,
        Some(Err(e)) => return Err(failed(format!("ride preset {reference}: {e}"))),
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
    let (mass, elastics, geometry) =
        crate::analysis::ride_inputs(&design, &analysis).map_err(|e| failed(e.to_string()))?;
    let setup = match a.preset {
        Some(_) => Some(
            crate::ride::apply_preset(
                &mass,
                [&elastics[0], &elastics[1]],
                [&geometry[0], &geometry[1]],
                &preset,
            )
            .map_err(|e| failed(e.to_string()))?,
        ),
        None => None,
    };
    let used = setup.as_ref().map_or(elastics, |s| s.elastics);
    let report =
        crate::ride::ride_report(&mass, [&used[0], &used[1]], [&geometry[0], &geometry[1]])
            .map_err(|e| failed(e.to_string()))?;
    let checks = crate::ride::olley_checks(&report, &mass, &preset);
    let write = if a.json {
        crate::io::ride_json::ride_json
    } else {
        crate::io::ride_json::ride_text
    };
    let text = write(&design.name, &preset.name, &report, &checks, setup.as_ref());
    emit(None, &[], text.as_bytes())?;
    Ok(Outcome::Done)
}

fn handling(a: args::HandlingArgs) -> Result<Outcome, CliError> {
    let (design, path) = load(&a.design.design)?;
    let failed = |message: String| CliError::Handling {
        path: path.clone(),
        message,
    };
    let speed = match a.speed_kph {
        Some(v) if (MIN_SPEED_KPH..=500.0).contains(&v) => kph_to_mps(v),
        Some(v) => {
            return Err(CliError::Usage(format!(
                "--speed-kph: {v} km/h is not in {MIN_SPEED_KPH} to 500 km/h"
            )));
        }
        None => design
            .vehicle
            .handling
            .map_or(kph_to_mps(100.0), |h| h.speed),
    };
    let analysis =
        crate::analysis::Analysis::compute(&design, &crate::analysis::AnalysisSettings::default());
    let model = crate::analysis::handling_model(&design, &analysis, speed)
        .map_err(|e| failed(e.to_string()))?;
    let report = model
        .report()
        .map_err(|e| failed(format!("at {:.1} km/h: {e}", mps_to_kph(speed))))?;
    let compliant = [AxlePosition::Front, AxlePosition::Rear]
        .iter()
        .any(|p| design.axle(*p).is_some_and(|a| !a.compliance.is_rigid()));
    let rigid = if compliant {
        let model = crate::analysis::rigid_handling_model(&design, &analysis, speed)
            .map_err(|e| failed(e.to_string()))?;
        Some(model.report().map_err(|e| failed(e.to_string()))?)
    } else {
        None
    };
    let rigid_subframe = if design.has_flexible_subframe() {
        let rigid_design = design.with_rigid_subframes();
        let model = crate::analysis::handling_model(&rigid_design, &analysis, speed)
            .map_err(|e| failed(e.to_string()))?;
        Some(model.report().map_err(|e| failed(e.to_string()))?)
    } else {
        None
    };
    let (rigid, rigid_subframe) = (rigid.as_ref(), rigid_subframe.as_ref());
    let text = if a.json {
        crate::io::handling_json::handling_json(&design.name, &report, rigid, rigid_subframe)
    } else {
        crate::io::handling_json::handling_text(&design.name, &report, rigid, rigid_subframe)
    };
    emit(None, &[], text.as_bytes())?;
    Ok(Outcome::Done)
}

/// A flexible subframe's attachments, condensed matrix, mass and modes.
fn subframe(a: args::SubframeArgs) -> Result<Outcome, CliError> {
    let (design, path) = load(&a.design.design)?;
    let position = position(a.axle);
    let failed = |message: String| CliError::Kc {
        path: path.clone(),
        message: format!("{} axle: {message}", position.name()),
    };
    let axle = design
        .axle(position)
        .ok_or_else(|| failed("the design has no such axle".into()))?;
    let report =
        crate::compliance::modes::subframe_report(axle).map_err(|e| failed(e.to_string()))?;
    if let Some(out) = &a.dmig {
        let c = &report.condensed;
        let names: Vec<String> = c.attachments.iter().map(|a| a.name()).collect();
        let punch = io::stiffness_file::write_dmig("KAAX", &names, &c.matrix, 1);
        emit(Some(out), &[&path], punch.as_bytes())?;
    }
    let text = if a.json {
        io::subframe_report::subframe_json(&design.name, position.name(), &report)
    } else {
        io::subframe_report::subframe_text(&design.name, position.name(), &report)
    };
    emit(None, &[], text.as_bytes())?;
    Ok(Outcome::Done)
}

/// The K&C rig: a test as CSV (exit 1 when it stops short), or the gradient table.
fn kc(a: args::KcArgs) -> Result<Outcome, CliError> {
    use crate::compliance::{KcAxle, KcTest};
    use args::KcTestChoice;
    let (design, path) = load(&a.design.design)?;
    let position = position(a.axle);
    let failed = |message: String| CliError::Kc {
        path: path.clone(),
        message,
    };
    let Some(choice) = a.test else {
        return kc_gradients(&a, &design, &path, position);
    };
    let test = match choice {
        KcTestChoice::Vertical => KcTest::Vertical,
        KcTestChoice::Roll => KcTest::Roll,
        KcTestChoice::Lateral => KcTest::Lateral,
        KcTestChoice::Braking => KcTest::Braking,
        KcTestChoice::Traction => KcTest::Traction,
        KcTestChoice::Aligning => KcTest::Aligning,
    };
    let unit = test.unit();
    let range = kc_range(&a, test)?;
    let rig = KcAxle::from_design(&design, position).map_err(|e| failed(e.to_string()))?;
    let sweep = rig
        .run(test, &range)
        .map_err(|e| CliError::Usage(format!("--from/--to/--step: {e}")))?;
    emit(
        a.out.as_deref(),
        &[&path],
        io::kc_report::kc_csv(&sweep).as_bytes(),
    )?;
    for f in &sweep.failures {
        warn(&format!(
            "{} axle, {} test: no equilibrium at {} {} (the last at {} {}): {}",
            position.name(),
            test.name(),
            unit.from_si(f.requested),
            unit.symbol(),
            unit.from_si(f.last),
            unit.symbol(),
            f.error
        ));
    }
    Ok(if sweep.failures.is_empty() {
        Outcome::Done
    } else {
        Outcome::Partial
    })
}

/// `kc` without `--test`: the axle's gradients (and, with a flexible subframe, the same axle's
/// with it rigid) as text or JSON.
fn kc_gradients(
    a: &args::KcArgs,
    design: &Design,
    path: &Path,
    position: AxlePosition,
) -> Result<Outcome, CliError> {
    use crate::compliance::gradients;
    let failed = |message: String| CliError::Kc {
        path: path.to_owned(),
        message,
    };
    let table = gradients(design, position).map_err(|e| failed(e.to_string()))?;
    let flexible = design
        .axle(position)
        .is_some_and(|a| a.has_flexible_subframe());
    let rigid_subframe = if flexible {
        Some(
            gradients(&design.with_rigid_subframes(), position)
                .map_err(|e| failed(e.to_string()))?,
        )
    } else {
        None
    };
    let text = if a.json {
        io::kc_report::gradients_json(position.name(), &table, rigid_subframe.as_deref())
    } else {
        io::kc_report::gradients_text(position.name(), &table, rigid_subframe.as_deref())
    };
    emit(a.out.as_deref(), &[path], text.as_bytes())?;
    Ok(Outcome::Done)
}

/// The load range `kc --test` sweeps: the test's default where a bound is not given, each
/// bound within the rig's reach, at most 10 000 steps.
fn kc_range(a: &args::KcArgs, test: crate::compliance::KcTest) -> Result<SweepRange, CliError> {
    use crate::compliance::KcTest;
    let unit = test.unit();
    let default = test.default_range();
    let edge = |v: Option<f64>, d: f64| v.map_or(d, |v| unit.to_si(v));
    // Values in messages as the user wrote them (`1e-300`, not three hundred zeros).
    let shown = |v: f64| {
        let v = unit.from_si(v);
        if v == 0.0 || (1e-4..1e15).contains(&v.abs()) {
            format!("{v}")
        } else {
            format!("{v:e}")
        }
    };
    let range = SweepRange {
        from: edge(a.from, default.from),
        to: edge(a.to, default.to),
        step: edge(a.step, default.step),
    };
    let limit = match test {
        KcTest::Vertical | KcTest::Roll => 0.3,
        _ => 1e5,
    };
    for (name, v) in [("from", range.from), ("to", range.to)] {
        if v.abs() > limit {
            return Err(CliError::Usage(format!(
                "--{name} {} {}: the rig takes at most ±{} {}",
                shown(v),
                unit.symbol(),
                unit.from_si(limit),
                unit.symbol()
            )));
        }
    }
    if !(range.step > 0.0 && (range.to - range.from) / range.step <= 10_000.0) {
        return Err(CliError::Usage(format!(
            "--step {} {}: the step must be positive and give at most 10000 steps",
            shown(range.step),
            unit.symbol()
        )));
    }
    Ok(range)
}

/// A metric for people: a number to `decimals`, or `—` and the reason.
fn show(value: Metric, decimals: usize) -> String {
    match value {
        Ok(v) => format!("{v:.decimals$}"),
        Err(u) => format!("— ({u})"),
    }
}

/// The design-position metrics the summary lists, with the decimals each is shown to.
const SUMMARY: &[(MetricId, usize)] = &[
    (MetricId::Camber, 3),
    (MetricId::Toe, 3),
    (MetricId::Caster, 2),
    (MetricId::Kpi, 2),
    (MetricId::ScrubRadius, 1),
    (MetricId::CasterTrail, 1),
    (MetricId::MechanicalTrail, 1),
    (MetricId::KingpinOffset, 1),
    (MetricId::CamberGain, 5),
    (MetricId::BumpSteer, 5),
    (MetricId::Fvsa, 0),
    (MetricId::Svsa, 0),
    (MetricId::RollCentreZ, 1),
    (MetricId::RollCentreGeometricZ, 1),
    (MetricId::AntiBrake, 1),
    (MetricId::AntiDrive, 1),
    (MetricId::SpringMotionRatio, 3),
    (MetricId::DamperMotionRatio, 3),
];

/// Design-position metrics of every axle and a short bump table.
fn summary(design: &Design, path: &Path) -> Result<String, CliError> {
    let options = SolveOptions::default();
    let mut out = format!("{}\n", design.name);
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let Some(axle) = design.axle(position) else {
            continue;
        };
        let model = axle_model(design, path, position)?;
        let spec = SweepSpec {
            motion: Motion::Bump,
            range: SweepRange {
                from: -0.08,
                to: 0.08,
                step: 0.02,
            },
            reference: TravelReference::WheelCentre,
        };
        let sweep = model
            .sweep(&spec, &options)
            .map_err(|source| CliError::Sweep {
                path: path.to_owned(),
                source,
            })?;
        let _ = writeln!(
            out,
            "\n{} axle ({})",
            position.name(),
            axle.topology.file_name()
        );
        if let Some(design_step) = sweep.design_step() {
            for &(metric, decimals) in SUMMARY {
                let value = show(metric.value(design_step, Side::Left, 0.0), decimals);
                let _ = writeln!(out, "  {:<28} {value}", metric.column());
            }
        }
        let _ = writeln!(
            out,
            "\n  {:>9} {:>10} {:>9} {:>12} {:>11} {:>9}",
            "travel_mm", "camber_deg", "toe_deg", "roll_ctr_mm", "half_trk_mm", "spring_mr"
        );
        for step in &sweep.steps {
            let value =
                |metric: MetricId, decimals| show(metric.value(step, Side::Left, 0.0), decimals);
            let _ = writeln!(
                out,
                "  {:>9.1} {:>10} {:>9} {:>12} {:>11} {:>9}",
                Motion::Bump.input_unit().from_si(step.input),
                value(MetricId::Camber, 3),
                value(MetricId::Toe, 3),
                value(MetricId::RollCentreZ, 1),
                value(MetricId::HalfTrackChange, 2),
                value(MetricId::SpringMotionRatio, 3),
            );
        }
        for failure in &sweep.failures {
            let _ = writeln!(out, "  warning: {failure}");
        }
    }
    Ok(out)
}
