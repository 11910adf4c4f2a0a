/*
 * slopewalk.h - the runtime library (libslopewalk) that engines link.
 *
 * slopewalk changes a character's level walk into a walk on a slope, every frame, from the
 * terrain's slope, with a model fitted offline from motion capture (see docs/ and
 * slopewalk_offline.h for the tool side).
 *
 * Recipe:
 *
 *     sw_model *model;     sw_model_load_file("walk.swm", NULL, &model);
 *     sw_walk_desc wd = {0};  wd.cycle = cycle; wd.channel_count = C; wd.frame_count = N;
 *                          wd.frame_rate = 120.0f;
 *     sw_walk *walk;       sw_walk_create(model, &wd, &walk);       (once per clip; shareable)
 *     sw_character_desc cd = {0};  cd.walk = walk;
 *     sw_character *ch;    sw_character_create(model, &cd, &ch);    (once per instance)
 *     every frame:         sw_character_update(ch, dt, slope_deg);
 *                          sw_character_pose(ch, channels, C);       (or _pose_quat, _pose_additive)
 *     at the end:          sw_character_destroy(ch); sw_walk_destroy(walk); sw_model_destroy(model);
 *
 * Conventions (docs/runtime.md states the ABI rules in full)
 * - Every fallible call returns sw_result (SW_OK = 0) and writes its outputs through the last
 *   pointer arguments. There is no global error state.
 * - Angles are degrees, as in BVH files. Lengths are whatever the data uses (the CMU files and
 *   the built-in generator use centimetres).
 * - Quaternions are 4 floats in the order x, y, z, w (w the scalar part), Hamilton's product,
 *   acting on column vectors; positions are 3 floats x, y, z. Every array the library reads or
 *   writes needs only the alignment of its element type (4 bytes for float): no 16-byte
 *   alignment is ever assumed.
 * - Output buffers come with their capacity in elements (floats); a buffer that is too small
 *   gives SW_ERROR_BUFFER_TOO_SMALL and is left untouched.
 * - Structs the caller fills (descs, the job, the layout) begin with `uint32_t size`: 0 or
 *   sizeof(the struct). Zero fields mean defaults, so a zeroed struct asks for the defaults.
 * - Thread-safety: no hidden shared state, no locks. A loaded model and a bound walk are
 *   read-only: any number of threads may use them at once. A character is used by one thread
 *   at a time (its read-only calls, the poses and the state, may run in parallel).
 * - Allocation: only sw_model_load_*, sw_walk_create and sw_character_create allocate, each
 *   through the allocator in its desc: one block for the object, plus one temporary block that
 *   is freed before the call returns (the file buffer of sw_model_load_file, the alignment's
 *   scratch of a binding). sw_walk_memory_size and sw_character_memory_size give both sizes.
 *   Nothing allocates per frame.
 *
 * Dependencies: libc and libm; never the offline library. The header includes only
 * <stddef.h> and <stdint.h>.
 */
#ifndef SLOPEWALK_H
#define SLOPEWALK_H

#include <stddef.h>
#include <stdint.h>

/* SW_API marks the library's exported functions. Building the shared library defines
 * SW_BUILD_SHARED; users of the static library on Windows define SW_STATIC (the CMake target
 * slopewalk::slopewalk_static does it for them); an engine may define SW_API itself. */
#ifndef SW_API
#if defined(_WIN32) || defined(__CYGWIN__)
#if defined(SW_BUILD_SHARED)
#define SW_API __declspec(dllexport)
#elif defined(SW_STATIC)
#define SW_API
#else
#define SW_API __declspec(dllimport)
#endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#define SW_API __attribute__((visibility("default")))
#else
#define SW_API
#endif
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* The version of this header. While the major version is 0, every minor version may change
 * the ABI and gets its own shared-library name (libslopewalk.so.0.2). */
#define SW_VERSION_MAJOR 0
#define SW_VERSION_MINOR 2
#define SW_VERSION_PATCH 0
#define SW_VERSION (SW_VERSION_MAJOR * 10000 + SW_VERSION_MINOR * 100 + SW_VERSION_PATCH)

/* The library's version as a number, MAJOR * 10000 + MINOR * 100 + PATCH: compare it with
 * SW_VERSION to tell the library an engine runs against from the header it was built with. */
SW_API int sw_version(void);

/* The library's version as "MAJOR.MINOR.PATCH"; a static string. */
SW_API const char *sw_version_string(void);

/*
 * Result of every fallible call. The values are stable: codes are only ever appended, never
 * renumbered. Values 5 to 13 belong to the offline library (its BVH and manifest parsers'
 * codes, SW_ERROR_EMPTY_INPUT to SW_ERROR_DUPLICATE_NAME in slopewalk_offline.h); the runtime
 * never returns them, and sw_result_string names them too.
 */
typedef enum sw_result {
    SW_OK = 0,
    SW_ERROR_INVALID_ARGUMENT = 1,   /* a NULL pointer, a bad count or option passed by the caller */
    SW_ERROR_OUT_OF_MEMORY = 2,      /* an allocation failed */
    SW_ERROR_IO = 3,                 /* a file could not be opened, read or written */
    SW_ERROR_FILE_TOO_LARGE = 4,     /* the input is larger than the reader's hard cap */
    SW_ERROR_LIMIT_EXCEEDED = 14,    /* a count over a hard cap (joints, channels, frames, name length) */
    SW_ERROR_TRUNCATED = 15,         /* a model file shorter than its header says */
    SW_ERROR_BAD_MAGIC = 16,         /* not a slopewalk model file */
    SW_ERROR_VERSION_TOO_OLD = 17,   /* a model format version older than any this library reads */
    SW_ERROR_VERSION_TOO_NEW = 18,   /* a model format version newer than this library */
    SW_ERROR_BAD_HEADER = 19,        /* a header field out of range, or bytes after the payload */
    SW_ERROR_CHECKSUM_MISMATCH = 20, /* the payload's CRC-32 differs from the header's */
    SW_ERROR_BAD_SECTION = 21,       /* a section outside the payload, repeated, or of the wrong size */
    SW_ERROR_MISSING_SECTION = 22,   /* a required section is absent */
    SW_ERROR_NON_FINITE = 23,        /* a NaN or infinite number where a finite one is required */
    SW_ERROR_INDEX_OUT_OF_RANGE = 24, /* an index (parent, channel type, side) out of its range */
    SW_ERROR_LAYOUT_MISMATCH = 25,   /* a cycle whose channel layout is not the model's (sw_model_check_layout names the difference) */
    SW_ERROR_BUFFER_TOO_SMALL = 26,  /* an output buffer's capacity is below what the call writes */
    SW_ERROR_GAIT_EVENTS = 27,       /* a cycle's gait events are missing, out of walking order or too close */
    SW_RESULT_FORCE_U32 = 0x7FFFFFFF /* not a result: keeps the enum 32 bits wide on every compiler */
} sw_result;

