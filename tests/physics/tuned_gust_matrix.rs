//! The tuned discrete-gust cases in the load-case matrix: ids, load factors, kinds and order;
//! `gust_method = pratt` reproduces the matrix of before the tuned gust existed, exactly; the
//! JSON `vn` carries both gust results side by side.

use crate::common::{baruna, workspace};
use wingbox::envelope::build;
use wingbox::input::read_input;
use wingbox::model::{CaseKind, GustMethod};

/// The generated matrix of `aircraft/baruna.xlsx` as built on main before the tuned gust
/// (commit a24ac98): (id, mass case, n, V EAS, altitude, kind), f64 printed to round-trip.
const PRATT_MATRIX_BEFORE: &[(&str, usize, f64, f64, f64, &str)] = &[
    ("PHAA-MTOW-0m", 0, 2.5, 134.4703007571348, 0.0, "Phaa"),
    ("PLAA-MTOW-0m", 0, 2.5, 236.0, 0.0, "Plaa"),
    ("NHAA-MTOW-0m", 0, -1.0, 107.57624060570782, 0.0, "Nhaa"),
    ("NLAA-MTOW-0m", 0, -1.0, 151.0, 0.0, "Nlaa"),
    ("NLAA-VD-MTOW-0m", 0, 0.0, 236.0, 0.0, "Nlaa"),
    ("GUST+VC-MTOW-0m", 0, 1.773484089746404, 151.0, 0.0, "GustPositive"),
    ("GUST-VC-MTOW-0m", 0, 0.22651591025359596, 151.0, 0.0, "GustNegative"),
    ("GUST+VD-MTOW-0m", 0, 1.6044445204640772, 236.0, 0.0, "GustPositive"),
    ("GUST-VD-MTOW-0m", 0, 0.39555547953592274, 236.0, 0.0, "GustNegative"),
    ("PHAA-MTOW-6000m", 0, 2.5, 134.4703007571348, 6000.0, "Phaa"),
    ("PLAA-MTOW-6000m", 0, 2.5, 236.0, 6000.0, "Plaa"),
    ("NHAA-MTOW-6000m", 0, -1.0, 107.57624060570782, 6000.0, "Nhaa"),
    ("NLAA-MTOW-6000m", 0, -1.0, 151.0, 6000.0, "Nlaa"),
    ("NLAA-VD-MTOW-6000m", 0, 0.0, 236.0, 6000.0, "Nlaa"),
    ("GUST+VC-MTOW-6000m", 0, 1.8105953527072036, 151.0, 6000.0, "GustPositive"),
    ("GUST-VC-MTOW-6000m", 0, 0.18940464729279627, 151.0, 6000.0, "GustNegative"),
    ("GUST+VD-MTOW-6000m", 0, 1.6334453749632454, 236.0, 6000.0, "GustPositive"),
    ("GUST-VD-MTOW-6000m", 0, 0.36655462503675473, 236.0, 6000.0, "GustNegative"),
    ("PHAA-MZFW-0m", 1, 2.5, 108.05168699515986, 0.0, "Phaa"),
    ("PLAA-MZFW-0m", 1, 2.5, 236.0, 0.0, "Plaa"),
    ("NHAA-MZFW-0m", 1, -1.0, 86.44134959612788, 0.0, "Nhaa"),
    ("NLAA-MZFW-0m", 1, -1.0, 151.0, 0.0, "Nlaa"),
    ("NLAA-VD-MZFW-0m", 1, 0.0, 236.0, 0.0, "Nlaa"),
    ("GUST+VC-MZFW-0m", 1, 2.1361019175094036, 151.0, 0.0, "GustPositive"),
    ("GUST-VC-MZFW-0m", 1, -0.1361019175094036, 151.0, 0.0, "GustNegative"),
    ("GUST+VD-MZFW-0m", 1, 1.8878147434841699, 236.0, 0.0, "GustPositive"),
    ("GUST-VD-MZFW-0m", 1, 0.11218525651583022, 236.0, 0.0, "GustNegative"),
    ("PHAA-MZFW-6000m", 1, 2.5, 108.05168699515986, 6000.0, "Phaa"),
    ("PLAA-MZFW-6000m", 1, 2.5, 236.0, 6000.0, "Plaa"),
    ("NHAA-MZFW-6000m", 1, -1.0, 86.44134959612788, 6000.0, "Nhaa"),
    ("NLAA-MZFW-6000m", 1, -1.0, 151.0, 6000.0, "Nlaa"),
    ("NLAA-VD-MZFW-6000m", 1, 0.0, 236.0, 6000.0, "Nlaa"),
    ("GUST+VC-MZFW-6000m", 1, 2.218008307173612, 151.0, 6000.0, "GustPositive"),
    ("GUST-VC-MZFW-6000m", 1, -0.2180083071736123, 151.0, 6000.0, "GustNegative"),
    ("GUST+VD-MZFW-6000m", 1, 1.9518210612350084, 236.0, 6000.0, "GustPositive"),
    ("GUST-VD-MZFW-6000m", 1, 0.048178938764991575, 236.0, 6000.0, "GustNegative"),
];

