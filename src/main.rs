//! The `wingbox` binary: parse the command line, call the library, map errors to exit codes.

use clap::Parser;

fn main() {
    // A closed pipe (`wingbox size … | head`) ends the process quietly, as for other Unix tools,
    // instead of a panic in `print!`.
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of SIGPIPE before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = wingbox::cli::Cli::parse();
    match wingbox::commands::run(cli) {
        Ok(code) => std::process::exit(code),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(e.exit_code());
        }
    }
}
