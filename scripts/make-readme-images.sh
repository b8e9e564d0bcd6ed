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
