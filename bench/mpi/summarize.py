#!/usr/bin/env python3
"""Summary of bench/mpi/run.sh: loop times, speedups paired within each
round, and per variant the mean kinetic energy and base power over the timed
run with standard errors from 10 blocks (the first round; the runs of one
variant are identical trajectories on the same number of ranks)."""
from __future__ import annotations

import glob
import math
import os
import re
import statistics
import sys


def read_log(path: str) -> tuple[float | None, list[list[float]]]:
    loop, rows, in_thermo = None, [], False
    with open(path) as f:
        for line in f:
            if line.startswith("Loop time"):
                loop = float(line.split()[3])
                in_thermo = False
            elif line.split()[:2] == ["Step", "Time"]:
                in_thermo = True
            elif in_thermo:
                parts = line.split()
                try:
                    rows.append([float(p) for p in parts])
                except ValueError:
                    in_thermo = False
    return loop, rows


def blocks(rows: list[list[float]], nblocks: int = 10) -> tuple[list[float], list[float]]:
    """Mean KE and base power per block of the thermo rows."""
    n = (len(rows) - 1) // nblocks
    ke, power = [], []
    for b in range(nblocks):
        seg = rows[b * n: b * n + n + 1]
        ke.append(statistics.fmean(r[2] for r in seg[1:]))
        power.append((seg[-1][3] - seg[0][3]) / (seg[-1][1] - seg[0][1]))
    return ke, power


def mean_err(values: list[float]) -> tuple[float, float]:
    return statistics.fmean(values), statistics.stdev(values) / math.sqrt(len(values))


def main() -> None:
    out = sys.argv[1]
    runs = {}
    for path in sorted(glob.glob(os.path.join(out, "timed-np*-*-*.log"))):
        m = re.match(r"timed-np(\d+)-(\w+)-(\d+)\.log", os.path.basename(path))
        np_, balance, rnd = int(m.group(1)), m.group(2), int(m.group(3))
        runs[(np_, balance, rnd)] = read_log(path)
    rounds = sorted({k[2] for k in runs})
    variants = sorted({(k[0], k[1]) for k in runs})
    print("loop time (s) per round:")
    for v in variants:
        times = [runs[(v[0], v[1], r)][0] for r in rounds if (v[0], v[1], r) in runs]
        print(f"  np {v[0]} {v[1]:<5}: " + " ".join(f"{t:.2f}" for t in times))
    base = (1, "none")
    for v in variants:
        if v == base:
            continue
        ratios = [runs[(1, "none", r)][0] / runs[(v[0], v[1], r)][0] for r in rounds
                  if (1, "none", r) in runs and (v[0], v[1], r) in runs]
        print(f"speedup np {v[0]} {v[1]} over np 1: median {statistics.median(ratios):.2f} "
              f"[{min(ratios):.2f} - {max(ratios):.2f}] over {len(ratios)} rounds")
    print("mean kinetic energy and base power over the timed run (10 blocks):")
    for v in variants:
        ke, power = blocks(runs[(v[0], v[1], rounds[0])][1])
        k, ek = mean_err(ke)
        p, ep = mean_err(power)
        print(f"  np {v[0]} {v[1]:<5}: KE {k:.5g} +- {ek:.2g} J, base power {p:.5g} +- {ep:.2g} W")


if __name__ == "__main__":
    main()
