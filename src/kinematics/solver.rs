//! Newton's method on a corner's six constraint equations, with the analytic Jacobian, and the
//! instantaneous twists (per unit travel, per unit rack) that every rate metric is built from.
//!
//! Unknowns: a twist increment ξ = (δω, δv0) of the knuckle (see [`Twist`]). Rows: the five
//! kinematic constraints of the topology and one drive (the wheel's travel). The Jacobian row of
//! each constraint is its rate of change under a unit twist, derived by hand below; solving
//! `J ξ = e_drive` gives the twist per unit travel exactly (implicit function theorem), so no
//! rate anywhere comes from differencing samples.

use glam::DVec3;
use nalgebra::{Matrix6, Vector6};

use super::constraint::Constraint;
use super::corner::CornerModel;
use super::corner_state::{CornerInput, CornerState, TravelReference};
use super::rigid_motion::{Pose, Twist};

/// Solver tolerances. `Default` suits millimetre-scale suspension geometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveOptions {
    /// Largest constraint residual (m) accepted as solved. 1e-13 m keeps every link length to
    /// 1e-10 mm; Newton converges quadratically, so tightening costs at most one iteration, but
    /// below ~1e-15 m rounding of metre-sized coordinates stops it converging.
    pub residual_tolerance: f64,
    /// Newton iterations before a step is abandoned. From a first-order predicted start a
    /// normal step needs 2 or 3; many more means the step is near a lock-up.
    pub max_iterations: usize,
    /// Smallest |pivot| / largest |pivot| of the Jacobian's LU factorisation accepted; below it
    /// the pose is treated as singular (a link in line with another, a strut at its stop).
    pub min_pivot_ratio: f64,
    /// Continuation: the largest wheel-centre displacement (m) one step may predict. A longer
    /// requested step is split into sub-steps, so the answer never depends on the grid: 5 mm
    /// keeps Newton within its quadratic basin on every shipped design.
    pub max_step_translation: f64,
    /// Continuation: the largest knuckle rotation (rad) one step may predict (0.02 rad ≈ 1.1°).
    pub max_step_rotation: f64,
    /// Continuation: Newton iterations a step may take before it is rejected and halved. A
    /// smooth step needs 1 or 2 from the second-order predictor; more means a fold is near.
    pub max_step_iterations: usize,
    /// Continuation: the Newton correction may move the wheel centre (and turn the knuckle) by
    /// at most this fraction of what the predictor moved it; a larger correction means the
    /// solution left the branch it started on, and the step is halved.
    pub max_correction_ratio: f64,
    /// Continuation: a rejected step is halved until it is shorter than this (m of travel or
    /// rack, rad of roll); the mechanism is then reported locked there. 1e-7 finds a lock to
    /// 0.1 µm whatever the sweep's step.
    pub lock_tolerance: f64,
    /// Rotation rates (rad per m of input) below this count as none: the instant centre is at
    /// infinity. 1e-4 rad/m puts it beyond 10 km.
    pub min_rotation_rate: f64,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            residual_tolerance: 1e-13,
            max_iterations: 25,
            min_pivot_ratio: 1e-9,
            max_step_translation: 0.005,
            max_step_rotation: 0.02,
            max_step_iterations: 8,
            max_correction_ratio: 0.5,
            lock_tolerance: 1e-7,
            min_rotation_rate: 1e-4,
        }
    }
}

/// Why a corner could not reach an input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError {
    #[error(
        "{constraint} cannot be met: residual {residual_mm:.4} mm after {iterations} iterations"
    )]
    NoConvergence {
        constraint: Constraint,
        residual_mm: f64,
        iterations: usize,
    },
    #[error(
        "singular pose: {constraint} has lost its hold (Jacobian pivot ratio {pivot_ratio:.1e}); a link is in line with its neighbour or at full stretch"
    )]
    Singular {
        constraint: Constraint,
        pivot_ratio: f64,
    },
    #[error("{constraint} reaches a dead point (beyond it lies only another assembly branch)")]
    Fold { constraint: Constraint },
    #[error("too many continuation steps ({steps}) without reaching the requested input")]
    NoProgress { steps: usize },
}

impl SolveError {
    /// The constraint that could not be met; `None` when continuation itself gave up.
    pub fn constraint(&self) -> Option<&Constraint> {
        match self {
            SolveError::NoConvergence { constraint, .. }
            | SolveError::Singular { constraint, .. }
            | SolveError::Fold { constraint } => Some(constraint),
            SolveError::NoProgress { .. } => None,
        }
    }
}

