//! Format detection and dispatch: which program wrote a file, told from its content
//! ([`detect_format`]), and the one entry that reads any span-load file into a
//! [`SpanwiseAero`] ([`read_aero`], [`read_aero_file`]) through the reader of its format.

use std::path::Path;

use super::types::{AeroOptions, SpanwiseAero};
use super::{avl, vspaero, xflr5};
use crate::error::{Error, InputError};
use crate::input::text::{decode, file_error, numbered_lines, parse_number, shorten, tokens};

/// Any file format the importers know, as told from the content by [`detect_format`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileFormat {
    /// VSPAERO `.lod`.
    VspaeroLod,
    /// VSPAERO `.history` (totals per wake iteration, no span loads).
    VspaeroHistory,
    /// VSPAERO `.polar` (totals per case, no span loads).
    VspaeroPolar,
    /// XFLR5 operating-point export.
    Xflr5OpPoint,
    /// AVL strip forces.
    AvlStripForces,
    /// Airfoil coordinates (Selig, Lednicer or OpenVSP `.af`).
    Airfoil,
    /// OpenVSP `*_DegenGeom.csv`.
    DegenGeom,
    /// OpenVSP `.vsp3` model (XML).
    Vsp3Model,
    /// OpenVSP `*_MassProps.txt` report.
    VspMassProps,
    /// OpenVSP `*_CompGeom.txt` or `.csv` report.
    VspCompGeom,
    /// OnShape bill of materials as CSV.
    OnShapeBomCsv,
    /// OnShape mass properties (REST API JSON).
    OnShapeMassProperties,
}

impl FileFormat {
    /// A name for messages.
    pub fn name(self) -> &'static str {
        match self {
            FileFormat::VspaeroLod => "a VSPAERO .lod (span loads)",
            FileFormat::VspaeroHistory => "a VSPAERO .history file (convergence totals)",
            FileFormat::VspaeroPolar => "a VSPAERO .polar file (totals per case)",
            FileFormat::Xflr5OpPoint => "an XFLR5 operating-point export",
            FileFormat::AvlStripForces => "AVL strip forces",
            FileFormat::Airfoil => "an airfoil coordinate file",
            FileFormat::DegenGeom => "an OpenVSP DegenGeom file (geometry)",
            FileFormat::Vsp3Model => "an OpenVSP .vsp3 model (geometry)",
            FileFormat::VspMassProps => "an OpenVSP Mass Properties report (masses)",
            FileFormat::VspCompGeom => "an OpenVSP Comp Geom report (areas and volumes)",
            FileFormat::OnShapeBomCsv => "an OnShape bill of materials (masses)",
            FileFormat::OnShapeMassProperties => "OnShape mass properties (masses)",
        }
    }
}

/// The formats told from the first lines alone: an XML `.vsp3`, the OpenVSP reports, OnShape
/// JSON and a BOM whose header names a quantity and a part (module doc of [`detect_format`]).
fn detect_by_first_lines(text: &str) -> Option<FileFormat> {
    let head: String = text.chars().take(4096).collect();
    let trimmed = head.trim_start_matches('\u{feff}').trim_start();
    if head.contains("<Vsp_Geometry") {
        return Some(FileFormat::Vsp3Model);
    }
    if trimmed.starts_with('{') && head.contains("\"bodies\"") {
        return Some(FileFormat::OnShapeMassProperties);
    }
    let first = trimmed.lines().next().unwrap_or("").trim();
    match first {
        "...Mass Properties..." => return Some(FileFormat::VspMassProps),
        "...Comp Geom..." => return Some(FileFormat::VspCompGeom),
        _ if first.starts_with("Name, Theo_Area") => return Some(FileFormat::VspCompGeom),
        _ => {}
    }
    let fields: Vec<String> =
        first.split([',', ';', '\t']).map(|f| f.trim().trim_matches('"').trim().to_ascii_lowercase()).collect();
    let has = |names: &[&str]| fields.iter().any(|f| names.contains(&f.as_str()));
    (has(&["quantity", "qty"]) && has(&["name", "part name", "part number", "part"]))
        .then_some(FileFormat::OnShapeBomCsv)
}

