//! JSON output: one writer for every command (serde_json, so strings are escaped and a
//! non-finite number is `null`, which JSON has in place of NaN).

use serde_json::{Map, Value};

/// Puts `value` under a registry key: a dotted key (`at_0_5_hz.yaw_rate_gain_per_s`) goes into
/// the object its first segment names, made where it is missing.
pub(crate) fn insert_dotted(map: &mut Map<String, Value>, key: &str, value: Value) {
    match key.split_once('.') {
        Some((section, inner)) => {
            let entry = map
                .entry(section.to_owned())
                .or_insert_with(|| Value::Object(Map::new()));
            if let Some(object) = entry.as_object_mut() {
                object.insert(inner.to_owned(), value);
            }
        }
        None => {
            map.insert(key.to_owned(), value);
        }
    }
}

/// `value` pretty-printed (two-space indent), with a final newline.
pub(crate) fn pretty(value: &Value) -> String {
    format!("{value:#}\n")
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn escapes_strings_and_writes_missing_numbers_as_null() {
        let text = pretty(&json!({"name": "a\"b\\c", "x": f64::NAN, "y": 1.5}));
        let back: Value = serde_json::from_str(&text).expect("valid JSON");
        assert_eq!(back["name"], "a\"b\\c");
        assert!(back["x"].is_null());
        assert_eq!(back["y"], 1.5);
        assert!(text.ends_with("}\n"));
    }
}
