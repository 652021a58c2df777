//! Numerical robustness of the whole analysis (`loads::compute` → `sizing::size` on a model,
//! not single formulas): monotonic in the load, scale-invariant where the physics is linear,
//! convergent under station refinement, and free of divisions by zero at the tip or at a
//! zero-depth station (which validation refuses instead).

use proptest::prelude::*;
use wingbox::analysis::cases::explicit_cases;
use wingbox::loads::{self, LoadEnvelope, SpanLoads};
use wingbox::model::validate::validate;
use wingbox::model::{example, Aircraft, CasesMode, LoadCaseSpec, PointMass};
use wingbox::sizing::{self, Criterion};

/// A tapered wing with explicit cases (fixed n and v, so the loads are linear in the masses),
/// wing mass, two point masses and no pitching moment.
fn wing(n_stations: usize, taper: f64, mass_per_span: f64, engine_kg: f64, stringer_area_m2: f64) -> Aircraft {
    let mut ac = example::rectangular_wing(n_stations);
    let semi = ac.semi_span_m();
    for st in &mut ac.stations {
        let eta = st.y_m / semi;
        st.chord_m = 2.0 * (1.0 - (1.0 - taper) * eta);
        st.h_front_m = 0.12 * st.chord_m;
        st.h_rear_m = 0.10 * st.chord_m;
        st.x_le_m = 0.3 * st.y_m; // swept
        st.mass_kg_per_m = mass_per_span * (1.0 - 0.5 * eta);
        st.cl = 0.6 * (1.0 - eta * eta).max(0.0).sqrt() + 0.05;
        st.cm = 0.0;
    }
    ac.stiffening.stringer_area_m2 = stringer_area_m2;
    ac.point_masses = vec![
        PointMass {
            name: "engine".into(),
            y_m: 0.3 * semi,
            x_m: 0.5,
            mass_kg: engine_kg,
            pitch_inertia_kgm2: 0.0,
            cases: None,
        },
        PointMass {
            name: "tip tank".into(),
            y_m: semi,
            x_m: 3.0,
            mass_kg: 0.2 * engine_kg,
            pitch_inertia_kgm2: 0.0,
            cases: None,
        },
    ];
    ac.cases_mode = CasesMode::Explicit;
    ac.explicit_cases = vec![
        LoadCaseSpec { id: "pull-up".into(), mass_case: "MTOW".into(), n: 3.0, v_eas_mps: 90.0, altitude_m: 0.0 },
        LoadCaseSpec { id: "push-over".into(), mass_case: "MTOW".into(), n: -1.2, v_eas_mps: 110.0, altitude_m: 0.0 },
    ];
    ac
}

fn run(ac: &Aircraft) -> (SpanLoads, sizing::Sizing) {
    validate(ac, &Default::default()).unwrap();
    let cases = explicit_cases(ac);
    let l = loads::compute(ac, &cases);
    let s = sizing::size(ac, &cases, &l);
    (l, s)
}

/// Size `ac` under the loads `l` (the fuel head on tank-end ribs from its explicit cases).
fn size_under(ac: &Aircraft, l: &SpanLoads) -> sizing::Sizing {
    sizing::size(ac, &explicit_cases(ac), l)
}

/// The same loads times `factor` (cases and envelope).
fn scaled(l: &SpanLoads, factor: f64) -> SpanLoads {
    let mut out = l.clone();
    let mut env = LoadEnvelope::new(l.envelope.m.max.len());
    for (i, c) in out.cases.iter_mut().enumerate() {
        for v in c.v_n.iter_mut().chain(c.m_nm.iter_mut()).chain(c.t_nm.iter_mut()) {
            *v *= factor;
        }
        env.add(i, c);
    }
    out.envelope = env;
    out
}

