//! The output plan of a run: every file a run will write, resolved and checked against every
//! file it reads and against each other before anything is written, then written to
//! temporaries and renamed together at the end, so that a run leaves either all its outputs or
//! none (docs/design.md §7, "Outputs").
//!
//! The rules, checked by [`OutputPlan::add`] for each output:
//!
//! 1. it is not an input: not the main input, not a file a cell names (airfoil, aero file), not
//!    in the folder of a CSV input (whose files are read as sheets), also through a symbolic or
//!    hard link; not a folder, and its name is at most 255 bytes;
//! 2. the name ends in the extension of what is written (`.xlsx` for a workbook, `.json`,
//!    `.csv`, `.svg`, `.bdf`);
//! 3. no two outputs of the run are the same file (paths compared after resolving `.`, `..` and
//!    symbolic links, ignoring case, since on a case-insensitive file system two such names are
//!    one file);
//! 4. an existing file is replaced only when it is an output of wingbox (its mark: a workbook
//!    whose author is `wingbox`, a JSON document opening with `schema_version`, a sweep CSV
//!    opening with `# wingbox sweep`, a beam CSV with the beam header, an SVG or bulk-data file
//!    with the wingbox comment), otherwise only with `--force`.
//!
//! Names that come from the input (mass cases in the beam file names) go through [`slug`] and
//! [`unique_slugs`], so that they never hold a path separator, `..`, a control character or a
//! reserved device name, and two of them never give one file name.

use std::collections::HashSet;
use std::io::Read;
use std::path::{Component, Path, PathBuf};

use crate::error::Error;
use crate::report::files::{self, AtomicFile};

/// What an output holds, which fixes its extension and its wingbox mark.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// An xlsx workbook.
    Workbook,
    /// A JSON document.
    Json,
    /// A CSV table (sweep rows, beam exports, imported stations).
    Csv,
    /// An SVG drawing.
    Svg,
    /// NASTRAN bulk data.
    Bdf,
}

impl Format {
    /// The extension (lower case, without the dot).
    pub fn extension(self) -> &'static str {
        match self {
            Format::Workbook => "xlsx",
            Format::Json => "json",
            Format::Csv => "csv",
            Format::Svg => "svg",
            Format::Bdf => "bdf",
        }
    }

    fn what(self) -> &'static str {
        match self {
            Format::Workbook => "a workbook",
            Format::Json => "JSON",
            Format::Csv => "CSV",
            Format::Svg => "an SVG drawing",
            Format::Bdf => "NASTRAN bulk data",
        }
    }
}

/// The first line of every SVG wingbox draws (after the `<svg>` tag): its mark.
pub const SVG_MARK: &str = "<!-- drawn by wingbox -->";

/// Put [`SVG_MARK`] on the line after the opening `<svg …>` tag of a drawing.
pub fn mark_svg(svg: &mut String) {
    if let Some(end) = svg.find("<svg").and_then(|start| svg[start..].find('>').map(|e| start + e + 1)) {
        svg.insert_str(end, &format!("\n{SVG_MARK}"));
    }
}

/// How a CSV written by wingbox opens: the sweep's definition line, the beam tables' headers.
pub const CSV_MARKS: &[&str] = &["# wingbox sweep", "node,y [m],x_ref [m],", "name,y [m],x_offset [m],mass [kg],"];

/// How the NASTRAN bulk data of the beam export opens.
pub const BDF_MARK: &str = "$ wingbox";

/// The files and folders a run reads.
#[derive(Debug, Clone, Default)]
pub struct RunInputs {
    paths: Vec<PathBuf>,
}

impl RunInputs {
    /// No inputs (`wingbox init`).
    pub fn none() -> RunInputs {
        RunInputs::default()
    }

    /// The main input (a workbook, or a folder of CSV sheets) and the files it names.
    pub fn of(input: &Path, named: &[PathBuf]) -> RunInputs {
        let mut paths = vec![input.to_path_buf()];
        paths.extend(named.iter().cloned());
        RunInputs { paths }
    }

    /// One more file read (a shard of `sweep --merge`).
    pub fn with(mut self, path: &Path) -> RunInputs {
        self.paths.push(path.to_path_buf());
        self
    }
}

