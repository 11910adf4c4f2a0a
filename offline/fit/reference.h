/* Private: the fit's reference level walk, chosen in time linear in the number of walks. */
#ifndef SW_OFFLINE_FIT_REFERENCE_H
#define SW_OFFLINE_FIT_REFERENCE_H

#include "slopewalk/offline/dtw.h"
#include "slopewalk/offline/error.h"

/* How many level walks nearest the mean level walk compete for the medoid. */
#define SW__REFERENCE_CANDIDATES 4

/*
 * The reference: the medoid (least summed DTW cost to every other level cycle) among the
 * SW__REFERENCE_CANDIDATES level cycles nearest, by DTW cost, to the mean level cycle (every
 * level cycle resampled to their mean length, averaged frame by frame). cycles[i] is
 * frames[i] x channels; level marks the level cycles among count; weights and *dopt are the
 * DTW's.
 * Why: the plain medoid takes a DTW per pair of level walks, L (L - 1), which grows with the
 * square of the people. The walks nearest the mean are where the medoid is found (for squared
 * Euclidean distances the nearest is the medoid exactly: sum_k |x_i - x_k|^2 = L |x_i - mean|^2
 * + a term without i), so this costs L + 4 (L - 1) DTWs and gives the medoid whenever it ranks
 * among the 4 nearest the mean, with the medoid's own sums and tie-breaking (the lowest index).
 * Output: *out_index. Errors: SW_ERROR_INVALID_ARGUMENT (no level cycle, or sw_dtw_align's),
 * SW_ERROR_OUT_OF_MEMORY. Allocates the mean and L candidates, freed before it returns.
 */
sw_result sw__fit_choose_reference(double *const *cycles, const int *frames, const unsigned char *level, int count,
                                   int channels, const double *weights, const sw_dtw_options *dopt, int *out_index,
                                   sw_error *err);

#endif
