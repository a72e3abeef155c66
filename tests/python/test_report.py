"""`decel report DIR` writes a self-contained HTML report that renders in headless Chromium:
the design-review page of a run (docs/report.md) and the campaign report."""
import csv
import json
import math
import os
import re
import shutil
import subprocess
from html.parser import HTMLParser

import matplotlib.image as mpimg
import numpy as np
import pytest

from conftest import FIRST_DROP, SOURCE_DIR

HUYGENS_SIMPLE = SOURCE_DIR / "examples" / "huygens" / "huygens_simple.yaml"
HASI = SOURCE_DIR / "data" / "titan" / "hasi_atmosphere.csv"

CHROMIUM = "/usr/bin/chromium"


@pytest.fixture(scope="module")
def run_report(tmp_path_factory, decel_binary):
    out = tmp_path_factory.mktemp("run") / "first_drop"
    subprocess.run([decel_binary, "run", str(FIRST_DROP), "-o", str(out), "-q"], check=True)
    p = subprocess.run([decel_binary, "report", str(out)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return out / "report" / "index.html"


def _campaign_folder(path):
    """A small campaign folder in the formats `decel mc` writes (docs/monte_carlo.md):
    cases.csv columns case,seed,status,reason, dispersed inputs, then metrics as
    <name>_<unit>; summary.json metrics keyed by name; requirements; footprint.csv."""
    rng = np.random.default_rng(5)
    n = 60
    path.mkdir(parents=True)
    east, north = rng.normal(0, 3000, n), rng.normal(0, 1000, n)
    with open(path / "cases.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", "seed", "status", "reason", "bodies[0].mass_kg", "peak_qbar_Pa",
                    "impact_time_s", "landing_lat_deg", "landing_lon_deg"])
        for k in range(n):
            st = "failed" if k == 7 else "terminated"
            ok = st != "failed"
            w.writerow([k, 1000 + k, st, "step size collapsed" if not ok else "event",
                        25 + rng.normal(0, 0.5), 2800 + rng.normal(0, 40) if ok else "",
                        250 + rng.normal(0, 5) if ok else "", 34.5 + north[k] / 111e3,
                        -106 + east[k] / 91e3])
    metrics = {"peak_qbar": {"unit": "Pa"}, "impact_time": {"unit": "s"},
               "landing_lat": {"unit": "deg"}, "landing_lon": {"unit": "deg"}}
    (path / "summary.json").write_text(json.dumps({
        "name": "toy_campaign", "cases": n, "runs": n, "seed": 42, "metrics": metrics,
        "requirements": [
            {"metric": "peak_qbar", "requirement": "below: 3200 Pa", "percentile": 99,
             "percentile_value": 2890.0, "limit": 3200.0, "unit": "Pa",
             "percent_meeting": 98.3, "margin_sigma": 7.7, "pass": True},
            {"metric": "impact_time", "requirement": "above: 300 s", "percentile": 1,
             "percentile_value": 240.0, "limit": 300.0, "unit": "s",
             "percent_meeting": 0.0, "margin_sigma": -12.0, "pass": False}],
        "footprint": {"origin": "mean", "origin_latitude_deg": 34.5,
                      "origin_longitude_deg": -106.0, "percent_inside_target": 90.0,
                      "required_percent": 95, "pass": False},
        "regression_sensitivity": {"peak_qbar": {"ok": True, "r_squared": 0.9, "group_share":
                                                 {"mass_properties": 0.7, "atmosphere": 0.2}}},
        "first_order_sensitivity": {"peak_qbar": {"group_share":
                                                  {"mass_properties": 0.65, "atmosphere": None}}},
        "footprint_through_time": {"after": None, "probability": 0.95, "rows": [
            {"time_s": 0, "points": 60, "semi_major_m": 0.0, "semi_minor_m": 0.0,
             "first_order_major": {"atmosphere": None}, "first_order_minor": {"atmosphere": None}},
            {"time_s": 100, "points": 59, "semi_major_m": 7000.0, "semi_minor_m": 2500.0,
             "first_order_major": {"atmosphere": 0.9}, "first_order_minor": {"atmosphere": 0.1}}]}}))
    (path / "manifest.json").write_text(json.dumps({
        "name": "toy_campaign", "deck_file": "/x/examples/monte_carlo/toy.yaml", "seed": 42,
        "decel_version": "0.1.0", "sampling": "monte_carlo",
        "deck": {"monte_carlo": {"footprint": {"box": {"east": ["-10 km", "10 km"],
                                                       "north": ["-5 km", "5 km"]}}}}}))
    with open(path / "convergence.csv", "w") as f:
        f.write("metric,n,mean,ci95_low,ci95_high,std\n")
        for k in (2, 5, 10, 20, 59):
            f.write(f"peak_qbar,{k},2800,{2800 - 80 / k ** 0.5},{2800 + 80 / k ** 0.5},40\n")
    with open(path / "footprint.csv", "w") as f:
        f.write("case_order,east_m,north_m\n")
        for k in range(n):
            f.write(f"{k},{east[k]},{north[k]}\n")
    return path


def _render(html_path, tmp_path, screenshot=True):
    dom = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
                          "--dump-dom", f"file://{html_path}"],
                         capture_output=True, text=True, timeout=120)
    assert dom.returncode == 0
    assert "<img" in dom.stdout
    if not screenshot:
        return dom.stdout
    shot = tmp_path / f"{html_path.parent.parent.name}.png"
    cmd = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr",
           "--v=0", f"--screenshot={shot}", "--window-size=1280,2000",
           f"file://{html_path}"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    console = [l for l in p.stderr.splitlines() if "CONSOLE" in l or "Uncaught" in l]
    assert not console, console
    img = mpimg.imread(shot)
    gray = img[..., :3].mean(axis=2)
    assert gray.var() > 1e-3
    return dom.stdout


