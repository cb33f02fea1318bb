//! Tyres (pure): the Magic Formula PAC2002 as docs/definitions.md "Tyres" writes it (pure and
//! combined slip F_x, F_y, M_z with load, inclination and side), its relaxation lengths and
//! effective rolling radius, and the linear tyre the handling model uses.
//!
//! **Axes** (W, TYDEX/ISO): x along the wheel heading in the road plane, y to its left, z up.
//! Inputs: slip angle α = atan(V_cy/|V_cx|) (rad), slip ratio κ = (Ω R_e − V_cx)/|V_cx|,
//! inclination γ (rad, + for a positive turn of the wheel plane about x_W), vertical load F_z
//! (N). As in Pacejka's book (*Tyre and Vehicle Dynamics*, 2nd ed., §4.3.2), α stands for
//! α* = tan α and γ for γ* = sin γ in the formulas; only the factors `cos α` use the angle. A tyre
//! mounted on the side opposite its file's TYRESIDE is the file's mirrored: F_y = −F_y(−α, −γ),
//! M_z = −M_z(−α, −γ), F_x = F_x(−α, −γ).

use std::f64::consts::PI;

use crate::kinematics::Side;

macro_rules! coefficients {
    ($($name:ident = $default:expr,)*) => {
        /// A coefficient of the Magic Formula, by its property-file name.
        #[allow(non_camel_case_types, clippy::upper_case_acronyms)]
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Coefficient {
            $($name,)*
        }

        impl Coefficient {
            /// Every coefficient the formulas read.
            pub const ALL: &'static [Coefficient] = &[$(Coefficient::$name,)*];

            /// The property file's key (`PDY1`).
            pub fn key(self) -> &'static str {
                match self {
                    $(Coefficient::$name => stringify!($name),)*
                }
            }

            /// Its value where a file leaves it out: 0, or 1 for a scaling factor.
            pub fn default_value(self) -> f64 {
                match self {
                    $(Coefficient::$name => $default,)*
                }
            }

            /// The coefficient a file's key names.
            pub fn from_key(key: &str) -> Option<Coefficient> {
                Self::ALL.iter().copied().find(|c| c.key() == key)
            }
        }
    };
}

coefficients! {
    LFZO = 1.0, LCX = 1.0, LEX = 1.0, LKX = 1.0, LHX = 1.0, LVX = 1.0, LMUX = 1.0, LGAX = 1.0,
    LCY = 1.0, LEY = 1.0, LKY = 1.0, LHY = 1.0, LVY = 1.0, LMUY = 1.0, LGAY = 1.0, LTR = 1.0,
    LRES = 1.0, LGAZ = 1.0, LXAL = 1.0, LYKA = 1.0, LVYKA = 1.0, LS = 1.0, LSGKP = 1.0,
    LSGAL = 1.0,
    PCX1 = 0.0, PDX1 = 0.0, PDX2 = 0.0, PDX3 = 0.0, PEX1 = 0.0, PEX2 = 0.0, PEX3 = 0.0,
    PEX4 = 0.0, PKX1 = 0.0, PKX2 = 0.0, PKX3 = 0.0, PHX1 = 0.0, PHX2 = 0.0, PVX1 = 0.0,
    PVX2 = 0.0, RBX1 = 0.0, RBX2 = 0.0, RCX1 = 0.0, REX1 = 0.0, REX2 = 0.0, RHX1 = 0.0,
    PTX1 = 0.0, PTX2 = 0.0, PTX3 = 0.0,
    PCY1 = 0.0, PDY1 = 0.0, PDY2 = 0.0, PDY3 = 0.0, PEY1 = 0.0, PEY2 = 0.0, PEY3 = 0.0,
    PEY4 = 0.0, PKY1 = 0.0, PKY2 = 0.0, PKY3 = 0.0, PHY1 = 0.0, PHY2 = 0.0, PHY3 = 0.0,
    PVY1 = 0.0, PVY2 = 0.0, PVY3 = 0.0, PVY4 = 0.0, RBY1 = 0.0, RBY2 = 0.0, RBY3 = 0.0,
    RCY1 = 0.0, REY1 = 0.0, REY2 = 0.0, RHY1 = 0.0, RHY2 = 0.0, RVY1 = 0.0, RVY2 = 0.0,
    RVY3 = 0.0, RVY4 = 0.0, RVY5 = 0.0, RVY6 = 0.0, PTY1 = 0.0, PTY2 = 0.0,
    QBZ1 = 0.0, QBZ2 = 0.0, QBZ3 = 0.0, QBZ4 = 0.0, QBZ5 = 0.0, QBZ9 = 0.0, QBZ10 = 0.0,
    QCZ1 = 0.0, QDZ1 = 0.0, QDZ2 = 0.0, QDZ3 = 0.0, QDZ4 = 0.0, QDZ6 = 0.0, QDZ7 = 0.0,
    QDZ8 = 0.0, QDZ9 = 0.0, QEZ1 = 0.0, QEZ2 = 0.0, QEZ3 = 0.0, QEZ4 = 0.0, QEZ5 = 0.0,
    QHZ1 = 0.0, QHZ2 = 0.0, QHZ3 = 0.0, QHZ4 = 0.0, SSZ1 = 0.0, SSZ2 = 0.0, SSZ3 = 0.0,
    SSZ4 = 0.0,
}

