#!/usr/bin/env bash
# Fetch, verify and build LAMMPS from Debian's source package, cached outside
# the clone. Prints the cache directory (with source/ and build/) on stdout.
# tools/setup.sh calls it and configures the project with that build; CMake
# itself never fetches LAMMPS.
#
#   tools/lammps-bootstrap.sh [trixie|sid]
#
# trixie (default) is LAMMPS 4 Feb 2025, the version the project targets;
# sid is the newest Debian LAMMPS, for the optional compatibility check.
set -euo pipefail

release=${1:-trixie}
case "$release" in
  trixie)
    deb_version=20250204+dfsg.1-2
    tarball=lammps_20250204+dfsg.1.orig.tar.xz
    sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
    ;;
  sid)
    deb_version=20260704+dfsg-2
    tarball=lammps_20260704+dfsg.orig.tar.gz
    sha256=cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62
    ;;
  *)
    echo "lammps-bootstrap: unknown release '$release' (expected trixie or sid)" >&2
    exit 2
    ;;
esac

log() { echo "lammps-bootstrap: $*" >&2; }
sudo_if_needed() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

# The options are part of the cache key: a change of any of them rebuilds.
cmake_options=(
  -D CMAKE_BUILD_TYPE=Release
  -D CMAKE_CXX_STANDARD=17
  -D BUILD_SHARED_LIBS=on
  -D BUILD_MPI=on
  -D BUILD_OMP=off
  -D FFT=FFTW3
  -D PKG_GRANULAR=on
  -D PKG_PLUGIN=on
  -D DOWNLOAD_POTENTIALS=off
)
key=$(printf '%s\n' "$deb_version" "${cmake_options[@]}" "$(g++ -dumpfullversion)" | sha256sum | cut -c1-12)
cache_root=${USER_ANNULUS_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/user-annulus}
cache="$cache_root/lammps-$deb_version-$key"
if [ -f "$cache/build/.complete" ]; then
  echo "$cache"
  exit 0
fi
mkdir -p "$cache_root/downloads" "$cache"

# --- fetch the upstream tarball of Debian's source package -------------------
download="$cache_root/downloads/$tarball"
if [ ! -f "$download" ] || ! echo "$sha256  $download" | sha256sum -c --quiet - >/dev/null 2>&1; then
  rm -f "$download"
  src_list=/etc/apt/sources.list.d/user-annulus-$release-src.sources
  if [ ! -f "$src_list" ]; then
    # Copy the URI of the machine's own Debian archive: no host is written here.
    uri=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
    if [ -z "$uri" ]; then
      uri=$(awk '$1 == "deb" && $0 !~ /security/ {for (i = 2; i <= NF; i++) if ($i ~ /:\/\//) {print $i; exit}}' \
        /etc/apt/sources.list 2>/dev/null || true)
    fi
    if [ -z "$uri" ]; then
      log "cannot find a Debian archive URI in the apt configuration"
      exit 1
    fi
    log "adding deb-src for $release from the machine's Debian archive"
    printf 'Types: deb-src\nURIs: %s\nSuites: %s\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
      "$uri" "$release" | sudo_if_needed tee "$src_list" >/dev/null
  fi
  sudo_if_needed apt-get update -qq >&2
  log "fetching $tarball"
  (cd "$cache_root/downloads" && apt-get source --download-only --tar-only "lammps=$deb_version" >&2)
  if [ ! -f "$download" ]; then
    log "apt-get source did not produce $tarball"
    exit 1
  fi
fi
if ! echo "$sha256  $download" | sha256sum -c --quiet - >/dev/null 2>&1; then
  log "SHA-256 mismatch for $download: expected $sha256, got $(sha256sum "$download" | cut -d' ' -f1)"
  exit 1
fi

# --- unpack and build ----------------------------------------------------------
if [ ! -f "$cache/source/.complete" ]; then
  rm -rf "$cache/source" "$cache/unpack"
  mkdir -p "$cache/unpack"
  log "unpacking"
  tar -xf "$download" -C "$cache/unpack"
  # Some upstream tarballs have one top-level folder, others none.
  top="$cache/unpack"
  if [ ! -d "$top/cmake" ]; then
    top=$(find "$cache/unpack" -mindepth 2 -maxdepth 2 -type d -name cmake | head -n 1)
    top=${top%/cmake}
  fi
  if [ -z "$top" ] || [ ! -d "$top/cmake" ]; then
    log "the tarball $tarball holds no LAMMPS source tree (no cmake/ folder)"
    exit 1
  fi
  mv "$top" "$cache/source"
  rm -rf "$cache/unpack"
  touch "$cache/source/.complete"
fi
log "building LAMMPS $deb_version in $cache/build (several minutes on 2 cores)"
cmake -S "$cache/source/cmake" -B "$cache/build" "${cmake_options[@]}" >"$cache/configure.log" 2>&1 ||
  { tail -n 40 "$cache/configure.log" >&2; log "LAMMPS configure failed: $cache/configure.log"; exit 1; }
cmake --build "$cache/build" -j "$(nproc)" >"$cache/build.log" 2>&1 ||
  { tail -n 40 "$cache/build.log" >&2; log "LAMMPS build failed: $cache/build.log"; exit 1; }
touch "$cache/build/.complete"
echo "$cache"
