//! The workbook of method `baruna-thesis`: the seven appendix tables recomputed (B1, B2, B3,
//! C1, D1, D2, D3, headers as printed with a note giving each column's formula and source), the
//! legacy inputs, the quirk switches and the `Method` comparison.

use rust_xlsxwriter::{Workbook, XlsxError};

use crate::methods::baruna_thesis::{ComparisonRow, LegacyConstants, LegacyInputs, Table, ThesisSheet};
use crate::report::method_sheet::method_sheet;
use crate::report::sheet::{write_table, Column, Formats, NumberFormat as F, Value};
use crate::report::workbook::fixed_properties;

/// Build the workbook bytes.
pub fn thesis_workbook(
    name: &str,
    input: &str,
    legacy: &LegacyInputs,
    sheet: &ThesisSheet,
    comparison: &[ComparisonRow],
) -> Result<Vec<u8>, XlsxError> {
    let mut wb = Workbook::new();
    wb.set_properties(&fixed_properties(&format!("{name} thesis sheet, method baruna-thesis"))?);
    let fm = Formats::default();

    let ws = wb.add_worksheet();
    ws.set_name("Summary")?;
    ws.write_string_with_format(0, 0, &format!("{name} — method baruna-thesis (the thesis spreadsheet, recomputed)"), &fm.title)?;
    ws.write_string(1, 0, &format!("input: {input}"))?;
    let quirks: Vec<(String, String, String)> = crate::methods::baruna_thesis::Quirk::ALL
        .iter()
        .map(|q| (q.name().to_string(), sheet.quirks.value_name(*q).to_string(), q.description()))
        .collect();
    let cols = [
        Column::new("quirk", "", F::General, "Named switch of a thesis-sheet mistake (`wingbox quirks`)"),
        Column::new("value", "", F::General, "Setting used here: the thesis value reproduces the sheet, the corrected value applies the textbook form"),
        Column::new("description", "", F::General, "Thesis form vs corrected form, with the FINDINGS item"),
    ];
    write_table(ws, &fm, 3, &cols, quirks.len(), |i, c| match c {
        0 => quirks[i].0.clone().into(),
        1 => quirks[i].1.clone().into(),
        _ => quirks[i].2.clone().into(),
    })?;
    ws.set_column_width(0, 24)?;
    ws.set_column_width(1, 18)?;
    ws.set_column_width(2, 120)?;

    let ws = wb.add_worksheet();
    ws.set_name("Inputs")?;
    ws.write_string_with_format(0, 0, "Legacy inputs (Legacy and LegacyParameters sheets), SI", &fm.title)?;
    let params = LegacyConstants::PARAMETERS;
    let cols = [
        Column::new("parameter", "", F::General, "LegacyParameters key"),
        Column::new("value", "SI", F::General, "Value used"),
        Column::new("unit", "", F::General, "SI unit"),
        Column::new("note", "", F::General, "Meaning and source"),
    ];
    let next = write_table(ws, &fm, 2, &cols, params.len(), |i, c| {
        let p = &params[i];
        match c {
            0 => p.name.into(),
            1 => legacy.constants.get(p.name).into(),
            2 => p.unit.into(),
            _ => p.note.into(),
        }
    })?;
    let cols = [
        Column::new("row", "", F::Fixed(0), "Sheet row (0 = root row)"),
        Column::new("eta", "-", F::General, "Station η = y/(b/2)"),
        Column::new("chord", "m", F::General, "Chord"),
        Column::new("cl", "-", F::General, "Section lift coefficient (OpenVSP, α = 0)"),
        Column::new("cm", "-", F::General, "Moment coefficient per unit span"),
        Column::new("h_front", "m", F::General, "Front spar height"),
        Column::new("h_rear", "m", F::General, "Rear spar height"),
        Column::new("engine_mass", "kg", F::General, "Engine mass at the row"),
    ];
    write_table(ws, &fm, next + 1, &cols, legacy.rows.len(), |i, c| {
        let r = &legacy.rows[i];
        match c {
            0 => (i as f64).into(),
            1 => r.eta.into(),
            2 => r.chord_m.into(),
            3 => r.cl.into(),
            4 => r.cm.into(),
            5 => r.h_front_m.into(),
            6 => r.h_rear_m.into(),
            _ => r.engine_mass_kg.into(),
        }
    })?;
    ws.set_column_width(0, 26)?;
    ws.set_column_width(3, 70)?;

    for table in Table::ALL {
        let ws = wb.add_worksheet();
        ws.set_name(format!("{table:?}"))?;
        let docs = table.columns();
        let cols: Vec<Column> = docs
            .iter()
            .map(|d| Column { key: d.key.to_string(), header: d.header.to_string(), note: format!("{} — {}", d.formula, table.title()), format: F::General, role: Default::default() })
            .collect();
        let values: Vec<Vec<f64>> = docs.iter().map(|d| sheet.column(table, d.key).unwrap_or_default()).collect();
        let n = values.first().map_or(0, Vec::len);
        write_table(ws, &fm, 0, &cols, n, |r, c| values[c].get(r).copied().map_or(Value::Empty, Value::Number))?;
        ws.set_freeze_panes(1, 1)?;
    }

    let ws = wb.add_worksheet();
    ws.set_name("Method")?;
    method_sheet(ws, &fm, comparison)?;
    wb.save_to_buffer()
}
