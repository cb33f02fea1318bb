//! Sweeps: an axle driven through a range of one input (parallel bump, roll, rack) by
//! continuation from the design position, each step warm-started from the last.
//!
//! A sweep always starts at the design position (input 0) and walks outward in both
//! directions, so every curve passes through the design exactly. When a step cannot be solved
//! the step is halved until the travel where the mechanism locks is found; the sweep keeps the
//! valid part on that side and records a [`SweepFailure`].

use super::axle::{AxleModel, AxleState, AxleStepMetrics, Side};
use super::solver::{CornerInput, CornerState, SolveError, SolveOptions, TravelReference};
use crate::units::{m_to_mm, rad_to_deg};

/// What moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Motion {
    /// Parallel travel: both wheels by the input (m), + = bump.
    Bump,
    /// Opposite travel: body roll φ (rad) about +X, + = body leans right:
    /// z_L = −(t/2) tan φ, z_R = +(t/2) tan φ, t = static track (CONVENTIONS.md "Motions").
    Roll,
    /// Rack travel (m) along the vehicle's +Y, wheels at design height.
    Steer,
}

impl Motion {
    /// The CSV name of the input column.
    pub fn input_column(self) -> &'static str {
        match self {
            Motion::Bump => "travel_mm",
            Motion::Roll => "roll_deg",
            Motion::Steer => "rack_mm",
        }
    }

    /// An input value in its edge unit, for messages.
    pub fn describe_input(self, value: f64) -> String {
        match self {
            Motion::Bump => format!("travel {:.3} mm", m_to_mm(value)),
            Motion::Roll => format!("roll {:.4} deg", rad_to_deg(value)),
            Motion::Steer => format!("rack {:.3} mm", m_to_mm(value)),
        }
    }

    /// Each corner's input (in its own left frame) at sweep input `value`, on top of `base`.
    /// The right corner is solved mirrored, so rack travel toward +Y is −Y in its frame.
    fn corner_inputs(
        self,
        value: f64,
        track: f64,
        base: CornerInput,
    ) -> (CornerInput, CornerInput) {
        let (travel_left, travel_right, rack) = match self {
            Motion::Bump => (base.travel + value, base.travel + value, base.rack),
            Motion::Roll => {
                let z = 0.5 * track * value.tan();
                (base.travel - z, base.travel + z, base.rack)
            }
            Motion::Steer => (base.travel, base.travel, base.rack + value),
        };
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
    #[error("sweep step must be positive and finite (got {0})")]
    Step(f64),
    #[error("sweep range must run from a lower to a higher value (from {from}, to {to})")]
    Order { from: f64, to: f64 },
    #[error("sweep range has {0} steps; at most 100000 are allowed")]
    TooMany(f64),
}

