/*
 * slopewalk.h - the runtime library (libslopewalk) that engines link.
 *
 * slopewalk changes a character's level walk into a walk on a slope, every frame, from the
 * terrain's slope, with a model fitted offline from motion capture (see docs/ and
 * slopewalk_offline.h for the tool side).
 *
 * Recipe (the model and character parts arrive with the runtime issue):
 *
 *     sw_model* model;      sw_model_load_file("walk.swm", NULL, &model);
 *     sw_character* ch;     sw_character_create(model, &desc, &ch);
 *     every frame:          sw_character_update(ch, dt, slope_deg); sw_character_pose(ch, out);
 *     at the end:           sw_character_destroy(ch); sw_model_destroy(model);
 *
 * What this header holds today: the result codes shared by the runtime and the offline tool,
 * the version, and the rotation helpers (Euler angles in any of the six orders to cglm
 * quaternions) that both the runtime's pose output and the offline forward kinematics use.
 *
 * Conventions
 * - Every fallible call returns sw_result (SW_OK = 0) and writes its outputs through the last
 *   pointer arguments. There is no global error state.
 * - Angles are degrees, as in BVH files. Lengths are whatever the data uses (the CMU files and
 *   the built-in generator use centimetres).
 * - Thread-safety: no hidden shared state. A loaded model is read-only: any number of threads
 *   may use one model at once.
 * - Allocation: only the load and create calls allocate, each exactly once, through the
 *   optional allocator in their desc; nothing allocates per frame.
 *
 * Dependencies: libc, libm and cglm's headers; never the offline library.
 */
#ifndef SLOPEWALK_H
#define SLOPEWALK_H

#include <stddef.h>
#include <stdint.h>

#include <cglm/types.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SW_VERSION_MAJOR 0
#define SW_VERSION_MINOR 1
#define SW_VERSION_PATCH 0

/*
 * Result of every fallible call. The codes are stable: new ones are only ever appended.
 * The parse codes are produced by the offline BVH reader; they live here so that the
 * runtime and the tools share one enum and one sw_result_string().
 */
typedef enum sw_result {
    SW_OK = 0,
    SW_ERROR_INVALID_ARGUMENT,   /* a NULL pointer, a bad count or option passed by the caller */
    SW_ERROR_OUT_OF_MEMORY,      /* an allocation failed */
    SW_ERROR_IO,                 /* a file could not be opened, read or written */
    SW_ERROR_FILE_TOO_LARGE,     /* the input is larger than the reader's hard cap */
    SW_ERROR_EMPTY_INPUT,        /* the input has no content (empty or only white space) */
    SW_ERROR_NOT_BVH,            /* the input does not start with HIERARCHY */
    SW_ERROR_BINARY_DATA,        /* the input holds bytes that never occur in a text file (NUL, control) */
    SW_ERROR_SYNTAX,             /* unexpected token: a missing brace, an unknown keyword, ... */
    SW_ERROR_BAD_CHANNEL,        /* a channel name that is not one of the six, or a wrong channel count */
    SW_ERROR_BAD_NUMBER,         /* a token that is not a number, or a number that is not finite */
    SW_ERROR_FRAME_MISMATCH,     /* a frame line with too few or too many numbers, or too few frame lines */
    SW_ERROR_BAD_FRAME_TIME,     /* Frame Time zero, negative or absurd */
    SW_ERROR_DUPLICATE_NAME,     /* two joints with the same name */
    SW_ERROR_LIMIT_EXCEEDED,     /* a count over a hard cap (joints, channels, frames, name length) */
    SW_ERROR_TRUNCATED,          /* a model file shorter than its header says */
    SW_ERROR_BAD_MAGIC,          /* not a slopewalk model file */
    SW_ERROR_VERSION_TOO_OLD,    /* a model format version older than any this library reads */
    SW_ERROR_VERSION_TOO_NEW,    /* a model format version newer than this library */
    SW_ERROR_BAD_HEADER,         /* a header field out of range, or bytes after the payload */
    SW_ERROR_CHECKSUM_MISMATCH,  /* the payload's CRC-32 differs from the header's */
    SW_ERROR_BAD_SECTION,        /* a section outside the payload, repeated, or of the wrong size */
    SW_ERROR_MISSING_SECTION,    /* a required section is absent */
    SW_ERROR_NON_FINITE,         /* a NaN or infinite number where a finite one is required */
    SW_ERROR_INDEX_OUT_OF_RANGE, /* an index (parent, channel type, side) out of its range */
    SW_ERROR_GAIT_EVENTS,        /* a cycle's gait events are missing, out of walking order or too close */
    SW_RESULT_COUNT_             /* not a result: the number of codes */
} sw_result;

