//! Model-level checks, run after the builder and before any analysis: everything a cell-by-cell
//! reader cannot see (numbers that went non-finite in unit conversion or in a derived quantity,
//! spars deeper than the chord, masses that do not add up, implausible material constants,
//! speeds out of order once the envelope is built, sizes that would exhaust memory), and the
//! finite-output check of the analysis results.
//!
//! Each check is an error (the model cannot be analysed, or is certainly wrong: exit 1) or a
//! warning (plausible but suspicious: reported in the summary and the JSON `warnings`).
//! Errors are gathered, not stopped at the first, so a user fixes a sheet in one pass; each
//! names the file, sheet and row when the model knows them ([`Origin`]).
//!
//! The builder in [`crate::input::aircraft`] already checks every cell as it reads it
//! (positive chords, increasing y, tanks on the wing, MZFW ≤ MTOW, …) with the cell's exact
//! address; the checks here repeat the cheap structural ones only so that a model built in
//! code (library users, the fuzzer) meets the same contract.
//!
//! ```
//! let ac = wingbox::model::example::rectangular_wing(5);
//! let warnings = wingbox::model::validate::validate(&ac, &Default::default()).unwrap();
//! assert!(warnings.is_empty(), "{warnings:?}");
//! let mut bad = ac.clone();
//! bad.stations[2].chord_m = f64::NAN;
//! let e = wingbox::model::validate::validate(&bad, &Default::default()).unwrap_err();
//! assert!(e.to_string().contains("chord"), "{e}");
//! ```

use crate::error::{Error, Location};
use crate::model::catalogue::{FieldValue, CATALOGUE};
use crate::model::{Aircraft, Material};

pub use crate::model::limits::*;

pub(crate) use crate::model::findings::{g, Findings};
pub use crate::model::origin::Origin;

/// Check the model `ac` before any analysis. Returns the warnings (to be appended to
/// `ac.warnings`), or every error found.
pub fn validate(ac: &Aircraft, origin: &Origin) -> Result<Vec<String>, Error> {
    let mut f = Findings::default();
    sizes(ac, origin, &mut f);
    if !f.errors.is_empty() {
        // nothing else is worth checking on a model too big to analyse
        return f.finish();
    }
    limits(ac, origin, &mut f);
    if !f.errors.is_empty() {
        // the checks below compute with the values: only once they are of a sane size
        return f.finish();
    }
    parameters(ac, origin, &mut f);
    stations(ac, origin, &mut f);
    masses(ac, origin, &mut f);
    for (at, m) in component_materials(ac, origin) {
        material(m, &at, &mut f);
    }
    explicit_cases(ac, origin, &mut f);
    f.finish()
}

/// How many load cases the envelope will generate at most (before explicit ones): per mass
/// case and altitude PHAA, PLAA, NHAA, NLAA(-VD) and the gust cases (Pratt at VB, VC, VD, tuned
/// discrete gusts): 16 is an upper bound with room.
pub fn generated_case_estimate(ac: &Aircraft) -> usize {
    ac.mass_cases.len().saturating_mul(ac.altitudes_m.len().max(1)).saturating_mul(16)
}

fn sizes(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    let n = ac.stations.len();
    if n < 2 {
        f.error(o.station_row(0), format!("expected at least 2 stations (root and tip), found {n}"));
    }
    // the limit is on the stations a user gives (the reader refuses a Stations sheet of more
    // rows): the sections wingbox adds are not counted, the second section of each kink
    // (`split_kinks`, at most one per interior station) and the side-of-body station (inserted
    // when the sheet has none there), so an input of exactly MAX_STATIONS rows is accepted
    let side_of_body = usize::from(ac.side_of_body_m > 0.0 && n > 0 && ac.cantilever_root() > 0);
    let given = ac.stations.iter().filter(|s| !s.kink).count().saturating_sub(side_of_body);
    if given > MAX_STATIONS {
        f.error(o.station_row(0), format!("{given} stations: wingbox accepts at most {}", MAX_STATIONS));
    }
    for (what, count, sheet) in [
        ("point masses", ac.point_masses.len(), "PointMasses"),
        ("fuel tanks", ac.tanks.len(), "Fuel"),
        ("mass cases", ac.mass_cases.len(), "MassCases"),
        ("explicit load cases", ac.explicit_cases.len(), "LoadCases"),
    ] {
        if count > MAX_ITEMS {
            f.error(o.sheet(sheet), format!("{count} {what}: wingbox accepts at most {MAX_ITEMS}"));
        }
    }
    if ac.altitudes_m.len() > MAX_ALTITUDES {
        f.error(
            o.parameter("altitudes"),
            format!("{} altitudes: wingbox accepts at most {MAX_ALTITUDES}", ac.altitudes_m.len()),
        );
    }
    if ac.mass_cases.is_empty() {
        f.error(o.sheet("MassCases"), "the aircraft has no mass case");
    }
    let diagrams = ac.mass_cases.len().saturating_mul(ac.altitudes_m.len().max(1));
    if diagrams > MAX_DIAGRAMS {
        f.error_hint(
            o.parameter("altitudes"),
            format!(
                "{} mass cases × {} altitudes = {diagrams} V-n diagrams: wingbox builds at most {MAX_DIAGRAMS}",
                ac.mass_cases.len(),
                ac.altitudes_m.len().max(1)
            ),
            "use fewer mass cases or altitudes",
        );
    }
    let cases = generated_case_estimate(ac).saturating_add(ac.explicit_cases.len());
    if cases.saturating_mul(n) > MAX_CASE_STATIONS {
        f.error_hint(
            o.station_row(0),
            format!(
                "about {cases} load cases × {n} stations = {} values per quantity: more than wingbox analyses ({MAX_CASE_STATIONS})",
                cases.saturating_mul(n)
            ),
            "use fewer stations, altitudes or mass cases",
        );
    }
}

