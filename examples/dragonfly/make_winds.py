#!/usr/bin/env python3
"""Wind dispersion stand-in for the Dragonfly campaigns: 41 copies of the Huygens DWE zonal
wind profile (data/titan/dwe_zonal_wind.csv) scaled by factors at the normal quantiles
f_k = 1 + 0.3 * Phi^-1((k + 0.5)/41), k = 0..40, so that a uniform choice among the files (the
Monte Carlo `ensemble`) is a discretised N(1, 0.3^2) scale of the measured wind. The Dragonfly
wind model (zonal, meridional, vertical winds and gusts, paper §III.D, Fig. 6) is not public;
this disperses only the zonal magnitude (ASSUMED sigma 30 %). Every 10th row of the profile
is kept (the files are a tenth of the size).
Run: python3 examples/dragonfly/make_winds.py  (writes winds/zonal_00.csv ... zonal_40.csv).
"""
import os
from statistics import NormalDist

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.join(HERE, "..", "..", "data", "titan", "dwe_zonal_wind.csv")
N, SIGMA = 41, 0.30


def main():
    lines = open(SRC).read().splitlines()
    header_idx = next(i for i, l in enumerate(lines) if l.startswith("altitude"))
    cols = [c.strip() for c in lines[header_idx].split(",")]
    iz, ie = cols.index("zonal [m/s]"), cols.index("zonal_error [m/s]")
    os.makedirs(os.path.join(HERE, "winds"), exist_ok=True)
    for k in range(N):
        f = 1.0 + SIGMA * NormalDist().inv_cdf((k + 0.5) / N)
        out = [f"# DWE zonal wind scaled by {f:.6f} (make_winds.py, k = {k} of {N})."]
        out += lines[:header_idx + 1]
        rows = lines[header_idx + 1:]
        # Every 10th row of the DWE profile (and the last): ~1.5 km spacing aloft, enough
        # for a dispersion stand-in and a tenth of the size.
        rows = rows[::10] + ([rows[-1]] if (len(rows) - 1) % 10 else [])
        for l in rows:
            v = [x.strip() for x in l.split(",")]
            v[iz] = repr(float(v[iz]) * f)
            v[ie] = repr(float(v[ie]) * f)
            out.append(", ".join(v))
        with open(os.path.join(HERE, "winds", f"zonal_{k:02d}.csv"), "w") as fh:
            fh.write("\n".join(out) + "\n")
    print(f"wrote {N} profiles to winds/")


if __name__ == "__main__":
    main()
