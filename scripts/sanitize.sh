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
# intercept_tls_get_addr=0: at exit, GCC 12's LeakSanitizer walks the dynamic TLS it tracked
# through __tls_get_addr. In two fresh clones it met an entry with a bogus range ("DTLS 12 at
# 0x000000000fcc-0x0018000020ce"), faulted ("Tracer caught signal 11") and aborted a GL test that
# had passed, every time under ctest. Untracked, dynamic TLS is no root of the leak check: that
# can only report more leaks, never hide one, and the suite reports none.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:intercept_tls_get_addr=0
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd build-asan
ctest --output-on-failure --parallel "$(nproc)" --timeout 900
