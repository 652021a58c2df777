//! The condensed beam of an aircraft's half wing: section stiffness of the sized (or
//! as-designed) box at each station, the running masses of a mass case (structure, fuel) and
//! its point masses, along the reference axis; and the nodal loads that reproduce a case's
//! bending-moment and torque diagrams.

use serde::Serialize;

use super::{BeamError, BeamLoads, BeamModel, BeamPointMass};
use crate::input::aircraft::interpolate_station;
use crate::model::{Aircraft, BoxSection, MassCase};
use crate::sizing::mass::StationThickness;
use crate::sizing::stiffness::{section_stiffness, SectionModuli, SectionStiffness, SectionThicknesses, StiffnessError};

/// Distance along the reference axis from the root station to each station [m]: the axis is
/// the polyline through the reference points (x_ref, y), so for an unswept axis this is y − y_root.
pub fn axis_positions_m(ac: &Aircraft, sections: &[BoxSection]) -> Vec<f64> {
    let mut s = Vec::with_capacity(sections.len());
    let mut acc = 0.0;
    for i in 0..sections.len() {
        if i > 0 {
            let dy = ac.stations[i].y_m - ac.stations[i - 1].y_m;
            let dx = sections[i].x_ref_m - sections[i - 1].x_ref_m;
            acc += dy.hypot(dx);
        }
        s.push(acc);
    }
    s
}

/// Section stiffness (EI, GJ, EA) of every station for the thicknesses `t`.
pub fn station_stiffness(ac: &Aircraft, sections: &[BoxSection], t: &[StationThickness]) -> Result<Vec<SectionStiffness>, StiffnessError> {
    let moduli = SectionModuli::of(&ac.materials);
    sections
        .iter()
        .zip(t)
        .map(|(sec, th)| {
            section_stiffness(
                sec,
                &SectionThicknesses {
                    t_skin_upper_m: th.skin_upper_m,
                    t_skin_lower_m: th.skin_lower_m,
                    stringer_area_m2: ac.stiffening.stringer_area_m2,
                    stringer_pitch_m: ac.stiffening.stringer_pitch_m,
                    t_web_front_m: th.web_front_m,
                    t_web_rear_m: th.web_rear_m,
                },
                &moduli,
            )
        })
        .collect()
}

/// Running masses of one mass case at each station [kg/m] and their centre of gravity aft of
/// the reference axis [m].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunningMass {
    /// Structure and systems (Stations `mass`, or the iterated structure) [kg/m].
    pub structure_kg_per_m: Vec<f64>,
    /// Fuel [kg/m].
    pub fuel_kg_per_m: Vec<f64>,
    /// Combined centre of gravity aft of the reference axis [m].
    pub x_cg_offset_m: Vec<f64>,
}

/// The running masses of mass case `mc` at the stations. Fuel: within each tank ∝ box area
/// (DESIGN §4) at the stations inside the tank (ends included), scaled so that the linear
/// interpolation between stations holds exactly the tank's fuel.
pub fn running_mass(ac: &Aircraft, sections: &[BoxSection], mc: &MassCase) -> RunningMass {
    let n = ac.stations.len();
    let y: Vec<f64> = ac.stations.iter().map(|s| s.y_m).collect();
    let structure: Vec<f64> = ac.stations.iter().map(|s| s.mass_kg_per_m).collect();
    let mut fuel = vec![0.0; n];
    for (t, tank) in ac.tanks.iter().enumerate() {
        let m_tank = tank.usable_kg() * mc.fuel_fill.get(t).copied().unwrap_or(0.0);
        if m_tank <= 0.0 {
            continue;
        }
        let inside: Vec<f64> = (0..n)
            .map(|i| if y[i] >= tank.y_start_m - 1e-12 && y[i] <= tank.y_end_m + 1e-12 { sections[i].enclosed_area_m2 } else { 0.0 })
            .collect();
        let integral = crate::sizing::mass::integrate_trapezoid(&y, |i| inside[i]);
        if integral > 0.0 {
            for i in 0..n {
                fuel[i] += m_tank * inside[i] / integral;
            }
        }
    }
    let box_centroid = 0.5 * (ac.layout.front_spar_frac + ac.layout.rear_spar_frac);
    let x_cg_offset_m = (0..n)
        .map(|i| {
            let st = &ac.stations[i];
            let x_struct = st.x_le_m + st.x_cg_frac * st.chord_m - sections[i].x_ref_m;
            let x_fuel = st.x_le_m + box_centroid * st.chord_m - sections[i].x_ref_m;
            let m = structure[i] + fuel[i];
            if m > 0.0 {
                (structure[i] * x_struct + fuel[i] * x_fuel) / m
            } else {
                0.0
            }
        })
        .collect();
    RunningMass { structure_kg_per_m: structure, fuel_kg_per_m: fuel, x_cg_offset_m }
}

/// Pitch inertia per unit span about the section's own cg, taken as that of mass spread
/// uniformly over the chord: m′ c²/12 [kg m²/m] (an assumption: no section mass data).
pub fn section_pitch_inertia_kgm2_per_m(mass_kg_per_m: f64, chord_m: f64) -> f64 {
    mass_kg_per_m * chord_m * chord_m / 12.0
}

