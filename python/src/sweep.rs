//! Sweeps from Python: a [`SweepPlan`] (the `--vary` values checked, the definition line and
//! header of `wingbox sweep`, and a picklable payload), [`sweep_chunk`] (one task: a contiguous
//! range of variants sized in Rust by [`wingbox::sweep::run_range`], its rows as the CLI's CSV
//! records) and [`SweepTable`] (the chunks joined in variant order: the CSV file of `wingbox
//! sweep`, byte for byte, and its columns as NumPy arrays).
//!
//! A worker process keeps the [`Evaluator`] of the last few payloads it saw, so that a worker
//! given many chunks of one sweep reads the input and checks the values once.

use std::collections::HashMap;
use std::io::Write;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList, PyTuple};

use wingbox::analysis::iterate::IterationSettings;
use wingbox::input::table::Cell;
use wingbox::sweep::output::{self, csv_fields};
use wingbox::sweep::spec::KeyKind;
use wingbox::sweep::{Evaluator, Row, RowSink, RunSummary, SweepError, SweepSpec, Vary};
use wingbox::Error;

use crate::aircraft::{overrides_from_py, with_overrides, Aircraft, Source};
use crate::convert::{bool_array, f64_array, i64_array};
use crate::errors::{usage_error, IntoPyResult};

/// What a task needs to size variants: the input, the values set on it, the `--vary`
/// arguments and the iteration settings. Its Python form is a tuple of plain values.
#[derive(Debug, Clone, PartialEq)]
struct Payload {
    source: Source,
    fingerprint: u64,
    overrides: Vec<(String, Cell)>,
    vary: Vec<String>,
    iterate: Option<IterationSettings>,
}

impl Payload {
    fn from_py(obj: &Bound<'_, PyAny>) -> PyResult<Payload> {
        let t = obj.cast::<PyTuple>()?;
        let iterate: Option<(f64, usize)> = t.get_item(5)?.extract()?;
        Ok(Payload {
            source: Source { absolute: t.get_item(0)?.extract::<PathBuf>()?, display: t.get_item(1)?.extract()? },
            fingerprint: t.get_item(2)?.extract()?,
            overrides: overrides_from_py(&t.get_item(3)?)?,
            vary: t.get_item(4)?.extract()?,
            iterate: iterate.map(|(tolerance, max_iterations)| IterationSettings { tolerance, max_iterations }),
        })
    }

    fn to_py<'py>(&self, py: Python<'py>, overrides: Bound<'py, PyList>) -> PyResult<Bound<'py, PyTuple>> {
        let iterate = self.iterate.map(|s| (s.tolerance, s.max_iterations));
        (
            self.source.absolute.display().to_string(),
            self.source.display.clone(),
            self.fingerprint,
            overrides,
            self.vary.clone(),
            iterate,
        )
            .into_pyobject(py)
    }

    /// A key naming the payload exactly (for the evaluator cache).
    fn key(&self) -> String {
        let cells: Vec<String> = self
            .overrides
            .iter()
            .map(|(k, c)| match c {
                Cell::Number(x) => format!("{k}=n{:016x}", x.to_bits()),
                Cell::Text(s) => format!("{k}=t{s:?}"),
                _ => format!("{k}=-"),
            })
            .collect();
        let it = self.iterate.map(|s| (s.tolerance.to_bits(), s.max_iterations));
        format!("{:?}|{:016x}|{cells:?}|{:?}|{it:?}", self.source, self.fingerprint, self.vary)
    }

    fn spec(&self, sharded: bool) -> Result<SweepSpec, SweepError> {
        let varies = self.vary.iter().map(|a| Vary::parse(a)).collect::<Result<Vec<_>, _>>()?;
        SweepSpec::new(varies, sharded)
    }

    /// The evaluator: read the input (refusing one whose bytes changed), write the values set,
    /// check every varied value.
    fn evaluator(&self, pool: &rayon::ThreadPool) -> Result<Evaluator, Error> {
        let now = wingbox::input::fingerprint::input_fingerprint(&self.source.absolute)?;
        if now != self.fingerprint {
            return Err(Error::Usage(format!(
                "{}: the file changed since the sweep was planned (fingerprint {:016x}, now {now:016x})",
                self.source.display, self.fingerprint
            )));
        }
        let loaded = self.source.read()?;
        let sheets = with_overrides(&loaded.sheets, &self.overrides)?;
        let spec = self.spec(true).map_err(|e| Error::Usage(e.to_string()))?;
        pool.install(|| Evaluator::new(spec, sheets, &loaded.stem, &loaded.base_dir, self.iterate))
            .map_err(|e| Error::Usage(e.to_string()))
    }
}

