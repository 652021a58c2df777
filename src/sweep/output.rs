//! Sweep outputs: the definition line that names a sweep, one row per variant as CSV (streamed)
//! or as a workbook (with a scatter chart of mass against the first varied parameter and the
//! lightest variant with every margin ≥ 0 marked), and the merge of the CSV files of shards.
//!
//! A CSV file starts with the definition line `# wingbox sweep v1 | input … | vary … | variants
//! N | …`, then, for a shard, `# shard K/N`, then the header row and the rows. Numbers are
//! written in the shortest form that reads back to the same f64, so files compare byte for
//! byte.

use std::io::{BufRead, Write};

use rust_xlsxwriter::{
    Chart, ChartMarker, ChartMarkerType, ChartSolidFill, ChartType, Format, Note, Workbook, Worksheet, XlsxError,
};

use crate::analysis::iterate::IterationSettings;
use crate::report::csv_safe;
use crate::sweep::eval::{Evaluator, Row};
use crate::sweep::run::{RowSink, Shard};
use crate::sweep::spec::{SweepSpec, VaryValue};
use crate::sweep::SweepError;

/// Start of the definition line.
pub const DEFINITION_PREFIX: &str = "# wingbox sweep v1";
/// Start of the shard line.
pub const SHARD_PREFIX: &str = "# shard ";
/// Most rows of a workbook output (Excel holds 1 048 576 rows per sheet).
pub const MAX_XLSX_ROWS: u64 = 1_000_000;

/// The result columns after the varied parameters: header and meaning.
pub const RESULT_COLUMNS: [(&str, &str); 13] = [
    ("upper_cover [kg]", "Upper cover (skin and its stringers) of one half wing"),
    ("lower_cover [kg]", "Lower cover (skin and its stringers) of one half wing"),
    ("webs [kg]", "Front and rear spar webs of one half wing"),
    ("ribs [kg]", "Ribs of one half wing"),
    ("half_wing [kg]", "Wing box of one half wing: covers + webs + ribs"),
    ("wing [kg]", "Wing box of both wings (2 × half_wing)"),
    ("wing_factored [kg]", "Wing box of both wings with the non-optimum mass factors of each component (mass_factor_covers, _webs, _ribs)"),
    ("ms_min [-]", "Smallest margin of safety MS = allowable/applied − 1 over every component, station and criterion of the sized box"),
    ("ms_min_criterion", "Criterion of the smallest margin"),
    ("ms_min_case", "Load case of the smallest margin"),
    ("ms_min_component", "Component of the smallest margin: skin_upper, skin_lower, web_front, web_rear or rib"),
    ("ms_min_y [m]", "Station of the smallest margin"),
    ("error", "Why the variant could not be sized (empty when sized)"),
];

/// The columns of `--iterate`, before `error`.
pub const ITERATION_COLUMNS: [(&str, &str); 2] = [
    ("iterations", "Sizings of the loads ↔ mass iteration"),
    ("converged", "Whether the wing mass settled within the tolerance (true/false)"),
];

/// Every result column of a sweep (with the iteration columns when it iterates).
pub fn result_columns(iterating: bool) -> Vec<(&'static str, &'static str)> {
    let mut c: Vec<(&str, &str)> = RESULT_COLUMNS[..RESULT_COLUMNS.len() - 1].to_vec();
    if iterating {
        c.extend(ITERATION_COLUMNS);
    }
    c.push(RESULT_COLUMNS[RESULT_COLUMNS.len() - 1]);
    c
}

/// FNV-1a, 64 bit: the fingerprint of the input bytes in the definition line.
pub use crate::input::fingerprint::{fnv1a64, FNV_OFFSET};

/// The definition line of a sweep of `spec` over the input named `input` with fingerprint
/// `fingerprint` (and the iteration settings, when it iterates). It holds no comma, double
/// quote or control character (in the input name and the `--vary` texts they become `;`, `'`
/// and `_`), so a spreadsheet reads it as one cell beginning with `#`, never a formula.
pub fn definition_line(input: &str, fingerprint: u64, spec: &SweepSpec, iterate: Option<IterationSettings>) -> String {
    let plain = |t: &str| -> String {
        t.chars()
            .map(|c| match c {
                ',' => ';',
                '"' => '\'',
                c if c.is_control() => '_',
                c => c,
            })
            .collect()
    };
    let input = plain(input);
    let varies: Vec<String> = spec.varies.iter().map(|v| format!("vary {}", plain(&v.text))).collect();
    let it =
        iterate.map(|s| format!(" | iterate tolerance {} max {}", s.tolerance, s.max_iterations)).unwrap_or_default();
    format!(
        "{DEFINITION_PREFIX} | input {input} fnv1a64:{fingerprint:016x} | {}{it} | variants {} | order: the last --vary varies fastest",
        varies.join(" | "),
        spec.total
    )
}

