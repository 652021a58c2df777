//! The bodies of the reader fuzz targets, one function per target, shared with
//! `tests/robustness_fuzz_regressions.rs` (which replays every crash the fuzzer found).
#![allow(dead_code)]

use wingbox::input::aero::{
    map_to_stations, AeroOptions, CaseSelector, HalfSelector, SpanwiseAero, SurfaceSelector, TipRule,
};
use wingbox::input::{
    aircraft, airfoil as airfoil_reader, avl as avl_reader, degengeom as degengeom_reader, origin_of, sheets, vspaero,
    xflr5 as xflr5_reader, SheetSet,
};

/// The selections a user can make, picked by the first byte of the input.
pub fn options(selector: u8) -> AeroOptions {
    match selector % 4 {
        0 => AeroOptions::default(),
        1 => AeroOptions {
            case: CaseSelector::Index(2),
            surface: SurfaceSelector::Number(2),
            half: HalfSelector::Port,
            ..Default::default()
        },
        2 => AeroOptions {
            case: CaseSelector::Condition { alpha_deg: Some(10.0), mach: None, beta_deg: None },
            surface: SurfaceSelector::Name("Wing".into()),
            half: HalfSelector::Starboard,
            length_unit_m: 0.3048,
            ..Default::default()
        },
        _ => AeroOptions::feet_slugs(),
    }
}

/// Everything downstream of a successful read: integrals, mapping onto stations.
pub fn exercise(a: &SpanwiseAero) {
    let _ = a.cl_from_strips();
    let _ = a.cmy_from_strips();
    let _ = a.cl_c_integral_m2();
    let tip = a.tip_edge_m();
    let ys: Vec<f64> = (0..=20).map(|k| tip * k as f64 / 20.0).collect();
    let _ = map_to_stations(a, &ys, TipRule::Hold);
    let _ = map_to_stations(a, &ys, TipRule::ToZeroAtTipEdge);
    let _ = map_to_stations(a, &[0.0, 1.0, 2.0], TipRule::Hold);
    let mut b = a.clone();
    b.transfer_cm_to_quarter_chord(|y| 0.7 * y);
}

/// Workbook bytes (xlsx, xlsm, xlsb, ods, xls; calamine through `open_workbook_from_rs`):
/// no panic and no unbounded allocation; a workbook that reads builds a model or a located
/// error, and an accepted model passes validation or gives an error.
pub fn workbook(data: &[u8]) {
    if let Ok(set) = sheets::read_workbook_bytes(data, "fuzz.xlsx") {
        for name in set.names() {
            let _ = set.table(name);
        }
        if let Ok(ac) = aircraft::build_aircraft(&set, "fuzz", std::path::Path::new("fuzz-no-such-folder")) {
            let _ = wingbox::model::validate::validate(&ac, &origin_of(&set));
        }
        let _ = wingbox::input::legacy::read_legacy(&set);
    }
}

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

/// CSV sheet bytes: the first byte picks which sheet of the Baruna-1 CSV input the rest
/// replaces; no panic, and the model builds, validates and (when accepted) sizes or errors.
pub fn csv_sheet(data: &[u8]) {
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
    let Ok(mut ac) = aircraft::build_aircraft(&set, "fuzz", std::path::Path::new("fuzz-no-such-folder")) else {
        return;
    };
    let Ok(w) = wingbox::model::validate::validate(&ac, &origin_of(&set)) else { return };
    ac.warnings.extend(w);
    // keep each run short: the matrix of a huge model is not what this target explores
    if ac.stations.len() > 2_000 || ac.mass_cases.len() * ac.altitudes_m.len() > 50 {
        return;
    }
    let Ok((_, cases)) = wingbox::analysis::load_cases(&ac) else { return };
    if let Ok(r) = wingbox::analysis::standard::run(&ac, cases) {
        for c in &r.loads.cases {
            assert!(c.v_n.iter().chain(&c.m_nm).chain(&c.t_nm).all(|v| v.is_finite()));
        }
    }
}

/// VSPAERO `.lod` (and `.history`/`.polar`) bytes: no panic; a read file selects and maps.
pub fn vspaero_lod(data: &[u8]) {
    let (sel, bytes) = data.split_first().map(|(s, b)| (*s, b)).unwrap_or((0, data));
    if let Ok(lod) = vspaero::read_lod(bytes, "fuzz.lod") {
        if let Ok(a) = lod.select(&options(sel)) {
            exercise(&a);
            if let Ok(h) = vspaero::read_history(bytes, "fuzz.history") {
                let _ = vspaero::matching_totals(&a, &h, "history");
            }
        }
    }
    let _ = vspaero::read_history(bytes, "fuzz.history");
    let _ = vspaero::read_polar(bytes, "fuzz.polar");
    if let Ok(a) = wingbox::input::aero::read_aero(bytes, "fuzz", &options(sel)) {
        exercise(&a);
    }
}

/// XFLR5 operating-point export bytes: no panic; a read file selects and maps.
pub fn xflr5(data: &[u8]) {
    let (sel, bytes) = data.split_first().map(|(s, b)| (*s, b)).unwrap_or((0, data));
    if let Ok(x) = xflr5_reader::read_xflr5(bytes, "fuzz.txt") {
        if let Ok(a) = x.select(&options(sel)) {
            exercise(&a);
        }
    }
}

/// AVL strip-force (FS) bytes: no panic; a read file selects and maps.
pub fn avl(data: &[u8]) {
    let (sel, bytes) = data.split_first().map(|(s, b)| (*s, b)).unwrap_or((0, data));
    if let Ok(v) = avl_reader::read_avl(bytes, "fuzz.fs") {
        let _ = v.surfaces.iter().map(|s| (s.base_name(), s.is_ydup())).count();
        if let Ok(a) = v.select(&options(sel)) {
            exercise(&a);
        }
    }
}

