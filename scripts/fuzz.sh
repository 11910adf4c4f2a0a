#!/usr/bin/env bash
# On-demand fuzzing (not part of CI): builds the libFuzzer targets in tests/fuzz (the BVH reader,
# the model loader, the gait-curves reader) with clang, ASan and UBSan, and runs each for
# SECONDS (default 120) on seeds from tests/data and, when present, the CMU files beside the
# project.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-120}
command -v clang >/dev/null || { echo "fuzz.sh: needs clang (apt-get install clang)" >&2; exit 1; }
out=build-fuzz
mkdir -p "$out/corpus-bvh" "$out/corpus-model" "$out/corpus-curves"
flags=(-std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -Iinclude $(pkg-config --cflags cglm))
runtime=(src/*.c)
offline=(offline/{io,motion,gen,fit,eval,report}/*.c) # the library's areas; offline/cli is the tool
clang "${flags[@]}" -Isrc -Isrc/shared -Ioffline tests/fuzz/fuzz_bvh.c "${offline[@]}" "${runtime[@]}" -lm -o "$out/fuzz_bvh"
clang "${flags[@]}" -Isrc -Isrc/shared tests/fuzz/fuzz_model.c "${runtime[@]}" -lm -o "$out/fuzz_model"
clang "${flags[@]}" -Isrc -Isrc/shared -Ioffline tests/fuzz/fuzz_curves.c "${offline[@]}" "${runtime[@]}" -lm -o "$out/fuzz_curves"
cp tests/data/bad/*.bvh "$out/corpus-bvh/" 2>/dev/null || true
cp tests/data/model_v1.swm "$out/corpus-model/"
cp tests/data/curves/*.json "$out/corpus-curves/"
if [ -d ../shared/data/cmu ]; then
  for f in ../shared/data/cmu/35_17.bvh ../shared/data/cmu/131_01_max.bvh; do head -c 20000 "$f" > "$out/corpus-bvh/$(basename "$f")"; done
fi
"$out/fuzz_bvh" -max_total_time="$seconds" -max_len=65536 -timeout=10 "$out/corpus-bvh"
"$out/fuzz_model" -max_total_time="$seconds" -max_len=65536 -timeout=10 "$out/corpus-model"
"$out/fuzz_curves" -max_total_time="$seconds" -max_len=65536 -timeout=10 "$out/corpus-curves"
