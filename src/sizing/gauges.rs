//! Minimum gauges and rounding up to standard gauges.

/// The smallest standard gauge ≥ `t_m` (with a relative tolerance of 1e-12 so a thickness
/// that equals a gauge to rounding stays on it). Returns the thickness unchanged when `gauges`
/// is empty, and `None` when it exceeds the largest gauge.
pub fn round_up_to_gauge(t_m: f64, gauges_m: &[f64]) -> Option<f64> {
    if gauges_m.is_empty() {
        return Some(t_m);
    }
    gauges_m.iter().copied().find(|&g| g >= t_m * (1.0 - 1e-12))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounds_up_to_the_next_gauge() {
        let g = [0.5e-3, 0.8e-3, 1.0e-3, 1.6e-3];
        assert_eq!(round_up_to_gauge(0.81e-3, &g), Some(1.0e-3));
        assert_eq!(round_up_to_gauge(0.8e-3, &g), Some(0.8e-3));
        assert_eq!(round_up_to_gauge(0.8e-3 * (1.0 + 1e-14), &g), Some(0.8e-3));
        assert_eq!(round_up_to_gauge(2e-3, &g), None);
        assert_eq!(round_up_to_gauge(2e-3, &[]), Some(2e-3));
    }
}
