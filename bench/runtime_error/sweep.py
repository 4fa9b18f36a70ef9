#!/usr/bin/python3
"""Benchmark (not a test): error of the soft-sphere model against run time.

For one scene, runs one long hard-sphere reference with the reference engine
annulus-edmd, then sweeps the grain-grain contact time t_c of the soft
spheres (LAMMPS with the plugin, Hooke contacts) and the timestep (t_c / S),
each soft run starting from the reference's equilibrated state, and compares
each with the reference with the machinery of annulus-crosscheck (module
annulus.crosscheck of tools/annulus, docs/python.rst): the relative L2
differences of eta(z) and of T_z(z) (rows weighted by the
reference's eta(z); also unweighted), their noise level (combined standard
errors) and the reference's own, the z-score of the base work, and the CPU
time (user + sys of the process) per simulated second. With --stock, the
same points also run with the stock-LAMMPS emulation of the boundaries
(in.stock_boundaries: region and zcylinder walls, a plane region base moved
by a triangle-wave variable) in place of the package's fixes; with
--hard-floor N, N hard-sphere runs as long as the soft ones (other seeds)
give the error that the run length alone gives. Writes DIR/table.txt,
DIR/points.json and, with python3-matplotlib, DIR/error_vs_runtime.png
(log-log) with the reference engine's point. Later runs into the same DIR
reuse the reference (DIR/reference/reference.json) and merge their points.
docs/benchmarks.rst has the results and the commands.

    bench/runtime_error/sweep.py SCENE DIR [--contact-times 1e-3,3e-4,...]
        [--steps 10,20,50,100] [--min-timestep DT] [--stock 1e-4:10,3e-4:10]
        [--averaging '{periods: 50}'] [--reference '{periods: 1000}']
        [--equilibration '{periods: 100}'] [--block 50] [--jobs 1]
        [--hard-floor N] [--reference-set KEY=VALUE] [--collision-rate NU]
        [--rescore] [--replot]
"""
from __future__ import annotations

import argparse
import json
import math
import os
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from types import ModuleType
from typing import Any

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
STOCK_TEMPLATE = os.path.join(HERE, "in.stock_boundaries")
sys.path.insert(0, os.path.join(REPO, "tools"))
import annulus  # noqa: E402  (docs/python.rst)
from annulus import crosscheck as xc  # noqa: E402  (its comparisons and budgets)


class SweepError(Exception):
    pass


