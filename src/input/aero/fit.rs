//! The aero file against the planform it is applied to: its span and chords compared with
//! the stations' ([`check_fit`]), so a file that does not fit the wing (another wing, a length
//! unit left unset) is an error naming both extents instead of lift silently lost outboard of
//! the file's tip (docs/method.md §5.8).
//!
//! # Rule
//! The file's tip lies between the centre of its outermost strip and that strip's outer edge
//! (exact where the file gives widths, rebuilt otherwise). The stations' semi-span (the last
//! station) must lie in that interval widened by [`SPAN_TOLERANCE`] of the semi-span. The
//! chords are compared at the strip centres inside the stations: the median of station chord /
//! strip chord must be within [`CHORD_TOLERANCE`] of 1. For files without units (VSPAERO, AVL)
//! a mismatch is tried against the other length units, and the unit that makes both fit is
//! suggested for `aero_length_unit`.

use super::types::{AeroFormat, SpanwiseAero};
use crate::error::InputError;
use crate::input::text::file_error;

/// How far (fraction of the semi-span) the stations' tip may lie outside the file's tip interval.
pub const SPAN_TOLERANCE: f64 = 0.02;

/// How far the median chord ratio (stations / file) may be from 1.
pub const CHORD_TOLERANCE: f64 = 0.25;

/// The units a file without units may be in, with their size in metres (NIST SP 811).
const LENGTH_UNITS: [(&str, f64); 5] = [("m", 1.0), ("mm", 0.001), ("cm", 0.01), ("in", 0.0254), ("ft", 0.3048)];

/// What [`check_fit`] measured, for the report of an aero file that fits.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    /// Centre of the outermost strip \[m\].
    pub last_centre_m: f64,
    /// Outer edge of the outermost strip \[m\].
    pub tip_edge_m: f64,
    /// The stations' semi-span (last station y) \[m\].
    pub semi_span_m: f64,
    /// Median of station chord / strip chord at the strip centres (None: no strip inside).
    pub chord_ratio: Option<f64>,
}

impl Fit {
    /// `file tip 6.345 … 6.484 m (outermost strip centre … edge), stations' tip 6.345 m; chords
    /// (stations/file) median 1.000`.
    pub fn describe(&self) -> String {
        format!(
            "file tip {:.4} … {:.4} m (outermost strip centre … edge), stations' tip {:.4} m{}",
            self.last_centre_m,
            self.tip_edge_m,
            self.semi_span_m,
            self.chord_ratio.map(|r| format!("; chords (stations/file) median {r:.3}")).unwrap_or_default()
        )
    }

    /// The tip edge to map the file with: the stations' tip when it lies outboard of the
    /// outermost strip centre (the file fits: its tip is the wing's), else the file's edge.
    pub fn tip_edge_for_mapping_m(&self) -> f64 {
        if self.semi_span_m > self.last_centre_m {
            self.semi_span_m
        } else {
            self.tip_edge_m
        }
    }

    /// Whether the tips agree (rule of the module doc).
    fn span_fits(&self) -> bool {
        let tol = SPAN_TOLERANCE * self.semi_span_m;
        self.semi_span_m >= self.last_centre_m - tol && self.semi_span_m <= self.tip_edge_m + tol
    }

    /// Whether the chords agree.
    fn chords_fit(&self) -> bool {
        self.chord_ratio.is_none_or(|r| (r - 1.0).abs() <= CHORD_TOLERANCE)
    }

    /// The same comparison with the file's lengths scaled by `factor`.
    fn scaled(&self, factor: f64) -> Fit {
        Fit {
            last_centre_m: self.last_centre_m * factor,
            tip_edge_m: self.tip_edge_m * factor,
            semi_span_m: self.semi_span_m,
            chord_ratio: self.chord_ratio.map(|r| r / factor),
        }
    }
}

