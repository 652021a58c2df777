//! Method `standard` (docs/method.md): loads of every case, envelope, sizing, mass.

use crate::error::Error;
use crate::loads::{self, SpanLoads};
use crate::model::{Aircraft, LiftScaling, LoadCase};
use crate::sizing::{self, Sizing};

/// Everything method `standard` computes for one aircraft.
#[derive(Debug, Clone)]
pub struct StandardResult {
    /// The cases, in output order.
    pub cases: Vec<LoadCase>,
    /// Loads of each case and their envelope.
    pub loads: SpanLoads,
    /// Thicknesses, margins and mass.
    pub sizing: Sizing,
    /// Warnings of this stage.
    pub warnings: Vec<String>,
}

/// Run method `standard` on `ac` for `cases`.
pub fn run(ac: &Aircraft, cases: Vec<LoadCase>) -> Result<StandardResult, Error> {
    require_cases(&cases)?;
    let loads = loads::compute(ac, &cases);
    check_lift_shape(ac, &loads)?;
    let mut warnings = Vec::new();
    for (mc, b) in ac.mass_cases.iter().zip(&loads.bases) {
        let half_wing_total = b.wing_mass_kg + b.fuel_mass_kg + b.point_mass_kg;
        if 2.0 * half_wing_total > mc.mass_kg {
            warnings.push(format!(
                "mass case {}: the masses on the two wings ({:.0} kg) exceed the aircraft mass ({:.0} kg)",
                mc.name,
                2.0 * half_wing_total,
                mc.mass_kg
            ));
        }
    }
    let sizing = sizing::size(ac, &cases, &loads);
    // no NaN or infinity reaches a workbook: name the quantity and station instead
    crate::analysis::finite::check_finite_results(ac, &cases, &loads, &sizing, &Default::default())?;
    warnings.extend(sizing.warnings.iter().cloned());
    Ok(StandardResult { cases, loads, sizing, warnings })
}

/// At least one load case to size with.
pub(crate) fn require_cases(cases: &[LoadCase]) -> Result<(), Error> {
    if cases.is_empty() {
        return Err(Error::Model("no load cases to size the wing with (check `cases` and the LoadCases sheet)".into()));
    }
    Ok(())
}

/// With `lift_scaling = trim`, the section lift cl·c must integrate to a positive area over
/// the half wing of every mass case (it is scaled to n·W); the error names the Stations sheet.
pub(crate) fn check_lift_shape(ac: &Aircraft, loads: &SpanLoads) -> Result<(), Error> {
    if matches!(ac.lift_scaling, LiftScaling::Trim) {
        if let Some((mc, b)) = ac.mass_cases.iter().zip(&loads.bases).find(|(_, b)| !(b.lift_shape_integral_m2 > 0.0)) {
            return Err(Error::Input(crate::error::InputError::new(
                ac.origin.station_row(0),
                format!(
                    "the section lift cl·c integrates to {:.6} m² over the half wing (mass case {}): it must be positive to trim the lift to n·W",
                    b.lift_shape_integral_m2, mc.name
                ),
            )));
        }
    }
    Ok(())
}
