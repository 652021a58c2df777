"""The per-call overhead of ``wingbox.size`` from Python against ``wingbox::size`` in Rust
(``examples/size_timing.rs``), measured in one run, interleaved, with the load average.

    cargo build --release --example size_timing
    python python/examples/overhead.py [ROUNDS] [CALLS]     # from the repository root

For each aircraft and with or without the structure stage it prints the minimum and median
wall time per call of: the Rust loop; ``wingbox.size(ac)`` (the call: sizing without the GIL
and the result object); ``wingbox.size(ac).mass["wing"]`` (the call and the JSON document as
Python objects); ``wingbox.size(ac).to_json()``.
"""

from __future__ import annotations

import os
import re
import statistics
import subprocess
import sys
import time
from typing import Dict, List, Tuple

import wingbox

RUST = os.path.join("target", "release", "examples", "size_timing")
CASES = [("aircraft/baruna.xlsx", True), ("aircraft/male-uav.xlsx", True), ("aircraft/male-uav.xlsx", False)]


def python_loop(ac: wingbox.Aircraft, calls: int, structure: bool, what: str) -> List[float]:
    f = {
        "size": lambda: wingbox.size(ac, structure=structure),
        "size+mass": lambda: wingbox.size(ac, structure=structure).mass["wing"],
        "size+json": lambda: wingbox.size(ac, structure=structure).to_json(),
    }[what]
    f()
    times = []
    for _ in range(calls):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return times


def rust_loop(path: str, calls: int, structure: bool) -> Tuple[float, float]:
    args = [RUST, path, str(calls)] + ([] if structure else ["--no-structure"])
    out = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    m = re.search(r"min ([0-9.]+) ms, median ([0-9.]+) ms", out)
    if m is None:
        raise RuntimeError(f"{RUST}: unexpected output {out!r}")
    return float(m.group(1)), float(m.group(2))


def main() -> None:
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    calls = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    print(f"load average before: {os.getloadavg()}")
    rows: Dict[Tuple[str, bool], Dict[str, List[Tuple[float, float]]]] = {}
    for r in range(rounds):
        for path, structure in CASES:
            ac = wingbox.read(path)
            key = (path, structure)
            res = rows.setdefault(key, {"rust": [], "size": [], "size+mass": [], "size+json": []})
            mn, md = rust_loop(path, calls, structure)
            res["rust"].append((mn, md))
            for what in ("size", "size+mass", "size+json"):
                t = python_loop(ac, calls, structure, what)
                res[what].append((min(t) * 1e3, statistics.median(t) * 1e3))
    print(f"load average after: {os.getloadavg()}")
    print("| aircraft | structure | Rust wingbox::size [ms] | wingbox.size [ms] | + .mass['wing'] [ms] | + .to_json() [ms] | overhead of the call [ms] |")
    print("|---|---|---|---|---|---|---|")
    for (path, structure), res in rows.items():
        best = {k: (min(v[0] for v in vals), statistics.median(v[1] for v in vals)) for k, vals in res.items()}
        over = best["size"][0] - best["rust"][0]
        cells = " | ".join(f"{best[k][0]:.3f} (median {best[k][1]:.3f})" for k in ("rust", "size", "size+mass", "size+json"))
        print(f"| {path} | {'yes' if structure else 'no'} | {cells} | {over:+.3f} |")


if __name__ == "__main__":
    main()
