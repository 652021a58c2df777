//! OnShape exports: a bill of materials (CSV or XLSX, [`read_bom`]) and the mass properties of
//! the REST API (JSON, [`read_mass_json`]), both turned into [`MassItem`]s in the aircraft axes
//! through the CAD frame given once ([`CadFrame`]).
//!
//! | module | job |
//! |---|---|
//! | `frame.rs` | the CAD frame: origin, axes, unit ([`CadFrame`]) |
//! | `bom.rs` | the BOM table: columns by header name, structured BOMs, masses with units |
//! | `mass_json.rs` | the `bodies { mass, centroid, inertia }` response |

pub mod bom;
pub mod frame;
pub mod mass_json;

pub use bom::{read_bom, Bom, BomColumns, BomPart};
pub use frame::CadFrame;
pub use mass_json::{read_mass_json, JsonBody, MassJson};

use crate::input::mass_items::{is_wing_part, MassItem};

/// The parts of `bom` as mass items: each row quantity × mass, at its position in the aircraft
/// axes when the BOM has one; wing structure by `wing_words`. `whole_aircraft`: the BOM lists
/// both wings, so a wing part's mass is halved for the starboard wing.
pub fn bom_items(bom: &Bom, frame: &CadFrame, wing_words: &[String], whole_aircraft: bool) -> Vec<MassItem> {
    bom.parts
        .iter()
        .map(|p| MassItem {
            name: if p.quantity == 1.0 { p.name.clone() } else { format!("{} (× {})", p.name, p.quantity) },
            mass_kg: p.quantity * p.mass_kg,
            cg_m: p.position_cad.map(|c| frame.point(c)),
            inertia_kgm2: None,
            wing_structure: is_wing_part(&p.name, wing_words),
            both_halves: whole_aircraft,
            mirror_y_m: None,
            source: p.source.clone(),
        })
        .collect()
}

/// The bodies of `json` as mass items in the aircraft axes (`frame.unit_m` is not applied:
/// OnShape's API answers in metres); wing structure by `wing_words` on the name (or id). A
/// body is one part, on one side: a wing part's mass is its own, placed on its side.
pub fn json_items(json: &MassJson, frame: &CadFrame, wing_words: &[String], file: &str) -> Vec<MassItem> {
    let si = CadFrame { unit_m: 1.0, origin: frame.origin.map(|o| o * frame.unit_m), ..frame.clone() };
    json.bodies
        .iter()
        .map(|b| {
            let name = b.name.clone().unwrap_or_else(|| b.id.clone());
            let cg = si.point(b.centroid_m);
            let wing = is_wing_part(&name, wing_words);
            MassItem {
                name: name.clone(),
                mass_kg: b.mass_kg,
                cg_m: Some(cg),
                inertia_kgm2: Some(si.inertia(b.inertia)),
                // a wing part on the port side is the mirror of a starboard one: not counted twice
                wing_structure: wing && cg[1] >= 0.0,
                both_halves: false,
                mirror_y_m: None,
                source: format!("{file}: body '{}'", b.id),
            }
        })
        .collect()
}
