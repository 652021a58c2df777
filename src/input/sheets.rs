//! The named sheets of an input, read from a workbook (calamine: xlsx, xlsm, xls, xlsb, ods) or
//! from a folder of CSV files named after the sheets (`Aircraft.csv`, `Stations.csv`, …).

use std::path::Path;

use calamine::{open_workbook_auto, Data, Reader};

use crate::error::{Error, InputError, Location};
use crate::input::table::{Cell, Table};

/// Largest input file accepted [bytes]; larger files are refused before they are opened.
pub const MAX_INPUT_BYTES: u64 = 1 << 30;

/// The raw sheets of one input, by name, in file order.
#[derive(Debug, Clone)]
pub struct SheetSet {
    /// The input as the user named it (file or folder).
    pub display_name: String,
    /// Sheet names and their raw grids (first row, first column, cells).
    sheets: Vec<RawSheet>,
}

#[derive(Debug, Clone)]
struct RawSheet {
    name: String,
    /// File the sheet came from (the workbook, or the CSV file in a folder).
    file: String,
    first_row: usize,
    first_col: usize,
    grid: Vec<Vec<Cell>>,
}

impl SheetSet {
    /// Sheet names in file order.
    pub fn names(&self) -> Vec<&str> {
        self.sheets.iter().map(|s| s.name.as_str()).collect()
    }

    /// The sheet `name` (case-insensitive) as a [`Table`], or `None` when absent.
    pub fn table(&self, name: &str) -> Result<Option<Table>, InputError> {
        match self.sheets.iter().find(|s| s.name.eq_ignore_ascii_case(name)) {
            None => Ok(None),
            Some(s) => Table::from_grid(&s.file, &s.name, s.grid.clone(), s.first_row, s.first_col).map(Some),
        }
    }

    /// The sheet `name`, or an error listing the sheets that exist.
    pub fn required_table(&self, name: &str) -> Result<Table, InputError> {
        self.table(name)?.ok_or_else(|| {
            let have = self.names().join(", ");
            let mut e = InputError::new(
                Location::file(&self.display_name),
                format!("missing sheet '{name}' (sheets found: {})", if have.is_empty() { "none" } else { &have }),
            );
            if let Some(near) = self
                .names()
                .into_iter()
                .find(|n| crate::input::table::edit_distance(&n.to_lowercase(), &name.to_lowercase()) <= 2)
            {
                e = e.with_hint(format!("did you mean '{name}' instead of '{near}'?"));
            }
            e
        })
    }

    /// Every sheet as (name, first row, first column, grid), in file order.
    pub fn raw(&self) -> impl Iterator<Item = (&str, usize, usize, &[Vec<Cell>])> {
        self.sheets.iter().map(|s| (s.name.as_str(), s.first_row, s.first_col, s.grid.as_slice()))
    }

    /// Replace the cells of sheet `name` (case-insensitive), keeping its file and its origin
    /// (first row and column), so that locations in messages stay those of the input. Returns
    /// false, changing nothing, when there is no such sheet. `wingbox sweep` varies `Aircraft`
    /// parameters this way and rebuilds the model with [`crate::input::aircraft::build_aircraft`].
    pub fn replace_grid(&mut self, name: &str, grid: Vec<Vec<Cell>>) -> bool {
        match self.sheets.iter_mut().find(|s| s.name.eq_ignore_ascii_case(name)) {
            Some(s) => {
                s.grid = grid;
                true
            }
            None => false,
        }
    }

    /// Build a set from in-memory grids (tests, importers).
    pub fn from_grids(display_name: &str, sheets: Vec<(String, Vec<Vec<Cell>>)>) -> SheetSet {
        SheetSet {
            display_name: display_name.to_string(),
            sheets: sheets
                .into_iter()
                .map(|(name, grid)| RawSheet { name, file: display_name.to_string(), first_row: 1, first_col: 0, grid })
                .collect(),
        }
    }
}

