//! Natural frequencies of the beam against closed forms: uniform cantilever bending
//! (Blevins, *Formulas for Natural Frequency and Mode Shape*, Table 8-1: β₁L = 1.875104,
//! β₂L = 4.694091), uniform shaft torsion ω_n = ((2n − 1)π/2) √(GJ/(I_p L²)) (Blevins Table 8-19,
//! fixed–free shaft), cantilever with a tip mass (exact frequency equation and the
//! Rayleigh/Dunkerley estimate), and a massless cantilever carrying an offset tip mass (two-DOF
//! closed form, bending–torsion coupling).

use crate::common::{bisect, rel};
use nalgebra::DVector;
use std::f64::consts::PI;
use wingbox::beam::assembly::{self, free_block, mass_matrix};
use wingbox::beam::{modal_analysis, BeamError, BeamModel, BeamPointMass, MassFormulation, ModeKind, UniformBeam};

const L: f64 = 15.0;
const EI: f64 = 3.0e7;
const GJ: f64 = 5.0e6;
const M: f64 = 40.0; // kg/m
const IP: f64 = 4.0; // kg m²/m

fn uniform(n_elements: usize, ip: f64) -> BeamModel {
    UniformBeam {
        length_m: L,
        n_elements,
        ei_nm2: EI,
        gj_nm2: GJ,
        ea_n: 1e9,
        mass_kg_per_m: M,
        x_cg_offset_m: 0.0,
        torsional_inertia_kgm2_per_m: ip,
    }
    .build()
    .unwrap()
}

/// ω = (βL)² √(EI/(m L⁴)) of the uniform beam.
fn bending_omega(beta_l: f64) -> f64 {
    beta_l * beta_l * (EI / (M * L.powi(4))).sqrt()
}

/// ω₁ = 1.875104² √(EI/(m L⁴)), ω₂ = 4.694091² √(EI/(m L⁴)) (Blevins Table 8-1), within 0.5 % at
/// 50 elements for the consistent and the lumped mass.
#[test]
fn uniform_cantilever_bending_frequencies() {
    let b = uniform(50, IP);
    for mass in [MassFormulation::Consistent, MassFormulation::Lumped] {
        let s = modal_analysis(&b, mass).unwrap();
        let bending: Vec<_> = s.modes.iter().filter(|m| m.kind == ModeKind::Bending).collect();
        let e1 = rel(bending[0].omega_rad_s, bending_omega(1.875104));
        let e2 = rel(bending[1].omega_rad_s, bending_omega(4.694091));
        eprintln!("{mass:?}: first bending error {e1:.2e}, second {e2:.2e}, f1 = {:.4} Hz", bending[0].frequency_hz);
        assert!(e1 < 5e-3 && e2 < 5e-3, "{mass:?}: {e1} {e2}");
        if mass == MassFormulation::Consistent {
            // Rayleigh–Ritz: consistent-mass frequencies are upper bounds, here to 1e-6.
            assert!(bending[0].omega_rad_s >= bending_omega(1.875104) * (1.0 - 1e-7));
            assert!(e1 < 1e-6, "{e1}");
        }
        assert!((bending[0].bending_energy_fraction - 1.0).abs() < 1e-12);
        let f = bending[0].frequency_hz;
        assert!(rel(f, bending[0].omega_rad_s / (2.0 * PI)) < 1e-15);
    }
}

/// ω_n = ((2n − 1)π/2) √(GJ/(I_p L²)) for a fixed–free shaft.
#[test]
fn uniform_shaft_torsion_frequencies() {
    let b = uniform(50, IP);
    let s = modal_analysis(&b, MassFormulation::Consistent).unwrap();
    let t1 = s.first_torsion().unwrap();
    let exact = PI / 2.0 * (GJ / (IP * L * L)).sqrt();
    let e1 = rel(t1.omega_rad_s, exact);
    eprintln!("first torsion error {e1:.2e}, f = {:.4} Hz", t1.frequency_hz);
    assert!(e1 < 5e-3, "{e1}");
    assert!(t1.bending_energy_fraction.abs() < 1e-12);
    let torsion: Vec<_> = s.modes.iter().filter(|m| m.kind == ModeKind::Torsion).collect();
    assert!(rel(torsion[1].omega_rad_s, 3.0 * exact) < 5e-3);
    // Mode shape: sin(π y/(2L)), positive, maximum at the tip.
    let tip = t1.twist_rad[50];
    assert!(tip > 0.0);
    for (y, phi) in b.y_m.iter().zip(&t1.twist_rad) {
        assert!((phi / tip - (PI * y / (2.0 * L)).sin()).abs() < 1e-3);
    }
}

