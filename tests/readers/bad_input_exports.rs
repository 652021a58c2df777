//! Builds the exports part of the bad-input corpus, `tests/bad_inputs/exports/` (issue 20's
//! readers: OpenVSP `.vsp3`, Mass Properties and Comp Geom reports, OnShape BOMs and
//! mass-properties JSON, and folders of exports), and compares it with the committed files byte
//! for byte, as `bad_input_generate.rs` does for the rest of the corpus. Rebuild with
//!
//!     WINGBOX_REGENERATE=1 cargo test --test readers bad_input_exports
//!
//! `bad_input_exports_cases.rs` runs `wingbox import` on each entry.

use std::path::{Path, PathBuf};

use super::export_fixtures::{self as fx, BOM_CSV};
use crate::common::samples;
use crate::common::workspace::snapshot;

fn root() -> PathBuf {
    crate::common::root("tests/bad_inputs/exports")
}

/// A minimal `.vsp3` (the elements `src/input/openvsp/vsp3.rs` reads, as OpenVSP writes them):
/// one wing `name` of one section of span `span` and chord `chord`, rolled by `x_rotation_deg`.
pub fn small_vsp3(name: &str, span: f64, chord: f64, x_rotation_deg: f64) -> String {
    let section = |span: f64| {
        format!(
            "          <XSec>\n            <ParmContainer>\n              <XSec>\n                <Span Value=\"{span:.18e}\" ID=\"A\"/>\n\
             \x20               <Root_Chord Value=\"{chord:.18e}\" ID=\"B\"/>\n                <Tip_Chord Value=\"{chord:.18e}\" ID=\"C\"/>\n\
             \x20               <Sweep Value=\"0.0\" ID=\"D\"/>\n                <Sweep_Location Value=\"0.0\" ID=\"E\"/>\n\
             \x20               <Dihedral Value=\"0.0\" ID=\"F\"/>\n                <Twist Value=\"0.0\" ID=\"G\"/>\n\
             \x20             </XSec>\n            </ParmContainer>\n            <XSec>\n              <XSecCurve>\n\
             \x20               <ParmContainer>\n                  <XSecCurve>\n                    <ThickChord Value=\"0.12\" ID=\"H\"/>\n\
             \x20                 </XSecCurve>\n                </ParmContainer>\n                <XSecCurve>\n                  <Type>7</Type>\n\
             \x20               </XSecCurve>\n              </XSecCurve>\n            </XSec>\n          </XSec>\n"
        )
    };
    format!(
        "<?xml version=\"1.0\"?>\n<Vsp_Geometry>\n  <Version>5</Version>\n  <Vehicle>\n    <Geom>\n      <ParmContainer>\n\
         \x20       <ID>ABCDEFGHIJ</ID>\n        <Name>{name}</Name>\n        <Sym>\n          <Sym_Planar_Flag Value=\"2.0\" ID=\"S\"/>\n\
         \x20       </Sym>\n        <XForm>\n          <X_Rotation Value=\"{x_rotation_deg:.18e}\" ID=\"R\"/>\n        </XForm>\n\
         \x20       <WingGeom>\n          <TotalSpan Value=\"{:.18e}\" ID=\"T\"/>\n        </WingGeom>\n      </ParmContainer>\n\
         \x20     <GeomBase>\n        <TypeName>Wing</TypeName>\n        <ParentID>NONE</ParentID>\n      </GeomBase>\n\
         \x20     <WingGeom>\n        <XSecSurf>\n{}{}        </XSecSurf>\n      </WingGeom>\n    </Geom>\n  </Vehicle>\n</Vsp_Geometry>\n",
        2.0 * span,
        section(1.0),
        section(span)
    )
}

type Writer = Box<dyn Fn(&Path)>;

fn text(s: String) -> Writer {
    Box::new(move |p: &Path| std::fs::write(p, &s).unwrap())
}

