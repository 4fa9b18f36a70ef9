#!/usr/bin/env bash
# USER-ANNULUS benchmark (not a test): the package under MPI on 1 and 2
# ranks, for a 10680-grain four-layer bed in a wide annulus (in.settle).
# Settles the bed once, then times `steps` steps from that state on 1 rank,
# on 2 ranks (brick decomposition: the annulus is split in half along x,
# balanced by symmetry) and on 2 ranks with comm_style tiled + balance rcb,
# interleaved over BENCH_REPEATS rounds, and prints the speedups (paired
# within each round) and the mean kinetic energy and base power of each
# variant with block errors (summarize.py).
#   bench/mpi/run.sh [steps]        (default 50000)
set -euo pipefail
steps="${1:-50000}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${ANNULUS_BUILD_DIR:-$here/../../build}"
lmp="$build/lmp-annulus"
repeats="${BENCH_REPEATS:-3}"
out="${BENCH_OUT:-$(mktemp -d "${TMPDIR:-/tmp}/annulus-mpi.XXXXXX")}"
mkdir -p "$out"
# No yield_when_idle: it costs message latency (tens of us per exchange).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$here"
if [[ ! -f "$out/settled.data" ]]; then
  echo "settling the bed (log $out/settle.log)" >&2
  "$lmp" -var out "$out/settled.data" -in in.settle -log "$out/settle.log" -screen none
fi
variants=("1 none" "2 none" "2 rcb")
for round in $(seq 1 "$repeats"); do
  for v in "${variants[@]}"; do
    read -r np balance <<<"$v"
    log="$out/timed-np$np-$balance-$round.log"
    mpirun -np "$np" --bind-to core "$lmp" -var data "$out/settled.data" -var steps "$steps" \
      -var balance "$balance" -in in.timed -log "$log" -screen none
    echo "round $round np $np balance $balance: $(grep '^Loop time' "$log")" >&2
  done
done
python3 "$here/summarize.py" "$out" | tee "$out/summary.txt"
