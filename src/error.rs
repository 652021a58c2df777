//! Error types shared by every stage: where in the input a problem is, and what the user must fix.
//!
//! Every error that can come from a user's file names the file and, where it applies, the sheet,
//! row and column (or the text line), says what was expected and what was found, and may carry a
//! hint. The binary maps [`Error`] to the exit codes of docs/design.md §7.

use std::fmt;

/// Where a value came from: file, and either a sheet cell/row/column or a text line.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Location {
    /// File name as the user gave it (path relative to the working directory or as typed).
    pub file: String,
    /// Sheet name (workbook sheet or CSV file stem).
    pub sheet: Option<String>,
    /// 1-based row of the sheet.
    pub row: Option<usize>,
    /// 0-based column of the sheet (printed as a letter).
    pub col: Option<usize>,
    /// 1-based line of a text file.
    pub line: Option<usize>,
    /// The header of the cell's column as written (`h_front [m]`), when known.
    pub header: Option<String>,
    /// What the cell's row is, when the row names it (the `Aircraft` parameter `vc`): shown
    /// instead of the header.
    pub row_label: Option<String>,
}

impl Location {
    /// A location naming only a file.
    pub fn file(file: impl Into<String>) -> Self {
        Location { file: file.into(), ..Default::default() }
    }
    /// A location naming a sheet of a file.
    pub fn sheet(file: impl Into<String>, sheet: impl Into<String>) -> Self {
        Location { file: file.into(), sheet: Some(sheet.into()), ..Default::default() }
    }
    /// A cell: 1-based row, 0-based column.
    pub fn cell(file: impl Into<String>, sheet: impl Into<String>, row: usize, col: usize) -> Self {
        Location { file: file.into(), sheet: Some(sheet.into()), row: Some(row), col: Some(col), ..Default::default() }
    }
    /// A line of a text file (1-based).
    pub fn line(file: impl Into<String>, line: usize) -> Self {
        Location { file: file.into(), line: Some(line), ..Default::default() }
    }
    /// The same location with a row (1-based).
    pub fn with_row(mut self, row: usize) -> Self {
        self.row = Some(row);
        self
    }
    /// The same location with a column (0-based).
    pub fn with_col(mut self, col: usize) -> Self {
        self.col = Some(col);
        self
    }
    /// The same location naming its column's header (`h_front [m]`).
    pub fn with_header(mut self, header: impl Into<String>) -> Self {
        self.header = Some(header.into());
        self
    }
    /// The same location naming what its row is (an `Aircraft` parameter's name).
    pub fn with_row_label(mut self, label: impl Into<String>) -> Self {
        self.row_label = Some(label.into());
        self
    }
    /// Whether the file is a CSV file (whose rows are lines, and whose sheet is the file).
    fn is_csv(&self) -> bool {
        std::path::Path::new(&self.file).extension().is_some_and(|e| e.eq_ignore_ascii_case("csv"))
    }
}

/// Spreadsheet column letters for a 0-based index: 0 -> A, 25 -> Z, 26 -> AA.
pub fn column_letters(mut col: usize) -> String {
    let mut s = Vec::new();
    loop {
        s.push(b'A' + (col % 26) as u8);
        if col < 26 {
            break;
        }
        col = col / 26 - 1;
    }
    s.reverse();
    String::from_utf8(s).unwrap_or_default()
}

/// A workbook cell as `Stations!D5 (h_front [m])` (a parameter's as `Aircraft!B13 (vc)`); a
/// cell of a CSV file as `Stations.csv line 5, column h_front [m]` (`Aircraft.csv line 13
/// (vc)`: its rows are the file's lines, its sheet the file); a text line as `file:5`.
impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(line) = self.line {
            return write!(f, ":{line}");
        }
        if self.sheet.is_some() && self.is_csv() {
            let column = |c: usize| self.header.clone().unwrap_or_else(|| format!("{}", c + 1));
            return match (self.row, self.col) {
                (Some(r), Some(_)) if self.row_label.is_some() => {
                    write!(f, " line {r} ({})", self.row_label.as_deref().unwrap_or_default())
                }
                (Some(r), Some(c)) => write!(f, " line {r}, column {}", column(c)),
                (Some(r), None) => write!(f, " line {r}"),
                (None, Some(c)) => write!(f, " column {}", column(c)),
                (None, None) => Ok(()),
            };
        }
        if let Some(sheet) = &self.sheet {
            write!(f, ": {sheet}")?;
            match (self.row, self.col) {
                (Some(r), Some(c)) => write!(f, "!{}{}", column_letters(c), r)?,
                (Some(r), None) => write!(f, " row {r}")?,
                (None, Some(c)) => write!(f, " column {}", column_letters(c))?,
                (None, None) => {}
            }
            if let (Some(h), Some(_)) = (self.row_label.as_ref().or(self.header.as_ref()), self.col) {
                write!(f, " ({h})")?;
            }
        }
        Ok(())
    }
}

/// What an [`InputError`] holds: location, what was expected/found, and an optional hint.
#[derive(Debug, Clone, PartialEq)]
pub struct InputErrorData {
    /// Where the problem is.
    pub location: Location,
    /// What is wrong (expected … found …).
    pub message: String,
    /// How to fix it, when we can guess (e.g. "did you mean 'chord \[m\]'?").
    pub hint: Option<String>,
}

