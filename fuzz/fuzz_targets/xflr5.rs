//! XFLR5 operating-point export bytes: no panic; a read file selects and maps.
#![no_main]
use libfuzzer_sys::fuzz_target;
#[path = "readers.rs"]
mod readers;

fuzz_target!(|data: &[u8]| readers::xflr5(data));
