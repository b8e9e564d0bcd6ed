#!/usr/bin/env bash
# Command-line tests of pipediff: usage: cli_test.sh PIPEDIFF GROUP
# Groups: help, builtin, ray, models (every OBJ of Debian's assimp-testmodels), invalid (its invalid
# folder), hostile (our own bad inputs), sweep (random views), export (pipediff export), lesson (pipediff lesson, empty pictures). Each check prints one line; the script fails if any does.
# Outputs are checked with independent tools (ImageMagick's identify, python3's json).
set -uo pipefail
pipediff=$1
group=$2
here=$(cd "$(dirname "$0")" && pwd)
data="$here/../data/hostile"
assimp=/usr/share/assimp/models
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
checks=0

pass() { checks=$((checks + 1)); echo "ok: $1"; }
fail() { checks=$((checks + 1)); failures=$((failures + 1)); echo "FAIL: $1"; }

# run ARGS...: runs pipediff, leaving its exit code in $rc, stdout in $work/out, stderr in $work/err.
run() {
  timeout 120 "$pipediff" "$@" >"$work/out" 2>"$work/err"
  rc=$?
}

errors() { grep -v ': warning: ' "$work/err" | grep -v ': note: ' ; }

# circle_face FILE N: an OBJ of one convex face of N corners on the unit circle.
circle_face() {
  python3 -c '
import math, sys
n = int(sys.argv[2])
with open(sys.argv[1], "w") as out:
    for i in range(n):
        out.write("v %.6f %.6f 0\n" % (math.cos(2 * math.pi * i / n), math.sin(2 * math.pi * i / n)))
    out.write("f " + " ".join(str(i + 1) for i in range(n)) + "\n")
' "$1" "$2"
}

# expect_error NAME NEEDLE ARGS...: exit 2, exactly one line of error naming NEEDLE, no output file.
expect_error() {
  local name=$1 needle=$2
  shift 2
  rm -f "$work/x.png"
  run "$@"
  local lines
  lines=$(errors | wc -l)
  if [ "$rc" -ne 2 ]; then
    fail "$name: exit $rc, expected 2 ($(head -c 200 "$work/err"))"
  elif [ "$lines" -ne 1 ]; then
    fail "$name: $lines error lines, expected one: $(head -c 300 "$work/err")"
  elif ! grep -qF -- "$needle" "$work/err"; then
    fail "$name: the error does not name '$needle': $(cat "$work/err")"
  elif ls "$work"/x.png* >/dev/null 2>&1; then
    fail "$name: an output file was left behind"
  else
    pass "$name: $(errors)"
  fi
}

# expect_picture NAME PNG: a PNG of the expected size with more than one colour in it.
expect_picture() {
  local name=$1 png=$2 size=${3:-512x512}
  if [ "$rc" -ne 0 ]; then
    fail "$name: exit $rc: $(head -c 300 "$work/err")"
    return
  fi
  local info
  info=$(identify -format '%wx%h %k' "$png" 2>&1)
  local got_size=${info%% *} colours=${info##* }
  if [ "$got_size" != "$size" ]; then
    fail "$name: $png is '$info', expected $size"
  elif [ "${colours:-0}" -lt 2 ]; then
    fail "$name: $png has a single colour: nothing was drawn"
  else
    pass "$name: $size, $colours colours"
  fi
}

case "$group" in
  help)
    for command in "" render info; do
      run $command --help
      if [ "$rc" -eq 0 ] && grep -q -- "--help" "$work/out"; then pass "help ${command:-main}"; else fail "help ${command:-main}: exit $rc"; fi
    done
    run render --help
    grep -q -- "--scene" "$work/out" && grep -q "lines=dda|gl" "$work/out" && pass "render --help lists options and rules" || fail "render --help lacks options or rules"
    expect_error "no subcommand" "subcommand"
    expect_error "unknown option" "--frobnicate" render --scene cornell -o "$work/x.png" --frobnicate
    ;;
  builtin)
    for scene in cornell cornell-textured sphere; do
      for shading in flat gouraud phong; do
        run render --scene "$scene" --shading "$shading" -o "$work/$scene-$shading.png"
        expect_picture "render $scene $shading" "$work/$scene-$shading.png"
      done
    done
    run render --scene cornell --wireframe --size 320x200 -o "$work/wire.png"
    expect_picture "render cornell wireframe 320x200" "$work/wire.png" 320x200
    run render --scene cornell --pipeline gl-shader --rules notes -o "$work/gl.png"
    if [ "$rc" -eq 0 ] && [ "$(grep -c 'note: ' "$work/err")" -eq 1 ] && grep -q "note: gl-shader keeps 3 rules at its own value, as it cannot follow the one asked: coverage=pixel-centre, depth=window-z24, lines=gl (-v says why)" "$work/err"; then pass "a preset names the rules the pipeline kept, in one line"; else fail "--rules notes on gl-shader: exit $rc: $(cat "$work/err")"; fi
    run render --scene cornell --pipeline gl-shader --rules notes -v -o "$work/gl.png"
    if [ "$rc" -eq 0 ] && grep -q "note: gl-shader: rule coverage=pixel-centre (gl-shader cannot do rakes)" "$work/err"; then pass "-v says why each rule was kept"; else fail "--rules notes -v on gl-shader: exit $rc: $(cat "$work/err")"; fi
    # A progress line on a terminal (script(1) gives the command one; the hook draws it at once
    # instead of after two seconds), cleared before the result; none in a log or under --quiet.
    PIPEDIFF_PROGRESS_AFTER_MS=0 script -qec "'$pipediff' diff --scene cornell --size 64x64 --out '$work/tty-diff'" /dev/null >"$work/tty.txt" 2>&1
    if grep -q "diff: drawing [AB] through\|diff: loading cornell" "$work/tty.txt" && grep -q "^result " <(tr '\r' '\n' <"$work/tty.txt"); then pass "diff draws a progress line on a terminal"; else fail "no progress line on a terminal: $(cat -v "$work/tty.txt" | head -c 400)"; fi
    PIPEDIFF_PROGRESS_AFTER_MS=0 script -qec "'$pipediff' render --scene cornell --size 64x64 -o '$work/tty.png' --quiet" /dev/null >"$work/tty.txt" 2>&1
    [ ! -s "$work/tty.txt" ] && pass "--quiet draws no progress line" || fail "--quiet on a terminal printed: $(cat -v "$work/tty.txt" | head -c 300)"
    PIPEDIFF_PROGRESS_AFTER_MS=0 run diff --scene cornell --size 64x64 --out "$work/log-diff"
    ! grep -q $'\r' "$work/err" "$work/out" && pass "no progress line in a log" || fail "a log got carriage returns: $(cat -v "$work/err" | head -c 300)"
    # --quiet, before or after the command: no notes and no "wrote" line; the picture is written.
    for where in before after; do
      rm -f "$work/q.png"
      if [ $where = before ]; then run --quiet render --scene cornell --pipeline gl-fixed --shading gouraud --size 64x48 -o "$work/q.png"
      else run render --scene cornell --pipeline gl-fixed --shading gouraud --size 64x48 -o "$work/q.png" --quiet; fi
      if [ "$rc" -eq 0 ] && [ ! -s "$work/err" ] && [ ! -s "$work/out" ] && [ -s "$work/q.png" ]; then pass "--quiet $where the command: nothing printed"; else fail "--quiet $where: exit $rc: $(cat "$work/out" "$work/err")"; fi
    done
    run render --scene cornell --verbose -o "$work/v.png"
    grep -q "38 triangles" "$work/err" && grep -q "rules coverage=rakes" "$work/err" && pass "render --verbose" || fail "render --verbose: $(cat "$work/err")"
    run info "$here/../../scenes/cornell.obj" --json
    if [ "$rc" -eq 0 ] && python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["triangles"] == 38 and d["vertices"] == 76 and d["materials"] == 4 and d["textures"] == 0, d
