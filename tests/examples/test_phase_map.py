#!/usr/bin/python3
"""Smoke test of tools/annulus-phase-map on the four-layer scene, short:
a 2 x 2 grid e_iw = 0.2, 1.0 by e_ow = 0.6, 1.0 with 50 drive periods of
equilibration and 150 of averaging (3 s, 30 blocks of 5 periods), two
points at once.

1. The sweep is killed (SIGKILL) as soon as its first point is done: its
   children must die with it (no orphan keeps writing), and a torn
   result.json planted in an unfinished point must not count as done.
2. The same command resumes: the done point is skipped, untouched, the rest
   run; the table lists the four points as their result.json files say, with
   '# missing: none', and the PNG exists.
3. Physics with measured margins, at this length (seeds 1-5, 14 Dec 2026):
   e_iw 0.2 / e_ow 1.0, far above the equal-dissipation line of Eq. 5 (the
   inner wall dissipates more), is counterclockwise (down-flow at the inner
   wall), strength -2.05 to -2.33 with |strength| / error 19-25; e_iw 1.0 /
   e_ow 0.6, far below it (the outer wall dissipates more), is clockwise,
   strength 2.42 to 2.65 with 18-31 errors. The classifier needs 5 errors,
   so either class would fail only if the roll lost three quarters of its
   strength; the spread of the strength over the seeds (sd 0.11 and 0.10)
   matches the block errors (0.08-0.14). A mix-up of the two walls'
   restitutions, or of the sign convention of the classes, fails it.
4. Bad options fail with a message and a non-zero exit, and a sweep of other
   settings into the same directory is refused.

    test_phase_map.py TOOL BUILD_DIR SCENE WORK_DIR
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

SHORT = ["--set", "run.equilibration={periods: 50}", "--set", "run.averaging={periods: 150}",
         "--set", "binning.block=50"]
GRID = ["--inner", "0.2,1.0", "--outer", "0.6,1.0", "-j", "2"]
POINTS = {(0.2, 0.6), (0.2, 1.0), (1.0, 0.6), (1.0, 1.0)}
EXPECTED = {(0.2, 1.0): "counterclockwise", (1.0, 0.6): "clockwise"}

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)
    return condition


def results_of(out):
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


def processes_in(directory):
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


def read_table(path):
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


def main():
    tool, build, scene, work = sys.argv[1:5]
    env = dict(os.environ, ANNULUS_BUILD_DIR=build)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "sweep")
    command = [tool, scene, "--out", out] + GRID + SHORT

    # 1. Kill the sweep after its first point.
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

    # 2. Resume.
    done = subprocess.run(command, env=env, capture_output=True, text=True, timeout=300)
    print(done.stdout)
    if not check(done.returncode == 0, f"resumed sweep exit {done.returncode}: {done.stderr}"):
        return 1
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
              abs(float(row["strength"]) - r.get("strength", 1e300)) <=
              1e-5 * abs(r.get("strength", 0)) + 1e-12 and
              int(row["samples"]) == r.get("samples") == 1500,
              f"table row {row} disagrees with result.json {r}")
    png = os.path.join(out, "phase_map.png")
    with open(png, "rb") as f:
        check(f.read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(png) > 20000,
              f"{png} is not a PNG of a figure")

    # 3. The classes of the two clear points.
    for key, name in EXPECTED.items():
        r = after[key][0]
        margin = abs(r["strength"]) / r["error"] if r["error"] > 0 else 0.0
        print(f"  e_iw {key[0]:g} e_ow {key[1]:g}: {r['class']}, strength {r['strength']:.4g} "
              f"+- {r['error']:.2g} ({margin:.1f} errors)")
        check(r["class"] == name, f"e_iw {key[0]:g} e_ow {key[1]:g}: {r['class']}, "
              f"expected {name}")

    # A second resume has nothing to run and rewrites the same table.
    again = subprocess.run(command, env=env, capture_output=True, text=True, timeout=60)
    check(again.returncode == 0 and "4 done before, 0 to run" in again.stdout,
          f"a complete sweep rerun: exit {again.returncode}, {again.stdout[-300:]}")

    # 4. Bad options.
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

    print("phase map smoke test: " + ("all checks passed" if not failures else
                                      f"{len(failures)} check(s) failed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
