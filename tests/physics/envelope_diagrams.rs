//! Whole V-n diagrams and the case matrix built from `model::example::rectangular_wing`
//! fixtures: the §6d transport and §6e Part 23 examples of `docs/far25-and-sizing.md`,
//! the negative branch, Mach limitation, warnings, errors, ids and JSON keys.

use crate::common::fixtures::transport_6d;
use crate::common::{bisect, close};
use wingbox::atmosphere::IsaState;
use wingbox::envelope::us_units::{mps_from_kt, FOOT_M, KNOT_MPS, POUND_KG, PSF_PA};
use wingbox::envelope::{build, generated_cases, EnvelopeError, VnDiagram};
use wingbox::model::{example::rectangular_wing, Aircraft, CaseKind, MassCase, Regulation, G0_MPS2};

fn kt(v_mps: f64) -> f64 {
    v_mps / KNOT_MPS
}

/// Reference §6e Part 23 GA airplane: W = 2 450 lb, S = 174 ft², c̄ = 4.9 ft, a = 4.7 /rad,
/// CL,max = 1.6, sea level, no design speeds given.
fn ga_6e() -> Aircraft {
    let mut ac = rectangular_wing(3);
    let m = 2_450.0 * POUND_KG;
    ac.regulation = Regulation::Part23Normal;
    ac.mtow_kg = m;
    ac.mass_cases = vec![MassCase { name: "MTOW".into(), mass_kg: m, fuel_fill: vec![] }];
    ac.s_ref_m2 = 174.0 * FOOT_M * FOOT_M;
    ac.mac_m = 4.9 * FOOT_M;
    ac.cl_alpha_per_rad = 4.7;
    ac.cl_max = 1.6;
    ac.cl_min = -1.28;
    ac.speeds = Default::default();
    ac.altitudes_m = vec![0.0];
    ac
}

#[test]
fn transport_6d_sea_level() {
    let env = build(&transport_6d()).unwrap();
    let d = &env.diagrams[0];
    assert_eq!(d.n_pos, 2.5); // 162 040 lb → 2.2395 raw, floor 2.5
    assert_eq!(d.n_neg, -1.0);
    assert!(close(d.wing_loading_pa, 5_879.19, 5e-3));
    assert!(close(kt(d.vs1_eas_mps), 155.497, 5e-4));
    assert!(close(kt(d.va_eas_mps), 245.862, 5e-4)); // VS1 √2.5
    assert!(close(d.mu, 46.7203, 5e-4));
    assert!(close(d.kg, 0.790343, 5e-6));
    assert!(close(d.dn_vc, 1.1297, 5e-5)); // 50 ft/s at 350 KEAS
    assert!(close(d.dn_vd, 0.6940, 5e-5)); // 25 ft/s at 430 KEAS
    assert!(close(d.ude_vc_eas_mps, 50.0 * FOOT_M, 1e-12));
    // VB,min = 234.106 KEAS in the 498 form of 25.335(d)(1); the consistent-unit form is
    // 0.03 % lower (498 rounds 498.53). Both evaluated:
    let vb = d.vb_eas_mps.unwrap();
    assert!(!d.vb_given);
    assert!(close(kt(vb), 234.106, 234.106 * 5e-4), "{}", kt(vb));
    let w_psf = d.wing_loading_pa / PSF_PA;
    let vb_498 = kt(d.vs1_eas_mps) * (1.0 + d.kg * 56.0 * 350.0 * 5.0 / (498.0 * w_psf)).sqrt();
    assert!(close(vb_498, 234.106, 5e-4), "{vb_498}");
    assert!(close(kt(d.uref_eas_mps.unwrap()), 56.0 * FOOT_M / KNOT_MPS, 1e-9));
    // VC = 350 ≥ VB + 43.796 kt = 277.9 → no 25.335(a)(2) warning; VD = 430 < VC/0.8 = 437.5
    // → the 25.335(b) warning.
    assert!(!env.warnings.iter().any(|w| w.contains("25.335(a)(2)")), "{:?}", env.warnings);
    assert!(env.warnings.iter().any(|w| w.contains("25.335(b)") && w.contains("0.8 VD")), "{:?}", env.warnings);
}

