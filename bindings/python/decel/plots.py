"""Figures of the three references, from histories and campaign results (matplotlib, Agg).

Every function returns a matplotlib Figure (and saves it when ``path`` is given); axis labels
carry units taken from the column suffixes; the footer names the deck/campaign (``source``) and
the Decel version. The Huygens figures take the connector columns (line forces, slack flags,
pull and nadir angles) by name. The last section draws the run report's design-review figures
(docs/report.md).

References: Huygens multi-body POST2 paper (Figs. 9-12), DCLDYN overview (Figs. 3, 6),
Dragonfly EDL POST2 paper (Figs. 14-20).
"""
from __future__ import annotations

import math
from typing import List, Mapping, Optional, Sequence, Tuple, Union

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import numpy.typing as npt  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Circle, Ellipse, Polygon, Rectangle  # noqa: E402

from .history import axis_label, split_column, unit_of  # noqa: E402

DEFAULT_QUANTITIES = ["altitude_m", "speed_m_s", "mach", "qbar_Pa"]


def _version():
    try:
        from . import _build_info

        return _build_info.VERSION
    except ImportError:
        return "unknown"


def footer(fig: Figure, source: Optional[str]) -> None:
    """Writes ``Decel <version> · <source>`` at the bottom of the figure."""
    text = f"Decel {_version()}"
    if source:
        text += f" · {source}"
    fig.text(0.005, 0.004, text, fontsize=7, color="0.35", ha="left", va="bottom")


def _finish(fig, source, path, title=None):
    if title:
        fig.suptitle(title, fontsize=11)
    fig.tight_layout(rect=(0, 0.025, 1, 0.97 if title else 1))
    footer(fig, source)
    if path:
        fig.savefig(path, dpi=110)
    return fig


def _finish_fixed(fig, source, path, title=None, left=0.72, right=0.62, top=0.5, bottom=0.5,
                  hspace=0.28, wspace=1.05):
    """As _finish with fixed margins in inches instead of tight_layout (which costs more than
    drawing the report's many-panel figures); hspace/wspace in inches between axes."""
    w, h = fig.get_size_inches()
    top += 0.3 if title else 0.0
    axes = [a for a in fig.axes if a.get_subplotspec() is not None]
    gs = axes[0].get_subplotspec().get_gridspec() if axes else None
    nrows, ncols = gs.get_geometry() if gs else (1, 1)
    cell_h = (h - top - bottom - hspace * (nrows - 1)) / max(nrows, 1)
    cell_w = (w - left - right - wspace * (ncols - 1)) / max(ncols, 1)
    fig.subplots_adjust(left=left / w, right=1 - right / w, top=1 - top / h, bottom=bottom / h,
                        hspace=hspace / max(cell_h, 1e-3), wspace=wspace / max(cell_w, 1e-3))
    if title:
        fig.suptitle(title, fontsize=11, y=1 - 0.12 / h, va="top")
    footer(fig, source)
    if path:
        fig.savefig(path, dpi=110)
    return fig


def _event_markers(ax, events, label=True):
    """Vertical dashed lines at event times, labelled at the top of the axes."""
    for ev in events or []:
        name, t = ev[0], float(ev[1])
        ax.axvline(t, color="0.45", lw=0.8, ls="--", zorder=1)
        if label:
            ax.text(t, 0.98, name + " ", transform=ax.get_xaxis_transform(), fontsize=6.5,
                    color="0.3", va="top", ha="right", rotation=90, clip_on=True)


def _source_of(hist, source):
    return source if source is not None else getattr(hist, "source", "")