/// The shard line.
pub fn shard_line(shard: Shard) -> String {
    format!("{SHARD_PREFIX}{}/{}", shard.index, shard.count)
}

/// The header row.
pub fn header(spec: &SweepSpec, iterating: bool) -> Vec<String> {
    let mut h = vec!["variant".to_string()];
    h.extend(spec.varies.iter().map(|v| v.header()));
    h.extend(result_columns(iterating).iter().map(|c| c.0.to_string()));
    h
}

/// The fields of a row as CSV text.
pub fn csv_fields(eval: &Evaluator, row: &Row) -> Vec<String> {
    let spec = &eval.spec;
    let iterating = eval.iterate.is_some();
    let mut f = vec![row.variant.to_string()];
    let digits = spec.digits(row.variant);
    for (v, d) in spec.varies.iter().zip(&digits) {
        f.push(match v.value(*d) {
            VaryValue::Number(x) => x.to_string(),
            VaryValue::Name(n) => n.to_string(),
        });
    }
    match &row.result {
        Ok(o) => {
            for x in [
                o.upper_cover_kg,
                o.lower_cover_kg,
                o.webs_kg,
                o.ribs_kg,
                o.half_wing_kg,
                o.wing_kg,
                o.factored_wing_kg,
            ] {
                f.push(x.to_string());
            }
            match &o.min_margin {
                Some(m) => {
                    f.push(m.value.to_string());
                    f.push(m.criterion.key().to_string());
                    f.push(m.case.clone().unwrap_or_default());
                    f.push(m.component.to_string());
                    f.push(m.y_m.to_string());
                }
                None => f.extend(std::iter::repeat_n(String::new(), 5)),
            }
            if iterating {
                let (n, c) = o.iteration.unwrap_or((0, false));
                f.push(n.to_string());
                f.push(c.to_string());
            }
            f.push(String::new());
        }
        Err(e) => {
            f.extend(std::iter::repeat_n(String::new(), result_columns(iterating).len() - 1));
            f.push(e.clone());
        }
    }
    f
}

fn io(e: impl std::fmt::Display) -> SweepError {
    SweepError::Output(e.to_string())
}

/// Rows as CSV, streamed to a writer; every text cell guarded against formula injection
/// (`report::csv_safe`).
pub struct CsvSink<W: Write> {
    out: W,
}

impl<W: Write> CsvSink<W> {
    /// Write the definition line, the shard line (for a shard) and the header.
    pub fn new(mut out: W, definition: &str, shard: Option<Shard>, eval: &Evaluator) -> Result<CsvSink<W>, SweepError> {
        writeln!(out, "{definition}").map_err(io)?;
        if let Some(s) = shard {
            writeln!(out, "{}", shard_line(s)).map_err(io)?;
        }
        out.write_all(csv_safe::record(&header(&eval.spec, eval.iterate.is_some())).as_bytes()).map_err(io)?;
        Ok(CsvSink { out })
    }

    /// Flush and give back the writer.
    pub fn finish(mut self) -> Result<W, SweepError> {
        self.out.flush().map_err(io)?;
        Ok(self.out)
    }
}

impl<W: Write> RowSink for CsvSink<W> {
    fn row(&mut self, eval: &Evaluator, row: &Row) -> Result<(), SweepError> {
        self.out.write_all(csv_safe::record(&csv_fields(eval, row)).as_bytes()).map_err(io)
    }
}

/// Rows as a workbook: sheet `Sweep` (one row per variant), `Chart` (wing-box mass against the
/// first varied parameter, the lightest variant with every margin ≥ 0 as its own series) and
/// `Definition`.
pub struct XlsxSink {
    sheet: Worksheet,
    definition: String,
    shard: Option<Shard>,
    next_row: u32,
    lightest: Option<(u32, Row, f64)>,
    /// (variant, wing box both wings \[kg\], every margin ≥ 0) of each sized row, for the
    /// per-category chart.
    points: Vec<(u64, f64, bool)>,
    formats: XlsxFormats,
}

