#!/usr/bin/env bash
# The phase-map example: the roll class of every point of a 5 x 5 grid of
# wall restitutions (e_iw, e_ow) = 0.2 ... 1.0 for one layer (N = 661) and
# four layers (N = 2644) of grains, with the reference engine annulus-edmd,
# at the scenes' run lengths (2 s of equilibration, 30 s of averaging); then
# the convergence checks and the soft-sphere points of README.md. Each sweep
# resumes where it stopped when this script is run again. Outputs beside this
# script: <sweep>/phase_map.txt, <sweep>/phase_map.png, <sweep>/log.txt (and
# <sweep>/points/, one run per point: field files and logs kept in the
# repository, states not; the repository's path is scrubbed from the logs).
#
#   examples/phase-map/run.sh            # everything (about 25 min of CPU)
#   examples/phase-map/run.sh maps       # only the two 5 x 5 maps (about 12 min)
#
# JOBS=N sets the points run at once (default: the number of cores).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
export ANNULUS_BUILD_DIR=${ANNULUS_BUILD_DIR:-$repo/build}
jobs=${JOBS:-$(nproc)}
map="$repo/tools/annulus-phase-map"
one=$repo/examples/scenes/phase_map_one_layer.yaml
four=$repo/examples/scenes/phase_map_four_layers.yaml
cd "$here"

# The two phase maps, default grid 0.2,0.4,0.6,0.8,1.0 on both axes.
"$map" "$one" --out one_layer -j "$jobs"
"$map" "$four" --out four_layers -j "$jobs"
# The kept logs and tables without this machine's paths.
scrub() { "$here/../scrub-paths.sh" one_layer four_layers one_layer_long one_layer_lammps; }
[ "${1:-all}" = maps ] && { scrub; exit 0; }

# Convergence: the classes from the first half of each point's blocks, by
# reanalysis of the same runs (nothing is rerun; docs/annulus_rolls.rst).
"$map" --reanalyse --out one_layer --blocks 1:15 --name phase_map_first_half
"$map" --reanalyse --out four_layers --blocks 1:15 --name phase_map_first_half
# and the one-layer points near the boundary with four times the averaging
# (6000 periods, 120 s, 30 blocks of 200 periods).
"$map" "$one" --out one_layer_long -j "$jobs" --inner 0.4,0.6,0.8,1.0 --outer 0.8,1.0 \
  --set 'run.averaging={periods: 6000}' --set binning.block=2000

# Soft spheres (LAMMPS and the plugin) on three one-layer points, Hooke
# contacts of 3e-4 s with 20 steps each (docs/benchmarks.rst: 2.5 s of CPU per
# simulated second), half the engine's averaging (750 periods, 30 blocks of
# 25 periods), from the engine's equilibrated state of each point.
"$map" "$one" --out one_layer_lammps -j "$jobs" --engine lammps --contact-time 3e-4 \
  --steps-per-contact 20 --inner 0.2 --outer 0.2,0.4,1.0 \
  --set 'run.averaging={periods: 750}' --set binning.block=250
scrub
