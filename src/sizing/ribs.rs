//! Ribs (docs/method.md §7.5): the rib web between the covers under the crushing load of the
//! bent covers (Niu, *Airframe Structural Design* §5; docs/far25-and-sizing.md §4.6), the shear
//! of carrying its bay's air and inertia loads to the spars, the fuel head on a tank-end rib
//! (14 CFR 25.963(a)), and optional vertical stiffeners.

use crate::model::{Material, RibStiffeners};
use crate::sizing::component::ComponentResult;
use crate::sizing::criteria::{margin_of_safety, Check, Criterion};
use crate::sizing::gauges::Rounding;
use crate::sizing::plates;

/// Second moment of the two covers about the box mid-plane, I = 2 b t_e (h/2)² \[m⁴\]
/// (thin covers, own-thickness terms neglected; docs/method.md §7.5).
pub fn cover_second_moment_m4(box_width_m: f64, t_e_m: f64, depth_m: f64) -> f64 {
    2.0 * box_width_m * t_e_m * (0.5 * depth_m) * (0.5 * depth_m)
}

/// Crushing load on one rib F = M² s h t_e b / (2 E I²) \[N\]: the radial pressure p = N κ of a
/// cover with end load N = M (h/2) t_e / I and curvature κ = M/(E I), times rib pitch s and box
/// width b (docs/far25-and-sizing.md §4.6).
pub fn crushing_load_n(
    m_nm: f64,
    rib_pitch_m: f64,
    depth_m: f64,
    t_e_m: f64,
    box_width_m: f64,
    e_cover_pa: f64,
) -> f64 {
    if m_nm == 0.0 {
        // no bending, no crushing (and no 0/0 when I² underflows)
        return 0.0;
    }
    let i = cover_second_moment_m4(box_width_m, t_e_m, depth_m);
    m_nm * m_nm * rib_pitch_m * depth_m * t_e_m * box_width_m / (2.0 * e_cover_pa * i * i)
}

/// The rib panel: a web of depth h between the covers and length b between the spars.
#[derive(Debug, Clone, Copy)]
pub struct RibPanel<'a> {
    /// Box depth h \[m\].
    pub depth_m: f64,
    /// Box width b \[m\].
    pub box_width_m: f64,
    /// A user's crushing-buckling coefficient K in σ_cr = K E (t/h)² (None: the plate's own,
    /// [`crushing_buckling_stress_pa`]).
    pub k_rib: Option<f64>,
    /// Vertical stiffeners, if any.
    pub stiffeners: Option<RibStiffeners>,
    /// Rib material.
    pub material: &'a Material,
}

impl<'a> RibPanel<'a> {
    /// The rib of `ac` at a box section: its depth, normal width, coefficient, stiffeners and
    /// material.
    pub fn of(ac: &'a crate::model::Aircraft, sec: &crate::model::BoxSection) -> RibPanel<'a> {
        RibPanel {
            depth_m: sec.depth_m,
            box_width_m: sec.width_m,
            k_rib: ac.buckling.k_rib,
            stiffeners: ac.stiffening.rib_stiffeners,
            material: &ac.materials.rib,
        }
    }
    /// Width w of one web panel across the crushing load: the stiffener pitch, else the box
    /// width \[m\].
    pub fn panel_width_m(&self) -> f64 {
        self.stiffeners.map_or(self.box_width_m, |s| s.pitch_m.min(self.box_width_m))
    }
    /// The constant C of σ_cr = C t² in crushing: K E/h² with a user's K, else
    /// k π² E/(12(1 − ν²))/w² with k of a simply supported panel h long in the load direction and
    /// w wide ([`plates::compression_coefficient`]): for a wide unstiffened rib (h < b)
    /// K = 0.904 (1 + (h/b)²)² in the E (t/h)² form, the wide column of pinned cover edges.
    pub fn crushing_constant_pa_per_m2(&self) -> f64 {
        let (h, e) = (self.depth_m, self.material.e_pa);
        match self.k_rib {
            Some(k) => k * e / (h * h),
            None => {
                let w = self.panel_width_m();
                plates::compression_coefficient(h, w) * plates::e_form_factor(self.material.nu) * e / (w * w)
            }
        }
    }
    /// The constant C of τ_cr = C t² of one web panel h × w in shear:
    /// k_s π² E/(12(1 − ν²))/w_short² ([`plates::shear_coefficient`]).
    pub fn shear_constant_pa_per_m2(&self) -> f64 {
        let (h, w) = (self.depth_m, self.panel_width_m());
        let short = h.min(w);
        plates::shear_coefficient(h, w) * plates::e_form_factor(self.material.nu) * self.material.e_pa / (short * short)
    }
}

/// The design loads of one rib (ultimate) and their cases.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct RibLoads {
    /// Crushing load F \[N\] (from the largest |M|).
    pub crushing_n: f64,
    /// Its case.
    pub crushing_case: usize,
    /// Shear at each spar from the bay's net load, V_r = P_bay/2 \[N\].
    pub shear_n: f64,
    /// Its case.
    pub shear_case: usize,
    /// Fuel head pressure on a tank-end rib \[Pa\] (0: not a tank end).
    pub fuel_pressure_pa: f64,
    /// Its case.
    pub fuel_case: usize,
}

