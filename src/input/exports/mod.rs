//! Exports of OpenVSP, OnShape and the aero programs read into the sheets of a wingbox input:
//! one file ([`import_file`]) or a folder of them ([`import_folder`]): the planform from a
//! `.vsp3` or DegenGeom file, the span loading of a `.lod`, XFLR5 or AVL file mapped onto it
//! (checked to fit), the masses of a Mass Properties report or an OnShape BOM or JSON placed on
//! it, every file reported with what was read from it (docs/design.md §4, §8).
//!
//! | module | job |
//! |---|---|
//! | `detect.rs` | what a file is, from its bytes ([`Kind`]) |
//! | `sources.rs` | each kind read into a planform, a span loading or mass items |
//! | `tables.rs` | the Stations, PointMasses and Airfoil sheets as grids |
//! | `folder.rs` | a folder: one planform, at most one span-load file, at most one mass source |

mod detect;
mod folder;
mod sources;
mod tables;

use std::path::Path;

pub use detect::{classify, Kind};

use crate::error::Error;
use crate::input::aero::{AeroOptions, TipRule};
use crate::input::onshape::{BomColumns, CadFrame};
use crate::input::openvsp::Refinement;
use crate::input::table::Cell;

/// How to read exports.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportOptions {
    /// Case, surface, half and length unit of an aero file (the surface and length unit also
    /// pick the wing of a `.vsp3` or DegenGeom).
    pub aero: AeroOptions,
    /// The aero file's running load beyond its last strip centre.
    pub tip: TipRule,
    /// Kilograms per mass unit of an OpenVSP Mass Properties report (default 1: kg).
    pub mass_unit_kg: f64,
    /// Spanwise refinement of a `.vsp3` planform.
    pub refine: Refinement,
    /// The CAD frame of OnShape exports.
    pub cad: CadFrame,
    /// The BOM's column names.
    pub bom_columns: BomColumns,
    /// Words naming wing-structure parts (`rib`, `spar`, …).
    pub wing_words: Vec<String>,
    /// The BOM lists both wings (true, the default) or one.
    pub bom_whole_aircraft: bool,
}

impl Default for ExportOptions {
    fn default() -> Self {
        ExportOptions {
            aero: AeroOptions::default(),
            tip: TipRule::Hold,
            mass_unit_kg: 1.0,
            refine: Refinement::default(),
            cad: CadFrame::default(),
            bom_columns: BomColumns::default(),
            wing_words: crate::input::mass_items::WING_PART_WORDS.iter().map(|s| s.to_string()).collect(),
            bom_whole_aircraft: true,
        }
    }
}

/// What a file gave.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// The planform (Stations geometry).
    Planform,
    /// The span loading (Stations cl, cm).
    Loads,
    /// Masses (PointMasses, the Stations mass column).
    Masses,
    /// An airfoil table.
    Airfoil,
    /// Read, and left out (with the reason).
    Skipped,
}

/// One file's line of the report.
#[derive(Debug, Clone, PartialEq)]
pub struct FileReport {
    /// The file, as named.
    pub file: String,
    /// What it gave.
    pub role: Role,
    /// What was read, how it was checked, or why it was left out.
    pub text: String,
}

/// A parameter of the Aircraft sheet the exports give (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct AircraftValue {
    /// The catalogue name (`span`, `s_ref`).
    pub name: &'static str,
    /// Its value, SI.
    pub value: f64,
    /// Where it came from.
    pub note: String,
}

/// The sheets made from exports, and the report.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Imported {
    /// Sheets in order (`Stations`, `PointMasses`, `Airfoil`), header row first.
    pub sheets: Vec<(String, Vec<Vec<Cell>>)>,
    /// Aircraft parameters the exports give (the planform's span and area).
    pub aircraft: Vec<AircraftValue>,
    /// One line per file.
    pub reports: Vec<FileReport>,
    /// What the user must still add before sizing.
    pub todo: Vec<String>,
}

impl Imported {
    /// The report as lines `file: text`.
    pub fn report_lines(&self) -> Vec<String> {
        self.reports.iter().map(|r| format!("{}: {}", r.file, r.text)).collect()
    }
}

/// Read one export file (any [`Kind`]) into its sheet. `planform`, when given, is a file whose
/// wing the span loading and the masses are placed on (a `.vsp3` or DegenGeom).
pub fn import_file(path: &Path, planform: Option<&Path>, opts: &ExportOptions) -> Result<Imported, Error> {
    folder::import_files(&[path.to_path_buf()], planform, opts, false)
}

/// Read every recognised file of the folder `dir` (not its subfolders) into one set of sheets;
/// a folder with no export to read is an error.
pub fn import_folder(dir: &Path, opts: &ExportOptions) -> Result<Imported, Error> {
    let imported = import_folder_if_any(dir, opts)?;
    if imported.sheets.is_empty() {
        let seen: Vec<String> = imported
            .reports
            .iter()
            .map(|r| {
                format!(
                    "{}: {}",
                    Path::new(&r.file).file_name().map_or(r.file.clone(), |n| n.to_string_lossy().into_owned()),
                    r.text
                )
            })
            .collect();
        return Err(Error::Input(crate::input::text::file_error(
            &dir.display().to_string(),
            format!(
                "no export wingbox reads in this folder (a .vsp3 or DegenGeom planform, a .lod/XFLR5/AVL span loading, \
                 a Mass Properties report or an OnShape BOM/JSON); found {}",
                if seen.is_empty() { "no file".to_string() } else { seen.join("; ") }
            ),
        )));
    }
    Ok(imported)
}

/// [`import_folder`], with no sheets (and no error) when the folder holds no export.
pub fn import_folder_if_any(dir: &Path, opts: &ExportOptions) -> Result<Imported, Error> {
    let entries = std::fs::read_dir(dir).map_err(|source| Error::Io { path: dir.display().to_string(), source })?;
    let mut files: Vec<std::path::PathBuf> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.is_file() && !p.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with('.')))
        .collect();
    files.sort();
    folder::import_files(&files, None, opts, true)
}
