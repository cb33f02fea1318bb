//! A quasi-static multibody system: rigid parts with six degrees of freedom each, ideal joints
//! as constraints, bushings, springs and a bar as elastic elements, loads at the contact patch,
//! and Newton's method on the equilibrium equations with the analytic tangent stiffness.
//!
//! # Formulation
//!
//! Each moving part b has a pose (R_b, p_b) (crate::kinematics::Pose) and is perturbed by a
//! twist ξ_b = (ω_b, v_b): x → exp([ω_b]×) x + v_b, so a part point moves, to second order, by
//!
//! ```text
//! δx = v + ω × x + ½ ω × (ω × x)
//! ```
//! The potential φ(ξ) (elastic energy minus the loads' work) and the constraints Φ(ξ) = 0 are
//! expanded to second order in ξ at the current poses; Newton solves the stationarity of the
//! Lagrangian L = φ + λ·Φ:
//!
//! ```text
//! [ ∇²L  Gᵀ ] [ ξ ]   [ −∇φ ]
//! [ G    0  ] [ λ ] = [ −Φ  ]        G = ∂Φ/∂ξ
//! ```
//! then displaces every part by its ξ (the exponential map, as the kinematic solver does). ∇²L
//! holds the elastic terms (the elements' stiffness mapped through the point kinematics) and the
//! geometric ones (each force, reaction and multiplier times the second variation of where it
//! acts); both are exact, so the step is a true Newton step (quadratic convergence), and the
//! tangent is what a finite difference of the energy gives (tested).
//!
//! Frame: ISO 8855 vehicle frame, SI (m, rad, N); the body (ground of the rig) is fixed.

use glam::{DMat3, DVec3};
use nalgebra::{DMatrix, DVector};

use super::jet::{Jet, exp_rotation, log_rotation, mat_mul_const, mat_vec_const};
use crate::kinematics::Pose;

/// What a point or element is fixed to: the (fixed) body, or moving part `i`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Body {
    Ground,
    Part(usize),
}

/// A point fixed to a part, given where it is at the design position (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Point {
    pub body: Body,
    pub at: DVec3,
}

/// A force–deflection law in one direction of a bushing: linear, or piecewise linear through
/// `(deflection, force)` points (SI), extended with the end slopes; odd-symmetric when only one
/// side is given. The force is the restoring one's magnitude: F = −s(d).
#[derive(Clone, Debug, PartialEq)]
pub enum Stiffness {
    Linear(f64),
    Curve(Vec<(f64, f64)>),
}

impl Stiffness {
    /// s(d), s'(d) and the energy e(d) = ∫₀ᵈ s.
    pub(crate) fn eval(&self, d: f64) -> (f64, f64, f64) {
        match self {
            Stiffness::Linear(k) => (k * d, *k, 0.5 * k * d * d),
            Stiffness::Curve(points) => curve_eval(points, d),
        }
    }
}

/// A curve through `points` (sorted by deflection, passing through the origin or mirrored
/// through it when all deflections are ≥ 0): s(d), s'(d) and ∫₀ᵈ s.
fn curve_eval(points: &[(f64, f64)], d: f64) -> (f64, f64, f64) {
    let mirrored = points.first().is_some_and(|p| p.0 >= 0.0);
    if mirrored && d < 0.0 {
        let (s, ds, e) = curve_eval(points, -d);
        return (-s, ds, e);
    }
    let law = |x: f64| -> (f64, f64) {
        let mut i = 0;
        while i + 2 < points.len() && x > points[i + 1].0 {
            i += 1;
        }
        let ((x0, f0), (x1, f1)) = (points[i], points[i + 1]);
        let slope = (f1 - f0) / (x1 - x0);
        (f0 + slope * (x - x0), slope)
    };
    let (s, ds) = law(d);
    // The law is linear between breakpoints: the integral is a sum of trapezoids.
    let (lo, hi) = if d < 0.0 { (d, 0.0) } else { (0.0, d) };
    let mut cuts: Vec<f64> = points
        .iter()
        .map(|p| p.0)
        .filter(|x| *x > lo && *x < hi)
        .collect();
    cuts.insert(0, lo);
    cuts.push(hi);
    let mut area = 0.0;
    for pair in cuts.windows(2) {
        area += 0.5 * (law(pair[0]).0 + law(pair[1]).0) * (pair[1] - pair[0]);
    }
    (s, ds, if d < 0.0 { -area } else { area })
}

/// A bushing between a body-side part and the part a hardpoint joins (docs/definitions.md
/// "Compliance and K&C"): local frame fixed in the body-side part, deflection d (translation of
/// the part's point relative to the body-side point) and θ (rotation vector of R_side⁻¹ R_part),
/// both in the local frame; force on the part −s(d), torque −s(θ), per local axis.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Bushing {
    pub side: Body,
    pub part: Body,
    /// The hardpoint (m, design position).
    pub at: DVec3,
    /// Columns: the local axes x_b, y_b, z_b in the vehicle frame at the design position.
    pub frame: DMat3,
    pub translational: [Stiffness; 3],
    pub rotational: [Stiffness; 3],
}

/// A coil spring between two points: force along the line, pushing them apart,
/// F = preload + k (free − length).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Spring {
    pub upper: Point,
    pub lower: Point,
    pub rate: f64,
    pub preload: f64,
    /// The length at which the force is the preload (m): the design length.
    pub length: f64,
}

/// The anti-roll bar as equal and opposite vertical forces at the wheel centres,
/// F = k (Δz_left − Δz_right) (docs/definitions.md, until the bar's points exist).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Bar {
    pub left: Point,
    pub right: Point,
    pub rate: f64,
}

/// A wheel: its knuckle, wheel centre and spin axis at the design position, loaded radius; the
/// pad under it holds the contact patch at `pad_z` and carries the applied loads.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Wheel {
    pub knuckle: usize,
    pub center: DVec3,
    pub spin: DVec3,
    pub radius: f64,
    /// The pad height (m): the contact patch is held there.
    pub pad_z: f64,
    /// Force applied at the contact patch (N, vehicle axes; its z is ignored: the pad holds z).
    pub patch_force: DVec3,
    /// Force applied at the wheel centre (N; traction through half shafts).
    pub center_force: DVec3,
    /// Moment applied to the wheel (N·m, vehicle axes).
    pub moment: DVec3,
    /// Brakes on the body (`brakes = "inboard"`): the spin-axis part of the contact-patch
    /// force's moment (the brake torque) is reacted in the body, not by the knuckle.
    pub inboard_brakes: bool,
}

/// One constraint between parts.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Joint {
    /// A spherical joint: the two points coincide (3 rows).
    Ball(Point, Point),
    /// A rigid link: the distance between the points stays `length` (1 row).
    Rod(Point, Point, f64),
    /// A revolute about a body's line: `a` is held at its body point, and `b` on the line
    /// through its body point along `axis` (5 rows: 3 + the 2 components normal to `axis`).
    Hinge {
        part: usize,
        side: Body,
        front: DVec3,
        rear: DVec3,
    },
    /// Two parts' axes stay parallel: `rod`'s direction `along` (body-fixed) has no component
    /// along the two normals of `axis` fixed in `knuckle` (2 rows). With a [`Joint::StrutAxis`]
    /// through a point of the rod, the pair is a cylindrical joint (the MacPherson piston rod in
    /// the strut tube).
    Parallel {
        rod: usize,
        knuckle: usize,
        axis: DVec3,
    },
    /// MacPherson: the knuckle's strut axis (through `lower`, along the knuckle-fixed `axis`)
    /// passes through `top` (2 rows).
    StrutAxis {
        top: Point,
        knuckle: usize,
        lower: DVec3,
        axis: DVec3,
    },
}

/// A part's rotation relative to the reference, `r_rel`: its rotation vector θ, ∂θ/∂w (the
/// part's small rotation w) and, when `hessian`, the Hessians of θ's three components (from
/// the jets of log(R exp(w))); zero Hessians otherwise.
fn relative_rotation(r_rel: DMat3, hessian: bool) -> (DVec3, DMat3, [DMat3; 3]) {
    if hessian {
        let cols = [r_rel.x_axis, r_rel.y_axis, r_rel.z_axis];
        let jets = log_rotation(&mat_mul_const(&exp_rotation(), cols));
        (
            DVec3::new(jets[0].value, jets[1].value, jets[2].value),
            DMat3::from_cols_array_2d(&[jets[0].grad, jets[1].grad, jets[2].grad]).transpose(),
            jets.map(|j| DMat3::from_cols_array_2d(&j.hess)),
        )
    } else {
        let (theta, jacobian) = rotation_vector_and_jacobian(r_rel);
        (theta, jacobian, [DMat3::ZERO; 3])
    }
}

/// An attachment's J = ∂(d, θ)/∂(w, u) = [[−[z]×, I], [∂θ/∂w, 0]] (z its point in the
/// reference frame, `rates` = ∂θ/∂w).
fn attachment_jacobian(z: DVec3, rates: DMat3) -> nalgebra::Matrix6<f64> {
    let mut j = nalgebra::Matrix6::zeros();
    let sz = -skew(z);
    for r in 0..3 {
        for c in 0..3 {
            j[(r, c)] = sz.col(c)[r];
            j[(3 + r, c)] = rates.col(c)[r];
        }
        j[(r, 3 + r)] = 1.0;
    }
    j
}

