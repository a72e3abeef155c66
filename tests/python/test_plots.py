"""Every plot function draws a non-blank image; geometry helpers against known answers."""
import math

import matplotlib.image as mpimg
import numpy as np
import pytest

import decel
from decel import plots


def _nonblank(fig, path):
    fig.savefig(path, dpi=60)
    img = mpimg.imread(path)
    assert img.ndim == 3 and img.shape[0] > 100 and img.shape[1] > 100
    gray = img[..., :3].mean(axis=2)
    assert gray.var() > 1e-3, "image is blank"
    # Something besides the white background covers a fair share of the pixels.
    assert (gray < 0.9).mean() > 0.01
    return img


def _synthetic_huygens():
    """Three suspension lines oscillating after a snatch, a pull angle and slack flags."""
    t = np.linspace(0.0, 20.0, 2001)
    cols = ["time_s"]
    data = [t]
    for k in range(3):
        f = 4000.0 * np.exp(-0.4 * t) * (1 + np.sin(6.0 * t + k)) + 900.0
        cols += [f"line{k}.force_N", f"line{k}.slack"]
        data += [f, (f < 1200.0).astype(float)]
    cols += ["probe.pull_angle_deg", "probe.nadir_angle_deg"]
    data += [8.0 * np.exp(-0.3 * t) * np.abs(np.sin(2 * t)), 3 + np.sin(0.5 * t)]
    h = decel.History(cols, np.column_stack(data), source="synthetic")
    h.events = [decel.Event("main_deploy", 2.0, "time reaches 2 s")]
    return h


def test_history_and_altitude_velocity(first_drop, tmp_path):
    _nonblank(plots.history(first_drop), tmp_path / "h.png")
    _nonblank(plots.history(first_drop, quantities=["alpha_deg", "mass_kg"]), tmp_path / "a.png")
    _nonblank(plots.altitude_velocity(first_drop, "probe"), tmp_path / "av.png")
    fig = plots.history(first_drop)
    assert fig.axes[0].get_ylabel() == "altitude [m]"
    assert fig.axes[-1].get_xlabel() == "time [s]"
    texts = [t.get_text() for t in fig.texts]
    assert any("Decel" in s and "first_drop" in s for s in texts)  # footer names the source


def test_huygens_figures_on_synthetic_columns(tmp_path):
    h = _synthetic_huygens()
    fig = plots.line_forces(h, {"main": ["line0.force_N", "line1.force_N", "line2.force_N"]})
    assert fig.axes[0].get_ylabel() == "force [N]"
    _nonblank(fig, tmp_path / "f.png")
    fig = plots.pull_angle(h, "probe.pull_angle_deg", limit=10.0)
    assert fig.axes[0].get_ylabel() == "pull angle [deg]"
    _nonblank(fig, tmp_path / "p.png")
    _nonblank(plots.slack_flags(h, ["line0.slack", "line1.slack", "line2.slack"]),
              tmp_path / "s.png")
    _nonblank(plots.nadir_angle({"simple": h, "multi-body": h}, "probe.nadir_angle_deg"),
              tmp_path / "n.png")


def test_force_envelope(tmp_path):
    rng = np.random.default_rng(1)
    cases = []
    for _ in range(40):
        t = np.linspace(0, 10 + rng.uniform(0, 2), 300)
        cases.append((t, 5e3 * np.exp(-((t - 3 - rng.normal(0, 0.3)) ** 2)) * rng.uniform(.8, 1.2)))
    fig = plots.force_envelope(cases, unit="N", quantity="riser force")
    assert fig.axes[0].get_ylabel() == "riser force [N]"
    _nonblank(fig, tmp_path / "e.png")
    # The envelope's maximum is the largest sample of all cases (to the grid resolution).
    grid, vals = plots._common_grid(cases)
    assert np.nanmax(vals) == pytest.approx(max(c[1].max() for c in cases), rel=0.01)


def test_sigma_margin_known_answer():
    # For a normal sample the P99 sits 2.326 sigma above the mean: a limit at mean + 3 sigma
    # leaves 0.674 sigma of margin.
    rng = np.random.default_rng(7)
    v = rng.normal(10.0, 2.0, 200000)
    assert plots.sigma_margin(v, 16.0, "max") == pytest.approx(3.0 - 2.3263, abs=0.02)
    assert plots.sigma_margin(v, 4.0, "min") == pytest.approx(3.0 - 2.3263, abs=0.02)


def test_campaign_figures(tmp_path):
    rng = np.random.default_rng(3)
    loads = {"CBE primary": rng.normal(9, 0.5, 500), "MPV backup": rng.normal(10, 0.6, 500)}
    fig = plots.violin(loads, "peak entry load", "g", requirement=12.0, kind="max")
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert len(texts) == 2 and all(s.endswith("σ") for s in texts)
    _nonblank(fig, tmp_path / "v.png")
    x, y = rng.normal(0, 3, 800), rng.normal(0, 1, 800)
    _nonblank(plots.footprint({"A": (x, y)}, unit="km", target=(-8, 8, -4, 4)), tmp_path / "fp.png")
    _nonblank(plots.meatball(x * 100, y * 100, radius=20.0), tmp_path / "mb.png")
    n, m, lo, hi = plots.running_mean_ci(loads["CBE primary"])
    assert n[-1] == 500 and lo[-1] < m[-1] < hi[-1]
    assert hi[-1] - lo[-1] == pytest.approx(2 * 1.96 * np.std(loads["CBE primary"], ddof=1)
                                            / math.sqrt(500), rel=1e-3)
    _nonblank(plots.convergence(n, m, lo, hi, "peak entry load", "g"), tmp_path / "c.png")
    _nonblank(plots.sensitivity({"one at a time": {"atmosphere": 2.0, "aero": 0.5},
                                 "regression": {"atmosphere": 1.8, "aero": 0.7}},
                                "major axis", "km"), tmp_path / "sb.png")