/// Airfoil coordinate bytes (Selig, Lednicer, OpenVSP .af): no panic; a read airfoil answers
/// thickness and spar-depth queries anywhere, including outside [0, 1].
pub fn airfoil(data: &[u8]) {
    if let Ok(a) = airfoil_reader::read_airfoil(data, "fuzz.dat") {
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
}

/// OpenVSP DegenGeom CSV bytes: no panic; every lifting surface gives a planform or an error.
pub fn degengeom(data: &[u8]) {
    if let Ok(d) = degengeom_reader::read_degengeom(data, "fuzz.csv") {
        let surfaces: Vec<(String, i64)> =
            d.lifting_surfaces().into_iter().map(|(n, i, _)| (n.to_string(), i)).collect();
        for (name, index) in surfaces {
            let _ = d.planform(&name, index, 1.0);
            let _ = d.planform(&name, index, 0.0254);
        }
        let _ = d.planform("WingGeom", 0, 1.0);
        let _ = d.planform("", -1, f64::NAN);
    }
}

/// The stations masses are placed on in the export targets: a tapered wing to y = 10.
fn export_stations() -> Vec<wingbox::input::mass_items::SpanStation> {
    (0..=10)
        .map(|k| wingbox::input::mass_items::SpanStation { y_m: k as f64, chord_m: 3.0 - 0.2 * k as f64, t_c: 0.12 })
        .collect()
}

/// OpenVSP `.vsp3` bytes: no panic; every selection gives a planform (strictly increasing y,
/// finite numbers) or an error, at every refinement.
pub fn vsp3(data: &[u8]) {
    use wingbox::input::openvsp::{read_vsp3, wing_planform, Refinement};
    let Ok(m) = read_vsp3(data, "fuzz.vsp3") else { return };
    for (sel, unit, refine) in [
        (SurfaceSelector::MainWing, 1.0, Refinement::default()),
        (SurfaceSelector::First, 0.3048, Refinement::PerSection(3)),
        (SurfaceSelector::Number(2), 1.0, Refinement::MaxSpacing(1e-9)),
        (SurfaceSelector::Name("Wing".into()), 0.0254, Refinement::PerSection(1)),
    ] {
        if let Ok(p) = wing_planform(&m, &sel, unit, refine) {
            assert!(p.stations.windows(2).all(|w| w[1].y_m > w[0].y_m), "planform y not increasing");
        }
    }
}

/// OpenVSP Mass Properties (and Comp Geom) bytes: no panic; a read report's items place on a wing.
pub fn massprops(data: &[u8]) {
    use wingbox::input::mass_items::{place_masses, SpanShape};
    use wingbox::input::openvsp::{mass_props_items, read_comp_geom, read_mass_props};
    let _ = read_comp_geom(data, "fuzz_CompGeom.txt");
    let Ok(mp) = read_mass_props(data, "fuzz_MassProps.txt") else { return };
    let _ = mp.component_mass_sum();
    for (unit, mass) in [(1.0, 1.0), (0.3048, 0.45359237)] {
        let items = mass_props_items(&mp, unit, mass, None, None);
        let placed = place_masses(&items, &export_stations(), SpanShape::SectionArea);
        assert!(placed.mass_per_m.iter().all(|m| m.is_finite() || !placed.wing_half_kg.is_finite()));
    }
}

/// OnShape BOM bytes, CSV or (when they start as a zip) XLSX: no panic; a read BOM's parts
/// place on a wing.
pub fn onshape_bom(data: &[u8]) {
    use wingbox::input::mass_items::{place_masses, SpanShape};
    use wingbox::input::onshape::{bom_items, read_bom, BomColumns, CadFrame};
    let table = if data.starts_with(b"PK") {
        let Ok(set) = sheets::read_workbook_bytes(data, "fuzz.xlsx") else { return };
        let Some(name) = set.names().first().map(|s| s.to_string()) else { return };
        set.table(&name).ok().flatten()
    } else {
        let Ok(grid) = sheets::parse_csv_bytes(data, "fuzz.csv") else { return };
        wingbox::input::table::Table::from_grid("fuzz.csv", "fuzz", grid, 1, 0).ok()
    };
    let Some(t) = table else { return };
    let _ = wingbox::input::exports::classify(data, "fuzz");
    for unit in [1.0, 0.001] {
        if let Ok(b) = read_bom(&t, &BomColumns::default(), unit) {
            let frame = CadFrame::parse(Some("1,2,3"), Some("-x,+z,+y"), Some("mm")).unwrap_or_default();
            let items = bom_items(&b, &frame, &["rib".to_string(), "spar".to_string()], true);
            let _ = place_masses(&items, &export_stations(), SpanShape::Chord);
        }
    }
}

/// OnShape mass-properties JSON bytes: no panic; a read response's bodies place on a wing.
pub fn onshape_json(data: &[u8]) {
    use wingbox::input::mass_items::{place_masses, SpanShape};
    use wingbox::input::onshape::{json_items, read_mass_json, CadFrame};
    let Ok(j) = read_mass_json(data, "fuzz.json") else { return };
    for frame in
        [CadFrame::default(), CadFrame::parse(Some("0,0,-5"), Some("+y,-x,+z"), Some("in")).unwrap_or_default()]
    {
        let items = json_items(&j, &frame, &["rib".to_string()], "fuzz.json");
        let _ = place_masses(&items, &export_stations(), SpanShape::Chord);
    }
}
