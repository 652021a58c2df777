//! AVL strip-force reader against the real file in `tests/data/samples/`, a YDUPLICATE pair and
//! the AVL 3.40 15-column layout made from it, and damaged copies.

use wingbox::input::aero::{AeroOptions, CmReference, HalfWing, SurfaceSelector, WidthOrigin};
use wingbox::input::avl::{read_avl, AvlLayout};

use crate::common::close;
use crate::common::samples::{self, edit_line};

const FS: &str = "avl_openvsp_Hershey_AR10_AVL.fs.dat";

fn text() -> String {
    samples::text(FS)
}

/// The surface block (lines 7-40) of the sample, mirrored as AVL writes a YDUPLICATE copy:
/// `Surface # 2 … (YDUP)`, strips numbered on from 21, `Yle` negative.
fn with_ydup_copy(t: &str) -> String {
    let lines: Vec<&str> = t.split('\n').collect();
    let mut out: Vec<String> = lines[..41].iter().map(|s| s.to_string()).collect();
    out.push(String::new());
    for l in &lines[6..40] {
        let tok: Vec<&str> = l.split_whitespace().collect();
        if l.contains("Surface # 1") {
            out.push("  Surface # 2     Wing (YDUP)".to_string());
        } else if tok.len() == 13 && tok[0].parse::<i64>().is_ok() {
            let j: i64 = tok[0].parse().unwrap();
            let mut row = format!("  {:4}", j + 20);
            row += &format!("  -{}", tok[1]);
            for v in &tok[2..] {
                row += &format!("  {v}");
            }
            out.push(row);
        } else {
            out.push(l.to_string());
        }
    }
    out.push(lines[40].to_string());
    out.join("\n")
}

/// awk over the strip rows (`cl` is column 8, `Area` column 4, width = Area/Chord):
/// `awk '/^ *[0-9]+ +[0-9.-]+ / && NF==13 {n++; s+=$8*$4; w+=$4/$3; m=$2+$4/$3/2}
///  END{printf "strips %d sum=%.7f CL(Ssurf=5)=%.7f span=%.7f tip=%.7f\n", n, s, s/5, w, m}' avl_openvsp_Hershey_AR10_AVL.fs.dat`
/// -> strips 20 sum=0.4283530 CL(Ssurf=5)=0.0856706 span=5.0000000 tip=5.0000000
/// File: `CLsurf = 0.08567` referred to Ssurf (line 16), `Surface area = 5.000000` (line 9).
#[test]
fn sample_surface_strip_integral_matches_clsurf() {
    let fs = read_avl(text().as_bytes(), FS).unwrap();
    assert_eq!(fs.surfaces.len(), 1);
    let s = &fs.surfaces[0];
    assert_eq!((s.number, s.name.as_str(), s.line, s.layout), (1, "Wing", 7, AvlLayout::Columns13));
    assert_eq!((s.area_ssurf, s.cl_surf_sref, s.cl_surf_ssurf), (Some(5.0), Some((0.04284, 10)), Some((0.08567, 16))));
    assert_eq!(s.strips.len(), 20);
    assert_eq!((s.strips[0].c_cl, s.strips[0].cl), (0.0966777, Some(0.0966892)));
    let a = fs.select(&AeroOptions::default()).unwrap();
    assert_eq!(a.width_origin, WidthOrigin::File);
    assert!(a.strips.iter().all(|s| s.width_m == 0.25));
    assert!(close(a.cl_c_integral_m2(), 0.4283530, 5e-8), "{}", a.cl_c_integral_m2());
    assert!(close(a.tip_edge_m(), 5.0, 1e-12));
    assert_eq!(a.reference_area_m2, Some(10.0));
    let cl = a.cl_from_strips().unwrap();
    assert!(close(cl, 0.0856706, 5e-8));
    let file = a.file_totals.as_ref().unwrap();
    assert!(close(cl, file.cl, 5e-6), "{cl} vs {}", file.cl);
    assert_eq!(a.cm_reference, Some(CmReference::QuarterChord));
    assert_eq!(a.strips[0].cm, Some(0.0001192));
    // AVL has no units: a length unit scales y, chord and width, not cl.
    let ft = fs.select(&AeroOptions { length_unit_m: 0.3048, ..Default::default() }).unwrap();
    assert!(close(ft.cl_c_integral_m2(), a.cl_c_integral_m2() * 0.3048 * 0.3048, 1e-15));
    assert!(close(ft.cl_from_strips().unwrap(), cl, 1e-12));
}

