//! Reader for the XFLR5 operating-point export ("Export current OpPoint"), text and CSV.
//!
//! # Source of the format
//! `Miarex::onExportCurPOpp` and `WingOpp::exportWOpp` (XFLR5 v6, `wingopp.cpp`), formats doc §2:
//! - the file is ISO-8859-1 (`°` is the byte 0xB0); it is decoded by
//!   [`crate::input::text::decode`], which accepts any byte;
//! - a preamble: the version line (`xflr5 v6.61`), the plane name, the polar name
//!   (e.g. `T1-88.0 m/s-VLM2`), then `Name = value [unit]` lines (`QInf`, `Alpha`, `Beta`, `CL`,
//!   …; several per line, and `=,` separators in the CSV variant);
//! - per wing (`Main Wing`, `Elevator`, `Fin`, …): the wing name, then the table, whose header
//!   starts with `y-span` (`y-span Chord Ai Cl PCd ICd CmGeom CmAirf@chord/4 XTrtop XTrBot XCP
//!   BM`; `CmAirf` in XFLR5 before 2015), one row per span station, ended by a blank line. The
//!   CSV variant writes the same with `,` separators. Columns are found by name (the `CmAirf`
//!   column by prefix), values split on whitespace or commas, never on fixed widths.
//!
//! # Meaning and units
//! `y-span` and `Chord` are in metres (exportWOpp converts nothing). VLM and panel runs list
//! both halves, −b/2 to +b/2; LLT runs skip the first station. `Cl` is the section lift
//! coefficient, so `l = q·c·Cl` with `q = ½ρ·QInf²`; ρ is a polar setting that the file does not
//! hold, so [`SpanwiseAero::q_pa`] is `None` and [`SpanwiseAero::speed_mps`] carries QInf.
//! `CmAirf@chord/4` is about the quarter chord. XFLR5 writes no reference area: the strips'
//! CL is on the wing's own projected area 2·Σc·Δy.

use super::half_wing::assemble_half_wing;
use super::surfaces::{choose_main_wing, planform_area, vertical_reason, Candidate};
use super::types::{AeroFormat, AeroOptions, CmReference, FileTotals, RawStrip, SpanwiseAero, SurfaceSelector};
use crate::error::InputError;
use crate::input::text::{
    decode, describe_non_number, file_error, is_blank, key_values, line_error, numbered_lines, parse_number,
    starts_with_number, ColumnNames, Fields,
};
use crate::input::units::{si_factor, Dimension};

/// One station row of a wing table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Xflr5Row {
    /// `y-span` \[m\].
    pub y_m: f64,
    /// `Chord` \[m\].
    pub chord_m: f64,
    /// `Cl` [-].
    pub cl: f64,
    /// `CmAirf@chord/4` (or `CmAirf`) [-], about the quarter chord.
    pub cm_quarter_chord: Option<f64>,
    /// 1-based line.
    pub line: usize,
}

/// One wing's table.
#[derive(Debug, Clone, PartialEq)]
pub struct Xflr5Wing {
    /// Wing name as written before the table (`Main Wing`), or empty.
    pub name: String,
    /// Rows in file order.
    pub rows: Vec<Xflr5Row>,
    /// Line of the `y-span` header.
    pub header_line: usize,
}

/// A whole XFLR5 operating-point export.
#[derive(Debug, Clone, PartialEq)]
pub struct Xflr5OpPoint {
    /// File name for messages.
    pub file: String,
    /// `xflr5 v6.61`, if present.
    pub version: Option<String>,
    /// Plane name, if present.
    pub plane_name: Option<String>,
    /// Polar name (XFLR5 default names end in the method: `-LLT`, `-VLM1`, `-VLM2`, `-Panel`).
    pub polar_name: Option<String>,
    /// Free-stream speed QInf [m/s] (converted from the unit written after it).
    pub qinf_mps: Option<f64>,
    /// Angle of attack \[deg\].
    pub alpha_deg: Option<f64>,
    /// Sideslip \[deg\].
    pub beta_deg: Option<f64>,
    /// Plane CL from the preamble, with its line.
    pub cl: Option<(f64, usize)>,
    /// Plane mass \[kg\], when the preamble has a `Mass` line.
    pub mass_kg: Option<f64>,
    /// The wing tables in file order.
    pub wings: Vec<Xflr5Wing>,
}

