//! Every check of `model::validate` on a model built in code (as a library user or the fuzzer
//! builds one): each error with its message, each warning, the envelope speed order and the
//! finite-results check. The same checks on files are in `bad_input_corpus.rs`.

use wingbox::analysis::finite::check_finite_results;
use wingbox::envelope::check_envelope;
use wingbox::model::validate::{validate, Origin};
use wingbox::model::{example, Aircraft, FuelTank, LoadCaseSpec, MassCase, PointMass};

fn base() -> Aircraft {
    example::rectangular_wing(5)
}

fn err(ac: &Aircraft) -> String {
    validate(ac, &Origin::default()).expect_err("validation should fail").to_string()
}

fn warnings(ac: &Aircraft) -> Vec<String> {
    validate(ac, &Origin::default()).expect("validation should pass")
}

#[test]
fn the_example_wing_is_clean() {
    assert_eq!(warnings(&base()), Vec::<String>::new());
}

#[test]
fn non_finite_values_are_named_with_their_station() {
    let mut ac = base();
    ac.stations[3].source_row = 5;
    ac.stations[3].cm = f64::INFINITY;
    let e = err(&ac);
    assert!(e.contains("model: Stations row 5: cm is inf, expected a finite number"), "{e}");
    let mut ac = base();
    ac.materials.spar.e_pa = f64::NAN;
    assert!(err(&ac).contains("material 'AL2024-T3': E is NaN"), "{}", err(&ac));
    let mut ac = base();
    ac.speeds.vd_mps = Some(f64::NAN);
    assert!(err(&ac).contains("vd is NaN"));
}

#[test]
fn magnitudes_beyond_any_aircraft_are_refused() {
    let mut ac = base();
    ac.point_masses.push(PointMass {
        name: "engine".into(),
        y_m: 2.0,
        x_m: -4.5e129,
        mass_kg: 10.0,
        pitch_inertia_kgm2: 0.0,
        cases: None,
    });
    assert!(err(&ac).contains("point mass 'engine': x = -4.5000e129 m is beyond any aircraft"), "{}", err(&ac));
    let mut ac = base();
    ac.safety_factor = 1e131;
    assert!(err(&ac).contains("safety_factor = 1.0000e131 is beyond any aircraft"), "{}", err(&ac));
    let mut ac = base();
    ac.buckling.k_web = 1.265e-321;
    assert!(err(&ac).contains("k_web = 1.2648e-321 is too small to analyse"), "{}", err(&ac));
    let mut ac = base();
    ac.mtow_kg = 2e9;
    assert!(err(&ac).contains("mtow = 2.0000e9 kg is beyond any aircraft"), "{}", err(&ac));
}

#[test]
fn box_geometry_errors() {
    let mut ac = base();
    ac.layout.front_spar_frac = 0.3;
    ac.layout.rear_spar_frac = 0.305;
    assert!(err(&ac).contains("of the chord: the box must span at least 0.01 of the chord"), "{}", err(&ac));
    let mut ac = base();
    ac.stations[1].h_rear_m = 3.0;
    assert!(err(&ac).contains("a spar depth (3 m) is larger than the chord (2 m)"), "{}", err(&ac));
    let mut ac = base();
    ac.stations[2].y_m = ac.stations[1].y_m + 1e-9;
    assert!(err(&ac).contains("stations must be at least 0.000001 m apart"), "{}", err(&ac));
    let mut ac = base();
    ac.stations.swap(1, 2);
    assert!(err(&ac).contains("stations must increase strictly in y: 2.5 m follows 5 m"), "{}", err(&ac));
    let mut ac = base();
    ac.stations.truncate(1);
    assert!(err(&ac).contains("expected at least 2 stations (root and tip), found 1"));
    let mut ac = base();
    for s in &mut ac.stations {
        s.cl = if s.y_m < 5.0 { 0.5 } else { -0.5 };
    }
    assert!(err(&ac).contains("trimming it to n·W needs a clearly positive net lift"), "{}", err(&ac));
    let mut ac = base();
    for s in &mut ac.stations {
        s.cl = 1e-300;
    }
    assert!(
        err(&ac).contains("the section lift coefficients are all but zero (mean |cl| = 1.0000e-300)"),
        "{}",
        err(&ac)
    );
}

