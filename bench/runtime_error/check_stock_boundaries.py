#!/usr/bin/python3
"""Check (a benchmark-style print, not a test) of the stock-LAMMPS boundaries
of in.stock_boundaries against the package's fixes: single grains, without
gravity, hit by the rising base (sawtooth) and hitting the inner and the
outer wall, at several start offsets spread over one step of travel; prints
the base's position and speed against docs/physics.rst section 3 (z_b a triangle
wave, |v_b| = 4 A f) and the measured restitutions (base: v'/V - 1 for a
grain at rest struck at speed V; walls: rebound / impact speed).

    bench/runtime_error/check_stock_boundaries.py [--contact-time 1e-4]
        [--steps 10,20] [--restitution 0.91,0.2,0.6]
"""
from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))

SIGMA, MASS = 0.005, 1.874e-4
R_I, R_O, A, FREQ = 0.0175, 0.0725, 1.12e-3, 50.0
OFFSETS = 4        # start offsets per surface, spread over one step of travel
WALL_SPEED = 0.3   # m/s, radial impact speed at the walls


def model(k: float, e: float) -> str:
    return f"hooke {k!r} {e!r} damping coeff_restitution tangential linear_nohistory 0 0"


def lammps_input(variant: str, k: float, dt: float, e_base: float, e_inner: float, e_outer: float,
                 steps: int) -> str:
    v_base = 4 * A * FREQ
    lines = ["units si", "atom_style sphere", "atom_modify map array", "boundary f f f",
             "comm_modify vel yes",
             "region box block -0.08 0.08 -0.08 0.08 -0.005 0.05 units box",
             "create_box 1 box", "pair_style granular", f"pair_coeff * * {model(k, e_base)}",
             "neighbor 0.001 bin", "neigh_modify delay 0 every 1 check yes", f"timestep {dt!r}"]
    # base grains at rest, their bottoms from 0.3 A to 0.3 A + one step of
    # base travel above z = 0 (struck while the base rises, t < P/4)
    for j in range(OFFSETS):
        gap = 0.3 * A + v_base * dt * j / OFFSETS
        x = 0.04 * math.cos(2 * math.pi * j / OFFSETS)
        y = 0.04 * math.sin(2 * math.pi * j / OFFSETS)
        lines.append(f"create_atoms 1 single {x!r} {y!r} {SIGMA / 2 + gap!r} units box")
    # wall grains high above the base, moving radially into a wall
    for j in range(OFFSETS):
        phi = 2 * math.pi * (j + 0.5) / OFFSETS
        gap = WALL_SPEED * 5 * dt + WALL_SPEED * dt * j / OFFSETS
        for r in (R_I + SIGMA / 2 + gap, R_O - SIGMA / 2 - gap):
            lines.append(f"create_atoms 1 single {r * math.cos(phi)!r} {r * math.sin(phi)!r} "
                         "0.03 units box")
    lines += [f"set group all diameter {SIGMA!r}", f"set group all mass {MASS!r}"]
    for j in range(OFFSETS):    # radially inwards (inner wall), outwards (outer wall)
        phi = 2 * math.pi * (j + 0.5) / OFFSETS
        vx, vy = WALL_SPEED * math.cos(phi), WALL_SPEED * math.sin(phi)
        lines.append(f"set atom {OFFSETS + 2 * j + 1} vx {-vx!r} vy {-vy!r}")
        lines.append(f"set atom {OFFSETS + 2 * j + 2} vx {vx!r} vy {vy!r}")
    lines.append("fix integrate all nve/sphere")
    if variant == "package":
        lines += [f"fix base all annulus/base granular {model(k, e_base)} drive sawtooth {A!r} "
                  f"{FREQ!r}",
                  f"fix walls all annulus/wall granular {model(k, e_outer)} inner {R_I!r} outer "
                  f"{R_O!r} restitution/inner {e_inner!r}",
                  "variable base_z equal f_base[1]"]
    else:
        lines += [f'variable base_model string "{model(k, e_base)}"',
                  f'variable inner_model string "{model(k, e_inner)}"',
                  f'variable outer_model string "{model(k, e_outer)}"',
                  f"variable A equal {A!r}", f"variable freq equal {FREQ!r}",
                  "variable phase equal 0", "variable z0 equal 0", "variable t0 equal 0",
                  f"variable Ri equal {R_I!r}", f"variable Ro equal {R_O!r}",
                  f"include {os.path.join(HERE, 'in.stock_boundaries')}"]
    lines += ["thermo_style custom step time v_base_z", f"thermo {max(1, steps // 20)}",
              f"run {steps}"]
    n = 3 * OFFSETS
    # final velocities, one line per grain: id vx vy vz x y
    for i in range(1, n + 1):
        lines.append(f'print "GRAIN {i} $(vx[{i}]:%.12g) $(vy[{i}]:%.12g) $(vz[{i}]:%.12g) '
                     f'$(x[{i}]:%.12g) $(y[{i}]:%.12g)"')
    return "\n".join(lines) + "\n"


