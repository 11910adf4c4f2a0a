#!/usr/bin/env bash
# The shared runtime's binary interface, checked on the built library (docs/runtime.md, "ABI
# rules"):
# - it exports exactly the functions slopewalk.h declares with SW_API: no sw__ helper, no
#   other symbol;
# - its soname carries MAJOR.MINOR while the major version is 0 (MAJOR alone from 1.0);
# - the header's version macros are the project's version;
# - the header stands alone: it compiles with only its own directory added to the include
#   path, as C11 and as C++17 (with -Wold-style-cast for its macros), warning-free, and pulls
#   in no cglm.
#   abi_exports.sh LIBRARY.so INCLUDE_DIR PROJECT_VERSION
set -euo pipefail
lib=$1
include=$2
version=$3
header="$include/slopewalk/slopewalk.h"
fail() {
    echo "abi_exports: $*" >&2
    exit 1
}

declared=$(grep -E '^SW_API ' "$header" | sed -E 's/^SW_API [^(]*[ *]([a-z_0-9]+)\(.*/\1/' | sort)
[ -n "$declared" ] || fail "no SW_API declaration found in $header"
exported=$(nm -D --defined-only "$lib" | awk '{print $3}' | sort)
kinds=$(nm -D --defined-only "$lib" | awk '$2 != "T" {print $2, $3}')
[ -z "$kinds" ] || fail "exports that are not functions: $kinds"
if [ "$declared" != "$exported" ]; then
    echo "abi_exports: declared (<) and exported (>) differ:" >&2
    diff <(echo "$declared") <(echo "$exported") >&2 || true
    exit 1
fi
echo "abi_exports: $(echo "$exported" | wc -l) functions exported, each declared SW_API in slopewalk.h"

major=${version%%.*}
rest=${version#*.}
minor=${rest%%.*}
patch=${rest#*.}
if [ "$major" = 0 ]; then want="libslopewalk.so.$major.$minor"; else want="libslopewalk.so.$major"; fi
soname=$(readelf -d "$lib" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')
[ "$soname" = "$want" ] || fail "soname '$soname', expected '$want' for version $version"
echo "abi_exports: soname $soname"

for part in "MAJOR $major" "MINOR $minor" "PATCH $patch"; do
    set -- $part
    grep -Eq "^#define SW_VERSION_$1 $2\$" "$header" || fail "slopewalk.h's SW_VERSION_$1 is not $2 (the project is $version)"
done
echo "abi_exports: header version $version"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '#include <slopewalk/slopewalk.h>\nint main(void) { return sw_version() == SW_VERSION ? 0 : 1; }\n' > "$work/use.c"
cc -std=c11 -Wall -Wextra -Wpedantic -Werror -I "$include" -fsyntax-only "$work/use.c" ||
    fail "slopewalk.h does not compile alone as C11"
if cc -std=c11 -I "$include" -E "$work/use.c" | grep -q cglm; then fail "slopewalk.h includes cglm"; fi
if command -v c++ >/dev/null 2>&1; then
    cp "$work/use.c" "$work/use.cpp"
    c++ -std=c++17 -Wall -Wextra -Wpedantic -Wold-style-cast -Werror -I "$include" -fsyntax-only "$work/use.cpp" ||
        fail "slopewalk.h does not compile as C++17"
    echo "abi_exports: slopewalk.h compiles alone as C11 and C++17, without cglm"
else
    echo "abi_exports: slopewalk.h compiles alone as C11, without cglm (no C++ compiler here)"
fi
