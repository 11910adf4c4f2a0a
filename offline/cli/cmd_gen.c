/* slopewalk gen: the built-in synthetic walk set, or walks of real people from their measured
 * gait curves (--from-curves). */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out,
            "usage: slopewalk gen [options] -o DIR\n"
            "       slopewalk gen --from-curves FILE.json [--incline DEG] [--decline DEG] [options] -o DIR\n\n"
            "Writes synthetic treadmill walks of several people at several slopes on the standard 21-joint\n"
            "character (66 channels) or another layout (--skeleton), with manifest.tsv (subject, slope_deg,\n"
            "path) beside them.\n"
            "The walks are made up, their legs calibrated to real ramp walking, not captured: see\n"
            "docs/generator.md. The output is a pure function of the options.\n\n"
            "With --from-curves, one walk per person and condition of a file of real people's own\n"
            "hip, knee and ankle curves (level, incline, decline; docs/generator.md says the format\n"
            "and what is filled in): <person>_<slope>.bvh; --seed, --people, --slopes, --extra-people\n"
            "and --skeleton do not apply, --duration defaults to 10.\n\n"
            "  -o, --output DIR    directory to write (created if missing)      required\n"
            "  --seed N            random seed                                   default 1\n"
            "  --people N          people in the set, 1..%d                      default 6\n"
            "  --slopes LIST       slopes in degrees, -30..30, e.g. -10,0,10     default -20,-15,..,15,20\n"
            "  --duration S        seconds per walk, 1..600                      default 20\n"
            "  --fps N             frames per second, 10..1000                   default 120\n"
            "  --extra-people N    also write level walks of N people NOT in the set (extra.tsv)\n"
            "  --contacts          also write the true right-foot contact frames (FILE.contacts)\n"
            "  --from-curves FILE  walks of the people in FILE (JSON) instead of generated ones\n"
            "  --incline DEG       with --from-curves: the slope of the incline walks   default 10.6\n"
            "  --decline DEG       with --from-curves: the slope of the decline walks   default -incline\n"
            "  --skeleton NAME     write the same walks on another skeleton layout  default builtin\n"
            "  --quiet             no progress lines\n\n"
            "Skeleton layouts (the same motion in the world; docs/generator.md, \"Other skeletons\"):\n",
            SW_GEN_MAX_PEOPLE);
    for (int i = 0; sw_gen_skeleton_name(i); i++)
        fprintf(out, "  %-8s %s\n", sw_gen_skeleton_name(i), sw_gen_skeleton_description(i));
}

