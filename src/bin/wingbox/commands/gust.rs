//! `wingbox gust INPUT [-o gust.svg]`: the 14 CFR 25.341(a) tuned discrete gust per mass case
//! and altitude — Δn against the gust gradient H at VC and VD as a table, the tuned H, the Pratt
//! values beside them — and an SVG of Δn(H) and of Δn(t) for the tuned gusts.

use std::path::{Path, PathBuf};

use wingbox::envelope::tuned_gust;
use wingbox::error::{Error, Result};
use wingbox::model::GustMethod;
use wingbox::report::capacity;
use wingbox::report::output_plan::{Format, OutputPlan, RunInputs};

/// Run `wingbox gust`.
pub fn run(input: &Path, output: Option<&Path>, force: bool) -> Result<i32> {
    let bundle = wingbox::input::read_input(input)?;
    let out: PathBuf = output.map(Path::to_path_buf).unwrap_or_else(|| {
        PathBuf::from("outputs").join(format!("{}-gust.svg", wingbox::input::aircraft::file_stem(input)))
    });
    let mut plan = OutputPlan::new(RunInputs::of(input, &bundle.named_files), force);
    let id = plan.add(&out, Format::Svg, "-o")?;
    let output_error = |message: String| Error::Output { path: out.display().to_string(), message };
    let (count, what) = super::vn::panels(&bundle.aircraft, "tuned-gust studies");
    capacity::check_svg(&what, count, capacity::GUST_STUDY_BYTES).map_err(output_error)?;
    let mut ac = bundle.aircraft.clone();
    let matrix_method = ac.gust_method;
    if !ac.gust_method.tuned() {
        ac.gust_method = GustMethod::Both;
    }
    let env = wingbox::analysis::checked_envelope(&ac)?;
    let mut ignored = Vec::new(); // the same choices are in env.warnings
    let studies = tuned_gust::study(&ac, &env.diagrams, &mut ignored).map_err(Error::TunedGust)?;
    let svg = wingbox::report::gust_svg::gust_svg(&studies).map_err(|e| output_error(e.to_string()))?;
    let mut staging = plan.begin();
    staging.write(id, svg.as_bytes())?;
    print!("{}", wingbox::report::tables::gust_table(&studies));
    if matrix_method == GustMethod::Pratt {
        println!("note: gust_method = pratt: the tuned gust is shown for comparison; the load-case matrix keeps Pratt gusts only");
    }
    for w in &env.warnings {
        println!("warning: {w}");
    }
    println!("wrote {}", out.display());
    super::commit_after_printing(staging)?;
    Ok(0)
}
