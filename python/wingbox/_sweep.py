"""``wingbox.sweep``: the trade studies of ``wingbox sweep``, run in this process or spread over
any ``concurrent.futures.Executor`` (``dask.distributed.Client.get_executor()``, a
``ProcessPoolExecutor``, a Ray adapter …).

The full factorial is cut into contiguous chunks of variants; each task sizes one chunk in Rust
(thousands of variants, on the rayon threads of its process, without the GIL) and returns its
rows as the CLI's CSV records. The rows are those of ``wingbox sweep`` to the bit, whatever the
executor, the chunking or the number of threads.
"""

from __future__ import annotations

from concurrent.futures import Executor
from os import PathLike
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _wingbox
from ._errors import UsageError

VaryValue = Union[str, float, Sequence[Any], np.ndarray]

#: Variants per task when the executor is given and ``chunk`` is not: enough that a task's
#: Rust work (milliseconds per variant) dwarfs its scheduling and pickling.
DEFAULT_CHUNK = 2048


def _number_text(x: Any) -> str:
    if isinstance(x, (bool, np.bool_)):
        raise UsageError(f"vary: {x!r} is not a number")
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise UsageError(f"vary: {x!r} is not a number") from None
    return repr(v)


def vary_arguments(vary: Mapping[str, VaryValue]) -> List[str]:
    """The ``--vary`` arguments of a ``vary`` mapping, in its order (the first varies slowest).

    A key is a catalogue parameter with an optional unit, ``"rib_pitch[mm]"``; a value is a
    range ``"start:stop:step"`` (stop included) or a list ``"v1,v2"`` as on the command line, a
    number, or a sequence of numbers (or of material names)."""
    args = []
    for key, value in vary.items():
        if isinstance(value, str):
            spec = value
        elif isinstance(value, (bool, np.bool_)):
            raise UsageError(f"vary {key}: {value!r} is not a number")
        elif isinstance(value, (int, float, np.integer, np.floating)):
            spec = _number_text(value)
        else:
            items: List[Any] = list(np.asarray(value).ravel()) if isinstance(value, np.ndarray) else list(value)
            if not items:
                raise UsageError(f"vary {key}: no values")
            if all(isinstance(v, str) for v in items):
                spec = ",".join(str(v) for v in items)
            else:
                spec = ",".join(_number_text(v) for v in items)
        args.append(f"{key}={spec}")
    return args


def _run_chunk(payload: Tuple[Any, ...], start: int, stop: int, threads: int) -> Tuple[bytes, int, int, Any]:
    """One task: the variants ``start`` … ``stop - 1`` sized in this (worker) process."""
    return _wingbox.sweep_chunk(payload, start, stop, threads)


def _ranges(total: int, chunk: int) -> List[Tuple[int, int]]:
    return [(a, min(a + chunk, total)) for a in range(0, total, chunk)]


class SweepResult:
    """The rows of a sweep, one per variant in factorial order (the last ``vary`` key fastest).

    ``columns`` maps each column key (the CSV header without its unit) to a NumPy array
    (``variant``, the varied numbers, ``upper_cover`` … ``wing_factored`` [kg], ``ms_min``,
    ``ms_min_y`` [m]; NaN in rows with an error) or a list of str (materials,
    ``ms_min_criterion``, ``ms_min_case``, ``ms_min_component``, ``error``); ``to_csv(path)``
    writes the file ``wingbox sweep -o sweep.csv`` writes, byte for byte."""

    def __init__(self, table: _wingbox.SweepTable) -> None:
        self._table = table
        self._columns: Optional[Dict[str, Any]] = None

    @property
    def columns(self) -> Dict[str, Any]:
        """The columns by key (see the class)."""
        if self._columns is None:
            self._columns = self._table.columns()
        return self._columns

    def __getitem__(self, key: str) -> Any:
        return self.columns[key]

    def __len__(self) -> int:
        return self._table.rows

    def __repr__(self) -> str:
        return f"<wingbox.SweepResult: {self._table.rows} variants, {self._table.errors} with an error>"

    @property
    def header(self) -> List[str]:
        """The CSV header: ``variant``, ``key [unit]`` of each varied parameter, the results."""
        return self._table.header

    @property
    def definition(self) -> str:
        """The CSV definition line (input and its fingerprint, values set, ``vary``)."""
        return self._table.definition

    @property
    def errors(self) -> int:
        """Rows with an error (invalid values: the reader's message is in ``error``)."""
        return self._table.errors

    @property
    def lightest(self) -> Optional[Tuple[int, float]]:
        """``(variant, wing_kg)`` of the lightest variant whose margins are all ≥ 0 (to
        −1e−9), the first of equal ones; None when there is none."""
        return self._table.lightest

    def csv(self) -> str:
        """The CSV text of ``wingbox sweep``."""
        return self._table.csv_bytes().decode("utf-8")

    def to_csv(self, path: Union[str, PathLike]) -> None:
        """Write the CSV file of ``wingbox sweep`` to `path` (atomically, never over the
        input)."""
        self._table.to_csv(path)


def sweep(
    aircraft: Union["_wingbox.Aircraft", str, PathLike],
    vary: Mapping[str, VaryValue],
    executor: Optional[Executor] = None,
    *,
    iterate: bool = False,
    tolerance: float = 1e-4,
    max_iterations: int = 30,
    chunk: Optional[int] = None,
    threads: Optional[int] = None,
) -> SweepResult:
    """Size every variant of the full factorial of `vary` (``{"rib_pitch[mm]": "400:800:50",
    "skin_material": ["AL2024-T3", "AL7075-T6"]}``), as ``wingbox sweep`` does.

    `aircraft` is a :class:`wingbox.Aircraft` (values set on it hold in every variant) or the
    path of an input. Without `executor` the variants are sized here on `threads` threads
    (None: every core). With one, the factorial is cut into ``ceil(total / chunk)`` chunks of
    `chunk` consecutive variants (default :data:`DEFAULT_CHUNK`), each one
    ``executor.submit``; a task uses `threads` threads of its worker (None: 1, the executor's
    workers being the parallelism). Workers read the input at the absolute path it was read
    from (a shared file system on a cluster) and refuse it if its bytes changed. `iterate`
    runs the loads ↔ mass iteration for every variant (`tolerance`, `max_iterations`).
    """
    if not isinstance(aircraft, _wingbox.Aircraft):
        aircraft = _wingbox.read(aircraft)
    iteration = (float(tolerance), int(max_iterations)) if iterate else None
    args = vary_arguments(vary)
    plan = _wingbox.SweepPlan(aircraft, args, iteration, executor is not None, threads or 0)
    if executor is None:
        parts = [_wingbox.sweep_chunk(plan.payload, 0, plan.total, threads or 0)]
    else:
        size = int(chunk) if chunk is not None else DEFAULT_CHUNK
        if size < 1:
            raise UsageError(f"chunk {chunk}: at least one variant per task")
        payload = plan.payload
        futures = [executor.submit(_run_chunk, payload, a, b, threads or 1) for a, b in _ranges(plan.total, size)]
        try:
            parts = [f.result() for f in futures]
        except BaseException:
            for f in futures:
                f.cancel()
            raise
    return SweepResult(_wingbox.SweepTable(plan, parts))


__all__ = ["sweep", "SweepResult", "vary_arguments", "DEFAULT_CHUNK"]
