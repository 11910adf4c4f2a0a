#!/usr/bin/env bash
# On-demand fuzzing (not part of CI): builds the libFuzzer targets in tests/fuzz with clang,
# ASan and UBSan, runs each for SECONDS (default 600) from its seeds in the repository
# (tests/fuzz/corpus/TARGET and fixtures under tests/data), and prints per target the
# inputs executed, libFuzzer's coverage (cov: code edges reached, ft: features) and the
# findings. docs/reliability.md has the figures of the last long run.
#   scripts/fuzz.sh [-j JOBS] [SECONDS [TARGET...]]
#   targets: bvh model manifest curves reference_curves model_roundtrip bind role_map (default: all);
#   -j: targets run at once (1)
# The corpus grows in build-fuzz/corpus/TARGET across runs. A finding (crash-*, leak-*,
# timeout-*, oom-*) lands in build-fuzz/findings/TARGET/; once fixed it is copied into
# tests/data/fuzz/TARGET/, which CTest replays under the sanitizers (the fuzz_TARGET tests).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=1
if [ "${1:-}" = "-j" ]; then
  jobs=${2:?-j needs a number}
  shift 2
fi
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(bvh model manifest curves reference_curves model_roundtrip bind role_map)
command -v clang >/dev/null || { echo "fuzz.sh: needs clang (apt-get install clang)" >&2; exit 1; }

# Seeds of each target besides tests/fuzz/corpus/TARGET (files or directories).
seeds_bvh=(tests/data/bad)
seeds_model=(tests/data/model_v1.swm)
seeds_manifest=()
seeds_curves=(tests/data/curves)
seeds_reference_curves=()
seeds_model_roundtrip=()
seeds_bind=()
seeds_role_map=(tests/data/roles)

out=build-fuzz
mkdir -p "$out/obj"
flags=(-std=c11 -D_DEFAULT_SOURCE -g -O1 -fno-sanitize-recover=all -Iinclude -Isrc -Isrc/shared -Ioffline $(pkg-config --cflags cglm))
lib_flags=(-fsanitize=fuzzer-no-link,address,undefined)
echo "== building the libraries with clang (ASan, UBSan, fuzzer coverage)"
objects=()
while IFS= read -r src; do
  obj="$out/obj/$(echo "$src" | tr / _).o"
  clang "${flags[@]}" "${lib_flags[@]}" -I"$(dirname "$src")" -c "$src" -o "$obj"
  objects+=("$obj")
done < <(find src offline -name '*.c' -not -path 'offline/cli/*' | sort)
rm -f "$out/libsw_fuzz.a"
ar rcs "$out/libsw_fuzz.a" "${objects[@]}"
for t in "${targets[@]}"; do
  [ -f "tests/fuzz/fuzz_$t.c" ] || { echo "fuzz.sh: no target '$t' (tests/fuzz/fuzz_$t.c)" >&2; exit 2; }
  clang "${flags[@]}" -fsanitize=fuzzer,address,undefined "tests/fuzz/fuzz_$t.c" "$out/libsw_fuzz.a" -lm -o "$out/fuzz_$t"
done

# One target: its log in build-fuzz/TARGET.log, its summary line in build-fuzz/TARGET.summary.
run_one() {
  local t=$1 corpus="$out/corpus/$t" findings="$out/findings/$t" log="$out/$t.log"
  mkdir -p "$corpus" "$findings"
  local seeds_var="seeds_$t[@]" before seed dirs=()
  # libFuzzer takes directories: seed files join the (writable) corpus, seed directories
  # are read as they are.
  [ -d "tests/fuzz/corpus/$t" ] && dirs+=("tests/fuzz/corpus/$t")
  for seed in "${!seeds_var}"; do
    if [ -d "$seed" ]; then dirs+=("$seed"); else cp "$seed" "$corpus/"; fi
  done
  before=$(find "$findings" -type f | wc -l)
  local status=0
  "$out/fuzz_$t" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$findings/" \
    "$corpus" "${dirs[@]}" >"$log" 2>&1 || status=$?
  local runs cov ft found
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 | cut -d' ' -f2 || true)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -n 1 | cut -d' ' -f2 || true)
  found=$(( $(find "$findings" -type f | wc -l) - before ))
  [ "$status" -eq 0 ] || [ "$found" -gt 0 ] || found="exit $status"
  printf '%-16s %14s %8s %8s %10s   %s\n' "$t" "${runs:-?}" "${cov:-?}" "${ft:-?}" "$found" "$log" >"$out/$t.summary"
}

echo "== fuzzing ${targets[*]} for $seconds s each, $jobs at a time"
running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true
printf '%-16s %14s %8s %8s %10s   %s\n' target inputs cov ft findings log
for t in "${targets[@]}"; do cat "$out/$t.summary"; done
for t in "${targets[@]}"; do cat "$out/$t.summary"; done | awk '$5 != "0" { found = 1 } END { exit found }'