assert d["bounds"]["min"] == [0, 0, 0] and abs(d["bounds"]["max"][1] - 548.8) < 1e-3, d
' "$work/out"; then pass "info --json on cornell.obj"; else fail "info --json: $(cat "$work/out" "$work/err")"; fi
    run info "$assimp/OBJ/spider.obj"
    [ "$rc" -eq 0 ] && grep -q "textures" "$work/out" && pass "info spider.obj" || fail "info spider.obj: exit $rc"
    ;;
  models)
    # A model's warning is said once, though diff loads the scene into two pipelines.
    run diff --scene "$assimp/OBJ/box.obj" --size 48x48 --out "$work/box-diff"
    n=$(grep -c "warning: .*box.obj:22: material 'Default' is not defined" "$work/err")
    [ "$rc" -le 1 ] && [ "$n" -eq 1 ] && pass "diff says a model's warning once" || fail "diff box.obj: exit $rc, the warning $n times: $(cat "$work/err")"
    for obj in "$assimp"/OBJ/*.obj; do
      name=$(basename "$obj" .obj)
      run render --scene "$obj" --size 256x256 -o "$work/$name.png"
      if [ "$rc" -eq 0 ] && grep -q "zero area" "$work/err"; then
        # number_formats.obj's one face is a line (its corners are collinear): nothing to see.
        pass "render $name.obj: warns that every triangle has zero area"
        continue
      fi
      expect_picture "render $name.obj" "$work/$name.png" 256x256
    done
    # A point cloud shows: testpoints.obj's 8 points (a cube's corners, apart from the fitted
    # view) are squares 4 pixels across at 512x512 (512 / 128), 1 pixel at --point-size 1, and
    # 6 across at --point-size 6; the lit pixels counted by ImageMagick.
    for case in "fitted 128" "1 8" "6 288"; do
      set -- $case
      if [ "$1" = fitted ]; then run render --scene "$assimp/OBJ/testpoints.obj" -o "$work/points.png"
      else run render --scene "$assimp/OBJ/testpoints.obj" --point-size "$1" -o "$work/points.png"; fi
      lit=$(convert "$work/points.png" -fill white +opaque black -format '%[fx:round(mean*w*h)]' info: 2>&1)
      [ "$rc" -eq 0 ] && [ "$lit" = "$2" ] && pass "testpoints.obj at point size $1: $lit lit pixels" || fail "testpoints.obj at point size $1: exit $rc, $lit lit pixels, expected $2: $(head -c 300 "$work/err")"
    done
    ;;
  invalid)
    for obj in "$assimp"/invalid/*.obj; do
      expect_error "invalid/$(basename "$obj")" "$(basename "$obj")" render --scene "$obj" -o "$work/x.png"
    done
    ;;
  hostile)
    printf '{"models": [{"file": "%s"}], "point_size": 0}\n' "$assimp/OBJ/testpoints.obj" >"$work/point0.json"
    expect_error "point_size 0 in a scene file" "point0.json: 'point_size' must be 1 to 64" render --scene "$work/point0.json" -o "$work/x.png"
    expect_error "--point-size past 64" "--point-size" render --scene cornell --point-size 65 -o "$work/x.png"
    expect_error "index out of range" "out_of_range.obj:4" render --scene "$data/out_of_range.obj" -o "$work/x.png"
    expect_error "negative index out of range" "negative_out_of_range.obj:4" render --scene "$data/negative_out_of_range.obj" -o "$work/x.png"
    expect_error "index zero" "index_zero.obj:4" render --scene "$data/index_zero.obj" -o "$work/x.png"
    expect_error "NaN coordinate" "nan_coordinate.obj:2" render --scene "$data/nan_coordinate.obj" -o "$work/x.png"
    expect_error "overflowing coordinate" "overflow_coordinate.obj:2" render --scene "$data/overflow_coordinate.obj" -o "$work/x.png"
    expect_error "corner with four fields" "bad_corner.obj:4" render --scene "$data/bad_corner.obj" -o "$work/x.png"
    expect_error "binary garbage" "garbage.obj" render --scene "$data/garbage.obj" -o "$work/x.png"
    expect_error "missing model" "no_such_model.obj" render --scene "$data/no_such_model.obj" -o "$work/x.png"
    expect_error "directory as the model" "mesh_is_a_directory.obj" render --scene "$data/mesh_is_a_directory.obj" -o "$work/x.png"
    expect_error "directory as the scene file's model" "mesh_is_a_directory.obj" render --scene "$data/model_is_directory.json" -o "$work/x.png"
    expect_error "directory as the output" "$work" render --scene "$data/ok_triangle.obj" -o "$work"
    # Every command makes the folders its outputs go in: render -o as diff --out.
    run render --scene "$data/ok_triangle.obj" --size 32x32 -o "$work/no/such/dir/x.png"
    [ "$rc" -eq 0 ] && [ -s "$work/no/such/dir/x.png" ] && pass "render -o makes missing folders" || fail "render -o into missing folders: exit $rc $(cat "$work/err")"
    run diff --scene "$data/ok_triangle.obj" --size 32x32 --out "$work/no/such/diff"
    [ "$rc" -le 1 ] && [ -s "$work/no/such/diff/report.json" ] && pass "diff --out makes missing folders too" || fail "diff --out into missing folders: exit $rc"
    # The format follows the name: PNG for .png, PNG bytes on standard output for -, and a .jpg refused.
    expect_error "render -o x.jpg" "-o writes PNG only" render --scene "$data/ok_triangle.obj" --size 32x32 -o "$work/x.jpg"
    [ ! -e "$work/x.jpg" ] && pass "no x.jpg left behind" || fail "render -o x.jpg wrote a file"
    (cd "$work" && timeout 60 "$pipediff" render --scene "$data/ok_triangle.obj" --size 40x30 -o - >"$work/stdout.png" 2>"$work/err"); rc=$?
    if [ "$rc" -eq 0 ] && [ ! -e "$work/-" ] && identify -format '%m %wx%h' "$work/stdout.png" 2>/dev/null | grep -q "^PNG 40x30$"; then pass "render -o - writes the PNG to standard output"; else fail "render -o -: exit $rc $(cat "$work/err")"; fi
    # - is standard output everywhere: compare's heatmap there, its figures then on stderr.
    run render --scene "$data/ok_triangle.obj" --size 40x30 -o "$work/tri.png"
    timeout 60 "$pipediff" compare "$work/tri.png" "$work/stdout.png" --heatmap - >"$work/heat.png" 2>"$work/err"; rc=$?
    if [ "$rc" -eq 0 ] && identify -format '%m %wx%h' "$work/heat.png" 2>/dev/null | grep -q "^PNG 40x30$" && grep -q "^pass: max_abs 0" "$work/err"; then pass "compare --heatmap - writes the PNG to standard output, the figures to stderr"; else fail "compare --heatmap -: exit $rc $(head -c 300 "$work/err")"; fi
    expect_error "compare --heatmap - --json -" "both name standard output" compare "$work/tri.png" "$work/tri.png" --heatmap - --json -
    expect_error "huge --size" "--size" render --scene "$data/ok_triangle.obj" --size 100000x100000 -o "$work/x.png"
    expect_error "malformed --size" "--size" render --scene "$data/ok_triangle.obj" --size 12by4 -o "$work/x.png"
    expect_error "huge size in a scene file" "huge_size.json" render --scene "$data/huge_size.json" -o "$work/x.png"
    expect_error "wrong JSON type" "wrong_type.json" render --scene "$data/wrong_type.json" -o "$work/x.png"
    expect_error "camera at its target" "camera_at_target.json" render --scene "$data/camera_at_target.json" -o "$work/x.png"
    expect_error "unknown scene" "nonsense-scene" render --scene nonsense-scene -o "$work/x.png"
    expect_error "unknown pipeline" "gl-banana" render --scene cornell --pipeline gl-banana -o "$work/x.png"
    expect_error "unknown shading" "toon" render --scene cornell --shading toon -o "$work/x.png"
    expect_error "unknown rule" "wobble" render --scene cornell --rules wobble=yes -o "$work/x.png"
    expect_error "a rule the pipeline cannot follow" "gl-shader cannot follow coverage=rakes" render --scene cornell --pipeline gl-shader --rules coverage=rakes -o "$work/x.png"
    expect_error "unknown context" "vulkan" render --scene cornell --context vulkan -o "$work/x.png"
    # Unreadable: root reads anything, so run as nobody (setpriv, from util-linux) when root.
    chmod 755 "$work"
    printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$work/locked.obj"
    chmod 000 "$work/locked.obj"
    as_user=()
    [ "$(id -u)" -eq 0 ] && as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
    # Its output in a folder everyone may write: the output is checked first, and must pass.
    mkdir -p "$work/anyone" && chmod 777 "$work/anyone"
    "${as_user[@]}" "$pipediff" render --scene "$work/locked.obj" -o "$work/anyone/x.png" >"$work/out" 2>"$work/err"
    rc=$?
    if [ "$rc" -eq 2 ] && grep -q "locked.obj" "$work/err" && [ "$(wc -l <"$work/err")" -eq 1 ]; then
      pass "unreadable model: $(cat "$work/err")"
    else
      fail "unreadable model: exit $rc: $(cat "$work/err")"
    fi
    # Issue 11's findings, each reproduced.
    # 1. Extents at the ends of the float range once crashed cpu-ray's BVH binning.
    for scene in huge_extent.obj tiny_extent.obj scaled_huge.json; do
      for pipeline in cpu-ray cpu-raster; do
        run render --scene "$data/$scene" --pipeline "$pipeline" --size 64x64 -o "$work/extent.png"
        size=$(identify -format '%wx%h' "$work/extent.png" 2>/dev/null)
        if [ "$rc" -eq 0 ] && [ "$size" = 64x64 ]; then pass "$pipeline renders $scene"; else fail "$pipeline $scene: exit $rc, '$size': $(errors | head -c 300)"; fi
        rm -f "$work/extent.png"
      done
    done
    # 2. A number JSON cannot hold, named with the file.
    expect_error "JSON number overflow" "number_overflow.json: not valid JSON: number overflow" render --scene "$data/number_overflow.json" -o "$work/x.png"
    # 3. Control characters of an input file reach the terminal escaped.
    run render --scene "$data/control_chars.obj" --size 32x32 -o "$work/c.png"
    if [ "$rc" -eq 0 ] && grep -qF '\x1B[31mred' "$work/err" && ! LC_ALL=C grep -q $'[\x01-\x09\x0b-\x1f\x7f]' "$work/err"; then
      pass "control characters of an OBJ are escaped in warnings"
    else
      fail "control characters: exit $rc: $(cat -v "$work/err" | head -c 300)"
    fi
    expect_error "control characters in an error" '\x1B[2J' render --scene "$work/"$'\033'"[2Jnowhere.obj" -o "$work/x.png"
    # 4. A face of more corners than pipediff triangulates is refused at its line.
    circle_face "$work/million.obj" 1000000
    expect_error "a face of a million corners" "million.obj:1000001: a face of more than 1024 corners" render --scene "$work/million.obj" --size 64x64 -o "$work/x.png"
    circle_face "$work/limit.obj" 1024
    run render --scene "$work/limit.obj" --size 64x64 -o "$work/limit.png"
    expect_picture "a face of 1024 corners renders" "$work/limit.png" 64x64
    # Files past 2 GiB are refused before a byte is read (a sparse file: no disk is used).
    truncate -s 2049M "$work/vast.obj"
    expect_error "a model of more than 2 GiB" "vast.obj: is 2148532224 bytes" render --scene "$work/vast.obj" -o "$work/x.png"
    rm -f "$work/vast.obj"
    # 5. Output folders are all or nothing.
    mkdir -p "$work/user" && echo mine > "$work/user/notes.txt"
    expect_error "diff refuses a folder of other files" "holds 'notes.txt'" diff --scene cornell --size 32x32 --out "$work/user"
    [ "$(ls "$work/user")" = notes.txt ] && pass "the user's folder is left as it was" || fail "diff touched $work/user: $(ls "$work/user")"
    expect_error "diff --out names a file" "is not a folder" diff --scene cornell --size 32x32 --out "$work/user/notes.txt"
    run diff --scene cornell --size 32x32 --out "$work/twice"
    run diff --scene cornell --size 48x48 --out "$work/twice"
    sizes=$(identify -format '%w ' "$work/twice"/a.png "$work/twice"/b.png "$work/twice"/heatmap.png "$work/twice"/mask.png)
    if [ "$rc" -le 1 ] && [ "$sizes" = "48 48 48 48 " ] && ! ls -a "$work" | grep -q 'twice\.'; then pass "a second diff replaces the first whole, leaving nothing beside it"; else fail "diff twice: '$sizes', $(ls -a "$work")"; fi
    "$pipediff" diff --scene cornell --size 32x32 --out "$work/race" >/dev/null 2>&1 &
    "$pipediff" diff --scene cornell --size 40x40 --out "$work/race" >/dev/null 2>&1
    wait
    sizes=$(identify -format '%w ' "$work/race"/a.png "$work/race"/b.png "$work/race"/mask.png)
    width=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["width"])' "$work/race/report.json")
    if [ "$sizes" = "$width $width $width " ]; then pass "two diffs into one folder leave one run's files ($width)"; else fail "two diffs mixed: '$sizes' against $width"; fi
    # 7. The smaller findings.
    expect_error "--light-radius nan" "--light-radius: must be a positive finite number" render --scene cornell --pipeline cpu-ray --soft-shadows 2 --light-radius nan -o "$work/x.png"
    expect_error "--size past int" "2147483648x1" render --scene cornell --size 2147483648x1 -o "$work/x.png"
    expect_error "-o empty, before rendering" "-o: an empty file name" render --scene bunnies -o ""
    expect_error "degenerate camera orientation" "camera.orientation [r, u, f] must be unit vectors" render --scene "$data/degenerate_orientation.json" -o "$work/x.png"
    head -c 300 "$here/../../images/cornell-flat.png" > "$work/truncated.png"
    expect_error "truncated PNG names a reason" "truncated.png: cannot" compare "$work/truncated.png" "$work/truncated.png"
    if grep -q '()' "$work/err"; then fail "an empty reason: $(cat "$work/err")"; else pass "no empty reason"; fi
    # A truncated progressive JPEG (found by the image fuzzer) read out of bounds in stb_image.
    expect_error "truncated progressive JPEG" "truncated_progressive.jpg: cannot decode the JPEG" compare "$data/truncated_progressive.jpg" "$data/truncated_progressive.jpg"
    # Rendering is the right answer here: the texture is missing or broken, the faces are not.
    for obj in missing_texture truncated_texture truncated_jpeg_texture huge_texture; do
      run render --scene "$data/$obj.obj" -o "$work/$obj.png"
      if grep -q "warning" "$work/err"; then
        expect_picture "$obj renders with a warning" "$work/$obj.png"
      else
        fail "$obj: no warning: exit $rc: $(cat "$work/err")"
      fi
    done
    ;;
  gl)
    # Every GL pipeline, context and shading mode it honours, under llvmpipe and softpipe.
    for driver in llvmpipe softpipe; do
      for context in egl osmesa; do
        for pipeline in gl-shader gl-fixed; do
          for shading in flat gouraud phong; do
            [ "$pipeline" = gl-fixed ] && [ "$shading" = phong ] && continue
            GALLIUM_DRIVER=$driver run render --scene cornell --pipeline "$pipeline" --context "$context" \
              --shading "$shading" --verbose -o "$work/$pipeline-$context-$shading.png"
            if [ "$rc" -eq 0 ] && ! grep -q "^gl .*$driver" "$work/err"; then
              fail "$driver $pipeline $context: --verbose does not name $driver: $(grep '^gl' "$work/err")"
              continue
            fi
            expect_picture "$driver $pipeline --context $context $shading" "$work/$pipeline-$context-$shading.png"
          done
        done
      done
    done
    # softpipe is reported, not tuned to: cpu-raster's gl rules follow llvmpipe. Its figures on the
    # sphere come from its tie rule (centres on an edge go to the other face than llvmpipe's):
    # the sphere's meridian on the centre column changes hands, which flat shading shows.
    for shading in flat gouraud; do
      GALLIUM_DRIVER=softpipe run diff --scene sphere --a cpu-raster --b gl-shader --rules gl --shading "$shading" --out "$work/softpipe-$shading"
      if [ "$rc" -le 1 ] && python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert "softpipe" in d["b"]["gl_renderer"], d["b"]
c = d["causes"]
assert c["coverage"] <= 8 and d["pixels_differing"] < 0.002 * d["width"] * d["height"], d
print("%d pixels differ (coverage %d, visibility %d, shading %d)" % (d["pixels_differing"], c["coverage"], c["visibility"], c["shading"]))
' "$work/softpipe-$shading/report.json" >"$work/py" 2>&1; then pass "softpipe sphere $shading against cpu-raster (gl rules): $(cat "$work/py")"; else fail "softpipe sphere $shading: exit $rc: $(cat "$work/py" | head -c 400)"; fi
    done
    expect_error "gl-fixed refuses Phong" "cannot do phong shading; fixed-function GL lights vertices" render --scene cornell --pipeline gl-fixed --shading phong -o "$work/x.png"
    expect_error "gl-fixed refuses the reflected ray" "specular=reflected" render --scene cornell --pipeline gl-fixed --rules specular=reflected -o "$work/x.png"
    expect_error "gl-fixed refuses the ambient floor" "ambient=floor" render --scene cornell --pipeline gl-fixed --rules ambient=floor -o "$work/x.png"
    PIPEDIFF_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8 expect_error "libOSMesa unloadable" "try --context egl" \
      render --scene cornell --pipeline gl-shader --context osmesa -o "$work/x.png"
    # The context version is not available: Mesa told to offer OpenGL 3.0 at most.
    MESA_GL_VERSION_OVERRIDE=3.0 expect_error "no OpenGL 3.3 through EGL" "cannot create an OpenGL 3.3 core context" \
      render --scene cornell --pipeline gl-shader --context egl -o "$work/x.png"
    MESA_GL_VERSION_OVERRIDE=3.0 expect_error "no OpenGL 3.3 through OSMesa" "cannot create an OpenGL 3.3 core context" \
      render --scene cornell --pipeline gl-shader --context osmesa -o "$work/x.png"
    # No EGL driver at all: glvnd given no vendor library.
    __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json expect_error "no EGL driver" "try --context osmesa" \
      render --scene cornell --pipeline gl-shader --context egl -o "$work/x.png"
    __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json PIPEDIFF_OSMESA_LIBRARY=/nonexistent run \
      render --scene cornell --pipeline cpu-raster -o "$work/cpu.png"
    expect_picture "cpu-raster works without any GL" "$work/cpu.png"
    ;;
  ray)
    # cpu-ray: the notes' ray caster, shadows, and its comparison with the rasterisers.
    run render --scene cornell --pipeline cpu-ray -o "$work/plain.png"
    expect_picture "render cornell cpu-ray" "$work/plain.png"
    ! grep -q "OBJ lines" "$work/err" && pass "cpu-ray says nothing of lines and points the scene has none of" || fail "cpu-ray on cornell: $(cat "$work/err")"
    # On a terminal the progress line names cpu-ray's steps as they begin, the BVH and then the
    # rays with the share of the image traced (the hook draws the line at once).
    PIPEDIFF_PROGRESS_AFTER_MS=0 script -qec "'$pipediff' render --scene cornell --pipeline cpu-ray --size 64x64 -o '$work/tty-ray.png'" /dev/null >"$work/tty.txt" 2>&1
    tr '\r' '\n' <"$work/tty.txt" | sed 's/\x1b\[K//g' >"$work/tty-lines.txt"
    if grep -q "render: drawing through cpu-ray: building the BVH" "$work/tty-lines.txt" && grep -q "render: drawing through cpu-ray: tracing [0-9]*%" "$work/tty-lines.txt" && grep -q "^wrote " "$work/tty-lines.txt"; then pass "the progress line follows cpu-ray's BVH and its rays"; else fail "cpu-ray's progress line: $(cat -v "$work/tty.txt" | tail -c 600)"; fi
    # A ray caster draws no OBJ lines or points, and says so: testmixed.obj has 18 and 24.
    run render --scene "$assimp/OBJ/testmixed.obj" --pipeline cpu-ray -o "$work/mixed.png"
    [ "$rc" -eq 0 ] && grep -q "note: cpu-ray leaves out this scene's 18 OBJ lines and 24 points" "$work/err" && pass "cpu-ray names the lines and points it leaves out" || fail "cpu-ray on testmixed.obj: exit $rc: $(cat "$work/err")"
    run render --scene cornell --pipeline cpu-ray --shadows --verbose -o "$work/shadows.png"
    expect_picture "render cornell cpu-ray --shadows" "$work/shadows.png"
    grep -q "cpu-ray: 38 triangles; BVH .* MiB, built in" "$work/err" && pass "render --verbose reports the BVH: $(grep '^cpu-ray:' "$work/err")" || fail "cpu-ray --verbose: $(cat "$work/err")"
    # The blocks' shadows darken the picture: many pixels change, all of them darker or equal.
    changed=$(compare -metric AE "$work/plain.png" "$work/shadows.png" null: 2>&1)
    brighter=$(convert "$work/shadows.png" "$work/plain.png" -compose minus_src -composite -colorspace gray -format '%[fx:maxima]' info:)
    if [ "${changed%%.*}" -gt 10000 ] && [ "$brighter" = "0" ]; then pass "--shadows darkens $changed pixels and brightens none"; else fail "--shadows: $changed pixels changed, brightest gain $brighter"; fi
    run render --scene cornell --pipeline cpu-ray --soft-shadows 16 --size 128x128 -o "$work/soft1.png"
    expect_picture "render cornell cpu-ray --soft-shadows 16" "$work/soft1.png" 128x128
    run render --scene cornell --pipeline cpu-ray --soft-shadows 16 --size 128x128 -o "$work/soft2.png"
    cmp -s "$work/soft1.png" "$work/soft2.png" && pass "soft shadows are seeded: two runs, one picture" || fail "soft shadows differ between runs"
    expect_error "--shadows on a rasteriser" "only cpu-ray casts shadows" render --scene cornell --pipeline gl-shader --shadows -o "$work/x.png"
    expect_error "cpu-ray wireframe" "draws no wireframe" render --scene cornell --pipeline cpu-ray --wireframe -o "$work/x.png"
    expect_error "--soft-shadows 0" "soft-shadows" render --scene cornell --pipeline cpu-ray --soft-shadows 0 -o "$work/x.png"
    for b in cpu-raster gl-shader; do
      run diff --scene cornell --a cpu-ray --b "$b" --rules gl --out "$work/diff-$b"
      if [ "$rc" -le 1 ] && python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
pixels = d["width"] * d["height"]
c = d["causes"]
assert d["a"]["pipeline"] == "cpu-ray", d["a"]
assert c["visibility"] + c["coverage"] < 0.001 * pixels and d["pixels_differing"] < 0.001 * pixels, d
print(c)
' "$work/diff-$b/report.json" >"$work/py" 2>&1; then pass "diff cpu-ray against $b (gl rules): $(cat "$work/py")"; else fail "diff cpu-ray $b: exit $rc: $(cat "$work/py" "$work/err" | head -c 600)"; fi
    done
    # A million triangles at 1920x1080 (set-up makes the bunny the scene instances 18 times).
    start=$(date +%s.%N)
    run render --scene bunnies --pipeline cpu-ray --verbose -o "$work/bunnies.png"
    seconds=$(echo "$(date +%s.%N) - $start" | bc)
    expect_picture "render bunnies (1,058,112 triangles) with cpu-ray in ${seconds}s: $(grep '^cpu-ray:' "$work/err" | cut -c1-160)" "$work/bunnies.png" 1920x1080
    ;;
  sweep)
    run sweep --help
    [ "$rc" -eq 0 ] && grep -q -- "--models" "$work/out" && grep -q "generated" "$work/out" && pass "sweep --help names the model sets" || fail "sweep --help: exit $rc"
    run sweep --models sphere generated --cases 12 --seed 9 --out "$work/sweep" --quiet
    if [ "$rc" -le 1 ] && grep -q "^all " "$work/out" && grep -q "failing cases by cause" "$work/out"; then pass "sweep ends with its table (exit $rc)"; else fail "sweep: exit $rc $(head -c 300 "$work/err")"; fi
    # Each failing case's command draws it again with the figures sweep.json gives (read by
    # python3 from both outputs, not by pipediff). Seed 9 failed two of its cases (vertex
    # colours, flat) until flat faces kept their values uninterpolated; Sweep's unit test draws
    # every case again from its scene file, failing or not.
    if python3 - "$pipediff" "$work/sweep" <<'PY'
import json, os, shlex, subprocess, sys
pipediff, folder = sys.argv[1], sys.argv[2]
d = json.load(open(os.path.join(folder, "sweep.json")))
assert len(d["cases"]) == 12 and [c["index"] for c in d["cases"]] == list(range(12))
assert len(d["models"]) == 9, d["models"]
failing = [c for c in d["cases"] if not c["pass"]]
folders = sorted(os.listdir(os.path.join(folder, "failures"))) if failing else []
assert folders == ["case-%04d" % c["index"] for c in failing], (folders, failing)
for c in failing:
    command = shlex.split(open(os.path.join(folder, "failures", "case-%04d" % c["index"], "command.txt")).read())
    assert command[0] == "pipediff" and command[1] == "diff"
    ran = subprocess.run([pipediff] + command[1:], capture_output=True, text=True)
    assert ran.returncode in (0, 1), (command, ran.stderr)
    report = json.load(open(command[command.index("--out") + 1] + "/report.json"))
    assert report["max_abs"] == c["max_abs"], (c, report["max_abs"])
    assert report["pixels_differing"] == c["pixels_differing"], (c, report["pixels_differing"])
    assert report["causes"]["coverage"] == c["coverage"]
print(len(failing), "failing cases drawn again")
PY
    then pass "sweep: every failing case's command draws the same figures again"; else fail "sweep: a failing case's command draws other figures"; fi
    cp "$work/sweep/sweep.json" "$work/first.json"
    run sweep --models sphere generated --cases 12 --seed 9 --out "$work/sweep" --quiet
    cmp -s "$work/sweep/sweep.json" "$work/first.json" && pass "sweep: the same seed draws the same cases into the same folder" || fail "sweep: a second run differs"
    run sweep --models sphere --cases 4 --seed 10 --out "$work/other" --quiet
    python3 -c '
import json, sys
a, b = (json.load(open(f))["cases"] for f in sys.argv[1:])
assert [c["width"] for c in a[:4]] != [c["width"] for c in b]
' "$work/first.json" "$work/other/sweep.json" && pass "sweep: another seed draws other cases" || fail "sweep: seeds 9 and 10 drew the same cases"
    expect_error "sweep: a model that is not there" "nosuch.obj" sweep --models "$work/nosuch.obj" --cases 2 --out "$work/bad1"
    expect_error "sweep: no cases" "--cases" sweep --models sphere --cases 0 --out "$work/bad2"
    mkdir -p "$work/mine/models"
    expect_error "sweep: a folder of the user's own models" "models" sweep --models sphere --cases 1 --out "$work/mine"
    [ -d "$work/mine/models" ] && pass "sweep: the user's models/ is left alone" || fail "sweep: the user's models/ is gone"
    ;;
  compare)
    run render --scene cornell --size 96x64 -o "$work/a.png"
    cp "$work/a.png" "$work/same.png"
    run render --scene cornell --size 96x64 --shading flat -o "$work/b.png"
    run render --scene cornell --size 64x64 -o "$work/small.png"
    run compare "$work/a.png" "$work/same.png"
    [ "$rc" -eq 0 ] && pass "compare: identical images pass" || fail "compare identical: exit $rc $(cat "$work/err")"
    run compare "$work/a.png" "$work/b.png"
    [ "$rc" -eq 1 ] && grep -q "^FAIL" "$work/out" && pass "compare: differing images exit 1" || fail "compare differing: exit $rc"
    grep -q "^FAIL (threshold: [0-9.]*% of pixels ([0-9,]*) over tolerance 0 (limit 0%)): max_abs" "$work/out" && pass "compare: the FAIL line says why: $(cut -c1-90 "$work/out")" || fail "compare: the FAIL line names no reason: $(cat "$work/out")"
    run compare "$work/a.png" "$work/b.png" --tolerance 255
    [ "$rc" -eq 0 ] && pass "compare: within a tolerance of 255 they pass" || fail "compare --tolerance 255: exit $rc"
    expect_error "compare: size mismatch" "96x64" compare "$work/a.png" "$work/small.png"
    expect_error "compare: unreadable file" "missing.png" compare "$work/a.png" "$work/missing.png"
    expect_error "compare: bad policy" "--policy" compare "$work/a.png" "$work/b.png" --policy fuzzy
    expect_error "compare: bad fraction" "--max-fraction" compare "$work/a.png" "$work/b.png" --max-fraction 2
    # An option the policy does not read is refused, not ignored.
    expect_error "compare: --tolerance under exact" "--tolerance has no effect under --policy exact" compare "$work/a.png" "$work/b.png" --policy exact --tolerance 255
    expect_error "compare: --hard-fail under exact" "--hard-fail has no effect" compare "$work/a.png" "$work/b.png" --policy exact --hard-fail 200
    expect_error "compare: --radius under threshold" "--radius has no effect under --policy threshold" compare "$work/a.png" "$work/b.png" --radius 3
    expect_error "compare: --max-fraction under position-tolerant" "--max-fraction has no effect" compare "$work/a.png" "$work/b.png" --policy position-tolerant --max-fraction 0.5
    expect_error "render: --light-radius without --soft-shadows" "--light-radius has no effect without --soft-shadows" render --scene cornell --pipeline cpu-ray --light-radius 0.1 --size 32x32 -o "$work/x.png"
    # A FAIL states the limit it passed, in the terminal and in the JSON.
    run compare "$work/a.png" "$work/b.png" --hard-fail 200 --tolerance 255
    if [ "$rc" -eq 1 ] && grep -q "^FAIL (hard fail: max_abs [0-9]* >= 200)" "$work/out"; then
      pass "compare: a hard fail says its limit"
    else
      fail "compare --hard-fail 200 --tolerance 255: exit $rc $(cat "$work/out")"
    fi
    version=$("$pipediff" --version)
    run compare "$work/a.png" "$work/b.png" --json - --heatmap "$work/heat.png"
    if [ "$rc" -eq 1 ] && python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
keys = {"identical", "width", "height", "max_abs", "mean_abs", "rmse", "psnr", "pixels_differing",
        "pixels_over_tolerance", "fraction_over_tolerance", "worst", "pass", "policy",
        "version", "inputs", "reason"}
assert set(d) == keys, set(d) ^ keys
assert d["width"] == 96 and d["height"] == 64 and d["pass"] is False and d["identical"] is False
assert set(d["worst"]) == {"x", "y", "a", "b"}
assert d["version"] == sys.argv[2], d["version"]
assert d["inputs"] == {"a": sys.argv[3], "b": sys.argv[4]}, d["inputs"]
n, f = d["pixels_over_tolerance"], d["fraction_over_tolerance"]
assert d["reason"] == "threshold: %.2f%% of pixels (%s) over tolerance 0 (limit 0%%)" % (100 * f, format(n, ",")), d["reason"]
' "$work/out" "$version" "$work/a.png" "$work/b.png"; then pass "compare --json - prints the metric keys, the version, the inputs and the reason"; else fail "compare --json: $(head -c 400 "$work/out")"; fi
    identify "$work/heat.png" >/dev/null 2>&1 && pass "compare --heatmap writes a PNG" || fail "compare --heatmap"
    # The reason names the limit each policy's figures passed, with the figures (python3 formats
    # them again from the JSON's own numbers), and is there exactly when the comparison fails.
    # check_reason NAME PYTHON-EXPRESSION ARGS...: the expression is the reason expected, or None.
    check_reason() {
      local name=$1 expected=$2
      shift 2
      run compare "$work/a.png" "$@" --json -
      if [ "$rc" -le 1 ] && python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
n, f, m = d["pixels_over_tolerance"], d["fraction_over_tolerance"], d["max_abs"]
c = lambda k: format(k, ",")
expected = eval(sys.argv[2])
assert d["pass"] == (expected is None) and (sys.argv[3] == "0") == d["pass"], (d["pass"], sys.argv[3])
assert d.get("reason") == expected, (d.get("reason"), expected)
print(expected or "no reason: a pass")
' "$work/out" "$expected" "$rc" >"$work/py" 2>&1; then pass "compare $name: $(cat "$work/py")"; else fail "compare $name: exit $rc: $(cat "$work/py" "$work/err" | tail -c 400)"; fi
    }
    check_reason "identical, no reason" 'None' "$work/same.png"
    check_reason "within the policy, no reason" 'None' "$work/b.png" --tolerance 255
    check_reason "exact" '"exact: %s pixels differ" % c(d["pixels_differing"])' "$work/b.png" --policy exact
    check_reason "threshold with a limit" '"threshold: %.2f%% of pixels (%s) over tolerance 3 (limit 1.00%%)" % (100 * f, c(n))' \
      "$work/b.png" --tolerance 3 --max-fraction 0.01
    check_reason "hard fail alone" '"hard fail: max_abs %d >= 50" % m' "$work/b.png" --max-fraction 1 --hard-fail 50
    check_reason "threshold and hard fail" '"threshold: %.2f%% of pixels (%s) over tolerance 0 (limit 0%%); hard fail: max_abs %d >= 50" % (100 * f, c(n), m)' \
      "$work/b.png" --hard-fail 50
    check_reason "position-tolerant" '"position-tolerant: %s pixels have no match within 1 pixel at tolerance 2" % c(n)' \
      "$work/b.png" --policy position-tolerant --tolerance 2
    # An error under --json is JSON too: on stdout with -, in the file otherwise; the one line on
    # stderr and exit 2 as without --json.
    for case in "missing file:missing.png" "size mismatch:small.png"; do
      what=${case%%:*} file=${case##*:}
      for target in - "$work/error.json"; do
        rm -f "$work/error.json"
        run compare "$work/a.png" "$work/$file" --json "$target"
        json=$work/out
        [ "$target" = - ] || json=$work/error.json
        if [ "$rc" -eq 2 ] && [ "$(errors | wc -l)" -eq 1 ] && python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert set(d) == {"error", "version", "exit"}, d
assert d["exit"] == 2 and d["version"] == sys.argv[2] and sys.argv[3] in d["error"], d
assert "pipediff: " + d["error"] == open(sys.argv[4]).read().strip(), d
' "$json" "$version" "$file" "$work/err"; then pass "compare --json $target: a $what is JSON with its error"; else fail "compare --json $target, $what: exit $rc: $(head -c 300 "$json" "$work/err")"; fi
      done
    done

    # PNGs of every layout decode to the stored values (ImageMagick writes them from one PPM):
    # palette, grey, 16 bits, Adam7 interlacing, and a gAMA chunk that must not be applied.
    run render --scene cornell --size 40x30 --shading flat -o "$work/src.png"
    convert "$work/src.png" "$work/src.ppm"
    convert "$work/src.png" -colorspace gray "$work/grey.ppm"
    convert "$work/src.ppm" PNG8:"$work/palette.png"
    convert "$work/palette.png" "$work/palette.ppm"
    convert "$work/grey.ppm" -define png:color-type=0 "$work/grey.png"
    convert "$work/src.ppm" -depth 16 PNG48:"$work/deep.png"
    convert "$work/src.ppm" -interlace PNG "$work/interlaced.png"
    convert "$work/src.ppm" -gamma 1 -define png:include-chunk=gAMA -set gamma 0.8 "$work/gamma.png"
    for pair in "src.ppm palette.ppm:palette.png" "grey.ppm:grey.png" "src.ppm:deep.png" "src.ppm:interlaced.png" "src.ppm:gamma.png"; do
      pair=${pair##* }
      run compare "$work/${pair%%:*}" "$work/${pair##*:}"
      [ "$rc" -eq 0 ] && pass "compare: ${pair##*:} decodes to the values of ${pair%%:*}" || fail "compare ${pair##*:}: exit $rc $(head -c 300 "$work/out" "$work/err")"
    done
    identify -verbose "$work/gamma.png" | grep -qi "gamma: 0.8" && pass "gamma.png carries its gAMA chunk" || fail "gamma.png has no gAMA chunk"

    run diff --scene cornell --a cpu-raster --b gl-shader --size 128x128 --out "$work/diff"
    missing=""
    for f in a.png b.png heatmap.png mask.png composite.png report.json report.html; do
      [ -s "$work/diff/$f" ] || missing="$missing $f"
    done
    if [ "$rc" -le 1 ] && [ -z "$missing" ] && grep -q "causes" "$work/out"; then pass "diff writes every output"; else fail "diff: exit $rc, missing:$missing $(cat "$work/err")"; fi
    # heatmap.png and mask.png lie pixel for pixel over a.png and b.png (their scale and key are in
    # the composite, four panels wide, each enlarged by ceil(256 / width) with 8 pixels between).
    sizes=$(identify -format '%wx%h ' "$work/diff"/a.png "$work/diff"/b.png "$work/diff"/heatmap.png "$work/diff"/mask.png)
    composite_width=$(identify -format '%w' "$work/diff/composite.png")
    four_panels=$(( 8 + 4 * (128 * ((256 + 127) / 128) + 8) ))
    if [ "$sizes" = "128x128 128x128 128x128 128x128 " ] && [ "$composite_width" -eq "$four_panels" ]; then pass "heatmap and mask are the inputs' size; the composite has their legends, enlarged to $four_panels wide"; else fail "diff picture sizes: $sizes, composite $composite_width wide, not $four_panels"; fi
    if python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
keys = {"identical", "width", "height", "max_abs", "mean_abs", "rmse", "psnr", "pixels_differing",
        "pixels_over_tolerance", "fraction_over_tolerance", "worst", "causes", "pass", "a", "b", "policy",
        "version", "inputs", "comparison", "rules_that_differ"} | ({"reason"} if not d["pass"] else set())
assert set(d) == keys, set(d) ^ keys
assert d["comparison"] == "both on the notes\x27 rules", d["comparison"]
assert d["version"] == sys.argv[2], d["version"]
assert d["inputs"] == {"a": "cpu-raster", "b": "gl-shader", "scene": "cornell"}, d["inputs"]
assert d["pass"] or d["reason"].startswith("threshold: "), d["reason"]
assert set(d["causes"]) == {"coverage", "visibility", "shading"}
assert d["a"]["pipeline"] == "cpu-raster" and d["b"]["pipeline"] == "gl-shader"
assert d["a"]["gl_renderer"] is None and "llvmpipe" in d["b"]["gl_renderer"], d["b"]
assert sum(d["causes"].values()) == d["pixels_differing"]
# Only the rules whose values differ, each with both values, as describe_rules gives them.
a_rules = dict(kv.split("=") for kv in d["a"]["rules"].split(","))
b_rules = dict(kv.split("=") for kv in d["b"]["rules"].split(","))
expected = [{"rule": k, "a": a_rules[k], "b": b_rules[k]} for k in a_rules if a_rules[k] != b_rules[k]]
assert d["rules_that_differ"] == expected and expected, d["rules_that_differ"]
' "$work/diff/report.json" "$version"; then pass "diff report.json has exactly the contract's keys, and the rules that differ"; else fail "diff report.json: $(head -c 300 "$work/diff/report.json")"; fi
    if grep -q "^rules that differ (A/B)  *coverage rakes/pixel-centre" "$work/out" && grep -q "^attribute it  *pipediff explain --scene cornell --a cpu-raster --b gl-shader" "$work/out" \
       && grep -q "^wrote .*a.png, b.png, heatmap.png, mask.png, composite.png, report.json, report.html$" "$work/out" \
       && grep -q "Rules on which A and B differ" "$work/diff/report.html" && grep -q "one side drew something here and the other nothing" "$work/diff/report.html"; then
      pass "diff names the rules that differ, the command that attributes them, and every file it wrote"
    else
      fail "diff's summary: $(tail -5 "$work/out")"
    fi
    if [ "$rc" -eq 1 ] && grep -q "^result  *FAIL: threshold: .* over tolerance 0 (limit 0%) (exit 1)$" "$work/out"; then pass "diff's result line says why it failed: $(grep '^result' "$work/out")"; else fail "diff's result line: exit $rc: $(grep '^result' "$work/out")"; fi
    # report.json's figures against ImageMagick and OpenImageIO on the same a.png and b.png.
    im_ae=$(compare -metric AE "$work/diff/a.png" "$work/diff/b.png" null: 2>&1 || true)
    im_rmse=$(compare -metric RMSE "$work/diff/a.png" "$work/diff/b.png" null: 2>&1 | sed 's/.*(\(.*\)).*/\1/' || true)
    idiff -fail 0 -warn 0 "$work/diff/a.png" "$work/diff/b.png" > "$work/idiff.txt" 2>&1 || true
    if python3 - "$work/diff/report.json" "$im_ae" "$im_rmse" "$work/idiff.txt" <<'PY'
