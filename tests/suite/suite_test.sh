#!/usr/bin/env bash
# pipediff suite, end to end: usage: suite_test.sh PIPEDIFF GROUP
# Groups: outcomes (every outcome, crash and hang isolation, exit codes), baseline (new, known and
# fixed failures), goldens (--update-goldens rewrites exactly the failing ones), reports (JUnit
# by python's xml parser, JSON, HTML in headless Chromium, --shard and --merge), manifest (bad
# manifests: one line, exit 2), example (the README's example: the GL 3.3 renderer of
# examples/). Goldens are made by `pipediff render`, a separate command; the reports are read
# with python3's json and xml.etree, independent of the code that writes them.
set -uo pipefail
pipediff=$1
group=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

pass() { echo "ok: $1"; }
fail() { failures=$((failures + 1)); echo "FAIL: $1"; }

# suite ARGS...: runs pipediff suite, $rc its exit code, $work/out and $work/err its output.
suite() {
  timeout 300 "$pipediff" suite "$@" >"$work/out" 2>"$work/err"
  rc=$?
}

expect_rc() {
  if [ "$rc" -eq "$2" ]; then pass "$1: exit $rc"; else
    fail "$1: exit $rc, expected $2: $(tail -n 5 "$work/out" "$work/err")"
  fi
}

expect_line() {  # NAME PATTERN FILE: a line of FILE matches the extended regex
  if grep -qE -- "$2" "$3"; then pass "$1"; else fail "$1: no line matches '$2' in $(cat "$3")"; fi
}

# outcome_of RESULTS.json CASE: the case's outcome, read with python's json module.
outcome_of() {
  python3 -c '
import json, sys
cases = {c["name"]: c for c in json.load(open(sys.argv[1]))["cases"]}
print(cases[sys.argv[2]]["outcome"] if sys.argv[2] in cases else "absent")' "$1" "$2"
}

expect_outcome() {  # RESULTS CASE OUTCOME
  local got
  got=$(outcome_of "$1" "$2")
  if [ "$got" = "$3" ]; then pass "$2: $3"; else fail "$2: $got, expected $3"; fi
}

# Goldens of the cornell box and the sphere, flat and Gouraud, 64x64, by `pipediff render`.
make_goldens() {
  mkdir -p "$work/goldens"
  for scene in cornell sphere; do
    for shading in flat gouraud; do
      "$pipediff" render --scene $scene --pipeline cpu-raster --shading $shading --size 64x64 \
        -o "$work/goldens/$scene.cpu-raster.golden.$shading.64x64.png" >/dev/null 2>&1
    done
  done
}

golden_manifest() {
  cat >"$work/goldens.json" <<'EOF'
{
  "policy": {"kind": "exact"},
  "groups": [
    {"name": "golden", "scenes": ["cornell", "sphere"], "a": "cpu-raster",
     "b": {"golden": "goldens/{case}.png"}, "shading": ["flat", "gouraud"], "sizes": "64x64"}
  ]
}
EOF
}

