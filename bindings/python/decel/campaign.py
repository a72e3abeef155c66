"""Monte Carlo campaigns from Python: start one with the ``decel mc`` command and read its
folder (cases.csv, summary.json, convergence.csv, manifest.json; histories.h5 when Debian's
python3-h5py is installed) into numpy arrays. See docs/monte_carlo.md for the file formats.

Depends only on ``decel.history`` (and numpy): the report (``decel.report``) reads campaigns
through this module, never the other way round, and importing it loads no plotting library."""
from __future__ import annotations

import csv
import json
import math
import os
import shutil
import subprocess
from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from .history import History, PathLike, split_column

#: Columns of cases.csv that identify a case rather than measure it.
ID_COLUMNS = ("case", "seed", "status", "reason")


def _read_csv_columns(path: PathLike) -> dict[str, npt.NDArray[Any]]:
    """A CSV file as {column: numpy array}: float64 when every non-empty cell is a number
    (empty cells NaN), otherwise an array of str."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        cols: list[list[str]] = [[] for _ in header]
        for row in reader:
            if not row:
                continue
            for i in range(len(header)):
                cols[i].append(row[i] if i < len(row) else "")
    out: dict[str, npt.NDArray[Any]] = {}
    for name, cells in zip(header, cols):
        try:
            out[name] = np.array([float(c) if c != "" else math.nan for c in cells], dtype=float)
        except ValueError:
            out[name] = np.array(cells, dtype=str)
    return out


class Campaign:
    """A campaign folder read into memory.

    ``cases``: dict column → array (one entry per case, in case order); ``summary``,
    ``manifest``: the JSON files as dicts ({} when absent); ``convergence``: dict column →
    array from convergence.csv ({} when absent); ``metrics``: metric column names."""

    def __init__(self, folder: PathLike) -> None:
        self.folder = os.path.abspath(os.fspath(folder))
        cp = os.path.join(self.folder, "cases.csv")
        if not os.path.exists(cp):
            raise FileNotFoundError(f"{folder}: not a campaign folder (no cases.csv)")
        self.cases = _read_csv_columns(cp)
        self.summary = self._json("summary.json")
        self.manifest = self._json("manifest.json")
        conv = os.path.join(self.folder, "convergence.csv")
        self.convergence: dict[str, npt.NDArray[Any]] = (
            _read_csv_columns(conv) if os.path.exists(conv) else {})
        self.metrics = self._metric_names()

    def _json(self, name: str) -> dict[str, Any]:
        p = os.path.join(self.folder, name)
        if not os.path.exists(p):
            return {}
        with open(p) as f:
            data = json.load(f)
        return data if isinstance(data, dict) else {}

    def _metric_names(self) -> list[str]:
        """Metric columns of cases.csv: ``<name>_<unit>`` for each metric of summary.json
        (``<name>`` when dimensionless); without a summary, every numeric column that is not
        an id or a dispersed input."""
        m = self.summary.get("metrics")
        names: list[str] = []
        if isinstance(m, dict):
            for name, st in m.items():
                unit = st.get("unit", "") if isinstance(st, dict) else ""
                for col in (f"{name}_{unit}" if unit else name, name):
                    if col in self.cases:
                        names.append(col)
                        break
        if names:
            return names
        disp = set(self.dispersed_names())
        return [c for c, v in self.cases.items()
                if c not in ID_COLUMNS and c not in disp and v.dtype.kind == "f"]

    def metric_column(self, metric: str) -> str:
        """The cases.csv column of a metric given by its deck name (``peak_qbar`` →
        ``peak_qbar_Pa``) or by its column."""
        if metric in self.cases:
            return metric
        st = (self.summary.get("metrics") or {}).get(metric)
        unit = st.get("unit", "") if isinstance(st, dict) else ""
        col = f"{metric}_{unit}" if unit else metric
        if col in self.cases:
            return col
        raise KeyError(f"no metric '{metric}' in cases.csv")

    def metric_name(self, column: str) -> str:
        """The deck name of a metric column (``peak_qbar_Pa`` → ``peak_qbar``)."""
        for name, st in (self.summary.get("metrics") or {}).items():
            unit = st.get("unit", "") if isinstance(st, dict) else ""
            if column in (name, f"{name}_{unit}"):
                return str(name)
        return column

    def metric_unit(self, column: str) -> str:
        """Unit suffix of a metric column ("Pa", "m_s", "" when dimensionless)."""
        st = (self.summary.get("metrics") or {}).get(self.metric_name(column))
        if isinstance(st, dict) and "unit" in st:
            return str(st["unit"])
        return split_column(column)[2]

    def requirements(self) -> list[dict[str, Any]]:
        """summary.json's requirements, each with ``column`` (its cases.csv column) and
        ``below`` (True for an upper limit) added."""
        out = []
        for r in self.summary.get("requirements") or []:
            r = dict(r)
            try:
                r["column"] = self.metric_column(r.get("metric", ""))
            except KeyError:
                r["column"] = None
            if "below" not in r:
                text = str(r.get("requirement", "")).lower()
                r["below"] = not (">" in text or "≥" in text or "above" in text)
            out.append(r)
        return out

    def convergence_of(self, metric: str) -> tuple[npt.NDArray[Any], npt.NDArray[Any],
                                                   npt.NDArray[Any], npt.NDArray[Any]] | None:
        """(n, mean, ci95_low, ci95_high) of one metric from convergence.csv, or None."""
        c = self.convergence
        if not c or "metric" not in c:
            return None
        name = self.metric_name(metric)
        sel = (c["metric"] == name) | (c["metric"] == metric)
        if not sel.any() or not {"n", "mean", "ci95_low", "ci95_high"} <= set(c):
            return None
        return c["n"][sel], c["mean"][sel], c["ci95_low"][sel], c["ci95_high"][sel]

    def footprint_points(self) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]] | None:
        """(east [m], north [m]) of the footprint from footprint.csv, or None."""
        p = os.path.join(self.folder, "footprint.csv")
        if not os.path.exists(p):
            return None
        f = _read_csv_columns(p)
        if "east_m" not in f or "north_m" not in f:
            return None
        return f["east_m"], f["north_m"]

    def dispersed_names(self) -> list[str]:
        """Dispersed-input columns, as the summary or manifest lists them (may be empty)."""
        for src in (self.summary, self.manifest):
            d = src.get("dispersions") or src.get("dispersed")
            if isinstance(d, dict):
                return [k for k in d if k in self.cases]
            if isinstance(d, list):
                names = [x.get("path", x.get("name")) if isinstance(x, dict) else str(x)
                         for x in d]
                return [n for n in names if n in self.cases]
        return []

    def __len__(self) -> int:
        first = next(iter(self.cases.values()), np.array([]))
        return int(first.size)

    def __getitem__(self, column: str) -> npt.NDArray[Any]:
        return self.cases[column]

    @property
    def name(self) -> str:
        """Campaign name (manifest or summary; else the folder's name)."""
        for src in (self.manifest, self.summary):
            for k in ("name", "deck_name"):
                if isinstance(src.get(k), str):
                    return src[k]
        return os.path.basename(self.folder)

    @property
    def status(self) -> npt.NDArray[Any]:
        """Per-case status strings (all "completed" when the column is absent)."""
        s = self.cases.get("status")
        return s if s is not None else np.array(["completed"] * len(self))

    def values(self, metric: str, ok_only: bool = True) -> npt.NDArray[np.float64]:
        """Finite values of one metric (of the cases that did not fail, by default)."""
        v = np.asarray(self.cases[metric], dtype=float)
        keep = np.isfinite(v)
        if ok_only and "status" in self.cases:
            keep &= self.status != "failed"
        return v[keep]

    def histories(self) -> dict[str, History]:
        """Per-case histories from histories.h5 as {case: decel.History}. Needs h5py (Debian
        python3-h5py), which is optional: raises ImportError saying so when it is missing."""
        path = os.path.join(self.folder, "histories.h5")
        if not os.path.exists(path):
            raise FileNotFoundError(f"{path}: the campaign kept no histories")
        try:
            import h5py
        except ImportError:
            raise ImportError("reading histories.h5 needs h5py: apt-get install python3-h5py "
                              "(not installed; cases.csv and summary.json are readable)") from None
        out: dict[str, History] = {}
        with h5py.File(path, "r") as f:
            root = f["cases"] if "cases" in f else f
            for key in root:
                g = root[key]
                if hasattr(g, "keys") and "data" in g and "columns" in g:
                    cols = [c.decode() if isinstance(c, bytes) else str(c) for c in g["columns"]]
                    out[key] = History(cols, np.asarray(g["data"]), source=f"{path}:{key}")
                elif hasattr(g, "keys"):
                    cols = list(g.keys())
                    if "time_s" in cols:
                        cols.remove("time_s")
                        cols.insert(0, "time_s")
                    data = np.column_stack([np.asarray(g[c], float) for c in cols])
                    out[key] = History(cols, data, source=f"{path}:{key}")
        return out


def load(folder: PathLike) -> Campaign:
    """Reads a campaign folder written by ``decel mc``."""
    return Campaign(folder)


def decel_binary() -> str:
    """The ``decel`` command: $DECEL_BINARY, else the one this package was built or installed
    with (the build's, or the installed one beside the install's package), else ``decel`` on
    PATH."""
    env = os.environ.get("DECEL_BINARY")
    if env:
        return env
    try:
        from ._build_info import DECEL_BINARY

        if os.path.exists(DECEL_BINARY):
            return str(DECEL_BINARY)
    except ImportError:  # the source tree: no build information
        pass
    found = shutil.which("decel")
    if not found:
        raise FileNotFoundError("cannot find the decel command (set DECEL_BINARY)")
    return found


def run(deck: PathLike, runs: int, seed: int, out: PathLike, threads: int | None = None,
        extra_args: Sequence[str] = (), check: bool = True) -> Campaign:
    """Runs ``decel mc DECK --runs N --seed S -o OUT`` and returns the Campaign read from OUT.
    ``deck`` is a deck file path; raises subprocess.CalledProcessError (with the command's
    output) if the campaign could not run."""
    cmd = [decel_binary(), "mc", os.fspath(deck), "--runs", str(int(runs)), "--seed",
           str(int(seed)), "-o", os.fspath(out)]
    if threads:
        cmd += ["--threads", str(int(threads))]
    cmd += list(extra_args)
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise subprocess.CalledProcessError(proc.returncode, cmd, proc.stdout, proc.stderr)
    return load(out)
