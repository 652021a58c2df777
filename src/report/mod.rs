//! Outputs: the annotated workbook, JSON, terminal summary and SVG plots.

pub mod beam_export;
