//! Spar webs: the shear split between the spars in proportion to h², the Bredt–Batho torsion
//! flow, and the web thickness for shear buckling and shear strength (docs/method.md §7.4).

use crate::model::{BoxSection, Material};
use crate::sizing::component::ComponentResult;
use crate::sizing::criteria::{margin_of_safety, Check, Criterion};
use crate::sizing::gauges::Rounding;

/// The single closed cell of the box as the web shear flows see it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WebCell {
    /// Front spar depth h_f \[m\].
    pub h_front_m: f64,
    /// Rear spar depth h_r \[m\].
    pub h_rear_m: f64,
    /// Enclosed area A \[m²\].
    pub area_m2: f64,
    /// x_ref − x_front \[m\].
    pub front_lever_m: f64,
    /// x_ref − x_rear \[m\].
    pub rear_lever_m: f64,
}

impl WebCell {
    /// The cell of a box section.
    pub fn of(sec: &BoxSection) -> WebCell {
        WebCell {
            h_front_m: sec.h_front_m,
            h_rear_m: sec.h_rear_m,
            area_m2: sec.enclosed_area_m2,
            front_lever_m: sec.front_lever_m,
            rear_lever_m: sec.rear_lever_m,
        }
    }
}

/// Shear flows of the front and rear webs for one case at one station [N/m], for shear V
/// (up positive) and torque T (nose-up positive) about the reference axis.
///
/// The open-section part shares V between the webs in proportion to h² (two boom pairs of
/// equal area at the web ends: V_f = V h_f²/(h_f² + h_r²), V_r = V h_r²/(h_f² + h_r²);
/// docs/far25-and-sizing.md §4.2); the closing flow q0, constant round the cell, comes from
/// moment equilibrium about the reference axis (Megson, *Aircraft Structures*, single-cell
/// shear of a closed section: the flows' moment equals T):
///
/// ```text
/// q0 = [T − V_f (x_ref − x_f) − V_r (x_ref − x_r)] / (2 A)
/// q_f = V_f/h_f + q0,   q_r = V_r/h_r − q0
/// ```
///
/// q0 > 0 circulates up the front web and down the rear one (nose-up). The walls' flows then
/// have the vertical resultant V and the moment T about the axis, whatever the spar depths
/// and the axis position (docs/method.md §7.4).
#[inline]
pub fn web_shear_flows_npm(v_n: f64, t_nm: f64, cell: &WebCell) -> (f64, f64) {
    let (hf2, hr2) = (cell.h_front_m * cell.h_front_m, cell.h_rear_m * cell.h_rear_m);
    let v_f = v_n * hf2 / (hf2 + hr2);
    let v_r = v_n * hr2 / (hf2 + hr2);
    let q0 = (t_nm - v_f * cell.front_lever_m - v_r * cell.rear_lever_m) / (2.0 * cell.area_m2);
    (v_f / cell.h_front_m + q0, v_r / cell.h_rear_m - q0)
}

/// The panel a web is sized with.
#[derive(Debug, Clone, Copy)]
pub struct WebPanel<'a> {
    /// Web depth h \[m\].
    pub depth_m: f64,
    /// Buckling panel width d = min(h, stiffener pitch) \[m\].
    pub panel_width_m: f64,
    /// Shear buckling coefficient K (E-form).
    pub k_web: f64,
    /// Web material.
    pub material: &'a Material,
}

impl WebPanel<'_> {
    /// d = min(h, web_stiffener_pitch) (docs/method.md §7.4).
    pub fn panel_width(depth_m: f64, stiffener_pitch_m: Option<f64>) -> f64 {
        stiffener_pitch_m.map_or(depth_m, |p| p.min(depth_m))
    }
}

/// Shear buckling stress τ_cr = K E (t/d)² \[Pa\] (long plate in shear; K = 4.83 for k_s = 5.35,
/// simply supported, ν = 0.3; docs/far25-and-sizing.md §4.3).
pub fn shear_buckling_stress_pa(t_m: f64, panel: &WebPanel) -> f64 {
    let r = t_m / panel.panel_width_m;
    panel.k_web * panel.material.e_pa * r * r
}

/// Web needed against shear buckling, τ = q/t ≤ K E (t/d)²: t = (|q| d²/(K E))^(1/3) \[m\].
pub fn web_for_buckling_m(q_npm: f64, panel: &WebPanel) -> f64 {
    (q_npm.abs() * panel.panel_width_m * panel.panel_width_m / (panel.k_web * panel.material.e_pa)).cbrt()
}

/// Web needed for shear strength, q/t ≤ Fsu: t = |q|/Fsu \[m\].
pub fn web_for_strength_m(q_npm: f64, panel: &WebPanel) -> f64 {
    q_npm.abs() / panel.material.fsu_pa
}

/// Margin of a web of thickness `t_m` under |q| against `criterion`.
pub fn web_margin(criterion: Criterion, t_m: f64, q_npm: f64, panel: &WebPanel) -> Option<f64> {
    let tau = q_npm.abs() / t_m;
    match criterion {
        Criterion::ShearBuckling => margin_of_safety(shear_buckling_stress_pa(t_m, panel), tau),
        Criterion::ShearStrength => margin_of_safety(panel.material.fsu_pa, tau),
        _ => None,
    }
}

/// The requirements of a web under its design shear flow `q_npm` from case `case`.
pub fn web_requirements(q_npm: f64, case: usize, panel: &WebPanel, min_gauge_m: f64) -> Vec<Check> {
    let check = |criterion, required_m, case| Check { criterion, required_m, case, margin: None };
    vec![
        check(Criterion::ShearBuckling, web_for_buckling_m(q_npm, panel), Some(case)),
        check(Criterion::ShearStrength, web_for_strength_m(q_npm, panel), Some(case)),
        check(Criterion::MinimumGauge, min_gauge_m, None),
    ]
}

/// Size a web for its design shear flow.
pub fn size_web(q_npm: f64, case: usize, panel: &WebPanel, min_gauge_m: f64, rounding: &Rounding) -> ComponentResult {
    ComponentResult::from_requirements(web_requirements(q_npm, case, panel, min_gauge_m), rounding, |c, t| {
        web_margin(c, t, q_npm, panel)
    })
}

/// Check a given web thickness.
pub fn check_web(t_m: f64, q_npm: f64, case: usize, panel: &WebPanel, min_gauge_m: f64) -> Vec<Check> {
    let mut checks = web_requirements(q_npm, case, panel, min_gauge_m);
    for c in checks.iter_mut() {
        c.margin = web_margin(c.criterion, t_m, q_npm, panel);
    }
    checks
}
