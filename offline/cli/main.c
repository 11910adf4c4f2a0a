/* slopewalk: the offline tool. A thin layer over slopewalk_offline.h: each command parses its
 * arguments, calls the library and prints. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const struct {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *summary;
} commands[] = {
    {"info", sw_cmd_info, "print what a BVH file holds (joints, channels, frames)"},
    {"gen", sw_cmd_gen, "generate the built-in synthetic treadmill walk set, or walks from real curves"},
    {"summary", sw_cmd_summary, "read every file a manifest lists and print a summary"},
    {"fit", sw_cmd_fit, "fit a slope model from a manifest of walks and write the model file"},
    {"inspect", sw_cmd_inspect, "print what a model file holds (--json for JSON)"},
    {"synth", sw_cmd_synth, "play a level walk at a slope through the runtime and write a BVH"},
    {"retarget", sw_cmd_retarget, "move a model onto another character's skeleton (--dry-run: the roles)"},
    {"convert", sw_cmd_convert, "re-write a BVH: up axis, rotation order, units, frames"},
    {"eval", sw_cmd_eval, "leave one person out: the method against baselines, per slope"},
    {"feet", sw_cmd_feet, "the feet against the slope's plane, without and with the foot IK"},
    {"compare", sw_cmd_compare, "a model's walks against real ramp walking (the realism table)"},
};
#define COMMAND_COUNT (sizeof commands / sizeof commands[0])

static void usage(FILE *out) {
    fprintf(out, "usage: slopewalk COMMAND [options]   (slopewalk COMMAND --help for its options)\n\n"
                 "commands:\n");
    for (size_t i = 0; i < COMMAND_COUNT; i++)
        fprintf(out, "  %-8s %s\n", commands[i].name, commands[i].summary);
    fprintf(out, "\n  --version  print the version\n"
                 "\nexit status: 0 success, 1 bad input or a failed job, 2 a usage error\n");
}

int main(int argc, char **argv) {
    if (argc < 2) {
        usage(stderr);
        return SW_EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) {
        usage(stdout);
        return SW_EXIT_OK;
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("slopewalk %s\n", sw_version_string());
        return SW_EXIT_OK;
    }
    for (size_t i = 0; i < COMMAND_COUNT; i++)
        if (strcmp(argv[1], commands[i].name) == 0) return commands[i].run(argc - 1, argv + 1);
    fprintf(stderr, "slopewalk: unknown command '%s'\n\n", argv[1]);
    usage(stderr);
    return SW_EXIT_USAGE;
}
