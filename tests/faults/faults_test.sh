#!/usr/bin/env bash
# Faults rather than malformed bytes: usage: faults_test.sh PIPEDIFF GROUP
# Groups:
#   outputs  a device node, a FIFO, a symbolic link and /proc/self/fd/1 as outputs: written through,
#            never replaced (the device nodes and FIFOs are made here, never the machine's own /dev)
#   inputs   a FIFO, a device node, a link loop as every kind of input: refused at once, one line
#   json     JSON nested deeper than the limit in a manifest, a shard, a scene: one line, exit 2
#   crowd    two suites into one --out: the second refused naming the first's pid, or --wait
#   signals  kill -9, SIGHUP, SIGTERM and SIGINT of a suite mid-run, and a normal end: nothing of
#            the run survives in the process table; reports of an earlier run do not survive
#   merge    --merge refuses a missing shard, another manifest's shard, another policy's
#   caps     a command printing a megabyte on one line: messages capped, the whole in its log; a
#            manifest of a billion cases refused before any is made
#   paths    report paths on a read-only file system checked before any case; a full disk is exit
#            2 naming the path (tmpfs mounts made here: the test runs as root, as CI does)
# Each check prints one line; the script fails if any does. Reports are read with python3's json.
set -uo pipefail
pipediff=$(realpath "$1")
group=$2
work=$(mktemp -d)
mounts=()
cleanup() {
  for m in "${mounts[@]}"; do umount "$m" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
failures=0
as_user=()  # a command that runs pipediff as another user (setpriv), where a test needs one
cd "$work" || exit 1

pass() { echo "ok: $1"; }
fail() { failures=$((failures + 1)); echo "FAIL: $1"; }

# run ARGS...: pipediff with a time limit (a hang fails), $rc, $work/out, $work/err.
run() {
  timeout 120 "$pipediff" "$@" >"$work/out" 2>"$work/err"
  rc=$?
}

# expect_refusal NAME NEEDLE ARGS...: exit 2 within 10 s, one line on stderr, naming NEEDLE.
expect_refusal() {
  local name=$1 needle=$2
  shift 2
  timeout 10 "${as_user[@]}" "$pipediff" "$@" >"$work/out" 2>"$work/err"
  rc=$?
  local lines
  lines=$(grep -vc ': note: ' "$work/err")
  if [ "$rc" -eq 124 ]; then
    fail "$name: still running after 10 s"
  elif [ "$rc" -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -qF -- "$needle" "$work/err"; then
    fail "$name: exit $rc, $lines lines, expected 2 and one naming '$needle': $(head -c 400 "$work/err")"
  else
    pass "$name: $(grep -v ': note: ' "$work/err")"
  fi
}

# A token no other process on the machine carries: the commands of this test sleep for it.
token=$((7000 + RANDOM % 2000))$$
# survivors: every process whose command line holds the token or is one of this run's workers.
survivors() {
  ps -eo pid=,ppid=,args= | grep -E "sleep (1|2|3)$token|suite --worker $work" | grep -v grep
}
# expect_nothing_survives NAME: no process of the run is left (given a moment to go).
expect_nothing_survives() {
  local left=""
  for _ in 1 2 3 4 5 6 7 8 9 10; do
    left=$(survivors)
    [ -z "$left" ] && break
    sleep 0.3
  done
  if [ -z "$left" ]; then pass "$1: nothing of the run is left in the process table"; else
    fail "$1: still running: $left"
  fi
}

make_png() { "$pipediff" render --scene cornell --size 48x48 -o "$1" >/dev/null 2>&1; }

# A manifest of outside-renderer cases: each copies a picture after sleeping $2 seconds, leaving a
# background job and a setsid daemon behind, as careless renderers do.
leaving_manifest() {  # FILE SECONDS CASES
  local cases="" i
  for ((i = 0; i < $3; i++)); do
    cases+="${cases:+,}{\"name\": \"c$i\", \"scene\": \"cornell\", \"size\": \"48x48\", \"a\": \"cpu-raster\",
      \"b\": {\"command\": \"sleep 1$token & setsid sleep 2$token & sleep $2; cp $work/cornell48.png {out}\", \"name\": \"leaver\"}}"
  done
  cat >"$1" <<EOF
{"timeout": 120, "policy": {"kind": "exact"}, "groups": [{"name": "cmd", "cases": [$cases]}]}
EOF
}

case "$group" in
outputs)
  make_png "$work/cornell48.png"
  # A device node made here: /dev/full's numbers (1, 7). Written in place: ENOSPC, exit 2, and
  # the node is still a character device (a rename would have made it a regular file).
  mknod "$work/full" c 1 7 || fail "mknod: cannot make a device node (the test needs root)"
  mknod "$work/null" c 1 3 || fail "mknod: cannot make a device node (the test needs root)"
  expect_refusal "render -o a full device" "full: cannot write it: the disk is full (No space left on device)" \
    render --scene cornell --size 32x32 -o "$work/full"
  cat >"$work/m.json" <<EOF
{"policy": {"kind": "exact"}, "groups": [{"name": "g", "scenes": "cornell", "sizes": "32x32", "a": "cpu-raster", "b": "cpu-raster"}]}
EOF
  expect_refusal "suite --junit a full device" "full: cannot write it: the disk is full" \
    suite "$work/m.json" --out "$work/o" --junit "$work/full"
  run suite "$work/m.json" --out "$work/o" --json "$work/null" --junit "$work/null"
  [ "$rc" -eq 0 ] && pass "suite --json and --junit into a device node: exit 0" || fail "suite into a null device: exit $rc $(cat "$work/err")"
  for node in full null; do
    if [ -c "$work/$node" ]; then pass "$node is still a character device"; else fail "$node was replaced: $(ls -l "$work/$node")"; fi
  done
  # A FIFO with a reader: the bytes arrive through it, and it stays a FIFO.
  mkfifo "$work/out.fifo"
  timeout 30 cat "$work/out.fifo" >"$work/from-fifo.png" &
  reader=$!
  # Until cat has opened its end: before, a write is refused (nothing reads) and opens nothing.
  for _ in $(seq 100); do
    run render --scene cornell --size 48x48 -o "$work/out.fifo"
    [ "$rc" -eq 2 ] && grep -q "nothing reads" "$work/err" || break
    sleep 0.1
  done
  wait $reader
  if [ "$rc" -eq 0 ] && [ -p "$work/out.fifo" ] && cmp -s "$work/from-fifo.png" "$work/cornell48.png"; then
    pass "render -o FIFO: the PNG came through the FIFO, which is still a FIFO"
  else fail "render -o FIFO: exit $rc $(cat "$work/err")"; fi
  expect_refusal "render -o a FIFO nobody reads" "is a FIFO that nothing reads" \
    render --scene cornell --size 32x32 -o "$work/out.fifo"
  # Symbolic links: the target is written, the link kept (render, export, suite's reports).
  mkdir "$work/real"
  ln -s real/x.png "$work/link.png"
  ln -s real/scene.json "$work/link.json"
  ln -s real/junit.xml "$work/junit-link.xml"
  run render --scene cornell --size 48x48 -o "$work/link.png"
  if [ "$rc" -eq 0 ] && [ -L "$work/link.png" ] && cmp -s "$work/real/x.png" "$work/cornell48.png"; then
    pass "render -o LINK writes its target and keeps the link"; else fail "render -o LINK: exit $rc $(ls -l "$work/link.png" "$work/real")"; fi
  run export --scene cornell --size 48x48 -o "$work/link.json"
  if [ "$rc" -eq 0 ] && [ -L "$work/link.json" ] && python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$work/real/scene.json"; then
    pass "export -o LINK writes its target and keeps the link"; else fail "export -o LINK: exit $rc"; fi
  run suite "$work/m.json" --out "$work/o" --junit "$work/junit-link.xml"
  if [ "$rc" -eq 0 ] && [ -L "$work/junit-link.xml" ] && grep -q "<testsuites" "$work/real/junit.xml"; then
    pass "suite --junit LINK writes its target and keeps the link"; else fail "suite --junit LINK: exit $rc"; fi
  # /proc/self/fd/1 is standard output: the PNG alone goes there, no "wrote" line in it.
  timeout 60 "$pipediff" render --scene cornell --size 48x48 -o /proc/self/fd/1 >"$work/fd1.png" 2>"$work/err"
  rc=$?
  if [ "$rc" -eq 0 ] && cmp -s "$work/fd1.png" "$work/cornell48.png"; then
    pass "render -o /proc/self/fd/1: the PNG alone on standard output"; else fail "render -o /proc/self/fd/1: exit $rc, $(wc -c <"$work/fd1.png") bytes"; fi
  timeout 60 "$pipediff" suite "$work/m.json" --out "$work/o" --json - >"$work/json" 2>"$work/err"
  rc=$?
  if [ "$rc" -eq 0 ] && python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["counts"]["Pass"] == 1' "$work/json" &&
    grep -q "^result: pass" "$work/err"; then
    pass "suite --json -: the JSON alone on standard output, the summary on stderr"; else fail "suite --json -: exit $rc $(head -c 300 "$work/json")"; fi
  ;;

inputs)
  make_png "$work/cornell48.png"
  mkfifo "$work/f.obj" "$work/f.mtl" "$work/f.ppm" "$work/f.json" "$work/f.png" "$work/f.csv"
  expect_refusal "a FIFO as the model" "f.obj: is a FIFO (named pipe), not an OBJ file" \
    render --scene "$work/f.obj" -o "$work/x.png"
  printf 'mtllib f.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$work/with-mtl.obj"
  run render --scene "$work/with-mtl.obj" --size 32x32 -o "$work/x.png"
  if [ "$rc" -le 2 ] && grep -q "f.mtl: is a FIFO (named pipe), not an MTL file" "$work/err"; then
    pass "a FIFO as the MTL: $(grep f.mtl "$work/err")"; else fail "a FIFO as the MTL: exit $rc $(cat "$work/err")"; fi
  printf 'newmtl m\nKd 1 1 1\nmap_Kd f.ppm\n' >"$work/tex.mtl"
  printf 'mtllib tex.mtl\nusemtl m\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n' >"$work/tex.obj"
  run render --scene "$work/tex.obj" --size 32x32 -o "$work/x.png"
  if [ "$rc" -le 2 ] && grep -q "f.ppm: is a FIFO (named pipe), not an image" "$work/err"; then
    pass "a FIFO as a texture: $(grep f.ppm "$work/err")"; else fail "a FIFO as a texture: exit $rc $(cat "$work/err")"; fi
  # A device node made here, /dev/zero's numbers (1, 5), as a texture: what it is, not "empty".
  mknod "$work/zero.ppm" c 1 5 || fail "mknod: cannot make a device node (the test needs root)"
  sed 's/f.ppm/zero.ppm/' "$work/tex.mtl" >"$work/zero.mtl"
  sed 's/tex.mtl/zero.mtl/' "$work/tex.obj" >"$work/zero.obj"
  run render --scene "$work/zero.obj" --size 32x32 -o "$work/x.png"
  if grep -q "zero.ppm: is a character device, not an image" "$work/err"; then
    pass "a device node as a texture: $(grep zero.ppm "$work/err")"; else fail "a device as a texture: exit $rc $(cat "$work/err")"; fi
  expect_refusal "a FIFO as the scene file" "f.json: is a FIFO (named pipe), not a scene file" \
    render --scene "$work/f.json" -o "$work/x.png"
  expect_refusal "a FIFO as the manifest" "f.json: is a FIFO (named pipe), not a manifest" \
    suite "$work/f.json" --out "$work/o"
  expect_refusal "a FIFO as an image to compare" "f.png: is a FIFO (named pipe), not an image" \
    compare "$work/f.png" "$work/cornell48.png"
  echo '{"groups": [{"name": "g", "scenes": "cornell", "sizes": "32x32", "a": "cpu-raster", "b": "cpu-raster"}]}' >"$work/m.json"
  expect_refusal "a FIFO as the baseline" "f.csv: is a FIFO (named pipe), not a baseline" \
    suite "$work/m.json" --out "$work/o" --baseline "$work/f.csv"
  expect_refusal "a FIFO as a shard" "f.json: is a FIFO (named pipe), not a suite's JSON results" \
    suite --merge "$work/f.json"
  ln -s loop-b.obj "$work/loop-a.obj"
  ln -s loop-a.obj "$work/loop-b.obj"
  expect_refusal "a symbolic link loop" "loop-a.obj: is a symbolic link loop" \
    render --scene "$work/loop-a.obj" -o "$work/x.png"
  # 16385 pixels wide: too large, said as such (not "absurd", not "corrupt").
  python3 -c 'import sys; sys.stdout.buffer.write(b"P6\n16385 1\n255\n" + bytes(16385 * 3))' >"$work/wide.ppm"
  expect_refusal "a 16385-pixel image" "wide.ppm:2: the image is 16385x1 pixels; pipediff reads images of at most 16384 pixels a side" \
    compare "$work/wide.ppm" "$work/wide.ppm"
  expect_refusal "--size 64x" "--size: '64x' is not WIDTHxHEIGHT" render --scene cornell --size 64x -o "$work/x.png"
  ;;

