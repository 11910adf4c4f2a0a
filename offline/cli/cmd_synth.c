/* slopewalk synth MODEL LEVEL.bvh --slope DEG -o OUT.bvh: a level walk played at a slope,
 * through the runtime (the code path an engine runs). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out, "usage: slopewalk synth MODEL.swm LEVEL.bvh --slope DEG -o OUT.bvh [options]\n\n"
                 "Finds the level walk's gait cycle, binds it to the model (DTW to the model's reference),\n"
                 "adds the difference vector for DEG at the person's own timing, stretches the cycle by\n"
                 "T_line(DEG) / T_line(0) and writes looped cycles on the input's skeleton, the root\n"
                 "travelling continuously. Slopes beyond the data extrapolate up to --extrapolation x the\n"
                 "largest fitted slope, then are clamped (and the tool says so). When LEVEL.bvh.contacts\n"
                 "exists (the right heel strikes, as slopewalk gen writes them), its contacts are used\n"
                 "instead of detecting them.\n\n"
                 "  --slope DEG          the target value of the model's parameter        required\n"
                 "  -o, --output FILE    the BVH to write                                 required\n"
                 "  --cycles N           cycles to write, 1..1000                         default 4\n"
                 "  --extrapolation F    limit as a factor of the largest fitted slope    default 1.5\n"
                 "  --limits             clamp channels to the fitted ranges (+10 deg margin)\n"
                 "  --no-ik              leave the feet as the method makes them (default: planted on the\n"
                 "                       slope's plane by the runtime's foot IK)\n"
                 "  --up auto|y|z        LEVEL.bvh's up axis; a Z-up walk is written back Z up  default auto\n"
                 "  --right-foot JOINT   --left-foot JOINT   the foot joints (default: by name)\n\n"
                 "A walk on another skeleton than the model's is played by the model retargeted onto it\n"
                 "(slopewalk retarget, docs/retarget.md):\n"
                 "  --map FILE           the walk's joint roles from a map file\n"
                 "  --model-map FILE     the model skeleton's roles from a map file\n"
                 "  --rest-frame N       the walk's rest pose is its frame N      default: every channel 0\n"
                 "  --strict             refuse a skeleton other than the model's instead\n");
}

/* The command line: the options, the model, the level walk, the output. */
typedef struct synth_args {
    sw_synth_options o;
    const char *model_path, *input, *output, *map_path, *model_map_path;
    int rest_frame; /* -1: the zero pose */
    sw_up_axis up;
} synth_args;

/* Reads the arguments into *a; returns -1 to go on, else the exit status (help shown, or a
 * usage error already reported). */
