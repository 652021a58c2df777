//! Running a sweep: the variants of a shard in chunks, each chunk sized in parallel on the
//! current rayon pool and handed to a [`RowSink`] in variant order, so memory does not grow
//! with the number of variants and the rows do not depend on the number of threads.

use std::collections::HashMap;
use std::sync::Arc;

use rayon::prelude::*;

use crate::model::Aircraft;
use crate::sweep::eval::{EntryError, Evaluator, LoadsEntry, Row};
use crate::sweep::SweepError;

/// Variants per chunk: enough to keep every thread busy, few enough that a chunk's rows and
/// shared loads stay small.
pub const CHUNK: usize = 1024;
/// Memory budget for the loads shared within a chunk \[bytes\]; when a chunk needs more distinct
/// loads than fit, each variant computes its own.
pub const SHARED_LOADS_BYTES: usize = 64 << 20;

/// Every N-th variant from K: `--shard K/N` (0-based K < N).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// K.
    pub index: u64,
    /// N.
    pub count: u64,
}

impl Shard {
    /// Parse `K/N` with 0 ≤ K < N.
    pub fn parse(text: &str) -> Result<Shard, SweepError> {
        let bad = || SweepError::Usage(format!("--shard expects K/N with 0 ≤ K < N (e.g. 0/4), found '{text}'"));
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (k, n): (u64, u64) = (k.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
        if n == 0 || k >= n {
            return Err(bad());
        }
        Ok(Shard { index: k, count: n })
    }

    /// Number of the `total` variants in this shard.
    pub fn len(&self, total: u64) -> u64 {
        if self.index >= total {
            0
        } else {
            (total - self.index).div_ceil(self.count)
        }
    }

    /// Whether the shard has no variant of a sweep of `total`.
    pub fn is_empty(&self, total: u64) -> bool {
        self.len(total) == 0
    }

    /// The j-th variant of the shard.
    pub fn variant(&self, j: u64) -> u64 {
        self.index + j * self.count
    }

    /// The whole sweep as one shard.
    pub fn all() -> Shard {
        Shard { index: 0, count: 1 }
    }
}

/// Where rows go, in variant order.
pub trait RowSink {
    /// Take the next row.
    fn row(&mut self, eval: &Evaluator, row: &Row) -> Result<(), SweepError>;
}

/// What a run did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunSummary {
    /// Rows written.
    pub rows: u64,
    /// Rows with an error.
    pub errors: u64,
    /// Lightest variant with every margin ≥ 0: (variant, wing-box mass of both wings \[kg\]).
    pub lightest: Option<(u64, f64)>,
}

impl RunSummary {
    /// Count `row`, keeping the first lightest feasible variant.
    pub fn add(&mut self, row: &Row) {
        self.rows += 1;
        match &row.result {
            Err(_) => self.errors += 1,
            Ok(o) if o.feasible() && self.lightest.is_none_or(|(_, w)| o.wing_kg < w) => {
                self.lightest = Some((row.variant, o.wing_kg));
            }
            Ok(_) => {}
        }
    }
}

type Structure = Arc<Result<Aircraft, String>>;
type Entry = Arc<Result<LoadsEntry, EntryError>>;

/// Loads shared by the variants of a chunk, kept from one chunk to the next while still used.
#[derive(Default)]
struct Shared {
    structures: HashMap<u64, Structure>,
    entries: HashMap<u64, Entry>,
}

/// Size the variants of `shard`, in chunks of `CHUNK` on the current rayon pool, handing
/// each row to `sink` in variant order and calling `progress(rows done)` after each chunk.
///
/// While one chunk is sized, the rows of the previous one are written (`rayon::join`), so the
/// serial writing overlaps the parallel sizing; at most two chunks of rows exist at a time.
pub fn run(
    eval: &Evaluator,
    shard: Shard,
    sink: &mut (dyn RowSink + Send),
    progress: &mut (dyn FnMut(u64) + Send),
) -> Result<RunSummary, SweepError> {
    run_variants(eval, shard.len(eval.spec.total), &|j| shard.variant(j), sink, progress)
}

/// Size the variants `range` of the factorial (cut at its end), as [`run`] sizes a shard: in
/// chunks on the current rayon pool, each row to `sink` in variant order. The Python binding's
/// sweep hands contiguous ranges to its workers this way; the rows are those of a whole sweep.
pub fn run_range(
    eval: &Evaluator,
    range: std::ops::Range<u64>,
    sink: &mut (dyn RowSink + Send),
    progress: &mut (dyn FnMut(u64) + Send),
) -> Result<RunSummary, SweepError> {
    let total = eval.spec.total;
    let (start, end) = (range.start.min(total), range.end.min(total));
    run_variants(eval, end.saturating_sub(start), &|j| start + j, sink, progress)
}

