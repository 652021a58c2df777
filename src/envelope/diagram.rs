//! The V-n diagram of one mass case at one altitude: design speeds, load factors, gust
//! parameters, the corner points, and the maneuver and gust outlines a plot draws.
//!
//! Geometry of the maneuver envelope (14 CFR 25.333(b), docs/far25-and-sizing.md §1.6; 23.333(b), §1.16):
//! positive stall curve n = (V/VS1)² up to n_pos, n_pos to VD; negative stall curve
//! n = −(V/VS,neg)² down to n_neg, n_neg to VC, then linear to the negative factor at VD.
//! Gust lines (Pratt): n = 1 ± Δn(V) at VB, VC and VD (docs/far25-and-sizing.md §1.15).
//!
//! A diagram is assembled once ([`VnDiagram::assemble`]) from its [`DiagramState`] (weight,
//! speeds, Pratt gusts: this file) and its [`TunedGusts`] (the 25.341(a) tuned discrete gust,
//! computed from the state by `tuned_gust.rs`, which builds on this module; this module knows
//! nothing of how the tuned gust is found).

use super::compressibility::LiftSlope;
use super::gust::{self, GustSpeed};
use super::load_factors::{negative_line_n, LoadFactors};
use super::speeds::{self, CruiseDiveSpeeds};
use crate::atmosphere::IsaState;
use crate::model::{Aircraft, Regulation, G0_MPS2};
use serde::Serialize;

/// A labelled corner of the maneuver envelope (letters of the 25.333(b) figure).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Corner {
    /// `A` (VA, n_pos), `C` (VC, n_pos), `D` (VD, n_pos), `E` (VD, negative factor at VD),
    /// `F` (VC, n_neg), `H` (negative stall corner, n_neg).
    pub label: &'static str,
    /// Equivalent airspeed [m/s].
    #[serde(rename = "v")]
    pub v_eas_mps: f64,
    /// Limit load factor [-].
    pub n: f64,
}

/// One Pratt gust line from (0, 1) to (V, 1 ± Δn).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GustLine {
    /// The design speed of the line.
    pub speed: GustSpeed,
    /// That speed [m/s EAS].
    pub v_eas_mps: f64,
    /// Derived gust velocity Ude [m/s EAS].
    pub ude_eas_mps: f64,
    /// Load-factor increment Δn [-]; the line ends at 1 + Δn and 1 − Δn.
    pub delta_n: f64,
}

/// The tuned discrete gust of one diagram at one speed (JSON `vn[].tuned_vc`, `tuned_vd`), as
/// the tuned-gust search (`tuned_gust.rs`) finds it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TunedGust {
    /// VC or VD.
    pub speed: GustSpeed,
    /// The speed [m/s EAS].
    #[serde(rename = "v")]
    pub v_eas_mps: f64,
    /// Reference gust velocity Uref at this speed and altitude (half at VD) [m/s EAS].
    #[serde(rename = "uref")]
    pub uref_eas_mps: f64,
    /// Flight profile alleviation factor Fg at this altitude [-].
    pub fg: f64,
    /// Tuned gust gradient H \[m\].
    #[serde(rename = "h_tuned")]
    pub h_tuned_m: f64,
    /// Design gust velocity Uds of the tuned gradient [m/s EAS].
    #[serde(rename = "uds")]
    pub uds_eas_mps: f64,
    /// Load-factor increment max |Δn(t)| of the tuned gust [-]; the cases are 1 ± dn.
    #[serde(rename = "dn")]
    pub delta_n: f64,
    /// Quasi-steady sharp-edged increment ρ0 Uds V a/(2 W/S) of the tuned Uds [-].
    pub dn_sharp: f64,
    /// Time of the extreme after gust entry \[s\].
    #[serde(rename = "t_peak")]
    pub t_peak_s: f64,
    /// Whether the extreme is the rebound after the gust (opposite sign) rather than the peak.
    pub rebound: bool,
}

/// The tuned discrete gusts of one diagram at VC and VD (`None` where not computed), and the
/// warnings of those that failed: what the envelope assembles a diagram from, with its state.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TunedGusts {
    /// At VC.
    pub vc: Option<TunedGust>,
    /// At VD.
    pub vd: Option<TunedGust>,
    /// Why a tuned gust is missing.
    pub warnings: Vec<String>,
}

