/* The fit's report: report.json, one SVG per figure of the paper, and index.html. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/report.h"
#include "slopewalk/offline/json.h"
#include "io/atomic_file.h"
#include "io/error_internal.h"
#include "io/fs.h"
#include "report/svg_plot.h"

static void json_numbers(FILE *f, const double *v, int n) {
    fputc('[', f);
    for (int i = 0; i < n; i++) fprintf(f, "%s%.10g", i ? ", " : "", v[i]);
    fputc(']', f);
}

static const char *side_name(const sw_fit_side *side) { return side->side ? "downhill" : "uphill"; }

/* sw__write_file's writer of report.json. */
static sw_result write_json(FILE *f, const void *context, sw_error *err) {
    (void)err;
    const sw_fit *fit = context;
    const sw_pca *pca = &fit->pca;
    int k = pca->component_count;
    fprintf(f, "{\n  \"parameter\": ");
    sw_json_write_string(f, fit->parameter);
    fprintf(f, ",\n  \"parameter_min\": %.10g,\n  \"parameter_max\": %.10g,\n", fit->parameter_min, fit->parameter_max);
    fprintf(f, "  \"frames\": %d,\n  \"channels\": %d,\n  \"people\": [", fit->frames, fit->channels);
    for (int p = 0; p < fit->person_count; p++) {
        if (p) fputs(", ", f);
        sw_json_write_string(f, fit->people[p]);
    }
    fprintf(f, "],\n  \"reference_sample\": %d,\n", fit->reference_sample);
    fprintf(f, "  \"eigenvalues\": ");
    json_numbers(f, pca->variances, k);
    fprintf(f, ",\n  \"total_variance\": %.10g,\n  \"cumulative_contribution\": [", pca->total_variance);
    for (int i = 1; i <= k; i++) fprintf(f, "%s%.10g", i > 1 ? ", " : "", sw_pca_cumulative_ratio(pca, i));
    fprintf(f, "],\n  \"min_corr\": %.10g,\n  \"sides\": [\n", fit->min_corr);
    for (int s = 0; s < fit->side_count; s++) {
        const sw_fit_side *side = &fit->sides[s];
        fprintf(f, "    {\"side\": \"%s\", \"values\": ", side_name(side));
        json_numbers(f, side->values, side->value_count);
        fprintf(f, ",\n     \"r\": ");
        json_numbers(f, side->r, k);
        fprintf(f, ",\n     \"intercept\": ");
        json_numbers(f, side->intercept, k);
        fprintf(f, ",\n     \"slope\": ");
        json_numbers(f, side->slope, k);
        fprintf(f, ",\n     \"selected\": [");
        for (int q = 0; q < side->selected_count; q++) fprintf(f, "%s%d", q ? ", " : "", side->selected[q] + 1);
        fprintf(f, "],\n     \"average_scores\": [");
        for (int v = 0; v < side->value_count; v++) {
            fputs(v ? ", " : "", f);
            json_numbers(f, side->average_scores + (size_t)v * (size_t)k, k);
        }
        fprintf(f, "],\n     \"cycle_time\": {\"intercept\": %.10g, \"slope\": %.10g, \"r\": %.10g}}%s\n",
                side->cycle_intercept, side->cycle_slope, side->cycle_r, s + 1 < fit->side_count ? "," : "");
    }
    fprintf(f, "  ],\n  \"samples\": [\n");
    for (int i = 0; i < fit->sample_count; i++) {
        const sw_fit_sample *smp = &fit->samples[i];
        fprintf(f, "    {\"subject\": ");
        sw_json_write_string(f, fit->people[smp->person]);
        fprintf(f, ", \"value\": %.10g, \"path\": ", smp->value);
        sw_json_write_string(f, smp->path);
        fprintf(f, ", \"cycles\": %d, \"first_frame\": %d, \"last_frame\": %d, \"duration\": %.10g, \"dtw_cost\": %.10g, \"scores\": ",
                smp->cycle_count, smp->first_frame, smp->last_frame, smp->duration, smp->dtw_cost);
        json_numbers(f, pca->scores + (size_t)i * (size_t)k, k);
        fprintf(f, "}%s\n", i + 1 < fit->sample_count ? "," : "");
    }
    fprintf(f, "  ]\n}\n");
    return SW_OK;
}

