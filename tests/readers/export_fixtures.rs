//! Export files built for the tests from their writers' documented formats, where no real file
//! is in the repository (issue 20): an OnShape BOM (CSV and XLSX, the default columns of
//! OnShape's "Bill of Materials" help page: Item, Quantity, Part number, Name, Description,
//! Material, Mass, and three custom position properties), OnShape mass-properties JSON (the
//! `bodies { mass, centroid, inertia, … }` schema of `PartStudios/getMassProperties`), and an
//! OpenVSP Mass Properties report of the Boeing 777-9 model's components (the layout of
//! `Results::WriteMassProp`, OpenVSP 3.50.5). The numbers are made up, round, and summed by hand
//! in the tests that use them.

/// A whole-aircraft BOM of the Hershey wing (both wings' parts): wing structure 2·412.5 +
/// 2·305 + 32·12.5 + 2·820 + 2·790 = 5055 kg (2527.5 per wing), an engine each side at
/// y = ±8 m, a fuselage on the centreline.
pub const BOM_CSV: &str = "Item,Quantity,Part number,Name,Description,Material,Mass,x [m],y [m],z [m]
1,2,P-001,Front spar,Wing front spar,Aluminum 2024-T3,412.5 kg,,,
2,2,P-002,Rear spar,Wing rear spar,Aluminum 2024-T3,305.0 kg,,,
3,32,P-003,Rib,Wing rib,Aluminum 2024-T3,12.5 kg,,,
4,2,P-004,Upper skin,Wing upper cover,Aluminum 2024-T3,820 kg,,,
5,2,P-005,Lower skin,Wing lower cover,Aluminum 2024-T3,790 kg,,,
6,1,E-001,Engine starboard,Turbofan,Steel,1850 kg,2.0,8.0,-1.0
7,1,E-002,Engine port,Turbofan,Steel,1850 kg,2.0,-8.0,-1.0
8,1,F-001,Fuselage,Fuselage,Aluminum 2024-T3,5000 kg,10,0,0
";

/// Σ quantity × mass of [`BOM_CSV`] by hand: 5055 + 2·1850 + 5000.
pub const BOM_TOTAL_KG: f64 = 13_755.0;

/// Half the wing structure of [`BOM_CSV`].
pub const BOM_WING_HALF_KG: f64 = 2_527.5;

/// The same BOM as an XLSX workbook (one sheet `BOM`, masses as text with their unit as
/// OnShape writes them, the other cells numbers).
pub fn bom_xlsx() -> Vec<u8> {
    use rust_xlsxwriter::{DocProperties, ExcelDateTime, Workbook};
    let mut wb = Workbook::new();
    let when = ExcelDateTime::from_ymd(2026, 1, 1).unwrap();
    wb.set_properties(&DocProperties::new().set_creation_datetime(&when));
    let ws = wb.add_worksheet().set_name("BOM").unwrap();
    for (r, line) in BOM_CSV.lines().enumerate() {
        for (c, cell) in line.split(',').enumerate() {
            let (r, c) = (r as u32, c as u16);
            match cell.parse::<f64>() {
                Ok(v) if r > 0 => ws.write_number(r, c, v).unwrap(),
                _ if !cell.is_empty() => ws.write_string(r, c, cell).unwrap(),
                _ => ws,
            };
        }
    }
    wb.save_to_buffer().unwrap()
}

/// A structured BOM: assembly `1 Wing box` (×2) of `1.1 Spar` (×2 per box, 100 kg) and `1.2
/// Rib` (×10 per box, 5 kg); a `2 Pylon` (×1, 40 kg). Leaves: 2·2·100 + 2·10·5 + 40 = 540 kg.
pub const STRUCTURED_BOM_CSV: &str = "Item,Quantity,Name,Material,Mass
1,2,Wing box,,460 kg
1.1,2,Spar,Aluminum,100 kg
1.2,10,Rib,Aluminum,5 kg
2,1,Pylon,Steel,40 kg
";