type Cached = (String, Arc<Evaluator>);

/// The evaluators of the last payloads this process saw (most recent last).
static EVALUATORS: Mutex<Vec<Cached>> = Mutex::new(Vec::new());
/// Most evaluators kept.
const KEEP: usize = 4;
/// Thread pools by thread count (0: every core).
static POOLS: Mutex<Option<HashMap<usize, Arc<rayon::ThreadPool>>>> = Mutex::new(None);

fn pool(threads: usize) -> Result<Arc<rayon::ThreadPool>, Error> {
    let mut pools = POOLS.lock().unwrap_or_else(|e| e.into_inner());
    let pools = pools.get_or_insert_with(HashMap::new);
    if let Some(p) = pools.get(&threads) {
        return Ok(p.clone());
    }
    let p = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::Usage(format!("threads: {e}")))?;
    let p = Arc::new(p);
    pools.insert(threads, p.clone());
    Ok(p)
}

fn cached_evaluator(payload: &Payload, pool: &rayon::ThreadPool) -> Result<Arc<Evaluator>, Error> {
    let key = payload.key();
    {
        let cache = EVALUATORS.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((_, ev)) = cache.iter().find(|(k, _)| *k == key) {
            return Ok(ev.clone());
        }
    }
    let ev = Arc::new(payload.evaluator(pool)?);
    let mut cache = EVALUATORS.lock().unwrap_or_else(|e| e.into_inner());
    cache.retain(|(k, _)| *k != key);
    cache.push((key, ev.clone()));
    if cache.len() > KEEP {
        cache.remove(0);
    }
    Ok(ev)
}

/// Rows as the CSV records of `wingbox sweep` (after its definition line and header).
struct CsvRecords {
    out: csv::Writer<Vec<u8>>,
}

impl RowSink for CsvRecords {
    fn row(&mut self, eval: &Evaluator, row: &Row) -> Result<(), SweepError> {
        self.out.write_record(csv_fields(eval, row)).map_err(|e| SweepError::Output(e.to_string()))
    }
}

/// A sweep of an aircraft: the `--vary` arguments checked, the definition line and header of
/// `wingbox sweep`, and the payload its tasks receive.
#[pyclass(module = "wingbox._wingbox", name = "SweepPlan", frozen)]
pub struct SweepPlan {
    payload: Payload,
    overrides_py: Py<PyList>,
    spec: SweepSpec,
    definition: String,
}

/// The definition line of `wingbox sweep` for the input `source`, with the values set on the
/// aircraft after the fingerprint (`| set rib_pitch=0.55`).
fn definition(payload: &Payload, spec: &SweepSpec) -> String {
    let path = std::path::Path::new(&payload.source.display);
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("input").to_string();
    let line = output::definition_line(&name, payload.fingerprint, spec, payload.iterate);
    if payload.overrides.is_empty() {
        return line;
    }
    let set: Vec<String> = payload
        .overrides
        .iter()
        .map(|(k, c)| match c {
            Cell::Number(x) => format!(" | set {k}={x}"),
            Cell::Text(s) => format!(" | set {k}={s}"),
            _ => format!(" | set {k}="),
        })
        .collect();
    let cut = line.find(" | vary ").unwrap_or(line.len());
    format!("{}{}{}", &line[..cut], set.concat(), &line[cut..])
}

#[pymethods]
impl SweepPlan {
    /// Plan a sweep of `aircraft` over the `--vary` arguments `vary`
    /// (``"rib_pitch[mm]=400:800:50"``), with the loads ↔ mass iteration when `iterate` is
    /// ``(tolerance, max_iterations)``. `sharded` lifts the limit of 10⁷ variants (a sweep
    /// split into tasks). The input is read and every value checked here (in `threads`
    /// threads, 0 for every core), so a bad value fails before any task runs.
    #[new]
    #[pyo3(signature = (aircraft, vary, iterate=None, sharded=false, threads=0))]
    fn new(
        py: Python<'_>,
        aircraft: PyRef<'_, Aircraft>,
        vary: Vec<String>,
        iterate: Option<(f64, usize)>,
        sharded: bool,
        threads: usize,
    ) -> PyResult<SweepPlan> {
        let payload = Payload {
            source: aircraft.source.clone(),
            fingerprint: aircraft.fingerprint,
            overrides: aircraft.overrides.clone(),
            vary,
            iterate: iterate.map(|(tolerance, max_iterations)| IterationSettings { tolerance, max_iterations }),
        };
        let overrides_py = aircraft.overrides_py(py)?.unbind();
        drop(aircraft);
        let spec = payload.spec(sharded).map_err(|e| usage_error(py, &e.to_string()))?;
        py.detach(|| pool(threads).and_then(|p| cached_evaluator(&payload, &p)).map(|_| ())).py_err(py)?;
        let definition = definition(&payload, &spec);
        Ok(SweepPlan { payload, overrides_py, spec, definition })
    }

