//! Compliance: the quasi-static equilibrium of an axle whose joints may be bushings, on a
//! K&C rig (docs/definitions.md "Compliance and K&C"). Pure: no GUI, no files.

mod axle;
pub(crate) mod jet;
mod rig;
pub(crate) mod system;

pub use axle::{KcAxle, KcError, bushing_marks};
pub use rig::{
    AxleCompliance, Gradient, KcFailure, KcFigure, KcSlopes, KcStep, KcSweep, KcTest, KcWheel,
    axle_compliance, gradients, gradients_between, handling_compliance,
};
pub use system::{EquilibriumError, Stiffness};