/// A problem in a user's input: location, what was expected/found, and an optional hint. Boxed,
/// so that a `Result` of every reader stays one pointer wide on its error side; its fields are
/// read through [`InputErrorData`] (`e.location`, `e.message`, `e.hint`).
#[derive(Debug, Clone, PartialEq)]
pub struct InputError(Box<InputErrorData>);

impl std::ops::Deref for InputError {
    type Target = InputErrorData;
    fn deref(&self) -> &InputErrorData {
        &self.0
    }
}

impl std::ops::DerefMut for InputError {
    fn deref_mut(&mut self) -> &mut InputErrorData {
        &mut self.0
    }
}

impl InputError {
    /// A new error at `location`.
    pub fn new(location: Location, message: impl Into<String>) -> Self {
        InputError(Box::new(InputErrorData { location, message: message.into(), hint: None }))
    }
    /// The same error with a hint.
    pub fn with_hint(mut self, hint: impl Into<String>) -> Self {
        self.hint = Some(hint.into());
        self
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.location, self.message)?;
        if let Some(h) = &self.hint {
            write!(f, " ({h})")?;
        }
        Ok(())
    }
}

impl std::error::Error for InputError {}

/// Every error wingbox reports. The binary maps each to an exit code.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Bad input data (exit code 1).
    #[error("{0}")]
    Input(#[from] InputError),
    /// Several input problems found together (exit code 1).
    #[error("{}", .0.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("\n"))]
    InputMany(Vec<InputError>),
    /// A command-line usage problem (exit code 1).
    #[error("{0}")]
    Usage(String),
    /// Reading a file failed at the operating-system level (exit code 1).
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The OS error.
        #[source]
        source: std::io::Error,
    },
    /// The model read correctly but cannot be analysed as given (exit code 1).
    #[error("{0}")]
    Model(String),
    /// Writing an output failed (exit code 1).
    #[error("{path}: cannot write output: {message}")]
    Output {
        /// The output file.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// The flight envelope cannot be built from the model (exit code 1).
    #[error("flight envelope: {0}")]
    Envelope(#[from] crate::envelope::EnvelopeError),
    /// The tuned discrete gust cannot be found (exit code 1).
    #[error("tuned discrete gust: {0}")]
    TunedGust(crate::envelope::tuned_gust::TunedGustError),
    /// The structure stage (section stiffness, beam model, deflection) failed (exit code 1).
    #[error("{context}: {source}")]
    Structure {
        /// The step that failed (e.g. "beam model", "static deflection").
        context: &'static str,
        /// Why.
        #[source]
        source: StructureError,
    },
    /// Method `baruna-thesis` cannot compute the thesis sheet from its inputs (exit code 1).
    #[error("method baruna-thesis: {0}")]
    Legacy(#[from] crate::model::legacy::LegacyError),
}

/// Why the structure stage failed: a section's stiffness or the beam finite-element model.
#[derive(Debug, thiserror::Error)]
pub enum StructureError {
    /// A section stiffness is not finite or not positive.
    #[error(transparent)]
    Stiffness(#[from] crate::sizing::stiffness::StiffnessError),
    /// The beam model or its solution failed.
    #[error(transparent)]
    Beam(#[from] crate::beam::BeamError),
}

/// Names listed in a message: at most 10, then "… and N more" (a list of 10 000 mass cases
/// or 1 000 sheets would run to tens of thousands of characters on one line).
pub fn cut_list<S: AsRef<str>>(items: &[S]) -> String {
    const SHOWN: usize = 10;
    let mut s = items.iter().take(SHOWN).map(|i| i.as_ref()).collect::<Vec<_>>().join(", ");
    if items.len() > SHOWN {
        s.push_str(&format!(" … and {} more", items.len() - SHOWN));
    }
    s
}

/// Result with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn column_letters_follow_spreadsheet_convention() {
        assert_eq!(column_letters(0), "A");
        assert_eq!(column_letters(2), "C");
        assert_eq!(column_letters(25), "Z");
        assert_eq!(column_letters(26), "AA");
        assert_eq!(column_letters(27), "AB");
        assert_eq!(column_letters(51), "AZ");
        assert_eq!(column_letters(52), "BA");
        assert_eq!(column_letters(701), "ZZ");
        assert_eq!(column_letters(702), "AAA");
    }

    #[test]
    fn long_lists_are_cut() {
        let names: Vec<String> = (0..10_000).map(|i| format!("case{i}")).collect();
        let s = cut_list(&names);
        assert_eq!(s, "case0, case1, case2, case3, case4, case5, case6, case7, case8, case9 … and 9990 more");
        assert_eq!(cut_list(&["a", "b"]), "a, b");
    }

    #[test]
    fn location_prints_like_a_spreadsheet_reference() {
        let l = Location::cell("baruna.xlsx", "Stations", 14, 2);
        let e = InputError::new(l, "expected a number in 'chord [m]', found \"6,35\"");
        assert_eq!(e.to_string(), "baruna.xlsx: Stations!C14: expected a number in 'chord [m]', found \"6,35\"");
        assert_eq!(Location::line("wing.lod", 12).to_string(), "wing.lod:12");
        assert_eq!(Location::sheet("a.xlsx", "Fuel").to_string(), "a.xlsx: Fuel");
    }
}
