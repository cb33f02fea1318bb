//! The K&C rig's tests and gradients (docs/definitions.md "Compliance and K&C"): each test walks the
//! load from the reference state by continuation (the previous equilibrium starts the next,
//! a step that fails is halved), the left wheel reported; the gradients are slopes at zero
//! added load from the tangent stiffness (implicit function theorem on the equilibrium
//! equations), never from differencing solutions.

use glam::DVec3;
use nalgebra::DVector;

use super::rig_axle::{KcAxle, KcError, RigWheel};
use super::system::{Body, EquilibriumError, Factor, System, rotation_vector_and_jacobian};
use crate::kinematics::{AxlePosition, Design, RangeError, Side, SweepRange};
use crate::kinematics::{PointId, Pose, PosedCorner, PosedPoint, Twist};
use crate::units::Unit;

/// One of the rig's tests.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum KcTest {
    /// Both pads travel together (mm, + bump).
    Vertical,
    /// Opposite pad travel: the left at +z, the right at −z (reverse wheel jump).
    Roll,
    /// Lateral force Fy at both contact patches, in phase (N, + toward +Y).
    Lateral,
    /// Longitudinal force Fx at the contact patches (N, + forward; braking is −).
    Braking,
    /// Longitudinal force Fx at the wheel centres (half-shaft traction).
    Traction,
    /// Aligning moment Mz at both wheels (N·m, + about +Z).
    Aligning,
}

impl KcTest {
    pub const ALL: [KcTest; 6] = [
        KcTest::Vertical,
        KcTest::Roll,
        KcTest::Lateral,
        KcTest::Braking,
        KcTest::Traction,
        KcTest::Aligning,
    ];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            KcTest::Vertical => "vertical",
            KcTest::Roll => "roll",
            KcTest::Lateral => "lateral",
            KcTest::Braking => "braking",
            KcTest::Traction => "traction",
            KcTest::Aligning => "aligning",
        }
    }

    /// The load as a plot's axis names it, with its unit.
    pub fn load_label(self) -> &'static str {
        match self {
            KcTest::Vertical => "Wheel travel, both pads (mm)",
            KcTest::Roll => "Pad travel, opposite (mm)",
            KcTest::Lateral => "Lateral force at the patch (N)",
            KcTest::Braking => "Braking force at the patch (N)",
            KcTest::Traction => "Traction force at the wheel centre (N)",
            KcTest::Aligning => "Aligning moment (N·m)",
        }
    }

    /// The load column of the CSV.
    pub fn load_column(self) -> &'static str {
        match self {
            KcTest::Vertical | KcTest::Roll => "travel_mm",
            KcTest::Lateral => "fy_n",
            KcTest::Braking | KcTest::Traction => "fx_n",
            KcTest::Aligning => "mz_nm",
        }
    }

    /// The load's edge unit.
    pub fn unit(self) -> Unit {
        match self {
            KcTest::Vertical | KcTest::Roll => Unit::Mm,
            KcTest::Lateral | KcTest::Braking | KcTest::Traction => Unit::Si("N"),
            KcTest::Aligning => Unit::Si("N·m"),
        }
    }

    /// docs/definitions.md's range in SI, in 60 intervals (61 load steps).
    pub fn default_range(self) -> SweepRange {
        let half = match self {
            KcTest::Vertical | KcTest::Roll => 0.08,
            KcTest::Lateral | KcTest::Braking | KcTest::Traction => 3000.0,
            KcTest::Aligning => 300.0,
        };
        SweepRange {
            from: -half,
            to: half,
            step: half / 30.0,
        }
    }
}

/// One wheel at one load (vehicle frame; angles of the wheel in its own left frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KcWheel {
    /// Toe (rad, + in) and camber (rad, + top out), as the sweeps define them.
    pub toe: f64,
    pub camber: f64,
    /// Wheel-centre displacement from the design position (m).
    pub wheel_center_delta: DVec3,
    pub contact_patch: DVec3,
    /// The pad's vertical force on the tyre (N, + up).
    pub vertical_force: f64,
}

/// The rig at one load.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KcStep {
    /// The load (SI: m of pad travel, N, N·m).
    pub load: f64,
    pub left: KcWheel,
    pub right: KcWheel,
    /// Roll test: the tangent roll stiffness −dM/dφ (N·m/rad), M = Σ y_cp F_z,
    /// φ = atan((z_R − z_L)/t).
    pub roll_stiffness: Option<f64>,
    /// The body's roll over the road the pads make, φ = atan((z_R − z_L)/t) of the contact
    /// patches (rad; 0 where the pads are level, as in every test but roll).
    pub road_roll: f64,
}

