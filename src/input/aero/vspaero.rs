//! Reader for OpenVSP/VSPAERO output: the `.lod` span-load file (every layout, every case,
//! every span-load set) and the `.history` / `.polar` totals used to check it.
//!
//! # Source of the format
//! `VSP_SOLVER::WriteCaseHeader` and `VSP_SOLVER::CalculateSpanWiseLoading` (OpenVSP
//! `src/vsp_aero/Solver`, 3.43 for 6.x and 3.50.5 for 7.x), `vspaero.C` for the `.polar`, and
//! OpenVSP's own readers (`CheckForCaseHeader`, `ReadVSPAEROCaseHeader`, `ReadLoadFile`), as
//! summarised in the formats doc §1.2–§1.5:
//!
//! - A case starts with a line of 185 `*`; then `Name Value Unit` lines up to a blank line.
//! - `.lod` tables, told apart by their header row (whitespace-separated, never fixed columns):
//!   13 names `Wing Yavg Chord V/Vinf Cl Cd Cs Cx Cy Cz Cmx Cmy Cmz` (VSPAERO 3.x–4.x),
//!   14 `Wing S Yavg Chord V/Vref Cl …` (6.0), 16 `Wing S Xavg Yavg Zavg Chord V/Vref Cl …`
//!   (6.2–6.4), and 62 `Iter|Time VortexSheet TrailVort Xavg Yavg Zavg dSpan … Cl … Cmy …`
//!   (7.x). In 6.x a `Comp` table (`Comp Component-Name Mach AoA Beta CL CDi CS CFx CFy CFz Cmx
//!   Cmy Cmz`, one row per set, the name may be blank) follows the sets; 7.x has none.
//! - A set (one per lifting surface half in VLM runs, one full-span wake sheet in panel runs)
//!   is a run of rows with the same `Wing` / `VortexSheet` number.
//!
//! # Meaning, and units
//! `Cl` is the strip lift coefficient on strip area and q∞, so the running lift is
//! `l = q·c·Cl` with `q = ½·Rho_·Vinf_²` from the case header. `Cmy` is the strip pitching
//! moment on q∞·c²·Δy, nose-up positive, **about the moment reference point `Xcg_, Ycg_, Zcg_`
//! of the case header**, not the quarter chord: on `jarc99_valcs1_vlm_v6.lod`
//! `Cmx = Cz·(Yavg − Ycg)/c` holds to 5 digits on every strip, and
//! `Cmy + Cz·(x_c/4 − Xcg)/c` is within 0.03 of zero while `Cmy` reaches −2.03
//! (use [`SpanwiseAero::transfer_cm_to_quarter_chord`]). The Comp-table `CL` of a set is
//! Σ Cl·c·Δy / Sref over that set, and `Cmy` is Σ Cmy·c²·Δy / (Sref·Cref).
//!
//! VSPAERO has no unit system (`Lunit`, `Munit`, `Tunit`): lengths are multiplied by
//! [`AeroOptions::length_unit_m`] (default 1, i.e. the model is taken to be in metres), and
//! q by `mass_unit_kg / (length_unit_m · time_unit_s²)`.

use super::half_wing::assemble_half_wing;
use super::surfaces::{choose_main_wing, planform_area, vertical_reason, Candidate};
use super::types::{
    AeroFormat, AeroOptions, CmReference, FileTotals, HalfWing, RawStrip, SpanwiseAero, SurfaceSelector,
};
use crate::error::InputError;
use crate::input::text::{
    decode, file_error, is_blank, line_error, numbered_lines, parse_number, shorten, starts_with_number, tokens,
    ColumnNames, Fields,
};

/// Which `.lod` table layout a case uses (formats doc §1.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LodLayout {
    /// 13 columns, VSPAERO 3.x–4.x (OpenVSP 3.11–3.18).
    Columns13,
    /// 14 columns, VSPAERO 6.0 (OpenVSP 3.19–3.24).
    Columns14,
    /// 16 columns, VSPAERO 6.2–6.4 (OpenVSP 3.25–3.44).
    Columns16,
    /// 62 columns (or another count with `VortexSheet`), VSPAERO 7.x (OpenVSP ≥ 3.45).
    Columns62,
}

impl LodLayout {
    /// The VSPAERO versions that write this layout.
    pub fn versions(self) -> &'static str {
        match self {
            LodLayout::Columns13 => "VSPAERO 3.x-4.x",
            LodLayout::Columns14 => "VSPAERO 6.0",
            LodLayout::Columns16 => "VSPAERO 6.2-6.4",
            LodLayout::Columns62 => "VSPAERO 7.x",
        }
    }
    /// True for the layouts that VSPAERO follows with a Comp table.
    pub fn has_comp_table(self) -> bool {
        matches!(self, LodLayout::Columns14 | LodLayout::Columns16)
    }
}

/// One `Name Value Unit` line of a case header.
#[derive(Debug, Clone, PartialEq)]
pub struct HeaderValue {
    /// Name as written (`Sref_`, `AoA_`, `Roll__Rate`).
    pub name: String,
    /// Value in file units.
    pub value: f64,
    /// Unit as written (`Lunit^2`, `deg`, `no_unit`).
    pub unit: String,
    /// 1-based line.
    pub line: usize,
}

/// A VSPAERO case header (`WriteCaseHeader`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CaseHeader {
    /// The values in file order.
    pub values: Vec<HeaderValue>,
    /// Line of the `****` line.
    pub line: usize,
}

