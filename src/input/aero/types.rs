//! The shared aero types: the neutral half-wing load every reader produces ([`SpanwiseAero`]
//! and its [`Strip`]s), the options and selectors of a read ([`AeroOptions`], [`CaseSelector`],
//! [`SurfaceSelector`], [`HalfSelector`]), and the raw strip a reader hands to the half-wing
//! assembly. Every aero module builds on this one; it imports none of them.

use crate::error::InputError;
use crate::input::text::file_error;

/// Which program's file a [`SpanwiseAero`] came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AeroFormat {
    /// OpenVSP/VSPAERO `.lod` span-load file (any of the 13-, 14-, 16- or 62-column layouts).
    VspaeroLod,
    /// XFLR5 operating-point export (`.txt` or `.csv`).
    Xflr5OpPoint,
    /// AVL strip forces (`FS` command output).
    AvlStripForces,
}

impl AeroFormat {
    /// A name for messages and reports.
    pub fn name(self) -> &'static str {
        match self {
            AeroFormat::VspaeroLod => "VSPAERO .lod span loads",
            AeroFormat::Xflr5OpPoint => "XFLR5 operating-point export",
            AeroFormat::AvlStripForces => "AVL strip forces",
        }
    }
}

/// One spanwise strip of the half wing, in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Strip {
    /// Strip centre, from the centreline \[m\].
    pub y_m: f64,
    /// Local chord \[m\].
    pub chord_m: f64,
    /// Section lift coefficient on strip area and the free-stream q [-]. `cl·c` is the span loading.
    pub cl: f64,
    /// Section pitching-moment coefficient, nose-up positive, on q·c² per unit span [-], about
    /// the point named by [`SpanwiseAero::cm_reference`]; `None` when the file has no moment.
    pub cm: Option<f64>,
    /// Force coefficient along the wing's z axis (VSPAERO `Cz`), used to move `cm` to the
    /// quarter chord exactly; `None` when the file has none.
    pub cz: Option<f64>,
    /// Strip width Δy \[m\] (from the file, or rebuilt: see [`SpanwiseAero::width_origin`]).
    pub width_m: f64,
    /// The 1-based line of the file the strip was read from.
    pub source_line: usize,
}

impl Strip {
    /// Span loading cl·c \[m\].
    pub fn cl_c_m(&self) -> f64 {
        self.cl * self.chord_m
    }
}

/// Where the strip widths came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WidthOrigin {
    /// Given by the file (AVL `Area/Chord`, VSPAERO 7.x `dSpan`).
    File,
    /// Rebuilt from the centres taken as strip midpoints, from this root edge \[m\].
    FromCentres {
        /// Inner edge of the innermost strip \[m\].
        root_edge_m: f64,
    },
    /// Rebuilt as midpoints between centres (the fallback when the centres are not midpoints).
    MidpointsBetweenCentres {
        /// Inner edge of the innermost strip \[m\].
        root_edge_m: f64,
    },
}

/// The point a strip's `cm` is taken about.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CmReference {
    /// The section quarter chord (XFLR5 `CmAirf@chord/4`, AVL `cm_c/4`).
    QuarterChord,
    /// Each station's aerodynamic centre `x_ac` of the planform it was moved to
    /// ([`SpanwiseAero::transfer_cm_to_axis`]).
    StationAxis,
    /// A fixed moment reference point, in file coordinates scaled to m (VSPAERO `Cmy` is about
    /// `Xcg_, Ycg_, Zcg_` of the case header).
    Point {
        /// x of the point \[m\].
        x_m: f64,
        /// y of the point \[m\].
        y_m: f64,
        /// z of the point \[m\].
        z_m: f64,
    },
}

/// Which half of the wing the strips are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HalfWing {
    /// The y > 0 strips, as they are.
    Starboard,
    /// The y < 0 strips, mirrored to y > 0.
    PortMirrored,
}

impl HalfWing {
    /// Words for messages and descriptions.
    pub fn describe(self) -> &'static str {
        match self {
            HalfWing::Starboard => "starboard half, y > 0",
            HalfWing::PortMirrored => "port half, y < 0, mirrored",
        }
    }
}

/// Which half to take.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HalfSelector {
    /// Starboard when the surface has strips at y > 0, else the port half mirrored.
    #[default]
    Auto,
    /// The y > 0 strips.
    Starboard,
    /// The y < 0 strips, mirrored.
    Port,
}