/* A short English name for a result ("SW_ERROR_SYNTAX: unexpected token"); never NULL, also
 * for values outside the enum. */
const char *sw_result_string(sw_result result);

/* The library's version as "MAJOR.MINOR.PATCH"; a static string. */
const char *sw_version_string(void);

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
    SW_ORDER_COUNT_
} sw_rotation_order;

/* The three axis indices (0 = X, 1 = Y, 2 = Z) of an order, first listed first. Returns 0
 * and writes nothing for an order outside the enum, 1 otherwise. */
int sw_rotation_order_axes(sw_rotation_order order, int out_axes[3]);

/* The three-letter name of an order ("ZXY"), or "?" for a value outside the enum. */
const char *sw_rotation_order_name(sw_rotation_order order);

/*
 * Unit quaternion (cglm versor: x, y, z, w) of an Euler rotation.
 * xyz_deg: the angles about X, Y and Z in degrees, whatever the order; order: as above.
 * Non-finite angles give the identity rotation (the runtime never emits a non-finite value).
 * An order outside the enum is treated as SW_ORDER_ZXY.
 */
void sw_euler_to_quat(const float xyz_deg[3], sw_rotation_order order, versor out);

/* The same rotation as a 3x3 matrix (column-major, cglm's mat3) for column vectors. */
void sw_euler_to_mat3(const float xyz_deg[3], sw_rotation_order order, mat3 out);

/* ---------------------------------------------------------------------------------------
 * Allocation
 * ------------------------------------------------------------------------------------- */

/* An optional allocator; a zeroed struct means malloc and free. alloc must return memory
 * aligned for any type (as malloc does) or NULL. */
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
    sw_allocator allocator; /* zeroed: malloc/free */
} sw_model_desc;

/*
 * Loads a model from memory. The bytes are untrusted: everything is validated before use (see
 * docs/model-format.md for the order) and nothing is read outside [data, data + size). The
 * model copies what it keeps; data may be freed after the call.
 * desc: optional (NULL: malloc/free). out: the model, or NULL on failure.
 * Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_OUT_OF_MEMORY, SW_ERROR_TRUNCATED,
 * SW_ERROR_BAD_MAGIC, SW_ERROR_VERSION_TOO_OLD, SW_ERROR_VERSION_TOO_NEW, SW_ERROR_BAD_HEADER,
 * SW_ERROR_CHECKSUM_MISMATCH, SW_ERROR_BAD_SECTION, SW_ERROR_MISSING_SECTION,
 * SW_ERROR_LIMIT_EXCEEDED, SW_ERROR_INDEX_OUT_OF_RANGE, SW_ERROR_NON_FINITE.
 * Allocates exactly once (through desc's allocator). Thread-safe.
 */
sw_result sw_model_load_memory(const void *data, size_t size, const sw_model_desc *desc, sw_model **out);

/* The same from a file (read whole, then as above; files over SW_MODEL_MAX_SIZE are refused
 * with SW_ERROR_FILE_TOO_LARGE). Adds SW_ERROR_IO. The file buffer is a temporary
 * allocation freed before return. */
sw_result sw_model_load_file(const char *path, const sw_model_desc *desc, sw_model **out);

/* Frees a model (NULL is fine). No character bound to it may be used afterwards. */
void sw_model_destroy(sw_model *model);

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
    /* How binding aligns a level cycle to the reference (docs/alignment.md): 0 DTW (the paper),
     * 1 landmark registration on the gait events, 2 DTW in a narrow band around that, 3 time
     * normalisation (uniform from heel strike to heel strike); files without an alignment
     * section: 0. */
    int alignment;
    int has_gait_events;       /* 1: the model knows the feet and the reference's events */
    int right_foot, left_foot; /* the feet's joints (has_gait_events), else -1 */
    double events_band;        /* alignment 2: the band around the landmark map, fraction of the cycle */
    int events_smoothing;      /* alignment 2: passes of the [1 2 1]/4 kernel over the time map */
} sw_model_info;

void sw_model_get_info(const sw_model *model, sw_model_info *out);

/* A joint of the model's skeleton. channels: channel_count values 0..5 (X/Y/Z position, then
 * X/Y/Z rotation, as in slopewalk_offline.h's sw_channel_type). */
typedef struct sw_model_joint {
    const char *name;
    int parent;
    double offset[3];
    int channel_count;
    const unsigned char *channels;
    int first_channel;
    int has_end_site;
    double end_site[3];
} sw_model_joint;

/* Returns 0 for an index out of range (and writes nothing), 1 otherwise. */
int sw_model_get_joint(const sw_model *model, int joint, sw_model_joint *out);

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

