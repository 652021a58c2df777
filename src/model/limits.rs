//! Size and magnitude limits of the model: the largest and smallest values wingbox accepts, so
//! that a unit slip or a pasted serial number is refused before it overflows an integral or
//! exhausts memory. The reader and the model checks ([`crate::model::validate`]) both use them.

/// Largest number of stations accepted.
pub const MAX_STATIONS: usize = 100_000;
/// Most point masses, tanks, mass cases, explicit load cases and altitudes accepted.
pub const MAX_ITEMS: usize = 10_000;
/// Most altitudes of the load-case matrix.
pub const MAX_ALTITUDES: usize = 100;
/// Most V-n diagrams (mass cases × altitudes): each is a flight envelope with its tuned gusts
/// searched at VC and VD, about 3 ms of work (`docs/performance.md`), so 10 000 take half a
/// minute; 10 000 mass cases × 100 altitudes (each within its own limit) would take an hour.
pub const MAX_DIAGRAMS: usize = 10_000;
/// Most (load case × station) values of one quantity: 50 million (3 quantities × 8 bytes ×
/// 50 M = 1.2 GB for the per-case loads). Beyond that the run would exhaust memory.
pub const MAX_CASE_STATIONS: usize = 50_000_000;
/// Largest length anywhere in the model \[m\]: 10 km (no aircraft is near; a value beyond is a
/// unit slip or a pasted serial number, and would overflow the moment integrals).
pub const MAX_LENGTH_M: f64 = 1e4;
/// Smallest chord, spar depth, box width, pitch and gauge \[m\]: 1 µm (below it the section
/// formulas divide by nearly nothing).
pub const MIN_LENGTH_M: f64 = 1e-6;
/// Smallest box width as a fraction of the chord (rear_spar − front_spar) [-].
pub const MIN_BOX_CHORD_FRACTION: f64 = 0.01;
/// Largest mass anywhere in the model \[kg\]: a million tonnes.
pub const MAX_MASS_KG: f64 = 1e9;
/// Largest speed [m/s]: about Mach 9.
pub const MAX_SPEED_MPS: f64 = 3000.0;
/// Largest modulus or strength \[Pa\]: 10 TPa (diamond is 1.2 TPa).
pub const MAX_MODULUS_PA: f64 = 1e13;
/// Smallest modulus or strength \[Pa\].
pub const MIN_MODULUS_PA: f64 = 1e3;
/// Largest magnitude of a coefficient or chord fraction (cl, cm, x_ac, x_cg, k, n) [-].
pub const MAX_COEFFICIENT: f64 = 1e3;

/// Smallest magnitude of a coefficient the formulas divide by (cl_alpha, cl_max, buckling
/// coefficients) [-].
pub const MIN_COEFFICIENT: f64 = 1e-3;

/// Smallest mean |cl| over the half wing for trimmed lift [-].
pub const MIN_MEAN_CL: f64 = 1e-6;
/// Smallest net trimmed lift shape ∫cl·c dy as a fraction of ∫|cl·c| dy [-].
pub const MIN_NET_LIFT_FRACTION: f64 = 1e-3;

/// Most errors listed in one report (the rest are counted).
pub const MAX_LISTED_ERRORS: usize = 25;
