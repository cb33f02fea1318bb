//! Bicubic Hermite tables: values on a uniform grid over two inputs (wheel travel s, rack
//! travel r) with their first derivatives and cross derivative at every node, interpolated so
//! that the value and its first derivatives are continuous everywhere and each cell is the
//! tensor product of cubic Hermite polynomials (Hermite interpolation, e.g. de Boor, *A
//! Practical Guide to Splines*, ch. IV). The interpolant is a smooth function of (s, r) whose
//! derivatives are its own, so dynamics built on it are exactly Lagrangian in it (energy is
//! conserved by the equations; only the integrator's error remains).

/// One node's data for one quantity: f, ∂f/∂s, ∂f/∂r, ∂²f/∂s∂r.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Node {
    pub value: f64,
    pub ds: f64,
    pub dr: f64,
    pub dsdr: f64,
}

/// A quantity interpolated at a point, with its derivatives up to the second.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    pub value: f64,
    pub ds: f64,
    pub dr: f64,
    pub dss: f64,
    pub dsr: f64,
    pub drr: f64,
}

/// A uniform grid: `count` nodes from `start`, `step` apart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Axis {
    pub start: f64,
    pub step: f64,
    pub count: usize,
}

impl Axis {
    /// The last node's input.
    pub fn end(&self) -> f64 {
        self.start + self.step * (self.count - 1) as f64
    }

    /// The input of node `i`.
    pub fn at(&self, i: usize) -> f64 {
        self.start + self.step * i as f64
    }

    /// Whether `x` lies on the grid (ends included).
    pub fn contains(&self, x: f64) -> bool {
        x >= self.start && x <= self.end()
    }

    /// The cell holding `x` (clamped to the grid) and the local coordinate in it, 0 to 1.
    fn cell(&self, x: f64) -> (usize, f64) {
        let cells = self.count - 1;
        let u = ((x - self.start) / self.step).clamp(0.0, cells as f64);
        let i = (u.floor() as usize).min(cells - 1);
        (i, u - i as f64)
    }
}

/// The cubic Hermite basis at t (0 to 1): [h00, h01, h10, h11], their first and second
/// derivatives in t. h00, h01 carry the end values, h10, h11 the end slopes (per unit t).
fn basis(t: f64) -> [[f64; 4]; 3] {
    let (t2, t3) = (t * t, t * t * t);
    [
        [
            2.0 * t3 - 3.0 * t2 + 1.0,
            -2.0 * t3 + 3.0 * t2,
            t3 - 2.0 * t2 + t,
            t3 - t2,
        ],
        [
            6.0 * t2 - 6.0 * t,
            -6.0 * t2 + 6.0 * t,
            3.0 * t2 - 4.0 * t + 1.0,
            3.0 * t2 - 2.0 * t,
        ],
        [
            12.0 * t - 6.0,
            -12.0 * t + 6.0,
            6.0 * t - 4.0,
            6.0 * t - 2.0,
        ],
    ]
}

/// `quantities` values on a grid over (s, r).
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub s: Axis,
    pub r: Axis,
    quantities: usize,
    /// Node (i, j), quantity k at `(i * r.count + j) * quantities + k`.
    nodes: Vec<Node>,
}

impl Table {
    /// A table from its nodes, in the order of [`Table::index`]. Both axes need two nodes at
    /// least (a table that does not vary with r repeats its values over two rack nodes).
    pub fn new(s: Axis, r: Axis, quantities: usize, nodes: Vec<Node>) -> Table {
        assert!(
            s.count >= 2 && r.count >= 2,
            "a table needs two nodes an axis"
        );
        assert_eq!(nodes.len(), s.count * r.count * quantities);
        Table {
            s,
            r,
            quantities,
            nodes,
        }
    }

    /// Where node (i, j)'s quantity k is stored.
    pub fn index(r_count: usize, quantities: usize, i: usize, j: usize, k: usize) -> usize {
        (i * r_count + j) * quantities + k
    }

    /// Every quantity at (s, r) (clamped to the grid), written into `out`: all six outputs.
    pub fn sample(&self, s: f64, r: f64, out: &mut [Sample]) {
        self.sample_some(s, r, out, u32::MAX, u32::MAX);
    }