/// Every number of the model within [`MAX_LENGTH_M`], [`MAX_MASS_KG`], … (and the divisors of
/// the formulas above their minimums): finite and of a size an aircraft can have.
fn limits(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    parameter_limits(ac, o, f);
    material_limits(ac, o, f);
    if station_limits(ac, o, f) {
        list_limits(ac, o, f);
    }
}

/// The scalar `Aircraft` parameters within their limits.
fn parameter_limits(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    let (lmin, lmax) = (MIN_LENGTH_M, MAX_LENGTH_M);
    let p = |name: &'static str| move || o.parameter(name);
    f.sane(p("span"), "span", ac.span_m, lmin, lmax, "m");
    f.sane(p("mac"), "mac", ac.mac_m, lmin, lmax, "m");
    f.sane(p("s_ref"), "s_ref", ac.s_ref_m2, lmin * lmin, lmax * lmax, "m²");
    f.sane(p("mtow"), "mtow", ac.mtow_kg, 0.0, MAX_MASS_KG, "kg");
    for (name, v) in [("mzfw", ac.mzfw_kg), ("mlw", ac.mlw_kg)] {
        if let Some(v) = v {
            f.sane(p(name), name, v, 0.0, MAX_MASS_KG, "kg");
        }
    }
    for (name, v) in
        [("vc", ac.speeds.vc_mps), ("vd", ac.speeds.vd_mps), ("va", ac.speeds.va_mps), ("vb", ac.speeds.vb_mps)]
    {
        if let Some(v) = v {
            f.sane(p(name), name, v, 1e-3, MAX_SPEED_MPS, "m/s");
        }
    }
    for (name, v) in [("mc", ac.speeds.mc), ("md", ac.speeds.md)] {
        if let Some(v) = v {
            f.sane(p(name), name, v, 1e-4, 10.0, "");
        }
    }
    // coefficients the formulas divide by have a floor as well as a ceiling
    for (name, v, min) in [
        ("cl_alpha", Some(ac.cl_alpha_per_rad), MIN_COEFFICIENT),
        ("cl_max", Some(ac.cl_max), MIN_COEFFICIENT),
        ("cl_min", Some(ac.cl_min), MIN_COEFFICIENT),
        ("n_pos", ac.n_pos, 0.0),
        ("n_neg", ac.n_neg, 0.0),
        ("k_skin", Some(ac.buckling.k_skin), MIN_COEFFICIENT),
        ("k_web", Some(ac.buckling.k_web), MIN_COEFFICIENT),
        ("k_rib", ac.buckling.k_rib, MIN_COEFFICIENT),
    ] {
        if let Some(v) = v {
            f.sane(p(name), name, v, min, MAX_COEFFICIENT, "");
        }
    }
    // the builder's ranges, for models built in code
    if f.sane(p("safety_factor"), "safety_factor", ac.safety_factor, 0.0, 10.0, "") && ac.safety_factor < 1.0 {
        f.error(p("safety_factor")(), format!("safety_factor must be at least 1.0, found {}", ac.safety_factor));
    }
    if f.sane(p("wing_lift_fraction"), "wing_lift_fraction", ac.wing_lift_fraction, 0.0, 2.0, "")
        && ac.wing_lift_fraction < 0.0
    {
        f.error(
            p("wing_lift_fraction")(),
            format!("wing_lift_fraction must be between 0 and 2, found {}", ac.wing_lift_fraction),
        );
    }
    f.sane(p("stringer_pitch"), "stringer_pitch", ac.stiffening.stringer_pitch_m, lmin, lmax, "m");
    f.sane(p("rib_pitch"), "rib_pitch", ac.stiffening.rib_pitch_m, lmin, lmax, "m");
    f.sane(p("stringer_area"), "stringer_area", ac.stiffening.stringer_area_m2, 0.0, 1.0, "m²");
    if let Some(w) = ac.stiffening.web_stiffener_pitch_m {
        f.sane(p("web_stiffener_pitch"), "web_stiffener_pitch", w, lmin, lmax, "m");
    }
    for (name, v) in [
        ("min_gauge_skin", ac.min_gauge.skin_m),
        ("min_gauge_web", ac.min_gauge.web_m),
        ("min_gauge_rib", ac.min_gauge.rib_m),
    ] {
        f.sane(p(name), name, v, lmin, 1.0, "m");
    }
    let gauges = o.sheet("Gauges");
    for v in ac.gauges.skin_m.iter().chain(&ac.gauges.web_m).chain(&ac.gauges.rib_m) {
        f.sane(|| gauges.clone(), "a standard gauge", *v, lmin, 1.0, "m");
    }
    for &h in &ac.altitudes_m {
        f.sane(p("altitudes"), "an altitude", h, 0.0, 1e5, "m");
    }
}

