//! Where an import goes: printed as CSV, a CSV file (one sheet), a new workbook (with an
//! Aircraft sheet from the template when the exports give the planform), or an existing
//! workbook, into which only the import's sheets are written (the Stations sheet replaced, the
//! others added) and every other part is kept byte for byte.

use std::io::Write;
use std::path::{Path, PathBuf};

use wingbox::error::{Error, Result};
use wingbox::input::exports::Imported;
use wingbox::input::table::Cell;
use wingbox::input::SheetSet;
use wingbox::report::files::AtomicFile;
use wingbox::report::input_workbook::{sheets_workbook, template_sheets};
use wingbox::report::output_plan::{Format, OutputPlan, RunInputs, Staging};
use wingbox::report::xlsx_merge::merge_sheets;

use super::ImportArgs;

/// The sheets an import may replace in an existing workbook (issue 19: only Stations).
const REPLACEABLE: [&str; 1] = ["Stations"];

/// CSV text of a grid: RFC 4180 quoting, and text from the exports (part and body names of a
/// BOM or a JSON, case names) guarded against formula injection (`report::csv_safe`, OWASP: a
/// text cell beginning with `=`, `+`, `-`, `@`, tab or CR prefixed with `'`), since a
/// spreadsheet opens this sheet as well as wingbox.
pub fn grid_csv(grid: &[Vec<Cell>]) -> String {
    let mut out = String::new();
    for row in grid {
        let cells: Vec<String> = row
            .iter()
            .map(|c| match c {
                Cell::Text(s) => s.clone(),
                Cell::Number(v) => format!("{v}"),
                Cell::Bool(b) => format!("{b}"),
                _ => String::new(),
            })
            .collect();
        out.push_str(&wingbox::report::csv_safe::record(&cells));
    }
    out
}

/// Print or write `imp` as `a` asks; the report on standard error (printed) or output.
pub(super) fn write(a: &ImportArgs, imp: &Imported) -> Result<i32> {
    let mut report = imp.report_lines();
    report.extend(imp.todo.iter().map(|t| format!("to add before sizing: {t}")));
    let Some(out) = &a.output else {
        match imp.sheets.as_slice() {
            [(_, grid)] => print!("{}", grid_csv(grid)),
            many => {
                for (name, grid) in many {
                    println!("== {name} ==");
                    print!("{}", grid_csv(grid));
                }
            }
        }
        for r in &report {
            eprintln!("{r}");
        }
        return Ok(0);
    };
    let ext = out.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    let display = out.display().to_string();
    let mut named: Vec<PathBuf> = Vec::new();
    if let Some(p) = &a.planform {
        named.push(p.clone());
    }
    let inputs = RunInputs::of(&a.input, &named);
    let staged = match ext.as_str() {
        "csv" => match imp.sheets.as_slice() {
            [(_, grid)] => Staged::plan(inputs, a.force, out, Format::Csv, grid_csv(grid).as_bytes())?,
            many => {
                let names: Vec<&str> = many.iter().map(|(n, _)| n.as_str()).collect();
                return Err(Error::Usage(format!(
                    "-o {display}: the import makes {} sheets ({}): write an .xlsx workbook",
                    names.len(),
                    names.join(", ")
                )));
            }
        },
        "xlsx" | "xlsm" if out.exists() => {
            let existing = wingbox::input::sheets::read_bounded(out)
                .map_err(|source| Error::Io { path: display.clone(), source })?;
            let replaceable = replaceable(&existing, &display, imp);
            let names: Vec<&str> = replaceable.iter().map(String::as_str).collect();
            let (bytes, changes) = merge_sheets(&existing, &display, &imp.sheets, &names)
                .map_err(|e| Error::Output { path: display.clone(), message: e.0 })?;
            report.extend(changes.into_iter().map(|c| format!("{display}: {c}")));
            for v in &imp.aircraft {
                report.push(format!(
                    "{display}: the Aircraft sheet is the workbook's own: check that {} = {} ({})",
                    v.name, v.value, v.note
                ));
            }
            let input_paths: Vec<&Path> = std::iter::once(a.input.as_path()).chain(a.planform.as_deref()).collect();
            let mut file = AtomicFile::create(out, &input_paths)?;
            file.write_all(&bytes).map_err(|e| Error::Output { path: display.clone(), message: e.to_string() })?;
            Staged::Merged(file)
        }
        "xlsx" => Staged::plan(inputs, a.force, out, Format::Workbook, &new_workbook(imp, &display)?)?,
        other => {
            return Err(Error::Usage(format!(
                "-o {display}: expected a .csv file or an .xlsx workbook, found '.{other}'"
            )))
        }
    };
    for r in &report {
        println!("{r}");
    }
    let names: Vec<&str> = imp.sheets.iter().map(|(n, _)| n.as_str()).collect();
    println!("wrote {display} ({})", names.join(", "));
    staged.commit()?;
    Ok(0)
}