/// The constraint rows as they are assembled: each row's value, its gradient (a Jacobian row)
/// and, times its multiplier, its Hessian added to the geometric stiffness.
struct ConstraintRows<'a> {
    residual: DVector<f64>,
    jacobian: DMatrix<f64>,
    hessian: DMatrix<f64>,
    multipliers: &'a [f64],
    row: usize,
    want_hessian: bool,
}

impl ConstraintRows<'_> {
    /// An empty assembly for one row's gradient (and Hessian, when wanted).
    fn scratch(&self) -> Assembly {
        Assembly::new(self.jacobian.ncols(), self.want_hessian)
    }

    /// The next row: `value`, and its gradient and Hessian from `scratch`.
    fn push(&mut self, value: f64, scratch: Assembly) {
        let row = self.row;
        self.residual[row] = value;
        for c in 0..self.jacobian.ncols() {
            self.jacobian[(row, c)] = scratch.gradient[c];
        }
        let lambda = self.multipliers.get(row).copied().unwrap_or(0.0);
        if lambda != 0.0 {
            scratch.scatter(lambda, &mut self.hessian);
        }
        self.row += 1;
    }
}

impl Joint {
    fn rows(&self) -> usize {
        match self {
            Joint::Ball(..) => 3,
            Joint::Rod(..) => 1,
            Joint::Hinge { .. } => 5,
            Joint::StrutAxis { .. } | Joint::Parallel { .. } => 2,
        }
    }
}

/// A flexible subframe condensed onto its attachments (docs/definitions.md "Flexible
/// subframe"): each attachment a part of its own; the elastic displacement u_i of attachment i
/// is its deflection relative to the first attachment's part (position of its point in that
/// part's frame less its design position, and the rotation vector of R_0ᵀR_i), so every rigid
/// motion of the whole, however large, strains nothing; energy ½uᵀK_r u, K_r the condensed
/// matrix without the first attachment's rows and columns (the condensed matrix's six
/// zero-energy rigid modes make the two energies equal: u can always be taken relative to one
/// attachment).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Superelement {
    /// The first attachment's part: the frame the others deflect in.
    pub reference: usize,
    /// The other attachments' parts and design points.
    pub parts: Vec<usize>,
    pub points: Vec<DVec3>,
    /// K_r: 6 per attachment after the first (x y z rx ry rz, vehicle axes, SI).
    pub stiffness: DMatrix<f64>,
}

/// The whole system and its current state.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct System {
    pub poses: Vec<Pose>,
    /// Multipliers of the constraint rows (joints, then one pad row per wheel).
    pub multipliers: Vec<f64>,
    pub bushings: Vec<Bushing>,
    pub springs: Vec<Spring>,
    pub bar: Option<Bar>,
    pub joints: Vec<Joint>,
    pub wheels: Vec<Wheel>,
    pub superelement: Option<Superelement>,
    /// Constant forces (N, vehicle axes) at part points.
    pub point_loads: Vec<(Point, DVec3)>,
}

/// Why an equilibrium was not found.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum EquilibriumError {
    #[error("the equilibrium equations are singular: a part is free to move (a zero stiffness?)")]
    Singular,
    #[error("Newton did not converge in {0} iterations (force residual {residual} N)", residual = Residual(*.1))]
    NoConvergence(usize, f64),
    /// Springs of a free length that did not come to carry the static load.
    #[error("the springs did not settle on the static load of {load:.1} N per wheel in {steps} steps (still {residual} N off)", residual = Residual(*.off))]
    NotSettled { steps: usize, load: f64, off: f64 },
}

/// A residual in a message: `3.2e-5`, `120`, never `0.000e0`.
struct Residual(f64);

impl std::fmt::Display for Residual {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        if v == 0.0 || !v.is_finite() || (1e-2..1e5).contains(&v.abs()) {
            write!(f, "{}", (v * 1e3).round() / 1e3)
        } else {
            write!(f, "{v:.2e}")
        }
    }
}

/// The linearised system at the current state.
pub(crate) struct Linearised {
    /// ∇φ in twist coordinates (6 per part).
    pub gradient: DVector<f64>,
    /// ∇²L: the tangent stiffness, elastic and geometric.
    pub hessian: DMatrix<f64>,
    /// Φ and G = ∂Φ/∂ξ.
    pub residual: DVector<f64>,
    pub jacobian: DMatrix<f64>,
    /// The potential φ at ξ = 0 (energy minus the loads' work), for tests.
    pub potential: f64,
}

fn skew(v: DVec3) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(0.0, v.z, -v.y),
        DVec3::new(-v.z, 0.0, v.x),
        DVec3::new(v.y, -v.x, 0.0),
    )
}

/// The second variation of a point's position contracted with a force g:
/// g · ½ω×(ω×x) = ½ ωᵀ S ω,  S = ½(g xᵀ + x gᵀ) − (g·x) I.
fn second_variation(x: DVec3, g: DVec3) -> DMat3 {
    let outer = |a: DVec3, b: DVec3| DMat3::from_cols(a * b.x, a * b.y, a * b.z);
    (outer(g, x) + outer(x, g)) * 0.5 - DMat3::IDENTITY * g.dot(x)
}

/// Accumulates gradients and Hessians in twist coordinates.
struct Assembly {
    gradient: DVector<f64>,
    /// Hessian contributions as 3×3 blocks at (row, column): gathered, then added into the
    /// dense matrix once (scaled by a multiplier for a constraint row).
    blocks: Vec<(usize, usize, DMat3)>,
    /// Whether the Hessian is wanted (a chord step needs the gradient alone).
    hessian: bool,
}

impl Assembly {
    fn add_grad(&mut self, body: Body, omega: DVec3, v: DVec3) {
        if let Body::Part(b) = body {
            for k in 0..3 {
                self.gradient[6 * b + k] += omega[k];
                self.gradient[6 * b + 3 + k] += v[k];
            }
        }
    }

    fn new(n: usize, hessian: bool) -> Assembly {
        Assembly {
            gradient: DVector::zeros(n),
            blocks: Vec::with_capacity(if hessian { 64 } else { 0 }),
            hessian,
        }
    }

    fn add_block(&mut self, a: Body, a_off: usize, b: Body, b_off: usize, m: DMat3) {
        if !self.hessian {
            return;
        }
        if let (Body::Part(i), Body::Part(j)) = (a, b) {
            self.blocks.push((6 * i + a_off, 6 * j + b_off, m));
        }
    }

    /// Adds `scale` times the gathered Hessian blocks into `into`.
    fn scatter(&self, scale: f64, into: &mut DMatrix<f64>) {
        for (row, col, m) in &self.blocks {
            for c in 0..3 {
                let column = m.col(c) * scale;
                for r in 0..3 {
                    into[(row + r, col + c)] += column[r];
                }
            }
        }
    }

    /// A force-like gradient g (∂E/∂x) acting at part point x (current position).
    fn point_grad(&mut self, body: Body, x: DVec3, g: DVec3) {
        self.add_grad(body, x.cross(g), g);
        self.add_block(body, 0, body, 0, second_variation(x, g));
    }

    /// A Hessian block ∂²E/∂x_a∂x_b between two part points, mapped by δx = v + ω × x, i.e.
    /// B = [−[x]× | I]: adds Bₐᵀ H B_b.
    fn point_pair(&mut self, a: Body, xa: DVec3, b: Body, xb: DVec3, h: DMat3) {
        let (sa, sb) = (skew(xa), skew(xb));
        // Bᵀ = [[x]×ᵀ... ] : ω rows get −[x]×ᵀ = [x]× ; v rows get I.
        self.add_block(a, 0, b, 0, sa * h * sb.transpose());
        self.add_block(a, 0, b, 3, sa * h);
        self.add_block(a, 3, b, 0, h * sb.transpose());
        self.add_block(a, 3, b, 3, h);
    }

    /// Both orderings of a symmetric pair (a ≠ b), or one block when a = b.
    fn point_pair_sym(&mut self, a: Body, xa: DVec3, b: Body, xb: DVec3, h: DMat3) {
        self.point_pair(a, xa, b, xb, h);
        self.point_pair(b, xb, a, xa, h.transpose());
    }
}

impl System {
    /// A system of `parts` parts at the design position, with nothing yet joining them.
    pub(crate) fn empty(parts: usize) -> System {
        System {
            poses: vec![Pose::IDENTITY; parts],
            multipliers: Vec::new(),
            bushings: Vec::new(),
            springs: Vec::new(),
            bar: None,
            joints: Vec::new(),
            wheels: Vec::new(),
            superelement: None,
            point_loads: Vec::new(),
        }
    }

    fn parts(&self) -> usize {
        self.poses.len()
    }

    /// Constraint rows: the joints', then one pad row per wheel.
    pub(crate) fn rows(&self) -> usize {
        self.joints.iter().map(Joint::rows).sum::<usize>() + self.wheels.len()
    }

    fn place(&self, p: &Point) -> DVec3 {
        match p.body {
            Body::Ground => p.at,
            Body::Part(i) => self.poses[i].point(p.at),
        }
    }

    fn pose(&self, body: Body) -> Pose {
        match body {
            Body::Ground => Pose::IDENTITY,
            Body::Part(i) => self.poses[i],
        }
    }

