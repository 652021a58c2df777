//! Mapping strip loads onto planform stations: the span loading cl·c (and cm) interpolated at
//! the model's stations ([`map_to_stations`]), the tip rule between the last strip centre and
//! the tip edge ([`TipRule`]), and the strip-sum / trapezoid integrals that show what the
//! station spacing kept.

use super::types::SpanwiseAero;
use crate::error::InputError;
use crate::input::text::file_error;

/// How the running load is continued from the outermost strip centre to the tip edge (the
/// outer edge of the outermost strip).
///
/// The default is [`TipRule::Hold`]. A strip's `cl·c` is its average loading over its width,
/// and the strip sum is how VSPAERO, AVL and XFLR5 integrate their own CL; holding the value
/// over the outer half of the last strip keeps that lift, and puts it slightly outboard of the
/// true distribution (whose circulation falls to zero at a free tip within that half strip),
/// so root bending is over- rather than under-estimated. The half strip is narrow for the
/// cosine/sine spacings these programs use (DA62 sample: 0.14 m of 6.48 m). Taking the load
/// linearly to zero instead ([`TipRule::ToZeroAtTipEdge`], the lifting-line tip condition
/// Γ(b/2) = 0) drops ½·lₙ·wₙ/2: 0.5 % of the half-wing lift on the DA62 sample, 0.6 % on the
/// AVL Hershey wing and 2.9 % on the 5-strip jarc wing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TipRule {
    /// Held at the outermost centre's value up to the tip edge, zero beyond. The default.
    #[default]
    Hold,
    /// Linear from the outermost centre to zero at the tip edge (Kutta–Joukowski l = ρVΓ with
    /// Γ = 0 at a free tip, Anderson, Fundamentals of Aerodynamics §5.3).
    ToZeroAtTipEdge,
}

/// Strip loads mapped onto planform stations ([`map_to_stations`]).
#[derive(Debug, Clone, PartialEq)]
pub struct StationAero {
    /// Station positions \[m\], as given.
    pub y_m: Vec<f64>,
    /// Span loading cl·c at each station \[m\].
    pub cl_c_m: Vec<f64>,
    /// Section cm at each station (same reference as the strips), when the strips have one.
    pub cm: Option<Vec<f64>>,
    /// Before: the strip sum Σ cl·c·Δy over the half wing \[m²\].
    pub strips_integral_m2: f64,
    /// After: the trapezoid Σ ½(lᵢ + lᵢ₊₁)(yᵢ₊₁ − yᵢ) on the stations \[m²\].
    pub stations_integral_m2: f64,
    /// Outer edge of the outermost strip, where [`TipRule::ToZeroAtTipEdge`] puts zero \[m\].
    pub tip_edge_m: f64,
}

impl StationAero {
    /// (after − before)/before: what the mapping changed in the half-wing lift.
    pub fn relative_change(&self) -> f64 {
        if self.strips_integral_m2 == 0.0 {
            0.0
        } else {
            (self.stations_integral_m2 - self.strips_integral_m2) / self.strips_integral_m2
        }
    }
    /// Section cl at each station for the given station chords, `cl = (cl·c)/c` (None where
    /// the chord is not > 0).
    pub fn cl_for_chords(&self, chord_m: &[f64]) -> Vec<Option<f64>> {
        self.cl_c_m.iter().zip(chord_m).map(|(&l, &c)| (c > 0.0).then(|| l / c)).collect()
    }
}

/// Interpolate the strip loads of `aero` onto stations at `station_y_m` (root first, strictly
/// increasing, ≥ 0).
///
/// Rule: the span loading l/q = cl·c is linear in y between strip centres. Inboard of the
/// innermost centre it is held constant to y = 0 (the root strip's average loading, carried
/// to the centreline where VSPAERO, XFLR5 and AVL models continue the wing). Outboard of the
/// outermost centre it follows `tip` ([`TipRule`]; default: held to the tip edge); beyond the
/// tip edge it is zero. `cm` is linear between centres and held at both ends. The result gives the
/// half-wing integral before (strip sum) and after (trapezoid on the stations), so a user can
/// see what the station spacing kept: the trapezoid converges to the integral of the
/// interpolant, which differs from the strip sum by the interpolation error only.
pub fn map_to_stations(aero: &SpanwiseAero, station_y_m: &[f64], tip: TipRule) -> Result<StationAero, InputError> {
    map_to_stations_to_tip(aero, station_y_m, tip, aero.tip_edge_m())
}

