//! V-n diagrams as SVG text: one diagram per mass case and altitude, or several in a grid.
//!
//! This module's one job is drawing an [`VnDiagram`] (maneuver envelope, Pratt gust lines at
//! VB/VC/VD, the corners A, C, D, E, F, H, the design speeds) into an SVG string with plotters;
//! the caller writes the file.
//!
//! ```
//! let ac = wingbox::model::example::rectangular_wing(3);
//! let env = wingbox::envelope::build(&ac).unwrap();
//! let svg = wingbox::report::vn_svg::vn_svg(&env.diagrams[0]).unwrap();
//! assert!(svg.starts_with("<svg") && svg.contains("V_EAS [m/s]"));
//! let grid = wingbox::report::vn_svg::vn_svg_grid(&env.diagrams, 2).unwrap();
//! assert!(grid.contains("MTOW"));
//! ```

use crate::envelope::VnDiagram;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Size of one diagram \[px\].
pub const DIAGRAM_SIZE_PX: (u32, u32) = (900, 620);

/// Why a V-n SVG could not be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VnSvgError {
    /// A grid of no diagrams.
    #[error("no V-n diagram to draw")]
    NoDiagrams,
    /// The plotting library failed.
    #[error("drawing the V-n diagram failed: {0}")]
    Draw(String),
}

const MANEUVER: RGBColor = RGBColor(31, 90, 180);
const GUST: RGBColor = RGBColor(200, 40, 40);
/// Tuned discrete gust points.
const TUNED: RGBColor = RGBColor(0x8e, 0x24, 0xaa);
const SPEED_LINE: RGBColor = RGBColor(150, 150, 150);
const FONT: &str = "sans-serif";
/// Height of the band of key numbers under each chart \[px\].
const NOTES_HEIGHT_PX: u32 = 44;

/// One V-n diagram as a standalone SVG document.
pub fn vn_svg(diagram: &VnDiagram) -> Result<String, VnSvgError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, DIAGRAM_SIZE_PX).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        draw_diagram(&root, diagram).map_err(draw_error)?;
        root.present().map_err(draw_error)?;
    }
    crate::report::output_plan::mark_svg(&mut svg);
    Ok(svg)
}

/// Several V-n diagrams in one SVG document, `columns` per row (at least 1), in the order given
/// (e.g. every mass case × altitude of an [`crate::envelope::Envelope`]).
pub fn vn_svg_grid(diagrams: &[VnDiagram], columns: usize) -> Result<String, VnSvgError> {
    if diagrams.is_empty() {
        return Err(VnSvgError::NoDiagrams);
    }
    let cols = columns.clamp(1, diagrams.len());
    let rows = diagrams.len().div_ceil(cols);
    let size = (DIAGRAM_SIZE_PX.0 * cols as u32, DIAGRAM_SIZE_PX.1 * rows as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let cells = root.split_evenly((rows, cols));
        for (cell, d) in cells.iter().zip(diagrams) {
            draw_diagram(cell, d).map_err(draw_error)?;
        }
        root.present().map_err(draw_error)?;
    }
    crate::report::output_plan::mark_svg(&mut svg);
    Ok(svg)
}

fn draw_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> VnSvgError {
    VnSvgError::Draw(e.to_string())
}

/// Axis ranges (V, n) that hold the maneuver envelope and the gust lines with a margin.
fn ranges(d: &VnDiagram) -> ((f64, f64), (f64, f64)) {
    let lines = d.gust_lines();
    let dn_max = lines.iter().map(|g| g.delta_n).fold(0.0, f64::max);
    let n_hi = d.n_pos.max(1.0 + dn_max);
    let n_lo = d.n_neg.min(d.n_neg_at_vd).min(1.0 - dn_max);
    let y0 = ((n_lo - 0.6) * 2.0).floor() / 2.0;
    let y1 = ((n_hi + 0.4) * 2.0).ceil() / 2.0;
    ((0.0, d.vd_eas_mps * 1.12), (y0, y1))
}

