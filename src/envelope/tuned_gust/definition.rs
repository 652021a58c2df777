//! The discrete gust of 14 CFR 25.341(a) (Amdt 25-86, 25-141) and CS 25.341(a): gust
//! gradients H, the reference gust velocity Uref, the flight profile alleviation factor Fg, the
//! design gust velocity Uds and the 1-cos gust shape.
//!
//! Source: `docs/far25-and-sizing.md` §1.9 (14 CFR 25.341(a)(2)–(6)), §1.17 (CS-25 metric
//! constants), worked values §6b and §6c.
//!
//! Two codes give the same rule in different units: [`GustCode::Far25`] (feet: H 30 … 350 ft,
//! Uds = Uref Fg (H/350 ft)^(1/6), Fgz = 1 − Zmo/250 000 ft, Uref 56/44/20.86 ft/s) and
//! [`GustCode::Cs25Metric`] (metres: H 9 … 107 m, (H/107 m)^(1/6), Zmo/76 200 m, Uref
//! 17.07/13.41/6.36 m/s). wingbox uses `Far25`; `Cs25Metric` is the unit check (their tuned
//! Δn differ by less than 0.1 %, from the rounding of 350 ft to 107 m and of the Uref values).

use crate::envelope::gust::{self, GustSpeed};
use crate::envelope::us_units::FOOT_M;

/// Which text of the 25.341(a) discrete gust the constants come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GustCode {
    /// 14 CFR 25.341(a), Amdt 25-141: constants in feet (converted exactly to SI).
    Far25,
    /// CS 25.341(a): the metric constants (docs/far25-and-sizing.md §1.17).
    Cs25Metric,
}

/// CS-25 Uref table: (geopotential altitude \[m\], Uref [m/s EAS]) (docs/far25-and-sizing.md §1.17).
const CS25_UREF_EAS_MPS: [(f64, f64); 3] = [(0.0, 17.07), (4_572.0, 13.41), (18_288.0, 6.36)];

impl GustCode {
    /// Shortest and longest gust gradient H \[m\]: 30 ft … 350 ft (25.341(a)(3)) or 9 m … 107 m
    /// (CS 25.341(a)(3)).
    pub fn h_gradient_range_m(self) -> (f64, f64) {
        match self {
            GustCode::Far25 => (30.0 * FOOT_M, 350.0 * FOOT_M),
            GustCode::Cs25Metric => (9.0, 107.0),
        }
    }

    /// The gradient H_ref of the Uds law Uds = Uref Fg (H/H_ref)^(1/6) \[m\]: 350 ft or 107 m.
    pub fn h_reference_m(self) -> f64 {
        self.h_gradient_range_m().1
    }

    /// The altitude at which Fgz = 1 − Zmo/Z0 would vanish, Z0 \[m\]: 250 000 ft = 76 200 m
    /// (both codes; 25.341(a)(6)).
    pub fn fgz_altitude_m(self) -> f64 {
        match self {
            GustCode::Far25 => 250_000.0 * FOOT_M,
            GustCode::Cs25Metric => 76_200.0,
        }
    }

    /// Reference gust velocity Uref [m/s EAS] at `altitude_m` for airplane speeds between VB
    /// and VC (25.341(a)(5)(i)): 56 ft/s at sea level, linear to 44 ft/s at 15 000 ft, linear
    /// to 20.86 ft/s at 60 000 ft (held outside 0 … 60 000 ft). At VD half of it
    /// (25.341(a)(5)(ii)). `Far25` is [`gust::uref_eas_mps`]; `Cs25Metric` uses the metric
    /// table 17.07/13.41/6.36 m/s at 0/4 572/18 288 m.
    pub fn uref_eas_mps(self, speed: GustSpeed, altitude_m: f64) -> f64 {
        let at_vc = match self {
            GustCode::Far25 => gust::uref_eas_mps(altitude_m),
            GustCode::Cs25Metric => piecewise_linear_held(&CS25_UREF_EAS_MPS, altitude_m),
        };
        match speed {
            GustSpeed::Vd => 0.5 * at_vc,
            GustSpeed::Vb | GustSpeed::Vc => at_vc,
        }
    }

