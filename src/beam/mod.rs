//! Beam finite elements of the wing box: Euler–Bernoulli bending and St Venant torsion on the
//! station grid, static deflection and twist, natural frequencies.
//!
//! The half wing is a cantilever along y, clamped at its first (root) node. Each node carries
//! three degrees of freedom, in this order:
//!
//! | DOF | symbol | meaning | NASTRAN |
//! |---|---|---|---|
//! | 0 | w | vertical deflection, up positive \[m\] | T3 |
//! | 1 | θ = dw/dy | bending slope \[rad\] | R1 |
//! | 2 | φ | twist about the y axis, nose-up positive \[rad\] | R2 |
//!
//! With x aft and z up (docs/design.md §3), a nose-up twist φ moves a point a distance e aft of the
//! reference axis by −e φ vertically, so a mass aft of the axis couples w and φ.
//!
//! * `model`: the condensed beam ([`BeamModel`]) and its checks; nodal lumping of its mass.
//! * `element`: element stiffness (Hermite cubic bending, linear torsion), consistent mass
//!   and consistent loads.
//! * [`assembly`]: global matrices and the clamped-root reduction.
//! * `static_solve`: deflection and twist under vertical loads and torques.
//! * [`band`]: symmetric band matrices (the mass matrix); `flexibility`: K⁻¹ f by statics and
//!   curvature integration, and the strain energies: every solver is linear in the number of
//!   stations.
//! * `modes`: natural frequencies and mode shapes, classified as bending or torsion; the
//!   lowest few by `subspace` (subspace iteration on the band matrices).
//!
//! ```
//! use wingbox::beam::{solve_static, BeamLoads, UniformBeam};
//! // Uniform cantilever, L = 10 m, EI = 1e7 N m², tip load P = 1 kN:
//! // w_tip = P L³/(3 EI) = 1e3·1e3/3e7 = 0.0333 m (Hermite elements are exact at the nodes).
//! let beam = UniformBeam { length_m: 10.0, n_elements: 10, ei_nm2: 1e7, gj_nm2: 1e6, ea_n: 1e9,
//!     mass_kg_per_m: 10.0, x_cg_offset_m: 0.0, torsional_inertia_kgm2_per_m: 1.0 }.build().unwrap();
//! let mut loads = BeamLoads::default();
//! loads.nodal_force_z_n = vec![0.0; 11];
//! loads.nodal_force_z_n[10] = 1e3;
//! let s = solve_static(&beam, &loads).unwrap();
//! assert!((s.tip_deflection_m / (1e3 * 1e3 / 3e7) - 1.0).abs() < 1e-10);
//! ```

pub mod assembly;
pub mod band;
pub(crate) mod element;
pub(crate) mod flexibility;
pub(crate) mod from_aircraft;
pub(crate) mod model;
pub(crate) mod modes;
pub(crate) mod static_solve;
pub(crate) mod subspace;

pub use assembly::MassFormulation;
pub use model::{BeamModel, BeamPointMass, NodalMass, UniformBeam};
pub use modes::{
    first_bending_and_torsion, lowest_modes, modal_analysis, ModalSolution, Mode, ModeKind, FIRST_SEARCH_MODES,
    MAX_DENSE_NODES, MAX_SEARCHED_MODES,
};
pub use static_solve::{solve_static, BeamLoads, StaticSolution};

/// Why a beam model cannot be built, solved or exported.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BeamError {
    /// Fewer than two nodes.
    #[error("beam model: at least 2 nodes (stations) are needed, found {found}")]
    TooFewNodes {
        /// Number of nodes given.
        found: usize,
    },
    /// A per-node array has the wrong length.
    #[error("beam model: '{field}' has {found} values, expected {expected} (one per node)")]
    LengthMismatch {
        /// Which array.
        field: &'static str,
        /// Number of nodes.
        expected: usize,
        /// Number of values given.
        found: usize,
    },
    /// A value is NaN or infinite.
    #[error("beam model: '{field}' at node {index} is not a finite number ({value})")]
    NotFinite {
        /// Which array.
        field: &'static str,
        /// 0-based node (or point-mass) index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// Node positions do not strictly increase.
    #[error(
        "beam model: y must strictly increase from root to tip, but node {index} is at {y_m} m after {y_prev_m} m"
    )]
    NotIncreasing {
        /// 0-based index of the offending node.
        index: usize,
        /// Position of the node before it \[m\].
        y_prev_m: f64,
        /// Its position \[m\].
        y_m: f64,
    },
    /// A stiffness is zero or negative: the stiffness matrix would be singular.
    #[error(
        "beam model: '{field}' at node {index} is {value}: it must be positive, or the stiffness matrix is singular"
    )]
    SingularStiffness {
        /// Which stiffness.
        field: &'static str,
        /// 0-based node index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A mass or inertia is negative.
    #[error("beam model: '{field}' at index {index} is {value}: it must not be negative")]
    NegativeMass {
        /// Which quantity.
        field: &'static str,
        /// 0-based node or point-mass index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A point mass lies outside the beam.
    #[error("beam model: point mass '{name}' at y = {y_m} m is outside the beam ({y_root_m} m to {y_tip_m} m)")]
    PointMassOutside {
        /// Its name.
        name: String,
        /// Its position \[m\].
        y_m: f64,
        /// Root node position \[m\].
        y_root_m: f64,
        /// Tip node position \[m\].
        y_tip_m: f64,
    },
    /// A parameter (element count, reference modulus, ...) is out of range.
    #[error("beam: parameter '{name}' = {value} is out of range: {expected}")]
    BadParameter {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is allowed.
        expected: &'static str,
    },
    /// The factorisation failed although the inputs passed their checks (ill-conditioning).
    #[error("beam: the {matrix} matrix is numerically singular or indefinite")]
    Numerical {
        /// Which matrix.
        matrix: &'static str,
    },
    /// Writing an export failed (CSV serialisation).
    #[error("beam export: {message}")]
    Export {
        /// What went wrong.
        message: String,
    },
    /// The iterative eigen-solution did not converge.
    #[error("beam: the lowest {modes} natural modes did not converge in {steps} subspace steps")]
    NotConverged {
        /// Modes asked for.
        modes: usize,
        /// Steps taken.
        steps: usize,
    },
    /// The model has no mass, so it has no finite natural frequency.
    #[error("beam: the model has no mass on its free degrees of freedom, so it has no finite natural frequency")]
    NoMass,
}
