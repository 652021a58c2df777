//! Issue 20 items 1–2: files of a whole aircraft (wing, horizontal and vertical tail) read with
//! no options take the main wing and say so; `--surface` picks another; a fin is never chosen;
//! AVL rows of a fin with cl = 0 (blank `C.P.x/c`) and damaged rows of surfaces not chosen do
//! not block the wing.
//!
//! Files: `wyattkac_aircraft_vlm_v6.lod` is a real VSPAERO 6.x run of a whole aircraft (all five
//! sets named `WingGeom`, every Cl 0 at AoA 0). The loaded copies and the AVL and XFLR5
//! aircraft are built here from the real samples and the writers' formats (AVL `aoutput.f`
//! FORMAT 217 `(2X,I4,11(1X,F8.4),1X,F8.3)`, C.P.x/c left out when cl = 0; XFLR5 one table per
//! wing), since no real loaded full-aircraft file of each is in the repository.

use wingbox::input::aero::{read_aero, AeroOptions, HalfWing, SurfaceSelector};
use wingbox::input::avl::read_avl;
use wingbox::input::vspaero::read_lod;

use crate::common::close;
use crate::common::samples::{self, edit_line};

const AIRCRAFT_LOD: &str = "wyattkac_aircraft_vlm_v6.lod";

