//! Temporary copies of the bundled Baruna-1 aircraft, for tests that write beside an input or
//! change one of its sheets.

use std::path::{Path, PathBuf};

use super::root;

/// Copy every file of `from` whose name ends in `.ext` into `to` (created).
pub fn copy_files(from: &Path, to: &Path, ext: &str) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == ext) {
            std::fs::copy(&p, to.join(p.file_name().unwrap())).unwrap();
        }
    }
}

/// The Baruna-1 CSV sheets copied to `dir/baruna`, with the airfoil they name in
/// `dir/airfoils` (the path the Aircraft sheet gives, relative to the folder's parent);
/// returns `dir/baruna`.
pub fn baruna_csv_in(dir: &Path) -> PathBuf {
    let folder = dir.join("baruna");
    copy_files(&root("aircraft/baruna"), &folder, "csv");
    copy_files(&root("aircraft/airfoils"), &dir.join("airfoils"), "dat");
    folder
}

/// [`baruna_csv_in`] with `rows` (CSV text, one row per line) appended to its Aircraft sheet.
pub fn baruna_csv_with(dir: &Path, rows: &str) -> PathBuf {
    let folder = baruna_csv_in(dir);
    let aircraft = folder.join("Aircraft.csv");
    let mut text = std::fs::read_to_string(&aircraft).unwrap();
    text.push_str(rows);
    std::fs::write(&aircraft, text).unwrap();
    folder
}

/// A fresh folder holding `baruna.xlsx`, the CSV folder `baruna/` and `airfoils/`.
pub fn baruna() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(root(super::BARUNA), dir.path().join("baruna.xlsx")).unwrap();
    baruna_csv_in(dir.path());
    dir
}

/// Every file under `dir` (recursively) with its bytes, keyed by its path relative to `dir`: for
/// "the folder is exactly as before" and "the generated files are the committed ones".
pub fn snapshot(dir: &Path) -> std::collections::BTreeMap<PathBuf, Vec<u8>> {
    let mut out = std::collections::BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let bytes = std::fs::read(&p).unwrap();
                out.insert(p.strip_prefix(dir).unwrap().to_path_buf(), bytes);
            }
        }
    }
    out
}
