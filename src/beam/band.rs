//! Symmetric band matrices: storage of the lower band and the product with a vector.
//!
//! The beam's element matrices couple two neighbouring nodes of three DOFs each, so the global
//! mass matrix has half-bandwidth 5: storage and product are O(n) in the number of stations
//! (Golub & Van Loan, *Matrix Computations*, 4th ed., §1.2.1, band storage), instead of the
//! O(n²) of a dense matrix.

/// A symmetric n × n matrix holding entries with |i − j| ≤ `bandwidth` (the lower band stored,
/// row by row).
#[derive(Debug, Clone, PartialEq)]
pub struct SymBand {
    n: usize,
    bandwidth: usize,
    /// Row i holds columns i − bandwidth … i at `i (b + 1) + (j + b − i)`.
    data: Vec<f64>,
}

impl SymBand {
    /// The zero matrix of order `n` with half-bandwidth `bandwidth`.
    pub fn zeros(n: usize, bandwidth: usize) -> SymBand {
        SymBand { n, bandwidth, data: vec![0.0; n * (bandwidth + 1)] }
    }

    /// The order n.
    pub fn order(&self) -> usize {
        self.n
    }

    /// The half-bandwidth.
    pub fn bandwidth(&self) -> usize {
        self.bandwidth
    }

    fn index(&self, i: usize, j: usize) -> usize {
        i * (self.bandwidth + 1) + (j + self.bandwidth - i)
    }

    /// Entry (i, j) (zero outside the band).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        if i - j > self.bandwidth || i >= self.n {
            return 0.0;
        }
        self.data[self.index(i, j)]
    }

    /// Add `v` to entry (i, j) when i ≥ j, the stored triangle. A symmetric scatter adds both
    /// (i, j) and (j, i); the upper one is the same number and is skipped here, so scattering a
    /// symmetric element matrix entry by entry builds the symmetric matrix once. Entries
    /// outside the band are a programming error of the assembly and are ignored (debug builds
    /// assert).
    pub fn add_lower(&mut self, i: usize, j: usize, v: f64) {
        if i < j {
            return;
        }
        debug_assert!(i - j <= self.bandwidth && i < self.n, "entry ({i}, {j}) outside the band");
        if i - j <= self.bandwidth && i < self.n {
            let k = self.index(i, j);
            self.data[k] += v;
        }
    }

    /// y = A x.
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        let b = self.bandwidth;
        y.iter_mut().for_each(|v| *v = 0.0);
        for i in 0..self.n {
            let row = &self.data[i * (b + 1)..(i + 1) * (b + 1)];
            let j0 = i.saturating_sub(b);
            let mut acc = row[b] * x[i];
            for j in j0..i {
                let a = row[j + b - i];
                acc += a * x[j];
                y[j] += a * x[i];
            }
            y[i] += acc;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// A symmetric positive definite band matrix (diagonally dominant) and its dense copy.
    fn sample(n: usize, b: usize) -> (SymBand, DMatrix<f64>) {
        let mut a = SymBand::zeros(n, b);
        let mut d = DMatrix::zeros(n, n);
        for i in 0..n {
            for j in i.saturating_sub(b)..=i {
                let v = if i == j { 10.0 + i as f64 } else { 1.0 / (1.0 + (i + 2 * j) as f64) };
                a.add_lower(i, j, v);
                d[(i, j)] = v;
                d[(j, i)] = v;
            }
        }
        (a, d)
    }

    /// The band product against nalgebra's dense one of the same matrix.
    #[test]
    fn band_product_matches_dense() {
        let (a, d) = sample(40, 5);
        let x: Vec<f64> = (0..40).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut y = vec![0.0; 40];
        a.mul_vec(&x, &mut y);
        let yd = &d * nalgebra::DVector::from_vec(x.clone());
        for i in 0..40 {
            assert!((y[i] - yd[i]).abs() < 1e-13, "{i}");
        }
        assert_eq!(a.get(3, 30), 0.0);
        assert_eq!(a.get(30, 27), a.get(27, 30));
    }
}
