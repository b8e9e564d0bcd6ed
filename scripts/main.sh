#!/usr/bin/env bash
# The main job on a fresh machine: set up, build, and render the built-in Cornell box with the
# lecture notes' CPU rasteriser to out/cornell.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
mkdir -p out
build/pipediff render --scene cornell --pipeline cpu-raster --shading phong -o out/cornell.png
