//! CSV that a spreadsheet opens as data, never as formulas: the OWASP CSV-injection rule
//! (OWASP, "CSV Injection": a cell that begins with `=`, `+`, `-`, `@`, a tab or a carriage
//! return is run as a formula by Excel and LibreOffice; prefix it with a single quote and
//! enclose it in double quotes). wingbox writes text from its inputs (material, case and point
//! mass names, error messages) into the sweep table and the beam exports, so every text field
//! goes through [`cell`], and records are written by [`record`] (RFC 4180 quoting).
//!
//! Numbers are left alone: `-3.5` begins with `-` but is a number to every spreadsheet.

use std::borrow::Cow;

/// The characters that make a spreadsheet read a cell as a formula.
const TRIGGERS: [char; 6] = ['=', '+', '-', '@', '\t', '\r'];

fn starts_with_trigger(text: &str) -> bool {
    text.starts_with(TRIGGERS)
}

/// Whether `text` is already guarded: a single quote, then a trigger character.
fn is_guarded(text: &str) -> bool {
    text.strip_prefix('\'').is_some_and(starts_with_trigger)
}

/// `text` as a CSV cell that no spreadsheet runs: prefixed with `'` when it begins with a
/// trigger character and is not a number.
pub fn cell(text: &str) -> Cow<'_, str> {
    if starts_with_trigger(text) && text.trim().parse::<f64>().is_err() {
        Cow::Owned(format!("'{text}"))
    } else {
        Cow::Borrowed(text)
    }
}

/// One CSV record with its line end: every field through [`cell`], and quoted when it holds a
/// comma, a double quote or a line break (RFC 4180) or is a guarded formula-like text (OWASP:
/// quoted and prefixed).
pub fn record<S: AsRef<str>>(fields: &[S]) -> String {
    let mut line = String::new();
    for (i, f) in fields.iter().enumerate() {
        if i > 0 {
            line.push(',');
        }
        let text = cell(f.as_ref());
        let quote = is_guarded(&text) || text.contains([',', '"', '\n', '\r']);
        if quote {
            line.push('"');
            line.push_str(&text.replace('"', "\"\""));
            line.push('"');
        } else {
            line.push_str(&text);
        }
    }
    line.push('\n');
    line
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formula_like_cells_are_prefixed_and_quoted() {
        assert_eq!(
            record(&["=HYPERLINK(\"x\")", "-3.5", "+1e3", "@SUM(A1)", "ok", "a,b"]),
            "\"'=HYPERLINK(\"\"x\"\")\",-3.5,+1e3,\"'@SUM(A1)\",ok,\"a,b\"\n"
        );
        assert_eq!(record(&["-1+cmd|' /C calc'!A0", "\tx", "\rx"]), "\"'-1+cmd|' /C calc'!A0\",\"'\tx\",\"'\rx\"\n");
        // a record read back and written again is unchanged (sweep --merge)
        let once = record(&["=1+1"]);
        let mut rdr = csv::ReaderBuilder::new().has_headers(false).from_reader(once.as_bytes());
        let field = rdr.records().next().unwrap().unwrap()[0].to_string();
        assert_eq!(field, "'=1+1");
        assert_eq!(record(&[field]), once);
    }
}