/* A short English name for a result ("SW_ERROR_LAYOUT_MISMATCH: ..."), the offline library's
 * codes included; "SW_ERROR_UNKNOWN: ..." for any other value. Never NULL; a static string. */
SW_API const char *sw_result_string(sw_result result);

/* ---------------------------------------------------------------------------------------
 * Rotations
 * ------------------------------------------------------------------------------------- */

/*
 * Euler rotation orders, named by the order in which the axes' channels are listed in a BVH
 * file. Order "ZXY" (channels Zrotation Xrotation Yrotation) means the local rotation matrix is
 * R = Rz * Rx * Ry, applied to column vectors: Y is applied to a vector first, Z last. This is
 * the BVH convention that Blender, MotionBuilder and the CMU conversions follow.
 */
typedef enum sw_rotation_order {
    SW_ORDER_XYZ = 0,
    SW_ORDER_XZY,
    SW_ORDER_YXZ,
    SW_ORDER_YZX,
    SW_ORDER_ZXY,
    SW_ORDER_ZYX,
    SW_ORDER_COUNT_,                        /* not an order: the number of orders (fixed at 6) */
    SW_ORDER_FORCE_U32 = 0x7FFFFFFF
} sw_rotation_order;

/* The three axis indices (0 = X, 1 = Y, 2 = Z) of an order, first listed first.
 * Errors: SW_ERROR_INVALID_ARGUMENT (an order outside the enum, or out_axes NULL; nothing is
 * written). */
SW_API sw_result sw_rotation_order_axes(sw_rotation_order order, int out_axes[3]);

/* The three-letter name of an order ("ZXY"), or "?" for a value outside the enum. */
SW_API const char *sw_rotation_order_name(sw_rotation_order order);

/*
 * Unit quaternion (x, y, z, w) of an Euler rotation.
 * xyz_deg: the angles about X, Y and Z in degrees, whatever the order; order: as above.
 * Non-finite angles give the identity rotation (the runtime never emits a non-finite value).
 * An order outside the enum is treated as SW_ORDER_ZXY. out needs float alignment only.
 */
SW_API void sw_euler_to_quat(const float xyz_deg[3], sw_rotation_order order, float out[4]);

/* The same rotation as a 3x3 matrix for column vectors, column-major: out[column][row]. */
SW_API void sw_euler_to_mat3(const float xyz_deg[3], sw_rotation_order order, float out[3][3]);

/* ---------------------------------------------------------------------------------------
 * Allocation
 * ------------------------------------------------------------------------------------- */

/* An optional allocator; a zeroed struct means malloc and free. alloc must return memory
 * aligned for any type (as malloc does) or NULL. Both functions are called only from the
 * create, load and destroy calls, on the thread that makes them. This struct never grows. */
typedef struct sw_allocator {
    void *(*alloc)(size_t size, void *user);
    void (*free)(void *ptr, void *user);
    void *user;
} sw_allocator;

/* ---------------------------------------------------------------------------------------
 * Models (docs/model-format.md)
 * ------------------------------------------------------------------------------------- */

/* Hard caps the loader checks before it multiplies anything. */
#define SW_MODEL_MAX_CHANNELS 6144
#define SW_MODEL_MAX_FRAMES 1024
#define SW_MODEL_MAX_JOINTS 1024
#define SW_MODEL_MAX_COMPONENTS 64
#define SW_MODEL_MAX_SECTIONS 64
#define SW_MODEL_MAX_SIZE ((size_t)1 << 30)
#define SW_MODEL_FORMAT_VERSION 2

/* A fitted model: one allocation, read-only after load, shareable by any number of threads. */
typedef struct sw_model sw_model;

typedef struct sw_model_desc {
    uint32_t size;          /* 0 or sizeof(sw_model_desc) */
    sw_allocator allocator; /* zeroed: malloc/free */
} sw_model_desc;

/*
 * Loads a model from memory. The bytes are untrusted: everything is validated before use (see
 * docs/model-format.md for the order) and nothing is read outside [data, data + size). The
 * model copies what it keeps; data may be freed after the call.
 * desc: optional (NULL: malloc/free). out: the model, or NULL on failure.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a desc size this library does not know, half an
 * allocator), SW_ERROR_OUT_OF_MEMORY, SW_ERROR_FILE_TOO_LARGE, SW_ERROR_TRUNCATED,
 * SW_ERROR_BAD_MAGIC, SW_ERROR_VERSION_TOO_OLD, SW_ERROR_VERSION_TOO_NEW, SW_ERROR_BAD_HEADER,
 * SW_ERROR_CHECKSUM_MISMATCH, SW_ERROR_BAD_SECTION, SW_ERROR_MISSING_SECTION,
 * SW_ERROR_LIMIT_EXCEEDED, SW_ERROR_INDEX_OUT_OF_RANGE, SW_ERROR_NON_FINITE.
 * Allocates exactly one block (through desc's allocator). Thread-safe.
 */
SW_API sw_result sw_model_load_memory(const void *data, size_t size, const sw_model_desc *desc, sw_model **out);

/* The same from a file: read whole into a temporary block of the file's size (through the
 * desc's allocator, freed before return), then as above. Files over SW_MODEL_MAX_SIZE are
 * refused with SW_ERROR_FILE_TOO_LARGE before anything is allocated. Adds SW_ERROR_IO. */
SW_API sw_result sw_model_load_file(const char *path, const sw_model_desc *desc, sw_model **out);

/* Frees a model (NULL is fine). No walk or character bound to it may be used afterwards. */
SW_API void sw_model_destroy(sw_model *model);

