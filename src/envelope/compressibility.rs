//! Mach number of a flight condition and the airplane lift-curve slope at that Mach number
//! (docs/method.md §3.13): Prandtl–Glauert β and the DATCOM/Helmbold formula with the sweep of
//! the half-chord line, scaled to the aircraft's low-speed `cl_alpha`.
//!
//! 14 CFR 25.321(b) requires the flight loads to account for compressibility at each speed; the
//! gust formulas (Pratt, §3.9; the tuned gust's plunge, §3.11) take the slope a(M) of their own
//! speed and altitude.

use super::EnvelopeError;
use crate::atmosphere::IsaState;
use crate::model::{Aircraft, Compressibility, Station};
use std::f64::consts::PI;

/// Mach number above which a speed is transonic: the subsonic lift slope is beyond its range
/// and, with no MC/MD given, the speed is likely not the aircraft's (a warning).
pub const TRANSONIC_MACH: f64 = 0.85;

/// Prandtl–Glauert factor β = √(1 − M²) [-] (Anderson, *Fundamentals of Aerodynamics*, 6th ed.,
/// eq. 11.51); `None` at M ≥ 1, where the subsonic linear theory does not hold.
///
/// ```
/// use wingbox::envelope::compressibility::prandtl_glauert_beta;
/// // M = 0.6: β = √(1 − 0.36) = 0.8, the section slope grows by 1/β = 1.25
/// assert!((prandtl_glauert_beta(0.6).unwrap() - 0.8).abs() < 1e-15);
/// assert_eq!(prandtl_glauert_beta(1.0), None);
/// ```
pub fn prandtl_glauert_beta(mach: f64) -> Option<f64> {
    if mach.is_finite() && (0.0..1.0).contains(&mach) {
        Some((1.0 - mach * mach).sqrt())
    } else {
        None
    }
}

/// The DATCOM/Helmbold subsonic lift-curve slope of a straight-tapered wing (USAF DATCOM
/// §4.1.3.2, eq. 4.1.3.2-a; Raymer, *Aircraft Design: A Conceptual Approach*, eq. 12.6):
///
/// ```text
/// CLα = 2πA / (2 + √(A² β²/κ² (1 + tan²Λ_c/2 / β²) + 4))   [1/rad]
/// ```
///
/// with A the aspect ratio, β of [`prandtl_glauert_beta`], Λ_c/2 the sweep of the half-chord
/// line and κ the section slope over 2π. `None` at M ≥ 1.
///
/// ```
/// use wingbox::envelope::compressibility::datcom_lift_slope_per_rad;
/// use std::f64::consts::PI;
/// // A = 8, unswept, κ = 1, M = 0: 2π·8/(2 + √68) = 4.9058 (Helmbold)
/// let a0 = datcom_lift_slope_per_rad(8.0, 0.0, 0.0, 1.0).unwrap();
/// assert!((a0 - 16.0 * PI / (2.0 + 68f64.sqrt())).abs() < 1e-12);
/// ```
pub fn datcom_lift_slope_per_rad(aspect_ratio: f64, mach: f64, tan_sweep_half_chord: f64, kappa: f64) -> Option<f64> {
    let beta = prandtl_glauert_beta(mach)?;
    let a = aspect_ratio;
    // A²β²/κ² (1 + tan²Λ/β²) = A²/κ² (β² + tan²Λ): finite as β → 0
    let root = (a * a / (kappa * kappa) * (beta * beta + tan_sweep_half_chord * tan_sweep_half_chord) + 4.0).sqrt();
    Some(2.0 * PI * a / (2.0 + root))
}

