//! Natural frequencies and mode shapes of the clamped beam from K φ = ω² M φ, each mode
//! classified as bending or torsion by its strain energy.
//!
//! Method: K (free DOFs) is symmetric positive definite, so with its Cholesky factor K = L Lᵀ
//! the problem becomes the standard symmetric one C z = λ z, C = L⁻¹ M L⁻ᵀ, λ = 1/ω²,
//! φ = L⁻ᵀ z (Bathe, *Finite Element Procedures*, ch. 10, transformation of the generalized
//! eigenproblem to standard form, with the roles of K and M exchanged).
//! Factoring K instead of M means M only needs to be positive semi-definite: DOFs without mass
//! (rotations of a lumped model, a massless stretch of beam, zero torsional inertia) give
//! λ = 0, an infinite frequency, and are dropped. This is the same as condensing the massless
//! DOFs statically. The lowest frequencies are the largest λ, which a symmetric eigensolver
//! gets to full relative accuracy.
//!
//! Two solvers of the same problem:
//!
//! * [`lowest_modes`] and [`first_bending_and_torsion`] (what `wingbox size` uses): M in band
//!   storage (half-bandwidth 5), K⁻¹ by statics and curvature integration (`flexibility.rs`,
//!   exact and well conditioned), and subspace iteration for the few lowest frequencies
//!   (`subspace.rs`, Bathe §11.6). Memory and time are linear in the number of stations, and
//!   no digit is lost to the n⁴ condition number of the assembled K of a fine station grid.
//! * [`modal_analysis`]: every mode, from the dense C and a dense symmetric eigen-solution
//!   (O(n²) memory, O(n³) time), for models of up to [`MAX_DENSE_NODES`] nodes: the reference
//!   the band solver is tested against.

use super::assembly::{self, MassFormulation, PHI};
use super::model::BeamModel;
use super::BeamError;
use super::{flexibility, subspace};
use nalgebra::{DVector, SymmetricEigen};
use serde::Serialize;

/// Eigenvalues λ = 1/ω² below this fraction of the largest are massless DOFs (infinite
/// frequency) and are dropped: frequencies more than 10⁶ times the fundamental.
pub const MASSLESS_LAMBDA_FRACTION: f64 = 1e-12;

/// Largest model (nodes) of the dense [`modal_analysis`]: 1 000 nodes are 3 000 DOFs, a
/// 72 MB dense matrix and about a minute of eigen-solution; larger models use
/// [`lowest_modes`].
pub const MAX_DENSE_NODES: usize = 1_000;

/// Modes computed first by [`first_bending_and_torsion`]; doubled while the lowest found hold
/// no torsion (or no bending) mode, up to [`MAX_SEARCHED_MODES`].
pub const FIRST_SEARCH_MODES: usize = 6;

/// The most modes [`first_bending_and_torsion`] computes looking for both kinds.
pub const MAX_SEARCHED_MODES: usize = 48;

/// What kind of motion dominates a mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModeKind {
    /// Bending strain energy ≥ half the total.
    Bending,
    /// Torsion strain energy more than half the total.
    Torsion,
}

/// One natural mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// Natural frequency f = ω/(2π) \[Hz\].
    pub frequency_hz: f64,
    /// Circular frequency ω [rad/s].
    pub omega_rad_s: f64,
    /// Bending or torsion (by strain energy).
    pub kind: ModeKind,
    /// Share of the strain energy φᵀKφ in bending, φ_bᵀ K_bb φ_b / φᵀ K φ [-] (K has no
    /// bending–torsion coupling, so the torsion share is 1 − this).
    pub bending_energy_fraction: f64,
    /// Vertical deflection at each node, mass-normalised (φᵀ M φ = 1 kg) \[m\].
    pub w_m: Vec<f64>,
    /// Bending slope at each node \[rad\].
    pub slope_rad: Vec<f64>,
    /// Twist at each node \[rad\].
    pub twist_rad: Vec<f64>,
}

/// All finite-frequency modes, lowest first.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModalSolution {
    /// The mass matrix used.
    pub mass: MassFormulation,
    /// Modes by ascending frequency.
    pub modes: Vec<Mode>,
}

impl ModalSolution {
    /// The lowest mode classified as bending.
    pub fn first_bending(&self) -> Option<&Mode> {
        self.modes.iter().find(|m| m.kind == ModeKind::Bending)
    }
    /// The lowest mode classified as torsion.
    pub fn first_torsion(&self) -> Option<&Mode> {
        self.modes.iter().find(|m| m.kind == ModeKind::Torsion)
    }
}