/* What a model holds, for tools and engines. Pointers point into the model. */
typedef struct sw_model_info {
    int format_version;
    size_t file_size;          /* bytes of the file it was loaded from */
    int channel_count;         /* C */
    int frame_count;           /* M, frames of the time-aligned cycle */
    int joint_count;
    int people_count, sample_count;
    int side_count;            /* 1, or 2 when downhill is fitted apart */
    const char *parameter;     /* "slope_deg", ... */
    double parameter_min, parameter_max;
    double reference_duration; /* seconds */
    double dtw_band;           /* the DTW options of the fit (see sw_dtw_options offline) */
    double dtw_slope_factor;
    int dtw_max_run;
} sw_model_info;

/* Errors: SW_ERROR_INVALID_ARGUMENT (NULL; *out is zeroed when out is not NULL). */
SW_API sw_result sw_model_get_info(const sw_model *model, sw_model_info *out);

/* A joint of the model's skeleton. channels: channel_count values 0..5 (X/Y/Z position, then
 * X/Y/Z rotation, as in slopewalk_offline.h's sw_channel_type). */
typedef struct sw_model_joint {
    const char *name;
    int parent;
    double offset[3];
    int channel_count;
    const uint8_t *channels;
    int first_channel;
    int has_end_site;
    double end_site[3];
} sw_model_joint;

/* Errors: SW_ERROR_INVALID_ARGUMENT (NULL), SW_ERROR_INDEX_OUT_OF_RANGE (no such joint);
 * nothing is written on failure. */
SW_API sw_result sw_model_get_joint(const sw_model *model, int joint, sw_model_joint *out);

/* One side of the model: side 0 is uphill (or the only side), side 1 downhill. */
typedef struct sw_model_side {
    int side;                 /* 0 uphill, 1 downhill */
    int component_count;      /* K */
    const int *pca_index;     /* K: each component's index in the fit's PCA */
    const double *r;          /* K: Pearson's r of the people-averaged score against the parameter */
    const double *intercept;  /* K: score line at parameter 0 */
    const double *slope;      /* K: score per unit of the parameter */
    const float *components;  /* K x M x C, frame-major, unit length each */
    double cycle_intercept;   /* cycle duration line: seconds at parameter 0 */
    double cycle_slope;       /* seconds per unit of the parameter */
} sw_model_side;

/* Errors: SW_ERROR_INVALID_ARGUMENT (NULL), SW_ERROR_INDEX_OUT_OF_RANGE (the model has no
 * such side); nothing is written on failure. */
SW_API sw_result sw_model_get_side(const sw_model *model, int side, sw_model_side *out);

/* The gait lines of one side (the model format's GAIT section), on the model's common
 * character, in the data's units: fitted like the cycle duration line, over every sample. */
typedef struct sw_model_gait {
    double stride_intercept, stride_slope; /* stride(theta): length per cycle (ground speed x
                                              cycle duration); each character's own stride is
                                              scaled by stride(theta) / stride(0) */
    double ground_linear, ground_square;   /* ground(theta) = linear theta + square theta^2: the
                                              height of the ground the data walked on below the
                                              root's mean place (0 at theta = 0, the level floor
                                              y = 0). On a treadmill the walker stands further
                                              back on an uphill belt, so the ground under the
                                              root is lower; the pose is lifted by -ground so
                                              that its ground passes through the character's
                                              origin at every slope */
} sw_model_gait;

/* Errors: SW_ERROR_INVALID_ARGUMENT (NULL), SW_ERROR_INDEX_OUT_OF_RANGE (the model has no such
 * side), SW_ERROR_MISSING_SECTION (the file carries no gait lines for it: characters keep their
 * own stride at every slope and their pose where the method puts it); nothing is written on
 * failure. */
SW_API sw_result sw_model_get_gait(const sw_model *model, int side, sw_model_gait *out);

/* The model's arrays (M x C frame-major, or C): never NULL for a loaded model, NULL for NULL. */
SW_API const float *sw_model_reference(const sw_model *model);
SW_API const float *sw_model_mean(const sw_model *model);
SW_API const float *sw_model_weights(const sw_model *model);
SW_API const float *sw_model_channel_ranges(const sw_model *model); /* C pairs (min, max) */

/* The difference vector per unit of the parameter of one side, precomputed at load:
 * D(m) = sum_k slope_k e_k(m), M x C frame-major, so that delta(theta) = theta * D on that side
 * (docs/method.md#4-the-difference-vector: (score_k(theta) - score_k(0)) = slope_k theta), closed
 * at its seam as a bound cycle is (sw_walk_create): within a tenth of the cycle of either end
 * it differs from the sum by the correction that makes D(M-1) meet D(0). NULL when the side is
 * absent. */
SW_API const float *sw_model_direction(const sw_model *model, int side);

/* ---------------------------------------------------------------------------------------
 * Channel layouts: the check that a cycle is laid out as the model's skeleton
 *
 * A cycle is frame_count rows of channel_count floats. The runtime cannot see what those
 * floats mean; the caller says so, at least by the channel count (sw_walk_desc) and, better,
 * by a layout: the joints in order with their names, parents, channel counts and channel
 * types. A layout that differs from the model's is refused with SW_ERROR_LAYOUT_MISMATCH,
 * and sw_model_check_layout names the first difference.
 * ------------------------------------------------------------------------------------- */

typedef struct sw_layout {
    uint32_t size;                       /* 0 or sizeof(sw_layout) */
    size_t joint_count;                  /* joints described below; 0: joints not checked */
    const char *const *joint_names;      /* joint_count names (NUL-terminated), or NULL */
    const int *joint_parents;            /* joint_count parent indices (-1 for the root), or NULL */
    const uint8_t *joint_channel_counts; /* joint_count channel counts, or NULL */
    const uint8_t *channel_types;        /* one per channel of a frame (0..5: X/Y/Z position,
                                            X/Y/Z rotation), or NULL */
} sw_layout;

