//! Sweeps: an axle driven through a range of one input (parallel bump, roll, rack) by
//! continuation from the design position, each step warm-started from the last.
//!
//! A sweep always starts at the design position (input 0) and walks outward in both
//! directions, so every curve passes through the design exactly. When a step cannot be solved
//! the step is halved until the travel where the mechanism locks is found; the sweep keeps the
//! valid part on that side and records a [`SweepFailure`].

use super::axle::{AxleModel, AxleState, AxleStepMetrics, Side};
use super::corner::CornerModel;
use super::corner_state::{CornerInput, CornerState, TravelReference};
use super::design::{ArbSpec, BarLinkage};
use super::solver::{SolveError, SolveOptions};
use crate::units::{m_to_mm, rad_to_deg};

/// What moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Motion {
    /// Parallel travel: both wheels by the input (m), + = bump.
    Bump,
    /// Opposite travel: body roll φ (rad) about +X, + = body leans right:
    /// z_L = −(t/2) tan φ, z_R = +(t/2) tan φ, t = static track (docs/definitions.md "Motions").
    Roll,
    /// Rack travel (m) along the vehicle's +Y, wheels at design height.
    Steer,
}

impl Motion {
    /// Every motion.
    pub const ALL: [Motion; 3] = [Motion::Bump, Motion::Roll, Motion::Steer];

    /// Its name in files and on the command line: `bump`, `roll`, `steer`.
    pub fn name(self) -> &'static str {
        match self {
            Motion::Bump => "bump",
            Motion::Roll => "roll",
            Motion::Steer => "steer",
        }
    }

    /// The motion called `name`.
    pub fn from_name(name: &str) -> Option<Motion> {
        Motion::ALL.into_iter().find(|m| m.name() == name)
    }

    /// The CSV name of the input column.
    /// The input as plots name it: `wheel travel`, `body roll`, `rack travel`.
    pub fn input_label(self) -> &'static str {
        match self {
            Motion::Bump => "wheel travel",
            Motion::Roll => "body roll",
            Motion::Steer => "rack travel",
        }
    }

    pub(crate) fn input_column(self) -> &'static str {
        match self {
            Motion::Bump => "travel_mm",
            Motion::Roll => "roll_deg",
            Motion::Steer => "rack_mm",
        }
    }

    /// The unit of the input column (mm of travel or rack, degrees of roll).
    pub(crate) fn input_unit(self) -> crate::units::Unit {
        match self {
            Motion::Roll => crate::units::Unit::Deg,
            Motion::Bump | Motion::Steer => crate::units::Unit::Mm,
        }
    }

    /// An input value in its edge unit, for messages.
    pub(crate) fn describe_input(self, value: f64) -> String {
        match self {
            Motion::Bump => format!("travel {:.3} mm", m_to_mm(value)),
            Motion::Roll => format!("roll {:.4} deg", rad_to_deg(value)),
            Motion::Steer => format!("rack {:.3} mm", m_to_mm(value)),
        }
    }

    /// A lock position in its edge unit, to the precision continuation locates it
    /// ([`SolveOptions::lock_tolerance`], 1e-7 m or rad).
    pub(crate) fn describe_lock(self, value: f64) -> String {
        match self {
            Motion::Bump => format!("travel {:.4} mm", m_to_mm(value)),
            Motion::Roll => format!("roll {:.5} deg", rad_to_deg(value)),
            Motion::Steer => format!("rack {:.4} mm", m_to_mm(value)),
        }
    }

    /// The axle's inputs at sweep input `value` on top of `base` (parallel travel and rack):
    /// the corners' inputs are then [`AxleInputs`]'s, z = travel ∓ (t/2) tan φ.
    fn axle_inputs(self, value: f64, base: CornerInput) -> AxleInputs {
        let (travel, roll, rack) = match self {
            Motion::Bump => (base.travel + value, 0.0, base.rack),
            Motion::Roll => (base.travel, value, base.rack),
            Motion::Steer => (base.travel, 0.0, base.rack + value),
        };
        AxleInputs { travel, roll, rack }
    }

    /// The direction its input moves the axle's inputs in (per unit of sweep input).
    fn direction(self) -> AxleInputs {
        self.axle_inputs(1.0, CornerInput::default())
    }
}

