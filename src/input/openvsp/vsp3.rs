//! Reader of OpenVSP `.vsp3` models (XML): every component (`Geom`) with its name, type,
//! parent, placement (`XForm`), symmetry (`Sym`), and for wings (`TypeName` `Wing`) the
//! sections of the `XSecSurf`: span, root and tip chord, sweep and its chord location,
//! dihedral, twist and its location, and the section curve (type, thickness, airfoil name).
//!
//! # Source of the format
//! OpenVSP 3.50.5 (`src/geom_core`): `Vehicle::EncodeXml` writes `<Vsp_Geometry><Vehicle>` and
//! one `<Geom>` per component; `ParmContainer::EncodeXml` writes each parameter as an empty
//! element `<Name Value="%.18e" ID="…"/>` under its group (`XForm`, `Sym`, `WingGeom`, `XSec`,
//! `XSecCurve`); `GeomBase` holds `TypeName` and `ParentID`; `WingGeom` holds the `XSecSurf`
//! with one `<XSec>` per section, its parameters in `ParmContainer/XSec` and its curve in
//! `XSec/XSecCurve` (`ParmContainer/XSecCurve` parameters, `XSecCurve/Type` from
//! `vsp::XSEC_CRV_TYPE` in `APIDefines.h`, `FileAirfoil/AirfoilName`). Section 0 of a wing is
//! its root airfoil: only its curve and tip chord count (`WingGeom::UpdateSurf` gives it no
//! span). OpenVSP models carry no length unit: lengths are in the user's unit.
//!
//! The reader keeps only what wingbox uses; any other element is skipped. quick-xml expands
//! no DTD entities, so a crafted file cannot make it read outside the file or grow without end.

use quick_xml::events::{BytesStart, Event};

use crate::error::InputError;
use crate::input::text::{file_error, line_error};

/// A whole `.vsp3` model: its components in file order.
#[derive(Debug, Clone, PartialEq)]
pub struct Vsp3Model {
    /// The file, as named by the caller.
    pub file: String,
    /// The `<Version>` of the file format (5 for OpenVSP 3.x).
    pub version: Option<String>,
    /// Every `Geom`, in file order.
    pub geoms: Vec<Vsp3Geom>,
}

/// One component of a model.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Vsp3Geom {
    /// `ParmContainer/ID`.
    pub id: String,
    /// `ParmContainer/Name` (`WingGeom`, `Wing`, `vertical stabilizer` …).
    pub name: String,
    /// `GeomBase/TypeName` (`Wing`, `Fuselage`, `Pod`, `Blank` …).
    pub type_name: String,
    /// `GeomBase/ParentID` (`NONE` for a top-level component).
    pub parent_id: String,
    /// The `XForm` parameters, by name (`X_Location`, `X_Rotation`, `Scale`, `Origin` …).
    pub xform: Vec<(String, f64)>,
    /// The `Sym` parameters, by name (`Sym_Planar_Flag` …).
    pub sym: Vec<(String, f64)>,
    /// The `WingGeom` parameters, by name (`TotalSpan`, `TotalArea`, `RelativeDihedralFlag` …).
    pub wing_parms: Vec<(String, f64)>,
    /// The wing sections (empty for a component that is not a wing).
    pub sections: Vec<Vsp3Section>,
    /// 1-based line of the `<Geom>` element.
    pub line: usize,
}

impl Vsp3Geom {
    /// An `XForm` parameter, or `default`.
    pub fn xform(&self, name: &str, default: f64) -> f64 {
        find(&self.xform, name).unwrap_or(default)
    }
    /// A `WingGeom` parameter.
    pub fn wing_parm(&self, name: &str) -> Option<f64> {
        find(&self.wing_parms, name)
    }
    /// `Sym_Planar_Flag` as the bit set of `vsp::SYM_FLAG` (XY 1, XZ 2, YZ 4).
    pub fn planar_symmetry(&self) -> u32 {
        find(&self.sym, "Sym_Planar_Flag").map(|v| v.max(0.0) as u32).unwrap_or(0)
    }
    /// Mirrored in the XZ plane: the model holds both halves of the wing.
    pub fn mirrored_in_y(&self) -> bool {
        self.planar_symmetry() & 2 != 0
    }
    /// True for a wing.
    pub fn is_wing(&self) -> bool {
        self.type_name.eq_ignore_ascii_case("Wing")
    }
}

/// One section of a wing's `XSecSurf`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Vsp3Section {
    /// The section parameters (`ParmContainer/XSec`), by name: `Span`, `Root_Chord`,
    /// `Tip_Chord`, `Sweep`, `Sweep_Location`, `Dihedral`, `Twist`, `Twist_Location` …
    pub parms: Vec<(String, f64)>,
    /// The curve parameters (`ParmContainer/XSecCurve`): `ThickChord`, `Chord`, `Camber` …
    pub curve_parms: Vec<(String, f64)>,
    /// `XSecCurve/Type` (`vsp::XSEC_CRV_TYPE`: 7 four-series, 8 six-series, 12 file airfoil …).
    pub curve_type: Option<i64>,
    /// `FileAirfoil/AirfoilName`, for a file airfoil.
    pub airfoil_name: Option<String>,
    /// 1-based line of the `<XSec>` element.
    pub line: usize,
}

