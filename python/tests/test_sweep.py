"""`wingbox.sweep` gives the rows of `wingbox sweep` (the source: the CLI's CSV file), row by
row and byte for byte, serially and spread over executors: threads, processes and a local Dask
cluster; a sweep of an aircraft with values set gives the rows of the CLI on a sheet holding
them."""

from __future__ import annotations

import csv
import io
import multiprocessing
import shutil
import struct
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from pathlib import Path

import distributed
import numpy as np
import pytest

import wingbox
from conftest import ROOT, edit_parameter

UAV = "aircraft/male-uav.xlsx"
# 7 × 2 × 2 × 2 = 56 variants; rear_spar = 0.2 with front_spar = 0.2 is refused by the reader
VARY = {
    "rib_pitch[mm]": "200:800:100",
    "front_spar": [0.15, 0.2],
    "rear_spar": "0.2,0.6",
    "skin_material": ["AL2024-T3", "AL7075-T6"],
}
VARY_ARGS = ["rib_pitch[mm]=200:800:100", "front_spar=0.15,0.2", "rear_spar=0.2,0.6", "skin_material=AL2024-T3,AL7075-T6"]


def cli_sweep(cli, tmp_path: Path, input: str, args, extra=(), cwd: Path = ROOT) -> str:
    out = tmp_path / "cli-sweep.csv"
    cmd = ["sweep", input, "-o", str(out), "-q", *extra]
    for a in args:
        cmd += ["--vary", a]
    cli.run(cmd, cwd=cwd)
    return out.read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def cli_csv(cli, tmp_path_factory) -> str:
    return cli_sweep(cli, tmp_path_factory.mktemp("sweep"), UAV, VARY_ARGS)


@pytest.fixture(scope="module")
def serial() -> wingbox.SweepResult:
    return wingbox.sweep(UAV, VARY)


def bits(x: float) -> int:
    return struct.unpack("<Q", struct.pack("<d", x))[0]


def test_serial_sweep_is_the_cli_file(serial, cli_csv):
    assert serial.csv() == cli_csv
    assert len(serial) == 56 and serial.errors == 7 * 2  # front 0.2, rear 0.2: both materials
    assert serial.definition == cli_csv.splitlines()[0]


def test_columns_equal_the_cli_rows(serial, cli_csv):
    lines = cli_csv.splitlines()
    rows = list(csv.DictReader(io.StringIO("\n".join(lines[1:]))))
    cols = serial.columns
    assert serial.header == list(rows[0])
    assert cols["variant"].tolist() == [int(r["variant"]) for r in rows]
    for header in serial.header[1:]:
        key = header.split(" [")[0]
        col = cols[key]
        if isinstance(col, np.ndarray) and col.dtype == np.float64:
            want = [bits(float(r[header])) if r[header] else None for r in rows]
            got = [None if np.isnan(v) else bits(v) for v in col.tolist()]
            assert got == want, header
        else:
            assert list(col) == [r[header] for r in rows], header
    # the errors are the reader's message, naming the cell (as wingbox size would)
    bad = [e for e in cols["error"] if e]
    assert len(bad) == 14 and all("rear_spar (0.2) must lie aft of front_spar (0.2)" in e for e in bad)
    # the lightest variant with every margin ≥ 0, as the CLI's summary reports it
    feasible = [(w, v) for v, w, e, m in zip(cols["variant"], cols["wing"], cols["error"], cols["ms_min"]) if not e and m >= -1e-9]
    w, v = min(feasible)
    assert serial.lightest == (int(v), w)


def test_thread_and_process_executors_give_the_serial_rows(serial):
    with ThreadPoolExecutor(2) as ex:
        assert wingbox.sweep(UAV, VARY, executor=ex, chunk=9).csv() == serial.csv()
    with ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("spawn")) as ex:
        r = wingbox.sweep(UAV, VARY, executor=ex, chunk=5)
    assert r.csv() == serial.csv()
    assert r.lightest == serial.lightest and r.errors == serial.errors


def test_local_dask_cluster_gives_the_serial_rows(serial):
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            r = wingbox.sweep(UAV, VARY, executor=client.get_executor(), chunk=6)
            assert r.csv() == serial.csv()
            # an aircraft with a value set, pickled to the workers
            ac = wingbox.read(UAV)
            ac.set("stringer_pitch", 120, "mm")
            assert wingbox.sweep(ac, VARY, executor=client.get_executor(), chunk=10).csv() == wingbox.sweep(ac, VARY).csv()


def test_values_set_give_the_rows_of_a_sheet_holding_them(cli, tmp_path, monkeypatch):
    for name in ("a", "b"):
        shutil.copytree(ROOT / "aircraft/male-uav", tmp_path / name / "male-uav")
    edit_parameter(tmp_path / "b/male-uav", "stringer_pitch", "120", "mm")
    want = cli_sweep(cli, tmp_path, "male-uav", VARY_ARGS, cwd=tmp_path / "b")
    monkeypatch.chdir(tmp_path / "a")
    ac = wingbox.read("male-uav")
    ac.set("stringer_pitch", 120, "mm")
    got = wingbox.sweep(ac, VARY)
    assert got.csv().splitlines()[1:] == want.splitlines()[1:]
    assert " | set stringer_pitch=0.12 | vary rib_pitch[mm]=200:800:100 |" in got.definition


def test_iterated_sweep_and_array_values_equal_the_cli(cli, tmp_path):
    want = cli_sweep(cli, tmp_path, UAV, ["rib_pitch=0.4,0.5", "stringer_material=AL2024-T3,AL7075-T6"], ["--iterate"])
    got = wingbox.sweep(UAV, {"rib_pitch": np.array([0.4, 0.5]), "stringer_material": ["AL2024-T3", "AL7075-T6"]}, iterate=True)
    assert got.csv() == want
    assert got.columns["converged"].tolist() == [True] * 4
    assert (got.columns["iterations"] > 1).all()


def test_csv_file_and_bad_arguments(serial, cli_csv, tmp_path):
    serial.to_csv(tmp_path / "s.csv")
    assert (tmp_path / "s.csv").read_text(encoding="utf-8") == cli_csv
    with pytest.raises(wingbox.UsageError, match="did you mean 'rib_pitch'"):
        wingbox.sweep(UAV, {"rib_pich": "0.4,0.5"})
    with pytest.raises(wingbox.UsageError, match="unknown material 'Unobtainium'"):
        wingbox.sweep(UAV, {"skin_material": ["Unobtainium"]})
    with pytest.raises(wingbox.UsageError, match="is not a number"):
        wingbox.sweep(UAV, {"rib_pitch": [True]})