figure_table! {
    /// What the rig reads at each step of a test (left wheel, edge units): the `kc --test` CSV's
    /// columns after the load, and the K&C window's plots. `None` where a test has no such
    /// reading (the camber to the road and the roll stiffness belong to the roll test).
    KcReading of KcStep {
        Toe => ("toe_deg", Unit::Deg, "toe", |s| Some(Unit::Deg.from_si(s.left.toe))),
        Camber => ("camber_deg", Unit::Deg, "camber to body", |s| Some(Unit::Deg.from_si(s.left.camber))),
        CamberToRoad => ("camber_to_road_deg", Unit::Deg, "camber to road", |s| Some(Unit::Deg.from_si(s.camber_to_road()))),
        WheelCenterDx => ("wheel_center_dx_mm", Unit::Mm, "wheel centre dx", |s| Some(Unit::Mm.from_si(s.left.wheel_center_delta.x))),
        WheelCenterDy => ("wheel_center_dy_mm", Unit::Mm, "wheel centre dy", |s| Some(Unit::Mm.from_si(s.left.wheel_center_delta.y))),
        WheelCenterDz => ("wheel_center_dz_mm", Unit::Mm, "wheel centre dz", |s| Some(Unit::Mm.from_si(s.left.wheel_center_delta.z))),
        VerticalForce => ("vertical_force_n", Unit::Si("N"), "pad force", |s| Some(s.left.vertical_force)),
        RollStiffness => ("roll_stiffness_nm_per_deg", Unit::NmPerDeg, "roll stiffness", |s| s.roll_stiffness.map(|k| Unit::NmPerDeg.from_si(k))),
    }
}

impl KcReading {
    /// Whether `test` gives this reading.
    pub fn in_test(self, test: KcTest) -> bool {
        match self {
            KcReading::CamberToRoad | KcReading::RollStiffness => test == KcTest::Roll,
            _ => true,
        }
    }

    /// The readings of `test`, in CSV order.
    pub fn of(test: KcTest) -> impl Iterator<Item = KcReading> {
        KcReading::ALL
            .iter()
            .copied()
            .filter(move |r| r.in_test(test))
    }
}

impl KcStep {
    /// The left wheel's camber to the road (rad, + top out; docs/definitions.md "camber to the
    /// road"): its camber to the body less the body's roll over the road.
    pub fn camber_to_road(&self) -> f64 {
        self.left.camber - self.road_roll
    }
}

/// Where a test stopped: the last load that held and the one that did not.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("no equilibrium at {requested} (the last at {last}): {error}")]
pub struct KcFailure {
    pub requested: f64,
    pub last: f64,
    pub error: EquilibriumError,
}

/// A test's results: every step that held, in load order, and where it stopped short.
#[derive(Clone, Debug, PartialEq)]
pub struct KcSweep {
    pub test: KcTest,
    pub steps: Vec<KcStep>,
    pub failures: Vec<KcFailure>,
}

/// A gradient of the K&C summary: compliant, and the all-rigid value beside it (`None` where
/// it is infinite), both in the figure's edge unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KcGradient {
    pub figure: KcFigure,
    pub compliant: Option<f64>,
    pub kinematic: Option<f64>,
}

impl KcGradient {
    /// The figure's key (`compliance_steer_deg_per_kn`).
    pub fn name(&self) -> &'static str {
        self.figure.key()
    }

    /// The figure's edge unit.
    pub fn unit(&self) -> Unit {
        self.figure.unit()
    }
}

/// The slopes of an axle on the rig at its reference state (docs/definitions.md "Compliance and
/// K&C", left wheel, SI; `None` where infinite or not found): what the K&C summary reports.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct KcSlopes {
    /// d toe / d F_y (rad/N, toe + in).
    pub compliance_steer: Option<f64>,
    /// d camber / d F_y (rad/N).
    pub compliance_camber: Option<f64>,
    /// d F_y / d y_cp (N/m).
    pub lateral_stiffness: Option<f64>,
    /// d toe / d F_x at the contact patch (rad/N).
    pub brake_steer: Option<f64>,
    /// d x_wc / d F_x (m/N).
    pub recession: Option<f64>,
    /// d toe / d M_z (rad/(N·m)).
    pub aligning_steer: Option<f64>,
    /// d F_z / d z of the pads in parallel (N/m).
    pub wheel_rate: Option<f64>,
    /// −dM/dφ (N·m/rad).
    pub roll_stiffness: Option<f64>,
}

figure_table! {
    /// The K&C summary's figures (`kc.front.compliance_steer_deg_per_kn`), each read from an
    /// axle's [`KcSlopes`] in its edge unit.
    KcFigure of KcSlopes {
        ComplianceSteer => ("compliance_steer_deg_per_kn", Unit::DegPerKn, "compliance steer", |s| s.compliance_steer.map(|v| Unit::DegPerKn.from_si(v))),
        ComplianceCamber => ("compliance_camber_deg_per_kn", Unit::DegPerKn, "compliance camber", |s| s.compliance_camber.map(|v| Unit::DegPerKn.from_si(v))),
        LateralStiffness => ("lateral_stiffness_n_per_mm", Unit::NPerMm, "lateral stiffness", |s| s.lateral_stiffness.map(|v| Unit::NPerMm.from_si(v))),
        BrakeSteer => ("brake_steer_deg_per_kn", Unit::DegPerKn, "brake steer", |s| s.brake_steer.map(|v| Unit::DegPerKn.from_si(v))),
        Recession => ("recession_mm_per_kn", Unit::MmPerKn, "recession", |s| s.recession.map(|v| Unit::MmPerKn.from_si(v))),
        AligningSteer => ("aligning_steer_deg_per_100nm", Unit::DegPer100Nm, "aligning-torque steer", |s| s.aligning_steer.map(|v| Unit::DegPer100Nm.from_si(v))),
        WheelRate => ("wheel_rate_n_per_mm", Unit::NPerMm, "wheel rate on the rig", |s| s.wheel_rate.map(|v| Unit::NPerMm.from_si(v))),
        RollStiffness => ("roll_stiffness_nm_per_deg", Unit::NmPerDeg, "roll stiffness on the rig", |s| s.roll_stiffness.map(|v| Unit::NmPerDeg.from_si(v))),
    }
}

