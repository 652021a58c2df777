//! wingbox's errors as Python exceptions. The classes live in `wingbox/_errors.py` (so that they
//! pickle with their attributes, e.g. from a Dask worker); this module builds them from
//! [`wingbox::Error`]: an [`InputError`] becomes `wingbox.InputError` carrying the file, sheet,
//! row, column (or line) and hint; an I/O error an `OSError` with its path; a usage problem
//! `wingbox.UsageError`; the rest `wingbox.ModelError` or `wingbox.OutputError`.

use pyo3::exceptions::PyOSError;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyList};

use wingbox::error::column_letters;
use wingbox::{Error, InputError};

static ERRORS: PyOnceLock<Py<PyModule>> = PyOnceLock::new();

/// The module `wingbox._errors`.
fn errors_module(py: Python<'_>) -> PyResult<&Bound<'_, PyModule>> {
    ERRORS.get_or_try_init(py, || py.import("wingbox._errors").map(Bound::unbind)).map(|m| m.bind(py))
}

/// An instance of the exception class `name` of `wingbox._errors`, called with `args` and
/// `kwargs`, as a `PyErr`.
fn raise(py: Python<'_>, name: &str, message: &str, kwargs: Option<&Bound<'_, PyDict>>) -> PyErr {
    match errors_module(py).and_then(|m| m.getattr(name)).and_then(|cls| cls.call((message,), kwargs)) {
        Ok(exc) => PyErr::from_value(exc),
        Err(e) => e,
    }
}

/// The keyword arguments of `wingbox.InputError` for one located error.
fn input_kwargs<'py>(py: Python<'py>, e: &InputError) -> PyResult<Bound<'py, PyDict>> {
    let kw = PyDict::new(py);
    let l = &e.location;
    kw.set_item("file", &l.file)?;
    kw.set_item("sheet", &l.sheet)?;
    kw.set_item("row", l.row)?;
    kw.set_item("col", l.col)?;
    kw.set_item("column", l.col.map(column_letters))?;
    kw.set_item("line", l.line)?;
    kw.set_item("hint", &e.hint)?;
    kw.set_item("location", l.to_string())?;
    kw.set_item("text", e.to_string())?;
    Ok(kw)
}

/// `wingbox.InputError` of one located error.
pub fn input_error(py: Python<'_>, e: &InputError) -> PyErr {
    match input_kwargs(py, e) {
        Ok(kw) => raise(py, "InputError", &e.message, Some(&kw)),
        Err(err) => err,
    }
}

/// `wingbox.InputError` of several errors found together: the first, with all of them in
/// `errors`.
fn input_errors(py: Python<'_>, all: &[InputError]) -> PyErr {
    let Some(first) = all.first() else { return raise(py, "InputError", "invalid input", None) };
    let build = || -> PyResult<PyErr> {
        let each = PyList::empty(py);
        for e in all {
            each.append(input_error(py, e).value(py))?;
        }
        let kw = input_kwargs(py, first)?;
        kw.set_item("errors", each)?;
        kw.set_item("text", all.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("\n"))?;
        Ok(raise(py, "InputError", &first.message, Some(&kw)))
    };
    build().unwrap_or_else(|e| e)
}

/// `wingbox.UnitError` (a `ValueError`): a unit unknown or of the wrong dimension.
pub fn unit_error(py: Python<'_>, message: &str) -> PyErr {
    raise(py, "UnitError", message, None)
}

/// `wingbox.UsageError` (a `ValueError`): an argument wingbox refuses.
pub fn usage_error(py: Python<'_>, message: &str) -> PyErr {
    raise(py, "UsageError", message, None)
}

/// The Python exception of a wingbox error.
pub fn to_py(py: Python<'_>, e: Error) -> PyErr {
    match e {
        Error::Input(e) => input_error(py, &e),
        Error::InputMany(all) => input_errors(py, &all),
        Error::Io { path, source } => match source.raw_os_error() {
            Some(errno) => {
                let text = source.to_string();
                let strerror = text.strip_suffix(&format!(" (os error {errno})")).unwrap_or(&text).to_string();
                PyOSError::new_err((errno, strerror, path))
            }
            None => PyOSError::new_err(format!("{path}: {source}")),
        },
        Error::Usage(m) => usage_error(py, &m),
        Error::Output { .. } => raise(py, "OutputError", &e.to_string(), None),
        other => raise(py, "ModelError", &other.to_string(), None),
    }
}

/// `Result<T, wingbox::Error>` as a `PyResult`.
pub trait IntoPyResult<T> {
    /// Map the error to its Python exception.
    fn py_err(self, py: Python<'_>) -> PyResult<T>;
}

impl<T> IntoPyResult<T> for Result<T, Error> {
    fn py_err(self, py: Python<'_>) -> PyResult<T> {
        self.map_err(|e| to_py(py, e))
    }
}
