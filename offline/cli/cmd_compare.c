/* slopewalk compare MODEL MANIFEST REFERENCE.csv: the realism table, a model's walks against
 * real ramp walking (docs/evaluation.md, "Against real ramp walking"). */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out,
            "usage: slopewalk compare MODEL.swm MANIFEST.tsv REFERENCE.csv [options]\n\n"
            "Synthesizes, through the runtime, one cycle of every level walk of the manifest at 0 and at\n"
            "the reference's incline and decline slopes, and compares the people-averaged right-leg hip,\n"
            "knee and ankle curves with the reference's mean and between-person SD (CSV as\n"
            "../shared/data/camargo2021/curves.csv): the share of the stride within the SD, and the RMS\n"
            "and correlation of the model's change from level against the real change. See\n"
            "docs/evaluation.md.\n\n"
            "  --incline DEG        the slope of the reference's incline    default 10.6\n"
            "  --decline DEG        the slope of its decline                default -incline\n"
            "  --rest-frame N       each level walk's frame N is its rest pose (a walk on another\n"
            "                       skeleton than the model's: the model is retargeted onto it)\n"
            "  --report DIR         also write realism.html and one SVG per condition and joint\n"
            "  --markdown           print a Markdown table\n"
            "  --json               print JSON\n"
            "  --quiet              no progress on stderr\n");
}

int sw_cmd_compare(int argc, char **argv) {
    sw_realism_options o = {0};
    o.progress = stderr;
    const char *args[3] = {NULL, NULL, NULL}, *report = NULL;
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
        } else if (strcmp(a, "--report") == 0) {
            if (!(report = sw_arg_value("compare", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--incline") == 0) {
            if (!(v = sw_arg_value("compare", argc, argv, &i)) ||
                !sw_arg_double("compare", a, v, 0.1, 60.0, &o.incline_deg))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--decline") == 0) {
            if (!(v = sw_arg_value("compare", argc, argv, &i)) ||
                !sw_arg_double("compare", a, v, -60.0, -0.1, &o.decline_deg))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--rest-frame") == 0) {
            if (!(v = sw_arg_value("compare", argc, argv, &i)) ||
                !sw_arg_int("compare", a, v, 0, SW_BVH_MAX_FRAMES - 1, &o.rest_frame))
                return SW_EXIT_USAGE;
            o.has_rest_frame = 1;
        } else if (!sw_arg_positional("compare", a, args, 3, &nargs)) {
            return SW_EXIT_USAGE;
        }
    }
    if (nargs != 3) {
        fprintf(stderr, "slopewalk compare: MODEL, MANIFEST and REFERENCE are required (see slopewalk compare --help)\n");
        return SW_EXIT_USAGE;
    }
    if (!sw_arg_formats("compare", json, markdown)) return SW_EXIT_USAGE;
    sw_model *model = sw_arg_load_model(args[0]);
    if (!model) return SW_EXIT_FAILURE;
    sw_reference_curves ref;
    sw_error err;
    sw_realism real = {0};
    sw_result r = sw_reference_curves_read_file(args[2], &ref, &err);
    if (r == SW_OK) {
        r = sw_realism_run(model, args[1], &ref, &o, &real, &err);
        sw_reference_curves_free(&ref);
    }
    sw_model_destroy(model);
    if (r == SW_OK && report) r = sw_realism_write_report(&real, report, &err);
    if (r != SW_OK) {
        sw_error_print(&err, stderr);
        sw_realism_free(&real);
        return SW_EXIT_FAILURE;
    }
    int ok = json ? sw_realism_print_json(&real, stdout)
                  : markdown ? sw_realism_print_markdown(&real, stdout) : sw_realism_print_text(&real, stdout);
    sw_realism_free(&real);
    return sw_arg_flush("compare", ok);
}