/// The V-n diagram of one mass case at one altitude (all speeds EAS, SI).
///
/// Serialized with the JSON keys of docs/design.md §7 `vn` (`mass_case`, `altitude`, `mass`, `n_pos`,
/// `n_neg`, `vs1`, `va`, `vb`, `vc`, `vd`, `rho`, `mu`, `kg`, `ude_vb`, `ude_vc`, `ude_vd`,
/// `dn_vb`, `dn_vc`, `dn_vd`, `warnings`) and a few more (`corners`, …); with the tuned
/// discrete gust, `tuned_vc` and `tuned_vd` (`{speed, v, uref, fg, h_tuned, uds, dn, …}`,
/// `null` for `gust_method = pratt`) beside the Pratt `dn_vc`, `dn_vd`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VnDiagram {
    /// Mass-case name.
    pub mass_case: String,
    /// Index into `Aircraft::mass_cases`.
    pub mass_case_index: usize,
    /// Geopotential altitude \[m\].
    #[serde(rename = "altitude")]
    pub altitude_m: f64,
    /// Aircraft mass \[kg\].
    #[serde(rename = "mass")]
    pub mass_kg: f64,
    /// Weight W = m g0 \[N\].
    #[serde(rename = "weight")]
    pub weight_n: f64,
    /// Wing loading W/S \[Pa\].
    #[serde(rename = "wing_loading")]
    pub wing_loading_pa: f64,
    /// Regulation the diagram follows.
    pub regulation: Regulation,
    /// Positive limit maneuvering load factor [-].
    pub n_pos: f64,
    /// Negative limit maneuvering load factor up to VC [-].
    pub n_neg: f64,
    /// Negative load factor at VD (end of the negative branch) [-].
    #[serde(rename = "n_neg_vd")]
    pub n_neg_at_vd: f64,
    /// 1-g stall speed, flaps retracted, VS1 = sqrt(2W/(ρ0 S cl_max)) [m/s EAS].
    #[serde(rename = "vs1")]
    pub vs1_eas_mps: f64,
    /// Negative 1-g stall speed sqrt(2W/(ρ0 S |cl_min|)) [m/s EAS].
    #[serde(rename = "vs_neg")]
    pub vs_neg_eas_mps: f64,
    /// Design maneuvering speed VA [m/s EAS] (given, or VS1 √n_pos, not above VC).
    #[serde(rename = "va")]
    pub va_eas_mps: f64,
    /// Positive stall corner VS1 √n_pos, the 25.335(c)(1) minimum VA [m/s EAS].
    #[serde(rename = "va_min")]
    pub va_min_eas_mps: f64,
    /// Speed of the negative stall corner H: VS,neg √|n_neg|, not above VC [m/s EAS].
    #[serde(rename = "v_nhaa")]
    pub v_nhaa_eas_mps: f64,
    /// Load factor at H [-] (n_neg unless the negative stall curve stays above it up to VC).
    pub n_nhaa: f64,
    /// Design speed for maximum gust intensity VB [m/s EAS]: given, or for part25 the
    /// 25.335(d) minimum; `None` for part23/custom without a given VB.
    #[serde(rename = "vb")]
    pub vb_eas_mps: Option<f64>,
    /// Whether VB was given (else it is the part25 25.335(d)(1) minimum, or there is none).
    pub vb_given: bool,
    /// The 25.335(d)(1) minimum VB [m/s EAS] (part25 only).
    #[serde(rename = "vb_min")]
    pub vb_min_eas_mps: Option<f64>,
    /// Design cruise speed VC at this altitude [m/s EAS] (Mach-limited above the crossover).
    #[serde(rename = "vc")]
    pub vc_eas_mps: f64,
    /// Design dive speed VD at this altitude [m/s EAS] (Mach-limited above the crossover).
    #[serde(rename = "vd")]
    pub vd_eas_mps: f64,
    /// Whether MC limits VC here.
    pub vc_mach_limited: bool,
    /// Whether MD limits VD here.
    pub vd_mach_limited: bool,
    /// 25.341(a)(5)(i) reference gust velocity Uref [m/s EAS] (part25 only).
    #[serde(rename = "uref")]
    pub uref_eas_mps: Option<f64>,
    /// ISA density at altitude ρ [kg/m³].
    #[serde(rename = "rho")]
    pub rho_kg_m3: f64,
    /// Density ratio σ [-].
    pub sigma: f64,
    /// Airplane mass ratio μ [-], with the lift slope a(M) at VC (each gust line has the μ of
    /// its own speed's Mach number, docs/method.md §3.13).
    pub mu: f64,
    /// Gust alleviation factor Kg [-] at VC.
    pub kg: f64,
    /// Lift slope a(M) at VB's Mach number [1/rad] (docs/method.md §3.13; `None` without VB).
    pub cl_alpha_vb: Option<f64>,
    /// Lift slope a(M) at VC's Mach number [1/rad].
    pub cl_alpha_vc: f64,
    /// Lift slope a(M) at VD's Mach number [1/rad].
    pub cl_alpha_vd: f64,
    /// Ude at VB [m/s EAS].
    #[serde(rename = "ude_vb")]
    pub ude_vb_eas_mps: Option<f64>,
    /// Ude at VC [m/s EAS].
    #[serde(rename = "ude_vc")]
    pub ude_vc_eas_mps: f64,
    /// Ude at VD [m/s EAS].
    #[serde(rename = "ude_vd")]
    pub ude_vd_eas_mps: f64,
    /// Gust Δn at VB [-].
    pub dn_vb: Option<f64>,
    /// Gust Δn at VC [-].
    pub dn_vc: f64,
    /// Gust Δn at VD [-].
    pub dn_vd: f64,
    /// 14 CFR 25.341(a) tuned discrete gust at VC (`gust_method` tuned-discrete or both).
    pub tuned_vc: Option<TunedGust>,
    /// 14 CFR 25.341(a) tuned discrete gust at VD.
    pub tuned_vd: Option<TunedGust>,
    /// Corners A, C, D, E, F, H.
    pub corners: Vec<Corner>,
    /// Failed checks and choices made for this diagram.
    pub warnings: Vec<String>,
}

