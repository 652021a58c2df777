//! Parameter sweeps (`wingbox sweep`): the full factorial of varied `Aircraft` parameters, each
//! variant sized over the full load-case matrix with method `standard`, one row per variant.
//!
//! | file | concept |
//! |---|---|
//! | `spec.rs` | `--vary KEY[unit]=start:stop:step\|v1,v2,…`, the factorial and its order |
//! | `eval.rs` | one variant: the input with its values, loads, sizing, its row |
//! | `run.rs` | chunks sized in parallel and handed on in variant order; `--shard K/N` |
//! | `output.rs` | the definition line, CSV and workbook rows, the merge of shards |
//!
//! A variant's numbers are those `wingbox size` gives for a workbook whose `Aircraft` sheet
//! holds the variant's values, to the last bit, whatever the number of threads.
//!
//! ```
//! use wingbox::sweep::{Evaluator, SweepSpec, Vary};
//! let spec = SweepSpec::new(vec![Vary::parse("rib_pitch[mm]=400:800:200").unwrap()], false).unwrap();
//! assert_eq!(spec.total, 3);
//! assert_eq!(spec.varies[0].si_value(2), Some(0.8));
//! ```

pub(crate) mod eval;
pub mod output;
pub(crate) mod run;
pub mod spec;

pub use eval::{Evaluator, Outcome, Row};
pub use run::{run, run_range, RowSink, RunSummary, Shard};
pub use spec::{SweepSpec, Vary};

/// What can stop a sweep before or while it runs (a variant's own problems are rows).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SweepError {
    /// A `--vary` names no parameter that can vary.
    #[error("unknown parameter '{key}' in --vary ({hint}parameters that can vary: {valid})")]
    UnknownKey {
        /// As written.
        key: String,
        /// "did you mean 'x'? " or empty.
        hint: String,
        /// The valid keys.
        valid: String,
    },
    /// A `--vary` argument that does not parse or gives no usable values.
    #[error("--vary {arg}: {message}")]
    BadVary {
        /// The argument.
        arg: String,
        /// What is wrong.
        message: String,
    },
    /// The factorial is too large.
    #[error("{count} variants: more than {limit}{}", if *.sharded { "" } else { "; split the sweep with --shard K/N (e.g. --shard 0/10 … 9/10) or vary fewer values" })]
    TooManyVariants {
        /// The count.
        count: String,
        /// The limit.
        limit: u64,
        /// Whether the limit is that of a sharded sweep.
        sharded: bool,
    },
    /// A material that neither the `Materials` sheet nor the built-in library has.
    #[error("{0}")]
    UnknownMaterial(String),
    /// The input does not read (as `wingbox size` would report it).
    #[error("{0}")]
    Input(String),
    /// A usage problem.
    #[error("{0}")]
    Usage(String),
    /// Writing the output failed.
    #[error("{0}")]
    Output(String),
    /// The files given to `--merge` are not the complete shards of one sweep.
    #[error("--merge: {0}")]
    Merge(String),
}
