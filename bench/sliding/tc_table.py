#!/usr/bin/python3
"""The table of a TC sweep (tc_sweep.sh): for each TC time, the CPU time
(user + sys) per simulated second, the events, the fields against the soft
reference (relative L2 of eta(z), T_z(z), T_x(z) and the reduced chi^2
over the rows), the roll strength against the soft one (in combined
errors), and the restitution the grains met at the outer wall and between
grains, with the TC-elastic shares.

    tc_table.py OUT_DIR TC...
"""
from __future__ import annotations

import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import annulus  # noqa: E402


def compared(path: str) -> dict[str, tuple[float, float]]:
    """(L2, chi2/n) of each field, and 'strength' (A - B in errors)."""
    out: dict[str, tuple[float, float]] = {}
    with open(path) as f:
        for line in f:
            words = line.split()
            if len(words) == 6 and words[0] in ("eta(z)", "T_z(z)", "T_x(z)"):
                out[words[0]] = (float(words[2]), float(words[5]))
            found = re.match(r"strength: A - B = (\S+) \((\S+) combined errors\)", line)
            if found:
                out["strength"] = (float(found.group(1)), float(found.group(2)))
    return out


def main() -> int:
    out_dir, tcs = sys.argv[1], sys.argv[2:]
    print(f"{'tc [s]':>8} {'CPU/sim s':>9} {'events':>10} {'eta L2':>7} {'chi2':>5} "
          f"{'T_z L2':>7} {'chi2':>5} {'T_x L2':>7} {'chi2':>5} {'strength z':>10} "
          f"{'e_ow met':>8} {'ow TC':>6} {'e_g met':>7} {'g TC':>6}")
    for tc in tcs:
        user, system, _ = (float(x) for x in open(f"{out_dir}/tc{tc}.time").read().split())
        ds = annulus.read_fields(f"{out_dir}/tc{tc}/fields.txt")
        simulated = float(ds.bins.meta["time"])
        events = 0
        with open(f"{out_dir}/tc{tc}/log.edmd") as f:
            for line in f:
                if line.startswith("# end:"):
                    events = int(line.split()[2])
        c = compared(f"{out_dir}/tc{tc}.compare")
        # Field files of engines before the per-kind tallies have no
        # contacts lines: n/a.
        contacts = ds.bins.meta.get("contacts", {})
        met = []
        for kind in ("outer", "grains"):
            k = contacts.get(kind)
            met += [f"{k['e_energy']:.4f}", f"{k['tc_elastic_share']:.3f}"] if k else ["n/a"] * 2
        print(f"{tc:>8} {(user + system) / simulated:>9.4f} {events:>10d} "
              f"{c['eta(z)'][0]:>7.4f} {c['eta(z)'][1]:>5.2f} {c['T_z(z)'][0]:>7.4f} "
              f"{c['T_z(z)'][1]:>5.2f} {c['T_x(z)'][0]:>7.4f} {c['T_x(z)'][1]:>5.2f} "
              f"{c['strength'][1]:>10.2f} {met[0]:>8} {met[1]:>6} {met[2]:>7} {met[3]:>6}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