impl CaseHeader {
    /// The value of `name` (exact, e.g. `"AoA_"`).
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values.iter().find(|v| v.name == name).map(|v| v.value)
    }
}

/// One row of a span-load table, file units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpanLoadRow {
    /// Strip centre y (`Yavg`).
    pub y: f64,
    /// Strip centre z (`Zavg`; 6.2–6.4 and 7.x layouts only).
    pub z: Option<f64>,
    /// Strip centre x (`Xavg`; 6.2–6.4: the centroid of the strip's vortex loops, i.e. its
    /// mid-chord point; 7.x: the centre of its trailing-edge segment).
    pub x: Option<f64>,
    /// Chord.
    pub chord: f64,
    /// Strip lift coefficient `Cl`.
    pub cl: f64,
    /// `Cmy` about the moment reference point.
    pub cmy: Option<f64>,
    /// `Cz`.
    pub cz: Option<f64>,
    /// Strip width `dSpan` (7.x only).
    pub width: Option<f64>,
    /// 1-based line.
    pub line: usize,
}

/// A span-load set: the rows with one `Wing` / `VortexSheet` number.
#[derive(Debug, Clone, PartialEq)]
pub struct SpanLoadSet {
    /// The set number as written.
    pub number: i64,
    /// Rows in file order.
    pub rows: Vec<SpanLoadRow>,
}

/// One row of the Comp table (6.x).
#[derive(Debug, Clone, PartialEq)]
pub struct CompRow {
    /// Component (set) number; 0 is a blank total row.
    pub number: i64,
    /// Component name (may be empty).
    pub name: String,
    /// Mach, AoA \[deg\], Beta \[deg\].
    pub mach: f64,
    /// Angle of attack \[deg\].
    pub aoa_deg: f64,
    /// Sideslip \[deg\].
    pub beta_deg: f64,
    /// CL of the set on Sref.
    pub cl: f64,
    /// Cmy of the set on Sref·Cref about the moment reference point.
    pub cmy: f64,
    /// 1-based line.
    pub line: usize,
}

/// One case of a `.lod` file.
#[derive(Debug, Clone, PartialEq)]
pub struct LodCase {
    /// The case header (`None` for a file that starts straight with a table).
    pub header: Option<CaseHeader>,
    /// The table layout.
    pub layout: LodLayout,
    /// The span-load sets in file order.
    pub sets: Vec<SpanLoadSet>,
    /// The Comp table (empty for 3.x–4.x and 7.x).
    pub components: Vec<CompRow>,
    /// Line where the case starts.
    pub line: usize,
}

impl LodCase {
    fn describe(&self, index: usize, count: usize) -> String {
        let h = self.header.as_ref();
        let v = |n: &str| h.and_then(|h| h.get(n)).map(|x| format!("{x}")).unwrap_or_else(|| "?".into());
        format!(
            "case {} of {count} (line {}): Mach {}, AoA {} deg, beta {} deg, {} set(s)",
            index + 1,
            self.line,
            v("Mach_"),
            v("AoA_"),
            v("Beta_"),
            self.sets.len()
        )
    }
    /// The Comp-table name of set `number`, when there is one.
    pub fn set_name(&self, number: i64) -> Option<&str> {
        self.components.iter().find(|c| c.number == number).map(|c| c.name.as_str())
    }
}

/// A whole `.lod` file.
#[derive(Debug, Clone, PartialEq)]
pub struct VspaeroLod {
    /// File name for messages.
    pub file: String,
    /// The cases in file order.
    pub cases: Vec<LodCase>,
}

/// Read a `.lod` file (any layout, all cases). Bytes are decoded as UTF-8 or Latin-1.
pub fn read_lod(bytes: &[u8], file: &str) -> Result<VspaeroLod, InputError> {
    read_lod_text(&decode(bytes), file)
}

/// Is this line the `****` case separator (`CheckForCaseHeader`: one token, all `*`)?
fn is_star_line(t: &[&str]) -> bool {
    matches!(t, [one] if one.len() >= 10 && one.bytes().all(|b| b == b'*'))
}

/// Reads a case header after its star line; shared by `.lod` and `.history`.
/// Returns the header and the index of the first line after it.
fn read_case_header(file: &str, lines: &[(usize, &str)], star_index: usize) -> Result<(CaseHeader, usize), InputError> {
    let star_line = lines.get(star_index).map(|l| l.0).unwrap_or(0);
    let mut header = CaseHeader { values: Vec::new(), line: star_line };
    let mut i = star_index + 1;
    while let Some(&(n, text)) = lines.get(i) {
        if is_blank(text) {
            if !header.values.is_empty() {
                return Ok((header, i + 1));
            }
            i += 1;
            continue;
        }
        let t = tokens(text);
        if t.first().is_some_and(|f| f.starts_with('#')) {
            i += 1;
            continue;
        }
        match t.as_slice() {
            [name, value, unit] => match parse_number(value) {
                Some(v) => header.values.push(HeaderValue {
                    name: name.to_string(),
                    value: v,
                    unit: unit.to_string(),
                    line: n,
                }),
                None => {
                    return Err(line_error(
                        file,
                        n,
                        format!(
                            "expected a number as the value of case-header entry '{name}', found {}",
                            crate::input::text::describe_non_number(value)
                        ),
                    ))
                }
            },
            _ => {
                return Err(line_error(
                    file,
                    n,
                    format!(
                        "expected a case-header line 'Name Value Unit' (e.g. 'Sref_ 300.0 Lunit^2') or a blank line \
                         ending the header, found '{}'",
                        shorten(text.trim(), 60)
                    ),
                ))
            }
        }
        i += 1;
    }
    if header.values.is_empty() {
        Err(line_error(file, star_line, "the case header after this '****' line is empty (file cut short?)"))
    } else {
        Ok((header, i))
    }
}

