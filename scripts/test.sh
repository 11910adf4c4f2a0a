#!/usr/bin/env bash
# The whole test suite: set up, build with warnings as errors, run every suite; then the same
# suites under AddressSanitizer + UndefinedBehaviorSanitizer. Ends with ctest's summary.
#   scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

echo "== sanitizer build (ASan + UBSan)"
scripts/setup.sh build-asan -DSW_WERROR=ON -DSW_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug
(cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --output-on-failure -j "$jobs")

echo "== release build, warnings as errors"
scripts/setup.sh build -DSW_WERROR=ON
cd build
ctest --output-on-failure -j "$jobs"
