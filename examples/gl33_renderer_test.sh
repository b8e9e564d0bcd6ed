#!/usr/bin/env bash
# The example GL 3.3 renderer end to end, without the suite: usage: gl33_renderer_test.sh PIPEDIFF
# GL33_RENDERER. Exports the Cornell box at 160x120 under GL's rules in each shading mode, draws
# it with gl33-renderer, holds the picture to cpu-raster's under examples/manifest.json's policy
# (pipediff compare), and decodes the id image with ImageMagick and python3: every id a triangle
# of the box or the background, one colour an id under flat shading. Each check prints one line;
# the script fails if any does.
set -uo pipefail
pipediff=$1
renderer=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
checks=0

pass() { checks=$((checks + 1)); echo "ok: $1"; }
fail() { checks=$((checks + 1)); failures=$((failures + 1)); echo "FAIL: $1"; }

# The manifest's policy, as pipediff compare's options.
policy=$(python3 -c '
import json, sys
p = json.load(open(sys.argv[1]))["policy"]
print("--policy %s --tolerance %d --max-fraction %r --hard-fail %d" % (p["kind"], p["tolerance"], p["max_fraction"], p["hard_fail"]))
' "$here/manifest.json")

for shading in flat gouraud phong; do
  case=cornell-$shading
  if ! "$pipediff" export --scene cornell --rules gl --size 160x120 --shading "$shading" \
    -o "$work/$case.json" >/dev/null 2>"$work/err"; then
    fail "$case: export: $(cat "$work/err")"
    continue
  fi
  if ! "$renderer" "$work/$case.json" "$work/$case.png" "$work/$case-ids.png" 2>"$work/err"; then
    fail "$case: gl33-renderer: $(cat "$work/err")"
    continue
  fi
  "$pipediff" render --scene cornell --pipeline cpu-raster --rules gl --size 160x120 \
    --shading "$shading" -o "$work/$case-cpu.png" >/dev/null 2>&1
  # shellcheck disable=SC2086  # the policy is several words
  "$pipediff" compare "$work/$case-cpu.png" "$work/$case.png" $policy --json "$work/$case-compare.json" >/dev/null
  rc=$?
  figures=$(python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
print("max_abs %d, %d pixels differ" % (d["max_abs"], d["pixels_differing"]))
' "$work/$case-compare.json" 2>&1)
  if [ "$rc" -eq 0 ]; then pass "$case against cpu-raster ($policy): $figures"; else fail "$case against cpu-raster ($policy): exit $rc, $figures"; fi

  # The id image: RGBA bytes from ImageMagick, read by python3 (no PIL here).
  convert "$work/$case-ids.png" -depth 8 rgba:"$work/ids.rgba" &&
    convert "$work/$case.png" -depth 8 rgba:"$work/colour.rgba"
  if python3 - "$work/ids.rgba" "$work/colour.rgba" "$work/$case.json" "$shading" >"$work/py" 2>&1 <<'PY'
import json, sys
ids, colour = open(sys.argv[1], "rb").read(), open(sys.argv[2], "rb").read()
export = json.load(open(sys.argv[3]))
w, h, count = export["width"], export["height"], export["primitive_ids"]["count"]
assert len(ids) == w * h * 4 == len(colour), (len(ids), w * h * 4)
colours_of = {}
for i in range(w * h):
    r, g, b, a = ids[4 * i:4 * i + 4]
    assert a == 255, ("alpha", i, a)
    id = r + 256 * g + 65536 * b
    if (r, g, b) == (255, 255, 255):
        continue  # background
    assert id < count, ("id past the export's count", id, count)
    colours_of.setdefault(id, set()).add(colour[4 * i:4 * i + 3])
assert len(colours_of) >= 20, ("too few triangles seen", sorted(colours_of))
if sys.argv[4] == "flat":
    mixed = {id: c for id, c in colours_of.items() if len(c) > 1}
    assert not mixed, ("a flat triangle of several colours", mixed)
print("%d triangles of %d seen" % (len(colours_of), count))
PY
  then pass "$case: the id image decodes: $(cat "$work/py")"; else fail "$case: the id image: $(tail -1 "$work/py")"; fi
done

# Errors: exit 2 with one line; an export nested 100,000 deep among them.
python3 -c 'import sys; open(sys.argv[1], "w").write("{\"format\": \"pipediff-export 1\", \"x\": " + "[" * 100000 + "]" * 100000 + "}")' "$work/deep.json"
for bad in "$work/missing.json" "$here/manifest.json" "$work/deep.json"; do
  "$renderer" "$bad" "$work/x.png" >/dev/null 2>"$work/err"
  rc=$?
  if [ "$rc" -eq 2 ] && [ "$(wc -l <"$work/err")" -eq 1 ] && [ ! -e "$work/x.png" ]; then
    pass "$(basename "$bad"): exit 2: $(cat "$work/err")"
  else
    fail "$(basename "$bad"): exit $rc: $(cat "$work/err")"
  fi
done

echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
