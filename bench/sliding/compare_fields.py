#!/usr/bin/python3
"""Two field-file sets of the same scene compared as annulus-crosscheck
compares soft with hard spheres: relative L2 differences of eta(z), the
temperature profiles and every field over the bins reliable in both, how
many differences lie within 2 combined standard errors, the reduced chi^2
(about 1 when the two agree within their errors), the roll class, strength
and order parameter with their errors, and the '# contacts' lines.

    compare_fields.py FIELDS_A FIELDS_B     (B the reference)
"""
from __future__ import annotations

import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import annulus  # noqa: E402
from annulus import crosscheck  # noqa: E402
import numpy as np  # noqa: E402


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 2
    a, b = (annulus.read_fields(p) for p in sys.argv[1:])
    rows, correlation, bins = crosscheck.field_comparisons(a, b, np)
    print(f"A = {sys.argv[1]}\nB = {sys.argv[2]} (reference); {bins} bins reliable in both")
    print(f"{'field':<12} {'n':>4} {'L2':>8} {'noise':>8} {'within 2 se':>12} {'chi2/n':>8}")
    for r in rows:
        if r["n"] == 0:
            continue
        print(f"{r['name']:<12} {r['n']:>4} {r['l2']:>8.4f} {r['l2_error']:>8.4f} "
              f"{r['within']:>6}/{r['n']:<5} {r['chi2']:>8.2f}")
    print(f"velocity-field correlation {correlation:.4f}")
    for label, ds in (("A", a), ("B", b)):
        r = ds.bins.meta["rolls"]
        print(f"{label}: rolls {r['name']} strength {r['strength']:.4g} +- "
              f"{r['strength_error']:.2g} order {r['order']:.4g} +- {r['order_error']:.2g}")
    ra, rb = a.bins.meta["rolls"], b.bins.meta["rolls"]
    for key in ("strength", "order"):
        error = math.hypot(ra[f"{key}_error"], rb[f"{key}_error"])
        diff = ra[key] - rb[key]
        print(f"{key}: A - B = {diff:.4g} ({diff / error:.2f} combined errors)" if error > 0
              else f"{key}: A - B = {diff:.4g}")
    for label, ds in (("A", a), ("B", b)):
        for kind, c in ds.bins.meta.get("contacts", {}).items():
            print(f"{label} contacts {kind}: collisions {c['collisions']} e_set {c['e_set']:.4g} "
                  f"e_energy {c['e_energy']:.4g} tc_share {c['tc_elastic_share']:.3g} "
                  f"graze_share {c['graze_share']:.3g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
