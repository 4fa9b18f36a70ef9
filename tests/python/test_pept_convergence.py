#!/usr/bin/python3
"""Virtual PEPT converges to the exact fields (issue 13, item 4): six
tracers of the monolayer followed by annulus-edmd every 0.2 ms for 40 s
with no position error, analysed by annulus-pept (lags of 1-3 events, the
MSD model with its tau^3 term, the error known to be 0), give the density,
velocity and temperature fields of the same run's fix-annulus/ave-style
field file within their error bars: the reduced chi^2 of every compared
profile and field is at most 2.5. With 10 blocks the error bars are
themselves uncertain by about 25%, and runs of this kind gave 0.6-1.9.
The default fit over lags of 1-10 events is biased low by the collisions
within its longest lag (40% in T_z next to the base at 0.5-ms sampling,
chi^2 ~ 10^3; 6.8 here): the test checks that it exceeds the bound, so
that the comparison can fail.

    test_pept_convergence.py BUILD_DIR SCENE WORK_DIR
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tools"))
import annulus  # noqa: E402
from annulus import crosscheck  # noqa: E402
import numpy as np  # noqa: E402

COMPARED = ("eta(z)", "T_z(z)", "T_x(z)", "eta(r, z)", "v_r(r, z)", "v_z(r, z)", "T2_z(r, z)",
            "T2_x(r, z)")
BOUND = 2.5


def analyse(trajectory: str, exact: str, out: str, options: list[str]) -> dict[str, float]:
    subprocess.run([sys.executable, os.path.join(REPO, "tools", "annulus-pept"), "analyse",
                    trajectory, "-o", out, "--like", exact] + options, check=True,
                   stdout=subprocess.DEVNULL)
    rows, _, _ = crosscheck.field_comparisons(annulus.read_fields(out), annulus.read_fields(exact),
                                              np)
    return {r["name"]: r["chi2"] for r in rows if r["n"] > 0}


def main(argv: list[str]) -> int:
    build, scene, work = (os.path.abspath(a) for a in argv)
    shutil.rmtree(work, ignore_errors=True)
    run = os.path.join(work, "run")
    subprocess.run([os.path.join(build, "annulus-edmd"), scene, "-q", "-o", run,
                    "--set", "run.averaging=40", "--set", "binning.block=40",
                    "--set", "output.tracers=tracers.txt",
                    "--set", "output.tracer_ids=[0, 111, 222, 333, 444, 555]",
                    "--set", "output.tracer_interval=0.0002", "--set", "output.snapshot=none",
                    "--set", "output.data_file=none"], check=True)
    trajectory, exact = os.path.join(run, "tracers.txt"), os.path.join(run, "fields.txt")
    failures = []
    chi2 = analyse(trajectory, exact, os.path.join(work, "pept", "fields.txt"),
                   ["--lags", "3", "--cubic", "--error", "0"])
    for name in COMPARED:
        ok = chi2.get(name, np.inf) <= BOUND
        print(("ok   " if ok else "FAIL ") + f"{name}: chi2 {chi2.get(name)} (at most {BOUND})")
        if not ok:
            failures.append(name)
    biased = analyse(trajectory, exact, os.path.join(work, "pept-long-lags", "fields.txt"), [])
    ok = biased["T2_z(r, z)"] > BOUND
    print(("ok   " if ok else "FAIL ") + "the default long-lag fit is seen biased: T2_z(r, z) chi2 "
          f"{biased['T2_z(r, z)']:.3g} (> {BOUND})")
    if not ok:
        failures.append("biased estimator not detected")
    os.remove(trajectory)    # 100 MB
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("pept convergence: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
