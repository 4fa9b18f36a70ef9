"""annulus-phase-map: the roll phase diagram of a scene over the two wall
restitutions (e_iw, e_ow), one run per point, with the classification, the
order parameter and the strength of each point read from its field file
(docs/annulus_phase_map.rst).

    tools/annulus-phase-map SCENE [--out DIR] [--inner LIST] [--outer LIST]
        [-j N] [--seed N] [--set KEY=VALUE ...]
        [--engine edmd|lammps] [--law hooke|hertz] [--contact-time T]
        [--steps-per-contact S] [--name NAME]
    tools/annulus-phase-map --reanalyse [--out DIR] [--inner LIST] [--outer LIST]
        [--name NAME] [--defaults] [--wall-band B] [--bulk-fraction Q]
        [--height-fraction F] [--flux-fraction P] [--significance K]
        [--cell-significance S]

Each point runs in DIR/points/ei<e_iw>_eo<e_ow>/ and is done when its
result.json exists (written atomically after its field file was read); a
later run with the same settings skips done points, so a killed sweep
resumes where it stopped. The points run in parallel (-j, default: the
number of cores). At the end (also when everything was done before) the
table DIR/phase_map.txt and the figure DIR/phase_map.png (DIR/NAME.txt and
DIR/NAME.png with --name) are written anew from all the grid's done points;
every progress line also goes to DIR/log.txt.

--reanalyse runs no point: it redoes the roll analysis of the done points of
the sweep in DIR with annulus-rolls --json (with the criterion options given,
else each file's own criterion) and writes DIR/NAME.txt, DIR/NAME.png and
DIR/NAME.json (NAME = --name, default phase_map), leaving the points as they
are.

Needs the project's build (annulus-edmd, annulus-rolls for --reanalyse, and
lmp-annulus for --engine lammps, in ANNULUS_BUILD_DIR, default <repo>/build)
and python3-numpy, python3-matplotlib.
"""
from __future__ import annotations

import argparse
import ctypes
import hashlib
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Sequence
from types import FrameType
from typing import Any, TextIO

from .fields import BIN_COLUMNS, FieldFile, InputError

# A point's result (result.json), and the running children by process id:
# (point, its step, the child).
Result = dict[str, Any]
Running = dict[int, "tuple[Point, int, subprocess.Popen[bytes]]"]

PROG = "annulus-phase-map"
# The repository: the default build directory is REPO/build.
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLASSES = ("clockwise", "counterclockwise", "double", "unclear")
DEFAULT_GRID = "0.2,0.4,0.6,0.8,1.0"
DEFAULT_NAME = "phase_map"
RESULT = "result.json"
# The version of result.json, part of the settings' signature: results of an
# earlier version (format 1 field files, the two-cell classification) are
# redone.
RESULT_VERSION = 2
# Keys the sweep sets itself; a --set of one of them would be overridden.
RESERVED_KEYS = ("restitution.inner", "restitution.outer", "seed", "output.directory",
                 "output.fields", "output.log", "output.snapshot", "output.data_file",
                 "output.equilibrated_data_file")
TABLE_COLUMNS = ("e_iw", "e_ow", "class", "strength", "error", "order", "order_err",
                 "inner_wall", "outer_wall", "cells", "eddies", "psi_pos", "psi_pos_err",
                 "psi_neg", "psi_neg_err", "samples", "blocks", "cpu_s", "wall_s")
# The keys of a complete result.json.
RESULT_KEYS = ("e_iw", "e_ow", "class", "strength", "error", "order", "order_error",
               "inner_wall", "outer_wall", "cells", "eddies", "criterion", "psi_pos",
               "psi_pos_err", "psi_neg", "psi_neg_err", "samples", "blocks", "averaging",
               "cpu_s", "wall_s", "fields", "signature")
# The roll criterion options of annulus-rolls, passed through by --reanalyse
# (the criterion keys of the field files' '# roll criterion:' line).
CRITERION_OPTIONS = ("wall_band", "bulk_fraction", "height_fraction", "flux_fraction",
                     "significance", "cell_significance")
# Options that set up runs, meaningless with --reanalyse.
RUN_OPTIONS = ("-j", "--jobs", "--seed", "--set", "--engine", "--law", "--contact-time",
               "--steps-per-contact")


class UsageError(Exception):
    """A bad option: exit status 2."""


class SweepError(Exception):
    """A failed run or an unusable output directory: exit status 1."""



# --------------------------------------------------------------------------
# Options
# --------------------------------------------------------------------------

