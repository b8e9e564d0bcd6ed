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
# cpu-ray: the notes' ray caster, with hard shadows and with seeded soft ones.
"$pipediff" render --scene cornell --pipeline cpu-ray --size 384x384 -o images/readme-cpu-ray.png 2>/dev/null
"$pipediff" render --scene cornell --pipeline cpu-ray --shadows --size 384x384 \
  -o images/readme-cpu-ray-shadows.png 2>/dev/null
"$pipediff" render --scene cornell --pipeline cpu-ray --soft-shadows 64 --size 384x384 \
  -o images/readme-cpu-ray-soft.png 2>/dev/null
# A million triangles (1,058,112), shadowed, at 1920x1080, shown at half size.
"$pipediff" render --scene bunnies --pipeline cpu-ray --shadows --size 960x540 \
  -o images/readme-bunnies.png 2>/dev/null
# The side-by-side view of the main job.
out=$(mktemp -d)
"$pipediff" diff --scene cornell --a cpu-raster --b gl-shader --out "$out" >/dev/null 2>&1 || [ $? -eq 1 ]
cp "$out/composite.png" images/cornell-diff.png
"$pipediff" lesson near --out "$out/lesson" >/dev/null 2>&1
cp "$out/lesson/composite.png" images/readme-lesson-near.png
rm -rf "$out"
# The window, made by its scripted mode under Xvfb: the Cornell box orbited a little, the pixel
# that differs most pinned in the inspector (key G), with cpu-raster's trace.
view=${PIPEDIFF_VIEW:-build/pipediff-view}
script=$(mktemp)
printf 'orbit 40 12 2\nkey g\nscreenshot %s\n' "$PWD/images/readme-view.png" >"$script"
xvfb-run -a -s '-screen 0 1920x1080x24' "$view" --scene cornell --size 384x384 --window 1640x760 \
  --script "$script" --out "$(mktemp -d)" >/dev/null
rm -f "$script" images/readme-view.png.json
# The suite's HTML summary of the conformance cases (the two known failures' composites shown),
# in headless Chromium, filtered to the failures.
out=$(mktemp -d)
"$pipediff" suite tests/conformance/conformance.json --filter 'scenes.*' --filter 'wireframe.*' \
  --baseline tests/conformance/baseline.csv --out "$out" --html "$out/html" >/dev/null 2>&1
bash tests/suite/screenshot_html.sh "$out/html/index.html#outcome=Fail" images/readme-suite.png >/dev/null
convert images/readme-suite.png -crop 1200x480+0+0 +repage images/readme-suite.png
rm -rf "$out"
