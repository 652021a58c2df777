//! Reader for airfoil coordinate files (Selig, Lednicer, OpenVSP `.af`) and the section
//! thickness a wing box needs: t/c at any chord fraction, the maximum, and spar depths.
//!
//! # Source of the formats (formats doc §4)
//! - **Selig** (UIUC `coord_seligFmt`, XFOIL): a name line, then `x y` pairs in one loop
//!   trailing edge → upper surface → leading edge → lower surface → trailing edge.
//! - **Lednicer**: a name line, `NU NL` (two numbers > 1, e.g. `61.0 61.0`), then the upper
//!   surface LE → TE (NU points) and the lower surface LE → TE (NL points), blank lines between.
//! - **OpenVSP `.af`** (`FileAirfoil::ReadVspAirfoil`): a first line holding `AIRFOIL FILE`
//!   (OpenVSP's `FileAirfoil::ReadFile` test: `DEMO GEOM AIRFOIL FILE`, `TNR1208 GEOM AIRFOIL
//!   FILE`), the name, the
//!   symmetry flag (`0 Sym Flag …`), `NU Num Pnts Upper`, `NL Num Pnts Lower`, then the upper
//!   and lower surfaces LE → TE (only the upper one when the flag is 1; the lower is its mirror).
//!
//! `#` comment lines, blank lines, `\r\n`, `.5`-style numbers and Fortran `D` exponents are
//! accepted. The Selig/Lednicer choice follows the doc's rule: a second line holding two
//! numbers both > 1 means Lednicer.
//!
//! # Normalisation and thickness
//! The leading edge is the point of minimum x, the chord runs from it to the maximum x, and
//! the coordinates are shifted so the LE is at (0, 0) and divided by that chord. The loop is
//! split at the LE into two surfaces with x increasing; the one with the larger mean y is the
//! upper. The thickness at x/c is `y_upper(x/c) − y_lower(x/c)`, each surface interpolated
//! linearly between its points; the maximum is searched over every point of both surfaces
//! (the thickness is piecewise linear between them, so its maximum is at one of them).

use crate::error::InputError;
use crate::input::text::{
    decode, file_error, is_blank, line_error, numbered_lines, parse_number, shorten, tokens, Fields,
};

/// Which coordinate-file layout.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AirfoilFormat {
    /// One loop TE → upper → LE → lower → TE.
    Selig,
    /// `NU NL`, then the two surfaces LE → TE.
    Lednicer,
    /// OpenVSP `.af`.
    OpenVspAf,
}

/// An airfoil normalised to unit chord, split at the leading edge.
#[derive(Debug, Clone, PartialEq)]
pub struct Airfoil {
    /// The name line.
    pub name: String,
    /// The layout read.
    pub format: AirfoilFormat,
    /// Upper surface (x/c, y/c), LE first, x increasing.
    pub upper: Vec<(f64, f64)>,
    /// Lower surface (x/c, y/c), LE first, x increasing.
    pub lower: Vec<(f64, f64)>,
    /// The chord in file units before normalisation (1 for a normalised file).
    pub file_chord: f64,
}

/// Spar depths at a station ([`Airfoil::spar_depths`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SparDepths {
    /// Front spar depth \[m\].
    pub h_front_m: f64,
    /// Rear spar depth \[m\].
    pub h_rear_m: f64,
    /// Airfoil thickness at the front spar, t/c [-] (before any `t_c` scaling).
    pub t_c_front: f64,
    /// Airfoil thickness at the rear spar, t/c [-].
    pub t_c_rear: f64,
    /// The thickness scale applied: `t_c / t_c_max(airfoil)`, or 1.
    pub thickness_scale: f64,
    /// Mean depth of the contour between the spars, (1/(x_r − x_f)) ∫ t(x) dx · c · scale \[m\]:
    /// the outer-mould-line depth the covers follow (docs/method.md §6.2).
    pub mean_box_depth_m: f64,
}

/// A point with the line it came from.
type LinePoint = (f64, f64, usize);