def timed_run(command: list[str], cwd: str, log_path: str) -> tuple[float, float]:
    """Runs a command with its output to log_path; returns (CPU s, wall s) of
    the process and its waited-for children."""
    start = time.perf_counter()
    with open(log_path, "w") as log:
        proc = subprocess.Popen(command, cwd=cwd, stdout=log, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        with open(log_path) as log:
            tail = "".join(log.readlines()[-8:])
        raise SweepError(f"{' '.join(command)} failed (exit {proc.returncode}); end of "
                         f"{log_path}:\n{tail}")
    return usage.ru_utime + usage.ru_stime, wall


# --------------------------------------------------------------------------
# The stock-LAMMPS emulation of the generated input
# --------------------------------------------------------------------------

def stock_input(text: str, template: str) -> str:
    """The generated soft-sphere input with fix annulus/base and fix
    annulus/wall replaced by the stock boundaries of the template (their
    numbers taken from the two fix lines, so the scene cannot drift)."""
    base = re.search(r"^fix\s+base\s+all\s+annulus/base\s+granular\s+(.+?)\s+drive\s+(\S+)\s+"
                     r"(\S+)\s+(\S+)\s+phase\s+(\S+)\s+zero\s+(\S+)\s+time_origin\s+(\S+)\s*$",
                     text, re.M)
    walls = re.search(r"^fix\s+walls\s+all\s+annulus/wall\s+granular\s+(.+?)\s+inner\s+(\S+)\s+"
                      r"outer\s+(\S+)(.*)$", text, re.M)
    if not base or not walls:
        raise SweepError("stock peer: no fix annulus/base or annulus/wall line in the generated "
                         "input")
    base_model, shape, amplitude, frequency, phase, z0, t0 = base.groups()
    if shape != "sawtooth":
        raise SweepError(f"stock peer: drive {shape}: only the sawtooth is emulated")
    outer_model, inner, outer, rest = walls.groups()
    if inner == "none" or " lid " in rest + " ":
        raise SweepError("stock peer: needs an inner wall and no lid")
    e_inner = re.search(r"restitution/inner\s+(\S+)", rest)
    words = outer_model.split()
    inner_words = list(words)
    if e_inner:
        inner_words[2] = e_inner.group(1)    # law, stiffness, restitution, ...
    definitions = "\n".join([
        "# stock-LAMMPS boundaries in place of fix annulus/base and fix annulus/wall",
        f'variable        base_model string "{base_model}"',
        f'variable        inner_model string "{" ".join(inner_words)}"',
        f'variable        outer_model string "{outer_model}"',
        f"variable        A equal {amplitude}",
        f"variable        freq equal {frequency}",
        f"variable        phase equal {phase}",
        f"variable        z0 equal {z0}",
        f"variable        t0 equal {t0}",
        f"variable        Ri equal {inner}",
        f"variable        Ro equal {outer}",
        f"include         {template}"])
    text = text[:base.start()] + definitions + text[base.end():]
    text = re.sub(r"^fix\s+walls\s+all\s+annulus/wall.*\n", "", text, flags=re.M)
    text, n = re.subn(r"annulus/bin\s+wall\s+walls\s+z\s+base\s",
                      f"annulus/bin radii {inner} {outer} z {z0} ", text)
    if n != 1:
        raise SweepError("stock peer: no 'compute ... annulus/bin wall walls z base' line")
    text = re.sub(r"^thermo_style.*$", "thermo_style    custom step time c_kinetic v_potential "
                  "v_base_z", text, flags=re.M)
    return text.replace("# Run with build/lmp-annulus",
                        "# Stock boundaries (bench/runtime_error/sweep.py --stock); run with "
                        "build/lmp-annulus", 1)


# --------------------------------------------------------------------------

def weighted_temperature(soft: annulus.DataSet, hard: annulus.DataSet,
                         np: ModuleType) -> tuple[float, float, float]:
    """T_z(z) of the two runs compared row by row with the rows weighted by
    the reference's packing fraction eta(z): the relative L2 difference, the
    same for the combined standard errors, and for the reference's alone.
    (Unweighted, the few grains at the top of the bed, with errors of tens of
    %, set the noise of T_z(z); weighted, the rows where the grains are.)"""
    a, ea = soft.height_profile("T2_z")
    b, eb = hard.height_profile("T2_z")
    w = np.asarray(hard.z_profile.data["eta"], float)
    if len(w) != len(b):
        raise SweepError("eta(z) and T_z(z) of the reference have different rows")
    ok = np.isfinite(a) & np.isfinite(ea) & np.isfinite(b) & np.isfinite(eb) & (w > 0)
    a, ea, b, eb, w = a[ok], ea[ok], b[ok], eb[ok], w[ok]
    scale = math.sqrt(np.sum(w * b ** 2))
    return (math.sqrt(np.sum(w * (a - b) ** 2)) / scale,
            math.sqrt(np.sum(w * (ea ** 2 + eb ** 2))) / scale,
            math.sqrt(np.sum(w * eb ** 2)) / scale)


def reference_noise(soft: annulus.DataSet, hard: annulus.DataSet, np: ModuleType) -> float:
    """Relative L2 standard error of the reference's eta(z) alone, over the
    rows compared."""
    a = np.asarray(soft.z_profile.data["eta"], float)
    b = np.asarray(hard.z_profile.data["eta"], float)
    eb = np.asarray(hard.z_profile.data["eta_err"], float)
    ok = np.isfinite(a) & np.isfinite(b) & np.isfinite(eb)
    return float(np.sqrt(np.mean(eb[ok] ** 2)) / np.sqrt(np.mean(b[ok] ** 2)))


def collision_rate(log_path: str, t_from: float) -> float:
    """Collisions per grain per second (grain, base and walls) over the
    averaging window of the engine's log."""
    rows = [r for r in xc.table_rows(log_path, "time[s]") if r["time[s]"] >= t_from - 1e-9]
    return ((rows[-1]["collisions_per_grain"] - rows[0]["collisions_per_grain"])
            / (rows[-1]["time[s]"] - rows[0]["time[s]"]))


def parse_arguments() -> argparse.Namespace:
    p = argparse.ArgumentParser()
    p.add_argument("scene")
    p.add_argument("out")
    p.add_argument("--contact-times", default="1e-3,3e-4,1e-4,3e-5,1e-5")
    p.add_argument("--steps", default="10,20,50,100")
    p.add_argument("--min-timestep", type=float, default=0.0,
                   help="skip the points whose timestep t_c/S is below this (s): the costly ones")
    p.add_argument("--stock", default="",
                   help="t_c:S,... points also run with the stock-LAMMPS boundaries")
    p.add_argument("--averaging", default="{periods: 50}")
    p.add_argument("--reference", default="{periods: 1000}")
    p.add_argument("--equilibration", default="{periods: 100}")
    p.add_argument("--block", default="50")
    p.add_argument("--jobs", type=int, default=1, help="soft runs at a time (default 1)")
    p.add_argument("--hard-floor", type=int, default=0, metavar="N",
                   help="also compare N hard-sphere runs of the soft runs' length (seeds 2 ... "
                        "N+1) with the reference: the error that the run length alone gives")
    p.add_argument("--reference-set", action="append", default=[], metavar="KEY=VALUE",
                   help="scene override for the hard-sphere runs only (e.g. tc=1e-6)")
    p.add_argument("--collision-rate", type=float, metavar="NU",
                   help="collisions per grain per s for the t_c nu column (default: the "
                        "reference's own, which a short TC time inflates with rattling)")
    p.add_argument("--rescore", action="store_true",
                   help="compare the soft runs of DIR/points.json again (with their CPU times) "
                        "against the reference, without running them")
    p.add_argument("--replot", action="store_true",
                   help="redraw the table and the plot from DIR/points.json without running")
    return p.parse_args()


# The log interval of every run, in drive periods (the same blocks for the
# energy budgets of both sides, as annulus-crosscheck).
LOG_PERIODS = 2.5


def drive_frequency(log_path: str) -> float:
    """The drive's frequency from the engine log's header ('# drive ... frequency F Hz')."""
    with open(log_path) as f:
        for line in f:
            words = line.split()
            if line.startswith("# drive ") and "frequency" in words:
                return float(words[words.index("frequency") + 1])
    raise SweepError(f"{log_path}: no '# drive ... frequency' line in its header")


def hard_budget(run_dir: str, t_eq: float) -> xc.Budget:
    """The engine's energy budget from the end of the equilibration to the end of its log."""
    log = os.path.join(run_dir, "log.edmd")
    rows = xc.engine_rows(log)
    interval = LOG_PERIODS / drive_frequency(log)
    return xc.engine_budget(rows, xc.window_boundaries(t_eq, rows[-1]["time[s]"], interval),
                            interval)


class Sweep:
    """The settings of a sweep and its reference, shared by its steps."""

    def __init__(self, args: argparse.Namespace, np: ModuleType) -> None:
        self.args, self.np = args, np
        self.out = os.path.abspath(args.out)
        self.points = os.path.join(self.out, "points.json")
        build = os.environ.get("ANNULUS_BUILD_DIR", os.path.join(REPO, "build"))
        self.edmd = os.path.join(build, "annulus-edmd")
        self.lmp = os.path.join(build, "lmp-annulus")
        self.ref_dir = os.path.join(self.out, "reference")
        self.common = [os.path.abspath(args.scene), "-o", self.ref_dir,
                       "--set", "output.equilibrated_data_file=equilibrated.data",
                       "--set", "output.fields=fields.txt", "--set", "output.log=log.edmd",
                       "--set", f"run.equilibration={args.equilibration}",
                       "--set", f"run.averaging={args.averaging}",
                       "--set", f"binning.block={args.block}",
                       "--set", "binning.dr=1", "--set", "binning.dz=1",
                       "--set", f"output.log_interval={{periods: {LOG_PERIODS}}}"]
        self.settings = {"scene": os.path.abspath(args.scene), "averaging": args.averaging,
                         "reference": args.reference, "equilibration": args.equilibration,
                         "block": args.block, "reference_set": args.reference_set}
        self.hard_only = [w for kv in args.reference_set for w in ("--set", kv)]
        self.hard: annulus.DataSet
        self.hb: xc.Budget = {}
        self.reference: dict[str, Any] = {}
        self.kept_rows: dict[tuple[float, float, str], dict[str, Any]] = {}

    def run_reference(self) -> None:
        """1. the reference: one long hard-sphere run, the start of every soft
        run; kept (DIR/reference/reference.json) and reused by later runs of
        the sweep with the same settings, whose points are merged into
        points.json."""
        os.makedirs(self.ref_dir, exist_ok=True)
        hard_fields = os.path.join(self.ref_dir, "fields.txt")
        ref_json = os.path.join(self.ref_dir, "reference.json")
        reference = None
        if os.path.isfile(ref_json) and os.path.isfile(hard_fields):
            with open(ref_json) as f:
                kept = json.load(f)
            if all(kept.get("settings", {}).get(k) == v for k, v in self.settings.items()
                   if k != "averaging"):    # the soft runs' length does not change it
                reference = kept["reference_engine"]
                print(f"reference: reusing {self.ref_dir}", flush=True)
        if reference is None:
            print(f"reference (annulus-edmd) in {self.ref_dir}", flush=True)
            ref_cpu, _ = timed_run([self.edmd] + self.common + self.hard_only +
                                   ["--set", f"run.averaging={self.args.reference}", "-q"],
                                   self.out, os.path.join(self.ref_dir, "run.out"))
        self.hard = annulus.read_fields(hard_fields)
        t_eq = xc.equilibration_end(self.ref_dir)
        self.hb = hard_budget(self.ref_dir, t_eq)
        if reference is None:
            nu = collision_rate(os.path.join(self.ref_dir, "log.edmd"), t_eq)
            reference = {"cpu_per_simulated_s": ref_cpu / float(self.hard.bins.meta["time"]),
                         "collisions_per_grain_per_s": nu, "averaging_s": self.hb["span"]}
            with open(ref_json, "w") as f:
                json.dump({"settings": self.settings, "reference_engine": reference}, f,
                          indent=1)
        self.reference = reference
        print(f"reference: {reference['cpu_per_simulated_s']:.3g} CPU s per simulated s, "
              f"{reference['collisions_per_grain_per_s']:.4g} collisions per grain per s",
              flush=True)

    def run_floor(self) -> list[dict[str, Any]]:
        """1b. the floor: hard-sphere runs as long as the soft ones, from other seeds."""
        floor = []
        for seed in range(2, 2 + self.args.hard_floor):
            seed_dir = os.path.join(self.out, f"hard-seed{seed}")
            os.makedirs(seed_dir, exist_ok=True)
            command = ([self.edmd] + self.common[:1] + self.common[3:] + self.hard_only +
                       ["-o", seed_dir, "--seed", str(seed), "-q"])
            timed_run(command, self.out, os.path.join(seed_dir, "run.out"))
            run = annulus.read_fields(os.path.join(seed_dir, "fields.txt"))
            fields = {c["name"]: c for c in xc.field_comparisons(run, self.hard, self.np)[0]}
            tw, tw_noise, _ = weighted_temperature(run, self.hard, self.np)
            floor.append({"seed": seed, "eta_z": fields["eta(z)"]["l2"],
                          "eta_z_noise": fields["eta(z)"]["l2_error"], "T_z": tw,
                          "T_z_noise": tw_noise})
            print(f"hard spheres, seed {seed}, against the reference: eta(z) "
                  f"{fields['eta(z)']['l2']:.3g} (noise {fields['eta(z)']['l2_error']:.2g}), "
                  f"T_z(z) {tw:.3g} (noise {tw_noise:.2g})", flush=True)
        return floor

    def soft_points(self) -> list[tuple[float, float, str]]:
        """2. the soft runs to do: (t_c, steps per contact, boundaries), the
        costliest first; with --rescore those of points.json."""
        args = self.args
        todo = []
        for t_c in [float(x) for x in args.contact_times.split(",")]:
            for steps in [float(x) for x in args.steps.split(",")]:
                if t_c / steps >= args.min_timestep * (1 - 1e-9):
                    todo.append((t_c, steps, "package"))
        for item in filter(None, args.stock.split(",")):
            t_c, steps = (float(x) for x in item.split(":"))
            todo.append((t_c, steps, "stock"))
        todo.sort(key=lambda x: x[0] / x[1])    # the costliest first
        if args.rescore:
            with open(self.points) as f:
                self.kept_rows = {(r["t_c"], r["steps"], r["boundaries"]): r
                                  for r in json.load(f)["points"] if "failed" not in r}
            todo = list(self.kept_rows)
        return todo

    def run_point(self, point: tuple[float, float, str]) -> dict[str, Any]:
        """One soft run (or, with --rescore, its comparison redone): its row."""
        t_c, steps, boundaries = point
        name = f"{'stock-' if boundaries == 'stock' else ''}tc{t_c:g}-s{steps:g}"
        point_dir = os.path.join(self.out, name)
        os.makedirs(point_dir, exist_ok=True)
        row: dict[str, Any] = {"t_c": t_c, "steps": steps, "boundaries": boundaries}
        try:
            if self.args.rescore:
                row = dict(self.kept_rows[point])
                row.update(self.measure(point_dir, boundaries))
                return row
            soft_input = os.path.join(point_dir, "in.soft")
            timed_run([self.edmd] + self.common + ["--lammps-input", soft_input, "--law",
                                                   "hooke", "--contact-time", repr(t_c),
                                                   "--steps-per-contact", repr(steps)],
                      point_dir, os.path.join(point_dir, "generate.log"))
            if boundaries == "stock":
                with open(soft_input) as f:
                    text = stock_input(f.read(), STOCK_TEMPLATE)
                soft_input = os.path.join(point_dir, "in.stock")
                with open(soft_input, "w") as f:
                    f.write(text)
            cpu, wall = timed_run([self.lmp, "-in", soft_input, "-log", "log.lammps", "-screen",
                                   "none"], point_dir, os.path.join(point_dir, "run.out"))
            row.update(self.measure(point_dir, boundaries))
            row.update({"cpu_per_simulated_s": cpu / row["span"],
                        "wall_per_simulated_s": wall / row["span"]})
            print(f"{name}: eta(z) {row['eta_z']:.3g} (noise {row['eta_z_noise']:.2g}), "
                  f"T_z(z) {row['T_z']:.3g} (noise {row['T_z_noise']:.2g}; unweighted "
                  f"{row['T_z_unweighted']:.3g}, noise {row['T_z_unweighted_noise']:.2g}), "
                  f"{row['cpu_per_simulated_s']:.3g} CPU s per simulated s", flush=True)
        except (SweepError, xc.CrossCheckError, annulus.InputError, OSError, KeyError) as e:
            row["failed"] = str(e).strip()[-300:]
            print(f"{name}: failed: {row['failed']}", flush=True)
        return row

    def measure(self, point_dir: str, boundaries: str) -> dict[str, Any]:
        """The comparison of one soft run (its files in point_dir) with the reference."""
        np, hard, hb = self.np, self.hard, self.hb
        row = {}
        soft = annulus.read_fields(os.path.join(point_dir, "fields.txt"))
        fields = {c["name"]: c for c in xc.field_comparisons(soft, hard, np)[0]}
        log = os.path.join(point_dir, "log.lammps")
        if boundaries == "package":
            t_eq, _, interval = xc.soft_input_times(os.path.join(point_dir, "in.soft"))
            rows = xc.lammps_rows(log)
            sb = xc.lammps_budget(rows, t_eq, xc.window_boundaries(
                t_eq, t_eq + rows[-1]["Time"], interval), interval)
            span = sb["span"]
            (a, ea), (b, eb) = sb["work"], hb["work"]
            row["work_z"] = (math.nan if None in (a, ea, b, eb) else
                             (a - b) / math.hypot(ea, eb))
        else:
            rows = xc.table_rows(log, "Step")
            span = rows[-1]["Time"] - rows[0]["Time"]
            row["work_z"] = math.nan    # stock walls tally no energy
        tw, tw_noise, tw_ref = weighted_temperature(soft, hard, np)
        row.update({"eta_z": fields["eta(z)"]["l2"],
                    "eta_z_noise": fields["eta(z)"]["l2_error"],
                    "eta_z_ref_noise": reference_noise(soft, hard, np),
                    "T_z_unweighted": fields["T_z(z)"]["l2"],
                    "T_z_unweighted_noise": fields["T_z(z)"]["l2_error"],
                    "T_z": tw, "T_z_noise": tw_noise, "T_z_ref_noise": tw_ref,
                    "span": span})
        return row

    def save(self, rows: list[dict[str, Any]], floor: list[dict[str, Any]]) -> dict[str, Any]:
        """points.json with the points of earlier runs of the same settings
        merged in; returns what it holds."""
        if os.path.isfile(self.points):    # merge with the points of earlier runs
            with open(self.points) as f:
                earlier = json.load(f)
            if isinstance(earlier, dict) and all(earlier.get(k) == v
                                                 for k, v in self.settings.items()):
                key = lambda r: (r["t_c"], r["steps"], r["boundaries"])
                new_keys = {key(r) for r in rows}
                rows += [r for r in earlier["points"] if key(r) not in new_keys]
        rows.sort(key=lambda r: (r["boundaries"] != "package", -r["t_c"], r["steps"]))
        if not floor and os.path.isfile(self.points):
            with open(self.points) as f:
                floor = json.load(f).get("hard_floor", [])
        reference = self.reference
        if self.args.collision_rate:
            reference = dict(reference, collision_rate_used=self.args.collision_rate)
        saved = dict(self.settings, reference_engine=reference, points=rows, hard_floor=floor,
                     date=time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()))
        with open(self.points, "w") as f:
            json.dump(saved, f, indent=1)
        return saved


