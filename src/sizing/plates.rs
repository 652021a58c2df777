//! Flat rectangular plates with simply supported edges: buckling in compression and in shear,
//! their interaction, and bending under a uniform lateral pressure (docs/method.md §7.5).
//! Sources: Timoshenko & Gere, *Theory of Elastic Stability* (2nd ed.) §9.2 and §9.7; Bruhn,
//! *Analysis and Design of Flight Vehicle Structures* C5.2, C5.7 and C5.15 (interaction);
//! Roark's *Formulas for Stress and Strain* (7th ed.) Table 11.4 case 1a.

use std::f64::consts::PI;

/// The factor π²/(12(1 − ν²)) that turns a plate coefficient k into the E-form
/// σ_cr = k π² E/(12(1 − ν²)) (t/b)² (0.9038 for ν = 0.3).
pub fn e_form_factor(nu: f64) -> f64 {
    PI * PI / (12.0 * (1.0 - nu * nu))
}

/// Compression buckling coefficient of a simply supported plate of length `a_m` in the load
/// direction and width `b_m` across it: k = min over the half-wave count m of (m b/a + a/(m b))²
/// (Timoshenko & Gere §9.2; Bruhn C5.2). k → 4 for a long plate, and for a short wide plate
/// (a ≪ b) k = (b/a + a/b)², the wide column.
pub fn compression_coefficient(a_m: f64, b_m: f64) -> f64 {
    let r = a_m / b_m;
    // the minimum lies at m = ⌊r⌋ or ⌈r⌉ (k(m) is convex in m with its minimum at m = r)
    let k = |m: f64| {
        let x = m / r + r / m;
        x * x
    };
    let m0 = r.floor().max(1.0);
    k(m0).min(k(m0 + 1.0))
}

/// Shear buckling coefficient of a simply supported plate with sides `a_m` and `b_m`:
/// k_s = 5.35 + 4 (b_short/b_long)² on the short side (Timoshenko & Gere §9.7, the long-plate
/// fit within 1 % of the exact values; Bruhn C5.7).
pub fn shear_coefficient(a_m: f64, b_m: f64) -> f64 {
    let (short, long) = if a_m < b_m { (a_m, b_m) } else { (b_m, a_m) };
    let r = short / long;
    5.35 + 4.0 * r * r
}

/// The thickness t at which a plate under compression and shear reaches the interaction
/// R_c + R_s² = 1 (Bruhn C5.15, simply supported edges), given the thicknesses at which each
/// load alone buckles it, `t_c_m` and `t_s_m`. Both ratios fall as t⁻³ (σ ∝ 1/t against
/// σ_cr ∝ t²): R_c = (t_c/t)³, R_s = (t_s/t)³, so t⁶ − t_c³ t³ − t_s⁶ = 0 and
/// t³ = (t_c³ + √(t_c⁶ + 4 t_s⁶))/2.
pub fn interaction_thickness_m(t_c_m: f64, t_s_m: f64) -> f64 {
    let (c3, s3) = (t_c_m.powi(3), t_s_m.powi(3));
    (0.5 * (c3 + (c3 * c3 + 4.0 * s3 * s3).sqrt())).cbrt()
}

/// Margin of safety against R_c + R_s² = 1: the load factor λ on both loads with
/// λ R_c + λ² R_s² = 1 is λ = 2/(R_c + √(R_c² + 4 R_s²)), MS = λ − 1 (Bruhn C5.15). None when
/// both ratios are 0.
pub fn interaction_margin(r_c: f64, r_s: f64) -> Option<f64> {
    let d = r_c + (r_c * r_c + 4.0 * r_s * r_s).sqrt();
    (d > 0.0).then(|| 2.0 / d - 1.0)
}

/// Roark Table 11.4 case 1a (all edges simply supported, uniform pressure, ν = 0.3): the
/// largest bending stress σ = β p b²/t² at the centre, b the short side, for the side ratio a/b.
pub const ROARK_11_4_1A: [(f64, f64); 10] = [
    (1.0, 0.2874),
    (1.2, 0.3762),
    (1.4, 0.4530),
    (1.6, 0.5172),
    (1.8, 0.5688),
    (2.0, 0.6102),
    (3.0, 0.7134),
    (4.0, 0.7410),
    (5.0, 0.7476),
    (f64::INFINITY, 0.7500),
];

