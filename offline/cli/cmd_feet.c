/* slopewalk feet MODEL MANIFEST: the feet against the slope's plane, without and with the foot
 * IK (docs/evaluation.md, "Feet on the ground"). */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out,
            "usage: slopewalk feet MODEL.swm MANIFEST.tsv [options]\n\n"
            "Synthesizes, through the runtime, every level walk of the manifest (and of --extra) at each\n"
            "slope, without and with the foot IK, and measures the feet against the slope's plane with\n"
            "the person's own level walk as the floor: stance penetration, hover in foot-flat, stance\n"
            "slip, swing clearance, the loop's seam kink, the legs' share of power above 10 Hz (as a\n"
            "ratio to the captured walk where the set has one) and the largest frame-to-frame change of\n"
            "a leg angle, each the worst over the people. See docs/evaluation.md.\n\n"
            "  --extra MANIFEST     people outside the set (slopewalk gen --extra-people writes extra.tsv)\n"
            "  --slopes LIST        comma-separated slopes in degrees         default 0,5,10,15,20,25,30\n"
            "  --cycles N           cycles per walk, 1..100                   default 4\n"
            "  --markdown           print a Markdown table\n"
            "  --json               print every walk's figures as JSON\n"
            "  --quiet              no progress on stderr\n");
}

int sw_cmd_feet(int argc, char **argv) {
    sw_feet_options o = {0};
    o.progress = stderr;
    double slopes[SW_FEET_MAX_SLOPES];
    const char *args[2] = {NULL, NULL};
    int nargs = 0, json = 0, markdown = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            help(stdout);
            return SW_EXIT_OK;
        } else if (strcmp(a, "--quiet") == 0) {
            o.progress = NULL;
        } else if (strcmp(a, "--json") == 0) {
            json = 1;
        } else if (strcmp(a, "--markdown") == 0) {
            markdown = 1;
        } else if (strcmp(a, "--extra") == 0) {
            if (!(o.extra_manifest = sw_arg_value("feet", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--slopes") == 0) {
            if (!(v = sw_arg_value("feet", argc, argv, &i)) ||
                !sw_arg_double_list("feet", a, v, -60.0, 60.0, slopes, SW_FEET_MAX_SLOPES, &o.slope_count))
                return SW_EXIT_USAGE;
            o.slopes = slopes;
        } else if (strcmp(a, "--cycles") == 0) {
            if (!(v = sw_arg_value("feet", argc, argv, &i)) || !sw_arg_int("feet", a, v, 1, 100, &o.cycles))
                return SW_EXIT_USAGE;
        } else if (!sw_arg_positional("feet", a, args, 2, &nargs)) {
            return SW_EXIT_USAGE;
        }
    }
    if (nargs != 2) {
        fprintf(stderr, "slopewalk feet: MODEL and MANIFEST are required (see slopewalk feet --help)\n");
        return SW_EXIT_USAGE;
    }
    if (!sw_arg_formats("feet", json, markdown)) return SW_EXIT_USAGE;
    sw_model *model = sw_arg_load_model(args[0]);
    if (!model) return SW_EXIT_FAILURE;
    sw_feet feet;
    sw_error err;
    sw_result r = sw_feet_run(model, args[1], &o, &feet, &err);
    sw_model_destroy(model);
    if (r != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    int ok = json ? sw_feet_print_json(&feet, stdout)
                  : markdown ? sw_feet_print_markdown(&feet, stdout) : sw_feet_print_text(&feet, stdout);
    sw_feet_free(&feet);
    return sw_arg_flush("feet", ok);
}
