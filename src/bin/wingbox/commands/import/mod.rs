//! `wingbox import FILE|FOLDER [options] [-o Stations.csv|book.xlsx]`: exports made into the
//! sheets of an input a user reviews (`wingbox::input::exports`), and written.
//!
//! * one file: a VSPAERO `.lod`, XFLR5 or AVL file (one station per strip, or mapped onto the
//!   planform of `--planform`), a `.vsp3` or DegenGeom (the planform), an OpenVSP Mass
//!   Properties report or an OnShape BOM or JSON (PointMasses), an airfoil (its thickness
//!   table); a Comp Geom report or a `.history`/`.polar` is explained and refused;
//! * a folder: every file of it at once (planform, loads, masses), reported file by file.
//!
//! Without `-o` the sheets are printed as CSV. `-o x.csv` takes one sheet; `-o x.xlsx` a new
//! workbook (with an Aircraft sheet from the template when the exports give the planform), or,
//! for an existing workbook, the Stations sheet replaced and other sheets added, every other
//! part of the package kept byte for byte (`wingbox::report::xlsx_merge`).

mod output;

use std::path::PathBuf;

use wingbox::error::{Error, InputError, Location, Result};
use wingbox::input::aero::{AeroOptions, HalfSelector, SurfaceSelector};
use wingbox::input::aircraft::parse_case_selector;
use wingbox::input::exports::{import_file, import_folder, ExportOptions};
use wingbox::input::onshape::CadFrame;
use wingbox::input::openvsp::Refinement;

/// The options of `wingbox import`.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct ImportArgs {
    /// The export file, or a folder of exports.
    pub input: PathBuf,
    /// Case of a multi-case file: 1-based number, or alpha=…, mach=…, beta=….
    #[arg(long)]
    pub case: Option<String>,
    /// Surface: number or name (VSPAERO component, XFLR5 wing, AVL surface, .vsp3 or DegenGeom
    /// wing); default the main wing (the largest with its mirror half, never a vertical one).
    #[arg(long)]
    pub surface: Option<String>,
    /// Which half: auto, starboard or port.
    #[arg(long)]
    pub half: Option<String>,
    /// Unit of the lengths of files without units (VSPAERO, AVL, .vsp3, Mass Properties), e.g. ft.
    #[arg(long)]
    pub length_unit: Option<String>,
    /// Unit of the masses of an OpenVSP Mass Properties report (its density × volume), e.g. lb.
    #[arg(long)]
    pub mass_unit: Option<String>,
    /// A .vsp3 or DegenGeom whose wing an aero or mass file is placed on.
    #[arg(long)]
    pub planform: Option<PathBuf>,
    /// Intervals per .vsp3 wing section (default: none longer than 5 % of the semi-span).
    #[arg(long, value_name = "N")]
    pub refine: Option<usize>,
    /// OnShape: the aircraft-axes origin in CAD coordinates, x,y,z (CAD units).
    #[arg(long, value_name = "X,Y,Z")]
    pub cad_origin: Option<String>,
    /// OnShape: the CAD axes that are the aircraft's x (aft), y (starboard), z (up), e.g. -x,+z,+y.
    #[arg(long, value_name = "AX,AY,AZ")]
    pub cad_axes: Option<String>,
    /// OnShape: the CAD length unit (of BOM position columns), e.g. mm.
    #[arg(long)]
    pub cad_unit: Option<String>,
    /// OnShape BOM: the header of a column, FIELD=Header (name, quantity, material, mass, item, x, y, z).
    #[arg(long, value_name = "FIELD=HEADER")]
    pub bom_column: Vec<String>,
    /// Words naming wing-structure parts, comma separated (default rib,spar,skin,stringer,web,wingbox).
    #[arg(long, value_name = "WORDS")]
    pub wing_parts: Option<String>,
    /// The OnShape BOM lists one wing (default: the whole aircraft, wing parts halved).
    #[arg(long)]
    pub bom_one_wing: bool,
    /// Output: a .csv file (one sheet), or an .xlsx workbook, new or existing (default: print CSV).
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
    /// Replace an existing CSV file that is not an output of wingbox (an imported sheet carries
    /// no mark: it is an input the user may have edited); never an input. An existing workbook
    /// needs no --force: only its Stations sheet is replaced.
    #[arg(long)]
    pub force: bool,
}

/// The library's options from the command line's.
fn export_options(a: &ImportArgs) -> Result<ExportOptions> {
    let loc = Location::file(a.input.display().to_string());
    let mut o = ExportOptions::default();
    let mut aero = AeroOptions::default();
    if let Some(c) = &a.case {
        aero.case = parse_case_selector(c).map_err(|m| InputError::new(loc.clone(), format!("--case: {m}")))?;
    }
    if let Some(s) = &a.surface {
        aero.surface = match s.trim().parse::<i64>() {
            Ok(n) => SurfaceSelector::Number(n),
            Err(_) => SurfaceSelector::Name(s.clone()),
        };
    }
    if let Some(h) = &a.half {
        aero.half = match h.to_ascii_lowercase().as_str() {
            "auto" => HalfSelector::Auto,
            "starboard" => HalfSelector::Starboard,
            "port" => HalfSelector::Port,
            other => return Err(Error::Usage(format!("--half: expected auto, starboard or port, found {other}"))),
        };
    }
    let unit = |u: &Option<String>, dim, opt: &str| -> Result<Option<f64>> {
        u.as_ref()
            .map(|u| wingbox::input::units::to_si(1.0, Some(u), dim).map_err(|m| Error::Usage(format!("{opt}: {m}"))))
            .transpose()
    };
    if let Some(l) = unit(&a.length_unit, wingbox::input::units::Dimension::Length, "--length-unit")? {
        aero.length_unit_m = l;
    }
    if let Some(m) = unit(&a.mass_unit, wingbox::input::units::Dimension::Mass, "--mass-unit")? {
        o.mass_unit_kg = m;
    }
    o.aero = aero;
    if let Some(n) = a.refine {
        if n == 0 {
            return Err(Error::Usage("--refine: expected at least 1 interval per section".into()));
        }
        o.refine = Refinement::PerSection(n);
    }
    o.cad = CadFrame::parse(a.cad_origin.as_deref(), a.cad_axes.as_deref(), a.cad_unit.as_deref())
        .map_err(|m| Error::Usage(format!("--cad-origin/--cad-axes/--cad-unit: {m}")))?;
    for spec in &a.bom_column {
        o.bom_columns.map(spec).map_err(|m| Error::Usage(format!("--bom-column: {m}")))?;
    }
    if let Some(w) = &a.wing_parts {
        o.wing_words = w.split(',').map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect();
    }
    o.bom_whole_aircraft = !a.bom_one_wing;
    Ok(o)
}

/// Run `wingbox import`.
pub fn run(a: &ImportArgs) -> Result<i32> {
    let opts = export_options(a)?;
    let imported = if a.input.is_dir() {
        if a.planform.is_some() {
            return Err(Error::Usage("--planform: a folder import takes its planform from the folder".into()));
        }
        import_folder(&a.input, &opts)?
    } else {
        import_file(&a.input, a.planform.as_deref(), &opts)?
    };
    output::write(a, &imported)
}