/// Read every sheet of a workbook, or every `*.csv` of a folder.
pub fn read_sheets(path: &Path) -> Result<SheetSet, Error> {
    let display = path.display().to_string();
    let meta = std::fs::metadata(path).map_err(|source| Error::Io { path: display.clone(), source })?;
    if meta.is_dir() {
        return read_csv_folder(path, &display);
    }
    if meta.len() > MAX_INPUT_BYTES {
        return Err(InputError::new(
            Location::file(&display),
            format!("file is {} MB; wingbox reads input files up to {} MB", meta.len() >> 20, MAX_INPUT_BYTES >> 20),
        )
        .into());
    }
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    match ext.as_str() {
        "xlsx" | "xlsm" | "xlsb" | "xls" | "xla" | "xlam" | "ods" => read_workbook(path, &display),
        "csv" => Err(InputError::new(
            Location::file(&display),
            "a single CSV file is not an aircraft: give the folder that holds Aircraft.csv, Stations.csv, …",
        )
        .into()),
        _ => Err(InputError::new(
            Location::file(&display),
            format!("expected a workbook (.xlsx, .xlsm, .xls, .xlsb, .ods) or a folder of CSV files, found '.{ext}'"),
        )
        .into()),
    }
}

fn data_to_cell(d: &Data) -> Cell {
    match d {
        Data::Empty => Cell::Empty,
        Data::Float(v) => Cell::Number(*v),
        Data::Int(v) => Cell::Number(*v as f64),
        Data::String(s) => Cell::Text(s.clone()),
        Data::Bool(b) => Cell::Bool(*b),
        Data::Error(e) => Cell::Error(format!("{e}")),
        Data::DateTime(dt) => Cell::DateTime(dt.as_f64()),
        Data::DateTimeIso(_) | Data::DurationIso(_) => Cell::DateTime(f64::NAN),
    }
}

fn read_workbook(path: &Path, display: &str) -> Result<SheetSet, Error> {
    let mut wb = open_workbook_auto(path).map_err(|e| {
        InputError::new(Location::file(display), format!("cannot read the workbook: {e}"))
            .with_hint("is it a real spreadsheet file, saved and not password-protected?")
    })?;
    let names: Vec<String> = wb.sheet_names().to_vec();
    let mut sheets = Vec::new();
    for name in names {
        let range = match wb.worksheet_range(&name) {
            Ok(r) => r,
            // chart sheets and other non-cell sheets have no range: skip them
            Err(_) => continue,
        };
        let (first_row, first_col) = range.start().map(|(r, c)| (r as usize + 1, c as usize)).unwrap_or((1, 0));
        let grid = range.rows().map(|r| r.iter().map(data_to_cell).collect()).collect();
        sheets.push(RawSheet { name, file: display.to_string(), first_row, first_col, grid });
    }
    Ok(SheetSet { display_name: display.to_string(), sheets })
}

fn read_csv_folder(dir: &Path, display: &str) -> Result<SheetSet, Error> {
    let entries = std::fs::read_dir(dir).map_err(|source| Error::Io { path: display.to_string(), source })?;
    let mut files: Vec<_> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("csv")))
        .collect();
    files.sort();
    let mut sheets = Vec::new();
    for f in files {
        let name = f.file_stem().and_then(|s| s.to_str()).unwrap_or("").to_string();
        let file_display = f.display().to_string();
        let grid = read_csv_grid(&f, &file_display)?;
        sheets.push(RawSheet { name, file: file_display, first_row: 1, first_col: 0, grid });
    }
    Ok(SheetSet { display_name: display.to_string(), sheets })
}

