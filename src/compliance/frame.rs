//! A flexible subframe as a 3D frame (docs/definitions.md "Flexible subframe"): its nodes (its
//! own, mirrored, plus every point it carries and every mount), straight Euler–Bernoulli members
//! between them, and the stiffness condensed onto the attachments (Guyan).
//!
//! Element matrices (Przemieniecki, "Theory of Matrix Structural Analysis", 1968, §5.6 and
//! §11.6; the same as any FE text's 3D frame element): in the member's local axes (x along it
//! from its first end, y from the orientation vector, z = x × y), axial EA/L, torsion GJ/L,
//! bending in the x–y plane (v, θz) with EI_z: 12EI/L³, 6EI/L², 4EI/L, 2EI/L, and in the x–z
//! plane (w, θy) with EI_y and the coupling signs reversed. Consistent mass: ρAL/420 times the
//! cubic shape functions' matrix for bending, ρAL/3 and /6 axial, ρ(I_y + I_z)L/3 and /6
//! torsional, no rotary inertia. Vehicle axes by u_local = Λ u_vehicle per node (Λ's rows the
//! local axes).

use glam::{DMat3, DVec3};
use nalgebra::{DMatrix, SMatrix};

use crate::kinematics::{
    AxleDesign, FrameSpec, MemberEnd, PointId, Side, SubframeElastic, design::mirror_y,
};

/// Twelve dof of a member's two ends (x y z rx ry rz each).
pub(crate) type Element = SMatrix<f64, 12, 12>;

/// Why a frame cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrameError {
    #[error(
        "member {member}: `{end}` is not a subframe node, a point the subframe carries or a mount"
    )]
    UnknownEnd { member: usize, end: String },
    #[error("member {member}: `{from}` and `{to}` are the same place (a zero-length member)")]
    ZeroLength {
        member: usize,
        from: String,
        to: String,
    },
    #[error("member {member}: {what} must be positive")]
    Section { member: usize, what: &'static str },
    #[error("member {member}: its orientation vector lies along the member")]
    Orientation { member: usize },
    #[error("the subframe node `{0}` is on no member")]
    Unused(String),
    #[error("the frame does not reach `{0}` (no member joins it to the rest)")]
    Disconnected(String),
    #[error("the frame is a mechanism: `{0}` can move without straining any member")]
    Mechanism(String),
    #[error("the condensed matrix has no row for the attachment `{0}`")]
    MissingAttachment(String),
    #[error("the condensed matrix is {0}: {1}")]
    BadMatrix(String, String),
}

/// An attachment of the subframe: a point it carries or a mount, on one side.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Attachment {
    pub point: PointId,
    pub side: Side,
}

impl Attachment {
    /// `NAME.left` / `NAME.right`, as results name it.
    pub fn name(&self) -> String {
        format!("{}.{}", self.point, self.side)
    }
}

/// A subframe's attachments in the order every result lists them: the carried points (as the
/// design lists them, the tie rod's inner end after them when the rack sits on the subframe),
/// then the mounts, each left then right.
pub fn attachments(axle: &AxleDesign) -> Vec<Attachment> {
    let Some(sf) = &axle.compliance.subframe else {
        return Vec::new();
    };
    let mut points = sf.carries.clone();
    if axle.compliance.rack_on_subframe && !points.contains(&PointId::TierodInner) {
        points.push(PointId::TierodInner);
    }
    points.extend(sf.mounts.iter().copied());
    points
        .into_iter()
        .flat_map(|point| [Side::Left, Side::Right].map(|side| Attachment { point, side }))
        .collect()
}

/// The attachments ([`attachments`]) each with its design point (vehicle frame, m; `None`
/// where the axle lacks the point): the left corner's, or the right's with its overrides.
pub fn attachment_places(axle: &AxleDesign) -> Vec<(Attachment, Option<DVec3>)> {
    let right = axle.right_hardpoints();
    attachments(axle)
        .into_iter()
        .map(|a| {
            let points = match a.side {
                Side::Left => &axle.hardpoints,
                Side::Right => &right,
            };
            (a, points.get(a.point))
        })
        .collect()
}

