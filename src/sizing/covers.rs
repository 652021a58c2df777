//! Upper and lower covers: skin with smeared stringers under the running end load
//! N = M/(b⊥·h) (docs/method.md §7.3; docs/far25-and-sizing.md §4.1), in compression (strength and
//! skin buckling between stringers) and in tension (ultimate strength, and yield at limit load).
//! Skin and stringers strain together: with E_st/E_s = r the cover's equivalent thickness in skin
//! material is t_e = t_s + r A_st/b_st, the skin stress σ = N/t_e and the stringer's r σ, which
//! the stringer material must carry on its own (docs/method.md §7.2).

use crate::model::Material;
use crate::sizing::component::ComponentResult;
use crate::sizing::criteria::{margin_of_safety, Check, Criterion};
use crate::sizing::gauges::Rounding;

/// The panel properties a cover is sized with.
#[derive(Debug, Clone, Copy)]
pub struct CoverPanel<'a> {
    /// Stringer pitch b_st \[m\].
    pub stringer_pitch_m: f64,
    /// Stringer area smeared over the pitch, A_st/b_st \[m\].
    pub smeared_stringer_m: f64,
    /// Skin buckling coefficient K (E-form).
    pub k_skin: f64,
    /// Skin material.
    pub skin: &'a Material,
    /// Stringer material.
    pub stringer: &'a Material,
    /// Ultimate/limit factor (for the limit-load yield check).
    pub safety_factor: f64,
}

impl CoverPanel<'_> {
    /// The stringer-to-skin modulus ratio r = E_st/E_s.
    pub fn modulus_ratio(&self) -> f64 {
        self.stringer.e_pa / self.skin.e_pa
    }
    /// The stringers smeared over the pitch in skin-material terms, r A_st/b_st \[m\].
    pub fn stiffness_smeared_m(&self) -> f64 {
        self.modulus_ratio() * self.smeared_stringer_m
    }
}

/// The design running loads of one cover at one station (ultimate, ≥ 0) and their cases.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct CoverLoads {
    /// Largest compressive end load [N/m].
    pub compression_npm: f64,
    /// Its case.
    pub compression_case: usize,
    /// Largest tensile end load [N/m].
    pub tension_npm: f64,
    /// Its case.
    pub tension_case: usize,
}

/// Cover end load per unit chord N = M/(b h) [N/m] (two-cover box; docs/far25-and-sizing.md §4.1).
pub fn end_load_npm(m_nm: f64, box_width_m: f64, depth_m: f64) -> f64 {
    m_nm / (box_width_m * depth_m)
}

/// Equivalent thickness in skin material t_e = t_s + (E_st/E_s) A_st/b_st \[m\]: skin and
/// stringers at the same strain (docs/method.md §7.2).
pub fn equivalent_thickness_m(t_skin_m: f64, panel: &CoverPanel) -> f64 {
    t_skin_m + panel.stiffness_smeared_m()
}

/// Skin buckling stress between stringers σ_cr = K E (t_s/b_st)² \[Pa\] (long plate, unloaded
/// edges simply supported: K = 3.62 for k = 4, ν = 0.3; docs/far25-and-sizing.md §4.3, Bruhn C5).
pub fn skin_buckling_stress_pa(t_skin_m: f64, panel: &CoverPanel) -> f64 {
    let r = t_skin_m / panel.stringer_pitch_m;
    panel.k_skin * panel.skin.e_pa * r * r
}

/// Skin needed so that N/t_e ≤ σ_allow: t_s = max(N/σ_allow − r A_st/b_st, 0) \[m\].
pub fn skin_for_stress_m(n_npm: f64, allowable_pa: f64, panel: &CoverPanel) -> f64 {
    (n_npm / allowable_pa - panel.stiffness_smeared_m()).max(0.0)
}

/// Skin needed so that the stringers' stress r N/t_e stays within `allowable_pa` of the stringer
/// material: t_s = max(r N/σ_allow − r A_st/b_st, 0) \[m\] (0 without stringers).
pub fn skin_for_stringer_stress_m(n_npm: f64, allowable_pa: f64, panel: &CoverPanel) -> f64 {
    if panel.smeared_stringer_m == 0.0 {
        return 0.0;
    }
    (panel.modulus_ratio() * n_npm / allowable_pa - panel.stiffness_smeared_m()).max(0.0)
}

