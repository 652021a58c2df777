//! Workbook bytes (xlsx, xlsm, xlsb, ods, xls; calamine through `open_workbook_from_rs`):
//! no panic and no unbounded allocation; a workbook that reads builds a model or a located
//! error, and an accepted model passes validation or gives an error.
#![no_main]
use libfuzzer_sys::fuzz_target;
#[path = "readers.rs"]
mod readers;

fuzz_target!(|data: &[u8]| readers::workbook(data));
