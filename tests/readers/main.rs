//! The input side of wingbox: the importers of aerodynamic and airfoil files on real samples
//! and damaged copies, the `aero_file` parameter, the bundled aircraft files, and the
//! bad-input corpus (`tests/bad_inputs/`: how it is generated, what the binary and the library
//! say for each entry, and every check of model validation). Helpers shared with the other
//! test binaries are in `tests/common`.

#![warn(clippy::too_many_lines)]

#[path = "../common/mod.rs"]
mod common;

mod aero_file;
mod aero_fit;
mod aircraft_files;
mod bad_input_corpus;
mod bad_input_exports;
mod bad_input_exports_cases;
mod bad_input_generate;
mod bad_input_model;
mod export_fixtures;
mod first_hour;
mod import_airfoil;
mod import_avl;
mod import_degengeom;
mod import_dispatch;
mod import_exports;
mod import_folder;
mod import_fuzz;
mod import_surfaces;
mod import_vsp3;
mod import_vspaero;
mod import_xflr5;
mod mass_inputs;