/* What sw_model_check_layout compares, in the order it compares them. */
typedef enum sw_layout_difference {
    SW_LAYOUT_SAME = 0,
    SW_LAYOUT_JOINT_NAME,          /* joint `joint` has another name */
    SW_LAYOUT_JOINT_PARENT,        /* joint `joint` has another parent (given, expected) */
    SW_LAYOUT_JOINT_CHANNEL_COUNT, /* joint `joint` has another number of channels (given, expected) */
    SW_LAYOUT_CHANNEL_TYPE,        /* channel `channel` of joint `joint` is another type (given, expected) */
    SW_LAYOUT_JOINT_COUNT,         /* the joint counts differ (given, expected) */
    SW_LAYOUT_CHANNEL_COUNT,       /* the channel counts differ (given, expected) */
    SW_LAYOUT_DIFFERENCE_FORCE_U32 = 0x7FFFFFFF
} sw_layout_difference;

#define SW_LAYOUT_MESSAGE_MAX 256

/* The first difference between a layout and the model's. */
typedef struct sw_layout_mismatch {
    sw_layout_difference difference; /* SW_LAYOUT_SAME when the layouts agree */
    int joint;                       /* the joint concerned, or -1 */
    int channel;                     /* the channel within a frame, or -1 */
    long given, expected;            /* the numbers that differ (counts, parents, channel types) */
    char message[SW_LAYOUT_MESSAGE_MAX]; /* one sentence: "joint 17 is named 'RightThigh', the model's 'RightUpLeg'" */
} sw_layout_mismatch;

/*
 * Compares a cycle's layout with the model's: channel_count floats per frame, and layout
 * (optional) for the joints. Joints are compared one by one, name, parent, channel count,
 * then each channel's type, so the first joint that differs is the one named; then the joint
 * count, then the channel count. Only the arrays that are given are compared, and no array is
 * read past joint_count (or channel_count) entries, nor past the model's own counts.
 * out (optional): the first difference, or SW_LAYOUT_SAME.
 * Returns SW_OK when they agree, SW_ERROR_LAYOUT_MISMATCH when they differ.
 * Errors: SW_ERROR_INVALID_ARGUMENT (model NULL, a layout size this library does not know, a
 * NULL joint name in joint_names). Allocates nothing; thread-safe.
 */
SW_API sw_result sw_model_check_layout(const sw_model *model, size_t channel_count, const sw_layout *layout,
                                       sw_layout_mismatch *out);

/* ---------------------------------------------------------------------------------------
 * Walks: a character's own level cycle, bound to a model
 *
 * Binding aligns the cycle to the model's reference the way the fit aligned its level walks
 * (sw_model_alignment: the paper's DTW, landmark registration on the gait events, DTW around
 * that, or time normalisation; the same weights, band and slope limit; docs/alignment.md) and
 * keeps the character's gradual time transformation function. A bound walk is read-only and may
 * be shared by any number of characters and threads: ten thousand instances of one clip need
 * one walk.
 * ------------------------------------------------------------------------------------- */

#define SW_WALK_MAX_FRAMES 4096
/* A cycle's duration, (frame_count - 1) / frame_rate, is at most this many seconds. */
#define SW_WALK_MAX_DURATION 3600.0f
/* Every value of a cycle, and its ground speed, is within +-SW_WALK_MAX_VALUE: far beyond any
 * angle or length, and small enough that no sum or difference the runtime forms overflows. */
#define SW_WALK_MAX_VALUE 1e30f

typedef struct sw_walk sw_walk;

/*
 * The gait events of one cycle as phases of it, each in [0, 1): a cycle runs from a right heel
 * strike (phase 0) to the next. In walking: 0 = right heel strike < left toe-off < left heel
 * strike < right toe-off < 1, each at least 0.02 from the next and from the cycle's ends.
 */
typedef struct sw_gait_events {
    float right_heel_strike; /* 0 by the cycle's definition (the engine's cycle must start there) */
    float left_toe_off;
    float left_heel_strike;
    float right_toe_off;
} sw_gait_events;

/* How a model aligns a level cycle at binding, and the gait events it knows: written whole by
 * sw_model_get_alignment. */
typedef struct sw_model_alignment {
    /* 0 DTW (the paper), 1 landmark registration on the gait events, 2 DTW in a narrow band
     * around that, 3 time normalisation (uniform from heel strike to heel strike); files
     * without an alignment section (format version 1): 0 */
    int method;
    int has_gait_events;   /* 1: the model knows the reference's events */
    int right_foot, left_foot; /* the feet's joints (models with an alignment section), else -1 */
    double events_band;    /* method 2: the band around the landmark map, fraction of the cycle */
    int events_smoothing;  /* method 2: passes of the [1 2 1]/4 kernel over the time map */
    sw_gait_events reference_events; /* the reference's (has_gait_events), else zeros */
} sw_model_alignment;

/* Errors: SW_ERROR_INVALID_ARGUMENT (NULL; *out is zeroed when out is not NULL). */
SW_API sw_result sw_model_get_alignment(const sw_model *model, sw_model_alignment *out);

typedef struct sw_walk_desc {
    uint32_t size;         /* 0 or sizeof(sw_walk_desc) */
    /* The level cycle in the model's channel layout: frame_count rows of channel_count floats,
     * from a right-foot contact to the next one INCLUSIVE (the last frame is the closing
     * contact), Euler degrees in each joint's own order, the root facing +Z with its
     * horizontal travel removed (treadmill-like; slopewalk_offline.h's sw_level_cycle_from_bvh
     * does this for a BVH). Finite, within +-SW_WALK_MAX_VALUE. */
    const float *cycle;
    size_t channel_count;  /* floats per frame: must be the model's C */
    int frame_count;       /* N, 3..SW_WALK_MAX_FRAMES */
    float frame_rate;      /* frames per second of the cycle, (0, 10000]; T_own = (N - 1) / rate,
                              at most SW_WALK_MAX_DURATION */
    float ground_speed;    /* the character's level walking speed (units/s), for
                              sw_character_state.root_speed, [0, SW_WALK_MAX_VALUE]; 0 if unknown */
    const sw_layout *layout; /* optional: the cycle's joints, checked against the model's */
    sw_allocator allocator;
    /* Optional, for the feet (docs/runtime.md, "Feet on the ground"), appended after 0.2.0's
     * first layout: set size = sizeof(sw_walk_desc) to use them (size 0 reads them as 0): */
    const float *joint_offsets; /* joint_count x 3 floats: the character's own joint offsets (its
                                   bone lengths) in the cycle's units, as BVH OFFSETs; NULL: the
                                   model's skeleton */
    int right_foot, left_foot;  /* the foot (ankle) joints; 0: the model's, when its fit knew
                                   them. With both known the walk has legs for the foot IK */
    /* Optional, appended after 0.2.0's first layout like the feet's fields: the cycle's gait events from
     * the engine (its clips' foot-sync markers), which override the ones binding detects from
     * the feet's motion; NULL: detected (models with gait events). */
    const sw_gait_events *events;
} sw_walk_desc;