use Coefficient as C;

/// A PAC2002 tyre: its coefficients (SI), dimensions and vertical properties.
#[derive(Clone, Debug, PartialEq)]
pub struct Pac2002 {
    values: Vec<f64>,
    /// The side the file's tyre is mounted on (TYRESIDE).
    pub side: Side,
    /// R_0 (m).
    pub unloaded_radius: f64,
    /// Section width (m).
    pub width: f64,
    /// F_z0, the nominal load (N).
    pub nominal_load: f64,
    /// C_z (N/m) and K_z (N·s/m).
    pub vertical_stiffness: f64,
    pub vertical_damping: f64,
    /// The effective rolling radius's shape: DREFF, BREFF, FREFF.
    pub rolling_radius: [f64; 3],
}

/// One evaluation's inputs (SI, W axes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlipState {
    pub fz: f64,
    /// α (rad).
    pub slip_angle: f64,
    /// κ.
    pub slip_ratio: f64,
    /// γ (rad), the TYDEX inclination.
    pub inclination: f64,
    /// The side the tyre is mounted on.
    pub side: Side,
}

/// Forces (N) and aligning moment (N·m) in W.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TyreForces {
    pub fx: f64,
    pub fy: f64,
    pub mz: f64,
}

/// The pure-slip lateral quantities that the aligning moment and combined slip reuse.
struct Lateral {
    fy0: f64,
    mu_y: f64,
    by: f64,
    cy: f64,
    ky: f64,
    shy: f64,
    svy: f64,
}

/// Pacejka's sgn: −1, 0 or +1 (f64::signum gives +1 at 0).
fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// The magic formula y = D sin(C atan(B x − E (B x − atan(B x)))).
fn magic(b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    d * (c * (bx - e * (bx - bx.atan())).atan()).sin()
}

/// A combined-slip weighting function cos(C atan(B x − E(B x − atan(B x)))) over its value at
/// the shift `sh` (x = shifted input); 1 where it would divide by zero.
fn weight(b: f64, c: f64, e: f64, x: f64, sh: f64) -> f64 {
    let g = |x: f64| {
        let bx = b * x;
        (c * (bx - e * (bx - bx.atan())).atan()).cos()
    };
    let at_shift = g(sh);
    if at_shift.abs() < 1e-12 {
        1.0
    } else {
        g(x) / at_shift
    }
}

impl Pac2002 {
    /// A tyre with every coefficient at its default, the given side and dimensions: the
    /// property-file reader's start.
    pub fn new(side: Side, unloaded_radius: f64, nominal_load: f64) -> Pac2002 {
        Pac2002 {
            values: Coefficient::ALL.iter().map(|c| c.default_value()).collect(),
            side,
            unloaded_radius,
            width: 0.2,
            nominal_load,
            vertical_stiffness: 2e5,
            vertical_damping: 0.0,
            rolling_radius: [0.0; 3],
        }
    }

    /// A coefficient's value.
    pub fn get(&self, c: Coefficient) -> f64 {
        self.values[c as usize]
    }

    /// Sets a coefficient.
    pub fn set(&mut self, c: Coefficient, value: f64) {
        self.values[c as usize] = value;
    }

    /// F'_z0 = LFZO·FNOMIN and df_z = (F_z − F'_z0)/F'_z0.
    fn load(&self, fz: f64) -> (f64, f64) {
        let fz0 = self.get(C::LFZO) * self.nominal_load;
        (fz0, (fz - fz0) / fz0)
    }

