//! Tyre property files (`.tir`, the TNO/Adams layout) read into a [`Pac2002`]: `[SECTION]`
//! lines, `KEY = value` with `$` or `!` comments and quoted strings, `{…}` table headers and
//! their rows (`[SHAPE]`) skipped. `[UNITS]` is honoured (LENGTH meter or mm, FORCE newton,
//! ANGLE radian or degree, MASS kg, TIME second); `[MODEL] PROPERTY_FILE_FORMAT` must be
//! PAC2002 (anything else, MF 6.1 say, is an error naming it); a coefficient the file leaves out
//! is 0 and a scaling factor 1 (`tyre::Coefficient`); keys the formulas do not read (rolling
//! resistance, overturning, pressure terms) are read past. Every error names the line and key.

use crate::kinematics::Side;
use crate::tyre::{Coefficient, Pac2002};

/// A `.tir` file that cannot be read: its line (1-based), the key where there is one.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}{}: {message}", key.as_ref().map_or(String::new(), |k| format!(", `{k}`")))]
pub struct TirError {
    pub line: usize,
    pub key: Option<String>,
    pub message: String,
}

fn error(line: usize, key: Option<&str>, message: impl Into<String>) -> TirError {
    TirError {
        line,
        key: key.map(str::to_owned),
        message: message.into(),
    }
}

/// A value as written: a number, or a string (quotes dropped).
fn value_of(raw: &str) -> &str {
    let cut = raw.find(['$', '!']).map_or(raw, |at| &raw[..at]).trim();
    cut.trim_matches(|c| c == '\'' || c == '"')
}

/// Reads a PAC2002 property file.
///
/// # Errors
/// [`TirError`]: another property-file format, an unknown unit, a number that is not one, a
/// missing UNLOADED_RADIUS or FNOMIN, a dimension that is not positive.
pub fn parse_tir(text: &str) -> Result<Pac2002, TirError> {
    let mut section = String::new();
    let mut format_line = None;
    let mut length = 1.0;
    let mut side = Side::Left;
    let mut tyre = Pac2002::new(Side::Left, 0.0, 0.0);
    let mut radius = None;
    let mut nominal = None;
    let mut stiffness = None;
    let mut in_table = false;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('$') || trimmed.starts_with('!') {
            continue;
        }
        if let Some(name) = trimmed.strip_prefix('[') {
            let Some(name) = name.split(']').next().filter(|_| name.contains(']')) else {
                return Err(error(
                    line,
                    None,
                    format!("`{trimmed}`: a section header is [NAME]"),
                ));
            };
            section = name.trim().to_ascii_uppercase();
            in_table = false;
            continue;
        }
        if trimmed.starts_with('{') {
            in_table = true;
            continue;
        }
        let Some((key, raw_value)) = trimmed.split_once('=') else {
            if in_table {
                continue;
            }
            return Err(error(
                line,
                None,
                format!("`{trimmed}`: expected KEY = value"),
            ));
        };
        let key = key.trim().to_ascii_uppercase();
        let value = value_of(raw_value);
        let number = || {
            value
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| error(line, Some(&key), format!("`{value}` is not a number")))
        };
        match (section.as_str(), key.as_str()) {
            ("UNITS", "LENGTH") => length = length_unit(value, line, &key)?,
            ("UNITS", "FORCE" | "ANGLE" | "MASS" | "TIME") => {
                expect_unit(value, accepted_units(&key), line, &key)?;
            }
            ("MODEL", "PROPERTY_FILE_FORMAT") => {
                if !value.eq_ignore_ascii_case("PAC2002") {
                    return Err(error(
                        line,
                        Some(&key),
                        format!(
                            "`{value}`: only PAC2002 property files are read (not MF 6.1, PAC2006 or others)"
                        ),
                    ));
                }
                format_line = Some(line);
            }
            ("MODEL", "TYRESIDE") => side = tyre_side(value, line, &key)?,
            ("DIMENSION", "UNLOADED_RADIUS") => radius = Some((number()? * length, line)),
            ("DIMENSION", "WIDTH") => tyre.width = number()? * length,
            ("VERTICAL", "FNOMIN") => nominal = Some((number()?, line)),
            ("VERTICAL", "VERTICAL_STIFFNESS") => stiffness = Some((number()? / length, line)),
            ("VERTICAL", "VERTICAL_DAMPING") => tyre.vertical_damping = number()? / length,
            ("VERTICAL", "DREFF") => tyre.rolling_radius[0] = number()?,
            ("VERTICAL", "BREFF") => tyre.rolling_radius[1] = number()?,
            ("VERTICAL", "FREFF") => tyre.rolling_radius[2] = number()?,
            (_, key_name) => {
                if let Some(c) = Coefficient::from_key(key_name) {
                    tyre.set(c, number()?);
                }
            }
        }
    }
    let end = text.lines().count().max(1);
    tyre.side = side;
    checked(
        tyre,
        Found {
            format_line,
            radius,
            nominal,
            stiffness,
        },
        end,
    )
}

/// The keys a file must give, found where (line), for [`checked`].
struct Found {
    format_line: Option<usize>,
    radius: Option<(f64, usize)>,
    nominal: Option<(f64, usize)>,
    stiffness: Option<(f64, usize)>,
}

