//! CSV records as the program's tables read them, through the csv crate (RFC 4180: quoted
//! fields, commas inside quotes, CRLF): every field trimmed, blank lines and lines starting `#`
//! skipped, each record with its 1-based line in the file so that a message can name it.

/// One record: its line in the file and its fields, trimmed.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub line: usize,
    pub fields: Vec<String>,
}

impl Record {
    /// The fields as `&str`.
    pub fn cells(&self) -> Vec<&str> {
        self.fields.iter().map(String::as_str).collect()
    }
}

/// A file the CSV reader cannot split into records (invalid UTF-8, an unterminated quote at
/// the end), with the line where it stopped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}: {message}")]
pub struct CsvError {
    pub line: usize,
    pub message: String,
}

/// The records of `text` (a leading byte-order mark dropped).
///
/// # Errors
/// [`CsvError`] where the reader fails.
pub fn records(text: &str) -> Result<Vec<Record>, CsvError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let mut out = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| CsvError {
            line: e.position().map_or(0, |p| p.line() as usize),
            message: e.to_string(),
        })?;
        let line = record
            .position()
            .map_or(0, |p| line_at(text, p.byte() as usize));
        let fields: Vec<String> = record.iter().map(str::to_owned).collect();
        let blank = fields.iter().all(String::is_empty) && fields.len() <= 1;
        if blank || fields.first().is_some_and(|f| f.starts_with('#')) {
            continue;
        }
        out.push(Record { line, fields });
    }
    Ok(out)
}

/// The 1-based line of the first character at or after `byte` that is not a line break (the
/// reader puts a record after blank lines at the first of them).
fn line_at(text: &str, byte: usize) -> usize {
    let bytes = text.as_bytes();
    let start = (byte.min(bytes.len())..bytes.len())
        .find(|&i| !matches!(bytes[i], b'\n' | b'\r'))
        .unwrap_or(bytes.len());
    1 + bytes[..start].iter().filter(|&&b| b == b'\n').count()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_fields_comments_blank_lines_and_line_numbers() {
        let text = "\u{feff}# a comment\nname, x\n\n\"uca, front\" , 1.5 \r\n# another\nb,2\n";
        let rows = records(text).expect("reads");
        assert_eq!(rows.len(), 3);
        assert_eq!((rows[0].line, rows[0].cells()), (2, vec!["name", "x"]));
        assert_eq!(
            (rows[1].line, rows[1].cells()),
            (4, vec!["uca, front", "1.5"])
        );
        assert_eq!((rows[2].line, rows[2].cells()), (6, vec!["b", "2"]));
    }

    #[test]
    fn a_row_of_empty_fields_is_kept_for_the_caller_to_reject() {
        let rows = records("a,b\n,,\n").expect("reads");
        assert_eq!(rows[1].cells(), vec!["", "", ""]);
    }
}