/* Per person: the parameter values and one score (or duration) of their samples, sorted by
 * value so that a line joins them in order. */
static int person_series(const sw_fit *fit, int person, int side_sign, int component, double *x, double *y) {
    int n = 0;
    for (int i = 0; i < fit->sample_count; i++) {
        const sw_fit_sample *s = &fit->samples[i];
        if (s->person != person || s->value * side_sign < 0) continue;
        x[n] = s->value;
        y[n] = component >= 0 ? fit->pca.scores[(size_t)i * (size_t)fit->pca.component_count + (size_t)component]
                              : s->duration;
        n++;
    }
    for (int a = 1; a < n; a++)
        for (int b = a; b > 0 && x[b - 1] > x[b]; b--) {
            double t = x[b];
            x[b] = x[b - 1];
            x[b - 1] = t;
            t = y[b];
            y[b] = y[b - 1];
            y[b - 1] = t;
        }
    return n;
}

typedef struct figure {
    const char *file, *caption;
} figure;

/* What the figures share: the fit, the folder, the parameter's axis label, buffers big
 * enough for any figure (one series per person, plus averages and lines, each of up to
 * samples + 2 points) and the figures written so far, for index.html. */
typedef struct report {
    const sw_fit *fit;
    const char *dir;
    char label_x[96];
    int points;                              /* per series buffer: samples + 2 */
    sw_plot_series *series;
    double *xs, *ys;
    char (*labels)[SW_NAME_MAX + 16];
    figure figures[8];
    int figure_count;
    sw_error *err;
} report;

static double *series_x(report *rp, int i) { return rp->xs + (size_t)i * (size_t)rp->points; }
static double *series_y(report *rp, int i) { return rp->ys + (size_t)i * (size_t)rp->points; }

static void report_free(report *rp) {
    free(rp->series);
    free(rp->xs);
    free(rp->ys);
    free(rp->labels);
}

static sw_result report_init(report *rp, const sw_fit *fit, const char *dir, sw_error *err) {
    memset(rp, 0, sizeof *rp);
    rp->fit = fit;
    rp->dir = dir;
    rp->err = err;
    snprintf(rp->label_x, sizeof rp->label_x, "%s", fit->parameter);
    if (strcmp(fit->parameter, "slope_deg") == 0) snprintf(rp->label_x, sizeof rp->label_x, "slope (deg)");
    size_t series = (size_t)fit->person_count + 8;
    rp->points = fit->sample_count + 2;
    rp->series = calloc(series, sizeof *rp->series);
    rp->xs = calloc(series * (size_t)rp->points, sizeof *rp->xs);
    rp->ys = calloc(series * (size_t)rp->points, sizeof *rp->ys);
    rp->labels = calloc(series, sizeof *rp->labels);
    if (rp->series && rp->xs && rp->ys && rp->labels) return SW_OK;
    report_free(rp);
    sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, dir, 0, 0, "out of memory");
    return SW_ERROR_OUT_OF_MEMORY;
}

/* Writes one figure into the folder and lists it for index.html. */
static sw_result report_plot(report *rp, const sw_plot *plot, const char *file, const char *caption) {
    char path[4096];
    sw__path_join(path, sizeof path, rp->dir, file);
    sw_result r = sw_plot_write_svg(plot, path, rp->err);
    rp->figures[rp->figure_count++] = (figure){file, caption};
    return r;
}