/// Each component's material with the cell that chose it: a cover without its own
/// `upper_skin_material`/`lower_skin_material` is named by `skin_material`; a material chosen by
/// the same cell as the one before it is listed once (its findings once).
fn component_materials<'a>(ac: &'a Aircraft, o: &Origin) -> Vec<(Location, &'a Material)> {
    let cover = |param: &str| {
        if o.parameters.contains_key(param) {
            o.parameter(param)
        } else {
            o.parameter("skin_material")
        }
    };
    let m = &ac.materials;
    let all = [
        (cover("upper_skin_material"), &m.upper_skin),
        (cover("lower_skin_material"), &m.lower_skin),
        (o.parameter("spar_material"), &m.spar),
        (o.parameter("rib_material"), &m.rib),
        (o.parameter("stringer_material"), &m.stringer),
    ];
    let mut out: Vec<(Location, &Material)> = Vec::new();
    for (at, mat) in all {
        if !out.iter().any(|(a, x)| *a == at && *x == mat) {
            out.push((at, mat));
        }
    }
    out
}

/// The constants of each component's material within their limits.
fn material_limits(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    for (loc, m) in component_materials(ac, o) {
        let at = || loc.clone();
        for (what, v) in
            [("E", m.e_pa), ("G", m.g_pa), ("Fty", m.fty_pa), ("Ftu", m.ftu_pa), ("Fcy", m.fcy_pa), ("Fsu", m.fsu_pa)]
        {
            f.sane(at, &format!("material '{}': {what}", m.name), v, MIN_MODULUS_PA, MAX_MODULUS_PA, "Pa");
        }
        f.sane(at, &format!("material '{}': density", m.name), m.density_kg_m3, 1e-3, 1e5, "kg/m³");
    }
}

/// Every station value within its limits; false when the errors are already too many to list.
fn station_limits(ac: &Aircraft, o: &Origin, f: &mut Findings) -> bool {
    let (lmin, lmax) = (MIN_LENGTH_M, MAX_LENGTH_M);
    for st in &ac.stations {
        let at = |key: &'static str| move || o.station_cell(st.source_row, key);
        let mut ok = f.sane(at("y"), "y", st.y_m, 0.0, lmax, "m");
        ok &= f.sane(at("chord"), "chord", st.chord_m, lmin, lmax, "m");
        ok &= f.sane(at("x_le"), "x_le", st.x_le_m, 0.0, lmax, "m");
        ok &= f.sane(at("h_front"), "h_front", st.h_front_m, lmin, lmax, "m");
        ok &= f.sane(at("h_rear"), "h_rear", st.h_rear_m, lmin, lmax, "m");
        ok &= f.sane(at("mass"), "mass per span", st.mass_kg_per_m, 0.0, MAX_MASS_KG, "kg/m");
        for (what, v) in [("cl", st.cl), ("cm", st.cm), ("x_ac", st.x_ac_frac), ("x_cg", st.x_cg_frac)] {
            ok &= f.sane(at(what), what, v, 0.0, MAX_COEFFICIENT, "");
        }
        for (what, v) in [
            ("t_skin_upper", st.design.t_skin_upper_m),
            ("t_skin_lower", st.design.t_skin_lower_m),
            ("t_web_front", st.design.t_web_front_m),
            ("t_web_rear", st.design.t_web_rear_m),
            ("t_rib", st.design.t_rib_m),
        ] {
            if let Some(v) = v {
                ok &= f.sane(at(what), what, v, lmin, 1.0, "m");
            }
        }
        if !ok && f.errors.len() > MAX_LISTED_ERRORS {
            return false;
        }
    }
    true
}

/// Tanks, point masses, mass cases and explicit load cases within their limits.
fn list_limits(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    let lmax = MAX_LENGTH_M;
    let fuel = o.sheet("Fuel");
    for t in &ac.tanks {
        let at = || fuel.clone();
        f.sane(at, &format!("tank '{}': y_start", t.name), t.y_start_m, 0.0, lmax, "m");
        f.sane(at, &format!("tank '{}': y_end", t.name), t.y_end_m, 0.0, lmax, "m");
        f.sane(at, &format!("tank '{}': capacity", t.name), t.capacity_kg, 0.0, MAX_MASS_KG, "kg");
    }
    let pms = o.sheet("PointMasses");
    for pm in &ac.point_masses {
        let at = || pms.clone();
        f.sane(at, &format!("point mass '{}': y", pm.name), pm.y_m, 0.0, lmax, "m");
        f.sane(at, &format!("point mass '{}': x", pm.name), pm.x_m, 0.0, lmax, "m");
        f.sane(at, &format!("point mass '{}': mass", pm.name), pm.mass_kg, 0.0, MAX_MASS_KG, "kg");
    }
    let mcs = o.sheet("MassCases");
    for mc in &ac.mass_cases {
        f.sane(|| mcs.clone(), &format!("mass case '{}': mass", mc.name), mc.mass_kg, 0.0, MAX_MASS_KG, "kg");
    }
    let lcs = o.sheet("LoadCases");
    for c in &ac.explicit_cases {
        let at = || lcs.clone();
        f.sane(at, &format!("load case '{}': n", c.id), c.n, 0.0, MAX_COEFFICIENT, "");
        f.sane(at, &format!("load case '{}': v", c.id), c.v_eas_mps, 1e-3, MAX_SPEED_MPS, "m/s");
    }
}