import json, re, sys
d = json.load(open(sys.argv[1]))
idiff = open(sys.argv[4]).read()
assert int(float(sys.argv[2])) == d["pixels_differing"], ("ImageMagick AE", sys.argv[2])
# ImageMagick's normalised RMSE over RGB, in 0-255 units.
assert abs(float(sys.argv[3]) * 255 - d["rmse"]) < 0.01, ("ImageMagick RMSE", sys.argv[3])
# idiff averages over RGBA (alpha equal here): mean scales by 3/4, RMS by sqrt(3/4).
mean = float(re.search(r"Mean error = ([0-9.e-]+)", idiff).group(1)) * 255
rms = float(re.search(r"RMS error = ([0-9.e-]+)", idiff).group(1)) * 255
peak = float(re.search(r"Max error\s+= ([0-9.e-]+)", idiff).group(1)) * 255
count = int(re.search(r"(\d+) pixels \([0-9.]+%\) over 0", idiff).group(1))
assert abs(mean - d["mean_abs"] * 3 / 4) < 1e-3, ("idiff mean", mean)
assert abs(rms - d["rmse"] * (3 / 4) ** 0.5) < 1e-3, ("idiff rms", rms)
assert round(peak) == d["max_abs"], ("idiff max", peak)
assert count == d["pixels_differing"], ("idiff count", count)
PY
    then pass "report.json agrees with ImageMagick compare and idiff"; else fail "report.json against ImageMagick and idiff"; fi
    if command -v chromium >/dev/null; then
      # The report opens from disk in a browser and shows its images (a page of text alone has
      # a few dozen colours; with the renders embedded it has thousands).
      timeout 60 chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking \
        --disable-component-update --disable-sync --user-data-dir="$work/chrome" --window-size=1280,2000 \
        --screenshot="$work/report.png" "file://$work/diff/report.html" >/dev/null 2>&1
      colours=$(identify -format '%k' "$work/report.png" 2>/dev/null || echo 0)
      [ "${colours:-0}" -gt 1000 ] && pass "report.html in headless Chromium shows its images ($colours colours)" || fail "report.html screenshot: $colours colours"
    else
      fail "chromium is not installed (scripts/setup.sh installs it)"
    fi
    run explain --scene cornell --size 128x128 --out "$work/explain"
    if [ "$rc" -eq 0 ] && python3 -c '
