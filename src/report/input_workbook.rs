//! Input workbooks: the template `wingbox init` writes, and a sheet set (e.g. a CSV folder)
//! written as one workbook, numbers as numbers, with a note on every known header.

use rust_xlsxwriter::{Format, Note, Workbook, XlsxError};

use crate::input::schema::{self, ColumnDoc};
use crate::input::table::{parse_number, split_header, Cell};
use crate::input::SheetSet;
use crate::model::builtin_materials;
use crate::model::catalogue::{DefaultValue, Kind, Param, CATALOGUE};
use crate::report::workbook::fixed_properties;

fn header_format() -> Format {
    Format::new().set_bold().set_background_color("#DCE6F1")
}

fn note(text: &str) -> Note {
    Note::new(text).set_author("wingbox").add_author_prefix(false).set_width(320).set_height(100)
}

fn docs_for(sheet: &str) -> &'static [ColumnDoc] {
    match sheet.to_ascii_lowercase().as_str() {
        "aircraft" => schema::PARAMETER_TABLE,
        "stations" => schema::STATIONS,
        "fuel" => schema::FUEL,
        "pointmasses" => schema::POINT_MASSES,
        "masscases" => schema::MASS_CASES,
        "materials" => schema::MATERIALS,
        "loadcases" => schema::LOAD_CASES,
        "gauges" => schema::GAUGES,
        _ => &[],
    }
}

/// Write a set of sheets as one workbook. Text cells that spell a number are written as
/// numbers; headers of known sheets get a note with their meaning.
pub fn sheets_workbook(sheets: &SheetSet) -> Result<Vec<u8>, XlsxError> {
    let mut wb = Workbook::new();
    wb.set_properties(&fixed_properties("wingbox aircraft input")?);
    let hf = header_format();
    for (name, first_row, first_col, grid) in sheets.raw() {
        let ws = wb.add_worksheet();
        ws.set_name(name)?;
        let docs = docs_for(name);
        let mut header_done = false;
        for (ri, row) in grid.iter().enumerate() {
            let r = (first_row - 1 + ri) as u32;
            let is_header = !header_done && row.iter().any(|c| !c.is_blank());
            for (ci, cell) in row.iter().enumerate() {
                let c = (first_col + ci) as u16;
                match cell {
                    Cell::Empty => {}
                    Cell::Number(v) => {
                        ws.write_number(r, c, *v)?;
                    }
                    Cell::Text(t) if is_header => {
                        ws.write_string_with_format(r, c, t.trim(), &hf)?;
                        let (key, _) = split_header(t);
                        if let Some(d) = docs.iter().find(|d| d.key.eq_ignore_ascii_case(&key)) {
                            ws.insert_note(r, c, &note(d.meaning))?;
                        }
                    }
                    Cell::Text(t) => match parse_number(t) {
                        Some(v) => {
                            ws.write_number(r, c, v)?;
                        }
                        None => {
                            ws.write_string(r, c, t)?;
                        }
                    },
                    Cell::Bool(b) => {
                        ws.write_boolean(r, c, *b)?;
                    }
                    Cell::Error(_) | Cell::DateTime(_) | Cell::FormulaWithoutValue(_) => {}
                }
            }
            if is_header {
                header_done = true;
                ws.set_freeze_panes(r + 1, 0)?;
            }
        }
        if name.eq_ignore_ascii_case("Aircraft") {
            ws.set_column_width(0, 22)?;
            ws.set_column_width(1, 16)?;
            ws.set_column_width(3, 80)?;
        } else if name.eq_ignore_ascii_case("Sources") {
            ws.set_column_width(0, 26)?;
            ws.set_column_width(1, 110)?;
        } else {
            ws.set_column_width(0, 14)?;
        }
    }
    wb.save_to_buffer()
}

/// The default a template row shows: a number or a name (derived defaults are described in the
/// note instead).
fn template_default(p: &Param) -> Option<Cell> {
    match p.default {
        DefaultValue::Value(v) => Some(Cell::Number(v)),
        DefaultValue::Text(t) => Some(Cell::Text(t.into())),
        _ => None,
    }
}

/// The SI unit of a template row.
fn unit_of(p: &Param) -> &'static str {
    match p.kind {
        Kind::Number(d) | Kind::List(d) => d.si_symbol(),
        Kind::Text | Kind::Material => "",
    }
}

fn header_row(docs: &[ColumnDoc]) -> Vec<Cell> {
    docs.iter()
        .map(|d| Cell::Text(if d.unit.is_empty() { d.key.to_string() } else { format!("{} [{}]", d.key, d.unit) }))
        .collect()
}

/// The input template: every sheet with its headers, the Aircraft parameters with their
/// units, defaults and meanings, and the built-in materials as an example Materials sheet.
pub fn template_sheets() -> SheetSet {
    let mut aircraft = vec![header_row(schema::PARAMETER_TABLE)];
    for p in CATALOGUE {
        aircraft.push(vec![
            Cell::Text(p.name.into()),
            template_default(p).unwrap_or(Cell::Empty),
            if unit_of(p).is_empty() { Cell::Empty } else { Cell::Text(unit_of(p).into()) },
            Cell::Text(p.meaning.into()),
        ]);
    }
    let mut materials = vec![header_row(schema::MATERIALS)];
    for m in builtin_materials() {
        materials.push(vec![
            Cell::Text(m.name.clone()),
            Cell::Number(m.e_pa / 1e9),
            Cell::Number((m.g_pa / 1e9 * 1e4).round() / 1e4),
            Cell::Number(m.nu),
            Cell::Number(m.density_kg_m3),
            Cell::Number(m.fty_pa / 1e6),
            Cell::Number(m.ftu_pa / 1e6),
            Cell::Number(m.fcy_pa / 1e6),
            Cell::Number(m.fsu_pa / 1e6),
            Cell::Text(m.source.clone()),
        ]);
    }
    let readme = vec![
        vec![Cell::Text("wingbox input template".into())],
        vec![Cell::Text("Fill Aircraft (required: mtow, s_ref, span, stringer_pitch, stringer_area, rib_pitch) and Stations (root first).".into())],
        vec![Cell::Text("Headers are 'key [unit]': any unit wingbox knows may be used (m, mm, in, ft, kg, lb, N, kN, lbf, Pa, MPa, psi, ksi, m/s, kt, …).".into())],
        vec![Cell::Text("Fuel, PointMasses, MassCases, Materials, LoadCases and Gauges are optional; the notes on each header say what it means.".into())],
        vec![Cell::Text("Check the file with: wingbox validate FILE; size it with: wingbox size FILE".into())],
    ];
    SheetSet::from_grids(
        "template",
        vec![
            ("README".into(), readme),
            ("Aircraft".into(), aircraft),
            ("Stations".into(), vec![header_row(schema::STATIONS)]),
            ("Fuel".into(), vec![header_row(schema::FUEL)]),
            ("PointMasses".into(), vec![header_row(schema::POINT_MASSES)]),
            ("MassCases".into(), vec![header_row(schema::MASS_CASES)]),
            ("Materials".into(), materials),
            ("LoadCases".into(), vec![header_row(schema::LOAD_CASES)]),
            ("Gauges".into(), vec![header_row(schema::GAUGES)]),
        ],
    )
}

/// The template workbook bytes.
pub fn template_workbook() -> Result<Vec<u8>, XlsxError> {
    sheets_workbook(&template_sheets())
}
