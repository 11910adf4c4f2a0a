/*
 * slopewalk_offline.h - the offline library: BVH reading and writing, forward kinematics and
 * the built-in walk generator (later: gait cycles, DTW, PCA, the fit and the model writer).
 * The `slopewalk` command-line tool is a thin layer over this header.
 *
 * Recipe:
 *
 *     sw_bvh bvh; sw_error err;
 *     if (sw_bvh_read_file("walk.bvh", NULL, &bvh, &err) != SW_OK)
 *         fprintf(stderr, "%s:%d:%d: %s\n", err.file, err.line, err.column, err.message);
 *     ... bvh.values[frame * bvh.skeleton.channel_count + channel] ...
 *     sw_bvh_free(&bvh);
 *
 * Conventions (besides those of slopewalk.h)
 * - Fallible calls return sw_result and, when the caller passes a non-NULL sw_error, fill it
 *   with the file, line, column and a sentence a person can act on.
 * - Thread-safety: no function here has hidden shared state; calls on different objects may
 *   run in parallel, calls that write the same object may not.
 * - Allocation: with malloc/free. Whatever a call allocates is released by the matching
 *   *_free call, which also accepts a zeroed or already freed object. On failure a call leaves
 *   its output zeroed and owns nothing.
 */
#ifndef SLOPEWALK_OFFLINE_H
#define SLOPEWALK_OFFLINE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "slopewalk.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------
 * Errors
 * ------------------------------------------------------------------------------------- */

#define SW_ERROR_FILE_MAX 256
#define SW_ERROR_MESSAGE_MAX 320

/* Where and why a call failed. line and column are 1-based; 0 when they do not apply. */
typedef struct sw_error {
    sw_result result;
    char file[SW_ERROR_FILE_MAX];       /* the file name as given (or the name for memory input) */
    int line;
    int column;
    char message[SW_ERROR_MESSAGE_MAX]; /* one sentence, no trailing newline */
} sw_error;

/* Writes "file:line:column: message" (line and column left out when 0) and a newline. */
void sw_error_print(const sw_error *err, FILE *stream);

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
 * Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_IO, SW_ERROR_OUT_OF_MEMORY and the parse codes
 * of sw_result, each with file, line, column and a sentence in *err.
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

/* ---------------------------------------------------------------------------------------
 * Forward kinematics (cglm, single precision)
 * ------------------------------------------------------------------------------------- */

/* A joint's placement in world space. */
typedef struct sw_joint_world {
    vec3 position;   /* world position of the joint */
    versor rotation; /* world orientation (the product of the local rotations from the root) */
    vec3 end_site;   /* world position of the End Site, when the joint has one; else = position */
} sw_joint_world;

/*
 * World placement of every joint for one frame. frame: channel_count values in the
 * skeleton's layout. A joint's local transform is a translation by OFFSET plus its position
 * channels, then its rotation channels applied in the listed order (R = R1 * R2 * R3, so the
 * last listed axis turns a vector first), which is the BVH convention for every order and for
 * 6-channel joints wherever their position channels stand. out: joint_count entries.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, malformed skeleton). Allocates nothing.
 */
sw_result sw_fk_frame(const sw_skeleton *skeleton, const double *frame, sw_joint_world *out);

/* The most frame x joint placements sw_fk_bvh computes at once: 2^24, 768 MiB of output
 * (800,000 frames of a 21-joint character, 1.9 hours at 120 fps). */
#define SW_FK_MAX_PLACEMENTS ((size_t)1 << 24)

/* World placements for all frames: *out gets frame_count x joint_count entries, frame-major,
 * allocated with malloc (free()). Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_LIMIT_EXCEEDED
 * (more than SW_FK_MAX_PLACEMENTS, refused before allocating), SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_fk_bvh(const sw_bvh *bvh, sw_joint_world **out);

/* ---------------------------------------------------------------------------------------
 * The built-in walk generator (synthetic treadmill walks; see docs/generator.md)
 * ------------------------------------------------------------------------------------- */

#define SW_GEN_MAX_PEOPLE 64
#define SW_GEN_MAX_SLOPES 32

