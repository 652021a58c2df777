//! Assembly of the global stiffness and mass matrices of a [`BeamModel`] and the clamped-root
//! reduction to the free degrees of freedom.
//!
//! Global DOF of node i, component k ∈ {0 = w, 1 = θ, 2 = φ}: 3i + k. The root node is clamped
//! (all three DOFs zero), so the free system is the global one without its first three rows
//! and columns.

use super::band::SymBand;
use super::element::{self, Matrix6};
use super::model::BeamModel;
use super::BeamError;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// DOFs per node (w, θ, φ).
pub const DOF_PER_NODE: usize = 3;
/// Component index of the vertical deflection w.
pub const W: usize = 0;
/// Component index of the bending slope θ.
pub const THETA: usize = 1;
/// Component index of the twist φ.
pub const PHI: usize = 2;

/// Global index of component `k` of node `node`.
pub fn dof(node: usize, k: usize) -> usize {
    DOF_PER_NODE * node + k
}

/// How the mass matrix is built.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum MassFormulation {
    /// Consistent element mass (see `element::consistent_mass`); point masses through the
    /// shape functions at their y. It is the Rayleigh–Ritz mass of the element shape functions,
    /// so its frequencies are upper bounds that converge from above. The default.
    #[default]
    Consistent,
    /// Distributed mass lumped at the nodes ([`BeamModel::lumped_masses`]), each point mass
    /// rigidly attached to its nearest node; no rotary inertia on θ. This is the mass model of
    /// the NASTRAN export (CONM2 at the GRIDs).
    Lumped,
}

/// Where assembled entries go: a dense global matrix, or the free block of a band matrix.
trait Target {
    /// Add `v` at global DOFs (i, j).
    fn add(&mut self, i: usize, j: usize, v: f64);
}

impl Target for DMatrix<f64> {
    fn add(&mut self, i: usize, j: usize, v: f64) {
        self[(i, j)] += v;
    }
}

/// The free block (root DOFs removed) of a global matrix, stored as a [`SymBand`]: global DOF
/// g is free DOF g − 3; entries of the clamped root are dropped.
struct FreeBand(SymBand);

impl Target for FreeBand {
    fn add(&mut self, i: usize, j: usize, v: f64) {
        if i >= DOF_PER_NODE && j >= DOF_PER_NODE {
            self.0.add_lower(i - DOF_PER_NODE, j - DOF_PER_NODE, v);
        }
    }
}

/// Half-bandwidth of every assembled matrix: an element couples the 6 DOFs of two neighbouring
/// nodes, so |i − j| ≤ 5.
pub const BANDWIDTH: usize = 2 * DOF_PER_NODE - 1;

fn scatter(global: &mut impl Target, first_node: usize, local: &Matrix6) {
    let base = DOF_PER_NODE * first_node;
    for (i, row) in local.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            global.add(base + i, base + j, *v);
        }
    }
}

fn assemble_stiffness(model: &BeamModel, k: &mut DMatrix<f64>) {
    for e in 0..model.n_elements() {
        scatter(k, e, &element::stiffness(&model.element(e)));
    }
}

fn assemble_mass(model: &BeamModel, formulation: MassFormulation, m: &mut impl Target) -> Result<(), BeamError> {
    match formulation {
        MassFormulation::Consistent => {
            for e in 0..model.n_elements() {
                scatter(m, e, &element::consistent_mass(&model.element(e)));
            }
            for p in &model.point_masses {
                if let Some((e, xi)) = model.locate(p.y_m) {
                    let (w, f) = element::interpolation(xi, model.element(e).length_m);
                    let mut local = [[0.0; 6]; 6];
                    element::add_point_mass(&mut local, &w, &f, p.mass_kg, p.x_offset_m, p.pitch_inertia_kgm2);
                    scatter(m, e, &local);
                }
            }
        }
        MassFormulation::Lumped => {
            for lump in model.lumped_masses()? {
                let (iw, ip) = (dof(lump.node, W), dof(lump.node, PHI));
                let s = lump.mass_kg * lump.x_offset_m;
                m.add(iw, iw, lump.mass_kg);
                m.add(iw, ip, -s);
                m.add(ip, iw, -s);
                m.add(ip, ip, lump.pitch_inertia_kgm2 + s * lump.x_offset_m);
            }
            for p in &model.point_masses {
                // Rigid offset (e aft, Δy outboard) from the nearest node:
                // w_mass = w + Δy θ − e φ, φ_mass = φ (the CONM2 offset kinematics).
                let node = model.nearest_node(p.y_m);
                let dy = p.y_m - model.y_m[node];
                let idx = [dof(node, W), dof(node, THETA), dof(node, PHI)];
                let a = [1.0, dy, -p.x_offset_m];
                for r in 0..3 {
                    for c in 0..3 {
                        m.add(idx[r], idx[c], p.mass_kg * a[r] * a[c]);
                    }
                }
                m.add(idx[2], idx[2], p.pitch_inertia_kgm2);
            }
        }
    }
    Ok(())
}