/// Every catalogue parameter's model field within the catalogue's range (the reader checks the
/// cells; this repeats it for a model built in code), then the checks between parameters.
fn parameters(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    catalogue_ranges(ac, o, f);
    speed_order(ac, o, f);
    box_layout(ac, o, f);
    planform(ac, o, f);
    lift_scaling_of_generated_cases(ac, o, f);
}

/// `lift_scaling = as-given` takes the Stations cl as the section lift of the case itself
/// (l = q c cl, docs/method.md §5.1): it cannot follow the load factor of a generated V-n or
/// gust case (at +2.5 g the lift would stay that of the cl column while the inertia grows to
/// 2.5 W, giving a negative root shear), so it is refused unless only explicit cases size the
/// wing.
fn lift_scaling_of_generated_cases(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    if ac.lift_scaling == crate::model::LiftScaling::AsGiven && ac.cases_mode != crate::model::CasesMode::Explicit {
        f.error_hint(
            o.parameter("lift_scaling"),
            format!(
                "lift_scaling = as-given with cases = {}: the generated V-n and gust cases need the lift trimmed to n·W \
                 (as-given keeps the Stations cl, whatever the load factor)",
                ac.cases_mode.name()
            ),
            "use lift_scaling = trim, or cases = explicit with a LoadCases sheet whose cases the cl column belongs to",
        );
    }
}

/// Each number a catalogue parameter sets, finite and in the catalogue's range.
fn catalogue_ranges(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    for c in CATALOGUE {
        let Some(get) = c.get else { continue };
        let values = match get(ac) {
            FieldValue::Number(v) | FieldValue::Optional(Some(v)) => vec![v],
            FieldValue::List(list) => list,
            _ => continue,
        };
        for v in values {
            let at = || o.parameter(c.name);
            if f.finite(at, &format!("parameter '{}'", c.name), v) {
                if let Some(what) = c.range.refusal(v) {
                    f.error(at(), format!("parameter '{}' must be {what}, found {v}", c.name));
                }
            }
        }
    }
}

/// VD above VC (an error) and VA not above VC (a warning: VA = VC is used).
fn speed_order(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    let p = |name: &str| o.parameter(name);
    if let (Some(vc), Some(vd)) = (ac.speeds.vc_mps, ac.speeds.vd_mps) {
        if vd <= vc {
            f.error(p("vd"), format!("vd = {vd} m/s must be above vc = {vc} m/s (14 CFR 25.335(b))"));
        }
    }
    if let (Some(va), Some(vc)) = (ac.speeds.va_mps, ac.speeds.vc_mps) {
        if va > vc {
            f.warn(&p("va"), format!("va = {va} m/s is above vc = {vc} m/s: VA = VC is used"));
        }
    }
}

/// The spars ordered, the box at least [`MIN_BOX_CHORD_FRACTION`] of the chord wide, and the
/// reference axis inside it (a warning).
fn box_layout(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    let p = |name: &str| o.parameter(name);
    let l = &ac.layout;
    if l.rear_spar_frac <= l.front_spar_frac {
        f.error(
            p("rear_spar"),
            format!("rear_spar ({}) must lie aft of front_spar ({})", l.rear_spar_frac, l.front_spar_frac),
        );
    } else if l.rear_spar_frac - l.front_spar_frac < MIN_BOX_CHORD_FRACTION {
        f.error(p("rear_spar"), format!(
            "rear_spar − front_spar = {} of the chord: the box must span at least {MIN_BOX_CHORD_FRACTION} of the chord",
            g(l.rear_spar_frac - l.front_spar_frac)
        ));
    }
    if !(l.front_spar_frac..=l.rear_spar_frac).contains(&l.reference_axis_frac) {
        f.warn(
            &p("reference_axis"),
            format!(
                "reference_axis x/c = {} lies outside the box ({} … {})",
                l.reference_axis_frac, l.front_spar_frac, l.rear_spar_frac
            ),
        );
    }
}

/// The aspect ratio and the stations' planform area plausible against s_ref (warnings).
fn planform(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    let p = |name: &str| o.parameter(name);
    let ar = ac.aspect_ratio();
    if f.finite(|| p("s_ref"), "the aspect ratio span²/s_ref", ar) && !(0.5..=60.0).contains(&ar) {
        f.warn(
            &p("s_ref"),
            format!("aspect ratio span²/s_ref = {ar:.3} is outside 0.5 … 60: check span and s_ref and their units"),
        );
    }
    if !ac.stations.is_empty() && ac.stations.iter().all(|s| s.chord_m.is_finite() && s.y_m.is_finite()) {
        // the planform area of the stations against s_ref (both wings)
        let area: f64 = 2.0
            * ac.stations
                .windows(2)
                .map(|w| match w {
                    [a, b] => 0.5 * (a.chord_m + b.chord_m) * (b.y_m - a.y_m),
                    _ => 0.0,
                })
                .sum::<f64>();
        let ratio = area / ac.s_ref_m2;
        if area.is_finite() && ratio.is_finite() && !(0.5..=2.0).contains(&ratio) {
            f.warn(
                &p("s_ref"),
                format!(
                    "the stations' planform area 2∫c dy = {} m² is {} × s_ref = {} m²: check the chord and y units",
                    g(area),
                    g(ratio),
                    g(ac.s_ref_m2)
                ),
            );
        }
    }
}

