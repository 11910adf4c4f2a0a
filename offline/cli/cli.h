/* The slopewalk command-line tool: one file per command, this header between them. */
#ifndef SW_CLI_H
#define SW_CLI_H

#include "slopewalk/slopewalk_offline.h"

/* Exit statuses: 0 success, 1 bad input or a failed job, 2 a usage error. */
enum { SW_EXIT_OK = 0, SW_EXIT_FAILURE = 1, SW_EXIT_USAGE = 2 };

/* Each command gets the arguments after its name (argv[0] is the command name). */
int sw_cmd_info(int argc, char **argv);
int sw_cmd_gen(int argc, char **argv);
int sw_cmd_summary(int argc, char **argv);
int sw_cmd_fit(int argc, char **argv);
int sw_cmd_inspect(int argc, char **argv);
int sw_cmd_synth(int argc, char **argv);
int sw_cmd_eval(int argc, char **argv);
int sw_cmd_feet(int argc, char **argv);
int sw_cmd_retarget(int argc, char **argv);
int sw_cmd_compare(int argc, char **argv);
int sw_cmd_convert(int argc, char **argv);

/* Argument helpers: they print "slopewalk CMD: ..." on stderr and return 0 on a bad value. */
int sw_arg_int(const char *cmd, const char *option, const char *text, long min, long max, int *out);
int sw_arg_double(const char *cmd, const char *option, const char *text, double min, double max,
                  double *out);
int sw_arg_u64(const char *cmd, const char *option, const char *text, uint64_t *out);
/* A comma-separated list of at most max numbers in [min, max_value]. */
int sw_arg_double_list(const char *cmd, const char *option, const char *text, double min,
                       double max_value, double *out, int max, int *out_count);
/* The value of an option that takes one: argv[*i + 1], advancing *i; NULL (with a message)
 * when it is missing. */
const char *sw_arg_value(const char *cmd, int argc, char **argv, int *i);
/* A positional argument into args (at most max): 0, with a message, for an unknown option
 * (a '-' word) or one argument too many. */
int sw_arg_positional(const char *cmd, const char *arg, const char **args, int max, int *count);
/* 0, with a message, when both --json and --markdown are asked for. */
int sw_arg_formats(const char *cmd, int json, int markdown);
/* The model at path, or NULL with a message naming the file and the reason. */
sw_model *sw_arg_load_model(const char *path);
/* The exit status after printing to stdout: a failure, with a message, when printing failed
 * (ok 0) or stdout cannot be flushed. */
int sw_arg_flush(const char *cmd, int ok);

/* The alignment options of the fit (--alignment, --reference-walk, --slope-walks, --cycles) at argv[*i]:
 * 1 when argv[*i] was one (its value read into *o, *i advanced), 0 when it is another argument,
 * -1 on a bad or missing value (with a message). */
int sw_arg_alignment(const char *cmd, int argc, char **argv, int *i, sw_fit_options *o);

/* Prints the help lines of those options, with the defaults. */
void sw_arg_alignment_help(FILE *out);
/* --up's value: auto (SW_UP_UNKNOWN: detect), y or z. */
int sw_arg_up(const char *cmd, const char *option, const char *text, sw_up_axis *out);

/* Reads a BVH as the commands do (read_clip.c): the reader with `options` (NULL for the
 * defaults), then sw_bvh_orient with `up` (SW_UP_UNKNOWN: detect; a Z-up clip is turned to Y
 * up and, since nobody said so, a warning names the file). Prints any error and returns 0;
 * 1 with *out filled (sw_bvh_free) and *detection (optional) saying what was found. */
int sw_cli_read_clip(const char *cmd, const char *path, const sw_bvh_read_options *options, sw_up_axis up,
                     sw_bvh *out, sw_up_detection *detection);

/* The warning for a clip that looks Z up (nothing for any other verdict). */
void sw_cli_warn_up(const char *cmd, const char *path, const sw_up_detection *d);

#endif
