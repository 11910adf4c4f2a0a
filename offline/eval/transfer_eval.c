/* Measured transfer (docs/retarget.md): a model made on another skeleton and retargeted, against
 * a model fitted natively on this skeleton's training people, both predicting held-out people's
 * slope walks from their level walks. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/eval.h"
#include "eval/level_walk.h"
#include "io/error_internal.h"

void sw_transfer_report_free(sw_transfer_report *report) {
    if (!report) return;
    free(report->rows);
    free(report->summary);
    memset(report, 0, sizeof *report);
}

static void add_errors(sw_eval_errors *sum, const sw_eval_errors *e) {
    sum->rms_all_deg += e->rms_all_deg;
    sum->rms_legs_deg += e->rms_legs_deg;
    sum->cycle_err_pct += e->cycle_err_pct;
}

static void scale_errors(sw_eval_errors *e, double k) {
    e->rms_all_deg *= k;
    e->rms_legs_deg *= k;
    e->cycle_err_pct *= k;
}

static void add_row(sw_transfer_row *sum, const sw_transfer_row *row) {
    sum->count++;
    add_errors(&sum->native, &row->native);
    add_errors(&sum->retargeted, &row->retargeted);
    add_errors(&sum->unchanged, &row->unchanged);
}

static void finish_row(sw_transfer_row *sum) {
    double k = sum->count ? 1.0 / sum->count : 0.0;
    scale_errors(&sum->native, k);
    scale_errors(&sum->retargeted, k);
    scale_errors(&sum->unchanged, k);
}

static int by_value(const void *a, const void *b) {
    double x = ((const sw_transfer_row *)a)->value, y = ((const sw_transfer_row *)b)->value;
    return (x > y) - (x < y);
}

/* Per-value means, ascending, and the overall mean: the distinct values sorted, then every row
 * added to its value's sum. */
static sw_result summarize(sw_transfer_report *r) {
    r->summary = calloc((size_t)(r->row_count ? r->row_count : 1), sizeof *r->summary);
    if (!r->summary) return SW_ERROR_OUT_OF_MEMORY;
    for (int i = 0; i < r->row_count; i++) r->summary[i].value = r->rows[i].value;
    qsort(r->summary, (size_t)r->row_count, sizeof *r->summary, by_value);
    for (int i = 0; i < r->row_count; i++)
        if (r->summary_count == 0 || r->summary[r->summary_count - 1].value != r->summary[i].value)
            r->summary[r->summary_count++].value = r->summary[i].value;
    for (int i = 0; i < r->row_count; i++) {
        sw_transfer_row key = {.value = r->rows[i].value};
        sw_transfer_row *sum = bsearch(&key, r->summary, (size_t)r->summary_count, sizeof *r->summary, by_value);
        add_row(sum, &r->rows[i]);
        add_row(&r->overall, &r->rows[i]);
    }
    for (int s = 0; s < r->summary_count; s++) finish_row(&r->summary[s]);
    finish_row(&r->overall);
    return SW_OK;
}

