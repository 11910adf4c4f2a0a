#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then builds and runs tests/consumer against
# it twice: through find_package(slopewalk CONFIG) and through pkg-config; then compiles each
# installed offline header on its own.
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
# The offline headers as installed: the umbrella and each area header compile from the prefix
# alone (a header left out of the install rules fails here).
for h in "$work"/prefix/include/slopewalk/slopewalk_offline.h "$work"/prefix/include/slopewalk/offline/*.h; do
  echo "#include \"${h#"$work"/prefix/include/}\"" | cc -std=c11 -Wall -Wextra -Werror -fsyntax-only -x c - \
    -I"$work/prefix/include" $(pkg-config --cflags cglm)
done
echo "consumer: built and ran through CMake and pkg-config; the installed offline headers compile"
