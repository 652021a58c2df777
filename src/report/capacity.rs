//! How big the outputs of a run will be, estimated from the input before anything is computed,
//! against what an output can hold: Excel's rows per sheet, a size per file. A run that would
//! exceed one is refused with the numbers, instead of failing after minutes and gigabytes
//! (docs/design.md §7, "Resources").
//!
//! The byte estimates are upper bounds measured on the bundled aircraft (the tests of this
//! module and `tests/outputs/robustness_resources.rs` check them against written files).

/// Rows of an Excel worksheet (Microsoft, "Excel specifications and limits": 1 048 576 rows
/// by 16 384 columns).
pub const MAX_SHEET_ROWS: usize = 1_048_576;

/// Columns of an Excel worksheet.
pub const MAX_SHEET_COLUMNS: usize = 16_384;

/// The most V-n diagrams (mass cases × altitudes) whose chart data fit the columns of the
/// workbook's `V-n` sheet (a block of columns per diagram).
pub fn vn_sheet_max_diagrams() -> usize {
    MAX_SHEET_COLUMNS / crate::report::vn_sheet::CHART_DATA_COLUMNS as usize
}

/// Largest output file wingbox writes \[bytes\] (1 GiB, the limit of an input file,
/// `input::sheets::MAX_INPUT_BYTES`: what wingbox writes it can read back).
pub const MAX_OUTPUT_BYTES: u64 = 1 << 30;

/// Largest SVG drawing \[bytes\] (32 MiB: browsers and editors slow to a crawl well before).
pub const MAX_SVG_BYTES: u64 = 32 << 20;

/// Bytes of one V-n diagram of `wingbox vn` (measured: 101 kB for Baruna-1, 93 kB for the
/// MALE UAV; 128 kB bounds them).
pub const VN_DIAGRAM_BYTES: u64 = 128 << 10;

/// Bytes of one tuned-gust study of `wingbox gust` (measured: 84 kB for Baruna-1, 87 kB for
/// the MALE UAV; 128 kB bounds them).
pub const GUST_STUDY_BYTES: u64 = 128 << 10;

/// Bytes of the JSON per load value (one of V, M, T of a case at a station, pretty-printed at
/// depth 4: about 25 bytes measured on Baruna-1), per station (stations, envelope, sizing,
/// stiffness arrays: 5 kB measured), per case and per V-n diagram.
const JSON_BYTES_PER_LOAD: u64 = 32;
const JSON_BYTES_PER_STATION: u64 = 8 << 10;
const JSON_BYTES_PER_CASE: u64 = 512;
const JSON_BYTES_FIXED: u64 = 256 << 10;

/// The most load cases whose `Loads` sheet (a header row, then a row per case and station)
/// fits in [`MAX_SHEET_ROWS`].
pub fn loads_sheet_max_cases(stations: usize) -> usize {
    (MAX_SHEET_ROWS - 1) / stations.max(1)
}

/// An upper bound of the size of the JSON document of a run with `cases` load cases on
/// `stations` stations \[bytes\].
pub fn json_bytes(cases: usize, stations: usize) -> u64 {
    let (c, n) = (cases as u64, stations as u64);
    JSON_BYTES_FIXED + n * JSON_BYTES_PER_STATION + c * JSON_BYTES_PER_CASE + 3 * c * n * JSON_BYTES_PER_LOAD
}

/// The most load cases whose JSON ([`json_bytes`]) stays within [`MAX_OUTPUT_BYTES`].
pub fn json_max_cases(stations: usize) -> usize {
    let n = stations as u64;
    let room = MAX_OUTPUT_BYTES.saturating_sub(JSON_BYTES_FIXED + n * JSON_BYTES_PER_STATION);
    (room / (JSON_BYTES_PER_CASE + 3 * n * JSON_BYTES_PER_LOAD)) as usize
}

/// Refuse an SVG of `count` panels (`what`, e.g. "V-n diagrams (2 mass cases × 100
/// altitudes)") of `per_panel` bytes each when it would exceed [`MAX_SVG_BYTES`]; the message
/// names the counts and the sizes.
pub fn check_svg(what: &str, count: usize, per_panel: u64) -> Result<(), String> {
    let bytes = count as u64 * per_panel;
    if bytes <= MAX_SVG_BYTES {
        return Ok(());
    }
    let most = MAX_SVG_BYTES / per_panel;
    Err(format!(
        "{count} {what} would make an SVG of about {} MB; wingbox draws SVGs of up to {} MB ({most} panels): \
         give fewer mass cases or altitudes",
        bytes.div_ceil(1 << 20),
        MAX_SVG_BYTES >> 20
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_are_what_they_say() {
        // 40 stations: 26 214 cases fill 1 + 26 214·40 = 1 048 561 rows; one more would not fit
        let most = loads_sheet_max_cases(40);
        assert_eq!(most, 26_214);
        let rows = |cases: usize| 1 + cases * 40;
        assert!(rows(most) <= MAX_SHEET_ROWS && rows(most + 1) > MAX_SHEET_ROWS);
        let c = json_max_cases(1_000);
        assert!(json_bytes(c, 1_000) <= MAX_OUTPUT_BYTES && json_bytes(c + 1, 1_000) > MAX_OUTPUT_BYTES);
        assert!(check_svg("V-n diagrams", 256, VN_DIAGRAM_BYTES).is_ok());
        assert_eq!(vn_sheet_max_diagrams(), 1365);
        let e = check_svg("V-n diagrams (20 mass cases × 100 altitudes)", 2_000, VN_DIAGRAM_BYTES).unwrap_err();
        assert_eq!(
            e,
            "2000 V-n diagrams (20 mass cases × 100 altitudes) would make an SVG of about 250 MB; wingbox draws SVGs of \
             up to 32 MB (256 panels): give fewer mass cases or altitudes"
        );
    }
}