/// Crushing buckling stress σ_cr = C t² \[Pa\] ([`RibPanel::crushing_constant_pa_per_m2`]).
pub fn crushing_buckling_stress_pa(t_m: f64, panel: &RibPanel) -> f64 {
    panel.crushing_constant_pa_per_m2() * t_m * t_m
}

/// Rib needed against crushing buckling, F/(t b) ≤ C t²: t = (F/(b C))^(1/3) \[m\].
pub fn rib_for_buckling_m(f_n: f64, panel: &RibPanel) -> f64 {
    (f_n / (panel.box_width_m * panel.crushing_constant_pa_per_m2())).cbrt()
}

/// Rib needed for compressive strength, F/(t b) ≤ Fcy: t = F/(b Fcy) \[m\].
pub fn rib_for_strength_m(f_n: f64, panel: &RibPanel) -> f64 {
    f_n / (panel.box_width_m * panel.material.fcy_pa)
}

/// Rib needed for shear strength, V_r/(h t) ≤ Fsu: t = V_r/(h Fsu) \[m\].
pub fn rib_for_shear_strength_m(v_n: f64, panel: &RibPanel) -> f64 {
    v_n / (panel.depth_m * panel.material.fsu_pa)
}

/// Rib needed against shear buckling, V_r/(h t) ≤ C_s t²: t = (V_r/(h C_s))^(1/3) \[m\].
pub fn rib_for_shear_buckling_m(v_n: f64, panel: &RibPanel) -> f64 {
    (v_n / (panel.depth_m * panel.shear_constant_pa_per_m2())).cbrt()
}

/// Rib needed against a fuel head `p_pa` on one web panel h × w (simply supported):
/// β p w_s²/t² ≤ Ftu at ultimate, t = w_s √(β p/Ftu) \[m\] (Roark Table 11.4 case 1a).
pub fn rib_for_fuel_pressure_m(p_pa: f64, panel: &RibPanel) -> f64 {
    let (h, w) = (panel.depth_m, panel.panel_width_m());
    h.min(w) * (plates::pressure_stress_coefficient(h, w) * p_pa / panel.material.ftu_pa).sqrt()
}

/// Axial load on one stiffener: the crushing load of its pitch, P = F d/b \[N\].
pub fn stiffener_load_n(f_n: f64, panel: &RibPanel, s: &RibStiffeners) -> f64 {
    f_n * s.pitch_m.min(panel.box_width_m) / panel.box_width_m
}

/// Euler load of one stiffener, a pinned column h long between the covers, P_cr = π² E I/h²
/// \[N\] (Timoshenko & Gere §2.1).
pub fn stiffener_euler_load_n(panel: &RibPanel, s: &RibStiffeners) -> f64 {
    std::f64::consts::PI.powi(2) * panel.material.e_pa * s.inertia_m4 / (panel.depth_m * panel.depth_m)
}

/// Compressive yield load of one stiffener, Fcy A \[N\].
pub fn stiffener_yield_load_n(panel: &RibPanel, s: &RibStiffeners) -> f64 {
    panel.material.fcy_pa * s.area_m2
}

/// Largest bending stress of one web panel under the fuel head `p_pa`, β p b_short²/t² \[Pa\]
/// (Roark Table 11.4 case 1a).
pub fn fuel_pressure_stress_pa(t_m: f64, p_pa: f64, panel: &RibPanel) -> f64 {
    let (h, w) = (panel.depth_m, panel.panel_width_m());
    plates::pressure_stress_coefficient(h, w) * p_pa * (h.min(w) / t_m).powi(2)
}

/// Margin of a rib of thickness `t_m` against `criterion` under `loads`.
pub fn rib_margin(criterion: Criterion, t_m: f64, loads: &RibLoads, panel: &RibPanel) -> Option<f64> {
    let sigma = loads.crushing_n / (t_m * panel.box_width_m);
    let tau = loads.shear_n / (t_m * panel.depth_m);
    match criterion {
        Criterion::RibBuckling => margin_of_safety(crushing_buckling_stress_pa(t_m, panel), sigma),
        Criterion::RibCrushingStrength => margin_of_safety(panel.material.fcy_pa, sigma),
        Criterion::RibShearStrength => margin_of_safety(panel.material.fsu_pa, tau),
        Criterion::RibShearBuckling => margin_of_safety(panel.shear_constant_pa_per_m2() * t_m * t_m, tau),
        Criterion::RibCombinedBuckling => plates::interaction_margin(
            sigma / crushing_buckling_stress_pa(t_m, panel),
            tau / (panel.shear_constant_pa_per_m2() * t_m * t_m),
        ),
        Criterion::RibFuelPressure => {
            margin_of_safety(panel.material.ftu_pa, fuel_pressure_stress_pa(t_m, loads.fuel_pressure_pa, panel))
        }
        Criterion::RibStiffenerColumn => panel.stiffeners.and_then(|s| {
            margin_of_safety(stiffener_euler_load_n(panel, &s), stiffener_load_n(loads.crushing_n, panel, &s))
        }),
        Criterion::RibStiffenerStrength => panel.stiffeners.and_then(|s| {
            margin_of_safety(stiffener_yield_load_n(panel, &s), stiffener_load_n(loads.crushing_n, panel, &s))
        }),
        _ => None,
    }
}