impl KcFigure {
    /// What the all-rigid mechanism gives for a figure it does not compute itself: it does not
    /// comply, so 0 for the compliance gradients and an infinite (`None`) lateral stiffness;
    /// `Err(())` for the wheel rate and roll stiffness, which the rigid rig gives.
    fn rigid_value(self) -> Result<Option<f64>, ()> {
        match self {
            KcFigure::LateralStiffness => Ok(None),
            KcFigure::WheelRate | KcFigure::RollStiffness => Err(()),
            _ => Ok(Some(0.0)),
        }
    }
}

/// Newton iterations one load step may take.
const ITERATIONS: usize = 25;

/// Halvings of a failing step before the test stops.
const HALVINGS: usize = 12;

impl KcAxle {
    /// The system with `test`'s load at `value` (SI) on both wheels.
    fn loaded(&self, system: &mut System, test: KcTest, value: f64) {
        for rig in &self.wheels {
            let wheel = &mut system.wheels[rig.wheel];
            let base = &self.reference.wheels[rig.wheel];
            wheel.pad_z = base.pad_z;
            wheel.patch_force = DVec3::ZERO;
            wheel.center_force = DVec3::ZERO;
            wheel.moment = DVec3::ZERO;
            match test {
                KcTest::Vertical => wheel.pad_z += value,
                KcTest::Roll => {
                    wheel.pad_z += if rig.side == Side::Left {
                        value
                    } else {
                        -value
                    };
                }
                KcTest::Lateral => wheel.patch_force.y = value,
                KcTest::Braking => wheel.patch_force.x = value,
                KcTest::Traction => wheel.center_force.x = value,
                KcTest::Aligning => wheel.moment.z = value,
            }
        }
    }

    /// Runs `test` over `range` (SI), by continuation from the reference state.
    ///
    /// # Errors
    /// A range that cannot be swept.
    pub fn run(&self, test: KcTest, range: &SweepRange) -> Result<KcSweep, RangeError> {
        let values = range.values()?;
        let split = values.partition_point(|v| *v < 0.0);
        let (below, above) = values.split_at(split);
        // Each side is its own continuation from the reference state: the two run side by side.
        let ((mut steps, below_failure), (above, above_failure)) = rayon::join(
            || self.continued(test, below.iter().rev().copied()),
            || self.continued(test, above.iter().copied()),
        );
        steps.reverse();
        steps.extend(above);
        let failures = [above_failure, below_failure]
            .into_iter()
            .flatten()
            .collect();
        Ok(KcSweep {
            test,
            steps,
            failures,
        })
    }

    /// The steps of `test` through `loads` in order, by continuation from the reference state,
    /// up to the first load where none is found (that failure beside them).
    fn continued(
        &self,
        test: KcTest,
        loads: impl Iterator<Item = f64>,
    ) -> (Vec<KcStep>, Option<KcFailure>) {
        let mut system = self.reference.clone();
        let mut at = 0.0;
        let mut walked = Vec::new();
        let mut factor = None;
        let mut history = Vec::new();
        for target in loads {
            match self.walk(&mut system, test, at, target, &mut factor, &mut history) {
                Ok(()) => {
                    at = target;
                    walked.push(self.step(&system, test, target, factor.as_ref()));
                }
                Err((last, error)) => {
                    let failure = KcFailure {
                        requested: target,
                        last,
                        error,
                    };
                    return (walked, Some(failure));
                }
            }
        }
        (walked, None)
    }

    /// The elastic energy (J: bushings, springs, bar) of the equilibrium under `test`'s load at
    /// `value` (SI), reached by continuation from the reference state.
    ///
    /// # Errors
    /// Where no equilibrium is found on the way.
    pub fn elastic_energy_at(&self, test: KcTest, value: f64) -> Result<f64, KcFailure> {
        let mut unloaded = self.solved_at(test, value)?;
        for wheel in &mut unloaded.wheels {
            wheel.patch_force = DVec3::ZERO;
            wheel.center_force = DVec3::ZERO;
            wheel.moment = DVec3::ZERO;
        }
        unloaded.point_loads.clear();
        Ok(unloaded.linearise().potential)
    }

    /// The equilibrium under `test`'s load at `value` (SI), by continuation from the reference
    /// state.
    fn solved_at(&self, test: KcTest, value: f64) -> Result<System, KcFailure> {
        let mut system = self.reference.clone();
        self.walk(&mut system, test, 0.0, value, &mut None, &mut Vec::new())
            .map_err(|(last, error)| KcFailure {
                requested: value,
                last,
                error,
            })?;
        Ok(system)
    }

