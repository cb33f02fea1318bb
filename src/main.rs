//! Thin entry point. No arguments: the window on the built-in default design; one design file:
//! the window on it; a subcommand: `hardpoint::cli` (exit 0 done, 1 a sweep stopped short,
//! 2 error).

#![warn(clippy::unwrap_used, clippy::expect_used)]

use std::path::PathBuf;
use std::process::ExitCode;

use hardpoint::app::HardpointApp;
use hardpoint::cli::{self, Outcome};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.as_slice() {
        [] => run_app(None),
        [file] if file.ends_with(".toml") => run_app(Some(PathBuf::from(file))),
        _ => match cli::run(&args) {
            Ok(Outcome::Done) => ExitCode::SUCCESS,
            Ok(Outcome::Partial) => ExitCode::from(1),
            Err(error) => {
                eprintln!("error: {error}");
                ExitCode::from(2)
            }
        },
    }
}

fn run_app(file: Option<PathBuf>) -> ExitCode {
    let options = eframe::NativeOptions {
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("Hardpoint")
            .with_inner_size([1440.0, 900.0])
            .with_drag_and_drop(true),
        renderer: eframe::Renderer::Wgpu,
        ..eframe::NativeOptions::default()
    };
    let result = eframe::run_native(
        "Hardpoint",
        options,
        Box::new(move |cc| Ok(Box::new(HardpointApp::new(cc, file)))),
    );
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: the window could not be opened: {error}");
            ExitCode::from(2)
        }
    }
}
