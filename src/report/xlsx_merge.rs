//! Sheets written into an existing `.xlsx` without rewriting what the user wrote
//! ([`merge_sheets`]): every part of the package that is not touched is copied byte for byte
//! (its compressed bytes as they are, `ZipWriter::raw_copy_file`), so the other sheets keep
//! their formulas, cached values, notes, formats, shared strings and styles.
//!
//! # What changes (ECMA-376 Part 1 §12.3, Open Packaging Conventions Part 2)
//! - A new sheet: a part `xl/worksheets/sheetN.xml` (cells as numbers and inline strings, so
//!   it needs neither the shared strings nor the styles of the workbook), a relationship in
//!   `xl/_rels/workbook.xml.rels`, a `<sheet>` in `xl/workbook.xml` and an `<Override>` in
//!   `[Content_Types].xml`.
//! - A replaced sheet (only those the caller allows): its part is rewritten in place; the
//!   parts only it used (its notes, their VML drawing, its drawings and tables, through its
//!   `_rels` file) are removed with their `<Override>`s; `xl/calcChain.xml` (Excel's cache of
//!   the order of calculation, which lists the old sheet's formula cells) is removed with its
//!   relationship, and Excel rebuilds it.
//! - Any other sheet of the same name as a new one is refused: the caller writes a new
//!   workbook instead. A file that is not an xlsx package (xls, ods, xlsb) is refused too.

use std::collections::{BTreeMap, BTreeSet};
use std::io::{Cursor, Read, Write};

use quick_xml::events::Event;

use crate::input::table::Cell;

/// Why a workbook cannot take the sheets.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct MergeError(pub String);

/// What [`merge_sheets`] did, one line per change.
pub type MergeReport = Vec<String>;

const NS_REL: &str = "http://schemas.openxmlformats.org/officeDocument/2006/relationships";
const REL_WORKSHEET: &str = "http://schemas.openxmlformats.org/officeDocument/2006/relationships/worksheet";
const CT_WORKSHEET: &str = "application/vnd.openxmlformats-officedocument.spreadsheetml.worksheet+xml";

/// Write `sheets` (name, grid with the header first) into the xlsx `existing` (`display`
/// names it): a sheet of a new name is added, one whose name (case-insensitive) is in
/// `replaceable` replaces the old one, any other clash is an error. Returns the new package and
/// what changed.
pub fn merge_sheets(
    existing: &[u8],
    display: &str,
    sheets: &[(String, Vec<Vec<Cell>>)],
    replaceable: &[&str],
) -> Result<(Vec<u8>, MergeReport), MergeError> {
    let refuse = |m: String| {
        MergeError(format!("{m}; wingbox never rewrites a sheet the user wrote: write the import to a new workbook"))
    };
    let _ = display;
    let mut pkg = Package::open(existing).map_err(refuse)?;
    let mut report = Vec::new();
    for (name, grid) in sheets {
        let xml = sheet_xml(grid);
        match pkg.sheet_part(name) {
            Some((existing_name, part)) => {
                if !replaceable.iter().any(|r| r.eq_ignore_ascii_case(name)) {
                    return Err(refuse(format!("it already has a sheet '{existing_name}'")));
                }
                let removed = pkg.replace(&part, xml);
                report.push(format!(
                    "replaced sheet '{existing_name}' ({part}){}",
                    if removed.is_empty() {
                        String::new()
                    } else {
                        format!(", removing the parts only it used: {}", removed.join(", "))
                    }
                ));
            }
            None => {
                let part = pkg.add(name, xml).map_err(refuse)?;
                report.push(format!("added sheet '{name}' ({part})"));
            }
        }
    }
    if pkg.replaced_any && pkg.drop_calc_chain() {
        report.push("removed xl/calcChain.xml (Excel rebuilds its calculation order)".into());
    }
    let untouched = pkg.untouched_count();
    let bytes = pkg.write().map_err(refuse)?;
    report.push(format!("{untouched} other part(s) of the package copied byte for byte"));
    Ok((bytes, report))
}

/// The package being edited: the original archive, the parts rewritten, added and removed.
struct Package<'a> {
    zip: zip::ZipArchive<Cursor<&'a [u8]>>,
    names: Vec<String>,
    /// Rewritten or added parts, by name.
    new: BTreeMap<String, Vec<u8>>,
    removed: BTreeSet<String>,
    replaced_any: bool,
}

