//! Writing output files safely: to a temporary file in the destination folder, then renamed
//! over the destination, so a failure never leaves a half-written output; never over an input.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::Error;

/// Write `bytes` to `path` atomically (temporary file + rename), creating the parent folder.
/// Refuses to write over any of `inputs`.
pub fn write_atomic(path: &Path, bytes: &[u8], inputs: &[&Path]) -> Result<(), Error> {
    let display = path.display().to_string();
    let out_err = |message: String| Error::Output { path: display.clone(), message };
    for input in inputs {
        if same_file(path, input) {
            return Err(out_err(format!("refusing to overwrite the input file {}", input.display())));
        }
        if inside_input_folder(path, input) {
            return Err(out_err(format!(
                "refusing to write into the input folder {}: its files are the input's sheets",
                input.display()
            )));
        }
    }
    if path.is_dir() {
        return Err(out_err("is a folder; give a file name, e.g. out.xlsx".to_string()));
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent).map_err(|e| out_err(format!("cannot create folder {}: {e}", parent.display())))?;
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("output");
    let tmp = parent.join(format!(".{name}.{}.tmp", std::process::id()));
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(out_err(e.to_string()));
    }
    Ok(())
}

/// Whether two paths name the same existing file: canonical paths equal (symbolic links), or
/// on Unix the same device and inode (hard links).
fn same_file(a: &Path, b: &Path) -> bool {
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
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    match (parent.canonicalize(), input.canonicalize()) {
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
}
