//! Spar webs beyond shear buckling (docs/method.md §7.4): Kuhn's incomplete diagonal tension for
//! webs that may buckle (NACA TN 2661; Bruhn, *Analysis and Design of Flight Vehicle
//! Structures*, ch. C11), and the shear–bending interaction of webs that may not (NACA TN 3781).

use crate::sizing::plates;
use crate::sizing::webs::{shear_buckling_stress_pa, WebPanel};

/// Kuhn's diagonal-tension factor k = tanh(0.5 log10(τ/τ_cr)) for τ > τ_cr, else 0 (NACA TN
/// 2661 eq. 30a; Bruhn eq. C11.3): 0 for a shear-resistant web, → 1 for pure diagonal tension.
pub fn diagonal_tension_factor(tau_pa: f64, tau_cr_pa: f64) -> f64 {
    if tau_pa > tau_cr_pa && tau_cr_pa > 0.0 {
        (0.5 * (tau_pa / tau_cr_pa).log10()).tanh()
    } else if tau_pa > 0.0 && tau_cr_pa <= 0.0 {
        1.0
    } else {
        0.0
    }
}

/// Angle α of the diagonal tension folds to the spar axis: 45°, the value of a web between
/// stiff caps and uprights (Kuhn's tan²α = (ε − ε_F)/(ε − ε_U) is near 1 when the cap and
/// upright strains are small; Bruhn C11.6). With α = 45°, sin 2α = 1 and cot α = 1.
pub const FOLD_ANGLE_RAD: f64 = std::f64::consts::FRAC_PI_4;

/// Allowable ultimate shear stress of a web in incomplete diagonal tension at factor k: the
/// shear part (1 − k) τ against Fsu and the diagonal tension 2 k τ/sin 2α against Ftu, added
/// linearly, τ_all = 1/((1 − k)/Fsu + 2k/(Ftu sin 2α)) — Fsu at k = 0, Ftu sin 2α/2 in pure
/// diagonal tension (Kuhn's stress components, NACA TN 2661 eqs. 1 and 26; the linear
/// interaction is wingbox's, a lower bound of Bruhn's allowable curves, Fig. C11.19).
pub fn allowable_shear_pa(k: f64, fsu_pa: f64, ftu_pa: f64) -> f64 {
    let sin2a = (2.0 * FOLD_ANGLE_RAD).sin();
    1.0 / ((1.0 - k) / fsu_pa + 2.0 * k / (ftu_pa * sin2a))
}

/// The diagonal-tension state of a web of thickness `t_m` under |q|: τ, τ_cr, k and τ_all.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiagonalTension {
    /// Applied shear stress q/t \[Pa\].
    pub tau_pa: f64,
    /// Buckling stress of the web panel \[Pa\].
    pub tau_cr_pa: f64,
    /// Diagonal-tension factor k [-].
    pub k: f64,
    /// Allowable shear stress at k \[Pa\].
    pub tau_allowable_pa: f64,
}

impl DiagonalTension {
    /// The state of a web `t_m` thick under |q| `q_npm` in `panel`.
    pub fn of(t_m: f64, q_npm: f64, panel: &WebPanel) -> DiagonalTension {
        let tau_pa = q_npm.abs() / t_m;
        let tau_cr_pa = shear_buckling_stress_pa(t_m, panel);
        let k = diagonal_tension_factor(tau_pa, tau_cr_pa);
        let m = panel.material;
        DiagonalTension { tau_pa, tau_cr_pa, k, tau_allowable_pa: allowable_shear_pa(k, m.fsu_pa, m.ftu_pa) }
    }
    /// MS of the web: τ_all/τ − 1 (None when unloaded).
    pub fn margin(&self) -> Option<f64> {
        crate::sizing::criteria::margin_of_safety(self.tau_allowable_pa, self.tau_pa)
    }
    /// Compressive stress of one upright of area `a_u` at pitch `d` on a web `t_m` thick,
    /// σ_u = k τ tan α/(A_u/(d t) + 0.5 (1 − k)) (Bruhn eq. C11.13, NACA TN 2661 eq. 27) \[Pa\].
    pub fn upright_stress_pa(&self, a_u_m2: f64, d_m: f64, t_m: f64) -> f64 {
        self.k * self.tau_pa * FOLD_ANGLE_RAD.tan() / (a_u_m2 / (d_m * t_m) + 0.5 * (1.0 - self.k))
    }
    /// Axial compression each cap takes from the diagonal tension, P_F = k q h cot α/2 (Bruhn
    /// eq. C11.9, for the shear force q h of a web h deep) \[N\].
    pub fn cap_load_n(&self, q_npm: f64, h_m: f64) -> f64 {
        self.k * q_npm.abs() * h_m / FOLD_ANGLE_RAD.tan() / 2.0
    }
}

