//! The `Aircraft` sheet: a `parameter | value | unit | note` table of named scalar, list and
//! text parameters, each checked against the parameters wingbox knows.

use std::collections::BTreeMap;

use crate::error::{InputError, Location};
use crate::input::table::{edit_distance, normalise_key, parse_number, Cell, Table};
use crate::input::units::{scale, si_factor, Dimension};
use crate::model::catalogue::{self, DefaultValue, Kind, CATALOGUE};

/// What kind of value a parameter takes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ParamKind {
    /// A number of the given dimension.
    Number(Dimension),
    /// A comma- or semicolon-separated list of numbers of the given dimension.
    List(Dimension),
    /// Text (names, options, paths).
    Text,
}

/// A parameter wingbox knows: name, kind, and a one-line meaning for messages and notes.
#[derive(Debug, Clone, Copy)]
pub struct ParamSpec {
    /// Name as written in the sheet (lower case).
    pub name: &'static str,
    /// Kind and dimension.
    pub kind: ParamKind,
    /// Meaning and default (docs/design.md §4).
    pub meaning: &'static str,
}

use Dimension as D;
use ParamKind::{List, Number, Text};

/// The `Aircraft` parameters as the sheet reader knows them: the catalogue
/// ([`crate::model::catalogue::CATALOGUE`]) with materials read as names.
pub fn aircraft_parameters() -> Vec<ParamSpec> {
    CATALOGUE
        .iter()
        .map(|p| ParamSpec {
            name: p.name,
            kind: match p.kind {
                Kind::Number(d) => Number(d),
                Kind::List(d) => List(d),
                Kind::Text | Kind::Material => Text,
            },
            meaning: p.meaning,
        })
        .collect()
}

/// One parameter value as read, with where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamValue {
    /// Location of the value cell.
    pub location: Location,
    /// The value cell.
    pub cell: Cell,
    /// The unit cell text.
    pub unit: Option<String>,
    /// The parameter name as written.
    pub raw_name: String,
}

/// The parsed parameter table: known parameters by name, and warnings for unknown ones.
#[derive(Debug, Clone, Default)]
pub struct Parameters {
    values: BTreeMap<String, ParamValue>,
    /// Unknown parameters (kept and echoed, reported as warnings).
    pub unknown: Vec<(String, Location)>,
    specs: Vec<ParamSpec>,
}

impl Parameters {
    /// Read a `parameter | value | unit | note` table against `specs`.
    /// A misspelt known name is an error with a hint; an unknown name is kept with a warning;
    /// a repeated name is an error.
    pub fn from_table(table: &Table, specs: &[ParamSpec]) -> Result<Parameters, InputError> {
        let pcol = table.require("parameter", "parameter")?;
        let vcol = table.require("value", "value")?;
        let ucol = table.find("unit");
        let mut out = Parameters { specs: specs.to_vec(), ..Default::default() };
        for row in &table.rows {
            let Some(raw_name) = table.text(row, pcol)? else {
                if !row.cells[vcol].is_blank() {
                    return Err(InputError::new(
                        table.location(row, pcol),
                        "expected a parameter name, found an empty cell",
                    ));
                }
                continue;
            };
            let key = normalise_key(&raw_name).replace(' ', "_");
            let location = table.location(row, vcol).with_row_label(&key);
            if let c @ Cell::FormulaWithoutValue(_) = &row.cells[vcol] {
                return Err(InputError::new(
                    location,
                    format!("the value of parameter '{raw_name}' is {}", c.describe()),
                )
                .with_hint(crate::input::table::FORMULA_HINT));
            }
            let unit = match ucol {
                Some(u) => table.text(row, u)?,
                None => None,
            };
            if !specs.iter().any(|s| s.name == key) {
                if let Some(near) = specs.iter().find(|s| edit_distance(s.name, &key) <= 2) {
                    return Err(InputError::new(table.location(row, pcol), format!("unknown parameter '{raw_name}'"))
                        .with_hint(format!("did you mean '{}'?", near.name)));
                }
                out.unknown.push((raw_name.clone(), table.location(row, pcol)));
                continue;
            }
            if let Some(prev) = out.values.get(&key) {
                return Err(InputError::new(
                    table.location(row, pcol),
                    format!("parameter '{raw_name}' given twice (first at {})", prev.location),
                ));
            }
            out.values.insert(key, ParamValue { location, cell: row.cells[vcol].clone(), unit, raw_name });
        }
        Ok(out)
    }