struct XlsxFormats {
    header: Format,
    mass: Format,
    margin: Format,
    length: Format,
    bold: Format,
    bold_mass: Format,
    bold_margin: Format,
    bold_length: Format,
}

impl XlsxSink {
    /// A workbook for the rows of `spec`.
    pub fn new(definition: &str, shard: Option<Shard>, eval: &Evaluator) -> Result<XlsxSink, SweepError> {
        let spec = &eval.spec;
        let header = Format::new()
            .set_bold()
            .set_background_color("#DDEBF7")
            .set_border_bottom(rust_xlsxwriter::FormatBorder::Thin);
        let mass = Format::new().set_num_format("0.0");
        let margin = Format::new().set_num_format("0.000;[Red]-0.000");
        let length = Format::new().set_num_format("0.000");
        let formats = XlsxFormats {
            bold: Format::new().set_bold(),
            bold_mass: mass.clone().set_bold(),
            bold_margin: margin.clone().set_bold(),
            bold_length: length.clone().set_bold(),
            header,
            mass,
            margin,
            length,
        };
        let mut sheet = Worksheet::new();
        sheet.set_name("Sweep").map_err(io)?;
        let mut notes: Vec<(String, String)> = vec![(
            "variant".into(),
            "Variant index in the full factorial (0-based; the last --vary varies fastest)".into(),
        )];
        for v in &spec.varies {
            notes.push((v.header(), format!("Varied Aircraft parameter {} ({})", v.key, v.text)));
        }
        notes.extend(result_columns(eval.iterate.is_some()).iter().map(|(h, n)| (h.to_string(), n.to_string())));
        for (c, (h, n)) in notes.iter().enumerate() {
            let c = c as u16;
            sheet.write_string_with_format(0, c, h, &formats.header).map_err(io)?;
            sheet.insert_note(0, c, &Note::new(n).set_author("wingbox")).map_err(io)?;
            sheet.set_column_width(c, (h.len() as f64 + 2.0).max(10.0)).map_err(io)?;
        }
        sheet.set_freeze_panes(1, 0).map_err(io)?;
        Ok(XlsxSink {
            sheet,
            definition: definition.to_string(),
            shard,
            next_row: 1,
            lightest: None,
            points: Vec::new(),
            formats,
        })
    }

    fn write_row(&mut self, eval: &Evaluator, r: u32, row: &Row, bold: bool) -> Result<(), XlsxError> {
        let spec = &eval.spec;
        let iterating = eval.iterate.is_some();
        let f = &self.formats;
        let (plain, mass, margin, length) = if bold {
            (Some(&f.bold), &f.bold_mass, &f.bold_margin, &f.bold_length)
        } else {
            (None, &f.mass, &f.margin, &f.length)
        };
        let ws = &mut self.sheet;
        let num = |ws: &mut Worksheet, c: u16, x: f64, fmt: Option<&Format>| -> Result<(), XlsxError> {
            match fmt {
                Some(fm) => ws.write_number_with_format(r, c, x, fm).map(|_| ()),
                None => ws.write_number(r, c, x).map(|_| ()),
            }
        };
        let text = |ws: &mut Worksheet, c: u16, s: &str| -> Result<(), XlsxError> {
            match plain {
                Some(fm) => ws.write_string_with_format(r, c, s, fm).map(|_| ()),
                None => ws.write_string(r, c, s).map(|_| ()),
            }
        };
        num(ws, 0, row.variant as f64, plain)?;
        let digits = spec.digits(row.variant);
        for (i, (v, d)) in spec.varies.iter().zip(&digits).enumerate() {
            let c = 1 + i as u16;
            match v.value(*d) {
                VaryValue::Number(x) => num(ws, c, x, plain)?,
                VaryValue::Name(n) => text(ws, c, n)?,
            }
        }
        let c0 = 1 + spec.varies.len() as u16;
        let error_col = c0 + result_columns(iterating).len() as u16 - 1;
        match &row.result {
            Ok(o) => {
                let masses = [
                    o.upper_cover_kg,
                    o.lower_cover_kg,
                    o.webs_kg,
                    o.ribs_kg,
                    o.half_wing_kg,
                    o.wing_kg,
                    o.factored_wing_kg,
                ];
                for (i, x) in masses.into_iter().enumerate() {
                    num(ws, c0 + i as u16, x, Some(mass))?;
                }
                if let Some(m) = &o.min_margin {
                    num(ws, c0 + 7, m.value, Some(margin))?;
                    text(ws, c0 + 8, m.criterion.key())?;
                    text(ws, c0 + 9, m.case.as_deref().unwrap_or(""))?;
                    text(ws, c0 + 10, m.component)?;
                    num(ws, c0 + 11, m.y_m, Some(length))?;
                }
                if let (true, Some((n, c))) = (iterating, o.iteration) {
                    num(ws, c0 + 12, n as f64, plain)?;
                    text(ws, c0 + 13, if c { "true" } else { "false" })?;
                }
            }
            Err(e) => text(ws, error_col, e)?,
        }
        Ok(())
    }

