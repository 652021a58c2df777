"""`wingbox.Aircraft`: parameters read and set by catalogue name with units checked, stations as
NumPy arrays, pickling. The sources: the Baruna-1 sheets (aircraft/baruna/*.csv, of which
aircraft/baruna.xlsx is the conversion), the CLI on a sheet holding the values set, and the
catalogue table of docs/design.md §4."""

from __future__ import annotations

import csv
import json
import pickle
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

import wingbox
from conftest import ROOT, copy_baruna_csv, edit_parameter

BARUNA = "aircraft/baruna.xlsx"


def test_parameters_read_as_the_sheet_gives_them():
    ac = wingbox.read(BARUNA)
    # aircraft/baruna/Aircraft.csv: rib_pitch 600 mm, stringer_pitch 152.4 mm, mtow 144560 kg
    assert ac["rib_pitch"] == 0.6
    assert ac.get("rib_pitch", "mm") == 600.0
    assert ac.get("rib_pitch", "in") == 600.0 / 25.4  # 1 in = 25.4 mm exactly (NIST SP 811)
    assert ac.get("stringer_pitch", "mm") == 152.4
    assert ac["mtow"] == 144560.0
    assert ac.get("mtow", "t") == 144.56
    assert ac["vc"] == 151.0 and ac["vd"] == 236.0
    assert ac["altitudes"] == [0.0, 6000.0]
    assert ac["skin_material"] == "AL2024-T3" and ac["stringer_material"] == "Ti-6Al-4V"
    assert ac["airfoil"] == "airfoils/ms317.dat"
    assert ac["regulation"] == "part25" and ac["method"] == "standard" and ac["cases"] == "generated"
    # not in the sheet: the catalogue's defaults (docs/design.md §4)
    assert ac["vb"] is None
    assert ac["mass_factor_covers"] == 1.0
    assert ac["reference_axis"] == (0.20 + 0.65) / 2  # mid-box default
    assert ac.name == "Baruna-1" and ac.path == BARUNA and ac.changes == []
    assert "rib_pitch" in ac and "rib_pich" not in ac


