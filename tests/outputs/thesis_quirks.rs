//! Each quirk switch of method `baruna-thesis`, turned off alone, reproduces the root effect that
//! docs/baruna-findings.md §5 lists (tolerance 0.5 %), and the §6 variants A–E are reproduced by subsets of
//! switches. Where this implementation differs from a docs/baruna-findings.md number by more than 0.5 %, the test
//! states why and reproduces the docs/baruna-findings.md number from the way it was computed.

use crate::common::thesis::{assert_rel, read_inputs};
use wingbox::analysis::baruna_thesis::formulas as f;
use wingbox::analysis::baruna_thesis::{
    compute, method_comparison, LegacyInputs, Quirk, QuirkError, Quirks, ThesisSheet,
};

const TOL: f64 = 0.005;

fn sheet(assignments: &[&str]) -> ThesisSheet {
    let q = Quirks::from_assignments(assignments.iter().copied()).expect("valid quirk list");
    compute(&read_inputs(), &q).expect("thesis inputs are valid")
}

fn thesis() -> ThesisSheet {
    sheet(&[])
}

/// The rib chain of D3 with the *printed* (un-corrected) equivalent panel thickness and I_sp,
/// and a given moment: how docs/baruna-findings.md §5 #1 and #4 computed their rib thicknesses.
fn rib_with_printed_panel_mm(moment_nm: f64) -> f64 {
    let printed = thesis();
    let d3 = &printed.d3[0];
    let te_m = d3.eq_panel_thickness_mm / 1000.0;
    let c_wb = printed.d2[0].box_chord_m;
    let i = f::isp_thesis(c_wb, te_m, d3.h_avg_m);
    let crush = f::crush_load_n(moment_nm, 0.6, d3.h_avg_m, te_m, c_wb, 7.3e10, i);
    f::rib_thickness_m(crush, d3.h_avg_m, 3.62, 7.3e10, c_wb) * 1000.0
}

// ---------------------------------------------------------------- §5, one switch at a time

#[test]
fn lever_arm_in_metres_5_1() {
    let s = sheet(&["lever_arm=metres"]);
    assert_rel("M0 [kNm]", s.rows[0].combined_moment_nm / 1e3, 15_014.0, TOL);
    assert_rel("t_skin0 [mm]", s.rows[0].t_skin_mm, 7.72, TOL);
    // docs/baruna-findings.md: "rib (with the workbook I) 39.4 → 291 mm": the rib chain with the printed panel
    // thickness (and hence the printed I_sp) and the new M.
    assert_rel("t_rib0, printed I [mm]", rib_with_printed_panel_mm(s.rows[0].combined_moment_nm), 291.0, TOL);
    // Composed chain: the thicker skin (7.72 mm) also enters t_e and I_sp (F ∝ M²/t_e³), so the
    // rib is 115.7 mm, not 291 mm.
    assert_rel("t_rib0, composed [mm]", s.rows[0].t_rib_mm, 115.71, 1e-3);
}

#[test]
fn strip_width_actual_5_2() {
    // docs/baruna-findings.md §4(a): real Σ l·Δy = 529.8 kN (532.6 kN if the tip strip is kept).
    let s = sheet(&["strip_width=actual"]);
    assert_rel("Σ lift, tip zeroed [kN]", s.c1[1].shear_n / 1e3, 529.8, 1e-3);
    let s_tip = sheet(&["strip_width=actual", "tip_overrides=computed"]);
    assert_rel("Σ lift, tip kept [kN]", s_tip.c1[1].shear_n / 1e3, 532.6, 1e-3);

    // docs/baruna-findings.md §5 #2: V 2270.5 → 565.8 kN "(n = 3.15, row-0 duplicate dropped, workbook masses)".
    // Row 1 does not depend on row 0, so strip_width alone gives it there:
    let v1 = s.rows[1].combined_shear_n;
    let both = sheet(&["strip_width=actual", "root_row_duplicate=station"]);
    assert_eq!(both.rows[0].combined_shear_n, v1);
    // This implementation: 575.93 kN. The sheet's tip hand edit (CSF_tip := 0, tip_overrides on)
    // drops the tip row's wing + fuel weight (−10.14 kN at n = 3.15) from every shear; docs/baruna-findings.md
    // kept that weight while keeping the tip lift zeroed. Adding it back gives docs/baruna-findings.md' number:
    assert_rel("V0 [kN]", v1 / 1e3, 575.93, 1e-4);
    let tip_weight = s.b1[39].weight_n_n + s.b2[39].fuel_weight_n;
    assert_rel("tip row weight [kN]", tip_weight / 1e3, -10.141, 1e-3);
    assert_rel("V0 with the tip weight kept [kN]", (v1 + tip_weight) / 1e3, 565.8, TOL);
}

