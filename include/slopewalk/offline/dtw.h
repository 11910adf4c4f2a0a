/*
 * slopewalk/offline/dtw.h - time alignment (DTW) of one gait cycle onto a reference cycle
 * (offline/fit/dtw.c over the runtime's DTW core; docs/dtw.md).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_DTW_H
#define SLOPEWALK_OFFLINE_DTW_H

#include <stddef.h>

#include "../slopewalk.h"
#include "bvh.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------
 * Conventions of the alignment
 *
 * A cycle is frames x channels doubles, frame-major (x[f * channels + c]), its channels
 * unwrapped onto the reference's branch so that plain differences are meaningful. A cycle of
 * N frames spans a right-foot contact c0 to the next one c1 INCLUSIVE (N = c1 - c0 + 1): its
 * last frame is the closing contact, roughly the first pose again, and the cycle lasts N - 1
 * frame intervals. The alignment pins these ends: reference frame 0 is sample frame 0 and
 * reference frame M-1 is sample frame N-1. Drop the closing frame when cycles are chained.
 *
 * All functions here are pure: no hidden state, safe to call from any number of threads on
 * different outputs. Only sw_dtw_align allocates (see there).
 * ------------------------------------------------------------------------------------- */

/* Hard caps, checked before any size is multiplied. */
#define SW_DTW_MAX_FRAMES 100000                 /* frames of either cycle */
#define SW_DTW_MAX_CHANNELS SW_BVH_MAX_CHANNELS
#define SW_DTW_MAX_CELLS ((size_t)1 << 26)       /* ref_frames x sample_frames */

/* How the aligned sample is formed from the path. */
typedef enum sw_dtw_merge {
    /* Default: aligned(m) = the sample at time tau(m), linearly interpolated between its two
     * neighbouring frames. One rule for both kinds of non-diagonal step; the aligned data and
     * the time map describe the same curve, so undoing the warp gives the sample back up to
     * interpolation error. */
    SW_DTW_MERGE_DEFAULT = 0,
    SW_DTW_MERGE_INTERPOLATE = SW_DTW_MERGE_DEFAULT,
    /* The averaging rule (docs/method.md#1-time-alignment): a reference frame matched to several
     * sample frames gets their mean; reference frames that share one sample frame get it
     * interpolated at tau(m) as above. */
    SW_DTW_MERGE_AVERAGE
} sw_dtw_merge;

/* Options; NULL or a zeroed struct asks for the defaults. */
typedef struct sw_dtw_options {
    /* Sakoe-Chiba band: cell (m, n) is admissible when |n/(N-1) - m/(M-1)| <= band, the band
     * widened by one frame of the coarser cycle so a lattice path always fits along the
     * diagonal. 0 means 0.2 (a fifth of the cycle); >= 1 means no band. */
    double band;
    /* Local slope limit: along the path the number of sample frames per reference frame
     * stays within [rho / f, rho * f] of the mean rho = (N-1)/(M-1), rounded outward to the
     * lattice. Realised as the longest runs of steps that advance one cycle only:
     * sample runs <= ceil(f * rho) - 1, reference runs <= ceil(f / rho) - 1.
     * 0 means 2; otherwise >= 1. Ignored when max_run is set. */
    double slope_factor;
    /* > 0: the longest run of consecutive steps that advance one cycle only, the same for
     * both cycles (the classic symmetric pattern; 1 = Sakoe-Chiba P = 1). 0: from slope_factor. */
    int max_run;
    sw_dtw_merge merge;
} sw_dtw_options;

