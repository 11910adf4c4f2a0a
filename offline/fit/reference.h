/* Private: the fit's reference level walk, chosen in time linear in the number of walks. */
#ifndef SW_OFFLINE_FIT_REFERENCE_H
#define SW_OFFLINE_FIT_REFERENCE_H

#include "slopewalk/offline/dtw.h"
#include "slopewalk/offline/error.h"

/*
 * The reference: of the cycles marked in `level` (count cycles; cycles[i] is frames[i] x
 * channels), the one nearest, by DTW cost under weights and *dopt, to the mean level cycle
 * (every level cycle resampled to their mean length, averaged frame by frame). Ties go to
 * the first. One DTW per level cycle, where the medoid (least summed cost to every other level
 * cycle) takes one per pair; for squared Euclidean distances the two are the same cycle,
 * since sum_k |x_i - x_k|^2 = L |x_i - mean|^2 + a term without i.
 * Output: *out_index. Errors: SW_ERROR_INVALID_ARGUMENT (no level cycle, or sw_dtw_align's),
 * SW_ERROR_OUT_OF_MEMORY. Allocates the mean and a resampling buffer, freed before it returns.
 */
sw_result sw__fit_choose_reference(double *const *cycles, const int *frames, const unsigned char *level, int count,
                                   int channels, const double *weights, const sw_dtw_options *dopt, int *out_index,
                                   sw_error *err);

#endif
