//! Issue 20 item 5: the OpenVSP `.vsp3` models of `tests/data/samples/` read into Stations
//! planforms, checked against the models' own totals (`TotalSpan`, `TotalArea`, `BBox`) and
//! against the section parameters by hand (`src/input/openvsp/planform.rs`, module doc).

use wingbox::input::aero::SurfaceSelector;
use wingbox::input::airfoil::read_airfoil;
use wingbox::input::openvsp::{read_vsp3, wing_planform, Refinement, WingPlanform};

use crate::common::{close, samples};

fn planform(file: &str, surface: SurfaceSelector) -> Result<WingPlanform, String> {
    let model = read_vsp3(&samples::sample(file), file).map_err(|e| e.to_string())?;
    wing_planform(&model, &surface, 1.0, Refinement::default()).map_err(|e| e.to_string())
}

#[test]
fn hershey_wing_is_eight_straight_sections_of_the_lod_samples_wing() {
    // the file: 8 sections, Span 3.75, chords 5, Sweep 10° (leading edge: taper 1), Dihedral 0;
    // WingGeom TotalSpan 60, TotalArea 300 (the .lod sample's Bref 60, Sref 300)
    let p = planform("openvsp_hershey.vsp3", SurfaceSelector::MainWing).unwrap();
    assert_eq!(p.name, "WingGeom");
    assert!(p.mirrored);
    // 5 % of the semi-span (1.5) in sections of 3.75: 3 intervals each, 24 in all
    assert_eq!(p.stations.len(), 25);
    assert_eq!(p.stations.iter().filter(|s| s.is_break).count(), 9);
    let tip = p.stations.last().unwrap();
    assert!(close(tip.y_m, 30.0, 1e-12) && close(tip.chord_m, 5.0, 1e-12));
    assert!(close(tip.x_le_m, 30.0 * 10f64.to_radians().tan(), 1e-12), "{}", tip.x_le_m);
    assert!(p.stations.iter().all(|s| s.t_c == 0.12 || close(s.t_c, 0.12, 1e-15)));
    // Σ spans and areas against the model's own totals
    assert_eq!((p.model_total_span_m, p.model_total_area_m2), (Some(60.0), Some(300.0)));
    assert!(close(p.sum_span_m, 60.0, 1e-12) && close(p.sum_area_m2, 300.0, 1e-12));
    assert!(close(p.half_area_m2, 150.0, 1e-12));
    // one wing in the model: nothing to choose between
    assert!(!p.description.contains("taken as the main wing"), "{}", p.description);
    // the breaks only
    let model = read_vsp3(&samples::sample("openvsp_hershey.vsp3"), "h.vsp3").unwrap();
    let b = wing_planform(&model, &SurfaceSelector::MainWing, 0.3048, Refinement::PerSection(1)).unwrap();
    assert_eq!(b.stations.len(), 9);
    assert!(close(b.stations[8].y_m, 30.0 * 0.3048, 1e-12));
}

/// Boeing 777-9 `Wing`, lines of the file's `<XSec>`s: Span 12.619619215118673,
/// 10.708159220525339, 8.061248562016468, 4.525849601527402; Dihedral 5, 2.0652173913043477,
/// −0.21739130434782616, 0.6521739130434696; Sweep (at the leading edge, Sweep_Location 0)
/// 32.86363636363636, 32.45454545454545, 33, 47.58665421336655; the component rolled by
/// X_Rotation 5.217130434782609° at X_Location 25.1, Z_Location −2.6.
const B777_SPAN: [f64; 4] = [12.619619215118673, 10.708159220525339, 8.061248562016468, 4.525849601527402];
const B777_DIHEDRAL: [f64; 4] = [5.0, 2.0652173913043477, -0.21739130434782616, 0.6521739130434696];
const B777_SWEEP: [f64; 4] = [32.86363636363636, 32.45454545454545, 33.0, 47.58665421336655];
const B777_ROLL: f64 = 5.217130434782609;

