#!/usr/bin/python3
"""Prints, as a Markdown table, the roll classification over the averaging
window of a LAMMPS log of in.showcase (or in.inner-wall-material): the thermo
rows of the averaging run carry f_fields[1] (class code), [2] and [3] (the
strength and its error), [7] and [8] (psi at the positive and the negative
extreme) and [6] (complete blocks); when the log has f_fields[9] (the order
parameter: the inner wall's share of the walls' down-flux, 0 clockwise, 1
counterclockwise) a column with it, and its error f_fields[10] when given.

    rolls_history.py LOG [EVERY]      (every EVERY-th row, default 1)
"""
import math
import sys

NAMES = {0: "unclear", 1: "clockwise", 2: "counterclockwise", 3: "double"}


def plus_minus(value: float | None, error: float | None, signed: bool = False) -> str:
    """'0.975 ± 0.015' (signed: '+0.975 ± 0.015'); '-' without a value (None
    in annulus-rolls --json, NaN in a header), the value alone without an
    error (also used by rolls_table.py)."""
    if value is None or not math.isfinite(value):
        return "-"
    text = f"{value:+.3f}" if signed else f"{value:.3f}"
    return text + (f" ± {error:.3f}" if error is not None and math.isfinite(error) else "")


def main(argv: list[str]) -> int:
    if len(argv) not in (1, 2):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    every = int(argv[1]) if len(argv) == 2 else 1
    header, rows = None, []
    with open(argv[0]) as f:
        for line in f:
            parts = line.split()
            if parts and parts[0] == "Step":
                header = parts if "f_fields[1]" in parts else None
                continue
            if header is None or len(parts) != len(header):
                continue
            try:
                rows.append(dict(zip(header, map(float, parts))))
            except ValueError:
                continue
    if not rows:
        print(f"rolls_history.py: no thermo rows with f_fields[1] in {argv[0]}", file=sys.stderr)
        return 1
    order = "f_fields[9]" in rows[-1]
    start = rows[0]["Time"]
    columns = ["averaged (s)", "blocks", "class", "strength ± error"] \
        + (["order ± error"] if order else []) + ["psi max", "psi min"]
    print("| " + " | ".join(columns) + " |")
    print("|" + "---|" * len(columns))
    for k, r in enumerate(rows[1:], start=1):
        if k % every and k != len(rows) - 1:
            continue
        code = int(r["f_fields[1]"])
        cells = [f"{r['Time'] - start:.1f}", f"{r['f_fields[6]']:.0f}", NAMES.get(code, str(code)),
                 "-" if code == 0 else f"{r['f_fields[2]']:+.3f} ± {r['f_fields[3]']:.3f}"]
        if order:
            cells.append(plus_minus(r["f_fields[9]"], r.get("f_fields[10]", math.nan)))
        cells += [f"{r['f_fields[7]']:+.3f}", f"{r['f_fields[8]']:+.3f}"]
        print("| " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
