//! The masses of OpenVSP and CAD exports placed on the wing: every item ([`MassItem`], from a
//! Mass Properties report, an OnShape bill of materials or mass-properties JSON) either becomes
//! a point mass on the starboard half (engines, stores), goes into the wing structure spread
//! over the stations, or is listed as not carried by the wing, with the reason
//! ([`place_masses`]).
//!
//! # Rules
//! - Wing structure (an item tagged so): the half-wing mass is spread over the stations as
//!   m'(y) = M_half·w(y)/∫w dy, with w = t_c·c² (a solid section's area per unit span: how
//!   OpenVSP's Mass Properties computes a solid wing, density × volume) or w = c (a built-up
//!   structure's skin area per unit span, OnShape parts), ∫ by the trapezoid on the stations, so
//!   the trapezoid of the mass column gives M_half exactly (docs/method.md §5.1 integrates the
//!   running mass piecewise linearly). M_half is half the item's mass when it holds both halves
//!   (its CG on the centreline, or a BOM of the whole aircraft), else the item's mass.
//! - Other items with a position: at y > tol on the stations' span, a point mass at the
//!   item's (x, y); at y < −tol, the port copy of a starboard item (left out); within tol of
//!   the centreline, carried by the fuselage, not the wing, unless the item is known to be a
//!   mirrored pair off the centreline (`mirror_y`), whose half is then placed at that y; beyond
//!   the tip or inboard of the root, not on the wing. tol is 0.1 % of the semi-span.
//! - Items without a position are listed with their total mass.

/// A station of the wing the masses are placed on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpanStation {
    /// Spanwise position \[m\].
    pub y_m: f64,
    /// Chord \[m\].
    pub chord_m: f64,
    /// Thickness ratio [-] (NaN when unknown: then [`SpanShape::SectionArea`] takes it as 1).
    pub t_c: f64,
}

/// How a wing-structure mass is spread along the span.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpanShape {
    /// ∝ t_c·c² (solid sections, OpenVSP Mass Properties).
    SectionArea,
    /// ∝ c (built-up structure, CAD parts).
    Chord,
}

/// One mass from an export, SI, in the aircraft axes.
#[derive(Debug, Clone, PartialEq)]
pub struct MassItem {
    /// Name as the export gives it.
    pub name: String,
    /// Mass of all the instances the row stands for \[kg\].
    pub mass_kg: f64,
    /// Centre of gravity \[m\], when the export gives one.
    pub cg_m: Option<[f64; 3]>,
    /// Inertia about the CG `Ixx, Iyy, Izz, Ixy, Ixz, Iyz` \[kg m²\], when given.
    pub inertia_kgm2: Option<[f64; 6]>,
    /// Part of the wing structure (tagged by name or by the caller).
    pub wing_structure: bool,
    /// The item holds both halves of the aircraft (a mirrored component, a whole-aircraft BOM).
    pub both_halves: bool,
    /// For a mirrored pair whose CG is on the centreline: the y of its starboard half \[m\].
    pub mirror_y_m: Option<f64>,
    /// Where it came from: `file:line` or `file: sheet row`.
    pub source: String,
}

/// A point mass for the PointMasses sheet.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedMass {
    /// Name.
    pub name: String,
    /// Spanwise position \[m\].
    pub y_m: f64,
    /// Chordwise position, aft positive \[m\].
    pub x_m: f64,
    /// Height \[m\] (not used by the sizing).
    pub z_m: f64,
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Inertia about its CG `Ixx, Iyy, Izz, Ixy, Ixz, Iyz` \[kg m²\]; Iyy becomes the PointMasses `pitch_inertia`.
    pub inertia_kgm2: Option<[f64; 6]>,
    /// How it was placed, and from where.
    pub note: String,
}

/// What [`place_masses`] did with every item.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MassPlacement {
    /// Point masses on the starboard half.
    pub point_masses: Vec<PlacedMass>,
    /// The wing structure's half-wing mass \[kg\] and its items.
    pub wing_half_kg: f64,
    /// Names of the wing-structure items.
    pub wing_items: Vec<String>,
    /// Running mass at each station \[kg/m\] (empty when there is no wing structure).
    pub mass_per_m: Vec<f64>,
    /// Items not placed on the wing, with the reason.
    pub not_placed: Vec<String>,
}

