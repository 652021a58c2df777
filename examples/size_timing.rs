//! Time `wingbox::size` in a loop: the Rust side of the per-call overhead of the Python
//! binding (`python/examples/overhead.py` runs it beside `wingbox.size`; docs/python.md).
//!
//!     cargo run --release --example size_timing -- aircraft/baruna.xlsx 30 [--no-structure]
//!
//! Prints the minimum and median wall time of `wingbox::size` over the calls, after one
//! warm-up call, the aircraft read once before.

use std::time::Instant;

use wingbox::{read_aircraft, size, SizeOptions};

fn main() -> wingbox::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args.first().cloned().unwrap_or_else(|| "aircraft/baruna.xlsx".into());
    let calls: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(20).max(1);
    let structure = !args.iter().any(|a| a == "--no-structure");
    let aircraft = read_aircraft(&path)?;
    let opts = SizeOptions { skip_structure: !structure, ..SizeOptions::default() };
    std::hint::black_box(size(&aircraft, &opts)?);
    let mut seconds = Vec::with_capacity(calls);
    for _ in 0..calls {
        let start = Instant::now();
        let run = size(&aircraft, &opts)?;
        seconds.push(start.elapsed().as_secs_f64());
        std::hint::black_box(run);
    }
    seconds.sort_by(f64::total_cmp);
    println!(
        "{path}: wingbox::size{}, {calls} calls: min {:.4} ms, median {:.4} ms",
        if structure { "" } else { " (no structure)" },
        seconds[0] * 1e3,
        seconds[calls / 2] * 1e3
    );
    Ok(())
}