/// Column positions of a span-load table.
#[derive(Debug, Clone)]
struct SpanColumns {
    layout: LodLayout,
    names: ColumnNames,
    set: usize,
    x: Option<usize>,
    y: usize,
    z: Option<usize>,
    chord: usize,
    cl: usize,
    cmy: Option<usize>,
    cz: Option<usize>,
    width: Option<usize>,
}

fn span_columns(file: &str, t: &[&str], line: usize) -> Result<SpanColumns, InputError> {
    let names = ColumnNames::new(t.iter().map(|s| s.to_string()).collect(), line);
    let first = t.first().copied().unwrap_or("");
    let layout = match (first, t.len()) {
        ("Wing", 13) => LodLayout::Columns13,
        ("Wing", 14) => LodLayout::Columns14,
        ("Wing", 16) => LodLayout::Columns16,
        ("Wing", n) => {
            return Err(line_error(
                file,
                line,
                format!(
                    "expected a VSPAERO span-load header of 13 (VSPAERO 3.x-4.x), 14 (6.0) or 16 (6.2-6.4) names, found {n}"
                ),
            ))
        }
        _ => LodLayout::Columns62,
    };
    let table = format!("{} span-load", layout.versions());
    Ok(SpanColumns {
        layout,
        set: names.require(file, &["Wing", "VortexSheet"], &table)?,
        x: names.find(&["Xavg"]),
        y: names.require(file, &["Yavg"], &table)?,
        z: names.find(&["Zavg"]),
        chord: names.require(file, &["Chord"], &table)?,
        cl: names.require(file, &["Cl"], &table)?,
        cmy: names.find(&["Cmy"]),
        cz: names.find(&["Cz"]),
        width: names.find(&["dSpan"]),
        names,
    })
}

fn span_row(file: &str, cols: &SpanColumns, n: usize, text: &str) -> Result<(i64, SpanLoadRow), InputError> {
    let f = Fields::whitespace(file, n, text);
    f.expect_len(
        cols.names.len(),
        &format!("a {} span-load row (header at line {})", cols.layout.versions(), cols.names.line),
    )?;
    let name = |i: usize| cols.names.names.get(i).cloned().unwrap_or_default();
    let set = f.integer(cols.set, &name(cols.set))?;
    // Every field must be a number, even those wingbox does not use: a damaged row is an error.
    let values = f.all_numbers(&cols.names.names)?;
    let get = |i: usize| values.get(i).copied().unwrap_or(f64::NAN);
    Ok((
        set,
        SpanLoadRow {
            y: get(cols.y),
            z: cols.z.map(get),
            x: cols.x.map(get),
            chord: get(cols.chord),
            cl: get(cols.cl),
            cmy: cols.cmy.map(get),
            cz: cols.cz.map(get),
            width: cols.width.map(get),
            line: n,
        },
    ))
}

fn comp_row(file: &str, n: usize, text: &str) -> Result<CompRow, InputError> {
    // "%-9d %-40s" + 12 × " %9.5lf": the name (possibly blank, possibly with spaces) sits
    // between the number and the last 12 values.
    let t = tokens(text);
    if t.len() < 13 {
        return Err(line_error(
            file,
            n,
            format!("expected a Comp-table row of a number, a name and 12 values, found {} fields", t.len()),
        ));
    }
    let f = Fields { file, line: n, fields: t.clone() };
    let number = f.integer(0, "Comp")?;
    let k = t.len() - 12;
    let name = t.get(1..k).map(|s| s.join(" ")).unwrap_or_default();
    let names = ["Mach", "AoA", "Beta", "CL", "CDi", "CS", "CFx", "CFy", "CFz", "Cmx", "Cmy", "Cmz"];
    let mut v = [0.0; 12];
    for (j, slot) in v.iter_mut().enumerate() {
        *slot = f.number(k + j, names.get(j).copied().unwrap_or("value"))?;
    }
    Ok(CompRow { number, name, mach: v[0], aoa_deg: v[1], beta_deg: v[2], cl: v[3], cmy: v[10], line: n })
}

/// Parse `.lod` text.
pub(crate) fn read_lod_text(text: &str, file: &str) -> Result<VspaeroLod, InputError> {
    let lines = numbered_lines(text);
    let last_line = lines.last().map(|l| l.0).unwrap_or(1);
    let mut reader = LodReader { file, cases: Vec::new(), pending_header: None, table: Table::None, blank_run: 0 };
    let mut i = 0;
    while let Some(&(n, line)) = lines.get(i) {
        let t = tokens(line);
        if is_star_line(&t) {
            i = reader.case_header(&lines, i, n)?;
            continue;
        }
        reader.line(n, line, &t)?;
        i += 1;
    }
    reader.finish(last_line)
}

/// The table whose rows a `.lod` read is in.
enum Table {
    None,
    Span(SpanColumns),
    Comp,
}

/// The state of a read of a `.lod` file, line by line.
struct LodReader<'a> {
    file: &'a str,
    /// The cases read so far; the last is being filled.
    cases: Vec<LodCase>,
    /// A case header that has been read and is waiting for its span-load table.
    pending_header: Option<CaseHeader>,
    table: Table,
    /// Blank lines in a row (7.x separates vortex sheets with blank lines).
    blank_run: usize,
}

