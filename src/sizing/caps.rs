//! Spar caps (docs/method.md §7.8): each spar has a cap on each cover, a flange of width
//! `spar_cap_width` whose thickness is sized for its share of the bending moment and for the
//! axial load the diagonal tension of a tension-field web puts into it (Bruhn eq. C11.9).

use serde::Serialize;

use crate::model::Material;
use crate::sizing::criteria::margin_of_safety;

/// The design loads of one spar's caps (ultimate).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct CapLoads {
    /// Axial load of each cap from the bending share, P_b = f |M|/(2 h) \[N\] (the four caps carry
    /// f M, two per cover; compression in one cap, tension in the other).
    pub bending_n: f64,
    /// Its case (of |M|).
    pub bending_case: usize,
    /// Compression of each cap from the web's diagonal tension, P_F = k q h cot α/2 \[N\].
    pub diagonal_tension_n: f64,
    /// Its case (of q).
    pub diagonal_tension_case: usize,
}

impl CapLoads {
    /// The compression of the compressed cap, P_b + P_F \[N\].
    pub fn compression_n(&self) -> f64 {
        self.bending_n + self.diagonal_tension_n
    }
    /// The case of the larger part of the compression.
    pub fn case(&self) -> usize {
        if self.diagonal_tension_n > self.bending_n {
            self.diagonal_tension_case
        } else {
            self.bending_case
        }
    }
}

/// One sized spar cap.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CapResult {
    /// Sized flange thickness t = A/w \[m\] (0: no cap needed).
    pub thickness_m: f64,
    /// Area A = max(P_c/Fcy, P_b/Ftu) \[m²\].
    pub area_m2: f64,
    /// MS of the compressed cap at A (None: unloaded).
    pub margin: Option<f64>,
    /// Case of its load (None: unloaded).
    pub case: Option<usize>,
}

/// The cap area a spar needs: compression P_b + P_F against Fcy, tension P_b against Ftu
/// (exact, not rounded: caps are extrusions or machined with the spar) \[m²\].
pub fn cap_area_m2(loads: &CapLoads, material: &Material) -> f64 {
    (loads.compression_n() / material.fcy_pa).max(loads.bending_n / material.ftu_pa)
}

/// Size one spar's caps of flange width `width_m`.
pub fn size_cap(loads: &CapLoads, material: &Material, width_m: f64) -> CapResult {
    let area_m2 = cap_area_m2(loads, material);
    let loaded = loads.compression_n() > 0.0;
    CapResult {
        thickness_m: area_m2 / width_m,
        area_m2,
        margin: if loaded { margin_of_safety(material.fcy_pa * area_m2, loads.compression_n()) } else { None },
        case: loaded.then(|| loads.case()),
    }
}
