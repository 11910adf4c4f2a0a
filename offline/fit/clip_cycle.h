/* Private: the one cycle that stands for a clip in the fit (docs/fit.md, step 1). */
#ifndef SW_OFFLINE_CLIP_CYCLE_H
#define SW_OFFLINE_CLIP_CYCLE_H

#include "slopewalk/offline/motion.h"

/* The mean leaves out a cycle whose length differs from the representative's by more than this
 * fraction: a slip of the contact detection (a walk's first steps, a missed contact). */
#define SW__CLIP_CYCLE_TOLERANCE 0.15

/*
 * The sample cycle of a clip whose gait is `gait` and representative cycle `chosen`: that
 * cycle, prepared (sw_cycle_prepare); with `mean`, the mean of every complete cycle of the
 * clip within SW__CLIP_CYCLE_TOLERANCE of the representative's length, each prepared onto the representative's branch and resampled to its frame count (time
 * normalised from contact to contact, the way gait analysis averages strides). skeleton: the
 * fit's common character (the clip's layout). out: frames x C (malloc'ed); travel: the
 * representative's. The cycle-duration line keeps the representative's duration either way (the
 * runtime stretches a character's own representative cycle by the line's ratio).
 * Errors: those of sw_cycle_prepare, SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw__clip_cycle(const sw_skeleton *skeleton, const sw_bvh *bvh, const sw_gait *gait, int chosen, int mean,
                         const sw_cycle_options *options, double **out, int *out_frames, sw_cycle_travel *travel,
                         sw_error *err);

#endif