/// Compare `aero` (its lengths already scaled by `length_unit_m`, the metres per file unit it
/// was read with) with the stations at `station_y_m` of chords `station_chord_m` (module doc).
/// An error names both extents, what the mismatch would cost, and for a file without units the
/// unit that fits, if one does.
pub fn check_fit(
    aero: &SpanwiseAero,
    station_y_m: &[f64],
    station_chord_m: &[f64],
    length_unit_m: f64,
) -> Result<Fit, InputError> {
    let fit = measure(aero, station_y_m, station_chord_m);
    if fit.span_fits() && fit.chords_fit() {
        return Ok(fit);
    }
    let has_units = aero.format == AeroFormat::Xflr5OpPoint;
    let what = if fit.span_fits() {
        format!(
            "its chords are not the wing's: the stations' chords are {:.3} times the file's at the strip centres \
             (median; expected 1 within {:.0} %)",
            fit.chord_ratio.unwrap_or(f64::NAN),
            100.0 * CHORD_TOLERANCE
        )
    } else {
        let lost = if fit.semi_span_m > fit.tip_edge_m {
            format!(
                "; the stations outboard of y = {:.4} m would get no lift ({:.1} % of the semi-span)",
                fit.tip_edge_m,
                100.0 * (1.0 - fit.tip_edge_m / fit.semi_span_m)
            )
        } else {
            format!("; the file's lift outboard of y = {:.4} m would be dropped", fit.semi_span_m)
        };
        format!(
            "its span does not fit the wing: the file's tip lies at y = {:.4} … {:.4} m (outermost strip centre … \
             its outer edge, in {}), the Stations planform ends at y = {:.4} m (expected within {:.0} % of the \
             semi-span){lost}",
            fit.last_centre_m,
            fit.tip_edge_m,
            unit_name(length_unit_m),
            fit.semi_span_m,
            100.0 * SPAN_TOLERANCE
        )
    };
    let e = file_error(&aero.file, format!("the aero file does not fit the Stations planform: {what}"));
    Err(match (has_units, suggest_unit(&fit, length_unit_m)) {
        (false, Some((unit, scaled))) => e.with_hint(format!(
            "the file's lengths look like {unit}: set aero_length_unit = {unit} (or --length-unit {unit}); \
             then {}",
            scaled.describe()
        )),
        (false, None) => e.with_hint(
            "check that the file is an analysis of this wing, and its length unit (aero_length_unit, --length-unit)",
        ),
        (true, _) => e.with_hint("XFLR5 writes metres: check that the file is an analysis of this wing"),
    })
}

/// The tip interval and the median chord ratio of `aero` against the stations.
fn measure(aero: &SpanwiseAero, station_y_m: &[f64], station_chord_m: &[f64]) -> Fit {
    let semi = station_y_m.last().copied().unwrap_or(0.0);
    let root = station_y_m.first().copied().unwrap_or(0.0);
    let mut ratios: Vec<f64> = aero
        .strips
        .iter()
        .filter(|s| s.y_m >= root && s.y_m <= semi && s.chord_m > 0.0)
        .map(|s| interpolate(station_y_m, station_chord_m, s.y_m) / s.chord_m)
        .filter(|r| r.is_finite())
        .collect();
    ratios.sort_by(f64::total_cmp);
    let chord_ratio = (!ratios.is_empty()).then(|| {
        let n = ratios.len();
        let mid = |k: usize| ratios.get(k).copied().unwrap_or(f64::NAN);
        if n % 2 == 1 {
            mid(n / 2)
        } else {
            0.5 * (mid(n / 2 - 1) + mid(n / 2))
        }
    });
    Fit {
        last_centre_m: aero.strips.last().map(|s| s.y_m).unwrap_or(0.0),
        tip_edge_m: aero.tip_edge_m(),
        semi_span_m: semi,
        chord_ratio,
    }
}

/// The unit (other than the one read with) under which the file fits, and the fit then.
fn suggest_unit(fit: &Fit, length_unit_m: f64) -> Option<(&'static str, Fit)> {
    LENGTH_UNITS
        .iter()
        .filter(|(_, m)| (m / length_unit_m - 1.0).abs() > 1e-9)
        .map(|&(name, m)| (name, fit.scaled(m / length_unit_m)))
        .find(|(_, f)| f.span_fits() && f.chords_fit())
}

/// The name of a length unit of [`LENGTH_UNITS`], or its size.
fn unit_name(length_unit_m: f64) -> String {
    match LENGTH_UNITS.iter().find(|(_, m)| (m / length_unit_m - 1.0).abs() <= 1e-9) {
        Some((name, _)) => format!("file units taken as {name}"),
        None => format!("file units of {length_unit_m} m"),
    }
}

/// Piecewise-linear interpolation of `v` at `x` (ascending `xs`), held at the ends.
pub(crate) fn interpolate(xs: &[f64], v: &[f64], x: f64) -> f64 {
    let i = xs.partition_point(|&a| a <= x);
    match (i.checked_sub(1).and_then(|k| xs.get(k).zip(v.get(k))), xs.get(i).zip(v.get(i))) {
        (Some((xa, va)), Some((xb, vb))) if xb > xa => va + (vb - va) * (x - xa) / (xb - xa),
        (Some((_, va)), _) => *va,
        (None, Some((_, vb))) => *vb,
        (None, None) => f64::NAN,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_and_unit_names() {
        assert_eq!(interpolate(&[0.0, 2.0], &[1.0, 3.0], 1.0), 2.0);
        assert_eq!(interpolate(&[0.0, 2.0], &[1.0, 3.0], 5.0), 3.0);
        assert_eq!(interpolate(&[0.0, 2.0], &[1.0, 3.0], -1.0), 1.0);
        assert_eq!(unit_name(0.3048), "file units taken as ft");
        // a file in feet read as metres is 1/0.3048 too long: feet is the unit that fits
        let f = Fit { last_centre_m: 32.0, tip_edge_m: 32.9, semi_span_m: 10.0, chord_ratio: Some(0.3048) };
        assert!(!f.span_fits() && !f.chords_fit());
        assert_eq!(suggest_unit(&f, 1.0).map(|(u, _)| u), Some("ft"));
    }
}
