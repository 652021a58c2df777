//! Issue 20 items 3–4 on the real samples: an aero file whose span does not fit the Stations
//! planform is an error naming both extents (and, for a file without units, the unit that
//! fits); an empty `cm` column counts as not given; the file's cm is moved to each station's
//! `x_ac`, so the torque does not depend on where `x_ac` is put.

use std::path::{Path, PathBuf};

use wingbox::input::read_input;

use crate::common::samples::path as sample;
use crate::common::{close, rel};

/// A CSV-folder aircraft in `dir/wing` whose parent holds a copy of sample `aero`.
fn aircraft(dir: &Path, aero: &str, stations_csv: &str, extra: &str, semi_span: f64) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::copy(sample(aero), dir.join(aero)).unwrap();
    let ac = dir.join("wing");
    std::fs::create_dir_all(&ac).unwrap();
    std::fs::write(
        ac.join("Aircraft.csv"),
        format!(
            "parameter,value,unit\nmtow,1500,kg\ns_ref,15,m2\nspan,{},m\ncl_max,1.5,-\nvc,70,m/s\nstringer_pitch,120,mm\n\
             stringer_area,40,mm2\nrib_pitch,400,mm\ncases,explicit,\naero_file,{aero},\n{extra}",
            2.0 * semi_span
        ),
    )
    .unwrap();
    std::fs::write(ac.join("Stations.csv"), stations_csv).unwrap();
    std::fs::write(ac.join("LoadCases.csv"), "case,mass_case,n [-],v [m/s]\npull-up,MTOW,3.8,70\n").unwrap();
    ac
}

/// 21 stations to `semi_span` of chord `chord`, leading edge swept by `tan_le`, with `extra`
/// columns (header, value per station).
fn stations(semi_span: f64, chord: f64, tan_le: f64, extra: &[(&str, &str)]) -> String {
    let mut s = String::from("y [m],chord [m],x_le [m],t_c [-]");
    for (h, _) in extra {
        s += &format!(",{h}");
    }
    s.push('\n');
    for i in 0..21 {
        let y = semi_span * i as f64 / 20.0;
        s += &format!("{y},{chord},{},0.12", y * tan_le);
        for (_, v) in extra {
            s += &format!(",{v}");
        }
        s.push('\n');
    }
    s
}

fn warnings_of(ac: &Path) -> String {
    read_input(ac).unwrap().aircraft.warnings.join("\n")
}

#[test]
fn xflr5_file_shorter_than_the_wing_is_refused_with_both_extents() {
    // the DA62 export (strip centres to 6.3450 m, rebuilt tip edge 6.48380 m:
    // tests/readers/import_xflr5.rs) applied to a 10 m half-span
    let dir = tempfile::tempdir().unwrap();
    let file = "xflr5_v661_DA62_MainWing_a=0.00_v=87.97ms.txt";
    let ac = aircraft(dir.path(), file, &stations(10.0, 0.95, 0.0, &[]), "", 10.0);
    let e = read_input(&ac).unwrap_err().to_string();
    assert!(e.contains("Aircraft.csv line 11 (aero_file)"), "{e}");
    assert!(e.contains("the aero file does not fit the Stations planform: its span does not fit the wing"), "{e}");
    assert!(e.contains("the file's tip lies at y = 6.3450 … 6.4838 m"), "{e}");
    assert!(e.contains("the Stations planform ends at y = 10.0000 m"), "{e}");
    // 1 − 6.4838/10 = 35.2 % of the span without lift
    assert!(e.contains("would get no lift (35.2 % of the semi-span)"), "{e}");
    assert!(e.contains("XFLR5 writes metres"), "{e}");
    // the same file on its own wing (tip 6.345 m) is accepted and says how it fits
    let ok = aircraft(&dir.path().join("ok"), file, &stations(6.345, 0.95, 0.0, &[]), "", 6.345);
    let w = warnings_of(&ok);
    assert!(
        w.contains("fit: file tip 6.3450 … 6.4838 m (outermost strip centre … edge), stations' tip 6.3450 m"),
        "{w}"
    );
}