/// `tyre` with the sizes found set, each checked (positive, present), `end` the file's last
/// line (where a missing key is reported).
fn checked(mut tyre: Pac2002, found: Found, end: usize) -> Result<Pac2002, TirError> {
    let Found {
        format_line,
        radius,
        nominal,
        stiffness,
    } = found;
    if format_line.is_none() {
        return Err(error(
            end,
            Some("PROPERTY_FILE_FORMAT"),
            "the [MODEL] section does not say PAC2002",
        ));
    }
    let positive = |found: Option<(f64, usize)>, key: &str| match found {
        Some((v, _)) if v > 0.0 => Ok(v),
        Some((v, line)) => Err(error(line, Some(key), format!("{v} must be positive"))),
        None => Err(error(end, Some(key), "missing")),
    };
    tyre.unloaded_radius = positive(radius, "UNLOADED_RADIUS")?;
    tyre.nominal_load = positive(nominal, "FNOMIN")?;
    if let Some(found) = stiffness {
        tyre.vertical_stiffness = positive(Some(found), "VERTICAL_STIFFNESS")?;
    }
    if tyre.get(Coefficient::LFZO) <= 0.0 {
        return Err(error(
            end,
            Some("LFZO"),
            "the nominal load's scale must be positive",
        ));
    }
    Ok(tyre)
}

/// `[UNITS] LENGTH`: metres per the file's length unit.
fn length_unit(value: &str, line: usize, key: &str) -> Result<f64, TirError> {
    match value.to_ascii_lowercase().as_str() {
        "meter" | "meters" | "metre" | "m" => Ok(1.0),
        "mm" | "millimeter" | "millimeters" => Ok(crate::units::mm_to_m(1.0)),
        other => Err(error(
            line,
            Some(key),
            format!("`{other}`: expected meter or mm"),
        )),
    }
}

/// The names `[UNITS] FORCE`, `ANGLE`, `MASS` and `TIME` may give: SI only (angles in radians
/// or degrees, the coefficients being dimensionless either way).
fn accepted_units(key: &str) -> &'static [&'static str] {
    match key {
        "FORCE" => &["newton", "n"],
        "ANGLE" => &["radian", "radians", "rad", "deg", "degree", "degrees"],
        "MASS" => &["kg", "kilogram"],
        _ => &["second", "seconds", "s", "sec"],
    }
}

/// `[MODEL] TYRESIDE`: the side the coefficients are for.
fn tyre_side(value: &str, line: usize, key: &str) -> Result<Side, TirError> {
    match value.to_ascii_uppercase().as_str() {
        "LEFT" | "SYMMETRIC" => Ok(Side::Left),
        "RIGHT" => Ok(Side::Right),
        other => Err(error(
            line,
            Some(key),
            format!("`{other}`: expected LEFT or RIGHT"),
        )),
    }
}

fn expect_unit(value: &str, accepted: &[&str], line: usize, key: &str) -> Result<(), TirError> {
    if accepted.iter().any(|a| value.eq_ignore_ascii_case(a)) {
        Ok(())
    } else {
        Err(error(
            line,
            Some(key),
            format!("`{value}`: expected {}", accepted[0]),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str = "[UNITS]\nLENGTH = 'mm'\n[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC2002' $ the format\nTYRESIDE = 'RIGHT'\n[DIMENSION]\nUNLOADED_RADIUS = 300 ! mm\n[VERTICAL]\nFNOMIN = 4000\nVERTICAL_STIFFNESS = 200\n[SHAPE]\n{radial width}\n1.0 0.0\n[LATERAL_COEFFICIENTS]\nPCY1 = 1.3\nQSX1 = 0.1\n";

    #[test]
    fn units_sides_defaults_and_tables_are_read() {
        let t = parse_tir(MINIMAL).expect("reads");
        assert_eq!(t.side, Side::Right);
        assert!((t.unloaded_radius - 0.3).abs() < 1e-12);
        assert!(
            (t.vertical_stiffness - 2e5).abs() < 1e-6,
            "N/mm read as N/m"
        );
        assert_eq!(t.get(Coefficient::PCY1), 1.3);
        assert_eq!(t.get(Coefficient::PDY1), 0.0, "left out: 0");
        assert_eq!(t.get(Coefficient::LMUY), 1.0, "a scale left out: 1");
    }

    #[test]
    fn damaged_files_name_the_line_and_key() {
        for (from, to, line, key) in [
            ("'PAC2002'", "'MF_61'", 4, "PROPERTY_FILE_FORMAT"),
            ("'mm'", "'furlong'", 2, "LENGTH"),
            ("PCY1 = 1.3", "PCY1 = 1,3", 15, "PCY1"),
            (
                "UNLOADED_RADIUS = 300",
                "UNLOADED_RADIUS = -3",
                7,
                "UNLOADED_RADIUS",
            ),
            ("TYRESIDE = 'RIGHT'", "TYRESIDE = 'UP'", 5, "TYRESIDE"),
        ] {
            let text = MINIMAL.replace(from, to);
            let e = parse_tir(&text).expect_err(to);
            assert_eq!((e.line, e.key.as_deref()), (line, Some(key)), "{to}: {e}");
        }
        let e = parse_tir("[MODEL]\nFOO = 1\n").expect_err("no format");
        assert_eq!(e.key.as_deref(), Some("PROPERTY_FILE_FORMAT"), "{e}");
        for cut in 0..MINIMAL.len() {
            let _ = parse_tir(&MINIMAL[..cut]);
        }
    }
}
