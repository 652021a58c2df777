//! Design speeds, V-n maneuver and gust envelopes, and the load-case matrix (docs/method.md §3).
//!
//! This stage's one job: `Aircraft -> Envelope` — one [`VnDiagram`] per mass case and altitude,
//! and the generated [`LoadCase`]s at its corners and gust points. Failed regulatory checks are
//! warnings (never a silent pass); inputs the formulas cannot run with are an
//! [`EnvelopeError`].
//!
//! | file | concept |
//! |---|---|
//! | `load_factors.rs` | n_pos, n_neg, the negative branch (25.337, 23.337, 23.333(b)) |
//! | `speeds.rs` | VS1, VA, VB, VC, VD, minimums and checks, Mach limits (25.335, 23.335) |
//! | `gust.rs` | Ude and Uref versus altitude, μ, Kg, Δn (Pratt; 25.341) |
//! | `compressibility.rs` | Mach of a condition, lift slope a(M): Prandtl–Glauert, DATCOM/Helmbold (25.321(b)) |
//! | `diagram.rs` | [`VnDiagram`]: one mass case at one altitude, corners and outlines |
//! | `tuned_gust.rs` | 25.341(a) tuned discrete gust of a diagram's state: Uds, Fg, unsteady plunge response, H search |
//! | `matrix.rs` | [`generated_cases`]: case ids and order |
//! | `inputs.rs` | [`EnvelopeInputs`]: the aircraft fields the envelope reads, comparable |
//! | `us_units.rs` | lb, ft, kt, psf of the regulation texts |
//!
//! Layers, each using only those before it: load factors, speeds and gusts; the diagram state
//! and [`VnDiagram`] (`diagram.rs`); the tuned gust, which reads a diagram state as a value and
//! returns its [`TunedGusts`]; then [`build`] here, which assembles each diagram once from both.
//!
//! ```
//! let ac = wingbox::model::example::rectangular_wing(3);
//! let env = wingbox::envelope::build(&ac).unwrap();
//! let d = &env.diagrams[0];
//! // 5 000 kg = 11 023 lb: 25.337(b) n = 2.1 + 24 000/(11 023 + 10 000) = 3.242
//! assert_eq!((d.mass_case.as_str(), d.n_neg), ("MTOW", -1.0));
//! assert!((d.n_pos - 3.2416).abs() < 1e-4);
//! assert!(env.cases.iter().any(|c| c.id == "GUST+VC-MTOW-0m"));
//! ```

mod checks;
pub mod compressibility;
mod diagram;
mod error;
pub mod gust;
mod inputs;
pub mod load_factors;
mod matrix;
pub mod speeds;
pub mod tuned_gust;
pub mod us_units;

pub use checks::check_envelope;
pub use diagram::{Corner, GustLine, TunedGust, TunedGusts, VnDiagram};
pub use error::EnvelopeError;
pub use gust::GustSpeed;
pub use inputs::EnvelopeInputs;
pub use load_factors::LoadFactors;
pub use matrix::{altitude_tag, case_id, generated_cases};
pub use speeds::CruiseDiveSpeeds;

use crate::atmosphere::IsaState;
use crate::model::{Aircraft, LoadCase};
use diagram::DiagramState;
use serde::Serialize;

/// The flight envelope of an aircraft: V-n diagrams, generated load cases, warnings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Envelope {
    /// One diagram per mass case (input order) and altitude (input order).
    pub diagrams: Vec<VnDiagram>,
    /// Generated load cases ([`generated_cases`] of `diagrams`); explicit `LoadCases` are
    /// merged by the caller according to `cases_mode`.
    pub cases: Vec<LoadCase>,
    /// Aircraft-level warnings, then each diagram's warnings prefixed with
    /// `<mass case> at <altitude> m:`.
    pub warnings: Vec<String>,
}

/// Build the flight envelope of `ac` (docs/method.md §3): load factors, VC/VD, then a diagram per mass
/// case × altitude (W = mass·g0, ρ from the ISA), then the generated load cases.
///
/// Altitudes outside the ISA range of [`crate::atmosphere`] and altitudes that round to the
/// same whole metre as an earlier one are skipped with a warning.
pub fn build(ac: &Aircraft) -> Result<Envelope, EnvelopeError> {
    build_with(ac, ac.gust_method.tuned())
}

/// The envelope of [`build`] with the Pratt gusts only, whatever `gust_method` says: the
/// speeds and load factors of every diagram, for the input checks, without the 25.341(a)
/// tuned-gust search (nine tenths of the envelope's cost on Baruna-1).
pub fn build_without_tuned_gusts(ac: &Aircraft) -> Result<Envelope, EnvelopeError> {
    build_with(ac, false)
}

