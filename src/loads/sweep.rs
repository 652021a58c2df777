//! The resolution of aircraft-axis moments into box bending and torsion at a swept station
//! (docs/method.md §5.6); the sweep angles themselves are planform geometry
//! ([`crate::model::sweep_angles_rad`]).

/// Box bending moment and torque from the aircraft-axis moments at a station with sweep Λ:
/// M = M_x cosΛ − M_y sinΛ, T = M_x sinΛ + M_y cosΛ (the moment vector projected on the
/// normal to and along the reference axis).
#[inline]
pub fn resolve(mx: f64, my: f64, cos_sweep: f64, sin_sweep: f64) -> (f64, f64) {
    (mx * cos_sweep - my * sin_sweep, mx * sin_sweep + my * cos_sweep)
}
