//! What a corner is driven by and what solving it gives: the inputs (wheel travel, rack), the
//! knuckle's pose and its twists per unit input. Left-corner frame, SI.

use super::rigid_motion::{Pose, Twist};

/// Where wheel travel is measured.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TravelReference {
    /// The wheel-centre Z (the default, as docs/definitions.md says).
    #[default]
    WheelCentre,
    /// The contact-patch Z (the Lotus convention).
    ContactPatch,
}

/// The inputs a corner is driven by.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CornerInput {
    /// Wheel travel (m) from the design position, + = bump, at the travel reference.
    pub travel: f64,
    /// Rack travel (m) along the corner frame's +Y.
    pub rack: f64,
}

/// A solved corner: its pose and its twists per unit input, at one input.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CornerState {
    pub input: CornerInput,
    pub pose: Pose,
    /// Knuckle twist per metre of wheel travel (rack held).
    pub per_travel: Twist,
    /// Knuckle twist per metre of rack travel (wheel travel held).
    pub per_rack: Twist,
    /// Newton iterations the step took.
    pub iterations: usize,
    /// The sign of det J at this pose (±1). It flips where the mechanism passes a dead point
    /// (a fold of the solution curve): continuation that sees it flip has jumped to another
    /// assembly branch and reports the lock instead.
    pub orientation: f64,
    /// The input change of the step that reached this state.
    pub last_step: CornerInput,
    /// What Newton added to the first-order prediction on that step (the sum of its updates):
    /// ½ ξ' Δ² to leading order, the second-order term the next prediction reuses.
    pub correction: Twist,
}