/// Read an airfoil file of any of the three layouts.
///
/// ```
/// use wingbox::input::airfoil::read_airfoil;
///
/// // A diamond section (Selig order: TE, upper, LE, lower, TE), 10 % thick at mid-chord.
/// let dat = "DIAMOND\n1.0 0.0\n0.5 0.05\n0.0 0.0\n0.5 -0.05\n1.0 0.0\n";
/// let a = read_airfoil(dat.as_bytes(), "diamond.dat").unwrap();
/// assert!((a.thickness_at(0.25).unwrap() - 0.05).abs() < 1e-12);
/// assert_eq!(a.max_thickness(), (0.1, 0.5));
/// let d = a.spar_depths(2.0, 0.25, 0.75, None).unwrap();
/// assert!((d.h_front_m - 0.1).abs() < 1e-12 && (d.h_rear_m - 0.1).abs() < 1e-12);
/// ```
pub fn read_airfoil(bytes: &[u8], file: &str) -> Result<Airfoil, InputError> {
    let text = decode(bytes);
    let lines: Vec<(usize, &str)> =
        numbered_lines(&text).into_iter().filter(|(_, l)| !l.trim_start().starts_with('#')).collect();
    let content: Vec<(usize, &str)> = lines.iter().copied().filter(|(_, l)| !is_blank(l)).collect();
    let Some(&(first_n, first)) = content.first() else {
        return Err(file_error(file, "the airfoil file is empty"));
    };
    let point = |n: usize, l: &str| -> Result<LinePoint, InputError> {
        let f = Fields::whitespace(file, n, l);
        f.expect_len(2, "an airfoil coordinate line 'x y'")?;
        Ok((f.number(0, "x")?, f.number(1, "y")?, n))
    };
    let is_pair = |l: &str| {
        let t = tokens(l);
        t.len() == 2 && t.iter().all(|x| parse_number(x).is_some())
    };
    if first.contains("AIRFOIL FILE") {
        // OpenVSP .af
        let get = |k: usize| content.get(k).copied();
        let (name_n, name) =
            get(1).ok_or_else(|| line_error(file, first_n, "expected the airfoil name after this line"))?;
        let int_at = |k: usize, what: &str| -> Result<usize, InputError> {
            let (n, l) = get(k).ok_or_else(|| line_error(file, name_n, format!("the file ends before '{what}'")))?;
            let t = tokens(l);
            t.first().and_then(|x| x.parse::<usize>().ok()).ok_or_else(|| {
                line_error(
                    file,
                    n,
                    format!("expected '{what}' as a whole number first on the line, found '{}'", shorten(l.trim(), 40)),
                )
            })
        };
        let sym = int_at(2, "Sym Flag")?;
        let nu = int_at(3, "Num Pnts Upper")?;
        let nl = int_at(4, "Num Pnts Lower")?;
        let pts: Vec<LinePoint> = content.iter().skip(5).map(|&(n, l)| point(n, l)).collect::<Result<_, _>>()?;
        let (upper, lower) = if sym == 1 && pts.len() == nu {
            let up = pts.clone();
            let low = pts.iter().map(|&(x, y, n)| (x, -y, n)).collect();
            (up, low)
        } else {
            let total = nu.saturating_add(nl);
            if pts.len() != total {
                let at = content.last().map(|l| l.0).unwrap_or(first_n);
                return Err(line_error(
                    file,
                    at,
                    format!("expected Num Pnts Upper + Lower = {nu} + {nl} = {total} points, found {}", pts.len()),
                ));
            }
            let (u, l) = pts.split_at(nu);
            (u.to_vec(), l.to_vec())
        };
        return finish(file, name.trim(), AirfoilFormat::OpenVspAf, upper, lower);
    }
    let (name, data): (&str, &[(usize, &str)]) =
        if is_pair(first) { ("", &content[..]) } else { (first.trim(), content.get(1..).unwrap_or(&[])) };
    let lednicer_counts = data.first().and_then(|&(n, l)| {
        let t = tokens(l);
        match (t.first().and_then(|x| parse_number(x)), t.get(1).and_then(|x| parse_number(x)), t.len()) {
            (Some(a), Some(b), 2) if a > 1.0 && b > 1.0 => Some((a, b, n)),
            _ => None,
        }
    });
    if let Some((nu, nl, counts_line)) = lednicer_counts {
        let whole = |v: f64| (v.fract() == 0.0 && v <= 1e6).then_some(v as usize);
        let (Some(nu), Some(nl)) = (whole(nu), whole(nl)) else {
            return Err(line_error(file, counts_line, "expected the Lednicer point counts 'NU NL' as whole numbers"));
        };
        let pts: Vec<LinePoint> = data.iter().skip(1).map(|&(n, l)| point(n, l)).collect::<Result<_, _>>()?;
        if pts.len() != nu + nl {
            let at = data.last().map(|l| l.0).unwrap_or(counts_line);
            return Err(line_error(
                file,
                at,
                format!(
                    "expected NU + NL = {nu} + {nl} = {} points (counts at line {counts_line}), found {}",
                    nu + nl,
                    pts.len()
                ),
            ));
        }
        let (u, l) = pts.split_at(nu);
        return finish(file, name, AirfoilFormat::Lednicer, u.to_vec(), l.to_vec());
    }
    // Selig: one loop, split at the minimum x.
    let pts: Vec<LinePoint> = data.iter().map(|&(n, l)| point(n, l)).collect::<Result<_, _>>()?;
    if pts.len() < 3 {
        return Err(file_error(file, format!("expected at least 3 coordinate points, found {}", pts.len())));
    }
    let le = pts.iter().enumerate().min_by(|a, b| a.1 .0.total_cmp(&b.1 .0)).map(|(i, _)| i).unwrap_or(0);
    let mut upper: Vec<LinePoint> = pts.get(..=le).unwrap_or(&[]).to_vec();
    upper.reverse();
    let lower: Vec<LinePoint> = pts.get(le..).unwrap_or(&[]).to_vec();
    finish(file, name, AirfoilFormat::Selig, upper, lower)
}

