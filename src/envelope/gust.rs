//! Pratt gust load factors: derived gust velocities Ude versus altitude, the reference gust
//! velocity Uref of 25.341(a)(5)(i), the airplane mass ratio μ, the gust alleviation factor Kg
//! and the gust load-factor increment Δn.
//!
//! Sources (`docs/far25-and-sizing.md`): Pratt & Walker, NACA Report 1206 / Pratt,
//! NACA TN 2964; pre-Amdt 25-86 14 CFR 25.341 and 14 CFR 23.341, 23.333(c) (§1.15, §1.16);
//! 14 CFR 25.341(a)(5)(i) Amdt 25-141 for Uref (§1.9).

use super::us_units::{ft_from_m, mps_from_fps};
use crate::model::{G0_MPS2, RHO0_KG_M3};
use serde::Serialize;

/// The design speeds a Pratt gust velocity is defined at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum GustSpeed {
    /// VB, design speed for maximum gust intensity (66 ft/s).
    Vb,
    /// VC, design cruise speed (50 ft/s).
    Vc,
    /// VD, design dive speed (25 ft/s).
    Vd,
}

impl GustSpeed {
    /// Short name `VB`, `VC` or `VD` (used in case ids and plots).
    pub fn name(self) -> &'static str {
        match self {
            GustSpeed::Vb => "VB",
            GustSpeed::Vc => "VC",
            GustSpeed::Vd => "VD",
        }
    }
}

/// Altitude up to which the Pratt gust velocities are constant \[ft\] (pre-Amdt 25-86 25.341,
/// 23.333(c)).
const UDE_FLAT_TO_FT: f64 = 20_000.0;
/// Altitude at which the linear reduction of the Pratt gust velocities ends \[ft\].
const UDE_REDUCED_AT_FT: f64 = 50_000.0;

/// Derived gust velocity Ude [ft/s EAS] at `speed` and geopotential `altitude_m`: 66/50/25 ft/s
/// at VB/VC/VD from sea level to 20 000 ft, reduced linearly to 38/25/12.5 ft/s at 50 000 ft
/// (pre-Amdt 25-86 14 CFR 25.341; 23.333(c) gives the same 50/25 at VC/VD and, for commuters,
/// 66 at VB; docs/far25-and-sizing.md §1.15, §1.16). Held at the 50 000 ft value above 50 000 ft (no rule
/// there; the caller warns).
pub fn ude_fps(speed: GustSpeed, altitude_m: f64) -> f64 {
    let (low, high) = match speed {
        GustSpeed::Vb => (66.0, 38.0),
        GustSpeed::Vc => (50.0, 25.0),
        GustSpeed::Vd => (25.0, 12.5),
    };
    let h_ft = ft_from_m(altitude_m);
    let f = ((h_ft - UDE_FLAT_TO_FT) / (UDE_REDUCED_AT_FT - UDE_FLAT_TO_FT)).clamp(0.0, 1.0);
    low + f * (high - low)
}

/// Derived gust velocity Ude [m/s EAS]; see [`ude_fps`].
pub fn ude_eas_mps(speed: GustSpeed, altitude_m: f64) -> f64 {
    mps_from_fps(ude_fps(speed, altitude_m))
}

/// Whether `altitude_m` is above the 50 000 ft end of the Pratt gust-velocity table.
pub fn above_ude_table(altitude_m: f64) -> bool {
    ft_from_m(altitude_m) > UDE_REDUCED_AT_FT
}

/// Reference gust velocity Uref [ft/s EAS] of 14 CFR 25.341(a)(5)(i) (Amdt 25-141): 56.0 ft/s
/// at sea level, linear to 44.0 ft/s at 15 000 ft, then linear to 20.86 ft/s at 60 000 ft
/// (docs/far25-and-sizing.md §1.9, §6b); held at 20.86 ft/s above 60 000 ft. Used by 25.335(a)(2) and (d).
pub fn uref_fps(altitude_m: f64) -> f64 {
    let h_ft = ft_from_m(altitude_m).max(0.0);
    if h_ft <= 15_000.0 {
        56.0 + (44.0 - 56.0) * h_ft / 15_000.0
    } else {
        let f = ((h_ft - 15_000.0) / 45_000.0).min(1.0);
        44.0 + (20.86 - 44.0) * f
    }
}

/// Reference gust velocity Uref [m/s EAS]; see [`uref_fps`].
pub fn uref_eas_mps(altitude_m: f64) -> f64 {
    mps_from_fps(uref_fps(altitude_m))
}

/// Airplane mass ratio μ = 2 (W/S)/(ρ c̄ a g) [-], ρ the density at altitude, c̄ the mean
/// geometric chord, a the airplane lift-curve slope (14 CFR 25.335(d), 23.341; docs/far25-and-sizing.md §1.15).
pub fn mass_ratio(wing_loading_pa: f64, density_kg_m3: f64, mean_chord_m: f64, cl_alpha_per_rad: f64) -> f64 {
    2.0 * wing_loading_pa / (density_kg_m3 * mean_chord_m * cl_alpha_per_rad * G0_MPS2)
}

/// Gust alleviation factor Kg = 0.88 μ/(5.3 + μ) [-] (Pratt; 14 CFR 25.335(d), 23.341).
pub fn alleviation_factor(mass_ratio: f64) -> f64 {
    0.88 * mass_ratio / (5.3 + mass_ratio)
}

/// Gust load-factor increment Δn = Kg ρ0 Ude V a/(2 W/S) [-], Ude and V equivalent airspeeds,
/// ρ0 = 1.225 kg/m³ (consistent-unit form of n = 1 ± Kg Ude V a/(498 W/S); docs/far25-and-sizing.md §1.15,
/// where 498 = 2/(ρ0·1.68781) rounds 498.53, so the imperial form is 0.1 % higher).
pub fn delta_n(kg: f64, ude_eas_mps: f64, v_eas_mps: f64, cl_alpha_per_rad: f64, wing_loading_pa: f64) -> f64 {
    kg * RHO0_KG_M3 * ude_eas_mps * v_eas_mps * cl_alpha_per_rad / (2.0 * wing_loading_pa)
}