    /// The contact patch of `wheel` now and the jets of its offset R·unit(s_z s − e_z) from the
    /// wheel centre, as functions of the knuckle's rotation increment ω.
    pub(crate) fn patch(&self, wheel: &Wheel) -> (DVec3, DVec3, [Jet; 3]) {
        let pose = self.poses[wheel.knuckle];
        let center = pose.point(wheel.center);
        let spin = pose.vector(wheel.spin);
        let q = exp_rotation();
        let s = mat_vec_const(&q, spin);
        let down = [s[0] * s[2], s[1] * s[2], s[2] * s[2] - Jet::constant(1.0)];
        let norm = (down[0] * down[0] + down[1] * down[1] + down[2] * down[2]).sqrt();
        let inv = norm.recip();
        let offset = down.map(|d| (d * inv).scale(wheel.radius));
        let patch = center + DVec3::new(offset[0].value, offset[1].value, offset[2].value);
        (patch, center, offset)
    }

    /// A linear functional c·cp of a wheel's contact patch added to the assembly as a potential
    /// (gradient, Hessian), returning its value: the pad's row (c = e_z).
    fn patch_functional(&self, asm: &mut Assembly, wheel: &Wheel, c: DVec3) -> f64 {
        let (patch, center, offset) = self.patch(wheel);
        let knuckle = Body::Part(wheel.knuckle);
        asm.point_grad(knuckle, center, c);
        let mut grad = DVec3::ZERO;
        let mut hess = DMat3::ZERO;
        for (k, jet) in offset.iter().enumerate() {
            grad += DVec3::from_array(jet.grad) * c[k];
            hess += DMat3::from_cols_array_2d(&jet.hess) * c[k];
        }
        asm.add_grad(knuckle, grad, DVec3::ZERO);
        asm.add_block(knuckle, 0, knuckle, 0, hess);
        c.dot(patch)
    }

    /// The generalised force of a force `f` at `wheel`'s contact patch (docs/definitions.md
    /// "Compliance and K&C", Loads): the wheel is locked to its knuckle, so f acts on the knuckle at the point now
    /// at the patch, with the moment m = (cp − wc) × f about the wheel centre, its spin-axis
    /// part (the brake torque) included unless the brakes are inboard (then that part reacts
    /// in the body). Virtual work f·(δwc + δω × (cp − wc)), less (s·m)(s·δω) for inboard
    /// brakes. Returns the twist-coordinate force (the ω part about the vehicle origin, the v
    /// part) and the moment m the knuckle takes about the wheel centre.
    pub(crate) fn patch_load(&self, wheel: &Wheel, f: DVec3) -> (DVec3, DVec3, DVec3) {
        let (patch, center, _) = self.patch(wheel);
        let moment = self.patch_moment(wheel, patch - center, f).1;
        (center.cross(f) + moment, f, moment)
    }

    /// The moment of `f` at offset `r` = cp − wc about the wheel centre, whole and as the
    /// knuckle takes it (less its spin-axis part for inboard brakes), and the spin axis.
    fn patch_moment(&self, wheel: &Wheel, r: DVec3, f: DVec3) -> (DVec3, DVec3, DVec3) {
        let spin = self.poses[wheel.knuckle].vector(wheel.spin);
        let full = r.cross(f);
        let taken = if wheel.inboard_brakes {
            full - spin * spin.dot(full)
        } else {
            full
        };
        (full, taken, spin)
    }

    /// A contact-patch force `f` added to the assembly: its generalised force (negated, as a
    /// gradient of the potential) and its tangent, which is not symmetric: the load is not
    /// conservative (its point of action slides over the knuckle as the wheel turns), so it
    /// has no potential. The force at the wheel centre is a fixed knuckle point (the second
    /// variation of [`Assembly::point_grad`]); the moment m(ω) = r(ω) × f turns with the
    /// patch's offset r = R·unit(s_z s − e_z): δm = −[f]× J_r δω, and for inboard brakes
    /// m − s(s·m) adds −(s·m)[s]× + s(s × m)ᵀ − s sᵀ[f]× J_r (δs = δω × s).
    fn add_patch_load(&self, asm: &mut Assembly, wheel: &Wheel, f: DVec3) {
        let (patch, center, offset) = self.patch(wheel);
        let knuckle = Body::Part(wheel.knuckle);
        let (full, moment, spin) = self.patch_moment(wheel, patch - center, f);
        asm.point_grad(knuckle, center, -f);
        asm.add_grad(knuckle, -moment, DVec3::ZERO);
        let rates = DMat3::from_cols(
            DVec3::from_array(offset[0].grad),
            DVec3::from_array(offset[1].grad),
            DVec3::from_array(offset[2].grad),
        )
        .transpose();
        let mut dm = -(skew(f) * rates);
        if wheel.inboard_brakes {
            dm = dm - outer(spin, spin) * dm + skew(spin) * spin.dot(full)
                - outer(spin, spin.cross(full));
        }
        // The gradient is −m: its rate is −δm.
        asm.add_block(knuckle, 0, knuckle, 0, -dm);
    }

    /// Everything Newton needs at the current state.
    pub(crate) fn linearise(&self) -> Linearised {
        self.linearise_with(true)
    }

    /// The state linearised; without `hessian` the tangent is left zero (a chord step, which
    /// reuses old factors, needs only the forces and the constraint rows).
    fn linearise_with(&self, hessian: bool) -> Linearised {
        let n = 6 * self.parts();
        let m = self.rows();
        let mut asm = Assembly::new(n, hessian);
        let mut potential = 0.0;
        for b in &self.bushings {
            potential += self.add_bushing(&mut asm, b);
        }
        if let Some(se) = &self.superelement {
            potential += self.add_superelement(&mut asm, se);
        }
        for s in &self.springs {
            let (xa, xb) = (self.place(&s.upper), self.place(&s.lower));
            let d = xb - xa;
            let length = d.length();
            let dir = d / length;
            let stretch = length - s.length;
            potential += -s.preload * length + 0.5 * s.rate * stretch * stretch;
            let de = -s.preload + s.rate * stretch;
            let h = outer(dir, dir) * s.rate + (DMat3::IDENTITY - outer(dir, dir)) * (de / length);
            asm.point_grad(s.lower.body, xb, dir * de);
            asm.point_grad(s.upper.body, xa, -dir * de);
            asm.point_pair(s.lower.body, xb, s.lower.body, xb, h);
            asm.point_pair(s.upper.body, xa, s.upper.body, xa, h);
            asm.point_pair_sym(s.lower.body, xb, s.upper.body, xa, -h);
        }
        if let Some(bar) = &self.bar {
            let (xl, xr) = (self.place(&bar.left), self.place(&bar.right));
            let diff = (xl.z - bar.left.at.z) - (xr.z - bar.right.at.z);
            potential += 0.5 * bar.rate * diff * diff;
            let zz = outer(DVec3::Z, DVec3::Z) * bar.rate;
            asm.point_grad(bar.left.body, xl, DVec3::Z * (bar.rate * diff));
            asm.point_grad(bar.right.body, xr, -DVec3::Z * (bar.rate * diff));
            asm.point_pair(bar.left.body, xl, bar.left.body, xl, zz);
            asm.point_pair(bar.right.body, xr, bar.right.body, xr, zz);
            asm.point_pair_sym(bar.left.body, xl, bar.right.body, xr, -zz);
        }
        for (at, force) in &self.point_loads {
            let x = self.place(at);
            asm.point_grad(at.body, x, -*force);
            potential -= force.dot(x);
        }
        for w in &self.wheels {
            // The loads: F at the contact patch as a force on the knuckle (no potential: it is
            // not conservative), −F_wc·wc and −M·ω (a constant moment has no second variation
            // in these coordinates).
            let f = DVec3::new(w.patch_force.x, w.patch_force.y, 0.0);
            if f != DVec3::ZERO {
                self.add_patch_load(&mut asm, w, f);
            }
            let knuckle = Body::Part(w.knuckle);
            let center = self.poses[w.knuckle].point(w.center);
            asm.point_grad(knuckle, center, -w.center_force);
            potential -= w.center_force.dot(center);
            asm.add_grad(knuckle, -w.moment, DVec3::ZERO);
        }
        let mut hessian = if hessian {
            DMatrix::zeros(n, n)
        } else {
            DMatrix::zeros(0, 0)
        };
        asm.scatter(1.0, &mut hessian);
        let mut lin = self.constraints(asm.gradient, hessian, m, asm.hessian);
        lin.potential = potential;
        lin
    }

    /// Constraint rows, their Jacobian and the multipliers' geometric stiffness.
    fn constraints(
        &self,
        gradient: DVector<f64>,
        hessian: DMatrix<f64>,
        m: usize,
        want_hessian: bool,
    ) -> Linearised {
        let n = 6 * self.parts();
        let mut rows = ConstraintRows {
            residual: DVector::zeros(m),
            jacobian: DMatrix::zeros(m, n),
            hessian,
            multipliers: &self.multipliers,
            row: 0,
            want_hessian,
        };
        for joint in &self.joints {
            match joint {
                Joint::Ball(a, b) => self.ball_rows(&mut rows, a, b),
                Joint::Rod(a, b, length) => self.rod_rows(&mut rows, a, b, *length),
                Joint::Hinge {
                    part,
                    side,
                    front,
                    rear,
                } => self.hinge_rows(&mut rows, *part, *side, *front, *rear),
                Joint::Parallel { rod, knuckle, axis } => {
                    self.parallel_rows(&mut rows, *rod, *knuckle, *axis)
                }
                Joint::StrutAxis {
                    top,
                    knuckle,
                    lower,
                    axis,
                } => self.strut_axis_rows(&mut rows, top, *knuckle, *lower, *axis),
            }
        }
        for w in &self.wheels {
            let mut s = rows.scratch();
            let z = self.patch_functional(&mut s, w, DVec3::Z);
            rows.push(z - w.pad_z, s);
        }
        Linearised {
            gradient,
            hessian: rows.hessian,
            residual: rows.residual,
            jacobian: rows.jacobian,
            potential: 0.0,
        }
    }