/// The stations one by one, then the lift shape and the pitches against the planform.
fn stations(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    let mut deep = DeepSpars::default();
    let mut prev: Option<&crate::model::Station> = None;
    for (i, st) in ac.stations.iter().enumerate() {
        station_values(ac, o, f, i, st, prev);
        station_box(ac, o, f, st, &mut deep);
        prev = Some(st);
    }
    if let Some((y, r)) = deep.first {
        f.warn(&o.station_row(0), format!(
            "at {} station(s) the spar depth is more than 40 % of the chord (first at y = {y:.3} m: h/c = {r:.3}): check the depths",
            deep.count
        ));
    }
    trim_lift_shape(ac, o, f);
    pitches(ac, o, f);
}

/// Stations whose spar depth is more than 40 % of the chord: how many and the first (y, h/c).
#[derive(Default)]
struct DeepSpars {
    count: usize,
    first: Option<(f64, f64)>,
}

/// One station's values finite and positive where they must be, and y increasing within the
/// semi-span.
fn station_values(
    ac: &Aircraft,
    o: &Origin,
    f: &mut Findings,
    i: usize,
    st: &crate::model::Station,
    prev: Option<&crate::model::Station>,
) {
    let semi = ac.semi_span_m();
    let at = || o.station_row(st.source_row);
    let y_ok = f.finite(at, &format!("station {} y", i + 1), st.y_m);
    for (what, v) in [
        ("chord", st.chord_m),
        ("x_le", st.x_le_m),
        ("cl", st.cl),
        ("cm", st.cm),
        ("x_ac", st.x_ac_frac),
        ("h_front (front spar depth)", st.h_front_m),
        ("h_rear (rear spar depth)", st.h_rear_m),
        ("mass (per span)", st.mass_kg_per_m),
        ("x_cg", st.x_cg_frac),
    ] {
        f.finite(at, what, v);
    }
    for (what, v) in [
        ("t_skin_upper", st.design.t_skin_upper_m),
        ("t_skin_lower", st.design.t_skin_lower_m),
        ("t_web_front", st.design.t_web_front_m),
        ("t_web_rear", st.design.t_web_rear_m),
        ("t_rib", st.design.t_rib_m),
    ] {
        if let Some(v) = v {
            if f.finite(at, what, v) && v <= 0.0 {
                f.error(at(), format!("{what} must be positive, found {v} m"));
            }
        }
    }
    if y_ok {
        if st.y_m < 0.0 {
            f.error(
                at(),
                format!(
                    "station y = {} m is negative: stations run from the centreline outboard (starboard half wing)",
                    st.y_m
                ),
            );
        }
        if let Some(p) = prev {
            let kink_pair = st.kink && st.y_m == p.y_m;
            if kink_pair {
                // the outboard side of a kink: same y as the station before (model/planform.rs)
            } else if !(st.y_m > p.y_m) {
                f.error(at(), format!("stations must increase strictly in y: {} m follows {} m", st.y_m, p.y_m));
            } else if st.y_m - p.y_m < MIN_LENGTH_M {
                f.error(
                    at(),
                    format!(
                    "station y = {} m is {} m from the previous one: stations must be at least {MIN_LENGTH_M} m apart",
                    st.y_m,
                    g(st.y_m - p.y_m)
                ),
                );
            }
        }
        if st.y_m > semi * (1.0 + 1e-6) {
            f.error(at(), format!("station y = {} m lies beyond the semi-span b/2 = {semi} m", st.y_m));
        }
    }
    if st.chord_m.is_finite() && st.chord_m <= 0.0 {
        f.error(o.station_cell(st.source_row, "chord"), format!("chord must be positive, found {} m", st.chord_m));
    }
    if st.mass_kg_per_m.is_finite() && st.mass_kg_per_m < 0.0 {
        f.error(
            o.station_cell(st.source_row, "mass"),
            format!("mass per span must be zero or positive, found {} kg/m", st.mass_kg_per_m),
        );
    }
}

