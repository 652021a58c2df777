//! The tuned discrete gust as SVG text: per mass case and altitude, Δn against the gust
//! gradient H at VC and VD (with the tuned points and the Pratt values), and Δn(t) of the
//! tuned gusts (with the quasi-steady response of a held airplane for comparison).
//!
//! This module's one job is drawing [`GustStudy`]s with plotters; the caller writes the file.
//!
//! ```
//! let mut ac = wingbox::model::example::rectangular_wing(3);
//! ac.gust_method = wingbox::model::GustMethod::Both;
//! let env = wingbox::envelope::build(&ac).unwrap();
//! let studies = wingbox::envelope::tuned_gust::study(&ac, &env.diagrams, &mut vec![]).unwrap();
//! let svg = wingbox::report::gust_svg::gust_svg(&studies).unwrap();
//! assert!(svg.starts_with("<svg") && svg.contains("gust gradient H [m]"));
//! ```

use crate::envelope::tuned_gust::definition::one_minus_cosine;
use crate::envelope::tuned_gust::{GustStudy, TunedStudy};
use crate::envelope::us_units::{ft_from_m, FOOT_M};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Size of one chart \[px\]; a row holds two.
pub const CHART_SIZE_PX: (u32, u32) = (820, 520);

/// Why a gust SVG could not be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GustSvgError {
    /// Nothing to draw.
    #[error("no tuned-gust study to draw")]
    NoStudies,
    /// The plotting library failed.
    #[error("drawing the gust plot failed: {0}")]
    Draw(String),
}

const VC_COLOUR: RGBColor = RGBColor(31, 90, 180);
const VD_COLOUR: RGBColor = RGBColor(205, 95, 20);
const FONT: &str = "sans-serif";
/// Height of the band of key numbers under each row \[px\].
const NOTES_HEIGHT_PX: u32 = 44;
/// Most points drawn per time history.
const MAX_HISTORY_POINTS: usize = 600;

/// Every study as one row of two charts (Δn(H), Δn(t)), in the order given.
pub fn gust_svg(studies: &[GustStudy]) -> Result<String, GustSvgError> {
    if studies.is_empty() {
        return Err(GustSvgError::NoStudies);
    }
    let row_h = CHART_SIZE_PX.1 + NOTES_HEIGHT_PX;
    let size = (2 * CHART_SIZE_PX.0, row_h * studies.len() as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        for (row, st) in root.split_evenly((studies.len(), 1)).iter().zip(studies) {
            let (charts, notes) = row.split_vertically(CHART_SIZE_PX.1);
            let (left, right) = charts.split_horizontally(CHART_SIZE_PX.0);
            draw_h_sweep(&left, st).map_err(draw_error)?;
            draw_history(&right, st).map_err(draw_error)?;
            draw_notes(&notes, st).map_err(draw_error)?;
        }
        root.present().map_err(draw_error)?;
    }
    crate::report::output_plan::mark_svg(&mut svg);
    Ok(svg)
}

fn draw_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> GustSvgError {
    GustSvgError::Draw(e.to_string())
}

fn title(st: &GustStudy) -> String {
    let d = &st.diagram;
    format!("{} ({:.0} kg) at {:.0} m ({:.0} ft)", d.mass_case, d.mass_kg, d.altitude_m, ft_from_m(d.altitude_m))
}

/// (grid + tuned point, sorted by H) of one speed.
fn sweep_points(t: &TunedStudy) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = t.search.grid.iter().map(|p| (p.h_gradient_m, p.delta_n)).collect();
    pts.push((t.gust.h_tuned_m, t.gust.delta_n));
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    pts
}

/// Δn against H at VC and VD, the tuned points and the Pratt Δn.
fn draw_h_sweep<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    st: &GustStudy,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let d = &st.diagram;
    let series = [("VC", &st.vc, d.dn_vc, VC_COLOUR), ("VD", &st.vd, d.dn_vd, VD_COLOUR)];
    let y_max = series
        .iter()
        .flat_map(|(_, t, pratt, _)| t.search.grid.iter().map(|p| p.delta_n).chain([t.gust.delta_n, *pratt]))
        .fold(0.0, f64::max)
        * 1.25;
    let x_max = st.vc.search.grid.last().map_or(110.0, |p| p.h_gradient_m) * 1.05;
    let mut chart = ChartBuilder::on(area)
        .caption(format!("Δn vs gust gradient — {}", title(st)), (FONT, 19))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(56)
        .build_cartesian_2d(0.0..x_max, 0.0..y_max.max(1e-3))?;
    chart
        .configure_mesh()
        .x_desc("gust gradient H [m]")
        .y_desc("Δn [-]")
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(210, 210, 210))
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 15))
        .draw()?;
    for (name, t, pratt, colour) in &series {
        let pts = sweep_points(t);
        chart
            .draw_series(LineSeries::new(pts.clone(), colour.stroke_width(2)))?
            .label(format!("tuned discrete gust at {name}"))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2)));
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 2, colour.filled())))?;
        chart
            .draw_series(DashedLineSeries::new([(0.0, *pratt), (x_max, *pratt)], 6, 4, colour.stroke_width(1)))?
            .label(format!("Pratt at {name}: Δn {pratt:.3}"))
            .legend(move |(x, y)| {
                EmptyElement::at((x, y))
                    + PathElement::new([(0, 0), (7, 0)], colour.stroke_width(2))
                    + PathElement::new([(12, 0), (19, 0)], colour.stroke_width(2))
            });
        let g = &t.gust;
        let label = format!("H {:.1} m ({:.0} ft)  Δn {:.3}", g.h_tuned_m, ft_from_m(g.h_tuned_m), g.delta_n);
        chart.draw_series(std::iter::once(
            EmptyElement::at((g.h_tuned_m, g.delta_n))
                + Circle::new((0, 0), 6, colour.stroke_width(2))
                + Text::new(
                    label,
                    (if g.h_tuned_m < 0.5 * x_max { 10 } else { -200 }, 10),
                    (FONT, 13).into_font().color(colour),
                ),
        ))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 13))
        .draw()?;
    Ok(())
}

