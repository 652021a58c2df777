//! The lowest natural frequencies and modes of K φ = ω² M φ (K of the clamped beam, M band
//! positive semi-definite) by subspace iteration with Rayleigh–Ritz projection.
//!
//! Method: Bathe, *Finite Element Procedures*, 2nd ed., §11.6 (subspace iteration: the q wanted
//! vectors iterated in a block of p = max(2q, q + 8); each step X̄ = K⁻¹ M X, then the Ritz
//! analysis on span X̄: K_r = X̄ᵀ K X̄, M_r = X̄ᵀ M X̄, K_r Q = M_r Q Ω², X = X̄ Q). Here
//!
//! * K⁻¹ is applied by `flexibility.rs` (statics and curvature integration: exact, O(n) and
//!   well conditioned, no assembled K), and K_r = X̄ᵀ (M X) since K X̄ = M X;
//! * the small problem is solved for λ = 1/ω² as in `modes.rs`, with the roles of K and M
//!   exchanged so that M_r may be singular: K_r = V D Vᵀ, T = V D^(−1/2) (directions with
//!   D below 10⁻¹² of its largest are dependent and dropped), C_r = Tᵀ M_r T = S Θ Sᵀ,
//!   Q = T S: the Ritz vectors X = X̄ Q satisfy Xᵀ K X = I and Xᵀ M X = Θ, and massless DOFs
//!   (λ = 0) never reach the wanted end of the spectrum.
//!
//! Every step costs p band products and p recurrences, O(n p), plus O(n p²) for the
//! projections: linear in the number of stations. Convergence is tested on the residual of
//! each wanted Ritz pair, r = K⁻¹ M x − θ x, formed by the next step: ‖r‖ ≤ 10⁻¹⁰ θ ‖x‖
//! (then θ is exact to rounding: its error is of order ‖r‖²/gap, Parlett, *The Symmetric
//! Eigenvalue Problem*, Thm 11.7.1), or ‖r‖ ≤ 10⁻⁶ θ ‖x‖ with the Ritz values unchanged to
//! 4 ε between two steps (the rounding floor of a very large model). The start block is
//! deterministic pseudo-random (splitmix64): no eigenvector is orthogonal to it by a symmetry
//! of the model, and identical runs give identical bytes.

use super::band::SymBand;
use super::flexibility;
use super::model::BeamModel;
use super::BeamError;
use nalgebra::{DMatrix, SymmetricEigen};

/// Largest number of subspace steps.
pub const MAX_STEPS: usize = 400;

