//! The named sheets of an input, read from a workbook (calamine: xlsx, xlsm, xls, xlsb, ods) or
//! from a folder of CSV files named after the sheets (`Aircraft.csv`, `Stations.csv`, …).

use std::path::Path;

use std::io::Cursor;

use calamine::{Data, DataRef, Reader};

use crate::error::{Error, InputError, Location};
use crate::input::table::{Cell, Table};

/// Largest input file accepted \[bytes\]; larger files are refused before they are opened.
pub const MAX_INPUT_BYTES: u64 = 1 << 30;

/// Largest total uncompressed size of the parts of a zipped workbook (xlsx, xlsm, xlsb, ods)
/// \[bytes\]: checked on the zip central directory before anything is inflated, so a zip bomb
/// (a small file whose sheet inflates to gigabytes) is refused instead of filling the memory.
pub const MAX_UNZIPPED_BYTES: u64 = 512 << 20;

/// Largest number of cells of one sheet's grid (the rectangle from A1-ish to the farthest
/// non-empty cell): 100 000 stations × 50 columns. A stray value far below or right of a
/// table would otherwise make a grid of billions of empty cells.
pub const MAX_SHEET_CELLS: usize = 5_000_000;

/// Largest number of lines of a CSV sheet (Excel's row limit).
pub const MAX_CSV_LINES: usize = 1_048_576;

/// Largest number of sheets (or CSV files in a folder) read.
pub const MAX_SHEETS: usize = 1_000;