/// One output of the plan.
#[derive(Debug, Clone)]
struct Planned {
    path: PathBuf,
    /// `path` resolved (absolute, `.` and `..` removed, existing folders through their links).
    resolved: PathBuf,
    option: String,
}

/// The handle of a planned output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutputId(usize);

/// Every output of one run, checked (see the module documentation).
#[derive(Debug, Clone)]
pub struct OutputPlan {
    inputs: RunInputs,
    force: bool,
    outputs: Vec<Planned>,
}

impl OutputPlan {
    /// A plan for a run reading `inputs`; with `force`, existing files that are not wingbox
    /// outputs may be replaced (never inputs).
    pub fn new(inputs: RunInputs, force: bool) -> OutputPlan {
        OutputPlan { inputs, force, outputs: Vec::new() }
    }

    /// Add the output `path` holding `format`, named by the command-line `option` (for
    /// messages), after every check of the module documentation.
    pub fn add(&mut self, path: &Path, format: Format, option: &str) -> Result<OutputId, Error> {
        let shown = format!("{option} {}", path.display());
        let out_err = |message: String| Error::Output { path: path.display().to_string(), message };
        let inputs: Vec<&Path> = self.inputs.paths.iter().map(PathBuf::as_path).collect();
        files::check_destination(path, &inputs).map_err(out_err)?;
        let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
        if ext.as_deref() != Some(format.extension()) {
            return Err(Error::Usage(format!(
                "{shown}: this output is {}: give a name ending in .{}",
                format.what(),
                format.extension()
            )));
        }
        let resolved = resolve(path);
        let key = resolved.to_string_lossy().to_lowercase();
        if let Some(other) = self
            .outputs
            .iter()
            .find(|o| o.resolved.to_string_lossy().to_lowercase() == key || files::same_file(&o.path, path))
        {
            return Err(Error::Usage(format!(
                "{shown} and {} {}: two outputs of this run would be the same file (names are compared ignoring case)",
                other.option,
                other.path.display()
            )));
        }
        if path.exists() && !self.force && !written_by_wingbox(path, format) {
            return Err(out_err(format!(
                "the file exists and is not an output of wingbox (no wingbox mark in it): refusing to replace it; \
                 add --force to replace it, or choose another name (for {shown})"
            )));
        }
        self.outputs.push(Planned { path: path.to_path_buf(), resolved, option: option.to_string() });
        Ok(OutputId(self.outputs.len() - 1))
    }

    /// The destination of output `id`.
    pub fn path(&self, id: OutputId) -> &Path {
        &self.outputs[id.0].path
    }

    /// The planned outputs, in the order they were added.
    pub fn paths(&self) -> Vec<&Path> {
        self.outputs.iter().map(|o| o.path.as_path()).collect()
    }

    /// Start writing: nothing exists on disk until an output is first written.
    pub fn begin(self) -> Staging {
        let n = self.outputs.len();
        Staging { plan: self, files: (0..n).map(|_| None).collect() }
    }
}

/// The outputs of a plan being written, each to its temporary file; [`Staging::commit`] renames
/// them all, and dropping a staging without a commit removes every temporary file.
#[derive(Debug)]
pub struct Staging {
    plan: OutputPlan,
    files: Vec<Option<AtomicFile>>,
}

impl Staging {
    /// The temporary file of output `id` (created at the first call, with the output's folder).
    pub fn file(&mut self, id: OutputId) -> Result<&mut AtomicFile, Error> {
        let slot = &mut self.files[id.0];
        if slot.is_none() {
            *slot = Some(AtomicFile::create_unchecked(&self.plan.outputs[id.0].path)?);
        }
        slot.as_mut().ok_or_else(|| Error::Model("output slot empty".into()))
    }

    /// The destination of output `id`.
    pub fn path(&self, id: OutputId) -> &Path {
        &self.plan.outputs[id.0].path
    }

    /// Write the whole of output `id`.
    pub fn write(&mut self, id: OutputId, bytes: &[u8]) -> Result<(), Error> {
        use std::io::Write;
        let path = self.plan.outputs[id.0].path.display().to_string();
        self.file(id)?.write_all(bytes).map_err(|e| Error::Output { path, message: e.to_string() })
    }