json)
  python3 -c '
import sys
d = 70000
open(sys.argv[1], "w").write("{\"policy\": " + "{\"kind\": " * d + "1" + "}" * d + ", \"groups\": []}")
' "$work/deep.json"
  expect_refusal "a manifest's policy 70,000 deep" "deep.json:1: nested deeper than 64 levels at policy.kind.kind" \
    suite "$work/deep.json" --list
  python3 -c '
import json, sys
d = 70000
text = json.dumps({"version": "pipediff 0.1", "manifest": "m.json", "seconds": 1, "cases": [0]})
open(sys.argv[1], "w").write(text[:-2] + "[" * d + "]" * d + "]}")
' "$work/deep-shard.json"
  expect_refusal "a shard's case 70,000 deep" "deep-shard.json:1: nested deeper than 64 levels at cases[0]" \
    suite --merge "$work/deep-shard.json"
  # A wrongly typed value is quoted short, however large it is.
  python3 -c '
import json, sys
text = json.dumps({"version": "pipediff 0.1", "manifest": "m.json", "seconds": 1, "cases": [[1] * 100000]})
open(sys.argv[1], "w").write(text)
' "$work/wide-shard.json"
  expect_refusal "a shard's case a huge array" "cases[0]: expected an object, got [1,1,1" \
    suite --merge "$work/wide-shard.json"
  size=$(wc -c <"$work/err")
  [ "$size" -lt 300 ] && pass "its message is $size bytes" || fail "its message is $size bytes"
  python3 -c '