/* Fig. 6: scores on components 1 and 2, one colour per person. */
static sw_result fig06_scores(report *rp) {
    const sw_fit *fit = rp->fit;
    const sw_pca *pca = &fit->pca;
    int k = pca->component_count, people = fit->person_count;
    for (int p = 0; p < people; p++) {
        int m = 0;
        for (int i = 0; i < fit->sample_count; i++) {
            if (fit->samples[i].person != p) continue;
            series_x(rp, p)[m] = pca->scores[(size_t)i * (size_t)k];
            series_y(rp, p)[m] = pca->scores[(size_t)i * (size_t)k + 1];
            m++;
        }
        rp->series[p] = (sw_plot_series){fit->people[p], series_x(rp, p), series_y(rp, p), m, SW_PLOT_POINTS, NULL, 0};
    }
    sw_plot plot = {"Scores on components 1 and 2, by person (paper Fig. 6)", "component 1 score",
                    "component 2 score", 0, 0, rp->series, people, NULL, 0, 0, 0, 0, 0, 0, 0, 0};
    return report_plot(rp, &plot, "fig06_scores_pc1_pc2.svg",
                       "Fig. 6: every sample's scores on the first two components. Samples of one "
                       "person cluster: the largest variation is between people, not slopes.");
}

/* Fig. 7: cumulative contribution. */
static sw_result fig07_cumulative(report *rp) {
    const sw_pca *pca = &rp->fit->pca;
    int k = pca->component_count;
    for (int i = 0; i < k; i++) {
        series_x(rp, 0)[i] = i + 1;
        series_y(rp, 0)[i] = sw_pca_cumulative_ratio(pca, i + 1);
    }
    rp->series[0] = (sw_plot_series){"cumulative", series_x(rp, 0), series_y(rp, 0), k, SW_PLOT_LINE_POINTS, NULL, 0};
    sw_plot plot = {"Cumulative contribution (paper Fig. 7)", "components kept", "share of the variance",
                    0, 0, rp->series, 1, NULL, 0, 1, 0, 0, 0, 1, 0, 1};
    return report_plot(rp, &plot, "fig07_cumulative_contribution.svg",
                       "Fig. 7: the share of the total variance the first components explain.");
}

/* Fig. 8: r per component, with the threshold. */
static sw_result fig08_r(report *rp) {
    const sw_fit *fit = rp->fit;
    int k = fit->pca.component_count;
    for (int s = 0; s < fit->side_count; s++) {
        for (int i = 0; i < k; i++) {
            series_x(rp, s)[i] = i + 1;
            series_y(rp, s)[i] = fit->sides[s].r[i];
        }
        rp->series[s] = (sw_plot_series){side_name(&fit->sides[s]), series_x(rp, s), series_y(rp, s), k, SW_PLOT_BARS, NULL, 0};
    }
    double hl[2] = {-fit->min_corr, fit->min_corr};
    char title[320];
    snprintf(title, sizeof title, "Pearson r of the people-averaged scores against %s (paper Fig. 8)", rp->label_x);
    sw_plot plot = {title, "component", "r", 0, 0, rp->series, fit->side_count, hl, 2, 1, 0, 0, -1, 1, 0, 1};
    return report_plot(rp, &plot, "fig08_r_per_component.svg",
                       "Fig. 8: the correlation of each component's people-averaged score with the "
                       "parameter; components beyond the dashed threshold are the slope components.");
}

/* Fig. 9 (lowest = 0) and Fig. 10 (lowest = 1): component c's score against the parameter on
 * the first side, per person, their average and its line. */
