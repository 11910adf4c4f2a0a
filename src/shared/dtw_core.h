/* Private: the DTW core (src/dtw_core.c), shared by the runtime and the offline library. */
#ifndef SW_DTW_CORE_H
#define SW_DTW_CORE_H

#include <stddef.h>

#define SW__DTW_DEFAULT_BAND 0.2
#define SW__DTW_DEFAULT_SLOPE_FACTOR 2.0

enum { SW__DTW_OK = 0, SW__DTW_NO_PATH, SW__DTW_OVERFLOW };

/* The resolved limits of one alignment. */
typedef struct sw__dtw_limits {
    double band;    /* Sakoe-Chiba band, fraction of the cycle (>= 1: none) */
    int run_sample; /* longest run of steps advancing the sample only */
    int run_ref;    /* longest run of steps advancing the reference only */
    /* NULL: the band lies around the diagonal; else M sample frames (0..N-1, non-decreasing)
     * it lies around instead, e.g. a landmark registration's time map */
    const double *center;
} sw__dtw_limits;

/* Resolves the options (0 = default) for an M x N alignment. Returns 0 when the run limits
 * cannot span the two cycles at all, 1 otherwise. */
int sw__dtw_limits_resolve(int M, int N, double band, double slope_factor, int max_run, sw__dtw_limits *out);

/* Bytes of work block sw__dtw_core needs for M x N cells and W weighted channels. */
size_t sw__dtw_work_size(int M, int N, int W, const sw__dtw_limits *limits);

/* Aligns sample (N x C) onto ref (M x C) on the validated inputs (finite data, weights >= 0
 * not all 0, 2 <= M, N, caps checked by the caller). work: sw__dtw_work_size bytes, aligned
 * for double. Outputs: path (2 (M + N - 1) ints), its length, tau (M), lo_n and hi_n (M each:
 * the first and last sample frame matched to each reference frame) and the path's total cost.
 * Returns SW__DTW_OK, SW__DTW_NO_PATH or SW__DTW_OVERFLOW. Allocates nothing. */
int sw__dtw_core(const double *ref, int M, const double *sample, int N, int C, const double *weights,
                 const sw__dtw_limits *limits, void *work, int *path, int *out_path_length, double *tau,
                 int *lo_n, int *hi_n, double *out_total);

#endif
