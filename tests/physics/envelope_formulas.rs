//! Envelope formulas one by one, against published or reference values
//! (`docs/far25-and-sizing.md` §6a, §6b, §7 WE-1, §1.15, §1.16).

use crate::common::close;
use crate::common::fixtures::UREF_6B_FPS;
use wingbox::envelope::gust::{self, GustSpeed};
use wingbox::envelope::load_factors::{maneuver_formula_n, n_neg_at_vd, n_neg_minimum, n_pos_minimum};
use wingbox::envelope::speeds;
use wingbox::envelope::us_units::{mps_from_kt, POUND_FORCE_N, PSF_PA};
use wingbox::model::Regulation;

// ---------------------------------------------------------------- 25.337(b), 23.337

#[test]
fn n_pos_25_337b_ends_of_the_formula() {
    // n = 2.5 at W = 50 000 lb; n = 3.8 at W = 4 117.6 lb (docs/far25-and-sizing.md §0 item 4).
    assert!(close(maneuver_formula_n(50_000.0), 2.5, 1e-12));
    assert!(close(maneuver_formula_n(24_000.0 / 1.7 - 10_000.0), 3.8, 1e-12));
    assert!(close(maneuver_formula_n(4_117.6), 3.8, 1e-4));
    let w = |lb: f64| lb * POUND_FORCE_N;
    assert!(close(n_pos_minimum(Regulation::Part25, w(50_000.0)), 2.5, 1e-12));
    assert!(close(n_pos_minimum(Regulation::Part25, w(100_000.0)), 2.5, 1e-12));
    assert!(close(n_pos_minimum(Regulation::Part25, w(3_000.0)), 3.8, 1e-12));
}

#[test]
fn n_pos_regression_values_6a() {
    // Reference §6a: W = 2 450 → raw 4.0277 (P23/P25 → 3.8); 12 500 → 3.1667;
    // 19 000 → 2.9276; 50 000 → 2.5000; 162 040 → raw 2.2395 (P25 → 2.5, P23 2.2395).
    let raw = [(2_450.0, 4.0277), (12_500.0, 3.1667), (19_000.0, 2.9276), (50_000.0, 2.5000), (162_040.0, 2.2395)];
    for (lb, n) in raw {
        assert!(close(maneuver_formula_n(lb), n, 5e-5), "{lb} lb");
    }
    let w = |lb: f64| lb * POUND_FORCE_N;
    assert!(close(n_pos_minimum(Regulation::Part25, w(2_450.0)), 3.8, 1e-12));
    assert!(close(n_pos_minimum(Regulation::Part23Normal, w(2_450.0)), 3.8, 1e-12));
    assert!(close(n_pos_minimum(Regulation::Part25, w(12_500.0)), 3.1667, 5e-5));
    assert!(close(n_pos_minimum(Regulation::Part25, w(162_040.0)), 2.5, 1e-12));
    assert!(close(n_pos_minimum(Regulation::Part23Normal, w(162_040.0)), 2.2395, 5e-5));
    // 23.337(a)(2),(3): utility 4.4, acrobatic 6.0 whatever the weight.
    assert_eq!(n_pos_minimum(Regulation::Part23Utility, w(2_450.0)), 4.4);
    assert_eq!(n_pos_minimum(Regulation::Part23Acrobatic, w(2_450.0)), 6.0);
}

#[test]
fn n_neg_per_regulation() {
    // 25.337(c): -1.0 to VC, 0 at VD. 23.337(b): -0.4 n_pos normal/utility, -0.5 n_pos
    // acrobatic. 23.333(b): 0 at VD normal, -1.0 at VD utility/acrobatic.
    assert_eq!(n_neg_minimum(Regulation::Part25, 2.5), -1.0);
    assert!(close(n_neg_minimum(Regulation::Part23Normal, 3.8), -1.52, 1e-12));
    assert!(close(n_neg_minimum(Regulation::Part23Utility, 4.4), -1.76, 1e-12));
    assert!(close(n_neg_minimum(Regulation::Part23Acrobatic, 6.0), -3.0, 1e-12));
    assert_eq!(n_neg_at_vd(Regulation::Part25), 0.0);
    assert_eq!(n_neg_at_vd(Regulation::Part23Normal), 0.0);
    assert_eq!(n_neg_at_vd(Regulation::Part23Utility), -1.0);
    assert_eq!(n_neg_at_vd(Regulation::Part23Acrobatic), -1.0);
}

// ---------------------------------------------------------------- gust velocities