    /// A ball joint's three rows: the points' offset, component by component.
    fn ball_rows(&self, rows: &mut ConstraintRows, a: &Point, b: &Point) {
        let (xa, xb) = (self.place(a), self.place(b));
        for k in 0..3 {
            let e = DVec3::from_array(std::array::from_fn(|i| f64::from(i == k)));
            let mut s = rows.scratch();
            s.point_grad(b.body, xb, e);
            s.point_grad(a.body, xa, -e);
            rows.push((xb - xa)[k], s);
        }
    }

    /// A rod's row: its length's error, with the distance's Hessian (I − d̂d̂ᵀ)/l.
    fn rod_rows(&self, rows: &mut ConstraintRows, a: &Point, b: &Point, length: f64) {
        let (xa, xb) = (self.place(a), self.place(b));
        let d = xb - xa;
        let l = d.length();
        let dir = d / l;
        let h = (DMat3::IDENTITY - outer(dir, dir)) / l;
        let mut s = rows.scratch();
        s.point_grad(b.body, xb, dir);
        s.point_grad(a.body, xa, -dir);
        s.point_pair(b.body, xb, b.body, xb, h);
        s.point_pair(a.body, xa, a.body, xa, h);
        s.point_pair_sym(b.body, xb, a.body, xa, -h);
        rows.push(l - length, s);
    }

    /// A hinge's five rows: the front points coincide (3), the rear point stays on the pivot
    /// axis (2).
    fn hinge_rows(
        &self,
        rows: &mut ConstraintRows,
        part: usize,
        side: Body,
        front: DVec3,
        rear: DVec3,
    ) {
        let arm = Body::Part(part);
        let side_pose = self.pose(side);
        let here = |p: DVec3| self.poses[part].point(p);
        let there = |p: DVec3| side_pose.point(p);
        for k in 0..3 {
            let e = DVec3::from_array(std::array::from_fn(|i| f64::from(i == k)));
            let mut s = rows.scratch();
            s.point_grad(arm, here(front), e);
            s.point_grad(side, there(front), -e);
            rows.push((here(front) - there(front))[k], s);
        }
        // The rear point stays on the pivot axis: its offset from the side's rear point has no
        // component along the side-fixed normals n₁, n₂.
        let axis = (rear - front).normalize();
        let n1 = axis.any_orthonormal_vector();
        let n2 = axis.cross(n1);
        for n0 in [n1, n2] {
            let normal = side_pose.vector(n0);
            let offset = here(rear) - there(rear);
            let mut s = rows.scratch();
            s.point_grad(arm, here(rear), normal);
            s.point_grad(side, there(rear), -normal);
            // The side-fixed normal turns with the side: offset·δn.
            if let Body::Part(_) = side {
                s.add_grad(side, normal.cross(offset), DVec3::ZERO);
                s.add_block(side, 0, side, 0, second_variation(normal, offset));
                s.point_pair_vector(arm, here(rear), side, normal, DMat3::IDENTITY);
                s.point_pair_vector(side, there(rear), side, normal, -DMat3::IDENTITY);
            }
            rows.push(offset.dot(normal), s);
        }
    }

    /// Two parallel axes' two rows.
    ///
    /// f = u·w, u = R_rod a (the rod's axis), w = R_k nᵢ (a knuckle normal): ∂f/∂ω_rod = u × w,
    /// ∂f/∂ω_k = w × u; second variations S(u, w), S(w, u); cross term
    /// (ω_rod × u)·(ω_k × w) = ω_rodᵀ [u]×ᵀ[w]× ω_k.
    fn parallel_rows(&self, rows: &mut ConstraintRows, rod: usize, knuckle: usize, axis: DVec3) {
        let (r, k) = (Body::Part(rod), Body::Part(knuckle));
        let u = self.poses[rod].vector(axis);
        let n1 = axis.any_orthonormal_vector();
        let n2 = axis.cross(n1);
        for n0 in [n1, n2] {
            let w = self.poses[knuckle].vector(n0);
            let mut s = rows.scratch();
            s.add_grad(r, u.cross(w), DVec3::ZERO);
            s.add_grad(k, w.cross(u), DVec3::ZERO);
            s.add_block(r, 0, r, 0, second_variation(u, w));
            s.add_block(k, 0, k, 0, second_variation(w, u));
            let cross = skew(u).transpose() * skew(w);
            s.add_block(r, 0, k, 0, cross);
            s.add_block(k, 0, r, 0, cross.transpose());
            rows.push(u.dot(w), s);
        }
    }

    /// The strut axis's two rows: the top mount's offset from the axis has no component along
    /// the knuckle-fixed normals.
    fn strut_axis_rows(
        &self,
        rows: &mut ConstraintRows,
        top: &Point,
        knuckle: usize,
        lower: DVec3,
        axis: DVec3,
    ) {
        let k = Body::Part(knuckle);
        let pose = self.poses[knuckle];
        let t = self.place(top);
        let l = pose.point(lower);
        let n1 = axis.any_orthonormal_vector();
        let n2 = axis.cross(n1);
        for n0 in [n1, n2] {
            let n = pose.vector(n0);
            let offset = t - l;
            let mut s = rows.scratch();
            s.point_grad(top.body, t, n);
            s.point_grad(k, l, -n);
            s.add_grad(k, n.cross(offset), DVec3::ZERO);
            s.add_block(k, 0, k, 0, second_variation(n, offset));
            s.point_pair_vector(top.body, t, k, n, DMat3::IDENTITY);
            s.point_pair_vector(k, l, k, n, -DMat3::IDENTITY);
            rows.push(offset.dot(n), s);
        }
    }

    /// A bushing's energy, with its gradient and Hessian added (module docs of `bushing` math:
    /// the deflection as a function of the relative twist, see `relative_deflection`).
    fn add_bushing(&self, asm: &mut Assembly, b: &Bushing) -> f64 {
        let side = self.pose(b.side);
        let part = self.pose(b.part);
        let ri = side.rotation;
        // Relative rotation and the part's point in side coordinates.
        let r_rel = ri.transpose() * part.rotation;
        let xj = part.point(b.at);
        let z = ri.transpose() * xj;
        let q = ri.transpose() * side.translation;
        let d0 = z - q - b.at;
        // Translation: d(w,u) = exp(w) z − q + u − P; local e = Fᵀ d.
        let f = b.frame;
        let local = f.transpose() * d0;
        let mut energy = 0.0;
        let mut gd_local = DVec3::ZERO;
        let mut hd_local = DVec3::ZERO;
        for k in 0..3 {
            let (s, ds, e) = b.translational[k].eval(local[k]);
            energy += e;
            gd_local[k] = s;
            hd_local[k] = ds;
        }
        let gd = f * gd_local;
        let hd = f * DMat3::from_diagonal(hd_local) * f.transpose();
        let sz = skew(z);
        let g_w_t = z.cross(gd);
        let g_u = gd;
        // ∂d/∂w = −[z]×, ∂d/∂u = I, ½ w×(w×z) second order.
        let h_ww_t = sz.transpose() * hd * sz + second_variation(z, gd);
        let h_wu = sz * hd;
        let h_uu = hd;
        // Rotation: θ(w) = log(exp(w) R_rel) in side coordinates, local Fᵀθ: its Hessian by
        // jets; for the gradient alone (a chord step) the closed form ∂θ/∂w = J_l⁻¹(θ).
        let (rot_value, rot_grad, rot_hess) = if asm.hessian {
            let cols = [r_rel.x_axis, r_rel.y_axis, r_rel.z_axis];
            let theta = log_rotation(&mat_mul_const(&exp_rotation(), cols));
            let mut rot_energy = Jet::constant(0.0);
            for k in 0..3 {
                let axis = f.col(k);
                let local =
                    theta[0].scale(axis.x) + theta[1].scale(axis.y) + theta[2].scale(axis.z);
                let (s, ds, e) = b.rotational[k].eval(local.value);
                rot_energy = rot_energy + local.chain(e, s, ds);
            }
            (
                rot_energy.value,
                DVec3::from_array(rot_energy.grad),
                DMat3::from_cols_array_2d(&rot_energy.hess),
            )
        } else {
            let (theta, jacobian) = rotation_vector_and_jacobian(r_rel);
            let local = f.transpose() * theta;
            let mut value = 0.0;
            let mut dedtheta = DVec3::ZERO;
            for k in 0..3 {
                let (s, _, e) = b.rotational[k].eval(local[k]);
                value += e;
                dedtheta += f.col(k) * s;
            }
            (value, jacobian.transpose() * dedtheta, DMat3::ZERO)
        };
        energy += rot_value;
        let g_w = g_w_t + rot_grad;
        let h_ww = h_ww_t + rot_hess;
        // Map (w, u) = R_iᵀ(ω_j − ω_i, v_j − v_i) + second-order terms to both parts' twists.
        let (gw, gu) = (ri * g_w, ri * g_u);
        let rot = |m: DMat3| ri * m * ri.transpose();
        let (hww, hwu, huu) = (rot(h_ww), rot(h_wu), rot(h_uu));
        for (body, sign) in [(b.part, 1.0), (b.side, -1.0)] {
            asm.add_grad(body, gw * sign, gu * sign);
        }
        for (a, sa) in [(b.part, 1.0), (b.side, -1.0)] {
            for (c, sc) in [(b.part, 1.0), (b.side, -1.0)] {
                let s = sa * sc;
                asm.add_block(a, 0, c, 0, hww * s);
                asm.add_block(a, 0, c, 3, hwu * s);
                asm.add_block(a, 3, c, 0, hwu.transpose() * s);
                asm.add_block(a, 3, c, 3, huu * s);
            }
        }
        add_relative_second_order(asm, b.side, b.part, gw, gu);
        energy
    }

