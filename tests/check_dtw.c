/* DTW: identity, recovery of a known time warp, pinned ends, monotone and invertible time maps,
 * the band and run limits against a stretch that tempts a collapse, zero weights, both merge
 * rules, resampling, and every bad input. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

Suite *sw_dtw_suite(void);

#define TWO_PI 6.283185307179586

/* A smooth closed cycle: channel c at phase u in [0, 1]. Period 1, so the closing frame equals
 * the first (the closing-contact convention), and the phases make every pose distinct. */
static double cycle_value(int c, double u) {
    return sin(TWO_PI * u + 0.7 * c) + 0.5 * sin(2.0 * TWO_PI * u + 1.3 * c);
}

/* frames x channels of the cycle, u = f / (frames - 1). */
static double *make_cycle(int frames, int channels) {
    double *x = malloc((size_t)frames * (size_t)channels * sizeof *x);
    ck_assert_ptr_nonnull(x);
    for (int f = 0; f < frames; f++)
        for (int c = 0; c < channels; c++)
            x[f * channels + c] = cycle_value(c, (double)f / (frames - 1));
    return x;
}

/* The warp of the phase: h(u) = u + a sin(2 pi u) / (2 pi), monotone for |a| < 1, h' in
 * [1 - |a|, 1 + |a|], h(0) = 0, h(1) = 1, |h(u) - u| <= |a| / (2 pi). */
static double warp(double a, double u) { return u + a * sin(TWO_PI * u) / TWO_PI; }

