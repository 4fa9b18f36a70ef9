#!/usr/bin/env bash
# CPU time (user + sys) per simulated second of two engines on the same
# scenes, alternated in one sitting so that the shared machine's load falls
# on both alike: the monolayer (32 s) with its outer wall at 0.2 and at 0.79
# (the inner one at 0.79), and showcase B (10 s) with both walls at 0.2 and
# at 0.79. Prints one line per run: engine, scene, walls (inner/outer), CPU
# seconds per simulated second, events.
#
#   bench/sliding/cost.sh BASELINE_EDMD NEW_EDMD [ROUNDS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
baseline=$1 new=$2 rounds=${3:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {    # label engine scene inner outer simulated_seconds settings...
  local label=$1 edmd=$2 scene=$3 inner=$4 outer=$5 seconds=$6
  shift 6
  /usr/bin/time -f "%U %S" -o "$out/time" "$edmd" "$repo/examples/scenes/$scene.yaml" -q \
    -o "$out/run" --set output.snapshot=none --set output.data_file=none \
    --set output.equilibrated_data_file=none --set output.fields=none \
    --set "restitution.inner=$inner" --set "restitution.outer=$outer" "$@"
  local cpu events
  cpu=$(awk '{print $1 + $2}' "$out/time")
  events=$(awk '$1 == "#" && $2 == "end:" {print $3}' "$out/run/log.edmd")
  printf '%-9s %-10s %9s %8.4f %11s\n' "$label" "$scene" "$inner/$outer" \
    "$(echo "$cpu / $seconds" | bc -l)" "$events"
  rm -rf "$out/run"
}
printf '%-9s %-10s %9s %8s %11s\n' engine scene walls "CPU/s" events
for round in $(seq "$rounds"); do
  for walls in 0.2 0.79; do
    for engine in baseline new; do
      edmd=$baseline
      [ "$engine" = new ] && edmd=$new
      run "$engine" "$edmd" monolayer 0.79 "$walls" 32
      run "$engine" "$edmd" showcase_B "$walls" "$walls" 10 --set 'run.averaging={periods: 250}'
    done
  done
done
