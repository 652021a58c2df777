//! The `wingbox` binary: parse the command line, call the library, map errors to exit codes.

use clap::Parser;

fn main() {
    let cli = wingbox::cli::Cli::parse();
    match wingbox::commands::run(cli) {
        Ok(code) => std::process::exit(code),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(e.exit_code());
        }
    }
}