/// The aircraft `.lod` with each set's `Cl` (column 8) replaced by `cl_of(set)`.
fn loaded_lod(cl_of: impl Fn(i64) -> f64) -> String {
    samples::text(AIRCRAFT_LOD)
        .split('\n')
        .map(|l| {
            let t: Vec<&str> = l.split_whitespace().collect();
            match (t.len(), t.first().and_then(|s| s.parse::<i64>().ok())) {
                (16, Some(set)) if l.starts_with("        ") => {
                    let mut row = format!("{set:9}");
                    for (k, v) in t.iter().enumerate().skip(1) {
                        let v: f64 = if k == 7 { cl_of(set) } else { v.parse().unwrap() };
                        row += &format!(" {v:9.5}");
                    }
                    row + " "
                }
                _ => l.to_string(),
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The (Yavg, Chord) rows of set `set` of the aircraft `.lod`, by awk over the file:
/// `awk '$1==1 && NF==16 {print $4, $6}' wyattkac_aircraft_vlm_v6.lod`.
fn set_rows(set: i64) -> Vec<(f64, f64)> {
    samples::text(AIRCRAFT_LOD)
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .filter(|t| t.len() == 16 && t[0] == set.to_string())
        .map(|t| (t[3].parse().unwrap(), t[5].parse().unwrap()))
        .collect()
}

/// Σ c·Δy of a half by hand: each centre the midpoint of its strip from the root edge 0
/// (both halves in the file), e_i = 2·y_i − e_(i−1) (`src/input/aero/mod.rs`).
fn half_area(rows: &[(f64, f64)]) -> f64 {
    let mut edge = 0.0;
    let mut area = 0.0;
    for &(y, c) in rows {
        let next = 2.0 * y - edge;
        area += c * (next - edge);
        edge = next;
    }
    area
}

#[test]
fn real_aircraft_lod_takes_the_wing_and_names_what_it_passed_over() {
    let lod = read_lod(&samples::sample(AIRCRAFT_LOD), AIRCRAFT_LOD).unwrap();
    assert_eq!(lod.cases[0].sets.len(), 5);
    let a = lod.select(&AeroOptions::default()).unwrap();
    let d = &a.surface_description;
    assert!(d.starts_with("sets 1, 2 'WingGeom' (starboard half, y > 0); sets 1, 2 'WingGeom' taken as the main wing, the largest lifting surface with its mirror half"), "{d}");
    assert!(d.contains("sets 3, 4 'WingGeom' (area"), "{d}");
    assert!(
        d.contains("set 5 'WingGeom' (area") && d.contains("vertical: its strips spread 2.2973 in z and 0 in y"),
        "{d}"
    );
    // set 1 of the file: 11 strips, y 0.29198 … 6.19273 (awk above)
    let rows = set_rows(1);
    assert_eq!(a.strips.len(), 11);
    assert!(a.strips.iter().zip(&rows).all(|(s, r)| s.y_m == r.0 && s.chord_m == r.1));
    assert!(close(a.strip_area_m2(), half_area(&rows), 1e-12), "{} vs {}", a.strip_area_m2(), half_area(&rows));
    // every Cl of the file is 0.00000 at AoA 0: the span loading is zero, as is the Comp-table CL
    assert_eq!(a.cl_c_integral_m2(), 0.0);
    assert_eq!(a.file_totals.as_ref().map(|t| t.cl), Some(0.0));
    // --surface 5 is the fin alone: refused at its strips, which lie at one span position
    let e = lod.select(&AeroOptions { surface: SurfaceSelector::Number(5), ..Default::default() }).unwrap_err();
    assert!(e.to_string().contains("two strips at the same span position"), "{e}");
    // by name: the three surfaces are all 'WingGeom', so the name keeps the main-wing rule
    let n = lod.select(&AeroOptions { surface: SurfaceSelector::Name("winggeom".into()), ..Default::default() });
    assert_eq!(n.unwrap().strips.len(), 11);
    // First: the first surface, sets 1 and 2
    let f = lod.select(&AeroOptions { surface: SurfaceSelector::First, ..Default::default() }).unwrap();
    assert!(f.surface_description.starts_with("sets 1, 2 'WingGeom' (starboard half"));
}

#[test]
fn loaded_aircraft_lod_integral_is_the_wings_alone() {
    // wing Cl 0.5, horizontal tail −0.2, fin 0.3: any strip of the tails in the sum would show
    let text = loaded_lod(|set| match set {
        1 | 2 => 0.5,
        3 | 4 => -0.2,
        _ => 0.3,
    });
    let a = read_aero(text.as_bytes(), "aircraft.lod", &AeroOptions::default()).unwrap();
    assert_eq!((a.half, a.strips.len()), (HalfWing::Starboard, 11));
    // Σ Cl·c·Δy = 0.5 · Σ c·Δy of set 1 (hand sum above)
    let want = 0.5 * half_area(&set_rows(1));
    assert!(close(a.cl_c_integral_m2(), want, 1e-12), "{} vs {want}", a.cl_c_integral_m2());
    // the horizontal tail on request: sets 3 and 4, Cl −0.2
    let t = read_aero(
        text.as_bytes(),
        "aircraft.lod",
        &AeroOptions { surface: SurfaceSelector::Number(3), ..Default::default() },
    )
    .unwrap();
    assert!(close(t.cl_c_integral_m2(), -0.2 * half_area(&set_rows(3)), 1e-12));
}

/// An AVL 3.3x FS file of a whole aircraft: the Hershey wing of the sample (surface 1) with its
/// `(YDUP)` copy, a horizontal tail (4 strips, chord 0.4, cl 0.05) with its copy, and a fin
/// (4 strips at Yle = 0, cl = 0, so AVL leaves C.P.x/c blank). `fin_row` replaces the fin's
/// rows, to damage one.
fn avl_aircraft(fin_row: impl Fn(usize, String) -> String) -> String {
    let t = samples::text("avl_openvsp_Hershey_AR10_AVL.fs.dat");
    let lines: Vec<&str> = t.split('\n').collect();
    let mut out: Vec<String> = lines[..40].iter().map(|s| s.to_string()).collect();
    let header = lines[19].to_string();
    let block = |n: usize, name: &str, area: f64, cl_surf: f64| {
        vec![
            String::new(),
            format!("  Surface # {n}     {name}"),
            "     # Chordwise =  8   # Spanwise =  4     First strip =  1".to_string(),
            format!("     Surface area = {area:11.6}       Ave. chord =    0.400000"),
            "     CLsurf  =   0.00100     Clsurf  =   0.00000".to_string(),
            String::new(),
            "  Forces referred to Ssurf, Cave about hinge axis thru LE".to_string(),
            format!("     CLsurf  = {cl_surf:9.5}     CDsurf  =   0.00000"),
            String::new(),
            " Strip Forces referred to Strip Area, Chord".to_string(),
            header.clone(),
        ]
    };
    // Wing (YDUP): the sample's rows at −Yle
    out.extend(block(2, "Wing (YDUP)", 5.0, 0.08567));
    for l in &lines[20..40] {
        let v: Vec<&str> = l.split_whitespace().collect();
        out.push(format!("  {:>4}  -{}  {}", v[0].parse::<i64>().unwrap() + 20, v[1], v[2..].join("  ")));
    }
    let tail_row = |j: usize, y: f64| {
        format!(
            "  {j:4} {y:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.3}",
            0.4, 0.1, 0.02, 0.001, 0.05, 0.05, 0.0001, 0.0, 0.0, -0.0125, 0.25
        )
    };
    for (n, name, sign) in [(3, "Horizontal Tail", 1.0), (4, "Horizontal Tail (YDUP)", -1.0)] {
        out.extend(block(n, name, 0.4, 0.05));
        for k in 0..4 {
            out.push(tail_row(40 + 4 * (n - 3) + k + 1, sign * (0.125 + 0.25 * k as f64)));
        }
    }
    out.extend(block(5, "Fin", 0.48, 0.0));
    for k in 0..4 {
        // 12 values: cl = 0, C.P.x/c not printed (aoutput.f: XCP = 999 outside (−1, 2))
        let row = format!(
            "  {:4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4}",
            49 + k,
            0.0,
            0.6,
            0.12,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0001,
            0.0,
            0.0,
            0.0
        );
        out.push(fin_row(k, row));
    }
    out.push(lines[40].to_string());
    out.join("\n")
}

#[test]
fn avl_aircraft_with_blank_fin_cp_takes_the_wing() {
    let text = avl_aircraft(|_, r| r);
    let fs = read_avl(text.as_bytes(), "aircraft.fs").unwrap();
    assert_eq!(fs.surfaces.len(), 5);
    let fin = &fs.surfaces[4];
    assert_eq!((fin.strips.len(), fin.strips[0].cp_x_c, fin.row_error.is_none()), (4, None, true));
    assert_eq!(fs.surfaces[0].strips[0].cp_x_c, Some(0.248767));
    let a = fs.select(&AeroOptions::default()).unwrap();
    // the sample's own sum (tests/readers/import_avl.rs, awk): Σ cl·Area = 0.4283530
    assert!(close(a.cl_c_integral_m2(), 0.4283530, 5e-8), "{}", a.cl_c_integral_m2());
    let d = &a.surface_description;
    assert!(d.starts_with("surfaces 1 'Wing', 2 'Wing (YDUP)' (starboard half, y > 0); surfaces 1 'Wing', 2 'Wing (YDUP)' taken as the main wing"), "{d}");
    assert!(d.contains("surfaces 3 'Horizontal Tail', 4 'Horizontal Tail (YDUP)' (area 0.80000, both halves)"), "{d}");
    assert!(d.contains("surface 5 'Fin' (area 0.48000, vertical: its 4 strips all lie at y = 0"), "{d}");
    // the tail on request: 4 strips of Area 0.1, cl 0.05 → Σ = 0.02
    let t = fs.select(&AeroOptions { surface: SurfaceSelector::Name("horizontal tail".into()), ..Default::default() });
    assert!(close(t.unwrap().cl_c_integral_m2(), 0.02, 1e-12));
}

#[test]
fn avl_rows_of_surfaces_not_chosen_need_not_parse() {
    // a fin row with text in a number: the wing still reads; the fin, asked for, is refused there
    let text = avl_aircraft(|k, r| if k == 1 { r.replacen("0.6000", "0.6OOO", 1) } else { r });
    let fs = read_avl(text.as_bytes(), "aircraft.fs").unwrap();
    assert!(close(fs.select(&AeroOptions::default()).unwrap().cl_c_integral_m2(), 0.4283530, 5e-8));
    let e = fs.select(&AeroOptions { surface: SurfaceSelector::Number(5), ..Default::default() }).unwrap_err();
    assert!(e.to_string().contains("aircraft.fs:114: expected a number for 'Chord' (field 3), found '0.6OOO'"), "{e}");
    // 12 values where cl ≠ 0 and C.P.x/c would be printed: a value is missing, not a blank C.P.
    let shifted = edit_line(&samples::text("avl_openvsp_Hershey_AR10_AVL.fs.dat"), 25, |l| {
        l.rsplit_once("   ").map(|(a, _)| a.to_string()).unwrap()
    });
    let e = read_avl(shifted.as_bytes(), "a.fs").unwrap().select(&AeroOptions::default()).unwrap_err();
    assert!(
        e.to_string().contains("a.fs:25: expected 13 values in an AVL strip row (header at line 20), found 12"),
        "{e}"
    );
}

/// The DA62 export with an `Elevator` table (both halves, chord 0.5, Cl 0.1) and a `Fin` table
/// (one side, chord 0.8, Cl 0) after the main wing, as XFLR5 writes one table per wing.
fn xflr5_aircraft() -> Vec<u8> {
    let t = samples::latin1("xflr5_v661_DA62_MainWing_a=0.00_v=87.97ms.txt");
    let lines: Vec<&str> = t.split('\n').collect();
    let header = lines[20];
    let row = |y: f64, c: f64, cl: f64| {
        format!("   {y:7.4}     {c:6.4}    -1.000    {cl:8.6}    0.006000    0.010000   -0.100000   -0.050000     0.5000    0.0200    0.5000    0.0000")
    };
    let mut out: Vec<String> = lines[..67].iter().map(|s| s.to_string()).collect();
    out.push(String::new());
    out.push("Elevator".into());
    out.push(header.to_string());
    for y in [-1.5, -0.9, -0.3, 0.3, 0.9, 1.5] {
        out.push(row(y, 0.5, 0.1));
    }
    out.push(String::new());
    out.push("Fin".into());
    out.push(header.to_string());
    for y in [0.2, 0.6, 1.0] {
        out.push(row(y, 0.8, 0.0));
    }
    out.extend(lines[67..].iter().map(|s| s.to_string()));
    out.join("\n").chars().map(|c| c as u8).collect()
}

#[test]
fn xflr5_aircraft_takes_the_main_wing() {
    let bytes = xflr5_aircraft();
    let a = read_aero(&bytes, "plane.txt", &AeroOptions::default()).unwrap();
    // the DA62 sample alone (tests/readers/import_xflr5.rs): Σ Cl·c·Δy = 5.812129
    assert!(close(a.cl_c_integral_m2(), 5.812129, 5e-7), "{}", a.cl_c_integral_m2());
    let d = &a.surface_description;
    assert!(d.contains("wing table 1 'Main Wing' taken as the main wing"), "{d}");
    assert!(d.contains("wing table 3 'Fin' (area 0.96000, vertical: XFLR5 names it a fin"), "{d}");
    // the elevator on request: 3 strips of a half, each 0.6 wide (midpoints from the root 0), Cl·c = 0.05
    let e = read_aero(
        &bytes,
        "plane.txt",
        &AeroOptions { surface: SurfaceSelector::Name("Elevator".into()), ..Default::default() },
    );
    assert!(close(e.unwrap().cl_c_integral_m2(), 3.0 * 0.6 * 0.05, 1e-12));
}
