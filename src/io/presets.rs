//! The designs shipped in `presets/`, compiled in so the program always has them.

use crate::kinematics::Design;

use super::design_file::{DesignError, parse_design};

/// Every shipped design: (file stem, TOML text). The first is the built-in default.
pub const PRESETS: &[(&str, &str)] = &[
    ("saloon", include_str!("../../presets/saloon.toml")),
    ("hatchback", include_str!("../../presets/hatchback.toml")),
    (
        "saloon_subframe",
        include_str!("../../presets/saloon_subframe.toml"),
    ),
    (
        "saloon_flexible_subframe",
        include_str!("../../presets/saloon_flexible_subframe.toml"),
    ),
    (
        "formula_student",
        include_str!("../../presets/formula_student.toml"),
    ),
];

/// The built-in default design (the double-wishbone saloon).
///
/// # Errors
/// Only if the shipped file is broken, which the preset tests rule out.
pub fn default_design() -> Result<Design, DesignError> {
    parse_design(PRESETS[0].1)
}

/// A shipped design by file stem (`saloon`, `hatchback`, `formula_student`).
pub fn preset(name: &str) -> Option<Result<Design, DesignError>> {
    PRESETS
        .iter()
        .find(|(stem, _)| *stem == name)
        .map(|(_, text)| parse_design(text))
}
