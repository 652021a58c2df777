//! `wingbox convert FOLDER OUT.xlsx`: a folder of CSV sheets written as one input workbook.

use std::path::Path;

use crate::error::{Error, Result};

/// Convert the CSV folder `input` to the workbook `output` (numbers as numbers, header notes).
pub fn run(input: &Path, output: &Path) -> Result<i32> {
    if !input.is_dir() {
        return Err(Error::Usage(format!("{}: expected a folder of CSV files", input.display())));
    }
    let sheets = crate::input::sheets::read_sheets(input)?;
    let bytes = crate::report::input_workbook::sheets_workbook(&sheets)
        .map_err(|e| Error::Output { path: output.display().to_string(), message: e.to_string() })?;
    crate::report::files::write_atomic(output, &bytes, &[input])?;
    println!("wrote {} ({} sheets from {})", output.display(), sheets.names().len(), input.display());
    Ok(0)
}
