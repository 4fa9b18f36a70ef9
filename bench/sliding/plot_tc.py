#!/usr/bin/python3
"""The figure of docs/benchmarks.rst, "The engine at dissipative walls": the
reduced chi^2 of eta(z), T_z(z) and T_x(z) against the soft spheres, and the
CPU time per simulated second, against the TC time, for each scene's table
written by tc_table.py (bench/sliding/data/*.txt).

    plot_tc.py OUT.png TABLE...
"""
from __future__ import annotations

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_table(path: str) -> dict[str, list[float]]:
    """The rows of the engine being measured (the first block of the table,
    before any '# the engine before' line)."""
    rows: dict[str, list[float]] = {"tc": [], "cpu": [], "eta": [], "T_z": [], "T_x": []}
    with open(path) as f:
        for line in f:
            if line.startswith("# the engine before"):
                break
            words = line.split()
            if not words or line.startswith("#") or words[0] == "tc":
                continue
            for key, column in (("tc", 0), ("cpu", 1), ("eta", 4), ("T_z", 6), ("T_x", 8)):
                rows[key].append(float(words[column]))
    return rows


def main() -> int:
    if len(sys.argv) < 3:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 2
    out, tables = sys.argv[1], sys.argv[2:]
    fig, (chi, cost) = plt.subplots(1, 2, figsize=(11, 4.2))
    markers = {"eta": "o", "T_z": "s", "T_x": "^"}
    for index, path in enumerate(tables):
        rows = read_table(path)
        name = os.path.splitext(os.path.basename(path))[0]
        colour = f"C{index}"
        for key, marker in markers.items():
            chi.loglog(rows["tc"], rows[key], marker=marker, color=colour,
                       label=f"{name}: {key}", linestyle="-" if key == "eta" else ":")
        cost.semilogx(rows["tc"], rows["cpu"], marker="o", color=colour, label=name)
    chi.axhline(1.0, color="grey", linewidth=0.8)
    chi.set_xlabel("TC time t_c [s]")
    chi.set_ylabel("reduced chi^2 against soft spheres")
    chi.legend(fontsize=7, ncol=2)
    cost.set_xlabel("TC time t_c [s]")
    cost.set_ylabel("CPU s per simulated s")
    cost.set_ylim(bottom=0.0)
    cost.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
