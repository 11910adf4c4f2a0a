/* slopewalk retarget MODEL CHARACTER.bvh -o OUT.swm: the model moved onto the character's own
 * skeleton (docs/retarget.md); --dry-run says which joint got which role, and how. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out, "usage: slopewalk retarget MODEL.swm CHARACTER.bvh -o OUT.swm [options]\n"
                 "       slopewalk retarget --dry-run MODEL.swm CHARACTER.bvh [options]\n\n"
                 "Writes a model for the character's own skeleton (joints, channels, rest pose, Euler\n"
                 "orders): the model's reference cycle and its change with the slope moved role by role\n"
                 "through anatomical frames made from each skeleton's rest pose. The runtime plays it as\n"
                 "any model. See docs/retarget.md.\n\n"
                 "  -o, --output FILE     the model to write                          required, but for --dry-run\n"
                 "  --dry-run             print the roles of both skeletons and how each was found; write nothing\n"
                 "  --map FILE            the character's roles from a map file (docs/retarget.md)\n"
                 "  --model-map FILE      the same for the model's skeleton\n"
                 "  --rest-frame N        the character's rest pose is frame N of CHARACTER.bvh  default: all channels 0\n"
                 "  --up auto|y|z         CHARACTER.bvh's up axis                     default auto\n\n"
                 "A character read as Z up is turned to Y up first, as every command reads a clip; the model\n"
                 "written is then for its Y-up form (what slopewalk convert writes of it), and the tool says so.\n");
}

typedef struct retarget_args {
    const char *model_path, *character_path, *output, *map_path, *model_map_path;
    int dry_run, rest_frame; /* rest_frame -1: the zero pose */
    sw_up_axis up;
} retarget_args;

/* Returns -1 to go on, else the exit status. */
static int parse_args(int argc, char **argv, retarget_args *a) {
    memset(a, 0, sizeof *a);
    a->rest_frame = -1;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i], *v = NULL;
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            help(stdout);
            return SW_EXIT_OK;
        } else if (strcmp(arg, "--dry-run") == 0) {
            a->dry_run = 1;
        } else if (strcmp(arg, "-o") == 0 || strcmp(arg, "--output") == 0) {
            if (!(a->output = sw_arg_value("retarget", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--map") == 0) {
            if (!(a->map_path = sw_arg_value("retarget", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--model-map") == 0) {
            if (!(a->model_map_path = sw_arg_value("retarget", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--rest-frame") == 0) {
            if (!(v = sw_arg_value("retarget", argc, argv, &i)) ||
                !sw_arg_int("retarget", arg, v, 0, SW_BVH_MAX_FRAMES - 1, &a->rest_frame))
                return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--up") == 0) {
            if (!(v = sw_arg_value("retarget", argc, argv, &i)) || !sw_arg_up("retarget", arg, v, &a->up))
                return SW_EXIT_USAGE;
        } else if (arg[0] == '-' && arg[1] != '\0') {
            fprintf(stderr, "slopewalk retarget: unknown option '%s' (see slopewalk retarget --help)\n", arg);
            return SW_EXIT_USAGE;
        } else if (!a->model_path) {
            a->model_path = arg;
        } else if (!a->character_path) {
            a->character_path = arg;
        } else {
            fprintf(stderr, "slopewalk retarget: unexpected argument '%s'\n", arg);
            return SW_EXIT_USAGE;
        }
    }
    if (!a->model_path || !a->character_path || (!a->output && !a->dry_run)) {
        fprintf(stderr, "slopewalk retarget: MODEL, CHARACTER.bvh and -o (or --dry-run) are required (see slopewalk retarget --help)\n");
        return SW_EXIT_USAGE;
    }
    return -1;
}

/* The inputs: the model, the character's BVH, the map files; on failure prints and returns 0. */
typedef struct inputs {
    sw_model *model;
    sw_bvh character;
    sw_role_map map, model_map;
    sw_up_detection up;
} inputs;

static void inputs_free(inputs *in) {
    sw_role_map_free(&in->model_map);
    sw_role_map_free(&in->map);
    sw_bvh_free(&in->character);
    sw_model_destroy(in->model);
}

static int inputs_read(const retarget_args *a, inputs *in) {
    memset(in, 0, sizeof *in);
    sw_result r = sw_model_load_file(a->model_path, NULL, &in->model);
    if (r != SW_OK) {
        fprintf(stderr, "%s: cannot load the model: %s\n", a->model_path, sw_result_string(r));
        return 0;
    }
    if (!sw_cli_read_clip("retarget", a->character_path, NULL, a->up, &in->character, &in->up)) return 0;
    sw_error err;
    if ((a->map_path && sw_role_map_read_file(a->map_path, &in->map, &err) != SW_OK) ||
        (a->model_map_path && sw_role_map_read_file(a->model_map_path, &in->model_map, &err) != SW_OK)) {
        sw_error_print(&err, stderr);
        return 0;
    }
    if (a->rest_frame >= in->character.frame_count) {
        fprintf(stderr, "%s: --rest-frame %d, but the file has %d frames\n", a->character_path, a->rest_frame,
                in->character.frame_count);
        return 0;
    }
    return 1;
}

int sw_cmd_retarget(int argc, char **argv) {
    retarget_args a;
    int status = parse_args(argc, argv, &a);
    if (status >= 0) return status;
    inputs in;
    if (!inputs_read(&a, &in)) {
        inputs_free(&in);
        return SW_EXIT_FAILURE;
    }
    sw_retarget_options o = {0};
    o.character_map = a.map_path ? &in.map : NULL;
    o.model_map = a.model_map_path ? &in.model_map : NULL;
    o.character_rest = a.rest_frame >= 0 ? in.character.values + (size_t)a.rest_frame * (size_t)in.character.skeleton.channel_count : NULL;
    o.character_name = a.character_path;
    sw_retarget rt;
    sw_error err;
    status = SW_EXIT_OK;
    if (sw_retarget_model(in.model, &in.character.skeleton, &o, &rt, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        status = SW_EXIT_FAILURE;
    } else if (a.dry_run) {
        sw_skeleton model_skeleton;
        int ok = sw_model_skeleton(in.model, &model_skeleton) == SW_OK;
        printf("model %s (%d joints):\n", a.model_path, model_skeleton.joint_count);
        ok = ok && sw_roles_print(&rt.model_roles, &model_skeleton, stdout);
        printf("character %s (%d joints, %d channels):\n", a.character_path, rt.skeleton.joint_count,
               rt.skeleton.channel_count);
        ok = ok && sw_roles_print(&rt.character_roles, &rt.skeleton, stdout);
        printf("%d of the character's joints take the model's change; leg length ratio %.4f\n", rt.transferred_joints,
               rt.leg_scale);
        sw_skeleton_free(&model_skeleton);
        if (!ok || fflush(stdout) != 0) status = SW_EXIT_FAILURE;
    } else if (sw_model_write_file(&rt.data, a.output, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        status = SW_EXIT_FAILURE;
    } else {
        fprintf(stderr, "wrote %s: %d joints, %d channels, %d of them with a role; leg length ratio %.4f\n", a.output,
                rt.skeleton.joint_count, rt.skeleton.channel_count, rt.transferred_joints, rt.leg_scale);
        if (in.up.converted)
            fprintf(stderr, "slopewalk retarget: the model is for %s turned to Y up: play it with the character's "
                            "walks turned the same way (slopewalk convert)\n", a.character_path);
    }
    sw_retarget_free(&rt);
    inputs_free(&in);
    return status;
}