#[test]
fn ydup_pair_both_surfaces_are_read_and_either_half_selected() {
    let t = with_ydup_copy(&text());
    let fs = read_avl(t.as_bytes(), "pair.fs").unwrap();
    assert_eq!(fs.surfaces.len(), 2);
    let dup = &fs.surfaces[1];
    assert!(dup.is_ydup() && dup.base_name() == "Wing");
    assert_eq!((dup.strips.len(), dup.strips[0].j, dup.strips[0].y_le), (20, 21, -0.125));
    // First = surface 1 with its (YDUP) copy; starboard half taken.
    let a = fs.select(&AeroOptions::default()).unwrap();
    assert_eq!((a.half, a.strips.len()), (HalfWing::Starboard, 20));
    assert!(a.surface_description.contains("1 'Wing', 2 'Wing (YDUP)'"), "{}", a.surface_description);
    assert!(close(a.cl_c_integral_m2(), 0.4283530, 5e-8));
    // The YDUP surface alone is the port half, mirrored; same integral, its own CLsurf.
    let p = fs.select(&AeroOptions { surface: SurfaceSelector::Number(2), ..Default::default() }).unwrap();
    assert_eq!(p.half, HalfWing::PortMirrored);
    assert!(close(p.cl_c_integral_m2(), 0.4283530, 5e-8));
    assert!(p.file_totals.unwrap().basis.contains("surface 2 'Wing (YDUP)'"));
    // By name: both halves.
    let n = fs.select(&AeroOptions { surface: SurfaceSelector::Name("wing".into()), ..Default::default() }).unwrap();
    assert_eq!(n.strips.len(), 20);
    let e = fs.select(&AeroOptions { surface: SurfaceSelector::Name("Fin".into()), ..Default::default() }).unwrap_err();
    assert!(e.to_string().contains("1 'Wing' (line 7), 2 'Wing (YDUP)'"), "{e}");
}

/// AVL 3.40 writes Sref/Cref/Bref, `Surface area Ssurf =` and 15 columns `j Xle Yle Zle Chord
/// Area c_cl ai cl_norm cl cd cdv cm_c/4 cm_LE C.P.x/c` (formats doc §3).
#[test]
fn avl_340_fifteen_column_layout() {
    let t = text();
    let mut out = String::from(" Surface and Strip Forces by surface\n\n  Sref =  10.000       Cref =  1.0000       Bref =  10.000    \n  Xref =  0.0000       Yref =  0.0000       Zref =  0.0000    \n\n");
    for l in t.split('\n').skip(6) {
        let tok: Vec<&str> = l.split_whitespace().collect();
        if l.contains("Surface area") {
            out += "     Surface area Ssurf =    5.000000     Ave. chord Cave =    1.000000\n";
        } else if tok.first() == Some(&"j") {
            out += "    j     Xle      Yle      Zle      Chord    Area     c_cl     ai     cl_norm    cl       cd       cdv    cm_c/4     cm_LE   C.P.x/c\n";
        } else if tok.len() == 13 && tok[0].parse::<i64>().is_ok() {
            let mut v: Vec<String> = tok.iter().map(|s| s.to_string()).collect();
            v.insert(1, format!("{:.4}", 0.25 * tok[1].parse::<f64>().unwrap())); // Xle
            v.insert(3, "0.0000".to_string()); // Zle
            out += &format!("  {}\n", v.join(" "));
        } else {
            out += l;
            out += "\n";
        }
    }
    let fs = read_avl(out.as_bytes(), "v340.fs").unwrap();
    assert_eq!((fs.sref, fs.cref, fs.bref), (Some(10.0), Some(1.0), Some(10.0)));
    let s = &fs.surfaces[0];
    assert_eq!((s.layout, s.area_ssurf, s.strips.len()), (AvlLayout::Columns15, Some(5.0), 20));
    let a = fs.select(&AeroOptions::default()).unwrap();
    assert!(close(a.cl_c_integral_m2(), 0.4283530, 5e-8));
    assert_eq!(a.reference_chord_m, Some(1.0));
}

#[test]
fn damaged_avl_files_give_file_and_line() {
    let t = text();
    let cases: Vec<(String, &str, &str)> = vec![
        (edit_line(&t, 25, |l| l.replacen("0.0959410", "*********", 1)), "a.fs:25:", "Fortran field overflow"),
        (
            edit_line(&t, 25, |l| l.replacen("0.0959410", "x.y", 1)),
            "a.fs:25:",
            "expected a number for 'cl_norm' (field 7), found 'x.y'",
        ),
        (
            edit_line(&t, 25, |l| l.replacen("   0.0040099", "", 1)),
            "a.fs:25:",
            "expected 13 values in an AVL strip row (header at line 20), found 12",
        ),
        (edit_line(&t, 25, |l| l[..40].to_string()), "a.fs:25:", "found 4"),
        (t.split('\n').take(19).collect::<Vec<_>>().join("\n"), "a.fs:19:", "ends before the strip-table header"),
        (t.split('\n').take(20).collect::<Vec<_>>().join("\n"), "a.fs:20:", "has no strip rows"),
        (
            edit_line(&t, 20, |l| l.replacen("Yle", "Y", 1)),
            "a.fs:20:",
            "expected a 'Yle' column in the AVL strip header",
        ),
        (edit_line(&t, 16, |l| l.replacen("0.08567", "0.0.8", 1)), "a.fs:16:", "expected a number for 'CLsurf'"),
        (edit_line(&t, 7, |l| l.replacen("# 1", "# one", 1)), "a.fs:7:", "expected a whole number for 'Surface #'"),
    ];
    for (bad, at, msg) in cases {
        // a damaged strip row is an error when its surface is selected (issue 20: a damaged fin
        // must not block the wing), the other damage when the file is read
        let e =
            read_avl(bad.as_bytes(), "a.fs").and_then(|f| f.select(&AeroOptions::default())).unwrap_err().to_string();
        assert!(e.starts_with(at) && e.contains(msg), "expected '{at} … {msg}', got: {e}");
    }
    let e = read_avl(b"nothing here\n", "n.fs").unwrap_err().to_string();
    assert!(e.starts_with("n.fs: no AVL surface found"), "{e}");
}
