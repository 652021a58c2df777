//! A fingerprint of an input's bytes (FNV-1a, 64 bit): the definition line of a sweep names the
//! input by it, so that `wingbox sweep --merge` and the Python sweep's workers can tell that
//! every part was sized from the same file.

use std::path::{Path, PathBuf};

use crate::error::Error;

/// FNV-1a offset basis.
pub const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// FNV-1a, 64 bit, of `bytes`, continuing from `hash` ([`FNV_OFFSET`] to start).
///
/// ```
/// use wingbox::input::fingerprint::{fnv1a64, FNV_OFFSET};
/// // the published FNV-1a 64 test vector for "a"
/// assert_eq!(fnv1a64(b"a", FNV_OFFSET), 0xaf63_dc4c_8601_ec8c);
/// ```
pub fn fnv1a64(bytes: &[u8], mut hash: u64) -> u64 {
    for &b in bytes {
        hash ^= b as u64;
        hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
    hash
}

/// FNV-1a of the input `path`: a workbook's bytes, or a folder's CSV file names and bytes in
/// name order (the fingerprint of `wingbox sweep`'s definition line).
pub fn input_fingerprint(path: &Path) -> Result<u64, Error> {
    let read = |p: &Path| std::fs::read(p).map_err(|source| Error::Io { path: p.display().to_string(), source });
    if path.is_dir() {
        let mut files: Vec<PathBuf> = std::fs::read_dir(path)
            .map_err(|source| Error::Io { path: path.display().to_string(), source })?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("csv")))
            .collect();
        files.sort();
        let mut h = FNV_OFFSET;
        for f in files {
            h = fnv1a64(f.file_name().and_then(|n| n.to_str()).unwrap_or("").as_bytes(), h);
            h = fnv1a64(&read(&f)?, h);
        }
        Ok(h)
    } else {
        Ok(fnv1a64(&read(path)?, FNV_OFFSET))
    }
}