    /// Number of variants of the full factorial.
    #[getter]
    fn total(&self) -> u64 {
        self.spec.total
    }

    /// The definition line of the CSV file (as `wingbox sweep` writes it).
    #[getter]
    fn definition(&self) -> String {
        self.definition.clone()
    }

    /// The header row: ``variant``, the varied parameters ``key [unit]``, the result columns.
    #[getter]
    fn header(&self) -> Vec<String> {
        output::header(&self.spec, self.payload.iterate.is_some())
    }

    /// The plain-tuple payload a task receives (picklable): input paths, fingerprint, values
    /// set, `--vary` arguments, iteration settings.
    #[getter]
    fn payload<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        self.payload.to_py(py, self.overrides_py.bind(py).clone())
    }
}

/// Size the variants `start` … `stop − 1` of the sweep `payload` in this process, on `threads`
/// threads (0: every core), without the GIL. Returns ``(csv_records: bytes, rows, errors,
/// lightest)`` with `lightest` ``(variant, wing_kg)`` of the lightest variant whose margins are
/// all ≥ 0, or None.
#[pyfunction]
#[pyo3(signature = (payload, start, stop, threads=1))]
pub fn sweep_chunk<'py>(
    py: Python<'py>,
    payload: &Bound<'py, PyAny>,
    start: u64,
    stop: u64,
    threads: usize,
) -> PyResult<Bound<'py, PyTuple>> {
    let payload = Payload::from_py(payload)?;
    let (bytes, summary) = py
        .detach(|| -> Result<(Vec<u8>, RunSummary), Error> {
            let pool = pool(threads)?;
            let ev = cached_evaluator(&payload, &pool)?;
            let mut sink = CsvRecords { out: csv::Writer::from_writer(Vec::new()) };
            let summary = pool
                .install(|| wingbox::sweep::run_range(&ev, start..stop, &mut sink, &mut |_| {}))
                .map_err(|e| Error::Usage(e.to_string()))?;
            let bytes = sink.out.into_inner().map_err(|e| Error::Usage(e.to_string()))?;
            Ok((bytes, summary))
        })
        .py_err(py)?;
    (PyBytes::new(py, &bytes), summary.rows, summary.errors, summary.lightest).into_pyobject(py)
}

/// The rows of a sweep, joined from its chunks in variant order.
#[pyclass(module = "wingbox._wingbox", name = "SweepTable", frozen)]
pub struct SweepTable {
    input: PathBuf,
    definition: String,
    header: Vec<String>,
    kinds: Vec<Column>,
    records: Vec<u8>,
    summary: RunSummary,
}

/// How a column of the CSV reads.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Column {
    /// The variant index.
    Index,
    /// A number (NaN when empty).
    Number,
    /// Text (empty when none).
    Text,
    /// The iteration count (−1 when empty).
    Count,
    /// true/false (false when empty).
    Flag,
}

fn column_kinds(spec: &SweepSpec, header: &[String]) -> Vec<Column> {
    let mut kinds = vec![Column::Index];
    kinds.extend(spec.varies.iter().map(|v| match v.kind {
        KeyKind::Number(_) => Column::Number,
        KeyKind::Material => Column::Text,
    }));
    for h in &header[kinds.len()..] {
        kinds.push(match h.as_str() {
            "iterations" => Column::Count,
            "converged" => Column::Flag,
            h if h.ends_with(']') => Column::Number,
            _ => Column::Text,
        });
    }
    kinds
}