/// Read an XFLR5 operating-point export (text or CSV; any bytes decode).
pub fn read_xflr5(bytes: &[u8], file: &str) -> Result<Xflr5OpPoint, InputError> {
    read_xflr5_text(&decode(bytes), file)
}

/// Parse XFLR5 operating-point text (see the module doc for the layout).
pub(crate) fn read_xflr5_text(text: &str, file: &str) -> Result<Xflr5OpPoint, InputError> {
    let lines = numbered_lines(text);
    let mut op = Xflr5OpPoint {
        file: file.to_string(),
        version: None,
        plane_name: None,
        polar_name: None,
        qinf_mps: None,
        alpha_deg: None,
        beta_deg: None,
        cl: None,
        mass_kg: None,
        wings: Vec::new(),
    };
    let mut preamble_text: Vec<String> = Vec::new();
    let mut name_candidate = String::new();
    let mut i = 0;
    while let Some(&(n, line)) = lines.get(i) {
        i += 1;
        if is_blank(line) {
            continue;
        }
        let first_field = line.split(|c: char| c == ',' || c.is_whitespace()).find(|s| !s.is_empty()).unwrap_or("");
        if first_field == "y-span" {
            let (wing, next) = read_wing_table(file, &lines, i, n, line, &name_candidate)?;
            op.wings.push(wing);
            i = next;
            name_candidate.clear();
            continue;
        }
        if line.contains('=') {
            if op.wings.is_empty() {
                read_preamble_values(file, n, line, &mut op)?;
            }
            continue;
        }
        let trimmed = line.trim();
        if op.wings.is_empty() && preamble_text.len() < 3 && op.qinf_mps.is_none() && op.cl.is_none() {
            preamble_text.push(trimmed.to_string());
        }
        if !starts_with_number(line) && !trimmed.starts_with("Flap") {
            name_candidate = trimmed.to_string();
        }
    }
    name_from_preamble(&mut op, preamble_text);
    if op.wings.is_empty() {
        return Err(file_error(file, "no XFLR5 wing table found (expected a header line starting with 'y-span')"));
    }
    Ok(op)
}

/// The wing table whose `y-span` header is `header` (line `n`), with its rows from `lines[i]`
/// on, up to a blank line or text. Returns the wing and the index of the line after it.
fn read_wing_table(
    file: &str,
    lines: &[(usize, &str)],
    mut i: usize,
    n: usize,
    header: &str,
    name: &str,
) -> Result<(Xflr5Wing, usize), InputError> {
    let csv = header.contains(',');
    let fields = if csv { Fields::comma(file, n, header) } else { Fields::whitespace(file, n, header) };
    let names = ColumnNames::new(fields.fields.iter().map(|s| s.to_string()).collect(), n);
    let y = names.require(file, &["y-span"], "XFLR5 wing")?;
    let chord = names.require(file, &["Chord"], "XFLR5 wing")?;
    let cl = names.require(file, &["Cl"], "XFLR5 wing")?;
    let cm = names.find_prefix("CmAirf");
    let mut wing = Xflr5Wing { name: name.to_string(), rows: Vec::new(), header_line: n };
    while let Some(&(m, row)) = lines.get(i) {
        if is_blank(row) || !starts_with_number(row) {
            break;
        }
        let f = if csv { Fields::comma(file, m, row) } else { Fields::whitespace(file, m, row) };
        f.expect_len(names.len(), &format!("an XFLR5 wing-table row (header at line {n})"))?;
        let v = f.all_numbers(&names.names)?;
        let get = |k: usize| v.get(k).copied().unwrap_or(f64::NAN);
        wing.rows.push(Xflr5Row {
            y_m: get(y),
            chord_m: get(chord),
            cl: get(cl),
            cm_quarter_chord: cm.map(get),
            line: m,
        });
        i += 1;
    }
    if wing.rows.is_empty() {
        return Err(line_error(file, n, "the wing table under this header has no rows"));
    }
    Ok((wing, i))
}

