//! Design airspeeds (all EAS): stall speeds VS1 and the negative 1-g stall speed, VA, VB, VC,
//! VD, their regulatory minimums and checks, and the Mach limitation of VC/VD at altitude.
//!
//! Sources (`docs/far25-and-sizing.md`): 14 CFR 25.335(a)–(d) (§1.7) with the unit trap of
//! §0 item 3; 14 CFR 23.335 pre-Amdt 23-64 (§1.16); docs/method.md §3 (VS1, VA, VD = 1.25 VC default).

use super::us_units::{kt_from_mps, mps_from_kt, psf_from_pa};
use super::EnvelopeError;
use crate::atmosphere::IsaState;
use crate::model::{Aircraft, Regulation, G0_MPS2, RHO0_KG_M3};
use serde::Serialize;

/// 1-g stall speed V = sqrt(2 W/(ρ0 S CL)) [m/s EAS] for a weight `weight_n` \[N\], area
/// `s_ref_m2` and lift coefficient magnitude `cl_abs` (docs/method.md §3: VS1 with cl_max; the
/// negative stall speed with |cl_min|).
pub fn stall_speed_eas_mps(weight_n: f64, s_ref_m2: f64, cl_abs: f64) -> f64 {
    (2.0 * weight_n / (RHO0_KG_M3 * s_ref_m2 * cl_abs)).sqrt()
}

/// Speed at which the stall curve n = (V/Vs)² reaches `n_abs`: Vs·√n [m/s EAS]. For the
/// positive branch this is the 25.335(c)(1) minimum VA = VS1 √n_pos.
pub fn stall_corner_eas_mps(stall_speed_eas_mps: f64, n_abs: f64) -> f64 {
    stall_speed_eas_mps * n_abs.sqrt()
}

/// 25.335(d)(1) minimum VB = VS1 sqrt(1 + Kg Uref Vc a/(498 w)) [m/s EAS], written in
/// consistent units as VS1 sqrt(1 + Δn(Uref, VC)) with Δn the Pratt increment
/// ([`super::gust::delta_n`]) of the reference gust Uref at VC. The regulation's 498 rounds
/// 2/(ρ0·1.68781) = 498.53 (docs/far25-and-sizing.md §1.15), so this is 0.03 % below the 498 form.
pub fn vb_minimum_eas_mps(vs1_eas_mps: f64, delta_n_uref_at_vc: f64) -> f64 {
    vs1_eas_mps * (1.0 + delta_n_uref_at_vc).sqrt()
}

/// 25.335(a)(2): the least margin VC − VB = 1.32 Uref [m/s EAS]. The factor 1.32 is
/// dimensionless: 1.32 × 56 ft/s = 73.9 ft/s = 43.8 kt at sea level, not 73.9 kt
/// (docs/far25-and-sizing.md §0 item 3).
pub fn vc_margin_over_vb_eas_mps(uref_eas_mps: f64) -> f64 {
    1.32 * uref_eas_mps
}

/// 23.335(a)(1) factor k in VC,min = k √(W/S) [kt EAS, W/S in psf at MTOW]: 33 (normal,
/// utility, and custom), 36 (acrobatic); for W/S above 20 psf it decreases linearly to 28.6 at
/// 100 psf (23.335(a)(1)(ii)), held at 28.6 beyond. `None` for part25.
pub fn part23_vc_factor(regulation: Regulation, wing_loading_psf: f64) -> Option<f64> {
    let k20 = match regulation {
        Regulation::Part25 => return None,
        Regulation::Part23Acrobatic => 36.0,
        _ => 33.0,
    };
    Some(interpolate_above_20_psf(k20, 28.6, wing_loading_psf))
}

/// 23.335(b)(2)(i) factor f in VD,min = f VC,min: 1.40 (normal, and custom), 1.50 (utility),
/// 1.55 (acrobatic); for W/S above 20 psf it decreases linearly to 1.35 at 100 psf
/// (23.335(b)(2)(ii)), held at 1.35 beyond. `None` for part25.
pub fn part23_vd_factor(regulation: Regulation, wing_loading_psf: f64) -> Option<f64> {
    let f20 = match regulation {
        Regulation::Part25 => return None,
        Regulation::Part23Utility => 1.50,
        Regulation::Part23Acrobatic => 1.55,
        _ => 1.40,
    };
    Some(interpolate_above_20_psf(f20, 1.35, wing_loading_psf))
}

