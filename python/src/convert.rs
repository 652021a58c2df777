//! Rust values as Python objects: slices of numbers as NumPy arrays (through
//! `numpy.frombuffer`, so the crate needs no NumPy headers and stays abi3), and the typed JSON
//! document of a run (docs/json.md) as dicts, lists and arrays.

use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyByteArray, PyDict, PyList};
use serde_json::Value;

static FROMBUFFER: PyOnceLock<Py<PyAny>> = PyOnceLock::new();

fn frombuffer(py: Python<'_>) -> PyResult<&Bound<'_, PyAny>> {
    FROMBUFFER.get_or_try_init(py, || py.import("numpy")?.getattr("frombuffer").map(Bound::unbind)).map(|f| f.bind(py))
}

/// A NumPy array of dtype `dtype` over the little-endian `bytes` (a writable array: it owns a
/// `bytearray`).
fn array<'py>(py: Python<'py>, bytes: &[u8], dtype: &str) -> PyResult<Bound<'py, PyAny>> {
    frombuffer(py)?.call1((PyByteArray::new(py, bytes), dtype))
}

/// A float64 array of `values`, bit for bit.
pub fn f64_array<'py>(py: Python<'py>, values: &[f64]) -> PyResult<Bound<'py, PyAny>> {
    let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
    array(py, &bytes, "<f8")
}

/// An int64 array of `values`.
pub fn i64_array<'py>(py: Python<'py>, values: &[i64]) -> PyResult<Bound<'py, PyAny>> {
    let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
    array(py, &bytes, "<i8")
}

/// A bool array of `values`.
pub fn bool_array<'py>(py: Python<'py>, values: &[bool]) -> PyResult<Bound<'py, PyAny>> {
    let bytes: Vec<u8> = values.iter().map(|&v| u8::from(v)).collect();
    array(py, &bytes, "?")
}

/// Keys whose arrays hold names or case ids (null where none), never numbers.
fn text_key(key: &str) -> bool {
    key.ends_with("case") || key.ends_with("criterion") || key == "warnings" || key == "cases"
}

/// A JSON value of the document as Python: objects as dicts (in document order), numbers as
/// int or float, and arrays as lists — except an array of numbers (null where not finite),
/// which is a float64 array (NaN for null; int64 when every element is an integer), unless its
/// key holds names or case ids (`…case`, `…criterion`).
pub fn json_to_py<'py>(py: Python<'py>, v: &Value, key: &str) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_u64(), n.as_f64()) {
            (Some(i), _, _) if !n.is_f64() => i.into_pyobject(py)?.into_any(),
            (_, Some(u), _) if !n.is_f64() => u.into_pyobject(py)?.into_any(),
            (_, _, f) => f.unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(items) => {
            let numeric = !items.is_empty() && items.iter().all(|x| x.is_number() || x.is_null());
            if numeric && !text_key(key) {
                if items.iter().all(|x| x.is_i64() && !x.is_f64()) {
                    let v: Vec<i64> = items.iter().filter_map(Value::as_i64).collect();
                    i64_array(py, &v)?
                } else {
                    let v: Vec<f64> = items.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect();
                    f64_array(py, &v)?
                }
            } else {
                let list = PyList::empty(py);
                for item in items {
                    list.append(json_to_py(py, item, key)?)?;
                }
                list.into_any()
            }
        }
        Value::Object(map) => {
            let d = PyDict::new(py);
            for (k, item) in map {
                d.set_item(k, json_to_py(py, item, k)?)?;
            }
            d.into_any()
        }
    })
}