/// Every k-th sample so that at most [`MAX_HISTORY_POINTS`] remain (the last kept).
fn thinned(history: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let k = history.len().div_ceil(MAX_HISTORY_POINTS).max(1);
    let mut out: Vec<(f64, f64)> = history.iter().step_by(k).copied().collect();
    if let Some(&last) = history.last() {
        if out.last() != Some(&last) {
            out.push(last);
        }
    }
    out
}

/// Δn(t) of the tuned gusts and the quasi-steady response of the held airplane.
fn draw_history<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    st: &GustStudy,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let d = &st.diagram;
    let series = [("VC", &st.vc, VC_COLOUR), ("VD", &st.vd, VD_COLOUR)];
    let t_max = series.iter().filter_map(|(_, t, _)| t.search.tuned.history.last().map(|p| p.0)).fold(0.0, f64::max);
    let (mut y_lo, mut y_hi) = (0.0f64, 0.0f64);
    for (_, t, _) in &series {
        for &(_, dn) in &t.search.tuned.history {
            y_lo = y_lo.min(dn);
            y_hi = y_hi.max(dn);
        }
        y_hi = y_hi.max(t.gust.dn_sharp);
    }
    let pad = 0.12 * (y_hi - y_lo).max(1e-3);
    let mut chart = ChartBuilder::on(area)
        .caption(format!("Δn(t) of the tuned gusts — {}", title(st)), (FONT, 19))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(56)
        .build_cartesian_2d(0.0..t_max.max(1e-3), (y_lo - pad)..(y_hi + pad))?;
    chart
        .configure_mesh()
        .x_desc("time from gust entry t [s]")
        .y_desc("Δn [-]")
        .y_label_formatter(&|v| format!("{:.2}", if v.abs() < 1e-9 { 0.0 } else { *v }))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(210, 210, 210))
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 15))
        .draw()?;
    chart.draw_series(LineSeries::new([(0.0, 0.0), (t_max, 0.0)], BLACK.stroke_width(1)))?;
    let v_tas = |v_eas: f64| v_eas / d.sigma.sqrt();
    for (name, t, colour) in &series {
        let g = &t.gust;
        chart
            .draw_series(LineSeries::new(thinned(&t.search.tuned.history), colour.stroke_width(2)))?
            .label(format!("{name}: H {:.1} m, Uds {:.2} ft/s EAS", g.h_tuned_m, g.uds_eas_mps / FOOT_M))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2)));
        // Held airplane, quasi-steady lift: Δn_sharp (1 − cos(π V t/H))/2 over the gust.
        let v = v_tas(g.v_eas_mps);
        let t_gust = 2.0 * g.h_tuned_m / v;
        let qs: Vec<(f64, f64)> = (0..=200)
            .map(|i| t_gust * i as f64 / 200.0)
            .map(|tt| (tt, one_minus_cosine(g.dn_sharp, v * tt, g.h_tuned_m)))
            .collect();
        chart
            .draw_series(DashedLineSeries::new(qs, 5, 4, colour.mix(0.6).stroke_width(1)))?
            .label(format!("{name}: held airplane, quasi-steady lift"))
            .legend(move |(x, y)| {
                EmptyElement::at((x, y))
                    + PathElement::new([(0, 0), (7, 0)], colour.stroke_width(2))
                    + PathElement::new([(12, 0), (19, 0)], colour.stroke_width(2))
            });
        let peak_dn = if g.rebound { -g.delta_n } else { g.delta_n };
        chart.draw_series(std::iter::once(
            EmptyElement::at((g.t_peak_s, peak_dn))
                + Circle::new((0, 0), 5, colour.filled())
                + Text::new(
                    format!("{:.3} at {:.2} s", peak_dn, g.t_peak_s),
                    (8, -16),
                    (FONT, 13).into_font().color(colour),
                ),
        ))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 13))
        .draw()?;
    Ok(())
}

/// The key numbers of a study under its row.
fn draw_notes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    st: &GustStudy,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let d = &st.diagram;
    let line = |name: &str, t: &TunedStudy, pratt: f64, v: f64| {
        let g = &t.gust;
        format!(
            "{name} {v:.1} m/s EAS: Uref {:.2} ft/s, tuned H {:.1} m, Uds {:.2} ft/s, Δn {:.3} (Δn/Δn_sharp {:.3}) | Pratt Δn {:.3} | ratio {:.3}",
            g.uref_eas_mps / FOOT_M,
            g.h_tuned_m,
            g.uds_eas_mps / FOOT_M,
            g.delta_n,
            g.delta_n / g.dn_sharp,
            pratt,
            g.delta_n / pratt
        )
    };
    let lines = [
        format!(
            "μ {:.2}  Fg {:.4}  Kg {:.4}   |   {}",
            d.mu,
            st.vc.gust.fg,
            d.kg,
            line("VC", &st.vc, d.dn_vc, d.vc_eas_mps)
        ),
        format!("rigid airplane, plunge only, Wagner/Küssner lift   |   {}", line("VD", &st.vd, d.dn_vd, d.vd_eas_mps)),
    ];
    for (i, text) in lines.iter().enumerate() {
        area.draw(&Text::new(text.clone(), (64, 2 + 18 * i as i32), (FONT, 14).into_font().color(&BLACK)))?;
    }
    Ok(())
}