def parse_values(text: str, option: str) -> list[float]:
    """A grid axis: 'a,b,c' or 'LO:HI:COUNT' (COUNT evenly spaced values)."""
    text = text.strip()
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise UsageError(f"{option}: a range is LO:HI:COUNT (got '{text}')")
        try:
            lo, hi, count = float(parts[0]), float(parts[1]), int(parts[2])
        except ValueError:
            raise UsageError(f"{option}: a range is LO:HI:COUNT with numbers LO, HI and a "
                             f"whole COUNT (got '{text}')") from None
        if count < 1 or (count == 1 and lo != hi) or not hi >= lo:
            raise UsageError(f"{option}: a range needs HI >= LO and COUNT >= 1 (COUNT = 1 only "
                             f"with LO = HI) (got '{text}')")
        values = [lo + (hi - lo) * k / (count - 1) if count > 1 else lo for k in range(count)]
        values = [round(v, 12) for v in values]
    else:
        values = []
        for item in text.split(","):
            try:
                values.append(float(item))
            except ValueError:
                raise UsageError(f"{option}: '{item.strip()}' is not a number (a list is "
                                 f"comma-separated, e.g. {DEFAULT_GRID})") from None
    for v in values:
        if not math.isfinite(v) or v < 0:
            raise UsageError(f"{option}: a restitution must be a finite number >= 0 (got {v:g})")
    labels = [f"{v:g}" for v in values]
    if len(set(labels)) != len(labels):
        raise UsageError(f"{option}: a value is given twice (got '{text}')")
    return sorted(values)


def named(argv: Sequence[str], *options: str) -> list[str]:
    """The options among these that the command line gives (--opt, --opt=V, -jN)."""
    return [o for o in options
            if any(a == o or a.startswith(o + "=") or (len(o) == 2 and a.startswith(o))
                   for a in argv)]


