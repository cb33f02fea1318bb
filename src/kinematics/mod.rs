//! The kinematics core: pure geometry and numerics, no GUI, no files, no serialisation.
//!
//! # Frame, units and signs
//!
//! ISO 8855 vehicle frame: X forward, Y left, Z up, right-handed; origin on the ground at the
//! static design position, on the centreline, at the front axle (the rear axle sits at
//! X = −wheelbase). Everything here is SI (m, rad) in `f64`. Hardpoints are those of the LEFT
//! corner; the right corner is the mirror image (Y → −Y) unless the design overrides a point,
//! and is solved mirrored back into the left frame, so each wheel's signed metrics read alike.
//! Travel is + in bump, roll is + when the body leans right, rack travel is + toward +Y, a steer
//! angle is + when the front of the wheel turns left. `shared/docs/definitions.md` defines every
//! metric and sign; [`corner_metrics`] and [`axle`] implement them.
//!
//! # How a corner is solved
//!
//! The knuckle is one rigid body with six degrees of freedom, held by five kinematic
//! constraints ([`corner`]: ball-jointed rods, the MacPherson strut axis) and driven by one
//! (wheel travel). [`solver`] runs Newton's method with the analytic Jacobian, warm-started by
//! a first-order predictor; the same Jacobian gives the knuckle's twist per unit travel and per
//! unit rack, from which [`corner_metrics`] computes every rate exactly. [`sweep`] walks an axle
//! through a motion.

pub mod actuation;
pub mod axle;
pub mod constraint;
pub mod corner;
pub mod corner_levers;
pub mod corner_metrics;
pub mod corner_state;
pub mod design;
pub mod links;
pub mod points;
pub mod posed_corner;
pub mod rigid_motion;
pub mod setup;
pub mod solver;
pub mod sweep;
pub mod undefined;

pub use axle::{AxleError, AxleMetrics, AxleModel, AxleState, AxleStepMetrics, Side};
pub use constraint::Constraint;
pub use corner::{CornerModel, DEFAULT_TYRE_WIDTH, ModelError};
pub use corner_metrics::CornerMetrics;
pub use corner_state::{CornerInput, CornerState, TravelReference};
pub use design::{
    ACTUATION_POINTS, ActuationSetup, ArbSpec, AxleDesign, AxlePosition, BarKind, BarLinkage,
    BarSpec, Brakes, BushingForm, BushingRate, BushingSpec, ComplianceSetup, CondensedSpec,
    DamperSpec, Design, Drive, ElasticSetup, FrameSpec, HandlingSetup, Hardpoints, LowerMount,
    MassProperties, MemberEnd, MemberSpec, PitchSpec, STEEL, Section, SetupAdjustments, SpringSpec,
    SubframeElastic, SubframeSpec, Topology, TyreSize, Vehicle, WheelSetup, sprung_wheel_load,
    static_tyre_load,
};
pub use points::{Mounting, Part, PointId};
pub use posed_corner::{LinkKind, PosedCorner, PosedLever, PosedPoint};
pub use rigid_motion::{Pose, Twist};
pub use solver::{SolveError, SolveOptions};
pub use sweep::{
    AxleInputs, Motion, PoseError, RangeError, Schedule, ScheduleFailure, Sweep, SweepError,
    SweepFailure, SweepRange, SweepSpec, SweepStep,
};
pub use undefined::{Metric, Undefined};
