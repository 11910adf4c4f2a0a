/* slopewalk convert IN.bvh -o OUT.bvh: the clip re-written, with its up axis, rotation order,
 * units or frames changed on the way (slopewalk/offline/convert.h). */
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out, "usage: slopewalk convert IN.bvh -o OUT.bvh [options]\n\n"
                 "Reads a BVH and writes it again in the standard layout, changing on the way what the\n"
                 "options ask, in this order: frames, units, rotation order, up axis. The joints' world\n"
                 "positions stay what they were (turned or scaled as asked), to rounding.\n\n"
                 "  -o, --output FILE   the BVH to write                                     required\n"
                 "  --up auto|y|z       the input's up axis; auto detects it (docs/bvh.md)   default auto\n"
                 "  --to-up y|z         the output's up axis                                  default y\n"
                 "  --order ORDER       every joint's rotations in ORDER: XYZ XZY YXZ YZX ZXY ZYX\n"
                 "  --scale F           multiply every length (OFFSET, End Site, positions) by F\n"
                 "  --frames A:B        keep frames A to B-1, 0-based; A or B may be left out\n"
                 "  --digits N          significant digits of the values, 1..17 (17: exact)  default 9\n"
                 "  --lenient           accept a file with fewer frame lines than 'Frames:' says\n");
}

typedef struct convert_args {
    const char *input, *output;
    sw_up_axis up, to_up;
    int order; /* -1: unchanged */
    double scale;
    int first, end; /* frames [first, end); end -1: to the last */
    sw_bvh_write_options write;
    sw_bvh_read_options read;
} convert_args;

static int parse_order(const char *text, int *out) {
    for (int o = 0; o < SW_ORDER_COUNT_; o++)
        if (strcasecmp(text, sw_rotation_order_name((sw_rotation_order)o)) == 0) {
            *out = o;
            return 1;
        }
    fprintf(stderr, "slopewalk convert: --order expects XYZ, XZY, YXZ, YZX, ZXY or ZYX, not '%s'\n", text);
    return 0;
}

/* "A:B", "A:", ":B" with A, B whole numbers >= 0. */
static int parse_frames(const char *text, int *first, int *end) {
    const char *colon = strchr(text, ':');
    char a[32], b[32];
    size_t la = colon ? (size_t)(colon - text) : 0;
    if (!colon || la >= sizeof a || strlen(colon + 1) >= sizeof b) {
        fprintf(stderr, "slopewalk convert: --frames expects A:B (A or B may be left out), not '%s'\n", text);
        return 0;
    }
    memcpy(a, text, la);
    a[la] = '\0';
    strcpy(b, colon + 1);
    *first = 0;
    *end = -1;
    if (a[0] && !sw_arg_int("convert", "--frames' first frame", a, 0, SW_BVH_MAX_FRAMES, first)) return 0;
    if (b[0] && !sw_arg_int("convert", "--frames' end", b, 0, SW_BVH_MAX_FRAMES, end)) return 0;
    if (*end >= 0 && *end <= *first) {
        fprintf(stderr, "slopewalk convert: --frames %s keeps no frame\n", text);
        return 0;
    }
    return 1;
}

/* One option at argv[*i]: 1 taken, 0 a usage error (reported). */
static int parse_option(int argc, char **argv, int *i, convert_args *a) {
    const char *arg = argv[*i], *v;
    if (strcmp(arg, "-o") == 0 || strcmp(arg, "--output") == 0) return (a->output = sw_arg_value("convert", argc, argv, i)) != NULL;
    if (strcmp(arg, "--lenient") == 0) return a->read.allow_missing_frames = 1;
    if (!(v = sw_arg_value("convert", argc, argv, i))) return 0;
    if (strcmp(arg, "--up") == 0) return sw_arg_up("convert", arg, v, &a->up);
    if (strcmp(arg, "--to-up") == 0) return sw_arg_up("convert", arg, v, &a->to_up) && a->to_up != SW_UP_UNKNOWN;
    if (strcmp(arg, "--order") == 0) return parse_order(v, &a->order);
    if (strcmp(arg, "--scale") == 0) return sw_arg_double("convert", arg, v, 1e-9, 1e9, &a->scale);
    if (strcmp(arg, "--frames") == 0) return parse_frames(v, &a->first, &a->end);
    if (strcmp(arg, "--digits") == 0) return sw_arg_int("convert", arg, v, 1, 17, &a->write.significant_digits);
    fprintf(stderr, "slopewalk convert: unknown option '%s' (see slopewalk convert --help)\n", arg);
    return 0;
}