/// Which case (AoA, Mach, β) of a multi-case file to take.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum CaseSelector {
    /// The first case (the only one in XFLR5 and AVL files).
    #[default]
    First,
    /// The n-th case, 1-based, in file order.
    Index(usize),
    /// The one case matching every given value (to 1e-6).
    Condition {
        /// Angle of attack \[deg\].
        alpha_deg: Option<f64>,
        /// Mach number [-].
        mach: Option<f64>,
        /// Sideslip \[deg\].
        beta_deg: Option<f64>,
    },
}

impl CaseSelector {
    /// Pick one of the `count` cases of `file`; `condition` gives a case's (AoA, Mach, β) for
    /// matching, `describe` its words for messages. Returns the 0-based index.
    pub(crate) fn pick(
        &self,
        file: &str,
        count: usize,
        condition: impl Fn(usize) -> (Option<f64>, Option<f64>, Option<f64>),
        describe: impl Fn(usize) -> String,
    ) -> Result<usize, InputError> {
        let list = || (0..count).map(&describe).collect::<Vec<_>>().join("; ");
        match *self {
            CaseSelector::First => {
                if count == 0 {
                    Err(file_error(file, "the file holds no case"))
                } else {
                    Ok(0)
                }
            }
            CaseSelector::Index(n) => {
                if n >= 1 && n <= count {
                    Ok(n - 1)
                } else {
                    Err(file_error(file, format!("no case {n}: the file holds {count} case(s): {}", list())))
                }
            }
            CaseSelector::Condition { alpha_deg, mach, beta_deg } => {
                let hits: Vec<usize> = (0..count)
                    .filter(|&i| {
                        let (a, m, b) = condition(i);
                        matches_wanted(alpha_deg, a) && matches_wanted(mach, m) && matches_wanted(beta_deg, b)
                    })
                    .collect();
                let wanted = format!(
                    "{}{}{}",
                    alpha_deg.map(|v| format!(" AoA = {v} deg")).unwrap_or_default(),
                    mach.map(|v| format!(" Mach = {v}")).unwrap_or_default(),
                    beta_deg.map(|v| format!(" beta = {v} deg")).unwrap_or_default()
                );
                match hits.as_slice() {
                    [one] => Ok(*one),
                    [] => Err(file_error(file, format!("no case with{wanted}: the file holds {}", list()))),
                    _ => Err(file_error(
                        file,
                        format!(
                            "{} cases match{wanted}; give more of AoA, Mach, beta or a case number: {}",
                            hits.len(),
                            list()
                        ),
                    )),
                }
            }
        }
    }
}

/// Whether a case's value `have` matches the wanted one (to 1e-6 relative); no wish matches all.
fn matches_wanted(want: Option<f64>, have: Option<f64>) -> bool {
    match (want, have) {
        (None, _) => true,
        (Some(w), Some(h)) => (w - h).abs() <= 1e-6 * (1.0 + w.abs()),
        (Some(_), None) => false,
    }
}

/// Which lifting surface (span-load set, wing table, AVL surface) to take.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum SurfaceSelector {
    /// The main wing (the default): the largest lifting surface with its mirror half, never a
    /// vertical one (rule in `surfaces.rs`, docs/method.md §5.8); the choice and the surfaces
    /// passed over are stated in [`SpanwiseAero::surface_description`].
    #[default]
    MainWing,
    /// The first surface in the file (with its mirror half where the file lists one).
    First,
    /// By the number the file gives it (VSPAERO `Wing`/`VortexSheet` set, AVL `Surface #`,
    /// XFLR5 table order 1, 2, …).
    Number(i64),
    /// By name, case-insensitive: VSPAERO Comp-table component name (every set of that name,
    /// e.g. both halves), XFLR5 wing name (`Main Wing`), AVL surface name (with its `(YDUP)` copy).
    Name(String),
}

/// How to read an aero file.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroOptions {
    /// Which case.
    pub case: CaseSelector,
    /// Which surface.
    pub surface: SurfaceSelector,
    /// Which half.
    pub half: HalfSelector,
    /// Metres per file length unit, for files without units (VSPAERO `Lunit`, AVL). Default
    /// 1: the file is taken to be in metres. XFLR5 files are always in metres.
    pub length_unit_m: f64,
    /// Kilograms per file mass unit (VSPAERO `Munit`, in `Rho_`). Default 1 (kg).
    pub mass_unit_kg: f64,
    /// Seconds per file time unit (VSPAERO `Tunit`, in `Vinf_`). Default 1 (s).
    pub time_unit_s: f64,
}

impl Default for AeroOptions {
    fn default() -> Self {
        AeroOptions {
            case: CaseSelector::First,
            surface: SurfaceSelector::MainWing,
            half: HalfSelector::Auto,
            length_unit_m: 1.0,
            mass_unit_kg: 1.0,
            time_unit_s: 1.0,
        }
    }
}

