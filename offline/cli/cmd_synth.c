/* slopewalk synth MODEL LEVEL.bvh --slope DEG -o OUT.bvh: a level walk played at a slope,
 * through the runtime (the code path an engine runs). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out, "usage: slopewalk synth MODEL.swm LEVEL.bvh --slope DEG -o OUT.bvh [options]\n\n"
                 "Finds the level walk's gait cycle, binds it to the model (DTW to the model's reference),\n"
                 "adds the difference vector for DEG at the person's own timing, stretches the cycle by\n"
                 "T_line(DEG) / T_line(0) and writes looped cycles on the input's skeleton, the root\n"
                 "travelling continuously. Slopes beyond the data extrapolate up to --extrapolation x the\n"
                 "largest fitted slope, then are clamped (and the tool says so).\n\n"
                 "  --slope DEG          the target value of the model's parameter        required\n"
                 "  -o, --output FILE    the BVH to write                                 required\n"
                 "  --cycles N           cycles to write, 1..1000                         default 4\n"
                 "  --extrapolation F    limit as a factor of the largest fitted slope    default 1.5\n"
                 "  --limits             clamp channels to the fitted ranges (+10 deg margin)\n"
                 "  --right-foot JOINT   --left-foot JOINT   the foot joints (default: by name)\n");
}

int sw_cmd_synth(int argc, char **argv) {
    sw_synth_options o = {0};
    const char *model_path = NULL, *input = NULL, *output = NULL;
    int have_slope = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            help(stdout);
            return SW_EXIT_OK;
        } else if (strcmp(a, "--slope") == 0) {
            if (!(v = sw_arg_value("synth", argc, argv, &i)) || !sw_arg_double("synth", a, v, -1e6, 1e6, &o.slope))
                return SW_EXIT_USAGE;
            have_slope = 1;
        } else if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
            if (!(output = sw_arg_value("synth", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--cycles") == 0) {
            if (!(v = sw_arg_value("synth", argc, argv, &i)) || !sw_arg_int("synth", a, v, 1, 1000, &o.cycles))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--extrapolation") == 0) {
            if (!(v = sw_arg_value("synth", argc, argv, &i)) ||
                !sw_arg_double("synth", a, v, 1.0, 100.0, &o.extrapolation))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--limits") == 0) {
            o.limits = 1;
        } else if (strcmp(a, "--right-foot") == 0) {
            if (!(o.right_foot = sw_arg_value("synth", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--left-foot") == 0) {
            if (!(o.left_foot = sw_arg_value("synth", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (a[0] == '-' && a[1] != '\0' && !(a[1] >= '0' && a[1] <= '9')) {
            fprintf(stderr, "slopewalk synth: unknown option '%s' (see slopewalk synth --help)\n", a);
            return SW_EXIT_USAGE;
        } else if (!model_path) {
            model_path = a;
        } else if (!input) {
            input = a;
        } else {
            fprintf(stderr, "slopewalk synth: unexpected argument '%s'\n", a);
            return SW_EXIT_USAGE;
        }
    }
    if (!model_path || !input || !output || !have_slope) {
        fprintf(stderr, "slopewalk synth: MODEL, LEVEL.bvh, --slope and -o are required (see slopewalk synth --help)\n");
        return SW_EXIT_USAGE;
    }
    sw_model *model;
    sw_error err;
    if (sw_model_read_file(model_path, NULL, &model, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    sw_bvh level, out;
    sw_result r;
    if (sw_bvh_read_file(input, NULL, &level, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        sw_model_destroy(model);
        return SW_EXIT_FAILURE;
    }
    o.name = input;
    sw_synth_result res;
    r = sw_synth(model, &level, &o, &out, &res, &err);
    int status = SW_EXIT_OK;
    if (r != SW_OK) {
        sw_error_print(&err, stderr);
        status = SW_EXIT_FAILURE;
    } else {
        if (res.clamped) {
            sw_model_info info;
            sw_model_get_info(model, &info);
            fprintf(stderr,
                    "slopewalk synth: %s = %g is beyond the extrapolation limit (data %g to %g); clamped to %g\n",
                    info.parameter, o.slope, info.parameter_min, info.parameter_max, res.slope_used);
        }
        if (sw_bvh_write_file(&out, output, NULL, &err) != SW_OK) {
            sw_error_print(&err, stderr);
            status = SW_EXIT_FAILURE;
        } else {
            fprintf(stderr, "wrote %s: %d frames, %d cycles of %.3f s (level %.3f s) at %g\n", output, res.frames,
                    o.cycles ? o.cycles : 4, res.cycle_duration, res.own_duration, res.slope_used);
        }
        sw_bvh_free(&out);
    }
    sw_bvh_free(&level);
    sw_model_destroy(model);
    return status;
}
