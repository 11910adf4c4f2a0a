/* Fitting the built-in generator's gait model to real ramp walking (gen_calibration.h): the
 * mean curves from pooled data, the between-person spreads and the stride model from people's
 * own curves; and writing the result as C source, so that the generator's numbers can be
 * regenerated from the data and checked against it by a test. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/gen.h"
#include "io/error_internal.h"
#include "gen/curve_walk.h"
#include "gen/gen_calibration.h"

#define PI 3.14159265358979323846

double sw__gen_fourier_at(const double c[SW__GEN_COEFFS], double phase) {
    double v = c[0];
    for (int h = 1; h <= SW__GEN_HARMONICS; h++) {
        double w = 2.0 * PI * h * phase;
        v += c[2 * h - 1] * cos(w) + c[2 * h] * sin(w);
    }
    return v;
}

void sw__gen_fourier_fit(const double *x, int n, double out[SW__GEN_COEFFS]) {
    memset(out, 0, SW__GEN_COEFFS * sizeof *out);
    for (int k = 0; k < n; k++) out[0] += x[k] / n;
    for (int h = 1; h <= SW__GEN_HARMONICS; h++)
        for (int k = 0; k < n; k++) {
            double w = 2.0 * PI * h * k / n;
            out[2 * h - 1] += 2.0 * x[k] * cos(w) / n;
            out[2 * h] += 2.0 * x[k] * sin(w) / n;
        }
}

/* Least squares y ~ b0 * x0 + b1 * x1 over n points. */
static void fit2(const double *y, const double *x0, const double *x1, int n, double *b0, double *b1) {
    double s00 = 0, s01 = 0, s11 = 0, t0 = 0, t1 = 0;
    for (int k = 0; k < n; k++) {
        s00 += x0[k] * x0[k];
        s01 += x0[k] * x1[k];
        s11 += x1[k] * x1[k];
        t0 += x0[k] * y[k];
        t1 += x1[k] * y[k];
    }
    double det = s00 * s11 - s01 * s01;
    *b0 = det != 0.0 ? (t0 * s11 - t1 * s01) / det : 0.0;
    *b1 = det != 0.0 ? (t1 * s00 - t0 * s01) / det : 0.0;
}

/* Sample standard deviation (n - 1). */
static double sample_sd(const double *v, int n) {
    double m = 0, s = 0;
    for (int i = 0; i < n; i++) m += v[i] / n;
    for (int i = 0; i < n; i++) s += (v[i] - m) * (v[i] - m);
    return n > 1 ? sqrt(s / (n - 1)) : 0.0;
}

static double sample_mean(const double *v, int n) {
    double m = 0;
    for (int i = 0; i < n; i++) m += v[i] / n;
    return m;
}

/* The person's change per degree on one side minus the mean change (both periodic, m points)
 * into diff; the mean change's swing about its own mean (the gain's regressor, orthogonal to
 * the offset's) into shape. */
static void change_residual(const double *slope, const double *level, double degrees, const double coef[SW__GEN_COEFFS],
                            int m, double *diff, double *shape) {
    for (int k = 0; k < m; k++) {
        double mean_change = sw__gen_fourier_at(coef, (double)k / m);
        shape[k] = mean_change - coef[0];
        diff[k] = (slope[k] - level[k]) / degrees - mean_change;
    }
}