/// One node of the frame.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameNode {
    /// `n1.left`, `cross` (at y = 0), `lca_front.right`.
    pub name: String,
    /// Vehicle frame (m).
    pub at: DVec3,
    /// Its index among the attachments, if it is one.
    pub attachment: Option<usize>,
}

/// One member as built: its ends, axes and section.
#[derive(Clone, Debug, PartialEq)]
pub struct Member {
    pub from: usize,
    pub to: usize,
    /// The local axes (columns x, y, z) in the vehicle frame.
    pub axes: DMat3,
    pub length: f64,
    /// EA, GJ, EI_y, EI_z (N, N·m²).
    pub ea: f64,
    pub gj: f64,
    pub ei_y: f64,
    pub ei_z: f64,
    /// ρA (kg/m) and ρ(I_y + I_z) (kg·m).
    pub mass_per_length: f64,
    pub polar_per_length: f64,
    /// The diameter drawn (m).
    pub diameter: f64,
    /// The design's member (1-based) this one came from, and whether it is the mirrored twin.
    pub source: usize,
}

/// A subframe's frame, built and checked: connected, no mechanism.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameModel {
    pub nodes: Vec<FrameNode>,
    pub members: Vec<Member>,
    pub attachments: Vec<Attachment>,
    /// The stiffness with one element per member (the frame's nodes, 6 dof each, vehicle axes,
    /// SI), assembled once when built: what the checks, the condensation and the recovery of the
    /// nodes all use.
    node_stiffness: DMatrix<f64>,
}

/// A stiffness condensed onto the attachments (vehicle axes, SI, dof x y z rx ry rz each in
/// the attachments' order).
#[derive(Clone, Debug, PartialEq)]
pub struct Condensed {
    pub attachments: Vec<Attachment>,
    /// The attachments' design positions (m).
    pub positions: Vec<DVec3>,
    pub matrix: DMatrix<f64>,
}

const Y_ZERO: f64 = 1e-9;

impl FrameModel {
    /// The frame of `axle`'s subframe, if it is given as one.
    ///
    /// # Errors
    /// An unknown end, a zero-length member, a bad section, an unused node, a disconnected
    /// frame or a mechanism.
    pub fn of_axle(axle: &AxleDesign) -> Result<Option<FrameModel>, FrameError> {
        match axle
            .compliance
            .subframe
            .as_ref()
            .and_then(|s| s.elastic.as_ref())
        {
            Some(SubframeElastic::Frame(spec)) => {
                let placed: Vec<(Attachment, DVec3)> = attachment_places(axle)
                    .into_iter()
                    .filter_map(|(a, at)| Some((a, at?)))
                    .collect();
                FrameModel::build(spec, &placed).map(Some)
            }
            _ => Ok(None),
        }
    }

