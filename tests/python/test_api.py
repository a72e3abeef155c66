"""decel.load / load_dict / load_text / run: round trips, units, ownership, errors."""
import gc
import math
import threading

import numpy as np
import pytest

import decel
from conftest import FIRST_DROP

# A dense point mass dropped from rest at 1 km over the equator for 3 s: drag stays below
# 0.3 % of the weight (checked against the run's own qbar), so the fall is free fall under
# gravitation less the centrifugal acceleration (omega^2 R = 0.0339 m/s^2 at the equator).
DROP = {
    "name": "dict_drop",
    "planet": {"catalog": "earth"},
    "atmosphere": {"model": "us1976"},
    "bodies": [{
        "name": "ball",
        "type": "point_mass",
        "mass": "100 kg",
        "reference": {"area": "0.01 m^2", "length": "0.1 m"},
        "aero": {"CD": 0.5},
        "initial": {"latitude": "0 deg", "longitude": "0 deg", "altitude": "1000 m",
                    "velocity_ned": ["0 m/s", "0 m/s", "0 m/s"]},
    }],
    "integrator": {"method": "dopri5", "rtol": 1e-10, "atol": 1e-8},
    "output": {"interval": "0.1 s"},
    "end_time": "3 s",
}


def test_file_round_trip_shapes_units(first_drop):
    r = first_drop
    assert r.status == "terminated"
    assert r.columns[0] == "time_s"
    assert "probe.altitude_m" in r.columns
    n = len(r)
    assert n > 100
    assert r.data.shape == (n, len(r.columns))
    for c in r.columns:
        assert r[c].shape == (n,)
    assert r.units("probe.altitude_m") == "m"
    assert r.units("probe.speed_m_s") == "m/s"
    assert r.units("probe.gravity_m_s2") == "m/s²"
    assert r.units("probe.density_kg_m3") == "kg/m³"
    assert r.units("probe.qbar_Pa") == "Pa"
    assert r.units("probe.p_deg_s") == "deg/s"
    assert r.units("probe.mach") == ""
    assert r.units("time_s") == "s"
    assert r.bodies == ["probe"]
    assert np.all(np.diff(r.time) > 0.0)  # rows never share a time (docs/outputs.md)
    assert not r["probe.altitude_m"].flags.writeable
    with pytest.raises(KeyError, match="did you mean"):
        r["probe.altitude"]


def test_first_drop_physics_consistent(first_drop):
    r = first_drop
    # The run ends at ground impact: the final row is the impact row, altitude ~ 0 m.
    assert abs(r["probe.altitude_m"][-1]) < 1e-3
    impact = r.summary["final_state"]["probe"]["speed_m_s"]
    assert r["probe.speed_m_s"][-1] == pytest.approx(impact, rel=1e-12)
    # Speed is the norm of the NED velocity components in every row.
    v = np.sqrt(r["probe.v_north_m_s"] ** 2 + r["probe.v_east_m_s"] ** 2 +
                r["probe.v_down_m_s"] ** 2)
    np.testing.assert_allclose(r["probe.speed_m_s"], v, rtol=1e-12)
    # Dynamic pressure 1/2 rho V^2 with the airspeed.
    q = 0.5 * r["probe.density_kg_m3"] * r["probe.airspeed_m_s"] ** 2
    np.testing.assert_allclose(r["probe.qbar_Pa"], q, rtol=1e-9)
    # Events: ballast at 10 km (mass 25 -> 20 kg), then ground impact.
    names = [e.name for e in r.events]
    assert names == ["ballast_drop", "probe.ground_impact"]
    t_b = r.events[0].time
    row = int(np.argmin(np.abs(r.time - t_b)))
    assert r.time[row] == pytest.approx(t_b, abs=1e-9)
    assert r["probe.altitude_m"][row] == pytest.approx(10000.0, abs=1e-3)
    assert r["probe.mass_kg"][0] == 25.0 and r["probe.mass_kg"][-1] == 20.0
    assert r.events[1].time == pytest.approx(r.summary["final_time_s"], abs=1e-12)
    assert [e["name"] for e in r.summary["events"]] == names
    # Terminal descent near the ground: drag balances weight, m g = qbar CD S (CD 0.80 at
    # Mach < 0.6 from the deck's table, S = 0.126 m^2), within the slowly varying air density.
    m, g = r["probe.mass_kg"][-1], r["probe.gravity_m_s2"][-1]
    drag = r["probe.qbar_Pa"][-1] * 0.80 * 0.126
    assert drag == pytest.approx(m * g, rel=0.01)


