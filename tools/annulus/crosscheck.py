"""annulus-crosscheck: one scene with soft spheres (LAMMPS and the USER-ANNULUS
plugin) and with hard spheres (the reference engine annulus-edmd), from the
same initial state, and a report of how their time-averaged fields, roll
classifications, energy budgets and run times compare, with the statistical
error bars of both (docs/annulus_crosscheck.rst).

    tools/annulus-crosscheck SCENE [--out DIR] [--law hooke|hertz]
        [--contact-time T] [--steps-per-contact S] [--set KEY=VALUE ...]

1. annulus-edmd writes the soft-sphere LAMMPS input of the scene
   (DIR/soft/in.soft, kept for the user), which starts from the state at the
   end of the equilibration with the drive's clock where the engine's was;
2. annulus-edmd runs the scene (DIR/hard), writes that state as a LAMMPS
   data file, and logs at every log time of the soft run;
3. lmp-annulus runs the soft input (DIR/soft);
4. the two field files and the two energy budgets (over the same window,
   with the same blocks) are compared and the report is printed and written
   to DIR/report.txt (and, for scripts, DIR/report.json: strict JSON, null
   for a missing value).

Needs the project's build (annulus-edmd and lmp-annulus in the build
directory: ANNULUS_BUILD_DIR, default <repo>/build) and python3-numpy.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
from collections.abc import Callable, Sequence
from fractions import Fraction
from types import ModuleType
from typing import TYPE_CHECKING, Any

from .fields import DataSet, InputError

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

# A row of a log table by column name, and an energy budget (budget()).
Row = dict[str, float]
Budget = dict[str, Any]

# The repository: the default build directory is REPO/build.
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))



class CrossCheckError(Exception):
    pass


def run(command: list[str], cwd: str, log_path: str) -> float:
    """Runs a command, its output to log_path; returns its CPU time (user +
    sys, with its children): on a shared machine wall time measures the load."""
    with open(log_path, "w") as log:
        proc = subprocess.Popen(command, cwd=cwd, stdout=log, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(proc.pid, 0)
    returncode = os.waitstatus_to_exitcode(status)
    elapsed = usage.ru_utime + usage.ru_stime
    if returncode != 0:
        with open(log_path) as log:
            tail = "".join(log.readlines()[-8:])
        raise CrossCheckError(f"{' '.join(command)} failed (exit {returncode}); "
                              f"end of {log_path}:\n{tail}")
    return elapsed


# --------------------------------------------------------------------------
# Comparisons
# --------------------------------------------------------------------------

def compare(name: str, a: ArrayLike, ea: ArrayLike, b: ArrayLike, eb: ArrayLike,
            np: ModuleType) -> dict[str, Any]:
    """Differences of soft (a) against hard (b) values with their errors:
    relative L2 and largest relative difference, and how many of the
    differences lie within 2 combined standard errors."""
    a, ea, b, eb = (np.asarray(x, dtype=float) for x in (a, ea, b, eb))
    ok = np.isfinite(a) & np.isfinite(b) & np.isfinite(ea) & np.isfinite(eb)
    n = int(ok.sum())
    if n == 0:
        return {"name": name, "n": 0}
    a, ea, b, eb = a[ok], ea[ok], b[ok], eb[ok]
    diff = a - b
    combined = np.sqrt(ea ** 2 + eb ** 2)
    scale = np.sqrt(np.mean(b ** 2))
    # Rows empty in both (above the bed) agree exactly: z = 0, not 0/0.
    with np.errstate(divide="ignore", invalid="ignore"):
        z = np.where(combined > 0, diff / combined, np.where(diff == 0, 0.0, np.inf))
    return {
        "name": name,
        "n": n,
        "l2": float(np.sqrt(np.mean(diff ** 2)) / scale) if scale > 0 else math.nan,
        "max": float(np.max(np.abs(diff)) / scale) if scale > 0 else math.nan,
        "within": int(np.sum(np.abs(z) <= 2.0)),
        "chi2": float(np.mean(z ** 2)),
        "l2_error": float(np.sqrt(np.mean(combined ** 2)) / scale) if scale > 0 else math.nan,
    }


def field_comparisons(soft: DataSet, hard: DataSet,
                      np: ModuleType) -> tuple[list[dict[str, Any]], float, int]:
    if (soft.nr, soft.nz) != (hard.nr, hard.nz) or soft.units != hard.units:
        raise CrossCheckError("the two field files have different grids or units")
    out = []
    zs, zh = soft.z_profile, hard.z_profile
    if zs is not None and zh is not None:
        out.append(compare("eta(z)", zs.data["eta"], zs.data["eta_err"], zh.data["eta"],
                           zh.data["eta_err"], np))
    for column, label in (("T2_z", "T_z(z)"), ("T2_x", "T_x(z)")):
        a, ea = soft.height_profile(column)
        b, eb = hard.height_profile(column)
        out.append(compare(label, a, ea, b, eb, np))
    both = soft.reliable & hard.reliable
    for column in ("eta", "v_r", "v_z", "T2_z", "T2_x", "Tf_z", "Tf_x"):
        if column not in soft.bins.data or column + "_err" not in soft.bins.data:
            continue
        pick = lambda ds, c: ds.grid_of(c)[both]
        out.append(compare(f"{column}(r, z)", pick(soft, column), pick(soft, column + "_err"),
                           pick(hard, column), pick(hard, column + "_err"), np))
    # Correlation of the two mean velocity fields (v_r, v_z) over the bins
    # reliable in both, weighted by the hard-sphere counts.
    vs = np.concatenate([soft.grid_of("v_r")[both], soft.grid_of("v_z")[both]])
    vh = np.concatenate([hard.grid_of("v_r")[both], hard.grid_of("v_z")[both]])
    w = np.concatenate([hard.grid_of("count")[both]] * 2)
    ok = np.isfinite(vs) & np.isfinite(vh)
    correlation = math.nan
    if ok.sum() > 2:
        vs, vh, w = vs[ok], vh[ok], w[ok]
        ms, mh = np.average(vs, weights=w), np.average(vh, weights=w)
        cov = np.average((vs - ms) * (vh - mh), weights=w)
        var = np.average((vs - ms) ** 2, weights=w) * np.average((vh - mh) ** 2, weights=w)
        correlation = float(cov / math.sqrt(var)) if var > 0 else math.nan
    return out, correlation, int(both.sum())


# --------------------------------------------------------------------------
# Energy budgets over the averaging window
# --------------------------------------------------------------------------

def table_rows(path: str, first_column: str) -> list[Row]:
    """Rows of the last whitespace table whose header starts with first_column
    (LAMMPS prints one per run)."""
    header, rows = None, []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == first_column:
                header, rows = parts, []
                continue
            if header is None or line.startswith("#"):
                continue
            try:
                values = [float(p) for p in parts]
            except ValueError:
                continue    # warnings and other text between the rows
            if len(values) == len(header):
                rows.append(dict(zip(header, values)))
    return rows


BUDGET_TERMS = ("work", "base", "inner", "outer", "lid", "grain")


def window_boundaries(t_start: float, t_stop: float, interval: float) -> list[float]:
    """The block boundaries of an averaging window: every log interval from
    its start, and its end (a last, shorter block when the interval does not
    divide the window)."""
    tolerance = 1e-6 * interval
    out, k = [], 0
    while t_start + k * interval < t_stop - 0.01 * interval:
        out.append(t_start + k * interval)
        k += 1
    if not out or t_stop - out[-1] > tolerance:
        out.append(t_stop)
    return out


def budget(rows: list[Row], time_of: Callable[[Row], float],
           columns: dict[str, Callable[[Row], float]], boundaries: list[float],
           interval: float) -> Budget:
    """Mean power of each term over the window from boundaries[0] to
    boundaries[-1] (cumulative tallies, from the rows at those times), with
    its standard error from the whole log intervals taken as blocks. Both
    sides use the same boundaries: the same window and the same blocks. A
    boundary without a row (within 1% of an interval) is left out; without
    rows at both ends the powers are None (missing), and so are the errors
    with fewer than two whole intervals."""
    times = [time_of(r) for r in rows]
    tolerance = 0.01 * interval
    picked = []
    for b in boundaries:
        k = min(range(len(rows)), key=lambda i: abs(times[i] - b)) if rows else None
        if k is not None and abs(times[k] - b) <= tolerance and (not picked or k > picked[-1][0]):
            picked.append((k, b))
    out = {"window": [boundaries[0], boundaries[-1]], "span": boundaries[-1] - boundaries[0],
           "intervals": max(0, len(picked) - 1), "whole_intervals": 0, "missing": None}
    ends = {b for _, b in picked}
    if boundaries[0] not in ends or boundaries[-1] not in ends:
        absent = [f"{b:.6g}" for b in (boundaries[0], boundaries[-1]) if b not in ends]
        out["missing"] = f"no log row at t = {' and '.join(absent)} s"
        for term in BUDGET_TERMS:
            out[term] = [None, None]
        return out
    first, last = rows[picked[0][0]], rows[picked[-1][0]]
    span = time_of(last) - time_of(first)
    whole = [(rows[a], rows[b]) for (a, _), (b, _) in zip(picked, picked[1:])
             if time_of(rows[b]) - time_of(rows[a]) >= 0.99 * interval]
    out["whole_intervals"] = len(whole)
    for term in BUDGET_TERMS:
        value = columns[term]
        mean = (value(last) - value(first)) / span
        powers = [(value(b) - value(a)) / (time_of(b) - time_of(a)) for a, b in whole]
        error = None
        if len(powers) >= 2:
            average = sum(powers) / len(powers)
            error = math.sqrt(sum((p - average) ** 2 for p in powers) / (len(powers) - 1)
                              / len(powers))
        out[term] = [mean, error]
    return out


def contact_report(contacts: dict[str, dict[str, Any]]) -> list[str]:
    """The hard-sphere run's collisions of each kind over its averaging
    window (the field file's '# contacts KIND:' lines): how far the
    restitution the grains met is from the scene's."""
    if not contacts:
        return []
    fmt = lambda x: "n/a" if not math.isfinite(x) else f"{x:.4g}"
    lines = ["", "hard-sphere collisions over the averaging window: restitution set, met "
             "(energy- and collision-weighted), TC-elastic share of the impacts",
             f"{'kind':<7} {'collisions':>11} {'e_set':>7} {'e_energy':>9} {'e_collision':>11} "
             f"{'TC share':>9}"]
    for kind, c in contacts.items():
        lines.append(f"{kind:<7} {c['collisions']:>11d} {fmt(c['e_set']):>7} "
                     f"{fmt(c['e_energy']):>9} {fmt(c['e_collision']):>11} "
                     f"{fmt(c['tc_elastic_share']):>9}")
    off = [kind for kind, c in contacts.items()
           if abs(c["e_energy"] - c["e_set"]) > 0.05 * max(c["e_set"], 0.05)]
    if off:
        lines.append("note: the restitution met differs from the one set by more than 5% at "
                     + ", ".join(off) + ": grains pinched against it meet it elastically (TC "
                     "model), and it dissipates as one of restitution e_energy "
                     "(docs/annulus_edmd.rst, 'Per-boundary diagnostics')")
    return lines


def engine_rows(log_path: str) -> list[Row]:
    rows = table_rows(log_path, "time[s]")
    if len(rows) < 2:
        raise CrossCheckError(f"{log_path}: fewer than two log rows")
    return rows


def engine_budget(rows: list[Row], boundaries: list[float], interval: float) -> Budget:
    key = lambda name: (lambda r: r[name])
    b = budget(rows, key("time[s]"),
               {"work": key("W_base[J]"), "base": key("D_base[J]"), "inner": key("D_inner[J]"),
                "outer": key("D_outer[J]"), "lid": key("D_lid[J]"), "grain": key("D_grain[J]")},
               boundaries, interval)
    b["tc_elastic"] = rows[-1].get("tc_elastic_fraction", math.nan)
    return b


def equilibration_end(hard_dir: str) -> float:
    """The end of the equilibration, from the engine log's header."""
    with open(os.path.join(hard_dir, "log.edmd")) as f:
        for line in f:
            if "equilibration until" in line:
                return float(line.split("equilibration until")[1].split()[0])
    raise CrossCheckError(f"{hard_dir}/log.edmd: no 'equilibration until' in its header")


def lammps_rows(log_path: str) -> list[Row]:
    rows = table_rows(log_path, "Step")
    if len(rows) < 2:
        raise CrossCheckError(f"{log_path}: fewer than two thermo rows")
    return rows


def lammps_budget(rows: list[Row], t_eq: float, boundaries: list[float],
                  interval: float) -> Budget:
    """The soft run starts at the end of the equilibration: its Time is
    counted from there."""
    key = lambda name: (lambda r: r[name])
    # pair_style granular does not tally the grain-grain dissipation: it
    # closes the balance (the elastic energy stored in contacts is neglected).
    # The rotational energy (c_rotational, in inputs since friction) is part
    # of the kinetic one.
    grain = lambda r: (r["f_base[3]"] - r["f_base[4]"] - r["f_walls[1]"] - r["f_walls[2]"]
                       - r["f_walls[3]"] - r["c_kinetic"] - r.get("c_rotational", 0.0)
                       - r["v_potential"])
    return budget(rows, lambda r: t_eq + r["Time"],
                  {"work": key("f_base[3]"), "base": key("f_base[4]"),
                   "inner": key("f_walls[1]"), "outer": key("f_walls[2]"),
                   "lid": key("f_walls[3]"), "grain": grain}, boundaries, interval)


def soft_input_times(path: str) -> tuple[float, float, float]:
    """From the generated soft-sphere input: the end of the equilibration
    (the drive's time_origin), the timestep and the thermo interval (s)."""
    t_eq = timestep = thermo = None
    with open(path) as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0] == "timestep" and len(words) > 1:
                timestep = float(words[1])
            elif words[0] == "thermo" and len(words) > 1:
                thermo = int(words[1])
            elif words[0] == "fix" and "annulus/base" in words and "time_origin" in words:
                t_eq = -float(words[words.index("time_origin") + 1])
    if t_eq is None or timestep is None or thermo is None:
        raise CrossCheckError(f"{path}: no timestep, thermo or base time_origin line")
    return t_eq, timestep, thermo * timestep


