/*
 * slopewalk/offline/curves.h - measured gait curves: the sagittal hip, knee and ankle angles of
 * real people over one stride, level and on ramps (per person from JSON, pooled from CSV);
 * walks of the built-in character made from them; and the realism table that compares a
 * model's walks with them. Part of the offline library (slopewalk_offline.h includes it).
 *
 * Conventions as in slopewalk_offline.h: sw_result returns, an optional sw_error naming the
 * file, line and field, malloc/free, *_free functions that accept zeroed objects, no hidden
 * shared state (calls on different objects may run in parallel).
 *
 * Angles follow the clinical convention: hip flexion, knee flexion and ankle dorsiflexion
 * positive, degrees; a curve has sample_count points over one stride of the right leg from
 * heel strike to the next heel strike, both ends included: point k at phase k / (sample_count
 * - 1), as phase-normalised gait data are published (a mean curve need not close exactly:
 * its last point can differ from its first by a degree or so).
 */
#ifndef SLOPEWALK_OFFLINE_CURVES_H
#define SLOPEWALK_OFFLINE_CURVES_H

#include <stdio.h>

#include "../slopewalk_offline.h"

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
 * Per-person curves (JSON)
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
 * Pooled reference curves (CSV): the between-person mean and SD per condition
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
void sw_reference_curves_free(sw_reference_curves *curves);

/* ---------------------------------------------------------------------------------------
 * Walks from per-person curves (docs/generator.md, "Walks from measured curves")
 * ------------------------------------------------------------------------------------- */

/* A zeroed struct asks for the defaults. */
typedef struct sw_curves_walk_desc {
    double incline_deg;   /* the slope the incline condition is walked at; 0: 10.6 */
    double decline_deg;   /* the slope of the decline condition (< 0); 0: -incline_deg */
    double duration_s;    /* seconds per walk, 1..600; 0: 10 */
    double fps;           /* 10..1000; 0: 120 */
    int write_contacts;   /* sw_gen_write_curves_set: also <file>.contacts */
} sw_curves_walk_desc;

/*
 * One walk of the built-in character (sw_gen_standard_skeleton) driven by person `person`'s
 * curves in `condition`: both legs play the person's right-leg curves (the left half a stride
 * later) at the person's stride duration, on the condition's slope; the pelvis, trunk, head,
 * arms, toes and the root are filled in the same way for everyone. out: the BVH (sw_bvh_free);
 * contacts (optional): the frames of the right heel strikes.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, person or condition out of range, desc out of
 * range), SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw_gen_curves_walk(const sw_gait_curves *curves, int person, sw_ramp_condition condition,
                             const sw_curves_walk_desc *desc, sw_bvh *out, sw_gen_contacts *contacts);

/*
 * Writes every person in every condition into out_dir (created if missing): <person>_<slope>.bvh
 * (slope as gen writes it: 0, 10.6, -10.6), manifest.tsv (subject = person, slope_deg, path)
 * and, with write_contacts, <file>.contacts as sw_gen_write_set writes them. source (optional)
 * is named in the manifest's comment line. progress (optional) gets one line per file.
 * Errors: SW_ERROR_INVALID_ARGUMENT (a bad desc, *err names the field), SW_ERROR_IO,
 * SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw_gen_write_curves_set(const sw_gait_curves *curves, const sw_curves_walk_desc *desc, const char *source,
                                  const char *out_dir, FILE *progress, sw_error *err);

/* ---------------------------------------------------------------------------------------
 * The realism table: a model's walks against pooled reference curves (docs/evaluation.md,
 * "Against real ramp walking")
 * ------------------------------------------------------------------------------------- */

/* A zeroed struct asks for the defaults. */
typedef struct sw_realism_options {
    double incline_deg;   /* the slope the reference's incline stands for; 0: 10.6 */
    double decline_deg;   /* and its decline (< 0); 0: -incline_deg */
    FILE *progress;       /* one line per synthesized walk; NULL: silent */
} sw_realism_options;

