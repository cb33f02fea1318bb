//! The only conversions between the SI units used inside the program and the engineering units
//! used at its edges (files, CSV, command line, UI).
//!
//! Inside: metres, radians, newtons, kilograms, seconds. Outside: millimetres, degrees, N/mm.
//! Every edge field carries its unit in its name (`camber_deg`, `x_mm`), see docs/definitions.md.

use glam::DVec3;

/// The largest hardpoint coordinate any edge accepts (mm): 100 m, far outside any vehicle, so
/// that a typo of orders of magnitude is an error (design files, tables) or a stop (the UI's
/// fields), not a 1e9 mm point no view or writer can handle.
pub const MAX_COORDINATE_MM: f64 = 100_000.0;

/// Standard gravity (m/s², ISO 80000-3).
pub const G: f64 = 9.80665;

/// The largest travel or rack input accepted (mm): any suspension locks long before 10 m.
pub const MAX_INPUT_MM: f64 = 10_000.0;
/// The largest roll (or pitch) accepted (deg): the opposite travel (t/2) tan φ is unbounded
/// at 90°.
pub const MAX_ROLL_DEG: f64 = 80.0;

/// Millimetres per metre.
const MM_PER_M: f64 = 1000.0;

/// Length in mm to metres.
pub(crate) fn mm_to_m(mm: f64) -> f64 {
    mm / MM_PER_M
}

/// Length in metres to mm.
pub(crate) fn m_to_mm(m: f64) -> f64 {
    m * MM_PER_M
}

/// A point given in mm to metres.
pub(crate) fn point_mm_to_m(mm: [f64; 3]) -> DVec3 {
    DVec3::from_array(mm) / MM_PER_M
}

/// Angle in degrees to radians.
pub(crate) fn deg_to_rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// Angle in radians to degrees.
pub(crate) fn rad_to_deg(rad: f64) -> f64 {
    rad.to_degrees()
}

/// An angle rate per metre of travel (rad/m) to degrees per mm (deg/mm).
pub(crate) fn rad_per_m_to_deg_per_mm(rate: f64) -> f64 {
    rate.to_degrees() / MM_PER_M
}

/// Degrees per mm (deg/mm) to rad/m.
pub(crate) fn deg_per_mm_to_rad_per_m(rate: f64) -> f64 {
    rate.to_radians() * MM_PER_M
}

/// Seconds per hour over metres per kilometre: 1 m/s = 3.6 km/h.
const KPH_PER_MPS: f64 = 3.6;

/// Speed in km/h to m/s.
pub(crate) fn kph_to_mps(kph: f64) -> f64 {
    kph / KPH_PER_MPS
}

/// Speed in m/s to km/h.
pub(crate) fn mps_to_kph(mps: f64) -> f64 {
    mps * KPH_PER_MPS
}

/// A linear rate (or force per length) in N/m to N/mm.
pub(crate) fn n_per_m_to_n_per_mm(rate: f64) -> f64 {
    rate / MM_PER_M
}

/// A linear rate in N/mm to N/m.
pub(crate) fn n_per_mm_to_n_per_m(rate: f64) -> f64 {
    rate * MM_PER_M
}

/// A torsional or cornering rate per degree (N·m/deg, N/deg) to per radian.
pub(crate) fn per_deg_to_per_rad(rate: f64) -> f64 {
    rate.to_degrees()
}

/// A rate per radian to per degree.
pub(crate) fn per_rad_to_per_deg(rate: f64) -> f64 {
    rate.to_radians()
}

/// Newtons per kilonewton.
const N_PER_KN: f64 = 1e3;

/// A compliance in deg/kN to rad/N.
pub(crate) fn deg_per_kn_to_rad_per_n(compliance: f64) -> f64 {
    compliance.to_radians() / N_PER_KN
}

/// A compliance in rad/N to deg/kN.
pub(crate) fn rad_per_n_to_deg_per_kn(compliance: f64) -> f64 {
    (compliance * N_PER_KN).to_degrees()
}

/// Pascals per gigapascal.
const PA_PER_GPA: f64 = 1e9;

/// A section's area in mm² to m².
pub(crate) fn mm2_to_m2(mm2: f64) -> f64 {
    mm2 / (MM_PER_M * MM_PER_M)
}

/// A section's area in m² to mm².
pub(crate) fn m2_to_mm2(m2: f64) -> f64 {
    m2 * MM_PER_M * MM_PER_M
}

/// A second moment of area in mm⁴ to m⁴.
pub(crate) fn mm4_to_m4(mm4: f64) -> f64 {
    mm4 / MM_PER_M.powi(4)
}