/// One station's box section as the sizing sees it (the divisors of its formulas), spar depths
/// against the chord, and a plausible cl.
fn station_box(ac: &Aircraft, o: &Origin, f: &mut Findings, st: &crate::model::Station, deep: &mut DeepSpars) {
    let at = || o.station_row(st.source_row);
    // unswept: the divisors the sizing uses are this or (× cos Λ) their normal-section value
    let sec = crate::model::BoxSection::of(st, &ac.layout, 0.0);
    for (what, key, v) in [
        ("front spar depth h_front", "h_front", sec.h_front_m),
        ("rear spar depth h_rear", "h_rear", sec.h_rear_m),
        ("box width", "chord", sec.width_m),
    ] {
        if v.is_finite() && v < MIN_LENGTH_M {
            f.error_hint(
                o.station_cell(st.source_row, key),
                format!(
                    "{what} is {} m: the box must have a depth and width of at least {MIN_LENGTH_M} m at every station",
                    g(v)
                ),
                "a spar at x/c = 0 or 1 has no depth; taper the tip to a small depth, not to zero",
            );
        } else if !v.is_finite() && st.chord_m.is_finite() && st.h_front_m.is_finite() && st.h_rear_m.is_finite() {
            f.error(
                at(),
                format!("{what} is {v}: derived from the chord and spar positions, expected a finite number"),
            );
        }
    }
    if st.chord_m.is_finite() && st.chord_m > 0.0 {
        let h = st.h_front_m.max(st.h_rear_m);
        if h > st.chord_m {
            let key = if st.h_front_m >= st.h_rear_m { "h_front" } else { "h_rear" };
            f.error_hint(
                o.station_cell(st.source_row, key),
                format!("a spar depth ({h} m) is larger than the chord ({} m)", st.chord_m),
                "check the units of h_front, h_rear and chord (mm in a [m] column?)",
            );
        } else if h > 0.4 * st.chord_m {
            deep.count += 1;
            deep.first.get_or_insert((st.y_m, h / st.chord_m));
        }
        if st.cl.abs() > 5.0 {
            f.warn(
                &o.station_cell(st.source_row, "cl"),
                format!(
                    "section cl = {} is beyond any airfoil (|cl| > 5): a percentage, or cl·c in the cl column?",
                    st.cl
                ),
            );
        }
    }
}

/// Trimmed lift divides by ∫cl·c dy: it must not (nearly) cancel.
fn trim_lift_shape(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    if ac.lift_scaling == crate::model::LiftScaling::Trim {
        let (mut net, mut abs, mut area) = (0.0f64, 0.0f64, 0.0f64);
        for w in ac.stations.windows(2) {
            if let [a, b] = w {
                let dy = b.y_m - a.y_m;
                net += 0.5 * (a.cl * a.chord_m + b.cl * b.chord_m) * dy;
                abs += 0.5 * ((a.cl * a.chord_m).abs() + (b.cl * b.chord_m).abs()) * dy;
                area += 0.5 * (a.chord_m + b.chord_m) * dy;
            }
        }
        if abs.is_finite() && area.is_finite() && abs < MIN_MEAN_CL * area {
            f.error_hint(
                o.station_cell(0, "cl"),
                format!("the section lift coefficients are all but zero (mean |cl| = {}): trimmed lift cannot be scaled from them", g(abs / area)),
                "give the cl shape (e.g. 0.5 everywhere for a uniform lift), or use lift_scaling = as-given with cases = explicit",
            );
        } else if net.is_finite() && abs.is_finite() && !(net > MIN_NET_LIFT_FRACTION * abs) {
            f.error_hint(
                o.station_row(0),
                format!(
                    "the section lift cl·c integrates to {} m² over the half wing ({} m² in magnitude): \
                     trimming it to n·W needs a clearly positive net lift",
                    g(net),
                    g(abs)
                ),
                "check the signs and units of the cl column, or use lift_scaling = as-given with cases = explicit",
            );
        }
    }
}

/// A stringer pitch wider than the narrowest box (one bay) or a rib pitch longer than the
/// semi-span (warnings).
fn pitches(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    let semi = ac.semi_span_m();
    if let Some(min_width) = ac
        .stations
        .iter()
        .map(|s| ac.layout.box_width_m(s.chord_m))
        .filter(|w| w.is_finite() && *w > 0.0)
        .reduce(f64::min)
    {
        if ac.stiffening.stringer_pitch_m > min_width {
            f.warn(&o.parameter("stringer_pitch"), format!(
                "stringer_pitch = {} m is wider than the narrowest box ({min_width:.4} m): the covers are sized as one panel that wide",
                ac.stiffening.stringer_pitch_m
            ));
        }
    }
    if ac.stiffening.rib_pitch_m.is_finite() && ac.stiffening.rib_pitch_m > semi {
        f.warn(
            &o.parameter("rib_pitch"),
            format!("rib_pitch = {} m is longer than the semi-span ({semi} m)", ac.stiffening.rib_pitch_m),
        );
    }
}

/// The design masses, tanks, point masses and mass cases consistent with each other and with
/// the stations.
fn masses(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    let (y_root, y_tip) = match (ac.stations.first(), ac.stations.last()) {
        (Some(a), Some(b)) => (a.y_m, b.y_m),
        _ => return,
    };
    design_masses(ac, o, f);
    tanks(ac, o, f, y_root, y_tip);
    point_masses(ac, o, f, y_root, y_tip);
    mass_cases(ac, o, f);
}

