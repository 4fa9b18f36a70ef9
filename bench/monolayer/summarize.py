#!/usr/bin/env python3
"""Summary of a bench/monolayer/run.sh scratch directory (standard library only).

    summarize.py OUTDIR

Reads OUTDIR/log.<variant>.<round> (LAMMPS logs of the timed runs),
OUTDIR/perf.<variant>.txt (perf report --children) and OUTDIR/cg.<variant>.txt
(callgrind_annotate --inclusive=yes), and prints:
  1. per variant: loop time, atom-steps/s, CPU use, section shares (median and
     range over the rounds);
  2. throughput ratio package/stock, paired within each round;
  3. the share of the loop taken by the boundary fixes alone (three methods).
"""

from __future__ import annotations

import glob
import os
import re
import statistics
import sys
from typing import Any

SECTIONS = ["Pair", "Neigh", "Comm", "Output", "Modify", "Other"]
STOCK = ["stock_region", "stock_zcyl", "stock_wiggle"]
LABELS = {
    "package": "package: fix annulus/base + annulus/wall",
    "stock_region": "stock, identical scene: 3 x wall/gran/region (moving plane, 2 cylinders)",
    "stock_zcyl": "stock, identical scene: wall/gran zcylinder outer + 2 x wall/gran/region",
    "stock_wiggle": "stock, SINUSOID PEER: wall/gran zplane wiggle + zcylinder + region inner",
    "null": "baseline: nve/sphere + gravity only, frozen grains (Modify reference)",
}
# boundary-fix entry points, mangled (perf) and demangled (callgrind)
FIXES = {
    "package": ["LAMMPS_NS::FixAnnulusBase::post_force(int)",
                "LAMMPS_NS::FixAnnulusWall::post_force(int)"],
    "stock": ["LAMMPS_NS::FixWallGranRegion::post_force(int)",
              "LAMMPS_NS::FixWallGran::post_force(int)"],
}
OTHER_FIXES = ["LAMMPS_NS::FixNVESphere::initial_integrate(int)",
               "LAMMPS_NS::FixNVESphere::final_integrate()",
               "LAMMPS_NS::FixGravity::post_force(int)"]
LOOP = "LAMMPS_NS::Verlet::run(int)"


def mangle(name: str) -> str:
    """Itanium mangling of the few LAMMPS_NS::Class::method(args) names used here."""
    m = re.fullmatch(r"LAMMPS_NS::(\w+)::(\w+)\((int)?\)", name)
    cls, meth, arg = m.group(1), m.group(2), m.group(3)
    return "_ZN9LAMMPS_NS%d%s%d%sE%s" % (len(cls), cls, len(meth), meth, "i" if arg else "v")


def parse_log(path: str) -> dict[str, Any] | None:
    text = open(path).read()
    m = re.search(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text, re.M)
    if not m:
        return None
    run = {"loop": float(m.group(1)), "procs": int(m.group(2)), "steps": int(m.group(3)),
           "atoms": int(m.group(4))}
    m = re.search(r"^(\S+)% CPU use", text, re.M)
    run["cpu"] = float(m.group(1)) / 100.0 if m else 1.0
    for sec in SECTIONS:
        m = re.search(r"^%s\s*\|(.*)$" % sec, text, re.M)
        if m:
            cols = [c.strip() for c in m.group(1).split("|")]
            run[sec] = float(cols[1])            # avg time
            run[sec + "%"] = float(cols[-1])     # %total
    # thermo: last line of the run (step time ke ztop)
    rows = re.findall(r"^\s+(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$", text.split("Loop time")[0], re.M)
    if rows:
        run["ke_end"] = float(rows[-1][2])
        run["ztop_end"] = float(rows[-1][3])
    run["rate"] = run["atoms"] * run["steps"] / run["loop"]
    # CPU-adjusted: the loop as CPU time of this process (LAMMPS's "CPU use"
    # is CPU time / wall time of the loop); removes time-slicing by other jobs
    run["rate_cpu"] = run["rate"] / run["cpu"]
    return run


