//! Airfoil readers (Selig, Lednicer, OpenVSP `.af`) and section thickness against the real
//! files in `tests/data/samples/`, and damaged copies. Reference values from awk/python
//! one-offs over the same files, quoted per test.

use wingbox::input::airfoil::{read_airfoil, AirfoilFormat};

use crate::common::close;
use crate::common::samples::{edit_line, text};

/// MS(1)-0317 (UIUC ms317.dat), Selig, 89 points, LE at line 46 (0.00000 0.00099). Both
/// surfaces have points at x = 0.20 and 0.65, so the thickness there is a plain difference:
/// `awk 'NR>1{x[NR]=$1+0; y[NR]=$2+0} END{for(i=2;i<=46;i++) up[x[i]]=y[i]; for(i=46;i<=90;i++) if(x[i] in up){t=up[x[i]]-y[i];
///  if(t>m){m=t; xm=x[i]}; if(x[i]==0.2||x[i]==0.65) print x[i], t}; print "max", m, "at", xm, "points", NR-1}' airfoil_ms317_uiuc.dat`
/// -> 0.2 0.15426 / 0.65 0.12346 / max 0.17008 at 0.375 points 89
///
/// At the Baruna-1 root chord 6.35 m: h_front = 0.15426·6.35 = 0.979551 m and h_rear =
/// 0.12346·6.35 = 0.783971 m, against the thesis's 1.116 m and 0.879 m (13.9 % and 12.1 %
/// deeper; 1.116 m even exceeds the section's maximum depth 0.17008·6.35 = 1.0800 m).
#[test]
fn ms317_thickness_and_baruna_spar_depths() {
    let a = read_airfoil(text("airfoil_ms317_uiuc.dat").as_bytes(), "ms317.dat").unwrap();
    assert_eq!(a.format, AirfoilFormat::Selig);
    assert_eq!(a.name, "NASA/LANGLEY MS(1)-0317 AIRFOIL");
    assert_eq!((a.upper.len(), a.lower.len()), (45, 45));
    assert_eq!(a.file_chord, 1.0);
    assert!(close(a.thickness_at(0.20).unwrap(), 0.15426, 1e-12));
    assert!(close(a.thickness_at(0.65).unwrap(), 0.12346, 1e-12));
    let (t_max, x_max) = a.max_thickness();
    assert!(close(t_max, 0.17008, 1e-12) && x_max == 0.375, "{t_max} at {x_max}");
    let d = a.spar_depths(6.35, 0.20, 0.65, None).unwrap();
    assert!(close(d.h_front_m, 0.979551, 1e-9) && close(d.h_rear_m, 0.783971, 1e-9), "{d:?}");
    assert!(1.116 > t_max * 6.35, "the thesis front spar is deeper than the section");
    // With a station t/c the section is scaled in thickness: t_c / 0.17008.
    let s = a.spar_depths(6.35, 0.20, 0.65, Some(0.17)).unwrap();
    assert!(close(s.thickness_scale, 0.17 / 0.17008, 1e-12));
    assert!(close(s.h_front_m, 0.979551 * 0.17 / 0.17008, 1e-9));
    // Linear interpolation between points: x = 0.21 lies between 0.200 and 0.225 on both surfaces.
    let up = 0.09096 + (0.09339 - 0.09096) * 0.4;
    let lo = -0.06330 + (-0.06527 + 0.06330) * 0.4;
    assert!(close(a.thickness_at(0.21).unwrap(), up - lo, 1e-12));
    assert!(a.thickness_at(1.2).is_none());
    let e = a.spar_depths(6.35, -0.1, 0.65, None).unwrap_err();
    assert!(e.contains("front spar at x/c = -0.1 is outside"), "{e}");
}