static double warp_inverse(double a, double v) {
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 200; i++) {
        double mid = 0.5 * (lo + hi);
        if (warp(a, mid) < v) lo = mid;
        else hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* Sample n shows the reference at phase h(n / (N-1)): s(n) = r(g(n)), g(n) = (M-1) h(n/(N-1)). */
static double *make_warped(int frames, int channels, double a) {
    double *x = malloc((size_t)frames * (size_t)channels * sizeof *x);
    ck_assert_ptr_nonnull(x);
    for (int f = 0; f < frames; f++)
        for (int c = 0; c < channels; c++)
            x[f * channels + c] = cycle_value(c, warp(a, (double)f / (frames - 1)));
    return x;
}

static double *ones(int n) {
    double *w = malloc((size_t)n * sizeof *w);
    ck_assert_ptr_nonnull(w);
    for (int i = 0; i < n; i++) w[i] = 1.0;
    return w;
}

/* Longest runs along the path: of steps advancing the sample only, the reference only. */
static void path_runs(const sw_dtw_result *r, int *sample_run, int *ref_run) {
    int s = 0, q = 0;
    *sample_run = *ref_run = 0;
    for (int k = 1; k < r->path_length; k++) {
        int dm = r->path[2 * k] - r->path[2 * k - 2], dn = r->path[2 * k + 1] - r->path[2 * k - 1];
        s = (dm == 0 && dn == 1) ? s + 1 : 0;
        q = (dm == 1 && dn == 0) ? q + 1 : 0;
        if (s > *sample_run) *sample_run = s;
        if (q > *ref_run) *ref_run = q;
    }
}

/* Every structural promise of a result: pinned, connected, monotone path; strictly increasing
 * pinned time map that sw_time_map_invert undoes. */
static void check_result_shape(const sw_dtw_result *r, int M, int N) {
    ck_assert_int_eq(r->ref_frames, M);
    ck_assert_int_eq(r->sample_frames, N);
    ck_assert_int_eq(r->path[0], 0);
    ck_assert_int_eq(r->path[1], 0);
    ck_assert_int_eq(r->path[2 * r->path_length - 2], M - 1);
    ck_assert_int_eq(r->path[2 * r->path_length - 1], N - 1);
    ck_assert_int_le(r->path_length, M + N - 1);
    ck_assert_int_ge(r->path_length, M > N ? M : N);
    for (int k = 1; k < r->path_length; k++) {
        int dm = r->path[2 * k] - r->path[2 * k - 2], dn = r->path[2 * k + 1] - r->path[2 * k - 1];
        ck_assert(dm >= 0 && dm <= 1 && dn >= 0 && dn <= 1 && dm + dn >= 1);
    }
    ck_assert(r->time_map[0] == 0.0);
    ck_assert(r->time_map[M - 1] == (double)(N - 1));
    for (int m = 1; m < M; m++) ck_assert_double_gt(r->time_map[m], r->time_map[m - 1]);
    /* Inverse both ways on a fine grid. The values are below 2^8, so rounding is ~1e-14. */
    for (int i = 0; i <= 10 * (M - 1); i++) {
        double m = 0.1 * i;
        double t = sw_time_map_eval(r->time_map, M, m);
        ck_assert_double_eq_tol(sw_time_map_invert(r->time_map, M, t), m, 1e-12);
    }
    for (int i = 0; i <= 10 * (N - 1); i++) {
        double t = 0.1 * i;
        double m = sw_time_map_invert(r->time_map, M, t);
        ck_assert_double_eq_tol(sw_time_map_eval(r->time_map, M, m), t, 1e-12);
    }
    ck_assert(isfinite(r->cost) && r->cost >= 0.0);
}

/* ---------------------------------------------------------------------------------------- */

START_TEST(identity_is_exact) {
    const int M = 64, C = 6;
    double *x = make_cycle(M, C), *w = ones(C);
    sw_dtw_result r;
    sw_error err;
    ck_assert_int_eq(sw_dtw_align(x, M, x, M, C, w, NULL, &r, &err), SW_OK);
    check_result_shape(&r, M, M);
    ck_assert_int_eq(r.path_length, M);
    for (int m = 0; m < M; m++) {
        ck_assert(r.time_map[m] == (double)m);
        ck_assert_int_eq(r.path[2 * m], m);
        ck_assert_int_eq(r.path[2 * m + 1], m);
    }
    ck_assert_int_eq(memcmp(r.aligned, x, (size_t)M * C * sizeof *x), 0);
    ck_assert(r.cost == 0.0);
    sw_dtw_result_free(&r);
    free(x);
    free(w);
}
END_TEST

/* Known warps: reference M frames, sample N frames, warp strength a. Longer and shorter
 * samples (the latter need reference runs), equal lengths, the paper's 39-frame reference. */
static const struct {
    int M, N;
    double a;
} warps[] = {
    {64, 129, 0.5}, {64, 180, -0.4}, {64, 40, 0.5}, {64, 64, 0.3}, {39, 150, 0.45}, {64, 100, 0.0},
};

START_TEST(known_warp_recovered) {
    const int M = warps[_i].M, N = warps[_i].N, C = 4;
    const double a = warps[_i].a;
    double *ref = make_cycle(M, C), *s = make_warped(N, C, a), *w = ones(C);
    sw_dtw_result r;
    ck_assert_int_eq(sw_dtw_align(ref, M, s, N, C, w, NULL, &r, NULL), SW_OK);
    check_result_shape(&r, M, N);
    /* tau must be g^-1 within 1 sample frame: a lattice path only matches whole frames, so a
     * row's centre sits within half a frame of the truth, and where two neighbouring frames
     * cost nearly the same the run boundary may move by one more half frame. */
    double worst_tau = 0.0;
    for (int m = 0; m < M; m++) {
        double truth = (N - 1) * warp_inverse(a, (double)m / (M - 1));
        double e = fabs(r.time_map[m] - truth);
        if (e > worst_tau) worst_tau = e;
    }
    ck_assert_double_le(worst_tau, 1.0);
    /* aligned(m) = s(tau(m)) = r(g(tau(m))), so |aligned - ref| <= |r'| |g'| |tau error| +
     * the linear interpolation error |s''| / 8 of one sample frame. Per unit phase |r'| <=
     * 2 pi + 0.5 * 4 pi = 4 pi, |r''| <= 4 pi^2 + 0.5 * 16 pi^2 = 12 pi^2; per sample frame
     * the phase moves at most (1 + |a|) / (N-1), and h'' <= 2 pi |a| adds |r'| * h'' / (N-1)^2. */
    double du = (1.0 + fabs(a)) / (N - 1);
    double bound = 4.0 * M_PI * du * worst_tau +
                   (12.0 * M_PI * M_PI * du * du + 4.0 * M_PI * TWO_PI * fabs(a) / ((N - 1.0) * (N - 1.0))) / 8.0;
    for (int m = 0; m < M; m++)
        for (int c = 0; c < C; c++)
            ck_assert_double_le(fabs(r.aligned[m * C + c] - ref[m * C + c]), bound + 1e-12);
    sw_dtw_result_free(&r);
    free(ref);
    free(s);
    free(w);
}
END_TEST

START_TEST(ends_are_pinned) {
    /* The sample's contact frames are distinct from everything else, but a neighbouring frame
     * would match the reference's first pose better: the ends must still be kept. */
    const int M = 32, N = 70, C = 2;
    double *ref = make_cycle(M, C), *s = make_warped(N, C, 0.3), *w = ones(C);
    for (int c = 0; c < C; c++) {
        s[c] += 0.3;
        s[(N - 1) * C + c] -= 0.3;
    }
    sw_dtw_result r;
    ck_assert_int_eq(sw_dtw_align(ref, M, s, N, C, w, NULL, &r, NULL), SW_OK);
    check_result_shape(&r, M, N);
    for (int c = 0; c < C; c++) {
        ck_assert(r.aligned[c] == s[c]);
        ck_assert(r.aligned[(M - 1) * C + c] == s[(N - 1) * C + c]);
    }
    sw_dtw_result_free(&r);
    free(ref);
    free(s);
    free(w);
}
END_TEST

/* A sample that holds its first pose for `hold` frames, then plays the reference at 1.5x
 * length: an unconstrained DTW maps the whole hold onto reference frame 0. */
static double *make_held(int M, int N, int C, int hold) {
    double *s = malloc((size_t)N * C * sizeof *s);
    ck_assert_ptr_nonnull(s);
    for (int n = 0; n < N; n++) {
        double u = n < hold ? 0.0 : (double)(n - hold) / (N - 1 - hold);
        for (int c = 0; c < C; c++) s[n * C + c] = cycle_value(c, u);
    }
    (void)M;
    return s;
}

START_TEST(runs_limit_a_collapse) {
    const int M = 64, N = 130, C = 3, hold = 30;
    double *ref = make_cycle(M, C), *s = make_held(M, N, C, hold), *w = ones(C);
    sw_dtw_result r;
    int srun, qrun;
    /* The temptation is real: without band and with unlimited runs the hold collapses. */
    sw_dtw_options loose = {.band = 1.0, .max_run = N};
    ck_assert_int_eq(sw_dtw_align(ref, M, s, N, C, w, &loose, &r, NULL), SW_OK);
    path_runs(&r, &srun, &qrun);
    ck_assert_int_ge(srun, hold - 2);
    sw_dtw_result_free(&r);
    /* Defaults: sample runs <= ceil(2 rho) - 1 with rho = 129/63, reference runs 0. */
    ck_assert_int_eq(sw_dtw_align(ref, M, s, N, C, w, NULL, &r, NULL), SW_OK);
    check_result_shape(&r, M, N);
    path_runs(&r, &srun, &qrun);
    ck_assert_int_le(srun, (int)ceil(2.0 * 129.0 / 63.0) - 1);
    ck_assert_int_eq(qrun, 0);
    sw_dtw_result_free(&r);
    /* An explicit max_run holds for both directions. */
    for (int max_run = 2; max_run <= 6; max_run++) {
        sw_dtw_options o = {.band = 1.0, .max_run = max_run};
        ck_assert_int_eq(sw_dtw_align(ref, M, s, N, C, w, &o, &r, NULL), SW_OK);
        check_result_shape(&r, M, N);
        path_runs(&r, &srun, &qrun);
        ck_assert_int_le(srun, max_run);
        ck_assert_int_le(qrun, max_run);
        sw_dtw_result_free(&r);
    }
    free(ref);
    free(s);
    free(w);
}
END_TEST

START_TEST(band_limits_the_path) {
    const int M = 64, N = 130, C = 3, hold = 30;
    double *ref = make_cycle(M, C), *s = make_held(M, N, C, hold), *w = ones(C);
    const double bands[] = {0.02, 0.05, 0.1, 0.2};
    double rho = (N - 1.0) / (M - 1.0);
    for (size_t b = 0; b < sizeof bands / sizeof bands[0]; b++) {
        sw_dtw_options o = {.band = bands[b], .max_run = N};
        sw_dtw_result r;
        ck_assert_int_eq(sw_dtw_align(ref, M, s, N, C, w, &o, &r, NULL), SW_OK);
        check_result_shape(&r, M, N);
        /* the documented band: |n/(N-1) - m/(M-1)| <= band, widened by max(1, rho) frames */
        double limit = bands[b] + (rho > 1.0 ? rho : 1.0) / (N - 1) + 1e-9;
        double worst = 0.0;
        for (int k = 0; k < r.path_length; k++) {
            double e = fabs((double)r.path[2 * k + 1] / (N - 1) - (double)r.path[2 * k] / (M - 1));
            if (e > worst) worst = e;
        }
        ck_assert_double_le(worst, limit);
        sw_dtw_result_free(&r);
    }
    free(ref);
    free(s);
    free(w);
}
END_TEST

START_TEST(zero_weight_channel_is_ignored) {
    const int M = 48, N = 90, C = 3;
    double *ref = make_cycle(M, C), *s = make_warped(N, C, 0.4);
    double w[3] = {1.0, 2.0, 0.0};
    /* channel 2: large noise, different in ref and sample, redrawn between runs */
    unsigned state = 12345u;
    for (int f = 0; f < M; f++) ref[f * C + 2] = ((state = state * 1103515245u + 12345u) >> 16) % 1000 * 0.01;
    for (int f = 0; f < N; f++) s[f * C + 2] = ((state = state * 1103515245u + 12345u) >> 16) % 1000 * 0.01;
    sw_dtw_result a, b, c;
    ck_assert_int_eq(sw_dtw_align(ref, M, s, N, C, w, NULL, &a, NULL), SW_OK);
    for (int f = 0; f < N; f++) s[f * C + 2] = -s[f * C + 2] * 3.0 + 1.0;
    ck_assert_int_eq(sw_dtw_align(ref, M, s, N, C, w, NULL, &b, NULL), SW_OK);
    ck_assert_int_eq(a.path_length, b.path_length);
    ck_assert_int_eq(memcmp(a.path, b.path, 2 * (size_t)a.path_length * sizeof *a.path), 0);
    ck_assert_int_eq(memcmp(a.time_map, b.time_map, (size_t)M * sizeof *a.time_map), 0);
    ck_assert(a.cost == b.cost);
    /* the weighted channel is still carried into aligned, on the same timing */
    ck_assert(b.aligned[2] == s[2]);
    /* and the test can see a difference: weighting the noise changes the path */
    w[2] = 1.0;
    ck_assert_int_eq(sw_dtw_align(ref, M, s, N, C, w, NULL, &c, NULL), SW_OK);
    int same = c.path_length == b.path_length &&
               memcmp(c.path, b.path, 2 * (size_t)b.path_length * sizeof *b.path) == 0;
    ck_assert_int_eq(same, 0);
    sw_dtw_result_free(&a);
    sw_dtw_result_free(&b);
    sw_dtw_result_free(&c);
    free(ref);
    free(s);
}
END_TEST

START_TEST(average_merge_follows_the_path) {
    const int M = 40, N = 110, C = 3;
    double *ref = make_cycle(M, C), *s = make_warped(N, C, 0.4), *w = ones(C);
    sw_dtw_options o = {.merge = SW_DTW_MERGE_AVERAGE};
    sw_dtw_result r, q;
    ck_assert_int_eq(sw_dtw_align(ref, M, s, N, C, w, &o, &r, NULL), SW_OK);
    ck_assert_int_eq(sw_dtw_align(ref, M, s, N, C, w, NULL, &q, NULL), SW_OK);
    check_result_shape(&r, M, N);
    /* the merge rule changes the data only, never the path or the time map */
    ck_assert_int_eq(memcmp(r.time_map, q.time_map, (size_t)M * sizeof *r.time_map), 0);
    int averaged = 0;
    for (int m = 0; m < M; m++) {
        int lo = N, hi = -1;
        for (int k = 0; k < r.path_length; k++) {
            if (r.path[2 * k] != m) continue;
            if (r.path[2 * k + 1] < lo) lo = r.path[2 * k + 1];
            if (r.path[2 * k + 1] > hi) hi = r.path[2 * k + 1];
        }
        for (int c = 0; c < C; c++) {
            double want = 0.0;
            if (hi > lo) {
                for (int n = lo; n <= hi; n++) want += s[n * C + c];
                want /= hi - lo + 1;
            } else {
                want = q.aligned[m * C + c]; /* one frame: interpolated at tau(m) */
            }
            /* the same sum in the same order: the same double up to summation order */
            ck_assert_double_eq_tol(r.aligned[m * C + c], want, 1e-14);
        }
        averaged += hi > lo;
    }
    ck_assert_int_gt(averaged, M / 2); /* N ~ 2.8 M: most rows take several frames */
    sw_dtw_result_free(&r);
    sw_dtw_result_free(&q);
    free(ref);
    free(s);
    free(w);
}
END_TEST

START_TEST(time_map_helpers) {
    const double tau[4] = {0.0, 1.5, 2.0, 6.0};
    ck_assert(sw_time_map_eval(tau, 4, 0.0) == 0.0);
    ck_assert(sw_time_map_eval(tau, 4, 3.0) == 6.0);
    ck_assert_double_eq_tol(sw_time_map_eval(tau, 4, 0.5), 0.75, 1e-15);
    ck_assert_double_eq_tol(sw_time_map_eval(tau, 4, 2.25), 3.0, 1e-15);
    ck_assert(sw_time_map_eval(tau, 4, -3.0) == 0.0); /* clamped */
    ck_assert(sw_time_map_eval(tau, 4, 9.0) == 6.0);
    ck_assert_double_eq_tol(sw_time_map_invert(tau, 4, 1.75), 1.5, 1e-15);
    ck_assert_double_eq_tol(sw_time_map_invert(tau, 4, 5.0), 2.75, 1e-15);
    ck_assert(sw_time_map_invert(tau, 4, 1.5) == 1.0);
    ck_assert(sw_time_map_invert(tau, 4, -1.0) == 0.0);
    ck_assert(sw_time_map_invert(tau, 4, 7.0) == 3.0);
    ck_assert(sw_time_map_eval(tau, 1, 5.0) == 0.0);
    ck_assert(isnan(sw_time_map_eval(NULL, 4, 1.0)));
    ck_assert(isnan(sw_time_map_eval(tau, 0, 1.0)));
    ck_assert(isnan(sw_time_map_eval(tau, 4, NAN)));
    ck_assert(isnan(sw_time_map_invert(NULL, 4, 1.0)));
    ck_assert(isnan(sw_time_map_invert(tau, 0, 1.0)));
    ck_assert(isnan(sw_time_map_invert(tau, 4, NAN)));
}
END_TEST

START_TEST(resample_ramp_exact) {
    const int C = 3;
    const int sizes[][2] = {{100, 64}, {64, 100}, {130, 39}, {2, 5}, {17, 17}};
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        int F = sizes[k][0], O = sizes[k][1];
        double *x = malloc((size_t)F * C * sizeof *x), *y = malloc((size_t)O * C * sizeof *y);
        ck_assert(x && y);
        for (int f = 0; f < F; f++)
            for (int c = 0; c < C; c++) x[f * C + c] = 3.0 * c - 1.0 + (0.25 + c) * f;
        ck_assert_int_eq(sw_resample_cycle(x, F, C, O, y), SW_OK);
        for (int j = 0; j < O; j++) {
            double t = (double)j * (F - 1) / (O - 1);
            /* linear interpolation of a line is the line; rounding of values below 600 */
            for (int c = 0; c < C; c++)
                ck_assert_double_eq_tol(y[j * C + c], 3.0 * c - 1.0 + (0.25 + c) * t, 1e-12);
        }
        for (int c = 0; c < C; c++) {
            ck_assert(y[c] == x[c]);
            ck_assert(y[(O - 1) * C + c] == x[(F - 1) * C + c]);
        }
        if (F == O) ck_assert_int_eq(memcmp(x, y, (size_t)F * C * sizeof *x), 0);
        free(x);
        free(y);
    }
    double x[4] = {0, 1, 2, 3}, y[4];
    ck_assert_int_eq(sw_resample_cycle(NULL, 2, 2, 2, y), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_resample_cycle(x, 2, 2, 2, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_resample_cycle(x, 1, 2, 2, y), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_resample_cycle(x, 2, 0, 2, y), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_resample_cycle(x, 2, 2, 1, y), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_resample_cycle(x, SW_DTW_MAX_FRAMES + 1, 1, 2, y), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_resample_cycle(x, 2, SW_DTW_MAX_CHANNELS + 1, 2, y), SW_ERROR_INVALID_ARGUMENT);
}
END_TEST

/* Bad inputs: each row changes one thing of a valid call. */
enum { BAD_REF_NULL, BAD_SAMPLE_NULL, BAD_WEIGHTS_NULL, BAD_OUT_NULL, BAD_REF_FRAMES, BAD_SAMPLE_FRAMES,
       BAD_CHANNELS, BAD_CHANNELS_CAP, BAD_FRAMES_CAP, BAD_CELLS_CAP, BAD_WEIGHTS_ZERO,
       BAD_WEIGHT_NEGATIVE, BAD_WEIGHT_NAN, BAD_WEIGHT_INF, BAD_REF_NAN, BAD_SAMPLE_INF,
       BAD_UNWEIGHTED_NAN, BAD_BAND_NEGATIVE, BAD_BAND_NAN, BAD_SLOPE_FACTOR, BAD_MAX_RUN,
       BAD_MERGE, BAD_RUN_TOO_SHORT, BAD_HUGE_VALUES, BAD_COUNT };

START_TEST(bad_inputs) {
    const int C = 2;
    int M = 8, N = 12;
    double ref[8 * 2], s[12 * 2], w[2] = {1.0, 0.0};
    for (int f = 0; f < 8; f++)
        for (int c = 0; c < C; c++) ref[f * C + c] = cycle_value(c, f / 7.0);
    for (int f = 0; f < 12; f++)
        for (int c = 0; c < C; c++) s[f * C + c] = cycle_value(c, f / 11.0);
    const double *pr = ref, *ps = s, *pw = w;
    int channels = C;
    sw_dtw_options o = {0};
    sw_dtw_result r, *pout = &r;
    memset(&r, 0x5a, sizeof r); /* must come back zeroed */
    switch (_i) {
    case BAD_REF_NULL: pr = NULL; break;
    case BAD_SAMPLE_NULL: ps = NULL; break;
    case BAD_WEIGHTS_NULL: pw = NULL; break;
    case BAD_OUT_NULL: pout = NULL; break;
    case BAD_REF_FRAMES: M = 1; break;
    case BAD_SAMPLE_FRAMES: N = 0; break;
    case BAD_CHANNELS: channels = 0; break;
    case BAD_CHANNELS_CAP: channels = SW_DTW_MAX_CHANNELS + 1; break;
    case BAD_FRAMES_CAP: N = SW_DTW_MAX_FRAMES + 1; break;
    case BAD_CELLS_CAP: M = 10000; N = 10000; break; /* caught before any data is read */
    case BAD_WEIGHTS_ZERO: w[0] = 0.0; break;
    case BAD_WEIGHT_NEGATIVE: w[1] = -1.0; break;
    case BAD_WEIGHT_NAN: w[0] = NAN; break;
    case BAD_WEIGHT_INF: w[1] = INFINITY; break;
    case BAD_REF_NAN: ref[5 * C] = NAN; break;
    case BAD_SAMPLE_INF: s[3 * C] = -INFINITY; break;
    case BAD_UNWEIGHTED_NAN: s[4 * C + 1] = NAN; break;
    case BAD_BAND_NEGATIVE: o.band = -0.1; break;
    case BAD_BAND_NAN: o.band = NAN; break;
    case BAD_SLOPE_FACTOR: o.slope_factor = 0.5; break;
    case BAD_MAX_RUN: o.max_run = -1; break;
    case BAD_MERGE: o.merge = (sw_dtw_merge)7; break;
    case BAD_RUN_TOO_SHORT: N = 12; M = 3; o.max_run = 1; break; /* 11 frames over 2 steps */
    case BAD_HUGE_VALUES: s[2 * C] = 1e200; break; /* finite, but its square is not */
    default: break;
    }
    sw_error err;
    ck_assert_int_eq(sw_dtw_align(pr, M, ps, N, channels, pw, &o, pout, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(err.result, SW_ERROR_INVALID_ARGUMENT);
    ck_assert(strlen(err.message) > 10);
    ck_assert(strncmp(err.message, "sw_dtw_align: ", 14) == 0);
    if (pout) {
        ck_assert_ptr_null(r.aligned);
        ck_assert_ptr_null(r.time_map);
        ck_assert_ptr_null(r.path);
        ck_assert_int_eq(r.path_length, 0);
        sw_dtw_result_free(&r);
    }
    /* err is optional */
    ck_assert_int_eq(sw_dtw_align(pr, M, ps, N, channels, pw, &o, pout, NULL), SW_ERROR_INVALID_ARGUMENT);
}
END_TEST

START_TEST(free_twice_is_harmless) {
    const int M = 10, N = 20, C = 1;
    double *x = make_cycle(M, C), *s = make_warped(N, C, 0.2), w = 1.0;
    sw_dtw_result r;
    ck_assert_int_eq(sw_dtw_align(x, M, s, N, C, &w, NULL, &r, NULL), SW_OK);
    sw_dtw_result_free(&r);
    sw_dtw_result_free(&r);
    sw_dtw_result_free(NULL);
    sw_dtw_result zero = {0};
    sw_dtw_result_free(&zero);
    free(x);
    free(s);
}
END_TEST

Suite *sw_dtw_suite(void) {
    Suite *s = suite_create("dtw");
    TCase *t = tcase_create("align");
    tcase_add_test(t, identity_is_exact);
    tcase_add_loop_test(t, known_warp_recovered, 0, (int)(sizeof warps / sizeof warps[0]));
    tcase_add_test(t, ends_are_pinned);
    tcase_add_test(t, runs_limit_a_collapse);
    tcase_add_test(t, band_limits_the_path);
    tcase_add_test(t, zero_weight_channel_is_ignored);
    tcase_add_test(t, average_merge_follows_the_path);
    suite_add_tcase(s, t);
    t = tcase_create("helpers");
    tcase_add_test(t, time_map_helpers);
    tcase_add_test(t, resample_ramp_exact);
    suite_add_tcase(s, t);
    t = tcase_create("errors");
    tcase_add_loop_test(t, bad_inputs, 0, BAD_COUNT);
    tcase_add_test(t, free_twice_is_harmless);
    suite_add_tcase(s, t);
    return s;
}
