//! The command line (DESIGN §8): verbs and their options, as clap derive definitions.

use std::path::PathBuf;

use clap::{Parser, Subcommand, ValueEnum};

/// Wing-box structural sizing for preliminary aircraft design.
#[derive(Debug, Parser)]
#[command(name = "wingbox", version, about, long_about = None)]
pub struct Cli {
    /// The verb.
    #[command(subcommand)]
    pub command: Command,
}

/// Sizing method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// DESIGN §5: trimmed lift, inertia relief, ultimate loads, strength and stability.
    Standard,
    /// The Baruna-1 thesis spreadsheet, quirks included.
    BarunaThesis,
}

/// Which load cases size the wing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CasesArg {
    /// The V-n and gust matrix.
    Generated,
    /// The LoadCases sheet.
    Explicit,
    /// Both.
    Both,
}

/// The verbs.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Size the wing box of an aircraft workbook (or CSV folder) and write the results.
    Size {
        /// Aircraft workbook (.xlsx, .xlsm, .xls, .ods) or folder of CSV files.
        input: PathBuf,
        /// Output workbook (default outputs/<stem>-sized.xlsx).
        #[arg(short = 'o', long = "output")]
        output: Option<PathBuf>,
        /// Also write the results as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
        /// Method (default: the Aircraft sheet's `method`, else standard).
        #[arg(long, value_enum)]
        method: Option<MethodArg>,
        /// Turn a legacy-method quirk on or off: NAME=on|off (repeatable; see `wingbox quirks`).
        #[arg(long = "quirk", value_name = "NAME=on|off")]
        quirks: Vec<String>,
        /// Load cases (default: the Aircraft sheet's `cases`, else generated).
        #[arg(long, value_enum)]
        cases: Option<CasesArg>,
        /// Exit with status 2 when an as-designed thickness has a negative margin.
        #[arg(long)]
        check_design: bool,
        /// Do not print the summary.
        #[arg(short, long)]
        quiet: bool,
    },
    /// Read and check an input without sizing.
    Validate {
        /// Aircraft workbook or CSV folder.
        input: PathBuf,
    },
    /// Print the design speeds and load factors and write the V-n diagrams as SVG.
    Vn {
        /// Aircraft workbook or CSV folder.
        input: PathBuf,
        /// SVG file (default outputs/<stem>-vn.svg).
        #[arg(short = 'o', long = "output")]
        output: Option<PathBuf>,
    },
    /// Tune the 14 CFR 25.341(a) discrete gust: print Δn against the gust gradient H at VC and VD
    /// per mass case and altitude, and write Δn(H) and Δn(t) as SVG.
    Gust {
        /// Aircraft workbook or CSV folder.
        input: PathBuf,
        /// SVG file (default outputs/<stem>-gust.svg).
        #[arg(short = 'o', long = "output")]
        output: Option<PathBuf>,
    },
    /// Write a folder of CSV sheets (Aircraft.csv, Stations.csv, …) as one input workbook.
    Convert {
        /// Folder of CSV files named after the sheets.
        input: PathBuf,
        /// Workbook to write.
        output: PathBuf,
    },
    /// Write the input template workbook.
    Init {
        /// Where to write it (e.g. my-aircraft.xlsx).
        output: PathBuf,
    },
}
