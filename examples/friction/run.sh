#!/usr/bin/env bash
# What friction does to the study (examples/friction/README.md): hard
# spheres (annulus-edmd) with and without Walton friction (docs/physics.rst
# section 8) at the values of potentials/ for glass on glass and glass on
# aluminium:
#  - the experiment's monolayer (examples/scenes/monolayer.yaml with the
#    sinusoid of 1.24 mm and the inner wall of 0.62), 600 s of averaging:
#    smooth, rough boundaries only, rough grains only, all rough; the wall
#    features of examples/virtual-pept/features.py;
#  - showcases A, B and C (four layers), 150 s of averaging: smooth, rough
#    grains only, rough boundaries only, all rough; the roll table of
#    examples/showcase/rolls_table.py, and its classes over the first 30, 75
#    and 150 s (rolls_table.py --blocks, with build/annulus-rolls).
# About 20 minutes of CPU on one core (-j 2 runs two at a time).
#
#   examples/friction/run.sh [--quick] [-j N] [--out DIR]
#
# --out: the outputs' directory (default run/, run-quick/ with --quick).
# --quick (a smoke run for tests/examples): the
# monolayer 20 s, the showcases 1 s of equilibration and 5 s of averaging,
# no roll history; about a minute of CPU.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=${ANNULUS_BUILD_DIR:-$repo/build}
jobs=1 quick=0 run=""
while [ $# -gt 0 ]; do
  case $1 in
    -j) jobs=${2:?-j needs a number}; shift ;;
    --out) run=${2:?--out needs a directory}; shift ;;
    --quick) quick=1 ;;
    *) echo "run.sh: unknown argument '$1' (expected --quick, -j N or --out DIR)" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$run" ] || { run=$here/run; [ $quick = 1 ] && run=$here/run-quick; }
mkdir -p "$run"
run=$(cd "$run" && pwd)

# The friction values: one owner, the potentials files (mu and beta0 of
# each pair of materials).
value() {
  local name=$1 file
  for file in "$repo"/potentials/*.lmp; do
    awk -v n="$name" '$1 == "variable" && $2 == n && $3 == "equal" { print $4; found = 1 }
      END { exit !found }' "$file" && return 0
  done
  echo "run.sh: no variable $name in potentials/" >&2
  exit 1
}
# No sticking tangential restitution is known for glass on the walls'
# aluminium (potentials/aluminium_wall.lmp): the walls take the glass-glass
# beta0, and the case rough-walls-beta-e (the walls' beta0 = e_w, what the
# matched soft-sphere model gives) measures how much that choice matters.
beta0=$(value beta0_glass_glass)
grain="{mu: $(value mu_glass_glass), beta0: $beta0}"
base="{mu: $(value mu_base_glass), beta0: $(value beta0_base_glass)}"
outer="{mu: $(value mu_wall_aluminium), beta0: $beta0}"
inner_taped="{mu: $(value mu_wall_acetal_taped), beta0: $beta0}"
inner_aluminium=$outer
rough_grains=(--set "friction.grain=$grain")
rough_boundaries=(--set "friction.base=$base" --set "friction.inner=$inner_taped"
  --set "friction.outer=$outer")
rough_walls_beta_e=(--set "friction.base=$base"
  --set "friction.inner={mu: $(value mu_wall_acetal_taped), beta0: $(value e_wall_acetal_taped)}"
  --set "friction.outer={mu: $(value mu_wall_aluminium), beta0: $(value e_wall_aluminium)}")
# The showcases' walls are the study's restitutions on aluminium cylinders.
rough_showcase_boundaries=(--set "friction.base=$base" --set "friction.inner=$inner_aluminium"
  --set "friction.outer=$outer")

experiment=(--set drive.shape=sine --set drive.amplitude=1.24e-3 --set restitution.inner=0.62
  --set 'run.averaging={periods: 30000}' --set binning.block=15000
  --set output.snapshot=none --set output.data_file=none)
showcase_times=(--set 'run.averaging={periods: 7500}'
  --set output.snapshot=none --set output.data_file=none)
if [ $quick = 1 ]; then
  experiment+=(--set 'run.averaging={periods: 1000}' --set binning.block=500)
  showcase_times+=(--set 'run.equilibration={periods: 50}' --set 'run.averaging={periods: 250}'
    --set binning.block=50)
fi

# One case: its directory under run/, its scene, its --set options.
running=0
one_case() {
  local name=$1 scene=$2
  shift 2
  [ -f "$run/$name/fields.txt" ] && return 0
  if [ "$running" -ge "$jobs" ]; then wait -n; running=$((running - 1)); fi
  echo "friction: $name" >&2
  "$build/annulus-edmd" "$repo/examples/scenes/$scene" -q -o "$run/$name" "$@" &
  running=$((running + 1))
}
one_case monolayer/smooth monolayer.yaml "${experiment[@]}"
one_case monolayer/rough-boundaries monolayer.yaml "${experiment[@]}" "${rough_boundaries[@]}"
one_case monolayer/rough-grains monolayer.yaml "${experiment[@]}" "${rough_grains[@]}"
one_case monolayer/rough monolayer.yaml "${experiment[@]}" "${rough_grains[@]}" "${rough_boundaries[@]}"
one_case monolayer/rough-walls-beta-e monolayer.yaml "${experiment[@]}" "${rough_grains[@]}" \
  "${rough_walls_beta_e[@]}"
for s in A B C; do
  one_case "showcase_$s/smooth" "showcase_$s.yaml" "${showcase_times[@]}"
  one_case "showcase_$s/rough-grains" "showcase_$s.yaml" "${showcase_times[@]}" "${rough_grains[@]}"
  one_case "showcase_$s/rough-boundaries" "showcase_$s.yaml" "${showcase_times[@]}" \
    "${rough_showcase_boundaries[@]}"
  one_case "showcase_$s/rough" "showcase_$s.yaml" "${showcase_times[@]}" "${rough_grains[@]}" \
    "${rough_showcase_boundaries[@]}"
done
while [ "$running" -gt 0 ]; do wait -n; running=$((running - 1)); done

monolayers=()
for c in smooth rough-boundaries rough-grains rough rough-walls-beta-e; do
  monolayers+=("$c=$run/monolayer/$c/fields.txt")
done
/usr/bin/python3 "$repo/examples/virtual-pept/features.py" "${monolayers[@]}" | tee "$run/features.md"
rows=()
for s in A B C; do
  for c in smooth rough-grains rough-boundaries rough; do
    rows+=("$s $c=$run/showcase_$s/$c/fields.txt")
  done
done
"$repo/examples/showcase/rolls_table.py" "${rows[@]}" | tee "$run/rolls.md"
[ $quick = 1 ] ||
  "$repo/examples/showcase/rolls_table.py" --blocks 30,75,150 "${rows[@]}" > "$run/rolls_history.md"
"$repo/tools/annulus-plot" "$run/monolayer/rough/fields.txt" \
  --compare "$run/monolayer/smooth/fields.txt" --labels "rough,smooth" \
  --out "$run/monolayer/figures" > /dev/null
echo "friction: logs, fields and tables in $run" >&2
