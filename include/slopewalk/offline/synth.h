/*
 * slopewalk/offline/synth.h - synthesis: a person's level walk to a slope walk, through the
 * runtime (offline/eval/synth.c).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_SYNTH_H
#define SLOPEWALK_OFFLINE_SYNTH_H

#include "../slopewalk.h"
#include "bvh.h"
#include "error.h"
#include "motion.h"
#include "retarget.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct sw_synth_options {
    double slope;           /* the target value of the model's parameter */
    int cycles;             /* looped cycles to write; 0: 4 */
    double extrapolation;   /* as sw_character_desc.extrapolation; 0: 1.5 */
    int limits;             /* as sw_character_desc.limits */
    const char *right_foot, *left_foot; /* foot joint names; NULL: found by name */
    const char *name;       /* the input's name for messages */
    const int *right_contacts; /* known right-foot contacts of the input, as sw_cycle_options's */
    int right_contact_count;
    /* Optional: the level walk's cycle, made before by sw_level_cycle_from_bvh of this very
     * walk with the root scale sw_root_scale_to_model gives (the right foot as above), so that
     * several syntheses of one walk find its cycle once; NULL: found here. */
    const sw_level_cycle *cycle;
    int no_ik;              /* 1: the pose as the method makes it; 0 (the default): the feet
                               planted on the slope's plane by the runtime's foot IK */
    /* A walk on another skeleton than the model's: 0 (the default) retargets the model onto
     * it in process (sw_retarget_model, with the maps and rest pose below); 1 refuses it with
     * SW_ERROR_LAYOUT_MISMATCH. */
    int strict_layout;
    const sw_role_map *map;              /* the walk's roles (NULL: found) */
    const sw_role_map *model_map;        /* the model's roles (NULL: found) */
    const double *rest_pose;             /* the walk's rest pose, channel_count values (NULL: its
                                            BVH rest, sw_retarget_options.character_rest's) */
} sw_synth_options;

typedef struct sw_synth_result {
    double slope_used;      /* after the runtime's policy: equal to the request unless clamped */
    int clamped;
    double own_duration;    /* the input's level cycle, seconds */
    double cycle_duration;  /* T(slope) */
    int frames;
    double ground_speed;    /* the walk's speed along the ground (the runtime's root speed, in
                               the input's units per second): a treadmill walk's belt speed */
    int planted;            /* 1 when the foot IK planted the feet */
    int retargeted;         /* 1 when the model was retargeted onto the walk's skeleton */
    int roles;              /* then: the walk's joints that took the model's change */
} sw_synth_result;

/*
 * Takes a person's level walk, finds and prepares its cycle, binds it with the runtime
 * (sw_character_create: DTW to the model's reference), and plays `cycles` cycles at `slope`
 * through sw_character_update/pose at the input's frame rate, the root travelling continuously
 * along the input's heading (the stride kept, so the ground speed falls as the cycle
 * lengthens) and, for a walk that travels (not a treadmill walk), rising along the slope.
 * Unless no_ik, each frame's feet are then planted on the slope's plane (the plane y = z
 * tan(slope) of the heading frame, travelling with a treadmill walk's belt) by
 * sw_character_foot_ik: the walk's legs are bound with the input's feet and bone lengths
 * (scaled as the root is). out: a BVH on the input's skeleton. At slope 0 without the IK the
 * frames are the input cycle's own frames (closed at the seam). A walk in the model's layout
 * (same joints, parents and channels; bone lengths may differ, the root's translation is
 * scaled by the ratio of leg lengths) binds to the model itself; a walk on any other humanoid
 * skeleton binds to the model retargeted onto it (slopewalk/offline/retarget.h), unless
 * options->strict_layout.
 * Errors: SW_ERROR_LAYOUT_MISMATCH (strict_layout and a skeleton that differs from the model's:
 * *err names the first joint or channel that differs), those of sw_retarget_model (*err names
 * the joint), SW_ERROR_INVALID_ARGUMENT (options out of range), those of sw_level_cycle_from_bvh
 * and sw_character_create, SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw_synth(const sw_model *model, const sw_bvh *level, const sw_synth_options *options, sw_bvh *out,
                   sw_synth_result *result, sw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_SYNTH_H */
