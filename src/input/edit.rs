//! Writing `Aircraft` parameter values into the cells of an input's `Aircraft` sheet, so that the
//! changed model is built and checked by the reader itself ([`crate::input::model_from_sheets`]):
//! the checks, units, defaults and error messages are those of a workbook holding the values.
//! `wingbox sweep` varies parameters this way, and so does the Python binding when a parameter
//! is set.
//!
//! ```
//! use wingbox::input::edit::ParameterSheet;
//! use wingbox::input::table::Cell;
//! let bundle = wingbox::read_input("aircraft/baruna.xlsx".as_ref()).unwrap();
//! let mut sheets = bundle.sheets.clone();
//! let sheet = ParameterSheet::find(&sheets, &["rib_pitch"]).unwrap();
//! sheets.replace_grid(sheet.name(), sheet.with_cells(&[(0, Cell::Number(0.55))]));
//! let base_dir = wingbox::input::aircraft::base_dir("aircraft/baruna.xlsx".as_ref());
//! let ac = wingbox::input::model_from_sheets(&sheets, "baruna", &base_dir).unwrap();
//! assert_eq!(ac.stiffening.rib_pitch_m, 0.55);
//! ```

use crate::input::table::{normalise_key, split_header, Cell};
use crate::input::SheetSet;

/// The `Aircraft` sheet as cells, with where the value of each of some parameters goes.
#[derive(Debug, Clone)]
pub struct ParameterSheet {
    /// Sheet name as in the input.
    name: String,
    grid: Vec<Vec<Cell>>,
    parameter_col: usize,
    value_col: usize,
    unit_col: Option<usize>,
    /// The parameters, as the catalogue names them.
    keys: Vec<String>,
    /// Row of each parameter (None: not in the sheet, a row is added).
    rows: Vec<Option<usize>>,
    /// Where added rows go: after the last row of the table.
    insert_at: usize,
}

impl ParameterSheet {
    /// The `Aircraft` sheet of `sheets` and the rows of the parameters `keys` (catalogue names,
    /// lower case). The message says why the sheet cannot take values (no such sheet, an empty
    /// sheet, no `parameter` or `value` column).
    pub fn find(sheets: &SheetSet, keys: &[&str]) -> Result<ParameterSheet, String> {
        let (name, grid) = sheets
            .raw()
            .find(|(n, ..)| n.eq_ignore_ascii_case("Aircraft"))
            .map(|(n, _, _, g)| (n.to_string(), g.to_vec()))
            .ok_or_else(|| format!("{}: missing sheet 'Aircraft'", sheets.display_name))?;
        let blank = |r: &Vec<Cell>| r.iter().all(Cell::is_blank);
        let header = grid.iter().position(|r| !blank(r)).ok_or_else(|| "the Aircraft sheet is empty".to_string())?;
        let col = |key: &str| grid[header].iter().position(|c| c.as_text().is_some_and(|t| split_header(&t).0 == key));
        let (Some(parameter_col), Some(value_col)) = (col("parameter"), col("value")) else {
            return Err("the Aircraft sheet needs 'parameter' and 'value' columns".into());
        };
        let unit_col = col("unit");
        let mut end = header + 1;
        while end < grid.len() && !blank(&grid[end]) {
            end += 1;
        }
        let rows = keys
            .iter()
            .map(|key| {
                (header + 1..end).find(|&r| {
                    grid[r]
                        .get(parameter_col)
                        .and_then(Cell::as_text)
                        .is_some_and(|t| normalise_key(&t).replace(' ', "_") == *key)
                })
            })
            .collect();
        let keys = keys.iter().map(|k| k.to_string()).collect();
        Ok(ParameterSheet { name, grid, parameter_col, value_col, unit_col, keys, rows, insert_at: end })
    }

    /// The sheet's name as in the input (for [`SheetSet::replace_grid`]).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The value cell of parameter `i` (index into the keys of [`ParameterSheet::find`]) as the
    /// input has it, None when the sheet has no row for it.
    pub fn value_cell(&self, i: usize) -> Option<&Cell> {
        self.rows.get(i).copied().flatten().map(|r| self.grid[r].get(self.value_col).unwrap_or(&Cell::Empty))
    }

    /// The sheet's cells with the values `(parameter index, cell)` written in: each into the
    /// value cell of its parameter's row (a row added after the table for a parameter the
    /// sheet does not have), its unit cell cleared, so a number is read as SI and text as given.
    pub fn with_cells(&self, values: &[(usize, Cell)]) -> Vec<Vec<Cell>> {
        let mut grid = self.grid.clone();
        let width = self.parameter_col.max(self.value_col).max(self.unit_col.unwrap_or(0)) + 1;
        let mut added: Vec<(usize, Vec<Cell>)> = Vec::new();
        for (i, cell) in values {
            let row: &mut Vec<Cell> = match self.rows[*i] {
                Some(r) => &mut grid[r],
                None => {
                    let at = match added.iter().position(|(k, _)| k == i) {
                        Some(at) => at,
                        None => {
                            let mut r = vec![Cell::Empty; width];
                            r[self.parameter_col] = Cell::Text(self.keys[*i].clone());
                            added.push((*i, r));
                            added.len() - 1
                        }
                    };
                    &mut added[at].1
                }
            };
            if row.len() < width {
                row.resize(width, Cell::Empty);
            }
            row[self.value_col] = cell.clone();
            if let Some(u) = self.unit_col {
                row[u] = Cell::Empty;
            }
        }
        for (k, (_, r)) in added.into_iter().enumerate() {
            grid.insert(self.insert_at + k, r);
        }
        grid
    }
}
