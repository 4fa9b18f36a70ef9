#!/usr/bin/env bash
# USER-ANNULUS benchmark (not a test): what frictionless grains save.
# Times the monolayer (661 grains, 100000 steps from a state settled by the
# reference engine) in three variants, interleaved over BENCH_REPEATS rounds:
#   history:   nve/sphere, tangential linear_history with zero friction
#              (per-contact history kept in the pair style and the fixes)
#   nohistory: nve/sphere, tangential linear_nohistory 0 0
#   lean:      nve, tangential linear_nohistory 0 0 (no rotation)
# and prints the loop times and the speedups paired within rounds. For
# repeatable figures run in.variant under valgrind --tool=callgrind (the lmp
# executable itself with LAMMPS_PLUGIN_PATH=build/plugin, not the launcher),
# with 0 and N steps, and take the difference (docs/benchmarks.rst).
#   bench/skip/run.sh [steps]
set -euo pipefail
steps="${1:-100000}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
build="${ANNULUS_BUILD_DIR:-$repo/build}"
repeats="${BENCH_REPEATS:-3}"
out="${BENCH_OUT:-$(mktemp -d "${TMPDIR:-/tmp}/annulus-skip.XXXXXX")}"
mkdir -p "$out"
"$build/annulus-edmd" "$repo/examples/scenes/monolayer.yaml" -o "$out/settle" -q \
  --set 'run.averaging={periods: 1}' --set output.fields=none \
  --set output.equilibrated_data_file=settled.data
declare -A tangential=([history]="linear_history 28600 0 0" [nohistory]="linear_nohistory 0 0"
  [lean]="linear_nohistory 0 0")
declare -A integrate=([history]=nve/sphere [nohistory]=nve/sphere [lean]=nve)
for round in $(seq 1 "$repeats"); do
  for v in history nohistory lean; do
    "$build/lmp-annulus" -var data "$out/settle/settled.data" -var steps "$steps" \
      -var tangential "${tangential[$v]}" -var integrate "${integrate[$v]}" -var every 0 \
      -var fields none \
      -in "$here/in.variant" -log "$out/$v-$round.log" -screen none
    echo "$round $v $(grep '^Loop time' "$out/$v-$round.log" | awk '{print $4}')"
  done
done | tee "$out/times.txt"
python3 - "$out/times.txt" <<'PY'
import statistics, sys
t = {}
for line in open(sys.argv[1]):
    r, v, s = line.split()
    t.setdefault(v, {})[r] = float(s)
for v in ("nohistory", "lean"):
    ratios = [t["history"][r] / t[v][r] for r in t["history"] if r in t[v]]
    print(f"speedup of {v} over history: median {statistics.median(ratios):.3f} "
          f"[{min(ratios):.3f} - {max(ratios):.3f}]")
ratios = [t["nohistory"][r] / t["lean"][r] for r in t["lean"]]
print(f"speedup of lean (nve) over nohistory (nve/sphere): median {statistics.median(ratios):.3f} "
      f"[{min(ratios):.3f} - {max(ratios):.3f}]")
PY
