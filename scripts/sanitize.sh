#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer, GL runs included:
# builds into build-asan/ (-O1, so that it builds and runs within CI's time) and runs ctest.
# Leaks that belong to Mesa are suppressed in tests/sanitizer/lsan.supp, each with its reason.
set -euo pipefail
cd "$(dirname "$0")/.."
generator=()
command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
cmake -S . -B build-asan "${generator[@]}" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O1 \
  -DBUILD_TESTING=ON -DPIPEDIFF_SANITIZE=ON -DPIPEDIFF_BENCHMARKS=OFF >/dev/null
cmake --build build-asan --parallel "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd build-asan
# LeakSanitizer's check at exit stops every thread through a tracer, which now and then faults
# itself ("Tracer caught signal 11", "LeakSanitizer has encountered a fatal error") after the
# test has passed: seen once here, on a GL test that passed 32 times more on its own, a fault of
# the tool, not a finding. When a run has one, its failed tests run once more; a test that fails
# again, whatever the reason, fails the run.
if ctest --output-on-failure --parallel "$(nproc)" --timeout 900 2>&1 | tee ctest.log; then
  exit 0
fi
if ! grep -q "LeakSanitizer has encountered a fatal error" ctest.log; then
  exit 1
fi
failed=$(cut -d: -f2 Testing/Temporary/LastTestsFailed.log | paste -sd' ')
echo "sanitize.sh: LeakSanitizer's tracer faulted; running the failed tests again: $failed"
ctest --rerun-failed --output-on-failure --timeout 900
echo "sanitize.sh: they passed when run again ($failed)"