sw_result sw__gen_calibrate(const sw_reference_curves *ref, const sw_gait_curves *pc, double incline_deg,
                            double decline_deg, sw__gen_calibration *out) {
    memset(out, 0, sizeof *out);
    if (!ref || !pc || pc->person_count < 2 || !(incline_deg > 0.0) || !(decline_deg < 0.0) ||
        ref->sample_count < SW_CURVES_MIN_SAMPLES || pc->sample_count < SW_CURVES_MIN_SAMPLES)
        return SW_ERROR_INVALID_ARGUMENT;
    for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++)
        if (!ref->present[c]) return SW_ERROR_INVALID_ARGUMENT;
    out->incline_deg = incline_deg;
    out->decline_deg = decline_deg;
    out->people = pc->person_count;
    /* periodic samples: n of the reference, m of the people */
    const int n = ref->sample_count - 1, m = pc->sample_count - 1, P = pc->person_count;
    const int big = n > m ? n : m;
    double *work = malloc((size_t)(3 * big + 6 * m) * sizeof *work), *per = malloc((size_t)P * 6 * sizeof *per);
    if (!work || !per) {
        free(work);
        free(per);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    double *a = work, *b = work + big, *diff = work + 2 * big;
    double *lv = work + 3 * big, *lc = lv + m, *ones = lc + m, *ch = ones + m, *pl = ch + m, *ps = pl + m;
    for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
        sw__periodic_from_closed(ref->mean[SW_RAMP_LEVEL][j], n + 1, a);
        sw__gen_fourier_fit(a, n, out->level[j]);
        sw__periodic_from_closed(ref->mean[SW_RAMP_INCLINE][j], n + 1, b);
        for (int k = 0; k < n; k++) diff[k] = (b[k] - a[k]) / incline_deg;
        sw__gen_fourier_fit(diff, n, out->up[j]);
        sw__periodic_from_closed(ref->mean[SW_RAMP_DECLINE][j], n + 1, b);
        for (int k = 0; k < n; k++) diff[k] = (b[k] - a[k]) / -decline_deg;
        sw__gen_fourier_fit(diff, n, out->down[j]);

        /* each person: level - L on [1, L - mean L]; change per degree - U on [U - mean U, 1] */
        for (int k = 0; k < m; k++) {
            lv[k] = sw__gen_fourier_at(out->level[j], (double)k / m);
            lc[k] = lv[k] - out->level[j][0];
            ones[k] = 1.0;
        }
        for (int q = 0; q < P; q++) {
            const sw_person_curves *pp = &pc->people[q];
            sw__periodic_from_closed(pp->deg[SW_RAMP_LEVEL][j], m + 1, pl);
            for (int k = 0; k < m; k++) diff[k] = pl[k] - lv[k];
            fit2(diff, ones, lc, m, &per[q], &per[P + q]);
            sw__periodic_from_closed(pp->deg[SW_RAMP_INCLINE][j], m + 1, ps);
            change_residual(ps, pl, incline_deg, out->up[j], m, diff, ch);
            fit2(diff, ch, ones, m, &per[2 * P + q], &per[3 * P + q]);
            sw__periodic_from_closed(pp->deg[SW_RAMP_DECLINE][j], m + 1, ps);
            change_residual(ps, pl, -decline_deg, out->down[j], m, diff, ch);
            fit2(diff, ch, ones, m, &per[4 * P + q], &per[5 * P + q]);
        }
        out->level_offset_sd[j] = sample_sd(per, P);
        out->level_scale_sd[j] = sample_sd(per + P, P);
        out->up_gain_sd[j] = sample_sd(per + 2 * P, P);
        out->up_offset_sd[j] = sample_sd(per + 3 * P, P);
        out->down_gain_sd[j] = sample_sd(per + 4 * P, P);
        out->down_offset_sd[j] = sample_sd(per + 5 * P, P);
    }
    for (int q = 0; q < P; q++) {
        const double *t = pc->people[q].stride_s;
        per[q] = t[SW_RAMP_LEVEL];
        per[P + q] = (t[SW_RAMP_INCLINE] / t[SW_RAMP_LEVEL] - 1.0) / incline_deg;
        per[2 * P + q] = (t[SW_RAMP_DECLINE] / t[SW_RAMP_LEVEL] - 1.0) / -decline_deg;
    }
    out->stride_s = sample_mean(per, P);
    out->stride_sd_s = sample_sd(per, P);
    out->stride_up_per_deg = sample_mean(per + P, P);
    out->stride_up_sd = sample_sd(per + P, P);
    out->stride_down_per_deg = sample_mean(per + 2 * P, P);
    out->stride_down_sd = sample_sd(per + 2 * P, P);
    free(work);
    free(per);
    return SW_OK;
}

