//! OpenVSP files other than the aero ones (`input/aero/`) and DegenGeom (`input/degengeom.rs`):
//! the `.vsp3` model and its wing planforms, and the Mass Properties and Comp Geom reports.
//!
//! | module | job |
//! |---|---|
//! | `vsp3.rs` | the `.vsp3` XML: components, placement, symmetry, wing sections ([`read_vsp3`]) |
//! | `planform.rs` | a wing as a Stations planform in the aircraft axes ([`wing_planform`]) |
//! | `massprops.rs` | the Mass Properties report ([`read_mass_props`]) and the Comp Geom report ([`read_comp_geom`]) |

pub mod massprops;
pub mod planform;
pub mod vsp3;

pub use massprops::{mass_props_items, read_comp_geom, read_mass_props, CompGeom, MassComponent, MassProps};
pub use planform::{wing_planform, PlanformStation, Refinement, WingPlanform};
pub use vsp3::{read_vsp3, Vsp3Geom, Vsp3Model, Vsp3Section};