#[test]
fn boeing_777_takes_the_wing_against_the_models_totals_and_bbox() {
    let p = planform("openvsp_boeing_777-9x_ref.vsp3", SurfaceSelector::MainWing).unwrap();
    assert_eq!(p.name, "Wing");
    let d = &p.description;
    assert!(
        d.contains("wing 'Wing' (line")
            && d.contains("taken as the main wing, the largest lifting surface with its mirror half"),
        "{d}"
    );
    assert!(d.contains("wing 'horizontal stabilizer' (line") && d.contains("wing 'vertical stabilizer' (line"), "{d}");
    assert!(d.contains("vertical: its sections rise"), "{d}");
    // by hand: the leading edge of each break in the wing's frame, then rolled about x
    let (mut y, mut z, mut x) = (0.0, 0.0, 0.0);
    for k in 0..4 {
        y += B777_SPAN[k] * B777_DIHEDRAL[k].to_radians().cos();
        z += B777_SPAN[k] * B777_DIHEDRAL[k].to_radians().sin();
        x += B777_SPAN[k] * B777_SWEEP[k].to_radians().tan();
    }
    let roll = B777_ROLL.to_radians();
    let tip_y = y * roll.cos() - z * roll.sin();
    let tip = p.stations.last().unwrap();
    assert!(close(tip.y_m, tip_y, 1e-12), "{} vs {tip_y}", tip.y_m);
    assert!(close(tip.x_le_m, 25.1 + x, 1e-12), "{}", tip.x_le_m);
    assert!(close(tip.z_le_m, -2.6 + y * roll.sin() + z * roll.cos(), 1e-12));
    assert!(close(tip.chord_m, 0.4572, 1e-15));
    // the model's BBox of the wing: Y_Min −35.57634 (with the skin's thickness), ours 35.57399
    assert!(close(tip.y_m, 35.576_34, 3e-3), "{}", tip.y_m);
    // the model's TotalSpan 71.82975 and TotalArea 542.81872: 2·Σ b and 2·Σ b·(c_r + c_t)/2
    let (ts, ta) = (p.model_total_span_m.unwrap(), p.model_total_area_m2.unwrap());
    assert!(close(ts, 71.82975, 5e-6) && close(ta, 542.81872, 5e-6), "{ts} {ta}");
    assert!(
        close(p.sum_span_m, ts, 1e-9 * ts) && close(p.sum_area_m2, ta, 1e-9 * ta),
        "{} {}",
        p.sum_span_m,
        p.sum_area_m2
    );
    // the section curves: four-series t/c 0.12 at the root, 0.10, 0.10, 0.13, 0.10
    let breaks: Vec<f64> = p.stations.iter().filter(|s| s.is_break).map(|s| s.t_c).collect();
    assert_eq!(breaks, vec![0.12, 0.1, 0.1, 0.13, 0.1]);
    assert_eq!(p.stations[0].y_m, 0.0);
    assert!(close(p.stations[0].x_le_m, 25.1, 1e-12));
    // the horizontal tail on request: one section, Span 12.284966…, Dihedral 1.63°, rolled 5.65°
    let h = planform("openvsp_boeing_777-9x_ref.vsp3", SurfaceSelector::Name("Horizontal Stabilizer".into())).unwrap();
    assert_eq!(h.stations.iter().filter(|s| s.is_break).count(), 2);
    assert!(close(h.model_total_area_m2.unwrap(), 106.87927, 5e-6));
    assert!(close(h.sum_area_m2, h.model_total_area_m2.unwrap(), 1e-9 * 106.9));
    // the fin is not a planform
    let e =
        planform("openvsp_boeing_777-9x_ref.vsp3", SurfaceSelector::Name("vertical stabilizer".into())).unwrap_err();
    assert!(e.contains("wing 'vertical stabilizer' does not run along y"), "{e}");
    let e = planform("openvsp_boeing_777-9x_ref.vsp3", SurfaceSelector::Name("nacelle".into())).unwrap_err();
    assert!(e.contains("no wing named 'nacelle': the model's wings are 1 'Wing' (line"), "{e}");
}

#[test]
fn tr1208_swept_wing_with_its_file_airfoil() {
    // Span 63.63, Root_Chord 16.672, Tip_Chord 7.5024, Sweep 45° at Sweep_Location 0.25:
    // tan Λ_LE = tan 45° + 0.25·(16.672 − 7.5024)/63.63 (CalcTanSweepAt)
    let p = planform("openvsp_TR1208_swept_wing.vsp3", SurfaceSelector::MainWing).unwrap();
    let tip = p.stations.last().unwrap();
    let tan_le = 1.0 + 0.25 * (16.672 - 7.5024) / 63.63;
    assert!(close(tip.x_le_m, 63.63 * tan_le, 1e-9), "{}", tip.x_le_m);
    assert!(close(tip.y_m, 63.63, 1e-12));
    // half area b·(c_r + c_t)/2 = 769.108536; the model's TotalArea 1538.217072
    assert!(close(p.half_area_m2, 63.63 * (16.672 + 7.5024) / 2.0, 1e-9));
    assert!(close(p.model_total_area_m2.unwrap(), 1538.217071999999, 1e-9));
    assert!(p.description.contains("file airfoil 'NACA 63A012'"), "{}", p.description);
    // the model's ThickChord 0.11995569 against the .af file it names: max t/c of its coordinates
    let af = read_airfoil(&samples::sample("openvsp_TR1208_NACA63A012.af"), "NACA63A012.af").unwrap();
    let (t_max, _) = af.max_thickness();
    assert!(close(tip.t_c, 0.119_955_691_486_570_09, 1e-15));
    assert!(close(t_max, tip.t_c, 1e-3), "{t_max} vs {}", tip.t_c);
}

#[test]
fn damaged_vsp3_files_give_file_and_line() {
    let t = samples::text("openvsp_hershey.vsp3");
    let cases: Vec<(String, &str)> = vec![
        ("hello".into(), "h.vsp3: no OpenVSP component found"),
        (
            t.split('\n').take(600).collect::<Vec<_>>().join("\n"),
            "h.vsp3:600: the XML ends inside <Vsp_Geometry><Vehicle><Geom>",
        ),
        (
            t.replacen("<Span Value=\"3.750000000000000000e+00\"", "<Span Value=\"3,75\"", 1),
            "h.vsp3:584: expected a number in the Value of <Span>, found '3,75'",
        ),
        (
            t.replacen("<Span Value=\"3.750000000000000000e+00\"", "<Spam Value=\"3.75\"", 1),
            "h.vsp3:552: wing section 1 has no 'Span' parameter",
        ),
        (t.replacen("<Vehicle>", "<Vehicle><a></b>", 1), "h.vsp3:4: expected well-formed XML"),
        (
            t.replacen("<Span Value=\"3.750000000000000000e+00\"", "<Span Value=\"-1\"", 1),
            "h.vsp3:552: wing section 1: expected a span ≥ 0",
        ),
    ];
    for (bad, want) in cases {
        let r = read_vsp3(bad.as_bytes(), "h.vsp3")
            .and_then(|m| wing_planform(&m, &SurfaceSelector::MainWing, 1.0, Refinement::default()));
        let e = r.unwrap_err().to_string();
        assert!(e.contains(want), "expected '{want}', got: {e}");
    }
    let e = read_vsp3(&[0xff, 0xfe, b'<'], "u.vsp3").unwrap_err().to_string();
    assert!(e.contains("u.vsp3:1: expected UTF-8 XML"), "{e}");
}
