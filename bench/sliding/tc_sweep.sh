#!/usr/bin/env bash
# The TC time swept on one scene with the hard-sphere engine, each point
# compared with a soft-sphere reference (the fields of annulus-crosscheck's
# soft run) by compare_fields.py, with the CPU time (user + sys) per
# simulated second and the log's contacts lines.
#
#   bench/sliding/tc_sweep.sh SCENE SOFT_FIELDS OUT_DIR "TC_LIST" [--set K=V ...]
#
# ANNULUS_EDMD: the engine to run (default build/annulus-edmd).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
scene=$1 soft=$2 out=$3 tcs=$4
shift 4
edmd=${ANNULUS_EDMD:-$repo/build/annulus-edmd}
mkdir -p "$out"
for tc in $tcs; do
  dir=$out/tc$tc
  if [ ! -f "$dir/fields.txt" ]; then
    rm -rf "$dir"
    /usr/bin/time -f "%U %S %e" -o "$out/tc$tc.time" \
      "$edmd" "$scene" -q -o "$dir" --set "tc=$tc" --set output.snapshot=none \
      --set output.data_file=none --set output.equilibrated_data_file=none "$@"
  fi
  /usr/bin/python3 "$here/compare_fields.py" "$dir/fields.txt" "$soft" > "$out/tc$tc.compare"
done
/usr/bin/python3 "$here/tc_table.py" "$out" $tcs