/// A second moment of area in m⁴ to mm⁴.
pub(crate) fn m4_to_mm4(m4: f64) -> f64 {
    m4 * MM_PER_M.powi(4)
}

/// A modulus in GPa to Pa.
pub(crate) fn gpa_to_pa(gpa: f64) -> f64 {
    PA_PER_GPA * gpa
}

/// A modulus in Pa to GPa.
pub(crate) fn pa_to_gpa(pa: f64) -> f64 {
    pa / PA_PER_GPA
}

/// Metres per inch (exact, by definition).
const M_PER_INCH: f64 = 0.0254;

/// A length in inches (a tyre's rim, a flotation size) to metres.
pub(crate) fn inch_to_m(inch: f64) -> f64 {
    inch * M_PER_INCH
}

/// A length in metres to inches.
pub(crate) fn m_to_inch(m: f64) -> f64 {
    m / M_PER_INCH
}

/// Per cent to a fraction (1 = all).
pub(crate) fn pct_to_fraction(pct: f64) -> f64 {
    pct / 100.0
}

/// A fraction (1 = all) to per cent.
pub(crate) fn fraction_to_pct(fraction: f64) -> f64 {
    100.0 * fraction
}

/// Milliseconds per second.
const MS_PER_S: f64 = 1000.0;

/// A time step in ms to seconds.
pub(crate) fn ms_to_s(ms: f64) -> f64 {
    ms / MS_PER_S
}

/// A time in seconds to ms.
pub(crate) fn s_to_ms(s: f64) -> f64 {
    s * MS_PER_S
}

/// A lateral-acceleration gain in (m/s²)/rad of steering-wheel angle to g per 100° (the
/// figure handling papers quote).
pub(crate) fn mps2_per_rad_to_g_per_100deg(gain: f64) -> f64 {
    gain / G * deg_to_rad(100.0)
}

/// The unit of a number at the edge (files, CSV, UI), and its conversion from and to the SI
/// value inside. Each conversion is the function above for it, so a value converted through
/// a `Unit` is bit-for-bit the one converted directly.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Unit {
    /// mm (inside: m).
    Mm,
    /// degrees (inside: rad).
    Deg,
    /// deg/mm (inside: rad/m).
    DegPerMm,
    /// deg/deg: a ratio of angles, the same inside.
    DegPerDeg,
    /// per cent (inside: a fraction).
    Pct,
    /// km/h (inside: m/s).
    Kph,
    /// N/mm (inside: N/m).
    NPerMm,
    /// N·m/deg (inside: N·m/rad).
    NmPerDeg,
    /// N/deg (inside: N/rad).
    NPerDeg,
    /// deg/kN (inside: rad/N).
    DegPerKn,
    /// GPa (inside: Pa).
    Gpa,
    /// mm² (inside: m²).
    Mm2,
    /// mm⁴ (inside: m⁴).
    Mm4,
    /// mm per kN (inside: m/N).
    MmPerKn,
    /// deg per 100 N·m (inside: rad/(N·m)).
    DegPer100Nm,
    /// A quantity whose edge unit is its SI unit (kg, kg·m², N·s/m, a ratio).
    Si(&'static str),
}

impl Unit {
    /// The edge value as SI.
    pub fn to_si(self, value: f64) -> f64 {
        match self {
            Unit::Mm => mm_to_m(value),
            Unit::Deg => deg_to_rad(value),
            Unit::DegPerMm => deg_per_mm_to_rad_per_m(value),
            Unit::Pct => value / 100.0,
            Unit::Kph => kph_to_mps(value),
            Unit::NPerMm => n_per_mm_to_n_per_m(value),
            Unit::NmPerDeg | Unit::NPerDeg => per_deg_to_per_rad(value),
            Unit::DegPerKn => deg_per_kn_to_rad_per_n(value),
            Unit::Gpa => gpa_to_pa(value),
            Unit::Mm2 => mm2_to_m2(value),
            Unit::Mm4 => mm4_to_m4(value),
            Unit::MmPerKn => mm_to_m(value) / N_PER_KN,
            Unit::DegPer100Nm => deg_to_rad(value) / 100.0,
            Unit::DegPerDeg | Unit::Si(_) => value,
        }
    }

