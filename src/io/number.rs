//! How numbers are written to files, so that what is written reads back the same.

use crate::units::m_to_mm;

/// Decimal places written for lengths in mm and angles in degrees: 1e-9 mm is a nanometre,
/// far below any manufacturing tolerance, and enough that a value typed with up to nine
/// decimals is written back character for character.
const DECIMALS: usize = 9;

/// A value with nine decimal places, trailing zeros trimmed: `123.4`, `-0.5`, `0`.
///
/// Rounding to a fixed number of places (rather than printing the shortest round-trip form of
/// the binary value) hides the m <-> mm conversion error: 123.4 mm stored as 0.1234 m comes back
/// as 123.39999999999999 mm, which this writes as `123.4`.
pub(crate) fn format_decimal(value: f64) -> String {
    let mut s = format!("{value:.DECIMALS$}");
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" { "0".into() } else { s }
}

/// A length given in metres, written in mm.
pub(crate) fn format_mm(metres: f64) -> String {
    format_decimal(m_to_mm(metres))
}

/// A bound or a value in a message: plain where it is short (`0.5`, `300`), in e-notation where
/// the digits would hide its size (`1e12`, not `1000000000000`; `1e-9`).
pub(crate) fn readable(v: f64) -> String {
    let magnitude = v.abs();
    if magnitude != 0.0 && magnitude.is_finite() && !(1e-3..1e6).contains(&magnitude) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversion_noise_is_hidden() {
        assert_eq!(format_mm(123.4 / 1000.0), "123.4");
        assert_eq!(format_decimal(-0.0), "0");
        assert_eq!(format_decimal(-1e-12), "0");
        assert_eq!(format_decimal(1500.0), "1500");
        assert_eq!(format_decimal(-2.25), "-2.25");
    }

    #[test]
    fn bounds_in_messages_show_their_size() {
        assert_eq!(readable(1e12), "1e12");
        assert_eq!(readable(1e-9), "1e-9");
        assert_eq!(readable(300.0), "300");
        assert_eq!(readable(0.5), "0.5");
        assert_eq!(readable(0.0), "0");
    }
}
