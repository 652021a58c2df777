//! Issue 20 items 6–7: the OpenVSP Mass Properties and Comp Geom reports (the real pod samples,
//! and a 777-9 report built from the writer's layout), OnShape BOMs (CSV, XLSX, structured) and
//! mass-properties JSON (built from OnShape's documented columns and schema: see
//! `export_fixtures.rs`), each read, and its masses placed on a planform: point masses, the
//! wing structure spread over the stations (its trapezoid integral the half-wing mass), the
//! rest listed with the reason.

use wingbox::input::aero::FileFormat;
use wingbox::input::exports::{classify, import_file, ExportOptions, Kind};
use wingbox::input::mass_items::{place_masses, MassItem, SpanShape, SpanStation};
use wingbox::input::onshape::{bom_items, json_items, read_bom, read_mass_json, BomColumns, CadFrame};
use wingbox::input::openvsp::{
    mass_props_items, read_comp_geom, read_mass_props, read_vsp3, wing_planform, Refinement,
};
use wingbox::input::sheets::{parse_csv_bytes, read_workbook_bytes};
use wingbox::input::table::{Cell, Table};

use super::export_fixtures::{self as fx, BOM_CSV};
use crate::common::{close, samples};

/// The trapezoid ∫ m' dy over the stations.
fn trapezoid(st: &[SpanStation], m: &[f64]) -> f64 {
    st.windows(2).zip(m.windows(2)).map(|(s, v)| 0.5 * (v[0] + v[1]) * (s[1].y_m - s[0].y_m)).sum()
}

/// The stations of a `.vsp3` sample's main wing.
fn wing_stations(file: &str) -> Vec<SpanStation> {
    let m = read_vsp3(&samples::sample(file), file).unwrap();
    let p = wing_planform(&m, &Default::default(), 1.0, Refinement::default()).unwrap();
    p.stations.iter().map(|s| SpanStation { y_m: s.y_m, chord_m: s.chord_m, t_c: s.t_c }).collect()
}

#[test]
fn pod_mass_props_sample_reads_its_own_totals() {
    // the sample: one row PodGeom 7.648493402658952, Totals 7.648493402661171
    let mp = read_mass_props(&samples::sample("openvsp_pod_MassProps.txt"), "pod.txt").unwrap();
    assert_eq!((mp.num_comps, mp.components.len()), (1, 1));
    let pod = &mp.components[0];
    assert_eq!((pod.name.as_str(), pod.mass, pod.line), ("PodGeom", 7.648493402658952, 13));
    assert!(close(mp.component_mass_sum(), mp.totals.mass, 1e-9 * mp.totals.mass));
    assert_eq!(pod.cg[0], 4.276376947987694);
    assert_eq!(pod.inertia[1], 3.333791137041359e1);
    // on the centreline: carried by the fuselage
    let items = mass_props_items(&mp, 1.0, 1.0, None, None);
    let st = wing_stations("openvsp_hershey.vsp3");
    let placed = place_masses(&items, &st, SpanShape::SectionArea);
    assert!(placed.point_masses.is_empty() && placed.wing_half_kg == 0.0);
    assert!(
        placed.not_placed[0].contains("PodGeom") && placed.not_placed[0].contains("on the centreline"),
        "{:?}",
        placed.not_placed
    );
    // the Comp Geom reports of the same pod: areas and volumes (txt rounded to 3 decimals)
    let txt = read_comp_geom(&samples::sample("openvsp_pod_CompGeom.txt"), "cg.txt").unwrap();
    let csv = read_comp_geom(&samples::sample("openvsp_pod_CompGeom.csv"), "cg.csv").unwrap();
    assert_eq!(txt.components, vec![("PodGeom".to_string(), [29.924, 29.924, 7.647, 7.647])]);
    assert_eq!(csv.components, vec![("PodGeom".to_string(), [29.924158, 29.924158, 7.647161, 7.647161])]);
    assert_eq!(csv.totals, Some([29.924158, 29.924158, 7.647161, 7.647161]));
    // the Comp Geom volume 7.647161 is the Mass Properties volume 7.6484934 to 0.02 %
    assert!((7.647161 / mp.totals.volume - 1.0).abs() < 2e-4);
}