/// The version, plane and polar names from the first text lines of the preamble.
fn name_from_preamble(op: &mut Xflr5OpPoint, preamble_text: Vec<String>) {
    let mut text_lines = preamble_text.into_iter();
    if let Some(first) = text_lines.next() {
        if first.to_ascii_lowercase().starts_with("xflr5") {
            op.version = Some(first);
            op.plane_name = text_lines.next();
        } else {
            op.plane_name = Some(first);
        }
        op.polar_name = text_lines.next();
    }
}

/// The preamble values wingbox uses; a value that is not a number is an error naming the line.
fn read_preamble_values(file: &str, n: usize, line: &str, op: &mut Xflr5OpPoint) -> Result<(), InputError> {
    for kv in key_values(line) {
        let wanted = matches!(kv.key.as_str(), "QInf" | "Alpha" | "Beta" | "CL" | "Mass");
        if !wanted {
            continue;
        }
        let value = parse_number(&kv.value_text).ok_or_else(|| {
            line_error(
                file,
                n,
                format!("expected a number for '{}', found {}", kv.key, describe_non_number(&kv.value_text)),
            )
        })?;
        let unit = kv.unit.as_deref();
        match kv.key.as_str() {
            "QInf" => {
                let f = si_factor(unit, Dimension::Velocity).map_err(|m| line_error(file, n, format!("QInf: {m}")))?;
                op.qinf_mps = Some(value * f);
            }
            "Mass" => {
                let f = si_factor(unit, Dimension::Mass).map_err(|m| line_error(file, n, format!("Mass: {m}")))?;
                op.mass_kg = Some(value * f);
            }
            "Alpha" => op.alpha_deg = Some(value),
            "Beta" => op.beta_deg = Some(value),
            "CL" => op.cl = Some((value, n)),
            _ => {}
        }
    }
    Ok(())
}

impl Xflr5OpPoint {
    /// The half-wing strips of one wing table ([`SurfaceSelector::MainWing`], the default: the
    /// largest table with both halves that is not a fin, `surfaces.rs`; [`SurfaceSelector::Number`]
    /// counts tables from 1; [`SurfaceSelector::Name`] matches the wing name, case-insensitive).
    pub fn select(&self, options: &AeroOptions) -> Result<SpanwiseAero, InputError> {
        let file = self.file.as_str();
        options.case.pick(file, 1, |_| (self.alpha_deg, None, self.beta_deg), |_| self.describe_case())?;
        let (k, wing, choice) = self.choose_wing(&options.surface)?;
        let raw: Vec<RawStrip> = wing
            .rows
            .iter()
            .map(|r| RawStrip {
                y: r.y_m,
                chord: r.chord_m,
                cl: r.cl,
                cm: r.cm_quarter_chord,
                cz: None,
                width: None,
                line: r.line,
            })
            .collect();
        // XFLR5 lengths are metres: no length scale applies.
        let (half, strips, width_origin) = assemble_half_wing(file, &raw, options.half, 1.0)?;
        let area_half: f64 = strips.iter().map(|s| s.chord_m * s.width_m).sum();
        let file_totals = self.cl.map(|(cl, line)| FileTotals {
            cl,
            cmy: None,
            basis: format!(
                "preamble CL (line {line}) of the whole plane on XFLR5's reference area, which the file does not \
                 hold; the strips' CL is on the wing's own area 2·Σc·Δy = {:.6} m²",
                2.0 * area_half
            ),
        });
        Ok(SpanwiseAero {
            format: AeroFormat::Xflr5OpPoint,
            file: file.to_string(),
            case_description: format!(
                "{}{}",
                self.describe_case(),
                self.qinf_mps.map(|q| format!(", QInf {q} m/s")).unwrap_or_default()
            ),
            surface_description: format!(
                "wing table {} '{}' (header line {}), {}{}",
                k + 1,
                if wing.name.is_empty() { "(unnamed)" } else { wing.name.as_str() },
                wing.header_line,
                half.describe(),
                if choice.is_empty() { String::new() } else { format!("; {choice}") }
            ),
            half,
            q_pa: None,
            speed_mps: self.qinf_mps,
            alpha_deg: self.alpha_deg,
            mach: None,
            beta_deg: self.beta_deg,
            mass_kg: self.mass_kg,
            reference_area_m2: Some(2.0 * area_half),
            reference_chord_m: None,
            reference_span_m: None,
            cm_reference: strips.iter().any(|s| s.cm.is_some()).then_some(CmReference::QuarterChord),
            strips,
            width_origin,
            file_totals,
        })
    }

