/* Private: the loaded model, one allocation laid out by model_load.c. */
#ifndef SW_MODEL_INTERNAL_H
#define SW_MODEL_INTERNAL_H

#include "gait_events.h"
#include "slopewalk/slopewalk.h"

/* The gait lines of one side (the GAIT section). */
typedef struct sw__gait_lines {
    int known; /* 0: the file has none for this side */
    sw_model_gait lines;
} sw__gait_lines;

struct sw_model {
    sw_allocator allocator;      /* the one that allocated this block */
    sw_model_info info;
    char parameter[64];
    sw_model_joint *joints;      /* joint_count */
    float *reference;            /* M x C */
    float *mean;                 /* M x C */
    float *weights;              /* C */
    float *ranges;               /* C x 2 */
    int side_count;
    sw_model_side sides[2];      /* in file order: uphill first */
    float *direction[2];         /* by side number (0 up, 1 down): M x C, sum_k slope_k e_k closed at
                                    the loop's seam (loop.h); or NULL */
    float *direction_padded[2];  /* the same with a frame before and after ((M + 2) x C), for the cubic */
    int has_side[2];
    /* the alignment section (docs/model-format.md, ALGN); without it: DTW and no events */
    sw_model_alignment alignment;
    double reference_events[SW__EVENT_COUNT];
    sw__chain chains[2];         /* root to the right foot, root to the left foot */
    sw__gait_lines gait[2];      /* by side number */
    int root_height;             /* the root's Y position channel, or -1 */
};

/* The comparison behind sw_model_check_layout on a layout already read under the growth rule
 * (or NULL): SW_OK, SW_ERROR_LAYOUT_MISMATCH (out, optional, gets the difference without its
 * sentence) or SW_ERROR_INVALID_ARGUMENT. */
sw_result sw__layout_compare(const sw_model *model, size_t channel_count, const sw_layout *layout,
                             sw_layout_mismatch *out);

#endif