#[test]
fn mass_props_of_the_777_place_the_engines_and_spread_the_wing() {
    let mp = read_mass_props(fx::massprops_777().as_bytes(), "777_MassProps.txt").unwrap();
    // five rows, three components (Wing and engine listed once per mirrored copy)
    assert_eq!((mp.num_comps, mp.components.len()), (5, 3));
    assert_eq!((mp.components[0].copies, mp.components[1].copies), (2, 2));
    assert_eq!(mp.component_mass_sum(), 143_000.0);
    let model = read_vsp3(&samples::sample("openvsp_boeing_777-9x_ref.vsp3"), "777.vsp3").unwrap();
    let items = mass_props_items(&mp, 1.0, 1.0, Some("Wing"), Some(&model));
    let st = wing_stations("openvsp_boeing_777-9x_ref.vsp3");
    let placed = place_masses(&items, &st, SpanShape::SectionArea);
    // the wing: both halves (36 000 kg), 18 000 per half, spread ∝ t_c·c²: its trapezoid is 18 000
    assert_eq!(placed.wing_half_kg, 18_000.0);
    assert!(close(trapezoid(&st, &placed.mass_per_m), 18_000.0, 1e-9 * 18_000.0));
    // ∝ t_c·c²: root (t_c 0.12, c 15.828) against the first break (t_c 0.10, c 8.729)
    let first_break = st.iter().position(|s| close(s.chord_m, 8.729166666666666, 1e-9)).unwrap();
    let want = (0.12 * 15.828333333333333f64.powi(2)) / (0.10 * 8.729166666666666f64.powi(2));
    assert!(close(placed.mass_per_m[0] / placed.mass_per_m[first_break], want, 1e-12));
    // the engine pair: half at the component's Y_Location 10.705179999999999 (the .vsp3), x = cgX
    assert_eq!(placed.point_masses.len(), 1);
    let e = &placed.point_masses[0];
    assert_eq!((e.name.as_str(), e.y_m, e.x_m, e.mass_kg), ("engine", 10.705179999999999, 28.0, 8500.0));
    assert!(placed.not_placed.iter().any(|n| n.starts_with("fuselage") && n.contains("on the centreline")));
    // in pounds: the mass unit scales the masses and the inertias, lengths stay
    let lb = mass_props_items(&mp, 1.0, 0.45359237, Some("Wing"), Some(&model));
    assert!(close(lb[1].mass_kg, 17_000.0 * 0.45359237, 1e-9));
}

fn bom_table(csv: &str) -> Table {
    Table::from_grid("bom.csv", "bom", parse_csv_bytes(csv.as_bytes(), "bom.csv").unwrap(), 1, 0).unwrap()
}

#[test]
fn onshape_bom_csv_and_xlsx_give_the_same_parts_and_the_wing_structure() {
    let csv = read_bom(&bom_table(BOM_CSV), &BomColumns::default(), 1.0).unwrap();
    assert_eq!(csv.parts.len(), 8);
    assert!(close(csv.total_kg(), fx::BOM_TOTAL_KG, 1e-9));
    assert_eq!(csv.parts[5].position_cad, Some([2.0, 8.0, -1.0]));
    // the XLSX export of the same table
    let set = read_workbook_bytes(&fx::bom_xlsx(), "bom.xlsx").unwrap();
    let xlsx = read_bom(&set.required_table("BOM").unwrap(), &BomColumns::default(), 1.0).unwrap();
    assert_eq!(
        xlsx.parts.iter().map(|p| (p.quantity, p.mass_kg)).collect::<Vec<_>>(),
        csv.parts.iter().map(|p| (p.quantity, p.mass_kg)).collect::<Vec<_>>()
    );
    assert_eq!(classify(&fx::bom_xlsx(), "bom.xlsx"), Kind::BomWorkbook);
    assert_eq!(classify(BOM_CSV.as_bytes(), "bom.csv"), Kind::Text(FileFormat::OnShapeBomCsv));
    // on the Hershey wing: the wing parts halved (whole aircraft), spread ∝ c; one engine each side
    let words: Vec<String> = wingbox::input::mass_items::WING_PART_WORDS.iter().map(|s| s.to_string()).collect();
    let items = bom_items(&csv, &CadFrame::default(), &words, true);
    let st = wing_stations("openvsp_hershey.vsp3");
    let placed = place_masses(&items, &st, SpanShape::Chord);
    assert_eq!(placed.wing_half_kg, fx::BOM_WING_HALF_KG);
    assert!(close(trapezoid(&st, &placed.mass_per_m), fx::BOM_WING_HALF_KG, 1e-9 * fx::BOM_WING_HALF_KG));
    // the Hershey chord is 5 everywhere: m' = 2527.5/30 = 84.25 kg/m
    assert!(placed.mass_per_m.iter().all(|m| close(*m, 84.25, 1e-12)));
    assert_eq!(
        placed.point_masses.iter().map(|p| (p.name.as_str(), p.y_m, p.mass_kg)).collect::<Vec<_>>(),
        vec![("Engine starboard", 8.0, 1850.0)]
    );
    assert!(placed.not_placed.iter().any(|n| n.starts_with("Engine port") && n.contains("port side")));
    assert!(placed.not_placed.iter().any(|n| n.starts_with("Fuselage") && n.contains("centreline")));
}

