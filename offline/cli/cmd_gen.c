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
            "character (66 channels), with manifest.tsv (subject, slope_deg, path) beside them.\n"
            "The walks are made up, their legs calibrated to real ramp walking, not captured: see\n"
            "docs/generator.md. The output is a pure function of the options.\n\n"
            "With --from-curves, one walk per person and condition of a file of real people's own\n"
            "hip, knee and ankle curves (level, incline, decline; docs/generator.md says the format\n"
            "and what is filled in): <person>_<slope>.bvh; --seed, --people, --slopes and\n"
            "--extra-people do not apply, --duration defaults to 10.\n\n"
            "  -o, --output DIR    directory to write (created if missing)      required\n"
            "  --seed N            random seed                                   default 1\n"
            "  --people N          people in the set, 1..%d                      default 6\n"
            "  --slopes LIST       slopes in degrees, e.g. -10,-5,0,5,10,15,20   default 0,5,10,15,20\n"
            "  --duration S        seconds per walk, 1..600                      default 20\n"
            "  --fps N             frames per second, 10..1000                   default 120\n"
            "  --extra-people N    also write level walks of N people NOT in the set (extra.tsv)\n"
            "  --contacts          also write the true right-foot contact frames (FILE.contacts)\n"
            "  --from-curves FILE  walks of the people in FILE (JSON) instead of generated ones\n"
            "  --incline DEG       with --from-curves: the slope of the incline walks   default 10.6\n"
            "  --decline DEG       with --from-curves: the slope of the decline walks   default -incline\n"
            "  --quiet             no progress lines\n",
            SW_GEN_MAX_PEOPLE);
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

int sw_cmd_gen(int argc, char **argv) {
    if (argc >= 2 && strcmp(argv[1], "--calibrate") == 0) return calibrate(argc, argv);
    sw_gen_desc desc = {0};
    sw_curves_walk_desc cdesc = {0};
    double slopes[SW_GEN_MAX_SLOPES];
    const char *out_dir = NULL, *curves_file = NULL, *generator_only = NULL, *curves_only = NULL;
    int quiet = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            help(stdout);
            return SW_EXIT_OK;
        } else if (strcmp(a, "--contacts") == 0) {
            desc.write_contacts = 1;
        } else if (strcmp(a, "--quiet") == 0) {
            quiet = 1;
        } else if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
            if (!(out_dir = sw_arg_value("gen", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--from-curves") == 0) {
            if (!(curves_file = sw_arg_value("gen", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--incline") == 0) {
            curves_only = a;
            if (!(v = sw_arg_value("gen", argc, argv, &i)) || !sw_arg_double("gen", a, v, 0.1, 30.0, &cdesc.incline_deg))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--decline") == 0) {
            curves_only = a;
            if (!(v = sw_arg_value("gen", argc, argv, &i)) ||
                !sw_arg_double("gen", a, v, -30.0, -0.1, &cdesc.decline_deg))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--seed") == 0) {
            generator_only = a;
            if (!(v = sw_arg_value("gen", argc, argv, &i)) || !sw_arg_u64("gen", a, v, &desc.seed))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--people") == 0) {
            generator_only = a;
            if (!(v = sw_arg_value("gen", argc, argv, &i)) ||
                !sw_arg_int("gen", a, v, 1, SW_GEN_MAX_PEOPLE, &desc.people))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--extra-people") == 0) {
            generator_only = a;
            if (!(v = sw_arg_value("gen", argc, argv, &i)) ||
                !sw_arg_int("gen", a, v, 0, SW_GEN_MAX_PEOPLE, &desc.extra_people))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--slopes") == 0) {
            generator_only = a;
            if (!(v = sw_arg_value("gen", argc, argv, &i)) ||
                !sw_arg_double_list("gen", a, v, -30.0, 30.0, slopes, SW_GEN_MAX_SLOPES, &desc.slope_count))
                return SW_EXIT_USAGE;
            desc.slopes_deg = slopes;
        } else if (strcmp(a, "--duration") == 0) {
            if (!(v = sw_arg_value("gen", argc, argv, &i)) ||
                !sw_arg_double("gen", a, v, 1.0, 600.0, &desc.duration_s))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--fps") == 0) {
            if (!(v = sw_arg_value("gen", argc, argv, &i)) || !sw_arg_double("gen", a, v, 10.0, 1000.0, &desc.fps))
                return SW_EXIT_USAGE;
        } else {
            fprintf(stderr, "slopewalk gen: unknown argument '%s' (see slopewalk gen --help)\n", a);
            return SW_EXIT_USAGE;
        }
    }
    if (!out_dir) {
        fprintf(stderr, "slopewalk gen: -o DIR is required (see slopewalk gen --help)\n");
        return SW_EXIT_USAGE;
    }
    if (curves_file && generator_only) {
        fprintf(stderr, "slopewalk gen: %s does not apply to --from-curves\n", generator_only);
        return SW_EXIT_USAGE;
    }
    if (!curves_file && curves_only) {
        fprintf(stderr, "slopewalk gen: %s needs --from-curves\n", curves_only);
        return SW_EXIT_USAGE;
    }
    if (curves_file) {
        cdesc.duration_s = desc.duration_s;
        cdesc.fps = desc.fps;
        cdesc.write_contacts = desc.write_contacts;
        return from_curves(curves_file, &cdesc, out_dir, quiet);
    }
    sw_error err;
    if (sw_gen_write_set(&desc, out_dir, quiet ? NULL : stderr, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    return SW_EXIT_OK;
}