#[test]
fn ude_table_and_interpolation() {
    // 66/50/25 ft/s to 20 000 ft; linear to 38/25/12.5 ft/s at 50 000 ft (docs/far25-and-sizing.md §1.15).
    for h_ft in [0.0, 10_000.0, 20_000.0] {
        let h = h_ft * 0.3048;
        assert!(close(gust::ude_fps(GustSpeed::Vb, h), 66.0, 1e-9));
        assert!(close(gust::ude_fps(GustSpeed::Vc, h), 50.0, 1e-9));
        assert!(close(gust::ude_fps(GustSpeed::Vd, h), 25.0, 1e-9));
    }
    // 35 000 ft is half way: 52 / 37.5 / 18.75 ft/s.
    let h = 35_000.0 * 0.3048;
    assert!(close(gust::ude_fps(GustSpeed::Vb, h), 52.0, 1e-9));
    assert!(close(gust::ude_fps(GustSpeed::Vc, h), 37.5, 1e-9));
    assert!(close(gust::ude_fps(GustSpeed::Vd, h), 18.75, 1e-9));
    // 30 000 ft is one third: VC 50 - 25/3 = 41.667 ft/s.
    assert!(close(gust::ude_fps(GustSpeed::Vc, 30_000.0 * 0.3048), 50.0 - 25.0 / 3.0, 1e-9));
    // 50 000 ft and above: the 50 000 ft values.
    for h_ft in [50_000.0, 60_000.0] {
        let h = h_ft * 0.3048;
        assert!(close(gust::ude_fps(GustSpeed::Vb, h), 38.0, 1e-9));
        assert!(close(gust::ude_fps(GustSpeed::Vc, h), 25.0, 1e-9));
        assert!(close(gust::ude_fps(GustSpeed::Vd, h), 12.5, 1e-9));
    }
    assert!(close(gust::ude_eas_mps(GustSpeed::Vc, 0.0), 15.24, 1e-12));
}

#[test]
fn uref_regression_values_6b() {
    // Reference §6b (current rule, ft/s EAS).
    let table = UREF_6B_FPS;
    for (h_ft, u) in table {
        assert!(close(gust::uref_fps(h_ft * 0.3048), u, 5e-5), "{h_ft} ft");
    }
}

// ---------------------------------------------------------------- Pratt

#[test]
fn pratt_megson_we1_slope() {
    // Megson §13.4.3 (docs/far25-and-sizing.md §7 WE-1): w = 2 400 N/m², a = 5.0 /rad, F = Kg = 0.715,
    // U = 15.25 m/s EAS: n = 1 + 0.0139 V_C. Megson takes ρ0 = 1.223 kg/m³ (slope 0.0138909);
    // wingbox uses ρ0 = 1.225 (docs/design.md §3): slope 0.0139136, the same to the printed digits.
    let slope = gust::delta_n(0.715, 15.25, 1.0, 5.0, 2_400.0);
    assert!(close(slope, 0.0139, 5e-5), "{slope}");
    assert!(close(slope * 1.223 / 1.225, 0.0138909, 5e-8));
    // Linear in V: Δn(100 m/s) = 100 × slope.
    assert!(close(gust::delta_n(0.715, 15.25, 100.0, 5.0, 2_400.0), 100.0 * slope, 1e-12));
}

/// §6d airplane: MTOW 73 500 kg, S = 122.6 m², c̄ = 4.19 m, a = 5.0 /rad.
fn w_6d() -> f64 {
    73_500.0 * wingbox::model::G0_MPS2 / 122.6
}

#[test]
fn pratt_kg_and_dn_6d() {
    let w = w_6d();
    assert!(close(w, 5_879.19, 5e-3));
    assert!(close(w / PSF_PA, 122.789, 5e-4));
    let rho0 = wingbox::atmosphere::IsaState::at(0.0).unwrap().density_kg_m3;
    let mu = gust::mass_ratio(w, rho0, 4.19, 5.0);
    let kg = gust::alleviation_factor(mu);
    assert!(close(mu, 46.7203, 5e-4), "{mu}");
    assert!(close(kg, 0.790343, 5e-6), "{kg}");
    let dn = |ude_fps: f64, v_kt: f64| gust::delta_n(kg, ude_fps * 0.3048, mps_from_kt(v_kt), 5.0, w);
    assert!(close(dn(50.0, 350.0), 1.1297, 5e-5));
    assert!(close(dn(66.0, 250.0), 1.0652, 5e-5));
    assert!(close(dn(25.0, 430.0), 0.6940, 5e-5));
    // The regulatory 498 form gives 1.1309 (docs/far25-and-sizing.md §1.15: 498 rounds 498.53).
    let dn_498 = kg * 50.0 * 350.0 * 5.0 / (498.0 * w / PSF_PA);
    assert!(close(dn_498, 1.1309, 5e-5));
    // At 20 000 ft: μ = 87.687, Kg = 0.829792, Δn(50, 350) = 1.1862.
    let rho20 = wingbox::atmosphere::IsaState::at(6_096.0).unwrap().density_kg_m3;
    let mu20 = gust::mass_ratio(w, rho20, 4.19, 5.0);
    let kg20 = gust::alleviation_factor(mu20);
    assert!(close(mu20, 87.687, 5e-3), "{mu20}");
    // The printed Kg = 0.829792 is 5e-5 below 0.88 μ/(5.3 + μ) of the printed μ = 87.687
    // (0.829841), which the printed Δn = 1.1862 follows.
    assert!(close(kg20, 0.88 * 87.687 / (5.3 + 87.687), 5e-6), "{kg20}");
    assert!(close(kg20, 0.829792, 1e-4), "{kg20}");
    assert!(close(gust::delta_n(kg20, 15.24, mps_from_kt(350.0), 5.0, w), 1.1862, 5e-5));
}

