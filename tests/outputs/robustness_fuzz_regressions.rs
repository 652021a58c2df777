//! Every crash the fuzzers found (`fuzz/`, see `fuzz/README.md`), replayed through the same
//! code the fuzz target runs: `tests/fuzz_regressions/<target>/<file>`. Each must now pass the
//! target's property (no panic; for `pipeline`, no non-finite result from an accepted model).
//! The seeds of every target (`fuzz/seeds/<target>/`) are replayed the same way.
//!
//! Every folder replayed must exist and hold the number of files listed here, so a folder that
//! is renamed, emptied or added without a target cannot pass by replaying nothing.

use std::path::Path;

use crate::common::root;

// The fuzz targets' bodies, as the fuzz crate compiles them. Two clippy findings in them are
// for the fuzz/ sources to fix (this crate does not edit them): `model` is 132 lines, and
// `readers::avl` maps before `count()`.
#[path = "../../fuzz/fuzz_targets/readers.rs"]
#[allow(clippy::suspicious_map)]
mod readers;

#[path = "../../fuzz/fuzz_targets/pipeline_model.rs"]
#[allow(clippy::too_many_lines)]
mod pipeline_model;

/// A fuzz target's name and the function its `fuzz_target!` calls.
type Target = (&'static str, fn(&[u8]));

/// Each fuzz target (`fuzz/fuzz_targets/<name>.rs`) and the function its `fuzz_target!` calls.
const TARGETS: [Target; 12] = [
    ("workbook", readers::workbook),
    ("csv_sheet", readers::csv_sheet),
    ("vspaero_lod", readers::vspaero_lod),
    ("xflr5", readers::xflr5),
    ("avl", readers::avl),
    ("airfoil", readers::airfoil),
    ("degengeom", readers::degengeom),
    ("vsp3", readers::vsp3),
    ("massprops", readers::massprops),
    ("onshape_bom", readers::onshape_bom),
    ("onshape_json", readers::onshape_json),
    ("pipeline", pipeline_model::check),
];

/// The crashes kept in `tests/fuzz_regressions/`, per target: the five pipeline crashes of
/// `fuzz/README.md`. The reader targets found none, so they have no folder. A new crash
/// folder or file is counted here too.
const CRASHES: [(&str, usize); 1] = [("pipeline", 5)];

/// The seeds in `fuzz/seeds/`, per target (the samples, the Baruna-1 sheets and the bad-input
/// corpus, see `fuzz/README.md`).
const SEEDS: [(&str, usize); 12] = [
    ("workbook", 53),
    ("csv_sheet", 23),
    ("vspaero_lod", 10),
    ("xflr5", 4),
    ("avl", 3),
    ("airfoil", 7),
    ("degengeom", 4),
    ("vsp3", 8),
    ("massprops", 7),
    ("onshape_bom", 6),
    ("onshape_json", 3),
    ("pipeline", 2),
];

fn target(name: &str) -> fn(&[u8]) {
    TARGETS.iter().find(|(t, _)| *t == name).unwrap_or_else(|| panic!("no fuzz target named '{name}'")).1
}

/// The names of the entries of `dir`, sorted; the folder must exist.
fn names(dir: &Path) -> Vec<String> {
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    let mut v: Vec<String> = entries.map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

/// Replay every file of `dir` through target `name`; returns how many.
fn replay(dir: &Path, name: &str) -> usize {
    let run = target(name);
    let files = names(dir);
    for f in &files {
        let p = dir.join(f);
        eprintln!("replaying {}", p.display());
        run(&std::fs::read(&p).unwrap());
    }
    files.len()
}

/// The folders of `base` are exactly the targets of `expected`, each replayed with its count.
fn replay_all(base: &Path, expected: &[(&str, usize)]) {
    let mut want: Vec<&str> = expected.iter().map(|(t, _)| *t).collect();
    want.sort();
    assert_eq!(names(base), want, "{}: the folders and the table here differ", base.display());
    for (name, count) in expected {
        assert_eq!(replay(&base.join(name), name), *count, "{}/{name}", base.display());
    }
}

#[test]
fn pipeline_crashes_stay_fixed() {
    let n = replay(&root("tests/fuzz_regressions/pipeline"), "pipeline");
    assert_eq!(n, 5, "the five pipeline crashes of fuzz/README.md");
}

/// Every crash folder is a target's and is replayed through it (today only `pipeline`).
#[test]
fn every_kept_crash_is_replayed_through_its_target() {
    replay_all(&root("tests/fuzz_regressions"), &CRASHES);
}

/// The seeds of every target run cleanly too (they are the samples and the bad-input corpus).
#[test]
fn fuzz_seeds_run_cleanly() {
    assert_eq!(SEEDS.len(), TARGETS.len());
    replay_all(&root("fuzz/seeds"), &SEEDS);
}
