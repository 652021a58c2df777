//! Where a model's values came from — the input file, the file of each sheet, the cell of each
//! `Aircraft` parameter, the column of each `Stations` key — so that a check run on the model
//! (long after the cells were read) still names the cell to fix.

use std::collections::BTreeMap;

use crate::error::Location;

/// Where the model came from, for error locations: the input as named, the file of the
/// `Stations` sheet (the workbook, or `Stations.csv` of a folder), and the cells of the
/// `Aircraft` parameters. [`Default`] names nothing (a model built in code).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Origin {
    /// The input file or folder as the user named it.
    pub file: String,
    /// The file holding the `Stations` sheet.
    pub stations_file: String,
    /// The file holding the `Aircraft` sheet.
    pub aircraft_file: String,
    /// Value cell of each `Aircraft` parameter that was given (lower-case name).
    pub parameters: BTreeMap<String, Location>,
    /// 0-based sheet column of each `Stations` column key (`chord`, `h_front`, …).
    pub stations_columns: BTreeMap<String, usize>,
    /// The header of each `Stations` column as written (`h_front [m]`), by sheet column.
    pub stations_headers: BTreeMap<usize, String>,
}

impl Origin {
    fn file_or_model(f: &str) -> String {
        if f.is_empty() {
            "model".to_string()
        } else {
            f.to_string()
        }
    }
    /// Location of parameter `name` (its value cell when known, else the Aircraft sheet).
    pub fn parameter(&self, name: &str) -> Location {
        self.parameters
            .get(name)
            .cloned()
            .unwrap_or_else(|| Location::sheet(Self::file_or_model(&self.aircraft_file), "Aircraft"))
    }
    /// Location of the `Stations` row `row` (0 = a generated station: the sheet only).
    pub fn station_row(&self, row: usize) -> Location {
        let loc = Location::sheet(Self::file_or_model(&self.stations_file), "Stations");
        if row > 0 {
            loc.with_row(row)
        } else {
            loc
        }
    }
    /// The cell of column `key` in `Stations` row `row` (the row only when the column is
    /// unknown, e.g. a depth derived from `t_c`).
    pub fn station_cell(&self, row: usize, key: &str) -> Location {
        let loc = self.station_row(row);
        // depths derived from t_c (or an airfoil) point at the column they came from
        let col = self.stations_columns.get(key).or_else(|| match key {
            "h_front" | "h_rear" => self.stations_columns.get("t_c").or_else(|| self.stations_columns.get("airfoil")),
            _ => None,
        });
        match col {
            Some(&c) if row > 0 => match self.stations_headers.get(&c) {
                Some(h) => loc.with_col(c).with_header(h),
                None => loc.with_col(c),
            },
            _ => loc,
        }
    }
    /// Location of a whole sheet of the input.
    pub fn sheet(&self, sheet: &str) -> Location {
        Location::sheet(Self::file_or_model(&self.file), sheet)
    }
}