#[test]
fn vspaero_model_in_feet_needs_its_unit_and_the_unit_is_suggested() {
    // the Hershey wing (half-span 30, chord 5 in the file's unit) built as 30 ft = 9.144 m
    let dir = tempfile::tempdir().unwrap();
    let lod = "openvsp_hershey_panel_v6.lod";
    let st = stations(9.144, 1.524, 0.0, &[]);
    let e = read_input(&aircraft(dir.path(), lod, &st, "", 9.144)).unwrap_err().to_string();
    assert!(e.contains("its span does not fit the wing"), "{e}");
    assert!(e.contains("file units taken as m"), "{e}");
    assert!(e.contains("the file's lift outboard of y = 9.1440 m would be dropped"), "{e}");
    assert!(e.contains("the file's lengths look like ft: set aero_length_unit = ft"), "{e}");
    let ac = aircraft(&dir.path().join("ft"), lod, &st, "aero_length_unit,ft,\n", 9.144);
    let w = warnings_of(&ac);
    // the sample's strip sum 59.599264 (tests/readers/import_vspaero.rs) in ft², as m²
    let want = 59.599264 * 0.3048 * 0.3048;
    let got: f64 = w.split("∫cl·c dy = ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
    assert!(close(got, want, 5e-6), "{got} vs {want}");
}

#[test]
fn an_empty_cm_column_counts_as_not_given() {
    // jarc wing: 35° leading-edge sweep, chord 1, half-span 5 (its DegenGeom cross sections)
    let dir = tempfile::tempdir().unwrap();
    let lod = "jarc99_valcs1_vlm_v6.lod";
    let tan35 = 35f64.to_radians().tan();
    let cm_of = |sub: &str, extra: &[(&str, &str)]| {
        let ac = aircraft(&dir.path().join(sub), lod, &stations(5.0, 1.0, tan35, extra), "", 5.0);
        let b = read_input(&ac).unwrap();
        (b.aircraft.stations.iter().map(|s| s.cm).collect::<Vec<f64>>(), b.aircraft.warnings.join("\n"))
    };
    let (none, w) = cm_of("none", &[]);
    let (empty, w_empty) = cm_of("empty", &[("cm [-]", "")]);
    let (zeros, w_zeros) = cm_of("zeros", &[("cm [-]", "0")]);
    assert_eq!(none, empty);
    assert!(w.contains("cm from the aero file (the file's cm is about its moment reference point (0, 0, 0) m: moved to each station's x_ac (cm + Cz·(x_le + x_ac·c − 0)/c))"), "{w}");
    assert!(w_empty.contains("cm from the aero file"), "{w_empty}");
    assert!(w_zeros.contains("cm from the Stations sheet's cm column (the aero file's is not used)"), "{w_zeros}");
    assert!(zeros.iter().all(|&c| c == 0.0));
    // the file's Cmy reaches −2.03 about the reference point, and Cmy + Cz·(x_c/4 − Xcg)/c is
    // within 0.03 of zero on every strip (src/input/aero/vspaero.rs): so at x_ac = c/4
    assert!(none.iter().all(|c| c.abs() < 0.03) && none.iter().any(|c| c.abs() > 1e-4), "{none:?}");
}

/// Root torque of the one explicit case of `ac` \[N m\].
fn root_torque(ac: &Path) -> f64 {
    let a = read_input(ac).unwrap().aircraft;
    let (_, cases) = wingbox::analysis::load_cases(&a).unwrap();
    let r = wingbox::analysis::standard::run(&a, cases).unwrap();
    r.loads.cases[0].t_nm[0]
}

#[test]
fn torque_with_the_files_cm_does_not_depend_on_x_ac() {
    // M_y = ∫ l·(x_ref − x_ac) dη + ∫ q·c²·cm dη (docs/method.md §5.3). With cm moved from c/4
    // to x_ac, cm_ac = cm_c/4 + cl·(x_ac − 0.25), so raising x_ac by Δ lowers the first term by
    // ∫ l·Δ·c and raises the second by ∫ q·c²·cl·Δ = ∫ l·Δ·c: the torque is unchanged. That
    // holds with the lift as given (l = q·cl·c); trim scales the lift and not cm.
    let dir = tempfile::tempdir().unwrap();
    let fs = "avl_openvsp_Hershey_AR10_AVL.fs.dat";
    let as_given = "lift_scaling,as-given,\n";
    let st = |x_ac: &str| stations(5.0, 1.0, 0.0, &[("x_ac [-]", x_ac)]);
    let quarter = aircraft(&dir.path().join("a"), fs, &st("0.25"), as_given, 5.0);
    let forty = aircraft(&dir.path().join("b"), fs, &st("0.40"), as_given, 5.0);
    let (ta, tb) = (root_torque(&quarter), root_torque(&forty));
    assert!(rel(tb, ta) < 1e-9, "{ta} vs {tb}");
    // and the lift's lever arm does move: with the Stations' own cm (0) the torques differ
    let own = |sub: &str, x_ac: &str| {
        let st = stations(5.0, 1.0, 0.0, &[("x_ac [-]", x_ac), ("cm [-]", "0")]);
        root_torque(&aircraft(&dir.path().join(sub), fs, &st, as_given, 5.0))
    };
    assert!(rel(own("c", "0.40"), own("d", "0.25")) > 1e-3);
}