    /// Forces and moment at `state`, combined slip (pure slip where κ or α is 0).
    pub fn forces(&self, state: &SlipState) -> TyreForces {
        if state.fz <= 0.0 {
            return TyreForces::default();
        }
        let mirrored = state.side != self.side;
        let sign = if mirrored { -1.0 } else { 1.0 };
        let f = self.file_forces(
            state.fz,
            sign * state.slip_angle,
            state.slip_ratio,
            sign * state.inclination,
        );
        TyreForces {
            fx: f.fx,
            fy: sign * f.fy,
            mz: sign * f.mz,
        }
    }

    /// The file's own tyre (its TYRESIDE) at α, κ, γ.
    fn file_forces(&self, fz: f64, alpha: f64, kappa: f64, gamma: f64) -> TyreForces {
        let c = |k: Coefficient| self.get(k);
        let (fz0, dfz) = self.load(fz);
        let a = alpha.tan();
        let g = gamma.sin();
        let cos_alpha = alpha.cos();
        let r0 = self.unloaded_radius;
        // Pure longitudinal slip.
        let gx = g * c(C::LGAX);
        let shx = (c(C::PHX1) + c(C::PHX2) * dfz) * c(C::LHX);
        let svx = fz * (c(C::PVX1) + c(C::PVX2) * dfz) * c(C::LVX) * c(C::LMUX);
        let kx_in = kappa + shx;
        let cx = c(C::PCX1) * c(C::LCX);
        let mu_x = (c(C::PDX1) + c(C::PDX2) * dfz) * (1.0 - c(C::PDX3) * gx * gx) * c(C::LMUX);
        let dx = mu_x * fz;
        let ex = ((c(C::PEX1) + c(C::PEX2) * dfz + c(C::PEX3) * dfz * dfz)
            * (1.0 - c(C::PEX4) * sgn(kx_in))
            * c(C::LEX))
        .min(1.0);
        let kx = fz * (c(C::PKX1) + c(C::PKX2) * dfz) * (c(C::PKX3) * dfz).exp() * c(C::LKX);
        let bx = kx / (cx * dx);
        let fx0 = magic(bx, cx, dx, ex, kx_in) + svx;
        // Pure lateral slip.
        let lat = self.lateral(fz, fz0, dfz, a, g);
        // Pure aligning moment: the trail t and the residual torque M_zr.
        let gz = g * c(C::LGAZ);
        let sht = c(C::QHZ1) + c(C::QHZ2) * dfz + (c(C::QHZ3) + c(C::QHZ4) * dfz) * gz;
        let alpha_t = a + sht;
        let bt = (c(C::QBZ1) + c(C::QBZ2) * dfz + c(C::QBZ3) * dfz * dfz)
            * (1.0 + c(C::QBZ4) * gz + c(C::QBZ5) * gz.abs())
            * c(C::LKY)
            / c(C::LMUY);
        let ct = c(C::QCZ1);
        let dt = fz
            * (c(C::QDZ1) + c(C::QDZ2) * dfz)
            * (1.0 + c(C::QDZ3) * gz + c(C::QDZ4) * gz * gz)
            * (r0 / fz0)
            * c(C::LTR);
        let et = ((c(C::QEZ1) + c(C::QEZ2) * dfz + c(C::QEZ3) * dfz * dfz)
            * (1.0 + (c(C::QEZ4) + c(C::QEZ5) * gz) * (2.0 / PI) * (bt * ct * alpha_t).atan()))
        .min(1.0);
        let trail = |x: f64| {
            let bx = bt * x;
            dt * (ct * (bx - et * (bx - bx.atan())).atan()).cos() * cos_alpha
        };
        let shf = lat.shy + lat.svy / lat.ky;
        let alpha_r = a + shf;
        let br = c(C::QBZ9) * c(C::LKY) / c(C::LMUY) + c(C::QBZ10) * lat.by * lat.cy;
        let dr = fz
            * ((c(C::QDZ6) + c(C::QDZ7) * dfz) * c(C::LRES) + (c(C::QDZ8) + c(C::QDZ9) * dfz) * gz)
            * r0
            * c(C::LMUY);
        let residual = |x: f64| dr * cos_atan(br * x) * cos_alpha;
        // Combined slip: the weighting functions.
        let shxa = c(C::RHX1);
        let bxa = c(C::RBX1) * cos_atan(c(C::RBX2) * kappa) * c(C::LXAL);
        let cxa = c(C::RCX1);
        let exa = (c(C::REX1) + c(C::REX2) * dfz).min(1.0);
        let fx = weight(bxa, cxa, exa, a + shxa, shxa) * fx0;
        let shyk = c(C::RHY1) + c(C::RHY2) * dfz;
        let byk = c(C::RBY1) * cos_atan(c(C::RBY2) * (a - c(C::RBY3))) * c(C::LYKA);
        let cyk = c(C::RCY1);
        let eyk = (c(C::REY1) + c(C::REY2) * dfz).min(1.0);
        let dvyk = lat.mu_y
            * fz
            * (c(C::RVY1) + c(C::RVY2) * dfz + c(C::RVY3) * g)
            * cos_atan(c(C::RVY4) * a);
        let svyk = dvyk * (c(C::RVY5) * (c(C::RVY6) * kappa).atan()).sin() * c(C::LVYKA);
        let fy = weight(byk, cyk, eyk, kappa + shyk, shyk) * lat.fy0 + svyk;
        // Combined aligning moment at the equivalent slips.
        let ratio = if lat.ky != 0.0 { kx / lat.ky } else { 0.0 };
        let equivalent = |x: f64| {
            (x.tan().powi(2) + ratio * ratio * kappa * kappa)
                .sqrt()
                .atan()
                * sgn(x)
        };
        let s = (c(C::SSZ1) + c(C::SSZ2) * fy / fz0 + (c(C::SSZ3) + c(C::SSZ4) * dfz) * g)
            * r0
            * c(C::LS);
        let mz = -trail(equivalent(alpha_t)) * (fy - svyk) + residual(equivalent(alpha_r)) + s * fx;
        TyreForces { fx, fy, mz }
    }

