"""annulus-sweep: a parameter study over any scene keys, one run per point,
on this machine or as Slurm job arrays, with a table of each point's roll
class, order parameter, strength, up-flow radius, power terms and CPU time
(docs/annulus_sweep.rst).

    tools/annulus-sweep run SWEEP_FILE [--out DIR] [--backend local|slurm] [-j N]
        [--throttle K] [--sbatch OPTION ...] [--wait] [--poll S] [--check]
    tools/annulus-sweep resume DIR [--backend local|slurm] [-j N] [--throttle K]
        [--sbatch OPTION ...] [--wait] [--poll S]
    tools/annulus-sweep status DIR [--json]
    tools/annulus-sweep table DIR
    tools/annulus-sweep stop DIR

The sweep file (YAML, or JSON) names the scene, the engine, the overrides of
every point and the swept keys with their values; every point is checked
with annulus-edmd --check before anything runs. A point runs in
DIR/points/NAME/ and is done when its result.json exists (written
atomically); run and resume run (locally) or submit (Slurm) only the points
that are not done, and not queued. DIR holds the settings (sweep.json, which
a later run must match, and plan.json), so that a Slurm task, run on any
machine of the cluster, runs its point from DIR alone.

Needs the project's build (annulus-edmd, and lmp-annulus for engine lammps,
in ANNULUS_BUILD_DIR, default <repo>/build), python3-numpy,
python3-matplotlib, python3-yaml for a YAML sweep file, and for the Slurm
backend Slurm's client commands (sbatch, squeue, sinfo, scancel).
"""
from __future__ import annotations

import argparse
import concurrent.futures
import hashlib
import json
import os
import shlex
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from types import FrameType
from typing import Any

from . import slurm, sweep_output
from .sweep_file import Spec, point_label, point_names, read_spec
from .sweep_run import (RESULT_VERSION, Point, Progress, SweepError, UsageError, check_settings,
                        describe, executables, load_result, plan_steps, python_ok, read_json,
                        run_logged, run_points, scene_arguments, write_atomically, yaml_text)

PROG = "annulus-sweep"
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LAUNCHER = os.path.join(REPO, "tools", "annulus-sweep")
PLAN, SETTINGS, POINT = "plan.json", "sweep.json", "point.json"
ATTEMPT, FAILED = "attempt.json", "failed.json"
STATES = ("done", "running", "pending", "failed", "missing")


class Settings:
    """What the commands of a point need, from plan.json."""

    def __init__(self, plan: dict[str, Any]) -> None:
        self.scene, self.set, self.seed = plan["scene"], plan["set"], plan["seed"]
        self.engine = plan["engine"]
        lammps = plan["lammps"]
        self.law, self.contact_time = lammps.get("law"), lammps.get("contact_time")
        self.steps_per_contact = lammps.get("steps_per_contact")
        self.ranks = lammps.get("ranks", 1)
        self.mpirun = shlex.split(lammps.get("mpirun", "mpirun -np {ranks}"))


# --------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------

def execution_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--backend", choices=("local", "slurm"),
                        help="run the points here (local, the default of run) or submit them "
                             "to Slurm as job arrays (resume: the backend of the last run)")
    parser.add_argument("-j", "--jobs", type=int, metavar="N",
                        help=f"local: points run at once (default: the cores, {os.cpu_count()})")
    parser.add_argument("--throttle", type=int, metavar="K",
                        help="slurm: array tasks running at once (sbatch --array=...%%K; "
                             "default: the sweep file's slurm.throttle, else no limit)")
    parser.add_argument("--sbatch", action="append", default=[], metavar="OPTION",
                        help="slurm: one more sbatch option for the points, e.g. "
                             "--sbatch=--time=4:00:00 (may be repeated)")
    parser.add_argument("--wait", action="store_true",
                        help="slurm: wait for the tasks, then write the table")
    parser.add_argument("--poll", type=float, default=10.0, metavar="S",
                        help="slurm: seconds between looks at the queue with --wait "
                             "(default 10)")