impl LodReader<'_> {
    /// The `****` line at `lines[i]` (line `n`): the previous case is complete, a header is read.
    /// Returns the index of the first line after the header.
    fn case_header(&mut self, lines: &[(usize, &str)], i: usize, n: usize) -> Result<usize, InputError> {
        if let Some(h) = &self.pending_header {
            return Err(line_error(
                self.file,
                n,
                format!("the case at line {} has no span-load table ('Wing …' header) before the next case", h.line),
            ));
        }
        finish_case(self.file, &mut self.cases, n)?;
        let (h, next) = read_case_header(self.file, lines, i)?;
        self.pending_header = Some(h);
        self.table = Table::None;
        Ok(next)
    }

    /// Any other line `n` (tokens `t`): a blank, a table header, a row, or text that ends a table.
    fn line(&mut self, n: usize, line: &str, t: &[&str]) -> Result<(), InputError> {
        if t.is_empty() {
            self.blank_run += 1;
            // 7.x separates vortex sheets with blank lines; 6.x ends the table at one.
            if let Table::Span(c) = &self.table {
                if c.layout != LodLayout::Columns62 || self.blank_run >= 5 {
                    self.table = Table::None;
                }
            } else {
                self.table = Table::None;
            }
            return Ok(());
        }
        self.blank_run = 0;
        let first = t.first().copied().unwrap_or("");
        let is_span_header = first == "Wing" || (matches!(first, "Iter" | "Time") && t.contains(&"VortexSheet"));
        if is_span_header {
            self.span_header(n, t)
        } else if first == "Comp" {
            if self.cases.last().is_none() || self.pending_header.is_some() {
                return Err(line_error(self.file, n, "expected a span-load table ('Wing …') before the Comp table"));
            }
            self.table = Table::Comp;
            Ok(())
        } else if starts_with_number(line) {
            self.row(n, line)
        } else {
            // Any other text ends a table and is otherwise not part of the format.
            self.table = Table::None;
            Ok(())
        }
    }

    /// A span-load table header starts a case: the one whose header was just read, or (no
    /// header) a new one, as a file of header-less cases would be.
    fn span_header(&mut self, n: usize, t: &[&str]) -> Result<(), InputError> {
        let cols = span_columns(self.file, t, n)?;
        let (header, case_line) = match self.pending_header.take() {
            Some(h) => {
                let l = h.line;
                (Some(h), l)
            }
            None => {
                finish_case(self.file, &mut self.cases, n)?;
                (None, n)
            }
        };
        self.cases.push(LodCase {
            header,
            layout: cols.layout,
            sets: Vec::new(),
            components: Vec::new(),
            line: case_line,
        });
        self.table = Table::Span(cols);
        Ok(())
    }

    /// A row of numbers: a span-load row (extending its set, or starting the next) or a Comp row.
    fn row(&mut self, n: usize, line: &str) -> Result<(), InputError> {
        let file = self.file;
        match (&self.table, self.cases.last_mut()) {
            (Table::Span(cols), Some(case)) => {
                let (set, row) = span_row(file, cols, n, line)?;
                let continues = case.sets.last().is_some_and(|s| s.number == set);
                if continues {
                    if let Some(s) = case.sets.last_mut() {
                        s.rows.push(row);
                    }
                } else if case.sets.iter().any(|s| s.number == set) {
                    return Err(line_error(
                        file,
                        n,
                        format!(
                            "span-load set {set} appears a second time in this case (its rows must be consecutive)"
                        ),
                    ));
                } else {
                    case.sets.push(SpanLoadSet { number: set, rows: vec![row] });
                }
            }
            (Table::Comp, Some(case)) => case.components.push(comp_row(file, n, line)?),
            _ => {
                return Err(line_error(
                    file,
                    n,
                    format!(
                        "found a row of numbers outside any table: expected a '****' case header, a 'Wing …' \
                         span-load header or a 'Comp …' header before '{}'",
                        shorten(line.trim(), 40)
                    ),
                ))
            }
        }
        Ok(())
    }

    /// The end of the file at `last_line`: no case without a table, the last case complete.
    fn finish(mut self, last_line: usize) -> Result<VspaeroLod, InputError> {
        if let Some(h) = &self.pending_header {
            return Err(line_error(
                self.file,
                h.line,
                "the case that starts here has no span-load table ('Wing …' header): is the file cut short?",
            ));
        }
        finish_case(self.file, &mut self.cases, last_line)?;
        if self.cases.is_empty() {
            return Err(file_error(
                self.file,
                "no VSPAERO span-load table found (expected a 'Wing …' or 'Iter … VortexSheet …' header)",
            ));
        }
        Ok(VspaeroLod { file: self.file.to_string(), cases: self.cases })
    }
}

/// Check the last case before another starts at `next_line` (or the file ends).
fn finish_case(file: &str, cases: &mut [LodCase], next_line: usize) -> Result<(), InputError> {
    let Some(case) = cases.last() else { return Ok(()) };
    if case.sets.is_empty() {
        return Err(line_error(
            file,
            next_line,
            format!("the span-load table of the case at line {} has no rows", case.line),
        ));
    }
    if case.layout.has_comp_table() && case.components.is_empty() {
        return Err(line_error(
            file,
            next_line,
            format!(
                "expected the Comp table that {} writes after the span-load rows of the case at line {}; \
                 it ends here without one (file cut short?)",
                case.layout.versions(),
                case.line
            ),
        ));
    }
    Ok(())
}

