#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, AddressSanitizer and UndefinedBehaviorSanitizer)
# into build-fuzz/ and runs each: first on its regression inputs (fuzz/regressions/TARGET/, the
# reproducers of what was found before, which must all pass), then for SECONDS on its corpus,
# seeded from scenes/, tests/data, fuzz/models and Debian's assimp-testmodels.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   (default 60 s each; targets: obj mtl ppm image
# scene bvh manifest shard compare). PIPEDIFF_FUZZ_RUNS=N runs each target N executions instead of SECONDS, and
# PIPEDIFF_FUZZ_MAX_LEN sets the largest input (default 16384 bytes). A finding is saved as
# build-fuzz/findings/TARGET-crash-... and fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(obj mtl ppm image scene bvh manifest shard compare)

# -O1 and line tables only: a fuzzer's speed and a finding's file:line, at much less build time
# than -O2 -g. Assertions on (no NDEBUG), and libstdc++'s own checks of indices and iterators: a
# broken invariant is a finding, not a quiet wrong answer.
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=None \
  "-DCMAKE_CXX_FLAGS=-O1 -gline-tables-only -D_GLIBCXX_ASSERTIONS" -DPIPEDIFF_FUZZ=ON \
  -DBUILD_TESTING=OFF -DPIPEDIFF_BENCHMARKS=OFF >/dev/null
# The fuzzers and what they link, instrumented; then every other file of the project checked by
# clang without code generation, so that this is also the check that clang builds it all.
if ! cmake --build build-fuzz --parallel "$(nproc)" --target "${targets[@]/#/pipediff_fuzz_}" \
  >build-fuzz/build.log 2>&1; then
  grep -E -A8 'error|FAILED' build-fuzz/build.log | head -60
  echo "fuzz.sh: the clang build failed (build-fuzz/build.log)"
  exit 1
fi
python3 scripts/clang_syntax_check.py build-fuzz

assimp=/usr/share/assimp/models/OBJ
seeds() {
  case $1 in
    obj | bvh) ls scenes/*.obj tests/data/*.obj tests/data/hostile/*.obj fuzz/models/*.obj "$assimp"/*.obj ;;
    mtl) ls scenes/*.mtl tests/data/*.mtl tests/data/hostile/*.mtl "$assimp"/*.mtl ;;
    ppm) ls scenes/*.ppm tests/data/*.ppm tests/data/hostile/*.ppm ;;
    image) ls scenes/*.ppm tests/data/*.ppm "$assimp"/*.jpg images/readme-gl-fixed.png ;;
    scene) ls scenes/*.json tests/data/hostile/*.json ;;
    manifest) ls examples/manifest.json fuzz/seeds/manifest/* ;;
    shard | compare) ls fuzz/seeds/"$1"/* ;;
  esac 2>/dev/null || true  # a pattern without matches is not an error
}

mkdir -p build-fuzz/findings
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
for target in "${targets[@]}"; do
  fuzzer=build-fuzz/fuzz/pipediff_fuzz_$target
  [ -x "$fuzzer" ] || { echo "fuzz: no target '$target'" >&2; exit 2; }
  if [ -d "fuzz/regressions/$target" ]; then
    "$fuzzer" fuzz/regressions/"$target"/* >"build-fuzz/$target-regressions.log" 2>&1 ||
      { cat "build-fuzz/$target-regressions.log" >&2; echo "fuzz: $target fails a regression input" >&2; exit 1; }
  fi
  corpus=build-fuzz/corpus/$target
  mkdir -p "$corpus"
  seeds "$target" | while read -r seed; do cp -n "$seed" "$corpus/" 2>/dev/null || true; done
  limit=(-max_total_time="$seconds")
  [ -n "${PIPEDIFF_FUZZ_RUNS:-}" ] && limit=(-runs="$PIPEDIFF_FUZZ_RUNS")
  started=$(date +%s)
  "$fuzzer" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -max_len="${PIPEDIFF_FUZZ_MAX_LEN:-16384}" \
    -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$target-" "$corpus" \
    >"build-fuzz/$target.log" 2>&1 || {
    tail -40 "build-fuzz/$target.log" >&2
    echo "fuzz: $target found a crash: build-fuzz/findings/" >&2
    exit 1
  }
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "build-fuzz/$target.log")
  echo "fuzz: $target: ${runs:-?} runs in $(($(date +%s) - started)) s, 0 crashes ($(ls "$corpus" | wc -l) inputs in its corpus)"
done