/// Residuals Φ (m), the Jacobian ∂Φ/∂ξ and the rack sensitivity ∂Φ/∂s at one pose.
struct Linearisation {
    residual: Vector6<f64>,
    jacobian: Matrix6<f64>,
    per_rack: Vector6<f64>,
}

impl CornerModel {
    /// The design-position height (m) of the travel reference point.
    fn reference_height(&self, pose: &Pose, reference: TravelReference) -> f64 {
        match reference {
            TravelReference::WheelCentre => pose.point(self.wheel_center).z,
            TravelReference::ContactPatch => self.contact_patch(pose).z,
        }
    }

    /// The contact patch: the lowest point of the rigid disc of radius R in the wheel plane.
    ///
    /// ```text
    /// cp = wc + R · unit(s_z s − e_z)
    /// ```
    /// s = unit spin axis (docs/definitions.md "Metrics").
    pub fn contact_patch(&self, pose: &Pose) -> DVec3 {
        let wc = pose.point(self.wheel_center);
        let s = pose.vector(self.spin_axis);
        let down = s * s.z - DVec3::Z;
        wc + down.normalize_or_zero() * self.tyre_radius
    }

    /// Builds Φ, J and ∂Φ/∂s. Rows and their Jacobian rows `[∂/∂ω | ∂/∂v0]`:
    ///
    /// ```text
    /// rod:    Φ = |d| − L, d = x_k − x_b          row = [x_k × d̂ | d̂],  ∂Φ/∂s = −d̂·e_y (rack rods)
    /// strut:  Φ = (t − a)·n, a = R l + p, n = R n0  row = [n × t | −n]
    /// drive (wheel centre):  Φ = wc_z − z0 − z      row = [wc × e_z | e_z]
    /// drive (contact patch): Φ = cp_z − z0 − z      row = [wc × e_z + R s_z/√(1−s_z²) (s × e_z) | e_z]
    /// ```
    /// The strut row: d/dt[(t − a)·n] = −(v0 + ω×a)·n + (t − a)·(ω×n) = ω·(n×t) − n·v0.
    /// The contact-patch row: cp_z = wc_z − R √(1 − s_z²) and ṡ = ω × s, so
    /// ṡ_z = ω·(s × e_z).
    fn linearise(
        &self,
        pose: &Pose,
        target: CornerInput,
        reference: TravelReference,
        reference_z0: f64,
    ) -> Linearisation {
        let mut residual = Vector6::zeros();
        let mut jacobian = Matrix6::zeros();
        let mut per_rack = Vector6::zeros();
        let mut set_row = |row: usize, phi: f64, ang: DVec3, lin: DVec3| {
            residual[row] = phi;
            for k in 0..3 {
                jacobian[(row, k)] = ang[k];
                jacobian[(row, 3 + k)] = lin[k];
            }
        };
        let mut row = 0;
        for rod in &self.rods {
            let body = if rod.rack_driven {
                rod.body + DVec3::Y * target.rack
            } else {
                rod.body
            };
            let xk = pose.point(rod.knuckle);
            let d = xk - body;
            let len = d.length();
            let dir = d / len;
            set_row(row, len - rod.length, xk.cross(dir), dir);
            if rod.rack_driven {
                per_rack[row] = -dir.y;
            }
            row += 1;
        }
        if let Some(strut) = &self.strut_axis {
            let a = pose.point(strut.lower);
            for n0 in strut.normals {
                let n = pose.vector(n0);
                set_row(row, (strut.top - a).dot(n), n.cross(strut.top), -n);
                row += 1;
            }
        }
        let wc = pose.point(self.wheel_center);
        let target_z = reference_z0 + target.travel;
        match reference {
            TravelReference::WheelCentre => {
                set_row(row, wc.z - target_z, wc.cross(DVec3::Z), DVec3::Z);
            }
            TravelReference::ContactPatch => {
                let s = pose.vector(self.spin_axis);
                let cos_camber = (1.0 - s.z * s.z).sqrt();
                let ang =
                    wc.cross(DVec3::Z) + s.cross(DVec3::Z) * (self.tyre_radius * s.z / cos_camber);
                let cp_z = wc.z - self.tyre_radius * cos_camber;
                set_row(row, cp_z - target_z, ang, DVec3::Z);
            }
        }
        Linearisation {
            residual,
            jacobian,
            per_rack,
        }
    }

