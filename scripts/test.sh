#!/usr/bin/env bash
# The whole test suite: every suite under AddressSanitizer + UndefinedBehaviorSanitizer; the
# suites that share the runtime across threads under ThreadSanitizer (when clang is there);
# then every suite in a release build with warnings as errors. Ends with ctest's summary.
#   scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

echo "== sanitizer build (ASan + UBSan)"
scripts/setup.sh build-asan -DSW_WERROR=ON -DSW_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug
(cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --output-on-failure -j "$jobs")

echo "== ThreadSanitizer build (clang): the runtime shared across threads"
if command -v clang >/dev/null; then
  scripts/tsan.sh build-tsan
else
  echo "SKIP ThreadSanitizer: clang is not installed (apt-get install clang)"
fi

echo "== release build, warnings as errors"
scripts/setup.sh build -DSW_WERROR=ON
cd build
ctest --output-on-failure -j "$jobs"