fn kind_name(k: CaseKind) -> String {
    format!("{k:?}")
}

/// Baruna-1 as the matrix of [`PRATT_MATRIX_BEFORE`] was built: a constant lift slope
/// (`compressibility = none`, issue 17 item 1) and no MC/MD (VD not Mach-limited at 6 000 m).
fn baruna_before_mach() -> wingbox::model::Aircraft {
    let mut ac = baruna();
    ac.compressibility = wingbox::model::Compressibility::None;
    (ac.speeds.mc, ac.speeds.md) = (None, None);
    ac
}

/// The cases of `env` without the VB gusts, which part25 generates since issue 17 item 2 (the
/// matrix before had them only for a given VB).
fn without_vb(env: &wingbox::envelope::Envelope) -> Vec<&wingbox::model::LoadCase> {
    env.cases.iter().filter(|c| !c.id.starts_with("GUST+VB") && !c.id.starts_with("GUST-VB")).collect()
}

#[test]
fn pratt_reproduces_the_old_matrix_exactly() {
    let mut ac = baruna_before_mach();
    ac.gust_method = GustMethod::Pratt;
    let env = build(&ac).unwrap();
    let cases = without_vb(&env);
    assert_eq!(cases.len(), PRATT_MATRIX_BEFORE.len());
    // the VB gusts: two per diagram, 1 ± Δn(66 ft/s) at the derived 25.335(d)(1) VB
    assert_eq!(env.cases.len() - cases.len(), 2 * env.diagrams.len());
    for d in &env.diagrams {
        let vb = d.vb_eas_mps.expect("part25 derives VB");
        let dn = d.dn_vb.unwrap();
        let id = format!("GUST+VB-{}-{}m", d.mass_case, d.altitude_m.round() as i64);
        let c = env.cases.iter().find(|c| c.id == id).unwrap_or_else(|| panic!("{id} missing"));
        assert_eq!((c.v_eas_mps, c.n_limit, c.kind), (vb, 1.0 + dn, CaseKind::GustPositive));
    }
    for (c, &(id, mass_case, n, v, h, kind)) in cases.iter().zip(PRATT_MATRIX_BEFORE) {
        assert_eq!(
            (c.id.as_str(), c.mass_case, c.n_limit, c.v_eas_mps, c.altitude_m, kind_name(c.kind).as_str()),
            (id, mass_case, n, v, h, kind)
        );
    }
    assert!(env.diagrams.iter().all(|d| d.tuned_vc.is_none() && d.tuned_vd.is_none()));
    assert!(!env.warnings.iter().any(|w| w.contains("25.341(a)")), "{:?}", env.warnings);
}

#[test]
fn tuned_cases_join_the_matrix_with_ids_n_and_kinds() {
    let mut ac = baruna_before_mach();
    ac.gust_method = GustMethod::Both;
    let env = build(&ac).unwrap();
    // Pratt-only cases unchanged, four tuned cases appended per diagram after its Pratt gusts.
    let pratt: Vec<_> = without_vb(&env).into_iter().filter(|c| !c.id.starts_with("GUST-TUNED")).collect();
    assert_eq!(pratt.len(), PRATT_MATRIX_BEFORE.len());
    for (c, &(id, _, n, _, _, _)) in pratt.iter().zip(PRATT_MATRIX_BEFORE) {
        assert_eq!((c.id.as_str(), c.n_limit), (id, n));
    }
    assert_eq!(env.cases.len(), PRATT_MATRIX_BEFORE.len() + 6 * env.diagrams.len());
    for d in &env.diagrams {
        let alt = format!("{}m", d.altitude_m.round() as i64);
        for t in [d.tuned_vc.as_ref().unwrap(), d.tuned_vd.as_ref().unwrap()] {
            let s = t.speed.name();
            let plus = format!("GUST-TUNED+{s}-{}-{alt}", d.mass_case);
            let minus = format!("GUST-TUNED-{s}-{}-{alt}", d.mass_case);
            let cp = env.cases.iter().find(|c| c.id == plus).unwrap_or_else(|| panic!("{plus} missing"));
            let cm = env.cases.iter().find(|c| c.id == minus).unwrap_or_else(|| panic!("{minus} missing"));
            assert_eq!((cp.n_limit, cp.kind), (1.0 + t.delta_n, CaseKind::TunedGustPositive));
            assert_eq!((cm.n_limit, cm.kind), (1.0 - t.delta_n, CaseKind::TunedGustNegative));
            assert_eq!((cp.v_eas_mps, cp.altitude_m, cp.mass_case), (t.v_eas_mps, d.altitude_m, d.mass_case_index));
            assert_eq!(t.v_eas_mps, if s == "VC" { d.vc_eas_mps } else { d.vd_eas_mps });
        }
    }
    // Order within the first diagram: corners, Pratt gusts, then tuned VC±, VD±.
    let ids: Vec<&str> = env.cases[..15].iter().map(|c| c.id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "PHAA-MTOW-0m",
            "PLAA-MTOW-0m",
            "NHAA-MTOW-0m",
            "NLAA-MTOW-0m",
            "NLAA-VD-MTOW-0m",
            "GUST+VB-MTOW-0m",
            "GUST-VB-MTOW-0m",
            "GUST+VC-MTOW-0m",
            "GUST-VC-MTOW-0m",
            "GUST+VD-MTOW-0m",
            "GUST-VD-MTOW-0m",
            "GUST-TUNED+VC-MTOW-0m",
            "GUST-TUNED-VC-MTOW-0m",
            "GUST-TUNED+VD-MTOW-0m",
            "GUST-TUNED-VD-MTOW-0m",
        ]
    );
    // tuned-discrete: no Pratt gust cases, the same tuned ones.
    ac.gust_method = GustMethod::TunedDiscrete;
    let only = build(&ac).unwrap();
    assert!(!only.cases.iter().any(|c| c.id.starts_with("GUST+") || c.id.starts_with("GUST-V")));
    let tuned = |e: &wingbox::envelope::Envelope| -> Vec<(String, f64)> {
        e.cases.iter().filter(|c| c.id.starts_with("GUST-TUNED")).map(|c| (c.id.clone(), c.n_limit)).collect()
    };
    assert_eq!(tuned(&only), tuned(&env));
}

