#!/usr/bin/env python3
"""Benchmark (not a test): whole-scene stress runs of the boundary fixes.
Each case is a vibrated annular bed (the monolayer or the four-layer scene
of docs/physics.rst) pushed somewhere: the timestep up to and past the stability
limit, a violent drive, wall restitutions of 0.1 and 1.2, a dense nearly
jammed bed, grains started overlapping, and one long run of the four-layer
showcase scene. For each case it reports whether the run finished or
stopped (and with which message), the warnings, the largest boundary
overlap of the run (in grain diameters), the energy budget's residual (the
change of the grains' energy minus what the boundaries supplied, over the
work done: minus the grain-grain dissipation) and its largest excess over
the tolerance of fix annulus/base's energy check, the grains lost, and
whether any value was NaN.

    bench/stress/stress_runs.py [build-dir] [--quick] [--long-only] [--no-long]

--quick shortens every case tenfold (and skips the long run).
"""
from __future__ import annotations

import math
import os
import re
import resource
import subprocess
import sys
import tempfile
from typing import Any

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(HERE, ".."))
from one_contact import MASS, RADIUS  # noqa: E402

DIAMETER = 2 * RADIUS
R_INNER, R_OUTER = 0.0175, 0.0725
E_GRAIN = 0.91


def hooke_stiffness(t_c: float, e: float, m_eff: float) -> float:
    return m_eff * (math.pi ** 2 + math.log(e) ** 2) / t_c ** 2


def scene(grains: int = 661, t_c: float | None = None, stiffness: float = 1.0e5,
          steps_per_contact: float = 50.0, amplitude: float = 1.12e-3, frequency: float = 50.0,
          e_base: float = 0.91, e_inner: float = 0.79, e_outer: float = 0.79,
          cloud_top: float = 0.06, overlap_free: bool = True,
          lid: float | tuple[str, float] | None = None,
          seed: int = 20251214, duration: float = 0.1, settle: float = 0.0,
          check_every: int | None = None, thermo: int = 1000,
          settle_steps_per_contact: float | None = None,
          hcp_layers: int = 0) -> tuple[str, float, float]:
    """LAMMPS input lines of a vibrated bed; t_c is the grain-grain contact
    time (it sets the stiffness when given), the timestep t_c / steps."""
    if t_c is None:
        t_c = math.sqrt((MASS / 2) * (math.pi ** 2 + math.log(E_GRAIN) ** 2) / stiffness)
    else:
        stiffness = hooke_stiffness(t_c, E_GRAIN, MASS / 2)
    dt = t_c / steps_per_contact
    # overlap_free: True (1.02 sigma apart), a fraction of sigma, or False.
    spacing = 1.02 if overlap_free is True else overlap_free
    overlap = f"overlap {spacing * DIAMETER!r} maxtry 1000" if overlap_free else ""
    check = f" energy_check {check_every}" if check_every is not None else ""
    # lid: a height, or a gap above the highest grain's top ("gap", metres).
    if isinstance(lid, tuple):
        lid_words = f" lid $(bound(all,zmax)+{RADIUS + lid[1]!r})"
    else:
        lid_words = f" lid {lid!r}" if lid is not None else ""
    if hcp_layers:
        top = 0.0026 + (hcp_layers - 0.5) * 1.002 * DIAMETER * math.sqrt(2 / 3)
        cloud_top = top
        fill = (f"lattice hcp {1.002 * DIAMETER!r} origin 0.5 0.5 0.5\n"
                f"create_atoms 1 region cloud")
    else:
        fill = f"create_atoms 1 random {grains} {seed} cloud {overlap}"
    lines = f"""units si
atom_style sphere
atom_modify map array
boundary f f m
comm_modify vel yes
newton off
region box block -0.08 0.08 -0.08 0.08 -0.01 0.25
create_box 1 box
region cloud_outer cylinder z 0 0 {R_OUTER - 0.6 * DIAMETER!r} {0.0026 if hcp_layers else 0.004} {cloud_top!r} units box
region cloud_inner cylinder z 0 0 {R_INNER + 0.6 * DIAMETER!r} {0.0026 if hcp_layers else 0.004} {cloud_top!r} side out units box
region cloud intersect 2 cloud_outer cloud_inner
{fill}
set type 1 diameter {DIAMETER!r}
set type 1 mass {MASS!r}
pair_style granular
pair_coeff * * hooke {stiffness!r} {E_GRAIN!r} damping coeff_restitution tangential linear_nohistory 0 0
neighbor {0.2 * DIAMETER!r} bin
neigh_modify every 1 delay 0 check yes
timestep {dt!r}
fix integrate all nve/sphere
fix gravity all gravity 9.81 vector 0 0 -1
fix base all annulus/base granular hooke {stiffness!r} {e_base!r} drive sawtooth {amplitude!r} {frequency!r}{check}
fix walls all annulus/wall granular hooke {stiffness!r} {e_inner!r} inner {R_INNER!r} outer {R_OUTER!r} restitution/outer {e_outer!r}{lid_words}
variable overlap equal ternary(f_base[10]>f_walls[9],f_base[10],f_walls[9])
variable finite equal (xcm(all,z)==xcm(all,z))*(vcm(all,z)==vcm(all,z))
thermo_style custom step time ke f_base[3] f_base[8] f_base[9] v_overlap atoms v_finite
thermo_modify lost warn norm no flush yes format float %.6g
thermo {thermo}
"""
    if settle > 0:
        settle_dt = t_c / settle_steps_per_contact if settle_steps_per_contact else dt
        lines += f"timestep {settle_dt!r}\nrun {round(settle / settle_dt)}\ntimestep {dt!r}\n"
    lines += 'print "START work $(f_base[3]) atoms $(atoms)"\n'
    lines += f"run {round(duration / dt)}\n"
    lines += 'print "END atoms $(atoms) overlap $(v_overlap) work $(f_base[3]) residual ' \
             '$(f_base[8]) excess $(f_base[9]) finite $(v_finite)"\n'
    return lines, dt, t_c


