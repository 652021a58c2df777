//! `wingbox init OUT.xlsx`: write the input template.

use std::path::Path;

use wingbox::error::{Error, Result};
use wingbox::report::output_plan::{Format, OutputPlan, RunInputs};

/// Write the template to `output` (never over an existing file, wingbox's or not).
pub fn run(output: &Path) -> Result<i32> {
    if output.exists() {
        return Err(Error::Output {
            path: output.display().to_string(),
            message: "the file exists; choose another name".into(),
        });
    }
    let mut plan = OutputPlan::new(RunInputs::none(), false);
    let id = plan.add(output, Format::Workbook, "OUT")?;
    let bytes = wingbox::report::input_workbook::template_workbook()
        .map_err(|e| Error::Output { path: output.display().to_string(), message: e.to_string() })?;
    let mut staging = plan.begin();
    staging.write(id, &bytes)?;
    println!("wrote the input template {}", output.display());
    super::commit_after_printing(staging)?;
    Ok(0)
}