impl<'a> Package<'a> {
    fn open(bytes: &'a [u8]) -> Result<Package<'a>, String> {
        let mut zip = zip::ZipArchive::new(Cursor::new(bytes))
            .map_err(|_| "it is not an xlsx package (a zip archive)".to_string())?;
        let mut names: Vec<String> = Vec::with_capacity(zip.len());
        for i in 0..zip.len() {
            let f = zip.by_index_raw(i).map_err(|e| format!("cannot read the package: {e}"))?;
            names.push(f.name().map_err(|e| format!("cannot read the package: {e}"))?.into_owned());
        }
        for need in ["[Content_Types].xml", "xl/workbook.xml", "xl/_rels/workbook.xml.rels"] {
            if !names.iter().any(|n| n == need) {
                return Err(format!("it is not an xlsx workbook (no {need} in the package)"));
            }
        }
        Ok(Package { zip, names, new: BTreeMap::new(), removed: BTreeSet::new(), replaced_any: false })
    }

    /// A part's text as it is now (rewritten or original).
    fn text(&mut self, part: &str) -> Result<String, String> {
        if let Some(b) = self.new.get(part) {
            return String::from_utf8(b.clone()).map_err(|_| format!("{part} is not UTF-8"));
        }
        let mut f = self.zip.by_name(part).map_err(|e| format!("cannot read {part}: {e}"))?;
        if f.size() > 64 << 20 {
            return Err(format!("{part} is over 64 MB"));
        }
        let mut s = String::new();
        f.read_to_string(&mut s).map_err(|e| format!("cannot read {part}: {e}"))?;
        Ok(s)
    }

    /// The sheet named `name` (case-insensitive): its name as written and its part.
    fn sheet_part(&mut self, name: &str) -> Option<(String, String)> {
        let wb = self.text("xl/workbook.xml").ok()?;
        let rels = self.text("xl/_rels/workbook.xml.rels").ok()?;
        let prefix = namespace_prefix(&wb, NS_REL).unwrap_or_else(|| "r".into());
        let sheet = elements(&wb, "sheet")
            .into_iter()
            .find(|e| e.attr("name").is_some_and(|n| n.eq_ignore_ascii_case(name)))?;
        let id = sheet.attr(&format!("{prefix}:id"))?;
        let rel = elements(&rels, "Relationship").into_iter().find(|r| r.attr("Id").as_deref() == Some(id.as_str()))?;
        Some((sheet.attr("name").unwrap_or_default(), resolve("xl/", &rel.attr("Target")?)))
    }

    /// Rewrite the sheet `part` with `xml`; remove the parts only its relationships reached.
    fn replace(&mut self, part: &str, xml: Vec<u8>) -> Vec<String> {
        self.new.insert(part.to_string(), xml);
        self.replaced_any = true;
        let rels = rels_of(part);
        if !self.names.contains(&rels) {
            return Vec::new();
        }
        let mut gone = BTreeSet::from([rels.clone()]);
        let mut queue = vec![rels];
        while let Some(r) = queue.pop() {
            let base = r.split("_rels/").next().unwrap_or("").to_string();
            let Ok(t) = self.text(&r) else { continue };
            for e in elements(&t, "Relationship") {
                if e.attr("TargetMode").is_some_and(|m| m == "External") {
                    continue;
                }
                let Some(target) = e.attr("Target").map(|t| resolve(&base, &t)) else { continue };
                if self.names.contains(&target) && !gone.contains(&target) && !self.referenced_elsewhere(&target, &gone)
                {
                    gone.insert(target.clone());
                    let sub = rels_of(&target);
                    if self.names.contains(&sub) {
                        gone.insert(sub.clone());
                        queue.push(sub);
                    }
                }
            }
        }
        for g in &gone {
            self.remove_part(g);
        }
        gone.into_iter().collect()
    }

    /// Whether a relationships part other than those in `gone` points at `target`.
    fn referenced_elsewhere(&mut self, target: &str, gone: &BTreeSet<String>) -> bool {
        let rels: Vec<String> =
            self.names.iter().filter(|n| n.ends_with(".rels") && !gone.contains(*n)).cloned().collect();
        rels.iter().any(|r| {
            let base = r.split("_rels/").next().unwrap_or("").to_string();
            self.text(r).is_ok_and(|t| {
                elements(&t, "Relationship")
                    .iter()
                    .any(|e| e.attr("Target").is_some_and(|x| resolve(&base, &x) == target))
            })
        })
    }

    /// Drop `part` and its `<Override>`.
    fn remove_part(&mut self, part: &str) {
        self.removed.insert(part.to_string());
        self.new.remove(part);
        if let Ok(ct) = self.text("[Content_Types].xml") {
            let want = format!("/{part}");
            let edited =
                remove_elements(&ct, "Override", |e| e.attr("PartName").is_some_and(|p| p.eq_ignore_ascii_case(&want)));
            self.new.insert("[Content_Types].xml".into(), edited.into_bytes());
        }
    }

    /// Remove `xl/calcChain.xml` and its relationship; true when there was one.
    fn drop_calc_chain(&mut self) -> bool {
        let part = "xl/calcChain.xml";
        if !self.names.iter().any(|n| n == part) {
            return false;
        }
        self.remove_part(part);
        if let Ok(rels) = self.text("xl/_rels/workbook.xml.rels") {
            let edited = remove_elements(&rels, "Relationship", |e| {
                e.attr("Target").is_some_and(|t| resolve("xl/", &t) == part)
            });
            self.new.insert("xl/_rels/workbook.xml.rels".into(), edited.into_bytes());
        }
        true
    }

    /// Add a sheet `name` holding `xml`: its part, relationship, `<sheet>` and `<Override>`.
    fn add(&mut self, name: &str, xml: Vec<u8>) -> Result<String, String> {
        let mut n = 1;
        while self
            .names
            .iter()
            .chain(self.new.keys())
            .any(|p| p.eq_ignore_ascii_case(&format!("xl/worksheets/sheet{n}.xml")))
        {
            n += 1;
        }
        let part = format!("xl/worksheets/sheet{n}.xml");
        let rels = self.text("xl/_rels/workbook.xml.rels")?;
        let ids: BTreeSet<String> = elements(&rels, "Relationship").iter().filter_map(|e| e.attr("Id")).collect();
        let mut k = 1;
        while ids.contains(&format!("rId{k}")) {
            k += 1;
        }
        let rid = format!("rId{k}");
        let rel = format!(r#"<Relationship Id="{rid}" Type="{REL_WORKSHEET}" Target="worksheets/sheet{n}.xml"/>"#);
        self.new
            .insert("xl/_rels/workbook.xml.rels".into(), insert_before(&rels, "</Relationships>", &rel)?.into_bytes());
        let wb = self.text("xl/workbook.xml")?;
        let prefix = namespace_prefix(&wb, NS_REL).ok_or("xl/workbook.xml declares no relationships namespace")?;
        let sheet_id =
            elements(&wb, "sheet").iter().filter_map(|e| e.attr("sheetId")?.parse::<u64>().ok()).max().unwrap_or(0) + 1;
        let entry = format!(r#"<sheet name="{}" sheetId="{sheet_id}" {prefix}:id="{rid}"/>"#, escape(name));
        self.new.insert("xl/workbook.xml".into(), insert_before(&wb, "</sheets>", &entry)?.into_bytes());
        let ct = self.text("[Content_Types].xml")?;
        let over = format!(r#"<Override PartName="/{part}" ContentType="{CT_WORKSHEET}"/>"#);
        self.new.insert("[Content_Types].xml".into(), insert_before(&ct, "</Types>", &over)?.into_bytes());
        self.new.insert(part.clone(), xml);
        Ok(part)
    }

    fn untouched_count(&self) -> usize {
        self.names.iter().filter(|n| !self.new.contains_key(*n) && !self.removed.contains(*n)).count()
    }

    /// The package: the original entries in their order (untouched ones raw-copied), then the
    /// added parts.
    fn write(mut self) -> Result<Vec<u8>, String> {
        let mut out = zip::ZipWriter::new(Cursor::new(Vec::new()));
        let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let err = |e: &dyn std::fmt::Display| format!("cannot write the workbook: {e}");
        for i in 0..self.zip.len() {
            let f = self.zip.by_index_raw(i).map_err(|e| err(&e))?;
            let real = f.name().map(|c| c.into_owned()).unwrap_or_default();
            if self.removed.contains(&real) {
                continue;
            }
            match self.new.remove(&real) {
                Some(bytes) => {
                    drop(f);
                    out.start_file(real, opts).map_err(|e| err(&e))?;
                    out.write_all(&bytes).map_err(|e| err(&e))?;
                }
                None => out.raw_copy_file(f).map_err(|e| err(&e))?,
            }
        }
        for (name, bytes) in std::mem::take(&mut self.new) {
            out.start_file(name, opts).map_err(|e| err(&e))?;
            out.write_all(&bytes).map_err(|e| err(&e))?;
        }
        Ok(out.finish().map_err(|e| err(&e))?.into_inner())
    }
}

/// The relationships part of `part`: `dir/_rels/name.rels`.
fn rels_of(part: &str) -> String {
    match part.rsplit_once('/') {
        Some((dir, name)) => format!("{dir}/_rels/{name}.rels"),
        None => format!("_rels/{part}.rels"),
    }
}

/// A relationship target resolved against the folder `base` (`xl/`, `xl/worksheets/`).
fn resolve(base: &str, target: &str) -> String {
    let joined = match target.strip_prefix('/') {
        Some(abs) => abs.to_string(),
        None => format!("{base}{target}"),
    };
    let mut parts: Vec<&str> = Vec::new();
    for p in joined.split('/') {
        match p {
            "" | "." => {}
            ".." => {
                parts.pop();
            }
            other => parts.push(other),
        }
    }
    parts.join("/")
}

/// An element as found: its attributes, and its byte span in the text.
struct Element {
    attrs: Vec<(String, String)>,
    span: (usize, usize),
}

impl Element {
    fn attr(&self, key: &str) -> Option<String> {
        self.attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.clone())
    }
}

/// Every `<tag …>` (or `<tag …/>`) of `xml`, with its attributes (unescaped) and span.
fn elements(xml: &str, tag: &str) -> Vec<Element> {
    let mut r = quick_xml::Reader::from_str(xml);
    let mut out = Vec::new();
    loop {
        let start = usize::try_from(r.buffer_position()).unwrap_or(0);
        match r.read_event() {
            Ok(Event::Start(e) | Event::Empty(e)) if e.name().as_ref() == tag => {
                let end = usize::try_from(r.buffer_position()).unwrap_or(start);
                let attrs = e
                    .attributes()
                    .flatten()
                    .map(|a| {
                        let v = quick_xml::escape::unescape(&a.value)
                            .map(|c| c.into_owned())
                            .unwrap_or_else(|_| a.value.to_string());
                        (a.key.as_ref().to_string(), v)
                    })
                    .collect();
                out.push(Element { attrs, span: (start, end) });
            }
            Ok(Event::Eof) | Err(_) => break,
            _ => {}
        }
    }
    out
}

/// `xml` without the `<tag …/>` elements `drop` picks (empty elements only: `Override`,
/// `Relationship` are always empty).
fn remove_elements(xml: &str, tag: &str, drop: impl Fn(&Element) -> bool) -> String {
    let mut out = String::with_capacity(xml.len());
    let mut at = 0;
    for e in elements(xml, tag).into_iter().filter(|e| drop(e)) {
        out.push_str(xml.get(at..e.span.0).unwrap_or(""));
        at = e.span.1;
    }
    out.push_str(xml.get(at..).unwrap_or(""));
    out
}

/// `xml` with `what` inserted before the last `closing` tag.
fn insert_before(xml: &str, closing: &str, what: &str) -> Result<String, String> {
    let i = xml.rfind(closing).ok_or_else(|| format!("no {closing} in the part"))?;
    Ok(format!("{}{what}{}", xml.get(..i).unwrap_or(""), xml.get(i..).unwrap_or("")))
}

/// The prefix the root element binds to namespace `ns` (`r` for relationships in Excel's files).
fn namespace_prefix(xml: &str, ns: &str) -> Option<String> {
    let mut r = quick_xml::Reader::from_str(xml);
    loop {
        match r.read_event() {
            Ok(Event::Start(e) | Event::Empty(e)) => {
                return e.attributes().flatten().find_map(|a| {
                    let k = a.key.as_ref().to_string();
                    (a.value.as_ref() == ns).then(|| k.strip_prefix("xmlns:").map(str::to_string)).flatten()
                })
            }
            Ok(Event::Eof) | Err(_) => return None,
            _ => {}
        }
    }
}

/// Text escaped for XML content and attributes; characters XML 1.0 forbids become U+FFFD.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\t' | '\n' | '\r' => out.push(c),
            c if (c as u32) < 0x20 || c == '\u{fffe}' || c == '\u{ffff}' => out.push('\u{fffd}'),
            c => out.push(c),
        }
    }
    out
}

