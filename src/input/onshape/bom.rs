//! Reader of an OnShape bill of materials exported as CSV or XLSX ([`read_bom`]): one row per
//! part with its name, quantity, material and mass, columns found by header name
//! (case-insensitive; any of them renamed by the user with [`BomColumns`]).
//!
//! # Source of the format
//! OnShape help, "Bill of Materials" (`bill_of_material.htm`): the BOM table's columns are
//! document properties (by default Item, Quantity, Part number, Name, Description, Material,
//! Mass, …), a company may rename them or add custom ones, and the table exports to CSV or
//! XLSX; so nothing but the header names is fixed. The Mass column shows a value and its unit
//! (`0.125 kg`, `125 g`, `0.276 lb`). A structured (indented) BOM numbers its rows `1`, `1.1`,
//! `1.2`: an assembly row stands for its children, so only leaves are counted, each quantity
//! multiplied by its parents'. No real OnShape export is in the repository: the tests build
//! files from these documented columns.
//!
//! Optional position columns (`x`, `y`, `z`, custom properties in the CAD frame, with a unit in
//! the header or [`CadFrame::unit_m`](super::CadFrame)) place a part as a point mass.

use crate::error::{InputError, Location};
use crate::input::table::{Cell, Table, TableRow};
use crate::input::units::{to_si, Dimension};

/// The header names of the columns read, each a list of accepted names (case-insensitive).
#[derive(Debug, Clone, PartialEq)]
pub struct BomColumns {
    /// Part name.
    pub name: Vec<String>,
    /// Quantity.
    pub quantity: Vec<String>,
    /// Material.
    pub material: Vec<String>,
    /// Mass (of one part).
    pub mass: Vec<String>,
    /// Item number (structured BOMs).
    pub item: Vec<String>,
    /// Position x, y, z (optional custom properties, CAD frame).
    pub position: [Vec<String>; 3],
}

impl Default for BomColumns {
    fn default() -> Self {
        let v = |s: &[&str]| s.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        BomColumns {
            name: v(&["name", "part name", "part", "part number", "description"]),
            quantity: v(&["quantity", "qty"]),
            material: v(&["material"]),
            mass: v(&["mass", "weight"]),
            item: v(&["item", "item number"]),
            position: [
                v(&["x", "cg x", "centroid x"]),
                v(&["y", "cg y", "centroid y"]),
                v(&["z", "cg z", "centroid z"]),
            ],
        }
    }
}

impl BomColumns {
    /// Map one column: `field=Header` (field name, quantity, material, mass, item, x, y, z).
    pub fn map(&mut self, spec: &str) -> Result<(), String> {
        let (field, header) =
            spec.split_once('=').ok_or_else(|| format!("expected FIELD=Header (e.g. mass=Weight), found '{spec}'"))?;
        let h = vec![header.trim().to_lowercase()];
        match field.trim().to_ascii_lowercase().as_str() {
            "name" => self.name = h,
            "quantity" | "qty" => self.quantity = h,
            "material" => self.material = h,
            "mass" => self.mass = h,
            "item" => self.item = h,
            "x" => self.position[0] = h,
            "y" => self.position[1] = h,
            "z" => self.position[2] = h,
            other => {
                return Err(format!(
                    "unknown BOM field '{other}': expected name, quantity, material, mass, item, x, y or z"
                ))
            }
        }
        Ok(())
    }
}

/// One part of a BOM, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct BomPart {
    /// Name.
    pub name: String,
    /// How many, with the parents' quantities of a structured BOM multiplied in.
    pub quantity: f64,
    /// Material, if the BOM says.
    pub material: Option<String>,
    /// Mass of one \[kg\].
    pub mass_kg: f64,
    /// Position in CAD coordinates, CAD units (all three given), when the BOM has them.
    pub position_cad: Option<[f64; 3]>,
    /// `file: sheet row n`.
    pub source: String,
}

/// A bill of materials.
#[derive(Debug, Clone, PartialEq)]
pub struct Bom {
    /// The parts (leaves of a structured BOM), in file order.
    pub parts: Vec<BomPart>,
    /// The header names used, for messages.
    pub columns_used: String,
    /// Rows left out as assemblies of a structured BOM.
    pub assemblies: usize,
}

impl Bom {
    /// Σ quantity × mass \[kg\].
    pub fn total_kg(&self) -> f64 {
        self.parts.iter().map(|p| p.quantity * p.mass_kg).sum()
    }
}

