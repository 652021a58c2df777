//! The files of an import combined into sheets: at most one planform (a `.vsp3` wins over a
//! DegenGeom), at most one span-load file, at most one mass source; the span loading mapped
//! onto the planform (checked to fit, cm moved to the quarter chord), the masses placed on it;
//! every file reported, and in a folder every file that gives nothing left out with the reason.

use std::path::{Path, PathBuf};

use super::detect::{classify, Kind};
use super::sources::{self, Planform};
use super::tables;
use super::{AircraftValue, ExportOptions, FileReport, Imported, Role};
use crate::error::{Error, InputError};
use crate::input::aero::{check_fit, map_to_stations_to_tip, read_aero, CmReference, FileFormat, SpanwiseAero};
use crate::input::airfoil::read_airfoil;
use crate::input::mass_items::{place_masses, SpanStation};
use crate::input::text::file_error;

/// A file read: its name for messages, its bytes, its kind.
struct Source {
    display: String,
    bytes: Vec<u8>,
    kind: Kind,
}

fn read_source(path: &Path) -> Result<Source, Error> {
    let display = path.display().to_string();
    let bytes =
        crate::input::sheets::read_bounded(path).map_err(|source| Error::Io { path: display.clone(), source })?;
    let kind = classify(&bytes, &display);
    Ok(Source { display, bytes, kind })
}

/// The files sorted by what they give.
#[derive(Default)]
struct Groups {
    planforms: Vec<Source>,
    aero: Vec<Source>,
    masses: Vec<Source>,
    airfoils: Vec<Source>,
    other: Vec<Source>,
}

impl Groups {
    fn of(sources: Vec<Source>) -> Groups {
        let mut g = Groups::default();
        for s in sources {
            match s.kind {
                Kind::Text(FileFormat::Vsp3Model | FileFormat::DegenGeom) => g.planforms.push(s),
                Kind::Text(FileFormat::VspaeroLod | FileFormat::Xflr5OpPoint | FileFormat::AvlStripForces) => {
                    g.aero.push(s)
                }
                Kind::Text(
                    FileFormat::VspMassProps | FileFormat::OnShapeBomCsv | FileFormat::OnShapeMassProperties,
                )
                | Kind::BomWorkbook => g.masses.push(s),
                Kind::Text(FileFormat::Airfoil) => g.airfoils.push(s),
                _ => g.other.push(s),
            }
        }
        // a .vsp3 before a DegenGeom
        g.planforms.sort_by_key(|s| s.kind != Kind::Text(FileFormat::Vsp3Model));
        g
    }
}

/// Import `files` (a folder's, or one file with an optional `planform` file) into sheets.
pub(crate) fn import_files(
    files: &[PathBuf],
    planform: Option<&Path>,
    opts: &ExportOptions,
    folder: bool,
) -> Result<Imported, Error> {
    let mut sources = Vec::new();
    for f in files {
        sources.push(read_source(f)?);
    }
    if let Some(p) = planform {
        let s = read_source(p)?;
        if !matches!(s.kind, Kind::Text(FileFormat::Vsp3Model | FileFormat::DegenGeom)) {
            return Err(file_error(
                &s.display,
                format!("expected a planform (.vsp3 or DegenGeom), found {}", s.kind.name()),
            )
            .into());
        }
        sources.push(s);
    }
    let mut g = Groups::of(sources);
    let mut out = Imported::default();
    if !folder && g.planforms.is_empty() && g.aero.is_empty() && g.masses.is_empty() && g.airfoils.is_empty() {
        if let Some(s) = g.other.first() {
            return Err(not_importable(s).into());
        }
    }
    for s in g.other.drain(..) {
        out.reports.push(FileReport {
            file: s.display.clone(),
            role: Role::Skipped,
            text: not_importable(&s).message.clone(),
        });
    }
    let planform = one_planform(&mut g, opts, &mut out)?;
    let aero = at_most_one(&g.aero, "span-load files (.lod, XFLR5, AVL)")?;
    let masses = at_most_one(&g.masses, "mass files (a Mass Properties report, an OnShape BOM or JSON)")?;
    match &planform {
        Some(p) => stations_on_planform(p, aero, masses, opts, &mut out)?,
        None => {
            if let Some(a) = aero {
                strips_without_planform(a, opts, &mut out)?;
            }
            if let Some(m) = masses {
                masses_without_planform(m, opts, &mut out)?;
            }
        }
    }
    airfoils(&g.airfoils, planform.is_some() || aero.is_some(), &mut out)?;
    Ok(out)
}