import sys
d = 1000000
open(sys.argv[1], "w").write("{\"models\": " + "[" * d + "]" * d + "}")
' "$work/deep-scene.json"
  expect_refusal "a scene 1,000,000 deep" "deep-scene.json:1: nested deeper than 64 levels at models[0]" \
    render --scene "$work/deep-scene.json" -o "$work/x.png"
  ;;

crowd)
  make_png "$work/cornell48.png"
  leaving_manifest "$work/m.json" 1 10
  "$pipediff" suite "$work/m.json" -j 2 --out "$work/o" --json "$work/first.json" >"$work/first.out" 2>&1 &
  first=$!
  # Until the first run holds the folder: its pid in the lock file.
  for _ in $(seq 100); do [ "$(cat "$work/o/.pipediff-suite.lock" 2>/dev/null)" = "$first" ] && break; sleep 0.1; done
  expect_refusal "a second suite into the same --out" "is in use by another suite run (pid $first)" \
    suite "$work/m.json" -j 2 --out "$work/o" --json "$work/second.json"
  timeout 120 "$pipediff" suite "$work/m.json" -j 2 --out "$work/o" --wait --json "$work/third.json" >"$work/third.out" 2>&1
  third_rc=$?
  wait $first
  first_rc=$?
  for run in first third; do
    rc_var=${run}_rc
    if [ "${!rc_var}" -eq 0 ] && python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["counts"]["Pass"] == 10' "$work/$run.json"; then
      pass "the $run run: 10 of 10 cases pass"; else fail "the $run run: exit ${!rc_var}: $(tail -5 "$work/$run.out")"; fi
  done
  grep -q "waiting for the suite run (pid $first)" "$work/third.out" && pass "--wait says whom it waits for" || fail "--wait: $(head -3 "$work/third.out")"
  expect_nothing_survives "after two runs into one folder"
  ;;