/// tan Λ_c/2 of the wing of `stations` \[-\]: the straight line from the root's half-chord point
/// to the tip's, (x_le + c/2)_tip − (x_le + c/2)_root over y_tip − y_root (the straight-tapered
/// wing DATCOM's formula is for; a cranked planform is taken by its root and tip). 0 for fewer
/// than two stations.
pub fn half_chord_sweep_tan(stations: &[Station]) -> f64 {
    match (stations.first(), stations.last()) {
        (Some(r), Some(t)) if t.y_m > r.y_m => {
            ((t.x_le_m + 0.5 * t.chord_m) - (r.x_le_m + 0.5 * r.chord_m)) / (t.y_m - r.y_m)
        }
        _ => 0.0,
    }
}

/// The airplane lift-curve slope of an aircraft as a function of Mach number: its low-speed
/// `cl_alpha` a0, scaled by the DATCOM ratio (docs/method.md §3.13)
///
/// ```text
/// a(M) = a0 · CLα(A, M, Λ_c/2) / CLα(A, 0, Λ_c/2)      (κ = 1)
/// ```
///
/// so that a(0) = a0 whatever a0 is (given, or the Helmbold default), and a(M) grows with M as
/// DATCOM's does: 1/β for a wing of infinite span (Prandtl–Glauert), less for a short or swept
/// one. With `compressibility = none`, a(M) = a0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiftSlope {
    /// Low-speed slope a0 [1/rad] (`cl_alpha`).
    pub low_speed_per_rad: f64,
    /// Aspect ratio A = b²/S [-].
    pub aspect_ratio: f64,
    /// tan Λ_c/2 [-] ([`half_chord_sweep_tan`]).
    pub tan_sweep_half_chord: f64,
    /// Whether a(M) follows the Mach number.
    pub compressible: bool,
}

impl LiftSlope {
    /// The lift slope of `ac`.
    pub fn of(ac: &Aircraft) -> LiftSlope {
        LiftSlope {
            low_speed_per_rad: ac.cl_alpha_per_rad,
            aspect_ratio: ac.aspect_ratio(),
            tan_sweep_half_chord: half_chord_sweep_tan(&ac.stations),
            compressible: ac.compressibility == Compressibility::Datcom,
        }
    }

    /// The DATCOM ratio CLα(M)/CLα(0) [-]; `None` at M ≥ 1 (1 when incompressible).
    pub fn compressibility_factor(&self, mach: f64) -> Option<f64> {
        if !self.compressible {
            return Some(1.0);
        }
        let (a, t) = (self.aspect_ratio, self.tan_sweep_half_chord);
        Some(datcom_lift_slope_per_rad(a, mach, t, 1.0)? / datcom_lift_slope_per_rad(a, 0.0, t, 1.0)?)
    }

    /// a(M) [1/rad]; `None` at M ≥ 1 with compressibility.
    pub fn at_mach(&self, mach: f64) -> Option<f64> {
        Some(self.low_speed_per_rad * self.compressibility_factor(mach)?)
    }

    /// a at the Mach number of `v_eas_mps` at `isa` [1/rad]: the slope the gust formulas use.
    /// At M ≥ 1 (refused by [`check_mach_numbers`] for the generated cases) the low-speed slope.
    pub fn at_speed(&self, v_eas_mps: f64, isa: &IsaState) -> f64 {
        self.at_mach(isa.mach_from_eas(v_eas_mps)).unwrap_or(self.low_speed_per_rad)
    }
}

/// The Mach number of a condition at `v_eas_mps` and `altitude_m` (M = V_TAS/a, V_TAS =
/// V_EAS/√σ, docs/method.md §2.2) and the lift slope a(M) of `ac` there: what the Cases sheet
/// and `cases[]` report. `None` for an altitude outside the ISA (Mach) or at M ≥ 1 with
/// compressibility (a).
pub fn mach_and_lift_slope(ac: &Aircraft, v_eas_mps: f64, altitude_m: f64) -> (Option<f64>, Option<f64>) {
    match IsaState::at(altitude_m) {
        Ok(isa) => {
            let mach = isa.mach_from_eas(v_eas_mps);
            (Some(mach), LiftSlope::of(ac).at_mach(mach))
        }
        Err(_) => (None, None),
    }
}

