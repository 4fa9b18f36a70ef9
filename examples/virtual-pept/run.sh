#!/usr/bin/env bash
# Virtual PEPT on the study's monolayer (examples/virtual-pept/README.md):
# the experiment's settings (examples/scenes/monolayer.yaml with the sinusoid
# of 1.24 mm and the inner wall of 0.62), 30 minutes of averaging with the
# exact fields of all grains and one tracer every 0.5 ms; the detector at
# several resolutions (annulus-pept emulate), each analysed as the
# experiment is (annulus-pept analyse, default estimators), the exact
# tracer analysed with short lags; the features table and a figure.
# About 5 minutes of CPU; the 300 MB tracer file stays in run/.
#
#   examples/virtual-pept/run.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=${ANNULUS_BUILD_DIR:-$repo/build}
pept="/usr/bin/python3 $repo/tools/annulus-pept"
run=$here/run results=$here/results
mkdir -p "$run" "$results"
if [ ! -f "$run/exact/fields.txt" ]; then
  "$build/annulus-edmd" "$repo/examples/scenes/monolayer.yaml" -q -o "$run/exact" \
    --set drive.shape=sine --set drive.amplitude=1.24e-3 --set restitution.inner=0.62 \
    --set 'run.averaging={periods: 90000}' --set binning.block=15000 \
    --set output.tracers=tracers.txt --set 'output.tracer_ids=[0]' \
    --set output.tracer_interval=0.0005 --set output.snapshot=none --set output.data_file=none
fi
mkdir -p "$results/exact"
cp "$run/exact/fields.txt" "$run/exact/fields.txt.z" "$run/exact/fields.txt.r" \
  "$run/exact/fields.txt.rolls" "$run/exact/log.edmd" "$results/exact/"
# The exact tracer (no error, every 0.5 ms), lags of 1-3 events.
$pept analyse "$run/exact/tracers.txt" -o "$results/tracer-exact/fields.txt" \
  --like "$run/exact/fields.txt" --lags 3 --cubic --error 0 --blocks 30 > /dev/null
# The detector: position error (m) and mean interval (s) of Poisson events,
# each analysed with the default estimators.
for setting in "0mm-1.5ms 0 0.0015" "1mm-1.5ms 0.001 0.0015" "2mm-1.5ms 0.002 0.0015" \
               "4mm-1.5ms 0.004 0.0015" "2mm-1ms 0.002 0.001" "2mm-2ms 0.002 0.002"; do
  set -- $setting
  $pept emulate "$run/exact/tracers.txt" -o "$run/pept-$1.txt" --interval "$3" --random \
    --error "$2" --seed 1 > /dev/null
  $pept analyse "$run/pept-$1.txt" -o "$results/pept-$1/fields.txt" \
    --like "$run/exact/fields.txt" --blocks 30 > /dev/null
done
# The estimator's lags: 1-3 and 1-20 events at 2 mm; 1-3 without error.
for lags in 3 20; do
  $pept analyse "$run/pept-2mm-1.5ms.txt" -o "$results/pept-2mm-1.5ms-lags$lags/fields.txt" \
    --like "$run/exact/fields.txt" --blocks 30 --lags $lags > /dev/null
done
$pept analyse "$run/pept-0mm-1.5ms.txt" -o "$results/pept-0mm-1.5ms-lags3/fields.txt" \
  --like "$run/exact/fields.txt" --blocks 30 --lags 3 --error 0 --cubic > /dev/null
r=$results
/usr/bin/python3 "$here/features.py" "exact=$r/exact/fields.txt" \
  "tracer, exact positions every 0.5 ms (lags 1-3, cubic, error 0)=$r/tracer-exact/fields.txt" \
  "PEPT 0 mm, 1.5 ms=$r/pept-0mm-1.5ms/fields.txt" \
  "PEPT 0 mm, 1.5 ms (lags 1-3, cubic, error 0)=$r/pept-0mm-1.5ms-lags3/fields.txt" \
  "PEPT 1 mm, 1.5 ms=$r/pept-1mm-1.5ms/fields.txt" "PEPT 2 mm, 1.5 ms=$r/pept-2mm-1.5ms/fields.txt" \
  "PEPT 2 mm, 1.5 ms, lags 1-3=$r/pept-2mm-1.5ms-lags3/fields.txt" \
  "PEPT 2 mm, 1.5 ms, lags 1-20=$r/pept-2mm-1.5ms-lags20/fields.txt" \
  "PEPT 4 mm, 1.5 ms=$r/pept-4mm-1.5ms/fields.txt" "PEPT 2 mm, 1 ms=$r/pept-2mm-1ms/fields.txt" \
  "PEPT 2 mm, 2 ms=$r/pept-2mm-2ms/fields.txt" | tee "$r/features.md"
"$repo/tools/annulus-plot" "$results/pept-2mm-1.5ms/fields.txt" --compare "$results/exact/fields.txt" \
  --labels "PEPT 2 mm 1.5 ms,exact" --out "$results/figures" > /dev/null
"$here/../scrub-paths.sh" "$results"
# The PEPT field files name their trajectory's source (the scene): relative
# to the repository, as the scrub leaves the other files.
grep -rlF "$repo/" "$results" | xargs -r sed -i "s|$repo/||g"
