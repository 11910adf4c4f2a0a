/* A level walk read with its rest frame (level_walk.h). */
#include "eval/level_walk.h"
#include "slopewalk/offline/convert.h"
#include "io/error_internal.h"

sw_result sw__level_walk_read(const char *path, int has_rest_frame, int rest_frame, sw_bvh *out, const double **out_rest,
                              sw_error *err) {
    *out_rest = NULL;
    sw_result r = sw_bvh_read_file_oriented(path, NULL, SW_UP_UNKNOWN, out, NULL, err);
    if (r != SW_OK || !has_rest_frame) return r;
    if (rest_frame < 0 || rest_frame >= out->frame_count) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, path, 0, 0, "the rest frame %d is past the walk's %d frames", rest_frame,
                      out->frame_count);
        sw_bvh_free(out);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    *out_rest = out->values + (size_t)rest_frame * (size_t)out->skeleton.channel_count;
    return SW_OK;
}