signals)
  make_png "$work/cornell48.png"
  leaving_manifest "$work/m.json" 30 4
  # A normal end: the commands' background jobs and setsid daemons do not outlive their cases.
  leaving_manifest "$work/quick.json" 0 2
  run suite "$work/quick.json" -j 2 --out "$work/q"
  [ "$rc" -eq 0 ] && pass "a normal run passes" || fail "a normal run: exit $rc $(cat "$work/err")"
  expect_nothing_survives "after a normal end"
  for signal in KILL HUP TERM INT; do
    # Reports of an earlier run, which a killed run must not leave looking complete.
    echo '{"stale": true}' >"$work/results.json"
    echo '<stale/>' >"$work/junit.xml"
    "$pipediff" suite "$work/m.json" -j 2 --out "$work/o" --json "$work/results.json" \
      --junit "$work/junit.xml" >"$work/run.out" 2>"$work/run.err" &
    suite=$!
    # Until both workers have their commands running.
    for _ in $(seq 50); do [ "$(survivors | grep -c "sleep 2$token")" -ge 2 ] && break; sleep 0.2; done
    [ "$(survivors | grep -c "sleep 2$token")" -ge 2 ] || fail "SIG$signal: the commands never started"
    kill -"$signal" "$suite"
    wait "$suite"
    rc=$?
    expected=$((128 + $(kill -l "$signal")))
    [ "$rc" -eq "$expected" ] && pass "SIG$signal: exit $rc" || fail "SIG$signal: exit $rc, expected $expected"
    if [ "$signal" != KILL ]; then
      grep -q "pipediff: suite: ended by SIG$signal before its cases finished" "$work/run.err" &&
        pass "SIG$signal: says so" || fail "SIG$signal: said $(cat "$work/run.err")"
      [ ! -e "$work/o/.work" ] && [ -z "$(ls "$work/o/cases" 2>/dev/null | grep tmp-)" ] &&
        pass "SIG$signal: no .work or staging folder left" || fail "SIG$signal: left $(ls -a "$work/o" "$work/o/cases")"
    fi
    # What kill -9 left (.work) is removed by the next run, which says so.
    if [ "$signal" = HUP ]; then
      grep -q "note: removed what an interrupted run left in $work/o: its .work folder" "$work/run.err" &&
        pass "the run after kill -9 removes what it left: $(grep removed "$work/run.err")" ||
        fail "the run after kill -9: $(cat "$work/run.err")"
    fi
    [ ! -e "$work/results.json" ] && [ ! -e "$work/junit.xml" ] &&
      pass "SIG$signal: the earlier run's reports are gone" || fail "SIG$signal: stale reports left"
    expect_nothing_survives "SIG$signal"
  done
  ;;

