#!/usr/bin/env bash
# N cases through one `pipediff suite` run against the same N cases as N separate `pipediff diff`
# calls, side by side in one run: what persistent renderers in worker processes save. The cases:
# cornell, cornell-textured, sphere and the 58,784-triangle bunny, flat, Gouraud and Phong,
# cpu-raster against gl-shader under the gl rules, 320x240. The suite writes a case's folder only
# when it does not pass, and each diff writes its seven files; so the same 12 are run again with
# A under the notes' rules and an exact policy, where every case fails and writes its folder
# (diff: --a-rules notes). Medians of 3.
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
sed 's/"a": "cpu-raster"/"a": {"pipeline": "cpu-raster", "rules": "notes"}/; s/"policy": {[^}]*}/"policy": {"kind": "exact"}/' \
  "$work/m.json" >"$work/all-fail.json"
cases=$((${#scenes[@]} * ${#shadings[@]}))

seconds() {  # seconds COMMAND...: wall time of one run
  local start=$EPOCHREALTIME
  "$@" >/dev/null 2>&1 || true
  echo "$EPOCHREALTIME - $start" | bc
}
diffs() {  # diffs [OPTION...]: the 12 cases, one pipediff diff each
  for scene in "${scenes[@]}"; do
    for shading in "${shadings[@]}"; do
      "$pipediff" diff --scene "$scene" --a cpu-raster --b gl-shader --rules gl --shading "$shading" \
        --size 320x240 --out "$work/diff" "$@" || true
    done
  done
}
median() { printf '%s\n' "$@" | sort -n | sed -n 2p; }

d=() s1=() s2=() fd=() f1=()
for _ in 1 2 3; do
  d+=("$(seconds diffs)")
  s1+=("$(seconds "$pipediff" suite "$work/m.json" -j 1 --out "$work/s")")
  s2+=("$(seconds "$pipediff" suite "$work/m.json" -j 2 --out "$work/s")")
  fd+=("$(seconds diffs --a-rules notes --policy exact)")
  f1+=("$(seconds "$pipediff" suite "$work/all-fail.json" -j 1 --no-rerun --out "$work/f")")
done
failing=$(ls "$work/f/cases" | wc -l)
md=$(median "${d[@]}") ms1=$(median "${s1[@]}") ms2=$(median "${s2[@]}")
mfd=$(median "${fd[@]}") mf1=$(median "${f1[@]}")
ratio() { printf '%.2f' "$(echo "$1 / $2" | bc -l)"; }
printf '%d cases, median of 3                          seconds   diffs / this\n' "$cases"
printf '%-48s %7.2f\n' "$cases x pipediff diff" "$md"
printf '%-48s %7.2f   %s\n' "pipediff suite -j 1 (all pass: no folders)" "$ms1" "$(ratio "$md" "$ms1")"
printf '%-48s %7.2f   %s\n' "pipediff suite -j 2 (all pass)" "$ms2" "$(ratio "$md" "$ms2")"
printf '%-48s %7.2f\n' "$cases x pipediff diff --a-rules notes" "$mfd"
printf '%-48s %7.2f   %s\n' "pipediff suite -j 1 ($failing fail: a folder each)" "$mf1" "$(ratio "$mfd" "$mf1")"