    /// The workbook bytes: mark the lightest feasible row, add the chart and the definition.
    pub fn finish(mut self, eval: &Evaluator) -> Result<Vec<u8>, SweepError> {
        let spec = &eval.spec;
        let last = self.next_row - 1;
        let c0 = 1 + spec.varies.len() as u16;
        let wing_col = c0 + 5;
        let n_cols = c0 + result_columns(eval.iterate.is_some()).len() as u16;
        if last >= 1 {
            self.sheet.autofilter(0, 0, last, n_cols - 1).map_err(io)?;
        }
        let lightest = self.lightest.take();
        if let Some((r, row, w)) = &lightest {
            self.write_row(eval, *r, row, true).map_err(io)?;
            let note = format!(
                "Lightest variant with every margin ≥ 0: variant {}, wing box {w:.1} kg (both wings)",
                row.variant
            );
            self.sheet.insert_note(*r, wing_col, &Note::new(&note).set_author("wingbox")).map_err(io)?;
        }
        let mut wb = Workbook::new();
        wb.set_properties(&crate::report::workbook::fixed_properties("wingbox sweep").map_err(io)?);
        let first = &spec.varies[0];
        let x_col: u16 = if matches!(first.kind, crate::sweep::spec::KeyKind::Number(_)) { 1 } else { 0 };
        let x_name = if x_col == 1 { first.header() } else { "variant".to_string() };
        let mut chart = Chart::new(ChartType::Scatter);
        chart.title().set_name(&format!("Wing-box mass against {x_name}"));
        chart.x_axis().set_name(&x_name);
        chart.y_axis().set_name("wing box, both wings [kg]");
        chart.set_width(900).set_height(560);
        if last >= 1 {
            chart
                .add_series()
                .set_name("variants")
                .set_categories(("Sweep", 1, x_col, last, x_col))
                .set_values(("Sweep", 1, wing_col, last, wing_col))
                .set_marker(ChartMarker::new().set_type(ChartMarkerType::Circle).set_size(5));
        }
        if let Some((r, ..)) = &lightest {
            chart
                .add_series()
                .set_name("lightest with every MS ≥ 0")
                .set_categories(("Sweep", *r, x_col, *r, x_col))
                .set_values(("Sweep", *r, wing_col, *r, wing_col))
                .set_marker(ChartMarker::new().set_type(ChartMarkerType::Diamond).set_size(11).set_format(
                    rust_xlsxwriter::ChartFormat::new().set_solid_fill(ChartSolidFill::new().set_color("#C00000")),
                ));
        }
        let mut chart_sheet = Worksheet::new();
        chart_sheet.set_name("Chart").map_err(io)?;
        if let Some(by_category) = category_chart(&mut chart_sheet, spec, &self.points).map_err(io)? {
            chart = by_category;
        }
        chart_sheet.insert_chart(1, 1, &chart).map_err(io)?;
        let mut def = Worksheet::new();
        def.set_name("Definition").map_err(io)?;
        def.write_string_with_format(0, 0, "wingbox sweep", &self.formats.bold).map_err(io)?;
        def.write_string(1, 0, &self.definition).map_err(io)?;
        let mut r = 2;
        if let Some(s) = self.shard {
            def.write_string(r, 0, shard_line(s)).map_err(io)?;
            r += 1;
        }
        r += 1;
        let lightest_text = match &lightest {
            Some((_, row, w)) => format!(
                "lightest variant with every margin ≥ 0: variant {} ({w:.1} kg, both wings), bold in sheet Sweep",
                row.variant
            ),
            None => "no variant has every margin ≥ 0".into(),
        };
        def.write_string(r, 0, &lightest_text).map_err(io)?;
        r += 2;
        def.write_string_with_format(r, 0, "column", &self.formats.header).map_err(io)?;
        def.write_string_with_format(r, 1, "meaning", &self.formats.header).map_err(io)?;
        let mut columns: Vec<(String, String)> = vec![("variant".into(), "variant index (0-based)".into())];
        columns.extend(spec.varies.iter().map(|v| (v.header(), format!("varied: {}", v.text))));
        columns.extend(result_columns(eval.iterate.is_some()).iter().map(|(h, n)| (h.to_string(), n.to_string())));
        for (i, (h, n)) in columns.iter().enumerate() {
            def.write_string(r + 1 + i as u32, 0, h).map_err(io)?;
            def.write_string(r + 1 + i as u32, 1, n).map_err(io)?;
        }
        def.set_column_width(0, 24).map_err(io)?;
        def.set_column_width(1, 100).map_err(io)?;
        use crate::report::sheet::print_setup;
        print_setup(&mut self.sheet, Some((0, 0)), 1, true).map_err(io)?;
        print_setup(&mut chart_sheet, None, 1, true).map_err(io)?;
        chart_sheet.set_print_fit_to_pages(1, 1);
        print_setup(&mut def, None, 1, false).map_err(io)?;
        wb.push_worksheet(self.sheet);
        wb.push_worksheet(chart_sheet);
        wb.push_worksheet(def);
        wb.save_to_buffer().map_err(io)
    }
}