#[test]
fn moment_rule_exact_equals_the_moment_of_the_point_loads() {
    // Not a docs/baruna-findings.md §5 line: the trapezoid of point-load shears lends half of each row's own
    // load an arm about its station. The exact rule is Σ_{j>k} w_j (η_j − η_k) — checked directly,
    // alone and with everything corrected (arms in metres there).
    for (assignments, semi_span) in [(vec!["moment_rule=exact"], 1.0), (vec!["all=off"], 20.01)] {
        let s = sheet(&assignments);
        for k in [0, 1, 13, 30, 38] {
            let direct: f64 = (k + 1..40)
                .map(|j| {
                    let w = if s.quirks.is_on(Quirk::TipOverrides) && j == 39 { 0.0 } else { s.d1[j].net_load_n };
                    w * (s.d1[j].eta - s.d1[k].eta) * semi_span
                })
                .sum();
            assert_rel(&format!("{assignments:?} M_{k}"), s.d1[k].bending_nm, direct, 1e-12);
        }
    }
    assert_rel("M0 [kNm]", sheet(&["moment_rule=exact"]).rows[0].combined_moment_nm / 1e3, 721.956, 1e-5);
}

#[test]
fn root_row_as_station_5_3() {
    let s = sheet(&["root_row_duplicate=station"]);
    assert_rel("V0 [kN]", s.rows[0].combined_shear_n / 1e3, 2167.757, 1e-6);
    assert_eq!(s.rows[0].combined_shear_n, thesis().rows[1].combined_shear_n);
}

#[test]
fn ultimate_factor_5_4() {
    let s = sheet(&["ultimate_factor=ultimate"]);
    let r = &s.rows[0];
    assert_rel("V0 [kN]", r.combined_shear_n / 1e3, 3405.7, TOL);
    assert_rel("M0 [kNm]", r.combined_moment_nm / 1e3, 1125.5, TOL);
    assert_rel("t_skin0 [mm]", r.t_skin_mm, 3.256, TOL);
    assert_rel("t_front0 [mm]", r.t_front_mm, 14.227, TOL);
    assert_rel("t_rear0 [mm]", r.t_rear_mm, 14.227, TOL);
    // docs/baruna-findings.md: t_rib → 51.66 mm = 39.4235·1.5^(2/3): the crush load × 1.5² with the printed
    // panel thickness held. Composed, the 3.256 mm skin enters t_e and I_sp too (F ∝ M²/t_e³):
    assert_rel("t_rib0, printed I [mm]", rib_with_printed_panel_mm(r.combined_moment_nm), 51.66, TOL);
    assert_rel("t_rib0, composed [mm]", r.t_rib_mm, 45.831, 1e-4);
    // the torque is factored too (row 1; row 0 has none)
    assert_rel("T1 [N m]", s.rows[1].torque_nm, 1.5 * thesis().rows[1].torque_nm, 1e-12);
}

#[test]
fn n_precedence_fixed_5_5() {
    let s = sheet(&["n_precedence=fixed"]);
    assert_rel("N0 [N/m]", s.rows[0].compressive_load_n_per_m, 263_239.0, TOL);
    assert_rel("t_skin0 [mm]", s.rows[0].t_skin_mm, 2.8495, TOL);
    assert_rel("t_skin38 [mm]", s.rows[38].t_skin_mm, 0.271, TOL);
}

#[test]
fn torque_integrated_5_6() {
    let s = sheet(&["torque_integrated=integrated"]);
    assert_rel("T0 [kNm]", s.rows[0].torque_nm / 1e3, 141.7, TOL);
    // the sheet's torsion term with the integrated T (docs/baruna-findings.md §5 #7: "would give 181 406")
    assert_rel("q_T front, c/h form [N/m]", s.d2[0].q_torsion_front_n_per_m, 181_406.0, TOL);
    let printed_sum: f64 = thesis().d2.iter().map(|r| r.torque_nm).sum();
    assert_rel("Σ of the workbook strips [kNm]", printed_sum / 1e3, 167.4, TOL);
    let s = sheet(&["torque_integrated=integrated", "flight_condition=single"]);
    assert_rel("T0 at q = 21 879 Pa [kNm]", s.rows[0].torque_nm / 1e3, 412.0, TOL);
}