/* One alignment. Everything is allocated by sw_dtw_align and released by sw_dtw_result_free. */
typedef struct sw_dtw_result {
    int ref_frames;    /* M */
    int sample_frames; /* N */
    int channels;
    /* M x channels, frame-major: the sample on the reference's timing, all channels (also
     * those of weight 0). */
    double *aligned;
    /* M values: tau(m), the sample time in sample frames (0..N-1) that reference frame m
     * stands for; strictly increasing, tau(0) = 0, tau(M-1) = N-1. The "gradual time
     * transformation function": sw_time_map_eval / sw_time_map_invert read it, and it undoes
     * the warp (sample time t shows the aligned cycle at reference time tau^-1(t)). */
    double *time_map;
    /* Sum of w-weighted squared distances along the path, each diagonal step counted twice
     * (symmetric pattern), divided by M + N - 1, the total step weight of EVERY admissible
     * path: a weighted mean pose distance, 0 for identical cycles, comparable across lengths. */
    double cost;
    int path_length;   /* number of cells, M + N - 1 at most, max(M, N) at least */
    int *path;         /* path_length pairs (m, n): path[2k] = m, path[2k+1] = n; from (0, 0)
                        * to (M-1, N-1), each step advancing m, n or both by one */
} sw_dtw_result;

/*
 * Aligns `sample` (sample_frames x channels) onto `ref` (ref_frames x channels) by dynamic
 * time warping: pose distance d(m, n) = sum_i weights[i] * (ref_i(m) - sample_i(n))^2,
 * minimum-cost monotone path from (0, 0) to (M-1, N-1) inside the band and under the run
 * limits of *options (NULL: defaults), symmetric step weights (see cost).
 * Inputs: frames in [2, SW_DTW_MAX_FRAMES], ref_frames x sample_frames <= SW_DTW_MAX_CELLS,
 * channels in [1, SW_DTW_MAX_CHANNELS]; weights: `channels` finite values >= 0, not all 0;
 * all data finite (every channel, weighted or not). ref and sample are only read.
 * Outputs: *out (overwritten, not freed: free an earlier result first); *err (optional).
 * Errors: SW_ERROR_INVALID_ARGUMENT (any of the above, bad options, or no admissible path
 * for the band and run limits, with the limits named in *err), SW_ERROR_OUT_OF_MEMORY.
 * On failure *out is zeroed.
 * Allocation: one work block of about 12 bytes per cell (freed before returning) and the
 * three arrays of *out. Time O(M N (runs + weighted channels)) within the band.
 */
sw_result sw_dtw_align(const double *ref, int ref_frames, const double *sample, int sample_frames,
                       int channels, const double *weights, const sw_dtw_options *options,
                       sw_dtw_result *out, sw_error *err);

/* Frees what sw_dtw_align allocated and zeroes *r. NULL, zeroed and freed results are fine. */
void sw_dtw_result_free(sw_dtw_result *r);

/* tau(m) at a fractional reference time m: piecewise linear between the frames, m clamped to
 * [0, ref_frames - 1]. Returns NaN for a NULL map, ref_frames < 1 or a NaN m. Allocates
 * nothing. */
double sw_time_map_eval(const double *time_map, int ref_frames, double m);

/* The exact inverse of sw_time_map_eval on a strictly increasing map: the reference time m
 * with tau(m) = t, t clamped to [tau(0), tau(ref_frames - 1)]; binary search, O(log M).
 * Returns NaN for a NULL map, ref_frames < 1 or a NaN t. Allocates nothing. */
double sw_time_map_invert(const double *time_map, int ref_frames, double t);

/* Uniform resampling of a cycle (frames x channels) to out_frames x channels by linear
 * interpolation; both ends are kept exactly (out frame j is input time j (frames-1) /
 * (out_frames-1)), so a level cycle of N frames becomes an M-frame reference over the same
 * contact-to-contact span. out must not overlap cycle. Values are interpolated as given.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, frames or out_frames outside
 * [2, SW_DTW_MAX_FRAMES], channels outside [1, SW_DTW_MAX_CHANNELS]). Allocates nothing. */
sw_result sw_resample_cycle(const double *cycle, int frames, int channels, int out_frames,
                            double *out);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_DTW_H */