/// Exact frequency equation of a cantilever with tip mass M_t (Blevins Table 8-1, case with tip
/// mass): 1 + cos λ cosh λ + λ (M_t/(mL)) (cos λ sinh λ − sin λ cosh λ) = 0, ω = λ² √(EI/(mL⁴));
/// solved here by bisection on (0.3, 1.8752).
fn tip_mass_lambda(ratio: f64) -> f64 {
    let f = |l: f64| 1.0 + l.cos() * l.cosh() + ratio * l * (l.cos() * l.sinh() - l.sin() * l.cosh());
    bisect(f, 0.3, 1.8752)
}

/// A tip mass lowers the first bending frequency as the exact equation says (within 0.1 %) and as
/// the Rayleigh/Dunkerley estimate f ≈ (1/2π) √(3EI/((M_t + 0.2427 mL) L³)) predicts (within
/// 0.5 %; the estimate is 0.1–0.4 % low for these mass ratios).
#[test]
fn tip_mass_lowers_bending_frequency_as_rayleigh_predicts() {
    let bare = modal_analysis(&uniform(50, IP), MassFormulation::Consistent).unwrap();
    let f_bare = bare.first_bending().unwrap().frequency_hz;
    for ratio in [0.2, 1.0, 5.0] {
        let mut b = uniform(50, IP);
        let tip_mass = ratio * M * L;
        b.point_masses.push(BeamPointMass {
            name: "tip".into(),
            y_m: L,
            x_offset_m: 0.0,
            mass_kg: tip_mass,
            pitch_inertia_kgm2: 0.0,
        });
        let s = modal_analysis(&b, MassFormulation::Consistent).unwrap();
        let f = s.first_bending().unwrap().frequency_hz;
        let lambda = tip_mass_lambda(ratio);
        let f_exact = lambda * lambda * (EI / (M * L.powi(4))).sqrt() / (2.0 * PI);
        let f_rayleigh = (3.0 * EI / ((tip_mass + 0.2427 * M * L) * L.powi(3))).sqrt() / (2.0 * PI);
        let (e_exact, e_rayleigh) = (rel(f, f_exact), rel(f, f_rayleigh));
        eprintln!("tip mass ratio {ratio}: f = {f:.5} Hz, exact {f_exact:.5} ({e_exact:.2e}), Rayleigh {f_rayleigh:.5} ({e_rayleigh:.2e})");
        assert!(f < f_bare);
        assert!(e_exact < 1e-3, "{e_exact}");
        assert!(e_rayleigh < 5e-3, "{e_rayleigh}");
    }
}

/// A massless cantilever with a tip mass M_t whose cg is e aft of the axis and pitch inertia I
/// about its cg: tip stiffnesses k_w = 3EI/L³, k_φ = GJ/L; mass matrix [[M, −Me], [−Me, I + Me²]]
/// on (w, φ) since w_cg = w − eφ; det(K − ω²M) = 0 gives
/// ω⁴ M I − ω² (k_w (I + M e²) + k_φ M) + k_w k_φ = 0.
/// Checks the coupling sign, massless DOFs (all of the beam), and both mass formulations.
#[test]
fn offset_tip_mass_on_massless_beam_couples_bending_and_torsion() {
    let (mt, e, i) = (500.0, 0.6, 30.0);
    let mut b = uniform(8, 0.0);
    b.mass_kg_per_m = vec![0.0; 9];
    b.point_masses.push(BeamPointMass {
        name: "store".into(),
        y_m: L,
        x_offset_m: e,
        mass_kg: mt,
        pitch_inertia_kgm2: i,
    });
    let (kw, kp) = (3.0 * EI / L.powi(3), GJ / L);
    let (a, bb, c) = (mt * i, kw * (i + mt * e * e) + kp * mt, kw * kp);
    let disc = (bb * bb - 4.0 * a * c).sqrt();
    let w_lo = ((bb - disc) / (2.0 * a)).sqrt();
    let w_hi = ((bb + disc) / (2.0 * a)).sqrt();
    for mass in [MassFormulation::Consistent, MassFormulation::Lumped] {
        let s = modal_analysis(&b, mass).unwrap();
        assert_eq!(s.modes.len(), 2, "{mass:?}: only the tip w and φ carry mass");
        assert!(rel(s.modes[0].omega_rad_s, w_lo) < 1e-9, "{mass:?}");
        assert!(rel(s.modes[1].omega_rad_s, w_hi) < 1e-9, "{mass:?}");
        // Coupling separates the frequencies from the uncoupled ones √(k_w/M), √(k_φ/(I + Me²)).
        let (wb, wt) = ((kw / mt).sqrt(), (kp / (i + mt * e * e)).sqrt());
        assert!(w_lo < wb.min(wt) && w_hi > wb.max(wt));
    }
    // Moving the same mass forward (e < 0) gives the same frequencies: e enters as e².
    let mut fwd = b.clone();
    fwd.point_masses[0].x_offset_m = -e;
    let s = modal_analysis(&fwd, MassFormulation::Consistent).unwrap();
    assert!(rel(s.modes[0].omega_rad_s, w_lo) < 1e-9);
}

