//! AVL strip-force (FS) bytes: no panic; a read file selects and maps.
#![no_main]
use libfuzzer_sys::fuzz_target;
#[path = "common.rs"]
mod common;
use wingbox::input::avl;

fuzz_target!(|data: &[u8]| {
    let (sel, bytes) = data.split_first().map(|(s, b)| (*s, b)).unwrap_or((0, data));
    if let Ok(v) = avl::read_avl(bytes, "fuzz.fs") {
        let _ = v.surfaces.iter().map(|s| (s.base_name(), s.is_ydup())).count();
        if let Ok(a) = v.select(&common::options(sel)) {
            common::exercise(&a);
        }
    }
});
