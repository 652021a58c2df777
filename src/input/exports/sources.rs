//! Each kind of export read into what the sheets are made of: a planform ([`Planform`], from a
//! `.vsp3` or DegenGeom), a span loading (an aero file, through `input::aero`), or mass items
//! (a Mass Properties report, an OnShape BOM or JSON), each with a sentence saying what was read
//! and how it was checked.

use super::detect::Kind;
use super::ExportOptions;
use crate::error::InputError;
use crate::input::aero::surfaces::{choose_main_wing, planform_area, vertical_reason, Candidate};
use crate::input::aero::{FileFormat, SurfaceSelector};
use crate::input::degengeom::{read_degengeom, DegenGeom};
use crate::input::mass_items::{MassItem, SpanShape};
use crate::input::onshape::{bom_items, json_items, read_bom, read_mass_json};
use crate::input::openvsp::{mass_props_items, read_mass_props, read_vsp3, wing_planform, Vsp3Model};
use crate::input::sheets::{parse_csv_bytes, read_workbook_bytes};
use crate::input::table::Table;
use crate::input::text::file_error;

/// One planform station, SI, aircraft axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PlanStation {
    pub y_m: f64,
    pub chord_m: f64,
    pub x_le_m: f64,
    pub t_c: f64,
    pub twist_deg: Option<f64>,
}

/// A wing planform from a model file.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Planform {
    /// Root first, y strictly increasing.
    pub stations: Vec<PlanStation>,
    /// The model holds both halves.
    pub mirrored: bool,
    /// The component's name (the wing of a Mass Properties report is known by it).
    pub wing_name: String,
    /// What was read, for the report.
    pub text: String,
    /// The `.vsp3` model, when the planform came from one (to place mirrored masses).
    pub model: Option<Vsp3Model>,
}

impl Planform {
    /// Half-wing area ∫ c dy by the trapezoid \[m²\].
    pub fn half_area_m2(&self) -> f64 {
        self.stations
            .windows(2)
            .map(|w| match w {
                [a, b] => 0.5 * (a.chord_m + b.chord_m) * (b.y_m - a.y_m),
                _ => 0.0,
            })
            .sum()
    }
    /// The last station's y \[m\].
    pub fn tip_m(&self) -> f64 {
        self.stations.last().map_or(0.0, |s| s.y_m)
    }
}

/// The planform of a `.vsp3` or DegenGeom file.
pub(crate) fn planform(kind: Kind, bytes: &[u8], file: &str, opts: &ExportOptions) -> Result<Planform, InputError> {
    let unit = opts.aero.length_unit_m;
    match kind {
        Kind::Text(FileFormat::Vsp3Model) => {
            let model = read_vsp3(bytes, file)?;
            let p = wing_planform(&model, &opts.aero.surface, unit, opts.refine)?;
            Ok(Planform {
                stations: p
                    .stations
                    .iter()
                    .map(|s| PlanStation {
                        y_m: s.y_m,
                        chord_m: s.chord_m,
                        x_le_m: s.x_le_m,
                        t_c: s.t_c,
                        twist_deg: Some(s.twist_deg),
                    })
                    .collect(),
                mirrored: p.mirrored,
                wing_name: p.name.clone(),
                text: p.description.clone(),
                model: Some(model),
            })
        }
        Kind::Text(FileFormat::DegenGeom) => {
            degengeom_planform(&read_degengeom(bytes, file)?, file, &opts.aero.surface, unit)
        }
        other => Err(file_error(file, format!("expected a planform (.vsp3 or DegenGeom), found {}", other.name()))),
    }
}

