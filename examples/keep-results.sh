#!/usr/bin/env bash
# Copies what the repository keeps of an example's run (run/ is not kept):
# the logs, the roll tables, and the side-by-side figures redrawn at a low
# resolution, into EXAMPLE/results/. Run after the example's run.sh:
#   examples/keep-results.sh showcase inner-wall-material monolayer granular-workflow
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/.." && pwd)
plot=("$repo/tools/annulus-plot" --dpi 60)
labels="soft spheres (LAMMPS),hard spheres (annulus-edmd)"
for example in "$@"; do
  run="$here/$example/run"
  keep="$here/$example/results"
  [ -d "$run" ] || { echo "keep-results: no $run: run $example/run.sh first" >&2; exit 1; }
  rm -rf "$keep"
  mkdir -p "$keep"
  # Every case directory: run/ itself or run/CASE/, with a LAMMPS field file.
  while IFS= read -r fields; do
    dir=$(dirname "$fields")
    case_name=$(realpath --relative-to="$run" "$dir")
    [ "$case_name" = . ] && case_name=""
    [ "$(basename "$dir")" = edmd ] && continue
    target="$keep${case_name:+/$case_name}"
    mkdir -p "$target"
    [ -f "$dir/log.lammps" ] && cp "$dir/log.lammps" "$target/"
    [ -f "$dir/edmd/log.edmd" ] && cp "$dir/edmd/log.edmd" "$target/"
    if [ -f "$dir/edmd/fields.txt" ]; then
      "${plot[@]}" "$dir/fields.txt" --compare "$dir/edmd/fields.txt" --labels "$labels" \
        --out "$target" >/dev/null
    else
      "${plot[@]}" "$dir/fields.txt" --out "$target" >/dev/null
    fi
  done < <(find "$run" -name fields.txt | sort)
  find "$run" -maxdepth 1 -name '*.md' -exec cp {} "$keep/" \;
  if [ "$example" = inner-wall-material ]; then    # the two walls on one colour scale
    for engine in "" /edmd; do
      "${plot[@]}" "$run/acetal_taped$engine/fields.txt" --compare "$run/aluminium$engine/fields.txt" \
        --labels "acetal inner wall (0.62),aluminium inner wall (0.79)" --out "$keep" \
        --prefix "acetal-vs-aluminium${engine:+-edmd}" >/dev/null
    done
  fi
  echo "keep-results: $example -> $keep ($(du -sh "$keep" | cut -f1))"
done