    /// The frame of `spec` joining the attachments at their places.
    ///
    /// # Errors
    /// As [`FrameModel::of_axle`].
    pub fn build(
        spec: &FrameSpec,
        attachments: &[(Attachment, DVec3)],
    ) -> Result<FrameModel, FrameError> {
        let mut nodes: Vec<FrameNode> = attachments
            .iter()
            .enumerate()
            .map(|(i, (a, at))| FrameNode {
                name: a.name(),
                at: *at,
                attachment: Some(i),
            })
            .collect();
        // The design's nodes, each with its right twin unless it sits at y = 0.
        let mut named = Vec::new();
        for (name, at) in &spec.nodes {
            let single = at.y.abs() < Y_ZERO;
            let left = nodes.len();
            nodes.push(FrameNode {
                name: if single {
                    name.clone()
                } else {
                    format!("{name}.left")
                },
                at: *at,
                attachment: None,
            });
            let right = if single {
                left
            } else {
                nodes.push(FrameNode {
                    name: format!("{name}.right"),
                    at: mirror_y(*at),
                    attachment: None,
                });
                left + 1
            };
            named.push((name.as_str(), left, right));
        }
        let find = |end: &MemberEnd| -> Option<usize> {
            if let Some((_, l, r)) = named.iter().find(|(n, _, _)| *n == end.name) {
                return Some(if end.right { *r } else { *l });
            }
            let side = if end.right { Side::Right } else { Side::Left };
            attachments
                .iter()
                .position(|(a, _)| a.point.name() == end.name && a.side == side)
        };
        let mut members = Vec::new();
        for (k, m) in spec.members.iter().enumerate() {
            let number = k + 1;
            let end = |e: &MemberEnd| {
                find(e).ok_or(FrameError::UnknownEnd {
                    member: number,
                    end: e.to_string(),
                })
            };
            let (a, b) = (end(&m.from)?, end(&m.to)?);
            let mut pairs = vec![(a, b)];
            if !m.from.right && !m.to.right {
                let twin = |e: &MemberEnd| {
                    find(&MemberEnd {
                        name: e.name.clone(),
                        right: true,
                    })
                };
                if let (Some(ta), Some(tb)) = (twin(&m.from), twin(&m.to))
                    && (ta, tb) != (a, b)
                    && (tb, ta) != (a, b)
                {
                    pairs.push((ta, tb));
                }
            }
            for (i, (a, b)) in pairs.into_iter().enumerate() {
                let mirrored = i == 1;
                let orientation = m
                    .orientation
                    .map(|o| if mirrored { mirror_y(o) } else { o });
                members.push(member(number, m, &nodes, a, b, orientation)?);
            }
        }
        let mut frame = FrameModel {
            nodes,
            members,
            attachments: attachments.iter().map(|(a, _)| *a).collect(),
            node_stiffness: DMatrix::zeros(0, 0),
        };
        frame.node_stiffness = frame.stiffness(1).0;
        frame.check()?;
        Ok(frame)
    }

    /// Every node on a member, all in one piece, and no mechanism (the frame held at its first
    /// node is positive definite).
    fn check(&self) -> Result<(), FrameError> {
        let n = self.nodes.len();
        let mut used = vec![false; n];
        let mut group: Vec<usize> = (0..n).collect();
        fn root(group: &mut [usize], mut i: usize) -> usize {
            while group[i] != i {
                group[i] = group[group[i]];
                i = group[i];
            }
            i
        }
        for m in &self.members {
            used[m.from] = true;
            used[m.to] = true;
            let (ra, rb) = (root(&mut group, m.from), root(&mut group, m.to));
            group[ra] = rb;
        }
        if let Some(i) = (0..n).find(|i| !used[*i]) {
            let node = &self.nodes[i];
            return Err(if node.attachment.is_some() {
                FrameError::Disconnected(node.name.clone())
            } else {
                FrameError::Unused(node.name.clone())
            });
        }
        let first = root(&mut group, 0);
        if let Some(i) = (0..n).find(|i| root(&mut group, *i) != first) {
            return Err(FrameError::Disconnected(self.nodes[i].name.clone()));
        }
        let k = &self.node_stiffness;
        let held = k.view((6, 6), (k.nrows() - 6, k.ncols() - 6)).into_owned();
        // Positive definite, every pivot well above rounding of the stiffest diagonal.
        let stiffest = held.diagonal().amax();
        let regular = held.clone().cholesky().is_some_and(|c| {
            c.l_dirty()
                .diagonal()
                .iter()
                .all(|p| p * p > 1e-12 * stiffest)
        });
        if !regular {
            // The free motion: the held frame's softest mode; its largest node names it.
            let eigen = held.symmetric_eigen();
            let (soft, _) = eigen
                .eigenvalues
                .iter()
                .enumerate()
                .min_by(|a, b| a.1.total_cmp(b.1))
                .unwrap_or((0, &0.0));
            let shape = eigen.eigenvectors.column(soft);
            let node = (0..n - 1)
                .max_by(|a, b| {
                    let amp = |i: usize| shape.rows(6 * i, 6).norm();
                    amp(*a).total_cmp(&amp(*b))
                })
                .map_or(0, |i| i + 1);
            return Err(FrameError::Mechanism(self.nodes[node].name.clone()));
        }
        Ok(())
    }