/// Read a whole input file, refusing what is not a regular file (a folder, a device such as
/// `/dev/zero`, a pipe) and files over [`MAX_INPUT_BYTES`] — also when they grow while being
/// read — so no path typed in a cell can make wingbox read without end.
pub fn read_bounded(path: &Path) -> std::io::Result<Vec<u8>> {
    use std::io::Read;
    let meta = std::fs::metadata(path)?;
    if !meta.is_file() {
        return Err(std::io::Error::other("not a regular file"));
    }
    let too_big = || {
        std::io::Error::other(format!(
            "file is {} MB; wingbox reads input files up to {} MB",
            meta.len() >> 20,
            MAX_INPUT_BYTES >> 20
        ))
    };
    if meta.len() > MAX_INPUT_BYTES {
        return Err(too_big());
    }
    let mut bytes = Vec::with_capacity(usize::try_from(meta.len()).unwrap_or(0));
    std::fs::File::open(path)?.take(MAX_INPUT_BYTES + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(too_big());
    }
    Ok(bytes)
}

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
            let have = crate::error::cut_list(&self.names());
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

    /// Add sheet `name` (its cells from `file`, e.g. the sheets `wingbox::input::exports` made
    /// from the exports of a CSV folder); false, changing nothing, when the set has a sheet of
    /// that name (case-insensitive) already.
    pub fn add_sheet(&mut self, name: &str, file: &str, grid: Vec<Vec<Cell>>) -> bool {
        if self.sheets.iter().any(|s| s.name.eq_ignore_ascii_case(name)) {
            return false;
        }
        self.sheets.push(RawSheet { name: name.to_string(), file: file.to_string(), first_row: 1, first_col: 0, grid });
        true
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
    check_input_size(meta.len(), &display)?;
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    match ext.as_str() {
        "xlsx" | "xlsm" | "xlsb" | "xls" | "xla" | "xlam" | "ods" => {
            let bytes = read_bounded(path).map_err(|source| Error::Io { path: display.clone(), source })?;
            Ok(read_workbook_bytes(&bytes, &display)?)
        }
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

/// Input files are read whole: refuse one larger than [`MAX_INPUT_BYTES`].
fn check_input_size(len: u64, display: &str) -> Result<(), InputError> {
    if len > MAX_INPUT_BYTES {
        return Err(InputError::new(
            Location::file(display),
            format!("file is {} MB; wingbox reads input files up to {} MB", len >> 20, MAX_INPUT_BYTES >> 20),
        ));
    }
    Ok(())
}

/// A workbook opened through every guard of [`read_sheets`]: a bounded read, the kind told from
/// the bytes, the zip central directory checked against a zip bomb, an ODS checked for repeat
/// bombs, and each sheet's grid size checked before its range is built. `wingbox size`,
/// `import`, `convert` (through [`read_sheets`]) and `diff` (values and formulas) all open
/// workbooks with it.
pub struct GuardedWorkbook {
    book: calamine::Sheets<Cursor<Vec<u8>>>,
    display: String,
}

impl GuardedWorkbook {
    /// Open the workbook file `path`.
    pub fn open(path: &Path) -> Result<GuardedWorkbook, Error> {
        let display = path.display().to_string();
        let meta = std::fs::metadata(path).map_err(|source| Error::Io { path: display.clone(), source })?;
        check_input_size(meta.len(), &display)?;
        let bytes = read_bounded(path).map_err(|source| Error::Io { path: display.clone(), source })?;
        Ok(GuardedWorkbook::from_bytes(bytes, &display)?)
    }

    /// Open a workbook held in memory; `display` names it in messages.
    pub fn from_bytes(bytes: Vec<u8>, display: &str) -> Result<GuardedWorkbook, InputError> {
        let kind = sniff_workbook(&bytes, display)?;
        if kind == WorkbookKind::Ods {
            check_ods_repeats(&bytes, display)?;
        }
        let cannot = |e: &dyn std::fmt::Display| {
            InputError::new(Location::file(display), format!("cannot read the workbook: {e}"))
                .with_hint("is it a real spreadsheet file, saved and not password-protected?")
        };
        let rs = Cursor::new(bytes);
        let book = match kind {
            WorkbookKind::Xlsx => calamine::Sheets::Xlsx(calamine::open_workbook_from_rs(rs).map_err(|e| cannot(&e))?),
            WorkbookKind::Xlsb => calamine::Sheets::Xlsb(calamine::open_workbook_from_rs(rs).map_err(|e| cannot(&e))?),
            WorkbookKind::Ods => calamine::Sheets::Ods(calamine::open_workbook_from_rs(rs).map_err(|e| cannot(&e))?),
            WorkbookKind::Xls => calamine::Sheets::Xls(calamine::open_workbook_from_rs(rs).map_err(|e| cannot(&e))?),
        };
        check_sheet_count(display, book.sheet_names().len())?;
        Ok(GuardedWorkbook { book, display: display.to_string() })
    }

    /// The worksheets (not chart sheets), in order.
    pub fn worksheet_names(&self) -> Vec<String> {
        self.book
            .sheets_metadata()
            .iter()
            .filter(|s| s.typ != calamine::SheetType::ChartSheet)
            .map(|s| s.name.clone())
            .collect()
    }

    /// The cached values of sheet `name`, once its used area is known to be of a sane size.
    pub fn values(&mut self, name: &str) -> Result<calamine::Range<Data>, InputError> {
        if let calamine::Sheets::Xlsx(x) = &mut self.book {
            check_xlsx_area(x, &self.display, name)?;
        }
        let range = self.book.worksheet_range(name).map_err(|e| self.sheet_error(name, &e))?;
        let (h, w) = range.get_size();
        check_grid_size(&self.display, name, h, w, range.end().map(|(r, c)| (r as usize + 1, c as usize)))?;
        Ok(range)
    }

    /// The formula texts of sheet `name` (an empty range for formats or sheets without any).
    pub fn formulas(&mut self, name: &str) -> Result<calamine::Range<String>, InputError> {
        if let calamine::Sheets::Xlsx(x) = &mut self.book {
            check_xlsx_area(x, &self.display, name)?;
        }
        Ok(self.book.worksheet_formula(name).unwrap_or_default())
    }

    fn sheet_error(&self, name: &str, e: &dyn std::fmt::Display) -> InputError {
        InputError::new(Location::sheet(&self.display, name), format!("cannot read the sheet: {e}"))
    }
}

/// The used area of an xlsx sheet from its streamed cells, checked against
/// [`MAX_SHEET_CELLS`] before a dense range is built.
fn check_xlsx_area<RS: std::io::Read + std::io::Seek>(
    x: &mut calamine::Xlsx<RS>,
    display: &str,
    name: &str,
) -> Result<(), InputError> {
    let Ok(mut reader) = x.worksheet_cells_reader(name) else { return Ok(()) };
    let (mut r0, mut c0, mut r1, mut c1) = (usize::MAX, usize::MAX, 0usize, 0usize);
    while let Ok(Some(cell)) = reader.next_cell() {
        let (r, c) = (cell.get_position().0 as usize, cell.get_position().1 as usize);
        (r0, c0, r1, c1) = (r0.min(r), c0.min(c), r1.max(r), c1.max(c));
        check_grid_size(display, name, r1 - r0 + 1, c1 - c0 + 1, Some((r + 1, c)))?;
    }
    Ok(())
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

fn data_ref_to_cell(d: DataRef<'_>) -> Cell {
    match d {
        DataRef::Empty => Cell::Empty,
        DataRef::Float(v) => Cell::Number(v),
        DataRef::Int(v) => Cell::Number(v as f64),
        DataRef::String(s) => Cell::Text(s),
        DataRef::SharedString(s) => Cell::Text(s.to_string()),
        DataRef::Bool(b) => Cell::Bool(b),
        DataRef::Error(e) => Cell::Error(format!("{e}")),
        DataRef::DateTime(dt) => Cell::DateTime(dt.as_f64()),
        DataRef::DateTimeIso(_) | DataRef::DurationIso(_) => Cell::DateTime(f64::NAN),
    }
}

/// The container formats a workbook can come in, told from its bytes (not its name).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum WorkbookKind {
    Xlsx,
    Xlsb,
    Ods,
    Xls,
}

/// Which workbook the bytes hold; for zipped formats the central directory is checked first
/// against [`MAX_UNZIPPED_BYTES`] (nothing is inflated).
fn sniff_workbook(bytes: &[u8], display: &str) -> Result<WorkbookKind, InputError> {
    let not_a_workbook = |what: &str| {
        InputError::new(Location::file(display), format!("cannot read the workbook: {what}"))
            .with_hint("is it a real spreadsheet file, saved and not password-protected?")
    };
    if bytes.is_empty() {
        return Err(not_a_workbook("the file is empty (0 bytes)"));
    }
    if bytes.starts_with(&[0xD0, 0xCF, 0x11, 0xE0, 0xA1, 0xB1, 0x1A, 0xE1]) {
        return Ok(WorkbookKind::Xls);
    }
    if !bytes.starts_with(b"PK") {
        let text_like = bytes.iter().take(512).all(|b| b.is_ascii_graphic() || b.is_ascii_whitespace());
        return Err(not_a_workbook(if text_like {
            "the file is text, not a spreadsheet (a CSV renamed to .xlsx? give a folder of CSV files instead)"
        } else {
            "the file is neither a zip archive (xlsx, xlsm, xlsb, ods) nor an Excel 97-2003 file (xls)"
        }));
    }
    let mut zip = zip::ZipArchive::new(Cursor::new(bytes))
        .map_err(|e| not_a_workbook(&format!("the zip archive is damaged or truncated ({e})")))?;
    let mut total: u64 = 0;
    let mut largest: (u64, String) = (0, String::new());
    let mut kind = None;
    for i in 0..zip.len() {
        let f = zip.by_index_raw(i).map_err(|e| not_a_workbook(&format!("the zip archive is damaged ({e})")))?;
        let size = f.size();
        let name = String::from_utf8_lossy(f.name_raw()).into_owned();
        total = total.saturating_add(size);
        if size > largest.0 {
            largest = (size, name.clone());
        }
        match name.as_str() {
            "xl/workbook.xml" => kind = kind.or(Some(WorkbookKind::Xlsx)),
            "xl/workbook.bin" => kind = kind.or(Some(WorkbookKind::Xlsb)),
            "content.xml" => kind = kind.or(Some(WorkbookKind::Ods)),
            _ => {}
        }
    }
    if total > MAX_UNZIPPED_BYTES {
        return Err(InputError::new(
            Location::file(display),
            format!(
                "the workbook unpacks to {} MB ({} alone is {} MB); wingbox reads workbooks up to {} MB unpacked",
                total >> 20,
                largest.1,
                largest.0 >> 20,
                MAX_UNZIPPED_BYTES >> 20
            ),
        )
        .with_hint(
            "a zip bomb, or a sheet with formatting or values far below the table? delete the unused rows and columns",
        ));
    }
    kind.ok_or_else(|| not_a_workbook("the zip archive holds no workbook part (xl/workbook.xml or content.xml)"))
}

/// The grid-size check of one sheet: `rows × cols` cells at most [`MAX_SHEET_CELLS`].
fn check_grid_size(
    display: &str,
    sheet: &str,
    rows: usize,
    cols: usize,
    far: Option<(usize, usize)>,
) -> Result<(), InputError> {
    if rows.saturating_mul(cols) <= MAX_SHEET_CELLS {
        return Ok(());
    }
    let mut loc = Location::sheet(display, sheet);
    if let Some((r, c)) = far {
        loc = loc.with_row(r).with_col(c);
    }
    Err(InputError::new(
        loc,
        format!("the sheet spans {rows} rows × {cols} columns; wingbox reads sheets of up to {MAX_SHEET_CELLS} cells"),
    )
    .with_hint("delete stray values far below or to the right of the table"))
}

/// Read every sheet of a workbook held in memory (xlsx, xlsm, xlsb, ods, xls; the kind is
/// told from the bytes), opened through [`GuardedWorkbook`]: neither a zip bomb nor a stray far
/// cell exhausts memory. Two sheets whose names differ only in case are an error (every lookup
/// ignores case, so one of them would be read silently).
pub fn read_workbook_bytes(bytes: &[u8], display: &str) -> Result<SheetSet, InputError> {
    let mut book = GuardedWorkbook::from_bytes(bytes.to_vec(), display)?;
    let names: Vec<String> = book.book.sheet_names().to_vec();
    check_unique_names(&names, |a, b| {
        InputError::new(
            Location::file(display),
            format!("two sheets are named '{a}' and '{b}': sheet names are compared ignoring case, so wingbox cannot tell which to read"),
        )
        .with_hint("rename or delete one of them")
    })?;
    let mut sheets = Vec::new();
    for name in names {
        let sheet = match &mut book.book {
            calamine::Sheets::Xlsx(x) => xlsx_sheet(x, display, &name)?,
            _ => range_sheet(&mut book, &name)?,
        };
        sheets.extend(sheet);
    }
    Ok(SheetSet { display_name: display.to_string(), sheets })
}

/// The first two of `names` equal ignoring case, as the error `dup` makes of them.
fn check_unique_names(names: &[String], dup: impl Fn(&str, &str) -> InputError) -> Result<(), InputError> {
    let mut seen: std::collections::HashMap<String, &str> = std::collections::HashMap::new();
    for n in names {
        if let Some(first) = seen.insert(n.to_lowercase(), n) {
            return Err(dup(first, n));
        }
    }
    Ok(())
}

/// Longest text of a cell (Excel's limit, "Excel specifications and limits": 32 767
/// characters): longer text cannot be written back to a workbook, so it is refused where it is
/// read, at its cell.
pub const MAX_CELL_CHARS: usize = 32_767;

/// Refuse a text cell longer than [`MAX_CELL_CHARS`] at `location`.
fn check_cell_text(cell: &Cell, location: impl FnOnce() -> Location) -> Result<(), InputError> {
    if let Cell::Text(t) = cell {
        if t.len() > MAX_CELL_CHARS {
            let n = t.chars().count();
            if n > MAX_CELL_CHARS {
                return Err(InputError::new(
                    location(),
                    format!("the cell holds {n} characters of text; a spreadsheet cell holds at most {MAX_CELL_CHARS}"),
                )
                .with_hint("shorten it (names and notes are short)"));
            }
        }
    }
    Ok(())
}

/// The cells of one sheet, by absolute position (0-based row and column).
struct SheetCells<'a> {
    display: &'a str,
    name: &'a str,
    cells: Vec<(usize, usize, Cell)>,
    bounds: Option<(usize, usize, usize, usize)>,
}

impl SheetCells<'_> {
    /// Add a non-blank cell, checking its text and the grid it makes.
    fn push(&mut self, r: usize, c: usize, value: Cell) -> Result<(), InputError> {
        check_cell_text(&value, || Location::cell(self.display, self.name, r + 1, c))?;
        let (r0, c0, r1, c1) = self.bounds.unwrap_or((r, c, r, c));
        let b = (r0.min(r), c0.min(c), r1.max(r), c1.max(c));
        check_grid_size(self.display, self.name, b.2 - b.0 + 1, b.3 - b.1 + 1, Some((r + 1, c)))?;
        if self.cells.len() >= MAX_SHEET_CELLS {
            return Err(InputError::new(
                Location::sheet(self.display, self.name),
                format!("the sheet holds more than {MAX_SHEET_CELLS} cells; wingbox reads sheets of up to {MAX_SHEET_CELLS} cells"),
            ));
        }
        self.bounds = Some(b);
        self.cells.push((r, c, value));
        Ok(())
    }

    /// Mark every formula of `formulas` (positions from its start) whose cell has no value as
    /// [`Cell::FormulaWithoutValue`]; `has_value` tells the cells that hold one (an empty text
    /// counts: the formula's value is "").
    fn add_formulas(
        &mut self,
        formulas: &calamine::Range<String>,
        has_value: &std::collections::HashSet<(usize, usize)>,
    ) -> Result<(), InputError> {
        let Some((fr, fc)) = formulas.start() else { return Ok(()) };
        for (r, c, f) in formulas.used_cells() {
            let (r, c) = (r + fr as usize, c + fc as usize);
            if !f.trim().is_empty() && !has_value.contains(&(r, c)) {
                self.push(r, c, Cell::FormulaWithoutValue(f.clone()))?;
            }
        }
        Ok(())
    }

    fn into_sheet(self) -> RawSheet {
        let (name, file) = (self.name.to_string(), self.display.to_string());
        let Some((r0, c0, r1, c1)) = self.bounds else {
            return RawSheet { name, file, first_row: 1, first_col: 0, grid: vec![] };
        };
        let mut grid = vec![vec![Cell::Empty; c1 - c0 + 1]; r1 - r0 + 1];
        for (r, c, v) in self.cells {
            if let Some(slot) = grid.get_mut(r - r0).and_then(|row| row.get_mut(c - c0)) {
                *slot = v;
            }
        }
        RawSheet { name, file, first_row: r0 + 1, first_col: c0, grid }
    }
}