/*
 * Binds a level cycle to a model. The cycle is copied; desc->cycle may be freed afterwards.
 * The layout is checked before any value of the cycle is read: only frame_count x
 * channel_count floats are ever read from desc->cycle. The copy is closed at its seam (a
 * captured cycle never ends exactly where it began): the frames within a tenth of the cycle
 * of either end move by a correction that fades out over that window, so that the last frame
 * meets the first (rotation channels to whole turns) and the curvature across the seam is
 * that of its neighbours; a cycle that closes already keeps its values (sw_walk_cycle gives
 * the copy).
 * Alignment: as the model's fit did (sw_model_alignment). On a model with gait events, the
 * cycle's events are desc->events, else detected by forward kinematics of the feet (each
 * foot's heel strike where it is furthest forward of the root, its toe-off where its toe tip
 * is furthest behind), and the walk keeps them with the reference's (sw_walk_get_events).
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a desc or layout size this library does not know,
 * counts out of range, a rate or ground speed out of range, a cycle longer than
 * SW_WALK_MAX_DURATION, a value beyond +-SW_WALK_MAX_VALUE, half an allocator, a DTW run limit
 * that cannot stretch the model's M frames onto N, desc->events with a right_heel_strike other
 * than 0), SW_ERROR_LAYOUT_MISMATCH (channel_count or the layout is not the model's),
 * SW_ERROR_NON_FINITE (a NaN or infinite value in the cycle or in desc->events),
 * SW_ERROR_GAIT_EVENTS (desc->events not in walking order, or, on a model that aligns on events,
 * the detected ones), SW_ERROR_OUT_OF_MEMORY.
 * Allocation: the walk's block and a scratch block freed before return, both through the
 * desc's allocator; sw_walk_memory_size gives their sizes. Time: one DTW of M x N cells
 * (about 0.2 ms for 40 x 132 with 66 channels on one core; bench_runtime measures it).
 * Thread-safe (the model is only read).
 */
SW_API sw_result sw_walk_create(const sw_model *model, const sw_walk_desc *desc, sw_walk **out);

/* Frees a walk (NULL is fine). No character over it may be used afterwards. */
SW_API void sw_walk_destroy(sw_walk *walk);

/*
 * The bytes sw_walk_create asks its allocator for, for a cycle of frame_count frames:
 * *out_bytes for the walk (4 (N + 2) C + 8 M + 8 N + 8 C + 12 J bytes, each array rounded up to
 * 16, plus a header with the legs of under a kilobyte; N frames, M, C and J the model's), *out_scratch_bytes for
 * the alignment's temporary block (about 12 M N + 8 (M + N) (C + W) bytes, W the weighted
 * channels: the DTW's cost and step tables and double copies of both cycles). Either output
 * may be NULL. Errors: SW_ERROR_INVALID_ARGUMENT (model NULL, frame_count outside
 * 3..SW_WALK_MAX_FRAMES, or the model's DTW run limit cannot stretch M frames onto N).
 * Allocates nothing.
 */
SW_API sw_result sw_walk_memory_size(const sw_model *model, int frame_count, size_t *out_bytes,
                                     size_t *out_scratch_bytes);

typedef struct sw_walk_info {
    int frame_count;     /* N */
    double duration;     /* T_own, seconds: (N - 1) / frame_rate */
    double dtw_cost;     /* mean weighted pose distance to the reference along the warp */
    const double *time_map; /* M values: tau(m), the cycle's frame that reference frame m stands for */
} sw_walk_info;

/* Errors: SW_ERROR_INVALID_ARGUMENT (NULL; *out is zeroed when out is not NULL). */
SW_API sw_result sw_walk_get_info(const sw_walk *walk, sw_walk_info *out);

/* A bound walk's gait events, for what needs the feet (written whole). */
typedef struct sw_walk_events {
    int has_events;                  /* 1: the model has gait events and the cycle's were found
                                        or given (a model aligning on events always has them) */
    sw_gait_events events;           /* the cycle's own, phases of it */
    sw_gait_events reference_events; /* the same events on the reference's phase, 0..1 */
} sw_walk_events;

/* Errors: SW_ERROR_INVALID_ARGUMENT (NULL; *out is zeroed when out is not NULL). */
SW_API sw_result sw_walk_get_events(const sw_walk *walk, sw_walk_events *out);
/* The cycle the walk plays: N x C floats, frame-major, the desc's cycle closed at its seam
 * (see sw_walk_create); at slope 0 a character's pose at own frame n is row n. Points into
 * the walk; NULL for NULL. */
SW_API const float *sw_walk_cycle(const sw_walk *walk);

