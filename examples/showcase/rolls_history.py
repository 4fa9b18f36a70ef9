#!/usr/bin/python3
"""Prints, as a Markdown table, the roll classification over the averaging
window of a LAMMPS log of in.showcase (or in.inner-wall-material): the thermo
rows of the averaging run carry f_fields[1] (class code), [2] and [3] (the
strength and its error), [7] and [8] (the positive and the negative cell)
and [6] (complete blocks).

    rolls_history.py LOG [EVERY]      (every EVERY-th row, default 1)
"""
import sys

NAMES = {0: "unclear", 1: "clockwise", 2: "counterclockwise", 3: "double"}


def main(argv):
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
    start = rows[0]["Time"]
    print("| averaged (s) | blocks | class | strength ± error | positive cell | negative cell |")
    print("|---|---|---|---|---|---|")
    for k, r in enumerate(rows[1:], start=1):
        if k % every and k != len(rows) - 1:
            continue
        code = int(r["f_fields[1]"])
        strength = "-" if code == 0 else f"{r['f_fields[2]']:+.3f} ± {r['f_fields[3]']:.3f}"
        print(f"| {r['Time'] - start:.1f} | {r['f_fields[6]']:.0f} | {NAMES.get(code, code)} "
              f"| {strength} | {r['f_fields[7]']:+.3f} | {r['f_fields[8]']:+.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
