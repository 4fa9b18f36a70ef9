#!/usr/bin/env bash
# Makes the kept outputs under the given directories free of this machine's
# paths: the repository's own root (as given and as resolved) is removed from
# every text file's lines, so that paths read relative to the repository
# (e.g. "examples/scenes/showcase_A.yaml"). Field files hold no paths and
# are left alone. Used by keep-results.sh and phase-map/run.sh.
#   examples/scrub-paths.sh DIR...
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
real=$(realpath "$repo")
for dir in "$@"; do
  { grep -rlIF -e "$repo/" -e "$real/" "$dir" --exclude='fields.txt*' 2>/dev/null || true; } |
    while IFS= read -r file; do
      sed -i -e "s|$repo/||g" -e "s|$real/||g" "$file"
    done
done