def run(lmp: str, text: str, work: str) -> tuple[dict[int, tuple[float, ...]], list[list[float]]]:
    path = os.path.join(work, "in.check")
    with open(path, "w") as f:
        f.write(text)
    done = subprocess.run([lmp, "-in", path, "-log", os.path.join(work, "log.lammps"),
                           "-screen", "none"], cwd=work, capture_output=True, text=True)
    with open(os.path.join(work, "log.lammps")) as f:
        log = f.read()
    if done.returncode != 0:
        raise RuntimeError(log[-800:])
    grains = {}
    for line in log.splitlines():
        if line.startswith("GRAIN "):
            i, vx, vy, vz, x, y = line.split()[1:]
            grains[int(i)] = tuple(float(v) for v in (vx, vy, vz, x, y))
    base_z = []
    for line in log.split("   Step")[1].split("Loop time")[0].splitlines()[1:]:
        try:
            base_z.append([float(v) for v in line.split()])
        except ValueError:
            pass    # a warning between the rows
    return grains, base_z


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--contact-time", type=float, default=1e-4)
    p.add_argument("--steps", default="10,20")
    p.add_argument("--restitution", default="0.91,0.2,0.6",
                   help="base, inner wall, outer wall (default: showcase C)")
    args = p.parse_args()
    build = os.environ.get("ANNULUS_BUILD_DIR", os.path.join(REPO, "build"))
    lmp = os.path.join(build, "lmp-annulus")
    e_base, e_inner, e_outer = (float(x) for x in args.restitution.split(","))
    e_grain = 0.91
    k = 0.5 * MASS * (math.pi ** 2 + math.log(e_grain) ** 2) / args.contact_time ** 2
    v_base = 4 * A * FREQ
    boundary_tc = lambda e: math.sqrt(MASS * (math.pi ** 2 + math.log(e) ** 2) / k)
    print(f"Hooke k = {k:.6g} N/m (grain-grain t_c = {args.contact_time:g} s); boundary "
          f"contacts (m_eff = m) last {boundary_tc(e_base):.3g} s (base), "
          f"{boundary_tc(e_inner):.3g} s (inner), {boundary_tc(e_outer):.3g} s (outer); "
          f"base speed 4 A f = {v_base:.4g} m/s")
    print(f"{'steps':>5} {'variant':>8} {'base: z_b ok':>12} {'e_base':>16} {'e_inner':>16} "
          f"{'e_outer':>16}   (mean [min, max] over {OFFSETS} offsets; nominal "
          f"{e_base:g}, {e_inner:g}, {e_outer:g})")
    with tempfile.TemporaryDirectory() as work:
        for steps in [float(s) for s in args.steps.split(",")]:
            dt = args.contact_time / steps
            nsteps = int(round(4e-3 / dt))    # up to 0.8 of the rise (P/4 = 5 ms)
            for variant in ("package", "stock"):
                grains, base_z = run(lmp, lammps_input(variant, k, dt, e_base, e_inner, e_outer,
                                                        nsteps), work)
                # z_b(t) against the triangle wave (rising at 4 A f from 0)
                worst = max(abs(z - min(v_base * t, A)) for _, t, z in base_z)
                base = [grains[1 + j][2] / v_base - 1 for j in range(OFFSETS)]
                inner = [math.hypot(*grains[OFFSETS + 2 * j + 1][:2]) / WALL_SPEED
                         for j in range(OFFSETS)]
                outer = [math.hypot(*grains[OFFSETS + 2 * j + 2][:2]) / WALL_SPEED
                         for j in range(OFFSETS)]
                cell = lambda v: (f"{sum(v) / len(v):.4f} [{min(v):.3f},{max(v):.3f}]")
                print(f"{steps:>5g} {variant:>8} {'%.1e m' % worst:>12} {cell(base):>16} "
                      f"{cell(inner):>16} {cell(outer):>16}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
