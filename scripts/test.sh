#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite through ctest:
#   1. the Release build, every test;
#   2. a Debug build of core/ with AddressSanitizer and UndefinedBehaviorSanitizer, core tests.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

# Tests and benchmarks on, even when scripts/run.sh configured build/ without them.
scripts/setup.sh build -DBUILD_TESTING=ON -DHORDE_BUILD_BENCH=ON
(cd build && ctest --output-on-failure -j "$jobs" --timeout 600)

scripts/setup.sh build-asan -DCMAKE_BUILD_TYPE=Debug -DHORDE_SANITIZE=ON -DHORDE_CORE_ONLY=ON
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
   ctest --output-on-failure -j "$jobs" --timeout 600)
