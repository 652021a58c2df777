//! Spar webs and caps (docs/method.md §7.4, §7.8) against closed forms: Kuhn's incomplete
//! diagonal tension, the shear–bending interaction of shear-resistant webs, and the caps' share
//! of the bending moment.

use std::f64::consts::PI;

use wingbox::model::{builtin_material, example, WebDesign};
use wingbox::sizing::tension_field::{self, DiagonalTension};
use wingbox::sizing::webs::{self, WebLoads, WebPanel};
use wingbox::sizing::{Criterion, Rounding};

const EXACT: Rounding<'static> = Rounding { sheet_gauges_m: &[], plate: None };

fn al() -> wingbox::model::Material {
    builtin_material("AL2024-T3").unwrap()
}

fn panel(mat: &wingbox::model::Material, design: WebDesign) -> WebPanel<'_> {
    WebPanel {
        depth_m: 0.6,
        panel_width_m: 0.5,
        k_web: 4.83,
        material: mat,
        design,
        tension_field_threshold_m: 1.0e-3,
        upright_area_m2: Some(200e-6),
    }
}

/// A tension-field web sized for q sits on Kuhn's allowable: τ = τ_all(k) with
/// k = tanh(0.5 log10(τ/τ_cr)) (NACA TN 2661 eq. 30a) and τ_all = 1/((1 − k)/Fsu + 2k/Ftu)
/// (α = 45°); its caps take P_F = k q h/2 each (Bruhn eq. C11.9) and its uprights
/// σ_u = k τ/(A_u/(d t) + 0.5 (1 − k)) (Bruhn eq. C11.13).
#[test]
fn a_tension_field_web_sits_on_kuhns_allowable() {
    let mat = al();
    let p = panel(&mat, WebDesign::TensionField);
    for q in [3e5, 8e5, 2e6] {
        let loads = WebLoads { q_npm: q, case: 0, sigma_b_pa: 0.0 };
        let (r, design) = webs::size_web(&loads, &p, 0.5e-3, &EXACT);
        assert_eq!(design, WebDesign::TensionField);
        let t = r.thickness_m;
        let tau = q / t;
        let tau_cr = 4.83 * mat.e_pa * (t / 0.5).powi(2);
        let k = (0.5 * (tau / tau_cr).log10()).tanh();
        let tau_all = 1.0 / ((1.0 - k) / mat.fsu_pa + 2.0 * k / mat.ftu_pa);
        assert!(k > 0.0 && k < 1.0, "q {q}: incomplete diagonal tension, k = {k}");
        assert!((tau / tau_all - 1.0).abs() < 1e-9, "q {q}: τ {tau} τ_all {tau_all}");
        assert!(r.governing == Criterion::TensionFieldStrength);
        let dt = DiagonalTension::of(t, q, &p);
        assert!((dt.cap_load_n(q, 0.6) - k * q * 0.6 / 2.0).abs() < 1e-9 * q);
        let sigma_u = k * tau / (200e-6 / (0.5 * t) + 0.5 * (1.0 - k));
        assert!((dt.upright_stress_pa(200e-6, 0.5, t) - sigma_u).abs() < 1e-6 * sigma_u);
        let ms = r.checks.iter().find(|c| c.criterion == Criterion::WebUprightStrength).unwrap().margin.unwrap();
        assert!((ms - (mat.fcy_pa / sigma_u - 1.0)).abs() < 1e-9);
        // a shear-resistant web for the same q is thicker: it may not buckle
        let (sr, _) = webs::size_web(&loads, &panel(&mat, WebDesign::ShearResistant), 0.5e-3, &EXACT);
        assert!(sr.thickness_m > t);
    }
}

