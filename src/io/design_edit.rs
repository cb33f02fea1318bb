//! Edits to a design file's text that keep everything the user wrote: comments, blank lines,
//! key order, number formatting of untouched values (toml_edit). Saving over a design file
//! (the app's Save, `setup --out`) and `import-hardpoints` go through [`merged_design`], so a
//! commented design changes only on the lines whose values changed.

use toml_edit::{DocumentMut, Item, Table, Value};

use crate::kinematics::{AxlePosition, Design};

use super::design_file::design_document;
use super::hardpoint_csv::HardpointTable;

/// A design text that cannot be edited (it was read by [`super::parse_design`] first, so
/// this means a structure the editor does not expect).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EditError {
    #[error("the design is not valid TOML: {0}")]
    Syntax(String),
    #[error("the design: {0}")]
    Design(String),
    #[error("the design has no [{0}] axle")]
    NoAxle(&'static str),
}

/// `text` with the hardpoints of the axle at `position` replaced by `table.left` and its
/// `right_hardpoints` by `table.right` (removed when empty), through [`merged_design`]: points
/// that stay keep their comments; points no longer in the table are removed; new ones are
/// appended.
///
/// # Errors
/// [`EditError`] for text that is not a design or lacks the axle.
pub(crate) fn replace_hardpoints(
    text: &str,
    position: AxlePosition,
    table: &HardpointTable,
) -> Result<String, EditError> {
    let mut design = super::parse_design(text).map_err(|e| EditError::Design(e.to_string()))?;
    let axle = design
        .axle_mut(position)
        .ok_or(EditError::NoAxle(position.name()))?;
    axle.hardpoints = table.left.clone();
    axle.right_overrides = table.right.clone();
    merged_design(text, &design)
}

/// `previous` (a design file as the user keeps it) rewritten to hold `design`: every key whose
/// value is unchanged keeps its text, its comments and its place; a changed value is replaced
/// in place with its comments kept; keys the design no longer has are removed and new ones
/// appended to their table, except a value the file read the same without (a default it left
/// out). The result is checked: it reads back as exactly the design that
/// [`super::write_design`] writes, or that text is returned instead (nothing is ever saved wrong).
///
/// # Errors
/// [`EditError::Syntax`] where `previous` is not TOML.
pub fn merged_design(previous: &str, design: &Design) -> Result<String, EditError> {
    let mut doc: DocumentMut = previous
        .parse()
        .map_err(|e: toml_edit::TomlError| EditError::Syntax(e.message().to_owned()))?;
    let fresh = design_document(design);
    let mut added = Vec::new();
    merge_table(
        doc.as_table_mut(),
        fresh.as_table(),
        &mut Vec::new(),
        &mut added,
    );
    let fresh = fresh.to_string();
    let Ok(target) = super::parse_design(&fresh) else {
        return Ok(fresh);
    };
    let reads_as_target =
        |doc: &DocumentMut| super::parse_design(&doc.to_string()).is_ok_and(|back| back == target);
    // A value the file left out and the writer spells (a default: `rack_on = "body"`) stays
    // left out where the file reads the same without it.
    for path in &added {
        let mut without = doc.clone();
        if remove_at(without.as_table_mut(), path) && reads_as_target(&without) {
            doc = without;
        }
    }
    Ok(if reads_as_target(&doc) {
        doc.to_string()
    } else {
        fresh
    })
}

/// `old` made to hold what `new` holds, keeping what it can of `old`'s text (see
/// [`merged_design`]); the key path of each value appended is pushed to `added`.
fn merge_table(old: &mut Table, new: &Table, at: &mut Vec<String>, added: &mut Vec<Vec<String>>) {
    let stale: Vec<String> = old
        .iter()
        .map(|(k, _)| k.to_owned())
        .filter(|k| !new.contains_key(k))
        .collect();
    for key in stale {
        old.remove(&key);
    }
    for (key, item) in new.iter() {
        at.push(key.to_owned());
        match (old.get_mut(key), item) {
            (Some(Item::Table(o)), Item::Table(n)) => merge_table(o, n, at, added),
            (Some(Item::ArrayOfTables(o)), Item::ArrayOfTables(n)) if o.len() == n.len() => {
                for (o, n) in o.iter_mut().zip(n.iter()) {
                    merge_table(o, n, &mut Vec::new(), &mut Vec::new());
                }
            }
            (Some(Item::Value(o)), Item::Value(n)) => {
                if !same_value(o, n) {
                    let decor = o.decor().clone();
                    *o = n.clone();
                    *o.decor_mut() = decor;
                }
            }
            (None, Item::Value(_)) => {
                old.insert(key, item.clone());
                added.push(at.clone());
            }
            _ => {
                old.insert(key, item.clone());
            }
        }
        at.pop();
    }
}

