//! `wingbox size`: read, size, write the workbook (and JSON), print the summary.

use std::path::{Path, PathBuf};

use crate::cli::{CasesArg, MethodArg};
use crate::error::{Error, Result};
use crate::methods::standard;
use crate::model::{CasesMode, MethodKind};
use crate::report;

/// Options of `wingbox size`.
#[derive(Debug, Clone)]
pub struct SizeOptions {
    /// Input workbook or folder.
    pub input: PathBuf,
    /// Output workbook.
    pub output: Option<PathBuf>,
    /// JSON output.
    pub json: Option<PathBuf>,
    /// Method override.
    pub method: Option<MethodArg>,
    /// Quirk switches.
    pub quirks: Vec<String>,
    /// Cases override.
    pub cases: Option<CasesArg>,
    /// Exit 2 on a negative as-designed margin.
    pub check_design: bool,
    /// No summary.
    pub quiet: bool,
}

/// The default output workbook: `outputs/<stem>-sized.xlsx`.
pub fn default_output(input: &Path) -> PathBuf {
    PathBuf::from("outputs").join(format!("{}-sized.xlsx", crate::input::aircraft::file_stem(input)))
}

/// Run `wingbox size`.
pub fn run(opts: SizeOptions) -> Result<i32> {
    let bundle = crate::input::read_input(&opts.input)?;
    let mut ac = bundle.aircraft;
    if let Some(m) = opts.method {
        ac.method = match m {
            MethodArg::Standard => MethodKind::Standard,
            MethodArg::BarunaThesis => MethodKind::BarunaThesis,
        };
    }
    if let Some(c) = opts.cases {
        ac.cases_mode = match c {
            CasesArg::Generated => CasesMode::Generated,
            CasesArg::Explicit => CasesMode::Explicit,
            CasesArg::Both => CasesMode::Both,
        };
    }
    if ac.method == MethodKind::BarunaThesis {
        return Err(Error::Usage("method baruna-thesis is not available in this build yet".into()));
    }
    if !opts.quirks.is_empty() {
        return Err(Error::Usage("--quirk applies to method baruna-thesis only".into()));
    }
    let (envelope, selected) = super::load_cases(&ac)?;
    let mut result = standard::run(&ac, selected)?;
    if let Some(env) = &envelope {
        let mut w = env.warnings.clone();
        w.append(&mut result.warnings);
        result.warnings = w;
    }
    let input_name = opts.input.display().to_string();
    let out = opts.output.clone().unwrap_or_else(|| default_output(&opts.input));
    let book = report::workbook::standard_workbook(&ac, &result, &input_name)
        .map_err(|e| Error::Output { path: out.display().to_string(), message: e.to_string() })?;
    let mut written = Vec::new();
    report::files::write_atomic(&out, &book, &[&opts.input])?;
    written.push(out.display().to_string());
    if let Some(j) = &opts.json {
        let vn = envelope.as_ref().map(|e| serde_json::to_value(&e.diagrams)).transpose()
            .map_err(|e| Error::Output { path: j.display().to_string(), message: e.to_string() })?
            .unwrap_or(serde_json::Value::Array(vec![]));
        let doc = report::json::standard_document(&ac, &result, vec![("vn".into(), vn)]);
        let text = serde_json::to_string_pretty(&doc).map_err(|e| Error::Output { path: j.display().to_string(), message: e.to_string() })?;
        report::files::write_atomic(j, text.as_bytes(), &[&opts.input])?;
        written.push(j.display().to_string());
    }
    if !opts.quiet {
        print!("{}", report::summary::standard_summary(&ac, &result, &input_name, &written));
    }
    let negative_design = result
        .sizing
        .design
        .iter()
        .iter()
        .any(|(_, comp)| comp.iter().flatten().any(|checks| checks.iter().any(|c| c.margin.is_some_and(|m| m < 0.0))));
    Ok(if opts.check_design && negative_design { 2 } else { 0 })
}
