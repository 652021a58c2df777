//! Reader for AVL strip forces (the `FS` command of `OPER`): every surface, both halves of a
//! `YDUPLICATE` pair, in the 13-column (AVL ≤ 3.36) and 15-column (AVL 3.40) layouts.
//!
//! # Source of the format
//! `SUBROUTINE OUTSTRP` in AVL `aoutput.f` (FORMAT 216/217 in 3.3x; 206/211/214/216/217 in
//! 3.40, as in `joanibal/OptVL`), formats doc §3:
//! - `Surface # n     <name>` opens a surface (a `YDUPLICATE` copy is named `<name> (YDUP)`,
//!   its strips have negative `Yle`); then `Surface area = …` (3.40: `Surface area Ssurf = …`),
//!   `CLsurf = …` referred to Sref, and after `Forces referred to Ssurf, Cave` a second
//!   `CLsurf = …` referred to the surface's own area Ssurf.
//! - `Strip Forces referred to Strip Area, Chord`, then the header and rows
//!   `(2X,I4,11(1X,F8.4),1X,F8.3)` = 13 values `j Yle Chord Area c_cl ai cl_norm cl cd cdv cm_c/4
//!   cm_LE C.P.x/c`, or in 3.40 `(2X,I4,13(1X,F8.4),1X,F8.3)` = 15 values with `Xle` and `Zle`.
//!   The 3.3x header writes `c cl` as two words: they are joined before the columns are mapped
//!   by name. Values are split on whitespace (wide numbers push the columns over); a field of
//!   `*` (Fortran overflow) is an error.
//!
//! # Meaning and units
//! `Yle` is the strip's leading-edge y at its spanwise centre; `Area = WSTRIP·CHORD`, so the
//! strip width is `Area/Chord`. The section lift coefficient is the `cl` column (`CL_LSTRP`,
//! stability axes): it is what AVL sums into `CLsurf` (on the sample, Σ cl·Area/Ssurf =
//! 0.0856706 against `CLsurf = 0.08567`). `c_cl` (`CNC`, chord × cl from the span loading) is
//! kept in [`AvlStrip::c_cl`]; it differs from Chord·cl by 1e-4 relative there (Σ c_cl·Area/
//! (Chord·Ssurf) = 0.0856617) and is used only when a table has no `cl` column. The running
//! lift is `q·c·cl`. `cm_c/4` is about the quarter chord. AVL has no units: lengths are
//! multiplied by [`AeroOptions::length_unit_m`] (default 1, metres).

use super::half_wing::assemble_half_wing;
use super::surfaces::{choose_main_wing, vertical_reason, Candidate};
use super::types::{
    AeroFormat, AeroOptions, CmReference, FileTotals, HalfWing, RawStrip, SpanwiseAero, SurfaceSelector,
};
use crate::error::InputError;
use crate::input::text::{
    decode, describe_non_number, file_error, is_blank, key_values, line_error, numbered_lines, parse_number,
    starts_with_number, tokens, ColumnNames, Fields,
};

/// Which strip-table layout.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AvlLayout {
    /// 13 columns (AVL ≤ 3.36), header `… Area  c cl  ai …`.
    Columns13,
    /// 15 columns (AVL 3.40), header `j Xle Yle Zle Chord Area c_cl …`.
    Columns15,
}

/// One strip row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AvlStrip {
    /// Strip number `j`.
    pub j: i64,
    /// `Yle`.
    pub y_le: f64,
    /// `Zle` (AVL 3.40 only).
    pub z_le: Option<f64>,
    /// `Chord`.
    pub chord: f64,
    /// `Area` = width × chord.
    pub area: f64,
    /// `c_cl` = chord × cl (AVL's `CNC` span loading).
    pub c_cl: f64,
    /// `cl` (stability axes), if the table has it.
    pub cl: Option<f64>,
    /// `cm_c/4`, if the table has it.
    pub cm_quarter_chord: Option<f64>,
    /// `C.P.x/c`; `None` where AVL left it blank (it does when cl = 0 or the centre of
    /// pressure lies outside −1 … 2 chords).
    pub cp_x_c: Option<f64>,
    /// 1-based line.
    pub line: usize,
}