    /// The pure lateral force and what the other formulas take from it.
    fn lateral(&self, fz: f64, fz0: f64, dfz: f64, a: f64, g: f64) -> Lateral {
        let c = |k: Coefficient| self.get(k);
        let gy = g * c(C::LGAY);
        let shy = (c(C::PHY1) + c(C::PHY2) * dfz) * c(C::LHY) + c(C::PHY3) * gy;
        let svy = fz
            * ((c(C::PVY1) + c(C::PVY2) * dfz) * c(C::LVY) + (c(C::PVY3) + c(C::PVY4) * dfz) * gy)
            * c(C::LMUY);
        let alpha_y = a + shy;
        let cy = c(C::PCY1) * c(C::LCY);
        let mu_y = (c(C::PDY1) + c(C::PDY2) * dfz) * (1.0 - c(C::PDY3) * gy * gy) * c(C::LMUY);
        let dy = mu_y * fz;
        let ey = ((c(C::PEY1) + c(C::PEY2) * dfz)
            * (1.0 - (c(C::PEY3) + c(C::PEY4) * gy) * sgn(alpha_y))
            * c(C::LEY))
        .min(1.0);
        let ky = c(C::PKY1)
            * fz0
            * sin_2atan(fz / (c(C::PKY2) * fz0))
            * (1.0 - c(C::PKY3) * gy.abs())
            * c(C::LKY);
        let by = ky / (cy * dy);
        Lateral {
            fy0: magic(by, cy, dy, ey, alpha_y) + svy,
            mu_y,
            by,
            cy,
            ky,
            shy,
            svy,
        }
    }

    /// The relaxation lengths (m): lateral σ_α and longitudinal σ_κ at load `fz` and
    /// inclination `gamma`.
    pub fn relaxation_lengths(&self, fz: f64, gamma: f64) -> (f64, f64) {
        let c = |k: Coefficient| self.get(k);
        let (fz0, dfz) = self.load(fz);
        let r0 = self.unloaded_radius;
        let sigma_alpha = c(C::PTY1)
            * sin_2atan(fz / (c(C::PTY2) * fz0))
            * (1.0 - c(C::PKY3) * gamma.sin().abs())
            * r0
            * c(C::LFZO)
            * c(C::LSGAL);
        let sigma_kappa = fz
            * (c(C::PTX1) + c(C::PTX2) * dfz)
            * (-c(C::PTX3) * dfz).exp()
            * (r0 / fz0)
            * c(C::LSGKP);
        (sigma_alpha, sigma_kappa)
    }

