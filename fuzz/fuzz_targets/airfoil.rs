//! Airfoil coordinate bytes (Selig, Lednicer, OpenVSP .af): no panic; a read airfoil answers
//! thickness and spar-depth queries anywhere, including outside [0, 1].
#![no_main]
use libfuzzer_sys::fuzz_target;
#[path = "readers.rs"]
mod readers;

fuzz_target!(|data: &[u8]| readers::airfoil(data));
