/* slopewalk eval MANIFEST: leave one person out, the method against three baselines
 * (docs/evaluation.md). */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out,
            "usage: slopewalk eval MANIFEST.tsv [options]\n\n"
            "Leaves each person out in turn, fits the others, predicts the person's walk at each of\n"
            "their captured slopes from their level walk through the runtime, and compares it with the\n"
            "captured walk; the same for three baselines (the level walk unchanged, the people's mean\n"
            "slope-minus-level difference, the method with every component) and for the steepest\n"
            "slope left out of the fit too (extrapolation). See docs/evaluation.md.\n\n"
            "  -o, --output FILE    write the table into FILE (atomically) instead of stdout\n"
            "  --holdout PERSON     leave out only this person\n"
            "  --json               print JSON instead of the table\n"
            "  --markdown           print the per-slope means as Markdown tables\n"
            "  --no-extrapolation   skip the extrapolation part\n"
            "  --frames N           frames of the time-aligned cycle, 8..1024          default %d\n"
            "  --components N       PCA components kept, 1..64                         default %d\n"
            "  --min-corr R         keep components with |r| >= R, (0, 1]              default %.1f\n"
            "  --band F             DTW band of the fits, fraction of the cycle, (0, 1]  default 0.2\n"
            "  --truth TRUTH.tsv    also score against truth walks (subject, slope, path: the walk a\n"
            "                       perfect method makes of each level walk, frame for frame)\n"
            "  --variants           evaluate every alignment variant, side by side (one table)\n",
            SW_FIT_DEFAULT_FRAMES, SW_PCA_DEFAULT_COMPONENTS, SW_FIT_DEFAULT_MIN_CORR);
    sw_arg_alignment_help(out);
    fprintf(out, "  --quiet              no progress on stderr\n\n"
                 "When every walk has its heel strikes beside it (FILE.contacts, as slopewalk gen --contacts\n"
                 "writes them), a second table compares in true phase, without DTW, with an oracle floor.\n\n"
                 "usage: slopewalk eval TRAIN.tsv --transfer MODEL.swm --test TEST.tsv [--rest-frame N] [--quiet]\n\n"
                 "Measured transfer (docs/retarget.md): fits TRAIN.tsv, then predicts every TEST.tsv person's\n"
                 "slope walks with that fit and with MODEL.swm (fitted on another skeleton, retargeted onto\n"
                 "this one), and prints a Markdown table of both errors and their ratio on the legs.\n"
                 "  --rest-frame N       each level walk's frame N is its rest pose (for the retarget)\n");
}

/* The hidden entry point of scripts/eval-tables.sh and the tests: writes the CMU-derived set and
 * its truth walks; --second-response: the differently shaped response (docs/evaluation.md). */
