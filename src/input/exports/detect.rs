//! What an export file is, told from its bytes ([`classify`]): the text formats by
//! [`detect_format`] (aero files, airfoils, DegenGeom, `.vsp3`, the OpenVSP reports, OnShape
//! JSON and CSV BOMs), and a workbook (xlsx, xls, ods) by its first sheet: a BOM when its first
//! row names a quantity and a part, another workbook otherwise.

use crate::input::aero::{detect_format, FileFormat};
use crate::input::sheets::read_workbook_bytes;
use crate::input::table::Cell;
use crate::input::text::decode;

/// The kind of an export file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A text format [`detect_format`] knows.
    Text(FileFormat),
    /// An OnShape BOM saved as a workbook.
    BomWorkbook,
    /// A workbook that is not a BOM (an input workbook, for one).
    Workbook,
    /// Not a format wingbox knows.
    Unknown,
}

impl Kind {
    /// A name for messages.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Text(f) => f.name(),
            Kind::BomWorkbook => "an OnShape bill of materials (workbook)",
            Kind::Workbook => "a workbook that is not a bill of materials",
            Kind::Unknown => "not a format wingbox knows",
        }
    }
}

/// The kind of the file whose bytes are `bytes` (`display` names it in messages).
pub fn classify(bytes: &[u8], display: &str) -> Kind {
    let zip = bytes.starts_with(b"PK\x03\x04");
    let ole = bytes.starts_with(&[0xD0, 0xCF, 0x11, 0xE0]);
    if zip || ole {
        return match read_workbook_bytes(bytes, display) {
            Ok(set) => {
                let first = set
                    .raw()
                    .next()
                    .and_then(|(_, _, _, g)| g.iter().find(|r| r.iter().any(|c| !c.is_blank())).cloned());
                let header: Vec<String> = first.unwrap_or_default().iter().filter_map(Cell::as_text).collect();
                if is_bom_header(&header) {
                    Kind::BomWorkbook
                } else {
                    Kind::Workbook
                }
            }
            Err(_) => Kind::Unknown,
        };
    }
    match detect_format(&decode(bytes)) {
        Some(f) => Kind::Text(f),
        None => Kind::Unknown,
    }
}

/// A BOM's header row names a quantity and a part (the rule of [`detect_format`]).
pub(crate) fn is_bom_header(header: &[String]) -> bool {
    let lower: Vec<String> = header.iter().map(|h| h.trim().to_ascii_lowercase()).collect();
    let has = |names: &[&str]| lower.iter().any(|f| names.contains(&f.as_str()));
    has(&["quantity", "qty"]) && has(&["name", "part name", "part number", "part"])
}
