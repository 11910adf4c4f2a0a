#!/usr/bin/env bash
# Set-up shared by the README's two commands: install the Debian packages the build needs
# (when we may: root, or sudo without a password), then configure and build.
#   scripts/setup.sh BUILD_DIR [extra cmake arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${1:-build}
shift || true

# libstb-dev: the demo's text overlay; xvfb and xauth: the window test under a virtual display;
# g++: the README snippet compiled as C++; assimp-utils: the BVH cross-check against assimp.
packages=(gcc g++ cmake make pkg-config libcglm-dev check assimp-utils libglfw3-dev libosmesa6-dev libpng-dev libstb-dev xvfb xauth)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    sudo=()
  elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    sudo=(sudo -n)
  else
    echo "slopewalk setup: missing Debian packages: ${missing[*]}" >&2
    echo "slopewalk setup: install them with: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
  echo "slopewalk setup: installing ${missing[*]}" >&2
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
cmake --build "$build_dir" -j "$jobs"
