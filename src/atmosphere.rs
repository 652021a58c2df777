//! International Standard Atmosphere (ICAO Doc 7488/3, US Standard Atmosphere 1976) from
//! −5 km to 20 km geopotential altitude (troposphere and lower stratosphere), and the
//! EAS/TAS/Mach conversions that go with it.
//!
//! This module's one job: given a geopotential altitude, say what the standard air is like
//! there, and convert between equivalent, true and Mach airspeeds. Every other stage uses this
//! one implementation (`docs/far25-and-sizing.md` §0 item 5).
//!
//! Constants and formulas are those of docs/far25-and-sizing.md §2 (US Standard Atmosphere 1976 summary,
//! scipp.ucsc.edu; constants ICAO Doc 7488/3):
//!
//! * troposphere, h ≤ 11 000 m: `T = T0 − L h`, `p = p0 (T/T0)^(g0/(R L))`;
//! * lower stratosphere, 11 000 m < h ≤ 20 000 m: `T = 216.65 K`,
//!   `p = p11 exp(−g0 (h − 11 000)/(R T11))`;
//! * `ρ = p/(R T)`, `σ = ρ/ρ0`, `a = sqrt(γ R T)`; `V_EAS = V_TAS √σ`, `M = V_TAS/a`.
//!
//! ```
//! use wingbox::atmosphere::IsaState;
//! let isa = IsaState::at(11_000.0).unwrap();
//! assert!((isa.density_kg_m3 - 0.36392).abs() < 5e-6);
//! // 150 m/s EAS at 11 km is 275.2 m/s true, Mach 0.933
//! assert!((isa.tas_from_eas(150.0) - 275.2).abs() < 0.1);
//! ```

use crate::si::G0_MPS2;

pub use crate::si::RHO0_KG_M3;

/// Specific gas constant of dry air R = R*/M0 = 8.31432/0.0289644 [J/(kg K)] (ICAO Doc 7488/3;
/// docs/far25-and-sizing.md §2).
pub const R_AIR_J_PER_KG_K: f64 = 287.052_87;
/// Ratio of specific heats of air γ [-] (ICAO Doc 7488/3).
pub const GAMMA_AIR: f64 = 1.4;
/// Sea-level temperature T0 \[K\] (ICAO Doc 7488/3).
pub const T0_K: f64 = 288.15;
/// Sea-level pressure p0 \[Pa\] (ICAO Doc 7488/3).
pub const P0_PA: f64 = 101_325.0;
/// Temperature lapse rate of the troposphere L [K/m] (ICAO Doc 7488/3).
pub const LAPSE_RATE_K_PER_M: f64 = 0.0065;
/// Geopotential altitude of the tropopause \[m\] (ICAO Doc 7488/3).
pub const TROPOPAUSE_M: f64 = 11_000.0;
/// Temperature of the lower stratosphere T11 = T0 − L·11 000 m \[K\] (ICAO Doc 7488/3).
pub const T11_K: f64 = 216.65;
/// Highest altitude modelled \[m\]: top of the isothermal layer used here (ICAO: 20 km).
pub const MAX_ALTITUDE_M: f64 = 20_000.0;
/// Lowest altitude modelled \[m\] (the ICAO/US 1976 tables start at −5 km).
pub const MIN_ALTITUDE_M: f64 = -5_000.0;
/// Effective Earth radius for geopotential altitude r0 \[m\] (US Standard Atmosphere 1976).
pub const EARTH_RADIUS_M: f64 = 6_356_766.0;

/// An altitude the atmosphere cannot give.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AtmosphereError {
    /// Outside −5 000 m … 20 000 m, or not a number.
    #[error(
        "altitude {altitude_m} m is outside the standard atmosphere of wingbox \
         ({MIN_ALTITUDE_M} m to {MAX_ALTITUDE_M} m geopotential)"
    )]
    OutOfRange {
        /// The altitude asked for \[m\].
        altitude_m: f64,
    },
}

