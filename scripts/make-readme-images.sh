#!/usr/bin/env bash
# Renders the README's pipeline pictures into images/ with the project's own CLI (after
# scripts/build.sh). The golden images come from scripts/update-goldens.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
pipediff=${PIPEDIFF:-build/pipediff}
for pipeline in cpu-raster gl-shader gl-fixed; do
  "$pipediff" render --scene cornell --pipeline "$pipeline" --shading gouraud --size 384x384 \
    -o "images/readme-$pipeline.png" 2>/dev/null
done
# The side-by-side view of the main job.
out=$(mktemp -d)
"$pipediff" diff --scene cornell --a cpu-raster --b gl-shader --out "$out" >/dev/null 2>&1 || [ $? -eq 1 ]
cp "$out/composite.png" images/cornell-diff.png
rm -rf "$out"