def med_range(values: list[float], fmt: str = "{:.3g}") -> str:
    if not values:
        return "n/a"
    return (fmt + " [" + fmt + " - " + fmt + "]").format(
        statistics.median(values), min(values), max(values))


def spread(values: list[float]) -> str:
    if len(values) < 2:
        return ""
    med = statistics.median(values)
    return "  (range -%.0f%% / +%.0f%% of median)" % (100 * (med - min(values)) / med,
                                                      100 * (max(values) - med) / med)


def read_perf(path: str) -> dict[str, float]:
    """inclusive ('children') sample shares per mangled symbol; '#samples' the
    number of samples (event count of cpu-clock in ns / sampling period)"""
    shares = {}
    if not os.path.exists(path):
        return shares
    freq_file = os.path.join(os.path.dirname(path), "perf.freq")
    freq = float(open(freq_file).read()) if os.path.exists(freq_file) else 0.0
    for line in open(path, errors="replace"):
        m = re.match(r"# Event count \(approx.\): (\d+)", line)
        if m and freq > 0:
            shares["#samples"] = int(m.group(1)) * freq / 1e9
        m = re.match(r"\s*([\d.]+)%\s+([\d.]+)%\s+\[[.k]\]\s+(\S+)", line)
        if m:
            shares[m.group(3)] = shares.get(m.group(3), 0.0) + float(m.group(1))
    return shares


def read_callgrind(path: str) -> dict[str, float]:
    """inclusive instruction counts per demangled function"""
    counts = {}
    if not os.path.exists(path):
        return counts
    for line in open(path, errors="replace"):
        m = re.match(r"\s*([\d,]+)\s+\(\s*[\d.]+%\)\s+(.*)$", line)
        if not m or ":" not in m.group(2):
            continue
        name = m.group(2).split(":", 1)[1]
        name = re.sub(r" \[[^\]]*\]$", "", name).strip()
        name = re.sub(r"'\d+$", "", name)    # callgrind's recursion suffix
        counts[name] = max(counts.get(name, 0), int(m.group(1).replace(",", "")))
    return counts


# The runs by variant and round (parse_log's dictionaries), and the paired
# throughput ratios (wall, cpu-adj.) of the package to each stock variant.
Runs = dict[str, dict[int, dict[str, Any]]]
Ratios = dict[str, tuple[list[float], list[float]]]


def read_runs(outdir: str) -> tuple[Runs, list[str]]:
    """The timed runs of outdir's log.VARIANT.ROUND files, and the files without a loop time."""
    runs: Runs = {}
    failed = []
    for path in glob.glob(os.path.join(outdir, "log.*.*")):
        m = re.fullmatch(r"log\.(\w+)\.(\d+)", os.path.basename(path))
        if not m:
            continue
        run = parse_log(path)
        if run:
            runs.setdefault(m.group(1), {})[int(m.group(2))] = run
        else:
            failed.append(os.path.basename(path))
    return runs, failed


def print_header(outdir: str, runs: Runs, order: list[str], failed: list[str]) -> None:
    machine = os.path.join(outdir, "machine.txt")
    if os.path.exists(machine):
        print(open(machine).read().rstrip())
    print()
    if failed:
        print("FAILED runs (no loop time, left out): " + ", ".join(sorted(failed)))
        print()
    any_run = next(iter(runs[order[0]].values()))
    print("Monolayer scene: %d atoms, %d steps per timing, 1 MPI rank; median [min - max] over "
          "%d interleaved rounds" % (any_run["atoms"], any_run["steps"],
                                     max(len(r) for r in runs.values())))
    print()


