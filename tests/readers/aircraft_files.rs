//! The bundled files stay in sync with their sources: `aircraft/baruna.xlsx` is the conversion
//! of the CSV folder `aircraft/baruna/`, and `templates/wingbox-template.xlsx` is what
//! `wingbox init` writes. Regenerate with
//! `cargo run --release -- convert aircraft/baruna aircraft/baruna.xlsx` and
//! `cargo run --release -- init templates/wingbox-template.xlsx` (after deleting it).

use std::path::Path;

use wingbox::input::{read_input, sheets::read_sheets};
use wingbox::report::input_workbook::{sheets_workbook, template_workbook};

#[test]
fn baruna_workbook_is_the_conversion_of_its_csv_folder() {
    let sheets = read_sheets(Path::new("aircraft/baruna")).unwrap();
    let bytes = sheets_workbook(&sheets).unwrap();
    let committed = std::fs::read("aircraft/baruna.xlsx").unwrap();
    assert!(
        bytes == committed,
        "aircraft/baruna.xlsx is out of date: run `wingbox convert aircraft/baruna aircraft/baruna.xlsx`"
    );
    // and both read to the same model
    let a = read_input(Path::new("aircraft/baruna")).unwrap().aircraft;
    let mut b = read_input(Path::new("aircraft/baruna.xlsx")).unwrap().aircraft;
    // warnings name the file they come from
    b.warnings = a.warnings.clone();
    assert_eq!(a, b);
}

#[test]
fn template_is_what_init_writes() {
    let bytes = template_workbook().unwrap();
    let committed = std::fs::read("templates/wingbox-template.xlsx").unwrap();
    assert!(bytes == committed, "templates/wingbox-template.xlsx is out of date: delete it and run `wingbox init templates/wingbox-template.xlsx`");
}

#[test]
fn the_template_reads_and_asks_for_the_required_values() {
    let e = read_input(Path::new("templates/wingbox-template.xlsx")).unwrap_err();
    assert_eq!(
        e.to_string(),
        "templates/wingbox-template.xlsx: Aircraft!B4 (mtow): missing required parameter 'mtow' (maximum take-off mass (required))"
    );
}
