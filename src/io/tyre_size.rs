//! Tyre sizes as a sidewall gives them, read and written.
//!
//! - ISO metric (ETRTO): `205/55 R16` = section width 205 mm, aspect ratio 55 % (sidewall
//!   height / width), rim diameter 16 in; `R` (radial) may be `ZR`, `-` or a space, and a load
//!   index and speed rating after the rim (`205/55 R16 91V`) are ignored.
//! - Flotation (racing and Formula Student): `20.5x7.0-13` = overall diameter 20.5 in, section
//!   width 7.0 in, rim 13 in (`x` or `×`, `-` or `R` before the rim).
//!
//! The unloaded radius: metric `rim/2 + width · aspect`, flotation `diameter/2`.

use crate::kinematics::TyreSize;
use crate::units::{inch_to_m, m_to_inch, m_to_mm, mm_to_m, pct_to_fraction};

/// A text that is no tyre size, for the caller to place at its key and line.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TyreSizeError {
    #[error(
        "`{0}` is not a tyre size: expected ISO metric `205/55 R16` or flotation `20.5x7.0-13`"
    )]
    NotASize(String),
    #[error("`{0}`: the tyre's diameter is no larger than its rim's")]
    SmallerThanRim(String),
}

/// The size `text` names.
///
/// # Errors
/// [`TyreSizeError`] saying which form was expected.
pub fn parse_tyre_size(text: &str) -> Result<TyreSize, TyreSizeError> {
    let expected = || TyreSizeError::NotASize(text.to_owned());
    let number = |s: &str| -> Result<f64, TyreSizeError> {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite() && *v > 0.0)
            .ok_or_else(expected)
    };
    let compact: String = text.trim().to_ascii_uppercase();
    let size = if let Some((width, rest)) = compact.split_once('/') {
        // 205/55 R16 [91V]: the aspect ends where the construction letter or separator starts.
        let split = rest
            .find(|c: char| !(c.is_ascii_digit() || c == '.'))
            .ok_or_else(expected)?;
        let (aspect, rest) = rest.split_at(split);
        let rest = rest.trim_start_matches([' ', 'Z', 'R', 'B', 'D', '-']);
        let rim_end = rest
            .find(|c: char| !(c.is_ascii_digit() || c == '.'))
            .unwrap_or(rest.len());
        TyreSize::Metric {
            width: mm_to_m(number(width)?),
            aspect: pct_to_fraction(number(aspect)?),
            rim: inch_to_m(number(&rest[..rim_end])?),
        }
    } else {
        let compact = compact.replace('×', "X");
        let (diameter, rest) = compact.split_once('X').ok_or_else(expected)?;
        let (width, rim) = rest
            .split_once('-')
            .or_else(|| rest.split_once('R'))
            .ok_or_else(expected)?;
        TyreSize::Flotation {
            diameter: inch_to_m(number(diameter)?),
            width: inch_to_m(number(width)?),
            rim: inch_to_m(number(rim)?),
        }
    };
    if size.unloaded_radius() * 2.0 <= size.rim() {
        return Err(TyreSizeError::SmallerThanRim(text.to_owned()));
    }
    Ok(size)
}

/// The size as its sidewall writes it (`205/55 R16`, `20.5x7-13`); reads back exactly.
pub fn format_tyre_size(size: &TyreSize) -> String {
    use super::number::format_decimal;
    match *size {
        TyreSize::Metric { width, aspect, rim } => format!(
            "{}/{} R{}",
            format_decimal(m_to_mm(width)),
            format_decimal(crate::units::fraction_to_pct(aspect)),
            format_decimal(m_to_inch(rim))
        ),
        TyreSize::Flotation {
            diameter,
            width,
            rim,
        } => format!(
            "{}x{}-{}",
            format_decimal(m_to_inch(diameter)),
            format_decimal(m_to_inch(width)),
            format_decimal(m_to_inch(rim))
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metric_and_flotation_sizes_give_their_radius_by_hand() {
        // 205/55 R16: 16 in / 2 = 203.2 mm, + 205 × 0.55 = 112.75 mm → 315.95 mm.
        let saloon = parse_tyre_size("205/55 R16").unwrap();
        assert!((saloon.unloaded_radius() - 0.31595).abs() < 1e-12);
        assert!((saloon.width() - 0.205).abs() < 1e-15);
        for same in ["205/55R16", "205/55 ZR16 91V", "205/55-16", " 205/55 r16 "] {
            assert_eq!(parse_tyre_size(same).unwrap(), saloon, "{same}");
        }
        // Hoosier 20.5x7.0-13: 20.5 in / 2 = 260.35 mm.
        let fs = parse_tyre_size("20.5x7.0-13").unwrap();
        assert!((fs.unloaded_radius() - 0.26035).abs() < 1e-12);
        assert!((fs.width() - 7.0 * 0.0254).abs() < 1e-15);
        assert_eq!(parse_tyre_size("20.5×7.0R13").unwrap(), fs);
    }

    #[test]
    fn a_size_reads_back_as_it_was_written() {
        for text in ["205/55 R16", "225/40 R18.5", "20.5x7-13", "18x6-10"] {
            let size = parse_tyre_size(text).unwrap();
            assert_eq!(parse_tyre_size(&format_tyre_size(&size)).unwrap(), size);
        }
    }

    #[test]
    fn what_is_not_a_size_says_what_was_expected() {
        for bad in [
            "",
            "205",
            "205/55",
            "205/x R16",
            "20.5x7.0",
            "-205/55 R16",
            "205/0 R16",
        ] {
            let err = parse_tyre_size(bad).unwrap_err().to_string();
            assert!(err.contains("tyre") || err.contains("rim"), "{bad}: {err}");
        }
    }
}