    /// The frame's mass (kg): Σ ρAL.
    pub fn mass(&self) -> f64 {
        self.members
            .iter()
            .map(|m| m.mass_per_length * m.length)
            .sum()
    }

    /// The stiffness and consistent mass of the frame with every member split into `split`
    /// equal elements (vehicle axes, SI): the frame's nodes first (6 dof each, in node order),
    /// then each member's interior nodes in member order.
    pub fn stiffness(&self, split: usize) -> (DMatrix<f64>, DMatrix<f64>) {
        let mesh = self.mesh(split);
        let n = 6 * mesh.positions.len();
        let mut k = DMatrix::zeros(n, n);
        let mut m = DMatrix::zeros(n, n);
        for (member, chain) in self.members.iter().zip(&mesh.chains) {
            let (ke, me) = element_matrices(member, member.length / split as f64);
            for pair in chain.windows(2) {
                scatter(&mut k, &ke, pair[0], pair[1]);
                scatter(&mut m, &me, pair[0], pair[1]);
            }
        }
        (k, m)
    }

    /// The mesh of `split` elements per member: node positions (the frame's nodes first) and
    /// each member's chain of mesh nodes, end to end.
    pub fn mesh(&self, split: usize) -> Mesh {
        let mut positions: Vec<DVec3> = self.nodes.iter().map(|n| n.at).collect();
        let mut chains = Vec::with_capacity(self.members.len());
        for m in &self.members {
            let (a, b) = (self.nodes[m.from].at, self.nodes[m.to].at);
            let mut chain = vec![m.from];
            for i in 1..split {
                chain.push(positions.len());
                positions.push(a.lerp(b, i as f64 / split as f64));
            }
            chain.push(m.to);
            chains.push(chain);
        }
        Mesh { positions, chains }
    }

    /// Where every node of the frame is when its attachments move by `attachments` (each a
    /// translation and a rotation vector, small): the interior nodes by the static recovery
    /// u_i = −K_ii⁻¹ K_ia u_a of the condensation (one element per member). Node positions in
    /// node order.
    pub fn displaced_nodes(&self, attachments: &[(DVec3, DVec3)]) -> Vec<DVec3> {
        let k = &self.node_stiffness;
        let na = 6 * self.attachments.len();
        let n = k.nrows();
        let mut ua = nalgebra::DVector::zeros(na);
        for (i, (t, r)) in attachments.iter().enumerate().take(self.attachments.len()) {
            for c in 0..3 {
                ua[6 * i + c] = t[c];
                ua[6 * i + 3 + c] = r[c];
            }
        }
        let interior = if n > na {
            let kia = k.view((na, 0), (n - na, na));
            let kii = k.view((na, na), (n - na, n - na)).into_owned();
            kii.cholesky()
                .map(|c| -c.solve(&(kia * &ua)))
                .unwrap_or_else(|| nalgebra::DVector::zeros(n - na))
        } else {
            nalgebra::DVector::zeros(0)
        };
        self.nodes
            .iter()
            .enumerate()
            .map(|(i, node)| {
                let u = if i < self.attachments.len() {
                    DVec3::new(ua[6 * i], ua[6 * i + 1], ua[6 * i + 2])
                } else {
                    let j = 6 * (i - self.attachments.len());
                    DVec3::new(interior[j], interior[j + 1], interior[j + 2])
                };
                node.at + u
            })
            .collect()
    }