/// The requirements of a rib under `loads`. The stiffener checks ask nothing of the web (their
/// required thickness is 0): they are the stiffener's own margins.
pub fn rib_requirements(loads: &RibLoads, panel: &RibPanel, min_gauge_m: f64) -> Vec<Check> {
    let check = |criterion, required_m, case| Check { criterion, required_m, case: Some(case), margin: None };
    let (f, v) = (loads.crushing_n, loads.shear_n);
    let (t_c, t_s) = (rib_for_buckling_m(f, panel), rib_for_shear_buckling_m(v, panel));
    let shear_case = if v > 0.0 { loads.shear_case } else { loads.crushing_case };
    let mut checks = vec![
        check(Criterion::RibBuckling, t_c, loads.crushing_case),
        check(Criterion::RibCrushingStrength, rib_for_strength_m(f, panel), loads.crushing_case),
        check(Criterion::RibShearStrength, rib_for_shear_strength_m(v, panel), shear_case),
        check(Criterion::RibShearBuckling, t_s, shear_case),
        check(Criterion::RibCombinedBuckling, plates::interaction_thickness_m(t_c, t_s), shear_case),
        check(Criterion::RibFuelPressure, rib_for_fuel_pressure_m(loads.fuel_pressure_pa, panel), loads.fuel_case),
    ];
    if panel.stiffeners.is_some() {
        checks.push(check(Criterion::RibStiffenerColumn, 0.0, loads.crushing_case));
        checks.push(check(Criterion::RibStiffenerStrength, 0.0, loads.crushing_case));
    }
    checks.push(Check { criterion: Criterion::MinimumGauge, required_m: min_gauge_m, case: None, margin: None });
    checks
}

/// Size a rib.
pub fn size_rib(loads: &RibLoads, panel: &RibPanel, min_gauge_m: f64, rounding: &Rounding) -> ComponentResult {
    ComponentResult::from_requirements(rib_requirements(loads, panel, min_gauge_m), rounding, |c, t| {
        rib_margin(c, t, loads, panel)
    })
}

/// Check a given rib thickness.
pub fn check_rib(t_m: f64, loads: &RibLoads, panel: &RibPanel, min_gauge_m: f64) -> Vec<Check> {
    let mut checks = rib_requirements(loads, panel, min_gauge_m);
    for c in checks.iter_mut() {
        c.margin = rib_margin(c.criterion, t_m, loads, panel);
    }
    checks
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference §4.6 example: M = 2.0e6 N m, b = 2.0 m, h = 0.5 m, t_e = 10 mm, E = 72 GPa,
    /// s = 0.6 m → I = 2.5e-3 m⁴, F = 26 667 N, t_rib (buckling, K = 3.62) = 2.34 mm.
    #[test]
    fn reference_rib_example() {
        let i = cover_second_moment_m4(2.0, 0.010, 0.5);
        assert!((i - 2.5e-3).abs() < 1e-15);
        let f = crushing_load_n(2.0e6, 0.6, 0.5, 0.010, 2.0, 72e9);
        assert!((f - 26_666.666_666_666_7).abs() < 1e-6, "{f}");
        let mat = Material::with_defaults("x", 72e9, 0.33, 2800.0, 300e6, 400e6, "test");
        let panel = RibPanel { depth_m: 0.5, box_width_m: 2.0, k_rib: Some(3.62), stiffeners: None, material: &mat };
        let t = rib_for_buckling_m(f, &panel);
        assert!((t * 1e3 - 2.34).abs() < 0.005, "{}", t * 1e3);
        // σ = F/(t b) = 5.70 MPa per the reference
        assert!((f / (t * 2.0) / 1e6 - 5.70).abs() < 0.01);
    }

    /// The rib's own plate: h = 0.5 m between pinned cover edges, b = 2.0 m between the spars:
    /// k = (b/h + h/b)² = 18.0625 in (t/b)², i.e. K = 0.904 (1 + 1/16)² = 1.0204 in E (t/h)²
    /// (ν = 0.3), not the 3.62 of a long clamped plate.
    #[test]
    fn the_rib_buckles_as_a_wide_column() {
        let mat = Material::with_defaults("x", 72e9, 0.3, 2800.0, 300e6, 400e6, "test");
        let panel = RibPanel { depth_m: 0.5, box_width_m: 2.0, k_rib: None, stiffeners: None, material: &mat };
        let k_h = panel.crushing_constant_pa_per_m2() * 0.25 / 72e9;
        let want = plates::e_form_factor(0.3) * (1.0f64 + 0.0625).powi(2);
        assert!((k_h - want).abs() < 1e-12 && (k_h - 1.0204).abs() < 1e-4, "{k_h}");
    }
}
