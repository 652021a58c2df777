//! `wingbox convert FOLDER OUT.xlsx`: a folder of CSV sheets written as one input workbook.

use std::path::Path;

use wingbox::error::{Error, Result};
use wingbox::report::output_plan::{Format, OutputPlan, RunInputs};

/// Convert the CSV folder `input` to the workbook `output` (numbers as numbers, header notes);
/// `force` replaces an existing file that is not a wingbox output.
pub fn run(input: &Path, output: &Path, force: bool) -> Result<i32> {
    if !input.is_dir() {
        return Err(Error::Usage(format!("{}: expected a folder of CSV files", input.display())));
    }
    let mut plan = OutputPlan::new(RunInputs::of(input, &[]), force);
    let id = plan.add(output, Format::Workbook, "OUT")?;
    let sheets = wingbox::input::sheets::read_sheets(input)?;
    let most = wingbox::report::capacity::MAX_SHEET_COLUMNS;
    for (name, _, first_col, grid) in sheets.raw() {
        let width = first_col + grid.iter().map(Vec::len).max().unwrap_or(0);
        if width > most {
            return Err(Error::Output {
                path: output.display().to_string(),
                message: format!(
                    "sheet '{name}' of {} has {width} columns; a workbook sheet holds at most {most}",
                    input.display()
                ),
            });
        }
    }
    let bytes = wingbox::report::input_workbook::sheets_workbook(&sheets)
        .map_err(|e| Error::Output { path: output.display().to_string(), message: e.to_string() })?;
    let mut staging = plan.begin();
    staging.write(id, &bytes)?;
    println!("wrote {} ({} sheets from {})", output.display(), sheets.names().len(), input.display());
    super::commit_after_printing(staging)?;
    Ok(0)
}