/// Global stiffness matrix (3n × 3n, dense), unconstrained. Errors for an invalid model. Dense
/// storage grows as n²: the solvers use `flexibility.rs`, which needs no K.
pub fn stiffness_matrix(model: &BeamModel) -> Result<DMatrix<f64>, BeamError> {
    model.validate()?;
    let n = DOF_PER_NODE * model.n_nodes();
    let mut k = DMatrix::zeros(n, n);
    assemble_stiffness(model, &mut k);
    Ok(k)
}

/// Global mass matrix (3n × 3n, dense), unconstrained. Errors for an invalid model. Dense
/// storage grows as n²: the solvers use [`free_mass_band`].
pub fn mass_matrix(model: &BeamModel, formulation: MassFormulation) -> Result<DMatrix<f64>, BeamError> {
    model.validate()?;
    let n = DOF_PER_NODE * model.n_nodes();
    let mut m = DMatrix::zeros(n, n);
    assemble_mass(model, formulation, &mut m)?;
    Ok(m)
}

/// The free block (root clamped) of the mass matrix in band storage, half-bandwidth
/// [`BANDWIDTH`]: the same entries as `free_block(&mass_matrix(model, formulation))`, summed in
/// the same order, in O(n) memory.
pub fn free_mass_band(model: &BeamModel, formulation: MassFormulation) -> Result<SymBand, BeamError> {
    model.validate()?;
    let n = DOF_PER_NODE * model.n_nodes();
    let mut m = FreeBand(SymBand::zeros(n.saturating_sub(DOF_PER_NODE), BANDWIDTH));
    assemble_mass(model, formulation, &mut m)?;
    Ok(m.0)
}

/// The free (unclamped) block of a global matrix: rows and columns of the root node removed.
pub fn free_block(global: &DMatrix<f64>) -> DMatrix<f64> {
    let n = global.nrows().saturating_sub(DOF_PER_NODE);
    global.view((DOF_PER_NODE, DOF_PER_NODE), (n, n)).into_owned()
}

/// The free part of a global vector (root DOFs removed).
pub fn free_vector(global: &DVector<f64>) -> DVector<f64> {
    let n = global.len().saturating_sub(DOF_PER_NODE);
    global.rows(DOF_PER_NODE, n).into_owned()
}

/// A free-DOF vector expanded to per-node (w, θ, φ) arrays with zeros at the clamped root.
pub fn expand(free: &DVector<f64>, n_nodes: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut w = vec![0.0; n_nodes];
    let mut theta = vec![0.0; n_nodes];
    let mut phi = vec![0.0; n_nodes];
    for node in 1..n_nodes {
        let base = DOF_PER_NODE * (node - 1);
        w[node] = free[base + W];
        theta[node] = free[base + THETA];
        phi[node] = free[base + PHI];
    }
    (w, theta, phi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::beam::model::{BeamPointMass, UniformBeam};

    /// Rigid-body vectors: uᵀ M u gives total mass, first moment and axis inertia exactly.
    #[test]
    fn mass_matrix_reproduces_rigid_body_properties() {
        let mut beam = UniformBeam {
            length_m: 4.0,
            n_elements: 5,
            ei_nm2: 1.0,
            gj_nm2: 1.0,
            ea_n: 1.0,
            mass_kg_per_m: 3.0,
            x_cg_offset_m: 0.2,
            torsional_inertia_kgm2_per_m: 0.5,
        }
        .build()
        .unwrap();
        // Linear mass 3 -> 1 kg/m to exercise the variable case.
        let n = beam.n_nodes();
        for i in 0..n {
            beam.mass_kg_per_m[i] = 3.0 - 2.0 * beam.y_m[i] / 4.0;
        }
        beam.point_masses.push(BeamPointMass {
            name: "pod".into(),
            y_m: 2.3,
            x_offset_m: -0.4,
            mass_kg: 7.0,
            pitch_inertia_kgm2: 0.9,
        });
        // ∫ m = 8 kg (+7), ∫ m e = 0.2·8 = 1.6 (−2.8), ∫ (I + m e²) = 0.5·4 + 0.04·8 = 2.32 (+0.9 + 7·0.16).
        let (mass, moment, inertia) = (15.0, 1.6 - 2.8, 2.32 + 0.9 + 1.12);
        for f in [MassFormulation::Consistent, MassFormulation::Lumped] {
            let m = mass_matrix(&beam, f).unwrap();
            let mut uw = DVector::zeros(3 * n);
            let mut up = DVector::zeros(3 * n);
            for i in 0..n {
                uw[dof(i, W)] = 1.0;
                up[dof(i, PHI)] = 1.0;
            }
            assert!(((uw.transpose() * &m * &uw)[0] - mass).abs() < 1e-12, "{f:?}");
            // w_cg = w − e φ: the cross term is −∫ m e.
            assert!(((uw.transpose() * &m * &up)[0] + moment).abs() < 1e-12, "{f:?}");
            assert!(((up.transpose() * &m * &up)[0] - inertia).abs() < 1e-12, "{f:?}");
            assert!((&m - m.transpose()).amax() < 1e-14);
        }
    }
}
