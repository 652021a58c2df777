//! Airplanes and reference tables of `docs/far25-and-sizing.md` used by several physics
//! tests.

use wingbox::envelope::us_units::{mps_from_kt, FOOT_M};
use wingbox::model::{example::rectangular_wing, Aircraft, MassCase};

/// Reference §6b: Uref [ft/s EAS] of 25.341(a)(5)(i) (Amdt 25-141, the current rule) by
/// altitude [ft].
pub const UREF_6B_FPS: [(f64, f64); 8] = [
    (0.0, 56.0),
    (10_000.0, 48.0),
    (15_000.0, 44.0),
    (20_000.0, 41.4289),
    (30_000.0, 36.2867),
    (37_000.0, 32.6871),
    (41_000.0, 30.6302),
    (60_000.0, 20.86),
];

/// Reference §6c/§6d transport: MTOW 73 500 kg, S = 122.6 m², c̄ = 4.19 m, a = 5.0 /rad,
/// CN,max = 1.5, VC = 350 KEAS, VD = 430 KEAS, no VA, no VB; sea level and 20 000 ft.
pub fn transport_6d() -> Aircraft {
    let mut ac = rectangular_wing(3);
    ac.mtow_kg = 73_500.0;
    ac.mass_cases = vec![MassCase { name: "MTOW".into(), mass_kg: 73_500.0, fuel_fill: vec![] }];
    ac.s_ref_m2 = 122.6;
    ac.mac_m = 4.19;
    ac.cl_alpha_per_rad = 5.0;
    ac.cl_max = 1.5;
    ac.cl_min = -1.2;
    ac.speeds.vc_mps = Some(mps_from_kt(350.0));
    ac.speeds.vd_mps = Some(mps_from_kt(430.0));
    ac.altitudes_m = vec![0.0, 20_000.0 * FOOT_M];
    ac
}
