/* slopewalk summary MANIFEST: read every file a manifest lists and print what is there. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out, "usage: slopewalk summary MANIFEST.tsv\n\n"
                 "Reads the manifest (subject, parameter, path) and every BVH file it lists, and\n"
                 "prints one line per file and the totals. Exits 1 when any file fails to read,\n"
                 "after printing every failure.\n");
}

int sw_cmd_summary(int argc, char **argv) {
    const char *path = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            help(stdout);
            return SW_EXIT_OK;
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            fprintf(stderr, "slopewalk summary: unknown option '%s'\n", argv[i]);
            return SW_EXIT_USAGE;
        } else if (path) {
            fprintf(stderr, "slopewalk summary: one manifest at a time\n");
            return SW_EXIT_USAGE;
        }
        path = argv[i];
    }
    if (!path) {
        help(stderr);
        return SW_EXIT_USAGE;
    }
    sw_manifest manifest;
    sw_error err;
    if (sw_manifest_read(path, &manifest, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    printf("%-10s %12s %8s %8s %10s %7s %9s  %s\n", "subject", manifest.parameter, "joints", "channels",
           "frames", "fps", "seconds", "file");
    int failed = 0, joints = -1, channels = -1, mismatched = 0;
    long long frames = 0;
    double seconds = 0;
    for (int i = 0; i < manifest.row_count; i++) {
        const sw_manifest_row *row = &manifest.rows[i];
        sw_bvh bvh;
        if (!sw_cli_read_clip("summary", row->path, NULL, SW_UP_UNKNOWN, &bvh, NULL)) {
            failed++;
            continue;
        }
        const sw_skeleton *s = &bvh.skeleton;
        if (joints < 0) {
            joints = s->joint_count;
            channels = s->channel_count;
        } else if (joints != s->joint_count || channels != s->channel_count) {
            mismatched++;
        }
        double duration = bvh.frame_count * bvh.frame_time;
        printf("%-10s %12g %8d %8d %10d %7.4g %9.3f  %s\n", row->subject, row->value, s->joint_count,
               s->channel_count, bvh.frame_count, 1.0 / bvh.frame_time, duration, row->path);
        frames += bvh.frame_count;
        seconds += duration;
        sw_bvh_free(&bvh);
    }
    int subjects = 0, values = 0;
    for (int i = 0; i < manifest.row_count; i++) {
        int seen_s = 0, seen_v = 0;
        for (int k = 0; k < i; k++) {
            seen_s |= strcmp(manifest.rows[k].subject, manifest.rows[i].subject) == 0;
            seen_v |= manifest.rows[k].value == manifest.rows[i].value;
        }
        subjects += !seen_s;
        values += !seen_v;
    }
    printf("\n%d files (%d read, %d failed), %d subjects, %d values of %s, %lld frames, %.1f s of motion\n",
           manifest.row_count, manifest.row_count - failed, failed, subjects, values, manifest.parameter,
           frames, seconds);
    if (mismatched)
        printf("warning: %d files have another joint or channel count than the first file\n", mismatched);
    sw_manifest_free(&manifest);
    return failed ? SW_EXIT_FAILURE : SW_EXIT_OK;
}
