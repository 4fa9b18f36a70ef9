#!/usr/bin/python3
"""How much the roll criterion's free parameters matter: the class of every
field file under PATHS (files, or directories searched for fields.txt) with
the package's default criterion, and with each parameter moved in turn; a
Markdown table of the files whose class changes and why (the walls'
verdicts), written to stdout. Runs build/annulus-rolls (ANNULUS_BUILD_DIR),
no simulation.

    bench/rolls/sensitivity.py PATH... > table.md
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from typing import Any

# Each parameter with the values tried (the default first).
VARIATIONS = (
    ("wall-band", ("2", "1", "1.5", "2.5", "3")),
    ("bulk-fraction", ("0.9", "0.8", "0.95")),
    ("height-fraction", ("0.5", "0.4", "0.6")),
    ("flux-fraction", ("0.2", "0.1", "0.3")),
    ("significance", ("3", "2", "4")),
)
SHORT = {"clockwise": "cw", "counterclockwise": "ccw", "double": "double", "unclear": "unclear"}


def rolls(binary: str, paths: list[str], options: list[str]) -> dict[str, dict[str, Any]]:
    out = subprocess.run([binary, "--json", "--defaults", *options, *paths], check=True,
                         capture_output=True, text=True).stdout
    return {r["path"]: r for r in json.loads(out)}


def label(path: str) -> str:
    """A short name: the example and its case, or the sweep and its point
    (the path without examples/, results/, points/, run/, soft/ and the
    file name)."""
    parts = [p for p in os.path.normpath(os.path.relpath(path)).split(os.sep)[:-1]
             if p not in ("examples", "results", "points", "run", "soft", "..")]
    return "/".join(parts)


def walls(result: dict[str, Any]) -> str:
    return ", ".join(f"{w} {result[w]['verdict']} {result[w]['down']}/{result[w]['rows']}"
                     for w in ("inner", "outer"))


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    binary = os.path.join(os.environ.get("ANNULUS_BUILD_DIR", os.path.join(repo, "build")),
                          "annulus-rolls")
    base = rolls(binary, argv, [])
    counts = {}
    for r in base.values():
        counts[r["class"]] = counts.get(r["class"], 0) + 1
    print(f"{len(base)} field files; with the defaults: "
          + ", ".join(f"{n} {c}" for c, n in sorted(counts.items())) + "\n")
    print("| parameter | value | files changed | which (default class -> new; the walls' "
          "verdicts and rows down at the new value) |")
    print("|---|---|---|---|")
    for key, values in VARIATIONS:
        for value in values[1:]:
            other = rolls(binary, argv, [f"--{key}", value])
            changed = [(p, base[p], other[p]) for p in base if other[p]["class"] != base[p]["class"]]
            which = "; ".join(f"{label(p)}: {SHORT[a['class']]} -> {SHORT[b['class']]} "
                              f"({walls(b)})" for p, a, b in changed) or "none"
            print(f"| {key.replace('-', '_')} | {value} (default {values[0]}) | "
                  f"{len(changed)} of {len(base)} | {which} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