fn thicknesses(s: &sizing::Sizing) -> Vec<(&'static str, usize, f64)> {
    s.sized
        .iter()
        .into_iter()
        .flat_map(|(name, comp)| comp.iter().enumerate().map(move |(i, c)| (name, i, c.thickness_m)))
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// More load never gives less thickness, for every component at every station.
    #[test]
    fn sizing_is_monotonic_in_the_load(
        n in 3usize..30,
        taper in 0.2f64..1.0,
        mass in 0.0f64..200.0,
        engine in 0.0f64..400.0,
        area in prop_oneof![Just(0.0), 1e-5f64..4e-4],
        factor in 1.0f64..20.0,
    ) {
        let ac = wing(n, taper, mass, engine, area);
        let (l, s) = run(&ac);
        let bigger = size_under(&ac, &scaled(&l, factor));
        for ((name, i, t), (_, _, t2)) in thicknesses(&s).into_iter().zip(thicknesses(&bigger)) {
            prop_assert!(t2 >= t * (1.0 - 1e-12), "{name} at station {i}: {t} m under the load, {t2} m under {factor} × the load");
        }
    }

    /// Doubling every running load and every point mass (wing mass per span, aircraft mass with
    /// trimmed lift, engines) doubles V and M exactly: the integration is linear.
    #[test]
    fn doubling_the_masses_doubles_v_and_m_exactly(
        n in 2usize..40,
        taper in 0.2f64..1.0,
        mass in 0.0f64..200.0,
        engine in 0.0f64..400.0,
    ) {
        let ac = wing(n, taper, mass, engine, 0.0);
        let mut twice = ac.clone();
        twice.mtow_kg *= 2.0;
        for m in &mut twice.mass_cases { m.mass_kg *= 2.0; }
        for st in &mut twice.stations { st.mass_kg_per_m *= 2.0; }
        for p in &mut twice.point_masses { p.mass_kg *= 2.0; }
        let cases = explicit_cases(&ac);
        let (a, b) = (loads::compute(&ac, &cases), loads::compute(&twice, &cases));
        for (ca, cb) in a.cases.iter().zip(&b.cases) {
            for (x, y) in ca.v_n.iter().zip(&cb.v_n).chain(ca.m_nm.iter().zip(&cb.m_nm)).chain(ca.t_nm.iter().zip(&cb.t_nm)) {
                prop_assert_eq!(2.0 * x, *y);
            }
        }
    }

    /// Thickness laws scale as their formulas say when every load is multiplied by λ: strength
    /// criteria ∝ λ, plate buckling (plain skin, webs) ∝ λ^(1/3).
    #[test]
    fn thickness_laws_scale_as_their_formulas(
        n in 3usize..25,
        taper in 0.3f64..1.0,
        mass in 0.0f64..100.0,
        lambda in 1.5f64..50.0,
    ) {
        let mut ac = wing(n, taper, mass, 100.0, 0.0);
        // the laws of one design (a tension-field web's allowable depends on k, not a power law)
        ac.spars.web_design = wingbox::model::WebDesign::ShearResistant;
        let (l, s) = run(&ac);
        let big = size_under(&ac, &scaled(&l, lambda));
        let comps = [("skin_upper", &s.sized.skin_upper, &big.sized.skin_upper), ("skin_lower", &s.sized.skin_lower, &big.sized.skin_lower),
                     ("web_front", &s.sized.web_front, &big.sized.web_front), ("web_rear", &s.sized.web_rear, &big.sized.web_rear)];
        for (name, small, large) in comps {
            for (i, (a, b)) in small.iter().zip(large.iter()).enumerate() {
                for (ca, cb) in a.checks.iter().zip(&b.checks) {
                    prop_assert_eq!(ca.criterion, cb.criterion);
                    let expected = match ca.criterion {
                        Criterion::CompressionStrength | Criterion::TensionStrength | Criterion::TensionYieldLimit | Criterion::ShearStrength => lambda,
                        Criterion::SkinBuckling | Criterion::ShearBuckling => lambda.cbrt(),
                        _ => continue,
                    };
                    if ca.required_m == 0.0 {
                        prop_assert_eq!(cb.required_m, 0.0);
                        continue;
                    }
                    let ratio = cb.required_m / ca.required_m;
                    prop_assert!((ratio / expected - 1.0).abs() < 1e-9, "{name} station {i} {:?}: ratio {ratio}, expected {expected}", ca.criterion);
                }
            }
        }
    }
}

