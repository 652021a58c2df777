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
    let bytes = wingbox::report::input_workbook::sheets_workbook(&sheets)
        .map_err(|e| Error::Output { path: output.display().to_string(), message: e.to_string() })?;
    let mut staging = plan.begin();
    staging.write(id, &bytes)?;
    staging.commit()?;
    println!("wrote {} ({} sheets from {})", output.display(), sheets.names().len(), input.display());
    Ok(0)
}
