#!/usr/bin/env bash
# Runs the monolayer example with the project's LAMMPS and plugin; the log goes
# to run/ beside this script. Used by tools/run-example (which builds first).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${ANNULUS_BUILD_DIR:-$here/../../build}
mkdir -p "$here/run"
cd "$here/run"
"$build/lmp-annulus" -in "$here/in.monolayer" -log log.lammps
"$here/../../tools/annulus-plot" fields.txt --out figures
echo "monolayer: log in $here/run/log.lammps, fields in $here/run/fields.txt*, figures in $here/run/figures/"
