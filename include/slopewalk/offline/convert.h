/*
 * slopewalk/offline/convert.h - what is done to a BVH after reading it (offline/motion:
 * up_axis.c, bvh_edit.c; docs/bvh.md): the up axis detected and changed, the rotation order
 * changed, the units scaled, frames cut. `slopewalk convert` is a thin layer over these.
 *
 * Every call here keeps what the clip shows: the world positions of the joints (forward
 * kinematics, sw_fk_frame) after the call are those before it, turned (up axis), scaled
 * (units) or the same (rotation order), to rounding. Each validates everything before it
 * changes anything: on an error the clip is left as it was.
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_CONVERT_H
#define SLOPEWALK_OFFLINE_CONVERT_H

#include "../slopewalk.h"
#include "bvh.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A clip's up axis. The project works Y up (the CMU files, the generator, the runtime's
 * treadmill frame); Blender writes Z up (its BVH exporter has no axis option). */
typedef enum sw_up_axis {
    SW_UP_UNKNOWN = 0, /* as an input: detect it; as a verdict: the clues do not decide */
    SW_UP_Y,
    SW_UP_Z
} sw_up_axis;

/* "y", "z" or "unknown". */
const char *sw_up_axis_name(sw_up_axis axis);

/* What the detection saw (docs/bvh.md, "Up axis"). */
typedef struct sw_up_detection {
    sw_up_axis axis;       /* the verdict: SW_UP_Y, SW_UP_Z, or SW_UP_UNKNOWN */
    int feet_found;        /* both feet found by name (sw_skeleton_find_foot) */
    double hang[3];        /* unit vector: the mean direction from the root to the feet */
    double alignment;      /* |hang| along the axis nearest to it: 1 = the legs hang straight along it */
    double hang_length;    /* the mean distance from the root to the feet, in the clip's units */
    double root_range[3];  /* the root's range of positions along x, y, z over the clip */
    int converted;         /* set by sw_bvh_orient: 1 when the clip was turned to Y up */
} sw_up_detection;

/*
 * Detects the up axis of a clip: the legs hang down, and the root's height varies least.
 * Over up to 64 frames spread evenly over the clip (the rest pose when it has none), forward
 * kinematics gives the mean direction from the root to the two feet; the axis nearest to it,
 * when the legs hang along its negative side within 25 degrees (alignment >= 0.9), is the up
 * axis, provided the root's range along it is below the mean root-to-feet distance (a walk's
 * bob is a few centimetres, its legs most of a metre). Anything else, or no feet, or legs
 * hanging along X or upwards, is SW_UP_UNKNOWN.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a malformed skeleton), SW_ERROR_OUT_OF_MEMORY.
 * Allocates only scratch memory.
 */
sw_result sw_bvh_detect_up(const sw_bvh *bvh, sw_up_detection *out);

/*
 * Changes a clip's up axis in place, from `from` to `to` (SW_UP_Y or SW_UP_Z; equal: nothing
 * changes). The change is the rotation A that takes one up axis to the other, Z up to Y up
 * being (x, y, z) -> (x, z, -y), the inverse of Blender's (x, y, z) -> (x, -z, y): every
 * OFFSET and End Site turned by A, every translation of a joint with position channels
 * turned by A, every local rotation R replaced by A R A^T and decomposed again in the joint's
 * own channel order (the angles kept continuous from frame to frame). World positions become
 * A times what they were; channel layout and names are unchanged.
 * Requires every joint to have no or all three position channels and no or one rotation
 * channel of each axis (else SW_ERROR_INVALID_ARGUMENT naming the joint in *err).
 */
sw_result sw_bvh_change_up(sw_bvh *bvh, sw_up_axis from, sw_up_axis to, sw_error *err);

/*
 * Puts a clip into the project's Y up, as the tools read every clip: file_up says what the
 * file's up axis is (SW_UP_Y: nothing changes; SW_UP_Z: sw_bvh_change_up to Y), or
 * SW_UP_UNKNOWN to detect it (sw_bvh_detect_up) and turn the clip when it looks Z up; an
 * undecided detection leaves it as it is. out (optional): the detection (when one ran) and
 * whether the clip was turned. Errors: those of the two calls; the clip is unchanged then.
 */
sw_result sw_bvh_orient(sw_bvh *bvh, sw_up_axis file_up, sw_up_detection *out, sw_error *err);

/* sw_bvh_read_file, then sw_bvh_orient with file_up: how the tools read every clip (the
 * fit, the evaluation, derived walks, the commands). out_detection (optional) as for
 * sw_bvh_orient. Errors: those of the two calls, *err naming the file; nothing is kept then. */
sw_result sw_bvh_read_file_oriented(const char *path, const sw_bvh_read_options *options, sw_up_axis file_up,
                                    sw_bvh *out, sw_up_detection *out_detection, sw_error *err);

/* Multiplies every length by factor (finite, > 0): OFFSETs, End Sites, position channels.
 * Errors: SW_ERROR_INVALID_ARGUMENT. */
sw_result sw_bvh_scale(sw_bvh *bvh, double factor, sw_error *err);

/*
 * Re-expresses every joint's rotation channels in `order`: the channel slots that held
 * rotations keep their places in the joint's list and take the order's axes, first listed
 * first; each frame's rotation is decomposed again (sw_rotation_to_euler, continuous from
 * frame to frame), so forward kinematics gives the same placements to rounding (~1e-12
 * degrees, more near gimbal lock where the middle angle is +-90). Joints without rotation
 * channels are left alone. Errors: SW_ERROR_INVALID_ARGUMENT (an order outside the enum, a
 * joint whose rotation channels are not one of each axis, named in *err).
 */
sw_result sw_bvh_set_rotation_order(sw_bvh *bvh, sw_rotation_order order, sw_error *err);

/* Keeps frames first .. first + count - 1 (0 <= first, 0 <= count, first + count <=
 * frame_count). Errors: SW_ERROR_INVALID_ARGUMENT. */
sw_result sw_bvh_cut(sw_bvh *bvh, int first, int count, sw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_CONVERT_H */