    /// Moves the load from `from` to `to`, halving steps that fail; the last load that held
    /// and why on failure.
    fn walk(
        &self,
        system: &mut System,
        test: KcTest,
        from: f64,
        to: f64,
        factor: &mut Option<Factor>,
        history: &mut Vec<Solved>,
    ) -> Result<(), (f64, EquilibriumError)> {
        let mut at = from;
        let mut step = to - from;
        let mut halvings = 0;
        while at != to {
            let next = if (to - at).abs() <= step.abs() {
                to
            } else {
                at + step
            };
            // Only the poses and multipliers change: they are kept to go back on a failure.
            let saved = (system.poses.clone(), system.multipliers.clone());
            if history.is_empty() {
                self.predict(system, test, next - at, factor.as_ref());
            } else {
                extrapolate(system, history, at, next);
            }
            self.loaded(system, test, next);
            match system.solve_reusing(ITERATIONS, factor) {
                Ok(_) => {
                    if history.len() == 2 {
                        history.remove(0);
                    }
                    history.push(Solved {
                        poses: saved.0,
                        multipliers: saved.1,
                        load: at,
                    });
                    at = next;
                }
                Err(error) => {
                    (system.poses, system.multipliers) = saved;
                    self.loaded(system, test, at);
                    // A halved step starts from the last equilibrium itself, predicted by
                    // nothing (as robust as Newton gets); the history builds up again.
                    *factor = None;
                    history.clear();
                    halvings += 1;
                    if halvings > HALVINGS {
                        return Err((at, error));
                    }
                    step *= 0.5;
                }
            }
        }
        Ok(())
    }

    /// Moves a solved state along the (possibly old) tangent by a load increment `delta`: the
    /// Euler predictor of the continuation, which starts Newton close to the next equilibrium.
    fn predict(&self, system: &mut System, test: KcTest, delta: f64, factor: Option<&Factor>) {
        let Some(factor) = factor else { return };
        let n = 6 * system.poses.len();
        let mut rhs = DVector::zeros(n + system.rows());
        let forces = match test {
            KcTest::Vertical | KcTest::Roll => {
                for rig in &self.wheels {
                    let sign = if test == KcTest::Roll && rig.side == Side::Right {
                        -1.0
                    } else {
                        1.0
                    };
                    rhs[n + self.pad_row(rig)] = sign * delta;
                }
                Vec::new()
            }
            KcTest::Lateral => load_rates(system, &self.wheels, DVec3::Y, false),
            KcTest::Braking => load_rates(system, &self.wheels, DVec3::X, false),
            KcTest::Traction => load_rates(system, &self.wheels, DVec3::X, true),
            KcTest::Aligning => self
                .wheels
                .iter()
                .map(|w| (6 * system.wheels[w.wheel].knuckle + 2, 1.0))
                .collect(),
        };
        for (slot, rate) in forces {
            rhs[slot] += rate * delta;
        }
        if let Some(x) = factor.solve(&rhs) {
            system.displace(&x, true);
        }
    }

    /// The rig's readings at a solved state.
    fn step(&self, system: &System, test: KcTest, load: f64, factor: Option<&Factor>) -> KcStep {
        let readings = self.readings(system);
        let rise = readings[1].contact_patch.z - readings[0].contact_patch.z;
        KcStep {
            load,
            road_roll: (rise / self.track).atan(),
            left: readings[0],
            right: readings[1],
            roll_stiffness: (test == KcTest::Roll)
                .then(|| self.roll_stiffness(system, factor, &readings)),
        }
    }

    /// Both wheels' readings (left, right) at a solved state.
    fn readings(&self, system: &System) -> [KcWheel; 2] {
        self.wheels
            .map(|rig| wheel_reading(system, &rig, self.pad_row(&rig)))
    }

    /// The constraint row of a wheel's pad (after every joint's rows).
    fn pad_row(&self, rig: &RigWheel) -> usize {
        self.reference.rows() - self.reference.wheels.len() + rig.wheel
    }

    /// −dM/dφ at a solved roll-test state from the tangent: the pads move d z_L = +1,
    /// d z_R = −1; dF_z = −dλ_pad; M = Σ y_cp F_z.
    fn roll_stiffness(
        &self,
        system: &System,
        factor: Option<&Factor>,
        readings: &[KcWheel; 2],
    ) -> f64 {
        let pads = self
            .wheels
            .map(|w| (w, if w.side == Side::Left { 1.0 } else { -1.0 }));
        let rows = pads.map(|(w, s)| (self.pad_row(&w), s));
        // The tangent here, refined from the continuation's older factors where it has them.
        let solved = match factor {
            Some(f) => tangent_by(system, &[], &rows, |rhs| f.solve_at(system, rhs)),
            None => tangent(system, &[], &rows),
        };
        let Some((dxi, dlambda)) = solved else {
            return f64::NAN;
        };
        let mut dm = 0.0;
        let mut dz = [0.0; 2];
        for (k, ((rig, rate), reading)) in pads.iter().zip(readings).enumerate() {
            let dfz = -dlambda[self.pad_row(rig)];
            let dy = patch_rate(system, rig, &dxi).y;
            dm += dy * reading.vertical_force + reading.contact_patch.y * dfz;
            dz[k] = *rate;
        }
        let (zl, zr) = (readings[0].contact_patch.z, readings[1].contact_patch.z);
        let ratio = (zr - zl) / self.track;
        let dphi = (dz[1] - dz[0]) / self.track / (1.0 + ratio * ratio);
        -dm / dphi
    }
}

/// An equilibrium passed on the way, kept for the continuation's predictor.
struct Solved {
    poses: Vec<Pose>,
    multipliers: Vec<f64>,
    load: f64,
}

