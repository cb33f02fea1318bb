//! The axis conventions other tools print their tables in (docs/definitions.md "Frame and units"),
//! as named presets for every import and export. Inside the program everything stays ISO 8855.
//!
//! | name | X | Y | Z | as used by |
//! |---|---|---|---|---|
//! | `iso` | forward | left | up | ISO 8855, Chrono, this program |
//! | `lotus` | rearward | right | up | Lotus SHARK, VVASE |
//! | `adams` | rearward | right | up | Adams/Car |
//! | `sae` | forward | right | down | SAE J670 |
//!
//! The origin is the same point in all four, lengths stay mm at the edges. Toe (+ = toe-in) and
//! camber (+ = top outward) are per-wheel angles that read the same in all four, so only
//! coordinates change. A file or sheet always says which convention it is in
//! ([`Convention::stamp`]); reading one that says another than asked for is an error, never a
//! silent conversion.

use glam::DVec3;

/// An axis convention.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Convention {
    #[default]
    Iso,
    Lotus,
    Adams,
    Sae,
}

impl Convention {
    pub const ALL: [Convention; 4] = [
        Convention::Iso,
        Convention::Lotus,
        Convention::Adams,
        Convention::Sae,
    ];

    /// `iso`, `lotus`, `adams` or `sae`.
    pub fn name(self) -> &'static str {
        match self {
            Convention::Iso => "iso",
            Convention::Lotus => "lotus",
            Convention::Adams => "adams",
            Convention::Sae => "sae",
        }
    }

    /// The convention named `name` (case-insensitive).
    pub fn from_name(name: &str) -> Option<Convention> {
        Convention::ALL
            .into_iter()
            .find(|c| c.name().eq_ignore_ascii_case(name.trim()))
    }

    /// Its axes in words: `X rearward, Y right, Z up; mm`.
    pub fn axes(self) -> &'static str {
        match self {
            Convention::Iso => "X forward, Y left, Z up; mm",
            Convention::Lotus | Convention::Adams => "X rearward, Y right, Z up; mm",
            Convention::Sae => "X forward, Y right, Z down; mm",
        }
    }

    /// The signs that take ISO 8855 axes to this convention's: each axis is ISO's or its
    /// opposite (a rotation of 180° about Z for Lotus/Adams, about X for SAE), so the map is its
    /// own inverse.
    fn signs(self) -> DVec3 {
        match self {
            Convention::Iso => DVec3::ONE,
            Convention::Lotus | Convention::Adams => DVec3::new(-1.0, -1.0, 1.0),
            Convention::Sae => DVec3::new(1.0, -1.0, -1.0),
        }
    }

    /// An ISO 8855 point (or vector) in this convention's axes.
    pub fn from_iso(self, p: DVec3) -> DVec3 {
        p * self.signs()
    }

    /// A point (or vector) given in this convention's axes, in ISO 8855.
    pub fn to_iso(self, p: DVec3) -> DVec3 {
        p * self.signs()
    }

    /// The line a file carries to say which convention it is in: `convention: lotus (X
    /// rearward, Y right, Z up; mm)`.
    pub fn stamp(self) -> String {
        format!("convention: {} ({})", self.name(), self.axes())
    }

    /// The convention a stamp line (as [`Convention::stamp`] writes it, after any comment
    /// marker) names; `None` if the line is no stamp, `Some(Err(word))` for an unknown name.
    pub fn read_stamp(line: &str) -> Option<Result<Convention, ConventionError>> {
        let rest = line.trim().strip_prefix("convention:")?;
        let word = rest.split_whitespace().next().unwrap_or("");
        Some(Convention::from_name(word).ok_or_else(|| ConventionError::Unknown(word.to_owned())))
    }
}

impl std::fmt::Display for Convention {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A file's stated convention against the one asked for: what to read it in.
///
/// # Errors
/// The message when they differ, or when a file states none but another than ISO was asked
/// for (an unstamped table is ISO 8855, the program's own).
pub fn agree(
    stated: Option<Convention>,
    asked: Option<Convention>,
) -> Result<Convention, ConventionError> {
    match (stated, asked) {
        (Some(stated), Some(asked)) if stated != asked => {
            Err(ConventionError::Differs { stated, asked })
        }
        (Some(s), _) => Ok(s),
        (None, Some(Convention::Iso) | None) => Ok(Convention::Iso),
        (None, Some(asked)) => Err(ConventionError::Unstated { asked }),
    }
}

/// A convention a file names that is none, or one that is not what was asked for.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ConventionError {
    #[error("unknown convention `{0}`; expected iso, lotus, adams or sae")]
    Unknown(String),
    #[error(
        "the file says it is in the {stated} convention ({}), but {asked} was asked for: convert it or ask for {stated}",
        stated.axes()
    )]
    Differs {
        stated: Convention,
        asked: Convention,
    },
    #[error(
        "the file does not say its convention, so it is read as iso (the program's own), but {asked} was asked for: add the line `# {}` to say so",
        asked.stamp()
    )]
    Unstated { asked: Convention },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_convention_maps_a_point_with_all_coordinates_different_and_back() {
        let p = DVec3::new(1.5, 2.5, 3.5);
        assert_eq!(Convention::Iso.from_iso(p), p);
        assert_eq!(Convention::Lotus.from_iso(p), DVec3::new(-1.5, -2.5, 3.5));
        assert_eq!(Convention::Adams.from_iso(p), DVec3::new(-1.5, -2.5, 3.5));
        assert_eq!(Convention::Sae.from_iso(p), DVec3::new(1.5, -2.5, -3.5));
        for c in Convention::ALL {
            assert_eq!(c.to_iso(c.from_iso(p)), p);
            // A proper rotation: right-handed axes stay right-handed.
            let s = c.signs();
            assert_eq!(s.x * s.y * s.z, 1.0, "{c}");
            assert_eq!(Convention::read_stamp(&c.stamp()), Some(Ok(c)));
        }
    }

    #[test]
    fn a_stated_convention_wins_only_when_nothing_else_is_asked() {
        use Convention::*;
        assert_eq!(agree(Some(Lotus), None), Ok(Lotus));
        assert_eq!(agree(Some(Lotus), Some(Lotus)), Ok(Lotus));
        assert!(agree(Some(Lotus), Some(Sae)).is_err());
        assert_eq!(agree(None, None), Ok(Iso));
        assert!(
            agree(None, Some(Adams))
                .unwrap_err()
                .to_string()
                .contains("# convention: adams")
        );
        assert_eq!(
            Convention::read_stamp("convention: vvase"),
            Some(Err(ConventionError::Unknown("vvase".into())))
        );
        assert_eq!(Convention::read_stamp("name,x_mm"), None);
    }
}
