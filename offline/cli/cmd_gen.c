/* slopewalk gen: the built-in synthetic treadmill walk set. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out,
            "usage: slopewalk gen [options] -o DIR\n\n"
            "Writes synthetic treadmill walks of several people at several slopes on the standard\n"
            "21-joint character (66 channels) or another layout, with manifest.tsv (subject, slope_deg, path) beside\n"
            "them. The walks are made up from the incline-walking literature, not captured: see\n"
            "docs/generator.md. The output is a pure function of the options.\n\n"
            "  -o, --output DIR    directory to write (created if missing)      required\n"
            "  --seed N            random seed                                   default 1\n"
            "  --people N          people in the set, 1..%d                      default 6\n"
            "  --slopes LIST       slopes in degrees, e.g. -10,-5,0,5,10,15,20   default 0,5,10,15,20\n"
            "  --duration S        seconds per walk, 1..600                      default 20\n"
            "  --fps N             frames per second, 10..1000                   default 120\n"
            "  --extra-people N    also write level walks of N people NOT in the set (extra.tsv)\n"
            "  --contacts          also write the true right-foot contact frames (FILE.contacts)\n"
            "  --skeleton NAME     write the same walks on another skeleton layout  default builtin\n"
            "  --quiet             no progress lines\n\n"
            "Skeleton layouts (the same motion in the world; docs/generator.md, \"Other skeletons\"):\n",
            SW_GEN_MAX_PEOPLE);
    for (int i = 0; sw_gen_skeleton_name(i); i++)
        fprintf(out, "  %-8s %s\n", sw_gen_skeleton_name(i), sw_gen_skeleton_description(i));
}

int sw_cmd_gen(int argc, char **argv) {
    sw_gen_desc desc = {0};
    double slopes[SW_GEN_MAX_SLOPES];
    const char *out_dir = NULL;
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
        } else if (strcmp(a, "--skeleton") == 0) {
            if (!(desc.skeleton = sw_arg_value("gen", argc, argv, &i))) return SW_EXIT_USAGE;
            int known = 0;
            for (int k = 0; sw_gen_skeleton_name(k); k++) known |= strcmp(desc.skeleton, sw_gen_skeleton_name(k)) == 0;
            if (!known) {
                fprintf(stderr, "slopewalk gen: --skeleton '%s' is not one of the layouts (see slopewalk gen --help)\n",
                        desc.skeleton);
                return SW_EXIT_USAGE;
            }
        } else if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
            if (!(out_dir = sw_arg_value("gen", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--seed") == 0) {
            if (!(v = sw_arg_value("gen", argc, argv, &i)) || !sw_arg_u64("gen", a, v, &desc.seed))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--people") == 0) {
            if (!(v = sw_arg_value("gen", argc, argv, &i)) ||
                !sw_arg_int("gen", a, v, 1, SW_GEN_MAX_PEOPLE, &desc.people))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--extra-people") == 0) {
            if (!(v = sw_arg_value("gen", argc, argv, &i)) ||
                !sw_arg_int("gen", a, v, 0, SW_GEN_MAX_PEOPLE, &desc.extra_people))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--slopes") == 0) {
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
    sw_error err;
    if (sw_gen_write_set(&desc, out_dir, quiet ? NULL : stderr, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    return SW_EXIT_OK;
}