/// The state of the ISA at one geopotential altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IsaState {
    /// Geopotential altitude h \[m\].
    pub altitude_m: f64,
    /// Static temperature T \[K\].
    pub temperature_k: f64,
    /// Static pressure p \[Pa\].
    pub pressure_pa: f64,
    /// Density ρ [kg/m³].
    pub density_kg_m3: f64,
    /// Density ratio σ = ρ/ρ0 [-] (ρ0 = 1.225 kg/m³).
    pub sigma: f64,
    /// Speed of sound a = sqrt(γ R T) [m/s].
    pub speed_of_sound_mps: f64,
}

/// Exponent g0/(R L) of the troposphere pressure law (= 5.255 88, docs/far25-and-sizing.md §2) [-].
fn troposphere_exponent() -> f64 {
    G0_MPS2 / (R_AIR_J_PER_KG_K * LAPSE_RATE_K_PER_M)
}

/// Temperature \[K\] and pressure \[Pa\] at geopotential altitude `h_m`, assumed in range.
/// Troposphere `T = T0 − L h`, `p = p0 (T/T0)^(g0/(R L))`; above 11 km isothermal,
/// `p = p11 exp(−g0 (h − 11 000)/(R T11))` (docs/far25-and-sizing.md §2).
fn temperature_pressure(h_m: f64) -> (f64, f64) {
    if h_m <= TROPOPAUSE_M {
        let t = T0_K - LAPSE_RATE_K_PER_M * h_m;
        (t, P0_PA * (t / T0_K).powf(troposphere_exponent()))
    } else {
        let p11 = P0_PA * (T11_K / T0_K).powf(troposphere_exponent());
        let p = p11 * (-G0_MPS2 * (h_m - TROPOPAUSE_M) / (R_AIR_J_PER_KG_K * T11_K)).exp();
        (T11_K, p)
    }
}

impl IsaState {
    /// The standard atmosphere at geopotential altitude `altitude_m` \[m\], −5 km … 20 km.
    pub fn at(altitude_m: f64) -> Result<IsaState, AtmosphereError> {
        if !(MIN_ALTITUDE_M..=MAX_ALTITUDE_M).contains(&altitude_m) {
            return Err(AtmosphereError::OutOfRange { altitude_m });
        }
        let (t, p) = temperature_pressure(altitude_m);
        let rho = p / (R_AIR_J_PER_KG_K * t);
        Ok(IsaState {
            altitude_m,
            temperature_k: t,
            pressure_pa: p,
            density_kg_m3: rho,
            sigma: rho / RHO0_KG_M3,
            speed_of_sound_mps: (GAMMA_AIR * R_AIR_J_PER_KG_K * t).sqrt(),
        })
    }

    /// True airspeed from equivalent airspeed, V_TAS = V_EAS/√σ [m/s].
    pub fn tas_from_eas(&self, v_eas_mps: f64) -> f64 {
        v_eas_mps / self.sigma.sqrt()
    }

    /// Equivalent airspeed from true airspeed, V_EAS = V_TAS √σ [m/s].
    pub fn eas_from_tas(&self, v_tas_mps: f64) -> f64 {
        v_tas_mps * self.sigma.sqrt()
    }

    /// Mach number of an equivalent airspeed, M = V_EAS/(a √σ) [-].
    pub fn mach_from_eas(&self, v_eas_mps: f64) -> f64 {
        self.tas_from_eas(v_eas_mps) / self.speed_of_sound_mps
    }

    /// Equivalent airspeed of a Mach number, V_EAS = M a √σ [m/s] (the Mach-limited speed
    /// of docs/method.md §2 / 25.335(a)(3), (b)).
    pub fn eas_from_mach(&self, mach: f64) -> f64 {
        self.eas_from_tas(mach * self.speed_of_sound_mps)
    }

    /// Mach number of a true airspeed, M = V_TAS/a [-].
    pub fn mach_from_tas(&self, v_tas_mps: f64) -> f64 {
        v_tas_mps / self.speed_of_sound_mps
    }
}

/// Geopotential altitude h = r0 z/(r0 + z) of a geometric altitude z \[m\]
/// (US Standard Atmosphere 1976, eq. 18). The atmosphere and all wingbox altitudes are
/// geopotential; the difference is 0.3 % at 20 km.
pub fn geopotential_from_geometric_m(geometric_m: f64) -> f64 {
    EARTH_RADIUS_M * geometric_m / (EARTH_RADIUS_M + geometric_m)
}
