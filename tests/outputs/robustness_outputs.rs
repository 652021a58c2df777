//! Safe outputs (docs/design.md §7): an output that cannot be written is a clear error with exit 1 and
//! leaves no temporary file; an output never replaces an input (same path, symbolic or hard
//! link, or a file inside an input folder); and no command changes a byte of its input.

use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};
use std::path::Path;

// `workspace()`: a copy of the Baruna-1 workbook, CSV folder and airfoil in a fresh folder.
use crate::common::cli::run_in as wingbox;
use crate::common::workspace::baruna as workspace;

/// Hash of every file under `path` (name and bytes), in name order.
fn tree_hash(path: &Path) -> u64 {
    let mut h = DefaultHasher::new();
    let mut files = vec![];
    if path.is_dir() {
        for e in std::fs::read_dir(path).unwrap() {
            files.push(e.unwrap().path());
        }
        files.sort();
    } else {
        files.push(path.to_path_buf());
    }
    for f in files {
        f.file_name().hash(&mut h);
        std::fs::read(&f).unwrap().hash(&mut h);
    }
    h.finish()
}

fn temp_files(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .map(|r| {
            r.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n.ends_with(".tmp"))
                .collect()
        })
        .unwrap_or_default()
}

#[test]
fn output_to_a_folder_is_an_error_without_temp_files() {
    let ws = workspace();
    std::fs::create_dir(ws.path().join("out.xlsx")).unwrap();
    std::fs::create_dir(ws.path().join("out.json")).unwrap();
    let (code, text) = wingbox(&["size", "baruna.xlsx", "-o", "out.xlsx", "--quiet"], ws.path());
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("error: out.xlsx: cannot write output: is a folder; give a file name"), "{text}");
    assert!(temp_files(ws.path()).is_empty() && temp_files(&ws.path().join("out.xlsx")).is_empty());
    let (code, text) = wingbox(&["size", "baruna.xlsx", "-o", "ok.xlsx", "--json", "out.json", "--quiet"], ws.path());
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("out.json: cannot write output: is a folder"), "{text}");
    assert!(temp_files(ws.path()).is_empty());
    assert!(!ws.path().join("ok.xlsx").exists(), "refused before anything is written");
}

#[test]
fn output_under_a_file_or_an_unwritable_place_is_an_error() {
    let ws = workspace();
    std::fs::write(ws.path().join("plain.txt"), b"x").unwrap();
    let (code, text) = wingbox(&["size", "baruna.xlsx", "-o", "plain.txt/out.xlsx", "--quiet"], ws.path());
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("plain.txt/out.xlsx: cannot write output: cannot create folder plain.txt"), "{text}");
    // /proc refuses new files even to root
    let (code, text) = wingbox(&["size", "baruna.xlsx", "-o", "/proc/wingbox-test/out.xlsx", "--quiet"], ws.path());
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("/proc/wingbox-test/out.xlsx: cannot write output"), "{text}");
    let (code, text) = wingbox(&["vn", "baruna.xlsx", "-o", "/proc/wingbox-vn.svg"], ws.path());
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("/proc/wingbox-vn.svg: cannot write output"), "{text}");
}

/// Makes files and folders immutable (`chattr +i`, which binds root too) and mutable again
/// when dropped, so the temporary folder can be removed whatever the test does.
#[cfg(target_os = "linux")]
struct Immutable(Vec<std::path::PathBuf>);

#[cfg(target_os = "linux")]
impl Immutable {
    fn set(paths: &[std::path::PathBuf]) -> Immutable {
        let guard = Immutable(paths.to_vec());
        let out = std::process::Command::new("chattr").arg("+i").args(paths).output().expect("chattr runs");
        assert!(out.status.success(), "chattr +i: {}", String::from_utf8_lossy(&out.stderr));
        guard
    }
}

#[cfg(target_os = "linux")]
impl Drop for Immutable {
    fn drop(&mut self) {
        let _ = std::process::Command::new("chattr").arg("-i").args(&self.0).status();
    }
}

