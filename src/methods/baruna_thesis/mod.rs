//! Method `baruna-thesis`: recompute the Baruna-1 thesis sizing workbook (Kinanti, IULI;
//! Appendices B–D) exactly as reverse-engineered in `reference/baruna/FINDINGS.md` §2–§4, with
//! every inconsistency of §5/§7 as a named switch ([`Quirk`]) so a team can see, one correction
//! at a time, where the old sheet went wrong.
//!
//! * [`LegacyInputs`] = the `Legacy` rows ([`LegacyRow`]) + the constants ([`LegacyConstants`],
//!   filled from a `LegacyParameters` sheet by name with [`LegacyConstants::set`]).
//! * [`compute`] → [`ThesisSheet`]: every column of tables B1, B2, B3, C1, D1, D2, D3
//!   ([`Table`], documented column by column in [`ColumnDoc`]) and the summary [`ThesisRow`]s.
//! * [`method_comparison`] → root values of the thesis as printed, each quirk corrected alone,
//!   and all corrected ([`ComparisonRow`], [`RootValues`]).
//!
//! With [`Quirks::all_on`] (the default) the printed appendix is reproduced to its last printed
//! digit (integration test `thesis_golden`); each switch off reproduces the root effect that
//! FINDINGS §5 lists, and the §6 variants A–E are subsets of switches (test `thesis_quirks`).
//!
//! ```
//! use wingbox::methods::baruna_thesis::{compute, LegacyInputs, Quirks};
//!
//! let inputs = LegacyInputs::thesis();
//! let printed = compute(&inputs, &Quirks::all_on()).unwrap();
//! assert!((printed.rows[0].t_rib_mm - 39.4235).abs() < 1e-4);
//!
//! let q = Quirks::from_assignments(["isp_formula=box"]).unwrap();
//! let fixed = compute(&inputs, &q).unwrap();
//! assert!((fixed.rows[0].t_rib_mm - 1.098).abs() < 1e-3);
//! ```

mod comparison;
pub mod formulas;
mod inputs;
mod quirks;
mod sheet;
pub mod span;
mod tables;
mod thesis_data;

pub use comparison::{comparison_row, method_comparison, ComparisonRow, RootValues};
pub use inputs::{LegacyConstants, LegacyError, LegacyInputs, LegacyParameter, LegacyRow};
pub use quirks::{Quirk, QuirkError, Quirks};
pub use sheet::{compute, SheetFactors, ThesisRow, ThesisSheet};
pub use tables::{B1Row, B2Row, B3Row, C1Row, ColumnDoc, D1Row, D2Row, D3Row, Table};

/// The method name used in `--method` and the `Aircraft` sheet.
pub const METHOD_NAME: &str = "baruna-thesis";
