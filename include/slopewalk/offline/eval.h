/*
 * slopewalk/offline/eval.h - the evaluation: leave one person out, predict their slope walks
 * from their level walk through the runtime, and compare with the captured ones, for the
 * method and three baselines (offline/eval/eval.c; docs/evaluation.md).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_EVAL_H
#define SLOPEWALK_OFFLINE_EVAL_H

#include <stdio.h>

#include "../slopewalk.h"
#include "bvh.h"
#include "error.h"
#include "fit.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What predicts a person's slope walk from their level walk. */
typedef enum sw_eval_kind {
    SW_EVAL_METHOD = 0,     /* the fitted model, selected components (the paper) */
    SW_EVAL_UNCHANGED,      /* baseline 1: the level walk itself, its own cycle duration */
    SW_EVAL_MEAN_DELTA,     /* baseline 2: + the training people's mean (slope - level) aligned
                               difference, and their mean cycle-duration ratio */
    SW_EVAL_ALL_COMPONENTS, /* baseline 3: the method with every PCA component kept */
    SW_EVAL_KIND_COUNT
} sw_eval_kind;

/* "method", "unchanged", "mean_delta", "all_components" (the JSON keys); "?" for a value outside
 * the enum. Pure. */
const char *sw_eval_kind_name(sw_eval_kind kind);

/* Errors of one prediction against the captured walk, both cycles DTW-aligned onto the fit's
 * reference with the fit's weights and band. */
typedef struct sw_eval_errors {
    double rms_all_deg;   /* RMS over the M reference frames and every rotation channel */
    double rms_legs_deg;  /* the same over the leg channels (sw_leg_weights > 0) */
    double cycle_err_pct; /* |T_predicted - T_captured| / T_captured x 100 */
    double rms_sagittal_deg; /* true phase only: over the X rotations of both hips, knees and
                                ankles (the sagittal axis of the built-in and CMU characters) */
} sw_eval_errors;

/* The shape of the predicted change through the cycle on the legs (docs/evaluation.md, "Shape
 * of the change"): the change is prediction minus the level walk, compared with the truth's
 * change (truth minus the level walk, at the same phase of the level cycle) where a truth walk
 * is given, else with the captured change (captured minus level walk, both DTW-aligned onto
 * the medoid reference). A leg channel takes part where that reference change varies through
 * the cycle by a standard deviation of at least SW_EVAL_SHAPE_MIN_STD degrees. */
#define SW_EVAL_PHASES 100         /* phases of the truth comparison, both ends included */
#define SW_EVAL_MAX_LEGS 96        /* leg channels scored */
#define SW_EVAL_SHAPE_MIN_STD 0.5  /* degrees */

typedef struct sw_eval_shape {
    int count;         /* rows in which the channel took part (1 or 0 in a person's row) */
    double r;          /* Pearson's r of the predicted change against the reference change */
    double amplitude;  /* std of the predicted change / std of the reference change */
} sw_eval_shape;

/* One left-out person at one value, or (summary) the mean over the people at one value. */
typedef struct sw_eval_row {
    char person[SW_NAME_MAX]; /* "" in a summary */
    double value;
    int count;                /* rows averaged: 1 for a person's row */
    sw_eval_errors errors[SW_EVAL_KIND_COUNT];
    /* In true phase, when the person's walks have known contacts (FILE.contacts): each cycle,
     * heel strike to heel strike, resampled linearly to the fit's M frames, with no DTW.
     * phase[k] for the four predictors, then oracle (when the training walks at the value
     * have known contacts too): the training people's mean (slope - level) difference in
     * true phase added to the person's level cycle, their mean ratio of cycle durations
     * applied to its duration: the floor of any predictor that learns a person from the
     * others by a mean, with perfect alignment. */
    int has_phase;            /* the level and captured walks have known contacts */
    sw_eval_errors phase[SW_EVAL_KIND_COUNT];
    int has_oracle;           /* also every training walk at this value: not in extrapolation */
    sw_eval_errors oracle;
    /* Against the truth walk (rows with one): RMS over the legs' rotation channels and
     * SW_EVAL_PHASES phases of the level cycle; truth_count: rows averaged. */
    int truth_count;
    double truth_legs_deg[SW_EVAL_KIND_COUNT];
    sw_eval_shape shape[SW_EVAL_KIND_COUNT][SW_EVAL_MAX_LEGS]; /* by the report's leg channel */
} sw_eval_row;

typedef struct sw_eval_table {
    int row_count;
    sw_eval_row *rows;        /* person-major, values ascending */
    int summary_count;
    sw_eval_row *summary;     /* one per value, ascending */
} sw_eval_table;

/* What one fit predicts with: the fit's model, the all-components model, the reference's
 * timing and the channel sets. Reads the fit, which must outlive it. */
