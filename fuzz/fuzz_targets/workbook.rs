//! Workbook bytes (xlsx, xlsm, xlsb, ods, xls; calamine through `open_workbook_from_rs`):
//! no panic and no unbounded allocation; a workbook that reads builds a model or a located
//! error, and an accepted model passes validation or gives an error.
#![no_main]
use libfuzzer_sys::fuzz_target;
use wingbox::input::{aircraft, origin_of, sheets};

fuzz_target!(|data: &[u8]| {
    if let Ok(set) = sheets::read_workbook_bytes(data, "fuzz.xlsx") {
        for name in set.names() {
            let _ = set.table(name);
        }
        if let Ok(ac) = aircraft::build_aircraft(&set, "fuzz") {
            let _ = wingbox::model::validate::validate(&ac, &origin_of(&set));
        }
        let _ = wingbox::input::legacy::read_legacy(&set);
    }
});