    /// The members as tubes (ends, diameter) with the frame's nodes at `nodes` (node order).
    pub fn tubes_at(&self, nodes: &[DVec3]) -> Vec<(DVec3, DVec3, f64)> {
        self.members
            .iter()
            .filter_map(|m| Some((*nodes.get(m.from)?, *nodes.get(m.to)?, m.diameter)))
            .collect()
    }

    /// The stiffness condensed onto the attachments (one element per member, exact for loads at
    /// the nodes): K_c = K_aa − K_ai K_ii⁻¹ K_ia (Guyan 1965).
    pub fn condensed(&self) -> Condensed {
        let k = &self.node_stiffness;
        let na = 6 * self.attachments.len();
        // The attachments are the first nodes (built so).
        let n = k.nrows();
        let kaa = k.view((0, 0), (na, na));
        let matrix = if n == na {
            kaa.into_owned()
        } else {
            let kai = k.view((0, na), (na, n - na));
            let kii = k.view((na, na), (n - na, n - na)).into_owned();
            // Checked positive definite when built (the frame held is).
            let solved = kii
                .cholesky()
                .map(|c| c.solve(&kai.transpose()))
                .unwrap_or_else(|| DMatrix::zeros(n - na, na));
            let mut kc = kaa.into_owned() - kai * solved;
            // Symmetric to rounding; made exactly so.
            let t = kc.transpose();
            kc = (kc + t) * 0.5;
            kc
        };
        Condensed {
            attachments: self.attachments.clone(),
            positions: self.nodes[..self.attachments.len()]
                .iter()
                .map(|n| n.at)
                .collect(),
            matrix,
        }
    }
}

/// The condensed stiffness of `axle`'s subframe: its frame's, or the one imported; `None` for a
/// rigid subframe (or none).
///
/// # Errors
/// A frame that cannot be built, or an imported matrix that lacks an attachment or is not
/// square and symmetric.
pub fn condensed_of_axle(axle: &AxleDesign) -> Result<Option<Condensed>, FrameError> {
    let Some(elastic) = axle
        .compliance
        .subframe
        .as_ref()
        .and_then(|s| s.elastic.as_ref())
    else {
        return Ok(None);
    };
    match elastic {
        SubframeElastic::Frame(_) => Ok(FrameModel::of_axle(axle)?.map(|f| f.condensed())),
        SubframeElastic::Condensed(spec) => {
            let Some((names, values)) = &spec.matrix else {
                return Err(FrameError::BadMatrix(
                    format!("`{}`", spec.file),
                    "not read (a design read without its folder)".into(),
                ));
            };
            let n = 6 * names.len();
            if values.len() != n * n {
                return Err(FrameError::BadMatrix(
                    format!("`{}`", spec.file),
                    format!("{} values for {} attachments", values.len(), names.len()),
                ));
            }
            let atts = attachments(axle);
            if let Some(stranger) = names.iter().find(|n| !atts.iter().any(|a| a.name() == **n)) {
                return Err(FrameError::BadMatrix(
                    format!("`{}`", spec.file),
                    format!(
                        "it names `{stranger}`, which the subframe neither carries nor mounts on"
                    ),
                ));
            }
            let mut order = Vec::with_capacity(atts.len());
            for a in &atts {
                let name = a.name();
                let at = names
                    .iter()
                    .position(|n| *n == name)
                    .ok_or(FrameError::MissingAttachment(name))?;
                order.push(at);
            }
            let file = |i: usize| 6 * order[i / 6] + i % 6;
            let matrix = DMatrix::from_fn(6 * atts.len(), 6 * atts.len(), |r, c| {
                values[file(r) * n + file(c)]
            });
            let scale = matrix.amax().max(1e-300);
            if (&matrix - matrix.transpose()).amax() > 1e-6 * scale {
                return Err(FrameError::BadMatrix(
                    format!("`{}`", spec.file),
                    "not symmetric".into(),
                ));
            }
            // A stiffness: held at one attachment, positive definite (a truncated or garbled
            // file shows as a negative or zero stiffness here, not as a rig that never settles).
            let n = matrix.nrows();
            let held = matrix.view((6, 6), (n - 6, n - 6)).into_owned();
            let softest = held
                .clone()
                .symmetric_eigen()
                .eigenvalues
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min);
            if softest.is_nan() || softest <= 1e-12 * scale {
                return Err(FrameError::BadMatrix(
                    format!("`{}`", spec.file),
                    format!(
                        "not a stiffness: held at `{}` it has a {} eigenvalue ({softest:.3e}); is the file complete?",
                        atts[0].name(),
                        if softest < 0.0 { "negative" } else { "zero" }
                    ),
                ));
            }
            let positions = attachment_places(axle)
                .into_iter()
                .map(|(_, at)| at.unwrap_or_default())
                .collect();
            Ok(Some(Condensed {
                attachments: atts,
                positions,
                matrix,
            }))
        }
    }
}