    /// Rename every output over its destination, all or none: an existing destination is first
    /// moved aside, and when a rename fails the ones done are undone and the old files put
    /// back. Every planned output must have been written. Returns the paths written.
    pub fn commit(mut self) -> Result<Vec<PathBuf>, Error> {
        for (i, f) in self.files.iter_mut().enumerate() {
            match f {
                Some(file) => file.finish_writing()?,
                None => {
                    return Err(Error::Output {
                        path: self.plan.outputs[i].path.display().to_string(),
                        message: "nothing was written to this output".into(),
                    })
                }
            }
        }
        let files: Vec<AtomicFile> = self.files.drain(..).flatten().collect();
        let mut list = files::live();
        let mut backups: Vec<Option<PathBuf>> = Vec::with_capacity(files.len());
        let mut failure = None;
        for (k, f) in files.iter().enumerate() {
            let dest = f.path();
            if dest.is_dir() {
                failure = Some((k, std::io::Error::other("is a folder; give a file name")));
                break;
            }
            let backup = if dest.exists() {
                let b = files::temporary_beside(dest, "old");
                if let Err(e) = std::fs::rename(dest, &b) {
                    failure = Some((k, e));
                    break;
                }
                list.push(b.clone());
                Some(b)
            } else {
                None
            };
            backups.push(backup);
            if let Err(e) = std::fs::rename(f.temporary(), dest) {
                failure = Some((k, e));
                break;
            }
        }
        let result = match failure {
            None => {
                for b in backups.iter().flatten() {
                    let _ = std::fs::remove_file(b);
                }
                Ok(files.iter().map(|f| f.path().to_path_buf()).collect())
            }
            Some((k, e)) => {
                // undo: the renamed outputs removed, the old files back (the failed one included)
                for (j, f) in files.iter().enumerate().take(backups.len()) {
                    let dest = f.path();
                    if j < k || (j == k && !f.temporary().exists()) {
                        let _ = std::fs::remove_file(dest);
                    }
                    if let Some(b) = &backups[j] {
                        let _ = std::fs::rename(b, dest);
                    }
                }
                Err(Error::Output { path: files[k].path().display().to_string(), message: e.to_string() })
            }
        };
        for b in backups.iter().flatten() {
            list.retain(|p| p != b);
        }
        let renamed = result.is_ok();
        for f in &files {
            if renamed || !f.temporary().exists() {
                list.retain(|p| p != f.temporary());
            }
        }
        drop(list);
        for f in files {
            if renamed {
                f.renamed();
            }
            // otherwise dropped: its temporary file is removed
        }
        result
    }
}

/// `path` made absolute, `.` and `..` removed, and its longest existing ancestor
/// canonicalised (symbolic links of folders resolved), for comparing outputs.
fn resolve(path: &Path) -> PathBuf {
    let absolute =
        if path.is_absolute() { path.to_path_buf() } else { std::env::current_dir().unwrap_or_default().join(path) };
    let mut clean = PathBuf::new();
    for c in absolute.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                clean.pop();
            }
            other => clean.push(other),
        }
    }
    let mut rest = Vec::new();
    let mut head = clean.clone();
    loop {
        if let Ok(c) = head.canonicalize() {
            let mut out = c;
            for part in rest.iter().rev() {
                out.push(part);
            }
            return out;
        }
        match (head.file_name().map(|n| n.to_os_string()), head.parent().map(Path::to_path_buf)) {
            (Some(name), Some(parent)) => {
                rest.push(name);
                head = parent;
            }
            _ => return clean,
        }
    }
}

/// Whether the existing file `path` carries the mark of a wingbox output of `format` (module
/// documentation). Reads at most 4 KiB (a workbook: its zip directory and a core properties
/// part of at most 64 KiB).
pub fn written_by_wingbox(path: &Path, format: Format) -> bool {
    let Ok(file) = std::fs::File::open(path) else { return false };
    if format == Format::Workbook {
        return workbook_author_is_wingbox(file);
    }
    let mut head = Vec::with_capacity(4096);
    if file.take(4096).read_to_end(&mut head).is_err() {
        return false;
    }
    let text = String::from_utf8_lossy(&head);
    let trimmed = text.trim_start_matches('\u{feff}').trim_start();
    match format {
        Format::Json => trimmed.strip_prefix('{').is_some_and(|r| r.trim_start().starts_with("\"schema_version\"")),
        Format::Csv => CSV_MARKS.iter().any(|m| trimmed.starts_with(m)),
        Format::Svg => trimmed.starts_with("<svg") && text.contains(SVG_MARK),
        Format::Bdf => trimmed.starts_with(BDF_MARK),
        Format::Workbook => false,
    }
}

