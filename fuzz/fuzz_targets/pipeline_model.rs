//! The structured random aircraft of the `pipeline` fuzz target, and the property it checks.
//! Shared with `tests/robustness_fuzz_regressions.rs`, which replays every crash found.

use arbitrary::{Result, Unstructured};
use wingbox::model::{
    example, validate, CasesMode, FuelTank, LiftScaling, LoadCaseSpec, MassCase, PointMass, Regulation,
};

/// A number: mostly log-uniform in [lo, hi] (plausible), sometimes any bit pattern, zero or a
/// value just outside the range, so both validation and the formulas get probed.
fn num(u: &mut Unstructured, lo: f64, hi: f64) -> Result<f64> {
    Ok(match u.int_in_range(0u8..=15)? {
        0 => f64::from_bits(u.arbitrary()?),
        1 => 0.0,
        2 => -lo.abs().max(1e-3) * (1.0 + f64::from(u.int_in_range(0u8..=9)?)),
        3 => hi * 1e3,
        _ => {
            let t = f64::from(u.arbitrary::<u16>()?) / f64::from(u16::MAX);
            if lo > 0.0 {
                lo * (hi / lo).powf(t)
            } else {
                lo + (hi - lo) * t
            }
        }
    })
}

pub fn model(u: &mut Unstructured) -> Result<wingbox::model::Aircraft> {
    let n = u.int_in_range(2usize..=40)?;
    let mut ac = example::rectangular_wing(n);
    let semi = num(u, 0.2, 40.0)?;
    ac.span_m = 2.0 * semi;
    ac.s_ref_m2 = num(u, 0.05, 900.0)?;
    ac.mac_m = num(u, 0.05, 15.0)?;
    ac.mtow_kg = num(u, 1.0, 6e5)?;
    ac.cl_max = num(u, 0.3, 4.0)?;
    ac.cl_min = -num(u, 0.1, 3.0)?;
    ac.cl_alpha_per_rad = num(u, 1.0, 7.0)?;
    ac.regulation = match u.int_in_range(0u8..=4)? {
        0 => Regulation::Part25,
        1 => Regulation::Part23Normal,
        2 => Regulation::Part23Utility,
        3 => Regulation::Part23Acrobatic,
        _ => Regulation::Custom,
    };
    ac.speeds.vc_mps = if u.ratio(1, 8)? { None } else { Some(num(u, 5.0, 350.0)?) };
    ac.speeds.vd_mps = if u.arbitrary()? { None } else { Some(num(u, 6.0, 450.0)?) };
    ac.speeds.va_mps = if u.arbitrary()? { None } else { Some(num(u, 3.0, 300.0)?) };
    ac.speeds.vb_mps = if u.ratio(1, 4)? { Some(num(u, 3.0, 300.0)?) } else { None };
    ac.n_pos = if u.ratio(1, 4)? { Some(num(u, 1.0, 10.0)?) } else { None };
    ac.n_neg = if u.ratio(1, 4)? { Some(-num(u, 0.1, 5.0)?) } else { None };
    ac.altitudes_m = (0..u.int_in_range(1usize..=3)?).map(|_| num(u, -600.0, 19_000.0)).collect::<Result<_>>()?;
    ac.safety_factor = num(u, 1.0, 3.0)?;
    let front = num(u, 0.0, 0.5)?;
    let rear = num(u, 0.3, 1.0)?;
    ac.layout.front_spar_frac = front;
    ac.layout.rear_spar_frac = rear;
    ac.layout.reference_axis_frac = if u.arbitrary()? { 0.5 * (front + rear) } else { num(u, 0.0, 1.0)? };
    ac.stiffening.stringer_pitch_m = num(u, 0.01, 1.0)?;
    ac.stiffening.stringer_area_m2 = if u.arbitrary()? { 0.0 } else { num(u, 1e-6, 1e-2)? };
    ac.stiffening.rib_pitch_m = num(u, 0.05, 3.0)?;
    ac.stiffening.web_stiffener_pitch_m = if u.arbitrary()? { None } else { Some(num(u, 0.01, 2.0)?) };
    for m in [
        &mut ac.materials.upper_skin,
        &mut ac.materials.lower_skin,
        &mut ac.materials.stringer,
        &mut ac.materials.spar,
        &mut ac.materials.rib,
    ] {
        if u.ratio(1, 3)? {
            m.e_pa = num(u, 1e9, 4e11)?;
            m.nu = num(u, 0.05, 0.49)?;
            m.g_pa = m.e_pa / (2.0 * (1.0 + m.nu));
            m.fty_pa = num(u, 1e7, 2e9)?;
            m.ftu_pa = m.fty_pa * num(u, 1.0, 1.5)?;
            m.fcy_pa = m.fty_pa;
            m.fsu_pa = 0.6 * m.ftu_pa;
            m.density_kg_m3 = num(u, 100.0, 20_000.0)?;
        }
    }
    ac.buckling.k_skin = num(u, 0.5, 10.0)?;
    ac.buckling.k_web = num(u, 0.5, 10.0)?;
    ac.buckling.k_rib = Some(num(u, 0.5, 10.0)?);
    ac.min_gauge.skin_m = num(u, 1e-4, 5e-3)?;
    ac.min_gauge.web_m = num(u, 1e-4, 5e-3)?;
    ac.min_gauge.rib_m = num(u, 1e-4, 5e-3)?;
    if u.ratio(1, 4)? {
        ac.gauges.skin_m = (0..u.int_in_range(1usize..=5)?).map(|_| num(u, 1e-4, 1e-2)).collect::<Result<_>>()?;
        ac.gauges.skin_m.sort_by(f64::total_cmp);
    }
    ac.wing_lift_fraction = num(u, 0.0, 1.2)?;
    ac.lift_scaling = if u.ratio(1, 4)? { LiftScaling::AsGiven } else { LiftScaling::Trim };

    // stations: y increasing to the tip (or a scrambled order), chord and depths
    let mut y = 0.0f64;
    let steps: Vec<f64> = (0..n).map(|_| num(u, 0.01, 1.0)).collect::<Result<_>>()?;
    let total: f64 = steps.iter().skip(1).sum();
    for (i, st) in ac.stations.iter_mut().enumerate() {
        if i > 0 {
            y += steps[i] / total * semi;
        }
        st.y_m = if u.ratio(1, 64)? { num(u, -1.0, 2.0 * semi)? } else { y };
        st.chord_m = num(u, 0.02, 15.0)?;
        let tc = num(u, 0.02, 0.3)?;
        st.h_front_m = if u.ratio(1, 32)? { num(u, 0.0, 1.0)? } else { tc * st.chord_m };
        st.h_rear_m = if u.ratio(1, 32)? { num(u, 0.0, 1.0)? } else { 0.8 * tc * st.chord_m };
        st.cl = num(u, -0.5, 1.5)?;
        st.cm = num(u, -0.2, 0.1)?;
        st.x_le_m = num(u, 0.0, 20.0)?;
        st.mass_kg_per_m = if u.arbitrary()? { 0.0 } else { num(u, 0.1, 2000.0)? };
        st.x_cg_frac = num(u, 0.0, 1.0)?;
        if u.ratio(1, 16)? {
            st.design.t_skin_upper_m = Some(num(u, 1e-4, 2e-2)?);
            st.design.t_rib_m = Some(num(u, 1e-4, 2e-2)?);
        }
    }
    let (y0, y1) = (ac.stations[0].y_m, ac.stations[n - 1].y_m);
    ac.tanks = (0..u.int_in_range(0usize..=2)?)
        .map(|k| -> Result<FuelTank> {
            let a = y0 + (y1 - y0) * num(u, 0.0, 0.9)?;
            Ok(FuelTank {
                name: format!("t{k}"),
                y_start_m: a,
                y_end_m: a + (y1 - a) * num(u, 0.05, 1.0)?,
                capacity_kg: num(u, 0.0, 0.2 * ac.mtow_kg.abs().min(1e9))?,
                usable_frac: num(u, 0.5, 1.0)?,
            })
        })
        .collect::<Result<_>>()?;
    ac.point_masses = (0..u.int_in_range(0usize..=3)?)
        .map(|k| -> Result<PointMass> {
            Ok(PointMass {
                name: format!("p{k}"),
                y_m: y0 + (y1 - y0) * num(u, 0.0, 1.0)?,
                x_m: num(u, 0.0, 20.0)?,
                mass_kg: num(u, 0.0, 0.2 * ac.mtow_kg.abs().min(1e9))?,
                pitch_inertia_kgm2: 0.0,
                cases: None,
            })
        })
        .collect::<Result<_>>()?;
    let tanks = ac.tanks.len();
    ac.mass_cases = (0..u.int_in_range(1usize..=3)?)
        .map(|k| -> Result<MassCase> {
            Ok(MassCase {
                name: format!("M{k}"),
                mass_kg: if k == 0 { ac.mtow_kg } else { ac.mtow_kg * num(u, 0.3, 1.0)? },
                fuel_fill: (0..tanks).map(|_| num(u, 0.0, 1.0)).collect::<Result<_>>()?,
            })
        })
        .collect::<Result<_>>()?;
    ac.mzfw_kg = if u.ratio(1, 3)? { Some(ac.mtow_kg * num(u, 0.5, 1.0)?) } else { None };
    ac.cases_mode = match u.int_in_range(0u8..=3)? {
        0 => CasesMode::Explicit,
        1 => CasesMode::Both,
        _ => CasesMode::Generated,
    };
    ac.explicit_cases = (0..u.int_in_range(0usize..=3)?)
        .map(|k| -> Result<LoadCaseSpec> {
            Ok(LoadCaseSpec {
                id: format!("X{k}"),
                mass_case: "M0".into(),
                n: num(u, -3.0, 6.0)?,
                v_eas_mps: num(u, 5.0, 300.0)?,
                altitude_m: num(u, 0.0, 12_000.0)?,
            })
        })
        .collect::<Result<_>>()?;
    Ok(ac)
}

/// The property of the pipeline target on one input: no panic; an accepted model gives finite
/// results or an error that is not a non-finite result.
pub fn check(data: &[u8]) {
    let mut u = Unstructured::new(data);
    let Ok(mut ac) = model(&mut u) else { return };
    let Ok(w) = validate::validate(&ac, &Default::default()) else { return };
    ac.warnings.extend(w);
    let Ok((_, cases)) = wingbox::analysis::load_cases(&ac) else { return };
    match wingbox::analysis::standard::run(&ac, cases) {
        Ok(r) => {
            for c in &r.loads.cases {
                assert!(c.v_n.iter().chain(&c.m_nm).chain(&c.t_nm).all(|v| v.is_finite()));
            }
            for (_, comp) in r.sizing.sized.iter() {
                for c in comp {
                    assert!(c.thickness_m.is_finite() && c.thickness_m > 0.0, "{c:?}");
                }
            }
            assert!(r.sizing.mass.wing_kg.is_finite());
        }
        Err(e) => {
            let text = e.to_string();
            assert!(
                !text.contains("non-finite"),
                "validation accepted a model whose results went non-finite: {text}\n{ac:#?}"
            );
        }
    }
}