/// OnShape mass properties in a CAD frame with x forward, y up, z starboard (so the aircraft's
/// x = CAD −x, y = CAD +z, z = CAD +y): a nacelle at CAD (−2.5, −1.2, 8.0) m, a rib at
/// CAD (−1.0, 0.0, 3.0) m and its mirror at z = −3.0, and the `-all-` total 120 + 6 + 6.
pub const MASS_JSON: &str = r#"{
  "bodies": {
    "-all-": {"mass": [132.0, 131.9, 132.1], "centroid": [0,0,0, 0,0,0, 0,0,0], "inertia": [0,0,0,0,0,0,0,0,0], "hasMass": true},
    "JHD": {"name": "Nacelle", "mass": [120.0, 119.8, 120.2], "volume": [0.05, 0.05, 0.05],
            "centroid": [-2.5, -1.2, 8.0, -2.5, -1.2, 8.0, -2.5, -1.2, 8.0],
            "inertia": [10.0, 0.0, 0.0, 0.0, 30.0, 0.0, 0.0, 0.0, 20.0, 0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,0,0],
            "hasMass": true, "massMissingCount": 0},
    "JKD": {"name": "Rib 3", "mass": [6.0, 6.0, 6.0], "centroid": [-1.0, 0.0, 3.0, 0,0,0, 0,0,0],
            "inertia": [0.1, 0.0, 0.0, 0.0, 0.2, 0.0, 0.0, 0.0, 0.3], "hasMass": true},
    "JLD": {"name": "Rib 3 (mirror)", "mass": [6.0, 6.0, 6.0], "centroid": [-1.0, 0.0, -3.0, 0,0,0, 0,0,0],
            "inertia": [0.1, 0.0, 0.0, 0.0, 0.2, 0.0, 0.0, 0.0, 0.3], "hasMass": true}
  },
  "microversionId": "a1b2c3"
}"#;

/// One row of a Mass Properties table (`%s` and 11 × `%.15e`, tab-separated).
fn mass_row(name: &str, v: [f64; 11]) -> String {
    let mut s = name.to_string();
    for x in v {
        s += &format!("\t{x:.15e}");
    }
    s + "\n"
}

/// A Mass Properties report of the 777-9 model: `Wing` (36 000 both halves, listed once per
/// mirrored copy, CG on the centreline), `engine` (17 000 for the pair, likewise), `fuselage`
/// (90 000). Totals 143 000.
pub fn massprops_777() -> String {
    let head = "Name\tMass\tcgX\tcgY\tcgZ\tIxx\tIyy\tIzz\tIxy\tIxz\tIyz\tVolume\n";
    let wing = [36000.0, 31.0, 0.0, -1.5, 4.0e6, 1.0e6, 5.0e6, 0.0, 1.0e3, 0.0, 60.0];
    let engine = [17000.0, 28.0, 0.0, -2.86032, 9.0e5, 2.0e5, 1.1e6, 0.0, 0.0, 0.0, 30.0];
    let fuselage = [90000.0, 35.0, 0.0, -0.5, 3.0e6, 4.0e7, 4.0e7, 0.0, 0.0, 0.0, 900.0];
    let totals = [143000.0, 33.0, 0.0, -0.9, 1.0e7, 5.0e7, 5.0e7, 0.0, 0.0, 0.0, 1020.0];
    let mut s = String::from("...Mass Properties...\n5 Num Comps\n5 Total Num Meshes\n30000 Total Num Tris\n\n");
    s += &format!("{:.15e}             Total Mass\n", 143000.0);
    s += &format!("{:.15e} {:.15e} {:.15e}       Center of Gravity\n", 33.0, 0.0, -0.9);
    s += &format!("{:.15e} {:.15e} {:.15e}       Ixx, Iyy, Izz\n", 1.0e7, 5.0e7, 5.0e7);
    s += &format!("{:.15e} {:.15e} {:.15e}       Ixy, Ixz, Iyz\n", 0.0, 0.0, 0.0);
    s += &format!("{:.15e}             Volume\n\n", 1020.0);
    s += head;
    s += &mass_row("Wing", wing);
    s += &mass_row("Wing", wing);
    s += &mass_row("engine", engine);
    s += &mass_row("engine", engine);
    s += &mass_row("fuselage", fuselage);
    s += head;
    s += &mass_row("Totals", totals);
    s += "\n...Filling Mass Properties (Volume Only -- No Shell or Point Mass)...\n1 Num Slice\n\n";
    s
}