import json, os, sys
d = json.load(open(sys.argv[1]))
steps = [s for s in d["steps"] if "picture" in s]
assert d["telescopes"] is True and d["measure"] == "abs"
for m, key in (("pixels", "pixels_differing"), ("abs", "sum_abs"), ("max", "max_abs")):
    assert d["start"][key] + sum(s["change"][m] for s in steps) == d["final"][key], m
assert steps[0]["rule"] == "coverage=pixel-centre" and len(steps) >= 8, [s["rule"] for s in d["steps"]]
assert d["final"]["causes"]["coverage"] == 0 and d["final"]["pixels_differing"] < 0.001 * 128 * 128 * 10
for s in steps:
    assert os.path.getsize(os.path.join(os.path.dirname(sys.argv[1]), s["picture"])) > 0
    # sum_abs is mean_abs over the three channels of every pixel
    assert abs(s["after"]["sum_abs"] - s["after"]["mean_abs"] * 3 * 128 * 128) < 1e-6 * max(1, s["after"]["sum_abs"])
assert "coverage=pixel-centre (gl-shader cannot do rakes)" in d["notes_view"]["rules_only_the_cpu_side_follows"]
shares = d["shares"]
for m in ("pixels", "abs", "max"):
    assert abs(shares["sum"][m] - shares["final_less_start"][m]) < 1e-6, (m, shares)
    assert abs(sum(r["share"][m] for r in shares["rules"]) - shares["sum"][m]) < 1e-6
