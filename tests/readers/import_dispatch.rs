//! Format detection from content, the aero dispatcher, and the mapping of strip loads onto
//! planform stations, on the samples in `tests/data/samples/`.

use std::path::Path;

use wingbox::input::aero::{
    detect_format, map_to_stations, read_aero, read_aero_file, AeroFormat, AeroOptions, FileFormat, TipRule,
};
use wingbox::input::degengeom::read_degengeom;
use wingbox::input::text::decode;

use crate::common::close;
use crate::common::samples::{path, sample};

#[test]
fn every_sample_is_recognised_from_its_content() {
    let expected = [
        ("openvsp_hershey_panel_v6.lod", FileFormat::VspaeroLod),
        ("jarc99_valcs1_vlm_v6.lod", FileFormat::VspaeroLod),
        ("openvsp_hershey_panel_v6.history", FileFormat::VspaeroHistory),
        ("jarc99_valcs1_vlm_v6.history", FileFormat::VspaeroHistory),
        ("jarc99_valcs1_vlm_v6.polar", FileFormat::VspaeroPolar),
        ("xflr5_v661_DA62_MainWing_a=0.00_v=87.97ms.txt", FileFormat::Xflr5OpPoint),
        ("xflr5_trimmed_csv_AoA0.csv", FileFormat::Xflr5OpPoint),
        ("avl_openvsp_Hershey_AR10_AVL.fs.dat", FileFormat::AvlStripForces),
        ("jarc99_valcs1_wing_DegenGeom.csv", FileFormat::DegenGeom),
        ("airfoil_e205_Selig.dat", FileFormat::Airfoil),
        ("airfoil_clarky_Lednicer.dat", FileFormat::Airfoil),
        ("airfoil_N0012_VSP.af", FileFormat::Airfoil),
        ("airfoil_ms317_uiuc.dat", FileFormat::Airfoil),
    ];
    for (name, format) in expected {
        assert_eq!(detect_format(&decode(&sample(name))), Some(format), "{name}");
    }
}

/// The dispatcher reads each aero sample whatever its name; counts and integrals as in the
/// per-format tests (import_vspaero, import_xflr5, import_avl).
#[test]
fn dispatcher_reads_each_aero_sample_by_content() {
    let cases = [
        ("jarc99_valcs1_vlm_v6.lod", AeroFormat::VspaeroLod, 5, 3.405836, 5e-7),
        ("openvsp_hershey_panel_v6.lod", AeroFormat::VspaeroLod, 8, 59.599264, 5e-6),
        ("xflr5_v661_DA62_MainWing_a=0.00_v=87.97ms.txt", AeroFormat::Xflr5OpPoint, 23, 5.812129, 5e-7),
        ("xflr5_trimmed_csv_AoA0.csv", AeroFormat::Xflr5OpPoint, 19, 10.632626, 5e-7),
        ("avl_openvsp_Hershey_AR10_AVL.fs.dat", AeroFormat::AvlStripForces, 20, 0.4283530, 5e-8),
    ];
    for (name, format, strips, integral, tol) in cases {
        // A misleading name: detection does not look at it.
        let a = read_aero(&sample(name), "renamed.txt", &AeroOptions::default()).unwrap();
        assert_eq!((a.format, a.strips.len()), (format, strips), "{name}");
        assert!(close(a.cl_c_integral_m2(), integral, tol), "{name}: {}", a.cl_c_integral_m2());
        let b = read_aero_file(&path(name), &AeroOptions::default()).unwrap();
        assert_eq!(b.strips, a.strips);
    }
}

#[test]
fn dispatcher_refuses_other_files_clearly() {
    let e = read_aero(&sample("jarc99_valcs1_vlm_v6.history"), "w.history", &AeroOptions::default()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "w.history: this is a VSPAERO .history file (convergence totals), which holds no spanwise loads (give the \
         VSPAERO .lod, the XFLR5 operating-point export or the AVL strip-force (FS) file)"
    );
    let e = read_aero(&sample("airfoil_ms317_uiuc.dat"), "ms317.lod", &AeroOptions::default()).unwrap_err();
    assert!(e.to_string().contains("an airfoil coordinate file"), "{e}");
    let compgeom = b"Name, Theo_Area, Wet_Area, Theo_Vol, Wet_Vol\nPodGeom,29.924158,29.924158,7.647161,7.647161\n";
    let e = read_aero(compgeom, "pod.lod", &AeroOptions::default()).unwrap_err().to_string();
    // issue 20: a Comp Geom report is named and explained (it was 'cannot tell the format')
    assert!(e.starts_with("pod.lod: this is an OpenVSP Comp Geom report (areas and volumes): a geometry report, which holds no spanwise loads"), "{e}");
    let e = read_aero(b"", "empty.lod", &AeroOptions::default()).unwrap_err().to_string();
    assert!(e.contains("the file is empty"), "{e}");
    let e = read_aero_file(Path::new("/nonexistent/wing.lod"), &AeroOptions::default()).unwrap_err().to_string();
    assert!(e.starts_with("/nonexistent/wing.lod:"), "{e}");
}

