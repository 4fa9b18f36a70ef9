#!/usr/bin/env bash
# Copies what the repository keeps of an example's run (run/ is not kept):
# the logs, the field files (FILE, .z, .r, .rolls, .blocks, .modes: the data
# behind every result, enough to redo the roll analysis with annulus-rolls),
# the roll tables, and the figures redrawn at a low resolution (side by side
# where both models ran, and each run's roll series and walls), into
# EXAMPLE/results/. Run after the example's run.sh:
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
  # results/crosscheck (examples/friction/crosscheck.sh keeps its own) stays.
  mkdir -p "$keep"
  find "$keep" -mindepth 1 -maxdepth 1 ! -name crosscheck -exec rm -rf {} +
  # Every case directory: run/ itself or run/CASE/ with a field file, the
  # engine's beside LAMMPS' in CASE/edmd/.
  while IFS= read -r fields; do
    dir=$(dirname "$fields")
    case_name=$(realpath --relative-to="$run" "$dir")
    [ "$case_name" = . ] && case_name=""
    [ "$(basename "$dir")" = edmd ] && [ -f "$(dirname "$dir")/fields.txt" ] && continue
    target="$keep${case_name:+/$case_name}"
    mkdir -p "$target"
    for log in log.lammps log.edmd; do [ -f "$dir/$log" ] && cp "$dir/$log" "$target/"; done
    cp "$dir"/fields.txt "$dir"/fields.txt.* "$target/"
    if [ -f "$dir/edmd/fields.txt" ]; then
      mkdir -p "$target/edmd"
      cp "$dir/edmd/log.edmd" "$dir"/edmd/fields.txt "$dir"/edmd/fields.txt.* "$target/edmd/"
      "${plot[@]}" "$dir/fields.txt" --compare "$dir/edmd/fields.txt" --labels "$labels" \
        --out "$target" >/dev/null
      for d in "$target" "$target/edmd"; do
        "${plot[@]}" "$d/fields.txt" --only walls,rolls --out "$d" >/dev/null
      done
    elif [ -f "$dir/log.lammps" ]; then
      "${plot[@]}" "$dir/fields.txt" --out "$target" >/dev/null
    else    # a run of the engine alone: its roll figures
      "${plot[@]}" "$dir/fields.txt" --only flow,walls,rolls --out "$target" >/dev/null
    fi
  done < <(find "$run" -path "$run/crosscheck" -prune -o -name fields.txt -print | sort)
  find "$run" -maxdepth 1 -name '*.md' -exec cp {} "$keep/" \;
  if [ "$example" = inner-wall-material ]; then    # the two walls on one colour scale
    for engine in "" /edmd; do
      "${plot[@]}" "$run/acetal_taped$engine/fields.txt" --compare "$run/aluminium$engine/fields.txt" \
        --labels "acetal inner wall (0.62),aluminium inner wall (0.79)" --out "$keep" \
        --prefix "acetal-vs-aluminium${engine:+-edmd}" >/dev/null
    done
  fi
  "$here/scrub-paths.sh" "$keep"
  echo "keep-results: $example -> $keep ($(du -sh "$keep" | cut -f1))"
done