def run_case(lmp: str, lines: str, nice: bool = False) -> dict[str, Any]:
    with tempfile.NamedTemporaryFile("w", suffix=".in", delete=False) as f:
        f.write(lines)
        name = f.name
    command = ([] if not nice else ["nice", "-n", "10"]) + [lmp, "-in", name, "-log", "none",
                                                           "-nocite"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    try:
        run = subprocess.run(command, capture_output=True, text=True)
    finally:
        os.unlink(name)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    out = run.stdout + run.stderr
    result = {"cpu": cpu, "finished": run.returncode == 0, "message": "", "warnings": []}
    for line in out.splitlines():
        if "ERROR" in line and not result["message"]:
            result["message"] = line.split("(src/")[0].split(" (/")[0].strip()
        if line.startswith("WARNING"):
            text = line.split("(src/")[0].split(" (/")[0].strip()
            result["warnings"].append(text)
    # The thermo rows: step time ke work residual excess overlap atoms finite.
    rows = []
    for line in out.splitlines():
        words = line.split()
        if len(words) == 9 and re.fullmatch(r"\d+", words[0]):
            rows.append(words)
    result["steps"] = int(rows[-1][0]) if rows else 0
    nan = any(w.lower() in ("nan", "-nan", "inf", "-inf") for r in rows for w in r)
    nan = nan or any(r[8] != "1" for r in rows)
    end = re.search(r"END atoms (\S+) overlap (\S+) work (\S+) residual (\S+) excess (\S+) "
                    r"finite (\S+)", out)
    if end:
        atoms, overlap, work, residual, excess, finite = end.groups()
        result.update(atoms=int(float(atoms)), overlap=float(overlap), work=float(work),
                      residual=float(residual), excess=float(excess))
        nan = nan or finite != "1"
    else:
        result.update(atoms=int(rows[-1][7]) if rows else 0,
                      overlap=max((float(r[6]) for r in rows), default=float("nan")),
                      work=float(rows[-1][3]) if rows else float("nan"),
                      residual=float(rows[-1][4]) if rows else float("nan"),
                      excess=max((float(r[5]) for r in rows), default=float("nan")))
    start = re.search(r"START work (\S+) atoms (\S+)", out)
    result["start_atoms"] = int(float(start.group(2))) if start else None
    result["run_work"] = result["work"] - (float(start.group(1)) if start else 0.0)
    # Over the whole input: the runs' largest overlaps so far (thermo rows,
    # the END line) and, for a run that stopped, its overlap warnings.
    warned = [float(m) for m in re.findall(r"overlaps the [a-z ]+ by (\S+) of its diameter", out)]
    sampled = [float(r[6]) for r in rows if r[6].lower() != "nan"]
    result["overlap"] = max([result["overlap"]] + warned + sampled)
    result["nan"] = nan
    return result


def cases(quick: bool) -> list[tuple[str, tuple[str, float, float]]]:
    s = 0.1 if quick else 1.0
    out = []
    # Timestep at scene scale: the monolayer settles for 0.2 s at t_c/20,
    # then runs 0.2 s at dt = t_c/50 ... t_c/1 of the grain-grain contact
    # (the walls' contacts are sqrt(2) longer).
    for n in (50, 20, 10, 5, 3, 2.5, 2, 1.5, 1):
        out.append((f"monolayer dt = t_c/{n:g}",
                    scene(steps_per_contact=n, settle=0.2 * s, settle_steps_per_contact=20,
                          duration=0.2 * s)))
    # Violent drive at t_c/20: base speed 4 A f from 0.22 to 5.6 m/s.
    for amplitude, frequency in ((1.12e-3, 50), (3e-3, 100), (5e-3, 150), (7e-3, 200)):
        out.append((f"monolayer drive 4Af = {4 * amplitude * frequency:.2f} m/s",
                    scene(amplitude=amplitude, frequency=frequency, steps_per_contact=20,
                          duration=0.3 * s)))
    for e in (0.1, 1.2):
        out.append((f"monolayer walls e = {e}",
                    scene(e_inner=e, e_outer=e, steps_per_contact=20, duration=0.3 * s)))
    # Dense nearly jammed beds at t_c = 3e-4 s, t_c/20 (potentials/hooke_5pct):
    # four layers settled, then a weak drive; five layers pressed by a lid.
    out.append(("four layers (2644), weak drive 0.1 mm",
                scene(grains=2644, t_c=3e-4, steps_per_contact=20, amplitude=1e-4,
                      cloud_top=0.11, settle=0.4 * s, duration=0.2 * s)))
    # Four hcp layers (denser than random close packing), the lid 1 mm above
    # the top layer, the showcase drive (A = 1.51 mm) pressing them into it.
    out.append(("four hcp layers pressed by a lid",
                scene(t_c=3e-4, steps_per_contact=20, amplitude=0.302 * DIAMETER, hcp_layers=4,
                      lid=("gap", 0.001), duration=0.2 * s)))
    # Grains started overlapping: no overlap test at all (overlaps up to a
    # diameter), and an overlap test at 0.994 sigma (up to 0.6%).
    out.append(("overlapping start, any overlap",
                scene(overlap_free=False, cloud_top=0.012, steps_per_contact=20,
                      duration=0.1 * s)))
    out.append(("overlapping start, up to 0.6%",
                scene(overlap_free=0.994, cloud_top=0.012, steps_per_contact=20,
                      duration=0.1 * s)))
    return out


def long_case() -> tuple[str, tuple[str, float, float]]:
    # Four-layer showcase A (e_inner 0.2, e_outer 0.9), potentials/hooke_5pct:
    # t_c = 3e-4 s, dt = t_c/20; 1e7 steps = 150 s.
    lines, dt, t_c = scene(grains=2644, t_c=3e-4, steps_per_contact=20, amplitude=0.302 * DIAMETER,
                           e_inner=0.2, e_outer=0.9, cloud_top=0.11, duration=1e7 * 1.5e-5,
                           thermo=100000)
    return "four-layer showcase A, 1e7 steps", (lines, dt, t_c)


def report(name: str, r: dict[str, Any], steps_expected: int | None = None) -> None:
    status = "finished" if r["finished"] else "stopped"
    rel = r["residual"] / r["run_work"] if r["run_work"] > 0 else float("nan")
    print(f"{name:<38} {status:<9} {r['steps']:>9} {r['overlap']:>8.4f} {rel:>+9.3f} "
          f"{r['excess']:>8.3g} {r['lost']:>5} {'yes' if r['nan'] else 'no':>4} "
          f"{r['cpu']:>7.1f}", flush=True)
    for w in dict.fromkeys(r["warnings"]):
        print(f"    {w[:160]}")
    if r["message"]:
        print(f"    {r['message'][:200]}")


def main() -> None:
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    quick = "--quick" in sys.argv
    build = args[0] if args else os.environ.get("ANNULUS_BUILD_DIR", os.path.join(REPO, "build"))
    lmp = os.path.join(build, "lmp-annulus")
    print("whole-scene stress runs (overlap: largest boundary overlap / diameter; residual: "
          "energy change minus net boundary supply, / base work; excess: largest energy "
          "rise / tolerance of the energy check)")
    print(f"{'case':<38} {'status':<9} {'steps':>9} {'overlap':>8} {'residual':>9} "
          f"{'excess':>8} {'lost':>5} {'NaN':>4} {'CPU s':>7}")
    todo = [] if "--long-only" in sys.argv else cases(quick)
    if not quick and "--no-long" not in sys.argv:
        todo.append(long_case())
    for name, (lines, dt, t_c) in todo:
        r = run_case(lmp, lines, nice=True)
        grains = r["start_atoms"]
        r["lost"] = grains - r["atoms"] if grains is not None else 0
        report(name, r)
        if "1e7" in name and r["cpu"] > 0:
            print(f"    {r['steps'] / r['cpu']:.0f} steps per CPU second, "
                  f"{r['steps'] * grains / r['cpu']:.3g} grain-steps per CPU second")


if __name__ == "__main__":
    main()