def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=PROG, allow_abbrev=False,
        description="A parameter study over any scene keys, run here or on a Slurm cluster "
                    "(docs/annulus_sweep.rst).")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    run = sub.add_parser("run", help="check the sweep file, then run or submit its points",
                         allow_abbrev=False)
    run.add_argument("sweep", metavar="SWEEP_FILE", help="the sweep file (YAML or JSON)")
    run.add_argument("--out", "-o", metavar="DIR",
                     help="the sweep's directory (default: ./NAME for SWEEP_FILE NAME.yaml); "
                          "on a cluster, on its shared file system")
    run.add_argument("--check", action="store_true",
                     help="check the sweep file and every point with annulus-edmd --check, "
                          "then stop")
    execution_options(run)
    resume = sub.add_parser("resume", allow_abbrev=False,
                            help="run or submit the points of DIR that are not done and not "
                                 "queued, with DIR's saved settings")
    resume.add_argument("dir", metavar="DIR")
    execution_options(resume)
    status = sub.add_parser("status", allow_abbrev=False,
                            help="done, running, pending, failed and missing points")
    status.add_argument("dir", metavar="DIR")
    status.add_argument("--json", action="store_true", help="print the states as JSON")
    table = sub.add_parser("table", allow_abbrev=False,
                           help="write the table, results.json and figure of the done points")
    table.add_argument("dir", metavar="DIR")
    stop = sub.add_parser("stop", allow_abbrev=False,
                          help="cancel the sweep's queued Slurm tasks and stop its local run")
    stop.add_argument("dir", metavar="DIR")
    task = sub.add_parser("task", allow_abbrev=False,
                          help="(run by a Slurm array task) run one point of DIR")
    task.add_argument("dir", metavar="DIR")
    task.add_argument("list", metavar="LIST")
    task.add_argument("index", type=int, metavar="INDEX")
    return parser


def check_execution(args: argparse.Namespace, backend: str) -> None:
    """The options of the backend, with -j's default; UsageError on a bad one."""
    args.backend = backend
    local_only = {"-j": args.jobs}
    slurm_only = {"--throttle": args.throttle, "--sbatch": args.sbatch or None,
                  "--wait": args.wait or None}
    wrong = [k for k, v in (slurm_only if backend == "local" else local_only).items()
             if v is not None]
    if wrong:
        raise UsageError(f"{', '.join(wrong)}: not with --backend {backend}")
    if args.jobs is None:
        args.jobs = os.cpu_count() or 1
    if args.jobs < 1:
        raise UsageError(f"-j/--jobs must be >= 1 (got {args.jobs})")
    if args.throttle is not None and args.throttle < 1:
        raise UsageError(f"--throttle must be >= 1 (got {args.throttle})")
    if not args.poll > 0:
        raise UsageError(f"--poll must be > 0 (got {args.poll:g})")
    for option in args.sbatch:
        if not option.startswith("-"):
            raise UsageError(f"--sbatch {option}: an sbatch option starts with '-' (give it "
                             "as --sbatch=--time=4:00:00)")


# --------------------------------------------------------------------------
# Settings, plan and points
# --------------------------------------------------------------------------

def digest(path: str) -> str:
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def signature(spec: Spec) -> dict[str, Any]:
    """What makes two sweeps' points interchangeable (DIR/sweep.json)."""
    out = {"tool": PROG, "scene": os.path.basename(spec.scene),
           "scene_sha256": digest(spec.scene),
           "set": sorted(f"{k}={yaml_text(v)}" for k, v in spec.set.items()),
           "seed": spec.seed, "engine": spec.engine, "keys": spec.keys,
           "result_version": RESULT_VERSION}
    if spec.engine == "lammps":
        out.update({k: spec.lammps[k] for k in ("law", "contact_time", "steps_per_contact")})
    return out