/// Normalise to unit chord, check that both surfaces run LE → TE, and name the upper one.
fn finish(
    file: &str,
    name: &str,
    format: AirfoilFormat,
    upper: Vec<LinePoint>,
    lower: Vec<LinePoint>,
) -> Result<Airfoil, InputError> {
    for (surface, what) in [(&upper, "upper"), (&lower, "lower")] {
        if surface.len() < 2 {
            return Err(file_error(
                file,
                format!("the {what} surface has {} point(s); expected at least 2", surface.len()),
            ));
        }
    }
    let all = upper.iter().chain(lower.iter());
    let (le_x, le_y) = all.clone().min_by(|a, b| a.0.total_cmp(&b.0)).map(|p| (p.0, p.1)).unwrap_or((0.0, 0.0));
    let te_x = all.map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
    let chord = te_x - le_x;
    if chord.is_nan() || chord <= 0.0 {
        return Err(file_error(file, "the coordinates span no chord (every x is the same)"));
    }
    let norm = |s: &[LinePoint]| -> Vec<(f64, f64, usize)> {
        s.iter().map(|&(x, y, n)| ((x - le_x) / chord, (y - le_y) / chord, n)).collect()
    };
    let (u, l) = (norm(&upper), norm(&lower));
    for (surface, what) in [(&u, "upper"), (&l, "lower")] {
        for pair in surface.windows(2) {
            if let [a, b] = pair {
                if b.0 < a.0 {
                    return Err(line_error(
                        file,
                        b.2,
                        format!(
                            "expected x to increase from the leading edge to the trailing edge along the {what} surface, \
                             found x/c = {:.6} after {:.6} (line {})",
                            b.0, a.0, a.2
                        ),
                    ));
                }
            }
        }
    }
    let mean = |s: &[(f64, f64, usize)]| s.iter().map(|p| p.1).sum::<f64>() / s.len().max(1) as f64;
    let (u, l) = if mean(&u) >= mean(&l) { (u, l) } else { (l, u) };
    let strip = |s: Vec<(f64, f64, usize)>| s.into_iter().map(|(x, y, _)| (x, y)).collect();
    Ok(Airfoil { name: name.to_string(), format, upper: strip(u), lower: strip(l), file_chord: chord })
}

