//! Issue 17 item 1: the Mach number of every case and the lift slope a(M) of the gust
//! formulas (docs/method.md §3.13), the Mach checks of the design speeds, and the VB gust of
//! item 2, on Baruna-1.

use crate::common::{baruna, rel};
use wingbox::envelope::compressibility::{half_chord_sweep_tan, mach_and_lift_slope, LiftSlope};
use wingbox::envelope::{build, gust, EnvelopeError};
use wingbox::model::{Compressibility, G0_MPS2};

#[test]
fn pratt_gust_at_vd_takes_the_lift_slope_of_its_mach_number() {
    let ac = baruna();
    let env = build(&ac).unwrap();
    let d = &env.diagrams[0]; // MTOW at 0 m
                              // Baruna-1: A = 40.02²/200 = 8.008 002; half-chord line from (0 + 6.35/2) at the root to
                              // (1.3532 + 3.166/2) at 20.01 m: tan Λc/2 = −0.011 934 (hand values from the Stations sheet)
    assert!((half_chord_sweep_tan(&ac.stations) - (-0.011_934_033)).abs() < 1e-8);
    // VD = 236 m/s EAS at sea level: M = 236/340.294 = 0.693 518 (ISA a0 = √(1.4·287.053·288.15));
    // DATCOM ratio 2πA/(2 + √(A²(β² + tan²Λ) + 4)) over its M = 0 value = 1.264 920, so
    // a = 4.907 × 1.264 920 = 6.206 963 /rad (hand, with the inputs above)
    let (mach, a) = mach_and_lift_slope(&ac, d.vd_eas_mps, 0.0);
    assert!((mach.unwrap() - 0.693_518).abs() < 1e-6, "{mach:?}");
    assert!((a.unwrap() - 6.206_963).abs() < 1e-5, "{a:?}");
    // and the Pratt increment at VD is Kg ρ0 Ude V a/(2 W/S) with μ (hence Kg) of that a
    let w_s = d.wing_loading_pa;
    let mu = 2.0 * w_s / (1.225 * ac.mac_m * a.unwrap() * G0_MPS2);
    let kg = 0.88 * mu / (5.3 + mu);
    let dn = kg * 1.225 * d.ude_vd_eas_mps * 236.0 * a.unwrap() / (2.0 * w_s);
    // (1e-8: the ISA sea-level density p0/(R T0) against the 1.225 written here)
    assert!(rel(d.dn_vd, dn) < 1e-8, "{} vs {dn}", d.dn_vd);
    // 26 % above the incompressible slope's increment (Kg moves too)
    let mut off = ac.clone();
    off.compressibility = Compressibility::None;
    let d0 = build(&off).unwrap().diagrams[0].clone();
    assert!(rel(d0.dn_vd, gust::delta_n(d0.kg, d0.ude_vd_eas_mps, 236.0, 4.907, w_s)) < 1e-12);
    assert!(d.dn_vd / d0.dn_vd > 1.15 && d.dn_vd / d0.dn_vd < 1.3, "{} / {}", d.dn_vd, d0.dn_vd);
    // the tuned gust's plunge uses the same a(M): its sharp-edged increment ρ0 Uds V a/(2 W/S)
    let t = d.tuned_vd.as_ref().unwrap();
    assert!(rel(t.dn_sharp, 1.225 * t.uds_eas_mps * t.v_eas_mps * a.unwrap() / (2.0 * w_s)) < 1e-9);
}

#[test]
fn a_design_speed_at_mach_one_is_an_error_and_above_0_85_a_warning() {
    // Baruna-1 without its (assumed) MD: VD = 236 m/s EAS at 6 000 m is Mach 1.016
    let mut ac = baruna();
    (ac.speeds.mc, ac.speeds.md) = (None, None);
    match build(&ac) {
        Err(EnvelopeError::Supersonic { speed, altitude_m, mach, limit, .. }) => {
            assert_eq!((speed, altitude_m, limit), ("VD", 6000.0, "md"));
            // ISA 6 000 m: σ = 0.538 53, a = 316.428 m/s: 236/√σ/a = 1.016 32
            assert!((mach - 1.016_32).abs() < 1e-5, "{mach}");
        }
        other => panic!("expected the Mach 1 error, got {other:?}"),
    }
    // with a constant slope it is only a warning
    ac.compressibility = Compressibility::None;
    let env = build(&ac).unwrap();
    assert!(
        env.warnings
            .iter()
            .any(|w| w.contains("VD = 236.00 m/s EAS at 6000 m is Mach 1.016") && w.contains("no mc/md is given")),
        "{:?}",
        env.warnings
    );
    // at 4 000 m it is Mach 0.888: transonic, a warning, and the slope still computed
    let mut ac = baruna();
    (ac.speeds.mc, ac.speeds.md) = (None, None);
    ac.altitudes_m = vec![4000.0];
    let env = build(&ac).unwrap();
    assert!(env.warnings.iter().any(|w| w.contains("VD = 236.00 m/s EAS at 4000 m is Mach 0.8")), "{:?}", env.warnings);
}

#[test]
fn the_assumed_md_limits_baruna_vd_at_6000_m() {
    // MD = 0.73 at 6 000 m: VD = 0.73 × 316.428 × √0.538 53 = 169.51 m/s EAS (ISA by hand:
    // T = 249.15 K, a = √(1.4·287.053·T), σ = (T/288.15)^4.25588), so M(VD) = 0.73 exactly
    // and a(0.73) from the DATCOM ratio
    let ac = baruna();
    let env = build(&ac).unwrap();
    let d = env.diagrams.iter().find(|d| d.altitude_m == 6000.0).unwrap();
    assert!(d.vd_mach_limited && !d.vc_mach_limited);
    let (mach, a) = mach_and_lift_slope(&ac, d.vd_eas_mps, 6000.0);
    assert!((mach.unwrap() - 0.73).abs() < 1e-12);
    assert!(rel(a.unwrap(), LiftSlope::of(&ac).at_mach(0.73).unwrap()) < 1e-15);
    assert!((d.vd_eas_mps - 169.513).abs() < 1e-3, "{}", d.vd_eas_mps);
}
