#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then builds and runs tests/consumer against
# it twice: through find_package(slopewalk CONFIG) and through pkg-config.
#   run.sh BUILD_DIR MODEL
set -euo pipefail
build=$1
model=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
libdir=$(ls -d "$work"/prefix/lib*/ | head -n 1)

cmake -S "$here" -B "$work/cmake-build" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/cmake-build" >/dev/null
LD_LIBRARY_PATH="$libdir" "$work/cmake-build/consumer" "$model"

PKG_CONFIG_PATH="$libdir/pkgconfig" cc -std=c11 -Wall -Wextra -o "$work/consumer-pc" "$here/main.c" \
  $(PKG_CONFIG_PATH="$libdir/pkgconfig" pkg-config --cflags --libs slopewalk)
LD_LIBRARY_PATH="$libdir" "$work/consumer-pc" "$model"
echo "consumer: built and ran through CMake and pkg-config"
