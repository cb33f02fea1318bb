//! JSON output: one writer for every command (serde_json, so strings are escaped and a
//! non-finite number is `null`, which JSON has in place of NaN).

use serde_json::Value;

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
