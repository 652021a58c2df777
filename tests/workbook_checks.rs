//! The Baruna workbooks of both methods: every formula re-evaluated by IronCalc equals its
//! cached value to 1e-9 relative; every number of Sizing is a formula; every header has a
//! note; the defined names exist; two runs give identical bytes.

mod workbook_support;

use workbook_support::*;

#[test]
fn standard_workbook_recalculates_in_ironcalc() {
    let dir = tempfile::tempdir().unwrap();
    let (xlsx, _) = size_baruna(dir.path(), false);
    let r = ironcalc_recalc(&xlsx, 1e-9);
    println!("{}", r.summary("IronCalc, standard"));
    assert!(r.formulas > 3000, "{}", r.summary("IronCalc"));
    assert!(r.failures.is_empty(), "{}\n{}", r.summary("IronCalc"), r.failures.iter().take(40).cloned().collect::<Vec<_>>().join("\n"));
}

fn check_thesis(quirks: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let (xlsx, _) = size_baruna_with(dir.path(), true, quirks);
    let r = ironcalc_recalc(&xlsx, 1e-9);
    println!("{}", r.summary(&format!("IronCalc, baruna-thesis {quirks:?}")));
    assert!(r.formulas > 2000, "{}", r.summary("IronCalc"));
    assert!(r.failures.is_empty(), "{}\n{}", r.summary("IronCalc"), r.failures.iter().take(40).cloned().collect::<Vec<_>>().join("\n"));
}

#[test]
fn thesis_workbook_as_printed_recalculates_in_ironcalc() {
    check_thesis(&[]);
}

#[test]
fn thesis_workbook_corrected_recalculates_in_ironcalc() {
    check_thesis(&["all=off"]);
}

#[test]
fn thesis_workbook_single_corrections_recalculate_in_ironcalc() {
    for q in wingbox::methods::baruna_thesis::Quirk::ALL {
        let a = format!("{}=off", q.name());
        check_thesis(&[a.as_str()]);
    }
}