/// First column of the chart data a per-category chart writes on the Chart sheet (right of
/// the chart).
const CHART_DATA_COL: u16 = 18;

/// With a categorical varied parameter (a material): the chart of wing-box mass against the
/// first numeric varied parameter (else the variant) with one series per value of the first
/// categorical one, and per series its lightest variant with every margin ≥ 0 marked; the
/// series' points are written as a table on `ws` (x, mass per value), since a series needs
/// contiguous cells. None without a categorical parameter or sized rows.
fn category_chart(
    ws: &mut Worksheet,
    spec: &SweepSpec,
    points: &[(u64, f64, bool)],
) -> Result<Option<Chart>, XlsxError> {
    use crate::sweep::spec::KeyKind;
    let Some(ci) = spec.varies.iter().position(|v| !matches!(v.kind, KeyKind::Number(_))) else { return Ok(None) };
    if points.is_empty() {
        return Ok(None);
    }
    let xi = spec.varies.iter().position(|v| matches!(v.kind, KeyKind::Number(_)));
    let x_name = xi.map_or("variant".to_string(), |i| spec.varies[i].header());
    let cat = &spec.varies[ci];
    let mut chart = Chart::new(ChartType::Scatter);
    chart.title().set_name(&format!("Wing-box mass against {x_name}, per {}", cat.key));
    chart.x_axis().set_name(&x_name);
    chart.y_axis().set_name("wing box, both wings [kg]");
    chart.set_width(900).set_height(560);
    let bold = Format::new().set_bold();
    ws.write_string_with_format(0, CHART_DATA_COL, "chart data: per value of the categorical parameter", &bold)?;
    for k in 0..cat.len() {
        let name = match cat.value(k) {
            VaryValue::Name(n) => n.to_string(),
            VaryValue::Number(x) => format!("{x}"),
        };
        let rows: Vec<(f64, f64, bool)> = points
            .iter()
            .filter_map(|&(variant, kg, ok)| {
                let d = spec.digits(variant);
                (d[ci] == k).then(|| {
                    let x = match xi.map(|i| spec.varies[i].value(d[i])) {
                        Some(VaryValue::Number(x)) => x,
                        _ => variant as f64,
                    };
                    (x, kg, ok)
                })
            })
            .collect();
        if rows.is_empty() {
            continue;
        }
        let (cx, cm) = (CHART_DATA_COL + 3 * k as u16, CHART_DATA_COL + 3 * k as u16 + 1);
        ws.write_string_with_format(1, cx, &x_name, &bold)?;
        ws.write_string_with_format(1, cm, format!("{name}: wing box [kg]"), &bold)?;
        for (i, (x, kg, _)) in rows.iter().enumerate() {
            ws.write_number(2 + i as u32, cx, *x)?;
            ws.write_number(2 + i as u32, cm, *kg)?;
        }
        let last = 1 + rows.len() as u32;
        chart
            .add_series()
            .set_name(&name)
            .set_categories(("Chart", 2, cx, last, cx))
            .set_values(("Chart", 2, cm, last, cm))
            .set_marker(ChartMarker::new().set_type(ChartMarkerType::Circle).set_size(5));
        let lightest = rows.iter().enumerate().filter(|(_, r)| r.2).min_by(|a, b| a.1 .1.total_cmp(&b.1 .1));
        if let Some((i, _)) = lightest {
            let r = 2 + i as u32;
            chart
                .add_series()
                .set_name(&format!("{name}: lightest with every MS ≥ 0"))
                .set_categories(("Chart", r, cx, r, cx))
                .set_values(("Chart", r, cm, r, cm))
                .set_marker(ChartMarker::new().set_type(ChartMarkerType::Diamond).set_size(11));
        }
    }
    Ok(Some(chart))
}

