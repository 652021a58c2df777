//! `wingbox validate INPUT`: read and run every check of `wingbox size` short of sizing.

use std::path::Path;

use wingbox::error::Result;

/// `n` and the noun, plural unless `n` is 1 ("1 mass case", "2 mass cases").
pub fn count(n: usize, singular: &str, plural: &str) -> String {
    format!("{n} {}", if n == 1 { singular } else { plural })
}

/// Read `input`, run the checks `size` runs before sizing (the flight envelope, its tuned
/// gusts and the load cases included: `wingbox::analysis::check_before_sizing`), print what
/// was read and every warning.
pub fn run(input: &Path) -> Result<i32> {
    let mut ac = wingbox::input::read_input(input)?.aircraft;
    let checked = wingbox::analysis::check_before_sizing(&ac)?;
    ac.warnings.extend(checked.warnings);
    let cases = match checked.method {
        wingbox::model::MethodKind::Standard => format!(", {}", count(checked.load_cases, "load case", "load cases")),
        wingbox::model::MethodKind::BarunaThesis => ", method baruna-thesis".to_string(),
    };
    println!(
        "{}: {} ok — {} (y {:.3}–{:.3} m), {}, {}, {}, {}{cases} to size",
        input.display(),
        ac.name,
        count(ac.stations.len(), "station", "stations"),
        ac.stations.first().map_or(0.0, |s| s.y_m),
        ac.stations.last().map_or(0.0, |s| s.y_m),
        count(ac.tanks.len(), "tank", "tanks"),
        count(ac.point_masses.len(), "point mass", "point masses"),
        count(ac.mass_cases.len(), "mass case", "mass cases"),
        count(ac.explicit_cases.len(), "explicit load case", "explicit load cases"),
    );
    for w in &ac.warnings {
        println!("warning: {w}");
    }
    Ok(0)
}
