//! Text exports of the condensed beam ([`BeamModel`]): CSV tables and NASTRAN bulk data.
//! Every function returns a `String`; writing files is the caller's job.
//!
//! # NASTRAN format
//!
//! Large-field fixed format (MSC Nastran Quick Reference Guide, "Bulk Data Entry formats"):
//! the entry name with a `*` in columns 1–8, then four 16-column fields per line; each
//! continuation line starts with `*` in columns 1–8 (no continuation markers in field 10, which
//! NASTRAN and pyNastran accept for consecutive lines). Large field keeps 9 significant digits
//! (small-field keeps 4–5, and free-field entries are reduced to small-field precision by
//! NASTRAN), so the exported EI, GJ, EA and masses round-trip to 1e-9.
//! Units are SI throughout (N, m, kg, s): the deck is consistent as it stands.
//!
//! # Model
//!
//! * `GRID` i+1 at (x_ref, y, 0) of node i: the nodes lie on the reference axis.
//! * `CBAR` e+1 from GRID e+1 to e+2, orientation vector v = (0, 0, 1): element y axis up, so
//!   plane 1 is the flapwise plane and `I1` is the flapwise moment of inertia.
//! * `PBAR` e+1 per element with the element-mean properties (the same stiffness as the Rust
//!   beam elements, `beam/element.rs`). One `MAT1` (id 1) with the reference moduli
//!   E_ref, G_ref of [`NastranOptions`] and ρ = 0, and modulus-weighted section properties
//!   A = EA/E_ref, I1 = EI/E_ref, I2 = EI_edge/E_ref, J = GJ/G_ref, so that E·A, E·I1 and
//!   G·J reproduce EA, EI and GJ exactly. NU is left blank (NASTRAN derives it from E and G).
//!   K1, K2 blank: no transverse shear flexibility (Euler–Bernoulli, as the Rust elements).
//! * Mass only on `CONM2`s (the beams are massless, so stiffness and mass stay separate, as in
//!   the DLR FERMAT condensed model): one per node with mass carrying the distributed mass
//!   lumped by [`BeamModel::lumped_masses`], offset X1 = cg aft of the axis, I22 = its pitch
//!   inertia about its cg; one per point mass at its nearest GRID, offset from it to the mass's
//!   true cg (x_ref(y_p) + e − x_ref,GRID, Δy, 0), and I22. For an unswept reference axis this is
//!   the Rust [`MassFormulation::Lumped`](crate::beam::MassFormulation) model; hat lumping keeps
//!   the mass, its first moments about x and y and its pitch inertia about the axis exactly.
//! * `SPC1` set [`NastranOptions::spc_set_id`]: 123456 at the root GRID. When the model has no
//!   edgewise stiffness, the edgewise DOFs 1 and 6 of every other GRID are constrained too and
//!   I2 = I1 is written only to keep PBAR valid (I1·I2 > 0); the in-plane response is then not
//!   modelled.
//!
//! IDs: GRID 1..n, CBAR/PBAR 1..n−1, MAT1 1, CONM2 from n upward (element IDs are unique
//! across CBAR and CONM2).

use crate::beam::{BeamError, BeamModel};

/// Reference moduli and set numbers of the NASTRAN export.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NastranOptions {
    /// E of the single MAT1 \[Pa\]; PBAR areas and inertias are EA/E_ref and EI/E_ref.
    pub e_ref_pa: f64,
    /// G of the MAT1 \[Pa\]; PBAR J = GJ/G_ref.
    pub g_ref_pa: f64,
    /// SPC1 set id (select it with `SPC = id` in case control).
    pub spc_set_id: u32,
}

impl Default for NastranOptions {
    /// AL2024-T3 of the built-in library: E = 73.1 GPa, G = E/(2(1 + 0.33)); SPC set 1.
    fn default() -> Self {
        NastranOptions { e_ref_pa: 73.1e9, g_ref_pa: 73.1e9 / 2.66, spc_set_id: 1 }
    }
}

/// The table as CSV, every text cell guarded against formula injection (`csv_safe`: a point
/// mass named `=…` is text to a spreadsheet).
fn csv_string(header: &[&str], rows: Vec<Vec<String>>) -> Result<String, BeamError> {
    let mut out = crate::report::csv_safe::record(header);
    for r in rows {
        out.push_str(&crate::report::csv_safe::record(&r));
    }
    Ok(out)
}

