/* How every command reads a BVH: the reader, then the clip put into the project's Y up
 * (detected unless --up says), with a warning naming the file when it looks Z up. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

int sw_arg_up(const char *cmd, const char *option, const char *text, sw_up_axis *out) {
    if (strcmp(text, "auto") == 0) *out = SW_UP_UNKNOWN;
    else if (strcmp(text, "y") == 0 || strcmp(text, "Y") == 0) *out = SW_UP_Y;
    else if (strcmp(text, "z") == 0 || strcmp(text, "Z") == 0) *out = SW_UP_Z;
    else {
        fprintf(stderr, "slopewalk %s: %s expects auto, y or z, not '%s'\n", cmd, option, text);
        return 0;
    }
    return 1;
}

void sw_cli_warn_up(const char *cmd, const char *path, const sw_up_detection *d) {
    if (d->axis != SW_UP_Z) return;
    fprintf(stderr,
            "slopewalk %s: warning: %s looks Z up (its legs hang along -Z, alignment %.3f), as Blender writes "
            "BVH; %s. --up z says so and silences this; --up y reads it as it is.\n",
            cmd, path, d->alignment, d->converted ? "read as Y up" : "taken as it is");
}

int sw_cli_read_clip(const char *cmd, const char *path, const sw_bvh_read_options *options, sw_up_axis up,
                     sw_bvh *out, sw_up_detection *detection) {
    sw_error err;
    sw_up_detection d;
    if (sw_bvh_read_file_oriented(path, options, up, out, &d, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return 0;
    }
    if (up == SW_UP_UNKNOWN) sw_cli_warn_up(cmd, path, &d);
    if (detection) *detection = d;
    return 1;
}
