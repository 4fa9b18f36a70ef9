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
import hashlib
import json
import math
import os
import subprocess
import sys
import time
from collections.abc import Sequence
from typing import Any

from .sweep_run import (CLASSES, OUTPUT_KEYS, RESULT, RESULT_VERSION, Point,
                        Progress, Result, SweepError, UsageError, analysis_result,
                        check_settings, describe, field_header, load_result, plan_steps,
                        read_json, run_logged, write_atomically)

PROG = "annulus-phase-map"
# The repository: the default build directory is REPO/build.
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT_GRID = "0.2,0.4,0.6,0.8,1.0"
DEFAULT_NAME = "phase_map"
# Keys the sweep sets itself; a --set of one of them would be overridden.
RESERVED_KEYS = ("restitution.inner", "restitution.outer", "seed") + OUTPUT_KEYS
TABLE_COLUMNS = ("e_iw", "e_ow", "class", "strength", "error", "order", "order_err",
                 "inner_wall", "outer_wall", "cells", "eddies", "psi_pos", "psi_pos_err",
                 "psi_neg", "psi_neg_err", "samples", "blocks", "cpu_s", "wall_s")
# The roll criterion options of annulus-rolls, passed through by --reanalyse
# (the criterion keys of the field files' '# roll criterion:' line).
CRITERION_OPTIONS = ("wall_band", "bulk_fraction", "height_fraction", "flux_fraction",
                     "significance", "cell_significance")
# Options that set up runs, meaningless with --reanalyse.
RUN_OPTIONS = ("-j", "--jobs", "--seed", "--set", "--engine", "--law", "--contact-time",
               "--steps-per-contact")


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
# Points: the sweep's points (annulus.sweep_run) named by their restitutions
# --------------------------------------------------------------------------

def point_name(e_iw: float, e_ow: float) -> str:
    return f"ei{e_iw:g}_eo{e_ow:g}"


class PhasePoint(Point):
    """A point of the map: restitution.inner = e_iw, restitution.outer = e_ow,
    named by them in its directory, progress lines and result.json."""

    naming = ("e_iw", "e_ow")

    def __init__(self, e_iw: float, e_ow: float, directory: str) -> None:
        super().__init__({"restitution.inner": e_iw, "restitution.outer": e_ow},
                         point_name(e_iw, e_ow), directory,
                         label=f"e_iw {e_iw:<5g} e_ow {e_ow:<5g}")
        self.e_iw, self.e_ow = e_iw, e_ow

    def identity(self) -> dict[str, Any]:
        return {"e_iw": self.e_iw, "e_ow": self.e_ow}

    def matches(self, result: Result) -> bool:
        return (f"{result['e_iw']:g}", f"{result['e_ow']:g}") == (f"{self.e_iw:g}",
                                                                 f"{self.e_ow:g}")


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
        point = PhasePoint(result["e_iw"], result["e_ow"], os.path.join(directory, name))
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
            p = PhasePoint(e_iw, e_ow, os.path.join(out, "points", point_name(e_iw, e_ow)))
            plan_steps(args, p, edmd, lmp)
            p.result = load_result(p, sign)
            points.append(p)

    before = sum(p.result is not None for p in points)
    header = [f"# {time.strftime('%Y-%m-%d %H:%M:%S')} {PROG} " + " ".join(args.argv)]
    header += [f"{PROG}: {note}"] if note else []
    header.append(f"{PROG}: {len(points)} points ({len(args.inner_values)} e_iw x "
                  f"{len(args.outer_values)} e_ow), {before} done before, "
                  f"{len(points) - before} to run, {args.jobs} at once; engine "
                  f"{args.engine}; in {out}")

    def finish_run(progress: Progress, failures: list[Point]) -> int:
        results = [p.result for p in points if p.result is not None]
        missing = [p.name for p in points if p.result is None]
        try:
            written = write_outputs(out, args, results, missing,
                                    "each field file's '# rolls' line")
        except OSError as error:
            print(f"{PROG}: error: cannot write {error.filename or out}: {error.strerror}",
                  file=sys.stderr)
            return 1
        cpu = sum(r["cpu_s"] for r in results)
        progress.say(f"{PROG}: {len(results)} of {len(points)} points done ({cpu:.1f} s CPU "
                     f"in all), {written}")
        if not failures and not missing:
            return 0
        for p in failures:
            print(f"{PROG}: error: point e_iw {p.e_iw:g} e_ow {p.e_ow:g}: {p.error}",
                  file=sys.stderr)
        print(f"{PROG}: error: {len(missing)} point(s) failed: {' '.join(missing)}",
              file=sys.stderr)
        return 1

    # The costly points first (low e_ow: grains pinched against the outer
    # wall rattle under the TC model), so that the workers finish together.
    return run_logged(out, points, args.jobs, sign, header,
                      f"{PROG}: interrupted; the finished points are kept, run the same "
                      "command again to resume", finish_run, order=lambda p: (p.e_ow, p.e_iw))