#[test]
fn json_vn_shows_both_gust_results() {
    let mut ac = baruna();
    ac.gust_method = GustMethod::Both;
    let env = build(&ac).unwrap();
    let vn = serde_json::to_value(&env.diagrams).unwrap();
    let d = &vn[0];
    for key in ["dn_vc", "dn_vd", "kg", "mu", "ude_vc"] {
        assert!(d[key].is_number(), "{key}");
    }
    for key in ["tuned_vc", "tuned_vd"] {
        let t = &d[key];
        for k in ["h_tuned", "uds", "dn", "uref", "fg", "v", "dn_sharp", "t_peak"] {
            assert!(t[k].is_number(), "{key}.{k}");
        }
        assert!(t["speed"].is_string() && t["rebound"].is_boolean());
    }
    ac.gust_method = GustMethod::Pratt;
    let vn = serde_json::to_value(&build(&ac).unwrap().diagrams).unwrap();
    assert!(vn[0]["tuned_vc"].is_null());
}

/// Copy of the Baruna-1 CSV folder (as `<tmp>/baruna`, with the airfoil it names beside it in
/// `<tmp>/airfoils`) with `extra` appended to its Aircraft sheet. Read it with [`folder`].
fn baruna_with(extra: &str) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    workspace::baruna_csv_with(dir.path(), extra);
    dir
}

fn folder(dir: &tempfile::TempDir) -> std::path::PathBuf {
    dir.path().join("baruna")
}

#[test]
fn gust_method_is_read_from_the_aircraft_sheet() {
    // Default: both for part25.
    assert_eq!(baruna().gust_method, GustMethod::Both);
    let dir = baruna_with("gust_method,pratt,,\n");
    let ac = read_input(&folder(&dir)).unwrap().aircraft;
    assert_eq!(ac.gust_method, GustMethod::Pratt);
    let env = build(&ac).unwrap();
    let ids: Vec<&str> = without_vb(&env).iter().map(|c| c.id.as_str()).collect();
    let before: Vec<&str> = PRATT_MATRIX_BEFORE.iter().map(|c| c.0).collect();
    assert_eq!(ids, before);
    let dir = baruna_with("gust_method,Tuned-Discrete,,\n");
    assert_eq!(read_input(&folder(&dir)).unwrap().aircraft.gust_method, GustMethod::TunedDiscrete);
    let dir = baruna_with("gust_method,fast,,\n");
    let e = read_input(&folder(&dir)).unwrap_err().to_string();
    assert!(
        e.contains("Aircraft.csv line ")
            && e.contains("(gust_method)")
            && e.contains("expected pratt, tuned-discrete or both in parameter 'gust_method'"),
        "{e}"
    );
}

/// The diagrams are tuned in parallel: the envelope is identical to the bit on one thread and
/// on two (every tuned Δn, H and case load factor).
#[test]
fn tuned_gusts_are_identical_on_one_and_two_threads() {
    let ac = baruna();
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| build(&ac).unwrap())
    };
    let (one, two) = (on(1), on(2));
    let tuned = |e: &wingbox::envelope::Envelope| -> Vec<u64> {
        e.diagrams
            .iter()
            .flat_map(|d| [&d.tuned_vc, &d.tuned_vd])
            .flat_map(|t| {
                let t = t.as_ref().expect("tuned");
                [t.delta_n, t.h_tuned_m, t.t_peak_s]
            })
            .chain(e.cases.iter().map(|c| c.n_limit))
            .map(f64::to_bits)
            .collect()
    };
    // 4 diagrams (MTOW, MZFW × 0 m, 6000 m) × (VC, VD) × (Δn, H, t_peak), then every case's n
    assert_eq!(tuned(&one).len(), 4 * 2 * 3 + one.cases.len());
    assert_eq!(tuned(&one), tuned(&two));
    // per diagram 9 Pratt cases (PRATT_MATRIX_BEFORE) + 2 at VB + 4 tuned (±, VC and VD) = 15
    assert_eq!(one.cases.len(), 4 * 15);
}