/* The standard character: 21 joints, Z-X-Y Euler channels on every joint plus the root's
 * position (66 channels), Y up, walking toward +Z, zero angles = standing. Writes a skeleton
 * to free with sw_skeleton_free. Errors: SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_gen_standard_skeleton(sw_skeleton *out);

/* What to generate; a zeroed struct asks for the defaults given with each field. */
typedef struct sw_gen_desc {
    uint64_t seed;            /* 0 means 1; the output is a pure function of the desc */
    int people;               /* 0 means 6, at most SW_GEN_MAX_PEOPLE */
    int slope_count;          /* 0 means the default slopes 0, 5, 10, 15, 20 degrees */
    const double *slopes_deg; /* slope_count values in [-30, 30] degrees; uphill > 0 */
    double duration_s;        /* length of each walk; 0 means 20 s */
    double fps;               /* frames per second; 0 means 120 */
    int extra_people;         /* level walks of people NOT in the set, written as x<N>_0.bvh */
    int write_contacts;       /* also write the true right-foot contact frames beside each file */
} sw_gen_desc;

/* The true right-foot contacts of a generated walk: frame indices, increasing. */
typedef struct sw_gen_contacts {
    int count;
    int *frames; /* malloc'ed; free with sw_gen_contacts_free */
} sw_gen_contacts;
void sw_gen_contacts_free(sw_gen_contacts *contacts);

/*
 * Generates one treadmill walk of person `person` (0-based; people at or past desc->people
 * are the extra, out-of-set people) at `slope_deg`. out: the BVH (sw_bvh_free);
 * contacts (optional): the true right-foot contact frames.
 * Errors: SW_ERROR_INVALID_ARGUMENT (desc out of range), SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw_gen_walk(const sw_gen_desc *desc, int person, double slope_deg, sw_bvh *out,
                      sw_gen_contacts *contacts);

/*
 * Writes the whole set into directory out_dir (created if missing): p<N>_<slope>.bvh for
 * every person and slope, x<N>_0.bvh for the extra people, manifest.tsv (header
 * `subject<TAB>slope_deg<TAB>path`, paths relative to the manifest; extra people are listed
 * in a separate extra.tsv) and, when asked, <file>.contacts beside each file (one frame
 * index per line). progress (optional) gets one line per file.
 * Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_IO, SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw_gen_write_set(const sw_gen_desc *desc, const char *out_dir, FILE *progress, sw_error *err);

/* ---------------------------------------------------------------------------------------
 * Manifests: which file is which person at which parameter value
 * ------------------------------------------------------------------------------------- */

#define SW_MANIFEST_MAX_ROWS 100000
#define SW_MANIFEST_MAX_LINE 8192
#define SW_MANIFEST_MAX_SIZE ((size_t)64 << 20) /* bytes of text: 100000 rows of 670 bytes */

/* Memory: the file's text while it is read, then per row this struct (88 bytes), the resolved
 * path and 8 bytes of index; a row repeated is found by hashing, in constant time. */

/* One data row. path is resolved against the manifest's directory (absolute paths kept). */
typedef struct sw_manifest_row {
    char subject[SW_NAME_MAX];
    double value;   /* the parameter (slope in degrees by default) */
    char *path;     /* resolved path, malloc'ed with the manifest */
    int line;       /* 1-based line in the manifest, for messages */
} sw_manifest_row;

typedef struct sw_manifest {
    char parameter[SW_NAME_MAX]; /* the second column's header: "slope_deg", "mud_depth_cm", ... */
    int row_count;
    sw_manifest_row *rows;
} sw_manifest;

/*
 * Reads a manifest: tab-separated, a header line `subject<TAB>PARAMETER<TAB>path`, then one
 * row per file; `#` starts a comment line; empty lines are skipped; LF or CRLF. The parameter
 * is a finite number. A row that repeats a subject and value is an error.
 * Errors: SW_ERROR_IO, SW_ERROR_SYNTAX (columns), SW_ERROR_BAD_NUMBER, SW_ERROR_DUPLICATE_NAME,
 * SW_ERROR_LIMIT_EXCEEDED, SW_ERROR_EMPTY_INPUT (no rows), SW_ERROR_OUT_OF_MEMORY; *err names
 * the manifest and the line.
 */
sw_result sw_manifest_read(const char *path, sw_manifest *out, sw_error *err);
/* The same from memory (data need not be NUL-terminated). name (NULL: "<memory>") is used in
 * messages and as the manifest's path: relative paths are resolved against its directory.
 * Adds SW_ERROR_FILE_TOO_LARGE over SW_MANIFEST_MAX_SIZE bytes. */