    /// The superelement's energy ½uᵀK_r u with its gradient and Hessian (the exact tangent:
    /// J_iᵀK_ij J_j between attachments, plus each attachment's second-order terms contracted
    /// with its elastic force, as for a bushing; [`Superelement`]).
    fn add_superelement(&self, asm: &mut Assembly, se: &Superelement) -> f64 {
        use nalgebra::{Matrix6, Vector6};
        let side = self.poses[se.reference];
        let ri = side.rotation;
        let q = ri.transpose() * side.translation;
        let n = se.parts.len();
        let mut u = DVector::zeros(6 * n);
        // Per attachment: z (its point in the reference frame), ∂θ/∂w and the θ jets' Hessians.
        let mut places = Vec::with_capacity(n);
        for (i, (&part, &at)) in se.parts.iter().zip(&se.points).enumerate() {
            let pose = self.poses[part];
            let z = ri.transpose() * pose.point(at);
            let d = z - q - at;
            let (theta, rates, hessians) =
                relative_rotation(ri.transpose() * pose.rotation, asm.hessian);
            for k in 0..3 {
                u[6 * i + k] = d[k];
                u[6 * i + 3 + k] = theta[k];
            }
            places.push((z, rates, hessians));
        }
        let force = &se.stiffness * &u;
        let energy = 0.5 * u.dot(&force);
        // J_i = ∂(d, θ)/∂(w, u): [[−[z]×, I], [∂θ/∂w, 0]].
        let jacobians: Vec<Matrix6<f64>> = places
            .iter()
            .map(|(z, rates, _)| attachment_jacobian(*z, *rates))
            .collect();
        let rot = |m: DMat3| ri * m * ri.transpose();
        let block = |m: &Matrix6<f64>, r: usize, c: usize| {
            let col = |k: usize| DVec3::new(m[(r, c + k)], m[(r + 1, c + k)], m[(r + 2, c + k)]);
            DMat3::from_cols(col(0), col(1), col(2))
        };
        for i in 0..n {
            let g = Vector6::from_iterator(force.rows(6 * i, 6).iter().copied());
            let (z, _, hessians) = &places[i];
            let grad = jacobians[i].transpose() * g;
            let gw = ri * DVec3::new(grad[0], grad[1], grad[2]);
            let gu = ri * DVec3::new(grad[3], grad[4], grad[5]);
            let part = Body::Part(se.parts[i]);
            let reference = Body::Part(se.reference);
            asm.add_grad(part, gw, gu);
            asm.add_grad(reference, -gw, -gu);
            if !asm.hessian {
                continue;
            }
            let gd = DVec3::new(g[0], g[1], g[2]);
            let geometric = second_variation(*z, gd)
                + hessians[0] * g[3]
                + hessians[1] * g[4]
                + hessians[2] * g[5];
            for j in 0..n {
                let kij = se.stiffness.fixed_view::<6, 6>(6 * i, 6 * j).into_owned();
                let mut h = jacobians[i].transpose() * kij * jacobians[j];
                if i == j {
                    for r in 0..3 {
                        for c in 0..3 {
                            h[(r, c)] += geometric.col(c)[r];
                        }
                    }
                }
                let blocks = [
                    (0, 0, rot(block(&h, 0, 0))),
                    (0, 3, rot(block(&h, 0, 3))),
                    (3, 0, rot(block(&h, 3, 0))),
                    (3, 3, rot(block(&h, 3, 3))),
                ];
                let other = Body::Part(se.parts[j]);
                for (a, sa) in [(part, 1.0), (reference, -1.0)] {
                    for (c, sc) in [(other, 1.0), (reference, -1.0)] {
                        for (ro, co, m) in &blocks {
                            asm.add_block(a, *ro, c, *co, *m * (sa * sc));
                        }
                    }
                }
            }
            add_relative_second_order(asm, reference, part, gw, gu);
        }
        energy
    }

    /// Newton to equilibrium from the current state.
    ///
    /// # Errors
    /// A singular system or no convergence in `max_iterations`.
    pub(crate) fn solve(&mut self, max_iterations: usize) -> Result<usize, EquilibriumError> {
        self.iterate(max_iterations, &mut None, true)
    }

    /// [`System::solve`], reusing the factored tangent of an earlier state while it still
    /// contracts the steps (the chord method: each step solves with the old factors, which is
    /// cheap; when a step shrinks by less than a third, or none is held, the tangent at the
    /// current state is factored again). The equilibrium found is the same: only the path to
    /// it differs. `factor` carries the factors from call to call.
    ///
    /// # Errors
    /// A singular system or no convergence in `max_iterations`.
    pub(crate) fn solve_reusing(
        &mut self,
        max_iterations: usize,
        factor: &mut Option<Factor>,
    ) -> Result<usize, EquilibriumError> {
        self.iterate(max_iterations, factor, false)
    }

    /// Newton (`newton`: fresh factors every step) or the chord method.
    fn iterate(
        &mut self,
        max_iterations: usize,
        factor: &mut Option<Factor>,
        newton: bool,
    ) -> Result<usize, EquilibriumError> {
        let n = 6 * self.parts();
        let m = self.rows();
        if self.multipliers.len() != m {
            self.multipliers = vec![0.0; m];
        }
        let mut last = f64::INFINITY;
        let mut last_step = f64::INFINITY;
        let mut before_last = f64::INFINITY;
        let mut chord_steps = 0;
        let mut refactor = factor.as_ref().is_none_or(|f| f.size != n + m);
        for iteration in 0..max_iterations {
            let lin = self.linearise_with(refactor);
            let lambda = DVector::from_vec(self.multipliers.clone());
            let force = &lin.gradient + lin.jacobian.tr_mul(&lambda);
            let force_norm = force.amax();
            let residual_norm = lin.residual.amax();
            last = force_norm;
            // Converged: the constraints hold, and the forces balance to 1e-7 N, or (with very
            // stiff elements, where a rounding of the positions is already a large force) the
            // last step moved nothing by more than 1e-11 m or rad. Chord steps shrink
            // geometrically, by ρ = last/before each: where two have, the step that would come
            // next (ρ·last) is the test, one linearisation and solve sooner.
            let next_step = if chord_steps >= 2 {
                last_step * last_step / before_last
            } else {
                f64::INFINITY
            };
            let converged = residual_norm < 1e-12 && (force_norm < 1e-7 || last_step < 1e-11)
                || residual_norm < 1e-10 && last_step < 1e-9 && next_step < 1e-11;
            if iteration > 0 && converged {
                return Ok(iteration);
            }
            if refactor {
                *factor = Some(Factor::new(&lin, n, m)?);
            }
            // Fresh factors: Newton's step for (ξ, λ), with the multipliers themselves as
            // unknowns (−∇φ, −Φ). Old factors: the chord step on the same equations, in the
            // increment form −(∇φ + Gᵀλ, Φ).
            let fresh = refactor;
            let mut rhs = DVector::zeros(n + m);
            if fresh {
                rhs.rows_mut(0, n).copy_from(&(-&lin.gradient));
            } else {
                rhs.rows_mut(0, n).copy_from(&(-&force));
            }
            rhs.rows_mut(n, m).copy_from(&(-&lin.residual));
            let solution = factor
                .as_ref()
                .and_then(|f| f.lu.solve(&rhs))
                .filter(|x| x.iter().all(|v| v.is_finite()));
            let Some(solution) = solution else {
                if refactor {
                    return Err(EquilibriumError::Singular);
                }
                // The old factors no longer serve: factor here and take the step again.
                *factor = None;
                refactor = true;
                continue;
            };
            let step = solution.rows(0, n).amax();
            // An old tangent must at least shrink the steps threefold, or it is renewed.
            refactor = newton || (!fresh && step > last_step / 3.0);
            chord_steps = if fresh { 0 } else { chord_steps + 1 };
            before_last = last_step;
            last_step = step;
            self.displace(&solution, !fresh);
        }
        Err(EquilibriumError::NoConvergence(max_iterations, last))
    }
}

impl System {
    /// Moves every part by its twist in `x` (6 per part, then the multipliers): the
    /// multipliers are added to (`increment`) or replaced.
    pub(crate) fn displace(&mut self, x: &DVector<f64>, increment: bool) {
        let n = 6 * self.parts();
        for (i, pose) in self.poses.iter_mut().enumerate() {
            let twist = crate::kinematics::Twist {
                omega: DVec3::new(x[6 * i], x[6 * i + 1], x[6 * i + 2]),
                velocity_at_origin: DVec3::new(x[6 * i + 3], x[6 * i + 4], x[6 * i + 5]),
            };
            *pose = pose.displaced(&twist);
        }
        for (lambda, d) in self
            .multipliers
            .iter_mut()
            .zip(x.rows(n, x.len() - n).iter())
        {
            *lambda = if increment { *lambda + d } else { *d };
        }
    }
}

/// The factored tangent (KKT) matrix of a linearised state.
pub(crate) struct Factor {
    lu: nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
    size: usize,
}

