//! Shared by the text-reader targets: what to do with a span-load result once read.

use wingbox::input::aero::{map_to_stations, AeroOptions, CaseSelector, HalfSelector, SpanwiseAero, SurfaceSelector, TipRule};

/// The selections a user can make, picked by the first byte of the input.
pub fn options(selector: u8) -> AeroOptions {
    match selector % 4 {
        0 => AeroOptions::default(),
        1 => AeroOptions { case: CaseSelector::Index(2), surface: SurfaceSelector::Number(2), half: HalfSelector::Port, ..Default::default() },
        2 => AeroOptions {
            case: CaseSelector::Condition { alpha_deg: Some(10.0), mach: None, beta_deg: None },
            surface: SurfaceSelector::Name("Wing".into()),
            half: HalfSelector::Starboard,
            length_unit_m: 0.3048,
            ..Default::default()
        },
        _ => AeroOptions::feet_slugs(),
    }
}

/// Everything downstream of a successful read: integrals, mapping onto stations.
pub fn exercise(a: &SpanwiseAero) {
    let _ = a.cl_from_strips();
    let _ = a.cmy_from_strips();
    let _ = a.cl_c_integral_m2();
    let tip = a.tip_edge_m();
    let ys: Vec<f64> = (0..=20).map(|k| tip * k as f64 / 20.0).collect();
    let _ = map_to_stations(a, &ys, TipRule::Hold);
    let _ = map_to_stations(a, &ys, TipRule::ToZeroAtTipEdge);
    let _ = map_to_stations(a, &[0.0, 1.0, 2.0], TipRule::Hold);
    let mut b = a.clone();
    b.transfer_cm_to_quarter_chord(|y| 0.7 * y);
}