sw_result sw_manifest_read_memory(const void *data, size_t size, const char *name, sw_manifest *out,
                                  sw_error *err);
void sw_manifest_free(sw_manifest *manifest);

/* ---------------------------------------------------------------------------------------
 * The model writer (docs/model-format.md; the runtime's sw_model_load_* reads it back)
 * ------------------------------------------------------------------------------------- */

/* One side of a fitted model, as the fit hands it to the writer. */
typedef struct sw_model_side_data {
    int side;                 /* 0 uphill (or the only side), 1 downhill */
    int component_count;      /* K, 1..SW_MODEL_MAX_COMPONENTS */
    const int *pca_index;     /* K */
    const double *r;          /* K, in [-1, 1] */
    const double *intercept;  /* K */
    const double *slope;      /* K */
    const double *components; /* K x M x C, frame-major */
    double cycle_intercept;   /* seconds at parameter 0, > 0 */
    double cycle_slope;       /* seconds per unit of the parameter */
} sw_model_side_data;

/* Everything a model file holds. Arrays are M x C frame-major unless said otherwise. */
typedef struct sw_model_data {
    const sw_skeleton *skeleton; /* names 1..63 printable characters without white space */
    int frame_count;             /* M */
    int people_count, sample_count;
    const char *parameter;       /* 1..63 printable characters without white space */
    double parameter_min, parameter_max;
    double reference_duration;   /* seconds, > 0 */
    double dtw_band;             /* (0, 1]: the DTW options the fit used, for the runtime's DTW */
    double dtw_slope_factor;     /* >= 1 */
    int dtw_max_run;             /* 0: from the slope factor; else the run limit */
    const double *reference;     /* M x C */
    const double *mean;          /* M x C */
    const double *weights;       /* C, >= 0, not all 0 */
    const double *ranges;        /* C x 2: min, max */
    int side_count;              /* 1 or 2 */
    sw_model_side_data sides[2];
} sw_model_data;

/* Serialises a model: *out_bytes (malloc'ed; free()) of *out_size bytes, deterministic (the same
 * data gives the same bytes). Errors: SW_ERROR_INVALID_ARGUMENT (anything the loader would
 * refuse: counts over the caps, non-finite values, bad names; *err says which),
 * SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_model_write_memory(const sw_model_data *data, unsigned char **out_bytes, size_t *out_size,
                                sw_error *err);
/* The same into a file. Adds SW_ERROR_IO. */
sw_result sw_model_write_file(const sw_model_data *data, const char *path, sw_error *err);

/* Checks model bytes exactly as the runtime's loader does; when they fail, *err gets the
 * loader's result and a sentence naming the section, the field and the value ("SKEL, joint 3
 * (RightUpLeg) parent: 7 is not an earlier joint"), which the runtime, returning a code alone,
 * cannot give. name (NULL: "<memory>") goes into err->file. Returns the loader's result: SW_OK
 * for bytes it loads. Allocates nothing. */
sw_result sw_model_check_memory(const void *data, size_t size, const char *name, sw_error *err);

/* The runtime's sw_model_load_file, with a message: on failure *err names the file and, for a
 * file the loader refuses, what sw_model_check_memory says. Errors: those of
 * sw_model_load_file. */
sw_result sw_model_read_file(const char *path, const sw_model_desc *desc, sw_model **out, sw_error *err);

/* Serialises and loads at once: the runtime model an engine would get from the file, for
 * tools and tests that fit and play in one process. desc as sw_model_load_memory's.
 * Errors: those of sw_model_write_memory and sw_model_load_memory (the latter in *err too). */
sw_result sw_model_from_data(const sw_model_data *data, const sw_model_desc *desc, sw_model **out, sw_error *err);

/* === gait cycles and channel preparation (cycle.c, prepare.c) === */

