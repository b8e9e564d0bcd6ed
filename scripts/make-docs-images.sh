#!/usr/bin/env bash
# Makes the pictures and figures of docs/pipelines.md with `pipediff explain` (after
# scripts/build.sh): the Cornell box at 256x256, Phong (its own shading), then flat and
# textured and wireframe runs for the rules the Phong-lit, untextured box cannot show.
set -euo pipefail
cd "$(dirname "$0")/.."
pipediff=${PIPEDIFF:-build/pipediff}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$pipediff" explain --scene cornell --size 256x256 --out "$out/phong" 2>/dev/null
"$pipediff" explain --scene cornell --size 256x256 --shading flat --out "$out/flat" 2>/dev/null
"$pipediff" explain --scene cornell-textured --size 256x256 --shading flat --out "$out/textured" 2>/dev/null
"$pipediff" explain --scene sphere --size 256x256 --out "$out/sphere" 2>/dev/null
"$pipediff" explain --scene cornell --size 256x256 --shading flat --wireframe --out "$out/wireframe" 2>/dev/null
for run in phong flat textured sphere wireframe; do
  for picture in "$out/$run"/step-*.png; do
    case "$picture" in *-intersect.png) continue ;; esac  # cpu-ray's rule: no rasteriser pixel moves
    cp "$picture" "docs/images/$run-$(basename "$picture")"
  done
  cp "$out/$run/report.json" "docs/images/$run-report.json"
done