/// The sheets of a wingbox input, as the CSV files of a folder are named.
const INPUT_SHEETS: [&str; 12] = [
    "Aircraft",
    "Stations",
    "Fuel",
    "PointMasses",
    "MassCases",
    "Materials",
    "LoadCases",
    "Gauges",
    "Sources",
    "Legacy",
    "LegacyParameters",
    "README",
];

/// Why a file gives nothing to import.
fn not_importable(s: &Source) -> InputError {
    let path = Path::new(&s.display);
    let stem = path.file_stem().and_then(|n| n.to_str()).unwrap_or("");
    let csv = path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    if s.kind == Kind::Unknown && csv && INPUT_SHEETS.iter().any(|n| n.eq_ignore_ascii_case(stem)) {
        return file_error(&s.display, "a wingbox input sheet (read as the input's own sheet, not an export)");
    }
    match s.kind {
        Kind::Text(FileFormat::VspCompGeom) => file_error(
            &s.display,
            "an OpenVSP Comp Geom report: a geometry report (wetted areas and volumes), which holds no spanwise loads \
             and no masses; give the .vsp3 model for the planform",
        ),
        Kind::Text(FileFormat::VspaeroHistory | FileFormat::VspaeroPolar) => file_error(
            &s.display,
            format!("{}: totals only, no spanwise loads; give the .lod of the same run", s.kind.name()),
        ),
        Kind::Workbook => file_error(
            &s.display,
            "a workbook that is not a bill of materials (no Quantity and Name columns in its first row)",
        ),
        _ => file_error(
            &s.display,
            "cannot tell the format: expected a VSPAERO .lod, XFLR5 export, AVL strip forces, DegenGeom CSV, OpenVSP \
             .vsp3 or Mass Properties report, an OnShape BOM (CSV, XLSX) or mass-properties JSON, or an airfoil file",
        ),
    }
}

/// The one planform of the import (a `.vsp3` before a DegenGeom; two of a kind is an error).
fn one_planform(g: &mut Groups, opts: &ExportOptions, out: &mut Imported) -> Result<Option<Planform>, Error> {
    let vsp3 = g.planforms.iter().filter(|s| s.kind == Kind::Text(FileFormat::Vsp3Model)).count();
    if vsp3 > 1 || (vsp3 == 0 && g.planforms.len() > 1) {
        let names: Vec<&str> = g.planforms.iter().map(|s| s.display.as_str()).collect();
        return Err(Error::Input(file_error(
            &names.join(", "),
            "several planform files: keep one .vsp3 (or one DegenGeom) in the folder",
        )));
    }
    let Some(first) = g.planforms.first() else { return Ok(None) };
    let p = sources::planform(first.kind, &first.bytes, &first.display, opts)?;
    out.reports.push(FileReport { file: first.display.clone(), role: Role::Planform, text: p.text.clone() });
    for s in g.planforms.iter().skip(1) {
        out.reports.push(FileReport {
            file: s.display.clone(),
            role: Role::Skipped,
            text: format!("{}: not used, the planform is the .vsp3's", s.kind.name()),
        });
    }
    let span = 2.0 * p.tip_m();
    let area = 2.0 * p.half_area_m2();
    out.aircraft.push(AircraftValue {
        name: "span",
        value: span,
        note: format!("2 × the tip y of {} (planform)", first.display),
    });
    out.aircraft.push(AircraftValue {
        name: "s_ref",
        value: area,
        note: format!("2 × ∫c dy over the stations of {} (outboard of the root station)", first.display),
    });
    Ok(Some(p))
}

fn at_most_one<'a>(v: &'a [Source], what: &str) -> Result<Option<&'a Source>, Error> {
    if v.len() > 1 {
        let names: Vec<&str> = v.iter().map(|s| s.display.as_str()).collect();
        return Err(Error::Input(file_error(&names.join(", "), format!("several {what}: keep one in the folder"))));
    }
    Ok(v.first())
}

