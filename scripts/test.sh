#!/usr/bin/env bash
# Every test on a fresh machine: set up, build, run the whole suite through ctest; then the same
# suite under AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh), and each
# fuzz target for a short run on its regression inputs and corpus (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure --parallel "$(nproc)" --timeout 600)
bash scripts/sanitize.sh
bash scripts/fuzz.sh "${PIPEDIFF_FUZZ_SECONDS:-30}"