/// Read a CSV file into a grid of text cells. The delimiter is a comma, or a semicolon or tab
/// when the first non-blank line has one of those and no comma. A UTF-8 byte-order mark is
/// skipped; text that is not UTF-8 is refused with its line.
pub fn read_csv_grid(path: &Path, display: &str) -> Result<Vec<Vec<Cell>>, Error> {
    let meta = std::fs::metadata(path).map_err(|source| Error::Io { path: display.to_string(), source })?;
    if meta.len() > MAX_INPUT_BYTES {
        return Err(InputError::new(Location::file(display), "CSV file larger than 1024 MB").into());
    }
    let bytes = std::fs::read(path).map_err(|source| Error::Io { path: display.to_string(), source })?;
    Ok(parse_csv_bytes(&bytes, display)?)
}

/// Parse CSV bytes into a grid (see [`read_csv_grid`]).
pub fn parse_csv_bytes(bytes: &[u8], display: &str) -> Result<Vec<Vec<Cell>>, InputError> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let text = match std::str::from_utf8(bytes) {
        Ok(t) => t,
        Err(e) => {
            let line = 1 + bytes[..e.valid_up_to()].iter().filter(|&&b| b == b'\n').count();
            return Err(InputError::new(Location::line(display, line), "expected UTF-8 text, found other bytes")
                .with_hint("save the CSV as UTF-8"));
        }
    };
    let first = text.lines().find(|l| !l.trim().is_empty()).unwrap_or("");
    let delimiter = if !first.contains(',') && first.contains(';') {
        b';'
    } else if !first.contains(',') && first.contains('\t') {
        b'\t'
    } else {
        b','
    };
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .delimiter(delimiter)
        .from_reader(text.as_bytes());
    let mut grid = Vec::new();
    let mut expected_line = 1u64;
    for rec in rdr.records() {
        let rec = rec.map_err(|e| {
            let line = e.position().map(|p| p.line() as usize).unwrap_or(0);
            InputError::new(Location::line(display, line), format!("malformed CSV: {e}"))
        })?;
        // keep sheet rows equal to file lines: the csv reader skips empty lines, so count the
        // newlines before the record's first byte and pad with blank rows
        let line = match rec.position() {
            Some(p) => {
                let bytes = text.as_bytes();
                let mut start = (p.byte() as usize).min(bytes.len());
                // the position may point at the skipped empty lines before the record
                while start < bytes.len() && matches!(bytes[start], b'\n' | b'\r') {
                    start += 1;
                }
                1 + bytes[..start].iter().filter(|&&b| b == b'\n').count() as u64
            }
            None => expected_line,
        };
        while expected_line < line {
            grid.push(Vec::new());
            expected_line += 1;
        }
        grid.push(rec.iter().map(|s| if s.trim().is_empty() { Cell::Empty } else { Cell::Text(s.to_string()) }).collect());
        expected_line = line + 1;
    }
    Ok(grid)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_rows_are_file_lines_and_blank_lines_end_tables() {
        let grid = parse_csv_bytes(b"y [m],chord [m]\n0,2\n1,2\n\n5,5\n", "S.csv").unwrap();
        let tab = Table::from_grid("S.csv", "Stations", grid, 1, 0).unwrap();
        assert_eq!(tab.rows.len(), 2);
        assert_eq!(tab.rows[1].sheet_row, 3);
        assert_eq!(tab.rows_after_blank, 1);
    }

    #[test]
    fn semicolon_csv_is_read_and_bom_skipped() {
        let grid = parse_csv_bytes("\u{feff}y [m];chord [m]\n0;2,5\n".as_bytes(), "S.csv").unwrap();
        assert_eq!(grid[0][0], Cell::Text("y [m]".into()));
        assert_eq!(grid[1][1], Cell::Text("2,5".into()));
    }

    #[test]
    fn non_utf8_is_refused_with_its_line() {
        let e = parse_csv_bytes(b"y [m]\n0\n\xB0\n", "S.csv").unwrap_err();
        assert_eq!(e.to_string(), "S.csv:3: expected UTF-8 text, found other bytes (save the CSV as UTF-8)");
    }
}