/// The chart of one diagram: V [m/s EAS] against n.
type VnChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
/// What a drawing step returns.
type Drawn<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Draw diagram `d` into `area`: the key numbers below, the chart above, its elements in
/// drawing order (later ones on top).
fn draw_diagram<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, d: &VnDiagram) -> Drawn<DB> {
    let ((x0, x1), (y0, y1)) = ranges(d);
    let height = area.dim_in_pixel().1;
    let (area, notes_area) = area.split_vertically(height.saturating_sub(NOTES_HEIGHT_PX));
    draw_notes(&notes_area, d)?;
    let area = &area;
    let title = format!(
        "V-n  {}  ({:.0} kg)  at {:.0} m ({:.0} ft), {}",
        d.mass_case,
        d.mass_kg,
        d.altitude_m,
        crate::envelope::us_units::ft_from_m(d.altitude_m),
        d.regulation.name()
    );
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT, 20))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(52)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc("V_EAS [m/s]")
        .y_desc("n [-]")
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(210, 210, 210))
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 15))
        .draw()?;

    // n = 0 and n = 1 references.
    chart.draw_series(LineSeries::new([(x0, 0.0), (x1, 0.0)], BLACK.stroke_width(1)))?;
    chart.draw_series(DashedLineSeries::new([(x0, 1.0), (x1, 1.0)], 4, 4, SPEED_LINE.stroke_width(1)))?;
    draw_design_speeds(&mut chart, d, (x0, x1), (y0, y1))?;
    draw_pratt_gusts(&mut chart, d)?;
    draw_tuned_gusts(&mut chart, d)?;
    draw_maneuver_envelope(&mut chart, d)?;
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 13))
        .draw()?;
    Ok(())
}

/// Design speeds: thin vertical lines labelled at the bottom.
fn draw_design_speeds<DB: DrawingBackend>(
    chart: &mut VnChart<'_, DB>,
    d: &VnDiagram,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
) -> Drawn<DB> {
    let mut speeds = vec![("VS1", d.vs1_eas_mps), ("VA", d.va_eas_mps)];
    if let Some(vb) = d.vb_eas_mps {
        speeds.push(("VB", vb));
    }
    speeds.push(("VC", d.vc_eas_mps));
    speeds.push(("VD", d.vd_eas_mps));
    speeds.sort_by(|a, b| a.1.total_cmp(&b.1));
    let mut row = 0;
    let mut last_v = f64::NEG_INFINITY;
    for (name, v) in &speeds {
        // Labels of speeds closer than 5 % of the axis go one row up.
        row = if *v - last_v < 0.05 * (x1 - x0) { row + 1 } else { 0 };
        last_v = *v;
        chart.draw_series(DashedLineSeries::new([(*v, y0), (*v, y1)], 3, 5, SPEED_LINE.stroke_width(1)))?;
        chart.draw_series(std::iter::once(
            EmptyElement::at((*v, y0))
                + Text::new(name.to_string(), (3, -18 - 16 * row), (FONT, 14).into_font().color(&BLACK)),
        ))?;
    }
    Ok(())
}

/// Pratt gust lines from (0, 1), their Ude, and the outline joining their ends.
fn draw_pratt_gusts<DB: DrawingBackend>(chart: &mut VnChart<'_, DB>, d: &VnDiagram) -> Drawn<DB> {
    let lines = d.gust_lines();
    for (i, g) in lines.iter().enumerate() {
        for end in [1.0 + g.delta_n, 1.0 - g.delta_n] {
            let s = chart.draw_series(DashedLineSeries::new(
                [(0.0, 1.0), (g.v_eas_mps, end)],
                6,
                4,
                GUST.stroke_width(1),
            ))?;
            if i == 0 && end > 1.0 {
                s.label("Pratt gust lines 1 ± Δn")
                    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], GUST.stroke_width(2)));
            }
        }
        let label = format!("{} {:.1} ft/s", g.speed.name(), g.ude_eas_mps / crate::envelope::us_units::FOOT_M);
        chart.draw_series(std::iter::once(
            EmptyElement::at((g.v_eas_mps, 1.0 + g.delta_n))
                + Circle::new((0, 0), 3, GUST.filled())
                + Text::new(label, (6, 2), (FONT, 13).into_font().color(&GUST)),
        ))?;
    }
    chart.draw_series(LineSeries::new(d.gust_outline(), GUST.stroke_width(1)))?;
    Ok(())
}