/// One xlsx sheet, its cells streamed: the grid is built only once its size is known to be sane
/// (None for a sheet without cells, e.g. a chart sheet). A formula without a saved value (a
/// workbook written by a program that does not calculate) is kept as such, not read as empty.
fn xlsx_sheet<RS: std::io::Read + std::io::Seek>(
    wb: &mut calamine::Xlsx<RS>,
    display: &str,
    name: &str,
) -> Result<Option<RawSheet>, InputError> {
    let cannot = |e: &dyn std::fmt::Display| {
        InputError::new(Location::file(display), format!("cannot read the workbook: {e}"))
            .with_hint("is it a real spreadsheet file, saved and not password-protected?")
    };
    let mut sheet = SheetCells { display, name, cells: Vec::new(), bounds: None };
    let mut has_value = std::collections::HashSet::new();
    let Ok(mut reader) = wb.worksheet_cells_reader(name) else { return Ok(None) };
    loop {
        let next = reader.next_cell().map_err(|e| cannot(&format!("sheet '{name}': {e}")))?;
        let Some(cell) = next else { break };
        let (r, c) = (cell.get_position().0 as usize, cell.get_position().1 as usize);
        let value = data_ref_to_cell(cell.get_value().clone());
        if value != Cell::Empty {
            has_value.insert((r, c));
        }
        if !value.is_blank() {
            sheet.push(r, c, value)?;
        }
    }
    drop(reader);
    if let Ok(formulas) = wb.worksheet_formula(name) {
        sheet.add_formulas(&formulas, &has_value)?;
    }
    Ok(Some(sheet.into_sheet()))
}

