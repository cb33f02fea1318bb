//! Thin entry point. No arguments: the window on the built-in default design; one design file:
//! the window on it; a subcommand: `hardpoint::cli` (exit 0 done, 1 a sweep stopped short,
//! 2 error; a closed standard output ends quietly with 0).

#![warn(clippy::unwrap_used, clippy::expect_used)]

use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser as _;
use hardpoint::app::HardpointApp;
use hardpoint::cli::args::{Cli, Command};
use hardpoint::cli::{self, CliError, Outcome};

fn main() -> ExitCode {
    // Arguments as the OS gives them: a file name need not be UTF-8.
    let parsed = match Cli::try_parse_from(std::env::args_os()) {
        Ok(parsed) => parsed,
        Err(error) => {
            // Help and version go to stdout (exit 0), errors to stderr (exit 2); a closed or
            // full stream is no reason to panic.
            let _ = error.print();
            return ExitCode::from(u8::try_from(error.exit_code()).unwrap_or(2));
        }
    };
    let force = parsed.force;
    match (parsed.command, parsed.window_design) {
        (None, None) => run_app(None),
        (None, Some(file)) if file.extension().is_some_and(|e| e == "toml") => run_app(Some(file)),
        (None, Some(other)) => {
            let _ = writeln!(
                std::io::stderr(),
                "error: `{}` is neither a subcommand nor a .toml design file\n\nFor more information, try '--help'.",
                other.display()
            );
            ExitCode::from(2)
        }
        (Some(Command::BenchDrag(args)), _) => run_drag_bench(&args),
        (Some(command), _) => {
            if matches!(command, Command::Render(_)) {
                quiet_headless_vulkan();
            }
            cli::prepare(force);
            run_command(command)
        }
    }
}

fn run_command(command: Command) -> ExitCode {
    match cli::run(command) {
        Ok(Outcome::Done) | Err(CliError::BrokenPipe) => ExitCode::SUCCESS,
        Ok(Outcome::Partial) => ExitCode::from(1),
        Err(error) => {
            let _ = writeln!(std::io::stderr(), "error: {error}");
            ExitCode::from(2)
        }
    }
}

/// Without a usable `XDG_RUNTIME_DIR` (a headless machine, CI), Mesa's Vulkan device-select
/// layer tries to reach a Wayland display and libwayland prints "XDG_RUNTIME_DIR is invalid"
/// twice, on a render that then succeeds. The layer only orders GPUs for a display, which an
/// offscreen render has none of, so it is switched off there (`NODEVICE_SELECT=1`, the layer's
/// documented switch), unless the user set it either way.
#[allow(unsafe_code)]
fn quiet_headless_vulkan() {
    let runtime_dir_ok =
        std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|dir| std::path::Path::new(&dir).is_dir());
    if !runtime_dir_ok && std::env::var_os("NODEVICE_SELECT").is_none() {
        // SAFETY: called from `main` before any thread is started (nothing has created a
        // wgpu instance, a window or a thread pool yet), so no other thread reads the
        // environment concurrently.
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
}

fn run_app(file: Option<PathBuf>) -> ExitCode {
    open_window([1440.0, 900.0], true, move |cc| HardpointApp::new(cc, file))
}

/// `bench-drag`: the window, a scripted drag, the frame times on standard output.
fn run_drag_bench(args: &hardpoint::cli::args::BenchDragArgs) -> ExitCode {
    let fail = |message: String| {
        let _ = writeln!(std::io::stderr(), "error: {message}");
        ExitCode::from(2)
    };
    let design = match cli::load(&args.design.design) {
        Ok((design, _)) => design,
        Err(error) => return fail(error.to_string()),
    };
    let Some(point) = hardpoint::kinematics::PointId::from_name(&args.point) else {
        return fail(format!("`{}` is not a hardpoint name", args.point));
    };
    let has_point = design
        .front
        .as_ref()
        .is_some_and(|axle| axle.hardpoints.get(point).is_some());
    if !has_point {
        return fail(format!("the design's front axle has no `{}`", args.point));
    }
    let (width, height) = args.size;
    let frames = args.frames as usize;
    open_window([width as f32, height as f32], false, move |cc| {
        HardpointApp::for_drag_bench(cc, design, point, frames)
    })
}

/// Opens the window on the app `app` builds; `persist`: whether its size and place are kept.
fn open_window(
    size: [f32; 2],
    persist: bool,
    app: impl FnOnce(&eframe::CreationContext<'_>) -> HardpointApp + 'static,
) -> ExitCode {
    let options = eframe::NativeOptions {
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("Hardpoint")
            .with_inner_size(size)
            .with_drag_and_drop(true),
        renderer: eframe::Renderer::Wgpu,
        persist_window: persist,
        ..eframe::NativeOptions::default()
    };
    let result = eframe::run_native(
        "Hardpoint",
        options,
        Box::new(move |cc| Ok(Box::new(app(cc)))),
    );
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            let _ = writeln!(
                std::io::stderr(),
                "error: the window could not be opened: {error}"
            );
            ExitCode::from(2)
        }
    }
}