/// A trailing-edge tip mass lowers the torsion frequency (the Bristol HARW test: 85 → 53 Hz,
/// reference seed 003). Here: pitch inertia about the axis grows by M e².
#[test]
fn trailing_edge_tip_mass_lowers_torsion_frequency() {
    let bare = modal_analysis(&uniform(40, IP), MassFormulation::Consistent).unwrap();
    let mut b = uniform(40, IP);
    b.point_masses.push(BeamPointMass {
        name: "te".into(),
        y_m: L,
        x_offset_m: 1.0,
        mass_kg: 20.0,
        pitch_inertia_kgm2: 0.0,
    });
    let s = modal_analysis(&b, MassFormulation::Consistent).unwrap();
    let (t0, t1) = (bare.first_torsion().unwrap().frequency_hz, s.first_torsion().unwrap().frequency_hz);
    assert!(t1 < 0.9 * t0, "{t0} -> {t1}");
}

/// Mode shapes are mass-normalised: φᵀ M φ = 1; distinct modes are M-orthogonal.
#[test]
fn modes_are_mass_normalised_and_orthogonal() {
    let mut b = uniform(20, IP);
    b.x_cg_offset_m = vec![0.3; 21];
    let s = modal_analysis(&b, MassFormulation::Consistent).unwrap();
    let m = free_block(&mass_matrix(&b, MassFormulation::Consistent).unwrap());
    let vec_of = |k: usize| {
        let mode = &s.modes[k];
        let mut v = DVector::zeros(3 * 20);
        for node in 1..=20 {
            v[assembly::dof(node - 1, assembly::W)] = mode.w_m[node];
            v[assembly::dof(node - 1, assembly::THETA)] = mode.slope_rad[node];
            v[assembly::dof(node - 1, assembly::PHI)] = mode.twist_rad[node];
        }
        v
    };
    let (a, c) = (vec_of(0), vec_of(1));
    assert!((a.dot(&(&m * &a)) - 1.0).abs() < 1e-9);
    assert!(a.dot(&(&m * &c)).abs() < 1e-9);
    // With the cg offset the first mode is still mostly bending but no longer pure.
    assert!(s.modes[0].kind == ModeKind::Bending && s.modes[0].bending_energy_fraction < 1.0);
}

/// No torsional inertia: the twist DOFs are massless, no torsion mode exists, bending is unchanged.
/// Zero-mass stations are fine as long as some mass remains.
#[test]
fn massless_dofs_and_zero_mass_stations() {
    let b = uniform(50, 0.0);
    let s = modal_analysis(&b, MassFormulation::Consistent).unwrap();
    assert!(s.first_torsion().is_none());
    assert!(rel(s.first_bending().unwrap().omega_rad_s, bending_omega(1.875104)) < 1e-6);
    let mut b = uniform(10, IP);
    b.mass_kg_per_m[10] = 0.0;
    b.mass_kg_per_m[5] = 0.0;
    assert!(modal_analysis(&b, MassFormulation::Lumped).is_ok());
}

#[test]
fn errors_for_no_mass_and_singular_stiffness() {
    let mut b = uniform(5, 0.0);
    b.mass_kg_per_m = vec![0.0; 6];
    assert_eq!(modal_analysis(&b, MassFormulation::Consistent), Err(BeamError::NoMass));
    let mut b = uniform(5, IP);
    b.ei_nm2[0] = -3.0;
    assert!(matches!(modal_analysis(&b, MassFormulation::Consistent), Err(BeamError::SingularStiffness { .. })));
    let mut b = uniform(5, IP);
    b.torsional_inertia_kgm2_per_m[2] = -1.0;
    assert!(matches!(modal_analysis(&b, MassFormulation::Consistent), Err(BeamError::NegativeMass { .. })));
    let mut b = uniform(5, IP);
    b.point_masses.push(BeamPointMass {
        name: "far".into(),
        y_m: 2.0 * L,
        x_offset_m: 0.0,
        mass_kg: 1.0,
        pitch_inertia_kgm2: 0.0,
    });
    assert!(matches!(modal_analysis(&b, MassFormulation::Consistent), Err(BeamError::PointMassOutside { .. })));
}

