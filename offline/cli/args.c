/* Strict parsing of command-line values: the whole text must be the number, within range. */
#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

int sw_arg_int(const char *cmd, const char *option, const char *text, long min, long max, int *out) {
    char *end = NULL;
    errno = 0;
    long v = strtol(text, &end, 10);
    if (errno != 0 || end == text || *end != '\0' || v < min || v > max) {
        fprintf(stderr, "slopewalk %s: %s expects a whole number from %ld to %ld, not '%s'\n", cmd,
                option, min, max, text);
        return 0;
    }
    *out = (int)v;
    return 1;
}

int sw_arg_double(const char *cmd, const char *option, const char *text, double min, double max,
                  double *out) {
    char *end = NULL;
    errno = 0;
    double v = strtod(text, &end);
    if (errno != 0 || end == text || *end != '\0' || !isfinite(v) || v < min || v > max) {
        fprintf(stderr, "slopewalk %s: %s expects a number from %g to %g, not '%s'\n", cmd, option,
                min, max, text);
        return 0;
    }
    *out = v;
    return 1;
}

int sw_arg_u64(const char *cmd, const char *option, const char *text, uint64_t *out) {
    char *end = NULL;
    errno = 0;
    unsigned long long v = strtoull(text, &end, 10);
    if (errno != 0 || end == text || *end != '\0' || text[0] == '-') {
        fprintf(stderr, "slopewalk %s: %s expects a whole number from 0 to %" PRIu64 ", not '%s'\n",
                cmd, option, UINT64_MAX, text);
        return 0;
    }
    *out = (uint64_t)v;
    return 1;
}

int sw_arg_double_list(const char *cmd, const char *option, const char *text, double min,
                       double max_value, double *out, int max, int *out_count) {
    char buf[1024];
    if (strlen(text) >= sizeof buf) {
        fprintf(stderr, "slopewalk %s: %s: the list is too long\n", cmd, option);
        return 0;
    }
    strcpy(buf, text);
    int n = 0;
    char *start = buf;
    for (;;) {
        char *comma = strchr(start, ',');
        if (comma) *comma = '\0';
        if (n == max) {
            fprintf(stderr, "slopewalk %s: %s takes at most %d values\n", cmd, option, max);
            return 0;
        }
        if (!sw_arg_double(cmd, option, start, min, max_value, &out[n])) return 0;
        n++;
        if (!comma) break;
        start = comma + 1;
    }
    *out_count = n;
    return 1;
}

const char *sw_arg_value(const char *cmd, int argc, char **argv, int *i) {
    if (*i + 1 >= argc) {
        fprintf(stderr, "slopewalk %s: %s needs a value (see slopewalk %s --help)\n", cmd, argv[*i],
                cmd);
        return NULL;
    }
    *i += 1;
    return argv[*i];
}

int sw_arg_alignment(const char *cmd, int argc, char **argv, int *i, sw_fit_options *o) {
    const char *a = argv[*i], *v;
    int is_alignment = strcmp(a, "--alignment") == 0, is_reference = strcmp(a, "--reference-walk") == 0,
        is_slopes = strcmp(a, "--slope-walks") == 0, is_cycles = strcmp(a, "--cycles") == 0;
    if (!is_alignment && !is_reference && !is_slopes && !is_cycles) return 0;
    if (!(v = sw_arg_value(cmd, argc, argv, i))) return -1;
    int ok = is_alignment   ? sw_fit_alignment_parse(v, &o->alignment)
             : is_reference ? sw_fit_reference_parse(v, &o->reference)
             : is_slopes    ? sw_fit_slope_walks_parse(v, &o->slope_walks)
                            : sw_fit_cycles_parse(v, &o->cycles);
    if (!ok) {
        fprintf(stderr, "slopewalk %s: %s takes %s, not '%s'\n", cmd, a,
                is_alignment   ? "dtw, events, events-dtw or linear"
                : is_reference ? "medoid or mean"
                : is_slopes    ? "direct, own-level or auto"
                               : "medoid or mean",
                v);
        return -1;
    }
    return 1;
}

int sw_arg_positional(const char *cmd, const char *arg, const char **args, int max, int *count) {
    if (arg[0] == '-' && arg[1] != '\0') {
        fprintf(stderr, "slopewalk %s: unknown option '%s' (see slopewalk %s --help)\n", cmd, arg, cmd);
        return 0;
    }
    if (*count >= max) {
        fprintf(stderr, "slopewalk %s: unexpected argument '%s'\n", cmd, arg);
        return 0;
    }
    args[(*count)++] = arg;
    return 1;
}

int sw_arg_formats(const char *cmd, int json, int markdown) {
    if (json && markdown) {
        fprintf(stderr, "slopewalk %s: --json and --markdown exclude each other\n", cmd);
        return 0;
    }
    return 1;
}

void sw_arg_alignment_help(FILE *out) {
    fprintf(out,
            "  --alignment NAME     level walks onto the reference (binding repeats it): dtw (the paper),\n"
            "                       events (landmark registration), events-dtw, linear  default %s\n"
            "  --reference-walk NAME  the reference walk: medoid (the paper) or mean   default %s\n"
            "  --slope-walks NAME   slope walks onto it: direct (the paper), own-level (through the\n"
            "                       person's level walk) or auto (own-level where a walk's heel\n"
            "                       strikes are detected, direct where known)          default %s\n"
            "  --cycles NAME        a clip's cycle: medoid (the paper) or mean (of all)   default %s\n",
            sw_fit_alignment_name(SW_FIT_DEFAULT_ALIGNMENT), sw_fit_reference_name(SW_FIT_DEFAULT_REFERENCE),
            sw_fit_slope_walks_name(SW_FIT_DEFAULT_SLOPE_WALKS), sw_fit_cycles_name(SW_FIT_DEFAULT_CYCLES));
}

sw_model *sw_arg_load_model(const char *path) {
    sw_model *model;
    sw_result r = sw_model_load_file(path, NULL, &model);
    if (r != SW_OK) fprintf(stderr, "%s: cannot load the model: %s\n", path, sw_result_string(r));
    return r == SW_OK ? model : NULL;
}

int sw_arg_flush(const char *cmd, int ok) {
    if (!ok || fflush(stdout) != 0) {
        fprintf(stderr, "slopewalk %s: cannot write the output\n", cmd);
        return SW_EXIT_FAILURE;
    }
    return SW_EXIT_OK;
}
