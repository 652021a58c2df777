//! Sizes beyond what wingbox analyses are refused with a message, never by running out of
//! memory: files over 1 GB (sparse files, so the test writes nothing), more than 100 000
//! stations, CSV sheets of more than 1 048 576 lines, and workbooks whose parts would inflate
//! beyond 512 MB (the zip bomb of the corpus).

use std::path::Path;

use crate::common::cli::run_in as wingbox;

fn sparse(path: &Path, len: u64) {
    std::fs::File::create(path).unwrap().set_len(len).unwrap();
}

fn minimal_csv(dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(
        dir.join("Aircraft.csv"),
        "parameter,value,unit\nmtow,5000,kg\ns_ref,40,m2\nspan,20,m\nvc,100,m/s\nstringer_pitch,0.15,m\nstringer_area,100,mm2\nrib_pitch,0.5,m\n",
    )
    .unwrap();
}

#[test]
fn files_over_one_gigabyte_are_refused_before_reading() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path();
    sparse(&p.join("huge.xlsx"), (1 << 30) + 1);
    let (code, text) = wingbox(&["validate", "huge.xlsx"], p);
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("huge.xlsx: file is 1024 MB; wingbox reads input files up to 1024 MB"), "{text}");
    minimal_csv(&p.join("folder"));
    sparse(&p.join("folder/Stations.csv"), (1 << 30) + 1);
    let (code, text) = wingbox(&["validate", "folder"], p);
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("folder/Stations.csv: file is 1024 MB; wingbox reads input files up to 1024 MB"), "{text}");
    // an aero file through the library
    sparse(&p.join("huge.lod"), (1 << 30) + 1);
    let e = wingbox::input::aero::read_aero_file(&p.join("huge.lod"), &Default::default()).unwrap_err().to_string();
    assert!(e.contains("huge.lod: file is 1024 MB; wingbox reads input files up to 1024 MB"), "{e}");
}

#[test]
fn more_than_100_000_stations_in_a_csv_folder_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("many");
    minimal_csv(&f);
    let mut s = String::from("y [m],chord [m],cl [-],h_front [m],h_rear [m]\n");
    for i in 0..100_001 {
        s.push_str(&format!("{},2,0.5,0.24,0.24\n", i as f64 * 1e-4));
    }
    std::fs::write(f.join("Stations.csv"), s).unwrap();
    let (code, text) = wingbox(&["validate", "many"], dir.path());
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("many/Stations.csv: 100001 stations: wingbox accepts at most 100000"), "{text}");
}

#[test]
fn csv_sheets_beyond_the_line_and_cell_limits_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("long");
    minimal_csv(&f);
    // 1 048 578 lines, mostly blank: each would be a grid row
    let mut s = String::from("y [m],chord [m]\n0,1\n");
    s.push_str(&"\n".repeat(1_048_575));
    s.push_str("1,1\n");
    std::fs::write(f.join("Stations.csv"), s).unwrap();
    let (code, text) = wingbox(&["validate", "long"], dir.path());
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("long/Stations.csv:1048578: more than 1048576 lines"), "{text}");
    // 5 000 001 cells on few lines
    let g = dir.path().join("wide");
    minimal_csv(&g);
    let row = vec!["1"; 100_000].join(",");
    let mut s = String::new();
    for _ in 0..51 {
        s.push_str(&row);
        s.push('\n');
    }
    std::fs::write(g.join("Stations.csv"), s).unwrap();
    let (code, text) = wingbox(&["validate", "wide"], dir.path());
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("wide/Stations.csv:51: more than 5000000 cells"), "{text}");
}

/// Reading a 40 000-line CSV sheet takes linear time (the line bookkeeping once counted every
/// newline from the start of the file for every record: quadratic).
#[test]
fn csv_line_bookkeeping_is_linear() {
    let mut s = String::from("a,b\n");
    for i in 0..40_000 {
        s.push_str(&format!("{i},{i}\n\n"));
    }
    let t = std::time::Instant::now();
    let grid = wingbox::input::sheets::parse_csv_bytes(s.as_bytes(), "x.csv").unwrap();
    assert_eq!(grid.len(), 1 + 2 * 40_000 - 1);
    assert!(t.elapsed().as_secs_f64() < 5.0, "{:?}", t.elapsed());
}

/// A file named in a cell (`aero_file`, `airfoil`) that is a device or a folder is refused:
/// `/dev/zero` would otherwise be read without end.
#[cfg(unix)]
#[test]
fn files_named_in_cells_must_be_regular_files() {
    let dir = tempfile::tempdir().unwrap();
    // the message of each: the cell, the file as resolved (a relative name from the folder's
    // parent, here the working directory), and why; a folder is refused by the same check as a
    // device, before any read
    for (param, value, message) in [
        ("aero_file", "/dev/zero", "line 9 (aero_file): cannot read the aero file: /dev/zero: not a regular file"),
        ("airfoil", "/dev/zero", "line 9 (airfoil): cannot read the airfoil file '/dev/zero': not a regular file"),
        ("aero_file", ".", "line 9 (aero_file): cannot read the aero file: ./.: not a regular file"),
    ] {
        let f = dir.path().join(format!("{param}{}", value.len()));
        minimal_csv(&f);
        let mut a = std::fs::read_to_string(f.join("Aircraft.csv")).unwrap();
        a.push_str(&format!("{param},{value},\n"));
        std::fs::write(f.join("Aircraft.csv"), a).unwrap();
        std::fs::write(
            f.join("Stations.csv"),
            "y [m],chord [m],cl [-],h_front [m],h_rear [m]\n0,2,0.5,0.24,0.24\n10,2,0.5,0.24,0.24\n",
        )
        .unwrap();
        let t = std::time::Instant::now();
        let (code, text) = wingbox(&["validate", f.file_name().unwrap().to_str().unwrap()], dir.path());
        assert_eq!(code, 1, "{param}={value}: {text}");
        let folder = f.file_name().unwrap().to_str().unwrap();
        assert!(text.contains(&format!("error: {folder}/Aircraft.csv {message}")), "{param}={value}: {text}");
        assert!(t.elapsed().as_secs() < 10);
    }
}
