#!/usr/bin/python3
"""Smoke test of tools/annulus-phase-map on the four-layer scene, short:
a 2 x 2 grid e_iw = 0.2, 1.0 by e_ow = 0.6, 1.0 with 50 drive periods of
equilibration and 150 of averaging (3 s, 30 blocks of 5 periods), two
points at once.

1. The sweep is killed (SIGKILL) as soon as its first point is done: its
   children must die with it (no orphan keeps writing), and a torn
   result.json planted in an unfinished point must not count as done.
2. The same command resumes: the done point is skipped, untouched, the rest
   run; the table lists the four points as their result.json files say
   (class, strength, order, wall verdicts), with '# missing: none', and the
   PNG exists.
3. Physics with measured margins, at this length (seeds 1-5, 16 Dec 2026,
   the down-flux classifier of field-file format 2): e_iw 0.2 / e_ow 1.0,
   far above the equal-dissipation line of Eq. 5 (the inner wall dissipates
   more), is counterclockwise (down-flow at the inner wall): the inner wall
   carries down-flow on 13 of 13 bulk rows, mean down-flux 0.74 to 0.90
   (18 to 27 errors), the outer wall is free (0 of 13 rows down,
   mean -0.58 to -0.70), order parameter 1 (strength -2.05 to -2.32);
   e_iw 1.0 / e_ow 0.6, far below it (the outer wall dissipates more), is
   clockwise: the outer wall carries (12 of 12 rows, 1.19 to 1.37, 19 to 25
   errors), the inner wall is free (0 of 12 down, -0.40 to -0.53),
   order 0 (strength 2.40 to 2.65). A wall verdict needs half the bulk rows
   down in all but 0.13% of the resamples of the blocks, so either class
   would fail only if the carrying wall's down-flow lost most of its
   strength over half the bed's height. A mix-up
   of the two walls' restitutions, or of the sign convention of the classes
   or of the order parameter, fails it.
4. --reanalyse (annulus-rolls on the points' field files) runs no point and
   changes no result.json: with each file's own criterion it gives the
   table the sweep wrote; with --name and --wall-band 3 it writes a second
   table beside it and keeps the two clear classes.
5. Bad options fail with a message and a non-zero exit, and a sweep of other
   settings into the same directory is refused.

    test_phase_map.py TOOL BUILD_DIR SCENE WORK_DIR
"""
from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from typing import Any

SHORT = ["--set", "run.equilibration={periods: 50}", "--set", "run.averaging={periods: 150}",
         "--set", "binning.block=50"]
GRID = ["--inner", "0.2,1.0", "--outer", "0.6,1.0", "-j", "2"]
POINTS = {(0.2, 0.6), (0.2, 1.0), (1.0, 0.6), (1.0, 1.0)}
# The class of the two clear points, the wall that carries the down-flow and
# the order parameter's side of 1/2.
EXPECTED = {(0.2, 1.0): ("counterclockwise", "inner_wall", "outer_wall", 1.0),
            (1.0, 0.6): ("clockwise", "outer_wall", "inner_wall", 0.0)}

failures: list[str] = []
# A point by its (e_iw, e_ow), and its result.json.
Key = tuple[float, float]
Result = dict[str, Any]


def check(condition: bool, message: str) -> bool:
    if not condition:
        failures.append(message)
        print("FAIL:", message)
    return condition


def close(text: str, value: float) -> bool:
    """A table's number (text) equals value to 1e-3 (the table's digits)."""
    return abs(float(text) - value) <= 1e-3 * abs(value) + 1e-12


def results_of(out: str) -> dict[Key, tuple[Result, int]]:
    found = {}
    points = os.path.join(out, "points")
    for name in sorted(os.listdir(points)):
        path = os.path.join(points, name, "result.json")
        if os.path.exists(path):
            try:
                with open(path) as f:
                    r = json.load(f)
                found[(r["e_iw"], r["e_ow"])] = (r, os.stat(path).st_mtime_ns)
            except ValueError:
                pass
    return found


def processes_in(directory: str) -> list[int]:
    """Processes whose command line names the directory (the sweep's children)."""
    pids = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                if directory.encode() in f.read():
                    pids.append(int(pid))
        except OSError:
            pass
    return pids