/// A folder that refuses new files: an error naming the output, exit 1, no temporary file.
/// Without privileges the folder is read-only (mode 555). Root ignores the mode (CI runs as
/// root), so there the folder is immutable instead (`chattr +i`, Operation not permitted), and an
/// immutable existing output is written too: its temporary file is created and written, the
/// rename over the output fails, and the temporary file must be removed.
#[cfg(target_os = "linux")]
#[test]
fn read_only_folder_is_an_error_without_temp_files() {
    use std::os::unix::fs::PermissionsExt;
    let ws = workspace();
    let ro = ws.path().join("ro");
    std::fs::create_dir(&ro).unwrap();
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o555)).unwrap();
    let probe = ro.join("probe");
    let privileged = std::fs::write(&probe, b"").is_ok();
    if privileged {
        std::fs::remove_file(&probe).unwrap();
    }
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o755)).unwrap();
    if privileged {
        immutable_folder_and_output_are_errors_without_temp_files(ws.path(), &ro);
    } else {
        read_only_mode_folder_is_an_error_without_temp_files(ws.path(), &ro);
    }
}

/// Without privileges: the folder in mode 555.
#[cfg(target_os = "linux")]
fn read_only_mode_folder_is_an_error_without_temp_files(ws: &Path, ro: &Path) {
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(ro, std::fs::Permissions::from_mode(0o555)).unwrap();
    let (code, text) = wingbox(&["size", "baruna.xlsx", "-o", "ro/out.xlsx", "--quiet"], ws);
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("ro/out.xlsx: cannot write output: Permission denied"), "{text}");
    assert!(temp_files(ro).is_empty());
    std::fs::set_permissions(ro, std::fs::Permissions::from_mode(0o755)).unwrap();
}

/// As root: the folder immutable, and immutable outputs that the rename cannot replace
/// (`--force`, since they are not wingbox outputs): the error names the output, nothing of the
/// run is left (no temporary file, and the workbook of `-o ok.xlsx` is not kept when the JSON
/// cannot be written).
#[cfg(target_os = "linux")]
fn immutable_folder_and_output_are_errors_without_temp_files(ws: &Path, ro: &Path) {
    let kept: Vec<std::path::PathBuf> = ["kept.xlsx", "kept.json", "kept.svg"].iter().map(|n| ws.join(n)).collect();
    for k in &kept {
        std::fs::write(k, b"old").unwrap();
    }
    let mut frozen = kept.clone();
    frozen.push(ro.to_path_buf());
    let _immutable = Immutable::set(&frozen);
    let (code, text) = wingbox(&["size", "baruna.xlsx", "-o", "ro/out.xlsx", "--quiet"], ws);
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("error: ro/out.xlsx: cannot write output: Operation not permitted"), "{text}");
    assert_eq!(std::fs::read_dir(ro).unwrap().count(), 0, "nothing was written into ro/");
    for (args, name) in [
        (vec!["size", "baruna.xlsx", "-o", "kept.xlsx", "--quiet", "--force"], "kept.xlsx"),
        (vec!["size", "baruna.xlsx", "-o", "ok.xlsx", "--json", "kept.json", "--quiet", "--force"], "kept.json"),
        (vec!["vn", "baruna.xlsx", "-o", "kept.svg", "--force"], "kept.svg"),
    ] {
        let (code, text) = wingbox(&args, ws);
        assert_eq!(code, 1, "{args:?}: {text}");
        assert!(
            text.contains(&format!("error: {name}: cannot write output: Operation not permitted")),
            "{args:?}: {text}"
        );
        assert!(temp_files(ws).is_empty(), "{args:?} left {:?}", temp_files(ws));
        assert!(!ws.join("ok.xlsx").exists(), "{args:?}: all or nothing");
        for k in &kept {
            assert_eq!(std::fs::read(k).unwrap(), b"old", "{args:?}");
        }
    }
}

