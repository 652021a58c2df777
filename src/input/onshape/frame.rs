//! The CAD frame of an export, given once: where the aircraft-axes origin is in CAD
//! coordinates, which CAD axis each aircraft axis is, and the CAD length unit ([`CadFrame`]).
//! A CAD point p becomes `R·(p − origin)·unit` in the aircraft axes (x aft, y starboard, z up;
//! docs/design.md §3), an inertia tensor `R·I·Rᵀ` (a rotation of axes; Beer & Johnston,
//! Vector Mechanics for Engineers, §9.16).

use crate::input::units::{to_si, Dimension};

/// The CAD frame relative to the aircraft axes.
#[derive(Debug, Clone, PartialEq)]
pub struct CadFrame {
    /// The aircraft-axes origin in CAD coordinates (CAD units).
    pub origin: [f64; 3],
    /// Row k: the aircraft axis k (x, y, z) as a CAD unit vector (a signed CAD axis).
    pub axes: [[f64; 3]; 3],
    /// Metres per CAD length unit.
    pub unit_m: f64,
    /// The frame in words, for messages.
    pub description: String,
}

impl Default for CadFrame {
    /// The CAD axes are the aircraft axes, origin 0, metres.
    fn default() -> Self {
        CadFrame {
            origin: [0.0; 3],
            axes: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            unit_m: 1.0,
            description: "CAD axes taken as the aircraft axes (x aft, y starboard, z up), origin 0, m".into(),
        }
    }
}

impl CadFrame {
    /// A frame from its three parts as a user writes them: `origin` `"x,y,z"` in CAD units,
    /// `axes` `"+x,+y,+z"` (the CAD axis, with its sign, that is the aircraft's x, y and z: e.g.
    /// `-z,+x,+y`), `unit` a length unit (`mm`). `None` keeps the default part. An error says
    /// which part is wrong.
    pub fn parse(origin: Option<&str>, axes: Option<&str>, unit: Option<&str>) -> Result<CadFrame, String> {
        let mut f = CadFrame::default();
        if origin.is_none() && axes.is_none() && unit.is_none() {
            return Ok(f);
        }
        if let Some(o) = origin {
            let v: Vec<f64> = o
                .split(',')
                .map(|s| crate::input::table::parse_number(s).ok_or(()))
                .collect::<Result<_, _>>()
                .map_err(|_| format!("CAD origin: expected three numbers 'x,y,z', found '{o}'"))?;
            f.origin = match v.as_slice() {
                [x, y, z] => [*x, *y, *z],
                _ => return Err(format!("CAD origin: expected three numbers 'x,y,z', found '{o}'")),
            };
        }
        if let Some(a) = axes {
            let rows: Vec<[f64; 3]> = a.split(',').map(axis).collect::<Result<_, _>>()?;
            let [x, y, z] = rows.as_slice() else {
                return Err(format!("CAD axes: expected three axes such as '+x,+y,+z', found '{a}'"));
            };
            let det = x[0] * (y[1] * z[2] - y[2] * z[1]) - x[1] * (y[0] * z[2] - y[2] * z[0])
                + x[2] * (y[0] * z[1] - y[1] * z[0]);
            if (det - 1.0).abs() > 1e-12 {
                return Err(format!(
                    "CAD axes '{a}': expected a right-handed set of three different axes (x × y = z), found determinant {det}"
                ));
            }
            f.axes = [*x, *y, *z];
        }
        if let Some(u) = unit {
            f.unit_m = to_si(1.0, Some(u), Dimension::Length).map_err(|m| format!("CAD unit: {m}"))?;
        }
        f.description = format!(
            "CAD frame: aircraft origin at ({}, {}, {}) CAD, aircraft x, y, z = CAD {}, CAD unit {} m",
            f.origin[0],
            f.origin[1],
            f.origin[2],
            axes.unwrap_or("+x,+y,+z"),
            f.unit_m
        );
        Ok(f)
    }

    /// A CAD point in the aircraft axes \[m\].
    pub fn point(&self, p: [f64; 3]) -> [f64; 3] {
        let d = [p[0] - self.origin[0], p[1] - self.origin[1], p[2] - self.origin[2]];
        self.axes.map(|r| (r[0] * d[0] + r[1] * d[1] + r[2] * d[2]) * self.unit_m)
    }

    /// An inertia tensor (CAD axes, `mass_and_length²` already SI) in the aircraft axes,
    /// as `Ixx, Iyy, Izz, Ixy, Ixz, Iyz`.
    pub fn inertia(&self, i: [[f64; 3]; 3]) -> [f64; 6] {
        let r = &self.axes;
        let mut out = [[0.0; 3]; 3];
        for (a, row) in out.iter_mut().enumerate() {
            for (b, cell) in row.iter_mut().enumerate() {
                *cell =
                    (0..3).flat_map(|k| (0..3).map(move |l| (k, l))).map(|(k, l)| r[a][k] * i[k][l] * r[b][l]).sum();
            }
        }
        [out[0][0], out[1][1], out[2][2], out[0][1], out[0][2], out[1][2]]
    }
}

/// `+x`, `-y`, `z` as a unit vector.
fn axis(s: &str) -> Result<[f64; 3], String> {
    let t = s.trim().to_ascii_lowercase();
    let (sign, name) = match t.strip_prefix('-') {
        Some(rest) => (-1.0, rest),
        None => (1.0, t.strip_prefix('+').unwrap_or(&t)),
    };
    match name {
        "x" => Ok([sign, 0.0, 0.0]),
        "y" => Ok([0.0, sign, 0.0]),
        "z" => Ok([0.0, 0.0, sign]),
        _ => Err(format!("CAD axes: expected +x, -x, +y, -y, +z or -z, found '{}'", s.trim())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cad_frame_moves_rotates_and_scales() {
        // CAD: x forward, y up, z starboard, in mm, the aircraft origin at CAD (1000, 0, 0):
        // aircraft x (aft) = CAD −x, y (starboard) = CAD +z, z (up) = CAD +y
        let f = CadFrame::parse(Some("1000,0,0"), Some("-x,+z,+y"), Some("mm")).unwrap();
        assert_eq!(f.point([0.0, 200.0, 3000.0]), [1.0, 3.0, 0.2]);
        // an inertia about CAD x (the roll axis) stays about aircraft x; CAD y (up) becomes z
        let i = f.inertia([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]);
        assert_eq!(i, [1.0, 3.0, 2.0, 0.0, 0.0, 0.0]);
        assert!(CadFrame::parse(None, Some("+x,+x,+z"), None).unwrap_err().contains("right-handed"));
        assert!(CadFrame::parse(None, Some("+x,+z,+y"), None).unwrap_err().contains("determinant -1"));
        assert!(CadFrame::parse(Some("1,2"), None, None).unwrap_err().contains("three numbers"));
        assert!(CadFrame::parse(None, None, Some("kg")).unwrap_err().starts_with("CAD unit:"));
    }
}