#[test]
fn torsion_flow_bredt_5_7() {
    let s = sheet(&["torsion_flow=bredt"]);
    let t = thesis();
    assert_rel("row 1 q_T, sheet [N/m]", t.d2[1].q_torsion_front_n_per_m, 10_648.0, TOL);
    assert_rel("row 1 q_T, Bredt [N/m]", s.d2[1].q_torsion_front_n_per_m, 1_459.0, TOL);
    let s = sheet(&["torsion_flow=bredt", "torque_integrated=integrated"]);
    assert_rel("q_T0 [N/m]", s.d2[0].q_torsion_front_n_per_m, 24_856.0, TOL);
    assert_rel("q_f0 [N/m]", s.rows[0].q_front_n_per_m, 1_042_100.0, TOL);
    assert_rel("q_r0 [N/m]", s.rows[0].q_rear_n_per_m, 1_266_662.0, TOL);
}

#[test]
fn eq_3_8_text_would_use_h_front_5_8() {
    // Not a switch (the sheet is right and the text wrong): the text's h_f in q_r would give
    // 1 017 244 N/m at the root instead of the table's 1 291 518.
    let t = thesis();
    let text = f::web_shear_flow_n_per_m(t.d2[0].shear_n, t.d2[0].h_front_m, -1.0, 0.0);
    assert_rel("q_r0 text", text, 1_017_244.0, 1e-6);
    assert_rel("q_r0 table", t.rows[0].q_rear_n_per_m, 1_291_518.0, 1e-6);
}

#[test]
fn web_exponent_h2_5_9() {
    let s = sheet(&["web_exponent=h2"]);
    assert_rel("t_front0 [mm]", s.rows[0].t_front_mm, 12.892, TOL);
    assert_rel("t_rear0 [mm]", s.rows[0].t_rear_mm, 11.906, TOL);
    assert_rel("t_front tip [mm]", s.rows[39].t_front_mm, 0.847, TOL);
    assert_rel("t_rear tip [mm]", s.rows[39].t_rear_mm, 0.787, TOL);
}

#[test]
fn isp_formula_box_5_10_to_12() {
    let s = sheet(&["isp_formula=box"]);
    assert_rel("I0 [m4]", s.rows[0].i_sp, 4.6129e-3, TOL);
    assert_rel("F0 [N]", s.rows[0].crush_load_n, 1005.6, TOL);
    assert_rel("t_rib0 [mm]", s.rows[0].t_rib_mm, 1.098, TOL);
    // §5 #12: with K = 0.904 (wide column) instead of 3.62 → 1.744 mm
    let r = &s.d3[0];
    let t_k = f::rib_thickness_m(r.crush_load_n, r.h_avg_m, 0.904, 7.3e10, s.d2[0].box_chord_m) * 1000.0;
    assert_rel("t_rib0, K = 0.904 [mm]", t_k, 1.744, TOL);
}

#[test]
fn wing_mass_weight_statement_5_13() {
    let s = sheet(&["wing_mass=weight_statement"]);
    let v0 = s.rows[0].combined_shear_n;
    // within 0.5 % of docs/baruna-findings.md' 2753.9 kN …
    assert_rel("V0 [kN]", v0 / 1e3, 2753.9, TOL);
    // … and the 0.17 % left is the tip row again: docs/baruna-findings.md removed the whole mass difference
    // (17 748.81 − 2103.75 kg)·g·n, including the tip row's share, which the sheet's CSF_tip := 0
    // never counted. Adding that share of the change back gives docs/baruna-findings.md' number exactly.
    assert_rel("V0 here [kN]", v0 / 1e3, 2749.144, 1e-6);
    let t = thesis();
    let tip_share_change = -(t.b1[39].weight_n_n - s.b1[39].weight_n_n);
    assert_rel("V0 with the tip row's change [kN]", (v0 + tip_share_change) / 1e3, 2753.9, 1e-4);
}

