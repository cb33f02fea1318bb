//! The full-vehicle simulation (docs/definitions.md "Full-vehicle simulation"): the sprung
//! body, each corner's travel along its own linkage (tabulated from the kinematics core), the
//! wheels' spin, the tyres (PAC2002 or linear, [`crate::tyre`]), springs, dampers, bars and
//! heave springs through the kinematics, steering through the rack, speed held by a drive
//! torque; the manoeuvres of ISO 4138 and ISO 7401 and their figures. Pure: no files, no GUI.

pub mod contact;
pub mod corner_table;
pub mod driver;
pub mod dynamics;
pub mod hermite;
pub mod model;
pub mod playback;
pub mod report;
pub mod response;
pub mod run;

pub use dynamics::{Reading, SpeedControl, State, Steering};
pub use model::{ModelError, ModelOptions, VehicleModel};
pub use report::{SimulationFigure, SimulationReport, SimulationSpec};
pub use run::{Manoeuvre, Run, RunOptions, Sample, StopReason};