static int parse_args(int argc, char **argv, synth_args *a) {
    memset(a, 0, sizeof *a);
    a->rest_frame = -1;
    sw_synth_options *o = &a->o;
    int have_slope = 0;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i], *v = NULL;
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            help(stdout);
            return SW_EXIT_OK;
        } else if (strcmp(arg, "--slope") == 0) {
            if (!(v = sw_arg_value("synth", argc, argv, &i)) || !sw_arg_double("synth", arg, v, -1e6, 1e6, &o->slope))
                return SW_EXIT_USAGE;
            have_slope = 1;
        } else if (strcmp(arg, "-o") == 0 || strcmp(arg, "--output") == 0) {
            if (!(a->output = sw_arg_value("synth", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--cycles") == 0) {
            if (!(v = sw_arg_value("synth", argc, argv, &i)) || !sw_arg_int("synth", arg, v, 1, 1000, &o->cycles))
                return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--extrapolation") == 0) {
            if (!(v = sw_arg_value("synth", argc, argv, &i)) ||
                !sw_arg_double("synth", arg, v, 1.0, 100.0, &o->extrapolation))
                return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--limits") == 0) {
            o->limits = 1;
        } else if (strcmp(arg, "--no-ik") == 0) {
            o->no_ik = 1;
        } else if (strcmp(arg, "--up") == 0) {
            if (!(v = sw_arg_value("synth", argc, argv, &i)) || !sw_arg_up("synth", arg, v, &a->up)) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--right-foot") == 0) {
            if (!(o->right_foot = sw_arg_value("synth", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--left-foot") == 0) {
            if (!(o->left_foot = sw_arg_value("synth", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--map") == 0) {
            if (!(a->map_path = sw_arg_value("synth", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--model-map") == 0) {
            if (!(a->model_map_path = sw_arg_value("synth", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--rest-frame") == 0) {
            if (!(v = sw_arg_value("synth", argc, argv, &i)) ||
                !sw_arg_int("synth", arg, v, 0, SW_BVH_MAX_FRAMES - 1, &a->rest_frame))
                return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--strict") == 0) {
            o->strict_layout = 1;
        } else if (arg[0] == '-' && arg[1] != '\0' && !(arg[1] >= '0' && arg[1] <= '9')) {
            fprintf(stderr, "slopewalk synth: unknown option '%s' (see slopewalk synth --help)\n", arg);
            return SW_EXIT_USAGE;
        } else if (!a->model_path) {
            a->model_path = arg;
        } else if (!a->input) {
            a->input = arg;
        } else {
            fprintf(stderr, "slopewalk synth: unexpected argument '%s'\n", arg);
            return SW_EXIT_USAGE;
        }
    }
    if (!a->model_path || !a->input || !a->output || !have_slope) {
        fprintf(stderr, "slopewalk synth: MODEL, LEVEL.bvh, --slope and -o are required (see slopewalk synth --help)\n");
        return SW_EXIT_USAGE;
    }
    return -1;
}

/* Writes the synthesized walk; says on stderr what was written, and when the slope was
 * clamped. */
static int write_result(const sw_model *model, const synth_args *a, const sw_bvh *out, const sw_synth_result *res) {
    if (res->clamped) {
        sw_model_info info;
        sw_model_get_info(model, &info);
        fprintf(stderr, "slopewalk synth: %s = %g is beyond the extrapolation limit (data %g to %g); clamped to %g\n",
                info.parameter, a->o.slope, info.parameter_min, info.parameter_max, res->slope_used);
    }
    sw_error err;
    if (sw_bvh_write_file(out, a->output, NULL, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    if (res->retargeted)
        fprintf(stderr, "slopewalk synth: %s is not on the model's skeleton: the model was retargeted onto it (%d joints "
                        "with a role; slopewalk retarget --dry-run lists them)\n", a->input, res->roles);
    fprintf(stderr, "wrote %s: %d frames, %d cycles of %.3f s (level %.3f s) at %g\n", a->output, res->frames,
            a->o.cycles ? a->o.cycles : 4, res->cycle_duration, res->own_duration, res->slope_used);
    return SW_EXIT_OK;
}

/* The level walk, the map files and the known contacts; prints the reason and returns 0 when
 * one cannot be read. */
static int read_inputs(synth_args *a, sw_bvh *level, sw_up_detection *up, sw_role_map *map, sw_role_map *model_map,
                       int **known) {
    if (!sw_cli_read_clip("synth", a->input, NULL, a->up, level, up)) return 0;
    sw_error err;
    if ((a->map_path && sw_role_map_read_file(a->map_path, map, &err) != SW_OK) ||
        (a->model_map_path && sw_role_map_read_file(a->model_map_path, model_map, &err) != SW_OK) ||
        sw_gait_contacts_read(a->input, known, &a->o.right_contact_count, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return 0;
    }
    if (a->rest_frame >= level->frame_count) {
        fprintf(stderr, "%s: --rest-frame %d, but the file has %d frames\n", a->input, a->rest_frame, level->frame_count);
        return 0;
    }
    a->o.name = a->input;
    a->o.map = a->map_path ? map : NULL;
    a->o.model_map = a->model_map_path ? model_map : NULL;
    if (a->rest_frame >= 0) a->o.rest_pose = level->values + (size_t)a->rest_frame * (size_t)level->skeleton.channel_count;
    a->o.right_contacts = *known;
    return 1;
}

int sw_cmd_synth(int argc, char **argv) {
    synth_args a;
    int status = parse_args(argc, argv, &a);
    if (status >= 0) return status;
    sw_model *model;
    sw_error err;
    if (sw_model_read_file(a.model_path, NULL, &model, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    sw_bvh level = {0}, out;
    sw_role_map map = {0}, model_map = {0};
    sw_up_detection up;
    int *known = NULL;
    status = SW_EXIT_FAILURE;
    if (read_inputs(&a, &level, &up, &map, &model_map, &known)) {
        sw_synth_result res;
        if (sw_synth(model, &level, &a.o, &out, &res, &err) != SW_OK) {
            sw_error_print(&err, stderr);
        } else if (up.converted && sw_bvh_change_up(&out, SW_UP_Y, SW_UP_Z, &err) != SW_OK) {
            fprintf(stderr, "%s: %s\n", a.input, err.message);
            sw_bvh_free(&out);
        } else {
            status = write_result(model, &a, &out, &res);
            sw_bvh_free(&out);
        }
    }
    free(known);
    sw_role_map_free(&model_map);
    sw_role_map_free(&map);
    sw_bvh_free(&level);
    sw_model_destroy(model);
    return status;
}
