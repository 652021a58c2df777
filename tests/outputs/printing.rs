//! Printed workbooks (issue 21): every sheet of the results workbook and of the sweep workbook
//! has a page setup (A4, an orientation, a scale to the page width, the sheet and aircraft name
//! in the page header, the page number in the footer); the Summary sheet is the first, holds
//! what `wingbox size` prints (NEGATIVE as-designed margins in red) and fits one page.

use std::io::Read;
use std::path::Path;

use calamine::{open_workbook_auto, Data, Reader};

use crate::common::cli::output as wingbox;
use crate::common::root;
use crate::common::workbook::size_baruna;

/// (sheet name, worksheet XML) of every sheet of `path`, in workbook order.
fn sheet_xml(path: &Path) -> Vec<(String, String)> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let mut read = |name: &str| {
        let mut s = String::new();
        zip.by_name(name).unwrap().read_to_string(&mut s).unwrap();
        s
    };
    let book = read("xl/workbook.xml");
    let names: Vec<String> =
        book.split("<sheet name=\"").skip(1).map(|s| s.split('"').next().unwrap().to_string()).collect();
    names.iter().enumerate().map(|(i, n)| (n.clone(), read(&format!("xl/worksheets/sheet{}.xml", i + 1)))).collect()
}

/// Every sheet has A4 page setup, fit to the page width, and the header/footer of
/// `report::sheet::print_setup` with `aircraft` in the centre.
fn assert_printable(path: &Path, aircraft: Option<&str>) {
    for (name, xml) in sheet_xml(path) {
        let setup = xml.split("<pageSetup").nth(1).unwrap_or_else(|| panic!("{name}: no page setup"));
        let setup = setup.split("/>").next().unwrap();
        assert!(setup.contains("paperSize=\"9\"") && setup.contains("orientation="), "{name}: {setup}");
        assert!(xml.contains("<pageSetUpPr fitToPage=\"1\"/>"), "{name}: not scaled to the page width");
        let header = match aircraft {
            Some(a) => format!("<oddHeader>&amp;L&amp;A&amp;C{a}&amp;R&amp;F</oddHeader>"),
            None => "<oddHeader>&amp;L&amp;A&amp;R&amp;F</oddHeader>".to_string(),
        };
        assert!(xml.contains(&header), "{name}: page header {header} missing");
        assert!(xml.contains("<oddFooter>&amp;Cpage &amp;P of &amp;N</oddFooter>"), "{name}: page footer");
    }
}

#[test]
fn every_sheet_of_the_results_workbook_prints_with_sheet_and_aircraft_name() {
    let dir = tempfile::tempdir().unwrap();
    let (xlsx, _) = size_baruna(dir.path(), false);
    assert_printable(&xlsx, Some("Baruna-1"));
    let sheets = sheet_xml(&xlsx);
    assert_eq!(sheets[0].0, "Summary");
    assert!(sheets.iter().any(|(n, _)| n == "Stiffness"));
    // the Summary sheet fits one page: fitToWidth and fitToHeight both default to 1
    let summary = &sheets[0].1;
    let setup = summary.split("<pageSetup").nth(1).unwrap().split("/>").next().unwrap();
    assert!(!setup.contains("fitToHeight") && !setup.contains("fitToWidth"), "{setup}");
}

#[test]
fn the_summary_sheet_holds_what_the_console_shows() {
    let dir = tempfile::tempdir().unwrap();
    let input = root("aircraft/baruna.xlsx");
    let out = dir.path().join("b.xlsx");
    let run = wingbox(&["size", input.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert!(run.status.success());
    let console = String::from_utf8_lossy(&run.stdout).to_string();
    let mut book = open_workbook_auto(&out).unwrap();
    let range = book.worksheet_range("Summary").unwrap();
    let cells: Vec<String> = range
        .rows()
        .filter_map(|r| match r.first() {
            Some(Data::String(s)) => Some(s.clone()),
            _ => None,
        })
        .collect();
    // every console line but the files written (and the blank ones), in order, in column A
    let wanted: Vec<&str> = console.lines().filter(|l| !l.starts_with("wrote: ") && !l.is_empty()).collect();
    let start = cells.iter().position(|c| c == wanted[0]).expect("the console block");
    assert_eq!(&cells[start..start + wanted.len()], wanted.as_slice());
    // and the design speeds of every V-n diagram (2 mass cases × 2 altitudes)
    let speeds =
        cells.iter().filter(|c| c.trim_start().starts_with("MTOW at ") || c.trim_start().starts_with("MZFW at "));
    assert_eq!(speeds.count(), 4);
    // NEGATIVE lines are red: their cells use a format with a red font
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
    let mut styles = String::new();
    zip.by_name("xl/styles.xml").unwrap().read_to_string(&mut styles).unwrap();
    assert!(styles.contains("FFC00000"), "a red font in the styles");
}

#[test]
fn every_sheet_of_the_sweep_workbook_prints() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.xlsx");
    let input = root("aircraft/baruna.xlsx");
    let args = ["sweep", input.to_str().unwrap(), "--vary", "rib_pitch=0.5,0.6", "-q", "-o", out.to_str().unwrap()];
    assert!(wingbox(&args).status.success());
    assert_printable(&out, None);
}

#[test]
fn the_sweep_chart_has_a_series_per_material_with_its_lightest_variant() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m.xlsx");
    let input = root("aircraft/baruna.xlsx");
    let args = [
        "sweep",
        input.to_str().unwrap(),
        "--vary",
        "skin_material=AL2024-T3,AL7075-T6",
        "--vary",
        "rib_pitch=0.5,0.6,0.7",
        "-q",
        "-o",
        out.to_str().unwrap(),
    ];
    assert!(wingbox(&args).status.success());
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
    let mut chart = String::new();
    zip.by_name("xl/charts/chart1.xml").unwrap().read_to_string(&mut chart).unwrap();
    let names: Vec<&str> = chart.split("<c:v>").skip(1).filter_map(|s| s.split("</c:v>").next()).collect();
    // one series per skin material, three points each (rib pitch on x), and per material its
    // lightest variant with every margin ≥ 0 when it has one
    for m in ["AL2024-T3", "AL7075-T6"] {
        assert!(names.contains(&m), "{names:?}");
    }
    let series = chart.matches("<c:ser>").count();
    let lightest = names.iter().filter(|n| n.ends_with(": lightest with every MS ≥ 0")).count();
    assert_eq!(series, 2 + lightest, "{names:?}");
    let mut book = open_workbook_auto(&out).unwrap();
    let data = book.worksheet_range("Chart").unwrap();
    let points = data.rows().skip(2).filter(|r| r.iter().any(|c| matches!(c, Data::Float(_)))).count();
    assert_eq!(points, 3, "three rib pitches per material");
}