impl VspaeroLod {
    /// The half-wing span loads of one case and surface (see [`AeroOptions`]).
    ///
    /// Surfaces: a surface is a set with its mirror set (the next set, same Comp-table name, rows
    /// at −y: the two halves of a VLM wing) or a set alone (a panel run's full-span sheet, a
    /// fin). [`SurfaceSelector::MainWing`] (the default) takes the largest surface with its
    /// mirror half that does not stand vertical (`surfaces.rs`); [`SurfaceSelector::Name`] the
    /// surface of that Comp-table name (the main wing among several of one name);
    /// [`SurfaceSelector::First`] the first surface; [`SurfaceSelector::Number`] one set. The
    /// file totals are the sum of the Comp-table CL
    /// (and Cmy) of the chosen sets, doubled when the chosen sets hold one half only.
    pub fn select(&self, options: &AeroOptions) -> Result<SpanwiseAero, InputError> {
        let file = self.file.as_str();
        let count = self.cases.len();
        let index = self.choose_case(options)?;
        let case = self.cases.get(index).ok_or_else(|| file_error(file, "no such case"))?;
        let (chosen, choice) = case.choose_sets(file, index, &options.surface)?;
        let raw: Vec<RawStrip> = chosen
            .iter()
            .flat_map(|s| s.rows.iter())
            .map(|r| RawStrip { y: r.y, chord: r.chord, cl: r.cl, cm: r.cmy, cz: r.cz, width: r.width, line: r.line })
            .collect();
        let (half, strips, width_origin) = assemble_half_wing(file, &raw, options.half, options.length_unit_m)?;

        let h = case.header.clone().unwrap_or_default();
        let l = options.length_unit_m;
        let one_half_only = {
            let pos = raw.iter().any(|r| r.y > 0.0);
            let neg = raw.iter().any(|r| r.y < 0.0);
            !(pos && neg)
        };
        let any_cm = strips.iter().any(|s| s.cm.is_some());
        Ok(SpanwiseAero {
            format: AeroFormat::VspaeroLod,
            file: file.to_string(),
            case_description: case.describe(index, count),
            surface_description: with_choice(case.surface_description(&chosen, half), &choice),
            half,
            q_pa: free_stream_q_pa(&h, options),
            speed_mps: h.get("Vinf_").map(|v| v * l / options.time_unit_s),
            alpha_deg: h.get("AoA_"),
            mach: h.get("Mach_"),
            beta_deg: h.get("Beta_"),
            mass_kg: None,
            reference_area_m2: h.get("Sref_").map(|s| s * l * l),
            reference_chord_m: h.get("Cref_").map(|c| c * l),
            reference_span_m: h.get("Bref_").map(|b| b * l),
            strips,
            width_origin,
            cm_reference: any_cm.then(|| CmReference::Point {
                x_m: h.get("Xcg_").unwrap_or(0.0) * l,
                y_m: h.get("Ycg_").unwrap_or(0.0) * l,
                z_m: h.get("Zcg_").unwrap_or(0.0) * l,
            }),
            file_totals: case.comp_totals(&chosen, one_half_only),
        })
    }

    /// The 0-based case `options.case` asks for, matched on the case headers' AoA, Mach, β.
    fn choose_case(&self, options: &AeroOptions) -> Result<usize, InputError> {
        let count = self.cases.len();
        let header_value = |i: usize, n: &str| self.cases.get(i).and_then(|c| c.header.as_ref()).and_then(|h| h.get(n));
        options.case.pick(
            &self.file,
            count,
            |i| (header_value(i, "AoA_"), header_value(i, "Mach_"), header_value(i, "Beta_")),
            |i| self.cases.get(i).map(|c| c.describe(i, count)).unwrap_or_default(),
        )
    }
}

/// Whether set `b` is set `a` mirrored: as many rows, each at −y with the same chord (to the
/// 5 decimals VSPAERO prints).
fn mirror_sets(a: &SpanLoadSet, b: &SpanLoadSet) -> bool {
    let max_y = a.rows.iter().map(|r| r.y.abs()).fold(0.0, f64::max);
    let tol = 1e-4 * max_y + 2e-5;
    a.rows.len() == b.rows.len()
        && a.rows.iter().any(|r| r.y.abs() > tol)
        && a.rows.iter().zip(&b.rows).all(|(p, q)| (p.y + q.y).abs() <= tol && (p.chord - q.chord).abs() <= tol)
}

/// A surface description with the main-wing choice after it, when there was one.
fn with_choice(description: String, choice: &str) -> String {
    if choice.is_empty() {
        description
    } else {
        format!("{description}; {choice}")
    }
}

/// Free-stream dynamic pressure ½·Rho_·Vinf_² of a case header in Pa, when it has both.
fn free_stream_q_pa(h: &CaseHeader, options: &AeroOptions) -> Option<f64> {
    match (h.get("Rho_"), h.get("Vinf_")) {
        (Some(rho), Some(v)) => Some(0.5 * rho * v * v * options.pressure_unit_pa()),
        _ => None,
    }
}