impl SweepRange {
    /// The input values: `from + k·step` up to `to`, with `to` itself appended when the step
    /// does not divide the range.
    ///
    /// # Errors
    /// A non-positive step, a reversed range, or more than 100 000 steps.
    pub fn values(&self) -> Result<Vec<f64>, RangeError> {
        if !(self.step.is_finite() && self.step > 0.0) {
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
        if self.to - values[whole] > 1e-9 * self.step {
            values.push(self.to);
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
    "{side} corner: {error}; the mechanism locks between {} (last solved) and {} (requested {})",
    motion.describe_input(*last_valid),
    motion.describe_input(*failed_at),
    motion.describe_input(*requested)
)]
pub struct SweepFailure {
    pub motion: Motion,
    #[source]
    pub error: SolveError,
    /// "left" or "right".
    pub side: &'static str,
    /// The furthest input solved.
    pub last_valid: f64,
    /// The nearest input beyond it that could not be solved (to within the step halvings).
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
    pub failures: Vec<SweepFailure>,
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
    #[error("design position of the {side} corner: {error}")]
    Design {
        side: &'static str,
        #[source]
        error: SolveError,
    },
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

    /// Moves from `from` (at sweep input `at`) to `target`, halving the step on failure to
    /// find where the mechanism locks.
    fn advance(
        &self,
        motion: Motion,
        base: CornerInput,
        from: &AxleState,
        at: f64,
        target: f64,
        halvings_left: u32,
    ) -> Result<AxleState, Stuck> {
        let inputs = motion.corner_inputs(target, self.track, base);
        match self.solve(from, inputs) {
            Ok(state) => Ok(state),
            Err((side, error)) if halvings_left == 0 => Err(Stuck {
                last_valid: at,
                failed_at: target,
                side,
                error,
            }),
            Err(_) => {
                let mid = 0.5 * (at + target);
                let halfway = self.advance(motion, base, from, at, mid, halvings_left - 1)?;
                self.advance(motion, base, &halfway, mid, target, halvings_left - 1)
            }
        }
    }

    /// Walks from `start` (input 0) through `values`, outward on each side.
    fn walk(&self, motion: Motion, base: CornerInput, start: &AxleState, values: &[f64]) -> Sweep {
        let mut steps = Vec::with_capacity(values.len());
        // The negative side is walked first into its own vector, then reversed and joined.
        let mut failures = Vec::new();
        let ascending: Vec<f64> = values.iter().copied().filter(|v| *v >= 0.0).collect();
        let descending: Vec<f64> = values.iter().rev().copied().filter(|v| *v < 0.0).collect();
        let mut negative_side = Vec::with_capacity(descending.len() + ascending.len());
        for (side_values, out) in [(&descending, &mut negative_side), (&ascending, &mut steps)] {
            let mut state = *start;
            let mut at = 0.0;
            for &value in side_values {
                match self.advance(
                    motion,
                    base,
                    &state,
                    at,
                    value,
                    self.options.max_step_halvings,
                ) {
                    Ok(next) => {
                        state = next;
                        at = value;
                        let metrics =
                            self.axle
                                .metrics(&state, Some(&self.design_metrics), self.options);
                        out.push(SweepStep {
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
                        failures.push(SweepFailure {
                            motion,
                            error,
                            side: match side {
                                Side::Left => "left",
                                Side::Right => "right",
                            },
                            last_valid,
                            failed_at,
                            requested: value,
                        });
                        break;
                    }
                }
            }
        }
        negative_side.reverse();
        negative_side.extend(steps);
        Sweep {
            motion,
            steps: negative_side,
            failures,
        }
    }
}

impl AxleModel {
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

    /// The axle at one input (the 3D view's pose), reached from the design position in steps of
    /// at most 5 mm (or 0.5° of roll).
    ///
    /// # Errors
    /// [`PoseError::Sweep`] when the design position is singular, [`PoseError::Locked`] when
    /// the mechanism locks on the way.
    pub fn solve_at(
        &self,
        motion: Motion,
        value: f64,
        reference: TravelReference,
        options: &SolveOptions,
    ) -> Result<SweepStep, PoseError> {
        let largest_step = match motion {
            Motion::Roll => 0.5f64.to_radians(),
            Motion::Bump | Motion::Steer => 0.005,
        };
        let steps = (value.abs() / largest_step).ceil().max(1.0) as usize;
        let values: Vec<f64> = (0..=steps)
            .map(|k| value * k as f64 / steps as f64)
            .collect();
        let (walker, design) = Walker::new(self, reference, options)?;
        let mut sweep = walker.walk(motion, CornerInput::default(), &design, &values);
        if let Some(failure) = sweep.failures.pop() {
            return Err(PoseError::Locked(Box::new(failure)));
        }
        let last = if value < 0.0 {
            sweep.steps.first()
        } else {
            sweep.steps.last()
        };
        last.copied()
            .ok_or(PoseError::Sweep(SweepError::Range(RangeError::Step(value))))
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
                    failures: steer.failures.clone(),
                },
            };
            rows.push((rack_value, sweep));
        }
        Ok(rows)
    }
}