def read_table(path: str) -> tuple[list[str] | None, list[dict[str, str]], str | None]:
    header, rows, missing = None, [], None
    with open(path) as f:
        for line in f:
            if line.startswith("# columns:"):
                header = line.split(":", 1)[1].split()
            elif line.startswith("# missing:"):
                missing = line.split(":", 1)[1].strip()
            elif line.strip() and not line.startswith("#"):
                rows.append(dict(zip(header, line.split())))
    return header, rows, missing


class Setup:
    """The tool, its scene and environment, and the sweep's directory and command."""

    def __init__(self, tool: str, build: str, scene: str, work: str) -> None:
        self.tool, self.scene, self.work = tool, scene, work
        self.env = dict(os.environ, ANNULUS_BUILD_DIR=build)
        self.out = os.path.join(work, "sweep")
        self.command = [tool, scene, "--out", self.out] + GRID + SHORT


def kill_after_first(setup: Setup) -> tuple[dict[Key, tuple[Result, int]], str | None]:
    """1. Kill the sweep after its first point: the points done, and the
    point given a torn result.json (None when all were done)."""
    command, env, out = setup.command, setup.env, setup.out
    sweep = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, text=True)
    first, deadline = None, time.monotonic() + 120
    for line in sweep.stdout:
        print("  first run:", line.rstrip())
        if line.startswith("[1/4]"):
            first = line
            break
        if time.monotonic() > deadline:
            break
    sweep.send_signal(signal.SIGKILL)
    sweep.wait()
    sweep.stdout.close()
    check(first is not None and "FAILED" not in first, f"first point: {first!r}")
    for _ in range(50):
        if not processes_in(out):
            break
        time.sleep(0.1)
    check(not processes_in(out), f"children of the killed sweep still run: {processes_in(out)}")
    done_before = results_of(out)
    check(len(done_before) in (1, 2, 3), f"after the kill, {len(done_before)} points done")
    torn = None
    for e_iw, e_ow in sorted(POINTS - set(done_before)):
        torn = os.path.join(out, "points", f"ei{e_iw:g}_eo{e_ow:g}")
        os.makedirs(torn, exist_ok=True)
        with open(os.path.join(torn, "result.json"), "w") as f:
            f.write('{"e_iw": %g, "e_ow": %g, "class": "clockwise", "stren' % (e_iw, e_ow))
        break
    return done_before, torn


def resume(setup: Setup, done_before: dict[Key, tuple[Result, int]],
           torn: str | None) -> tuple[dict[Key, tuple[Result, int]], list[dict[str, str]]] | None:
    """2. Resume: the points done and the table's rows (None when the
    resumed sweep failed)."""
    command, env, out = setup.command, setup.env, setup.out
    done = subprocess.run(command, env=env, capture_output=True, text=True, timeout=300)
    print(done.stdout)
    if not check(done.returncode == 0, f"resumed sweep exit {done.returncode}: {done.stderr}"):
        return None
    check(f"{len(done_before)} done before, {4 - len(done_before)} to run" in done.stdout,
          "the resumed sweep does not report the points done before")
    check(done.stdout.count("(done before, skipped)") == len(done_before),
          "skipped lines do not match the points done before")
    after = results_of(out)
    check(set(after) == POINTS, f"points done after resuming: {sorted(after)}")
    for key, (result, stamp) in done_before.items():
        check(after[key][1] == stamp and after[key][0] == result,
              f"point {key} was redone although it was done")
    if torn is not None:
        with open(os.path.join(torn, "result.json")) as f:
            check(json.load(f)["signature"]["seed"] == 1, "the torn result.json was kept")

    header, rows, missing = read_table(os.path.join(out, "phase_map.txt"))
    check(header is not None and header[:5] == ["e_iw", "e_ow", "class", "strength", "error"],
          f"table columns {header}")
    check(missing == "none", f"table '# missing: {missing}'")
    check(len(rows) == 4, f"table has {len(rows)} rows")
    for row in rows:
        key = (float(row["e_iw"]), float(row["e_ow"]))
        r = after.get(key, ({}, 0))[0]
        check(row["class"] == r.get("class") and
              close(row["strength"], r.get("strength", 1e300)) and
              close(row["order"], r.get("order", 1e300)) and
              row["inner_wall"] == r.get("inner_wall", {}).get("verdict") and
              row["outer_wall"] == r.get("outer_wall", {}).get("verdict") and
              int(row["cells"]) == r.get("cells") and
              int(row["samples"]) == r.get("samples") == 1500,
              f"table row {row} disagrees with result.json {r}")
    png = os.path.join(out, "phase_map.png")
    with open(png, "rb") as f:
        check(f.read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(png) > 20000,
              f"{png} is not a PNG of a figure")
    return after, rows