/// `awk 'NR>=4 && NF==2 {n++; if(n<=61) up[$1+0]=$2; else if(($1+0) in up){t=up[$1+0]-$2; if(t>m){m=t; xm=$1}}}
///  END{print "points", n, "max t/c", m, "at", xm}' airfoil_clarky_Lednicer.dat` -> points 122 max t/c 0.117071 at 0.2800000
#[test]
fn clark_y_lednicer() {
    let a = read_airfoil(text("airfoil_clarky_Lednicer.dat").as_bytes(), "clarky.dat").unwrap();
    assert_eq!(a.format, AirfoilFormat::Lednicer);
    assert_eq!(a.name, "CLARK Y AIRFOIL");
    assert_eq!((a.upper.len(), a.lower.len()), (61, 61));
    let (t, x) = a.max_thickness();
    assert!(close(t, 0.117071, 5e-7) && close(x, 0.28, 1e-12), "{t} at {x}");
}

/// `awk 'NR>=6 && NF==2 {n++; if(n<=66 && $2>m){m=$2; xm=$1}} END{print "points", n, "max t/c", 2*m, "at", xm}' airfoil_N0012_VSP.af`
/// -> points 132 max t/c 0.120034 at 0.3003177 (symmetric section: t = 2·y_upper)
#[test]
fn naca0012_openvsp_af() {
    let a = read_airfoil(text("airfoil_N0012_VSP.af").as_bytes(), "N0012.af").unwrap();
    assert_eq!(a.format, AirfoilFormat::OpenVspAf);
    assert_eq!(a.name, "NACA 0012");
    assert_eq!((a.upper.len(), a.lower.len()), (66, 66));
    let (t, x) = a.max_thickness();
    assert!(close(t, 0.120034, 5e-7) && close(x, 0.3003177, 1e-7), "{t} at {x}");
    // Sym flag 1 with the upper surface only: the lower is its mirror.
    let t0 = text("airfoil_N0012_VSP.af");
    let upper_only: Vec<&str> = t0.split('\n').take(71).collect();
    let sym = upper_only.join("\n").replacen("0\tSym Flag", "1\tSym Flag", 1);
    let s = read_airfoil(sym.as_bytes(), "sym.af").unwrap();
    assert!(close(s.max_thickness().0, 0.120034, 5e-7));
}

/// Normalised (LE at x = 0.00002, line 33, so the chord is 0.99998):
/// `python3 -c "p=[tuple(map(float,l.split())) for l in open('airfoil_e205_Selig.dat').read().split('\n')[1:] if l.strip()]
/// i=min(range(len(p)),key=lambda k:p[k][0]); x0,y0=p[i]; c=max(q[0] for q in p)-x0; p=[((x-x0)/c,(y-y0)/c) for x,y in p]; up=p[:i+1][::-1]; lo=p[i:]
/// def f(s,x):
///   for (a,b),(c,d) in zip(s,s[1:]):
///     if a<=x<=c: return b+(d-b)*(x-a)/(c-a) if c>a else d
/// print(len(p), i+1, max((f(up,x)-f(lo,x),x) for x,_ in up+lo))"` -> 61 32 (0.10476826761415611, 0.2969759395187903)
/// (the title says 10.48 %).
#[test]
fn e205_selig() {
    let a = read_airfoil(text("airfoil_e205_Selig.dat").as_bytes(), "e205.dat").unwrap();
    assert_eq!(a.format, AirfoilFormat::Selig);
    assert_eq!(a.upper.len() + a.lower.len(), 62); // 61 points, the LE in both
    let (t, x) = a.max_thickness();
    assert!(close(t, 0.10476826761415611, 1e-12) && close(x, 0.2969759395187903, 1e-12), "{t} at {x}");
    assert!(close(a.file_chord, 0.99998, 1e-12));
}

/// Normalisation to unit chord: the MS317 scaled by 2 and shifted reads the same; `.5`-style and
/// Fortran `D` numbers, CRLF and `#` comments are accepted.
#[test]
fn normalisation_and_number_styles() {
    let t = text("airfoil_ms317_uiuc.dat");
    let mut scaled = String::from("# scaled copy\r\nMS317 x2\r\n");
    for l in t.split('\n').skip(1).filter(|l| !l.trim().is_empty()) {
        let v: Vec<f64> = l.split_whitespace().map(|s| s.parse().unwrap()).collect();
        scaled += &format!("{:.6}D+00 {:.6}D+00\r\n", 2.0 * v[0] + 3.0, 2.0 * v[1] - 1.0);
    }
    let a = read_airfoil(scaled.as_bytes(), "x2.dat").unwrap();
    assert!(close(a.file_chord, 2.0, 1e-12));
    assert!(close(a.thickness_at(0.20).unwrap(), 0.15426, 1e-9));
    assert!(close(a.thickness_at(0.65).unwrap(), 0.12346, 1e-9));
}

