"""``python3 -m decel.report DIR [--output OUT]``: a review-ready HTML report of a run folder
(history.csv, events.csv, summary.json) or a campaign folder (cases.csv, summary.json, ...),
written to DIR/report/index.html. Self-contained: inline CSS, figures embedded as base64 PNG,
no script, so it opens offline in any browser. docs/report.md describes every part.

Exit status: 0 written, 2 DIR is neither a run nor a campaign folder, or the deck's `report:`
section is wrong (nothing written).
"""
from __future__ import annotations

import argparse
import base64
import datetime as _dt
import difflib
import hashlib
import html
import io
import json
import math
import os
import re
import sys
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import plots
from .history import UNIT_SUFFIXES, axis_label, split_column, unit_of

CSS = """
body{font-family:-apple-system,'Segoe UI',Helvetica,Arial,sans-serif;margin:0;color:#1d2733;
background:#f4f6f8}
header{background:#1d3557;color:#fff;padding:18px 32px}
header h1{margin:0 0 6px 0;font-size:22px}
header .meta{font-size:13px;opacity:.9}
main{padding:16px 32px 40px 32px;max-width:1200px}
section{background:#fff;border:1px solid #d8dee4;border-radius:6px;padding:12px 20px;
margin:16px 0}
h2{font-size:17px;margin:4px 0 10px 0;color:#1d3557}
table{border-collapse:collapse;font-size:13px;margin:6px 0}
th,td{border:1px solid #d8dee4;padding:4px 10px;text-align:left;vertical-align:top}
th{background:#eef2f6}
td.num{text-align:right;font-variant-numeric:tabular-nums}
.badge{display:inline-block;padding:2px 10px;border-radius:10px;font-weight:600;font-size:13px}
.ok{background:#d4edda;color:#155724}.bad{background:#f8d7da;color:#721c24}
.warn{background:#fff3cd;color:#856404}
figure{display:inline-block;vertical-align:top;margin:8px 8px 16px 0;max-width:100%}
figure img{max-width:100%;border:1px solid #e3e7eb}
figcaption{font-size:12px;color:#555}
pre{font-size:11px;background:#f7f9fb;padding:8px;overflow:auto;max-height:420px}
footer{font-size:11px;color:#666;padding:0 32px 24px 32px}
h3{font-size:14px;margin:12px 0 4px 0;color:#1d3557}
p.note{font-size:12px;color:#555;margin:4px 0 8px 0}
tr.implicit td{color:#8a96a3}
span.tag{font-size:10px;color:#8a96a3;border:1px solid #c9d1d9;border-radius:3px;padding:0 3px}
span.na{color:#8a6d3b}span.dim{color:#aaa}
code{font-size:12px}
"""


def _esc(x):
    return html.escape(str(x))


def _fmt(v, digits=6):
    """A number to ``digits`` significant digits, without an exponent from 1e-4 to 1e9
    (113850, not 1.1385e+05); '–' for None or NaN."""
    if v is None:
        return "–"
    if isinstance(v, (int, np.integer)) and not isinstance(v, bool):
        return str(v)
    try:
        f = float(v)
    except (TypeError, ValueError):
        return _esc(v)
    if math.isnan(f):
        return "–"
    if f == 0.0 or not math.isfinite(f) or not 1e-4 <= abs(f) < 1e9:
        return f"{f:.{digits}g}"
    decimals = max(0, digits - 1 - int(math.floor(math.log10(abs(f)))))
    text = f"{round(f, decimals):.{decimals}f}"
    return text.rstrip("0").rstrip(".") if "." in text else text


def _png(fig):
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def _figure(fig, caption, attrs=None):
    extra = "".join(f' {k}="{_esc(v)}"' for k, v in (attrs or {}).items())
    return (f'<figure{extra}><img alt="{_esc(caption)}" src="data:image/png;base64,{_png(fig)}">'
            f"<figcaption>{_esc(caption)}</figcaption></figure>")


