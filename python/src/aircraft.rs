//! `wingbox.Aircraft`: an input read (its sheets and its checked model), whose `Aircraft`
//! parameters are read and set by catalogue name (`src/model/catalogue.rs`), units checked.
//!
//! Setting a parameter writes its value into the `Aircraft` sheet's cells and rebuilds the model
//! with the reader ([`wingbox::input::model_from_sheets`], through
//! [`wingbox::input::edit::ParameterSheet`], as `wingbox sweep` does): the model is the one a
//! workbook holding the values gives, with the same checks, defaults and located messages.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use pyo3::exceptions::{PyKeyError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyList, PyString, PyTuple};

use wingbox::input::edit::ParameterSheet;
use wingbox::input::table::{edit_distance, Cell};
use wingbox::input::units::{scale, si_factor};
use wingbox::input::SheetSet;
use wingbox::model::catalogue::{self, DefaultValue, FieldValue, Kind, Param, Range, Sweep, CATALOGUE};
use wingbox::Error;

use crate::convert::f64_array;
use crate::errors::{unit_error, IntoPyResult};

/// Where an input is: the path as the user gave it (messages, the workbook's Inputs sheet) and
/// its absolute path (a worker of a sweep finds it there).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Source {
    /// As given.
    pub display: String,
    /// Absolute.
    pub absolute: PathBuf,
}

/// An input's sheets, the aircraft name default and the folder that files named in it are
/// relative to.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The sheets as read.
    pub sheets: SheetSet,
    /// The file stem (the default aircraft name).
    pub stem: String,
    /// The folder of `aero_file` and `airfoil`.
    pub base_dir: PathBuf,
}

impl Source {
    /// The input `path` (relative to the working directory, or absolute).
    pub fn new(path: &Path) -> Result<Source, Error> {
        let absolute =
            std::path::absolute(path).map_err(|source| Error::Io { path: path.display().to_string(), source })?;
        Ok(Source { display: path.display().to_string(), absolute })
    }

    /// Read the sheets: through the path as given when it names the same file here, or no
    /// file at all (so every message is that of `wingbox size` on that path), else through the
    /// absolute path (a workbook keeps its given name in messages).
    pub fn read(&self) -> Result<Loaded, Error> {
        use wingbox::input::{aircraft, sheets};
        let given = Path::new(&self.display);
        let same = match (given.canonicalize(), self.absolute.canonicalize()) {
            (Ok(a), Ok(b)) => a == b,
            // the given path does not reach the file from here: through the absolute one
            (Err(_), Ok(_)) => false,
            // no file at all: the error names the path as given
            (_, Err(_)) => true,
        };
        let path: &Path = if same { given } else { &self.absolute };
        let stem = aircraft::file_stem(path);
        let base_dir = aircraft::base_dir(path);
        let sheets = if same || self.absolute.is_dir() {
            sheets::read_sheets(path)?
        } else {
            let bytes = sheets::read_bounded(&self.absolute)
                .map_err(|source| Error::Io { path: self.absolute.display().to_string(), source })?;
            sheets::read_workbook_bytes(&bytes, &self.display)?
        };
        Ok(Loaded { sheets, stem, base_dir })
    }
}

/// The sheets `sheets` with the parameter values `overrides` written into the `Aircraft` sheet.
pub fn with_overrides(sheets: &SheetSet, overrides: &[(String, Cell)]) -> Result<SheetSet, Error> {
    if overrides.is_empty() {
        return Ok(sheets.clone());
    }
    let keys: Vec<&str> = overrides.iter().map(|(k, _)| k.as_str()).collect();
    let sheet = ParameterSheet::find(sheets, &keys).map_err(Error::Model)?;
    let cells: Vec<(usize, Cell)> = overrides.iter().enumerate().map(|(i, (_, c))| (i, c.clone())).collect();
    let mut out = sheets.clone();
    out.replace_grid(sheet.name(), sheet.with_cells(&cells));
    Ok(out)
}

