#!/bin/sh
# Regenerates offline/gen/gen_calibration.c, the built-in generator's gait model, from the real
# ramp-walking curves beside the project (Camargo et al. 2021: pooled means in curves.csv, ten
# people's own curves in people.json; docs/generator.md, "Calibration"). The data stay outside
# the repository; only the fitted model's coefficients and spreads are written.
# usage: scripts/calibrate-generator.sh [BUILD_DIR] [DATA_DIR]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
data=${2:-"$root/../shared/data/camargo2021"}
tool="$build/slopewalk"
[ -x "$tool" ] || { echo "calibrate-generator.sh: no $tool; build first" >&2; exit 1; }
out="$root/offline/gen/gen_calibration.c"
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
# the data are named relative to the repository, so the file does not depend on where it was made
cd "$root"
rel=$(realpath -s --relative-to="$root" "$data")
"$tool" gen --calibrate "$rel/curves.csv" "$rel/people.json" >"$tmp"
mv "$tmp" "$out"
trap - EXIT
echo "wrote $out"
