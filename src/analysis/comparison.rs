//! The method comparison of the `Method` sheet and the `method_comparison` JSON array: the
//! thesis as printed, each quirk corrected alone, all corrected (method `baruna-thesis`), and
//! method `standard` on the same aircraft with the case `thesis-3.15g`.

use crate::analysis::baruna_thesis::{method_comparison, ComparisonRow, RootValues};
use crate::analysis::{cases, standard};
use crate::error::Result;
use crate::model::legacy::LegacyInputs;
use crate::model::Aircraft;

/// The explicit case the thesis comparison uses for method `standard`.
pub const THESIS_CASE_ID: &str = "thesis-3.15g";

/// Root values of method `standard` on `ac` with the single explicit case `case_id`
/// (`None` when the aircraft has no such case): V, M, T at the root station, the upper-cover
/// compression N, and the sized upper skin, webs and rib at the root.
pub fn standard_root_row(ac: &Aircraft, case_id: &str) -> Result<Option<ComparisonRow>> {
    let Some(case) = cases::explicit_cases(ac).into_iter().find(|c| c.id.eq_ignore_ascii_case(case_id)) else {
        return Ok(None);
    };
    let r = standard::run(ac, vec![case])?;
    let l = &r.loads.cases[0];
    let s = &r.sizing;
    // the wing root: the side of body when there is one (the thesis cantilevers from η = 0)
    let i = ac.cantilever_root();
    let root = RootValues {
        v: l.v_n[i],
        m: l.m_nm[i],
        t: l.t_nm[i],
        n: s.loads.upper[i].compression_npm,
        t_skin: s.sized.skin_upper[i].thickness_m,
        t_front: s.sized.web_front[i].thickness_m,
        t_rear: s.sized.web_rear[i].thickness_m,
        t_rib: s.sized.rib[i].thickness_m,
    };
    let at = match i {
        0 => String::new(),
        _ => {
            format!("; values at the side of body y = {} m (inboard, V = T = 0 at the centreline)", ac.stations[i].y_m)
        }
    };
    Ok(Some(ComparisonRow {
        label: format!("(d) method standard, case {case_id}"),
        quirks: None,
        root,
        note: Some(format!(
            "the real aircraft of the Stations sheet (weight-statement wing mass, wing tanks, engines forward of the wing, \
             lift and inertia offsets in the torque, strength and stability criteria, standard gauges), ultimate = limit × {}{at}",
            ac.safety_factor
        )),
    }))
}

/// Rows (a)–(c) from the legacy inputs, then (d) from method `standard` when the aircraft has
/// the case [`THESIS_CASE_ID`].
pub fn full_comparison(ac: &Aircraft, legacy: &LegacyInputs) -> Result<Vec<ComparisonRow>> {
    let mut rows = method_comparison(legacy)?;
    if let Some(d) = standard_root_row(ac, THESIS_CASE_ID)? {
        rows.push(d);
    }
    Ok(rows)
}