#[test]
fn transport_6d_at_20000_ft() {
    let env = build(&transport_6d()).unwrap();
    let d = &env.diagrams[1];
    assert!(close(d.altitude_m, 6_096.0, 1e-9));
    assert!(close(d.rho_kg_m3, 0.65269, 5e-6));
    assert!(close(d.mu, 87.687, 5e-3));
    // Reference §6d prints Kg = 0.829792, but 0.88 μ/(5.3 + μ) of its own μ = 87.687 is
    // 0.829841, and its Δn = 1.1862 = 1.1297 × 0.829841/0.790343 follows the latter: the
    // printed Kg is off by 5e-5. Checked against the formula of the printed μ and Δn.
    assert!(close(d.kg, 0.88 * 87.687 / (5.3 + 87.687), 5e-6));
    assert!(close(d.kg, 0.829792, 1e-4));
    assert!(close(d.dn_vc, 1.1862, 5e-5));
    // Ude still 66/50/25 ft/s at 20 000 ft; Uref(20 000 ft) = 41.4289 ft/s.
    assert!(close(d.ude_vd_eas_mps, 25.0 * FOOT_M, 1e-12));
    assert!(close(d.uref_eas_mps.unwrap() / FOOT_M, 41.4289, 5e-5));
    // Same EAS stall speed at altitude.
    assert!(close(d.vs1_eas_mps, env.diagrams[0].vs1_eas_mps, 1e-12));
}

#[test]
fn part23_example_6e() {
    let env = build(&ga_6e()).unwrap();
    let d = &env.diagrams[0];
    assert!(close(d.wing_loading_pa / PSF_PA, 14.0805, 5e-5));
    assert!(close(d.mu, 15.9896, 5e-4));
    assert!(close(d.kg, 0.660926, 5e-6));
    assert!(close(kt(d.vc_eas_mps), 123.829, 5e-4)); // VC,min = 33 √(W/S), derived
    assert!(close(kt(d.vd_eas_mps), 173.361, 5e-4)); // 1.4 VC,min > 1.25 VC
                                                     // §6e prints n_gust in the 498 form of 23.341, n = 1 + Kg Ude V a/(498 W/S); wingbox's
                                                     // consistent-unit Δn is that times 498/498.53 (docs/far25-and-sizing.md §1.15, 498.53 = 2/(ρ0·1.68781)).
    let slug_per_ft3 = (POUND_KG * G0_MPS2 / FOOT_M) / FOOT_M.powi(3); // kg/m³
    let k498 = 2.0 / (1.225 / slug_per_ft3 * (KNOT_MPS / FOOT_M));
    assert!(close(k498, 498.53, 0.01), "{k498}");
    assert!(close(1.0 + d.dn_vc * k498 / 498.0, 3.7428, 5e-5));
    assert!(close(1.0 + d.dn_vd * k498 / 498.0, 2.9200, 5e-5));
    assert!(close(1.0 + d.dn_vc, 3.7399, 5e-5));
    assert!(close(kt(d.vs1_eas_mps), 50.984, 5e-4));
    assert_eq!(d.n_pos, 3.8);
    assert!(close(kt(d.va_eas_mps), 99.386, 5e-4)); // VS √3.8
    assert!(close(d.n_neg, -0.4 * 3.8, 1e-12)); // 23.337(b)(1)
    assert_eq!(d.n_neg_at_vd, 0.0);
    // No VB for a non-commuter Part 23 airplane without a given VB: null in JSON, no cases.
    assert_eq!((d.vb_eas_mps, d.ude_vb_eas_mps, d.dn_vb), (None, None, None));
    assert!(d.uref_eas_mps.is_none());
    assert!(env.warnings.iter().any(|w| w.contains("vc not given") && w.contains("23.335(a)")));
    assert!(!env.cases.iter().any(|c| c.id.contains("VB")));
}