def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=PROG, allow_abbrev=False,
        description="Sweep the wall restitutions (e_iw, e_ow) of a scene, classify the "
                    "convection rolls of each point and draw the phase diagram; or, with "
                    "--reanalyse, redo the classification of a sweep's points "
                    "(docs/annulus_phase_map.rst).")
    parser.add_argument("scene", nargs="?",
                        help="scene file of annulus-edmd (docs/annulus_edmd.rst), e.g. "
                             "examples/scenes/phase_map_one_layer.yaml (not with "
                             "--reanalyse, which takes the sweep's settings from DIR)")
    parser.add_argument("--out", "-o", default="phase-map", metavar="DIR",
                        help="output directory (default: ./phase-map)")
    parser.add_argument("--inner", metavar="LIST",
                        help=f"e_iw values: comma-separated, or LO:HI:COUNT (default "
                             f"{DEFAULT_GRID}; with --reanalyse: those of the done points)")
    parser.add_argument("--outer", metavar="LIST",
                        help="e_ow values, as --inner (default the same)")
    parser.add_argument("--grid", metavar="LIST", help="e_iw and e_ow values at once (instead "
                        "of --inner and --outer)")
    parser.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 1, metavar="N",
                        help="points run at once (default: the number of cores, "
                             f"{os.cpu_count() or 1})")
    parser.add_argument("--seed", type=int, default=1, help="the seed of every point (default 1)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="scene override for every point, as annulus-edmd --set (e.g. "
                             "'run.averaging={periods: 1000}'); may be repeated")
    parser.add_argument("--engine", choices=("edmd", "lammps"), default="edmd",
                        help="hard spheres with annulus-edmd (default), or soft spheres with "
                             "LAMMPS and the plugin (build/lmp-annulus)")
    parser.add_argument("--law", choices=("hooke", "hertz"),
                        help="lammps: contact law (default hooke)")
    parser.add_argument("--contact-time", type=float, metavar="T",
                        help="lammps: grain-grain contact time, s (default 1e-4)")
    parser.add_argument("--steps-per-contact", type=float, metavar="S",
                        help="lammps: timesteps per contact (default 50)")
    parser.add_argument("--name", default=DEFAULT_NAME, metavar="NAME",
                        help=f"the table, figure (and with --reanalyse the results) are "
                             f"DIR/NAME.txt, DIR/NAME.png (DIR/NAME.json); default {DEFAULT_NAME}")
    group = parser.add_argument_group(
        "reanalysis", "redo the roll analysis of the done points in DIR with annulus-rolls "
        "--json, running no point; the criterion options are those of annulus-rolls "
        "(docs/fix_annulus_ave.rst), each file's own criterion where not given")
    group.add_argument("--reanalyse", action="store_true",
                       help="reanalyse the sweep in DIR (--out) instead of running one")
    group.add_argument("--defaults", action="store_true",
                       help="start from the package's default criterion instead of each "
                            "file's own")
    for key in CRITERION_OPTIONS:
        group.add_argument("--" + key.replace("_", "-"), type=float, metavar="X",
                           help=f"the criterion's {key}")
    group.add_argument("--blocks", metavar="FIRST:LAST",
                       help="analyse only the complete blocks FIRST to LAST of every point "
                            "(1-based), e.g. the first half of the averaging")
    return parser


def check_mode(args: argparse.Namespace, argv: Sequence[str]) -> None:
    """A sweep needs a SCENE and no criterion option; --reanalyse the reverse
    and no option that sets up runs."""
    criterion = named(argv, "--defaults", "--blocks", *("--" + k.replace("_", "-")
                                                         for k in CRITERION_OPTIONS))
    if args.reanalyse:
        if args.scene is not None:
            raise UsageError("--reanalyse takes the sweep's settings from DIR/sweep.json: "
                             f"give no SCENE (got '{args.scene}')")
        given = named(argv, *RUN_OPTIONS)
        if given:
            raise UsageError(f"{', '.join(given)}: not with --reanalyse (it runs no point)")
    else:
        if criterion:
            raise UsageError(f"{', '.join(criterion)}: only with --reanalyse")
        if args.scene is None:
            raise UsageError("no SCENE (give a scene file, or --reanalyse to redo the analysis "
                             "of the sweep in --out DIR)")


def grid_values(args: argparse.Namespace, argv: Sequence[str]) -> None:
    """args.inner_values and args.outer_values from --inner, --outer or --grid."""
    if args.grid is not None:
        explicit = named(argv, "--inner", "--outer")
        if explicit:
            raise UsageError(f"--grid sets both axes: give it without {' and '.join(explicit)}")
        args.inner = args.outer = args.grid
    # With --reanalyse, an axis not given is that of the done points (None here).
    for axis in ("inner", "outer"):
        text = getattr(args, axis)
        values = None
        if text is not None or not args.reanalyse:
            values = parse_values(DEFAULT_GRID if text is None else text,
                                  f"--{axis}" if args.grid is None else "--grid")
        setattr(args, f"{axis}_values", values)


def criterion_options(args: argparse.Namespace) -> list[str]:
    """The criterion options given, as annulus-rolls takes them."""
    criterion = []
    if args.defaults:
        criterion.append("--defaults")
    if args.blocks is not None:
        criterion += ["--blocks", args.blocks]
    for key in CRITERION_OPTIONS:
        value = getattr(args, key)
        if value is not None:
            if not math.isfinite(value):
                raise UsageError(f"--{key.replace('_', '-')} must be a finite number")
            criterion += ["--" + key.replace("_", "-"),
                          f"{value:g}" if float(f"{value:g}") == value else repr(value)]
    return criterion


def check_run_options(args: argparse.Namespace) -> None:
    """The options of a sweep (not --reanalyse), with the soft spheres' defaults."""
    if args.jobs < 1:
        raise UsageError(f"-j/--jobs must be >= 1 (got {args.jobs})")
    if args.seed < 0:
        raise UsageError(f"--seed must be >= 0 (got {args.seed})")
    for s in args.set:
        key, eq, _ = s.partition("=")
        if not eq or not key.strip():
            raise UsageError(f"--set needs KEY=VALUE (got '{s}')")
        if key.strip() in RESERVED_KEYS:
            raise UsageError(f"--set {key.strip()}: the sweep sets this key itself "
                             "(the grid gives the restitutions, --seed the seed, --out the "
                             "directory)")
    soft = {"--law": args.law, "--contact-time": args.contact_time,
            "--steps-per-contact": args.steps_per_contact}
    if args.engine == "edmd":
        given = [k for k, v in soft.items() if v is not None]
        if given:
            raise UsageError(f"{', '.join(given)}: only with --engine lammps")
    else:
        args.law = args.law or "hooke"
        args.contact_time = 1.0e-4 if args.contact_time is None else args.contact_time
        args.steps_per_contact = (50.0 if args.steps_per_contact is None
                                  else args.steps_per_contact)
        for name, value in (("--contact-time", args.contact_time),
                            ("--steps-per-contact", args.steps_per_contact)):
            if not (math.isfinite(value) and value > 0):
                raise UsageError(f"{name} must be > 0 (got {value:g})")
    if not os.path.isfile(args.scene):
        raise UsageError(f"no scene file {args.scene}")


def parse_arguments(argv: Sequence[str] | None) -> argparse.Namespace:
    """The checked options (UsageError on a bad one), with inner_values,
    outer_values and criterion (the options for annulus-rolls)."""
    args = make_parser().parse_args(argv)
    argv = sys.argv[1:] if argv is None else argv
    check_mode(args, argv)
    if not args.name or args.name in (".", "..") or "/" in args.name:
        raise UsageError(f"--name must be a file name without '/' (got '{args.name}')")
    grid_values(args, argv)
    args.criterion = criterion_options(args)
    if not args.reanalyse:
        check_run_options(args)
    return args


# --------------------------------------------------------------------------
# Points and their commands
# --------------------------------------------------------------------------

def point_name(e_iw: float, e_ow: float) -> str:
    return f"ei{e_iw:g}_eo{e_ow:g}"


class Point:
    def __init__(self, e_iw: float, e_ow: float, directory: str) -> None:
        self.e_iw, self.e_ow = e_iw, e_ow
        self.name = point_name(e_iw, e_ow)
        self.directory = directory
        self.result = None
        self.steps = []          # (command, cwd, log file), run in order
        self.cpu = 0.0
        self.started = None
        self.wall = 0.0
        self.error = None


def scene_arguments(args: argparse.Namespace, point: Point, directory: str) -> list[str]:
    """The scene, its overrides and the point's restitutions and outputs."""
    command = [os.path.abspath(args.scene), "-q", "-o", directory]
    for s in args.set:
        command += ["--set", s]
    command += ["--set", f"restitution.inner={point.e_iw!r}",
                "--set", f"restitution.outer={point.e_ow!r}", "--seed", str(args.seed),
                "--set", "output.log=log.edmd", "--set", "output.snapshot=none",
                "--set", "output.data_file=none"]
    return command


def plan_steps(args: argparse.Namespace, point: Point, edmd: str, lmp: str) -> None:
    run_dir = os.path.join(point.directory, "run")
    point.engine = args.engine
    if args.engine == "edmd":
        command = [edmd] + scene_arguments(args, point, run_dir) + [
            "--set", "output.fields=fields.txt"]
        point.steps = [(command, point.directory, os.path.join(point.directory, "edmd.out"))]
        point.fields = os.path.join(run_dir, "fields.txt")
        point.engine_log = os.path.join(run_dir, "log.edmd")
        return
    # Soft spheres: the engine equilibrates (the scene's equilibration only)
    # and writes the state; it then writes the LAMMPS input of the averaging,
    # which lmp-annulus runs from that state.
    hard, soft = os.path.join(run_dir, "hard"), os.path.join(run_dir, "soft")
    state = os.path.join(hard, "equilibrated.data")
    base = scene_arguments(args, point, hard) + [
        "--set", f"output.equilibrated_data_file={state}"]
    equilibrate = [edmd] + base + ["--set", "run.averaging=0", "--set", "output.fields=none"]
    generate = [edmd] + base + ["--lammps-input", os.path.join(soft, "in.soft"),
                                "--law", args.law, "--contact-time", repr(args.contact_time),
                                "--steps-per-contact", repr(args.steps_per_contact)]
    simulate = [lmp, "-in", "in.soft", "-log", "log.lammps", "-screen", "none"]
    point.steps = [(equilibrate, point.directory, os.path.join(point.directory, "edmd.out")),
                   (generate, point.directory, os.path.join(point.directory, "generate.out")),
                   (simulate, soft, os.path.join(point.directory, "lammps.out"))]
    point.fields = os.path.join(soft, "fields.txt")
    point.engine_log = os.path.join(hard, "log.edmd")
    point.make_dirs = [hard, soft]


def signature(args: argparse.Namespace) -> dict[str, Any]:
    """What makes two sweeps' points interchangeable."""
    with open(args.scene, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    # The scene by name and content, not by path: a copy of the repository
    # elsewhere resumes the same sweep.
    out = {"scene": os.path.basename(args.scene), "scene_sha256": digest, "set": list(args.set),
           "seed": args.seed, "engine": args.engine, "result_version": RESULT_VERSION}
    if args.engine == "lammps":
        out.update(law=args.law, contact_time=args.contact_time,
                   steps_per_contact=args.steps_per_contact)
    return out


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
    if result is None or any(k not in result for k in RESULT_KEYS):
        return None
    if result["signature"] != sign or result["class"] not in CLASSES:
        return None
    if f"{result['e_iw']:g}" != f"{point.e_iw:g}" or f"{result['e_ow']:g}" != f"{point.e_ow:g}":
        return None
    return result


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
    return {
        "e_iw": point.e_iw, "e_ow": point.e_ow, "class": name, "code": analysis["code"],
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
    }


def field_header(path: str) -> dict[str, Any]:
    """The header of a point's field file (format 2, read by annulus.fields)."""
    try:
        return FieldFile(path, BIN_COLUMNS).meta
    except InputError as error:
        raise SweepError(str(error)) from None


def read_result(point: Point, sign: dict[str, Any]) -> Result:
    """The classification of a finished point from its field file header."""
    meta = field_header(point.fields)
    grains, equilibration = engine_header(point.engine_log)
    end = float(meta.get("time", "nan"))
    # The engine's clock starts at 0 and its fields cover the time after the
    # equilibration; the LAMMPS run's clock starts at the end of it.
    averaging = end - equilibration if point.engine == "edmd" and equilibration is not None \
        else end
    return dict(analysis_result(point, meta, header_analysis(meta)), averaging=averaging,
                grains=grains, cpu_s=point.cpu, wall_s=point.wall,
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

    def __init__(self, total: int, jobs: int, log: TextIO) -> None:
        self.total, self.jobs, self.log = total, jobs, log
        self.done = 0
        self.start = time.monotonic()
        self.walls = []

    def say(self, text: str) -> None:
        print(text, flush=True)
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
        self.say(f"[{self.done:>{width}}/{self.total}] e_iw {point.e_iw:<5g} e_ow "
                 f"{point.e_ow:<5g} {text} | elapsed {clock(elapsed)}, ETA {eta}")


def run_points(points: list[Point], args: argparse.Namespace, sign: dict[str, Any],
               progress: Progress, edmd: str, lmp: str) -> list[Point]:
    # The costly points first (low e_ow: grains pinched against the outer
    # wall rattle under the TC model), so that the workers finish together.
    queue = sorted((p for p in points if p.result is None), key=lambda p: (p.e_ow, p.e_iw))
    running = {}
    failures = []

    def finish(point: Point) -> None:
        point.wall = time.monotonic() - point.started
        try:
            point.result = read_result(point, sign)
            write_atomically(os.path.join(point.directory, RESULT),
                             json.dumps(point.result, indent=1) + "\n")
            text = f"{describe(point.result)}, {point.cpu:.1f} s CPU"
        except (SweepError, OSError) as error:
            point.result, point.error = None, str(error)
            failures.append(point)
            text = f"FAILED: {error}"
        progress.finished(point, text, len(queue), [p for p, _, _ in running.values()])

    try:
        while queue or running:
            while queue and len(running) < args.jobs:
                point = queue.pop(0)
                # Whatever an interrupted attempt (or other settings) left is
                # not a result.
                shutil.rmtree(os.path.join(point.directory, "run"), ignore_errors=True)
                os.makedirs(point.directory, exist_ok=True)
                if os.path.exists(os.path.join(point.directory, RESULT)):
                    os.remove(os.path.join(point.directory, RESULT))
                for d in getattr(point, "make_dirs", [os.path.join(point.directory, "run")]):
                    os.makedirs(d, exist_ok=True)
                point.started = time.monotonic()
                start(point, 0, running)
            pid, status, usage = os.wait4(-1, 0)
            if pid not in running:
                continue
            point, step, child = running.pop(pid)
            child.returncode = os.waitstatus_to_exitcode(status)
            point.cpu += usage.ru_utime + usage.ru_stime
            if child.returncode != 0:
                point.wall = time.monotonic() - point.started
                command, _, log_path = point.steps[step]
                point.error = (f"{os.path.basename(command[0])} exited with "
                               f"{child.returncode}; end of {log_path}:\n"
                               f"{tail(log_path)}")
                failures.append(point)
                progress.finished(point, f"FAILED: {point.error}", len(queue),
                                  [p for p, _, _ in running.values()])
            elif step + 1 < len(point.steps):
                start(point, step + 1, running)
            else:
                finish(point)
    finally:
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
    return failures


# --------------------------------------------------------------------------
# Table and figure
# --------------------------------------------------------------------------

def number(x: float | None, digits: int = 6) -> str:
    return "nan" if x is None or not math.isfinite(x) else f"{x:.{digits}g}"


def criterion_text(criterion: dict[str, float]) -> str:
    """'wall_band 2 bulk_fraction 0.9 ...' (the '# roll criterion:' layout)."""
    return " ".join(f"{k} {number(criterion.get(k))}" for k in CRITERION_OPTIONS)


def write_table(path: str, args: argparse.Namespace, results: list[Result], missing: list[str],
                geometry: dict[str, Any], source: str) -> None:
    lines = [f"# annulus-phase-map: {args.scene}, "
             f"engine {args.engine}, seed {args.seed}" + (
                 f", {args.law} contact time {args.contact_time:g} s, "
                 f"{args.steps_per_contact:g} steps per contact" if args.engine == "lammps"
                 else ""),
             f"# overrides: {' '.join(args.set) if args.set else 'none'}",
             f"# N {geometry['grains']} R_i/R_o {number(geometry['ratio'])}; "
             f"averaging {number(geometry['averaging'])} s per point; "
             f"units of strength and psi: {geometry['units']}",
             f"# class, strength, order from {source} (criterion: {geometry['criterion']})",
             "# order, order_err: the inner wall's share of the walls' down-flux (0 clockwise, "
             "1 counterclockwise) and its error; inner_wall, outer_wall: the walls' verdicts; "
             "cells, eddies: the cells listed and the eddies among them; psi_pos / psi_neg: "
             "psi at the window's extremes; cpu_s, wall_s: run time of the point",
             f"# missing: {' '.join(missing) if missing else 'none'}",
             "# columns: " + " ".join(TABLE_COLUMNS)]
    for r in results:
        lines.append(" ".join([f"{r['e_iw']:g}", f"{r['e_ow']:g}", r["class"],
                               number(r["strength"]), number(r["error"], 4),
                               number(r["order"], 4), number(r["order_error"], 3),
                               r["inner_wall"]["verdict"], r["outer_wall"]["verdict"],
                               str(r["cells"]), str(r["eddies"]),
                               number(r["psi_pos"]), number(r["psi_pos_err"], 4),
                               number(r["psi_neg"]), number(r["psi_neg_err"], 4),
                               str(r["samples"]), str(r["blocks"]),
                               f"{r['cpu_s']:.2f}", f"{r['wall_s']:.2f}"]))
    write_atomically(path, "\n".join(lines) + "\n")


# The marker of each class; the colour of a point is its order parameter.
MARKERS = {"clockwise": ("o", "clockwise (down at the outer wall)"),
           "counterclockwise": ("s", "counterclockwise (down at the inner wall)"),
           "double": ("D", "double (down at both walls)"),
           "unclear": ("X", "unclear (open, whatever its order)")}
ORDER_COLOURS = "RdBu"      # 0 red (clockwise, psi > 0), 1 blue (as the flow figures)


def draw(path: str, args: argparse.Namespace, results: list[Result], geometry: dict[str, Any],
         note: str = "") -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize
    values = [r["e_iw"] for r in results] + [r["e_ow"] for r in results] \
        + list(args.inner_values) + list(args.outer_values)
    lo, hi = min(values), max(values)
    pad = 0.08 * max(hi - lo, 0.2)
    cmap, norm = plt.get_cmap(ORDER_COLOURS), Normalize(0.0, 1.0)
    fig, ax = plt.subplots(figsize=(8.4, 7.0), layout="constrained")
    for name in CLASSES:
        pick = [r for r in results if r["class"] == name]
        marker, label = MARKERS[name]
        for r in pick:
            # An unclear point is open; a point without an order is grey.
            colour = cmap(norm(r["order"])) if math.isfinite(r["order"]) else "0.6"
            face = "none" if name == "unclear" else colour
            ax.scatter([r["e_iw"]], [r["e_ow"]], marker=marker, s=130, facecolors=[face],
                       edgecolors="k", linewidths=1.2 if name == "unclear" else 0.7, zorder=5)
        ax.scatter([], [], marker=marker, s=90, facecolors="none" if name == "unclear" else "0.8",
                   edgecolors="k", linewidths=1.0, label=f"{label}: {len(pick)}")
        # The order parameter and its error above each point.
        for r in pick:
            if math.isfinite(r["order"]):
                text = f"{r['order']:.2f}" + (f" ± {r['order_error']:.2f}"
                                              if math.isfinite(r["order_error"]) else "")
                ax.annotate(text, (r["e_iw"], r["e_ow"]), xytext=(0, 10), ha="center",
                            textcoords="offset points", fontsize=7, color="0.25")
    fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=ax, shrink=0.8,
                 ticks=[0.0, 0.25, 0.5, 0.75, 1.0],
                 label="order parameter: inner wall's share of the down-flux\n"
                       "(0 clockwise, 1 counterclockwise; grey: no value)")
    x = np.linspace(lo - pad, hi + pad, 200)
    ratio = geometry["ratio"]
    if math.isfinite(ratio):
        ax.plot(x, 1.0 - ratio * (1.0 - x), color="k", lw=1.4,
                label=rf"equal dissipation, Eq. (5): $e_{{ow}} = 1 - (R_i/R_o)(1 - e_{{iw}})$, "
                      rf"$R_i/R_o$ = {ratio:.4g}")
    ax.plot(x, 1.3 * x, color="darkorange", lw=1.4, ls="--",
            label=r"$e_{iw} = e_{ow}/1.3$ (reported for four layers)")
    ax.set_xlim(lo - pad, hi + pad)
    ax.set_ylim(lo - pad, hi + pad)
    ax.set_aspect("equal")
    ax.set_xlabel(r"inner wall restitution $e_{iw}$")
    ax.set_ylabel(r"outer wall restitution $e_{ow}$")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), fontsize=8, frameon=False)
    engine = ("hard spheres (annulus-edmd)" if args.engine == "edmd" else
              f"soft spheres (LAMMPS, {args.law}, $t_c$ = {args.contact_time:g} s)")
    averaging = f"{number(geometry['averaging'], 4)} s of averaging per point"
    if getattr(args, "blocks", None):
        averaging = f"blocks {args.blocks} of each point's {number(geometry['averaging'], 4)} s"
    ax.set_title(f"roll phase diagram: {os.path.basename(args.scene)}, "
                 f"N = {geometry['grains']}\n{engine}\n{averaging}; numbers: order parameter "
                 f"± error{note}", fontsize=10)
    fig.savefig(path + f".part{os.getpid()}.png", dpi=130, bbox_inches="tight")
    plt.close(fig)
    os.replace(path + f".part{os.getpid()}.png", path)