/* ---------------------------------------------------------------------------------------
 * Characters: one walking instance, updated every frame
 *
 * Per frame: sw_character_update(ch, dt, slope) advances the phase by dt / T(slope) with
 * T(slope) = T_own * T_line(slope) / T_line(0); sw_character_pose(ch, out, C) writes the pose
 * at the phase p: the own level walk at p plus slope * D(w(p)), where w(p) = tau^-1(p (N - 1))
 * is the reference time the own frame stands for (the inverse time warp: the character keeps
 * its own timing inside the cycle). Every piece is smooth in the phase, across frames and
 * across frames (docs/runtime.md, "Every frame"): the own cycle (closed at its seam) is a
 * Catmull-Rom spline through its frames, w a monotone cubic through the inverse time map, D a
 * Catmull-Rom spline through its reference frames (its ends as the fit made them).
 *
 * An engine whose own graph owns time drives the phase instead: sw_character_update_slope
 * each frame (the slope filter alone), then sw_character_set_phase or
 * sw_character_advance_phase from its clip's playback, playing its clip at
 * sw_character_state.time_scale to keep the slope's cadence. sw_character_sync puts one
 * character at another's phase.
 *
 * Slope policy:
 * - inside the fitted range [parameter_min, parameter_max] the lines are used as fitted;
 * - beyond it they extrapolate up to `extrapolation` x the largest fitted slope on that side
 *   (default 1.5: the paper showed 30 degrees from a 0-20 set), then the slope is clamped;
 * - below 0 the downhill lines are used when the model has them, else the slope is clamped
 *   to 0 (level): uphill walking is not downhill walking reversed;
 * - a NaN or infinite slope keeps the last valid one; dt <= 0 or non-finite does not advance
 *   the phase (nor the smoothing filter; without smoothing a new slope applies at once);
 * - nothing non-finite ever reaches the output.
 * Smoothing: with smoothing_time > 0 the slope passes a critically damped second-order filter
 * (no overshoot) with that time constant, so a step in the terrain gives no pop. The phase is
 * continuous when the cycle duration changes (only its rate changes).
 * Limits: with limits on, each channel is clamped to the range seen in the fitted data (or the
 * character's own range, whichever is wider) widened by limit_margin, so a large
 * extrapolation cannot bend a knee backwards.
 *
 * No call here allocates or locks after sw_character_create. Characters are independent:
 * many threads may update different characters against one model and one walk at once.
 * ------------------------------------------------------------------------------------- */

typedef struct sw_character sw_character;

/* limit_margin's value for "no margin": clamp at the data's range itself. */
#define SW_LIMIT_MARGIN_NONE (-1.0f)

typedef struct sw_character_desc {
    uint32_t size;         /* 0 or sizeof(sw_character_desc) */
    /* Either a walk bound before (shared; must outlive the character) ... */
    const sw_walk *walk;
    /* ... or a level cycle that the character binds for itself, into its own block. Its
     * allocator is checked as sw_walk_create checks it but not used: the character's
     * allocator below makes every allocation. */
    const sw_walk_desc *bind;
    float smoothing_time;  /* seconds, [0, 60]; 0: no smoothing */
    float extrapolation;   /* factor of the largest fitted slope, [1, 100]; 0: 1.5; 1: no
                              extrapolation beyond the fitted range */
    int limits;            /* 1: clamp channels as described above; 0: off */
    float limit_margin;    /* degrees (and units for position channels), finite and >= 0;
                              0: 10; SW_LIMIT_MARGIN_NONE: no margin */
    float start_phase;     /* [0, 1); 0 starts at the right-foot contact */
    float start_slope;     /* the slope the filter starts at */
    sw_allocator allocator;
} sw_character_desc;

/*
 * Creates a character. Errors: those of sw_walk_create when it binds a cycle;
 * SW_ERROR_INVALID_ARGUMENT (NULL, both or neither of walk and bind, a walk of another model,
 * a desc size this library does not know, options out of range). Allocation: exactly one
 * block (the character, with its own walk when it binds one) plus, when it binds, the
 * binding's scratch block freed before return; sw_character_memory_size gives both sizes.
 * Thread-safe.
 */
SW_API sw_result sw_character_create(const sw_model *model, const sw_character_desc *desc, sw_character **out);

/* Frees a character (NULL is fine). */
SW_API void sw_character_destroy(sw_character *ch);

/* The bytes sw_character_create asks its allocator for with this desc: *out_bytes for the
 * character's block, *out_scratch_bytes for the binding's temporary block (0 over a shared
 * walk). Either output may be NULL. Errors: those sw_character_create finds without reading
 * the cycle's values or allocating (SW_ERROR_INVALID_ARGUMENT, SW_ERROR_LAYOUT_MISMATCH).
 * Allocates nothing. */
SW_API sw_result sw_character_memory_size(const sw_model *model, const sw_character_desc *desc, size_t *out_bytes,
                                          size_t *out_scratch_bytes);

/* Advances by dt seconds on terrain of this slope (the model's parameter): the slope filter,
 * then the phase by dt / T(slope). See the policy above (a bad slope or dt is policy, not an
 * error). Errors: SW_ERROR_INVALID_ARGUMENT (ch NULL). No allocation; thread-safe on distinct
 * characters. */
SW_API sw_result sw_character_update(sw_character *ch, float dt, float slope);

/* The slope part of sw_character_update alone: the phase stays where it is, for an engine
 * that drives the phase itself. Errors: SW_ERROR_INVALID_ARGUMENT (ch NULL). */
SW_API sw_result sw_character_update_slope(sw_character *ch, float dt, float slope);

/* Sets the normalised phase (0 at the right-foot contact the cycle starts at, 1 one whole
 * cycle later); any finite value is taken modulo 1 (1.0 is the start again, -0.25 is 0.75).
 * Errors: SW_ERROR_INVALID_ARGUMENT (ch NULL, phase not finite; the phase is unchanged). */
SW_API sw_result sw_character_set_phase(sw_character *ch, float phase);

/* Adds delta (cycles; any finite value, negative plays backwards) to the phase, modulo 1.
 * Errors: SW_ERROR_INVALID_ARGUMENT (ch NULL, delta not finite; the phase is unchanged). */
SW_API sw_result sw_character_advance_phase(sw_character *ch, float delta);

/* Puts follower at leader's phase (their right-foot contacts coincide from then on if both
 * keep the same cycle duration). The characters may play different walks and models: the
 * phase is normalised. Reads leader, writes follower. Errors: SW_ERROR_INVALID_ARGUMENT (NULL). */
SW_API sw_result sw_character_sync(sw_character *follower, const sw_character *leader);

/* Writes the pose: C channel values in the model's layout (Euler degrees in each joint's own
 * order, the root position treadmill-like) into out_channels, capacity >= C floats.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL), SW_ERROR_BUFFER_TOO_SMALL (capacity < C; nothing
 * written). No allocation; read-only on ch (many threads may pose one character at once). */
SW_API sw_result sw_character_pose(const sw_character *ch, float *out_channels, size_t capacity);

