"""Run by install_consumer.cmake with only an install prefix's package on the path (no
PYTHONPATH into the build, no user site-packages): the installed package must be the one
imported, find the installed `decel` command, and run drop.yaml (given as text) to its
closed-form answer (free fall from 1000 m for 10 s at g = 9.80665 m/s^2, no drag: 509.6675 m)."""
import os
import site
import sys

prefix = os.path.realpath(sys.argv[1])
import decel  # noqa: E402
import decel.campaign  # noqa: E402

pkg = os.path.realpath(os.path.dirname(decel.__file__))
assert pkg.startswith(prefix + os.sep), f"decel imported from {pkg}, not from {prefix}"
assert not site.ENABLE_USER_SITE  # no user site-packages (an old decel.pth there)
binary = os.path.realpath(decel.campaign.decel_binary())
assert binary == os.path.join(prefix, "bin", "decel"), binary
assert os.path.exists(os.path.join(pkg, "py.typed"))

DECK = os.path.join(os.path.dirname(os.path.abspath(__file__)), "drop.yaml")
with open(DECK) as f:
    r = decel.run(text=f.read())
t, h = float(r.time[-1]), float(r["ball.altitude_m"][-1])
expected = 1000.0 - 0.5 * 9.80665 * t * t
assert abs(t - 10.0) < 1e-12 and abs(h - expected) < 1e-6, (t, h, expected)
print(f"installed package {pkg}: altitude {h:.9f} m at t = {t:g} s (closed form {expected:.9f} m)")