/// The two corners' inputs, each in its own left frame: the right corner is solved mirrored, so
/// rack travel toward +Y is −Y in its frame.
fn mirrored_pair(travel_left: f64, travel_right: f64, rack: f64) -> (CornerInput, CornerInput) {
    (
        CornerInput {
            travel: travel_left,
            rack,
        },
        CornerInput {
            travel: travel_right,
            rack: -rack,
        },
    )
}

/// The axle's three inputs at once (SI): parallel travel (m, + = bump), body roll (rad, + =
/// leans right) and rack travel (m, + = toward +Y), as docs/definitions.md "Motions" defines each.
/// The corners' travels are `travel ∓ (t/2) tan roll` (left, right), as [`Motion::Roll`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AxleInputs {
    pub travel: f64,
    pub roll: f64,
    pub rack: f64,
}

impl AxleInputs {
    /// Each corner's input, in its own left frame.
    fn corner_inputs(self, track: f64) -> (CornerInput, CornerInput) {
        let z = 0.5 * track * self.roll.tan();
        mirrored_pair(self.travel - z, self.travel + z, self.rack)
    }

    /// d(corner input)/du of each corner where the inputs move along `direction` per unit of
    /// u: the chain rule through z = travel ∓ (t/2) tan φ, dz/du = d_travel ∓ (t/2) d_φ / cos²φ.
    fn corner_rates(self, direction: AxleInputs, track: f64) -> (CornerInput, CornerInput) {
        let dz = 0.5 * track * direction.roll / self.roll.cos().powi(2);
        mirrored_pair(direction.travel - dz, direction.travel + dz, direction.rack)
    }

    /// `to − self`, per input.
    fn towards(self, to: AxleInputs) -> AxleInputs {
        AxleInputs {
            travel: to.travel - self.travel,
            roll: to.roll - self.roll,
            rack: to.rack - self.rack,
        }
    }

    /// The inputs a fraction `u` of the way from `self` to `to`.
    fn lerp(self, to: AxleInputs, u: f64) -> AxleInputs {
        AxleInputs {
            travel: self.travel + u * (to.travel - self.travel),
            roll: self.roll + u * (to.roll - self.roll),
            rack: self.rack + u * (to.rack - self.rack),
        }
    }

    /// The inputs in their edge units, for messages: `travel 10.000 mm, roll 1.5000 deg, …`.
    pub fn describe(self) -> String {
        format!(
            "travel {:.3} mm, roll {:.4} deg, rack {:.3} mm",
            m_to_mm(self.travel),
            rad_to_deg(self.roll),
            m_to_mm(self.rack)
        )
    }
}

/// The way continuation is driven: one motion's input on top of a base, or the straight line
/// between two sets of axle inputs, parameter u from 0 to 1 (a schedule's segment).
#[derive(Clone, Copy, Debug)]
enum Path {
    Motion { motion: Motion, base: CornerInput },
    Segment { from: AxleInputs, to: AxleInputs },
}

impl Path {
    /// The axle's inputs at path parameter `at`, and the direction they move in there.
    fn at(self, at: f64) -> (AxleInputs, AxleInputs) {
        match self {
            Path::Motion { motion, base } => (motion.axle_inputs(at, base), motion.direction()),
            Path::Segment { from, to } => (from.lerp(to, at), from.towards(to)),
        }
    }

    /// Each corner's input at path parameter `at`.
    fn corner_inputs(self, at: f64, track: f64) -> (CornerInput, CornerInput) {
        self.at(at).0.corner_inputs(track)
    }

    /// d(corner input)/d(path parameter) at `at`.
    fn corner_input_rates(self, at: f64, track: f64) -> (CornerInput, CornerInput) {
        let (inputs, direction) = self.at(at);
        inputs.corner_rates(direction, track)
    }
}

/// Inputs from `from` to `to` in steps of `step` (SI: m, or rad for roll).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepRange {
    pub from: f64,
    pub to: f64,
    pub step: f64,
}

/// A range that cannot be swept.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RangeError {
    /// The step (SI) is not finite or below [`SweepRange::MIN_STEP`].
    #[error("sweep step must be at least 1e-6 mm (or 5.7e-8 deg of roll)")]
    Step(f64),
    /// `from` > `to`, or either is not finite.
    #[error("sweep range must run from a lower to a higher finite value")]
    Order { from: f64, to: f64 },
    #[error("sweep range has {0} steps; at most 100000 are allowed")]
    TooMany(f64),
    /// A travel × rack grid of more rows than a sweep may have.
    #[error("the travel × rack grid has {travels} × {racks} = {} rows; at most {} are allowed (coarsen --step or --rack-step)", travels * racks, SweepRange::MAX_ROWS)]
    GridTooLarge { travels: usize, racks: usize },
}

