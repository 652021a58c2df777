//! Writing tables into workbook sheets: `key [unit]` headers with a cell note each, number
//! formats, frozen header row, autofilter and column widths, in a fixed order so the bytes are
//! reproducible.

use rust_xlsxwriter::{Format, FormatAlign, Formula, Note, Worksheet, XlsxError};

/// A cell to write.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Nothing.
    Empty,
    /// A number (written empty when not finite).
    Number(f64),
    /// Text.
    Text(String),
    /// A formula with its cached result.
    Formula(String, f64),
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Value::Number(v)
    }
}
impl From<&str> for Value {
    fn from(v: &str) -> Self {
        Value::Text(v.to_string())
    }
}
impl From<String> for Value {
    fn from(v: String) -> Self {
        Value::Text(v)
    }
}
impl From<Option<f64>> for Value {
    fn from(v: Option<f64>) -> Self {
        v.map_or(Value::Empty, Value::Number)
    }
}

/// How a numeric column is shown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NumberFormat {
    /// General.
    General,
    /// Fixed decimals.
    Fixed(u8),
    /// Scientific with 4 decimals.
    Scientific,
}

impl NumberFormat {
    fn code(self) -> String {
        match self {
            NumberFormat::General => "General".into(),
            NumberFormat::Fixed(0) => "0".into(),
            NumberFormat::Fixed(d) => format!("0.{}", "0".repeat(d as usize)),
            NumberFormat::Scientific => "0.0000E+00".into(),
        }
    }
}

/// A column of a table: header `key [unit]`, the note on the header (meaning, formula,
/// source), and the number format.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// Header text, `key [unit]`.
    pub header: String,
    /// Cell note of the header.
    pub note: String,
    /// Number format of the data cells.
    pub format: NumberFormat,
}

impl Column {
    /// A column `key [unit]` with a note and a format.
    pub fn new(key: &str, unit: &str, format: NumberFormat, note: &str) -> Column {
        let header = if unit.is_empty() { key.to_string() } else { format!("{key} [{unit}]") };
        Column { header, note: note.to_string(), format }
    }
}

/// Shared formats of a workbook.
#[derive(Debug, Clone)]
pub struct Formats {
    /// Header cells.
    pub header: Format,
    /// Title cells.
    pub title: Format,
}

impl Default for Formats {
    fn default() -> Self {
        Formats {
            header: Format::new().set_bold().set_text_wrap().set_align(FormatAlign::Top).set_background_color("#DCE6F1"),
            title: Format::new().set_bold().set_font_size(13),
        }
    }
}

/// Write a number with `format` (empty cell for non-finite values).
pub fn write_value(ws: &mut Worksheet, row: u32, col: u16, v: &Value, format: &Format) -> Result<(), XlsxError> {
    match v {
        Value::Empty => {}
        Value::Number(x) if x.is_finite() => {
            ws.write_number_with_format(row, col, *x, format)?;
        }
        Value::Number(_) => {}
        Value::Text(s) => {
            ws.write_string(row, col, s)?;
        }
        Value::Formula(f, cached) => {
            let formula = Formula::new(f).set_result(format_cached(*cached));
            ws.write_formula_with_format(row, col, formula, format)?;
        }
    }
    Ok(())
}

/// The cached result text of a formula: the shortest decimal that reads back to the same f64.
pub fn format_cached(v: f64) -> String {
    if v.is_finite() {
        format!("{v:?}")
    } else {
        "0".into()
    }
}

/// Write a table with its header at `row0`; `cell(r, c)` gives data row r, column c.
/// Returns the row after the table. Freezing and filters are the caller's choice.
pub fn write_table(
    ws: &mut Worksheet,
    formats: &Formats,
    row0: u32,
    columns: &[Column],
    n_rows: usize,
    mut cell: impl FnMut(usize, usize) -> Value,
) -> Result<u32, XlsxError> {
    let data_formats: Vec<Format> = columns.iter().map(|c| Format::new().set_num_format(c.format.code())).collect();
    for (c, col) in columns.iter().enumerate() {
        ws.write_string_with_format(row0, c as u16, &col.header, &formats.header)?;
        if !col.note.is_empty() {
            ws.insert_note(row0, c as u16, &Note::new(&col.note).set_author("wingbox").add_author_prefix(false).set_width(360).set_height(140))?;
        }
        let width = (col.header.chars().count() as f64 * 0.9).clamp(9.0, 28.0);
        ws.set_column_width(c as u16, width)?;
    }
    for r in 0..n_rows {
        for (c, f) in data_formats.iter().enumerate() {
            write_value(ws, row0 + 1 + r as u32, c as u16, &cell(r, c), f)?;
        }
    }
    Ok(row0 + 1 + n_rows as u32)
}

/// Column letters of a 0-based column (A, B, …, AA).
pub fn col_letter(col: usize) -> String {
    crate::error::column_letters(col)
}
