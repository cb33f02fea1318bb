//! Thin entry point: hand the arguments to `hardpoint::cli` and turn the outcome into an exit
//! code (0 done, 1 a sweep stopped short, 2 error).

#![warn(clippy::unwrap_used, clippy::expect_used)]

use std::process::ExitCode;

use hardpoint::cli::{self, Outcome};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match cli::run(&args) {
        Ok(Outcome::Done) => ExitCode::SUCCESS,
        Ok(Outcome::Partial) => ExitCode::from(1),
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::from(2)
        }
    }
}
