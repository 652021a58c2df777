//! Cell-by-cell comparison of two workbooks (`wingbox diff`, and the golden tests): the cached
//! value of every cell of every sheet, within a relative and an absolute tolerance, and the
//! formula text where both cells have a formula.
//!
//! It reads workbooks back through the guarded opener of the readers
//! ([`GuardedWorkbook`]: bounded size, zip and ODS repeat bombs refused), so a hostile file
//! given to `wingbox diff` is refused like one given to `wingbox size`. [`diff_files`] and
//! [`diff_bytes`] are its entry points.
//!
//! Rules: numbers are equal when |a − b| ≤ abs_tol or |a − b| ≤ rel_tol·max(|a|, |b|);
//! integers and floats compare as numbers; an empty cell equals an empty text (a formula that
//! shows `""`); texts, booleans and errors compare exactly. Chart sheets hold no cells and are
//! skipped. A sheet present in one file only is a difference.
//!
//! ```no_run
//! use wingbox::report::diff::{diff_files, DiffOptions};
//! let report = diff_files("a.xlsx".as_ref(), "b.xlsx".as_ref(), &DiffOptions::default()).unwrap();
//! print!("{}", report.render(Some(20)));
//! std::process::exit(if report.is_equal() { 0 } else { 1 });
//! ```

use std::fmt;
use std::path::Path;

use calamine::{Data, Range};

use crate::error::column_letters;
use crate::input::sheets::GuardedWorkbook;

/// How to compare.
#[derive(Debug, Clone, PartialEq)]
pub struct DiffOptions {
    /// Relative tolerance on numbers (default 1e-9).
    pub rel_tol: f64,
    /// Absolute tolerance on numbers (default 0).
    pub abs_tol: f64,
    /// Compare only this sheet.
    pub sheet: Option<String>,
    /// Compare formula texts where both cells have one (default true).
    pub formulas: bool,
}

impl Default for DiffOptions {
    fn default() -> Self {
        DiffOptions { rel_tol: 1e-9, abs_tol: 0.0, sheet: None, formulas: true }
    }
}

/// What differs in a cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DiffKind {
    /// The cached values differ.
    Value,
    /// Both cells have a formula and the texts differ.
    Formula,
}

/// One differing cell.
#[derive(Debug, Clone, PartialEq)]
pub struct Difference {
    /// Sheet name.
    pub sheet: String,
    /// 0-based row.
    pub row: u32,
    /// 0-based column.
    pub col: u32,
    /// Value or formula.
    pub kind: DiffKind,
    /// The cell of the first workbook, as shown.
    pub a: String,
    /// The cell of the second workbook, as shown.
    pub b: String,
}

impl Difference {
    /// `Sheet!B12`.
    pub fn cell_ref(&self) -> String {
        format!("{}!{}{}", self.sheet, column_letters(self.col as usize), self.row + 1)
    }
}

impl fmt::Display for Difference {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.kind {
            DiffKind::Value => write!(f, "{}: {} -> {}", self.cell_ref(), self.a, self.b),
            DiffKind::Formula => write!(f, "{} (formula): ={} -> ={}", self.cell_ref(), self.a, self.b),
        }
    }
}

/// The result of a comparison.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DiffReport {
    /// Sheets compared (in the first workbook's order).
    pub sheets: Vec<String>,
    /// Sheets of the first workbook only.
    pub only_in_a: Vec<String>,
    /// Sheets of the second workbook only.
    pub only_in_b: Vec<String>,
    /// Cells compared (the union of the used ranges of each sheet pair).
    pub cells_compared: usize,
    /// Formula pairs compared.
    pub formulas_compared: usize,
    /// Largest relative difference of two numbers seen (0 when all are equal).
    pub max_rel_diff: f64,
    /// The differences, sheet by sheet, row by row.
    pub differences: Vec<Difference>,
}

impl DiffReport {
    /// No difference and no sheet in one file only.
    pub fn is_equal(&self) -> bool {
        self.differences.is_empty() && self.only_in_a.is_empty() && self.only_in_b.is_empty()
    }