/// The per-node beam table as CSV, header `key [unit]` (docs/design.md §7), one row per node:
/// `node, y \[m\], x_ref \[m\], ei [N m2], ei_edge [N m2], gj [N m2], ea \[N\], mass [kg/m],
/// x_cg_offset \[m\], torsional_inertia [kg m2/m]` (`ei_edge` empty when not modelled). Numbers
/// are written in Rust's shortest round-trip form.
pub fn beam_csv(model: &BeamModel) -> Result<String, BeamError> {
    model.validate()?;
    let header = [
        "node",
        "y [m]",
        "x_ref [m]",
        "ei [N m2]",
        "ei_edge [N m2]",
        "gj [N m2]",
        "ea [N]",
        "mass [kg/m]",
        "x_cg_offset [m]",
        "torsional_inertia [kg m2/m]",
    ];
    let rows = (0..model.n_nodes())
        .map(|i| {
            vec![
                (i + 1).to_string(),
                model.y_m[i].to_string(),
                model.x_ref_m[i].to_string(),
                model.ei_nm2[i].to_string(),
                model.ei_edge_nm2.get(i).map(|v| v.to_string()).unwrap_or_default(),
                model.gj_nm2[i].to_string(),
                model.ea_n[i].to_string(),
                model.mass_kg_per_m[i].to_string(),
                model.x_cg_offset_m[i].to_string(),
                model.torsional_inertia_kgm2_per_m[i].to_string(),
            ]
        })
        .collect();
    csv_string(&header, rows)
}

/// The point masses as CSV: `name, y \[m\], x_offset \[m\], mass \[kg\], pitch_inertia [kg m2]`.
pub fn point_masses_csv(model: &BeamModel) -> Result<String, BeamError> {
    model.validate()?;
    let header = ["name", "y [m]", "x_offset [m]", "mass [kg]", "pitch_inertia [kg m2]"];
    let rows = model
        .point_masses
        .iter()
        .map(|p| {
            vec![
                p.name.clone(),
                p.y_m.to_string(),
                p.x_offset_m.to_string(),
                p.mass_kg.to_string(),
                p.pitch_inertia_kgm2.to_string(),
            ]
        })
        .collect();
    csv_string(&header, rows)
}

/// One field of a bulk data entry.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Field {
    Int(u64),
    Real(f64),
    Blank,
}

/// A real number in at most 16 characters with a decimal point and an explicit exponent,
/// 9 significant digits: `7.31E+10`, `-1.5E-03`, `0.0`.
fn real16(v: f64) -> String {
    if v == 0.0 {
        return "0.0".to_string();
    }
    let s = format!("{v:.8e}");
    let (mantissa, exponent) = match s.split_once('e') {
        Some(parts) => parts,
        None => return s,
    };
    let exponent: i32 = match exponent.parse() {
        Ok(x) => x,
        Err(_) => return s,
    };
    let mut mantissa = mantissa.trim_end_matches('0').to_string();
    if mantissa.ends_with('.') {
        mantissa.push('0');
    }
    let sign = if exponent < 0 { '-' } else { '+' };
    format!("{mantissa}E{sign}{:02}", exponent.abs())
}