/* How close the model's people-averaged curve of one joint comes to the reference in one
 * condition. A share counts the reference's phase points where |model - mean| <= SD; the
 * stance part is phase 0-60 %, swing 60-100 %. The change figures compare the model's change
 * from its own level walk with the reference's change from its level mean (0 for level). */
typedef struct sw_realism_figures {
    double share_within_sd, share_stance, share_swing;
    double change_rms_deg, change_rms_stance_deg, change_rms_swing_deg;
    double change_corr; /* Pearson r of the two changes; 0 when either is flat */
} sw_realism_figures;

typedef struct sw_realism {
    int people;                      /* level walks synthesized */
    int sample_count;                /* the reference's phase points */
    double slope_deg[SW_RAMP_CONDITION_COUNT];
    int present[SW_RAMP_CONDITION_COUNT];              /* the reference has the condition */
    const double *model[SW_RAMP_CONDITION_COUNT][SW_SAGITTAL_COUNT]; /* people-averaged, degrees */
    const double *mean[SW_RAMP_CONDITION_COUNT][SW_SAGITTAL_COUNT];  /* the reference's copy */
    const double *sd[SW_RAMP_CONDITION_COUNT][SW_SAGITTAL_COUNT];
    sw_realism_figures figures[SW_RAMP_CONDITION_COUNT][SW_SAGITTAL_COUNT];
    double *values;
} sw_realism;

/*
 * For every level walk (value 0) of the manifest: synthesizes one cycle through the runtime
 * (sw_synth, heel strike to heel strike, known contacts read beside the file) at 0 and at the
 * slopes of the reference's conditions; takes the right leg's sagittal angles in the sign
 * convention of the built-in character and the CMU skeletons (hip flexion = -X of the hip, the
 * foot's grandparent; knee flexion = +X of the knee, its parent; ankle dorsiflexion = -X of the
 * foot), resampled to the reference's phase points; averages them over the people; compares.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a skeleton without a right foot and its two
 * parents, options out of range, a manifest without level walks), those of sw_manifest_read,
 * sw_bvh_read_file, sw_synth; SW_ERROR_OUT_OF_MEMORY. Allocates *out (sw_realism_free).
 */
sw_result sw_realism_run(const sw_model *model, const char *manifest_path, const sw_reference_curves *reference,
                         const sw_realism_options *options, sw_realism *out, sw_error *err);
void sw_realism_free(sw_realism *realism);

/* The table as text, as Markdown, or as JSON ({"people": .., "conditions": [{"condition":
 * .., "slope_deg": .., "joints": [{"joint": .., "share_within_sd": .., ...}]}]}). Return 0
 * when the stream fails. */
int sw_realism_print_text(const sw_realism *realism, FILE *out);
int sw_realism_print_markdown(const sw_realism *realism, FILE *out);
int sw_realism_print_json(const sw_realism *realism, FILE *out);

/* Writes into dir (created if missing) one SVG per condition and joint,
 * realism_<condition>_<joint>.svg (the reference's mean and mean +- SD against the model's
 * curve), and realism.html showing them under the Markdown table's figures.
 * Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_IO, SW_ERROR_OUT_OF_MEMORY. */
sw_result sw_realism_write_report(const sw_realism *realism, const char *dir, sw_error *err);

/*
 * Fits the built-in generator's gait model (docs/generator.md, "Calibration") to pooled
 * reference curves (all three conditions) and per-person curves, the ramps taken at
 * incline_deg (> 0) and decline_deg (< 0), and writes it as the C source of the generator's
 * calibration table (offline/gen_calibration.c; source is named in its comment). This is how
 * the table in the library was made (scripts/calibrate-generator.sh).
 * Errors: SW_ERROR_INVALID_ARGUMENT (a reference without incline or decline, fewer than two
 * people, slopes of the wrong sign), SW_ERROR_IO (the stream failed), SW_ERROR_OUT_OF_MEMORY.
 */
sw_result sw_gen_calibration_write(const sw_reference_curves *reference, const sw_gait_curves *people,
                                   double incline_deg, double decline_deg, const char *source, FILE *out,
                                   sw_error *err);

#ifdef __cplusplus
}
#endif

#endif