#[test]
fn part23_vc_below_minimum_is_warned() {
    let mut ac = ga_6e();
    ac.speeds.vc_mps = Some(mps_from_kt(110.0));
    ac.speeds.vd_mps = Some(mps_from_kt(140.0)); // below 1.4 · 123.8 = 173.4
    let env = build(&ac).unwrap();
    assert!(env.warnings.iter().any(|w| w.contains("below the 14 CFR 23.335(a) minimum")), "{:?}", env.warnings);
    assert!(env.warnings.iter().any(|w| w.contains("below the 14 CFR 23.335(b) minimum")), "{:?}", env.warnings);
}

/// Diagram 0 of `ac` with VC = 100, VD = 140 m/s.
fn diagram(ac: &mut Aircraft) -> VnDiagram {
    ac.speeds.vc_mps = Some(100.0);
    ac.speeds.vd_mps = Some(140.0);
    build(ac).unwrap().diagrams.remove(0)
}

#[test]
fn negative_branch_part25_linear_to_zero_at_vd() {
    let d = diagram(&mut rectangular_wing(3));
    // 25.337(c): -1.0 up to VC, linear to 0 at VD.
    assert_eq!(d.n_min_at(100.0), -1.0);
    assert!(close(d.n_min_at(80.0), -1.0, 1e-12));
    assert!(close(d.n_min_at(120.0), -0.5, 1e-12));
    assert!(close(d.n_min_at(140.0), 0.0, 1e-12));
    assert!(close(d.corner("F").unwrap().n, -1.0, 1e-12));
    assert!(close(d.corner("E").unwrap().n, 0.0, 1e-12));
    // Negative stall curve: −(V/VS,neg)², VS,neg = sqrt(2W/(ρ0 S |cl_min|)).
    let vs_neg = (2.0 * 5_000.0 * G0_MPS2 / (1.225 * 40.0 * 1.12)).sqrt();
    assert!(close(d.vs_neg_eas_mps, vs_neg, 1e-9));
    assert!(close(d.n_min_at(0.5 * vs_neg), -0.25, 1e-12));
    let h = d.corner("H").unwrap();
    assert!(close(h.v_eas_mps, vs_neg, 1e-9)); // √|−1| · VS,neg
    assert!(close(h.n, -1.0, 1e-12));
}

#[test]
fn negative_branch_part23_categories() {
    for (reg, n_pos, n_neg, n_vd) in [
        (Regulation::Part23Normal, None, -0.4, 0.0),
        (Regulation::Part23Utility, Some(4.4), -0.4 * 4.4, -1.0),
        (Regulation::Part23Acrobatic, Some(6.0), -0.5 * 6.0, -1.0),
    ] {
        let mut ac = rectangular_wing(3);
        ac.regulation = reg;
        let d = diagram(&mut ac);
        if let Some(n) = n_pos {
            assert_eq!(d.n_pos, n);
        }
        let n_neg = if n_pos.is_none() { n_neg * d.n_pos } else { n_neg };
        assert!(close(d.n_neg, n_neg, 1e-12), "{reg:?}");
        assert!(close(d.n_min_at(100.0), n_neg, 1e-12));
        assert!(close(d.n_min_at(120.0), 0.5 * (n_neg + n_vd), 1e-12));
        assert!(close(d.n_min_at(140.0), n_vd, 1e-12));
    }
}

#[test]
fn custom_uav_factors_given_and_missing() {
    let mut ac = rectangular_wing(3);
    ac.regulation = Regulation::Custom;
    ac.n_pos = Some(4.4);
    ac.n_neg = Some(-1.8);
    let env = build(&ac).unwrap();
    let d = &env.diagrams[0];
    assert_eq!((d.n_pos, d.n_neg, d.n_neg_at_vd), (4.4, -1.8, 0.0));
    // both factors given: no warning at all (the "custom without n_pos/n_neg" ones come below)
    assert!(env.warnings.is_empty(), "{:?}", env.warnings);
    // Not given: warned, part23-normal fallback.
    ac.n_pos = None;
    ac.n_neg = None;
    let env = build(&ac).unwrap();
    assert!(env.warnings.iter().any(|w| w.contains("custom without n_pos")));
    assert!(env.warnings.iter().any(|w| w.contains("custom without n_neg")));
    assert!(close(env.diagrams[0].n_pos, 3.2416, 1e-4));
}