    /// The effective rolling radius (m) at radial deflection `rho` (m):
    /// R_e = R_0 − (F'_z0/C_z)(DREFF atan(BREFF ρ_d) + FREFF ρ_d), ρ_d = ρ C_z/F'_z0.
    pub fn effective_rolling_radius(&self, rho: f64) -> f64 {
        let (fz0, _) = self.load(self.nominal_load);
        let [dreff, breff, freff] = self.rolling_radius;
        let rho_d = rho * self.vertical_stiffness / fz0;
        self.unloaded_radius
            - fz0 / self.vertical_stiffness * (dreff * (breff * rho_d).atan() + freff * rho_d)
    }
}

/// The linear tyre of the handling model: F_y = −(C_α α* + C_γ γ) in W, no M_z, no load
/// sensitivity or saturation; F_x = 15 F_z,static κ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearTyre {
    /// C_α (N/rad, positive).
    pub cornering_stiffness: f64,
    /// C_γ (N/rad).
    pub camber_stiffness: f64,
    /// The static load that sets F_x's slope (N).
    pub static_load: f64,
}

impl LinearTyre {
    /// Forces at `state` (the side does not matter: the law is odd in α and γ alike).
    pub fn forces(&self, state: &SlipState) -> TyreForces {
        TyreForces {
            fx: 15.0 * self.static_load * state.slip_ratio,
            fy: -(self.cornering_stiffness * state.slip_angle.tan()
                + self.camber_stiffness * state.inclination),
            mz: 0.0,
        }
    }
}

/// cos(atan x) = 1/√(1 + x²): one square root for two transcendental calls.
fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

/// sin(2 atan x) = 2x/(1 + x²) (the double-angle formula with tan(atan x) = x), no call at all;
/// for x = ±∞ (a zero PKY2) its limit, 0.
fn sin_2atan(x: f64) -> f64 {
    if x.is_infinite() {
        0.0
    } else {
        2.0 * x / (1.0 + x * x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tyre() -> Pac2002 {
        let mut t = Pac2002::new(Side::Left, 0.3, 4000.0);
        for (c, v) in [
            (C::PCY1, 1.3),
            (C::PDY1, 1.0),
            (C::PKY1, -20.0),
            (C::PKY2, 2.0),
            (C::PCX1, 1.6),
            (C::PDX1, 1.1),
            (C::PKX1, 20.0),
            (C::QCZ1, 1.2),
            (C::QBZ1, 8.0),
            (C::QDZ1, 0.1),
        ] {
            t.set(c, v);
        }
        t
    }

    #[test]
    fn a_mirrored_tyre_pulls_the_other_way_and_a_free_rolling_one_has_no_fx() {
        let t = tyre();
        let state = |side, alpha: f64, gamma: f64| SlipState {
            fz: 4000.0,
            slip_angle: alpha,
            slip_ratio: 0.0,
            inclination: gamma,
            side,
        };
        let left = t.forces(&state(Side::Left, 0.05, 0.02));
        let right = t.forces(&state(Side::Right, -0.05, -0.02));
        assert!((left.fy + right.fy).abs() < 1e-9 && (left.mz + right.mz).abs() < 1e-9);
        assert!(left.fy < 0.0, "a tyre sliding left pushes right: {left:?}");
        assert!(left.fx.abs() < 1e-9);
        // With no shifts, the peak lateral force is μ F_z.
        let peak = (1..400)
            .map(|k| t.forces(&state(Side::Left, k as f64 * 0.002, 0.0)).fy.abs())
            .fold(0.0, f64::max);
        assert!((peak - 4000.0).abs() < 1.0, "{peak}");
    }

    #[test]
    fn the_cornering_stiffness_is_the_slope_at_zero() {
        // K_y = PKY1 F_z0 sin(2 atan(F_z/(PKY2 F_z0))) at zero inclination, all scales 1.
        let t = tyre();
        let fz = 4000.0;
        let expected = -20.0 * 4000.0 * (2.0 * (fz / (2.0 * 4000.0_f64)).atan()).sin();
        let h = 1e-7;
        let at = |alpha: f64| {
            t.forces(&SlipState {
                fz,
                slip_angle: alpha,
                slip_ratio: 0.0,
                inclination: 0.0,
                side: Side::Left,
            })
            .fy
        };
        let slope = (at(h) - at(-h)) / (2.0 * h);
        assert!(
            (slope - expected).abs() < 1e-4 * expected.abs(),
            "{slope} vs {expected}"
        );
    }
}