/// The catalogue entry of `name` (case and spaces as in a sheet), or a `KeyError` with the
/// nearest name.
pub fn param_of(name: &str) -> PyResult<&'static Param> {
    let key = name.trim().to_ascii_lowercase().replace([' ', '-'], "_");
    catalogue::param(&key).ok_or_else(|| {
        let near = CATALOGUE.iter().map(|p| (edit_distance(p.name, &key), p.name)).filter(|(d, _)| *d <= 2).min();
        let hint = near.map(|(_, n)| format!(" (did you mean '{n}'?)")).unwrap_or_default();
        PyKeyError::new_err(format!("unknown Aircraft parameter '{name}'{hint}; wingbox.catalogue() lists them"))
    })
}

/// The factor from `unit` to SI for parameter `p` (1 without a unit); text parameters take none.
fn factor_of(py: Python<'_>, p: &Param, unit: Option<&str>) -> PyResult<f64> {
    match p.kind {
        Kind::Number(d) | Kind::List(d) => {
            si_factor(unit, d).map_err(|e| unit_error(py, &format!("parameter '{}': {e}", p.name)))
        }
        Kind::Text | Kind::Material => match unit {
            Some(u) if !u.trim().is_empty() => {
                Err(unit_error(py, &format!("parameter '{}' is text and takes no unit, found '{u}'", p.name)))
            }
            _ => Ok(1.0),
        },
    }
}

/// `v` [SI] in the unit whose SI factor is `factor` (the inverse of [`scale`], exact for the
/// decimal factors such as mm).
fn unscale(v: f64, factor: f64) -> f64 {
    if factor < 1.0 && factor > 0.0 {
        let inv = 1.0 / factor;
        let whole = inv.round();
        if (inv - whole).abs() <= 1e-9 * whole {
            return v * whole;
        }
    }
    v / factor
}

fn finite(py: Python<'_>, p: &Param, v: f64) -> PyResult<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(crate::errors::usage_error(py, &format!("parameter '{}': {v} is not a finite number", p.name)))
    }
}

/// The cell a Python value of parameter `p` in `unit` writes into the Aircraft sheet: a number
/// in SI, a list as "a; b; c" in SI, a name as text; None clears the cell (the catalogue
/// default applies).
pub fn cell_of(py: Python<'_>, p: &Param, value: &Bound<'_, PyAny>, unit: Option<&str>) -> PyResult<Cell> {
    let factor = factor_of(py, p, unit)?;
    if value.is_none() {
        return Ok(Cell::Empty);
    }
    let number = |v: &Bound<'_, PyAny>| -> PyResult<f64> {
        if v.is_instance_of::<PyBool>() || v.is_instance_of::<PyString>() {
            return Err(PyTypeError::new_err(format!(
                "parameter '{}' takes a number, found {}",
                p.name,
                v.repr().map(|r| r.to_string()).unwrap_or_default()
            )));
        }
        let x: f64 = v.extract().map_err(|_| {
            PyTypeError::new_err(format!("parameter '{}' takes a number, found {}", p.name, type_name(v)))
        })?;
        finite(py, p, x)
    };
    match p.kind {
        Kind::Number(_) => Ok(Cell::Number(scale(number(value)?, factor))),
        Kind::List(_) => {
            let values: Vec<f64> = if value.extract::<f64>().is_ok() && !value.is_instance_of::<PyString>() {
                vec![number(value)?]
            } else {
                let mut out = Vec::new();
                for item in value
                    .try_iter()
                    .map_err(|_| PyTypeError::new_err(format!("parameter '{}' takes a list of numbers", p.name)))?
                {
                    out.push(number(&item?)?);
                }
                out
            };
            if values.is_empty() {
                return Ok(Cell::Empty);
            }
            let text: Vec<String> = values.iter().map(|&v| format!("{}", scale(v, factor))).collect();
            Ok(Cell::Text(text.join("; ")))
        }
        Kind::Text | Kind::Material => {
            let s: String = value.extract().map_err(|_| {
                PyTypeError::new_err(format!("parameter '{}' takes text, found {}", p.name, type_name(value)))
            })?;
            Ok(Cell::Text(s))
        }
    }
}

