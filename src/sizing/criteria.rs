//! The sizing criteria: what each component is checked against, with a name used in outputs.

use serde::Serialize;

/// One strength, stability or gauge criterion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, PartialOrd, Ord)]
#[serde(rename_all = "snake_case")]
pub enum Criterion {
    /// Cover in compression: N/t_e ≤ Fcy at ultimate load.
    CompressionStrength,
    /// Skin between stringers: N/t_e ≤ K E (t_s/b_st)² at ultimate load.
    SkinBuckling,
    /// Cover in tension: N/t_e ≤ Ftu at ultimate load.
    TensionStrength,
    /// Cover in tension at limit load: N/(SF t_e) ≤ Fty (14 CFR 25.305(a)).
    TensionYieldLimit,
    /// Stringers of a compressed cover at the skin's strain: (E_st/E_s) N/t_e ≤ Fcy of the
    /// stringer material, at ultimate load.
    StringerCompression,
    /// Stringers of a cover in tension: (E_st/E_s) N/t_e ≤ Ftu of the stringer material.
    StringerTension,
    /// Spar web: τ = q/t ≤ K E (t/d)² at ultimate load.
    ShearBuckling,
    /// Spar web: τ = q/t ≤ Fsu at ultimate load.
    ShearStrength,
    /// Rib web under the crushing load: F/(t b) ≤ K E (t/h)².
    RibBuckling,
    /// Rib web under the crushing load: F/(t b) ≤ Fcy.
    RibCrushingStrength,
    /// Minimum gauge.
    MinimumGauge,
}

impl Criterion {
    /// The name used in outputs.
    pub fn name(self) -> &'static str {
        match self {
            Criterion::CompressionStrength => "compression strength",
            Criterion::SkinBuckling => "skin buckling",
            Criterion::TensionStrength => "tension strength",
            Criterion::TensionYieldLimit => "tension yield (limit)",
            Criterion::StringerCompression => "stringer compression",
            Criterion::StringerTension => "stringer tension",
            Criterion::ShearBuckling => "shear buckling",
            Criterion::ShearStrength => "shear strength",
            Criterion::RibBuckling => "rib buckling",
            Criterion::RibCrushingStrength => "rib crushing strength",
            Criterion::MinimumGauge => "minimum gauge",
        }
    }
    /// The key used in JSON.
    pub fn key(self) -> &'static str {
        match self {
            Criterion::CompressionStrength => "compression_strength",
            Criterion::SkinBuckling => "skin_buckling",
            Criterion::TensionStrength => "tension_strength",
            Criterion::TensionYieldLimit => "tension_yield_limit",
            Criterion::StringerCompression => "stringer_compression",
            Criterion::StringerTension => "stringer_tension",
            Criterion::ShearBuckling => "shear_buckling",
            Criterion::ShearStrength => "shear_strength",
            Criterion::RibBuckling => "rib_buckling",
            Criterion::RibCrushingStrength => "rib_crushing_strength",
            Criterion::MinimumGauge => "minimum_gauge",
        }
    }
}

/// A criterion at one station: the thickness it needs, the case it comes from, and the margin
/// of safety of the final thickness against it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Check {
    /// The criterion.
    pub criterion: Criterion,
    /// Thickness the criterion requires \[m\] (0 when unloaded).
    pub required_m: f64,
    /// Case index of the load used (None for gauges).
    pub case: Option<usize>,
    /// MS = allowable/applied − 1 of the final thickness (None: unloaded, infinite margin).
    pub margin: Option<f64>,
}

/// Margin of safety MS = allowable/applied − 1 (Bruhn A1.6); `None` when nothing is applied.
pub fn margin_of_safety(allowable: f64, applied: f64) -> Option<f64> {
    if applied > 0.0 {
        Some(allowable / applied - 1.0)
    } else {
        None
    }
}
