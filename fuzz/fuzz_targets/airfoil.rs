//! Airfoil coordinate bytes (Selig, Lednicer, OpenVSP .af): no panic; a read airfoil answers
//! thickness and spar-depth queries anywhere, including outside [0, 1].
#![no_main]
use libfuzzer_sys::fuzz_target;
use wingbox::input::airfoil;

fuzz_target!(|data: &[u8]| {
    if let Ok(a) = airfoil::read_airfoil(data, "fuzz.dat") {
        let _ = a.max_thickness();
        for x in [-1.0, 0.0, 1e-9, 0.2, 0.5, 0.65, 1.0, 2.0, f64::NAN] {
            let _ = a.upper_at(x);
            let _ = a.lower_at(x);
            let _ = a.thickness_at(x);
        }
        let _ = a.spar_depths(6.35, 0.2, 0.65, Some(0.12));
        let _ = a.spar_depths(1.0, 0.0, 1.0, None);
        let _ = a.spar_depths(0.0, 0.65, 0.2, Some(-1.0));
    }
});