/// Tell the format of a file from its content (not its name).
///
/// Rules, from the writers (formats doc §1–§4): a VSPAERO case header is a line of ≥ 100 `*`;
/// a `.lod` table header starts with `Wing` (13, 14 or 16 tokens) or `Iter`/`Time` with 62
/// tokens; a `.history` table header starts with `Iter`/`Time` and has `CL` or `CLtot`; a
/// `.polar` header starts with `Beta` and has `Mach` and `AoA`; XFLR5 starts with `xflr5` or has
/// a `y-span` header; AVL has `Strip Forces referred to` or `Surface and Strip Forces`;
/// DegenGeom has `# DEGENERATE GEOMETRY` or a `LIFTING_SURFACE,` line; an airfoil starts with
/// a line holding `AIRFOIL FILE` (OpenVSP `.af`) or is a title line followed by lines of two
/// numbers. Told first from the opening lines: a `<Vsp_Geometry` element (`.vsp3`), a first line
/// `...Mass Properties...` or `...Comp Geom...` (or `Name, Theo_Area, …`: the Comp Geom CSV), a
/// JSON object with `"bodies"` (OnShape mass properties), a first line naming a quantity and a
/// part (an OnShape BOM).
pub fn detect_format(text: &str) -> Option<FileFormat> {
    if let Some(f) = detect_by_first_lines(text) {
        return Some(f);
    }
    let lines = numbered_lines(text);
    let mut has_stars = false;
    let mut history = false;
    for &(_, line) in lines.iter().take(5000) {
        let t = line.trim_start();
        if t.starts_with("# DEGENERATE GEOMETRY") || t.starts_with("LIFTING_SURFACE,") {
            return Some(FileFormat::DegenGeom);
        }
        if t.contains("Strip Forces referred to") || t.contains("Surface and Strip Forces") {
            return Some(FileFormat::AvlStripForces);
        }
        let tok = tokens(&t.replace(',', " ")).into_iter().map(str::to_string).collect::<Vec<_>>();
        let first = tok.first().map(String::as_str).unwrap_or("");
        if first == "y-span" || t.to_ascii_lowercase().starts_with("xflr5 v") {
            return Some(FileFormat::Xflr5OpPoint);
        }
        if tok.len() == 1 && first.len() >= 100 && first.bytes().all(|b| b == b'*') {
            has_stars = true;
        }
        match (first, tok.len()) {
            ("Wing", 13 | 14 | 16) => return Some(FileFormat::VspaeroLod),
            ("Iter" | "Time", 62) if tok.iter().any(|t| t == "VortexSheet") => return Some(FileFormat::VspaeroLod),
            ("Iter" | "Time", _) if tok.iter().any(|t| t == "CL" || t == "CLtot") => history = true,
            ("Beta", _) if tok.iter().any(|t| t == "Mach") && tok.iter().any(|t| t == "AoA") => {
                return Some(FileFormat::VspaeroPolar)
            }
            _ => {}
        }
    }
    if history {
        return Some(FileFormat::VspaeroHistory);
    }
    if has_stars {
        return Some(FileFormat::VspaeroLod);
    }
    let first_line = lines.iter().find(|(_, l)| !l.trim().is_empty()).map(|(_, l)| l.trim()).unwrap_or("");
    if first_line.contains("AIRFOIL FILE") {
        return Some(FileFormat::Airfoil);
    }
    let numeric_pairs = lines
        .iter()
        .skip(1)
        .filter(|(_, l)| !l.trim().is_empty())
        .take(20)
        .filter(|(_, l)| {
            let t = tokens(l);
            t.len() == 2 && t.iter().all(|x| parse_number(x).is_some())
        })
        .count();
    if numeric_pairs >= 10 {
        return Some(FileFormat::Airfoil);
    }
    None
}

