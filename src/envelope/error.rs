//! Why no flight envelope can be built for an aircraft (everything milder is a warning).

/// An aircraft for which no V-n diagram exists: a required input is missing or unphysical.
/// [`EnvelopeError::parameter`] names the Aircraft parameter (or sheet) to fix, so that the
/// analysis can point at its cell.
///
/// Everything the engineer may legitimately choose (a VA below VS1·√n, a VD below the code
/// minimum, a missing `n_pos` for a UAV) is a warning in [`super::Envelope::warnings`]
/// instead; these errors are inputs the formulas cannot run with.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnvelopeError {
    /// VC is required for `part25` and `custom` (Part 23 derives the 23.335(a) minimum).
    #[error(
        "design cruise speed vc is not given: regulation {regulation} needs it \
         (add the parameter row 'vc' with its unit, e.g. m/s or kt; only part23 derives the 23.335(a) minimum)"
    )]
    MissingVc {
        /// Regulation name.
        regulation: &'static str,
    },
    /// A quantity that must be a positive finite number is not.
    #[error("{quantity} must be a positive number, found {value}")]
    NotPositive {
        /// Parameter name as in the Aircraft sheet.
        quantity: String,
        /// The value found.
        value: f64,
    },
    /// VD not above VC: the negative branch from VC to VD and the gust lines need VD > VC.
    #[error("vd = {vd_eas_mps} m/s EAS must be above vc = {vc_eas_mps} m/s EAS (14 CFR 25.335(b))")]
    VdNotAboveVc {
        /// VC [m/s EAS].
        vc_eas_mps: f64,
        /// VD [m/s EAS].
        vd_eas_mps: f64,
    },
    /// MD not above MC.
    #[error("md = {md} must be above mc = {mc} (14 CFR 25.335(b))")]
    MdNotAboveMc {
        /// MC [-].
        mc: f64,
        /// MD [-].
        md: f64,
    },
    /// A positive limit load factor of 1 or less.
    #[error("n_pos = {n_pos} must be above 1 (a limit maneuver load factor)")]
    NPosNotAboveOne {
        /// The value given.
        n_pos: f64,
    },
    /// A negative limit load factor above zero.
    #[error("n_neg = {n_neg} must be zero or negative (e.g. -1.0; 14 CFR 25.337(c))")]
    NNegPositive {
        /// The value given.
        n_neg: f64,
    },
    /// A design speed at or above Mach 1 at one of the altitudes: the subsonic lift slope
    /// (Prandtl–Glauert, DATCOM) of the gust formulas cannot be computed there.
    #[error(
        "{speed} = {v_eas_mps:.2} m/s EAS at {altitude_m:.0} m is Mach {mach:.3}: the subsonic lift slope of the \
         gust cases (Prandtl–Glauert, DATCOM; docs/method.md §3.13) has no value at Mach 1 or above; give {limit} \
         (14 CFR 25.335(a)(3), (b): the design Mach number limits the speed at altitude), lower the speed or the \
         altitudes, or set compressibility = none"
    )]
    Supersonic {
        /// `VC` or `VD`.
        speed: &'static str,
        /// The speed after its Mach limitation [m/s EAS].
        v_eas_mps: f64,
        /// Altitude \[m\].
        altitude_m: f64,
        /// Its Mach number [-].
        mach: f64,
        /// The parameter that would limit it (`mc` or `md`).
        limit: &'static str,
    },
    /// No mass case.
    #[error("the aircraft has no mass case")]
    NoMassCases,
    /// No altitude inside the standard atmosphere.
    #[error("no altitude of the load-case matrix lies in the standard atmosphere (-5 000 m to 20 000 m)")]
    NoAltitudes,
}

impl EnvelopeError {
    /// The `Aircraft` parameter the error is about (`None`: the MassCases sheet), for the cell
    /// a message points at.
    pub fn parameter(&self) -> Option<&str> {
        match self {
            EnvelopeError::MissingVc { .. } => Some("vc"),
            EnvelopeError::NotPositive { quantity, .. } => Some(quantity),
            EnvelopeError::VdNotAboveVc { .. } => Some("vd"),
            EnvelopeError::MdNotAboveMc { .. } => Some("md"),
            EnvelopeError::NPosNotAboveOne { .. } => Some("n_pos"),
            EnvelopeError::NNegPositive { .. } => Some("n_neg"),
            EnvelopeError::Supersonic { speed, .. } => Some(if *speed == "VC" { "vc" } else { "vd" }),
            EnvelopeError::NoMassCases => None,
            EnvelopeError::NoAltitudes => Some("altitudes"),
        }
    }
}
