//! A wing of an OpenVSP model as a Stations planform: the section breaks placed as OpenVSP
//! places them, transformed to the aircraft axes, and refined spanwise ([`wing_planform`]).
//!
//! # Geometry (OpenVSP 3.50.5 `WingGeom::UpdateSurf`, `CalcTanSweepAt`, `GeomXForm::ComposeModelMatrix`)
//! Section 0 is the root: its leading edge at the wing origin, its chord its `Tip_Chord`.
//! Section i ≥ 1 (span b, root chord c_r, tip chord c_t, sweep Λ at chord fraction s,
//! dihedral Γ) moves the leading edge by
//!
//! ```text
//! Δy = b·cos Γ,   Δz = b·sin Γ,   Δx = b·tan Λ_LE,   tan Λ_LE = tan Λ + s·(c_r − c_t)/b
//! ```
//!
//! (`CalcTanSweepAt` at the leading edge with the section's aspect ratio 2b/(c_r + c_t) and taper
//! c_t/c_r); Γ and the twist are absolute unless `RelativeDihedralFlag`/`RelativeTwistFlag`
//! (then summed from section 1). The chord at break i is section i's `Tip_Chord`; each
//! section's `Root_Chord` must equal the chord before it (OpenVSP's `MatchWingSections`). A
//! component's placement is `p_world = L + Rx·Ry·Rz·(p − C)` with L the absolute
//! `X/Y/Z_Location`, the rotations `X/Y/Z_Rotation` and C = (`Origin`·root chord, 0, 0).
//! Stations are in the aircraft axes: y the spanwise position of the leading edge (a dihedral
//! or a rolled wing shortens it), x_le its x, the chord the section chord, t_c the curve's
//! `ThickChord`; twist is reported, not applied to x_le (the planform is the untwisted one).
//! The model's own `TotalSpan` (= 2·Σb for a mirrored wing) and `TotalArea` (= 2·Σ b·(c_r+c_t)/2)
//! are returned for checking.

use super::vsp3::{Vsp3Geom, Vsp3Model, Vsp3Section};
use crate::error::InputError;
use crate::input::aero::surfaces::{choose_main_wing, Candidate};
use crate::input::aero::SurfaceSelector;
use crate::input::text::{file_error, line_error};

/// How finely to divide the sections between the breaks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Refinement {
    /// This many intervals in every section (1: the breaks only).
    PerSection(usize),
    /// Intervals no longer than this fraction of the semi-span (at least one per section).
    MaxSpacing(f64),
}

impl Default for Refinement {
    /// Intervals of at most 5 % of the semi-span.
    fn default() -> Self {
        Refinement::MaxSpacing(0.05)
    }
}

/// One station of the planform, in the aircraft axes, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanformStation {
    /// Spanwise position of the leading edge \[m\].
    pub y_m: f64,
    /// Chord \[m\].
    pub chord_m: f64,
    /// Leading-edge x \[m\].
    pub x_le_m: f64,
    /// Leading-edge z \[m\].
    pub z_le_m: f64,
    /// Thickness ratio of the section curve [-].
    pub t_c: f64,
    /// Twist \[deg\].
    pub twist_deg: f64,
    /// The section (1-based) it lies in; 0 for the root.
    pub section: usize,
    /// True at a section break.
    pub is_break: bool,
}

/// A wing as a planform, and what the model itself says about it.
#[derive(Debug, Clone, PartialEq)]
pub struct WingPlanform {
    /// The component's name.
    pub name: String,
    /// The stations, root first (strictly increasing y).
    pub stations: Vec<PlanformStation>,
    /// The section curves, root first (`NACA 4-series`, `file airfoil 'NACA 63A012'`).
    pub curves: Vec<String>,
    /// The model holds both halves (XZ symmetry).
    pub mirrored: bool,
    /// Σ of the section spans, both halves when mirrored \[m\]: OpenVSP's `TotalSpan`.
    pub sum_span_m: f64,
    /// Σ of the section areas b·(c_r + c_t)/2, both halves when mirrored \[m²\]: `TotalArea`.
    pub sum_area_m2: f64,
    /// The model's `TotalSpan` and `TotalArea` (scaled like the lengths), when it has them.
    pub model_total_span_m: Option<f64>,
    /// `TotalArea` \[m²\].
    pub model_total_area_m2: Option<f64>,
    /// `TotalProjectedSpan` \[m\] (the spans times cos Γ, before the component's rotation).
    pub model_projected_span_m: Option<f64>,
    /// Half-wing area in the aircraft axes, ∫ c dy by the trapezoid over the stations \[m²\].
    pub half_area_m2: f64,
    /// What was read and how the wing was chosen, for messages.
    pub description: String,
}

