//! Readers: the aircraft workbook (calamine) or CSV folder, unit parsing, and the aerodynamic
//! and geometry importers. Every error names the file, sheet, row and column (or line).

pub mod aero;
pub mod aircraft;
pub mod airfoil;
pub mod avl;
pub mod degengeom;
pub mod legacy;
pub mod parameters;
pub mod schema;
pub mod sheets;
pub mod table;
pub mod text;
pub mod units;
pub mod vspaero;
pub mod xflr5;

use std::path::Path;

use crate::error::Error;
use crate::model::Aircraft;

pub use sheets::SheetSet;

/// What was read from one input: the model and the raw sheets (echoed in the Inputs sheet).
#[derive(Debug, Clone)]
pub struct InputBundle {
    /// The validated SI model.
    pub aircraft: Aircraft,
    /// The sheets as read.
    pub sheets: SheetSet,
    /// The thesis workbook's inputs, when the input has `Legacy` sheets.
    pub legacy: Option<crate::model::legacy::LegacyInputs>,
}

/// Read and check an aircraft workbook or CSV folder.
pub fn read_input(path: &Path) -> Result<InputBundle, Error> {
    let sheets = sheets::read_sheets(path)?;
    let aircraft = aircraft::build_aircraft(&sheets, &aircraft::file_stem(path), &aircraft::base_dir(path))?;
    let legacy = legacy::read_legacy(&sheets)?;
    Ok(InputBundle { aircraft, sheets, legacy })
}