/// Every natural mode of the clamped `model` with the `mass` formulation, by the dense
/// solution (models of up to [`MAX_DENSE_NODES`] nodes; [`lowest_modes`] gives the lowest few
/// of any model).
///
/// Errors: an invalid model, more than [`MAX_DENSE_NODES`] nodes, a numerically singular K, a
/// failed eigen-solution, or no mass on the free DOFs ([`BeamError::NoMass`]).
///
/// ```
/// use wingbox::beam::{modal_analysis, MassFormulation, UniformBeam};
/// // Uniform cantilever: ω₁ = 1.875104² √(EI/(m L⁴)).
/// let beam = UniformBeam { length_m: 10.0, n_elements: 20, ei_nm2: 1e7, gj_nm2: 1e6, ea_n: 1e9,
///     mass_kg_per_m: 10.0, x_cg_offset_m: 0.0, torsional_inertia_kgm2_per_m: 1.0 }.build().unwrap();
/// let modes = modal_analysis(&beam, MassFormulation::Consistent).unwrap();
/// let omega = 1.875104_f64.powi(2) * (1e7_f64 / (10.0 * 1e4)).sqrt();
/// assert!((modes.first_bending().unwrap().omega_rad_s / omega - 1.0).abs() < 1e-4);
/// ```
pub fn modal_analysis(model: &BeamModel, mass: MassFormulation) -> Result<ModalSolution, BeamError> {
    model.validate()?;
    if model.n_nodes() > MAX_DENSE_NODES {
        return Err(BeamError::BadParameter {
            name: "nodes",
            value: model.n_nodes() as f64,
            expected: "at most 1 000 for the dense solution of every mode; lowest_modes solves any size",
        });
    }
    let k = assembly::free_block(&assembly::stiffness_matrix(model)?);
    let m = assembly::free_block(&assembly::mass_matrix(model, mass)?);
    let n = k.nrows();
    let chol = nalgebra::Cholesky::new(k.clone()).ok_or(BeamError::Numerical { matrix: "stiffness" })?;
    let l = chol.l();
    // X = L⁻¹ M, C = L⁻¹ Xᵀ = L⁻¹ M L⁻ᵀ.
    let x = l.solve_lower_triangular(&m).ok_or(BeamError::Numerical { matrix: "stiffness" })?;
    let c = l.solve_lower_triangular(&x.transpose()).ok_or(BeamError::Numerical { matrix: "stiffness" })?;
    let c = 0.5 * (&c + c.transpose());
    if c.iter().any(|v| !v.is_finite()) {
        return Err(BeamError::Numerical { matrix: "mass" });
    }
    let eig =
        SymmetricEigen::try_new(c, f64::EPSILON, 1000 * n.max(1)).ok_or(BeamError::Numerical { matrix: "mass" })?;
    let lambda_max = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
    if lambda_max <= 0.0 {
        return Err(BeamError::NoMass);
    }
    let lt = l.transpose();
    let mut order: Vec<usize> =
        (0..n).filter(|&i| eig.eigenvalues[i] > MASSLESS_LAMBDA_FRACTION * lambda_max).collect();
    // Largest λ = lowest frequency first.
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let mut modes = Vec::with_capacity(order.len());
    for i in order {
        let z: DVector<f64> = eig.eigenvectors.column(i).into_owned();
        let Some(phi) = lt.solve_upper_triangular(&z) else {
            return Err(BeamError::Numerical { matrix: "stiffness" });
        };
        modes.push(mode_of(phi, eig.eigenvalues[i], model));
    }
    Ok(ModalSolution { mass, modes })
}

