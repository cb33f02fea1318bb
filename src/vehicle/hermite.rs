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
        [12.0 * t - 6.0, -12.0 * t + 6.0, 6.0 * t - 4.0, 6.0 * t - 2.0],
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
        assert!(s.count >= 2 && r.count >= 2, "a table needs two nodes an axis");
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

    /// Every quantity at (s, r) (clamped to the grid), written into `out`.
    pub fn sample(&self, s: f64, r: f64, out: &mut [Sample]) {
        let (i, t) = self.s.cell(s);
        let (j, u) = self.r.cell(r);
        let (hs, hr) = (self.s.step, self.r.step);
        let bs = basis(t);
        let br = basis(u);
        for (k, o) in out.iter_mut().enumerate().take(self.quantities) {
            let mut acc = [0.0; 6];
            for a in 0..2 {
                for b in 0..2 {
                    let n = self.nodes[Table::index(self.r.count, self.quantities, i + a, j + b, k)];
                    // Per (derivative order in t, in u): value and slope terms of this corner.
                    let term = |dt: usize, du: usize| {
                        bs[dt][a] * br[du][b] * n.value
                            + bs[dt][2 + a] * br[du][b] * hs * n.ds
                            + bs[dt][a] * br[du][2 + b] * hr * n.dr
                            + bs[dt][2 + a] * br[du][2 + b] * hs * hr * n.dsdr
                    };
                    acc[0] += term(0, 0);
                    acc[1] += term(1, 0);
                    acc[2] += term(0, 1);
                    acc[3] += term(2, 0);
                    acc[4] += term(1, 1);
                    acc[5] += term(0, 2);
                }
            }
            *o = Sample {
                value: acc[0],
                ds: acc[1] / hs,
                dr: acc[2] / hr,
                dss: acc[3] / (hs * hs),
                dsr: acc[4] / (hs * hr),
                drr: acc[5] / (hr * hr),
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
