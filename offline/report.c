/* The fit's report: report.json, one SVG per figure of the paper, and index.html. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "error.h"
#include "fs.h"
#include "json.h"
#include "svg_plot.h"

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
    sw__json_string(f, fit->parameter);
    fprintf(f, ",\n  \"parameter_min\": %.10g,\n  \"parameter_max\": %.10g,\n", fit->parameter_min, fit->parameter_max);
    fprintf(f, "  \"frames\": %d,\n  \"channels\": %d,\n  \"people\": [", fit->frames, fit->channels);
    for (int p = 0; p < fit->person_count; p++) {
        if (p) fputs(", ", f);
        sw__json_string(f, fit->people[p]);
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
        sw__json_string(f, fit->people[smp->person]);
        fprintf(f, ", \"value\": %.10g, \"path\": ", smp->value);
        sw__json_string(f, smp->path);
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

static sw_result write_index(FILE *f, const void *context, sw_error *err);
typedef struct index_page {
    const sw_fit *fit;
    const figure *figures;
    int figure_count;
} index_page;

sw_result sw_report_write(const sw_fit *fit, const char *dir, sw_error *err) {
    sw__error_clear(err);
    if (!fit || !dir) return SW_ERROR_INVALID_ARGUMENT;
    sw_result r = sw__mkdir_p(dir, err);
    if (r != SW_OK) return r;
    char path[4096], label_x[96], title[320];
    snprintf(label_x, sizeof label_x, "%s", fit->parameter);
    if (strcmp(fit->parameter, "slope_deg") == 0) snprintf(label_x, sizeof label_x, "slope (deg)");

    /* index.html is written last and removed first, so a report that has one is complete. */
    if (!sw__path_join(path, sizeof path, dir, "index.html")) return SW_ERROR_INVALID_ARGUMENT;
    r = sw__remove_if_present(path, err);
    if (r != SW_OK) return r;
    sw__path_join(path, sizeof path, dir, "report.json");
    r = sw__write_file(path, write_json, fit, err);
    if (r != SW_OK) return r;

    const sw_pca *pca = &fit->pca;
    int k = pca->component_count, n = fit->sample_count, people = fit->person_count;
    /* Buffers big enough for any figure: one series per person (+ averages and lines). */
    sw_plot_series *series = calloc((size_t)people + 8, sizeof *series);
    double *xs = calloc(((size_t)people + 8) * ((size_t)n + 2), sizeof *xs);
    double *ys = calloc(((size_t)people + 8) * ((size_t)n + 2), sizeof *ys);
    char (*labels)[SW_NAME_MAX + 16] = calloc((size_t)people + 8, sizeof *labels);
    if (!series || !xs || !ys || !labels) {
        free(series);
        free(xs);
        free(ys);
        free(labels);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, dir, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
#define SX(i) (xs + (size_t)(i) * ((size_t)n + 2))
#define SY(i) (ys + (size_t)(i) * ((size_t)n + 2))
    figure figures[8];
    int figure_count = 0;

    /* Fig. 6: scores on components 1 and 2, one colour per person. */
    if (k >= 2 && r == SW_OK) {
        for (int p = 0; p < people; p++) {
            int m = 0;
            for (int i = 0; i < n; i++) {
                if (fit->samples[i].person != p) continue;
                SX(p)[m] = pca->scores[(size_t)i * (size_t)k];
                SY(p)[m] = pca->scores[(size_t)i * (size_t)k + 1];
                m++;
            }
            series[p] = (sw_plot_series){fit->people[p], SX(p), SY(p), m, SW_PLOT_POINTS, NULL, 0};
        }
        sw_plot plot = {"Scores on components 1 and 2, by person (paper Fig. 6)", "component 1 score",
                        "component 2 score", 0, 0, series, people, NULL, 0, 0, 0, 0, 0, 0, 0, 0};
        sw__path_join(path, sizeof path, dir, "fig06_scores_pc1_pc2.svg");
        r = sw_plot_write_svg(&plot, path, err);
        figures[figure_count++] = (figure){"fig06_scores_pc1_pc2.svg",
                                           "Fig. 6: every sample's scores on the first two components. Samples of one "
                                           "person cluster: the largest variation is between people, not slopes."};
    }
    /* Fig. 7: cumulative contribution. */
    if (r == SW_OK) {
        for (int i = 0; i < k; i++) {
            SX(0)[i] = i + 1;
            SY(0)[i] = sw_pca_cumulative_ratio(pca, i + 1);
        }
        series[0] = (sw_plot_series){"cumulative", SX(0), SY(0), k, SW_PLOT_LINE_POINTS, NULL, 0};
        sw_plot plot = {"Cumulative contribution (paper Fig. 7)", "components kept", "share of the variance",
                        0, 0, series, 1, NULL, 0, 1, 0, 0, 0, 1, 0, 1};
        sw__path_join(path, sizeof path, dir, "fig07_cumulative_contribution.svg");
        r = sw_plot_write_svg(&plot, path, err);
        figures[figure_count++] = (figure){"fig07_cumulative_contribution.svg",
                                           "Fig. 7: the share of the total variance the first components explain."};
    }
    /* Fig. 8: r per component, with the threshold. */
    if (r == SW_OK) {
        for (int s = 0; s < fit->side_count; s++) {
            for (int i = 0; i < k; i++) {
                SX(s)[i] = i + 1;
                SY(s)[i] = fit->sides[s].r[i];
            }
            series[s] = (sw_plot_series){side_name(&fit->sides[s]), SX(s), SY(s), k, SW_PLOT_BARS, NULL, 0};
        }
        double hl[2] = {-fit->min_corr, fit->min_corr};
        snprintf(title, sizeof title, "Pearson r of the people-averaged scores against %s (paper Fig. 8)", label_x);
        sw_plot plot = {title, "component", "r", 0, 0, series, fit->side_count, hl, 2, 1, 0, 0, -1, 1, 0, 1};
        sw__path_join(path, sizeof path, dir, "fig08_r_per_component.svg");
        r = sw_plot_write_svg(&plot, path, err);
        figures[figure_count++] = (figure){"fig08_r_per_component.svg",
                                           "Fig. 8: the correlation of each component's people-averaged score with the "
                                           "parameter; components beyond the dashed threshold are the slope components."};
    }
    /* Fig. 9 / 10: the highest-r and the lowest-r component of the first side. */
    const sw_fit_side *main_side = &fit->sides[0];
    int sign = main_side->side ? -1 : 1;
    int high = 0, low = 0;
    for (int i = 1; i < k; i++) {
        if (fabs(main_side->r[i]) > fabs(main_side->r[high])) high = i;
        if (fabs(main_side->r[i]) < fabs(main_side->r[low])) low = i;
    }
    for (int which = 0; which < 2 && r == SW_OK && k > 0; which++) {
        int c = which ? low : high;
        for (int p = 0; p < people; p++) {
            int m = person_series(fit, p, sign, c, SX(p), SY(p));
            series[p] = (sw_plot_series){fit->people[p], SX(p), SY(p), m, SW_PLOT_LINE_POINTS, NULL, 1};
        }
        int a = people, l = people + 1;
        for (int v = 0; v < main_side->value_count; v++) {
            SX(a)[v] = main_side->values[v];
            SY(a)[v] = main_side->average_scores[(size_t)v * (size_t)k + (size_t)c];
        }
        series[a] = (sw_plot_series){"average over people", SX(a), SY(a), main_side->value_count, SW_PLOT_POINTS, "#000000", 0};
        double x0 = main_side->values[0], x1 = main_side->values[main_side->value_count - 1];
        SX(l)[0] = x0;
        SX(l)[1] = x1;
        SY(l)[0] = main_side->intercept[c] + main_side->slope[c] * x0;
        SY(l)[1] = main_side->intercept[c] + main_side->slope[c] * x1;
        snprintf(labels[0], sizeof labels[0], "line (r = %.2f)", main_side->r[c]);
        series[l] = (sw_plot_series){labels[0], SX(l), SY(l), 2, SW_PLOT_LINE, "#000000", 0};
        snprintf(title, sizeof title, "Component %d score against %s: the %s-r component (paper Fig. %d)", c + 1,
                 label_x, which ? "lowest" : "highest", which ? 10 : 9);
        char ylab[48];
        snprintf(ylab, sizeof ylab, "component %d score", c + 1);
        sw_plot plot = {title, label_x, ylab, 760, 440, series, people + 2, NULL, 0, 0, 0, 0, 0, 0, 0, 0};
        const char *file = which ? "fig10_low_r_component.svg" : "fig09_high_r_component.svg";
        sw__path_join(path, sizeof path, dir, file);
        r = sw_plot_write_svg(&plot, path, err);
        figures[figure_count++] = (figure){file, which ? "Fig. 10: a low-r component: people's scores do not follow "
                                                         "the parameter together, the average stays flat."
                                                       : "Fig. 9: the highest-r component: each person's score (dashed) "
                                                         "and their average (black) follow the parameter."};
    }
    /* Fig. 14: cycle duration against the parameter, with the line of each side. */
    if (r == SW_OK) {
        for (int p = 0; p < people; p++) {
            int m = person_series(fit, p, 0, -1, SX(p), SY(p));
            series[p] = (sw_plot_series){fit->people[p], SX(p), SY(p), m, SW_PLOT_POINTS, NULL, 0};
        }
        for (int s = 0; s < fit->side_count; s++) {
            const sw_fit_side *side = &fit->sides[s];
            int l = people + s;
            SX(l)[0] = side->values[0];
            SX(l)[1] = side->values[side->value_count - 1];
            for (int e = 0; e < 2; e++) SY(l)[e] = side->cycle_intercept + side->cycle_slope * SX(l)[e];
            snprintf(labels[1 + s], sizeof labels[1 + s], "%s line (%+.4f s/unit)", side_name(side), side->cycle_slope);
            series[l] = (sw_plot_series){labels[1 + s], SX(l), SY(l), 2, SW_PLOT_LINE, "#000000", s == 1};
        }
        snprintf(title, sizeof title, "Gait cycle duration against %s (paper Fig. 14)", label_x);
        sw_plot plot = {title, label_x, "cycle duration (s)", 760, 440, series, people + fit->side_count, NULL, 0, 0,
                        0, 0, 0, 0, 0, 0};
        sw__path_join(path, sizeof path, dir, "fig14_cycle_duration.svg");
        r = sw_plot_write_svg(&plot, path, err);
        figures[figure_count++] = (figure){"fig14_cycle_duration.svg",
                                           "Fig. 14: each sample's cycle duration and the least-squares line the "
                                           "runtime stretches the cycle by."};
    }
#undef SX
#undef SY
    free(series);
    free(xs);
    free(ys);
    free(labels);
    if (r != SW_OK) return r;

    sw__path_join(path, sizeof path, dir, "index.html");
    index_page page = {fit, figures, figure_count};
    return sw__write_file(path, write_index, &page, err);
}

/* sw__write_file's writer of index.html. */
static sw_result write_index(FILE *f, const void *context, sw_error *err) {
    (void)err;
    const index_page *page = context;
    const sw_fit *fit = page->fit;
    const figure *figures = page->figures;
    int k = fit->pca.component_count, figure_count = page->figure_count;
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
    for (int i = 0; i < figure_count; i++)
        fprintf(f, "<figure><img src=\"%s\" alt=\"%s\" width=\"760\"><figcaption>%s</figcaption></figure>\n",
                figures[i].file, figures[i].file, figures[i].caption);
    fprintf(f, "</body></html>\n");
    return SW_OK;
}