#[test]
fn damaged_airfoil_files_give_file_and_line() {
    let ms = text("airfoil_ms317_uiuc.dat");
    let ck = text("airfoil_clarky_Lednicer.dat");
    let af = text("airfoil_N0012_VSP.af");
    let cases: Vec<(String, &str, &str)> = vec![
        (edit_line(&ms, 10, |_| ".90000 zero".into()), "a:10:", "expected a number for 'y' (field 2), found 'zero'"),
        (
            edit_line(&ms, 10, |l| format!("{l} 0.5")),
            "a:10:",
            "expected 2 values in an airfoil coordinate line 'x y', found 3",
        ),
        (edit_line(&ms, 10, |_| ".90000".into()), "a:10:", "found 1"),
        // two points swapped on the upper surface: x no longer monotonic
        (
            edit_line(&edit_line(&ms, 10, |_| ".92500 .01873".into()), 9, |_| ".90000 .02444".into()),
            "a:9:",
            "expected x to increase",
        ),
        // Lednicer with a line cut: the counts no longer match
        (
            ck.split('\n').take(100).collect::<Vec<_>>().join("\n"),
            "a:100:",
            "expected NU + NL = 61 + 61 = 122 points (counts at line 2), found 96",
        ),
        (edit_line(&ck, 2, |_| "      61.5      61.0".into()), "a:2:", "whole numbers"),
        (
            af.split('\n').take(100).collect::<Vec<_>>().join("\n"),
            "a:100:",
            "expected Num Pnts Upper + Lower = 66 + 66 = 132 points, found 94",
        ),
        (
            edit_line(&af, 4, |_| "sixty-six\tNum Pnts Upper".into()),
            "a:4:",
            "expected 'Num Pnts Upper' as a whole number",
        ),
    ];
    for (bad, at, msg) in cases {
        let e = read_airfoil(bad.as_bytes(), "a").unwrap_err().to_string();
        assert!(e.starts_with(at) && e.contains(msg), "expected '{at} … {msg}', got: {e}");
    }
    assert!(read_airfoil(b"", "e").unwrap_err().to_string().contains("empty"));
    let e = read_airfoil(b"name\n1 0\n1 0.1\n1 0\n", "flat").unwrap_err().to_string();
    assert!(e.contains("the upper surface has 1 point(s)"), "{e}");
}

#[test]
fn mean_contour_depth_between_the_spars() {
    // NACA 0012 between 0.20c and 0.65c. Abbott & von Doenhoff eq. 6.2 integrated:
    // (1/0.45) ∫ 2 y_t dx = 0.109070 (open trailing edge). The OpenVSP file's 66-point
    // surfaces, linearly interpolated and integrated by the trapezoid rule as the reader does
    // (an independent script over its columns): 0.1090424054. The chordal interpolation of 66
    // points keeps the two within 3e-4.
    let a = read_airfoil(text("airfoil_N0012_VSP.af").as_bytes(), "N0012.af").unwrap();
    let mean = a.mean_thickness_between(0.20, 0.65).unwrap();
    assert!(close(mean, 0.109_042_405_4, 1e-9), "{mean}");
    assert!(close(mean, 0.109_070, 3e-4), "{mean}");
    // the spar depths of a 2 m chord carry it, scaled to a station t_c of 0.15
    let d = a.spar_depths(2.0, 0.20, 0.65, Some(0.15)).unwrap();
    let (t_max, _) = a.max_thickness();
    assert!(close(d.mean_box_depth_m, mean * 2.0 * 0.15 / t_max, 1e-12));
}