/// The 23.335 linear decrease of a factor from its value at 20 psf to its value at 100 psf.
fn interpolate_above_20_psf(at_20: f64, at_100: f64, wing_loading_psf: f64) -> f64 {
    let f = ((wing_loading_psf - 20.0) / 80.0).clamp(0.0, 1.0);
    at_20 + f * (at_100 - at_20)
}

/// 23.335(a)(1) minimum VC = k √(W/S) [m/s EAS] for a wing loading `wing_loading_pa` \[Pa\] at
/// MTOW; `None` for part25.
pub fn part23_vc_minimum_eas_mps(regulation: Regulation, wing_loading_pa: f64) -> Option<f64> {
    let w_psf = psf_from_pa(wing_loading_pa);
    part23_vc_factor(regulation, w_psf).map(|k| mps_from_kt(k * w_psf.sqrt()))
}

/// An EAS limited by a Mach number at altitude, min(V, M a(h) √σ(h)) [m/s EAS], and whether the
/// Mach number limits it (docs/method.md §3; 25.335(a)(3), (b)). `mach = None` leaves V as it is.
pub fn mach_limited_eas_mps(v_eas_mps: f64, mach: Option<f64>, isa: &IsaState) -> (f64, bool) {
    match mach {
        Some(m) => {
            let v_mach = isa.eas_from_mach(m);
            if v_mach < v_eas_mps {
                (v_mach, true)
            } else {
                (v_eas_mps, false)
            }
        }
        None => (v_eas_mps, false),
    }
}

/// VC and VD of the aircraft before any Mach limitation (EAS), and MC/MD.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CruiseDiveSpeeds {
    /// Design cruise speed VC [m/s EAS] (given; for part23 the 23.335(a) minimum if not given).
    pub vc_eas_mps: f64,
    /// Design dive speed VD [m/s EAS] (given, or docs/method.md §3 default 1.25 VC, for part23 at least
    /// the 23.335(b) minimum).
    pub vd_eas_mps: f64,
    /// Design cruise Mach number MC, if given.
    pub mc: Option<f64>,
    /// Design dive Mach number MD, if given.
    pub md: Option<f64>,
}

/// Resolve VC and VD of `ac` (EAS, sea-level values) and check them against 25.335(b) or
/// 23.335; failed checks are pushed to `warnings`.
pub fn cruise_dive_speeds(ac: &Aircraft, warnings: &mut Vec<String>) -> Result<CruiseDiveSpeeds, EnvelopeError> {
    let mtow_wing_loading_pa = ac.mtow_kg * G0_MPS2 / ac.s_ref_m2;
    let vc_min = part23_vc_minimum_eas_mps(ac.regulation, mtow_wing_loading_pa);
    let w_psf = psf_from_pa(mtow_wing_loading_pa);
    let vc = cruise_speed(ac, vc_min, w_psf, warnings)?;
    let vd = dive_speed(ac, vc, vc_min, w_psf, warnings)?;
    let (mc, md) = design_mach_numbers(ac, warnings)?;
    Ok(CruiseDiveSpeeds { vc_eas_mps: vc, vd_eas_mps: vd, mc, md })
}

/// VC: given (checked against the 23.335(a) minimum `vc_min`), or that minimum for part23.
fn cruise_speed(
    ac: &Aircraft,
    vc_min: Option<f64>,
    w_psf: f64,
    warnings: &mut Vec<String>,
) -> Result<f64, EnvelopeError> {
    let reg = ac.regulation;
    Ok(match (ac.speeds.vc_mps, vc_min) {
        (Some(v), _) if !(v.is_finite() && v > 0.0) => {
            return Err(EnvelopeError::NotPositive { quantity: "vc".into(), value: v })
        }
        (Some(v), Some(min)) if reg != Regulation::Custom => {
            if v < min * (1.0 - 1e-9) {
                warnings.push(format!(
                    "VC = {v:.2} m/s EAS ({:.1} kt) is below the 14 CFR 23.335(a) minimum \
                     {min:.2} m/s EAS ({:.1} kt = {:.2}·√(W/S), W/S = {w_psf:.2} psf), unless \
                     limited to 0.9 VH (23.335(a)(2))",
                    kt_from_mps(v),
                    kt_from_mps(min),
                    part23_vc_factor(reg, w_psf).unwrap_or(f64::NAN)
                ));
            }
            v
        }
        (Some(v), _) => v,
        (None, Some(min)) if reg != Regulation::Custom => {
            warnings.push(format!(
                "vc not given: using the 14 CFR 23.335(a) minimum {min:.2} m/s EAS ({:.1} kt)",
                kt_from_mps(min)
            ));
            min
        }
        (None, _) => return Err(EnvelopeError::MissingVc { regulation: reg.name() }),
    })
}

