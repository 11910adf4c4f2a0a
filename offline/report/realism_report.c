/* The realism table's figures (slopewalk/offline/report.h): one SVG per condition and joint,
 * the reference's mean +- SD band against the model's curve, and realism.html showing them. */
#include <stdio.h>
#include <stdlib.h>

#include "slopewalk/offline/report.h"
#include "io/atomic_file.h"
#include "io/error_internal.h"
#include "io/fs.h"
#include "report/svg_plot.h"

/* realism_<condition>_<joint>.svg: the reference's mean and mean +- SD, the model's curve. */
static sw_result plot_one(const sw_realism *r, int c, int j, const char *dir, double *x, double *lo, double *hi,
                          sw_error *err) {
    const int n = r->sample_count;
    for (int k = 0; k < n; k++) {
        x[k] = 100.0 * k / (n - 1);
        lo[k] = r->mean[c][j][k] - r->sd[c][j][k];
        hi[k] = r->mean[c][j][k] + r->sd[c][j][k];
    }
    const char *cond = sw_ramp_condition_name((sw_ramp_condition)c), *joint = sw_sagittal_joint_name((sw_sagittal_joint)j);
    static const char *const axis[SW_SAGITTAL_COUNT] = {"hip flexion (deg)", "knee flexion (deg)",
                                                        "ankle dorsiflexion (deg)"};
    sw_plot_series s[4] = {
        {"real mean", x, r->mean[c][j], n, SW_PLOT_LINE, "#000000", 0},
        {"real mean +- SD", x, lo, n, SW_PLOT_LINE, "#999999", 1},
        {NULL, x, hi, n, SW_PLOT_LINE, "#999999", 1},
        {"model", x, r->model[c][j], n, SW_PLOT_LINE, "#d55e00", 0},
    };
    char title[128], name[96], path[4096];
    snprintf(title, sizeof title, "%s, %s (%g deg): model against real walking", joint, cond, r->slope_deg[c]);
    sw_plot plot = {title, "stride (%, 0 = heel strike)", axis[j], 560, 360, s, 4, NULL, 0, 0, 0, 100, 0, 0, 1, 0};
    snprintf(name, sizeof name, "realism_%s_%s.svg", cond, joint);
    if (!sw__path_join(path, sizeof path, dir, name)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, dir, 0, 0, "the output path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    return sw_plot_write_svg(&plot, path, err);
}

static sw_result write_html(FILE *f, const void *context, sw_error *err) {
    const sw_realism *r = context;
    (void)err;
    fprintf(f, "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>slopewalk: against real "
               "ramp walking</title>\n<style>body{font-family:sans-serif;max-width:1200px;margin:2em auto;color:#222}"
               "img{margin:4px}pre{background:#f6f6f6;padding:8px}</style></head><body>\n<h1>Against real ramp walking</h1>\n"
               "<p>The model's walks from %d level walks, right leg, people-averaged, against the reference's mean and "
               "between-person SD (docs/evaluation.md).</p>\n<pre>",
            r->people);
    sw_realism_print_text(r, f);
    fprintf(f, "</pre>\n");
    for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++) {
        if (!r->present[c]) continue;
        fprintf(f, "<h2>%s</h2>\n<p>", sw_ramp_condition_name((sw_ramp_condition)c));
        for (int j = 0; j < SW_SAGITTAL_COUNT; j++)
            fprintf(f, "<img src=\"realism_%s_%s.svg\" width=\"380\" alt=\"%s\">", sw_ramp_condition_name((sw_ramp_condition)c),
                    sw_sagittal_joint_name((sw_sagittal_joint)j), sw_sagittal_joint_name((sw_sagittal_joint)j));
        fprintf(f, "</p>\n");
    }
    fprintf(f, "</body></html>\n");
    return ferror(f) ? SW_ERROR_IO : SW_OK;
}

sw_result sw_realism_write_report(const sw_realism *r, const char *dir, sw_error *err) {
    sw__error_clear(err);
    if (!r || !r->values || !dir || !*dir) return SW_ERROR_INVALID_ARGUMENT;
    sw_result res = sw__mkdir_p(dir, err);
    if (res != SW_OK) return res;
    double *x = malloc(3 * (size_t)r->sample_count * sizeof *x);
    if (!x) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, dir, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    for (int c = 0; res == SW_OK && c < SW_RAMP_CONDITION_COUNT; c++)
        for (int j = 0; res == SW_OK && r->present[c] && j < SW_SAGITTAL_COUNT; j++)
            res = plot_one(r, c, j, dir, x, x + r->sample_count, x + 2 * r->sample_count, err);
    free(x);
    if (res != SW_OK) return res;
    char path[4096];
    if (!sw__path_join(path, sizeof path, dir, "realism.html")) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, dir, 0, 0, "the output path is too long");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    return sw__write_file(path, write_html, r, err);
}
