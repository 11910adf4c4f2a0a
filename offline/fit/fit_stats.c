/* The fit's statistics: people-averaged scores, Pearson's r, least-squares lines, selection. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/fit.h"
#include "io/error_internal.h"
#include "fit/fit_stats.h"

double sw__pearson(const double *x, const double *y, int n) {
    double mx = 0, my = 0;
    for (int i = 0; i < n; i++) {
        mx += x[i];
        my += y[i];
    }
    mx /= n;
    my /= n;
    double sxy = 0, sxx = 0, syy = 0;
    for (int i = 0; i < n; i++) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    if (!(sxx > 0) || !(syy > 0)) return 0.0;
    double r = sxy / sqrt(sxx * syy);
    return r > 1 ? 1 : r < -1 ? -1 : r;
}

void sw__line_fit(const double *x, const double *y, int n, double *out_a, double *out_b) {
    double mx = 0, my = 0;
    for (int i = 0; i < n; i++) {
        mx += x[i];
        my += y[i];
    }
    mx /= n;
    my /= n;
    double sxy = 0, sxx = 0;
    for (int i = 0; i < n; i++) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
    }
    double b = sxx > 0 ? sxy / sxx : 0.0;
    *out_a = my - b * mx;
    *out_b = b;
}

static int cmp_double(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The side's distinct parameter values (samples with value * sign >= 0), ascending. */
static sw_result side_values(const sw_fit *fit, sw_fit_side *side, int sign, sw_error *err) {
    side->value_count = 0;
    for (int i = 0; i < fit->sample_count; i++) {
        double v = fit->samples[i].value;
        if (v * sign < 0) continue;
        int seen = 0;
        for (int q = 0; q < side->value_count; q++) seen |= side->values[q] == v;
        if (seen) continue;
        if (side->value_count == SW_FIT_MAX_SIDE_VALUES) {
            sw__error_set(err, SW_ERROR_LIMIT_EXCEEDED, "", 0, 0, "more than %d parameter values on one side",
                          SW_FIT_MAX_SIDE_VALUES);
            return SW_ERROR_LIMIT_EXCEEDED;
        }
        side->values[side->value_count++] = v;
    }
    qsort(side->values, (size_t)side->value_count, sizeof side->values[0], cmp_double);
    return SW_OK;
}

/* Steps 5-6 per component: the people-averaged score per value (the average over people
 * removes the people's own variation, docs/method.md#3-slope-components), Pearson's r and the least-squares line
 * against the values, and the selection |r| >= min_corr. column: value_count doubles of
 * scratch. Returns the component of largest |r| (-1 without components). */
static int correlate_components(const sw_fit *fit, sw_fit_side *side, double *column) {
    const int k_count = fit->pca.component_count, vc = side->value_count;
    for (int q = 0; q < vc; q++) {
        int count = 0;
        for (int i = 0; i < fit->sample_count; i++) {
            if (fit->samples[i].value != side->values[q]) continue;
            for (int k = 0; k < k_count; k++)
                side->average_scores[(size_t)q * (size_t)k_count + (size_t)k] += fit->pca.scores[(size_t)i * (size_t)k_count + (size_t)k];
            count++;
        }
        for (int k = 0; k < k_count; k++) side->average_scores[(size_t)q * (size_t)k_count + (size_t)k] /= count;
    }
    int best = -1;
    for (int k = 0; k < k_count; k++) {
        for (int q = 0; q < vc; q++) column[q] = side->average_scores[(size_t)q * (size_t)k_count + (size_t)k];
        side->r[k] = sw__pearson(side->values, column, vc);
        sw__line_fit(side->values, column, vc, &side->intercept[k], &side->slope[k]);
        if (fabs(side->r[k]) >= fit->min_corr) side->selected[side->selected_count++] = k;
        if (best < 0 || fabs(side->r[k]) > fabs(side->r[best])) best = k;
    }
    return best;
}

/* Step 7: cycle duration against the parameter, over every sample of the side. x, y:
 * sample_count doubles of scratch. */
static void cycle_line(const sw_fit *fit, sw_fit_side *side, int sign, double *x, double *y) {
    int m = 0;
    for (int i = 0; i < fit->sample_count; i++) {
        if (fit->samples[i].value * sign < 0) continue;
        x[m] = fit->samples[i].value;
        y[m] = fit->samples[i].duration;
        m++;
    }
    sw__line_fit(x, y, m, &side->cycle_intercept, &side->cycle_slope);
    side->cycle_r = sw__pearson(x, y, m);
}

/* Step 7 too: stride length along the ground (the ground speed preparation measured, times the
 * cycle's duration, on the common character) against the parameter, over every sample of the
 * side. Preparation measures the speed in the horizontal plane; along a slope (a parameter
 * named slope_deg) the ground is longer by 1 / cos(slope). A sample without a ground speed (a
 * walk that neither travels nor stands on a moving belt) leaves the side without a line
 * (intercept 0), so the runtime keeps each character's own stride at every slope. x, y:
 * sample_count doubles of scratch. */
