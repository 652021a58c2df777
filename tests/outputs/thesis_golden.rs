//! Golden test of method `baruna-thesis`: with every quirk on, each printed column of the
//! thesis Appendices B1, B2, B3, C1, D1, D2, D3 (`tests/data`, see SOURCES.md) is recomputed
//! from `inputs.csv` and the constants of docs/baruna-findings.md §2, for all 40 rows, to within one unit of the
//! cell's last printed digit (or 1e-6 relative).

use crate::common::thesis::{last_digit_unit, parse_cell, read_csv, read_inputs, table_file};
use wingbox::analysis::baruna_thesis::{compute, LegacyInputs, Quirks, Table};

#[test]
fn thesis_rows_in_the_library_equal_inputs_csv() {
    assert_eq!(LegacyInputs::thesis(), read_inputs());
}

#[test]
fn every_printed_cell_of_the_appendix_is_reproduced() {
    let sheet = compute(&read_inputs(), &Quirks::all_on()).expect("thesis inputs are valid");
    let mut failures = Vec::new();
    let mut total_cells = 0;
    println!("table | columns | cells | worst |err|/(½ digit) | cells accepted by 1e-6 rel. only");
    for table in Table::ALL {
        let (headers, rows) = read_csv(table_file(table));
        assert_eq!(rows.len(), 40, "{table:?}");
        let (mut cells, mut columns, mut worst, mut worst_at, mut rel_only) = (0, 0, 0.0_f64, String::new(), 0);
        for (c, header) in headers.iter().enumerate() {
            if header == "row" {
                continue;
            }
            let doc = table
                .columns()
                .iter()
                .find(|d| d.header == header)
                .unwrap_or_else(|| panic!("{table:?}: no column documented with header '{header}'"));
            let computed = sheet.column(table, doc.key).expect("documented key");
            columns += 1;
            for (k, row) in rows.iter().enumerate() {
                let printed_text = &row[c];
                let printed = parse_cell(printed_text);
                let unit = last_digit_unit(printed_text);
                let err = (computed[k] - printed).abs();
                let half_digits = err / (unit / 2.0);
                let within_digit = err <= unit * (1.0 + 1e-9);
                let within_rel = err <= 1e-6 * printed.abs();
                cells += 1;
                if !within_digit && within_rel {
                    rel_only += 1;
                    println!("  {table:?} row {k} '{header}': printed {printed_text}, computed {:.10e} ({half_digits:.1} half-digits, rel {:.1e})", computed[k], err / printed.abs());
                } else if half_digits > worst {
                    worst = half_digits;
                    worst_at = format!("row {k} '{header}'");
                }
                if !(within_digit || within_rel) {
                    failures.push(format!(
                        "{table:?} row {k} '{header}': printed {printed_text}, computed {:.12e}, error {err:.3e} = {half_digits:.2} half-digits",
                        computed[k]
                    ));
                }
            }
        }
        total_cells += cells;
        println!("{table:?} | {columns} | {cells} | {worst:.2} at {worst_at} | {rel_only}");
    }
    println!("cells checked: {total_cells}");
    assert!(failures.is_empty(), "{} cells differ:\n{}", failures.len(), failures.join("\n"));
    assert!(total_cells > 2500, "only {total_cells} cells checked");
}
