//! Reader of OpenVSP Mass Properties reports (`*_MassProps.txt`): the totals and, per
//! component, mass, centre of gravity, inertia and volume ([`read_mass_props`]); and OpenVSP
//! Comp Geom reports (`*_CompGeom.txt`, `*_CompGeom.csv`), recognised and summarised
//! ([`read_comp_geom`]): areas and volumes, no loads and no masses.
//!
//! # Source of the format
//! `Results::WriteMassProp` (OpenVSP 3.50.5 `src/geom_core/ResultsMgr.cpp`): `...Mass
//! Properties...`, `N Num Comps`, `N Total Num Meshes`, `N Total Num Tris`, a blank line,
//! `%.15e Total Mass`, `x y z Center of Gravity`, `Ixx Iyy Izz`, `Ixy Ixz Iyz`, `V Volume`, a
//! blank line, then the tab-separated header `Name Mass cgX cgY cgZ Ixx Iyy Izz Ixy Ixz Iyz
//! Volume` and one row per component mesh (`%s` then 11 × `%.15e`), the header again and the
//! `Totals` row; then the `...Filling Mass Properties...` slices (cumulative, not read). The
//! values are per mesh (`TMeshUtil.cpp` `ComputeMassProps`) summed over every mesh of the
//! component, so a mirrored component appears once per copy with the same numbers (both halves,
//! its CG on the plane of symmetry). OpenVSP has no units: masses are density × volume in the
//! user's units.
//! `Results::WriteCompGeomTxtFile` / `WriteCompGeomCsvFile`: `...Comp Geom...` and a
//! `Theo_Area Wet_Area Theo_Vol Wet_Vol Name` table (txt), or `Name, Theo_Area, Wet_Area,
//! Theo_Vol, Wet_Vol` rows and `Totals` (csv).

use super::vsp3::Vsp3Model;
use crate::error::InputError;
use crate::input::mass_items::MassItem;
use crate::input::text::{decode, file_error, is_blank, line_error, numbered_lines, Fields};

/// One component row of a Mass Properties report, in file units.
#[derive(Debug, Clone, PartialEq)]
pub struct MassComponent {
    /// `Name`.
    pub name: String,
    /// `Mass`.
    pub mass: f64,
    /// `cgX, cgY, cgZ`.
    pub cg: [f64; 3],
    /// `Ixx, Iyy, Izz, Ixy, Ixz, Iyz` about the component's CG.
    pub inertia: [f64; 6],
    /// `Volume`.
    pub volume: f64,
    /// How many rows of the report were this component (its mirrored copies repeat it).
    pub copies: usize,
    /// 1-based line of its first row.
    pub line: usize,
}

/// A Mass Properties report.
#[derive(Debug, Clone, PartialEq)]
pub struct MassProps {
    /// The file, as named by the caller.
    pub file: String,
    /// The components, once each, in file order.
    pub components: Vec<MassComponent>,
    /// The `Totals` row.
    pub totals: MassComponent,
    /// `Num Comps` of the preamble (rows of the table, copies counted).
    pub num_comps: usize,
}

impl MassProps {
    /// Σ mass over the components, each once (a mirrored component's rows repeat the mass of
    /// all its copies): what the `Totals` row holds.
    pub fn component_mass_sum(&self) -> f64 {
        self.components.iter().fold(0.0, |a, c| a + c.mass)
    }
}