typedef struct sw_eval_fold sw_eval_fold;
/* options: the fit's foot names (NULL: found by name). Errors: SW_ERROR_INVALID_ARGUMENT (no fit,
 * no feet), those of sw_model_write_memory and sw_model_load_memory, SW_ERROR_OUT_OF_MEMORY.
 * Allocates *out (sw_eval_fold_free, which accepts NULL); *out is NULL on failure. A fold is
 * written by every prediction: one thread per fold. */
sw_result sw_eval_fold_create(const sw_fit *fit, const sw_fit_options *options, sw_eval_fold **out, sw_error *err);
void sw_eval_fold_free(sw_eval_fold *fold);

/* Sets the person's level walk the fold predicts from (the walk must outlive the fold's use of
 * it): its cycle is found once, as sw_synth would, and aligned. Errors: SW_ERROR_INVALID_ARGUMENT,
 * those of sw_level_cycle_from_bvh and sw_dtw_align; *err names the walk. */
sw_result sw_eval_fold_set_level(sw_eval_fold *fold, const sw_bvh *level, const char *level_name, sw_error *err);

/* Predicts the person's walk at `value` (not 0) from the level walk set with the method and the
 * three baselines, through sw_synth, and compares each with the captured walk in the file
 * captured_path, and with the truth walk in truth_path (optional: NULL for none; it has the
 * level walk's frames). out: person "" (the caller names it), value, count 1, the errors, the
 * truth errors and the change's shape. Errors: SW_ERROR_INVALID_ARGUMENT (no level walk set, a
 * truth walk of other frames), those of sw_bvh_read_file, sw_gait_find, sw_synth, sw_dtw_align;
 * *err names the file. */
sw_result sw_eval_fold_predict(sw_eval_fold *fold, const char *captured_path, const char *truth_path, double value,
                               sw_eval_row *out, sw_error *err);

/* The same comparison for one given model: `model` predicts the person's walk at `value` from
 * their level walk through sw_synth (retargeted onto the walk's skeleton when it is another,
 * rest_pose its rest pose or NULL for its BVH rest), and the prediction is compared with the captured
 * walk on the fold's alignment. The level walk's known heel strikes (level_name.contacts, when
 * level_name is given and the file exists) take the place of detection, as in
 * sw_eval_fold_predict. out: the errors. Errors: those of sw_eval_fold_predict and
 * sw_retarget_model. Allocates only scratch memory. */
sw_result sw_eval_fold_predict_model(sw_eval_fold *fold, const sw_model *model, const double *rest_pose, const sw_bvh *level,
                                     const char *level_name, const char *captured_path, double value, sw_eval_errors *out,
                                     sw_error *err);

typedef struct sw_eval_options {
    const char *holdout;      /* leave out only this person; NULL: every person in turn */
    int no_extrapolation;     /* 1: skip the extrapolation part */
    sw_fit_options fit;       /* for every fit (progress is ignored) */
    FILE *progress;           /* one line per fold and prediction; NULL: silent */
    /* A manifest of truth walks (subject, value, path): for a row, the walk a perfect method
     * makes of the person's level walk, frame for frame (derive.c's truth.tsv); NULL: none. */
    const char *truth;
} sw_eval_options;

typedef struct sw_eval_report {
    char parameter[SW_NAME_MAX];
    int fold_count;                 /* people left out */
    int selected_min, selected_max; /* selected components over the interpolation folds */
    int component_count;            /* PCA components of the fits times their sides (uphill and
                                       downhill each select from every component) */
    sw_eval_table interpolation;    /* every captured non-zero value of each left-out person */
    sw_alignment alignment;         /* the fits' alignment, reference and slope walks, as used */
    sw_fit_reference reference;
    sw_fit_slope_walks slope_walks;
    int leg_count;                  /* leg channels scored for shape, and their names */
    char leg_names[SW_EVAL_MAX_LEGS][SW_NAME_MAX + 4];
    int has_extrapolation;          /* 0 when there are fewer than 2 non-zero values on the side */
    double extrapolation_value;     /* the steepest value, left out of the fit and predicted */
    sw_eval_table extrapolation;
} sw_eval_report;

/*
 * Leave one person out: for every person in turn (or options->holdout), fits the manifest's
 * other people (a subset manifest in a temporary directory, absolute paths), and from the
 * person's level walk synthesizes, through the runtime (sw_synth), the walk at each of the
 * person's captured non-zero values with the method and the three baselines, and compares it
 * with the captured walk. Then the same with the steepest value (the largest uphill value,
 * else the most negative) also left out of the fit, predicted by extrapolation.
 * Errors: SW_ERROR_INVALID_ARGUMENT (fewer than 3 people, an unknown holdout, a person
 * without a level walk), those of sw_manifest_read, sw_fit_run, sw_synth and sw_bvh_read_file
 * (with the file in *err), SW_ERROR_IO (the temporary directory), SW_ERROR_OUT_OF_MEMORY.
 * Allocates *out (sw_eval_report_free, which accepts a zeroed or freed report); removes the
 * temporary directory before returning. Calls in parallel each use their own directory.
 */
