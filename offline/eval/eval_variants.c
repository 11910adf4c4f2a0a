/* The alignment variants side by side (docs/alignment.md): the same data and the same
 * comparisons for every way of putting the walks on the reference's timing. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "io/error_internal.h"
#include "slopewalk/offline/eval.h"

const sw_eval_variant sw_eval_variants[] = {
    {"default: linear, auto", SW_FIT_ALIGNMENT_LINEAR, SW_FIT_REFERENCE_MEDOID, SW_FIT_SLOPE_WALKS_AUTO},
    {"paper: dtw, medoid, direct", SW_FIT_ALIGNMENT_DTW, SW_FIT_REFERENCE_MEDOID, SW_FIT_SLOPE_WALKS_DIRECT},
    {"dtw, mean reference", SW_FIT_ALIGNMENT_DTW, SW_FIT_REFERENCE_MEAN, SW_FIT_SLOPE_WALKS_DIRECT},
    {"events, direct", SW_FIT_ALIGNMENT_EVENTS, SW_FIT_REFERENCE_MEDOID, SW_FIT_SLOPE_WALKS_DIRECT},
    {"events-dtw, direct", SW_FIT_ALIGNMENT_EVENTS_DTW, SW_FIT_REFERENCE_MEDOID, SW_FIT_SLOPE_WALKS_DIRECT},
    {"linear, direct", SW_FIT_ALIGNMENT_LINEAR, SW_FIT_REFERENCE_MEDOID, SW_FIT_SLOPE_WALKS_DIRECT},
    {"dtw, own-level", SW_FIT_ALIGNMENT_DTW, SW_FIT_REFERENCE_MEDOID, SW_FIT_SLOPE_WALKS_OWN_LEVEL},
    {"events, own-level", SW_FIT_ALIGNMENT_EVENTS, SW_FIT_REFERENCE_MEDOID, SW_FIT_SLOPE_WALKS_OWN_LEVEL},
    {"events-dtw, own-level", SW_FIT_ALIGNMENT_EVENTS_DTW, SW_FIT_REFERENCE_MEDOID, SW_FIT_SLOPE_WALKS_OWN_LEVEL},
    {"linear, own-level", SW_FIT_ALIGNMENT_LINEAR, SW_FIT_REFERENCE_MEDOID, SW_FIT_SLOPE_WALKS_OWN_LEVEL},
    {"events, mean, own-level", SW_FIT_ALIGNMENT_EVENTS, SW_FIT_REFERENCE_MEAN, SW_FIT_SLOPE_WALKS_OWN_LEVEL},
    {"linear, mean, own-level", SW_FIT_ALIGNMENT_LINEAR, SW_FIT_REFERENCE_MEAN, SW_FIT_SLOPE_WALKS_OWN_LEVEL},
};
const int sw_eval_variant_count = (int)(sizeof sw_eval_variants / sizeof sw_eval_variants[0]);

/* The summary rows of a report in one list: the values, then the extrapolated one. */
static int summary_rows(const sw_eval_report *r, const sw_eval_row **rows, int max) {
    int n = 0;
    for (int i = 0; i < r->interpolation.summary_count && n < max; i++) rows[n++] = &r->interpolation.summary[i];
    for (int i = 0; r->has_extrapolation && i < r->extrapolation.summary_count && n < max; i++)
        rows[n++] = &r->extrapolation.summary[i];
    return n;
}

enum { CAPTURED, TRUTH, PHASE, SHAPE, TABLES };

/* One cell: the method / unchanged leg ratio (captured or truth), the method / oracle floor leg
 * ratio in true phase, or the shape's mean r over the channels that took part, then the worst
 * channel's. "-" where the row has no such figure. */
static void cell(const sw_eval_row *row, int table, int leg_count, char *buf, size_t size) {
    if (table == PHASE) {
        if (!row->has_phase || !row->has_oracle) snprintf(buf, size, "-");
        else snprintf(buf, size, "%.2f", row->phase[SW_EVAL_METHOD].rms_legs_deg / row->oracle.rms_legs_deg);
    } else if (table == CAPTURED) {
        snprintf(buf, size, "%.2f", row->errors[SW_EVAL_METHOD].rms_legs_deg / row->errors[SW_EVAL_UNCHANGED].rms_legs_deg);
    } else if (table == TRUTH) {
        if (!row->truth_count) snprintf(buf, size, "-");
        else snprintf(buf, size, "%.2f", row->truth_legs_deg[SW_EVAL_METHOD] / row->truth_legs_deg[SW_EVAL_UNCHANGED]);
    } else {
        double sum = 0, worst = 1;
        int n = 0;
        for (int c = 0; c < leg_count; c++) {
            const sw_eval_shape *sh = &row->shape[SW_EVAL_METHOD][c];
            if (!sh->count) continue;
            sum += sh->r;
            worst = fmin(worst, sh->r);
            n++;
        }
        if (!n) snprintf(buf, size, "-");
        else snprintf(buf, size, "%.2f (%.2f)", sum / n, worst);
    }
}