/// Place `items` on the wing of `stations` (module doc).
pub fn place_masses(items: &[MassItem], stations: &[SpanStation], shape: SpanShape) -> MassPlacement {
    let (root, tip) = (stations.first().map_or(0.0, |s| s.y_m), stations.last().map_or(0.0, |s| s.y_m));
    let tol = 1e-3 * tip.abs().max(1e-9);
    let mut out = MassPlacement::default();
    for it in items {
        if it.wing_structure {
            out.wing_half_kg += if it.both_halves { 0.5 * it.mass_kg } else { it.mass_kg };
            out.wing_items.push(it.name.clone());
            continue;
        }
        let Some([x, y, z]) = it.cg_m else {
            out.not_placed
                .push(format!("{} ({}, {:.6} kg): no position in the export", it.name, it.source, it.mass_kg));
            continue;
        };
        let (y, mass, how) = match it.mirror_y_m {
            Some(my) if y.abs() <= tol && my.abs() > tol => {
                (my.abs(), 0.5 * it.mass_kg, "half of a mirrored pair, at its component's y")
            }
            _ => (y, it.mass_kg, "at its centre of gravity"),
        };
        let why_not = if y.abs() <= tol {
            Some("on the centreline: carried by the fuselage, not the wing".to_string())
        } else if y < 0.0 {
            Some("on the port side: the mirror of a starboard item".to_string())
        } else if y > tip + tol || y < root - tol {
            Some(format!("at y = {y:.4} m, off the stations ({root:.4} … {tip:.4} m)"))
        } else {
            None
        };
        match why_not {
            Some(w) => out.not_placed.push(format!("{} ({}, {:.6} kg): {w}", it.name, it.source, it.mass_kg)),
            None => out.point_masses.push(PlacedMass {
                name: it.name.clone(),
                y_m: y.clamp(root, tip),
                x_m: x,
                z_m: z,
                mass_kg: mass,
                inertia_kgm2: it.inertia_kgm2,
                note: format!("{how} ({})", it.source),
            }),
        }
    }
    if out.wing_half_kg > 0.0 {
        out.mass_per_m = spread(out.wing_half_kg, stations, shape);
    }
    out
}

/// m'(y) = M·w(y)/∫w dy at the stations (module doc); zeros when ∫w dy is not > 0.
fn spread(half_kg: f64, stations: &[SpanStation], shape: SpanShape) -> Vec<f64> {
    let w: Vec<f64> = stations
        .iter()
        .map(|s| match shape {
            SpanShape::SectionArea => thickness_ratio(s) * s.chord_m * s.chord_m,
            SpanShape::Chord => s.chord_m,
        })
        .collect();
    let integral: f64 = stations
        .windows(2)
        .zip(w.windows(2))
        .map(|(s, w)| match (s, w) {
            ([a, b], [wa, wb]) => 0.5 * (wa + wb) * (b.y_m - a.y_m),
            _ => 0.0,
        })
        .sum();
    if !(integral > 0.0) {
        return vec![0.0; stations.len()];
    }
    w.iter().map(|wi| half_kg * wi / integral).collect()
}

/// The station's thickness ratio, 1 when unknown (then w = c²).
fn thickness_ratio(s: &SpanStation) -> f64 {
    if s.t_c.is_finite() {
        s.t_c
    } else {
        1.0
    }
}

/// The default names of wing-structure parts: a part whose name holds one of these words
/// (case-insensitive) is wing structure.
pub const WING_PART_WORDS: [&str; 6] = ["rib", "spar", "skin", "stringer", "web", "wingbox"];

/// Whether `name` holds one of `words` (case-insensitive, as a whole word or a word's start:
/// `Rib 3`, `front_spar`, `Skins-upper`).
pub fn is_wing_part(name: &str, words: &[String]) -> bool {
    let lower = name.to_lowercase();
    let tokens: Vec<&str> = lower.split(|c: char| !c.is_alphanumeric()).filter(|t| !t.is_empty()).collect();
    words.iter().any(|w| {
        let w = w.trim().to_lowercase();
        !w.is_empty() && tokens.iter().any(|t| t.starts_with(&w) && t.len() <= w.len() + 2)
    })
}