assert shares["final_less_start"]["pixels"] == d["final"]["pixels_differing"] - d["start"]["pixels_differing"]
assert len(shares["rules"]) == len(d["solo"]) and shares["orders"] >= 2 and shares["players"]
assert all("alone" in s and "share" in s for s in steps)
# the ranking is by the size of the abs share, largest first
size = {r["rule"]: abs(r["share"]["abs"]) for r in shares["rules"]}
assert [size[r] for r in d["ranking"]] == sorted(size.values(), reverse=True), d["ranking"]
assert d["baselines"]["explain_differing"] == d["start"]["pixels_differing"]
assert d["baselines"]["diff_differing"] == d["notes_view"]["figures"]["pixels_differing"]
' "$work/explain/report.json"; then pass "explain: the steps telescope to the final figures; the shares add up"; else fail "explain: exit $rc $(tail -3 "$work/out")"; fi
    # Each step's picture shows before, after, the pixels it changed and after against B.
    first_step=$(ls "$work/explain"/step-01-*.png | head -1)
    step_width=$(identify -format '%w' "$first_step")
    four_panels=$(( 8 + 4 * (128 * ((256 + 127) / 128) + 8) ))
    [ "$step_width" -eq "$four_panels" ] && pass "a step's picture has four panels, enlarged ($step_width px wide at 128)" || fail "step picture $first_step: $step_width wide, not $four_panels"
    # The terminal prints the ordered steps, each rule alone and the order-free shares, whose sum
    # is the final figure less the start's, and names both baselines.
    if python3 - "$work/out" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
