#!/usr/bin/env bash
# Compute-only benchmarks (criterion, benches/pipeline.rs): Baruna-1 envelope + loads + sizing,
# and the N stations × C cases grid, then the log-log slope of time against N·C over the grid
# and the per-core throughput at N = 400, C = 1000. Run when the machine is quiet.
#
# Usage: scripts/bench_compute.sh [criterion options, e.g. --measurement-time 10]
set -euo pipefail
cd "$(dirname "$0")/.."
TARGET=${CARGO_TARGET_DIR:-target}
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
cargo bench --bench pipeline -- "$@" 2>&1 | grep -E "^(baruna|grid)/|time:|thrpt:"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$TARGET/criterion" <<'PY'
import json, math, os, sys
root = sys.argv[1]
def est(group, name):
    e = json.load(open(os.path.join(root, group, name, "new", "estimates.json")))
    return e["median"]["point_estimate"] * 1e-9, e["median"]["confidence_interval"]
t, ci = est("baruna", "size")
print(f"\nbaruna/size: median {t*1e6:.1f} µs (95% CI {ci['lower_bound']/1e3:.1f}–{ci['upper_bound']/1e3:.1f} µs); target < 100 µs")
rows = []
for n in (40, 400, 4000):
    for c in (10, 100, 1000):
        t, _ = est("grid", f"{n}x{c}")
        rows.append((n, c, t))
print("\n| N | C | N·C | median | station-cases/s |\n|---:|---:|---:|---:|---:|")
for n, c, t in rows:
    print(f"| {n} | {c} | {n*c} | {t*1e3:.3f} ms | {n*c/t:.3g} |")
x = [math.log(n * c) for n, c, _ in rows]
y = [math.log(t) for _, _, t in rows]
mx, my = sum(x) / len(x), sum(y) / len(y)
slope = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sum((a - mx) ** 2 for a in x)
print(f"\nlog-log slope of time against N·C over the grid: {slope:.3f} (target 1.00 ± 0.1)")
T = {(n, c): t for n, c, t in rows}
def fit(pts):
    xs = [math.log(a) for a, _ in pts]; ys = [math.log(b) for _, b in pts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((a - mx) * (b - my) for a, b in zip(xs, ys)) / sum((a - mx) ** 2 for a in xs)
print("slope in C at fixed N: " + ", ".join(f"N={n}: {fit([(c, T[n, c]) for c in (10, 100, 1000)]):.3f}" for n in (40, 400, 4000)))
print("slope in N at fixed C: " + ", ".join(f"C={c}: {fit([(n, T[n, c]) for n in (40, 400, 4000)]):.3f}" for c in (10, 100, 1000)))
print(f"slope over the grid without C = 10: {fit([(n * c, T[n, c]) for n in (40, 400, 4000) for c in (100, 1000)]):.3f}")
# cost model t = a·N·C + b·N + c0 (least squares): per station-case, per station, fixed
import itertools
A = [[n * c, n, 1.0] for n, c, _ in rows]
bvec = [t for *_, t in rows]
# normal equations, weighted by 1/t so that small configurations count
W = [1 / t for t in bvec]
M = [[sum(W[k] ** 2 * A[k][i] * A[k][j] for k in range(len(A))) for j in range(3)] for i in range(3)]
v = [sum(W[k] ** 2 * A[k][i] * bvec[k] for k in range(len(A))) for i in range(3)]
# solve 3x3
import copy
m = copy.deepcopy(M); r = v[:]
for i in range(3):
    p = max(range(i, 3), key=lambda k: abs(m[k][i])); m[i], m[p] = m[p], m[i]; r[i], r[p] = r[p], r[i]
    for k in range(i + 1, 3):
        f = m[k][i] / m[i][i]
        m[k] = [a - f * b for a, b in zip(m[k], m[i])]; r[k] -= f * r[i]
sol = [0.0] * 3
for i in reversed(range(3)):
    sol[i] = (r[i] - sum(m[i][j] * sol[j] for j in range(i + 1, 3))) / m[i][i]
a, b, c0 = sol
print(f"cost model t ≈ a·N·C + b·N + c: a = {a*1e9:.1f} ns per station-case, b = {b*1e9:.0f} ns per station, c = {c0*1e6:.1f} µs")
t400 = next(t for n, c, t in rows if (n, c) == (400, 1000))
print(f"N = 400, C = 1000: {400*1000/t400:.3g} station-case evaluations per second (target ≥ 1e7 per core)")
PY