/// The files of a folder entry.
fn folder(files: Vec<(&'static str, Vec<u8>)>) -> Writer {
    Box::new(move |p: &Path| {
        std::fs::create_dir_all(p).unwrap();
        for (n, b) in &files {
            std::fs::write(p.join(n), b).unwrap();
        }
    })
}

/// Every entry of `exports/`: path relative to it, and how to write it.
pub fn entries() -> Vec<(&'static str, Writer)> {
    let hershey = samples::text("openvsp_hershey.vsp3");
    let mp = samples::text("openvsp_pod_MassProps.txt");
    vec![
        ("vsp3_truncated.vsp3", text(hershey.split('\n').take(600).collect::<Vec<_>>().join("\n"))),
        (
            "vsp3_decimal_comma.vsp3",
            text(hershey.replacen("<Span Value=\"3.750000000000000000e+00\"", "<Span Value=\"3,75\"", 1)),
        ),
        (
            "vsp3_no_wing.vsp3",
            text(small_vsp3("Pod", 5.0, 2.0, 0.0).replace("<TypeName>Wing</TypeName>", "<TypeName>Pod</TypeName>")),
        ),
        (
            "vsp3_vertical_only.vsp3",
            text(small_vsp3("Fin", 3.0, 2.0, 90.0).replace("\"2.0\" ID=\"S\"", "\"0.0\" ID=\"S\"")),
        ),
        ("vsp3_not_xml.vsp3", text("<Vsp_Geometry><Vehicle><Geom></Vehicle>".into())),
        ("massprops_no_totals.txt", text(mp.split('\n').take(14).collect::<Vec<_>>().join("\n"))),
        ("massprops_text_in_number.txt", text(mp.replacen("7.648493402658952e+00", "7,648493402658952", 1))),
        ("compgeom.txt", text(samples::text("openvsp_pod_CompGeom.txt"))),
        ("bom_no_mass_column.csv", text(BOM_CSV.replace(",Mass,", ",Gewicht,"))),
        ("bom_mass_without_unit.csv", text(BOM_CSV.replace("412.5 kg", "412.5"))),
        ("bom_no_material.csv", text(BOM_CSV.replace("305.0 kg", "No value"))),
        ("bom_negative_quantity.xlsx", Box::new(|p: &Path| std::fs::write(p, bom_xlsx_negative()).unwrap())),
        ("mass_json_truncated.json", text(fx::MASS_JSON.chars().take(200).collect())),
        ("mass_json_no_mass.json", text("{\"bodies\": {\"JHD\": {\"hasMass\": false, \"mass\": [0, 0, 0]}}}\n".into())),
        (
            "folder_two_planforms",
            folder(vec![
                ("a.vsp3", small_vsp3("WingGeom", 10.0, 2.0, 0.0).into_bytes()),
                ("b.vsp3", small_vsp3("WingGeom", 12.0, 2.0, 0.0).into_bytes()),
            ]),
        ),
        (
            "folder_aero_too_short",
            // the trimmed XFLR5 CSV (tip 10.85 m) on a 20 m half-span
            folder(vec![
                ("wing.vsp3", small_vsp3("WingGeom", 20.0, 2.0, 0.0).into_bytes()),
                ("xflr5.csv", samples::sample("xflr5_trimmed_csv_AoA0.csv")),
            ]),
        ),
        (
            "folder_lod_in_feet",
            // the Hershey .lod (30 file units) on its model built in feet: 30 ft = 9.144 m
            folder(vec![
                ("wing.vsp3", small_vsp3("WingGeom", 9.144, 1.524, 0.0).into_bytes()),
                ("hershey.lod", samples::sample("openvsp_hershey_panel_v6.lod")),
            ]),
        ),
        ("folder_nothing", folder(vec![("notes.txt", b"nothing wingbox reads\n".to_vec())])),
    ]
}

/// The BOM workbook of the fixtures with a quantity of −2 in B2.
fn bom_xlsx_negative() -> Vec<u8> {
    use rust_xlsxwriter::{DocProperties, ExcelDateTime, Workbook};
    let mut wb = Workbook::new();
    wb.set_properties(&DocProperties::new().set_creation_datetime(&ExcelDateTime::from_ymd(2026, 1, 1).unwrap()));
    let ws = wb.add_worksheet().set_name("BOM").unwrap();
    for (r, line) in BOM_CSV.lines().enumerate() {
        for (c, cell) in line.split(',').enumerate() {
            let (r, c) = (r as u32, c as u16);
            match cell.parse::<f64>() {
                Ok(_) if (r, c) == (1, 1) => ws.write_number(r, c, -2.0).unwrap(),
                Ok(v) if r > 0 => ws.write_number(r, c, v).unwrap(),
                _ if !cell.is_empty() => ws.write_string(r, c, cell).unwrap(),
                _ => ws,
            };
        }
    }
    wb.save_to_buffer().unwrap()
}

fn write_all(dir: &Path) {
    for (rel, write) in entries() {
        let p = dir.join(rel);
        if p.is_dir() {
            std::fs::remove_dir_all(&p).unwrap();
        }
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        write(&p);
    }
}

#[test]
fn bad_input_exports_are_generated() {
    if std::env::var_os("WINGBOX_REGENERATE").is_some() {
        write_all(&root());
    }
    let tmp = tempfile::tempdir().unwrap();
    write_all(tmp.path());
    let (generated, committed) = (snapshot(tmp.path()), snapshot(&root()));
    let missing: Vec<&PathBuf> = generated.keys().filter(|k| !committed.contains_key(*k)).collect();
    let extra: Vec<&PathBuf> = committed.keys().filter(|k| !generated.contains_key(*k)).collect();
    let differ: Vec<&PathBuf> =
        generated.iter().filter(|(k, g)| committed.get(*k).is_some_and(|c| c != *g)).map(|(k, _)| k).collect();
    assert!(
        missing.is_empty() && extra.is_empty() && differ.is_empty(),
        "tests/bad_inputs/exports/ is not what bad_input_exports.rs writes (if intended: WINGBOX_REGENERATE=1 \
         cargo test --test readers bad_input_exports, and delete the extra files)\nmissing {missing:?}\nextra {extra:?}\ndiffer {differ:?}"
    );
    assert_eq!(entries().len(), 18);
}
