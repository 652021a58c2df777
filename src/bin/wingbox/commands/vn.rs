//! `wingbox vn INPUT [-o vn.svg]`: the table of speeds and load factors, and the V-n diagrams.

use std::path::{Path, PathBuf};

use wingbox::error::{Error, Result};
use wingbox::report::capacity;
use wingbox::report::output_plan::{Format, OutputPlan, RunInputs};

/// The panels of a drawing with one panel per mass case and altitude, described for a
/// refusal: "V-n diagrams (20 mass cases × 100 altitudes)".
pub fn panels(ac: &wingbox::model::Aircraft, what: &str) -> (usize, String) {
    let (m, a) = (ac.mass_cases.len(), ac.altitudes_m.len().max(1));
    (m * a, format!("{what} ({m} mass cases × {a} altitudes)"))
}

/// Run `wingbox vn`.
pub fn run(input: &Path, output: Option<&Path>, force: bool) -> Result<i32> {
    let bundle = wingbox::input::read_input(input)?;
    let ac = &bundle.aircraft;
    let out: PathBuf = output.map(Path::to_path_buf).unwrap_or_else(|| {
        PathBuf::from("outputs").join(format!("{}-vn.svg", wingbox::input::aircraft::file_stem(input)))
    });
    let mut plan = OutputPlan::new(RunInputs::of(input, &bundle.named_files), force);
    let id = plan.add(&out, Format::Svg, "-o")?;
    let (count, what) = panels(ac, "V-n diagrams");
    let output_error = |message: String| Error::Output { path: out.display().to_string(), message };
    capacity::check_svg(&what, count, capacity::VN_DIAGRAM_BYTES).map_err(output_error)?;
    let env = wingbox::analysis::checked_envelope(ac)?;
    let columns = ac.altitudes_m.len().clamp(1, 3);
    let svg = wingbox::report::vn_svg::vn_svg_grid(&env.diagrams, columns).map_err(|e| output_error(e.to_string()))?;
    let mut staging = plan.begin();
    staging.write(id, svg.as_bytes())?;
    print!("{}", wingbox::report::tables::vn_table(&env.diagrams));
    for w in &env.warnings {
        println!("warning: {w}");
    }
    println!("wrote {}", out.display());
    super::commit_after_printing(staging)?;
    Ok(0)
}