static void stride_line(const sw_fit *fit, sw_fit_side *side, int sign, double *x, double *y) {
    int m = 0;
    const int on_slope = strcmp(fit->parameter, "slope_deg") == 0;
    side->stride_intercept = side->stride_slope = side->stride_r = 0.0;
    for (int i = 0; i < fit->sample_count; i++) {
        if (fit->samples[i].value * sign < 0) continue;
        if (!(fit->samples[i].travel.ground_speed > 0.0)) return;
        x[m] = fit->samples[i].value;
        double along = on_slope ? 1.0 / cos(fit->samples[i].value * 3.14159265358979323846 / 180.0) : 1.0;
        y[m] = fit->samples[i].travel.ground_speed * along * fit->samples[i].duration;
        m++;
    }
    double intercept, slope;
    sw__line_fit(x, y, m, &intercept, &slope);
    if (!(intercept > 0.0) || !isfinite(intercept) || !isfinite(slope)) return;
    side->stride_intercept = intercept;
    side->stride_slope = slope;
    side->stride_r = sw__pearson(x, y, m);
}

/* The selected components, their r, intercepts and slopes, packed for the model. */
static sw_result pack_selected(const sw_fit *fit, sw_fit_side *side, sw_error *err) {
    const size_t mc = (size_t)fit->frames * (size_t)fit->channels;
    const int ks = side->selected_count;
    side->selected_components = malloc((size_t)ks * mc * sizeof *side->selected_components);
    side->selected_r = malloc((size_t)ks * sizeof *side->selected_r);
    side->selected_intercept = malloc((size_t)ks * sizeof *side->selected_intercept);
    side->selected_slope = malloc((size_t)ks * sizeof *side->selected_slope);
    if (!side->selected_components || !side->selected_r || !side->selected_intercept || !side->selected_slope) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, "", 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    for (int q = 0; q < ks; q++) {
        int k = side->selected[q];
        memcpy(side->selected_components + (size_t)q * mc, fit->pca.components + (size_t)k * mc, mc * sizeof(double));
        side->selected_r[q] = side->r[k];
        side->selected_intercept[q] = side->intercept[k];
        side->selected_slope[q] = side->slope[k];
    }
    return SW_OK;
}

/* Step 7 too: the ground's height under the prepared frame's origin (see sw_fit_side) against
 * the parameter, least squares through 0 with a linear and a square term: each sample's floor
 * less its person's level floor. A side with one value (no square term to tell apart) gets a
 * line through 0. */
static void ground_curve(const sw_fit *fit, sw_fit_side *side, int sign) {
    double s2 = 0, s3 = 0, s4 = 0, sy = 0, s2y = 0;
    side->ground_linear = side->ground_square = 0.0;
    for (int i = 0; i < fit->sample_count; i++) {
        const sw_fit_sample *a = &fit->samples[i];
        if (a->value * sign <= 0 || !isfinite(a->floor)) continue;
        double level = NAN;
        for (int k = 0; k < fit->sample_count; k++)
            if (fit->samples[k].person == a->person && fit->samples[k].value == 0.0) level = fit->samples[k].floor;
        if (!isfinite(level)) continue;
        double v = a->value, y = a->floor - level;
        s2 += v * v;
        s3 += v * v * v;
        s4 += v * v * v * v;
        sy += v * y;
        s2y += v * v * y;
    }
    double det = s2 * s4 - s3 * s3;
    if (det > 1e-9 * s2 * s4) {
        side->ground_linear = (sy * s4 - s2y * s3) / det;
        side->ground_square = (s2 * s2y - s3 * sy) / det;
    } else if (s2 > 0.0) {
        side->ground_linear = sy / s2;
    }
}

sw_result sw__fit_side(const sw_fit *fit, sw_fit_side *side, int sign, sw_error *err) {
    const int k_count = fit->pca.component_count, n = fit->sample_count;
    sw_result r = side_values(fit, side, sign, err);
    if (r != SW_OK) return r;
    const size_t vc = (size_t)side->value_count, kc = (size_t)(k_count ? k_count : 1);
    side->average_scores = calloc(vc * kc, sizeof *side->average_scores);
    side->r = calloc(kc, sizeof *side->r);
    side->intercept = calloc(kc, sizeof *side->intercept);
    side->slope = calloc(kc, sizeof *side->slope);
    side->selected = calloc(kc, sizeof *side->selected);
    double *column = calloc(vc, sizeof *column), *x = calloc((size_t)n, sizeof *x), *y = calloc((size_t)n, sizeof *y);
    if (!side->average_scores || !side->r || !side->intercept || !side->slope || !side->selected || !column || !x || !y) {
        free(column);
        free(x);
        free(y);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, "", 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    int best = correlate_components(fit, side, column);
    cycle_line(fit, side, sign, x, y);
    stride_line(fit, side, sign, x, y);
    ground_curve(fit, side, sign);
    free(column);
    free(x);
    free(y);
    if (side->selected_count == 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0,
                      "no component has |r| >= %.2f against %s on the %s side; the best is component %d with r = %.3f "
                      "(lower --min-corr, or add people or values)",
                      fit->min_corr, fit->parameter, side->side ? "downhill" : "uphill", best + 1,
                      best >= 0 ? side->r[best] : 0.0);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    return pack_selected(fit, side, err);
}