#[test]
fn structured_bom_counts_leaves_times_their_parents() {
    let b = read_bom(&bom_table(fx::STRUCTURED_BOM_CSV), &BomColumns::default(), 1.0).unwrap();
    assert_eq!(b.assemblies, 1);
    // 2·2·100 + 2·10·5 + 40 = 540 (the Wing box row's own 460 kg not added again)
    assert!(close(b.total_kg(), 540.0, 1e-12));
    assert_eq!(b.parts.iter().map(|p| p.quantity).collect::<Vec<_>>(), vec![4.0, 20.0, 1.0]);
}

#[test]
fn bom_errors_name_the_cell_and_the_columns() {
    let cases = [
        (
            BOM_CSV.replace("412.5 kg", "412.5"),
            "bom.csv line 2, column Mass: the mass 412.5 of part 'Front spar' has no unit",
        ),
        (
            BOM_CSV.replace("412.5 kg", "No value"),
            "bom.csv line 2, column Mass: expected a mass such as '0.125 kg' in 'Mass' for part 'Front spar'",
        ),
        (BOM_CSV.replace("412.5 kg", "412.5 kN"), "bom.csv line 2, column Mass: mass of part 'Front spar'"),
        (
            BOM_CSV.replace(",Mass,", ",Gewicht,"),
            "bom.csv line 1: expected a mass column (a header named mass or weight), found the headers Item, Quantity",
        ),
        (
            BOM_CSV.replace("1,2,P-001", "1,-2,P-001"),
            "bom.csv line 2, column Quantity: expected a quantity ≥ 0, found -2",
        ),
    ];
    for (text, want) in cases {
        let e = read_bom(&bom_table(&text), &BomColumns::default(), 1.0).unwrap_err().to_string();
        assert!(e.contains(want), "expected '{want}', got: {e}");
    }
    // the unit in the header: 412.5 lb
    let lb = BOM_CSV.replace(",Mass,", ",Weight (lb),").replace("412.5 kg", "412.5");
    let b = read_bom(&bom_table(&lb), &BomColumns::default(), 1.0).unwrap();
    assert!(close(b.parts[0].mass_kg, 412.5 * 0.45359237, 1e-12));
    // a user-mapped column
    let mut cols = BomColumns::default();
    cols.map("mass=Gewicht").unwrap();
    let b = read_bom(&bom_table(&BOM_CSV.replace(",Mass,", ",Gewicht,")), &cols, 1.0).unwrap();
    assert!(close(b.total_kg(), fx::BOM_TOTAL_KG, 1e-9));
    assert!(cols.map("colour=Farbe").unwrap_err().contains("unknown BOM field 'colour'"));
}

