/*
 * slopewalk/offline/stages.h - where the phase structure of the slope change is lost, stage by
 * stage, on the CMU-derived set (offline/eval/eval_stages.c; docs/evaluation.md, "Where the
 * structure is lost"): a diagnostic, for the tool's hidden `eval --stages` and the tests.
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_STAGES_H
#define SLOPEWALK_OFFLINE_STAGES_H

#include <stdio.h>

#include "derive.h"
#include "eval.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The stages, each compared with the true change at the same gait moment:
 * - RAW: a training slope cycle minus the person's level cycle, both on their own linear
 *   phase (the cycles chosen and prepared, before any alignment);
 * - ALIGNED: the same after the fit's alignment (aligned slope minus aligned level);
 * - MODEL, MEAN_DELTA, ALL_COMPONENTS: the change at a training value from the selected
 *   components' lines, from the mean of the aligned differences, and from every component's
 *   line, against the training people's mean true change, on the reference;
 * - PERSON: the model's change against the left-out person's true change on the reference,
 *   read through the binding's map;
 * - OUTPUT: the runtime's output minus the level walk, on the person's own phase;
 * - EVAL_CAPTURED: the captured change as the evaluation's comparison sees it (the captured
 *   walk and its level counterpart each DTW-aligned onto the medoid) against the true change;
 * - EVAL_PREDICTED: the predicted change as the comparison sees it against that. */
enum {
    SW_EVAL_STAGE_RAW = 0,
    SW_EVAL_STAGE_ALIGNED,
    SW_EVAL_STAGE_MODEL,
    SW_EVAL_STAGE_MEAN_DELTA,
    SW_EVAL_STAGE_ALL_COMPONENTS,
    SW_EVAL_STAGE_PERSON,
    SW_EVAL_STAGE_OUTPUT,
    SW_EVAL_STAGE_EVAL_CAPTURED,
    SW_EVAL_STAGE_EVAL_PREDICTED,
    SW_EVAL_STAGE_COUNT
};
#define SW_EVAL_STAGE_MAX_SLOPES 8
#define SW_EVAL_STAGE_MAX_PEOPLE 8
extern const char *const sw_eval_stage_names[SW_EVAL_STAGE_COUNT];

/* Per stage and changing channel: Pearson's r and the amplitude ratio (std of the stage's
 * change over the true change's), averaged over every comparison whose true change has a
 * standard deviation of at least SW_EVAL_SHAPE_MIN_STD (count: how many). */
typedef struct sw_eval_stage_table {
    sw_alignment alignment;
    sw_fit_reference reference;
    sw_fit_slope_walks slope_walks;
    int channel_count;
    char channel_names[SW_EVAL_MAX_LEGS][SW_NAME_MAX + 4];
    sw_eval_shape cells[SW_EVAL_STAGE_COUNT][SW_EVAL_MAX_LEGS];
} sw_eval_stage_table;

/* Derives the CMU set (slopes 0-20, the given response; one_clip: every slope walk from the
 * person's level clip, so without cycle-to-cycle variation) into work_dir, then leaves each of
 * the four people out in turn, fits the others with `options` and compares every stage.
 * Errors: those of sw_derive_write_set, sw_fit_run, sw_synth, sw_walk_create. */
sw_result sw_eval_stages_run(const char *cmu_dir, const char *work_dir, sw_derive_response response, int one_clip,
                             const sw_fit_options *options, sw_eval_stage_table *out, FILE *progress, sw_error *err);

/* The table: a row per stage, "r/amplitude" per channel; as Markdown when asked. */
void sw_eval_stages_print(const sw_eval_stage_table *table, int markdown, FILE *out);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_STAGES_H */