/// A worksheet part of `grid`: numbers as numbers, text as inline strings (ECMA-376 §18.3.1.53).
fn sheet_xml(grid: &[Vec<Cell>]) -> Vec<u8> {
    let mut s = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n<worksheet xmlns=\"http://schemas.openxmlformats.org/spreadsheetml/2006/main\"><sheetData>",
    );
    for (r, row) in grid.iter().enumerate() {
        s.push_str(&format!("<row r=\"{}\">", r + 1));
        for (c, cell) in row.iter().enumerate() {
            let at = format!("{}{}", crate::error::column_letters(c), r + 1);
            match cell {
                Cell::Number(v) if v.is_finite() => s.push_str(&format!("<c r=\"{at}\"><v>{v}</v></c>")),
                Cell::Bool(b) => s.push_str(&format!("<c r=\"{at}\" t=\"b\"><v>{}</v></c>", u8::from(*b))),
                other => {
                    if let Some(t) = other.as_text() {
                        s.push_str(&format!(
                            "<c r=\"{at}\" t=\"inlineStr\"><is><t xml:space=\"preserve\">{}</t></is></c>",
                            escape(&t)
                        ));
                    }
                }
            }
        }
        s.push_str("</row>");
    }
    s.push_str("</sheetData></worksheet>");
    s.into_bytes()
}