/* Returns -1 to go on, else the exit status. */
static int parse_args(int argc, char **argv, convert_args *a) {
    memset(a, 0, sizeof *a);
    a->to_up = SW_UP_Y;
    a->order = -1;
    a->scale = 1.0;
    a->end = -1;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            help(stdout);
            return SW_EXIT_OK;
        } else if (arg[0] == '-' && arg[1] != '\0') {
            if (!parse_option(argc, argv, &i, a)) return SW_EXIT_USAGE;
        } else if (!a->input) {
            a->input = arg;
        } else {
            fprintf(stderr, "slopewalk convert: one input at a time ('%s' and '%s')\n", a->input, arg);
            return SW_EXIT_USAGE;
        }
    }
    if (!a->input || !a->output) {
        fprintf(stderr, "slopewalk convert: IN.bvh and -o OUT.bvh are required (see slopewalk convert --help)\n");
        return SW_EXIT_USAGE;
    }
    return -1;
}

/* The edits, in the order the help states. */
static sw_result apply(const convert_args *a, sw_up_axis file_up, sw_bvh *bvh, sw_error *err) {
    int end = a->end < 0 || a->end > bvh->frame_count ? bvh->frame_count : a->end;
    sw_result r = sw_bvh_cut(bvh, a->first, end - a->first, err);
    if (r == SW_OK && a->scale != 1.0) r = sw_bvh_scale(bvh, a->scale, err);
    if (r == SW_OK && a->order >= 0) r = sw_bvh_set_rotation_order(bvh, (sw_rotation_order)a->order, err);
    if (r == SW_OK) r = sw_bvh_change_up(bvh, file_up, a->to_up, err);
    return r;
}

int sw_cmd_convert(int argc, char **argv) {
    convert_args a;
    int status = parse_args(argc, argv, &a);
    if (status >= 0) return status;
    sw_bvh bvh;
    sw_error err;
    if (sw_bvh_read_file(a.input, &a.read, &bvh, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    /* The input's up axis, declared or detected; undecided counts as the project's Y. */
    sw_up_axis file_up = a.up;
    if (file_up == SW_UP_UNKNOWN) {
        sw_up_detection d;
        if (sw_bvh_detect_up(&bvh, &d) != SW_OK) {
            fprintf(stderr, "%s: cannot detect the up axis\n", a.input);
            sw_bvh_free(&bvh);
            return SW_EXIT_FAILURE;
        }
        file_up = d.axis == SW_UP_Z ? SW_UP_Z : SW_UP_Y;
        d.converted = file_up != a.to_up;
        if (file_up == SW_UP_Z && a.to_up == SW_UP_Y) sw_cli_warn_up("convert", a.input, &d);
    }
    if (apply(&a, file_up, &bvh, &err) != SW_OK) {
        fprintf(stderr, "%s: %s\n", a.input, err.message);
        sw_bvh_free(&bvh);
        return SW_EXIT_FAILURE;
    }
    if (sw_bvh_write_file(&bvh, a.output, &a.write, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        sw_bvh_free(&bvh);
        return SW_EXIT_FAILURE;
    }
    fprintf(stderr, "wrote %s: %d frames, %d joints, %s up\n", a.output, bvh.frame_count, bvh.skeleton.joint_count,
            sw_up_axis_name(a.to_up));
    sw_bvh_free(&bvh);
    return SW_EXIT_OK;
}
