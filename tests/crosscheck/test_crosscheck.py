#!/usr/bin/python3
"""The cross-check of soft spheres (LAMMPS and the plugin) against hard
spheres (annulus-edmd) on the monolayer scene, short: 10 drive periods of
equilibration, 50 of averaging (1 s), bins of one grain diameter, 10 blocks
of 5 periods. Both runs start from the same state; after a few collisions
their trajectories are independent, so the differences should be
statistical. With the standard errors of both runs (10 blocks, Student-t
on 9 degrees of freedom: a ratio's variance is 9/7 = 1.29), the mean of
(difference / combined error)^2 over n values is ~1.29 with sd
1.29 sqrt(2/n) plus the heavier tails: the bounds are 5 such sd.
Measured on this machine (14 Dec 2026): chi2 0.60 for eta(z) (n = 10),
1.36 for T_z(z), 1.13 for eta(r, z) (n = 110), 1.02 for T2_z(r, z); power
z-scores below 0.5. A difference between the soft-sphere fixes and the
engine (drive phase, restitution, wall geometry) shows up as chi2 of many
and power z-scores of many.

    test_crosscheck.py TOOL BUILD_DIR SCENE OUT_DIR [tool options]

Soft contacts fail it: with --contact-time 2e-3 (20 times longer contacts,
overlaps above 5% of sigma) eta(z) gives chi2 18.7 and T_z(z) 4.65 against
bounds of 4.2, and the base's work and the grain dissipation z-scores of
-3.1 and -4.3.
"""
import json
import math
import os
import subprocess
import sys


def main():
    tool, build, scene, out = sys.argv[1:5]
    extra = sys.argv[5:]    # e.g. --contact-time 2e-3 to see it fail
    env = dict(os.environ, ANNULUS_BUILD_DIR=build)
    done = subprocess.run(
        [tool, scene, "--out", out] + extra + [
         "--set", "run.equilibration={periods: 10}", "--set", "run.averaging={periods: 50}",
         "--set", "binning.block=50", "--set", "binning.dr=1", "--set", "binning.dz=1",
         "--set", "output.log_interval={periods: 2.5}"],
        env=env, capture_output=True, text=True)
    print(done.stdout)
    if done.returncode != 0:
        print(done.stderr)
        return 1
    with open(os.path.join(out, "report.json")) as f:
        report = json.load(f)
    failures = []
    inflation = 9.0 / 7.0
    for field in report["fields"]:
        n = field["n"]
        if n < 5:
            failures.append(f"{field['name']}: only {n} values to compare")
            continue
        bound = inflation * (1.0 + 5.0 * math.sqrt(2.0 / n))
        if not field["chi2"] <= bound:
            failures.append(f"{field['name']}: chi2 {field['chi2']:.3g} > {bound:.3g}")
    for term in ("work", "base", "inner", "outer", "grain"):
        (a, ea), (b, eb) = report["power"]["soft"][term], report["power"]["hard"][term]
        z = (a - b) / math.hypot(ea, eb)
        if not abs(z) <= 5.0:
            failures.append(f"power {term}: soft {a:.4g} +- {ea:.2g}, hard {b:.4g} +- {eb:.2g} "
                            f"(z = {z:.2g})")
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