/// [`map_to_stations`] with the tip edge at `tip_edge_m` instead of the outermost strip's
/// rebuilt outer edge: where the file fits the planform ([`super::check_fit`]) and the
/// planform's tip lies outboard of the outermost strip centre, the tip is the planform's, so
/// a last station a few parts per million beyond a rebuilt edge does not drop the outer half
/// interval's lift (docs/method.md §5.8).
pub fn map_to_stations_to_tip(
    aero: &SpanwiseAero,
    station_y_m: &[f64],
    tip: TipRule,
    tip_edge_m: f64,
) -> Result<StationAero, InputError> {
    check_stations(aero, station_y_m)?;
    let tip_edge = tip_edge_m;
    let mut knots: Vec<(f64, f64)> = aero.strips.iter().map(|s| (s.y_m, s.cl_c_m())).collect();
    let last_value = knots.last().map(|k| k.1).unwrap_or(0.0);
    let last_y = knots.last().map(|k| k.0).unwrap_or(0.0);
    let tail = match tip {
        TipRule::ToZeroAtTipEdge => 0.0,
        TipRule::Hold => last_value,
    };
    if tip_edge > last_y {
        knots.push((tip_edge, tail));
    }
    let cl_c: Vec<f64> =
        station_y_m.iter().map(|&y| if y > tip_edge { 0.0 } else { interpolate_held(&knots, y) }).collect();
    let cm = if aero.strips.iter().all(|s| s.cm.is_some()) {
        let cm_knots: Vec<(f64, f64)> = aero.strips.iter().map(|s| (s.y_m, s.cm.unwrap_or(0.0))).collect();
        Some(station_y_m.iter().map(|&y| interpolate_held(&cm_knots, y)).collect())
    } else {
        None
    };
    let stations_integral = trapezoid(station_y_m, &cl_c);
    Ok(StationAero {
        y_m: station_y_m.to_vec(),
        cl_c_m: cl_c,
        cm,
        strips_integral_m2: aero.cl_c_integral_m2(),
        stations_integral_m2: stations_integral,
        tip_edge_m: tip_edge,
    })
}

/// The strips and stations [`map_to_stations`] can map: some strips; stations finite, ≥ 0 and
/// strictly increasing.
fn check_stations(aero: &SpanwiseAero, station_y_m: &[f64]) -> Result<(), InputError> {
    let file = aero.file.as_str();
    if aero.strips.is_empty() {
        return Err(file_error(file, "no strips to map onto stations"));
    }
    if let Some(&y) = station_y_m.iter().find(|y| !y.is_finite() || **y < 0.0) {
        return Err(file_error(file, format!("station y must be ≥ 0 (starboard half wing), found {y} m")));
    }
    for (i, pair) in station_y_m.windows(2).enumerate() {
        if let [a, b] = pair {
            if b <= a {
                return Err(file_error(
                    file,
                    format!(
                        "station y values must increase from root to tip: station {} has y = {b} m after y = {a} m",
                        i + 2
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// Piecewise-linear interpolation through `knots` (ascending x), held constant outside.
fn interpolate_held(knots: &[(f64, f64)], x: f64) -> f64 {
    let (Some(&(x0, v0)), Some(&(xn, vn))) = (knots.first(), knots.last()) else {
        return 0.0;
    };
    if x <= x0 {
        return v0;
    }
    if x >= xn {
        return vn;
    }
    for pair in knots.windows(2) {
        if let [(xa, va), (xb, vb)] = pair {
            if x <= *xb {
                let span = xb - xa;
                return if span > 0.0 { va + (vb - va) * (x - xa) / span } else { *vb };
            }
        }
    }
    vn
}

/// Trapezoid rule Σ ½(fᵢ + fᵢ₊₁)(xᵢ₊₁ − xᵢ).
pub fn trapezoid(x: &[f64], f: &[f64]) -> f64 {
    x.windows(2)
        .zip(f.windows(2))
        .map(|(xs, fs)| match (xs, fs) {
            ([xa, xb], [fa, fb]) => 0.5 * (fa + fb) * (xb - xa),
            _ => 0.0,
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::aero::types::{AeroFormat, CmReference, HalfWing, Strip, WidthOrigin};

    #[test]
    fn mapping_holds_root_and_goes_to_zero_at_tip() {
        let strips = vec![
            Strip { y_m: 0.5, chord_m: 1.0, cl: 1.0, cm: Some(0.1), cz: None, width_m: 1.0, source_line: 1 },
            Strip { y_m: 1.5, chord_m: 1.0, cl: 0.5, cm: Some(0.2), cz: None, width_m: 1.0, source_line: 2 },
        ];
        let aero = SpanwiseAero {
            format: AeroFormat::AvlStripForces,
            file: "t".into(),
            case_description: String::new(),
            surface_description: String::new(),
            half: HalfWing::Starboard,
            q_pa: None,
            speed_mps: None,
            alpha_deg: None,
            mach: None,
            beta_deg: None,
            mass_kg: None,
            reference_area_m2: Some(4.0),
            reference_chord_m: None,
            reference_span_m: None,
            strips,
            width_origin: WidthOrigin::File,
            cm_reference: Some(CmReference::QuarterChord),
            file_totals: None,
        };
        assert_eq!(aero.cl_c_integral_m2(), 1.5);
        assert_eq!(aero.cl_from_strips(), Some(0.75));
        let m = map_to_stations(&aero, &[0.0, 0.5, 1.0, 1.5, 2.0, 2.5], TipRule::ToZeroAtTipEdge).unwrap();
        assert_eq!(m.cl_c_m, vec![1.0, 1.0, 0.75, 0.5, 0.0, 0.0]);
        assert_eq!(m.cm.as_deref(), Some(&[0.1, 0.1, 0.15000000000000002, 0.2, 0.2, 0.2][..]));
        // 0.5 + 0.4375 + 0.3125 + 0.125 = 1.375 (the tip quarter-strip triangle loses 0.125).
        assert!((m.stations_integral_m2 - 1.375).abs() < 1e-12);
        let h = map_to_stations(&aero, &[0.0, 1.5, 2.0], TipRule::Hold).unwrap();
        assert_eq!(h.cl_c_m, vec![1.0, 0.5, 0.5]);
        assert!(map_to_stations(&aero, &[0.0, 1.0, 1.0], TipRule::Hold).is_err());
        assert!(map_to_stations(&aero, &[-1.0, 1.0], TipRule::Hold).is_err());
    }
}
