#!/usr/bin/env bash
# Runs the three showcase scenes of docs/physics.rst section 2 (four layers,
# e_iw = 0.2; A: e_ow = 0.9, B: 0.2, C: 0.6) with both models: soft spheres
# (LAMMPS and the plugin, in.showcase) and hard spheres (annulus-edmd,
# examples/scenes/showcase_{A,B,C}.yaml), each with its figures, the
# side-by-side figures and a table of the classifications.
#
#   run.sh [--quick] [A] [B] [C]      (default: all three)
#
# Full runs (outputs in run/): LAMMPS 2 s of settling and 24 s of averaging
# (all three), about 10 s of CPU per simulated second each; the
# engine 5 s and 50 s, about 0.45 s per simulated second. --quick
# (outputs in run-quick/): LAMMPS 0.5 s and 1 s, the engine 1 s and 5 s:
# a minute or two in all, too short for a classification.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=${ANNULUS_BUILD_DIR:-$repo/build}
quick=0
scenes=()
for arg in "$@"; do
  case $arg in
    --quick) quick=1 ;;
    A | B | C) scenes+=("$arg") ;;
    *) echo "run.sh: unknown argument '$arg' (expected --quick, A, B or C)" >&2; exit 2 ;;
  esac
done
[ ${#scenes[@]} -gt 0 ] || scenes=(A B C)
declare -A e_outer=([A]=0.9 [B]=0.2 [C]=0.6) duration=([A]=24 [B]=24 [C]=24)
if [ $quick = 1 ]; then
  out=$here/run-quick
  lammps_times=(-var settle 0.5 -var block 0.1)
  duration=([A]=1 [B]=1 [C]=1)
  engine_times=(--set 'run.equilibration={periods: 50}' --set 'run.averaging={periods: 250}'
    --set binning.block=50)
else
  out=$here/run
  lammps_times=(-var settle 2)
  engine_times=()
fi
rows=()
for s in "${scenes[@]}"; do
  dir=$out/$s
  mkdir -p "$dir"
  echo "showcase $s (e_iw 0.2, e_ow ${e_outer[$s]}): soft spheres in $dir" >&2
  (cd "$dir" && "$build/lmp-annulus" -in "$here/in.showcase" -var potentials "$repo/potentials" \
    -var e_inner 0.2 -var e_outer "${e_outer[$s]}" -var duration "${duration[$s]}" \
    "${lammps_times[@]}" -log log.lammps -screen none)
  echo "showcase $s: hard spheres in $dir/edmd" >&2
  "$build/annulus-edmd" "$repo/examples/scenes/showcase_$s.yaml" -q -o "$dir/edmd" \
    "${engine_times[@]}"
  "$repo/tools/annulus-plot" "$dir/fields.txt" --out "$dir/figures" >/dev/null
  "$repo/tools/annulus-plot" "$dir/edmd/fields.txt" --out "$dir/edmd/figures" >/dev/null
  "$repo/tools/annulus-plot" "$dir/fields.txt" --compare "$dir/edmd/fields.txt" \
    --labels "soft spheres (LAMMPS),hard spheres (annulus-edmd)" --out "$dir/figures" >/dev/null
  rows+=("$s soft=$dir/fields.txt" "$s hard=$dir/edmd/fields.txt")
done
"$here/rolls_table.py" "${rows[@]}" | tee "$out/rolls.md"
echo "showcase: logs, fields and figures in $out/{$(IFS=,; echo "${scenes[*]}")}/" >&2