/// What every diagram of one aircraft shares.
#[derive(Debug, Clone, Copy)]
pub(super) struct AircraftLevel {
    pub load_factors: LoadFactors,
    pub speeds: CruiseDiveSpeeds,
    /// |cl_min| used for the negative stall curve.
    pub cl_min_abs: f64,
}

/// One diagram before its tuned gust: weight, design speeds and Pratt gusts of one mass case
/// at one altitude, with the warnings of their checks. The tuned gust reads it (as
/// `tuned_gust::GustConditions`); [`VnDiagram::assemble`] makes the diagram of it.
#[derive(Debug, Clone, PartialEq)]
pub struct DiagramState {
    /// Mass-case name.
    pub mass_case: String,
    /// Index into `Aircraft::mass_cases`.
    pub mass_case_index: usize,
    /// Regulation the diagram follows.
    pub regulation: Regulation,
    /// The aircraft's limit maneuvering load factors.
    pub load_factors: LoadFactors,
    /// The atmosphere at the diagram's altitude.
    pub isa: IsaState,
    /// Mass, weight, wing loading.
    pub weight: Weight,
    /// VS1, VS,neg, VA, VC, VD.
    pub speeds: ManeuverSpeeds,
    /// VB, μ, Kg, Ude and Δn of the Pratt gusts.
    pub gusts: PrattGusts,
    /// Whether VB was given.
    pub vb_given: bool,
    /// Failed checks and choices made so far.
    pub warnings: Vec<String>,
}

/// Mass, weight W = m g0 and wing loading W/S of one mass case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Weight {
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Weight \[N\].
    pub weight_n: f64,
    /// Wing loading \[Pa\].
    pub wing_loading_pa: f64,
}

/// The design speeds of the maneuver envelope at one weight and altitude [m/s EAS].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ManeuverSpeeds {
    /// 1-g stall speed VS1.
    pub vs1: f64,
    /// Negative 1-g stall speed.
    pub vs_neg: f64,
    /// VS1 √n_pos, the 25.335(c)(1) minimum VA.
    pub va_min: f64,
    /// Design maneuvering speed VA.
    pub va: f64,
    /// VC at this altitude (Mach-limited above the crossover).
    pub vc: f64,
    /// VD at this altitude.
    pub vd: f64,
    /// Whether MC limits VC here.
    pub vc_mach_limited: bool,
    /// Whether MD limits VD here.
    pub vd_mach_limited: bool,
}

