#!/usr/bin/env bash
# ThreadSanitizer: builds the libraries and the test runner with clang -fsanitize=thread and
# runs the suites that share one model and one walk across threads: `threads` (pose jobs split
# across 4 threads, characters and walks created and destroyed while others pose, one character
# posed by many threads, models loaded at once) and `character` (disjoint characters on 4
# threads, bit for bit). Fails on any report. docs/reliability.md, "Threads".
#   scripts/tsan.sh [BUILD_DIR]      (default build-tsan)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-tsan}
command -v clang >/dev/null || { echo "tsan.sh: needs clang (apt-get install clang)" >&2; exit 1; }
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$dir" -DCMAKE_C_COMPILER=clang -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSW_SANITIZE_THREAD=ON \
  -DSW_BUILD_DEMO=OFF >/dev/null
cmake --build "$dir" -j "$jobs" --target sw_tests
for suite in threads character; do
  echo "== ThreadSanitizer: $suite"
  TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ${TSAN_OPTIONS:-}" CK_DEFAULT_TIMEOUT=600 \
    "$dir/tests/sw_tests" "$suite"
done