impl Factor {
    /// The tangent of `system`'s state, factored.
    ///
    /// # Errors
    /// A singular tangent.
    pub(crate) fn at(system: &System) -> Result<Factor, EquilibriumError> {
        let lin = system.linearise();
        Factor::new(&lin, lin.gradient.len(), lin.residual.len())
    }

    /// The tangent's solution for a right-hand side (forces, then constraint rows).
    pub(crate) fn solve(&self, rhs: &DVector<f64>) -> Option<DVector<f64>> {
        self.lu
            .solve(rhs)
            .filter(|x| x.iter().all(|v| v.is_finite()))
    }

    /// The solution of `system`'s own tangent for `rhs`, by iterative refinement on these
    /// (older) factors: x ← x + F⁻¹(b − K x), with K the tangent at the state now. It converges
    /// as the chord steps do, by the factors' closeness, until a correction is below 1e-10 of
    /// the solution (the residual itself stalls at K's rounding, |K||x|ε); where the factors
    /// are too far off for that (a correction that does not shrink, or 30 rounds), the state's
    /// tangent is factored and solved afresh. The same solution as
    /// [`Factor::at`]`(system).solve(rhs)`, for a product and a solve a round instead of a
    /// factorisation.
    pub(crate) fn solve_at(&self, system: &System, rhs: &DVector<f64>) -> Option<DVector<f64>> {
        let lin = system.linearise();
        let (n, m) = (lin.gradient.len(), lin.residual.len());
        if let Some(x) = (self.size == n + m)
            .then(|| self.refined(&kkt_matrix(&lin, n, m), rhs))
            .flatten()
        {
            return Some(x);
        }
        Factor::new(&lin, n, m).ok()?.solve(rhs)
    }

    /// [`Factor::solve_at`]'s refinement against `kkt`; `None` where it does not converge.
    fn refined(&self, kkt: &DMatrix<f64>, rhs: &DVector<f64>) -> Option<DVector<f64>> {
        let mut x = self.solve(rhs)?;
        let mut last = f64::INFINITY;
        for _ in 0..30 {
            let correction = self.solve(&(rhs - kkt * &x))?;
            let size = correction.amax();
            if size >= last {
                return None;
            }
            x += &correction;
            if size <= 1e-10 * x.amax() {
                return Some(x);
            }
            last = size;
        }
        None
    }

    fn new(lin: &Linearised, n: usize, m: usize) -> Result<Factor, EquilibriumError> {
        let lu = kkt_matrix(lin, n, m).lu();
        if !lu.is_invertible() {
            return Err(EquilibriumError::Singular);
        }
        Ok(Factor { lu, size: n + m })
    }
}

/// The tangent (KKT) matrix of a linearised state: ∇²L and Gᵀ over G and 0.
fn kkt_matrix(lin: &Linearised, n: usize, m: usize) -> DMatrix<f64> {
    let mut kkt = DMatrix::zeros(n + m, n + m);
    kkt.view_mut((0, 0), (n, n)).copy_from(&lin.hessian);
    kkt.view_mut((0, n), (n, m))
        .copy_from(&lin.jacobian.transpose());
    kkt.view_mut((n, 0), (m, n)).copy_from(&lin.jacobian);
    kkt
}

impl Assembly {
    /// The cross term between a part point x (on `a`) and a part-fixed direction n (on `b`,
    /// turning as δn = ω_b × n) of a function whose mixed second derivative ∂²f/∂x∂n is `h`:
    /// adds Bₐᵀ h [−[n]× | 0] and its transpose.
    fn point_pair_vector(&mut self, a: Body, xa: DVec3, b: Body, n: DVec3, h: DMat3) {
        let sa = skew(xa);
        let sn = skew(n);
        let ab_w = sa * h * sn.transpose();
        let ab_v = h * sn.transpose();
        self.add_block(a, 0, b, 0, ab_w);
        self.add_block(a, 3, b, 0, ab_v);
        self.add_block(b, 0, a, 0, ab_w.transpose());
        self.add_block(b, 0, a, 3, ab_v.transpose());
    }
}

/// The rotation vector θ of R and ∂θ/∂w of log(exp([w]×) R) at w = 0, the inverse of the left
/// Jacobian of SO(3) (Barfoot, "State Estimation for Robotics", 2017, §7.1.5):
///
/// ```text
/// J_l⁻¹(θ) = I − ½[θ]× + (1/φ² − (1 + cos φ)/(2 φ sin φ)) [θ]×²,   φ = |θ|
/// ```
/// (the coefficient's series 1/12 + φ²/720 below φ = 1e-3).
pub(crate) fn rotation_vector_and_jacobian(r: DMat3) -> (DVec3, DMat3) {
    let cos_phi = ((r.x_axis.x + r.y_axis.y + r.z_axis.z - 1.0) * 0.5).clamp(-1.0, 1.0);
    let phi = cos_phi.acos();
    let vee = DVec3::new(
        r.y_axis.z - r.z_axis.y,
        r.z_axis.x - r.x_axis.z,
        r.x_axis.y - r.y_axis.x,
    );
    let (theta, c) = if phi < 1e-3 {
        let phi2 = phi * phi;
        (vee * (0.5 * (1.0 + phi2 / 6.0)), 1.0 / 12.0 + phi2 / 720.0)
    } else {
        (
            vee * (phi / (2.0 * phi.sin())),
            1.0 / (phi * phi) - (1.0 + cos_phi) / (2.0 * phi * phi.sin()),
        )
    };
    let k = skew(theta);
    (theta, DMat3::IDENTITY - k * 0.5 + k * k * c)
}

/// The second-order terms of a relative twist (w, u) = R_iᵀ(ω_j − ω_i, v_j − v_i) + …
/// between `side` (i) and `part` (j), w₂ = −½ R_iᵀ(ω_i × ω_j), u₂ = −R_iᵀ(ω_i × (v_j − v_i)),
/// contracted with the energy's gradient (gw, gu) in vehicle axes.
fn add_relative_second_order(asm: &mut Assembly, side: Body, part: Body, gw: DVec3, gu: DVec3) {
    let (skw, sku) = (skew(gw), skew(gu));
    asm.add_block(side, 0, part, 0, skw * 0.5);
    asm.add_block(part, 0, side, 0, skw.transpose() * 0.5);
    asm.add_block(side, 0, part, 3, sku);
    asm.add_block(part, 3, side, 0, sku.transpose());
    asm.add_block(side, 0, side, 3, -sku);
    asm.add_block(side, 3, side, 0, -sku.transpose());
}

