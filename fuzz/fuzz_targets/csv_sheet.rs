//! CSV sheet bytes: the first byte picks which sheet of the Baruna-1 CSV input the rest
//! replaces; no panic, and the model builds, validates and (when accepted) sizes or errors.
#![no_main]
use libfuzzer_sys::fuzz_target;
use wingbox::input::{aircraft, origin_of, sheets, SheetSet};

const SHEETS: [(&str, &str); 8] = [
    ("Aircraft", include_str!("../../aircraft/baruna/Aircraft.csv")),
    ("Stations", include_str!("../../aircraft/baruna/Stations.csv")),
    ("Fuel", include_str!("../../aircraft/baruna/Fuel.csv")),
    ("PointMasses", include_str!("../../aircraft/baruna/PointMasses.csv")),
    ("MassCases", include_str!("../../aircraft/baruna/MassCases.csv")),
    ("Materials", include_str!("../../aircraft/baruna/Materials.csv")),
    ("LoadCases", include_str!("../../aircraft/baruna/LoadCases.csv")),
    ("Gauges", include_str!("../../aircraft/baruna/Gauges.csv")),
];

fuzz_target!(|data: &[u8]| {
    let Some((&sel, bytes)) = data.split_first() else { return };
    let Ok(grid) = sheets::parse_csv_bytes(bytes, "fuzz.csv") else { return };
    let target = sel as usize % SHEETS.len();
    let mut grids = Vec::new();
    for (i, (name, text)) in SHEETS.iter().enumerate() {
        let g = if i == target {
            grid.clone()
        } else {
            match sheets::parse_csv_bytes(text.as_bytes(), name) {
                Ok(g) => g,
                Err(_) => return,
            }
        };
        grids.push((name.to_string(), g));
    }
    let set = SheetSet::from_grids("fuzz", grids);
    let Ok(mut ac) = aircraft::build_aircraft(&set, "fuzz") else { return };
    let Ok(w) = wingbox::model::validate::validate(&ac, &origin_of(&set)) else { return };
    ac.warnings.extend(w);
    // keep each run short: the matrix of a huge model is not what this target explores
    if ac.stations.len() > 2_000 || ac.mass_cases.len() * ac.altitudes_m.len() > 50 {
        return;
    }
    let Ok((_, cases)) = wingbox::commands::load_cases(&ac) else { return };
    if let Ok(r) = wingbox::methods::standard::run(&ac, cases) {
        for c in &r.loads.cases {
            assert!(c.v_n.iter().chain(&c.m_nm).chain(&c.t_nm).all(|v| v.is_finite()));
        }
    }
});
