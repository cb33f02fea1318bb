//! The command line, declared with clap (derive): every subcommand has `--help`, the program
//! `--version`; values are checked as they are parsed (a number must be finite, a choice one of
//! its names), so a bad option gets clap's message naming it, with exit status 2.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// Suspension kinematics for chassis engineers: double wishbone, MacPherson, five-link.
#[derive(Debug, Parser)]
#[command(
    name = "hardpoint",
    version,
    args_conflicts_with_subcommands = true,
    after_help = "DESIGN is a design file (.toml) or `default` for the built-in design.\n\
                  Without a subcommand: the window, on FILE.toml or the built-in default design.\n\
                  Exit status: 0 done, 1 a sweep stopped short (the valid part is written), 2 error."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// A design file to open in the window.
    #[arg(value_name = "FILE.toml")]
    pub window_design: Option<PathBuf>,
    /// Let outputs replace read-only (0444) files, which are refused otherwise.
    #[arg(long, global = true)]
    pub force: bool,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Sweep one axle through bump, roll or rack travel; every metric as CSV.
    Sweep(SweepArgs),
    /// Design-position metrics of every axle and a short bump table.
    Summary(DesignArg),
    /// Write an axle's hardpoint table (CSV, left corner, right-side overrides with side=right).
    ExportHardpoints(ExportArgs),
    /// Replace an axle's hardpoints from a table and write the new design.
    ImportHardpoints(ImportArgs),
    /// Bring a suspension in from another tool's file (Chrono JSON, Adams/Car hardpoints).
    Import(ImportFormatArgs),
    /// Write an axle in another tool's format (Chrono JSON, Adams/Car hardpoints, a workbook).
    Export(ExportFormatArgs),
    /// One self-contained HTML design report: views, hardpoints, curves, metrics, ride,
    /// handling, K&C, beside a baseline when one is given.
    Report(ReportArgs),
    /// Set the car up as a mechanic would: the tie-rod turnbuckle for a static toe, or the
    /// camber shims for a static camber; writes the adjusted design and prints the adjustment.
    Setup(SetupArgs),
    /// Draw the suspension to a PNG, offscreen.
    Render(RenderArgs),
    /// Ride and roll: frequencies, roll gradient, load transfer, damping, Olley checks.
    Ride(RideArgs),
    /// Handling response: understeer, yaw and roll gains, frequency response.
    Handling(HandlingArgs),
    /// The K&C rig: one test as CSV, or the compliance gradients (text or JSON).
    Kc(KcArgs),
    /// A flexible subframe: its attachments, condensed stiffness (SI), mass, and free-free and
    /// mounted natural frequencies with their shapes.
    Subframe(SubframeArgs),
    /// Steady-state curves of a PAC2002 tyre (`.tir`): forces and aligning moment against slip.
    Tyre(TyreArgs),
    /// A full-vehicle manoeuvre on the design's own linkages and tyres: ramp steer (ISO 4138),
    /// step steer (ISO 7401), sine or sine-sweep steering; figures as text or JSON, the time
    /// history as CSV.
    Simulate(SimulateArgs),
    /// A study file: a design of experiments with its sensitivity, or NSGA-II's Pareto front.
    Study(StudyArgs),
    /// NSGA-II on a standard test problem, writing its final non-dominated front.
    Optimise(BenchmarkArgs),
    /// Open the window, drag a point along a fixed path through egui's pointer events, and
    /// print the frame times (`name value` per line).
    BenchDrag(BenchDragArgs),
}

#[derive(Debug, Args)]
pub struct BenchDragArgs {
    #[command(flatten)]
    pub design: DesignArg,
    /// The front-left point to drag (a hardpoint name).
    #[arg(long, default_value = "uca_outer")]
    pub point: String,
    /// Frames to time while dragging (10 to 100000).
    #[arg(long, default_value_t = 120, value_parser = clap::value_parser!(u32).range(10..=100_000))]
    pub frames: u32,
    /// Window size, WIDTHxHEIGHT in points.
    #[arg(long, default_value = "1440x900", value_parser = window_size)]
    pub size: (u32, u32),
}