#[test]
fn overrides_below_minimum_are_warned() {
    let mut ac = rectangular_wing(3);
    ac.n_pos = Some(2.5); // 25.337(b) gives 3.24 at 11 023 lb
    ac.n_neg = Some(-0.5);
    let env = build(&ac).unwrap();
    assert_eq!(env.diagrams[0].n_pos, 2.5);
    assert!(env.warnings.iter().any(|w| w.contains("n_pos = 2.500 is below the 14 CFR 25.337")));
    assert!(env.warnings.iter().any(|w| w.contains("n_neg = -0.500 is less severe")));
}

#[test]
fn va_derived_given_and_warned() {
    let mut ac = rectangular_wing(3);
    let d = diagram(&mut ac);
    assert!(close(d.va_eas_mps, d.vs1_eas_mps * d.n_pos.sqrt(), 1e-12));
    ac.speeds.va_mps = Some(0.9 * d.va_eas_mps);
    let env = build(&ac).unwrap();
    assert!(close(env.diagrams[0].va_eas_mps, 0.9 * d.va_eas_mps, 1e-12));
    assert!(env.warnings.iter().any(|w| w.contains("25.335(c)(1)")), "{:?}", env.warnings);
    // VA need not exceed VC (25.335(c)(3)): heavy aircraft, stall corner beyond VC.
    let mut heavy = rectangular_wing(3);
    heavy.mass_cases[0].mass_kg = 40_000.0;
    heavy.mtow_kg = 40_000.0;
    let d = diagram(&mut heavy);
    assert!(d.va_min_eas_mps > 100.0);
    assert_eq!(d.va_eas_mps, 100.0);
}

#[test]
fn vb_given_gives_gust_cases_and_checks() {
    let mut ac = rectangular_wing(3);
    ac.speeds.vb_mps = Some(60.0);
    let env = build(&ac).unwrap();
    let d = &env.diagrams[0];
    assert!(d.vb_given);
    assert_eq!(d.vb_eas_mps, Some(60.0));
    assert!(close(d.ude_vb_eas_mps.unwrap(), 66.0 * FOOT_M, 1e-12));
    let dn = wingbox::envelope::gust::delta_n(d.kg, 66.0 * FOOT_M, 60.0, ac.cl_alpha_per_rad, d.wing_loading_pa);
    assert!(close(d.dn_vb.unwrap(), dn, 1e-12));
    let up = env.cases.iter().find(|c| c.id == "GUST+VB-MTOW-0m").unwrap();
    let down = env.cases.iter().find(|c| c.id == "GUST-VB-MTOW-0m").unwrap();
    assert!(close(up.n_limit, 1.0 + dn, 1e-12) && close(down.n_limit, 1.0 - dn, 1e-12));
    assert_eq!((up.kind, down.kind), (CaseKind::GustPositive, CaseKind::GustNegative));
    // Given below the 25.335(d)(1) minimum: warned.
    assert!(d.vb_min_eas_mps.unwrap() > 60.0);
    assert!(env.warnings.iter().any(|w| w.contains("25.335(d)(1) minimum")));
    // VC too close to VB: 25.335(a)(2) warning (100 < 95 + 1.32·17.07).
    ac.speeds.vb_mps = Some(95.0);
    let env = build(&ac).unwrap();
    assert!(env.warnings.iter().any(|w| w.contains("25.335(a)(2)")), "{:?}", env.warnings);
}