/// One AVL surface.
#[derive(Debug, Clone, PartialEq)]
pub struct AvlSurface {
    /// `Surface # n`.
    pub number: i64,
    /// Name as written (`Wing`, `Main Wing (YDUP)`).
    pub name: String,
    /// Line of `Surface # n`.
    pub line: usize,
    /// Surface area Ssurf (file units²).
    pub area_ssurf: Option<f64>,
    /// `CLsurf` referred to Sref, with its line.
    pub cl_surf_sref: Option<(f64, usize)>,
    /// `CLsurf` referred to Ssurf, with its line.
    pub cl_surf_ssurf: Option<(f64, usize)>,
    /// The table layout.
    pub layout: AvlLayout,
    /// The strips in file order (those that could be read).
    pub strips: Vec<AvlStrip>,
    /// The first strip row of this surface that could not be read: an error only when this
    /// surface is selected, so a damaged fin does not block the wing.
    pub row_error: Option<InputError>,
}

impl AvlSurface {
    /// The name without the ` (YDUP)` suffix of a duplicated copy.
    pub fn base_name(&self) -> &str {
        self.name.trim().trim_end_matches("(YDUP)").trim_end()
    }
    /// True for the `YDUPLICATE` copy.
    pub fn is_ydup(&self) -> bool {
        self.name.trim_end().ends_with("(YDUP)")
    }
}

/// A whole AVL strip-force file.
#[derive(Debug, Clone, PartialEq)]
pub struct AvlStripForces {
    /// File name for messages.
    pub file: String,
    /// `Sref`, `Cref`, `Bref` when printed (AVL 3.40).
    pub sref: Option<f64>,
    /// `Cref`.
    pub cref: Option<f64>,
    /// `Bref`.
    pub bref: Option<f64>,
    /// Surfaces in file order.
    pub surfaces: Vec<AvlSurface>,
}

/// Read an AVL strip-force file.
pub fn read_avl(bytes: &[u8], file: &str) -> Result<AvlStripForces, InputError> {
    read_avl_text(&decode(bytes), file)
}

fn number_of(file: &str, n: usize, key: &str, text: &str) -> Result<f64, InputError> {
    parse_number(text).ok_or_else(|| {
        line_error(file, n, format!("expected a number for '{key}', found {}", describe_non_number(text)))
    })
}

/// Parse AVL strip-force text (see the module doc for the layout).
pub(crate) fn read_avl_text(text: &str, file: &str) -> Result<AvlStripForces, InputError> {
    let lines = numbered_lines(text);
    let mut reader = AvlReader {
        file,
        out: AvlStripForces { file: file.to_string(), sref: None, cref: None, bref: None, surfaces: Vec::new() },
        ssurf_block: false,
        expect_header: false,
        table: None,
    };
    for &(n, line) in &lines {
        reader.line(n, line)?;
    }
    let end = lines.last().map(|l| l.0).unwrap_or(1);
    reader.finish(end)
}

/// The state of a read of an AVL strip-force file, line by line.
struct AvlReader<'a> {
    file: &'a str,
    /// What has been read so far.
    out: AvlStripForces,
    /// After `Forces referred to Ssurf`: a `CLsurf` there is referred to the surface's own area.
    ssurf_block: bool,
    /// After `Strip Forces referred to …`: the next non-blank line is the strip-table header.
    expect_header: bool,
    /// The column names of the strip table whose rows are being read.
    table: Option<ColumnNames>,
}