/// `1440x900` → (1440, 900), each 200 to 8192.
fn window_size(text: &str) -> Result<(u32, u32), String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{text}` is not WIDTHxHEIGHT (e.g. 1440x900)"))?;
    let side = |t: &str| {
        t.trim()
            .parse::<u32>()
            .ok()
            .filter(|v| (200..=8192).contains(v))
            .ok_or_else(|| format!("`{t}` is not a size from 200 to 8192"))
    };
    Ok((side(w)?, side(h)?))
}

/// A design file, or `default`.
#[derive(Debug, Args)]
pub struct DesignArg {
    /// Design file (.toml), or `default` for the built-in design.
    #[arg(value_name = "DESIGN")]
    pub design: PathBuf,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AxleArg {
    Front,
    Rear,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AxlesArg {
    Front,
    Rear,
    Both,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MotionArg {
    Bump,
    Roll,
    Steer,
    /// Travel × rack: a bump sweep at each rack position (`--rack-from/--rack-to/--rack-step`).
    #[value(name = "bump+steer")]
    BumpSteer,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ReferenceArg {
    /// Travel of the wheel centre (the default, docs/definitions.md).
    WheelCentre,
    /// Travel of the contact patch (the Lotus convention).
    ContactPatch,
}

impl ReferenceArg {
    pub fn reference(self) -> crate::kinematics::TravelReference {
        use crate::kinematics::TravelReference;
        match self {
            ReferenceArg::WheelCentre => TravelReference::WheelCentre,
            ReferenceArg::ContactPatch => TravelReference::ContactPatch,
        }
    }
}

#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub design: DesignArg,
    #[arg(long, value_enum, default_value = "front")]
    pub axle: AxleArg,
    #[arg(long, value_enum, default_value = "bump")]
    pub motion: MotionArg,
    /// Start of the range (mm, or deg for roll). Default: -80 mm, -3 deg, -40 mm.
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub from: Option<f64>,
    /// End of the range (mm, or deg for roll). Default: 80 mm, 3 deg, 40 mm.
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub to: Option<f64>,
    /// Step (mm, or deg for roll), at least 1e-6. Default: 1 mm, 0.1 deg, 1 mm.
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub step: Option<f64>,
    #[arg(long, value_enum, default_value = "wheel-centre")]
    pub travel_reference: ReferenceArg,
    /// The axes of the points' coordinate columns (a first line says which when not iso).
    #[arg(long, value_enum, default_value = "iso")]
    pub convention: ConventionChoice,
    /// `bump+steer`: the rack positions (mm). Default −40 to 40 in 10 mm steps.
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub rack_from: Option<f64>,
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub rack_to: Option<f64>,
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub rack_step: Option<f64>,
    /// A test schedule instead of a range: a CSV of rows paired by index, columns any of
    /// travel_mm, heave_mm, roll_deg, rack_mm, pitch_deg (README "Test schedules").
    #[arg(
        long,
        value_name = "FILE.csv",
        conflicts_with_all = ["motion", "from", "to", "step", "rack_from", "rack_to", "rack_step"]
    )]
    pub schedule: Option<PathBuf>,
    /// Write the CSV here (atomically) instead of to standard output.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct ExportArgs {
    #[command(flatten)]
    pub design: DesignArg,
    #[arg(long, value_enum)]
    pub axle: AxleArg,
    /// The axes to write the coordinates in (the table's first line says which).
    #[arg(long, value_enum, default_value = "iso")]
    pub convention: ConventionChoice,
    /// Write the table here (atomically) instead of to standard output.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

/// The axis convention of a table (`iso`, `lotus`, `adams`, `sae`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ConventionChoice {
    /// ISO 8855: X forward, Y left, Z up (this program's own).
    Iso,
    /// Lotus / VVASE: X rearward, Y right, Z up.
    Lotus,
    /// Adams/Car: X rearward, Y right, Z up.
    Adams,
    /// SAE J670: X forward, Y right, Z down.
    Sae,
}

impl ConventionChoice {
    pub fn convention(self) -> crate::io::convention::Convention {
        use crate::io::convention::Convention;
        match self {
            ConventionChoice::Iso => Convention::Iso,
            ConventionChoice::Lotus => Convention::Lotus,
            ConventionChoice::Adams => Convention::Adams,
            ConventionChoice::Sae => Convention::Sae,
        }
    }
}

#[derive(Debug, Args)]
pub struct SetupArgs {
    #[command(flatten)]
    pub design: DesignArg,
    #[arg(long, value_enum)]
    pub axle: AxleArg,
    /// The static toe to reach (deg, + = toe-in) by the tie-rod length.
    #[arg(long, value_parser = finite, allow_negative_numbers = true, required_unless_present_any = ["camber_deg", "ride_height_mm"], conflicts_with_all = ["camber_deg", "ride_height_mm"])]
    pub toe_deg: Option<f64>,
    /// The static camber to reach (deg, + = top outward) by shims under the upper ball joint.
    #[arg(long, value_parser = finite, allow_negative_numbers = true, conflicts_with = "ride_height_mm")]
    pub camber_deg: Option<f64>,
    /// The ride height to reach (mm, the body above its design position at static load; 0 =
    /// sit at the design position) by the pushrod's length.
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub ride_height_mm: Option<f64>,
    /// The shims' normal, `x,y,z` (vehicle frame, left corner); default `0,1,0` (outboard).
    #[arg(long, value_parser = vector, allow_negative_numbers = true, default_value = "0,1,0")]
    pub shim_normal: [f64; 3],
    /// The new design file.
    #[arg(long, value_name = "NEW.toml")]
    pub out: PathBuf,
}

/// `x,y,z` → three finite numbers.
fn vector(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<f64> = s
        .split(',')
        .map(|p| {
            p.trim()
                .parse::<f64>()
                .map_err(|_| format!("`{p}` is not a number"))
        })
        .collect::<Result<_, _>>()?;
    match parts.as_slice() {
        [x, y, z] if parts.iter().all(|v| v.is_finite()) => Ok([*x, *y, *z]),
        _ => Err(format!("expected three finite numbers x,y,z, got `{s}`")),
    }
}

#[derive(Debug, Args)]
pub struct ReportArgs {
    #[command(flatten)]
    pub design: DesignArg,
    /// A design to compare with (dashed in the plots, Δ in the tables).
    #[arg(long, value_name = "OTHER.toml")]
    pub baseline: Option<PathBuf>,
    #[arg(long, value_name = "report.html")]
    pub out: PathBuf,
}

#[derive(Debug, Args)]
pub struct ImportFormatArgs {
    #[command(subcommand)]
    pub format: ImportFormat,
}

#[derive(Debug, Subcommand)]
pub enum ImportFormat {
    /// A Chrono::Vehicle suspension JSON (DoubleWishbone, MacPhersonStrut, MultiLink) as the
    /// axle of a new design.
    Chrono(ImportChronoArgs),
    /// An Adams/Car subsystem's `[HARDPOINT]` block (or an hpl_ table) as the axle's hardpoints of
    /// `--into`.
    Adams(ImportAdamsArgs),
}

#[derive(Debug, Args)]
pub struct ImportChronoArgs {
    /// The Chrono suspension file (.json).
    #[arg(value_name = "FILE.json")]
    pub file: PathBuf,
    #[arg(long, value_enum)]
    pub axle: AxleArg,
    /// The design to put it in (its vehicle, other axle, wheel, rates kept); default: the
    /// built-in design's vehicle, with this axle only.
    #[arg(long, value_name = "DESIGN")]
    pub into: Option<PathBuf>,
    /// Loaded tyre radius (mm): how high the wheel centre sits; default the design's.
    #[arg(long, value_parser = finite)]
    pub tyre_radius_mm: Option<f64>,
    /// The new design file.
    #[arg(long, value_name = "NEW.toml")]
    pub out: PathBuf,
}

#[derive(Debug, Args)]
pub struct ImportAdamsArgs {
    /// The Adams/Car file (.sub, or a hardpoint table).
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    #[arg(long, value_enum)]
    pub axle: AxleArg,
    /// The design whose axle takes the hardpoints (its topology reads them).
    #[arg(long, value_name = "DESIGN")]
    pub into: PathBuf,
    /// The new design file.
    #[arg(long, value_name = "NEW.toml")]
    pub out: PathBuf,
}

#[derive(Debug, Args)]
pub struct ExportFormatArgs {
    #[command(subcommand)]
    pub format: ExportFormat,
}

#[derive(Debug, Subcommand)]
pub enum ExportFormat {
    /// The axle as a Chrono::Vehicle suspension JSON.
    Chrono(ExportChronoArgs),
    /// The axle's hardpoints as an Adams/Car subsystem's `[UNITS]` and `[HARDPOINT]` blocks.
    Adams(ExportAdamsArgs),
    /// A workbook: hardpoint sheets, every sweep, the summary, ride, handling and K&C.
    Xlsx(ExportXlsxArgs),
}

#[derive(Debug, Args)]
pub struct ExportXlsxArgs {
    #[command(flatten)]
    pub design: DesignArg,
    /// The axes of the hardpoint sheets (each says which in A1).
    #[arg(long, value_enum, default_value = "iso")]
    pub convention: ConventionChoice,
    #[arg(long, value_name = "BOOK.xlsx")]
    pub out: PathBuf,
}

#[derive(Debug, Args)]
pub struct ExportChronoArgs {
    #[command(flatten)]
    pub design: DesignArg,
    #[arg(long, value_enum)]
    pub axle: AxleArg,
    /// A Chrono file of the same template (say the one imported): its other fields and its
    /// frame are kept, so imported points come back exactly.
    #[arg(long, value_name = "FILE.json")]
    pub template: Option<PathBuf>,
    #[arg(long, value_name = "FILE.json")]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct ExportAdamsArgs {
    #[command(flatten)]
    pub design: DesignArg,
    #[arg(long, value_enum)]
    pub axle: AxleArg,
    #[arg(long, value_name = "FILE.sub")]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct ImportArgs {
    #[command(flatten)]
    pub design: DesignArg,
    #[arg(long, value_enum)]
    pub axle: AxleArg,
    /// The hardpoint table to read.
    #[arg(
        long,
        value_name = "FILE.csv",
        required_unless_present = "xlsx",
        conflicts_with = "xlsx"
    )]
    pub csv: Option<PathBuf>,
    /// Or a workbook's hardpoint sheet (as `export xlsx` writes it).
    #[arg(long, value_name = "BOOK.xlsx")]
    pub xlsx: Option<PathBuf>,
    /// The workbook's sheet (default: the axle's own, `front hardpoints` or `rear hardpoints`).
    #[arg(long, value_name = "NAME", requires = "xlsx")]
    pub sheet: Option<String>,
    /// The axes the table is in; default what its `# convention:` line says (ISO without one).
    #[arg(long, value_enum)]
    pub convention: Option<ConventionChoice>,
    /// The new design file (never one of the inputs).
    #[arg(long, value_name = "NEW.toml")]
    pub out: PathBuf,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ViewChoice {
    Front,
    Rear,
    Side,
    Top,
    Iso,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ShowChoice {
    SteerAxis,
    FrontView,
    SideView,
    RollAxis,
    /// With `--rack`: each front wheel's axis to the rear axle's line, the turn centre, the
    /// outer wheel's ideal axis, the steer angles.
    Ackermann,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum WheelsChoice {
    Solid,
    /// See-through: each tyre's and rim's circles.
    Outline,
    /// See-through: tyres and rims drawn translucent.
    Translucent,
    Hidden,
}

#[derive(Debug, Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub design: DesignArg,
    /// The PNG to write.
    #[arg(long, value_name = "FILE.png")]
    pub out: PathBuf,
    /// Image width in pixels (16 to 8192).
    #[arg(long, default_value_t = 1280, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub width: u32,
    /// Image height in pixels (16 to 8192).
    #[arg(long, default_value_t = 800, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub height: u32,
    #[arg(long, value_enum, default_value = "iso")]
    pub view: ViewChoice,
    /// Pose: parallel wheel travel (mm, + bump).
    #[arg(long, value_parser = finite, allow_negative_numbers = true, conflicts_with_all = ["roll", "rack"])]
    pub travel: Option<f64>,
    /// Pose: body roll (deg, + leans right).
    #[arg(long, value_parser = finite, allow_negative_numbers = true, conflicts_with = "rack")]
    pub roll: Option<f64>,
    /// Pose: rack travel (mm, + toward the left); the front axle only.
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub rack: Option<f64>,
    #[arg(long, value_enum, default_value = "both")]
    pub axle: AxlesArg,
    /// Construction geometry to draw (comma-separated).
    #[arg(long, value_enum, value_delimiter = ',')]
    pub show: Vec<ShowChoice>,
    /// How the tyres are drawn [default: outline in the front, rear, side and top views,
    /// solid in iso].
    #[arg(long, value_enum)]
    pub wheels: Option<WheelsChoice>,
    /// Multisampling: 4 (print quality) or 1 (fastest).
    #[arg(long, default_value_t = 4, value_parser = samples)]
    pub samples: u32,
    /// Print each point's name beside it.
    #[arg(long)]
    pub labels: bool,
    /// Print where the time went on standard error.
    #[arg(long)]
    pub timing: bool,
}

#[derive(Debug, Args)]
pub struct RideArgs {
    #[command(flatten)]
    pub design: DesignArg,
    /// Size springs, bars and dampers to this preset (olley_comfort, olley_sport,
    /// formula_student, track); without it the design's own are checked against olley_comfort.
    #[arg(long)]
    pub preset: Option<String>,
    /// JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Args)]
pub struct HandlingArgs {
    #[command(flatten)]
    pub design: DesignArg,
    /// Forward speed (km/h), 1 to 500; default the design's.
    #[arg(long, value_parser = finite)]
    pub speed_kph: Option<f64>,
    /// JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TyreSweepChoice {
    SlipAngle,
    SlipRatio,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TyreSideChoice {
    Left,
    Right,
}

#[derive(Debug, Args)]
pub struct TyreArgs {
    /// A PAC2002 tyre property file.
    #[arg(value_name = "FILE.tir")]
    pub file: PathBuf,
    /// The vertical load (N), above 0 and at most 1e6.
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub fz_n: f64,
    /// The inclination γ (deg, TYDEX: + the wheel's top toward −y of its W axes), within ±30.
    #[arg(long, default_value_t = 0.0, value_parser = finite, allow_negative_numbers = true)]
    pub camber_deg: f64,
    /// The slip angle held while the slip ratio is swept (deg, within ±89).
    #[arg(long, default_value_t = 0.0, value_parser = finite, allow_negative_numbers = true)]
    pub slip_angle_deg: f64,
    /// The slip ratio held while the slip angle is swept (within ±10).
    #[arg(long, default_value_t = 0.0, value_parser = finite, allow_negative_numbers = true)]
    pub slip_ratio: f64,
    /// What is swept.
    #[arg(long, value_enum)]
    pub sweep: TyreSweepChoice,
    /// Start, end and step of the sweep (deg of slip angle, or slip ratio).
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub from: f64,
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub to: f64,
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub step: f64,
    /// The side the tyre is mounted on; default the file's TYRESIDE.
    #[arg(long, value_enum)]
    pub side: Option<TyreSideChoice>,
    /// Write the CSV here (atomically) instead of to standard output.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ManoeuvreArg {
    RampSteer,
    StepSteer,
    Sine,
    SineSweep,
    ConstantRadius,
}

#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub design: DesignArg,
    /// The manoeuvre.
    #[arg(long, value_enum)]
    pub manoeuvre: ManoeuvreArg,
    /// Speed held (km/h, 1 to 300); default the design's `[handling] speed_kph`.
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub speed_kph: Option<f64>,
    /// The design's `[handling]` stiffnesses as linear tyres instead of tyre files.
    #[arg(long)]
    pub linear_tyres: bool,
    /// One PAC2002 property file for all four tyres (overrides the design's `tyre_file`).
    #[arg(long, value_name = "FILE.tir", conflicts_with = "linear_tyres")]
    pub tyres: Option<PathBuf>,
    /// Integration step (ms, 0.05 to 10).
    #[arg(long, default_value_t = 1.0, value_parser = finite, allow_negative_numbers = true)]
    pub dt_ms: f64,
    /// When the steering starts (s); default 4 for the ramp, 1 otherwise.
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub start_s: Option<f64>,
    /// Ramp steer: the steering-wheel rate (deg/s) and when the run ends (s).
    #[arg(long, default_value_t = 10.0, value_parser = finite, allow_negative_numbers = true)]
    pub steer_rate_deg_s: f64,
    #[arg(long, default_value_t = 13.0, value_parser = finite, allow_negative_numbers = true)]
    pub end_s: f64,
    /// Step, sine and sweep: the steering-wheel amplitude (deg, within ±720).
    #[arg(long, default_value_t = 20.0, value_parser = finite, allow_negative_numbers = true)]
    pub steer_deg: f64,
    /// Step steer: how long the step is held (s).
    #[arg(long, default_value_t = 4.0, value_parser = finite, allow_negative_numbers = true)]
    pub hold_s: f64,
    /// Sine: the frequency (Hz) and the number of cycles (at least 3: the fit uses the last
    /// N − 2).
    #[arg(long, default_value_t = 0.5, value_parser = finite, allow_negative_numbers = true)]
    pub frequency_hz: f64,
    #[arg(long, default_value_t = 5.0, value_parser = finite, allow_negative_numbers = true)]
    pub cycles: f64,
    /// Sine sweep: from and to (Hz) over this many seconds.
    #[arg(long, default_value_t = 0.1, value_parser = finite, allow_negative_numbers = true)]
    pub freq_from_hz: f64,
    #[arg(long, default_value_t = 1.5, value_parser = finite, allow_negative_numbers = true)]
    pub freq_to_hz: f64,
    #[arg(long, default_value_t = 30.0, value_parser = finite, allow_negative_numbers = true)]
    pub sweep_s: f64,
    /// Constant radius: the circle's radius (m, + to the left, 5 to 1000), the speed the run
    /// rises to from --speed-kph (km/h) and over how long (s).
    #[arg(long, default_value_t = 40.0, value_parser = finite, allow_negative_numbers = true)]
    pub radius_m: f64,
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub to_speed_kph: Option<f64>,
    #[arg(long, default_value_t = 60.0, value_parser = finite, allow_negative_numbers = true)]
    pub duration_s: f64,
    /// Coast instead of holding the speed with the drive.
    #[arg(long)]
    pub coast: bool,
    /// Write the time history (CSV) here, atomically.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// The CSV's row spacing (ms, a multiple of the step; default 10).
    #[arg(long, default_value_t = 10.0, value_parser = finite, allow_negative_numbers = true)]
    pub out_every_ms: f64,
    /// The figures as JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum KcTestChoice {
    Vertical,
    Roll,
    Lateral,
    Braking,
    Traction,
    Aligning,
}

#[derive(Debug, Args)]
pub struct KcArgs {
    #[command(flatten)]
    pub design: DesignArg,
    #[arg(long, value_enum, default_value = "front")]
    pub axle: AxleArg,
    /// A test, written as CSV; without one, the gradient table.
    #[arg(long, value_enum)]
    pub test: Option<KcTestChoice>,
    /// Start of the load range (mm of pad travel, N, or N·m). Default: −80 mm, −3000 N,
    /// −300 N·m.
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub from: Option<f64>,
    /// End of the load range. Default: 80 mm, 3000 N, 300 N·m.
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub to: Option<f64>,
    /// Load step. Default: a 60th of the default range.
    #[arg(long, value_parser = finite, allow_negative_numbers = true)]
    pub step: Option<f64>,
    /// Write the CSV here (atomically) instead of to standard output.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// The gradients as JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Args)]
pub struct SubframeArgs {
    #[command(flatten)]
    pub design: DesignArg,
    #[arg(long, value_enum, default_value = "front")]
    pub axle: AxleArg,
    /// Also write the condensed matrix as a Nastran DMIG punch (`KAAX`, large field, SI; grid
    /// ids 1, 2, … in the attachments' order, named in its comments).
    #[arg(long, value_name = "FILE.pch")]
    pub dmig: Option<PathBuf>,
    /// JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Args)]
pub struct StudyArgs {
    /// The study file (.toml, README "Studies").
    #[arg(value_name = "STUDY.toml")]
    pub study: PathBuf,
    #[command(subcommand)]
    pub action: StudyAction,
}

#[derive(Debug, Subcommand)]
pub enum StudyAction {
    /// Sample the variables, measure every objective and constraint, fit the sensitivity.
    Doe(DoeArgs),
    /// NSGA-II: the Pareto front of the objectives within the constraints.
    Optimise(StudyOptimiseArgs),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DoeMethodChoice {
    /// Latin hypercube (--samples points).
    Lhs,
    /// Every combination of three levels per variable.
    FullFactorial,
    /// The centre and each variable alone at its bounds.
    OneAtATime,
    /// Face-centred central composite: corners, face centres, centre.
    CentralComposite,
    /// A case study: each variable's `values = [...]`, one run each, the others as designed.
    Cases,
}

#[derive(Debug, Args)]
pub struct DoeArgs {
    #[arg(long, value_enum, default_value = "lhs")]
    pub method: DoeMethodChoice,
    /// Points of a Latin hypercube.
    #[arg(long, default_value_t = 50, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub samples: u32,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Write every sample as CSV here (atomically).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// With `--method cases` and a `[simulation]`: every case's time history in one CSV
    /// (a `case` column, the case's variables, then `simulate`'s columns every 10 ms).
    #[arg(long, value_name = "FILE.csv")]
    pub runs: Option<PathBuf>,
    /// The samples and the sensitivity as JSON instead of the text report.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Args)]
pub struct StudyOptimiseArgs {
    /// Individuals per generation, 4 to 5000 (NSGA-II's sort is quadratic in it).
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u32).range(4..=5000))]
    pub population: u32,
    #[arg(long, default_value_t = 200, value_parser = clap::value_parser!(u32).range(0..=1_000_000))]
    pub generations: u32,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Write the Pareto front as CSV here (atomically); otherwise to standard output.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Write every evaluated individual of every generation as CSV here.
    #[arg(long, value_name = "FILE.csv")]
    pub history: Option<PathBuf>,
    /// Write the design of this Pareto point (the `point` column) to --write.
    #[arg(long, requires = "write")]
    pub pick: Option<usize>,
    #[arg(long, value_name = "NEW.toml", requires = "pick")]
    pub write: Option<PathBuf>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum BenchmarkChoice {
    Zdt1,
    Zdt2,
    Zdt3,
    Dtlz2,
    /// Binh & Korn's constrained problem.
    Bnh,
}

#[derive(Debug, Args)]
pub struct BenchmarkArgs {
    #[arg(long, value_enum)]
    pub benchmark: BenchmarkChoice,
    /// Individuals per generation, 4 to 5000 (NSGA-II's sort is quadratic in it).
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u32).range(4..=5000))]
    pub population: u32,
    #[arg(long, default_value_t = 250, value_parser = clap::value_parser!(u32).range(0..=1_000_000))]
    pub generations: u32,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Write the front (`f1,f2[,f3]`) here (atomically) instead of to standard output.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

/// A finite number (`inf` and `NaN` are refused).
fn finite(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(format!("`{text}` is not a finite number")),
    }
}

fn samples(text: &str) -> Result<u32, String> {
    match text {
        "1" => Ok(1),
        "4" => Ok(4),
        _ => Err(format!("`{text}` is not 1 or 4")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }
}
