//! Static deflection and twist of the beam elements against cantilever closed forms
//! (Roark's *Formulas for Stress and Strain*, Table 8.1 cases 1a, 2a, 2e; St Venant torsion).
//! Hermite and linear elements are exact at the nodes for uniform beams, so the tolerances
//! are round-off (1e-9).

use crate::common::rel;
use wingbox::beam::{solve_static, BeamError, BeamLoads, BeamModel, UniformBeam};

const L: f64 = 12.0;
const EI: f64 = 2.5e7;
const GJ: f64 = 4.0e6;

fn beam(n_elements: usize) -> BeamModel {
    UniformBeam {
        length_m: L,
        n_elements,
        ei_nm2: EI,
        gj_nm2: GJ,
        ea_n: 1e9,
        mass_kg_per_m: 20.0,
        x_cg_offset_m: 0.1,
        torsional_inertia_kgm2_per_m: 2.0,
    }
    .build()
    .unwrap()
}

/// Uniform load q: w(y) = q y² (6L² − 4Ly + y²)/(24 EI), w_tip = qL⁴/(8EI)
/// (Roark Table 8.1 case 2a with w_a = w_l).
#[test]
fn uniform_load_tip_deflection_is_ql4_over_8ei() {
    let b = beam(10);
    let q = 3000.0;
    let loads = BeamLoads { running_force_z_n_per_m: vec![q; b.n_nodes()], ..Default::default() };
    let s = solve_static(&b, &loads).unwrap();
    let tip = q * L.powi(4) / (8.0 * EI);
    assert!(rel(s.tip_deflection_m, tip) < 1e-9, "{} vs {tip}", s.tip_deflection_m);
    for (y, w) in s.y_m.iter().zip(&s.w_m).skip(1) {
        let exact = q * y * y * (6.0 * L * L - 4.0 * L * y + y * y) / (24.0 * EI);
        assert!(rel(*w, exact) < 1e-9, "y = {y}: {w} vs {exact}");
    }
    // Slope at the tip qL³/(6EI).
    assert!(rel(s.slope_rad[10], q * L.powi(3) / (6.0 * EI)) < 1e-9);
    assert_eq!(s.twist_rad.iter().map(|x| x.abs()).fold(0.0, f64::max), 0.0);
}

/// Tip force P: w(y) = P y² (3L − y)/(6 EI), w_tip = PL³/(3EI) (Roark Table 8.1 case 1a).
#[test]
fn tip_load_tip_deflection_is_pl3_over_3ei() {
    let b = beam(7);
    let p = -4500.0; // down
    let mut f = vec![0.0; b.n_nodes()];
    f[7] = p;
    let s = solve_static(&b, &BeamLoads { nodal_force_z_n: f, ..Default::default() }).unwrap();
    assert!(rel(s.tip_deflection_m, p * L.powi(3) / (3.0 * EI)) < 1e-9);
    for (y, w) in s.y_m.iter().zip(&s.w_m).skip(1) {
        assert!(rel(*w, p * y * y * (3.0 * L - y) / (6.0 * EI)) < 1e-9);
    }
}

/// Load falling linearly from q₀ at the root to 0 at the tip: w_tip = q₀L⁴/(30EI); rising from 0
/// at the root to q₀ at the tip: w_tip = 11 q₀L⁴/(120EI) (Roark Table 8.1 case 2a with w_l = 0,
/// and case 2a superposed). Checks the consistent loads of linearly varying running loads.
#[test]
fn triangular_loads() {
    let b = beam(12);
    let q0 = 1000.0;
    let falling: Vec<f64> = b.y_m.iter().map(|y| q0 * (1.0 - y / L)).collect();
    let rising: Vec<f64> = b.y_m.iter().map(|y| q0 * y / L).collect();
    let s1 = solve_static(&b, &BeamLoads { running_force_z_n_per_m: falling, ..Default::default() }).unwrap();
    let s2 = solve_static(&b, &BeamLoads { running_force_z_n_per_m: rising, ..Default::default() }).unwrap();
    assert!(rel(s1.tip_deflection_m, q0 * L.powi(4) / (30.0 * EI)) < 1e-9);
    assert!(rel(s2.tip_deflection_m, 11.0 * q0 * L.powi(4) / (120.0 * EI)) < 1e-9);
}