/* The pose as per-joint local rotations and the root's position, for engines:
 * out_rotations: 4 floats (x, y, z, w) per joint in the model's joint order, capacity >= 4 x
 * joint_count floats; each joint's rotation channels composed in listed order (R = R1 R2 R3,
 * the forward kinematics' convention); a joint without rotation channels gets the identity.
 * out_root_position: 3 floats, the root's position channels (0 where it has none). Position
 * channels of other joints are not represented here (sw_character_pose has them).
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL), SW_ERROR_BUFFER_TOO_SMALL (nothing written).
 * No allocation, no alignment beyond float's; read-only on ch. */
SW_API sw_result sw_character_pose_quat(const sw_character *ch, float *out_rotations, size_t capacity,
                                        float out_root_position[3]);

/* How an additive rotation composes with the base pose's rotation of the same joint. */
typedef enum sw_additive_mode {
    SW_ADDITIVE_PRE_MULTIPLY = 0, /* full = delta * base: the delta acts in the parent's frame, after the base */
    SW_ADDITIVE_POST_MULTIPLY,    /* full = base * delta: the delta acts in the joint's own frame, before the base */
    SW_ADDITIVE_FORCE_U32 = 0x7FFFFFFF
} sw_additive_mode;

/*
 * The slope's change alone, for an engine's additive layer (docs/runtime.md, "Additive
 * output"): per joint, the delta rotation that takes the character's level pose at the
 * current phase (its own cycle, own(t)) to its slope pose (sw_character_pose_quat), composed
 * as `mode` says; and the root's delta translation, full root position minus level root
 * position. Layered on the level pose at the same phase it gives the slope pose back (to
 * float rounding, about 1e-6); layered on another base pose it carries the same rotation
 * change, which differs from adding the Euler channel deltas to that base by terms of the
 * order of (delta angle) x (base difference).
 * out_delta_rotations: 4 floats (x, y, z, w) per joint, capacity >= 4 x joint_count floats;
 * out_root_delta: 3 floats. At slope 0 every delta is the identity and the root delta 0.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a mode outside the enum), SW_ERROR_BUFFER_TOO_SMALL
 * (nothing written). No allocation; read-only on ch.
 */
SW_API sw_result sw_character_pose_additive(const sw_character *ch, sw_additive_mode mode, float *out_delta_rotations,
                                            size_t capacity, float out_root_delta[3]);

typedef struct sw_character_state {
    float phase;          /* [0, 1) */
    float slope;          /* the slope in use: smoothed, clamped */
    float cycle_duration; /* T(slope), seconds */
    float time_scale;     /* T_own / T(slope): the rate at which an engine plays the level clip
                             to follow the slope's cadence */
    float root_speed;     /* ground_speed x (stride(slope) / stride(0)) x T_own / T(slope): the
                             walking speed along the ground, the stride scaled by the model's
                             stride line (kept where it has none); 0 if unknown */
    int clamped;          /* 1 when the requested slope was beyond the extrapolation limit */
} sw_character_state;

/* Errors: SW_ERROR_INVALID_ARGUMENT (NULL; *out is zeroed when out is not NULL). */
SW_API sw_result sw_character_get_state(const sw_character *ch, sw_character_state *out);

/*
 * Root motion: how far the character moved over the ground during the last phase step, the
 * step of the last call that moved the phase (sw_character_update, _advance_phase,
 * _set_phase, _sync as the follower, or the job; _set_phase counts the short way round, so
 * 0.98 -> 0.02 is a step of 0.04; an update whose dt does not advance is a step of 0;
 * _update_slope leaves it). The distance is the step times the character's stride at the
 * slope in use, stride_own x stride(slope) / stride(0), stride_own = ground_speed x T_own
 * (sw_walk_desc); out_displacement: 3 floats in the character's frame (facing +Z, Y up) along
 * a plane of the slope in use rising toward +Z, the model's parameter read as degrees: (0,
 * d sin(slope), d cos(slope)). An engine that places the character's height from its own
 * terrain takes the horizontal part. Moved by it on a plane of that slope, the stance foot
 * of the pose stays where it landed, as the measurement program checks (`slopewalk feet`).
 * A backward step gives a backward displacement; 0 when the walk's ground_speed is 0.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL). No allocation; read-only on ch.
 */
SW_API sw_result sw_character_root_motion(const sw_character *ch, float out_displacement[3]);

/* ---------------------------------------------------------------------------------------
 * Feet on the ground (docs/runtime.md, "Feet on the ground")
 *
 * A walk bound with both feet known (sw_walk_desc.right_foot/left_foot, or the model's) has
 * legs: the chain above each foot with the character's bone lengths, and two contact points on
 * each sole found from the level cycle (its floor is y = 0: the character stands on its
 * origin). sw_character_foot_ik then puts the feet of a pose on the caller's terrain every
 * frame: per foot, the ground near it as a plane (a point and a normal, which the caller
 * samples from its own terrain: a heightfield's height and normal at the foot, a ray cast, or
 * the plane itself on a plane).
 * ------------------------------------------------------------------------------------- */

/* The contact events a foot crosses, as bits of sw_foot_contact.events. */
typedef enum sw_contact_event {
    SW_CONTACT_HEEL_STRIKE = 1, /* the foot lands: its stance begins */
    SW_CONTACT_TOE_OFF = 2,     /* the foot lifts off: its swing begins */
    SW_CONTACT_EVENT_FORCE_U32 = 0x7FFFFFFF
} sw_contact_event;

/* Where one foot is in its cycle. */
typedef struct sw_foot_contact {
    int stance;      /* 1 on the ground (from its heel strike to its toe-off), 0 in the air */
    float progress;  /* [0, 1): the fraction of the stance (or of the swing) gone */
    float weight;    /* the stance weight the foot IK holds it with: 1 on the ground, 0 in the
                        air, blended over 3 % of the cycle around each event */
    uint32_t events; /* SW_CONTACT_* bits: the events the last phase step crossed (the step of
                        sw_character_root_motion), either way for a backward step; a step of a
                        whole cycle or more crosses both */
} sw_foot_contact;

/*
 * The feet at the character's phase, 0 right, 1 left: for footstep sounds, effects and the
 * foot IK's weights. The contacts are each foot's heel strike and toe-off on the walk's own
 * cycle (its level walk's events, kept at every slope as the whole walk keeps its own timing),
 * found at binding: a foot's stance is the longest run of the level cycle's frames where its
 * sole's lower contact point is within 0.5 % of the leg's length of the floor y = 0.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a walk without contacts: its feet unknown, or a foot
 * never down or never up in the level cycle); nothing
 * is written on failure. No allocation; read-only on ch.
 */