/// The twist (ω, v₀) that takes `before` to `after` (R_a = exp([ω]×)R_b, p_a = exp([ω]×)p_b + v₀,
/// as [`Pose::displaced`] applies it), as six numbers.
fn twist_between(before: &Pose, after: &Pose) -> [f64; 6] {
    let turn = after.rotation * before.rotation.transpose();
    let (omega, _) = rotation_vector_and_jacobian(turn);
    let v = after.translation - turn * before.translation;
    [omega.x, omega.y, omega.z, v.x, v.y, v.z]
}

/// Moves `system`, the equilibrium at load `at`, on to its prediction at `next` from the
/// equilibria before it (`history`, oldest first, loads distinct from `at` and each other): the
/// polynomial through them and this one, of degree 1 (the secant) or 2, extrapolated in each
/// part's increments (twists, [`twist_between`]) and in the multipliers. With increments d₁ over
/// h₁ and d₂ over h₂ the quadratic's increment over h₃ is
///
/// ```text
/// d₃ = h₃ (d₂/h₂ + b (h₂ + h₃)),   b = (d₂/h₂ − d₁/h₁) / (h₁ + h₂)
/// ```
/// (b = 0: the secant). Its error is O(h³) where the secant's is O(h²) and an old tangent's
/// O(h): Newton then starts within rounding of what a fresh tangent would give, for no
/// factorisation.
fn extrapolate(system: &mut System, history: &[Solved], at: f64, next: f64) {
    let h3 = next - at;
    let increment = |d1: Option<f64>, h1: f64, d2: f64, h2: f64| -> f64 {
        let b = d1.map_or(0.0, |d1| (d2 / h2 - d1 / h1) / (h1 + h2));
        h3 * (d2 / h2 + b * (h2 + h3))
    };
    let (older, last) = match history {
        [last] => (None, last),
        [.., older, last] => (Some(older), last),
        [] => return,
    };
    let same_shape = |s: &Solved| {
        s.poses.len() == system.poses.len() && s.multipliers.len() == system.multipliers.len()
    };
    if !same_shape(last) || older.is_some_and(|o| !same_shape(o)) {
        return;
    }
    let h2 = at - last.load;
    let h1 = older.map_or(1.0, |o| last.load - o.load);
    for (i, now) in system.poses.iter_mut().enumerate() {
        let d2 = twist_between(&last.poses[i], now);
        let d1 = older.map(|o| twist_between(&o.poses[i], &last.poses[i]));
        let d3: [f64; 6] = std::array::from_fn(|k| increment(d1.map(|d| d[k]), h1, d2[k], h2));
        *now = now.displaced(&Twist::from_array(&d3));
    }
    for (i, now) in system.multipliers.iter_mut().enumerate() {
        let d2 = *now - last.multipliers[i];
        let d1 = older.map(|o| last.multipliers[i] - o.multipliers[i]);
        *now += increment(d1, h1, d2, h2);
    }
}

/// A subframe attachment's motion from the design position: its point's displacement and its
/// rotation vector (m, rad).
pub type AttachmentMotion = (DVec3, DVec3);

impl KcAxle {
    /// The corners (left, right; vehicle frame) deflected under `test`'s load at `value` (SI),
    /// each point's displacement from the design position multiplied by `exaggeration` (1 is
    /// the true pose): what the view draws.
    ///
    /// # Errors
    /// Where no equilibrium is found on the way to the load.
    pub fn posed_at(
        &self,
        test: KcTest,
        value: f64,
        exaggeration: f64,
    ) -> Result<[PosedCorner; 2], KcFailure> {
        Ok(self.posed_with_subframe_at(test, value, exaggeration)?.0)
    }

    /// [`KcAxle::posed_at`], and a flexible subframe's attachments as they move (each the
    /// displacement of its point and its rotation vector from the design position, in the
    /// attachments' order; exaggerated alike; empty for a rigid subframe).
    ///
    /// # Errors
    /// Where no equilibrium is found on the way to the load.
    pub fn posed_with_subframe_at(
        &self,
        test: KcTest,
        value: f64,
        exaggeration: f64,
    ) -> Result<([PosedCorner; 2], Vec<AttachmentMotion>), KcFailure> {
        let system = self.solved_at(test, value)?;
        let corners = self
            .wheels
            .map(|rig| self.posed_corner(&system, &rig, exaggeration));
        let attachments = self
            .attachments
            .iter()
            .map(|(_, part, at)| {
                let pose = system.poses[*part];
                let (theta, _) = super::system::rotation_vector_and_jacobian(pose.rotation);
                ((pose.point(*at) - *at) * exaggeration, theta * exaggeration)
            })
            .collect();
        Ok((corners, attachments))
    }

