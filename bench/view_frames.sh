#!/usr/bin/env bash
# Frame times of pipediff-view while it orbits, from its scripted mode's own statistics: each
# step of a drag changes the camera, and the time runs from that change to the updated picture
# (A drawn, B drawn, compared, shown). Median and 95th percentile of 120 steps (a full turn),
# the first frame left out. The window runs under Xvfb; GL is Mesa's llvmpipe.
# usage: bench/view_frames.sh [build/pipediff-view]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
view=${1:-$root/build/pipediff-view}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf 'orbit 720 0 120\nstats %s/stats.json\n' "$work" >"$work/orbit.txt"

run() {  # run LABEL VIEW-OPTIONS...
  local label=$1
  shift
  xvfb-run -a -s '-screen 0 1920x1080x24' "$view" "$@" --window 1920x1000 \
    --script "$work/orbit.txt" --out "$work/out" >/dev/null
  python3 - "$label" "$work/stats.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[2]))
print(f"{sys.argv[1]:<44} {s['median_ms']:8.1f} {s['p95_ms']:8.1f} {s['frames_per_second']:8.1f}"
      f" {s['median_a_ms']:8.1f} {s['median_b_ms']:8.1f} {s['median_compare_ms']:8.1f}")
PY
}

printf '%-44s %8s %8s %8s %8s %8s %8s\n' "orbit, cpu-raster (A) against gl-shader (B)" \
  "median" "p95" "fps" "A" "B" "compare"
run "cornell 512x512 (ms)" --scene cornell --size 512x512
run "bunny 1280x720 (ms)" --scene "$root/third_party/models/bunny-58k.obj" --size 1280x720
