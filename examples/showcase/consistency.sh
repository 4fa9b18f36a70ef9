#!/usr/bin/env bash
# Is the roll class consistent in the run length? The three showcase scenes
# with hard spheres (annulus-edmd, examples/scenes/showcase_{A,B,C}.yaml),
# 4T = 200 s of averaging in blocks of 1 s (T = 50 s, the scenes' own),
# seeds 1 and 2, each classified by annulus-rolls over its first 50, 100 and
# 200 blocks (T, 2T, 4T of averaging; rolls_table.py --blocks): runs in
# run/consistency/, the table
# in run/consistency.md. About 9 minutes of CPU (5 minutes on 2 cores).
#
#   consistency.sh [A] [B] [C]      (default: all three)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=${ANNULUS_BUILD_DIR:-$repo/build}
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(A B C)
for s in "${scenes[@]}"; do
  case $s in A | B | C) ;; *) echo "consistency.sh: unknown scene '$s' (A, B or C)" >&2; exit 2 ;; esac
done
out=$here/run/consistency
mkdir -p "$out"
runs=()
for s in "${scenes[@]}"; do
  for seed in 1 2; do
    dir=$out/$s-seed$seed
    runs+=("$s seed $seed=$dir/fields.txt")
    [ -f "$dir/fields.txt" ] && continue    # done (the field file is written last)
    echo "consistency: showcase $s, seed $seed, 200 s of averaging in $dir" >&2
    "$build/annulus-edmd" "$repo/examples/scenes/showcase_$s.yaml" -q -o "$dir" --seed "$seed" \
      --set 'run.averaging={periods: 10000}' --set output.snapshot=none \
      --set output.data_file=none &
    while [ "$(jobs -rp | wc -l)" -ge "$(nproc)" ]; do sleep 2; done
  done
done
wait
"$here/rolls_table.py" --blocks 50,100,200 "${runs[@]}" |
  tee "$here/run/consistency.md"