static void print_tables(const sw_eval_report *reports, int count, int markdown, FILE *f) {
    static const char *const titles[TABLES] = {
        "Method / unchanged, RMS over the legs against the captured walks (both DTW-aligned onto the medoid)",
        "Method / unchanged, RMS over the legs against the truth walks (same phase of the level cycle)",
        "Method / oracle floor, RMS over the legs in true phase (heel strikes known, no DTW)",
        "Shape of the predicted change: Pearson's r, mean over the changing leg channels (worst channel)"};
    const sw_eval_row *head[64];
    int columns = summary_rows(&reports[0], head, 64);
    char buf[64];
    for (int t = 0; t < TABLES; t++) {
        int present = 0; /* a table with no figure at all (no truth walks, no known contacts) is left out */
        for (int v = 0; v < count && !present; v++) {
            const sw_eval_row *rows[64];
            int n = summary_rows(&reports[v], rows, 64);
            for (int c = 0; c < n && !present; c++) {
                cell(rows[c], t, reports[v].leg_count, buf, sizeof buf);
                present = strcmp(buf, "-") != 0;
            }
        }
        if (!present) continue;
        fprintf(f, markdown ? "\n%s:\n\n| variant |" : "\n%s:\n%-28s", titles[t], markdown ? "" : "variant");
        for (int c = 0; c < columns; c++) {
            snprintf(buf, sizeof buf, "%g%s", head[c]->value, c >= reports[0].interpolation.summary_count ? " x" : "");
            fprintf(f, markdown ? " %s |" : " | %12s", buf);
        }
        if (markdown) {
            fprintf(f, "\n|---|");
            for (int c = 0; c < columns; c++) fprintf(f, "---|");
        }
        fputc('\n', f);
        for (int v = 0; v < count; v++) {
            const sw_eval_row *rows[64];
            int n = summary_rows(&reports[v], rows, 64);
            fprintf(f, markdown ? "| %s |" : "%-28.28s", sw_eval_variants[v].name);
            for (int c = 0; c < columns; c++) {
                if (c < n) cell(rows[c], t, reports[v].leg_count, buf, sizeof buf);
                else snprintf(buf, sizeof buf, "-");
                fprintf(f, markdown ? " %s |" : " | %12s", buf);
            }
            fputc('\n', f);
        }
    }
    fprintf(f, "\n(x: the steepest value left out of the fit and extrapolated.)\n");
}

sw_result sw_eval_variants_run(const char *manifest_path, const sw_eval_options *options, int markdown, FILE *out,
                               sw_error *err) {
    sw_eval_report *reports = calloc((size_t)sw_eval_variant_count, sizeof *reports);
    if (!reports) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, "eval", 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    sw_result r = SW_OK;
    int done = 0;
    for (; done < sw_eval_variant_count && r == SW_OK; done++) {
        sw_eval_options o = options ? *options : (sw_eval_options){0};
        o.holdout = NULL;
        o.fit.alignment = sw_eval_variants[done].alignment;
        o.fit.reference = sw_eval_variants[done].reference;
        o.fit.slope_walks = sw_eval_variants[done].slope_walks;
        if (o.progress) fprintf(o.progress, "eval: variant %s\n", sw_eval_variants[done].name);
        r = sw_eval_run(manifest_path, &o, &reports[done], err);
    }
    if (r == SW_OK) {
        fprintf(out, "%s: every alignment variant, leave one person out (docs/alignment.md).\n", manifest_path);
        print_tables(reports, sw_eval_variant_count, markdown, out);
        if (ferror(out)) {
            sw__error_set(err, SW_ERROR_IO, "eval", 0, 0, "cannot write the output");
            r = SW_ERROR_IO;
        }
    }
    for (int v = 0; v < done; v++) sw_eval_report_free(&reports[v]);
    free(reports);
    return r;
}
