//! VSPAERO `.lod` (and `.history`/`.polar`) bytes: no panic; a read file selects and maps.
#![no_main]
use libfuzzer_sys::fuzz_target;
#[path = "common.rs"]
mod common;
use wingbox::input::vspaero;

fuzz_target!(|data: &[u8]| {
    let (sel, bytes) = data.split_first().map(|(s, b)| (*s, b)).unwrap_or((0, data));
    if let Ok(lod) = vspaero::read_lod(bytes, "fuzz.lod") {
        if let Ok(a) = lod.select(&common::options(sel)) {
            common::exercise(&a);
            if let Ok(h) = vspaero::read_history(bytes, "fuzz.history") {
                let _ = vspaero::matching_totals(&a, &h, "history");
            }
        }
    }
    let _ = vspaero::read_history(bytes, "fuzz.history");
    let _ = vspaero::read_polar(bytes, "fuzz.polar");
    if let Ok(a) = wingbox::input::aero::read_aero(bytes, "fuzz", &common::options(sel)) {
        common::exercise(&a);
    }
});