    /// The text `wingbox diff` prints: a summary line first, then one line per difference (at
    /// most `max`), then the sheets present in one file only.
    pub fn render(&self, max: Option<usize>) -> String {
        let values = self.differences.iter().filter(|d| d.kind == DiffKind::Value).count();
        let formulas = self.differences.len() - values;
        let mut out = String::new();
        let one_side = self.only_in_a.len() + self.only_in_b.len();
        if self.is_equal() {
            out.push_str(&format!(
                "equal: {} cells and {} formulas in {} sheet(s) compared, no difference (largest relative difference {:.3e})\n",
                self.cells_compared,
                self.formulas_compared,
                self.sheets.len(),
                self.max_rel_diff
            ));
        } else {
            out.push_str(&format!(
                "{} difference(s): {values} value(s), {formulas} formula(s), {one_side} sheet(s) in one file only; {} cells and {} formulas in {} sheet(s) compared\n",
                self.differences.len() + one_side,
                self.cells_compared,
                self.formulas_compared,
                self.sheets.len()
            ));
        }
        let limit = max.unwrap_or(usize::MAX);
        for d in self.differences.iter().take(limit) {
            out.push_str(&format!("{d}\n"));
        }
        if self.differences.len() > limit {
            out.push_str(&format!("… and {} more (raise --max)\n", self.differences.len() - limit));
        }
        for s in &self.only_in_a {
            out.push_str(&format!("sheet only in A: {s}\n"));
        }
        for s in &self.only_in_b {
            out.push_str(&format!("sheet only in B: {s}\n"));
        }
        out
    }
}

/// A workbook that cannot be compared.
#[derive(Debug, thiserror::Error)]
pub enum DiffError {
    /// Not readable as a workbook.
    #[error("{path}: cannot read the workbook: {message}")]
    Open {
        /// The file.
        path: String,
        /// Why.
        message: String,
    },
    /// A sheet that cannot be read.
    #[error("{path}: sheet {sheet}: {message}")]
    Sheet {
        /// The file.
        path: String,
        /// The sheet.
        sheet: String,
        /// Why.
        message: String,
    },
}

/// Compare two workbook files (xlsx, xlsm, xls, xlsb, ods).
pub fn diff_files(a: &Path, b: &Path, opts: &DiffOptions) -> Result<DiffReport, DiffError> {
    let open = |p: &Path| {
        GuardedWorkbook::open(p).map_err(|e| DiffError::Open { path: p.display().to_string(), message: e.to_string() })
    };
    let (mut wa, mut wb) = (open(a)?, open(b)?);
    diff_sheets(&mut wa, &a.display().to_string(), &mut wb, &b.display().to_string(), opts)
}

/// Compare two workbooks held in memory.
pub fn diff_bytes(a: &[u8], b: &[u8], opts: &DiffOptions) -> Result<DiffReport, DiffError> {
    let open = |bytes: &[u8], name: &str| {
        GuardedWorkbook::from_bytes(bytes.to_vec(), name)
            .map_err(|e| DiffError::Open { path: name.into(), message: e.to_string() })
    };
    let (mut wa, mut wb) = (open(a, "A")?, open(b, "B")?);
    diff_sheets(&mut wa, "A", &mut wb, "B", opts)
}