impl AeroOptions {
    /// A VSPAERO model built in feet with ρ in slug/ft³ and V in ft/s.
    pub fn feet_slugs() -> Self {
        AeroOptions { length_unit_m: 0.3048, mass_unit_kg: 14.593_902_937_206_364, ..Default::default() }
    }
    /// Dynamic pressure factor from file units to Pa: mass/(length·time²).
    pub(crate) fn pressure_unit_pa(&self) -> f64 {
        self.mass_unit_kg / (self.length_unit_m * self.time_unit_s * self.time_unit_s)
    }
}

/// What the file itself says the wing's coefficients are, for checking the strip integral.
#[derive(Debug, Clone, PartialEq)]
pub struct FileTotals {
    /// Lift coefficient of the symmetric wing (both halves), referred to
    /// [`SpanwiseAero::reference_area_m2`].
    pub cl: f64,
    /// Pitching-moment coefficient about the moment reference point, where the file gives it.
    pub cmy: Option<f64>,
    /// Where these numbers are in the file and how they compare with the strips.
    pub basis: String,
}

/// A spanwise load distribution from VSPAERO, XFLR5 or AVL, reduced to one half wing, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct SpanwiseAero {
    /// The program that wrote the file.
    pub format: AeroFormat,
    /// The file, as named by the caller.
    pub file: String,
    /// The case: e.g. `case 2 of 2 (line 56): Mach 0.15, AoA 10 deg, beta 0 deg`.
    pub case_description: String,
    /// The surface: e.g. `sets 1, 2 'WingGeom' (starboard half)`; when the main wing was chosen
    /// among several surfaces, why, and the surfaces passed over.
    pub surface_description: String,
    /// Which half the strips are.
    pub half: HalfWing,
    /// Free-stream dynamic pressure \[Pa\], when the file holds it (VSPAERO `½·Rho_·Vinf_²`).
    pub q_pa: Option<f64>,
    /// Free-stream speed [m/s], when the file holds it.
    pub speed_mps: Option<f64>,
    /// Angle of attack \[deg\].
    pub alpha_deg: Option<f64>,
    /// Mach number [-].
    pub mach: Option<f64>,
    /// Sideslip \[deg\].
    pub beta_deg: Option<f64>,
    /// Aircraft mass \[kg\], when the file holds it.
    pub mass_kg: Option<f64>,
    /// The area the file's coefficients are referred to \[m²\] (VSPAERO `Sref_`, AVL `Sref` or
    /// 2·`Ssurf`, XFLR5 the wing's own area 2·Σc·Δy, since XFLR5 does not write Sref).
    pub reference_area_m2: Option<f64>,
    /// Reference chord \[m\] (VSPAERO `Cref_`, AVL `Cref`).
    pub reference_chord_m: Option<f64>,
    /// Reference span \[m\] (VSPAERO `Bref_`, AVL `Bref`).
    pub reference_span_m: Option<f64>,
    /// The strips, root first.
    pub strips: Vec<Strip>,
    /// Where the widths came from.
    pub width_origin: WidthOrigin,
    /// What `cm` is about (`None` when no strip has a `cm`).
    pub cm_reference: Option<CmReference>,
    /// The file's own totals for this wing, if it has them.
    pub file_totals: Option<FileTotals>,
}

impl SpanwiseAero {
    /// Half-wing integral of the span loading, Σ cl·c·Δy over the strips \[m²\].
    pub fn cl_c_integral_m2(&self) -> f64 {
        self.strips.iter().map(|s| s.cl_c_m() * s.width_m).sum()
    }
    /// Half-wing area from the strips, Σ c·Δy \[m²\].
    pub fn strip_area_m2(&self) -> f64 {
        self.strips.iter().map(|s| s.chord_m * s.width_m).sum()
    }
    /// Outer edge of the outermost strip \[m\].
    pub fn tip_edge_m(&self) -> f64 {
        self.strips.last().map(|s| s.y_m + 0.5 * s.width_m).unwrap_or(0.0)
    }
    /// Lift coefficient of the symmetric wing from the strips,
    /// `CL = Σ cl·c·Δy / (S/2)` with S = [`Self::reference_area_m2`]: the half wing's lift over
    /// half the reference area, i.e. both halves over S.
    pub fn cl_from_strips(&self) -> Option<f64> {
        let s = self.reference_area_m2?;
        (s > 0.0).then(|| self.cl_c_integral_m2() / (0.5 * s))
    }
    /// Pitching-moment coefficient of the symmetric wing from the strips, when `cm` is about a
    /// fixed point: `CMy = Σ cm·c²·Δy / ((S/2)·Cref)`.
    pub fn cmy_from_strips(&self) -> Option<f64> {
        let (s, c) = (self.reference_area_m2?, self.reference_chord_m?);
        if !matches!(self.cm_reference, Some(CmReference::Point { .. })) || s <= 0.0 || c <= 0.0 {
            return None;
        }
        let mut sum = 0.0;
        for strip in &self.strips {
            sum += strip.cm? * strip.chord_m * strip.chord_m * strip.width_m;
        }
        Some(sum / (0.5 * s * c))
    }

