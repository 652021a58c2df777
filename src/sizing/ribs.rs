//! Ribs: the crushing load from the curvature of the bent covers (Niu, *Airframe Structural
//! Design* §5; docs/far25-and-sizing.md §4.6) and the rib web for buckling and compressive strength.

use crate::model::Material;
use crate::sizing::component::ComponentResult;
use crate::sizing::criteria::{margin_of_safety, Check, Criterion};
use crate::sizing::gauges::Rounding;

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

/// The rib panel: a web of depth h and length b loaded by F along its cover edges.
#[derive(Debug, Clone, Copy)]
pub struct RibPanel<'a> {
    /// Box depth h \[m\].
    pub depth_m: f64,
    /// Box width b \[m\].
    pub box_width_m: f64,
    /// Buckling coefficient K (E-form).
    pub k_rib: f64,
    /// Rib material.
    pub material: &'a Material,
}

/// Rib buckling stress σ_cr = K E (t/h)² \[Pa\].
pub fn rib_buckling_stress_pa(t_m: f64, panel: &RibPanel) -> f64 {
    let r = t_m / panel.depth_m;
    panel.k_rib * panel.material.e_pa * r * r
}

/// Rib needed against buckling, F/(t b) ≤ K E (t/h)²: t = (F h²/(K E b))^(1/3) \[m\].
pub fn rib_for_buckling_m(f_n: f64, panel: &RibPanel) -> f64 {
    (f_n * panel.depth_m * panel.depth_m / (panel.k_rib * panel.material.e_pa * panel.box_width_m)).cbrt()
}

/// Rib needed for compressive strength, F/(t b) ≤ Fcy: t = F/(b Fcy) \[m\].
pub fn rib_for_strength_m(f_n: f64, panel: &RibPanel) -> f64 {
    f_n / (panel.box_width_m * panel.material.fcy_pa)
}

/// Margin of a rib of thickness `t_m` under the crushing load `f_n`.
pub fn rib_margin(criterion: Criterion, t_m: f64, f_n: f64, panel: &RibPanel) -> Option<f64> {
    let sigma = f_n / (t_m * panel.box_width_m);
    match criterion {
        Criterion::RibBuckling => margin_of_safety(rib_buckling_stress_pa(t_m, panel), sigma),
        Criterion::RibCrushingStrength => margin_of_safety(panel.material.fcy_pa, sigma),
        _ => None,
    }
}

/// The requirements of a rib under `f_n` from case `case`.
pub fn rib_requirements(f_n: f64, case: usize, panel: &RibPanel, min_gauge_m: f64) -> Vec<Check> {
    let check = |criterion, required_m, case| Check { criterion, required_m, case, margin: None };
    vec![
        check(Criterion::RibBuckling, rib_for_buckling_m(f_n, panel), Some(case)),
        check(Criterion::RibCrushingStrength, rib_for_strength_m(f_n, panel), Some(case)),
        check(Criterion::MinimumGauge, min_gauge_m, None),
    ]
}

/// Size a rib.
pub fn size_rib(f_n: f64, case: usize, panel: &RibPanel, min_gauge_m: f64, rounding: &Rounding) -> ComponentResult {
    ComponentResult::from_requirements(rib_requirements(f_n, case, panel, min_gauge_m), rounding, |c, t| {
        rib_margin(c, t, f_n, panel)
    })
}

/// Check a given rib thickness.
pub fn check_rib(t_m: f64, f_n: f64, case: usize, panel: &RibPanel, min_gauge_m: f64) -> Vec<Check> {
    let mut checks = rib_requirements(f_n, case, panel, min_gauge_m);
    for c in checks.iter_mut() {
        c.margin = rib_margin(c.criterion, t_m, f_n, panel);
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
        let panel = RibPanel { depth_m: 0.5, box_width_m: 2.0, k_rib: 3.62, material: &mat };
        let t = rib_for_buckling_m(f, &panel);
        assert!((t * 1e3 - 2.34).abs() < 0.005, "{}", t * 1e3);
        // σ = F/(t b) = 5.70 MPa per the reference
        assert!((f / (t * 2.0) / 1e6 - 5.70).abs() < 0.01);
    }
}
