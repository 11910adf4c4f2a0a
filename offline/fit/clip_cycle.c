/* The one cycle that stands for a clip in the fit (docs/fit.md, step 1): the representative
 * cycle, or the mean of the clip's cycles time-normalised onto it. */
#include <stdlib.h>
#include <string.h>

#include "fit/clip_cycle.h"
#include "slopewalk/offline/dtw.h"
#include "io/error_internal.h"

/* Frames first..last of the clip, prepared; reference: channel means to put its angles near
 * (NULL: near 0). */
static sw_result prepared(const sw_skeleton *s, const sw_bvh *bvh, int first, int last, const double *reference,
                          const sw_cycle_options *o, double **out, sw_cycle_travel *travel, sw_error *err) {
    const int C = s->channel_count, n = last - first + 1;
    double *cycle = malloc((size_t)n * (size_t)C * sizeof *cycle);
    if (!cycle) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, o->name, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    memcpy(cycle, bvh->values + (size_t)first * (size_t)C, (size_t)n * (size_t)C * sizeof *cycle);
    sw_result r = sw_cycle_prepare(s, cycle, n, bvh->frame_time, reference, o, cycle, travel, err);
    if (r != SW_OK) {
        free(cycle);
        return r;
    }
    *out = cycle;
    return SW_OK;
}

sw_result sw__clip_cycle(const sw_skeleton *s, const sw_bvh *bvh, const sw_gait *gait, int chosen, int mean,
                         const sw_cycle_options *o, double **out, int *out_frames, sw_cycle_travel *travel,
                         sw_error *err) {
    const int C = s->channel_count, first = gait->contacts[chosen], last = gait->contacts[chosen + 1];
    const int N = last - first + 1, cycles = gait->contact_count - 1;
    double *rep = NULL;
    sw_result r = prepared(s, bvh, first, last, NULL, o, &rep, travel, err);
    if (r != SW_OK) return r;
    *out = rep;
    *out_frames = N;
    if (!mean || cycles < 2) return SW_OK;

    double *means = calloc((size_t)C, sizeof *means), *sum = calloc((size_t)N * (size_t)C, sizeof *sum),
           *resampled = malloc((size_t)N * (size_t)C * sizeof *resampled);
    if (!means || !sum || !resampled) r = SW_ERROR_OUT_OF_MEMORY;
    for (int f = 0; r == SW_OK && f < N; f++)
        for (int c = 0; c < C; c++) means[c] += rep[(size_t)f * (size_t)C + (size_t)c] / N;
    int used = 0;
    for (int i = 0; r == SW_OK && i < cycles; i++) {
        /* a cycle far from the representative's length is a detection's slip (a walk's first
         * steps, a missed contact), not a cycle of the walk: left out */
        const int frames_i = gait->contacts[i + 1] - gait->contacts[i];
        if (abs(frames_i - (N - 1)) > SW__CLIP_CYCLE_TOLERANCE * (N - 1)) continue;
        double *cycle = NULL;
        sw_cycle_travel t;
        r = prepared(s, bvh, gait->contacts[i], gait->contacts[i + 1], means, o, &cycle, &t, err);
        if (r != SW_OK) break;
        r = sw_resample_cycle(cycle, gait->contacts[i + 1] - gait->contacts[i] + 1, C, N, resampled);
        free(cycle);
        for (size_t e = 0; r == SW_OK && e < (size_t)N * (size_t)C; e++) sum[e] += resampled[e];
        used++;
    }
    if (r == SW_OK) { /* used >= 1: the representative itself is within the tolerance */
        for (size_t e = 0; e < (size_t)N * (size_t)C; e++) rep[e] = sum[e] / used;
    } else if (r == SW_ERROR_OUT_OF_MEMORY) {
        sw__error_set(err, r, o->name, 0, 0, "out of memory");
    }
    free(means);
    free(sum);
    free(resampled);
    if (r != SW_OK) {
        free(rep);
        *out = NULL;
    }
    return r;
}