#[test]
fn onshape_mass_json_through_the_cad_frame() {
    let j = read_mass_json(fx::MASS_JSON.as_bytes(), "mp.json").unwrap();
    assert_eq!((j.bodies.len(), j.all_mass_kg), (3, Some(132.0)));
    // Σ bodies 120 + 6 + 6 = the '-all-' total
    assert_eq!(j.bodies.iter().map(|b| b.mass_kg).sum::<f64>(), 132.0);
    let frame = CadFrame::parse(None, Some("-x,+z,+y"), None).unwrap();
    let words = vec!["rib".to_string()];
    let items: Vec<MassItem> = json_items(&j, &frame, &words, "mp.json");
    // CAD (−2.5, −1.2, 8.0) → aircraft (2.5, 8.0, −1.2); CAD Iyy (up) is the aircraft's Izz
    assert_eq!(items[0].cg_m, Some([2.5, 8.0, -1.2]));
    assert_eq!(items[0].inertia_kgm2, Some([10.0, 20.0, 30.0, 0.0, 0.0, 0.0]));
    assert!(items[1].wing_structure && !items[2].wing_structure);
    let st = wing_stations("openvsp_hershey.vsp3");
    let placed = place_masses(&items, &st, SpanShape::Chord);
    assert_eq!(placed.wing_half_kg, 6.0);
    assert_eq!(
        placed.point_masses.iter().map(|p| (p.name.as_str(), p.y_m, p.x_m)).collect::<Vec<_>>(),
        vec![("Nacelle", 8.0, 2.5)]
    );
    assert!(placed.not_placed.iter().any(|n| n.starts_with("Rib 3 (mirror)") && n.contains("port side")));
    // errors
    for (bad, want) in [
        ("{\"bodies\": {}}", "mp.json: the mass-properties response has no body"),
        ("{\"parts\": []}", "mp.json: expected an OnShape mass-properties response"),
        (
            "{\"bodies\": {\"A\": {\"mass\": [1], \"centroid\": [0, 0]}}}",
            "body 'A': expected at least 3 numbers in 'centroid', found 2",
        ),
        ("{\"bodies\": {\"A\": {\"hasMass\": false}}}", "body 'A': has no mass"),
        ("{\"bodies\": ", "mp.json:1: expected JSON"),
    ] {
        let e = read_mass_json(bad.as_bytes(), "mp.json").unwrap_err().to_string();
        assert!(e.contains(want), "expected '{want}', got: {e}");
    }
}

#[test]
fn reports_and_exports_are_told_apart_and_explained() {
    let dir = tempfile::tempdir().unwrap();
    let opts = ExportOptions::default();
    for (name, want) in [
        (
            "openvsp_pod_CompGeom.txt",
            "an OpenVSP Comp Geom report: a geometry report (wetted areas and volumes), which holds no spanwise loads",
        ),
        ("openvsp_pod_CompGeom.csv", "an OpenVSP Comp Geom report"),
        (
            "jarc99_valcs1_vlm_v6.history",
            "a VSPAERO .history file (convergence totals): totals only, no spanwise loads",
        ),
    ] {
        let e = import_file(&samples::path(name), None, &opts).unwrap_err().to_string();
        assert!(e.contains(want), "{name}: {e}");
    }
    // the aero reader names the new kinds instead of 'cannot tell the format'
    let e =
        wingbox::input::aero::read_aero(&samples::sample("openvsp_pod_MassProps.txt"), "m.txt", &Default::default())
            .unwrap_err();
    assert!(
        e.to_string()
            .contains("this is an OpenVSP Mass Properties report (masses), which holds masses, not spanwise loads (`wingbox import` reads it)"),
        "{e}"
    );
    let e = wingbox::input::aero::read_aero(&samples::sample("openvsp_hershey.vsp3"), "h.vsp3", &Default::default())
        .unwrap_err();
    assert!(
        e.to_string().contains(
            "this is an OpenVSP .vsp3 model (geometry), which holds no spanwise loads (`wingbox import` reads it)"
        ),
        "{e}"
    );
    // a mass file alone: point masses, the wing structure reported and not spread
    let bom = dir.path().join("bom.csv");
    std::fs::write(&bom, BOM_CSV).unwrap();
    let imp = import_file(&bom, None, &opts).unwrap();
    assert_eq!(imp.sheets.len(), 1);
    let (name, grid) = &imp.sheets[0];
    assert_eq!(name, "PointMasses");
    assert_eq!(
        grid[1][..4],
        [Cell::Text("Engine starboard".into()), Cell::Number(8.0), Cell::Number(2.0), Cell::Number(1850.0)]
    );
    assert!(
        imp.report_lines()[0].contains("the wing structure is not spread without a planform"),
        "{:?}",
        imp.report_lines()
    );
}
