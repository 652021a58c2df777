//! Covers, spar webs, ribs, gauges, margins of safety and mass (docs/method.md §7): from the load
//! envelope and the per-case loads to thicknesses, governing criteria and cases, margins, and
//! the box mass.

pub mod caps;
pub(crate) mod component;
pub mod covers;
pub(crate) mod criteria;
pub mod gauges;
pub(crate) mod mass;
pub mod plates;
pub mod rib_loads;
pub mod ribs;
pub mod stiffness;
pub mod tension_field;
pub mod webs;

pub use component::ComponentResult;
pub use criteria::{Check, Criterion};
pub use gauges::{Rounding, Stock};
pub use mass::MassBreakdown;

use serde::Serialize;

use crate::loads::envelope::TIE_RELATIVE;
use crate::loads::{CaseLoads, SpanLoads};
use crate::model::{Aircraft, BoxSection, LoadCase};
use covers::{CoverLoads, CoverPanel};
use mass::StationThickness;
use ribs::{RibLoads, RibPanel};
use webs::WebPanel;

/// The five sized components at every station.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Components<T> {
    /// Upper cover skin.
    pub skin_upper: Vec<T>,
    /// Lower cover skin.
    pub skin_lower: Vec<T>,
    /// Front spar web.
    pub web_front: Vec<T>,
    /// Rear spar web.
    pub web_rear: Vec<T>,
    /// Rib web.
    pub rib: Vec<T>,
}

impl<T> Default for Components<T> {
    fn default() -> Self {
        Components { skin_upper: vec![], skin_lower: vec![], web_front: vec![], web_rear: vec![], rib: vec![] }
    }
}

impl<T> Components<T> {
    /// (name, values) for each component, in output order.
    pub fn iter(&self) -> [(&'static str, &Vec<T>); 5] {
        [
            ("skin_upper", &self.skin_upper),
            ("skin_lower", &self.skin_lower),
            ("web_front", &self.web_front),
            ("web_rear", &self.web_rear),
            ("rib", &self.rib),
        ]
    }
}

/// Design loads of the components at each station (ultimate).
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct DesignLoads {
    /// Upper cover end loads.
    pub upper: Vec<CoverLoads>,
    /// Lower cover end loads.
    pub lower: Vec<CoverLoads>,
    /// Front web design |q| [N/m] and its case.
    pub q_front: Vec<(f64, usize)>,
    /// Rear web design |q| [N/m] and its case.
    pub q_rear: Vec<(f64, usize)>,
    /// Rib crushing load \[N\] and its case (of |M|).
    pub f_crush: Vec<(f64, usize)>,
    /// Every design load of the ribs.
    pub rib: Vec<RibLoads>,
    /// Front web design loads (q, case, bending stress at its edges).
    pub web_front: Vec<webs::WebLoads>,
    /// Rear web design loads.
    pub web_rear: Vec<webs::WebLoads>,
}

/// Per station, the design each web was sized as and the sized spar caps of each spar.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct SparResults {
    /// Front web design (shear-resistant or tension-field).
    pub design_front: Vec<crate::model::WebDesign>,
    /// Rear web design.
    pub design_rear: Vec<crate::model::WebDesign>,
    /// Front spar cap loads.
    pub cap_loads_front: Vec<caps::CapLoads>,
    /// Rear spar cap loads.
    pub cap_loads_rear: Vec<caps::CapLoads>,
    /// Front spar caps.
    pub cap_front: Vec<caps::CapResult>,
    /// Rear spar caps.
    pub cap_rear: Vec<caps::CapResult>,
}

/// Which spar.
#[derive(Clone, Copy)]
enum Side {
    Front,
    Rear,
}

impl SparResults {
    fn push(&mut self, side: Side, design: crate::model::WebDesign, loads: caps::CapLoads, cap: caps::CapResult) {
        let (d, l, c) = match side {
            Side::Front => (&mut self.design_front, &mut self.cap_loads_front, &mut self.cap_front),
            Side::Rear => (&mut self.design_rear, &mut self.cap_loads_rear, &mut self.cap_rear),
        };
        d.push(design);
        l.push(loads);
        c.push(cap);
    }
}

