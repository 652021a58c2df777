//! Outputs: the annotated workbook, JSON, terminal summary and SVG plots.

pub mod files;
pub mod json;
pub mod summary;
pub mod sheet;
pub mod workbook;
pub mod input_workbook;