#[test]
fn mach_limited_vc_vd_above_crossover() {
    let mut ac = rectangular_wing(3);
    ac.speeds.vc_mps = Some(100.0);
    ac.speeds.vd_mps = Some(125.0);
    ac.speeds.mc = Some(0.30); // crossover: 0.30 a √σ = 100 m/s near 1 100 m
    ac.speeds.md = Some(0.38);
    ac.altitudes_m = vec![0.0, 6_000.0, 12_000.0];
    let env = build(&ac).unwrap();
    let sl = &env.diagrams[0];
    assert!(!sl.vc_mach_limited && !sl.vd_mach_limited);
    assert_eq!((sl.vc_eas_mps, sl.vd_eas_mps), (100.0, 125.0));
    for d in &env.diagrams[1..] {
        let isa = IsaState::at(d.altitude_m).unwrap();
        assert!(d.vc_mach_limited && d.vd_mach_limited, "{}", d.altitude_m);
        // VC_EAS(h) = MC a(h) √σ(h), same for VD.
        assert!(close(d.vc_eas_mps, 0.30 * isa.speed_of_sound_mps * isa.sigma.sqrt(), 1e-9));
        assert!(close(d.vd_eas_mps, 0.38 * isa.speed_of_sound_mps * isa.sigma.sqrt(), 1e-9));
        assert!(close(isa.mach_from_eas(d.vc_eas_mps), 0.30, 1e-12));
        // The negative branch and the cases follow the limited speeds.
        assert!(close(d.n_min_at(d.vc_eas_mps), -1.0, 1e-12));
        assert!(close(d.n_min_at(d.vd_eas_mps), 0.0, 1e-12));
        let tag = wingbox::envelope::altitude_tag(d.altitude_m);
        let nlaa = env.cases.iter().find(|c| c.id == format!("NLAA-MTOW-{tag}")).unwrap();
        assert!(close(nlaa.v_eas_mps, d.vc_eas_mps, 1e-12));
        let plaa = env.cases.iter().find(|c| c.id == format!("PLAA-MTOW-{tag}")).unwrap();
        assert!(close(plaa.v_eas_mps, d.vd_eas_mps, 1e-12));
    }
    // Just below the crossover VC is not limited, just above it is.
    let crossover = bisect(|h| IsaState::at(h).unwrap().eas_from_mach(0.30) - 100.0, 0.0, 6_000.0);
    for (h, limited) in [(crossover - 10.0, false), (crossover + 10.0, true)] {
        ac.altitudes_m = vec![h];
        assert_eq!(build(&ac).unwrap().diagrams[0].vc_mach_limited, limited, "{h}");
    }
    // MD − MC = 0.08: no 25.335(b)(2) warning; 0.06: warned.
    assert!(!env.warnings.iter().any(|w| w.contains("25.335(b)(2)")));
    ac.speeds.md = Some(0.36);
    assert!(build(&ac).unwrap().warnings.iter().any(|w| w.contains("below 0.07 M")));
}