    /// `the operating point at alpha 4 deg, polar 'T1-88.0 m/s-VLM2'`.
    fn describe_case(&self) -> String {
        format!(
            "the operating point{}{}",
            self.alpha_deg.map(|a| format!(" at alpha {a} deg")).unwrap_or_default(),
            self.polar_name.as_ref().map(|p| format!(", polar '{p}'")).unwrap_or_default()
        )
    }

    /// The wing table `surface` names, with its 0-based index and how the main wing was chosen
    /// when it was; none is an error listing them.
    fn choose_wing(&self, surface: &SurfaceSelector) -> Result<(usize, &Xflr5Wing, String), InputError> {
        let (k, wing, why) = match surface {
            SurfaceSelector::First => (0, self.wings.first(), String::new()),
            SurfaceSelector::Number(k) => {
                let i = usize::try_from(*k).ok().and_then(|k| k.checked_sub(1)).unwrap_or(usize::MAX);
                (i, self.wings.get(i), String::new())
            }
            SurfaceSelector::Name(name) => {
                let want = name.trim().to_lowercase();
                let i = self.wings.iter().position(|w| w.name.trim().to_lowercase() == want);
                (i.unwrap_or(usize::MAX), i.and_then(|i| self.wings.get(i)), String::new())
            }
            SurfaceSelector::MainWing => {
                let candidates: Vec<Candidate> = self.wings.iter().enumerate().map(|(i, w)| w.candidate(i)).collect();
                let (i, why) = choose_main_wing(&self.file, &candidates)?;
                (i, self.wings.get(i), why)
            }
        };
        let wing = wing.ok_or_else(|| {
            let names = self
                .wings
                .iter()
                .enumerate()
                .map(|(i, w)| format!("{} '{}' (line {})", i + 1, w.name, w.header_line))
                .collect::<Vec<_>>()
                .join(", ");
            file_error(&self.file, format!("no such wing table ({surface:?}): the file has {names}"))
        })?;
        Ok((k, wing, why))
    }
}

impl Xflr5Wing {
    /// How the main-wing choice sees this table (`number`, 0-based). XFLR5 writes no z, so a fin
    /// is known by its name (`Fin`, XFLR5's own name for it) or by geometry where its stations
    /// all lie at one span position.
    fn candidate(&self, number: usize) -> Candidate {
        let y: Vec<f64> = self.rows.iter().map(|r| r.y_m).collect();
        let chord: Vec<f64> = self.rows.iter().map(|r| r.chord_m).collect();
        let named_fin = self.name.split_whitespace().any(|w| w.eq_ignore_ascii_case("fin"));
        let vertical = if named_fin {
            Some("XFLR5 names it a fin (the file holds no z to tell)".to_string())
        } else {
            vertical_reason(&y, None, &chord)
        };
        Candidate {
            label: format!(
                "wing table {} '{}'",
                number + 1,
                if self.name.is_empty() { "(unnamed)" } else { self.name.as_str() }
            ),
            name: self.name.clone(),
            area: planform_area(&y, &chord, &vec![None; y.len()]),
            mirrored: y.iter().any(|&v| v > 0.0) && y.iter().any(|&v| v < 0.0),
            vertical,
        }
    }
}
