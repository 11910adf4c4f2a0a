#!/usr/bin/env bash
# The main job on the built-in default data: set up and build; generate the default synthetic
# walk set (legs calibrated to real ramp walking, -20..20 deg); read it back; fit the model with
# its report; inspect the model; synthesize slope walks for a person in the set and one out of
# it; render the paper's figures headless; and, when the real ramp-walking curves lie beside the
# project (../shared/data/camargo2021), the model's realism table against them.
#   scripts/run-default.sh [OUTPUT_DIR]    (default: build/default-set)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
out=${1:-build/default-set}
tool=build/slopewalk
model=build/default.swm

echo "== 1. generating the default set into $out (synthetic treadmill walks calibrated to real ramp walking, docs/generator.md)"
"$tool" gen --quiet --contacts --extra-people 1 -o "$out"
echo "== 2. reading it back"
"$tool" summary "$out/manifest.tsv" | tail -n 3
curves=../shared/data/camargo2021/curves.csv
reference=()
[ -f "$curves" ] && reference=(--reference "$curves") # the report then shows the realism figures
echo "== 3. fitting the model (report in build/report)"
"$tool" fit "$out/manifest.tsv" -o "$model" --report build/report "${reference[@]}"
echo "== 4. the model"
"$tool" inspect "$model"
echo "== 5. synthesis through the runtime"
"$tool" synth "$model" "$out/p1_0.bvh" --slope 20 -o build/p1_synth_20.bvh
"$tool" synth "$model" "$out/x1_0.bvh" --slope 20 -o build/x1_synth_20.bvh
"$tool" synth "$model" "$out/x1_0.bvh" --slope 30 -o build/x1_synth_30.bvh
echo "== 6. rendering the paper's figures headless (OSMesa) into build/figures"
mkdir -p build/figures
build/demo/slopewalk-render --model "$model" --walk "$out/p1_0.bvh" --other "$out/x1_0.bvh" -o build/figures
if [ -f "$curves" ]; then
  echo "== 7. the model against real ramp walking ($curves; figures in build/report/realism.html)"
  "$tool" compare --quiet "$model" "$out/manifest.tsv" "$curves"
fi
echo "done: build/report/index.html shows the fit's figures, build/figures/*.png the walks;"
echo "      with a display, build/demo/slopewalk-demo opens the window"
