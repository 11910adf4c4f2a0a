/* Private: a level walk as the evaluations that retarget read it (level_walk.c). */
#ifndef SW_OFFLINE_EVAL_LEVEL_WALK_H
#define SW_OFFLINE_EVAL_LEVEL_WALK_H

#include "slopewalk/offline/bvh.h"
#include "slopewalk/offline/error.h"

/* Reads the walk at path as every tool reads a clip (sw_bvh_read_file_oriented) into *out, and
 * when has_rest_frame points *out_rest at its frame rest_frame (the walk's rest pose for the
 * retarget), else sets it NULL. Errors: those of the reader; SW_ERROR_INVALID_ARGUMENT for a
 * rest frame outside the walk (*err names the file); nothing is kept on failure. */
sw_result sw__level_walk_read(const char *path, int has_rest_frame, int rest_frame, sw_bvh *out, const double **out_rest,
                              sw_error *err);

#endif
