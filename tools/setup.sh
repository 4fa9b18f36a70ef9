#!/usr/bin/env bash
# Everything a fresh Debian machine needs: the Debian packages (also those of
# tools/check-habits), LAMMPS 4 Feb 2025 from Debian's source package (built
# once by tools/lammps-bootstrap.sh, cached in ~/.cache/user-annulus), and this
# project's build against it (the plugin, the tests, the launcher
# build/lmp-annulus).
#
#   tools/setup.sh            # build in ./build
#   ANNULUS_BUILD_DIR=dir tools/setup.sh
#
# Extra CMake options can be passed in ANNULUS_CMAKE_OPTIONS; when they name
# another LAMMPS (LAMMPS_BINARY_DIR, LAMMPS_DIR or CMAKE_PREFIX_PATH), the
# bootstrap is skipped. ANNULUS_BUILD_TARGETS (default: all) names the
# targets to build.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
build=${ANNULUS_BUILD_DIR:-$repo/build}
packages=(g++ cmake make xz-utils dpkg-dev libopenmpi-dev openmpi-bin libfftw3-dev
  libgtest-dev libyaml-cpp-dev libcli11-dev python3-numpy python3-matplotlib
  clang-format cppcheck python3-sphinx python3-yaml)

log() { echo "setup: $*" >&2; }
sudo_if_needed() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing Debian packages: ${missing[*]}"
  sudo_if_needed apt-get update -qq
  sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi

lammps_options=()
case " ${ANNULUS_CMAKE_OPTIONS:-}" in
  *LAMMPS_BINARY_DIR=* | *LAMMPS_DIR=* | *CMAKE_PREFIX_PATH=*) ;;
  *)
    lammps_cache=$("$repo/tools/lammps-bootstrap.sh")
    lammps_options=(-D "LAMMPS_BINARY_DIR=$lammps_cache/build" -D "LAMMPS_SOURCE_DIR=$lammps_cache/source")
    ;;
esac

# shellcheck disable=SC2086
cmake -S "$repo" -B "$build" "${lammps_options[@]}" ${ANNULUS_CMAKE_OPTIONS:-} >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log" >&2; log "configure failed"; exit 1; }
# shellcheck disable=SC2086
cmake --build "$build" -j "$(nproc)" ${ANNULUS_BUILD_TARGETS:+--target $ANNULUS_BUILD_TARGETS} >"$build.build.log" 2>&1 ||
  { tail -n 60 "$build.build.log" >&2; log "build failed (full log: $build.build.log)"; exit 1; }
log "built in $build"