#[test]
fn tip_overrides_off_5_18() {
    let t = thesis();
    let s = sheet(&["tip_overrides=computed"]);
    // thesis: "0.163 mm at the tip" is row 38's value copied; computed, the tip has M = 0 → 0 mm
    assert_eq!(t.rows[39].t_skin_mm, t.rows[38].t_skin_mm);
    assert_eq!(s.rows[39].t_skin_mm, 0.0);
    assert_eq!(s.rows[39].t_rib_mm, 0.0);
    // the tip strip's lift and weight are both counted: V_tip = its own net load
    let q = 0.5 * 1.225 * 189.0_f64.powi(2);
    assert_rel("Lift tip [N]", s.c1[39].lift_n, q * 3.212711436 * 0.07723, 1e-12);
    assert_rel("V tip [N]", s.rows[39].combined_shear_n, s.d1[39].net_load_n, 1e-12);
    assert_eq!(s.b1[39].shear_n, s.b1[39].weight_n_n);
    assert!(s.c1[39].dl_n_per_m > 136.0);
}

#[test]
fn fuel_mb_tip_cell_5_19() {
    let t = thesis();
    assert_rel("thesis fuel Mb tip [N m]", t.b2[39].mb_nm, 2317.787957, 1e-9);
    let s = sheet(&["fuel_mb_tip=zero"]);
    assert_eq!(s.b2[39].mb_nm, 0.0);
    for k in [0, 20, 39] {
        assert_rel("fuel BM shift", s.b2[k].bending_nm - t.b2[k].bending_nm, -2317.787957, 1e-8);
    }
}

#[test]
fn inertia_trapezoid_5_20() {
    assert_rel("thesis inertia BM0 [N m]", thesis().b1[0].bending_nm, -108726.6942, 1e-9);
    let s = sheet(&["inertia_half_rectangle=rule"]);
    assert_rel("inertia BM0 [N m]", s.b1[0].bending_nm, -210_600.0, TOL);
}

#[test]
fn engine_actual_weight_5_21() {
    let s = sheet(&["engine_n_squared=n"]);
    assert_rel("PW actual [N]", s.b3[13].actual_weight_n, -60_566.94, 1e-12);
    assert_rel("PW actual thesis [N]", thesis().b3[29].actual_weight_n, -190_785.861, 1e-12);
}

#[test]
fn flight_condition_single_5_16() {
    let s = sheet(&["flight_condition=single"]);
    let ratio = (1.225 * 189.0_f64.powi(2)) / (0.6601 * 151.0_f64.powi(2));
    assert_rel("T1 [N m]", s.rows[1].torque_nm, thesis().rows[1].torque_nm * ratio, 1e-12);
    assert_rel("T1 [N m]", s.rows[1].torque_nm, 24_180.0, TOL);
    assert_eq!(s.rows[0].torque_nm, 0.0);
    assert_eq!(s.d2[5].v_m_per_s, 189.0);
}

#[test]
fn lift_trim_5_17() {
    // the lift the sheet sums (here: unit strips, row-0 duplicate, tip zeroed) becomes MTOW·g/2
    let s = sheet(&["lift_trim=trimmed"]);
    assert_rel("Σ lift [N]", s.c1[0].shear_n, 144_560.0 * 9.81 / 2.0, 1e-12);
    assert_rel("trim factor", s.factors.lift_trim_factor, 709_066.8 / 1_080_293.354, 1e-6);
}

#[test]
fn mass_distribution_conserves_the_half_wing_mass() {
    // alone: no effect (unit strips and the duplicate row make per-row = per-span shares)
    assert_eq!(sheet(&["mass_distribution=span"]).rows, thesis().rows);
    // with the root row a station, the sheet's shares lose row 0's 688.42 kg; per span they do not
    let rows_only = sheet(&["root_row_duplicate=station"]);
    let span = sheet(&["root_row_duplicate=station", "mass_distribution=span"]);
    let total = |s: &ThesisSheet| s.b1.iter().map(|r| r.wing_mass_kg).sum::<f64>();
    assert_rel("wing mass, rows [kg]", total(&rows_only), 17_748.81 - 688.4212854, 1e-9);
    assert_rel("wing mass, span [kg]", total(&span), 17_748.81, 1e-12);
}

#[test]
fn fuel_section_keeps_the_total_5_15() {
    for s in [thesis(), sheet(&["fuel_section=box"])] {
        let total: f64 = s.b2.iter().map(|r| r.fuel_weight_n).sum();
        assert_rel("Σ fuel weight [N]", total, -472_978.359, 1e-12);
    }
    let s = sheet(&["fuel_section=box"]);
    assert_eq!(s.b2[0].fuel_depth_m, 0.9975);
    assert_rel("V0 [kN]", s.rows[0].combined_shear_n / 1e3, 2270.1285, 1e-6);
}

