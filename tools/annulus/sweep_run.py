"""The points of a sweep (docs/annulus_sweep.rst, docs/annulus_phase_map.rst):
each one a run of a scene with its own overrides, its commands (annulus-edmd
for hard spheres; annulus-edmd and lmp-annulus for soft spheres), its result
read from the run's field file and log, and the resume rule: a point is done
when its result.json exists, written atomically once its run ended well and
its field file was read. Shared by tools/annulus-phase-map and
tools/annulus-sweep (and the Slurm task that runs one point).
"""
from __future__ import annotations

import ctypes
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any, TextIO

from .crosscheck import (BUDGET_TERMS, CrossCheckError, engine_budget, engine_rows,
                         lammps_budget, lammps_rows, soft_input_times, window_boundaries)
from .fields import BIN_COLUMNS, FieldFile, InputError

# A point's result (result.json), and the running children by process id:
# (point, its step, the child).
Result = dict[str, Any]
Running = dict[int, "tuple[Point, int, subprocess.Popen[bytes]]"]

CLASSES = ("clockwise", "counterclockwise", "double", "unclear")
RESULT = "result.json"
# The version of result.json, part of the settings' signature: results of an
# earlier version (format 1 field files, the two-cell classification) are
# redone.
RESULT_VERSION = 2
# Output keys the sweep sets itself in every point.
OUTPUT_KEYS = ("output.directory", "output.fields", "output.log", "output.snapshot",
               "output.data_file", "output.equilibrated_data_file")
# The keys of every complete result.json (a point adds those naming it).
RESULT_KEYS = ("class", "strength", "error", "order", "order_error", "inner_wall",
               "outer_wall", "cells", "eddies", "criterion", "psi_pos", "psi_pos_err",
               "psi_neg", "psi_neg_err", "samples", "blocks", "averaging", "cpu_s", "wall_s",
               "fields", "signature")
# YAML words that a plain scalar would turn into something else.
YAML_WORDS = ("yes", "no", "y", "n", "true", "false", "on", "off", "null")


class UsageError(Exception):
    """A bad option or input file: exit status 2."""


class SweepError(Exception):
    """A failed run or an unusable output directory: exit status 1."""


# --------------------------------------------------------------------------
# Values of scene keys
# --------------------------------------------------------------------------

def yaml_text(value: Any) -> str:
    """A value as the YAML of annulus-edmd --set KEY=VALUE (flow style)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, str):
        plain = re.fullmatch(r"[A-Za-z_][A-Za-z0-9_./+-]*", value) is not None
        return value if plain and value.lower() not in YAML_WORDS else json.dumps(value)
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {yaml_text(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list):
        return "[" + ", ".join(yaml_text(v) for v in value) + "]"
    raise UsageError(f"a value must be a number, a word, a list or a mapping (got {value!r})")


def value_text(value: Any) -> str:
    """A value as one word of a table or a progress line (no blanks):
    0.6, sine, {sigma:3.5}, [0.01,0.02]."""
    if isinstance(value, float):
        return f"{value:.12g}"
    if isinstance(value, dict):
        return "{" + ",".join(f"{k}:{value_text(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list):
        return "[" + ",".join(value_text(v) for v in value) + "]"
    return re.sub(r"\s", "_", yaml_text(value))


def canonical(value: Any) -> str:
    """A value as a text that compares equal for equal values."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"))


# --------------------------------------------------------------------------
# Points and their commands
# --------------------------------------------------------------------------

class Point:
    """One point of a sweep: its scene overrides (values by key), its
    directory, its commands and, once done, its result."""

    # The keys naming the point in its result.json, beside RESULT_KEYS.
    naming = ("values", "power")

    def __init__(self, values: dict[str, Any], name: str, directory: str,
                 label: str | None = None) -> None:
        self.values = dict(values)
        self.name = name
        self.directory = directory
        self.label = label if label is not None else " ".join(
            f"{k}={value_text(v)}" for k, v in self.values.items())
        self.result: Result | None = None
        self.steps: list[tuple[list[str], str, str]] = []    # (command, cwd, log), in order
        self.make_dirs: list[str] = []
        self.engine = "edmd"
        self.fields = self.engine_log = ""
        self.soft_input: str | None = None
        self.cpu = 0.0
        self.started = 0.0
        self.wall = 0.0
        self.error: str | None = None

    def overrides(self) -> list[str]:
        return [f"{k}={yaml_text(v)}" for k, v in self.values.items()]

    def identity(self) -> dict[str, Any]:
        """What names the point in its result.json."""
        return {"values": self.values}

    def matches(self, result: Result) -> bool:
        return canonical(result.get("values")) == canonical(self.values)


