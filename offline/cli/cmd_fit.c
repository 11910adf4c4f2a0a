/* slopewalk fit MANIFEST -o MODEL: the offline fit and the model file. */
#include <stdio.h>
#include <string.h>

#include "cli.h"

static void help(FILE *out) {
    fprintf(out,
            "usage: slopewalk fit MANIFEST.tsv -o MODEL.swm [options]\n\n"
            "Fits the slope model (docs/fit.md): one gait cycle per clip, each on the timing of a\n"
            "reference level walk (docs/alignment.md), PCA, the components whose people-averaged\n"
            "scores correlate with the parameter, a line per component and a line of cycle duration;\n"
            "writes the model. A clip's right heel strikes are detected, or read from\n"
            "FILE.bvh.contacts beside it when that file exists (slopewalk gen --contacts writes them).\n\n"
            "  -o, --output MODEL   the model file to write                           required\n"
            "  --report DIR         also write report.json, SVG figures and index.html\n"
            "  --reference CSV      with --report: also the realism table against these real curves\n"
            "                       (slopewalk compare; ../shared/data/camargo2021/curves.csv)\n"
            "  --skeleton FILE      the common character (default: the first file's skeleton)\n"
            "  --right-foot JOINT   the right foot joint (default: found by name)\n"
            "  --left-foot JOINT    the left foot joint (default: found by name)\n"
            "  --weights LIST       DTW weights JOINT=W,JOINT=W (default: the leg joints, 1 each)\n"
            "  --frames N           frames of the time-aligned cycle, 8..1024          default %d\n"
            "  --components N       PCA components kept, 1..64                         default %d\n"
            "  --min-corr R         keep components with |r| >= R, (0, 1]              default %.1f\n"
            "  --band F             DTW band, fraction of the cycle, (0, 1]             default 0.2\n",
            SW_FIT_DEFAULT_FRAMES, SW_PCA_DEFAULT_COMPONENTS, SW_FIT_DEFAULT_MIN_CORR);
    sw_arg_alignment_help(out);
    fprintf(out, "  --quiet              no progress on stderr\n");
}

/* --reference: the realism table of the fitted model into the report's directory (before the
 * report, whose index links it). */
static sw_result realism_report(const sw_model_data *data, const char *manifest, const char *reference,
                                const char *dir, sw_error *err) {
    sw_model *model;
    sw_result r = sw_model_from_data(data, NULL, &model, err);
    if (r != SW_OK) return r;
    sw_reference_curves ref;
    sw_realism real;
    r = sw_reference_curves_read_file(reference, &ref, err);
    if (r == SW_OK) {
        r = sw_realism_run(model, manifest, &ref, NULL, &real, err);
        sw_reference_curves_free(&ref);
    }
    if (r == SW_OK) {
        r = sw_realism_write_report(&real, dir, err);
        sw_realism_free(&real);
    }
    sw_model_destroy(model);
    return r;
}

/* The command line: the fit's options and the files. */
typedef struct fit_args {
    sw_fit_options o;
    const char *manifest, *model_path, *report, *reference;
} fit_args;

/* Reads the arguments into *f; returns -1 to go on, else the exit status (help shown, or a
 * usage error already reported). */
static int parse_args(int argc, char **argv, fit_args *f) {
    memset(f, 0, sizeof *f);
    sw_fit_options *o = &f->o;
    o->progress = stderr;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = NULL;
        int alignment = sw_arg_alignment("fit", argc, argv, &i, o);
        if (alignment < 0) return SW_EXIT_USAGE;
        if (alignment > 0) continue;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            help(stdout);
            return SW_EXIT_OK;
        } else if (strcmp(a, "--quiet") == 0) {
            o->progress = NULL;
        } else if (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0) {
            if (!(f->model_path = sw_arg_value("fit", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--report") == 0) {
            if (!(f->report = sw_arg_value("fit", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--reference") == 0) {
            if (!(f->reference = sw_arg_value("fit", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--skeleton") == 0) {
            if (!(o->skeleton_path = sw_arg_value("fit", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--right-foot") == 0) {
            if (!(o->right_foot = sw_arg_value("fit", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--left-foot") == 0) {
            if (!(o->left_foot = sw_arg_value("fit", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--weights") == 0) {
            if (!(o->weights = sw_arg_value("fit", argc, argv, &i))) return SW_EXIT_USAGE;
        } else if (strcmp(a, "--frames") == 0) {
            if (!(v = sw_arg_value("fit", argc, argv, &i)) || !sw_arg_int("fit", a, v, 8, SW_MODEL_MAX_FRAMES, &o->frames))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--components") == 0) {
            if (!(v = sw_arg_value("fit", argc, argv, &i)) ||
                !sw_arg_int("fit", a, v, 1, SW_MODEL_MAX_COMPONENTS, &o->components))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--min-corr") == 0) {
            if (!(v = sw_arg_value("fit", argc, argv, &i)) || !sw_arg_double("fit", a, v, 1e-6, 1.0, &o->min_corr))
                return SW_EXIT_USAGE;
        } else if (strcmp(a, "--band") == 0) {
            if (!(v = sw_arg_value("fit", argc, argv, &i)) || !sw_arg_double("fit", a, v, 1e-6, 1.0, &o->dtw_band))
                return SW_EXIT_USAGE;
        } else if (a[0] == '-' && a[1] != '\0') {
            fprintf(stderr, "slopewalk fit: unknown option '%s' (see slopewalk fit --help)\n", a);
            return SW_EXIT_USAGE;
        } else if (f->manifest) {
            fprintf(stderr, "slopewalk fit: one manifest at a time ('%s' and '%s')\n", f->manifest, a);
            return SW_EXIT_USAGE;
        } else {
            f->manifest = a;
        }
    }
    if (f->reference && !f->report) {
        fprintf(stderr, "slopewalk fit: --reference needs --report DIR\n");
        return SW_EXIT_USAGE;
    }
    if (!f->manifest || !f->model_path) {
        fprintf(stderr, "slopewalk fit: %s is required (see slopewalk fit --help)\n",
                f->manifest ? "-o MODEL" : "MANIFEST");
        return SW_EXIT_USAGE;
    }
    return -1;
}

int sw_cmd_fit(int argc, char **argv) {
    fit_args f;
    int status = parse_args(argc, argv, &f);
    if (status >= 0) return status;
    const sw_fit_options *o = &f.o;
    sw_fit fit;
    sw_error err;
    if (sw_fit_run(f.manifest, o, &fit, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return SW_EXIT_FAILURE;
    }
    sw_model_data data;
    sw_fit_model_data(&fit, &data);
    status = SW_EXIT_OK;
    if (sw_model_write_file(&data, f.model_path, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        status = SW_EXIT_FAILURE;
    } else if (o->progress) {
        fprintf(o->progress, "wrote %s\n", f.model_path);
    }
    if (status == SW_EXIT_OK && f.reference &&
        realism_report(&data, f.manifest, f.reference, f.report, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        status = SW_EXIT_FAILURE;
    }
    if (status == SW_EXIT_OK && f.report) {
        if (sw_report_write(&fit, f.report, &err) != SW_OK) {
            sw_error_print(&err, stderr);
            status = SW_EXIT_FAILURE;
        } else if (o->progress) {
            fprintf(o->progress, "wrote the report into %s (open %s/index.html)\n", f.report, f.report);
        }
    }
    sw_fit_free(&fit);
    return status;
}