#[test]
fn kg_limits() {
    // Kg → 0.88 as μ → ∞, Kg = 0.44 at μ = 5.3.
    assert!(close(gust::alleviation_factor(5.3), 0.44, 1e-15));
    assert!(close(gust::alleviation_factor(1e12), 0.88, 1e-9));
}

// ---------------------------------------------------------------- speeds

#[test]
fn stall_speed_and_va_6d() {
    // VS1 = sqrt(2W/(ρ0 S CNmax)) = 79.994 m/s = 155.497 KEAS; VA ≥ VS1 √2.5 = 245.862 KEAS.
    let vs1 = speeds::stall_speed_eas_mps(73_500.0 * wingbox::model::G0_MPS2, 122.6, 1.5);
    assert!(close(vs1, 79.994, 5e-4));
    assert!(close(vs1, mps_from_kt(155.497), mps_from_kt(5e-4)));
    assert!(close(speeds::stall_corner_eas_mps(vs1, 2.5), mps_from_kt(245.862), mps_from_kt(5e-4)));
}

#[test]
fn vc_margin_over_vb_unit_trap() {
    // 25.335(a)(2): 1.32 Uref with Uref = 56 ft/s is 73.9 ft/s = 43.796 kt, not 73.9 kt.
    let margin = speeds::vc_margin_over_vb_eas_mps(gust::uref_eas_mps(0.0));
    assert!(close(margin / wingbox::envelope::us_units::KNOT_MPS, 43.796, 5e-4));
    assert!(close(margin / 0.3048, 73.92, 5e-3));
}

#[test]
fn part23_vc_and_vd_factors() {
    // 23.335(a)(1): 33 √(W/S) normal/utility, 36 acrobatic; linear to 28.6 at 100 psf.
    assert_eq!(speeds::part23_vc_factor(Regulation::Part23Normal, 14.0), Some(33.0));
    assert_eq!(speeds::part23_vc_factor(Regulation::Part23Acrobatic, 20.0), Some(36.0));
    assert!(close(speeds::part23_vc_factor(Regulation::Part23Normal, 60.0).unwrap(), 30.8, 1e-12));
    assert!(close(speeds::part23_vc_factor(Regulation::Part23Normal, 100.0).unwrap(), 28.6, 1e-12));
    assert_eq!(speeds::part23_vc_factor(Regulation::Part25, 60.0), None);
    // 23.335(b)(2): 1.40 normal, 1.50 utility, 1.55 acrobatic; linear to 1.35 at 100 psf.
    assert_eq!(speeds::part23_vd_factor(Regulation::Part23Normal, 14.0), Some(1.40));
    assert_eq!(speeds::part23_vd_factor(Regulation::Part23Utility, 14.0), Some(1.50));
    assert_eq!(speeds::part23_vd_factor(Regulation::Part23Acrobatic, 14.0), Some(1.55));
    assert!(close(speeds::part23_vd_factor(Regulation::Part23Utility, 60.0).unwrap(), 1.425, 1e-12));
    // §6e: W/S = 14.0805 psf → VC,min = 33 √14.0805 = 123.829 KEAS.
    let vc = speeds::part23_vc_minimum_eas_mps(Regulation::Part23Normal, 14.0805 * PSF_PA).unwrap();
    assert!(close(vc, mps_from_kt(123.829), mps_from_kt(5e-4)));
}

#[test]
fn vb_minimum_is_vs1_sqrt_one_plus_dn() {
    // 25.335(d)(1) in consistent units: VB = VS1 sqrt(1 + Δn(Uref, VC)).
    assert!(close(speeds::vb_minimum_eas_mps(80.0, 1.25), 80.0 * 2.25f64.sqrt(), 1e-12));
}