def geometry_of(results: list[Result]) -> dict[str, Any]:
    def first(key: str) -> Any:
        for r in results:
            if r.get(key) is not None:
                return r[key]
        return None
    r_i, r_o = first("R_i"), first("R_o")
    criteria = sorted({criterion_text(r["criterion"]) for r in results})
    return {"grains": first("grains"), "ratio": r_i / r_o if r_i and r_o else math.nan,
            "units": first("units") or "?",
            "criterion": criteria[0] if len(criteria) == 1 else
            "differs between the points, see their result.json" if criteria else "none",
            "averaging": first("averaging") or math.nan}


def write_outputs(out: str, args: argparse.Namespace, results: list[Result], missing: list[str],
                  source: str, note: str = "") -> str:
    """DIR/NAME.txt and (with a point) DIR/NAME.png; returns what was written."""
    geometry = geometry_of(results)
    table, figure = os.path.join(out, args.name + ".txt"), os.path.join(out, args.name + ".png")
    write_table(table, args, results, missing, geometry, source)
    if not results:
        return f"table {table}"
    draw(figure, args, results, geometry, note)
    return f"table {table}, figure {figure}"


# --------------------------------------------------------------------------
# Reanalysis of a sweep's points (--reanalyse)
# --------------------------------------------------------------------------