/// The Pratt gust parameters of one diagram (speeds [m/s EAS]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrattGusts {
    /// 25.341(a)(5)(i) Uref (part25 only).
    pub uref: Option<f64>,
    /// VB: given, or the part25 25.335(d)(1) minimum, not above VC.
    pub vb: Option<f64>,
    /// The 25.335(d)(1) minimum VB (part25 only).
    pub vb_min: Option<f64>,
    /// Airplane mass ratio μ.
    pub mu: f64,
    /// Gust alleviation factor Kg.
    pub kg: f64,
    /// Lift slope a(M) at VB, VC, VD.
    pub cl_alpha_vb: Option<f64>,
    /// At VC.
    pub cl_alpha_vc: f64,
    /// At VD.
    pub cl_alpha_vd: f64,
    /// Ude at VB.
    pub ude_vb: Option<f64>,
    /// Ude at VC.
    pub ude_vc: f64,
    /// Ude at VD.
    pub ude_vd: f64,
    /// Δn at VB.
    pub dn_vb: Option<f64>,
    /// Δn at VC.
    pub dn_vc: f64,
    /// Δn at VD.
    pub dn_vd: f64,
}

impl DiagramState {
    /// The state of mass case `mass_case_index` at the ISA state `isa`.
    pub(super) fn new(ac: &Aircraft, shared: &AircraftLevel, mass_case_index: usize, isa: &IsaState) -> DiagramState {
        let mut warnings = Vec::new();
        let mass = &ac.mass_cases[mass_case_index];
        let weight_n = mass.mass_kg * G0_MPS2;
        let weight = Weight { mass_kg: mass.mass_kg, weight_n, wing_loading_pa: weight_n / ac.s_ref_m2 };
        let speeds = ManeuverSpeeds::new(ac, shared, &weight, isa, &mut warnings);
        let gusts = PrattGusts::new(ac, &weight, &speeds, isa, &mut warnings);
        DiagramState {
            mass_case: mass.name.clone(),
            mass_case_index,
            regulation: ac.regulation,
            load_factors: shared.load_factors,
            isa: *isa,
            weight,
            speeds,
            gusts,
            vb_given: ac.speeds.vb_mps.is_some(),
            warnings,
        }
    }
}

impl ManeuverSpeeds {
    /// VC and VD at the altitude of `isa`, the stall speeds of `weight`, and VA (25.335(c)).
    fn new(
        ac: &Aircraft,
        shared: &AircraftLevel,
        weight: &Weight,
        isa: &IsaState,
        warnings: &mut Vec<String>,
    ) -> ManeuverSpeeds {
        let (vc, vc_mach_limited) = speeds::mach_limited_eas_mps(shared.speeds.vc_eas_mps, shared.speeds.mc, isa);
        let (vd, vd_mach_limited) = speeds::mach_limited_eas_mps(shared.speeds.vd_eas_mps, shared.speeds.md, isa);
        let vs1 = speeds::stall_speed_eas_mps(weight.weight_n, ac.s_ref_m2, ac.cl_max);
        let vs_neg = speeds::stall_speed_eas_mps(weight.weight_n, ac.s_ref_m2, shared.cl_min_abs);
        let n_pos = shared.load_factors.n_pos;
        let va_min = speeds::stall_corner_eas_mps(vs1, n_pos);
        let va = maneuvering_speed(ac.speeds.va_mps, vs1, va_min, n_pos, vc, warnings);
        ManeuverSpeeds { vs1, vs_neg, va_min, va, vc, vd, vc_mach_limited, vd_mach_limited }
    }
}

/// VA: 25.335(c) — at least VS1 √n, need not exceed VC.
fn maneuvering_speed(
    given: Option<f64>,
    vs1: f64,
    va_min: f64,
    n_pos: f64,
    vc: f64,
    warnings: &mut Vec<String>,
) -> f64 {
    let Some(va) = given else {
        return va_min.min(vc);
    };
    if va < va_min * (1.0 - 1e-9) {
        warnings.push(format!(
            "VA = {va:.2} m/s EAS is below VS1·√n_pos = {vs1:.2}·√{n_pos:.3} = {va_min:.2} m/s EAS \
             (14 CFR 25.335(c)(1)): the point (VA, n_pos) is beyond the stall curve"
        ));
    }
    if va > vc {
        warnings.push(format!("VA = {va:.2} m/s EAS is above VC = {vc:.2} m/s EAS: VA = VC used"));
        vc
    } else {
        va
    }
}