/// 25.341(a) tuned discrete gust at VC and VD (when computed): 1 ± Δn_tuned, H and Uds.
fn draw_tuned_gusts<DB: DrawingBackend>(chart: &mut VnChart<'_, DB>, d: &VnDiagram) -> Drawn<DB> {
    let tuned: Vec<_> = [&d.tuned_vc, &d.tuned_vd].into_iter().flatten().collect();
    for (i, t) in tuned.iter().enumerate() {
        for end in [1.0 + t.delta_n, 1.0 - t.delta_n] {
            let s = chart.draw_series(std::iter::once(TriangleMarker::new((t.v_eas_mps, end), 6, TUNED.filled())))?;
            if i == 0 && end > 1.0 {
                s.label("25.341(a) tuned gust 1 ± Δn")
                    .legend(|(x, y)| TriangleMarker::new((x + 10, y), 6, TUNED.filled()));
            }
        }
        chart.draw_series(std::iter::once(
            EmptyElement::at((t.v_eas_mps, 1.0 - t.delta_n))
                + Text::new(
                    format!(
                        "H {:.0} m, Uds {:.1} ft/s",
                        t.h_tuned_m,
                        t.uds_eas_mps / crate::envelope::us_units::FOOT_M
                    ),
                    // the VD label goes left of its marker, inside the plot
                    if i == 0 { (8, 4) } else { (-150, 4) },
                    (FONT, 12).into_font().color(&TUNED),
                ),
        ))?;
    }
    Ok(())
}

/// The maneuver envelope, the stall corner VS1·√n_pos (when the design VA is elsewhere) and
/// the corners A, C, D, E, F, H.
fn draw_maneuver_envelope<DB: DrawingBackend>(chart: &mut VnChart<'_, DB>, d: &VnDiagram) -> Drawn<DB> {
    chart
        .draw_series(LineSeries::new(d.maneuver_outline(), MANEUVER.stroke_width(3)))?
        .label("maneuver envelope")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], MANEUVER.stroke_width(3)));

    // The stall corner VS1·√n_pos, when the design VA is elsewhere (a given VA).
    if (d.va_eas_mps - d.va_min_eas_mps).abs() > 1e-6 * d.va_min_eas_mps && d.va_min_eas_mps < d.vd_eas_mps {
        chart.draw_series(std::iter::once(
            EmptyElement::at((d.va_min_eas_mps, d.n_pos))
                + Circle::new((0, 0), 4, MANEUVER.stroke_width(2))
                + Text::new("VS1·√n", (-20, -20), (FONT, 13).into_font().color(&MANEUVER)),
        ))?;
    }

    for c in &d.corners {
        let offset = match c.label {
            "A" => (-16, -20),
            "C" => (4, -20),
            "D" => (6, -20),
            "E" => (6, 2),
            "F" => (4, 4),
            _ => (-16, 4),
        };
        chart.draw_series(std::iter::once(
            EmptyElement::at((c.v_eas_mps, c.n))
                + Circle::new((0, 0), 4, BLACK.filled())
                + Text::new(c.label.to_string(), offset, (FONT, 17).into_font().color(&BLACK)),
        ))?;
    }
    Ok(())
}

/// The key numbers of `d` in two lines under its chart.
fn draw_notes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    d: &VnDiagram,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let vb = match d.vb_eas_mps {
        Some(v) => format!("VB {v:.1} ({})  ", if d.vb_given { "given" } else { "25.335(d) min" }),
        None => String::new(),
    };
    let dn_vb = d.dn_vb.map(|dn| format!("VB {dn:.3}  ")).unwrap_or_default();
    let tuned = match (&d.tuned_vc, &d.tuned_vd) {
        (Some(c), Some(v)) => {
            format!("   |   tuned dn: VC {:.3}  VD {:.3} (H {:.0} m)", c.delta_n, v.delta_n, c.h_tuned_m)
        }
        _ => String::new(),
    };
    let warnings = match d.warnings.len() {
        0 => String::new(),
        k => format!("   |   {k} warning(s): see the report"),
    };
    let lines = [
        format!(
            "n_pos {:.3}  n_neg {:.3}  n(VD) {:.3}   |   VS1 {:.1}  VA {:.1}  {vb}VC {:.1}  VD {:.1} m/s EAS",
            d.n_pos, d.n_neg, d.n_neg_at_vd, d.vs1_eas_mps, d.va_eas_mps, d.vc_eas_mps, d.vd_eas_mps
        ),
        format!(
            "rho {:.4} kg/m3  mu {:.2}  Kg {:.4}   |   gust dn: {dn_vb}VC {:.3}  VD {:.3}{tuned}{warnings}",
            d.rho_kg_m3, d.mu, d.kg, d.dn_vc, d.dn_vd
        ),
    ];
    for (i, line) in lines.iter().enumerate() {
        area.draw(&Text::new(line.clone(), (64, 2 + 18 * i as i32), (FONT, 14).into_font().color(&BLACK)))?;
    }
    Ok(())
}