/* ---------------------------------------------------------------------------------------
 * Gait cycles (cycle.c; see docs/cycles.md)
 *
 * A sample of the method is one gait cycle: the inclusive frame range from a right-foot
 * contact to the next one. sw_gait_find finds the contacts of a whole clip by forward
 * kinematics (Zeni et al. 2008: heel strike where the foot is furthest forward of the
 * pelvis along the walking direction, then refined to the frame where the foot stops
 * falling), for treadmill walks (root in place) and overground walks (root travels) alike;
 * sw_gait_representative picks the one cycle that stands for the clip (the medoid); and
 * sw_cycle_prepare turns that cycle's channels into continuous, heading-free numbers for
 * the statistics, returning what it removed.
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
} sw_cycle_options;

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
 * joint of the given name, first_frame out of range); SW_ERROR_FRAME_MISMATCH when the clip
 * holds no complete cycle ("p3_10.bvh: found 1 right-foot contact, a cycle needs 2");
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
 * weighted sum of squared angle differences (wrapped to +-180) over the channels. weights:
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
 * Channel preparation (prepare.c)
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
 * so that it lies within 180 of the previous one. values[i * stride], count values. */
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
 *    so that its mean lies within 180 of reference[channel] (reference NULL: of 0).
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

/* === end gait cycles === */

/* === DTW (dtw.c) === */
/* ---------------------------------------------------------------------------------------
 * Time alignment (DTW) of one gait cycle onto a reference cycle (docs/dtw.md)
 *
 * A cycle is frames x channels doubles, frame-major (x[f * channels + c]), its channels
 * unwrapped onto the reference's branch so that plain differences are meaningful. A cycle of
 * N frames spans a right-foot contact c0 to the next one c1 INCLUSIVE (N = c1 - c0 + 1): its
 * last frame is the closing contact, roughly the first pose again, and the cycle lasts N - 1
 * frame intervals. The alignment pins these ends: reference frame 0 is sample frame 0 and
 * reference frame M-1 is sample frame N-1. Drop the closing frame when cycles are chained.
 *
 * All functions here are pure: no hidden state, safe to call from any number of threads on
 * different outputs. Only sw_dtw_align allocates (see there).
 * ------------------------------------------------------------------------------------- */

/* Hard caps, checked before any size is multiplied. */
#define SW_DTW_MAX_FRAMES 100000                 /* frames of either cycle */
#define SW_DTW_MAX_CHANNELS SW_BVH_MAX_CHANNELS
#define SW_DTW_MAX_CELLS ((size_t)1 << 26)       /* ref_frames x sample_frames */

/* How the aligned sample is formed from the path. */
typedef enum sw_dtw_merge {
    /* Default: aligned(m) = the sample at time tau(m), linearly interpolated between its two
     * neighbouring frames. One rule for both kinds of non-diagonal step; the aligned data and
     * the time map describe the same curve, so undoing the warp gives the sample back up to
     * interpolation error. */
    SW_DTW_MERGE_DEFAULT = 0,
    SW_DTW_MERGE_INTERPOLATE = SW_DTW_MERGE_DEFAULT,
    /* METHOD.md literally: a reference frame matched to several sample frames gets their mean;
     * reference frames that share one sample frame get it interpolated at tau(m) as above. */
    SW_DTW_MERGE_AVERAGE
} sw_dtw_merge;

/* Options; NULL or a zeroed struct asks for the defaults. */
typedef struct sw_dtw_options {
    /* Sakoe-Chiba band: cell (m, n) is admissible when |n/(N-1) - m/(M-1)| <= band, the band
     * widened by one frame of the coarser cycle so a lattice path always fits along the
     * diagonal. 0 means 0.2 (a fifth of the cycle); >= 1 means no band. */
    double band;
    /* Local slope limit: along the path the number of sample frames per reference frame
     * stays within [rho / f, rho * f] of the mean rho = (N-1)/(M-1), rounded outward to the
     * lattice. Realised as the longest runs of steps that advance one cycle only:
     * sample runs <= ceil(f * rho) - 1, reference runs <= ceil(f / rho) - 1.
     * 0 means 2; otherwise >= 1. Ignored when max_run is set. */
    double slope_factor;
    /* > 0: the longest run of consecutive steps that advance one cycle only, the same for
     * both cycles (the classic symmetric pattern; 1 = Sakoe-Chiba P = 1). 0: from slope_factor. */
    int max_run;
    sw_dtw_merge merge;
} sw_dtw_options;

