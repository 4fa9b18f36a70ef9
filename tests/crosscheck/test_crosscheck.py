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

Then (issue 15, item 17) two short runs (10 periods of equilibration, 15 of
averaging) whose log interval does not divide the averaging: 4 periods (the
equilibration is 2.5 intervals) and 50 periods (longer than the averaging:
one interval). Both energy budgets must cover the same window, the whole
averaging window, with the same intervals, and report.json must be strict
JSON (no NaN: a missing value is null), read with a parser that refuses
NaN and Infinity.
"""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from typing import Any, NoReturn


def strict_json(path: str) -> Any:
    """report.json read by a strict parser: NaN, Infinity and -Infinity are
    not JSON (jq and most parsers refuse them)."""
    def refuse(constant: str) -> NoReturn:
        raise ValueError(f"{path}: {constant} is not JSON")
    with open(path) as f:
        return json.loads(f.read(), parse_constant=refuse)


def run_tool(tool: str, env: dict[str, str], scene: str, out: str, extra: list[str],
             sets: list[tuple[str, str]]) -> Any:
    arguments = []
    for key, value in sets:
        arguments += ["--set", f"{key}={value}"]
    done = subprocess.run([tool, scene, "--out", out] + extra + arguments, env=env,
                          capture_output=True, text=True)
    print(done.stdout)
    if done.returncode != 0:
        print(done.stderr)
        return None
    return strict_json(os.path.join(out, "report.json"))


def check_windows(report: dict[str, Any], label: str, t_eq: float, averaging: float,
                  intervals: int, whole: int) -> list[str]:
    """issue 15, item 17: the same window and blocks on both sides."""
    failures = []
    soft, hard = report["power"]["soft"], report["power"]["hard"]
    for side, b in (("soft", soft), ("hard", hard)):
        if "window" not in b:
            failures.append(f"{label}: {side} budget without its window (over {b.get('span')} s)")
            continue
        if not (abs(b["window"][0] - t_eq) < 1e-9 and
                abs(b["window"][1] - (t_eq + averaging)) < 1e-9):
            failures.append(f"{label}: {side} budget over {b['window']}, not the averaging "
                            f"window [{t_eq}, {t_eq + averaging}]")
        if (b["intervals"], b["whole_intervals"]) != (intervals, whole):
            failures.append(f"{label}: {side} budget over {b['intervals']} intervals "
                            f"({b['whole_intervals']} whole), expected {intervals} ({whole})")
        for term in ("work", "base", "inner", "outer", "grain"):
            mean, error = b[term]
            if not isinstance(mean, float):
                failures.append(f"{label}: {side} {term} has no mean power ({mean})")
            if whole >= 2 and not isinstance(error, float):
                failures.append(f"{label}: {side} {term} has no error with {whole} intervals")
            if whole < 2 and error is not None:
                failures.append(f"{label}: {side} {term} error {error} from {whole} intervals "
                                "(null expected)")
    return failures


def main() -> int:
    tool, build, scene, out = sys.argv[1:5]
    extra = sys.argv[5:]    # e.g. --contact-time 2e-3 to see it fail
    env = dict(os.environ, ANNULUS_BUILD_DIR=build)
    try:
        report = run_tool(tool, env, scene, out, extra, [
            ("run.equilibration", "{periods: 10}"), ("run.averaging", "{periods: 50}"),
            ("binning.block", "50"), ("binning.dr", "1"), ("binning.dz", "1"),
            ("output.log_interval", "{periods: 2.5}")])
    except ValueError as e:
        print("FAILED:", e)
        return 1
    if report is None:
        return 1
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
    failures += check_windows(report, "log interval 2.5 periods", 0.2, 1.0, 20, 20)

    # issue 15, item 17: log intervals that do not divide the averaging.
    short = [("run.equilibration", "{periods: 10}"), ("run.averaging", "{periods: 15}"),
             ("binning.block", "50"), ("binning.dr", "2"), ("binning.dz", "2")]
    for periods, intervals, whole in ((4, 4, 3), (50, 1, 0)):
        label = f"log interval {periods} periods"
        try:
            report = run_tool(tool, env, scene, f"{out}-log-{periods}", extra,
                              short + [("output.log_interval", f"{{periods: {periods}}}")])
        except ValueError as e:
            failures.append(f"{label}: {e}")
            continue
        if report is None:
            failures.append(f"{label}: the tool failed")
            continue
        failures += check_windows(report, label, 0.2, 0.3, intervals, whole)
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
