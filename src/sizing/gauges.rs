//! Minimum gauges, and rounding a required thickness up to what can be bought or made: a
//! standard sheet gauge, or a machined plate thickness (docs/method.md §7.6).

use serde::Serialize;

use crate::model::{Aircraft, MachinedPlate};

/// Relative allowance added to a required thickness that nothing rounds (1e-12), so that
/// rounding in the margin formulas can never show a (spurious) negative margin.
pub const EXACT_THICKNESS_MARGIN: f64 = 1e-12;

/// What a sized thickness is made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Stock {
    /// Rolled sheet: the next gauge of the Gauges table.
    Sheet,
    /// Machined plate: the next machining step.
    Plate,
    /// The requirement itself (no gauges given, or above the largest gauge).
    Exact,
}

impl Stock {
    /// The name in the report and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Stock::Sheet => "sheet",
            Stock::Plate => "plate",
            Stock::Exact => "exact",
        }
    }
}

/// How one component's thickness is rounded: its sheet gauges, and for covers and webs the
/// machined-plate rule.
#[derive(Debug, Clone, Copy)]
pub struct Rounding<'a> {
    /// Standard sheet gauges, ascending (empty: no rounding of sheet).
    pub sheet_gauges_m: &'a [f64],
    /// Machined plate above a threshold (None: always sheet, the ribs).
    pub plate: Option<MachinedPlate>,
}

/// A rounded thickness.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rounded {
    /// The thickness \[m\].
    pub thickness_m: f64,
    /// What it is made of.
    pub stock: Stock,
    /// The requirement exceeds the largest sheet gauge (and is not plate): kept unrounded.
    pub gauge_exceeded: bool,
}

impl<'a> Rounding<'a> {
    /// The cover skins of `ac`: skin gauges, plate above the threshold.
    pub fn covers(ac: &'a Aircraft) -> Self {
        Rounding { sheet_gauges_m: &ac.gauges.skin_m, plate: Some(ac.plate) }
    }
    /// The spar webs of `ac`: web gauges, plate above the threshold.
    pub fn webs(ac: &'a Aircraft) -> Self {
        Rounding { sheet_gauges_m: &ac.gauges.web_m, plate: Some(ac.plate) }
    }
    /// The ribs of `ac`: sheet, the rib gauges.
    pub fn ribs(ac: &'a Aircraft) -> Self {
        Rounding { sheet_gauges_m: &ac.gauges.rib_m, plate: None }
    }

    /// Round `required_m` up: above the plate threshold to the next machining step, else to the
    /// next sheet gauge; without gauges, or above the largest, the requirement × (1 + 1e-12).
    pub fn round_up(&self, required_m: f64) -> Rounded {
        let exact = required_m * (1.0 + EXACT_THICKNESS_MARGIN);
        if let Some(plate) = self.plate.filter(|p| required_m > p.threshold_m) {
            let t = round_up_to_step(required_m, plate.step_m).max(exact);
            return Rounded { thickness_m: t, stock: Stock::Plate, gauge_exceeded: false };
        }
        if self.sheet_gauges_m.is_empty() {
            return Rounded { thickness_m: exact, stock: Stock::Exact, gauge_exceeded: false };
        }
        match round_up_to_gauge(required_m, self.sheet_gauges_m) {
            Some(t) => Rounded { thickness_m: t, stock: Stock::Sheet, gauge_exceeded: false },
            None => Rounded { thickness_m: exact, stock: Stock::Exact, gauge_exceeded: true },
        }
    }
}

/// The smallest standard gauge ≥ `t_m` (with a relative tolerance of 1e-12 so a thickness
/// that equals a gauge to rounding stays on it). Returns the thickness unchanged when `gauges`
/// is empty, and `None` when it exceeds the largest gauge.
pub fn round_up_to_gauge(t_m: f64, gauges_m: &[f64]) -> Option<f64> {
    if gauges_m.is_empty() {
        return Some(t_m);
    }
    gauges_m.iter().copied().find(|&g| g >= t_m * (1.0 - 1e-12))
}

/// The smallest multiple of `step_m` ≥ `t_m`, k = ⌈t/step (1 − 1e-12)⌉ (a thickness on a step to
/// rounding stays on it).
pub fn round_up_to_step(t_m: f64, step_m: f64) -> f64 {
    (t_m / step_m * (1.0 - 1e-12)).ceil() * step_m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounds_up_to_the_next_gauge() {
        let g = [0.5e-3, 0.8e-3, 1.0e-3, 1.6e-3];
        assert_eq!(round_up_to_gauge(0.81e-3, &g), Some(1.0e-3));
        assert_eq!(round_up_to_gauge(0.8e-3, &g), Some(0.8e-3));
        assert_eq!(round_up_to_gauge(0.8e-3 * (1.0 + 1e-14), &g), Some(0.8e-3));
        assert_eq!(round_up_to_gauge(2e-3, &g), None);
        assert_eq!(round_up_to_gauge(2e-3, &[]), Some(2e-3));
    }

    /// Sheet below the threshold, plate above: 6.01 mm of a cover is 6.1 mm plate, not the
    /// 6.35 mm (0.250 in) sheet gauge; 9.53 mm is 9.6 mm plate, not 12.7 mm (0.500 in).
    #[test]
    fn plate_above_the_threshold_sheet_below() {
        let inch = 25.4e-3;
        let g: Vec<f64> = [0.125, 0.160, 0.190, 0.250, 0.313, 0.375, 0.500].iter().map(|t| t * inch).collect();
        let r = Rounding { sheet_gauges_m: &g, plate: Some(MachinedPlate { threshold_m: 6e-3, step_m: 0.1e-3 }) };
        let close = |a: f64, b: f64| (a - b).abs() < 1e-15;
        let p = r.round_up(6.01e-3);
        assert!(close(p.thickness_m, 6.1e-3) && p.stock == Stock::Plate, "{p:?}");
        let p = r.round_up(9.53e-3);
        assert!(close(p.thickness_m, 9.6e-3) && p.stock == Stock::Plate, "{p:?}");
        // on a step it stays there (to the 1e-12 allowance)
        let p = r.round_up(6.1e-3);
        assert!((p.thickness_m - 6.1e-3).abs() < 1e-11 * 6.1e-3 && p.thickness_m >= 6.1e-3, "{p:?}");
        let s = r.round_up(4.2e-3);
        assert!(close(s.thickness_m, 0.190 * inch) && s.stock == Stock::Sheet, "{s:?}");
        // ribs: no plate, above the largest gauge the requirement, flagged
        let rib = Rounding { plate: None, ..r };
        let x = rib.round_up(14e-3);
        assert!(x.gauge_exceeded && x.stock == Stock::Exact && x.thickness_m > 14e-3);
        // no gauges: exact below the threshold, plate above
        let none = Rounding { sheet_gauges_m: &[], ..r };
        assert_eq!(none.round_up(2e-3).stock, Stock::Exact);
        assert!(close(none.round_up(7.04e-3).thickness_m, 7.1e-3));
    }
}