fn diff_sheets(
    wa: &mut GuardedWorkbook,
    name_a: &str,
    wb: &mut GuardedWorkbook,
    name_b: &str,
    opts: &DiffOptions,
) -> Result<DiffReport, DiffError> {
    let (sa, sb) = (wa.worksheet_names(), wb.worksheet_names());
    let wanted = |s: &String| opts.sheet.as_ref().is_none_or(|w| w == s);
    let mut report = DiffReport {
        only_in_a: sa.iter().filter(|s| wanted(s) && !sb.contains(s)).cloned().collect(),
        only_in_b: sb.iter().filter(|s| wanted(s) && !sa.contains(s)).cloned().collect(),
        ..DiffReport::default()
    };
    if let Some(w) = &opts.sheet {
        if !sa.contains(w) && !sb.contains(w) {
            return Err(DiffError::Sheet {
                path: format!("{name_a} and {name_b}"),
                sheet: w.clone(),
                message: format!(
                    "in neither file (sheets of {name_a}: {}; of {name_b}: {})",
                    crate::error::cut_list(&sa),
                    crate::error::cut_list(&sb)
                ),
            });
        }
    }
    for sheet in sa.iter().filter(|s| wanted(s) && sb.contains(s)) {
        let err = |path: &str, e: crate::error::InputError| DiffError::Sheet {
            path: path.into(),
            sheet: sheet.clone(),
            message: e.message.clone(),
        };
        let va = wa.values(sheet).map_err(|e| err(name_a, e))?;
        let vb = wb.values(sheet).map_err(|e| err(name_b, e))?;
        compare_values(sheet, &va, &vb, opts, &mut report);
        if opts.formulas {
            let fa = wa.formulas(sheet).map_err(|e| err(name_a, e))?;
            let fb = wb.formulas(sheet).map_err(|e| err(name_b, e))?;
            compare_formulas(sheet, &fa, &fb, &mut report);
        }
        report.sheets.push(sheet.clone());
    }
    report.differences.sort_by(|x, y| {
        let ix = report.sheets.iter().position(|s| *s == x.sheet);
        let iy = report.sheets.iter().position(|s| *s == y.sheet);
        (ix, x.row, x.col, x.kind == DiffKind::Formula).cmp(&(iy, y.row, y.col, y.kind == DiffKind::Formula))
    });
    Ok(report)
}

/// The union of the used areas of two ranges: (first row, first col, last row, last col).
fn union<T: calamine::CellType>(a: &Range<T>, b: &Range<T>) -> Option<(u32, u32, u32, u32)> {
    let boxes: Vec<((u32, u32), (u32, u32))> = [a, b].iter().filter_map(|r| Some((r.start()?, r.end()?))).collect();
    let first = boxes.first()?;
    Some(boxes.iter().fold((first.0 .0, first.0 .1, first.1 .0, first.1 .1), |acc, (s, e)| {
        (acc.0.min(s.0), acc.1.min(s.1), acc.2.max(e.0), acc.3.max(e.1))
    }))
}

/// A cell value normalised for comparison.
#[derive(Debug, Clone, PartialEq)]
enum Cell {
    Empty,
    Number(f64),
    Text(String),
    Bool(bool),
    Error(String),
}

fn cell(d: Option<&Data>) -> Cell {
    match d {
        None | Some(Data::Empty) => Cell::Empty,
        Some(Data::String(s)) if s.is_empty() => Cell::Empty,
        Some(Data::String(s)) => Cell::Text(s.clone()),
        Some(Data::Float(x)) => Cell::Number(*x),
        Some(Data::Int(i)) => Cell::Number(*i as f64),
        Some(Data::Bool(b)) => Cell::Bool(*b),
        Some(Data::DateTime(t)) => Cell::Number(t.as_f64()),
        Some(Data::DateTimeIso(s)) | Some(Data::DurationIso(s)) => Cell::Text(s.clone()),
        Some(Data::Error(e)) => Cell::Error(format!("{e}")),
    }
}

fn show(c: &Cell) -> String {
    match c {
        Cell::Empty => "(empty)".into(),
        Cell::Number(x) => format!("{x}"),
        Cell::Text(s) => format!("{s:?}"),
        Cell::Bool(b) => b.to_string().to_uppercase(),
        Cell::Error(e) => e.clone(),
    }
}

/// Relative difference |a − b|/max(|a|, |b|) (0 for equal numbers).
pub fn relative_difference(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / a.abs().max(b.abs())
    }
}

/// Whether two numbers are equal within the tolerances of `opts`.
pub fn numbers_equal(a: f64, b: f64, opts: &DiffOptions) -> bool {
    let d = (a - b).abs();
    a == b || d <= opts.abs_tol || d <= opts.rel_tol * a.abs().max(b.abs())
}