def scene_arguments(settings: Any, point: Point, directory: str) -> list[str]:
    """The scene, its overrides, the point's own and its outputs."""
    command = [os.path.abspath(settings.scene), "-q", "-o", directory]
    for s in list(settings.set) + point.overrides():
        command += ["--set", s]
    if settings.seed is not None:
        command += ["--seed", str(settings.seed)]
    command += ["--set", "output.log=log.edmd", "--set", "output.snapshot=none",
                "--set", "output.data_file=none"]
    return command


def plan_steps(settings: Any, point: Point, edmd: str, lmp: str) -> None:
    """The point's commands. settings: scene, set, seed, engine and for
    lammps law, contact_time, steps_per_contact (and optionally ranks and
    mpirun, the launcher of an MPI run)."""
    run_dir = os.path.join(point.directory, "run")
    point.engine = settings.engine
    if settings.engine == "edmd":
        command = [edmd] + scene_arguments(settings, point, run_dir) + [
            "--set", "output.fields=fields.txt"]
        point.steps = [(command, point.directory, os.path.join(point.directory, "edmd.out"))]
        point.fields = os.path.join(run_dir, "fields.txt")
        point.engine_log = os.path.join(run_dir, "log.edmd")
        point.make_dirs = [run_dir]
        return
    # Soft spheres: the engine equilibrates (the scene's equilibration only)
    # and writes the state; it then writes the LAMMPS input of the averaging,
    # which lmp-annulus runs from that state.
    hard, soft = os.path.join(run_dir, "hard"), os.path.join(run_dir, "soft")
    state = os.path.join(hard, "equilibrated.data")
    base = scene_arguments(settings, point, hard) + [
        "--set", f"output.equilibrated_data_file={state}"]
    equilibrate = [edmd] + base + ["--set", "run.averaging=0", "--set", "output.fields=none"]
    generate = [edmd] + base + ["--lammps-input", os.path.join(soft, "in.soft"),
                                "--law", settings.law,
                                "--contact-time", repr(settings.contact_time),
                                "--steps-per-contact", repr(settings.steps_per_contact)]
    ranks = getattr(settings, "ranks", 1)
    launcher = ([w.replace("{ranks}", str(ranks)) for w in settings.mpirun] if ranks > 1
                else [])
    simulate = launcher + [lmp, "-in", "in.soft", "-log", "log.lammps", "-screen", "none"]
    point.steps = [(equilibrate, point.directory, os.path.join(point.directory, "edmd.out")),
                   (generate, point.directory, os.path.join(point.directory, "generate.out")),
                   (simulate, soft, os.path.join(point.directory, "lammps.out"))]
    point.fields = os.path.join(soft, "fields.txt")
    point.engine_log = os.path.join(hard, "log.edmd")
    point.soft_input = os.path.join(soft, "in.soft")
    point.make_dirs = [hard, soft]


# --------------------------------------------------------------------------
# Files
# --------------------------------------------------------------------------

