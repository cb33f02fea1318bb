//! Compliance: the quasi-static equilibrium of an axle whose joints may be bushings, on a
//! K&C rig (docs/definitions.md "Compliance and K&C"). Pure: no GUI, no files.

pub mod frame;
pub(crate) mod jet;
pub mod modes;
mod rig;
mod rig_axle;
pub(crate) mod system;

pub use rig::{
    AxleCompliance, KcFailure, KcFigure, KcGradient, KcReading, KcSlopes, KcStep, KcSweep, KcTest,
    KcWheel, axle_compliance, gradients, gradients_between, handling_compliance, kc_slopes,
};
pub use rig_axle::{KcAxle, KcError, bushing_marks};
pub use system::{EquilibriumError, Stiffness};