impl Vsp3Section {
    /// A section parameter.
    pub fn parm(&self, name: &str) -> Option<f64> {
        find(&self.parms, name)
    }
    /// A curve parameter.
    pub fn curve_parm(&self, name: &str) -> Option<f64> {
        find(&self.curve_parms, name)
    }
    /// The section curve in words: `NACA 4-series`, `file airfoil 'NACA 63A012'`.
    pub fn curve_description(&self) -> String {
        let kind = match self.curve_type {
            Some(7) => "NACA 4-series",
            Some(8) => "NACA 6-series",
            Some(9) => "biconvex",
            Some(10) => "wedge",
            Some(12) => "file airfoil",
            Some(13) => "CST airfoil",
            Some(14) => "Karman-Trefftz airfoil",
            Some(15) => "NACA 4-digit modified",
            Some(16) => "NACA 5-digit",
            Some(17) => "NACA 5-digit modified",
            Some(18) => "NACA 16-series",
            Some(_) => "section curve",
            None => "unknown curve",
        };
        match &self.airfoil_name {
            Some(n) if !n.trim().is_empty() => format!("{kind} '{}'", n.trim()),
            _ => kind.to_string(),
        }
    }
}

fn find(v: &[(String, f64)], name: &str) -> Option<f64> {
    v.iter().find(|(n, _)| n == name).map(|(_, x)| *x)
}

/// Read a `.vsp3` model. The bytes must be UTF-8 (OpenVSP writes UTF-8 XML).
pub fn read_vsp3(bytes: &[u8], file: &str) -> Result<Vsp3Model, InputError> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        line_error(
            file,
            line_of(bytes, e.valid_up_to()),
            "expected UTF-8 XML (an OpenVSP .vsp3 file), found bytes that are not UTF-8",
        )
    })?;
    let mut reader = quick_xml::Reader::from_str(text);
    let mut state = Parse {
        file,
        lines: Lines { bytes: text.as_bytes(), pos: 0, line: 1 },
        path: Vec::new(),
        model: Vsp3Model { file: file.into(), version: None, geoms: Vec::new() },
        text_buf: String::new(),
    };
    loop {
        let at = usize::try_from(reader.buffer_position()).unwrap_or(usize::MAX);
        let event = reader.read_event().map_err(|e| {
            let pos = usize::try_from(reader.error_position()).unwrap_or(at);
            line_error(file, line_of(text.as_bytes(), pos), format!("expected well-formed XML (a .vsp3 model): {e}"))
        })?;
        match event {
            Event::Start(e) => state.start(&e, at, false)?,
            Event::Empty(e) => state.start(&e, at, true)?,
            Event::End(_) => state.end(at)?,
            Event::Text(t) => state.text_buf.push_str(&t.xml10_content()),
            Event::GeneralRef(r) => {
                state.text_buf.push('&');
                state.text_buf.push_str(&r.xml10_content());
                state.text_buf.push(';');
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if !state.path.is_empty() {
        return Err(line_error(
            file,
            line_of(text.as_bytes(), text.len()),
            format!("the XML ends inside <{}> (file cut short?)", state.path.join("><")),
        ));
    }
    if state.model.geoms.is_empty() {
        return Err(file_error(
            file,
            "no OpenVSP component found (expected <Vsp_Geometry><Vehicle><Geom>… as OpenVSP writes a .vsp3 model)",
        ));
    }
    Ok(state.model)
}

/// 1-based line of byte `pos`.
fn line_of(bytes: &[u8], pos: usize) -> usize {
    1 + bytes.iter().take(pos).filter(|&&b| b == b'\n').count()
}

/// Line numbers of increasing byte positions, counted once through the text.
struct Lines<'a> {
    bytes: &'a [u8],
    /// The byte position counted up to.
    pos: usize,
    /// Its 1-based line.
    line: usize,
}

impl Lines<'_> {
    /// The line of byte `pos` (at or after the previous one asked for).
    fn at(&mut self, pos: usize) -> usize {
        if pos < self.pos {
            return line_of(self.bytes, pos);
        }
        let end = pos.min(self.bytes.len());
        self.line += self.bytes.get(self.pos..end).map_or(0, |b| b.iter().filter(|&&c| c == b'\n').count());
        self.pos = end;
        self.line
    }
}

/// The state of a read: the element path, and the model so far.
struct Parse<'a> {
    file: &'a str,
    lines: Lines<'a>,
    /// Names of the open elements, outermost first.
    path: Vec<String>,
    model: Vsp3Model,
    /// Character data of the innermost element so far.
    text_buf: String,
}

/// Where an element sits relative to the `<Geom>` that holds it.
enum Slot {
    GeomParm(&'static str),
    SectionParm,
    CurveParm,
    Other,
}

impl Parse<'_> {
    /// The path below `Vsp_Geometry/Vehicle/Geom`, when inside a top-level component.
    fn in_geom(&self) -> Option<&[String]> {
        match self.path.as_slice() {
            [a, b, c, rest @ ..] if a == "Vsp_Geometry" && b == "Vehicle" && c == "Geom" => Some(rest),
            _ => None,
        }
    }

