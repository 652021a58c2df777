//! `wingbox sweep`: read the input, size every variant of the factorial of `--vary` values (or
//! of one shard of it) on a local thread pool, stream the rows to CSV or write a workbook, and
//! print a summary; `--merge` joins the CSV files of shards.

use std::io::{BufReader, IsTerminal};
use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

use wingbox::error::{Error, Result};
use wingbox::report::output_plan::{Format, OutputPlan, RunInputs};
use wingbox::sweep::output::{self, CsvSink, XlsxSink};
use wingbox::sweep::spec::VaryValue;
use wingbox::sweep::{self, Evaluator, RunSummary, Shard, SweepError, SweepSpec, Vary};

/// Options of `wingbox sweep`.
#[derive(Debug, Clone, Default)]
pub struct SweepOptions {
    /// Input workbook or folder (not with `merge`).
    pub input: Option<PathBuf>,
    /// `--vary` arguments.
    pub vary: Vec<String>,
    /// Output file (.csv or .xlsx).
    pub output: Option<PathBuf>,
    /// Worker threads (None: every core).
    pub threads: Option<usize>,
    /// `--shard K/N`.
    pub shard: Option<String>,
    /// `--iterate` with its tolerance and most sizings.
    pub iterate: Option<wingbox::analysis::iterate::IterationSettings>,
    /// CSV files to merge.
    pub merge: Vec<PathBuf>,
    /// No progress bar, no summary.
    pub quiet: bool,
    /// Replace an existing file that is not a wingbox output.
    pub force: bool,
}

fn usage(e: SweepError) -> Error {
    Error::Usage(e.to_string())
}

/// The default output: `outputs/<stem>-sweep.csv`.
pub fn default_output(input: &Path) -> PathBuf {
    PathBuf::from("outputs").join(format!("{}-sweep.csv", wingbox::input::aircraft::file_stem(input)))
}

/// FNV-1a of the input: the workbook's bytes, or a folder's CSV file names and bytes in name
/// order.
pub fn input_fingerprint(input: &Path) -> Result<u64> {
    let read = |p: &Path| std::fs::read(p).map_err(|source| Error::Io { path: p.display().to_string(), source });
    if input.is_dir() {
        let mut files: Vec<PathBuf> = std::fs::read_dir(input)
            .map_err(|source| Error::Io { path: input.display().to_string(), source })?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("csv")))
            .collect();
        files.sort();
        let mut h = output::FNV_OFFSET;
        for f in files {
            h = output::fnv1a64(f.file_name().and_then(|n| n.to_str()).unwrap_or("").as_bytes(), h);
            h = output::fnv1a64(&read(&f)?, h);
        }
        Ok(h)
    } else {
        Ok(output::fnv1a64(&read(input)?, output::FNV_OFFSET))
    }
}

fn format_of(path: &Path) -> Result<Format> {
    match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("csv") => Ok(Format::Csv),
        Some("xlsx") => Ok(Format::Workbook),
        _ => Err(Error::Usage(format!("-o {}: the sweep output is .csv or .xlsx", path.display()))),
    }
}

fn progress_bar(len: u64, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new(len);
    if let Ok(style) =
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} variants, {rate}, ETA {eta}")
    {
        // whole variants per second (indicatif's {per_sec} prints fractions of a variant)
        let rate = |state: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
            let _ = write!(w, "{:.0} variants/s", state.per_sec());
        };
        pb.set_style(style.with_key("rate", rate).progress_chars("=> "));
    }
    pb
}

