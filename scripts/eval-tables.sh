#!/bin/sh
# Regenerates the evaluation tables the README and docs/evaluation.md quote, in Markdown: the
# default generated set (slopewalk gen defaults: 6 people x 0-20 deg x 20 s) and the CMU-derived
# set (4 real walkers, slope walks derived by offline/eval/derive.c) with its truth walks, for the
# documented response and the second one. With VARIANTS=1 also every alignment variant side by
# side (docs/alignment.md; about two minutes more).
# usage: [VARIANTS=1] scripts/eval-tables.sh [BUILD_DIR] [CMU_DIR]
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