/* --from-curves: read, check, write. */
static int from_curves(const char *file, const sw_curves_walk_desc *desc, const char *out_dir, int quiet) {
    sw_gait_curves curves;
    sw_error err;
    if (sw_gait_curves_read_file(file, &curves, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    sw_result r = sw_gen_write_curves_set(&curves, desc, file, out_dir, quiet ? NULL : stderr, &err);
    sw_gait_curves_free(&curves);
    if (r != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    return SW_EXIT_OK;
}

/* --calibrate CURVES_CSV PEOPLE_JSON (not in --help; scripts/calibrate-generator.sh): the
 * generator's calibration table as C source on stdout. */
static int calibrate(int argc, char **argv) {
    if (argc != 4) {
        fprintf(stderr, "slopewalk gen: --calibrate takes CURVES_CSV PEOPLE_JSON and nothing else\n");
        return SW_EXIT_USAGE;
    }
    sw_reference_curves ref;
    sw_gait_curves people;
    sw_error err;
    if (sw_reference_curves_read_file(argv[2], &ref, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    sw_result r = sw_gait_curves_read_file(argv[3], &people, &err);
    char source[1024];
    snprintf(source, sizeof source, "the pooled curves in %s and the people in %s", argv[2], argv[3]);
    if (r == SW_OK) r = sw_gen_calibration_write(&ref, &people, 10.6, -10.6, source, stdout, &err);
    if (r != SW_OK) sw_error_print(&err, stderr);
    sw_reference_curves_free(&ref);
    sw_gait_curves_free(&people);
    return r == SW_OK ? SW_EXIT_OK : SW_EXIT_FAILURE;
}

/* The command line: the generator's desc, or the curves file and its walks' desc. */
typedef struct gen_args {
    sw_gen_desc desc;
    sw_curves_walk_desc cdesc;
    double slopes[SW_GEN_MAX_SLOPES];
    const char *out_dir, *curves_file;
    const char *generator_only, *curves_only; /* the last option given of each kind, for messages */
    int quiet;
} gen_args;

/* 1 when name is a layout the generator writes, else 0 (reported). */
static int known_skeleton(const char *name) {
    for (int k = 0; sw_gen_skeleton_name(k); k++)
        if (strcmp(name, sw_gen_skeleton_name(k)) == 0) return 1;
    fprintf(stderr, "slopewalk gen: --skeleton '%s' is not one of the layouts (see slopewalk gen --help)\n", name);
    return 0;
}

/* The options that take a value; 0 when `a` is none of them, -1 on a bad value (reported). */
static int parse_value_option(int argc, char **argv, int *i, gen_args *g) {
    const char *a = argv[*i], *v = NULL;
    sw_gen_desc *d = &g->desc;
    if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
        if (!(g->out_dir = sw_arg_value("gen", argc, argv, i))) return -1;
    } else if (strcmp(a, "--from-curves") == 0) {
        if (!(g->curves_file = sw_arg_value("gen", argc, argv, i))) return -1;
    } else if (strcmp(a, "--incline") == 0) {
        g->curves_only = a;
        if (!(v = sw_arg_value("gen", argc, argv, i)) || !sw_arg_double("gen", a, v, 0.1, 30.0, &g->cdesc.incline_deg))
            return -1;
    } else if (strcmp(a, "--decline") == 0) {
        g->curves_only = a;
        if (!(v = sw_arg_value("gen", argc, argv, i)) ||
            !sw_arg_double("gen", a, v, -30.0, -0.1, &g->cdesc.decline_deg))
            return -1;
    } else if (strcmp(a, "--skeleton") == 0) {
        g->generator_only = a;
        if (!(d->skeleton = sw_arg_value("gen", argc, argv, i))) return -1;
        if (!known_skeleton(d->skeleton)) return -1;
    } else if (strcmp(a, "--seed") == 0) {
        g->generator_only = a;
        if (!(v = sw_arg_value("gen", argc, argv, i)) || !sw_arg_u64("gen", a, v, &d->seed)) return -1;
    } else if (strcmp(a, "--people") == 0) {
        g->generator_only = a;
        if (!(v = sw_arg_value("gen", argc, argv, i)) || !sw_arg_int("gen", a, v, 1, SW_GEN_MAX_PEOPLE, &d->people))
            return -1;
    } else if (strcmp(a, "--extra-people") == 0) {
        g->generator_only = a;
        if (!(v = sw_arg_value("gen", argc, argv, i)) ||
            !sw_arg_int("gen", a, v, 0, SW_GEN_MAX_PEOPLE, &d->extra_people))
            return -1;
    } else if (strcmp(a, "--slopes") == 0) {
        g->generator_only = a;
        if (!(v = sw_arg_value("gen", argc, argv, i)) ||
            !sw_arg_double_list("gen", a, v, -30.0, 30.0, g->slopes, SW_GEN_MAX_SLOPES, &d->slope_count))
            return -1;
        d->slopes_deg = g->slopes;
    } else if (strcmp(a, "--duration") == 0) {
        if (!(v = sw_arg_value("gen", argc, argv, i)) || !sw_arg_double("gen", a, v, 1.0, 600.0, &d->duration_s))
            return -1;
    } else if (strcmp(a, "--fps") == 0) {
        if (!(v = sw_arg_value("gen", argc, argv, i)) || !sw_arg_double("gen", a, v, 10.0, 1000.0, &d->fps))
            return -1;
    } else {
        return 0;
    }
    return 1;
}

/* Reads the arguments into *g; returns -1 to go on, else the exit status (help shown, or a
 * usage error already reported). */
static int parse_args(int argc, char **argv, gen_args *g) {
    memset(g, 0, sizeof *g);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int taken = parse_value_option(argc, argv, &i, g);
        if (taken < 0) return SW_EXIT_USAGE;
        if (taken) continue;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            help(stdout);
            return SW_EXIT_OK;
        } else if (strcmp(a, "--contacts") == 0) {
            g->desc.write_contacts = 1;
        } else if (strcmp(a, "--quiet") == 0) {
            g->quiet = 1;
        } else {
            fprintf(stderr, "slopewalk gen: unknown argument '%s' (see slopewalk gen --help)\n", a);
            return SW_EXIT_USAGE;
        }
    }
    if (!g->out_dir) {
        fprintf(stderr, "slopewalk gen: -o DIR is required (see slopewalk gen --help)\n");
        return SW_EXIT_USAGE;
    }
    if (g->curves_file && g->generator_only) {
        fprintf(stderr, "slopewalk gen: %s does not apply to --from-curves\n", g->generator_only);
        return SW_EXIT_USAGE;
    }
    if (!g->curves_file && g->curves_only) {
        fprintf(stderr, "slopewalk gen: %s needs --from-curves\n", g->curves_only);
        return SW_EXIT_USAGE;
    }
    return -1;
}

int sw_cmd_gen(int argc, char **argv) {
    if (argc >= 2 && strcmp(argv[1], "--calibrate") == 0) return calibrate(argc, argv);
    gen_args g;
    int status = parse_args(argc, argv, &g);
    if (status >= 0) return status;
    if (g.curves_file) {
        g.cdesc.duration_s = g.desc.duration_s;
        g.cdesc.fps = g.desc.fps;
        g.cdesc.write_contacts = g.desc.write_contacts;
        return from_curves(g.curves_file, &g.cdesc, g.out_dir, g.quiet);
    }
    sw_error err;
    if (sw_gen_write_set(&g.desc, g.out_dir, g.quiet ? NULL : stderr, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    return SW_EXIT_OK;
}
