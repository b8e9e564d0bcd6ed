#!/usr/bin/env bash
# End-to-end comparison of two 4K PNGs: `pipediff compare` against OpenImageIO's idiff and
# ImageMagick's compare on the same files, in one run; prints the median of 5 runs of each.
# usage: bench/compare_end_to_end.sh [build/pipediff]
set -euo pipefail
pipediff=${1:-build/pipediff}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$pipediff" render --scene cornell --pipeline cpu-raster --size 3840x2160 -o "$work/a.png" >/dev/null
"$pipediff" render --scene cornell --pipeline cpu-raster --shading gouraud --size 3840x2160 \
  -o "$work/b.png" >/dev/null

median_ms() {  # median_ms COMMAND...: runs it 5 times, prints the median wall time in ms
  local times=()
  for _ in 1 2 3 4 5; do
    local start=$EPOCHREALTIME
    "$@" >/dev/null 2>&1 || true  # the tools exit non-zero when the images differ
    local end=$EPOCHREALTIME
    times+=("$(echo "($end - $start) * 1000" | bc)")
  done
  printf '%s\n' "${times[@]}" | sort -n | sed -n 3p
}

printf '%-28s %10s\n' "tool (two 3840x2160 PNGs)" "median ms"
printf '%-28s %10.0f\n' "pipediff compare" "$(median_ms "$pipediff" compare "$work/a.png" "$work/b.png")"
printf '%-28s %10.0f\n' "idiff" "$(median_ms idiff "$work/a.png" "$work/b.png")"
printf '%-28s %10.0f\n' "ImageMagick compare -metric AE" \
  "$(median_ms compare -metric AE "$work/a.png" "$work/b.png" null:)"