/// The planform's stations as the masses' stations.
fn span_stations(p: &Planform) -> Vec<SpanStation> {
    p.stations.iter().map(|s| SpanStation { y_m: s.y_m, chord_m: s.chord_m, t_c: s.t_c }).collect()
}

/// Stations on the planform, with the span loading and the masses placed on it.
fn stations_on_planform(
    p: &Planform,
    aero: Option<&Source>,
    masses: Option<&Source>,
    opts: &ExportOptions,
    out: &mut Imported,
) -> Result<(), Error> {
    let loads = match aero {
        Some(s) => {
            let mut a = read_aero(&s.bytes, &s.display, &opts.aero)?;
            let (cl, cm, text) = loads_on_planform(p, &mut a, opts)?;
            out.reports.push(FileReport { file: s.display.clone(), role: Role::Loads, text });
            Some((cl, cm))
        }
        None => {
            out.todo.push("cl: no span-load file; add a cl column or set aero_file".into());
            None
        }
    };
    let mut mass = None;
    if let Some(s) = masses {
        let (items, shape, text) = sources::masses(s.kind, &s.bytes, &s.display, opts, Some(p))?;
        let placed = place_masses(&items, &span_stations(p), shape);
        out.reports.push(FileReport { file: s.display.clone(), role: Role::Masses, text: mass_text(&text, &placed) });
        if !placed.mass_per_m.is_empty() {
            mass = Some(placed.mass_per_m.clone());
        }
        if !placed.point_masses.is_empty() {
            out.sheets.push(("PointMasses".into(), tables::point_masses(&placed.point_masses)));
        }
    }
    let grid =
        tables::planform_stations(p, loads.as_ref().map(|(cl, cm)| (cl.as_slice(), cm.as_deref())), mass.as_deref());
    out.sheets.insert(0, ("Stations".into(), grid));
    Ok(())
}

/// cl and cm at the stations (cm when the file has one), and the report.
type StationLoads = (Vec<f64>, Option<Vec<f64>>, String);

/// The span loading of `a` on the planform: checked to fit, cm moved to the quarter chord
/// (x_ac = 0.25, the Stations default), mapped onto the stations; cl, cm and the report.
fn loads_on_planform(p: &Planform, a: &mut SpanwiseAero, opts: &ExportOptions) -> Result<StationLoads, InputError> {
    let y: Vec<f64> = p.stations.iter().map(|s| s.y_m).collect();
    let chords: Vec<f64> = p.stations.iter().map(|s| s.chord_m).collect();
    let x_le: Vec<f64> = p.stations.iter().map(|s| s.x_le_m).collect();
    let fit = check_fit(a, &y, &chords, opts.aero.length_unit_m)?;
    let at = |v: &[f64], q: f64| crate::input::aero::fit::interpolate(&y, v, q);
    let how = if a.strips.iter().all(|s| s.cm.is_some()) {
        format!(
            "cm written about the quarter chord: {}",
            a.transfer_cm_to_axis(|q| at(&x_le, q), |q| at(&chords, q), |_| 0.25)
        )
    } else {
        "no cm in the file: cm left out".to_string()
    };
    let mapped = map_to_stations_to_tip(a, &y, opts.tip, fit.tip_edge_for_mapping_m())?;
    let cl: Vec<f64> = mapped.cl_for_chords(&chords).into_iter().map(|c| c.unwrap_or(0.0)).collect();
    let text = format!(
        "{} {}, {}, {} strips: half-wing ∫cl·c dy = {:.6} m² from the strips, {:.6} m² on the planform's stations \
         ({:+.3} %); fit: {}; {how}",
        a.format.name(),
        a.case_description,
        a.surface_description,
        a.strips.len(),
        mapped.strips_integral_m2,
        mapped.stations_integral_m2,
        100.0 * mapped.relative_change(),
        fit.describe()
    );
    Ok((cl, mapped.cm, text))
}
/// An aero file alone: one station per strip centre. A cm about a reference point (VSPAERO
/// `Cmy`) is not written: without the planform it cannot be moved to the quarter chord.
fn strips_without_planform(s: &Source, opts: &ExportOptions, out: &mut Imported) -> Result<(), Error> {
    let a = read_aero(&s.bytes, &s.display, &opts.aero)?;
    let (with_cm, how) = match a.cm_reference {
        Some(CmReference::QuarterChord) => (true, "cm about the quarter chord, as in the file".to_string()),
        Some(CmReference::Point { x_m, y_m, z_m }) => (
            false,
            format!(
                "cm not written: the file's Cmy is about its moment reference point ({x_m}, {y_m}, {z_m}) m and moving \
                 it to the quarter chord needs the planform (--planform model.vsp3, or import the folder)"
            ),
        ),
        _ => (false, "no cm in the file".to_string()),
    };
    out.reports.push(FileReport {
        file: s.display.clone(),
        role: Role::Loads,
        text: format!(
            "{} {}, {}, {} strips, half-wing ∫cl·c dy = {:.6} m²{}{}; stations at the strip centres; {how}",
            a.format.name(),
            a.case_description,
            a.surface_description,
            a.strips.len(),
            a.cl_c_integral_m2(),
            a.cl_from_strips().map(|c| format!(", CL from strips {c:.5}")).unwrap_or_default(),
            a.file_totals.as_ref().map(|t| format!(", file CL {:.5} ({})", t.cl, t.basis)).unwrap_or_default()
        ),
    });
    out.todo.push("the spar depths (h_front/h_rear, t_c or airfoil) and the masses".into());
    out.sheets.push(("Stations".into(), tables::strip_stations(&a, with_cm)));
    Ok(())
}