impl RowSink for XlsxSink {
    fn row(&mut self, eval: &Evaluator, row: &Row) -> Result<(), SweepError> {
        if self.next_row as u64 > MAX_XLSX_ROWS {
            return Err(SweepError::Output(format!(
                "a workbook holds at most {MAX_XLSX_ROWS} rows: write CSV instead"
            )));
        }
        let r = self.next_row;
        self.write_row(eval, r, row, false).map_err(io)?;
        if let Ok(o) = &row.result {
            self.points.push((row.variant, o.wing_kg, o.feasible()));
            if o.feasible() && self.lightest.as_ref().is_none_or(|(_, _, w)| o.wing_kg < *w) {
                self.lightest = Some((r, row.clone(), o.wing_kg));
            }
        }
        self.next_row += 1;
        Ok(())
    }
}

/// One CSV file of a sweep: its name, definition, shard and the reader at its header row.
struct ShardFile<R: BufRead> {
    name: String,
    definition: String,
    shard: Option<Shard>,
    reader: csv::Reader<R>,
}

fn read_comment_lines<R: BufRead>(name: &str, mut r: R) -> Result<ShardFile<R>, SweepError> {
    let bad = |m: String| SweepError::Merge(format!("{name}: {m}"));
    let mut line = String::new();
    r.read_line(&mut line).map_err(|e| bad(e.to_string()))?;
    let definition = line.trim_end_matches(['\n', '\r']).to_string();
    if !definition.starts_with(DEFINITION_PREFIX) {
        return Err(bad(format!("not a wingbox sweep CSV: the first line should start with '{DEFINITION_PREFIX}'")));
    }
    let mut shard = None;
    if r.fill_buf().map_err(|e| bad(e.to_string()))?.starts_with(SHARD_PREFIX.as_bytes()) {
        line.clear();
        r.read_line(&mut line).map_err(|e| bad(e.to_string()))?;
        let text = line.trim_end_matches(['\n', '\r']).trim_start_matches(SHARD_PREFIX);
        shard = Some(Shard::parse(text).map_err(|_| bad(format!("malformed shard line '{}'", line.trim_end())))?);
    }
    Ok(ShardFile { name: name.to_string(), definition, shard, reader: csv::Reader::from_reader(r) })
}

/// The number of variants named in a definition line.
fn total_of(definition: &str) -> Option<u64> {
    definition.split(" | ").find_map(|p| p.strip_prefix("variants ")).and_then(|n| n.trim().parse().ok())
}

