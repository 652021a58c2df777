//! The aerodynamic importers: VSPAERO, XFLR5 and AVL span-load files read into one neutral
//! half-wing load ([`SpanwiseAero`]) and mapped onto planform stations.
//!
//! | module | job |
//! |---|---|
//! | `types.rs` | the shared types: [`SpanwiseAero`], [`Strip`], the options and selectors |
//! | `half_wing.rs` | half-wing assembly: choose and mirror a half, sort, strip widths ([`strip_edges_from_centres`]) |
//! | `vspaero.rs`, `xflr5.rs`, `avl.rs` | one reader per program, each on the shared types and the half-wing assembly only |
//! | `read.rs` | format detection and dispatch to the readers ([`detect_format`], [`read_aero`]) |
//! | `surfaces.rs` | the main-wing choice among the surfaces of a file (largest with its mirror half, never a vertical one) |
//! | `fit.rs` | the file against the planform it is applied to: span and chords compared, the likely length unit ([`check_fit`]) |
//! | `stations.rs` | mapping strip loads onto planform stations ([`map_to_stations`], [`TipRule`]) |
//!
//! # Conventions (docs/design.md §3)
//! Strips are on the starboard half wing, `y` from the centreline, root first. A port half is
//! mirrored (`y → −y`). The running lift is `l(y) = q·cl(y)·c(y)`, so the quantity carried from
//! file to model is the span loading `cl·c` \[m\]; `q` is given when the file holds it.
//!
//! # Strip widths
//! The integrals need each strip's width Δy. AVL (`Area/Chord`) and VSPAERO 7.x (`dSpan`) give
//! it. VSPAERO 3.x–6.x and XFLR5 give only strip centres, and the widths are rebuilt by
//! [`strip_edges_from_centres`]: each centre is taken as the midpoint of its strip, so from a root
//! edge `e₀` the edges are `eᵢ = 2·yᵢ − eᵢ₋₁`. The root edge is the centreline (`e₀ = 0`)
//! when the file holds strips on both sides of it (or one on it); otherwise the innermost centre
//! minus half the first spacing, not below 0. If that recursion gives a strip of zero or negative
//! width (centres that are not midpoints), edges fall back to midpoints between centres. On the
//! sample `jarc99_valcs1_vlm_v6.lod` the rebuilt edges (0, 1.11188, 2.33732, 3.47486, 4.37452,
//! 4.99998) are the DegenGeom cross-sections of the same wing (0, 1.111889, 2.337313, 3.474874,
//! 4.374508, 5.0) within 3e-5, and Σ Cl·c·Δy/(Sref/2) = 0.681167 against the file's CL 0.68117.

// `InputError` (src/error.rs) is the project's error type for user input and is larger than
// clippy's `result_large_err` threshold; boxing it is a decision for error.rs, not a reader.
#![allow(clippy::result_large_err)]

pub mod avl;
pub(crate) mod fit;
mod half_wing;
mod read;
mod stations;
pub(crate) mod surfaces;
mod types;
pub mod vspaero;
pub mod xflr5;

pub use fit::{check_fit, Fit, CHORD_TOLERANCE, SPAN_TOLERANCE};
pub use half_wing::strip_edges_from_centres;
pub use read::{detect_format, read_aero, read_aero_file, FileFormat};
pub use stations::{map_to_stations, map_to_stations_to_tip, trapezoid, StationAero, TipRule};
pub use types::{
    AeroFormat, AeroOptions, CaseSelector, CmReference, FileTotals, HalfSelector, HalfWing, SpanwiseAero, Strip,
    SurfaceSelector, WidthOrigin,
};
