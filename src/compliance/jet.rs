//! Second-order forward-mode differentiation in three variables: a value with its exact
//! gradient and Hessian, carried through arithmetic by the chain rule (Griewank & Walther,
//! "Evaluating Derivatives", 2nd ed., 2008, ch. 13: univariate Taylor propagation). It gives the
//! analytic derivatives of the two functions of a rotation increment whose closed forms are long:
//! a bushing's rotation vector and the contact patch's direction. No differencing anywhere.

use std::ops::{Add, Mul, Neg, Sub};

use glam::DVec3;

/// f(w) near w = 0: its value, ∂f/∂w and ∂²f/∂w² (w ∈ R³).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Jet {
    pub value: f64,
    pub grad: [f64; 3],
    pub hess: [[f64; 3]; 3],
}

impl Jet {
    pub fn constant(value: f64) -> Jet {
        Jet {
            value,
            grad: [0.0; 3],
            hess: [[0.0; 3]; 3],
        }
    }

    /// The variable w_k itself (at w = 0).
    pub fn variable(k: usize) -> Jet {
        let mut jet = Jet::constant(0.0);
        jet.grad[k] = 1.0;
        jet
    }

    /// g(f) for a scalar function g with g(f), g'(f), g''(f) given:
    /// ∇(g∘f) = g' ∇f,  ∇²(g∘f) = g' ∇²f + g'' ∇f ∇fᵀ.
    pub fn chain(self, g: f64, dg: f64, ddg: f64) -> Jet {
        let mut out = Jet::constant(g);
        for i in 0..3 {
            out.grad[i] = dg * self.grad[i];
            for j in 0..3 {
                out.hess[i][j] = dg * self.hess[i][j] + ddg * self.grad[i] * self.grad[j];
            }
        }
        out
    }

    pub fn sqrt(self) -> Jet {
        let r = self.value.sqrt();
        self.chain(r, 0.5 / r, -0.25 / (r * self.value))
    }

    pub fn acos(self) -> Jet {
        let x = self.value;
        let s = (1.0 - x * x).sqrt();
        self.chain(x.acos(), -1.0 / s, -x / (s * s * s))
    }

    pub fn sin(self) -> Jet {
        let (s, c) = self.value.sin_cos();
        self.chain(s, c, -s)
    }

    pub fn recip(self) -> Jet {
        let r = 1.0 / self.value;
        self.chain(r, -r * r, 2.0 * r * r * r)
    }

    pub fn scale(self, k: f64) -> Jet {
        self.chain(k * self.value, k, 0.0)
    }
}

impl Add for Jet {
    type Output = Jet;
    fn add(self, o: Jet) -> Jet {
        let mut out = self;
        out.value += o.value;
        for i in 0..3 {
            out.grad[i] += o.grad[i];
            for j in 0..3 {
                out.hess[i][j] += o.hess[i][j];
            }
        }
        out
    }
}

impl Neg for Jet {
    type Output = Jet;
    fn neg(self) -> Jet {
        self.scale(-1.0)
    }
}

impl Sub for Jet {
    type Output = Jet;
    fn sub(self, o: Jet) -> Jet {
        self + (-o)
    }
}

impl Mul for Jet {
    type Output = Jet;
    /// (fg)'' = f''g + f'g'ᵀ + g'f'ᵀ + fg''.
    fn mul(self, o: Jet) -> Jet {
        let mut out = Jet::constant(self.value * o.value);
        for i in 0..3 {
            out.grad[i] = self.grad[i] * o.value + self.value * o.grad[i];
            for j in 0..3 {
                out.hess[i][j] = self.hess[i][j] * o.value
                    + self.grad[i] * o.grad[j]
                    + o.grad[i] * self.grad[j]
                    + self.value * o.hess[i][j];
            }
        }
        out
    }
}

/// A 3-vector of jets.
pub(crate) type JetVec = [Jet; 3];

/// A 3×3 matrix of jets, row-major.
pub(crate) type JetMat = [[Jet; 3]; 3];

/// exp([w]×) to second order at w = 0, I + [w]× + ½[w]×², which is exact in its value, gradient
/// and Hessian there (Rodrigues' series). A constant: built once.
pub(crate) fn exp_rotation() -> JetMat {
    static EXP: std::sync::OnceLock<JetMat> = std::sync::OnceLock::new();
    *EXP.get_or_init(build_exp_rotation)
}

fn build_exp_rotation() -> JetMat {
    let w = [Jet::variable(0), Jet::variable(1), Jet::variable(2)];
    let zero = Jet::constant(0.0);
    let skew = [
        [zero, -w[2], w[1]],
        [w[2], zero, -w[0]],
        [-w[1], w[0], zero],
    ];
    let mut out = [[zero; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let mut sq = zero;
            for (k, row) in skew.iter().enumerate() {
                sq = sq + skew[i][k] * row[j];
            }
            let identity = Jet::constant(if i == j { 1.0 } else { 0.0 });
            out[i][j] = identity + skew[i][j] + sq.scale(0.5);
        }
    }
    out
}

