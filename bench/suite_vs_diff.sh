#!/usr/bin/env bash
# N cases through one `pipediff suite` run against the same N cases as N separate `pipediff diff`
# calls, side by side in one run: what persistent renderers in worker processes save. The cases:
# cornell, cornell-textured, sphere and the 58,784-triangle bunny, flat, Gouraud and Phong,
# cpu-raster against gl-shader under the gl rules, 320x240. The suite writes a case's folder only
# when it does not pass; each diff writes its seven files, so the suite is run a second time with
# a policy that fails every case (every folder written) to show that part too. Medians of 3.
# usage: bench/suite_vs_diff.sh [build/pipediff]
set -euo pipefail
pipediff=$(realpath "${1:-build/pipediff}")
here=$(cd "$(dirname "$0")/.." && pwd)
bunny="$here/third_party/models/bunny-58k.obj"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scenes=(cornell cornell-textured sphere "$bunny")
shadings=(flat gouraud phong)
cat >"$work/m.json" <<JSON
{"groups": [{"name": "bench", "scenes": ["cornell", "cornell-textured", "sphere", "$bunny"],
  "a": "cpu-raster", "b": "gl-shader", "rules": "gl", "shading": ["flat", "gouraud", "phong"],
  "sizes": "320x240", "policy": {"tolerance": 1, "max_fraction": 1}}]}
JSON
sed 's/"max_fraction": 1}/"kind": "exact", "max_fraction": 0}/; s/"tolerance": 1, //' "$work/m.json" >"$work/all-fail.json"
cases=$((${#scenes[@]} * ${#shadings[@]}))

seconds() {  # seconds COMMAND...: wall time of one run
  local start=$EPOCHREALTIME
  "$@" >/dev/null 2>&1 || true
  echo "$EPOCHREALTIME - $start" | bc
}
diffs() {
  for scene in "${scenes[@]}"; do
    for shading in "${shadings[@]}"; do
      "$pipediff" diff --scene "$scene" --a cpu-raster --b gl-shader --rules gl --shading "$shading" \
        --size 320x240 --out "$work/diff" || true
    done
  done
}
median() { printf '%s\n' "$@" | sort -n | sed -n 2p; }

d=() s1=() s2=() f1=()
for _ in 1 2 3; do
  d+=("$(seconds diffs)")
  s1+=("$(seconds "$pipediff" suite "$work/m.json" -j 1 --out "$work/s")")
  s2+=("$(seconds "$pipediff" suite "$work/m.json" -j 2 --out "$work/s")")
  f1+=("$(seconds "$pipediff" suite "$work/all-fail.json" -j 1 --no-rerun --out "$work/f")")
done
md=$(median "${d[@]}") ms1=$(median "${s1[@]}") ms2=$(median "${s2[@]}") mf1=$(median "${f1[@]}")
printf '%d cases (median of 3)                          seconds   ratio\n' "$cases"
printf '%-46s %7.2f   1.00\n' "$cases x pipediff diff (7 files each)" "$md"
printf '%-46s %7.2f   %.2f\n' "pipediff suite -j 1 (passing: no files)" "$ms1" "$(echo "$md / $ms1" | bc -l)"
printf '%-46s %7.2f   %.2f\n' "pipediff suite -j 1, every case failing (7 files)" "$mf1" "$(echo "$md / $mf1" | bc -l)"
printf '%-46s %7.2f   %.2f\n' "pipediff suite -j 2 (passing)" "$ms2" "$(echo "$md / $ms2" | bc -l)"
