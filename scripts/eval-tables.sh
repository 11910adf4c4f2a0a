#!/bin/sh
# Regenerates the two evaluation tables the README quotes (docs/evaluation.md), in Markdown:
# the default generated set (slopewalk gen defaults: 6 people x 0-20 deg x 20 s) and the
# CMU-derived set (4 real walkers, slope walks derived by offline/eval/derive.c).
# usage: scripts/eval-tables.sh [BUILD_DIR] [CMU_DIR]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
cmu=${2:-"$root/../shared/data/cmu"}
tool="$build/slopewalk"
[ -x "$tool" ] || { echo "eval-tables.sh: no $tool; build first (cmake -B build && cmake --build build)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$tool" gen --quiet -o "$work/gen"
echo "### Default generated set (6 people, 0-20 deg, 20 s each)"
echo
"$tool" eval --quiet --markdown "$work/gen/manifest.tsv"

if [ -d "$cmu" ]; then
  "$tool" eval --derive-cmu "$cmu" "$work/cmu" 2>/dev/null
  echo
  echo "### CMU-derived set (real level walks of CMU subjects 35, 37, 38, 39; slope walks derived)"
  echo
  "$tool" eval --quiet --markdown "$work/cmu/manifest.tsv"
else
  echo "eval-tables.sh: $cmu is absent; the CMU-derived table is skipped" >&2
fi
