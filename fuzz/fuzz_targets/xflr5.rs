//! XFLR5 operating-point export bytes: no panic; a read file selects and maps.
#![no_main]
use libfuzzer_sys::fuzz_target;
#[path = "common.rs"]
mod common;
use wingbox::input::xflr5;

fuzz_target!(|data: &[u8]| {
    let (sel, bytes) = data.split_first().map(|(s, b)| (*s, b)).unwrap_or((0, data));
    if let Ok(x) = xflr5::read_xflr5(bytes, "fuzz.txt") {
        if let Ok(a) = x.select(&common::options(sel)) {
            common::exercise(&a);
        }
    }
});