/// One sheet of an xls, xlsb or ods workbook from its range (None for a sheet without cells,
/// e.g. a chart sheet; an error when the format's own cell limit is hit).
fn range_sheet(book: &mut GuardedWorkbook, name: &str) -> Result<Option<RawSheet>, InputError> {
    let display = book.display.clone();
    let range = match book.book.worksheet_range(name) {
        Ok(r) => r,
        Err(e) => {
            let text = e.to_string();
            if text.to_ascii_lowercase().contains("cell") && text.to_ascii_lowercase().contains("limit") {
                return Err(InputError::new(Location::sheet(&display, name), format!("cannot read the sheet: {text}"))
                    .with_hint("delete stray values far below or to the right of the table"));
            }
            return Ok(None);
        }
    };
    let (h, w) = range.get_size();
    let far = range.end().map(|(r, c)| (r as usize + 1, c as usize));
    check_grid_size(&display, name, h, w, far)?;
    let mut sheet = SheetCells { display: &display, name, cells: Vec::new(), bounds: None };
    let mut has_value = std::collections::HashSet::new();
    if let Some((r0, c0)) = range.start() {
        for (r, c, d) in range.used_cells() {
            let (r, c) = (r + r0 as usize, c + c0 as usize);
            let value = data_to_cell(d);
            if value != Cell::Empty {
                has_value.insert((r, c));
            }
            if !value.is_blank() {
                sheet.push(r, c, value)?;
            }
        }
    }
    let formulas = book.formulas(name).unwrap_or_default();
    sheet.add_formulas(&formulas, &has_value)?;
    Ok(Some(sheet.into_sheet()))
}

