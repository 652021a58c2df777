//! The results workbook of a `standard` run: Summary, Inputs, Cases, Loads, Envelope, Sizing,
//! Margins and Mass, every header `key [unit]` with a note giving meaning, formula and source.

use rust_xlsxwriter::{DocProperties, ExcelDateTime, Workbook, Worksheet, XlsxError};

use crate::methods::baruna_thesis::ComparisonRow;
use crate::methods::standard::StandardResult;
use crate::model::Aircraft;
use crate::report::sheet::{write_table, Column, Formats, NumberFormat as F, Value};
use crate::sizing::{Check, ComponentResult, Criterion};

/// The fixed document time of every workbook, so identical inputs give identical bytes.
pub fn fixed_properties(title: &str) -> Result<DocProperties, XlsxError> {
    Ok(DocProperties::new()
        .set_title(title)
        .set_author("wingbox")
        .set_comment("written by wingbox; every number traceable to a formula and a source")
        .set_creation_datetime(&ExcelDateTime::from_ymd(2024, 1, 1)?))
}

fn add_sheet<'a>(wb: &'a mut Workbook, name: &str) -> Result<&'a mut Worksheet, XlsxError> {
    let ws = wb.add_worksheet();
    ws.set_name(name)?;
    Ok(ws)
}

const COMPONENTS: [(&str, &str); 5] = [
    ("skin_upper", "upper cover skin"),
    ("skin_lower", "lower cover skin"),
    ("web_front", "front spar web"),
    ("web_rear", "rear spar web"),
    ("rib", "rib web"),
];

/// What a standard workbook shows beside the sizing, when available.
#[derive(Debug, Clone, Copy, Default)]
pub struct Extras<'a> {
    /// The method comparison (inputs with `Legacy` sheets).
    pub comparison: Option<&'a [ComparisonRow]>,
}

/// Build the workbook bytes.
pub fn standard_workbook(ac: &Aircraft, r: &StandardResult, input: &str, extras: &Extras) -> Result<Vec<u8>, XlsxError> {
    let mut wb = Workbook::new();
    wb.set_properties(&fixed_properties(&format!("{} wing-box sizing", ac.name))?);
    let fm = Formats::default();
    let ids: Vec<&str> = r.cases.iter().map(|c| c.id.as_str()).collect();

    summary_sheet(add_sheet(&mut wb, "Summary")?, &fm, ac, r, input, &ids)?;
    inputs_sheet(add_sheet(&mut wb, "Inputs")?, &fm, ac)?;
    cases_sheet(add_sheet(&mut wb, "Cases")?, &fm, ac, r)?;
    loads_sheet(add_sheet(&mut wb, "Loads")?, &fm, ac, r)?;
    envelope_sheet(add_sheet(&mut wb, "Envelope")?, &fm, ac, r, &ids)?;
    sizing_sheet(add_sheet(&mut wb, "Sizing")?, &fm, ac, r, &ids)?;
    margins_sheet(add_sheet(&mut wb, "Margins")?, &fm, ac, r, &ids)?;
    mass_sheet(add_sheet(&mut wb, "Mass")?, &fm, ac, r)?;
    if let Some(rows) = extras.comparison {
        crate::report::method_sheet::method_sheet(add_sheet(&mut wb, "Method")?, &fm, rows)?;
    }
    wb.save_to_buffer()
}

