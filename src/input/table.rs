//! A sheet as a table of typed cells with `key [unit]` headers, from a workbook or a CSV file,
//! and the typed accessors that turn cells into SI numbers or text with located errors.

use crate::error::{InputError, Location};
use crate::input::units::{scale, si_factor, Dimension};

/// One cell value as read.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// Nothing in the cell.
    Empty,
    /// A number.
    Number(f64),
    /// Text (may still spell a number, e.g. a pasted "6.35").
    Text(String),
    /// TRUE/FALSE.
    Bool(bool),
    /// A spreadsheet error value (`#DIV/0!`).
    Error(String),
    /// A date or time (Excel serial) where a number may have been meant.
    DateTime(f64),
    /// A formula whose value was never saved (a workbook written by a program that does not
    /// calculate): its text, e.g. `=B2*2`.
    FormulaWithoutValue(String),
}

/// What to do about a formula without a saved value.
pub const FORMULA_HINT: &str = "open the workbook in Excel or LibreOffice and save it, so that its values are stored";

impl Cell {
    /// True for an empty cell or one holding only whitespace.
    pub fn is_blank(&self) -> bool {
        match self {
            Cell::Empty => true,
            Cell::Text(s) => s.trim().is_empty(),
            _ => false,
        }
    }
    /// How the cell reads to a user, for messages.
    pub fn describe(&self) -> String {
        match self {
            Cell::Empty => "an empty cell".into(),
            Cell::Number(v) => format!("{v}"),
            Cell::Text(s) => format!("\"{s}\""),
            Cell::Bool(b) => {
                if *b {
                    "TRUE".into()
                } else {
                    "FALSE".into()
                }
            }
            Cell::Error(e) => format!("the error value {e}"),
            Cell::DateTime(v) => format!("a date/time (serial {v})"),
            Cell::FormulaWithoutValue(f) => format!("a formula with no saved value ({})", formula_text(f)),
        }
    }
    /// The text of a cell for text-valued fields (numbers are printed).
    pub fn as_text(&self) -> Option<String> {
        match self {
            Cell::Text(s) => {
                let t = s.trim();
                if t.is_empty() {
                    None
                } else {
                    Some(t.to_string())
                }
            }
            Cell::Number(v) => Some(format!("{v}")),
            Cell::Bool(b) => Some(if *b { "true".into() } else { "false".into() }),
            _ => None,
        }
    }
}

/// A formula for a message: with its `=`, at most 60 characters.
fn formula_text(f: &str) -> String {
    let f = f.trim_start_matches('=');
    let short: String = f.chars().take(60).collect();
    format!("={short}{}", if f.chars().count() > 60 { "…" } else { "" })
}

/// Parse a number as a user would type it: surrounding spaces allowed; `1e3`, `-.5` accepted;
/// a decimal comma, thousands separators, units or `NaN`/`inf` are refused.
pub fn parse_number(text: &str) -> Option<f64> {
    let t = text.trim();
    if t.is_empty() {
        return None;
    }
    let lower = t.to_ascii_lowercase();
    if lower.contains("nan") || lower.contains("inf") {
        return None;
    }
    t.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// A column header `key [unit]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// 0-based column index in the sheet.
    pub index: usize,
    /// The header text as written.
    pub raw: String,
    /// Normalised key: lower case, trimmed, inner whitespace collapsed.
    pub key: String,
    /// Unit inside the brackets, if any.
    pub unit: Option<String>,
}

/// Split a header `chord \[m\]` into (`chord`, Some(`m`)). Parentheses `chord (m)` are accepted.
pub fn split_header(raw: &str) -> (String, Option<String>) {
    let t = raw.trim();
    for (open, close) in [('[', ']'), ('(', ')')] {
        if let (Some(a), true) = (t.rfind(open), t.ends_with(close)) {
            let key = normalise_key(&t[..a]);
            let unit = t[a + 1..t.len() - 1].trim().to_string();
            if !key.is_empty() {
                return (key, Some(unit));
            }
        }
    }
    (normalise_key(t), None)
}

/// Lower case, trimmed, whitespace collapsed.
pub fn normalise_key(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ").to_lowercase()
}

/// One data row.
#[derive(Debug, Clone, PartialEq)]
pub struct TableRow {
    /// 1-based row number in the sheet.
    pub sheet_row: usize,
    /// Cells aligned with [`Table::columns`].
    pub cells: Vec<Cell>,
}

/// A sheet read as a header row and data rows up to the first blank row.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// File the sheet came from (as the user named it).
    pub file: String,
    /// Sheet name (CSV: file stem).
    pub sheet: String,
    /// 1-based row of the header.
    pub header_row: usize,
    /// Columns with a header.
    pub columns: Vec<Column>,
    /// Data rows.
    pub rows: Vec<TableRow>,
    /// Non-blank rows after the blank row that ended the table (ignored, reported).
    pub rows_after_blank: usize,
}