/// Join the CSV files of the shards `K/N`, K = 0…N−1, of one sweep into `out`, in variant
/// order, as the unsharded sweep writes it. The files must carry the same definition line and
/// header, and between them every shard exactly once, each with exactly its variants.
pub fn merge<R: BufRead, W: Write>(inputs: Vec<(String, R)>, mut out: W) -> Result<u64, SweepError> {
    if inputs.is_empty() {
        return Err(SweepError::Usage("--merge needs the CSV files of the shards".into()));
    }
    let mut files: Vec<ShardFile<R>> =
        inputs.into_iter().map(|(n, r)| read_comment_lines(&n, r)).collect::<Result<_, _>>()?;
    let first = &files[0];
    for f in &files[1..] {
        if f.definition != first.definition {
            return Err(SweepError::Merge(format!(
                "{} and {} are not shards of the same sweep (their definition lines differ):\n  {}\n  {}",
                first.name, f.name, first.definition, f.definition
            )));
        }
    }
    let total = total_of(&first.definition)
        .ok_or_else(|| SweepError::Merge(format!("{}: no 'variants N' in the definition line", first.name)))?;
    let n = match files.iter().map(|f| f.shard).collect::<Vec<_>>().as_slice() {
        [None] => 1,
        list => {
            let Some(n) = list.first().copied().flatten().map(|s| s.count) else {
                return Err(SweepError::Merge(format!("{} is not a shard (no '# shard K/N' line)", files[0].name)));
            };
            for (f, s) in files.iter().zip(list) {
                match s {
                    None => {
                        return Err(SweepError::Merge(format!("{} is not a shard (no '# shard K/N' line)", f.name)))
                    }
                    Some(s) if s.count != n => {
                        return Err(SweepError::Merge(format!(
                            "{} is shard {}/{}, but {} is of {n} shards",
                            f.name, s.index, s.count, files[0].name
                        )))
                    }
                    _ => {}
                }
            }
            n
        }
    };
    let mut by_index: Vec<Option<usize>> = vec![None; n as usize];
    for (i, f) in files.iter().enumerate() {
        let k = f.shard.map_or(0, |s| s.index) as usize;
        if let Some(j) = by_index[k] {
            return Err(SweepError::Merge(format!("{} and {} are both shard {k}/{n}", files[j].name, f.name)));
        }
        by_index[k] = Some(i);
    }
    let missing: Vec<String> = (0..n).filter(|&k| by_index[k as usize].is_none()).map(|k| format!("{k}/{n}")).collect();
    if !missing.is_empty() {
        return Err(SweepError::Merge(format!(
            "the shards are not complete: missing {}",
            crate::error::cut_list(&missing)
        )));
    }
    let name0 = files[0].name.clone();
    let header = files[0].reader.byte_headers().map_err(|e| SweepError::Merge(format!("{name0}: {e}")))?.clone();
    for f in files.iter_mut() {
        let h = f.reader.byte_headers().map_err(|e| SweepError::Merge(format!("{}: {e}", f.name)))?;
        if *h != header {
            return Err(SweepError::Merge(format!("{}: the header row differs from that of the other shards", f.name)));
        }
    }
    writeln!(out, "{}", files[0].definition).map_err(io)?;
    let text =
        |r: &csv::ByteRecord| -> Vec<String> { r.iter().map(|f| String::from_utf8_lossy(f).into_owned()).collect() };
    out.write_all(csv_safe::record(&text(&header)).as_bytes()).map_err(io)?;
    let order: Vec<usize> = by_index
        .into_iter()
        .map(|i| i.expect("every shard index is present: the missing ones were refused above"))
        .collect();
    let mut rec = csv::ByteRecord::new();
    for i in 0..total {
        let f = &mut files[order[(i % n) as usize]];
        let more = f.reader.read_byte_record(&mut rec).map_err(|e| SweepError::Merge(format!("{}: {e}", f.name)))?;
        if !more {
            return Err(SweepError::Merge(format!("{} ends before variant {i}: the shard is incomplete", f.name)));
        }
        if rec.get(0) != Some(i.to_string().as_bytes()) {
            return Err(SweepError::Merge(format!(
                "{}: expected variant {i}, found '{}'",
                f.name,
                String::from_utf8_lossy(rec.get(0).unwrap_or_default())
            )));
        }
        out.write_all(csv_safe::record(&text(&rec)).as_bytes()).map_err(io)?;
    }
    for f in files.iter_mut() {
        if f.reader.read_byte_record(&mut rec).map_err(|e| SweepError::Merge(format!("{}: {e}", f.name)))? {
            return Err(SweepError::Merge(format!("{}: rows after the last variant of its shard", f.name)));
        }
    }
    out.flush().map_err(io)?;
    Ok(total)
}
