//! A subframe frame's natural frequencies and mode shapes (docs/definitions.md "Flexible
//! subframe", Modes): the frame with every member split into 8 elements, consistent mass,
//! free-free (its six rigid modes left out) or on its mount bushings with the body fixed.
//!
//! K φ = λ M φ is solved by shift-invert Lanczos in the M inner product with full
//! reorthogonalisation (Ericsson & Ruhe, "The spectral transformation Lanczos method", Math.
//! Comp. 35, 1980): the operator (K − σM)⁻¹M with σ below every eigenvalue, whose largest
//! eigenvalues θ = 1/(λ − σ) are the frame's lowest modes. K − σM is factored by the frame's own
//! structure: each member's 7 interior nodes (a 42-dof block) eliminated onto its two end nodes,
//! the Schur complement on the frame's nodes factored densely, so a 50-member frame's 2 300 dof
//! cost a few hundred small Cholesky factors rather than one dense one.

use glam::{DMat3, DVec3};
use nalgebra::{Cholesky, DMatrix, DVector, Dyn};

use super::frame::{FrameModel, Mesh};

/// Elements per member for the modes.
pub const MODE_SPLIT: usize = 8;

/// A stiffness of 6 dof at a frame node (a mount bushing to the fixed body), vehicle axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NodeSpring {
    pub node: usize,
    /// [[K_tt, K_tr], [K_rt, K_rr]] as 3×3 blocks.
    pub translational: DMat3,
    pub rotational: DMat3,
}

/// One mode: its frequency and its shape at every mesh node (translation, rotation), scaled
/// so the largest translation is 1.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    pub frequency_hz: f64,
    pub shape: Vec<(DVec3, DVec3)>,
}

/// Why the modes could not be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModesError {
    #[error("the frame's stiffness cannot be factored (a mechanism or a non-physical section)")]
    Singular,
}

/// The lowest `count` modes of `frame` (free-free: after its six rigid ones; with `springs`:
/// mounted), and the mesh their shapes refer to.
///
/// # Errors
/// A stiffness that cannot be factored.
pub fn modes(
    frame: &FrameModel,
    springs: &[NodeSpring],
    count: usize,
) -> Result<(Vec<Mode>, Mesh), ModesError> {
    let mesh = frame.mesh(MODE_SPLIT);
    let problem = Structured::new(frame, &mesh, springs, SHIFT)?;
    let rigid = if springs.is_empty() { 6 } else { 0 };
    let pairs = lanczos(&problem, count + rigid)?;
    let modes = pairs
        .into_iter()
        .skip(rigid)
        .take(count)
        .map(|(lambda, x)| {
            let shape: Vec<(DVec3, DVec3)> = (0..mesh.positions.len())
                .map(|i| {
                    let at = problem.dof(i);
                    (
                        DVec3::new(x[at], x[at + 1], x[at + 2]),
                        DVec3::new(x[at + 3], x[at + 4], x[at + 5]),
                    )
                })
                .collect();
            let largest = shape
                .iter()
                .map(|(t, _)| t.length())
                .fold(0.0, f64::max)
                .max(1e-300);
            Mode {
                frequency_hz: lambda.max(0.0).sqrt() / std::f64::consts::TAU,
                shape: shape
                    .into_iter()
                    .map(|(t, r)| (t / largest, r / largest))
                    .collect(),
            }
        })
        .collect();
    Ok((modes, mesh))
}

/// The shift σ = −(2π·10 Hz)² (1/s²): below every eigenvalue (K is positive semi-definite),
/// near enough to the lowest ones for them to converge first.
const SHIFT: f64 = -3947.841760435743;

/// Interior dof of one member (7 nodes).
const INTERIOR: usize = 6 * (MODE_SPLIT - 1);