    fn spec(&self, name: &str) -> Option<&ParamSpec> {
        self.specs.iter().find(|s| s.name == name)
    }

    /// Location of the parameter's value cell.
    pub fn location(&self, name: &str) -> Option<&Location> {
        self.values.get(name).map(|v| &v.location)
    }

    /// A numeric parameter in SI, `None` when absent or blank.
    pub fn number(&self, name: &str) -> Result<Option<f64>, InputError> {
        let Some(v) = self.values.get(name) else { return Ok(None) };
        let dim = match self.spec(name).map(|s| s.kind) {
            Some(Number(d)) => d,
            _ => D::Dimensionless,
        };
        let factor = si_factor(v.unit.as_deref(), dim)
            .map_err(|m| InputError::new(v.location.clone(), format!("parameter '{}': {m}", v.raw_name)))?;
        let label = format!("parameter '{}'", v.raw_name);
        let raw = crate::input::table::read_number(&v.cell, v.location.clone(), &label)?;
        Ok(raw.map(|x| scale(x, factor)))
    }

    /// A required numeric parameter in SI.
    pub fn required_number(&self, name: &str, sheet_loc: &Location) -> Result<f64, InputError> {
        match self.number(name)? {
            Some(v) => Ok(v),
            None => Err(InputError::new(
                self.location(name).cloned().unwrap_or_else(|| sheet_loc.clone()),
                format!("missing required parameter '{name}' ({})", self.spec(name).map(|s| s.meaning).unwrap_or("")),
            )),
        }
    }

    /// Location of the parameter's value cell, or of the sheet when it is not given.
    pub fn location_or(&self, name: &str, sheet_loc: &Location) -> Location {
        self.location(name).cloned().unwrap_or_else(|| sheet_loc.clone())
    }

    /// The error for a value outside the catalogue range of `name`.
    fn range_error(&self, name: &str, v: f64, what: &str, sheet_loc: &Location) -> InputError {
        InputError::new(self.location_or(name, sheet_loc), format!("parameter '{name}' must be {what}, found {v}"))
    }

    /// A catalogue number in SI checked against its range; absent or blank gives its default
    /// value, `None` when it has none, and an error when it is required.
    pub fn checked(&self, name: &str, sheet_loc: &Location) -> Result<Option<f64>, InputError> {
        let Some(entry) = catalogue::param(name) else {
            return Err(InputError::new(sheet_loc.clone(), format!("parameter '{name}' is not in the catalogue")));
        };
        let v = match (self.number(name)?, entry.default) {
            (Some(v), _) => v,
            (None, DefaultValue::Value(d)) => return Ok(Some(d)),
            (None, DefaultValue::Required) => return self.required_number(name, sheet_loc).map(Some),
            (None, _) => return Ok(None),
        };
        match entry.range.refusal(v) {
            Some(what) => Err(self.range_error(name, v, what, sheet_loc)),
            None => Ok(Some(v)),
        }
    }

    /// A catalogue number that has a value: given, its default, or an error when required.
    pub fn value(&self, name: &str, sheet_loc: &Location) -> Result<f64, InputError> {
        self.checked(name, sheet_loc)?.ok_or_else(|| {
            InputError::new(sheet_loc.clone(), format!("parameter '{name}' has no default in the catalogue"))
        })
    }

    /// A catalogue list in SI, each value checked against its range (`None` when absent).
    pub fn checked_list(&self, name: &str, sheet_loc: &Location) -> Result<Option<Vec<f64>>, InputError> {
        let range = catalogue::param(name).map_or(catalogue::Range::Any, |e| e.range);
        let list = match (self.list(name)?, catalogue::param(name).map(|e| e.default)) {
            (None, Some(DefaultValue::Value(d))) => return Ok(Some(vec![d])),
            (list, _) => list,
        };
        for &v in list.iter().flatten() {
            if let Some(what) = range.refusal(v) {
                return Err(self.range_error(name, v, what, sheet_loc));
            }
        }
        Ok(list)
    }

