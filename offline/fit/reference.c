/* The fit's reference level walk: the medoid among the level walks nearest the mean level
 * walk (fit/reference.h). */
#include "fit/reference.h"

#include <math.h>
#include <stdlib.h>

#include "io/error_internal.h"

/* A level walk's DTW cost to the mean level cycle, and its index. */
typedef struct candidate {
    double cost;
    int index;
} candidate;

static int by_cost_then_index(const void *a, const void *b) {
    const candidate *x = a, *y = b;
    if (x->cost != y->cost) return x->cost < y->cost ? -1 : 1;
    return (x->index > y->index) - (x->index < y->index);
}

static int by_index(const void *a, const void *b) {
    const candidate *x = a, *y = b;
    return (x->index > y->index) - (x->index < y->index);
}

/* The mean of the level cycles, each resampled to their mean length, into a new array; its
 * length in *out_frames. NULL when out of memory. */
static double *mean_level_cycle(double *const *cycles, const int *frames, const unsigned char *level, int count,
                                int levels, int channels, int *out_frames, sw_result *out_result) {
    double length = 0.0;
    for (int i = 0; i < count; i++)
        if (level[i]) length += frames[i];
    int m = (int)lround(length / levels); /* between the shortest and the longest: in range */
    size_t values = (size_t)m * (size_t)channels;
    double *mean = calloc(values, sizeof *mean), *resampled = malloc(values * sizeof *resampled);
    *out_result = mean && resampled ? SW_OK : SW_ERROR_OUT_OF_MEMORY;
    for (int i = 0; i < count && *out_result == SW_OK; i++) {
        if (!level[i]) continue;
        *out_result = sw_resample_cycle(cycles[i], frames[i], channels, m, resampled);
        for (size_t k = 0; k < values; k++) mean[k] += resampled[k] / levels;
    }
    free(resampled);
    if (*out_result != SW_OK) {
        free(mean);
        return NULL;
    }
    *out_frames = m;
    return mean;
}

sw_result sw__fit_choose_reference(double *const *cycles, const int *frames, const unsigned char *level, int count,
                                   int channels, const double *weights, const sw_dtw_options *dopt, int *out_index,
                                   sw_error *err) {
    *out_index = -1;
    int levels = 0;
    for (int i = 0; i < count; i++) levels += level[i] != 0;
    if (levels == 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0, "no level walk to choose the reference from");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_result r;
    int m = 0;
    double *mean = mean_level_cycle(cycles, frames, level, count, levels, channels, &m, &r);
    candidate *candidates = malloc((size_t)levels * sizeof *candidates);
    if (r == SW_OK && !candidates) r = SW_ERROR_OUT_OF_MEMORY;
    if (r == SW_ERROR_OUT_OF_MEMORY) sw__error_set(err, r, NULL, 0, 0, "out of memory for the mean level cycle");
    /* 1. every level walk's cost to the mean */
    int n = 0;
    for (int i = 0; i < count && r == SW_OK; i++) {
        if (!level[i]) continue;
        sw_dtw_result d;
        r = sw_dtw_align(cycles[i], frames[i], mean, m, channels, weights, dopt, &d, err);
        if (r != SW_OK) break;
        candidates[n++] = (candidate){d.cost, i};
        sw_dtw_result_free(&d);
    }
    /* 2. the medoid among the nearest few: each one's summed cost to every other level walk,
     * summed in index order, the least taken, ties to the lowest index */
    int k = n < SW__REFERENCE_CANDIDATES ? n : SW__REFERENCE_CANDIDATES;
    if (r == SW_OK) {
        qsort(candidates, (size_t)n, sizeof *candidates, by_cost_then_index);
        qsort(candidates, (size_t)k, sizeof *candidates, by_index);
    }
    double best = INFINITY;
    for (int c = 0; c < k && r == SW_OK; c++) {
        int i = candidates[c].index;
        double sum = 0.0;
        for (int j = 0; j < count && r == SW_OK; j++) {
            if (j == i || !level[j]) continue;
            sw_dtw_result d;
            r = sw_dtw_align(cycles[i], frames[i], cycles[j], frames[j], channels, weights, dopt, &d, err);
            if (r == SW_OK) sum += d.cost;
            sw_dtw_result_free(&d);
        }
        if (r == SW_OK && sum < best) {
            best = sum;
            *out_index = i;
        }
    }
    free(candidates);
    free(mean);
    return r;
}
