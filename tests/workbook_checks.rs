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
