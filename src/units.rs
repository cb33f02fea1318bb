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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_invert_each_other() {
        assert_eq!(m_to_mm(mm_to_m(123.5)), 123.5);
        assert!((rad_to_deg(deg_to_rad(37.25)) - 37.25).abs() < 1e-12);
        let rate = 0.0123;
        assert!((deg_per_mm_to_rad_per_m(rad_per_m_to_deg_per_mm(rate)) - rate).abs() < 1e-15);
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
