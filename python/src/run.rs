//! `wingbox._wingbox.Run`: a sizing run ([`wingbox::SizingRun`]) held in Rust, with its typed
//! JSON document (docs/json.md) as Python objects, its JSON text and its workbook — the bytes
//! `wingbox size` writes. `wingbox.Result` (python/wingbox/_result.py) wraps it.

use std::path::PathBuf;
use std::sync::OnceLock;

use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyBytes;

use wingbox::report;
use wingbox::{Error, SizingRun};

use crate::convert::json_to_py;
use crate::errors::IntoPyResult;

/// A sizing run, as `wingbox size` computes it.
#[pyclass(module = "wingbox._wingbox", name = "Run", frozen)]
pub struct Run {
    run: SizingRun,
    /// The input as given (the workbook's Inputs sheet names it).
    input: String,
    /// The input file (never written over).
    input_path: PathBuf,
    /// Where the input's Sources sheet says the as-designed thicknesses come from (the Summary
    /// sheet quotes it, as the CLI's does).
    design_source: Option<String>,
    /// The JSON document as a value (made once, on the first access).
    value: OnceLock<serde_json::Value>,
    /// The whole document as Python objects (made once).
    document: PyOnceLock<Py<PyAny>>,
}

impl Run {
    /// The run of the input `input` (as given) at `input_path`.
    pub fn new(run: SizingRun, input: String, input_path: PathBuf, design_source: Option<String>) -> Run {
        Run { run, input, input_path, design_source, value: OnceLock::new(), document: PyOnceLock::new() }
    }

    fn json_value(&self) -> Result<&serde_json::Value, Error> {
        if let Some(v) = self.value.get() {
            return Ok(v);
        }
        let value = match &self.run {
            SizingRun::Standard(r) => serde_json::to_value(report::json::StandardDocument::of(r)),
            SizingRun::Thesis(r) => serde_json::to_value(report::json::ThesisDocument::of(r)),
        };
        let value = value.map_err(|e| Error::Model(format!("JSON document: {e}")))?;
        Ok(self.value.get_or_init(|| value))
    }

    fn workbook_bytes(&self) -> Result<Vec<u8>, Error> {
        report::workbook_bytes_with_sources(&self.run, &self.input, false, self.design_source.as_deref())
            .map_err(|e| Error::Output { path: "workbook".into(), message: e.to_string() })
    }
}

#[pymethods]
impl Run {
    /// The method: ``"standard"`` or ``"baruna-thesis"``.
    #[getter]
    fn method(&self) -> &'static str {
        match &self.run {
            SizingRun::Standard(_) => "standard",
            SizingRun::Thesis(_) => "baruna-thesis",
        }
    }

    /// The input as given.
    #[getter]
    fn input(&self) -> String {
        self.input.clone()
    }

    /// The JSON document of docs/json.md as Python objects (computed once): dicts in document
    /// order; arrays of numbers as float64 NumPy arrays (NaN for null), other arrays as lists.
    fn document(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        self.document
            .get_or_try_init(py, || -> PyResult<Py<PyAny>> {
                let value = py.detach(|| self.json_value()).py_err(py)?;
                Ok(json_to_py(py, value, "")?.unbind())
            })
            .map(|d| d.clone_ref(py))
    }

    /// One top-level key of the document (``"mass"``, ``"sizing"`` …) as Python objects,
    /// converted alone (cheaper than the whole document when only a part is read). Raises
    /// `KeyError` for a key the document of this method does not have.
    fn section<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        let value = py.detach(|| self.json_value()).py_err(py)?;
        match value.get(key) {
            Some(v) => json_to_py(py, v, key),
            None => Err(pyo3::exceptions::PyKeyError::new_err(key.to_string())),
        }
    }

    /// The JSON text `wingbox size --json` writes, byte for byte.
    fn to_json(&self, py: Python<'_>) -> PyResult<String> {
        py.detach(|| report::json::document_text(&self.run).map_err(|e| Error::Model(format!("JSON document: {e}"))))
            .py_err(py)
    }

    /// The annotated workbook `wingbox size -o` writes, as bytes.
    fn workbook<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        let bytes = py.detach(|| self.workbook_bytes()).py_err(py)?;
        Ok(PyBytes::new(py, &bytes))
    }

    /// Write the workbook to `path` (atomically; never over the input).
    fn write_workbook(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        py.detach(|| {
            let bytes = self.workbook_bytes()?;
            report::files::write_atomic(&path, &bytes, &[&self.input_path])
        })
        .py_err(py)
    }

    /// Write the JSON document to `path` (atomically; never over the input).
    fn write_json(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        py.detach(|| {
            let text = report::json::document_text(&self.run)
                .map_err(|e| Error::Output { path: path.display().to_string(), message: e.to_string() })?;
            report::files::write_atomic(&path, text.as_bytes(), &[&self.input_path])
        })
        .py_err(py)
    }

    /// The summary `wingbox size` prints (without the list of files written).
    fn summary(&self) -> String {
        report::summary_text(&self.run, &self.input, &[])
    }

    fn __repr__(&self) -> String {
        let ac = self.run.aircraft();
        match &self.run {
            SizingRun::Standard(r) => format!(
                "<wingbox.Result '{}', method standard: {} cases, box mass {:.1} kg (both wings)>",
                ac.name,
                r.result.cases.len(),
                r.result.sizing.mass.wing_kg
            ),
            SizingRun::Thesis(r) => {
                format!("<wingbox.Result '{}', method baruna-thesis: {} thesis rows>", ac.name, r.sheet.rows.len())
            }
        }
    }
}
