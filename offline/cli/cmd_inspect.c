/* slopewalk inspect MODEL [--json]: a model file in words (through the runtime's loader, so
 * what it shows is what an engine gets). */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out, "usage: slopewalk inspect MODEL.swm [--json]\n\n"
                 "Loads a model with the runtime's loader (validating everything) and prints its header\n"
                 "and sections: people, samples, parameter range, the components kept with r and line,\n"
                 "the cycle-time line, the size. --json prints the same as one JSON object.\n");
}

static const char *side_name(int side) { return side ? "downhill" : "uphill"; }

static void print_text(const sw_model *m, const char *path) {
    sw_model_info in;
    sw_model_get_info(m, &in);
    printf("model:          %s\n", path);
    printf("format version: %d\n", in.format_version);
    printf("size:           %zu bytes\n", in.file_size);
    printf("fitted on:      %d people, %d samples\n", in.people_count, in.sample_count);
    printf("parameter:      %s, data from %g to %g\n", in.parameter, in.parameter_min, in.parameter_max);
    printf("layout:         %d joints, %d channels, cycles of %d frames\n", in.joint_count, in.channel_count,
           in.frame_count);
    printf("reference:      a level cycle of %.4f s\n", in.reference_duration);
    printf("DTW:            band %.3g, slope factor %.3g, run limit %d%s\n", in.dtw_band, in.dtw_slope_factor,
           in.dtw_max_run, in.dtw_max_run ? "" : " (from the slope factor)");
    sw_model_alignment al;
    sw_model_get_alignment(m, &al);
    printf("alignment:      %s", sw_alignment_name((sw_alignment)al.method));
    if (al.method == SW_ALIGN_EVENTS_DTW) printf(" (band %.3g, %d smoothing passes)", al.events_band, al.events_smoothing);
    if (al.has_gait_events) {
        sw_model_joint r, l;
        sw_model_get_joint(m, al.right_foot, &r);
        sw_model_get_joint(m, al.left_foot, &l);
        printf("; gait events on %s and %s", r.name, l.name);
    } else {
        printf("; no gait events");
    }
    printf("\n");
    for (int s = 0; s < 2; s++) {
        sw_model_side side;
        if (sw_model_get_side(m, s, &side) != SW_OK) continue;
        printf("\n%s side: %d components\n", side_name(s), side.component_count);
        printf("  %-10s %8s %12s %12s\n", "component", "r", "intercept", "slope");
        for (int k = 0; k < side.component_count; k++)
            printf("  %-10d %8.4f %12.5g %12.5g\n", side.pca_index[k] + 1, side.r[k], side.intercept[k], side.slope[k]);
        printf("  cycle time: %.4f s %+.6f s per unit of %s\n", side.cycle_intercept, side.cycle_slope, in.parameter);
    }
}

static void print_json(const sw_model *m) {
    sw_model_info in;
    sw_model_get_info(m, &in);
    printf("{\n  \"format_version\": %d,\n  \"size_bytes\": %zu,\n  \"people\": %d,\n  \"samples\": %d,\n",
           in.format_version, in.file_size, in.people_count, in.sample_count);
    printf("  \"parameter\": {\"name\": ");
    sw_json_write_string(stdout, in.parameter);
    printf(", \"min\": %.10g, \"max\": %.10g},\n", in.parameter_min, in.parameter_max);
    printf("  \"joints\": %d,\n  \"channels\": %d,\n  \"frames\": %d,\n  \"reference_duration\": %.10g,\n",
           in.joint_count, in.channel_count, in.frame_count, in.reference_duration);
    printf("  \"dtw\": {\"band\": %.10g, \"slope_factor\": %.10g, \"max_run\": %d},\n", in.dtw_band,
           in.dtw_slope_factor, in.dtw_max_run);
    sw_model_alignment al;
    sw_model_get_alignment(m, &al);
    printf("  \"alignment\": {\"method\": \"%s\", \"gait_events\": %s, \"events_band\": %.10g, "
           "\"events_smoothing\": %d},\n",
           sw_alignment_name((sw_alignment)al.method), al.has_gait_events ? "true" : "false", al.events_band,
           al.events_smoothing);
    printf("  \"components\": [");
    int first = 1;
    for (int s = 0; s < 2; s++) {
        sw_model_side side;
        if (sw_model_get_side(m, s, &side) != SW_OK) continue;
        for (int k = 0; k < side.component_count; k++) {
            printf("%s\n    {\"index\": %d, \"r\": %.10g, \"intercept\": %.10g, \"slope\": %.10g, \"side\": \"%s\"}",
                   first ? "" : ",", side.pca_index[k] + 1, side.r[k], side.intercept[k], side.slope[k], side_name(s));
            first = 0;
        }
    }
    printf("\n  ],\n");
    sw_model_side up;
    if (sw_model_get_side(m, 0, &up) != SW_OK) sw_model_get_side(m, 1, &up);
    printf("  \"cycle_time\": {\"intercept\": %.10g, \"slope\": %.10g, \"unit\": \"seconds\"},\n", up.cycle_intercept,
           up.cycle_slope);
    printf("  \"sides\": [");
    first = 1;
    for (int s = 0; s < 2; s++) {
        sw_model_side side;
        if (sw_model_get_side(m, s, &side) != SW_OK) continue;
        printf("%s\n    {\"side\": \"%s\", \"components\": %d, \"cycle_time\": {\"intercept\": %.10g, \"slope\": %.10g}}",
               first ? "" : ",", side_name(s), side.component_count, side.cycle_intercept, side.cycle_slope);
        first = 0;
    }
    printf("\n  ]\n}\n");
}

int sw_cmd_inspect(int argc, char **argv) {
    const char *path = NULL;
    int json = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            help(stdout);
            return SW_EXIT_OK;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = 1;
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            fprintf(stderr, "slopewalk inspect: unknown option '%s'\n", argv[i]);
            return SW_EXIT_USAGE;
        } else if (path) {
            fprintf(stderr, "slopewalk inspect: one model at a time\n");
            return SW_EXIT_USAGE;
        } else {
            path = argv[i];
        }
    }
    if (!path) {
        help(stderr);
        return SW_EXIT_USAGE;
    }
    sw_model *model;
    sw_error err;
    if (sw_model_read_file(path, NULL, &model, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    if (json) print_json(model);
    else print_text(model, path);
    sw_model_destroy(model);
    return SW_EXIT_OK;
}