impl PrattGusts {
    /// μ and Kg at the density of `isa`, VB, and Ude and Δn at VB, VC and VD.
    fn new(
        ac: &Aircraft,
        weight: &Weight,
        sp: &ManeuverSpeeds,
        isa: &IsaState,
        warnings: &mut Vec<String>,
    ) -> PrattGusts {
        let h = isa.altitude_m;
        // Gust parameters (Pratt): μ, Kg at the density of this altitude, with the lift slope
        // a(M) at each speed's Mach number (docs/method.md §3.13; 25.321(b)).
        let slope = LiftSlope::of(ac);
        let mu_at =
            |v: f64| gust::mass_ratio(weight.wing_loading_pa, isa.density_kg_m3, ac.mac_m, slope.at_speed(v, isa));
        let dn = |ude: f64, v: f64| {
            let kg = gust::alleviation_factor(mu_at(v));
            gust::delta_n(kg, ude, v, slope.at_speed(v, isa), weight.wing_loading_pa)
        };
        let mu = mu_at(sp.vc);
        let kg = gust::alleviation_factor(mu);
        if gust::above_ude_table(h) {
            warnings.push(format!(
                "altitude {h:.0} m is above 50 000 ft: Pratt gust velocities held at their 50 000 ft values"
            ));
        }
        let uref = if ac.regulation == Regulation::Part25 { Some(gust::uref_eas_mps(h)) } else { None };
        let (vb, vb_min) = gust_speed_vb(ac.speeds.vb_mps, sp, uref, dn, warnings);
        check_vc_over_vb(vb, uref, sp, warnings);
        let ude_vb = vb.map(|_| gust::ude_eas_mps(GustSpeed::Vb, h));
        let ude_vc = gust::ude_eas_mps(GustSpeed::Vc, h);
        let ude_vd = gust::ude_eas_mps(GustSpeed::Vd, h);
        let dn_vb = match (vb, ude_vb) {
            (Some(v), Some(u)) => Some(dn(u, v)),
            _ => None,
        };
        PrattGusts {
            uref,
            vb,
            vb_min,
            mu,
            kg,
            cl_alpha_vb: vb.map(|v| slope.at_speed(v, isa)),
            cl_alpha_vc: slope.at_speed(sp.vc, isa),
            cl_alpha_vd: slope.at_speed(sp.vd, isa),
            ude_vb,
            ude_vc,
            ude_vd,
            dn_vb,
            dn_vc: dn(ude_vc, sp.vc),
            dn_vd: dn(ude_vd, sp.vd),
        }
    }
}

/// VB and its 25.335(d)(1) minimum: VB given, or for part25 the minimum with Uref at this
/// altitude (`dn` the Pratt Δn(U, V)); not above VC. Returns (VB, minimum).
fn gust_speed_vb(
    given: Option<f64>,
    sp: &ManeuverSpeeds,
    uref: Option<f64>,
    dn: impl Fn(f64, f64) -> f64,
    warnings: &mut Vec<String>,
) -> (Option<f64>, Option<f64>) {
    let vc = sp.vc;
    let vb_min = uref.map(|u| speeds::vb_minimum_eas_mps(sp.vs1, dn(u, vc)));
    let vb_raw = given.or(vb_min);
    if let (Some(vb), Some(min)) = (given, vb_min) {
        if vb < min * (1.0 - 1e-9) {
            warnings.push(format!("VB = {vb:.2} m/s EAS is below the 14 CFR 25.335(d)(1) minimum {min:.2} m/s EAS"));
        }
    }
    let vb = vb_raw.map(|vb| {
        if vb > vc {
            // 25.335(d)(2): where VC is Mach-limited VB need not exceed VC — no warning then.
            if given.is_some() || !sp.vc_mach_limited {
                warnings.push(format!(
                    "VB = {vb:.2} m/s EAS ({}) is above VC = {vc:.2} m/s EAS: VB = VC used",
                    if given.is_some() { "given" } else { "25.335(d)(1) minimum" }
                ));
            }
            vc
        } else {
            vb
        }
    });
    (vb, vb_min)
}