const COLUMNS: [&str; 12] = ["Name", "Mass", "cgX", "cgY", "cgZ", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz", "Volume"];

/// Read a Mass Properties report (see the module doc).
pub fn read_mass_props(bytes: &[u8], file: &str) -> Result<MassProps, InputError> {
    let text = decode(bytes);
    let lines = numbered_lines(&text);
    let first = lines.iter().find(|(_, l)| !is_blank(l));
    if first.is_none_or(|(_, l)| l.trim() != "...Mass Properties...") {
        return Err(file_error(
            file,
            "expected an OpenVSP Mass Properties report (a first line '...Mass Properties...')",
        ));
    }
    let mut num_comps = None;
    let mut rows: Vec<MassComponent> = Vec::new();
    let mut totals = None;
    let mut in_table = false;
    for &(n, line) in &lines {
        let t = line.trim();
        if t.starts_with("...Filling Mass Properties") {
            break;
        }
        if let Some(count) = t.strip_suffix("Num Comps") {
            num_comps = Some(count.trim().parse::<usize>().map_err(|_| {
                line_error(file, n, format!("expected a whole number before 'Num Comps', found '{}'", count.trim()))
            })?);
            continue;
        }
        if t.split('\t').map(str::trim).eq(COLUMNS.iter().copied()) {
            in_table = true;
            continue;
        }
        if in_table && !t.is_empty() {
            let c = component_row(file, n, line)?;
            if c.name == "Totals" {
                totals = Some(c);
            } else {
                rows.push(c);
            }
        }
    }
    let totals = totals.ok_or_else(|| {
        file_error(
            file,
            "no 'Totals' row: expected the tab-separated 'Name Mass cgX …' table and its Totals row (file cut short?)",
        )
    })?;
    let num_comps = num_comps.ok_or_else(|| file_error(file, "no 'Num Comps' line in the preamble"))?;
    if rows.len() != num_comps {
        return Err(file_error(
            file,
            format!("the preamble says {num_comps} component(s), the table lists {}", rows.len()),
        ));
    }
    Ok(MassProps { file: file.to_string(), components: merge_copies(rows), totals, num_comps })
}

/// One tab-separated row `Name Mass cgX …` (a name may hold spaces: fields split on tabs).
fn component_row(file: &str, n: usize, line: &str) -> Result<MassComponent, InputError> {
    let fields: Vec<&str> = line.trim_end_matches(['\r', '\n']).split('\t').collect();
    let f = Fields { file, line: n, fields: fields.clone() };
    f.expect_len(
        COLUMNS.len(),
        "a Mass Properties row 'Name Mass cgX cgY cgZ Ixx Iyy Izz Ixy Ixz Iyz Volume' (tab-separated)",
    )?;
    let mut v = [0.0; 11];
    for (k, slot) in v.iter_mut().enumerate() {
        *slot = f.number(k + 1, COLUMNS.get(k + 1).copied().unwrap_or("value"))?;
    }
    Ok(MassComponent {
        name: fields.first().map(|s| s.trim().to_string()).unwrap_or_default(),
        mass: v[0],
        cg: [v[1], v[2], v[3]],
        inertia: [v[4], v[5], v[6], v[7], v[8], v[9]],
        volume: v[10],
        copies: 1,
        line: n,
    })
}

/// Rows of one name with the same numbers (to 1e-9) are one component listed once per copy.
fn merge_copies(rows: Vec<MassComponent>) -> Vec<MassComponent> {
    let mut out: Vec<MassComponent> = Vec::new();
    for r in rows {
        let same = |c: &MassComponent| {
            c.name == r.name
                && (c.mass - r.mass).abs() <= 1e-9 * c.mass.abs().max(1e-300)
                && c.cg.iter().zip(&r.cg).all(|(a, b)| (a - b).abs() <= 1e-9 * (1.0 + a.abs()))
        };
        match out.iter_mut().find(|c| same(c)) {
            Some(c) => c.copies += 1,
            None => out.push(r),
        }
    }
    out
}

/// A Comp Geom report: the components and their areas and volumes.
#[derive(Debug, Clone, PartialEq)]
pub struct CompGeom {
    /// `(name, theoretical area, wetted area, theoretical volume, wetted volume)` per component,
    /// the `Totals` row left out.
    pub components: Vec<(String, [f64; 4])>,
    /// The `Totals` row.
    pub totals: Option<[f64; 4]>,
}

/// Read a Comp Geom report, `.txt` or `.csv` (module doc): a geometry report, read to be named
/// and summarised, since it holds no spanwise loads and no masses.
pub fn read_comp_geom(bytes: &[u8], file: &str) -> Result<CompGeom, InputError> {
    let text = decode(bytes);
    let mut out = CompGeom { components: Vec::new(), totals: None };
    let mut table: Option<bool> = None; // Some(csv?)
    for (n, line) in numbered_lines(&text) {
        let t = line.trim();
        if t.starts_with("Name, Theo_Area") {
            table = Some(true);
            continue;
        }
        if t.starts_with("Theo_Area") && t.ends_with("Name") {
            table = Some(false);
            continue;
        }
        if t.is_empty() || t.starts_with("---") {
            if t.is_empty() {
                table = table.filter(|csv| !*csv);
            }
            continue;
        }
        let Some(csv) = table else { continue };
        if !csv && t.starts_with("Tag_") {
            table = None;
            continue;
        }
        let (name, values): (String, Vec<&str>) = if csv {
            let f: Vec<&str> = t.split(',').map(str::trim).collect();
            (f.first().map(|s| s.to_string()).unwrap_or_default(), f.get(1..).unwrap_or(&[]).to_vec())
        } else {
            let f: Vec<&str> = t.split_whitespace().collect();
            (f.get(4..).map(|s| s.join(" ")).unwrap_or_default(), f.get(..4).unwrap_or(&[]).to_vec())
        };
        let fields = Fields { file, line: n, fields: values };
        fields.expect_len(4, "a Comp Geom row of 4 numbers (Theo_Area, Wet_Area, Theo_Vol, Wet_Vol) and a name")?;
        let mut v = [0.0; 4];
        for (k, slot) in v.iter_mut().enumerate() {
            *slot = fields.number(k, ["Theo_Area", "Wet_Area", "Theo_Vol", "Wet_Vol"].get(k).copied().unwrap_or(""))?;
        }
        if name == "Totals" {
            out.totals = Some(v);
        } else {
            out.components.push((name, v));
        }
    }
    if out.components.is_empty() {
        return Err(file_error(
            file,
            "no Comp Geom table found (expected 'Theo_Area Wet_Area Theo_Vol Wet_Vol Name' or 'Name, Theo_Area, …')",
        ));
    }
    Ok(out)
}

/// The components of `mp` as mass items, SI (`length_unit_m`, `mass_unit_kg`: the model's units).
/// The wing structure is the component named `wing_name` (by default `Wing`, `WingGeom` or
/// `Main Wing`); it holds both halves when it is listed once per mirrored copy or its CG is on
/// the centreline. With the `.vsp3` `model`, a mirrored component off the centreline (a pair
/// of nacelles) is known by name, and its half placed at the component's `Y_Location`.
pub fn mass_props_items(
    mp: &MassProps,
    length_unit_m: f64,
    mass_unit_kg: f64,
    wing_name: Option<&str>,
    model: Option<&Vsp3Model>,
) -> Vec<MassItem> {
    let is_wing = |n: &str| match wing_name {
        Some(w) => n.trim().eq_ignore_ascii_case(w.trim()),
        None => ["wing", "winggeom", "main wing"].contains(&n.trim().to_lowercase().as_str()),
    };
    mp.components
        .iter()
        .map(|c| {
            let cg = c.cg.map(|v| v * length_unit_m);
            let on_centreline = cg[1].abs() <= 1e-9 * (1.0 + cg[0].abs() + cg[2].abs());
            let geom = model.and_then(|m| m.geoms.iter().find(|g| g.name == c.name));
            let mirror_y_m = geom
                .filter(|g| g.mirrored_in_y())
                .map(|g| g.xform("Y_Location", 0.0).abs() * length_unit_m)
                .filter(|y| *y > 0.0);
            MassItem {
                name: c.name.clone(),
                mass_kg: c.mass * mass_unit_kg,
                cg_m: Some(cg),
                inertia_kgm2: Some(c.inertia.map(|i| i * mass_unit_kg * length_unit_m * length_unit_m)),
                wing_structure: is_wing(&c.name),
                both_halves: c.copies >= 2 || on_centreline,
                mirror_y_m,
                source: format!("{}:{}", mp.file, c.line),
            }
        })
        .collect()
}