    /// The corner at its design position (zero travel, zero rack), with its twists.
    ///
    /// # Errors
    /// [`SolveError::Singular`] when the design position itself is a singular pose (for
    /// example two links in line, or five links that do not fix the knuckle).
    pub fn solve_design(
        &self,
        reference: TravelReference,
        options: &SolveOptions,
    ) -> Result<CornerState, SolveError> {
        let z0 = self.reference_height(&Pose::IDENTITY, reference);
        self.newton(
            Pose::IDENTITY,
            CornerInput::default(),
            reference,
            z0,
            options,
        )
    }

    /// Solves the corner at `target`, starting from the solved `from` and its twists.
    ///
    /// The start is the first-order prediction `from.pose` displaced by
    /// `ξ_z Δz + ξ_s Δs` (the twists times the input change), so Newton begins within
    /// O(Δ²) of the answer.
    ///
    /// # Errors
    /// [`SolveError`] naming the constraint that could not be met.
    pub fn solve_from(
        &self,
        from: &CornerState,
        target: CornerInput,
        reference: TravelReference,
        reference_z0: f64,
        options: &SolveOptions,
    ) -> Result<CornerState, SolveError> {
        let step = CornerInput {
            travel: target.travel - from.input.travel,
            rack: target.rack - from.input.rack,
        };
        let predictor = from
            .per_travel
            .scaled(step.travel)
            .plus(&from.per_rack.scaled(step.rack));
        let mut start = from.pose.displaced(&predictor);
        let mut applied = Twist::default();
        // Second order: when this step continues the last one (step = k · last_step, k > 0),
        // the last correction scaled by k² predicts this one's (Taylor: ½ ξ' Δ²).
        let last = from.last_step;
        let last_sq = last.travel * last.travel + last.rack * last.rack;
        if last_sq > 0.0 {
            let k = (step.travel * last.travel + step.rack * last.rack) / last_sq;
            let along = (step.travel - k * last.travel).abs() + (step.rack - k * last.rack).abs();
            if k > 0.0 && along <= 1e-12 * (1.0 + k) {
                applied = from.correction.scaled(k * k);
                start = start.displaced(&applied);
            }
        }
        let mut state = self.newton(start, target, reference, reference_z0, options)?;
        state.last_step = step;
        state.correction = state.correction.plus(&applied);
        Ok(state)
    }

    /// Height of the travel reference at the design position (m); the `reference_z0` of
    /// [`CornerModel::solve_from`].
    pub fn design_reference_height(&self, reference: TravelReference) -> f64 {
        self.reference_height(&Pose::IDENTITY, reference)
    }

    fn newton(
        &self,
        start: Pose,
        target: CornerInput,
        reference: TravelReference,
        reference_z0: f64,
        options: &SolveOptions,
    ) -> Result<CornerState, SolveError> {
        let mut pose = start;
        let mut correction = Twist::default();
        // The iterate closest to a solution, and its Jacobian, to name the constraint at fault.
        let mut best: Option<(f64, Matrix6<f64>)> = None;
        for iteration in 0..=options.max_iterations {
            let lin = self.linearise(&pose, target, reference, reference_z0);
            let worst = lin.residual.amax();
            if !worst.is_finite() {
                break;
            }
            if best.as_ref().is_none_or(|b| worst.abs() < b.0) {
                best = Some((worst.abs(), lin.jacobian));
            }
            let lu = lin.jacobian.lu();
            let pivots = lu.u().diagonal().map(f64::abs);
            let pivot_ratio = pivots.min() / pivots.max();
            if pivot_ratio.is_nan() || pivot_ratio < options.min_pivot_ratio {
                return Err(SolveError::Singular {
                    constraint: self.row_constraint(weakest_row(&lin.jacobian)),
                    pivot_ratio: if pivot_ratio.is_nan() {
                        0.0
                    } else {
                        pivot_ratio
                    },
                });
            }
            if worst.abs() <= options.residual_tolerance {
                let mut drive = Vector6::zeros();
                drive[5] = 1.0;
                let per_travel = lu.solve(&drive);
                let per_rack = lu.solve(&(-lin.per_rack));
                let (Some(per_travel), Some(per_rack)) = (per_travel, per_rack) else {
                    break;
                };
                return Ok(CornerState {
                    input: target,
                    pose,
                    per_travel: Twist::from_array(&per_travel.into()),
                    per_rack: Twist::from_array(&per_rack.into()),
                    orientation: lu.determinant().signum(),
                    iterations: iteration,
                    last_step: CornerInput::default(),
                    correction,
                });
            }
            if iteration == options.max_iterations {
                break;
            }
            let Some(step) = lu.solve(&(-lin.residual)) else {
                break;
            };
            let update = Twist::from_array(&step.into());
            correction = correction.plus(&update);
            pose = pose.displaced(&update);
        }
        let (residual, row) = match best {
            Some((residual, jacobian)) => (residual, weakest_row(&jacobian)),
            None => (f64::INFINITY, 5),
        };
        Err(SolveError::NoConvergence {
            constraint: self.row_constraint(row),
            residual_mm: crate::units::m_to_mm(residual),
            iterations: options.max_iterations,
        })
    }
}

