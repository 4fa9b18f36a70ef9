#!/usr/bin/python3
"""Prints a Markdown table of the roll classifications of field files
(fix annulus/ave or annulus-edmd), read with the parser of tools/annulus-plot.

    rolls_table.py NAME=FILE [NAME=FILE ...]

One row per file: class, strength +- error (for a double roll the weaker
cell), both cells with their errors and |psi|/error, and the numbers of
blocks and samples.
"""
import math
import os
import sys
from importlib.machinery import SourceFileLoader
from importlib.util import module_from_spec, spec_from_loader

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "tools", "annulus-plot")


def load_plot_module():
    loader = SourceFileLoader("annulus_plot", TOOL)
    module = module_from_spec(spec_from_loader("annulus_plot", loader))
    loader.exec_module(module)
    return module


def cell_text(cell):
    if not cell or not math.isfinite(cell["error"]) or cell["error"] <= 0:
        return "-"
    return f"{cell['psi']:+.3f} ± {cell['error']:.3f} ({abs(cell['psi']) / cell['error']:.1f})"


def main(argv):
    if not argv or any("=" not in a for a in argv):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    plot = load_plot_module()
    print("| run | class | strength | positive cell (psi/err) | negative cell (psi/err) "
          "| blocks | samples |")
    print("|---|---|---|---|---|---|---|")
    for item in argv:
        name, path = item.split("=", 1)
        try:
            f = plot.FieldFile(path, [])
        except plot.InputError as error:
            print(f"rolls_table.py: error: {error}", file=sys.stderr)
            return 1
        rolls, samples = f.need("rolls"), f.need("samples")
        strength = ("-" if rolls["code"] == 0 else
                    f"{rolls['strength']:+.3f} ± {rolls['strength_error']:.3f}")
        print(f"| {name} | {rolls['name']} | {strength} | {cell_text(f.meta.get('positive_cell'))} "
              f"| {cell_text(f.meta.get('negative_cell'))} | {samples['blocks']} "
              f"| {samples['samples']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
