#!/usr/bin/env bash
# Regenerates the golden images of tests/unit/golden_test.cpp with the project's own CLI.
# Run from the repository root after building (scripts/build.sh); review the pictures before
# committing them.
set -euo pipefail
pipediff=${PIPEDIFF:-build/pipediff}
for shading in flat gouraud phong; do
  "$pipediff" render --scene cornell --pipeline cpu-raster --rules notes --shading "$shading" \
    -o "images/cornell-$shading.png"
done