/// The design loads of one spar's caps (docs/method.md §7.8): the bending share
/// f |M|/(2 h) of the largest |M| and, behind a tension-field web of the sized thickness, its
/// diagonal-tension load k q h_web/2.
fn spar_cap_loads(
    ac: &Aircraft,
    sec: &BoxSection,
    (m_abs, m_case): (f64, usize),
    (web, loads, panel, design, h_web_m): (&ComponentResult, &webs::WebLoads, &WebPanel, crate::model::WebDesign, f64),
) -> caps::CapLoads {
    let diagonal_tension_n = if design == crate::model::WebDesign::TensionField {
        tension_field::DiagonalTension::of(web.thickness_m, loads.q_npm, panel).cap_load_n(loads.q_npm, h_web_m)
    } else {
        0.0
    };
    caps::CapLoads {
        bending_n: ac.spars.cap_bending_fraction * m_abs / (2.0 * sec.depth_m),
        bending_case: m_case,
        diagonal_tension_n,
        diagonal_tension_case: loads.case,
    }
}

/// The sizing of the whole half wing.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sizing {
    /// Box sections per station.
    pub sections: Vec<BoxSection>,
    /// Design loads per station.
    pub loads: DesignLoads,
    /// Sized components.
    pub sized: Components<ComponentResult>,
    /// Checks of the as-designed thicknesses, where given.
    pub design: Components<Option<Vec<Check>>>,
    /// Web designs and spar caps.
    pub spars: SparResults,
    /// Mass of the sized box.
    pub mass: MassBreakdown,
    /// Mass of the as-designed box (when every station gives every thickness).
    pub design_mass: Option<MassBreakdown>,
    /// Warnings (gauges exceeded, …).
    pub warnings: Vec<String>,
}

/// The cover end loads of a station from the bending envelope: up-bending (M > 0) compresses
/// the upper cover and stretches the lower one (docs/design.md §3 signs).
fn cover_loads(m_max: f64, max_case: usize, m_min: f64, min_case: usize, sec: &BoxSection) -> (CoverLoads, CoverLoads) {
    let up = covers::end_load_npm(m_max.max(0.0), sec.width_m, sec.depth_m);
    let down = covers::end_load_npm((-m_min).max(0.0), sec.width_m, sec.depth_m);
    (
        CoverLoads { compression_npm: up, compression_case: max_case, tension_npm: down, tension_case: min_case },
        CoverLoads { compression_npm: down, compression_case: min_case, tension_npm: up, tension_case: max_case },
    )
}

/// Per station, a web's design |q| [N/m] and the index of its case.
type WebFlows = Vec<(f64, usize)>;

/// The design shear flow of the front and rear webs at each station: the largest |q| over
/// `cases` of [`webs::web_shear_flows_npm`] (V and T of the same case) and the case giving it.
/// A later case takes the extreme only when it exceeds it by more than [`TIE_RELATIVE`] (the
/// value itself is exact), as for the load envelope; an unloaded web keeps (0, case 0).
///
/// The per-case loop keeps the extremes in flat arrays and updates them with selects instead
/// of branches over slices of one length (no bounds checks, no allocation), the same rule as
/// `if q > best { if !(q − best ≤ TIE·q) { case = ci } best = q }`.
fn web_design_shear_flows(sections: &[BoxSection], cases: &[CaseLoads]) -> (WebFlows, WebFlows) {
    let n = sections.len();
    let (mut qf_max, mut qf_case) = (vec![0.0f64; n], vec![0usize; n]);
    let (mut qr_max, mut qr_case) = (vec![0.0f64; n], vec![0usize; n]);
    for (ci, cl) in cases.iter().enumerate() {
        let (v, t) = (&cl.v_n[..n], &cl.t_nm[..n]);
        let (qf_max, qf_case) = (&mut qf_max[..n], &mut qf_case[..n]);
        let (qr_max, qr_case) = (&mut qr_max[..n], &mut qr_case[..n]);
        for s in 0..n {
            let sec = &sections[s];
            let (qf, qr) = webs::web_shear_flows_npm(v[s], t[s], &webs::WebCell::of(sec));
            let (qf, qr) = (qf.abs(), qr.abs());
            let (bf, br) = (qf_max[s], qr_max[s]);
            let above_f = qf > bf;
            let new_case_f = above_f & !(qf - bf <= TIE_RELATIVE * qf);
            qf_case[s] = if new_case_f { ci } else { qf_case[s] };
            qf_max[s] = if above_f { qf } else { bf };
            let above_r = qr > br;
            let new_case_r = above_r & !(qr - br <= TIE_RELATIVE * qr);
            qr_case[s] = if new_case_r { ci } else { qr_case[s] };
            qr_max[s] = if above_r { qr } else { br };
        }
    }
    let zip = |m: Vec<f64>, c: Vec<usize>| m.into_iter().zip(c).collect();
    (zip(qf_max, qf_case), zip(qr_max, qr_case))
}

