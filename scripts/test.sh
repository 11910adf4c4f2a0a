#!/usr/bin/env bash
# The whole test suite: every suite under AddressSanitizer + UndefinedBehaviorSanitizer; the
# suites that share the runtime across threads under ThreadSanitizer (when clang is there);
# a Release (-O3) build with warnings as errors, which sees what -O3's passes warn about and
# runs the suites on -O3 code; then every suite in a release build with debug information and
# warnings as errors. Ends with ctest's summary.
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

echo "== Release build (-O3), warnings as errors"
# The window test and the packaging tests (consumers built against an install, the build tree,
# a subdirectory and pkg-config; the README snippet) do not depend on the optimisation level
# and run in the build below; leaving them out here keeps this stage to about a minute.
scripts/setup.sh build-release -DSW_WERROR=ON -DCMAKE_BUILD_TYPE=Release
(cd build-release && ctest --output-on-failure -j "$jobs" -E '^(demo_window|consumer_.*|readme_snippet)$')

echo "== release build with debug information (RelWithDebInfo, -O2 -g), warnings as errors"
scripts/setup.sh build -DSW_WERROR=ON
cd build
ctest --output-on-failure -j "$jobs"
