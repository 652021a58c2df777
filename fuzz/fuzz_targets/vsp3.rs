//! OpenVSP .vsp3 bytes: no panic; every selection gives a planform or an error.
#![no_main]
use libfuzzer_sys::fuzz_target;
#[path = "readers.rs"]
mod readers;

fuzz_target!(|data: &[u8]| readers::vsp3(data));