def print_timings(runs: Runs, order: list[str]) -> None:
    print("1. Timings per variant (wall-clock loop time as LAMMPS reports it; 'cpu-adj.' divides")
    print("   by LAMMPS's 'CPU use' = CPU time/wall time of the loop, i.e. removes time-slicing)")
    for v in order:
        rs = list(runs[v].values())
        print()
        print("  %s  (%s)" % (v, LABELS.get(v, "")))
        print("    loop time (s)            %s" % med_range([r["loop"] for r in rs], "{:.3f}"))
        rates = [r["rate"] for r in rs]
        print("    atom-steps/s, wall       %s%s" % (med_range(rates), spread(rates)))
        rates = [r["rate_cpu"] for r in rs]
        print("    atom-steps/s, cpu-adj.   %s%s" % (med_range(rates), spread(rates)))
        print("    best round (max rate)    wall %.3g, cpu-adj. %.3g" % (
            max(r["rate"] for r in rs), max(r["rate_cpu"] for r in rs)))
        print("    CPU use (%%)              %s" % med_range([100 * r["cpu"] for r in rs], "{:.0f}"))
        for sec in SECTIONS:
            vals = [r[sec + "%"] for r in rs if sec + "%" in r]
            print("    %-7s share (%%)        %s" % (sec, med_range(vals, "{:.1f}")))
        vals = [r["ke_end"] for r in rs if "ke_end" in r]
        if v != "null":
            print("    kinetic energy at end (J) %s" % med_range(vals, "{:.4f}"))
        # same binary + same start state = same trajectory: differing end
        # states mean that the rounds did not all run the same build
        if len(set(vals)) > 1:
            print("    WARNING: the end state differs between rounds (%s): not all rounds ran "
                  "the same code" % ", ".join("%.9g" % x for x in vals))


def print_ratios(runs: Runs) -> Ratios:
    print()
    print("2. Throughput ratio package / stock, paired by round (same start state, run back to")
    print("   back); median [min - max] over the rounds")
    ratios = {}
    for s in STOCK:
        if s not in runs or "package" not in runs:
            continue
        rounds = sorted(set(runs[s]) & set(runs["package"]))
        wall = [runs["package"][k]["rate"] / runs[s][k]["rate"] for k in rounds]
        cpu = [runs["package"][k]["rate_cpu"] / runs[s][k]["rate_cpu"] for k in rounds]
        ratios[s] = (wall, cpu)
        tag = " (sinusoid peer, not the same scene)" if s == "stock_wiggle" else ""
        best = lambda v, key: max(r[key] for r in runs[v].values())
        print("  package / %-13s wall %s   cpu-adj. %s   best/best: wall %.2f, cpu-adj. %.2f%s" % (
            s, med_range(wall, "{:.2f}"), med_range(cpu, "{:.2f}"),
            best("package", "rate") / best(s, "rate"),
            best("package", "rate_cpu") / best(s, "rate_cpu"), tag))
    for s in ["stock_region", "stock_zcyl"]:
        if s not in ratios:
            continue
        vals = ratios[s][0] + ratios[s][1]
        if min(vals) >= 3.0:
            verdict = "met in every round (wall and cpu-adj.)"
        elif max(vals) < 3.0:
            verdict = "NOT met in any round"
        else:
            verdict = "undecided at this noise (rounds range %.2f - %.2f)" % (min(vals), max(vals))
        print("  target >= 3x vs %s (identical scene): %s" % (s, verdict))
    return ratios