impl AvlReader<'_> {
    /// Read line `n`: a strip row, a surface, a block or table header, or `key = value` pairs.
    fn line(&mut self, n: usize, line: &str) -> Result<(), InputError> {
        let file = self.file;
        if let Some(names) = self.table.as_ref() {
            if starts_with_number(line) {
                let strip = strip_row(file, names, n, line);
                if let Some(s) = self.out.surfaces.last_mut() {
                    match strip {
                        Ok(strip) => s.strips.push(strip),
                        Err(e) => {
                            s.row_error.get_or_insert(e);
                        }
                    }
                }
                return Ok(());
            }
            self.table = None;
        }
        if is_blank(line) {
            return Ok(());
        }
        let trimmed = line.trim();
        let t = tokens(line);
        if t.first() == Some(&"Surface") && t.get(1) == Some(&"#") {
            return self.start_surface(n, &t);
        }
        if trimmed.starts_with("Forces referred to") {
            self.ssurf_block = trimmed.contains("Ssurf");
            return Ok(());
        }
        if trimmed.starts_with("Strip Forces referred to") {
            if self.out.surfaces.is_empty() {
                return Err(line_error(file, n, "expected a 'Surface # n' line before the strip table"));
            }
            self.expect_header = true;
            return Ok(());
        }
        if self.expect_header {
            self.expect_header = false;
            return self.start_table(n, trimmed, &t);
        }
        if starts_with_number(line) {
            return Err(line_error(
                file,
                n,
                "found a row of numbers outside a strip table: expected 'Strip Forces referred to …' and the 'j …' header before it",
            ));
        }
        if line.contains('=') {
            self.key_values(n, line, trimmed.starts_with("Surface area"))?;
        }
        Ok(())
    }

    /// `Surface # n  name`: the previous surface must be complete; a new one starts.
    fn start_surface(&mut self, n: usize, t: &[&str]) -> Result<(), InputError> {
        self.finish_surface(n)?;
        let number = Fields { file: self.file, line: n, fields: t.to_vec() }.integer(2, "Surface #")?;
        let name = t.get(3..).map(|s| s.join(" ")).unwrap_or_default();
        self.out.surfaces.push(AvlSurface {
            number,
            name,
            line: n,
            area_ssurf: None,
            cl_surf_sref: None,
            cl_surf_ssurf: None,
            layout: AvlLayout::Columns13,
            strips: Vec::new(),
            row_error: None,
        });
        self.ssurf_block = false;
        Ok(())
    }

    /// The strip-table header `j Yle Chord Area c cl …` (or the 15-column `j Xle Yle Zle …`).
    fn start_table(&mut self, n: usize, trimmed: &str, t: &[&str]) -> Result<(), InputError> {
        let file = self.file;
        if t.first() != Some(&"j") {
            return Err(line_error(
                file,
                n,
                format!(
                    "expected the strip-table header 'j Yle Chord Area c cl …', found '{}'",
                    crate::input::text::shorten(trimmed, 50)
                ),
            ));
        }
        let cols = ColumnNames::new(strip_table_names(t), n);
        for need in ["Yle", "Chord", "Area", "c_cl"] {
            cols.require(file, &[need], "AVL strip")?;
        }
        if let Some(s) = self.out.surfaces.last_mut() {
            s.layout = if cols.find(&["Xle"]).is_some() { AvlLayout::Columns15 } else { AvlLayout::Columns13 };
            if !s.strips.is_empty() {
                return Err(line_error(
                    file,
                    n,
                    format!("a second strip table for surface {} (line {})", s.number, s.line),
                ));
            }
        }
        self.table = Some(cols);
        Ok(())
    }

    /// The `key = value` pairs wingbox uses: Sref, Cref, Bref, the surface area, CLsurf.
    fn key_values(&mut self, n: usize, line: &str, is_area_line: bool) -> Result<(), InputError> {
        let file = self.file;
        for kv in key_values(line) {
            match kv.key.as_str() {
                "Sref" => self.out.sref = Some(number_of(file, n, "Sref", &kv.value_text)?),
                "Cref" => self.out.cref = Some(number_of(file, n, "Cref", &kv.value_text)?),
                "Bref" => self.out.bref = Some(number_of(file, n, "Bref", &kv.value_text)?),
                "area" | "Ssurf" if is_area_line => {
                    let v = number_of(file, n, "Surface area", &kv.value_text)?;
                    if let Some(s) = self.out.surfaces.last_mut() {
                        s.area_ssurf.get_or_insert(v);
                    }
                }
                "CLsurf" => {
                    let v = number_of(file, n, "CLsurf", &kv.value_text)?;
                    if let Some(s) = self.out.surfaces.last_mut() {
                        let slot = if self.ssurf_block { &mut s.cl_surf_ssurf } else { &mut s.cl_surf_sref };
                        slot.get_or_insert((v, n));
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// The previous surface must have had a strip table.
    fn finish_surface(&self, at_line: usize) -> Result<(), InputError> {
        match self.out.surfaces.last() {
            Some(s) if s.strips.is_empty() && s.row_error.is_none() => Err(line_error(
                self.file,
                at_line,
                format!("surface {} '{}' (line {}) has no strip rows before this point", s.number, s.name, s.line),
            )),
            _ => Ok(()),
        }
    }

    /// The end of the file at line `end`: the last surface complete, and at least one surface.
    fn finish(self, end: usize) -> Result<AvlStripForces, InputError> {
        if self.expect_header {
            return Err(line_error(self.file, end, "the file ends before the strip-table header (file cut short?)"));
        }
        self.finish_surface(end)?;
        if self.out.surfaces.is_empty() {
            return Err(file_error(self.file, "no AVL surface found (expected 'Surface # n  name' and a strip table)"));
        }
        Ok(self.out)
    }
}

/// The column names of a strip-table header, with the 3.3x two-word `c cl` joined to `c_cl`.
fn strip_table_names(t: &[&str]) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    let mut k = 0;
    while let Some(&tok) = t.get(k) {
        if tok == "c" && t.get(k + 1) == Some(&"cl") {
            names.push("c_cl".to_string());
            k += 2;
        } else {
            names.push(tok.to_string());
            k += 1;
        }
    }
    names
}

/// One strip row of the table whose header is `names`: every field a number, but for a blank
/// `C.P.x/c` where AVL leaves it blank ([`cp_may_be_blank`]).
fn strip_row(file: &str, names: &ColumnNames, n: usize, line: &str) -> Result<AvlStrip, InputError> {
    let f = Fields::whitespace(file, n, line);
    let full = f.expect_len(names.len(), &format!("an AVL strip row (header at line {})", names.line));
    let cp = names.find(&["C.P.x/c"]);
    let blank_cp = full.is_err() && cp.is_some_and(|c| c + 1 == names.len()) && f.len() + 1 == names.len();
    let used: &[String] = if blank_cp { names.names.get(..f.len()).unwrap_or(&[]) } else { &names.names };
    if !blank_cp {
        full.clone()?;
    }
    let v = f.all_numbers(used)?;
    let col = |c: &[&str]| names.find(c).and_then(|i| v.get(i).copied());
    let req = |c: &[&str]| -> Result<f64, InputError> {
        let i = names.require(file, c, "AVL strip")?;
        v.get(i).copied().ok_or_else(|| line_error(file, n, "row too short"))
    };
    let strip = AvlStrip {
        j: f.integer(0, "j")?,
        y_le: req(&["Yle"])?,
        z_le: col(&["Zle"]),
        chord: req(&["Chord"])?,
        area: req(&["Area"])?,
        c_cl: req(&["c_cl"])?,
        cl: col(&["cl"]),
        cm_quarter_chord: col(&["cm_c/4"]),
        cp_x_c: cp.and_then(|i| v.get(i).copied()),
        line: n,
    };
    if blank_cp && !cp_may_be_blank(&strip) {
        // one value short, and not because AVL left C.P.x/c blank: a damaged row
        full?;
    }
    Ok(strip)
}

/// Whether AVL would have left `C.P.x/c` blank on this strip: `OUTSTRP` prints it only when
/// `0.25 − cm_c/4 / cl` lies in (−1, 2), and sets it to 999 when cl = 0 (AVL `aoutput.f`).
/// The row must also hold together (`c_cl` = Chord·cl to the 4 decimals printed), so a row
/// that lost a value in the middle is not taken for one.
fn cp_may_be_blank(s: &AvlStrip) -> bool {
    let (Some(cl), Some(cm)) = (s.cl, s.cm_quarter_chord) else { return false };
    let xcp = if cl != 0.0 { 0.25 - cm / cl } else { 999.0 };
    let outside = !(xcp > -1.0 && xcp < 2.0);
    let consistent = (s.c_cl - s.chord * cl).abs() <= 1e-3 * s.c_cl.abs() + 2e-4 * s.chord.abs().max(1.0);
    outside && consistent
}

impl AvlStripForces {
    /// The half-wing strips of one surface. [`SurfaceSelector::MainWing`] (the default) takes
    /// the largest surface with its mirror half that does not stand vertical (`surfaces.rs`),
    /// with its `(YDUP)` copy; the rows of the surfaces not chosen need not be readable (a
    /// damaged fin row does not block the wing). [`SurfaceSelector::First`] takes surface 1 with its
    /// `(YDUP)` copy; [`SurfaceSelector::Name`] matches the name without ` (YDUP)`, so it takes
    /// both halves; [`SurfaceSelector::Number`] takes that surface only. The file totals are
    /// `CLsurf` referred to Ssurf of the surface that gives the half, with reference area
    /// 2·Ssurf (so `Σ cl·c·Δy / Ssurf` = Σ cl·Area/Ssurf is compared with it).
    pub fn select(&self, options: &AeroOptions) -> Result<SpanwiseAero, InputError> {
        let file = self.file.as_str();
        options.case.pick(file, 1, |_| (None, None, None), |_| "the one case of an AVL FS file".to_string())?;
        let (chosen, choice) = self.choose_surfaces(&options.surface)?;
        let l = options.length_unit_m;
        let raw = raw_strips(file, &chosen)?;
        let (half, strips, width_origin) = assemble_half_wing(file, &raw, options.half, l)?;
        // The surface that holds the chosen half.
        let giving = chosen.iter().find(|s| {
            s.strips.iter().any(|st| if half == HalfWing::Starboard { st.y_le > 0.0 } else { st.y_le < 0.0 })
        });
        let numbers: Vec<String> = chosen.iter().map(|s| format!("{} '{}'", s.number, s.name)).collect();
        Ok(SpanwiseAero {
            format: AeroFormat::AvlStripForces,
            file: file.to_string(),
            case_description: "the one case of the AVL FS output".to_string(),
            surface_description: format!(
                "surface{} {} ({}){}",
                if chosen.len() > 1 { "s" } else { "" },
                numbers.join(", "),
                half.describe(),
                if choice.is_empty() { String::new() } else { format!("; {choice}") }
            ),
            half,
            q_pa: None,
            speed_mps: None,
            alpha_deg: None,
            mach: None,
            beta_deg: None,
            mass_kg: None,
            reference_area_m2: giving.and_then(|s| s.area_ssurf).map(|a| 2.0 * a * l * l),
            reference_chord_m: self.cref.map(|c| c * l),
            reference_span_m: self.bref.map(|b| b * l),
            cm_reference: strips.iter().any(|s| s.cm.is_some()).then_some(CmReference::QuarterChord),
            strips,
            width_origin,
            file_totals: giving.and_then(|s| s.file_totals()),
        })
    }

    /// The surfaces `surface` names (see [`Self::select`]), and how the main wing was chosen
    /// when it was; none is an error listing them all, and a chosen surface with a row that
    /// could not be read is that row's error.
    fn choose_surfaces(&self, surface: &SurfaceSelector) -> Result<(Vec<&AvlSurface>, String), InputError> {
        let (chosen, why): (Vec<&AvlSurface>, String) = match surface {
            SurfaceSelector::First => match self.surfaces.first() {
                Some(s) => (self.by_base(s.base_name()), String::new()),
                None => (Vec::new(), String::new()),
            },
            SurfaceSelector::Number(k) => (self.surfaces.iter().filter(|s| s.number == *k).collect(), String::new()),
            SurfaceSelector::Name(name) => (self.by_base(name), String::new()),
            SurfaceSelector::MainWing => {
                let groups = self.groups();
                let candidates: Vec<Candidate> = groups.iter().map(|g| group_candidate(g)).collect();
                let (i, why) = choose_main_wing(&self.file, &candidates)?;
                (groups.into_iter().nth(i).unwrap_or_default(), why)
            }
        };
        if chosen.is_empty() {
            let list = self
                .surfaces
                .iter()
                .map(|s| format!("{} '{}' (line {})", s.number, s.name, s.line))
                .collect::<Vec<_>>()
                .join(", ");
            return Err(file_error(&self.file, format!("no such surface ({surface:?}): the file has {list}")));
        }
        if let Some(e) = chosen.iter().find_map(|s| s.row_error.clone()) {
            return Err(e);
        }
        Ok((chosen, why))
    }

    /// Every surface whose name without ` (YDUP)` is `base` (case-insensitive): a surface and
    /// its `YDUPLICATE` copy.
    fn by_base(&self, base: &str) -> Vec<&AvlSurface> {
        let want = base.trim().to_lowercase();
        self.surfaces.iter().filter(|s| s.base_name().to_lowercase() == want).collect()
    }

    /// The surfaces grouped as AVL writes them: each with its `(YDUP)` copy, in file order.
    fn groups(&self) -> Vec<Vec<&AvlSurface>> {
        let mut out: Vec<Vec<&AvlSurface>> = Vec::new();
        for s in &self.surfaces {
            if !out.iter().any(|g| g.first().is_some_and(|f| f.base_name().eq_ignore_ascii_case(s.base_name()))) {
                out.push(self.by_base(s.base_name()));
            }
        }
        out
    }
}

/// How the main-wing choice sees a surface and its `YDUPLICATE` copy: the area is the sum of
/// their `Surface area` lines (Σ strip areas where a surface has none), so a surface whose rows
/// could not all be read is still ranked (and, if chosen, its row error reported).
fn group_candidate(group: &[&AvlSurface]) -> Candidate {
    let strips: Vec<&AvlStrip> = group.iter().flat_map(|s| s.strips.iter()).collect();
    let y: Vec<f64> = strips.iter().map(|s| s.y_le).collect();
    let z: Option<Vec<f64>> = strips.iter().map(|s| s.z_le).collect();
    let chord: Vec<f64> = strips.iter().map(|s| s.chord).collect();
    let area =
        group.iter().map(|s| s.area_ssurf.unwrap_or_else(|| s.strips.iter().map(|st| st.area).sum())).sum::<f64>();
    let labels: Vec<String> = group.iter().map(|s| format!("{} '{}'", s.number, s.name)).collect();
    Candidate {
        label: format!("surface{} {}", if group.len() > 1 { "s" } else { "" }, labels.join(", ")),
        name: group.first().map(|s| s.base_name().to_string()).unwrap_or_default(),
        area,
        mirrored: group.iter().any(|s| s.is_ydup()) || (y.iter().any(|&v| v > 0.0) && y.iter().any(|&v| v < 0.0)),
        vertical: vertical_reason(&y, z.as_deref(), &chord),
    }
}

impl AvlSurface {
    /// `CLsurf` referred to Ssurf as the file totals of the half this surface gives.
    fn file_totals(&self) -> Option<FileTotals> {
        self.cl_surf_ssurf.map(|(cl, line)| FileTotals {
            cl,
            cmy: None,
            basis: format!(
                "CLsurf referred to Ssurf of surface {} '{}' (line {line}); reference area 2·Ssurf, so CL from \
                 strips = Σ cl·Area / Ssurf",
                self.number, self.name
            ),
        })
    }
}

/// The strips of the chosen surfaces as raw strips: cl (or c_cl/Chord), width Area/Chord.
fn raw_strips(file: &str, chosen: &[&AvlSurface]) -> Result<Vec<RawStrip>, InputError> {
    let mut raw = Vec::new();
    for s in chosen {
        for st in &s.strips {
            if st.chord.is_nan() || st.chord <= 0.0 {
                return Err(line_error(file, st.line, format!("expected a chord > 0, found {}", st.chord)));
            }
            raw.push(RawStrip {
                y: st.y_le,
                chord: st.chord,
                cl: st.cl.unwrap_or(st.c_cl / st.chord),
                cm: st.cm_quarter_chord,
                cz: None,
                width: Some(st.area / st.chord),
                line: st.line,
            });
        }
    }
    Ok(raw)
}