/// The two cover panels of an aircraft: each cover's skin with the stringers.
pub struct CoverPanels<'a> {
    /// Upper cover.
    pub upper: CoverPanel<'a>,
    /// Lower cover.
    pub lower: CoverPanel<'a>,
}

impl<'a> CoverPanels<'a> {
    /// The panels of `ac`.
    pub fn of(ac: &'a Aircraft) -> CoverPanels<'a> {
        let m = &ac.materials;
        let panel = |skin| CoverPanel {
            stringer_pitch_m: ac.stiffening.stringer_pitch_m,
            smeared_stringer_m: ac.stiffening.stringer_area_m2 / ac.stiffening.stringer_pitch_m,
            k_skin: ac.buckling.k_skin,
            skin,
            stringer: &m.stringer,
            safety_factor: ac.safety_factor,
        };
        CoverPanels { upper: panel(&m.upper_skin), lower: panel(&m.lower_skin) }
    }

    /// The rib crushing load of covers `t_upper_m`, `t_lower_m` under |M| (docs/method.md §7.5):
    /// the mean of the covers' equivalent thicknesses, each in its own skin material, and the mean
    /// of the two skin moduli.
    fn crushing_load_n(&self, ac: &Aircraft, sec: &BoxSection, m_abs: f64, t_upper_m: f64, t_lower_m: f64) -> f64 {
        let t_e = 0.5
            * (covers::equivalent_thickness_m(t_upper_m, &self.upper)
                + covers::equivalent_thickness_m(t_lower_m, &self.lower));
        let e = ac.materials.cover_modulus_mean_pa();
        ribs::crushing_load_n(m_abs, ac.stiffening.rib_pitch_m, sec.depth_m, t_e, sec.width_m, e)
    }
}

/// The covers of one station and their design loads.
struct StationCovers {
    upper_loads: CoverLoads,
    lower_loads: CoverLoads,
    upper: ComponentResult,
    lower: ComponentResult,
}

/// Size the covers of station `s` on the section `sec`, and set its depth to the cover lever arm
/// (docs/method.md §6.3): with an airfoil, the distance between the cover centroids, the mean
/// contour depth between the spars less half of each cover's equivalent thickness,
/// h = h_contour − (t_e,upper + t_e,lower)/2, found by a fixed point that starts from h_contour
/// (thicker covers shorten the lever arm, which raises N and so the covers: the thicknesses
/// only grow, so it ends, on the gauges too); without one, the mean spar depth.
fn size_covers(
    ac: &Aircraft,
    env: &crate::loads::LoadEnvelope,
    s: usize,
    sec: &mut BoxSection,
    panels: &CoverPanels,
) -> StationCovers {
    let g = &ac.min_gauge;
    // the covers carry (1 − f) of M, the spar caps f (docs/method.md §7.8)
    let share = 1.0 - ac.spars.cap_bending_fraction;
    let size_at = |sec: &BoxSection| {
        let (up, lo) =
            cover_loads(share * env.m.max[s], env.m.max_case[s], share * env.m.min[s], env.m.min_case[s], sec);
        let upper = covers::size_cover(&up, &panels.upper, g.skin_m, &Rounding::covers(ac));
        let lower = covers::size_cover(&lo, &panels.lower, g.skin_m, &Rounding::covers(ac));
        StationCovers { upper_loads: up, lower_loads: lo, upper, lower }
    };
    let Some(h_contour) = ac.stations[s].contour_depth_m else { return size_at(sec) };
    sec.set_depth(h_contour);
    let mut c = size_at(sec);
    for _ in 0..100 {
        let h = h_contour
            - 0.5
                * (covers::equivalent_thickness_m(c.upper.thickness_m, &panels.upper)
                    + covers::equivalent_thickness_m(c.lower.thickness_m, &panels.lower));
        if !(h < sec.depth_m) || !(h > 0.0) {
            break;
        }
        sec.set_depth(h);
        c = size_at(sec);
    }
    c
}

/// The web panels of a section: each web's depth, its buckling panel width and its design.
pub fn web_panels<'a>(ac: &'a Aircraft, sec: &BoxSection) -> (WebPanel<'a>, WebPanel<'a>) {
    let web_panel = |h: f64| WebPanel {
        depth_m: h,
        panel_width_m: WebPanel::panel_width(h, ac.stiffening.web_stiffener_pitch_m),
        k_web: ac.buckling.k_web,
        material: &ac.materials.spar,
        design: ac.spars.web_design,
        tension_field_threshold_m: ac.spars.tension_field_threshold_m,
        upright_area_m2: ac.spars.web_stiffener_area_m2.filter(|_| ac.stiffening.web_stiffener_pitch_m.is_some()),
    };
    (web_panel(sec.h_front_m), web_panel(sec.h_rear_m))
}