/// A jet matrix times a constant matrix (columns given as vectors).
pub(crate) fn mat_mul_const(a: &JetMat, cols: [DVec3; 3]) -> JetMat {
    let mut out = [[Jet::constant(0.0); 3]; 3];
    for i in 0..3 {
        for (j, col) in cols.iter().enumerate() {
            let mut sum = Jet::constant(0.0);
            for k in 0..3 {
                sum = sum + a[i][k].scale(col[k]);
            }
            out[i][j] = sum;
        }
    }
    out
}

/// A jet matrix times a constant vector.
pub(crate) fn mat_vec_const(a: &JetMat, v: DVec3) -> JetVec {
    let mut out = [Jet::constant(0.0); 3];
    for i in 0..3 {
        for k in 0..3 {
            out[i] = out[i] + a[i][k].scale(v[k]);
        }
    }
    out
}

/// The rotation vector of a rotation matrix (the inverse of Rodrigues' formula):
///
/// ```text
/// θ = φ / (2 sin φ) · vee(M − Mᵀ),   cos φ = (tr M − 1) / 2
/// ```
/// and, below φ = 0.01 rad where the ratio is 0/0, its series
/// φ / (2 sin φ) = ½ (1 + φ²/6 + 7φ⁴/360 + 31φ⁶/15120), with φ² from 1 − cos φ = c:
/// φ² = 2c + c²/3 + 4c³/45 (error below 1e-14 there).
pub(crate) fn log_rotation(m: &JetMat) -> JetVec {
    let trace = m[0][0] + m[1][1] + m[2][2];
    let vee = [m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]];
    let cos_phi = (trace - Jet::constant(1.0)).scale(0.5);
    let factor = if cos_phi.value < (0.01f64).cos() {
        let phi = cos_phi.acos();
        (phi * phi.sin().recip()).scale(0.5)
    } else {
        let c = Jet::constant(1.0) - cos_phi;
        let phi2 = c.scale(2.0) + (c * c).scale(1.0 / 3.0) + (c * c * c).scale(4.0 / 45.0);
        let phi4 = phi2 * phi2;
        let phi6 = phi4 * phi2;
        (Jet::constant(1.0)
            + phi2.scale(1.0 / 6.0)
            + phi4.scale(7.0 / 360.0)
            + phi6.scale(31.0 / 15120.0))
        .scale(0.5)
    };
    [factor * vee[0], factor * vee[1], factor * vee[2]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DMat3;

    fn rotation(axis: DVec3, angle: f64) -> DMat3 {
        DMat3::from_axis_angle(axis.normalize(), angle)
    }

    /// log(exp(w) R0) evaluated plainly, for finite differences.
    fn plain(w: DVec3, r0: DMat3) -> DVec3 {
        let q = if w.length() > 0.0 {
            rotation(w, w.length())
        } else {
            DMat3::IDENTITY
        };
        let m = q * r0;
        let c = ((m.x_axis.x + m.y_axis.y + m.z_axis.z - 1.0) * 0.5).clamp(-1.0, 1.0);
        let phi = c.acos();
        let vee = DVec3::new(
            m.y_axis.z - m.z_axis.y,
            m.z_axis.x - m.x_axis.z,
            m.x_axis.y - m.y_axis.x,
        );
        if phi < 1e-12 {
            vee * 0.5
        } else {
            vee * (phi / (2.0 * phi.sin()))
        }
    }

    #[test]
    fn the_log_of_a_perturbed_rotation_has_the_derivatives_of_finite_differences() {
        for (axis, angle) in [
            (DVec3::new(0.3, -0.5, 0.8), 0.4),
            (DVec3::new(1.0, 0.2, 0.0), 0.004),
            (DVec3::new(0.0, 0.0, 1.0), 0.0),
        ] {
            let r0 = rotation(axis, angle);
            let cols = [r0.x_axis, r0.y_axis, r0.z_axis];
            let theta = log_rotation(&mat_mul_const(&exp_rotation(), cols));
            let at0 = plain(DVec3::ZERO, r0);
            let h = 1e-5;
            for k in 0..3 {
                assert!((theta[k].value - at0[k]).abs() < 1e-14, "value {k}");
                for i in 0..3 {
                    let e =
                        DVec3::from_array(std::array::from_fn(|n| if n == i { h } else { 0.0 }));
                    let d = (plain(e, r0)[k] - plain(-e, r0)[k]) / (2.0 * h);
                    assert!((theta[k].grad[i] - d).abs() < 1e-8, "grad {k} {i}");
                    for j in 0..3 {
                        let f =
                            DVec3::from_array(std::array::from_fn(
                                |n| if n == j { h } else { 0.0 },
                            ));
                        let dd = (plain(e + f, r0)[k] - plain(e - f, r0)[k] - plain(f - e, r0)[k]
                            + plain(-e - f, r0)[k])
                            / (4.0 * h * h);
                        assert!(
                            (theta[k].hess[i][j] - dd).abs() < 1e-5,
                            "hess {k} {i} {j}: {} vs {dd}",
                            theta[k].hess[i][j]
                        );
                    }
                }
            }
        }
    }
}
