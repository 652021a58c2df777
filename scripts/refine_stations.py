#!/usr/bin/env python3
"""Write a copy of a CSV-folder aircraft whose Stations sheet holds N stations: the original
stations plus points spaced evenly in y, every column interpolated linearly (so the running
loads, masses and geometry are the same piecewise-linear functions as the original's).

    scripts/refine_stations.py aircraft/baruna 10000 /tmp/baruna-10k

The other sheets and the airfoil folder beside the input are copied unchanged (the airfoil is
named relative to the folder's parent, docs/design.md §4). Used by scripts/bench_stations.sh.
"""
import csv
import shutil
import sys
from pathlib import Path


def main():
    src, n, out = Path(sys.argv[1]), int(sys.argv[2]), Path(sys.argv[3])
    out.mkdir(parents=True, exist_ok=True)
    for f in src.glob("*.csv"):
        if f.name != "Stations.csv":
            shutil.copy(f, out / f.name)
    airfoils = src.parent / "airfoils"
    if airfoils.is_dir() and airfoils.resolve() != (out.parent / "airfoils").resolve():
        shutil.copytree(airfoils, out.parent / "airfoils", dirs_exist_ok=True)
    rows = list(csv.reader(open(src / "Stations.csv", newline="")))
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:] if r]
    y = [r[0] for r in data]
    extra = max(n - len(y), 0)
    grid = sorted(set(y) | {y[0] + (y[-1] - y[0]) * k / (extra + 1) for k in range(1, extra + 1)})
    with open(out / "Stations.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        j = 0
        for yi in grid:
            while j + 1 < len(y) - 1 and y[j + 1] < yi:
                j += 1
            t = 0.0 if y[j + 1] == y[j] else (yi - y[j]) / (y[j + 1] - y[j])
            t = min(max(t, 0.0), 1.0)
            w.writerow([repr(yi)] + [repr(a + t * (b - a)) for a, b in zip(data[j][1:], data[j + 1][1:])])


if __name__ == "__main__":
    main()