/// A converged eigenpair: λ = 1/ω² and x with xᵀ K x = 1, xᵀ M x = λ.
#[derive(Debug, Clone)]
pub struct RitzPair {
    /// λ = 1/ω² \[s²\].
    pub lambda: f64,
    /// The K-normalised mode shape on the free DOFs.
    pub x: Vec<f64>,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// Deterministic start vectors in [−1, 1] (splitmix64, Steele, Lea & Flood, OOPSLA 2014).
fn start_block(n: usize, p: usize) -> Vec<Vec<f64>> {
    let mut state: u64 = 0x005E_ED0F_BEA4;
    let mut next = move || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    (0..p).map(|_| (0..n).map(|_| next()).collect()).collect()
}

/// The symmetric p × p matrix aᵢᵀ bⱼ (symmetrised).
/// M v for every vector v of a block.
fn mass_times(m: &SymBand, block: &[Vec<f64>]) -> Vec<Vec<f64>> {
    block
        .iter()
        .map(|v| {
            let mut out = vec![0.0; m.order()];
            m.mul_vec(v, &mut out);
            out
        })
        .collect()
}

fn gram(a: &[Vec<f64>], b: &[Vec<f64>]) -> DMatrix<f64> {
    let p = a.len();
    let mut g = DMatrix::zeros(p, p);
    for i in 0..p {
        for j in 0..=i {
            let v = 0.5 * (dot(&a[i], &b[j]) + dot(&a[j], &b[i]));
            g[(i, j)] = v;
            g[(j, i)] = v;
        }
    }
    g
}

fn eigen(h: DMatrix<f64>) -> Result<SymmetricEigen<f64, nalgebra::Dyn>, BeamError> {
    let r = h.nrows();
    SymmetricEigen::try_new(h, f64::EPSILON, 1000 * r.max(1)).ok_or(BeamError::Numerical { matrix: "mass" })
}

/// Σⱼ block[j] · coefficients[(j, k)] for each column k of `coefficients`.
fn combine(block: &[Vec<f64>], coefficients: &DMatrix<f64>) -> Vec<Vec<f64>> {
    let n = block.first().map_or(0, Vec::len);
    (0..coefficients.ncols())
        .map(|k| {
            let mut v = vec![0.0; n];
            for (j, col) in block.iter().enumerate() {
                let c = coefficients[(j, k)];
                v.iter_mut().zip(col).for_each(|(x, b)| *x += c * b);
            }
            v
        })
        .collect()
}

/// The Ritz analysis on span X̄ with K X̄ = `kx`: Ritz values θ = 1/ω² (descending) and the
/// Ritz vectors (Xᵀ K X = I, Xᵀ M X = Θ).
fn ritz(m: &SymBand, xbar: &[Vec<f64>], kx: &[Vec<f64>]) -> Result<(Vec<f64>, Vec<Vec<f64>>), BeamError> {
    let k_r = eigen(gram(xbar, kx))?;
    let d_max = k_r.eigenvalues.iter().copied().fold(0.0, f64::max);
    if !(d_max > 0.0 && d_max.is_finite()) {
        return Err(BeamError::Numerical { matrix: "stiffness" });
    }
    let keep: Vec<usize> = (0..xbar.len()).filter(|&i| k_r.eigenvalues[i] > 1e-12 * d_max).collect();
    let mut t = DMatrix::zeros(xbar.len(), keep.len());
    for (c, &i) in keep.iter().enumerate() {
        let s = 1.0 / k_r.eigenvalues[i].sqrt();
        for r in 0..xbar.len() {
            t[(r, c)] = k_r.eigenvectors[(r, i)] * s;
        }
    }
    let y = combine(xbar, &t);
    let my = mass_times(m, &y);
    let c_r = eigen(gram(&y, &my))?;
    let mut order: Vec<usize> = (0..y.len()).collect();
    order.sort_by(|&a, &b| c_r.eigenvalues[b].total_cmp(&c_r.eigenvalues[a]));
    let mut s = DMatrix::zeros(y.len(), y.len());
    for (c, &i) in order.iter().enumerate() {
        s.set_column(c, &c_r.eigenvectors.column(i));
    }
    let theta = order.iter().map(|&i| c_r.eigenvalues[i]).collect();
    Ok((theta, combine(&y, &s)))
}

/// The `want` lowest natural modes of the validated `model` with the free-DOF mass `m`, as
/// eigenpairs with λ = 1/ω² descending; eigenvalues below `massless`·λ_max are massless DOFs
/// and are not returned (so fewer than `want` may come back).
pub fn lowest(model: &BeamModel, m: &SymBand, want: usize, massless: f64) -> Result<Vec<RitzPair>, BeamError> {
    let n = m.order();
    let want = want.min(n).max(1);
    let block = (2 * want).max(want + 8).min(n);
    let mut x = start_block(n, block);
    // the Ritz values of the last step, and whether they had settled since the step before
    let mut previous: Option<(Vec<f64>, bool)> = None;
    for _ in 0..MAX_STEPS {
        // F = M X, X̄ = K⁻¹ F
        let f = mass_times(m, &x);
        let xbar: Vec<Vec<f64>> = f
            .iter()
            .map(|v| {
                let mut out = vec![0.0; n];
                flexibility::solve(model, v, &mut out);
                out
            })
            .collect();
        if let Some((theta, is_settled)) = &previous {
            if let Some(pairs) = converged(theta, *is_settled, &x, &xbar, want, massless) {
                return Ok(pairs);
            }
        }
        let (theta, next) = ritz(m, &xbar, &f)?;
        if !theta.first().is_some_and(|&t| t > 0.0) {
            return Err(BeamError::NoMass);
        }
        let is_settled = previous.as_ref().is_some_and(|(old, _)| settled(old, &theta, want));
        previous = Some((theta, is_settled));
        x = next;
    }
    Err(BeamError::NotConverged { modes: want, steps: MAX_STEPS })
}

/// Whether the first `want` Ritz values agree to 4 ε between two steps.
fn settled(old: &[f64], new: &[f64], want: usize) -> bool {
    old.len() == new.len() && old.iter().zip(new).take(want).all(|(a, b)| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs())
}

/// The wanted pairs when every one has converged: `theta` and `x` the Ritz pairs of the last
/// step, `is_settled` whether θ had settled, `kinv_mx` = K⁻¹ M x.
fn converged(
    theta: &[f64],
    is_settled: bool,
    x: &[Vec<f64>],
    kinv_mx: &[Vec<f64>],
    want: usize,
    massless: f64,
) -> Option<Vec<RitzPair>> {
    let top = *theta.first()?;
    let wanted = theta.iter().take(want).filter(|&&t| t > massless * top).count();
    let ok = (0..wanted).all(|i| {
        let t = theta[i];
        let r: f64 = kinv_mx[i].iter().zip(&x[i]).map(|(a, v)| (a - t * v).powi(2)).sum::<f64>().sqrt();
        let scale = t * norm(&x[i]);
        r <= 1e-10 * scale || (is_settled && r <= 1e-6 * scale)
    });
    ok.then(|| (0..wanted).map(|i| RitzPair { lambda: theta[i], x: x[i].clone() }).collect())
}