/// The bending stress at the web edges, in the spar material: the larger compressive stress of the
/// two sized covers, N/t_e, times E_spar/E_skin (web and cover at the same strain; the
/// envelope of |M| over the cases, conservative when the largest q comes from another case).
fn web_bending_stress_pa(
    ac: &Aircraft,
    panels: &CoverPanels,
    (up, upper): (&CoverLoads, &ComponentResult),
    (lo, lower): (&CoverLoads, &ComponentResult),
) -> f64 {
    let stress = |loads: &CoverLoads, r: &ComponentResult, panel: &CoverPanel, e: f64| {
        loads.compression_npm / covers::equivalent_thickness_m(r.thickness_m, panel) * ac.materials.spar.e_pa / e
    };
    let m = &ac.materials;
    stress(up, upper, &panels.upper, m.upper_skin.e_pa).max(stress(lo, lower, &panels.lower, m.lower_skin.e_pa))
}

/// Warnings for the components of a station that need more than the largest standard gauge.
fn gauge_warnings(y_m: f64, results: [(&str, &ComponentResult); 5], warnings: &mut Vec<String>) {
    for (name, r) in results {
        if r.gauge_exceeded {
            warnings.push(format!(
                "station y = {y_m:.3} m: the {name} needs {:.3} mm, more than the largest standard gauge; kept unrounded",
                r.required_m * 1e3
            ));
        }
    }
}

