//! Readers: the aircraft workbook (calamine) or CSV folder, unit parsing, and the aerodynamic
//! and geometry importers. Every error names the file, sheet, row and column (or line).

pub mod units;