impl SweepRange {
    /// The smallest step accepted, in SI (1e-9 m = 1e-6 mm, or 1e-9 rad): below it the CSV's
    /// nine-decimal input column could not tell the rows apart.
    pub const MIN_STEP: f64 = 1e-9;

    /// The most rows one sweep, grid or schedule gives (the CSV of a grid this size is about
    /// 100 MB).
    pub const MAX_ROWS: usize = 100_001;

    /// The input values: `from + k·step` up to `to`, with `to` itself appended when the step
    /// does not divide the range, and the design position (0) inserted where the range holds
    /// it and the grid misses it, so every sweep has the design row exactly.
    ///
    /// # Errors
    /// A step that is not positive or is below [`SweepRange::MIN_STEP`], a reversed range, or
    /// more than 100 000 steps.
    pub(crate) fn values(&self) -> Result<Vec<f64>, RangeError> {
        if !(self.step.is_finite() && self.step >= Self::MIN_STEP) {
            return Err(RangeError::Step(self.step));
        }
        if !(self.from.is_finite() && self.to.is_finite() && self.from <= self.to) {
            return Err(RangeError::Order {
                from: self.from,
                to: self.to,
            });
        }
        let intervals = (self.to - self.from) / self.step;
        if intervals > 100_000.0 {
            return Err(RangeError::TooMany(intervals));
        }
        let whole = (intervals + 1e-9).floor() as usize;
        let mut values: Vec<f64> = (0..=whole)
            .map(|k| self.from + k as f64 * self.step)
            .collect();
        // Rounding is judged against the finer of the step and the range: a step far larger
        // than the range (1e11 mm over ±80 mm) must neither drop the end nor snap it to zero.
        let rounding = 1e-9 * self.step.min(self.to - self.from);
        if self.to - values[whole] > rounding {
            values.push(self.to);
        }
        if self.from <= 0.0 && self.to >= 0.0 {
            let at = values.partition_point(|v| *v < 0.0);
            // A grid value within rounding of zero is the design position itself.
            match values.get_mut(at) {
                Some(v) if v.abs() <= rounding => *v = 0.0,
                _ => match at.checked_sub(1).and_then(|i| values.get_mut(i)) {
                    Some(v) if v.abs() <= rounding => *v = 0.0,
                    _ => values.insert(at, 0.0),
                },
            }
        }
        Ok(values)
    }
}

/// One solved step of a sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepStep {
    pub input: f64,
    pub state: AxleState,
    pub metrics: AxleStepMetrics,
}

/// Where a sweep stopped on one side of the design position.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "{side} corner: {error}; the mechanism locks at {} (requested {})",
    motion.describe_lock(*last_valid),
    motion.describe_input(*requested)
)]
pub struct SweepFailure {
    pub motion: Motion,
    #[source]
    pub error: SolveError,
    /// The corner that locked.
    pub side: Side,
    /// The furthest input solved.
    pub last_valid: f64,
    /// The nearest input beyond it that could not be solved (within the lock tolerance).
    pub failed_at: f64,
    /// The grid input the sweep was trying to reach.
    pub requested: f64,
}

/// A solved sweep: the steps that could be solved, in increasing input order, and where it
/// stopped (at most one failure on each side of the design position).
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    pub motion: Motion,
    pub steps: Vec<SweepStep>,
    /// The index in `steps` of the design position (input exactly 0); `None` only when the
    /// range does not hold 0 or the design position is cut off by a lock on a side.
    pub(crate) design_index: Option<usize>,
    pub failures: Vec<SweepFailure>,
}

impl Sweep {
    /// The design-position step (input exactly 0), where the range holds it.
    pub fn design_step(&self) -> Option<&SweepStep> {
        self.design_index.and_then(|i| self.steps.get(i))
    }
}

/// A schedule's result: its rows solved in order, each reached from the one before along the
/// straight line between their inputs (the first from the design position), as a rig runs a
/// test schedule. `steps[i].input` is the row's index `i`; the rows after a lock are not run.
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    /// The inputs of each solved row.
    pub inputs: Vec<AxleInputs>,
    pub steps: Vec<SweepStep>,
    pub failure: Option<ScheduleFailure>,
}