number = r"([+-]?[\d,]+(?:\.\d)?|-)"
def value(t): return 0.0 if t == "-" else float(t.replace(",", ""))
ranked = text[text.index("rules by share of abs"):]
rows = re.findall(r"^(\S+=\S+)\s+" + number + r"\s+" + number + r"\s+" + number + "$", ranked, re.M)
assert len(rows) >= 8, text
shares = [abs(value(r[1])) for r in rows]
assert shares == sorted(shares, reverse=True), rows
total = re.search(r"^sum\s+" + number + r"\s+" + number + r"\s+= final - start: " + number + "$", ranked, re.M)
assert total, text
whole = value(total.group(3))
assert value(total.group(2)) == whole
assert abs(sum(value(r[1]) for r in rows) - whole) <= 0.05 * len(rows) + 1e-9
assert abs(value(total.group(1)) - whole) < 0.05 * max(1, abs(whole))
assert "Shapley value" in text and "baselines: explain starts from the notes against GL" in text
PY
    then pass "explain: the terminal shows steps, solo effects and shares that add up"; else fail "explain's terminal table: $(tail -5 "$work/out")"; fi
    # A rule that changes nothing on the box says why, from what the box holds.
    if grep -q "^specular=half-vector changes nothing here: no material has a specular colour (MTL Ks)" "$work/out" \
      && grep -q "^texture=gl-nearest changes nothing here: no material has a texture" "$work/out" \
      && python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); s=[x for x in d["steps"] if x["rule"]=="specular=half-vector"][0]; assert "no material has a specular colour" in s["why_unchanged"][0]' "$work/explain/report.json"
    then pass "explain: the rules that change nothing on the box say why"; else fail "explain why unchanged: $(grep 'changes nothing' "$work/out")"; fi
    # By how much, not how many: on the box at 256x256, falloff and ambient explain more of the
    # difference than rounding, whose one-step changes touch more pixels.
    run explain --scene cornell --size 256x256 --out "$work/explain-256"
    if [ "$rc" -eq 0 ] && python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
