//! The sheets made from exports, as grids with `key [unit]` headers (docs/design.md §4):
//! Stations from a planform (with cl and cm of a span loading, and a mass column) or from an
//! aero file's strips, PointMasses from placed masses, and an airfoil's thickness table.

use super::sources::Planform;
use crate::input::aero::SpanwiseAero;
use crate::input::airfoil::Airfoil;
use crate::input::mass_items::PlacedMass;
use crate::input::table::Cell;

fn text(s: &str) -> Cell {
    Cell::Text(s.to_string())
}

/// Stations at the planform's stations: y, chord, x_le, t_c (and twist where the model twists
/// the wing); cl and cm when `loads` gives them; mass when `mass` does.
pub(crate) fn planform_stations(
    p: &Planform,
    loads: Option<(&[f64], Option<&[f64]>)>,
    mass: Option<&[f64]>,
) -> Vec<Vec<Cell>> {
    let twisted = p.stations.iter().any(|s| s.twist_deg.is_some_and(|t| t != 0.0));
    let mut header = vec![text("y [m]"), text("chord [m]"), text("x_le [m]"), text("t_c [-]")];
    if twisted {
        header.push(text("twist [deg]"));
    }
    if let Some((_, cm)) = loads {
        header.push(text("cl [-]"));
        if cm.is_some() {
            header.push(text("cm [-]"));
        }
    }
    if mass.is_some() {
        header.push(text("mass [kg/m]"));
    }
    let mut grid = vec![header];
    for (i, s) in p.stations.iter().enumerate() {
        let mut row = vec![Cell::Number(s.y_m), Cell::Number(s.chord_m), Cell::Number(s.x_le_m), Cell::Number(s.t_c)];
        if twisted {
            row.push(Cell::Number(s.twist_deg.unwrap_or(0.0)));
        }
        if let Some((cl, cm)) = loads {
            row.push(cl.get(i).map_or(Cell::Empty, |v| Cell::Number(*v)));
            if let Some(cm) = cm {
                row.push(cm.get(i).map_or(Cell::Empty, |v| Cell::Number(*v)));
            }
        }
        if let Some(m) = mass {
            row.push(m.get(i).map_or(Cell::Empty, |v| Cell::Number(*v)));
        }
        grid.push(row);
    }
    grid
}

/// Stations at an aero file's strip centres: y, chord, cl, cm (when `with_cm`) and the strip width.
pub(crate) fn strip_stations(aero: &SpanwiseAero, with_cm: bool) -> Vec<Vec<Cell>> {
    let mut header = vec![text("y [m]"), text("chord [m]"), text("cl [-]")];
    if with_cm {
        header.push(text("cm [-]"));
    }
    header.push(text("strip_width [m]"));
    let mut grid = vec![header];
    for s in &aero.strips {
        let mut row = vec![Cell::Number(s.y_m), Cell::Number(s.chord_m), Cell::Number(s.cl)];
        if with_cm {
            row.push(s.cm.map_or(Cell::Empty, Cell::Number));
        }
        row.push(Cell::Number(s.width_m));
        grid.push(row);
    }
    grid
}

/// PointMasses: name, y, x, mass and the pitch inertia Iyy about the item's cg (what the
/// sizing reads: `pitch_inertia`, the beam's modes), then z, Ixx, Izz and the source (for the
/// record: the sizing does not read them). The exports' axes are the aircraft's (x aft, y
/// starboard, z up), so Iyy is the pitch inertia.
pub(crate) fn point_masses(placed: &[PlacedMass]) -> Vec<Vec<Cell>> {
    let mut grid = vec![[
        "name",
        "y [m]",
        "x [m]",
        "mass [kg]",
        "pitch_inertia [kg m2]",
        "z [m]",
        "ixx [kg m2]",
        "izz [kg m2]",
        "source",
    ]
    .iter()
    .map(|h| text(h))
    .collect::<Vec<_>>()];
    for p in placed {
        let i = |k: usize| p.inertia_kgm2.and_then(|v| v.get(k).copied()).map_or(Cell::Empty, Cell::Number);
        grid.push(vec![
            Cell::Text(p.name.clone()),
            Cell::Number(p.y_m),
            Cell::Number(p.x_m),
            Cell::Number(p.mass_kg),
            i(1),
            Cell::Number(p.z_m),
            i(0),
            i(2),
            Cell::Text(p.note.clone()),
        ]);
    }
    grid
}

/// An airfoil's upper and lower surfaces and thickness at 41 chord stations.
pub(crate) fn airfoil_table(a: &Airfoil) -> Vec<Vec<Cell>> {
    let mut grid = vec![vec![text("x_c [-]"), text("upper [-]"), text("lower [-]"), text("t_c [-]")]];
    for i in 0..=40 {
        let x = f64::from(i) / 40.0;
        grid.push(vec![
            Cell::Number(x),
            a.upper_at(x).map_or(Cell::Empty, Cell::Number),
            a.lower_at(x).map_or(Cell::Empty, Cell::Number),
            a.thickness_at(x).map_or(Cell::Empty, Cell::Number),
        ]);
    }
    grid
}
