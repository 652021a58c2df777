"""Errors map to exceptions with their locations: entries of the bad-input corpus
(tests/bad_inputs/, whose expected messages tests/readers/bad_input_corpus.rs lists) raise
`wingbox.InputError` whose text is the CLI's message and whose attributes are its parts."""

from __future__ import annotations

import pickle

import pytest

import wingbox
from conftest import ROOT

CORPUS = ROOT / "tests/bad_inputs"

# entry, then (file, sheet, row, column letters, line) and the hint's words, as the corpus test
# expects them (tests/readers/bad_input_corpus.rs)
CASES = [
    ("xlsx/text_in_number.xlsx", ("xlsx/text_in_number.xlsx", "Stations", 3, "B", None), None),
    (
        "csv/decimal_comma_semicolon",
        ("csv/decimal_comma_semicolon/Aircraft.csv", "Aircraft", 7, "B", None),
        "use a point as the decimal separator",
    ),
    (
        "csv/near_miss_header",
        ("csv/near_miss_header/Stations.csv", "Stations", 1, None, None),
        "did you mean 'y [m]' instead of 'yy [m]'?",
    ),
    ("csv/latin1_encoding", ("csv/latin1_encoding/Stations.csv", None, None, None, 5), "save the CSV as UTF-8"),
    ("ods/missing_aircraft_sheet.ods", ("ods/missing_aircraft_sheet.ods", None, None, None, None), None),
    ("csv/negative_gauge", ("csv/negative_gauge/Gauges.csv", "Gauges", 2, "B", None), None),
]


@pytest.mark.parametrize("entry, where, hint", CASES, ids=[c[0] for c in CASES])
def test_corpus_errors_are_located_input_errors(entry, where, hint, cli, monkeypatch):
    monkeypatch.chdir(CORPUS)
    cli_text = cli.run(["validate", entry], cwd=CORPUS, code=1).stderr
    with pytest.raises(wingbox.InputError) as info:
        wingbox.read(entry)
    e = info.value
    assert str(e) in cli_text, f"{e} not in the CLI's message {cli_text!r}"
    assert (e.file, e.sheet, e.row, e.column, e.line) == where
    if where[3] is not None:
        assert e.cell == f"{where[3]}{where[2]}" and e.col == ord(where[3]) - ord("A")
    if hint is None:
        assert e.hint is None or e.hint in str(e)
    else:
        assert hint in e.hint and f"({e.hint})" in str(e)
    assert isinstance(e, ValueError) and isinstance(e, wingbox.Error)
    assert e.errors == [e]
    # pickled (e.g. from a Dask worker) with its attributes
    again = pickle.loads(pickle.dumps(e))
    assert (again.file, again.sheet, again.row, again.col, again.hint, str(again)) == (
        e.file,
        e.sheet,
        e.row,
        e.col,
        e.hint,
        str(e),
    )


def test_a_missing_file_is_file_not_found(monkeypatch):
    monkeypatch.chdir(CORPUS)
    with pytest.raises(FileNotFoundError) as info:
        wingbox.read("xlsx/does_not_exist.xlsx")
    assert info.value.filename == "xlsx/does_not_exist.xlsx"
    with pytest.raises(FileNotFoundError):
        wingbox.size("xlsx/does_not_exist.xlsx")
