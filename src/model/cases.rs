//! Load cases: one flight condition of one mass case, as the loads stage consumes it.

use serde::Serialize;

/// What kind of flight condition a load case is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum CaseKind {
    /// Given in the `LoadCases` sheet.
    Explicit,
    /// Positive high angle of attack: n_pos at VA (docs/design.md §6).
    Phaa,
    /// Positive low angle of attack: n_pos at VD.
    Plaa,
    /// Negative high angle of attack: n_neg at VA/negative stall corner.
    Nhaa,
    /// Negative low angle of attack: n_neg at VC.
    Nlaa,
    /// Positive Pratt gust 1 + Δn.
    GustPositive,
    /// Negative Pratt gust 1 − Δn.
    GustNegative,
    /// 25.341(a) tuned discrete gust, positive.
    TunedGustPositive,
    /// 25.341(a) tuned discrete gust, negative.
    TunedGustNegative,
    /// 25.491 taxi: the dynamic factor on the 1 g inertia, no lift (docs/method.md §4.3).
    Taxi,
    /// 25.473 landing: the limit inertia factor, no lift on the wing (docs/method.md §4.3).
    Landing,
}

impl CaseKind {
    /// Whether the case loads the wing by inertia only (ground cases: no lift, no section
    /// pitching moment).
    pub fn inertia_only(self) -> bool {
        matches!(self, CaseKind::Taxi | CaseKind::Landing)
    }
}

/// A symmetric flight load case (limit load factor; ultimate = n × safety factor).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoadCase {
    /// Identifier, e.g. `PHAA-MTOW-0m` or an explicit name.
    pub id: String,
    /// Index into `Aircraft::mass_cases`.
    pub mass_case: usize,
    /// Limit load factor n [-].
    pub n_limit: f64,
    /// Equivalent airspeed [m/s].
    pub v_eas_mps: f64,
    /// Altitude \[m\].
    pub altitude_m: f64,
    /// Kind of condition.
    pub kind: CaseKind,
    /// Centre of gravity of the tail balance \[m, the Stations' x axis\] (`x_cg_fwd` or
    /// `x_cg_aft`, docs/method.md §5.11); `None`: the wing carries n·W·`wing_lift_fraction`.
    pub x_cg_m: Option<f64>,
}

impl LoadCase {
    /// Dynamic pressure q = ½ ρ0 V_EAS², ρ0 = 1.225 kg/m³ (docs/design.md §3) \[Pa\].
    pub fn dynamic_pressure_pa(&self) -> f64 {
        0.5 * crate::model::RHO0_KG_M3 * self.v_eas_mps * self.v_eas_mps
    }
}