def _table(headers, rows, num_cols=()):
    out = ["<table><tr>" + "".join(f"<th>{_esc(h)}</th>" for h in headers) + "</tr>"]
    for r in rows:
        cells = []
        for i, c in enumerate(r):
            cls = ' class="num"' if i in num_cols else ""
            cells.append(f"<td{cls}>{c}</td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def _badge(status, text=None):
    cls = {"completed": "ok", "terminated": "ok", "pass": "ok", "passed": "ok",
           "failed": "bad", "fail": "bad"}.get(str(status).lower(), "warn")
    return f'<span class="badge {cls}">{_esc(status if text is None else text)}</span>'


def _page(title, meta, sections, footer):
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{_esc(title)}</title><style>{CSS}</style></head>
<body><header><h1>{_esc(title)}</h1><div class="meta">{meta}</div></header>
<main>
{''.join(sections)}
</main><footer>{footer}</footer></body></html>
"""


def _requirements_section(reqs):
    """The requirement pass table from a list of requirement dicts (any keys)."""
    if not reqs:
        return ("<section><h2>Requirements</h2><p>No requirements are defined for this "
                "deck.</p></section>")
    if isinstance(reqs, dict):
        reqs = [dict(name=k, **v) if isinstance(v, dict) else {"name": k, "value": v}
                for k, v in reqs.items()]
    keys = []
    for r in reqs:
        for k in r:
            if k not in keys:
                keys.append(k)
    rows = []
    for r in reqs:
        row = []
        for k in keys:
            v = r.get(k)
            if k in ("pass", "passed", "met", "status") and v is not None:
                row.append(_badge("pass" if v is True else "fail" if v is False else v))
            elif isinstance(v, (int, float)) and not isinstance(v, bool):
                row.append(_fmt(v))
            else:
                row.append(_esc(v if not isinstance(v, (dict, list)) else json.dumps(v)))
        rows.append(row)
    return "<section><h2>Requirements</h2>" + _table(keys, rows) + "</section>"


def _meta_line(items):
    return " &nbsp;·&nbsp; ".join(f"{_esc(k)}: {v}" for k, v in items)


# ---------------------------------------------------------------------------------------- runs
# A run folder's report, in the order of a design review: header, sequence of events, loads,
# landing and loads summaries, reference comparisons, deployment windows, per-body panels,
# warnings, resolved inputs. docs/report.md says where every number comes from.

#: Metrics of a parachute shown in the loads table, in this order (summary.json `metrics`,
#: keys <parachute>.<name>); any other metric of the parachute follows them. Entries are
#: (label, value key, time key or None).
LOAD_ROWS = [
    ("deploy", "deploy_time_s", None),
    ("line stretch", "line_stretch_time_s", None),
    ("line-stretch speed", "line_stretch_speed_m_s", None),
    ("snatch force", "snatch_force_N", "snatch_time_s"),
    ("snatch energy", "snatch_energy_J", None),
    ("peak opening force", "peak_opening_force_N", "peak_opening_time_s"),
    ("peak force (whole run)", "peak_force_N", "peak_force_time_s"),
    ("full open", "full_open_time_s", None),
    ("steady descent rate", "steady_descent_rate_m_s", "steady_descent_time_s"),
    ("altitude lost to steady descent", "altitude_lost_to_steady_descent_m", None),
    ("bag strip", "bag_strip_time_s", None),
]
METRIC_UNITS = {"N": "N", "s": "s", "m_s": "m/s", "m": "m", "J": "J", "kg": "kg", "Pa": "Pa",
                "m_s2": "m/s²", "deg": "deg", "m2": "m²"}
#: Keys under `report:` in a deck (docs/report.md).
REPORT_KEYS = ("reference",)
REFERENCE_KEYS = ("label", "file", "x", "y", "history", "history_x", "above", "below")
#: Units a reference file's header or a row filter may use: unit -> (dimension, SI factor).
UNITS = {
    "m": ("length", 1.0), "km": ("length", 1e3), "ft": ("length", 0.3048),
    "s": ("time", 1.0), "min": ("time", 60.0), "h": ("time", 3600.0),
    "m/s": ("speed", 1.0), "km/s": ("speed", 1e3), "km/h": ("speed", 1 / 3.6),
    "Pa": ("pressure", 1.0), "hPa": ("pressure", 100.0), "kPa": ("pressure", 1e3),
    "mbar": ("pressure", 100.0), "bar": ("pressure", 1e5),
    "K": ("temperature", 1.0), "kg/m^3": ("density", 1.0), "kg/m3": ("density", 1.0),
    "deg": ("angle", 1.0), "N": ("force", 1.0), "kN": ("force", 1e3),
    "m/s^2": ("acceleration", 1.0), "m/s2": ("acceleration", 1.0), "kg": ("mass", 1.0),
    "-": ("none", 1.0), "": ("none", 1.0),
}
#: The dimension of a history column's unit suffix (docs/outputs.md).
SUFFIX_DIMENSION = {"m": "length", "s": "time", "m_s": "speed", "Pa": "pressure",
                    "K": "temperature", "kg_m3": "density", "deg": "angle", "N": "force",
                    "m_s2": "acceleration", "kg": "mass", "": "none"}
#: History quantity -> the body-panel row a reference of it is drawn on, and the scale from SI
#: to the row's unit.
PANEL_ROW = {"altitude_m": ("altitude", 1e-3), "speed_m_s": ("speed", 1.0),
             "airspeed_m_s": ("speed", 1.0), "mach": ("mach_qbar", 1.0),
             "alpha_total_deg": ("attitude", 1.0), "nadir_deg": ("attitude", 1.0)}


class ReportInputError(Exception):
    """The deck's `report:` section is wrong (located FILE:LINE:COL when the deck file can be
    read): `decel report` prints it and exits 2 without writing the report."""


def _num(v) -> Optional[float]:
    try:
        f = float(v)
    except (TypeError, ValueError):
        return None
    return f if math.isfinite(f) else None


def _fmt_1(v: float) -> str:
    """One decimal; a value that rounds to zero is 0.0, not -0.0 (a ground impact located a
    nanometre below the surface)."""
    text = f"{v:.1f}"
    return "0.0" if text == "-0.0" else text


def _fmt_t(v) -> str:
    f = _num(v)
    return "–" if f is None else f"{f:.4f}".rstrip("0").rstrip(".") if abs(f) < 1e5 else _fmt(f)


# --- deck, hashes -------------------------------------------------------------------------
def _deck_file(deck: str, folder: str) -> Optional[str]:
    """The deck file a run folder was written from: summary.json `deck` is the path as given on
    the command line, so a relative one is tried against the current folder and then against
    every folder above the run folder."""
    if not deck:
        return None
    if os.path.isabs(deck):
        return deck if os.path.isfile(deck) else None
    if os.path.isfile(deck):
        return os.path.abspath(deck)
    d = os.path.abspath(folder)
    while True:
        cand = os.path.join(d, deck)
        if os.path.isfile(cand):
            return cand
        parent = os.path.dirname(d)
        if parent == d:
            return None
        d = parent


def _sha256_file(path: str) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def _seeds(tree, path="") -> List[Tuple[str, object]]:
    """Every `seed` key in the resolved deck (gust seeds, ...), with its deck path."""
    out: List[Tuple[str, object]] = []
    if isinstance(tree, dict):
        for k, v in tree.items():
            p = f"{path}.{k}" if path else k
            if k == "seed" and not isinstance(v, (dict, list)):
                out.append((p, v))
            else:
                out += _seeds(v, p)
    elif isinstance(tree, list):
        for i, v in enumerate(tree):
            out += _seeds(v, f"{path}[{i}]")
    return out


def _yaml_sources(deck_file: str) -> List[Tuple[str, object]]:
    """(file, composed YAML root) of the deck file and the files it includes at its root, the
    deck file first (its keys override the included ones). Empty without PyYAML."""
    try:
        import yaml
    except ImportError:
        return []
    out: List[Tuple[str, object]] = []
    seen = set()

    def visit(path):
        path = os.path.normpath(path)
        if path in seen or not os.path.isfile(path):
            return
        seen.add(path)
        try:
            with open(path, encoding="utf-8") as f:
                node = yaml.compose(f)
        except yaml.YAMLError:
            return
        out.append((path, node))
        if isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                if k.value == "include":
                    incs = [x.value for x in v.value] if isinstance(v, yaml.SequenceNode) \
                        else [v.value]
                    for inc in reversed(incs):
                        visit(inc if os.path.isabs(inc) else
                              os.path.join(os.path.dirname(path), inc))

    visit(deck_file)
    return out


def _yaml_find(node, keys, key_node=False):
    """The YAML node at the key path (str keys, int indices) below a composed node (the last
    key's own node with ``key_node``), or None."""
    import yaml

    for k in keys:
        if isinstance(k, int):
            if not isinstance(node, yaml.SequenceNode) or k >= len(node.value):
                return None
            node = node.value[k]
        else:
            if not isinstance(node, yaml.MappingNode):
                return None
            hit = [(kn, vn) for kn, vn in node.value if kn.value == k]
            if not hit:
                return None
            node = hit[-1][0] if key_node and k is keys[-1] else hit[-1][1]
    return node


class _ReportSection:
    """The deck's `report:` section (from summary.json resolved_inputs.deck, the tree after
    includes) and where it was written, for relative paths and located errors."""

    def __init__(self, summary: dict, deck_file: Optional[str]):
        tree = (summary.get("resolved_inputs") or {}).get("deck") or {}
        self.data = tree.get("report") if isinstance(tree, dict) else None
        self.deck_file = deck_file
        self.sources = _yaml_sources(deck_file) if deck_file and self.data is not None else []
        self.holder = None
        for path, node in self.sources:  # the deck file first: its keys win
            if _yaml_find(node, ["report"]) is not None:
                self.holder = (path, node)
                break
        base = os.path.dirname(self.holder[0] if self.holder else deck_file or ".")
        self.base_dir = base or "."

    def where(self, keys, key_node=False) -> str:
        if self.holder:
            n = _yaml_find(self.holder[1], ["report"] + list(keys), key_node)
            if n is None and keys:
                n = _yaml_find(self.holder[1], ["report"] + list(keys[:-1]))
            if n is not None:
                m = n.start_mark
                return f"{self.holder[0]}:{m.line + 1}:{m.column + 1}"
        return self.deck_file or "deck"

    def error(self, keys, message: str, key_node=False):
        """Raises the error located at the value of the key path (at the key itself with
        ``key_node``, for an unknown key)."""
        path = ".".join(["report"] + [f"[{k}]" if isinstance(k, int) else k for k in keys])
        path = path.replace(".[", "[")
        raise ReportInputError(f"{self.where(keys, key_node)}: error: {path}: {message}")


def _split_header(cell: str) -> Tuple[str, str]:
    """'altitude [m]' -> ('altitude', 'm'); 'altitude_m' -> ('altitude_m', '')."""
    cell = cell.strip()
    if cell.endswith("]") and "[" in cell:
        name, _, unit = cell[:-1].rpartition("[")
        return name.strip(), unit.strip()
    return cell, ""


def _read_table(path: str) -> Tuple[List[Tuple[str, str]], np.ndarray]:
    """A Decel CSV table: '#' comment lines, a header row of 'name [unit]' cells, numbers."""
    header: Optional[List[Tuple[str, str]]] = None
    rows: List[List[float]] = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            cells = [c.strip() for c in s.split(",")]
            if header is None:
                header = [_split_header(c) for c in cells]
                continue
            rows.append([float(c) if c else float("nan") for c in cells])
    if header is None:
        raise ValueError("no header row")
    data = np.array(rows, dtype=float).reshape(len(rows), len(header))
    return header, data


def _quantity(text, what: str) -> Tuple[float, str]:
    """'0 s' -> (0.0, 'time'); a bare number is dimensionless."""
    parts = str(text).split(None, 1)
    try:
        v = float(parts[0])
    except (ValueError, IndexError):
        raise ValueError(f"expected a number with a unit for {what}, found '{text}'") from None
    unit = parts[1].strip() if len(parts) > 1 else ""
    if unit not in UNITS:
        raise ValueError(f"unknown unit '{unit}' in '{text}'; known: "
                         + ", ".join(u for u in UNITS if u))
    dim, k = UNITS[unit]
    return v * k, dim


def load_references(summary: dict, deck_file: Optional[str], hist) -> List[dict]:
    """The reference data sets the deck names under `report: {reference: [...]}`, each read,
    filtered and converted to SI: dicts with label, file, x/y (file columns), history and
    history_x (run columns), x_ref, y_ref (SI arrays), x_unit/y_unit. Raises ReportInputError
    for a wrong section (unknown key, missing file or column, unit mismatch)."""
    sec = _ReportSection(summary, deck_file)
    if sec.data is None:
        return []
    if not isinstance(sec.data, dict):
        sec.error([], "expected a map of keys")
    for k in sec.data:
        if k not in REPORT_KEYS:
            sec.error([k], f"unknown key '{k}'; expected one of: {', '.join(REPORT_KEYS)}",
                      key_node=True)
    refs = sec.data.get("reference") or []
    if isinstance(refs, dict):
        refs = [refs]
    if not isinstance(refs, list):
        sec.error(["reference"], "expected a list of reference data sets")
    out = []
    for i, r in enumerate(refs):
        if not isinstance(r, dict):
            sec.error(["reference", i], "expected a map of keys")
        for k in r:
            if k not in REFERENCE_KEYS:
                close = difflib.get_close_matches(k, REFERENCE_KEYS, n=1)
                sec.error(["reference", i, k], f"unknown key '{k}'"
                          + (f" (did you mean '{close[0]}'?)" if close else "")
                          + f"; expected one of: {', '.join(REFERENCE_KEYS)}", key_node=True)
        for k in ("file", "x", "y", "history"):
            if k not in r:
                sec.error(["reference", i], f"missing key '{k}'")
        fpath = str(r["file"])
        full = fpath if os.path.isabs(fpath) else os.path.normpath(
            os.path.join(sec.base_dir, fpath))
        if not os.path.isfile(full):
            sec.error(["reference", i, "file"], f"file not found: '{full}'")
        try:
            header, data = _read_table(full)
        except (ValueError, OSError) as e:
            sec.error(["reference", i, "file"], f"{full}: {e}")
        names = [h[0] for h in header]

        def column(key):
            name = str(r[key])
            cand = [j for j, (n, u) in enumerate(header) if n == name or f"{n} [{u}]" == name]
            if not cand:
                close = difflib.get_close_matches(name, names, n=1)
                sec.error(["reference", i, key], f"no column '{name}' in {full}"
                          + (f" (did you mean '{close[0]}'?)" if close else "")
                          + f"; columns: {', '.join(names)}")
            j = cand[0]
            unit = header[j][1]
            if unit not in UNITS:
                sec.error(["reference", i, key], f"column '{name}' of {full} has unit "
                          f"'{unit}', which the report does not know")
            return j, UNITS[unit]

        hx = str(r.get("history_x", "time_s"))
        hy = str(r["history"])
        for key, c in (("history", hy), ("history_x", hx)):
            if c not in hist:
                close = difflib.get_close_matches(c, hist.columns, n=1)
                sec.error(["reference", i, key], f"no history column '{c}'"
                          + (f" (did you mean '{close[0]}'?)" if close else ""))
        jx, (dx, kx) = column("x")
        jy, (dy, ky) = column("y")
        for key, dim, c in (("x", dx, hx), ("y", dy, hy)):
            want = SUFFIX_DIMENSION.get(split_column(c)[2])
            if want is not None and dim != want:
                sec.error(["reference", i, key], f"column '{r[key]}' is a {dim}, history "
                          f"column '{c}' a {want}")
        keep = np.ones(data.shape[0], bool)
        for bound in ("above", "below"):
            lim = r.get(bound)
            if lim is None:
                continue
            if not isinstance(lim, dict):
                sec.error(["reference", i, bound], "expected a map column: value with unit")
            for cname, text in lim.items():
                hit = [j for j, (n, u) in enumerate(header) if n == cname]
                if not hit:
                    sec.error(["reference", i, bound, cname], f"no column '{cname}' in {full}")
                j = hit[0]
                cdim, ck = UNITS.get(header[j][1], (None, 1.0))
                try:
                    v, vdim = _quantity(text, f"{bound}.{cname}")
                except ValueError as e:
                    sec.error(["reference", i, bound, cname], str(e))
                if vdim != cdim:
                    sec.error(["reference", i, bound, cname], f"'{text}' is a {vdim}; column "
                              f"'{cname}' is a {cdim}")
                col = data[:, j] * ck
                keep &= (col > v) if bound == "above" else (col < v)
        x, y = data[keep, jx] * kx, data[keep, jy] * ky
        ok = np.isfinite(x) & np.isfinite(y)
        x, y = x[ok], y[ok]
        order = np.argsort(x, kind="stable")
        out.append({"label": str(r.get("label", os.path.basename(full))), "file": full,
                    "file_as_written": fpath,
                    "x": str(r["x"]), "y": str(r["y"]), "history": hy, "history_x": hx,
                    "x_ref": x[order], "y_ref": y[order]})
    return out


# --- summary.json metrics -------------------------------------------------------------------
def _null_reasons(summary: dict) -> Dict[str, str]:
    """Why each null metric is null: summary.json's `metric_null_reasons` (docs/outputs.md
    "Parachute metrics")."""
    src = summary.get("metric_null_reasons")
    if not isinstance(src, dict):
        return {}
    return {k: str(v) for k, v in src.items() if v is not None}


def _metric_value(metrics: dict, key: str):
    v = metrics.get(key)
    if isinstance(v, dict):
        v = v.get("value")
    return v


def _metric_cell(metrics: dict, reasons: Dict[str, str], key: str, unit: str,
                 time_key: Optional[str] = None) -> str:
    """'6304 N at t = 5.025 s', or 'n/a — reason' for a null metric ('n/a' without reason)."""
    if key not in metrics:
        return '<span class="dim">–</span>'
    v = _num(_metric_value(metrics, key))
    if v is None:
        why = reasons.get(key)
        return ('<span class="na">n/a' + (f" — {_esc(why)}" if why else "") + "</span>")
    text = f"{_fmt(v, 5)} {unit}".strip()
    if time_key and _num(_metric_value(metrics, time_key)) is not None:
        text += f" at t = {_fmt_t(_metric_value(metrics, time_key))} s"
    return _esc(text)


def _metric_unit(key: str) -> str:
    """The printable unit of a metric from its suffix (`snatch_energy_J` -> J, `mach` -> '')."""
    for suffix in sorted(set(METRIC_UNITS) | set(UNIT_SUFFIXES), key=len, reverse=True):
        if key.endswith("_" + suffix):
            return METRIC_UNITS.get(suffix) or UNIT_SUFFIXES.get(suffix) or suffix
    return ""


# --- the run's structure --------------------------------------------------------------------
def _run_bodies(r, summary: dict) -> List[str]:
    si = (summary.get("resolved_inputs") or {}).get("si") or {}
    listed = [b.get("name") for b in si.get("bodies") or [] if isinstance(b, dict)]
    names = [n for n in listed if n and f"{n}.altitude_m" in r]
    return names or [b for b in r.bodies if f"{b}.altitude_m" in r]


def _parachutes(summary: dict, event_actions: Sequence[Sequence[str]] = ()
                ) -> List[Tuple[str, Optional[str]]]:
    """(name, vehicle) of each parachute: the resolved deck's `parachutes`, then any metric
    prefix or `deploy X` action they do not name."""
    tree = (summary.get("resolved_inputs") or {}).get("deck") or {}
    out: List[Tuple[str, Optional[str]]] = []
    for p in tree.get("parachutes") or [] if isinstance(tree, dict) else []:
        if isinstance(p, dict) and p.get("name"):
            out.append((str(p["name"]), p.get("vehicle")))
    names = [k.split(".", 1)[0] for k in (summary.get("metrics") or {}) if "." in k]
    names += [a.strip()[len("deploy "):] for acts in event_actions for a in acts
              if a.strip().startswith("deploy ")]
    for n in names:
        if n not in [o[0] for o in out]:
            out.append((n, None))
    return out


def _primary_body(r, bodies: List[str], chutes) -> Optional[str]:
    """The vehicle: the parachutes' vehicle if the deck names one, else the first body whose
    altitude spans the whole run."""
    for _, v in chutes:
        if v and v in bodies:
            return v
    n = len(r)
    for b in bodies:
        if np.isfinite(r[f"{b}.altitude_m"]).sum() >= 0.9 * n:
            return b
    return bodies[0] if bodies else None


def _deck_event_names(summary: dict) -> Optional[set]:
    tree = (summary.get("resolved_inputs") or {}).get("deck") or {}
    evs = tree.get("events") if isinstance(tree, dict) else None
    if not isinstance(evs, list):
        return None
    return {str(e.get("name")) for e in evs if isinstance(e, dict)}


def _at(r, column: str, t: float) -> Optional[float]:
    """A history column at time t: the row at t (every event has one), else interpolated."""
    if column not in r:
        return None
    y, ts = r[column], r.time
    ok = np.isfinite(y)
    if not ok.any() or t < ts[ok][0] - 1e-9 or t > ts[ok][-1] + 1e-9:
        return None
    k = np.flatnonzero(np.abs(ts - t) <= 1e-9 * max(1.0, abs(t)))
    for i in k:
        if ok[i]:
            return float(y[i])
    return float(np.interp(t, ts[ok], y[ok]))


def deployment_windows(events: Sequence, metrics: dict, chutes: Sequence[str], t_start: float,
                       t_end: float) -> Dict[str, Tuple[float, float]]:
    """Per parachute, the zoomed window of its deployment: from the deploy time ``t_d`` (the
    `deploy_time_s` metric, else the event whose actions deploy it) to the full-open time
    ``t_o`` (`full_open_time_s`; if null, the event that releases it, else the peak opening or
    line stretch time), padded by 10 % of ``t_o − t_d`` before and by as much again after
    (``t_o + (t_o − t_d)``, at least 0.5 s), clipped to the run. docs/report.md."""
    out: Dict[str, Tuple[float, float]] = {}
    for c in chutes:
        td = _num(_metric_value(metrics, f"{c}.deploy_time_s"))
        release = None
        for e, acts in events:
            for a in acts:
                if td is None and a.strip() == f"deploy {c}":
                    td = float(e.time)
                if release is None and a.strip() == f"release {c}":
                    release = float(e.time)
        if td is None:
            continue
        to = _num(_metric_value(metrics, f"{c}.full_open_time_s"))
        if to is None:
            for cand in (release, _num(_metric_value(metrics, f"{c}.peak_opening_time_s")),
                         _num(_metric_value(metrics, f"{c}.line_stretch_time_s"))):
                if cand is not None and cand >= td:
                    to = cand
                    break
        if to is None or to < td:
            to = td
        span = to - td
        t0 = max(t_start, td - 0.1 * span)
        t1 = min(t_end, to + max(span, 0.5))
        out[c] = (t0, t1)
    return out


def _local_ne(lat0, lon0, lat, lon, a, f) -> Tuple[float, float]:
    """North and east [m] of (lat, lon) from (lat0, lon0) in the local tangent plane of the
    start point: north = M(φ0) Δφ, east = N(φ0) cos φ0 Δλ, M and N the meridian and prime
    vertical radii of curvature of the planet's ellipsoid (a sphere for f = 0)."""
    e2 = f * (2.0 - f)
    p0 = math.radians(lat0)
    w = math.sqrt(1.0 - e2 * math.sin(p0) ** 2)
    m_rad, n_rad = a * (1.0 - e2) / w ** 3, a / w
    dlon = (lon - lon0 + 180.0) % 360.0 - 180.0
    return m_rad * math.radians(lat - lat0), n_rad * math.cos(p0) * math.radians(dlon)


# --- sections ------------------------------------------------------------------------------
def _header_meta(r, s: dict, folder: str, deck_file: Optional[str]) -> Tuple[str, str]:
    deck = s.get("deck", "")
    version = s.get("decel_version", plots._version())
    sp = os.path.join(folder, "summary.json")
    run_date = _dt.datetime.fromtimestamp(os.path.getmtime(sp)) if os.path.exists(sp) else None
    tree = (s.get("resolved_inputs") or {}).get("deck")
    rhash = hashlib.sha256(json.dumps(tree, sort_keys=True, separators=(",", ":"))
                           .encode()).hexdigest() if tree else None
    seeds = _seeds(tree) if tree else []
    items = [("deck", _esc(deck or "–")),
             ("run", run_date.strftime("%Y-%m-%d %H:%M") if run_date else "–"),
             ("report", _dt.datetime.now().strftime("%Y-%m-%d %H:%M")),
             ("Decel", _esc(version))]
    line2 = [("deck file SHA-256", f'<code>{_sha256_file(deck_file)[:16]}</code>'
              if deck_file else "– (deck file not found)"),
             ("resolved deck SHA-256", f"<code>{rhash[:16]}</code>" if rhash else "–"),
             ("seed", _esc(", ".join(f"{p} = {v}" for p, v in seeds)) if seeds else
              "none (no random inputs)")]
    status = [("status", _badge(r.status)), ("reason", _esc(r.reason or "–")),
              ("final time", f"{_fmt_t(s.get('final_time_s'))} s")]
    return (_meta_line(items) + '<br>' + _meta_line(line2) + '<br>' + _meta_line(status),
            version)


def _timeline_section(r, primary: Optional[str], deck_events: Optional[set]) -> str:
    if not r.events:
        return ('<section id="timeline"><h2>Sequence of events</h2><p>No events fired.</p>'
                "</section>")
    rows = []
    for k, (e, acts) in enumerate(zip(r.events, r.event_actions)):
        implicit = e.name not in deck_events if deck_events is not None else "." in e.name
        vals = []
        for q, digits in (("altitude_m", 0), ("speed_m_s", 5), ("qbar_Pa", 5), ("mach", 4)):
            v = _at(r, f"{primary}.{q}", e.time) if primary else None
            vals.append("–" if v is None else _fmt_1(v) if digits == 0 else _fmt(v, digits))
        name = _esc(e.name) + (' <span class="tag">implicit</span>' if implicit else "")
        rows.append((implicit, [str(k + 1), name, _fmt_t(e.time)] + vals +
                     [_esc(e.trigger), _esc("; ".join(acts))]))
    head = ["#", "event", "time [s]", f"{primary or ''} altitude [m]", "speed [m/s]",
            "q [Pa]", "Mach", "trigger", "actions"]
    out = ['<table class="timeline"><tr>' + "".join(f"<th>{_esc(h)}</th>" for h in head) +
           "</tr>"]
    for implicit, cells in rows:
        cls = ' class="implicit"' if implicit else ""
        out.append(f"<tr{cls}>" + "".join(
            f'<td class="num">{c}</td>' if 2 <= i <= 6 or i == 0 else f"<td>{c}</td>"
            for i, c in enumerate(cells)) + "</tr>")
    out.append("</table>")
    note = (f"<p class=\"note\">State of <b>{_esc(primary)}</b> at each event (history row at "
            "the event time, before its actions). Events the deck names are in black; implicit "
            "ones (parachute line stretch, full open, ground impact) in grey.</p>"
            if primary else "")
    return ('<section id="timeline"><h2>Sequence of events</h2>' + "\n".join(out) + note +
            "</section>")


def _loads_section(r, s: dict, chutes: List[str]) -> str:
    metrics = s.get("metrics") or {}
    reasons = _null_reasons(s)
    parts = ['<section id="loads"><h2>Loads</h2>']
    if chutes and any(k.startswith(c + ".") for c in chutes for k in metrics):
        head = ["quantity"] + chutes
        rows = []
        used = set()
        for label, key, tkey in LOAD_ROWS:
            if not any(f"{c}.{key}" in metrics for c in chutes):
                continue
            unit = _metric_unit(key)
            rows.append([_esc(f"{label} [{unit}]" if key.endswith("_time_s") is False else
                              f"{label} time [s]")] +
                        [_metric_cell(metrics, reasons, f"{c}.{key}",
                                      "" if key.endswith("_time_s") else unit,
                                      f"{c}.{tkey}" if tkey else None) for c in chutes])
            used |= {key} | ({tkey} if tkey else set())
        stages = sorted({k.split(".", 1)[1] for k in metrics if "." in k
                         and re.fullmatch(r"stage\d+_(opening|peak)_force_N", k.split(".", 1)[1])},
                        key=lambda x: (int(re.findall(r"\d+", x)[0]), "peak" in x))
        for st in stages:
            tkey = next((k for k in (st[:-2] + "_time_s", st[:-len("_force_N")] + "_time_s")
                         if any(f"{c}.{k}" in metrics for c in chutes)), None)
            kind = "opening" if "_opening_" in st else "peak"
            rows.append([_esc(f"stage {st[5:].split('_')[0]} {kind} force [N]")] +
                        [_metric_cell(metrics, reasons, f"{c}.{st}", "N",
                                      f"{c}.{tkey}" if tkey else None) for c in chutes])
            used |= {st} | ({tkey} if tkey else set())
        extra = sorted({k.split(".", 1)[1] for k in metrics if "." in k
                        and k.split(".", 1)[0] in chutes} - used)
        for key in extra:
            unit = _metric_unit(key)
            rows.append([_esc(f"{key} [{unit}]")] +
                        [_metric_cell(metrics, reasons, f"{c}.{key}", unit) for c in chutes])
        parts.append(_table(head, rows, num_cols=tuple(range(1, len(head)))))
        parts.append('<p class="note">From summary.json <code>metrics</code> (the parachute '
                     "observers, evaluated at every integrator step). n/a: the metric does "
                     "not apply to this run, with the reason summary.json gives.</p>")
    else:
        parts.append("<p>No parachute load metrics in summary.json.</p>")
    others = {k: v for k, v in metrics.items() if "." not in k or k.split(".", 1)[0]
              not in chutes}
    if others:
        parts.append(_table(["metric", "value"], [
            [_esc(k), _metric_cell(metrics, reasons, k, _metric_unit(k))]
            for k in sorted(others)], num_cols=(1,)))
    # Connector forces at history rows: per parachute its riser and the largest of its legs.
    groups: Dict[str, List[str]] = {}
    for c in r.columns:
        b, q, u = split_column(c)
        if q == "force" and u == "N" and np.isfinite(r[c]).any():
            owner = next((p for p in chutes if b.startswith(p + "_")), b)
            groups.setdefault(owner, []).append(c)
    rows = []
    for owner, cols in groups.items():
        cells = [_esc(owner)]
        for pick in (lambda c: "riser" in c or len(cols) == 1, lambda c: "riser" not in c):
            sel = [c for c in cols if pick(c)]
            if not sel:
                cells += ["–", "–"]
                continue
            best = max(sel, key=lambda c: np.nanmax(r[c]))
            i = int(np.nanargmax(r[best]))
            cells += [_fmt(r[best][i], 5) + ("" if len(sel) == 1 else
                                               f" ({_esc(split_column(best)[0])})"),
                      _fmt_t(r.time[i])]
        rows.append(cells)
    if rows:
        dt = ((s.get("resolved_inputs") or {}).get("si") or {}).get("output_interval_s")
        parts.append("<h3>Connector forces at history rows</h3>" + _table(
            ["parachute", "riser peak [N]", "at t [s]", "largest leg peak [N]", "at t [s]"],
            rows, num_cols=(1, 2, 3, 4)) +
            '<p class="note">Largest value in history.csv' +
            (f" (a row every {_fmt(dt)} s and at each event)" if dt else "") +
            "; a peak between rows is only in the metrics above.</p>")
    parts.append("</section>")
    return "".join(parts)


def _landing_section(r, s: dict, bodies: List[str], primary: Optional[str]) -> str:
    planet = ((s.get("resolved_inputs") or {}).get("si") or {}).get("planet") or {}
    a, f = _num(planet.get("equatorial_radius_m")), _num(planet.get("flattening")) or 0.0
    impacts = {e.name[: -len(".ground_impact")]: e.time for e in r.events
               if e.name.endswith(".ground_impact")}
    rows = []
    t = r.time
    order = ([primary] if primary else []) + [b for b in bodies if b != primary]
    for b in order:
        alt = r[f"{b}.altitude_m"]
        ok = np.flatnonzero(np.isfinite(alt))
        if ok.size < 2:
            continue
        i0, i1 = ok[0], ok[-1]

        def v(q, i):
            c = f"{b}.{q}"
            return float(r[c][i]) if c in r and np.isfinite(r[c][i]) else None

        vn, ve, vd = v("v_north_m_s", i1), v("v_east_m_s", i1), v("v_down_m_s", i1)
        lat0, lon0, lat1, lon1 = (v("latitude_deg", i0), v("longitude_deg", i0),
                                  v("latitude_deg", i1), v("longitude_deg", i1))
        north = east = None
        if a and None not in (lat0, lon0, lat1, lon1):
            north, east = _local_ne(lat0, lon0, lat1, lon1, a, f)
        state = (f"ground impact at {_fmt_t(impacts[b])} s" if b in impacts else
                 f"end of its data at {_fmt_t(t[i1])} s, {_fmt(alt[i1], 5)} m up")
        rows.append([("<b>" + _esc(b) + "</b>") if b == primary else _esc(b), _esc(state),
                     _fmt(v("speed_m_s", i1), 5), _fmt(vd, 5),
                     _fmt(math.hypot(vn, ve) if vn is not None and ve is not None else None,
                          4),
                     _fmt(lat1, 9), _fmt(lon1, 10), _fmt(north, 6), _fmt(east, 6),
                     _fmt(math.hypot(north, east)
                          if north is not None and east is not None else None, 6)])
    if not rows:
        return ""
    note = ("Final row of each body's history. Drift from the body's first row: north = "
            "M(φ₀)·Δφ, east = N(φ₀)·cos φ₀·Δλ (local tangent plane of the start, M and N "
            "the radii of curvature of the planet"
            + (f", a = {_fmt(a)} m, f = {_fmt(f)}" if a else "") + ").")
    return ('<section id="landing"><h2>Landing and end state</h2>' + _table(
        ["body", "end", "speed [m/s]", "down [m/s]", "horizontal [m/s]", "latitude [deg]",
         "longitude [deg]", "drift north [m]", "drift east [m]", "drift [m]"], rows,
        num_cols=tuple(range(2, 10))) + f'<p class="note">{_esc(note)}</p></section>')


def _loads_summary_section(r, s: dict, bodies: List[str], chutes: List[str]) -> str:
    metrics = s.get("metrics") or {}
    items = []

    def biggest(key):
        best = None
        for c in chutes:
            v = _num(_metric_value(metrics, f"{c}.{key}"))
            if v is not None and (best is None or v > best[1]):
                best = (c, v)
        return best

    for label, key, tkey in (("largest snatch force", "snatch_force_N", "snatch_time_s"),
                             ("largest opening force", "peak_opening_force_N",
                              "peak_opening_time_s"),
                             ("largest force of any parachute", "peak_force_N",
                              "peak_force_time_s")):
        b = biggest(key)
        if b:
            tm = _num(_metric_value(metrics, f"{b[0]}.{tkey}"))
            items.append([_esc(label), f"{_fmt(b[1], 5)} N", _esc(b[0]),
                          _fmt_t(tm) if tm is not None else "–", "summary.json metrics"])
    t = r.time
    for b in bodies[:1]:
        for label, q, scale, unit in (("peak load factor", "sensed_accel_m_s2", 1 / plots.G0,
                                       "g₀"),
                                      ("peak dynamic pressure", "qbar_Pa", 1.0, "Pa"),
                                      ("peak Mach", "mach", 1.0, "")):
            c = f"{b}.{q}"
            if c in r and np.isfinite(r[c]).sum() >= 2:
                i = int(np.nanargmax(r[c]))
                items.append([_esc(label), f"{_fmt(r[c][i] * scale, 4)} {unit}".strip(),
                              _esc(b), _fmt_t(t[i]), "history rows"])
    if not items:
        return ""
    return ('<section id="loads-summary"><h2>Loads summary</h2>' + _table(
        ["quantity", "value", "where", "t [s]", "from"], items, num_cols=(1, 3)) +
        '<p class="note">Load factor: sensed (non-gravitational) acceleration / g₀, '
        "g₀ = 9.80665 m/s².</p></section>")


def _reference_section(r, refs: List[dict], events, src: str) -> str:
    if not refs:
        return ""
    figs, rows = [], []
    for ref in refs:
        hx, hy = ref["history_x"], ref["history"]
        xr, yr = ref["x_ref"], ref["y_ref"]
        d = plots.reference_difference(r[hx], r[hy], xr, yr)
        ok = np.isfinite(d)
        scale = 1e-3 if split_column(hy)[2] == "m" else 1.0
        unit = "km" if scale == 1e-3 else unit_of(hy)
        fig = plots.reference_comparison(
            r[hx], r[hy] * scale, xr, yr * scale, axis_label(hx),
            f"{split_column(hy)[1].replace('_', ' ')} [{unit or '-'}]", label=ref["label"],
            run_label=f"run: {hy}", events=events if hx == "time_s" else (), source=src,
            diff_label=f"run − reference [{unit or '-'}]",
            title=f"{ref['label']} against {hy}")
        ax = fig.axes[0]
        npts = max(len(l.get_xdata()) for l in ax.get_lines()
                   if l.get_label().startswith(ref["label"]))
        figs.append(_figure(fig, f"{hy} against {ref['label']} ({ref['file_as_written']}: columns "
                                 f"{ref['x']}, {ref['y']}); below, run − reference at the "
                                 "reference points.",
                            attrs={"class": "reference", "data-label": ref["label"],
                                   "data-points": str(npts), "data-history": hy}))
        if ok.any():
            j = int(np.nanargmax(np.abs(d)))
            rows.append([_esc(ref["label"]), _esc(hy), str(xr.size), str(int(ok.sum())),
                         f"{_fmt(xr[0], 6)} – {_fmt(xr[-1], 6)}",
                         _fmt(float(np.mean(d[ok])), 4), _fmt(float(np.sqrt(np.mean(d[ok] ** 2))),
                                                              4),
                         f"{_fmt(d[j], 4)} at {_fmt(xr[j], 6)}"])
        else:
            rows.append([_esc(ref["label"]), _esc(hy), str(xr.size), "0"] + ["–"] * 4)
    unit_y = unit_of(refs[0]["history"])
    table = _table(["reference", "run column", "points", "compared", "x range (SI)",
                    f"mean run − ref [{unit_y or '-'}]", "RMS", "largest"], rows,
                   num_cols=(2, 3, 5, 6))
    return ('<section id="reference"><h2>Reference data</h2>' + table +
            '<p class="note">Named by the deck\'s <code>report: reference</code>; the run '
            "interpolated linearly at the reference's points, in SI units.</p>" +
            "".join(figs) + "</section>")


def _deployment_section(r, s: dict, chutes: List[Tuple[str, Optional[str]]],
                        primary: Optional[str], events, src: str) -> str:
    metrics = s.get("metrics") or {}
    names = [c for c, _ in chutes]
    wins = deployment_windows(list(zip(r.events, r.event_actions)), metrics, names,
                              float(r.time[0]), float(r.time[-1]))
    if not wins:
        return ""
    figs = []
    dt = ((s.get("resolved_inputs") or {}).get("si") or {}).get("output_interval_s")
    for c, vehicle in chutes:
        if c not in wins:
            continue
        t0, t1 = wins[c]
        forces = [col for col in r.columns
                  if split_column(col)[1] == "force" and split_column(col)[2] == "N"
                  and split_column(col)[0].startswith(c + "_")]
        forces.sort(key=lambda col: (0 if "riser" in col else 1, col))
        inside = (r.time >= t0) & (r.time <= t1)
        # Columns that are zero throughout the window (the simple model's bridle legs) say
        # nothing: left out.
        forces = [col for col in forces
                  if np.nan_to_num(np.abs(r[col][inside])).max(initial=0.0) > 0.0]
        markers = []
        for lab, key, tkey in (("snatch", "snatch_force_N", "snatch_time_s"),
                               ("peak opening", "peak_opening_force_N", "peak_opening_time_s")):
            markers.append((lab, _num(_metric_value(metrics, f"{c}.{tkey}")),
                            _num(_metric_value(metrics, f"{c}.{key}"))))
        veh = vehicle or primary
        fig = plots.deployment_window(
            r, c, t0, t1, forces, events=events, markers=markers,
            drag_area_column=f"{c}.drag_area_m2" if f"{c}.drag_area_m2" in r else None,
            qbar_column=f"{veh}.qbar_Pa" if veh and f"{veh}.qbar_Pa" in r else None,
            source=src)
        x0, x1 = fig.axes[0].get_xlim()
        nrows = int(((r.time >= t0) & (r.time <= t1)).sum())
        sparse = nrows < 15
        outside = [f"{lab} {_fmt(f, 5)} N at {_fmt_t(tm)} s" for lab, tm, f in markers
                   if tm is not None and f is not None and not t0 <= tm <= t1]
        cap = (f"{c}: {t0:.4g}–{t1:.4g} s, from deployment to full open and as long again; "
               f"{nrows} history rows in the window"
               + (f" (output interval {_fmt(dt)} s: too coarse to resolve the opening — the "
                  "markers are the metrics, taken at every step; a finer output.interval "
                  "draws the force history)" if sparse and dt else "") + "."
               + (f" Outside the window: {'; '.join(outside)}." if outside else ""))
        figs.append(_figure(fig, cap, attrs={"class": "deploy", "data-parachute": c,
                                             "data-t0": repr(float(x0)),
                                             "data-t1": repr(float(x1)),
                                             "data-rows": str(nrows)}))
    return ('<section id="deployments"><h2>Deployment windows</h2>' + "".join(figs) +
            "</section>")


def _bodies_section(r, bodies: List[str], primary: Optional[str], events, refs: List[dict],
                    src: str) -> Tuple[str, Optional[Tuple[float, float]]]:
    t = r.time
    t_start, t_end = float(t[0]), float(t[-1])
    terminal = {e.name for e in r.events if abs(e.time - t_end) <= 1e-9 * max(1, t_end)}
    early = plots.early_window([e[1] for e in events if e[0] not in terminal], t_start, t_end)
    figs, skipped = [], []
    order = ([primary] if primary else []) + [b for b in bodies if b != primary]
    for b in order:
        span = plots._finite_span(t, r[f"{b}.altitude_m"])
        if span is None or span[2] < 10:
            if span:
                skipped.append(f"{b} ({span[2]} rows, {_fmt_t(span[0])}–{_fmt_t(span[1])} s)")
            continue
        b0, b1, _ = span
        cols = []
        inside_early = early and b1 <= early[1]
        if not inside_early:
            cols.append(("whole flight" if b0 <= t_start else f"from {_fmt_t(b0)} s", b0, b1))
        if early:
            e0, e1 = max(early[0], b0), min(early[1], b1)
            n_in = int(((t >= e0) & (t <= e1) & np.isfinite(r[f"{b}.altitude_m"])).sum())
            if b0 <= early[0] + 0.1 * (early[1] - early[0]) and n_in >= 3:
                cols.append((f"early phase {_fmt_t(e0)}–{_fmt_t(e1)} s", e0, e1))
        if not cols:
            continue
        prefs = []
        for ref in refs:
            body, _, quantity = ref["history"].rpartition(".")
            if body == b and ref["history_x"] == "time_s" and quantity in PANEL_ROW:
                row, k = PANEL_ROW[quantity]
                prefs.append({"label": ref["label"], "row": row, "x": ref["x_ref"],
                              "y": ref["y_ref"] * k})
        fig = plots.body_panels(r, b, cols, events=events, references=prefs, source=src,
                                title=f"{b}")
        rows = plots.body_rows(r, b)
        ranges = ";".join(f"{c[1]!r},{c[2]!r}" for c in cols)
        figs.append(_figure(fig, f"{b}: " + ", ".join(rows).replace("_", "/") +
                            " against time (" + "; ".join(c[0] for c in cols) + ")" +
                            (f"; {', '.join(p['label'] for p in prefs)} overlaid" if prefs
                             else "") + ".",
                            attrs={"class": "body-panel", "data-body": b,
                                   "data-rows": ",".join(rows), "data-columns": ranges,
                                   "data-references": str(len(prefs))}))
    note = ""
    if early:
        note += (f"<p class=\"note\">Early phase: {_fmt_t(early[0])}–{_fmt_t(early[1])} s, the "
                 "events from the first one on while each follows the previous within five "
                 "times the time elapsed (docs/report.md).</p>")
    if skipped:
        note += ("<p class=\"note\">Not plotted (fewer than 10 history rows): " +
                 _esc(", ".join(skipped)) + ".</p>")
    return ('<section id="bodies"><h2>Bodies</h2>' + note + "".join(figs) + "</section>",
            early)


def run_report(folder: str, figures: bool = True) -> str:
    """The HTML text of a run folder's report (docs/report.md); without ``figures`` only its
    tables. Raises ReportInputError for a wrong `report:` section in the deck."""
    from . import read_run

    r = read_run(folder)
    s = r.summary
    name = s.get("name") or os.path.basename(os.path.abspath(folder))
    deck_file = _deck_file(s.get("deck", ""), folder)
    src = f"run {name} ({s.get('deck') or folder})"
    meta, version = _header_meta(r, s, folder, deck_file)
    chutes = _parachutes(s, r.event_actions)
    bodies = _run_bodies(r, s)
    primary = _primary_body(r, bodies, chutes)
    deck_events = _deck_event_names(s)
    events = [(e.name, float(e.time),
               (e.name not in deck_events) if deck_events is not None else ("." in e.name))
              for e in r.events]
    ref_note = ""
    has_section = isinstance((s.get("resolved_inputs") or {}).get("deck"), dict) and \
        "report" in s["resolved_inputs"]["deck"]
    if has_section and deck_file is None:
        refs = []
        ref_note = ('<section id="reference"><h2>Reference data</h2><p class="na">Not drawn: '
                    f"the deck names reference data, but its file {_esc(s.get('deck'))} (the "
                    "path as given to decel run) is not found from here or above the run "
                    "folder, and the data paths are relative to it.</p></section>")
        print(f"decel report: warning: deck {s.get('deck')} not found; reference data not "
              "drawn", file=sys.stderr)
    else:
        refs = load_references(s, deck_file, r)

    sections = [_timeline_section(r, primary, deck_events),
                _loads_section(r, s, [c for c, _ in chutes])]
    summaries = _landing_section(r, s, bodies, primary) + \
        _loads_summary_section(r, s, [primary] if primary else [], [c for c, _ in chutes])
    sections.append(summaries)
    if figures:
        sections.append(ref_note or _reference_section(r, refs, events, src))
        sections.append(_deployment_section(r, s, chutes, primary, events, src))
        sections.append(_bodies_section(r, bodies, primary, events, refs, src)[0])
    if s.get("requirements"):
        sections.append(_requirements_section(s.get("requirements")))

    warns = s.get("warnings") or []
    if warns or s.get("out_of_range"):
        sections.append('<section id="warnings"><h2>Warnings</h2><ul>' +
                        "".join(f"<li>{_esc(w)}</li>" for w in warns) + "</ul><pre>" +
                        _esc(json.dumps(s.get("out_of_range", {}), indent=2)) + "</pre></section>")
    integ = s.get("integrator", {})
    rows = []
    if integ:
        rows.append(["integrator", _esc(f"{integ.get('method', '')}: {integ.get('steps', '?')} "
                                        f"steps, {integ.get('rejected_steps', 0)} rejected, "
                                        f"{integ.get('history_rows', '?')} history rows")])
    rows.append(["wall time [s]", _fmt(s.get("wall_time_s"), 3)])
    ri = s.get("resolved_inputs")
    sections.append('<section id="inputs"><h2>Run and resolved inputs</h2>' +
                    _table(["", ""], rows) +
                    ("<details><summary>deck after includes, and SI values</summary><pre>" +
                     _esc(json.dumps(ri, indent=2)) + "</pre></details>" if ri else "") +
                    "</section>")
    title = f"Decel run report — {name}"
    footer = (f"Generated by decel.report (Decel {_esc(version)}) from "
              f"{_esc(os.path.abspath(folder))} on {_dt.datetime.now():%Y-%m-%d %H:%M}.")
    return _page(title, meta, [x for x in sections if x], footer)


# ----------------------------------------------------------------------------------- campaigns
def _unit(suffix):
    from .history import UNIT_SUFFIXES

    return UNIT_SUFFIXES.get(suffix, suffix)


def _length_m(text):
    """'-10 km' / '500 m' / number → metres, or None."""
    if isinstance(text, (int, float)):
        return float(text)
    parts = str(text).split()
    try:
        v = float(parts[0])
    except (ValueError, IndexError):
        return None
    scale = {"m": 1.0, "km": 1000.0}.get(parts[1] if len(parts) > 1 else "m")
    return None if scale is None else v * scale


def _target_box_m(manifest):
    """The footprint box (east/north ranges) of the campaign's deck in m, or None."""
    try:
        box = manifest["deck"]["monte_carlo"]["footprint"]["box"]
        e = [_length_m(x) for x in box["east"]]
        n = [_length_m(x) for x in box["north"]]
    except (KeyError, TypeError):
        return None
    if None in e + n or len(e) != 2 or len(n) != 2:
        return None
    return (e[0], e[1], n[0], n[1])


def campaign_report(folder: str) -> str:
    from .campaign import load

    c = load(folder)
    s, man = c.summary, c.manifest
    name = c.name
    deck = man.get("deck_file") or s.get("deck") or ""
    version = man.get("decel_version") or s.get("decel_version") or plots._version()
    src = f"campaign {name} ({os.path.basename(os.path.abspath(folder))})"
    status = c.status
    n = len(c)
    nfail = int(np.sum(status == "failed"))
    reqs = c.requirements()
    failed_reqs = [r for r in reqs if r.get("pass") is False]
    fp_json = s.get("footprint")
    fp: Dict[str, Any] = fp_json if isinstance(fp_json, dict) else {}
    fp_fail = fp.get("pass") is False
    overall = ("requirements not met" if failed_reqs or fp_fail else
               f"{nfail} failed cases" if nfail else "all requirements met" if reqs else
               "completed")
    meta = _meta_line([
        ("deck", _esc(deck or "–")), ("cases", str(n)),
        ("seed", _esc(man.get("seed", s.get("seed", "–")))),
        ("sampling", _esc(man.get("sampling", "–"))),
        ("report", _dt.datetime.now().strftime("%Y-%m-%d %H:%M")),
        ("Decel", _esc(version)),
        ("status", _badge("failed" if failed_reqs or fp_fail else
                          "warn" if nfail else "completed", overall))])
    sections = []
    counts: Dict[str, int] = {}
    for st in status:
        counts[st] = counts.get(st, 0) + 1
    sections.append("<section><h2>Cases</h2>" + _table(
        ["status", "cases", "share"],
        [[_badge(k), str(v), f"{100.0 * v / max(n, 1):.2f} %"] for k, v in counts.items()],
        num_cols=(1, 2)) + "</section>")

    # Requirements first: that is what a review looks at.
    rows = []
    for r in reqs:
        rows.append([_esc(r.get("metric", "")), _esc(r.get("requirement", "")),
                     _fmt(r.get("percentile")), _fmt(r.get("percentile_value")),
                     _fmt(r.get("limit")), _esc(_unit(r.get("unit", "")) or "-"),
                     _fmt(r.get("percent_meeting"), 4) + " %",
                     _fmt(r.get("margin_sigma"), 3),
                     _badge("pass" if r.get("pass") else "fail")])
    if fp.get("percent_inside_target") is not None:
        rows.append(["footprint", _esc(f"≥ {fp.get('required_percent', '–')} % inside target"),
                     "–", "–", "–", "%", _fmt(fp["percent_inside_target"], 4) + " %", "–",
                     _badge("pass" if fp.get("pass", True) else "fail")])
    sections.append("<section><h2>Requirements</h2>" + (
        _table(["metric", "requirement", "percentile", "value", "limit", "unit",
                "cases meeting", "margin [σ]", "verdict"], rows, num_cols=(2, 3, 4, 6, 7))
        if rows else "<p>No requirements are defined for this campaign.</p>") + "</section>")

    # Key metrics (from cases.csv, so they always match the data; failed cases left out).
    rows = []
    for m in c.metrics:
        v = c.values(m)
        if not v.size:
            continue
        p = np.percentile(v, [1, 5, 50, 95, 99])
        rows.append([_esc(c.metric_name(m)), _esc(_unit(c.metric_unit(m)) or "-"), str(v.size),
                     _fmt(v.mean()), _fmt(v.std(ddof=1) if v.size > 1 else float("nan")),
                     _fmt(v.min())] + [_fmt(x) for x in p] + [_fmt(v.max())])
    sections.append("<section><h2>Key metrics</h2>" + _table(
        ["metric", "unit", "n", "mean", "σ", "min", "P1", "P5", "P50", "P95", "P99", "max"],
        rows, num_cols=tuple(range(2, 12))) + "</section>")

    figs = []
    for m in c.metrics:
        v = c.values(m)
        if v.size < 2:
            continue
        mname, unit = c.metric_name(m), _unit(c.metric_unit(m))
        rq = [r for r in reqs if r.get("column") == m]
        limit, kind, pct = None, "max", None
        if rq:
            limit, kind = rq[0].get("limit"), "max" if rq[0]["below"] else "min"
            pct = rq[0].get("percentile")
        figs.append(_figure(plots.violin({name: v}, mname, unit, requirement=limit, kind=kind,
                                         percentile=pct, source=src),
                            f"{mname}: distribution over {v.size} cases" +
                            (f"; requirement {rq[0].get('requirement', limit)}" if rq else "")))
        conv = c.convergence_of(m)
        conv = conv if conv is not None and len(conv[0]) > 1 else plots.running_mean_ci(v)
        figs.append(_figure(plots.convergence(*conv, mname, unit, source=src),
                            f"{mname}: mean and its 95 % confidence interval against the "
                            "number of cases."))
    pts = c.footprint_points()
    if pts is not None and np.isfinite(pts[0]).sum() >= 3:
        e, nn = pts[0] / 1000.0, pts[1] / 1000.0
        box = _target_box_m(man)
        box = tuple(x / 1000.0 for x in box) if box else None
        origin = f"origin {fp.get('origin', 'mean')} " \
                 f"{_fmt(fp.get('origin_latitude_deg'), 8)}°, {_fmt(fp.get('origin_longitude_deg'), 9)}°"
        figs.append(_figure(plots.footprint({name: (e, nn)}, unit="km", target=box, source=src),
                            f"Footprint in the local east/north frame ({origin}) with the 95 % "
                            "confidence ellipse" + (" and the target box." if box else ".")))
        dist = np.hypot(e - np.nanmean(e), nn - np.nanmean(nn))
        radius = max(float(np.nanpercentile(dist, 95)) / 30.0, 1e-6)
        figs.append(_figure(plots.meatball(e, nn, radius=radius, unit="km", target=(0.0, 0.0),
                                           source=src),
                            "Landing points (DCLDYN meat-ball plot) about the footprint origin "
                            "with the 50 % and 95 % radii."))
    ftt = s.get("footprint_through_time")
    if isinstance(ftt, dict) and len(ftt.get("rows") or []) >= 2:
        after = ftt.get("after")
        figs.append(_figure(plots.footprint_through_time(ftt["rows"], source=src),
                            "Footprint through time (Dragonfly Figs. 19-20): the 95 % ellipse of "
                            "the cases' positions at each time after "
                            f"{_esc(after) if after else 'the start'}, and the first-order share "
                            "of the variance along its major and minor axes by dispersion group."))
    sens = s.get("regression_sensitivity")
    if isinstance(sens, dict) and sens:
        shares = {m: {g: (x if x is not None else float("nan"))
                      for g, x in (o.get("group_share") or {}).items()}
                  for m, o in sens.items() if isinstance(o, dict) and o.get("ok")}
        shares = {m: g for m, g in shares.items() if g}
        if shares:
            figs.append(_figure(plots.sensitivity(shares, "share of variance (Σ SRC²)",
                                                  source=src),
                                "Regression sensitivity: share of each metric's variance "
                                "explained linearly by each dispersion group."))
    first = s.get("first_order_sensitivity")
    if isinstance(first, dict) and first:
        shares = {m: {g: x for g, x in (o.get("group_share") or {}).items() if x is not None}
                  for m, o in first.items() if isinstance(o, dict)}
        shares = {m: g for m, g in shares.items() if g}
        if shares:
            figs.append(_figure(plots.sensitivity(shares, "first-order share (Σ ε²)", source=src),
                                "First-order sensitivity: share of each metric's variance "
                                "explained by each group's inputs alone, ensembles and choices "
                                "included (bias-corrected correlation ratio)."))
    if figs:
        sections.append("<section><h2>Figures</h2>" + "".join(figs) + "</section>")
    md = os.path.join(folder, "summary.md")
    if os.path.exists(md):
        with open(md) as f:
            sections.append("<section><h2>summary.md</h2><pre>" + _esc(f.read()) +
                            "</pre></section>")
    if man:
        sections.append("<section><h2>Manifest</h2><details><summary>resolved deck, hash, seed"
                        "</summary><pre>" + _esc(json.dumps(man, indent=2)[:200000]) +
                        "</pre></details></section>")
    title = f"Decel campaign report — {name}"
    footer = (f"Generated by decel.report (Decel {_esc(version)}) from "
              f"{_esc(os.path.abspath(folder))} on {_dt.datetime.now():%Y-%m-%d %H:%M}.")
    return _page(title, meta, sections, footer)


def write_report(folder: Union[str, os.PathLike], output: Optional[str] = None) -> str:
    """Writes the report of a run or campaign folder; returns the path of index.html."""
    folder = os.fspath(folder)
    if os.path.exists(os.path.join(folder, "study.csv")):
        from . import study_report  # decel study folders (docs/studies.md)

        text = study_report.study_report(folder, sys.modules[__name__])
    elif os.path.exists(os.path.join(folder, "cases.csv")):
        text = campaign_report(folder)
    elif os.path.exists(os.path.join(folder, "history.csv")):
        text = run_report(folder)
    else:
        raise FileNotFoundError(f"{folder}: neither a run folder (history.csv) nor a campaign "
                                "folder (cases.csv) nor a study folder (study.csv)")
    out = output or os.path.join(folder, "report")
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "index.html")
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)
    return path


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="decel report", description=__doc__.split("\n")[0])
    ap.add_argument("dir", help="run folder (decel run) or campaign folder (decel mc)")
    ap.add_argument("-o", "--output", help="report folder (default DIR/report)")
    a = ap.parse_args(argv)
    try:
        path = write_report(a.dir, a.output)
    except FileNotFoundError as e:
        print(f"decel report: {e}", file=sys.stderr)
        return 2
    except ReportInputError as e:
        print(e, file=sys.stderr)
        print("decel report: nothing written", file=sys.stderr)
        return 2
    print(f"decel report: wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
