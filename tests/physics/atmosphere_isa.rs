//! ISA against the check values of `docs/far25-and-sizing.md` §2 (US Standard Atmosphere
//! 1976 formulas, computed there in double precision) and the EAS/TAS/Mach conversions.

use wingbox::atmosphere::{self, AtmosphereError, IsaState};

/// (h [m], T [K], p [Pa], ρ [kg/m³], σ [-]) — docs/far25-and-sizing.md §2 table, all rows.
const CHECK_VALUES: [(f64, f64, f64, f64, f64); 8] = [
    (0.0, 288.15, 101_325.0, 1.22500, 1.00000),
    (3_048.0, 268.34, 69_681.6, 0.90464, 0.73848),
    (4_572.0, 258.43, 57_181.9, 0.77082, 0.62924),
    (6_096.0, 248.53, 46_563.2, 0.65269, 0.53281),
    (9_144.0, 228.71, 30_089.6, 0.45831, 0.37413),
    (11_000.0, 216.65, 22_632.3, 0.36392, 0.29708),
    (12_192.0, 216.65, 18_753.9, 0.30156, 0.24617),
    (18_288.0, 216.65, 7_171.6, 0.11532, 0.09414),
];

#[test]
fn reference_table_all_rows() {
    for (h, t, p, rho, sigma) in CHECK_VALUES {
        let isa = IsaState::at(h).unwrap();
        // Half a unit in the last printed digit.
        assert!((isa.temperature_k - t).abs() <= 0.005 + 1e-9, "T({h}) = {}", isa.temperature_k);
        assert!((isa.density_kg_m3 - rho).abs() <= 0.000005 + 1e-12, "rho({h}) = {}", isa.density_kg_m3);
        assert!((isa.sigma - sigma).abs() <= 0.000005 + 1e-12, "sigma({h}) = {}", isa.sigma);
        // Pressure: the table's 22 632.3 Pa at 11 km is 0.26 Pa above the formula's
        // 22 632.04 Pa (US 1976 prints 22 632.06); all other rows agree to ±0.05 Pa.
        let tol = if h == 11_000.0 { 0.3 } else { 0.05 + 1e-9 };
        assert!((isa.pressure_pa - p).abs() <= tol, "p({h}) = {}", isa.pressure_pa);
    }
}

#[test]
fn density_at_tropopause_is_0_36392() {
    let isa = IsaState::at(11_000.0).unwrap();
    assert!((isa.density_kg_m3 - 0.36392).abs() < 5e-6);
}

#[test]
fn troposphere_exponent_and_sigma_law() {
    // Reference §2: exponent g0/(R L) = 5.255880; σ = (T/T0)^(exponent − 1).
    let e = wingbox::model::G0_MPS2 / (atmosphere::R_AIR_J_PER_KG_K * atmosphere::LAPSE_RATE_K_PER_M);
    assert!((e - 5.255880).abs() < 5e-7);
    let isa = IsaState::at(5_000.0).unwrap();
    let sigma_law = (isa.temperature_k / atmosphere::T0_K).powf(e - 1.0);
    assert!((isa.sigma - sigma_law).abs() < 1e-6);
}

#[test]
fn speed_of_sound() {
    // a0 = sqrt(1.4 · 287.05287 · 288.15) = 340.294 m/s; a(11 km) = 295.069 m/s (ICAO).
    assert!((IsaState::at(0.0).unwrap().speed_of_sound_mps - 340.294).abs() < 5e-4);
    assert!((IsaState::at(15_000.0).unwrap().speed_of_sound_mps - 295.0695).abs() < 1e-3);
}

#[test]
fn continuous_at_tropopause() {
    let below = IsaState::at(11_000.0 - 1e-6).unwrap();
    let above = IsaState::at(11_000.0 + 1e-6).unwrap();
    assert!((below.pressure_pa - above.pressure_pa).abs() < 1e-3);
    assert!((below.temperature_k - above.temperature_k).abs() < 1e-6);
}

#[test]
fn eas_tas_mach_round_trip() {
    let isa = IsaState::at(6_096.0).unwrap();
    let v_eas = 150.0;
    let v_tas = isa.tas_from_eas(v_eas);
    // V_E = V_T √σ with σ(20 000 ft) = 0.53281.
    assert!((v_tas - 150.0 / 0.53281f64.sqrt()).abs() < 1e-3);
    assert!((isa.eas_from_tas(v_tas) - v_eas).abs() < 1e-12);
    let m = isa.mach_from_eas(v_eas);
    assert!((m - v_tas / isa.speed_of_sound_mps).abs() < 1e-12);
    assert!((isa.mach_from_tas(v_tas) - m).abs() < 1e-12);
    assert!((isa.eas_from_mach(m) - v_eas).abs() < 1e-9);
    // At sea level EAS = TAS.
    let sl = IsaState::at(0.0).unwrap();
    assert!((sl.tas_from_eas(100.0) - 100.0).abs() < 1e-5);
}

#[test]
fn out_of_range_is_a_typed_error() {
    assert!(matches!(IsaState::at(20_001.0), Err(AtmosphereError::OutOfRange { .. })));
    assert!(matches!(IsaState::at(-5_001.0), Err(AtmosphereError::OutOfRange { .. })));
    assert!(IsaState::at(f64::NAN).is_err());
    assert!(IsaState::at(20_000.0).is_ok());
}

#[test]
fn geopotential_of_geometric() {
    // US 1976: h = r0 z/(r0 + z); at z = 20 km, h = 19 937.3 m.
    let h = atmosphere::geopotential_from_geometric_m(20_000.0);
    assert!((h - 19_937.27).abs() < 0.01, "{h}");
}
