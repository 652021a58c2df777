//! The loads ↔ mass iteration (`--iterate`): the wing structure mass in the loads is replaced by
//! the sized box (with its non-optimum factors) plus the declared non-structural mass, all
//! cases are recomputed and the box resized, until the wing mass changes by less than a
//! tolerance (the FERMAT loop of the background documents).

use serde::Serialize;

use crate::analysis::standard::{self, StandardResult};
use crate::error::Result;
use crate::model::{Aircraft, LoadCase};

/// Settings of the iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct IterationSettings {
    /// Converged when |m_sized − m_used|/m_sized is at most this (default 1e-4); finite and
    /// in (0, 1].
    pub tolerance: f64,
    /// At most this many sizings (default 30), 1 … [`MAX_ITERATIONS`].
    pub max_iterations: usize,
}

/// The most sizings an iteration may take.
pub const MAX_ITERATIONS: usize = 1_000;

impl IterationSettings {
    /// Refuse a tolerance that is not a finite number in (0, 1] (0 or NaN would never stop, a
    /// negative one never converge) and a number of sizings outside 1 … [`MAX_ITERATIONS`];
    /// the message names the command-line option.
    pub fn check(&self) -> Result<()> {
        if !(self.tolerance > 0.0 && self.tolerance <= 1.0) {
            return Err(crate::error::Error::Usage(format!(
                "--tolerance {}: the relative wing-mass change at which the iteration stops must be a finite number \
                 in (0, 1], e.g. 1e-4",
                self.tolerance
            )));
        }
        if !(1..=MAX_ITERATIONS).contains(&self.max_iterations) {
            return Err(crate::error::Error::Usage(format!(
                "--max-iterations {}: the number of sizings must be between 1 and {MAX_ITERATIONS}",
                self.max_iterations
            )));
        }
        Ok(())
    }
}

impl Default for IterationSettings {
    fn default() -> Self {
        IterationSettings { tolerance: 1e-4, max_iterations: 30 }
    }
}

/// One sizing of the iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct IterationStep {
    /// 1-based.
    pub iteration: usize,
    /// Wing structure mass (both wings) the loads were computed with \[kg\].
    pub wing_mass_used_kg: f64,
    /// Wing structure mass (both wings) the sizing produced: factored box + non-structural \[kg\].
    pub wing_mass_sized_kg: f64,
    /// (sized − used)/sized.
    pub relative_change: f64,
}

/// The result: the aircraft with its converged masses, the last sizing and the history.
#[derive(Debug, Clone)]
pub struct Iterated {
    /// The aircraft whose Stations `mass` is the last mass used in the loads.
    pub aircraft: Aircraft,
    /// The sizing of the last iteration.
    pub result: StandardResult,
    /// Every iteration.
    pub history: Vec<IterationStep>,
    /// Whether the tolerance was met.
    pub converged: bool,
}

/// The running structure mass the sizing `r` implies at each station [kg/m]: the factored box
/// plus the declared non-structural mass.
pub fn sized_running_mass(ac: &Aircraft, r: &StandardResult) -> Vec<f64> {
    r.sizing
        .mass
        .per_span
        .iter()
        .zip(&ac.stations)
        .map(|(m, st)| m.factored(&ac.mass_factors) + st.nonstructural_kg_per_m)
        .collect()
}

/// Both wings' mass of a running mass law \[kg\] (trapezoid, as the mass roll-up).
fn wing_mass_kg(ac: &Aircraft, m: &[f64]) -> f64 {
    let y: Vec<f64> = ac.stations.iter().map(|s| s.y_m).collect();
    2.0 * crate::sizing::mass::integrate_trapezoid(&y, |i| m[i])
}

/// Iterate sizing and loads on `ac` for `cases` until the wing mass settles: |change| ≤
/// tolerance (so an exactly repeated mass stops at once), at most `max_iterations` sizings.
/// Errors for settings that [`IterationSettings::check`] refuses.
///
/// Rounding to gauges makes the sizing a step function of the mass, so the iteration can land
/// on a cycle: the mass laws it uses repeat exactly (heavier ribs relieve the bay loads that
/// sized them, and the next sizing rounds down). A repeat is detected, and the cycle's sizing
/// with the largest sized mass is taken (the lightest mass in its loads, so the least inertia
/// relief: conservative for both the structure and its mass), with a warning; it counts as
/// converged, since no further iteration changes anything.
pub fn iterate(ac: &Aircraft, cases: &[LoadCase], settings: IterationSettings) -> Result<Iterated> {
    settings.check()?;
    let mut current = ac.clone();
    let mut history = Vec::new();
    let mut used_laws: Vec<Vec<f64>> = Vec::new();
    let mut converged = false;
    let mut result = standard::run(&current, cases.to_vec())?;
    let mut cycle_note = None;
    for k in 1..=settings.max_iterations {
        let used: Vec<f64> = current.stations.iter().map(|s| s.mass_kg_per_m).collect();
        let sized = sized_running_mass(&current, &result);
        let (m_used, m_sized) = (wing_mass_kg(&current, &used), wing_mass_kg(&current, &sized));
        let change = if m_sized > 0.0 { (m_sized - m_used) / m_sized } else { 0.0 };
        history.push(IterationStep {
            iteration: k,
            wing_mass_used_kg: m_used,
            wing_mass_sized_kg: m_sized,
            relative_change: change,
        });
        used_laws.push(used);
        if change.abs() <= settings.tolerance {
            converged = true;
            break;
        }
        if let Some(j) = used_laws.iter().position(|law| *law == sized) {
            // iterations j+1..=k repeat: take the one that sized the most
            let cycle = &history[j..];
            let best =
                (0..cycle.len()).max_by(|&a, &b| cycle[a].wing_mass_sized_kg.total_cmp(&cycle[b].wing_mass_sized_kg));
            let best = j + best.unwrap_or(0);
            for (st, m) in current.stations.iter_mut().zip(&used_laws[best]) {
                st.mass_kg_per_m = *m;
            }
            if best + 1 != k {
                result = standard::run(&current, cases.to_vec())?;
            }
            cycle_note = Some(format!(
                "mass iteration: the gauges alternate between {} sizings (iterations {}–{}, wing {:.1}–{:.1} kg); iteration {} is taken, the one that sized the most (its loads have the least inertia relief)",
                k - j,
                j + 1,
                k,
                cycle.iter().map(|h| h.wing_mass_sized_kg).fold(f64::INFINITY, f64::min),
                cycle.iter().map(|h| h.wing_mass_sized_kg).fold(0.0, f64::max),
                best + 1
            ));
            converged = true;
            break;
        }
        if k == settings.max_iterations {
            break;
        }
        for (st, m) in current.stations.iter_mut().zip(&sized) {
            st.mass_kg_per_m = *m;
        }
        result = standard::run(&current, cases.to_vec())?;
    }
    result.warnings.extend(cycle_note);
    if !converged {
        result.warnings.push(format!(
            "mass iteration did not converge in {} iterations (last change {:.2e}, tolerance {:.1e})",
            history.len(),
            history.last().map_or(0.0, |h| h.relative_change),
            settings.tolerance
        ));
    }
    Ok(Iterated { aircraft: current, result, history, converged })
}
