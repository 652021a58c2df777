"""The exceptions wingbox raises. Files it cannot read raise ``OSError`` (``FileNotFoundError``
…) with the path; everything else is a :class:`wingbox.Error`."""

from __future__ import annotations

from typing import List, Optional


class Error(Exception):
    """Base class of the errors of wingbox (every one but ``OSError`` for unreadable files)."""


class InputError(Error, ValueError):
    """A problem in an input, located as ``wingbox size`` locates it.

    ``str(e)`` is the CLI's message (``aircraft/x.xlsx: Stations!C14: expected a number …
    (hint)``); the parts are attributes: ``file``, ``sheet``, ``row`` (1-based), ``col``
    (0-based) and ``column`` (its letters), ``cell`` (``"C14"``), ``line`` (1-based, text
    files), ``message`` (what is wrong), ``hint`` (how to fix it, or None), ``location``
    (``"aircraft/x.xlsx: Stations!C14"``) and ``errors`` (every error when several were found
    together; ``[e]`` otherwise).
    """

    def __init__(
        self,
        message: str,
        *,
        file: Optional[str] = None,
        sheet: Optional[str] = None,
        row: Optional[int] = None,
        col: Optional[int] = None,
        column: Optional[str] = None,
        line: Optional[int] = None,
        hint: Optional[str] = None,
        location: Optional[str] = None,
        text: Optional[str] = None,
        errors: Optional[List["InputError"]] = None,
    ) -> None:
        super().__init__(text if text is not None else message)
        self.message = message
        self.file = file
        self.sheet = sheet
        self.row = row
        self.col = col
        self.column = column
        self.cell = f"{column}{row}" if column is not None and row is not None else None
        self.line = line
        self.hint = hint
        self.location = location
        self.errors: List[InputError] = errors if errors is not None else [self]


class UnitError(Error, ValueError):
    """A unit that wingbox does not know, or of the wrong dimension for the parameter."""


class UsageError(Error, ValueError):
    """An argument wingbox refuses (a method name, a quirk, a ``vary`` range …)."""


class ModelError(Error):
    """The input reads, but the aircraft cannot be analysed as given (envelope, structure …)."""


class OutputError(Error):
    """An output could not be written (or would overwrite the input)."""