def make_plan(spec: Spec, build: str, backend: str) -> dict[str, Any]:
    """DIR/plan.json: everything a point's run needs, and the points."""
    names = point_names(spec.keys, spec.points)
    return {"tool": PROG, "sweep_file": spec.path, "sweep_text": spec.text,
            "description": spec.description, "scene": spec.scene, "engine": spec.engine,
            "seed": spec.seed, "set": [f"{k}={yaml_text(v)}" for k, v in spec.set.items()],
            "keys": spec.keys, "lammps": spec.lammps if spec.engine == "lammps" else {},
            "slurm": spec.slurm, "build": build, "python": sys.executable,
            "launcher": LAUNCHER, "backend": backend,
            "points": [{"name": n, "values": v} for n, v in zip(names, spec.points)]}


def new_point(out: str, name: str, values: dict[str, Any]) -> Point:
    return Point(values, name, os.path.join(out, "points", name))


def make_points(out: str, plan: dict[str, Any], sign: dict[str, Any]) -> list[Point]:
    """The plan's points with their commands and (when done) results."""
    exes = executables(plan["build"])
    settings = Settings(plan)
    points = []
    for entry in plan["points"]:
        p = new_point(out, entry["name"], entry["values"])
        plan_steps(settings, p, exes["annulus-edmd"], exes["lmp-annulus"])
        p.result = load_result(p, sign)
        points.append(p)
    return points


def write_point_files(out: str, plan: dict[str, Any]) -> None:
    """DIR/points/NAME/point.json: the values a task runs NAME with."""
    for entry in plan["points"]:
        directory = os.path.join(out, "points", entry["name"])
        os.makedirs(directory, exist_ok=True)
        if read_json(os.path.join(directory, POINT)) != entry:
            write_atomically(os.path.join(directory, POINT), json.dumps(entry, indent=1) + "\n")


