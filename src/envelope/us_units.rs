//! The US customary units in which the airworthiness codes state their numbers (lb, ft, kt,
//! psf), as exact conversion factors to SI. Only this module converts; the formulas work in SI.

use crate::model::G0_MPS2;

/// International foot [m] (exact, 1959 agreement).
pub const FOOT_M: f64 = 0.3048;
/// International knot = 1852 m/h [m/s] (exact).
pub const KNOT_MPS: f64 = 1852.0 / 3600.0;
/// Avoirdupois pound [kg] (exact, 1959 agreement).
pub const POUND_KG: f64 = 0.453_592_37;
/// Pound-force = 1 lb × g0 [N] (exact).
pub const POUND_FORCE_N: f64 = POUND_KG * G0_MPS2;
/// Pound-force per square foot [Pa] (= 47.880 Pa).
pub const PSF_PA: f64 = POUND_FORCE_N / (FOOT_M * FOOT_M);

/// A weight in newtons expressed in pound-force [lbf].
pub fn lbf_from_n(weight_n: f64) -> f64 {
    weight_n / POUND_FORCE_N
}

/// A wing loading in pascals expressed in pound-force per square foot [psf].
pub fn psf_from_pa(wing_loading_pa: f64) -> f64 {
    wing_loading_pa / PSF_PA
}

/// An altitude in metres expressed in feet [ft].
pub fn ft_from_m(altitude_m: f64) -> f64 {
    altitude_m / FOOT_M
}

/// A speed in feet per second expressed in metres per second [m/s].
pub fn mps_from_fps(speed_fps: f64) -> f64 {
    speed_fps * FOOT_M
}

/// A speed in knots expressed in metres per second [m/s].
pub fn mps_from_kt(speed_kt: f64) -> f64 {
    speed_kt * KNOT_MPS
}

/// A speed in metres per second expressed in knots [kt].
pub fn kt_from_mps(speed_mps: f64) -> f64 {
    speed_mps / KNOT_MPS
}