fn workbook_author_is_wingbox(file: std::fs::File) -> bool {
    if file.metadata().map_or(true, |m| m.len() > crate::input::sheets::MAX_INPUT_BYTES) {
        return false;
    }
    let Ok(mut zip) = zip::ZipArchive::new(std::io::BufReader::new(file)) else { return false };
    let Ok(core) = zip.by_name("docProps/core.xml") else { return false };
    if core.size() > 64 << 10 {
        return false;
    }
    let mut xml = String::new();
    if core.take(64 << 10).read_to_string(&mut xml).is_err() {
        return false;
    }
    xml.contains("<dc:creator>wingbox</dc:creator>")
}

/// Longest slug \[bytes\]: with a stem and a suffix a file name stays far below 255 bytes.
pub const MAX_SLUG_BYTES: usize = 64;

/// A name from the input as a safe part of a file name: ASCII letters, digits, `-`, `_`, `.`
/// and `+` kept, every other character (path separators, spaces, control characters,
/// non-ASCII) becomes `_`, runs of `_` collapse, leading dots, dashes and underscores are
/// dropped (no hidden file, no option, no `..`), at most [`MAX_SLUG_BYTES`] bytes; an empty
/// result is `case`, and a Windows device name (CON, NUL, COM1, …) gets a trailing `_`.
pub fn slug(name: &str) -> String {
    let mut s = String::new();
    for c in name.chars() {
        let keep = c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.' | '+');
        let c = if keep { c } else { '_' };
        if !(c == '_' && s.ends_with('_')) {
            s.push(c);
        }
    }
    let s = s.trim_start_matches(['.', '-', '_']).trim_end_matches(['.', '_']);
    let mut s: String = s.chars().take(MAX_SLUG_BYTES).collect();
    if s.is_empty() {
        s = "case".to_string();
    }
    let stem = s.split('.').next().unwrap_or("").to_ascii_uppercase();
    let reserved = ["CON", "PRN", "AUX", "NUL"].contains(&stem.as_str())
        || ((stem.starts_with("COM") || stem.starts_with("LPT"))
            && stem.len() == 4
            && stem.as_bytes()[3].is_ascii_digit());
    if reserved {
        s.push('_');
    }
    s
}