static sw_result fig09_10_component(report *rp, int c, int lowest) {
    const sw_fit *fit = rp->fit;
    const sw_fit_side *side = &fit->sides[0];
    int k = fit->pca.component_count, people = fit->person_count;
    for (int p = 0; p < people; p++) {
        int m = person_series(fit, p, side->side ? -1 : 1, c, series_x(rp, p), series_y(rp, p));
        rp->series[p] = (sw_plot_series){fit->people[p], series_x(rp, p), series_y(rp, p), m, SW_PLOT_LINE_POINTS, NULL, 1};
    }
    int a = people, l = people + 1;
    for (int v = 0; v < side->value_count; v++) {
        series_x(rp, a)[v] = side->values[v];
        series_y(rp, a)[v] = side->average_scores[(size_t)v * (size_t)k + (size_t)c];
    }
    rp->series[a] = (sw_plot_series){"average over people", series_x(rp, a), series_y(rp, a), side->value_count,
                                     SW_PLOT_POINTS, "#000000", 0};
    double x0 = side->values[0], x1 = side->values[side->value_count - 1];
    series_x(rp, l)[0] = x0;
    series_x(rp, l)[1] = x1;
    series_y(rp, l)[0] = side->intercept[c] + side->slope[c] * x0;
    series_y(rp, l)[1] = side->intercept[c] + side->slope[c] * x1;
    snprintf(rp->labels[0], sizeof rp->labels[0], "line (r = %.2f)", side->r[c]);
    rp->series[l] = (sw_plot_series){rp->labels[0], series_x(rp, l), series_y(rp, l), 2, SW_PLOT_LINE, "#000000", 0};
    char title[320], ylab[48];
    snprintf(title, sizeof title, "Component %d score against %s: the %s-r component (paper Fig. %d)", c + 1,
             rp->label_x, lowest ? "lowest" : "highest", lowest ? 10 : 9);
    snprintf(ylab, sizeof ylab, "component %d score", c + 1);
    sw_plot plot = {title, rp->label_x, ylab, 760, 440, rp->series, people + 2, NULL, 0, 0, 0, 0, 0, 0, 0, 0};
    return report_plot(rp, &plot, lowest ? "fig10_low_r_component.svg" : "fig09_high_r_component.svg",
                       lowest ? "Fig. 10: a low-r component: people's scores do not follow "
                                "the parameter together, the average stays flat."
                              : "Fig. 9: the highest-r component: each person's score (dashed) "
                                "and their average (black) follow the parameter.");
}

/* Fig. 14: cycle duration against the parameter, with the line of each side. */
static sw_result fig14_duration(report *rp) {
    const sw_fit *fit = rp->fit;
    int people = fit->person_count;
    for (int p = 0; p < people; p++) {
        int m = person_series(fit, p, 0, -1, series_x(rp, p), series_y(rp, p));
        rp->series[p] = (sw_plot_series){fit->people[p], series_x(rp, p), series_y(rp, p), m, SW_PLOT_POINTS, NULL, 0};
    }
    for (int s = 0; s < fit->side_count; s++) {
        const sw_fit_side *side = &fit->sides[s];
        int l = people + s;
        series_x(rp, l)[0] = side->values[0];
        series_x(rp, l)[1] = side->values[side->value_count - 1];
        for (int e = 0; e < 2; e++) series_y(rp, l)[e] = side->cycle_intercept + side->cycle_slope * series_x(rp, l)[e];
        snprintf(rp->labels[1 + s], sizeof rp->labels[1 + s], "%s line (%+.4f s/unit)", side_name(side), side->cycle_slope);
        rp->series[l] = (sw_plot_series){rp->labels[1 + s], series_x(rp, l), series_y(rp, l), 2, SW_PLOT_LINE, "#000000", s == 1};
    }
    char title[320];
    snprintf(title, sizeof title, "Gait cycle duration against %s (paper Fig. 14)", rp->label_x);
    sw_plot plot = {title, rp->label_x, "cycle duration (s)", 760, 440, rp->series, people + fit->side_count, NULL, 0, 0,
                    0, 0, 0, 0, 0, 0};
    return report_plot(rp, &plot, "fig14_cycle_duration.svg",
                       "Fig. 14: each sample's cycle duration and the least-squares line the "
                       "runtime stretches the cycle by.");
}

/* A link to realism.html when it lies beside the report (slopewalk fit --reference writes it). */
static void realism_link(FILE *f, const char *dir) {
    char realism[4096];
    FILE *rf = sw__path_join(realism, sizeof realism, dir, "realism.html") ? fopen(realism, "r") : NULL;
    if (!rf) return;
    fclose(rf);
    fprintf(f, "<h2>Against real ramp walking</h2>\n<p>The model's walks against real curves, per condition and "
               "joint: <a href=\"realism.html\">realism.html</a>.</p>\n");
}

/* sw__write_file's writer of index.html: the fit in numbers (one table per side), every figure
 * with its caption and, when present, the link to the realism table. */
