//! Hardpoint: suspension kinematics for chassis engineers.
//!
//! Module map (see ARCHITECTURE.md): [`kinematics`] is the pure solver and metrics core;
//! [`io`] reads and writes design files, hardpoint tables and sweep CSVs; [`units`] holds the
//! only unit conversions; [`cli`] runs the command-line subcommands.

// No unwrap or expect in shipped code (HOUSE-STYLE.md); tests may.
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

pub mod analysis;
pub mod app;
pub mod cli;
pub mod compliance;
pub mod design_path;
pub mod gradients;
pub mod handling;
pub mod io;
pub mod kinematics;
pub mod metric;
pub mod render;
pub mod ride;
pub mod study;
pub mod ui;
pub mod units;