impl CornerModel {
    /// The state at `pose` for `input`, taken as solved: its twists from the constraint
    /// Jacobian there (`J ξ_z = e_drive`, `J ξ_s = −∂Φ/∂s`), with no Newton iteration. `None`
    /// where the Jacobian is singular.
    pub(crate) fn state_at(
        &self,
        pose: Pose,
        input: CornerInput,
        reference: TravelReference,
        reference_z0: f64,
    ) -> Option<CornerState> {
        let lin = self.linearise(&pose, input, reference, reference_z0);
        let lu = lin.jacobian.lu();
        let mut drive = Vector6::zeros();
        drive[5] = 1.0;
        let per_travel = lu.solve(&drive)?;
        let per_rack = lu.solve(&(-lin.per_rack))?;
        Some(CornerState {
            input,
            pose,
            per_travel: Twist::from_array(&per_travel.into()),
            per_rack: Twist::from_array(&per_rack.into()),
            orientation: lu.determinant().signum(),
            iterations: 0,
            last_step: CornerInput::default(),
            correction: Twist::default(),
        })
    }

    /// How the solved pose of `state` moves per unit of a design parameter, by the implicit
    /// function theorem on Φ(q, p) = 0 at fixed input:
    ///
    /// ```text
    /// dq/dp = −J⁻¹ ∂Φ/∂p
    /// ```
    /// `J` is this model's constraint Jacobian at the pose; ∂Φ/∂p, the explicit change of the
    /// residuals (link lengths, strut axis, travel reference) with the parameter, is the central
    /// difference of the closed-form residuals of `plus` and `minus`, the models built with the
    /// parameter moved by ±`h`, at the same pose (each with its own travel reference height).
    /// Nothing is re-solved. `None` where the Jacobian is singular.
    pub(crate) fn pose_rate(
        &self,
        state: &CornerState,
        plus: (&CornerModel, f64),
        minus: (&CornerModel, f64),
        h: f64,
        reference: TravelReference,
        reference_z0: f64,
    ) -> Option<Twist> {
        let lin = self.linearise(&state.pose, state.input, reference, reference_z0);
        let residual = |(model, z0): (&CornerModel, f64)| {
            model
                .linearise(&state.pose, state.input, reference, z0)
                .residual
        };
        let explicit = (residual(plus) - residual(minus)) / (2.0 * h);
        let rate = lin.jacobian.lu().solve(&(-explicit))?;
        Some(Twist::from_array(&rate.into()))
    }
}

impl CornerModel {
    /// The constraint nearest to locking at a solved pose (the kinematic row whose removal best
    /// restores the Jacobian's rank): what a fold found between two steps is blamed on.
    pub(crate) fn locking_constraint(
        &self,
        state: &CornerState,
        reference: TravelReference,
        reference_z0: f64,
    ) -> Constraint {
        let lin = self.linearise(&state.pose, state.input, reference, reference_z0);
        self.row_constraint(weakest_row(&lin.jacobian))
    }
}

/// The constraint to blame for a lost rank: the kinematic row whose removal leaves the
/// best-conditioned system (the largest smallest singular value of the other five rows). At a
/// dead point (a tie rod in line with its steering arm, an arm at full stretch) the rows have
/// become dependent; removing the one that locked restores a healthy mechanism.
fn weakest_row(jacobian: &Matrix6<f64>) -> usize {
    (0..5)
        .map(|skip| {
            let rows: Vec<_> = (0..6)
                .filter(|r| *r != skip)
                .map(|r| jacobian.row(r))
                .collect();
            let reduced = nalgebra::OMatrix::<f64, nalgebra::U5, nalgebra::U6>::from_rows(&rows);
            let smallest = reduced.singular_values().min();
            (skip, smallest)
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(5, |(row, _)| row)
}