merge)
  cat >"$work/m.json" <<EOF
{"policy": {"kind": "exact"}, "groups": [{"name": "g", "scenes": ["cornell", "sphere"], "sizes": ["16x16", "24x24"], "a": "cpu-raster", "b": "cpu-raster"}]}
EOF
  sed 's/"exact"/"threshold", "tolerance": 3/' "$work/m.json" >"$work/other-policy.json"
  sed 's/16x16/20x20/' "$work/m.json" >"$work/other-cases.json"
  for k in 1 2 3; do
    run suite "$work/m.json" --shard $k/3 --out "$work/o$k" --json "$work/s$k.json"
    [ "$rc" -eq 0 ] || fail "shard $k/3: exit $rc"
  done
  run suite "$work/other-policy.json" --shard 2/3 --out "$work/op" --json "$work/policy2.json"
  run suite "$work/other-cases.json" --shard 2/3 --out "$work/oc" --json "$work/cases2.json"
  run suite --merge "$work/s1.json" "$work/s2.json" "$work/s3.json" --json "$work/all.json"
  if [ "$rc" -eq 0 ] && python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["counts"]["Pass"] == 4' "$work/all.json"; then
    pass "three shards of one run merge: 4 cases"; else fail "merging 3 shards: exit $rc $(cat "$work/err")"; fi
  expect_refusal "a missing shard" "shard 2/3 is missing" suite --merge "$work/s1.json" "$work/s3.json"
  expect_refusal "another manifest's shard" "policy2.json" suite --merge "$work/s1.json" "$work/policy2.json" "$work/s3.json"
  grep -q "judged its cases by other policies" "$work/err" && pass "... named as another policy" || fail "another policy: $(cat "$work/err")"
  expect_refusal "another manifest's cases" "cases2.json (shard 2/3) drew other cases" suite --merge "$work/s1.json" "$work/cases2.json" "$work/s3.json"
  # More shards than cases: an empty shard is a pass, and merges.
  for k in $(seq 6); do run suite "$work/m.json" --shard $k/6 --out "$work/e$k" --json "$work/e$k.json"; done
  [ "$rc" -eq 0 ] && grep -q "shard 6/6 holds none of the 4 cases" "$work/err" && pass "an empty shard: exit 0, said" || fail "an empty shard: exit $rc $(cat "$work/err")"
  run suite --merge "$work"/e?.json
  [ "$rc" -eq 0 ] && grep -q "^suite: 4 cases" "$work/out" && pass "six shards, two empty, merge" || fail "six shards: exit $rc $(cat "$work/err")"
  ;;