case "$group" in
outcomes)
  # One case of each outcome; the crash and the hang must not stop the others.
  "$pipediff" render --scene cornell --size 48x48 -o "$work/cornell.png" >/dev/null 2>&1
  cat >"$work/m.json" <<EOF
{
  "timeout": 60,
  "groups": [
    {"name": "o", "cases": [
      {"name": "pass", "scene": "cornell", "size": "48x48", "a": "cpu-raster",
       "b": {"golden": "cornell.png"}, "policy": {"kind": "exact"}},
      {"name": "fail", "scene": "cornell", "size": "48x48", "shading": "flat", "a": "cpu-raster",
       "b": {"golden": "cornell.png"}, "policy": {"kind": "exact"}},
      {"name": "warn", "scene": "cornell", "size": "48x48", "shading": "flat", "a": "cpu-raster",
       "b": {"golden": "cornell.png"}, "policy": {"kind": "exact"},
       "warn_policy": {"kind": "threshold", "tolerance": 255}},
      {"name": "unsupported", "scene": "cornell", "size": "48x48", "shading": "phong",
       "a": "cpu-raster", "b": "gl-fixed"},
      {"name": "crash", "scene": "cornell", "size": "48x48", "a": "cpu-raster", "b": "cpu-raster"},
      {"name": "hang", "scene": "cornell", "size": "48x48", "a": "cpu-raster",
       "b": {"command": "sleep 60; cp cornell.png {out}"}, "timeout": 2},
      {"name": "command-fails", "scene": "cornell", "size": "48x48", "a": "cpu-raster",
       "b": {"command": "echo no GPU for you >&2; exit 3 # {out}"}},
      {"name": "flake", "scene": "cornell", "size": "48x48", "a": "cpu-raster",
       "b": {"command": "if [ -e $work/once ]; then cp cornell.png {out}; else touch $work/once; exit 1; fi"}},
      {"name": "after", "scene": "sphere", "size": "48x48", "a": "cpu-raster", "b": "cpu-raster"}
    ]}
  ]
}
EOF
  PIPEDIFF_SUITE_CRASH='o.crash' suite "$work/m.json" -j 2 --json "$work/r.json" --out "$work/o"
  expect_rc "a run with new failures" 1
  expect_outcome "$work/r.json" o.pass Pass
  expect_outcome "$work/r.json" o.fail Fail
  expect_outcome "$work/r.json" o.warn QualityWarning
  expect_outcome "$work/r.json" o.unsupported NotSupported
  expect_outcome "$work/r.json" o.crash InternalError
  expect_outcome "$work/r.json" o.hang Timeout
  expect_outcome "$work/r.json" o.command-fails InternalError
  expect_outcome "$work/r.json" o.flake Flake
  expect_outcome "$work/r.json" o.after Pass
  expect_line "the crash names the signal" "InternalError +o.crash: the worker (died of signal|exited)" "$work/err"
  expect_line "the failing command's last words" "o.command-fails: .*status 3: no GPU for you" "$work/err"
  expect_line "the failure names the limit" "Fail +o.fail: exact: " "$work/err"
  expect_line "the summary counts outcomes" "^suite: 9 cases in .*2 Pass, 1 Fail, 1 NotSupported, 1 QualityWarning, 1 Flake, 2 InternalError, 1 Timeout" "$work/out"
  if [ -f "$work/o/cases/o.fail/composite.png" ] && [ ! -e "$work/o/cases/o.pass" ]; then
    pass "a failing case's folder, none for a passing one"
  else fail "case folders: $(ls "$work/o/cases")"; fi
  ;;

baseline)
  make_goldens
  golden_manifest
  # One golden wrong (Gouraud where flat was asked), one missing.
  cp "$work/goldens/sphere.cpu-raster.golden.gouraud.64x64.png" "$work/goldens/sphere.cpu-raster.golden.flat.64x64.png"
  rm "$work/goldens/cornell.cpu-raster.golden.gouraud.64x64.png"
  suite "$work/goldens.json" --out "$work/o" --json "$work/r.json"
  expect_rc "new failures" 1
  expect_line "a new failure is named" "^new failure: golden.sphere.cpu-raster.golden.flat.64x64 \(Fail\)" "$work/out"
  expect_line "a missing golden says what writes it" "golden.cornell.cpu-raster.golden.gouraud.64x64 \(Fail\): the golden .* does not exist: --update-goldens writes it" "$work/out"
  printf '# known\ngolden.sphere.cpu-raster.golden.flat.64x64,Fail\ngolden.cornell.cpu-raster.golden.gouraud.64x64,Fail\n' >"$work/known.csv"
  suite "$work/goldens.json" --out "$work/o" --baseline "$work/known.csv"
  expect_rc "known failures only" 0
  expect_line "a known failure is named" "^known failure: golden.sphere.cpu-raster.golden.flat.64x64" "$work/out"
  printf 'golden.sphere.cpu-raster.golden.flat.64x64,Fail\ngolden.cornell.cpu-raster.golden.gouraud.64x64,Fail\ngolden.cornell.cpu-raster.golden.flat.64x64,Fail\n' >"$work/stale.csv"
  suite "$work/goldens.json" --out "$work/o" --baseline "$work/stale.csv"
  expect_rc "a fixed case does not fail the run" 0
  expect_line "a fixed line" "^fixed: golden.cornell.cpu-raster.golden.flat.64x64 now gives Pass" "$work/out"
  printf 'golden.sphere.cpu-raster.golden.flat.64x64,Timeout\n' >"$work/other.csv"
  suite "$work/goldens.json" --out "$work/o" --baseline "$work/other.csv" --filter 'golden.sphere.*'
  expect_rc "a failure with another outcome than the baseline's is new" 1
  printf 'golden.sphere,Failed\n' >"$work/bad.csv"
  suite "$work/goldens.json" --out "$work/o" --baseline "$work/bad.csv"
  expect_rc "a malformed baseline" 2
  expect_line "names the file and line" "bad.csv:1: .*unknown outcome 'Failed'" "$work/err"
  ;;