/// Tip torque T: φ(y) = T y/GJ, φ_tip = TL/GJ; uniform running torque t: φ(y) = t (L y − y²/2)/GJ,
/// φ_tip = tL²/(2GJ) (St Venant torsion, dφ/dy = T(y)/GJ).
#[test]
fn torques_twist_as_tl_over_gj() {
    let b = beam(9);
    let n = b.n_nodes();
    let mut tq = vec![0.0; n];
    tq[n - 1] = 800.0;
    let s = solve_static(&b, &BeamLoads { nodal_torque_nm: tq, ..Default::default() }).unwrap();
    assert!(rel(s.tip_twist_rad, 800.0 * L / GJ) < 1e-9);
    for (y, phi) in s.y_m.iter().zip(&s.twist_rad).skip(1) {
        assert!(rel(*phi, 800.0 * y / GJ) < 1e-9);
    }
    assert_eq!(s.tip_deflection_m, 0.0, "stiffness has no bending-torsion coupling");
    let t = 150.0;
    let s = solve_static(&b, &BeamLoads { running_torque_nm_per_m: vec![t; n], ..Default::default() }).unwrap();
    for (y, phi) in s.y_m.iter().zip(&s.twist_rad).skip(1) {
        assert!(rel(*phi, t * (L * y - y * y / 2.0) / GJ) < 1e-9);
    }
}

/// Linear deflection scales as 1/EI (the Bristol HARW wings: EI·δ = 10.4 × 5 % = 5.2 × 10 %,
/// reference `background-documents.md` seed 003), and the 10 %-of-semi-span flag follows.
#[test]
fn deflection_scales_with_flexibility_and_flags_large_deflection() {
    // Bristol: semi-span 0.85 m, EI = 10.4 N m² for 5 % tip deflection. A uniform load giving 5 %
    // there is q = 0.05·0.85·8·10.4/0.85⁴.
    let (span, ei): (f64, f64) = (0.85, 10.4);
    let q = 0.05 * span * 8.0 * ei / span.powi(4);
    let make = |ei: f64| {
        UniformBeam {
            length_m: span,
            n_elements: 20,
            ei_nm2: ei,
            gj_nm2: 3.0,
            ea_n: 1e6,
            mass_kg_per_m: 0.6965,
            x_cg_offset_m: 0.0,
            torsional_inertia_kgm2_per_m: 1e-4,
        }
        .build()
        .unwrap()
    };
    let loads = BeamLoads { running_force_z_n_per_m: vec![q; 21], ..Default::default() };
    let stiff = solve_static(&make(ei), &loads).unwrap();
    let soft = solve_static(&make(ei / 3.0), &loads).unwrap();
    assert!(rel(stiff.tip_deflection_m / span, 0.05) < 1e-9);
    assert!(rel(soft.tip_deflection_m / stiff.tip_deflection_m, 3.0) < 1e-9);
    assert!(!stiff.large_deflection && stiff.warnings.is_empty());
    assert!(soft.large_deflection, "15 % of the semi-span must be flagged");
    assert!(soft.warnings[0].contains("10 %"));
}

/// A tapered beam converges to the exact solution of the varying-EI cantilever
/// EI(y) = EI₀ (1 − y/(2L)) under a tip load P. Unit-load method:
/// w_tip = ∫₀ᴸ P (L − y)²/EI(y) dy = (P L³/EI₀) ∫₀¹ (1 − u)²/(1 − u/2) du = (2 ln 2 − 1) P L³/EI₀
/// = 0.386294 P L³/EI₀ (substitute v = 1 − u/2).
#[test]
fn tapered_beam_converges_to_unit_load_integral() {
    let exact = (2.0 * 2f64.ln() - 1.0) * 1000.0 * L.powi(3) / EI;
    let mut errors = Vec::new();
    for n_el in [10, 20, 40] {
        let mut b = beam(n_el);
        for i in 0..b.n_nodes() {
            b.ei_nm2[i] = EI * (1.0 - b.y_m[i] / (2.0 * L));
        }
        let mut f = vec![0.0; n_el + 1];
        f[n_el] = 1000.0;
        let s = solve_static(&b, &BeamLoads { nodal_force_z_n: f, ..Default::default() }).unwrap();
        errors.push(rel(s.tip_deflection_m, exact));
    }
    eprintln!(
        "tapered tip deflection error at 10/20/40 elements: {:.2e} {:.2e} {:.2e}",
        errors[0], errors[1], errors[2]
    );
    // Element-mean EI: second-order convergence (error / 4 per halving of the element size).
    assert!(errors[2] < 1e-4, "{errors:?}");
    assert!(errors[0] / errors[1] > 3.5 && errors[1] / errors[2] > 3.5, "{errors:?}");
}