def sweep_points(out: str, sign: dict[str, Any]) -> dict[tuple[str, str], tuple[Point, Result]]:
    """The done points of the sweep in out: (Point, its result.json) by their
    (e_iw, e_ow) labels. A result counts when it names its restitutions and
    field file and has the sweep's settings (of any RESULT_VERSION: the field
    file says whether it can be reanalysed)."""
    found = {}
    directory = os.path.join(out, "points")
    names = sorted(os.listdir(directory)) if os.path.isdir(directory) else []
    for name in names:
        result = read_json(os.path.join(directory, name, RESULT))
        if result is None or any(k not in result for k in ("e_iw", "e_ow", "fields",
                                                           "signature")) \
                or not isinstance(result["signature"], dict):
            continue
        if {k: v for k, v in result["signature"].items() if k != "result_version"} != \
                {k: v for k, v in sign.items() if k != "result_version"}:
            continue
        point = Point(result["e_iw"], result["e_ow"], os.path.join(directory, name))
        point.fields = os.path.join(point.directory, result["fields"])
        found[(f"{point.e_iw:g}", f"{point.e_ow:g}")] = (point, result)
    return found


def run_annulus_rolls(rolls: str, options: list[str], paths: list[str]) -> list[dict[str, Any]]:
    """annulus-rolls --json on the field files: one analysis per path, in order."""
    done = subprocess.run([rolls, "--json"] + options + paths, stdin=subprocess.DEVNULL,
                          capture_output=True, text=True)
    if done.returncode != 0:
        raise SweepError(f"{os.path.basename(rolls)} {' '.join(options)} exited with "
                         f"{done.returncode}: {done.stderr.strip()}")
    try:
        analyses = json.loads(done.stdout)
    except ValueError as error:
        raise SweepError(f"{rolls}: its --json output does not parse ({error})") from None
    if not isinstance(analyses, list) or [a.get("path") for a in analyses] != paths:
        raise SweepError(f"{rolls}: its --json output does not list the {len(paths)} field "
                         "files given, in order")
    return analyses