    fn posed_corner(&self, system: &System, rig: &RigWheel, k: f64) -> PosedCorner {
        let pose_of = |body: Body| match body {
            Body::Ground => Pose::IDENTITY,
            Body::Part(i) => system.poses[i],
        };
        let mut points = Vec::new();
        for (side, id, body) in &self.owners {
            if *side != rig.side {
                continue;
            }
            if let Some(design) = self.design_points(rig.side).get(*id) {
                let now = pose_of(*body).point(design);
                points.push(PosedPoint {
                    id: *id,
                    position: design + (now - design) * k,
                });
            }
        }
        let at = |id: PointId| points.iter().find(|p| p.id == id).map(|p| p.position);
        let links = self
            .links
            .iter()
            .filter_map(|(a, b, kind)| Some((at(*a)?, at(*b)?, *kind)))
            .collect::<Vec<_>>();
        let wheel = &system.wheels[rig.wheel];
        let knuckle = pose_of(Body::Part(wheel.knuckle));
        let spin =
            (rig.design_spin + (knuckle.vector(wheel.spin) - rig.design_spin) * k).normalize();
        let center = at(PointId::WheelCenter).unwrap_or(rig.design_center);
        let down = (spin * spin.z - DVec3::Z).normalize_or_zero();
        let knuckle_points = self
            .links
            .iter()
            .filter_map(|(_, outer, _)| at(*outer))
            .chain([center])
            .collect();
        let pair = |upper: PointId, lower: PointId| Some((at(upper)?, at(lower)?));
        let owner = |id: PointId| {
            self.owners
                .iter()
                .find(|(side, point, _)| *side == rig.side && *point == id)
                .map(|(_, _, body)| *body)
        };
        PosedCorner {
            links,
            knuckle_points,
            wheel_center: center,
            spin_axis: spin,
            contact_patch: center + down * wheel.radius,
            tyre_radius: wheel.radius,
            tyre_width: rig.tyre_width,
            spring: pair(PointId::SpringUpper, PointId::SpringLower),
            damper: pair(PointId::DamperUpper, PointId::DamperLower)
                .or_else(|| pair(PointId::StrutTop, PointId::StrutLower)),
            pushrod: pair(PointId::PushrodOuter, PointId::PushrodInner),
            // The rocker: its pivot axis and what it carries, where they now are.
            rocker: pair(PointId::RockerPivot, PointId::RockerAxis).map(|axis| {
                crate::kinematics::PosedLever {
                    axis,
                    carried: [
                        PointId::PushrodInner,
                        PointId::SpringLower,
                        PointId::DamperLower,
                        PointId::HeaveLeft,
                    ]
                    .into_iter()
                    .filter(|id| owner(*id) == owner(PointId::PushrodInner))
                    .filter_map(at)
                    .collect(),
                }
            }),
            drop_link: None,
            bar: None,
            shaft: pair(PointId::CvInner, PointId::CvOuter),
            heave_end: None,
            torsion_bar: None,
            points,
        }
    }
}

/// A wheel's readings at a solved state.
fn wheel_reading(system: &System, rig: &RigWheel, pad_row: usize) -> KcWheel {
    let wheel = &system.wheels[rig.wheel];
    let pose = system.poses[wheel.knuckle];
    let spin = left_frame(rig.side, pose.vector(wheel.spin));
    let (patch, center, _) = system.patch(wheel);
    KcWheel {
        toe: spin.x.atan2(spin.y),
        camber: (-spin.z).asin(),
        wheel_center_delta: center - rig.design_center,
        contact_patch: patch,
        vertical_force: -system.multipliers.get(pad_row).copied().unwrap_or(0.0),
    }
}

/// A vehicle-frame vector of a wheel seen in that wheel's left frame (the right mirrored).
fn left_frame(side: Side, v: DVec3) -> DVec3 {
    match side {
        Side::Left => v,
        Side::Right => DVec3::new(v.x, -v.y, v.z),
    }
}

/// The knuckle twist of a wheel within a system-wide twist vector.
fn knuckle_twist(system: &System, rig: &RigWheel, dxi: &DVector<f64>) -> (DVec3, DVec3) {
    let k = system.wheels[rig.wheel].knuckle;
    let at = |i: usize| DVec3::new(dxi[6 * k + i], dxi[6 * k + i + 1], dxi[6 * k + i + 2]);
    (at(0), at(3))
}

/// The rate of a wheel's contact patch for a system twist rate `dxi`.
fn patch_rate(system: &System, rig: &RigWheel, dxi: &DVector<f64>) -> DVec3 {
    let wheel = &system.wheels[rig.wheel];
    let (_, center, offset) = system.patch(wheel);
    let (omega, v) = knuckle_twist(system, rig, dxi);
    let turn = DVec3::new(
        DVec3::from_array(offset[0].grad).dot(omega),
        DVec3::from_array(offset[1].grad).dot(omega),
        DVec3::from_array(offset[2].grad).dot(omega),
    );
    v + omega.cross(center) + turn
}

/// Rates of toe and camber (rad per unit) and of the wheel centre for a system twist rate.
fn angle_rates(system: &System, rig: &RigWheel, dxi: &DVector<f64>) -> (f64, f64, DVec3) {
    let wheel = &system.wheels[rig.wheel];
    let pose = system.poses[wheel.knuckle];
    let (omega, v) = knuckle_twist(system, rig, dxi);
    let spin = pose.vector(wheel.spin);
    let s = left_frame(rig.side, spin);
    let ds = left_frame(rig.side, omega.cross(spin));
    let toe = (s.y * ds.x - s.x * ds.y) / (s.x * s.x + s.y * s.y);
    let camber = -ds.z / (1.0 - s.z * s.z).sqrt();
    let center = pose.point(wheel.center);
    (toe, camber, v + omega.cross(center))
}