#[test]
fn case_matrix_ids_order_and_corners() {
    let mut ac = rectangular_wing(3);
    ac.mzfw_kg = Some(4_000.0);
    ac.mass_cases.push(MassCase { name: "MZFW".into(), mass_kg: 4_000.0, fuel_fill: vec![] });
    ac.altitudes_m = vec![0.0, 6_000.4];
    let env = build(&ac).unwrap();
    assert_eq!(env.diagrams.len(), 4);
    let ids: Vec<&str> = env.cases.iter().map(|c| c.id.as_str()).collect();
    // part25: the VB gusts at the derived 25.335(d)(1) VB too (issue 17 item 2)
    let tags =
        ["PHAA", "PLAA", "NHAA", "NLAA", "NLAA-VD", "GUST+VB", "GUST-VB", "GUST+VC", "GUST-VC", "GUST+VD", "GUST-VD"];
    let mut expected = Vec::new();
    for m in ["MTOW", "MZFW"] {
        for h in ["0m", "6000m"] {
            for t in tags {
                expected.push(format!("{t}-{m}-{h}"));
            }
        }
    }
    assert_eq!(ids, expected);
    assert!(ids.contains(&"PLAA-MZFW-6000m"));
    // Deterministic.
    assert_eq!(build(&ac).unwrap().cases, env.cases);
    assert_eq!(generated_cases(&ac, &env.diagrams), env.cases);
    // Every corner of every diagram is a case of that diagram; mass index and altitude match.
    for d in &env.diagrams {
        let mine: Vec<_> =
            env.cases.iter().filter(|c| c.mass_case == d.mass_case_index && c.altitude_m == d.altitude_m).collect();
        assert_eq!(mine.len(), tags.len());
        for label in ["A", "D", "E", "F", "H"] {
            let k = d.corner(label).unwrap();
            assert!(
                mine.iter().any(|c| close(c.v_eas_mps, k.v_eas_mps, 1e-12) && close(c.n_limit, k.n, 1e-12)),
                "corner {label} of {} at {} m",
                d.mass_case,
                d.altitude_m
            );
        }
        assert!(!d.vb_given && d.vb_eas_mps.is_some());
        for g in d.gust_lines() {
            for n in [1.0 + g.delta_n, 1.0 - g.delta_n] {
                assert!(mine.iter().any(|c| close(c.v_eas_mps, g.v_eas_mps, 1e-12) && close(c.n_limit, n, 1e-12)));
            }
        }
        let kinds: Vec<CaseKind> = mine.iter().map(|c| c.kind).collect();
        assert_eq!(&kinds[..5], &[CaseKind::Phaa, CaseKind::Plaa, CaseKind::Nhaa, CaseKind::Nlaa, CaseKind::Nlaa]);
    }
    // MZFW is lighter: lower VS1, higher gust Δn.
    assert!(env.diagrams[2].vs1_eas_mps < env.diagrams[0].vs1_eas_mps);
    assert!(env.diagrams[2].dn_vc > env.diagrams[0].dn_vc);
    // n_pos from MTOW for both (25.337(b) W = design MTOW).
    assert_eq!(env.diagrams[2].n_pos, env.diagrams[0].n_pos);
}

#[test]
fn utility_nlaa_at_vd_is_minus_one() {
    let mut ac = rectangular_wing(3);
    ac.regulation = Regulation::Part23Utility;
    let env = build(&ac).unwrap();
    let e = env.cases.iter().find(|c| c.id == "NLAA-VD-MTOW-0m").unwrap();
    assert_eq!(e.n_limit, -1.0);
    // VD = max(1.25 VC, 1.4895 VC,min) (23.335(b); W/S = 25.6 psf) = 126.7 m/s.
    let d = &env.diagrams[0];
    assert!(close(e.v_eas_mps, d.vd_eas_mps, 1e-12));
    assert!(d.vd_eas_mps > 125.0);
    assert!(close(d.n_min_at(0.5 * (d.vc_eas_mps + d.vd_eas_mps)), 0.5 * (-1.76 - 1.0), 1e-12));
}

#[test]
fn altitudes_out_of_range_or_repeated_are_skipped() {
    let mut ac = rectangular_wing(3);
    ac.altitudes_m = vec![0.0, 25_000.0, 0.3, 3_000.0];
    let env = build(&ac).unwrap();
    let h: Vec<f64> = env.diagrams.iter().map(|d| d.altitude_m).collect();
    assert_eq!(h, vec![0.0, 3_000.0]);
    assert!(env.warnings.iter().any(|w| w.contains("25000")));
    assert!(env.warnings.iter().any(|w| w.contains("repeats")));
    ac.altitudes_m = vec![30_000.0];
    assert_eq!(build(&ac).unwrap_err(), EnvelopeError::NoAltitudes);
    // Above 50 000 ft the Pratt table is held, with a warning.
    ac.altitudes_m = vec![16_000.0];
    let env = build(&ac).unwrap();
    assert!(close(env.diagrams[0].ude_vc_eas_mps, 25.0 * FOOT_M, 1e-12));
    assert!(env.warnings.iter().any(|w| w.contains("50 000 ft")));
}