#[test]
fn mass_consistency_errors() {
    let mut ac = base();
    ac.mzfw_kg = Some(6000.0);
    assert!(err(&ac).contains("mzfw (6000 kg) exceeds mtow (5000 kg)"));
    let mut ac = base();
    ac.tanks.push(FuelTank {
        name: "inner".into(),
        y_start_m: 0.0,
        y_end_m: 12.0,
        capacity_kg: 100.0,
        usable_frac: 1.0,
    });
    ac.mass_cases[0].fuel_fill = vec![1.0];
    assert!(err(&ac).contains("tank 'inner' (0 … 12 m) must lie on the wing (0 … 10 m)"), "{}", err(&ac));
    let mut ac = base();
    ac.tanks.push(FuelTank {
        name: "inner".into(),
        y_start_m: 0.0,
        y_end_m: 5.0,
        capacity_kg: 100.0,
        usable_frac: 1.0,
    });
    assert!(err(&ac).contains("mass case 'MTOW' gives 0 fill fractions for 1 tanks"), "{}", err(&ac));
    ac.mass_cases[0].fuel_fill = vec![1.2];
    assert!(err(&ac).contains("fill fraction 1.2 is outside [0, 1] (fuel beyond the tank capacity)"), "{}", err(&ac));
    ac.mass_cases[0].fuel_fill = vec![1.0];
    ac.tanks[0].capacity_kg = 3000.0;
    assert!(
        err(&ac).contains("the fuel of both wings (6000.0 kg) exceeds the aircraft mass (5000 kg)"),
        "{}",
        err(&ac)
    );
    let mut ac = base();
    ac.tanks.push(FuelTank {
        name: "sliver".into(),
        y_start_m: 0.0,
        y_end_m: 2.9e-313,
        capacity_kg: 100.0,
        usable_frac: 1.0,
    });
    ac.mass_cases[0].fuel_fill = vec![1.0];
    assert!(
        err(&ac).contains("tank 'sliver' is 2.9000e-313 m long: a tank must span at least 0.000001 m"),
        "{}",
        err(&ac)
    );
    let mut ac = base();
    ac.point_masses.push(PointMass {
        name: "engine".into(),
        y_m: 3.0,
        x_m: 0.5,
        mass_kg: 3000.0,
        pitch_inertia_kgm2: 0.0,
        cases: None,
    });
    assert!(
        err(&ac).contains("the point masses of both wings (6000.0 kg) exceed the aircraft mass (5000 kg)"),
        "{}",
        err(&ac)
    );
    let mut ac = base();
    ac.mass_cases.push(MassCase { name: "heavy".into(), mass_kg: 9000.0, fuel_fill: vec![] });
    assert!(err(&ac).contains("mass case 'heavy' (9000 kg) exceeds mtow (5000 kg)"));
    let mut ac = base();
    ac.explicit_cases.push(LoadCaseSpec {
        id: "x".into(),
        mass_case: "nope".into(),
        n: 2.0,
        v_eas_mps: 50.0,
        altitude_m: 0.0,
    });
    assert!(err(&ac).contains("load case 'x' names mass case 'nope', which does not exist"));
    let mut ac = base();
    ac.explicit_cases.push(LoadCaseSpec {
        id: "x".into(),
        mass_case: "MTOW".into(),
        n: 2.0,
        v_eas_mps: 50.0,
        altitude_m: 30_000.0,
    });
    assert!(err(&ac).contains("load case 'x': altitude 30000 m is outside"));
}

#[test]
fn material_checks() {
    let mut ac = base();
    ac.materials.rib.nu = 0.5;
    assert!(err(&ac).contains("Poisson's ratio nu must be in (0, 0.5), found 0.5"));
    let mut ac = base();
    ac.materials.upper_skin.e_pa = 73.1e9;
    ac.materials.upper_skin.fty_pa = 2.0 * ac.materials.upper_skin.e_pa;
    assert!(err(&ac).contains("Fty = 146200000000 Pa is not below E = 73100000000 Pa"), "{}", err(&ac));
    let mut ac = base();
    ac.materials.upper_skin.e_pa = 7.31e7;
    ac.materials.upper_skin.fty_pa = 1e6;
    ac.materials.upper_skin.ftu_pa = 1e6;
    ac.materials.upper_skin.fcy_pa = 1e6;
    ac.materials.upper_skin.fsu_pa = 1e6;
    let w = warnings(&ac);
    assert!(w.iter().any(|w| w.contains("E = 73100000 Pa is outside 0.1 … 1200 GPa: check its unit")), "{w:?}");
    let mut ac = base();
    ac.materials.web_like_density();
    let w = warnings(&ac);
    assert!(w.iter().any(|w| w.contains("density 2.78 kg/m³ is outside 10 … 25 000 kg/m³")), "{w:?}");
    let mut ac = base();
    ac.materials.upper_skin.fty_pa = ac.materials.upper_skin.ftu_pa * 1.1;
    let w = warnings(&ac);
    assert!(w.iter().any(|w| w.contains("is above Ftu")), "{w:?}");
}

