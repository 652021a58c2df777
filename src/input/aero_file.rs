//! The `aero_file` parameter: the aero file the Aircraft sheet names, read with the `aero_*`
//! options, checked against the Stations planform ([`check_fit`]: a file that does not fit the
//! wing is an error, not lift silently lost), its span loading mapped onto the stations, and its
//! pitching moment moved to each station's `x_ac` when the Stations sheet gives no `cm`
//! (docs/method.md §5.8). One line of the run's messages says which file, surface, case, fit
//! and cm were used.

use std::path::Path;

use crate::error::{InputError, Location};
use crate::input::aero::{
    check_fit, map_to_stations_to_tip, read_aero_file, AeroOptions, HalfSelector, SpanwiseAero, SurfaceSelector,
    TipRule,
};
use crate::input::aircraft::parse_case_selector;
use crate::input::parameters::Parameters;
use crate::input::table::Table;
use crate::input::units::Dimension as D;
use crate::model::{interpolate_station, Station};

/// Replace the stations' cl (and cm, when the Stations sheet gives none) by those of the aero
/// file `name` (relative to `base_dir`) named in the Aircraft sheet `p` (`at`: the sheet, for
/// parameters without a cell); report what was used in `warnings`.
pub(crate) fn apply(
    stations: &mut [Station],
    t: &Table,
    p: &Parameters,
    at: &Location,
    base_dir: &Path,
    name: &str,
    warnings: &mut Vec<String>,
) -> Result<(), InputError> {
    let options = aero_options(p, at)?;
    let tip = tip_rule(p, at)?;
    let cell = p.location_or("aero_file", at);
    let path = base_dir.join(name);
    let mut aero = read_aero_file(&path, &options).map_err(|e| match e {
        crate::error::Error::Input(ie) => ie,
        other => InputError::new(cell.clone(), format!("cannot read the aero file: {other}")),
    })?;
    let y: Vec<f64> = stations.iter().map(|s| s.y_m).collect();
    let chords: Vec<f64> = stations.iter().map(|s| s.chord_m).collect();
    let fit = check_fit(&aero, &y, &chords, options.length_unit_m).map_err(|e| at_cell(e, &cell))?;
    let cm_used = if cm_column_given(t) {
        "cm from the Stations sheet's cm column (the aero file's is not used)".to_string()
    } else {
        cm_from_file(&mut aero, stations)
    };
    let mapped = map_to_stations_to_tip(&aero, &y, tip, fit.tip_edge_for_mapping_m())?;
    for (s, cl) in stations.iter_mut().zip(mapped.cl_for_chords(&chords)) {
        s.cl = cl.unwrap_or(0.0);
    }
    if !cm_column_given(t) {
        if let Some(cm) = &mapped.cm {
            for (s, v) in stations.iter_mut().zip(cm) {
                s.cm = *v;
            }
        }
    }
    warnings.push(format!(
        "aero_file {}: {} {}, {} strips ({}); half-wing ∫cl·c dy = {:.6} m² from the strips, {:.6} m² on the \
         stations ({:+.3} %); fit: {}; {cm_used}",
        path.display(),
        aero.format.name(),
        aero.case_description,
        aero.strips.len(),
        aero.surface_description,
        mapped.strips_integral_m2,
        mapped.stations_integral_m2,
        100.0 * mapped.relative_change(),
        fit.describe()
    ));
    Ok(())
}

/// The Stations sheet gives cm when it has a `cm` column with a value in it: an empty column
/// (as the template has) counts as not given.
fn cm_column_given(t: &Table) -> bool {
    t.find("cm").is_some_and(|c| t.rows.iter().any(|r| r.cells.get(c).is_some_and(|x| !x.is_blank())))
}

/// The file's cm moved to each station's `x_ac` (with the planform's leading edge and chord at
/// each strip), and what was done, in words.
fn cm_from_file(aero: &mut SpanwiseAero, stations: &[Station]) -> String {
    if aero.strips.iter().any(|s| s.cm.is_none()) {
        return "cm 0: neither the Stations sheet nor the aero file gives one".to_string();
    }
    let how = aero.transfer_cm_to_axis(
        |y| interpolate_station(stations, y, |s| s.x_le_m),
        |y| interpolate_station(stations, y, |s| s.chord_m),
        |y| interpolate_station(stations, y, |s| s.x_ac_frac),
    );
    format!("cm from the aero file ({how})")
}

/// `e` (an error about the aero file) located at the cell that names it.
fn at_cell(e: InputError, cell: &Location) -> InputError {
    let moved = InputError::new(cell.clone(), format!("{}: {}", e.location, e.message));
    match &e.hint {
        Some(h) => moved.with_hint(h.clone()),
        None => moved,
    }
}

/// `aero_tip`: hold (the default) or zero.
pub(crate) fn tip_rule(p: &Parameters, at: &Location) -> Result<TipRule, InputError> {
    match p.text("aero_tip").map(|t| t.to_ascii_lowercase()) {
        None => Ok(TipRule::Hold),
        Some(t) if t == "hold" => Ok(TipRule::Hold),
        Some(t) if t == "zero" => Ok(TipRule::ToZeroAtTipEdge),
        Some(t) => Err(InputError::new(
            p.location_or("aero_tip", at),
            format!("expected hold or zero in parameter 'aero_tip', found \"{t}\""),
        )),
    }
}

/// The aero-file selection parameters: `aero_case` (1-based index, or `alpha=…, mach=…,
/// beta=…`), `aero_surface` (number or name), `aero_half` (auto, starboard, port) and
/// `aero_length_unit` (the unit of the file's lengths, e.g. `ft`; VSPAERO and AVL files carry
/// none).
pub(crate) fn aero_options(p: &Parameters, sheet_loc: &Location) -> Result<AeroOptions, InputError> {
    let at = |name: &str| p.location(name).cloned().unwrap_or_else(|| sheet_loc.clone());
    let mut o = AeroOptions::default();
    if let Some(c) = p.text("aero_case") {
        o.case = parse_case_selector(&c).map_err(|m| InputError::new(at("aero_case"), m))?;
    }
    if let Some(sf) = p.text("aero_surface") {
        o.surface = match sf.trim().parse::<i64>() {
            Ok(n) => SurfaceSelector::Number(n),
            Err(_) => SurfaceSelector::Name(sf.trim().to_string()),
        };
    }
    if let Some(h) = p.text("aero_half") {
        o.half = match h.trim().to_ascii_lowercase().as_str() {
            "auto" => HalfSelector::Auto,
            "starboard" | "right" => HalfSelector::Starboard,
            "port" | "left" => HalfSelector::Port,
            _ => {
                return Err(InputError::new(
                    at("aero_half"),
                    format!("expected auto, starboard or port in parameter 'aero_half', found \"{h}\""),
                ))
            }
        };
    }
    if let Some(u) = p.text("aero_length_unit") {
        o.length_unit_m = crate::input::units::to_si(1.0, Some(&u), D::Length)
            .map_err(|m| InputError::new(at("aero_length_unit"), format!("parameter 'aero_length_unit': {m}")))?;
    }
    Ok(o)
}
