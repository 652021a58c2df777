//! Issue 19 item 3, the resource model (`wingbox::report::capacity`): its byte estimates are
//! upper bounds of what wingbox writes (checked here against the files written for the bundled
//! aircraft), and a run whose Loads sheet or JSON would exceed its limit is refused before any
//! load is computed, the message naming the cases, where they come from, the stations and the
//! limit, with nothing written.

use std::path::Path;
use std::process::Command;

use wingbox::report::capacity;

use crate::common::cli::run_in as wingbox;
use crate::common::workspace::baruna as workspace;

/// The V-n diagrams (mass cases × altitudes) of an aircraft workbook.
fn diagrams(input: &Path) -> u64 {
    let ac = wingbox::input::read_input(input).unwrap().aircraft;
    (ac.mass_cases.len() * ac.altitudes_m.len().max(1)) as u64
}

/// The per-diagram bytes of `wingbox vn` and `wingbox gust` and the JSON of `wingbox size`
/// stay within the estimates the refusals use, on Baruna-1 and the MALE UAV.
#[test]
fn estimates_bound_the_files_written() {
    let ws = workspace();
    let p = ws.path();
    for input in ["aircraft/baruna.xlsx", "aircraft/male-uav.xlsx"] {
        let input = crate::common::root(input);
        let input_s = input.display().to_string();
        let n = diagrams(&input);
        for (command, per_panel) in [("vn", capacity::VN_DIAGRAM_BYTES), ("gust", capacity::GUST_STUDY_BYTES)] {
            let out = p.join(format!("{command}.svg"));
            let (code, text) = wingbox(&[command, &input_s, "-o", &out.display().to_string(), "--force"], p);
            assert_eq!(code, 0, "{text}");
            let bytes = std::fs::metadata(&out).unwrap().len();
            assert!(bytes <= n * per_panel, "{input_s} {command}: {bytes} B for {n} panels > {per_panel} B each");
            // a bound, not a gross overestimate: each panel is at least a quarter of it
            assert!(4 * bytes >= n * per_panel, "{input_s} {command}: {bytes} B for {n} panels");
        }
        let json = p.join("r.json");
        let (code, text) = wingbox(
            &["size", &input_s, "--no-workbook", "--json", &json.display().to_string(), "--quiet", "--force"],
            p,
        );
        assert_eq!(code, 0, "{text}");
        let doc: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        let cases = doc["cases"].as_array().unwrap().len();
        let stations = doc["stations"].as_array().unwrap().len();
        let bytes = std::fs::metadata(&json).unwrap().len();
        let bound = capacity::json_bytes(cases, stations);
        assert!(bytes <= bound, "{input_s}: JSON of {bytes} B for {cases} cases on {stations} stations > {bound} B");
    }
}

/// Baruna-1 refined to `n` stations in `dir/fine` (`scripts/refine_stations.py`).
fn refined(dir: &Path, n: usize) {
    let script = crate::common::root("scripts/refine_stations.py");
    let status =
        Command::new("python3").arg(script).args(["baruna", &n.to_string(), "fine"]).current_dir(dir).status().unwrap();
    assert!(status.success());
}

/// Baruna-1 on 25 000 stations with 400 more explicit load cases (`--cases both`): the Loads
/// sheet would need about 12 million rows (Excel holds 1 048 576), and even the JSON (V, M and T
/// of every case at every station) would exceed wingbox's 1 GiB. Each is refused before any
/// load is computed, naming the cases, the mass cases and altitudes they are generated from,
/// the explicit ones, the stations and the limit; nothing is written. (Without the extra cases
/// the JSON fits: `reliability_outputs::twenty_thousand_stations` writes it at 20 000.)
#[test]
fn runs_beyond_a_sheet_or_a_file_are_refused_with_the_numbers() {
    let ws = workspace();
    let p = ws.path();
    refined(p, 25_000);
    let load_cases = p.join("fine/LoadCases.csv");
    let mut text = std::fs::read_to_string(&load_cases).unwrap();
    for i in 0..400 {
        text.push_str(&format!("extra-{i},MTOW,2.0,134.5,0\n"));
    }
    std::fs::write(&load_cases, text).unwrap();
    let mut ac = wingbox::input::read_input(&p.join("fine")).unwrap().aircraft;
    ac.cases_mode = wingbox::model::CasesMode::Both;
    let (m, a) = (ac.mass_cases.len(), ac.altitudes_m.len().max(1));
    let stations = ac.stations.len();
    let (_, cases) = wingbox::analysis::load_cases(&ac).unwrap();
    let c = cases.len();
    let explicit = cases.iter().filter(|k| k.kind == wingbox::model::CaseKind::Explicit).count();
    assert_eq!(explicit, 405, "the 5 explicit cases of Baruna-1 and the 400 added");
    let generated = c - explicit;
    assert!(c * stations + 1 > capacity::MAX_SHEET_ROWS, "{c} cases × {stations} stations fit a sheet");
    assert!(capacity::json_max_cases(stations) < c, "{c} cases fit the JSON on {stations} stations");
    let named = format!(
        "{c} load cases ({generated} generated from {m} mass cases × {a} altitudes, {explicit} explicit) on {stations} \
         stations: "
    );
    let before = super::reliability_outputs::snapshot(p);
    for (args, limit, most) in [
        (
            vec!["size", "fine", "--cases", "both", "-o", "fine.xlsx", "--quiet"],
            "the Loads sheet of the workbook holds a row per case and station, and a sheet holds at most 1048576 \
             rows (Excel); write --json with --no-workbook",
            capacity::loads_sheet_max_cases(stations),
        ),
        (
            vec!["size", "fine", "--cases", "both", "--no-workbook", "--json", "big.json", "--quiet"],
            "the JSON holds V, M and T per case and station, and wingbox writes files of up to 1024 MB",
            capacity::json_max_cases(stations),
        ),
    ] {
        let (code, text) = wingbox(&args, p);
        assert_eq!(code, 1, "{text}");
        let says = format!("{named}{limit}, so at most {most} cases; use fewer mass cases, altitudes or stations");
        assert!(text.contains(&says), "expected {says:?} in\n{text}");
        assert!(super::reliability_outputs::snapshot(p) == before, "{args:?} changed the folder");
    }
}