/// MZFW and MLW not above MTOW (their ranges are the catalogue's).
fn design_masses(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    if let Some(z) = ac.mzfw_kg.filter(|z| z.is_finite() && *z > 0.0) {
        if z > ac.mtow_kg {
            f.error(o.parameter("mzfw"), format!("mzfw ({z} kg) exceeds mtow ({} kg)", ac.mtow_kg));
        }
    }
    if let Some(l) = ac.mlw_kg {
        if f.finite(|| o.parameter("mlw"), "parameter 'mlw'", l) && l > ac.mtow_kg {
            f.error(o.parameter("mlw"), format!("mlw ({l} kg) exceeds mtow ({} kg)", ac.mtow_kg));
        }
    }
}

/// Each tank on the wing, long enough, with a sane capacity and usable fraction, and no two
/// tanks on one length of span (docs/method.md §5.2).
fn tanks(ac: &Aircraft, o: &Origin, f: &mut Findings, y_root: f64, y_tip: f64) {
    let tol = 1e-9 * y_tip.abs().max(1.0);
    let fuel_sheet = o.sheet("Fuel");
    for (i, t) in ac.tanks.iter().enumerate() {
        if let Some(other) = ac.tanks[..i].iter().find(|other| other.overlaps(t, tol)) {
            f.error(
                fuel_sheet.clone(),
                format!(
                    "tank '{}' ({} … {} m) overlaps tank '{}' ({} … {} m): two tanks cannot share a length of span",
                    t.name, t.y_start_m, t.y_end_m, other.name, other.y_start_m, other.y_end_m
                ),
            );
        }
    }
    for t in &ac.tanks {
        let ok = [t.y_start_m, t.y_end_m, t.capacity_kg, t.usable_frac].iter().all(|v| v.is_finite());
        if !ok {
            f.error(
                fuel_sheet.clone(),
                format!("tank '{}' has a non-finite y_start, y_end, capacity or usable value", t.name),
            );
            continue;
        }
        if !(t.y_start_m >= y_root - tol && t.y_end_m <= y_tip + tol && t.y_end_m > t.y_start_m) {
            f.error(
                fuel_sheet.clone(),
                format!(
                    "tank '{}' ({} … {} m) must lie on the wing ({y_root} … {y_tip} m) with y_end > y_start",
                    t.name, t.y_start_m, t.y_end_m
                ),
            );
        }
        if t.y_end_m > t.y_start_m && t.y_end_m - t.y_start_m < MIN_LENGTH_M {
            f.error(fuel_sheet.clone(), format!(
                "tank '{}' is {} m long: a tank must span at least {MIN_LENGTH_M} m (its fuel per metre would be unbounded)",
                t.name,
                g(t.y_end_m - t.y_start_m)
            ));
        }
        if t.capacity_kg < 0.0 {
            f.error(
                fuel_sheet.clone(),
                format!("tank '{}': capacity must be zero or positive, found {} kg", t.name, t.capacity_kg),
            );
        }
        if !(t.usable_frac > 0.0 && t.usable_frac <= 1.0) {
            f.error(
                fuel_sheet.clone(),
                format!("tank '{}': usable fraction must be in (0, 1], found {}", t.name, t.usable_frac),
            );
        }
    }
}

/// Each point mass on the wing and lighter than the aircraft.
fn point_masses(ac: &Aircraft, o: &Origin, f: &mut Findings, y_root: f64, y_tip: f64) {
    let tol = 1e-9 * y_tip.abs().max(1.0);
    let pm_sheet = o.sheet("PointMasses");
    for pm in &ac.point_masses {
        if !(pm.y_m.is_finite() && pm.x_m.is_finite() && pm.mass_kg.is_finite()) {
            f.error(pm_sheet.clone(), format!("point mass '{}' has a non-finite y, x or mass", pm.name));
            continue;
        }
        if !(pm.y_m >= y_root - tol && pm.y_m <= y_tip + tol) {
            f.error(
                pm_sheet.clone(),
                format!(
                    "point mass '{}' at y = {} m lies outside the stations ({y_root} … {y_tip} m)",
                    pm.name, pm.y_m
                ),
            );
        }
        if pm.mass_kg < 0.0 {
            f.error(
                pm_sheet.clone(),
                format!("point mass '{}': mass must be zero or positive, found {} kg", pm.name, pm.mass_kg),
            );
        }
        if pm.mass_kg > ac.mtow_kg {
            f.error(
                pm_sheet.clone(),
                format!(
                    "point mass '{}' ({} kg) is heavier than the aircraft (mtow {} kg)",
                    pm.name, pm.mass_kg, ac.mtow_kg
                ),
            );
        }
    }
}