/// VD: given, or 1.25 VC (for part23 at least the 23.335(b) minimum); above VC, and checked
/// against 25.335(b) or 23.335(b).
fn dive_speed(
    ac: &Aircraft,
    vc: f64,
    vc_min: Option<f64>,
    w_psf: f64,
    warnings: &mut Vec<String>,
) -> Result<f64, EnvelopeError> {
    let reg = ac.regulation;
    let vd_factor = if reg == Regulation::Custom { None } else { part23_vd_factor(reg, w_psf) };
    let vd_min_part23 = match (vd_factor, vc_min) {
        (Some(f), Some(min)) => Some((f * min).max(1.25 * vc)),
        _ => None,
    };
    let vd = match ac.speeds.vd_mps {
        Some(v) if !(v.is_finite() && v > 0.0) => {
            return Err(EnvelopeError::NotPositive { quantity: "vd".into(), value: v })
        }
        Some(v) => v,
        None => vd_min_part23.unwrap_or(1.25 * vc),
    };
    if vd <= vc {
        return Err(EnvelopeError::VdNotAboveVc { vc_eas_mps: vc, vd_eas_mps: vd });
    }
    match (reg, vd_min_part23) {
        (Regulation::Part25, _) if vc > 0.8 * vd * (1.0 + 1e-9) => warnings.push(format!(
            "VC = {vc:.2} m/s EAS is above 0.8 VD = {:.2} m/s EAS (VD/VC = {:.3} < 1.25): \
             14 CFR 25.335(b) then requires the upset/variation margin analysis of (b)(1),(2)",
            0.8 * vd,
            vd / vc
        )),
        (_, Some(min)) if vd < min * (1.0 - 1e-9) => warnings.push(format!(
            "VD = {vd:.2} m/s EAS is below the 14 CFR 23.335(b) minimum {min:.2} m/s EAS \
             (max of 1.25 VC and {:.3} VC,min)",
            vd_factor.unwrap_or(f64::NAN)
        )),
        _ => {}
    }
    Ok(vd)
}

/// MC and MD, when given: positive, MD above MC, and for part25 the 25.335(b)(2) margin.
fn design_mach_numbers(ac: &Aircraft, warnings: &mut Vec<String>) -> Result<(Option<f64>, Option<f64>), EnvelopeError> {
    let reg = ac.regulation;
    let (mc, md) = (ac.speeds.mc, ac.speeds.md);
    for (name, m) in [("mc", mc), ("md", md)] {
        if let Some(m) = m {
            if !(m.is_finite() && m > 0.0) {
                return Err(EnvelopeError::NotPositive { quantity: name.into(), value: m });
            }
        }
    }
    match (mc, md) {
        (Some(mc), Some(md)) => {
            if md <= mc {
                return Err(EnvelopeError::MdNotAboveMc { mc, md });
            }
            if reg == Regulation::Part25 {
                if md - mc < 0.05 - 1e-12 {
                    warnings.push(format!("MD - MC = {:.3} is below the 0.05 M floor of 14 CFR 25.335(b)(2)", md - mc));
                } else if md - mc < 0.07 - 1e-12 {
                    warnings.push(format!(
                        "MD - MC = {:.3} is below 0.07 M: 14 CFR 25.335(b)(2) needs a rational \
                         analysis for a margin under 0.07 M",
                        md - mc
                    ));
                }
            }
        }
        (Some(_), None) => warnings.push("mc given without md: VD is not Mach-limited".into()),
        (None, Some(_)) => warnings.push("md given without mc: VC is not Mach-limited".into()),
        (None, None) => {}
    }
    Ok((mc, md))
}