    fn start(&mut self, e: &BytesStart, at: usize, empty: bool) -> Result<(), InputError> {
        let name = e.local_name().as_ref().to_string();
        self.text_buf.clear();
        self.path.push(name);
        let line = self.lines.at(at);
        let rel_owned: Vec<String> = self.in_geom().map(<[String]>::to_vec).unwrap_or_default();
        let rel: Vec<&str> = rel_owned.iter().map(String::as_str).collect();
        let is_geom = self.path.len() == 3 && self.in_geom().is_some();
        if is_geom {
            self.model.geoms.push(Vsp3Geom { line, ..Default::default() });
        } else if rel == ["WingGeom", "XSecSurf", "XSec"] {
            if let Some(g) = self.model.geoms.last_mut() {
                g.sections.push(Vsp3Section { line, ..Default::default() });
            }
        }
        if let Some(value) = self.value_attribute(e, line)? {
            self.store_value(&rel, value);
        }
        if empty {
            self.path.pop();
        }
        Ok(())
    }

    /// The number in a parameter element's `Value` attribute; an error naming the line when it
    /// is not a finite number.
    fn value_attribute(&self, e: &BytesStart, line: usize) -> Result<Option<f64>, InputError> {
        let Some(a) = e.attributes().flatten().find(|a| a.key.local_name().as_ref() == "Value") else {
            return Ok(None);
        };
        let raw = a.value.to_string();
        match raw.trim().parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Some(v)),
            _ => Err(line_error(
                self.file,
                line,
                format!(
                    "expected a number in the Value of <{}>, found '{}'",
                    self.path.last().map(String::as_str).unwrap_or(""),
                    crate::input::text::shorten(&raw, 40)
                ),
            )),
        }
    }

    /// A parameter value at `rel` (the path below its `<Geom>`) into the component or section.
    fn store_value(&mut self, rel: &[&str], value: f64) {
        let slot = match rel {
            ["ParmContainer", "XForm", _] => Slot::GeomParm("XForm"),
            ["ParmContainer", "Sym", _] => Slot::GeomParm("Sym"),
            ["ParmContainer", "WingGeom", _] => Slot::GeomParm("WingGeom"),
            ["WingGeom", "XSecSurf", "XSec", "ParmContainer", "XSec", _] => Slot::SectionParm,
            ["WingGeom", "XSecSurf", "XSec", "XSec", "XSecCurve", "ParmContainer", "XSecCurve", _] => Slot::CurveParm,
            _ => Slot::Other,
        };
        let name = rel.last().map(|s| s.to_string()).unwrap_or_default();
        let Some(g) = self.model.geoms.last_mut() else { return };
        match slot {
            Slot::GeomParm("XForm") => g.xform.push((name, value)),
            Slot::GeomParm("Sym") => g.sym.push((name, value)),
            Slot::GeomParm(_) => g.wing_parms.push((name, value)),
            Slot::SectionParm => {
                if let Some(s) = g.sections.last_mut() {
                    s.parms.push((name, value));
                }
            }
            Slot::CurveParm => {
                if let Some(s) = g.sections.last_mut() {
                    s.curve_parms.push((name, value));
                }
            }
            Slot::Other => {}
        }
    }

    /// The end of the innermost element: its text, where wingbox reads one.
    fn end(&mut self, at: usize) -> Result<(), InputError> {
        let text = quick_xml::escape::unescape(self.text_buf.trim()).map(|c| c.into_owned()).map_err(|e| {
            line_error(self.file, self.lines.at(at), format!("expected text without broken entities: {e}"))
        })?;
        self.text_buf.clear();
        let rel: Vec<String> = self.in_geom().map(<[String]>::to_vec).unwrap_or_default();
        let rel: Vec<&str> = rel.iter().map(String::as_str).collect();
        if self.path.len() == 2
            && self.path.first().is_some_and(|p| p == "Vsp_Geometry")
            && self.path.get(1).is_some_and(|p| p == "Version")
        {
            self.model.version = Some(text.clone());
        }
        if let Some(g) = self.model.geoms.last_mut() {
            match rel.as_slice() {
                ["ParmContainer", "ID"] => g.id = text,
                ["ParmContainer", "Name"] => g.name = text,
                ["GeomBase", "TypeName"] => g.type_name = text,
                ["GeomBase", "ParentID"] => g.parent_id = text,
                ["WingGeom", "XSecSurf", "XSec", "XSec", "XSecCurve", "XSecCurve", "Type"] => {
                    if let Some(s) = g.sections.last_mut() {
                        s.curve_type = text.trim().parse().ok();
                    }
                }
                ["WingGeom", "XSecSurf", "XSec", "XSec", "XSecCurve", "FileAirfoil", "AirfoilName"] => {
                    if let Some(s) = g.sections.last_mut() {
                        s.airfoil_name = Some(text);
                    }
                }
                _ => {}
            }
        }
        self.path.pop();
        Ok(())
    }
}