/// Size every component at every station from `loads` (ultimate), and check the as-designed
/// thicknesses where the Stations sheet gives them.
pub fn size(ac: &Aircraft, cases: &[LoadCase], loads: &SpanLoads) -> Sizing {
    let mut sections = ac.sections();
    let env = &loads.envelope;
    let g = &ac.min_gauge;
    let panels = CoverPanels::of(ac);
    // (no `with_capacity` here: reserving these vectors up front moves them below the case
    // loads on the heap, so that glibc returns the case loads to the OS at every free and the
    // next sizing page-faults them in again — 7× the page faults at 4000 stations × 1000 cases)
    let mut design_loads = DesignLoads::default();
    let mut sized = Components::default();
    let mut design = Components::default();
    let mut warnings = Vec::new();
    let mut spars = SparResults::default();

    // the covers first: their thicknesses set the cover lever arm (the depth of the sections)
    let station_covers: Vec<StationCovers> =
        sections.iter_mut().enumerate().map(|(s, sec)| size_covers(ac, env, s, sec, &panels)).collect();
    // web shear flows: the largest |q| of each web over all cases (same-case V and T)
    let (q_front, q_rear) = web_design_shear_flows(&sections, &loads.cases);
    let rib_shear = rib_loads::rib_shear_n(ac, &loads.cases);
    let fuel_head = rib_loads::tank_end_pressure_pa(ac, &sections, cases);

    for (s, ((sec, st), c)) in sections.iter().zip(&ac.stations).zip(station_covers).enumerate() {
        let StationCovers { upper_loads: up, lower_loads: lo, upper, lower } = c;
        let (fp, rp) = web_panels(ac, sec);
        let sigma_b = web_bending_stress_pa(ac, &panels, (&up, &upper), (&lo, &lower));
        let wl = |q: (f64, usize)| webs::WebLoads { q_npm: q.0, case: q.1, sigma_b_pa: sigma_b };
        let (front_loads, rear_loads) = (wl(q_front[s]), wl(q_rear[s]));
        let (front, front_design) = webs::size_web(&front_loads, &fp, g.web_m, &Rounding::webs(ac));
        let (rear, rear_design) = webs::size_web(&rear_loads, &rp, g.web_m, &Rounding::webs(ac));
        // rib crushing from the largest |M| with the sized covers
        let (m_abs, m_case) = env.m.abs_max(s);
        let f = panels.crushing_load_n(ac, sec, m_abs, upper.thickness_m, lower.thickness_m);
        let rib_panel = RibPanel::of(ac, sec);
        let rib_loads = RibLoads {
            crushing_n: f,
            crushing_case: m_case,
            shear_n: rib_shear[s].0,
            shear_case: rib_shear[s].1,
            fuel_pressure_pa: fuel_head[s].0,
            fuel_case: fuel_head[s].1,
        };
        let rib = ribs::size_rib(&rib_loads, &rib_panel, g.rib_m, &Rounding::ribs(ac));
        let named =
            [("upper skin", &upper), ("lower skin", &lower), ("front web", &front), ("rear web", &rear), ("rib", &rib)];
        gauge_warnings(st.y_m, named, &mut warnings);

        // as-designed checks
        let d = &st.design;
        design.skin_upper.push(d.t_skin_upper_m.map(|t| covers::check_cover(t, &up, &panels.upper, g.skin_m)));
        design.skin_lower.push(d.t_skin_lower_m.map(|t| covers::check_cover(t, &lo, &panels.lower, g.skin_m)));
        design.web_front.push(d.t_web_front_m.map(|t| webs::check_web(t, &front_loads, &fp, front_design, g.web_m)));
        design.web_rear.push(d.t_web_rear_m.map(|t| webs::check_web(t, &rear_loads, &rp, rear_design, g.web_m)));
        for (web, loads, panel, des, h, side) in [
            (&front, &front_loads, &fp, front_design, sec.h_front_m, Side::Front),
            (&rear, &rear_loads, &rp, rear_design, sec.h_rear_m, Side::Rear),
        ] {
            let cap_loads = spar_cap_loads(ac, sec, (m_abs, m_case), (web, loads, panel, des, h));
            spars.push(side, des, cap_loads, caps::size_cap(&cap_loads, &ac.materials.spar, ac.spars.cap_width_m));
        }
        design.rib.push(d.t_rib_m.map(|t| {
            // the crushing load of the as-designed covers when given, else of the sized ones
            let (tu, tl) =
                (d.t_skin_upper_m.unwrap_or(upper.thickness_m), d.t_skin_lower_m.unwrap_or(lower.thickness_m));
            let crushing_n = panels.crushing_load_n(ac, sec, m_abs, tu, tl);
            ribs::check_rib(t, &RibLoads { crushing_n, ..rib_loads }, &rib_panel, g.rib_m)
        }));

        design_loads.upper.push(up);
        design_loads.lower.push(lo);
        design_loads.q_front.push(q_front[s]);
        design_loads.q_rear.push(q_rear[s]);
        design_loads.f_crush.push((f, m_case));
        design_loads.rib.push(rib_loads);
        design_loads.web_front.push(front_loads);
        design_loads.web_rear.push(rear_loads);
        sized.skin_upper.push(upper);
        sized.skin_lower.push(lower);
        sized.web_front.push(front);
        sized.web_rear.push(rear);
        sized.rib.push(rib);
    }

    let mut thickness = sized.thickness();
    for (t, (f, r)) in thickness.iter_mut().zip(spars.cap_front.iter().zip(&spars.cap_rear)) {
        (t.cap_front_m2, t.cap_rear_m2) = (f.area_m2, r.area_m2);
    }
    let mass = mass::mass_breakdown(ac, &sections, &thickness);
    let design_mass = mass::design_thickness(ac).map(|t| mass::mass_breakdown(ac, &sections, &t));
    Sizing { sections, loads: design_loads, sized, design, spars, mass, design_mass, warnings }
}

impl Components<ComponentResult> {
    /// The final thickness of every component at each station.
    pub fn thickness(&self) -> Vec<StationThickness> {
        (0..self.skin_upper.len())
            .map(|s| StationThickness {
                skin_upper_m: self.skin_upper[s].thickness_m,
                skin_lower_m: self.skin_lower[s].thickness_m,
                web_front_m: self.web_front[s].thickness_m,
                web_rear_m: self.web_rear[s].thickness_m,
                rib_m: self.rib[s].thickness_m,
                ..Default::default()
            })
            .collect()
    }
}

#[cfg(test)]
mod identity_tests;