static sw_result write_index_page(FILE *f, const void *context, sw_error *err) {
    (void)err;
    const report *rp = context;
    const sw_fit *fit = rp->fit;
    int k = fit->pca.component_count;
    fprintf(f, "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>slopewalk fit report</title>\n"
               "<style>body{font-family:sans-serif;max-width:820px;margin:2em auto;color:#222}"
               "figure{margin:2em 0}figcaption{color:#444}table{border-collapse:collapse}"
               "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}</style></head><body>\n"
               "<h1>slopewalk fit report</h1>\n<p>%d people, %d samples, parameter <b>%s</b> from %g to %g; "
               "%d components, cycles of %d frames x %d channels. The numbers are in "
               "<a href=\"report.json\">report.json</a>.</p>\n",
            fit->person_count, fit->sample_count, fit->parameter, fit->parameter_min, fit->parameter_max, k,
            fit->frames, fit->channels);
    for (int s = 0; s < fit->side_count; s++) {
        const sw_fit_side *side = &fit->sides[s];
        fprintf(f, "<h2>%s</h2>\n<table><tr><th>component</th><th>r</th><th>intercept</th><th>slope</th><th>kept</th></tr>\n",
                side_name(side));
        for (int i = 0; i < k; i++)
            fprintf(f, "<tr><td>%d</td><td>%.3f</td><td>%.4g</td><td>%.4g</td><td>%s</td></tr>\n", i + 1, side->r[i],
                    side->intercept[i], side->slope[i], fabs(side->r[i]) >= fit->min_corr ? "yes" : "");
        fprintf(f, "</table>\n<p>cycle duration: %.4f s %+.5f s per unit (r = %.3f)</p>\n", side->cycle_intercept,
                side->cycle_slope, side->cycle_r);
    }
    for (int i = 0; i < rp->figure_count; i++)
        fprintf(f, "<figure><img src=\"%s\" alt=\"%s\" width=\"760\"><figcaption>%s</figcaption></figure>\n",
                rp->figures[i].file, rp->figures[i].file, rp->figures[i].caption);
    realism_link(f, rp->dir);
    fprintf(f, "</body></html>\n");
    return SW_OK;
}

static sw_result write_index(const report *rp) {
    char path[4096];
    sw__path_join(path, sizeof path, rp->dir, "index.html");
    return sw__write_file(path, write_index_page, rp, rp->err);
}

sw_result sw_report_write(const sw_fit *fit, const char *dir, sw_error *err) {
    sw__error_clear(err);
    if (!fit || !dir) return SW_ERROR_INVALID_ARGUMENT;
    sw_result r = sw__mkdir_p(dir, err);
    if (r != SW_OK) return r;
    /* index.html is written last and removed first, so a report that has one is complete. */
    char path[4096];
    if (!sw__path_join(path, sizeof path, dir, "index.html")) return SW_ERROR_INVALID_ARGUMENT;
    r = sw__remove_if_present(path, err);
    if (r != SW_OK) return r;
    sw__path_join(path, sizeof path, dir, "report.json");
    r = sw__write_file(path, write_json, fit, err);
    if (r != SW_OK) return r;

    report rp;
    r = report_init(&rp, fit, dir, err);
    if (r != SW_OK) return r;
    int k = fit->pca.component_count;
    if (k >= 2) r = fig06_scores(&rp);
    if (r == SW_OK) r = fig07_cumulative(&rp);
    if (r == SW_OK) r = fig08_r(&rp);
    /* Fig. 9 and 10: the highest-r and the lowest-r component of the first side */
    const sw_fit_side *side = &fit->sides[0];
    int high = 0, low = 0;
    for (int i = 1; i < k; i++) {
        if (fabs(side->r[i]) > fabs(side->r[high])) high = i;
        if (fabs(side->r[i]) < fabs(side->r[low])) low = i;
    }
    if (r == SW_OK && k > 0) r = fig09_10_component(&rp, high, 0);
    if (r == SW_OK && k > 0) r = fig09_10_component(&rp, low, 1);
    if (r == SW_OK) r = fig14_duration(&rp);
    if (r == SW_OK) r = write_index(&rp);
    report_free(&rp);
    return r;
}