/// Read a spanwise load file of any of the three aero formats, told apart by content.
///
/// Errors name the file (and line where there is one); a file that is none of the three gets a
/// message saying what was looked for, and a `.history`/`.polar`/airfoil/DegenGeom file is
/// named as such, since those hold no span loads.
///
/// ```
/// use wingbox::input::aero::{map_to_stations, read_aero, AeroOptions, TipRule};
///
/// // Two AVL strips of a wing 2 m long (AVL 3.3x layout).
/// let fs = "  Surface # 1     Wing\n     Surface area =    2.000000\n\n Strip Forces referred to Strip Area, Chord\n\
///     j      Yle    Chord     Area     c cl      ai      cl_norm  cl       cd       cdv    cm_c/4    cm_LE  C.P.x/c\n\
///      1   0.5000   1.0000   1.0000   0.5000   0.0000   0.5000   0.5000   0.0000   0.0000   0.0000   0.0000    0.250\n\
///      2   1.5000   1.0000   1.0000   0.3000   0.0000   0.3000   0.3000   0.0000   0.0000   0.0000   0.0000    0.250\n";
/// let aero = read_aero(fs.as_bytes(), "wing.fs", &AeroOptions::default()).unwrap();
/// assert_eq!(aero.strips.len(), 2);
/// assert!((aero.cl_c_integral_m2() - 0.8).abs() < 1e-12); // Σ cl·c·Δy
/// let st = map_to_stations(&aero, &[0.0, 1.0, 2.0], TipRule::Hold).unwrap();
/// assert_eq!(st.cl_c_m, vec![0.5, 0.4, 0.3]);
/// assert!((st.stations_integral_m2 - 0.8).abs() < 1e-12);
///
/// let e = read_aero(b"hello", "x.lod", &AeroOptions::default()).unwrap_err();
/// assert!(e.to_string().starts_with("x.lod: cannot tell the format"));
/// ```
pub fn read_aero(bytes: &[u8], file: &str, options: &AeroOptions) -> Result<SpanwiseAero, InputError> {
    let text = decode(bytes);
    match detect_format(&text) {
        Some(FileFormat::VspaeroLod) => vspaero::read_lod_text(&text, file)?.select(options),
        Some(FileFormat::Xflr5OpPoint) => xflr5::read_xflr5_text(&text, file)?.select(options),
        Some(FileFormat::AvlStripForces) => avl::read_avl_text(&text, file)?.select(options),
        Some(other) => Err(holds_no_span_loads(file, other)),
        None => Err(unknown_format(file, &text)),
    }
}

/// The error for a file of a known format that is not a span-load file.
fn holds_no_span_loads(file: &str, format: FileFormat) -> InputError {
    let what = match format {
        FileFormat::VspMassProps | FileFormat::OnShapeBomCsv | FileFormat::OnShapeMassProperties => {
            format!("{}, which holds masses, not spanwise loads (`wingbox import` reads it)", format.name())
        }
        FileFormat::Vsp3Model => {
            format!("{}, which holds no spanwise loads (`wingbox import` reads it)", format.name())
        }
        FileFormat::VspCompGeom => format!("{}: a geometry report, which holds no spanwise loads", format.name()),
        other => format!("{}, which holds no spanwise loads", other.name()),
    };
    file_error(file, format!("this is {what}"))
        .with_hint("give the VSPAERO .lod, the XFLR5 operating-point export or the AVL strip-force (FS) file")
}

/// The error for a file whose format cannot be told: what was looked for, and its first line.
fn unknown_format(file: &str, text: &str) -> InputError {
    let first = numbered_lines(text)
        .into_iter()
        .find(|(_, l)| !l.trim().is_empty())
        .map(|(n, l)| format!("line {n} is '{}'", shorten(l.trim(), 60)))
        .unwrap_or_else(|| "the file is empty".to_string());
    file_error(
        file,
        format!(
            "cannot tell the format: expected a VSPAERO .lod (a '****' case header or a 'Wing …' table), \
             an XFLR5 operating-point export (a 'y-span' table) or AVL strip forces ('Strip Forces referred to'); \
             {first}"
        ),
    )
}

/// [`read_aero`] on a file path.
pub fn read_aero_file(path: &Path, options: &AeroOptions) -> Result<SpanwiseAero, Error> {
    let meta = std::fs::metadata(path).map_err(|e| Error::Io { path: path.display().to_string(), source: e })?;
    let max = crate::input::sheets::MAX_INPUT_BYTES;
    if meta.len() > max {
        return Err(file_error(
            &path.display().to_string(),
            format!("file is {} MB; wingbox reads input files up to {} MB", meta.len() >> 20, max >> 20),
        )
        .into());
    }
    let bytes = crate::input::sheets::read_bounded(path)
        .map_err(|e| Error::Io { path: path.display().to_string(), source: e })?;
    Ok(read_aero(&bytes, &path.display().to_string(), options)?)
}
