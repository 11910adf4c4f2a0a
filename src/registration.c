/* The time map of one level cycle onto the reference by the model's alignment method
 * (docs/alignment.md). One function for the runtime's binding and the offline fit. */
#include <math.h>
#include <stdint.h>

#include "registration.h"

/* The DTW limits of a problem: the model's options, or the narrow band of events + DTW. */
static int limits_of(const sw__registration *reg, int N, sw__dtw_limits *out) {
    double band = reg->method == SW__ALIGN_EVENTS_DTW ? reg->events_band : reg->band;
    return sw__dtw_limits_resolve(reg->M, N, band, reg->slope_factor, reg->max_run, out);
}

static size_t align8(size_t n) { return (n + 7u) & ~(size_t)7u; }

size_t sw__registration_work_size(const sw__registration *reg, int N, int W) {
    const int M = reg->M;
    size_t own = align8(2 * (size_t)M * sizeof(double)) + align8(2 * ((size_t)M + (size_t)N) * sizeof(int)) +
                 align8(2 * (size_t)M * sizeof(int));
    if (reg->method == SW__ALIGN_EVENTS || reg->method == SW__ALIGN_LINEAR) return own;
    sw__dtw_limits limits;
    if (!limits_of(reg, N, &limits)) return 0;
    return own + align8(sw__dtw_work_size(M, N, W, &limits));
}

/* Mean weighted squared pose distance between the reference and the sample at tau. */
static double mean_distance(const sw__registration *reg, const double *sample, int N, const double *tau) {
    const int C = reg->C;
    double total = 0.0;
    for (int m = 0; m < reg->M; m++) {
        int i = (int)floor(tau[m]);
        if (i > N - 2) i = N - 2;
        double f = tau[m] - (double)i;
        const double *a = sample + (size_t)i * (size_t)C, *b = a + C, *r = reg->ref + (size_t)m * (size_t)C;
        for (int c = 0; c < C; c++) {
            if (!(reg->weights[c] > 0.0)) continue;
            double e = r[c] - ((1.0 - f) * a[c] + f * b[c]);
            total += reg->weights[c] * e * e;
        }
    }
    return total / (double)reg->M;
}

int sw__register(const sw__registration *reg, const double *sample, int N, const double *sample_events, void *work,
                 double *tau, double *out_cost) {
    const int M = reg->M;
    unsigned char *p = work;
    double *center = (double *)(void *)p, *scratch = center + M;
    p += align8(2 * (size_t)M * sizeof(double));
    int *path = (int *)(void *)p;
    p += align8(2 * ((size_t)M + (size_t)N) * sizeof(int));
    int *lo_n = (int *)(void *)p, *hi_n = lo_n + M;
    p += align8(2 * (size_t)M * sizeof(int));

    if (reg->method == SW__ALIGN_LINEAR) {
        for (int m = 0; m < M; m++) tau[m] = (double)m * (double)(N - 1) / (double)(M - 1);
        tau[M - 1] = (double)(N - 1);
        *out_cost = mean_distance(reg, sample, N, tau);
        return SW__DTW_OK;
    }
    if (reg->method == SW__ALIGN_EVENTS) {
        sw__event_time_map(reg->ref_events, sample_events, M, N, tau);
        *out_cost = mean_distance(reg, sample, N, tau);
        return SW__DTW_OK;
    }
    sw__dtw_limits limits;
    if (!limits_of(reg, N, &limits)) return SW__DTW_NO_PATH;
    if (reg->method == SW__ALIGN_EVENTS_DTW) {
        sw__event_time_map(reg->ref_events, sample_events, M, N, center);
        limits.center = center;
    }
    int length = 0;
    double total = 0.0;
    int status = sw__dtw_core(reg->ref, M, sample, N, reg->C, reg->weights, &limits, p, path, &length, tau, lo_n,
                              hi_n, &total);
    if (status != SW__DTW_OK) return status;
    if (reg->method == SW__ALIGN_EVENTS_DTW) {
        sw__time_map_smooth(tau, M, reg->smoothing, 1e-6 * (double)(N - 1), scratch);
        *out_cost = mean_distance(reg, sample, N, tau);
    } else {
        *out_cost = total / (double)(M + N - 1);
    }
    return SW__DTW_OK;
}
