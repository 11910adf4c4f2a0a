#!/usr/bin/env bash
# Runs the three benchmark programs and prints the README's benchmark table in Markdown, headed
# by the machine (lscpu's model name, the cores) and the compiler and build type that made
# them. About three minutes on 2 cores (bench_fit generates and fits sets of up to 3,000 clips).
#   scripts/bench-table.sh [BUILD_DIR]        (default: build; build it first)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}

for b in bench_bvh bench_fit bench_runtime; do
  [ -x "$build/tests/$b" ] || { echo "bench-table.sh: no $build/tests/$b; build first (scripts/setup.sh build)" >&2; exit 1; }
done

cpu=$(lscpu 2>/dev/null | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)
cpu=${cpu:-"an unknown CPU"}
cores=$(nproc 2>/dev/null || echo "?")
# The compiler CMake found for this build: its id and version, and what --version says.
compiler_file=$(ls "$build"/CMakeFiles/*/CMakeCCompiler.cmake 2>/dev/null | head -n 1)
compiler_id=$(sed -n 's/^set(CMAKE_C_COMPILER_ID "\(.*\)")$/\1/p' "$compiler_file" 2>/dev/null | head -n 1)
compiler_version=$(sed -n 's/^set(CMAKE_C_COMPILER_VERSION "\(.*\)")$/\1/p' "$compiler_file" 2>/dev/null | head -n 1)
cc=$(sed -n 's/^CMAKE_C_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt" | head -n 1)
compiler="${compiler_id:-C compiler} ${compiler_version} ($("${cc:-cc}" --version 2>/dev/null | head -n 1))"
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt" | head -n 1)

bvh=$("$build/tests/bench_bvh")
fit=$("$build/tests/bench_fit")
runtime=$("$build/tests/bench_runtime" 2>&1)

# The first line of $2 matching the extended regex $3, or a message naming the program $1.
line() {
  local found
  found=$(printf '%s\n' "$2" | grep -E -m 1 -- "$3" || true)
  [ -n "$found" ] || { echo "bench-table.sh: '$3' is not in $1's output; the script needs updating" >&2; exit 1; }
  printf '%s\n' "$found"
}
# Field $2 (awk numbering) of the line.
field() { printf '%s\n' "$1" | awk -v n="$2" '{ print $n }'; }

# bench_bvh
files=$(line bench_bvh "$bvh" '^bench_bvh: [0-9]+ files')
read_rate=$(field "$(line bench_bvh "$bvh" '^  sw_bvh_read_memory')" 7)
ratio=$(line bench_bvh "$bvh" '^  ratio ' | sed -E 's/.* reads ([0-9.]+)x .*/\1/')
nfiles=$(field "$files" 2)
mb=$(printf '%s\n' "$files" | sed -E 's/.*, ([0-9.]+) MB \(.*/\1/')
numbers=$(printf '%s\n' "$files" | sed -E 's/.*\), ([0-9]+) numbers.*/\1/')

# bench_fit
set1=$(line bench_fit "$fit" '^1x: ')
fit1=$(printf '%s\n' "$fit" | grep -E -A 1 '^1x: ' | sed -n 2p | awk '{ print $(NF - 1) }')
fresh=$(line bench_fit "$fit" '^slopewalk fit, default set, fresh process')
fresh_wall=$(printf '%s\n' "$fresh" | sed -E 's/.*: ([0-9.]+) s wall.*/\1/')
fresh_cpu=$(printf '%s\n' "$fresh" | sed -E 's/.* wall, ([0-9.]+) s CPU.*/\1/')
fresh_faults=$(printf '%s\n' "$fresh" | sed -E 's/.* CPU, ([0-9]+) page faults.*/\1/')
samples1=$(printf '%s\n' "$set1" | sed -E 's/.*: ([0-9]+) samples, ([0-9.]+) MB.*/\1 clips, \2 MB/')
growth10=$(line bench_fit "$fit" '^growth 1x -> 10x' | sed -E 's/.*sw_fit_run ([0-9.]+)x.*/\1/')
fit10=$(printf '%s\n' "$fit" | grep -E -A 1 '^10x: ' | sed -n 2p | awk '{ print $(NF - 1) }')
growth100=$(line bench_fit "$fit" '^growth 1x-4s -> 100x-4s' | sed -E 's/.*sw_fit_run ([0-9.]+)x.*/\1/')
fit100=$(printf '%s\n' "$fit" | grep -E -A 1 '^100x-4s: ' | sed -n 2p | awk '{ print $(NF - 1) }')

# bench_runtime: the per-character-frame table's rows, columns channels, quat, additive, ratio
rows=$(printf '%s\n' "$runtime" | grep -E '^(1|100|10000), ' || true)
[ -n "$rows" ] || { echo "bench-table.sh: no per-character rows in bench_runtime's output; the script needs updating" >&2; exit 1; }
range() { # min-max of column $1 (counted from the end of the row: 1 = last)
  printf '%s\n' "$rows" | awk -v k="$1" '{ v = $(NF - k + 1); sub(/x$/, "", v); v += 0
    if (NR == 1 || v < lo) lo = v; if (NR == 1 || v > hi) hi = v }
    END { if (lo == hi) printf "%g", lo; else printf "%g-%g", lo, hi }'
}
channels=$(range 6)
quat=$(range 5)
additive=$(range 4)
straight=$(range 1)
bind=$(line bench_runtime "$runtime" '^bind ' | sed -E 's/.*best ([0-9.]+) us.*/\1/')
memory=$(line bench_runtime "$runtime" '^memory: ')
per_char=$(printf '%s\n' "$memory" | sed -E 's/.*character over a shared walk ([0-9]+) bytes.*/\1/')
walk_kb=$(printf '%s\n' "$memory" | sed -E 's/.*the shared walk ([0-9]+) bytes.*/\1/' | awk '{ printf "%.0f", $1 / 1024 }')
scratch_kb=$(printf '%s\n' "$memory" | sed -E 's/.*\(\+ ([0-9]+) bytes of scratch.*/\1/' | awk '{ printf "%.0f", $1 / 1024 }')

cat <<EOF
Measured by \`scripts/bench-table.sh\` on $cpu ($cores cores, shared with other work), $compiler,
${build_type:-default} build, $(date +%Y-%m-%d). In-process times are CPU time of one thread (bench_bvh, bench_fit),
the fresh process is timed by the wall clock; bench_runtime's figures are its own (best of several runs).

| program | measures | figure |
| --- | --- | --- |
| \`build/tests/bench_bvh\` | BVH reading over the $nfiles CMU files ($mb MB, $numbers numbers), every value exact | $read_rate MB/s, ${ratio}x a bare strtod scan in the same run (goals 600 MB/s, 4x) |
| \`build/tests/bench_fit\` | the fit on the default set ($samples1) | $fit1 s in process; \`slopewalk fit\` in a fresh process $fresh_wall s wall ($fresh_cpu s CPU, $fresh_faults page faults; goal 0.5 s wall) |
| | the fit as the people grow | 10x the people: $fit10 s, ${growth10}x (goal 10.5x); 100x with 4 s clips: $fit100 s, ${growth100}x the 4 s default set |
| \`build/tests/bench_runtime\` | update + pose per character-frame, 66 channels, 1 to 10,000 characters | channels $channels ns, quaternions $quat ns, additive $additive ns; ${straight}x a straightforward per-component sum |
| | binding a cycle (\`sw_walk_create\`) | $bind us |
| | memory | $per_char bytes per character over a shared walk; a walk $walk_kb KB, plus $scratch_kb KB of scratch while it binds |
EOF