def test_confidence_ellipse_known_answer():
    # Independent normals with sigma 3 (east) and 1 (north): 95 % semi-axes sqrt(5.991)*sigma,
    # major axis along east = clock angle 90 deg; about 95 % of points fall inside.
    rng = np.random.default_rng(11)
    x, y = rng.normal(0, 3, 100000), rng.normal(0, 1, 100000)
    (cx, cy), a, b, clock = plots.confidence_ellipse(x, y, 0.95)
    assert a == pytest.approx(math.sqrt(5.991) * 3, rel=0.01)
    assert b == pytest.approx(math.sqrt(5.991) * 1, rel=0.01)
    assert clock == pytest.approx(90.0, abs=1.0)
    inside = (x / a) ** 2 + (y / b) ** 2 <= 1.0
    assert inside.mean() == pytest.approx(0.95, abs=0.005)


def test_units_from_suffixes():
    assert decel.split_column("probe.v_north_m_s") == ("probe", "v_north", "m_s")
    assert decel.split_column("probe.mach") == ("probe", "mach", "")
    assert decel.split_column("riser.slack") == ("riser", "slack", "")
    assert decel.axis_label("probe.speed_of_sound_m_s") == "speed of sound [m/s]"
    assert decel.axis_label("probe.gravity_m_s2") == "gravity [m/s²]"


def test_early_window_takes_the_first_event_sequence():
    # The Huygens sequence: T0 mortar to front-shield release within 32.5 s, then nothing
    # until the stabiliser at 900 s, touchdown at 8790 s (terminal event left out).
    ts = [0.0, 0.2, 1.4, 2.5, 3.17, 4.93, 32.5, 900.0, 900.53, 903.4]
    t0, t1 = plots.early_window(ts, 0.0, 8790.0)
    assert t0 == 0.0 and 32.5 < t1 < 900.0
    # Two events spread over the run: a linear axis is enough.
    assert plots.early_window([113.7], 0.0, 251.2) is None
    assert plots.early_window([], 0.0, 100.0) is None
    # The sequence ends at the first gap longer than 5x the time elapsed (floor 1 % of the run).
    t0, t1 = plots.early_window([0.0, 20.0, 500.0], 0.0, 1000.0)
    assert 20.0 < t1 < 500.0


def test_event_clusters_merge_close_events_only():
    ev = [("a", 0.0, False), ("a.line_stretch", 0.2, True), ("b", 5.0, False),
          ("c", 50.0, True), ("late", 200.0, False)]
    groups = plots.event_clusters(ev, 0.0, 100.0, 1.0)
    assert [g[2] for g in groups] == [["a", "a.line_stretch"], ["b"], ["c"]]
    assert [g[3] for g in groups] == [False, False, True]  # all-implicit only for c


def test_reference_difference_of_a_shifted_line():
    x = np.linspace(0.0, 10.0, 11)
    xr = np.array([-1.0, 0.5, 2.25, 9.9, 12.0])
    d = plots.reference_difference(x, 3.0 * x + 1.0, xr, 3.0 * xr - 0.5)
    assert np.isnan(d[0]) and np.isnan(d[-1])  # outside the run
    assert d[1:-1] == pytest.approx([1.5, 1.5, 1.5], abs=1e-12)


def test_design_review_figures(first_drop, tmp_path):
    events = [("ballast_drop", 113.66, False), ("probe.ground_impact", 251.2, True)]
    fig = plots.body_panels(first_drop, "probe", [("whole flight", 0.0, 251.2),
                                                  ("zoom", 100.0, 130.0)], events=events)
    rows = plots.body_rows(first_drop, "probe")
    assert rows[:2] == ["altitude", "speed"] and "load_factor" in rows
    assert len([a for a in fig.axes if a.get_subplotspec().colspan.start == 1]) >= len(rows)
    # Axes row by row (twin q axes after them): the zoom column's last row keeps its window.
    assert fig.axes[len(rows) * 2 - 1].get_xlim() == (100.0, 130.0)
    # Events labelled on the top row only, each column its own events.
    labels = [[t.get_text().strip() for t in fig.axes[k].texts] for k in (0, 1, 2)]
    assert labels == [["ballast_drop", "probe.ground_impact"], ["ballast_drop"], []]
    _nonblank(fig, tmp_path / "b.png")
    h = _synthetic_huygens()
    fig = plots.deployment_window(h, "main", 1.5, 6.0, ["line0.force_N", "line1.force_N"],
                                  events=[("main_deploy", 2.0, False)],
                                  markers=[("snatch", 2.1, 7000.0)])
    assert fig.axes[0].get_xlim() == (1.5, 6.0)
    assert fig.axes[0].get_ylabel() == "force [kN]"  # 7 kN peak
    _nonblank(fig, tmp_path / "d.png")
