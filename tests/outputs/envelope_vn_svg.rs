//! V-n SVG output, and the Baruna-1-like numbers for the main developer's sanity check.
//!
//! `WINGBOX_VN_SVG_DIR=/some/dir cargo test --test outputs envelope_vn_svg` also writes the SVGs there
//! (to render and look at them); without it nothing is written.

use wingbox::envelope::{build, Envelope};
use wingbox::model::{default_cl_alpha_per_rad, example::rectangular_wing, Aircraft, MassCase};
use wingbox::report::vn_svg::{vn_svg, vn_svg_grid, VnSvgError};

/// Baruna-1-like transport: MTOW 144 560 kg, S = 200 m², span 40.02 m, cl_max 1.6 (assumed),
/// VC 151, VD 236, VA 86 m/s EAS given (thesis Table 3.8), altitudes 0 and 6 000 m; mac, cl_alpha
/// and cl_min by the docs/design.md §4 defaults (S/b, Helmbold, −0.8 cl_max).
fn baruna_like() -> Aircraft {
    let mut ac = rectangular_wing(3);
    ac.name = "baruna-like".into();
    ac.mtow_kg = 144_560.0;
    ac.mass_cases = vec![MassCase { name: "MTOW".into(), mass_kg: 144_560.0, fuel_fill: vec![] }];
    ac.s_ref_m2 = 200.0;
    ac.span_m = 40.02;
    ac.mac_m = 200.0 / 40.02;
    ac.cl_alpha_per_rad = default_cl_alpha_per_rad(40.02 * 40.02 / 200.0);
    ac.cl_max = 1.6;
    ac.cl_min = -0.8 * 1.6;
    ac.speeds.vc_mps = Some(151.0);
    ac.speeds.vd_mps = Some(236.0);
    ac.speeds.va_mps = Some(86.0);
    ac.altitudes_m = vec![0.0, 6_000.0];
    ac
}

fn write_if_asked(name: &str, svg: &str) {
    if let Ok(dir) = std::env::var("WINGBOX_VN_SVG_DIR") {
        let path = std::path::Path::new(&dir).join(name);
        std::fs::write(&path, svg).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
}

fn print_table(env: &Envelope) {
    for d in &env.diagrams {
        println!(
            "{} {:>5.0} m: W/S {:.1} Pa n_pos {:.3} n_neg {:.3} VS1 {:.2} VS- {:.2} VA {:.2} (min {:.2}) \
             VB {:?} VC {:.2} VD {:.2} rho {:.5} mu {:.3} Kg {:.4} Ude VB/VC/VD {:?}/{:.3}/{:.3} \
             dn VB/VC/VD {:?}/{:.4}/{:.4}",
            d.mass_case,
            d.altitude_m,
            d.wing_loading_pa,
            d.n_pos,
            d.n_neg,
            d.vs1_eas_mps,
            d.vs_neg_eas_mps,
            d.va_eas_mps,
            d.va_min_eas_mps,
            d.vb_eas_mps,
            d.vc_eas_mps,
            d.vd_eas_mps,
            d.rho_kg_m3,
            d.mu,
            d.kg,
            d.ude_vb_eas_mps,
            d.ude_vc_eas_mps,
            d.ude_vd_eas_mps,
            d.dn_vb,
            d.dn_vc,
            d.dn_vd
        );
    }
    for c in &env.cases {
        println!("{:<22} n {:>7.4}  V {:>7.2} m/s EAS", c.id, c.n_limit, c.v_eas_mps);
    }
    for w in &env.warnings {
        println!("warning: {w}");
    }
}

#[test]
fn baruna_like_numbers() {
    let ac = baruna_like();
    let env = build(&ac).unwrap();
    print_table(&env);
    let d = &env.diagrams[0];
    // W/S = 144 560 · 9.80665/200 = 7 088.25 Pa; 318 700 lb → 25.337(b) floor 2.5.
    assert!((d.wing_loading_pa - 7_088.25).abs() < 0.01);
    assert_eq!((d.n_pos, d.n_neg), (2.5, -1.0));
    // VS1 = sqrt(2 · 7 088.25/(1.225 · 1.6)) = 85.045 m/s; VA,min = VS1 √2.5 = 134.47 m/s.
    assert!((d.vs1_eas_mps - (2.0 * 7_088.25f64 / (1.225 * 1.6)).sqrt()).abs() < 1e-3);
    assert!((d.va_min_eas_mps - d.vs1_eas_mps * 2.5f64.sqrt()).abs() < 1e-9);
    // The thesis VA = 86 m/s is kept and warned about: it is barely above VS1.
    assert_eq!(d.va_eas_mps, 86.0);
    assert!(env.warnings.iter().any(|w| w.contains("VA = 86.00") && w.contains("25.335(c)(1)")));
    // VC/VD = 151/236 = 0.640 ≤ 0.8: no 25.335(b) warning.
    assert!(!env.warnings.iter().any(|w| w.contains("0.8 VD")));
    // 5 corners and 6 Pratt gusts per diagram: VB (the derived 25.335(d)(1) minimum), VC, VD
    assert_eq!(env.cases.len(), 2 * 11);
}

#[test]
fn svg_single_and_grid() {
    let env = build(&baruna_like()).unwrap();
    let svg = vn_svg(&env.diagrams[1]).unwrap();
    assert!(svg.starts_with("<svg"));
    for text in ["V_EAS [m/s]", "n [-]", "MTOW", "6000 m", "maneuver envelope"] {
        assert!(svg.contains(text), "missing {text:?}");
    }
    // Corner labels are <text> elements of their own (plotters puts the text on its own line).
    for corner in ["A", "C", "D", "E", "F", "H"] {
        assert!(svg.contains(&format!(">\n{corner}\n</text>")), "missing corner {corner}");
    }
    write_if_asked("baruna-like-MTOW-6000m.svg", &svg);
    let grid = vn_svg_grid(&env.diagrams, 2).unwrap();
    assert!(grid.contains("0 m (0 ft)") && grid.contains("6000 m"));
    write_if_asked("baruna-like-grid.svg", &grid);
    assert_eq!(vn_svg_grid(&[], 2), Err(VnSvgError::NoDiagrams));
    // Same input, same bytes.
    assert_eq!(vn_svg(&env.diagrams[1]).unwrap(), svg);
}

#[test]
fn svg_part23_utility_with_vb() {
    let mut ac = rectangular_wing(3);
    ac.regulation = wingbox::model::Regulation::Part23Utility;
    ac.speeds.vb_mps = Some(70.0);
    ac.mass_cases.push(MassCase { name: "LIGHT".into(), mass_kg: 3_500.0, fuel_fill: vec![] });
    ac.altitudes_m = vec![0.0, 3_000.0];
    let env = build(&ac).unwrap();
    let svg = vn_svg(&env.diagrams[0]).unwrap();
    assert!(svg.contains("VB"));
    write_if_asked("utility-MTOW-0m.svg", &svg);
    write_if_asked("utility-grid.svg", &vn_svg_grid(&env.diagrams, 2).unwrap());
}