    /// The SI value in the edge unit. (`self` is the unit, not the value: "this unit, from
    /// SI".)
    #[allow(clippy::wrong_self_convention)]
    pub fn from_si(self, value: f64) -> f64 {
        match self {
            Unit::Mm => m_to_mm(value),
            Unit::Deg => rad_to_deg(value),
            Unit::DegPerMm => rad_per_m_to_deg_per_mm(value),
            Unit::Pct => fraction_to_pct(value),
            Unit::Kph => mps_to_kph(value),
            Unit::NPerMm => n_per_m_to_n_per_mm(value),
            Unit::NmPerDeg | Unit::NPerDeg => per_rad_to_per_deg(value),
            Unit::DegPerKn => rad_per_n_to_deg_per_kn(value),
            Unit::Gpa => pa_to_gpa(value),
            Unit::Mm2 => m2_to_mm2(value),
            Unit::Mm4 => m4_to_mm4(value),
            Unit::MmPerKn => m_to_mm(value * N_PER_KN),
            Unit::DegPer100Nm => rad_to_deg(value * 100.0),
            Unit::DegPerDeg | Unit::Si(_) => value,
        }
    }

    /// The unit as axis labels and messages write it: `mm`, `deg/mm`, `%`; empty for a ratio.
    pub fn symbol(self) -> &'static str {
        match self {
            Unit::Mm => "mm",
            Unit::Deg => "deg",
            Unit::DegPerMm => "deg/mm",
            Unit::DegPerDeg => "deg/deg",
            Unit::Pct => "%",
            Unit::Kph => "km/h",
            Unit::NPerMm => "N/mm",
            Unit::NmPerDeg => "N·m/deg",
            Unit::NPerDeg => "N/deg",
            Unit::DegPerKn => "deg/kN",
            Unit::Gpa => "GPa",
            Unit::Mm2 => "mm²",
            Unit::Mm4 => "mm^4",
            Unit::MmPerKn => "mm/kN",
            Unit::DegPer100Nm => "deg/100 N·m",
            Unit::Si(symbol) => symbol,
        }
    }

    /// The unit as file keys end in it (docs/definitions.md: `rate_n_per_mm`, `mass_kg`): `mm`,
    /// `n_per_mm`, `kg_m2`; empty for a ratio.
    pub fn key_suffix(self) -> &'static str {
        match self {
            Unit::Mm => "mm",
            Unit::Deg => "deg",
            Unit::DegPerMm => "deg_per_mm",
            Unit::DegPerDeg => "deg_per_deg",
            Unit::Pct => "pct",
            Unit::Kph => "kph",
            Unit::NPerMm => "n_per_mm",
            Unit::NmPerDeg => "nm_per_deg",
            Unit::NPerDeg => "n_per_deg",
            Unit::DegPerKn => "deg_per_kn",
            Unit::Gpa => "gpa",
            Unit::Mm2 => "mm2",
            Unit::Mm4 => "mm4",
            Unit::MmPerKn => "mm_per_kn",
            Unit::DegPer100Nm => "deg_per_100nm",
            Unit::Si("kg") => "kg",
            Unit::Si("kg·m²") => "kg_m2",
            Unit::Si("N·s/m") => "n_s_per_m",
            Unit::Si("N") => "n",
            Unit::Si("N·m") => "nm",
            Unit::Si(_) => "",
        }
    }
}

/// The 1-2-5 step (1, 2 or 5 × 10ⁿ) at or above `value` (> 0): plot ticks and scale bars.
pub fn step_125_at_least(value: f64) -> f64 {
    let decade = 10f64.powf(value.log10().floor());
    let m = value / decade;
    decade
        * if m <= 1.0 + 1e-9 {
            1.0
        } else if m <= 2.0 + 1e-9 {
            2.0
        } else if m <= 5.0 + 1e-9 {
            5.0
        } else {
            10.0
        }
}

/// A tick's text on an axis ticked every `step`: as many decimals as the step needs (0.05 →
/// two), so neighbouring ticks never read the same, and no "-0".
pub fn tick_text(value: f64, step: f64) -> String {
    let decimals = (-step.log10() - 1e-9).ceil().clamp(0.0, 12.0) as usize;
    let value = if value.abs() < step * 1e-6 {
        0.0
    } else {
        value
    };
    format!("{value:.decimals$}")
}

/// A name as people read it, with its unit: "Camber (deg)".
pub fn axis_name(label: &str, unit: Unit) -> String {
    let mut name = capitalised(label);
    let symbol = unit.symbol();
    if !symbol.is_empty() {
        name.push_str(&format!(" ({symbol})"));
    }
    name
}

/// `label` with its first letter upper case: "camber gain" → "Camber gain".
pub fn capitalised(label: &str) -> String {
    label
        .chars()
        .take(1)
        .flat_map(char::to_uppercase)
        .chain(label.chars().skip(1))
        .collect()
}

