//! Fuel tanks, point masses and mass cases.

use serde::Serialize;

/// A wing fuel tank on the starboard half wing. Within it the running fuel mass is
/// proportional to the box cross-section area b(y)·h(y), at the box centroid (docs/design.md §4).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FuelTank {
    /// Tank name.
    pub name: String,
    /// Inboard end \[m\].
    pub y_start_m: f64,
    /// Outboard end \[m\].
    pub y_end_m: f64,
    /// Capacity \[kg\].
    pub capacity_kg: f64,
    /// Usable fraction of the capacity [-].
    pub usable_frac: f64,
}

impl FuelTank {
    /// Usable fuel mass when full \[kg\].
    pub fn usable_kg(&self) -> f64 {
        self.capacity_kg * self.usable_frac
    }

    /// Whether this tank and `other` share a length of span longer than `tol_m` (tanks that
    /// only touch end to end do not). A tank fills the box between its ends (docs/method.md
    /// §5.2), so two tanks on one span would put two fuels in one box volume.
    pub fn overlaps(&self, other: &FuelTank, tol_m: f64) -> bool {
        self.y_start_m.max(other.y_start_m) < self.y_end_m.min(other.y_end_m) - tol_m
    }
}

/// A concentrated mass on the starboard half wing (engine, store, gear).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointMass {
    /// Name.
    pub name: String,
    /// Spanwise position \[m\].
    pub y_m: f64,
    /// Chordwise position of its centre of gravity (aft positive) \[m\].
    pub x_m: f64,
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Pitch inertia about its own centre of gravity, about the spanwise axis \[kg m²\]
    /// (PointMasses `pitch_inertia`, default 0: a mass concentrated at its cg). Used by the
    /// beam's mass matrix (docs/method.md §9.4); the static loads need only the mass.
    pub pitch_inertia_kgm2: f64,
    /// Mass cases that carry it (`None` = all).
    pub cases: Option<Vec<String>>,
}

impl PointMass {
    /// Whether the mass case `name` carries this mass (names compared case-insensitively).
    pub fn carried_in(&self, mass_case: &str) -> bool {
        match &self.cases {
            None => true,
            Some(list) => list.iter().any(|c| c.eq_ignore_ascii_case(mass_case)),
        }
    }
}

/// The usable wing fuel of one half wing in mass case `mc` \[kg\]: Σ usable_t · fill_t.
pub fn half_wing_fuel_kg(tanks: &[FuelTank], mc: &MassCase) -> f64 {
    tanks.iter().zip(&mc.fuel_fill).map(|(t, fill)| t.usable_kg() * fill).sum()
}

/// The mass case of the "1 g, MTOW" static case (docs/method.md §9.5): the heaviest one and,
/// among those of that mass (to 1e-9 relative), the one with the most wing fuel; the first in
/// input order when they tie again. `None` when there is no mass case.
///
/// ```
/// use wingbox::model::{heaviest_fuel_mass_case, FuelTank, MassCase};
/// let tank = FuelTank { name: "t".into(), y_start_m: 0.0, y_end_m: 5.0, capacity_kg: 100.0, usable_frac: 1.0 };
/// let mc = |name: &str, mass_kg: f64, fill: f64| MassCase { name: name.into(), mass_kg, fuel_fill: vec![fill] };
/// // two MTOW cases: the one with full tanks is the 1 g case, wherever it stands
/// let cases = [mc("MTOW-half", 5000.0, 0.5), mc("MTOW-full", 5000.0, 1.0), mc("MZFW", 4000.0, 0.0)];
/// assert_eq!(heaviest_fuel_mass_case(&[tank], &cases), Some(1));
/// ```
pub fn heaviest_fuel_mass_case(tanks: &[FuelTank], mass_cases: &[MassCase]) -> Option<usize> {
    let heaviest = mass_cases.iter().map(|m| m.mass_kg).filter(|m| m.is_finite()).reduce(f64::max)?;
    let mut best: Option<(usize, f64)> = None;
    for (i, mc) in mass_cases.iter().enumerate() {
        if !(mc.mass_kg >= heaviest * (1.0 - 1e-9)) {
            continue;
        }
        let fuel = half_wing_fuel_kg(tanks, mc);
        if best.is_none_or(|(_, f)| fuel > f) {
            best = Some((i, fuel));
        }
    }
    best.map(|(i, _)| i)
}

/// A mass case: aircraft mass and the fill of each wing tank.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MassCase {
    /// Name (`MTOW`, `MZFW`, ...).
    pub name: String,
    /// Aircraft mass \[kg\].
    pub mass_kg: f64,
    /// Fill fraction of each tank of `Aircraft::tanks`, same order [-].
    pub fuel_fill: Vec<f64>,
}
