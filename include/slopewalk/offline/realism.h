/*
 * slopewalk/offline/realism.h - the realism table (offline/eval/realism.c): a model's walks,
 * synthesized through the runtime from a set's level walks, against pooled real ramp-walking
 * curves (curves.h), per condition, joint and phase (docs/evaluation.md, "Against real ramp
 * walking"). Its figures are written by sw_realism_write_report (report.h).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_REALISM_H
#define SLOPEWALK_OFFLINE_REALISM_H

#include <stdio.h>

#include "../slopewalk.h"
#include "curves.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A zeroed struct asks for the defaults. */
typedef struct sw_realism_options {
    double incline_deg;   /* the slope the reference's incline stands for; 0: 10.6 */
    double decline_deg;   /* and its decline (< 0); 0: -incline_deg */
    FILE *progress;       /* one line per synthesized walk; NULL: silent */
    int has_rest_frame;   /* 1: each level walk's frame rest_frame is its rest pose (a walk on
                             another skeleton than the model's, for the retarget) */
    int rest_frame;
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
 * A walk on another skeleton than the model's plays the model retargeted onto it (sw_synth),
 * and its angles are read on the model's own skeleton: the synthesized cycle moved back onto it
 * (sw_retarget_clip), so that every layout is measured in the joint frames the model has.
 * Errors: SW_ERROR_INVALID_ARGUMENT (NULL, a skeleton without a right foot and its two
 * parents, options out of range, a manifest without level walks, a rest frame past a walk's
 * frames), those of sw_manifest_read, sw_bvh_read_file_oriented, sw_synth and sw_retarget_clip;
 * SW_ERROR_OUT_OF_MEMORY. Allocates *out (sw_realism_free).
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

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_REALISM_H */