def load_sweep(out: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """DIR's plan and settings; SweepError when DIR holds no sweep or its
    scene changed."""
    plan, sign = read_json(os.path.join(out, PLAN)), read_json(os.path.join(out, SETTINGS))
    if plan is None or sign is None or plan.get("tool") != PROG:
        raise SweepError(f"{out}: no readable plan.json and sweep.json of {PROG}: not the "
                         "directory of a sweep (run 'annulus-sweep run SWEEP_FILE --out DIR' "
                         "first)")
    try:
        same = digest(plan["scene"]) == sign["scene_sha256"]
    except OSError as error:
        raise SweepError(f"{out}: the sweep's scene {plan['scene']}: {error.strerror}") from None
    if not same:
        raise SweepError(f"{out}: the scene file {plan['scene']} changed since the sweep was "
                         "set up (scene_sha256 differs): restore it, or start a new sweep "
                         "in another DIR")
    return plan, sign


def build_dir(plan: dict[str, Any] | None = None) -> str:
    if "ANNULUS_BUILD_DIR" in os.environ or plan is None:
        return os.path.abspath(os.environ.get("ANNULUS_BUILD_DIR", os.path.join(REPO, "build")))
    return plan["build"]


def check_build(build: str, engine: str) -> None:
    exes = executables(build)
    for name in ["annulus-edmd"] + (["lmp-annulus"] if engine == "lammps" else []):
        if not os.access(exes[name], os.X_OK):
            raise SweepError(f"no {exes[name]} (build the project: tools/setup.sh, or set "
                             "ANNULUS_BUILD_DIR)")


def check_point(edmd: str, settings: Settings, point: Point, scratch: str) -> str | None:
    """annulus-edmd --check on the point's scene and overrides: None, or the
    engine's message."""
    command = [edmd] + scene_arguments(settings, point, os.path.join(scratch, point.name)) + [
        "--set", "output.fields=fields.txt", "--check"]
    done = subprocess.run(command, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    if done.returncode == 0:
        return None
    message = done.stderr.strip().replace("annulus-edmd: error: ", "")
    return "annulus-edmd --check: " + (message or f"exited with {done.returncode}")


def validate(plan: dict[str, Any], jobs: int, where: str) -> None:
    """Every point through annulus-edmd --check: an unknown key, a value of
    the wrong type or out of range fails here, before anything runs."""
    edmd = executables(plan["build"])["annulus-edmd"]
    settings = Settings(plan)
    points = [new_point("", e["name"], e["values"]) for e in plan["points"]]
    with tempfile.TemporaryDirectory(prefix="annulus-sweep-check-") as scratch, \
            concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        messages = list(pool.map(lambda p: check_point(edmd, settings, p, scratch), points))
    bad = [(p, m) for p, m in zip(points, messages) if m is not None]
    if bad:
        p, message = bad[0]
        more = f" (and {len(bad) - 1} more of the {len(points)} points)" if len(bad) > 1 else ""
        raise UsageError(f"{where}: point {point_label(p.values)}{more}: "
                         f"{message}")


# --------------------------------------------------------------------------
# The states of the points
# --------------------------------------------------------------------------

def mark_started(point: Point, backend: str) -> None:
    """DIR/points/NAME/attempt.json: who runs the point (status reads it)."""
    attempt = {"backend": backend, "host": socket.gethostname(), "pid": os.getpid(),
               "started": time.strftime("%Y-%m-%d %H:%M:%S")}
    if backend == "slurm":
        attempt.update(job=os.environ.get("SLURM_ARRAY_JOB_ID"),
                       task=os.environ.get("SLURM_ARRAY_TASK_ID"))
    write_atomically(os.path.join(point.directory, ATTEMPT), json.dumps(attempt) + "\n")
    if os.path.exists(os.path.join(point.directory, FAILED)):
        os.remove(os.path.join(point.directory, FAILED))


def mark_failed(point: Point, error: str) -> None:
    write_atomically(os.path.join(point.directory, FAILED),
                     json.dumps({"error": error, "time": time.strftime("%Y-%m-%d %H:%M:%S")},
                                indent=1) + "\n")


def alive_here(attempt: dict[str, Any]) -> bool:
    """A local attempt whose process still runs (on this machine)."""
    if attempt.get("backend") != "local" or attempt.get("host") != socket.gethostname():
        return False
    try:
        with open(f"/proc/{int(attempt['pid'])}/cmdline", "rb") as f:
            return b"annulus-sweep" in f.read()
    except (OSError, KeyError, ValueError, TypeError):
        return False


def point_states(out: str, points: list[Point]) -> dict[str, tuple[str, str]]:
    """Each point's state (done, running, pending, failed, missing) and a
    detail: done from its result.json; running and pending from the Slurm
    queue (the point's last submission) or a live local run; failed when it
    was tried or submitted and has no result (with the task's final state
    from sacct or scontrol, and its failed.json); missing otherwise."""
    latest = {}
    for s in slurm.submissions(out):
        for index, name in enumerate(s["points"]):
            latest[name] = (s["job"], str(index))
    jobs = sorted({latest[p.name][0] for p in points if p.result is None and p.name in latest})
    queue = slurm.queued(jobs)
    finals: dict[tuple[str, str], str] | None = None
    states = {}
    for p in points:
        key = latest.get(p.name)
        attempt = read_json(os.path.join(p.directory, ATTEMPT))
        failed = read_json(os.path.join(p.directory, FAILED))
        if p.result is not None:
            states[p.name] = ("done", f"{p.result['class']}, {p.result['cpu_s']:.1f} s CPU")
        elif key in queue:
            state = queue[key]
            where = f"job {key[0]}_{key[1]} {state}"
            states[p.name] = ("running" if state in slurm.RUNNING_STATES else "pending", where)
        elif attempt is not None and alive_here(attempt):
            states[p.name] = ("running", f"local, process {attempt['pid']}")
        elif key is not None or attempt is not None or failed is not None:
            details = []
            if key is not None:
                finals = slurm.ended(jobs) if finals is None else finals
                details.append(f"job {key[0]}_{key[1]} {finals.get(key, 'ended')}")
            if failed is not None:
                details.append(str(failed.get("error", "")).splitlines()[0])
            elif attempt is not None and attempt.get("backend") == "local":
                details.append("interrupted")
            states[p.name] = ("failed", "; ".join(details) or "ended without a result")
        else:
            states[p.name] = ("missing", "never run")
    return states


def summary(states: dict[str, tuple[str, str]]) -> str:
    counts = {s: sum(v[0] == s for v in states.values()) for s in STATES}
    return f"{len(states)} points: " + ", ".join(f"{counts[s]} {s}" for s in STATES)


# --------------------------------------------------------------------------
# The backends
# --------------------------------------------------------------------------

def refuse_busy(out: str, points: list[Point]) -> None:
    """A local run leaves the points alone that Slurm or another local run
    has (as far as the queue can be asked)."""
    try:
        states = point_states(out, points)
    except slurm.SlurmError:
        return
    busy = [p.name for p in points if states[p.name][0] in ("running", "pending")]
    if busy:
        raise SweepError(f"{len(busy)} point(s) of {out} are running or queued "
                         f"({' '.join(busy[:5])}{' ...' if len(busy) > 5 else ''}): wait for "
                         f"them, or '{PROG} stop {out}' first")


def run_local(out: str, plan: dict[str, Any], sign: dict[str, Any], points: list[Point],
              args: argparse.Namespace) -> int:
    """Up to -j points at once on this machine, with a progress line each."""
    before = sum(p.result is not None for p in points)
    header = [f"# {time.strftime('%Y-%m-%d %H:%M:%S')} {PROG} " + " ".join(args.argv),
              f"{PROG}: {len(points)} points ({' x '.join(plan['keys'])}), {before} done "
              f"before, {len(points) - before} to run, {args.jobs} at once; engine "
              f"{plan['engine']}; in {out}"]

    def finish_run(progress: Progress, failures: list[Point]) -> int:
        for p in failures:
            mark_failed(p, p.error or "failed")
        written = sweep_output.write_outputs(out, plan, sign, points)
        done = [p for p in points if p.result is not None]
        cpu = sum(p.result["cpu_s"] for p in done)
        progress.say(f"{PROG}: {len(done)} of {len(points)} points done ({cpu:.1f} s CPU in "
                     f"all), {written}")
        if not failures and len(done) == len(points):
            return 0
        for p in failures:
            print(f"{PROG}: error: point {p.label}: {p.error}", file=sys.stderr)
        print(f"{PROG}: error: {len(points) - len(done)} point(s) failed: "
              f"{' '.join(p.name for p in points if p.result is None)}", file=sys.stderr)
        return 1

    return run_logged(out, points, args.jobs, sign, header,
                      f"{PROG}: interrupted; the finished points are kept: "
                      f"'{PROG} resume {out}' runs the others", finish_run,
                      started=lambda p: mark_started(p, "local"))


def run_on_slurm(out: str, plan: dict[str, Any], sign: dict[str, Any], points: list[Point],
                 args: argparse.Namespace) -> int:
    """Submit the points that are not done and not queued as job arrays (and
    the table job after them); with --wait, wait for them and write the
    table."""
    slurm.check_reachable()
    states = point_states(out, points)
    todo = [p for p in points if states[p.name][0] in ("failed", "missing")]
    with open(os.path.join(out, "log.txt"), "a") as log:
        progress = Progress(len(points), 1, log)
        progress.say(f"# {time.strftime('%Y-%m-%d %H:%M:%S')} {PROG} " + " ".join(args.argv))
        progress.say(f"{PROG}: {summary(states)}; {len(todo)} to submit; engine "
                     f"{plan['engine']}; in {out}")
        made = []
        if todo:
            scripts = slurm.write_scripts(out, plan["python"], plan["launcher"], plan["build"])
            made = slurm.submit(out, [p.name for p in todo], plan["slurm"],
                                plan["lammps"].get("ranks", 1), plan["sbatch"],
                                plan["throttle"], scripts)
            for m in made:
                count = len(m["points"])
                progress.say(f"{PROG}: submitted {count} point{'s' if count > 1 else ''} as job "
                             f"array "
                             f"{m['job']} (--array={m['array']})" + (
                                 f", the table as job {m['table_job']}"
                                 if "table_job" in m else ""))
        if not made and all(state == "done" for state, _ in states.values()):
            written = sweep_output.write_outputs(out, plan, sign, points)
            progress.say(f"{PROG}: every point is done; {written}")
            return 0
        progress.say(f"{PROG}: inspect with '{PROG} status {out}', stop with '{PROG} stop "
                     f"{out}', resubmit what failed with '{PROG} resume {out}'")
        if not args.wait:
            return 0
        slurm.wait(sweep_jobs(out), args.poll, progress.say)
        points = make_points(out, plan, sign)
        written = sweep_output.write_outputs(out, plan, sign, points)
        states = point_states(out, points)
        progress.say(f"{PROG}: {summary(states)}; {written}")
    return 0 if all(p.result is not None for p in points) else 1


def sweep_jobs(out: str) -> list[str]:
    """The Slurm jobs of the sweep's submissions (arrays and table jobs)."""
    return sorted({s["job"] for s in slurm.submissions(out)}
                  | {s["table_job"] for s in slurm.submissions(out) if "table_job" in s})


def execute(out: str, plan: dict[str, Any], sign: dict[str, Any],
            args: argparse.Namespace) -> int:
    """Run or submit the points that are not done; plan.json records the
    backend and the Slurm options given, which a resume reuses."""
    points = make_points(out, plan, sign)
    if args.backend == "local":
        refuse_busy(out, points)
    plan["backend"] = args.backend
    if args.backend == "slurm":
        plan["throttle"] = args.throttle if args.throttle is not None else plan.get("throttle")
        plan["sbatch"] = args.sbatch or plan.get("sbatch", [])
    write_atomically(os.path.join(out, PLAN), json.dumps(plan, indent=1) + "\n")
    if args.backend == "local":
        return run_local(out, plan, sign, points, args)
    return run_on_slurm(out, plan, sign, points, args)


# --------------------------------------------------------------------------
# The commands
# --------------------------------------------------------------------------

def command_run(args: argparse.Namespace) -> int:
    spec = read_spec(args.sweep)
    check_execution(args, args.backend or "local")
    build = build_dir()
    check_build(build, spec.engine)
    plan = make_plan(spec, build, args.backend)
    validate(plan, args.jobs if args.backend == "local" else os.cpu_count() or 1, args.sweep)
    if args.check:
        print(f"{PROG}: {args.sweep}: {len(plan['points'])} points ({' x '.join(spec.keys)}), "
              "each checked by annulus-edmd --check")
        return 0
    if args.backend == "slurm":
        slurm.check_reachable()
    stem = os.path.splitext(os.path.basename(args.sweep))[0]
    out = os.path.abspath(args.out or stem)
    sign = signature(spec)
    os.makedirs(os.path.join(out, "points"), exist_ok=True)
    note = check_settings(out, sign)
    if note:
        print(f"{PROG}: {note}")
    write_point_files(out, plan)
    return execute(out, plan, sign, args)


def command_resume(args: argparse.Namespace) -> int:
    out = os.path.abspath(args.dir)
    plan, sign = load_sweep(out)
    check_execution(args, args.backend or plan["backend"])
    plan["build"] = build_dir(plan)
    check_build(plan["build"], plan["engine"])
    return execute(out, plan, sign, args)


def command_status(args: argparse.Namespace) -> int:
    out = os.path.abspath(args.dir)
    plan, sign = load_sweep(out)
    points = make_points(out, plan, sign)
    try:
        states = point_states(out, points)
    except slurm.SlurmError:
        done = sum(p.result is not None for p in points)
        print(f"{PROG}: {out}: {done} of {len(points)} points done (by their result files); "
              "the states of the others need the Slurm queue")
        raise
    if args.json:
        print(json.dumps({"counts": {s: sum(v[0] == s for v in states.values()) for s in STATES},
                          "points": {n: {"state": s, "detail": d}
                                     for n, (s, d) in states.items()}}, indent=1))
        return 0
    print(f"{PROG}: {out}: {summary(states)}")
    for p in points:
        state, detail = states[p.name]
        if state != "done":
            print(f"  {state:<8} {p.name}  ({p.label}): {detail}")
    return 0


def command_table(args: argparse.Namespace) -> int:
    out = os.path.abspath(args.dir)
    plan, sign = load_sweep(out)
    points = make_points(out, plan, sign)
    written = sweep_output.write_outputs(out, plan, sign, points)
    done = sum(p.result is not None for p in points)
    print(f"{PROG}: {done} of {len(points)} points done, {written}")
    return 0


def command_stop(args: argparse.Namespace) -> int:
    out = os.path.abspath(args.dir)
    plan, sign = load_sweep(out)
    jobs = sweep_jobs(out)
    left = sorted({job for job, _ in slurm.queued(jobs)}) if jobs else []
    if left:
        slurm.cancel(left)
        print(f"{PROG}: cancelled the jobs {' '.join(left)}")
    pids = set()
    for p in make_points(out, plan, sign):
        attempt = read_json(os.path.join(p.directory, ATTEMPT))
        if attempt is not None and p.result is None and alive_here(attempt):
            pids.add(int(attempt["pid"]))
    for pid in sorted(pids):
        os.kill(pid, signal.SIGTERM)
        print(f"{PROG}: stopped the local run, process {pid}")
    if not left and not pids:
        print(f"{PROG}: nothing of {out} is queued or running")
    return 0


def command_task(args: argparse.Namespace) -> int:
    """One point, in a Slurm array task: line INDEX + 1 of LIST."""
    out = os.path.abspath(args.dir)
    plan, sign = load_sweep(out)
    try:
        with open(args.list) as f:
            name = f.read().split()[args.index]
    except (OSError, IndexError):
        raise SweepError(f"{args.list}: no point {args.index} (0-based)") from None
    entry = read_json(os.path.join(out, "points", name, POINT))
    if entry is None:
        raise SweepError(f"{out}/points/{name}/{POINT}: missing or unreadable")
    point = new_point(out, name, entry["values"])
    exes = executables(plan["build"])
    check_build(plan["build"], plan["engine"])
    plan_steps(Settings(plan), point, exes["annulus-edmd"], exes["lmp-annulus"])
    print(f"{PROG} task: point {name} ({point.label}) of {out} on {socket.gethostname()}",
          flush=True)
    point.result = load_result(point, sign)
    if point.result is not None:
        print(f"{PROG} task: done before: {describe(point.result)}")
        return 0
    received = []

    def stop(signum: int, _frame: FrameType | None) -> None:
        received.append(signum)
        raise KeyboardInterrupt

    for s in (signal.SIGTERM, signal.SIGINT, signal.SIGUSR1):
        signal.signal(s, stop)
    try:
        failures = run_points([point], 1, sign, Progress(1, 1, None),
                              started=lambda p: mark_started(p, "slurm"))
    except KeyboardInterrupt:
        number = received[0] if received else signal.SIGINT
        mark_failed(point, f"terminated by signal {number} (scancel, time limit or "
                           "preemption)")
        return 128 + number
    if failures:
        mark_failed(point, point.error or "failed")
        print(f"{PROG} task: error: {point.error}", file=sys.stderr)
        return 1
    return 0


COMMANDS = {"run": command_run, "resume": command_resume, "status": command_status,
            "table": command_table, "stop": command_stop, "task": command_task}


def main(argv: Sequence[str] | None = None) -> int:
    args = make_parser().parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)
    missing = python_ok()
    if missing is not None:
        print(f"{PROG}: error: {missing}", file=sys.stderr)
        return 1
    try:
        return COMMANDS[args.command](args)
    except UsageError as error:
        print(f"{PROG}: error: {error}", file=sys.stderr)
        return 2
    except (SweepError, slurm.SlurmError) as error:
        print(f"{PROG}: error: {error}", file=sys.stderr)
        return 1
    except OSError as error:
        print(f"{PROG}: error: {error.filename or ''}: {error.strerror}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted (queued Slurm tasks go on: '{PROG} stop DIR' cancels "
              "them)", file=sys.stderr)
        return 130