/// Removes the value at `path` (table keys from the root); whether there was one.
fn remove_at(table: &mut Table, path: &[String]) -> bool {
    match path {
        [] => false,
        [key] => table.remove(key).is_some(),
        [key, rest @ ..] => match table.get_mut(key) {
            Some(Item::Table(inner)) => remove_at(inner, rest),
            _ => false,
        },
    }
}

/// Whether two values hold the same data, whatever their text (`230` and `230.0`).
fn same_value(a: &Value, b: &Value) -> bool {
    let number = |v: &Value| v.as_float().or_else(|| v.as_integer().map(|i| i as f64));
    match (a, b) {
        (Value::String(x), Value::String(y)) => x.value() == y.value(),
        (Value::Boolean(x), Value::Boolean(y)) => x.value() == y.value(),
        (Value::Array(x), Value::Array(y)) => {
            x.len() == y.len() && x.iter().zip(y.iter()).all(|(x, y)| same_value(x, y))
        }
        _ => matches!((number(a), number(b)), (Some(x), Some(y)) if x == y),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::{parse_design, presets::PRESETS};
    use crate::kinematics::{Hardpoints, PointId};

    #[test]
    fn comments_and_untouched_lines_survive_a_hardpoint_replacement() {
        let text = format!(
            "# my notes on this car\n{}",
            PRESETS[0].1.replacen(
                "lca_front = [230, 355, 124]",
                "lca_front = [230, 355, 124] # moved for the 2027 car",
                1
            )
        );
        let design = parse_design(&text).expect("parses");
        let front = design.front.as_ref().expect("front");
        let mut left = front.hardpoints.clone();
        let moved = left.get(PointId::LcaFront).expect("p") + glam::DVec3::new(0.0, 0.0, 0.0025);
        left.set(PointId::LcaFront, moved);
        let mut right = Hardpoints::default();
        right.set(PointId::TierodInner, glam::DVec3::new(-0.145, -0.375, 0.2));
        let edited = replace_hardpoints(
            &text,
            AxlePosition::Front,
            &HardpointTable {
                left: left.clone(),
                right: right.clone(),
            },
        )
        .expect("edits");
        assert!(edited.starts_with("# my notes on this car\n"), "{edited}");
        assert!(
            edited.contains("lca_front = [230, 355, 126.5] # moved for the 2027 car"),
            "{edited}"
        );
        let back = parse_design(&edited).expect("the edited file parses");
        let back_front = back.front.as_ref().expect("front");
        assert_eq!(back_front.hardpoints, left);
        assert_eq!(back_front.right_overrides, right);
        assert_eq!(back.rear, design.rear, "the other axle is untouched");
        // Every line of the original that does not hold a point is still there.
        for line in text.lines().filter(|l| !l.contains(" = [")) {
            assert!(edited.contains(line), "lost `{line}`");
        }
    }

    #[test]
    fn saving_over_a_commented_design_changes_only_what_changed() {
        use crate::kinematics::SpringSpec;
        let text = PRESETS[0].1.replacen(
            "rate_n_per_mm = 42",
            "rate_n_per_mm = 42 # softer for 2027?",
            1,
        );
        let mut design = parse_design(&text).expect("parses");
        let front = design.front.as_mut().expect("front");
        let elastics = front.elastics.as_mut().expect("elastics");
        elastics.spring = Some(SpringSpec::AtSpring(38_000.0));
        elastics.damper = None;
        front.hardpoints.remove(PointId::ArbPivot);
        let merged = merged_design(&text, &design).expect("merges");
        assert!(
            merged.contains("rate_n_per_mm = 38 # softer for 2027?"),
            "{merged}"
        );
        assert!(
            !merged.contains("[front.damper]"),
            "the removed table is gone"
        );
        assert!(merged.contains("[rear.damper]"), "the other axle's stays");
        assert_eq!(parse_design(&merged).expect("reads back"), design);
        // Every comment line and every table header not removed is where it was, in order.
        let kept = |t: &str| -> Vec<String> {
            t.lines()
                .filter(|l| {
                    l.starts_with('#') || (l.starts_with('[') && !l.contains("front.damper"))
                })
                .map(str::to_owned)
                .collect()
        };
        assert_eq!(kept(&merged), kept(&text));
        // The lines of the rear axle are untouched, byte for byte.
        let rear = |t: &str| t[t.find("[rear]").expect("rear")..].to_owned();
        assert_eq!(rear(&merged), rear(&text));
    }

    #[test]
    fn a_merge_that_would_read_back_differently_falls_back_to_the_fresh_text() {
        // An inline table where the writer makes a table: merged key by key it is replaced
        // whole, and the result still reads back as the design.
        let design = parse_design(PRESETS[0].1).expect("parses");
        let merged = merged_design("name = 'old'\nvehicle = { wheelbase_mm = 1 }\n", &design)
            .expect("merges");
        assert_eq!(parse_design(&merged).expect("reads back"), design);
        assert!(matches!(
            merged_design("= broken", &design),
            Err(EditError::Syntax(_))
        ));
    }
}