fn type_name(v: &Bound<'_, PyAny>) -> String {
    v.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "?".into())
}

/// The value of parameter `p` as a Python object (numbers in `unit`, SI without one): the
/// model's field when the catalogue names one, else the sheet's cell, else the default.
fn value_of<'py>(
    py: Python<'py>,
    p: &Param,
    model: &wingbox::Aircraft,
    cell: Option<&Cell>,
    unit: Option<&str>,
) -> PyResult<Bound<'py, PyAny>> {
    let factor = factor_of(py, p, unit)?;
    let number = |v: f64| -> PyResult<Bound<'py, PyAny>> { Ok(unscale(v, factor).into_pyobject(py)?.into_any()) };
    let none = || py.None().into_bound(py);
    if p.name == "method" {
        return Ok(PyString::new(py, model.method.name()).into_any());
    }
    if let Some(get) = p.get {
        return match get(model) {
            FieldValue::Number(v) => number(v),
            FieldValue::Optional(v) => v.map_or_else(|| Ok(none()), number),
            FieldValue::List(v) => Ok(PyList::new(py, v.iter().map(|&x| unscale(x, factor)))?.into_any()),
            FieldValue::Text(s) => Ok(PyString::new(py, &s).into_any()),
            FieldValue::Material(m) => Ok(PyString::new(py, &m.name).into_any()),
        };
    }
    match cell.and_then(Cell::as_text) {
        Some(t) => Ok(PyString::new(py, &t).into_any()),
        None => match p.default {
            DefaultValue::Text(t) => Ok(PyString::new(py, t).into_any()),
            DefaultValue::Value(v) => number(v),
            _ => Ok(none()),
        },
    }
}

/// The catalogue entry of `p` as a dict: name, kind, unit (SI), default, range, meaning,
/// sweep class, whether the envelope reads it.
pub fn describe<'py>(py: Python<'py>, p: &Param) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let (kind, unit) = match p.kind {
        Kind::Number(dim) => ("number", Some(dim.si_symbol())),
        Kind::List(dim) => ("list", Some(dim.si_symbol())),
        Kind::Text => ("text", None),
        Kind::Material => ("material", None),
    };
    d.set_item("name", p.name)?;
    d.set_item("kind", kind)?;
    d.set_item("unit", unit)?;
    let default: Bound<'_, PyAny> = match p.default {
        DefaultValue::Required => PyString::new(py, "required").into_any(),
        DefaultValue::Absent => py.None().into_bound(py),
        DefaultValue::Value(v) => v.into_pyobject(py)?.into_any(),
        DefaultValue::Text(t) => PyString::new(py, t).into_any(),
        DefaultValue::Derived(how) => PyString::new(py, how).into_any(),
    };
    d.set_item("default", default)?;
    let range: Option<String> = match p.range {
        Range::Any => None,
        Range::Positive => Some("> 0".into()),
        Range::Negative => Some("< 0".into()),
        Range::Between(_, _, what) => Some(what.to_string()),
    };
    d.set_item("range", range)?;
    d.set_item("meaning", p.meaning)?;
    let sweep = match p.sweep {
        Sweep::No => None,
        Sweep::Rebuild => Some("rebuild"),
        Sweep::Loads => Some("loads"),
        Sweep::Sizing => Some("sizing"),
    };
    d.set_item("sweep", sweep)?;
    d.set_item("envelope", p.envelope)?;
    Ok(d)
}