impl LodCase {
    /// The sets of this case (number and Comp-table name), for messages.
    fn set_list(&self) -> String {
        self.sets
            .iter()
            .map(|s| match self.set_name(s.number) {
                Some(n) if !n.is_empty() => format!("{} '{n}'", s.number),
                _ => s.number.to_string(),
            })
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The span-load sets `surface` names in this case (`index`, 0-based, for messages), and,
    /// when the main wing was chosen among several surfaces, how; see [`VspaeroLod::select`].
    fn choose_sets(
        &self,
        file: &str,
        index: usize,
        surface: &SurfaceSelector,
    ) -> Result<(Vec<&SpanLoadSet>, String), InputError> {
        match surface {
            SurfaceSelector::Number(k) => {
                let s = self.sets.iter().find(|s| s.number == *k).ok_or_else(|| {
                    file_error(
                        file,
                        format!("no span-load set {k} in case {}: the sets are {}", index + 1, self.set_list()),
                    )
                })?;
                Ok((vec![s], String::new()))
            }
            SurfaceSelector::Name(name) => self.surfaces_named(file, name),
            SurfaceSelector::First => {
                let first = self.surfaces().into_iter().next().ok_or_else(|| file_error(file, "no span-load set"))?;
                Ok((first, String::new()))
            }
            SurfaceSelector::MainWing => self.main_wing(file, self.surfaces()),
        }
    }

    /// The surfaces of this case, in file order: each set with its mirror set (the set after it
    /// of the same Comp-table name whose rows are its rows at −y, as VLM runs write the two
    /// halves of a wing), or alone (a panel run's full-span wake sheet, a fin).
    fn surfaces(&self) -> Vec<Vec<&SpanLoadSet>> {
        let mut out: Vec<Vec<&SpanLoadSet>> = Vec::new();
        let mut k = 0;
        while let Some(a) = self.sets.get(k) {
            match self.sets.get(k + 1) {
                Some(b) if self.set_name(a.number) == self.set_name(b.number) && mirror_sets(a, b) => {
                    out.push(vec![a, b]);
                    k += 2;
                }
                _ => {
                    out.push(vec![a]);
                    k += 1;
                }
            }
        }
        out
    }

    /// The main wing among `surfaces` (`surfaces.rs`): the sets, and the sentence saying why.
    fn main_wing<'a>(
        &self,
        file: &str,
        surfaces: Vec<Vec<&'a SpanLoadSet>>,
    ) -> Result<(Vec<&'a SpanLoadSet>, String), InputError> {
        let candidates: Vec<Candidate> = surfaces.iter().map(|sets| self.candidate(sets)).collect();
        let (i, why) = choose_main_wing(file, &candidates)?;
        let chosen = surfaces.into_iter().nth(i).ok_or_else(|| file_error(file, "no span-load set"))?;
        Ok((chosen, why))
    }

    /// How the main-wing choice sees the surface made of `sets`.
    fn candidate(&self, sets: &[&SpanLoadSet]) -> Candidate {
        let rows: Vec<&SpanLoadRow> = sets.iter().flat_map(|s| s.rows.iter()).collect();
        let y: Vec<f64> = rows.iter().map(|r| r.y).collect();
        let chord: Vec<f64> = rows.iter().map(|r| r.chord).collect();
        let z: Option<Vec<f64>> = rows.iter().map(|r| r.z).collect();
        let vertical = vertical_reason(&y, z.as_deref(), &chord);
        // a vertical surface's strips run along z: rank it by its area in that direction
        let span: Vec<f64> = match (&vertical, &z) {
            (Some(_), Some(z)) => z.clone(),
            _ => y.clone(),
        };
        let widths: Vec<Option<f64>> = rows.iter().map(|r| r.width).collect();
        let name = sets.first().and_then(|s| self.set_name(s.number)).unwrap_or("").trim().to_string();
        Candidate {
            label: self.sets_label(sets),
            name,
            area: planform_area(&span, &chord, &widths),
            mirrored: y.iter().any(|&v| v > 0.0) && y.iter().any(|&v| v < 0.0),
            vertical,
        }
    }

    /// `sets 1, 2 'WingGeom'`.
    fn sets_label(&self, sets: &[&SpanLoadSet]) -> String {
        let numbers: Vec<String> = sets.iter().map(|s| s.number.to_string()).collect();
        let name = sets.first().and_then(|s| self.set_name(s.number)).filter(|n| !n.trim().is_empty());
        format!(
            "set{} {}{}",
            if sets.len() > 1 { "s" } else { "" },
            numbers.join(", "),
            name.map(|n| format!(" '{}'", n.trim())).unwrap_or_default()
        )
    }

    /// The surfaces whose Comp-table name is `name` (case-insensitive): one, or the main wing
    /// among several (OpenVSP names every wing `WingGeom` unless the user renames it); an error
    /// without a Comp table.
    fn surfaces_named(&self, file: &str, name: &str) -> Result<(Vec<&SpanLoadSet>, String), InputError> {
        if self.components.is_empty() {
            return Err(file_error(
                file,
                format!(
                    "cannot choose a surface by name: this {} file has no Comp table naming its sets; \
                     choose by set number ({})",
                    self.layout.versions(),
                    self.set_list()
                ),
            ));
        }
        let want = name.trim().to_lowercase();
        let named: Vec<Vec<&SpanLoadSet>> = self
            .surfaces()
            .into_iter()
            .filter(|sets| {
                sets.first().and_then(|s| self.set_name(s.number)).is_some_and(|n| n.trim().to_lowercase() == want)
            })
            .collect();
        match named.len() {
            0 => Err(file_error(file, format!("no span-load set named '{name}': the sets are {}", self.set_list()))),
            1 => Ok((named.into_iter().next().unwrap_or_default(), String::new())),
            _ => self.main_wing(file, named),
        }
    }

    /// `set(s) 1, 2 'WingGeom' (starboard half, y > 0)`.
    fn surface_description(&self, chosen: &[&SpanLoadSet], half: HalfWing) -> String {
        let numbers: Vec<String> = chosen.iter().map(|s| s.number.to_string()).collect();
        let name = chosen.first().and_then(|s| self.set_name(s.number)).filter(|n| !n.trim().is_empty());
        format!(
            "set{} {}{} ({})",
            if chosen.len() > 1 { "s" } else { "" },
            numbers.join(", "),
            name.map(|n| format!(" '{n}'")).unwrap_or_default(),
            half.describe()
        )
    }

