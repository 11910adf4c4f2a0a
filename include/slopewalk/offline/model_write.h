/*
 * slopewalk/offline/model_write.h - the model writer (offline/io/model_write.c;
 * docs/model-format.md). The runtime's sw_model_load_* reads back what it writes.
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_MODEL_WRITE_H
#define SLOPEWALK_OFFLINE_MODEL_WRITE_H

#include <stddef.h>

#include "../slopewalk.h"
#include "bvh.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How a level cycle is put on the reference's timing (docs/alignment.md). The values are the
 * model file's (ALGN) and sw_model_alignment.method's. */
typedef enum sw_alignment {
    SW_ALIGN_DTW = 0,     /* the paper: DTW of the cycle onto the reference */
    SW_ALIGN_EVENTS,      /* landmark registration: a monotone cubic through the gait events */
    SW_ALIGN_EVENTS_DTW,  /* DTW in a narrow band around the landmark map, smoothed */
    SW_ALIGN_LINEAR,      /* time normalisation: uniform from heel strike to heel strike */
    SW_ALIGN_COUNT
} sw_alignment;

/* "dtw", "events", "events-dtw", "linear" (the tool's names); "?" outside the enum. */
const char *sw_alignment_name(sw_alignment alignment);

/* Gait events of a cycle as phases of it (the cycle runs from a right heel strike), in this
 * order, which is walking order: left toe-off, left heel strike, right toe-off. */
enum { SW_GAIT_LEFT_TOE_OFF = 0, SW_GAIT_LEFT_HEEL_STRIKE, SW_GAIT_RIGHT_TOE_OFF, SW_GAIT_EVENT_COUNT };

/* One side of a fitted model, as the fit hands it to the writer. */
typedef struct sw_model_side_data {
    int side;                 /* 0 uphill (or the only side), 1 downhill */
    int component_count;      /* K, 1..SW_MODEL_MAX_COMPONENTS */
    const int *pca_index;     /* K */
    const double *r;          /* K, in [-1, 1] */
    const double *intercept;  /* K */
    const double *slope;      /* K */
    const double *components; /* K x M x C, frame-major */
    double cycle_intercept;   /* seconds at parameter 0, > 0 */
    double cycle_slope;       /* seconds per unit of the parameter */
    double stride_intercept;  /* stride length (units per cycle) at parameter 0, > 0; 0: no
                                 gait lines for this side (no GAIT entry) */
    double stride_slope;      /* units per cycle per unit of the parameter */
    double ground_linear;     /* the ground's height at the origin of the prepared frame: */
    double ground_square;     /* ground(v) = ground_linear v + ground_square v^2 */
} sw_model_side_data;

/* Everything a model file holds. Arrays are M x C frame-major unless said otherwise. */
typedef struct sw_model_data {
    const sw_skeleton *skeleton; /* names 1..63 printable characters without white space */
    int frame_count;             /* M */
    int people_count, sample_count;
    const char *parameter;       /* 1..63 printable characters without white space */
    double parameter_min, parameter_max;
    double reference_duration;   /* seconds, > 0 */
    double dtw_band;             /* (0, 1]: the DTW options the fit used, for the runtime's DTW */
    double dtw_slope_factor;     /* >= 1 */
    int dtw_max_run;             /* 0: from the slope factor; else the run limit */
    const double *reference;     /* M x C */
    const double *mean;          /* M x C */
    const double *weights;       /* C, >= 0, not all 0 */
    const double *ranges;        /* C x 2: min, max */
    int side_count;              /* 1 or 2 */
    sw_model_side_data sides[2];
    /* How binding aligns a level cycle (docs/alignment.md), the ALGN section; has_alignment 0
     * writes none (binding then uses DTW and knows no gait events). */
    int has_alignment;
    int alignment;               /* SW_ALIGN_DTW, SW_ALIGN_EVENTS, SW_ALIGN_EVENTS_DTW, SW_ALIGN_LINEAR */
    int right_foot, left_foot;   /* joint indices, > 0, distinct */
    double reference_events[SW_GAIT_EVENT_COUNT]; /* the reference's, in walking order; all 0: none
                                                     (DTW and time normalisation only) */
    double events_band;          /* (0, 1] */
    int events_smoothing;        /* 0..64 */
} sw_model_data;

/* Serialises a model: *out_bytes (malloc'ed; free()) of *out_size bytes, deterministic (the same
 * data gives the same bytes). Errors: SW_ERROR_INVALID_ARGUMENT (anything the loader would
 * refuse: counts over the caps, non-finite values, bad names; *err says which),
 * SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_model_write_memory(const sw_model_data *data, unsigned char **out_bytes, size_t *out_size,
                                sw_error *err);
/* The same into a file. Adds SW_ERROR_IO. */
sw_result sw_model_write_file(const sw_model_data *data, const char *path, sw_error *err);

/* Serialises and loads at once: the runtime model an engine would get from the file, for
 * tools and tests that fit and play in one process. desc as sw_model_load_memory's.
 * Errors: those of sw_model_write_memory and sw_model_load_memory (the latter in *err too). */
sw_result sw_model_from_data(const sw_model_data *data, const sw_model_desc *desc, sw_model **out, sw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_MODEL_WRITE_H */