/// [`shown`] with a `+` on a positive value: a change, as a Δ column writes it.
pub fn shown_signed(v: f64, digits: usize) -> String {
    let text = shown(v, digits);
    if v > 0.0 { format!("+{text}") } else { text }
}

/// A value as a window shows it: `digits` significant figures in plain notation (3999.1037 →
/// `3999`, 2.117399 → `2.117`, 0.00012346 → `0.0001235`), e-notation only beyond 1e-4 to 1e7
/// where plain digits would hide the size; −0 shows as 0.
pub fn shown(v: f64, digits: usize) -> String {
    if !v.is_finite() {
        return if v.is_nan() {
            "—".into()
        } else {
            "∞".into()
        };
    }
    let v = v + 0.0;
    let magnitude = v.abs();
    if magnitude == 0.0 {
        return "0".into();
    }
    if !(1e-4..1e7).contains(&magnitude) {
        return format!("{v:.*e}", digits.saturating_sub(1));
    }
    let order = magnitude.log10().floor() as i64;
    let decimals = (digits as i64 - 1 - order).clamp(0, 9) as usize;
    format!("{v:.decimals$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_shown_value_has_its_significant_figures_and_no_e_notation_when_ordinary() {
        assert_eq!(shown(3999.1037, 4), "3999");
        assert_eq!(shown(2117.399, 4), "2117");
        assert_eq!(shown(7.62101, 4), "7.621");
        assert_eq!(shown(-0.0123456, 3), "-0.0123");
        assert_eq!(shown(0.00012346, 4), "0.0001235");
        assert_eq!(shown(1.5e-6, 3), "1.50e-6");
        assert_eq!(shown(2.5e8, 2), "2.5e8");
        assert_eq!(shown(-0.0, 4), "0");
        assert_eq!(shown(f64::INFINITY, 4), "∞");
    }

    #[test]
    fn conversions_invert_each_other() {
        assert_eq!(m_to_mm(mm_to_m(123.5)), 123.5);
        assert!((rad_to_deg(deg_to_rad(37.25)) - 37.25).abs() < 1e-12);
        let rate = 0.0123;
        assert!((deg_per_mm_to_rad_per_m(rad_per_m_to_deg_per_mm(rate)) - rate).abs() < 1e-15);
        assert!((mps_to_kph(kph_to_mps(100.0)) - 100.0).abs() < 1e-12);
        assert!((n_per_m_to_n_per_mm(n_per_mm_to_n_per_m(25.0)) - 25.0).abs() < 1e-12);
        assert!((per_rad_to_per_deg(per_deg_to_per_rad(7.0)) - 7.0).abs() < 1e-12);
        // 1 N·m/deg is 57.3 N·m/rad: a degree is the smaller angle.
        assert!((per_deg_to_per_rad(1.0) - 57.29577951308232).abs() < 1e-12);
        assert_eq!(
            point_mm_to_m([1000.0, -2000.0, 3000.0]),
            DVec3::new(1.0, -2.0, 3.0)
        );
    }

    #[test]
    fn every_unit_converts_both_ways() {
        let units = [
            Unit::Mm,
            Unit::Deg,
            Unit::DegPerMm,
            Unit::DegPerDeg,
            Unit::Pct,
            Unit::Kph,
            Unit::NPerMm,
            Unit::NmPerDeg,
            Unit::NPerDeg,
            Unit::DegPerKn,
            Unit::Gpa,
            Unit::MmPerKn,
            Unit::DegPer100Nm,
            Unit::Si("kg"),
        ];
        for unit in units {
            let v = 12.375;
            let back = unit.from_si(unit.to_si(v));
            assert!((back - v).abs() < 1e-12 * v, "{unit:?}");
        }
        // By hand: 1 deg/kN is π/180 × 1e-3 rad/N; 2 GPa is 2e9 Pa; 36 km/h is 10 m/s.
        assert!((Unit::DegPerKn.to_si(1.0) - std::f64::consts::PI / 180e3).abs() < 1e-18);
        assert_eq!(Unit::Gpa.to_si(2.0), 2e9);
        assert_eq!(Unit::Kph.to_si(36.0), 10.0);
        assert_eq!(Unit::Pct.from_si(0.25), 25.0);
    }

    #[test]
    fn one_degree_per_metre_is_a_thousandth_of_a_degree_per_mm() {
        assert!((rad_per_m_to_deg_per_mm(1.0_f64.to_radians()) - 0.001).abs() < 1e-15);
    }
}
