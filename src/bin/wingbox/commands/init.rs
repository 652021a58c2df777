//! `wingbox init OUT.xlsx [--example]`: write the input template, or the template filled with
//! a small example aircraft.

use std::path::Path;

use wingbox::error::{Error, Result};
use wingbox::report::output_plan::{Format, OutputPlan, RunInputs};

/// Write the template (with `example`, filled with the example aircraft) to `output` (never
/// over an existing file, wingbox's or not).
pub fn run(output: &Path, example: bool) -> Result<i32> {
    if output.exists() {
        return Err(Error::Output {
            path: output.display().to_string(),
            message: "the file exists; choose another name".into(),
        });
    }
    let mut plan = OutputPlan::new(RunInputs::none(), false);
    let id = plan.add(output, Format::Workbook, "OUT")?;
    let bytes = if example {
        wingbox::report::input_workbook::example_workbook()?
    } else {
        wingbox::report::input_workbook::template_workbook()
            .map_err(|e| Error::Output { path: output.display().to_string(), message: e.to_string() })?
    };
    let mut staging = plan.begin();
    staging.write(id, &bytes)?;
    if example {
        println!(
            "wrote the example aircraft {} (a four-seat Part 23 single): wingbox size {} sizes it as it is",
            output.display(),
            output.display()
        );
    } else {
        println!(
            "wrote the input template {}: fill the fields its README sheet lists (orange on their sheets), then wingbox validate {}",
            output.display(),
            output.display()
        );
    }
    super::commit_after_printing(staging)?;
    Ok(0)
}
