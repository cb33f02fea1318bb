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
    /// Draw the suspension to a PNG, offscreen.
    Render(RenderArgs),
    /// Ride and roll: frequencies, roll gradient, load transfer, damping, Olley checks.
    Ride(RideArgs),
    /// Handling response: understeer, yaw and roll gains, frequency response.
    Handling(HandlingArgs),
    /// The K&C rig: one test as CSV, or the compliance gradients (text or JSON).
    Kc(KcArgs),
}

/// A design file, or `default`.
#[derive(Debug, Args)]
pub struct DesignArg {
    /// Design file (.toml), or `default` for the built-in design.
    #[arg(value_name = "DESIGN")]
    pub design: PathBuf,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AxleChoice {
    Front,
    Rear,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AxlesChoice {
    Front,
    Rear,
    Both,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MotionChoice {
    Bump,
    Roll,
    Steer,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ReferenceChoice {
    /// Travel of the wheel centre (the default, CONVENTIONS.md).
    WheelCentre,
    /// Travel of the contact patch (the Lotus convention).
    ContactPatch,
}

#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub design: DesignArg,
    #[arg(long, value_enum, default_value = "front")]
    pub axle: AxleChoice,
    #[arg(long, value_enum, default_value = "bump")]
    pub motion: MotionChoice,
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
    pub travel_reference: ReferenceChoice,
    /// Write the CSV here (atomically) instead of to standard output.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct ExportArgs {
    #[command(flatten)]
    pub design: DesignArg,
    #[arg(long, value_enum)]
    pub axle: AxleChoice,
    /// Write the table here (atomically) instead of to standard output.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct ImportArgs {
    #[command(flatten)]
    pub design: DesignArg,
    #[arg(long, value_enum)]
    pub axle: AxleChoice,
    /// The hardpoint table to read.
    #[arg(long, value_name = "FILE.csv")]
    pub csv: PathBuf,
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
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum WheelsChoice {
    Solid,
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
    pub axle: AxlesChoice,
    /// Construction geometry to draw (comma-separated).
    #[arg(long, value_enum, value_delimiter = ',')]
    pub show: Vec<ShowChoice>,
    #[arg(long, value_enum, default_value = "solid")]
    pub wheels: WheelsChoice,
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
    pub axle: AxleChoice,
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