def reanalyse(args: argparse.Namespace, out: str, rolls: str) -> int:
    """--reanalyse: the classification of the sweep's done points redone by
    annulus-rolls; writes DIR/NAME.{txt,png,json}, runs and changes no point."""
    sign = read_json(os.path.join(out, "sweep.json"))
    if sign is None:
        raise SweepError(f"{out}: no readable sweep.json: not the directory of a sweep "
                         "(give it with --out)")
    # The table and figure name the sweep's settings.
    args.scene, args.engine = sign.get("scene", "?"), sign.get("engine", "edmd")
    args.seed, args.set = sign.get("seed"), sign.get("set", [])
    args.law, args.contact_time = sign.get("law"), sign.get("contact_time")
    args.steps_per_contact = sign.get("steps_per_contact")
    found = sweep_points(out, sign)
    if not found:
        raise SweepError(f"{out}: no done point to reanalyse")
    for axis, k in (("inner", 0), ("outer", 1)):
        if getattr(args, f"{axis}_values") is None:
            setattr(args, f"{axis}_values", sorted({float(key[k]) for key in found}))
    grid = [(f"{e_iw:g}", f"{e_ow:g}") for e_iw in args.inner_values
            for e_ow in args.outer_values]
    chosen = [found[key] for key in grid if key in found]
    missing = [point_name(float(a), float(b)) for a, b in grid if (a, b) not in found]
    if not chosen:
        raise SweepError(f"{out}: no done point on the grid given")
    metas = [field_header(point.fields) for point, _ in chosen]
    analyses = run_annulus_rolls(rolls, args.criterion, [point.fields for point, _ in chosen])
    options = " ".join(args.criterion) if args.criterion else "each file's own criterion"
    results = []
    with open(os.path.join(out, "log.txt"), "a") as log:
        progress = Progress(len(chosen), 1, log)
        progress.say(f"# {time.strftime('%Y-%m-%d %H:%M:%S')} {PROG} "
                     + " ".join(args.argv))
        progress.say(f"{PROG}: reanalysing {len(chosen)} points of {out} with annulus-rolls "
                     f"({options}); no point is run")
        for (point, old), meta, analysis in zip(chosen, metas, analyses):
            result = dict(analysis_result(point, meta, analysis),
                          averaging=old.get("averaging"), grains=old.get("grains"),
                          cpu_s=old.get("cpu_s", math.nan), wall_s=old.get("wall_s", math.nan),
                          fields=old["fields"], signature=sign,
                          reanalysis={"options": args.criterion, "blocks": analysis["blocks"],
                                      "file_class": meta["rolls"]["name"],
                                      "file_order": meta["rolls"]["order"]})
            results.append(result)
            change = ("" if result["class"] == meta["rolls"]["name"] else
                      f" [the file's own: {meta['rolls']['name']}]")
            progress.say(f"e_iw {point.e_iw:<5g} e_ow {point.e_ow:<5g} {describe(result)}"
                         + change)
        results.sort(key=lambda r: (r["e_iw"], r["e_ow"]))
        source = ("annulus-rolls --json " + " ".join(args.criterion) if args.criterion else
                  "annulus-rolls --json (each file's own criterion)")
        written = write_outputs(out, args, results, missing, source,
                                note=f"\nreanalysed: {options}")
        path = os.path.join(out, args.name + ".json")
        write_atomically(path, json.dumps({"options": args.criterion, "sweep": sign,
                                           "points": results}, indent=1) + "\n")
        progress.say(f"{PROG}: {len(results)} points reanalysed, {written}, results {path}")
    if missing:
        print(f"{PROG}: error: {len(missing)} point(s) of the grid not done: "
              f"{' '.join(missing)}", file=sys.stderr)
        return 1
    return 0