def test_stations_are_the_sheet_columns():
    ac = wingbox.read(BARUNA)
    with open(ROOT / "aircraft/baruna/Stations.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    header = {k.split(" [")[0]: k for k in rows[0]}
    # the model's stations: the sheet's rows, plus the station wingbox adds at the side of body
    # (docs/method.md §5.10) when no row is there
    y = ac.stations["y"].tolist()
    sheet_y = [float(r[header["y"]]) for r in rows]
    assert [v for v in y if v not in sheet_y] == [ac["side_of_body"]]
    at = [y.index(v) for v in sheet_y]
    for key in ("y", "chord", "x_le", "cl"):
        # the sheet's metres and pure numbers, read as written
        assert [ac.stations[key][i] for i in at] == [float(r[header[key]]) for r in rows], key
    assert ac.stations["y"].dtype == np.float64
    assert np.isnan(ac.stations["t_skin_upper"]).all() == (header.get("t_skin_upper") is None)


def test_catalogue_is_the_parameter_table_of_the_design_document():
    text = (ROOT / "docs/design.md").read_text(encoding="utf-8")
    table = text.split("<!-- catalogue:start -->")[1].split("<!-- catalogue:end -->")[0]
    names = re.findall(r"^\| `([a-z_0-9]+)` \|", table, flags=re.M)
    cat = wingbox.catalogue()
    assert [p["name"] for p in cat] == names
    rib = next(p for p in cat if p["name"] == "rib_pitch")
    assert (rib["kind"], rib["unit"], rib["default"], rib["range"], rib["sweep"]) == (
        "number",
        "m",
        "required",
        "> 0",
        "sizing",
    )
    assert wingbox.read(BARUNA).describe("front_spar")["default"] == 0.2


def test_units_are_checked():
    ac = wingbox.read(BARUNA)
    # the reader's message for a cell of the wrong dimension (src/input/units.rs)
    with pytest.raises(wingbox.UnitError, match=r"parameter 'rib_pitch': unit 'kg' is a mass, but this value is a length"):
        ac.set("rib_pitch", 5, "kg")
    with pytest.raises(wingbox.UnitError, match=r"unknown unit 'furlong'"):
        ac.set("rib_pitch", 5, "furlong")
    with pytest.raises(wingbox.UnitError, match=r"'skin_material' is text and takes no unit"):
        ac.set("skin_material", "AL7075-T6", "mm")
    with pytest.raises(wingbox.UnitError):
        ac.get("mtow", "m")
    with pytest.raises(TypeError, match="takes a number"):
        ac["rib_pitch"] = "600"
    with pytest.raises(KeyError, match="did you mean 'rib_pitch'"):
        ac["rib_pich"]
    with pytest.raises(wingbox.UsageError, match="not a finite number"):
        ac["rib_pitch"] = float("nan")
    assert ac.changes == []


def test_values_set_give_what_a_sheet_holding_them_gives(cli, tmp_path):
    """Set in Python on the original sheets == the CLI on a copy whose Aircraft.csv holds the
    values (JSON text compared whole)."""
    orig = copy_baruna_csv(tmp_path / "a")
    edited = copy_baruna_csv(tmp_path / "b")
    edit_parameter(edited, "rib_pitch", "550", "mm")
    edit_parameter(edited, "rear_spar", "0.62", "-")
    edit_parameter(edited, "stringer_material", "AL7075-T6", "")
    edit_parameter(edited, "vd", "460", "kt")
    cli.run(["size", "baruna", "--json", str(tmp_path / "b.json"), "-o", str(tmp_path / "b.xlsx"), "-q"], cwd=edited.parent)
    ac = wingbox.read(orig)
    ac.set("rib_pitch", 550, "mm")
    ac["rear_spar"] = 0.62
    ac.update({"stringer_material": "AL7075-T6", "vd": (460, "kt")})
    assert ac["rib_pitch"] == 0.55 and ac.get("vd", "kt") == 460.0
    assert [k for k, _ in ac.changes] == ["rib_pitch", "rear_spar", "stringer_material", "vd"]
    got = json.loads(wingbox.size(ac).to_json())
    want = json.loads((tmp_path / "b.json").read_text(encoding="utf-8"))
    assert got == want
    assert got["aircraft"]["rib_pitch"] == 0.55 and got["aircraft"]["rear_spar"] == 0.62


def test_a_refused_value_raises_the_readers_located_error_and_changes_nothing(cli, tmp_path, monkeypatch):
    edited = copy_baruna_csv(tmp_path / "b")
    edit_parameter(edited, "rear_spar", "0.1", "-")
    cli_text = cli.run(["validate", "baruna"], cwd=edited.parent, code=1).stderr
    copy_baruna_csv(tmp_path / "a")
    monkeypatch.chdir(tmp_path / "a")
    ac = wingbox.read("baruna")
    before = wingbox.size(ac).to_json()
    with pytest.raises(wingbox.InputError) as info:
        ac["rear_spar"] = 0.1
    e = info.value
    # the CLI's message for the sheet holding the value (wingbox validate), file and cell included
    assert str(e).startswith("baruna/Aircraft.csv line ")
    assert str(e) in cli_text
    assert (e.file, e.sheet, e.column, e.cell) == ("baruna/Aircraft.csv", "Aircraft", "B", f"B{e.row}")
    # the CSV form of the location (docs/design.md §7): line and parameter name
    assert e.location.startswith("baruna/Aircraft.csv line ") and e.location.endswith("(rear_spar)")
    assert str(e).startswith(e.location + ": ")
    assert "rear_spar (0.1) must lie aft of front_spar (0.2)" in e.message
    assert ac["rear_spar"] == 0.65 and ac.changes == []
    assert wingbox.size(ac).to_json() == before


def test_list_and_cleared_parameters(tmp_path):
    ac = wingbox.read(BARUNA)
    ac.set("altitudes", [0, 10000], "ft")
    assert ac["altitudes"] == [0.0, 3048.0]  # 1 ft = 0.3048 m exactly
    ac["altitudes"] = (0, 6000)  # a tuple of numbers is the list, SI
    assert ac["altitudes"] == [0.0, 6000.0]
    ac["altitudes"] = ([0, 10000], "ft")
    assert ac["altitudes"] == [0.0, 3048.0]
    ac["vd"] = None  # cleared: the default 1.25 vc (docs/design.md §4)
    assert ac["vd"] is None
    r = wingbox.size(ac)
    assert sorted({float(c) for c in r.cases["altitude"]}) == [0.0, 3048.0]


def test_pickle_reads_the_file_again_with_the_values_set(tmp_path):
    path = tmp_path / "uav.xlsx"
    shutil.copy(ROOT / "aircraft/male-uav.xlsx", path)
    ac = wingbox.read(path)
    ac.set("rib_pitch", 400, "mm")
    again = pickle.loads(pickle.dumps(ac))
    assert again.changes == ac.changes and again["rib_pitch"] == 0.4
    assert wingbox.size(again).to_json() == wingbox.size(ac).to_json()
    c = ac.copy()
    c["rib_pitch"] = 0.5
    assert ac["rib_pitch"] == 0.4 and c["rib_pitch"] == 0.5
    blob = pickle.dumps(ac)
    path.write_bytes(path.read_bytes() + b"\0")
    with pytest.raises(wingbox.UsageError, match="the file changed since it was read"):
        pickle.loads(blob)


def test_sizing_from_threads_gives_the_results_of_one():
    """Four sizings on two threads (each releases the GIL while it sizes, so they overlap):
    the JSON of a sizing alone."""
    from concurrent.futures import ThreadPoolExecutor

    ac = wingbox.read("aircraft/male-uav.xlsx")
    alone = wingbox.size(ac).to_json()
    with ThreadPoolExecutor(2) as ex:
        results = list(ex.map(lambda _: wingbox.size(ac).to_json(), range(4)))
    assert results == [alone] * 4