def main() -> int:
    args = parse_arguments()
    os.makedirs(args.out, exist_ok=True)
    if args.replot:
        with open(os.path.join(os.path.abspath(args.out), "points.json")) as f:
            saved = json.load(f)
        write_table(args, saved)
        plot(args, saved)
        return 0
    try:
        import numpy as np
    except ImportError:
        print("sweep.py: error: needs python3-numpy", file=sys.stderr)
        return 1
    sweep = Sweep(args, np)
    for exe in (sweep.edmd, sweep.lmp):
        if not os.access(exe, os.X_OK):
            print(f"sweep.py: error: no {exe} (build the project: tools/setup.sh)",
                  file=sys.stderr)
            return 1
    sweep.run_reference()
    floor = sweep.run_floor()
    todo = sweep.soft_points()
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        rows = list(pool.map(sweep.run_point, todo))
    saved = sweep.save(rows, floor)
    write_table(args, saved)
    plot(args, saved)
    return 0


def error_of(r: dict[str, Any]) -> float:
    return max(r["eta_z"], r["T_z"])


def noise_of(r: dict[str, Any]) -> float:
    return max(r["eta_z_noise"], r["T_z_noise"])


def reference_noise_of(saved: dict[str, Any]) -> float:
    """The reference's own noise level (median over the points): where the
    engine's point sits on the plot."""
    good = [max(r["eta_z_ref_noise"], r["T_z_ref_noise"]) for r in saved["points"]
            if "failed" not in r]
    return sorted(good)[len(good) // 2] if good else math.nan


def floor_of(saved: dict[str, Any]) -> float | None:
    """The error of hard-sphere runs as long as the soft ones (the mean over
    the seeds of --hard-floor), or None."""
    runs = saved.get("hard_floor", [])
    return sum(error_of(r) for r in runs) / len(runs) if runs else None


def excess_of(r: dict[str, Any], floor: float | None = None) -> float:
    """The part of the error beyond what the run length alone gives:
    sqrt(error^2 - floor^2) with the hard-sphere floor when measured, else
    sqrt(L2^2 - noise^2) of the worse profile with the error bars' noise (0
    when the difference is at that level)."""
    if floor is not None:
        return math.sqrt(max(error_of(r) ** 2 - floor ** 2, 0.0))
    return max(math.sqrt(max(r[k] ** 2 - r[k + "_noise"] ** 2, 0.0)) for k in ("eta_z", "T_z"))


def write_table(args: argparse.Namespace, saved: dict[str, Any]) -> None:
    ref = saved["reference_engine"]
    floor = floor_of(saved)
    excess = lambda r: excess_of(r, floor)
    nu = ref.get("collision_rate_used", ref["collisions_per_grain_per_s"])
    lines = [f"# soft spheres (Hooke) against a hard-sphere reference: {saved['scene']}",
             f"# {saved['date']}; averaging {saved['averaging']} (soft), {saved['reference']} "
             f"(reference), after {saved['equilibration']}; errors are relative L2 "
             "differences of the profiles; noise = the same for the combined standard errors;",
             "# T_z(z): rows weighted by the reference's eta(z) (T_z unw.: unweighted, as "
             "annulus-crosscheck reports it); error = max(eta(z), T_z(z));",
             ("# excess = sqrt(error^2 - floor^2), floor = the mean error of hard-sphere runs as "
              f"long as the soft ones ({floor:.3g})" if floor is not None else
              "# excess = sqrt(L2^2 - noise^2) of the worse profile") +
             "; work z = (soft - hard) / combined error of the base work; CPU = user + sys of "
             "the LAMMPS process",
             f"# t_c nu: contact time times the collision rate nu = {nu:.4g} collisions per grain "
             "per s (grain, base and walls; the reference's own: "
             f"{ref['collisions_per_grain_per_s']:.4g})"
             + (f"; reference engine settings: {' '.join(saved['reference_set'])}"
                if saved.get("reference_set") else ""),
             f"{'bounds':>7} {'t_c [s]':>8} {'steps':>5} {'dt [s]':>8} {'t_c nu':>7} "
             f"{'eta(z)':>7} {'noise':>6} {'T_z(z)':>7} {'noise':>6} {'T_z unw.':>8} "
             f"{'noise':>6} {'excess':>7} {'work z':>6} {'CPU s/sim s':>11}"]
    for r in saved["points"]:
        head = f"{r['boundaries']:>7} {r['t_c']:>8.3g} {r['steps']:>5g}"
        if "failed" in r:
            lines.append(f"{head}  failed: {r['failed']}")
            continue
        lines.append(f"{head} {r['t_c'] / r['steps']:>8.3g} {r['t_c'] * nu:>7.3g} "
                     f"{r['eta_z']:>7.3g} {r['eta_z_noise']:>6.2g} {r['T_z']:>7.3g} "
                     f"{r['T_z_noise']:>6.2g} {r['T_z_unweighted']:>8.3g} "
                     f"{r['T_z_unweighted_noise']:>6.2g} {excess(r):>7.2g} {r['work_z']:>6.2g} "
                     f"{r['cpu_per_simulated_s']:>11.4g}" + (" *" if "timing" in r else ""))
    timings = sorted({r["timing"] for r in saved["points"] if "timing" in r})
    if timings:
        lines.append("* time of an earlier run: " + "; ".join(timings))
    lines.append(f"reference engine: {ref['cpu_per_simulated_s']:.4g} CPU s per simulated s; "
                 f"its own noise (max of eta(z), T_z(z); median over the points): "
                 f"{reference_noise_of(saved):.2g} ({ref['averaging_s']:.4g} s of averaging)")
    for r in saved.get("hard_floor", []):
        lines.append(f"hard spheres (seed {r['seed']}) as long as the soft runs, against the "
                     f"reference: eta(z) {r['eta_z']:.3g} (noise {r['eta_z_noise']:.2g}), T_z(z) "
                     f"{r['T_z']:.3g} (noise {r['T_z_noise']:.2g}), error {error_of(r):.3g}")
    good = [r for r in saved["points"] if "failed" not in r and r["boundaries"] == "package"]
    # Recommended: the model's error is the excess over the floor; a contact
    # time qualifies when the excess of every one of its points (all steps
    # per contact) is below the limit, so that one lucky point does not
    # decide, and the recommendation is its cheapest point.
    for limit in (0.02, 0.05):
        if floor is not None and floor >= limit:
            lines.append(f"model error < {limit:.0%}: not resolved, the runs' floor {floor:.3g} "
                         "is above it (longer soft runs)")
            continue
        groups = {}
        for r in good:
            groups.setdefault(r["t_c"], []).append(r)
        picks = []
        for t_c, pts in groups.items():
            if all(excess(r) < limit for r in pts):
                picks += pts
        if picks:
            best = min(picks, key=lambda r: r["cpu_per_simulated_s"])
            lines.append(f"recommended for a model error < {limit:.0%}: t_c {best['t_c']:g} s, "
                         f"{best['steps']:g} steps: error {error_of(best):.3g} (excess "
                         f"{excess(best):.2g}, noise {noise_of(best):.2g}), "
                         f"{best['cpu_per_simulated_s']:.3g} CPU s per simulated s")
        else:
            lines.append(f"no contact time with a model error < {limit:.0%}")
    # the error against t_c nu: per contact time, the mean over the steps per
    # contact (which hardly matter from 10 up) of the error and of its excess
    lines.append("per contact time (package, mean over the steps per contact): t_c nu, error, "
                 "excess, noise")
    for t_c in sorted({r["t_c"] for r in good}, reverse=True):
        pts = [r for r in good if r["t_c"] == t_c]
        mean = lambda f: sum(f(r) for r in pts) / len(pts)
        lines.append(f"  t_c {t_c:<7g} t_c nu {t_c * nu:<8.3g} error {mean(error_of):<7.3g} "
                     f"excess {mean(excess):<7.2g} noise {mean(noise_of):<7.2g} "
                     f"({len(pts)} points)")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "table.txt"), "w") as f:
        f.write(text)
    print(text)


