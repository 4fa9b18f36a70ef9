#!/usr/bin/python3
"""Tracers in LAMMPS (docs/annulus_pept.rst, "Tracers in LAMMPS"): the stock
dump recipe run by the project's LAMMPS on grains in free flight, converted
by annulus.lammps_tracers into the tracer trajectory format, must give each
tracer's exact position x0 + v t (no forces act); bad dumps are refused with
the file and line.

    test_lammps_tracers.py BUILD_DIR WORK_DIR
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tools"))
from annulus import lammps_tracers  # noqa: E402
from annulus.fields import InputError  # noqa: E402

# Three grains in free flight (no gravity, no contacts); atoms 1 and 3 are
# the tracers, dumped every 10 steps of 1e-4 s with the recipe's settings.
INPUT = """units si
atom_style sphere
region box block -1 1 -1 1 -1 1
create_box 1 box
create_atoms 1 single 0.1 0.2 0.3
create_atoms 1 single -0.2 0.1 0.0
create_atoms 1 single 0.3 -0.3 0.2
set type 1 diameter 0.005 density 2500
velocity all set 0.5 -0.25 0.125
group tracers id 1 3
fix 1 all nve/sphere
timestep 1e-4
dump tracers tracers custom 10 tracers.dump id x y z
dump_modify tracers sort id time yes format float %.17g
run 100
"""
START = {1: (0.1, 0.2, 0.3), 3: (0.3, -0.3, 0.2)}
VELOCITY = (0.5, -0.25, 0.125)


def refused(call) -> str:
    try:
        call()
    except InputError as e:
        return str(e)
    return ""


def main(argv: list[str]) -> int:
    build, work = (os.path.abspath(a) for a in argv)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    failures: list[str] = []

    def check(ok: bool, what: str) -> None:
        print(("ok   " if ok else "FAIL ") + what, flush=True)
        if not ok:
            failures.append(what)

    with open(os.path.join(work, "in.tracers"), "w") as f:
        f.write(INPUT)
    done = subprocess.run([os.path.join(build, "lmp-annulus"), "-in", "in.tracers", "-log", "none",
                           "-screen", "none"], cwd=work, capture_output=True, text=True)
    if done.returncode != 0:
        print(done.stdout, done.stderr)
        return 1
    dump, out = os.path.join(work, "tracers.dump"), os.path.join(work, "tracers.txt")
    frame = lammps_tracers.Frame(axis=(0.0, 0.0), base=0.0, radii=(0.0175, 0.0725), grains=3,
                                 diameter=0.005)
    lines = lammps_tracers.convert(dump, out, frame)
    check(lines == 22, f"11 snapshots of 2 tracers, {lines} lines")
    with open(out) as f:
        text = f.read().splitlines()
    check(text[0] == "# annulus tracer trajectory 1" and text[5] == "# tracers: 2 interval 0.001"
          and text[6] == "# columns: time id x y z", f"the header: {text[:7]}")
    worst = 0.0
    for line in text[7:]:
        t, atom, *xyz = line.split()
        for x, x0, v in zip(map(float, xyz), START[int(atom)], VELOCITY):
            worst = max(worst, abs(x - (x0 + v * float(t))))
    # Velocity Verlet is exact for free flight up to round-off of 100 steps.
    check(worst < 1e-14, f"positions x0 + v t to round-off (worst {worst:.2g} m)")

    def bad(name: str, text: str) -> str:
        path = os.path.join(work, name)
        with open(path, "w") as f:
            f.write(text)
        return refused(lambda: lammps_tracers.convert(path, path + ".txt", frame))

    with open(dump) as f:
        good = f.read()
    message = bad("header.dump", good.replace("NUMBER OF ATOMS", "NUMBER OF GRAINS", 1))
    check("header.dump:5: expected 'ITEM: NUMBER OF ATOMS'" in message,
          f"a broken header: {message!r}")
    message = bad("columns.dump", good.replace("id x y z", "id xs ys zs"))
    check("needs the columns id x y z" in message, f"scaled columns: {message!r}")
    message = bad("truncated.dump", good[: good.rindex("\n3 ")])
    check("truncated" in message and ":" in message, f"a truncated dump: {message!r}")
    message = bad("one.dump", good[: good.index("ITEM: TIME\n", 10)])
    check("at least two snapshots" in message, f"one snapshot: {message!r}")
    check(not os.path.exists(os.path.join(work, "one.dump.txt")), "nothing written on bad input")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("lammps tracers: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
