#!/usr/bin/python3
"""How long must a block be? From roll series written with short blocks
(FILE.rolls of a run with blocks of one drive period), the error of the
window's mean of each series estimated with blocks of m periods (m = 1, 2,
5, ... by merging consecutive short blocks), against m: an error that
still grows with m means blocks of m periods are shorter than the flow's
memory. Also the autocorrelation at lags 1-5 and the integrated
autocorrelation time (self-consistent window of 5 tau). Prints a Markdown
table per file.

    bench/rolls/block_length.py FILE.rolls ...
"""
from __future__ import annotations

import math
import sys

SERIES = ("psi_positive", "psi_negative", "inner_flux", "outer_flux")
MERGES = (1, 2, 5, 10, 25, 50, 100)


def read_series(path: str) -> dict[str, list[float]]:
    columns, rows = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("# columns:"):
                columns = line.split()[2:]
            elif not line.startswith("#") and line.strip():
                rows.append([float(v) for v in line.split()])
    if columns is None or not rows:
        raise SystemExit(f"block_length.py: {path}: no '# columns:' line or no rows")
    return {name: [r[i] for r in rows] for i, name in enumerate(columns)}


def mean(x: list[float]) -> float:
    return sum(x) / len(x)


def error_of_mean(x: list[float], m: int) -> tuple[float, int]:
    """Standard error of the mean from blocks of m consecutive values."""
    n = len(x) // m
    blocks = [mean(x[k * m:(k + 1) * m]) for k in range(n)]
    mu = mean(blocks)
    return math.sqrt(sum((b - mu) ** 2 for b in blocks) / (n - 1) / n), n


def autocorrelation(x: list[float], lag: int) -> float:
    mu = mean(x)
    c0 = sum((v - mu) ** 2 for v in x)
    return sum((x[i] - mu) * (x[i + lag] - mu) for i in range(len(x) - lag)) / c0


def integrated_time(x: list[float]) -> float:
    tau, lag = 1.0, 1
    while lag < 5 * tau and lag < len(x) // 4:
        tau += 2.0 * autocorrelation(x, lag)
        lag += 1
    return tau


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    for path in argv:
        data = read_series(path)
        n = len(data["block"])
        print(f"\n{path}: {n} blocks\n")
        print("| series | acf lag 1-5 | tau_int (blocks) | error with blocks of m, "
              "relative to m = 50: " + ", ".join(f"m={m}" for m in MERGES) + " |")
        print("|---|---|---|---|")
        for name in SERIES:
            x = data[name]
            acf = " ".join(f"{autocorrelation(x, k):.2f}" for k in range(1, 6))
            errors = {m: error_of_mean(x, m) for m in MERGES if len(x) // m >= 10}
            ref = errors[50][0] if 50 in errors else max(e for e, _ in errors.values())
            curve = ", ".join(f"{errors[m][0] / ref:.2f}" if m in errors else "-"
                              for m in MERGES)
            print(f"| {name} | {acf} | {integrated_time(x):.1f} | {curve} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
