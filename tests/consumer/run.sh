#!/usr/bin/env bash
# Builds and runs tests/consumer (main.c against the runtime, offline.c against the offline
# library) one way an engine links slopewalk:
#   run.sh install-cmake   BUILD_DIR SOURCE_DIR MODEL  installed prefix, find_package; no pkg-config
#   run.sh build-tree      BUILD_DIR SOURCE_DIR MODEL  slopewalk_DIR=BUILD_DIR
#   run.sh subdirectory    BUILD_DIR SOURCE_DIR MODEL  add_subdirectory(SOURCE_DIR)
#   run.sh pkgconfig-shared BUILD_DIR SOURCE_DIR MODEL installed prefix, slopewalk.pc
#   run.sh pkgconfig-static BUILD_DIR SOURCE_DIR MODEL installed prefix, slopewalk-static.pc and
#                                                      slopewalk-offline.pc
#   run.sh missing-cglm    BUILD_DIR SOURCE_DIR MODEL  configuring slopewalk where cglm cannot be
#                                                      found fails with a message naming cglm
# Each checks what it links (the shared library by its soname, or no libslopewalk at all) and
# runs the programs.
set -euo pipefail
mode=$1
build=$(cd "$2" && pwd)
source=$(cd "$3" && pwd)
model=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
    echo "consumer $mode: $*" >&2
    exit 1
}
soname=$(readelf -d "$build/libslopewalk.so" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')

# needs PROGRAM yes|no: whether PROGRAM must load libslopewalk.so at run time.
needs() {
    if readelf -d "$1" | grep -q "NEEDED.*\[libslopewalk\.so"; then linked=yes; else linked=no; fi
    [ "$linked" = "$2" ] || fail "$(basename "$1"): links the shared library: $linked, expected $2"
    if [ "$2" = yes ]; then
        readelf -d "$1" | grep -q "NEEDED.*\[$soname\]" || fail "$(basename "$1") does not need $soname"
    fi
}

install_prefix() {
    cmake --install "$build" --prefix "$work/prefix" >/dev/null
    libdir=$(ls -d "$work"/prefix/lib*/ | head -n 1)
    libdir=${libdir%/}
}

cmake_consumer() { # extra configure arguments...
    cmake -S "$here" -B "$work/consumer" "$@" >"$work/configure.log" 2>&1 || { cat "$work/configure.log" >&2; fail "configure failed"; }
    cmake --build "$work/consumer" -j 2 >"$work/build.log" 2>&1 || { cat "$work/build.log" >&2; fail "build failed"; }
    needs "$work/consumer/consumer" yes
    needs "$work/consumer/consumer_static" no
    needs "$work/consumer/consumer_offline" no
    LD_LIBRARY_PATH=${libdir:-} "$work/consumer/consumer" "$model"
    "$work/consumer/consumer_static" "$model"
    "$work/consumer/consumer_offline"
}

case $mode in
install-cmake)
    install_prefix
    # A consumer of the package needs no cglm and no pkg-config: the package files name neither,
    # and find_package works with pkg-config switched off.
    if grep -il "cglm\|pkgconfig\|pkg_check" "$libdir"/cmake/slopewalk/*.cmake; then fail "the installed package refers to cglm or pkg-config"; fi
    cmake_consumer -DSW_CONSUMER_MODE=package -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON
    # The installed offline headers compile from the prefix alone, each on its own (a header
    # left out of the install rules fails here), without cglm's include path.
    for h in "$work"/prefix/include/slopewalk/slopewalk_offline.h "$work"/prefix/include/slopewalk/offline/*.h; do
        echo "#include \"${h#"$work"/prefix/include/}\"" | cc -std=c11 -Wall -Wextra -Werror -fsyntax-only -x c - \
            -I"$work/prefix/include"
    done
    ;;
build-tree)
    [ -f "$build/slopewalkTargets.cmake" ] || fail "$build has no slopewalkTargets.cmake"
    cmake_consumer -DSW_CONSUMER_MODE=package -Dslopewalk_DIR="$build" -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON
    # The build tree's pkg-config file points at the source tree's header.
    inc=$(PKG_CONFIG_PATH="$build" pkg-config --variable=includedir slopewalk)
    [ -f "$inc/slopewalk/slopewalk.h" ] || fail "build/slopewalk.pc's includedir $inc has no slopewalk/slopewalk.h"
    ;;
subdirectory)
    cmake_consumer -DSW_CONSUMER_MODE=subdirectory -DSLOPEWALK_SOURCE_DIR="$source"
    ;;
pkgconfig-shared)
    install_prefix
    export PKG_CONFIG_PATH="$libdir/pkgconfig"
    libs=$(pkg-config --libs slopewalk)
    case " $libs " in *cglm*) fail "pkg-config --libs slopewalk names cglm: $libs" ;; esac
    [ -z "$(pkg-config --print-requires slopewalk)" ] || fail "slopewalk.pc requires other modules"
    # main.c calls sinf itself, hence its own -lm.
    # shellcheck disable=SC2046
    cc -std=c11 -Wall -Wextra -Werror -o "$work/consumer" "$here/main.c" $(pkg-config --cflags --libs slopewalk) -lm
    needs "$work/consumer" yes
    LD_LIBRARY_PATH="$libdir" "$work/consumer" "$model"
    ;;
pkgconfig-static)
    install_prefix
    export PKG_CONFIG_PATH="$libdir/pkgconfig"
    # shellcheck disable=SC2046
    cc -std=c11 -Wall -Wextra -Werror -o "$work/consumer" "$here/main.c" $(pkg-config --static --cflags --libs slopewalk-static)
    # shellcheck disable=SC2046
    cc -std=c11 -Wall -Wextra -Werror -o "$work/consumer_offline" "$here/offline.c" \
        $(pkg-config --static --cflags --libs slopewalk-offline)
    needs "$work/consumer" no
    needs "$work/consumer_offline" no
    "$work/consumer" "$model"
    "$work/consumer_offline"
    # The shared module's private libraries are what a static link of it adds.
    case " $(pkg-config --static --libs slopewalk) " in *" -lm "*) ;; *) fail "pkg-config --static slopewalk lacks -lm" ;; esac
    ;;
missing-cglm)
    mkdir "$work/empty"
    if cmake -S "$source" -B "$work/no-cglm" -DSW_BUILD_TESTS=OFF -DSW_BUILD_DEMO=OFF \
        -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_DISABLE_FIND_PACKAGE_cglm=ON \
        -DCMAKE_FIND_ROOT_PATH="$work/empty" -DCMAKE_FIND_ROOT_PATH_MODE_INCLUDE=ONLY >"$work/log" 2>&1; then
        fail "configured without cglm"
    fi
    grep -q "cglm was not found" "$work/log" || { cat "$work/log" >&2; fail "the error does not name cglm"; }
    grep -m1 "cglm was not found" "$work/log"
    echo "consumer missing-cglm: the configure error names cglm"
    exit 0
    ;;
*)
    fail "unknown mode (install-cmake, build-tree, subdirectory, pkgconfig-shared, pkgconfig-static)"
    ;;
esac
echo "consumer $mode: built, linked as expected and ran"
