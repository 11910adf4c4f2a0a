/* Private: a bound walk, and the character that plays one. */
#ifndef SW_WALK_INTERNAL_H
#define SW_WALK_INTERNAL_H

#include "model_internal.h"

struct sw_walk {
    sw_allocator allocator;
    const sw_model *model;
    int frames;              /* N */
    int channels;            /* C */
    int ref_frames;          /* M */
    double duration;         /* T_own, seconds */
    float ground_speed;
    double dtw_cost;
    float *own;              /* N x C: the level cycle as given */
    double *tau;             /* M: own frame of each reference frame, strictly increasing */
    int *ref_at;             /* N: the largest m with tau(m) <= n, where the inverse map starts */
    float *own_range;        /* C x 2: min, max of the own cycle */
};

struct sw_character {
    sw_allocator allocator;
    const sw_model *model;
    const sw_walk *walk;
    /* options */
    float smoothing_time;
    int limits;
    float slope_min, slope_max;  /* the extrapolation limits; 0 where the model has no side */
    float *lo, *hi;              /* C each: the limits' range, when limits */
    /* state */
    double phase;                /* [0, 1) */
    float requested;             /* the last valid slope asked for */
    float slope, slope_velocity; /* the filter's output and its rate */
    int clamped;
};

/* The bytes of a walk's block for `frames` frames: the struct and its arrays. */
size_t sw__walk_size(const sw_model *model, int frames);
/* Binds desc's cycle into `walk`, the start of a 16-aligned block of sw__walk_size(model,
 * desc->frame_count) bytes: lays out the walk's arrays there and fills everything but the
 * allocator. Allocates scratch through desc's allocator and frees it before returning. */
sw_result sw__walk_bind(const sw_model *model, const sw_walk_desc *desc, sw_walk *walk);
sw_result sw__walk_check_desc(const sw_model *model, const sw_walk_desc *desc);

#endif