caps)
  make_png "$work/cornell48.png"
  cat >"$work/m.json" <<EOF
{"groups": [{"name": "talk", "cases": [
  {"name": "loud", "scene": "cornell", "size": "48x48", "a": "cpu-raster",
   "b": {"command": "python3 -c 'print(\"start\"); print(\"x\" * 1000000)'; exit 3 # {out}", "name": "loud"}},
  {"name": "jpeg", "scene": "cornell", "size": "48x48", "a": "cpu-raster",
   "b": {"command": "convert $work/cornell48.png jpg:{out}", "name": "jpeg"}},
  {"name": "named", "scene": "cornell", "size": "48x48", "a": "cpu-raster",
   "b": {"command": "exit 4 # {out}", "name": "$(printf 'n%.0s' $(seq 3000))"}}]}]}
EOF
  run suite "$work/m.json" --out "$work/o" --json "$work/r.json" --junit "$work/j.xml" --html "$work/h" --no-rerun
  [ "$rc" -eq 1 ] && pass "the failing commands fail the run: exit 1" || fail "exit $rc"
  grep -qF "[[ATTACHMENT|$work/o/cases/talk.loud/command-b.log]]" "$work/j.xml" && ! grep -qF "talk.loud/composite.png" "$work/j.xml" &&
    pass "JUnit attaches the command's log, and no composite it does not have" || fail "JUnit: $(grep -A3 'name="loud"' "$work/j.xml")"
  grep -qF 'href="../o/cases/talk.loud/command-b.log"' "$work/h/index.html" &&
    pass "the HTML page links the command's log" || fail "HTML: no link to the log"
  python3 - "$work/r.json" "$work/o" <<'PY' 2>"$work/py.err" && pass "messages capped at 1,000 bytes, the whole output in cases/NAME/command-b.log" || fail "caps: $(tail -3 "$work/py.err")"