/// The beam of mass case `mc` with the section stiffness `stiffness` at each station.
/// Point masses keep their offsets from the reference axis; their own pitch inertia is not
/// known and taken as zero.
pub fn beam_model(ac: &Aircraft, sections: &[BoxSection], stiffness: &[SectionStiffness], mc: &MassCase) -> Result<BeamModel, BeamError> {
    let s = axis_positions_m(ac, sections);
    let rm = running_mass(ac, sections, mc);
    let mass: Vec<f64> = rm.structure_kg_per_m.iter().zip(&rm.fuel_kg_per_m).map(|(a, b)| a + b).collect();
    let y_stations: Vec<f64> = ac.stations.iter().map(|st| st.y_m).collect();
    let point_masses = ac
        .point_masses
        .iter()
        .filter(|p| p.carried_in(&mc.name))
        .map(|p| {
            let x_ref = interpolate_station(&ac.stations, p.y_m, |st| st.x_le_m + ac.layout.reference_axis_frac * st.chord_m);
            // position along the axis: interpolate the axis coordinate at y
            let i = y_stations.partition_point(|&yy| yy <= p.y_m).clamp(1, y_stations.len() - 1);
            let w = (p.y_m - y_stations[i - 1]) / (y_stations[i] - y_stations[i - 1]);
            BeamPointMass {
                name: p.name.clone(),
                y_m: s[i - 1] + w * (s[i] - s[i - 1]),
                x_offset_m: p.x_m - x_ref,
                mass_kg: p.mass_kg,
                pitch_inertia_kgm2: 0.0,
            }
        })
        .collect();
    let model = BeamModel {
        y_m: s,
        x_ref_m: sections.iter().map(|x| x.x_ref_m).collect(),
        ei_nm2: stiffness.iter().map(|k| k.ei_nm2).collect(),
        gj_nm2: stiffness.iter().map(|k| k.gj_nm2).collect(),
        ea_n: stiffness.iter().map(|k| k.ea_n).collect(),
        ei_edge_nm2: stiffness.iter().map(|k| k.ei_edge_nm2).collect(),
        torsional_inertia_kgm2_per_m: mass
            .iter()
            .zip(&ac.stations)
            .map(|(m, st)| section_pitch_inertia_kgm2_per_m(*m, st.chord_m))
            .collect(),
        mass_kg_per_m: mass,
        x_cg_offset_m: rm.x_cg_offset_m,
        point_masses,
    };
    model.validate()?;
    Ok(model)
}

/// Nodal forces and torques that reproduce a bending-moment diagram M_i and a torque diagram
/// T_i exactly at the nodes s_i of a cantilever loaded from the tip: from the tip inwards
/// M_i = Σ_{j>i} P_j (s_j − s_i) gives P_{i+1}, and T_i = Σ_{j>i} τ_j gives
/// τ_{i+1} = T_i − T_{i+1}. The Hermite beam under these loads has the exact nodal moments, so
/// its deflection is that of the true M between nodes to O(Δs²).
pub fn nodal_loads_from_diagrams(s_m: &[f64], m_nm: &[f64], t_nm: &[f64]) -> BeamLoads {
    let n = s_m.len();
    let mut p = vec![0.0; n];
    let mut tau = vec![0.0; n];
    for i in (0..n.saturating_sub(1)).rev() {
        // moment at i of the loads already placed outboard of i+1
        let outboard: f64 = (i + 2..n).map(|j| p[j] * (s_m[j] - s_m[i])).sum();
        p[i + 1] = (m_nm[i] - outboard) / (s_m[i + 1] - s_m[i]);
        tau[i + 1] = t_nm[i] - t_nm[i + 1];
    }
    // a load at the tip node itself (the tip's own V, T) is part of M and T inboard already
    BeamLoads { nodal_force_z_n: p, nodal_torque_nm: tau, running_force_z_n_per_m: vec![], running_torque_nm_per_m: vec![] }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nodal_loads_reproduce_the_diagrams() {
        // uniform load w on [0, 10]: M = w (10 − s)²/2, T = t0 (10 − s)
        let s: Vec<f64> = (0..=10).map(f64::from).collect();
        let m: Vec<f64> = s.iter().map(|x| 3.0 * (10.0 - x) * (10.0 - x) / 2.0).collect();
        let t: Vec<f64> = s.iter().map(|x| 2.0 * (10.0 - x)).collect();
        let l = nodal_loads_from_diagrams(&s, &m, &t);
        for i in 0..s.len() {
            let mi: f64 = (i + 1..s.len()).map(|j| l.nodal_force_z_n[j] * (s[j] - s[i])).sum();
            let ti: f64 = (i + 1..s.len()).map(|j| l.nodal_torque_nm[j]).sum();
            assert!((mi - m[i]).abs() < 1e-9 && (ti - t[i]).abs() < 1e-12);
        }
        // lumped like a uniform load on 1 m elements: w·h at interior nodes, w·h/2 at the tip;
        // the root element's inboard half (1.5 N of the 30 N) goes straight into the clamp
        assert!((l.nodal_force_z_n[10] - 1.5).abs() < 1e-9 && (l.nodal_force_z_n[5] - 3.0).abs() < 1e-9);
        assert!((l.nodal_force_z_n.iter().sum::<f64>() - 28.5).abs() < 1e-9);
    }
}
