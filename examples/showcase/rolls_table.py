#!/usr/bin/python3
"""Prints a Markdown table of the roll classifications of field files
(fix annulus/ave or annulus-edmd, format 2), read with the parser of
tools/annulus-plot.

    rolls_table.py NAME=FILE [NAME=FILE ...]

One row per file: class, strength +- error (for a double roll the weaker
roll), the order parameter +- error (the inner wall's share of the walls'
down-flux: 0 clockwise, 1 counterclockwise), each wall's verdict with its
bulk rows down out of all, every listed cell (sense, kind, psi +- error at
its extreme, the extreme's position, its height share), and the numbers of
blocks and samples.
"""
import os
import sys
from importlib.machinery import SourceFileLoader
from importlib.util import module_from_spec, spec_from_loader

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from rolls_history import plus_minus  # noqa: E402  (the same numbers in both tables)
TOOL = os.path.join(HERE, "..", "..", "tools", "annulus-plot")


def load_plot_module():
    loader = SourceFileLoader("annulus_plot", TOOL)
    module = module_from_spec(spec_from_loader("annulus_plot", loader))
    loader.exec_module(module)
    return module


def wall_text(wall):
    return f"{wall['verdict']} ({wall['down']}/{wall['rows']} down)"


def cell_text(cell):
    return (f"{cell['number']}. {cell['sense']} {cell['kind']}: ψ "
            f"{plus_minus(cell['psi'], cell['error'], signed=True)} at r {cell['r']:g}, "
            f"z {cell['z']:g}, height share {cell['height_share']:.2f}")


def main(argv):
    if not argv or any("=" not in a for a in argv):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    plot = load_plot_module()
    runs = []
    for item in argv:
        name, path = item.split("=", 1)
        try:
            runs.append((name, plot.FieldFile(path, []).meta))
        except plot.InputError as error:
            print(f"rolls_table.py: error: {error}", file=sys.stderr)
            return 1
    print("| run | class | strength | order | inner wall | outer wall | cells "
          "| blocks | samples |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, meta in runs:
        rolls, samples = meta["rolls"], meta["samples"]
        strength = ("-" if rolls["code"] == 0 else
                    plus_minus(rolls["strength"], rolls["strength_error"], signed=True))
        cells = "<br>".join(cell_text(c) for c in meta["cells"]) or "none"
        print(f"| {name} | {rolls['name']} | {strength} "
              f"| {plus_minus(rolls['order'], rolls['order_error'])} "
              f"| {wall_text(meta['inner_wall'])} | {wall_text(meta['outer_wall'])} | {cells} "
              f"| {samples['blocks']} | {samples['samples']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