# --------------------------------------------------------------------------

def main(argv: Sequence[str] | None = None) -> int:
    try:
        args = parse_arguments(argv)
    except UsageError as error:
        print(f"{PROG}: error: {error}", file=sys.stderr)
        return 2
    args.argv = sys.argv[1:] if argv is None else argv
    try:
        import numpy  # noqa: F401
        import matplotlib  # noqa: F401
    except ImportError as error:
        print(f"{PROG}: error: needs numpy and matplotlib ({error})", file=sys.stderr)
        return 1
    build = os.environ.get("ANNULUS_BUILD_DIR", os.path.join(REPO, "build"))
    edmd, lmp = os.path.join(build, "annulus-edmd"), os.path.join(build, "lmp-annulus")
    rolls = os.path.join(build, "annulus-rolls")
    needed = [rolls] if args.reanalyse else [edmd] + ([lmp] if args.engine == "lammps" else [])
    for exe in needed:
        if not os.access(exe, os.X_OK):
            print(f"{PROG}: error: no {exe} (build the project: tools/setup.sh, or set "
                  "ANNULUS_BUILD_DIR)", file=sys.stderr)
            return 1
    out = os.path.abspath(args.out)
    if args.reanalyse:
        try:
            return reanalyse(args, out, rolls)
        except (SweepError, OSError) as error:
            print(f"{PROG}: error: {error}", file=sys.stderr)
            return 1
    sign = signature(args)
    try:
        os.makedirs(os.path.join(out, "points"), exist_ok=True)
        note = check_settings(out, sign)
    except (SweepError, OSError) as error:
        print(f"{PROG}: error: {error}", file=sys.stderr)
        return 1

    points = []
    for e_iw in args.inner_values:
        for e_ow in args.outer_values:
            p = Point(e_iw, e_ow, os.path.join(out, "points", point_name(e_iw, e_ow)))
            plan_steps(args, p, edmd, lmp)
            p.result = load_result(p, sign)
            points.append(p)

    interrupted = []

    def stop(signum: int, _frame: FrameType | None) -> None:
        interrupted.append(signum)
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, stop)
    with open(os.path.join(out, "log.txt"), "a") as log:
        progress = Progress(len(points), args.jobs, log)
        before = [p for p in points if p.result is not None]
        progress.say(f"# {time.strftime('%Y-%m-%d %H:%M:%S')} {PROG} " + " ".join(args.argv))
        if note:
            progress.say(f"{PROG}: {note}")
        progress.say(f"{PROG}: {len(points)} points ({len(args.inner_values)} e_iw x "
                     f"{len(args.outer_values)} e_ow), {len(before)} done before, "
                     f"{len(points) - len(before)} to run, {args.jobs} at once; engine "
                     f"{args.engine}; in {out}")
        for p in before:
            progress.finished(p, f"{describe(p.result)} (done before, skipped)", 0, [])
        progress.done = len(before)
        try:
            failures = run_points(points, args, sign, progress, edmd, lmp)
        except KeyboardInterrupt:
            progress.say(f"{PROG}: interrupted; the finished points are kept, run the same "
                         "command again to resume")
            return 130 if not interrupted else 128 + interrupted[0]
        results = [p.result for p in points if p.result is not None]
        missing = [p.name for p in points if p.result is None]
        try:
            written = write_outputs(out, args, results, missing,
                                    "each field file's '# rolls' line")
        except OSError as error:
            print(f"{PROG}: error: cannot write {error.filename or out}: {error.strerror}",
                  file=sys.stderr)
            return 1
        cpu = sum(p.result["cpu_s"] for p in points if p.result is not None)
        progress.say(f"{PROG}: {len(results)} of {len(points)} points done ({cpu:.1f} s CPU "
                     f"in all), {written}")
        if failures or missing:
            for p in failures:
                print(f"{PROG}: error: point e_iw {p.e_iw:g} e_ow {p.e_ow:g}: {p.error}",
                      file=sys.stderr)
            print(f"{PROG}: error: {len(missing)} point(s) failed: {' '.join(missing)}",
                  file=sys.stderr)
            return 1
    return 0


def check_settings(out: str, sign: dict[str, Any]) -> str | None:
    """A directory holds one sweep's settings: points of other settings are
    never mixed in (the grid may differ from run to run). Settings that differ
    only in the result version are taken over (the old points are redone);
    returns a note saying so, else None."""
    path = os.path.join(out, "sweep.json")
    old = read_json(path) if os.path.exists(path) else sign
    if old is None:
        raise SweepError(f"{out} holds a sweep with other settings ((unreadable sweep.json) "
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
