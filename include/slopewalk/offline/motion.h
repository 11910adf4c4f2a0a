/*
 * slopewalk/offline/motion.h - what the offline side computes on motion (offline/motion):
 * forward kinematics, gait cycles (contacts, the representative cycle, leg weights), the
 * preparation of a cycle's channels for the statistics, and the level cycle the runtime
 * takes.
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_MOTION_H
#define SLOPEWALK_OFFLINE_MOTION_H

#include "../slopewalk.h"
#include "bvh.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------
 * Forward kinematics (offline/motion/fk.c): computed in double, returned in plain floats.
 * The cycle preparation's treadmill heading uses the same computation in double.
 * ------------------------------------------------------------------------------------- */

/* A joint's placement in world space: plain floats (40 bytes, float alignment), whatever
 * math library the caller uses. */
typedef struct sw_joint_world {
    float position[3]; /* world position of the joint */
    float rotation[4]; /* world orientation (the product of the local rotations from the root), a
                          unit quaternion x, y, z, w with w >= 0 */
    float end_site[3]; /* world position of the End Site, when the joint has one; else = position */
} sw_joint_world;

/*
 * World placement of every joint for one frame. frame: channel_count values in the
 * skeleton's layout. A joint's local transform is a translation, then its rotation channels
 * applied in the listed order (R = R1 * R2 * R3, so the last listed axis turns a vector
 * first), the BVH convention for every order. The translation is OFFSET with each component
 * that has a position channel replaced by that channel's value, for the root and every other
 * joint, wherever the position channels stand in the list: Blender's and assimp's reading
 * (docs/bvh.md, "Position channels"). out: joint_count entries.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, malformed skeleton). Allocates nothing (it keeps
 * the double placements of up to 128 joints on the stack, about 12 KB; joints past them are
 * placed down their chains, to the same numbers, in time proportional to their depth).
 */
sw_result sw_fk_frame(const sw_skeleton *skeleton, const double *frame, sw_joint_world *out);

/* The most frame x joint placements sw_fk_bvh computes at once: 2^24, 640 MiB of output
 * (800,000 frames of a 21-joint character, 1.9 hours at 120 fps). */
#define SW_FK_MAX_PLACEMENTS ((size_t)1 << 24)

/* World placements for all frames: *out gets frame_count x joint_count entries, frame-major,
 * allocated with malloc (free()). Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_LIMIT_EXCEEDED
 * (more than SW_FK_MAX_PLACEMENTS, refused before allocating), SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_fk_bvh(const sw_bvh *bvh, sw_joint_world **out);

/* ---------------------------------------------------------------------------------------
 * Gait cycles (offline/motion/cycle.c, known contacts in gait_contacts.c; see docs/cycles.md)
 *
 * A sample of the method is one gait cycle: the inclusive frame range from a right-foot
 * contact to the next one. sw_gait_find finds the contacts of a whole clip by forward
 * kinematics (Zeni et al. 2008: heel strike where the foot is furthest forward of the
 * pelvis along the walking direction, then refined to the frame where the foot stops
 * falling), for treadmill walks (root in place) and overground walks (root travels) alike;
 * sw_gait_representative picks the one cycle that stands for the clip (the medoid); and
 * sw_cycle_prepare turns that cycle's channels into continuous, heading-free numbers for
 * the statistics, returning what it removed. Where a capture comes with its gait events (a
 * FILE.contacts beside the clip), sw_gait_contacts_read reads them and they replace the
 * right foot's detection.
 * ------------------------------------------------------------------------------------- */

/* The right (right != 0) or left foot joint of a skeleton, found by its name among common
 * spellings, case-insensitively and ignoring a namespace prefix such as "mixamorig:":
 * RightFoot, rFoot, RFoot, R_Foot, Foot_R, foot.R, RightAnkle, Right_Ankle, R_Ankle,
 * Ankle_R, rAnkle (and the left ones with Left/l/L). Returns the joint index, or -1 when no
 * joint matches (or skeleton is NULL). Pure; allocates nothing. */
int sw_skeleton_find_foot(const sw_skeleton *skeleton, int right);

/* Options; NULL or a zeroed struct asks for the defaults. */
typedef struct sw_cycle_options {
    const char *right_foot; /* exact joint name; NULL: sw_skeleton_find_foot */
    const char *left_foot;  /* the same for the left foot */
    /* Where walking starts. 0 (the default): detected, leading frames that are not walking
     * (the CMU calibration T-pose) are skipped, see docs/cycles.md; N > 0: frames before N
     * are skipped; -1: nothing is skipped. */
    int first_frame;
    const char *name; /* the clip's name (its file) for messages; NULL: "<bvh>" */
    /* Known right-foot contacts (heel strikes), frame indices increasing, as a capture's gait
     * events give them (sw_gait_contacts_read reads the file the generator writes beside a
     * clip). When right_contact_count > 0 they are the right foot's contacts and nothing is
     * detected for it (the left foot still is); first_frame still applies to the left foot. */
    const int *right_contacts;
    int right_contact_count;
} sw_cycle_options;