def history(hist, quantities: Optional[Sequence[str]] = None,
            bodies: Optional[Sequence[str]] = None, events: Optional[Sequence] = None,
            source: Optional[str] = None, path: Optional[str] = None, ncols: int = 2,
            title: Optional[str] = None) -> Figure:
    """Time histories, one panel per quantity (``"altitude_m"``, ``"speed_m_s"``...), one line
    per body, with event markers. ``events`` defaults to ``hist.events`` when present."""
    bodies = bodies or [b for b in hist.bodies if any(
        split_column(c)[1] for c in hist.quantities(b))]
    quantities = quantities or [q for q in DEFAULT_QUANTITIES
                                if any(f"{b}.{q}" in hist for b in bodies)]
    if events is None:
        events = getattr(hist, "events", [])
    n = max(1, len(quantities))
    ncols = min(ncols, n)
    nrows = math.ceil(n / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(5.2 * ncols, 2.9 * nrows), squeeze=False,
                             sharex=True)
    t = hist.time
    for k, q in enumerate(quantities):
        ax = axes[k // ncols][k % ncols]
        col = None
        for b in bodies:
            c = f"{b}.{q}"
            if c in hist:
                ax.plot(t, hist[c], lw=1.2, label=b)
                col = c
        ax.set_ylabel(axis_label(col or q))
        ax.grid(alpha=0.3)
        _event_markers(ax, events, label=(k < ncols))
        if len(bodies) > 1:
            ax.legend(fontsize=7)
    for k in range(len(quantities), nrows * ncols):
        axes[k // ncols][k % ncols].set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    return _finish(fig, _source_of(hist, source), path, title)


def altitude_velocity(hist, body: str, events: Optional[Sequence] = None,
                      source: Optional[str] = None, path: Optional[str] = None,
                      title: Optional[str] = None) -> Figure:
    """Altitude against planet-relative speed with the events marked (Dragonfly Fig. 9)."""
    if events is None:
        events = getattr(hist, "events", [])
    alt, spd = hist[f"{body}.altitude_m"], hist[f"{body}.speed_m_s"]
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    ax.plot(spd, alt / 1000.0, lw=1.4, color="C0")
    t = hist.time
    for i, ev in enumerate(events or []):
        j = int(np.argmin(np.abs(t - float(ev[1]))))
        ax.plot(spd[j], alt[j] / 1000.0, "o", ms=6, color=f"C{(i + 1) % 10}", label=ev[0])
    ax.set_xlabel(axis_label(f"{body}.speed_m_s"))
    ax.set_ylabel("altitude [km]")
    ax.grid(alpha=0.3)
    if events:
        ax.legend(fontsize=7)
    return _finish(fig, _source_of(hist, source), path, title or f"{body}: altitude vs speed")


def line_forces(hist, groups: Union[Sequence[str], Mapping[str, Sequence[str]]],
                events: Optional[Sequence] = None, source: Optional[str] = None,
                path: Optional[str] = None, title: Optional[str] = None) -> Figure:
    """Connector line forces against time (Huygens Fig. 9). ``groups`` is a list of columns
    (one panel) or a dict panel-title → columns (one panel each: pilot, main, stabilizer)."""
    if not isinstance(groups, dict):
        groups = {"": list(groups)}
    if events is None:
        events = getattr(hist, "events", [])
    fig, axes = plt.subplots(len(groups), 1, figsize=(7.0, 2.8 * len(groups)), squeeze=False)
    for ax, (name, cols) in zip(axes[:, 0], groups.items()):
        for c in cols:
            ax.plot(hist.time, hist[c], lw=1.0, label=split_column(c)[0] or c)
        ax.set_ylabel(axis_label(cols[0]) if cols else "force [N]")
        ax.set_xlabel("time [s]")
        if name:
            ax.set_title(name, fontsize=9)
        ax.grid(alpha=0.3)
        _event_markers(ax, events)
        ax.legend(fontsize=7, ncol=3)
    return _finish(fig, _source_of(hist, source), path, title or "Line forces")


def angle(hist, column: str, events: Optional[Sequence] = None,
          limit: Optional[float] = None, source: Optional[str] = None,
          path: Optional[str] = None, title: Optional[str] = None) -> Figure:
    """One angle against time (Huygens Fig. 10 pull angle), with an optional limit line."""
    if events is None:
        events = getattr(hist, "events", [])
    fig, ax = plt.subplots(figsize=(7.0, 3.2))
    ax.plot(hist.time, hist[column], lw=1.1)
    if limit is not None:
        ax.axhline(limit, color="red", lw=1.2, label=f"limit {limit:g} {unit_of(column)}")
        ax.legend(fontsize=7)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(axis_label(column))
    ax.grid(alpha=0.3)
    _event_markers(ax, events)
    return _finish(fig, _source_of(hist, source), path, title)


def pull_angle(hist, column: str, **kw) -> Figure:
    """Pull angle between the riser and the probe axis against time (Huygens Fig. 10)."""
    kw.setdefault("title", "Pull angle")
    return angle(hist, column, **kw)


def slack_flags(hist, columns: Sequence[str], events: Optional[Sequence] = None,
                source: Optional[str] = None, path: Optional[str] = None,
                title: Optional[str] = None) -> Figure:
    """Line slack flags (0 = in tension, 1 = slack) against time, one strip per line
    (Huygens Fig. 11)."""
    if events is None:
        events = getattr(hist, "events", [])
    n = len(columns)
    fig, axes = plt.subplots(n, 1, figsize=(7.0, 0.9 * n + 1.0), sharex=True, squeeze=False)
    for ax, c in zip(axes[:, 0], columns):
        flag = (np.nan_to_num(hist[c]) > 0.5).astype(float)
        ax.step(hist.time, flag, where="post", lw=1.0, color="C3")
        ax.fill_between(hist.time, 0, flag, step="post", color="C3", alpha=0.3)
        ax.set_ylim(-0.15, 1.15)
        ax.set_yticks([0, 1])
        ax.set_ylabel(split_column(c)[0] or c, rotation=0, ha="right", va="center", fontsize=8)
        _event_markers(ax, events, label=(ax is axes[0, 0]))
    axes[-1, 0].set_xlabel("time [s]")
    return _finish(fig, _source_of(hist, source), path,
                   title or "Line slack state (0 tension, 1 slack)")


def nadir_angle(runs, column: str, events: Optional[Sequence] = None,
                source: Optional[str] = None, path: Optional[str] = None,
                title: Optional[str] = None) -> Figure:
    """Nadir (off-vertical) angle against time for several runs or models on one axes
    (Huygens Fig. 12). ``runs`` is a dict label → History (or a single History)."""
    if not isinstance(runs, dict):
        runs = {"": runs}
    fig, ax = plt.subplots(figsize=(7.0, 3.4))
    first = None
    for label, h in runs.items():
        first = first or h
        ax.plot(h.time, h[column], lw=1.0, label=label or None)
    if events is None:
        events = getattr(first, "events", [])
    _event_markers(ax, events)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(axis_label(column))
    ax.grid(alpha=0.3)
    if len(runs) > 1:
        ax.legend(fontsize=8)
    return _finish(fig, _source_of(first, source), path, title or "Nadir angle")


def _common_grid(curves, points=1200):
    t0 = min(float(np.nanmin(t)) for t, _ in curves)
    t1 = max(float(np.nanmax(t)) for t, _ in curves)
    grid = np.linspace(t0, t1, points)
    vals = np.full((len(curves), points), np.nan)
    for i, (t, y) in enumerate(curves):
        t, y = np.asarray(t, float), np.asarray(y, float)
        ok = np.isfinite(t) & np.isfinite(y)
        if ok.sum() >= 2:
            inside = (grid >= t[ok][0]) & (grid <= t[ok][-1])
            vals[i, inside] = np.interp(grid[inside], t[ok], y[ok])
    return grid, vals


def force_envelope(cases: Sequence[Tuple[npt.ArrayLike, npt.ArrayLike]], unit: str = "N",
                   quantity: str = "force", source: Optional[str] = None,
                   path: Optional[str] = None, title: Optional[str] = None,
                   show_cases: bool = True) -> Figure:
    """Force time histories of many cases with their envelope (DCLDYN Fig. 6): every case in
    light grey, the min/max envelope and the median on a common time grid. ``cases`` is a list
    of (time [s], value) pairs."""
    grid, vals = _common_grid(cases)
    fig, ax = plt.subplots(figsize=(7.2, 4.2))
    if show_cases:
        for t, y in cases:
            ax.plot(t, y, color="0.7", lw=0.5, alpha=0.6)
    with np.errstate(all="ignore"):
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            lo, hi = np.nanmin(vals, axis=0), np.nanmax(vals, axis=0)
            med = np.nanmedian(vals, axis=0)
    ax.fill_between(grid, lo, hi, color="C0", alpha=0.15, label="envelope (min–max)")
    ax.plot(grid, hi, color="C0", lw=1.4)
    ax.plot(grid, lo, color="C0", lw=1.4)
    ax.plot(grid, med, color="C1", lw=1.4, label="median")
    peak = np.nanmax(hi)
    ax.set_title(f"{len(cases)} cases; peak {peak:.4g} {unit}", fontsize=9)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"{quantity} [{unit}]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return _finish(fig, source, path, title or "Force time histories")


def sigma_margin(values: npt.ArrayLike, limit: float, kind: str = "max",
                 percentile: Optional[float] = None) -> float:
    """Standard deviations between the relevant percentile of ``values`` and a requirement
    limit, positive when the requirement is met (Dragonfly Figs. 15-17; the same definition
    as the campaign's summary.json): for an upper limit ``(limit - P_p) / σ``, for a lower
    limit ``(P_p - limit) / σ``. ``percentile`` defaults to 99 for an upper limit and 1 for a
    lower one (100 = the maximum, 0 = the minimum)."""
    if percentile is None:
        percentile = 99.0 if kind == "max" else 1.0
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    s = np.std(v, ddof=1) if v.size > 1 else float("nan")
    p = np.percentile(v, percentile)
    return (limit - p) / s if kind == "max" else (p - limit) / s


def violin(metrics, label: str, unit: str = "", requirement: Optional[float] = None,
           kind: str = "max", percentile: Optional[float] = None,
           source: Optional[str] = None, path: Optional[str] = None,
           title: Optional[str] = None) -> Figure:
    """Violin per scenario for one metric with the requirement line (red) and, above each
    violin, the σ margin of the percentile to the requirement (Dragonfly Figs. 15-17).
    ``metrics`` is a dict scenario → values (or one array); ``kind`` "max" for an upper
    limit, "min" for a lower one; ``percentile`` the requirement's (default 99 / 1)."""
    if percentile is None:
        percentile = 99.0 if kind == "max" else 1.0
    if not isinstance(metrics, dict):
        metrics = {"": metrics}
    names = list(metrics)
    data = [np.asarray(metrics[n], float)[np.isfinite(np.asarray(metrics[n], float))]
            for n in names]
    fig, ax = plt.subplots(figsize=(max(5.2, 1.8 * len(names) + 2.0), 4.4))
    pos = np.arange(1, len(names) + 1)
    parts = ax.violinplot([d if d.size else [np.nan] for d in data], positions=pos,
                          showmeans=False, showmedians=True, showextrema=True)
    for b in parts["bodies"]:
        b.set_alpha(0.45)
    for p, d in zip(pos, data):
        if d.size:
            q = np.percentile(d, percentile)
            ax.plot([p - 0.2, p + 0.2], [q, q], color="k", lw=1.2)
    if requirement is not None:
        ax.axhline(requirement, color="red", lw=1.5,
                   label=f"requirement {'≤' if kind == 'max' else '≥'} {requirement:g} {unit}")
        for p, d in zip(pos, data):
            if d.size > 1:
                m = sigma_margin(d, requirement, kind, percentile)
                ax.text(p, 1.01, f"{m:+.2f}σ", transform=ax.get_xaxis_transform(),
                        ha="center", va="bottom", fontsize=8,
                        color="green" if m >= 0 else "red")
        ax.legend(fontsize=7, loc="lower right")
    ax.set_xticks(pos)
    ax.set_xticklabels([n or label for n in names], fontsize=8)
    ax.set_ylabel(f"{label} [{unit or '-'}]")
    ax.grid(alpha=0.3, axis="y")
    pct = f"P{percentile:g}"
    return _finish(fig, source, path, title or f"{label}: {pct} (black), σ margin on top")


def confidence_ellipse(x: npt.ArrayLike, y: npt.ArrayLike, confidence: float = 0.95
                       ) -> Tuple[Tuple[float, float], float, float, float]:
    """(center, semi-major, semi-minor, clock angle [deg from +y toward +x]) of the
    ``confidence`` ellipse of normal points: semi-axes sqrt(-2 ln(1-p) λ_i) of the sample
    covariance (the χ² quantile with 2 degrees of freedom is exactly -2 ln(1-p))."""
    xa, ya = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(xa) & np.isfinite(ya)
    xa, ya = xa[ok], ya[ok]
    c = np.cov(np.vstack([xa, ya]))
    lam, vec = np.linalg.eigh(c)
    k = -2.0 * math.log(1.0 - confidence)
    a, b = math.sqrt(k * max(lam[1], 0.0)), math.sqrt(k * max(lam[0], 0.0))
    vx, vy = vec[0, 1], vec[1, 1]
    clock = math.degrees(math.atan2(vx, vy)) % 180.0
    return (float(xa.mean()), float(ya.mean())), a, b, clock


def _in_region(x, y, box):
    box = np.asarray(box, float)
    if box.shape == (4,):
        x0, x1, y0, y1 = box
        return (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)
    from matplotlib.path import Path

    return Path(box).contains_points(np.column_stack([x, y]))


def footprint(points, unit: str = "km", target=None, confidence: float = 0.95,
              xlabel: str = "east", ylabel: str = "north", source: Optional[str] = None,
              path: Optional[str] = None, title: Optional[str] = None) -> Figure:
    """Footprint scatter with the confidence ellipse per scenario and the target box or polygon
    (Dragonfly Fig. 18). ``points`` is a dict scenario → (x, y) (or one (x, y) pair) in a
    local frame; ``target`` is (xmin, xmax, ymin, ymax) or an (N, 2) polygon. The legend gives
    full major and minor axes (2a, 2b), the clock angle and the percent inside the target."""
    if not isinstance(points, dict):
        points = {"": points}
    fig, ax = plt.subplots(figsize=(6.6, 6.0))
    if target is not None:
        tb = np.asarray(target, float)
        if tb.shape == (4,):
            ax.add_patch(Rectangle((tb[0], tb[2]), tb[1] - tb[0], tb[3] - tb[2], fill=False,
                                   ec="k", lw=1.6, label="target box"))
        else:
            ax.add_patch(Polygon(tb, closed=True, fill=False, ec="k", lw=1.6, label="target"))
    for i, (name, (x, y)) in enumerate(points.items()):
        x, y = np.asarray(x, float), np.asarray(y, float)
        color = f"C{i % 10}"
        ax.plot(x, y, ".", ms=3, color=color, alpha=0.5)
        (cx, cy), a, b, clock = confidence_ellipse(x, y, confidence)
        text = (f"{name + ': ' if name else ''}{confidence * 100:g}% ellipse 2a={2 * a:.3g}, "
                f"2b={2 * b:.3g} {unit}, clock {clock:.1f}°")
        if target is not None:
            ok = np.isfinite(x) & np.isfinite(y)
            text += f", {100.0 * np.mean(_in_region(x[ok], y[ok], target)):.1f}% in target"
        ax.add_patch(Ellipse((cx, cy), 2 * a, 2 * b, angle=90.0 - clock, fill=False, ec=color,
                             lw=1.6, label=text))
    ax.set_xlabel(f"{xlabel} [{unit}]")
    ax.set_ylabel(f"{ylabel} [{unit}]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    return _finish(fig, source, path, title or "Footprint")


def meatball(x: npt.ArrayLike, y: npt.ArrayLike, radius: float, unit: str = "m",
             target: Tuple[float, float] = (0.0, 0.0), rings: Optional[Sequence[float]] = None,
             xlabel: str = "east", ylabel: str = "north", source: Optional[str] = None,
             path: Optional[str] = None, title: Optional[str] = None) -> Figure:
    """DCLDYN "meat ball" plot (Fig. 3): every landing point drawn as a translucent disk of the
    given radius (so dense regions darken), the target, and range rings about it with the
    percent of points inside each."""
    xa, ya = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(xa) & np.isfinite(ya)
    xa, ya = xa[ok], ya[ok]
    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    for xi, yi in zip(xa, ya):
        ax.add_patch(Circle((xi, yi), radius, color="C0", alpha=0.25, lw=0))
    tx, ty = target
    ax.plot([tx], [ty], "k+", ms=14, mew=2, label="target")
    r = np.hypot(xa - tx, ya - ty)
    if rings is None and r.size:
        rings = [np.percentile(r, 50), np.percentile(r, 95)]
    for k, rr in enumerate(rings or []):
        ax.add_patch(Circle((tx, ty), rr, fill=False, ec="k", ls="--" if k % 2 else "-", lw=1.0,
                            label=f"r = {rr:.3g} {unit}: {100.0 * np.mean(r <= rr):.1f}%"))
    span = max(float(np.max(r)) if r.size else 1.0, max(rings or [0.0])) + radius
    ax.set_xlim(tx - 1.08 * span, tx + 1.08 * span)
    ax.set_ylim(ty - 1.08 * span, ty + 1.08 * span)
    ax.set_aspect("equal")
    ax.set_xlabel(f"{xlabel} [{unit}]")
    ax.set_ylabel(f"{ylabel} [{unit}]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper right")
    return _finish(fig, source, path,
                   title or f"Landing points ({xa.size} cases, disks of radius {radius:g} {unit})")


def running_mean_ci(values: npt.ArrayLike, confidence: float = 0.95
                    ) -> Tuple[npt.NDArray[np.int_], npt.NDArray[np.float64],
                               npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """(n, mean, lower, upper): running mean of the first n values and its normal-theory
    confidence interval mean ± z s/√n, n = 2..N."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    n = np.arange(1, v.size + 1)
    mean = np.cumsum(v) / n
    sq = np.cumsum(v * v)
    with np.errstate(invalid="ignore", divide="ignore"):
        var = np.maximum(sq - n * mean * mean, 0.0) / np.maximum(n - 1, 1)
    from statistics import NormalDist

    z = NormalDist().inv_cdf(0.5 + confidence / 2.0)
    half = z * np.sqrt(var / n)
    return n[1:], mean[1:], (mean - half)[1:], (mean + half)[1:]


def convergence(n: npt.ArrayLike, mean: npt.ArrayLike, lower: npt.ArrayLike,
                upper: npt.ArrayLike, label: str, unit: str = "",
                source: Optional[str] = None, path: Optional[str] = None,
                title: Optional[str] = None) -> Figure:
    """Mean and its confidence interval against the number of samples (Dragonfly Fig. 14)."""
    fig, ax = plt.subplots(figsize=(6.8, 3.8))
    na = np.asarray(n, float)
    ax.fill_between(na, lower, upper, color="C0", alpha=0.25, label="95% CI of the mean")
    ax.plot(na, mean, color="C0", lw=1.4, label="mean")
    ax.set_xscale("log")
    ax.set_xlabel("number of samples")
    ax.set_ylabel(f"{label} [{unit or '-'}]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return _finish(fig, source, path, title or f"Convergence of {label}")


def sensitivity(groups: Mapping, label: str, unit: str = "", source: Optional[str] = None,
                path: Optional[str] = None, title: Optional[str] = None) -> Figure:
    """Sensitivity bars by dispersion group (Dragonfly Figs. 19-20). ``groups`` is a dict
    group → value, or method → {group → value} for side-by-side bars (one-at-a-time and
    regression estimates, say)."""
    if groups and not isinstance(next(iter(groups.values())), dict):
        groups = {"": groups}
    methods = list(groups)
    names = []
    for m in methods:
        for g in groups[m]:
            if g not in names:
                names.append(g)
    fig, ax = plt.subplots(figsize=(7.0, 0.45 * len(names) * max(1, len(methods)) + 1.6))
    h = 0.8 / max(1, len(methods))
    y = np.arange(len(names))
    for i, m in enumerate(methods):
        vals = [groups[m].get(g, np.nan) for g in names]
        ax.barh(y + (i - (len(methods) - 1) / 2) * h, vals, height=h, label=m or None,
                color=f"C{i}")
    ax.set_yticks(y)
    ax.set_yticklabels(names, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel(f"{label} [{unit or '-'}]")
    ax.grid(alpha=0.3, axis="x")
    if len(methods) > 1 or methods[0]:
        ax.legend(fontsize=8)
    return _finish(fig, source, path, title or f"Sensitivity of {label} by dispersion group")


def footprint_through_time(rows: Sequence[Mapping], source: Optional[str] = None,
                           path: Optional[str] = None, title: Optional[str] = None) -> Figure:
    """The footprint through time (Dragonfly Figs. 19-20): the 95 % ellipse's semi-axes, and
    the first-order share of the variance along its major and minor axes by dispersion group,
    against time. ``rows`` is summary.json's ``footprint_through_time.rows`` (null → gap)."""
    def series(key, sub=None):
        out = []
        for r in rows:
            v = r.get(key)
            if sub is not None:
                v = (v or {}).get(sub)
            out.append(float("nan") if v is None else float(v))
        return np.asarray(out)

    t = series("time_s")
    groups: List[str] = []
    for r in rows:
        for g in (r.get("first_order_major") or {}):
            if g not in groups:
                groups.append(g)
    fig, axes = plt.subplots(3, 1, figsize=(7.0, 8.2), sharex=True)
    axes[0].plot(t, series("semi_major_m") / 1000.0, "-o", ms=3, label="semi-major")
    axes[0].plot(t, series("semi_minor_m") / 1000.0, "-o", ms=3, label="semi-minor")
    axes[0].set_ylabel("95 % ellipse [km]")
    axes[0].legend(fontsize=8)
    for ax, key, name in ((axes[1], "first_order_major", "major"),
                          (axes[2], "first_order_minor", "minor")):
        for i, g in enumerate(groups):
            ax.plot(t, series(key, g), "-o", ms=3, color=f"C{i % 10}", label=g)
        ax.set_ylabel(f"{name}-axis share (Σ ε²) [-]")
        ax.set_ylim(-0.02, 1.05)
    axes[1].legend(fontsize=7, ncol=2)
    axes[2].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
    return _finish(fig, source, path, title or "Footprint through time")


# ------------------------------------------------------------------- design-review run figures
# Used by decel.report for a run folder: events drawn once per axes (nearby events merged into
# one label), one figure per body, one per deployment window, one per reference data set.

#: Standard gravity [m/s²] (CGPM 1901): load factors are sensed acceleration / G0.
G0 = 9.80665


def early_window(event_times: Sequence[float], t_start: float, t_end: float,
                 gap_factor: float = 5.0, pad_fraction: float = 0.1,
                 max_fraction: float = 0.25) -> Optional[Tuple[float, float]]:
    """The early phase of a run, (t_start, t1), or None when it needs no panel of its own.

    The events (without the terminal one) are taken in time order, starting with the first;
    the phase grows while the next event follows within ``gap_factor`` times the phase's length
    (measured from ``t_start``, at least 1 % of the run). ``t1`` is the last event of the phase
    plus ``pad_fraction`` of the phase's length; None if ``t1`` is beyond ``max_fraction`` of
    the run (a linear axis over the whole run then shows the sequence well enough)."""
    duration = float(t_end) - float(t_start)
    ts = sorted(float(t) for t in event_times if t_start <= float(t) < t_end)
    if not ts or duration <= 0.0:
        return None
    floor = 0.01 * duration
    end = ts[0]
    for t in ts[1:]:
        if t - end > gap_factor * max(end - t_start, floor):
            break
        end = t
    t1 = end + pad_fraction * max(end - t_start, floor)
    if t1 - t_start > max_fraction * duration:
        return None
    return float(t_start), float(t1)


def event_clusters(events: Sequence[Tuple[str, float, bool]], t0: float, t1: float,
                   min_separation: float) -> List[Tuple[float, float, List[str], bool]]:
    """Events (name, time, implicit) inside [t0, t1] grouped when consecutive ones are closer
    than ``min_separation``: (first time, last time, names, all implicit) per group."""
    inside = sorted((float(t), n, bool(imp)) for n, t, imp in events if t0 <= float(t) <= t1)
    groups: List[Tuple[float, float, List[str], bool]] = []
    for t, n, imp in inside:
        if groups and t - groups[-1][1] < min_separation:
            a, _, names, all_imp = groups[-1]
            groups[-1] = (a, t, names + [n], all_imp and imp)
        else:
            groups.append((t, t, [n], imp))
    return groups


def _cluster_label(names: List[str], first: float, last: float) -> str:
    if len(names) == 1:
        return names[0]
    if len(names) == 2:
        return f"{names[0]}, {names[1]}"
    return f"{len(names)} events {first:.4g}–{last:.4g} s"


def draw_events(ax, events: Sequence[Tuple[str, float, bool]], label: bool = True) -> int:
    """Vertical lines at the events inside the axes' time range, each drawn once; events closer
    than 3 % of the range share one label. The deck's own events are dark, the implicit ones
    (parachute line stretch, full open, ground impact) light. Returns the number of labels."""
    t0, t1 = ax.get_xlim()
    groups = event_clusters(events, t0, t1, 0.03 * (t1 - t0))
    for first, last, names, implicit in groups:
        color = "0.62" if implicit else "0.2"
        for n, t, imp in events:
            if first <= float(t) <= last:
                ax.axvline(float(t), color="0.65" if imp else "0.3", lw=0.7,
                           ls=":" if imp else "--", zorder=1)
        if label:
            left = first - t0 < 0.03 * (t1 - t0)  # no room left of the line: write right of it
            ax.text(first, 0.985, (" " if left else "") + _cluster_label(names, first, last) +
                    ("" if left else " "), transform=ax.get_xaxis_transform(), fontsize=6.5,
                    color=color, va="top", ha="left" if left else "right", rotation=90,
                    clip_on=True)
    return len(groups) if label else 0


def _finite_span(t, y):
    ok = np.isfinite(y)
    return (float(t[ok][0]), float(t[ok][-1]), int(ok.sum())) if ok.any() else None


def body_rows(hist, body: str) -> List[str]:
    """The panel rows a body has data for, in order: altitude, speed, mach_qbar, load_factor,
    attitude."""
    def has(q):
        c = f"{body}.{q}"
        return c in hist and np.isfinite(hist[c]).sum() >= 2

    rows = []
    if has("altitude_m"):
        rows.append("altitude")
    if has("speed_m_s") or has("airspeed_m_s"):
        rows.append("speed")
    if has("mach") or has("qbar_Pa"):
        rows.append("mach_qbar")
    if has("sensed_accel_m_s2"):
        rows.append("load_factor")
    if has("alpha_total_deg") or has("nadir_deg"):
        rows.append("attitude")
    return rows


def body_panels(hist, body: str, columns: Sequence[Tuple[str, float, float]],
                events: Sequence[Tuple[str, float, bool]] = (),
                references: Sequence[dict] = (), source: Optional[str] = None,
                path: Optional[str] = None, title: Optional[str] = None) -> Figure:
    """One body's flight: a row per quantity (altitude, speed and airspeed, Mach with the
    dynamic pressure on a second axis, load factor = sensed acceleration / G0, total angle of
    attack and nadir angle) and a column per time window (``columns``: (title, t0, t1), e.g.
    the whole flight and its early phase). Events are drawn once per axes and labelled on the
    top row; legends list only the lines of their panel. ``references`` are dicts with keys
    ``label``, ``row`` (a row name), ``x`` [s], ``y`` (in the row's plotted unit)."""
    rows = body_rows(hist, body)
    ncol = max(1, len(columns))
    fig, axes = plt.subplots(len(rows), ncol, figsize=(5.6 * ncol, 1.95 * len(rows) + 0.7),
                             squeeze=False)
    t = hist.time

    def col(q):
        c = f"{body}.{q}"
        return hist[c] if c in hist else None

    for j, (ctitle, t0, t1) in enumerate(columns):
        sel = (t >= t0 - 1e-9) & (t <= t1 + 1e-9)
        ts = t[sel]
        for i, row in enumerate(rows):
            ax = axes[i][j]
            handles = []
            if row == "altitude":
                handles += ax.plot(ts, col("altitude_m")[sel] / 1000.0, lw=1.3, color="C0",
                                   label="altitude")
                ax.set_ylabel("altitude [km]")
            elif row == "speed":
                for q, ls, lab in (("speed_m_s", "-", "speed (planet-relative)"),
                                   ("airspeed_m_s", "--", "airspeed")):
                    y = col(q)
                    if y is not None and np.isfinite(y[sel]).any():
                        handles += ax.plot(ts, y[sel], lw=1.2, ls=ls, label=lab)
                ax.set_ylabel("speed [m/s]")
            elif row == "mach_qbar":
                m, q = col("mach"), col("qbar_Pa")
                if m is not None and np.isfinite(m[sel]).any():
                    handles += ax.plot(ts, m[sel], lw=1.2, color="C2", label="Mach")
                ax.set_ylabel("Mach [-]")
                if q is not None and np.isfinite(q[sel]).any():
                    ax2 = ax.twinx()
                    handles += ax2.plot(ts, q[sel], lw=1.0, color="C3", label="q (right)")
                    ax2.set_ylabel("q [Pa]", fontsize=8)
                    ax2.tick_params(labelsize=7)
            elif row == "load_factor":
                handles += ax.plot(ts, col("sensed_accel_m_s2")[sel] / G0, lw=1.1, color="C4",
                                   label="sensed accel. / g₀")
                ax.set_ylabel("load factor [g₀]")
            elif row == "attitude":
                for q, lab in (("alpha_total_deg", "total angle of attack"),
                               ("nadir_deg", "nadir angle")):
                    y = col(q)
                    if y is not None and np.isfinite(y[sel]).any():
                        handles += ax.plot(ts, y[sel], lw=1.0, label=lab)
                ax.set_ylabel("angle [deg]")
            for ref in references:
                if ref.get("row") == row:
                    rx, ry = np.asarray(ref["x"], float), np.asarray(ref["y"], float)
                    k = (rx >= t0) & (rx <= t1)
                    if k.any():
                        handles += ax.plot(rx[k], ry[k], color="k", lw=2.4, alpha=0.35,
                                           label=ref.get("label", "reference"), zorder=0)
            ax.set_xlim(t0, t1)
            ax.grid(alpha=0.3)
            ax.tick_params(labelsize=7)
            draw_events(ax, events, label=(i == 0))
            if len(handles) > 1 or any(r.get("row") == row for r in references):
                ax.legend(handles=handles, fontsize=6.5, loc="best")
            if i == 0:
                ax.set_title(ctitle, fontsize=9)
            if i == len(rows) - 1:
                ax.set_xlabel("time [s]")
    return _finish_fixed(fig, _source_of(hist, source), path, title or body, bottom=0.55)


def deployment_window(hist, parachute: str, t0: float, t1: float,
                      force_columns: Sequence[str],
                      events: Sequence[Tuple[str, float, bool]] = (),
                      markers: Sequence[Tuple[str, Optional[float], Optional[float]]] = (),
                      drag_area_column: Optional[str] = None,
                      qbar_column: Optional[str] = None, source: Optional[str] = None,
                      path: Optional[str] = None, title: Optional[str] = None) -> Figure:
    """One parachute's deployment, zoomed on [t0, t1]: the connector forces (riser thick, bridle
    legs thin) with the load metrics as markers (``markers``: (label, time, force), a marker
    with a None time or force not drawn; the metrics are taken at every integrator step, the
    lines only at history rows), and below the canopy's drag area with the vehicle's dynamic
    pressure on a second axis."""
    t = hist.time
    sel = (t >= t0 - 1e-9) & (t <= t1 + 1e-9)
    lower = (drag_area_column and drag_area_column in hist) or \
            (qbar_column and qbar_column in hist)
    fig, axes = plt.subplots(2 if lower else 1, 1, figsize=(7.4, 4.9 if lower else 2.9),
                             sharex=True, squeeze=False)
    ax = axes[0, 0]
    fmax = max([float(np.nanmax(np.abs(hist[c][sel]))) for c in force_columns
                if np.isfinite(hist[c][sel]).any()] +
               [abs(f) for _, _, f in markers if f is not None] + [0.0])
    kilo = fmax >= 5000.0
    fs = 1e-3 if kilo else 1.0
    for k, c in enumerate(force_columns):
        riser = "riser" in c or k == 0
        ax.plot(t[sel], hist[c][sel] * fs, lw=1.5 if riser else 0.8,
                alpha=1.0 if riser else 0.8, label=split_column(c)[0] or c,
                marker="." if sel.sum() < 40 else None, ms=3)
    for k, (lab, tm, f) in enumerate(markers):
        if tm is not None and f is not None and t0 <= tm <= t1:
            ax.plot([tm], [f * fs], "v^sD"[k % 4], ms=7, mfc="none", mew=1.4,
                    color=f"C{(k + 5) % 10}", label=f"{lab} {f:.4g} N at {tm:.4g} s")
    ax.set_ylabel("force [kN]" if kilo else "force [N]")
    ax.set_xlim(t0, t1)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6.5, loc="upper right")
    if lower:
        ax = axes[1, 0]
        handles = []
        if drag_area_column and drag_area_column in hist:
            handles += ax.plot(t[sel], hist[drag_area_column][sel], color="C1", lw=1.3,
                               label="drag area")
            ax.set_ylabel("drag area [m²]")
        if qbar_column and qbar_column in hist:
            ax2 = ax.twinx() if handles else ax
            handles += ax2.plot(t[sel], hist[qbar_column][sel], color="C3", lw=1.0,
                                label=f"q of {split_column(qbar_column)[0]}"
                                      + (" (right)" if ax2 is not ax else ""))
            ax2.set_ylabel("q [Pa]")
        ax.set_xlim(t0, t1)
        ax.grid(alpha=0.3)
        ax.legend(handles=handles, fontsize=6.5, loc="upper right")
    for i, a in enumerate(axes[:, 0]):
        draw_events(a, events, label=(i == 0))
    axes[-1, 0].set_xlabel("time [s]")
    return _finish_fixed(fig, _source_of(hist, source), path,
                         title or f"{parachute}: deployment {t0:.4g}–{t1:.4g} s", bottom=0.6,
                         hspace=0.15)


def reference_comparison(x_run, y_run, x_ref, y_ref, xlabel: str, ylabel: str,
                         label: str = "reference", run_label: str = "run",
                         diff_label: str = "run − reference",
                         events: Sequence[Tuple[str, float, bool]] = (),
                         source: Optional[str] = None, path: Optional[str] = None,
                         title: Optional[str] = None) -> Figure:
    """A run's curve with reference data over it, and below the difference run − reference at
    the reference's abscissae (the run interpolated linearly; points outside the run's range
    are left out)."""
    x_run, y_run = np.asarray(x_run, float), np.asarray(y_run, float)
    x_ref, y_ref = np.asarray(x_ref, float), np.asarray(y_ref, float)
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(7.4, 5.2), sharex=True,
                                 gridspec_kw={"height_ratios": [2.2, 1]})
    ax.plot(x_ref, y_ref, "k.", ms=2.2, label=f"{label} ({x_ref.size} points)")
    ax.plot(x_run, y_run, color="C0", lw=1.4, label=run_label)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    d = reference_difference(x_run, y_run, x_ref, y_ref)
    bx.plot(x_ref, d, color="C3", lw=1.0)
    bx.axhline(0.0, color="0.5", lw=0.8)
    bx.set_ylabel(diff_label)
    bx.set_xlabel(xlabel)
    bx.grid(alpha=0.3)
    for a in (ax, bx):
        draw_events(a, events, label=(a is ax))
    return _finish(fig, source, path, title)


def reference_difference(x_run, y_run, x_ref, y_ref) -> npt.NDArray[np.float64]:
    """run − reference at each reference abscissa: the run's finite samples (sorted by x)
    interpolated linearly; NaN outside the run's range."""
    x_run, y_run = np.asarray(x_run, float), np.asarray(y_run, float)
    x_ref, y_ref = np.asarray(x_ref, float), np.asarray(y_ref, float)
    ok = np.isfinite(x_run) & np.isfinite(y_run)
    xs, ys = x_run[ok], y_run[ok]
    order = np.argsort(xs, kind="stable")
    xs, ys = xs[order], ys[order]
    out = np.full(x_ref.shape, np.nan)
    if xs.size >= 2:
        inside = (x_ref >= xs[0]) & (x_ref <= xs[-1])
        out[inside] = np.interp(x_ref[inside], xs, ys) - y_ref[inside]
    return out