/// A column of the stations dict: its key and how a station gives it.
type StationColumn = (&'static str, fn(&wingbox::model::Station) -> f64);

/// An aircraft read from a workbook or a folder of CSV sheets, with its checked model.
///
/// Parameters are read and set by their catalogue name (`wingbox.catalogue()`), in SI or in a
/// unit of the right dimension: ``ac["rib_pitch"]`` (SI), ``ac.get("rib_pitch", "mm")``,
/// ``ac["rib_pitch"] = 0.55``, ``ac.set("rib_pitch", 550, "mm")``, ``ac.update({...})`` (several
/// at once, one rebuild). Setting writes the value into the Aircraft sheet and rebuilds the model
/// with the reader, so an invalid value raises the `wingbox.InputError` that a workbook holding it
/// would give, and the aircraft is left as it was.
#[pyclass(module = "wingbox._wingbox", name = "Aircraft")]
pub struct Aircraft {
    /// Where the input is.
    pub source: Source,
    /// FNV-1a of the input's bytes when read.
    pub fingerprint: u64,
    /// The sheets as read.
    pub loaded: Arc<Loaded>,
    /// The values set, in the order first set (the last value of each parameter).
    pub overrides: Vec<(String, Cell)>,
    /// The sheets with the values set.
    pub sheets: Arc<SheetSet>,
    /// The model of `sheets`.
    pub model: Arc<wingbox::Aircraft>,
}

impl Aircraft {
    /// Read the input `source` and apply `overrides`.
    pub fn open(source: Source, overrides: Vec<(String, Cell)>) -> Result<Aircraft, Error> {
        let loaded = Arc::new(source.read()?);
        let fingerprint = wingbox::input::fingerprint::input_fingerprint(&source.absolute)?;
        let sheets = with_overrides(&loaded.sheets, &overrides)?;
        let model = wingbox::input::model_from_sheets(&sheets, &loaded.stem, &loaded.base_dir)?;
        Ok(Aircraft { source, fingerprint, loaded, overrides, sheets: Arc::new(sheets), model: Arc::new(model) })
    }

    /// Apply `changes` on top of the values already set: one rebuild; on an error nothing
    /// changes.
    fn apply(&mut self, py: Python<'_>, changes: Vec<(String, Cell)>) -> PyResult<()> {
        let mut overrides = self.overrides.clone();
        for (k, c) in changes {
            match overrides.iter_mut().find(|(n, _)| *n == k) {
                Some(e) => e.1 = c,
                None => overrides.push((k, c)),
            }
        }
        let loaded = self.loaded.clone();
        let (sheets, model) = py
            .detach(|| -> Result<_, Error> {
                let sheets = with_overrides(&loaded.sheets, &overrides)?;
                let model = wingbox::input::model_from_sheets(&sheets, &loaded.stem, &loaded.base_dir)?;
                Ok((sheets, model))
            })
            .py_err(py)?;
        self.overrides = overrides;
        self.sheets = Arc::new(sheets);
        self.model = Arc::new(model);
        Ok(())
    }

    /// The current value cell of parameter `p` in the sheets.
    fn sheet_cell(&self, p: &Param) -> Option<Cell> {
        ParameterSheet::find(&self.sheets, &[p.name]).ok().and_then(|s| s.value_cell(0).cloned())
    }

    /// The values set, as Python objects (for pickling and the sweep's payload).
    pub fn overrides_py<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let out = PyList::empty(py);
        for (k, c) in &self.overrides {
            let v: Bound<'_, PyAny> = match c {
                Cell::Number(x) => x.into_pyobject(py)?.into_any(),
                Cell::Text(s) => PyString::new(py, s).into_any(),
                _ => py.None().into_bound(py),
            };
            out.append(PyTuple::new(py, [PyString::new(py, k).into_any(), v])?)?;
        }
        Ok(out)
    }
}

