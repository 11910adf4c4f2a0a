#!/usr/bin/env bash
# Regenerates the README's pictures, docs/images/*.png, from the default model with the
# headless renderer (OSMesa: no display needed); the CMU walk's figure needs ../shared/data/cmu:
#   scripts/render-figures.sh [BUILD_DIR]      (default: build)
# Uses BUILD_DIR/default-set (the default set plus one person outside it, x1_0.bvh) and
# BUILD_DIR/default.swm, and makes them first when they are missing.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
scripts/setup.sh "$build"

tool=$build/slopewalk
render=$build/demo/slopewalk-render
set_dir=$build/default-set
model=$build/default.swm
if [ ! -x "$render" ]; then
  echo "render-figures: $render was not built (the demo needs libosmesa6-dev, libpng-dev, libstb-dev)" >&2
  exit 1
fi
if [ ! -f "$set_dir/manifest.tsv" ] || [ ! -f "$set_dir/x1_0.bvh" ]; then
  echo "== generating the default set (and one out-of-set person) into $set_dir"
  "$tool" gen --quiet --contacts --extra-people 1 -o "$set_dir"
fi
if [ ! -f "$model" ] || [ "$set_dir/manifest.tsv" -nt "$model" ]; then
  echo "== fitting $model"
  "$tool" fit "$set_dir/manifest.tsv" -o "$model"
fi
echo "== rendering docs/images"
any=()
cmu=../shared/data/cmu/35_01.bvh # a real CMU walk on its own skeleton, through the retargeted model
if [ -f "$cmu" ]; then any=(--any "$cmu"); else echo "render-figures: $cmu is absent; slopes-other-skeleton.png is kept" >&2; fi
"$render" --model "$model" --walk "$set_dir/p1_0.bvh" --other "$set_dir/x1_0.bvh" "${any[@]}" -o docs/images
