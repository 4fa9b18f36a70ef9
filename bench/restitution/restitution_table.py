#!/usr/bin/env python3
"""Benchmark (not a test): restitution error of one boundary contact against
the timestep, for Hooke and Hertz contacts: fix annulus/base against the
stock fix wall/gran zplane with the same contact model, in the same run.

One grain (5 mm, 1.874e-4 kg) hits a static base at normal incidence at
0.3 m/s without gravity; the measured restitution is the ratio of rebound to
impact speed. The contact time t_c is that of the configured restitution
(Hooke closed form; Hertz from the scale-free impact equation). The error
depends on where the contact falls on the timestep grid, so each entry is the
largest |measured/configured - 1| over OFFSETS starting heights spread over
one step of travel, at steps per contact that are not whole numbers.

    bench/restitution/restitution_table.py [build-dir]
"""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from one_contact import HERTZ_K, HOOKE_K, MASS, RADIUS, SPEED, contact_time  # noqa: E402

RESTITUTIONS = (0.2, 0.62, 0.79, 0.91, 1.0, 1.2)
# Steps per contact: not whole numbers, so that a contact's start and end
# fall at different fractions of a step (whole numbers hide the error).
DIVISIONS = (20.3, 50.7, 100.37)
OFFSETS = 12
SURFACES = {
    "annulus/base": "fix surface all annulus/base granular {model} drive sawtooth 0 1",
    "wall/gran (stock)": "fix surface all wall/gran granular {model} damping coeff_restitution "
                         "tangential linear_nohistory 0 0 zplane 0 NULL",
}


def measure(lmp: str, surface: str, law: str, e: float, divisions: float, offset: int) -> float:
    t_c = contact_time(law, e)
    dt = t_c / divisions
    gap = 0.1 * RADIUS + offset * SPEED * dt / OFFSETS
    steps = int((gap / SPEED + 3 * t_c) / dt) + 1
    stiffness = HOOKE_K if law == "hooke" else HERTZ_K
    script = f"""units si
atom_style sphere
atom_modify map array
boundary f f f
comm_modify vel yes
region box block -0.1 0.1 -0.1 0.1 -0.05 0.1
create_box 1 box
pair_style granular
pair_coeff * * hooke 1e5 0.91 damping coeff_restitution tangential linear_nohistory 0 0
timestep {dt!r}
fix integrate all nve/sphere
create_atoms 1 single 0.045 0 {RADIUS + gap!r} units box
set atom 1 diameter {2 * RADIUS!r}
set atom 1 mass {MASS!r}
velocity all set 0 0 {-SPEED!r} units box
{SURFACES[surface].format(model=f"{law} {stiffness!r} {e!r}")}
variable rebound equal vz[1]/{SPEED!r}
run {steps}
print "REBOUND ${{rebound}}"
"""
    with tempfile.NamedTemporaryFile("w", suffix=".in", delete=False) as f:
        f.write(script)
        name = f.name
    try:
        out = subprocess.run([lmp, "-in", name, "-log", "none", "-nocite"], capture_output=True,
                             text=True, check=True).stdout
    finally:
        os.unlink(name)
    rebound = float(next(l for l in out.splitlines() if l.startswith("REBOUND")).split()[1])
    return rebound / e - 1.0


def main() -> None:
    here = os.path.dirname(os.path.abspath(__file__))
    build = sys.argv[1] if len(sys.argv) > 1 else os.environ.get(
        "ANNULUS_BUILD_DIR", os.path.join(here, "..", "..", "build"))
    lmp = os.path.join(build, "lmp-annulus")
    print(f"largest relative restitution error of one base contact over {OFFSETS} offsets")
    header = "".join(f"{'t_c/' + format(d, 'g'):>10}" for d in DIVISIONS)
    print(f"{'law, e':<12}{'annulus/base':>{10 * len(DIVISIONS)}}  |{'wall/gran (stock)':>{10 * len(DIVISIONS)}}")
    print(f"{'':<12}{header}  |{header}")
    for law in ("hooke", "hertz"):
        for e in RESTITUTIONS:
            cells = []
            for surface in SURFACES:
                for d in DIVISIONS:
                    worst = max(abs(measure(lmp, surface, law, e, d, k)) for k in range(OFFSETS))
                    cells.append(f"{100 * worst:>9.3f}%")
            half = len(DIVISIONS)
            print(f"{law + ', ' + str(e):<12}" + "".join(cells[:half]) + "  |" + "".join(cells[half:]))


if __name__ == "__main__":
    main()