SW_API sw_result sw_character_contacts(const sw_character *ch, sw_foot_contact out[2]);

/* The ground near one foot: a plane through `point` with normal `normal` (world; any length
 * above 1e-6, made unit inside; pointing up, y > 0.1: steeper ground is not walked on). */
typedef struct sw_ground {
    float point[3];
    float normal[3];
} sw_ground;

typedef struct sw_foot_ik_input {
    uint32_t size;            /* 0 or sizeof(sw_foot_ik_input) */
    float root_position[3];   /* the character's origin in the world (the level cycle's floor
                                 below the root, where the engine places the character) */
    float root_rotation[4];   /* the character's orientation in the world, x y z w (any length
                                 above 1e-6, made unit inside; all 0: the identity) */
    sw_ground ground[2];      /* right foot, left foot */
    float weight;             /* [0, 1]: how much of the IK applies, for blending it in and out
                                 (0: the pose is returned as it came; 1: all of it) */
    const float *stance;      /* optional, 2 floats in [0, 1]: each foot's stance weight (1 on
                                 the ground, 0 in the air), overriding the walk's contacts */
    float clearance;          /* the swing foot's least height over the ground at mid-swing, in
                                 the data's units; 0: 2 % of the leg's length */
} sw_foot_ik_input;

/* What the IK did, per foot (0 right, 1 left) and to the pelvis. */
typedef struct sw_foot_ik_result {
    float foot_position[2][3]; /* world: each ankle after the IK, where to sample the ground next frame */
    float stance_weight[2];    /* the weight each foot was held to the ground with */
    int grounded[2];           /* 0: that foot's ground was bad (not finite, a zero normal, too
                                  steep) and the foot kept its pose */
    int reached[2];            /* 0: the target was out of the leg's reach; the leg points at it,
                                  straight (or folded, when it is too close to the hip) */
    float pelvis_offset;       /* world units the root moved up (down when negative) */
    int clamped;               /* 1: the pelvis offset was held at its limit (half a leg's length
                                  down, a quarter up: the ground far above or below the pose) */
} sw_foot_ik_result;

/*
 * Foot IK on terrain for one frame of a pose. In: rotations, 4 floats (x y z w) per joint in
 * the model's joint order, capacity >= 4 x joint_count (as sw_character_pose_quat writes
 * them: the engine may have changed them), and root_position (the root's position channels,
 * the character's frame). Out, in place: the hip, knee and ankle rotations of both legs and
 * the root's position; every other joint as it came.
 * What it does, per foot (docs/runtime.md has the reasons): the pose was made for a plane of
 * the character's slope through its origin; the foot moves by the height of the caller's
 * ground above that plane, its rotation turns toward the ground's normal by its stance weight,
 * its lowest contact point is pulled onto the ground by its stance weight and never below it,
 * a foot in the air is kept at least `clearance` over the ground at mid-swing (less toward
 * lift-off and landing), and a foot on the ground stays where it landed in the world (its
 * contact points are held, the heel's and then the ball's, as the foot rolls over them, so the
 * stance foot does not slide whatever the root does). The pelvis moves vertically by the
 * stance feet's mean change, lower where a leg could not reach, within its limits. Each leg is
 * solved analytically (two bones, hip to knee to ankle, the knee kept in the plane of the
 * pose's knee bend). With `weight` below 1 each changed rotation is slerped from the pose's.
 * Stance weights come from the walk's contacts (sw_character_contacts), blended in and out
 * over 3 % of the cycle around each heel strike and toe-off, or from in->stance.
 * State: the character keeps, per foot, where the stance foot's contact points landed (in the
 * world), so this call writes the character (one thread at a time, like sw_character_update)
 * and wants consecutive frames; a foot in the air forgets its point, and one held more than a
 * leg's length from its pose (a teleport) lets go.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a size this library does not know, weight or
 * stance weights outside [0, 1], a negative clearance, a root rotation of zero length, a walk
 * without legs, no stance weights: neither contacts nor in->stance), SW_ERROR_NON_FINITE (a
 * root transform, rotation or root position that is not finite), SW_ERROR_BUFFER_TOO_SMALL
 * (capacity); nothing is written on failure. A bad ground is not an error: that foot keeps its
 * pose (out->grounded). out (optional): what it did. No allocation, no locks; float alignment.
 */
SW_API sw_result sw_character_foot_ik(sw_character *ch, const sw_foot_ik_input *in, float *rotations, size_t capacity,
                                      float root_position[3], sw_foot_ik_result *out);

/* ---------------------------------------------------------------------------------------
 * Many characters at once (a job in ozz's manner: inputs, caller-owned outputs, validate, run)
 * ------------------------------------------------------------------------------------- */

typedef struct sw_pose_job {
    uint32_t size;                   /* 0 or sizeof(sw_pose_job) */
    sw_character *const *characters; /* count characters, all of one model */
    size_t count;
    const float *slopes;             /* count slopes (NULL: each keeps its last) */
    float dt;                        /* seconds, the same for all */
    const float *phases;             /* count phases (NULL: each advances by dt / T(slope));
                                        given, each character's slope is updated by dt and its
                                        phase set, as sw_character_update_slope + _set_phase */
    float *out_channels;             /* count rows of stride floats (NULL: update only) */
    size_t out_capacity;             /* floats at out_channels: >= (count - 1) x stride + C */
    size_t stride;                   /* floats from one character's row to the next, >= C */
} sw_pose_job;

/* Checks a job: a known size, characters non-NULL and of one model, a finite dt, finite
 * phases when given, and with out_channels a stride >= C and a capacity that holds every row.
 * Returns SW_OK, SW_ERROR_INVALID_ARGUMENT or SW_ERROR_BUFFER_TOO_SMALL. Allocates nothing. */
SW_API sw_result sw_pose_job_validate(const sw_pose_job *job);

/* Validates (a job that fails changes nothing), then updates and poses every character.
 * Split the arrays across threads to run in parallel. Allocates nothing. */
SW_API sw_result sw_pose_job_run(const sw_pose_job *job);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_H */