trait DensitySlip {
    fn web_like_density(&mut self);
}
impl DensitySlip for wingbox::model::ComponentMaterials {
    /// The density typed in g/cm³ × 1e-3 (a unit slip).
    fn web_like_density(&mut self) {
        self.spar.density_kg_m3 = 2.78;
    }
}

#[test]
fn plausibility_warnings() {
    let mut ac = base();
    ac.s_ref_m2 = 400.0;
    let w = warnings(&ac);
    assert!(
        w.iter().any(|w| w.contains("the stations' planform area 2∫c dy = 40 m² is 0.1 × s_ref = 400 m²")),
        "{w:?}"
    );
    let mut ac = base();
    ac.stiffening.stringer_pitch_m = 1.5;
    let w = warnings(&ac);
    assert!(w.iter().any(|w| w.contains("stringer_pitch = 1.5 m is wider than the narrowest box (0.9000 m)")), "{w:?}");
    let mut ac = base();
    ac.stiffening.rib_pitch_m = 12.0;
    assert!(warnings(&ac).iter().any(|w| w.contains("rib_pitch = 12 m is longer than the semi-span")));
    let mut ac = base();
    for s in &mut ac.stations {
        s.h_front_m = 0.9;
    }
    assert!(warnings(&ac).iter().any(|w| w.contains("the spar depth is more than 40 % of the chord")));
    let mut ac = base();
    ac.stations[1].cl = 8.0;
    assert!(warnings(&ac).iter().any(|w| w.contains("section cl = 8 is beyond any airfoil")));
    // a tank between two stations is fine: the beam lumps its fuel at the neighbouring nodes
    let mut ac = base();
    ac.tanks.push(FuelTank { name: "mid".into(), y_start_m: 1.0, y_end_m: 2.0, capacity_kg: 100.0, usable_frac: 1.0 });
    ac.mass_cases[0].fuel_fill = vec![1.0];
    assert!(!warnings(&ac).iter().any(|w| w.contains("tank 'mid'")), "{:?}", warnings(&ac));
    let mut ac = base();
    ac.layout.reference_axis_frac = 0.9;
    assert!(warnings(&ac).iter().any(|w| w.contains("reference_axis x/c = 0.9 lies outside the box")));
}

#[test]
fn sizes_that_would_exhaust_memory_are_refused() {
    let mut ac = base();
    ac.altitudes_m = vec![0.0; 101];
    assert!(err(&ac).contains("101 altitudes: wingbox accepts at most 100"));
    let mut ac = example::rectangular_wing(60_000);
    ac.altitudes_m = (0..100).map(|i| i as f64 * 100.0).collect();
    let e = err(&ac);
    assert!(e.contains("load cases × 60000 stations") && e.contains("more than wingbox analyses"), "{e}");
}

/// The station limit counts the stations given, not the sections wingbox adds: the second
/// section of a kink (`model::split_kinks`) and the side-of-body station. 100 000 stations with
/// a kink and a side of body between two of them (100 002 sections) are accepted, as is
/// Baruna-1 refined to 100 000 stations (100 001 sections: its side-of-body station at 2.5 m
/// added, `docs/performance.md`); 100 001 stations are not.
#[test]
fn the_station_limit_counts_the_stations_given() {
    let added = |n: usize| {
        let mut ac = example::rectangular_wing(n);
        let copy = wingbox::model::Station { kink: true, ..ac.stations[n / 2].clone() };
        ac.stations.insert(n / 2 + 1, copy);
        let (a, b) = (&ac.stations[1], &ac.stations[2]);
        let sob = wingbox::model::Station { y_m: 0.5 * (a.y_m + b.y_m), ..a.clone() };
        ac.side_of_body_m = sob.y_m;
        ac.stations.insert(2, sob);
        ac
    };
    let ac = added(wingbox::model::limits::MAX_STATIONS);
    assert_eq!(ac.stations.len(), 100_002);
    assert!(validate(&ac, &Origin::default()).is_ok(), "{}", err(&ac));
    let e = err(&added(100_001));
    assert!(e.contains("100001 stations: wingbox accepts at most 100000"), "{e}");
}