/// The band solver (subspace iteration, what `wingbox size` uses) against the dense solution
/// of every mode on the same models: a tapered, swept beam with an engine and a tip tank
/// (`common::beam`), a uniform beam with its cg aft of the axis (coupled modes), both mass
/// formulations. Two independent algorithms of one eigenproblem: frequencies within 1e-10,
/// the same kinds, bending fractions within 1e-8, mode shapes within 1e-7 of the largest
/// component.
#[test]
fn band_solver_equals_the_dense_solution() {
    let mut offset = uniform(30, IP);
    offset.x_cg_offset_m = vec![0.3; 31];
    for (name, b) in [("tapered swept", crate::common::beam::tapered_swept(false)), ("cg offset", offset)] {
        for mass in [MassFormulation::Consistent, MassFormulation::Lumped] {
            let dense = modal_analysis(&b, mass).unwrap();
            let band = wingbox::beam::lowest_modes(&b, mass, 8).unwrap();
            assert_eq!(band.modes.len(), 8, "{name} {mass:?}");
            for (d, s) in dense.modes.iter().zip(&band.modes) {
                assert!(
                    rel(s.omega_rad_s, d.omega_rad_s) < 1e-10,
                    "{name} {mass:?}: {} vs {}",
                    s.omega_rad_s,
                    d.omega_rad_s
                );
                assert_eq!(s.kind, d.kind, "{name} {mass:?}");
                assert!((s.bending_energy_fraction - d.bending_energy_fraction).abs() < 1e-8);
                let scale = d.w_m.iter().chain(&d.twist_rad).fold(0.0_f64, |a, v| a.max(v.abs()));
                for (x, y) in s.w_m.iter().zip(&d.w_m).chain(s.twist_rad.iter().zip(&d.twist_rad)) {
                    assert!((x - y).abs() < 1e-7 * scale, "{name} {mass:?}: mode shape {x} vs {y}");
                }
            }
        }
    }
}

/// 10 000 elements (30 000 DOFs, a size the dense solution cannot hold: 7 GB): the band solver
/// gives the uniform cantilever's first two bending frequencies (β₁L = 1.8751040687,
/// β₂L = 4.6940911330, Blevins Table 8-1 to 10 digits) within 1e-9, and the first torsion
/// frequency π/2 √(GJ/(I_p L²)) within the linear elements' discretisation error
/// (kh)²/12 ≈ 2e-9 for k = π/(2L), h = L/10⁴ (consistent mass: from above).
#[test]
fn band_solver_on_ten_thousand_elements() {
    let b = uniform(10_000, IP);
    let s = wingbox::beam::first_bending_and_torsion(&b, MassFormulation::Consistent).unwrap();
    let bending: Vec<_> = s.modes.iter().filter(|m| m.kind == ModeKind::Bending).collect();
    assert!(rel(bending[0].omega_rad_s, bending_omega(1.875_104_068_7)) < 1e-9);
    assert!(rel(bending[1].omega_rad_s, bending_omega(4.694_091_133_0)) < 1e-9);
    let exact = PI / 2.0 * (GJ / (IP * L * L)).sqrt();
    let t = s.first_torsion().unwrap().omega_rad_s;
    assert!(t >= exact && rel(t, exact) < 5e-9, "{t} vs {exact}");
}

/// A torsion-stiff wing (GJ × 1000): torsion is about the 11th mode (ω_T = π/2 √(GJ/(I_p L²)) =
/// 3 702 rad/s against bending (β_i L)² 3.85 rad/s, about ten bending modes below it), beyond
/// the first 6 modes computed, so the search doubles the count; its frequency equals the dense
/// solution's first torsion (1e-10). Without torsional inertia there is no torsion mode: the
/// search stops at the modes that exist or the cap, and reports none.
#[test]
fn first_bending_and_torsion_searches_beyond_the_first_modes() {
    let mut b = uniform(50, IP);
    b.gj_nm2 = vec![GJ * 1e3; 51];
    let dense = modal_analysis(&b, MassFormulation::Consistent).unwrap();
    let position = dense.modes.iter().position(|m| m.kind == ModeKind::Torsion).unwrap();
    assert!(position >= wingbox::beam::FIRST_SEARCH_MODES, "torsion is mode {position}");
    let s = wingbox::beam::first_bending_and_torsion(&b, MassFormulation::Consistent).unwrap();
    let (t_band, t_dense) = (s.first_torsion().unwrap().omega_rad_s, dense.first_torsion().unwrap().omega_rad_s);
    assert!(rel(t_band, t_dense) < 1e-10, "{t_band} vs {t_dense}");
    let s = wingbox::beam::first_bending_and_torsion(&uniform(50, 0.0), MassFormulation::Consistent).unwrap();
    assert!(s.first_torsion().is_none());
    assert!(rel(s.first_bending().unwrap().omega_rad_s, bending_omega(1.875104)) < 1e-6);
}

/// The dense solution refuses models beyond its size instead of allocating gigabytes.
#[test]
fn dense_solution_refuses_large_models() {
    let e = modal_analysis(&uniform(1_500, IP), MassFormulation::Consistent).unwrap_err();
    assert!(matches!(e, BeamError::BadParameter { name: "nodes", .. }), "{e}");
}
