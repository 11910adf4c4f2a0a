/* slopewalk info FILE.bvh: what the reader found. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out, "usage: slopewalk info [--lenient] FILE.bvh\n\n"
                 "Prints the hierarchy (joints with their parents and channel layouts), the channel\n"
                 "count, the frame count, the frame time and the duration of a BVH file. On a\n"
                 "malformed file prints FILE:LINE:COLUMN: reason and exits with status 1.\n\n"
                 "  --lenient  accept a file with fewer frame lines than 'Frames:' declares\n");
}

/* "Xposition Yposition Zposition Zrotation ..." shortened to "pos XYZ, rot ZXY". */
static void describe_channels(const sw_joint *joint, char *buf, size_t size) {
    char pos[7] = "", rot[7] = "";
    size_t np = 0, nr = 0;
    for (int c = 0; c < joint->channel_count; c++) {
        sw_channel_type t = joint->channels[c];
        if (t <= SW_CHANNEL_ZPOSITION) pos[np++] = (char)('X' + (t - SW_CHANNEL_XPOSITION));
        else rot[nr++] = (char)('X' + (t - SW_CHANNEL_XROTATION));
    }
    pos[np] = rot[nr] = '\0';
    if (np && nr) snprintf(buf, size, "pos %s, rot %s", pos, rot);
    else if (np) snprintf(buf, size, "pos %s", pos);
    else if (nr) snprintf(buf, size, "rot %s", rot);
    else snprintf(buf, size, "none");
}

int sw_cmd_info(int argc, char **argv) {
    sw_bvh_read_options options = {0};
    const char *path = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            help(stdout);
            return SW_EXIT_OK;
        } else if (strcmp(argv[i], "--lenient") == 0) {
            options.allow_missing_frames = 1;
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            fprintf(stderr, "slopewalk info: unknown option '%s'\n", argv[i]);
            return SW_EXIT_USAGE;
        } else if (path) {
            fprintf(stderr, "slopewalk info: one file at a time ('%s' and '%s')\n", path, argv[i]);
            return SW_EXIT_USAGE;
        } else {
            path = argv[i];
        }
    }
    if (!path) {
        help(stderr);
        return SW_EXIT_USAGE;
    }

    sw_bvh bvh;
    sw_error err;
    sw_result r = sw_bvh_read_file(path, &options, &bvh, &err);
    if (r != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    const sw_skeleton *s = &bvh.skeleton;
    printf("file:       %s\n", path);
    printf("joints:     %d\n", s->joint_count);
    printf("channels:   %d\n", s->channel_count);
    printf("frames:     %d\n", bvh.frame_count);
    printf("frame time: %.9g s (%.6g fps)\n", bvh.frame_time, 1.0 / bvh.frame_time);
    printf("duration:   %.4f s (frames x frame time)\n", bvh.frame_count * bvh.frame_time);
    sw_up_detection up;
    if (sw_bvh_detect_up(&bvh, &up) == SW_OK) {
        if (up.feet_found)
            printf("up axis:    %s (legs hang along (%.3f, %.3f, %.3f); the tools read %s)\n", sw_up_axis_name(up.axis),
                   up.hang[0], up.hang[1], up.hang[2], up.axis == SW_UP_Z ? "it as Y up" : "it as it is");
        else
            printf("up axis:    unknown (no feet found by name); the tools read it as it is\n");
    }
    printf("\n  %3s  %-28s %-20s %s\n", "#", "joint", "parent", "channels");
    for (int j = 0; j < s->joint_count; j++) {
        const sw_joint *joint = &s->joints[j];
        int depth = 0;
        for (int p = joint->parent; p >= 0; p = s->joints[p].parent) depth++;
        char name[SW_NAME_MAX + 64], channels[32];
        snprintf(name, sizeof name, "%*s%s", depth > 12 ? 12 : depth, "", joint->name);
        describe_channels(joint, channels, sizeof channels);
        printf("  %3d  %-28s %-20s %s%s\n", j, name, joint->parent >= 0 ? s->joints[joint->parent].name : "-",
               channels, joint->has_end_site ? " + end site" : "");
    }
    sw_bvh_free(&bvh);
    return SW_EXIT_OK;
}