def print_fix_shares(outdir: str, runs: Runs, ratios: Ratios) -> None:
    print()
    print("3. Share of the loop time taken by the boundary fixes alone (base + walls),")
    print("   the package's two fixes vs the stock wall/gran fixes")
    prof_variants = sorted({os.path.basename(p).split(".")[1]
                            for p in glob.glob(os.path.join(outdir, "perf.*.txt"))
                            + glob.glob(os.path.join(outdir, "cg.*.txt"))})
    ir_per_step, estimates = {}, {}
    for v in prof_variants:
        fixes = FIXES["package"] if v == "package" else FIXES["stock"]
        perf = read_perf(os.path.join(outdir, "perf.%s.txt" % v))
        loop = perf.get(mangle(LOOP), 0.0)
        if loop > 0:
            parts = ", ".join("%s %.1f%%" % (f.split("::")[1], 100 * perf.get(mangle(f), 0) / loop)
                              for f in fixes if perf.get(mangle(f), 0) > 0)
            others = sum(perf.get(mangle(f), 0) for f in OTHER_FIXES)
            share = sum(perf.get(mangle(f), 0) for f in fixes) / loop
            if v == "package":
                estimates["perf"] = 100 * share
            err = ""
            if perf.get("#samples"):
                n = perf["#samples"] * loop / 100.0
                err = " +- %.1f%% (%d samples in the loop)" % (
                    100 * (share * (1 - share) / n) ** 0.5, n)
            print("  %-13s perf cpu-clock samples, inclusive:  %.1f%%%s of Verlet::run" % (
                v, 100 * share, err))
            print("  %-13s   (%s; nve/sphere + gravity %.1f%%)" % ("", parts, 100 * others / loop))
            if v == "package" and "stock_region" in ratios:
                r = statistics.median(ratios["stock_region"][1])
                print("  %-13s -> even at zero cost of the fixes the ratio to stock_region could "
                      "only reach %.2f / (1 - %.3f) = %.2fx" % ("", r, share, r / (1 - share)))
        cg = read_callgrind(os.path.join(outdir, "cg.%s.txt" % v))
        total = cg.get(LOOP, 0)
        if total > 0:
            fix_ir = sum(cg.get(f, 0) for f in fixes)
            memset = sum(n for name, n in cg.items() if name.startswith("__memset"))
            log = os.path.join(outdir, "log.callgrind.%s" % v)
            run = parse_log(log) if os.path.exists(log) else None
            per = ""
            if run:
                atom_steps = run["atoms"] * run["steps"]
                per = "; per atom-step: fixes %.1f Ir, whole loop %.1f Ir" % (
                    fix_ir / atom_steps, total / atom_steps)
            print("  %-13s callgrind Ir, inclusive:            %.1f%% of Verlet::run" % (
                v, 100 * fix_ir / total))
            print("  %-13s   (%.1f%% without force_clear's memset, which valgrind counts per "
                  "byte%s)" % ("", 100 * fix_ir / (total - memset), per))
            if run:
                ir_per_step[v] = (total / atom_steps, (total - memset) / atom_steps)
            if v == "package":
                estimates["callgrind"] = 100 * fix_ir / total
    for v in sorted(ir_per_step):
        if v != "package" and "package" in ir_per_step:
            a, b = ir_per_step[v], ir_per_step["package"]
            print("  noise-free proxy of the throughput ratio: Ir per atom-step %s / package = "
                  "%.2f (%.2f without the memset)" % (v, a[0] / b[0], a[1] / b[1]))
    if "null" in runs:
        for v in ["package"] + STOCK:
            if v not in runs:
                continue
            rounds = sorted(set(runs[v]) & set(runs["null"]))
            wall, cpu = [], []
            for k in rounds:
                a, b = runs[v][k], runs["null"][k]
                wall.append(100 * (a["Modify"] - b["Modify"] * a["steps"] / b["steps"]) / a["loop"])
                cpu.append(100 * (a["Modify"] * a["cpu"] - b["Modify"] * b["cpu"] * a["steps"]
                                  / b["steps"]) / (a["loop"] * a["cpu"]))
            print("  %-13s timing difference (Modify - Modify of null) / loop, per round: wall %s, "
                  "cpu-adj. %s" % (v, med_range(wall, "{:.1f}%"), med_range(cpu, "{:.1f}%")))
            if v == "package" and cpu:
                estimates["timing difference"] = statistics.median(cpu)
    if estimates:
        below = [k for k, x in estimates.items() if x < 10.0]
        verdict = ("met by every method" if len(below) == len(estimates) else
                   "NOT met by any method" if not below else "met only by " + ", ".join(below))
        print("  target: package fixes < 10%% of the loop time: %s (%s)" % (
            verdict, ", ".join("%s %.1f%%" % kv for kv in estimates.items())))


def main(outdir: str) -> int:
    runs, failed = read_runs(outdir)
    order = [v for v in ["package"] + STOCK + ["null"] if v in runs] + \
            sorted(v for v in runs if v not in LABELS)
    if not order:
        print("no timed runs in", outdir)
        return 1
    print_header(outdir, runs, order, failed)
    print_timings(runs, order)
    ratios = print_ratios(runs)
    print_fix_shares(outdir, runs, ratios)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
