//! Edits to a design file's text that keep everything the user wrote: comments, blank lines,
//! key order, number formatting of untouched values, other tables. `import-hardpoints` uses it,
//! so importing a table into a commented design changes only the point lines (toml_edit).

use toml_edit::{Array, DocumentMut, Item, Table, Value};

use crate::kinematics::{AxlePosition, Hardpoints, PointId};

use super::hardpoint_csv::HardpointTable;
use super::number::format_mm;

/// A design text that cannot be edited (it was read by [`super::parse_design`] first, so
/// this means a structure the editor does not expect).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EditError {
    #[error("the design is not valid TOML: {0}")]
    Syntax(String),
    #[error("the design has no [{0}] table")]
    NoAxle(&'static str),
    #[error("`{0}` is not a table")]
    NotTable(String),
}

/// `text` with the hardpoints of the axle at `position` replaced by `table.left` and its
/// `right_hardpoints` by `table.right` (removed when empty). Points that stay keep their
/// comments; points no longer in the table are removed; new ones are appended.
///
/// # Errors
/// [`EditError`] for text that is not TOML or lacks the axle.
pub(crate) fn replace_hardpoints(
    text: &str,
    position: AxlePosition,
    table: &HardpointTable,
) -> Result<String, EditError> {
    let mut doc: DocumentMut = text
        .parse()
        .map_err(|e: toml_edit::TomlError| EditError::Syntax(e.message().to_owned()))?;
    let axle_name = position.name();
    let axle = doc
        .get_mut(axle_name)
        .and_then(Item::as_table_like_mut)
        .ok_or(EditError::NoAxle(axle_name))?;
    for (key, points) in [
        ("hardpoints", &table.left),
        ("right_hardpoints", &table.right),
    ] {
        if points.is_empty() && key == "right_hardpoints" {
            axle.remove(key);
            continue;
        }
        if axle.get(key).is_none() {
            axle.insert(key, Item::Table(Table::new()));
        }
        let points_table = axle
            .get_mut(key)
            .and_then(Item::as_table_like_mut)
            .ok_or_else(|| EditError::NotTable(format!("{axle_name}.{key}")))?;
        set_points(points_table, points);
    }
    Ok(doc.to_string())
}

/// Sets every point of `points` in `table` (mm, as [`format_mm`] writes them), keeping the
/// decoration (comments, spacing) of keys that were there, and removes the others.
fn set_points(table: &mut dyn toml_edit::TableLike, points: &Hardpoints) {
    let stale: Vec<String> = table
        .iter()
        .map(|(k, _)| k.to_owned())
        .filter(|k| PointId::from_name(k).is_none_or(|id| points.get(id).is_none()))
        .collect();
    for key in stale {
        table.remove(&key);
    }
    for (id, p) in points.iter() {
        let name = id.name();
        let mut array = Array::new();
        for c in [p.x, p.y, p.z] {
            // `230` stays an integer and `190.75` a float, as a person writes them.
            let text = format_mm(c);
            let value = text
                .parse::<Value>()
                .unwrap_or_else(|_| Value::from(crate::units::m_to_mm(c)));
            array.push(value);
        }
        match table.get_mut(name).and_then(Item::as_value_mut) {
            Some(existing) => {
                let decor = existing.decor().clone();
                *existing = Value::Array(array);
                *existing.decor_mut() = decor;
            }
            None => {
                table.insert(name, Item::Value(Value::Array(array)));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::{parse_design, presets::PRESETS};
    use crate::kinematics::PointId;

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
}