rank = d["ranking"].index
assert rank("falloff=gl") < rank("colour=round-even") and rank("ambient=add") < rank("colour=round-even"), d["ranking"]
share = {r["rule"]: r["share"] for r in d["shares"]["rules"]}
assert abs(share["colour=round-even"]["pixels"]) > abs(share["ambient=add"]["pixels"]), share
' "$work/explain-256/report.json"; then pass "explain at 256x256 ranks falloff=gl and ambient=add above colour=round-even by abs share"
    else fail "explain 256 ranking: exit $rc $(head -c 400 "$work/explain-256/report.json")"; fi
    run explain --scene cornell --size 48x48 --share-orders 0 --out "$work/explain-no-shares"
    if [ "$rc" -eq 0 ] && grep -q "share: not worked out (--share-orders 0)" "$work/out" && python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["shares"]["rules"] == [] and d["shares"]["renders"] == 0 and d["solo"], d["shares"]
' "$work/explain-no-shares/report.json"; then pass "explain --share-orders 0 draws no shares"; else fail "explain --share-orders 0: exit $rc $(tail -3 "$work/out")"; fi
    # On a terminal, explain's progress line counts its renders (the hook draws it at once); none
    # in a log (the runs above).
    PIPEDIFF_PROGRESS_AFTER_MS=0 script -qec "'$pipediff' explain --scene cornell --size 48x48 --out '$work/explain-tty'" /dev/null >"$work/tty.txt" 2>&1
    tr '\r' '\n' <"$work/tty.txt" | sed 's/\x1b\[K//g' >"$work/tty-lines.txt"
    if grep -q "^explain: [0-9]* of [0-9]* renders: step: coverage=pixel-centre" "$work/tty-lines.txt" && grep -q "^explain: [0-9]* of [0-9]* renders: share: " "$work/tty-lines.txt" && ! grep -q $'\r' "$work/err"; then pass "explain's progress line counts its renders on a terminal, and none in a log"; else fail "explain's progress line: $(cat -v "$work/tty.txt" | tail -c 600)"; fi
    run explain --scene cornell --size 48x48 --b cpu-ray --out "$work/explain-ray"
    if [ "$rc" -eq 0 ] && grep -q "against cpu-ray with GL's rules\." "$work/explain-ray/report.html" && ! grep -q "()" "$work/explain-ray/report.html"; then
      pass "explain --b cpu-ray: the report names no empty GL renderer"
    else
      fail "explain --b cpu-ray: exit $rc"
    fi
    expect_error "diff: unknown pipeline" "gl-banana" diff --scene cornell --a cpu-raster --b gl-banana --out "$work/d2"
    ;;
  lesson)
    # Every rule's lesson on its own scene: the pixels it says the flip changes are those the
    # comparer counts between the two pictures it wrote (a.png: the notes' rules, b.png: flipped).
    for rule in coverage interpolation near depth faces specular falloff ambient colour texture lines flat transform intersect; do
      run lesson "$rule" --out "$work/lesson-$rule"
      if [ "$rc" -ne 0 ]; then fail "lesson $rule: exit $rc $(tail -2 "$work/err")"; continue; fi
      cp "$work/out" "$work/lesson-$rule.txt"
      run compare "$work/lesson-$rule/a.png" "$work/lesson-$rule/b.png" --json -
      if python3 - "$work/lesson-$rule/lesson.json" "$work/out" "$work/lesson-$rule.txt" <<'PY'
import json, re, sys
lesson = json.load(open(sys.argv[1]))
compared = json.loads(open(sys.argv[2]).read())
text = open(sys.argv[3]).read()
assert lesson["pixels_changed"] == compared["pixels_differing"] > 0, (lesson["pixels_changed"], compared["pixels_differing"])
assert lesson["max_abs"] == compared["max_abs"]
assert lesson["docs"] and lesson["notes_link"].startswith("docs/notes.md#"), lesson
shown = re.search(r"^changed\s+([\d,]+) of", text, re.M)
assert shown and int(shown.group(1).replace(",", "")) == compared["pixels_differing"], text
assert "what the docs say" in text and "Wright, notes" in text
PY
      then pass "lesson $rule: $(grep -o '^changed *[0-9,]* of [0-9,]*' "$work/lesson-$rule.txt" | tr -s ' '), as compare counts"
      else fail "lesson $rule: $(head -c 300 "$work/out")"; fi
    done
    # A flip that can change nothing here says why and where it does.
    run lesson flat --scene cornell --size 32x32 --out "$work/lesson-flat-phong"
    if [ "$rc" -eq 0 ] && grep -q "changed   no pixel" "$work/out" && grep -q "only under flat shading" "$work/out" \
      && grep -q "it does on the built-in scene lesson-triangles" "$work/out"; then pass "lesson flat under Phong says why nothing changed"
    else fail "lesson flat under Phong: exit $rc $(cat "$work/out" | tail -3)"; fi
    # A camera that looks away draws a black picture: every command says so, and why.
    mkdir -p "$work/away" && cp "$here/../../scenes/lesson-triangles.obj" "$here/../../scenes/lesson.mtl" "$work/away/"
    echo '{"models": [{"file": "lesson-triangles.obj"}], "camera": {"position": [0, 0, -3]}, "width": 32, "height": 32}' >"$work/away/behind.json"
    echo '{"models": [{"file": "lesson-triangles.obj"}], "camera": {"position": [6, 0, 3]}, "width": 32, "height": 32}' >"$work/away/aside.json"
    for pipeline in cpu-raster gl-shader; do
      run render --scene "$work/away/behind.json" --pipeline $pipeline -o "$work/away/behind.png"
      if [ "$rc" -eq 0 ] && grep -q "warning: $pipeline drew nothing (no pixel covered): every vertex is behind the camera: the camera at (0, 0, -3)" "$work/err"; then pass "render $pipeline: a camera facing away warns, with the numbers"
      else fail "render $pipeline facing away: exit $rc $(cat "$work/err")"; fi
    done
    run diff --scene "$work/away/aside.json" --out "$work/away/diff"
    if grep -q "cpu-raster drew nothing (no pixel covered): no vertex projects into the 32x32 image" "$work/err" && grep -q "gl-shader drew nothing" "$work/err"; then pass "diff: a model beside the view warns on both sides"
    else fail "diff beside the view: $(cat "$work/err")"; fi
    run lesson fallof --out "$work/lesson-typo"
    if [ "$rc" -eq 2 ] && grep -q "'fallof' is not a rule; the rules are coverage" "$work/err" && [ ! -e "$work/lesson-typo" ]; then pass "lesson: a typo'd rule is refused, exit 2, no folder"
    else fail "lesson typo: exit $rc $(cat "$work/err")"; fi
    ;;
  export)
    # pipediff export: the JSON another renderer draws from, checked by python3 on its own
    # arithmetic (no numpy here: the 4x4 products are written out).
    run export --help
    [ "$rc" -eq 0 ] && grep -q -- "--rules" "$work/out" && grep -q -- "-o,--output" "$work/out" && pass "export --help" || fail "export --help: exit $rc"
    run export --scene cornell --rules gl --size 320x240 --shading gouraud -o "$work/cornell.json"
    if [ "$rc" -eq 0 ] && python3 - "$work/cornell.json" >"$work/py" 2>&1 <<'PY'