/// The exact integral of the mapping's interpolant, from the strips alone: the root value held
/// from 0 to y₁, trapezoids between centres, and from yₙ to the tip edge a rectangle (Hold) or
/// a triangle (ToZeroAtTipEdge).
fn interpolant_integral(a: &wingbox::input::aero::SpanwiseAero, tip: TipRule) -> f64 {
    let s = &a.strips;
    let mut sum = s[0].cl_c_m() * s[0].y_m;
    for w in s.windows(2) {
        sum += 0.5 * (w[0].cl_c_m() + w[1].cl_c_m()) * (w[1].y_m - w[0].y_m);
    }
    let last = s.last().unwrap();
    let factor = if tip == TipRule::Hold { 1.0 } else { 0.5 };
    sum + factor * last.cl_c_m() * (a.tip_edge_m() - last.y_m)
}

/// Stations every `tip/5000` from the root to the tip edge.
fn fine_stations(a: &wingbox::input::aero::SpanwiseAero) -> Vec<f64> {
    let tip = a.tip_edge_m();
    (0..=5000).map(|k| tip * k as f64 / 5000.0).collect()
}

/// On fine stations the trapezoid converges to the interpolant's integral; the relative
/// change from the strip sum is what the doc of `TipRule` quotes for each sample.
#[test]
fn fine_stations_keep_the_strip_sum_as_documented() {
    let cases = [
        ("jarc99_valcs1_vlm_v6.lod", -0.0036, -0.0289),
        ("xflr5_v661_DA62_MainWing_a=0.00_v=87.97ms.txt", -0.00003, -0.0048),
        ("avl_openvsp_Hershey_AR10_AVL.fs.dat", 0.0, -0.0060),
    ];
    for (name, hold_change, zero_change) in cases {
        let a = read_aero(&sample(name), name, &AeroOptions::default()).unwrap();
        let ys = fine_stations(&a);
        for (tip, change) in [(TipRule::Hold, hold_change), (TipRule::ToZeroAtTipEdge, zero_change)] {
            let m = map_to_stations(&a, &ys, tip).unwrap();
            let exact = interpolant_integral(&a, tip);
            assert!(
                close(m.stations_integral_m2, exact, 1e-6 * exact),
                "{name} {tip:?}: {} vs {exact}",
                m.stations_integral_m2
            );
            assert!(close(m.relative_change(), change, 1e-4), "{name} {tip:?}: {}", m.relative_change());
        }
    }
}

/// jarc strips mapped onto the DegenGeom stations of the same wing (y = 0 … 5.0): root held,
/// zero beyond the tip edge 4.99998, and a station at a strip centre gets the strip's cl·c.
#[test]
fn jarc_strips_onto_degengeom_stations() {
    let a = read_aero(&sample("jarc99_valcs1_vlm_v6.lod"), "jarc.lod", &AeroOptions::default()).unwrap();
    let dg = read_degengeom(&sample("jarc99_valcs1_wing_DegenGeom.csv"), "dg.csv").unwrap();
    let ys: Vec<f64> = dg.planform("WingGeom", 0, 1.0).unwrap().iter().map(|s| s.y_m).collect();
    let m = map_to_stations(&a, &ys, TipRule::default()).unwrap();
    assert!(close(m.strips_integral_m2, 3.405836, 5e-7));
    assert_eq!(m.cl_c_m[0], a.strips[0].cl_c_m()); // root held
    assert_eq!(*m.cl_c_m.last().unwrap(), 0.0); // y = 5.0 is beyond the tip edge 4.99998
    assert!(m.cm.is_some());
    // Six stations through five strips: the trapezoid, which falls from the last station
    // inside the wing to zero at y = 5, is visibly low: the user sees it in the two integrals.
    assert!(m.relative_change() < -0.02, "{}", m.relative_change());
    let at_centres = map_to_stations(&a, &a.strips.iter().map(|s| s.y_m).collect::<Vec<_>>(), TipRule::Hold).unwrap();
    assert_eq!(at_centres.cl_c_m, a.strips.iter().map(|s| s.cl_c_m()).collect::<Vec<_>>());
}

/// XFLR5 DA62: 23 strips onto stations every 0.25 m and the tip edge: within 0.5 % of the strip sum.
#[test]
fn xflr5_strips_onto_regular_stations() {
    let a = read_aero(&sample("xflr5_v661_DA62_MainWing_a=0.00_v=87.97ms.txt"), "da62.txt", &AeroOptions::default())
        .unwrap();
    let tip = a.tip_edge_m();
    let mut ys: Vec<f64> = (0..).map(|k| 0.25 * k as f64).take_while(|&y| y < tip).collect();
    ys.push(tip);
    let m = map_to_stations(&a, &ys, TipRule::default()).unwrap();
    assert!(close(m.strips_integral_m2, 5.812129, 5e-7));
    assert!(m.relative_change().abs() < 0.005, "{}", m.relative_change());
    let chords: Vec<f64> = ys.iter().map(|_| 1.5).collect();
    let cl = m.cl_for_chords(&chords);
    assert!(close(cl[0].unwrap(), a.strips[0].cl_c_m() / 1.5, 1e-12));
}
