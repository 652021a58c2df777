"""Fixtures of the Python tests: the repository root as working directory, the `wingbox`
binary of the same checkout (the CLI the results are compared with), and CLI runs."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path
from typing import Iterator, List

import pytest

ROOT = Path(__file__).resolve().parents[2]
# $WINGBOX_BIN relative to the directory pytest was started in
_ENV_BIN = Path(os.environ["WINGBOX_BIN"]).resolve() if os.environ.get("WINGBOX_BIN") else None


def _binary() -> Path:
    """The CLI: $WINGBOX_BIN, else target/release/wingbox, else target/debug/wingbox."""
    candidates = [_ENV_BIN] if _ENV_BIN else [ROOT / "target/release/wingbox", ROOT / "target/debug/wingbox"]
    for c in candidates:
        if c.is_file():
            return c
    raise RuntimeError(
        "no wingbox binary: build it (cargo build --release) or set WINGBOX_BIN; tried "
        + ", ".join(map(str, candidates))
    )


@pytest.fixture(autouse=True, scope="session")
def at_root() -> Iterator[Path]:
    """Every test (and module fixture) runs in the repository root, so that inputs are named as
    in the README."""
    before = os.getcwd()
    os.chdir(ROOT)
    yield ROOT
    os.chdir(before)


@pytest.fixture(autouse=True)
def back_at_root() -> Iterator[None]:
    """A test that changes the working directory (monkeypatch.chdir) leaves it at the root."""
    yield
    os.chdir(ROOT)


class Cli:
    """The `wingbox` binary."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def run(self, args: List[str], cwd: Path = ROOT, code: int = 0) -> subprocess.CompletedProcess:
        p = subprocess.run([str(self.path), *args], cwd=cwd, capture_output=True, text=True)
        assert p.returncode == code, f"wingbox {' '.join(args)}: exit {p.returncode}\n{p.stderr}"
        return p


@pytest.fixture(scope="session")
def cli() -> Cli:
    return Cli(_binary())


def copy_baruna_csv(dest: Path) -> Path:
    """The Baruna-1 CSV folder copied to dest/baruna with the airfoil it names (dest/airfoils);
    returns dest/baruna."""
    folder = dest / "baruna"
    shutil.copytree(ROOT / "aircraft/baruna", folder)
    shutil.copytree(ROOT / "aircraft/airfoils", dest / "airfoils")
    return folder


def edit_parameter(folder: Path, name: str, value: str, unit: str) -> None:
    """Write `value` and `unit` into the row of parameter `name` of folder/Aircraft.csv."""
    path = folder / "Aircraft.csv"
    lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
    for i, line in enumerate(lines):
        if line.split(",", 1)[0] == name:
            rest = line.split(",", 3)
            note = rest[3] if len(rest) > 3 else "\n"
            lines[i] = f"{name},{value},{unit},{note}"
            break
    else:
        raise KeyError(name)
    path.write_text("".join(lines), encoding="utf-8")
