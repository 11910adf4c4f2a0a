/* Private: the fit's step 3, every cycle on the reference's timing (docs/alignment.md). */
#ifndef SW_OFFLINE_ALIGN_H
#define SW_OFFLINE_ALIGN_H

#include "slopewalk/offline/fit.h"

/* Iterations of the mean reference and of the own-level slope alignment. */
#define SW_FIT_MEAN_ITERATIONS 4
#define SW_FIT_OWN_LEVEL_ITERATIONS 3
/* The own-level alignment looks for a phase shift within this fraction of the cycle. */
#define SW_FIT_MAX_SHIFT 0.12
#define SW_FIT_MAX_STRETCH 0.04
#define SW_FIT_STRETCH_STEPS 4


/*
 * Step 3 of the fit on the prepared cycles (cycles[i]: frames[i] x C of sample i): chooses the
 * medoid, builds the reference (o->reference), puts every cycle on its branch, finds every
 * sample's gait events, and fills fit->reference, medoid_reference, reference_events, events,
 * aligned, time_maps and each sample's dtw_cost and shift. fit->alignment, reference_kind,
 * slope_walks, dtw, events_band, events_smoothing, right_foot, left_foot must be set.
 * Errors: those of sw_dtw_align, SW_ERROR_GAIT_EVENTS (a method on events and a sample whose
 * events are not in walking order; *err names the file), SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw__fit_align(sw_fit *fit, double **cycles, const int *frames, sw_error *err);

/* The registration of one prepared cycle (on the reference's branch) onto `ref` by `method`,
 * as binding does it: tau (M) and the cycle sampled at tau (M x C), and the mean distance.
 * events: the cycle's (methods on events). Errors: SW_ERROR_INVALID_ARGUMENT (no path),
 * SW_ERROR_OUT_OF_MEMORY. */
sw_result sw__align_onto(const sw_fit *fit, int method, const double *ref, const double *ref_events,
                         const double *cycle, int n, const double *events, double *tau, double *aligned,
                         double *cost, sw_error *err);

/* Detects the gait events of a prepared cycle of the fit's character. Returns 1 when they are
 * in walking order. */
int sw__cycle_events(const sw_fit *fit, const double *cycle, int n, double out[SW_GAIT_EVENT_COUNT]);

#endif
