//! OnShape mass-properties JSON bytes: no panic; a read response's bodies place on a wing.
#![no_main]
use libfuzzer_sys::fuzz_target;
#[path = "readers.rs"]
mod readers;

fuzz_target!(|data: &[u8]| readers::onshape_json(data));