/// Where a schedule stopped: on the way to `row` (1-based), a `fraction` of the way from the
/// row before (or the design position), with the inputs there.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "schedule row {row}: {side} corner: {error}; the mechanism locks at {} on the way to {}",
    locked_at.describe(),
    requested.describe()
)]
pub struct ScheduleFailure {
    pub row: usize,
    #[source]
    pub error: SolveError,
    pub side: Side,
    /// The furthest inputs solved.
    pub locked_at: AxleInputs,
    /// The row's inputs.
    pub requested: AxleInputs,
}

/// Settings of one sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepSpec {
    pub motion: Motion,
    pub range: SweepRange,
    pub reference: TravelReference,
}

/// Why the sweep could not start at all.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SweepError {
    #[error(transparent)]
    Range(#[from] RangeError),
    /// A schedule row (1-based) with an input that is not finite.
    #[error("schedule row {row}: every input must be finite")]
    NotFinite { row: usize },
    #[error("design position of the {side} corner: {error}")]
    Design {
        side: &'static str,
        #[source]
        error: SolveError,
    },
}

/// Why a continuation step was not accepted.
enum Rejection {
    /// Newton failed (or the pose is singular).
    Solver(SolveError),
    /// The step left its branch: det J changed sign, or Newton needed too many iterations or
    /// too large a correction (the signs of a dead point near or passed).
    Fold,
}

/// Where continuation stopped: the last input solved, the first that could not be, and why.
struct Stuck {
    last_valid: f64,
    failed_at: f64,
    side: Side,
    error: SolveError,
}

/// Why the axle cannot be posed at an input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PoseError {
    #[error(transparent)]
    Sweep(#[from] SweepError),
    #[error(transparent)]
    Locked(Box<SweepFailure>),
}

/// A solver for one axle with a fixed travel reference: the design state, the design metrics,
/// and continuation from any solved state.
struct Walker<'a> {
    axle: &'a AxleModel,
    reference: TravelReference,
    options: &'a SolveOptions,
    z0: (f64, f64),
    track: f64,
    design_metrics: AxleStepMetrics,
}