import json, os, sys
cases = {c["name"]: c for c in json.load(open(sys.argv[1]))["cases"]}
loud = cases["talk.loud"]
assert loud["outcome"] == "InternalError", loud["outcome"]
assert len(loud["message"].encode()) <= 1000, len(loud["message"])
assert "(a line of over 64 KiB)" in loud["message"] and "cases/talk.loud/command-b.log" in loud["message"], loud["message"]
log = open(os.path.join(sys.argv[2], loud["folder"], "command-b.log")).read()
assert log.startswith("start\n") and log.count("x") == 1000000, len(log)
named = cases["talk.named"]
import re
whole = re.search(r"\.\.\. \((\d+) bytes in all\)$", named["message"])
assert len(named["message"].encode()) <= 1000 and whole and int(whole.group(1)) > 3000, named["message"][-80:]
jpeg = cases["talk.jpeg"]
assert jpeg["outcome"] == "InternalError" and "is a JPEG image ({out}); the command must write PNG there" in jpeg["message"], jpeg["message"]
PY
  for file in r.json j.xml out err; do
    size=$(wc -c <"$work/$file")
    [ "$size" -lt 20000 ] && pass "$file is $size bytes" || fail "$file is $size bytes"
  done
  # 1000 scenes x 1000 rules x 1000 sizes in 30 KB: 10^9 cases, refused before one is made (in
  # well under the 10 s and with none of the gigabytes making them would take).
  python3 - "$work/huge.json" <<'PY'
import json, sys
listed = lambda suffix: [f"{i}{suffix}" for i in range(1, 1001)]
json.dump({"groups": [{"name": "g", "a": "cpu-raster", "b": "gl-shader", "scenes": listed(".obj"),
                       "rules": listed(""), "sizes": listed("x1")}]}, open(sys.argv[1], "w"))
PY
  expect_refusal "a manifest of 10^9 cases" "huge.json: groups[0]: expands to 1000000000 cases, past the 1000000 a manifest may hold" suite "$work/huge.json" --list
  ;;

paths)
  make_png "$work/cornell48.png"
  mkdir -p "$work/ro" "$work/small"
  # A read-only and a full file system: tmpfs mounts, where root may mount (as on this project's
  # machines and CI's). Where it may not, the same faults another way, said so: a folder only
  # root may write, pipediff run as nobody; a file-size limit (RLIMIT_FSIZE, SIGXFSZ ignored),
  # which fails a write as a full disk does, with EFBIG.
  if mount -t tmpfs -o ro,size=64k tmpfs "$work/ro" && mount -t tmpfs -o size=200k tmpfs "$work/small"; then
    mounts+=("$work/ro" "$work/small")
    read_only="its file system is read-only"
    full="the disk is full (No space left on device)"
    limit=()
  else
    echo "note: no tmpfs mounts here: a folder only root writes, and a file-size limit instead"
    chmod 777 "$work" && chmod 555 "$work/ro"
    as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
    read_only="permission denied"
    full="(File too large)"
    limit=(bash -c 'trap "" XFSZ; ulimit -f 150; exec "$@"' limit)
  fi
  # The cases would write a marker: none may run before the report paths are found unwritable.
  cat >"$work/m.json" <<EOF
{"groups": [{"name": "g", "cases": [{"name": "marker", "scene": "cornell", "size": "48x48", "a": "cpu-raster",
  "b": {"command": "touch $work/ran; cp $work/cornell48.png {out}", "name": "marker"}}]}]}
