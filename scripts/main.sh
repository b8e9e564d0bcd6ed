#!/usr/bin/env bash
# The main job on a fresh machine: set up, build, and show the lecture notes' CPU rasteriser
# against OpenGL's programmable pipeline on the Cornell box, side by side. Prints the figures
# and writes out/cornell/composite.png (and report.html beside it).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
# diff exits 1 when the pictures differ beyond the policy, as these do: that is the finding,
# not a failure of the job.
build/pipediff diff --scene cornell --a cpu-raster --b gl-shader --out out/cornell || [ $? -eq 1 ]