/// The `count` lowest natural modes of the clamped `model` (fewer when the model has fewer
/// finite frequencies), from the band matrices by subspace iteration (see the module
/// documentation): time and memory linear in the number of nodes. The frequencies equal those
/// of [`modal_analysis`] to rounding.
///
/// Errors: as [`modal_analysis`], and [`BeamError::NotConverged`] or
/// [`BeamError::Numerical`] when the iteration fails.
///
/// ```
/// use wingbox::beam::{lowest_modes, MassFormulation, UniformBeam};
/// // Uniform cantilever of 5 000 elements: ω₁ = 1.8751040687² √(EI/(m L⁴)) (Blevins Table 8-1).
/// let beam = UniformBeam { length_m: 10.0, n_elements: 5_000, ei_nm2: 1e7, gj_nm2: 1e6, ea_n: 1e9,
///     mass_kg_per_m: 10.0, x_cg_offset_m: 0.0, torsional_inertia_kgm2_per_m: 1.0 }.build().unwrap();
/// let modes = lowest_modes(&beam, MassFormulation::Consistent, 4).unwrap();
/// let omega = 1.875_104_068_7_f64.powi(2) * (1e7_f64 / (10.0 * 1e4)).sqrt();
/// assert!((modes.first_bending().unwrap().omega_rad_s / omega - 1.0).abs() < 1e-9);
/// ```
pub fn lowest_modes(model: &BeamModel, mass: MassFormulation, count: usize) -> Result<ModalSolution, BeamError> {
    model.validate()?;
    let m = assembly::free_mass_band(model, mass)?;
    let pairs = subspace::lowest(model, &m, count, MASSLESS_LAMBDA_FRACTION)?;
    let mut modes = Vec::with_capacity(pairs.len());
    for pair in pairs {
        if pair.x.iter().any(|v| !v.is_finite()) {
            return Err(BeamError::Numerical { matrix: "stiffness" });
        }
        modes.push(mode_of(DVector::from_vec(pair.x), pair.lambda, model));
    }
    Ok(ModalSolution { mass, modes })
}

/// The lowest modes up to and including the first bending and the first torsion mode:
/// [`lowest_modes`] with [`FIRST_SEARCH_MODES`], doubled while one kind is missing and more
/// modes exist, up to [`MAX_SEARCHED_MODES`] (a kind still missing then has no mode among the
/// lowest 48, or none at all, e.g. twist DOFs without inertia).
pub fn first_bending_and_torsion(model: &BeamModel, mass: MassFormulation) -> Result<ModalSolution, BeamError> {
    let mut count = FIRST_SEARCH_MODES;
    loop {
        let s = lowest_modes(model, mass, count)?;
        let both = s.first_bending().is_some() && s.first_torsion().is_some();
        if both || s.modes.len() < count || count >= MAX_SEARCHED_MODES {
            return Ok(s);
        }
        count = (2 * count).min(MAX_SEARCHED_MODES);
    }
}

/// The mode of eigenvector φ (φᵀMφ = λ, as φ = L⁻ᵀ z for a unit z) and λ = 1/ω²: scaled to
/// unit modal mass, classified by strain energy, signed so that its largest component of the
/// governing kind is positive.
fn mode_of(mut phi: DVector<f64>, lambda: f64, model: &BeamModel) -> Mode {
    let is_phi = |i: usize| i % assembly::DOF_PER_NODE == PHI;
    // φᵀMφ = zᵀz λ = λ: scale to unit modal mass.
    phi /= lambda.sqrt();
    let bending_energy_fraction = bending_fraction(model, &phi);
    let kind = if bending_energy_fraction >= 0.5 { ModeKind::Bending } else { ModeKind::Torsion };
    // Sign: the largest component of the governing kind positive.
    let pick = |j: usize| (kind == ModeKind::Torsion) == is_phi(j);
    let lead = (0..phi.len()).filter(|&j| pick(j)).max_by(|&a, &b| phi[a].abs().total_cmp(&phi[b].abs()));
    if let Some(j) = lead {
        if phi[j] < 0.0 {
            phi = -phi;
        }
    }
    let (w_m, slope_rad, twist_rad) = assembly::expand(&phi, model.n_nodes());
    let omega_rad_s = 1.0 / lambda.sqrt();
    Mode {
        frequency_hz: omega_rad_s / (2.0 * std::f64::consts::PI),
        omega_rad_s,
        kind,
        bending_energy_fraction,
        w_m,
        slope_rad,
        twist_rad,
    }
}

/// The bending share of the strain energy, φ_bᵀ K φ_b / φᵀ K φ (φ_b = φ with its twist DOFs
/// zeroed; K has no bending–torsion coupling), from the element curvatures and twist rates
/// (`flexibility::strain_energy`), which lose no digits to the conditioning of K.
fn bending_fraction(model: &BeamModel, phi: &DVector<f64>) -> f64 {
    let (bending, torsion) = flexibility::strain_energy(model, phi.as_slice());
    let total = bending + torsion;
    if !(total > 0.0) {
        return 0.0;
    }
    (bending / total).clamp(0.0, 1.0)
}