/// The lifting surface `selector` names in a DegenGeom file: a surface and its symmetric copy
/// (same name) are one candidate of the main-wing rule; the half at y > 0 is taken.
fn degengeom_planform(
    d: &DegenGeom,
    file: &str,
    selector: &SurfaceSelector,
    unit: f64,
) -> Result<Planform, InputError> {
    let mut names: Vec<&str> = Vec::new();
    for (n, _, _) in d.lifting_surfaces() {
        if !names.contains(&n) {
            names.push(n);
        }
    }
    let candidate = |name: &str| -> Candidate {
        let sticks: Vec<_> = d
            .components
            .iter()
            .filter(|c| c.kind == "LIFTING_SURFACE" && c.name == name)
            .flat_map(|c| c.stick.iter())
            .collect();
        let y: Vec<f64> = sticks.iter().map(|s| s.y_le).collect();
        let z: Vec<f64> = sticks.iter().map(|s| s.z_le).collect();
        let chord: Vec<f64> = sticks.iter().map(|s| s.chord).collect();
        Candidate {
            label: format!("surface '{name}'"),
            name: name.to_string(),
            area: planform_area(&y, &chord, &vec![None; y.len()]),
            mirrored: y.iter().any(|&v| v > 0.0) && y.iter().any(|&v| v < 0.0),
            vertical: vertical_reason(&y, Some(&z), &chord),
        }
    };
    let (name, why) = match selector {
        SurfaceSelector::Name(n) => (n.clone(), String::new()),
        SurfaceSelector::Number(k) => {
            let i = usize::try_from(*k).ok().and_then(|k| k.checked_sub(1));
            let n = i.and_then(|i| names.get(i)).ok_or_else(|| {
                file_error(file, format!("no lifting surface {k}: the file has {}", names.join(", ")))
            })?;
            (n.to_string(), String::new())
        }
        SurfaceSelector::First => (names.first().map(|s| s.to_string()).unwrap_or_default(), String::new()),
        SurfaceSelector::MainWing => {
            let c: Vec<Candidate> = names.iter().map(|n| candidate(n)).collect();
            let (i, why) = choose_main_wing(file, &c)?;
            (names.get(i).map(|s| s.to_string()).unwrap_or_default(), why)
        }
    };
    // the surface of that name whose stations are at y > 0 (or the first: the reader mirrors it)
    let surfs: Vec<(i64, bool)> = d
        .components
        .iter()
        .filter(|c| c.kind == "LIFTING_SURFACE" && c.name.eq_ignore_ascii_case(&name))
        .map(|c| (c.surf_index, c.stick.iter().any(|s| s.y_le > 0.0)))
        .collect();
    let index = surfs.iter().find(|(_, pos)| *pos).or(surfs.first()).map_or(0, |(i, _)| *i);
    let st = d.planform(&name, index, unit)?;
    let stations: Vec<PlanStation> = st
        .iter()
        .map(|s| PlanStation { y_m: s.y_m, chord_m: s.chord_m, x_le_m: s.x_le_m, t_c: s.t_c, twist_deg: None })
        .collect();
    let tip = stations.last().map_or(0.0, |s| s.y_m);
    Ok(Planform {
        text: format!(
            "OpenVSP DegenGeom surface '{name}' (SurfNdx {index}): {} cross sections, y {:.4} … {tip:.4} m{}",
            stations.len(),
            stations.first().map_or(0.0, |s| s.y_m),
            if why.is_empty() { String::new() } else { format!("; {why}") }
        ),
        stations,
        mirrored: surfs.len() > 1,
        wing_name: name,
        model: None,
    })
}

/// The mass items of a mass export, how to spread its wing structure, and what was read.
pub(crate) fn masses(
    kind: Kind,
    bytes: &[u8],
    file: &str,
    opts: &ExportOptions,
    planform: Option<&Planform>,
) -> Result<(Vec<MassItem>, SpanShape, String), InputError> {
    match kind {
        Kind::Text(FileFormat::VspMassProps) => {
            let mp = read_mass_props(bytes, file)?;
            let items = mass_props_items(
                &mp,
                opts.aero.length_unit_m,
                opts.mass_unit_kg,
                planform.map(|p| p.wing_name.as_str()),
                planform.and_then(|p| p.model.as_ref()),
            );
            let text = format!(
                "OpenVSP Mass Properties: {} component row(s) ({} component(s): a mirrored one is listed once per copy), \
                 Σ component masses {:.9} against the Totals row {:.9} (file units; × {} kg)",
                mp.num_comps,
                mp.components.len(),
                mp.component_mass_sum(),
                mp.totals.mass,
                opts.mass_unit_kg
            );
            Ok((items, SpanShape::SectionArea, text))
        }
        Kind::Text(FileFormat::OnShapeBomCsv) => {
            let stem = std::path::Path::new(file).file_stem().and_then(|s| s.to_str()).unwrap_or("BOM").to_string();
            let t = Table::from_grid(file, &stem, parse_csv_bytes(bytes, file)?, 1, 0)?;
            bom(&t, opts)
        }
        Kind::BomWorkbook => {
            let set = read_workbook_bytes(bytes, file)?;
            let name = set.names().first().map(|s| s.to_string()).unwrap_or_default();
            let t = set.required_table(&name)?;
            bom(&t, opts)
        }
        Kind::Text(FileFormat::OnShapeMassProperties) => {
            let j = read_mass_json(bytes, file)?;
            let items = json_items(&j, &opts.cad, &opts.wing_words, file);
            let sum: f64 = j.bodies.iter().map(|b| b.mass_kg).sum();
            let text = format!(
                "OnShape mass properties: {} bodies, Σ mass {sum:.6} kg{}; {}",
                j.bodies.len(),
                j.all_mass_kg.map(|a| format!(" against '-all-' {a:.6} kg")).unwrap_or_default(),
                opts.cad.description
            );
            Ok((items, SpanShape::Chord, text))
        }
        other => Err(file_error(
            file,
            format!("expected masses (a Mass Properties report, an OnShape BOM or JSON), found {}", other.name()),
        )),
    }
}

/// A BOM table as mass items.
fn bom(t: &Table, opts: &ExportOptions) -> Result<(Vec<MassItem>, SpanShape, String), InputError> {
    let b = read_bom(t, &opts.bom_columns, opts.cad.unit_m)?;
    let items = bom_items(&b, &opts.cad, &opts.wing_words, opts.bom_whole_aircraft);
    let text = format!(
        "OnShape bill of materials: {} part row(s){} (columns {}), Σ quantity × mass {:.6} kg; {}; {}",
        b.parts.len(),
        if b.assemblies > 0 {
            format!(", {} assembly row(s) of a structured BOM left out (their parts counted)", b.assemblies)
        } else {
            String::new()
        },
        b.columns_used,
        b.total_kg(),
        if opts.bom_whole_aircraft {
            "the BOM taken as the whole aircraft: wing parts halved for one wing"
        } else {
            "the BOM taken as one wing"
        },
        opts.cad.description
    );
    Ok((items, SpanShape::Chord, text))
}
