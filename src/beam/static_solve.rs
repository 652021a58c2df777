//! Static deflection and twist of the clamped beam under vertical forces and torques:
//! K u = f on the free DOFs, solved without assembling K by the statics of the cantilever and
//! the integration of its curvature and twist rate (`flexibility.rs`: equal to the Cholesky
//! solution of K u = f in exact arithmetic, O(n) in the number of stations, and free of the
//! n⁴ condition number of K).

use super::assembly::{self, dof, PHI, W};
use super::element;
use super::flexibility;
use super::model::BeamModel;
use super::BeamError;
use nalgebra::DVector;
use serde::Serialize;

/// Tip deflection above which the linear solution is flagged: 10 % of the semi-span (the
/// geometric-nonlinearity threshold of the Bristol HARW study, reference
/// `background-documents.md`, seed 003).
pub const LARGE_DEFLECTION_FRACTION: f64 = 0.10;

/// Loads on the beam. Every array is either empty (no such load) or has one value per node.
/// Forces are up positive, torques nose-up positive about the reference axis (docs/design.md §3).
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct BeamLoads {
    /// Concentrated vertical force at each node \[N\].
    pub nodal_force_z_n: Vec<f64>,
    /// Concentrated torque at each node [N m].
    pub nodal_torque_nm: Vec<f64>,
    /// Running vertical force at each node, linear between nodes [N/m].
    pub running_force_z_n_per_m: Vec<f64>,
    /// Running torque at each node, linear between nodes [N m/m].
    pub running_torque_nm_per_m: Vec<f64>,
}

/// The static solution at every node (root included, where all are zero).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StaticSolution {
    /// Node positions \[m\].
    pub y_m: Vec<f64>,
    /// Vertical deflection w, up positive \[m\].
    pub w_m: Vec<f64>,
    /// Bending slope dw/dy \[rad\].
    pub slope_rad: Vec<f64>,
    /// Twist φ, nose-up positive \[rad\].
    pub twist_rad: Vec<f64>,
    /// Tip deflection \[m\].
    pub tip_deflection_m: f64,
    /// Tip twist \[rad\].
    pub tip_twist_rad: f64,
    /// |tip deflection| > 10 % of the semi-span: the linear solution is suspect.
    pub large_deflection: bool,
    /// Human-readable warnings (the large-deflection one, when set).
    pub warnings: Vec<String>,
}

fn check_load(field: &'static str, v: &[f64], n: usize) -> Result<(), BeamError> {
    if v.is_empty() {
        return Ok(());
    }
    if v.len() != n {
        return Err(BeamError::LengthMismatch { field, expected: n, found: v.len() });
    }
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(BeamError::NotFinite { field, index, value: v[index] }),
        None => Ok(()),
    }
}

fn at(v: &[f64], i: usize) -> f64 {
    v.get(i).copied().unwrap_or(0.0)
}

/// Global load vector of `loads`: nodal values added directly, running loads as consistent
/// nodal loads ([`element::consistent_load`]).
pub fn load_vector(model: &BeamModel, loads: &BeamLoads) -> Result<DVector<f64>, BeamError> {
    let n = model.n_nodes();
    check_load("nodal_force_z_n", &loads.nodal_force_z_n, n)?;
    check_load("nodal_torque_nm", &loads.nodal_torque_nm, n)?;
    check_load("running_force_z_n_per_m", &loads.running_force_z_n_per_m, n)?;
    check_load("running_torque_nm_per_m", &loads.running_torque_nm_per_m, n)?;
    let mut f = DVector::zeros(assembly::DOF_PER_NODE * n);
    for i in 0..n {
        f[dof(i, W)] += at(&loads.nodal_force_z_n, i);
        f[dof(i, PHI)] += at(&loads.nodal_torque_nm, i);
    }
    let (p, t) = (&loads.running_force_z_n_per_m, &loads.running_torque_nm_per_m);
    if !p.is_empty() || !t.is_empty() {
        for e in 0..model.n_elements() {
            let local = element::consistent_load(
                model.y_m[e + 1] - model.y_m[e],
                [at(p, e), at(p, e + 1)],
                [at(t, e), at(t, e + 1)],
            );
            for (k, v) in local.iter().enumerate() {
                f[assembly::DOF_PER_NODE * e + k] += v;
            }
        }
    }
    Ok(f)
}

/// Deflection and twist of the clamped beam under `loads`.
///
/// Hermite bending and linear torsion elements of uniform section reproduce the exact
/// Euler–Bernoulli / St Venant solution at the nodes for a uniform beam (Tong, 1969: the shape
/// functions contain the homogeneous solutions), e.g. w_tip = qL⁴/(8EI), PL³/(3EI),
/// φ_tip = TL/GJ. Loads applied at the clamped root node do nothing.
///
/// Errors: an invalid model ([`BeamModel::validate`]), load arrays of the wrong length or not
/// finite, a numerically singular stiffness matrix.
pub fn solve_static(model: &BeamModel, loads: &BeamLoads) -> Result<StaticSolution, BeamError> {
    model.validate()?;
    let f = assembly::free_vector(&load_vector(model, loads)?);
    let mut u = vec![0.0; f.len()];
    flexibility::solve(model, f.as_slice(), &mut u);
    if u.iter().any(|x| !x.is_finite()) {
        return Err(BeamError::Numerical { matrix: "stiffness" });
    }
    let u = DVector::from_vec(u);
    let n = model.n_nodes();
    let (w_m, slope_rad, twist_rad) = assembly::expand(&u, n);
    let tip_deflection_m = w_m[n - 1];
    let tip_twist_rad = twist_rad[n - 1];
    let limit_m = LARGE_DEFLECTION_FRACTION * model.semi_span_m();
    let large_deflection = tip_deflection_m.abs() > limit_m;
    let mut warnings = Vec::new();
    if large_deflection {
        warnings.push(format!(
            "tip deflection {:.4} m exceeds {:.0} % of the semi-span ({:.4} m): geometric nonlinearity is not negligible, the linear beam solution is suspect",
            tip_deflection_m,
            100.0 * LARGE_DEFLECTION_FRACTION,
            limit_m
        ));
    }
    Ok(StaticSolution {
        y_m: model.y_m.clone(),
        w_m,
        slope_rad,
        twist_rad,
        tip_deflection_m,
        tip_twist_rad,
        large_deflection,
        warnings,
    })
}
