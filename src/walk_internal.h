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
    float *own;              /* N x C: the level cycle as given, closed at its seam (loop.h) */
    float *own_padded;       /* (N + 2) x C: own with a frame before and after, for the cubic */
    double *tau;             /* M: own frame of each reference frame, strictly increasing */
    float *ref_time;         /* N: w(n) = tau^-1(n), the reference time own frame n stands for */
    float *ref_rate;         /* N: dw/dn at frame n (monotone cubic Hermite slopes) */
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

/* Bytes of a walk's block for `frames` own frames (the struct, then its arrays). */
size_t sw__walk_size(const sw_model *model, int frames);
/* Bytes of the binding's scratch block into *out; 0 when the model's DTW run limit cannot
 * stretch its reference onto that many frames. */
int sw__walk_scratch_size(const sw_model *model, int frames, size_t *out);
/* Reads a caller's binding desc under the growth rule into *out and checks everything but
 * the cycle's values (the layout first): SW_OK or the error sw_walk_create returns. */
sw_result sw__walk_read_desc(const sw_model *model, const sw_walk_desc *desc, sw_walk_desc *out);
/* The cycle's values of a desc read above: SW_OK or SW_ERROR_NON_FINITE. */
sw_result sw__walk_check_values(const sw_walk_desc *desc);
/* Binds a checked desc into `walk`, the start of a 16-aligned block of sw__walk_size(model,
 * desc->frame_count) bytes: lays out the walk's arrays there and fills everything but the
 * allocator. The scratch block comes from and goes back to `a`. */
sw_result sw__walk_bind(const sw_model *model, const sw_walk_desc *desc, sw_allocator a, sw_walk *walk);

#endif