/// The state's rate of change (dξ, dλ) for a unit load rate: `forces` are (part index, force
/// rate at a twist slot: the derivative of −∇φ), `pads` (pad row, d pad_z). Solves the
/// equilibrium's tangent system (implicit function theorem):
///
/// ```text
/// [ ∇²L  Gᵀ ] [dξ]   [ −∂∇φ/∂p ]
/// [ G    0  ] [dλ] = [ ∂pad/∂p  ]
/// ```
fn tangent(
    system: &System,
    forces: &[(usize, f64)],
    pads: &[(usize, f64)],
) -> Option<(DVector<f64>, DVector<f64>)> {
    tangent_with(system, &Factor::at(system).ok()?, forces, pads)
}

/// The right-hand side of a tangent solve: generalised force rates at their slots, pad rates at
/// the pads' rows (after the `n` part unknowns).
fn tangent_rhs(
    size: usize,
    n: usize,
    forces: &[(usize, f64)],
    pads: &[(usize, f64)],
) -> DVector<f64> {
    let mut rhs = DVector::zeros(size);
    for &(slot, value) in forces {
        rhs[slot] += value;
    }
    for &(row, value) in pads {
        rhs[n + row] += value;
    }
    rhs
}

/// [`tangent`] with the state's tangent already factored.
fn tangent_with(
    system: &System,
    factor: &Factor,
    forces: &[(usize, f64)],
    pads: &[(usize, f64)],
) -> Option<(DVector<f64>, DVector<f64>)> {
    tangent_by(system, forces, pads, |rhs| factor.solve(rhs))
}

/// [`tangent`] by `solve` (the state's factors, or older ones refined: [`Factor::solve_at`]),
/// split into (dξ, dλ).
fn tangent_by(
    system: &System,
    forces: &[(usize, f64)],
    pads: &[(usize, f64)],
    solve: impl FnOnce(&DVector<f64>) -> Option<DVector<f64>>,
) -> Option<(DVector<f64>, DVector<f64>)> {
    let (n, m) = (6 * system.poses.len(), system.rows());
    let x = solve(&tangent_rhs(n + m, n, forces, pads))?;
    Some((x.rows(0, n).into_owned(), x.rows(n, m).into_owned()))
}

/// The force-rate vector of a unit force `direction` at both wheels' contact patches (−∂∇φ/∂F:
/// the knuckle's generalised force per newton, brake torque included, [`System::patch_load`]),
/// or at their wheel centres.
fn load_rates(
    system: &System,
    wheels: &[RigWheel; 2],
    direction: DVec3,
    at_center: bool,
) -> Vec<(usize, f64)> {
    let mut out = Vec::new();
    for rig in wheels {
        let wheel = &system.wheels[rig.wheel];
        let k = wheel.knuckle;
        let (omega, v) = if at_center {
            let center = system.poses[k].point(wheel.center);
            (center.cross(direction), direction)
        } else {
            let (omega, v, _) = system.patch_load(wheel, direction);
            (omega, v)
        };
        for i in 0..3 {
            out.push((6 * k + i, omega[i]));
            out.push((6 * k + 3 + i, v[i]));
        }
    }
    out
}

/// The gradients of `axle` at its reference state (the static load), from its tangent: the K&C
/// summary's figures, what the full-vehicle simulation's compliance offsets read.
pub fn kc_slopes(axle: &KcAxle) -> KcSlopes {
    let system = &axle.reference;
    let left = &axle.wheels[0];
    // One state, one tangent: factored once for every load rate.
    let factor = Factor::at(system).ok();
    let tangent = |forces: &[(usize, f64)], pads: &[(usize, f64)]| {
        factor
            .as_ref()
            .and_then(|f| tangent_with(system, f, forces, pads))
    };
    let lateral = tangent(&load_rates(system, &axle.wheels, DVec3::Y, false), &[]);
    let braking = tangent(&load_rates(system, &axle.wheels, DVec3::X, false), &[]);
    let moments: Vec<(usize, f64)> = axle
        .wheels
        .iter()
        .map(|w| (6 * system.wheels[w.wheel].knuckle + 2, 1.0))
        .collect();
    let aligning = tangent(&moments, &[]);
    let pads: Vec<(usize, f64)> = axle.wheels.iter().map(|w| (axle.pad_row(w), 1.0)).collect();
    let vertical = tangent(&[], &pads);
    let mut out = KcSlopes::default();
    if let Some((dxi, _)) = &lateral {
        let (toe, camber, _) = angle_rates(system, left, dxi);
        out.compliance_steer = Some(toe);
        out.compliance_camber = Some(camber);
        let dy = patch_rate(system, left, dxi).y;
        out.lateral_stiffness = (dy.abs() > 1e-15).then(|| 1.0 / dy);
    }
    if let Some((dxi, _)) = &braking {
        let (toe, _, center) = angle_rates(system, left, dxi);
        out.brake_steer = Some(toe);
        out.recession = Some(center.x);
    }
    if let Some((dxi, _)) = &aligning {
        out.aligning_steer = Some(angle_rates(system, left, dxi).0);
    }
    if let Some((_, dlambda)) = &vertical {
        out.wheel_rate = Some(-dlambda[axle.pad_row(left)]);
    }
    out.roll_stiffness = Some(axle.roll_stiffness(system, factor.as_ref(), &axle.readings(system)));
    out
}

