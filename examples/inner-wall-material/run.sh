#!/usr/bin/env bash
# Runs the four-layer bed with an aluminium outer wall (0.79) and two inner
# walls, the experiment's tape-covered acetal (0.62) and aluminium (0.79),
# with both models: soft spheres (LAMMPS, in.inner-wall-material, the
# showcase scene with the walls' materials from potentials/) and hard
# spheres (annulus-edmd, examples/scenes/phase_map_four_layers.yaml with
# the same restitutions, 5 s and 50 s as the showcase scenes), with the
# figures of each run, the side-by-side figures and a table of the
# classifications.
#
#   run.sh [--quick] [acetal_taped] [aluminium]      (default: both)
#
# Full runs (outputs in run/): LAMMPS 2 s of settling and 20 s of averaging
# (about 8 s of CPU per simulated second); --quick (run-quick/): 0.5 s and 1 s
# with LAMMPS, 1 s and 5 s with the engine.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=${ANNULUS_BUILD_DIR:-$repo/build}
quick=0
walls=()
for arg in "$@"; do
  case $arg in
    --quick) quick=1 ;;
    acetal_taped | aluminium) walls+=("$arg") ;;
    *) echo "run.sh: unknown argument '$arg' (expected --quick, acetal_taped or aluminium)" >&2
       exit 2 ;;
  esac
done
[ ${#walls[@]} -gt 0 ] || walls=(acetal_taped aluminium)
if [ $quick = 1 ]; then
  out=$here/run-quick
  lammps_times=(-var settle 0.5 -var duration 1 -var block 0.1)
  engine_times=(--set 'run.equilibration={periods: 50}' --set 'run.averaging={periods: 250}'
    --set binning.block=50)
else
  out=$here/run
  lammps_times=(-var settle 2 -var duration 20)
  engine_times=(--set 'run.equilibration={periods: 250}' --set 'run.averaging={periods: 2500}')
fi
rows=()
for w in "${walls[@]}"; do
  dir=$out/$w
  mkdir -p "$dir"
  echo "inner wall $w: soft spheres in $dir" >&2
  (cd "$dir" && "$build/lmp-annulus" -in "$here/in.inner-wall-material" -var inner_wall "$w" \
    -var potentials "$repo/potentials" -var showcase "$repo/examples/showcase" \
    "${lammps_times[@]}" -log log.lammps -screen none)
  # The engine takes the restitutions that LAMMPS read from potentials/
  # (the '# walls:' line of its field file).
  read -r e_iw e_ow < <(awk '/^# walls:/ {print $4, $6}' "$dir/fields.txt")
  echo "inner wall $w: hard spheres (e_iw $e_iw, e_ow $e_ow) in $dir/edmd" >&2
  "$build/annulus-edmd" "$repo/examples/scenes/phase_map_four_layers.yaml" -q -o "$dir/edmd" \
    --set restitution.inner="$e_iw" --set restitution.outer="$e_ow" \
    --set 'output.log_interval={periods: 50}' "${engine_times[@]}"
  "$repo/tools/annulus-plot" "$dir/fields.txt" --out "$dir/figures" >/dev/null
  "$repo/tools/annulus-plot" "$dir/edmd/fields.txt" --out "$dir/edmd/figures" >/dev/null
  "$repo/tools/annulus-plot" "$dir/fields.txt" --compare "$dir/edmd/fields.txt" \
    --labels "soft spheres (LAMMPS),hard spheres (annulus-edmd)" --out "$dir/figures" >/dev/null
  rows+=("$w soft=$dir/fields.txt" "$w hard=$dir/edmd/fields.txt")
done
if [ ${#walls[@]} = 2 ]; then
  # What the inner wall's material changes, on one colour scale: soft spheres.
  "$repo/tools/annulus-plot" "$out/acetal_taped/fields.txt" --compare "$out/aluminium/fields.txt" \
    --labels "acetal inner wall (0.62),aluminium inner wall (0.79)" --out "$out/figures" \
    --prefix acetal-vs-aluminium >/dev/null
  "$repo/tools/annulus-plot" "$out/acetal_taped/edmd/fields.txt" \
    --compare "$out/aluminium/edmd/fields.txt" \
    --labels "acetal inner wall (0.62),aluminium inner wall (0.79)" --out "$out/figures" \
    --prefix acetal-vs-aluminium-edmd >/dev/null
fi
"$repo/examples/showcase/rolls_table.py" "${rows[@]}" | tee "$out/rolls.md"
echo "inner-wall-material: logs, fields and figures in $out/" >&2
