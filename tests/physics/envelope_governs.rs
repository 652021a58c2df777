//! The load envelope picks the case that must govern on wings built so that the answer is
//! known in advance (issue 4).

use wingbox::envelope;
use wingbox::loads;
use wingbox::model::example::rectangular_wing;
use wingbox::model::{Aircraft, G0_MPS2, RHO0_KG_M3};

fn root_extreme_cases(ac: &Aircraft) -> (String, String) {
    let env = envelope::build(ac).unwrap();
    let l = loads::compute(ac, &env.cases);
    let m = &l.envelope.m;
    (env.cases[m.max_case[0]].id.clone(), env.cases[m.min_case[0]].id.clone())
}

#[test]
fn maneuvers_govern_a_heavily_loaded_wing() {
    // W/S = 30 000·9.80665/40 = 7355 Pa, a = 2π·10/(2+√104) = 5.151 /rad, c̄ = 2 m:
    // μ = 2·7355/(1.225·2·5.151·9.80665) = 118.9, Kg = 0.88μ/(5.3+μ) = 0.8425,
    // Δn(VC) = Kg ρ0 Ude VC a/(2 W/S) = 0.8425·1.225·15.24·100·5.151/14 710 = 0.551:
    // the gust reaches 1.55 g, the maneuver n_pos (25.337(b), 66 139 lb) 2.5 g
    let mut ac = rectangular_wing(11);
    ac.mtow_kg = 30_000.0;
    ac.mass_cases[0].mass_kg = 30_000.0;
    let (max, min) = root_extreme_cases(&ac);
    // PHAA and PLAA have the same n: the first one named (PHAA) keeps a tie
    assert_eq!(max, "PHAA-MTOW-0m");
    // The most negative root moment is NHAA's. n_neg = −1 is not reached at VC: the negative
    // stall speed VS,neg = √(2 W/(ρ0 S |cl_min|)) = √(2·30 000·9.80665/(1.225·40·1.12))
    // = 103.545 m/s is above VC = 100 m/s, so H (NHAA) lies at VC on the negative stall curve,
    // n = −(100/103.545)² = −0.9327, the very point of F (NLAA at VC): the two cases are one
    // load, and the first one named (NHAA) keeps the tie, as PHAA does above.
    let vs_neg = (2.0 * ac.mtow_kg * G0_MPS2 / (RHO0_KG_M3 * ac.s_ref_m2 * ac.cl_min.abs())).sqrt();
    assert!((vs_neg - 103.545).abs() < 1e-3, "{vs_neg}");
    let env = envelope::build(&ac).unwrap();
    let case = |id: &str| env.cases.iter().find(|c| c.id == id).unwrap().clone();
    let (h, f) = (case("NHAA-MTOW-0m"), case("NLAA-MTOW-0m"));
    assert_eq!(h.v_eas_mps, 100.0);
    assert!((h.n_limit + (100.0 / vs_neg).powi(2)).abs() < 1e-12, "{}", h.n_limit);
    assert_eq!((h.n_limit, h.v_eas_mps), (f.n_limit, f.v_eas_mps));
    assert_eq!(min, "NHAA-MTOW-0m");
}

#[test]
fn gusts_govern_a_lightly_loaded_wing_and_grow_with_altitude() {
    // W/S = 1500·9.80665/40 = 368 Pa: Δn(VC) ≫ n_pos − 1, and at constant EAS the Pratt Δn
    // grows with altitude (μ grows, Kg → 0.88; docs/far25-and-sizing.md §5), so the highest altitude governs
    let mut ac = rectangular_wing(11);
    ac.mtow_kg = 1_500.0;
    ac.mass_cases[0].mass_kg = 1_500.0;
    ac.altitudes_m = vec![0.0, 3000.0, 6000.0];
    let (max, min) = root_extreme_cases(&ac);
    assert_eq!(max, "GUST+VC-MTOW-6000m");
    assert_eq!(min, "GUST-VC-MTOW-6000m");
}