fn summary_sheet(ws: &mut Worksheet, fm: &Formats, ac: &Aircraft, r: &StandardResult, input: &str, ids: &[&str]) -> Result<(), XlsxError> {
    ws.write_string_with_format(0, 0, &format!("{} — wing-box sizing, method standard", ac.name), &fm.title)?;
    let rows: Vec<(&str, Value)> = vec![
        ("input", input.into()),
        ("regulation", ac.regulation.name().into()),
        ("method", "standard".into()),
        ("load cases", (r.cases.len() as f64).into()),
        ("safety factor", ac.safety_factor.into()),
        ("half-wing box mass [kg]", r.sizing.mass.half_wing_kg.into()),
        ("wing box mass, both wings [kg]", r.sizing.mass.wing_kg.into()),
        ("input wing mass, both wings [kg]", r.sizing.mass.input_wing_mass_kg.into()),
    ];
    let cols = [Column::new("item", "", F::General, ""), Column::new("value", "", F::General, "")];
    let mut row = write_table(ws, fm, 2, &cols, rows.len(), |i, c| if c == 0 { rows[i].0.into() } else { rows[i].1.clone() })?;
    row += 1;
    let comp_cols = [
        Column::new("component", "", F::General, "Sized component"),
        Column::new("t_min", "mm", F::Fixed(3), "Smallest sized thickness along the span"),
        Column::new("t_max", "mm", F::Fixed(3), "Largest sized thickness along the span"),
        Column::new("MS_min", "-", F::Fixed(3), "Smallest margin of safety MS = allowable/applied − 1 over all stations and criteria"),
        Column::new("criterion", "", F::General, "Criterion of the smallest margin"),
        Column::new("case", "", F::General, "Load case of the smallest margin"),
        Column::new("y", "m", F::Fixed(3), "Station of the smallest margin"),
    ];
    let sized = components(r);
    row = write_table(ws, fm, row, &comp_cols, 5, |i, c| {
        let comp = sized[i];
        let t = comp.iter().map(|x| x.thickness_m * 1e3);
        let min = comp
            .iter()
            .enumerate()
            .filter_map(|(s, x)| x.min_margin().map(|m| (m, s)))
            .min_by(|a, b| a.0 .0.total_cmp(&b.0 .0));
        match c {
            0 => COMPONENTS[i].1.into(),
            1 => t.clone().fold(f64::INFINITY, f64::min).into(),
            2 => t.fold(f64::NEG_INFINITY, f64::max).into(),
            3 => min.map(|m| m.0 .0).into(),
            4 => min.map_or(Value::Empty, |m| m.0 .1.name().into()),
            5 => min.and_then(|m| m.0 .2).map_or(Value::Empty, |k| ids[k].into()),
            _ => min.map(|m| ac.stations[m.1].y_m).into(),
        }
    })?;
    let warnings: Vec<&String> = ac.warnings.iter().chain(&r.warnings).collect();
    if !warnings.is_empty() {
        row += 1;
        ws.write_string_with_format(row, 0, "warnings", &fm.header)?;
        for (i, w) in warnings.iter().enumerate() {
            ws.write_string(row + 1 + i as u32, 0, w.as_str())?;
        }
    }
    ws.set_column_width(0, 34)?;
    ws.set_column_width(1, 22)?;
    Ok(())
}

fn components(r: &StandardResult) -> [&Vec<ComponentResult>; 5] {
    let s = &r.sizing.sized;
    [&s.skin_upper, &s.skin_lower, &s.web_front, &s.web_rear, &s.rib]
}