/// Root bending moment and root skin under an elliptic lift converge as the stations are
/// refined: the error against the finest grid (2049 stations) falls at least 2× per doubling of
/// the stations (measured: 2.7–2.9×, order 1.5, the √(1−η²) lift being singular in slope at
/// the tip) and is below 0.1 % at 257 stations.
#[test]
fn root_loads_converge_under_station_refinement() {
    let at = |n: usize| {
        let ac = wing(n, 1.0, 50.0, 0.0, 0.0);
        let (l, s) = run(&ac);
        (l.envelope.m.max[0], s.sized.skin_upper[0].required_m)
    };
    let (m_ref, t_ref) = at(2049);
    let mut prev: Option<(f64, f64)> = None;
    for n in [17, 33, 65, 129, 257] {
        let (m, t) = at(n);
        let (em, et) = (((m - m_ref) / m_ref).abs(), ((t - t_ref) / t_ref).abs());
        eprintln!("{n} stations: root M {m:.6e} (error {em:.2e}), root skin {t:.6e} m (error {et:.2e})");
        if let Some((pm, pt)) = prev {
            assert!(em < pm / 2.0 || em < 1e-9, "M error {em} at {n} stations after {pm}");
            assert!(et < pt / 2.0 || et < 1e-9, "t error {et} at {n} stations after {pt}");
        }
        prev = Some((em, et));
    }
    let (em, et) = prev.unwrap();
    assert!(em < 1e-3 && et < 1e-3, "{em} {et}");
}

/// At the tip V = M = T = 0: every component falls to its minimum gauge, every number stays
/// finite, the rib crushing load is zero (not 0/0).
#[test]
fn the_tip_is_finite_and_at_minimum_gauge() {
    let ac = wing(11, 0.3, 80.0, 0.0, 0.0);
    let mut ac = ac;
    ac.point_masses.clear();
    let (l, s) = run(&ac);
    let tip = ac.stations.len() - 1;
    assert_eq!((l.envelope.m.max[tip], l.envelope.v.max[tip]), (0.0, 0.0));
    assert_eq!(s.loads.f_crush[tip].0, 0.0);
    for (name, comp) in s.sized.iter() {
        let c = &comp[tip];
        assert!(c.thickness_m.is_finite(), "{name}");
        assert_eq!(c.governing, Criterion::MinimumGauge, "{name}");
    }
    for (name, comp) in s.sized.iter() {
        assert!(comp.iter().all(|c| c.thickness_m.is_finite() && c.required_m.is_finite()), "{name}");
    }
}

/// A zero-depth or zero-chord station, or a spar at the leading edge with depths from t_c, is
/// refused by validation with the station named: the sizing never divides by it.
#[test]
fn zero_depth_and_zero_chord_are_validation_errors() {
    let base = wing(5, 0.5, 10.0, 0.0, 0.0);
    let mut a = base.clone();
    let tip = a.stations.len() - 1;
    a.stations[tip].h_front_m = 0.0;
    let e = validate(&a, &Default::default()).unwrap_err().to_string();
    assert!(e.contains("front spar depth h_front is 0 m"), "{e}");
    let mut b = base.clone();
    b.stations[tip].chord_m = 0.0;
    let e = validate(&b, &Default::default()).unwrap_err().to_string();
    assert!(e.contains("chord must be positive"), "{e}");
    let mut c = base.clone();
    c.layout.front_spar_frac = 0.4;
    c.layout.rear_spar_frac = 0.4;
    let e = validate(&c, &Default::default()).unwrap_err().to_string();
    assert!(e.contains("rear_spar (0.4) must lie aft of front_spar (0.4)"), "{e}");
    let mut d = base;
    d.stations[2].h_rear_m = f64::NAN;
    let e = validate(&d, &Default::default()).unwrap_err().to_string();
    assert!(e.contains("h_rear is NaN, expected a finite number"), "{e}");
}