/// Tube diameter (m) of a rigid subframe's drawn frame.
const RIGID_DRAWN_DIAMETER: f64 = 0.03;

/// What to draw of `axle`'s subframe (tubes: ends and diameter, vehicle frame, m, at the design
/// position): a frame's members; for a rigid subframe (or an imported matrix), a frame through
/// its mounts — each side's mounts front to rear, the foremost and rearmost joined across — with
/// each carried point joined to its side's nearest mount. Empty without a subframe.
pub fn drawn_frame(axle: &AxleDesign) -> Vec<(DVec3, DVec3, f64)> {
    if let Ok(Some(frame)) = FrameModel::of_axle(axle) {
        let nodes: Vec<DVec3> = frame.nodes.iter().map(|n| n.at).collect();
        return frame.tubes_at(&nodes);
    }
    let Some(sf) = &axle.compliance.subframe else {
        return Vec::new();
    };
    let sides = [
        (Side::Left, axle.hardpoints.clone()),
        (Side::Right, axle.right_hardpoints()),
    ];
    let mut tubes = Vec::new();
    let mut ends = Vec::new();
    for (side, points) in &sides {
        let mut mounts: Vec<DVec3> = sf.mounts.iter().filter_map(|m| points.get(*m)).collect();
        mounts.sort_by(|a, b| b.x.total_cmp(&a.x));
        for pair in mounts.windows(2) {
            tubes.push((pair[0], pair[1], RIGID_DRAWN_DIAMETER));
        }
        for a in attachments(axle)
            .iter()
            .filter(|a| a.side == *side && !sf.mounts.contains(&a.point))
        {
            let Some(p) = points.get(a.point) else {
                continue;
            };
            let nearest = mounts
                .iter()
                .min_by(|m, n| (**m - p).length().total_cmp(&(**n - p).length()));
            if let Some(m) = nearest
                && (*m - p).length() > 1e-6
            {
                tubes.push((*m, p, RIGID_DRAWN_DIAMETER));
            }
        }
        ends.push((mounts.first().copied(), mounts.last().copied()));
    }
    if let [(Some(lf), Some(lr)), (Some(rf), Some(rr))] = ends[..] {
        tubes.push((lf, rf, RIGID_DRAWN_DIAMETER));
        if (lr - lf).length() > 1e-6 {
            tubes.push((lr, rr, RIGID_DRAWN_DIAMETER));
        }
    }
    tubes
}

/// Mesh nodes and each member's chain through them.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    pub positions: Vec<DVec3>,
    pub chains: Vec<Vec<usize>>,
}