/* One alignment. Everything is allocated by sw_dtw_align and released by sw_dtw_result_free. */
typedef struct sw_dtw_result {
    int ref_frames;    /* M */
    int sample_frames; /* N */
    int channels;
    /* M x channels, frame-major: the sample on the reference's timing, all channels (also
     * those of weight 0). */
    double *aligned;
    /* M values: tau(m), the sample time in sample frames (0..N-1) that reference frame m
     * stands for; strictly increasing, tau(0) = 0, tau(M-1) = N-1. The "gradual time
     * transformation function": sw_time_map_eval / sw_time_map_invert read it, and it undoes
     * the warp (sample time t shows the aligned cycle at reference time tau^-1(t)). */
    double *time_map;
    /* Sum of w-weighted squared distances along the path, each diagonal step counted twice
     * (symmetric pattern), divided by M + N - 1, the total step weight of EVERY admissible
     * path: a weighted mean pose distance, 0 for identical cycles, comparable across lengths. */
    double cost;
    int path_length;   /* number of cells, M + N - 1 at most, max(M, N) at least */
    int *path;         /* path_length pairs (m, n): path[2k] = m, path[2k+1] = n; from (0, 0)
                        * to (M-1, N-1), each step advancing m, n or both by one */
} sw_dtw_result;

/*
 * Aligns `sample` (sample_frames x channels) onto `ref` (ref_frames x channels) by dynamic
 * time warping: pose distance d(m, n) = sum_i weights[i] * (ref_i(m) - sample_i(n))^2,
 * minimum-cost monotone path from (0, 0) to (M-1, N-1) inside the band and under the run
 * limits of *options (NULL: defaults), symmetric step weights (see cost).
 * Inputs: frames in [2, SW_DTW_MAX_FRAMES], ref_frames x sample_frames <= SW_DTW_MAX_CELLS,
 * channels in [1, SW_DTW_MAX_CHANNELS]; weights: `channels` finite values >= 0, not all 0;
 * all data finite (every channel, weighted or not). ref and sample are only read.
 * Outputs: *out (overwritten, not freed: free an earlier result first); *err (optional).
 * Errors: SW_ERROR_INVALID_ARGUMENT (any of the above, bad options, or no admissible path
 * for the band and run limits, with the limits named in *err), SW_ERROR_OUT_OF_MEMORY.
 * On failure *out is zeroed.
 * Allocation: one work block of about 12 bytes per cell (freed before returning) and the
 * three arrays of *out. Time O(M N (runs + weighted channels)) within the band.
 */
sw_result sw_dtw_align(const double *ref, int ref_frames, const double *sample, int sample_frames,
                       int channels, const double *weights, const sw_dtw_options *options,
                       sw_dtw_result *out, sw_error *err);

/* Frees what sw_dtw_align allocated and zeroes *r. NULL, zeroed and freed results are fine. */
void sw_dtw_result_free(sw_dtw_result *r);

/* tau(m) at a fractional reference time m: piecewise linear between the frames, m clamped to
 * [0, ref_frames - 1]. Returns NaN for a NULL map, ref_frames < 1 or a NaN m. Allocates
 * nothing. */
double sw_time_map_eval(const double *time_map, int ref_frames, double m);

/* The exact inverse of sw_time_map_eval on a strictly increasing map: the reference time m
 * with tau(m) = t, t clamped to [tau(0), tau(ref_frames - 1)]; binary search, O(log M).
 * Returns NaN for a NULL map, ref_frames < 1 or a NaN t. Allocates nothing. */
double sw_time_map_invert(const double *time_map, int ref_frames, double t);

/* Uniform resampling of a cycle (frames x channels) to out_frames x channels by linear
 * interpolation; both ends are kept exactly (out frame j is input time j (frames-1) /
 * (out_frames-1)), so a level cycle of N frames becomes an M-frame reference over the same
 * contact-to-contact span. out must not overlap cycle. Values are interpolated as given.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, frames or out_frames outside
 * [2, SW_DTW_MAX_FRAMES], channels outside [1, SW_DTW_MAX_CHANNELS]). Allocates nothing. */
sw_result sw_resample_cycle(const double *cycle, int frames, int channels, int out_frames,
                            double *out);
/* === end DTW === */

/* === PCA (pca.c) === */
/* ---------------------------------------------------------------------------------------
 * Symmetric eigenproblems and PCA (double precision; see docs/pca.md)
 * ------------------------------------------------------------------------------------- */

#define SW_EIGEN_MAX_N 4096                  /* largest matrix sw_sym_eigen accepts */
#define SW_PCA_MAX_VALUES ((size_t)1 << 27)  /* rows x cols cap of sw_pca_fit: 1 GiB of doubles */
#define SW_PCA_DEFAULT_COMPONENTS 8          /* what max_components = 0 asks for (the paper's 8) */
#define SW_PCA_RANK_TOLERANCE 1e-10          /* eigenvalues <= this x the largest are dropped */