/// The Mach numbers of VC and VD (after their Mach limitation) at each altitude: an error at
/// M ≥ 1 when the lift slope follows the Mach number (the subsonic formulas cannot run there),
/// a warning above [`TRANSONIC_MACH`] (beyond the subsonic slope's range, and, with no MC/MD
/// given, likely not a speed of the aircraft: 25.335(b) limits VD by MD).
pub fn check_mach_numbers(
    ac: &Aircraft,
    speeds: &super::CruiseDiveSpeeds,
    altitudes: &[IsaState],
    warnings: &mut Vec<String>,
) -> Result<(), EnvelopeError> {
    for isa in altitudes {
        for (name, v, limit) in [("VC", speeds.vc_eas_mps, speeds.mc), ("VD", speeds.vd_eas_mps, speeds.md)] {
            let (v_eas_mps, _) = super::speeds::mach_limited_eas_mps(v, limit, isa);
            let mach = isa.mach_from_eas(v_eas_mps);
            let limit_name = if name == "VC" { "mc" } else { "md" };
            if mach >= 1.0 && ac.compressibility == Compressibility::Datcom {
                return Err(EnvelopeError::Supersonic {
                    speed: name,
                    v_eas_mps,
                    altitude_m: isa.altitude_m,
                    mach,
                    limit: limit_name,
                });
            }
            if mach > TRANSONIC_MACH {
                let given = if limit.is_some() { "" } else { " and no mc/md is given to limit it (25.335(a)(3), (b))" };
                warnings.push(format!(
                    "{name} = {v_eas_mps:.2} m/s EAS at {:.0} m is Mach {mach:.3}{given}: above Mach {TRANSONIC_MACH} \
                     the subsonic lift slope (DATCOM/Helmbold with Prandtl–Glauert) is beyond its range",
                    isa.altitude_m
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn datcom_reduces_to_prandtl_glauert_for_an_infinite_unswept_wing() {
        // A → ∞, Λ = 0: CLα → 2π/β (Anderson eq. 11.52), so the ratio is 1/β
        let s =
            LiftSlope { low_speed_per_rad: 2.0 * PI, aspect_ratio: 1e8, tan_sweep_half_chord: 0.0, compressible: true };
        let beta = prandtl_glauert_beta(0.6).unwrap();
        assert!((s.at_mach(0.6).unwrap() / (2.0 * PI / beta) - 1.0).abs() < 1e-7);
    }

    #[test]
    fn helmbold_by_hand_at_mach_0_6() {
        // A = 8, Λ = 0, κ = 1, M = 0.6 (β² = 0.64): 2π·8/(2 + √(64·0.64 + 4)) = 50.2655/(2 + 6.70522)
        // = 5.77421 against 50.2655/(2 + √68) = 4.90578 at M = 0: ratio 1.17702 (hand values)
        let m06 = datcom_lift_slope_per_rad(8.0, 0.6, 0.0, 1.0).unwrap();
        assert!((m06 - 5.77421).abs() < 5e-5, "{m06}");
        let s =
            LiftSlope { low_speed_per_rad: 4.907, aspect_ratio: 8.0, tan_sweep_half_chord: 0.0, compressible: true };
        assert!((s.compressibility_factor(0.6).unwrap() - 1.17702).abs() < 1e-5);
        // sweep lowers both the slope and its growth with M: tan 30° at M = 0.6
        let t = (30f64).to_radians().tan();
        let swept = LiftSlope { tan_sweep_half_chord: t, ..s };
        assert!(swept.compressibility_factor(0.6).unwrap() < s.compressibility_factor(0.6).unwrap());
        // the incompressible switch keeps a0
        let off = LiftSlope { compressible: false, ..s };
        assert_eq!(off.at_mach(0.8), Some(4.907));
        assert_eq!(s.at_mach(1.0), None);
    }
}