#[test]
fn envelope_speed_order() {
    let mut ac = base();
    ac.speeds.vc_mps = Some(30.0);
    let env = wingbox::envelope::build(&ac).unwrap();
    let e = check_envelope(&ac, &env, &Origin::default()).unwrap_err().to_string();
    assert!(e.contains("the stall speed VS1 = ") && e.contains("is not below VC = 30.00 m/s EAS"), "{e}");
    let ac = base();
    let env = wingbox::envelope::build(&ac).unwrap();
    assert!(check_envelope(&ac, &env, &Origin::default()).unwrap().is_empty());
    // the command path checks it too
    let mut ac = base();
    ac.speeds.va_mps = Some(5.0);
    let e = wingbox::analysis::load_cases(&ac).unwrap_err().to_string();
    assert!(e.contains("VA = 5.00 m/s EAS is not above the stall speed VS1"), "{e}");
}

#[test]
fn non_finite_results_name_the_quantity_case_and_station() {
    let ac = base();
    let (_, cases) = wingbox::analysis::load_cases(&ac).unwrap();
    let mut loads = wingbox::loads::compute(&ac, &cases);
    let sizing = wingbox::sizing::size(&ac, &cases, &loads);
    assert!(check_finite_results(&ac, &cases, &loads, &sizing, &Origin::default()).is_ok());
    loads.cases[2].m_nm[1] = f64::NAN;
    let e = check_finite_results(&ac, &cases, &loads, &sizing, &Origin::default()).unwrap_err().to_string();
    assert!(
        e.contains(&format!("bending moment M of case {} went non-finite (NaN) at station 2 (y = 2.5 m)", cases[2].id)),
        "{e}"
    );
}

#[test]
fn origin_locations_name_cells() {
    let mut o = Origin { stations_file: "w.xlsx".into(), ..Default::default() };
    o.stations_columns.insert("chord".into(), 1);
    let mut ac = base();
    ac.stations[2].source_row = 4;
    ac.stations[2].chord_m = 1e5;
    let e = validate(&ac, &o).unwrap_err().to_string();
    assert!(e.contains("w.xlsx: Stations!B4: chord = 100000 m is beyond any aircraft"), "{e}");
}

#[test]
fn overlapping_tanks_and_as_given_generated_cases_are_model_errors() {
    // issue 15 item 10, on a model built in code (the reader checks its cells the same way)
    let mut ac = base();
    let tank = |name: &str, a: f64, b: f64| FuelTank {
        name: name.into(),
        y_start_m: a,
        y_end_m: b,
        capacity_kg: 100.0,
        usable_frac: 1.0,
    };
    ac.tanks = vec![tank("inner", 0.0, 5.0), tank("outer", 5.0, 9.0)];
    ac.mass_cases[0].fuel_fill = vec![1.0, 1.0];
    assert!(!err_or_empty(&ac).contains("overlaps"), "end to end is not an overlap");
    ac.tanks[1].y_start_m = 4.0;
    assert!(err(&ac).contains("tank 'outer' (4 … 9 m) overlaps tank 'inner' (0 … 5 m)"), "{}", err(&ac));
    let mut ac = base();
    ac.lift_scaling = wingbox::model::LiftScaling::AsGiven;
    assert!(err(&ac).contains("lift_scaling = as-given with cases = generated"), "{}", err(&ac));
    ac.cases_mode = wingbox::model::CasesMode::Explicit;
    assert!(!err_or_empty(&ac).contains("as-given"));
}

/// The validation error's text, or "" when the model passes.
fn err_or_empty(ac: &Aircraft) -> String {
    validate(ac, &Origin::default()).err().map(|e| e.to_string()).unwrap_or_default()
}