/// Adds a 12×12 element matrix between mesh nodes a and b.
fn scatter(into: &mut DMatrix<f64>, e: &Element, a: usize, b: usize) {
    let at = [6 * a, 6 * b];
    for (bi, &ri) in at.iter().enumerate() {
        for (bj, &cj) in at.iter().enumerate() {
            for r in 0..6 {
                for c in 0..6 {
                    into[(ri + r, cj + c)] += e[(6 * bi + r, 6 * bj + c)];
                }
            }
        }
    }
}

/// A member between nodes a and b, checked.
fn member(
    number: usize,
    spec: &crate::kinematics::MemberSpec,
    nodes: &[FrameNode],
    a: usize,
    b: usize,
    orientation: Option<DVec3>,
) -> Result<Member, FrameError> {
    let d = nodes[b].at - nodes[a].at;
    let length = d.length();
    if length < 1e-6 {
        return Err(FrameError::ZeroLength {
            member: number,
            from: nodes[a].name.clone(),
            to: nodes[b].name.clone(),
        });
    }
    let x = d / length;
    let o = orientation.unwrap_or_else(|| {
        [DVec3::X, DVec3::Y, DVec3::Z]
            .into_iter()
            .min_by(|p, q| p.dot(x).abs().total_cmp(&q.dot(x).abs()))
            .unwrap_or(DVec3::Z)
    });
    let y = o - x * o.dot(x);
    if y.length() < 1e-6 * o.length().max(1e-300) || !y.is_finite() {
        return Err(FrameError::Orientation { member: number });
    }
    let y = y.normalize();
    let z = x.cross(y);
    let (area, iy, iz, j) = spec.section.properties();
    for (value, what) in [
        (area, "the area"),
        (iy, "iy"),
        (iz, "iz"),
        (j, "j"),
        (spec.e, "E"),
        (spec.g, "G"),
        (spec.density, "the density"),
    ] {
        if !(value > 0.0 && value.is_finite()) {
            return Err(FrameError::Section {
                member: number,
                what,
            });
        }
    }
    Ok(Member {
        from: a,
        to: b,
        axes: DMat3::from_cols(x, y, z),
        length,
        ea: spec.e * area,
        gj: spec.g * j,
        ei_y: spec.e * iy,
        ei_z: spec.e * iz,
        mass_per_length: spec.density * area,
        polar_per_length: spec.density * (iy + iz),
        diameter: spec.section.drawn_diameter(),
        source: number,
    })
}