fn inputs_sheet(ws: &mut Worksheet, fm: &Formats, ac: &Aircraft) -> Result<(), XlsxError> {
    ws.write_string_with_format(0, 0, "Inputs as read, in SI units", &fm.title)?;
    let params = crate::report::json::aircraft(ac);
    let mut flat: Vec<(String, Value)> = Vec::new();
    if let serde_json::Value::Object(m) = &params {
        for (k, v) in m {
            match v {
                serde_json::Value::Number(n) => flat.push((k.clone(), n.as_f64().into())),
                serde_json::Value::String(s) => flat.push((k.clone(), s.clone().into())),
                serde_json::Value::Null => flat.push((k.clone(), Value::Empty)),
                serde_json::Value::Array(a) if a.iter().all(|x| x.is_number()) => flat.push((
                    k.clone(),
                    a.iter().map(|x| x.as_f64().map(|f| format!("{f}")).unwrap_or_default()).collect::<Vec<_>>().join(", ").into(),
                )),
                serde_json::Value::Object(mats) if k == "materials" => {
                    for (comp, mat) in mats {
                        if let serde_json::Value::Object(props) = mat {
                            for (pk, pv) in props {
                                let value = match pv {
                                    serde_json::Value::Number(n) => n.as_f64().into(),
                                    serde_json::Value::String(s) => s.clone().into(),
                                    _ => Value::Empty,
                                };
                                flat.push((format!("{comp}_material.{pk}"), value));
                            }
                        }
                    }
                }
                _ => {}
            }
        }
    }
    let cols = [
        Column::new("parameter", "", F::General, "Aircraft parameter (DESIGN §4), converted to SI"),
        Column::new("value", "SI", F::General, "Value in SI units (m, kg, N, Pa, s, rad)"),
    ];
    let mut row = write_table(ws, fm, 2, &cols, flat.len(), |i, c| if c == 0 { flat[i].0.clone().into() } else { flat[i].1.clone() })?;
    row += 1;
    let st_cols = [
        Column::new("y", "m", F::Fixed(4), "Spanwise station from the centreline"),
        Column::new("chord", "m", F::Fixed(4), "Local chord"),
        Column::new("x_le", "m", F::Fixed(4), "Leading-edge x, aft positive"),
        Column::new("cl", "-", F::Fixed(5), "Section lift coefficient (shape)"),
        Column::new("cm", "-", F::Fixed(5), "Section pitching-moment coefficient about x_ac, nose-up positive"),
        Column::new("x_ac", "-", F::Fixed(4), "Aerodynamic centre, fraction of chord"),
        Column::new("h_front", "m", F::Fixed(4), "Front spar depth"),
        Column::new("h_rear", "m", F::Fixed(4), "Rear spar depth"),
        Column::new("mass", "kg/m", F::Fixed(3), "Wing structure and systems mass per unit span"),
        Column::new("x_cg", "-", F::Fixed(4), "Chordwise centre of that mass, fraction of chord"),
        Column::new("t_skin_upper", "mm", F::Fixed(3), "As-designed upper skin"),
        Column::new("t_skin_lower", "mm", F::Fixed(3), "As-designed lower skin"),
        Column::new("t_web_front", "mm", F::Fixed(3), "As-designed front web"),
        Column::new("t_web_rear", "mm", F::Fixed(3), "As-designed rear web"),
        Column::new("t_rib", "mm", F::Fixed(3), "As-designed rib"),
    ];
    row = write_table(ws, fm, row, &st_cols, ac.stations.len(), |i, c| {
        let s = &ac.stations[i];
        let mm = |v: Option<f64>| Value::from(v.map(|x| x * 1e3));
        match c {
            0 => s.y_m.into(),
            1 => s.chord_m.into(),
            2 => s.x_le_m.into(),
            3 => s.cl.into(),
            4 => s.cm.into(),
            5 => s.x_ac_frac.into(),
            6 => s.h_front_m.into(),
            7 => s.h_rear_m.into(),
            8 => s.mass_kg_per_m.into(),
            9 => s.x_cg_frac.into(),
            10 => mm(s.design.t_skin_upper_m),
            11 => mm(s.design.t_skin_lower_m),
            12 => mm(s.design.t_web_front_m),
            13 => mm(s.design.t_web_rear_m),
            _ => mm(s.design.t_rib_m),
        }
    })?;
    if !ac.tanks.is_empty() {
        row += 1;
        let cols = [
            Column::new("tank", "", F::General, "Wing tank"),
            Column::new("y_start", "m", F::Fixed(3), "Inboard end"),
            Column::new("y_end", "m", F::Fixed(3), "Outboard end"),
            Column::new("capacity", "kg", F::Fixed(1), "Capacity of one side"),
            Column::new("usable", "-", F::Fixed(3), "Usable fraction"),
        ];
        row = write_table(ws, fm, row, &cols, ac.tanks.len(), |i, c| {
            let t = &ac.tanks[i];
            match c {
                0 => t.name.clone().into(),
                1 => t.y_start_m.into(),
                2 => t.y_end_m.into(),
                3 => t.capacity_kg.into(),
                _ => t.usable_frac.into(),
            }
        })?;
    }
    if !ac.point_masses.is_empty() {
        row += 1;
        let cols = [
            Column::new("name", "", F::General, "Point mass"),
            Column::new("y", "m", F::Fixed(3), "Spanwise position"),
            Column::new("x", "m", F::Fixed(3), "Chordwise position of its centre of gravity, aft positive"),
            Column::new("mass", "kg", F::Fixed(1), "Mass"),
            Column::new("cases", "", F::General, "Mass cases that carry it (empty = all)"),
        ];
        row = write_table(ws, fm, row, &cols, ac.point_masses.len(), |i, c| {
            let p = &ac.point_masses[i];
            match c {
                0 => p.name.clone().into(),
                1 => p.y_m.into(),
                2 => p.x_m.into(),
                3 => p.mass_kg.into(),
                _ => p.cases.as_ref().map(|v| v.join(", ")).unwrap_or_default().into(),
            }
        })?;
    }
    row += 1;
    let mut cols = vec![Column::new("case", "", F::General, "Mass case"), Column::new("mass", "kg", F::Fixed(1), "Aircraft mass")];
    for t in &ac.tanks {
        cols.push(Column::new(&format!("fuel:{}", t.name), "-", F::Fixed(3), "Fill fraction of the tank"));
    }
    write_table(ws, fm, row, &cols, ac.mass_cases.len(), |i, c| {
        let m = &ac.mass_cases[i];
        match c {
            0 => m.name.clone().into(),
            1 => m.mass_kg.into(),
            k => m.fuel_fill[k - 2].into(),
        }
    })?;
    ws.set_column_width(0, 30)?;
    ws.set_column_width(1, 24)?;
    Ok(())
}

