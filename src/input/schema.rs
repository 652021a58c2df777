//! The input sheets and their columns (docs/design.md §4): names, units and meanings, for the template
//! and for messages. The readers in [`crate::input::aircraft`] accept exactly these keys.

/// One column of an input sheet.
#[derive(Debug, Clone, Copy)]
pub struct ColumnDoc {
    /// Header key.
    pub key: &'static str,
    /// Unit written in the template header (empty for text columns).
    pub unit: &'static str,
    /// Meaning and default.
    pub meaning: &'static str,
}

const fn c(key: &'static str, unit: &'static str, meaning: &'static str) -> ColumnDoc {
    ColumnDoc { key, unit, meaning }
}

/// Columns of `Stations`, root first.
pub const STATIONS: &[ColumnDoc] = &[
    c(
        "y",
        "m",
        "spanwise position from the aircraft centreline (or eta [-] = y/(b/2)); strictly increasing, root first",
    ),
    c("chord", "m", "local chord"),
    c("x_le", "m", "leading-edge x, aft positive (default 0)"),
    c("cl", "-", "section lift coefficient; only its shape matters with lift_scaling = trim"),
    c("cm", "-", "section pitching-moment coefficient about x_ac, nose-up positive (default 0)"),
    c("x_ac", "-", "aerodynamic centre, fraction of chord (default 0.25)"),
    c("h_front", "m", "front spar depth (or give t_c [-] for a NACA 4-digit thickness form)"),
    c("h_rear", "m", "rear spar depth"),
    c("mass", "kg/m", "wing structure and systems mass per unit span (default 0)"),
    c("x_cg", "-", "chordwise centre of that mass, fraction of chord (default 0.40)"),
    c(
        "nonstructural_mass",
        "kg/m",
        "the part of mass that is not box structure (systems, LE/TE, …), kept by --iterate (default 0)",
    ),
    c("t_skin_upper", "mm", "as-designed upper skin, for a margin check (optional)"),
    c("t_skin_lower", "mm", "as-designed lower skin (optional)"),
    c("t_web_front", "mm", "as-designed front spar web (optional)"),
    c("t_web_rear", "mm", "as-designed rear spar web (optional)"),
    c("t_rib", "mm", "as-designed rib web (optional)"),
];

/// Columns of `Fuel`.
pub const FUEL: &[ColumnDoc] = &[
    c("tank", "", "tank name"),
    c("y_start", "m", "inboard end"),
    c("y_end", "m", "outboard end"),
    c("capacity", "kg", "capacity of one side's tank"),
    c("usable", "-", "usable fraction (default 1.0)"),
];

/// Columns of `PointMasses`.
pub const POINT_MASSES: &[ColumnDoc] = &[
    c("name", "", "engine, store, gear …"),
    c("y", "m", "spanwise position"),
    c("x", "m", "chordwise cg position, aft positive (or x_c [-], fraction of the local chord)"),
    c("mass", "kg", "mass"),
    c(
        "pitch_inertia",
        "kg m2",
        "pitch inertia about its own cg, spanwise axis, for the beam's modes (optional, default 0)",
    ),
    c("cases", "", "mass cases that carry it, comma separated (default all)"),
];

/// Columns of `MassCases`.
pub const MASS_CASES: &[ColumnDoc] = &[
    c("case", "", "mass-case name (MTOW, MZFW, …)"),
    c("mass", "kg", "aircraft mass"),
    c("fuel", "-", "fill fraction of every wing tank (or one column fuel:<tank> [-] per tank)"),
];

/// Columns of `Materials`.
pub const MATERIALS: &[ColumnDoc] = &[
    c("name", "", "material name, used by skin_material etc."),
    c("E", "GPa", "Young's modulus"),
    c("G", "GPa", "shear modulus (default E/(2(1+nu)))"),
    c("nu", "-", "Poisson's ratio"),
    c("density", "kg/m3", "density"),
    c("Fty", "MPa", "tensile yield strength"),
    c("Ftu", "MPa", "tensile ultimate strength"),
    c("Fcy", "MPa", "compressive yield strength (default Fty)"),
    c("Fsu", "MPa", "shear ultimate strength (default 0.6 Ftu)"),
    c("source", "", "where the values come from"),
];

/// Columns of `LoadCases`.
pub const LOAD_CASES: &[ColumnDoc] = &[
    c("case", "", "load-case name"),
    c("mass_case", "", "mass case it applies to"),
    c("n", "-", "limit load factor"),
    c("v", "m/s", "equivalent airspeed"),
    c("altitude", "m", "altitude (default 0)"),
];

/// Columns of `Gauges`.
pub const GAUGES: &[ColumnDoc] = &[
    c("component", "", "skin, web, rib or all"),
    c("t", "mm", "a standard gauge; sized thicknesses round up to the next one"),
];

/// Columns of the `Aircraft` sheet.
pub const PARAMETER_TABLE: &[ColumnDoc] = &[
    c("parameter", "", "parameter name"),
    c("value", "", "value"),
    c("unit", "", "unit of the value (empty = SI)"),
    c("note", "", "source or remark"),
];
