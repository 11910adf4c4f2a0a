/* Known right-foot contacts of a clip: the `<clip>.contacts` file that the generator (and any
 * capture with gait events) writes beside it, read for the fit, the synthesis and the
 * evaluation, where the contacts then replace detection (sw_cycle_options.right_contacts). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/motion.h"
#include "io/error_internal.h"
#include "io/fs.h"

sw_result sw_gait_contacts_read(const char *clip_path, int **out_frames, int *out_count, sw_error *err) {
    sw__error_clear(err);
    if (out_frames) *out_frames = NULL;
    if (out_count) *out_count = 0;
    if (!clip_path || !out_frames || !out_count) return SW_ERROR_INVALID_ARGUMENT;
    char path[4096];
    if (snprintf(path, sizeof path, "%s.contacts", clip_path) >= (int)sizeof path) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, clip_path, 0, 0, "the path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    FILE *probe = fopen(path, "rb");
    if (!probe) return SW_OK; /* no known contacts */
    fclose(probe);
    char *data;
    size_t size;
    sw_result r = sw__read_file(path, (size_t)SW_BVH_MAX_FRAMES * 12, &data, &size, err);
    if (r != SW_OK) return r;
    int *frames = NULL, count = 0, capacity = 0, line = 0;
    for (char *p = data, *next; r == SW_OK && p && *p; p = next) {
        line++;
        char *nl = strchr(p, '\n');
        next = nl ? nl + 1 : NULL;
        if (nl) *nl = '\0';
        size_t len = strlen(p);
        if (len && p[len - 1] == '\r') p[--len] = '\0';
        if (len == 0 || p[0] == '#') continue;
        char *end;
        long v = strtol(p, &end, 10);
        if (end == p || *end != '\0' || v < 0 || v >= SW_BVH_MAX_FRAMES || (count && v <= frames[count - 1])) {
            sw__error_set(err, SW_ERROR_BAD_NUMBER, path, line, 0,
                          "expected a frame index after the previous one, found '%.40s'", p);
            r = SW_ERROR_BAD_NUMBER;
            break;
        }
        if (count == capacity) {
            capacity = capacity ? 2 * capacity : 64;
            int *grown = realloc(frames, (size_t)capacity * sizeof *grown);
            if (!grown) {
                sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, path, line, 0, "out of memory");
                r = SW_ERROR_OUT_OF_MEMORY;
                break;
            }
            frames = grown;
        }
        frames[count++] = (int)v;
    }
    free(data);
    if (r != SW_OK) {
        free(frames);
        return r;
    }
    *out_frames = frames;
    *out_count = count;
    return SW_OK;
}
