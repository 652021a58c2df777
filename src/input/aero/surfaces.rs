//! The main-wing choice shared by the aero readers: every lifting surface a file holds is
//! described by its geometry ([`Candidate`]: name, planform area, whether it has its mirror
//! half, whether it stands vertical), and [`choose_main_wing`] picks the one a wing-box sizing
//! means when the user names none, saying why and listing what it passed over.
//!
//! # Rule (docs/method.md §5.8)
//! 1. Vertical surfaces are never chosen by default. A surface is vertical when its strips
//!    spread more in z than in y (VSPAERO `Zavg`, AVL 3.40 `Zle`), or, where the file has no z,
//!    when they all lie at one span position (their y spread is under a tenth of their mean
//!    chord: a fin of a 13/14-column `.lod` or an AVL 3.3x file), or (XFLR5, which writes no z)
//!    when the table is named `Fin`.
//! 2. Of the others, those with their mirror half (both halves in the file, a `YDUPLICATE`
//!    copy, a mirrored VSPAERO set) come first: a main wing is symmetric, a lone half is a fin
//!    or a one-sided export.
//! 3. The largest planform area wins; within 1 % of it, a surface named `Wing`, `WingGeom` or
//!    `Main Wing` wins, then the first in the file.

use crate::error::InputError;
use crate::input::text::file_error;

/// One lifting surface of an aero file, as the main-wing choice sees it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Candidate {
    /// How messages name it: `sets 1, 2 'WingGeom'`, `surface 1 'Wing' with 2 'Wing (YDUP)'`.
    pub label: String,
    /// Its name in the file (empty when it has none).
    pub name: String,
    /// Planform area of every half the file holds, Σ c·Δy, in file units².
    pub area: f64,
    /// Both halves are in the file.
    pub mirrored: bool,
    /// Why it stands vertical, when it does.
    pub vertical: Option<String>,
}

impl Candidate {
    /// A name that says "this is the wing": `Wing`, `WingGeom`, `Main Wing` (case-insensitive).
    fn named_wing(&self) -> bool {
        let n = self.name.trim().to_ascii_lowercase();
        n == "wing" || n == "winggeom" || n == "main wing"
    }

    /// `sets 3, 4 'HTail' (area 24.6, both halves)`.
    fn summary(&self) -> String {
        let shape = match &self.vertical {
            Some(why) => format!("vertical: {why}"),
            None if self.mirrored => "both halves".to_string(),
            None => "one half".to_string(),
        };
        format!("{} (area {}, {shape})", self.label, short(self.area))
    }
}

/// A number in 5 significant digits for messages.
fn short(v: f64) -> String {
    if v.abs() < 1e-9 || !v.is_finite() {
        return if v.is_finite() { "0".to_string() } else { format!("{v}") };
    }
    let digits = (4 - v.abs().log10().floor() as i32).clamp(0, 12) as usize;
    format!("{v:.digits$}")
}

/// Whether strips at span positions `y` (and heights `z`, when the file has them) with chords
/// `chord` stand vertical (rule 1 of the module doc); the reason, in words, when they do.
pub(crate) fn vertical_reason(y: &[f64], z: Option<&[f64]>, chord: &[f64]) -> Option<String> {
    let spread = |v: &[f64]| {
        let (lo, hi) = v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
        if hi >= lo {
            hi - lo
        } else {
            0.0
        }
    };
    let dy = spread(y);
    if let Some(z) = z {
        let dz = spread(z);
        if dz > dy {
            return Some(format!("its strips spread {} in z and {} in y", short(dz), short(dy)));
        }
    }
    let mean_chord = if chord.is_empty() { 0.0 } else { chord.iter().sum::<f64>() / chord.len() as f64 };
    if y.len() >= 2 && dy < 0.1 * mean_chord {
        return Some(format!(
            "its {} strips all lie at y = {} (within {}), so they stand in a vertical plane",
            y.len(),
            short(y.first().copied().unwrap_or(0.0)),
            short(dy)
        ));
    }
    None
}

/// Planform area Σ c·Δy of strips at span positions `s` (any order, one or both halves) with
/// chords `chord` and widths `width` where the file gives them; otherwise each strip is as wide
/// as the distance between the midpoints to its neighbours (the end strips as wide as their
/// neighbour spacing). Good for ranking surfaces, not for loads.
pub(crate) fn planform_area(s: &[f64], chord: &[f64], width: &[Option<f64>]) -> f64 {
    if width.len() == s.len() && width.iter().all(|w| w.is_some()) {
        return chord.iter().zip(width).map(|(c, w)| c * w.unwrap_or(0.0)).sum();
    }
    let mut idx: Vec<usize> = (0..s.len()).collect();
    idx.sort_by(|&a, &b| s.get(a).copied().unwrap_or(0.0).total_cmp(&s.get(b).copied().unwrap_or(0.0)));
    let at = |k: usize| idx.get(k).and_then(|&i| s.get(i)).copied().unwrap_or(0.0);
    let n = idx.len();
    let mut area = 0.0;
    for k in 0..n {
        let left = if k > 0 { 0.5 * (at(k) - at(k - 1)) } else { 0.5 * (at(k + 1) - at(k)) };
        let right = if k + 1 < n { 0.5 * (at(k + 1) - at(k)) } else { 0.5 * (at(k) - at(k.saturating_sub(1))) };
        let c = idx.get(k).and_then(|&i| chord.get(i)).copied().unwrap_or(0.0);
        if (left + right).is_finite() {
            area += c * (left + right).abs();
        }
    }
    area
}