/// The [`slug`] of each name, made unique: no two slugs, with any of `suffixes` appended, are
/// equal ignoring case (`MTOW` and `mtow` → `MTOW`, `mtow-2`; with suffixes `["", "-masses"]`,
/// `X-masses` does not take the name of `X`'s masses file).
pub fn unique_slugs(names: &[&str], suffixes: &[&str]) -> Vec<String> {
    let mut taken: HashSet<String> = HashSet::new();
    let mut out = Vec::with_capacity(names.len());
    for name in names {
        let base = slug(name);
        let mut k = 1;
        let chosen = loop {
            let candidate = if k == 1 { base.clone() } else { format!("{base}-{k}") };
            if suffixes.iter().all(|s| !taken.contains(&format!("{candidate}{s}").to_lowercase())) {
                break candidate;
            }
            k += 1;
        };
        for s in suffixes {
            taken.insert(format!("{chosen}{s}").to_lowercase());
        }
        out.push(chosen);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slugs_are_safe_file_names() {
        assert_eq!(slug("MTOW"), "MTOW");
        assert_eq!(slug("../../x/y"), "x_y");
        assert_eq!(slug("a b\u{1b}[2J"), "a_b_2J");
        assert_eq!(slug("..."), "case");
        assert_eq!(slug("-rf"), "rf");
        assert_eq!(slug("nul"), "nul_");
        assert_eq!(slug("COM1.txt"), "COM1.txt_");
        assert_eq!(slug("Ø¥"), "case");
        assert_eq!(slug(&"x".repeat(1 << 20)).len(), MAX_SLUG_BYTES);
        let u = unique_slugs(&["MTOW", "mtow", "a/b", "a:b", "X", "X-masses"], &["", "-masses"]);
        assert_eq!(u, ["MTOW", "mtow-2", "a_b", "a_b-2", "X", "X-masses-2"]);
    }

    #[test]
    fn plan_refuses_before_writing() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let input = d.join("in.xlsx");
        std::fs::write(&input, b"in").unwrap();
        // a file a cell names, which happens to have an output's extension
        let airfoil = d.join("foil.json");
        std::fs::write(&airfoil, b"foil").unwrap();
        let mut plan = OutputPlan::new(RunInputs::of(&input, std::slice::from_ref(&airfoil)), false);
        let e = plan.add(&airfoil, Format::Json, "--json").unwrap_err().to_string();
        let wanted = format!("cannot write output: refusing to overwrite the input file {}", airfoil.display());
        assert!(e.ends_with(&wanted), "{e}");
        let e = plan.add(&d.join("vn.dat"), Format::Svg, "-o").unwrap_err().to_string();
        assert!(e.contains("this output is an SVG drawing: give a name ending in .svg"), "{e}");
        let e = plan.add(&d.join("r.csv"), Format::Workbook, "-o").unwrap_err().to_string();
        assert_eq!(
            e,
            format!("-o {}: this output is a workbook: give a name ending in .xlsx", d.join("r.csv").display())
        );
        plan.add(&d.join("r.xlsx"), Format::Workbook, "-o").unwrap();
        let e = plan.add(&d.join("sub/../R.XLSX"), Format::Workbook, "--other").unwrap_err().to_string();
        assert!(e.contains("two outputs of this run would be the same file"), "{e}");
        std::fs::write(d.join("notes.json"), b"my notes").unwrap();
        let e = plan.add(&d.join("notes.json"), Format::Json, "--json").unwrap_err().to_string();
        assert!(e.contains("is not an output of wingbox") && e.contains("--force"), "{e}");
        std::fs::write(d.join("old.json"), b"{\n  \"schema_version\": 1}").unwrap();
        plan.add(&d.join("old.json"), Format::Json, "--json").unwrap();
        // nothing written by the checks
        let mut names: Vec<_> = std::fs::read_dir(d).unwrap().map(|e| e.unwrap().file_name()).collect();
        names.sort();
        assert_eq!(names, ["foil.json", "in.xlsx", "notes.json", "old.json"]);
    }

    /// All or nothing: a rename that fails (the destination is a folder made after the plan)
    /// undoes the renames before it and puts the old file back.
    #[test]
    fn commit_is_all_or_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        std::fs::write(d.join("a.json"), b"{\"schema_version\": 0}").unwrap();
        let mut plan = OutputPlan::new(RunInputs::none(), false);
        let a = plan.add(&d.join("a.json"), Format::Json, "--json").unwrap();
        let b = plan.add(&d.join("b.svg"), Format::Svg, "-o").unwrap();
        let mut staging = plan.begin();
        staging.write(a, b"{\"schema_version\": 1}").unwrap();
        staging.write(b, b"<svg/>").unwrap();
        std::fs::create_dir(d.join("b.svg")).unwrap();
        std::fs::write(d.join("b.svg").join("x"), b"x").unwrap();
        assert!(staging.commit().is_err());
        assert_eq!(std::fs::read(d.join("a.json")).unwrap(), b"{\"schema_version\": 0}");
        let mut names: Vec<_> = std::fs::read_dir(d).unwrap().map(|e| e.unwrap().file_name()).collect();
        names.sort();
        assert_eq!(names, ["a.json", "b.svg"], "no temporary or backup left");
        std::fs::remove_dir_all(d.join("b.svg")).unwrap();
        let mut plan = OutputPlan::new(RunInputs::none(), false);
        let a = plan.add(&d.join("a.json"), Format::Json, "--json").unwrap();
        let b = plan.add(&d.join("b.svg"), Format::Svg, "-o").unwrap();
        let mut staging = plan.begin();
        staging.write(a, b"{\"schema_version\": 2}").unwrap();
        staging.write(b, b"<svg/>").unwrap();
        staging.commit().unwrap();
        assert_eq!(std::fs::read(d.join("a.json")).unwrap(), b"{\"schema_version\": 2}");
        assert_eq!(std::fs::read_dir(d).unwrap().count(), 2);
    }
}