fn cases_sheet(ws: &mut Worksheet, fm: &Formats, ac: &Aircraft, r: &StandardResult) -> Result<(), XlsxError> {
    let cols = [
        Column::new("case", "", F::General, "Load case id"),
        Column::new("mass_case", "", F::General, "Mass case"),
        Column::new("kind", "", F::General, "Flight condition kind"),
        Column::new("n", "-", F::Fixed(3), "Limit load factor"),
        Column::new("n_ult", "-", F::Fixed(3), "Ultimate load factor n × safety_factor (14 CFR 25.303)"),
        Column::new("v_eas", "m/s", F::Fixed(2), "Equivalent airspeed"),
        Column::new("altitude", "m", F::Fixed(0), "Altitude"),
        Column::new("q", "Pa", F::Fixed(1), "Dynamic pressure ½ ρ0 V_EAS², ρ0 = 1.225 kg/m³"),
        Column::new("mass", "kg", F::Fixed(1), "Aircraft mass of the case"),
    ];
    let last = write_table(ws, fm, 0, &cols, r.cases.len(), |i, c| {
        let k = &r.cases[i];
        match c {
            0 => k.id.clone().into(),
            1 => ac.mass_cases[k.mass_case].name.clone().into(),
            2 => serde_json::to_value(k.kind).ok().and_then(|v| v.as_str().map(String::from)).unwrap_or_default().into(),
            3 => k.n_limit.into(),
            4 => (k.n_limit * ac.safety_factor).into(),
            5 => k.v_eas_mps.into(),
            6 => k.altitude_m.into(),
            7 => k.dynamic_pressure_pa().into(),
            _ => ac.mass_cases[k.mass_case].mass_kg.into(),
        }
    })?;
    ws.set_freeze_panes(1, 1)?;
    ws.autofilter(0, 0, last.saturating_sub(1).max(1), cols.len() as u16 - 1)?;
    ws.set_column_width(0, 26)?;
    Ok(())
}

fn loads_sheet(ws: &mut Worksheet, fm: &Formats, ac: &Aircraft, r: &StandardResult) -> Result<(), XlsxError> {
    let n = ac.stations.len();
    let cols = [
        Column::new("case", "", F::General, "Load case id"),
        Column::new("y", "m", F::Fixed(4), "Station"),
        Column::new("V", "kN", F::Fixed(3), "Ultimate shear V = ∫ p dη + Σ P_k over everything outboard (DESIGN §5), lift up positive"),
        Column::new("M", "kN m", F::Fixed(3), "Ultimate box bending moment M = M_x cosΛ − M_y sinΛ, M_x = ∫ p (η − y) dη + Σ P_k (y_k − y); up-bending positive"),
        Column::new("T", "kN m", F::Fixed(3), "Ultimate torque about the reference axis T = M_x sinΛ + M_y cosΛ, M_y = ∫ [l (x_ref − x_ac) − n g m' (x_ref − x_cg)] dη + ∫ q c² cm dη + Σ P_k (x_ref − x_k); nose-up positive"),
    ];
    let rows = r.cases.len() * n;
    let last = write_table(ws, fm, 0, &cols, rows, |i, c| {
        let (k, s) = (i / n, i % n);
        let l = &r.loads.cases[k];
        match c {
            0 => r.cases[k].id.clone().into(),
            1 => ac.stations[s].y_m.into(),
            2 => (l.v_n[s] * 1e-3).into(),
            3 => (l.m_nm[s] * 1e-3).into(),
            _ => (l.t_nm[s] * 1e-3).into(),
        }
    })?;
    ws.set_freeze_panes(1, 2)?;
    ws.autofilter(0, 0, last.saturating_sub(1).max(1), 4)?;
    ws.set_column_width(0, 26)?;
    Ok(())
}

