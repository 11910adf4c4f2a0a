/*
 * slopewalk/offline/bvh.h - skeletons, BVH data and the BVH reader and writer
 * (offline/io: skeleton.c, bvh_read.c, bvh_write.c; docs/bvh.md).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_BVH_H
#define SLOPEWALK_OFFLINE_BVH_H

#include <stddef.h>
#include <stdio.h>

#include "../slopewalk.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------
 * Skeletons and BVH data
 * ------------------------------------------------------------------------------------- */

/* Hard caps of the reader, checked before anything is allocated or multiplied. They are far
 * above any real capture (the CMU files: 43 joints, 132 channels, < 1000 frames). */
#define SW_BVH_MAX_FILE_SIZE ((size_t)1 << 30) /* 1 GiB of text */
#define SW_BVH_MAX_JOINTS 1024
#define SW_BVH_MAX_CHANNELS (SW_BVH_MAX_JOINTS * 6)
#define SW_BVH_MAX_FRAMES 10000000
#define SW_BVH_MAX_VALUES ((size_t)1 << 27) /* frames x channels: 1 GiB of doubles */
#define SW_NAME_MAX 64                         /* joint name length, including the NUL */

typedef enum sw_channel_type {
    SW_CHANNEL_XPOSITION = 0,
    SW_CHANNEL_YPOSITION,
    SW_CHANNEL_ZPOSITION,
    SW_CHANNEL_XROTATION,
    SW_CHANNEL_YROTATION,
    SW_CHANNEL_ZROTATION,
    SW_CHANNEL_TYPE_COUNT_
} sw_channel_type;

/* "Xposition" ... "Zrotation", as BVH spells them; "?" outside the enum. */
const char *sw_channel_type_name(sw_channel_type type);

/* One ROOT or JOINT. An End Site is not a joint: it is kept as its parent's end_site. */
typedef struct sw_joint {
    char name[SW_NAME_MAX];
    int parent;                    /* index of the parent joint, -1 for the root; parents come first */
    double offset[3];              /* OFFSET: the joint's position in its parent's frame */
    int channel_count;             /* 0..6 */
    sw_channel_type channels[6];   /* in the file's order */
    int first_channel;             /* index of this joint's first channel within a frame */
    int has_end_site;
    double end_site[3];            /* End Site OFFSET, when has_end_site */
} sw_joint;

/* A hierarchy. joints[0] is the root; there is exactly one root. */
typedef struct sw_skeleton {
    int joint_count;
    int channel_count;  /* the sum of the joints' channel counts */
    sw_joint *joints;
} sw_skeleton;

/* The whole content of a BVH file. */
typedef struct sw_bvh {
    sw_skeleton skeleton;
    int frame_count;
    double frame_time;  /* seconds per frame, > 0 */
    double *values;     /* frame_count x channel_count, frame-major: values[f * channel_count + c] */
} sw_bvh;

/* 1 when the skeleton is well formed: 1..SW_BVH_MAX_JOINTS joints, exactly one root at index 0,
 * parents before children, 0..6 valid channels per joint laid out in joint order and adding up
 * to channel_count; else 0. */
int sw_skeleton_valid(const sw_skeleton *skeleton);

/* Length of the leg from the root down to `foot`: the sum of the bone offsets' lengths (the
 * root's own offset and the foot's end site left out). The fit, synthesis and the demo scale
 * a character's root translation by ratios of these. 0 for a bad skeleton or joint. */
double sw_skeleton_leg_length(const sw_skeleton *skeleton, int foot);

/* model leg length / skeleton leg length (both to joint `foot`, the skeletons sharing the
 * model's topology): the factor that puts this character's root translation onto the model's
 * common character. 1 when either length is 0. */
double sw_root_scale_to_model(const sw_model *model, const sw_skeleton *skeleton, int foot);

/* Index of the joint with this exact name (case-sensitive), or -1. */
int sw_skeleton_find_joint(const sw_skeleton *skeleton, const char *name);

/* Rotation order of a joint's three rotation channels. Returns 0 when the joint does not have
 * exactly one channel of each rotation axis, 1 otherwise. */