static void print_vector(FILE *f, const char *name, const double *v, int n) {
    fprintf(f, "    .%s = {", name);
    for (int i = 0; i < n; i++) fprintf(f, "%s%.17g", i ? ", " : "", v[i]);
    fprintf(f, "},\n");
}

static void print_curves(FILE *f, const char *name, const double (*c)[SW__GEN_COEFFS]) {
    fprintf(f, "    .%s =\n        {\n", name);
    for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
        fprintf(f, "            {");
        for (int i = 0; i < SW__GEN_COEFFS; i++) fprintf(f, "%s%.17g", i ? ", " : "", c[j][i]);
        fprintf(f, "}, /* %s */\n", sw_sagittal_joint_name((sw_sagittal_joint)j));
    }
    fprintf(f, "        },\n");
}

int sw__gen_calibration_print(const sw__gen_calibration *c, const char *source, FILE *f) {
    fprintf(f, "/* The built-in generator's gait model (gen_calibration.h), fitted by sw__gen_calibrate to\n"
               " * %s.\n"
               " * Written by scripts/calibrate-generator.sh (slopewalk gen --calibrate); do not edit by hand:\n"
               " * tests/check_realdata.c checks these numbers against the data. Real data: Camargo J, Ramanathan A,\n"
               " * Flanagan W, Young A (2021), J Biomech 119:110320, CC-BY 4.0. */\n"
               "#include \"gen/gen_calibration.h\"\n\n"
               "const sw__gen_calibration sw__gen_calibration_default = {\n",
            source ? source : "real ramp-walking curves");
    fprintf(f, "    .incline_deg = %.17g,\n    .decline_deg = %.17g,\n    .people = %d,\n", c->incline_deg, c->decline_deg,
            c->people);
    print_curves(f, "level", (const double(*)[SW__GEN_COEFFS])c->level);
    print_curves(f, "up", (const double(*)[SW__GEN_COEFFS])c->up);
    print_curves(f, "down", (const double(*)[SW__GEN_COEFFS])c->down);
    print_vector(f, "level_offset_sd", c->level_offset_sd, SW_SAGITTAL_COUNT);
    print_vector(f, "level_scale_sd", c->level_scale_sd, SW_SAGITTAL_COUNT);
    print_vector(f, "up_gain_sd", c->up_gain_sd, SW_SAGITTAL_COUNT);
    print_vector(f, "up_offset_sd", c->up_offset_sd, SW_SAGITTAL_COUNT);
    print_vector(f, "down_gain_sd", c->down_gain_sd, SW_SAGITTAL_COUNT);
    print_vector(f, "down_offset_sd", c->down_offset_sd, SW_SAGITTAL_COUNT);
    fprintf(f, "    .stride_s = %.17g,\n    .stride_sd_s = %.17g,\n", c->stride_s, c->stride_sd_s);
    fprintf(f, "    .stride_up_per_deg = %.17g,\n    .stride_up_sd = %.17g,\n", c->stride_up_per_deg, c->stride_up_sd);
    fprintf(f, "    .stride_down_per_deg = %.17g,\n    .stride_down_sd = %.17g,\n", c->stride_down_per_deg,
            c->stride_down_sd);
    fprintf(f, "};\n");
    return !ferror(f);
}

sw_result sw_gen_calibration_write(const sw_reference_curves *reference, const sw_gait_curves *people,
                                   double incline_deg, double decline_deg, const char *source, FILE *out,
                                   sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    sw__gen_calibration c;
    sw_result r = sw__gen_calibrate(reference, people, incline_deg, decline_deg, &c);
    if (r != SW_OK) {
        sw__error_set(err, r, "", 0, 0, "cannot fit the generator: %s",
                      r == SW_ERROR_INVALID_ARGUMENT
                          ? "the reference needs level, incline and decline, the people file two people or more"
                          : sw_result_string(r));
        return r;
    }
    if (!sw__gen_calibration_print(&c, source, out)) {
        sw__error_set(err, SW_ERROR_IO, "", 0, 0, "cannot write the calibration");
        return SW_ERROR_IO;
    }
    return SW_OK;
}