/// One member's chain as a 54-dof super-element, its ends' dof first (first end 0..6, second
/// end 6..12), then the interior; and its factored interior.
struct Chain {
    ends: [usize; 2],
    /// The global dof of its first interior node.
    interior_at: usize,
    mass: DMatrix<f64>,
    /// A_IE (42×12) and A_II⁻¹ (by its Cholesky factor; a matrix–vector product per solve is
    /// several times cheaper than two triangular solves at this size), A = K − σM.
    coupling: DMatrix<f64>,
    inverse: DMatrix<f64>,
    /// W = A_II⁻¹ A_IE.
    w: DMatrix<f64>,
}

/// K − σM in the frame's structure, factored, and M.
struct Structured {
    chains: Vec<Chain>,
    /// The Schur complement on the frame's nodes, factored.
    schur: Cholesky<f64, Dyn>,
    junction_dof: usize,
    size: usize,
}

impl Structured {
    fn new(
        frame: &FrameModel,
        mesh: &Mesh,
        springs: &[NodeSpring],
        sigma: f64,
    ) -> Result<Structured, ModesError> {
        let junction_dof = 6 * frame.nodes.len();
        let mut schur = DMatrix::<f64>::zeros(junction_dof, junction_dof);
        let mut chains = Vec::with_capacity(frame.members.len());
        for (index, (member, path)) in frame.members.iter().zip(&mesh.chains).enumerate() {
            let (ke, me) =
                super::frame::element_matrices(member, member.length / MODE_SPLIT as f64);
            let n = 12 + INTERIOR;
            let mut k = DMatrix::<f64>::zeros(n, n);
            let mut m = DMatrix::<f64>::zeros(n, n);
            // The chain's node i in local order: the ends 0 and 1, the interior 2…
            let local = |i: usize| match i {
                0 => 0,
                i if i == MODE_SPLIT => 1,
                i => i + 1,
            };
            for e in 0..MODE_SPLIT {
                let nodes = [local(e), local(e + 1)];
                for (bi, na) in nodes.into_iter().enumerate() {
                    for (bj, nb) in nodes.into_iter().enumerate() {
                        for r in 0..6 {
                            for c in 0..6 {
                                k[(6 * na + r, 6 * nb + c)] += ke[(6 * bi + r, 6 * bj + c)];
                                m[(6 * na + r, 6 * nb + c)] += me[(6 * bi + r, 6 * bj + c)];
                            }
                        }
                    }
                }
            }
            let a = &k - &m * sigma;
            let a_ii = a.view((12, 12), (INTERIOR, INTERIOR)).into_owned();
            let coupling = a.view((12, 0), (INTERIOR, 12)).into_owned();
            let inverse = a_ii.cholesky().ok_or(ModesError::Singular)?.inverse();
            let w = &inverse * &coupling;
            let condensed = a.view((0, 0), (12, 12)).into_owned() - coupling.transpose() * &w;
            let ends = [path[0], path[MODE_SPLIT]];
            for (bi, ni) in ends.into_iter().enumerate() {
                for (bj, nj) in ends.into_iter().enumerate() {
                    for r in 0..6 {
                        for c in 0..6 {
                            schur[(6 * ni + r, 6 * nj + c)] += condensed[(6 * bi + r, 6 * bj + c)];
                        }
                    }
                }
            }
            chains.push(Chain {
                ends,
                interior_at: junction_dof + INTERIOR * index,
                mass: m,
                coupling,
                inverse,
                w,
            });
        }
        for s in springs {
            for r in 0..3 {
                for c in 0..3 {
                    schur[(6 * s.node + r, 6 * s.node + c)] += s.translational.col(c)[r];
                    schur[(6 * s.node + 3 + r, 6 * s.node + 3 + c)] += s.rotational.col(c)[r];
                }
            }
        }
        let schur = schur.cholesky().ok_or(ModesError::Singular)?;
        Ok(Structured {
            chains,
            schur,
            junction_dof,
            size: 6 * mesh.positions.len(),
        })
    }

    /// The first global dof of mesh node `i`.
    fn dof(&self, i: usize) -> usize {
        6 * i
    }

