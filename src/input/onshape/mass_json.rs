//! Reader of the mass properties OnShape's REST API returns for a Part Studio or an assembly
//! (`GET …/massproperties`), saved as JSON ([`read_mass_json`]).
//!
//! # Source of the format
//! OnShape API reference, `PartStudios/getMassProperties` (`BTMassPropertiesBulkInfo`): a
//! `bodies` object keyed by part id (and `-all-` for the whole when the parts are massed as a
//! group), each with `mass` \[kg\] (value, min, max), `volume` \[m³\], `periphery` \[m²\],
//! `centroid` \[m\] (x, y, z, then the min and max triples), `inertia` \[kg m²\] (the 3×3
//! tensor about the centroid, row-major, then its min and max tensors), `principalInertia`,
//! `principalAxes`, `hasMass` and `massMissingCount`. Everything is SI, in the Part Studio's
//! frame. A body may carry a `name` (saved dumps often add it); otherwise the key names it.
//! No real OnShape response is in the repository: the tests build one from this schema.

use serde_json::Value;

use crate::error::InputError;
use crate::input::text::file_error;

/// One body of a mass-properties response, SI, in the CAD frame.
#[derive(Debug, Clone, PartialEq)]
pub struct JsonBody {
    /// The key under `bodies` (a part id).
    pub id: String,
    /// `name`, when the dump has one.
    pub name: Option<String>,
    /// `mass[0]` \[kg\].
    pub mass_kg: f64,
    /// `centroid[0..3]` \[m\].
    pub centroid_m: [f64; 3],
    /// `inertia[0..9]` as a tensor \[kg m²\].
    pub inertia: [[f64; 3]; 3],
    /// `volume[0]` \[m³\], when given.
    pub volume_m3: Option<f64>,
}

/// A mass-properties response.
#[derive(Debug, Clone, PartialEq)]
pub struct MassJson {
    /// The bodies (the `-all-` total left out), in file order.
    pub bodies: Vec<JsonBody>,
    /// The `-all-` body's mass, when the response has one \[kg\].
    pub all_mass_kg: Option<f64>,
}

/// Read a mass-properties JSON (module doc). A body whose `hasMass` is false, or without a
/// mass, centroid or inertia, is an error naming it.
pub fn read_mass_json(bytes: &[u8], file: &str) -> Result<MassJson, InputError> {
    let v: Value = serde_json::from_slice(bytes).map_err(|e| {
        crate::input::text::line_error(file, e.line().max(1), format!("expected JSON (OnShape mass properties): {e}"))
    })?;
    let bodies = v.get("bodies").and_then(Value::as_object).ok_or_else(|| {
        file_error(file, "expected an OnShape mass-properties response: an object with 'bodies' { part id: { mass, centroid, inertia, … } }")
    })?;
    let mut out = MassJson { bodies: Vec::new(), all_mass_kg: None };
    for (id, b) in bodies {
        let at = |what: &str| format!("body '{id}': {what}");
        if b.get("hasMass").and_then(Value::as_bool) == Some(false) {
            return Err(file_error(file, at("has no mass (hasMass false: no material assigned in OnShape)")));
        }
        let numbers = |key: &str, n: usize| -> Result<Vec<f64>, InputError> {
            let arr = b
                .get(key)
                .and_then(Value::as_array)
                .ok_or_else(|| file_error(file, at(&format!("expected an array '{key}'"))))?;
            let v: Vec<f64> = arr
                .iter()
                .take(n)
                .map(|x| x.as_f64().filter(|x| x.is_finite()))
                .collect::<Option<_>>()
                .ok_or_else(|| file_error(file, at(&format!("expected numbers in '{key}'"))))?;
            if v.len() < n {
                return Err(file_error(
                    file,
                    at(&format!("expected at least {n} numbers in '{key}', found {}", v.len())),
                ));
            }
            Ok(v)
        };
        let mass = numbers("mass", 1)?.first().copied().unwrap_or(f64::NAN);
        if !(mass >= 0.0) {
            return Err(file_error(file, at(&format!("expected a mass ≥ 0, found {mass}"))));
        }
        if id == "-all-" {
            out.all_mass_kg = Some(mass);
            continue;
        }
        let c = numbers("centroid", 3)?;
        let i = numbers("inertia", 9)?;
        let g = |k: usize| i.get(k).copied().unwrap_or(0.0);
        out.bodies.push(JsonBody {
            id: id.clone(),
            name: b.get("name").and_then(Value::as_str).map(str::to_string),
            mass_kg: mass,
            centroid_m: [
                c.first().copied().unwrap_or(0.0),
                c.get(1).copied().unwrap_or(0.0),
                c.get(2).copied().unwrap_or(0.0),
            ],
            inertia: [[g(0), g(1), g(2)], [g(3), g(4), g(5)], [g(6), g(7), g(8)]],
            volume_m3: b.get("volume").and_then(Value::as_array).and_then(|a| a.first()).and_then(Value::as_f64),
        });
    }
    if out.bodies.is_empty() {
        return Err(file_error(
            file,
            "the mass-properties response has no body (only '-all-' or nothing under 'bodies')",
        ));
    }
    Ok(out)
}
