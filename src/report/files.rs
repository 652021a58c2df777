//! Writing output files safely: to a temporary file in the destination folder, then renamed
//! over the destination, so a failure never leaves a half-written output; never over an input.
//! Every temporary file alive is listed in one registry, so that an interrupted process (the
//! binary's SIGINT/SIGTERM handler) removes them all with [`remove_temporaries`]; the group
//! commit of a run's outputs (`output_plan.rs`) holds the same registry while it renames, so an
//! interruption lands before or after the renames, never between two of them.

use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

use crate::error::Error;

/// The temporary (and backup) files of this process that exist now. The one piece of global
/// state of the library: a signal handler has no other way to find them.
static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// The registry, also after a thread panicked while holding it.
pub(crate) fn live() -> MutexGuard<'static, Vec<PathBuf>> {
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Remove every temporary file this process has open and not yet renamed (and the backups of
/// a group commit in progress — it is waited for: the registry is held while it renames).
/// Returns how many were removed. For the binary's signal handler; also safe to call at any
/// time, as the outputs being written are then lost.
pub fn remove_temporaries() -> usize {
    let mut list = live();
    let mut removed = 0;
    for p in list.drain(..) {
        if std::fs::remove_file(&p).is_ok() {
            removed += 1;
        }
    }
    removed
}

/// Longest file name most file systems accept \[bytes\] (ext4, APFS, NTFS: 255).
pub const MAX_NAME_BYTES: usize = 255;

/// A name for a temporary file beside `dest`: `.<start of the name>.<pid>-<n>.tmp`, at most
/// 120 bytes of the name kept (cut on a character boundary), so that a legal destination name
/// of up to 255 bytes never makes an illegal temporary name.
pub(crate) fn temporary_beside(dest: &Path, kind: &str) -> PathBuf {
    use std::sync::atomic::{AtomicU64, Ordering};
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let name = dest.file_name().and_then(|n| n.to_str()).unwrap_or("output");
    let mut cut = name.len().min(120);
    while !name.is_char_boundary(cut) {
        cut -= 1;
    }
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    parent_folder(dest).join(format!(".{}.{}-{n}.{kind}", &name[..cut], std::process::id()))
}

/// An output file written through a temporary file in its destination folder and renamed over
/// the destination only by [`AtomicFile::commit`], so a failed or interrupted run never leaves
/// a truncated output; dropped without a commit, it removes its temporary file. Every output of
/// wingbox (workbook, JSON, CSV, SVG, beam files, sweep tables) is written through it.
#[derive(Debug)]
pub struct AtomicFile {
    tmp: PathBuf,
    dest: PathBuf,
    file: Option<BufWriter<std::fs::File>>,
}

impl AtomicFile {
    /// Open a temporary file for `path`, creating the parent folder. Refuses a destination that
    /// is one of `inputs` (also through a symbolic or hard link), that lies in an input folder
    /// of CSV sheets, or that is a folder.
    pub fn create(path: &Path, inputs: &[&Path]) -> Result<AtomicFile, Error> {
        let out_err = |message: String| Error::Output { path: path.display().to_string(), message };
        check_destination(path, inputs).map_err(out_err)?;
        AtomicFile::create_unchecked(path)
    }

    /// Open the temporary file of a destination already checked (by an output plan).
    pub(crate) fn create_unchecked(path: &Path) -> Result<AtomicFile, Error> {
        let out_err = |message: String| Error::Output { path: path.display().to_string(), message };
        let parent = parent_folder(path);
        std::fs::create_dir_all(&parent)
            .map_err(|e| out_err(format!("cannot create folder {}: {e}", parent.display())))?;
        let tmp = temporary_beside(path, "tmp");
        // registered before it exists: an interruption between the two leaves nothing behind
        let file = {
            let mut list = live();
            list.push(tmp.clone());
            match std::fs::File::create(&tmp) {
                Ok(f) => f,
                Err(e) => {
                    list.retain(|p| p != &tmp);
                    return Err(out_err(e.to_string()));
                }
            }
        };
        Ok(AtomicFile { tmp, dest: path.to_path_buf(), file: Some(BufWriter::with_capacity(1 << 16, file)) })
    }

    /// The destination.
    pub fn path(&self) -> &Path {
        &self.dest
    }

    /// The temporary file.
    pub(crate) fn temporary(&self) -> &Path {
        &self.tmp
    }

    /// Flush and sync the temporary file (before a rename); the file stays registered.
    pub(crate) fn finish_writing(&mut self) -> Result<(), Error> {
        let out_err = |message: String| Error::Output { path: self.dest.display().to_string(), message };
        let Some(file) = self.file.take() else { return Err(out_err("already committed".into())) };
        file.into_inner().map_err(|e| e.into_error()).and_then(|f| f.sync_all()).map_err(|e| out_err(e.to_string()))
    }

    /// Forget the temporary file (it was renamed by a group commit).
    pub(crate) fn renamed(mut self) {
        self.file = None;
        self.tmp = PathBuf::new();
    }

    /// Flush, sync and rename the temporary file over the destination.
    pub fn commit(mut self) -> Result<(), Error> {
        self.finish_writing()?;
        let result = {
            let mut list = live();
            let r = std::fs::rename(&self.tmp, &self.dest);
            if r.is_err() {
                let _ = std::fs::remove_file(&self.tmp);
            }
            list.retain(|p| p != &self.tmp);
            r
        };
        let dest = self.dest.display().to_string();
        self.renamed();
        result.map_err(|e| Error::Output { path: dest, message: e.to_string() })
    }

    fn writer(&mut self) -> std::io::Result<&mut BufWriter<std::fs::File>> {
        self.file.as_mut().ok_or_else(|| std::io::Error::other("the output was already committed"))
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.writer()?.write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.writer()?.flush()
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.tmp.as_os_str().is_empty() {
            return;
        }
        self.file = None;
        let mut list = live();
        let _ = std::fs::remove_file(&self.tmp);
        list.retain(|p| p != &self.tmp);
    }
}

/// Write `bytes` to `path` atomically ([`AtomicFile`]), creating the parent folder. Refuses to
/// write over any of `inputs`.
pub fn write_atomic(path: &Path, bytes: &[u8], inputs: &[&Path]) -> Result<(), Error> {
    let mut f = AtomicFile::create(path, inputs)?;
    f.write_all(bytes).map_err(|e| Error::Output { path: path.display().to_string(), message: e.to_string() })?;
    f.commit()
}

/// Why `path` may not be written, given the run's `inputs`.
pub(crate) fn check_destination(path: &Path, inputs: &[&Path]) -> Result<(), String> {
    for input in inputs {
        if same_file(path, input) {
            return Err(format!("refusing to overwrite the input file {}", input.display()));
        }
        if inside_input_folder(path, input) {
            return Err(format!(
                "refusing to write into the input folder {}: its files are the input's sheets",
                input.display()
            ));
        }
    }
    if path.is_dir() {
        return Err("is a folder; give a file name, e.g. out.xlsx".to_string());
    }
    if path.file_name().is_some_and(|n| n.len() > MAX_NAME_BYTES) {
        return Err(format!(
            "the file name is {} bytes; file systems take names of up to {MAX_NAME_BYTES} bytes",
            path.file_name().map_or(0, |n| n.len())
        ));
    }
    Ok(())
}

/// The folder `path` lies in (`.` for a bare file name).
pub(crate) fn parent_folder(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Whether two paths name the same existing file: canonical paths equal (symbolic links), or
/// on Unix the same device and inode (hard links).
pub(crate) fn same_file(a: &Path, b: &Path) -> bool {
    if let (Ok(x), Ok(y)) = (a.canonicalize(), b.canonicalize()) {
        if x == y {
            return true;
        }
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let (Ok(x), Ok(y)) = (std::fs::metadata(a), std::fs::metadata(b)) {
            return x.dev() == y.dev() && x.ino() == y.ino();
        }
    }
    false
}

/// Whether `path` lies in `input` when the input is a folder of CSV sheets (an output there
/// would overwrite a sheet, or become one at the next read).
fn inside_input_folder(path: &Path, input: &Path) -> bool {
    if !input.is_dir() {
        return false;
    }
    match (parent_folder(path).canonicalize(), input.canonicalize()) {
        (Ok(p), Ok(i)) => p == i,
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_atomically_and_refuses_inputs() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("in.xlsx");
        std::fs::write(&input, b"input").unwrap();
        let e = write_atomic(&input, b"x", &[&input]).unwrap_err();
        assert!(e.to_string().contains("refusing to overwrite the input file"));
        assert_eq!(std::fs::read(&input).unwrap(), b"input");
        let out = dir.path().join("sub").join("out.json");
        write_atomic(&out, b"{}", &[&input]).unwrap();
        assert_eq!(std::fs::read(&out).unwrap(), b"{}");
        // no temporary file left behind
        let left: Vec<_> = std::fs::read_dir(dir.path().join("sub")).unwrap().collect();
        assert_eq!(left.len(), 1);
    }

    /// A legal 250-byte name (with a multi-byte character at the cut) gets a temporary name of
    /// at most 255 bytes, and is written.
    #[test]
    fn long_names_get_short_temporaries() {
        let dir = tempfile::tempdir().unwrap();
        let name = format!("{}é{}.json", "a".repeat(119), "b".repeat(124));
        assert_eq!(name.len(), 250);
        let dest = dir.path().join(&name);
        let tmp = temporary_beside(&dest, "tmp");
        assert!(tmp.file_name().unwrap().len() <= MAX_NAME_BYTES, "{}", tmp.display());
        write_atomic(&dest, b"{}", &[]).unwrap();
        assert_eq!(std::fs::read(&dest).unwrap(), b"{}");
        let too_long = dir.path().join(format!("{}.json", "c".repeat(300)));
        let e = write_atomic(&too_long, b"{}", &[]).unwrap_err().to_string();
        assert!(e.contains("the file name is 305 bytes; file systems take names of up to 255 bytes"), "{e}");
    }

    /// Temporaries are registered while they exist and unregistered when removed (the signal
    /// handler's [`remove_temporaries`] is tested on the binary, `tests/outputs`, as it removes
    /// the temporaries of every thread).
    #[test]
    fn temporaries_are_registered_while_they_exist() {
        let dir = tempfile::tempdir().unwrap();
        let mut f = AtomicFile::create(&dir.path().join("a.csv"), &[]).unwrap();
        f.write_all(b"partial").unwrap();
        let tmp = f.temporary().to_path_buf();
        assert!(tmp.exists() && live().contains(&tmp));
        drop(f);
        assert!(!tmp.exists() && !live().contains(&tmp));
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }
}
