//! Shared helpers of the `import_*` integration tests: read the public sample files copied to
//! `tests/data/samples` (sources in its `SOURCES.md`) and damage them line by line.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// Path of sample `name`.
pub fn path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/samples").join(name)
}

/// The bytes of sample `name`.
pub fn sample(name: &str) -> Vec<u8> {
    std::fs::read(path(name)).unwrap()
}

/// Sample `name` as UTF-8 text.
pub fn text(name: &str) -> String {
    String::from_utf8(sample(name)).unwrap()
}

/// Sample `name` decoded as ISO-8859-1 (every byte one char).
pub fn latin1(name: &str) -> String {
    sample(name).iter().map(|&b| char::from(b)).collect()
}

/// `t` with its 1-based line `n` replaced by `f(line)`.
pub fn edit_line(t: &str, n: usize, f: impl Fn(&str) -> String) -> String {
    t.split('\n').enumerate().map(|(i, l)| if i + 1 == n { f(l) } else { l.to_string() }).collect::<Vec<_>>().join("\n")
}

/// The first `n` lines of `t`.
pub fn first_lines(t: &str, n: usize) -> String {
    t.split('\n').take(n).collect::<Vec<_>>().join("\n")
}

/// |a − b| ≤ tol.
pub fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}