/// A shear-resistant web under in-plane bending alone needs t = h √(σ_b/(23.9 π²E/(12(1 − ν²))))
/// (Timoshenko & Gere §9.4, k_b = 23.9), under shear alone the shear-buckling t; under both it
/// sits on R_b² + R_s² = 1 (NACA TN 3781).
#[test]
fn a_shear_resistant_web_sits_on_the_bending_shear_interaction() {
    let mat = al();
    let p = panel(&mat, WebDesign::ShearResistant);
    let ff = PI * PI / (12.0 * (1.0 - mat.nu * mat.nu));
    let t_b = tension_field::web_for_bending_shear_m(0.0, 150e6, &p);
    assert!((t_b - 0.6 * (150e6 / (23.9 * ff * mat.e_pa)).sqrt()).abs() < 1e-12);
    let t_s = tension_field::web_for_bending_shear_m(3e5, 0.0, &p);
    assert!((t_s - webs::web_for_buckling_m(3e5, &p)).abs() < 1e-12 * t_s);
    for (q, sigma) in [(3e5, 150e6), (1e6, 20e6), (5e4, 250e6)] {
        let t = tension_field::web_for_bending_shear_m(q, sigma, &p);
        let r_b = sigma / (23.9 * ff * mat.e_pa * (t / 0.6).powi(2));
        let r_s = q / t / (4.83 * mat.e_pa * (t / 0.5).powi(2));
        assert!((r_b * r_b + r_s * r_s - 1.0).abs() < 1e-10, "q {q} σ {sigma}: {}", r_b * r_b + r_s * r_s);
        assert!(tension_field::bending_shear_margin(t, q, sigma, &p).unwrap().abs() < 1e-10);
    }
}

/// With `auto` each web takes the lighter design.
#[test]
fn auto_takes_the_lighter_design() {
    let mat = al();
    for (q, sigma) in [(1e6, 100e6), (1e4, 0.0), (2e5, 280e6)] {
        let loads = WebLoads { q_npm: q, case: 0, sigma_b_pa: sigma };
        let (a, d) = webs::size_web(&loads, &panel(&mat, WebDesign::Auto), 0.5e-3, &EXACT);
        let (sr, _) = webs::size_web(&loads, &panel(&mat, WebDesign::ShearResistant), 0.5e-3, &EXACT);
        let (tf, _) = webs::size_web(&loads, &panel(&mat, WebDesign::TensionField), 0.5e-3, &EXACT);
        assert_eq!(a.thickness_m, sr.thickness_m.min(tf.thickness_m), "q {q}");
        assert_eq!(d == WebDesign::TensionField, tf.thickness_m < sr.thickness_m);
    }
}

/// The covers carry (1 − f) M as a couple and the four spar caps f M: at every station
/// N b h + 2 P_b h = M for the largest |M| (moment equilibrium of the section), and each cap's
/// area is (P_b + P_F)/Fcy.
#[test]
fn covers_and_caps_share_the_bending_moment() {
    let mut ac = example::rectangular_wing(11);
    ac.spars.cap_bending_fraction = 0.25;
    ac.gust_method = wingbox::model::GustMethod::Pratt;
    let run = match wingbox::analysis::size(
        &ac,
        &wingbox::analysis::SizeOptions { skip_structure: true, ..Default::default() },
    )
    .unwrap()
    {
        wingbox::analysis::SizingRun::Standard(r) => *r,
        _ => unreachable!(),
    };
    let sz = &run.result.sizing;
    let env = &run.result.loads.envelope;
    for s in 0..ac.stations.len() - 1 {
        let sec = &sz.sections[s];
        let m = env.m.max[s];
        let covers = sz.loads.upper[s].compression_npm * sec.width_m * sec.depth_m;
        let caps = 2.0 * sz.spars.cap_loads_front[s].bending_n * sec.depth_m;
        assert!(((covers + caps) - m).abs() < 1e-9 * m, "station {s}: {covers} + {caps} vs {m}");
        let l = sz.spars.cap_loads_front[s];
        let a = (l.bending_n + l.diagonal_tension_n) / ac.materials.spar.fcy_pa;
        assert!((sz.spars.cap_front[s].area_m2 - a.max(l.bending_n / ac.materials.spar.ftu_pa)).abs() < 1e-15);
    }
    // the caps weigh ρ 2 (A_f + A_r)/cos Λ per unit span
    let m0 = &sz.mass.per_span[0];
    let want = ac.materials.spar.density_kg_m3 * 2.0 * (sz.spars.cap_front[0].area_m2 + sz.spars.cap_rear[0].area_m2);
    assert!((m0.spar_caps - want).abs() < 1e-12 * want);
}