/*
 * Reads the known right-foot contacts of a clip from `<clip_path>.contacts` when that file
 * exists (the format sw_gen_write_set and sw_gen_write_curves_set write: lines starting with
 * '#' are comments, every other line one 0-based frame index, increasing). A missing file is
 * not an error: *out_count is 0 and *out_frames NULL. Errors: SW_ERROR_INVALID_ARGUMENT (NULL),
 * SW_ERROR_IO, SW_ERROR_FILE_TOO_LARGE, SW_ERROR_BAD_NUMBER (a line that is not a frame index,
 * frames not increasing), SW_ERROR_OUT_OF_MEMORY; *err names the file and line. Allocates
 * *out_frames (free()).
 */
sw_result sw_gait_contacts_read(const char *clip_path, int **out_frames, int *out_count, sw_error *err);

/* The gait events of one clip. */
typedef struct sw_gait {
    int right_foot, left_foot; /* joint indices */
    int first_frame;           /* the first frame analysed (frames before it are not walking) */
    int contact_count;         /* right-foot contacts, >= 2 on success */
    int *contacts;             /* their frames, strictly increasing; cycle i = contacts[i]..contacts[i+1] */
    int left_contact_count;    /* left-foot contacts found the same way (may be 0) */
    int *left_contacts;
} sw_gait;

/*
 * Finds the right- and left-foot contacts of a clip (see docs/cycles.md for the method).
 * Inputs: bvh (frame_count >= 2), options (optional). Output: *out (free with sw_gait_free).
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a malformed skeleton, no foot joint found or no
 * joint of the given name, first_frame out of range, known contacts that are not increasing
 * frames of the clip); SW_ERROR_FRAME_MISMATCH when the clip holds no complete cycle ("p3_10.bvh: found 1 right-foot contact, a cycle needs 2");
 * SW_ERROR_OUT_OF_MEMORY. *err (optional) names the clip and says why.
 * Allocates out->contacts and out->left_contacts; thread-safe on distinct outputs.
 */
sw_result sw_gait_find(const sw_bvh *bvh, const sw_cycle_options *options, sw_gait *out,
                       sw_error *err);
void sw_gait_free(sw_gait *gait);

/*
 * Per-channel weights for comparing leg motion (the paper's DTW weights): 1 on the rotation
 * channels of the joints on the paths from the root down to either foot (root excluded) and
 * of every descendant of the feet (toes), 0 on every other channel. out_weights:
 * skeleton->channel_count values. Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a malformed
 * skeleton, a foot index that is not a joint below the root). Allocates nothing.
 */
sw_result sw_leg_weights(const sw_skeleton *skeleton, int right_foot, int left_foot,
                         double *out_weights);

/*
 * The cycle that represents a clip: the medoid, the cycle whose summed distance to the other
 * cycles is least, each cycle resampled to SW_CYCLE_RESAMPLE frames, the distance being the
 * weighted sum of squared angle differences (wrapped into (-180, 180]) over the channels. weights:
 * channel_count values, NULL for sw_leg_weights of the gait's feet. Ties go to the earlier
 * cycle (so a clip with two cycles gives cycle 0). *out_cycle: i, the cycle spanning
 * gait->contacts[i]..contacts[i+1]. Errors: SW_ERROR_INVALID_ARGUMENT (NULL, contacts
 * outside the clip), SW_ERROR_FRAME_MISMATCH (fewer than 2 contacts), SW_ERROR_OUT_OF_MEMORY.
 * Allocates only scratch memory.
 */
#define SW_CYCLE_RESAMPLE 64
sw_result sw_gait_representative(const sw_bvh *bvh, const sw_gait *gait, const double *weights,
                                 int *out_cycle, sw_error *err);

/* ---------------------------------------------------------------------------------------
 * Channel preparation (offline/motion/prepare.c)
 * ------------------------------------------------------------------------------------- */

/* Rotation matrix (row-major m[row][column], for column vectors) of Euler angles in degrees
 * (xyz_deg: the angles about X, Y, Z whatever the order), R = R_first * R_second * R_third
 * as in slopewalk.h, computed in double. Pure. */
void sw_euler_to_rotation(const double xyz_deg[3], sw_rotation_order order, double out_m[3][3]);

/*
 * Euler angles (degrees, about X, Y, Z) of a rotation matrix in any of the six orders, such
 * that sw_euler_to_rotation gives the matrix back (to rounding). Of the two angle sets (and
 * their 360-degree shifts) that give the same rotation, the one nearest to near_xyz_deg is
 * returned (NULL: the middle angle in [-90, 90], the others in (-180, 180]). At gimbal lock
 * (middle angle +-90, where only the sum or difference of the other two is defined) the third
 * angle is kept at near's value (0 without near) and the first absorbs the rest. m need only
 * be close to a rotation. Pure.
 */
void sw_rotation_to_euler(const double m[3][3], sw_rotation_order order, const double *near_xyz_deg,
                          double out_xyz_deg[3]);