fn outer(a: DVec3, b: DVec3) -> DMat3 {
    DMat3::from_cols(a * b.x, a * b.y, a * b.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn linear(k: [f64; 3]) -> [Stiffness; 3] {
        k.map(Stiffness::Linear)
    }

    fn empty(parts: usize) -> System {
        System::empty(parts)
    }

    fn bushing(
        side: Body,
        part: Body,
        at: DVec3,
        frame: DMat3,
        t: [f64; 3],
        r: [f64; 3],
    ) -> Bushing {
        Bushing {
            side,
            part,
            at,
            frame,
            translational: linear(t),
            rotational: linear(r),
        }
    }

    #[test]
    fn one_bushing_deflects_by_force_over_stiffness_in_its_own_frame() {
        // A part on one bushing whose frame is turned 30° about Z; a force along the bushing's
        // x axis at the bushing point: d = F / k_x along x_b, nothing else.
        let frame = DMat3::from_rotation_z(std::f64::consts::FRAC_PI_6);
        let at = DVec3::new(0.2, 0.5, 0.3);
        let mut s = empty(1);
        s.bushings.push(bushing(
            Body::Ground,
            Body::Part(0),
            at,
            frame,
            [2e6, 5e6, 8e6],
            [1e4, 2e4, 3e4],
        ));
        let force = frame.x_axis * 1500.0;
        s.point_loads.push((
            Point {
                body: Body::Part(0),
                at,
            },
            force,
        ));
        s.solve(20).expect("equilibrium");
        let moved = s.poses[0].point(at) - at;
        assert!(
            (moved - frame.x_axis * (1500.0 / 2e6)).length() < 1e-12,
            "{moved}"
        );
        // A moment about z_b through a lever: a couple of forces ±F 0.1 m apart along y_b.
        let mut s = empty(1);
        s.bushings.push(bushing(
            Body::Ground,
            Body::Part(0),
            at,
            frame,
            [2e6, 5e6, 8e6],
            [1e4, 2e4, 3e4],
        ));
        let lever = frame.x_axis * 0.05;
        let f = frame.y_axis * 200.0;
        s.point_loads.push((
            Point {
                body: Body::Part(0),
                at: at + lever,
            },
            f,
        ));
        s.point_loads.push((
            Point {
                body: Body::Part(0),
                at: at - lever,
            },
            -f,
        ));
        s.solve(30).expect("equilibrium");
        // Torque 200 × 0.1 = 20 N·m about z_b: θ = 20 / 3e4 rad exactly (the couple turns with
        // the part but stays a pure moment of 20 N·m about z_b: the law is linear in θ).
        let r = s.poses[0].rotation;
        let turned = r * frame.x_axis;
        let angle = turned.dot(frame.y_axis).atan2(turned.dot(frame.x_axis));
        // The couple's arms turn with the part, so the moment is F·0.1·cos θ: solve θ by hand.
        let mut theta = 0.0;
        for _ in 0..50 {
            theta = 20.0 * f64::cos(theta) / 3e4;
        }
        assert!((angle - theta).abs() < 1e-12, "{angle} vs {theta}");
    }

    #[test]
    fn the_closed_form_rotation_jacobian_is_the_jets_gradient() {
        for (axis, angle) in [
            (DVec3::new(0.2, -0.7, 0.4), 0.3),
            (DVec3::new(1.0, 0.0, 0.1), 2e-4),
            (DVec3::Z, 0.0),
            (DVec3::new(-0.3, 0.2, 0.9), 1.2),
        ] {
            let r = DMat3::from_axis_angle(axis.normalize(), angle);
            let (theta, jacobian) = rotation_vector_and_jacobian(r);
            let jets = log_rotation(&mat_mul_const(
                &exp_rotation(),
                [r.x_axis, r.y_axis, r.z_axis],
            ));
            for k in 0..3 {
                assert!((theta[k] - jets[k].value).abs() < 1e-14);
                for i in 0..3 {
                    assert!(
                        (jacobian.row(k)[i] - jets[k].grad[i]).abs() < 1e-12,
                        "{angle} {k} {i}"
                    );
                }
            }
        }
    }

    #[test]
    fn bushings_in_series_and_in_parallel_add_as_springs_do() {
        let at = DVec3::new(0.0, 0.4, 0.2);
        let load = DVec3::new(0.0, 0.0, 900.0);
        // Series: ground –k1– part 0 –k2– part 1, load on part 1: δ = F (1/k1 + 1/k2).
        let mut s = empty(2);
        s.bushings.push(bushing(
            Body::Ground,
            Body::Part(0),
            at,
            DMat3::IDENTITY,
            [1e6, 1e6, 3e5],
            [1e5; 3],
        ));
        s.bushings.push(bushing(
            Body::Part(0),
            Body::Part(1),
            at,
            DMat3::IDENTITY,
            [1e6, 1e6, 6e5],
            [1e5; 3],
        ));
        s.point_loads.push((
            Point {
                body: Body::Part(1),
                at,
            },
            load,
        ));
        s.solve(20).expect("equilibrium");
        let dz = s.poses[1].point(at).z - at.z;
        assert!((dz - 900.0 * (1.0 / 3e5 + 1.0 / 6e5)).abs() < 1e-12, "{dz}");
        // Parallel: two bushings from the ground to one part at the same point: k1 + k2.
        let mut s = empty(1);
        s.bushings.push(bushing(
            Body::Ground,
            Body::Part(0),
            at,
            DMat3::IDENTITY,
            [1e6, 1e6, 3e5],
            [1e5; 3],
        ));
        s.bushings.push(bushing(
            Body::Ground,
            Body::Part(0),
            at,
            DMat3::IDENTITY,
            [1e6, 1e6, 6e5],
            [1e5; 3],
        ));
        s.point_loads.push((
            Point {
                body: Body::Part(0),
                at,
            },
            load,
        ));
        s.solve(20).expect("equilibrium");
        let dz = s.poses[0].point(at).z - at.z;
        assert!((dz - 900.0 / 9e5).abs() < 1e-12, "{dz}");
    }

    #[test]
    fn a_piecewise_curve_is_followed_and_mirrored() {
        let curve = Stiffness::Curve(vec![(0.0, 0.0), (0.002, 900.0), (0.006, 20_000.0)]);
        let (s1, k1, e1) = curve.eval(0.001);
        assert!((s1 - 450.0).abs() < 1e-9 && (k1 - 450_000.0).abs() < 1e-6);
        assert!((e1 - 0.5 * 450.0 * 0.001).abs() < 1e-12);
        let (s2, k2, e2) = curve.eval(-0.004);
        let slope = (20_000.0 - 900.0) / 0.004;
        assert!((s2 + 900.0 + slope * 0.002).abs() < 1e-9 && (k2 - slope).abs() < 1e-6);
        let expected = 0.5 * 900.0 * 0.002 + 0.5 * (900.0 + 900.0 + slope * 0.002) * 0.002;
        assert!((e2 - expected).abs() < 1e-12, "{e2} vs {expected}");
    }

    /// The Lagrangian φ + λ·Φ after displacing every part by ξ.
    /// ∂f/∂x_i at 0 by central differences (tests only: the code's derivatives are exact).
    fn central_difference(f: &dyn Fn(&[f64]) -> f64, n: usize, i: usize, h: f64) -> f64 {
        let mut e = vec![0.0; n];
        e[i] = h;
        let minus: Vec<f64> = e.iter().map(|x| -x).collect();
        (f(&e) - f(&minus)) / (2.0 * h)
    }

    /// ∂²f/∂x_i∂x_j at 0 by the four-point difference.
    fn mixed_difference(f: &dyn Fn(&[f64]) -> f64, n: usize, i: usize, j: usize, h: f64) -> f64 {
        let at = |si: f64, sj: f64| {
            let mut e = vec![0.0; n];
            e[i] += si * h;
            e[j] += sj * h;
            f(&e)
        };
        (at(1.0, 1.0) - at(1.0, -1.0) - at(-1.0, 1.0) + at(-1.0, -1.0)) / (4.0 * h * h)
    }

    fn lagrangian(s: &System, xi: &[f64]) -> f64 {
        let mut moved = s.clone();
        for (i, pose) in moved.poses.iter_mut().enumerate() {
            let twist = crate::kinematics::Twist {
                omega: DVec3::new(xi[6 * i], xi[6 * i + 1], xi[6 * i + 2]),
                velocity_at_origin: DVec3::new(xi[6 * i + 3], xi[6 * i + 4], xi[6 * i + 5]),
            };
            *pose = pose.displaced(&twist);
        }
        let lin = moved.linearise();
        lin.potential
            + lin
                .residual
                .iter()
                .zip(&s.multipliers)
                .map(|(r, l)| r * l)
                .sum::<f64>()
    }

    /// Three parts, off equilibrium once posed: a bushing with a turned frame and a curve, a
    /// second bushing between the parts, a spring, a ball joint, a rod, a hinge, a strut axis
    /// and a wheel with its pad and loads.
    fn every_kind_of_element() -> System {
        let frame = DMat3::from_euler(glam::EulerRot::XYZ, 0.3, -0.2, 0.5);
        let mut s = empty(3);
        s.bushings.push(Bushing {
            side: Body::Ground,
            part: Body::Part(0),
            at: DVec3::new(0.1, 0.3, 0.2),
            frame,
            translational: [
                Stiffness::Curve(vec![(0.0, 0.0), (0.001, 2000.0), (0.01, 60_000.0)]),
                Stiffness::Linear(4e6),
                Stiffness::Linear(3e6),
            ],
            rotational: linear([30.0, 500.0, 700.0]),
        });
        s.bushings.push(bushing(
            Body::Part(0),
            Body::Part(1),
            DVec3::new(0.3, 0.6, 0.25),
            frame.transpose(),
            [1e6, 2e6, 3e6],
            [100.0, 200.0, 300.0],
        ));
        s.springs.push(Spring {
            upper: Point {
                body: Body::Ground,
                at: DVec3::new(0.0, 0.5, 0.6),
            },
            lower: Point {
                body: Body::Part(1),
                at: DVec3::new(0.02, 0.62, 0.15),
            },
            rate: 3e4,
            preload: 2500.0,
            length: 0.47,
        });
        s.joints.push(Joint::Ball(
            Point {
                body: Body::Part(1),
                at: DVec3::new(0.0, 0.7, 0.1),
            },
            Point {
                body: Body::Part(2),
                at: DVec3::new(0.0, 0.7, 0.1),
            },
        ));
        s.joints.push(Joint::Rod(
            Point {
                body: Body::Part(0),
                at: DVec3::new(-0.15, 0.35, 0.2),
            },
            Point {
                body: Body::Part(2),
                at: DVec3::new(-0.14, 0.73, 0.18),
            },
            0.381,
        ));
        s.joints.push(Joint::Hinge {
            part: 1,
            side: Body::Part(0),
            front: DVec3::new(0.2, 0.35, 0.1),
            rear: DVec3::new(-0.2, 0.36, 0.12),
        });
        s.joints.push(Joint::Parallel {
            rod: 0,
            knuckle: 2,
            axis: DVec3::new(0.05, -0.1, 1.0).normalize(),
        });
        s.joints.push(Joint::StrutAxis {
            top: Point {
                body: Body::Part(0),
                at: DVec3::new(0.02, 0.6, 0.7),
            },
            knuckle: 2,
            lower: DVec3::new(0.0, 0.68, 0.3),
            axis: DVec3::new(0.02, -0.1, 1.0).normalize(),
        });
        s.wheels.push(Wheel {
            knuckle: 2,
            center: DVec3::new(0.0, 0.78, 0.3),
            spin: DVec3::new(0.01, 0.99, -0.02).normalize(),
            radius: 0.3,
            pad_z: 0.001,
            // A force at the contact patch has no potential (it is not conservative: see
            // `a_braking_force_at_the_patch_turns_the_knuckle_by_its_brake_torque`), so the
            // Lagrangian leaves it out.
            patch_force: DVec3::ZERO,
            center_force: DVec3::new(300.0, 0.0, 0.0),
            // A constant moment has no potential (its work depends on the path): its share of
            // the gradient is −M, with no second variation; checked on its own below.
            moment: DVec3::ZERO,
            inboard_brakes: false,
        });
        s
    }

    #[test]
    fn the_tangent_stiffness_is_the_second_difference_of_the_lagrangian() {
        // Every kind of element, off equilibrium, every multiplier non-zero.
        let mut s = every_kind_of_element();
        // Off the design position, every part turned and moved a little.
        for (i, pose) in s.poses.iter_mut().enumerate() {
            let k = i as f64 + 1.0;
            *pose = pose.displaced(&crate::kinematics::Twist {
                omega: DVec3::new(0.01 * k, -0.02, 0.015 * k),
                velocity_at_origin: DVec3::new(0.002, -0.001 * k, 0.003),
            });
        }
        s.multipliers = (0..s.rows()).map(|r| 100.0 + 37.0 * r as f64).collect();
        let lin = s.linearise();
        let n = 18;
        let h = 1e-4;
        let at = |xi: &[f64]| lagrangian(&s, xi);
        let lambda = nalgebra::DVector::from_vec(s.multipliers.clone());
        let gradient = &lin.gradient + lin.jacobian.transpose() * lambda;
        let mut worst: f64 = 0.0;
        for i in 0..n {
            let g = central_difference(&at, n, i, h);
            assert!(
                (gradient[i] - g).abs() < 1e-4 * (1.0 + g.abs()),
                "gradient {i}: {} vs {g}",
                gradient[i]
            );
            for j in 0..n {
                let fd = mixed_difference(&at, n, i, j, h);
                let k = lin.hessian[(i, j)];
                worst = worst.max((k - fd).abs() / (1.0 + fd.abs()));
                assert!(
                    (k - fd).abs() < 1e-4 * (1.0 + fd.abs()),
                    "K[{i}][{j}] = {k}, difference {fd}"
                );
            }
        }
        assert!(worst < 1e-4, "{worst}");
        let mut with_moment = s.clone();
        with_moment.wheels[0].moment = DVec3::new(10.0, -20.0, 120.0);
        let moved = with_moment.linearise();
        for k in 0..3 {
            let expected = lin.gradient[12 + k] - with_moment.wheels[0].moment[k];
            assert!((moved.gradient[12 + k] - expected).abs() < 1e-9);
        }
        assert_eq!(moved.hessian, lin.hessian);
    }

    /// A knuckle on one bushing at its wheel centre, the pad under its patch: a braking force
    /// F at the patch, R below the centre, is a force F at the centre and the brake torque
    /// R·F about the spin axis (docs/definitions.md "Compliance and K&C"): the knuckle turns by R·F/k_ry and
    /// the centre moves by F/k_x. Inboard brakes react that torque in the body: no turn.
    /// Three parts: the reference and two attachments, a coupled symmetric 12×12 stiffness.
    fn superelement_system() -> System {
        let mut s = empty(3);
        let k = DMatrix::from_fn(12, 12, |r, c| {
            let (a, b) = (r.min(c) as f64, r.max(c) as f64);
            let scale = if r < 3 || (6..9).contains(&r) {
                1e6
            } else {
                1e3
            };
            let scale = scale
                * if c < 3 || (6..9).contains(&c) {
                    1.0
                } else {
                    1e-3
                };
            if r == c {
                scale * 10.0 * (1.0 + a)
            } else {
                scale * (0.3 * (a - b).sin() + 0.1 * a)
            }
        });
        s.superelement = Some(Superelement {
            reference: 0,
            parts: vec![1, 2],
            points: vec![DVec3::new(0.2, 0.4, 0.1), DVec3::new(-0.3, 0.35, 0.2)],
            stiffness: k,
        });
        s
    }

    #[test]
    fn the_superelements_tangent_is_the_second_difference_of_its_energy() {
        let mut s = superelement_system();
        for (i, pose) in s.poses.iter_mut().enumerate() {
            let k = i as f64 + 1.0;
            *pose = pose.displaced(&crate::kinematics::Twist {
                omega: DVec3::new(0.01 * k, -0.02 * k, 0.03),
                velocity_at_origin: DVec3::new(0.002 * k, -0.001, 0.003 * k),
            });
        }
        let lin = s.linearise();
        let chord = s.linearise_with(false);
        assert!((&lin.gradient - &chord.gradient).amax() < 1e-9 * lin.gradient.amax());
        let n = 18;
        let h = 1e-5;
        let at = |xi: &[f64]| lagrangian(&s, xi);
        for i in 0..n {
            let g = central_difference(&at, n, i, h);
            assert!(
                (lin.gradient[i] - g).abs() < 1e-5 * (1.0 + lin.gradient.amax()),
                "gradient {i}: {} vs {g}",
                lin.gradient[i]
            );
            for j in 0..n {
                let fd = mixed_difference(&at, n, i, j, h);
                let k = lin.hessian[(i, j)];
                assert!(
                    (k - fd).abs() < 1e-4 * (1.0 + lin.hessian.amax()),
                    "K[{i}][{j}] = {k}, difference {fd}"
                );
            }
        }
    }

    /// The tangent of a moved state solved by refinement on the factors of the first equals its
    /// own factorisation's solution; from factors of another size it is that factorisation.
    #[test]
    fn a_tangent_refined_on_older_factors_is_the_states_own_solution() {
        // The reference part held to the ground by a bushing of `scale` times these rates.
        let held = |scale: f64| {
            let mut s = superelement_system();
            s.bushings.push(bushing(
                Body::Ground,
                Body::Part(0),
                DVec3::new(0.1, 0.3, 0.2),
                DMat3::IDENTITY,
                [3e6, 4e6, 5e6].map(|k| k * scale),
                [2e4, 3e4, 4e4].map(|k| k * scale),
            ));
            s
        };
        let mut s = held(1.0);
        let old = Factor::at(&s).expect("factors");
        // Factors of a far softer system: a refinement on them would diverge.
        let far = Factor::at(&held(1e-3)).expect("factors");
        for (i, pose) in s.poses.iter_mut().enumerate() {
            let k = i as f64 + 1.0;
            *pose = pose.displaced(&crate::kinematics::Twist {
                omega: DVec3::new(0.02 * k, -0.01, 0.015 * k),
                velocity_at_origin: DVec3::new(0.001, -0.002 * k, 0.001 * k),
            });
        }
        let rhs = DVector::from_fn(18, |r, _| {
            ((r * 7 % 5) as f64 - 2.0) * 10f64.powi(r as i32 % 3)
        });
        let own = Factor::at(&s)
            .expect("factors")
            .solve(&rhs)
            .expect("solves");
        let refined = old.solve_at(&s, &rhs).expect("solves");
        assert!(
            (&refined - &own).amax() < 1e-9 * own.amax(),
            "{refined} vs {own}"
        );
        assert!((&old.solve(&rhs).expect("solves") - &own).amax() > 1e-4 * own.amax());
        let mut one = empty(1);
        one.bushings.push(s.bushings[0].clone());
        let other = Factor::at(&one).expect("factors");
        let fresh = other.solve_at(&s, &rhs).expect("solves");
        assert!((&fresh - &own).amax() < 1e-12 * own.amax());
        // From the softer system's factors the refinement is given up and the state factored.
        let fallback = far.solve_at(&s, &rhs).expect("solves");
        assert!((&fallback - &own).amax() < 1e-9 * own.amax());
    }

    #[test]
    fn a_rigid_motion_of_the_superelement_strains_nothing() {
        let mut s = superelement_system();
        let big = crate::kinematics::Twist {
            omega: DVec3::new(0.4, -0.3, 0.9),
            velocity_at_origin: DVec3::new(0.2, -0.1, 0.3),
        };
        for pose in &mut s.poses {
            *pose = pose.displaced(&big);
        }
        let lin = s.linearise();
        assert!(lin.potential.abs() < 1e-12, "{}", lin.potential);
        assert!(lin.gradient.amax() < 1e-6, "{}", lin.gradient.amax());
    }

    #[test]
    fn a_braking_force_at_the_patch_turns_the_knuckle_by_its_brake_torque() {
        let center = DVec3::new(0.0, 0.8, 0.3);
        let (k_x, k_ry, radius, force) = (1e6, 2e5, 0.3, -1000.0);
        for inboard in [false, true] {
            let mut s = empty(1);
            s.bushings.push(bushing(
                Body::Ground,
                Body::Part(0),
                center,
                DMat3::IDENTITY,
                [k_x, 2e6, 3e6],
                [1e5, k_ry, 3e5],
            ));
            s.wheels.push(Wheel {
                knuckle: 0,
                center,
                spin: DVec3::Y,
                radius,
                pad_z: 0.0,
                patch_force: DVec3::new(force, 0.0, 0.0),
                center_force: DVec3::ZERO,
                moment: DVec3::ZERO,
                inboard_brakes: inboard,
            });
            let iterations = s.solve(25).expect("equilibrium");
            assert!(iterations < 8, "{iterations} iterations");
            let pose = s.poses[0];
            let turn = pose.rotation.to_euler(glam::EulerRot::YXZ).0;
            let moved = pose.point(center) - center;
            let expected = if inboard { 0.0 } else { radius * -force / k_ry };
            assert!(
                (turn - expected).abs() < 1e-3 * (radius * force / k_ry).abs(),
                "{turn}"
            );
            assert!(
                (moved.x - force / k_x).abs() < 1e-3 * (force / k_x).abs(),
                "{moved}"
            );
        }
    }

    #[test]
    fn residuals_in_messages_are_never_zero_in_e_notation() {
        assert_eq!(Residual(0.0).to_string(), "0");
        assert_eq!(Residual(12.3456).to_string(), "12.346");
        assert_eq!(Residual(3.2e-5).to_string(), "3.20e-5");
        let e = EquilibriumError::NotSettled {
            steps: 30,
            load: 4200.0,
            off: 0.0,
        };
        assert!(e.to_string().contains("(still 0 N off)"), "{e}");
    }
}