// ---------------------------------------------------------------- §6 consistent chain

/// docs/baruna-findings.md §6: strips in metres (edges at mid-points, 0 and b/2), row 0 a station, masses per
/// unit span, engines point loads, arms in metres, torque ∫q_c c² cm dy, sizing §5 #5, 7, 9, 10–12
/// — everything corrected except the switches listed.
fn variant(kept: &[&str], corrected: &[&str]) -> ThesisSheet {
    let mut a = vec!["all=off".to_string()];
    a.extend(kept.iter().map(|k| format!("{k}=on")));
    a.extend(corrected.iter().map(|k| format!("{k}=off")));
    let q = Quirks::from_assignments(&a).expect("valid");
    compute(&read_inputs(), &q).expect("valid")
}

const A_KEPT: [&str; 5] = ["ultimate_factor", "lift_trim", "flight_condition", "wing_mass", "fuel_section"];

struct Expected {
    v_kn: f64,
    m_knm: f64,
    t_knm: f64,
    n_kn_per_m: f64,
    t_skin: f64,
    t_fs: f64,
    t_rs: f64,
    i_box: f64,
    f_crush: f64,
    t_rib: f64,
}

fn check_variant(name: &str, s: &ThesisSheet, e: Expected) {
    let r = &s.rows[0];
    assert_rel(&format!("{name} V0"), r.combined_shear_n / 1e3, e.v_kn, TOL);
    assert_rel(&format!("{name} M0"), r.combined_moment_nm / 1e3, e.m_knm, TOL);
    assert_rel(&format!("{name} T0"), r.torque_nm / 1e3, e.t_knm, TOL);
    assert_rel(&format!("{name} N0"), r.compressive_load_n_per_m / 1e3, e.n_kn_per_m, TOL);
    assert_rel(&format!("{name} t_skin"), r.t_skin_mm, e.t_skin, TOL);
    assert_rel(&format!("{name} t_fs"), r.t_front_mm, e.t_fs, TOL);
    assert_rel(&format!("{name} t_rs"), r.t_rear_mm, e.t_rs, TOL);
    assert_rel(&format!("{name} I_box"), r.i_sp, e.i_box, TOL);
    assert_rel(&format!("{name} F_crush"), r.crush_load_n, e.f_crush, TOL);
    assert_rel(&format!("{name} t_rib"), r.t_rib_mm, e.t_rib, TOL);
}

#[test]
fn variant_a_strips_in_metres() {
    let e = Expected {
        v_kn: 535.0,
        m_knm: 2852.1,
        t_knm: 141.7,
        n_kn_per_m: 1000.6,
        t_skin: 4.447,
        t_fs: 8.229,
        t_rs: 7.148,
        i_box: 6.891e-3,
        f_crush: 9.73e3,
        t_rib: 2.340,
    };
    check_variant("A", &variant(&A_KEPT, &[]), e);
}

#[test]
fn variant_b_ultimate() {
    let e = Expected {
        v_kn: 802.5,
        m_knm: 4278.2,
        t_knm: 212.5,
        n_kn_per_m: 1500.9,
        t_skin: 5.091,
        t_fs: 9.420,
        t_rs: 8.182,
        i_box: 7.806e-3,
        f_crush: 1.93e4,
        t_rib: 2.942,
    };
    check_variant("B", &variant(&A_KEPT, &["ultimate_factor"]), e);
}

#[test]
fn variant_c_trimmed_lift() {
    let s = variant(&A_KEPT, &["ultimate_factor", "lift_trim"]);
    let e = Expected {
        v_kn: 1636.5,
        m_knm: 10275.5,
        t_knm: 212.5,
        n_kn_per_m: 3605.0,
        t_skin: 6.817,
        t_fs: 11.751,
        t_rs: 10.530,
        i_box: 1.026e-2,
        f_crush: 8.48e4,
        t_rib: 4.816,
    };
    check_variant("C", &s, e);
    // §6: cover stress N/t_e = 500 MPa (> σ_ult 469 MPa), web shear 66/85 MPa
    let r = &s.rows[0];
    assert_rel(
        "C cover stress [MPa]",
        r.compressive_load_n_per_m / (r.eq_panel_thickness_mm / 1000.0) / 1e6,
        500.0,
        TOL,
    );
    assert_rel("C front web stress [MPa]", r.q_front_n_per_m / (r.t_front_mm / 1000.0) / 1e6, 66.0, 0.01);
    assert_rel("C rear web stress [MPa]", r.q_rear_n_per_m / (r.t_rear_mm / 1000.0) / 1e6, 85.0, 0.01);
}

