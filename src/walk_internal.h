/* Private: a bound walk, and the character that plays one. */
#ifndef SW_WALK_INTERNAL_H
#define SW_WALK_INTERNAL_H

#include "legs.h"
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
    /* gait events (models with gait events, or given in the desc): phases of the own cycle and
     * of the reference, in SW__EVENT_* order; the right heel strike is phase 0 of both */
    int has_events;
    double events[SW__EVENT_COUNT];
    double reference_events[SW__EVENT_COUNT];
    float *offsets;          /* J x 3: the character's joint offsets (the desc's, else the model's) */
    float ground_scale;      /* the character's size over the model's (right leg over right leg;
                                1 without legs): scales the model's ground curve */
    int has_legs;            /* 1 when both feet are known: legs[0] right, legs[1] left */
    sw__leg legs[2];
    /* each foot's stance as phases of the own cycle (legs[] order): it lands at strike and
     * lifts off at toe_off, the stance running from one to the other across the seam */
    int has_contacts;
    double strike[2], toe_off[2];
};

/* Where a stance foot's contact points are held in the world (sw_character_foot_ik). */
typedef struct sw__foot_lock {
    int held;               /* 1 while the foot is on the ground and its points are held */
    float heel[3], ball[3];
} sw__foot_lock;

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
    double last_step;            /* cycles the last phase move went (update, advance, set, sync) */
    double phase_before;         /* the phase before that move (the contacts' events lie between) */
    float requested;             /* the last valid slope asked for */
    float slope, slope_velocity; /* the filter's output and its rate */
    int clamped;
    sw__foot_lock locks[2];      /* the foot IK's, by leg */
};

/* Bytes of a walk's block for `frames` own frames (the struct, then its arrays). */
size_t sw__walk_size(const sw_model *model, int frames);
/* Bytes of the binding's scratch block into *out; 0 when the model's DTW run limit cannot
 * stretch its reference onto that many frames. */
int sw__walk_scratch_size(const sw_model *model, int frames, size_t *out);
/* Reads a caller's binding desc under the growth rule into *out and checks everything but
 * the cycle's values (the layout first): SW_OK or the error sw_walk_create returns. */
sw_result sw__walk_read_desc(const sw_model *model, const sw_walk_desc *desc, sw_walk_desc *out);
/* The values of a desc read above (the cycle's, the joint offsets): SW_OK, SW_ERROR_NON_FINITE,
 * or SW_ERROR_INVALID_ARGUMENT for a foot that is not a leg. */
sw_result sw__walk_check_values(const sw_model *model, const sw_walk_desc *desc);
/* Binds a checked desc into `walk`, the start of a 16-aligned block of sw__walk_size(model,
 * desc->frame_count) bytes: lays out the walk's arrays there and fills everything but the
 * allocator. The scratch block comes from and goes back to `a`. */
sw_result sw__walk_bind(const sw_model *model, const sw_walk_desc *desc, sw_allocator a, sw_walk *walk);

#endif
