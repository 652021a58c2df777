"""The type stubs and annotations: mypy accepts the package and its examples (the stubs
python/wingbox/_wingbox.pyi type the extension), and stubtest finds the stubs equal to the
installed extension module (every class, function and signature on both sides)."""

from __future__ import annotations

import subprocess
import sys

from conftest import ROOT


def test_mypy_accepts_the_package_and_its_examples(tmp_path):
    args = ["--config-file", str(ROOT / "pyproject.toml"), "--cache-dir", str(tmp_path / "cache")]
    p = subprocess.run(
        [sys.executable, "-m", "mypy", *args, "python/wingbox", "python/examples"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stdout + p.stderr


def test_stubs_match_the_extension_module(tmp_path):
    # run outside the repository, so that `wingbox` is the installed package
    args = ["--mypy-config-file", str(ROOT / "pyproject.toml")]
    p = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "wingbox", *args],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stdout + p.stderr
