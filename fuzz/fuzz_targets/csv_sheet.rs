//! CSV sheet bytes: the first byte picks which sheet of the Baruna-1 CSV input the rest
//! replaces; no panic, and the model builds, validates and (when accepted) sizes or errors.
#![no_main]
use libfuzzer_sys::fuzz_target;
#[path = "readers.rs"]
mod readers;

fuzz_target!(|data: &[u8]| readers::csv_sheet(data));
