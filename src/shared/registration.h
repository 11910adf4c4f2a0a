/* Private: the time map of one level cycle onto a model's reference by the fit's alignment
 * method (docs/alignment.md), shared by the runtime's binding and the offline fit so that
 * binding repeats the fit exactly. libc and libm only; the caller provides the work block. */
#ifndef SW_REGISTRATION_H
#define SW_REGISTRATION_H

#include <stddef.h>

#include "dtw_core.h"
#include "gait_events.h"

/* The methods, as the model file stores them. */
enum {
    SW__ALIGN_DTW = 0,    /* the paper: DTW of the cycle onto the reference */
    SW__ALIGN_EVENTS,     /* landmark registration: the monotone cubic through the gait events */
    SW__ALIGN_EVENTS_DTW, /* DTW within a narrow band around the landmark map, then smoothed */
    SW__ALIGN_LINEAR,     /* time normalisation: the cycle's heel strikes only, uniform in between */
    SW__ALIGN_COUNT
};

/* Defaults of the events-plus-DTW method: the band around the landmark map (a fraction of the
 * cycle) and the passes of the [1 2 1]/4 kernel over the resulting time map. */
#define SW__EVENTS_DTW_BAND 0.05
#define SW__EVENTS_DTW_SMOOTHING 4

/* One registration problem but for the sample. */
typedef struct sw__registration {
    int method;
    const double *ref; /* M x C, frame-major */
    int M, C;
    const double *weights;    /* C, the DTW's pose-distance weights */
    const double *ref_events; /* SW__EVENT_COUNT phases; the methods with events only */
    double band, slope_factor; /* the DTW's options (0: its defaults) */
    int max_run;
    double events_band; /* events + DTW: the band around the landmark map */
    int smoothing;      /* events + DTW: smoothing passes */
} sw__registration;

/* Bytes of work sw__register needs for a sample of N frames with W channels of weight > 0 (the
 * weights themselves need not be set yet), or 0 when the run limits cannot stretch M reference
 * frames onto N at all. */
size_t sw__registration_work_size(const sw__registration *reg, int N, int W);

/* Writes tau (M values: the sample frame each reference frame stands for, strictly increasing,
 * pinned to 0 and N-1) and the mean weighted pose distance along it. sample: N x C on the
 * reference's branch; sample_events: its events (the methods with events only, valid).
 * work: sw__registration_work_size bytes, aligned for double.
 * Returns SW__DTW_OK, SW__DTW_NO_PATH or SW__DTW_OVERFLOW. Allocates nothing. */
int sw__register(const sw__registration *reg, const double *sample, int N, const double *sample_events, void *work,
                 double *tau, double *out_cost);

#endif