#[test]
fn variant_d_table_3_7_wing_mass() {
    let e = Expected {
        v_kn: 2361.7,
        m_knm: 15913.2,
        t_knm: 212.5,
        n_kn_per_m: 5582.9,
        t_skin: 7.887,
        t_fs: 13.214,
        t_rs: 11.950,
        i_box: 1.178e-2,
        f_crush: 1.77e5,
        t_rib: 6.157,
    };
    check_variant("D", &variant(&A_KEPT, &["ultimate_factor", "lift_trim", "wing_mass"]), e);
}

#[test]
fn variant_e_torque_at_lift_q() {
    let e = Expected {
        v_kn: 1636.5,
        m_knm: 10275.5,
        t_knm: 617.9,
        n_kn_per_m: 3605.0,
        t_skin: 6.817,
        t_fs: 12.102,
        t_rs: 10.243,
        i_box: 1.026e-2,
        f_crush: 8.48e4,
        t_rib: 4.816,
    };
    check_variant("E", &variant(&A_KEPT, &["ultimate_factor", "lift_trim", "flight_condition"]), e);
}

// ---------------------------------------------------------------- comparison and parsing

#[test]
fn comparison_rows_follow_the_switches() {
    let inputs = read_inputs();
    let rows = method_comparison(&inputs).expect("valid");
    assert_eq!(rows.len(), 2 + Quirk::ALL.len());
    assert_eq!(rows[0].quirks, Some(Quirks::all_on()));
    assert_rel("(a) V", rows[0].root.v, 2_270_488.312, 1e-9);
    let by_label = |l: &str| rows.iter().find(|r| r.label == l).unwrap_or_else(|| panic!("no row {l}"));
    assert_rel("(b) lever_arm M", by_label("(b) lever_arm=metres").root.m / 1e3, 15_014.0, TOL);
    assert_rel("(b) isp t_rib [m]", by_label("(b) isp_formula=box").root.t_rib, 1.098e-3, TOL);
    let c = rows.last().expect("(c)");
    assert_eq!(c.quirks, Some(Quirks::all_off()));
    for r in &rows {
        println!("{:<40} V {:>9.1} kN  M {:>9.1} kNm  T {:>7.1} kNm  N {:>8.1} kN/m  t_skin {:>7.3}  t_f {:>7.3}  t_r {:>7.3}  t_rib {:>8.3} mm",
            r.label, r.root.v / 1e3, r.root.m / 1e3, r.root.t / 1e3, r.root.n / 1e3,
            r.root.t_skin * 1e3, r.root.t_front * 1e3, r.root.t_rear * 1e3, r.root.t_rib * 1e3);
    }
}

#[test]
fn quirk_arguments_parse_with_clear_errors() {
    let q = Quirks::from_assignments(["lever_arm=metres", "strip_width=actual", "web_exponent=h2"]).expect("valid");
    assert_eq!(q.corrected(), vec![Quirk::LeverArm, Quirk::StripWidth, Quirk::WebExponent]);
    let q = Quirks::from_assignments(["tip_overrides=off", "tip_overrides=on"]).expect("valid");
    assert_eq!(q, Quirks::all_on());
    match Quirks::from_assignments(["lever_arms=metres"]) {
        Err(QuirkError::UnknownName { found, valid }) => {
            assert_eq!(found, "lever_arms");
            assert!(valid.starts_with("lever_arm, strip_width, moment_rule"), "{valid}");
        }
        other => panic!("expected an unknown-name error, got {other:?}"),
    }
    let e = Quirks::from_assignments(["web_exponent=h3"]).unwrap_err();
    assert_eq!(e.to_string(), "quirk 'web_exponent': expected one of on|off|h|h2, found 'h3'");
    assert!(matches!(Quirks::from_assignments(["web_exponent"]), Err(QuirkError::Syntax(_))));
    // inputs that are not a thesis sheet are rejected with row and column, never a panic
    let mut bad = LegacyInputs::thesis();
    bad.rows[5].chord_m = f64::NAN;
    let e = compute(&bad, &Quirks::all_on()).unwrap_err();
    assert_eq!(e.to_string(), "Legacy row 5, column 'chord': expected a number, found NaN");
}