/// The `n` variants `variant(0)`, `variant(1)`, … (in increasing order) in chunks.
fn run_variants(
    eval: &Evaluator,
    n: u64,
    variant: &(dyn Fn(u64) -> u64 + Sync),
    sink: &mut (dyn RowSink + Send),
    progress: &mut (dyn FnMut(u64) + Send),
) -> Result<RunSummary, SweepError> {
    let mut summary = RunSummary::default();
    let entry_bytes = estimate_entry_bytes(eval);
    let max_shared = (SHARED_LOADS_BYTES / entry_bytes.max(1)).clamp(1, CHUNK);
    let mut shared = Shared::default();
    let mut write = |rows: Option<(Vec<Row>, u64)>| -> Result<(), SweepError> {
        if let Some((rows, done)) = rows {
            for row in &rows {
                sink.row(eval, row)?;
                summary.add(row);
            }
            progress(done);
        }
        Ok(())
    };
    let mut pending: Option<(Vec<Row>, u64)> = None;
    let mut start = 0u64;
    while start < n {
        let end = (start + CHUNK as u64).min(n);
        let variants: Vec<u64> = (start..end).map(variant).collect();
        let previous = pending.take();
        let (rows, written) = rayon::join(|| chunk_rows(eval, &variants, max_shared, &mut shared), || write(previous));
        written?;
        pending = Some((rows, end));
        start = end;
    }
    write(pending)?;
    Ok(summary)
}

/// Rough size of one [`LoadsEntry`]: the loads of every case at every station.
fn estimate_entry_bytes(eval: &Evaluator) -> usize {
    let stations = eval.base.stations.len();
    let cases = 16 * eval.base.mass_cases.len() * eval.base.altitudes_m.len().max(1) + eval.base.explicit_cases.len();
    cases * stations * 3 * 8 + stations * 400
}

fn chunk_rows(eval: &Evaluator, variants: &[u64], max_shared: usize, shared: &mut Shared) -> Vec<Row> {
    let digits: Vec<Vec<u64>> = variants.iter().map(|&i| eval.spec.digits(i)).collect();
    // the distinct loads of the chunk, in order of first use, with a variant that uses them
    let mut first: HashMap<u64, usize> = HashMap::new();
    let mut order: Vec<(u64, usize)> = Vec::new();
    for (j, d) in digits.iter().enumerate() {
        let id = eval.loads_id(d);
        if let std::collections::hash_map::Entry::Vacant(e) = first.entry(id) {
            e.insert(j);
            order.push((id, j));
        }
        if order.len() > max_shared {
            break;
        }
    }
    if order.len() > max_shared {
        // too many distinct loads to share: each variant computes its own
        shared.structures.clear();
        shared.entries.clear();
        return (0..variants.len())
            .into_par_iter()
            .map(|j| {
                let d = &digits[j];
                eval.row(variants[j], d, &eval.loads_entry(&eval.structure(d), d))
            })
            .collect();
    }
    // models from the sheet, one per distinct rebuild values not already at hand
    let mut structure_of: Vec<(u64, usize)> = Vec::new();
    for &(_, j) in &order {
        let sid = eval.structure_id(&digits[j]);
        if !shared.structures.contains_key(&sid) && !structure_of.iter().any(|s| s.0 == sid) {
            structure_of.push((sid, j));
        }
    }
    let built: Vec<(u64, Structure)> =
        structure_of.par_iter().map(|&(sid, j)| (sid, Arc::new(eval.structure(&digits[j])))).collect();
    shared.structures.extend(built);
    let missing: Vec<(u64, usize)> = order.iter().copied().filter(|(id, _)| !shared.entries.contains_key(id)).collect();
    let computed: Vec<(u64, Entry)> = missing
        .par_iter()
        .map(|&(id, j)| {
            let s = &shared.structures[&eval.structure_id(&digits[j])];
            (id, Arc::new(eval.loads_entry(s, &digits[j])))
        })
        .collect();
    shared.entries.extend(computed);
    // keep only what this chunk uses
    let used: std::collections::HashSet<u64> = order.iter().map(|o| o.0).collect();
    shared.entries.retain(|id, _| used.contains(id));
    let used_structures: std::collections::HashSet<u64> =
        order.iter().map(|&(_, j)| eval.structure_id(&digits[j])).collect();
    shared.structures.retain(|id, _| used_structures.contains(id));
    let entries = &shared.entries;
    (0..variants.len())
        .into_par_iter()
        .map(|j| {
            let d = &digits[j];
            eval.row(variants[j], d, &entries[&eval.loads_id(d)])
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_split_the_variants() {
        let s = Shard::parse("1/3").unwrap();
        assert_eq!((s.len(10), s.variant(0), s.variant(3)), (3, 1, 10));
        assert_eq!(Shard::parse("2/3").unwrap().len(10), 3);
        assert_eq!(Shard::parse("0/3").unwrap().len(10), 4);
        assert_eq!(Shard::parse("5/8").unwrap().len(3), 0);
        for bad in ["3/3", "1", "a/2", "0/0", "-1/2"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
    }
}