def _self_contained(text):
    # Nothing fetched from anywhere: no scripts, no external URLs, images embedded.
    assert "<script" not in text.lower()
    assert not re.search(r'(src|href)="(https?:)?//', text)
    for src in re.findall(r'<img[^>]*src="([^"]+)"', text):
        assert src.startswith("data:image/png;base64,")


class _Tables(HTMLParser):
    """Every <table> of a page as rows of cell texts, keyed by the id of its <section>; the
    section ids in page order; the attributes of every <figure> and <tr>."""

    def __init__(self):
        super().__init__()
        self.sections, self.tables, self.figures = [], {}, []
        self._cell = self._row = self._rows = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "section" and "id" in a:
            self.sections.append(a["id"])
        elif tag == "table":
            self._rows = []
            self.tables.setdefault(self.sections[-1] if self.sections else "", []).append(
                self._rows)
        elif tag == "tr" and self._rows is not None:
            self._row = []
            self._rows.append((a.get("class", ""), self._row))
        elif tag in ("td", "th") and self._row is not None:
            self._cell = []
        elif tag == "figure":
            self.figures.append(a)

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None:
            self._row.append(" ".join("".join(self._cell).split()))
            self._cell = None
        elif tag == "table":
            self._rows = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)


def _parse(text):
    p = _Tables()
    p.feed(text)
    return p


def _events_csv(folder):
    with open(folder / "events.csv", newline="") as f:
        return list(csv.DictReader(f))


def _history_rows(folder, columns):
    with open(folder / "history.csv", newline="") as f:
        rd = csv.DictReader(f)
        return [{c: float(row[c]) if row[c] else math.nan for c in columns} for row in rd]