def write_atomically(path: str, text: str) -> None:
    """Write to a temporary name in the same directory, then rename: a reader
    (or a resumed sweep) sees the whole file or none."""
    temporary = f"{path}.part{os.getpid()}"
    with open(temporary, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(temporary, path)


def read_json(path: str) -> dict[str, Any] | None:
    """A JSON file's object, or None when it is missing, torn or not an object."""
    try:
        with open(path) as f:
            found = json.load(f)
    except (OSError, ValueError):
        return None
    return found if isinstance(found, dict) else None


def load_result(point: Point, sign: dict[str, Any]) -> Result | None:
    """The point's result when it is complete and of these settings, else None."""
    result = read_json(os.path.join(point.directory, RESULT))
    if result is None or any(k not in result for k in RESULT_KEYS + point.naming):
        return None
    if result["signature"] != sign or result["class"] not in CLASSES:
        return None
    return result if point.matches(result) else None


def check_settings(out: str, sign: dict[str, Any], name: str = "sweep.json") -> str | None:
    """A directory holds one sweep's settings: points of other settings are
    never mixed in (the grid may differ from run to run). Settings that differ
    only in the result version are taken over (the old points are redone);
    returns a note saying so, else None."""
    path = os.path.join(out, name)
    old = read_json(path) if os.path.exists(path) else sign
    if old is None:
        raise SweepError(f"{out} holds a sweep with other settings ((unreadable {name}) "
                         "differ); choose another --out or delete that directory")
    differ = [k for k in sorted(set(sign) | set(old)) if sign.get(k) != old.get(k)]
    if differ and differ != ["result_version"]:
        raise SweepError(f"{out} holds a sweep with other settings ({', '.join(differ)} "
                         "differ); choose another --out or delete that directory")
    if differ or not os.path.exists(path):
        write_atomically(path, json.dumps(sign, indent=1) + "\n")
    if differ:
        return (f"the sweep's results were written by an earlier version "
                f"({old.get('result_version', 1)}, now {RESULT_VERSION}): its points are redone")
    return None


# --------------------------------------------------------------------------
# A finished point's result: its field file's header and its energy budget
# --------------------------------------------------------------------------

def engine_header(engine_log: str) -> tuple[int | None, float | None]:
    """N and the end of the equilibration from the engine log's header
    ('# grains N ...', '# tc ...; start 0 s, equilibration until T s, ...')."""
    grains, equilibration = None, None
    try:
        with open(engine_log) as f:
            for line in f:
                if not line.startswith("#"):
                    break
                if line.startswith("# grains "):
                    grains = int(line.split()[2])
                if "equilibration until" in line:
                    equilibration = float(line.split("equilibration until")[1].split()[0])
    except (OSError, ValueError, IndexError):
        pass
    return grains, equilibration


def header_analysis(meta: dict[str, Any]) -> dict[str, Any]:
    """The roll analysis of a field file's header in the layout of
    annulus-rolls --json (the keys that a result uses)."""
    rolls = meta["rolls"]
    wall = lambda side: {k: meta[f"{side}_wall"][k] for k in ("verdict", "rows", "down", "up",
                                                             "mean_down_flux", "error")}
    return {"class": rolls["name"], "code": rolls["code"], "strength": rolls["strength"],
            "strength_error": rolls["strength_error"], "order": rolls["order"],
            "order_error": rolls["order_error"], "upflow_r": rolls["upflow_r"],
            "criterion": meta["criterion"], "inner": wall("inner"), "outer": wall("outer"),
            "cells": meta["cells"]}


def finite(x: float | None) -> float:
    """A JSON value as a number (annulus-rolls writes nan and inf as null)."""
    return math.nan if x is None else float(x)


def analysis_result(point: Point, meta: dict[str, Any], analysis: dict[str, Any]) -> Result:
    """The classification part of a result: the analysis (header_analysis or
    one object of annulus-rolls --json) and the field file's window (meta)."""
    name = analysis["class"]
    if name not in CLASSES:
        raise SweepError(f"{point.fields}: unknown roll class '{name}'")
    extremes, grid, samples = meta["extremes"], meta["grid"], meta["samples"]
    walls = {side: dict(analysis[side], mean_down_flux=finite(analysis[side]["mean_down_flux"]),
                        error=finite(analysis[side]["error"])) for side in ("inner", "outer")}
    return dict(point.identity(), **{
        "class": name, "code": analysis["code"],
        "strength": finite(analysis["strength"]), "error": finite(analysis["strength_error"]),
        "order": finite(analysis["order"]), "order_error": finite(analysis["order_error"]),
        "upflow_r": finite(analysis["upflow_r"]),
        "inner_wall": walls["inner"], "outer_wall": walls["outer"],
        "cells": len(analysis["cells"]),
        "eddies": sum(c["kind"] == "eddy" for c in analysis["cells"]),
        "cell_list": analysis["cells"], "criterion": analysis["criterion"],
        "psi_pos": extremes["positive"]["psi"], "psi_pos_err": extremes["positive"]["error"],
        "psi_neg": extremes["negative"]["psi"], "psi_neg_err": extremes["negative"]["error"],
        "samples": samples["samples"], "blocks": samples["blocks"],
        "R_i": grid["r_lo"], "R_o": grid["r_hi"],
        "e_ow_eq5": meta.get("walls", {}).get("e_ow_equal"),
        "units": "reduced" if meta["units"]["reduced"] else "box",
    })


def field_header(path: str) -> dict[str, Any]:
    """The header of a point's field file (format 2, read by annulus.fields)."""
    try:
        return FieldFile(path, BIN_COLUMNS).meta
    except InputError as error:
        raise SweepError(str(error)) from None


def power_terms(point: Point, equilibration: float | None) -> dict[str, Any]:
    """The energy budget of the averaging window from the run's log, as
    annulus-crosscheck computes it: mean power and standard error (W) of the
    base's work and of the dissipation at the base, the walls, the lid and in
    grain collisions; 'missing' says why when there is none."""
    try:
        if point.engine == "edmd":
            if equilibration is None:
                raise CrossCheckError(f"{point.engine_log}: no 'equilibration until' line")
            rows = engine_rows(point.engine_log)
            interval = rows[1]["time[s]"] - rows[0]["time[s]"]
            end = rows[-1]["time[s]"]
            budget = engine_budget(rows, window_boundaries(equilibration, end, interval),
                                   interval)
        else:
            t_eq, _, interval = soft_input_times(point.soft_input or "")
            rows = lammps_rows(os.path.join(os.path.dirname(point.fields), "log.lammps"))
            end = t_eq + rows[-1]["Time"]
            budget = lammps_budget(rows, t_eq, window_boundaries(t_eq, end, interval),
                                   interval)
    except (CrossCheckError, OSError, KeyError, ValueError, IndexError) as error:
        # Without the sweep's paths: the same in every copy of the sweep.
        reason = str(error).replace(point.directory + os.sep, "")
        return dict({t: [None, None] for t in BUDGET_TERMS}, window=None, intervals=0,
                    missing=reason)
    return {k: budget[k] for k in ("window", "intervals", "missing") + BUDGET_TERMS}


def read_result(point: Point, sign: dict[str, Any]) -> Result:
    """The classification of a finished point from its field file header,
    with its energy budget."""
    meta = field_header(point.fields)
    grains, equilibration = engine_header(point.engine_log)
    end = float(meta.get("time", "nan"))
    # The engine's clock starts at 0 and its fields cover the time after the
    # equilibration; the LAMMPS run's clock starts at the end of it.
    averaging = end - equilibration if point.engine == "edmd" and equilibration is not None \
        else end
    return dict(analysis_result(point, meta, header_analysis(meta)), averaging=averaging,
                grains=grains, power=power_terms(point, equilibration),
                cpu_s=point.cpu, wall_s=point.wall,
                fields=os.path.relpath(point.fields, point.directory), signature=sign)


# --------------------------------------------------------------------------
# Running: up to -j children at once, each point a chain of commands
# --------------------------------------------------------------------------

def _die_with_parent() -> None:
    """Child side: get SIGTERM when the sweep dies, even by SIGKILL, so that no
    orphan keeps writing into a point that the next sweep redoes."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)    # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def start(point: Point, step: int, running: Running) -> None:
    command, cwd, log_path = point.steps[step]
    with open(log_path, "w") as log:
        child = subprocess.Popen(command, cwd=cwd, stdin=subprocess.DEVNULL, stdout=log,
                                 stderr=subprocess.STDOUT, preexec_fn=_die_with_parent)
    running[child.pid] = (point, step, child)


def tail(path: str, lines: int = 6) -> str:
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:]).rstrip()
    except OSError:
        return "(no output)"


def clock(seconds: float) -> str:
    seconds = int(round(seconds))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


def describe(result: Result) -> str:
    """The progress line's account of a point: class, order, strength, walls."""
    text = (f"{result['class']}, order {result['order']:.3f} +- {result['order_error']:.2g}")
    if result["class"] != "unclear":
        text += f", strength {result['strength']:.4g} +- {result['error']:.2g}"
    cells, eddies = result["cells"], result["eddies"]
    return (text + f" (inner wall {result['inner_wall']['verdict']}, outer wall "
            f"{result['outer_wall']['verdict']}; {cells} {'cell' if cells == 1 else 'cells'}, "
            f"{eddies} {'eddy' if eddies == 1 else 'eddies'})")


class Progress:
    """One line per finished point: done/total, elapsed, and the ETA from the
    wall times measured in this sweep."""

    def __init__(self, total: int, jobs: int, log: TextIO | None) -> None:
        self.total, self.jobs, self.log = total, jobs, log
        self.done = 0
        self.start = time.monotonic()
        self.walls: list[float] = []

    def say(self, text: str) -> None:
        print(text, flush=True)
        if self.log is not None:
            self.log.write(text + "\n")
            self.log.flush()

    def finished(self, point: Point, text: str, queued: int, running_points: list[Point]) -> None:
        self.done += 1
        elapsed = time.monotonic() - self.start
        if point.wall > 0:
            self.walls.append(point.wall)
        if self.walls and (queued or running_points):
            mean = sum(self.walls) / len(self.walls)
            now = time.monotonic()
            left = queued * mean + sum(max(mean - (now - p.started), 0.0)
                                       for p in running_points)
            eta = clock(left / max(1, min(self.jobs, queued + len(running_points))))
        else:
            eta = "0:00" if not (queued or running_points) else "?"
        width = len(str(self.total))
        self.say(f"[{self.done:>{width}}/{self.total}] {point.label} {text} | elapsed "
                 f"{clock(elapsed)}, ETA {eta}")


def prepare(point: Point) -> None:
    """Whatever an interrupted attempt (or other settings) left is not a
    result: a clean run directory."""
    shutil.rmtree(os.path.join(point.directory, "run"), ignore_errors=True)
    os.makedirs(point.directory, exist_ok=True)
    if os.path.exists(os.path.join(point.directory, RESULT)):
        os.remove(os.path.join(point.directory, RESULT))
    for d in point.make_dirs or [os.path.join(point.directory, "run")]:
        os.makedirs(d, exist_ok=True)


def finish(point: Point, sign: dict[str, Any]) -> str:
    """Read the finished point's result and write its result.json; the
    progress text (SweepError or OSError when the result cannot be read)."""
    point.result = read_result(point, sign)
    write_atomically(os.path.join(point.directory, RESULT),
                     json.dumps(point.result, indent=1) + "\n")
    return f"{describe(point.result)}, {point.cpu:.1f} s CPU"


def stop_children(running: Running) -> None:
    for _, _, child in running.values():
        try:
            child.terminate()
        except OSError:
            pass
    for _, _, child in list(running.values()):
        try:
            child.wait(timeout=10)
        except (subprocess.TimeoutExpired, ChildProcessError):
            child.kill()


def run_points(points: list[Point], jobs: int, sign: dict[str, Any], progress: Progress,
               order: Callable[[Point], Any] | None = None,
               started: Callable[[Point], None] | None = None) -> list[Point]:
    """Run the points without a result, up to jobs at once (in the given
    order, or sorted by order(point)); returns the failed ones. started(point)
    is called as a point starts."""
    queue = [p for p in points if p.result is None]
    if order is not None:
        queue.sort(key=order)
    running: Running = {}
    failures = []
    try:
        while queue or running:
            while queue and len(running) < jobs:
                point = queue.pop(0)
                prepare(point)
                if started is not None:
                    started(point)
                point.started = time.monotonic()
                start(point, 0, running)
            pid, status, usage = os.wait4(-1, 0)
            if pid not in running:
                continue
            point, step, child = running.pop(pid)
            child.returncode = os.waitstatus_to_exitcode(status)
            point.cpu += usage.ru_utime + usage.ru_stime
            if child.returncode == 0 and step + 1 < len(point.steps):
                start(point, step + 1, running)
                continue
            point.wall = time.monotonic() - point.started
            if child.returncode != 0:
                command, _, log_path = point.steps[step]
                point.error = (f"{os.path.basename(command[0])} exited with "
                               f"{child.returncode}; end of {log_path}:\n{tail(log_path)}")
            else:
                try:
                    text = finish(point, sign)
                except (SweepError, OSError) as error:
                    point.result, point.error = None, str(error)
            if point.result is None:
                failures.append(point)
                text = f"FAILED: {point.error}"
            progress.finished(point, text, len(queue), [p for p, _, _ in running.values()])
    finally:
        stop_children(running)
    return failures


def run_logged(out: str, points: list[Point], jobs: int, sign: dict[str, Any],
               header: list[str], resume_hint: str,
               finish_run: Callable[[Progress, list[Point]], int], **options: Any) -> int:
    """A local run of a sweep's points, logged to DIR/log.txt: says the
    header lines, lists the points done before, runs the others (run_points
    with options) and returns finish_run(progress, failures), the log still
    open. SIGTERM or Ctrl-C stop it with resume_hint said, the finished
    points kept: 128 + the signal (130 for Ctrl-C)."""
    interrupted: list[int] = []

    def stop(signum: int, _frame: Any) -> None:
        interrupted.append(signum)
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, stop)
    with open(os.path.join(out, "log.txt"), "a") as log:
        progress = Progress(len(points), jobs, log)
        for line in header:
            progress.say(line)
        before = [p for p in points if p.result is not None]
        for p in before:
            progress.finished(p, f"{describe(p.result)} (done before, skipped)", 0, [])
        progress.done = len(before)
        try:
            failures = run_points(points, jobs, sign, progress, **options)
        except KeyboardInterrupt:
            progress.say(resume_hint)
            return 130 if not interrupted else 128 + interrupted[0]
        return finish_run(progress, failures)


def python_ok() -> str | None:
    """None when numpy and matplotlib import, else the reason."""
    try:
        import numpy  # noqa: F401
        import matplotlib  # noqa: F401
    except ImportError as error:
        return f"needs numpy and matplotlib ({error})"
    return None


def executables(build: str) -> dict[str, str]:
    return {name: os.path.join(build, name) for name in ("annulus-edmd", "lmp-annulus",
                                                         "annulus-rolls")}


def say_error(prog: str, text: str) -> None:
    print(f"{prog}: error: {text}", file=sys.stderr)