fn build_with(ac: &Aircraft, tuned_gusts: bool) -> Result<Envelope, EnvelopeError> {
    let mut warnings = Vec::new();
    check_inputs(ac)?;
    let cl_min_abs = negative_stall_cl(ac, &mut warnings);
    let load_factors = load_factors::load_factors(ac, &mut warnings)?;
    let speeds = speeds::cruise_dive_speeds(ac, &mut warnings)?;
    let shared = diagram::AircraftLevel { load_factors, speeds, cl_min_abs };
    let altitudes = accepted_altitudes(ac, &mut warnings)?;
    compressibility::check_mach_numbers(ac, &speeds, &altitudes, &mut warnings)?;
    for (i, m) in ac.mass_cases.iter().enumerate() {
        if ac.mass_cases[..i].iter().any(|o| o.name == m.name) {
            warnings.push(format!("mass case name {:?} repeats: case ids will repeat", m.name));
        }
    }

    let mut states = Vec::with_capacity(ac.mass_cases.len() * altitudes.len());
    for mass_case_index in 0..ac.mass_cases.len() {
        for isa in &altitudes {
            states.push(DiagramState::new(ac, &shared, mass_case_index, isa));
        }
    }
    let tuned = if tuned_gusts {
        let accepted: Vec<f64> = altitudes.iter().map(|a| a.altitude_m).collect();
        let setup = tuned_gust::DiscreteGustSetup::for_aircraft(ac, &accepted, &mut warnings);
        tuned_gust::tune_all(ac, &setup, &states)
    } else {
        vec![TunedGusts::default(); states.len()]
    };
    let diagrams: Vec<VnDiagram> = states.into_iter().zip(tuned).map(|(s, t)| VnDiagram::assemble(s, t)).collect();
    for d in &diagrams {
        for w in &d.warnings {
            warnings.push(format!("{} at {} m: {w}", d.mass_case, altitude_tag(d.altitude_m).trim_end_matches('m')));
        }
    }
    let cases = generated_cases(ac, &diagrams);
    Ok(Envelope { diagrams, cases, warnings })
}

/// |cl_min| for the negative stall curve: `-cl_min`, or 0.8 cl_max with a warning when cl_min
/// is not negative.
fn negative_stall_cl(ac: &Aircraft, warnings: &mut Vec<String>) -> f64 {
    if ac.cl_min.is_finite() && ac.cl_min < 0.0 {
        -ac.cl_min
    } else {
        let fallback = 0.8 * ac.cl_max;
        warnings.push(format!(
            "cl_min = {} is not negative: using -0.8 cl_max = {:.3} for the negative stall curve (docs/design.md §4)",
            ac.cl_min, -fallback
        ));
        fallback
    }
}

/// The ISA states of the requested altitudes (0 m when none), without those outside the ISA
/// range or repeating an earlier one to the metre (each skipped with a warning).
fn accepted_altitudes(ac: &Aircraft, warnings: &mut Vec<String>) -> Result<Vec<IsaState>, EnvelopeError> {
    let mut altitudes: Vec<IsaState> = Vec::new();
    let requested: &[f64] = if ac.altitudes_m.is_empty() {
        warnings.push("no altitude given: using 0 m".into());
        &[0.0]
    } else {
        &ac.altitudes_m
    };
    for &h in requested {
        match IsaState::at(h) {
            Err(e) => warnings.push(format!("altitude skipped: {e}")),
            Ok(isa) => {
                if altitudes.iter().any(|a| altitude_tag(a.altitude_m) == altitude_tag(h)) {
                    warnings.push(format!("altitude {h} m repeats an earlier one (to the metre): skipped"));
                } else {
                    altitudes.push(isa);
                }
            }
        }
    }
    if altitudes.is_empty() {
        return Err(EnvelopeError::NoAltitudes);
    }
    Ok(altitudes)
}

/// Inputs the formulas divide by or take roots of must be positive and finite.
fn check_inputs(ac: &Aircraft) -> Result<(), EnvelopeError> {
    if ac.mass_cases.is_empty() {
        return Err(EnvelopeError::NoMassCases);
    }
    let mut named = vec![
        ("mtow".to_string(), ac.mtow_kg),
        ("s_ref".to_string(), ac.s_ref_m2),
        ("mac".to_string(), ac.mac_m),
        ("cl_alpha".to_string(), ac.cl_alpha_per_rad),
        ("cl_max".to_string(), ac.cl_max),
    ];
    named.extend(ac.mass_cases.iter().map(|m| (format!("mass of mass case {}", m.name), m.mass_kg)));
    for (quantity, value) in named {
        if !(value.is_finite() && value > 0.0) {
            return Err(EnvelopeError::NotPositive { quantity, value });
        }
    }
    Ok(())
}
