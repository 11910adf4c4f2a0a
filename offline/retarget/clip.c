/* A clip moved onto another skeleton, frame by frame, through the pose transfer the model
 * retarget runs (docs/retarget.md, "Moving a pose"). */
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/retarget.h"
#include "io/error_internal.h"
#include "retarget/retarget_internal.h"

sw_result sw_retarget_clip(const sw_bvh *clip, const sw_skeleton *target, const sw_retarget_clip_options *options,
                           sw_bvh *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    sw_retarget_clip_options o = options ? *options : (sw_retarget_clip_options){0};
    const char *name = o.clip_name ? o.clip_name : "<clip>";
    if (!clip || !target || !sw_skeleton_valid(&clip->skeleton) || !sw_skeleton_valid(target) || clip->frame_count < 0 ||
        (clip->frame_count > 0 && !clip->values)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, "a well-formed clip and target skeleton are required");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw__anatomy from, to;
    sw__transfer transfer;
    memset(&from, 0, sizeof from);
    memset(&to, 0, sizeof to);
    memset(&transfer, 0, sizeof transfer);
    sw_result r = sw__anatomy_make(&clip->skeleton, o.clip_rest, o.clip_map, name, &from, err);
    if (r == SW_OK) r = sw__anatomy_make(target, o.target_rest, o.target_map, "the target skeleton", &to, err);
    if (r == SW_OK) {
        r = sw__transfer_make(&from, &to, &transfer);
        if (r == SW_OK) r = sw_bvh_create(target, clip->frame_count, clip->frame_time, out);
        if (r != SW_OK) sw__error_set(err, r, name, 0, 0, "%d frames on the target skeleton: %s", clip->frame_count,
                                      sw_result_string(r));
    }
    const size_t c1 = (size_t)clip->skeleton.channel_count, c2 = (size_t)target->channel_count;
    for (int f = 0; r == SW_OK && f < clip->frame_count; f++) {
        double *row = out->values + (size_t)f * c2;
        sw__transfer_pose(&transfer, clip->values + (size_t)f * c1, f ? row - c2 : NULL, row);
    }
    sw__transfer_free(&transfer);
    sw__anatomy_free(&to);
    sw__anatomy_free(&from);
    if (r != SW_OK) sw_bvh_free(out);
    return r;
}