/// The stiffness and consistent mass of one element of `member` of length `l`, in vehicle
/// axes (module doc).
pub(crate) fn element_matrices(member: &Member, l: f64) -> (Element, Element) {
    let mut k = Element::zeros();
    let mut m = Element::zeros();
    let put = |e: &mut Element, i: usize, j: usize, v: f64| {
        e[(i, j)] += v;
        if i != j {
            e[(j, i)] += v;
        }
    };
    // Local dof: 0 u, 1 v, 2 w, 3 θx, 4 θy, 5 θz, then the same +6 at the second end.
    let axial = member.ea / l;
    let torsion = member.gj / l;
    for (dof, rate) in [(0, axial), (3, torsion)] {
        put(&mut k, dof, dof, rate);
        put(&mut k, dof + 6, dof + 6, rate);
        put(&mut k, dof, dof + 6, -rate);
    }
    let mass = member.mass_per_length * l;
    let polar = member.polar_per_length * l;
    for (dof, total) in [(0, mass), (3, polar)] {
        put(&mut m, dof, dof, total / 3.0);
        put(&mut m, dof + 6, dof + 6, total / 3.0);
        put(&mut m, dof, dof + 6, total / 6.0);
    }
    // Bending: (translation, rotation, sign of the coupling) for x–y (v, θz, +) with EI_z and
    // x–z (w, θy, −) with EI_y.
    for (t, r, s, ei) in [(1, 5, 1.0, member.ei_z), (2, 4, -1.0, member.ei_y)] {
        let a = ei / (l * l * l);
        let dofs = [t, r, t + 6, r + 6];
        let stiff = [
            [12.0, 6.0 * l * s, -12.0, 6.0 * l * s],
            [6.0 * l * s, 4.0 * l * l, -6.0 * l * s, 2.0 * l * l],
            [-12.0, -6.0 * l * s, 12.0, -6.0 * l * s],
            [6.0 * l * s, 2.0 * l * l, -6.0 * l * s, 4.0 * l * l],
        ];
        let c = mass / 420.0;
        let consistent = [
            [156.0, 22.0 * l * s, 54.0, -13.0 * l * s],
            [22.0 * l * s, 4.0 * l * l, 13.0 * l * s, -3.0 * l * l],
            [54.0, 13.0 * l * s, 156.0, -22.0 * l * s],
            [-13.0 * l * s, -3.0 * l * l, -22.0 * l * s, 4.0 * l * l],
        ];
        for i in 0..4 {
            for j in 0..4 {
                k[(dofs[i], dofs[j])] += a * stiff[i][j];
                m[(dofs[i], dofs[j])] += c * consistent[i][j];
            }
        }
    }
    // u_local = Λ u_vehicle per 3-vector, Λ's rows the local axes: K_v = Tᵀ K_l T.
    let lambda = member.axes.transpose();
    let mut t = Element::zeros();
    for block in 0..4 {
        for r in 0..3 {
            for c in 0..3 {
                t[(3 * block + r, 3 * block + c)] = lambda.col(c)[r];
            }
        }
    }
    (t.transpose() * k * t, t.transpose() * m * t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{MemberSpec, STEEL, Section};

    fn tube_member(from: &str, to: &str) -> MemberSpec {
        MemberSpec {
            from: MemberEnd {
                name: from.into(),
                right: false,
            },
            to: MemberEnd {
                name: to.into(),
                right: false,
            },
            section: Section::Tube {
                outer: 0.04,
                wall: 0.003,
            },
            orientation: None,
            e: STEEL.0,
            g: STEEL.1,
            density: STEEL.2,
        }
    }

    #[test]
    fn an_element_is_symmetric_with_six_rigid_modes() {
        let spec = FrameSpec {
            nodes: vec![
                ("a".into(), DVec3::new(0.1, 0.0, 0.2)),
                ("b".into(), DVec3::new(0.5, 0.0, 0.1)),
            ],
            members: vec![tube_member("a", "b")],
        };
        let frame = FrameModel::build(&spec, &[]).expect("builds");
        // Both nodes at y = 0: one member, not mirrored.
        assert_eq!(frame.members.len(), 1);
        let (k, m) = element_matrices(&frame.members[0], frame.members[0].length);
        assert!((k - k.transpose()).amax() < 1e-6 * k.amax());
        assert!((m - m.transpose()).amax() < 1e-12 * m.amax());
        // A rigid motion (translation and rotation about the origin) strains nothing.
        let (a, b) = (frame.nodes[0].at, frame.nodes[1].at);
        for twist in [
            [1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.3, -0.2, 0.7],
        ] {
            let w = DVec3::new(twist[3], twist[4], twist[5]);
            let v = DVec3::new(twist[0], twist[1], twist[2]);
            let mut u = SMatrix::<f64, 12, 1>::zeros();
            for (i, p) in [a, b].iter().enumerate() {
                let d = v + w.cross(*p);
                for c in 0..3 {
                    u[6 * i + c] = d[c];
                    u[6 * i + 3 + c] = w[c];
                }
            }
            assert!((k * u).amax() < 1e-6 * k.amax(), "{}", (k * u).amax());
        }
        // The mass of a translation is the member's.
        let mut u = SMatrix::<f64, 12, 1>::zeros();
        u[1] = 1.0;
        u[7] = 1.0;
        let total = (u.transpose() * m * u)[0];
        let expected = frame.members[0].mass_per_length * frame.members[0].length;
        assert!((total - expected).abs() < 1e-12 * expected);
    }
}