/// The dense size of every table of an ODS `content.xml`, from its `number-rows-repeated` and
/// `number-columns-repeated` attributes, checked against [`MAX_SHEET_CELLS`] by streaming the
/// XML: calamine expands repeated cells when it opens the file, so a 600-byte ODS asking for
/// 6000 rows × 16 384 columns of a value would take gigabytes before any range is seen.
/// Repeats of empty cells and rows after the last value are free (calamine drops them too).
fn check_ods_repeats(bytes: &[u8], display: &str) -> Result<(), InputError> {
    use quick_xml::events::{BytesStart, Event};
    let Ok(mut zip) = zip::ZipArchive::new(Cursor::new(bytes)) else { return Ok(()) };
    let Ok(content) = zip.by_name("content.xml") else { return Ok(()) };
    let mut xml = quick_xml::Reader::from_reader(std::io::BufReader::new(content));
    let repeat = |e: &BytesStart, key: &str| -> usize {
        e.attributes()
            .flatten()
            .find(|a| a.key.local_name().as_ref() == key)
            .and_then(|a| a.value.trim().parse::<usize>().ok())
            .unwrap_or(1)
            .max(1)
    };
    let has_value = |e: &BytesStart| e.attributes().flatten().any(|a| a.key.local_name().as_ref() == "value-type");
    let mut buf = Vec::new();
    let (mut sheet, mut rows, mut width) = (String::new(), 0usize, 0usize);
    let (mut row_repeat, mut row_col, mut row_width) = (1usize, 0usize, 0usize);
    let mut in_cell_with_text = false;
    loop {
        buf.clear();
        let event = match xml.read_event_into(&mut buf) {
            Ok(e) => e,
            // a damaged file is calamine's to report
            Err(_) => return Ok(()),
        };
        let (start, empty) = match &event {
            Event::Start(e) => (Some(e.clone().into_owned()), false),
            Event::Empty(e) => (Some(e.clone().into_owned()), true),
            _ => (None, false),
        };
        match (&event, start) {
            (Event::Eof, _) => return Ok(()),
            (_, Some(e)) => match e.local_name().as_ref() {
                "table" => {
                    sheet = e
                        .attributes()
                        .flatten()
                        .find(|a| a.key.local_name().as_ref() == "name")
                        .map(|a| a.value.to_string())
                        .unwrap_or_default();
                    (rows, width) = (0, 0);
                }
                "table-row" => {
                    (row_repeat, row_col, row_width) = (repeat(&e, "number-rows-repeated"), 0, 0);
                    if empty {
                        rows = rows.saturating_add(row_repeat);
                    }
                }
                "table-cell" | "covered-table-cell" => {
                    let n = repeat(&e, "number-columns-repeated");
                    row_col = row_col.saturating_add(n);
                    if has_value(&e) {
                        row_width = row_col;
                    }
                    in_cell_with_text = !empty;
                }
                "p" if in_cell_with_text => row_width = row_col,
                _ => {}
            },
            (Event::End(e), None) if e.local_name().as_ref() == "table-row" => {
                if row_width > 0 {
                    // rows up to this one count (earlier empty rows are part of the grid)
                    rows = rows.saturating_add(row_repeat);
                    width = width.max(row_width);
                    check_grid_size(display, &sheet, rows, width, None)?;
                } else {
                    rows = rows.saturating_add(row_repeat);
                }
            }
            (Event::End(e), None) if e.local_name().as_ref() == "table-cell" => in_cell_with_text = false,
            _ => {}
        }
    }
}