/// β of σ_max = β p b²/t² for a simply supported plate `a_m` × `b_m` under uniform pressure,
/// b the shorter side (Roark Table 11.4 case 1a; linear between the tabulated a/b, and in b/a
/// from a/b = 5 to the long-plate strip value 0.75 = 6 · 1/8).
pub fn pressure_stress_coefficient(a_m: f64, b_m: f64) -> f64 {
    let r = a_m.max(b_m) / a_m.min(b_m);
    let w = ROARK_11_4_1A.windows(2).find(|w| r <= w[1].0).unwrap_or(&ROARK_11_4_1A[8..]);
    let ((r0, b0), (r1, b1)) = (w[0], w[1]);
    if r1.is_infinite() {
        // in 1/r: 1/5 → 0
        let f = (1.0 / r0 - 1.0 / r) / (1.0 / r0);
        return b0 + f * (b1 - b0);
    }
    b0 + (r - r0) / (r1 - r0) * (b1 - b0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Timoshenko & Gere §9.2: k = 4 at a/b = 1, 2, 3 (m = a/b); at a/b = √2 the m = 1 and
    /// m = 2 curves cross at k = 4.5; a wide column a/b = 1/4 gives (4 + 1/4)² = 18.0625.
    #[test]
    fn compression_coefficients_of_timoshenko() {
        for r in [1.0, 2.0, 3.0] {
            assert!((compression_coefficient(r, 1.0) - 4.0).abs() < 1e-12);
        }
        assert!((compression_coefficient(2f64.sqrt(), 1.0) - 4.5).abs() < 1e-12);
        assert!((compression_coefficient(0.25, 1.0) - 18.0625).abs() < 1e-12);
        assert!((e_form_factor(0.3) - 0.903_809_9).abs() < 1e-7);
    }

    /// Timoshenko & Gere §9.7: k_s = 9.34 for a square plate (5.35 + 4), → 5.35 for a long one.
    #[test]
    fn shear_coefficients() {
        assert!((shear_coefficient(1.0, 1.0) - 9.35).abs() < 1e-12);
        assert!((shear_coefficient(1.0, 1e6) - 5.35).abs() < 1e-9);
        assert_eq!(shear_coefficient(2.0, 1.0), shear_coefficient(1.0, 2.0));
    }

    #[test]
    fn interaction_closed_forms() {
        // pure compression / pure shear give back their own thickness
        assert!((interaction_thickness_m(2e-3, 0.0) - 2e-3).abs() < 1e-15);
        assert!((interaction_thickness_m(0.0, 2e-3) - 2e-3).abs() < 1e-15);
        // at the returned t: R_c + R_s² = 1
        let (tc, ts) = (2e-3, 1.5e-3);
        let t = interaction_thickness_m(tc, ts);
        let (rc, rs) = ((tc / t).powi(3), (ts / t).powi(3));
        assert!((rc + rs * rs - 1.0).abs() < 1e-12);
        assert!(interaction_margin(rc, rs).unwrap().abs() < 1e-12);
        // R_c = 0.5 alone: MS = 1; R_s = 0.5 alone: λ² 0.25 = 1, MS = 1
        assert!((interaction_margin(0.5, 0.0).unwrap() - 1.0).abs() < 1e-12);
        assert!((interaction_margin(0.0, 0.5).unwrap() - 1.0).abs() < 1e-12);
        assert!(interaction_margin(0.0, 0.0).is_none());
    }

    /// Roark Table 11.4 case 1a values, and the long-plate strip σ = 6 (p b²/8)/t² = 0.75 p b²/t².
    #[test]
    fn pressure_coefficients_of_roark() {
        assert!((pressure_stress_coefficient(1.0, 1.0) - 0.2874).abs() < 1e-12);
        assert!((pressure_stress_coefficient(1.0, 2.0) - 0.6102).abs() < 1e-12);
        assert!((pressure_stress_coefficient(1.5, 1.0) - 0.4851).abs() < 1e-12);
        assert!((pressure_stress_coefficient(10.0, 1.0) - (0.7476 + 0.5 * 0.0024)).abs() < 1e-12);
        assert!((pressure_stress_coefficient(1e12, 1.0) - 0.75).abs() < 1e-9);
    }
}