/* Makes a channel of angles continuous in place: each value is shifted by a multiple of 360
 * into (previous - 180, previous + 180], the previous value already shifted (a value exactly
 * a half turn below the previous one moves up to +180). values[i * stride], count values.
 * The rule the runtime's binding applies too. Does nothing for NULL, count < 2 or stride < 1. */
void sw_angles_unwrap(double *values, int count, int stride);

/* What sw_cycle_prepare removed, so that synthesis can put it back. The heading frame is the
 * world turned about +Y by -heading_deg: the walking direction becomes +Z. */
typedef struct sw_cycle_travel {
    double heading_deg;   /* the walking direction, degrees about +Y from +Z toward +X */
    double velocity[3];   /* the root's mean velocity (net displacement / duration) in the
                             heading frame, units per second; [1] is 0 (height is kept) */
    double offset[3];     /* the constant then removed from the root's x and z; [1] is 0 */
    double ground_speed;  /* walking speed over the ground along +Z: the root's minus the
                             stance foot's (treadmill: the belt speed; overground: ~velocity[2]) */
    double duration_s;    /* (frame_count - 1) * frame_time */
    int treadmill;        /* 1 when the root did not travel and the heading came from the belt */
} sw_cycle_travel;

/*
 * Prepares one gait cycle (frames_in: frame_count x channel_count, frame-major, from a
 * right-foot contact to the next) for the statistics:
 * 1. heading: the walking direction is the root's net horizontal travel when it travels, else
 *    (treadmill) the opposite of the right stance foot's travel on the belt; the whole cycle is
 *    turned about the vertical so that it faces +Z: root positions rotated, the root's
 *    orientation pre-multiplied by the inverse yaw and decomposed again in its own order;
 * 2. travel: the mean velocity times time, then the mean x and z, are subtracted from the
 *    root's x and z, so the root oscillates about the origin; height and sway are kept;
 * 3. every rotation channel is unwrapped (sw_angles_unwrap) and shifted by a multiple of 360
 *    so that its mean lies in (r - 180, r + 180], r = reference[channel] (reference NULL: 0).
 * Exactly: x_out(f) = x'(f) - velocity[0] * f * frame_time - offset[0], the same for z, y_out =
 * y', where (x', y', z') is the input position turned by -heading_deg; a walk already facing
 * +Z on a treadmill (the generator's) has heading_deg ~ 1e-12 and passes through unchanged but
 * for those two subtractions.
 * The root must have one position and one rotation channel of each axis. options: the foot
 * names (for the treadmill heading); NULL for the defaults. frames_out may be frames_in.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, malformed skeleton, frame_count < 2, frame_time
 * <= 0, a root without the six channels, non-finite input). Allocates nothing; pure.
 */
sw_result sw_cycle_prepare(const sw_skeleton *skeleton, const double *frames_in, int frame_count,
                           double frame_time, const double *reference,
                           const sw_cycle_options *options, double *frames_out,
                           sw_cycle_travel *out_travel, sw_error *err);

/* ---------------------------------------------------------------------------------------
 * A character's level cycle from a BVH, for the runtime (offline/motion/level_cycle.c)
 * ------------------------------------------------------------------------------------- */

/* One prepared level cycle taken from a clip, in the clip's channel layout. */
typedef struct sw_level_cycle {
    int frame_count;      /* N: contact to contact, inclusive */
    int channel_count;    /* C: floats per frame */
    double frame_rate;    /* of the clip */
    float *values;        /* N x C floats, prepared (heading +Z, root travel removed): what
                             sw_walk_desc takes */
    sw_layout layout;     /* the clip's joints and channels (sw_skeleton_layout), for
                             sw_walk_desc.layout; points into layout_memory */
    void *layout_memory;  /* freed by sw_level_cycle_free */
    int first_frame;      /* where the cycle starts in the clip */
    int cycle_count;      /* complete cycles the clip holds */
    sw_cycle_travel travel; /* what preparation removed, to put the travel back */
} sw_level_cycle;

/* Finds the clip's cycles, takes the representative one (sw_gait_representative) and
 * prepares it (sw_cycle_prepare). root_scale multiplies the root's position channels first
 * (1 keeps them; for another character, the ratio of leg lengths). Errors: those of
 * sw_gait_find, sw_gait_representative and sw_cycle_prepare; SW_ERROR_OUT_OF_MEMORY.
 * Allocates out->values and the layout's block (sw_level_cycle_free). */
sw_result sw_level_cycle_from_bvh(const sw_bvh *bvh, const sw_cycle_options *options, double root_scale,
                                  sw_level_cycle *out, sw_error *err);
void sw_level_cycle_free(sw_level_cycle *cycle);

/* The runtime's binding desc for a level cycle: its values, channel count, frame count and
 * rate, its layout and its ground speed (travel.ground_speed); the allocator zeroed. Points
 * into the cycle, which must outlive the binding call. */
sw_walk_desc sw_level_cycle_walk_desc(const sw_level_cycle *cycle);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_MOTION_H */