def check_classes(after: dict[Key, tuple[Result, int]]) -> None:
    """3. The classes of the two clear points."""
    for key, (name, carrying, free, order) in EXPECTED.items():
        r = after[key][0]
        down = r[carrying]
        margin = down["mean_down_flux"] / down["error"] if down["error"] > 0 else 0.0
        print(f"  e_iw {key[0]:g} e_ow {key[1]:g}: {r['class']}, order {r['order']:.3g} +- "
              f"{r['order_error']:.2g}, strength {r['strength']:.4g} +- {r['error']:.2g}; "
              f"{carrying} {down['verdict']} ({down['down']}/{down['rows']} rows down, "
              f"mean down-flux {down['mean_down_flux']:.3g}, {margin:.1f} errors), {free} "
              f"{r[free]['verdict']}")
        check(r["class"] == name, f"e_iw {key[0]:g} e_ow {key[1]:g}: {r['class']}, "
              f"expected {name}")
        check(down["verdict"] == "carries" and r[free]["verdict"] == "free",
              f"e_iw {key[0]:g} e_ow {key[1]:g}: {carrying} {down['verdict']}, {free} "
              f"{r[free]['verdict']}; expected carries and free")
        check(abs(r["order"] - order) < 0.2, f"e_iw {key[0]:g} e_ow {key[1]:g}: order "
              f"parameter {r['order']:.3g}, expected near {order:g}")


def check_rerun(setup: Setup) -> None:
    """A second resume has nothing to run and rewrites the same table."""
    command, env = setup.command, setup.env
    again = subprocess.run(command, env=env, capture_output=True, text=True, timeout=60)
    check(again.returncode == 0 and "4 done before, 0 to run" in again.stdout,
          f"a complete sweep rerun: exit {again.returncode}, {again.stdout[-300:]}")


def check_reanalysis(setup: Setup, rows: list[dict[str, str]]) -> None:
    """4. The reanalysis: no point is run or changed."""
    tool, env, out = setup.tool, setup.env, setup.out
    stamps = {key: stamp for key, (_, stamp) in results_of(out).items()}
    same = subprocess.run([tool, "--reanalyse", "--out", out], env=env, capture_output=True,
                          text=True, timeout=60)
    check(same.returncode == 0 and "4 points reanalysed" in same.stdout,
          f"--reanalyse: exit {same.returncode}, {same.stdout[-300:]} {same.stderr}")
    _, again_rows, _ = read_table(os.path.join(out, "phase_map.txt"))
    by_point = lambda table: {(r["e_iw"], r["e_ow"]): r for r in table}
    before, again = by_point(rows), by_point(again_rows)
    for key, row in before.items():
        other = again.get(key, {})
        # The header and annulus-rolls --json round differently (6 and 8 digits).
        check(all(other.get(k) == row[k] for k in ("class", "inner_wall", "outer_wall", "cells",
                                                   "eddies")) and
              all(close(other.get(k, "inf"), float(row[k])) for k in ("strength", "order",
                                                                       "psi_pos", "psi_neg")),
              f"--reanalyse with each file's own criterion changed point {key}: {row} -> "
              f"{other}")
    with open(os.path.join(out, "phase_map.txt")) as f:
        table = f.read()
    wider = subprocess.run([tool, "--reanalyse", "--out", out, "--name", "wall_band_3",
                            "--wall-band", "3"], env=env, capture_output=True, text=True,
                           timeout=60)
    _, wide_rows, _ = read_table(os.path.join(out, "wall_band_3.txt"))
    classes = {(float(r["e_iw"]), float(r["e_ow"])): r["class"] for r in wide_rows}
    check(wider.returncode == 0 and all(classes.get(k) == v[0] for k, v in EXPECTED.items())
          and os.path.getsize(os.path.join(out, "wall_band_3.png")) > 20000,
          f"--reanalyse --wall-band 3: exit {wider.returncode}, classes {classes}, "
          f"{wider.stderr}")
    with open(os.path.join(out, "wall_band_3.txt")) as f:
        check("annulus-rolls --json --wall-band 3 (criterion: wall_band 3 " in f.read(),
              "the reanalysed table does not name its criterion")
    with open(os.path.join(out, "phase_map.txt")) as f:
        check(f.read() == table, "--reanalyse --name changed phase_map.txt")
    check({key: stamp for key, (_, stamp) in results_of(out).items()} == stamps,
          "--reanalyse changed a point's result.json")
    check(not processes_in(out), "--reanalyse left processes behind")