/// The main wing among `candidates` (module doc): its index, and a sentence saying how it was
/// chosen and what else the file holds (empty when the file holds one surface). An error when
/// every surface stands vertical.
pub(crate) fn choose_main_wing(file: &str, candidates: &[Candidate]) -> Result<(usize, String), InputError> {
    let list = || candidates.iter().map(Candidate::summary).collect::<Vec<_>>().join("; ");
    let lifting: Vec<usize> = (0..candidates.len()).filter(|&i| candidates[i].vertical.is_none()).collect();
    let mirrored: Vec<usize> = lifting.iter().copied().filter(|&i| candidates[i].mirrored).collect();
    let pool = if mirrored.is_empty() { &lifting } else { &mirrored };
    let Some(largest) = pool.iter().map(|&i| candidates[i].area).filter(|a| a.is_finite()).reduce(f64::max) else {
        return Err(file_error(file, format!("no lifting surface to take as the wing: the file holds {}", list()))
            .with_hint("name the surface to read (--surface or aero_surface: a number or a name)"));
    };
    let near: Vec<usize> = pool.iter().copied().filter(|&i| candidates[i].area >= 0.99 * largest).collect();
    let chosen = near.iter().copied().find(|&i| candidates[i].named_wing()).or(near.first().copied());
    let Some(chosen) = chosen else {
        return Err(file_error(file, format!("no lifting surface to take as the wing: the file holds {}", list())));
    };
    if candidates.len() == 1 {
        return Ok((chosen, String::new()));
    }
    let why = if mirrored.is_empty() {
        "the largest lifting surface (none has its mirror half in the file)"
    } else {
        "the largest lifting surface with its mirror half"
    };
    let label = candidates.get(chosen).map(|c| c.label.clone()).unwrap_or_default();
    Ok((
        chosen,
        format!(
            "{label} taken as the main wing, {why}; the file holds {} (choose another with --surface or aero_surface)",
            list()
        ),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(label: &str, area: f64, mirrored: bool, vertical: bool) -> Candidate {
        Candidate {
            label: label.into(),
            name: label.into(),
            area,
            mirrored,
            vertical: vertical.then(|| "test".to_string()),
        }
    }

    #[test]
    fn largest_mirrored_non_vertical_wins() {
        let v = [c("htail", 20.0, true, false), c("wing", 100.0, true, false), c("fin", 300.0, false, true)];
        let (i, why) = choose_main_wing("f", &v).unwrap();
        assert_eq!(i, 1);
        assert!(
            why.starts_with("wing taken as the main wing, the largest lifting surface with its mirror half"),
            "{why}"
        );
        assert!(why.contains("fin (area 300.00, vertical: test)"), "{why}");
        // A lone half is passed over for a smaller mirrored surface.
        let v = [c("half", 100.0, false, false), c("tail", 10.0, true, false)];
        assert_eq!(choose_main_wing("f", &v).unwrap().0, 1);
        // Within 1 %: the one named Wing.
        let v = [c("Canard", 100.0, true, false), c("Wing", 99.5, true, false)];
        assert_eq!(choose_main_wing("f", &v).unwrap().0, 1);
        let e = choose_main_wing("f", &[c("fin", 1.0, false, true)]).unwrap_err();
        assert!(e.to_string().contains("no lifting surface to take as the wing"), "{e}");
        assert_eq!(choose_main_wing("f", &[c("w", 1.0, false, false)]).unwrap(), (0, String::new()));
    }

    #[test]
    fn vertical_by_z_or_by_one_span_position() {
        // A fin of the wyattkac .lod (set 5): y = 0, z from 0.11 to 2.41, chords about 0.7.
        let y = [0.0, 0.0, 0.0];
        let z = [0.11368, 1.26324, 2.41102];
        let ch = [1.08639, 0.70296, 0.31953];
        assert!(vertical_reason(&y, Some(&z), &ch).unwrap().contains("in z"));
        assert!(vertical_reason(&y, None, &ch).unwrap().contains("all lie at y = 0"));
        assert_eq!(vertical_reason(&[0.3, 3.2, 6.2], Some(&[0.0, 0.0, 0.0]), &[3.0, 2.0, 0.9]), None);
        // Σ c·Δy with midpoint widths: 0.5·1 + 1·1 + 0.5·1 (+ the end halves) = 3 for unit chords at 0, 1, 2.
        assert_eq!(planform_area(&[2.0, 0.0, 1.0], &[1.0, 1.0, 1.0], &[None, None, None]), 3.0);
        assert_eq!(planform_area(&[0.0, 1.0], &[2.0, 2.0], &[Some(0.5), Some(0.5)]), 2.0);
    }
}
