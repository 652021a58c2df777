//! The sizing result of one component at one station: the final thickness, what governs it,
//! and every check with its margin.

use serde::Serialize;

use crate::sizing::criteria::{Check, Criterion};
use crate::sizing::gauges::{Rounding, Stock};

/// One component (cover, web or rib) at one station.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComponentResult {
    /// Final thickness (rounded up to a sheet gauge or a machining step) \[m\].
    pub thickness_m: f64,
    /// Largest required thickness before rounding \[m\].
    pub required_m: f64,
    /// The criterion requiring the most thickness.
    pub governing: Criterion,
    /// Case of the governing criterion (None for the minimum gauge).
    pub governing_case: Option<usize>,
    /// Every criterion with its required thickness and the margin at `thickness_m`.
    pub checks: Vec<Check>,
    /// True when the required thickness exceeds the largest standard gauge (kept unrounded).
    pub gauge_exceeded: bool,
    /// Sheet, machined plate or the exact requirement.
    pub stock: Stock,
}

impl ComponentResult {
    /// Pick the governing requirement, round it up by `rounding`, then fill in every margin
    /// with `margin_at(criterion, thickness)`.
    pub fn from_requirements(
        mut checks: Vec<Check>,
        rounding: &Rounding,
        margin_at: impl Fn(Criterion, f64) -> Option<f64>,
    ) -> ComponentResult {
        // strictly larger wins: ties keep the earlier (load) criterion over the gauge
        let mut gov = 0;
        for (i, c) in checks.iter().enumerate() {
            if c.required_m > checks[gov].required_m {
                gov = i;
            }
        }
        let required_m = checks[gov].required_m;
        let rounded = rounding.round_up(required_m);
        let thickness_m = rounded.thickness_m;
        for c in checks.iter_mut() {
            c.margin = margin_at(c.criterion, thickness_m);
        }
        ComponentResult {
            thickness_m,
            required_m,
            governing: checks[gov].criterion,
            governing_case: checks[gov].case,
            checks,
            gauge_exceeded: rounded.gauge_exceeded,
            stock: rounded.stock,
        }
    }

    /// Smallest margin over the load criteria (the gauge has none), with its criterion.
    pub fn min_margin(&self) -> Option<(f64, Criterion, Option<usize>)> {
        min_margin(&self.checks)
    }
}

/// Smallest margin of a set of checks, with its criterion and case.
pub fn min_margin(checks: &[Check]) -> Option<(f64, Criterion, Option<usize>)> {
    checks.iter().filter_map(|c| c.margin.map(|m| (m, c.criterion, c.case))).min_by(|a, b| a.0.total_cmp(&b.0))
}