/// 25.335(a)(2): VC ≥ VB + 1.32 Uref, except where VC is Mach-limited ((d)(2)).
fn check_vc_over_vb(vb: Option<f64>, uref: Option<f64>, sp: &ManeuverSpeeds, warnings: &mut Vec<String>) {
    let vc = sp.vc;
    if let (Some(vb), Some(u)) = (vb, uref) {
        let margin = speeds::vc_margin_over_vb_eas_mps(u);
        if !sp.vc_mach_limited && vc < vb + margin - 1e-9 {
            warnings.push(format!(
                "VC = {vc:.2} m/s EAS is below VB + 1.32 Uref = {vb:.2} + 1.32·{u:.3} = {:.2} m/s EAS \
                 (14 CFR 25.335(a)(2); Uref in consistent units, 1.32·56 ft/s = 43.8 kt at sea level)",
                vb + margin
            ));
        }
    }
}

/// Lower boundary of the maneuver envelope at `v_eas_mps`: the higher of the negative stall
/// curve −(V/VS,neg)² and the negative load-factor line (n_neg to VC, linear to the VD value) [-].
fn lower_boundary(lf: &LoadFactors, vs_neg_eas_mps: f64, vc_eas_mps: f64, vd_eas_mps: f64, v_eas_mps: f64) -> f64 {
    let r = v_eas_mps / vs_neg_eas_mps;
    (-(r * r)).max(negative_line_n(lf, vc_eas_mps, vd_eas_mps, v_eas_mps))
}

impl VnDiagram {
    /// The diagram of `state` with its tuned gusts: the corners of the maneuver envelope, and
    /// the warnings of both (the state's first).
    pub(super) fn assemble(state: DiagramState, tuned: TunedGusts) -> VnDiagram {
        let DiagramState { load_factors: lf, speeds: sp, gusts: g, weight: w, isa, .. } = state;
        let n_min_at = |v: f64| lower_boundary(&lf, sp.vs_neg, sp.vc, sp.vd, v);
        let v_nhaa = speeds::stall_corner_eas_mps(sp.vs_neg, lf.n_neg.abs()).min(sp.vc);
        let n_nhaa = n_min_at(v_nhaa);
        let corners = vec![
            Corner { label: "A", v_eas_mps: sp.va, n: lf.n_pos },
            Corner { label: "C", v_eas_mps: sp.vc, n: lf.n_pos },
            Corner { label: "D", v_eas_mps: sp.vd, n: lf.n_pos },
            Corner { label: "E", v_eas_mps: sp.vd, n: n_min_at(sp.vd) },
            Corner { label: "F", v_eas_mps: sp.vc, n: n_min_at(sp.vc) },
            Corner { label: "H", v_eas_mps: v_nhaa, n: n_nhaa },
        ];
        let mut warnings = state.warnings;
        warnings.extend(tuned.warnings);
        VnDiagram {
            mass_case: state.mass_case,
            mass_case_index: state.mass_case_index,
            altitude_m: isa.altitude_m,
            mass_kg: w.mass_kg,
            weight_n: w.weight_n,
            wing_loading_pa: w.wing_loading_pa,
            regulation: state.regulation,
            n_pos: lf.n_pos,
            n_neg: lf.n_neg,
            n_neg_at_vd: lf.n_neg_at_vd,
            vs1_eas_mps: sp.vs1,
            vs_neg_eas_mps: sp.vs_neg,
            va_eas_mps: sp.va,
            va_min_eas_mps: sp.va_min,
            v_nhaa_eas_mps: v_nhaa,
            n_nhaa,
            vb_eas_mps: g.vb,
            vb_given: state.vb_given,
            vb_min_eas_mps: g.vb_min,
            vc_eas_mps: sp.vc,
            vd_eas_mps: sp.vd,
            vc_mach_limited: sp.vc_mach_limited,
            vd_mach_limited: sp.vd_mach_limited,
            uref_eas_mps: g.uref,
            rho_kg_m3: isa.density_kg_m3,
            sigma: isa.sigma,
            mu: g.mu,
            kg: g.kg,
            cl_alpha_vb: g.cl_alpha_vb,
            cl_alpha_vc: g.cl_alpha_vc,
            cl_alpha_vd: g.cl_alpha_vd,
            ude_vb_eas_mps: g.ude_vb,
            ude_vc_eas_mps: g.ude_vc,
            ude_vd_eas_mps: g.ude_vd,
            dn_vb: g.dn_vb,
            dn_vc: g.dn_vc,
            dn_vd: g.dn_vd,
            tuned_vc: tuned.vc,
            tuned_vd: tuned.vd,
            corners,
            warnings,
        }
    }

