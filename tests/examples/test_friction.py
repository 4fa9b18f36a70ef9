#!/usr/bin/python3
"""Smoke test of examples/friction: its run.sh --quick (the monolayer for
20 s in five versions, the showcases for 5 s in four), and what a short run
can assert:

* every case writes its field file, and its log ends with an energy
  balance residual below the engine's tolerance (1e-9);
* a rough case's log names the friction it read from potentials/ (the
  '# friction (mu, beta0)' line) and ends with a '# friction KIND:' line per
  rough kind, with a sliding share in [0, 1] and a positive tangential
  dissipation; a smooth case has neither;
* the features and roll tables have one row per case;
* physics: the walls' friction deepens the drop of T_x next to the outer
  wall. Over 600 s (examples/friction/README.md) it goes from 8.3 +- 0.3% to
  19.1 +- 0.2%; over 20 s the errors are about 1%, so the rough-boundaries
  drop must exceed the smooth one by more than 2 combined errors (the
  expected 10 points are 7 of them; measured 6.6 points, 4.7 errors).

    test_friction.py BUILD_DIR OUT_DIR
"""
from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "examples", "virtual-pept"))
import features  # noqa: E402  (the example's own feature table)

MONOLAYER = ("smooth", "rough-boundaries", "rough-grains", "rough", "rough-walls-beta-e")
SHOWCASE = ("smooth", "rough-grains", "rough-boundaries", "rough")


def check_log(path: str, rough: bool) -> list[str]:
    with open(path) as f:
        text = f.read()
    failures = []
    residual = re.search(r"energy balance residual (\S+)", text)
    if residual is None or not abs(float(residual.group(1))) < 1e-9:
        failures.append(f"{path}: energy balance residual {residual and residual.group(1)}")
    header = "# friction (mu, beta0)" in text
    lines = re.findall(r"# friction (\w+): rough (\d+) sliding (\S+) tangential_dissipated (\S+) J",
                       text)
    if header != rough or bool(lines) != rough:
        failures.append(f"{path}: friction lines {'missing' if rough else 'in a smooth run'}")
    for kind, count, sliding, dissipated in lines:
        if not (int(count) > 0 and 0.0 <= float(sliding) <= 1.0 and float(dissipated) > 0.0):
            failures.append(f"{path}: friction {kind}: rough {count} sliding {sliding} "
                            f"dissipated {dissipated}")
    return failures


def main() -> int:
    build, out = sys.argv[1:3]
    shutil.rmtree(out, ignore_errors=True)    # run.sh keeps the cases it finds done
    env = dict(os.environ, ANNULUS_BUILD_DIR=build)
    done = subprocess.run([os.path.join(REPO, "examples", "friction", "run.sh"), "--quick",
                           "-j", "2", "--out", out], env=env, capture_output=True, text=True)
    if done.returncode != 0:
        print(done.stdout, done.stderr)
        print("FAILED: run.sh --quick exited with", done.returncode)
        return 1
    failures = []
    cases = [f"monolayer/{c}" for c in MONOLAYER] + \
        [f"showcase_{s}/{c}" for s in "ABC" for c in SHOWCASE]
    for case in cases:
        directory = os.path.join(out, case)
        if not os.path.isfile(os.path.join(directory, "fields.txt")):
            failures.append(f"{case}: no field file")
            continue
        failures += check_log(os.path.join(directory, "log.edmd"), rough="rough" in case)
    for table, rows in (("features.md", len(MONOLAYER)), ("rolls.md", 3 * len(SHOWCASE))):
        with open(os.path.join(out, table)) as f:
            lines = [line for line in f if line.startswith("| ") and not line.startswith("| run")]
        if len(lines) != rows:
            failures.append(f"{table}: {len(lines)} rows, expected {rows}")
    smooth = features.features(os.path.join(out, "monolayer", "smooth", "fields.txt"))
    rough = features.features(os.path.join(out, "monolayer", "rough-boundaries", "fields.txt"))
    gain = rough["drop_outer"] - smooth["drop_outer"]
    error = math.hypot(rough["drop_outer_err"], smooth["drop_outer_err"])
    print(f"outer-wall T_x drop: smooth {smooth['drop_outer']:.4f} +- "
          f"{smooth['drop_outer_err']:.4f}, rough boundaries {rough['drop_outer']:.4f} +- "
          f"{rough['drop_outer_err']:.4f}")
    if not gain > 2.0 * error:
        failures.append(f"the walls' friction deepens the outer T_x drop by {gain:.4f} "
                        f"+- {error:.4f}, not more than 2 errors")
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
