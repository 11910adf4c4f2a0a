#!/bin/sh
# Regenerates the transfer tables the README quotes (docs/retarget.md, "Measured transfer"), in
# Markdown. For each skeleton layout the generator writes (slopewalk gen --skeleton): the same
# synthetic people as the default set (people 1-6, seed 1) plus six held-out people (7-12) on that
# layout, each walk with its known heel strikes (FILE.contacts). The default model (fitted on the
# built-in character's people 1-6) is retargeted onto the layout and predicts the held-out
# people's slope walks; so does a model fitted natively on the layout's people 1-6. The legs
# ratio is retargeted / native.
# usage: scripts/transfer-tables.sh [BUILD_DIR]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
tool="$build/slopewalk"
[ -x "$tool" ] || { echo "transfer-tables.sh: no $tool; build first (cmake -B build && cmake --build build)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The default model, as scripts/run-default.sh makes it.
"$tool" gen --quiet --contacts -o "$work/builtin"
"$tool" fit "$work/builtin/manifest.tsv" -o "$work/default.swm" >/dev/null 2>&1

for skeleton in cmu mixamo max; do
  set_dir="$work/$skeleton"
  "$tool" gen --quiet --contacts --skeleton "$skeleton" --people 12 -o "$set_dir"
  # people 1-6 train the native model; 7-12 are held out
  awk -F '\t' 'NR <= 2 || $1 ~ /^p[1-6]$/' "$set_dir/manifest.tsv" > "$set_dir/train.tsv"
  awk -F '\t' 'NR <= 2 || $1 ~ /^p([7-9]|1[0-2])$/' "$set_dir/manifest.tsv" > "$set_dir/test.tsv"
  rest=""
  [ "$skeleton" = mixamo ] && rest="--rest-frame 0" # its rest pose is frame 0 of every walk
  echo "#### $skeleton"
  echo
  # shellcheck disable=SC2086
  "$tool" eval --quiet "$set_dir/train.tsv" --transfer "$work/default.swm" --test "$set_dir/test.tsv" $rest
  echo
done
echo "Each cell: RMS joint-angle error over all rotation channels / over the legs (degrees) /"
echo "cycle-duration error (%), mean over 6 held-out people, on the layout's own channels."