/// Each mass case positive, not above MTOW, with one fill fraction per tank, and able to carry
/// its wing fuel and point masses.
fn mass_cases(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    let (mc_sheet, pm_sheet) = (o.sheet("MassCases"), o.sheet("PointMasses"));
    for mc in &ac.mass_cases {
        if !f.finite(|| mc_sheet.clone(), &format!("mass of mass case '{}'", mc.name), mc.mass_kg) {
            continue;
        }
        if mc.mass_kg <= 0.0 {
            f.error(
                mc_sheet.clone(),
                format!("mass case '{}': mass must be positive, found {} kg", mc.name, mc.mass_kg),
            );
        }
        if mc.mass_kg > ac.mtow_kg * (1.0 + 1e-12) {
            f.error(
                mc_sheet.clone(),
                format!("mass case '{}' ({} kg) exceeds mtow ({} kg)", mc.name, mc.mass_kg, ac.mtow_kg),
            );
        }
        if mc.fuel_fill.len() != ac.tanks.len() {
            f.error(
                mc_sheet.clone(),
                format!(
                    "mass case '{}' gives {} fill fractions for {} tanks",
                    mc.name,
                    mc.fuel_fill.len(),
                    ac.tanks.len()
                ),
            );
            continue;
        }
        if let Some(v) = mc.fuel_fill.iter().find(|v| !(0.0..=1.0).contains(*v)) {
            f.error(
                mc_sheet.clone(),
                format!("mass case '{}': fill fraction {v} is outside [0, 1] (fuel beyond the tank capacity)", mc.name),
            );
            continue;
        }
        let wing_fuel: f64 = ac.tanks.iter().zip(&mc.fuel_fill).map(|(t, fill)| 2.0 * t.usable_kg() * fill).sum();
        if wing_fuel > mc.mass_kg {
            f.error(
                mc_sheet.clone(),
                format!(
                    "mass case '{}': the fuel of both wings ({wing_fuel:.1} kg) exceeds the aircraft mass ({} kg)",
                    mc.name, mc.mass_kg
                ),
            );
        }
        let point: f64 = ac
            .point_masses
            .iter()
            .filter(|p| p.cases.as_ref().is_none_or(|l| l.iter().any(|c| c.eq_ignore_ascii_case(&mc.name))))
            .map(|p| p.mass_kg)
            .sum();
        if 2.0 * point > mc.mass_kg {
            f.error(
                pm_sheet.clone(),
                format!(
                    "mass case '{}': the point masses of both wings ({:.1} kg) exceed the aircraft mass ({} kg)",
                    mc.name,
                    2.0 * point,
                    mc.mass_kg
                ),
            );
        }
    }
}

/// Physical checks of one material (the Materials sheet checks its cells as read; these also
/// cover built-in and code-built materials).
fn material(m: &Material, at: &Location, f: &mut Findings) {
    let name = &m.name;
    for (what, v) in [
        ("E", m.e_pa),
        ("G", m.g_pa),
        ("density", m.density_kg_m3),
        ("Fty", m.fty_pa),
        ("Ftu", m.ftu_pa),
        ("Fcy", m.fcy_pa),
        ("Fsu", m.fsu_pa),
    ] {
        if f.finite(|| at.clone(), &format!("material '{name}': {what}"), v) && v <= 0.0 {
            f.error(at.clone(), format!("material '{name}': {what} must be positive, found {v}"));
        }
    }
    if !(m.nu > 0.0 && m.nu < 0.5) {
        f.error(at.clone(), format!("material '{name}': Poisson's ratio nu must be in (0, 0.5), found {}", m.nu));
    }
    if !(m.e_pa.is_finite() && m.e_pa > 0.0) {
        return;
    }
    for (what, v) in [("Fty", m.fty_pa), ("Ftu", m.ftu_pa), ("Fcy", m.fcy_pa), ("Fsu", m.fsu_pa)] {
        if v >= m.e_pa {
            f.error_hint(
                at.clone(),
                format!("material '{name}': {what} = {v} Pa is not below E = {} Pa (a strain above 100 %)", m.e_pa),
                "check the units of the Materials columns (MPa against GPa?)",
            );
        }
    }
    if !(1e8..=1.2e12).contains(&m.e_pa) {
        f.warn(at, format!("material '{name}': E = {} Pa is outside 0.1 … 1200 GPa: check its unit", m.e_pa));
    }
    if m.fty_pa > m.ftu_pa {
        f.warn(at, format!("material '{name}': Fty = {} Pa is above Ftu = {} Pa", m.fty_pa, m.ftu_pa));
    }
    if !(10.0..=25_000.0).contains(&m.density_kg_m3) {
        f.warn(
            at,
            format!(
                "material '{name}': density {} kg/m³ is outside 10 … 25 000 kg/m³: check its unit",
                m.density_kg_m3
            ),
        );
    }
}

fn explicit_cases(ac: &Aircraft, o: &Origin, f: &mut Findings) {
    let sheet = o.sheet("LoadCases");
    for c in &ac.explicit_cases {
        if !(c.n.is_finite() && c.v_eas_mps.is_finite() && c.altitude_m.is_finite()) {
            f.error(sheet.clone(), format!("load case '{}' has a non-finite n, v or altitude", c.id));
            continue;
        }
        if c.v_eas_mps <= 0.0 {
            f.error(sheet.clone(), format!("load case '{}': speed must be positive, found {} m/s", c.id, c.v_eas_mps));
        }
        if !(-610.0..=20_000.0).contains(&c.altitude_m) {
            f.error(
                sheet.clone(),
                format!("load case '{}': altitude {} m is outside −610 m … 20 000 m", c.id, c.altitude_m),
            );
        }
        if ac.mass_case_index(&c.mass_case).is_none() {
            f.error(
                sheet.clone(),
                format!("load case '{}' names mass case '{}', which does not exist", c.id, c.mass_case),
            );
        }
    }
}
