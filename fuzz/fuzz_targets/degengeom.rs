//! OpenVSP DegenGeom CSV bytes: no panic; every lifting surface gives a planform or an error.
#![no_main]
use libfuzzer_sys::fuzz_target;
use wingbox::input::degengeom;

fuzz_target!(|data: &[u8]| {
    if let Ok(d) = degengeom::read_degengeom(data, "fuzz.csv") {
        let surfaces: Vec<(String, i64)> = d.lifting_surfaces().into_iter().map(|(n, i, _)| (n.to_string(), i)).collect();
        for (name, index) in surfaces {
            let _ = d.planform(&name, index, 1.0);
            let _ = d.planform(&name, index, 0.0254);
        }
        let _ = d.planform("WingGeom", 0, 1.0);
        let _ = d.planform("", -1, f64::NAN);
    }
});
