#!/usr/bin/python3
"""Prints a Markdown table of the roll analysis of field files (fix
annulus/ave or annulus-edmd, format 2).

    rolls_table.py NAME=FILE [NAME=FILE ...]
    rolls_table.py --blocks N1,N2,... NAME=FILE [NAME=FILE ...]

Without --blocks, one row per file, from its header (read with the parser
of tools/annulus, docs/python.rst): class, strength +- error (for a double roll the
weaker roll), the order parameter +- error (the inner wall's share of the
walls' down-flux: 0 clockwise, 1 counterclockwise), each wall's verdict
with its bulk rows down out of all and its bootstrap confidence, every
listed cell (sense, kind, psi +- error at its extreme, the extreme's
position, its height share), and the numbers of blocks and samples.

With --blocks, one row per file and window: the analysis redone by
build/annulus-rolls (ANNULUS_BUILD_DIR) over the first N1, N2, ... complete
blocks of each file (the consistency of the class in the run length).
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from typing import Any

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.join(HERE, "..", "..")
sys.path[:0] = [HERE, os.path.join(REPO, "tools")]
import annulus  # noqa: E402  (the field-file reader)
from rolls_history import plus_minus  # noqa: E402  (the same numbers in both tables)


def wall_text(wall: dict[str, Any]) -> str:
    confidence = wall["confidence"]
    confidence = "?" if confidence is None or confidence != confidence else \
        f"{100.0 * confidence:.1f}%"
    return f"{wall['verdict']} ({wall['down']}/{wall['rows']} down, {confidence})"


def cell_text(number: int, cell: dict[str, Any]) -> str:
    return (f"{number}. {cell['sense']} {cell['kind']}: ψ "
            f"{plus_minus(cell['psi'], cell['error'], signed=True)} at r {cell['r']:g}, "
            f"z {cell['z']:g}, height share {cell['height_share']:.2f}")


def row(name: str, analysis: dict[str, Any], extra: str) -> str:
    """One table row from an analysis in annulus-rolls --json's layout."""
    a = analysis
    strength = ("-" if a["code"] == 0 else
                plus_minus(a["strength"], a["strength_error"], signed=True))
    cells = "<br>".join(cell_text(k, c) for k, c in enumerate(a["cells"], 1)) or "none"
    return (f"| {name} | {a['class']} | {strength} | {plus_minus(a['order'], a['order_error'])} "
            f"| {wall_text(a['inner'])} | {wall_text(a['outer'])} | {cells} | {extra} |")


def from_header(meta: dict[str, Any]) -> dict[str, Any]:
    """A header's analysis in annulus-rolls --json's layout."""
    rolls = meta["rolls"]
    return {"class": rolls["name"], "code": rolls["code"], "strength": rolls["strength"],
            "strength_error": rolls["strength_error"], "order": rolls["order"],
            "order_error": rolls["order_error"], "inner": meta["inner_wall"],
            "outer": meta["outer_wall"], "cells": meta["cells"]}


def main(argv: list[str]) -> int:
    windows = None
    if argv[:1] == ["--blocks"]:
        if len(argv) < 2:
            print(__doc__.strip(), file=sys.stderr)
            return 2
        windows = [int(n) for n in argv[1].split(",")]
        argv = argv[2:]
    if not argv or any("=" not in a for a in argv):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    runs = [item.split("=", 1) for item in argv]
    if windows is None:
        metas = []
        for name, path in runs:
            try:
                metas.append((name, annulus.FieldFile(path, []).meta))
            except annulus.InputError as error:
                print(f"rolls_table.py: error: {error}", file=sys.stderr)
                return 1
        print("| run | class | strength | order | inner wall | outer wall | cells "
              "| blocks, samples |")
        print("|---|---|---|---|---|---|---|---|")
        for name, meta in metas:
            samples = meta["samples"]
            print(row(name, from_header(meta), f"{samples['blocks']}, {samples['samples']}"))
        return 0
    build = os.environ.get("ANNULUS_BUILD_DIR", os.path.join(REPO, "build"))
    print("| run | class | strength | order | inner wall | outer wall | cells | blocks |")
    print("|---|---|---|---|---|---|---|---|")
    for name, path in runs:
        for n in windows:
            done = subprocess.run([os.path.join(build, "annulus-rolls"), "--json", "--blocks",
                                   f"1:{n}", path], capture_output=True, text=True)
            if done.returncode != 0:
                print(done.stderr.strip(), file=sys.stderr)
                return 1
            print(row(name, json.loads(done.stdout)[0], f"1-{n}"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