#[test]
fn outputs_never_replace_an_input() {
    let ws = workspace();
    let before = tree_hash(&ws.path().join("baruna.xlsx"));
    for args in [
        vec!["size", "baruna.xlsx", "-o", "baruna.xlsx", "--quiet"],
        vec!["size", "baruna.xlsx", "-o", "./baruna.xlsx", "--quiet", "--force"],
        vec!["size", "baruna.xlsx", "-o", "ok.xlsx", "--json", "baruna.xlsx", "--quiet"],
        vec!["vn", "baruna.xlsx", "-o", "baruna.xlsx", "--force"],
    ] {
        let (code, text) = wingbox(&args, ws.path());
        assert_eq!(code, 1, "{args:?}: {text}");
        assert!(text.contains("refusing to overwrite the input file baruna.xlsx"), "{args:?}: {text}");
    }
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink("baruna.xlsx", ws.path().join("link.xlsx")).unwrap();
        std::fs::hard_link(ws.path().join("baruna.xlsx"), ws.path().join("hard.xlsx")).unwrap();
        for out in ["link.xlsx", "hard.xlsx"] {
            let (code, text) = wingbox(&["size", "baruna.xlsx", "-o", out, "--quiet"], ws.path());
            assert_eq!(code, 1, "{out}: {text}");
            assert!(text.contains("refusing to overwrite the input file"), "{out}: {text}");
        }
    }
    assert_eq!(tree_hash(&ws.path().join("baruna.xlsx")), before);
    // a CSV folder: no output inside it, neither over a sheet nor as a new file
    let folder_before = tree_hash(&ws.path().join("baruna"));
    for out in ["baruna/Stations.csv", "baruna/new.xlsx"] {
        let (code, text) = wingbox(&["size", "baruna", "-o", out, "--quiet"], ws.path());
        assert_eq!(code, 1, "{out}: {text}");
        assert!(text.contains("refusing to write into the input folder baruna"), "{out}: {text}");
    }
    let (code, text) = wingbox(&["convert", "baruna", "baruna/Aircraft.csv"], ws.path());
    assert_eq!(code, 1, "{text}");
    assert_eq!(tree_hash(&ws.path().join("baruna")), folder_before);
    assert!(temp_files(ws.path()).is_empty() && temp_files(&ws.path().join("baruna")).is_empty());
}

#[test]
fn no_command_changes_its_input() {
    let ws = workspace();
    let p = ws.path();
    let inputs = [p.join("baruna.xlsx"), p.join("baruna")];
    let before: Vec<u64> = inputs.iter().map(|i| tree_hash(i)).collect();
    // (command, exit code): 2 only for --check-design, since the as-designed thicknesses of the
    // Baruna-1 sheets have negative margins (skin and web buckling at the root, about -0.99)
    let runs: Vec<(Vec<&str>, i32)> = vec![
        (vec!["validate", "baruna.xlsx"], 0),
        (vec!["validate", "baruna"], 0),
        (vec!["size", "baruna.xlsx", "-o", "a.xlsx", "--json", "a.json", "--quiet"], 0),
        (vec!["size", "baruna", "-o", "b.xlsx", "--json", "b.json"], 0),
        (vec!["size", "baruna.xlsx", "-o", "c.xlsx", "--check-design", "--quiet"], 2),
        (vec!["vn", "baruna.xlsx", "-o", "vn.svg"], 0),
        (vec!["vn", "baruna", "-o", "vn2.svg"], 0),
        (vec!["convert", "baruna", "converted.xlsx"], 0),
        (vec!["size", "converted.xlsx", "-o", "d.xlsx", "--quiet"], 0),
    ];
    for (args, expected) in &runs {
        let (code, text) = wingbox(args, p);
        assert_eq!(code, *expected, "{args:?}: exit {code}\n{text}");
        let now: Vec<u64> = inputs.iter().map(|i| tree_hash(i)).collect();
        assert_eq!(now, before, "{args:?} changed its input");
    }
    assert!(temp_files(p).is_empty());
}

#[test]
fn usage_errors_exit_1_and_help_exits_0() {
    let dir = tempfile::tempdir().unwrap();
    let (code, text) = wingbox(&["frobnicate"], dir.path());
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("unrecognized subcommand 'frobnicate'"), "{text}");
    let (code, text) = wingbox(&["size"], dir.path());
    assert_eq!(code, 1, "{text}");
    assert!(text.contains("required"), "{text}");
    let (code, _) = wingbox(&["--help"], dir.path());
    assert_eq!(code, 0);
    let (code, _) = wingbox(&["--version"], dir.path());
    assert_eq!(code, 0);
    let (code, text) = wingbox(&["size", "x.xlsx", "--method", "nonsense"], dir.path());
    assert_eq!(code, 1, "{text}");
}