#[test]
fn bad_models_and_loads_are_errors() {
    let good = beam(4);
    let mut b = good.clone();
    b.ei_nm2[2] = 0.0;
    assert!(matches!(
        solve_static(&b, &BeamLoads::default()),
        Err(BeamError::SingularStiffness { field: "ei_nm2", index: 2, .. })
    ));
    let mut b = good.clone();
    b.gj_nm2[4] = -1.0;
    assert!(matches!(solve_static(&b, &BeamLoads::default()), Err(BeamError::SingularStiffness { .. })));
    let mut b = good.clone();
    b.y_m[3] = b.y_m[2];
    assert!(matches!(solve_static(&b, &BeamLoads::default()), Err(BeamError::NotIncreasing { index: 3, .. })));
    let mut b = good.clone();
    b.mass_kg_per_m.pop();
    assert!(matches!(solve_static(&b, &BeamLoads::default()), Err(BeamError::LengthMismatch { .. })));
    let mut b = good.clone();
    b.ei_nm2[1] = f64::INFINITY;
    assert!(matches!(solve_static(&b, &BeamLoads::default()), Err(BeamError::NotFinite { .. })));
    let mut b = good.clone();
    b.y_m.truncate(1);
    assert!(solve_static(&b, &BeamLoads::default()).is_err());
    let loads = BeamLoads { nodal_force_z_n: vec![1.0; 3], ..Default::default() };
    assert!(matches!(solve_static(&good, &loads), Err(BeamError::LengthMismatch { field: "nodal_force_z_n", .. })));
    let loads = BeamLoads { running_torque_nm_per_m: vec![f64::NAN; 5], ..Default::default() };
    assert!(matches!(solve_static(&good, &loads), Err(BeamError::NotFinite { .. })));
    assert!(UniformBeam {
        n_elements: 0,
        ..UniformBeam {
            length_m: 1.0,
            n_elements: 1,
            ei_nm2: 1.0,
            gj_nm2: 1.0,
            ea_n: 1.0,
            mass_kg_per_m: 0.0,
            x_cg_offset_m: 0.0,
            torsional_inertia_kgm2_per_m: 0.0
        }
    }
    .build()
    .is_err());
}

mod never_panics {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// Arbitrary (also negative, zero, huge) inputs give Ok or Err, never a panic; and when
        /// Ok with a tip load on a uniform beam, w_tip = PL³/(3EI).
        #[test]
        fn static_solve_is_total(len in -5.0f64..50.0, ei in -1e3f64..1e9, n in 1usize..12, p in -1e5f64..1e5) {
            let b = BeamModel {
                y_m: (0..=n).map(|i| len * i as f64 / n as f64).collect(),
                x_ref_m: vec![0.0; n + 1],
                ei_nm2: vec![ei; n + 1],
                gj_nm2: vec![1e5; n + 1],
                ea_n: vec![1e8; n + 1],
                ei_edge_nm2: vec![],
                mass_kg_per_m: vec![1.0; n + 1],
                x_cg_offset_m: vec![0.0; n + 1],
                torsional_inertia_kgm2_per_m: vec![0.1; n + 1],
                point_masses: vec![],
            };
            let mut f = vec![0.0; n + 1];
            f[n] = p;
            if let Ok(s) = solve_static(&b, &BeamLoads { nodal_force_z_n: f, ..Default::default() }) {
                let exact = p * len.powi(3) / (3.0 * ei);
                prop_assert!((s.tip_deflection_m - exact).abs() <= 1e-7 * exact.abs() + 1e-300);
            } else {
                prop_assert!(len <= 0.0 || ei <= 0.0);
            }
        }
    }
}

/// 100 000 elements: the deflection under a uniform load is still qL⁴/(8EI) at the tip and
/// q y² (6L² − 4Ly + y²)/(24 EI) along the span, and the tip twist under a tip torque TL/GJ,
/// within 1e-10 (the solver integrates curvatures; a Cholesky factor of the assembled K, whose
/// condition number grows as n⁴, was 4·10⁻⁵ wrong already at 900 elements).
#[test]
fn hundred_thousand_elements_keep_every_digit() {
    let b = beam(100_000);
    let q = 3000.0;
    let mut loads = BeamLoads { running_force_z_n_per_m: vec![q; b.n_nodes()], ..Default::default() };
    loads.nodal_torque_nm = vec![0.0; b.n_nodes()];
    loads.nodal_torque_nm[100_000] = 5e3;
    let s = solve_static(&b, &loads).unwrap();
    assert!(rel(s.tip_deflection_m, q * L.powi(4) / (8.0 * EI)) < 1e-10, "{}", s.tip_deflection_m);
    assert!(rel(s.tip_twist_rad, 5e3 * L / GJ) < 1e-10, "{}", s.tip_twist_rad);
    for i in (10_000..=100_000).step_by(10_000) {
        let y = s.y_m[i];
        let exact = q * y * y * (6.0 * L * L - 4.0 * L * y + y * y) / (24.0 * EI);
        assert!(rel(s.w_m[i], exact) < 1e-10, "y = {y}: {} vs {exact}", s.w_m[i]);
    }
}