/* Returns 0 when the model has no such side (and writes nothing), 1 otherwise. */
int sw_model_get_side(const sw_model *model, int side, sw_model_side *out);

/* The model's arrays (M x C frame-major, or C): never NULL for a loaded model. */
const float *sw_model_reference(const sw_model *model);
const float *sw_model_mean(const sw_model *model);
const float *sw_model_weights(const sw_model *model);
const float *sw_model_channel_ranges(const sw_model *model); /* C pairs (min, max) */

/* The difference vector per unit of the parameter of one side, precomputed at load:
 * D(m) = sum_k slope_k e_k(m), M x C frame-major, so that delta(theta) = theta * D on that side
 * (METHOD.md 4: (score_k(theta) - score_k(0)) = slope_k theta). NULL when the side is absent. */
const float *sw_model_direction(const sw_model *model, int side);

/* CRC-32 (IEEE 802.3, zlib's polynomial) of size bytes, continuing from crc (start with 0). */
uint32_t sw_crc32(uint32_t crc, const void *data, size_t size);

/* ---------------------------------------------------------------------------------------
 * Walks: a character's own level cycle, bound to a model
 *
 * Binding aligns the cycle to the model's reference with the fit's own DTW (same weights,
 * band and slope limit) and keeps the character's gradual time transformation function. A
 * bound walk is read-only and may be shared by any number of characters and threads: ten
 * thousand instances of one clip need one walk.
 * ------------------------------------------------------------------------------------- */

#define SW_WALK_MAX_FRAMES 4096

typedef struct sw_walk sw_walk;

/*
 * The gait events of one cycle as phases of it, each in [0, 1): a cycle runs from a right heel
 * strike (phase 0) to the next. In walking: 0 = right heel strike < left toe-off < left heel
 * strike < right toe-off < 1, each at least 0.02 from the next.
 */
typedef struct sw_gait_events {
    float right_heel_strike; /* 0 by the cycle's definition (the engine's cycle must start there) */
    float left_toe_off;
    float left_heel_strike;
    float right_toe_off;
} sw_gait_events;

typedef struct sw_walk_desc {
    /* The level cycle in the model's channel layout: frame_count x C floats, frame-major, from
     * a right-foot contact to the next one INCLUSIVE (the last frame is the closing contact),
     * Euler degrees in each joint's own order, the root facing +Z with its horizontal travel
     * removed (treadmill-like; slopewalk_offline.h's sw_cycle_prepare does this for a BVH). */
    const float *cycle;
    int frame_count;       /* N, 3..SW_WALK_MAX_FRAMES */
    float frame_rate;      /* frames per second of the cycle, (0, 10000]; T_own = (N - 1) / rate */
    float ground_speed;    /* the character's level walking speed (units/s), for
                              sw_character_root_speed; 0 if unknown */
    sw_allocator allocator;
    /* Optional: the cycle's gait events from the engine (foot-sync markers), which override the
     * ones binding detects from the feet's motion. NULL: detected (models with gait events). */
    const sw_gait_events *events;
} sw_walk_desc;

/*
 * Binds a level cycle to a model. The cycle is copied; desc->cycle may be freed afterwards.
 * Alignment: as the model's fit did (sw_model_info.alignment): DTW onto the reference, or
 * landmark registration on the cycle's gait events (desc->events, else detected: each foot's
 * heel strike where it is furthest forward of the root, its toe-off where it is furthest
 * behind), optionally refined by DTW in a narrow band. On models with gait events the walk keeps
 * its own and the reference's events (sw_walk_info).
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, counts out of range, a rate out of range, half an
 * allocator, desc->events with a non-zero right_heel_strike), SW_ERROR_NON_FINITE (a NaN or
 * infinite value in the cycle or the events), SW_ERROR_GAIT_EVENTS (the model aligns on events
 * and the cycle's events, given or detected, are not in walking order: see sw_gait_events),
 * SW_ERROR_OUT_OF_MEMORY.
 * Allocation: one block for the walk (about 4 N C + 12 M + 4 N + 8 C bytes) plus one scratch
 * block for the alignment (about 12 M N + 8 (M + N) C bytes) freed before return; both
 * through the desc's allocator. Time: one DTW of M x N cells (about 0.2 ms for 40 x 132 with
 * 66 channels on one core; bench_runtime measures it).
 * Thread-safe (the model is only read).
 */
sw_result sw_walk_create(const sw_model *model, const sw_walk_desc *desc, sw_walk **out);
void sw_walk_destroy(sw_walk *walk);

