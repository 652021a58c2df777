"""A Baruna-1 trade study on a local Dask cluster, and its speed-up over one worker.

    python python/examples/dask_sweep.py [WORKERS] [ROUNDS]     # from the repository root

The sweep varies the front spar (the model is rebuilt for each value), the rib and stringer
pitches and the skin material: 3 × 201 × 51 × 2 = 61 506 variants. It runs four ways, each
giving the same rows (checked here): in this process on one thread and on every core (rayon),
and on a ``dask.distributed.LocalCluster`` of one worker and of WORKERS workers (default 2),
each worker one process with one thread, the factorial cut into tasks of ``DEFAULT_CHUNK``
variants. The four are interleaved over ROUNDS rounds (default 3) on clusters started once,
and the load average and the CPU the run got (CPU seconds of this process and the workers per
wall second) are printed with each time: on a shared machine, compare the ratios of one run. The same code runs on a Slurm-backed cluster: replace ``LocalCluster(...)`` by
``dask_jobqueue.SLURMCluster(...)`` (docs/python.md).
"""

from __future__ import annotations

import os
import statistics
import sys
import time
from typing import Dict, List

from dask.distributed import Client, LocalCluster

import wingbox

INPUT = "aircraft/baruna.xlsx"
VARY = {
    "front_spar": [0.18, 0.20, 0.22],
    "rib_pitch[mm]": "400:800:2",
    "stringer_pitch[mm]": "120:170:1",
    "skin_material": ["AL2024-T3", "AL7075-T6"],
}


def cpu_seconds(client) -> float:
    """CPU time [s] of this process, plus that of the cluster's workers when given."""
    own = time.process_time()
    if client is None:
        return own
    return own + sum(client.run(time.process_time).values())


def cluster(workers: int):
    c = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
    client = Client(c)
    client.run(lambda: __import__("wingbox"))  # workers import wingbox before the clock
    return c, client


def main() -> None:
    workers = int(sys.argv[1]) if len(sys.argv) > 1 else 2
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    ac = wingbox.read(INPUT)
    (c1, client1), (cn, clientn) = cluster(1), cluster(workers)
    ways = {
        "this process, 1 thread": (None, lambda: wingbox.sweep(ac, VARY, threads=1)),
        "Dask LocalCluster, 1 worker × 1 thread": (client1, lambda: wingbox.sweep(ac, VARY, executor=client1.get_executor())),
        f"Dask LocalCluster, {workers} workers × 1 thread": (
            clientn,
            lambda: wingbox.sweep(ac, VARY, executor=clientn.get_executor()),
        ),
        "this process, every core": (None, lambda: wingbox.sweep(ac, VARY)),
    }
    times: Dict[str, List[float]] = {k: [] for k in ways}
    cores: Dict[str, List[float]] = {k: [] for k in ways}
    reference = None
    try:
        for r in range(rounds):
            for label, (client, f) in ways.items():
                load = os.getloadavg()[0]
                cpu0 = cpu_seconds(client)
                t = time.perf_counter()
                result = f()
                dt = time.perf_counter() - t
                used = cpu_seconds(client) - cpu0
                times[label].append(dt)
                cores[label].append(used / dt)
                csv = result.csv()
                reference = reference or csv
                assert csv == reference, f"{label}: the rows differ"
                print(
                    f"round {r + 1}  {label:40s} {dt:7.2f} s  {len(result) / dt:7.0f} variants/s  "
                    f"CPU {used / dt:.2f} cores  load {load:.2f}"
                )
    finally:
        for client, c in ((client1, c1), (clientn, cn)):
            client.close()
            c.close()
    labels = list(ways)
    print(f"{INPUT}: {len(result)} variants, {rounds} rounds; lightest with every margin ≥ 0: {result.lightest}")
    print("| run | min [s] | median [s] | CPU used, median [cores] |")
    print("|---|---|---|---|")
    for label in labels:
        print(
            f"| {label} | {min(times[label]):.2f} | {statistics.median(times[label]):.2f} | "
            f"{statistics.median(cores[label]):.2f} |"
        )
    d1, dn, one, every = (statistics.median(times[k]) for k in labels[1:3] + labels[0:1] + labels[3:4])
    print(f"speed-up (medians): Dask {workers} workers over 1 worker {d1 / dn:.2f}; over this process on 1 thread "
          f"{one / dn:.2f}; this process on every core over 1 thread {one / every:.2f}")


if __name__ == "__main__":
    main()