fn envelope_sheet(ws: &mut Worksheet, fm: &Formats, ac: &Aircraft, r: &StandardResult, ids: &[&str]) -> Result<(), XlsxError> {
    let e = &r.loads.envelope;
    let mut cols = vec![Column::new("y", "m", F::Fixed(4), "Station")];
    for (q, unit) in [("V", "kN"), ("M", "kN m"), ("T", "kN m")] {
        cols.push(Column::new(&format!("{q}_max"), unit, F::Fixed(3), &format!("Largest ultimate {q} over all cases")));
        cols.push(Column::new(&format!("{q}_max_case"), "", F::General, &format!("Case of the largest {q}")));
        cols.push(Column::new(&format!("{q}_min"), unit, F::Fixed(3), &format!("Smallest ultimate {q} over all cases")));
        cols.push(Column::new(&format!("{q}_min_case"), "", F::General, &format!("Case of the smallest {q}")));
    }
    write_table(ws, fm, 0, &cols, ac.stations.len(), |s, c| {
        if c == 0 {
            return ac.stations[s].y_m.into();
        }
        let ex = [&e.v, &e.m, &e.t][(c - 1) / 4];
        match (c - 1) % 4 {
            0 => (ex.max[s] * 1e-3).into(),
            1 => ids[ex.max_case[s]].into(),
            2 => (ex.min[s] * 1e-3).into(),
            _ => ids[ex.min_case[s]].into(),
        }
    })?;
    ws.set_freeze_panes(1, 1)?;
    Ok(())
}

fn sizing_sheet(ws: &mut Worksheet, fm: &Formats, ac: &Aircraft, r: &StandardResult, ids: &[&str]) -> Result<(), XlsxError> {
    let sz = &r.sizing;
    let mut cols = vec![
        Column::new("y", "m", F::Fixed(4), "Station"),
        Column::new("box_width", "m", F::Fixed(4), "b = (rear_spar − front_spar)·c"),
        Column::new("depth", "m", F::Fixed(4), "h = (h_front + h_rear)/2"),
        Column::new("N_upper", "kN/m", F::Fixed(3), "Upper cover compression N = max(M_max, 0)/(b h), ultimate (reference §4.1)"),
        Column::new("N_lower", "kN/m", F::Fixed(3), "Lower cover compression N = max(−M_min, 0)/(b h), ultimate"),
        Column::new("q_front", "kN/m", F::Fixed(3), "Front web design |q| = max over cases |V h_f/(h_f²+h_r²) + T/(2A)|"),
        Column::new("q_rear", "kN/m", F::Fixed(3), "Rear web design |q| = max over cases |V h_r/(h_f²+h_r²) − T/(2A)|"),
        Column::new("F_crush", "kN", F::Fixed(3), "Rib crushing load F = M² s h t_e b/(2 E I²), I = 2 b t_e (h/2)² (Niu; reference §4.6)"),
    ];
    for (key, name) in COMPONENTS {
        cols.push(Column::new(&format!("t_{key}"), "mm", F::Fixed(3), &format!("Sized {name} thickness (rounded up to a standard gauge when Gauges are given)")));
        cols.push(Column::new(&format!("{key}_governing"), "", F::General, &format!("Criterion that requires the most {name}")));
        cols.push(Column::new(&format!("{key}_case"), "", F::General, "Load case of the governing criterion"));
    }
    let comps = components(r);
    write_table(ws, fm, 0, &cols, ac.stations.len(), |s, c| {
        let sec = &sz.sections[s];
        let dl = &sz.loads;
        match c {
            0 => ac.stations[s].y_m.into(),
            1 => sec.width_m.into(),
            2 => sec.depth_m.into(),
            3 => (dl.upper[s].compression_npm * 1e-3).into(),
            4 => (dl.lower[s].compression_npm * 1e-3).into(),
            5 => (dl.q_front[s].0 * 1e-3).into(),
            6 => (dl.q_rear[s].0 * 1e-3).into(),
            7 => (dl.f_crush[s].0 * 1e-3).into(),
            k => {
                let comp = &comps[(k - 8) / 3][s];
                match (k - 8) % 3 {
                    0 => (comp.thickness_m * 1e3).into(),
                    1 => comp.governing.name().into(),
                    _ => comp.governing_case.map_or(Value::Empty, |i| ids[i].into()),
                }
            }
        }
    })?;
    ws.set_freeze_panes(1, 1)?;
    Ok(())
}

fn criteria_of(comp: &[ComponentResult]) -> Vec<Criterion> {
    let mut v: Vec<Criterion> = Vec::new();
    for c in comp.iter().flat_map(|c| c.checks.iter()) {
        if c.criterion != Criterion::MinimumGauge && !v.contains(&c.criterion) {
            v.push(c.criterion);
        }
    }
    v
}