    /// The Comp-table CL and Cmy of the chosen sets, summed, doubled when they hold one half only;
    /// `None` unless every chosen set has a Comp row.
    fn comp_totals(&self, chosen: &[&SpanLoadSet], one_half_only: bool) -> Option<FileTotals> {
        let comps: Vec<&CompRow> =
            chosen.iter().filter_map(|s| self.components.iter().find(|c| c.number == s.number)).collect();
        (!comps.is_empty() && comps.len() == chosen.len()).then(|| {
            let factor = if one_half_only { 2.0 } else { 1.0 };
            let numbers: Vec<String> = chosen.iter().map(|s| s.number.to_string()).collect();
            let lines: Vec<String> = comps.iter().map(|c| c.line.to_string()).collect();
            FileTotals {
                cl: factor * comps.iter().map(|c| c.cl).sum::<f64>(),
                cmy: Some(factor * comps.iter().map(|c| c.cmy).sum::<f64>()),
                basis: format!(
                    "Comp-table CL and Cmy of set(s) {} (line(s) {}){}, each Σ Cl·c·Δy/Sref over its set",
                    numbers.join(", "),
                    lines.join(", "),
                    if one_half_only { ", doubled for the mirror half" } else { ", summed" }
                ),
            }
        })
    }
}

/// Converged totals of one case, from a `.history` (last wake iteration) or a `.polar` row.
#[derive(Debug, Clone, PartialEq)]
pub struct VspaeroTotals {
    /// 1-based case number in file order.
    pub case_number: usize,
    /// The case header, where the file has one (`.history`).
    pub header: Option<CaseHeader>,
    /// Mach number.
    pub mach: f64,
    /// Angle of attack \[deg\].
    pub aoa_deg: f64,
    /// Sideslip \[deg\].
    pub beta_deg: f64,
    /// Whole-configuration CL (`CL`, or `CLtot` in 6.4.7+ and 7.x) on Sref.
    pub cl: f64,
    /// Whole-configuration CMy (`CMy`, or `CMytot`) on Sref·Cref about the reference point.
    pub cmy: Option<f64>,
    /// 1-based line of the row used.
    pub line: usize,
}

/// Header names of a `.history`/`.polar` table; the 7.x two-word names `L2 Residual` and
/// `Max Residual` are joined so names and values line up.
fn totals_names(t: &[&str]) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while let Some(&tok) = t.get(i) {
        if matches!(tok, "L2" | "Max") && t.get(i + 1) == Some(&"Residual") {
            out.push(format!("{tok}_Residual"));
            i += 2;
        } else {
            out.push(tok.to_string());
            i += 1;
        }
    }
    out
}

/// A numeric table of totals with named columns (shared by `.history` and `.polar`).
struct TotalsTable {
    names: ColumnNames,
    rows: Vec<(usize, Vec<f64>)>,
}

impl TotalsTable {
    fn value(&self, file: &str, row: &(usize, Vec<f64>), candidates: &[&str], table: &str) -> Result<f64, InputError> {
        let i = self.names.require(file, candidates, table)?;
        row.1.get(i).copied().ok_or_else(|| line_error(file, row.0, "row too short"))
    }
    fn optional(&self, row: &(usize, Vec<f64>), candidates: &[&str]) -> Option<f64> {
        self.names.find(candidates).and_then(|i| row.1.get(i).copied())
    }
}

/// Read a `.history` file: every case, the converged (last) row of each.
///
/// Layouts (formats doc §1.4): 20 columns `Iter Mach AoA Beta CL CDo … CMx CMy CMz T/QS`
/// (6.0–6.4.3), 36 columns with `CLtot`/`CMytot` (6.4.7–6.4.8), and 7.x (53 header tokens,
/// 51 values, after two banner lines). A file without a case header is one case.
pub fn read_history(bytes: &[u8], file: &str) -> Result<Vec<VspaeroTotals>, InputError> {
    let text = decode(bytes);
    let lines = numbered_lines(&text);
    let mut reader = HistoryReader { file, out: Vec::new(), header: None, table: None, case_line: 1 };
    let mut in_rows = false;
    let mut i = 0;
    while let Some(&(n, line)) = lines.get(i) {
        let t = tokens(line);
        if is_star_line(&t) {
            reader.finish_case(n)?;
            let (h, next) = read_case_header(file, &lines, i)?;
            reader.case_line = h.line;
            reader.header = Some(h);
            in_rows = false;
            i = next;
            continue;
        }
        let first = t.first().copied().unwrap_or("");
        if matches!(first, "Iter" | "Time") && t.iter().any(|x| *x == "CL" || *x == "CLtot") {
            if reader.table.is_some() {
                // A second table without a case header: a new case.
                reader.finish_case(n)?;
                reader.case_line = n;
            }
            reader.table = Some(TotalsTable { names: ColumnNames::new(totals_names(&t), n), rows: Vec::new() });
            in_rows = true;
        } else if in_rows && starts_with_number(line) {
            reader.row(n, line)?;
        } else {
            in_rows = false;
        }
        i += 1;
    }
    let end = lines.last().map(|l| l.0).unwrap_or(1);
    reader.finish_case(end)?;
    if reader.out.is_empty() {
        return Err(file_error(file, "no VSPAERO .history table found (expected an 'Iter Mach AoA Beta CL …' header)"));
    }
    Ok(reader.out)
}