    /// Design gust velocity Uds = Uref Fg (H/H_ref)^(1/6) [m/s EAS] (25.341(a)(4)).
    pub fn uds_eas_mps(self, uref_eas_mps: f64, fg: f64, h_gradient_m: f64) -> f64 {
        uref_eas_mps * fg * (h_gradient_m / self.h_reference_m()).powf(1.0 / 6.0)
    }
}

/// Linear interpolation in a table sorted by x, held at the end values outside it.
fn piecewise_linear_held(table: &[(f64, f64)], x: f64) -> f64 {
    let (first, last) = (table[0], table[table.len() - 1]);
    if x <= first.0 {
        return first.1;
    }
    if x >= last.0 {
        return last.1;
    }
    for pair in table.windows(2) {
        let ((x0, y0), (x1, y1)) = (pair[0], pair[1]);
        if x <= x1 {
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
        }
    }
    last.1
}

/// Gust velocity of the 1-cos gust U(s) = (Uds/2)(1 − cos(π s/H)) for 0 ≤ s ≤ 2H, zero
/// outside (25.341(a)(2)); s and H in the same length unit, U in the unit of `uds`.
pub fn one_minus_cosine(uds: f64, s: f64, h_gradient: f64) -> f64 {
    if (0.0..=2.0 * h_gradient).contains(&s) {
        0.5 * uds * (1.0 - (std::f64::consts::PI * s / h_gradient).cos())
    } else {
        0.0
    }
}

/// dU/ds of [`one_minus_cosine`]: (Uds/2)(π/H) sin(π s/H) inside the gust, zero outside.
pub fn one_minus_cosine_slope(uds: f64, s: f64, h_gradient: f64) -> f64 {
    if (0.0..=2.0 * h_gradient).contains(&s) {
        let k = std::f64::consts::PI / h_gradient;
        0.5 * uds * k * (k * s).sin()
    } else {
        0.0
    }
}

/// Flight profile alleviation factor of 25.341(a)(6) for one airplane: Fg = ½(Fgz + Fgm) at
/// sea level, rising linearly to 1 at Zmo.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfileAlleviation {
    /// R1 = MLW/MTOW [-].
    pub r1: f64,
    /// R2 = MZFW/MTOW [-].
    pub r2: f64,
    /// Maximum operating altitude Zmo \[m\].
    pub zmo_m: f64,
    /// Fgm = sqrt(R2 tan(π R1/4)) [-].
    pub fgm: f64,
    /// Fgz = 1 − Zmo/250 000 ft [-].
    pub fgz: f64,
    /// Fg at sea level = ½(Fgz + Fgm) [-].
    pub fg_sea_level: f64,
}

impl ProfileAlleviation {
    /// Fg from the mass ratios R1 = MLW/MTOW, R2 = MZFW/MTOW and Zmo \[m\] (25.341(a)(6);
    /// docs/far25-and-sizing.md §6c: R1 0.877551, R2 0.829932, Zmo 39 800 ft → Fg(SL) 0.833890).
    pub fn new(code: GustCode, r1: f64, r2: f64, zmo_m: f64) -> ProfileAlleviation {
        let fgm = (r2 * (std::f64::consts::FRAC_PI_4 * r1).tan()).sqrt();
        let fgz = 1.0 - zmo_m / code.fgz_altitude_m();
        ProfileAlleviation { r1, r2, zmo_m, fgm, fgz, fg_sea_level: 0.5 * (fgz + fgm) }
    }

    /// Fg at `altitude_m`: linear from the sea-level value to 1 at Zmo, 1 at and above Zmo,
    /// the sea-level value below sea level (25.341(a)(6)); 1 everywhere when Zmo ≤ 0.
    pub fn fg_at(&self, altitude_m: f64) -> f64 {
        if altitude_m >= self.zmo_m || self.zmo_m <= 0.0 {
            return 1.0;
        }
        let f = (altitude_m / self.zmo_m).max(0.0);
        self.fg_sea_level + (1.0 - self.fg_sea_level) * f
    }
}