    /// The quantities whose bit is set in `wanted` at (s, r), into `out` (the others left as
    /// they are); those also in `second` with their second derivatives, the rest with value,
    /// ∂/∂s and ∂/∂r only. The basis weights are formed once for all quantities.
    pub fn sample_some(&self, s: f64, r: f64, out: &mut [Sample], wanted: u32, second: u32) {
        let (i, t) = self.s.cell(s);
        let (j, u) = self.r.cell(r);
        let (hs, hr) = (self.s.step, self.r.step);
        let bs = basis(t);
        let br = basis(u);
        // weights[order][corner][field]: order 0 value, 1 ∂s, 2 ∂r, 3 ∂ss, 4 ∂sr, 5 ∂rr; corner
        // (a, b) as 2a + b; field value, ds, dr, dsdr, each scaled to its output's units.
        let orders = [(0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)];
        let scale = [
            1.0,
            1.0 / hs,
            1.0 / hr,
            1.0 / (hs * hs),
            1.0 / (hs * hr),
            1.0 / (hr * hr),
        ];
        let mut weights = [[[0.0; 4]; 4]; 6];
        for (o, &(dt, du)) in orders.iter().enumerate() {
            for a in 0..2 {
                for b in 0..2 {
                    weights[o][2 * a + b] = [
                        bs[dt][a] * br[du][b] * scale[o],
                        bs[dt][2 + a] * br[du][b] * hs * scale[o],
                        bs[dt][a] * br[du][2 + b] * hr * scale[o],
                        bs[dt][2 + a] * br[du][2 + b] * hs * hr * scale[o],
                    ];
                }
            }
        }
        let q = self.quantities;
        let base = [
            Table::index(self.r.count, q, i, j, 0),
            Table::index(self.r.count, q, i, j + 1, 0),
            Table::index(self.r.count, q, i + 1, j, 0),
            Table::index(self.r.count, q, i + 1, j + 1, 0),
        ];
        for (k, o) in out.iter_mut().enumerate().take(q) {
            if wanted & (1 << k) == 0 {
                continue;
            }
            let count = if second & (1 << k) != 0 { 6 } else { 3 };
            let mut acc = [0.0; 6];
            for (c, b) in base.iter().enumerate() {
                let n = &self.nodes[b + k];
                for (order, w) in acc.iter_mut().zip(&weights).take(count) {
                    let w = &w[c];
                    *order += w[0] * n.value + w[1] * n.ds + w[2] * n.dr + w[3] * n.dsdr;
                }
            }
            *o = Sample {
                value: acc[0],
                ds: acc[1],
                dr: acc[2],
                dss: acc[3],
                dsr: acc[4],
                drr: acc[5],
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bicubic polynomial is reproduced exactly, with its derivatives: the interpolant is
    /// that polynomial when the nodes carry its exact data.
    #[test]
    fn a_bicubic_is_reproduced_with_its_derivatives() {
        let f = |s: f64, r: f64| 1.0 + 2.0 * s - r + 0.5 * s * s * s * r - 3.0 * s * r * r * r;
        let fs = |s: f64, r: f64| 2.0 + 1.5 * s * s * r - 3.0 * r * r * r;
        let fr = |s: f64, r: f64| -1.0 + 0.5 * s * s * s - 9.0 * s * r * r;
        let fsr = |s: f64, r: f64| 1.5 * s * s - 9.0 * r * r;
        let s_axis = Axis {
            start: -1.0,
            step: 0.5,
            count: 5,
        };
        let r_axis = Axis {
            start: -0.2,
            step: 0.2,
            count: 3,
        };
        let mut nodes = Vec::new();
        for i in 0..s_axis.count {
            for j in 0..r_axis.count {
                let (s, r) = (s_axis.at(i), r_axis.at(j));
                nodes.push(Node {
                    value: f(s, r),
                    ds: fs(s, r),
                    dr: fr(s, r),
                    dsdr: fsr(s, r),
                });
            }
        }
        let table = Table::new(s_axis, r_axis, 1, nodes);
        let mut out = [Sample::default()];
        for (s, r) in [(0.3, 0.05), (-0.77, -0.13), (0.99, 0.19)] {
            table.sample(s, r, &mut out);
            let o = out[0];
            assert!((o.value - f(s, r)).abs() < 1e-12, "{o:?}");
            assert!((o.ds - fs(s, r)).abs() < 1e-12);
            assert!((o.dr - fr(s, r)).abs() < 1e-12);
            assert!((o.dsr - fsr(s, r)).abs() < 1e-12);
            assert!((o.dss - 3.0 * s * r).abs() < 1e-12);
            assert!((o.drr - (-18.0 * s * r)).abs() < 1e-12);
        }
    }
}
