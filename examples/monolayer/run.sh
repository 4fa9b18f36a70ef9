#!/usr/bin/env bash
# Runs the monolayer example with both models: soft spheres (the project's
# LAMMPS and plugin, in.monolayer) and hard spheres (the reference engine
# annulus-edmd, scene examples/scenes/monolayer.yaml), each with its
# figures and the side-by-side figures of the two (run/figures/compare-*.png);
# the outputs go to run/ beside this script. Used by tools/run-example (which
# builds first).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=${ANNULUS_BUILD_DIR:-$repo/build}
mkdir -p "$here/run"
cd "$here/run"
"$build/lmp-annulus" -in "$here/in.monolayer" -var potentials "$repo/potentials" -log log.lammps
"$repo/tools/annulus-plot" fields.txt --out figures
# The same beads, walls and drive with hard spheres: 2 s to settle, 30 s of
# averaging (about 2 s of run time).
"$build/annulus-edmd" "$repo/examples/scenes/monolayer.yaml" -o "$here/run/edmd" -q \
  --set binning.dr=1 --set binning.dz=1 --set binning.sectors=16 --set 'binning.z_hi={sigma: 10}'
"$repo/tools/annulus-plot" edmd/fields.txt --out edmd/figures
# Soft against hard spheres on one set of axes and colour scales.
"$repo/tools/annulus-plot" fields.txt --compare edmd/fields.txt --out figures \
  --labels "soft spheres (LAMMPS),hard spheres (annulus-edmd)"
echo "monolayer, soft spheres: log in $here/run/log.lammps, fields in $here/run/fields.txt*," \
  "figures in $here/run/figures/"
echo "monolayer, hard spheres: log in $here/run/edmd/log.edmd, fields in $here/run/edmd/fields.txt*," \
  "figures in $here/run/edmd/figures/"
echo "monolayer, side by side: $here/run/figures/compare-*.png"