/// The wing `selector` names in `model` (lengths × `length_unit_m`) as a planform refined by
/// `refine`. [`SurfaceSelector::MainWing`] takes the largest mirrored wing that does not stand
/// vertical; `Number(k)` the k-th wing component; `Name` the component of that name.
pub fn wing_planform(
    model: &Vsp3Model,
    selector: &SurfaceSelector,
    length_unit_m: f64,
    refine: Refinement,
) -> Result<WingPlanform, InputError> {
    let file = model.file.as_str();
    let wings: Vec<&Vsp3Geom> = model.geoms.iter().filter(|g| g.is_wing()).collect();
    if wings.is_empty() {
        let found: Vec<String> = model.geoms.iter().map(|g| format!("{} '{}'", g.type_name, g.name)).collect();
        return Err(file_error(file, format!("no wing in the model (components: {})", found.join(", "))));
    }
    let (k, why) = choose_wing(model, &wings, selector, length_unit_m)?;
    let g = wings.get(k).ok_or_else(|| file_error(file, "no such wing"))?;
    let breaks = world_breaks(file, g, length_unit_m)?;
    let breaks = starboard(file, g, breaks)?;
    let stations = refined(&breaks, refine);
    let half_area_m2 = trapezoid_area(&stations);
    let factor = if g.mirrored_in_y() { 2.0 } else { 1.0 };
    let scale = g.xform("Scale", 1.0) / g.xform("Last_Scale", 1.0) * length_unit_m;
    let (sum_span, sum_area) = section_sums(g, length_unit_m);
    let p = WingPlanform {
        name: g.name.clone(),
        curves: g.sections.iter().map(Vsp3Section::curve_description).collect(),
        mirrored: g.mirrored_in_y(),
        sum_span_m: factor * sum_span,
        sum_area_m2: factor * sum_area,
        model_total_span_m: g.wing_parm("TotalSpan").map(|v| v * scale),
        model_total_area_m2: g.wing_parm("TotalArea").map(|v| v * scale * scale),
        model_projected_span_m: g.wing_parm("TotalProjectedSpan").map(|v| v * scale),
        half_area_m2,
        description: String::new(),
        stations,
    };
    let description = describe(&p, g, k, wings.len(), length_unit_m, &why);
    Ok(WingPlanform { description, ..p })
}

