//! The first hour of a new user (issue 21): the template `wingbox init` writes, filled only
//! where its README table says a field is required, validates and sizes on the first try;
//! each of those fields is needed (leaving one out fails validate and size alike, naming it);
//! `wingbox validate` fails wherever `wingbox size` would before sizing; `wingbox init
//! --example` writes an aircraft that sizes as it is.

use std::path::Path;

use wingbox::analysis::{check_before_sizing, size, SizeOptions};
use wingbox::input::sheets::read_sheets;
use wingbox::input::table::{split_header, Cell};
use wingbox::input::{read_input, SheetSet};
use wingbox::report::input_workbook::sheets_workbook;

use crate::common::cli::run_in;

/// What the test fills, per required field: a rectangular wing of chord 2 m and span 20 m
/// (S = 40 m²), MTOW 5 000 kg, VC 100 m/s EAS, stringers 0.15 m / 100 mm², ribs 0.5 m, both
/// spar depths 0.24 m, uniform cl — the wing of `wingbox::model::example::rectangular_wing`.
fn value_of(sheet: &str, field: &str) -> Option<Vec<f64>> {
    let one = |v: f64| Some(vec![v]);
    match (sheet, split_header(field).0.as_str()) {
        ("Aircraft", "mtow") => one(5000.0),
        ("Aircraft", "s_ref") => one(40.0),
        ("Aircraft", "span") => one(20.0),
        ("Aircraft", "stringer_pitch") => one(0.15),
        ("Aircraft", "stringer_area") => one(1e-4),
        ("Aircraft", "rib_pitch") => one(0.5),
        ("Aircraft", "vc") => one(100.0),
        ("Stations", "y") => Some(vec![0.0, 5.0, 10.0]),
        ("Stations", "chord") => Some(vec![2.0; 3]),
        ("Stations", "cl") => Some(vec![0.5; 3]),
        ("Stations", "h_front" | "h_rear") => Some(vec![0.24; 3]),
        _ => None,
    }
}

/// The README table of the template: (sheet, field, when required).
fn required_fields(sheets: &SheetSet) -> Vec<(String, String, String)> {
    let t = sheets.table("README").unwrap().expect("the template has a README sheet");
    let col = |k: &str| t.find(k).unwrap_or_else(|| panic!("README column '{k}'"));
    let (s, f, w) = (col("sheet"), col("field"), col("required"));
    let text = |r, c| t.text(r, c).unwrap().unwrap_or_default();
    t.rows.iter().map(|r| (text(r, s), text(r, f), text(r, w))).collect()
}

/// `sheets` with the value of `(sheet, field)` written where the template has the field: the
/// value cell of its Aircraft row, or its Stations column (one row per value).
fn fill(sheets: &mut SheetSet, sheet: &str, field: &str, values: &[f64]) {
    let mut grid: Vec<Vec<Cell>> =
        sheets.raw().find(|(n, ..)| *n == sheet).map(|(_, _, _, g)| g.to_vec()).expect("template sheet");
    if sheet == "Aircraft" {
        let row = grid
            .iter_mut()
            .find(|r| r.first().and_then(Cell::as_text).as_deref() == Some(field))
            .unwrap_or_else(|| panic!("the template's Aircraft sheet has no row '{field}'"));
        row.resize(4, Cell::Empty);
        row[1] = Cell::Number(values[0]);
    } else {
        let key = split_header(field).0;
        let col = grid[0]
            .iter()
            .position(|h| h.as_text().is_some_and(|h| split_header(&h).0 == key))
            .unwrap_or_else(|| panic!("the template's {sheet} sheet has no column '{field}'"));
        for (i, v) in values.iter().enumerate() {
            if grid.len() <= i + 1 {
                grid.push(vec![Cell::Empty; grid[0].len()]);
            }
            grid[i + 1][col] = Cell::Number(*v);
        }
    }
    sheets.replace_grid(sheet, grid);
}

/// The template as `wingbox init` writes it, read back, with its README's required fields for
/// regulation part25 (the default) — all but `skip` — filled, written to `name` in `dir`.
fn filled_template(dir: &Path, skip: Option<usize>, name: &str) -> std::path::PathBuf {
    let template = dir.join("template.xlsx");
    if !template.exists() {
        let (code, text) = run_in(&["init", "template.xlsx"], dir);
        assert_eq!(code, 0, "{text}");
    }
    let mut sheets = read_sheets(&template).unwrap();
    let fields = required_fields(&sheets);
    for (i, (sheet, field, when)) in fields.iter().enumerate() {
        let applies = when == "always" || when.split([' ', ',']).any(|w| w == "part25");
        if Some(i) == skip || !applies {
            continue;
        }
        let values = value_of(sheet, field)
            .unwrap_or_else(|| panic!("the template asks for {sheet} {field} ({when}): give the test a value"));
        fill(&mut sheets, sheet, field, &values);
    }
    let path = dir.join(name);
    std::fs::write(&path, sheets_workbook(&sheets).unwrap()).unwrap();
    path
}

