//! The `wingbox` binary: parse the command line, call the library, map errors to exit codes.

/// `print!` of this binary: through [`terminal::write`] (escaped, errors recorded, EPIPE
/// quiet) instead of std's, which panics when standard output fails. Defined before the
/// modules, so every `print!` in them is this one.
macro_rules! print {
    ($($arg:tt)*) => { $crate::terminal::write($crate::terminal::Stream::Out, format_args!($($arg)*)) };
}

/// `println!` of this binary (see `print!`).
macro_rules! println {
    () => { $crate::terminal::write($crate::terminal::Stream::Out, format_args!("\n")) };
    ($($arg:tt)*) => { $crate::terminal::write($crate::terminal::Stream::Out, format_args!("{}\n", format_args!($($arg)*))) };
}

/// `eprint!` of this binary (see `print!`).
#[allow(unused_macros)]
macro_rules! eprint {
    ($($arg:tt)*) => { $crate::terminal::write($crate::terminal::Stream::Err, format_args!($($arg)*)) };
}

/// `eprintln!` of this binary (see `print!`).
macro_rules! eprintln {
    ($($arg:tt)*) => { $crate::terminal::write($crate::terminal::Stream::Err, format_args!("{}\n", format_args!($($arg)*))) };
}

mod cli;
mod commands;
mod terminal;

use clap::Parser;

fn main() {
    install_signal_handler();
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        // --help and --version print to stdout and succeed; a usage error exits 1 (docs/design.md §7),
        // not clap's default 2, which wingbox reserves for a negative as-designed margin
        Err(e) => {
            let printed = e.print();
            let failed = printed.is_err_and(|io| io.kind() != std::io::ErrorKind::BrokenPipe);
            std::process::exit(if e.use_stderr() || failed { 1 } else { 0 });
        }
    };
    let code = match commands::run(cli) {
        Ok(code) => match terminal::failure() {
            Some(failure) => {
                eprintln!("error: {failure}");
                1
            }
            None => code,
        },
        Err(e) => {
            eprintln!("error: {e}");
            exit_code(&e)
        }
    };
    std::process::exit(code);
}

/// On SIGINT, SIGTERM or SIGHUP: remove every temporary file of the outputs not yet renamed
/// (`wingbox::report::files::remove_temporaries`, which waits for a group commit in progress),
/// say so, and exit with 128 + the signal number, as a shell reports a killed command.
fn install_signal_handler() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else { return };
    std::thread::spawn(move || {
        if let Some(signal) = signals.forever().next() {
            let removed = wingbox::report::files::remove_temporaries();
            let name = match signal {
                SIGINT => "SIGINT",
                SIGTERM => "SIGTERM",
                _ => "SIGHUP",
            };
            eprintln!("wingbox: interrupted by {name}: {removed} unfinished output file(s) removed");
            std::process::exit(128 + signal);
        }
    });
}

/// The process exit code of an error (docs/design.md §7): 1 for every error — bad input, usage,
/// an analysis that cannot run, an output that cannot be written. 2 is not an error: it is the
/// result of `--check-design` finding a negative as-designed margin.
fn exit_code(e: &wingbox::Error) -> i32 {
    use wingbox::Error as E;
    match e {
        E::Input(_) | E::InputMany(_) | E::Usage(_) | E::Io { .. } | E::Model(_) | E::Output { .. } => 1,
        E::Envelope(_) | E::TunedGust(_) | E::Structure { .. } | E::Legacy(_) => 1,
    }
}