goldens)
  make_goldens
  golden_manifest
  # Three failing goldens: one of other pixels, one missing, one of another size; one passing.
  cp "$work/goldens/sphere.cpu-raster.golden.gouraud.64x64.png" "$work/goldens/sphere.cpu-raster.golden.flat.64x64.png"
  rm "$work/goldens/cornell.cpu-raster.golden.gouraud.64x64.png"
  "$pipediff" render --scene cornell --pipeline cpu-raster --shading flat --size 32x32 \
    -o "$work/goldens/cornell.cpu-raster.golden.flat.64x64.png" >/dev/null 2>&1
  (cd "$work/goldens" && md5sum ./*.png | sort) >"$work/before"
  suite "$work/goldens.json" --out "$work/o" --update-goldens
  expect_rc "--update-goldens after writing them" 0
  updated=$(grep -c '^updated ' "$work/out")
  if [ "$updated" -eq 3 ]; then pass "three goldens updated"; else fail "$updated updated: $(cat "$work/out")"; fi
  expect_line "the changed golden with its figures" "^updated .*sphere.cpu-raster.golden.flat.64x64.png: exact: " "$work/out"
  expect_line "the missing golden" "^updated .*cornell.cpu-raster.golden.gouraud.64x64.png: it did not exist" "$work/out"
  expect_line "the golden of another size" "^updated .*cornell.cpu-raster.golden.flat.64x64.png: B is 32x32, A is 64x64" "$work/out"
  (cd "$work/goldens" && md5sum ./*.png | sort) >"$work/after"
  changed=$(diff "$work/before" "$work/after" | grep -c '^>')
  untouched=$(comm -12 "$work/before" "$work/after" | wc -l)
  if [ "$changed" -eq 3 ] && [ "$untouched" -eq 1 ]; then
    pass "exactly the failing goldens changed (3), the passing one is byte for byte the same"
  else fail "changed $changed, untouched $untouched"; fi
  # What it wrote is what render draws: the updated golden now matches an independent render.
  "$pipediff" render --scene sphere --pipeline cpu-raster --shading flat --size 64x64 -o "$work/sphere-flat.png" >/dev/null 2>&1
  if cmp -s "$work/sphere-flat.png" "$work/goldens/sphere.cpu-raster.golden.flat.64x64.png"; then
    pass "the new golden is what pipediff render draws"
  else fail "the new golden differs from pipediff render's picture"; fi
  suite "$work/goldens.json" --out "$work/o"
  expect_rc "the next run passes" 0
  ;;

reports)
  make_goldens
  golden_manifest
  cp "$work/goldens/sphere.cpu-raster.golden.gouraud.64x64.png" "$work/goldens/sphere.cpu-raster.golden.flat.64x64.png"
  cat >"$work/m.json" <<'EOF'
{"groups": [
  {"name": "pipes", "scenes": ["cornell", "sphere"], "a": "cpu-raster", "b": ["gl-shader", "gl-fixed"],
   "rules": "gl", "shading": ["flat", "phong"], "sizes": "64x64",
   "policy": {"tolerance": 1, "max_fraction": 0.01, "hard_fail": 3}},
  {"name": "golden", "scenes": ["cornell", "sphere"], "a": "cpu-raster",
   "b": {"golden": "goldens/{case}.png"}, "shading": "flat", "sizes": "64x64", "policy": {"kind": "exact"}}
]}
EOF
  cp -r "$work/goldens" "$work/goldens.bak"
  suite "$work/m.json" --out "$work/o" --junit "$work/junit.xml" --json "$work/r.json" --html "$work/html"
  expect_rc "a failing golden" 1
  if python3 "$here/check_junit.py" "$work/junit.xml" --tests 10 --failures 1 --errors 0 --skipped 2 --attachment-exists; then
    pass "JUnit: 10 tests, 1 failure, 2 skipped (gl-fixed Phong), the attachment exists"
  else fail "JUnit did not check"; fi
  if bash "$here/screenshot_html.sh" "$work/html/index.html" "$work/html.png"; then
    pass "the HTML summary renders in headless Chromium"
  else fail "the HTML screenshot"; fi
  # Two shards joined give the whole run's outcomes.
  suite "$work/m.json" --out "$work/s1" --shard 1/2 --json "$work/s1.json"
  suite "$work/m.json" --out "$work/s2" --shard 2/2 --json "$work/s2.json"
  suite --merge "$work/s1.json" "$work/s2.json" --json "$work/merged.json" --junit "$work/merged.xml"
  expect_rc "the merge of a failing run" 1
  if python3 - "$work/r.json" "$work/merged.json" "$work/s1.json" <<'EOF'; then
import json, sys
whole, merged, first = (json.load(open(f)) for f in sys.argv[1:])
outcomes = lambda r: sorted((c["name"], c["outcome"]) for c in r["cases"])
assert outcomes(whole) == outcomes(merged), (outcomes(whole), outcomes(merged))
assert len(first["cases"]) == 5, len(first["cases"])
EOF
    pass "shards 1/2 and 2/2 merged give the whole run's 10 outcomes"
  else fail "shard merge"; fi
  # On a terminal (script(1) gives it one): the live line with the count, the clock and the ETA.
  script -qec "$pipediff suite $work/m.json --out $work/t" /dev/null >"$work/tty" 2>&1
  expect_line "a live progress line on a terminal" $'\r.*suite: 10/10 cases, 1 failing, [0-9:]+ elapsed, ETA [0-9:]+' "$work/tty"
  suite "$work/m.json" --list --filter 'pipes.sphere.*' --filter '*.golden.*'
  if [ "$(wc -l <"$work/out")" -eq 6 ]; then pass "--list with two filters: 6 cases"; else fail "--list: $(cat "$work/out")"; fi
  ;;

manifest)
  bad() {  # NAME NEEDLE JSON
    printf '%s' "$3" >"$work/bad.json"
    suite "$work/bad.json" --out "$work/o"
    if [ "$rc" -eq 2 ] && [ "$(wc -l <"$work/err")" -eq 1 ] && grep -qF -- "$2" "$work/err"; then
      pass "$1: $(cat "$work/err")"
    else fail "$1: exit $rc: $(cat "$work/err")"; fi
  }
  bad "not JSON" "bad.json:1: not valid JSON" '{"groups": ['
  bad "no groups" "groups: a manifest needs" '{}'
  bad "an unknown key" "groups[0]: unknown key 'scene'" '{"groups": [{"name": "g", "scene": "cornell", "a": "cpu-raster", "b": "gl-shader"}]}'
  bad "an unknown pipeline" "groups[0].b: " '{"groups": [{"name": "g", "scenes": "cornell", "a": "cpu-raster", "b": "vulkan"}]}'
  bad "a bad policy" "groups[0].policy.kind: unknown policy" '{"groups": [{"name": "g", "scenes": "cornell", "a": "cpu-raster", "b": "gl-shader", "policy": {"kind": "fuzzy"}}]}'
  bad "a bad size" "groups[0].sizes: '64' is not WIDTHxHEIGHT" '{"groups": [{"name": "g", "scenes": "cornell", "a": "cpu-raster", "b": "gl-shader", "sizes": "64"}]}'
  bad "two cases of one name" "two cases are named 'g.cornell.cpu-raster.gl-shader'" '{"groups": [{"name": "g", "scenes": "cornell", "a": "cpu-raster", "b": ["gl-shader", "gl-shader"]}]}'
  bad "a command without {out}" "groups[0].b.command: must name {out}" '{"groups": [{"name": "g", "scenes": "cornell", "a": "cpu-raster", "b": {"command": "true"}}]}'
  suite "$work/none.json"
  if [ "$rc" -eq 2 ] && grep -qF "none.json" "$work/err"; then pass "a missing manifest"; else fail "a missing manifest: $rc $(cat "$work/err")"; fi
  ;;

example)
  # The README's suite example, as it gives it, from the repository's root: the example GL 3.3
  # renderer (examples/gl33-renderer, its folder the third argument) against cpu-raster.
  cd "$here/../.."
  PATH="$3:$PATH" suite examples/manifest.json --out "$work/suite" --junit "$work/suite/junit.xml" \
    --json "$work/suite/results.json" --html "$work/suite/html"
  expect_rc "examples/manifest.json" 0
  cases=$(python3 -c 'import json, sys; r = json.load(open(sys.argv[1])); print(len(r["cases"]), sum(c["outcome"] == "Pass" for c in r["cases"]))' "$work/suite/results.json")
  read -r total passing <<<"$cases"
  if [ "$total" -gt 0 ] && [ "$total" = "$passing" ]; then pass "every one of the $total cases passes"; else fail "$passing of $total pass"; fi
  if python3 "$here/check_junit.py" "$work/suite/junit.xml" --tests "$total" --failures 0 --errors 0 --skipped 0; then
    pass "JUnit: $total tests, none failing"
  else fail "JUnit"; fi
  if [ -s "$work/suite/html/index.html" ]; then pass "the HTML summary"; else fail "no HTML summary"; fi
  ;;

*)
  echo "unknown group $group"
  exit 2
  ;;
esac

if [ "$failures" -ne 0 ]; then
  echo "$failures checks failed"
  exit 1
fi