#[test]
fn the_template_filled_where_it_says_validates_and_sizes() {
    let dir = tempfile::tempdir().unwrap();
    let path = filled_template(dir.path(), None, "mine.xlsx");
    let (code, text) = run_in(&["validate", "mine.xlsx"], dir.path());
    assert_eq!(code, 0, "{text}");
    assert!(text.contains("1 mass case,"), "{text}");
    let (code, text) = run_in(&["size", "mine.xlsx", "-o", "mine-sized.xlsx"], dir.path());
    assert_eq!(code, 0, "{text}");
    // the empty optional sheets (MassCases among them) give the one default mass case, MTOW
    let ac = read_input(&path).unwrap().aircraft;
    assert_eq!(ac.mass_cases.len(), 1);
    assert_eq!((ac.mass_cases[0].name.as_str(), ac.mass_cases[0].mass_kg), ("MTOW", 5000.0));
    assert!(ac.tanks.is_empty() && ac.point_masses.is_empty() && ac.explicit_cases.is_empty());
    // the model is the rectangular wing of model::example: 5 000 kg on 40 m², VC 100 m/s
    assert_eq!((ac.s_ref_m2, ac.span_m, ac.speeds.vc_mps), (40.0, 20.0, Some(100.0)));
    assert_eq!(ac.stations.iter().map(|s| s.h_front_m).collect::<Vec<_>>(), vec![0.24; 3]);
}

#[test]
fn every_field_the_template_marks_is_needed_and_named_when_missing() {
    let dir = tempfile::tempdir().unwrap();
    let sheets = {
        filled_template(dir.path(), None, "all.xlsx");
        read_sheets(&dir.path().join("template.xlsx")).unwrap()
    };
    let fields = required_fields(&sheets);
    assert!(fields.len() >= 11, "{fields:?}");
    for (i, (sheet, field, _)) in fields.iter().enumerate() {
        let path = filled_template(dir.path(), Some(i), &format!("without-{i}.xlsx"));
        let checked = read_input(&path).and_then(|b| check_before_sizing(&b.aircraft).map(|_| ()));
        let e = checked.expect_err(&format!("validate passed without {sheet} {field}")).to_string();
        let key = split_header(field).0;
        assert!(e.contains(&key), "without {sheet} {field}: the message names no '{key}': {e}");
        assert!(e.contains(&format!("without-{i}.xlsx")) && e.contains(sheet.as_str()), "{e}");
        // and size fails with the same message (validate runs what size runs)
        let sized = read_input(&path).and_then(|b| size(&b.aircraft, &SizeOptions::default()).map(|_| ()));
        assert_eq!(sized.expect_err("size passed").to_string(), e);
    }
}

/// (what is wrong, Aircraft rows to add, Stations cl) where `validate` used to say ok and
/// `size` then failed.
type Rows = &'static [(&'static str, &'static str, &'static str)];
const SIZE_ONLY_FAILURES: &[(&str, Rows, f64, &str)] = &[
    ("vd not above vc", &[("vd", "90", "m/s")], 0.5, "Aircraft.csv line 9 (vd): vd = 90 m/s must be above vc"),
    ("md not above mc", &[("mc", "0.5", "-"), ("md", "0.45", "-")], 0.5, "md = 0.45 must be above mc = 0.5"),
    ("n_pos not above 1", &[("regulation", "custom", ""), ("n_pos", "0.9", "-")], 0.5, "n_pos = 0.9 must be above 1"),
];