impl<'a> Walker<'a> {
    fn new(
        axle: &'a AxleModel,
        reference: TravelReference,
        options: &'a SolveOptions,
    ) -> Result<(Walker<'a>, AxleState), SweepError> {
        let design = |side: &'static str, corner: &super::corner::CornerModel| {
            corner
                .solve_design(reference, options)
                .map_err(|error| SweepError::Design { side, error })
        };
        let state = AxleState {
            left: design("left", &axle.left)?,
            right: design("right", &axle.right)?,
        };
        let design_metrics = axle.metrics(&state, None, options);
        let walker = Walker {
            axle,
            reference,
            options,
            z0: (
                axle.left.design_reference_height(reference),
                axle.right.design_reference_height(reference),
            ),
            track: axle.static_track(),
            design_metrics,
        };
        Ok((walker, state))
    }

    fn solve(
        &self,
        from: &AxleState,
        inputs: (CornerInput, CornerInput),
    ) -> Result<AxleState, (Side, SolveError)> {
        let corner = |side, model: &super::corner::CornerModel, from: &CornerState, input, z0| {
            model
                .solve_from(from, input, self.reference, z0, self.options)
                .map_err(|e| (side, e))
        };
        let left = corner(Side::Left, &self.axle.left, &from.left, inputs.0, self.z0.0)?;
        // A symmetric axle with equal inputs on both sides (parallel bump): the right corner is
        // the same problem from the same start, so its answer is the left's, bit for bit.
        let right = if self.axle.symmetric && inputs.0 == inputs.1 && from.left == from.right {
            left
        } else {
            corner(
                Side::Right,
                &self.axle.right,
                &from.right,
                inputs.1,
                self.z0.1,
            )?
        };
        Ok(AxleState { left, right })
    }

    /// The largest sweep-input step from `state` (at sweep input `at`) whose predicted motion
    /// stays within [`SolveOptions::max_step_translation`] at either wheel centre and
    /// [`SolveOptions::max_step_rotation`] of either knuckle.
    ///
    /// ```text
    /// ξ = ξ_z dz/du + ξ_s ds/du          (per corner, u = the sweep input)
    /// h = min(max_translation / |v_ξ(wc)|, max_rotation / |ω_ξ|)
    /// ```
    fn step_limit(&self, path: Path, state: &AxleState, at: f64) -> f64 {
        let (rate_left, rate_right) = path.corner_input_rates(at, self.track);
        let limit = |model: &CornerModel, corner: &CornerState, rate: CornerInput| {
            let twist = corner
                .per_travel
                .scaled(rate.travel)
                .plus(&corner.per_rack.scaled(rate.rack));
            let moved = twist.velocity_of(corner.pose.point(model.wheel_center));
            let by_translation = self.options.max_step_translation / moved.length();
            let by_rotation = self.options.max_step_rotation / twist.omega.length();
            by_translation.min(by_rotation)
        };
        limit(&self.axle.left, &state.left, rate_left).min(limit(
            &self.axle.right,
            &state.right,
            rate_right,
        ))
    }

    /// One continuation step of both corners from `from` to sweep input `target`, accepted only
    /// when it stays on the branch it started on: Newton converged within
    /// [`SolveOptions::max_step_iterations`], det J kept its sign (no dead point passed), and
    /// the correction stayed below [`SolveOptions::max_correction_ratio`] of the prediction.
    fn step(
        &self,
        path: Path,
        from: &AxleState,
        target: f64,
    ) -> Result<AxleState, (Side, Rejection)> {
        let inputs = path.corner_inputs(target, self.track);
        let next = self
            .solve(from, inputs)
            .map_err(|(side, e)| (side, Rejection::Solver(e)))?;
        for (side, model, before, after) in [
            (Side::Left, &self.axle.left, &from.left, &next.left),
            (Side::Right, &self.axle.right, &from.right, &next.right),
        ] {
            if after.orientation != before.orientation {
                return Err((side, Rejection::Fold));
            }
            let wc = before.pose.point(model.wheel_center);
            let step = after.last_step;
            let predicted = before
                .per_travel
                .scaled(step.travel)
                .plus(&before.per_rack.scaled(step.rack));
            let ratio = self.options.max_correction_ratio;
            let jumped = after.correction.velocity_of(wc).length()
                > ratio * predicted.velocity_of(wc).length() + 1e-9
                || after.correction.omega.length() > ratio * predicted.omega.length() + 1e-9;
            if after.iterations > self.options.max_step_iterations || jumped {
                // Near a dead point the tangent blows up: treat it as one.
                return Err((side, Rejection::Fold));
            }
        }
        Ok(next)
    }

    /// Moves from `from` (at sweep input `at`) to `target` by adaptive continuation: sub-steps
    /// no longer than [`Walker::step_limit`], each checked by [`Walker::step`]; a rejected step
    /// is halved (and the next ones may grow again), and a step that still fails when shorter
    /// than [`SolveOptions::lock_tolerance`] is where the mechanism locks. So the result does
    /// not depend on how far apart the requested inputs are.
    fn advance(
        &self,
        path: Path,
        from: &AxleState,
        at: f64,
        target: f64,
    ) -> Result<AxleState, Stuck> {
        // A sub-step can be no shorter than the tolerance, so this bounds the work of any call.
        const MAX_SUB_STEPS: usize = 200_000;
        let mut state = *from;
        let mut at = at;
        let mut cap = f64::INFINITY;
        for _ in 0..MAX_SUB_STEPS {
            let remaining = target - at;
            if remaining == 0.0 {
                return Ok(state);
            }
            let length = remaining
                .abs()
                .min(self.step_limit(path, &state, at))
                .min(cap);
            let next = if length >= remaining.abs() {
                target
            } else {
                at + length.copysign(remaining)
            };
            match self.step(path, &state, next) {
                Ok(solved) => {
                    state = solved;
                    at = next;
                    cap *= 2.0;
                }
                Err((side, rejection)) if length <= self.options.lock_tolerance => {
                    // Newton failing on a step this short is the dead point itself; the
                    // constraint to blame is read off the last pose solved.
                    let error = match rejection {
                        Rejection::Solver(SolveError::NoConvergence { constraint, .. }) => {
                            SolveError::Fold { constraint }
                        }
                        Rejection::Solver(other) => other,
                        Rejection::Fold => {
                            let (model, corner, z0) = match side {
                                Side::Left => (&self.axle.left, &state.left, self.z0.0),
                                Side::Right => (&self.axle.right, &state.right, self.z0.1),
                            };
                            SolveError::Fold {
                                constraint: model.locking_constraint(corner, self.reference, z0),
                            }
                        }
                    };
                    return Err(Stuck {
                        last_valid: at,
                        failed_at: next,
                        side,
                        error,
                    });
                }
                Err(_) => cap = 0.5 * length,
            }
        }
        Err(Stuck {
            last_valid: at,
            failed_at: target,
            side: Side::Left,
            error: SolveError::NoProgress {
                steps: MAX_SUB_STEPS,
            },
        })
    }

    /// Walks from `start` (input 0) through `values` (ascending), outward on each side.
    fn walk(&self, motion: Motion, base: CornerInput, start: &AxleState, values: &[f64]) -> Sweep {
        // The negative side is walked first, outward from the design, and reversed in place;
        // the positive side follows in the same vector (no copy of either half).
        let mut steps = Vec::with_capacity(values.len());
        let split = values.partition_point(|v| *v < 0.0);
        let (negative, positive) = values.split_at(split);
        let mut failures = Vec::new();
        failures.extend(self.walk_side(motion, base, start, negative.iter().rev(), &mut steps));
        steps.reverse();
        failures.extend(self.walk_side(motion, base, start, positive.iter(), &mut steps));
        let design_index = steps.iter().position(|s| s.input == 0.0);
        Sweep {
            motion,
            steps,
            design_index,
            failures,
        }
    }

    /// Walks from `start` through `values` in order, appending each solved step to `steps`;
    /// stops at the first lock and returns it.
    fn walk_side<'v>(
        &self,
        motion: Motion,
        base: CornerInput,
        start: &AxleState,
        values: impl Iterator<Item = &'v f64>,
        steps: &mut Vec<SweepStep>,
    ) -> Option<SweepFailure> {
        let mut state = *start;
        let mut at = 0.0;
        for &value in values {
            match self.advance(Path::Motion { motion, base }, &state, at, value) {
                Ok(next) => {
                    state = next;
                    at = value;
                    let metrics =
                        self.axle
                            .metrics(&state, Some(&self.design_metrics), self.options);
                    steps.push(SweepStep {
                        input: value,
                        state,
                        metrics,
                    });
                }
                Err(Stuck {
                    last_valid,
                    failed_at,
                    side,
                    error,
                }) => {
                    return Some(SweepFailure {
                        motion,
                        error,
                        side,
                        last_valid,
                        failed_at,
                        requested: value,
                    });
                }
            }
        }
        None
    }
}