sw_result sw_eval_run(const char *manifest_path, const sw_eval_options *options, sw_eval_report *out,
                      sw_error *err);
void sw_eval_report_free(sw_eval_report *report);

/* The report as a table a person reads (text), as Markdown tables, or as JSON (docs/evaluation.md
 * has the keys), written to out (not closed). Return 1, or 0 when the stream reports an error.
 * Allocate nothing. */
int sw_eval_print_text(const sw_eval_report *report, FILE *out);
int sw_eval_print_markdown(const sw_eval_report *report, FILE *out);
int sw_eval_print_json(const sw_eval_report *report, FILE *out);

/* The same into a file, written atomically (docs/reliability.md): a failed write leaves an
 * old file unchanged. Errors: SW_ERROR_INVALID_ARGUMENT, SW_ERROR_IO with *err filled. */
typedef enum sw_eval_format { SW_EVAL_TEXT = 0, SW_EVAL_MARKDOWN, SW_EVAL_JSON } sw_eval_format;
sw_result sw_eval_write_file(const sw_eval_report *report, sw_eval_format format, const char *path, sw_error *err);
/* ---------------------------------------------------------------------------------------
 * Transfer: a model made on another skeleton against one fitted on this skeleton
 * (offline/eval/transfer_eval.c; docs/retarget.md, "Measured transfer")
 * ------------------------------------------------------------------------------------- */

/* One held-out person at one value (or, in a summary, the mean over the people at it). */
typedef struct sw_transfer_row {
    char person[SW_NAME_MAX];
    double value;
    int count;
    sw_eval_errors native;     /* the model fitted on the training people on this skeleton */
    sw_eval_errors retargeted; /* the given model, retargeted onto this skeleton */
    sw_eval_errors unchanged;  /* the level walk itself */
} sw_transfer_row;

typedef struct sw_transfer_report {
    char parameter[SW_NAME_MAX];
    int person_count;          /* held-out people */
    int row_count;
    sw_transfer_row *rows;     /* person-major, values ascending */
    int summary_count;
    sw_transfer_row *summary;  /* per value, ascending */
    sw_transfer_row overall;   /* the mean over every row */
} sw_transfer_report;

typedef struct sw_transfer_options {
    sw_fit_options fit;        /* for the native fit (progress is ignored) */
    int has_rest_frame;        /* 1: each level walk's frame rest_frame is its rest pose */
    int rest_frame;
    FILE *progress;            /* one line per prediction; NULL: silent */
} sw_transfer_options;

/*
 * Fits train_manifest (walks on one skeleton), then for every person of test_manifest (walks on
 * the same skeleton, people outside the training set) predicts their walk at each captured
 * non-zero value from their level walk with that native fit, with `model` (fitted on another
 * skeleton; sw_synth retargets it onto this one) and with the level walk unchanged, and compares
 * each with the captured walk, all aligned onto the native fit's reference with its weights.
 * Errors: those of sw_fit_run, sw_manifest_read, sw_eval_fold_create, sw_bvh_read_file and
 * sw_eval_fold_predict_model, each with the file in *err; SW_ERROR_INVALID_ARGUMENT for a test
 * person without a level walk or a rest frame past a walk's end. Allocates *out
 * (sw_transfer_report_free, which accepts a zeroed or freed report).
 */
sw_result sw_transfer_eval_run(const char *train_manifest, const char *test_manifest, const sw_model *model,
                               const sw_transfer_options *options, sw_transfer_report *out, sw_error *err);
void sw_transfer_report_free(sw_transfer_report *report);

/* The per-value means and the overall mean as a Markdown table (native, retargeted, the ratio
 * of their leg errors, unchanged), written to out. Returns 1, or 0 on a stream error. */
int sw_transfer_print_markdown(const sw_transfer_report *report, FILE *out);

/* The alignment variants `slopewalk eval --variants` compares (docs/alignment.md). */
typedef struct sw_eval_variant {
    const char *name;
    sw_fit_alignment alignment;
    sw_fit_reference reference;
    sw_fit_slope_walks slope_walks;
} sw_eval_variant;
extern const sw_eval_variant sw_eval_variants[];
extern const int sw_eval_variant_count;

/* Runs sw_eval_run once per variant (options' alignment fields replaced; holdout ignored) and
 * prints the variants side by side: the method / unchanged leg ratio against the captured walks,
 * the same against the truth walks (options->truth), the method / oracle floor in true phase
 * (walks with known contacts), and the shape of the predicted change (mean and worst r over the
 * channels), per value and extrapolated; a table without any figure is left out. Errors: those of
 * sw_eval_run, SW_ERROR_IO when the stream fails. */
sw_result sw_eval_variants_run(const char *manifest_path, const sw_eval_options *options, int markdown, FILE *out,
                               sw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_EVAL_H */