typedef struct sw_walk_info {
    int frame_count;     /* N */
    double duration;     /* T_own, seconds: (N - 1) / frame_rate */
    double dtw_cost;     /* mean weighted pose distance to the reference along the warp */
    const double *time_map; /* M values: tau(m), the cycle's frame that reference frame m stands for */
    int has_events;      /* 1 when the model has gait events and the cycle's were found (a model
                            aligning on events refuses a cycle without them) */
    sw_gait_events events;           /* the cycle's own (given or detected) */
    sw_gait_events reference_events; /* the same events on the reference's phase, 0..1 */
} sw_walk_info;
void sw_walk_get_info(const sw_walk *walk, sw_walk_info *out);

/* ---------------------------------------------------------------------------------------
 * Characters: one walking instance, updated every frame
 *
 * Per frame: sw_character_update(ch, dt, slope) advances the phase by dt / T(slope) with
 * T(slope) = T_own * T_line(slope) / T_line(0); sw_character_pose(ch, out) writes the pose at
 * the phase p: the own level walk at p plus slope * D(w(p)), where w(p) = tau^-1(p (N - 1)) is
 * the reference time the own frame stands for (the inverse time warp: the character keeps its
 * own timing inside the cycle).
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

typedef struct sw_character_desc {
    /* Either a walk bound before (shared; must outlive the character) ... */
    const sw_walk *walk;
    /* ... or a level cycle that the character binds for itself (as sw_walk_desc). */
    const float *cycle;
    int frame_count;
    float frame_rate;
    float ground_speed;
    float smoothing_time;  /* seconds, [0, 60]; 0: no smoothing */
    float extrapolation;   /* factor of the largest fitted slope; 0: 1.5; else in [1, 100] */
    int limits;            /* 1: clamp channels as described above */
    float limit_margin;    /* degrees (and units for position channels); 0: 10 */
    float start_phase;     /* [0, 1); 0 starts at the right-foot contact */
    float start_slope;     /* the slope the filter starts at */
    sw_allocator allocator;
    const sw_gait_events *events; /* with cycle: as sw_walk_desc.events */
} sw_character_desc;

/*
 * Creates a character. Errors: those of sw_walk_create when it binds a cycle;
 * SW_ERROR_INVALID_ARGUMENT (NULL, both or neither of walk and cycle, a walk of another model,
 * options out of range). Allocation: exactly one block (the character, with its own walk when
 * it binds one) plus the binding's scratch block. Thread-safe.
 */
sw_result sw_character_create(const sw_model *model, const sw_character_desc *desc, sw_character **out);
void sw_character_destroy(sw_character *ch);

/* Advances by dt seconds on terrain of this slope (the model's parameter). See the policy
 * above. No allocation; thread-safe on distinct characters. */
void sw_character_update(sw_character *ch, float dt, float slope);

/* Writes the pose: C channel values in the model's layout (Euler degrees in each joint's own
 * order, the root position treadmill-like). No allocation; thread-safe on distinct characters
 * (and read-only on ch: many threads may pose one character at once). */
void sw_character_pose(const sw_character *ch, float *out_channels);

/* The pose as per-joint local rotations (cglm versors, x y z w; joint_count of them) and the
 * root's position (its position channels), for engines. scratch: C floats of the caller's. */
void sw_character_pose_quat(const sw_character *ch, float *scratch, versor *out_rotations, vec3 out_root_position);

typedef struct sw_character_state {
    float phase;          /* [0, 1) */
    float slope;          /* the slope in use: smoothed, clamped */
    float cycle_duration; /* T(slope), seconds */
    float root_speed;     /* ground_speed x T_own / T(slope) (stride kept); 0 if unknown */
    int clamped;          /* 1 when the requested slope was beyond the extrapolation limit */
} sw_character_state;
void sw_character_get_state(const sw_character *ch, sw_character_state *out);

/* ---------------------------------------------------------------------------------------
 * Many characters at once (a job in ozz's manner: inputs, caller-owned outputs, validate, run)
 * ------------------------------------------------------------------------------------- */

typedef struct sw_pose_job {
    sw_character *const *characters; /* count characters, all of one model */
    const float *slopes;             /* count slopes (NULL: each keeps its last) */
    float dt;                        /* seconds, the same for all */
    int count;
    float *out_channels;             /* count x stride floats (NULL: update only) */
    int stride;                      /* floats per character in out_channels, >= C */
} sw_pose_job;

/* Checks a job: non-NULL arrays, count >= 0, a finite dt, stride >= C, characters of one model.
 * Returns SW_OK or SW_ERROR_INVALID_ARGUMENT. Allocates nothing. */
sw_result sw_pose_job_validate(const sw_pose_job *job);
/* Validates, then updates and poses every character. Split the arrays across threads to run
 * in parallel. Allocates nothing. */
sw_result sw_pose_job_run(const sw_pose_job *job);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_H */