    /// Move `cm` from a fixed moment reference point to each strip's quarter chord, given the
    /// quarter-chord x \[m\] at a strip's y (from the planform). The transfer is
    /// `cm_c/4 = cm_ref + cz·(x_c/4 − x_ref)/c` (a force `cz·q·c` per unit span at the quarter
    /// chord, nose-up positive with x aft), using `cl` where the file gives no `cz`. The
    /// chordwise force times `(z − z_ref)` is neglected: exact for a planar wing in the plane of
    /// the reference point. Does nothing when `cm` is already about the quarter chord.
    pub fn transfer_cm_to_quarter_chord(&mut self, x_quarter_chord_m: impl Fn(f64) -> f64) {
        let Some(CmReference::Point { x_m, .. }) = self.cm_reference else {
            return;
        };
        for s in &mut self.strips {
            if let Some(cm) = s.cm {
                let force = s.cz.unwrap_or(s.cl);
                if s.chord_m > 0.0 {
                    s.cm = Some(cm + force * (x_quarter_chord_m(s.y_m) - x_m) / s.chord_m);
                }
            }
        }
        self.cm_reference = Some(CmReference::QuarterChord);
    }

    /// Move `cm` to the axis the Stations sheet's `cm` is about: at a strip's y, the point
    /// `x_le(y) + x_ac(y)·c(y)` of the planform (leading edge \[m\], aerodynamic centre as a
    /// fraction of chord, chord \[m\]). From a fixed reference point (VSPAERO `Cmy`) the transfer
    /// is that of [`Self::transfer_cm_to_quarter_chord`] to this point; from the quarter chord
    /// (XFLR5, AVL) it is `cm_ac = cm_c/4 + cl·(x_ac − 0.25)·c/c_strip` (the section lift at
    /// c/4, nose-up positive about a point aft of it; Anderson, Fundamentals of Aerodynamics
    /// §4.3, the moment transfer along the chord). Returns what was done, in words.
    pub fn transfer_cm_to_axis(
        &mut self,
        x_le_m: impl Fn(f64) -> f64,
        chord_m: impl Fn(f64) -> f64,
        x_ac_frac: impl Fn(f64) -> f64,
    ) -> String {
        let Some(reference) = self.cm_reference else {
            return "the file holds no pitching moment".to_string();
        };
        for s in &mut self.strips {
            let (Some(cm), true) = (s.cm, s.chord_m > 0.0) else { continue };
            let (x_le, c, x_ac) = (x_le_m(s.y_m), chord_m(s.y_m), x_ac_frac(s.y_m));
            s.cm = Some(match reference {
                CmReference::Point { x_m, .. } => cm + s.cz.unwrap_or(s.cl) * (x_le + x_ac * c - x_m) / s.chord_m,
                CmReference::QuarterChord => cm + s.cl * (x_ac - 0.25) * c / s.chord_m,
                CmReference::StationAxis => cm,
            });
        }
        self.cm_reference = Some(CmReference::StationAxis);
        match reference {
            CmReference::Point { x_m, y_m, z_m } => format!(
                "the file's cm is about its moment reference point ({x_m}, {y_m}, {z_m}) m: moved to each station's \
                 x_ac (cm + {}·(x_le + x_ac·c − {x_m})/c)",
                if self.strips.iter().all(|s| s.cz.is_some()) { "Cz" } else { "cl" }
            ),
            CmReference::QuarterChord => {
                "the file's cm is about the quarter chord: moved to each station's x_ac (cm + cl·(x_ac − 0.25))"
                    .to_string()
            }
            CmReference::StationAxis => "the file's cm is already about the stations' x_ac".to_string(),
        }
    }
}

/// A strip as a reader found it, before the half wing is chosen (file units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RawStrip {
    pub y: f64,
    pub chord: f64,
    pub cl: f64,
    pub cm: Option<f64>,
    pub cz: Option<f64>,
    pub width: Option<f64>,
    pub line: usize,
}
