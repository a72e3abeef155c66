"""Time histories by column name, with units parsed from the column suffix.

Column names follow the output contract (docs/outputs.md): ``time_s``, then
``<body>.<quantity>_<unit>`` where the unit suffix is one of ``m``, ``m_s``, ``m_s2``, ``deg``,
``deg_s``, ``Pa``, ``K``, ``kg_m3``, ``N``, ``kg``, ``s`` or nothing (dimensionless: ``mach``,
connector ``slack`` flags).
"""
from __future__ import annotations

import csv
import difflib
import os
from collections.abc import Sequence
from typing import NamedTuple, Union

import numpy as np
import numpy.typing as npt

#: A file path.
PathLike = Union[str, "os.PathLike[str]"]

#: Unit suffixes (as in column names) and how they are printed on axes.
UNIT_SUFFIXES = {
    "m_s2": "m/s²",
    "m_s": "m/s",
    "kg_m3": "kg/m³",
    "deg_s": "deg/s",
    "rad_s": "rad/s",
    "kg_m2": "kg·m²",
    "N_m": "N·m",
    "deg": "deg",
    "rad": "rad",
    "Pa": "Pa",
    "K": "K",
    "N": "N",
    "kg": "kg",
    "m": "m",
    "s": "s",
    "W_m2": "W/m²",
    "W_cm2": "W/cm²",
    "g": "g",
}
# Longest first, so "speed_m_s" is m/s, not s, and "gravity_m_s2" is m/s², not s2.
_SUFFIX_ORDER = sorted(UNIT_SUFFIXES, key=len, reverse=True)

class Event(NamedTuple):
    """An event that fired: name, located time [s], trigger description."""

    name: str
    time: float
    trigger: str


def split_column(column: str) -> tuple[str, str, str]:
    """``"probe.v_north_m_s"`` → ``("probe", "v_north", "m_s")``; body is "" for ``time_s``,
    the unit suffix is "" for a dimensionless quantity (``mach``, ``slack``)."""
    body, _, quantity = column.rpartition(".")
    for suffix in _SUFFIX_ORDER:
        if quantity.endswith("_" + suffix) and len(quantity) > len(suffix) + 1:
            return body, quantity[: -len(suffix) - 1], suffix
    return body, quantity, ""


def unit_of(column: str) -> str:
    """The printable unit of a column ("m/s", "deg", ...; "" when dimensionless)."""
    return UNIT_SUFFIXES.get(split_column(column)[2], "")


def axis_label(column: str, with_body: bool = False) -> str:
    """An axis label with its unit: ``"altitude [m]"``, ``"mach [-]"``."""
    body, quantity, _ = split_column(column)
    name = quantity.replace("_", " ")
    if with_body and body:
        name = f"{body} {name}"
    return f"{name} [{unit_of(column) or '-'}]"


class History:
    """Columns of a time history as read-only numpy arrays: ``h["probe.altitude_m"]``."""

    def __init__(self, columns: Sequence[str], data: npt.ArrayLike, source: str = "") -> None:
        data = np.asarray(data, dtype=float)
        if data.ndim != 2 or data.shape[1] != len(columns):
            raise ValueError(f"history data of shape {data.shape} for {len(columns)} columns")
        self._columns = list(columns)
        self._data = data
        self._index = {c: i for i, c in enumerate(self._columns)}
        self.source = source

    @property
    def columns(self) -> list[str]:
        """Column names, ``time_s`` first."""
        return list(self._columns)

    @property
    def data(self) -> npt.NDArray[np.float64]:
        """The whole history, shape (rows, columns)."""
        return self._data

    def __len__(self) -> int:
        return self._data.shape[0]

    def __contains__(self, column: object) -> bool:
        return column in self._index

    def __getitem__(self, column: str) -> npt.NDArray[np.float64]:
        try:
            return self._data[:, self._index[column]]
        except KeyError:
            close = difflib.get_close_matches(column, self._columns, n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise KeyError(f"no history column '{column}'{hint}") from None

    @property
    def time(self) -> npt.NDArray[np.float64]:
        """Time [s] (the ``time_s`` column)."""
        return self["time_s"]

    def units(self, column: str) -> str:
        """Printable unit of a column, from its suffix ("m", "m/s", "" if dimensionless)."""
        if column not in self._index:
            self[column]  # raises KeyError with suggestions
        return unit_of(column)

    @property
    def bodies(self) -> list[str]:
        """Names of the bodies (and connectors) with columns, in column order."""
        seen: list[str] = []
        for c in self._columns:
            body = c.rpartition(".")[0]
            if body and body not in seen:
                seen.append(body)
        return seen

    def column(self, body: str, quantity: str) -> str:
        """The column of ``body`` whose quantity (with or without unit suffix) is ``quantity``:
        ``h.column("probe", "altitude")`` → ``"probe.altitude_m"``."""
        for c in self._columns:
            b, q, s = split_column(c)
            if b == body and (q == quantity or (s and f"{q}_{s}" == quantity)):
                return c
        raise KeyError(f"no column for body '{body}' and quantity '{quantity}'")

    def quantities(self, body: str) -> list[str]:
        """Full column names of one body."""
        return [c for c in self._columns if c.rpartition(".")[0] == body]


def read_history_csv(path: PathLike) -> History:
    """Reads a ``history.csv`` (empty cells are NaN) into a History."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [[float(x) if x else np.nan for x in row] for row in reader if row]
    data = np.array(rows, dtype=float).reshape(len(rows), len(header))
    return History(header, data, source=os.path.abspath(path))


def read_events_csv(path: PathLike) -> list[tuple[Event, list[str]]]:
    """Reads ``events.csv`` into a list of (Event, actions) pairs."""
    out = []
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        for row in reader:
            actions = [a for a in (row.get("actions") or "").split("; ") if a]
            out.append((Event(row["name"], float(row["time_s"]), row.get("trigger", "")), actions))
    return out