    /// A chain's 54 dof gathered from a global vector.
    fn gather(&self, chain: &Chain, x: &DVector<f64>) -> DVector<f64> {
        let mut out = DVector::zeros(12 + INTERIOR);
        for (b, node) in chain.ends.into_iter().enumerate() {
            out.rows_mut(6 * b, 6).copy_from(&x.rows(6 * node, 6));
        }
        out.rows_mut(12, INTERIOR)
            .copy_from(&x.rows(chain.interior_at, INTERIOR));
        out
    }

    /// M x.
    fn mass_times(&self, x: &DVector<f64>) -> DVector<f64> {
        let mut out = DVector::zeros(self.size);
        for chain in &self.chains {
            let y = &chain.mass * self.gather(chain, x);
            for (b, node) in chain.ends.into_iter().enumerate() {
                let mut rows = out.rows_mut(6 * node, 6);
                rows += y.rows(6 * b, 6);
            }
            let mut rows = out.rows_mut(chain.interior_at, INTERIOR);
            rows += y.rows(12, INTERIOR);
        }
        out
    }

    /// (K − σM)⁻¹ b by the members' interiors and the Schur complement.
    fn solve(&self, b: &DVector<f64>) -> DVector<f64> {
        let mut reduced = b.rows(0, self.junction_dof).into_owned();
        let interiors: Vec<DVector<f64>> = self
            .chains
            .iter()
            .map(|chain| {
                let y = &chain.inverse * b.rows(chain.interior_at, INTERIOR);
                let pushed = chain.coupling.tr_mul(&y);
                for (e, node) in chain.ends.into_iter().enumerate() {
                    let mut rows = reduced.rows_mut(6 * node, 6);
                    rows -= pushed.rows(6 * e, 6);
                }
                y
            })
            .collect();
        let junctions = self.schur.solve(&reduced);
        let mut x = DVector::zeros(self.size);
        x.rows_mut(0, self.junction_dof).copy_from(&junctions);
        for (chain, y) in self.chains.iter().zip(interiors) {
            let mut ends = DVector::zeros(12);
            for (e, node) in chain.ends.into_iter().enumerate() {
                ends.rows_mut(6 * e, 6)
                    .copy_from(&junctions.rows(6 * node, 6));
            }
            x.rows_mut(chain.interior_at, INTERIOR)
                .copy_from(&(y - &chain.w * ends));
        }
        x
    }
}

