//! The `aero_file` parameter and `wingbox import` on the real sample files: each format sizes,
//! the mapping keeps the strip lift, and an imported table sizes exactly like the file.

use std::path::{Path, PathBuf};

use crate::common::cli;
use crate::common::samples::path as sample;

fn wingbox(args: &[&str]) -> (i32, String, String) {
    let out = cli::output(args);
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

/// A CSV-folder aircraft next to a copy of `aero` (the folder's parent holds the file).
fn aircraft_with(dir: &Path, stations_csv: &str, extra_params: &str) -> PathBuf {
    let ac = dir.join("wing");
    std::fs::create_dir_all(&ac).unwrap();
    std::fs::write(
        ac.join("Aircraft.csv"),
        format!(
            "parameter,value,unit\nmtow,1500,kg\ns_ref,15,m2\ncl_max,1.5,-\nvc,70,m/s\nstringer_pitch,120,mm\nstringer_area,40,mm2\nrib_pitch,400,mm\ncases,explicit,\n{extra_params}"
        ),
    )
    .unwrap();
    std::fs::write(ac.join("Stations.csv"), stations_csv).unwrap();
    std::fs::write(ac.join("LoadCases.csv"), "case,mass_case,n [-],v [m/s]\npull-up,MTOW,3.8,70\n").unwrap();
    ac
}

fn planform(semi_span: f64, chord: f64, n: usize) -> String {
    let mut s = String::from("y [m],chord [m],t_c [-]\n");
    for i in 0..n {
        let y = semi_span * i as f64 / (n - 1) as f64;
        s.push_str(&format!("{y},{chord},0.12\n"));
    }
    s
}

#[test]
fn every_aero_format_sizes_through_aero_file() {
    let dir = tempfile::tempdir().unwrap();
    for (file, semi, chord) in [
        ("jarc99_valcs1_vlm_v6.lod", 5.0, 1.0),
        ("openvsp_hershey_panel_v6.lod", 30.0, 5.0),
        ("xflr5_v661_DA62_MainWing_a=0.00_v=87.97ms.txt", 6.345, 0.95),
        ("xflr5_trimmed_csv_AoA0.csv", 10.85, 2.0),
        ("avl_openvsp_Hershey_AR10_AVL.fs.dat", 5.0, 1.0),
    ] {
        std::fs::copy(sample(file), dir.path().join(file)).unwrap();
        let ac = aircraft_with(
            dir.path(),
            &planform(semi, chord, 21),
            &format!("span,{},m\naero_file,{file},\n", 2.0 * semi),
        );
        let json = dir.path().join(format!("{file}.json"));
        let (code, out, err) = wingbox(&[
            "size",
            ac.to_str().unwrap(),
            "-o",
            dir.path().join("o.xlsx").to_str().unwrap(),
            "--json",
            json.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{file}: {err}");
        // the summary reports the lift integral before and after the mapping
        assert!(out.contains("aero_file") && out.contains("from the strips"), "{file}: {out}");
        let doc: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
        assert!(doc["sizing"]["t_skin_upper"][0].as_f64().unwrap() > 0.0);
        std::fs::remove_dir_all(&ac).unwrap();
    }
}

#[test]
fn imported_table_sizes_exactly_like_the_aero_file() {
    // `wingbox import` writes the strip centres; the same stations given with aero_file map the
    // strips onto themselves, so the loads are identical.
    let dir = tempfile::tempdir().unwrap();
    let file = "xflr5_v661_DA62_MainWing_a=0.00_v=87.97ms.txt";
    std::fs::copy(sample(file), dir.path().join(file)).unwrap();
    let imported = dir.path().join("imported.csv");
    let (code, _, err) =
        wingbox(&["import", dir.path().join(file).to_str().unwrap(), "-o", imported.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let table = std::fs::read_to_string(&imported).unwrap();
    let mut lines = table.lines();
    let header = lines.next().unwrap();
    assert_eq!(header, "y [m],chord [m],cl [-],cm [-],strip_width [m]");
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 23);
    // by hand: y, chord, cl, cm with a thickness ratio
    let by_hand: String = std::iter::once("y [m],chord [m],cl [-],cm [-],t_c [-]\n".to_string())
        .chain(rows.iter().map(|r| format!("{},{},{},{},0.12\n", r[0], r[1], r[2], r[3])))
        .collect();
    let from_file: String = std::iter::once("y [m],chord [m],t_c [-]\n".to_string())
        .chain(rows.iter().map(|r| format!("{},{},0.12\n", r[0], r[1])))
        .collect();
    let a = aircraft_with(&dir.path().join("a"), &by_hand, "span,12.69,m\n");
    let b = aircraft_with(dir.path(), &from_file, &format!("span,12.69,m\naero_file,{file},\n"));
    let run = |ac: &Path, tag: &str| {
        let json = dir.path().join(format!("{tag}.json"));
        let (code, _, err) = wingbox(&[
            "size",
            ac.to_str().unwrap(),
            "-q",
            "-o",
            dir.path().join(format!("{tag}.xlsx")).to_str().unwrap(),
            "--json",
            json.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
        let doc: serde_json::Value = serde_json::from_slice(&std::fs::read(json).unwrap()).unwrap();
        doc["loads"]["pull-up"].clone()
    };
    let (la, lb) = (run(&a, "a"), run(&b, "b"));
    for q in ["V", "M", "T"] {
        let (va, vb) = (la[q].as_array().unwrap(), lb[q].as_array().unwrap());
        for (x, y) in va.iter().zip(vb) {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!((x - y).abs() <= 1e-9 * x.abs().max(1.0), "{q}: {x} vs {y}");
        }
    }
}

#[test]
fn airfoil_parameter_gives_the_spar_depths() {
    // MS(1)-0317 at x/c 0.20 and 0.65: t/c 0.15426 and 0.12346 (importer test, from the file);
    // scaled by t_c/t_c_max = 0.12/0.17008.
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(sample("airfoil_ms317_uiuc.dat"), dir.path().join("ms317.dat")).unwrap();
    let mut st = String::from("y [m],chord [m],cl [-],t_c [-]\n");
    st.push_str("0,2,0.5,0.12\n7,1,0.3,0.12\n");
    let ac = aircraft_with(dir.path(), &st, "span,14,m\nairfoil,ms317.dat,\n");
    let bundle = wingbox::input::read_input(&ac).unwrap();
    let s = &bundle.aircraft.stations[0];
    let scale = 0.12 / 0.17008;
    assert!((s.h_front_m - 0.15426 * 2.0 * scale).abs() < 2e-4, "{}", s.h_front_m);
    assert!((s.h_rear_m - 0.12346 * 2.0 * scale).abs() < 2e-4, "{}", s.h_rear_m);
    // a missing airfoil file names the cell
    let bad = aircraft_with(&dir.path().join("x"), &st, "span,14,m\nairfoil,nope.dat,\n");
    let e = wingbox::input::read_input(&bad).unwrap_err().to_string();
    assert!(e.contains("Aircraft.csv line 11 (airfoil)") && e.contains("cannot read the airfoil file"), "{e}");
}

/// Issue 19: no output of `size` or `vn` replaces the aero file a cell names, whatever name and
/// option (`-o`, `--json`, `vn -o`, with `--force`): refused before anything is written, the
/// file and the folder as they were.
#[test]
fn no_output_replaces_the_aero_file() {
    let dir = tempfile::tempdir().unwrap();
    let file = "jarc99_valcs1_vlm_v6.lod";
    let aero = dir.path().join(file);
    std::fs::copy(sample(file), &aero).unwrap();
    let ac = aircraft_with(dir.path(), &planform(5.0, 1.0, 21), &format!("span,10,m\naero_file,{file},\n"));
    let (ac_s, aero_s) = (ac.to_str().unwrap(), aero.to_str().unwrap());
    let before = std::fs::read(&aero).unwrap();
    let names = || {
        let mut n: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        n.sort();
        n
    };
    let listed = names();
    for args in [
        vec!["size", ac_s, "-o", aero_s, "--force"],
        vec!["size", ac_s, "--no-workbook", "--json", aero_s, "--force"],
        vec!["vn", ac_s, "-o", aero_s, "--force"],
    ] {
        let (code, _, err) = wingbox(&args);
        assert_eq!(code, 1, "{args:?}: {err}");
        assert!(err.contains(&format!("refusing to overwrite the input file {aero_s}")), "{args:?}: {err}");
        assert_eq!(std::fs::read(&aero).unwrap(), before, "{args:?}");
        assert_eq!(names(), listed, "{args:?}");
    }
}