def hard_log_interval(t_eq: float, timestep: float, interval: float) -> float | None:
    """The log interval of the hard-sphere run that puts a log row at every
    row of the soft one (t_eq + k interval): the soft interval itself, or the
    largest whole fraction of it (up to 1/100) of which t_eq is a multiple
    (to two soft timesteps). None when there is none."""
    ratio = Fraction(t_eq / interval).limit_denominator(100)
    if abs(t_eq - float(ratio) * interval) > 2.0 * timestep + 1e-12 * interval:
        return None
    return interval / ratio.denominator


def finite_or_none(value: Any) -> Any:
    """JSON has no NaN or infinity: a missing value is null."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: finite_or_none(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite_or_none(v) for v in value]
    return value


# --------------------------------------------------------------------------

def parse_arguments(argv: Sequence[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        prog="annulus-crosscheck",
        description="Run a scene with soft spheres (LAMMPS) and hard spheres (annulus-edmd) "
                    "from the same state and compare them (docs/annulus_crosscheck.rst).")
    parser.add_argument("scene", help="scene file of annulus-edmd (docs/annulus_edmd.rst)")
    parser.add_argument("--out", default="crosscheck", help="output directory (default: "
                        "./crosscheck)")
    parser.add_argument("--law", choices=("hooke", "hertz"), default="hooke")
    parser.add_argument("--contact-time", type=float, default=1.0e-4,
                        help="grain-grain contact time of the soft spheres, s (default 1e-4)")
    parser.add_argument("--steps-per-contact", type=float, default=50.0,
                        help="timesteps per contact (default 50)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="scene override, as annulus-edmd --set (both runs)")
    parser.add_argument("--reference-averaging", metavar="T",
                        help="averaging time of the hard-sphere run only, as a scene value "
                             "(e.g. 30 or '{periods: 1500}'): a longer, cheap reference")
    return parser.parse_args(argv)


class Outcome:
    """The two runs and their comparison: what the report is made of."""

    def __init__(self) -> None:
        self.soft: DataSet
        self.hard: DataSet
        self.comparisons: list[dict[str, Any]] = []
        self.correlation = math.nan
        self.nbins = 0
        self.soft_budget: Budget = {}
        self.hard_budget: Budget = {}
        self.soft_time = 0.0
        self.hard_time = 0.0


def run_and_compare(args: argparse.Namespace, edmd: str, lmp: str, out: str,
                    np: ModuleType) -> Outcome:
    """Steps 1 to 3 of the module's doc, then the comparison of the fields and
    of the energy budgets."""
    hard_dir, soft_dir = os.path.join(out, "hard"), os.path.join(out, "soft")
    os.makedirs(hard_dir, exist_ok=True)
    os.makedirs(soft_dir, exist_ok=True)
    scene = os.path.abspath(args.scene)
    common = [scene, "-o", hard_dir, "--set", "output.equilibrated_data_file=equilibrated.data",
              "--set", "output.fields=fields.txt", "--set", "output.log=log.edmd"]
    for s in args.set:
        common += ["--set", s]
    outcome = Outcome()
    soft_input = os.path.join(soft_dir, "in.soft")
    run([edmd] + common + ["--lammps-input", soft_input, "--law", args.law,
                           "--contact-time", repr(args.contact_time),
                           "--steps-per-contact", repr(args.steps_per_contact)],
        out, os.path.join(out, "generate.log"))
    # The hard run logs at every log time of the soft run, which starts
    # at the end of the equilibration: both energy budgets then cover
    # the same window with the same blocks.
    t_eq, timestep, log_interval = soft_input_times(soft_input)
    hard_interval = hard_log_interval(t_eq, timestep, log_interval)
    aligned = ([] if hard_interval is None
               else ["--set", f"output.log_interval={hard_interval!r}"])
    print(f"annulus-crosscheck: hard spheres (annulus-edmd) in {hard_dir}", flush=True)
    longer = ([] if args.reference_averaging is None
              else ["--set", f"run.averaging={args.reference_averaging}"])
    outcome.hard_time = run([edmd] + common + longer + aligned + ["-q"], out,
                            os.path.join(hard_dir, "run.out"))
    print(f"annulus-crosscheck: soft spheres (LAMMPS, {soft_input}) in {soft_dir}",
          flush=True)
    outcome.soft_time = run([lmp, "-in", soft_input, "-log", "log.lammps", "-screen", "none"],
                            soft_dir, os.path.join(soft_dir, "run.out"))
    outcome.soft = DataSet(os.path.join(soft_dir, "fields.txt"))
    outcome.hard = DataSet(os.path.join(hard_dir, "fields.txt"))
    outcome.comparisons, outcome.correlation, outcome.nbins = field_comparisons(
        outcome.soft, outcome.hard, np)
    t_eq = equilibration_end(hard_dir)
    soft_rows = lammps_rows(os.path.join(soft_dir, "log.lammps"))
    hard_rows = engine_rows(os.path.join(hard_dir, "log.edmd"))
    soft_end = t_eq + soft_rows[-1]["Time"]
    hard_end = hard_rows[-1]["time[s]"]
    outcome.soft_budget = lammps_budget(
        soft_rows, t_eq, window_boundaries(t_eq, soft_end, log_interval), log_interval)
    outcome.hard_budget = engine_budget(
        hard_rows, window_boundaries(t_eq, hard_end, log_interval), log_interval)
    return outcome


def write_reports(args: argparse.Namespace, outcome: Outcome, out: str) -> None:
    """DIR/report.txt and DIR/report.json (strict JSON: null for a missing
    value), and the report on the standard output."""
    soft, hard, sb, hb = outcome.soft, outcome.hard, outcome.soft_budget, outcome.hard_budget
    lines = report(args, soft, hard, outcome.comparisons, outcome.correlation, outcome.nbins,
                   hb, sb, outcome.hard_time, outcome.soft_time)
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "report.txt"), "w") as f:
        f.write(text)
    summary = {
        "fields": outcome.comparisons, "velocity_correlation": outcome.correlation,
        "bins_compared": outcome.nbins,
        "rolls": {label: dict(ds.bins.meta["rolls"], inner_wall=ds.bins.meta["inner_wall"],
                              outer_wall=ds.bins.meta["outer_wall"], cells=ds.bins.meta["cells"])
                  for label, ds in (("soft", soft), ("hard", hard))},
        "power": {"soft": sb, "hard": hb},
        "run_time_per_simulated_second": {
            "soft": outcome.soft_time / sb["span"],
            "hard": outcome.hard_time / float(hard.bins.meta["time"])},
    }
    with open(os.path.join(out, "report.json"), "w") as f:
        json.dump(finite_or_none(json.loads(json.dumps(summary, default=float))), f, indent=1,
                  allow_nan=False)
    sys.stdout.write(text)


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_arguments(argv)
    try:
        import numpy as np
    except ImportError:
        print("annulus-crosscheck: error: needs python3-numpy", file=sys.stderr)
        return 1
    build = os.environ.get("ANNULUS_BUILD_DIR", os.path.join(REPO, "build"))
    edmd, lmp = os.path.join(build, "annulus-edmd"), os.path.join(build, "lmp-annulus")
    for exe in (edmd, lmp):
        if not os.access(exe, os.X_OK):
            print(f"annulus-crosscheck: error: no {exe} (build the project: tools/setup.sh)",
                  file=sys.stderr)
            return 1
    if not os.path.isfile(args.scene):
        print(f"annulus-crosscheck: error: no scene file {args.scene}", file=sys.stderr)
        return 1
    out = os.path.abspath(args.out)
    try:
        outcome = run_and_compare(args, edmd, lmp, out, np)
    except (CrossCheckError, InputError, OSError, ValueError) as e:
        print(f"annulus-crosscheck: error: {e}", file=sys.stderr)
        return 1
    write_reports(args, outcome, out)
    return 0


def report(args: argparse.Namespace, soft: DataSet, hard: DataSet,
           comparisons: list[dict[str, Any]], correlation: float, nbins: int, hb: Budget,
           sb: Budget, hard_time: float, soft_time: float) -> list[str]:
    fmt = lambda x: "n/a" if x is None or not math.isfinite(x) else f"{x:.3g}"
    fmt4 = lambda x: "n/a" if x is None or not math.isfinite(x) else f"{x:.4g}"
    lines = [f"# annulus-crosscheck of {args.scene}",
             f"# soft spheres: {args.law}, grain-grain contact time {args.contact_time:g} s, "
             f"{args.steps_per_contact:g} steps per contact; hard spheres: annulus-edmd",
             f"# fields over {sb['span']:.6g} s (soft) and {hb['span']:.6g} s (hard) of "
             "averaging; differences soft - hard relative to the rms of the hard values;",
             "# within 2 sigma: differences within twice the combined standard error; "
             "chi2 = mean of (difference / combined error)^2 (1 when they agree)",
             "",
             f"{'field':<12} {'values':>6} {'L2 diff':>9} {'L2 error':>9} {'max diff':>9} "
             f"{'within 2 sigma':>15} {'chi2':>7}"]
    for c in comparisons:
        if c["n"] == 0:
            lines.append(f"{c['name']:<12} {0:>6}  (no value reliable in both)")
            continue
        lines.append(f"{c['name']:<12} {c['n']:>6} {fmt(c['l2']):>9} {fmt(c['l2_error']):>9} "
                     f"{fmt(c['max']):>9} {c['within']:>7} of {c['n']:<5} {fmt(c['chi2']):>7}")
    lines += ["", f"velocity field (v_r, v_z) correlation over {nbins} bins reliable in both: "
              f"{fmt(correlation)}", ""]
    for label, ds in (("soft", soft), ("hard", hard)):
        meta = ds.bins.meta
        r = meta["rolls"]
        lines.append(f"rolls ({label}): {r['name']}, order {fmt(r['order'])} +- "
                     f"{fmt(r['order_error'])}, strength {fmt(r['strength'])} +- "
                     f"{fmt(r['strength_error'])}, up-flow at r = {fmt(r['upflow_r'])}; "
                     f"inner wall {meta['inner_wall']['verdict']}, outer wall "
                     f"{meta['outer_wall']['verdict']}, {len(meta['cells'])} "
                     f"{'cell' if len(meta['cells']) == 1 else 'cells'} listed")
    lines.append("(order: the inner wall's share of the walls' down-flux, 0 clockwise, "
                 "1 counterclockwise)")
    window = lambda b: (f"t = {b['window'][0]:.6g} to {b['window'][1]:.6g} s, "
                        f"{b['intervals']} log intervals ({b['whole_intervals']} whole)"
                        + (f"; {b['missing']}: no budget" if b["missing"] else ""))
    lines += ["", "energy budget over the averaging window: mean power (W) +- standard error "
              "(whole log intervals as blocks), and (soft - hard) / combined error",
              f"  soft: {window(sb)}", f"  hard: {window(hb)}",
              f"{'term':<8} {'soft':>22} {'hard':>22} {'z':>7}"]
    for term, label in zip(BUDGET_TERMS, ("base work", "base", "inner", "outer", "lid",
                                          "grains")):
        (a, ea), (b, eb) = sb[term], hb[term]
        z = None
        if None not in (a, ea, b, eb) and math.hypot(ea, eb) > 0:
            z = (a - b) / math.hypot(ea, eb)
        lines.append(f"{label:<8} {fmt4(a):>11} +- {fmt(ea):<7} {fmt4(b):>11} +- {fmt(eb):<7} "
                     f"{fmt(z):>7}")
    lines.append("(soft grain-grain dissipation closes the balance; hard-sphere TC-elastic "
                 f"fraction of collisions {fmt(hb.get('tc_elastic', math.nan))})")
    lines += contact_report(hard.bins.meta.get("contacts", {}))
    hard_total = float(hard.bins.meta.get("time", 0.0))    # the engine starts at t = 0
    lines += ["", "CPU time (user + sys) per simulated second (whole runs):",
              f"  soft (LAMMPS, {sb['span']:.4g} s simulated): {soft_time / sb['span']:.4g} s",
              f"  hard (annulus-edmd, {hard_total:.4g} s simulated incl. equilibration): "
              f"{hard_time / hard_total:.4g} s"]
    return lines
