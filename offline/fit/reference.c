/* The fit's reference level walk: the level cycle nearest to the mean level cycle. */
#include "fit/reference.h"

#include <math.h>
#include <stdlib.h>

#include "io/error_internal.h"

sw_result sw__fit_choose_reference(double *const *cycles, const int *frames, const unsigned char *level, int count,
                                   int channels, const double *weights, const sw_dtw_options *dopt, int *out_index,
                                   sw_error *err) {
    *out_index = -1;
    int levels = 0;
    double length = 0.0;
    for (int i = 0; i < count; i++)
        if (level[i]) {
            levels++;
            length += frames[i];
        }
    if (levels == 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0, "no level walk to choose the reference from");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    int m = (int)lround(length / levels); /* between the shortest and the longest: in range */
    size_t values = (size_t)m * (size_t)channels;
    double *mean = calloc(values, sizeof *mean), *resampled = malloc(values * sizeof *resampled);
    if (!mean || !resampled) {
        free(mean);
        free(resampled);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, NULL, 0, 0, "out of memory for the mean level cycle");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    sw_result r = SW_OK;
    for (int i = 0; i < count && r == SW_OK; i++) {
        if (!level[i]) continue;
        r = sw_resample_cycle(cycles[i], frames[i], channels, m, resampled);
        for (size_t k = 0; k < values; k++) mean[k] += resampled[k] / levels;
    }
    double best_cost = INFINITY;
    for (int i = 0; i < count && r == SW_OK; i++) {
        if (!level[i]) continue;
        sw_dtw_result d;
        r = sw_dtw_align(cycles[i], frames[i], mean, m, channels, weights, dopt, &d, err);
        if (r != SW_OK) break;
        if (d.cost < best_cost) {
            best_cost = d.cost;
            *out_index = i;
        }
        sw_dtw_result_free(&d);
    }
    free(mean);
    free(resampled);
    return r;
}