/// A mass file alone: point masses off the centreline; the wing structure reported, not spread.
fn masses_without_planform(s: &Source, opts: &ExportOptions, out: &mut Imported) -> Result<(), Error> {
    let (items, shape, text) = sources::masses(s.kind, &s.bytes, &s.display, opts, None)?;
    let far = items.iter().filter_map(|i| i.cg_m.map(|c| c[1].abs())).fold(0.0, f64::max).max(1.0);
    let open_span =
        [SpanStation { y_m: 0.0, chord_m: 1.0, t_c: 0.1 }, SpanStation { y_m: far, chord_m: 1.0, t_c: 0.1 }];
    let mut placed = place_masses(&items, &open_span, shape);
    placed.mass_per_m.clear();
    let mut t = mass_text(&text, &placed);
    if placed.wing_half_kg > 0.0 {
        t += "; the wing structure is not spread without a planform: import it with the .vsp3 (the folder, or --planform)";
    }
    out.reports.push(FileReport { file: s.display.clone(), role: Role::Masses, text: t });
    out.sheets.push(("PointMasses".into(), tables::point_masses(&placed.point_masses)));
    Ok(())
}

/// The report of placed masses.
fn mass_text(read: &str, placed: &crate::input::mass_items::MassPlacement) -> String {
    let pm = placed.point_masses.iter().fold(0.0, |a, p| a + p.mass_kg);
    format!(
        "{read}; {} point mass(es) on the starboard wing, Σ {pm:.6} kg{}{}",
        placed.point_masses.len(),
        if placed.wing_items.is_empty() {
            String::new()
        } else {
            format!(
                "; wing structure ({}) {:.6} kg per half wing, spread over the stations",
                placed.wing_items.join(", "),
                placed.wing_half_kg
            )
        },
        if placed.not_placed.is_empty() {
            String::new()
        } else {
            format!("; not on the wing: {}", placed.not_placed.join("; "))
        }
    )
}

/// Airfoil files: a table each when nothing else gives the sheets, else left out.
fn airfoils(v: &[Source], used_otherwise: bool, out: &mut Imported) -> Result<(), Error> {
    for s in v {
        if used_otherwise {
            out.reports.push(FileReport {
                file: s.display.clone(),
                role: Role::Skipped,
                text:
                    "an airfoil file: not used (name it in the airfoil parameter or column to take spar depths from it)"
                        .into(),
            });
            continue;
        }
        let a = read_airfoil(&s.bytes, &s.display)?;
        let (t_max, x_max) = a.max_thickness();
        out.reports.push(FileReport {
            file: s.display.clone(),
            role: Role::Airfoil,
            text: format!("airfoil '{}', max t/c {t_max:.5} at x/c {x_max:.3}", a.name),
        });
        out.sheets.push(("Airfoil".into(), tables::airfoil_table(&a)));
    }
    Ok(())
}
