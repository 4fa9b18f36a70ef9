#!/usr/bin/python3
"""The experimental features that PEPT's resolution is blamed for, measured
on field-file sets (exact, and PEPT-derived at several resolutions) of the
same run, as a Markdown table:

* density at the walls: eta of the bin column next to each wall (the first
  that grain centres reach) over the next column, in the band of the
  radial profiles (< 1: a fall at the wall);
* T_x (and T_z) drop near each wall: 1 - T_x(bin next to the wall) / max
  over r of T_x, from FILE.r (the band's profile), +- its standard error
  from the two bins' block errors;
* T_x reversal next to a wall: T_x of the bin next to the wall above that
  of the second bin by more than their combined error (1 yes, 0 no);
* the temperature gradient near the base: (T_z(row 3) - T_z(row 0)) / dz
  of the height profile, in the field file's temperature unit per sigma.

    features.py LABEL=FIELDS ...
"""
from __future__ import annotations

import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import annulus  # noqa: E402
import numpy as np  # noqa: E402


def band_eta(ds: annulus.DataSet) -> np.ndarray:
    """Mean eta of each bin column over the band's rows."""
    lo, hi = ds.r_profile.meta["band"]
    rows = (ds.z_centres >= lo) & (ds.z_centres <= hi)
    return np.nanmean(ds.grid_of("eta")[rows, :], axis=0)


def wall_columns(ds: annulus.DataSet) -> tuple[int, int]:
    """The bin columns next to the walls that grain centres reach (the
    strip of half a diameter at each wall holds no centre; the grid spans
    the walls)."""
    half = 0.5 * ds.bins.meta["grains"]["diameter"]
    edges = np.asarray(ds.r_edges, float)
    inner = int(np.argmax(edges[:-1] >= edges[0] + half - 1e-9))
    outer = int(np.nonzero(edges[1:] <= edges[-1] - half + 1e-9)[0][-1])
    return inner, outer


def features(path: str) -> dict[str, float]:
    ds = annulus.read_fields(path)
    eta = band_eta(ds)
    r = ds.r_profile
    tx, tx_err = np.asarray(r.data["T2_x"], float), np.asarray(r.data["T2_x_err"], float)
    inner, outer = wall_columns(ds)
    tz, _ = ds.height_profile("T2_z")
    out = {"eta_inner": eta[inner] / eta[inner + 1], "eta_outer": eta[outer] / eta[outer - 1]}
    for name, column in (("drop", "T2_x"), ("drop_z", "T2_z")):
        t, t_err = np.asarray(r.data[column], float), np.asarray(r.data[column + "_err"], float)
        top = inner + int(np.nanargmax(t[inner:outer + 1]))
        for side, wall in (("inner", inner), ("outer", outer)):
            out[f"{name}_{side}"] = 1.0 - t[wall] / t[top]
            out[f"{name}_{side}_err"] = math.hypot(t_err[wall] / t[top],
                                                   t[wall] * t_err[top] / t[top] ** 2)
    for side, wall, second in (("inner", inner, inner + 1), ("outer", outer, outer - 1)):
        combined = math.hypot(tx_err[wall], tx_err[second])
        out[f"reversal_{side}"] = float(tx[wall] - tx[second] > combined)
    out["base_gradient"] = (tz[3] - tz[0]) / (ds.z_centres[3] - ds.z_centres[0])
    return out


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 2
    print("| run | eta wall/next inner | outer | T_x drop inner | outer | T_z drop inner | outer "
          "| T_x reversal inner | outer | dT_z/dz near the base |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for item in argv:
        label, path = item.split("=", 1)
        f = features(path)
        print(f"| {label} | {f['eta_inner']:.3f} | {f['eta_outer']:.3f} | "
              f"{100 * f['drop_inner']:.1f} ± {100 * f['drop_inner_err']:.1f}% | "
              f"{100 * f['drop_outer']:.1f} ± {100 * f['drop_outer_err']:.1f}% | "
              f"{100 * f['drop_z_inner']:.1f} ± {100 * f['drop_z_inner_err']:.1f}% | "
              f"{100 * f['drop_z_outer']:.1f} ± {100 * f['drop_z_outer_err']:.1f}% | "
              f"{'yes' if f['reversal_inner'] else 'no'} | "
              f"{'yes' if f['reversal_outer'] else 'no'} | {f['base_gradient']:+.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