/// The lowest `want` eigenpairs (λ, φ) of K φ = λ M φ, λ ascending, φ M-normalised.
fn lanczos(problem: &Structured, want: usize) -> Result<Vec<(f64, DVector<f64>)>, ModesError> {
    let n = problem.size;
    let want = want.min(n);
    // Shift-invert converges the lowest modes in a few more steps than there are of them; where
    // it has not, the run is repeated with twice the steps.
    let mut steps = (want + 16).max(24).min(n);
    // A fixed pseudo-random start (SplitMix64): no symmetry of the frame is favoured.
    let mut seed = 0x9E37_79B9_7F4A_7C15_u64;
    let mut random = move || {
        seed = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = seed;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    loop {
        let chain = LanczosChain::run(problem, steps, &mut random)?;
        if let Some(pairs) = chain.ritz_pairs(want, n, steps == n) {
            return Ok(pairs);
        }
        steps = (2 * steps).min(n);
    }
}

/// M-orthogonalises `v` to every vector so far by classical Gram–Schmidt, repeated once where
/// the first pass cancelled most of the vector (Daniel, Gragg, Kaufman & Stewart 1976: "twice
/// is enough"; the size measured in the plain norm, a cheap proxy for M's).
fn orthogonalise(v: &mut DVector<f64>, q: &[DVector<f64>], mq: &[DVector<f64>]) {
    for _ in 0..2 {
        let before = v.norm();
        for (qi, mqi) in q.iter().zip(mq) {
            let c = mqi.dot(v);
            v.axpy(-c, qi, 1.0);
        }
        if v.norm() > std::f64::consts::FRAC_1_SQRT_2 * before {
            break;
        }
    }
}

/// A shift-inverted Lanczos run with full reorthogonalisation: the M-orthonormal basis q and
/// the tridiagonal T (diagonal α, off-diagonal β), with the coupling to the next vector.
struct LanczosChain {
    q: Vec<DVector<f64>>,
    alpha: Vec<f64>,
    /// beta[j − 1] couples q_{j−1} and q_j.
    beta: Vec<f64>,
    beta_last: f64,
}

impl LanczosChain {
    /// `steps` steps from a random start drawn from `random`.
    fn run(
        problem: &Structured,
        steps: usize,
        random: &mut dyn FnMut() -> f64,
    ) -> Result<LanczosChain, ModesError> {
        let n = problem.size;
        let mut q: Vec<DVector<f64>> = Vec::with_capacity(steps);
        let mut mq: Vec<DVector<f64>> = Vec::with_capacity(steps);
        let mut alpha: Vec<f64> = Vec::with_capacity(steps);
        let mut beta: Vec<f64> = Vec::with_capacity(steps);
        let mut next = DVector::from_fn(n, |_, _| random());
        // Steps j = 0, 1, …; the last (j = steps) only measures the coupling onward.
        for j in 0.. {
            orthogonalise(&mut next, &q, &mq);
            let mut mnext = problem.mass_times(&next);
            let mut norm = next.dot(&mnext).max(0.0).sqrt();
            let scale = alpha.last().map_or(0.0, |a: &f64| a.abs());
            let mut coupling = norm;
            if j > 0 && norm <= 1e-10 * scale {
                // The Krylov space is exhausted (an invariant subspace): go on from a fresh
                // vector, uncoupled.
                coupling = 0.0;
                next = DVector::from_fn(n, |_, _| random());
                orthogonalise(&mut next, &q, &mq);
                mnext = problem.mass_times(&next);
                norm = next.dot(&mnext).max(0.0).sqrt();
            }
            if j == steps {
                return Ok(LanczosChain {
                    q,
                    alpha,
                    beta,
                    beta_last: coupling,
                });
            }
            if !(norm > 0.0 && norm.is_finite()) {
                return Err(ModesError::Singular);
            }
            if j > 0 {
                beta.push(coupling);
            }
            let qj = next / norm;
            let mqj = mnext / norm;
            let mut w = problem.solve(&mqj);
            let a = mqj.dot(&w);
            w.axpy(-a, &qj, 1.0);
            if let (Some(b), Some(prev)) = (beta.last().filter(|_| j > 0), q.last()) {
                w.axpy(-*b, prev, 1.0);
            }
            alpha.push(a);
            q.push(qj);
            mq.push(mqj);
            next = w;
        }
        Err(ModesError::Singular)
    }

    /// The lowest `want` eigenpairs from T's Ritz pairs (λ = σ + 1/θ, largest θ first), or
    /// `None` while any has not converged (residual |β_last s_k| > 1e-10 θ) unless `last`.
    fn ritz_pairs(&self, want: usize, n: usize, last: bool) -> Option<Vec<(f64, DVector<f64>)>> {
        let (alpha, beta) = (&self.alpha, &self.beta);
        let k = alpha.len();
        let t = DMatrix::from_fn(k, k, |r, c| {
            if r == c {
                alpha[r]
            } else if r + 1 == c {
                beta[r]
            } else if c + 1 == r {
                beta[c]
            } else {
                0.0
            }
        });
        let eigen = t.symmetric_eigen();
        let mut order: Vec<usize> = (0..k).collect();
        // Largest θ first: the lowest λ = σ + 1/θ.
        order.sort_by(|a, b| eigen.eigenvalues[*b].total_cmp(&eigen.eigenvalues[*a]));
        let converged = order.iter().take(want).all(|&i| {
            let theta = eigen.eigenvalues[i];
            theta > 0.0 && (self.beta_last * eigen.eigenvectors[(k - 1, i)]).abs() <= 1e-10 * theta
        });
        if !(converged || last) {
            return None;
        }
        Some(
            order
                .into_iter()
                .take(want)
                .map(|i| {
                    let theta = eigen.eigenvalues[i];
                    let mut x = DVector::zeros(n);
                    for (qj, sj) in self.q.iter().zip(eigen.eigenvectors.column(i).iter()) {
                        x.axpy(*sj, qj, 1.0);
                    }
                    (SHIFT + 1.0 / theta, x)
                })
                .collect(),
        )
    }
}

/// Everything the `subframe` command and the Subframe window show of an axle's subframe: its
/// attachments and condensed matrix, its mass, its free-free and mounted modes.
#[derive(Clone, Debug, PartialEq)]
pub struct SubframeReport {
    pub condensed: super::frame::Condensed,
    /// The frame (`None` for an imported matrix, which has no mass, hence no modes).
    pub frame: Option<FrameModel>,
    pub mass: Option<f64>,
    pub free: Vec<Mode>,
    pub mounted: Vec<Mode>,
    /// The mesh the modes' shapes refer to.
    pub mesh: Option<Mesh>,
}

impl SubframeReport {
    /// The frame node a mode moves most (its name; empty without a frame).
    pub fn largest_at(&self, mode: &Mode) -> String {
        let Some(frame) = &self.frame else {
            return String::new();
        };
        (0..frame.nodes.len().min(mode.shape.len()))
            .max_by(|a, b| {
                mode.shape[*a]
                    .0
                    .length()
                    .total_cmp(&mode.shape[*b].0.length())
            })
            .map_or_else(String::new, |i| frame.nodes[i].name.clone())
    }
}

/// How many modes the report lists, free and mounted.
pub const REPORTED_MODES: usize = 8;

/// Why an axle's subframe cannot be reported.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SubframeError {
    #[error("the design has no such axle")]
    NoAxle,
    #[error("the axle has no subframe")]
    NoSubframe,
    #[error("the subframe is rigid (no [[members]] and no stiffness_file)")]
    Rigid,
    #[error(transparent)]
    Frame(#[from] super::frame::FrameError),
    #[error(transparent)]
    Modes(#[from] ModesError),
}

/// The report of `axle`'s flexible subframe.
///
/// # Errors
/// No subframe, a rigid one, a frame or matrix that cannot be used, modes not found.
pub fn subframe_report(
    axle: &crate::kinematics::AxleDesign,
) -> Result<SubframeReport, SubframeError> {
    let sf = axle
        .compliance
        .subframe
        .as_ref()
        .ok_or(SubframeError::NoSubframe)?;
    let condensed = super::frame::condensed_of_axle(axle)?.ok_or(SubframeError::Rigid)?;
    let Some(frame) = FrameModel::of_axle(axle)? else {
        return Ok(SubframeReport {
            condensed,
            frame: None,
            mass: None,
            free: Vec::new(),
            mounted: Vec::new(),
            mesh: None,
        });
    };
    // The mount bushings at their attachment nodes, rates in vehicle axes (K = F diag(k) Fᵀ).
    let springs: Vec<NodeSpring> = frame
        .attachments
        .iter()
        .enumerate()
        .filter(|(_, a)| sf.mounts.contains(&a.point))
        .filter_map(|(node, a)| {
            let spec = axle.compliance.bushing(a.point)?;
            let (f, t, r) = super::rig_axle::bushing_frame(spec, a.side, DVec3::X);
            let rates =
                |k: [f64; 3]| f * DMat3::from_diagonal(DVec3::from_array(k)) * f.transpose();
            Some(NodeSpring {
                node,
                translational: rates(t),
                rotational: rates(r),
            })
        })
        .collect();
    // The two sets are independent eigenproblems: solved side by side.
    let (free, mounted) = rayon::join(
        || modes(&frame, &[], REPORTED_MODES),
        || modes(&frame, &springs, REPORTED_MODES),
    );
    let ((free, mesh), (mounted, _)) = (free?, mounted?);
    Ok(SubframeReport {
        condensed,
        mass: Some(frame.mass()),
        frame: Some(frame),
        free,
        mounted,
        mesh: Some(mesh),
    })
}
