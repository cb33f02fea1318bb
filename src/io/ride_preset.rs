//! Ride presets (`presets/springs/*.toml`): Olley-style target bands. Documented in README.md.

use serde::Deserialize;

use crate::ride::RidePreset;
use crate::units::deg_to_rad;

/// The shipped presets: (file stem, TOML text).
pub const RIDE_PRESETS: &[(&str, &str)] = &[
    (
        "olley_comfort",
        include_str!("../../presets/springs/olley_comfort.toml"),
    ),
    (
        "olley_sport",
        include_str!("../../presets/springs/olley_sport.toml"),
    ),
    (
        "formula_student",
        include_str!("../../presets/springs/formula_student.toml"),
    ),
    ("track", include_str!("../../presets/springs/track.toml")),
];

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PresetFile {
    name: String,
    front_ride_frequency_hz: [f64; 2],
    rear_to_front_frequency_ratio: f64,
    damping_ratio: f64,
    roll_gradient_deg_per_g: f64,
    front_lateral_load_transfer_share: f64,
    max_pitch_to_bounce_frequency_ratio: f64,
}

/// A ride preset that cannot be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RidePresetError {
    #[error("line {line}: {message}")]
    Syntax { line: usize, message: String },
    #[error("`{key}`: {message}")]
    Value { key: &'static str, message: String },
}

/// Reads a ride preset.
///
/// # Errors
/// [`RidePresetError`] for a syntax error, an unknown key, or a value out of range.
pub fn parse_ride_preset(text: &str) -> Result<RidePreset, RidePresetError> {
    let file: PresetFile = toml::from_str(text).map_err(|e| RidePresetError::Syntax {
        line: e.span().map_or(1, |s| {
            text[..s.start.min(text.len())].matches('\n').count() + 1
        }),
        message: e.message().trim().to_owned(),
    })?;
    let check = |key: &'static str, v: f64, lo: f64, hi: f64| {
        if v.is_finite() && v > lo && v <= hi {
            Ok(v)
        } else {
            Err(RidePresetError::Value {
                key,
                message: format!(
                    "{} is outside the allowed range: above {}, at most {}",
                    super::number::readable(v),
                    super::number::readable(lo),
                    super::number::readable(hi)
                ),
            })
        }
    };
    let [lo, hi] = file.front_ride_frequency_hz;
    check("front_ride_frequency_hz", lo, 0.0, 20.0)?;
    check("front_ride_frequency_hz", hi, lo, 20.0)?;
    Ok(RidePreset {
        name: file.name,
        front_frequency: (lo, hi),
        rear_to_front_ratio: check(
            "rear_to_front_frequency_ratio",
            file.rear_to_front_frequency_ratio,
            0.5,
            2.0,
        )?,
        damping_ratio: check("damping_ratio", file.damping_ratio, 0.0, 2.0)?,
        roll_gradient: check(
            "roll_gradient_deg_per_g",
            file.roll_gradient_deg_per_g,
            0.0,
            30.0,
        )
        .map(deg_to_rad)?,
        front_load_transfer_share: check(
            "front_lateral_load_transfer_share",
            file.front_lateral_load_transfer_share,
            0.0,
            1.0,
        )?,
        max_pitch_to_bounce_ratio: check(
            "max_pitch_to_bounce_frequency_ratio",
            file.max_pitch_to_bounce_frequency_ratio,
            1.0,
            5.0,
        )?,
    })
}

/// A shipped ride preset by file stem.
pub fn ride_preset(name: &str) -> Option<Result<RidePreset, RidePresetError>> {
    RIDE_PRESETS
        .iter()
        .find(|(stem, _)| *stem == name)
        .map(|(_, text)| parse_ride_preset(text))
}