def plot(args: argparse.Namespace, saved: dict[str, Any]) -> None:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    good = [r for r in saved["points"] if "failed" not in r]
    package = [r for r in good if r["boundaries"] == "package"]
    if not package:
        return
    ref = saved["reference_engine"]
    fig, ax = plt.subplots(figsize=(7.5, 6), layout="constrained")
    colours = {}
    for t_c in sorted({r["t_c"] for r in package}):
        pts = sorted((r for r in package if r["t_c"] == t_c),
                     key=lambda r: r["cpu_per_simulated_s"])
        line, = ax.plot([r["cpu_per_simulated_s"] for r in pts], [error_of(r) for r in pts],
                        "o-", label=f"package, $t_c$ = {t_c:g} s")
        colours[t_c] = line.get_color()
        for r in pts:
            ax.annotate(f"{r['steps']:g}", (r["cpu_per_simulated_s"], error_of(r)),
                        fontsize=7, xytext=(3, 3), textcoords="offset points")
    stock = [r for r in good if r["boundaries"] == "stock"]
    for k, r in enumerate(stock):
        ax.plot([r["cpu_per_simulated_s"]], [error_of(r)], "D", ms=8, mfc="none", mew=1.8,
                color=colours.get(r["t_c"], "k"),
                label="stock-LAMMPS walls and base" if k == 0 else None)
        ax.annotate(f"stock {r['t_c']:g}/{r['steps']:g}", (r["cpu_per_simulated_s"],
                    error_of(r)), fontsize=7, xytext=(5, -9), textcoords="offset points")
    noise = sorted(noise_of(r) for r in package)[len(package) // 2]
    ax.axhline(noise, color="grey", ls="--", lw=1,
               label=f"noise of the differences (median {noise:.2g})")
    hard_floor = saved.get("hard_floor", [])
    if hard_floor:
        level = sum(error_of(r) for r in hard_floor) / len(hard_floor)
        ax.axhline(level, color="k", ls=":", lw=1.2,
                   label=f"hard vs hard, as long, other seeds ({level:.2g})")
    ax.plot([ref["cpu_per_simulated_s"]], [reference_noise_of(saved)], "k*",
            ms=13, label="reference engine (at its own noise)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("CPU time per simulated second [s]")
    ax.set_ylabel(r"error: max of L2 differences of $\eta(z)$, $T_z(z)$ ($\eta$-weighted)")
    engine = " ".join(saved.get("reference_set", [])) or "default tc"
    ax.set_title(f"{os.path.basename(saved['scene'])}: soft spheres against hard spheres "
                 f"(annulus-edmd, {engine})\n(labels: steps per contact)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="lower left", bbox_to_anchor=(0.0, 1.1), ncol=3,
              frameon=False, columnspacing=1.0, handlelength=1.6)
    fig.savefig(os.path.join(args.out, "error_vs_runtime.png"), dpi=120)


if __name__ == "__main__":
    sys.exit(main())