/// The values set, from their Python form (`[(name, float | str | None)]`).
pub fn overrides_from_py(items: &Bound<'_, PyAny>) -> PyResult<Vec<(String, Cell)>> {
    let mut out = Vec::new();
    for item in items.try_iter()? {
        let (k, v): (String, Bound<'_, PyAny>) = item?.extract()?;
        let cell = if v.is_none() {
            Cell::Empty
        } else if let Ok(s) = v.cast::<PyString>() {
            Cell::Text(s.to_string())
        } else {
            Cell::Number(v.extract()?)
        };
        out.push((k, cell));
    }
    Ok(out)
}

#[pymethods]
impl Aircraft {
    /// The aircraft's name.
    #[getter]
    fn name(&self) -> String {
        self.model.name.clone()
    }

    /// The input as given to `wingbox.read`.
    #[getter]
    fn path(&self) -> String {
        self.source.display.clone()
    }

    /// The reader's warnings.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.model.warnings.clone()
    }

    /// The values set since the input was read: ``[(name, value)]``, numbers in SI, None for a
    /// cleared cell.
    #[getter]
    fn changes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        self.overrides_py(py)
    }

    /// The stations of the model (root first), a dict of float64 arrays in SI: ``y``, ``chord``,
    /// ``x_le``, ``cl``, ``cm``, ``x_ac``, ``h_front``, ``h_rear``, ``mass``, ``x_cg``,
    /// ``nonstructural_mass`` and the as-designed ``t_skin_upper``, ``t_skin_lower``,
    /// ``t_web_front``, ``t_web_rear``, ``t_rib`` (NaN where not given).
    #[getter]
    fn stations<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let st = &self.model.stations;
        let d = PyDict::new(py);
        let columns: [StationColumn; 16] = [
            ("y", |s| s.y_m),
            ("chord", |s| s.chord_m),
            ("x_le", |s| s.x_le_m),
            ("cl", |s| s.cl),
            ("cm", |s| s.cm),
            ("x_ac", |s| s.x_ac_frac),
            ("h_front", |s| s.h_front_m),
            ("h_rear", |s| s.h_rear_m),
            ("mass", |s| s.mass_kg_per_m),
            ("x_cg", |s| s.x_cg_frac),
            ("nonstructural_mass", |s| s.nonstructural_kg_per_m),
            ("t_skin_upper", |s| s.design.t_skin_upper_m.unwrap_or(f64::NAN)),
            ("t_skin_lower", |s| s.design.t_skin_lower_m.unwrap_or(f64::NAN)),
            ("t_web_front", |s| s.design.t_web_front_m.unwrap_or(f64::NAN)),
            ("t_web_rear", |s| s.design.t_web_rear_m.unwrap_or(f64::NAN)),
            ("t_rib", |s| s.design.t_rib_m.unwrap_or(f64::NAN)),
        ];
        for (key, f) in columns {
            let v: Vec<f64> = st.iter().map(f).collect();
            d.set_item(key, f64_array(py, &v)?)?;
        }
        Ok(d)
    }

    /// The value of parameter `name`: a float in `unit` (SI when None), a list of floats, a
    /// name, or None when the parameter has no value (an optional speed not given).
    #[pyo3(signature = (name, unit=None))]
    fn get<'py>(&self, py: Python<'py>, name: &str, unit: Option<&str>) -> PyResult<Bound<'py, PyAny>> {
        let p = param_of(name)?;
        value_of(py, p, &self.model, self.sheet_cell(p).as_ref(), unit)
    }

    /// Set parameter `name` to `value` in `unit` (SI when None; None clears it to its default),
    /// rebuilding the model. Raises `wingbox.UnitError` for a unit of the wrong dimension and
    /// `wingbox.InputError` when the reader refuses the value.
    #[pyo3(signature = (name, value, unit=None))]
    fn set(&mut self, py: Python<'_>, name: &str, value: &Bound<'_, PyAny>, unit: Option<&str>) -> PyResult<()> {
        let p = param_of(name)?;
        let cell = cell_of(py, p, value, unit)?;
        self.apply(py, vec![(p.name.to_string(), cell)])
    }

    /// Set several parameters at once, one rebuild: ``{name: value}`` or ``{name: (value,
    /// unit)}``.
    fn update(&mut self, py: Python<'_>, values: &Bound<'_, PyDict>) -> PyResult<()> {
        let mut changes = Vec::new();
        for (k, v) in values.iter() {
            let name: String = k.extract()?;
            let p = param_of(&name)?;
            let (value, unit) = split_unit(&v)?;
            changes.push((p.name.to_string(), cell_of(py, p, &value, unit.as_deref())?));
        }
        self.apply(py, changes)
    }

    /// Every parameter's current value (SI), by catalogue name.
    fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let sheet = {
            let keys: Vec<&str> = CATALOGUE.iter().map(|p| p.name).collect();
            ParameterSheet::find(&self.sheets, &keys).ok()
        };
        for (i, p) in CATALOGUE.iter().enumerate() {
            let cell = sheet.as_ref().and_then(|s| s.value_cell(i));
            d.set_item(p.name, value_of(py, p, &self.model, cell, None)?)?;
        }
        Ok(d)
    }

    /// The catalogue entry of parameter `name` (kind, SI unit, default, range, meaning, sweep
    /// class).
    fn describe<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyDict>> {
        describe(py, param_of(name)?)
    }

    /// A copy (the values set so far included).
    fn copy(&self) -> Aircraft {
        Aircraft {
            source: self.source.clone(),
            fingerprint: self.fingerprint,
            loaded: self.loaded.clone(),
            overrides: self.overrides.clone(),
            sheets: self.sheets.clone(),
            model: self.model.clone(),
        }
    }

    fn __copy__(&self) -> Aircraft {
        self.copy()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Aircraft {
        self.copy()
    }

    fn __getitem__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        self.get(py, name, None)
    }

    fn __setitem__(&mut self, py: Python<'_>, name: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let (value, unit) = split_unit(value)?;
        let p = param_of(name)?;
        let cell = cell_of(py, p, &value, unit.as_deref())?;
        self.apply(py, vec![(p.name.to_string(), cell)])
    }

    fn __contains__(&self, name: &str) -> bool {
        param_of(name).is_ok()
    }

    fn __repr__(&self) -> String {
        let set = if self.overrides.is_empty() {
            String::new()
        } else {
            let names: Vec<&str> = self.overrides.iter().map(|(k, _)| k.as_str()).collect();
            format!(", set: {}", names.join(", "))
        };
        format!(
            "<wingbox.Aircraft '{}' from {}: {} stations{set}>",
            self.model.name,
            self.source.display,
            self.model.stations.len()
        )
    }

    /// Pickled as the input's paths, its fingerprint and the values set: unpickling reads the
    /// file again (it must be at the same path, e.g. on a shared file system) and refuses a
    /// file whose bytes changed.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let restore = py.import("wingbox._wingbox")?.getattr("_restore_aircraft")?;
        let args = (
            self.source.absolute.display().to_string(),
            self.source.display.clone(),
            self.fingerprint,
            self.overrides_py(py)?,
        );
        PyTuple::new(py, [restore, args.into_pyobject(py)?.into_any()])
    }
}