import json, os, sys
d = json.load(open(sys.argv[1]))
keys = ["format", "scene", "width", "height", "viewport", "background", "background_rgba8",
        "shading", "wireframe", "point_size", "rules", "camera", "depth", "ambient", "lights", "lighting",
        "materials", "default_material", "models", "primitive_ids"]
assert list(d) == keys, list(d)
assert d["format"] == "pipediff-export 1" and d["scene"] == "cornell"
assert (d["width"], d["height"], d["viewport"]) == (320, 240, [0, 0, 320, 240])
assert d["shading"] == "gouraud" and d["wireframe"] is False and d["rules"]["spec"] == "gl"
assert d["point_size"] == 2, "240 / 128 rounds to 2"
assert len(d["rules"]["values"]) == 14 and d["rules"]["values"]["specular"] == "half-vector"
assert d["lighting"]["specular"] == "half-vector" and d["lighting"]["ambient"] == "add"
assert set(d["camera"]) == {"position", "orientation", "focal_length", "plane_height",
                            "world_to_view", "projection", "world_to_clip"}
assert [m["name"] for m in d["materials"]] == ["white", "red", "green", "light"]
(model,) = d["models"]
assert os.path.isabs(model["file"]) and os.path.isfile(model["file"]), model["file"]
assert model["triangles"] == {"first_id": 0, "count": 38} and d["primitive_ids"]["count"] == 38
assert model["materials"] == {"white": 0, "red": 1, "green": 2, "light": 3}
assert d["primitive_ids"]["image"]["background"] == [255, 255, 255]

def mul(m, v):  # m column-major, as glUniformMatrix4fv takes it
    return [sum(m[4 * c + r] * v[c] for c in range(4)) for r in range(4)]
def mat(a, b):
    return [sum(a[4 * k + r] * b[4 * c + k] for k in range(4)) for c in range(4) for r in range(4)]
def sub(a, b): return [x - y for x, y in zip(a, b)]
def dot(a, b): return sum(x * y for x, y in zip(a, b))

cam = d["camera"]
p, (r, u, f) = cam["position"], cam["orientation"]
W, H, focal = d["width"], d["height"], cam["focal_length"]
k = focal * H / cam["plane_height"]  # notes 3.4: f times pixels per unit
P, V = cam["projection"], cam["world_to_view"]
assert all(abs(x - y) < 1e-6 for x, y in zip(mat(P, V), cam["world_to_clip"])), "P V != world_to_clip"
# The notes' projection of a world point: camera space (p - position) [r u f], then
# u = W/2 + k x / (f + |z|), v = H/2 - k y / (f + |z|), a pixel's centre at integers, rows down.
def notes_pixel(world):
    c = [dot(sub(world, p), axis) for axis in (r, u, f)]
    w = focal - c[2]
    return W / 2 + k * c[0] / w, H / 2 - k * c[1] / w, w
def gl_pixel(world):
    x, y, z, w = mul(P, mul(V, world + [1.0]))
    return (x / w + 1) / 2 * W - 0.5, H - (y / w + 1) / 2 * H - 0.5, w, z / w
ahead = [p[i] - 1.5 * f[i] for i in range(3)]  # on the camera's axis, 1.5 in front of it
gx, gy, gw, _ = gl_pixel(ahead)
assert abs(gx - W / 2) < 1e-3 and abs(gy - H / 2) < 1e-3 and abs(gw - (focal + 1.5)) < 1e-4, (gx, gy, gw)
for world in ([0, 0, 0], [0.5528, 0, 0.5592], [0.13, 0.33, 0.4], d["lights"][0]["position"]):
    nx, ny, nw = notes_pixel(world)
    gx, gy, gw, _ = gl_pixel(world)
    assert abs(nx - gx) < 2e-3 and abs(ny - gy) < 2e-3 and abs(nw - gw) < 1e-4, (world, nx, ny, gx, gy)
# Depth: normalised z is 1 at the near distance and -1 at the far one (GL_GREATER is nearer).
depth = d["depth"]
assert depth["test"] == "greater" and depth["clear"] == 0 and depth["bits"] == 24
for distance, expected in ((depth["near_distance"], 1.0), (depth["far_distance"], -1.0)):
    _, _, _, z = gl_pixel([p[i] - distance * f[i] for i in range(3)])
    assert abs(z - expected) < 1e-4, (distance, z)
print("keys, ids and matrices check out; the axis maps to pixel (%g, %g)" % (W / 2, H / 2))
PY
    then pass "export cornell: $(cat "$work/py")"; else fail "export cornell: exit $rc: $(tail -3 "$work/py") $(head -c 300 "$work/err")"; fi
    run export --scene cornell -o -
    if [ "$rc" -eq 0 ] && python3 -c 'import json, sys; d = json.load(sys.stdin); assert d["rules"]["spec"] == "notes" and d["width"] == 512' <"$work/out"; then pass "export -o - writes the JSON alone on stdout (the scene's size, the notes' rules)"; else fail "export -o -: exit $rc $(head -c 300 "$work/out")"; fi
    # A bare OBJ: its absolute path, its usemtl names, its textures; a Latin-1 material name as text.
    run export --scene "$assimp/OBJ/spider.obj" -o "$work/spider.json"
    if [ "$rc" -eq 0 ] && python3 - "$work/spider.json" "$assimp/OBJ/spider.obj" <<'PY'
import json, os, sys
d = json.load(open(sys.argv[1]))
(model,) = d["models"]
assert model["file"] == os.path.abspath(sys.argv[2]), model["file"]
used = {line.split(None, 1)[1].strip() for line in open(sys.argv[2], errors="replace") if line.startswith("usemtl")}
assert set(model["materials"]) == used, (sorted(model["materials"]), sorted(used))
textures = [m["texture"] for m in d["materials"] if m["texture"]]
assert textures and all(os.path.isfile(t) for t in textures), textures
PY
    then pass "export spider.obj: its file, usemtl names and textures"; else fail "export spider.obj: exit $rc $(head -c 300 "$work/err")"; fi
    run export --scene "$assimp/OBJ/regr01.obj" -o "$work/regr01.json"
    if [ "$rc" -eq 0 ] && python3 -c 'import json, sys; assert "Terraind\u00e6k" in json.load(open(sys.argv[1]))["models"][0]["materials"]' "$work/regr01.json"; then pass "export regr01.obj: a Latin-1 material name as its characters"; else fail "export regr01.obj: exit $rc $(head -c 300 "$work/err")"; fi
    expect_error "export: malformed --size" "--size" export --scene cornell --size 12by4 -o "$work/x.png"
    expect_error "export: huge --size" "--size" export --scene cornell --size 100000x100000 -o "$work/x.png"
    run export --scene cornell -o "$work/no/such/dir/x.json"
    [ "$rc" -eq 0 ] && [ -s "$work/no/such/dir/x.json" ] && pass "export -o makes missing folders, as every command does" || fail "export -o into missing folders: exit $rc"
    expect_error "export: cpu-raster casts no shadows" "--shadows" export --scene cornell --shadows -o "$work/x.png"
    # A folder it may not write in (as nobody when root: root writes anywhere): no file left.
    chmod 755 "$work"
    mkdir -p "$work/locked" && chmod 555 "$work/locked"
    as_user=()
    [ "$(id -u)" -eq 0 ] && as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
    # nobody reads the scene from a copy: the clone it was built in may be closed to others.
    cp -r "$here/../../scenes" "$work/scenes"
    chmod -R a+rX "$work/scenes"
    PIPEDIFF_SCENES_DIR="$work/scenes" "${as_user[@]}" "$pipediff" export --scene cornell \
      -o "$work/locked/x.json" >"$work/out" 2>"$work/err"
    rc=$?
    if [ "$rc" -eq 2 ] && [ "$(wc -l <"$work/err")" -eq 1 ] && grep -q "locked" "$work/err" && [ -z "$(ls -A "$work/locked")" ]; then
      pass "export: an unwritable -o: $(cat "$work/err")"
    else
      fail "export: unwritable -o: exit $rc: $(cat "$work/err") $(ls -A "$work/locked")"
    fi
    ;;
  *)
    echo "unknown group $group"
    exit 2
    ;;
esac

echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