fn check_sheet_count(display: &str, n: usize) -> Result<(), InputError> {
    if n > MAX_SHEETS {
        return Err(InputError::new(
            Location::file(display),
            format!("{n} sheets: wingbox reads inputs of up to {MAX_SHEETS} sheets"),
        ));
    }
    Ok(())
}

fn read_csv_folder(dir: &Path, display: &str) -> Result<SheetSet, Error> {
    let entries = std::fs::read_dir(dir).map_err(|source| Error::Io { path: display.to_string(), source })?;
    let mut files: Vec<_> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("csv")))
        .collect();
    files.sort();
    check_sheet_count(display, files.len())?;
    let stems: Vec<String> =
        files.iter().map(|f| f.file_stem().and_then(|s| s.to_str()).unwrap_or("").to_string()).collect();
    check_unique_names(&stems, |a, b| {
        InputError::new(
            Location::file(display),
            format!("two CSV files are named '{a}' and '{b}': sheet names are compared ignoring case, so wingbox cannot tell which to read"),
        )
        .with_hint("rename or delete one of them")
    })?;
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
        return Err(InputError::new(
            Location::file(display),
            format!("file is {} MB; wingbox reads input files up to {} MB", meta.len() >> 20, MAX_INPUT_BYTES >> 20),
        )
        .into());
    }
    let bytes = read_bounded(path).map_err(|source| Error::Io { path: display.to_string(), source })?;
    Ok(parse_csv_bytes(&bytes, display)?)
}

