#!/usr/bin/env bash
# The README's "From an engine" snippet, taken from README.md as it stands (so the README
# cannot drift from the API), compiled exactly as written, as C11 and as C++17 with
# -Wall -Wextra -pedantic (and -Wold-style-cast in C++, for the header's macros), warnings as
# errors; then linked against the static runtime and run on the model fixture: the pose it
# writes must be all finite numbers.
#   readme_snippet.sh README.md INCLUDE_DIR LIBSLOPEWALK_A MODEL.swm
# The snippet's #include lines go to the top of the file; the rest becomes the body of a
# function whose parameters are the names the snippet takes from its surroundings: the level
# cycle (cycle, C, frames), the frame's dt and slope, and the output buffer (channels).
set -euo pipefail
readme=$1
include=$2
archive=$3
model=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

awk '/^## From an engine/ {section = 1; next}
     section && /^## / {exit}
     section && /^```c$/ {inside = 1; next}
     inside && /^```$/ {exit}
     inside {print}' "$readme" >"$work/snippet.txt"
[ -s "$work/snippet.txt" ] || { echo "readme_snippet: no \`\`\`c block under '## From an engine' in $readme" >&2; exit 1; }
grep -c '' "$work/snippet.txt" | sed 's/^/readme_snippet: snippet of /; s/$/ lines/'

{
    grep '^#include' "$work/snippet.txt"
    cat <<'C'
#ifdef __cplusplus
extern "C" {
#endif
void readme_snippet(const float *cycle, size_t C, int frames, float dt, float terrain_slope_deg, float *channels);
#ifdef __cplusplus
}
#endif
void readme_snippet(const float *cycle, size_t C, int frames, float dt, float terrain_slope_deg, float *channels) {
C
    grep -v '^#include' "$work/snippet.txt"
    echo "}"
} >"$work/snippet.c"

cat >"$work/main.c" <<'C'
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <slopewalk/slopewalk.h>

void readme_snippet(const float *cycle, size_t C, int frames, float dt, float terrain_slope_deg, float *channels);

/* A level cycle in the model's layout (smooth channels, closing frame = first; 24 frames, which
 * the fixture model's DTW run limit can stretch its reference onto), then the
 * snippet: it loads walk.swm from the working directory. */
int main(void) {
    sw_model *model;
    if (sw_model_load_file("walk.swm", NULL, &model) != SW_OK) return 2;
    sw_model_info info;
    sw_model_get_info(model, &info);
    sw_model_destroy(model);
    enum { N = 24 };
    size_t C = (size_t)info.channel_count;
    float *cycle = malloc(N * C * sizeof *cycle), *channels = malloc(C * sizeof *channels);
    if (!cycle || !channels) return 2;
    for (int f = 0; f < N; f++)
        for (size_t c = 0; c < C; c++) cycle[(size_t)f * C + c] = 15.0f * sinf(6.2831853f * (float)f / (N - 1) + (float)c);
    for (size_t c = 0; c < C; c++) channels[c] = NAN;
    readme_snippet(cycle, C, N, 1.0f / 60.0f, 10.0f, channels);
    size_t finite = 0;
    for (size_t c = 0; c < C; c++) finite += isfinite(channels[c]) ? 1 : 0;
    printf("readme_snippet: ran; %zu of %zu pose channels written\n", finite, C);
    free(cycle);
    free(channels);
    return finite == C ? 0 : 1;
}
C

cc -std=c11 -Wall -Wextra -pedantic -Werror -I"$include" -c "$work/snippet.c" -o "$work/snippet_c.o"
c++ -std=c++17 -Wall -Wextra -pedantic -Wold-style-cast -Werror -I"$include" -x c++ -c "$work/snippet.c" \
    -o "$work/snippet_cxx.o"
echo "readme_snippet: compiles warning-free as C11 and as C++17"
cc -std=c11 -Wall -Wextra -Werror -I"$include" -DSW_STATIC -c "$work/main.c" -o "$work/main.o"
cc "$work/main.o" "$work/snippet_c.o" "$archive" -lm -o "$work/run_c"
c++ "$work/main.o" "$work/snippet_cxx.o" "$archive" -lm -o "$work/run_cxx"
cp "$model" "$work/walk.swm"
(cd "$work" && ./run_c && ./run_cxx)