/// A value given as `(value, unit)` (a pair whose second item is text) or alone (a tuple of
/// numbers is a list value).
pub fn split_unit<'py>(v: &Bound<'py, PyAny>) -> PyResult<(Bound<'py, PyAny>, Option<String>)> {
    if let Ok(t) = v.cast::<PyTuple>() {
        if t.len() == 2 && t.get_item(1)?.is_instance_of::<PyString>() {
            let unit: String = t.get_item(1)?.extract()?;
            let value = t.get_item(0)?;
            if value.is_instance_of::<PyString>() {
                return Err(PyValueError::new_err(
                    "a value with a unit is a pair (number, 'unit'), e.g. (550, 'mm'); a name takes no unit",
                ));
            }
            return Ok((value, Some(unit)));
        }
    }
    Ok((v.clone(), None))
}

/// The aircraft of a pickle (see `Aircraft.__reduce__`).
#[pyfunction]
pub fn _restore_aircraft(
    py: Python<'_>,
    absolute: PathBuf,
    display: String,
    fingerprint: u64,
    overrides: &Bound<'_, PyAny>,
) -> PyResult<Aircraft> {
    let overrides = overrides_from_py(overrides)?;
    let source = Source { display, absolute };
    let ac = py.detach(|| Aircraft::open(source, overrides)).py_err(py)?;
    if ac.fingerprint != fingerprint {
        return Err(crate::errors::usage_error(
            py,
            &format!(
                "{}: the file changed since it was read (fingerprint {:016x}, now {:016x})",
                ac.source.display, fingerprint, ac.fingerprint
            ),
        ));
    }
    Ok(ac)
}