EOF
  expect_refusal "--junit on a read-only file system" "ro/j.xml: cannot be written: $read_only" \
    suite "$work/m.json" --out "$work/o" --junit "$work/ro/j.xml"
  expect_refusal "--json on a read-only file system" "ro/r.json: cannot be written: $read_only" \
    suite "$work/m.json" --out "$work/o" --json "$work/ro/r.json"
  expect_refusal "--html on a read-only file system" "ro/h/index.html: its folder $work/ro/h cannot be made: $read_only" \
    suite "$work/m.json" --out "$work/o" --html "$work/ro/h"
  expect_refusal "--out on a read-only file system" "ro/o: its folder $work/ro/o cannot be made: $read_only" \
    suite "$work/m.json" --out "$work/ro/o"
  as_user=()
  [ ! -e "$work/ran" ] && pass "no case ran before the paths were refused" || fail "a case ran first"
  echo "a file" >"$work/afile"
  expect_refusal "--out on a file" "afile: is not a folder; --out names a folder" suite "$work/m.json" --out "$work/afile"
  mkdir "$work/mine" && echo "mine" >"$work/mine/notes.txt"
  expect_refusal "--out a folder of other files" "holds 'notes.txt', which pipediff suite did not write" \
    suite "$work/m.json" --out "$work/mine"
  # A full disk: exit 2 naming the path under the user's --out and the system's reason.
  cat >"$work/big.json" <<EOF
{"policy": {"kind": "exact"}, "groups": [{"name": "g", "scenes": ["cornell", "sphere"], "a": "cpu-raster",
  "b": "gl-shader", "shading": ["flat", "gouraud", "phong"], "sizes": "256x256"}]}
EOF
  timeout 120 "${limit[@]}" "$pipediff" suite "$work/big.json" -j 2 --out "$work/small/o" --json "$work/r.json" >"$work/out" 2>"$work/err"
  rc=$?
  if [ "$rc" -eq 2 ] && grep -qF -- "$full" "$work/err" && grep -q "^pipediff: $work/small/o/cases/g\." "$work/err" &&
    [ "$(grep -c '^pipediff: ' "$work/err")" -eq 1 ] && [ ! -e "$work/r.json" ]; then
    pass "a full disk in a suite: exit 2, $(grep '^pipediff: ' "$work/err")"
  else fail "a full disk in a suite: exit $rc $(tail -3 "$work/err")"; fi
  [ -z "$(ls "$work/small/o/cases" | grep tmp-)" ] && [ ! -e "$work/small/o/.work" ] &&
    pass "... and its staging folders are gone" || fail "left: $(ls -a "$work/small/o" "$work/small/o/cases")"
  rm -rf "$work/small/o"
  timeout 120 "${limit[@]}" "$pipediff" diff --scene cornell --a cpu-raster --b gl-shader --size 256x256 --out "$work/small/d" >"$work/out" 2>"$work/err"
  rc=$?
  if [ "$rc" -eq 2 ] && grep -q "^pipediff: $work/small/d/[a-z]*\.[a-z]*: cannot write it: " "$work/err" && grep -qF -- "$full" "$work/err"; then
    pass "diff on a full disk: $(grep '^pipediff: ' "$work/err" | grep -v ': note: ')"; else fail "diff on a full disk: exit $rc $(cat "$work/err")"; fi
  [ -z "$(ls -A "$work/small")" ] && pass "diff left nothing on the full disk" || fail "diff left $(ls -A "$work/small")"
  ;;

*)
  echo "faults_test.sh: unknown group '$group'" >&2
  exit 2
  ;;
esac

if [ "$failures" -ne 0 ]; then
  echo "faults.$group: $failures checks failed"
  exit 1
fi
echo "faults.$group: all checks passed"
