/*
 * slopewalk/offline/curves.h - measured gait curves (offline/io): the sagittal hip, knee and
 * ankle angles of real people over one stride, level and on ramps, per person from JSON and
 * pooled (the between-person mean and SD) from CSV. Walks made from them are in gen.h, the
 * realism table that compares a model's walks with them in realism.h.
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 *
 * Angles follow the clinical convention: hip flexion, knee flexion and ankle dorsiflexion
 * positive, degrees; a curve has sample_count points over one stride of the right leg from
 * heel strike to the next heel strike, both ends included: point k at phase k / (sample_count
 * - 1), as phase-normalised gait data are published (a mean curve need not close exactly:
 * its last point can differ from its first by a degree or so).
 */
#ifndef SLOPEWALK_OFFLINE_CURVES_H
#define SLOPEWALK_OFFLINE_CURVES_H

#include <stddef.h>

#include "../slopewalk.h"
#include "bvh.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The three sagittal angles of a leg, in the order every curve array uses. */
typedef enum sw_sagittal_joint {
    SW_SAGITTAL_HIP = 0, /* hip flexion (thigh forward of the pelvis) */
    SW_SAGITTAL_KNEE,    /* knee flexion */
    SW_SAGITTAL_ANKLE,   /* ankle dorsiflexion (toes up) */
    SW_SAGITTAL_COUNT
} sw_sagittal_joint;

/* The conditions of ramp-walking data. */
typedef enum sw_ramp_condition {
    SW_RAMP_LEVEL = 0,
    SW_RAMP_INCLINE, /* up a ramp */
    SW_RAMP_DECLINE, /* down a ramp */
    SW_RAMP_CONDITION_COUNT
} sw_ramp_condition;

/* "level", "incline", "decline"; "?" outside the enum. */
const char *sw_ramp_condition_name(sw_ramp_condition condition);
/* "hip", "knee", "ankle"; "?" outside the enum. */
const char *sw_sagittal_joint_name(sw_sagittal_joint joint);

#define SW_CURVES_MAX_PEOPLE 1000
#define SW_CURVES_MIN_SAMPLES 16
#define SW_CURVES_MAX_SAMPLES 10000
#define SW_CURVES_MIN_STRIDE_S 0.3 /* a stride duration outside these is refused */
#define SW_CURVES_MAX_STRIDE_S 4.0

/* ---------------------------------------------------------------------------------------
 * Per-person curves (JSON; offline/io/gait_curves.c)
 * ------------------------------------------------------------------------------------- */

/* One person's own mean curves in the three conditions. */
typedef struct sw_person_curves {
    char person[SW_NAME_MAX];                                   /* letters, digits, '_', '-', '.' */
    double stride_s[SW_RAMP_CONDITION_COUNT];                   /* seconds per stride */
    const double *deg[SW_RAMP_CONDITION_COUNT][SW_SAGITTAL_COUNT]; /* sample_count values each */
} sw_person_curves;

typedef struct sw_gait_curves {
    int person_count;
    int sample_count;          /* the same for every curve */
    sw_person_curves *people;  /* in the file's order of first appearance */
    double *values;            /* the block every deg pointer points into */
} sw_gait_curves;

/*
 * Reads per-person gait curves: a JSON array of records
 *   {"person": "AB06", "condition": "level" | "incline" | "decline", "stride_s": 1.02,
 *    "hip_flexion_deg": [...], "knee_flexion_deg": [...], "ankle_dorsiflexion_deg": [...]}
 * (other members are ignored), one record per person and condition; every person needs all
 * three conditions, every curve the same length (SW_CURVES_MIN_SAMPLES..SW_CURVES_MAX_SAMPLES).
 * Errors, each naming the person, condition and field (and the line) in *err:
 * SW_ERROR_IO, SW_ERROR_FILE_TOO_LARGE, SW_ERROR_EMPTY_INPUT, SW_ERROR_BINARY_DATA,
 * SW_ERROR_SYNTAX (malformed JSON; a record that is not an object, a missing member or one of
 * the wrong type, an unknown condition, a bad person name, a person without all three
 * conditions), SW_ERROR_FRAME_MISMATCH (a curve of another length than the first),
 * SW_ERROR_NON_FINITE (NaN, Infinity, a number that overflows), SW_ERROR_BAD_NUMBER (a stride
 * outside SW_CURVES_MIN_STRIDE_S..SW_CURVES_MAX_STRIDE_S, zero included),
 * SW_ERROR_DUPLICATE_NAME (a second record of a person and condition), SW_ERROR_LIMIT_EXCEEDED
 * (over SW_CURVES_MAX_PEOPLE people, a curve over SW_CURVES_MAX_SAMPLES),
 * SW_ERROR_OUT_OF_MEMORY. On failure *out is zeroed. Allocates; sw_gait_curves_free.
 */
sw_result sw_gait_curves_read_file(const char *path, sw_gait_curves *out, sw_error *err);
/* The same from memory; name is used in messages (NULL: "<memory>"). */
sw_result sw_gait_curves_read_memory(const void *data, size_t size, const char *name, sw_gait_curves *out,
                                     sw_error *err);
void sw_gait_curves_free(sw_gait_curves *curves);

/* ---------------------------------------------------------------------------------------
 * Pooled reference curves (CSV; offline/io/reference_curves.c): the between-person mean and
 * SD per condition
 * ------------------------------------------------------------------------------------- */

typedef struct sw_reference_curves {
    int sample_count;                                           /* points per stride */
    int present[SW_RAMP_CONDITION_COUNT];                       /* 1 when the file has the condition */
    const double *mean[SW_RAMP_CONDITION_COUNT][SW_SAGITTAL_COUNT]; /* sample_count each, or NULL */
    const double *sd[SW_RAMP_CONDITION_COUNT][SW_SAGITTAL_COUNT];
    double *values;
} sw_reference_curves;

/*
 * Reads pooled curves: CSV with a header naming the columns condition, phase_pct and
 * hip_flexion_mean_deg, hip_flexion_sd_deg, knee_flexion_mean_deg, knee_flexion_sd_deg,
 * ankle_dorsiflexion_mean_deg, ankle_dorsiflexion_sd_deg (any order, other columns ignored),
 * then one row per condition and phase point: the rows of a condition in phase order
 * 0, 100/(n-1), 200/(n-1), ..., 100 (within 0.01), every condition with the same n; level is
 * required.
 * Errors (file, line and column in *err): SW_ERROR_IO, SW_ERROR_FILE_TOO_LARGE,
 * SW_ERROR_EMPTY_INPUT, SW_ERROR_BINARY_DATA, SW_ERROR_SYNTAX (a missing column, a row with
 * another column count, an unknown condition, phases out of order, no level rows),
 * SW_ERROR_BAD_NUMBER (not a number, a negative SD), SW_ERROR_NON_FINITE,
 * SW_ERROR_FRAME_MISMATCH (conditions of different lengths, fewer than SW_CURVES_MIN_SAMPLES
 * points), SW_ERROR_LIMIT_EXCEEDED, SW_ERROR_OUT_OF_MEMORY. Allocates; sw_reference_curves_free.
 */
sw_result sw_reference_curves_read_file(const char *path, sw_reference_curves *out, sw_error *err);
/* The same from memory (data need not be NUL-terminated); name is used in messages (NULL:
 * "<memory>"). */
sw_result sw_reference_curves_read_memory(const void *data, size_t size, const char *name, sw_reference_curves *out,
                                          sw_error *err);
void sw_reference_curves_free(sw_reference_curves *curves);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_CURVES_H */