/// Linear interpolation on a surface (x increasing); `None` outside its x range.
fn surface_y(surface: &[(f64, f64)], x: f64) -> Option<f64> {
    let first = surface.first()?;
    let last = surface.last()?;
    if !(first.0..=last.0).contains(&x) {
        return None;
    }
    for pair in surface.windows(2) {
        if let [(xa, ya), (xb, yb)] = pair {
            if x <= *xb {
                let dx = xb - xa;
                return Some(if dx > 0.0 { ya + (yb - ya) * (x - xa) / dx } else { *yb });
            }
        }
    }
    Some(last.1)
}

impl Airfoil {
    /// Upper-surface y/c at `x_c` (None outside the surface).
    pub fn upper_at(&self, x_c: f64) -> Option<f64> {
        surface_y(&self.upper, x_c)
    }
    /// Lower-surface y/c at `x_c`.
    pub fn lower_at(&self, x_c: f64) -> Option<f64> {
        surface_y(&self.lower, x_c)
    }
    /// Thickness t/c = y_upper − y_lower at `x_c`, both linearly interpolated; `None` outside
    /// the x range both surfaces cover.
    pub fn thickness_at(&self, x_c: f64) -> Option<f64> {
        Some(self.upper_at(x_c)? - self.lower_at(x_c)?)
    }
    /// Maximum thickness t/c and its position x/c.
    pub fn max_thickness(&self) -> (f64, f64) {
        let mut best = (0.0, 0.0);
        for &(x, _) in self.upper.iter().chain(self.lower.iter()) {
            if let Some(t) = self.thickness_at(x) {
                if t > best.0 {
                    best = (t, x);
                }
            }
        }
        best
    }
    /// Mean thickness t/c of the section between `x0` and `x1` (x/c), by the trapezoid rule on
    /// 400 intervals of the interpolated contour (its error is below 1e-5 of t for the
    /// sections of the samples, against 4000 intervals).
    pub fn mean_thickness_between(&self, x0: f64, x1: f64) -> Option<f64> {
        const N: usize = 400;
        let h = (x1 - x0) / N as f64;
        let mut sum = 0.0;
        for k in 0..=N {
            let t = self.thickness_at(x0 + h * k as f64)?;
            sum += if k == 0 || k == N { 0.5 * t } else { t };
        }
        Some(sum / N as f64)
    }

    /// Spar depths at a station of chord `chord_m` with spars at `front_x_c`, `rear_x_c`:
    /// `h = t(x/c) · chord`, multiplied by `t_c / t_c_max(airfoil)` when a station thickness
    /// ratio `t_c` is given (the section scaled in thickness). Errors say which spar is off
    /// the section.
    pub fn spar_depths(
        &self,
        chord_m: f64,
        front_x_c: f64,
        rear_x_c: f64,
        t_c: Option<f64>,
    ) -> Result<SparDepths, String> {
        let at = |x: f64, which: &str| {
            self.thickness_at(x)
                .ok_or_else(|| format!("the {which} spar at x/c = {x} is outside the section '{}' (0 to 1)", self.name))
        };
        let t_front = at(front_x_c, "front")?;
        let t_rear = at(rear_x_c, "rear")?;
        let scale = match t_c {
            Some(t) => {
                let (t_max, _) = self.max_thickness();
                if t_max.is_nan() || t_max <= 0.0 {
                    return Err(format!("the section '{}' has no thickness to scale", self.name));
                }
                t / t_max
            }
            None => 1.0,
        };
        let mean = self.mean_thickness_between(front_x_c, rear_x_c).unwrap_or(0.5 * (t_front + t_rear));
        Ok(SparDepths {
            h_front_m: t_front * chord_m * scale,
            h_rear_m: t_rear * chord_m * scale,
            t_c_front: t_front,
            t_c_rear: t_rear,
            thickness_scale: scale,
            mean_box_depth_m: mean * chord_m * scale,
        })
    }
}
