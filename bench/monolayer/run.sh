#!/usr/bin/env bash
# USER-ANNULUS benchmark, monolayer scene (docs/physics.rst section 2), one MPI rank.
#
#   bench/monolayer/run.sh [steps]          (default 100000 steps per timing)
#
# 1. equilibrates the bed once with the package fixes (in.equilibrate) and
#    writes the common starting state (write_data);
# 2. times every variant from that state, interleaved, BENCH_REPEATS rounds
#    (the start of each round rotates through the variants);
# 3. profiles the package and the stock emulation (perf cpu-clock samples
#    with call graphs, callgrind instruction counts) for the share of the
#    loop taken by the boundary fixes alone;
# 4. prints the summary (summarize.py) and writes it to OUT/summary.txt.
#
# Environment (all optional):
#   ANNULUS_BUILD_DIR   build dir holding lmp-annulus (default: <repo>/build)
#   BENCH_OUT           scratch dir for logs (default: a new /tmp/annulus-bench.*)
#   BENCH_REPEATS       timing rounds (default 5)
#   BENCH_VARIANTS      variants to time (default "package stock_region
#                       stock_zcyl stock_wiggle null")
#   BENCH_EQSTEPS       equilibration steps, whole periods of 10000 (default 400000)
#   BENCH_DATA          reuse this equilibrated data file instead of step 1
#   BENCH_PROFILE       profilers to run: any of "perf callgrind", or "none"
#                       (default "perf callgrind"; missing tools are skipped)
#   BENCH_PROFILE_VARIANTS  variants to profile (default "package stock_region stock_zcyl")
#   BENCH_PERF_STEPS    steps of each perf run (default: steps)
#   BENCH_CALLGRIND_STEPS   steps of each callgrind run (default 10000)
#   BENCH_PIN           CPU number to pin every run to with taskset (default: none)
#   BENCH_KEEP_PERF     1: keep the perf.data files (large), default 0
#   BENCH_SNAPSHOT      0: run the build's launcher and plugin in place instead
#                       of a copy taken at the start (default 1)
set -euo pipefail

steps="${1:-100000}"
if ! [[ "$steps" =~ ^[0-9]+$ ]] || ((steps < 1000)); then
  echo "usage: $0 [steps >= 1000]" >&2
  exit 2
fi

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
build="${ANNULUS_BUILD_DIR:-$repo/build}"
lmp="$build/lmp-annulus"
if [[ ! -x "$lmp" ]]; then
  echo "error: no launcher $lmp (build the package, or set ANNULUS_BUILD_DIR)" >&2
  exit 2
fi

repeats="${BENCH_REPEATS:-5}"
read -r -a variants <<<"${BENCH_VARIANTS:-package stock_region stock_zcyl stock_wiggle null}"
eqsteps="${BENCH_EQSTEPS:-400000}"
profilers="${BENCH_PROFILE:-perf callgrind}"
read -r -a profile_variants <<<"${BENCH_PROFILE_VARIANTS:-package stock_region stock_zcyl}"
perf_steps="${BENCH_PERF_STEPS:-$steps}"
perf_freq=2000    # cpu-clock samples per second of CPU time
cg_steps="${BENCH_CALLGRIND_STEPS:-10000}"
out="${BENCH_OUT:-$(mktemp -d "${TMPDIR:-/tmp}/annulus-bench.XXXXXX")}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
case "$out/" in
  "$repo"/*) echo "error: BENCH_OUT must be outside the repository ($repo)" >&2; exit 2 ;;
esac

# Snapshot the plugin: the build dir is shared and may be rebuilt while the
# benchmark runs; a copy keeps every run of this invocation on one build and
# keeps a rebuild from breaking a run. The launcher is copied with its plugin
# directory pointed at the copy. BENCH_SNAPSHOT=0 uses the launcher as it is.
plugin="$build/plugin/annulusplugin.so"
plugin_dir_in_launcher="$(sed -n 's/^LAMMPS_PLUGIN_PATH="\([^$"]*\).*/\1/p' "$lmp" | head -1)"
if [[ "${BENCH_SNAPSHOT:-1}" == 1 && -f "$plugin" && -n "$plugin_dir_in_launcher" ]]; then
  for _ in 1 2 3 4 5 6; do    # do not copy a file that is being written
    (($(date +%s) - $(stat -c %Y "$plugin") >= 10)) && break
    sleep 10
  done
  mkdir -p "$out/plugin"
  cp -p "$plugin" "$out/plugin/annulusplugin.so"
  sed "s|^LAMMPS_PLUGIN_PATH=\"$plugin_dir_in_launcher|LAMMPS_PLUGIN_PATH=\"$out/plugin|" \
    "$lmp" >"$out/lmp-annulus"
  chmod +x "$out/lmp-annulus"
  lmp="$out/lmp-annulus"
  plugin="$out/plugin/annulusplugin.so"
fi

export OMP_NUM_THREADS=1
pin=()
if [[ -n "${BENCH_PIN:-}" ]]; then pin=(taskset -c "$BENCH_PIN"); fi

# every LAMMPS run: one rank (singleton MPI), no screen output, cwd = scratch
lmp_run() {    # lmp_run <input> <log> <steps> [wrapper...]
  local input="$1" log="$2" nsteps="$3"
  shift 3
  (cd "$out" && "$@" "${pin[@]}" "$lmp" -nocite -screen none -log "$log" \
      -var benchdir "$here" -var data "$data" -var steps "$nsteps" -in "$here/$input")
}

