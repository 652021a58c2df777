//! The clamped beam's K⁻¹ f and strain energies without the assembled K: statics of the
//! cantilever, then the curvature integrated from the root.
//!
//! The cantilever is statically determinate, and each element is uniform (EI_e, GJ_e the means
//! of its end values, `element.rs`) with loads at its ends only (nodal forces f_w, moments f_θ
//! conjugate to θ = dw/ds, torques f_φ). The exact solution of such a beam is a cubic in w and
//! linear in φ per element, so the Hermite/linear elements reproduce it at the nodes (Tong,
//! "Exact solution of certain problems by finite-element method", AIAA J. 7 (1969)): the
//! recurrence below equals the finite-element solution K u = f in exact arithmetic. From the
//! tip, per element e (nodes e, e + 1, length h):
//!
//! ```text
//! V_e = Σ_{j>e} f_w,j,   A_j = f_θ,j + A_j+1 + V_j h_j (moment at s_j of the loads at
//! nodes ≥ j),   M(s_e⁺) = A_e+1 + V_e h,   M(s_e+1⁻) = A_e+1,   T_e = Σ_{j>e} f_φ,j;
//! ```
//!
//! then from the clamped root (w = θ = φ = 0), with M linear in the element (M₀ at s_e, M₁ at
//! s_e+1):
//!
//! ```text
//! θ_e+1 = θ_e + h (M₀ + M₁)/(2 EI_e),   w_e+1 = w_e + h θ_e + h² (2M₀ + M₁)/(6 EI_e),
//! φ_e+1 = φ_e + h T_e/GJ_e.
//! ```
//!
//! This is O(n) and as well conditioned as the loads: the assembled K of n elements has a
//! condition number growing as n⁴ (a fourth-order operator), which with 10⁴ stations costs
//! every digit of a double (a tip deflection 4·10⁻⁵ wrong already at 900 elements); sums of
//! loads and of curvatures lose none.
//!
//! Strain energy of a displacement u (for classifying modes): per element, bending
//! ½ ∫ EI_e w''² ds with the Hermite curvature linear between
//! κ₀ = (6(w₂ − w₁)/h − 4θ₁ − 2θ₂)/h and κ₁ = (−6(w₂ − w₁)/h + 2θ₁ + 4θ₂)/h, i.e.
//! EI_e h (κ₀² + κ₀κ₁ + κ₁²)/6, and torsion GJ_e (φ₂ − φ₁)²/(2h) (equal to ½ uᵀ K u split into
//! its bending and torsion blocks, Przemieniecki ch. 5).

use super::assembly::{DOF_PER_NODE, PHI, THETA, W};
use super::model::BeamModel;

/// u = K⁻¹ f on the free DOFs of a validated `model` (free DOF 3(i − 1) + k of node i ≥ 1,
/// component k ∈ {w, θ, φ}), by statics and curvature integration (module documentation).
pub fn solve(model: &BeamModel, f: &[f64], u: &mut [f64]) {
    let n = model.n_nodes();
    let at = |node: usize, k: usize| DOF_PER_NODE * (node - 1) + k;
    // statics from the tip: per element e, the moment at its two ends and its torque
    let mut m_in = vec![0.0; n.saturating_sub(1)];
    let mut m_out = vec![0.0; n.saturating_sub(1)];
    let mut torque = vec![0.0; n.saturating_sub(1)];
    let (mut shear, mut moment, mut t) = (0.0, 0.0, 0.0);
    for e in (0..n.saturating_sub(1)).rev() {
        let j = e + 1;
        let h = model.y_m[j] - model.y_m[e];
        shear += f[at(j, W)];
        moment += f[at(j, THETA)];
        t += f[at(j, PHI)];
        m_out[e] = moment;
        moment += shear * h;
        m_in[e] = moment;
        torque[e] = t;
    }
    // curvature and twist rate integrated from the clamped root
    let (mut w, mut theta, mut phi) = (0.0, 0.0, 0.0);
    for e in 0..n.saturating_sub(1) {
        let s = model.element(e);
        let h = s.length_m;
        let (m0, m1) = (m_in[e], m_out[e]);
        w += h * theta + h * h * (2.0 * m0 + m1) / (6.0 * s.ei_nm2);
        theta += h * (m0 + m1) / (2.0 * s.ei_nm2);
        phi += h * torque[e] / s.gj_nm2;
        let j = e + 1;
        u[at(j, W)] = w;
        u[at(j, THETA)] = theta;
        u[at(j, PHI)] = phi;
    }
}

/// Bending and torsion strain energy ½ uᵀ K u of a free-DOF displacement `u` of a validated
/// `model`, from the element curvatures and twist rates (module documentation).
pub fn strain_energy(model: &BeamModel, u: &[f64]) -> (f64, f64) {
    let value = |node: usize, k: usize| if node == 0 { 0.0 } else { u[DOF_PER_NODE * (node - 1) + k] };
    let (mut bending, mut torsion) = (0.0, 0.0);
    for e in 0..model.n_elements() {
        let s = model.element(e);
        let h = s.length_m;
        let (w1, t1, p1) = (value(e, W), value(e, THETA), value(e, PHI));
        let (w2, t2, p2) = (value(e + 1, W), value(e + 1, THETA), value(e + 1, PHI));
        let slope = (w2 - w1) / h;
        let k0 = (6.0 * slope - 4.0 * t1 - 2.0 * t2) / h;
        let k1 = (-6.0 * slope + 2.0 * t1 + 4.0 * t2) / h;
        bending += s.ei_nm2 * h * (k0 * k0 + k0 * k1 + k1 * k1) / 6.0;
        torsion += s.gj_nm2 * (p2 - p1) * (p2 - p1) / (2.0 * h);
    }
    (bending, torsion)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::beam::assembly;
    use crate::beam::model::UniformBeam;

    /// The recurrence inverts the assembled stiffness: K (K⁻¹ f) = f on a tapered beam with
    /// loads at every DOF (30 elements, well conditioned), and the energies add up to ½ uᵀ K u.
    #[test]
    fn recurrence_inverts_the_assembled_stiffness() {
        let mut b = UniformBeam {
            length_m: 12.0,
            n_elements: 30,
            ei_nm2: 2e7,
            gj_nm2: 4e6,
            ea_n: 1e9,
            mass_kg_per_m: 10.0,
            x_cg_offset_m: 0.1,
            torsional_inertia_kgm2_per_m: 1.0,
        }
        .build()
        .unwrap();
        for i in 0..b.n_nodes() {
            b.ei_nm2[i] = 2e7 * (1.0 - 0.6 * b.y_m[i] / 12.0);
            b.gj_nm2[i] = 4e6 * (1.0 - 0.5 * b.y_m[i] / 12.0);
        }
        let k = assembly::free_block(&assembly::stiffness_matrix(&b).unwrap());
        let n = k.nrows();
        let f: Vec<f64> = (0..n).map(|i| ((i * 7 % 11) as f64 - 5.0) * 100.0).collect();
        let mut u = vec![0.0; n];
        solve(&b, &f, &mut u);
        let ku = &k * nalgebra::DVector::from_vec(u.clone());
        let scale = f.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        for i in 0..n {
            assert!((ku[i] - f[i]).abs() < 1e-9 * scale, "DOF {i}: {} vs {}", ku[i], f[i]);
        }
        let uv = nalgebra::DVector::from_vec(u.clone());
        let (bend, tors) = strain_energy(&b, &u);
        let total = 0.5 * uv.dot(&(&k * &uv));
        assert!(((bend + tors) / total - 1.0).abs() < 1e-10);
    }
}