#[test]
fn unusable_inputs_are_typed_errors() {
    let mut ac = rectangular_wing(3);
    ac.speeds.vc_mps = None;
    assert_eq!(build(&ac).unwrap_err(), EnvelopeError::MissingVc { regulation: "part25" });
    let mut ac = rectangular_wing(3);
    ac.speeds.vd_mps = Some(90.0);
    assert!(matches!(build(&ac), Err(EnvelopeError::VdNotAboveVc { .. })));
    let mut ac = rectangular_wing(3);
    ac.n_neg = Some(1.0);
    assert!(matches!(build(&ac), Err(EnvelopeError::NNegPositive { .. })));
    let mut ac = rectangular_wing(3);
    ac.n_pos = Some(0.8);
    assert!(matches!(build(&ac), Err(EnvelopeError::NPosNotAboveOne { .. })));
    let mut ac = rectangular_wing(3);
    ac.s_ref_m2 = 0.0;
    assert!(matches!(build(&ac), Err(EnvelopeError::NotPositive { .. })));
    let mut ac = rectangular_wing(3);
    ac.mass_cases.clear();
    assert_eq!(build(&ac).unwrap_err(), EnvelopeError::NoMassCases);
    let mut ac = rectangular_wing(3);
    ac.speeds.mc = Some(0.5);
    ac.speeds.md = Some(0.5);
    assert!(matches!(build(&ac), Err(EnvelopeError::MdNotAboveMc { .. })));
    // The message names the quantity.
    let mut ac = rectangular_wing(3);
    ac.cl_max = f64::NAN;
    assert!(build(&ac).unwrap_err().to_string().contains("cl_max"));
}

#[test]
fn cl_min_not_negative_falls_back_with_warning() {
    let mut ac = rectangular_wing(3);
    ac.cl_min = 0.3;
    let env = build(&ac).unwrap();
    assert!(env.warnings.iter().any(|w| w.contains("cl_min")));
    let vs_neg = (2.0 * 5_000.0 * G0_MPS2 / (1.225 * 40.0 * 0.8 * 1.4)).sqrt();
    assert!(close(env.diagrams[0].vs_neg_eas_mps, vs_neg, 1e-9));
}

#[test]
fn json_has_the_contract_keys() {
    let mut ac = rectangular_wing(3);
    ac.altitudes_m = vec![0.0, 6_000.0];
    let env = build(&ac).unwrap();
    let v = serde_json::to_value(&env.diagrams[1]).unwrap();
    for key in [
        "mass_case",
        "altitude",
        "mass",
        "n_pos",
        "n_neg",
        "vs1",
        "va",
        "vb",
        "vc",
        "vd",
        "rho",
        "mu",
        "kg",
        "ude_vb",
        "ude_vc",
        "ude_vd",
        "dn_vb",
        "dn_vc",
        "dn_vd",
        "warnings",
    ] {
        assert!(v.get(key).is_some(), "missing key {key}");
    }
    assert_eq!(v["mass_case"], "MTOW");
    assert_eq!(v["altitude"], 6_000.0);
    assert!((v["rho"].as_f64().unwrap() - IsaState::at(6_000.0).unwrap().density_kg_m3).abs() < 1e-15);
    // part25: VB derived from 25.335(d) is shown (no VB cases, since VB is not given).
    assert!(v["vb"].is_number() && v["dn_vb"].is_number());
    assert_eq!(v["corners"][0]["label"], "A");
    // part23 without VB: null.
    ac.regulation = Regulation::Part23Normal;
    let v = serde_json::to_value(&build(&ac).unwrap().diagrams[0]).unwrap();
    assert!(v["vb"].is_null() && v["ude_vb"].is_null() && v["dn_vb"].is_null());
    // The whole envelope serializes.
    assert!(serde_json::to_string(&env).unwrap().contains("\"cases\""));
}