{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "host: $(uname -n) $(uname -r)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//') x $(grep -c ^processor /proc/cpuinfo) logical CPUs"
  echo "load at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "launcher: $lmp (from $build)"
  if [[ -f "$plugin" ]]; then
    echo "plugin: $(sha256sum "$plugin" | cut -c1-16) built $(date -u -r "$plugin" +%Y-%m-%dT%H:%M:%SZ)"
    newest_src="$(ls -t "$repo"/src/USER-ANNULUS/* 2>/dev/null | head -1)"
    if [[ -n "$newest_src" && "$newest_src" -nt "$plugin" ]]; then
      echo "WARNING: $newest_src is newer than the plugin build: the build may be stale"
    fi
  fi
  echo "steps per timing: $steps, rounds: $repeats, variants: ${variants[*]}"
  echo "pin: ${BENCH_PIN:-none}"
} >"$out/machine.txt"
cat "$out/machine.txt"
echo "scratch: $out"

# --- 1. the common starting state ----------------------------------------------
if [[ -n "${BENCH_DATA:-}" ]]; then
  data="$(cd "$(dirname "$BENCH_DATA")" && pwd)/$(basename "$BENCH_DATA")"
  echo "== reusing the equilibrated state $data"
else
  data="$out/state.data"
  echo "== equilibrating ($eqsteps steps = $(awk "BEGIN{print $eqsteps*2e-6}") s) ..."
  (cd "$out" && "${pin[@]}" "$lmp" -nocite -screen none -log "$out/log.equilibrate" \
      -var benchdir "$here" -var data "$data" -var eqsteps "$eqsteps" \
      -in "$here/in.equilibrate")
  grep -m1 '^Loop time' "$out/log.equilibrate"
fi

# --- 2. interleaved timings ---------------------------------------------------------
n=${#variants[@]}
for ((r = 1; r <= repeats; r++)); do
  line="round $r/$repeats:"
  for ((k = 0; k < n; k++)); do
    v="${variants[$(((k + r - 1) % n))]}"
    log="$out/log.$v.$r"
    # a failed run (e.g. a grain thrown out of the box) is reported, not fatal
    if lmp_run "in.$v" "$log" "$steps"; then
      loop=$(awk '/^Loop time/{print $4}' "$log")
      cpu=$(awk '/CPU use/{print $1}' "$log")
      line+=" $v ${loop}s ($cpu)"
    else
      line+=" $v FAILED (see $log)"
    fi
  done
  echo "$line"
done

# --- 3. profiles --------------------------------------------------------------------
if [[ " $profilers " == *" perf "* ]]; then
  if command -v perf >/dev/null && perf record -q -o "$out/perf.probe" -- true >/dev/null 2>&1; then
    rm -f "$out/perf.probe"
    echo "$perf_freq" >"$out/perf.freq"
    for v in "${profile_variants[@]}"; do
      echo "== perf record (cpu-clock samples, dwarf call graphs): $v, $perf_steps steps"
      lmp_run "in.$v" "$out/log.perf.$v" "$perf_steps" \
        perf record -q -F "$perf_freq" --call-graph dwarf,8192 -o "$out/perf.$v.data" -- ||
        { echo "   perf run of $v FAILED (see $out/log.perf.$v)"; continue; }
      perf report -i "$out/perf.$v.data" --children --sort symbol -g none --no-demangle \
        --stdio --percent-limit 0 >"$out/perf.$v.txt" 2>/dev/null || true
      perf report -i "$out/perf.$v.data" --no-children --sort symbol -g none \
        --stdio --percent-limit 0.5 >"$out/perf.$v.self.txt" 2>/dev/null || true
      [[ "${BENCH_KEEP_PERF:-0}" == 1 ]] || rm -f "$out/perf.$v.data"
    done
  else
    echo "== perf not usable here: skipped"
  fi
fi
if [[ " $profilers " == *" callgrind "* ]]; then
  if command -v valgrind >/dev/null && command -v callgrind_annotate >/dev/null; then
    for v in "${profile_variants[@]}"; do
      echo "== callgrind (instruction counts inside Verlet::run): $v, $cg_steps steps"
      rm -f "$out"/cg."$v".*
      # the launcher is a shell script that execs lmp: follow the exec
      lmp_run "in.$v" "$out/log.callgrind.$v" "$cg_steps" \
        valgrind -q --tool=callgrind --trace-children=yes \
        --callgrind-out-file="$out/cg.$v.%p" --toggle-collect='LAMMPS_NS::Verlet::run(int)' \
        2>"$out/callgrind.$v.stderr" ||
        { echo "   callgrind run of $v FAILED (see $out/log.callgrind.$v)"; continue; }
      cg_file=$(ls -S "$out"/cg."$v".* | head -1)
      callgrind_annotate --inclusive=yes --threshold=100 "$cg_file" >"$out/cg.$v.txt" 2>/dev/null
    done
  else
    echo "== valgrind/callgrind_annotate not found: skipped"
  fi
fi

# --- 4. summary ----------------------------------------------------------------------
echo "load at end: $(cut -d' ' -f1-3 /proc/loadavg)" >>"$out/machine.txt"
python3 "$here/summarize.py" "$out" | tee "$out/summary.txt"
echo "logs and summary: $out"