def test_dict_free_fall_against_analytic():
    d = decel.load_dict(DROP)
    assert d.name == "dict_drop" and d.bodies == ["ball"]
    r = d.run()
    assert r.status == "completed"
    assert r.time[-1] == pytest.approx(3.0)
    t = r.time
    g0 = r["ball.gravity_m_s2"][0]
    drag_ratio = r["ball.qbar_Pa"] * 0.5 * 0.01 / (100.0 * g0)
    assert drag_ratio.max() < 0.003
    omega, radius = 7.292115e-5, 6378137.0  # WGS-84
    g_eff = g0 - omega ** 2 * radius
    fall = 1000.0 - r["ball.altitude_m"]
    # Bounded above by free fall in g_eff (+ the 0.1 % variation of g over 45 m of height),
    # below by free fall with the largest drag fraction.
    assert np.all(fall[1:] <= 0.5 * g_eff * t[1:] ** 2 * 1.001)
    assert np.all(fall[1:] >= 0.5 * g_eff * (1.0 - drag_ratio.max()) * t[1:] ** 2 * 0.999)
    assert r["ball.v_down_m_s"][-1] == pytest.approx(g_eff * 3.0, rel=0.003)


def test_yaml_text_and_run_convenience(tmp_path):
    text = FIRST_DROP.read_text()
    r = decel.run(text=text, base_dir=FIRST_DROP.parent)
    assert r.status == "terminated"
    for other in (decel.run(path=FIRST_DROP), decel.run(str(FIRST_DROP)), decel.run(FIRST_DROP),
                  decel.run(decel.load_text(text)), decel.load_text(text).run()):
        np.testing.assert_array_equal(r.data, other.data)  # deterministic, one deck
    # A str given positionally is a path, never guessed to be text: YAML text there is a file
    # that does not exist.
    with pytest.raises(decel.DeckError):
        decel.run(text)
    # Exactly one deck.
    with pytest.raises(TypeError):
        decel.run()
    with pytest.raises(TypeError):
        decel.run(path=FIRST_DROP, text=text)
    with pytest.raises(TypeError):
        decel.run(3)
    # Text diagnostics name the text's name.
    with pytest.raises(decel.DeckError) as ei:
        decel.load_text(text.replace("mass: 25 kg", "mass: 25"), name="mine.yaml")
    assert ei.value.diagnostics[0]["file"] == "mine.yaml"


def test_bad_deck_diagnostics(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(FIRST_DROP.read_text().replace("mass: 25 kg", "mass: 25")
                   .replace("end_time: 2 h", "end_time: 2 h\nbogus_key: 1"))
    with pytest.raises(decel.DeckError) as ei:
        decel.load(bad)
    e = ei.value
    assert len(e.diagnostics) >= 2
    by_path = {d["path"]: d for d in e.diagnostics}
    assert "bodies[0].mass" in by_path
    mass = by_path["bodies[0].mass"]
    lines = bad.read_text().splitlines()
    assert mass["file"].endswith("bad.yaml")
    assert "mass: 25" in lines[mass["line"] - 1]
    assert mass["column"] > 0
    assert any("bogus_key" in d["path"] or "bogus_key" in d["message"] for d in e.diagnostics)
    text = str(e)
    assert f"{mass['file']}:{mass['line']}:{mass['column']}: error: bodies[0].mass:" in text


def test_dict_errors_name_the_key():
    deck = {**DROP, "bodies": [{**DROP["bodies"][0], "mass": "10 m"}]}
    with pytest.raises(decel.DeckError) as ei:
        decel.load_dict(deck)
    paths = [d["path"] for d in ei.value.diagnostics]
    assert "bodies[0].mass" in paths
    d = ei.value.diagnostics[paths.index("bodies[0].mass")]
    assert d["file"] == "<dict>" and d["line"] > 0


def test_ownership_survives_gc():
    d = decel.load_dict(DROP)
    r = d.run()
    alt = r["ball.altitude_m"]
    del d, r
    gc.collect()
    assert alt[0] == 1000.0 and math.isfinite(alt[-1])
    # Concurrent runs (GIL released) of one deck whose only handle is a bound method.
    deck = decel.load_dict(DROP)
    run = deck.run
    results = []
    ths = [threading.Thread(target=lambda: results.append(run())) for _ in range(3)]
    del deck
    for t in ths:
        t.start()
    for t in ths:
        t.join()
    assert len(results) == 3
    for x in results[1:]:
        np.testing.assert_array_equal(x.data, results[0].data)


def test_read_run_folder_matches_memory(tmp_path, decel_binary, first_drop):
    import subprocess

    out = tmp_path / "fd"
    subprocess.run([decel_binary, "run", str(FIRST_DROP), "-o", str(out), "-q"], check=True)
    r = decel.read_run(out)
    assert r.columns == first_drop.columns
    np.testing.assert_array_equal(r.time, first_drop.time)
    np.testing.assert_allclose(r["probe.altitude_m"], first_drop["probe.altitude_m"],
                               rtol=0, atol=0)
    assert [e.name for e in r.events] == [e.name for e in first_drop.events]
    assert r.event_actions[0] == ["set mass of probe to 20 kg"]
