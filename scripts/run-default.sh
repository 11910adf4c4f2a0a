#!/usr/bin/env bash
# The main job on the built-in default data: set up and build, generate the default synthetic
# walk set, read every file back and print a summary.
#   scripts/run-default.sh [OUTPUT_DIR]    (default: build/default-set)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
out=${1:-build/default-set}
tool=build/slopewalk

echo "== generating the default set into $out"
"$tool" gen --contacts -o "$out"
echo "== reading it back"
"$tool" summary "$out/manifest.tsv"