fn margins_sheet(ws: &mut Worksheet, fm: &Formats, ac: &Aircraft, r: &StandardResult, ids: &[&str]) -> Result<(), XlsxError> {
    let comps = components(r);
    let mut cols = vec![Column::new("y", "m", F::Fixed(4), "Station")];
    let mut getters: Vec<Box<dyn Fn(usize) -> Value + '_>> = Vec::new();
    for (ci, (key, name)) in COMPONENTS.iter().enumerate() {
        let comp = comps[ci];
        for crit in criteria_of(comp) {
            cols.push(Column::new(
                &format!("MS_{key}_{}", crit.key()),
                "-",
                F::Fixed(3),
                &format!("Margin of safety of the sized {name} against {}: MS = allowable/applied − 1 (empty = unloaded)", crit.name()),
            ));
            getters.push(Box::new(move |s| comp[s].checks.iter().find(|c| c.criterion == crit).and_then(|c| c.margin).into()));
        }
        let design = r.sizing.design.iter()[ci].1;
        if design.iter().any(Option::is_some) {
            for crit in criteria_of(comp) {
                cols.push(Column::new(
                    &format!("MS_design_{key}_{}", crit.key()),
                    "-",
                    F::Fixed(3),
                    &format!("Margin of the as-designed {name} against {}", crit.name()),
                ));
                getters.push(Box::new(move |s| {
                    design[s].as_ref().and_then(|v: &Vec<Check>| v.iter().find(|c| c.criterion == crit)).and_then(|c| c.margin).into()
                }));
            }
        }
        cols.push(Column::new(&format!("{key}_min_case"), "", F::General, "Load case of the smallest margin"));
        getters.push(Box::new(move |s| comp[s].min_margin().and_then(|m| m.2).map_or(Value::Empty, |k| ids[k].into())));
    }
    write_table(ws, fm, 0, &cols, ac.stations.len(), |s, c| if c == 0 { ac.stations[s].y_m.into() } else { getters[c - 1](s) })?;
    ws.set_freeze_panes(1, 1)?;
    Ok(())
}

fn mass_sheet(ws: &mut Worksheet, fm: &Formats, ac: &Aircraft, r: &StandardResult) -> Result<(), XlsxError> {
    let m = &r.sizing.mass;
    let cols = [
        Column::new("y", "m", F::Fixed(4), "Station"),
        Column::new("upper_skin", "kg/m", F::Fixed(3), "ρ_skin t_upper b"),
        Column::new("lower_skin", "kg/m", F::Fixed(3), "ρ_skin t_lower b"),
        Column::new("stringers", "kg/m", F::Fixed(3), "2 ρ_stringer (A_st/b_st) b (both covers)"),
        Column::new("webs", "kg/m", F::Fixed(3), "ρ_spar (t_f h_f + t_r h_r)"),
        Column::new("ribs", "kg/m", F::Fixed(3), "ρ_rib t_rib b h / s"),
        Column::new("total", "kg/m", F::Fixed(3), "Sum"),
        Column::new("input_mass", "kg/m", F::Fixed(3), "Wing structure mass per span of the Stations sheet"),
    ];
    let row = write_table(ws, fm, 0, &cols, ac.stations.len(), |s, c| {
        let p = &m.per_span[s];
        match c {
            0 => ac.stations[s].y_m.into(),
            1 => p.upper_skin.into(),
            2 => p.lower_skin.into(),
            3 => p.stringers.into(),
            4 => p.webs.into(),
            5 => p.ribs.into(),
            6 => p.total().into(),
            _ => ac.stations[s].mass_kg_per_m.into(),
        }
    })?;
    let totals: Vec<(&str, f64)> = vec![
        ("upper cover, half wing [kg]", m.upper_cover_kg),
        ("lower cover, half wing [kg]", m.lower_cover_kg),
        ("webs, half wing [kg]", m.webs_kg),
        ("ribs, half wing [kg]", m.ribs_kg),
        ("box, half wing [kg]", m.half_wing_kg),
        ("box, both wings [kg]", m.wing_kg),
        ("input wing mass, both wings [kg]", m.input_wing_mass_kg),
    ];
    let cols = [
        Column::new("item", "", F::General, "Integrated by the trapezoid rule over the stations"),
        Column::new("mass", "kg", F::Fixed(2), ""),
    ];
    write_table(ws, fm, row + 1, &cols, totals.len(), |i, c| if c == 0 { totals[i].0.into() } else { totals[i].1.into() })?;
    ws.set_freeze_panes(1, 1)?;
    Ok(())
}