impl Table {
    /// Build a table from a grid of cells (row-major, first row = sheet row `first_row`,
    /// first column = sheet column `first_col`). The header is the first non-blank row;
    /// the table ends at the first blank row.
    pub fn from_grid(
        file: &str,
        sheet: &str,
        grid: Vec<Vec<Cell>>,
        first_row: usize,
        first_col: usize,
    ) -> Result<Table, InputError> {
        let loc = |r: usize, c: usize| Location::cell(file, sheet, r, c);
        let mut iter = grid.into_iter().enumerate().skip_while(|(_, r)| r.iter().all(Cell::is_blank));
        let Some((hi, header)) = iter.next() else {
            return Err(InputError::new(
                Location::sheet(file, sheet),
                "the sheet is empty: expected a header row such as 'y [m] | chord [m] | ...'",
            ));
        };
        let header_row = first_row + hi;
        let mut columns: Vec<Column> = Vec::new();
        for (ci, cell) in header.iter().enumerate() {
            let col = first_col + ci;
            let raw = match cell {
                Cell::Empty => continue,
                Cell::Text(s) if s.trim().is_empty() => continue,
                Cell::Text(s) => s.clone(),
                other => {
                    return Err(InputError::new(
                        loc(header_row, col),
                        format!("expected a column header such as 'chord [m]', found {}", other.describe()),
                    ))
                }
            };
            let (key, unit) = split_header(&raw);
            if let Some(prev) = columns.iter().find(|c| c.key == key) {
                return Err(InputError::new(
                    loc(header_row, col).with_header(raw.trim()),
                    format!(
                        "duplicated column '{}' (already in column {})",
                        raw.trim(),
                        crate::error::column_letters(prev.index)
                    ),
                ));
            }
            columns.push(Column { index: col, raw: raw.trim().to_string(), key, unit });
        }
        let mut rows = Vec::new();
        let mut rows_after_blank = 0;
        let mut ended = false;
        for (ri, cells) in iter {
            let sheet_row = first_row + ri;
            if cells.iter().all(Cell::is_blank) {
                ended = true;
                continue;
            }
            if ended {
                rows_after_blank += 1;
                continue;
            }
            // data under no header is refused: it would be silently dropped
            for (ci, cell) in cells.iter().enumerate() {
                let col = first_col + ci;
                if !cell.is_blank() && !columns.iter().any(|c| c.index == col) {
                    return Err(InputError::new(
                        loc(sheet_row, col),
                        format!("value {} has no column header above it", cell.describe()),
                    )
                    .with_hint("add a header 'key [unit]' in the header row or delete the value"));
                }
            }
            let aligned =
                columns.iter().map(|c| cells.get(c.index - first_col).cloned().unwrap_or(Cell::Empty)).collect();
            rows.push(TableRow { sheet_row, cells: aligned });
        }
        Ok(Table { file: file.to_string(), sheet: sheet.to_string(), header_row, columns, rows, rows_after_blank })
    }

    /// Index (into `columns`) of the column with `key`. A column with a header but no value in
    /// any row (the template's unused columns) is as good as none: `None`, so that its default
    /// or alternative applies (an empty `h_front [m]` beside a filled `t_c [-]`).
    pub fn find(&self, key: &str) -> Option<usize> {
        self.find_header(key).filter(|&i| !self.is_empty_column(i))
    }

    /// Index of the column headed `key`, filled or not.
    fn find_header(&self, key: &str) -> Option<usize> {
        let k = normalise_key(key);
        self.columns.iter().position(|c| c.key == k)
    }

    /// True when the table has rows and column `col` is blank in every one of them.
    fn is_empty_column(&self, col: usize) -> bool {
        !self.rows.is_empty() && self.rows.iter().all(|r| r.cells.get(col).is_none_or(Cell::is_blank))
    }

    /// The column with `key`, or an error naming the sheet and the closest header.
    pub fn require(&self, key: &str, example: &str) -> Result<usize, InputError> {
        self.find(key).ok_or_else(|| self.missing(key, example))
    }

