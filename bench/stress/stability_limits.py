#!/usr/bin/env python3
"""Benchmark (not a test): stability limits of the boundary contacts against
the timestep. For each surface (base, inner wall, outer wall), contact law
(Hooke, Hertz) and restitution, one grain per start offset (12, spread over
one step of travel, all in one run without gravity and far apart) hits the
surface at normal incidence at 0.3 m/s; the restitution error is the largest
|measured/configured - 1| over the offsets. The timestep is swept from
t_c/100 to beyond t_c. Reported: the largest dt/t_c whose error stays below
1% and below 5% at every smaller timestep of the sweep, and the smallest
dt/t_c at which the run fails (a LAMMPS error such as a grain through the
surface, a non-finite velocity, or a grain that does not come back).

    bench/stress/stability_limits.py [build-dir]
"""
from __future__ import annotations

import math
import os
import subprocess
import sys
import tempfile
from typing import Any

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from one_contact import HERTZ_K, HOOKE_K, MASS, RADIUS, SPEED, contact_time  # noqa: E402

R_INNER, R_OUTER = 0.0175, 0.0725
RESTITUTIONS = (0.1, 0.5, 0.91, 1.2)
# Steps per contact, not whole numbers (whole numbers hide part of the error).
DIVISIONS = (100.37, 70.3, 50.7, 35.4, 25.3, 18.2, 13.1, 9.3, 6.6, 4.7, 3.3, 2.4, 1.7, 1.2,
             0.85, 0.6)
OFFSETS = 12
SURFACES = ("base", "inner wall", "outer wall")


def grains(surface: str, dt: float) -> list[tuple[Any, ...]]:
    """(x, y, z, vx, vy, vz, direction) of one grain per offset; direction is
    the unit vector of the rebound, along which the speed is measured."""
    out = []
    for k in range(OFFSETS):
        gap = 0.1 * RADIUS + k * SPEED * dt / OFFSETS
        theta = 2 * math.pi * k / OFFSETS
        c, s = math.cos(theta), math.sin(theta)
        if surface == "base":
            x, y = 0.045 * c, 0.045 * s
            out.append((x, y, RADIUS + gap, 0, 0, -SPEED, (0, 0, 1)))
        elif surface == "inner wall":
            r = R_INNER + RADIUS + gap
            out.append((r * c, r * s, 0.02, -SPEED * c, -SPEED * s, 0, (c, s, 0)))
        else:
            r = R_OUTER - RADIUS - gap
            out.append((r * c, r * s, 0.02, SPEED * c, SPEED * s, 0, (-c, -s, 0)))
    return out


def measure(lmp: str, surface: str, law: str, e: float,
            divisions: float) -> tuple[float | None, str | None]:
    """Worst relative restitution error over the offsets, or the reason the
    run failed."""
    t_c = contact_time(law, e)
    dt = t_c / divisions
    g = grains(surface, dt)
    steps = int((0.1 * RADIUS + SPEED * dt) / SPEED / dt + 3 * t_c / dt) + 3
    stiffness = HOOKE_K if law == "hooke" else HERTZ_K
    model = f"granular {law} {stiffness!r} {e!r}"
    if surface == "base":
        fix = f"fix surface all annulus/base {model} drive sawtooth 0 1"
    else:
        fix = f"fix surface all annulus/wall {model} inner {R_INNER!r} outer {R_OUTER!r}"
    lines = [
        "units si", "atom_style sphere", "atom_modify map array", "boundary f f f",
        "comm_modify vel yes", "region box block -0.1 0.1 -0.1 0.1 -0.05 0.1",
        "create_box 1 box",
        "pair_style granular",
        "pair_coeff * * hooke 1e5 0.91 damping coeff_restitution tangential linear_nohistory 0 0",
        f"timestep {dt!r}", "fix integrate all nve/sphere"]
    for i, (x, y, z, vx, vy, vz, _) in enumerate(g, start=1):
        lines += [f"create_atoms 1 single {x!r} {y!r} {z!r} units box",
                  f"set atom {i} diameter {2 * RADIUS!r}", f"set atom {i} mass {MASS!r}",
                  f"group g{i} id {i}", f"velocity g{i} set {vx!r} {vy!r} {vz!r} units box"]
    lines += [fix, f"run {steps}"]
    for i in range(1, OFFSETS + 1):
        lines.append(f'print "V {i} $(vx[{i}]:%.17g) $(vy[{i}]:%.17g) $(vz[{i}]:%.17g)"')
    with tempfile.NamedTemporaryFile("w", suffix=".in", delete=False) as f:
        f.write("\n".join(lines) + "\n")
        name = f.name
    try:
        run = subprocess.run([lmp, "-in", name, "-log", "none", "-nocite"], capture_output=True,
                             text=True)
    finally:
        os.unlink(name)
    if run.returncode != 0:
        error = next((l for l in (run.stdout + run.stderr).splitlines() if "ERROR" in l),
                     "LAMMPS failed")
        return None, error.split("(src/")[0].strip()
    worst = 0.0
    for line in run.stdout.splitlines():
        if not line.startswith("V "):
            continue
        i, vx, vy, vz = line.split()[1:]
        d = g[int(i) - 1][6]
        rebound = (float(vx) * d[0] + float(vy) * d[1] + float(vz) * d[2]) / SPEED
        if not math.isfinite(rebound):
            return None, "non-finite velocity"
        if rebound <= 0:
            return None, "the grain did not come back"
        worst = max(worst, abs(rebound / e - 1.0))
    return worst, None


def main() -> None:
    here = os.path.dirname(os.path.abspath(__file__))
    build = sys.argv[1] if len(sys.argv) > 1 else os.environ.get(
        "ANNULUS_BUILD_DIR", os.path.join(here, "..", "..", "build"))
    lmp = os.path.join(build, "lmp-annulus")
    print("stability limits of one boundary contact (0.3 m/s, normal incidence), "
          f"worst over {OFFSETS} offsets")
    print(f"{'surface':<11} {'law':<6} {'e':>5} {'1% up to':>12} {'5% up to':>12} "
          f"{'fails from':>12}  first failure")
    for surface in SURFACES:
        for law in ("hooke", "hertz"):
            for e in RESTITUTIONS:
                below1 = below5 = None
                ok1 = ok5 = True
                failure, reason = None, ""
                for d in DIVISIONS:
                    worst, error = measure(lmp, surface, law, e, d)
                    if error is not None:
                        failure, reason = 1.0 / d, error
                        break
                    ok1 = ok1 and worst < 0.01
                    ok5 = ok5 and worst < 0.05
                    if ok1:
                        below1 = 1.0 / d
                    if ok5:
                        below5 = 1.0 / d
                fmt = lambda v: f"t_c/{1 / v:.3g}" if v else "-"
                print(f"{surface:<11} {law:<6} {e:>5} {fmt(below1):>12} {fmt(below5):>12} "
                      f"{fmt(failure):>12}  {reason}", flush=True)


if __name__ == "__main__":
    main()