    /// A text parameter, `None` when absent or blank.
    pub fn text(&self, name: &str) -> Option<String> {
        self.values.get(name).and_then(|v| v.cell.as_text())
    }

    /// A list parameter in SI (`0, 6000` or a single number), `None` when absent.
    pub fn list(&self, name: &str) -> Result<Option<Vec<f64>>, InputError> {
        let Some(v) = self.values.get(name) else { return Ok(None) };
        let dim = match self.spec(name).map(|s| s.kind) {
            Some(List(d)) => d,
            _ => D::Dimensionless,
        };
        let factor = si_factor(v.unit.as_deref(), dim)
            .map_err(|m| InputError::new(v.location.clone(), format!("parameter '{}': {m}", v.raw_name)))?;
        let values = match &v.cell {
            Cell::Empty => return Ok(None),
            Cell::Number(x) => vec![*x],
            Cell::Text(s) => {
                let mut out = Vec::new();
                for part in s.split([',', ';']).map(str::trim).filter(|p| !p.is_empty()) {
                    match parse_number(part) {
                        Some(x) => out.push(x),
                        None => {
                            return Err(InputError::new(
                                v.location.clone(),
                                format!(
                                    "expected a list of numbers in parameter '{}' (e.g. \"0, 6000\"), found \"{part}\"",
                                    v.raw_name
                                ),
                            ))
                        }
                    }
                }
                out
            }
            other => {
                return Err(InputError::new(
                    v.location.clone(),
                    format!("expected a list of numbers in parameter '{}', found {}", v.raw_name, other.describe()),
                ))
            }
        };
        Ok(Some(values.into_iter().map(|x| scale(x, factor)).collect()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(rows: &[[&str; 3]]) -> Table {
        let mut grid =
            vec![vec![Cell::Text("parameter".into()), Cell::Text("value".into()), Cell::Text("unit".into())]];
        for r in rows {
            grid.push(r.iter().map(|s| if s.is_empty() { Cell::Empty } else { Cell::Text((*s).into()) }).collect());
        }
        Table::from_grid("a.xlsx", "Aircraft", grid, 1, 0).unwrap()
    }

    #[test]
    fn numbers_lists_and_text_convert_to_si() {
        let t = table(&[["mtow", "318754.8", "lb"], ["altitudes", "0, 20000", "ft"], ["Name", "Baruna-1", ""]]);
        let p = Parameters::from_table(&t, &aircraft_parameters()).unwrap();
        assert!((p.number("mtow").unwrap().unwrap() - 318754.8 * 0.45359237).abs() < 1e-9);
        assert_eq!(p.list("altitudes").unwrap().unwrap(), vec![0.0, 6096.0]);
        assert_eq!(p.text("name").as_deref(), Some("Baruna-1"));
        assert_eq!(p.number("mzfw").unwrap(), None);
    }

    #[test]
    fn misspelt_and_wrong_units_are_errors() {
        let t = table(&[["mtwo", "1000", "kg"]]);
        let e = Parameters::from_table(&t, &aircraft_parameters()).unwrap_err();
        assert_eq!(e.to_string(), "a.xlsx: Aircraft!A2 (parameter): unknown parameter 'mtwo' (did you mean 'mtow'?)");
        let t = table(&[["span", "40", "kg"]]);
        let p = Parameters::from_table(&t, &aircraft_parameters()).unwrap();
        let e = p.number("span").unwrap_err();
        assert!(e.to_string().starts_with("a.xlsx: Aircraft!B2 (span): parameter 'span': unit 'kg' is a mass"), "{e}");
        let t = table(&[["span", "40", ""], ["span", "41", ""]]);
        assert!(Parameters::from_table(&t, &aircraft_parameters()).unwrap_err().to_string().contains("given twice"));
    }

    #[test]
    fn unknown_parameters_are_kept_as_warnings() {
        let t = table(&[["designer", "me", ""]]);
        let p = Parameters::from_table(&t, &aircraft_parameters()).unwrap();
        assert_eq!(p.unknown.len(), 1);
    }
}
