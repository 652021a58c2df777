//! One module per verb: read the input, run the stages, write the outputs, return the exit code.

pub mod init;
pub mod size;
pub mod validate;

use crate::cli::{Cli, Command};
use crate::error::Result;

/// Run a parsed command line; returns the process exit code for a successful run
/// (0, or 2 when `--check-design` finds a negative margin).
pub fn run(cli: Cli) -> Result<i32> {
    match cli.command {
        Command::Size { input, output, json, method, quirks, cases, check_design, quiet } => size::run(size::SizeOptions {
            input,
            output,
            json,
            method,
            quirks,
            cases,
            check_design,
            quiet,
        }),
        Command::Validate { input } => validate::run(&input),
        Command::Init { output } => init::run(&output),
    }
}