/// The thinnest web that carries |q| in incomplete diagonal tension, τ ≤ τ_all(k(t)) \[m\].
/// The margin grows with t (τ falls, τ_cr rises, k falls, τ_all rises toward Fsu ≥ Ftu/2), so
/// bisection between q/Fsu (k = 0) and 2q/(Ftu sin 2α) (k = 1) finds it to 1e-12 relative.
pub fn web_for_tension_field_m(q_npm: f64, panel: &WebPanel) -> f64 {
    let q = q_npm.abs();
    if q == 0.0 {
        return 0.0;
    }
    let m = panel.material;
    let ok = |t: f64| DiagonalTension::of(t, q, panel).margin().is_none_or(|ms| ms >= 0.0);
    let mut lo = q / m.fsu_pa.max(m.ftu_pa);
    let mut hi = 2.0 * q / (m.ftu_pa * (2.0 * FOLD_ANGLE_RAD).sin()).min(m.fsu_pa);
    if ok(lo) {
        return lo;
    }
    while hi - lo > 1e-12 * hi {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// Buckling coefficient of a long simply supported plate under in-plane bending, k_b = 23.9
/// (Timoshenko & Gere §9.4; NACA TN 3781 Fig. 20), in σ_cr,b = k_b π² E/(12(1 − ν²)) (t/h)².
pub const BENDING_BUCKLING_COEFFICIENT: f64 = 23.9;

/// In-plane bending buckling stress of a web h deep \[Pa\].
pub fn bending_buckling_stress_pa(t_m: f64, panel: &WebPanel) -> f64 {
    let r = t_m / panel.depth_m;
    BENDING_BUCKLING_COEFFICIENT * plates::e_form_factor(panel.material.nu) * panel.material.e_pa * r * r
}

/// R_b² + R_s² of a web `t_m` thick under |q| and the bending stress `sigma_b_pa` at its edges
/// (NACA TN 3781, simply supported long plates under shear and bending).
pub fn bending_shear_ratio(t_m: f64, q_npm: f64, sigma_b_pa: f64, panel: &WebPanel) -> f64 {
    let r_b = sigma_b_pa.abs() / bending_buckling_stress_pa(t_m, panel);
    let r_s = q_npm.abs() / t_m / shear_buckling_stress_pa(t_m, panel);
    r_b * r_b + r_s * r_s
}

/// MS against R_b² + R_s² = 1: the load factor λ on both stresses with λ² (R_b² + R_s²) = 1,
/// MS = λ − 1 = 1/√(R_b² + R_s²) − 1 (None when unloaded).
pub fn bending_shear_margin(t_m: f64, q_npm: f64, sigma_b_pa: f64, panel: &WebPanel) -> Option<f64> {
    let s = bending_shear_ratio(t_m, q_npm, sigma_b_pa, panel);
    (s > 0.0).then(|| 1.0 / s.sqrt() - 1.0)
}

/// The thinnest web with R_b² + R_s² ≤ 1 \[m\]. With R_b = σ_b/(C_b t²) and R_s = q/(C_s t³)
/// (σ_cr,b = C_b t², τ_cr = C_s t²), u = t² solves the depressed cubic u³ − A u − B = 0 with
/// A = (σ_b/C_b)², B = (q/C_s)², whose one positive root is Cardano's when
/// (B/2)² ≥ (A/3)³ (as u = w + A/(3w), w = ∛(B/2 + √D)), else the trigonometric one, 2 √(A/3) cos(⅓ arccos((3B/(2A)) √(3/A))).
pub fn web_for_bending_shear_m(q_npm: f64, sigma_b_pa: f64, panel: &WebPanel) -> f64 {
    let c_b = bending_buckling_stress_pa(1.0, panel);
    let c_s = shear_buckling_stress_pa(1.0, panel);
    let a = (sigma_b_pa / c_b).powi(2);
    let b = (q_npm / c_s).powi(2);
    positive_cubic_root(a, b).sqrt()
}

/// The positive root of u³ − a u − b = 0 (a, b ≥ 0; 0 when both are 0), by the closed form
/// polished by Newton.
pub fn positive_cubic_root(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        return a.sqrt();
    }
    let d = 0.25 * b * b - (a / 3.0).powi(3);
    let mut u = if d >= 0.0 {
        // Cardano, the second cube root by Vieta (w w' = a/3): no cancelling difference
        let w = (0.5 * b + d.sqrt()).cbrt();
        w + a / (3.0 * w)
    } else {
        2.0 * (a / 3.0).sqrt() * ((1.5 * b / a * (3.0 / a).sqrt()).acos() / 3.0).cos()
    };
    // two Newton steps polish the last digits
    for _ in 0..2 {
        let f = u * u * u - a * u - b;
        let df = 3.0 * u * u - a;
        if df > 0.0 {
            u -= f / df;
        }
    }
    u
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Kuhn's k at τ/τ_cr = 10, 100: tanh(0.5), tanh(1) (NACA TN 2661 eq. 30a).
    #[test]
    fn kuhn_factor() {
        assert_eq!(diagonal_tension_factor(1.0, 2.0), 0.0);
        assert!((diagonal_tension_factor(10.0, 1.0) - 0.5f64.tanh()).abs() < 1e-15);
        assert!((diagonal_tension_factor(100.0, 1.0) - 1f64.tanh()).abs() < 1e-15);
    }

    /// Both branches of the cubic satisfy it: u³ − a u − b = 0.
    #[test]
    fn cubic_roots() {
        for (a, b) in [(3.0, 1.0), (1.0, 5.0), (0.0, 8.0), (4.0, 0.0), (1e-6, 1e-3)] {
            let u = positive_cubic_root(a, b);
            assert!((u * u * u - a * u - b).abs() < 1e-12 * (1.0 + b + a * u), "a {a} b {b}: {u}");
        }
    }

    /// τ_all: Fsu at k = 0, Ftu/2 at k = 1 (α = 45°).
    #[test]
    fn allowable_ends() {
        assert!((allowable_shear_pa(0.0, 270e6, 440e6) - 270e6).abs() < 1e-6);
        assert!((allowable_shear_pa(1.0, 270e6, 440e6) - 220e6).abs() < 1e-6);
    }
}
