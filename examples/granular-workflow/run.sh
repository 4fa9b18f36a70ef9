#!/usr/bin/env bash
# Runs the granular-workflow example (in.granular-workflow: fix pour, a fix
# wall/gran lid, dump custom, fix ave/time on the package's outputs) into
# run/ beside this script, and draws its fields with tools/annulus-plot.
# About 8 s of CPU.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=${ANNULUS_BUILD_DIR:-$repo/build}
mkdir -p "$here/run"
cd "$here/run"
"$build/lmp-annulus" -in "$here/in.granular-workflow" -var potentials "$repo/potentials" \
  -log log.lammps -screen none "$@"
"$repo/tools/annulus-plot" fields.txt --out figures
grep -E '^(poured|lid|rolls):' log.lammps
echo "granular-workflow: log, fields, fix ave/time files (tallies.txt, contacts.txt, rolls.txt)" \
  "and snapshots (grains.dump) in $here/run/, figures in $here/run/figures/"
