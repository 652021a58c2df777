//! What `wingbox import` says about each entry of `tests/bad_inputs/exports/` (built by
//! `bad_input_exports.rs`): exit code 1 and a message naming the file and line (or sheet cell,
//! or JSON body) and what was expected; for folders, the files in conflict or the extents that
//! do not fit. Every entry must have a case here.

use crate::common::cli;

/// (entry, parts of the message).
const CASES: &[(&str, &[&str])] = &[
    ("vsp3_truncated.vsp3", &["exports/vsp3_truncated.vsp3:600: the XML ends inside <Vsp_Geometry><Vehicle><Geom>"]),
    ("vsp3_decimal_comma.vsp3", &["exports/vsp3_decimal_comma.vsp3:584: expected a number in the Value of <Span>, found '3,75'"]),
    ("vsp3_no_wing.vsp3", &["exports/vsp3_no_wing.vsp3: no wing in the model (components: Pod 'Pod')"]),
    ("vsp3_vertical_only.vsp3", &["exports/vsp3_vertical_only.vsp3: no lifting surface to take as the wing", "vertical: its sections rise"]),
    ("vsp3_not_xml.vsp3", &["exports/vsp3_not_xml.vsp3:1: expected well-formed XML"]),
    ("massprops_no_totals.txt", &["exports/massprops_no_totals.txt: no 'Totals' row"]),
    ("massprops_text_in_number.txt", &["exports/massprops_text_in_number.txt:13: expected a number for 'Mass' (field 2)", "decimal comma"]),
    ("compgeom.txt", &["exports/compgeom.txt: an OpenVSP Comp Geom report: a geometry report", "no spanwise loads and no masses"]),
    ("bom_no_mass_column.csv", &["exports/bom_no_mass_column.csv line 1: expected a mass column", "--bom-column mass="]),
    ("bom_mass_without_unit.csv", &["exports/bom_mass_without_unit.csv line 2, column Mass: the mass 412.5 of part 'Front spar' has no unit"]),
    ("bom_no_material.csv", &["exports/bom_no_material.csv line 3, column Mass: expected a mass such as '0.125 kg' in 'Mass' for part 'Rear spar', found \"No value\"", "assign one"]),
    ("bom_negative_quantity.xlsx", &["exports/bom_negative_quantity.xlsx: BOM!B2 (Quantity): expected a quantity ≥ 0, found -2"]),
    ("mass_json_truncated.json", &["exports/mass_json_truncated.json:", "expected JSON (OnShape mass properties)"]),
    ("mass_json_no_mass.json", &["exports/mass_json_no_mass.json: body 'JHD': has no mass"]),
    ("folder_two_planforms", &["exports/folder_two_planforms/a.vsp3, tests/bad_inputs/exports/folder_two_planforms/b.vsp3: several planform files"]),
    (
        "folder_aero_too_short",
        &["xflr5.csv: the aero file does not fit the Stations planform: its span does not fit the wing", "the Stations planform ends at y = 20.0000 m", "XFLR5 writes metres"],
    ),
    (
        "folder_lod_in_feet",
        &["hershey.lod: the aero file does not fit the Stations planform", "the file's lengths look like ft: set aero_length_unit = ft (or --length-unit ft)"],
    ),
    ("folder_nothing", &["exports/folder_nothing: no export wingbox reads in this folder", "notes.txt"]),
];

#[test]
fn wingbox_import_on_every_exports_entry() {
    let mut failures = Vec::new();
    for (entry, parts) in CASES {
        let path = format!("tests/bad_inputs/exports/{entry}");
        let out = cli::output(&["import", &path]);
        let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
        eprintln!("{entry}: {text}");
        if out.status.code() != Some(1) || text.contains("panicked") {
            failures.push(format!("{entry}: exit {:?}\n{text}", out.status.code()));
            continue;
        }
        let missing: Vec<&&str> = parts.iter().filter(|p| !text.contains(**p)).collect();
        if !missing.is_empty() {
            failures.push(format!("{entry}: missing {missing:?} in\n  {text}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_exports_entry_has_a_case() {
    let entries: Vec<String> = std::fs::read_dir(crate::common::root("tests/bad_inputs/exports"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let missing: Vec<&String> = entries.iter().filter(|e| !CASES.iter().any(|c| c.0 == e.as_str())).collect();
    assert!(missing.is_empty(), "exports entries without a case: {missing:?}");
    assert_eq!(entries.len(), CASES.len());
}