/// Read the BOM table `t` (the first sheet of an XLSX, or a CSV), `position_unit_m` the CAD
/// unit for position columns without one.
pub fn read_bom(t: &Table, columns: &BomColumns, position_unit_m: f64) -> Result<Bom, InputError> {
    let find = |names: &[String]| names.iter().find_map(|n| t.find(n));
    let need = |names: &[String], what: &str| {
        find(names).ok_or_else(|| {
            let have: Vec<&str> = t.columns.iter().map(|c| c.raw.as_str()).collect();
            InputError::new(
                Location::sheet(&t.file, &t.sheet).with_row(t.header_row),
                format!(
                    "expected a {what} column (a header named {}), found the headers {}",
                    names.join(" or "),
                    have.join(", ")
                ),
            )
            .with_hint(format!("map it with --bom-column {what}=<your header>"))
        })
    };
    let name = need(&columns.name, "name")?;
    let qty = need(&columns.quantity, "quantity")?;
    let mass = need(&columns.mass, "mass")?;
    let material = find(&columns.material);
    let item = find(&columns.item);
    let pos: Vec<Option<usize>> = columns.position.iter().map(|c| find(c)).collect();
    let items: Vec<Option<String>> =
        t.rows.iter().map(|r| item.and_then(|c| r.cells.get(c)).and_then(Cell::as_text)).collect();
    let mut parts = Vec::new();
    let mut assemblies = 0;
    for (k, row) in t.rows.iter().enumerate() {
        let own = items.get(k).cloned().flatten();
        if own.as_ref().is_some_and(|i| items.iter().flatten().any(|o| o.starts_with(&format!("{i}.")))) {
            assemblies += 1;
            continue;
        }
        let q = quantity(t, row, qty)? * parents_quantity(t, &items, own.as_deref(), qty)?;
        let n = t
            .text(row, name)?
            .ok_or_else(|| InputError::new(t.location(row, name), "expected a part name, found an empty cell"))?;
        parts.push(BomPart {
            name: n.clone(),
            quantity: q,
            material: match material {
                Some(c) => t.text(row, c)?,
                None => None,
            },
            mass_kg: mass_cell(t, row, mass, &n)?,
            position_cad: position(t, row, &pos, position_unit_m)?,
            source: format!("{}: {} row {}", t.file, t.sheet, row.sheet_row),
        });
    }
    let used = |c: Option<usize>| c.and_then(|i| t.columns.get(i)).map(|c| c.raw.clone());
    let columns_used =
        [("name", Some(name)), ("quantity", Some(qty)), ("mass", Some(mass)), ("material", material), ("item", item)]
            .iter()
            .filter_map(|(f, c)| used(*c).map(|h| format!("{f} '{h}'")))
            .collect::<Vec<_>>()
            .join(", ");
    Ok(Bom { parts, columns_used, assemblies })
}

/// A quantity cell: a number ≥ 0 (a count; OnShape writes whole numbers).
fn quantity(t: &Table, row: &TableRow, col: usize) -> Result<f64, InputError> {
    let q = t.required_number(row, col, Dimension::Dimensionless)?;
    if !(q >= 0.0) {
        return Err(InputError::new(t.location(row, col), format!("expected a quantity ≥ 0, found {q}")));
    }
    Ok(q)
}

/// The product of the quantities of the parents (`1.2` → `1`) of a structured BOM's item.
fn parents_quantity(t: &Table, items: &[Option<String>], own: Option<&str>, col: usize) -> Result<f64, InputError> {
    let mut product = 1.0;
    let mut cur = own.map(str::to_string);
    while let Some((parent, _)) = cur.as_deref().and_then(|c| c.rsplit_once('.')) {
        let parent = parent.to_string();
        if let Some(k) = items.iter().position(|i| i.as_deref() == Some(parent.as_str())) {
            if let Some(r) = t.rows.get(k) {
                product *= quantity(t, r, col)?;
            }
        }
        cur = Some(parent);
    }
    Ok(product)
}

/// A mass cell: a number with a unit in the cell (`0.125 kg`) or in the header (`Mass [kg]`).
fn mass_cell(t: &Table, row: &TableRow, col: usize, part: &str) -> Result<f64, InputError> {
    let at = t.location(row, col);
    let header = t.columns.get(col).map(|c| c.raw.clone()).unwrap_or_default();
    let header_unit = t.columns.get(col).and_then(|c| c.unit.clone());
    let (value, unit) = match row.cells.get(col) {
        Some(Cell::Number(v)) => (*v, header_unit.clone()),
        Some(Cell::Text(s)) => {
            let s = s.trim();
            let split = s.find(|ch: char| ch.is_alphabetic()).unwrap_or(s.len());
            let (num, unit) = s.split_at(split);
            let v = crate::input::table::parse_number(num).ok_or_else(|| {
                InputError::new(
                    at.clone(),
                    format!("expected a mass such as '0.125 kg' in '{header}' for part '{part}', found \"{s}\""),
                )
                .with_hint("a part without a material has no mass in OnShape: assign one")
            })?;
            let unit = unit.trim();
            (v, if unit.is_empty() { header_unit.clone() } else { Some(unit.to_string()) })
        }
        other => {
            return Err(InputError::new(
                at,
                format!(
                    "expected a mass in '{header}' for part '{part}', found {}",
                    other.map_or_else(|| "an empty cell".to_string(), Cell::describe)
                ),
            )
            .with_hint("a part without a material has no mass in OnShape: assign one"))
        }
    };
    let Some(unit) = unit else {
        return Err(InputError::new(
            at,
            format!("the mass {value} of part '{part}' has no unit (in the cell or the header '{header}')"),
        )
        .with_hint("OnShape writes '0.125 kg'; or name the unit in the header, 'Mass [kg]'"));
    };
    let kg = to_si(value, Some(&unit), Dimension::Mass)
        .map_err(|m| InputError::new(at.clone(), format!("mass of part '{part}': {m}")))?;
    if !(kg >= 0.0) {
        return Err(InputError::new(at, format!("expected a mass ≥ 0 for part '{part}', found {value} {unit}")));
    }
    Ok(kg)
}

/// The position of a part, when the three position columns are there and filled, in CAD units
/// (a column with a unit in its header is converted to `position_unit_m`).
fn position(
    t: &Table,
    row: &TableRow,
    cols: &[Option<usize>],
    position_unit_m: f64,
) -> Result<Option<[f64; 3]>, InputError> {
    let mut p = [0.0; 3];
    for (k, c) in cols.iter().enumerate() {
        let Some(c) = *c else { return Ok(None) };
        let has_unit = t.columns.get(c).is_some_and(|h| h.unit.is_some());
        let Some(v) = t.number(row, c, Dimension::Length)? else { return Ok(None) };
        if let Some(slot) = p.get_mut(k) {
            *slot = if has_unit { v / position_unit_m } else { v };
        }
    }
    Ok(Some(p))
}
