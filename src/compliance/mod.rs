//! Compliance: the quasi-static equilibrium of an axle whose joints may be bushings, on a
//! K&C rig (CONVENTIONS.md "Compliance and K&C"). Pure: no GUI, no files.

pub(crate) mod jet;
pub(crate) mod system;

pub use system::{EquilibriumError, Stiffness};