    /// Upper boundary of the maneuver envelope at `v_eas_mps`: min((V/VS1)², n_pos) [-].
    pub fn n_max_at(&self, v_eas_mps: f64) -> f64 {
        let r = v_eas_mps / self.vs1_eas_mps;
        (r * r).min(self.n_pos)
    }

    /// Lower boundary of the maneuver envelope at `v_eas_mps`: the higher of the negative
    /// stall curve −(V/VS,neg)² and the negative load-factor line (n_neg to VC, linear to the
    /// VD value) [-].
    pub fn n_min_at(&self, v_eas_mps: f64) -> f64 {
        let lf = LoadFactors { n_pos: self.n_pos, n_neg: self.n_neg, n_neg_at_vd: self.n_neg_at_vd };
        lower_boundary(&lf, self.vs_neg_eas_mps, self.vc_eas_mps, self.vd_eas_mps, v_eas_mps)
    }

    /// The corner called `label` (`A`, `C`, `D`, `E`, `F`, `H`).
    pub fn corner(&self, label: &str) -> Option<&Corner> {
        self.corners.iter().find(|c| c.label == label)
    }

    /// The Pratt gust lines: VB (when VB exists), VC and VD.
    pub fn gust_lines(&self) -> Vec<GustLine> {
        let mut lines = Vec::with_capacity(3);
        if let (Some(v), Some(u), Some(dn)) = (self.vb_eas_mps, self.ude_vb_eas_mps, self.dn_vb) {
            lines.push(GustLine { speed: GustSpeed::Vb, v_eas_mps: v, ude_eas_mps: u, delta_n: dn });
        }
        lines.push(GustLine {
            speed: GustSpeed::Vc,
            v_eas_mps: self.vc_eas_mps,
            ude_eas_mps: self.ude_vc_eas_mps,
            delta_n: self.dn_vc,
        });
        lines.push(GustLine {
            speed: GustSpeed::Vd,
            v_eas_mps: self.vd_eas_mps,
            ude_eas_mps: self.ude_vd_eas_mps,
            delta_n: self.dn_vd,
        });
        lines
    }

    /// Closed outline (V [m/s EAS], n) of the maneuver envelope, clockwise from the origin:
    /// positive stall curve, n_pos line, VD, negative branch, negative stall curve.
    pub fn maneuver_outline(&self) -> Vec<(f64, f64)> {
        const SAMPLES: usize = 300;
        let vd = self.vd_eas_mps;
        let mut v: Vec<f64> = (0..=SAMPLES).map(|i| vd * i as f64 / SAMPLES as f64).collect();
        let breaks = [
            self.va_min_eas_mps,
            self.v_nhaa_eas_mps,
            self.vc_eas_mps,
            speeds::stall_corner_eas_mps(self.vs_neg_eas_mps, self.n_neg.abs()),
        ];
        v.extend(breaks.iter().copied().filter(|b| *b > 0.0 && *b < vd));
        v.sort_by(f64::total_cmp);
        v.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        let mut outline: Vec<(f64, f64)> = v.iter().map(|&x| (x, self.n_max_at(x))).collect();
        outline.extend(v.iter().rev().map(|&x| (x, self.n_min_at(x))));
        outline.push((0.0, 0.0));
        outline
    }

    /// Closed outline (V [m/s EAS], n) joining the ends of the gust lines:
    /// (0, 1), the 1 + Δn ends at VB, VC, VD, then the 1 − Δn ends back to (0, 1).
    pub fn gust_outline(&self) -> Vec<(f64, f64)> {
        let lines = self.gust_lines();
        let mut outline = vec![(0.0, 1.0)];
        outline.extend(lines.iter().map(|g| (g.v_eas_mps, 1.0 + g.delta_n)));
        outline.extend(lines.iter().rev().map(|g| (g.v_eas_mps, 1.0 - g.delta_n)));
        outline.push((0.0, 1.0));
        outline
    }
}