static int derive_cmu(int argc, char **argv, int i) {
    int second = argc == 5 && strcmp(argv[4], "--second-response") == 0;
    if (i != 1 || (argc != 4 && !second)) {
        fprintf(stderr, "slopewalk eval: --derive-cmu takes CMU_DIR OUTDIR [--second-response] and nothing else\n");
        return SW_EXIT_USAGE;
    }
    sw_derive_desc d = {0};
    d.cmu_dir = argv[i + 1];
    d.write_truth = 1;
    d.response = second ? SW_DERIVE_RESPONSE_STANCE_EARLY_SWING : SW_DERIVE_RESPONSE_CONTACT_SWING;
    sw_error err;
    if (sw_derive_write_set(&d, argv[i + 2], stderr, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    return SW_EXIT_OK;
}

/* The hidden diagnostic: where the change's phase structure is lost, stage by stage
 * (docs/evaluation.md). `--stages CMU_DIR WORK_DIR [--second-response] [--one-clip] [--markdown]`
 * and the fit's alignment options. */
static int stages(int argc, char **argv, int i) {
    if (i + 2 >= argc) {
        fprintf(stderr, "slopewalk eval: --stages takes CMU_DIR WORK_DIR\n");
        return SW_EXIT_USAGE;
    }
    const char *cmu = argv[i + 1], *work = argv[i + 2];
    sw_fit_options fo = {0};
    int markdown = 0, one_clip = 0;
    sw_derive_response response = SW_DERIVE_RESPONSE_CONTACT_SWING;
    for (int k = i + 3; k < argc; k++) {
        int alignment = sw_arg_alignment("eval", argc, argv, &k, &fo);
        if (alignment < 0) return SW_EXIT_USAGE;
        if (alignment > 0) continue;
        if (strcmp(argv[k], "--second-response") == 0) response = SW_DERIVE_RESPONSE_STANCE_EARLY_SWING;
        else if (strcmp(argv[k], "--markdown") == 0) markdown = 1;
        else if (strcmp(argv[k], "--one-clip") == 0) one_clip = 1;
        else {
            fprintf(stderr, "slopewalk eval: --stages does not take '%s'\n", argv[k]);
            return SW_EXIT_USAGE;
        }
    }
    sw_eval_stage_table table;
    sw_error err;
    if (sw_eval_stages_run(cmu, work, response, one_clip, &fo, &table, stderr, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    sw_eval_stages_print(&table, markdown, stdout);
    return fflush(stdout) == 0 ? SW_EXIT_OK : SW_EXIT_FAILURE;
}

/* eval TRAIN --transfer MODEL --test TEST: the native fit against the retargeted model. */
static int transfer(const char *train, const char *model_path, const char *test, const sw_eval_options *eo, int rest_frame) {
    sw_model *model;
    sw_error err;
    if (sw_model_read_file(model_path, NULL, &model, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    sw_transfer_options o = {0};
    o.fit = eo->fit;
    o.progress = eo->progress;
    o.has_rest_frame = rest_frame >= 0;
    o.rest_frame = rest_frame;
    sw_transfer_report report;
    int status = SW_EXIT_OK;
    if (sw_transfer_eval_run(train, test, model, &o, &report, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        status = SW_EXIT_FAILURE;
    } else {
        if (!sw_transfer_print_markdown(&report, stdout) || fflush(stdout) != 0) {
            fprintf(stderr, "slopewalk eval: cannot write the output\n");
            status = SW_EXIT_FAILURE;
        }
        sw_transfer_report_free(&report);
    }
    sw_model_destroy(model);
    return status;
}

typedef enum eval_mode { EVAL_LEAVE_ONE_OUT, EVAL_DERIVE_CMU, EVAL_STAGES } eval_mode;

typedef struct eval_args {
    sw_eval_options o;
    const char *manifest, *output, *transfer_model, *test;
    int json, markdown, variants, rest_frame; /* rest_frame -1: none given */
    eval_mode mode;
    int mode_arg; /* the index of --derive-cmu or --stages in argv */
} eval_args;

/* Reads the arguments into *a; returns -1 to go on, else the exit status (help shown, or a
 * usage error already reported). --derive-cmu and --stages end the reading: they take the rest
 * of the line themselves. */
static int parse_args(int argc, char **argv, eval_args *a) {
    memset(a, 0, sizeof *a);
    sw_eval_options *o = &a->o;
    o->progress = stderr;
    a->rest_frame = -1;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i], *v = NULL;
        int alignment = sw_arg_alignment("eval", argc, argv, &i, &o->fit);
        if (alignment < 0) return SW_EXIT_USAGE;
        if (alignment > 0) continue;
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            help(stdout);
            return SW_EXIT_OK;
        } else if (strcmp(arg, "--derive-cmu") == 0 || strcmp(arg, "--stages") == 0) {
            a->mode = strcmp(arg, "--derive-cmu") == 0 ? EVAL_DERIVE_CMU : EVAL_STAGES;
            a->mode_arg = i;
            return -1;
        } else if (strcmp(arg, "--quiet") == 0) {
            o->progress = NULL;
        } else if (strcmp(arg, "--json") == 0) {
            a->json = 1;
        } else if (strcmp(arg, "--markdown") == 0) {
            a->markdown = 1;
        } else if (strcmp(arg, "--no-extrapolation") == 0) {
            o->no_extrapolation = 1;
        } else if (strcmp(arg, "--variants") == 0) {
            a->variants = 1;
        } else if (strcmp(arg, "--truth") == 0) {
            if (!(o->truth = sw_arg_value("eval", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--transfer") == 0) {
            if (!(a->transfer_model = sw_arg_value("eval", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--test") == 0) {
            if (!(a->test = sw_arg_value("eval", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--rest-frame") == 0) {
            if (!(v = sw_arg_value("eval", argc, argv, &i)) ||
                !sw_arg_int("eval", arg, v, 0, SW_BVH_MAX_FRAMES - 1, &a->rest_frame))
                return SW_EXIT_USAGE;
        } else if (strcmp(arg, "-o") == 0 || strcmp(arg, "--output") == 0) {
            if (!(a->output = sw_arg_value("eval", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--holdout") == 0) {
            if (!(o->holdout = sw_arg_value("eval", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--frames") == 0) {
            if (!(v = sw_arg_value("eval", argc, argv, &i)) ||
                !sw_arg_int("eval", arg, v, 8, SW_MODEL_MAX_FRAMES, &o->fit.frames))
                return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--components") == 0) {
            if (!(v = sw_arg_value("eval", argc, argv, &i)) ||
                !sw_arg_int("eval", arg, v, 1, SW_MODEL_MAX_COMPONENTS, &o->fit.components))
                return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--min-corr") == 0) {
            if (!(v = sw_arg_value("eval", argc, argv, &i)) ||
                !sw_arg_double("eval", arg, v, 1e-9, 1.0, &o->fit.min_corr))
                return SW_EXIT_USAGE;
        } else if (strcmp(arg, "--band") == 0) {
            if (!(v = sw_arg_value("eval", argc, argv, &i)) ||
                !sw_arg_double("eval", arg, v, 1e-3, 1.0, &o->fit.dtw_band))
                return SW_EXIT_USAGE;
        } else if (arg[0] == '-' && arg[1] != '\0') {
            fprintf(stderr, "slopewalk eval: unknown option '%s' (see slopewalk eval --help)\n", arg);
            return SW_EXIT_USAGE;
        } else if (!a->manifest) {
            a->manifest = arg;
        } else {
            fprintf(stderr, "slopewalk eval: unexpected argument '%s'\n", arg);
            return SW_EXIT_USAGE;
        }
    }
    return -1;
}

/* The combinations of options that --transfer rules out; returns -1 to go on, else the exit
 * status. */
static int check_transfer_args(const eval_args *a) {
    if (!a->transfer_model != !a->test) {
        fprintf(stderr, "slopewalk eval: --transfer and --test go together\n");
        return SW_EXIT_USAGE;
    }
    if (a->transfer_model && (a->output || a->variants || a->o.truth)) {
        fprintf(stderr, "slopewalk eval: --transfer prints its table on stdout; -o, --variants and --truth are for the "
                        "leave-one-out table\n");
        return SW_EXIT_USAGE;
    }
    return -1;
}

/* eval MANIFEST --variants: every alignment variant in one table on stdout. */
static int run_variants(const eval_args *a) {
    if (a->json || a->o.holdout || a->output) {
        fprintf(stderr, "slopewalk eval: --variants prints one table to the standard output; it takes neither "
                        "--json, --holdout nor --output\n");
        return SW_EXIT_USAGE;
    }
    sw_error err;
    if (sw_eval_variants_run(a->manifest, &a->o, a->markdown, stdout, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    return fflush(stdout) == 0 ? SW_EXIT_OK : SW_EXIT_FAILURE;
}

/* Writes the leave-one-out report into -o's file, or prints it on stdout. */
static int write_report(const eval_args *a, const sw_eval_report *report) {
    if (a->output) {
        sw_eval_format format = a->json ? SW_EVAL_JSON : a->markdown ? SW_EVAL_MARKDOWN : SW_EVAL_TEXT;
        sw_error err;
        if (sw_eval_write_file(report, format, a->output, &err) != SW_OK) {
            sw_error_print(&err, stderr);
            return SW_EXIT_FAILURE;
        }
        return SW_EXIT_OK;
    }
    int ok = a->json ? sw_eval_print_json(report, stdout)
                     : a->markdown ? sw_eval_print_markdown(report, stdout) : sw_eval_print_text(report, stdout);
    if (!ok || fflush(stdout) != 0) {
        fprintf(stderr, "slopewalk eval: cannot write the output\n");
        return SW_EXIT_FAILURE;
    }
    return SW_EXIT_OK;
}

/* eval MANIFEST: the leave-one-out table. */
static int run_leave_one_out(const eval_args *a) {
    sw_eval_report report;
    sw_error err;
    if (sw_eval_run(a->manifest, &a->o, &report, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    int status = write_report(a, &report);
    sw_eval_report_free(&report);
    return status;
}

int sw_cmd_eval(int argc, char **argv) {
    eval_args a;
    int status = parse_args(argc, argv, &a);
    if (status >= 0) return status;
    if (a.mode == EVAL_DERIVE_CMU) return derive_cmu(argc, argv, a.mode_arg);
    if (a.mode == EVAL_STAGES) return stages(argc, argv, a.mode_arg);
    if (!a.manifest) {
        fprintf(stderr, "slopewalk eval: MANIFEST is required (see slopewalk eval --help)\n");
        return SW_EXIT_USAGE;
    }
    if ((status = check_transfer_args(&a)) >= 0) return status;
    if (a.transfer_model) return transfer(a.manifest, a.transfer_model, a.test, &a.o, a.rest_frame);
    if (a.json && a.markdown) {
        fprintf(stderr, "slopewalk eval: --json and --markdown exclude each other\n");
        return SW_EXIT_USAGE;
    }
    return a.variants ? run_variants(&a) : run_leave_one_out(&a);
}