/// The K&C summary of an axle: every gradient, compliant and all-rigid.
///
/// # Errors
/// No such axle, or one that cannot be put on the rig.
pub fn gradients(design: &Design, position: AxlePosition) -> Result<Vec<KcGradient>, KcError> {
    Ok(gradients_between(
        &KcAxle::from_design(design, position)?,
        &KcAxle::rigid(design, position)?,
    ))
}

/// The K&C summary from an axle on the rig and its all-rigid twin ([`KcAxle::rigid`]), one
/// [`KcGradient`] per [`KcFigure`] in its order.
pub fn gradients_between(compliant: &KcAxle, rigid: &KcAxle) -> Vec<KcGradient> {
    let compliant = kc_slopes(compliant);
    let rigid = kc_slopes(rigid);
    KcFigure::ALL
        .iter()
        .map(|&figure| KcGradient {
            figure,
            compliant: figure.value(&compliant),
            kinematic: figure
                .rigid_value()
                .unwrap_or_else(|()| figure.value(&rigid)),
        })
        .collect()
}

/// What the handling model takes from the rig for one compliant axle (docs/definitions.md
/// "Compliance and K&C"): per newton of the axle's lateral force F (both tyres, in phase),
/// the steer away from the force and the camber toward it, and the compliant roll stiffness.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxleCompliance {
    /// Steer of the axle away from its lateral force (rad/N): δ = −e F. The left wheel's
    /// steer is −toe, so e = ½ d toe_L / d F_y (F_y per wheel = F / 2).
    pub steer: f64,
    /// The left wheel's camber per axle force (rad/N, + top out): ½ d camber_L / d F_y; by
    /// mirror symmetry each wheel leans toward the force by as much.
    pub camber: f64,
    /// The axle's roll stiffness on the rig, springs, bar and bushings (N·m/rad).
    pub roll_stiffness: f64,
}

/// The rig's figures for the handling model, or `None` for an axle without bushings or
/// subframe (the kinematic figures stand).
///
/// # Errors
/// An axle that cannot be put on the rig.
pub fn handling_compliance(
    design: &Design,
    position: AxlePosition,
) -> Result<Option<AxleCompliance>, KcError> {
    Ok(axle_compliance(&KcAxle::from_design(design, position)?))
}

/// [`handling_compliance`] of an axle already on the rig (a cache's), `None` for one without
/// bushings or subframe.
pub fn axle_compliance(axle: &KcAxle) -> Option<AxleCompliance> {
    if !axle.is_compliant() {
        return None;
    }
    let s = kc_slopes(axle);
    match (s.compliance_steer, s.compliance_camber, s.roll_stiffness) {
        (Some(toe), Some(camber), Some(roll)) if roll.is_finite() => Some(AxleCompliance {
            steer: 0.5 * toe,
            camber: 0.5 * camber,
            roll_stiffness: roll,
        }),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DMat3;

    /// A part on a path quadratic in the load: turning about a fixed axis through the origin by
    /// θ(s) and carried by p(s), one multiplier λ(s). Pure rotation about the origin and pure
    /// translation compose exactly in [`twist_between`]'s increments only one at a time, so
    /// each is checked on its own.
    fn on_path(s: f64, turning: bool) -> (Pose, f64) {
        let theta = 0.03 * s + 0.011 * s * s;
        let p = DVec3::new(0.2 - 0.05 * s * s, 0.01 * s, 0.3 + 0.02 * s + 0.004 * s * s);
        let pose = if turning {
            Pose {
                rotation: DMat3::from_axis_angle(DVec3::new(1.0, 2.0, 2.0) / 3.0, theta),
                translation: DVec3::ZERO,
            }
        } else {
            Pose {
                rotation: DMat3::IDENTITY,
                translation: p,
            }
        };
        (pose, 40.0 - 3.0 * s + 0.7 * s * s)
    }

    #[test]
    fn the_predictor_is_exact_on_a_quadratic_path_and_the_secant_with_one_equilibrium() {
        for turning in [false, true] {
            let solved = |s: f64| {
                let (pose, lambda) = on_path(s, turning);
                Solved {
                    poses: vec![pose],
                    multipliers: vec![lambda],
                    load: s,
                }
            };
            // Unequal steps: 0 → 0.5 → 1.5, predicted at 2.25.
            let history = [solved(0.0), solved(0.5)];
            let mut system = System::empty(1);
            let (now, lambda) = on_path(1.5, turning);
            system.poses[0] = now;
            system.multipliers = vec![lambda];
            extrapolate(&mut system, &history, 1.5, 2.25);
            let (want, want_lambda) = on_path(2.25, turning);
            let got = system.poses[0];
            assert!(
                (got.translation - want.translation).length() < 1e-13,
                "{turning}"
            );
            assert!((got.rotation - want.rotation).abs_diff_eq(DMat3::ZERO, 1e-13));
            assert!((system.multipliers[0] - want_lambda).abs() < 1e-12);
            // One equilibrium before: the secant, off by the curvature's ½ b h₃ (h₂ + h₃).
            system.poses[0] = now;
            system.multipliers = vec![lambda];
            extrapolate(&mut system, &history[1..], 1.5, 2.25);
            let secant = lambda + (lambda - history[1].multipliers[0]) * 0.75;
            assert!((system.multipliers[0] - secant).abs() < 1e-12);
            assert!((system.multipliers[0] - want_lambda).abs() > 0.1);
        }
    }
}