/*
 * All eigenvalues and eigenvectors of a real symmetric matrix (Householder tridiagonalisation,
 * then implicit QL with Wilkinson shifts; no LAPACK).
 * Inputs: n in 1..SW_EIGEN_MAX_N; a: n x n row-major, finite and symmetric to within 1e-10 of
 * its largest entry (the two triangles are averaged).
 * Outputs: out_values[n], the eigenvalues in descending order (ties keep the solver's order);
 * out_vectors[n x n], row-major, ROW k the unit eigenvector of out_values[k]; the rows are
 * orthonormal and each row's entry of largest magnitude (the first such) is positive, so the
 * output is unique for distinct eigenvalues. Neither output may overlap a. On failure both
 * outputs are zeroed (when n is in range).
 * Accuracy: eigenvalues to about 1e-15 x max|eigenvalue| absolute; an eigenvector to about
 * 1e-15 x max|eigenvalue| / (gap to the nearest other eigenvalue).
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, n < 1, a non-finite or non-symmetric entry, or no
 * convergence within 60 iterations per eigenvalue, which finite input does not reach in
 * practice), SW_ERROR_LIMIT_EXCEEDED (n over the cap), SW_ERROR_OUT_OF_MEMORY.
 * Deterministic (same input, bit-identical output); thread-safe; allocates n doubles of
 * workspace and frees them.
 */
sw_result sw_sym_eigen(int n, const double *a, double *out_values, double *out_vectors, sw_error *err);

/* A principal component analysis of rows x cols data (rows = samples). */
typedef struct sw_pca {
    int rows, cols;          /* of the data it was fitted on */
    int component_count;     /* components kept: <= max_components, rows - 1 and cols; fewer
                                when the data have lower rank (0 for constant data) */
    double *mean;            /* cols: the column means subtracted before the analysis */
    double *components;      /* component_count x cols, row-major: unit length, mutually
                                orthogonal, each one's entry of largest magnitude positive */
    double *variances;       /* component_count, descending: the variance of the data along
                                each component, i.e. the covariance eigenvalue, divisor rows - 1 */
    double total_variance;   /* sum of every column's variance (divisor rows - 1): the trace of
                                the covariance, whether or not all components are kept */
    double *scores;          /* rows x component_count, row-major: each data row projected,
                                bit-identical to sw_pca_project of that row */
} sw_pca;

/*
 * Fits a PCA. data: rows x cols, row-major, finite (rows in 2.., cols in 1.., rows x cols at
 * most SW_PCA_MAX_VALUES, min(rows, cols) at most SW_EIGEN_MAX_N). max_components: 0 asks for
 * SW_PCA_DEFAULT_COMPONENTS; the count is clamped to rows - 1 (centring removes one degree of
 * freedom) and cols, then components whose eigenvalue is <= SW_PCA_RANK_TOLERANCE x the
 * largest are dropped, and component_count says how many remain.
 * Method: the eigenproblem of the smaller of the Gram matrix X X^T (rows <= cols: the usual
 * case, e.g. 30 x 4224, which never forms a cols x cols matrix) and X^T X, X the centred data.
 * Outputs: *out (free with sw_pca_free); zeroed on failure.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a count out of range, a non-finite value or values
 * whose squares overflow), SW_ERROR_LIMIT_EXCEEDED (over the caps), SW_ERROR_OUT_OF_MEMORY.
 * Deterministic; thread-safe; allocates the result plus a rows x cols copy and a
 * min(rows, cols)^2 matrix of workspace (freed before returning).
 */
sw_result sw_pca_fit(const double *data, int rows, int cols, int max_components, sw_pca *out,
                     sw_error *err);

/* Releases what sw_pca_fit allocated and zeroes *pca; accepts NULL, a zeroed or freed PCA. */
void sw_pca_free(sw_pca *pca);

/* out_scores[k] = (row - mean) . components[k] for the component_count components. row: cols
 * values. Does nothing when an argument is NULL. Allocates nothing; thread-safe against a
 * shared PCA. */
void sw_pca_project(const sw_pca *pca, const double *row, double *out_scores);

/* out_row = mean + sum_k scores[k] components[k]: cols values from component_count scores.
 * Does nothing when an argument is NULL. Allocates nothing; thread-safe against a shared PCA. */
void sw_pca_reconstruct(const sw_pca *pca, const double *scores, double *out_row);

