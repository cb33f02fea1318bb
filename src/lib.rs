//! Hardpoint: suspension kinematics for chassis engineers.
//!
//! Module map (see ARCHITECTURE.md): [`kinematics`] is the pure solver and metrics core;
//! [`io`] reads and writes design files, hardpoint tables and sweep CSVs; [`units`] holds the
//! only unit conversions; [`cli`] runs the command-line subcommands.

pub mod cli;
pub mod io;
pub mod kinematics;
pub mod units;