/* One held-out person: their level walk, then every captured non-zero value. */
static sw_result run_person(sw_eval_fold *fold, const sw_manifest *m, const char *manifest_path, const char *person,
                            const sw_model *model, const sw_transfer_options *o, sw_transfer_report *out, sw_error *err) {
    const char *level_path = NULL;
    for (int i = 0; i < m->row_count; i++)
        if (strcmp(m->rows[i].subject, person) == 0 && m->rows[i].value == 0.0) level_path = m->rows[i].path;
    if (!level_path) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, manifest_path, 0, 0, "%s has no level walk (%s = 0)", person, m->parameter);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_bvh level;
    const double *rest;
    sw_result r = sw__level_walk_read(level_path, o->has_rest_frame, o->rest_frame, &level, &rest, err);
    if (r != SW_OK) return r;
    r = sw_eval_fold_set_level(fold, &level, level_path, err);
    for (int i = 0; r == SW_OK && i < m->row_count; i++) {
        const sw_manifest_row *row = &m->rows[i];
        if (strcmp(row->subject, person) != 0 || row->value == 0.0) continue;
        sw_eval_row native;
        sw_transfer_row t = {0};
        r = sw_eval_fold_predict(fold, row->path, NULL, row->value, &native, err);
        if (r == SW_OK)
            r = sw_eval_fold_predict_model(fold, model, rest, &level, level_path, row->path, row->value, &t.retargeted, err);
        if (r != SW_OK) break;
        snprintf(t.person, sizeof t.person, "%s", person);
        t.value = row->value;
        t.count = 1;
        t.native = native.errors[SW_EVAL_METHOD];
        t.unchanged = native.errors[SW_EVAL_UNCHANGED];
        sw_transfer_row *rows = realloc(out->rows, (size_t)(out->row_count + 1) * sizeof *rows);
        if (!rows) {
            sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, "transfer", 0, 0, "out of memory");
            r = SW_ERROR_OUT_OF_MEMORY;
            break;
        }
        out->rows = rows;
        out->rows[out->row_count++] = t;
        if (o->progress)
            fprintf(o->progress, "transfer: %s at %g: legs native %.2f, retargeted %.2f, unchanged %.2f deg\n", person,
                    row->value, t.native.rms_legs_deg, t.retargeted.rms_legs_deg, t.unchanged.rms_legs_deg);
    }
    sw_bvh_free(&level);
    return r;
}

sw_result sw_transfer_eval_run(const char *train_manifest, const char *test_manifest, const sw_model *model,
                               const sw_transfer_options *options, sw_transfer_report *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!train_manifest || !test_manifest || !model) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "transfer", 0, 0, "a training manifest, a test manifest and a model");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_transfer_options o = options ? *options : (sw_transfer_options){0};
    sw_fit_options fo = o.fit;
    fo.progress = NULL;
    sw_fit fit;
    sw_result r = sw_fit_run(train_manifest, &fo, &fit, err);
    if (r != SW_OK) return r;
    sw_manifest test = {0};
    sw_eval_fold *fold = NULL;
    r = sw_manifest_read(test_manifest, &test, err);
    if (r == SW_OK) r = sw_eval_fold_create(&fit, &fo, &fold, err);
    if (r == SW_OK) snprintf(out->parameter, sizeof out->parameter, "%s", test.parameter);
    for (int i = 0; r == SW_OK && i < test.row_count; i++) {
        int seen = 0;
        for (int k = 0; k < i; k++) seen |= strcmp(test.rows[k].subject, test.rows[i].subject) == 0;
        if (seen) continue;
        out->person_count++;
        r = run_person(fold, &test, test_manifest, test.rows[i].subject, model, &o, out, err);
    }
    if (r == SW_OK && summarize(out) != SW_OK) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, "transfer", 0, 0, "out of memory");
        r = SW_ERROR_OUT_OF_MEMORY;
    }
    sw_eval_fold_free(fold);
    sw_manifest_free(&test);
    sw_fit_free(&fit);
    if (r != SW_OK) sw_transfer_report_free(out);
    return r;
}

static void cell(FILE *f, const sw_eval_errors *e) {
    fprintf(f, " %.2f / %.2f / %.1f |", e->rms_all_deg, e->rms_legs_deg, e->cycle_err_pct);
}

static void markdown_row(FILE *f, const sw_transfer_row *row, const char *label) {
    fprintf(f, "| %s |", label);
    cell(f, &row->native);
    cell(f, &row->retargeted);
    fprintf(f, " %.2f |", row->native.rms_legs_deg > 0 ? row->retargeted.rms_legs_deg / row->native.rms_legs_deg : 0.0);
    cell(f, &row->unchanged);
    fputc('\n', f);
}

int sw_transfer_print_markdown(const sw_transfer_report *r, FILE *f) {
    fprintf(f, "| %s | fitted on this skeleton | retargeted | legs ratio | unchanged |\n|---|---|---|---|---|\n",
            r->parameter);
    char label[64];
    for (int s = 0; s < r->summary_count; s++) {
        snprintf(label, sizeof label, "%g", r->summary[s].value);
        markdown_row(f, &r->summary[s], label);
    }
    markdown_row(f, &r->overall, "all");
    return !ferror(f);
}
