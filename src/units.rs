//! The only conversions between the SI units used inside the program and the engineering units
//! used at its edges (files, CSV, command line, UI).
//!
//! Inside: metres, radians, newtons, kilograms, seconds. Outside: millimetres, degrees, N/mm.
//! Every edge field carries its unit in its name (`camber_deg`, `x_mm`), see CONVENTIONS.md.

use glam::DVec3;

/// Millimetres per metre.
const MM_PER_M: f64 = 1000.0;

/// Length in mm to metres.
pub fn mm_to_m(mm: f64) -> f64 {
    mm / MM_PER_M
}

/// Length in metres to mm.
pub fn m_to_mm(m: f64) -> f64 {
    m * MM_PER_M
}

/// A point given in mm to metres.
pub fn point_mm_to_m(mm: [f64; 3]) -> DVec3 {
    DVec3::from_array(mm) / MM_PER_M
}

/// A point in metres to mm.
pub fn point_m_to_mm(m: DVec3) -> [f64; 3] {
    (m * MM_PER_M).to_array()
}

/// Angle in degrees to radians.
pub fn deg_to_rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// Angle in radians to degrees.
pub fn rad_to_deg(rad: f64) -> f64 {
    rad.to_degrees()
}

/// An angle rate per metre of travel (rad/m) to degrees per mm (deg/mm).
pub fn rad_per_m_to_deg_per_mm(rate: f64) -> f64 {
    rate.to_degrees() / MM_PER_M
}

/// Degrees per mm (deg/mm) to rad/m.
pub fn deg_per_mm_to_rad_per_m(rate: f64) -> f64 {
    rate.to_radians() * MM_PER_M
}

/// Seconds per hour over metres per kilometre: 1 m/s = 3.6 km/h.
const KPH_PER_MPS: f64 = 3.6;

/// Speed in km/h to m/s.
pub fn kph_to_mps(kph: f64) -> f64 {
    kph / KPH_PER_MPS
}

/// Speed in m/s to km/h.
pub fn mps_to_kph(mps: f64) -> f64 {
    mps * KPH_PER_MPS
}

/// A linear rate (or force per length) in N/m to N/mm.
pub fn n_per_m_to_n_per_mm(rate: f64) -> f64 {
    rate / MM_PER_M
}

/// A linear rate in N/mm to N/m.
pub fn n_per_mm_to_n_per_m(rate: f64) -> f64 {
    rate * MM_PER_M
}

/// A torsional rate in N·m/rad to N·m/deg.
pub fn nm_per_rad_to_nm_per_deg(rate: f64) -> f64 {
    rate.to_radians()
}

/// A torsional rate in N·m/deg to N·m/rad.
pub fn nm_per_deg_to_nm_per_rad(rate: f64) -> f64 {
    rate.to_degrees()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_invert_each_other() {
        assert_eq!(m_to_mm(mm_to_m(123.5)), 123.5);
        assert!((rad_to_deg(deg_to_rad(37.25)) - 37.25).abs() < 1e-12);
        let rate = 0.0123;
        assert!((deg_per_mm_to_rad_per_m(rad_per_m_to_deg_per_mm(rate)) - rate).abs() < 1e-15);
        assert!((mps_to_kph(kph_to_mps(100.0)) - 100.0).abs() < 1e-12);
        assert!((n_per_m_to_n_per_mm(n_per_mm_to_n_per_m(25.0)) - 25.0).abs() < 1e-12);
        assert!((nm_per_rad_to_nm_per_deg(nm_per_deg_to_nm_per_rad(7.0)) - 7.0).abs() < 1e-12);
        // 1 N·m/deg is 57.3 N·m/rad: a degree is the smaller angle.
        assert!((nm_per_deg_to_nm_per_rad(1.0) - 57.29577951308232).abs() < 1e-12);
        assert_eq!(
            point_m_to_mm(point_mm_to_m([1.0, -2.0, 3.0])),
            [1.0, -2.0, 3.0]
        );
    }

    #[test]
    fn one_degree_per_metre_is_a_thousandth_of_a_degree_per_mm() {
        assert!((rad_per_m_to_deg_per_mm(1.0_f64.to_radians()) - 0.001).abs() < 1e-15);
    }
}