/// Append one large-field entry: `NAME*` in columns 1–8, four 16-column right-justified
/// fields per line, continuation lines `*` in columns 1–8; trailing blanks trimmed.
fn large_field_entry(out: &mut String, name: &str, fields: &[Field]) {
    let mut last = fields.len();
    while last > 0 && fields[last - 1] == Field::Blank {
        last -= 1;
    }
    let fields = &fields[..last];
    let chunks: Vec<&[Field]> = if fields.is_empty() { vec![&[]] } else { fields.chunks(4).collect() };
    for (line_no, chunk) in chunks.iter().enumerate() {
        let mut line = if line_no == 0 { format!("{:<8}", format!("{name}*")) } else { format!("{:<8}", "*") };
        for f in chunk.iter() {
            let text = match f {
                Field::Int(i) => i.to_string(),
                Field::Real(r) => real16(*r),
                Field::Blank => String::new(),
            };
            line.push_str(&format!("{text:>16}"));
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
}

fn check_options(opts: &NastranOptions) -> Result<(), BeamError> {
    for (name, value) in [("e_ref_pa", opts.e_ref_pa), ("g_ref_pa", opts.g_ref_pa)] {
        if !(value.is_finite() && value > 0.0) {
            return Err(BeamError::BadParameter { name, value, expected: "a positive, finite modulus" });
        }
    }
    if opts.spc_set_id == 0 {
        return Err(BeamError::BadParameter { name: "spc_set_id", value: 0.0, expected: "a positive set id" });
    }
    Ok(())
}

/// The condensed beam as NASTRAN bulk data entries (no `BEGIN BULK`/`ENDDATA`), in the
/// large-field format and with the model of the module documentation.
pub fn nastran_bulk_data(model: &BeamModel, opts: &NastranOptions) -> Result<String, BeamError> {
    use Field::{Blank, Int, Real};
    model.validate()?;
    check_options(opts)?;
    let n = model.n_nodes();
    let n_el = model.n_elements();
    let has_edge = !model.ei_edge_nm2.is_empty();
    let mut out = String::new();
    for line in [
        "$ wingbox condensed beam of the half wing",
        "$ units SI: N, m, kg, s; large-field format",
        "$ DOFs: T3 = w (up), R1 = dw/dy, R2 = twist (nose-up)",
        "$ root GRID 1 clamped by SPC1",
        "$ MAT1 1 holds E_ref and G_ref; PBAR properties are",
        "$ A = EA/E_ref, I1 = EI/E_ref, I2 = EI_edge/E_ref, J = GJ/G_ref",
        "$ bars are massless; all mass is on CONM2: the distributed",
        "$ mass lumped at the GRIDs, point masses at the nearest GRID",
    ] {
        out.push_str(line);
        out.push('\n');
    }
    if !has_edge {
        out.push_str("$ edgewise stiffness not modelled: DOFs 1 and 6 are\n");
        out.push_str("$ constrained at every GRID, I2 = I1 is a placeholder\n");
    }

    out.push_str("$ material\n");
    large_field_entry(&mut out, "MAT1", &[Int(1), Real(opts.e_ref_pa), Real(opts.g_ref_pa), Blank, Real(0.0)]);

    out.push_str("$ nodes on the reference axis\n");
    for i in 0..n {
        large_field_entry(
            &mut out,
            "GRID",
            &[Int(i as u64 + 1), Blank, Real(model.x_ref_m[i]), Real(model.y_m[i]), Real(0.0)],
        );
    }

    out.push_str("$ beam elements, element-mean properties\n");
    for e in 0..n_el {
        let mean = |v: &[f64]| 0.5 * (v[e] + v[e + 1]);
        let i1 = mean(&model.ei_nm2) / opts.e_ref_pa;
        let i2 = if has_edge { mean(&model.ei_edge_nm2) / opts.e_ref_pa } else { i1 };
        let id = e as u64 + 1;
        large_field_entry(
            &mut out,
            "PBAR",
            &[
                Int(id),
                Int(1),
                Real(mean(&model.ea_n) / opts.e_ref_pa),
                Real(i1),
                Real(i2),
                Real(mean(&model.gj_nm2) / opts.g_ref_pa),
            ],
        );
        large_field_entry(&mut out, "CBAR", &[Int(id), Int(id), Int(id), Int(id + 1), Real(0.0), Real(0.0), Real(1.0)]);
    }

    out.push_str("$ masses\n");
    let mut eid = n as u64;
    for lump in model.lumped_masses()? {
        if lump.mass_kg == 0.0 && lump.pitch_inertia_kgm2 == 0.0 {
            continue;
        }
        conm2(&mut out, eid, lump.node as u64 + 1, lump.mass_kg, [lump.x_offset_m, 0.0, 0.0], lump.pitch_inertia_kgm2);
        eid += 1;
    }
    for p in &model.point_masses {
        let node = model.nearest_node(p.y_m);
        out.push_str(&format!("$ point mass {}\n", ascii_comment(&p.name, 58)));
        // True position of the cg: reference axis at y_p (linear between nodes) + offset.
        let x_ref_at_p = match model.locate(p.y_m) {
            Some((e, xi)) => model.x_ref_m[e] + xi * (model.x_ref_m[e + 1] - model.x_ref_m[e]),
            None => model.x_ref_m[node],
        };
        let offset = [x_ref_at_p + p.x_offset_m - model.x_ref_m[node], p.y_m - model.y_m[node], 0.0];
        conm2(&mut out, eid, node as u64 + 1, p.mass_kg, offset, p.pitch_inertia_kgm2);
        eid += 1;
    }

    out.push_str("$ constraints\n");
    let sid = u64::from(opts.spc_set_id);
    large_field_entry(&mut out, "SPC1", &[Int(sid), Int(123456), Int(1)]);
    if !has_edge && n > 1 {
        let mut fields = vec![Int(sid), Int(16)];
        fields.extend((2..=n as u64).map(Int));
        large_field_entry(&mut out, "SPC1", &fields);
    }
    Ok(out)
}

fn conm2(out: &mut String, eid: u64, grid: u64, mass_kg: f64, offset_m: [f64; 3], i22_kgm2: f64) {
    use Field::{Blank, Int, Real};
    let mut fields = vec![
        Int(eid),
        Int(grid),
        Int(0),
        Real(mass_kg),
        Real(offset_m[0]),
        Real(offset_m[1]),
        Real(offset_m[2]),
        Blank,
    ];
    if i22_kgm2 != 0.0 {
        fields.extend([Real(0.0), Real(0.0), Real(i22_kgm2)]);
    }
    large_field_entry(out, "CONM2", &fields);
}

/// A name made safe for a `$` comment line: ASCII only, no line breaks, at most `max` characters.
fn ascii_comment(name: &str, max: usize) -> String {
    name.chars().take(max).map(|c| if c.is_ascii() && !c.is_ascii_control() { c } else { '_' }).collect()
}

/// A complete normal-modes input file (SOL 103, Lanczos EIGRL for the first `n_modes`
/// modes, SPC set selected) around [`nastran_bulk_data`].
pub fn nastran_modes_deck(model: &BeamModel, opts: &NastranOptions, n_modes: u32) -> Result<String, BeamError> {
    if n_modes == 0 {
        return Err(BeamError::BadParameter { name: "n_modes", value: 0.0, expected: "at least 1" });
    }
    let bulk = nastran_bulk_data(model, opts)?;
    let mut out = String::new();
    out.push_str("SOL 103\nCEND\nTITLE = WINGBOX CONDENSED BEAM NORMAL MODES\n");
    out.push_str(&format!("SPC = {}\nMETHOD = 100\nDISPLACEMENT = ALL\nBEGIN BULK\n", opts.spc_set_id));
    large_field_entry(
        &mut out,
        "EIGRL",
        &[Field::Int(100), Field::Blank, Field::Blank, Field::Int(u64::from(n_modes))],
    );
    out.push_str(&bulk);
    out.push_str("ENDDATA\n");
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_fit_sixteen_columns_and_round_trip() {
        for v in [7.31e10, -1.5e-3, 1.0, -9.87654321e-123, 123456789.0, 0.1, -0.0, 1e300] {
            let s = real16(v);
            assert!(s.len() <= 16, "{s}");
            assert!(s.contains('.'), "{s}");
            let back: f64 = s.parse().unwrap();
            assert!((back - v).abs() <= 5e-9 * v.abs(), "{v} -> {s} -> {back}");
        }
        assert_eq!(real16(7.31e10), "7.31E+10");
        assert_eq!(real16(-1.5e-3), "-1.5E-03");
    }

    #[test]
    fn large_field_layout() {
        let mut s = String::new();
        large_field_entry(
            &mut s,
            "GRID",
            &[Field::Int(12), Field::Blank, Field::Real(1.0), Field::Real(2.5), Field::Real(0.0)],
        );
        let lines: Vec<&str> = s.lines().collect();
        assert_eq!(lines.len(), 2);
        assert_eq!(&lines[0][..8], "GRID*   ");
        assert_eq!(&lines[0][8..24], "              12");
        assert_eq!(&lines[0][24..40], "                ");
        assert_eq!(&lines[0][40..56], format!("{:>16}", "1.0E+00"));
        assert_eq!(&lines[0][56..72], format!("{:>16}", "2.5E+00"));
        assert_eq!(lines[1], format!("{:<8}{:>16}", "*", "0.0"));
    }
}