/* The cumulative contribution of the first `count` components: their variance over
 * total_variance, in [0, 1] (count clamped to 0..component_count; 0 when total_variance is 0
 * or pca is NULL). The report's Fig. 7 plots this for count = 1, 2, ... */
double sw_pca_cumulative_ratio(const sw_pca *pca, int count);
/* === end PCA === */

/* ---------------------------------------------------------------------------------------
 * The fit (fit.c): manifest -> cycles -> DTW -> PCA -> slope components -> model
 * ------------------------------------------------------------------------------------- */

#define SW_FIT_DEFAULT_FRAMES 40      /* M: see docs/fit.md for why 40 */
#define SW_FIT_DEFAULT_MIN_CORR 0.7   /* the paper's threshold on |r| */
#define SW_FIT_MAX_SIDE_VALUES 256

/* Options; a zeroed struct asks for the defaults. */
typedef struct sw_fit_options {
    const char *skeleton_path; /* the common character; NULL: the manifest's first file */
    const char *right_foot;    /* foot joint names; NULL: found by name */
    const char *left_foot;
    const char *weights;       /* DTW weights "JOINT=W,JOINT=W" on those joints' rotation
                                  channels (others 0); NULL: the legs (sw_leg_weights) */
    int frames;                /* M, frames of the time-aligned cycle; 0: SW_FIT_DEFAULT_FRAMES */
    int components;            /* PCA components kept; 0: SW_PCA_DEFAULT_COMPONENTS */
    double min_corr;           /* |r| threshold; 0: SW_FIT_DEFAULT_MIN_CORR */
    double dtw_band;           /* 0: the DTW default; the values used are stored in the model */
    double dtw_slope_factor;   /* 0: the DTW default */
    int dtw_max_run;           /* 0: from the slope factor */
    FILE *progress;            /* one line per step and file; NULL: silent */
} sw_fit_options;

/* One sample: the cycle that represents one clip. */
typedef struct sw_fit_sample {
    int person;                /* index into sw_fit.people */
    double value;              /* the parameter */
    const char *path;          /* the clip (points into the manifest) */
    int cycle_count;           /* complete cycles found in the clip */
    int first_frame, last_frame; /* the chosen cycle: contact to contact, inclusive */
    double duration;           /* seconds */
    sw_cycle_travel travel;    /* what preparation removed */
    double dtw_cost;
} sw_fit_sample;

/* The fit of one side: uphill (values >= 0) or downhill (values <= 0). */
typedef struct sw_fit_side {
    int side;                   /* 0 uphill (or the only side), 1 downhill */
    int value_count;            /* distinct parameter values on this side, ascending */
    double values[SW_FIT_MAX_SIDE_VALUES];
    double *average_scores;     /* value_count x pca.component_count: scores averaged over people */
    double *r;                  /* pca.component_count: Pearson's r of those against the values */
    double *intercept, *slope;  /* pca.component_count: least-squares lines of the averages */
    int selected_count;         /* components with |r| >= min_corr */
    int *selected;              /* their indices, ascending */
    /* The selected components packed for the model: selected_count x (M x C), and their r,
     * intercepts and slopes. */
    double *selected_components, *selected_r, *selected_intercept, *selected_slope;
    double cycle_intercept, cycle_slope, cycle_r; /* cycle duration (s) against the parameter */
} sw_fit_side;

typedef struct sw_fit {
    sw_manifest manifest;
    char parameter[SW_NAME_MAX];
    int person_count;
    char (*people)[SW_NAME_MAX];
    int sample_count;
    sw_fit_sample *samples;
    sw_skeleton skeleton;       /* the common character */
    int frames, channels;       /* M, C */
    int reference_sample;       /* the level walk the others are aligned to */
    double *reference;          /* M x C */
    double *weights;            /* C */
    double *aligned;            /* sample_count x (M x C): the PCA's data */
    double *time_maps;          /* sample_count x M */
    double *ranges;             /* C x 2 */
    sw_pca pca;
    double min_corr;
    sw_dtw_options dtw;         /* as used, defaults resolved */
    int side_count;
    sw_fit_side sides[2];
    double parameter_min, parameter_max;
} sw_fit;