/// The index (into `wings`) of the wing `selector` names, and how it was chosen.
fn choose_wing(
    model: &Vsp3Model,
    wings: &[&Vsp3Geom],
    selector: &SurfaceSelector,
    length_unit_m: f64,
) -> Result<(usize, String), InputError> {
    let file = model.file.as_str();
    let list = || {
        wings
            .iter()
            .enumerate()
            .map(|(i, g)| format!("{} '{}' (line {})", i + 1, g.name, g.line))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let main_of = |idx: Vec<usize>| -> Result<(usize, String), InputError> {
        let candidates: Vec<Candidate> =
            idx.iter().filter_map(|&i| wings.get(i)).map(|g| candidate(file, g, length_unit_m)).collect();
        let (j, why) = choose_main_wing(file, &candidates)?;
        Ok((idx.get(j).copied().unwrap_or(0), why))
    };
    match selector {
        SurfaceSelector::MainWing => main_of((0..wings.len()).collect()),
        SurfaceSelector::First => Ok((0, String::new())),
        SurfaceSelector::Number(n) => {
            match usize::try_from(*n).ok().and_then(|n| n.checked_sub(1)).filter(|&i| i < wings.len()) {
                Some(i) => Ok((i, String::new())),
                None => Err(file_error(file, format!("no wing {n}: the model's wings are {}", list()))),
            }
        }
        SurfaceSelector::Name(name) => {
            let idx: Vec<usize> = (0..wings.len())
                .filter(|&i| wings.get(i).is_some_and(|g| g.name.trim().eq_ignore_ascii_case(name.trim())))
                .collect();
            match idx.len() {
                0 => Err(file_error(file, format!("no wing named '{name}': the model's wings are {}", list()))),
                1 => Ok((idx.first().copied().unwrap_or(0), String::new())),
                _ => main_of(idx),
            }
        }
    }
}

/// How the main-wing choice sees a wing component: projected area, symmetry, and whether its
/// section breaks rise more in z than they run in y.
fn candidate(file: &str, g: &Vsp3Geom, length_unit_m: f64) -> Candidate {
    let label = format!("wing '{}' (line {})", g.name, g.line);
    let breaks = world_breaks(file, g, length_unit_m).unwrap_or_default();
    let ys: Vec<f64> = breaks.iter().map(|b| b.y_m).collect();
    let zs: Vec<f64> = breaks.iter().map(|b| b.z_le_m).collect();
    let spread = |v: &[f64]| {
        v.iter().copied().fold(f64::NEG_INFINITY, f64::max) - v.iter().copied().fold(f64::INFINITY, f64::min)
    };
    let (dy, dz) = (spread(&ys), spread(&zs));
    let vertical =
        (breaks.len() >= 2 && dz > dy).then(|| format!("its sections rise {dz:.4} m in z and run {dy:.4} m in y"));
    let area: f64 = breaks
        .windows(2)
        .map(|w| match w {
            [a, b] => 0.5 * (a.chord_m + b.chord_m) * (b.y_m - a.y_m).abs(),
            _ => 0.0,
        })
        .sum();
    Candidate {
        label,
        name: g.name.clone(),
        area: if g.mirrored_in_y() { 2.0 * area } else { area },
        mirrored: g.mirrored_in_y(),
        vertical,
    }
}

/// A required section parameter, or an error naming the section and its line.
fn parm(file: &str, s: &Vsp3Section, i: usize, name: &str) -> Result<f64, InputError> {
    s.parm(name).ok_or_else(|| {
        line_error(
            file,
            s.line,
            format!("wing section {i} has no '{name}' parameter (expected <{name} Value=\"…\"/> in its <XSec>)"),
        )
    })
}

/// The section breaks of `g` in the aircraft axes, SI (module doc), root first.
fn world_breaks(file: &str, g: &Vsp3Geom, length_unit_m: f64) -> Result<Vec<PlanformStation>, InputError> {
    if g.sections.len() < 2 {
        return Err(line_error(
            file,
            g.line,
            format!("wing '{}' has {} section(s): expected a root and at least one section", g.name, g.sections.len()),
        ));
    }
    let relative_dihedral = g.wing_parm("RelativeDihedralFlag").unwrap_or(0.0) != 0.0;
    let relative_twist = g.wing_parm("RelativeTwistFlag").unwrap_or(0.0) != 0.0;
    let scale = g.xform("Scale", 1.0) / g.xform("Last_Scale", 1.0);
    let root = g.sections.first().ok_or_else(|| file_error(file, "no sections"))?;
    let root_chord = parm(file, root, 0, "Tip_Chord")?;
    let place = placement(g, root_chord * scale);
    let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
    let (mut dihedral, mut twist) = (0.0, parm(file, root, 0, "Twist").unwrap_or(0.0));
    let mut chord = root_chord;
    let mut out = vec![station_at(&place, [x, y, z], chord, root, twist, 0, scale, length_unit_m)];
    for (i, s) in g.sections.iter().enumerate().skip(1) {
        let span = parm(file, s, i, "Span")?;
        let (rc, tc) = (parm(file, s, i, "Root_Chord")?, parm(file, s, i, "Tip_Chord")?);
        if !(span >= 0.0) || !(tc > 0.0) {
            return Err(line_error(
                file,
                s.line,
                format!("wing section {i}: expected a span ≥ 0 and a tip chord > 0, found span {span}, tip chord {tc}"),
            ));
        }
        if (rc - chord).abs() > 1e-6 * chord.abs().max(rc.abs()) {
            return Err(line_error(file, s.line, format!("wing section {i}: its root chord {rc} is not the chord {chord} of the section before it (a model OpenVSP has not updated?)")));
        }
        let gamma = parm(file, s, i, "Dihedral")?;
        dihedral = if relative_dihedral { dihedral + gamma } else { gamma };
        let t = s.parm("Twist").unwrap_or(0.0);
        twist = if relative_twist { twist + t } else { t };
        let tan_le = if span > 0.0 {
            parm(file, s, i, "Sweep")?.to_radians().tan() + s.parm("Sweep_Location").unwrap_or(0.0) * (rc - tc) / span
        } else {
            0.0
        };
        x += span * tan_le;
        y += span * dihedral.to_radians().cos();
        z += span * dihedral.to_radians().sin();
        chord = tc;
        if span > 0.0 {
            out.push(station_at(&place, [x, y, z], chord, s, twist, i, scale, length_unit_m));
        }
    }
    Ok(out)
}

/// The component's placement: its location, rotation matrix and rotation centre.
struct Placement {
    location: [f64; 3],
    rotation: [[f64; 3]; 3],
    centre: [f64; 3],
}

/// `p_world = L + Rx·Ry·Rz·(p − C)` (module doc), `root_chord` in file units after scaling.
fn placement(g: &Vsp3Geom, root_chord: f64) -> Placement {
    let (rx, ry, rz) = (
        g.xform("X_Rotation", 0.0).to_radians(),
        g.xform("Y_Rotation", 0.0).to_radians(),
        g.xform("Z_Rotation", 0.0).to_radians(),
    );
    let rot_x = [[1.0, 0.0, 0.0], [0.0, rx.cos(), -rx.sin()], [0.0, rx.sin(), rx.cos()]];
    let rot_y = [[ry.cos(), 0.0, ry.sin()], [0.0, 1.0, 0.0], [-ry.sin(), 0.0, ry.cos()]];
    let rot_z = [[rz.cos(), -rz.sin(), 0.0], [rz.sin(), rz.cos(), 0.0], [0.0, 0.0, 1.0]];
    Placement {
        location: [g.xform("X_Location", 0.0), g.xform("Y_Location", 0.0), g.xform("Z_Location", 0.0)],
        rotation: matmul(&matmul(&rot_x, &rot_y), &rot_z),
        centre: [g.xform("Origin", 0.0) * root_chord, 0.0, 0.0],
    }
}

fn matmul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut m = [[0.0; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

impl Placement {
    fn world(&self, p: [f64; 3]) -> [f64; 3] {
        let d = [p[0] - self.centre[0], p[1] - self.centre[1], p[2] - self.centre[2]];
        let r = &self.rotation;
        [
            self.location[0] + r[0][0] * d[0] + r[0][1] * d[1] + r[0][2] * d[2],
            self.location[1] + r[1][0] * d[0] + r[1][1] * d[1] + r[1][2] * d[2],
            self.location[2] + r[2][0] * d[0] + r[2][1] * d[1] + r[2][2] * d[2],
        ]
    }
}

/// The break at local leading-edge point `p` (file units, before scaling), SI.
#[allow(clippy::too_many_arguments)]
fn station_at(
    place: &Placement,
    p: [f64; 3],
    chord: f64,
    s: &Vsp3Section,
    twist_deg: f64,
    section: usize,
    scale: f64,
    length_unit_m: f64,
) -> PlanformStation {
    let w = place.world([p[0] * scale, p[1] * scale, p[2] * scale]);
    PlanformStation {
        y_m: w[1] * length_unit_m,
        chord_m: chord * scale * length_unit_m,
        x_le_m: w[0] * length_unit_m,
        z_le_m: w[2] * length_unit_m,
        t_c: s.curve_parm("ThickChord").unwrap_or(f64::NAN),
        twist_deg,
        section,
        is_break: true,
    }
}

/// The breaks as a starboard half: a wing built toward −y is mirrored; y must increase.
fn starboard(file: &str, g: &Vsp3Geom, mut breaks: Vec<PlanformStation>) -> Result<Vec<PlanformStation>, InputError> {
    if breaks.iter().all(|b| b.y_m <= 1e-12) {
        for b in &mut breaks {
            b.y_m = -b.y_m;
        }
    }
    for w in breaks.windows(2) {
        if let [a, b] = w {
            if !(b.y_m > a.y_m) {
                return Err(line_error(
                    file,
                    g.line,
                    format!(
                        "wing '{}' does not run along y: section {} ends at y = {:.6} m after y = {:.6} m \
                         (a vertical or rolled surface cannot be a Stations planform)",
                        g.name, b.section, b.y_m, a.y_m
                    ),
                ));
            }
        }
    }
    if breaks.iter().any(|b| !(b.t_c.is_finite() && b.t_c > 0.0 && b.t_c < 1.0)) {
        return Err(line_error(
            file,
            g.line,
            format!("wing '{}': every section curve needs a ThickChord in (0, 1)", g.name),
        ));
    }
    Ok(breaks)
}

/// The breaks with `refine` intervals between them, every quantity linear within a section.
fn refined(breaks: &[PlanformStation], refine: Refinement) -> Vec<PlanformStation> {
    let semi = breaks.last().map(|b| b.y_m).unwrap_or(0.0) - breaks.first().map(|b| b.y_m).unwrap_or(0.0);
    let mut out: Vec<PlanformStation> = breaks.first().copied().into_iter().collect();
    for w in breaks.windows(2) {
        let [a, b] = w else { continue };
        let n = match refine {
            Refinement::PerSection(n) => n.max(1),
            Refinement::MaxSpacing(f) => ((b.y_m - a.y_m) / (f * semi)).ceil().clamp(1.0, 10_000.0) as usize,
        };
        for k in 1..=n {
            let t = k as f64 / n as f64;
            let lerp = |p: f64, q: f64| p + t * (q - p);
            out.push(PlanformStation {
                y_m: if k == n { b.y_m } else { lerp(a.y_m, b.y_m) },
                chord_m: lerp(a.chord_m, b.chord_m),
                x_le_m: lerp(a.x_le_m, b.x_le_m),
                z_le_m: lerp(a.z_le_m, b.z_le_m),
                t_c: lerp(a.t_c, b.t_c),
                twist_deg: lerp(a.twist_deg, b.twist_deg),
                section: b.section,
                is_break: k == n,
            });
        }
    }
    out
}

/// ∫ c dy by the trapezoid over the stations (exact for straight-tapered sections).
fn trapezoid_area(st: &[PlanformStation]) -> f64 {
    st.windows(2)
        .map(|w| match w {
            [a, b] => 0.5 * (a.chord_m + b.chord_m) * (b.y_m - a.y_m),
            _ => 0.0,
        })
        .sum()
}

/// Σ b and Σ b·(c_r + c_t)/2 over the sections of one half, SI (OpenVSP's `ComputeTotalSpan`
/// and `ComputeTotalArea` before the factor 2 of symmetry).
fn section_sums(g: &Vsp3Geom, length_unit_m: f64) -> (f64, f64) {
    let scale = g.xform("Scale", 1.0) / g.xform("Last_Scale", 1.0) * length_unit_m;
    g.sections.iter().skip(1).fold((0.0, 0.0), |(b, a), s| {
        let span = s.parm("Span").unwrap_or(0.0) * scale;
        let mean = 0.5 * (s.parm("Root_Chord").unwrap_or(0.0) + s.parm("Tip_Chord").unwrap_or(0.0)) * scale;
        (b + span, a + span * mean)
    })
}

/// What was read, for messages.
fn describe(p: &WingPlanform, g: &Vsp3Geom, k: usize, wings: usize, length_unit_m: f64, why: &str) -> String {
    let tip = p.stations.last().map(|s| s.y_m).unwrap_or(0.0);
    let root = p.stations.first().map(|s| s.y_m).unwrap_or(0.0);
    let breaks = p.stations.iter().filter(|s| s.is_break).count();
    let mut curves: Vec<String> = Vec::new();
    for c in &p.curves {
        if !curves.contains(c) {
            curves.push(c.clone());
        }
    }
    format!(
        "OpenVSP wing '{}' (wing {} of {wings}, line {}): {} sections, {} stations ({breaks} at section breaks), \
         y {root:.4} … {tip:.4} m in the aircraft axes, half area {:.4} m²{}; Σ section spans {:.6} m, areas \
         {:.6} m² against the model's TotalSpan {} and TotalArea {}; sections {}; lengths in {}{}",
        p.name,
        k + 1,
        g.line,
        g.sections.len().saturating_sub(1),
        p.stations.len(),
        p.half_area_m2,
        if p.mirrored { " (mirrored: both halves in the model)" } else { " (one half only in the model)" },
        p.sum_span_m,
        p.sum_area_m2,
        p.model_total_span_m.map(|v| format!("{v:.6} m")).unwrap_or_else(|| "(none)".into()),
        p.model_total_area_m2.map(|v| format!("{v:.6} m²")).unwrap_or_else(|| "(none)".into()),
        curves.join(", "),
        if length_unit_m == 1.0 {
            "m (OpenVSP models carry no unit: --length-unit)".to_string()
        } else {
            format!("units of {length_unit_m} m")
        },
        if why.is_empty() { String::new() } else { format!("; {why}") }
    )
}
