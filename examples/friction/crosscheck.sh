#!/usr/bin/env bash
# The frictional cross-check (examples/friction/README.md): the monolayer
# (examples/scenes/monolayer.yaml, 2 s of equilibration, 20 s of averaging)
# with soft spheres (LAMMPS, Hooke, the matched tangential model) and with
# rough hard spheres (annulus-edmd), mu = 0.1 at the grains, the base and
# both walls and beta0 = e of each contact (the soft model's sticking
# rebound, docs/physics.rst section 8.3); smooth at the same settings as
# the baseline; the rough one again at half the contact time. About 10
# minutes of CPU. Reports and field files in run/crosscheck/, copied to
# results/crosscheck/ with the paths made relative.
#
#   examples/friction/crosscheck.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
out=$here/run/crosscheck
rough=(--set 'friction.grain={mu: 0.1, beta0: 0.91}' --set 'friction.base={mu: 0.1, beta0: 0.91}'
  --set 'friction.inner={mu: 0.1, beta0: 0.79}' --set 'friction.outer={mu: 0.1, beta0: 0.79}')
check() {
  local name=$1
  shift
  "$repo/tools/annulus-crosscheck" "$repo/examples/scenes/monolayer.yaml" --out "$out/$name" \
    --set run.averaging=20 "$@" > /dev/null
  local keep=$here/results/crosscheck/$name
  rm -rf "$keep"
  mkdir -p "$keep/hard" "$keep/soft"
  cp "$out/$name"/report.txt "$out/$name"/report.json "$keep/"
  cp "$out/$name"/hard/fields.txt* "$out/$name"/hard/log.edmd "$keep/hard/"
  cp "$out/$name"/soft/fields.txt* "$out/$name"/soft/log.lammps "$out/$name"/soft/in.soft \
    "$keep/soft/"
  grep -rlIF "$out/" "$keep" | xargs -r sed -i "s|$out/||g"
}
check smooth-tc1e-4
check rough-tc1e-4 "${rough[@]}"
check rough-tc5e-5 "${rough[@]}" --contact-time 5e-5
"$repo/examples/scrub-paths.sh" "$here/results/crosscheck"