/// Parse CSV bytes into a grid (see [`read_csv_grid`]).
pub fn parse_csv_bytes(bytes: &[u8], display: &str) -> Result<Vec<Vec<Cell>>, InputError> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let text = match std::str::from_utf8(bytes) {
        Ok(t) => t,
        Err(e) => {
            let line = 1 + bytes.get(..e.valid_up_to()).unwrap_or(&[]).iter().filter(|&&b| b == b'\n').count();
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
    let mut rdr =
        csv::ReaderBuilder::new().has_headers(false).flexible(true).delimiter(delimiter).from_reader(text.as_bytes());
    let mut grid: Vec<Vec<Cell>> = Vec::new();
    let mut expected_line = 1u64;
    let mut cells = 0usize;
    // newlines before `counted_to` (the csv reader's records come in file order)
    let (mut counted_to, mut newlines) = (0usize, 0u64);
    let bytes = text.as_bytes();
    for rec in rdr.records() {
        let rec = rec.map_err(|e| {
            let line = e.position().map(|p| p.line() as usize).unwrap_or(0);
            InputError::new(Location::line(display, line), format!("malformed CSV: {e}"))
        })?;
        // keep sheet rows equal to file lines: the csv reader skips empty lines, so count the
        // newlines before the record's first byte and pad with blank rows
        let line = match rec.position() {
            Some(p) => {
                let mut start = (p.byte() as usize).min(bytes.len());
                // the position may point at the skipped empty lines before the record
                while start < bytes.len() && matches!(bytes.get(start), Some(b'\n' | b'\r')) {
                    start += 1;
                }
                if start >= counted_to {
                    newlines +=
                        bytes.get(counted_to..start).unwrap_or(&[]).iter().filter(|&&b| b == b'\n').count() as u64;
                    counted_to = start;
                }
                1 + newlines
            }
            None => expected_line,
        };
        if line > MAX_CSV_LINES as u64 {
            return Err(InputError::new(
                Location::line(display, line as usize),
                format!("more than {MAX_CSV_LINES} lines: wingbox reads CSV sheets of up to {MAX_CSV_LINES} lines"),
            ));
        }
        if let Some(field) = rec.iter().find(|f| f.contains('\n') && f.contains(delimiter as char)) {
            // a quoted field over several lines that holds delimiters: an unbalanced quote
            let first = field.lines().next().unwrap_or("");
            return Err(InputError::new(
                Location::line(display, line as usize),
                format!(
                    "a quoted field runs over {} lines from here ('\"{}…'): an unbalanced quote (\")?",
                    field.lines().count(),
                    first.chars().take(40).collect::<String>()
                ),
            )
            .with_hint("close the quote or remove it"));
        }
        for (i, field) in rec.iter().enumerate() {
            if field.len() > MAX_CELL_CHARS && field.chars().count() > MAX_CELL_CHARS {
                return Err(InputError::new(
                    Location::line(display, line as usize),
                    format!(
                        "field {} (column {}) holds {} characters of text; a spreadsheet cell holds at most {MAX_CELL_CHARS}",
                        i + 1,
                        crate::error::column_letters(i),
                        field.chars().count()
                    ),
                )
                .with_hint("shorten it (names and notes are short)"));
            }
        }
        cells = cells.saturating_add(rec.len());
        if cells > MAX_SHEET_CELLS {
            return Err(InputError::new(
                Location::line(display, line as usize),
                format!("more than {MAX_SHEET_CELLS} cells: wingbox reads sheets of up to {MAX_SHEET_CELLS} cells"),
            ));
        }
        while expected_line < line {
            grid.push(Vec::new());
            expected_line += 1;
        }
        grid.push(
            rec.iter().map(|s| if s.trim().is_empty() { Cell::Empty } else { Cell::Text(s.to_string()) }).collect(),
        );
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
