//! The per-case web loop of [`super::size`] against the straightforward formula it replaced,
//! to the last bit (values and cases), on Baruna-1 and on loads with ties, zeros and signs.

use super::*;
use crate::loads::CaseLoads;

/// The original loop, verbatim: cases outer, stations inner, branches.
fn reference_web_flows(sections: &[BoxSection], cases: &[CaseLoads]) -> (WebFlows, WebFlows) {
    let n = sections.len();
    let mut q_front = vec![(0.0f64, 0usize); n];
    let mut q_rear = vec![(0.0f64, 0usize); n];
    for (ci, cl) in cases.iter().enumerate() {
        for (s, sec) in sections.iter().enumerate() {
            let (qf, qr) = webs::web_shear_flows_npm(cl.v_n[s], cl.t_nm[s], &webs::WebCell::of(sec));
            for (q, best) in [(qf.abs(), &mut q_front[s]), (qr.abs(), &mut q_rear[s])] {
                if q > best.0 {
                    let case = if q - best.0 <= TIE_RELATIVE * q { best.1 } else { ci };
                    *best = (q, case);
                }
            }
        }
    }
    (q_front, q_rear)
}

fn bits(v: &[(f64, usize)]) -> Vec<(u64, usize)> {
    v.iter().map(|(q, c)| (q.to_bits(), *c)).collect()
}

#[test]
fn web_design_shear_flows_equal_the_reference_on_baruna() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("aircraft/baruna.xlsx");
    let ac = crate::input::read_input(&path).expect("baruna reads").aircraft;
    let env = crate::envelope::build(&ac).expect("envelope");
    let cases = crate::analysis::cases::select_cases(&ac, crate::model::CasesMode::Both, env.cases);
    let loads = crate::loads::compute(&ac, &cases);
    let sections = ac.sections();
    let (f, r) = web_design_shear_flows(&sections, &loads.cases);
    let (rf, rr) = reference_web_flows(&sections, &loads.cases);
    assert_eq!(bits(&f), bits(&rf));
    assert_eq!(bits(&r), bits(&rr));
    assert!(f.iter().any(|x| x.1 != 0) && r.iter().any(|x| x.1 != 0), "cases other than the first govern somewhere");
}

#[test]
fn web_design_shear_flows_equal_the_reference_with_ties_and_zeros() {
    let ac = crate::model::example::rectangular_wing(7);
    let sections = ac.sections();
    let rows: [[f64; 7]; 5] = [
        [1.0, -1.0, 0.0, 0.0, 5.0, -2.0, 3.0],
        [1.0 + 1e-12, -1.0, -0.0, 1e-300, 5.0, 2.0, -3.0],
        [-1.0, 2.0, 0.0, 0.0, f64::NAN, -2.0 * (1.0 + 1e-6), 3.0],
        [0.5, -2.0, 0.0, -1e-300, 6.0, 0.0, 3.0],
        [1.0, 2.0 * (1.0 + 1e-10), 0.0, 0.0, 6.0, 2.0, -3.0],
    ];
    let cases: Vec<CaseLoads> = rows
        .iter()
        .enumerate()
        .map(|(i, r)| CaseLoads {
            v_n: r.iter().map(|v| v * 1e4).collect(),
            m_nm: vec![0.0; 7],
            t_nm: r.iter().rev().map(|v| v * (i as f64 - 2.0) * 1e3).collect(),
        })
        .collect();
    let (f, r) = web_design_shear_flows(&sections, &cases);
    let (rf, rr) = reference_web_flows(&sections, &cases);
    assert_eq!(bits(&f), bits(&rf));
    assert_eq!(bits(&r), bits(&rr));
}
