//! The binary's standard output and error. Every `print!`, `println!`, `eprint!` and
//! `eprintln!` of the binary is the macro of `main.rs` of that name, which writes through
//! [`write`]: control characters are escaped (a name from an input cannot move the cursor,
//! clear or retitle the screen), a reader that has gone (EPIPE: `wingbox … | head`) ends the
//! printing quietly, and any other failure (a full disk, an I/O error) is recorded so that the
//! process exits 1 with a message (docs/design.md §7) instead of panicking.

use std::borrow::Cow;
use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

/// Which stream.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stream {
    /// Standard output.
    Out,
    /// Standard error.
    Err,
}

static OUT_CLOSED: AtomicBool = AtomicBool::new(false);
static ERR_CLOSED: AtomicBool = AtomicBool::new(false);
/// The first failure to write: the stream's name and the error.
static FAILURE: Mutex<Option<(&'static str, String)>> = Mutex::new(None);

/// Write `args` to `stream`, escaped ([`escape_controls`]) and flushed.
pub fn write(stream: Stream, args: std::fmt::Arguments<'_>) {
    let closed = match stream {
        Stream::Out => &OUT_CLOSED,
        Stream::Err => &ERR_CLOSED,
    };
    if closed.load(Ordering::Relaxed) {
        return;
    }
    let text = args.to_string();
    let text = escape_controls(&text);
    let result = match stream {
        Stream::Out => {
            let mut o = std::io::stdout().lock();
            o.write_all(text.as_bytes()).and_then(|()| o.flush())
        }
        Stream::Err => {
            let mut e = std::io::stderr().lock();
            e.write_all(text.as_bytes()).and_then(|()| e.flush())
        }
    };
    if let Err(e) = result {
        closed.store(true, Ordering::Relaxed);
        if e.kind() != std::io::ErrorKind::BrokenPipe {
            let name = if stream == Stream::Out { "standard output" } else { "standard error" };
            let mut f = FAILURE.lock().unwrap_or_else(|p| p.into_inner());
            f.get_or_insert_with(|| (name, e.to_string()));
        }
    }
}

/// The first failure to write standard output or error (not EPIPE), if any, as an output
/// error naming the stream.
pub fn failure() -> Option<wingbox::Error> {
    let f = FAILURE.lock().unwrap_or_else(|p| p.into_inner()).clone();
    f.map(|(path, message)| wingbox::Error::Output { path: path.into(), message })
}

/// Whether a character may reach a terminal as it is: not a C0 or C1 control character or DEL
/// (escape sequences start with ESC 0x1B or CSI 0x9B), except newline and tab, and not a
/// bidirectional override or isolate (which reorder what is shown, CVE-2021-42574).
fn is_safe(c: char) -> bool {
    if c == '\n' || c == '\t' {
        return true;
    }
    !(c.is_control()
        || matches!(c, '\u{200E}' | '\u{200F}' | '\u{061C}' | '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}'))
}

/// `text` with every unsafe character ([`is_safe`]) written as its Rust escape (`\u{1b}`).
pub fn escape_controls(text: &str) -> Cow<'_, str> {
    if text.chars().all(is_safe) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 16);
    for c in text.chars() {
        if is_safe(c) {
            out.push(c);
        } else {
            out.extend(c.escape_unicode());
        }
    }
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::escape_controls;

    #[test]
    fn control_characters_are_escaped() {
        assert_eq!(escape_controls("MTOW\n\tok"), "MTOW\n\tok");
        assert_eq!(escape_controls("a\u{1b}]0;owned\u{7}b"), "a\\u{1b}]0;owned\\u{7}b");
        assert_eq!(escape_controls("\u{9b}2J\r\u{7f}"), "\\u{9b}2J\\u{d}\\u{7f}");
        assert_eq!(escape_controls("abc\u{202e}fed"), "abc\\u{202e}fed");
        assert_eq!(escape_controls("Ø é 温"), "Ø é 温");
    }
}