impl AxleModel {
    /// The design-position step (a bump sweep of no travel) with travel measured at
    /// `reference`; `None` where the design position does not solve.
    pub fn design_step(&self, reference: TravelReference) -> Option<SweepStep> {
        let spec = SweepSpec {
            motion: Motion::Bump,
            range: SweepRange {
                from: 0.0,
                to: 0.0,
                step: 1e-3,
            },
            reference,
        };
        self.sweep(&spec, &SolveOptions::default())
            .ok()
            .and_then(|s| s.design_step().copied())
    }

    /// The bar's lever and motion ratio as given, or as its points give them at the design
    /// position ([`crate::kinematics::corner_metrics::bar_linkage`]); `None` where neither.
    pub fn bar_linkage(&self, arb: &ArbSpec) -> Option<BarLinkage> {
        match arb.linkage {
            Some(given) => Some(given),
            None => {
                let step = self.design_step(TravelReference::WheelCentre)?;
                super::corner_metrics::bar_linkage(arb, self.left(), &step.metrics.left).ok()
            }
        }
    }

    /// Sweeps the axle through `spec`.
    ///
    /// # Errors
    /// [`SweepError`] when the range is invalid or the design position itself is singular.
    /// Failures part-way are not errors: they are in [`Sweep::failures`].
    pub fn sweep(&self, spec: &SweepSpec, options: &SolveOptions) -> Result<Sweep, SweepError> {
        let values = spec.range.values()?;
        let (walker, design) = Walker::new(self, spec.reference, options)?;
        Ok(walker.walk(spec.motion, CornerInput::default(), &design, &values))
    }