    /// The error for a missing column `key` (shown as `example`), with a "did you mean" hint
    /// when a header is close to it.
    pub fn missing(&self, key: &str, example: &str) -> InputError {
        if let Some(col) = self.find_header(key) {
            return InputError::new(
                self.header_location(col),
                format!("column '{}' has no values: expected '{example}' filled in every row", self.columns[col].raw),
            );
        }
        let mut e = InputError::new(
            Location::sheet(&self.file, &self.sheet).with_row(self.header_row),
            format!("missing column '{example}'"),
        );
        if let Some(near) = self.closest_header(key) {
            e = e.with_hint(format!("did you mean '{example}' instead of '{near}'?"));
        } else if let [only] = self.columns.as_slice() {
            // one header cell holding the whole header row: the delimiter was not recognised
            if let Some(d) = ['|', ';', '\t', ',', ':'].into_iter().find(|d| only.raw.contains(*d)) {
                let shown = if d == '\t' { "a tab".to_string() } else { format!("'{d}'") };
                e = e.with_hint(format!(
                    "the header row is one cell '{}': the columns are separated by {shown}; wingbox reads commas, semicolons or tabs",
                    only.raw
                ));
            }
        }
        e
    }

    /// The header most like `key` (edit distance ≤ 3), for "did you mean" hints.
    pub fn closest_header(&self, key: &str) -> Option<String> {
        let k = normalise_key(key);
        self.columns
            .iter()
            .map(|c| (edit_distance(&c.key, &k), c))
            .filter(|(d, c)| *d <= 3.min(k.len().max(1)) && c.key != k)
            .min_by_key(|(d, _)| *d)
            .map(|(_, c)| c.raw.clone())
    }

    /// Location of a cell given a row and a column position in `columns`, naming its header.
    pub fn location(&self, row: &TableRow, col: usize) -> Location {
        Location::cell(&self.file, &self.sheet, row.sheet_row, self.columns[col].index)
            .with_header(&self.columns[col].raw)
    }

    /// Location of the header cell of column `col`.
    pub fn header_location(&self, col: usize) -> Location {
        Location::cell(&self.file, &self.sheet, self.header_row, self.columns[col].index)
            .with_header(&self.columns[col].raw)
    }

    /// The SI factor of column `col` for quantity `dim`, or an error at the header cell.
    pub fn column_factor(&self, col: usize, dim: Dimension) -> Result<f64, InputError> {
        si_factor(self.columns[col].unit.as_deref(), dim)
            .map_err(|m| InputError::new(self.header_location(col), format!("in '{}': {m}", self.columns[col].raw)))
    }

    /// A numeric cell in SI, `None` when blank. Errors name the cell, the column and the value.
    pub fn number(&self, row: &TableRow, col: usize, dim: Dimension) -> Result<Option<f64>, InputError> {
        let factor = self.column_factor(col, dim)?;
        let raw = read_number(&row.cells[col], self.location(row, col), &self.columns[col].raw)?;
        Ok(raw.map(|v| scale(v, factor)))
    }

    /// A required numeric cell in SI.
    pub fn required_number(&self, row: &TableRow, col: usize, dim: Dimension) -> Result<f64, InputError> {
        self.number(row, col, dim)?.ok_or_else(|| {
            InputError::new(
                self.location(row, col),
                format!("expected a number in '{}', found an empty cell", self.columns[col].raw),
            )
        })
    }

    /// A text cell (trimmed), `None` when blank.
    pub fn text(&self, row: &TableRow, col: usize) -> Result<Option<String>, InputError> {
        match &row.cells[col] {
            Cell::Error(e) => Err(InputError::new(
                self.location(row, col),
                format!("expected text in '{}', found the error value {e}", self.columns[col].raw),
            )),
            c @ Cell::FormulaWithoutValue(_) => Err(InputError::new(
                self.location(row, col),
                format!("'{}' holds {}", self.columns[col].raw, c.describe()),
            )
            .with_hint(FORMULA_HINT)),
            c => Ok(c.as_text()),
        }
    }
}

/// A cell as a number (not yet unit-converted), with the cell's location in errors.
pub fn read_number(cell: &Cell, location: Location, column: &str) -> Result<Option<f64>, InputError> {
    let expected = format!("expected a number in '{column}'");
    match cell {
        Cell::Empty => Ok(None),
        Cell::Number(v) if v.is_finite() => Ok(Some(*v)),
        Cell::Number(v) => Err(InputError::new(location, format!("{expected}, found {v}"))),
        Cell::Text(s) if s.trim().is_empty() => Ok(None),
        Cell::Text(s) => match parse_number(s) {
            Some(v) => Ok(Some(v)),
            None => {
                let mut e = InputError::new(location, format!("{expected}, found \"{s}\""));
                let t = s.trim();
                if t.contains(',') && parse_number(&t.replace(',', ".")).is_some() {
                    e = e.with_hint("use a point as the decimal separator");
                } else if t.split_whitespace().count() == 2
                    && parse_number(t.split_whitespace().next().unwrap_or("")).is_some()
                {
                    e = e.with_hint("put the unit in the column header, e.g. 'chord [mm]', not in the cell");
                }
                Err(e)
            }
        },
        Cell::Bool(b) => {
            Err(InputError::new(location, format!("{expected}, found {}", if *b { "TRUE" } else { "FALSE" })))
        }
        Cell::Error(err) => Err(InputError::new(location, format!("{expected}, found the error value {err}"))
            .with_hint("fix the formula that produced it")),
        Cell::DateTime(_) => Err(InputError::new(location, format!("{expected}, found a date"))
            .with_hint("the cell is formatted as a date; format it as a number")),
        c @ Cell::FormulaWithoutValue(_) => {
            Err(InputError::new(location, format!("{expected}, found {}", c.describe())).with_hint(FORMULA_HINT))
        }
    }
}

