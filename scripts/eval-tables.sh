#!/bin/sh
# Prints, in Markdown, the tables docs/evaluation.md carries ("Results"): the evaluation
# of the default generated set (slopewalk gen defaults: 6 people x -20..20 deg x 20 s) and of
# the CMU-derived set (4 real walkers, slope walks derived by offline/eval/derive.c) with its
# truth walks, for the documented response and the second one; with the real ramp-walking
# curves beside the project (../shared/data/camargo2021), the evaluation on the ten real people
# with its oracle floor, the default model's realism table, and the individual-differences
# study. With VARIANTS=1 also every alignment variant side by side (docs/alignment.md; some
# minutes more). The first lines name the CPU, the system, the compiler and the commit, and
# say what the slope walks of the sets are.
# usage: [VARIANTS=1] scripts/eval-tables.sh [BUILD_DIR] [CMU_DIR] [CURVES_DIR]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
cmu=${2:-"$root/../shared/data/cmu"}
curves=${3:-"$root/../shared/data/camargo2021"}
tool="$build/slopewalk"
[ -x "$tool" ] || { echo "eval-tables.sh: no $tool; build first (cmake -B build && cmake --build build)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cc=$(sed -n 's/^CMAKE_C_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt" 2>/dev/null)
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt" 2>/dev/null)
cpu=$(sed -n 's/^model name[[:space:]]*:[[:space:]]*//p' /proc/cpuinfo 2>/dev/null | head -n 1)
[ -n "$cpu" ] || cpu=$(uname -p 2>/dev/null || echo 'unknown CPU')
echo "Measured on $cpu ($(nproc 2>/dev/null || echo '?') cores), $(uname -srm)," \
     "compiled by $("${cc:-cc}" --version 2>/dev/null | head -n 1) (${build_type:-no build type})," \
     "slopewalk $("$tool" --version | cut -d' ' -f2), commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')."
echo
echo "No slope walk here is a motion capture: the generated set's are synthetic (the generator's, legs"
echo "calibrated to real ramp walking), the CMU-derived set's are synthetic (real level walks plus a"
echo "made-up slope response), and the ten real people's legs follow each person's measured sagittal"
echo "curves on the built-in character, the rest of the body filled in."
echo

"$tool" gen --quiet --contacts --extra-people 1 -o "$work/gen"
echo "### Default generated set (6 people, -20..20 deg, 20 s each)"
echo
"$tool" eval --quiet --markdown "$work/gen/manifest.tsv"
if [ "${VARIANTS:-0}" = 1 ]; then
  echo
  "$tool" eval --quiet --markdown --variants "$work/gen/manifest.tsv"
fi

if [ -d "$cmu" ]; then
  "$tool" eval --derive-cmu "$cmu" "$work/cmu" 2>/dev/null
  "$tool" eval --derive-cmu "$cmu" "$work/cmu2" --second-response 2>/dev/null
  echo
  echo "### CMU-derived set (real level walks of CMU subjects 35, 37, 38, 39; slope walks derived)"
  echo
  "$tool" eval --quiet --markdown --truth "$work/cmu/truth.tsv" "$work/cmu/manifest.tsv"
  echo
  echo "### CMU-derived set, the second response (mid-stance and early swing)"
  echo
  "$tool" eval --quiet --markdown --truth "$work/cmu2/truth.tsv" "$work/cmu2/manifest.tsv"
  if [ "${VARIANTS:-0}" = 1 ]; then
    for set in cmu cmu2; do
      echo
      "$tool" eval --quiet --markdown --variants --truth "$work/$set/truth.tsv" "$work/$set/manifest.tsv"
    done
  fi
else
  echo "eval-tables.sh: $cmu is absent; the CMU-derived tables are skipped" >&2
fi

if [ -f "$curves/people.json" ] && [ -f "$curves/curves.csv" ]; then
  "$tool" gen --quiet --contacts --from-curves "$curves/people.json" -o "$work/real"
  echo
  echo "### Ten real people (Camargo et al. 2021: level, incline and decline walks from their own curves)"
  echo
  "$tool" eval --quiet --markdown "$work/real/manifest.tsv"
  echo
  echo "The same with the paper's alignment (DTW, slope walks direct, the medoid cycle):"
  echo
  "$tool" eval --quiet --markdown --alignment dtw --slope-walks direct --cycles medoid "$work/real/manifest.tsv" |
    sed -n '/In true phase/,/the oracle adds/p' | sed 1,2d
  if [ "${VARIANTS:-0}" = 1 ]; then
    echo
    "$tool" eval --quiet --markdown --variants --no-extrapolation "$work/real/manifest.tsv"
  fi
  "$tool" fit --quiet "$work/gen/manifest.tsv" -o "$work/default.swm"
  echo
  echo "### The default model against real ramp walking (slopewalk compare)"
  echo
  "$tool" compare --quiet --markdown "$work/default.swm" "$work/gen/manifest.tsv" "$curves/curves.csv"
  if [ -x "$build/tests/study_individual" ]; then
    echo
    echo "### Individual differences (ten real people, curve space)"
    echo
    "$build/tests/study_individual" "$curves/people.json"
  fi
else
  echo "eval-tables.sh: $curves is absent; the real-people tables are skipped" >&2
fi
