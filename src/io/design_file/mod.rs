//! Design files (TOML): reading, with errors that name the file, line, key and the expected
//! form, and writing.
//!
//! The format is documented in README.md ("Design files"). Lengths in mm, angles in degrees,
//! hardpoints as `[x, y, z]` for the LEFT corner in the ISO 8855 frame. Strict: unknown keys,
//! unknown or missing points, duplicated keys and non-finite numbers are errors.
//!
//! `schema` is what serde reads, `read` turns it into a [`Design`] one table at a time,
//! `write` writes a design back.
//!
//! [`Design`]: crate::kinematics::Design

use std::path::{Path, PathBuf};

mod read;
mod schema;
mod write;

pub use read::parse_design;
pub use write::{design_document, write_design};

use crate::study::InvalidDesign;

/// Shear modulus of spring steel (GPa), when a bar does not give its own.
pub(crate) const STEEL_SHEAR_MODULUS_GPA: f64 = 79.3;

/// The format version this program reads and writes.
pub(crate) const FORMAT_VERSION: i64 = 1;

/// A design file that cannot be read: where (file, 1-based line, dotted key), what is wrong,
/// and what the key expects. Every reading error is one of these.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignError {
    /// The file, once the caller that read it has named it ([`DesignError::in_file`]).
    pub file: Option<PathBuf>,
    pub line: usize,
    /// The dotted key (`front.hardpoints.lca_front`); `None` for a syntax error between keys.
    pub key: Option<String>,
    pub message: String,
    /// The form the key takes (`[x, y, z] in mm`), where the message does not already say it.
    pub expected: Option<String>,
}

impl DesignError {
    /// The same error, naming the file it came from.
    pub fn in_file(mut self, path: &Path) -> DesignError {
        self.file = Some(path.to_owned());
        self
    }
}

impl std::fmt::Display for DesignError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some(file) = &self.file {
            write!(f, "{}: ", file.display())?;
        }
        write!(f, "line {}: ", self.line)?;
        if let Some(key) = &self.key {
            write!(f, "`{key}`: ")?;
        }
        f.write_str(&self.message)?;
        if let Some(expected) = &self.expected {
            write!(f, " (expected {expected})")?;
        }
        Ok(())
    }
}

impl std::error::Error for DesignError {}

/// Whether a design made in memory (a study's sample, an edit) passes every check a design file
/// passes: written and read back, so one set of value checks (each key's legal range, what
/// the axle needs to build) serves files, studies and edits alike. The error names the key
/// (`front.compliance.bushings.lca_front.radial_n_per_mm: must be positive`), not a line of
/// the text made here.
///
/// # Errors
/// What the design file reader says of it.
pub fn check_design(design: &crate::kinematics::Design) -> Result<(), InvalidDesign> {
    parse_design(&write_design(design))
        .map(|_| ())
        .map_err(|e| InvalidDesign {
            key: e.key.clone(),
            message: e.message.clone(),
            expected: e.expected.clone(),
        })
}