/// The output of an import, written to its temporary file and renamed only once the report
/// is printed (`super::super::commit_after_printing`): a run that exits 1 leaves the folder as
/// it was.
enum Staged {
    /// A CSV sheet or a new workbook, through the output plan (not an input, the extension of
    /// its format, an existing file replaced only when wingbox wrote it or with `--force`).
    Planned(Staging),
    /// An existing workbook with the import's sheets merged in (the user's own workbook: only
    /// its Stations sheet replaced, so no `--force`).
    Merged(AtomicFile),
}

impl Staged {
    /// Plan `out` (checked against `inputs`) and write `bytes` to its temporary file.
    fn plan(inputs: RunInputs, force: bool, out: &Path, format: Format, bytes: &[u8]) -> Result<Staged> {
        let mut plan = OutputPlan::new(inputs, force);
        let id = plan.add(out, format, "-o")?;
        let mut staging = plan.begin();
        staging.write(id, bytes)?;
        Ok(Staged::Planned(staging))
    }

    /// Rename the output over its destination, unless standard output or error failed.
    fn commit(self) -> Result<()> {
        match self {
            Staged::Planned(staging) => super::super::commit_after_printing(staging).map(|_| ()),
            Staged::Merged(file) => {
                if let Some(Error::Output { path, message }) = crate::terminal::failure() {
                    return Err(Error::Output { path, message: format!("{message}; nothing written") });
                }
                file.commit()
            }
        }
    }
}

/// The sheets of the existing workbook the import may replace: Stations, and any other sheet
/// it writes that holds nothing below its header (as the template's PointMasses): nothing the
/// user wrote is lost.
fn replaceable(existing: &[u8], display: &str, imp: &Imported) -> Vec<String> {
    let mut out: Vec<String> = REPLACEABLE.iter().map(|s| s.to_string()).collect();
    let Ok(set) = wingbox::input::sheets::read_workbook_bytes(existing, display) else { return out };
    for (name, _, _, grid) in set.raw() {
        let written = imp.sheets.iter().any(|(n, _)| n.eq_ignore_ascii_case(name));
        let mut rows = grid.iter().filter(|r| r.iter().any(|c| !c.is_blank()));
        let header_only = rows.next().is_some() && rows.next().is_none();
        if written && (header_only || grid.iter().all(|r| r.iter().all(Cell::is_blank))) {
            out.push(name.to_string());
        }
    }
    out
}

/// A new workbook of the imported sheets; when the exports give Aircraft parameters (a
/// planform), the template's Aircraft sheet first, with those values and their sources.
fn new_workbook(imp: &Imported, display: &str) -> Result<Vec<u8>> {
    let mut sheets: Vec<(String, Vec<Vec<Cell>>)> = Vec::new();
    if !imp.aircraft.is_empty() {
        let template = template_sheets();
        let mut aircraft: Vec<Vec<Cell>> =
            template.raw().find(|(n, ..)| *n == "Aircraft").map(|(_, _, _, g)| g.to_vec()).unwrap_or_default();
        for v in &imp.aircraft {
            if let Some(row) =
                aircraft.iter_mut().find(|r| r.first().and_then(Cell::as_text).as_deref() == Some(v.name))
            {
                row.resize(4, Cell::Empty);
                row[1] = Cell::Number(v.value);
                row[3] = Cell::Text(v.note.clone());
            }
        }
        sheets.push(("Aircraft".into(), aircraft));
    }
    sheets.extend(imp.sheets.iter().cloned());
    sheets_workbook(&SheetSet::from_grids(display, sheets))
        .map_err(|e| Error::Output { path: display.to_string(), message: e.to_string() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn imported_text_is_quoted_and_guarded() {
        let t = |s: &str| Cell::Text(s.to_string());
        let grid = vec![
            vec![t("name"), t("mass [kg]"), t("note")],
            vec![t("=HYPERLINK(\"x\")"), Cell::Number(-2.5), t("a, b")],
            vec![t("@SUM(A1)"), Cell::Number(1.0), Cell::Empty],
            vec![t("-1e3"), Cell::Bool(true), t("line\nbreak")],
        ];
        assert_eq!(
            grid_csv(&grid),
            "name,mass [kg],note\n\"'=HYPERLINK(\"\"x\"\")\",-2.5,\"a, b\"\n\"'@SUM(A1)\",1,\n-1e3,true,\"line\nbreak\"\n"
        );
    }
}