/*
 * Runs the whole fit on a manifest (see docs/fit.md for every step).
 * Errors, each with the file and the reason in *err: those of sw_manifest_read and
 * sw_bvh_read_file; SW_ERROR_INVALID_ARGUMENT for fewer than 2 people or 2 parameter values,
 * a person without a level (0) walk, skeletons that differ (the first joint whose name, parent
 * or channel layout differs is named), bad options, or no component with |r| >= min_corr (the
 * best r is given); SW_ERROR_FRAME_MISMATCH for a clip without a complete cycle;
 * SW_ERROR_OUT_OF_MEMORY. Allocates *out (sw_fit_free).
 */
sw_result sw_fit_run(const char *manifest_path, const sw_fit_options *options, sw_fit *out, sw_error *err);
void sw_fit_free(sw_fit *fit);

/* The model file's content as views into a fit (valid while the fit lives). */
void sw_fit_model_data(const sw_fit *fit, sw_model_data *out);

/* Writes the fit's report into dir (created if missing): report.json (eigenvalues, cumulative
 * contribution, r per component, selection, lines, cycle durations, every sample's scores),
 * one SVG per figure of the paper (Fig. 6, 7, 8, 9, 10, 14) and index.html showing them.
 * Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_IO, SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_report_write(const sw_fit *fit, const char *dir, sw_error *err);



/* ---------------------------------------------------------------------------------------
 * A character's level cycle from a BVH, for the runtime (level_cycle.c)
 * ------------------------------------------------------------------------------------- */

/* One prepared level cycle taken from a clip, in the clip's channel layout. */
typedef struct sw_level_cycle {
    int frame_count;      /* N: contact to contact, inclusive */
    double frame_rate;    /* of the clip */
    float *values;        /* N x C floats, prepared (heading +Z, root travel removed): what
                             sw_walk_desc / sw_character_desc take */
    int first_frame;      /* where the cycle starts in the clip */
    int cycle_count;      /* complete cycles the clip holds */
    sw_cycle_travel travel; /* what preparation removed, to put the travel back */
} sw_level_cycle;

/* Finds the clip's cycles, takes the representative one (sw_gait_representative) and
 * prepares it (sw_cycle_prepare). root_scale multiplies the root's position channels first
 * (1 keeps them; for another character, the ratio of leg lengths). Errors: those of
 * sw_gait_find, sw_gait_representative and sw_cycle_prepare; SW_ERROR_OUT_OF_MEMORY.
 * Allocates out->values (sw_level_cycle_free). */
sw_result sw_level_cycle_from_bvh(const sw_bvh *bvh, const sw_cycle_options *options, double root_scale,
                                  sw_level_cycle *out, sw_error *err);
void sw_level_cycle_free(sw_level_cycle *cycle);


/* ---------------------------------------------------------------------------------------
 * Synthesis (synth.c): a level walk to a slope walk, through the runtime
 * ------------------------------------------------------------------------------------- */

typedef struct sw_synth_options {
    double slope;           /* the target value of the model's parameter */
    int cycles;             /* looped cycles to write; 0: 4 */
    double extrapolation;   /* as sw_character_desc.extrapolation; 0: 1.5 */
    int limits;             /* as sw_character_desc.limits */
    const char *right_foot, *left_foot; /* foot joint names; NULL: found by name */
    const char *name;       /* the input's name for messages */
} sw_synth_options;

typedef struct sw_synth_result {
    double slope_used;      /* after the runtime's policy: equal to the request unless clamped */
    int clamped;
    double own_duration;    /* the input's level cycle, seconds */
    double cycle_duration;  /* T(slope) */
    int frames;
} sw_synth_result;

/*
 * Takes a person's level walk (in the model's layout: same joints, parents and channels; bone
 * lengths may differ, the root's translation is scaled by the ratio of leg lengths), finds and
 * prepares its cycle, binds it with the runtime (sw_character_create: DTW to the model's
 * reference), and plays `cycles` cycles at `slope` through sw_character_update/pose at the
 * input's frame rate, the root travelling continuously along the input's heading (the stride
 * kept, so the ground speed falls as the cycle lengthens). out: a BVH on the input's skeleton.
 * At slope 0 the frames are the input cycle's own frames.
 * Errors: SW_ERROR_INVALID_ARGUMENT (a skeleton that differs from the model's, options out of
 * range), those of sw_level_cycle_from_bvh and sw_character_create, SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw_synth(const sw_model *model, const sw_bvh *level, const sw_synth_options *options, sw_bvh *out,
                   sw_synth_result *result, sw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_H */