/// Levenshtein distance (for "did you mean" hints).
pub fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t(s: &str) -> Cell {
        Cell::Text(s.into())
    }

    #[test]
    fn headers_split_into_key_and_unit() {
        assert_eq!(split_header("chord [m]"), ("chord".into(), Some("m".into())));
        assert_eq!(split_header("  Y  [ mm ] "), ("y".into(), Some("mm".into())));
        assert_eq!(split_header("fuel:inner [-]"), ("fuel:inner".into(), Some("-".into())));
        assert_eq!(split_header("name"), ("name".into(), None));
        assert_eq!(split_header("mass (kg)"), ("mass".into(), Some("kg".into())));
    }

    #[test]
    fn table_ends_at_blank_row_and_locates_cells() {
        let grid = vec![
            vec![Cell::Empty, Cell::Empty],
            vec![t("y [m]"), t("chord [mm]")],
            vec![Cell::Number(0.0), Cell::Number(6350.0)],
            vec![Cell::Number(1.0), t("6,35")],
            vec![Cell::Empty, Cell::Empty],
            vec![Cell::Number(9.0), Cell::Number(9.0)],
        ];
        let tab = Table::from_grid("a.xlsx", "Stations", grid, 1, 0).unwrap();
        assert_eq!(tab.header_row, 2);
        assert_eq!(tab.rows.len(), 2);
        assert_eq!(tab.rows_after_blank, 1);
        let c = tab.require("chord", "chord [m]").unwrap();
        assert_eq!(tab.number(&tab.rows[0], c, Dimension::Length).unwrap(), Some(6.35));
        let e = tab.number(&tab.rows[1], c, Dimension::Length).unwrap_err();
        assert_eq!(
            e.to_string(),
            "a.xlsx: Stations!B4 (chord [mm]): expected a number in 'chord [mm]', found \"6,35\" (use a point as the decimal separator)"
        );
    }

    #[test]
    fn duplicated_and_missing_headers_are_reported() {
        let grid = vec![vec![t("y [m]"), t("Y [mm]")]];
        let e = Table::from_grid("a.csv", "Stations", grid, 1, 0).unwrap_err();
        assert!(e.to_string().contains("a.csv line 1, column Y [mm]: duplicated column 'Y [mm]'"), "{e}");
        let grid = vec![vec![t("y [m]"), t("chrd [m]")]];
        let tab = Table::from_grid("a.csv", "Stations", grid, 1, 0).unwrap();
        let e = tab.require("chord", "chord [m]").unwrap_err();
        assert_eq!(
            e.to_string(),
            "a.csv line 1: missing column 'chord [m]' (did you mean 'chord [m]' instead of 'chrd [m]'?)"
        );
    }

    #[test]
    fn bad_cells_name_what_they_hold() {
        let loc = Location::cell("a.xlsx", "Stations", 3, 1);
        let e = read_number(&Cell::Error("#DIV/0!".into()), loc.clone(), "chord [m]").unwrap_err();
        assert!(e.to_string().contains("found the error value #DIV/0!"));
        let e = read_number(&Cell::DateTime(45000.0), loc.clone(), "chord [m]").unwrap_err();
        assert!(e.to_string().contains("found a date"));
        let e = read_number(&t("6.35 m"), loc.clone(), "chord [m]").unwrap_err();
        assert!(e.to_string().contains("put the unit in the column header"));
        assert_eq!(read_number(&t(" 6.35 "), loc.clone(), "c").unwrap(), Some(6.35));
        assert!(read_number(&t("NaN"), loc, "c").is_err());
    }

    #[test]
    fn values_without_header_are_refused() {
        let grid = vec![vec![t("y [m]"), Cell::Empty], vec![Cell::Number(1.0), Cell::Number(2.0)]];
        let e = Table::from_grid("a.csv", "Stations", grid, 1, 0).unwrap_err();
        assert!(e.to_string().starts_with("a.csv line 2, column 2: value 2 has no column header"), "{e}");
    }

    #[test]
    fn edit_distance_counts_edits() {
        assert_eq!(edit_distance("chord", "chord"), 0);
        assert_eq!(edit_distance("chrd", "chord"), 1);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }
}