/// The state of a read of a `.history` file: the cases done, and the one being read.
struct HistoryReader<'a> {
    file: &'a str,
    out: Vec<VspaeroTotals>,
    /// The header of the case being read.
    header: Option<CaseHeader>,
    /// Its `Iter …` table.
    table: Option<TotalsTable>,
    /// The line where the case starts.
    case_line: usize,
}

impl HistoryReader<'_> {
    /// A row of the current table (every field a number).
    fn row(&mut self, n: usize, line: &str) -> Result<(), InputError> {
        if let Some(tt) = self.table.as_mut() {
            let f = Fields::whitespace(self.file, n, line);
            f.expect_len(tt.names.len(), &format!("a .history row (header at line {})", tt.names.line))?;
            let v = f.all_numbers(&tt.names.names)?;
            tt.rows.push((n, v));
        }
        Ok(())
    }

    /// The case being read ends before line `end_line`: its converged (last) row becomes a
    /// [`VspaeroTotals`]; a case header without a table is an error.
    fn finish_case(&mut self, end_line: usize) -> Result<(), InputError> {
        let file = self.file;
        let (table, header) = (self.table.take(), self.header.take());
        let Some(t) = table else {
            return match header {
                Some(_) => Err(line_error(
                    file,
                    end_line,
                    format!(
                        "the case at line {} has no 'Iter …' table before this point (file cut short?)",
                        self.case_line
                    ),
                )),
                None => Ok(()),
            };
        };
        let Some(last) = t.rows.last() else {
            return Err(line_error(file, t.names.line, "the 'Iter …' table has no rows"));
        };
        let table_name = "VSPAERO .history";
        self.out.push(VspaeroTotals {
            case_number: self.out.len() + 1,
            header,
            mach: t.value(file, last, &["Mach"], table_name)?,
            aoa_deg: t.value(file, last, &["AoA"], table_name)?,
            beta_deg: t.value(file, last, &["Beta"], table_name)?,
            cl: t.value(file, last, &["CL", "CLtot"], table_name)?,
            cmy: t.optional(last, &["CMy", "CMytot"]),
            line: last.0,
        });
        Ok(())
    }
}

/// Read a `.polar` file: one row per case (formats doc §1.5: 23 columns `Beta Mach AoA Re/1e6
/// CL … CMy …` in 6.x, 48 with `CLtot`/`CMytot` in 7.x after two banner lines).
pub fn read_polar(bytes: &[u8], file: &str) -> Result<Vec<VspaeroTotals>, InputError> {
    let text = decode(bytes);
    let mut table: Option<TotalsTable> = None;
    for (n, line) in numbered_lines(&text) {
        let t = tokens(line);
        if t.first() == Some(&"Beta") && t.contains(&"Mach") {
            if table.is_some() {
                return Err(line_error(file, n, "a second .polar header: expected one table per file"));
            }
            table = Some(TotalsTable { names: ColumnNames::new(totals_names(&t), n), rows: Vec::new() });
        } else if let Some(tt) = table.as_mut() {
            if starts_with_number(line) {
                let f = Fields::whitespace(file, n, line);
                f.expect_len(tt.names.len(), &format!("a .polar row (header at line {})", tt.names.line))?;
                tt.rows.push((n, f.all_numbers(&tt.names.names)?));
            } else if !is_blank(line) {
                return Err(line_error(
                    file,
                    n,
                    format!("expected a row of numbers, found '{}'", shorten(line.trim(), 40)),
                ));
            }
        }
    }
    let t = table.ok_or_else(|| file_error(file, "no VSPAERO .polar header found (expected 'Beta Mach AoA …')"))?;
    if t.rows.is_empty() {
        return Err(line_error(file, t.names.line, "the .polar table has no rows"));
    }
    let mut out = Vec::new();
    for row in &t.rows {
        out.push(VspaeroTotals {
            case_number: out.len() + 1,
            header: None,
            mach: t.value(file, row, &["Mach"], "VSPAERO .polar")?,
            aoa_deg: t.value(file, row, &["AoA"], "VSPAERO .polar")?,
            beta_deg: t.value(file, row, &["Beta"], "VSPAERO .polar")?,
            cl: t.value(file, row, &["CL", "CLtot"], "VSPAERO .polar")?,
            cmy: t.optional(row, &["CMy", "CMytot"]),
            line: row.0,
        });
    }
    Ok(out)
}

/// The totals row for the same (Mach, AoA, β) as `aero` (to the 5 decimals printed), as
/// [`FileTotals`] for a cross-check of the strip integral. The totals are of the whole
/// configuration, so they equal the wing's only when the wing is the only lifting surface.
pub fn matching_totals(aero: &SpanwiseAero, totals: &[VspaeroTotals], what: &str) -> Option<FileTotals> {
    let close = |a: Option<f64>, b: f64| a.is_some_and(|a| (a - b).abs() <= 1e-4);
    totals
        .iter()
        .find(|t| close(aero.mach, t.mach) && close(aero.alpha_deg, t.aoa_deg) && close(aero.beta_deg, t.beta_deg))
        .map(|t| FileTotals {
            cl: t.cl,
            cmy: t.cmy,
            basis: format!(
                "{what} line {}: whole-configuration CL/CMy of case {} (Mach {}, AoA {} deg, beta {} deg)",
                t.line, t.case_number, t.mach, t.aoa_deg, t.beta_deg
            ),
        })
}