/// The variant's values as `key = value unit`, for the summary.
fn describe_variant(spec: &SweepSpec, variant: u64) -> String {
    spec.varies
        .iter()
        .zip(spec.digits(variant))
        .map(|(v, d)| match v.value(d) {
            VaryValue::Number(x) => {
                format!("{} = {x}{}", v.key, v.unit.as_ref().map(|u| format!(" {u}")).unwrap_or_default())
            }
            VaryValue::Name(n) => format!("{} = {n}", v.key),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// Run `wingbox sweep`.
pub fn run(opts: SweepOptions) -> Result<i32> {
    if !opts.merge.is_empty() {
        return merge(&opts);
    }
    let input =
        opts.input.clone().ok_or_else(|| Error::Usage("wingbox sweep needs an INPUT workbook (or --merge)".into()))?;
    let varies = opts.vary.iter().map(|a| Vary::parse(a)).collect::<std::result::Result<Vec<_>, _>>().map_err(usage)?;
    let shard = opts.shard.as_deref().map(Shard::parse).transpose().map_err(usage)?;
    let spec = SweepSpec::new(varies, shard.is_some()).map_err(usage)?;
    let out = opts.output.clone().unwrap_or_else(|| default_output(&input));
    let format = format_of(&out)?;
    let part = shard.unwrap_or_else(Shard::all);
    let rows = part.len(spec.total);
    if format == Format::Workbook && rows > output::MAX_XLSX_ROWS {
        return Err(Error::Usage(format!(
            "{rows} variants: a workbook holds at most {} rows; write CSV (-o sweep.csv) or split the sweep with --shard",
            output::MAX_XLSX_ROWS
        )));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.threads.unwrap_or(0))
        .build()
        .map_err(|e| Error::Usage(format!("--threads: {e}")))?;
    let threads = pool.current_num_threads();
    let sheets = wingbox::input::sheets::read_sheets(&input)?;
    let name = input.file_name().and_then(|n| n.to_str()).unwrap_or("input").to_string();
    let definition = output::definition_line(&name, input_fingerprint(&input)?, &spec, opts.iterate);
    let stem = wingbox::input::aircraft::file_stem(&input);
    let base_dir = wingbox::input::aircraft::base_dir(&input);
    let named = wingbox::input::named_files(&sheets, &base_dir);
    let mut plan = OutputPlan::new(RunInputs::of(&input, &named), opts.force);
    let id = plan.add(&out, format, "-o")?;

    let t_prepare = Instant::now();
    let eval = pool.install(|| Evaluator::new(spec, sheets, &stem, &base_dir, opts.iterate)).map_err(usage)?;
    let prepare_s = t_prepare.elapsed().as_secs_f64();
    let pb = progress_bar(rows, opts.quiet);
    let t_run = Instant::now();
    let mut staging = plan.begin();
    let summary: RunSummary = match format {
        Format::Workbook => {
            let mut sink = XlsxSink::new(&definition, shard, &eval).map_err(|e| output_error(&out, e))?;
            let s = pool
                .install(|| sweep::run(&eval, part, &mut sink, &mut |done| pb.set_position(done)))
                .map_err(|e| output_error(&out, e))?;
            let bytes = sink.finish(&eval).map_err(|e| output_error(&out, e))?;
            staging.write(id, &bytes)?;
            s
        }
        _ => {
            // streamed into the temporary file: an interruption removes it (the signal handler)
            let file = staging.file(id)?;
            let mut sink = CsvSink::new(file, &definition, shard, &eval).map_err(|e| output_error(&out, e))?;
            let s = pool
                .install(|| sweep::run(&eval, part, &mut sink, &mut |done| pb.set_position(done)))
                .map_err(|e| output_error(&out, e))?;
            sink.finish().map_err(|e| output_error(&out, e))?;
            s
        }
    };
    let run_s = t_run.elapsed().as_secs_f64();
    pb.finish_and_clear();
    if !opts.quiet {
        let spec = &eval.spec;
        let dims: Vec<String> = spec.varies.iter().map(|v| format!("{} ({})", v.text, v.len())).collect();
        let how = match eval.iterate {
            Some(s) => {
                format!(", loads ↔ mass iterated (tolerance {}, at most {} sizings)", s.tolerance, s.max_iterations)
            }
            None => String::new(),
        };
        println!("wingbox {} sweep — {}, method standard{how}", env!("CARGO_PKG_VERSION"), eval.base.name);
        println!("varied: {}", dims.join(" × "));
        match shard {
            Some(s) => {
                println!("variants: {} in the sweep; shard {}/{}: {} sized", spec.total, s.index, s.count, summary.rows)
            }
            None => println!("variants: {}", summary.rows),
        }
        println!("rows with an error: {}", summary.errors);
        match summary.lightest {
            Some((v, w)) => println!(
                "lightest with every margin ≥ 0: variant {v} ({}): wing box {w:.1} kg (both wings)",
                describe_variant(spec, v)
            ),
            None => println!("lightest with every margin ≥ 0: none"),
        }
        // the rate counts both phases: checking the values is part of what a sweep costs
        println!(
            "time: {prepare_s:.3} s to check the values + {run_s:.3} s to size = {:.0} variants/s on {threads} thread(s)",
            summary.rows as f64 / (prepare_s + run_s).max(1e-9)
        );
        println!("wrote: {}", out.display());
    }
    super::commit_after_printing(staging)?;
    Ok(0)
}

fn output_error(out: &Path, e: SweepError) -> Error {
    match e {
        SweepError::Output(message) => Error::Output { path: out.display().to_string(), message },
        other => usage(other),
    }
}

fn merge(opts: &SweepOptions) -> Result<i32> {
    if opts.input.is_some() || !opts.vary.is_empty() || opts.shard.is_some() || opts.iterate.is_some() {
        return Err(Error::Usage("--merge takes only the shard CSV files and -o".into()));
    }
    let out = opts.output.clone().ok_or_else(|| Error::Usage("--merge needs -o OUT.csv".into()))?;
    if format_of(&out)? != Format::Csv {
        return Err(Error::Usage(format!("{}: --merge writes CSV", out.display())));
    }
    let mut plan_inputs = RunInputs::none();
    for p in &opts.merge {
        plan_inputs = plan_inputs.with(p);
    }
    let mut plan = OutputPlan::new(plan_inputs, opts.force);
    let id = plan.add(&out, Format::Csv, "-o")?;
    let mut inputs = Vec::new();
    for p in &opts.merge {
        let f = std::fs::File::open(p).map_err(|source| Error::Io { path: p.display().to_string(), source })?;
        inputs.push((p.display().to_string(), BufReader::with_capacity(1 << 16, f)));
    }
    let mut staging = plan.begin();
    let rows = output::merge(inputs, staging.file(id)?).map_err(|e| output_error(&out, e))?;
    if !opts.quiet {
        println!("merged {} shard file(s): {rows} variants in order\nwrote: {}", opts.merge.len(), out.display());
    }
    super::commit_after_printing(staging)?;
    Ok(0)
}
