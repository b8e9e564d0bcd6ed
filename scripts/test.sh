#!/usr/bin/env bash
# Every test on a fresh machine: set up, build, run the whole suite through ctest; then the same
# suite under AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh), and each
# fuzz target for a short run on its regression inputs and corpus (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
# Each stage's end and the minutes so far, so that a CI log shows where its time went.
stage() { printf 'test.sh: %s done at %d:%02d\n' "$1" $((SECONDS / 60)) $((SECONDS % 60)); }
bash scripts/setup.sh
stage set-up
bash scripts/build.sh
stage build
(cd build && ctest --output-on-failure --parallel "$(nproc)" --timeout 600)
stage ctest
bash scripts/sanitize.sh
stage "sanitizer build and ctest"
bash scripts/fuzz.sh "${PIPEDIFF_FUZZ_SECONDS:-10}"
stage "fuzz build and runs"