#[test]
fn validate_refuses_what_size_refuses_before_sizing() {
    let dir = tempfile::tempdir().unwrap();
    for (what, rows, cl, expected) in SIZE_ONLY_FAILURES {
        let case = dir.path().join(what.replace(' ', "-"));
        std::fs::create_dir(&case).unwrap();
        let mut aircraft = "parameter,value,unit\nmtow,5000,kg\ns_ref,40,m2\nspan,20,m\nstringer_pitch,0.15,m\n\
                            stringer_area,100,mm2\nrib_pitch,0.5,m\nvc,100,m/s\n"
            .to_string();
        for (p, v, u) in rows.iter() {
            aircraft.push_str(&format!("{p},{v},{u}\n"));
        }
        std::fs::write(case.join("Aircraft.csv"), aircraft).unwrap();
        let stations = format!(
            "y [m],chord [m],cl [-],h_front [m],h_rear [m]\n0,2,{cl},0.24,0.24\n5,2,{cl},0.24,0.24\n10,2,{cl},0.24,0.24\n"
        );
        std::fs::write(case.join("Stations.csv"), stations).unwrap();
        let name = case.file_name().unwrap().to_str().unwrap();
        let (vcode, vtext) = run_in(&["validate", name], dir.path());
        let (scode, stext) = run_in(&["size", name, "-o", &format!("{name}.xlsx")], dir.path());
        assert_eq!((vcode, scode), (1, 1), "{what}: validate {vtext}\nsize {stext}");
        assert!(vtext.contains(expected) && vtext.contains(name), "{what}: {vtext}");
        assert_eq!(vtext, stext, "{what}: validate and size say the same");
    }
}

#[test]
fn a_missing_vc_names_the_aircraft_sheet_and_the_regulation() {
    let dir = tempfile::tempdir().unwrap();
    let path = filled_template(dir.path(), None, "mine.xlsx");
    let mut sheets = read_sheets(&path).unwrap();
    let mut grid: Vec<Vec<Cell>> = sheets.raw().find(|(n, ..)| *n == "Aircraft").unwrap().3.to_vec();
    for r in grid.iter_mut().filter(|r| r.first().and_then(Cell::as_text).as_deref() == Some("vc")) {
        r[1] = Cell::Empty;
    }
    sheets.replace_grid("Aircraft", grid);
    std::fs::write(&path, sheets_workbook(&sheets).unwrap()).unwrap();
    let (code, text) = run_in(&["validate", "mine.xlsx"], dir.path());
    assert_eq!(code, 1);
    assert!(text.contains("mine.xlsx: Aircraft"), "{text}");
    assert!(text.contains("vc is not given: regulation part25 needs it"), "{text}");
    assert!(!text.contains("§"), "no reference to an outside document: {text}");
}

#[test]
fn the_example_validates_and_sizes_as_it_is() {
    let dir = tempfile::tempdir().unwrap();
    let (code, text) = run_in(&["init", "--example", "example.xlsx"], dir.path());
    assert_eq!(code, 0, "{text}");
    let (code, text) = run_in(&["validate", "example.xlsx"], dir.path());
    assert_eq!(code, 0, "{text}");
    let (code, text) = run_in(&["size", "example.xlsx"], dir.path());
    assert_eq!(code, 0, "{text}");
    // the same aircraft as the bundled folder it is made from
    let mut a = read_input(&dir.path().join("example.xlsx")).unwrap().aircraft;
    let b = read_input(Path::new("aircraft/four-seater")).unwrap().aircraft;
    a.warnings.clone_from(&b.warnings);
    assert_eq!(a, b);
}

#[test]
fn the_bundled_aircraft_says_why_its_as_designed_margins_are_negative() {
    let dir = tempfile::tempdir().unwrap();
    let input = std::fs::canonicalize("aircraft/baruna.xlsx").unwrap();
    let input = input.to_str().unwrap();
    let (code, text) = run_in(&["size", input, "-o", "b.xlsx"], dir.path());
    assert_eq!(code, 0, "{text}");
    // five NEGATIVE as-designed margins (the thesis's uniform gauges), and the line naming
    // where the input says those thicknesses come from (its Sources sheet, Table 3.4)
    assert_eq!(text.matches("  NEGATIVE\n").count(), 5, "{text}");
    assert!(
        text.contains("NEGATIVE: the as-designed thicknesses of the input (Stations t_skin_upper … t_rib; Sources: Table 3.4 uniform sizing: skin 0.8 mm, spar web 1 mm, rib 1 mm)"),
        "{text}"
    );
    // the tip column says which station it shows: the 42nd of 43, y = 19.75 m
    assert!(text.contains("(tip: station 42 at y 19.75 m, the last that carries load"), "{text}");
    // -q prints the files written, and only them
    let (code, text) = run_in(&["size", input, "-o", "q.xlsx", "-q"], dir.path());
    assert_eq!((code, text.trim()), (0, "wrote: q.xlsx"));
}