fn compare_values(sheet: &str, a: &Range<Data>, b: &Range<Data>, opts: &DiffOptions, report: &mut DiffReport) {
    let Some((r0, c0, r1, c1)) = union(a, b) else { return };
    for row in r0..=r1 {
        for col in c0..=c1 {
            let (x, y) = (cell(a.get_value((row, col))), cell(b.get_value((row, col))));
            if x == Cell::Empty && y == Cell::Empty {
                continue;
            }
            report.cells_compared += 1;
            let equal = match (&x, &y) {
                (Cell::Number(p), Cell::Number(q)) => {
                    report.max_rel_diff = report.max_rel_diff.max(relative_difference(*p, *q));
                    numbers_equal(*p, *q, opts)
                }
                _ => x == y,
            };
            if !equal {
                report.differences.push(Difference {
                    sheet: sheet.into(),
                    row,
                    col,
                    kind: DiffKind::Value,
                    a: show(&x),
                    b: show(&y),
                });
            }
        }
    }
}

fn compare_formulas(sheet: &str, a: &Range<String>, b: &Range<String>, report: &mut DiffReport) {
    let Some((r0, c0, r1, c1)) = union(a, b) else { return };
    for row in r0..=r1 {
        for col in c0..=c1 {
            let fa = a.get_value((row, col)).map(String::as_str).unwrap_or("");
            let fb = b.get_value((row, col)).map(String::as_str).unwrap_or("");
            if fa.is_empty() || fb.is_empty() {
                continue;
            }
            report.formulas_compared += 1;
            if fa != fb {
                report.differences.push(Difference {
                    sheet: sheet.into(),
                    row,
                    col,
                    kind: DiffKind::Formula,
                    a: fa.into(),
                    b: fb.into(),
                });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rust_xlsxwriter::{Formula, Workbook};

    fn book(v: f64, f: &str, extra: bool) -> Vec<u8> {
        let mut wb = Workbook::new();
        let ws = wb.add_worksheet();
        ws.set_name("S").unwrap();
        ws.write_number(0, 0, 1.0).unwrap();
        ws.write_number(1, 1, v).unwrap();
        ws.write_string(2, 0, "x").unwrap();
        ws.write_formula(3, 2, Formula::new(f).set_result("2")).unwrap();
        if extra {
            wb.add_worksheet().set_name("Extra").unwrap();
        }
        wb.save_to_buffer().unwrap()
    }

    #[test]
    fn equal_within_tolerance_and_differences_named() {
        let a = book(1.0, "=A1*2", false);
        let r = diff_bytes(&a, &book(1.0 + 1e-12, "=A1*2", false), &DiffOptions::default()).unwrap();
        assert!(r.is_equal(), "{}", r.render(None));
        assert_eq!(r.cells_compared, 4);
        assert_eq!(r.formulas_compared, 1);
        let r = diff_bytes(&a, &book(1.5, "=A1*3", true), &DiffOptions::default()).unwrap();
        assert!(!r.is_equal());
        let text = r.render(None);
        assert!(text.starts_with("3 difference(s): 1 value(s), 1 formula(s), 1 sheet(s)"), "{text}");
        assert!(text.contains("S!B2: 1 -> 1.5"), "{text}");
        assert!(text.contains("S!C4 (formula): =A1*2 -> =A1*3"), "{text}");
        assert!(text.contains("sheet only in B: Extra"), "{text}");
        let loose = DiffOptions { abs_tol: 0.6, formulas: false, ..DiffOptions::default() };
        let r = diff_bytes(&a, &book(1.5, "=A1*3", false), &loose).unwrap();
        assert!(r.is_equal(), "{}", r.render(None));
        assert!(diff_bytes(b"not a workbook", &a, &DiffOptions::default()).is_err());
    }

    #[test]
    fn a_sheet_in_neither_file_is_an_error_naming_the_sheets() {
        let a = book(1.0, "=A1*2", false);
        let opts = DiffOptions { sheet: Some("Nope".into()), ..DiffOptions::default() };
        let e = diff_bytes(&a, &book(1.0, "=A1*2", true), &opts).unwrap_err();
        assert_eq!(e.to_string(), "A and B: sheet Nope: in neither file (sheets of A: S; of B: S, Extra)");
    }
}
