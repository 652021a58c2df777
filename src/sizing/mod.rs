//! Covers, spar webs, ribs, gauges, margins of safety and mass (DESIGN §5).

pub mod stiffness;