    /// The axle at one input (the 3D view's pose), reached from the design position by the
    /// same adaptive continuation as a sweep, so it is the pose a sweep through `value` shows.
    ///
    /// # Errors
    /// [`PoseError::Sweep`] when the design position is singular, [`PoseError::Locked`] when
    /// the mechanism locks on the way.
    pub(crate) fn solve_at(
        &self,
        motion: Motion,
        value: f64,
        reference: TravelReference,
        options: &SolveOptions,
    ) -> Result<SweepStep, PoseError> {
        if !value.is_finite() {
            return Err(PoseError::Sweep(SweepError::Range(RangeError::Order {
                from: value,
                to: value,
            })));
        }
        // Continuation from the design (never a direct jump): the walk sub-steps as it must.
        let values = if value < 0.0 {
            vec![value, 0.0]
        } else if value > 0.0 {
            vec![0.0, value]
        } else {
            vec![0.0]
        };
        let (walker, design) = Walker::new(self, reference, options)?;
        let mut sweep = walker.walk(motion, CornerInput::default(), &design, &values);
        if let Some(failure) = sweep.failures.pop() {
            return Err(PoseError::Locked(Box::new(failure)));
        }
        sweep
            .steps
            .into_iter()
            .find(|s| s.input == value)
            .ok_or(PoseError::Sweep(SweepError::Range(RangeError::Step(value))))
    }

    /// Runs a test schedule: the rows in order, paired by index (travel with rack, roll with
    /// rack, any mix), each reached by adaptive continuation along the straight line from the
    /// row before, the first from the design position. The path between rows is walked with
    /// the same step control and branch checks as a sweep, so a coarse schedule cannot jump
    /// branch; where the mechanism locks the schedule stops and says where.
    ///
    /// # Errors
    /// [`SweepError::NotFinite`] for a row with a non-finite input; [`SweepError::Design`]
    /// when the design position is singular.
    pub fn sweep_schedule(
        &self,
        rows: &[AxleInputs],
        reference: TravelReference,
        options: &SolveOptions,
    ) -> Result<Schedule, SweepError> {
        if let Some(row) = rows
            .iter()
            .position(|r| !(r.travel.is_finite() && r.roll.is_finite() && r.rack.is_finite()))
        {
            return Err(SweepError::NotFinite { row: row + 1 });
        }
        let (walker, mut state) = Walker::new(self, reference, options)?;
        let mut schedule = Schedule {
            inputs: Vec::with_capacity(rows.len()),
            steps: Vec::with_capacity(rows.len()),
            failure: None,
        };
        let mut at = AxleInputs::default();
        for (index, &row) in rows.iter().enumerate() {
            let path = Path::Segment { from: at, to: row };
            match walker.advance(path, &state, 0.0, 1.0) {
                Ok(next) => {
                    state = next;
                    at = row;
                    let metrics = self.metrics(&state, Some(&walker.design_metrics), options);
                    schedule.inputs.push(row);
                    schedule.steps.push(SweepStep {
                        input: index as f64,
                        state,
                        metrics,
                    });
                }
                Err(stuck) => {
                    schedule.failure = Some(ScheduleFailure {
                        row: index + 1,
                        error: stuck.error,
                        side: stuck.side,
                        locked_at: at.lerp(row, stuck.last_valid),
                        requested: row,
                    });
                    break;
                }
            }
        }
        Ok(schedule)
    }

    /// A combined grid: for each rack value, a parallel-travel sweep at that rack.
    ///
    /// # Errors
    /// As [`AxleModel::sweep`]. A rack value that cannot be reached at design height gives a
    /// sweep with no steps and that failure.
    pub fn sweep_grid(
        &self,
        travel: &SweepRange,
        rack: &SweepRange,
        reference: TravelReference,
        options: &SolveOptions,
    ) -> Result<Vec<(f64, Sweep)>, SweepError> {
        let travels = travel.values()?;
        let racks = rack.values()?;
        if travels.len().saturating_mul(racks.len()) > SweepRange::MAX_ROWS {
            return Err(RangeError::GridTooLarge {
                travels: travels.len(),
                racks: racks.len(),
            }
            .into());
        }
        let (walker, design) = Walker::new(self, reference, options)?;
        let steer = walker.walk(Motion::Steer, CornerInput::default(), &design, &racks);
        let mut rows = Vec::with_capacity(racks.len());
        for rack_value in racks {
            let found = steer.steps.iter().find(|s| s.input == rack_value);
            let sweep = match found {
                Some(step) => {
                    let base = CornerInput {
                        travel: 0.0,
                        rack: rack_value,
                    };
                    walker.walk(Motion::Bump, base, &step.state, &travels)
                }
                None => Sweep {
                    motion: Motion::Bump,
                    steps: Vec::new(),
                    design_index: None,
                    failures: steer.failures.clone(),
                },
            };
            rows.push((rack_value, sweep));
        }
        Ok(rows)
    }
}
