//! OpenVSP Mass Properties / Comp Geom bytes: no panic; a read report's items place on a wing.
#![no_main]
use libfuzzer_sys::fuzz_target;
#[path = "readers.rs"]
mod readers;

fuzz_target!(|data: &[u8]| readers::massprops(data));
