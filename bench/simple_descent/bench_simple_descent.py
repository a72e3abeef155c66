#!/usr/bin/env python3
"""Issue 18's simple descent: Decel in-process against a SciPy hand model of the same ODE.

Times, in this one process (so the ratio means the same on any machine):
  - Decel: `decel.load(deck).run()` (compile once, run N times) for the four decks of this
    folder: the point mass with CD and the `deployed_at_start` simple parachute, each with
    the default 0.1 s history and with a sparse one, each with DOPRI5 (the default) and
    DOP853 (*_dop853.yaml);
  - a SciPy hand model of the same ODE (solve_ivp, DOP853, Decel's default rtol 1e-10 and
    atol 1e-8, the ground as a terminal event, rows at 0.1 s by t_eval or none);
and, with --process, the whole `decel run DECK -o DIR` process (median of N runs; no
hyperfine on the reference machine). Prints medians and the ratios, and checks each Decel run
against the reference answer (reference.py).

Needs Debian python3-scipy and the decel module of a build (build/release/python):
  PYTHONPATH=build/release/python python3 bench/simple_descent/bench_simple_descent.py
"""
import argparse
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import reference  # noqa: E402  (same folder)

DECKS = ["point_mass_cd.yaml", "point_mass_cd_sparse.yaml", "simple_chute.yaml",
         "simple_chute_sparse.yaml"]
DECKS += [d.replace(".yaml", "_dop853.yaml") for d in DECKS]  # the same with DOP853


def median_time(fn, repeat, inner):
    """Median and least over `repeat` samples of the mean CPU time of `inner` calls [s] (CPU
    time: on a shared machine the wall time counts the other processes too)."""
    samples = []
    for _ in range(repeat):
        t0 = time.process_time()
        for _ in range(inner):
            fn()
        samples.append((time.process_time() - t0) / inner)
    return statistics.median(samples), min(samples)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=15, help="samples per timing (median)")
    ap.add_argument("--process", action="store_true", help="also time `decel run` processes")
    ap.add_argument("--runs", type=int, default=41, help="`decel run` processes per deck")
    ap.add_argument("--decel", default=None, help="the decel executable (default: BUILD/decel)")
    ap.add_argument("--build", default=os.path.join(HERE, "..", "..", "build", "release"))
    a = ap.parse_args()
    import decel  # from PYTHONPATH

    ref = reference.solve()
    print(f"load average: {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f}  "
          f"(reference: impact {ref['time']:.4f} s, {ref['speed']:.4f} m/s, "
          f"drift {ref['drift']:.3f} m)")
    # SciPy hand model, same process, Decel's default tolerances.
    t_scipy = {}
    for history in (True, False):
        t_scipy[history] = median_time(lambda: reference.solve(rtol=1e-10, atol=1e-8,
                                                               history=history),
                                       max(3, a.repeat // 3), 1)[0]
    hdr = f"{'deck':28s} {'rows':>6s} {'steps':>6s} {'Decel [ms]':>11s} {'min':>7s} " \
          f"{'SciPy [ms]':>11s} {'SciPy/Decel':>12s}  impact error"
    print(hdr)
    for name in DECKS:
        deck = decel.load(os.path.join(HERE, name))
        r = deck.run()
        summary = r.summary if hasattr(r, "summary") else {}
        steps = summary.get("integrator", {}).get("steps", float("nan")) if summary else "?"
        t = r["time_s"]
        alt_col = [c for c in r.columns if c.endswith(".altitude_m")][0]
        body = alt_col.split(".")[0]
        vn, ve, vd = r[body + ".v_north_m_s"][-1], r[body + ".v_east_m_s"][-1], \
            r[body + ".v_down_m_s"][-1]
        speed = math.sqrt(vn * vn + ve * ve + vd * vd)
        drift = math.hypot(r[body + ".north_m"][-1], r[body + ".east_m"][-1])
        err = max(abs(t[-1] - ref["time"]) / ref["time"], abs(speed - ref["speed"]) / ref["speed"],
                  abs(drift - ref["drift"]) / ref["drift"])
        inner = 20 if "sparse" in name else 5
        med, mn = median_time(deck.run, a.repeat, inner)
        ts = t_scipy["sparse" not in name]
        print(f"{name:28s} {len(t):6d} {steps!s:>6s} {med * 1e3:11.4f} {mn * 1e3:7.4f} "
              f"{ts * 1e3:11.3f} {ts / med:12.1f}  {err:.1e}")
    if a.process:
        exe = a.decel or os.path.join(a.build, "decel")
        print(f"\nwhole process `{exe} run DECK -o DIR`, {a.runs} runs (CPU: user + system):")
        for name in DECKS:
            with tempfile.TemporaryDirectory() as out:
                walls, cpus = [], []
                for _ in range(a.runs):
                    c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
                    t0 = time.perf_counter()
                    subprocess.run([exe, "run", os.path.join(HERE, name), "-o", out], check=True,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                    walls.append(time.perf_counter() - t0)
                    c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
                    cpus.append(c1.ru_utime - c0.ru_utime + c1.ru_stime - c0.ru_stime)
            print(f"{name:28s} CPU median {statistics.median(cpus) * 1e3:7.2f} ms "
                  f"(min {min(cpus) * 1e3:6.2f})   wall median "
                  f"{statistics.median(walls) * 1e3:7.2f} ms (min {min(walls) * 1e3:6.2f})")
    print(f"load average at the end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
