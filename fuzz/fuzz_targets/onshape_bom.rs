//! OnShape BOM bytes (CSV, or XLSX when they start as a zip): no panic; a read BOM's parts place on a wing.
#![no_main]
use libfuzzer_sys::fuzz_target;
#[path = "readers.rs"]
mod readers;

fuzz_target!(|data: &[u8]| readers::onshape_bom(data));