@pytest.fixture(scope="module")
def huygens_report(tmp_path_factory, decel_binary):
    """The simple-model Huygens descent (its deck includes huygens.yaml, which names the HASI
    descent profile under report: reference) and its report."""
    out = tmp_path_factory.mktemp("huygens") / "huygens_simple"
    subprocess.run([decel_binary, "run", str(HUYGENS_SIMPLE), "-o", str(out), "-q"], check=True)
    p = subprocess.run([decel_binary, "report", str(out)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return out, out / "report" / "index.html"


def test_run_report_content(run_report):
    text = run_report.read_text()
    _self_contained(text)
    assert "Decel run report — first_drop" in text
    assert "first_drop.yaml" in text and "Decel: 0.1.0" in text
    assert "terminated" in text
    page = _parse(text)
    # The review order: the sequence of events and the loads first, the figures after.
    assert page.sections[:2] == ["timeline", "loads"]
    assert page.sections.index("landing") < page.sections.index("bodies")
    folder = run_report.parent.parent
    events = _events_csv(folder)
    (timeline,) = page.tables["timeline"]
    head, rows = timeline[0][1], timeline[1:]
    assert [r[1][1].split(" ")[0] for r in rows] == [e["name"] for e in events]
    # ballast_drop is the deck's; the ground impact is implicit (lighter style).
    assert [cls for cls, _ in rows] == ["", "implicit"]
    # The ground impact is located to a fraction of a millimetre either side of 0 m: 0.0.
    assert rows[-1][1][head.index("probe altitude [m]")] == "0.0"
    hist = _history_rows(folder, ["time_s", "probe.altitude_m", "probe.speed_m_s"])
    for (cls, cells), e in zip(rows, events):
        row = min(hist, key=lambda h: abs(h["time_s"] - float(e["time_s"])))
        assert row["time_s"] == pytest.approx(float(e["time_s"]), abs=1e-9)  # a row per event
        assert float(cells[head.index("probe altitude [m]")]) == pytest.approx(
            row["probe.altitude_m"], abs=0.051)
        assert float(cells[head.index("speed [m/s]")]) == pytest.approx(
            row["probe.speed_m_s"], rel=1e-4)
    # Landing: the drift from the drop point is the great-circle distance between the first
    # and last rows (haversine on the equatorial radius, against the report's local north/east
    # on the WGS-84 radii of curvature: equal to the flattening's order, 0.34 %).
    (landing,) = page.tables["landing"]
    lh, probe = landing[0][1], landing[1][1]
    ll = _history_rows(folder, ["probe.latitude_deg", "probe.longitude_deg"])
    p0, p1 = ll[0], ll[-1]
    f0, f1 = math.radians(p0["probe.latitude_deg"]), math.radians(p1["probe.latitude_deg"])
    dl = math.radians(p1["probe.longitude_deg"] - p0["probe.longitude_deg"])
    hav = math.sin((f1 - f0) / 2) ** 2 + math.cos(f0) * math.cos(f1) * math.sin(dl / 2) ** 2
    d = 2 * 6378137.0 * math.asin(math.sqrt(hav))
    assert d > 100.0
    assert float(probe[lh.index("drift [m]")]) == pytest.approx(d, rel=4e-3)
    assert probe[lh.index("end")].startswith("ground impact at 251.2")
    # No parachute: the loads section says so rather than showing an empty table.
    assert "No parachute load metrics" in text
    figs = [f for f in page.figures if f.get("class") == "body-panel"]
    assert [f["data-body"] for f in figs] == ["probe"]
    assert len(figs[0]["data-columns"].split(";")) == 1  # 251 s, events far apart: one axis


def test_huygens_report_structure(huygens_report):
    folder, path = huygens_report
    text = path.read_text()
    _self_contained(text)
    page = _parse(text)
    order = ["timeline", "loads", "landing", "loads-summary", "reference", "deployments",
             "bodies"]
    assert [s for s in page.sections if s in order] == order
    events = _events_csv(folder)
    deck_events = {e["name"] for e in decel_load(HUYGENS_SIMPLE).resolved()["events"]}
    (timeline,) = page.tables["timeline"]
    for (cls, cells), e in zip(timeline[1:], events):
        assert (cls == "implicit") == (e["name"] not in deck_events), e["name"]
    assert len(timeline) - 1 == len(events)
    # Per-body panels: the probe first, with the early phase (the first-minute deployment
    # sequence) as a second time axis ending after front_shield_release (32.5 s) and before
    # stabiliser_deploy (900 s).
    panels = [f for f in page.figures if f.get("class") == "body-panel"]
    assert panels[0]["data-body"] == "probe"
    assert panels[0]["data-rows"] == "altitude,speed,mach_qbar,load_factor,attitude"
    cols = [tuple(map(float, c.split(","))) for c in panels[0]["data-columns"].split(";")]
    assert len(cols) == 2
    t_fs = next(float(e["time_s"]) for e in events if e["name"] == "front_shield_release")
    t_stab = next(float(e["time_s"]) for e in events if e["name"] == "stabiliser_deploy")
    assert cols[1][0] == 0.0 and t_fs < cols[1][1] < 0.1 * t_stab
    assert cols[0][1] == pytest.approx(float(events[-1]["time_s"]))
    # The simple model writes the canopies' own rows only at their events: no panel for them.
    assert {f["data-body"] for f in panels} == {"probe", "front_shield"}


def decel_load(path):
    import decel

    return decel.load(path)


def test_deployment_windows_from_events(huygens_report):
    """Each parachute's window runs from the event that deploys it to its full-open event,
    10 % of that span before and as long again after (docs/report.md), read here from
    events.csv and compared with the x range of the drawn figure."""
    folder, path = huygens_report
    events = _events_csv(folder)
    page = _parse(path.read_text())
    wins = {f["data-parachute"]: (float(f["data-t0"]), float(f["data-t1"]))
            for f in page.figures if f.get("class") == "deploy"}
    assert list(wins) == ["pilot", "main", "stabiliser"]
    for chute, (t0, t1) in wins.items():
        td = next(float(e["time_s"]) for e in events
                  if f"deploy {chute}" in e["actions"].split("; "))
        to = max(float(e["time_s"]) for e in events
                 if re.fullmatch(rf"{chute}\.stage\d+_full_open", e["name"]))
        assert t0 == pytest.approx(max(0.0, td - 0.1 * (to - td)), abs=1e-9)
        assert t1 == pytest.approx(to + max(to - td, 0.5), abs=1e-9)
    # The loads table has a column per parachute and the metrics summary.json gives.
    summary = json.loads((folder / "summary.json").read_text())
    (loads, *_) = page.tables["loads"]
    head = loads[0][1]
    assert head == ["quantity", "pilot", "main", "stabiliser"]
    row = next(c for _, c in loads if c[0] == "peak opening force [N]")
    f = summary["metrics"]["main.peak_opening_force_N"]
    t = summary["metrics"]["main.peak_opening_time_s"]
    value, at = row[2].split(" N at t = ")
    assert float(value) == pytest.approx(f, rel=1e-4)
    assert float(at.rstrip(" s")) == pytest.approx(t, abs=1e-4)


def test_null_metrics_show_na_with_reason(huygens_report, tmp_path):
    from decel import report

    folder, path = huygens_report
    summary = json.loads((folder / "summary.json").read_text())
    nulls = [k for k, v in summary["metrics"].items() if v is None]
    assert "pilot.steady_descent_rate_m_s" in nulls  # released at 2.5 s, never steady

    def cell(text, quantity, chute):
        (loads, *_) = _parse(text).tables["loads"]
        head = loads[0][1]
        return next(c for _, c in loads if c[0] == quantity)[head.index(chute)]

    # The reason summary.json gives (metric_null_reasons) is shown after the n/a.
    why = summary["metric_null_reasons"]["pilot.steady_descent_rate_m_s"]
    assert "released" in why
    assert cell(path.read_text(), "steady descent rate [m/s]", "pilot") == f"n/a — {why}"
    # Without a reason (a summary of an older version), a bare n/a.
    copy = tmp_path / "no_reasons"
    shutil.copytree(folder, copy, ignore=shutil.ignore_patterns("report"))
    s = json.loads(json.dumps(summary))
    del s["metric_null_reasons"]
    (copy / "summary.json").write_text(json.dumps(s))
    text = report.run_report(str(copy), figures=False)
    assert cell(text, "steady descent rate [m/s]", "pilot") == "n/a"


def test_hasi_reference_overlay(huygens_report):
    folder, path = huygens_report
    # The HASI descent rows: time after T0 > 0 (the entry rows are negative), altitude > 0
    # (the 0 m row is the table's extrapolation), counted straight from the file.
    n = 0
    with open(HASI) as f:
        for line in f:
            if line.startswith("#") or line.startswith("altitude"):
                continue
            alt, t = (float(x) for x in line.split(",")[:2])
            n += alt > 0 and t > 0
    assert n > 1000
    page = _parse(path.read_text())
    (ref,) = [f for f in page.figures if f.get("class") == "reference"]
    assert ref["data-points"] == str(n)
    assert ref["data-history"] == "probe.altitude_m"
    assert "HASI" in ref["data-label"]
    probe = next(f for f in page.figures if f.get("data-body") == "probe")
    assert probe["data-references"] == "1"
    (table,) = page.tables["reference"]
    head, row = table[0][1], table[1][1]
    assert row[head.index("points")] == str(n)
    assert 0 < int(row[head.index("compared")]) <= n


def test_report_section_of_a_deck(tmp_path, decel_binary):
    """A deck of one's own naming a CSV in km against a history column; a wrong key is a
    located error, exit 2, nothing written."""
    ref = tmp_path / "balloon.csv"
    # A sounding of the drop (time, altitude in km), every 10 s, and one row filtered out.
    ref.write_text("# test reference\ntime [s], height [km]\n" +
                   "".join(f"{t}, {30.0 - 0.1 * t}\n" for t in range(0, 250, 10)) +
                   "-5, 99\n")
    deck = tmp_path / "drop.yaml"
    body = (f"include: {FIRST_DROP}\nname: drop_with_reference\nreport:\n  reference:\n"
            "    - {label: sounding, file: balloon.csv, x: time, y: height,\n"
            "       history: probe.altitude_m, above: {time: 0 s}}\n")
    deck.write_text(body)
    out = tmp_path / "out"
    subprocess.run([decel_binary, "run", str(deck), "-o", str(out), "-q"], check=True)
    p = subprocess.run([decel_binary, "report", str(out)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    page = _parse((out / "report" / "index.html").read_text())
    (fig,) = [f for f in page.figures if f.get("class") == "reference"]
    assert fig["data-points"] == "24"  # 0 s was not above 0 s, the -5 s row neither
    (table,) = page.tables["reference"]
    assert table[1][1][table[0][1].index("x range (SI)")] == "10 – 240"

    deck.write_text(body.replace("y: height", "y: heigth"))
    shutil.rmtree(out)
    subprocess.run([decel_binary, "run", str(deck), "-o", str(out), "-q"], check=True)
    p = subprocess.run([decel_binary, "report", str(out)], capture_output=True, text=True)
    assert p.returncode == 2
    # Line 5, at the value: "    - {label: sounding, file: balloon.csv, x: time, y: heigth,"
    assert f"{deck}:5:56: error: report.reference[0].y: no column 'heigth'" in p.stderr
    assert "did you mean 'height'" in p.stderr
    assert not (out / "report").exists()


def test_campaign_report(tmp_path):
    from decel import campaign, report

    folder = _campaign_folder(tmp_path / "camp")
    c = campaign.load(folder)
    assert len(c) == 60
    assert c.metrics == ["peak_qbar_Pa", "impact_time_s", "landing_lat_deg", "landing_lon_deg"]
    assert c.metric_column("peak_qbar") == "peak_qbar_Pa"
    assert c.metric_unit("peak_qbar_Pa") == "Pa"
    assert c.values("peak_qbar_Pa").size == 59  # the failed case is left out
    assert c["status"][7] == "failed"
    reqs = c.requirements()
    assert [r["below"] for r in reqs] == [True, False]
    assert reqs[0]["column"] == "peak_qbar_Pa"
    n, mean, lo, hi = c.convergence_of("peak_qbar_Pa")
    assert list(n) == [2, 5, 10, 20, 59]
    east, north = c.footprint_points()
    assert east.size == 60
    path = report.write_report(folder)
    text = open(path).read()
    _self_contained(text)
    assert "Decel campaign report — toy_campaign" in text
    assert "below: 3200 Pa" in text and "above: 300 s" in text
    assert "requirements not met" in text  # impact_time and the footprint fail
    assert "First-order sensitivity" in text  # a null share is left out, not drawn as 0
    assert "Footprint through time (Dragonfly Figs. 19-20)" in text
    assert len(re.findall(r"<img ", text)) >= 2 * 4 + 4  # violin + convergence per metric, ...
    if os.path.exists(CHROMIUM):
        _render(tmp_path / "camp" / "report" / "index.html", tmp_path)


def test_report_of_non_folder_fails(tmp_path, decel_binary):
    p = subprocess.run([decel_binary, "report", str(tmp_path)], capture_output=True, text=True)
    assert p.returncode == 2
    assert "neither a run folder" in p.stderr


def test_run_report_renders_in_chromium(run_report, huygens_report, tmp_path):
    if not os.path.exists(CHROMIUM):
        pytest.skip("headless Chromium (/usr/bin/chromium) is not installed")
    dom = _render(run_report, tmp_path)
    assert "Sequence of events" in dom
    dom = _render(huygens_report[1], tmp_path, screenshot=False)
    page = _parse(dom)
    assert page.sections[:2] == ["timeline", "loads"]
    assert len([f for f in page.figures if f.get("class") == "deploy"]) == 3


def test_histories_h5_needs_h5py(tmp_path):
    from decel import campaign

    folder = _campaign_folder(tmp_path / "c2")
    (folder / "histories.h5").write_bytes(b"")
    try:
        import h5py  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="python3-h5py"):
            campaign.load(folder).histories()
    else:
        pytest.skip("h5py installed; reading is covered by the campaign's own files")


def test_real_campaign_round_trip(tmp_path, decel_binary):
    from conftest import SOURCE_DIR
    from decel import campaign, report

    deck = SOURCE_DIR / "examples" / "monte_carlo" / "first_drop_mc.yaml"
    helptext = subprocess.run([decel_binary, "--help"], capture_output=True, text=True).stdout
    if not deck.exists() or " mc " not in helptext:
        pytest.skip("this build has no `decel mc` or no Monte Carlo example")
    c = campaign.run(deck, runs=16, seed=3, out=tmp_path / "mc", threads=1)
    assert len(c) == 16 and list(c["case"]) == list(range(16))
    for r in c.requirements():
        assert r["column"] in c.metrics
        v = c.values(r["column"])
        # Our σ margin from cases.csv equals the one decel mc wrote in summary.json.
        from decel.plots import sigma_margin
        m = sigma_margin(v, r["limit"], "max" if r["below"] else "min", r["percentile"])
        assert m == pytest.approx(r["margin_sigma"], rel=1e-9)
    text = open(report.write_report(tmp_path / "mc")).read()
    _self_contained(text)
    assert "Decel campaign report" in text


def test_event_altitude_rounding_to_zero_has_no_sign():
    """A ground impact located a nanometre below the surface is 0.0 m in the events table."""
    from decel.report import _fmt_1

    assert _fmt_1(-3e-9) == "0.0"
    assert _fmt_1(-0.0) == "0.0"
    assert _fmt_1(-0.06) == "-0.1"
    assert _fmt_1(1195.24) == "1195.2"