def check_bad_options(setup: Setup) -> None:
    """5. Bad options, and a sweep of other settings into the same directory."""
    tool, scene, work, env, command = (setup.tool, setup.scene, setup.work, setup.env,
                                       setup.command)
    bad = [
        (["--grid", "0.2,abc"], "'abc' is not a number"),
        (["--inner=-0.5"], "finite number >= 0"),
        (["--grid", "0.2,0.2"], "given twice"),
        (["--grid", "0.2:1.0:x"], "LO:HI:COUNT"),
        (["--grid", "0.2", "--inner", "0.4"], "--grid sets both axes"),
        (["-j", "0"], "must be >= 1"),
        (["--engine", "gromacs"], "invalid choice"),
        (["--contact-time", "1e-4"], "only with --engine lammps"),
        (["--engine", "lammps", "--contact-time=-1"], "must be > 0"),
        (["--set", "restitution.inner=0.3"], "sets this key itself"),
        (["--set", "run.averaging"], "KEY=VALUE"),
        (["--wall-band", "3"], "only with --reanalyse"),
        (["--reanalyse"], "give no SCENE"),
        (["--name", "a/b"], "without '/'"),
    ]
    other = os.path.join(work, "bad")
    for options, message in bad:
        r = subprocess.run([tool, scene, "--out", other] + options, env=env,
                           capture_output=True, text=True, timeout=30)
        check(r.returncode != 0 and message in r.stderr,
              f"{options}: exit {r.returncode}, stderr {r.stderr.strip()!r}, expected "
              f"'{message}'")
    r = subprocess.run([tool, os.path.join(work, "no-such.yaml"), "--out", other], env=env,
                       capture_output=True, text=True, timeout=30)
    check(r.returncode != 0 and "no scene file" in r.stderr, f"missing scene: {r.stderr!r}")
    r = subprocess.run(command + ["--seed", "2"], env=env, capture_output=True, text=True,
                       timeout=30)
    check(r.returncode != 0 and "other settings (seed differ)" in r.stderr,
          f"other settings into the same directory: exit {r.returncode}, {r.stderr!r}")
    # A value the engine refuses: the point fails, with the engine's message.
    r = subprocess.run([tool, scene, "--out", os.path.join(work, "refused"), "--grid", "0.5",
                        "--set", "run.averaging=abc"], env=env, capture_output=True, text=True,
                       timeout=60)
    check(r.returncode == 1 and "annulus-edmd: error" in r.stderr and
          "1 point(s) failed" in r.stderr, f"an engine error: exit {r.returncode}, {r.stderr!r}")


def main() -> int:
    setup = Setup(*sys.argv[1:5])
    shutil.rmtree(setup.work, ignore_errors=True)
    os.makedirs(setup.work)
    done_before, torn = kill_after_first(setup)
    resumed = resume(setup, done_before, torn)
    if resumed is None:
        return 1
    after, rows = resumed
    check_classes(after)
    check_rerun(setup)
    check_reanalysis(setup, rows)
    check_bad_options(setup)
    print("phase map smoke test: " + ("all checks passed" if not failures else
                                      f"{len(failures)} check(s) failed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
