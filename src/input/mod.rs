//! Readers: the aircraft workbook (calamine) or CSV folder, unit parsing, and the aerodynamic
//! and geometry importers. Every error names the file, sheet, row and column (or line).

pub mod aero;
pub mod airfoil;
pub mod avl;
pub mod degengeom;
pub mod text;
pub mod units;
pub mod vspaero;
pub mod xflr5;