int sw_joint_rotation_order(const sw_joint *joint, sw_rotation_order *out_order);

/* The skeleton's layout as the runtime checks it (sw_walk_desc.layout, sw_model_check_layout):
 * joint names, parents, channel counts and channel types. The arrays live in one block that
 * *out_memory receives (free() it; the layout points into it and into nothing else).
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a malformed skeleton), SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_skeleton_layout(const sw_skeleton *skeleton, sw_layout *out, void **out_memory);

/* Deep copy. Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_skeleton_copy(const sw_skeleton *src, sw_skeleton *out);
void sw_skeleton_free(sw_skeleton *skeleton);

/* Allocates a BVH with a copy of the skeleton and zeroed values for frame_count frames.
 * Errors: SW_ERROR_INVALID_ARGUMENT (counts out of the caps), SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_bvh_create(const sw_skeleton *skeleton, int frame_count, double frame_time, sw_bvh *out);
void sw_bvh_free(sw_bvh *bvh);

/* ---------------------------------------------------------------------------------------
 * BVH reader
 * ------------------------------------------------------------------------------------- */

/* Options; a zeroed struct (or NULL) asks for the defaults. */
typedef struct sw_bvh_read_options {
    /* Accept a file with fewer frame lines than `Frames:` declares (some files in the wild
     * are cut short) and keep the frames that are complete; frame_count then says how many.
     * Default 0: such a file is an SW_ERROR_FRAME_MISMATCH. */
    int allow_missing_frames;
    /* Cap on the input size in bytes; 0 means SW_BVH_MAX_FILE_SIZE. */
    size_t max_file_size;
} sw_bvh_read_options;

/*
 * Reads a BVH file. What it accepts: ROOT/JOINT/End Site hierarchies; OFFSET; CHANNELS with
 * 0 to 6 channels in any order, the order free per joint; `Frames:` and `Frame Time:`; tokens
 * separated by any white space; LF, CRLF and bare-CR line endings, mixed; numbers with
 * exponents (parsed exactly: every value equals what strtod gives for the same text);
 * keywords in any case; joint names with any printable characters but white space and
 * braces (`mixamorig:Hips`). One frame per line.
 * Outputs: *out on success (free with sw_bvh_free); *err (optional) on failure.
 * Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_IO, SW_ERROR_OUT_OF_MEMORY, SW_ERROR_FILE_TOO_LARGE,
 * SW_ERROR_LIMIT_EXCEEDED and the offline parse codes (slopewalk/offline/error.h), each with
 * file, line, column and a sentence in *err.
 */
sw_result sw_bvh_read_file(const char *path, const sw_bvh_read_options *options, sw_bvh *out,
                           sw_error *err);

/* The same from memory. data need not be NUL-terminated; name is used in error messages
 * (NULL: "<memory>"). */
sw_result sw_bvh_read_memory(const void *data, size_t size, const char *name,
                             const sw_bvh_read_options *options, sw_bvh *out, sw_error *err);

/* ---------------------------------------------------------------------------------------
 * BVH writer
 * ------------------------------------------------------------------------------------- */

/* Options; zeroed (or NULL) for the defaults. */
typedef struct sw_bvh_write_options {
    int significant_digits; /* digits of each value ("%.*g"); 0 means 9, at most 17 (exact) */
} sw_bvh_write_options;

/* Writes a standard BVH (tab-indented hierarchy, LF line endings, "Frame Time:" with full
 * precision) that Blender and other tools read. The reader reads it back to the same
 * hierarchy and to values equal to the significant digits written.
 * Errors: SW_ERROR_INVALID_ARGUMENT (a malformed skeleton or non-finite value), SW_ERROR_IO. */
sw_result sw_bvh_write_file(const sw_bvh *bvh, const char *path, const sw_bvh_write_options *options,
                            sw_error *err);
sw_result sw_bvh_write_stream(const sw_bvh *bvh, FILE *stream, const sw_bvh_write_options *options,
                              sw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_BVH_H */