#[pymethods]
impl SweepTable {
    /// Join the chunks `parts` (each the tuple [`sweep_chunk`] returns, in variant order) of
    /// the sweep `plan`.
    #[new]
    fn new(plan: &SweepPlan, parts: &Bound<'_, PyList>) -> PyResult<SweepTable> {
        let header = output::header(&plan.spec, plan.payload.iterate.is_some());
        let mut records = Vec::new();
        let mut summary = RunSummary::default();
        for part in parts.iter() {
            let (bytes, rows, errors, lightest): (Vec<u8>, u64, u64, Option<(u64, f64)>) = part.extract()?;
            records.extend_from_slice(&bytes);
            summary.rows += rows;
            summary.errors += errors;
            // in variant order, the first strictly lighter one, as a whole sweep keeps it
            if let Some((v, w)) = lightest {
                if summary.lightest.is_none_or(|(_, best)| w < best) {
                    summary.lightest = Some((v, w));
                }
            }
        }
        if summary.rows != plan.spec.total {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "the chunks hold {} rows, the sweep has {} variants",
                summary.rows, plan.spec.total
            )));
        }
        let kinds = column_kinds(&plan.spec, &header);
        let input = plan.payload.source.absolute.clone();
        Ok(SweepTable { input, definition: plan.definition.clone(), header, kinds, records, summary })
    }

    /// The CSV text `wingbox sweep -o sweep.csv` writes: definition line, header, rows.
    fn csv_bytes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        let bytes = self.file_bytes().map_err(|e| usage_error(py, &e))?;
        Ok(PyBytes::new(py, &bytes))
    }

    /// Write the CSV file to `path` (atomically; never over the input).
    fn to_csv(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        let bytes = self.file_bytes().map_err(|e| usage_error(py, &e))?;
        py.detach(|| wingbox::report::files::write_atomic(&path, &bytes, &[&self.input])).py_err(py)
    }

    /// The columns by key (the header without its unit): ``variant`` int64; numbers float64
    /// (NaN where empty); ``iterations`` int64 (−1 where empty); ``converged`` bool; text as
    /// lists of str ("" where empty).
    fn columns<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let n = self.summary.rows as usize;
        let mut numbers: Vec<Vec<f64>> = self.kinds.iter().map(|_| Vec::with_capacity(n)).collect();
        let mut ints: Vec<Vec<i64>> = self.kinds.iter().map(|_| Vec::new()).collect();
        let mut flags: Vec<Vec<bool>> = self.kinds.iter().map(|_| Vec::new()).collect();
        let mut texts: Vec<Vec<String>> = self.kinds.iter().map(|_| Vec::new()).collect();
        let bad = |m: String| pyo3::exceptions::PyValueError::new_err(format!("sweep rows: {m}"));
        let mut reader = csv::ReaderBuilder::new().has_headers(false).from_reader(self.records.as_slice());
        let mut rec = csv::StringRecord::new();
        while reader.read_record(&mut rec).map_err(|e| bad(e.to_string()))? {
            for (c, kind) in self.kinds.iter().enumerate() {
                let field = rec.get(c).unwrap_or("");
                match kind {
                    Column::Index => ints[c].push(field.parse().map_err(|_| bad(format!("variant '{field}'")))?),
                    Column::Number => numbers[c].push(if field.is_empty() {
                        f64::NAN
                    } else {
                        field.parse().map_err(|_| bad(format!("number '{field}'")))?
                    }),
                    Column::Count => ints[c].push(if field.is_empty() { -1 } else { field.parse().unwrap_or(-1) }),
                    Column::Flag => flags[c].push(field == "true"),
                    Column::Text => texts[c].push(field.to_string()),
                }
            }
        }
        let d = PyDict::new(py);
        for (c, kind) in self.kinds.iter().enumerate() {
            let key = self.header[c].split(" [").next().unwrap_or(&self.header[c]);
            let value: Bound<'_, PyAny> = match kind {
                Column::Index | Column::Count => i64_array(py, &ints[c])?,
                Column::Number => f64_array(py, &numbers[c])?,
                Column::Flag => bool_array(py, &flags[c])?,
                Column::Text => PyList::new(py, &texts[c])?.into_any(),
            };
            d.set_item(key, value)?;
        }
        Ok(d)
    }

    /// The definition line.
    #[getter]
    fn definition(&self) -> String {
        self.definition.clone()
    }

    /// The header row.
    #[getter]
    fn header(&self) -> Vec<String> {
        self.header.clone()
    }

    /// Rows (one per variant).
    #[getter]
    fn rows(&self) -> u64 {
        self.summary.rows
    }

    /// Rows with an error.
    #[getter]
    fn errors(&self) -> u64 {
        self.summary.errors
    }

    /// ``(variant, wing_kg)`` of the lightest variant whose margins are all ≥ 0 (the first of
    /// equal ones), or None.
    #[getter]
    fn lightest(&self) -> Option<(u64, f64)> {
        self.summary.lightest
    }
}

impl SweepTable {
    fn file_bytes(&self) -> Result<Vec<u8>, String> {
        let mut out = Vec::with_capacity(self.records.len() + 1024);
        writeln!(out, "{}", self.definition).map_err(|e| e.to_string())?;
        let mut w = csv::Writer::from_writer(out);
        w.write_record(&self.header).map_err(|e| e.to_string())?;
        let mut out = w.into_inner().map_err(|e| e.to_string())?;
        out.extend_from_slice(&self.records);
        Ok(out)
    }
}