/// Skin needed so that N/t_e ≤ K E (t_s/b)²: the root of K E t_s² (t_s + a)/b² = N,
/// a = r A_st/b_st, by Newton's method from t_0 = (N b²/(K E))^(1/3) (the a = 0 root, Baruna
/// eq. 3.4), which lies right of the root of this convex increasing cubic, so the iteration
/// decreases monotonically to it.
pub fn skin_for_buckling_m(n_npm: f64, panel: &CoverPanel) -> f64 {
    if n_npm <= 0.0 {
        return 0.0;
    }
    let c = panel.k_skin * panel.skin.e_pa / (panel.stringer_pitch_m * panel.stringer_pitch_m);
    let a = panel.stiffness_smeared_m();
    let mut t = (n_npm / c).cbrt();
    for _ in 0..100 {
        let f = c * t * t * (t + a) - n_npm;
        let df = c * t * (3.0 * t + 2.0 * a);
        let next = t - f / df;
        if !(next > 0.0) || (t - next).abs() <= 1e-15 * t {
            t = next.max(0.0);
            break;
        }
        t = next;
    }
    t
}

/// Margin of the skin `t_skin_m` against `criterion` under `loads`.
pub fn cover_margin(criterion: Criterion, t_skin_m: f64, loads: &CoverLoads, panel: &CoverPanel) -> Option<f64> {
    let t_e = equivalent_thickness_m(t_skin_m, panel);
    let sigma_c = loads.compression_npm / t_e;
    let sigma_t = loads.tension_npm / t_e;
    match criterion {
        Criterion::CompressionStrength => margin_of_safety(panel.skin.fcy_pa, sigma_c),
        Criterion::SkinBuckling => margin_of_safety(skin_buckling_stress_pa(t_skin_m, panel), sigma_c),
        Criterion::TensionStrength => margin_of_safety(panel.skin.ftu_pa, sigma_t),
        Criterion::TensionYieldLimit => margin_of_safety(panel.skin.fty_pa, sigma_t / panel.safety_factor),
        Criterion::StringerCompression if panel.smeared_stringer_m > 0.0 => {
            margin_of_safety(panel.stringer.fcy_pa, panel.modulus_ratio() * sigma_c)
        }
        Criterion::StringerTension if panel.smeared_stringer_m > 0.0 => {
            margin_of_safety(panel.stringer.ftu_pa, panel.modulus_ratio() * sigma_t)
        }
        _ => None,
    }
}

/// The requirements of a cover at a station (before gauges).
pub fn cover_requirements(loads: &CoverLoads, panel: &CoverPanel, min_gauge_m: f64) -> Vec<Check> {
    let check = |criterion, required_m, case| Check { criterion, required_m, case, margin: None };
    let (nc, nt) = (loads.compression_npm, loads.tension_npm);
    vec![
        check(
            Criterion::CompressionStrength,
            skin_for_stress_m(nc, panel.skin.fcy_pa, panel),
            Some(loads.compression_case),
        ),
        check(Criterion::SkinBuckling, skin_for_buckling_m(nc, panel), Some(loads.compression_case)),
        check(Criterion::TensionStrength, skin_for_stress_m(nt, panel.skin.ftu_pa, panel), Some(loads.tension_case)),
        check(
            Criterion::TensionYieldLimit,
            skin_for_stress_m(nt / panel.safety_factor, panel.skin.fty_pa, panel),
            Some(loads.tension_case),
        ),
        check(
            Criterion::StringerCompression,
            skin_for_stringer_stress_m(nc, panel.stringer.fcy_pa, panel),
            Some(loads.compression_case),
        ),
        check(
            Criterion::StringerTension,
            skin_for_stringer_stress_m(nt, panel.stringer.ftu_pa, panel),
            Some(loads.tension_case),
        ),
        check(Criterion::MinimumGauge, min_gauge_m, None),
    ]
}

/// Size a cover: the thinnest skin meeting every criterion and the minimum gauge, rounded up to
/// a standard gauge.
pub fn size_cover(loads: &CoverLoads, panel: &CoverPanel, min_gauge_m: f64, rounding: &Rounding) -> ComponentResult {
    ComponentResult::from_requirements(cover_requirements(loads, panel, min_gauge_m), rounding, |c, t| {
        cover_margin(c, t, loads, panel)
    })
}

/// Check a given (as-designed) skin: the requirements and the margins at `t_skin_m`.
pub fn check_cover(t_skin_m: f64, loads: &CoverLoads, panel: &CoverPanel, min_gauge_m: f64) -> Vec<Check> {
    let mut checks = cover_requirements(loads, panel, min_gauge_m);
    for c in checks.iter_mut() {
        c.margin = match c.criterion {
            Criterion::MinimumGauge => None,
            k => cover_margin(k, t_skin_m, loads, panel),
        };
    }
    checks
}
